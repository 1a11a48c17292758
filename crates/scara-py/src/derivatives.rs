//! The derivative methods of `scara.Robot`: of inverse dynamics, of forward
//! dynamics, and the Jacobian's time derivative.

use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::nalgebra::DMatrixViewMut;
use scara_core::{forward_dynamics_derivatives_into, jacobian_dot_into, rnea_derivatives_into, Quantity};

use crate::batch::Scratch;
use crate::compute::{compute, compute_parts, Layout, Output, PARALLEL_FROM_FAST, PARALLEL_FROM_SLOW};
use crate::frames::parse_frame;
use crate::layout::{to_row_major, transpose_square};
use crate::model::friction_switch;
use crate::robot::PyRobot;

/// Splits one state's output into three dof × dof matrices, which the core
/// fills column-major; `finish` turns the first two (not symmetric) row-major.
fn three_squares(out: &mut [f64], dof: usize) -> [&mut [f64]; 3] {
    let (a, rest) = out.split_at_mut(dof * dof);
    let (b, c) = rest.split_at_mut(dof * dof);
    [a, b, c]
}

/// A dof × dof column-major view of `m`.
fn view(m: &mut [f64], dof: usize) -> DMatrixViewMut<'_, f64> {
    DMatrixViewMut::from_slice(m, dof, dof)
}

fn finish(matrices: [&mut [f64]; 3], dof: usize) {
    for m in matrices {
        transpose_square(m, dof);
    }
}

#[pymethods]
impl PyRobot {
    /// The derivatives of inverse dynamics (``rnea``'s τ) at (q, q̇, q̈), by
    /// differentiating the Newton-Euler recursion (O(dof²)), not by finite
    /// differences: ∂τ/∂q, ∂τ/∂q̇ and ∂τ/∂q̈ = M, the mass matrix.
    ///
    /// Args:
    ///     q, qd, qdd: the state, shape (dof,) or (N, dof) each.
    ///     friction: include friction: the viscous coefficients add to
    ///         ∂τ/∂q̇'s diagonal; Coulomb friction's jump at q̇ = 0 counts as
    ///         a zero derivative. Armature is always in M.
    ///
    /// Returns:
    ///     the tuple ``(dtau_dq, dtau_dqd, M)``, float64, each of shape
    ///     (dof, dof) or (N, dof, dof); entry [i, j] is ∂τᵢ/∂qⱼ (Pinocchio's
    ///     ``computeRNEADerivatives``).
    #[pyo3(signature = (q, qd, qdd, friction = true))]
    fn rnea_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let model = self.model();
        let dof = model.robot.dof();
        let friction = friction_switch(friction);
        let square = [dof, dof];
        let parts: [(&[usize], Output); 3] = [
            (&square, Output::blocks(Quantity::Torque, dof)),
            (&square, Output::blocks(Quantity::Torque, dof)),
            (&square, Output::blocks(Quantity::MassMatrix, dof)),
        ];
        let args = [(q, "q"), (qd, "qd"), (qdd, "qdd")];
        let results = compute_parts(py, &model, args, parts, PARALLEL_FROM_SLOW, |r, s, [q, qd, qdd], out| {
            let [a, b, c] = three_squares(out, dof);
            rnea_derivatives_into(r, &mut s.ws, q, qd, qdd, friction, view(a, dof), view(b, dof), view(c, dof))?;
            finish([a, b, c], dof);
            Ok(())
        })?;
        PyTuple::new(py, results)
    }

    /// The derivatives of forward dynamics at (q, q̇, τ): with q̈ =
    /// ``forward_dynamics(q, qd, tau)``, ∂q̈/∂q = −M⁻¹ ∂τ/∂q and
    /// ∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇ (``rnea_derivatives`` at that q̈), and M⁻¹ = ∂q̈/∂τ.
    ///
    /// Args:
    ///     q, qd, tau: the state and the applied τ, shape (dof,) or (N, dof) each.
    ///     friction: include friction, as in ``rnea_derivatives``.
    ///
    /// Returns:
    ///     the tuple ``(dqdd_dq, dqdd_dqd, Minv)``, float64, each of shape
    ///     (dof, dof) or (N, dof, dof) (Pinocchio's ``computeABADerivatives``).
    ///
    /// Raises:
    ///     RobotError: the mass matrix is singular.
    #[pyo3(signature = (q, qd, tau, friction = true))]
    fn forward_dynamics_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let model = self.model();
        let dof = model.robot.dof();
        let friction = friction_switch(friction);
        let square = [dof, dof];
        let parts: [(&[usize], Output); 3] = [
            (&square, Output::blocks(Quantity::Acceleration, dof)),
            (&square, Output::blocks(Quantity::Acceleration, dof)),
            (&square, Output::blocks(Quantity::MassMatrix, dof)),
        ];
        let args = [(q, "q"), (qd, "qd"), (tau, "tau")];
        let results = compute_parts(py, &model, args, parts, PARALLEL_FROM_SLOW, |r, s, [q, qd, tau], out| {
            let [a, b, c] = three_squares(out, dof);
            forward_dynamics_derivatives_into(
                r,
                &mut s.ws,
                q,
                qd,
                tau,
                friction,
                view(a, dof),
                view(b, dof),
                view(c, dof),
            )?;
            finish([a, b, c], dof);
            Ok(())
        })?;
        PyTuple::new(py, results)
    }

    /// The time derivative J̇(q, q̇) of ``jacobian``'s world-aligned
    /// geometric Jacobian (rows v then ω), so that the classical acceleration
    /// of the frame's origin and the frame's angular acceleration are
    /// J q̈ + J̇ q̇ (Pinocchio's ``getFrameJacobianTimeVariation`` in
    /// ``LOCAL_WORLD_ALIGNED``).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     frame: as ``jacobian`` takes it (None for the tool).
    ///
    /// Returns:
    ///     float64, shape (6, dof) or (N, 6, dof).
    ///
    /// Raises:
    ///     FrameError: the robot has no such frame.
    #[pyo3(signature = (q, qd, frame = None))]
    fn jacobian_dot<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        frame: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        let frame = parse_frame(py, &model, frame)?;
        let dof = model.robot.dof();
        let output = Output {
            quantity: Some(Quantity::Jacobian),
            label: Quantity::Jacobian.name(),
            layout: Layout::Columns(dof),
        };
        let args = [(q, "q"), (qd, "qd")];
        compute(py, &model, args, &[6, dof], output, PARALLEL_FROM_FAST, None, |r, s, [q, qd], out| {
            let Scratch { ws, matrix, .. } = s;
            let matrix = &mut matrix[..6 * dof];
            jacobian_dot_into(r, ws, q, qd, frame, DMatrixViewMut::from_slice(matrix, 6, dof))?;
            to_row_major(matrix, 6, dof, out);
            Ok(())
        })
    }
}

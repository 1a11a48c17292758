//! The derivative methods of `scara.Robot`: of inverse dynamics, of forward
//! dynamics, and the Jacobian's time derivative.

use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::nalgebra::DMatrixViewMut;
use scara_core::{
    forward_dynamics_and_derivatives_into, forward_dynamics_derivatives_into, jacobian_dot_into, rnea_derivatives_into,
    Quantity, Result as CoreResult, Robot, State,
};
use scara_io::LoadedRobot;
use scara_run::on_fitted;

use crate::batch::Scratch;
use crate::compute::{compute, compute_parts, Output, PARALLEL_FROM_FAST, PARALLEL_FROM_SLOW};
use crate::frames::parse_frame;
use crate::kinematics::six_by_dof;
use crate::layout::transpose_square;
use crate::model::friction_switch;
use crate::robot::PyRobot;

/// Runs `kernel` on each state of `args`, into two dof × dof matrices and
/// a third result of shape `third` (dof × dof, or dof for q̈), of
/// `quantities`, and returns them as a tuple of arrays, with the batch
/// dimension first, row-major (the core fills the matrices column-major).
/// A third matrix is M or M⁻¹, which the core writes symmetric to the bit:
/// row-major already.
fn three_results<'py, const N: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    robot: &Robot<N>,
    args: [(&Bound<'py, PyAny>, &str); 3],
    quantities: [Quantity; 3],
    third: &[usize],
    kernel: F,
) -> PyResult<Bound<'py, PyTuple>>
where
    F: Fn(&Robot<N>, &mut Scratch<N>, [&[f64]; 3], [DMatrixViewMut<'_, f64>; 2], &mut [f64]) -> CoreResult<()> + Sync,
{
    let dof = model.robot.dof();
    let square = [dof, dof];
    let shapes = [&square[..], &square[..], third];
    let per_joint = |shape: &[usize]| shape.iter().product::<usize>() / dof.max(1);
    let parts: [_; 3] = std::array::from_fn(|k| (shapes[k], Output::blocks(quantities[k], per_joint(shapes[k]))));
    let results = compute_parts(py, model, robot, args, parts, PARALLEL_FROM_SLOW, |r, s, state, out| {
        let (a, rest) = out.split_at_mut(dof * dof);
        let (b, c) = rest.split_at_mut(dof * dof);
        kernel(r, s, state, [&mut *a, &mut *b].map(|m| DMatrixViewMut::from_slice(m, dof, dof)), c)?;
        for m in [a, b] {
            transpose_square(m, dof);
        }
        Ok(())
    })?;
    PyTuple::new(py, results)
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
        let friction = friction_switch(friction);
        let args = [(q, "q"), (qd, "qd"), (qdd, "qdd")];
        let quantities = [Quantity::Torque, Quantity::Torque, Quantity::MassMatrix];
        let model = self.model();
        let dof = model.robot.dof();
        on_fitted!(model.fitted(), |robot| {
            three_results(py, &model, robot, args, quantities, &[dof, dof], |r, s, [q, qd, qdd], [a, b], m| {
                let m = DMatrixViewMut::from_slice(m, dof, dof);
                rnea_derivatives_into(r, &mut s.ws, &State::new(q, qd), qdd, friction, a, b, m)
            })
        })
    }

    /// The derivatives of forward dynamics at (q, q̇, τ): with q̈ =
    /// ``forward_dynamics(q, qd, tau)``, ∂q̈/∂q = −M⁻¹ ∂τ/∂q and
    /// ∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇ (``rnea_derivatives`` at that q̈), and M⁻¹ = ∂q̈/∂τ;
    /// O(dof³), for M⁻¹ and its two products.
    ///
    /// Args:
    ///     q, qd, tau: the state and the applied τ, shape (dof,) or (N, dof) each.
    ///     friction: include friction, as in ``rnea_derivatives``.
    ///     return_qdd: return q̈ in place of M⁻¹, from the same call (what a
    ///         model-predictive controller's linearisation needs).
    ///
    /// Returns:
    ///     the tuple ``(dqdd_dq, dqdd_dqd, Minv)``, float64, each of shape
    ///     (dof, dof) or (N, dof, dof) (Pinocchio's ``computeABADerivatives``);
    ///     with ``return_qdd``, ``(dqdd_dq, dqdd_dqd, qdd)``, q̈ of shape
    ///     (dof,) or (N, dof).
    ///
    /// Raises:
    ///     RobotError: the mass matrix is singular.
    #[pyo3(signature = (q, qd, tau, friction = true, return_qdd = false))]
    fn forward_dynamics_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        friction: bool,
        return_qdd: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let friction = friction_switch(friction);
        let args = [(q, "q"), (qd, "qd"), (tau, "tau")];
        let model = self.model();
        let dof = model.robot.dof();
        let (third, quantity) = match return_qdd {
            true => (&[dof][..], Quantity::Acceleration),
            false => (&[dof, dof][..], Quantity::MassMatrix),
        };
        let quantities = [Quantity::Acceleration, Quantity::Acceleration, quantity];
        on_fitted!(model.fitted(), |robot| {
            three_results(py, &model, robot, args, quantities, third, |r, s, [q, qd, tau], [a, b], c| {
                let state = State::new(q, qd);
                if !return_qdd {
                    let minv = DMatrixViewMut::from_slice(c, dof, dof);
                    return forward_dynamics_derivatives_into(r, &mut s.ws, &state, tau, friction, a, b, minv);
                }
                s.square.resize(dof * dof, 0.0);
                let minv = DMatrixViewMut::from_slice(&mut s.square, dof, dof);
                forward_dynamics_and_derivatives_into(r, &mut s.ws, &state, tau, friction, c, a, b, minv)
            })
        })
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
        let args = [(q, "q"), (qd, "qd")];
        let output = Output::jacobian(dof);
        on_fitted!(model.fitted(), |robot| {
            compute(py, &model, robot, args, &[6, dof], output, PARALLEL_FROM_FAST, None, |r, s, [q, qd], out| {
                six_by_dof(s, dof, out, |ws, j| jacobian_dot_into(r, ws, &State::new(q, qd), frame, j))
            })
        })
    }
}

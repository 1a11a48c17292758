//! The dynamics methods of `scara.Robot`: inverse dynamics by three
//! algorithms, forward dynamics, the Lagrange terms and the energies.

use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::nalgebra::DMatrixViewMut;
use scara_core::simulate::ForwardDynamics;
use scara_core::{
    aba_into, closed_form_into, coriolis_matrix_into, crba_into, forward_dynamics_into, gravity_torques_into,
    kinetic_energy, lagrange_into, lagrange_mass_matrix_into, potential_energy, rnea_batch_into, rnea_into,
    rnea_with_wrenches_into, velocity_terms_into, Quantity, ScaraParameters, State,
};
use scara_run::on_fitted;

use crate::compute::{
    compute, compute_chunks, compute_parts, joint_vectors, Output, PARALLEL_FROM_FAST, PARALLEL_FROM_SLOW,
};
use crate::errors::core_error;
use crate::external::WrenchArgs;
use crate::layout::transpose_square;
use crate::model::{forward_method, friction_switch};
use crate::out::bounds_of;
use crate::robot::PyRobot;
use crate::states::{batch_arg, common_batch};

#[pymethods]
impl PyRobot {
    /// Inverse dynamics by Recursive Newton-Euler: the joint torques and
    /// forces τ that give accelerations ``qdd`` at positions ``q`` and
    /// velocities ``qd``, gravity included.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     qdd: joint accelerations, rad/s² or m/s²; same shapes.
    ///     friction: include joint friction (viscous and Coulomb, the
    ///         joint's and its drive's, reflected); False leaves it out.
    ///         Armature and motor inertia are part of the model and always
    ///         included.
    ///     tool_wrench: ``[fx, fy, fz, mx, my, mz]`` (N, N·m) exerted by the
    ///         environment on the tool, in world axes, the moment about the
    ///         tool frame's origin: τ = τ₀ − Jᵀw with ``jacobian``'s rows.
    ///         Shape (6,), or (N, 6) with a batch of N states.
    ///     link_wrenches: one such wrench on each link, the moment about that
    ///         link frame's origin; shape (dof, 6), or (N, dof, 6).
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     τ, N·m (revolute) or N (prismatic), float64, shape (dof,) or (N, dof).
    ///
    /// Raises:
    ///     DimensionError: an argument's shape is not (dof,) or (N, dof), or
    ///         two batches differ in N.
    #[pyo3(signature = (q, qd, qdd, friction = true, tool_wrench = None, link_wrenches = None, *, out = None))]
    #[allow(clippy::too_many_arguments)]
    fn rnea<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
        tool_wrench: Option<&Bound<'py, PyAny>>,
        link_wrenches: Option<&Bound<'py, PyAny>>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let friction = friction_switch(friction);
        let model = self.model();
        let dof = model.robot.dof();
        if tool_wrench.is_some_and(|w| !w.is_none()) || link_wrenches.is_some_and(|w| !w.is_none()) {
            let states = [(q, "q"), (qd, "qd"), (qdd, "qdd")];
            // The batch size alone: the parsed states are let go here, so that
            // `out` may be one of them, as in every call.
            let batch = {
                let parsed = states.iter().map(|(ob, name)| batch_arg(ob, name, dof)).collect::<PyResult<Vec<_>>>()?;
                common_batch(py, &parsed.iter().zip(["q", "qd", "qdd"]).collect::<Vec<_>>(), dof)?
            };
            let args = WrenchArgs::new(
                py,
                tool_wrench,
                link_wrenches,
                dof,
                batch,
                &model.joint_names,
                bounds_of(out).as_ref(),
            )?;
            let wrenches = args.as_ref().map(WrenchArgs::rows);
            return on_fitted!(model.fitted(), |robot| compute_chunks(
                py,
                &model,
                robot,
                states,
                &[dof],
                Output::TORQUE,
                PARALLEL_FROM_FAST,
                out,
                |r, s, inputs, first, out| {
                    out.chunks_exact_mut(dof).enumerate().try_for_each(|(k, out)| {
                        let [q, qd, qdd] = inputs.state(first + k);
                        let w = wrenches.map(|w| w.of_state(first + k, dof)).unwrap_or_default();
                        rnea_with_wrenches_into(r, &mut s.ws, &State::new(q, qd), qdd, friction, &w, out)
                    })
                },
            ));
        }
        on_fitted!(model.fitted(), |robot| compute_chunks(
            py,
            &model,
            robot,
            [(q, "q"), (qd, "qd"), (qdd, "qdd")],
            &[dof],
            Output::TORQUE,
            PARALLEL_FROM_FAST,
            out,
            |r, s, inputs, first, out| {
                // Whole batches go four states at a time through SIMD lanes, with the same digits.
                match inputs.rows(first, out.len() / dof.max(1)) {
                    Some([q, qd, qdd]) => {
                        rnea_batch_into(r, &mut s.ws, &mut s.batch, &State::new(q, qd), qdd, friction, out)
                    }
                    None => out.chunks_exact_mut(dof).enumerate().try_for_each(|(k, out)| {
                        let [q, qd, qdd] = inputs.state(first + k);
                        rnea_into(r, &mut s.ws, &State::new(q, qd), qdd, friction, out)
                    }),
                }
            },
        ))
    }

    /// Forward dynamics: the accelerations q̈ = D(q)⁻¹ (τ − h(q, q̇) − g(q) −
    /// friction) that torques and forces ``tau`` give at positions ``q`` and
    /// velocities ``qd``, gravity included; the inverse of ``rnea``.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     tau: joint torques and forces, N·m or N; same shapes.
    ///     friction: include joint friction (viscous and Coulomb, resisting
    ///         q̇); False leaves it out. Armature is always in D.
    ///     method: ``"crba"``, the composite-rigid-body mass matrix and a
    ///         Cholesky solve (O(dof³); the default), ``"aba"``, the
    ///         articulated-body algorithm (O(dof)), or ``"auto"``, the faster
    ///         for the robot's size as measured (CRBA up to 6 joints, ABA from
    ///         7); the same q̈ to rounding.
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     q̈, rad/s² or m/s², float64, shape (dof,) or (N, dof).
    ///
    /// Raises:
    ///     DimensionError: an argument's shape is wrong.
    ///     ValueError: ``method`` is not ``"crba"``, ``"aba"`` or ``"auto"``.
    ///     RobotError: the mass matrix is singular (massless links without armature).
    #[pyo3(signature = (q, qd, tau, friction = true, method = "crba", *, out = None))]
    #[allow(clippy::too_many_arguments)]
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        friction: bool,
        method: &str,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let friction = friction_switch(friction);
        let model = self.model();
        let by_aba = forward_method(method)?.for_dof(model.robot.dof()) == ForwardDynamics::Aba;
        let args = [(q, "q"), (qd, "qd"), (tau, "tau")];
        let output = Output::ACCELERATION;
        on_fitted!(model.fitted(), |robot| {
            joint_vectors(py, &model, robot, args, output, PARALLEL_FROM_SLOW, out, |r, s, [q, qd, tau], out| {
                if by_aba {
                    aba_into(r, &mut s.ws, &State::new(q, qd), tau, friction, out)
                } else {
                    forward_dynamics_into(r, &mut s.ws, &State::new(q, qd), tau, friction, out)
                }
            })
        })
    }

    /// Inverse dynamics by Euler-Lagrange in Uicker's 4×4 form,
    /// τ = D(q) q̈ + h(q, q̇) + g(q): the same τ as ``rnea`` by an independent
    /// algorithm (O(dof⁴), slower).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     qdd: joint accelerations, rad/s² or m/s²; same shapes.
    ///     friction: include joint friction (viscous and Coulomb); False
    ///         leaves it out. Armature is always included.
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     τ, N·m or N, float64, shape (dof,) or (N, dof).
    ///
    /// Raises:
    ///     DimensionError: an argument's shape is wrong.
    #[pyo3(signature = (q, qd, qdd, friction = true, *, out = None))]
    fn lagrange<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let friction = friction_switch(friction);
        let args = [(q, "q"), (qd, "qd"), (qdd, "qdd")];
        let (model, output) = (self.model(), Output::TORQUE);
        on_fitted!(model.fitted(), |robot| {
            joint_vectors(py, &model, robot, args, output, PARALLEL_FROM_SLOW, out, |r, s, [q, qd, qdd], out| {
                lagrange_into(r, &mut s.ws, &State::new(q, qd), qdd, friction, out)
            })
        })
    }

    /// Inverse dynamics by the closed form of the seed's 3-axis SCARA
    /// (Schilling, ch. 6, with the seed's two typos corrected): a third,
    /// independent check of ``rnea`` and ``lagrange``.
    ///
    /// Args:
    ///     q: (θ₁ rad, θ₂ rad, d₃ m); shape (3,) or (N, 3).
    ///     qd: joint velocities, rad/s, rad/s, m/s; same shapes.
    ///     qdd: joint accelerations, rad/s², rad/s², m/s²; same shapes.
    ///     friction: include joint friction (the seed's b₁..b₃, Coulomb
    ///         friction); armature is always included.
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     (τ₁ N·m, τ₂ N·m, f₃ N), float64, shape (3,) or (N, 3).
    ///
    /// Raises:
    ///     NotApplicableError: the robot does not have the seed's SCARA shape
    ///         (R, R, P chain with the seed's DH table, thin-rod arms, gravity
    ///         along frame 0's z axis).
    ///     DimensionError: an argument's shape is wrong.
    #[pyo3(signature = (q, qd, qdd, friction = true, *, out = None))]
    fn closed_form<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        ScaraParameters::from_robot(&model.robot).map_err(|e| core_error(py, &e, &model.joint_names))?;
        let friction = friction_switch(friction);
        let args = [(q, "q"), (qd, "qd"), (qdd, "qdd")];
        let output = Output::TORQUE;
        on_fitted!(model.fitted(), |robot| {
            joint_vectors(py, &model, robot, args, output, PARALLEL_FROM_FAST, out, |r, _, [q, qd, qdd], out| {
                closed_form_into(r, &State::new(q, qd), qdd, friction, out)
            })
        })
    }

    /// The mass matrix D(q) (joint-space inertia), armature included:
    /// symmetric positive definite, entries in kg·m², kg·m or kg. By the
    /// composite-rigid-body algorithm (O(dof²)); ``lagrange_terms`` gives
    /// Uicker's D, the same matrix by an independent algorithm.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     float64, shape (dof, dof) or (N, dof, dof).
    #[pyo3(signature = (q, *, out = None))]
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        let dof = model.robot.dof();
        let output = Output::blocks(Quantity::MassMatrix, dof);
        on_fitted!(model.fitted(), |robot| {
            compute(py, &model, robot, [(q, "q")], &[dof, dof], output, PARALLEL_FROM_FAST, out, |r, s, [q], out| {
                // D is symmetric, so its column-major and row-major layouts agree.
                crba_into(r, &mut s.ws, q, DMatrixViewMut::from_slice(out, dof, dof))
            })
        })
    }

    /// The terms of Euler-Lagrange's τ = D(q) q̈ + h(q, q̇) + g(q) (friction
    /// aside) by Uicker's 4×4 form (O(dof⁴)), together at each state: the
    /// mass matrix D (armature included), the velocity terms h (Coriolis and
    /// centrifugal, gravity not included), the gravity torques g and the
    /// Coriolis matrix C in Christoffel form (C q̇ = h, Ṁ − 2C skew).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///
    /// Returns:
    ///     the tuple ``(D, h, g, C)`` of float64 arrays: D and C of shape
    ///     (dof, dof) or (N, dof, dof), h and g of shape (dof,) or (N, dof).
    fn lagrange_terms<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let model = self.model();
        let dof = model.robot.dof();
        let parts: [(&[usize], Output); 4] = [
            (&[dof, dof], Output::blocks(Quantity::MassMatrix, dof)),
            (&[dof], Output::per_joint(Quantity::VelocityTerms)),
            (&[dof], Output::per_joint(Quantity::GravityTorques)),
            (&[dof, dof], Output::blocks(Quantity::CoriolisMatrix, dof)),
        ];
        let terms = on_fitted!(model.fitted(), |robot| {
            compute_parts(py, &model, robot, [(q, "q"), (qd, "qd")], parts, PARALLEL_FROM_SLOW, |r, s, [q, qd], out| {
                let (d, rest) = out.split_at_mut(dof * dof);
                let (h, rest) = rest.split_at_mut(dof);
                let (g, c) = rest.split_at_mut(dof);
                lagrange_mass_matrix_into(r, &mut s.ws, q, DMatrixViewMut::from_slice(d, dof, dof))?;
                gravity_torques_into(r, &mut s.ws, q, g)?;
                coriolis_matrix_into(r, &mut s.ws, &State::new(q, qd), DMatrixViewMut::from_slice(c, dof, dof))?;
                transpose_square(c, dof);
                // h = C q̇, the sum velocity_terms makes, from C's rows.
                for (h_i, row) in h.iter_mut().zip(c.chunks_exact(dof)) {
                    *h_i = row.iter().zip(qd).map(|(c_ik, qd_k)| c_ik * qd_k).sum();
                }
                Ok(())
            })
        })?;
        PyTuple::new(py, terms)
    }

    /// The velocity terms h(q, q̇): Coriolis and centrifugal joint torques
    /// and forces, N·m or N, gravity not included, so that
    /// τ = D(q) q̈ + h(q, q̇) + g(q) (friction aside). Pinocchio's
    /// ``nonLinearEffects`` is h + g: add ``gravity_torques(q)`` to compare.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     float64, shape (dof,) or (N, dof).
    #[pyo3(signature = (q, qd, *, out = None))]
    fn velocity_terms<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let args = [(q, "q"), (qd, "qd")];
        let output = Output::per_joint(Quantity::VelocityTerms);
        let model = self.model();
        on_fitted!(model.fitted(), |robot| {
            joint_vectors(py, &model, robot, args, output, PARALLEL_FROM_SLOW, out, |r, s, [q, qd], out| {
                velocity_terms_into(r, &mut s.ws, &State::new(q, qd), out)
            })
        })
    }

    /// The gravity torques g(q): the joint torques and forces
    /// that hold the robot still at q against gravity, N·m or N.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     float64, shape (dof,) or (N, dof).
    #[pyo3(signature = (q, *, out = None))]
    fn gravity_torques<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let output = Output::per_joint(Quantity::GravityTorques);
        let model = self.model();
        on_fitted!(model.fitted(), |robot| {
            joint_vectors(py, &model, robot, [(q, "q")], output, PARALLEL_FROM_SLOW, out, |r, s, [q], out| {
                gravity_torques_into(r, &mut s.ws, q, out)
            })
        })
    }

    /// The Coriolis matrix C(q, q̇) in Christoffel form: Ṁ − 2C is skew
    /// symmetric and C(q, q̇)·q̇ = h(q, q̇). Entries in N·m·s/rad, N·s/m or
    /// mixed units, as D's.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     float64, shape (dof, dof) or (N, dof, dof).
    #[pyo3(signature = (q, qd, *, out = None))]
    fn coriolis_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        let dof = model.robot.dof();
        let output = Output::blocks(Quantity::CoriolisMatrix, dof);
        on_fitted!(model.fitted(), |robot| compute(
            py,
            &model,
            robot,
            [(q, "q"), (qd, "qd")],
            &[dof, dof],
            output,
            PARALLEL_FROM_SLOW,
            out,
            |r, s, [q, qd], out| {
                coriolis_matrix_into(r, &mut s.ws, &State::new(q, qd), DMatrixViewMut::from_slice(out, dof, dof))?;
                transpose_square(out, dof);
                Ok(())
            },
        ))
    }

    /// Kinetic energy ½ q̇ᵀ D(q) q̇, J (armature included).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///
    /// Returns:
    ///     a float for one state, or float64 of shape (N,).
    fn kinetic_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let output = Output::whole("kinetic energy");
        let model = self.model();
        on_fitted!(model.fitted(), |robot| compute(
            py,
            &model,
            robot,
            [(q, "q"), (qd, "qd")],
            &[],
            output,
            PARALLEL_FROM_SLOW,
            None,
            |r, s, [q, qd], out| {
                out[0] = kinetic_energy(r, &mut s.ws, &State::new(q, qd))?;
                Ok(())
            },
        ))
    }

    /// Potential energy of the links in gravity, J, zero with every centre of
    /// mass at frame 0's origin.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///
    /// Returns:
    ///     a float for one state, or float64 of shape (N,).
    fn potential_energy<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let output = Output::whole("potential energy");
        let model = self.model();
        on_fitted!(model.fitted(), |robot| {
            compute(py, &model, robot, [(q, "q")], &[], output, PARALLEL_FROM_FAST, None, |r, s, [q], out| {
                out[0] = potential_energy(r, &mut s.ws, q)?;
                Ok(())
            })
        })
    }
}

//! Forward dynamics: q̈ = D(q)⁻¹ (τ − h(q, q̇) − g(q) − friction), by the
//! composite-rigid-body mass matrix and a Cholesky solve, without allocation.

use crate::crba::composite_rigid_body;
use crate::error::{check_finite_output, Error, Quantity, Result};
use crate::friction::{add_friction, Friction};
use crate::kinematics::update_joint_rotations;
use crate::model::Robot;
use crate::rnea::{check_state, rnea_without_friction};
use crate::state::State;
use crate::workspace::Workspace;

/// Factors the symmetric positive definite A held in the lower triangle of
/// `a[..n][..n]` in place by Cholesky (A = L Lᵀ, L overwriting A).
/// Written out because nalgebra's decompositions of run-time sizes need a heap.
///
/// A pivot that is NaN or infinite is an overflow of the mass matrix
/// ([`Error::NonFinite`]), not a singularity; only a real pivot ≤ 0 is
/// [`Error::SingularMassMatrix`].
pub(crate) fn cholesky_factor<const N: usize>(a: &mut [[f64; N]; N], n: usize) -> Result<()> {
    for j in 0..n {
        let pivot = a[j][j] - (0..j).map(|k| a[j][k] * a[j][k]).sum::<f64>();
        if !pivot.is_finite() {
            return Err(Error::NonFinite { joint: Some(j), quantity: Quantity::MassMatrix });
        }
        if pivot <= 0.0 {
            return Err(Error::SingularMassMatrix { joint: j });
        }
        let l_jj = nalgebra::ComplexField::sqrt(pivot);
        a[j][j] = l_jj;
        for i in j + 1..n {
            a[i][j] = (a[i][j] - (0..j).map(|k| a[i][k] * a[j][k]).sum::<f64>()) / l_jj;
        }
    }
    Ok(())
}

/// Solves L Lᵀ x = b in place, L from [`cholesky_factor`].
pub(crate) fn cholesky_substitute<const N: usize>(a: &[[f64; N]; N], b: &mut [f64], n: usize) {
    for i in 0..n {
        b[i] = (b[i] - (0..i).map(|k| a[i][k] * b[k]).sum::<f64>()) / a[i][i];
    }
    for i in (0..n).rev() {
        b[i] = (b[i] - (i + 1..n).map(|k| a[k][i] * b[k]).sum::<f64>()) / a[i][i];
    }
}

/// Checks a forward-dynamics call's lengths, and that q, q̇ and τ are finite.
pub(crate) fn check_forward_state<const N: usize>(
    robot: &Robot<N>,
    state: &State<'_>,
    tau: &[f64],
    qdd: &[f64],
) -> Result<()> {
    check_state(robot, state, qdd, tau)?;
    let n = robot.dof();
    check_finite_output(Quantity::Position, state.q, n)?;
    check_finite_output(Quantity::Velocity, state.qd, n)?;
    check_finite_output(Quantity::Torque, tau, n)
}

/// Forward dynamics without allocation: the accelerations q̈ (rad/s² or
/// m/s², into `qdd`) that torques and forces τ give at the state (q, q̇),
/// gravity and armature included, friction as `friction`
/// says. Inverts [`rnea_into`](crate::rnea_into).
///
/// # Errors
/// A dimension mismatch; [`Error::NonFinite`] for a q, q̇ or τ that is not
/// finite, or for a mass matrix or q̈ that overflowed;
/// [`Error::SingularMassMatrix`] where D(q) is singular.
pub fn forward_dynamics_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    tau: &[f64],
    friction: Friction,
    qdd: &mut [f64],
) -> Result<()> {
    check_forward_state(robot, state, tau, qdd)?;
    let State { q, qd } = *state;
    let n = robot.dof();
    // The bias h + g + friction is the torque that gives q̈ = 0; it is
    // computed into qdd, which then becomes τ − bias and, solved, q̈.
    let zero = [0.0; N];
    rnea_without_friction(robot, ws, q, qd, &zero[..n], &robot.gravity_base(), qdd);
    add_friction(robot, friction, qd, qdd);
    for (b, t) in qdd.iter_mut().zip(tau) {
        *b = t - *b;
    }
    // rnea_without_friction left cos qᵢ, sin qᵢ and ⁱ⁻¹Pᵢ for the mass matrix.
    update_joint_rotations(robot, &mut ws.links);
    for row in &mut ws.mass[..n] {
        row[..n].fill(0.0);
    }
    let mass = &mut ws.mass;
    composite_rigid_body(robot, &mut ws.composite, &ws.links.r, &ws.links.p, |i, k, value| {
        mass[i.max(k)][i.min(k)] = value
    });
    cholesky_factor(mass, n)?;
    cholesky_substitute(mass, qdd, n);
    // Finite D and τ can still give an overflowed bias or q̈.
    check_finite_output(Quantity::Acceleration, qdd, n)
}

/// Forward dynamics, friction included; see [`forward_dynamics_into`].
#[cfg(feature = "alloc")]
pub fn forward_dynamics<const N: usize>(
    robot: &Robot<N>,
    state: &State<'_>,
    tau: &[f64],
) -> Result<alloc::vec::Vec<f64>> {
    let mut qdd = alloc::vec![0.0; robot.dof()];
    forward_dynamics_into(robot, &mut Workspace::new(), state, tau, Friction::Included, &mut qdd)?;
    Ok(qdd)
}

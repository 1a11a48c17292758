//! Inverse dynamics by Euler-Lagrange in Uicker's 4×4-matrix form (Uicker
//! 1965; Schilling ch. 6): Q = D(q) q̈ + h(q, q̇) + g(q).
//!
//! | symbol | meaning                                                        |
//! |--------|----------------------------------------------------------------|
//! | ⁰Tᵢ    | pose of joint frame i in frame 0                               |
//! | Qⱼ     | the 4×4 generator of joint j's motion, ∂Aⱼ/∂qⱼ = Aⱼ Qⱼ          |
//! | Δⱼ     | ⁰Tⱼ Qⱼ ⁰Tⱼ⁻¹: joint j's motion seen from frame 0               |
//! | Uᵢⱼ    | ∂⁰Tᵢ/∂qⱼ = ⁰Tⱼ Qⱼ ʲTᵢ = Δⱼ ⁰Tᵢ, zero unless j supports i      |
//! | Uᵢⱼₖ   | ∂Uᵢⱼ/∂qₖ = Δₐ Δ_b ⁰Tᵢ, a = min(j, k), b = max(j, k)           |
//! | Jᵢ     | pseudo-inertia of link i about its joint frame's origin        |
//! | r̄ᵢ     | centre of mass of link i, homogeneous, in its joint frame       |
//! | ḡ      | gravity in frame 0, homogeneous (gₓ, g_y, g_z, 0)              |
//! | Iₐᵢ    | joint i's armature (reflected rotor inertia)                    |
//! | Dᵢₖ    | Σⱼ Tr(Uⱼₖ Jⱼ Uⱼᵢᵀ), plus Iₐᵢ where i = k: the mass matrix        |
//! | hᵢₖₘ   | Σⱼ Tr(Uⱼₖₘ Jⱼ Uⱼᵢᵀ), so hᵢ = Σₖ Σₘ hᵢₖₘ q̇ₖ q̇ₘ                 |
//! | gᵢ     | −Σⱼ mⱼ ḡᵀ Uⱼᵢ r̄ⱼ: the gravity torques                          |
//!
//! The sums over j run over the links that joints i, k (and m) support. The
//! hᵢₖₘ are the Christoffel symbols of D (the U's symmetry makes the three
//! terms of the Christoffel form collapse into one), so the Coriolis matrix
//! with Ṁ − 2C skew is simply Cᵢₖ = Σₘ hᵢₖₘ q̇ₘ.
//!
//! O(n⁴), but it yields D, h, g and the Coriolis matrix one by one; [`rnea`](crate::rnea) is the O(n) method.

use nalgebra::{DMatrixViewMut, Matrix4, Vector4};

use crate::error::{Quantity, Result};
use crate::friction::{add_friction, Friction};
use crate::kinematics::{joint_transform, update_poses};
use crate::model::{JointType, Robot};
use crate::rnea::check_state;
use crate::state::State;
use crate::workspace::Workspace;

/// Qⱼ of a revolute joint: rotation about z.
const Q_REVOLUTE: Matrix4<f64> = Matrix4::new(
    0.0, -1.0, 0.0, 0.0, //
    1.0, 0.0, 0.0, 0.0, //
    0.0, 0.0, 0.0, 0.0, //
    0.0, 0.0, 0.0, 0.0,
);

/// Qⱼ of a prismatic joint: translation along z.
const Q_PRISMATIC: Matrix4<f64> = Matrix4::new(
    0.0, 0.0, 0.0, 0.0, //
    0.0, 0.0, 0.0, 0.0, //
    0.0, 0.0, 0.0, 1.0, //
    0.0, 0.0, 0.0, 0.0,
);

/// Fills ⁰Tᵢ and Δᵢ for every joint at q.
fn prepare<const N: usize>(robot: &Robot<N>, ws: &mut Workspace<N>, q: &[f64]) {
    update_poses(robot, ws, q);
    for (j, b) in robot.bodies().iter().enumerate() {
        ws.t[j] = joint_transform(&ws.poses, j);
        let q_j = match b.kind {
            JointType::Revolute => &Q_REVOLUTE,
            JointType::Prismatic => &Q_PRISMATIC,
        };
        let t = &ws.t[j];
        // ⁰Tⱼ is rigid, so its inverse is (Rᵀ, −Rᵀp).
        let r_t = t.fixed_view::<3, 3>(0, 0).transpose();
        let p = t.fixed_view::<3, 1>(0, 3);
        let inverse = crate::kinematics::homogeneous(&r_t, &(-(r_t * p)));
        ws.delta[j] = t * q_j * inverse;
    }
}

/// Uᵢⱼ = ∂⁰Tᵢ/∂qⱼ.
fn u_ij<const N: usize>(robot: &Robot<N>, ws: &Workspace<N>, i: usize, j: usize) -> Matrix4<f64> {
    if robot.supports(j, i) {
        ws.delta[j] * ws.t[i]
    } else {
        Matrix4::zeros()
    }
}

/// Uᵢⱼₖ = ∂²⁰Tᵢ/∂qⱼ∂qₖ.
fn u_ijk<const N: usize>(robot: &Robot<N>, ws: &Workspace<N>, i: usize, j: usize, k: usize) -> Matrix4<f64> {
    if robot.supports(j, i) && robot.supports(k, i) {
        // Both lie on the path to i, so the smaller index is the nearer the base.
        let (a, b) = (j.min(k), j.max(k));
        ws.delta[a] * ws.delta[b] * ws.t[i]
    } else {
        Matrix4::zeros()
    }
}

/// Tr(A J Bᵀ), the Frobenius product of A J and B.
fn trace(a: &Matrix4<f64>, j: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
    (a * j).dot(b)
}

/// The links moved by both joints i and k.
fn common_links<const N: usize>(robot: &Robot<N>, i: usize, k: usize) -> impl Iterator<Item = usize> + '_ {
    (i.max(k)..robot.dof()).filter(move |&j| robot.supports(i, j) && robot.supports(k, j))
}

/// Dᵢₖ, with joint i's armature Iₐ on the diagonal.
fn d<const N: usize>(robot: &Robot<N>, ws: &Workspace<N>, i: usize, k: usize) -> f64 {
    let bodies = robot.bodies();
    let rotor = if i == k { bodies[i].armature } else { 0.0 };
    rotor
        + common_links(robot, i, k)
            .map(|j| trace(&u_ij(robot, ws, j, k), &bodies[j].pseudo_inertia, &u_ij(robot, ws, j, i)))
            .sum::<f64>()
}

/// Cᵢₖ of the Coriolis matrix: Σₘ hᵢₖₘ q̇ₘ.
fn coriolis<const N: usize>(robot: &Robot<N>, ws: &Workspace<N>, qd: &[f64], i: usize, k: usize) -> f64 {
    let bodies = robot.bodies();
    common_links(robot, i, k)
        .map(|j| {
            let mut u_jk_dot = Matrix4::zeros();
            for (m, qd_m) in qd.iter().enumerate().take(j + 1) {
                u_jk_dot += u_ijk(robot, ws, j, k, m) * *qd_m;
            }
            trace(&u_jk_dot, &bodies[j].pseudo_inertia, &u_ij(robot, ws, j, i))
        })
        .sum()
}

/// gᵢ, the gravity torque of joint i: −Σⱼ ḡᵀ Uⱼᵢ (mⱼ r̄ⱼ), and mⱼ r̄ⱼ is Jⱼ's last column.
fn gravity<const N: usize>(robot: &Robot<N>, ws: &Workspace<N>, i: usize) -> f64 {
    let g = robot.gravity_base();
    let g = Vector4::new(g.x, g.y, g.z, 0.0);
    let bodies = robot.bodies();
    common_links(robot, i, i).map(|j| -g.dot(&(u_ij(robot, ws, j, i) * bodies[j].pseudo_inertia.column(3)))).sum()
}

/// Inverse dynamics by Euler-Lagrange, without allocation:
/// τ = D(q) q̈ + h(q, q̇) + g(q), armature in D, friction as `friction` says.
/// Units and lengths as in [`rnea_into`](crate::rnea_into).
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{
///     gravity_torques_into, lagrange_into, lagrange_mass_matrix_into, robots, velocity_terms_into, Friction, Robot,
///     State, Workspace,
/// };
///
/// // τ = D(q) q̈ + h(q, q̇) + g(q), each term on its own (the Puma has no friction).
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let (q, qd, qdd) = ([0.1, -0.7, 0.4, 1.2, -0.3, 0.8], [0.5, 0.2, -0.4, 1.0, 0.3, -0.6], [1.0, -1.0, 0.5, 2.0, 0.0, 1.0]);
/// let state = State::new(&q, &qd);
/// let (mut tau, mut h, mut g, mut d) = ([0.0; 6], [0.0; 6], [0.0; 6], [0.0; 36]);
/// lagrange_into(&robot, &mut ws, &state, &qdd, Friction::Included, &mut tau)?;
/// velocity_terms_into(&robot, &mut ws, &state, &mut h)?;
/// gravity_torques_into(&robot, &mut ws, &q, &mut g)?;
/// lagrange_mass_matrix_into(&robot, &mut ws, &q, DMatrixViewMut::from_slice(&mut d, 6, 6))?;
/// for i in 0..6 {
///     let d_qdd: f64 = (0..6).map(|k| d[i + 6 * k] * qdd[k]).sum();
///     assert!((tau[i] - (d_qdd + h[i] + g[i])).abs() < 1e-12);
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn lagrange_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    qdd: &[f64],
    friction: Friction,
    tau: &mut [f64],
) -> Result<()> {
    check_state(robot, state, qdd, tau)?;
    let State { q, qd } = *state;
    prepare(robot, ws, q);
    for (i, tau_i) in tau.iter_mut().enumerate() {
        let inertial: f64 = (0..robot.dof()).map(|k| d(robot, ws, i, k) * qdd[k]).sum();
        let velocity: f64 = (0..robot.dof()).map(|k| coriolis(robot, ws, qd, i, k) * qd[k]).sum();
        *tau_i = inertial + velocity + gravity(robot, ws, i);
    }
    add_friction(robot, friction, qd, tau);
    Ok(())
}

/// The mass matrix D(q) (dof × dof, kg·m², kg·m or kg), armature included,
/// by Euler-Lagrange (Uicker's Dᵢₖ, O(n⁴)), into `out`, without allocation:
/// the independent check of [`crba_into`](crate::crba_into), which is the
/// mass matrix the rest of scara uses.
pub fn lagrange_mass_matrix_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    mut out: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    robot.check_len(Quantity::Position, q.len())?;
    robot.check_square(&out)?;
    prepare(robot, ws, q);
    for i in 0..robot.dof() {
        for k in 0..=i {
            let entry = d(robot, ws, i, k);
            out[(i, k)] = entry;
            out[(k, i)] = entry;
        }
    }
    Ok(())
}

/// The Coriolis matrix C(q, q̇) in Christoffel form (Ṁ − 2C skew,
/// C q̇ = h), into `out` (dof × dof), without allocation.
pub fn coriolis_matrix_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    mut out: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    state.check(robot)?;
    robot.check_square(&out)?;
    let State { q, qd } = *state;
    prepare(robot, ws, q);
    for i in 0..robot.dof() {
        for k in 0..robot.dof() {
            out[(i, k)] = coriolis(robot, ws, qd, i, k);
        }
    }
    Ok(())
}

/// The velocity terms h(q, q̇) = Σₖ Σₘ hᵢₖₘ q̇ₖ q̇ₘ (Coriolis and centrifugal,
/// N·m or N, gravity not included) into `out` (length dof), without
/// allocation. Pinocchio's `nonLinearEffects` is h + g: add
/// [`gravity_torques_into`]'s g(q) to compare.
pub fn velocity_terms_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    out: &mut [f64],
) -> Result<()> {
    state.check(robot)?;
    robot.check_len(Quantity::Output, out.len())?;
    let State { q, qd } = *state;
    prepare(robot, ws, q);
    for (i, h_i) in out.iter_mut().enumerate() {
        *h_i = (0..robot.dof()).map(|k| coriolis(robot, ws, qd, i, k) * qd[k]).sum();
    }
    Ok(())
}

/// The gravity torques g(q) (N·m or N; the seed calls them C) into `out` (length dof),
/// without allocation.
pub fn gravity_torques_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    out: &mut [f64],
) -> Result<()> {
    robot.check_len(Quantity::Position, q.len())?;
    robot.check_len(Quantity::Output, out.len())?;
    prepare(robot, ws, q);
    for (i, g_i) in out.iter_mut().enumerate() {
        *g_i = gravity(robot, ws, i);
    }
    Ok(())
}

/// Kinetic energy ½ q̇ᵀ D(q) q̇ (J), armature included.
pub fn kinetic_energy<const N: usize>(robot: &Robot<N>, ws: &mut Workspace<N>, state: &State<'_>) -> Result<f64> {
    state.check(robot)?;
    let State { q, qd } = *state;
    prepare(robot, ws, q);
    let mut energy = 0.0;
    for i in 0..robot.dof() {
        for k in 0..robot.dof() {
            energy += 0.5 * qd[i] * d(robot, ws, i, k) * qd[k];
        }
    }
    Ok(energy)
}

/// Potential energy −Σⱼ mⱼ ḡᵀ ⁰Tⱼ r̄ⱼ (J), zero with every centre of mass at frame 0's origin.
pub fn potential_energy<const N: usize>(robot: &Robot<N>, ws: &mut Workspace<N>, q: &[f64]) -> Result<f64> {
    robot.check_len(Quantity::Position, q.len())?;
    update_poses(robot, ws, q);
    let g = robot.gravity_base();
    let g = Vector4::new(g.x, g.y, g.z, 0.0);
    Ok(robot
        .bodies()
        .iter()
        .enumerate()
        .map(|(j, b)| -g.dot(&(joint_transform(&ws.poses, j) * b.pseudo_inertia.column(3))))
        .sum())
}

#[cfg(feature = "alloc")]
mod allocating {
    use alloc::vec::Vec;
    use nalgebra::DMatrix;

    use crate::error::check_finite_output;

    use super::*;

    /// Inverse dynamics by Euler-Lagrange, friction included, the result
    /// checked finite as [`rnea`](crate::rnea)'s; see [`lagrange_into`].
    pub fn lagrange<const N: usize>(robot: &Robot<N>, state: &State<'_>, qdd: &[f64]) -> Result<Vec<f64>> {
        let mut tau = alloc::vec![0.0; robot.dof()];
        lagrange_into(robot, &mut Workspace::new(), state, qdd, Friction::Included, &mut tau)?;
        check_finite_output(Quantity::Torque, &tau, robot.dof())?;
        Ok(tau)
    }

    /// The mass matrix D(q) by Euler-Lagrange; see [`lagrange_mass_matrix_into`].
    pub fn lagrange_mass_matrix<const N: usize>(robot: &Robot<N>, q: &[f64]) -> Result<DMatrix<f64>> {
        let mut out = DMatrix::zeros(robot.dof(), robot.dof());
        lagrange_mass_matrix_into(robot, &mut Workspace::new(), q, out.as_view_mut())?;
        check_finite_output(Quantity::MassMatrix, out.as_slice(), robot.dof())?;
        Ok(out)
    }

    /// The Coriolis matrix C(q, q̇); see [`coriolis_matrix_into`].
    pub fn coriolis_matrix<const N: usize>(robot: &Robot<N>, state: &State<'_>) -> Result<DMatrix<f64>> {
        let mut out = DMatrix::zeros(robot.dof(), robot.dof());
        coriolis_matrix_into(robot, &mut Workspace::new(), state, out.as_view_mut())?;
        check_finite_output(Quantity::CoriolisMatrix, out.as_slice(), robot.dof())?;
        Ok(out)
    }

    /// The velocity terms h(q, q̇); see [`velocity_terms_into`].
    pub fn velocity_terms<const N: usize>(robot: &Robot<N>, state: &State<'_>) -> Result<Vec<f64>> {
        let mut out = alloc::vec![0.0; robot.dof()];
        velocity_terms_into(robot, &mut Workspace::new(), state, &mut out)?;
        check_finite_output(Quantity::VelocityTerms, &out, robot.dof())?;
        Ok(out)
    }

    /// The gravity torques g(q); see [`gravity_torques_into`].
    pub fn gravity_torques<const N: usize>(robot: &Robot<N>, q: &[f64]) -> Result<Vec<f64>> {
        let mut out = alloc::vec![0.0; robot.dof()];
        gravity_torques_into(robot, &mut Workspace::new(), q, &mut out)?;
        check_finite_output(Quantity::GravityTorques, &out, robot.dof())?;
        Ok(out)
    }
}

#[cfg(feature = "alloc")]
pub use allocating::*;

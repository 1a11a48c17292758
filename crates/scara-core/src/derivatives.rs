//! Analytical derivatives of inverse dynamics, ∂τ/∂q, ∂τ/∂q̇ and ∂τ/∂q̈ = M,
//! in O(n²) by differentiating the Newton-Euler passes written in frame 0
//! (after Carpentier and Mansard, RSS 2018), and from them the derivatives of
//! forward dynamics, in O(n³) (M⁻¹, and its products with the two n × n
//! derivatives), at the q̈ the same passes give (their M and, at q̈ = 0, their
//! bias). Symbols as in [`spatial`](crate::spatial), plus
//!
//! | symbol   | meaning                                                     |
//! |----------|-------------------------------------------------------------|
//! | cⱼ       | a_λ(j) × Sⱼ + v_λ(j) × ψⱼ                                   |
//! | Iᶜ, Bᶜ, Hᶜ, Fᵢ | sums of I, B, h, f over link i and all it carries     |
//! | Pᵢ, Qᵢ   | Iᶜᵢ Sᵢ, and Bᶜᵢ Sᵢ − Sᵢ ×* Hᶜᵢ                               |
//!
//! (so Qᵢ·x = Sᵢ·(Bᶜᵢ x + x ×* Hᶜᵢ), as s·(x ×* h) = −x·(s ×* h)).
//!
//! A joint j moves every link k it carries rigidly: ∂Sₖ/∂qⱼ = Sⱼ × Sₖ,
//! ∂Iₖ/∂qⱼ = Sⱼ ×* Iₖ − Iₖ Sⱼ×, ∂vₖ/∂qⱼ = Sⱼ × vₖ + ψⱼ and ∂aₖ/∂qⱼ =
//! Sⱼ × aₖ + ψⱼ × vₖ + cⱼ, so that ∂fₖ/∂qⱼ = Sⱼ ×* fₖ + Iₖ cⱼ + Bₖ ψⱼ +
//! ψⱼ ×* hₖ; likewise ∂fₖ/∂q̇ⱼ = Bₖ Sⱼ + 2 Iₖ ψⱼ + Sⱼ ×* hₖ. With τᵢ = Sᵢ·Fᵢ:
//!
//! - for j at or below i on i's path to the base (j ⪯ i), the Sⱼ ×* terms
//!   cancel against ∂Sᵢ: ∂τᵢ/∂qⱼ = Pᵢ·cⱼ + Qᵢ·ψⱼ, ∂τᵢ/∂q̇ⱼ = Qᵢ·Sⱼ + 2 Pᵢ·ψⱼ,
//!   Mᵢⱼ = Pᵢ·Sⱼ;
//! - for i strictly below j (i ≺ j), only the links j carries move:
//!   ∂τᵢ/∂qⱼ = Sᵢ·(Sⱼ ×* Fⱼ + Iᶜⱼ cⱼ + Bᶜⱼ ψⱼ + ψⱼ ×* Hᶜⱼ),
//!   ∂τᵢ/∂q̇ⱼ = Sᵢ·(Bᶜⱼ Sⱼ + 2 Iᶜⱼ ψⱼ + Sⱼ ×* Hᶜⱼ), Mᵢⱼ = Sᵢ·Pⱼ;
//! - otherwise (branches of a tree) zero.
//!
//! Friction: the viscous b adds to ∂τᵢ/∂q̇ᵢ. Coulomb friction is constant on
//! either side of q̇ = 0 and jumps there: its derivative is taken as zero
//! everywhere. Armature adds to Mᵢᵢ.

use nalgebra::DMatrixViewMut;

use crate::error::{check_finite_output, Error, Quantity, Result};
use crate::forward::{check_forward_state, cholesky_factor};
use crate::friction::{add_friction, Friction};
use crate::model::{Body, Robot};
use crate::spatial::{Motion, SpatialQuantities};
use crate::spatial_pass::{gravity_acceleration, world_velocities, About};
use crate::state::State;
use crate::workspace::Workspace;

/// The joints strictly below joint i on its path to the base, nearest first.
#[inline]
fn below(bodies: &[Body], i: usize) -> impl Iterator<Item = usize> + '_ {
    core::iter::successors(bodies[i].parent, |&k| bodies[k].parent)
}

/// Each link's hᵢ and Bᵢ, which its velocity alone gives, and the start of
/// [`composites`]' sums, Iᶜᵢ = Iᵢ and Hᶜᵢ = hᵢ (Bᶜᵢ grows from Bᵢ in place).
fn momenta<const N: usize>(s: &mut SpatialQuantities<N>, n: usize) {
    for i in 0..n {
        let (v, inertia) = (s.v[i], s.inertia[i]);
        let momentum = inertia.apply(&v);
        s.momentum[i] = momentum;
        s.composite_momentum[i] = momentum;
        s.composite[i] = inertia;
        s.rate[i] = inertia.rate(&v);
    }
}

/// a_λ(i) and v_λ(i), link i's parent's acceleration and velocity: the
/// base's are `gravity` and zero.
#[inline]
fn parent_motion<const N: usize>(s: &SpatialQuantities<N>, parent: Option<usize>, gravity: Motion) -> (Motion, Motion) {
    match parent {
        Some(p) => (s.a[p], s.v[p]),
        None => (gravity, Motion::ZERO),
    }
}

/// Outward pass at q̈: aᵢ and each link's fᵢ.
fn accelerations<const N: usize>(robot: &Robot<N>, s: &mut SpatialQuantities<N>, qd: &[f64], qdd: &[f64]) {
    let gravity = gravity_acceleration(robot);
    for (i, b) in robot.bodies().iter().enumerate() {
        let (a_parent, _) = parent_motion(s, b.parent, gravity);
        let a = a_parent + s.s[i] * qdd[i] + s.psi[i] * qd[i];
        s.a[i] = a;
        s.force[i] = s.inertia[i].apply(&a) + s.v[i].cross_force(&s.momentum[i]);
    }
}

/// Inward pass of what q̈ does not change: Iᶜ, Bᶜ and Hᶜ from the leaves in,
/// and once link i's composite is whole, the mass matrix's entries
/// Mᵢₖ = Mₖᵢ = Sₖ·Pᵢ for k ⪯ i (armature on the diagonal), each given to
/// `mass(i, k, Mᵢₖ)`; Pᵢ kept for [`entries`]. The sums start from
/// [`momenta`]'s.
fn composites<const N: usize>(robot: &Robot<N>, s: &mut SpatialQuantities<N>, mut mass: impl FnMut(usize, usize, f64)) {
    let bodies = robot.bodies();
    for (i, b) in bodies.iter().enumerate().rev() {
        let (axis, inertia) = (s.s[i], s.composite[i]);
        let p = inertia.apply(&axis);
        s.composite_axis[i] = p;
        mass(i, i, axis.dot(&p) + b.armature);
        for k in below(bodies, i) {
            mass(i, k, s.s[k].dot(&p));
        }
        if let Some(parent) = b.parent {
            let (rate, momentum) = (s.rate[i], s.composite_momentum[i]);
            s.composite[parent] += inertia;
            s.rate[parent] += rate;
            s.composite_momentum[parent] += momentum;
        }
    }
}

/// Inward pass of the forces: each fᵢ becomes Fᵢ, the force on link i from its parent.
fn composite_forces<const N: usize>(robot: &Robot<N>, s: &mut SpatialQuantities<N>) {
    for (i, b) in robot.bodies().iter().enumerate().rev() {
        if let Some(parent) = b.parent {
            let force = s.force[i];
            s.force[parent] += force;
        }
    }
}

/// ∂τ/∂q and ∂τ/∂q̇ from the composites (with their Pᵢ) and the accelerations, into
/// matrices the caller zeroed: for each link i, from the base out, its cᵢ
/// (kept for the links further out), its diagonal entries, then for each
/// k strictly below i on its path, entry (i, k) (j = k ⪯ i) and entry
/// (k, i) (k ≺ j = i). With `friction` included, the viscous b adds to
/// ∂τᵢ/∂q̇ᵢ.
fn entries<const N: usize>(
    robot: &Robot<N>,
    s: &mut SpatialQuantities<N>,
    friction: Friction,
    dtau_dq: &mut DMatrixViewMut<'_, f64>,
    dtau_dqd: &mut DMatrixViewMut<'_, f64>,
) {
    let (bodies, gravity) = (robot.bodies(), gravity_acceleration(robot));
    for (i, b) in bodies.iter().enumerate() {
        let (axis, psi) = (s.s[i], s.psi[i]);
        let (a_parent, v_parent) = parent_motion(s, b.parent, gravity);
        let c = a_parent.cross(&axis) + v_parent.cross(&psi);
        s.c[i] = c;
        let (inertia, rate, momentum, force) = (s.composite[i], s.rate[i], s.composite_momentum[i], s.force[i]);
        let p = s.composite_axis[i];
        let (rate_axis, axis_momentum) = (rate.apply(&axis), axis.cross_force(&momentum));
        let q = rate_axis - axis_momentum;
        let by_q = axis.cross_force(&force) + inertia.apply(&c) + rate.apply(&psi) + psi.cross_force(&momentum);
        let by_qd = rate_axis + inertia.apply(&psi) * 2.0 + axis_momentum;
        let viscous = if friction == Friction::Included { b.friction.viscous } else { 0.0 };
        dtau_dq[(i, i)] = c.dot(&p) + psi.dot(&q);
        dtau_dqd[(i, i)] = axis.dot(&q) + psi.dot(&p) * 2.0 + viscous;
        for k in below(bodies, i) {
            let (s_k, psi_k) = (s.s[k], s.psi[k]);
            dtau_dq[(i, k)] = s.c[k].dot(&p) + psi_k.dot(&q);
            dtau_dqd[(i, k)] = s_k.dot(&q) + psi_k.dot(&p) * 2.0;
            dtau_dq[(k, i)] = s_k.dot(&by_q);
            dtau_dqd[(k, i)] = s_k.dot(&by_qd);
        }
    }
}

/// The derivatives of inverse dynamics ([`rnea_into`](crate::rnea_into)'s τ)
/// at (q, q̇, q̈), without allocation, each into a dof × dof matrix:
/// `dtau_dq` = ∂τ/∂q, `dtau_dqd` = ∂τ/∂q̇ and `m` = ∂τ/∂q̈, the mass matrix
/// (armature included; [`crba_into`](crate::crba_into)'s to rounding).
/// O(dof²). With `friction` included, the viscous coefficients add to
/// ∂τ/∂q̇'s diagonal; Coulomb friction's jump at q̇ = 0 is taken as a zero
/// derivative everywhere.
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if a slice
/// is not dof long or a matrix not dof × dof.
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{rnea_derivatives_into, rnea_into, robots, Friction, Robot, State, Workspace};
///
/// // ∂τ/∂q against central differences of RNEA.
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let (q, qd, qdd) = ([0.1, -0.7, 0.4, 1.2, -0.3, 0.8], [0.5, 0.2, -0.4, 1.0, 0.3, -0.6], [1.0, -1.0, 0.5, 2.0, 0.0, 1.0]);
/// let (mut dq, mut dqd, mut m) = ([0.0; 36], [0.0; 36], [0.0; 36]);
/// rnea_derivatives_into(
///     &robot,
///     &mut ws,
///     &State::new(&q, &qd),
///     &qdd,
///     Friction::Included,
///     DMatrixViewMut::from_slice(&mut dq, 6, 6),
///     DMatrixViewMut::from_slice(&mut dqd, 6, 6),
///     DMatrixViewMut::from_slice(&mut m, 6, 6),
/// )?;
/// let h = 1e-6;
/// for k in 0..6 {
///     let (mut ahead, mut behind, mut tau_ahead, mut tau_behind) = (q, q, [0.0; 6], [0.0; 6]);
///     ahead[k] += h;
///     behind[k] -= h;
///     rnea_into(&robot, &mut ws, &State::new(&ahead, &qd), &qdd, Friction::Included, &mut tau_ahead)?;
///     rnea_into(&robot, &mut ws, &State::new(&behind, &qd), &qdd, Friction::Included, &mut tau_behind)?;
///     for i in 0..6 {
///         assert!(((tau_ahead[i] - tau_behind[i]) / (2.0 * h) - dq[i + 6 * k]).abs() < 1e-6);
///     }
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn rnea_derivatives_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    qdd: &[f64],
    friction: Friction,
    mut dtau_dq: DMatrixViewMut<'_, f64>,
    mut dtau_dqd: DMatrixViewMut<'_, f64>,
    mut m: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    state.check(robot)?;
    robot.check_len(Quantity::Acceleration, qdd.len())?;
    let State { q, qd } = *state;
    for out in [&dtau_dq, &dtau_dqd, &m] {
        robot.check_square(out)?;
    }
    world_velocities(robot, &mut ws.links, &mut ws.poses, &mut ws.spatial, q, qd, About::Reference);
    let s = &mut ws.spatial;
    momenta(s, robot.dof());
    accelerations(robot, s, qd, qdd);
    zero(&mut m);
    composites(robot, s, |i, k, value| (m[(i, k)], m[(k, i)]) = (value, value));
    composite_forces(robot, s);
    zero(&mut dtau_dq);
    zero(&mut dtau_dqd);
    entries(robot, s, friction, &mut dtau_dq, &mut dtau_dqd);
    Ok(())
}

/// The derivatives of forward dynamics at (q, q̇, τ), without allocation,
/// each into a dof × dof matrix: with q̈ = FD(q, q̇, τ), `dqdd_dq` = ∂q̈/∂q
/// = −M⁻¹ ∂τ/∂q and `dqdd_dqd` = ∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇ (the derivatives of
/// inverse dynamics at that q̈, see [`rnea_derivatives_into`]), and `minv` =
/// M⁻¹ = ∂q̈/∂τ. O(dof³).
///
/// q̈ comes from the derivatives' own passes, without a pass of its own:
/// their composites give M (the composite-rigid-body algorithm in frame 0)
/// and their forces at q̈ = 0 the bias b (τᵢ = Sᵢ·Fᵢ), and q̈ = M⁻¹ (τ − b −
/// friction) by M's Cholesky factor L, the q̈ of
/// [`aba_into`](crate::aba_into) and
/// [`forward_dynamics_into`](crate::forward_dynamics_into) to rounding. The
/// forces are then taken again at that q̈, and the same factor gives M⁻¹ =
/// L⁻ᵀ L⁻¹ for the two products.
///
/// # Errors
/// As [`forward_dynamics_into`](crate::forward_dynamics_into).
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{crba_into, forward_dynamics_derivatives_into, robots, Friction, Robot, State, Workspace};
///
/// // ∂q̈/∂τ is the inverse of the mass matrix: M⁻¹ M = 1.
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let (q, qd, tau) = ([0.1, -0.7, 0.4, 1.2, -0.3, 0.8], [0.5, 0.2, -0.4, 1.0, 0.3, -0.6], [1.0; 6]);
/// let (mut dq, mut dqd, mut minv, mut m) = ([0.0; 36], [0.0; 36], [0.0; 36], [0.0; 36]);
/// forward_dynamics_derivatives_into(
///     &robot,
///     &mut ws,
///     &State::new(&q, &qd),
///     &tau,
///     Friction::Included,
///     DMatrixViewMut::from_slice(&mut dq, 6, 6),
///     DMatrixViewMut::from_slice(&mut dqd, 6, 6),
///     DMatrixViewMut::from_slice(&mut minv, 6, 6),
/// )?;
/// crba_into(&robot, &mut ws, &q, DMatrixViewMut::from_slice(&mut m, 6, 6))?;
/// for i in 0..6 {
///     for k in 0..6 {
///         let entry: f64 = (0..6).map(|l| minv[i + 6 * l] * m[l + 6 * k]).sum();
///         assert!((entry - if i == k { 1.0 } else { 0.0 }).abs() < 1e-9);
///     }
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics_derivatives_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    tau: &[f64],
    friction: Friction,
    dqdd_dq: DMatrixViewMut<'_, f64>,
    dqdd_dqd: DMatrixViewMut<'_, f64>,
    minv: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    derivatives_at_forward_dynamics(robot, ws, state, tau, friction, None, dqdd_dq, dqdd_dqd, minv)
}

/// [`forward_dynamics_derivatives_into`] that also gives the q̈ it
/// differentiates at, into `qdd` (dof long): what a model-predictive
/// controller's linearisation needs from one call.
///
/// # Errors
/// As [`forward_dynamics_derivatives_into`], and
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `qdd`
/// is not dof long.
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics_and_derivatives_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    tau: &[f64],
    friction: Friction,
    qdd: &mut [f64],
    dqdd_dq: DMatrixViewMut<'_, f64>,
    dqdd_dqd: DMatrixViewMut<'_, f64>,
    minv: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    derivatives_at_forward_dynamics(robot, ws, state, tau, friction, Some(qdd), dqdd_dq, dqdd_dqd, minv)
}

/// [`forward_dynamics_and_derivatives_into`], q̈ into `qdd` if given, else
/// into the workspace.
#[allow(clippy::too_many_arguments)]
fn derivatives_at_forward_dynamics<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    tau: &[f64],
    friction: Friction,
    qdd: Option<&mut [f64]>,
    mut dqdd_dq: DMatrixViewMut<'_, f64>,
    mut dqdd_dqd: DMatrixViewMut<'_, f64>,
    mut minv: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    let n = robot.dof();
    let qdd = qdd.unwrap_or(ws.qdd.get_mut(..n).unwrap_or_default());
    check_forward_state(robot, state, tau, qdd)?;
    for out in [&dqdd_dq, &dqdd_dqd, &minv] {
        robot.check_square(out)?;
    }
    let State { q, qd } = *state;
    world_velocities(robot, &mut ws.links, &mut ws.poses, &mut ws.spatial, q, qd, About::Reference);
    let (s, mass) = (&mut ws.spatial, &mut ws.mass);
    momenta(s, n);
    // q̈ = M⁻¹ (τ − b − friction), the bias b = S·F the forces at q̈ = 0 give.
    qdd.fill(0.0);
    accelerations(robot, s, qd, qdd);
    for row in &mut mass[..n] {
        row[..n].fill(0.0);
    }
    composites(robot, s, |i, k, value| mass[i][k] = value);
    composite_forces(robot, s);
    add_friction(robot, friction, qd, qdd);
    for (i, accel) in qdd.iter_mut().enumerate() {
        *accel = tau[i] - s.s[i].dot(&s.force[i]) - *accel;
    }
    cholesky_factor(mass, n)?;
    invert_from_factor(mass, n);
    let [bias_free, kept] = &mut ws.columns;
    let bias_free = &mut bias_free[..n];
    bias_free.copy_from_slice(qdd);
    for (accel, minv_i) in qdd.iter_mut().zip(mass.iter()) {
        *accel = dot(&minv_i[..n], bias_free);
    }
    check_finite_output(Quantity::Acceleration, qdd, n)?;
    // The forces at that q̈, and the derivatives of τ there.
    accelerations(robot, s, qd, qdd);
    composite_forces(robot, s);
    zero(&mut dqdd_dq);
    zero(&mut dqdd_dqd);
    entries(robot, s, friction, &mut dqdd_dq, &mut dqdd_dqd);
    for (k, mut column) in minv.column_iter_mut().enumerate() {
        column.as_mut_slice().copy_from_slice(&mass[k][..n]);
    }
    // Finite inputs can still overflow.
    let overflowed = mass[..n].iter().position(|row| !finite(&row[..n]));
    if overflowed.is_none() {
        negated_products(mass, &mut dqdd_dq, &mut dqdd_dqd, [bias_free, &mut kept[..n]]);
    }
    let overflowed =
        overflowed.or_else(|| first_column_not_finite(&dqdd_dq)).or_else(|| first_column_not_finite(&dqdd_dqd));
    match overflowed {
        Some(joint) => Err(Error::NonFinite { joint: Some(joint), quantity: Quantity::Acceleration }),
        None => Ok(()),
    }
}

/// Zeroes `m` a column at a time (nalgebra's element iterator steps a
/// stride for each element).
#[inline]
fn zero(m: &mut DMatrixViewMut<'_, f64>) {
    for mut column in m.column_iter_mut() {
        column.as_mut_slice().fill(0.0);
    }
}

/// Whether every value is finite, checked without a branch per value.
#[inline]
fn finite(values: &[f64]) -> bool {
    values.iter().fold(true, |finite, v| finite & v.is_finite())
}

/// Overwrites M's Cholesky factor L in `a[..n][..n]` with M⁻¹ = L⁻ᵀ L⁻¹:
/// U = L⁻¹ beside L ([`invert_lower`]: Uᵀ in the upper triangle), then
/// (M⁻¹)ᵢₖ = Σₗ₌ᵢ..ₙ Uₗᵢ Uₗₖ for k ≤ i, rows i and k of Uᵀ from column i on
/// dotted (both contiguous), row by row from the first, into the lower
/// triangle L no longer needs and the diagonal last (the sums read Uᵀ at
/// and right of column i alone), and mirrored into the upper: row i is
/// then also column i.
fn invert_from_factor<const N: usize>(a: &mut [[f64; N]; N], n: usize) {
    invert_lower(a, n);
    for i in 0..n {
        for k in 0..=i {
            a[i][k] = dot(&a[i][i..n], &a[k][i..n]);
        }
    }
    for i in 1..n {
        let (above, below) = a.split_at_mut(i);
        for (k, row_k) in above.iter_mut().enumerate() {
            row_k[i] = below[0][k];
        }
    }
}

/// Writes the inverse U = L⁻¹ of the lower-triangular L in `a[..n][..n]`
/// beside it: Uᵢᵢ = 1 / Lᵢᵢ on the diagonal first, then Uᵢⱼ (i > j)
/// transposed into the upper triangle, at `a[j][i]`, L's strict lower
/// triangle left as it was. From L U = 1, going down each column j of U,
/// Uᵢⱼ = −(Σₖ₌ⱼ..ᵢ₋₁ Lᵢₖ Uₖⱼ) Uᵢᵢ: row i of L dotted with row j of Uᵀ
/// (both contiguous), whose entries up to column i are already written.
fn invert_lower<const N: usize>(a: &mut [[f64; N]; N], n: usize) {
    for (i, row) in a[..n].iter_mut().enumerate() {
        row[i] = 1.0 / row[i];
    }
    for j in 0..n {
        for i in j + 1..n {
            a[j][i] = -dot(&a[i][j..i], &a[j][j..i]) * a[i][i];
        }
    }
}

/// X ← −M⁻¹ X and Y ← −M⁻¹ Y, column j of the one beside column j of the
/// other, with the symmetric M⁻¹ in `minv` (so that its row l is its
/// column l), the two old columns copied to `columns` (dof long each)
/// first. Rows go four at a time: their new entries are sums of M⁻¹'s
/// columns weighted by the old columns' entries, kept in registers and in
/// SIMD lanes until all are added, the two matrices' sums side by side (so
/// that each addition waits on no other, and each load of M⁻¹ serves
/// both). The rows after the last four (dof not a multiple of four) are
/// rows of M⁻¹ dotted with the old columns.
fn negated_products<const N: usize>(
    minv: &[[f64; N]; N],
    x: &mut DMatrixViewMut<'_, f64>,
    y: &mut DMatrixViewMut<'_, f64>,
    columns: [&mut [f64]; 2],
) {
    let [old_x, old_y] = columns;
    let n = old_x.len();
    let blocks = n / 4;
    for (mut x_j, mut y_j) in x.column_iter_mut().zip(y.column_iter_mut()) {
        let (x_j, y_j) = (x_j.as_mut_slice(), y_j.as_mut_slice());
        old_x.copy_from_slice(x_j);
        old_y.copy_from_slice(y_j);
        let out = x_j.chunks_exact_mut(4).zip(y_j.chunks_exact_mut(4));
        for (block, (out_x, out_y)) in out.enumerate() {
            let rows = 4 * block..4 * block + 4;
            let (mut sums_x, mut sums_y) = ([0.0; 4], [0.0; 4]);
            for ((minv_l, &weight_x), &weight_y) in minv.iter().zip(&*old_x).zip(&*old_y) {
                for ((sum_x, sum_y), m) in sums_x.iter_mut().zip(&mut sums_y).zip(&minv_l[rows.clone()]) {
                    *sum_x += m * weight_x;
                    *sum_y += m * weight_y;
                }
            }
            for (out, sums) in [(out_x, sums_x), (out_y, sums_y)] {
                for (x_ij, sum) in out.iter_mut().zip(sums) {
                    *x_ij = -sum;
                }
            }
        }
        for i in 4 * blocks..n {
            x_j[i] = -dot(&minv[i][..n], old_x);
            y_j[i] = -dot(&minv[i][..n], old_y);
        }
    }
}

/// The first column of `x` with a value that is not finite.
fn first_column_not_finite(x: &DMatrixViewMut<'_, f64>) -> Option<usize> {
    x.column_iter().position(|column| !finite(column.as_slice()))
}

/// a·b in four partial sums, which run in SIMD lanes and side by side (a
/// single sum adds one term at a time, each waiting for the last).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4.remainder().iter().zip(b4.remainder()).map(|(x, y)| x * y).sum();
    let sums = a4.zip(b4).fold([0.0; 4], |mut sums, (x, y)| {
        for k in 0..4 {
            sums[k] += x[k] * y[k];
        }
        sums
    });
    (sums[0] + sums[1]) + (sums[2] + sums[3]) + tail
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forward::cholesky_factor;

    /// Capacity of the test matrices: every dof up to it leaves each
    /// remainder of dof mod 4 for the products' last rows.
    const CAP: usize = 9;

    /// A symmetric positive definite n × n matrix (Gᵀ G + 1 for a G of
    /// numbers from a fixed sequence) and two other n × n matrices, column-major.
    fn matrices(n: usize) -> ([[f64; CAP]; CAP], [[f64; CAP * CAP]; 2]) {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let g: [[f64; CAP]; CAP] = core::array::from_fn(|_| core::array::from_fn(|_| next()));
        let mut m = [[0.0; CAP]; CAP];
        for i in 0..n {
            for k in 0..n {
                m[i][k] = (0..n).map(|l| g[l][i] * g[l][k]).sum::<f64>() + if i == k { 1.0 } else { 0.0 };
            }
        }
        let others = core::array::from_fn(|_| core::array::from_fn(|_| next() * 10.0));
        (m, others)
    }

    /// M⁻¹ from the factor is M's inverse, symmetric to the bit, and the
    /// products with it are −M⁻¹ X and −M⁻¹ Y summed plainly, for every dof
    /// up to the capacity.
    #[test]
    fn the_inverse_and_its_products_for_every_remainder_of_four() {
        for n in 1..=CAP {
            let (m, [mut x, mut y]) = matrices(n);
            let (x0, y0) = (x, y);
            let mut minv = m;
            cholesky_factor(&mut minv, n).unwrap();
            invert_from_factor(&mut minv, n);
            for (i, row) in minv[..n].iter().enumerate() {
                for k in 0..n {
                    assert_eq!(row[k].to_bits(), minv[k][i].to_bits(), "dof {n}: ({i}, {k})");
                    let identity: f64 = (0..n).map(|l| row[l] * m[l][k]).sum();
                    let expected = if i == k { 1.0 } else { 0.0 };
                    assert!((identity - expected).abs() < 1e-12, "dof {n}: (M⁻¹ M)[{i}, {k}] = {identity}");
                }
            }
            let mut columns = [[0.0; CAP]; 2];
            let [first, second] = &mut columns;
            let (mut x_view, mut y_view) =
                (DMatrixViewMut::from_slice(&mut x, n, n), DMatrixViewMut::from_slice(&mut y, n, n));
            negated_products(&minv, &mut x_view, &mut y_view, [&mut first[..n], &mut second[..n]]);
            for (product, before) in [(&x, &x0), (&y, &y0)] {
                for j in 0..n {
                    for i in 0..n {
                        let plain: f64 = -(0..n).map(|l| minv[i][l] * before[l + n * j]).sum::<f64>();
                        let scale = (0..n).map(|l| (minv[i][l] * before[l + n * j]).abs()).sum::<f64>();
                        assert!((product[i + n * j] - plain).abs() <= 1e-14 * scale, "dof {n}: ({i}, {j})");
                    }
                }
            }
        }
    }
}

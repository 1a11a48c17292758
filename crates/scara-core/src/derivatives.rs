//! Analytical derivatives of inverse dynamics, ∂τ/∂q, ∂τ/∂q̇ and ∂τ/∂q̈ = M,
//! in O(n²) by differentiating the Newton-Euler passes written in frame 0
//! (after Carpentier and Mansard, RSS 2018), and from them the derivatives of
//! forward dynamics, in O(n³) (M⁻¹, and its products with the two n × n
//! derivatives). Symbols as in [`spatial`](crate::spatial), plus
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

use crate::aba::aba_into;
use crate::error::{Error, Quantity, Result};
use crate::forward::cholesky_factor;
use crate::friction::Friction;
use crate::model::Robot;
use crate::spatial::{Motion, SpatialQuantities};
use crate::spatial_pass::{gravity_acceleration, world_velocities, About};
use crate::state::State;
use crate::workspace::Workspace;

/// Outward pass: aᵢ, cᵢ, and each link's hᵢ, fᵢ and Bᵢ, which start the
/// composites of the inward pass.
fn outward<const N: usize>(robot: &Robot<N>, s: &mut SpatialQuantities<N>, qd: &[f64], qdd: &[f64]) {
    let gravity = gravity_acceleration(robot);
    for (i, b) in robot.bodies().iter().enumerate() {
        let (a_parent, v_parent) = match b.parent {
            Some(p) => (s.a[p], s.v[p]),
            None => (gravity, Motion::ZERO),
        };
        let (axis, psi, v, inertia) = (s.s[i], s.psi[i], s.v[i], s.inertia[i]);
        let a = a_parent + axis * qdd[i] + psi * qd[i];
        s.a[i] = a;
        s.c[i] = a_parent.cross(&axis) + v_parent.cross(&psi);
        let h = inertia.apply(&v);
        s.momentum[i] = h;
        s.force[i] = inertia.apply(&a) + v.cross_force(&h);
        s.rate[i] = inertia.rate(&v);
    }
}

/// Inward pass: the composites from the leaves in, and the three matrices:
/// once link i's composite is whole, its diagonal entries, then for each k
/// strictly below i on its path, entry (i, k) (j = k ⪯ i) and entry (k, i)
/// (k ≺ j = i), M's two being the same Sₖ·Pᵢ.
fn inward<const N: usize>(
    robot: &Robot<N>,
    s: &mut SpatialQuantities<N>,
    dtau_dq: &mut DMatrixViewMut<'_, f64>,
    dtau_dqd: &mut DMatrixViewMut<'_, f64>,
    m: &mut DMatrixViewMut<'_, f64>,
) {
    let bodies = robot.bodies();
    for (i, b) in bodies.iter().enumerate().rev() {
        let (axis, psi, c) = (s.s[i], s.psi[i], s.c[i]);
        let (inertia, rate, momentum, force) = (s.inertia[i], s.rate[i], s.momentum[i], s.force[i]);
        let p = inertia.apply(&axis);
        let (rate_axis, axis_momentum) = (rate.apply(&axis), axis.cross_force(&momentum));
        let q = rate_axis - axis_momentum;
        let by_q = axis.cross_force(&force) + inertia.apply(&c) + rate.apply(&psi) + psi.cross_force(&momentum);
        let by_qd = rate_axis + inertia.apply(&psi) * 2.0 + axis_momentum;
        dtau_dq[(i, i)] = c.dot(&p) + psi.dot(&q);
        dtau_dqd[(i, i)] = axis.dot(&q) + psi.dot(&p) * 2.0;
        m[(i, i)] = axis.dot(&p);
        let mut j = b.parent;
        while let Some(k) = j {
            let (s_k, psi_k) = (s.s[k], s.psi[k]);
            dtau_dq[(i, k)] = s.c[k].dot(&p) + psi_k.dot(&q);
            dtau_dqd[(i, k)] = s_k.dot(&q) + psi_k.dot(&p) * 2.0;
            dtau_dq[(k, i)] = s_k.dot(&by_q);
            dtau_dqd[(k, i)] = s_k.dot(&by_qd);
            let m_ik = s_k.dot(&p);
            m[(i, k)] = m_ik;
            m[(k, i)] = m_ik;
            j = bodies[k].parent;
        }
        if let Some(parent) = b.parent {
            s.inertia[parent] += inertia;
            s.rate[parent] += rate;
            s.momentum[parent] += momentum;
            s.force[parent] += force;
        }
    }
}

/// The three matrices of [`rnea_derivatives_into`] at (q̇, q̈), once
/// [`world_velocities`] has left the frame-0 pass at (q, q̇) in `s`.
#[allow(clippy::too_many_arguments)]
fn derivative_passes<const N: usize>(
    robot: &Robot<N>,
    s: &mut SpatialQuantities<N>,
    qd: &[f64],
    qdd: &[f64],
    friction: Friction,
    dtau_dq: &mut DMatrixViewMut<'_, f64>,
    dtau_dqd: &mut DMatrixViewMut<'_, f64>,
    m: &mut DMatrixViewMut<'_, f64>,
) {
    dtau_dq.fill(0.0);
    dtau_dqd.fill(0.0);
    m.fill(0.0);
    outward(robot, s, qd, qdd);
    inward(robot, s, dtau_dq, dtau_dqd, m);
    for (i, b) in robot.bodies().iter().enumerate() {
        m[(i, i)] += b.armature;
        if friction == Friction::Included {
            dtau_dqd[(i, i)] += b.friction.viscous;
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
    derivative_passes(robot, &mut ws.spatial, qd, qdd, friction, &mut dtau_dq, &mut dtau_dqd, &mut m);
    Ok(())
}

/// The derivatives of forward dynamics at (q, q̇, τ), without allocation,
/// each into a dof × dof matrix: with q̈ = FD(q, q̇, τ) (by
/// [`aba_into`](crate::aba_into)), `dqdd_dq` = ∂q̈/∂q = −M⁻¹ ∂τ/∂q and
/// `dqdd_dqd` = ∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇ (the derivatives of inverse dynamics at
/// that q̈, see [`rnea_derivatives_into`]), and `minv` = M⁻¹ = ∂q̈/∂τ.
/// M⁻¹ = L⁻ᵀ L⁻¹ from M's Cholesky factor L, then multiplies.
/// O(dof³).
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
    let mut qdd = [0.0; N];
    let qdd = qdd.get_mut(..robot.dof()).unwrap_or_default();
    forward_dynamics_and_derivatives_into(robot, ws, state, tau, friction, qdd, dqdd_dq, dqdd_dqd, minv)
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
    mut dqdd_dq: DMatrixViewMut<'_, f64>,
    mut dqdd_dqd: DMatrixViewMut<'_, f64>,
    mut minv: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    let n = robot.dof();
    robot.check_len(Quantity::Torque, tau.len())?;
    robot.check_len(Quantity::Acceleration, qdd.len())?;
    aba_into(robot, ws, state, tau, friction, qdd)?;
    let State { q, qd } = *state;
    for out in [&dqdd_dq, &dqdd_dqd, &minv] {
        robot.check_square(out)?;
    }
    // ABA takes each link about its own joint; the derivatives, all about one point.
    world_velocities(robot, &mut ws.links, &mut ws.poses, &mut ws.spatial, q, qd, About::Reference);
    let s = &mut ws.spatial;
    derivative_passes(robot, s, qd, qdd, friction, &mut dqdd_dq, &mut dqdd_dqd, &mut minv);
    for (i, row) in ws.mass[..n].iter_mut().enumerate() {
        for (k, value) in row[..=i].iter_mut().enumerate() {
            *value = minv[(i, k)];
        }
    }
    cholesky_factor(&mut ws.mass, n)?;
    invert_lower(&mut ws.mass, n);
    // M⁻¹ = L⁻ᵀ L⁻¹, symmetric: row i is also column i.
    let y = &ws.mass;
    for i in 0..n {
        for k in 0..=i {
            let value = (i..n).map(|l| y[l][i] * y[l][k]).sum::<f64>();
            (minv[(i, k)], minv[(k, i)]) = (value, value);
        }
    }
    // L⁻¹ is spent: M⁻¹'s rows (its columns) go where it was, as plain arrays.
    for (i, row) in ws.mass[..n].iter_mut().enumerate() {
        for (k, value) in row[..n].iter_mut().enumerate() {
            *value = minv[(i, k)];
        }
    }
    negated_product(&ws.mass, &mut dqdd_dq, n);
    negated_product(&ws.mass, &mut dqdd_dqd, n);
    // Finite inputs can still overflow.
    for matrix in [&dqdd_dq, &dqdd_dqd, &minv] {
        if let Some(at) = matrix.iter().position(|v: &f64| !v.is_finite()) {
            return Err(Error::NonFinite { joint: Some(at / n), quantity: Quantity::Acceleration });
        }
    }
    Ok(())
}

/// Overwrites the lower-triangular L in `a[..n][..n]` with L⁻¹, row by row
/// from the last: from L⁻¹ L = 1, (L⁻¹)ᵢⱼ = −Σₖ₌ⱼ₊₁..ᵢ (L⁻¹)ᵢₖ Lₖⱼ / Lⱼⱼ,
/// which reads only row i's new entries and earlier rows' old ones.
fn invert_lower<const N: usize>(a: &mut [[f64; N]; N], n: usize) {
    for i in (0..n).rev() {
        a[i][i] = 1.0 / a[i][i];
        for j in (0..i).rev() {
            let sum = (j + 1..=i).map(|k| a[i][k] * a[k][j]).sum::<f64>();
            a[i][j] = -sum / a[j][j];
        }
    }
}

/// X ← −M⁻¹ X, column by column, with the symmetric M⁻¹ in `minv` (so
/// that its row l is its column l): each new column is the sum of M⁻¹'s
/// columns weighted by the old column's entries, a sum of whole columns that
/// runs in SIMD lanes (a dot product per entry would add one term at a time).
fn negated_product<const N: usize>(minv: &[[f64; N]; N], x: &mut DMatrixViewMut<'_, f64>, n: usize) {
    let mut column = [0.0; N];
    for mut x_j in x.column_iter_mut() {
        let (column, x_j) = (&mut column[..n], x_j.as_mut_slice());
        column.copy_from_slice(x_j);
        x_j.fill(0.0);
        for (minv_l, &weight) in minv.iter().zip(column.iter()) {
            for (x_ij, minv_il) in x_j.iter_mut().zip(&minv_l[..n]) {
                *x_ij -= minv_il * weight;
            }
        }
    }
}

//! Joint friction, the one part of τ that a call may leave out.
//!
//! Armature (reflected rotor inertia) is not here: it belongs to the rigid
//! model, as Pinocchio's `model.armature` does, and every algorithm includes
//! it (see [`Body::armature`](crate::model::Body)).

use crate::model::Robot;

/// Whether an inverse- or forward-dynamics call includes the joints'
/// friction (viscous b·q̇ and Coulomb, the joint's and its drive's) or
/// leaves it out.
/// Armature is part of the rigid model and is always included, so with
/// either value τ(q, 0, eᵢ) − τ(q, 0, 0) is column i of the mass matrix D(q).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Friction {
    /// τ includes every joint's viscous and Coulomb friction.
    #[default]
    Included,
    /// τ without friction.
    Excluded,
}

/// The Coulomb torque at speed `v`: `coulomb[0]` moving forward,
/// `coulomb[1]` (signed, ≤ 0) moving back, nothing at rest. Written as two
/// selections and a sum, so that it compiles without a branch: the sign of
/// measured or sampled speeds is random, and a branch on it is mispredicted
/// half the time.
#[inline(always)]
pub(crate) fn coulomb(v: f64, coulomb: [f64; 2]) -> f64 {
    let forward = if v > 0.0 { coulomb[0] } else { 0.0 };
    let back = if v < 0.0 { coulomb[1] } else { 0.0 };
    forward + back
}

/// Adds each joint's friction torque, its own and its drive's reflected
/// (see [`Joint::total_friction`](crate::model::Joint::total_friction)),
/// to `tau` when `friction` says so and some joint has friction.
#[inline(always)]
pub(crate) fn add_friction<const N: usize>(robot: &Robot<N>, friction: Friction, qd: &[f64], tau: &mut [f64]) {
    if friction == Friction::Excluded || robot.frictionless() {
        return;
    }
    for (i, body) in robot.bodies().iter().enumerate() {
        tau[i] += body.friction.viscous * qd[i] + coulomb(qd[i], body.friction.coulomb);
    }
}

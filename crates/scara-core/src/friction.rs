//! Joint friction, the one part of τ that a call may leave out.
//!
//! Armature (reflected rotor inertia) is not here: it belongs to the rigid
//! model, as Pinocchio's `model.armature` does, and every algorithm includes
//! it (see [`Body::armature`](crate::model::Body)).

use crate::model::Robot;

/// Whether an inverse- or forward-dynamics call includes the joints'
/// friction (viscous b·q̇ and Coulomb f_c·sign(q̇)) or leaves it out.
/// Armature is part of the rigid model and is always included, so with
/// either value τ(q, 0, eᵢ) − τ(q, 0, 0) is column i of the mass matrix D(q).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Friction {
    /// τ includes b·q̇ + f_c·sign(q̇) for every joint.
    #[default]
    Included,
    /// τ without friction.
    Excluded,
}

/// The sign of a velocity for Coulomb friction, 0 at rest.
fn sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Adds each joint's friction torque to `tau` when `friction` says so.
pub(crate) fn add_friction<const N: usize>(robot: &Robot<N>, friction: Friction, qd: &[f64], tau: &mut [f64]) {
    if friction == Friction::Excluded {
        return;
    }
    for (i, joint) in robot.joints().iter().enumerate() {
        tau[i] += joint.friction.viscous * qd[i] + joint.friction.coulomb * sign(qd[i]);
    }
}

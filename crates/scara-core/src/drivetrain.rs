//! Joint friction and reflected rotor inertia: the drive's share of τ.
//!
//! Every inverse-dynamics method adds the same terms, from this one place.

use crate::model::Robot;

/// Whether an inverse- or forward-dynamics call includes the joints'
/// drivetrain (viscous and Coulomb friction, armature) or only the rigid
/// bodies. The mass matrix calls always include the armature, as
/// Pinocchio's do: with `Excluded`, τ(q, 0, eᵢ) − τ(q, 0, 0) is D(q)'s
/// column less the armature.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Drivetrain {
    /// τ includes b·q̇ + f_c·sign(q̇) + armature·q̈ for every joint.
    #[default]
    Included,
    /// τ of the rigid bodies alone.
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

/// Adds each joint's drivetrain terms to `tau` when `drivetrain` says so.
pub(crate) fn add_drivetrain<const N: usize>(
    robot: &Robot<N>,
    drivetrain: Drivetrain,
    qd: &[f64],
    qdd: &[f64],
    tau: &mut [f64],
) {
    if drivetrain == Drivetrain::Excluded {
        return;
    }
    for (i, joint) in robot.joints().iter().enumerate() {
        tau[i] += joint.armature * qdd[i] + joint.friction.viscous * qd[i] + joint.friction.coulomb * sign(qd[i]);
    }
}

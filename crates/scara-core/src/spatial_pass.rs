//! The outward pass that the frame-0 algorithms share: every joint frame's
//! pose, Sᵢ, vᵢ, ψᵢ and each link's spatial inertia, in frame 0 (symbols as
//! in [`spatial`](crate::spatial)).

use nalgebra::Vector3;

use crate::kinematics::update_world_poses;
use crate::model::{shift, JointType, Robot};
use crate::spatial::{Inertia, Motion, SpatialQuantities};
use crate::workspace::{JointPoses, LinkQuantities};

/// Sᵢ of a joint of `kind` whose frame sits at `origin` (from the point it
/// is taken about) with z axis `z`.
#[inline]
fn motion_subspace(kind: JointType, origin: &Vector3<f64>, z: Vector3<f64>) -> Motion {
    match kind {
        JointType::Revolute => Motion { w: z, v: origin.cross(&z) },
        JointType::Prismatic => Motion { w: Vector3::zeros(), v: z },
    }
}

/// The point each link's spatial quantities are taken about, their axes
/// frame 0's in either case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum About {
    /// One point for all, the reference point: composites add without
    /// transforms (the derivatives).
    Reference,
    /// Each link's own joint origin: a subtree's inertia about its joint
    /// carries no terms in its distance from the base, so the
    /// articulated-body algorithm's subtractions lose no digits to it.
    JointOrigins,
}

/// Outward pass in frame 0 at (q, q̇): every joint frame's pose
/// ([`update_world_poses`], origins from the reference point), and Sᵢ, vᵢ,
/// ψᵢ and link i's spatial inertia Iᵢ about the point `about` says.
pub(crate) fn world_velocities<const N: usize>(
    robot: &Robot<N>,
    frames: &mut LinkQuantities<N, f64>,
    poses: &mut JointPoses<N>,
    s: &mut SpatialQuantities<N>,
    q: &[f64],
    qd: &[f64],
    about: About,
) {
    update_world_poses(robot, frames, poses, q);
    let point = |origin: &Vector3<f64>| match about {
        About::Reference => Vector3::zeros(),
        About::JointOrigins => *origin,
    };
    for (i, b) in robot.bodies().iter().enumerate() {
        let (rotation, origin) = (poses.rotation[i], poses.origin[i]);
        let (v_parent, parent_point) = match b.parent {
            Some(p) => (s.v[p], point(&poses.origin[p])),
            None => (Motion::ZERO, Vector3::zeros()),
        };
        let here = point(&origin);
        // The parent's velocity about this link's point, and the joint's axis from it.
        let v_parent = v_parent.shifted(&(here - parent_point));
        let axis = motion_subspace(b.kind, &(origin - here), rotation.column(2).into_owned());
        s.s[i] = axis;
        s.v[i] = v_parent + axis * qd[i];
        s.psi[i] = v_parent.cross(&axis);
        // Link i: centre c = R·Pc + o from the point, inertia about the centre R I Rᵀ.
        let com = rotation * b.com + (origin - here);
        s.inertia[i] = Inertia {
            mass: b.mass,
            first_moment: com * b.mass,
            about_origin: rotation * b.inertia * rotation.transpose() + shift(b.mass, &com),
        };
    }
}

/// The base's spatial acceleration that stands in for gravity, (0, −g), frame 0.
pub(crate) fn gravity_acceleration<const N: usize>(robot: &Robot<N>) -> Motion {
    Motion { w: Vector3::zeros(), v: -robot.gravity_base() }
}

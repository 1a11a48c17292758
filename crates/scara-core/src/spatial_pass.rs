//! The outward pass that the frame-0 algorithms share: every joint frame's
//! pose, Sᵢ, vᵢ, ψᵢ and each link's spatial inertia, in frame 0 (symbols as
//! in [`spatial`](crate::spatial)).

use nalgebra::{Matrix3, Vector3};

use crate::kinematics::update_joint_transforms;
use crate::model::{JointType, Robot};
use crate::spatial::{Inertia, Motion, SpatialQuantities};
use crate::workspace::LinkQuantities;

/// Sᵢ of a joint of `kind` whose frame sits at `origin` (from the point it
/// is taken about) with z axis `z`.
fn motion_subspace(kind: JointType, origin: &Vector3<f64>, z: Vector3<f64>) -> Motion {
    match kind {
        JointType::Revolute => Motion { w: z, v: origin.cross(&z) },
        JointType::Prismatic => Motion { w: Vector3::zeros(), v: z },
    }
}

/// The point the frame-0 quantities are taken about: the first joint
/// frame's origin at q = 0. Moments and inertias about a point far from the
/// links (a robot mounted metres from frame 0's origin) would carry terms
/// in the square of that distance and lose as many digits to rounding.
fn reference_point<const N: usize>(robot: &Robot<N>) -> Vector3<f64> {
    robot.bodies().first().map_or(Vector3::zeros(), |b| b.translation)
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

/// Outward pass in frame 0 at (q, q̇): every joint frame's pose (its origin
/// from the reference point), and Sᵢ, vᵢ, ψᵢ and link i's spatial inertia
/// Iᵢ about the point `about` says.
pub(crate) fn world_velocities<const N: usize>(
    robot: &Robot<N>,
    frames: &mut LinkQuantities<N, f64>,
    s: &mut SpatialQuantities<N>,
    q: &[f64],
    qd: &[f64],
    about: About,
) {
    update_joint_transforms(robot, frames, q);
    let reference = reference_point(robot);
    let point = |origin: &Vector3<f64>| match about {
        About::Reference => Vector3::zeros(),
        About::JointOrigins => *origin,
    };
    for (i, b) in robot.bodies().iter().enumerate() {
        let (rotation, origin, v_parent, parent_point) = match b.parent {
            Some(p) => {
                let origin = s.origin[p] + s.rotation[p] * frames.p[i];
                (s.rotation[p] * frames.r[i], origin, s.v[p], point(&s.origin[p]))
            }
            None => (frames.r[i], frames.p[i] - reference, Motion::ZERO, Vector3::zeros()),
        };
        let here = point(&origin);
        // The parent's velocity about this link's point, and the joint's axis from it.
        let v_parent = v_parent.shifted(&(here - parent_point));
        let axis = motion_subspace(b.kind, &(origin - here), rotation.column(2).into_owned());
        s.rotation[i] = rotation;
        s.origin[i] = origin;
        s.s[i] = axis;
        s.v[i] = v_parent + axis * qd[i];
        s.psi[i] = v_parent.cross(&axis);
        // Link i: centre c = R·Pc + o from the point, inertia about the centre R I Rᵀ.
        let com = rotation * b.com + (origin - here);
        let shift = (Matrix3::identity() * com.norm_squared() - com * com.transpose()) * b.mass;
        s.inertia[i] = Inertia {
            mass: b.mass,
            first_moment: com * b.mass,
            about_origin: rotation * b.inertia * rotation.transpose() + shift,
        };
    }
}

/// The base's spatial acceleration that stands in for gravity, (0, −g), frame 0.
pub(crate) fn gravity_acceleration<const N: usize>(robot: &Robot<N>) -> Motion {
    Motion { w: Vector3::zeros(), v: -robot.gravity_base() }
}

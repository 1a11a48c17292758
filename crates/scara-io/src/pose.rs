//! Poses as robot files write them (xyz, rpy) and the folding of a joint axis
//! into the joint's placement, shared by the TOML and URDF readers and the writers.

use scara_core::nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use scara_core::{Joint, JointType};

/// The pose of translation `xyz` and URDF roll-pitch-yaw `rpy` (R = Rz(yaw)·Ry(pitch)·Rx(roll)).
pub(crate) fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

/// The translation and URDF roll-pitch-yaw of a pose.
pub(crate) fn to_xyz_rpy(pose: &Isometry3<f64>) -> ([f64; 3], [f64; 3]) {
    let t = pose.translation.vector;
    let (r, p, y) = pose.rotation.euler_angles();
    ([t.x, t.y, t.z], [r, p, y])
}

/// The rotation that takes the z axis to `axis` (a unit vector): the
/// smallest one, or a half turn about x when `axis` is −z.
fn z_to(axis: &Unit<Vector3<f64>>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(&Vector3::z(), axis)
        .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI))
}

/// A joint whose child link frame sits at `origin` in its parent's link frame
/// and turns about (or slides along) `axis`, given in the child link frame,
/// as URDF describes joints. The axis is folded into the placement, so that
/// the joint frame's z is the axis, and out again by the link frame.
/// `None` if the axis has no direction.
pub(crate) fn axis_joint(kind: JointType, origin: Isometry3<f64>, axis: Vector3<f64>) -> Option<Joint> {
    let norm = axis.norm();
    if !(norm > 1e-12 && norm.is_finite()) {
        return None;
    }
    let fold = Isometry3::from_parts(Translation3::identity(), z_to(&Unit::new_normalize(axis)));
    let mut joint = Joint::new(kind, origin * fold);
    joint.link_frame = fold.inverse();
    Some(joint)
}

//! Poses as robot files write them (xyz, rpy) and the folding of a joint axis
//! into the joint's placement, shared by the TOML and URDF readers and the writers.

use scara_core::nalgebra::{Isometry3, Matrix3, Quaternion, Translation3, Unit, UnitQuaternion, Vector3};
use scara_core::{Joint, JointType};

use crate::error::short_number;

/// The pose of translation `xyz` and URDF roll-pitch-yaw `rpy` (R = Rz(yaw)·Ry(pitch)·Rx(roll)).
pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

/// The translation and URDF roll-pitch-yaw of a pose: the angles of
/// [`exact_rpy`] where there are such, else the computed angles, which
/// rebuild it to rounding.
pub(crate) fn to_xyz_rpy(pose: &Isometry3<f64>) -> ([f64; 3], [f64; 3]) {
    let t = pose.translation.vector;
    let exact = exact_rpy(&pose.rotation);
    ([t.x, t.y, t.z], exact.unwrap_or_else(|| rpy(&pose.rotation.to_rotation_matrix().into_inner())))
}

/// URDF roll-pitch-yaw angles that [`from_xyz_rpy`] turns back into this
/// very rotation, bit for bit, where angles a few units in the last place
/// from the computed ones do (so that a pose read from a file, written and
/// read again is the same pose); `None` for the rotations (about one in ten
/// at random) that no three floats rebuild exactly.
pub(crate) fn exact_rpy(rotation: &UnitQuaternion<f64>) -> Option<[f64; 3]> {
    let estimate = rpy(&rotation.to_rotation_matrix().into_inner());
    // As the file holds them: a written −0 reads back as 0.
    let rebuilds = |[r, p, y]: [f64; 3]| UnitQuaternion::from_euler_angles(r + 0.0, p + 0.0, y + 0.0) == *rotation;
    if rebuilds(estimate) {
        return Some(estimate);
    }
    let [r, p, y] = estimate.map(|x| nudged(x, 3));
    r.iter().find_map(|&r| p.iter().find_map(|&p| y.iter().map(|&y| [r, p, y]).find(|&a| rebuilds(a))))
}

/// How far from 1 the squared norm of a quaternion a file gives may lie and
/// the quaternion still be taken as it is: unit to rounding, as every
/// rotation the model holds is. Normalising such a quaternion again could
/// change its last bits, and a file written from a robot must load back as
/// that very robot.
const UNIT_TO_ROUNDING: f64 = 1e-12;

/// How far from 1 the norm of a quaternion a file gives may lie at all: a
/// quaternion written to a few digits is normalised, one further off is no
/// rotation the file meant.
pub(crate) const UNIT_TOLERANCE: f64 = 1e-3;

/// The rotation of the quaternion `[w, x, y, z]`: kept bit for bit when it is
/// of unit norm to rounding, normalised when its norm is within
/// [`UNIT_TOLERANCE`] of 1; `None` otherwise (or when a number is not finite).
pub(crate) fn unit_quaternion([w, x, y, z]: [f64; 4]) -> Option<UnitQuaternion<f64>> {
    let q = Quaternion::new(w, x, y, z);
    let squared = q.norm_squared();
    if !squared.is_finite() {
        return None;
    }
    if (squared - 1.0).abs() <= UNIT_TO_ROUNDING {
        Some(UnitQuaternion::new_unchecked(q))
    } else if (squared.sqrt() - 1.0).abs() <= UNIT_TOLERANCE {
        Some(UnitQuaternion::new_normalize(q))
    } else {
        None
    }
}

/// The rotation of the quaternion `[w, x, y, z]` as robot files read it:
/// kept bit for bit when of unit norm to rounding, normalised when its norm
/// is within 10⁻³ of 1 (a quaternion written to a few digits); else why it
/// is no rotation, a sentence naming its norm.
///
/// ```
/// assert!(scara_io::quaternion([0.7071, 0.7071, 0.0, 0.0]).is_ok());
/// let why = scara_io::quaternion([0.0; 4]).unwrap_err();
/// assert!(why.contains("its norm is 0"), "{why}");
/// ```
pub fn quaternion(numbers: [f64; 4]) -> Result<UnitQuaternion<f64>, String> {
    unit_quaternion(numbers).ok_or_else(|| {
        let norm = numbers.iter().map(|x| x * x).sum::<f64>().sqrt();
        let listed: Vec<String> = numbers.iter().map(|x| short_number(*x)).collect();
        format!(
            "[{}] is not a unit quaternion: its norm is {}, not 1 (within {UNIT_TOLERANCE})",
            listed.join(", "),
            short_number(norm)
        )
    })
}

/// A rotation as `[w, x, y, z]`, the numbers [`unit_quaternion`] reads back.
pub(crate) fn quaternion_numbers(rotation: &UnitQuaternion<f64>) -> [f64; 4] {
    let q = rotation.quaternion();
    [q.w, q.i, q.j, q.k]
}

/// Whether two poses are one to rounding: translations within `tolerance`
/// relative to the first's size (plus one metre), rotations within
/// `tolerance` radians of each other.
pub(crate) fn nearly_equal(a: &Isometry3<f64>, b: &Isometry3<f64>, tolerance: f64) -> bool {
    let apart = (a.translation.vector - b.translation.vector).amax();
    apart <= tolerance * (1.0 + a.translation.vector.amax()) && a.rotation.angle_to(&b.rotation) <= tolerance
}

/// `x` and its neighbours up to `ulps` units in the last place each way, `x` first.
pub(crate) fn nudged(x: f64, ulps: usize) -> Vec<f64> {
    let (mut up, mut down) = (x, x);
    let mut around = Vec::with_capacity(2 * ulps + 1);
    around.push(x);
    for _ in 0..ulps {
        up = up.next_up();
        down = down.next_down();
        around.extend([up, down]);
    }
    around
}

/// URDF roll, pitch, yaw of a rotation matrix (R = Rz(yaw)·Ry(pitch)·Rx(roll)).
///
/// Yaw comes from the first column; roll and pitch then from M = Rz(−yaw)·R =
/// Ry(pitch)·Rx(roll), whose second row is (0, cos roll, −sin roll). Every
/// step is an atan2 of well-scaled entries, so the angles rebuild R to
/// rounding even at pitch = ±90°, where the arcsine of the textbook formula
/// loses half the digits (UR arms' URDFs sit exactly there).
pub fn rpy(r: &Matrix3<f64>) -> [f64; 3] {
    let yaw = if r[(0, 0)].hypot(r[(1, 0)]) > 1e-300 { r[(1, 0)].atan2(r[(0, 0)]) } else { 0.0 };
    let (s, c) = yaw.sin_cos();
    let m = Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0) * r;
    let roll = (-m[(1, 2)]).atan2(m[(1, 1)]);
    let pitch = (-m[(2, 0)]).atan2(m[(0, 0)]);
    [roll, pitch, yaw]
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
    // Scaled by its largest entry first, so that the length of an axis such
    // as [1e308, 1e308, 0] does not overflow.
    let largest = axis.amax();
    if !largest.is_finite() || largest == 0.0 {
        return None;
    }
    let scaled = axis / largest;
    if largest * scaled.norm() <= 1e-12 {
        return None;
    }
    let fold = Isometry3::from_parts(Translation3::identity(), z_to(&Unit::new_normalize(scaled)));
    let mut joint = Joint::new(kind, origin * fold);
    joint.link_frame = fold.inverse();
    Some(joint)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_reads_back_the_rotation_even_at_gimbal_lock() {
        for angles in [
            [0.3, -1.2, 2.5],
            [0.0, std::f64::consts::FRAC_PI_2, 0.0],
            [1.0, -std::f64::consts::FRAC_PI_2, 0.4],
            [0.1, std::f64::consts::FRAC_PI_2 - 3e-8, -0.2],
        ] {
            let r =
                UnitQuaternion::from_euler_angles(angles[0], angles[1], angles[2]).to_rotation_matrix().into_inner();
            let back = rpy(&r);
            let again = UnitQuaternion::from_euler_angles(back[0], back[1], back[2]).to_rotation_matrix().into_inner();
            assert!((again - r).amax() < 1e-15, "{angles:?} -> {back:?}");
        }
    }

    #[test]
    fn a_pose_of_rpy_angles_reads_back_as_angles_that_rebuild_it_exactly() {
        let mut exact = 0;
        let total = 400_u32;
        for k in 0..total {
            let x = f64::from(k);
            let angles = [(x * 0.37).sin() * 3.0, (x * 0.71).cos() * 1.5, (x * 1.13).sin() * 3.1];
            let pose = from_xyz_rpy([0.1, -0.2, x], angles);
            let (xyz, back) = to_xyz_rpy(&pose);
            let again = from_xyz_rpy(xyz, back);
            assert!(again.rotation.angle_to(&pose.rotation) < 1e-15);
            exact += u32::from(again == pose);
        }
        // A few rotations have no angles of floats that rebuild them exactly.
        assert!(exact * 10 >= total * 8, "{exact} of {total} exact");
    }

    #[test]
    fn a_folded_axis_turns_about_the_given_direction() {
        let origin = from_xyz_rpy([0.1, 0.2, 0.3], [0.4, 0.5, 0.6]);
        for axis in
            [Vector3::new(0.0, 0.6, 0.8), Vector3::new(0.0, 0.0, -1.0), Vector3::z(), Vector3::new(1.0, 0.0, 0.0)]
        {
            let joint = axis_joint(JointType::Revolute, origin, axis).expect("a direction");
            let q = 0.7;
            let moved = joint.placement * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), q) * joint.link_frame;
            let urdf = origin * UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), q);
            assert!((moved.to_homogeneous() - urdf.to_homogeneous()).amax() < 1e-14);
        }
        assert!(axis_joint(JointType::Revolute, origin, Vector3::zeros()).is_none());
    }

    #[test]
    fn an_axis_too_long_to_measure_directly_still_has_its_direction() {
        let origin = Isometry3::identity();
        let huge = axis_joint(JointType::Revolute, origin, Vector3::new(1e308, 1e308, 0.0)).expect("a direction");
        let unit = axis_joint(JointType::Revolute, origin, Vector3::new(1.0, 1.0, 0.0)).expect("a direction");
        assert!((huge.placement.to_homogeneous() - unit.placement.to_homogeneous()).amax() < 1e-15);
        let tiny = axis_joint(JointType::Revolute, origin, Vector3::new(0.0, 3e-12, 4e-12)).expect("a direction");
        let same = axis_joint(JointType::Revolute, origin, Vector3::new(0.0, 3.0, 4.0)).expect("a direction");
        assert!((tiny.placement.to_homogeneous() - same.placement.to_homogeneous()).amax() < 1e-15);
        assert!(axis_joint(JointType::Revolute, origin, Vector3::new(1e-13, 0.0, 0.0)).is_none());
        assert!(axis_joint(JointType::Revolute, origin, Vector3::new(f64::INFINITY, 0.0, 0.0)).is_none());
    }
}

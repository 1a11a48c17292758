//! The robot as the generator sees it: each joint's constant placement in
//! its parent's joint frame and its link's mass properties in its joint
//! frame, as the core's algorithms use them, with the rounding dust of
//! angles and frame changes swept to the zeros and ones it stands for.
//!
//! A DH twist of 90° is stored as cos(π/2) = 6·10⁻¹⁷, an inertia turned
//! into the joint frame gains products of 10⁻¹⁹ kg·m²: exact in the book,
//! and what lets the generator drop whole terms. An entry within a few
//! units of rounding (relative to the largest entry of its vector or
//! matrix) of 0 or ±1 is taken to be it; the results move by no more than
//! that rounding.

use scara_core::nalgebra::{Isometry3, Matrix3, Matrix4, Vector3};
use scara_core::{JointFriction, JointType};
use scara_io::LoadedRobot;

/// How many units of rounding an entry may be from the value it stands for.
pub(crate) const DUST: f64 = 16.0 * f64::EPSILON;

/// Snaps the entries of a unitless rotation near 0 or ±1 to it.
pub(crate) fn snap_rotation(r: &Matrix3<f64>) -> Matrix3<f64> {
    r.map(|x| {
        if x.abs() <= DUST {
            0.0
        } else if (x.abs() - 1.0).abs() <= DUST {
            x.signum()
        } else {
            x
        }
    })
}

/// How far (rad) a constant rotation may be from a multiple of 90° about
/// each axis for [`quarter_turns_near`] to take it for a rounded one: 1.5708
/// for π/2 is 3.7·10⁻⁶ rad off, 1.57 is 8·10⁻⁴.
pub(crate) const NEAR_QUARTER_TURN: f64 = 1e-3;

/// The quarter turns a rotation is within [`NEAR_QUARTER_TURN`] of, but
/// not within rounding (a signed permutation, whose products fold), and the
/// angle between the two: None for a rotation that is one, or far from any.
pub(crate) fn quarter_turns_near(r: &Matrix3<f64>) -> Option<(Matrix3<f64>, f64)> {
    // Each row's largest entry, rounded to ±1, the rest to 0.
    let mut turns = Matrix3::zeros();
    for row in 0..3 {
        let column = (0..3).max_by(|&a, &b| r[(row, a)].abs().total_cmp(&r[(row, b)].abs()))?;
        turns[(row, column)] = r[(row, column)].signum();
    }
    // A rotation's rows are orthonormal: distinct columns, the right hand.
    let permutes = (0..3).all(|column| turns.column(column).iter().filter(|x| **x != 0.0).count() == 1);
    if !permutes || turns.determinant() != 1.0 || turns == *r {
        return None;
    }
    // The angle of the rotation between them, from its sine and cosine.
    let between = turns.transpose() * r;
    let skew = Vector3::new(
        between[(2, 1)] - between[(1, 2)],
        between[(0, 2)] - between[(2, 0)],
        between[(1, 0)] - between[(0, 1)],
    );
    let angle = (0.5 * skew.norm()).atan2(0.5 * (between.trace() - 1.0));
    (angle <= NEAR_QUARTER_TURN).then_some((turns, angle))
}

/// Snaps the entries far smaller than the largest one to zero.
fn snap_small<const R: usize, const C: usize>(
    m: &scara_core::nalgebra::SMatrix<f64, R, C>,
) -> scara_core::nalgebra::SMatrix<f64, R, C> {
    let scale = m.amax();
    m.map(|x| if x.abs() <= DUST * scale { 0.0 } else { x })
}

/// One joint and the link it moves, in the frames the algorithms use.
#[derive(Clone, Debug)]
pub(crate) struct Body {
    pub name: String,
    pub kind: JointType,
    pub parent: Option<usize>,
    /// ⁱ⁻¹R of the joint frame at q = 0, in its parent's joint frame.
    pub rotation: Matrix3<f64>,
    /// The joint frame's origin in its parent's joint frame.
    pub translation: Vector3<f64>,
    pub mass: f64,
    /// Centre of mass in the joint frame.
    pub com: Vector3<f64>,
    /// Inertia about the centre of mass, joint-frame axes.
    pub inertia: Matrix3<f64>,
    /// The joint's armature and its motor's reflected inertia.
    pub armature: f64,
    /// The joint's friction and its drive's, reflected.
    pub friction: JointFriction,
}

/// The robot: its bodies, gravity in frame 0, the base and where the tool is.
#[derive(Clone, Debug)]
pub(crate) struct Structure {
    pub bodies: Vec<Body>,
    /// Gravity in frame 0, m/s².
    pub gravity: Vector3<f64>,
    /// Frame 0 in the world.
    pub base: Matrix4<f64>,
    /// The joint whose link carries the tool.
    pub tool_parent: usize,
    /// The tool frame in that joint's (moved) joint frame.
    pub tool: Matrix4<f64>,
}

fn snap_pose(pose: &Isometry3<f64>) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(&snap_rotation(&pose.rotation.to_rotation_matrix().into_inner()));
    t.fixed_view_mut::<3, 1>(0, 3).copy_from(&snap_small(&pose.translation.vector));
    t
}

impl Structure {
    /// The structure of a loaded robot; `friction` false leaves every joint's friction out.
    pub(crate) fn of(loaded: &LoadedRobot, friction: bool) -> Self {
        let robot = &loaded.robot;
        let joints = robot.joints();
        let bodies = joints
            .iter()
            .enumerate()
            .map(|(i, joint)| {
                // As the core derives its bodies: the placement after the
                // parent's link frame, the link (payload included) in the joint frame.
                let parent_link_frame = joint.parent.map_or(Isometry3::identity(), |p| joints[p].link_frame);
                let placement = parent_link_frame * joint.placement;
                let link = robot.carried_link(i).transformed(&joint.link_frame);
                let mut inertia = snap_small(&link.inertia);
                // Snapped entry by entry, the tensor stays symmetric.
                for (row, column) in [(1, 0), (2, 0), (2, 1)] {
                    inertia[(row, column)] = inertia[(column, row)];
                }
                Body {
                    name: loaded.joint_names.get(i).cloned().unwrap_or_else(|| format!("joint {i}")),
                    kind: joint.kind,
                    parent: joint.parent,
                    rotation: snap_rotation(&placement.rotation.to_rotation_matrix().into_inner()),
                    translation: snap_small(&placement.translation.vector),
                    mass: link.mass,
                    com: snap_small(&link.com),
                    inertia,
                    armature: joint.total_armature(),
                    friction: if friction { joint.total_friction() } else { JointFriction::default() },
                }
            })
            .collect();
        let gravity = robot.base().rotation.inverse_transform_vector(&robot.gravity());
        let tool_parent = robot.tool_parent();
        Structure {
            bodies,
            gravity: snap_small(&gravity),
            base: snap_pose(&robot.base()),
            tool_parent,
            tool: snap_pose(&(joints[tool_parent].link_frame * robot.tool())),
        }
    }

    /// The structure with every joint rotation near quarter turns (see
    /// [`quarter_turns_near`]) made them, and those joints with the angle
    /// each was off.
    pub(crate) fn with_exact_quarter_turns(&self) -> (Structure, Vec<(usize, f64)>) {
        let mut exact = self.clone();
        let mut near = Vec::new();
        for (i, body) in exact.bodies.iter_mut().enumerate() {
            if let Some((turns, angle)) = quarter_turns_near(&body.rotation) {
                body.rotation = turns;
                near.push((i, angle));
            }
        }
        (exact, near)
    }

    pub(crate) fn dof(&self) -> usize {
        self.bodies.len()
    }

    /// The joints from the base out to joint `i`, `i` last.
    pub(crate) fn path_to(&self, i: usize) -> Vec<usize> {
        let mut path = vec![i];
        while let Some(parent) = self.bodies[*path.last().expect("a joint")].parent {
            path.push(parent);
        }
        path.reverse();
        path
    }

    /// Whether no joint has a parent that is not the joint before it.
    pub(crate) fn is_chain(&self) -> bool {
        self.bodies.iter().enumerate().all(|(i, b)| b.parent == i.checked_sub(1))
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use scara_core::nalgebra::{Matrix3, Rotation3, Vector3};

    use super::{quarter_turns_near, NEAR_QUARTER_TURN};

    fn turn(roll: f64, pitch: f64, yaw: f64) -> Matrix3<f64> {
        Rotation3::from_euler_angles(roll, pitch, yaw).into_inner()
    }

    #[test]
    #[allow(clippy::approx_constant)] // 1.5708 and 3.1416: the rounded turns under test
    fn rounded_quarter_turns_are_found_with_their_angle() {
        for (roll, pitch, yaw) in [(1.5708, 0.0, 0.0), (-1.5708, 0.0, 3.1416), (0.0, 1.5708, -1.5708), (1e-5, 0.0, 0.0)]
        {
            let (turns, angle) = quarter_turns_near(&turn(roll, pitch, yaw)).expect("near quarter turns");
            let exact = |x: f64| (x / FRAC_PI_2).round() * FRAC_PI_2;
            let want = turn(exact(roll), exact(pitch), exact(yaw)).map(|x| x.round());
            assert_eq!(turns, want, "{roll} {pitch} {yaw}");
            // The angle of the rotation between them, by nalgebra's own measure.
            let between = Rotation3::from_matrix_unchecked(turns.transpose() * turn(roll, pitch, yaw)).angle();
            assert!((angle - between).abs() <= 1e-3 * between, "{angle} against {between}");
        }
        let (_, angle) = quarter_turns_near(&turn(1.5708, 0.0, 0.0)).expect("near");
        assert!((angle - (1.5708 - FRAC_PI_2)).abs() < 1e-12, "{angle}");
    }

    #[test]
    fn exact_and_far_turns_are_not_near() {
        let exact = Matrix3::from_columns(&[Vector3::x(), Vector3::z(), -Vector3::y()]);
        assert_eq!(quarter_turns_near(&exact), None);
        assert_eq!(quarter_turns_near(&Matrix3::identity()), None);
        for far in [0.3, FRAC_PI_2 + 2.0 * NEAR_QUARTER_TURN, std::f64::consts::FRAC_PI_4] {
            assert_eq!(quarter_turns_near(&turn(far, 0.0, 0.0)), None, "{far}");
        }
    }
}

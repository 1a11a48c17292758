//! Forward kinematics and the geometric Jacobian.
//!
//! Poses are 4×4 homogeneous transforms in the world frame (the base's
//! mounting pose applied), of the frames the user defined: DH frame i, or the
//! URDF link frame.

use nalgebra::{DMatrixViewMut, Isometry3, Matrix3, Matrix4, Vector3};

use crate::error::{Error, Quantity, Result};
#[cfg(feature = "alloc")]
use crate::model::check_finite;
use crate::model::{check_len, Body, JointType, Robot};
use crate::trig::sin_cos;
use crate::workspace::{JointPoses, Lanes, LinkQuantities, Workspace};

/// A frame of the robot whose pose or Jacobian is wanted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Frame {
    /// The link frame of joint i (0-based).
    Link(usize),
    /// The tool frame (on the last link, or where [`Robot::with_tool_on`] put it).
    Tool,
    /// A frame welded to a link at `offset` in its link frame, or to the
    /// base (frame 0) when `link` is `None`: a URDF's fixed links, a sensor.
    Fixed {
        /// The joint whose link carries it, `None` for frame 0.
        link: Option<usize>,
        /// Its pose in that link's frame.
        offset: Isometry3<f64>,
    },
}

impl Frame {
    /// The joint whose link carries the frame (`None`: frame 0) and the
    /// frame's pose in that link's frame.
    pub fn attachment<const N: usize>(self, robot: &Robot<N>) -> Result<(Option<usize>, Isometry3<f64>)> {
        let last = robot.dof() - 1;
        let (link, offset) = match self {
            Frame::Link(i) => (Some(i), Isometry3::identity()),
            Frame::Tool => (Some(robot.tool_parent()), robot.tool()),
            Frame::Fixed { link, offset } => (link, offset),
        };
        match link {
            Some(index) if index > last => Err(Error::NoSuchFrame { index, last }),
            _ => Ok((link, offset)),
        }
    }
}

/// The homogeneous transform of rotation `r` and translation `p`.
pub(crate) fn homogeneous(r: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    t.fixed_view_mut::<3, 1>(0, 3).copy_from(p);
    t
}

/// ⁱ⁻¹Rᵢᵀ v = Rz(q)ᵀ R₀ᵀ v: a vector of joint frame i's parent in frame i,
/// `cos_sin` being (cos q, sin q) of a revolute joint, (1, 0) of a prismatic one.
#[inline(always)]
pub(crate) fn to_joint_frame<T: Lanes>(b: &Body, (c, s): (T, T), v: &Vector3<T>) -> Vector3<T> {
    let u = b.fixed_rotation.tr_mul(v);
    Vector3::new(c * u.x + s * u.y, c * u.y - s * u.x, u.z)
}

/// ⁱ⁻¹Rᵢ v = R₀ Rz(q) v: a vector of joint frame i in its parent's frame.
#[inline(always)]
pub(crate) fn to_parent_frame<T: Lanes>(b: &Body, (c, s): (T, T), v: &Vector3<T>) -> Vector3<T> {
    b.fixed_rotation.mul(&Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z))
}

/// Fills (cos qᵢ, sin qᵢ) and ⁱ⁻¹Pᵢ of each joint at q: ⁱ⁻¹Rᵢ = R₀ Rz(qᵢ)
/// without forming it.
#[inline(always)]
pub(crate) fn update_joint_angles<const N: usize, T: Lanes>(
    robot: &Robot<N>,
    frames: &mut LinkQuantities<N, T>,
    q: &[T],
) {
    let joints = robot.bodies().iter().zip(q).zip(frames.cos_sin.iter_mut().zip(frames.p.iter_mut()));
    for ((b, &q), (cos_sin, p)) in joints {
        match b.kind {
            JointType::Revolute => {
                let (s, c) = sin_cos(q);
                *cos_sin = (c, s);
                *p = b.translation.map(T::splat);
            }
            JointType::Prismatic => {
                *cos_sin = (T::one(), T::zero());
                *p = b.translation.map(T::splat) + b.rotation.column(2).map(T::splat) * q;
            }
        }
    }
}

/// Fills ⁱ⁻¹Rᵢ and ⁱ⁻¹Pᵢ, the pose of each joint frame in its parent's, at q
/// (and the joint angles' cosines and sines).
pub(crate) fn update_joint_transforms<const N: usize, T: Lanes>(
    robot: &Robot<N>,
    frames: &mut LinkQuantities<N, T>,
    q: &[T],
) {
    update_joint_angles(robot, frames, q);
    update_joint_rotations(robot, frames);
}

/// Fills ⁱ⁻¹Rᵢ = R₀ Rz(qᵢ) from the cosines and sines [`update_joint_angles`] left.
pub(crate) fn update_joint_rotations<const N: usize, T: Lanes>(robot: &Robot<N>, frames: &mut LinkQuantities<N, T>) {
    for ((b, r), &(c, s)) in robot.bodies().iter().zip(frames.r.iter_mut()).zip(&frames.cos_sin) {
        let rotation = b.rotation.map(T::splat);
        match b.kind {
            JointType::Revolute => {
                let (x, y) = (rotation.column(0), rotation.column(1));
                r.set_column(0, &(x * c + y * s));
                r.set_column(1, &(y * c - x * s));
                r.set_column(2, &rotation.column(2));
            }
            JointType::Prismatic => *r = rotation,
        }
    }
}

/// The outward pass of frame-0 poses, the one every frame-0 algorithm
/// takes: the joint transforms at q into `links`, then each joint frame's
/// rotation and origin (from the reference point) in frame 0 into `poses`.
pub(crate) fn update_world_poses<const N: usize>(
    robot: &Robot<N>,
    links: &mut LinkQuantities<N, f64>,
    poses: &mut JointPoses<N>,
    q: &[f64],
) {
    update_joint_transforms(robot, links, q);
    poses.reference = robot.bodies().first().map_or(Vector3::zeros(), |b| b.translation);
    for (i, b) in robot.bodies().iter().enumerate() {
        (poses.rotation[i], poses.origin[i]) = match b.parent {
            Some(p) => (poses.rotation[p] * links.r[i], poses.origin[p] + poses.rotation[p] * links.p[i]),
            None => (links.r[i], links.p[i] - poses.reference),
        };
    }
}

/// ⁰Tᵢ of joint frame i from `poses`, its origin measured from frame 0's own.
pub(crate) fn joint_transform<const N: usize>(poses: &JointPoses<N>, i: usize) -> Matrix4<f64> {
    homogeneous(&poses.rotation[i], &(poses.origin[i] + poses.reference))
}

/// [`update_world_poses`] into the workspace's poses.
pub(crate) fn update_poses<const N: usize>(robot: &Robot<N>, ws: &mut Workspace<N>, q: &[f64]) {
    update_world_poses(robot, &mut ws.links, &mut ws.poses, q);
}

/// Where a frame sits on the robot, its constant parts multiplied out
/// once: its world pose is `before` ⁰Tᵢ `after` for the joint i whose link
/// carries it (`before` `after` on frame 0). Solvers that pose one frame at
/// many q keep one.
pub(crate) struct Placement {
    /// The joint whose link carries the frame; `None` for frame 0.
    pub link: Option<usize>,
    /// The base's pose in the world.
    pub before: Matrix4<f64>,
    /// The frame in joint frame i: the link frame, then the frame's offset on it.
    after: Matrix4<f64>,
}

impl Placement {
    pub(crate) fn new<const N: usize>(robot: &Robot<N>, frame: Frame) -> Result<Self> {
        let (link, offset) = frame.attachment(robot)?;
        let on_link = link.map_or(Isometry3::identity(), |i| robot.joints()[i].link_frame);
        Ok(Placement { link, before: robot.base().to_homogeneous(), after: (on_link * offset).to_homogeneous() })
    }

    /// The frame's world pose, once [`update_poses`] has run.
    pub(crate) fn pose<const N: usize>(&self, poses: &JointPoses<N>) -> Matrix4<f64> {
        match self.link {
            Some(i) => self.before * (joint_transform(poses, i) * self.after),
            None => self.before * self.after,
        }
    }
}

/// World pose of a frame, once [`update_poses`] has run.
fn world_pose<const N: usize>(robot: &Robot<N>, ws: &Workspace<N>, frame: Frame) -> Result<Matrix4<f64>> {
    Ok(Placement::new(robot, frame)?.pose(&ws.poses))
}

/// Forward kinematics without allocation: writes the world pose of every
/// link frame into `frames` (length dof) and returns the tool pose.
pub fn forward_kinematics_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    frames: &mut [Matrix4<f64>],
) -> Result<Matrix4<f64>> {
    robot.check_len(Quantity::Position, q.len())?;
    robot.check_len(Quantity::Output, frames.len())?;
    update_poses(robot, ws, q);
    for (i, frame) in frames.iter_mut().enumerate() {
        *frame = world_pose(robot, ws, Frame::Link(i))?;
    }
    world_pose(robot, ws, Frame::Tool)
}

/// The world pose of one frame at q, without allocation.
///
/// # Errors
/// [`Error::DimensionMismatch`] if `q` is not dof long, [`Error::NoSuchFrame`]
/// if the frame's link is not a joint of the robot.
pub fn frame_pose_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    frame: Frame,
) -> Result<Matrix4<f64>> {
    robot.check_len(Quantity::Position, q.len())?;
    update_poses(robot, ws, q);
    world_pose(robot, ws, frame)
}

/// The geometric Jacobian of `frame` at q, without allocation, into `out`
/// (6 × dof): rows 0–2 map q̇ to the linear velocity of the frame's origin,
/// rows 3–5 to the frame's angular velocity, both in world coordinates.
/// Columns of joints that do not move the frame are zero. This is
/// Pinocchio's `LOCAL_WORLD_ALIGNED` frame Jacobian and the Robotics
/// Toolbox's `jacob0`.
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{frame_pose_into, jacobian_into, robots, Frame, Robot, Workspace};
///
/// // Each column is the tool origin's velocity per unit q̇ₖ: compare with central differences.
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let q = [0.1, -0.7, 0.4, 1.2, -0.3, 0.8];
/// let mut j = [0.0; 36];
/// jacobian_into(&robot, &mut ws, &q, Frame::Tool, DMatrixViewMut::from_slice(&mut j, 6, 6))?;
/// let h = 1e-6;
/// for k in 0..6 {
///     let (mut ahead, mut behind) = (q, q);
///     ahead[k] += h;
///     behind[k] -= h;
///     let difference = frame_pose_into(&robot, &mut ws, &ahead, Frame::Tool)?
///         - frame_pose_into(&robot, &mut ws, &behind, Frame::Tool)?;
///     for row in 0..3 {
///         assert!((difference[(row, 3)] / (2.0 * h) - j[row + 6 * k]).abs() < 1e-8);
///     }
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn jacobian_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    frame: Frame,
    out: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    robot.check_len(Quantity::Position, q.len())?;
    check_len(Quantity::Output, 6 * robot.dof(), out.nrows() * out.ncols())?;
    check_len(Quantity::Output, 6, out.nrows())?;
    update_poses(robot, ws, q);
    jacobian_at_poses(robot, ws, &Placement::new(robot, frame)?, out);
    Ok(())
}

/// [`jacobian_into`] of the frame at `placement`, at the q whose poses
/// [`update_poses`] left in `ws`.
pub(crate) fn jacobian_at_poses<const N: usize>(
    robot: &Robot<N>,
    ws: &Workspace<N>,
    placement: &Placement,
    mut out: DMatrixViewMut<'_, f64>,
) {
    let target = placement.pose(&ws.poses);
    let point: Vector3<f64> = target.fixed_view::<3, 1>(0, 3).into();
    let (link, base) = (placement.link, placement.before);
    out.fill(0.0);
    for (j, b) in robot.bodies().iter().enumerate() {
        if !link.is_some_and(|i| robot.supports(j, i)) {
            continue;
        }
        let joint = base * joint_transform(&ws.poses, j);
        let z: Vector3<f64> = joint.fixed_view::<3, 1>(0, 2).into();
        let origin: Vector3<f64> = joint.fixed_view::<3, 1>(0, 3).into();
        let mut column = out.column_mut(j);
        match b.kind {
            JointType::Revolute => {
                column.fixed_rows_mut::<3>(0).copy_from(&z.cross(&(point - origin)));
                column.fixed_rows_mut::<3>(3).copy_from(&z);
            }
            JointType::Prismatic => column.fixed_rows_mut::<3>(0).copy_from(&z),
        }
    }
}

/// World poses of the link frames and the tool, from [`forward_kinematics`].
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
pub struct Poses {
    /// ⁰Tᵢ of every link frame, world coordinates.
    pub links: alloc::vec::Vec<Matrix4<f64>>,
    /// The tool frame, world coordinates.
    pub tool: Matrix4<f64>,
}

/// Forward kinematics: the world pose of every link frame and of the tool.
#[cfg(feature = "alloc")]
pub fn forward_kinematics<const N: usize>(robot: &Robot<N>, q: &[f64]) -> Result<Poses> {
    let mut links = alloc::vec![Matrix4::zeros(); robot.dof()];
    let tool = forward_kinematics_into(robot, &mut Workspace::new(), q, &mut links)?;
    for (i, pose) in links.iter().enumerate() {
        check_finite(Some(i), Quantity::Pose, pose.as_slice())?;
    }
    check_finite(None, Quantity::Pose, tool.as_slice())?;
    Ok(Poses { links, tool })
}

/// The world pose of one frame; see [`frame_pose_into`].
#[cfg(feature = "alloc")]
pub fn frame_pose<const N: usize>(robot: &Robot<N>, q: &[f64], frame: Frame) -> Result<Matrix4<f64>> {
    let pose = frame_pose_into(robot, &mut Workspace::new(), q, frame)?;
    check_finite(None, Quantity::Pose, pose.as_slice())?;
    Ok(pose)
}

/// The geometric Jacobian (6 × dof) of `frame`; see [`jacobian_into`].
#[cfg(feature = "alloc")]
pub fn jacobian<const N: usize>(robot: &Robot<N>, q: &[f64], frame: Frame) -> Result<nalgebra::DMatrix<f64>> {
    let mut out = nalgebra::DMatrix::zeros(6, robot.dof());
    jacobian_into(robot, &mut Workspace::new(), q, frame, out.as_view_mut())?;
    // Transposed, each joint's column is a row: the joint named is the column's.
    crate::error::check_finite_output(Quantity::Jacobian, out.transpose().as_slice(), robot.dof())?;
    Ok(out)
}

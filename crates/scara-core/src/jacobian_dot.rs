//! The time derivative J̇(q, q̇) of [`jacobian_into`](crate::jacobian_into)'s
//! world-aligned geometric Jacobian, so that the classical acceleration of a
//! frame's origin and the frame's angular acceleration are J q̈ + J̇ q̇.
//!
//! | symbol | meaning, world axes                                        |
//! |--------|------------------------------------------------------------|
//! | zⱼ, oⱼ | joint j's axis and its frame's origin                      |
//! | ωⱼ, ȯⱼ | angular velocity of link j and velocity of oⱼ              |
//! | P, Ṗ   | the frame's origin and its velocity                        |
//!
//! Column j of J is (zⱼ × (P − oⱼ), zⱼ) for a revolute joint and (zⱼ, 0) for
//! a prismatic one; zⱼ turns with link j, żⱼ = ωⱼ × zⱼ, so column j of J̇ is
//! (żⱼ × (P − oⱼ) + zⱼ × (Ṗ − ȯⱼ), żⱼ), or (żⱼ, 0).

use nalgebra::{DMatrixViewMut, Vector3};

use crate::error::{Quantity, Result};
use crate::kinematics::{update_poses, Frame};
use crate::model::{check_len, JointType, Robot};
use crate::spatial::Motion;
use crate::state::State;
use crate::workspace::Workspace;

/// J̇ of `frame` at (q, q̇), without allocation, into `out` (6 × dof): rows
/// 0–2 linear, 3–5 angular, world coordinates, as
/// [`jacobian_into`](crate::jacobian_into) (Pinocchio's
/// `getFrameJacobianTimeVariation` in `LOCAL_WORLD_ALIGNED`).
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) for a q or
/// q̇ not dof long or an `out` not 6 × dof;
/// [`Error::NoSuchFrame`](crate::Error::NoSuchFrame) as `jacobian_into`.
pub fn jacobian_dot_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    frame: Frame,
    mut out: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    state.check(robot)?;
    let State { q, qd } = *state;
    check_len(Quantity::Output, 6 * robot.dof(), out.nrows() * out.ncols())?;
    check_len(Quantity::Output, 6, out.nrows())?;
    let (link, offset) = frame.attachment(robot)?;
    out.fill(0.0);
    // A frame on the base does not move.
    let Some(link) = link else { return Ok(()) };
    update_poses(robot, ws, q);
    // Everything in frame 0 (origins from its reference point: only their
    // differences enter), turned to world axes at the end (the base is still).
    let poses = &ws.poses;
    let axis = |i: usize| -> Vector3<f64> { poses.rotation[i].column(2).into_owned() };
    // Link i's (ωᵢ, ȯᵢ): its angular velocity and its frame origin's velocity.
    let velocity = &mut ws.spatial.v;
    for (i, b) in robot.bodies().iter().enumerate() {
        let (o, z) = (poses.origin[i], axis(i));
        let parent = match b.parent {
            Some(p) => Motion { w: velocity[p].w, v: velocity[p].v + velocity[p].w.cross(&(o - poses.origin[p])) },
            None => Motion::ZERO,
        };
        velocity[i] = match b.kind {
            JointType::Revolute => Motion { w: parent.w + z * qd[i], v: parent.v },
            JointType::Prismatic => Motion { w: parent.w, v: parent.v + z * qd[i] },
        };
    }
    let on_link = (robot.joints()[link].link_frame * offset).translation.vector;
    let point = poses.origin[link] + poses.rotation[link] * on_link;
    let point_dot = velocity[link].v + velocity[link].w.cross(&(point - poses.origin[link]));
    let base = robot.base().rotation.to_rotation_matrix().into_inner();
    for (j, b) in robot.bodies().iter().enumerate() {
        if !robot.supports(j, link) {
            continue;
        }
        let (o, z) = (poses.origin[j], axis(j));
        let z_dot = velocity[j].w.cross(&z);
        let mut column = out.column_mut(j);
        match b.kind {
            JointType::Revolute => {
                let linear = z_dot.cross(&(point - o)) + z.cross(&(point_dot - velocity[j].v));
                column.fixed_rows_mut::<3>(0).copy_from(&(base * linear));
                column.fixed_rows_mut::<3>(3).copy_from(&(base * z_dot));
            }
            JointType::Prismatic => column.fixed_rows_mut::<3>(0).copy_from(&(base * z_dot)),
        }
    }
    Ok(())
}

/// J̇ (6 × dof) of `frame` at (q, q̇); see [`jacobian_dot_into`].
#[cfg(feature = "alloc")]
pub fn jacobian_dot<const N: usize>(
    robot: &Robot<N>,
    state: &State<'_>,
    frame: Frame,
) -> Result<nalgebra::DMatrix<f64>> {
    let mut out = nalgebra::DMatrix::zeros(6, robot.dof());
    jacobian_dot_into(robot, &mut Workspace::new(), state, frame, out.as_view_mut())?;
    crate::error::check_finite_output(Quantity::Jacobian, out.transpose().as_slice(), robot.dof())?;
    Ok(out)
}

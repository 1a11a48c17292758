//! The kinematics methods of `scara.Robot`: link poses, the tool pose and
//! frame Jacobians.

use pyo3::prelude::*;
use scara_core::nalgebra::DMatrixViewMut;
use scara_core::{forward_kinematics_into, frame_pose_into, jacobian_into, Quantity, Result as CoreResult, Workspace};
use scara_run::on_fitted;

use crate::batch::Scratch;
use crate::compute::{compute, Output, PARALLEL_FROM_FAST};
use crate::frames::parse_frame;
use crate::layout::to_row_major;
use crate::robot::PyRobot;

#[pymethods]
impl PyRobot {
    /// Forward kinematics: the world pose ⁰Tᵢ of every link frame (DH frame
    /// i, or the URDF link frame), as 4×4 homogeneous transforms with
    /// translations in m.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     frame: None for every link frame; else one frame, as ``jacobian``
    ///         names it (``"tool"``, an index, a joint's name, or a URDF
    ///         link or fixed joint such as ``"tool0"``).
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     float64, shape (dof, 4, 4) or (N, dof, 4, 4), frame i the link
    ///     moved by joint i (0-based); with ``frame``, shape (4, 4) or (N, 4, 4).
    ///
    /// Raises:
    ///     FrameError: the robot has no such frame.
    #[pyo3(signature = (q, frame = None, *, out = None))]
    fn forward_kinematics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&Bound<'py, PyAny>>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        if frame.is_some_and(|f| !f.is_none()) {
            let frame = parse_frame(py, &model, frame)?;
            let output = Output::of_robot(Quantity::Pose);
            return on_fitted!(model.fitted(), |robot| {
                compute(py, &model, robot, [(q, "q")], &[4, 4], output, PARALLEL_FROM_FAST, out, |r, s, [q], out| {
                    let pose = frame_pose_into(r, &mut s.ws, q, frame)?;
                    to_row_major(pose.as_slice(), 4, 4, out);
                    Ok(())
                })
            });
        }
        let dof = model.robot.dof();
        let output = Output::blocks(Quantity::Pose, 16);
        on_fitted!(model.fitted(), |robot| {
            compute(py, &model, robot, [(q, "q")], &[dof, 4, 4], output, PARALLEL_FROM_FAST, out, |r, s, [q], out| {
                let Scratch { ws, frames, .. } = s;
                forward_kinematics_into(r, ws, q, &mut frames[..dof])?;
                for (frame, out) in frames[..dof].iter().zip(out.chunks_exact_mut(16)) {
                    to_row_major(frame.as_slice(), 4, 4, out);
                }
                Ok(())
            })
        })
    }

    /// The world pose of the tool frame (on the last link unless the robot
    /// file or ``tool=`` put it elsewhere), a 4×4
    /// homogeneous transform with its translation in m.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     float64, shape (4, 4) or (N, 4, 4).
    #[pyo3(signature = (q, *, out = None))]
    fn tool_pose<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        let dof = model.robot.dof();
        let output = Output::of_robot(Quantity::Pose);
        on_fitted!(model.fitted(), |robot| {
            compute(py, &model, robot, [(q, "q")], &[4, 4], output, PARALLEL_FROM_FAST, out, |r, s, [q], out| {
                let Scratch { ws, frames, .. } = s;
                let tool = forward_kinematics_into(r, ws, q, &mut frames[..dof])?;
                to_row_major(tool.as_slice(), 4, 4, out);
                Ok(())
            })
        })
    }

    /// The geometric Jacobian of a frame: rows 0–2 map q̇ to the linear
    /// velocity of the frame's origin (m/s), rows 3–5 to the frame's angular
    /// velocity (rad/s), both in world coordinates. Columns of joints that do
    /// not move the frame are zero. This is Pinocchio's frame Jacobian in its
    /// ``LOCAL_WORLD_ALIGNED`` reference frame and the Robotics Toolbox's
    /// ``jacob0`` (for the tool frame).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     frame: None or ``"tool"`` for the tool frame; an int i for link
    ///         frame i (0-based, negative counts from the last link); a
    ///         joint's name for the link it moves; ``"base"`` for frame 0;
    ///         or a named frame of a URDF (any link, fixed ones included,
    ///         or fixed joint, e.g. ``"tool0"``).
    ///     out: keyword only: a float64 array of the result's shape,
    ///         C-contiguous and writeable, that the result is written into and
    ///         that is returned, instead of a new array. An argument may share
    ///         memory with it (it is read before out is written).
    ///
    /// Returns:
    ///     float64, shape (6, dof) or (N, 6, dof).
    ///
    /// Raises:
    ///     FrameError: the robot has no such frame.
    #[pyo3(signature = (q, frame = None, *, out = None))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&Bound<'py, PyAny>>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        let frame = parse_frame(py, &model, frame)?;
        let dof = model.robot.dof();
        let output = Output::jacobian(dof);
        on_fitted!(model.fitted(), |robot| {
            compute(py, &model, robot, [(q, "q")], &[6, dof], output, PARALLEL_FROM_FAST, out, |r, s, [q], out| {
                six_by_dof(s, dof, out, |ws, j| jacobian_into(r, ws, q, frame, j))
            })
        })
    }
}

/// A 6 × dof matrix (a Jacobian or its time derivative) that `fill` writes
/// column-major into the scratch, copied row-major into `out`.
pub fn six_by_dof<const N: usize>(
    scratch: &mut Scratch<N>,
    dof: usize,
    out: &mut [f64],
    fill: impl FnOnce(&mut Workspace<N>, DMatrixViewMut<'_, f64>) -> CoreResult<()>,
) -> CoreResult<()> {
    let Scratch { ws, matrix, .. } = scratch;
    let matrix = &mut matrix.as_flattened_mut()[..6 * dof];
    fill(ws, DMatrixViewMut::from_slice(matrix, 6, dof))?;
    to_row_major(matrix, 6, dof, out);
    Ok(())
}

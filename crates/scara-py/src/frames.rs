//! The frame argument of `jacobian` and `forward_kinematics`: None or
//! "tool", a link index, a joint's name, or a named frame of the file (a
//! URDF link or fixed joint).

use pyo3::prelude::*;
use scara_core::Frame;

use crate::errors::{error, Kind};
use scara_io::{FrameError, LoadedRobot};

/// The most frame names a `FrameError` lists.
const LISTED: usize = 20;

/// The frame a call names.
pub fn parse_frame(py: Python<'_>, model: &LoadedRobot, frame: Option<&Bound<'_, PyAny>>) -> PyResult<Frame> {
    let dof = model.robot.dof();
    let no_such = |what: String| {
        let names = model.frame_names();
        let mut listed: Vec<String> = names.iter().take(LISTED).map(|n| format!("{n:?}")).collect();
        if names.len() > LISTED {
            listed.push(format!("and {} more", names.len() - LISTED));
        }
        error(
            py,
            Kind::Frame,
            format!(
                "frame {what} does not exist: the robot has link frames 0 to {}, and the frames named {}",
                dof - 1,
                listed.join(", ")
            ),
            &[],
        )
    };
    let Some(frame) = frame.filter(|f| !f.is_none()) else { return Ok(Frame::Tool) };
    if let Ok(name) = frame.extract::<String>() {
        return model.frame(&name).map_err(|e| match e {
            FrameError::Unknown(_) => no_such(format!("{name:?}")),
            FrameError::Ambiguous { .. } => error(py, Kind::Frame, e.to_string(), &[]),
        });
    }
    // A link's index: an integer (a Python or NumPy one, not a bool); one
    // too large for i64 is no link either.
    let integer = !frame.is_instance_of::<pyo3::types::PyBool>() && frame.hasattr("__index__")?;
    if !integer {
        let type_name = frame.get_type().name().map(|n| n.to_string()).unwrap_or_default();
        return Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "frame must be a link's index (an integer), a frame's name (str) or None for the tool, not {type_name}"
        )));
    }
    let index: i64 = frame.extract().map_err(|_| no_such(frame.to_string()))?;
    let resolved = if index < 0 { index + dof as i64 } else { index };
    if resolved < 0 || resolved >= dof as i64 {
        return Err(no_such(index.to_string()));
    }
    Ok(Frame::Link(resolved as usize))
}

//! The frame argument of `jacobian`: None or "tool", a link index, or a
//! joint's name.

use pyo3::prelude::*;
use scara_core::Frame;

use crate::errors::{error, Kind};
use scara_io::LoadedRobot;

/// The frame a `jacobian` call names.
pub fn parse_frame(py: Python<'_>, model: &LoadedRobot, frame: Option<&Bound<'_, PyAny>>) -> PyResult<Frame> {
    let dof = model.robot.dof();
    let no_such = |what: String| {
        error(
            py,
            Kind::Frame,
            format!("frame {what} does not exist: the robot has link frames 0 to {}, or 'tool'", dof - 1),
            &[],
        )
    };
    let Some(frame) = frame.filter(|f| !f.is_none()) else { return Ok(Frame::Tool) };
    if let Ok(name) = frame.extract::<String>() {
        if name == "tool" {
            return Ok(Frame::Tool);
        }
        return match model.joint_names.iter().position(|n| *n == name) {
            Some(i) => Ok(Frame::Link(i)),
            None => Err(no_such(format!("{name:?}"))),
        };
    }
    let index: i64 = frame.extract()?;
    let resolved = if index < 0 { index + dof as i64 } else { index };
    if resolved < 0 || resolved >= dof as i64 {
        return Err(no_such(index.to_string()));
    }
    Ok(Frame::Link(resolved as usize))
}

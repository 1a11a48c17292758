//! The small translations about the robot every method shares. A `Robot`
//! wraps scara-io's `LoadedRobot`: the model, its names, and what its file
//! said beside it.

use pyo3::prelude::*;
use scara_core::{Friction, Joint};
use scara_io::{AnyRobot, LoadedRobot, SourceFormat};

use crate::errors::core_error;

/// Each joint's type, ``"revolute"`` or ``"prismatic"``, in the order of q.
pub fn joint_types(loaded: &LoadedRobot) -> Vec<&'static str> {
    loaded.robot.joints().iter().map(|j| scara_io::joint_type_name(j.kind)).collect()
}

/// The friction switch of a call's `friction` argument.
pub fn friction_switch(friction: bool) -> Friction {
    if friction {
        Friction::Included
    } else {
        Friction::Excluded
    }
}

/// A robot made in Python (not read from a file): no state, motion or warnings.
pub fn built(robot: AnyRobot, name: String, joint_names: Vec<String>) -> LoadedRobot {
    LoadedRobot {
        robot,
        name,
        joint_names,
        state: None,
        warnings: Vec::new(),
        format: SourceFormat::Toml,
        motion: None,
    }
}

/// The robot `loaded` with other joints (the same number), its gravity,
/// base and tool kept, checked as every robot is; its names, state and
/// motion kept too.
pub fn rebuilt(py: Python<'_>, loaded: &LoadedRobot, joints: &[Joint]) -> PyResult<LoadedRobot> {
    let old = &loaded.robot;
    let robot = AnyRobot::tree(joints)
        .and_then(|r| r.with_gravity(old.gravity()))
        .and_then(|r| r.with_base(old.base()))
        .and_then(|r| r.with_tool(old.tool()))
        .map_err(|e| core_error(py, &e, &loaded.joint_names))?;
    Ok(LoadedRobot { robot, ..loaded.clone() })
}

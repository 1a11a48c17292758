//! The robot a Python `Robot` wraps, with the names its description gave,
//! and the small translations every method shares.

use scara_core::Friction;
use scara_io::AnyRobot;

/// A robot with the names its description gave.
#[derive(Clone)]
pub struct Model {
    pub robot: AnyRobot,
    pub name: String,
    pub joint_names: Vec<String>,
}

impl Model {
    /// A built-in robot, its joints named as the CLI and scara's robot files
    /// name them: `j1`, `j2`, ….
    pub fn builtin(robot: AnyRobot, name: &str) -> Self {
        let joint_names = (0..robot.dof()).map(|i| format!("j{}", i + 1)).collect();
        Model { robot, name: name.to_string(), joint_names }
    }

    /// Each joint's type, ``"revolute"`` or ``"prismatic"``, in the order of q.
    pub fn joint_types(&self) -> Vec<&'static str> {
        self.robot.joints().iter().map(|j| scara_io::joint_type_name(j.kind)).collect()
    }
}

/// The friction switch of a call's `friction` argument.
pub fn friction_switch(friction: bool) -> Friction {
    if friction {
        Friction::Included
    } else {
        Friction::Excluded
    }
}

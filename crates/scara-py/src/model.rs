//! The small translations about the robot every method shares. A `Robot`
//! wraps scara-io's `LoadedRobot`: the model, its names, and what its file
//! said beside it.

use scara_core::Friction;
use scara_io::LoadedRobot;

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

//! The loaded robot: a validated model with what its file said about it
//! (names, example state, prescribed motion, warnings).

use std::path::Path;

use scara_core::JointType;

use crate::error::core_error_message;
use crate::motion_spec::LoadedMotion;

/// The joint capacity of robots loaded from files.
pub const CAPACITY: usize = 128;

/// A robot as loaded from a file.
pub type AnyRobot = scara_core::Robot<CAPACITY>;

/// The kind of robot file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SourceFormat {
    /// The TOML robot format.
    Toml,
    /// URDF (XML).
    Urdf,
}

impl SourceFormat {
    /// The format a path's extension names: `.urdf` (and `.xml`) is URDF, anything else TOML.
    pub fn from_path(path: &Path) -> Self {
        match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
            Some("urdf") | Some("xml") => SourceFormat::Urdf,
            _ => SourceFormat::Toml,
        }
    }

    /// `"toml"` or `"urdf"`.
    pub const fn name(self) -> &'static str {
        match self {
            SourceFormat::Toml => "toml",
            SourceFormat::Urdf => "urdf",
        }
    }
}

/// A joint state in SI units (rad or m, and their rates), one entry per
/// joint: the heap form of [`scara_core::robots::JointState`].
#[derive(Clone, Debug, PartialEq, Default)]
pub struct JointState {
    /// Positions q.
    pub q: Vec<f64>,
    /// Velocities q̇.
    pub qd: Vec<f64>,
    /// Accelerations q̈.
    pub qdd: Vec<f64>,
}

/// A robot loaded from a file, with what the file said about it beside the model.
#[derive(Clone, Debug)]
pub struct LoadedRobot {
    /// The validated model.
    pub robot: AnyRobot,
    /// The robot's name (`name` in TOML, `<robot name>` in URDF).
    pub name: String,
    /// The joints' names, in the model's order.
    pub joint_names: Vec<String>,
    /// The example state of the file's `[state]` table, converted to SI.
    pub state: Option<JointState>,
    /// Things the loader changed or could not model, one sentence each.
    pub warnings: Vec<String>,
    /// Which format the robot came from.
    pub format: SourceFormat,
    /// The prescribed motion of the file's `[motion]` table (TOML only).
    pub motion: Option<LoadedMotion>,
}

impl LoadedRobot {
    /// The index of the joint named `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joint_names.iter().position(|n| n == name)
    }

    /// A core error about this robot as one sentence, the joint at fault
    /// named by its name (see [`core_error_message`]).
    pub fn describe(&self, err: &scara_core::Error) -> String {
        core_error_message(err, &self.joint_names)
    }
}

impl<const D: usize> From<scara_core::robots::JointState<D>> for JointState {
    fn from(s: scara_core::robots::JointState<D>) -> Self {
        JointState { q: s.q.to_vec(), qd: s.qd.to_vec(), qdd: s.qdd.to_vec() }
    }
}

/// `"revolute"` or `"prismatic"`.
pub fn joint_type_name(kind: JointType) -> &'static str {
    match kind {
        JointType::Revolute => "revolute",
        JointType::Prismatic => "prismatic",
    }
}

/// The same robot in a model of capacity `N` (a small robot runs in a small
/// scratch): the same joints, gravity, base and tool.
///
/// # Errors
/// [`scara_core::Error::TooManyJoints`] when the robot has more than `N` joints.
pub fn to_capacity<const M: usize, const N: usize>(
    robot: &scara_core::Robot<M>,
) -> scara_core::Result<scara_core::Robot<N>> {
    scara_core::Robot::tree(robot.joints())?
        .with_gravity(robot.gravity())?
        .with_base(robot.base())?
        .with_tool(robot.tool())
}

//! The loaded robot: a validated model with what its file said about it
//! (names, example state, prescribed motion, warnings).

use std::path::Path;

use scara_core::nalgebra::Isometry3;
use scara_core::{Frame, JointType};

use crate::error::core_error_message;
use crate::motion_spec::LoadedMotion;

/// The joint capacity of robots loaded from files.
pub const CAPACITY: usize = 128;

/// The gravity of a robot that does not give its own: standard gravity
/// along −z of the world frame, m/s², as URDF users and the Robotics Toolbox assume.
pub const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -scara_core::STANDARD_GRAVITY];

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
    /// Inertias no rigid body has (the triangle inequality broken), computed
    /// as given: one sentence each, naming the file, line, joint and moments.
    /// `strict` loading refuses them instead.
    pub physical_warnings: Vec<String>,
    /// Frames the file names beside the joints' link frames: a URDF's links
    /// (fixed ones included, merged for their mass) and fixed joints.
    pub frames: Vec<NamedFrame>,
    /// Which format the robot came from.
    pub format: SourceFormat,
    /// The prescribed motion of the file's `[motion]` table (TOML only).
    pub motion: Option<LoadedMotion>,
}

/// A named frame welded to a link (or to frame 0).
#[derive(Clone, Debug, PartialEq)]
pub struct NamedFrame {
    /// Its name in the file (a URDF link or fixed joint).
    pub name: String,
    /// The joint whose link carries it, `None` for frame 0.
    pub link: Option<usize>,
    /// Its pose in that link's frame.
    pub offset: Isometry3<f64>,
}

impl NamedFrame {
    /// The frame in the core's terms.
    pub fn frame(&self) -> Frame {
        Frame::Fixed { link: self.link, offset: self.offset }
    }
}

/// How a robot file is loaded.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// Refuse inertias that break the triangle inequality instead of
    /// warning (a TOML file may also say `strict = true`).
    pub strict: bool,
    /// The frame (a joint, URDF link or fixed joint name) to use as the
    /// tool, instead of the file's.
    pub tool: Option<String>,
}

impl LoadedRobot {
    /// A loaded robot of `robot` and its joint names, nothing else said about it.
    pub fn new(robot: AnyRobot, name: String, joint_names: Vec<String>, format: SourceFormat) -> Self {
        LoadedRobot {
            robot,
            name,
            joint_names,
            state: None,
            warnings: Vec::new(),
            physical_warnings: Vec::new(),
            frames: Vec::new(),
            format,
            motion: None,
        }
    }

    /// The index of the joint named `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joint_names.iter().position(|n| n == name)
    }

    /// The frame called `name`: a joint's link frame by the joint's name,
    /// `"tool"` (the robot's tool, whatever the file names so), a named
    /// frame of the file, or else `"base"` (frame 0; a URDF link named
    /// `base`, as ROS-Industrial's, is that link).
    pub fn frame(&self, name: &str) -> Option<Frame> {
        if let Some(i) = self.joint_index(name) {
            return Some(Frame::Link(i));
        }
        if name == "tool" {
            return Some(Frame::Tool);
        }
        match self.frames.iter().find(|f| f.name == name) {
            Some(f) => Some(f.frame()),
            None => (name == "base").then(|| Frame::Fixed { link: None, offset: Isometry3::identity() }),
        }
    }

    /// Every name [`LoadedRobot::frame`] knows, each once, for messages.
    pub fn frame_names(&self) -> Vec<&str> {
        let all = self.joint_names.iter().map(String::as_str).chain(["base", "tool"]);
        let mut seen = std::collections::HashSet::new();
        all.chain(self.frames.iter().map(|f| f.name.as_str())).filter(|name| seen.insert(*name)).collect()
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

/// The capacity robots of up to this many joints are computed in: their
/// scratch is a sixteenth of the loader's.
pub const SMALL_CAPACITY: usize = 8;

/// A computation that runs on a robot of any capacity, for
/// [`on_fitting_capacity`].
pub trait OnRobot {
    /// What it returns.
    type Output;
    /// Runs it on `robot`.
    fn run<const N: usize>(self, robot: &scara_core::Robot<N>) -> Self::Output;
}

/// Runs `job` on the robot in the smallest model that holds it: a model of
/// [`SMALL_CAPACITY`] for a small robot, the loaded model otherwise. Every
/// front end picks the capacity here, so that each runs a robot alike.
///
/// # Errors
/// What [`to_capacity`] returns (never, for a valid robot).
pub fn on_fitting_capacity<J: OnRobot>(robot: &AnyRobot, job: J) -> scara_core::Result<J::Output> {
    if robot.dof() <= SMALL_CAPACITY {
        Ok(job.run(&to_capacity::<CAPACITY, SMALL_CAPACITY>(robot)?))
    } else {
        Ok(job.run(robot))
    }
}

/// The same robot in a model of capacity `N` (a small robot runs in a small
/// scratch): the same joints, gravity, base, tool and payload.
///
/// # Errors
/// [`scara_core::Error::TooManyJoints`] when the robot has more than `N` joints.
pub fn to_capacity<const M: usize, const N: usize>(
    robot: &scara_core::Robot<M>,
) -> scara_core::Result<scara_core::Robot<N>> {
    scara_core::Robot::tree(robot.joints())?
        .with_gravity(robot.gravity())?
        .with_base(robot.base())?
        .with_tool_on(robot.tool_parent(), robot.tool())?
        .with_payload(robot.payload())
}

//! The loaded robot: a validated model with what its file said about it
//! (names, example state, prescribed motion, warnings).

use std::path::Path;

use scara_core::nalgebra::Isometry3;
use scara_core::{Frame, JointType};

use crate::error::{core_error_message, escape_controls};
use crate::motion_spec::LoadedMotion;
use crate::motor::MotorEnvelope;
use crate::pose::nearly_equal;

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
    /// MuJoCo's MJCF (XML, root `<mujoco>`).
    Mjcf,
}

impl SourceFormat {
    /// The format a path's extension names: `.urdf` (and `.xml`) is URDF,
    /// anything else TOML. The loader reads an XML file whose root is
    /// `<mujoco>` as MJCF, whichever of the two XML formats it is given.
    pub fn from_path(path: &Path) -> Self {
        match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
            Some("urdf") | Some("xml") => SourceFormat::Urdf,
            _ => SourceFormat::Toml,
        }
    }

    /// `"toml"`, `"urdf"` or `"mjcf"`.
    pub const fn name(self) -> &'static str {
        match self {
            SourceFormat::Toml => "toml",
            SourceFormat::Urdf => "urdf",
            SourceFormat::Mjcf => "mjcf",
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
    /// Each joint's motor envelope, in the model's order, from the file's
    /// `motor_rated_torque`, `motor_peak_torque` and `motor_max_speed`
    /// (TOML only); empty where no joint gives one. Read it with [`LoadedRobot::motor`].
    pub motors: Vec<MotorEnvelope>,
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

/// What gives a frame its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameSource {
    /// Frame 0, `base`.
    Base,
    /// The link frame of this joint, by the joint's name.
    Joint(usize),
    /// The robot's tool, `tool`.
    Tool,
    /// A frame the file names: a URDF link or fixed joint.
    File,
}

/// One named frame of a robot (see [`LoadedRobot::frame_entries`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameEntry<'a> {
    /// The name that calls it.
    pub name: &'a str,
    /// What gives it the name.
    pub source: FrameSource,
    /// The frame.
    pub frame: Frame,
    /// Whether another, different frame has the same name.
    pub ambiguous: bool,
}

impl FrameEntry<'_> {
    /// The frame as a message names it, e.g. `joint "b_link"'s link frame`.
    pub fn describe(&self) -> String {
        let name = escape_controls(self.name);
        match self.source {
            FrameSource::Base => "frame 0 (the base)".to_string(),
            FrameSource::Joint(_) => format!("joint \"{name}\"'s link frame"),
            FrameSource::Tool => "the robot's tool".to_string(),
            FrameSource::File => format!("the file's link or fixed joint \"{name}\""),
        }
    }

    /// Its name, told apart from another frame's of the same name by what it
    /// is (`b_link (joint)`, `b_link (file)`), for listings of every frame.
    pub fn label(&self) -> String {
        if !self.ambiguous {
            return self.name.to_string();
        }
        let what = match self.source {
            FrameSource::Base => "frame 0",
            FrameSource::Joint(_) => "joint",
            FrameSource::Tool => "tool",
            FrameSource::File => "file",
        };
        format!("{} ({what})", self.name)
    }
}

/// Why a name calls no frame.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FrameError {
    /// No frame has the name.
    #[error("the robot has no frame named \"{}\"", escape_controls(.0))]
    Unknown(String),
    /// Two different frames have it.
    #[error(
        "frame \"{}\" is ambiguous: it names {first} and {second}, two different frames{}",
        escape_controls(name),
        alias_text(aliases)
    )]
    Ambiguous {
        /// The name asked for.
        name: String,
        /// The first frame of that name, described.
        first: String,
        /// The second.
        second: String,
        /// A name that calls each of the two alone, where one does.
        aliases: [Option<String>; 2],
    },
}

fn alias_text(aliases: &[Option<String>; 2]) -> String {
    match aliases {
        [None, None] => String::new(),
        [a, b] => {
            let say = |n: &Option<String>| {
                n.as_ref().map_or("no other name".to_string(), |n| format!("\"{}\"", escape_controls(n)))
            };
            format!(" (also called {} and {})", say(a), say(b))
        }
    }
}

/// How a robot file is loaded.
///
/// ```
/// use std::path::Path;
/// use scara_io::{load_with, LoadOptions, SourceFormat};
/// // The Puma 560's published inertias: two break the triangle inequality.
/// let puma = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/puma560.toml"));
/// let loaded = load_with(puma, SourceFormat::Toml, &LoadOptions::default())?;
/// assert_eq!(loaded.physical_warnings.len(), 2, "{:?}", loaded.physical_warnings);
/// // Strict loading refuses the first of them, at its line.
/// let strict = LoadOptions { strict: true, ..LoadOptions::default() };
/// let err = load_with(puma, SourceFormat::Toml, &strict).unwrap_err();
/// assert!(err.line.is_some() && err.joint.is_some(), "{err}");
/// # Ok::<(), scara_io::LoadError>(())
/// ```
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
            motors: Vec::new(),
        }
    }

    /// The motor envelope of joint `i`: nothing given where the file gives none.
    pub fn motor(&self, i: usize) -> MotorEnvelope {
        self.motors.get(i).copied().unwrap_or_default()
    }

    /// The index of the joint named `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joint_names.iter().position(|n| n == name)
    }

    /// Every frame a name calls, in order: frame 0 as `base` (unless the
    /// file names a frame so: a URDF link `base`, as ROS-Industrial's, is
    /// that link), each joint's link frame by the joint's name, the robot's
    /// tool as `tool`, and the frames the file names (a URDF's links and
    /// fixed joints). Names given twice to one frame (a URDF's `tool`
    /// link that is the tool) are listed once; a name given to two
    /// different frames is listed for each, marked `ambiguous`.
    pub fn frame_entries(&self) -> Vec<FrameEntry<'_>> {
        let mut all: Vec<FrameEntry<'_>> = Vec::new();
        fn entry(name: &str, source: FrameSource, frame: Frame) -> FrameEntry<'_> {
            FrameEntry { name, source, frame, ambiguous: false }
        }
        if !self.frames.iter().any(|f| f.name == "base") {
            all.push(entry("base", FrameSource::Base, Frame::Fixed { link: None, offset: Isometry3::identity() }));
        }
        all.extend(self.joint_names.iter().enumerate().map(|(i, n)| entry(n, FrameSource::Joint(i), Frame::Link(i))));
        all.push(entry("tool", FrameSource::Tool, Frame::Tool));
        all.extend(self.frames.iter().map(|f| entry(&f.name, FrameSource::File, f.frame())));
        let mut kept: Vec<FrameEntry<'_>> = Vec::with_capacity(all.len());
        for e in all {
            let same_name: Vec<usize> = (0..kept.len()).filter(|&k| kept[k].name == e.name).collect();
            if same_name.iter().any(|&k| self.same_frame(kept[k].frame, e.frame)) {
                continue;
            }
            let ambiguous = !same_name.is_empty();
            for k in same_name {
                kept[k].ambiguous = true;
            }
            kept.push(FrameEntry { ambiguous, ..e });
        }
        kept
    }

    /// Whether two frames are one: on one link at one pose, to rounding.
    fn same_frame(&self, a: Frame, b: Frame) -> bool {
        match (a.attachment(&self.robot), b.attachment(&self.robot)) {
            (Ok((la, oa)), Ok((lb, ob))) => la == lb && nearly_equal(&oa, &ob, 1e-12),
            _ => false,
        }
    }

    /// The frame called `name` (see [`LoadedRobot::frame_entries`]).
    ///
    /// # Errors
    /// [`FrameError::Unknown`] when no frame has the name,
    /// [`FrameError::Ambiguous`] when two different frames have it, naming both.
    pub fn frame(&self, name: &str) -> std::result::Result<Frame, FrameError> {
        let entries = self.frame_entries();
        let mut called = entries.iter().filter(|e| e.name == name);
        let Some(first) = called.next() else { return Err(FrameError::Unknown(name.to_string())) };
        match called.next() {
            None => Ok(first.frame),
            Some(second) => {
                // What else reaches each of the two, so that the message can offer it.
                let other_name = |e: &FrameEntry<'_>| {
                    entries
                        .iter()
                        .find(|o| !o.ambiguous && self.same_frame(o.frame, e.frame))
                        .map(|o| o.name.to_string())
                };
                Err(FrameError::Ambiguous {
                    name: name.to_string(),
                    first: first.describe(),
                    second: second.describe(),
                    aliases: [first, second].map(other_name),
                })
            }
        }
    }

    /// Every name [`LoadedRobot::frame`] takes, each once, in order, for
    /// listings and messages (a name two frames share is left out).
    pub fn frame_names(&self) -> Vec<&str> {
        self.frame_entries().into_iter().filter(|e| !e.ambiguous).map(|e| e.name).collect()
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

/// The same robot in a model of capacity `N`: the same joints, gravity,
/// base, tool and payload. A loaded robot has the loader's [`CAPACITY`];
/// a program that holds robots of its own size (firmware, a small scratch)
/// takes it in its own.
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

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The seed's 3-axis SCARA, joints `j1`, `j2`, `j3`, as the modules'
    /// tests read files for it.
    pub(crate) fn seed() -> LoadedRobot {
        let names = ["j1", "j2", "j3"].map(String::from).to_vec();
        LoadedRobot::new(scara_core::robots::seed_scara(), "seed-scara".into(), names, SourceFormat::Toml)
    }
}

//! Robot files for scara: the TOML robot format and URDF, loaded into
//! [`scara_core`] robots, with errors that point at the line.
//!
//! This is the one loader of the project: the `scara-cli` binary and the
//! Python package both call [`load`] (or [`load_str`]).
//!
//! ```
//! let text = r#"
//! name = "two-link"
//! [[joints]]
//! a = 1.0
//! mass = 1.0
//! com = [-0.5, 0, 0]
//! inertia = { rod = { length = 1.0, axis = "x" } }
//! [[joints]]
//! a = 1.0
//! mass = 1.0
//! "#;
//! let loaded = scara_io::load_str(text, scara_io::SourceFormat::Toml, None)?;
//! assert_eq!(loaded.robot.dof(), 2);
//! assert_eq!(loaded.joint_names, ["j1", "j2"]);
//! # Ok::<(), scara_io::LoadError>(())
//! ```
//!
//! - TOML: standard DH (`convention = "dh"`), modified DH (`"mdh"`) or
//!   URDF-style placements (`"urdf"`); the format is documented key by key in
//!   `docs/robot-file.md`. Unknown keys are errors, with "did you mean".
//! - URDF: fixed joints merged into their parent link, any axis folded into
//!   the joint's placement, trees ordered as Pinocchio orders them
//!   (depth-first, sibling joints by name, which is file order wherever the
//!   file lists siblings in name order), continuous joints as revolute without limits, `<dynamics>` as
//!   friction, mimic joints as independent joints (with a warning). Meshes
//!   are never read.
//!
//! Every failure is a [`LoadError`] carrying the file, line, column, joint
//! and quantity, and what would be accepted.
#![warn(missing_docs)]
// A LoadError is a few hundred bytes of public, structured fields that the
// Python package reads; errors are the cold path, so they are not boxed.
#![allow(clippy::result_large_err)]

use std::ops::Range;
use std::path::Path;
use std::sync::Arc;

use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::{Joint, JointType, Quantity, Robot};

mod error;
mod motion;
mod pose;
mod toml_messages;
mod toml_robot;
mod urdf;
mod write;

pub use error::{ErrorKind, LoadError, Result};
pub use motion::{load_motion, load_motion_str, LoadedMotion, MotionSpec};
pub use pose::rpy;
pub use write::{to_toml, to_urdf};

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
}

/// Loads a robot file, TOML or URDF by its extension (`.urdf` or `.xml` is URDF).
///
/// # Errors
/// A [`LoadError`] of kind [`ErrorKind::Io`] when the file cannot be read
/// (missing, a directory, not UTF-8 text, empty), and of the other kinds when
/// its content is at fault.
pub fn load(path: &Path) -> Result<LoadedRobot> {
    let io = |message: String| LoadError::new(ErrorKind::Io, message).with_path(path);
    if path.is_dir() {
        return Err(io("is a directory, not a robot file".into()));
    }
    let bytes = std::fs::read(path).map_err(|e| {
        let reason = match e.kind() {
            std::io::ErrorKind::NotFound => "no such file".to_string(),
            std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
            _ => e.to_string(),
        };
        io(format!("cannot read the file: {reason}"))
    })?;
    let text = String::from_utf8(bytes)
        .map_err(|_| io("is not a text file (not UTF-8): expected a TOML or URDF robot file".into()))?;
    if text.contains('\0') {
        return Err(io("is not a text file (it holds NUL bytes): expected a TOML or URDF robot file".into()));
    }
    load_str(&text, SourceFormat::from_path(path), Some(path))
}

/// Loads a robot from the text of a file of `format`; `path`, if given, is
/// only used in error messages.
///
/// # Errors
/// See [`load`].
pub fn load_str(text: &str, format: SourceFormat, path: Option<&Path>) -> Result<LoadedRobot> {
    let text: Arc<str> = Arc::from(text);
    let located = |e: LoadError| {
        // An error in another file (a motion's samples) already says where it is.
        if e.has_source() {
            return e;
        }
        let e = e.with_source(&text);
        match path {
            Some(p) => e.with_path(p),
            None => e,
        }
    };
    if text.trim().is_empty() {
        return Err(located(LoadError::new(ErrorKind::Io, "the file is empty: expected a TOML or URDF robot file")));
    }
    match format {
        SourceFormat::Toml => toml_robot::load(&text, path.and_then(Path::parent)),
        SourceFormat::Urdf => urdf::load(&text),
    }
    .map_err(located)
}

/// A robot's joints and frames before validation, as the readers produce them.
pub(crate) struct RobotBuild {
    pub joints: Vec<Joint>,
    pub names: Vec<String>,
    pub gravity: Vector3<f64>,
    pub base: Isometry3<f64>,
    pub tool: Isometry3<f64>,
}

/// What would be accepted for a quantity the core rejected, in the terms of
/// the file's format (TOML keys, or URDF elements and attributes).
fn accepted(quantity: Quantity, format: SourceFormat) -> Option<&'static str> {
    Some(match (format, quantity) {
        (SourceFormat::Urdf, Quantity::Mass) => "<mass value=\"…\"/> in kg, zero or positive",
        (SourceFormat::Urdf, Quantity::CenterOfMass) => "<inertial><origin xyz=\"x y z\"/> in m, finite",
        (SourceFormat::Urdf, Quantity::Inertia) => {
            "<inertia ixx=\"…\" ixy=\"…\" ixz=\"…\" iyy=\"…\" iyz=\"…\" izz=\"…\"/> in kg·m² about the centre of \
             mass: a symmetric, positive semi-definite tensor whose principal moments each are at most the sum of the \
             other two"
        }
        (SourceFormat::Urdf, Quantity::Viscous | Quantity::Coulomb) => {
            "<dynamics damping=\"…\" friction=\"…\"/>, zero or positive"
        }
        (SourceFormat::Urdf, Quantity::PositionLimits) => "<limit lower=\"…\" upper=\"…\"/> with lower ≤ upper",
        (SourceFormat::Urdf, Quantity::VelocityLimit | Quantity::EffortLimit) => {
            "<limit velocity=\"…\" effort=\"…\"/>, zero or positive"
        }
        (SourceFormat::Urdf, _) => return None,
        (_, Quantity::Mass) => "a mass in kg, zero or positive",
        (_, Quantity::CenterOfMass) => "com = [x, y, z] in m, finite",
        (_, Quantity::Inertia) => {
            "[ixx, iyy, izz, ixy, ixz, iyz] in kg·m² about the centre of mass: a symmetric, positive semi-definite \
             tensor whose principal moments each are at most the sum of the other two (or a shape)"
        }
        (_, Quantity::Viscous | Quantity::Coulomb | Quantity::Armature) => "a coefficient, zero or positive",
        (_, Quantity::PositionLimits) => "limits = [lower, upper] with lower ≤ upper",
        (_, Quantity::VelocityLimit | Quantity::EffortLimit) => "a limit, zero or positive",
        (_, Quantity::Gravity) => "gravity = [x, y, z] in m/s², finite",
        (_, Quantity::Base | Quantity::Tool) => "{ xyz = [x, y, z], rpy = [roll, pitch, yaw] }, finite",
        _ => return None,
    })
}

/// Validates a robot through the core, mapping its errors to the joint's name
/// and, through `locate`, to the span of the quantity in the file.
pub(crate) fn build_robot(
    build: RobotBuild,
    name: String,
    format: SourceFormat,
    locate: impl Fn(Option<usize>, Option<Quantity>) -> Option<Range<usize>>,
) -> Result<LoadedRobot> {
    let fault = |e: scara_core::Error| {
        let kind = match e {
            scara_core::Error::NoJoints | scara_core::Error::TooManyJoints { .. } => ErrorKind::Format,
            _ => ErrorKind::Physics,
        };
        let mut message = e.to_string();
        // The core prefixes "joint {i}: "; the name replaces it.
        if let Some(i) = e.joint() {
            message = message.trim_start_matches(&format!("joint {i}: ")).to_string();
        }
        let mut err = LoadError::new(kind, message);
        if let Some(i) = e.joint() {
            err.joint = build.names.get(i).cloned();
        }
        if let Some(q) = e.quantity() {
            err.quantity = Some(q.name().to_string());
            err.help = accepted(q, format).map(str::to_string);
        }
        if let Some(span) = locate(e.joint(), e.quantity()) {
            err = err.with_span(span);
        }
        err
    };
    let robot = Robot::tree(&build.joints)
        .and_then(|r| r.with_gravity(build.gravity))
        .and_then(|r| r.with_base(build.base))
        .and_then(|r| r.with_tool(build.tool))
        .map_err(fault)?;
    Ok(LoadedRobot { robot, name, joint_names: build.names, state: None, warnings: Vec::new(), format, motion: None })
}

/// `"revolute"` or `"prismatic"`.
pub fn joint_type_name(kind: JointType) -> &'static str {
    match kind {
        JointType::Revolute => "revolute",
        JointType::Prismatic => "prismatic",
    }
}

//! From the joints a reader produced to a validated robot: the core checks
//! the model, and its errors are put in the file's terms.

use std::ops::Range;

use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::{Joint, Link, Quantity, Robot};

use crate::error::{ErrorKind, LoadError, Result};
use crate::robot::{LoadedRobot, NamedFrame, SourceFormat};

/// A robot's joints and frames before validation, as the readers produce them.
pub(crate) struct RobotBuild {
    pub joints: Vec<Joint>,
    pub names: Vec<String>,
    pub gravity: Vector3<f64>,
    pub base: Isometry3<f64>,
    pub tool: Isometry3<f64>,
    /// The joint whose link carries the tool; the last when `None`.
    pub tool_parent: Option<usize>,
    pub payload: Link,
    pub frames: Vec<NamedFrame>,
}

impl RobotBuild {
    /// A build of these joints with the defaults: standard gravity, no base,
    /// tool or payload, no named frames.
    pub(crate) fn new(joints: Vec<Joint>, names: Vec<String>) -> Self {
        RobotBuild {
            joints,
            names,
            gravity: Vector3::from(crate::robot::DEFAULT_GRAVITY),
            base: Isometry3::identity(),
            tool: Isometry3::identity(),
            tool_parent: None,
            payload: Link::default(),
            frames: Vec::new(),
        }
    }
}

/// A validated robot and the inertias in it that no rigid body has, as
/// located errors: the loader warns of them, or refuses the first when strict.
pub(crate) struct Built {
    pub loaded: LoadedRobot,
    pub inconsistent: Vec<LoadError>,
    /// The file asked for strict loading (`strict = true`).
    pub strict: bool,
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
/// and, through `locate`, to the span of the quantity in the file; the
/// triangle inequality is left to the caller ([`Built::inconsistent`]).
pub(crate) fn build_robot(
    build: RobotBuild,
    name: String,
    format: SourceFormat,
    locate: impl Fn(Option<usize>, Option<Quantity>) -> Option<Range<usize>>,
) -> Result<Built> {
    let fault = |e: scara_core::Error| {
        let kind = match e.category() {
            scara_core::Category::Size => ErrorKind::Format,
            _ => ErrorKind::Physics,
        };
        let mut err = LoadError::new(kind, crate::error::core_error_detail(&e, &build.names));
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
    let tool_parent = build.tool_parent.unwrap_or(build.joints.len().saturating_sub(1));
    let robot = Robot::tree(&build.joints)
        .and_then(|r| r.with_gravity(build.gravity))
        .and_then(|r| r.with_base(build.base))
        .and_then(|r| r.with_tool_on(tool_parent, build.tool))
        .and_then(|r| r.with_payload(build.payload))
        .map_err(fault)?;
    let inconsistent = robot.triangle_errors().map(fault).collect();
    let mut loaded = LoadedRobot::new(robot, name, build.names, format);
    loaded.frames = build.frames;
    Ok(Built { loaded, inconsistent, strict: false })
}

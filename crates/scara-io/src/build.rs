//! From the joints a reader produced to a validated robot: the core checks
//! the model, and its errors are put in the file's terms.

use std::convert::Infallible;
use std::ops::Range;

use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::{Joint, Link, Quantity, Robot};

use crate::error::{ErrorKind, LoadError, Result};
use crate::robot::{AnyRobot, LoadedRobot, NamedFrame, SourceFormat};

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
/// The robot is boxed: a model of the loader's capacity is over 100 kB, and
/// an unoptimised build would keep copies of it in every frame it passes
/// through, more than a thread's stack.
pub(crate) struct Built {
    pub loaded: Box<LoadedRobot>,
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
        (SourceFormat::Mjcf, Quantity::Mass) => "<inertial mass=\"…\"/> or geoms' mass or density, zero or positive",
        (SourceFormat::Mjcf, Quantity::CenterOfMass) => "<inertial pos=\"x y z\"/> in m, finite",
        (SourceFormat::Mjcf, Quantity::Inertia) => {
            "<inertial diaginertia=\"…\"/> or fullinertia=\"ixx iyy izz ixy ixz iyz\" in kg·m² about the centre of \
             mass: principal moments each at most the sum of the other two (<compiler balanceinertia=\"true\"/> \
             balances them)"
        }
        (SourceFormat::Mjcf, Quantity::Viscous | Quantity::Coulomb) => {
            "<joint damping=\"…\" frictionloss=\"…\"/>, zero or positive"
        }
        (SourceFormat::Mjcf, Quantity::Armature) => "<joint armature=\"…\"/>, zero or positive",
        (SourceFormat::Mjcf, Quantity::PositionLimits) => "<joint range=\"lower upper\"/> with lower < upper",
        (SourceFormat::Mjcf, Quantity::EffortLimit) => "<motor forcerange=\"…\" ctrlrange=\"…\"/> symmetric about 0",
        (SourceFormat::Mjcf, _) => return None,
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
    let robot = model(&build).map_err(fault)?;
    let inconsistent = robot.triangle_errors().map(fault).collect();
    let Ok(mut loaded) = on_heap(|| Ok::<_, Infallible>(LoadedRobot::new(*robot, name, build.names, format)));
    loaded.frames = build.frames;
    Ok(Built { loaded, inconsistent, strict: false })
}

/// The core's model of `build`, boxed: each step made in a frame of its own,
/// the robot kept on the heap between them (see [`Built`]).
fn model(build: &RobotBuild) -> scara_core::Result<Box<AnyRobot>> {
    let tool_parent = build.tool_parent.unwrap_or(build.joints.len().saturating_sub(1));
    let robot = on_heap(|| Robot::tree(&build.joints))?;
    let robot = on_heap(|| (*robot).with_gravity(build.gravity))?;
    let robot = on_heap(|| (*robot).with_base(build.base))?;
    let robot = on_heap(|| (*robot).with_tool_on(tool_parent, build.tool))?;
    on_heap(|| robot.with_payload(build.payload))
}

/// What `make` makes, moved to the heap within this call's frame, so that
/// the caller's frame holds no copy of it.
#[inline(never)]
fn on_heap<T, E>(make: impl FnOnce() -> std::result::Result<T, E>) -> std::result::Result<Box<T>, E> {
    make().map(Box::new)
}

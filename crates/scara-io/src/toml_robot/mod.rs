//! The TOML robot format (documented key by key in `docs/robot-file.md`).

use std::path::Path;
use std::sync::Arc;

use toml::Spanned;

use scara_core::nalgebra::Vector3;
use scara_core::JointType;

use crate::build::{build_robot, RobotBuild};
use crate::error::{ErrorKind, LoadError, Result};
use crate::motion::Context;
use crate::robot::{JointState, LoadedRobot, SourceFormat};
use crate::toml_messages::{default_name, parse_error, plural};

mod joint;
mod reader;
mod schema;
mod shapes;
mod spans;

use joint::read_joint;
use reader::Reader;
use schema::{AngleUnit, Convention, FileToml, StateToml};
use spans::{FileSpans, JointSpans};

/// Loads a robot from the text of a TOML robot file.
pub(crate) fn load(text: &Arc<str>, dir: Option<&Path>) -> Result<LoadedRobot> {
    let file: FileToml = toml::from_str(text).map_err(|e| parse_error(&e, text))?;
    let mut spans = FileSpans::default();
    let mut top = Vec::new();
    let convention = file.convention.as_ref().map_or(Convention::Dh, |c| *c.get_ref());
    let deg = file.angles.as_ref().is_some_and(|a| *a.get_ref() == AngleUnit::Deg);
    let angle = if deg { std::f64::consts::PI / 180.0 } else { 1.0 };
    let mut reader = Reader { joint: None, spans: &mut top };
    let gravity =
        reader.vector("gravity", &file.gravity, [0.0, 0.0, -9.81], "gravity = [x, y, z] in m/s², world frame")?;
    let base = reader.pose("base", &file.base, angle)?;
    let tool = reader.pose("tool", &file.tool, angle)?;
    let no_joints = |span| {
        LoadError::new(ErrorKind::Format, "the file has no joints")
            .with_quantity("joints")
            .with_help("add a [[joints]] table for each joint, base to tip")
            .with_span(span)
    };
    let Some(joint_tables) = &file.joints else { return Err(no_joints(0..0)) };
    if joint_tables.get_ref().is_empty() {
        return Err(no_joints(joint_tables.span()));
    }
    let mut joints = Vec::new();
    let mut names: Vec<String> = Vec::new();
    for (i, j) in joint_tables.get_ref().iter().enumerate() {
        let name = j.name.as_ref().map_or_else(|| default_name(i), |n| n.get_ref().clone());
        let mut js = JointSpans { spans: Vec::new(), whole: joint_tables.span() };
        if let Some(n) = &j.name {
            js.spans.push(("name", n.span()));
            js.whole = n.span();
            if names.contains(n.get_ref()) {
                return Err(LoadError::new(ErrorKind::Format, format!("a joint named \"{name}\" comes earlier"))
                    .with_span(n.span())
                    .with_joint(name.clone())
                    .with_quantity("name")
                    .with_help("every joint needs its own name"));
            }
        }
        let joint = read_joint(i, j, &name, &names, convention, angle, &mut js)?;
        names.push(name);
        joints.push(joint);
        spans.joints.push(js);
    }
    spans.top = top;
    let kinds: Vec<JointType> = joints.iter().map(|j| j.kind).collect();
    let state = file.state.as_ref().map(|s| read_state(s, &kinds, &names, angle)).transpose()?;
    let motion = match &file.motion {
        None => None,
        Some(m) => {
            let cx =
                Context { kinds: &kinds, names: &names, angle, state: state.as_ref(), dir: dir.map(Path::to_path_buf) };
            Some(m.get_ref().read(m.span(), &cx)?)
        }
    };
    let name = file.name.as_ref().map_or_else(|| "robot".to_string(), |n| n.get_ref().clone());
    let build = RobotBuild { joints, names, gravity: Vector3::from(gravity), base, tool };
    let mut loaded = build_robot(build, name, SourceFormat::Toml, |joint, quantity| spans.locate(joint, quantity))?;
    loaded.state = state;
    loaded.motion = motion;
    Ok(loaded)
}

/// The file's `[state]` in SI: one number per joint for each of q, q̇, q̈
/// (zero where a key is left out), revolute entries scaled by `angle`.
fn read_state(s: &StateToml, kinds: &[JointType], names: &[String], angle: f64) -> Result<JointState> {
    let read = |key: &'static str, v: &Option<Spanned<Vec<f64>>>| -> Result<Vec<f64>> {
        let Some(v) = v else { return Ok(vec![0.0; kinds.len()]) };
        let items = v.get_ref();
        if items.len() != kinds.len() {
            return Err(LoadError::new(
                ErrorKind::Format,
                format!(
                    "state {key} has {} number{}, expected {} (one per joint)",
                    items.len(),
                    plural(items.len()),
                    kinds.len()
                ),
            )
            .with_span(v.span())
            .with_quantity(key)
            .with_help(format!("{key} = [{}]", names.join(", "))));
        }
        if let Some(x) = items.iter().find(|x| !x.is_finite()) {
            return Err(LoadError::new(ErrorKind::Format, format!("state {key} holds {x}, not a finite number"))
                .with_span(v.span())
                .with_quantity(key));
        }
        Ok(items.iter().zip(kinds).map(|(x, k)| if *k == JointType::Revolute { x * angle } else { *x }).collect())
    };
    Ok(JointState { q: read("q", &s.q)?, qd: read("qd", &s.qd)?, qdd: read("qdd", &s.qdd)? })
}

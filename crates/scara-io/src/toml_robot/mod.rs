//! The TOML robot format (documented key by key in `docs/robot-file.md`).

use std::collections::HashMap;
use std::ops::Range;
use std::path::Path;
use std::sync::Arc;

use toml::Spanned;

use scara_core::nalgebra::Vector3;
use scara_core::{JointType, Link};

use crate::build::{build_robot, Built, RobotBuild};
use crate::error::{did_you_mean, name_list, quote, ErrorKind, LoadError, Result};
use crate::motion::Context;
use crate::motor::MotorEnvelope;
use crate::names::{name_fault, NameFault, NameRole};
use crate::robot::{JointState, NamedFrame, SourceFormat, CAPACITY, DEFAULT_GRAVITY};
use crate::toml_messages::{default_name, parse_error, plural};

mod joint;
mod schema;
mod spans;

use crate::toml_values::{payload_link, PayloadToml, Reader};
use joint::{read_joint, read_motor};
use schema::{AngleUnit, Convention, FileToml, FrameToml, Joints, StateToml};
use spans::{FileSpans, JointSpans};

/// Loads a robot from the text of a TOML robot file.
pub(crate) fn load(text: &Arc<str>, dir: Option<&Path>) -> Result<Built> {
    let file: FileToml = toml::from_str(text).map_err(|e| parse_error(&e, text))?;
    // The joints are counted first: a file of very many is refused before any work.
    let no_joints = |span| {
        LoadError::new(ErrorKind::Format, "the file has no joints")
            .with_quantity("joints")
            .with_help("add a [[joints]] table for each joint, base to tip")
            .with_span(span)
    };
    let Some(joint_tables) = &file.joints else { return Err(no_joints(0..0)) };
    let listed = joint_tables.get_ref();
    if listed.count > CAPACITY {
        let span = listed.first_extra.clone().unwrap_or_else(|| joint_tables.span());
        return Err(LoadError::new(
            ErrorKind::Format,
            format!("the robot has {} joints, more than this build's capacity of {CAPACITY}", listed.count),
        )
        .with_span(span)
        .with_quantity("joints")
        .with_help(format!("scara models robots of up to {CAPACITY} joints")));
    }
    if listed.tables.is_empty() {
        return Err(no_joints(joint_tables.span()));
    }
    let mut spans = FileSpans::default();
    let mut top = Vec::new();
    let convention = file.convention.as_ref().map_or(Convention::Dh, |c| *c.get_ref());
    let deg = file.angles.as_ref().is_some_and(|a| *a.get_ref() == AngleUnit::Deg);
    let angle = if deg { std::f64::consts::PI / 180.0 } else { 1.0 };
    let mut warnings: Vec<String> = Vec::new();
    let mut reader = Reader { joint: None, spans: &mut top };
    let gravity =
        reader.vector("gravity", &file.gravity, DEFAULT_GRAVITY, "gravity = [x, y, z] in m/s², world frame")?;
    let base = reader.pose("base", &file.base, angle)?;
    let tool = reader.pose("tool", &file.tool, angle)?;
    let payload = match &file.payload {
        None => Link::default(),
        Some(p) => read_payload(p, &mut reader)?,
    };
    warnings.extend(weightless(&payload, "the payload"));
    let strict = file.strict.as_ref().is_some_and(|s| *s.get_ref());
    if let Some(n) = &file.name {
        check_name(n.get_ref(), n.span(), "the robot's name", None)?;
    }
    let mut joints = Vec::new();
    let mut motors = Vec::new();
    let mut names: Vec<String> = Vec::new();
    // Each name so far, with the joint that has it.
    let mut taken: HashMap<String, usize> = HashMap::new();
    for (i, table) in listed.tables.iter().enumerate() {
        let j = table.get_ref();
        let name = j.name.as_ref().map_or_else(|| default_name(i), |n| n.get_ref().clone());
        let mut js = JointSpans { spans: Vec::new(), whole: table.span() };
        if let Some(n) = &j.name {
            js.spans.push(("name", n.span()));
            js.whole = n.span();
            check_name(&name, n.span(), "a joint's name", Some(&name))?;
        }
        if let Some(&k) = taken.get(&name) {
            return Err(duplicate(text, listed, i, k, &name, js.whole.clone()));
        }
        let joint = read_joint(i, j, &name, &names, convention, angle, &mut js)?;
        motors.push(read_motor(j, &name, &joint, &mut js)?);
        warnings.extend(weightless(&joint.link, &format!("joint {}: the link", quote(&name))));
        taken.insert(name.clone(), i);
        names.push(name);
        joints.push(joint);
        spans.joints.push(js);
    }
    spans.top = top;
    let kinds: Vec<JointType> = joints.iter().map(|j| j.kind).collect();
    let state = file.state.as_ref().map(|s| read_state(s, &kinds, &names, angle)).transpose()?;
    let name = file.name.as_ref().map_or_else(|| "robot".to_string(), |n| n.get_ref().clone());
    let tool_parent = tool_link(&file, &names)?;
    let frames = file.frames.as_deref().unwrap_or_default();
    let frames = frames.iter().map(|f| read_frame(f, &names, angle)).collect::<Result<Vec<_>>>()?;
    let build = RobotBuild {
        gravity: Vector3::from(gravity),
        base,
        tool,
        tool_parent,
        payload,
        frames,
        ..RobotBuild::new(joints, names)
    };
    let mut built = build_robot(build, name, SourceFormat::Toml, |joint, quantity| spans.locate(joint, quantity))?;
    built.loaded.state = state;
    if motors.iter().any(MotorEnvelope::is_given) {
        built.loaded.motors = motors;
    }
    // A Cartesian motion becomes joint motion on the robot built: the motion is read last.
    if let Some(m) = &file.motion {
        let loaded = &built.loaded;
        let (names, state) = (&loaded.joint_names, loaded.state.as_ref());
        let cx = Context { kinds: &kinds, names, angle, state, dir: dir.map(Path::to_path_buf), robot: loaded };
        let motion = m.get_ref().read(m.span(), &cx)?;
        built.loaded.motion = Some(motion);
    }
    built.loaded.warnings = warnings;
    built.strict = strict;
    Ok(built)
}

/// The warning for a `body` (a link, the payload) of mass 0 but an
/// inertia: it turns with inertia yet has no weight, which is seldom meant.
fn weightless(link: &Link, body: &str) -> Option<String> {
    (link.mass == 0.0 && link.inertia.amax() > 0.0).then(|| {
        format!(
            "{body}'s mass is 0 but its inertia is not: it turns with inertia yet has no weight \
             (give its mass if it has one; a rotor's inertia is `armature`)"
        )
    })
}

/// The joint whose link carries the tool, when `tool` names one (`link = "…"`).
fn tool_link(file: &FileToml, names: &[String]) -> Result<Option<usize>> {
    if let Some(link) = file.base.as_ref().and_then(|b| b.get_ref().link.as_ref()) {
        return Err(LoadError::new(ErrorKind::Format, "base has no `link`: the base is frame 0 in the world")
            .with_span(link.span())
            .with_quantity("base")
            .with_help("base = { xyz = [x, y, z], rpy = [roll, pitch, yaw] }"));
    }
    let Some(link) = file.tool.as_ref().and_then(|t| t.get_ref().link.as_ref()) else { return Ok(None) };
    match names.iter().position(|n| n == link.get_ref()) {
        Some(i) => Ok(Some(i)),
        None => {
            let mut help = format!("link = the name of the joint whose link carries the tool: {}", name_list(names));
            if let Some(close) = did_you_mean(link.get_ref(), names.iter().map(String::as_str)) {
                help = format!("did you mean \"{close}\"? {help}");
            }
            Err(LoadError::new(ErrorKind::Format, format!("tool link {} is not a joint", quote(link.get_ref())))
                .with_span(link.span())
                .with_quantity("tool")
                .with_help(help))
        }
    }
}

/// A `[[frames]]` table: its name (as a URDF's link names go: `base` and
/// `tool` allowed, a name shared with another frame ambiguous where it is
/// used), the link that carries it and its pose there.
fn read_frame(f: &Spanned<FrameToml>, names: &[String], angle: f64) -> Result<NamedFrame> {
    let t = f.get_ref();
    let name = t.name.get_ref();
    if let Some(fault) = name_fault(name, NameRole::Urdf) {
        return Err(LoadError::new(ErrorKind::Format, format!("a frame's name {fault}"))
            .with_span(t.name.span())
            .with_quantity("frames")
            .with_help(fault.help()));
    }
    let wanted = t.link.get_ref();
    let link = joint_named(wanted, names, "link = \"base\" or the name of the joint whose link carries it").map_err(
        |help| {
            LoadError::new(ErrorKind::Format, format!("frame {}: link {} is not a joint", quote(name), quote(wanted)))
                .with_span(t.link.span())
                .with_quantity("frames")
                .with_help(help)
        },
    )?;
    let mut spans = Vec::new();
    let mut reader = Reader { joint: None, spans: &mut spans };
    let offset = reader.placed(&t.xyz, &t.rpy, &t.quat, angle)?;
    Ok(NamedFrame { name: name.clone(), link, offset })
}

/// The joint of `names` that `wanted` names, `None` for `base` (frame 0);
/// for a name that is neither, the help: `what`, the names and a "did you mean".
pub(super) fn joint_named(wanted: &str, names: &[String], what: &str) -> std::result::Result<Option<usize>, String> {
    if wanted == "base" {
        return Ok(None);
    }
    names.iter().position(|n| n == wanted).map(Some).ok_or_else(|| {
        let help = format!("{what}: {}", name_list(names));
        match did_you_mean(wanted, names.iter().map(String::as_str)) {
            Some(close) => format!("did you mean \"{close}\"? {help}"),
            None => help,
        }
    })
}

/// The `[payload]` table: mass, centre of mass in the tool frame, inertia
/// about it (components or a shape, as a link's).
fn read_payload(p: &Spanned<PayloadToml>, reader: &mut Reader<'_>) -> Result<Link> {
    reader.spans.push(("payload", p.span()));
    let t = p.get_ref();
    payload_link(&t.mass, &t.com, &t.inertia)
}

/// Refuses a name that the one rule of names refuses (see
/// [`crate::names`]), at its span; `joint` is the joint's name, `None` for
/// the robot's.
fn check_name(name: &str, span: Range<usize>, what: &str, joint: Option<&str>) -> Result<()> {
    let role = if joint.is_some() { NameRole::Joint } else { NameRole::Robot };
    let Some(fault) = name_fault(name, role) else { return Ok(()) };
    let message = match fault {
        NameFault::Reserved => format!(
            "a joint may not be named \"{name}\": \"{name}\" names the robot's {name} frame (parent = \"base\" is the world)"
        ),
        _ => format!("{what} {fault}"),
    };
    let e = LoadError::new(ErrorKind::Format, message).with_span(span).with_quantity("name").with_help(fault.help());
    Err(match joint {
        Some(j) => e.with_joint(j),
        None => e,
    })
}

/// 1-based line of byte `offset` of `text`.
fn line_of(text: &str, offset: usize) -> usize {
    let offset = offset.min(text.len());
    text.as_bytes()[..offset].iter().filter(|&&b| b == b'\n').count() + 1
}

/// The error of joint `i` whose name (its own, or its default) joint `k` already has.
fn duplicate(text: &str, listed: &Joints, i: usize, k: usize, name: &str, span: Range<usize>) -> LoadError {
    let earlier = listed.tables[k].get_ref();
    let (earlier_line, earlier_default) = match &earlier.name {
        Some(n) => (line_of(text, n.span().start), false),
        None => (line_of(text, listed.tables[k].span().start), true),
    };
    let own_default = listed.tables[i].get_ref().name.is_none();
    let how = |default: bool| if default { "by default (it has no `name`)" } else { "by its `name`" };
    let message = format!(
        "joint {} is named {} {}, as joint {} (line {earlier_line}) is {}",
        i + 1,
        quote(name),
        how(own_default),
        k + 1,
        how(earlier_default)
    );
    let help = if own_default || earlier_default {
        "every joint needs its own name: a joint without `name` is called j1, j2, … by its place, so name it, or \
         rename the joint that has its name"
    } else {
        "every joint needs its own name"
    };
    LoadError::new(ErrorKind::Format, message).with_span(span).with_joint(name).with_quantity("name").with_help(help)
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
            .with_help(format!("{key} = [{}]", name_list(names))));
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

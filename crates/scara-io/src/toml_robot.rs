//! The TOML robot format (documented key by key in `docs/robot-file.md`).

use std::ops::Range;
use std::path::Path;
use std::sync::Arc;

use serde::Deserialize;
use toml::Spanned;

use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::{Axis, Joint, JointType, Limits, Link, Quantity};

use crate::error::{did_you_mean, ErrorKind, LoadError, Result};
use crate::motion::{Context, MotionToml};
use crate::pose::{axis_joint, from_xyz_rpy};
use crate::toml_messages::{default_name, parse_error};
use crate::{build_robot, JointState, LoadedRobot, RobotBuild, SourceFormat};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileToml {
    name: Option<Spanned<String>>,
    convention: Option<Spanned<Convention>>,
    angles: Option<Spanned<AngleUnit>>,
    gravity: Option<Spanned<Vec<f64>>>,
    base: Option<Spanned<PoseToml>>,
    tool: Option<Spanned<PoseToml>>,
    joints: Option<Spanned<Vec<JointToml>>>,
    state: Option<StateToml>,
    motion: Option<Spanned<MotionToml>>,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
enum Convention {
    #[default]
    Dh,
    Mdh,
    Urdf,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
enum AngleUnit {
    #[default]
    Rad,
    Deg,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
enum KindToml {
    #[default]
    Revolute,
    Prismatic,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PoseToml {
    xyz: Option<Spanned<Vec<f64>>>,
    rpy: Option<Spanned<Vec<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JointToml {
    name: Option<Spanned<String>>,
    #[serde(rename = "type")]
    kind: Option<Spanned<KindToml>>,
    parent: Option<Spanned<String>>,
    theta: Option<Spanned<f64>>,
    d: Option<Spanned<f64>>,
    a: Option<Spanned<f64>>,
    alpha: Option<Spanned<f64>>,
    xyz: Option<Spanned<Vec<f64>>>,
    rpy: Option<Spanned<Vec<f64>>>,
    axis: Option<Spanned<Vec<f64>>>,
    mass: Option<Spanned<f64>>,
    com: Option<Spanned<Vec<f64>>>,
    inertia: Option<Spanned<toml::Value>>,
    viscous: Option<Spanned<f64>>,
    coulomb: Option<Spanned<f64>>,
    armature: Option<Spanned<f64>>,
    limits: Option<Spanned<Vec<f64>>>,
    velocity_limit: Option<Spanned<f64>>,
    effort_limit: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StateToml {
    q: Option<Spanned<Vec<f64>>>,
    qd: Option<Spanned<Vec<f64>>>,
    qdd: Option<Spanned<Vec<f64>>>,
}

/// Where each quantity of one joint was written, to point errors at it.
#[derive(Default, Clone)]
pub(crate) struct JointSpans {
    spans: Vec<(&'static str, Range<usize>)>,
    whole: Range<usize>,
}

impl JointSpans {
    fn get(&self, key: &str) -> Option<Range<usize>> {
        self.spans.iter().find(|(k, _)| *k == key).map(|(_, s)| s.clone())
    }
}

/// Spans of the quantities of the whole file, for errors found after parsing.
#[derive(Default)]
pub(crate) struct FileSpans {
    pub(crate) joints: Vec<JointSpans>,
    top: Vec<(&'static str, Range<usize>)>,
}

impl FileSpans {
    /// The key and span in the file where a core error about `quantity` of `joint` points.
    pub(crate) fn locate(&self, joint: Option<usize>, quantity: Option<Quantity>) -> Option<Range<usize>> {
        let keys: &[&str] = match quantity? {
            Quantity::Mass => &["mass"],
            Quantity::CenterOfMass => &["com"],
            Quantity::Inertia | Quantity::Shape => &["inertia"],
            Quantity::Placement => &["theta", "d", "xyz", "rpy", "axis", "a", "alpha"],
            Quantity::LinkFrame => &["a", "alpha", "axis"],
            Quantity::Viscous => &["viscous"],
            Quantity::Coulomb => &["coulomb"],
            Quantity::Armature => &["armature"],
            Quantity::PositionLimits => &["limits"],
            Quantity::VelocityLimit => &["velocity_limit"],
            Quantity::EffortLimit => &["effort_limit"],
            Quantity::Parent => &["parent"],
            Quantity::Gravity => &["gravity"],
            Quantity::Base => &["base"],
            Quantity::Tool => &["tool"],
            _ => &[],
        };
        match joint {
            Some(i) => {
                let spans = self.joints.get(i)?;
                keys.iter().find_map(|k| spans.get(k)).or_else(|| Some(spans.whole.clone()))
            }
            None => keys.iter().find_map(|k| self.top.iter().find(|(t, _)| t == k).map(|(_, s)| s.clone())),
        }
    }
}

/// Reads numbers out of the file's structure, checking lengths and finiteness,
/// recording where each quantity was written.
struct Reader<'a> {
    joint: Option<String>,
    spans: &'a mut Vec<(&'static str, Range<usize>)>,
}

impl Reader<'_> {
    fn fault(&self, key: &str, span: Range<usize>, message: String, help: &str) -> LoadError {
        let mut e = LoadError::new(ErrorKind::Format, message).with_span(span).with_quantity(key).with_help(help);
        e.joint = self.joint.clone();
        e
    }

    fn number(&mut self, key: &'static str, value: &Option<Spanned<f64>>, default: f64, unit: &str) -> Result<f64> {
        let Some(v) = value else { return Ok(default) };
        self.spans.push((key, v.span()));
        let x = *v.get_ref();
        if !x.is_finite() {
            return Err(self.fault(key, v.span(), format!("{key} is {x}, not a finite number"), unit));
        }
        Ok(x)
    }

    fn vector<const L: usize>(
        &mut self,
        key: &'static str,
        value: &Option<Spanned<Vec<f64>>>,
        default: [f64; L],
        what: &str,
    ) -> Result<[f64; L]> {
        let Some(v) = value else { return Ok(default) };
        self.spans.push((key, v.span()));
        let items = v.get_ref();
        if items.len() != L {
            let message = format!("{key} has {} number{}, expected {L}", items.len(), plural(items.len()));
            return Err(self.fault(key, v.span(), message, what));
        }
        if let Some(x) = items.iter().find(|x| !x.is_finite()) {
            return Err(self.fault(key, v.span(), format!("{key} holds {x}, not a finite number"), what));
        }
        let mut out = [0.0; L];
        out.copy_from_slice(items);
        Ok(out)
    }

    fn pose(&mut self, key: &'static str, value: &Option<Spanned<PoseToml>>, angle: f64) -> Result<Isometry3<f64>> {
        let Some(p) = value else { return Ok(Isometry3::identity()) };
        self.spans.push((key, p.span()));
        let mut inner = Vec::new();
        let mut reader = Reader { joint: self.joint.clone(), spans: &mut inner };
        let xyz = reader.vector("xyz", &p.get_ref().xyz, [0.0; 3], "xyz = [x, y, z] in m")?;
        let rpy = reader.vector("rpy", &p.get_ref().rpy, [0.0; 3], "rpy = [roll, pitch, yaw] as in URDF")?;
        Ok(from_xyz_rpy(xyz, rpy.map(|r| r * angle)))
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

const INERTIA_HELP: &str = "inertia = [ixx, iyy, izz, ixy, ixz, iyz] in kg·m² about the centre of mass, or a shape: \
{ rod = { length = 1.0, axis = \"x\" } }, { cylinder = { radius = 0.05, length = 1.0, axis = \"z\" } }, \
{ box = { size = [0.1, 0.1, 0.5] } }, { sphere = { radius = 0.1 } }";

/// The link's inertia about its centre of mass, from components or a shape.
fn inertia(value: &Spanned<toml::Value>, mass: f64, com: Vector3<f64>, joint: &str) -> Result<Link> {
    let fault = |message: String| {
        LoadError::new(ErrorKind::Format, message)
            .with_span(value.span())
            .with_joint(joint)
            .with_quantity("inertia")
            .with_help(INERTIA_HELP)
    };
    let number = |v: &toml::Value, what: &str| -> Result<f64> {
        let x = match v {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(i) => *i as f64,
            other => return Err(fault(format!("inertia: {what} is {}, not a number", other.type_str()))),
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(fault(format!("inertia: {what} is {x}, not a finite number")))
        }
    };
    match value.get_ref() {
        toml::Value::Array(items) => {
            if items.len() != 6 {
                return Err(fault(format!("inertia has {} numbers, expected 6", items.len())));
            }
            let mut i = [0.0; 6];
            for (k, item) in items.iter().enumerate() {
                i[k] = number(item, "an entry")?;
            }
            Ok(Link::from_components(mass, com, i))
        }
        toml::Value::Table(table) => {
            let shapes = ["rod", "cylinder", "box", "sphere"];
            if table.len() != 1 {
                return Err(fault(format!("inertia has {} shapes, expected one", table.len())));
            }
            let Some((shape, params)) = table.iter().next() else { unreachable!("one entry") };
            let Some(params) = params.as_table() else {
                return Err(fault(format!("inertia: {shape} must be a table such as {{ length = 1.0 }}")));
            };
            let allowed: &[&str] = match shape.as_str() {
                "rod" => &["length", "axis"],
                "cylinder" => &["radius", "length", "axis"],
                "box" => &["size"],
                "sphere" => &["radius"],
                other => {
                    let hint =
                        did_you_mean(other, shapes).map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default();
                    return Err(fault(format!("inertia: unknown shape `{other}`{hint}")));
                }
            };
            if let Some(extra) = params.keys().find(|k| !allowed.contains(&k.as_str())) {
                let hint = did_you_mean(extra, allowed.iter().copied())
                    .map(|s| format!(" (did you mean `{s}`?)"))
                    .unwrap_or_default();
                return Err(fault(format!(
                    "inertia: unknown key `{extra}` of {shape}{hint}; accepted: {}",
                    allowed.join(", ")
                )));
            }
            let get = |key: &str| -> Result<f64> {
                let v = params.get(key).ok_or_else(|| fault(format!("inertia: {shape} needs `{key}`")))?;
                let x = number(v, key)?;
                if x < 0.0 {
                    return Err(fault(format!("inertia: {shape} {key} is {x}, but must be zero or positive")));
                }
                Ok(x)
            };
            let axis = || -> Result<Axis> {
                match params.get("axis").map(|a| a.as_str()) {
                    None => Ok(Axis::Z),
                    Some(Some("x")) => Ok(Axis::X),
                    Some(Some("y")) => Ok(Axis::Y),
                    Some(Some("z")) => Ok(Axis::Z),
                    Some(_) => Err(fault(format!("inertia: {shape} axis must be \"x\", \"y\" or \"z\""))),
                }
            };
            match shape.as_str() {
                "rod" => Ok(Link::rod(mass, get("length")?, axis()?, com)),
                "cylinder" => Ok(Link::cylinder(mass, get("radius")?, get("length")?, axis()?, com)),
                "sphere" => Ok(Link::sphere(mass, get("radius")?, com)),
                _ => {
                    let size = params.get("size").and_then(|s| s.as_array());
                    let Some(size) = size.filter(|s| s.len() == 3) else {
                        return Err(fault("inertia: box needs size = [x, y, z] in m".into()));
                    };
                    let mut s = [0.0; 3];
                    for (k, v) in size.iter().enumerate() {
                        s[k] = number(v, "a size")?;
                        if s[k] < 0.0 {
                            return Err(fault(format!("inertia: box size holds {}, but must be positive", s[k])));
                        }
                    }
                    Ok(Link::cuboid(mass, Vector3::from(s), com))
                }
            }
        }
        other => Err(fault(format!("inertia is {}, expected six numbers or a shape", other.type_str()))),
    }
}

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
    let Some(joint_tables) = &file.joints else {
        return Err(LoadError::new(ErrorKind::Format, "the file has no joints")
            .with_quantity("joints")
            .with_help("add a [[joints]] table for each joint, base to tip")
            .with_span(0..0));
    };
    if joint_tables.get_ref().is_empty() {
        return Err(LoadError::new(ErrorKind::Format, "the file has no joints")
            .with_quantity("joints")
            .with_span(joint_tables.span())
            .with_help("add a [[joints]] table for each joint, base to tip"));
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
    let state = match &file.state {
        None => None,
        Some(s) => {
            let mut state_spans = Vec::new();
            let mut read = |key: &'static str, v: &Option<Spanned<Vec<f64>>>| -> Result<Vec<f64>> {
                let Some(v) = v else { return Ok(vec![0.0; joints.len()]) };
                state_spans.push((key, v.span()));
                let items = v.get_ref();
                if items.len() != joints.len() {
                    return Err(LoadError::new(
                        ErrorKind::Format,
                        format!(
                            "state {key} has {} number{}, expected {} (one per joint)",
                            items.len(),
                            plural(items.len()),
                            joints.len()
                        ),
                    )
                    .with_span(v.span())
                    .with_quantity(key)
                    .with_help(format!("{key} = [{}]", names.join(", "))));
                }
                if let Some(x) = items.iter().find(|x| !x.is_finite()) {
                    return Err(LoadError::new(
                        ErrorKind::Format,
                        format!("state {key} holds {x}, not a finite number"),
                    )
                    .with_span(v.span())
                    .with_quantity(key));
                }
                Ok(items
                    .iter()
                    .zip(&kinds)
                    .map(|(x, k)| if *k == JointType::Revolute { x * angle } else { *x })
                    .collect())
            };
            Some(JointState { q: read("q", &s.q)?, qd: read("qd", &s.qd)?, qdd: read("qdd", &s.qdd)? })
        }
    };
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

#[allow(clippy::too_many_arguments)]
fn read_joint(
    i: usize,
    j: &JointToml,
    name: &str,
    earlier: &[String],
    convention: Convention,
    angle: f64,
    js: &mut JointSpans,
) -> Result<Joint> {
    let kind = match j.kind.as_ref().map(|k| *k.get_ref()) {
        Some(KindToml::Prismatic) => JointType::Prismatic,
        _ => JointType::Revolute,
    };
    let mut r = Reader { joint: Some(name.to_string()), spans: &mut js.spans };
    let misplaced = |key: &str, span: Range<usize>, allowed: &str| {
        let c = match convention {
            Convention::Dh => "dh",
            Convention::Mdh => "mdh",
            Convention::Urdf => "urdf",
        };
        LoadError::new(ErrorKind::Format, format!("key `{key}` does not belong to convention = \"{c}\""))
            .with_span(span)
            .with_joint(name)
            .with_quantity(key)
            .with_help(format!("with convention = \"{c}\" a joint's placement is given by {allowed}"))
    };
    let mut joint = match convention {
        Convention::Dh | Convention::Mdh => {
            for (key, v) in [("xyz", &j.xyz), ("rpy", &j.rpy), ("axis", &j.axis)] {
                if let Some(v) = v {
                    return Err(misplaced(key, v.span(), "theta, d, a and alpha"));
                }
            }
            let theta = r.number("theta", &j.theta, 0.0, "theta: an angle, in the file's `angles` unit")? * angle;
            let d = r.number("d", &j.d, 0.0, "d: a length in m")?;
            let a = r.number("a", &j.a, 0.0, "a: a length in m")?;
            let alpha = r.number("alpha", &j.alpha, 0.0, "alpha: an angle, in the file's `angles` unit")? * angle;
            if convention == Convention::Dh {
                Joint::dh(kind, theta, d, a, alpha)
            } else {
                Joint::mdh(kind, alpha, a, theta, d)
            }
        }
        Convention::Urdf => {
            for (key, v) in [("theta", &j.theta), ("d", &j.d), ("a", &j.a), ("alpha", &j.alpha)] {
                if let Some(v) = v {
                    return Err(misplaced(key, v.span(), "xyz, rpy and axis"));
                }
            }
            let xyz = r.vector("xyz", &j.xyz, [0.0; 3], "xyz = [x, y, z] in m")?;
            let rpy = r.vector("rpy", &j.rpy, [0.0; 3], "rpy = [roll, pitch, yaw] as in URDF")?;
            let axis = r.vector("axis", &j.axis, [0.0, 0.0, 1.0], "axis = [x, y, z], a direction")?;
            let origin = from_xyz_rpy(xyz, rpy.map(|x| x * angle));
            match axis_joint(kind, origin, Vector3::from(axis)) {
                Some(joint) => joint,
                None => {
                    let span = j.axis.as_ref().map_or(js.whole.clone(), |a| a.span());
                    return Err(LoadError::new(ErrorKind::Format, "axis is zero: a joint axis needs a direction")
                        .with_span(span)
                        .with_joint(name)
                        .with_quantity("axis")
                        .with_help("axis = [x, y, z], not all zero, e.g. [0, 0, 1]"));
                }
            }
        }
    };
    let mut r = Reader { joint: Some(name.to_string()), spans: &mut js.spans };
    let mass = r.number("mass", &j.mass, 0.0, "mass: kg, zero or positive")?;
    let com = Vector3::from(r.vector("com", &j.com, [0.0; 3], "com = [x, y, z] in m, in this link's frame")?);
    joint.link = match &j.inertia {
        None => Link::point_mass(mass, com),
        Some(v) => {
            js.spans.push(("inertia", v.span()));
            inertia(v, mass, com, name)?
        }
    };
    let mut r = Reader { joint: Some(name.to_string()), spans: &mut js.spans };
    let per = if kind == JointType::Revolute { angle } else { 1.0 };
    joint.friction.viscous = r.number("viscous", &j.viscous, 0.0, "viscous: N·m·s/rad or N·s/m, zero or positive")?;
    joint.friction.coulomb = r.number("coulomb", &j.coulomb, 0.0, "coulomb: N·m or N, zero or positive")?;
    joint.armature = r.number("armature", &j.armature, 0.0, "armature: kg·m² or kg, zero or positive")?;
    let limits_help = "limits = [lower, upper], in the file's `angles` unit (revolute) or m (prismatic)";
    let position = match &j.limits {
        None => None,
        Some(_) => Some(r.vector("limits", &j.limits, [0.0; 2], limits_help)?.map(|x| x * per)),
    };
    let velocity = match &j.velocity_limit {
        None => None,
        Some(_) => Some(
            r.number("velocity_limit", &j.velocity_limit, 0.0, "velocity_limit: rad/s (angles per s) or m/s")? * per,
        ),
    };
    let effort = match &j.effort_limit {
        None => None,
        Some(_) => Some(r.number("effort_limit", &j.effort_limit, 0.0, "effort_limit: N·m or N")?),
    };
    joint.limits = Limits { position, velocity, effort };
    joint.parent = match &j.parent {
        None => i.checked_sub(1),
        Some(p) => {
            js.spans.push(("parent", p.span()));
            let wanted = p.get_ref();
            if wanted == "base" {
                None
            } else if let Some(k) = earlier.iter().position(|n| n == wanted) {
                Some(k)
            } else {
                let mut help = format!("parent = \"base\" or the name of an earlier joint: {}", earlier.join(", "));
                if let Some(close) = did_you_mean(wanted, earlier.iter().map(String::as_str)) {
                    help = format!("did you mean \"{close}\"? {help}");
                }
                return Err(LoadError::new(ErrorKind::Format, format!("parent \"{wanted}\" is not an earlier joint"))
                    .with_span(p.span())
                    .with_joint(name)
                    .with_quantity("parent")
                    .with_help(help));
            }
        }
    };
    Ok(joint)
}

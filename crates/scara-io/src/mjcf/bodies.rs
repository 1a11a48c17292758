//! The bodies of an MJCF model, read in MuJoCo's order (depth first, in the
//! file's order, the world body first): their joints, inertias (given, or
//! from their geoms as MuJoCo's compiler computes them), sites and the
//! motors that drive their joints; then the links and joints of the URDF
//! reader's tree, built by it.

use std::collections::{HashMap, HashSet};
use std::f64::consts::{PI, TAU};
use std::ops::Range;
use std::sync::Arc;

use roxmltree::Node;
use scara_core::nalgebra::{Isometry3, Matrix3, SymmetricEigen, Translation3, UnitQuaternion, Vector3};
use scara_core::{Axis, Link};

use super::orientation::{direction, z_to, EPS};
use super::{FromGeoms, Model};
use crate::build::{Built, RobotBuild};
use crate::error::{ErrorKind, LoadError, Result};
use crate::urdf::document::{attribute, head, is, name, numbers, quoted, single, Dialect, Site};
use crate::urdf::elements::{
    inertial_link, without_dust, Elements, FrameElement, JointElement, Kind, Limit, LinkElement,
};

/// A body as read: its place in the tree, its joints, mass properties and sites.
struct Body<'a, 'i> {
    name: String,
    node: Node<'a, 'i>,
    /// The parent body (the world is body 0, which has none).
    parent: usize,
    /// The body frame in the parent's.
    pose: Isometry3<f64>,
    joints: Vec<JointRead>,
    /// Mass properties in the body frame; `None`: none at all.
    link: Option<Link>,
    sites: Vec<(String, Isometry3<f64>)>,
    /// The name of the fixed joint that welds it to its parent, if it has no joints.
    weld: String,
}

/// A hinge or slide joint as read, in its body's frame.
struct JointRead {
    name: String,
    span: Range<usize>,
    kind: Kind,
    anchor: Vector3<f64>,
    axis: Vector3<f64>,
    /// The turn (or shift) of q = 0 from the body as written, at q = `ref`.
    at_zero: Isometry3<f64>,
    range: Option<[f64; 2]>,
    damping: f64,
    frictionloss: f64,
    armature: f64,
    /// `actuatorfrcrange`, symmetric: the largest actuator force.
    effort: Option<f64>,
    /// The massless link it moves when it is not its body's last joint.
    link: String,
}

/// An element of a body: its pose of the `<frame>`s around it, in the
/// body's frame, and the class it takes by default.
type Placed<'a, 'i> = (Node<'a, 'i>, Isometry3<f64>, Option<usize>);

/// A `<motor>` on a joint.
struct Motor {
    gear: f64,
    effort: Option<f64>,
}

/// Elements MuJoCo models and scara does not: refused where they appear.
const REFUSED_IN_BODY: [&str; 5] = ["replicate", "attach", "composite", "flexcomp", "plugin"];

/// The robot of the model.
pub(super) fn build(model: &Model<'_, '_>, text: &Arc<str>) -> Result<Built> {
    let root = model.root;
    let mut warnings = Vec::new();
    let mut gravity = Vector3::new(0.0, 0.0, -9.81);
    let mut worlds = Vec::new();
    let mut actuators = Vec::new();
    for node in model.children(root) {
        let tag = node.tag_name().name();
        match tag {
            "equality" | "tendon" | "deformable" => {
                if let Some(first) = model.children(node).into_iter().next() {
                    let why = match tag {
                        "equality" => "equality constraints close loops or couple joints",
                        "tendon" => "tendons couple joints",
                        _ => "deformable bodies are not rigid",
                    };
                    return Err(model.at(
                        first,
                        Site::Model
                            .error(
                                ErrorKind::Unsupported,
                                format!("<{tag}><{}> is not supported: {why}", first.tag_name().name()),
                            )
                            .with_quantity(tag)
                            .with_help("scara models trees of rigid bodies, each moved by hinge and slide joints")
                            .with_span(head(first)),
                    ));
                }
            }
            "option" => {
                if let Some((g, _)) = model.numbers::<3>(node, None, "gravity", Site::Model, 3)? {
                    gravity = Vector3::from(g);
                }
                for medium in ["density", "viscosity"] {
                    if model.number(node, None, medium, Site::Model)?.is_some_and(|v| v != 0.0) {
                        warnings.push(format!(
                            "<option {medium}>: the medium's forces on the bodies are not modelled: the robot is \
                             loaded as in vacuum"
                        ));
                    }
                }
                for flag in model.children(node).into_iter().filter(|n| is(*n, "flag")) {
                    if model.word(flag, None, "gravity", &["enable", "disable"], Site::Model)? == Some("disable") {
                        gravity = Vector3::zeros();
                    }
                }
            }
            "worldbody" => worlds.push(node),
            "actuator" => actuators.extend(model.children(node)),
            _ => {}
        }
    }
    let Some(&first_world) = worlds.first() else {
        return Err(Site::Model
            .error(ErrorKind::Format, "the model has no <worldbody>")
            .with_help(Dialect::Mjcf.help())
            .with_span(head(root)));
    };
    let mut reader = Reader { model, warnings: &mut warnings, joint_count: 0 };
    let mut bodies = reader.bodies(&worlds)?;
    let settotalmass = model.compiler.settotalmass;
    if settotalmass > 0.0 {
        let total: f64 = bodies.iter().filter_map(|b| b.link.map(|l| l.mass)).sum();
        if total > 0.0 {
            let scale = settotalmass / total;
            for link in bodies.iter_mut().filter_map(|b| b.link.as_mut()) {
                link.mass *= scale;
                link.inertia *= scale;
            }
        }
    }
    let motors = reader.motors(&actuators, &bodies)?;
    let robot_name = name(root, "model", Site::Model)?.unwrap_or("robot");
    name_links(&mut bodies);
    name_welds(&mut bodies);
    let elements = elements(model, robot_name, first_world, &bodies, warnings);
    let joints: HashMap<&str, (&JointRead, Option<&Motor>)> = bodies
        .iter()
        .flat_map(|b| b.joints.iter())
        .map(|j| (j.name.as_str(), (j, motors.get(j.name.as_str()))))
        .collect();
    crate::urdf::build(elements, Some(text), |build: &mut RobotBuild| {
        build.gravity = gravity;
        for (joint, name) in build.joints.iter_mut().zip(&build.names) {
            let Some((read, motor)) = joints.get(name.as_str()) else { continue };
            joint.armature = read.armature;
            if let Some(motor) = motor {
                joint.drive.gear_ratio = motor.gear;
            }
            let efforts = [read.effort, motor.and_then(|m| m.effort)];
            joint.limits.effort = efforts.into_iter().flatten().reduce(f64::min);
        }
        Ok(())
    })
}

/// A joint's origin in the frame it hangs from, turned about its `anchor`
/// by `at_zero` (its `ref`), and the offset of the body frame from the
/// joint frame: `before` is the body's pose for a body's first joint, the
/// identity for the joints after it (each in the frame the ones before it
/// moved). The reader builds its joints so, and the writer checks by it that
/// the numbers it writes read back as the joint it writes.
pub(super) fn joint_origin(
    before: Isometry3<f64>,
    anchor: Vector3<f64>,
    at_zero: Isometry3<f64>,
) -> (Isometry3<f64>, Isometry3<f64>) {
    let anchor = Translation3::from(anchor);
    (before * anchor * at_zero, Isometry3::from(anchor.inverse()))
}

/// Names each joint's massless link (every joint of a body but the last
/// moves one): the joint's name, or `body/joint` where a body has it.
fn name_links(bodies: &mut [Body<'_, '_>]) {
    let taken: HashSet<String> = bodies.iter().map(|b| b.name.clone()).collect();
    for body in bodies.iter_mut() {
        for joint in &mut body.joints {
            joint.link =
                if taken.contains(&joint.name) { format!("{}/{}", body.name, joint.name) } else { joint.name.clone() };
        }
    }
}

/// The name of the fixed joint that welds each body without joints to its
/// parent: the body's, or the body's with a number where a joint has it
/// (MuJoCo names bodies and joints apart; the tree's joints need names of
/// their own).
fn name_welds(bodies: &mut [Body<'_, '_>]) {
    let mut taken: HashSet<String> = bodies.iter().flat_map(|b| b.joints.iter().map(|j| j.name.clone())).collect();
    let mut bodies_seen = HashSet::new();
    for body in bodies.iter_mut().filter(|b| b.joints.is_empty()) {
        let mut name = body.name.clone();
        // Two bodies of one name are the tree's error: no numbering of them.
        if !bodies_seen.insert(body.name.clone()) {
            body.weld = name;
            continue;
        }
        let mut k = 1;
        while taken.contains(&name) {
            k += 1;
            name = format!("{} ({k})", body.name);
        }
        taken.insert(name.clone());
        body.weld = name;
    }
}

/// The links and joints of the URDF reader's tree: a link per body (and per
/// joint but a body's last), a fixed joint for each body without joints.
fn elements<'b, 'a, 'i>(
    model: &Model<'a, 'i>,
    robot_name: &'b str,
    world: Node<'a, 'i>,
    bodies: &'b [Body<'a, 'i>],
    warnings: Vec<String>,
) -> Elements<'b> {
    let mut links = Vec::new();
    let mut joints = Vec::new();
    let mut frames = Vec::new();
    for (b, body) in bodies.iter().enumerate() {
        let span = if b == 0 { model.span(world) } else { model.span(body.node) };
        links.push(LinkElement { name: &body.name, span: span.clone(), inertial: body.link, between_joints: false });
        frames.extend(body.sites.iter().map(|(name, pose)| FrameElement { name, link: &body.name, pose: *pose }));
        if b == 0 {
            continue;
        }
        let parent = bodies[body.parent].name.as_str();
        let joint = |name, kind, parent, child, origin, child_offset, span: Range<usize>| JointElement {
            name,
            span: span.clone(),
            kind,
            parent,
            child,
            origin,
            child_offset,
            origin_span: Some(span),
            axis: Vector3::z(),
            limit: None,
            dynamics: None,
            mimic: None,
        };
        if body.joints.is_empty() {
            joints.push(joint(&body.weld, Kind::Fixed, parent, &body.name, body.pose, Isometry3::identity(), span));
            continue;
        }
        let last = body.joints.len() - 1;
        for (k, j) in body.joints.iter().enumerate() {
            let from = if k == 0 { parent } else { body.joints[k - 1].link.as_str() };
            let to = if k == last { body.name.as_str() } else { j.link.as_str() };
            if k != last {
                links.push(LinkElement { name: &j.link, span: j.span.clone(), inertial: None, between_joints: true });
            }
            let before = if k == 0 { body.pose } else { Isometry3::identity() };
            let (origin, child_offset) = joint_origin(before, j.anchor, j.at_zero);
            let mut element = joint(&j.name, j.kind, from, to, origin, child_offset, j.span.clone());
            element.axis = j.axis;
            element.limit = Some(Limit {
                lower: j.range.map(|r| r[0]),
                upper: j.range.map(|r| r[1]),
                effort: None,
                velocity: None,
                span: j.span.clone(),
            });
            if j.damping != 0.0 || j.frictionloss != 0.0 {
                element.dynamics = Some(([j.damping, j.frictionloss], j.span.clone()));
            }
            joints.push(element);
        }
    }
    Elements { name: robot_name, span: head(model.root), links, joints, frames, warnings, dialect: Dialect::Mjcf }
}

struct Reader<'m, 'a, 'i> {
    model: &'m Model<'a, 'i>,
    warnings: &'m mut Vec<String>,
    joint_count: usize,
}

impl<'a, 'i> Reader<'_, 'a, 'i> {
    /// Every body, the world first, in MuJoCo's order, without recursion.
    fn bodies(&mut self, worlds: &[Node<'a, 'i>]) -> Result<Vec<Body<'a, 'i>>> {
        let model = self.model;
        let mut world = Body {
            name: "world".to_string(),
            node: worlds[0],
            parent: 0,
            pose: Isometry3::identity(),
            joints: Vec::new(),
            link: None,
            sites: Vec::new(),
            weld: String::new(),
        };
        let main = model.class_index.get("main").copied();
        // (body element, parent body, the class its elements take by default,
        // the pose of the <frame>s around it)
        let mut stack: Vec<(Node<'a, 'i>, usize, Option<usize>, Isometry3<f64>)> = Vec::new();
        for w in worlds {
            let site = Site::Body("world");
            for (child, frame, class) in self.contents(*w, main, site)? {
                match child.tag_name().name() {
                    "body" => stack.push((child, 0, class, frame)),
                    "site" => {
                        if let Some(s) = self.site(child, frame, class, site)? {
                            world.sites.push(s);
                        }
                    }
                    tag @ ("joint" | "freejoint") => {
                        return Err(model.at(
                            child,
                            site.error(
                                ErrorKind::Format,
                                format!("<worldbody> holds a <{tag}>: the world does not move"),
                            )
                            .with_quantity("joint")
                            .with_help("joints in the <body> elements they move")
                            .with_span(head(child)),
                        ))
                    }
                    tag if REFUSED_IN_BODY.contains(&tag) => return Err(self.refused(child, site)),
                    _ => {}
                }
            }
        }
        stack.reverse();
        let mut bodies = vec![world];
        while let Some((node, parent, inherited, framed)) = stack.pop() {
            let id = bodies.len();
            let generated = format!("body{id}");
            let body_name = name(node, "name", Site::Body(&generated)).map_err(|e| model.at(node, e))?;
            let body_name = body_name.map_or(generated, str::to_string);
            let site = Site::Body(&body_name);
            let class = match attribute(node, "childclass") {
                Some(a) => Some(model.class_named(node, a, site)?),
                None => inherited,
            };
            let pose = framed * model.pose(node, None, site)?;
            if numbers::<1>(node, "gravcomp", site).map_err(|e| model.at(node, e))?.is_some_and(|[g]| g != 0.0) {
                self.warnings.push(format!(
                    "body {}: its gravity compensation (gravcomp) is not modelled: it is loaded without it",
                    quoted(&body_name)
                ));
            }
            let mut body = Body {
                name: body_name.clone(),
                node,
                parent,
                pose,
                joints: Vec::new(),
                link: None,
                sites: Vec::new(),
                weld: String::new(),
            };
            let mut geoms = Vec::new();
            let mut children = Vec::new();
            for (child, frame, class) in self.contents(node, class, site)? {
                match child.tag_name().name() {
                    "joint" => {
                        let joint = self.joint(child, class, frame, &body_name)?;
                        body.joints.push(joint);
                    }
                    "freejoint" => return Err(self.free(child, &body_name, "a <freejoint>")),
                    "geom" => geoms.push((child, frame, class)),
                    "site" => {
                        if let Some(s) = self.site(child, frame, class, site)? {
                            body.sites.push(s);
                        }
                    }
                    "body" => children.push((child, id, class, frame)),
                    tag if REFUSED_IN_BODY.contains(&tag) => return Err(self.refused(child, site)),
                    _ => {}
                }
            }
            let inertial = single(node, "inertial", site).map_err(|e| model.at(node, e))?;
            body.link = self.inertia(inertial, &geoms, site)?;
            stack.extend(children.into_iter().rev());
            bodies.push(body);
        }
        Ok(bodies)
    }

    /// The elements of a body (or the world), each `<frame>` in it opened:
    /// each element with the pose of the frames around it in the body's
    /// frame and the class it takes by default (a frame's `childclass`).
    fn contents(&self, body: Node<'a, 'i>, class: Option<usize>, site: Site<'_>) -> Result<Vec<Placed<'a, 'i>>> {
        let model = self.model;
        let mut out = Vec::new();
        let mut stack: Vec<Placed<'a, 'i>> =
            model.children(body).into_iter().rev().map(|n| (n, Isometry3::identity(), class)).collect();
        while let Some((node, frame, class)) = stack.pop() {
            if !is(node, "frame") {
                out.push((node, frame, class));
                continue;
            }
            let inner = frame * model.pose(node, None, site)?;
            let class = match attribute(node, "childclass") {
                Some(a) => Some(model.class_named(node, a, site)?),
                None => class,
            };
            stack.extend(model.children(node).into_iter().rev().map(|n| (n, inner, class)));
        }
        Ok(out)
    }

    /// An element scara does not read inside a body.
    fn refused(&self, node: Node<'a, 'i>, site: Site<'_>) -> LoadError {
        let tag = node.tag_name().name();
        self.model.at(
            node,
            site.error(ErrorKind::Unsupported, format!("<{tag}> is not supported"))
                .with_quantity(tag)
                .with_help("bodies, joints, geoms, sites and inertials, as MuJoCo's mj_saveLastXML writes a model")
                .with_span(head(node)),
        )
    }

    /// A free or ball joint, refused.
    fn free(&self, node: Node<'a, 'i>, body: &str, what: &str) -> LoadError {
        self.model.at(
            node,
            Site::Body(body)
                .error(ErrorKind::Unsupported, format!("{what} is not supported"))
                .with_quantity("type")
                .with_help(
                    "scara models fixed-base robots of hinge and slide joints: without the free joint a body is \
                     fixed to its parent",
                )
                .with_span(head(node)),
        )
    }

    /// A named `<site>` as a frame in its body; an unnamed one names no frame.
    fn site(
        &self,
        node: Node<'a, 'i>,
        frame: Isometry3<f64>,
        class: Option<usize>,
        site: Site<'_>,
    ) -> Result<Option<(String, Isometry3<f64>)>> {
        let model = self.model;
        let Some(site_name) = name(node, "name", site).map_err(|e| model.at(node, e))? else { return Ok(None) };
        let class = model.class_of(node, class, site)?;
        let segment = model.numbers::<6>(node, class, "fromto", site, 6)?.and_then(|(ends, _)| segment(ends));
        let pose = match segment {
            Some((pose, _)) => pose,
            None => model.pose(node, class, site)?,
        };
        Ok(Some((site_name.to_string(), frame * pose)))
    }

    /// Whether a `limited` attribute (with its range) makes a limit, as
    /// MuJoCo's compiler decides: `auto` is limited by a range given, unless
    /// `autolimits` is off, where a range needs `limited="true"`.
    fn limited(
        &self,
        node: Node<'a, 'i>,
        class: Option<usize>,
        attr: &str,
        range_attr: &str,
        site: Site<'_>,
    ) -> Result<Option<[f64; 2]>> {
        let model = self.model;
        let limited = model.word(node, class, attr, &["true", "false", "auto"], site)?.unwrap_or("auto");
        let range = model.numbers::<2>(node, class, range_attr, site, 2)?.map(|(r, _)| r);
        let given = range.is_some_and(|r| r != [0.0, 0.0]);
        let at = || model.span(model.holder(node, class, range_attr).unwrap_or(node));
        if limited == "auto" && given && !model.compiler.autolimits {
            return Err(site
                .error(
                    ErrorKind::Format,
                    format!(
                        "<{}> has {range_attr} but not {attr}, and <compiler autolimits=\"false\">",
                        node.tag_name().name()
                    ),
                )
                .with_quantity(range_attr)
                .with_help(format!(
                    "{attr}=\"true\" or \"false\", or <compiler autolimits=\"true\"> (MuJoCo's default)"
                ))
                .with_span(at()));
        }
        let range = range.unwrap_or([0.0; 2]);
        let is_limited = limited == "true" || (limited == "auto" && range[0] < range[1]);
        if !is_limited {
            return Ok(None);
        }
        if range[0] >= range[1] {
            return Err(site
                .error(
                    ErrorKind::Physics,
                    format!(
                        "<{} {range_attr}=\"{} {}\">: the lower bound is not below the upper",
                        node.tag_name().name(),
                        range[0],
                        range[1]
                    ),
                )
                .with_quantity(range_attr)
                .with_help(format!("{range_attr}=\"lower upper\" with lower < upper"))
                .with_span(at()));
        }
        Ok(Some(range))
    }

    fn joint(
        &mut self,
        node: Node<'a, 'i>,
        class: Option<usize>,
        frame: Isometry3<f64>,
        body: &str,
    ) -> Result<JointRead> {
        let model = self.model;
        let id = self.joint_count;
        self.joint_count += 1;
        let class = model.class_of(node, class, Site::Body(body))?;
        let generated = format!("joint{id}");
        let joint_name = name(node, "name", Site::Body(body)).map_err(|e| model.at(node, e))?;
        let joint_name = joint_name.map_or(generated, str::to_string);
        let site = Site::MjcfJoint(&joint_name);
        let hinge = match model.word(node, class, "type", &["hinge", "slide", "ball", "free"], site)?.unwrap_or("hinge")
        {
            "hinge" => true,
            "slide" => false,
            other => return Err(self.free(node, body, &format!("a {other} joint")).with_joint(&joint_name)),
        };
        let angles = model.compiler.angles;
        let vector = |attr: &str, default: [f64; 3]| -> Result<Vector3<f64>> {
            Ok(Vector3::from(model.numbers::<3>(node, class, attr, site, 3)?.map_or(default, |(v, _)| v)))
        };
        let anchor = frame.transform_point(&vector("pos", [0.0; 3])?.into()).coords;
        let Some(axis) = direction(frame.rotation * vector("axis", [0.0, 0.0, 1.0])?) else {
            return Err(model.at(
                node,
                site.error(ErrorKind::Format, "<joint axis>: the axis has no direction")
                    .with_quantity("axis")
                    .with_help("axis=\"x y z\" with x, y, z not all zero")
                    .with_span(model.span(model.holder(node, class, "axis").unwrap_or(node))),
            ));
        };
        let number = |attr: &str| -> Result<f64> { Ok(model.number(node, class, attr, site)?.unwrap_or(0.0)) };
        let mut range = self.limited(node, class, "limited", "range", site)?;
        let reference = number("ref")?;
        let (kind, at_zero) = if hinge {
            if let Some(r) = &mut range {
                self.check_degrees(&joint_name, *r);
                *r = r.map(|x| angles.radians(x));
            }
            let kind = if range.is_some() { Kind::Revolute } else { Kind::Continuous };
            let turn = UnitQuaternion::from_axis_angle(
                &scara_core::nalgebra::Unit::new_unchecked(axis),
                -angles.radians(reference),
            );
            (kind, Isometry3::from_parts(Translation3::identity(), turn))
        } else {
            (Kind::Prismatic, Isometry3::from(Translation3::from(-reference * axis)))
        };
        let effort = match self.limited(node, class, "actuatorfrclimited", "actuatorfrcrange", site)? {
            Some(r) => self.symmetric(&joint_name, "actuatorfrcrange", r),
            None => None,
        };
        if model.numbers::<2>(node, class, "springdamper", site, 2)?.is_some_and(|(v, _)| v != [0.0; 2]) {
            // MuJoCo computes a stiffness and damping from it and the mass matrix at qpos0.
            self.warnings.push(format!(
                "joint {}: its springdamper (the spring and damping MuJoCo computes from it) is not modelled: it \
                 is loaded without them",
                quoted(&joint_name)
            ));
        }
        let stiffness = number("stiffness")?;
        if stiffness != 0.0 {
            self.warnings.push(format!(
                "joint {}: its spring (stiffness=\"{stiffness}\") is not modelled: it is loaded without it",
                quoted(&joint_name)
            ));
        }
        Ok(JointRead {
            span: model.span(node),
            kind,
            anchor,
            axis,
            at_zero,
            range,
            damping: number("damping")?,
            frictionloss: number("frictionloss")?,
            armature: number("armature")?,
            effort,
            link: String::new(),
            name: joint_name,
        })
    }

    /// Warns of a hinge's range that looks written in the other unit than the compiler's.
    fn check_degrees(&mut self, joint: &str, range: [f64; 2]) {
        let widest = range[0].abs().max(range[1].abs());
        if !self.model.compiler.angles.degree && widest > TAU + 1e-3 {
            self.warnings.push(format!(
                "joint {}: its range {} {} is past a full turn in radians (<compiler angle=\"radian\">): degrees \
                 written where radians were meant?",
                quoted(joint),
                range[0],
                range[1]
            ));
        } else if self.model.compiler.angles.degree && widest <= TAU && widest > 0.0 {
            self.warnings.push(format!(
                "joint {}: its range {} {} is in degrees (MJCF's default angle unit), less than 2π: radians \
                 written where degrees are read? (say <compiler angle=\"radian\"/>)",
                quoted(joint),
                range[0],
                range[1]
            ));
        }
    }

    /// The bound of a symmetric range, as scara's one effort limit; an
    /// asymmetric one warns and gives none.
    fn symmetric(&mut self, joint: &str, what: &str, range: [f64; 2]) -> Option<f64> {
        if range[0] == -range[1] {
            return Some(range[1]);
        }
        self.warnings.push(format!(
            "joint {}: its {what} {} {} is not symmetric about 0: scara's effort limit is one bound both ways, and \
             it is loaded without it",
            quoted(joint),
            range[0],
            range[1]
        ));
        None
    }

    /// A body's mass properties in its frame, as MuJoCo's compiler makes
    /// them: from `<inertial>` or from the geoms (by `inertiafromgeom`),
    /// then bounded by `boundmass` and `boundinertia` and balanced by
    /// `balanceinertia`.
    fn inertia(
        &self,
        inertial: Option<Node<'a, 'i>>,
        geoms: &[Placed<'a, 'i>],
        site: Site<'_>,
    ) -> Result<Option<Link>> {
        let model = self.model;
        let compiler = &model.compiler;
        let given = match inertial {
            Some(node) => Some(self.inertial(node, site).map_err(|e| model.at(node, e))?),
            None => None,
        };
        let from_geoms =
            compiler.from_geoms == FromGeoms::Always || (compiler.from_geoms == FromGeoms::Auto && given.is_none());
        let mut link = given;
        if from_geoms {
            let mut parts = Vec::new();
            for (k, (g, frame, class)) in geoms.iter().enumerate() {
                if let Some(part) = self.geom(*g, *frame, *class, site, k)? {
                    parts.push(part);
                }
            }
            if let Some(mut combined) = parts.into_iter().reduce(|a, b| a.combined(&b)) {
                // As an <inertial>'s entries are read, so that a body reads the same as its export.
                combined.inertia = combined.inertia.map(without_dust);
                link = Some(combined);
            }
        }
        let (boundmass, boundinertia) = (compiler.boundmass, compiler.boundinertia);
        if boundmass <= 0.0 && boundinertia <= 0.0 && !compiler.balanceinertia {
            return Ok(link);
        }
        let mut link = link.unwrap_or_default();
        link.mass = link.mass.max(boundmass);
        let eigen = SymmetricEigen::new(link.inertia);
        let mut moments = eigen.eigenvalues.map(|m| m.max(boundinertia));
        let [a, b, c] = [moments[0], moments[1], moments[2]];
        if compiler.balanceinertia && (a + b < c || a + c < b || b + c < a) {
            moments = Vector3::repeat((a + b + c) / 3.0);
        }
        if moments != eigen.eigenvalues {
            let r = eigen.eigenvectors;
            let mut inertia = r * Matrix3::from_diagonal(&moments) * r.transpose();
            for (row, column) in [(1, 0), (2, 0), (2, 1)] {
                inertia[(row, column)] = inertia[(column, row)];
            }
            link.inertia = inertia;
        }
        Ok(Some(link))
    }

    /// An `<inertial>`: `pos`, `mass`, and `diaginertia` in the orientation
    /// given or `fullinertia` in the body's.
    fn inertial(&self, node: Node<'a, 'i>, site: Site<'_>) -> Result<Link> {
        let required = |attr: &str| {
            site.error(ErrorKind::Format, format!("<inertial> has no {attr} attribute"))
                .with_quantity(attr)
                .with_help("<inertial pos=\"…\" mass=\"…\" diaginertia=\"…\"/> or with fullinertia=\"ixx iyy izz ixy ixz iyz\"")
                .with_span(head(node))
        };
        let pos = numbers::<3>(node, "pos", site)?.ok_or_else(|| required("pos"))?;
        let [mass] = numbers::<1>(node, "mass", site)?.ok_or_else(|| required("mass"))?;
        let rotation = self.model.compiler.angles.of(node, site)?;
        let at = Isometry3::from_parts(Translation3::from(Vector3::from(pos)), rotation);
        let components = match (numbers::<3>(node, "diaginertia", site)?, numbers::<6>(node, "fullinertia", site)?) {
            (Some([x, y, z]), None) => [x, y, z, 0.0, 0.0, 0.0],
            (None, Some(full)) => {
                if rotation != UnitQuaternion::identity() {
                    return Err(site
                        .error(
                            ErrorKind::Format,
                            "<inertial> has fullinertia and an orientation: fullinertia is in the body's axes",
                        )
                        .with_quantity("fullinertia")
                        .with_span(head(node)));
                }
                full
            }
            (Some(_), Some(_)) => {
                return Err(site
                    .error(ErrorKind::Format, "<inertial> has both diaginertia and fullinertia: give one")
                    .with_quantity("fullinertia")
                    .with_span(head(node)))
            }
            (None, None) => return Err(required("diaginertia")),
        };
        Ok(inertial_link(mass, components, &at))
    }

    /// A geom's mass properties in its body's frame, as MuJoCo computes them
    /// from its shape and `mass` or `density`; `None` where it adds none
    /// (no mass, or outside `inertiagrouprange`).
    fn geom(
        &self,
        node: Node<'a, 'i>,
        frame: Isometry3<f64>,
        class: Option<usize>,
        site: Site<'_>,
        k: usize,
    ) -> Result<Option<Link>> {
        let model = self.model;
        let class = model.class_of(node, class, site)?;
        let group = model.number(node, class, "group", site)?.unwrap_or(0.0);
        let [low, high] = model.compiler.groups;
        if group < low || group > high {
            return Ok(None);
        }
        let shapes = ["sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh", "plane", "hfield", "sdf"];
        let shape = model.word(node, class, "type", &shapes, site)?.unwrap_or("sphere");
        let mass = model.number(node, class, "mass", site)?;
        let density = model.number(node, class, "density", site)?.unwrap_or(1000.0);
        if mass == Some(0.0) || (mass.is_none() && density == 0.0) {
            return Ok(None);
        }
        let called = match attribute(node, "name") {
            Some(a) => format!("geom {}", quoted(a.value())),
            None => format!("geom {} of the body (unnamed)", k + 1),
        };
        let fault = |kind: ErrorKind, message: String, help: &str| {
            model.at(
                node,
                site.error(kind, format!("{called}: {message}"))
                    .with_quantity("inertia")
                    .with_help(help)
                    .with_span(head(node)),
            )
        };
        let fitted = model.holder(node, class, "mesh").is_some();
        if fitted && !matches!(shape, "mesh" | "sdf") {
            return Err(fault(
                ErrorKind::Unsupported,
                format!("a {shape} fitted to a mesh is needed for the body's inertia, and scara reads no meshes"),
                "an <inertial> in the body, a size=\"…\" of its own, or mass=\"0\" on the geom",
            ));
        }
        if matches!(shape, "mesh" | "plane" | "hfield" | "sdf") {
            return Err(fault(
                ErrorKind::Unsupported,
                format!(
                    "a {shape} geom's mass properties are needed for the body's inertia, and scara reads no meshes"
                ),
                "an <inertial> in the body (MuJoCo's mj_saveLastXML writes the compiled ones with \
                 <compiler saveinertial=\"true\">), or mass=\"0\" on the geom",
            ));
        }
        if model.word(node, class, "shellinertia", &["true", "false"], site)? == Some("true") {
            return Err(fault(
                ErrorKind::Unsupported,
                "shellinertia is not supported".into(),
                "a solid geom, or an <inertial>",
            ));
        }
        let mut size = model.numbers::<3>(node, class, "size", site, 1)?.map_or([0.0; 3], |(s, _)| s);
        let pose = match model.numbers::<6>(node, class, "fromto", site, 6)? {
            Some((ends, _)) => {
                if !matches!(shape, "capsule" | "cylinder" | "box" | "ellipsoid") {
                    return Err(fault(
                        ErrorKind::Format,
                        format!("a {shape} has no fromto"),
                        "fromto on a capsule, cylinder, box or ellipsoid",
                    ));
                }
                if model.holder(node, class, "pos").is_some() {
                    return Err(fault(ErrorKind::Format, "it has both pos and fromto".into(), "one of pos and fromto"));
                }
                let Some((pose, half)) = segment(ends) else {
                    return Err(fault(
                        ErrorKind::Format,
                        "its fromto ends are the same point".into(),
                        "two distinct points",
                    ));
                };
                size[1] = half;
                if matches!(shape, "box" | "ellipsoid") {
                    size[2] = size[1];
                    size[1] = size[0];
                }
                pose
            }
            None => model.pose(node, class, site)?,
        };
        let needed = match shape {
            "sphere" => 1,
            "capsule" | "cylinder" => 2,
            _ => 3,
        };
        if size[..needed].iter().any(|s| *s <= 0.0) {
            return Err(fault(
                ErrorKind::Format,
                format!("a {shape} needs {needed} positive size{}", if needed > 1 { "s" } else { "" }),
                "size=\"…\" in m: a sphere's radius; a capsule's or cylinder's radius and half-length; a box's or \
                 ellipsoid's three half-sizes",
            ));
        }
        let [a, b, c] = size;
        let volume = match shape {
            "sphere" => 4.0 * PI * a * a * a / 3.0,
            "capsule" => PI * (a * a * 2.0 * b + 4.0 * a * a * a / 3.0),
            "cylinder" => PI * a * a * 2.0 * b,
            "ellipsoid" => 4.0 * PI * a * b * c / 3.0,
            _ => 8.0 * a * b * c,
        };
        let mass = match mass {
            Some(m) if volume > EPS => m,
            Some(_) => return Ok(None),
            None => density * volume,
        };
        if mass < 0.0 || density < 0.0 {
            return Err(fault(
                ErrorKind::Physics,
                "its mass or density is negative".into(),
                "mass=\"…\" or density=\"…\", zero or positive",
            ));
        }
        if mass <= EPS {
            return Ok(None);
        }
        let centred = Vector3::zeros();
        let shaped = match shape {
            "sphere" => Link::sphere(mass, a, centred),
            "cylinder" => Link::cylinder(mass, a, 2.0 * b, Axis::Z, centred),
            "box" => Link::cuboid(mass, Vector3::new(2.0 * a, 2.0 * b, 2.0 * c), centred),
            "ellipsoid" => {
                let (a2, b2, c2) = (a * a, b * b, c * c);
                Link::new(
                    mass,
                    centred,
                    Matrix3::from_diagonal(&Vector3::new(b2 + c2, a2 + c2, a2 + b2)) * (mass / 5.0),
                )
            }
            _ => capsule(mass, a, b),
        };
        Ok(Some(shaped.transformed(&(frame * pose))))
    }

    /// The `<motor>` of each joint: its gear and the effort limit its
    /// ranges set. Other actuators warn: they are no torque source.
    fn motors(&mut self, actuators: &[Node<'a, 'i>], bodies: &[Body<'a, 'i>]) -> Result<HashMap<String, Motor>> {
        let model = self.model;
        let names: HashSet<&str> = bodies.iter().flat_map(|b| b.joints.iter().map(|j| j.name.as_str())).collect();
        let mut motors: HashMap<String, Motor> = HashMap::new();
        for &node in actuators {
            let tag = node.tag_name().name();
            let site = Site::Model;
            let class = model.class_of(node, None, site)?;
            let called = attribute(node, "name")
                .map_or_else(|| format!("a <{tag}>"), |a| format!("<{tag} name={}>", quoted(a.value())));
            let Some(target) = attribute(node, "joint").or_else(|| attribute(node, "jointinparent")) else {
                if node.has_attribute("tendon") {
                    return Err(model.at(
                        node,
                        site.error(
                            ErrorKind::Unsupported,
                            format!("{called} drives a tendon, which scara does not model"),
                        )
                        .with_quantity("tendon")
                        .with_span(head(node)),
                    ));
                }
                self.warnings.push(format!("{called} drives no joint: it is not read"));
                continue;
            };
            let joint = target.value();
            if !names.contains(joint) {
                return Err(model.at(
                    node,
                    site.error(
                        ErrorKind::Format,
                        format!("{called} drives joint {}, which the model does not have", quoted(joint)),
                    )
                    .with_quantity("joint")
                    .with_span(target.range_value()),
                ));
            }
            if tag != "motor" {
                self.warnings.push(format!(
                    "joint {}: the {} on it is not read: scara's drives are torque sources, as a <motor> is",
                    quoted(joint),
                    called.trim_start_matches("a ")
                ));
                continue;
            }
            if motors.contains_key(joint) {
                self.warnings
                    .push(format!("joint {}: a second <motor> drives it; only the first is read", quoted(joint)));
                continue;
            }
            let site = Site::MjcfJoint(joint);
            let gear = model.numbers::<6>(node, class, "gear", site, 1)?.map_or(1.0, |(g, _)| g[0]);
            if gear == 0.0 {
                self.warnings.push(format!("joint {}: its motor's gear is 0: it is not read", quoted(joint)));
                continue;
            }
            let mut effort: Option<f64> = None;
            for (limited, range) in [("ctrllimited", "ctrlrange"), ("forcelimited", "forcerange")] {
                if let Some(r) = self.limited(node, class, limited, range, site)? {
                    if let Some(bound) = self.symmetric(joint, &format!("motor's {range}"), r) {
                        // A bound past any torque (ctrlrange="-1e308 1e308") is none.
                        let at_joint = bound * gear.abs();
                        if at_joint.is_finite() {
                            effort = Some(effort.map_or(at_joint, |e| e.min(at_joint)));
                        }
                    }
                }
            }
            motors.insert(joint.to_string(), Motor { gear, effort });
        }
        Ok(motors)
    }
}

/// The frame of a `fromto` segment, as MuJoCo places a geom or site on one:
/// at its midpoint, z along it (from the second point to the first), and
/// its half-length; `None` for two points too close.
fn segment(ends: [f64; 6]) -> Option<(Isometry3<f64>, f64)> {
    let (from, to) = (Vector3::new(ends[0], ends[1], ends[2]), Vector3::new(ends[3], ends[4], ends[5]));
    let along = from - to;
    let length = along.norm();
    if length / 2.0 < EPS {
        return None;
    }
    Some((Isometry3::from_parts(Translation3::from((from + to) / 2.0), z_to(&(along / length))), length / 2.0))
}

/// A solid capsule of radius `r` and half-length `h` along z, as MuJoCo
/// computes it: a cylinder and two hemispheres, each moved out along z.
fn capsule(mass: f64, r: f64, h: f64) -> Link {
    let height = 2.0 * h;
    let sphere = mass * 4.0 * r / (4.0 * r + 3.0 * height);
    let cylinder = mass - sphere;
    let caps = 2.0 * sphere * r * r / 5.0;
    let across =
        cylinder * (3.0 * r * r + height * height) / 12.0 + caps + sphere * height * (3.0 * r + 2.0 * height) / 8.0;
    let along = cylinder * r * r / 2.0 + caps;
    Link::new(mass, Vector3::zeros(), Matrix3::from_diagonal(&Vector3::new(across, across, along)))
}

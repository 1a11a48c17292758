//! URDF robots, through urdf-rs: fixed joints merged, axes folded, trees depth-first.

use std::collections::HashMap;
use std::ops::Range;
use std::sync::Arc;

use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::{Joint, JointType, Limits, Link, Quantity};

use crate::error::{ErrorKind, LoadError, Result};
use crate::pose::{axis_joint, from_xyz_rpy};
use crate::{build_robot, LoadedRobot, RobotBuild, SourceFormat};

/// The byte range of the start tag `<tag … name="name" …>` in the text.
pub(crate) fn element_span(text: &str, tag: &str, name: &str) -> Option<Range<usize>> {
    let open = format!("<{tag}");
    let mut from = 0;
    while let Some(at) = text[from..].find(&open) {
        let start = from + at;
        let after = start + open.len();
        let end = text[after..].find('>').map_or(text.len(), |e| after + e + 1);
        let head = &text[start..end];
        let boundary = text[after..].starts_with(|c: char| c.is_whitespace() || c == '>' || c == '/');
        if boundary && (head.contains(&format!("name=\"{name}\"")) || head.contains(&format!("name='{name}'"))) {
            return Some(start..end);
        }
        from = end;
    }
    None
}

/// A link's mass properties in its own frame, from its `<inertial>`.
fn inertial(link: &urdf_rs::Link) -> Link {
    let i = &link.inertial;
    let m = &i.inertia;
    let at_com = Link::from_components(i.mass.value, Vector3::zeros(), [m.ixx, m.iyy, m.izz, m.ixy, m.ixz, m.iyz]);
    at_com.transformed(&from_xyz_rpy(i.origin.xyz.0, i.origin.rpy.0))
}

struct Walker<'a> {
    text: &'a str,
    robot: &'a urdf_rs::Robot,
    links: HashMap<&'a str, &'a urdf_rs::Link>,
    children: HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
    joints: Vec<Joint>,
    names: Vec<String>,
    /// The URDF joint behind each model joint, for errors.
    sources: Vec<&'a urdf_rs::Joint>,
    warnings: Vec<String>,
}

impl<'a> Walker<'a> {
    fn joint_error(&self, joint: &urdf_rs::Joint, message: String) -> LoadError {
        let mut e = LoadError::new(ErrorKind::Unsupported, message).with_joint(joint.name.clone());
        if let Some(span) = element_span(self.text, "joint", &joint.name) {
            e = e.with_span(span);
        }
        e
    }

    /// Walks the subtree below `link`, whose frame is `link_in_owner` in the
    /// link frame of model joint `owner` (`None`: the fixed base).
    fn visit(
        &mut self,
        link: &'a str,
        owner: Option<usize>,
        link_in_owner: Isometry3<f64>,
        depth: usize,
    ) -> Result<()> {
        if depth > self.robot.joints.len() {
            return Err(
                LoadError::new(ErrorKind::Unsupported, "the joints form a loop").with_help("URDF describes trees")
            );
        }
        let children = self.children.get(link).cloned().unwrap_or_default();
        for joint in children {
            let origin = link_in_owner * from_xyz_rpy(joint.origin.xyz.0, joint.origin.rpy.0);
            let child = self.links[joint.child.link.as_str()];
            let kind = match joint.joint_type {
                urdf_rs::JointType::Fixed => {
                    if let Some(b) = owner {
                        let welded = inertial(child).transformed(&origin);
                        self.joints[b].link = self.joints[b].link.combined(&welded);
                    }
                    self.visit(&joint.child.link, owner, origin, depth + 1)?;
                    continue;
                }
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointType::Revolute,
                urdf_rs::JointType::Prismatic => JointType::Prismatic,
                ref other => {
                    let kind = format!("{other:?}").to_lowercase();
                    return Err(self
                        .joint_error(joint, format!("joint type \"{kind}\" is not supported"))
                        .with_quantity("type")
                        .with_help("scara models revolute, continuous, prismatic and fixed joints"));
                }
            };
            let axis = Vector3::from(joint.axis.xyz.0);
            let Some(mut model) = axis_joint(kind, origin, axis) else {
                return Err(self
                    .joint_error(joint, format!("axis is {:?}: a joint axis needs a direction", joint.axis.xyz.0))
                    .with_quantity("axis")
                    .with_help("<axis xyz=\"x y z\"/> with x, y, z not all zero"));
            };
            model.link = inertial(child);
            model.parent = owner;
            let l = &joint.limit;
            let position = match joint.joint_type {
                urdf_rs::JointType::Continuous => None,
                _ => Some([l.lower, l.upper]),
            };
            let positive = |v: f64| (v > 0.0 && v.is_finite()).then_some(v);
            model.limits = Limits { position, velocity: positive(l.velocity), effort: positive(l.effort) };
            if let Some(d) = &joint.dynamics {
                model.friction.viscous = d.damping;
                model.friction.coulomb = d.friction;
            }
            if let Some(m) = &joint.mimic {
                self.warnings.push(format!(
                    "joint \"{}\" mimics \"{}\": it is loaded as an independent joint",
                    joint.name, m.joint
                ));
            }
            self.joints.push(model);
            self.names.push(joint.name.clone());
            self.sources.push(joint);
            let index = self.joints.len() - 1;
            self.visit(&joint.child.link, Some(index), Isometry3::identity(), depth + 1)?;
        }
        Ok(())
    }
}

/// Loads a robot from URDF text.
pub(crate) fn load(text: &Arc<str>) -> Result<LoadedRobot> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| {
        let message = e.to_string();
        let message = message.lines().next().unwrap_or("").trim().to_string();
        LoadError::new(ErrorKind::Syntax, format!("not a valid URDF: {message}"))
            .with_help("a URDF file: <robot name=\"…\"> with <link> and <joint> elements")
    })?;
    let mut links = HashMap::new();
    for link in &robot.links {
        if links.insert(link.name.as_str(), link).is_some() {
            let mut e = LoadError::new(ErrorKind::Format, format!("two links are named \"{}\"", link.name));
            if let Some(s) = element_span(text, "link", &link.name) {
                e = e.with_span(s);
            }
            return Err(e);
        }
    }
    let mut parent_of: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
    let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    for joint in &robot.joints {
        for (role, link) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
            if !links.contains_key(link.as_str()) {
                let mut e = LoadError::new(ErrorKind::Format, format!("its {role} link \"{link}\" is not defined"))
                    .with_joint(joint.name.clone())
                    .with_quantity(role);
                if let Some(s) = element_span(text, "joint", &joint.name) {
                    e = e.with_span(s);
                }
                return Err(e);
            }
        }
        if let Some(first) = parent_of.insert(joint.child.link.as_str(), joint) {
            let mut e = LoadError::new(
                ErrorKind::Unsupported,
                format!(
                    "link \"{}\" is the child of both \"{}\" and \"{}\": the joints form a loop",
                    joint.child.link, first.name, joint.name
                ),
            )
            .with_joint(joint.name.clone())
            .with_help("URDF describes trees: every link has at most one parent joint");
            if let Some(s) = element_span(text, "joint", &joint.name) {
                e = e.with_span(s);
            }
            return Err(e);
        }
        children.entry(joint.parent.link.as_str()).or_default().push(joint);
    }
    let roots: Vec<&str> =
        robot.links.iter().map(|l| l.name.as_str()).filter(|name| !parent_of.contains_key(name)).collect();
    let root = match roots.as_slice() {
        [root] => *root,
        [] => {
            return Err(LoadError::new(ErrorKind::Unsupported, "the robot has no root link: its joints form a loop")
                .with_help("URDF describes trees: one link, the base, has no parent joint"))
        }
        several => {
            let mut e = LoadError::new(
                ErrorKind::Unsupported,
                format!("the robot has {} root links: {}", several.len(), several.join(", ")),
            )
            .with_help("one link, the base, may have no parent joint; connect the others with joints");
            if let Some(s) = element_span(text, "link", several[1]) {
                e = e.with_span(s);
            }
            return Err(e);
        }
    };
    let mut walker = Walker {
        text,
        robot: &robot,
        links,
        children,
        joints: Vec::new(),
        names: Vec::new(),
        sources: Vec::new(),
        warnings: Vec::new(),
    };
    walker.visit(root, None, Isometry3::identity(), 0)?;
    if walker.joints.is_empty() {
        return Err(LoadError::new(ErrorKind::Format, "the robot has no moving joints")
            .with_help("at least one revolute, continuous or prismatic joint"));
    }
    let Walker { joints, names, sources, warnings, .. } = walker;
    let locate = |joint: Option<usize>, quantity: Option<Quantity>| -> Option<Range<usize>> {
        let source = sources.get(joint?)?;
        match quantity {
            // Link properties point at the child link.
            Some(Quantity::Mass | Quantity::CenterOfMass | Quantity::Inertia) => {
                element_span(text, "link", &source.child.link)
            }
            _ => element_span(text, "joint", &source.name),
        }
    };
    let build = RobotBuild {
        joints,
        names,
        gravity: Vector3::new(0.0, 0.0, -9.81),
        base: Isometry3::identity(),
        tool: Isometry3::identity(),
    };
    let mut loaded = build_robot(build, robot.name.clone(), SourceFormat::Urdf, locate)?;
    loaded.warnings = warnings;
    Ok(loaded)
}

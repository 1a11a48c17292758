//! URDF robots, through urdf-rs: fixed joints merged, axes folded, trees depth-first.

use std::collections::HashMap;
use std::ops::Range;
use std::sync::Arc;

use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::{Joint, JointType, Limits, Link, Quantity};

use crate::build::{build_robot, RobotBuild};
use crate::error::{ErrorKind, LoadError, Result};
use crate::pose::{axis_joint, from_xyz_rpy};
use crate::robot::{LoadedRobot, SourceFormat};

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

/// The text with every `<visual>`, `<collision>` and `<material>` element
/// blanked out (newlines kept, so offsets and lines stay those of the file):
/// scara needs no geometry, so meshes are never read and a malformed
/// texture cannot stop a robot from loading.
fn blank_geometry(text: &str) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for tag in ["visual", "collision", "material"] {
        let open = format!("<{tag}");
        let close = format!("</{tag}>");
        let mut from = 0;
        while let Some(at) = text[from..].find(&open) {
            let start = from + at;
            let after = start + open.len();
            if !text[after..].starts_with(|c: char| c.is_whitespace() || c == '>' || c == '/') {
                from = after;
                continue;
            }
            let head_end = text[after..].find('>').map_or(text.len(), |e| after + e + 1);
            let end = if text[..head_end].ends_with("/>") {
                head_end
            } else {
                text[head_end..].find(&close).map_or(head_end, |e| head_end + e + close.len())
            };
            for b in &mut bytes[start..end] {
                if *b != b'\n' {
                    *b = b' ';
                }
            }
            from = end;
        }
    }
    // Only whole elements, which start and end on ASCII '<' and '>', were blanked.
    String::from_utf8(bytes).unwrap_or_else(|_| text.to_string())
}

/// A link's mass properties in its own frame, from its `<inertial>`.
fn inertial(link: &urdf_rs::Link) -> Link {
    let i = &link.inertial;
    let m = &i.inertia;
    // Exporters write rounding dust such as -5.4e-20 for a point mass's moments;
    // below 1e-15 kg·m² (a gram at a micrometre) an entry is read as zero.
    let dust = |x: f64| if x.abs() < 1e-15 { 0.0 } else { x };
    let components = [m.ixx, m.iyy, m.izz, m.ixy, m.ixz, m.iyz].map(dust);
    let at_com = Link::from_components(i.mass.value, Vector3::zeros(), components);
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

/// The attributes urdf-rs reads as numbers (outside `<visual>`, `<collision>`
/// and `<material>`, which are not read), by element.
const NUMERIC: &[(&str, &[&str])] = &[
    ("origin", &["xyz", "rpy"]),
    ("axis", &["xyz"]),
    ("mass", &["value"]),
    ("inertia", &["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]),
    ("limit", &["lower", "upper", "effort", "velocity"]),
    ("dynamics", &["damping", "friction"]),
    ("mimic", &["multiplier", "offset"]),
    ("safety_controller", &["soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"]),
    ("calibration", &["rising", "falling"]),
];

/// Where a file urdf-rs rejected goes wrong, if it can be found: malformed
/// XML (at the position the XML parser stopped), or an attribute read as
/// numbers that holds something else. The message and its byte range.
fn locate_syntax(text: &str) -> Option<(String, Range<usize>)> {
    let options = roxmltree::ParsingOptions { allow_dtd: true, ..roxmltree::ParsingOptions::default() };
    let doc = match roxmltree::Document::parse_with_options(text, options) {
        Ok(doc) => doc,
        Err(e) => {
            let pos = e.pos();
            let message = e.to_string();
            let message = message.strip_suffix(&format!(" at {pos}")).unwrap_or(&message).to_string();
            let start = offset_of(text, pos.row as usize, pos.col as usize);
            let end = text[start..].chars().next().map_or(start, |c| start + c.len_utf8());
            return Some((format!("malformed XML: {message}"), start..end));
        }
    };
    for node in doc.descendants().filter(roxmltree::Node::is_element) {
        let skipped = node.ancestors().any(|a| ["visual", "collision", "material"].contains(&a.tag_name().name()));
        let Some((_, names)) = NUMERIC.iter().find(|(tag, _)| *tag == node.tag_name().name()) else { continue };
        if skipped {
            continue;
        }
        for attr in node.attributes().filter(|a| names.contains(&a.name())) {
            let value = attr.value();
            let problem = match value.split_whitespace().find(|t| t.parse::<f64>().is_err()) {
                Some(token) => format!("`{token}` is not a number"),
                None if value.trim().is_empty() => "is empty, but must hold numbers".to_string(),
                None => continue,
            };
            let message = format!("<{} {}=\"{value}\">: {problem}", node.tag_name().name(), attr.name());
            return Some((message, attr.range_value()));
        }
    }
    None
}

/// The byte offset of a 1-based line and column (in characters).
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let start = text.split_inclusive('\n').take(line.saturating_sub(1)).map(str::len).sum::<usize>();
    let rest = &text[start.min(text.len())..];
    start + rest.char_indices().nth(column.saturating_sub(1)).map_or(rest.len(), |(i, _)| i)
}

/// Loads a robot from URDF text.
pub(crate) fn load(text: &Arc<str>) -> Result<LoadedRobot> {
    let robot = urdf_rs::read_from_string(&blank_geometry(text)).map_err(|e| {
        let help = "a URDF file: <robot name=\"…\"> with <link> and <joint> elements";
        // urdf-rs says what but not where: find where in the text itself.
        if let Some((message, span)) = locate_syntax(text) {
            return LoadError::new(ErrorKind::Syntax, format!("not a valid URDF: {message}"))
                .with_help(help)
                .with_span(span);
        }
        let message = e.to_string();
        let message = message.lines().next().unwrap_or("").trim().to_string();
        LoadError::new(ErrorKind::Syntax, format!("not a valid URDF: {message}")).with_help(help)
    })?;
    if robot.links.is_empty() {
        return Err(LoadError::new(ErrorKind::Format, "the file has no <link> elements").with_help(
            "a URDF robot: <robot name=\"…\"> with <link> and <joint> elements (expand xacro files first)",
        ));
    }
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
    // Pinocchio's order: depth-first, and siblings by joint name, as urdfdom
    // (whose joint map is sorted by name) hands them over. File order would
    // differ from Pinocchio's wherever siblings are not written in name order.
    for siblings in children.values_mut() {
        siblings.sort_by(|a, b| a.name.as_bytes().cmp(b.name.as_bytes()));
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

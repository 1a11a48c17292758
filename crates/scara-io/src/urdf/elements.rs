//! The `<link>` and `<joint>` elements of a URDF robot, read into plain
//! values with the spans their faults are reported at. Only what scara
//! models is read: `<visual>`, `<collision>`, `<material>`, `<transmission>`,
//! `<gazebo>`, `<calibration>` and `<safety_controller>` are skipped unread.

use std::ops::Range;

use roxmltree::Node;
use scara_core::nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use scara_core::Link;

use crate::error::{ErrorKind, Result};
use crate::pose::from_xyz_rpy;
use crate::urdf::document::{
    head, is, name, numbers, quoted, required, required_name, required_numbers, single, value_span, Dialect, Site,
};

/// What a `<robot>` holds that scara reads, in file order.
pub(crate) struct Elements<'a> {
    pub name: &'a str,
    /// The start of `<robot>`, where whole-robot faults are shown.
    pub span: Range<usize>,
    pub links: Vec<LinkElement<'a>>,
    pub joints: Vec<JointElement<'a>>,
    /// Named frames fixed to links (MJCF's sites), each after its link.
    pub frames: Vec<FrameElement<'a>>,
    pub warnings: Vec<String>,
    /// The format read: URDF orders siblings by name, as Pinocchio does;
    /// MJCF keeps the file's order, as MuJoCo numbers its joints.
    pub dialect: Dialect,
}

/// A named frame on a link.
pub(crate) struct FrameElement<'a> {
    pub name: &'a str,
    /// The link it is fixed to, by name.
    pub link: &'a str,
    /// Its pose in the link frame.
    pub pose: Isometry3<f64>,
}

/// A `<link>`.
pub(crate) struct LinkElement<'a> {
    pub name: &'a str,
    /// The start of the element.
    pub span: Range<usize>,
    /// Its mass properties in the link frame; `None` without `<inertial>`.
    pub inertial: Option<Link>,
    /// A link the file does not have, between two joints of one MJCF body:
    /// massless by construction, so no warning says it is.
    pub between_joints: bool,
}

/// A joint's `type`.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
}

/// A `<limit>`: each attribute as given, `None` where it is not.
pub(crate) struct Limit {
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub effort: Option<f64>,
    pub velocity: Option<f64>,
    pub span: Range<usize>,
}

/// A `<joint>`.
pub(crate) struct JointElement<'a> {
    pub name: &'a str,
    pub span: Range<usize>,
    pub kind: Kind,
    pub parent: &'a str,
    pub child: &'a str,
    /// The child link frame in the parent link frame, as the joint moves it
    /// (at its `<origin>` in URDF; at MJCF's joint anchor).
    pub origin: Isometry3<f64>,
    /// The child link's frame in the moved frame of `origin`: identity in
    /// URDF, MJCF's body frame seen from the joint's anchor.
    pub child_offset: Isometry3<f64>,
    pub origin_span: Option<Range<usize>>,
    /// The axis as written (x by default), for moving joints.
    pub axis: Vector3<f64>,
    pub limit: Option<Limit>,
    /// `<dynamics damping friction>`, and the element's span.
    pub dynamics: Option<([f64; 2], Range<usize>)>,
    /// The joint a `<mimic>` names, and the element's span.
    pub mimic: Option<(&'a str, Range<usize>)>,
}

/// The URDF version `<robot version>` says: 1.0 without one (or a malformed one).
pub(crate) fn version(version: Option<&str>) -> (u32, u32) {
    version
        .and_then(|v| {
            let (major, minor) = v.trim().split_once('.')?;
            Some((major.parse().ok()?, minor.parse().ok()?))
        })
        .unwrap_or((1, 0))
}

struct Reader {
    /// URDF 1.1 adds `<origin quat_xyzw>`.
    quaternions: bool,
    warnings: Vec<String>,
}

/// Reads the links and joints of `<robot>`: its direct children, in file order.
pub(crate) fn read<'a>(robot: Node<'a, '_>) -> Result<Elements<'a>> {
    // A robot without a name is called as a TOML robot file without one is.
    let name = name(robot, "name", Site::Robot)?.unwrap_or("robot");
    let mut reader = Reader { quaternions: version(robot.attribute("version")) >= (1, 1), warnings: Vec::new() };
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for node in robot.children().filter(Node::is_element) {
        if is(node, "link") {
            links.push(reader.link(node)?);
        } else if is(node, "joint") {
            joints.push(reader.joint(node)?);
        }
    }
    Ok(Elements {
        name,
        span: crate::urdf::document::head(robot),
        links,
        joints,
        frames: Vec::new(),
        warnings: reader.warnings,
        dialect: Dialect::Urdf,
    })
}

/// The help for an `<inertial>` that lacks a part.
const INERTIAL: &str = "<inertial><origin xyz=\"…\" rpy=\"…\"/><mass value=\"…\"/>\
                        <inertia ixx=\"…\" ixy=\"…\" ixz=\"…\" iyy=\"…\" iyz=\"…\" izz=\"…\"/></inertial>";

/// The attributes of `<inertia>`, in the order of [`Link::from_components`].
pub(crate) const INERTIA: [&str; 6] = ["ixx", "iyy", "izz", "ixy", "ixz", "iyz"];

/// The link of an `<inertial>`: its mass, its inertia's components in the
/// order of [`INERTIA`] about the centre of mass, and its `<origin>`.
pub(crate) fn inertial_link(mass: f64, components: [f64; 6], origin: &Isometry3<f64>) -> Link {
    Link::from_components(mass, Vector3::zeros(), components.map(without_dust)).transformed(origin)
}

/// An inertia entry as read: exporters write rounding dust such as -5.4e-20
/// for a point mass's moments, and turning a shape's inertia into its
/// body's frame leaves such dust too; below 1e-15 kg·m² (a gram at a
/// micrometre) an entry is zero.
pub(crate) fn without_dust(x: f64) -> f64 {
    if x.abs() < 1e-15 {
        0.0
    } else {
        x
    }
}

/// The help of a joint type that is not URDF's.
const JOINT_TYPES: &str = "type=\"revolute\", \"continuous\", \"prismatic\" or \"fixed\"";

/// A joint's `type`, by its URDF name; the error says whether scara does not
/// model it or URDF has no such type (and the caller adds where it is).
pub(crate) fn kind_of(name: &str, site: Site<'_>) -> Result<Kind> {
    match name {
        "revolute" => Ok(Kind::Revolute),
        "continuous" => Ok(Kind::Continuous),
        "prismatic" => Ok(Kind::Prismatic),
        "fixed" => Ok(Kind::Fixed),
        other @ ("floating" | "planar" | "spherical") => Err(site
            .error(ErrorKind::Unsupported, format!("joint type \"{other}\" is not supported"))
            .with_quantity("type")
            .with_help("scara models revolute, continuous, prismatic and fixed joints")),
        other => Err(site
            .error(ErrorKind::Format, format!("joint type {} is not a URDF joint type", quoted(other)))
            .with_quantity("type")
            .with_help(JOINT_TYPES)),
    }
}

impl Reader {
    fn link<'a>(&mut self, node: Node<'a, '_>) -> Result<LinkElement<'a>> {
        let name = required_name(node, "name", Site::Link("(unnamed)"))?;
        let site = Site::Link(name);
        let inertial = match single(node, "inertial", site)? {
            Some(inertial) => Some(self.inertial(inertial, site)?),
            None => None,
        };
        Ok(LinkElement { name, span: head(node), inertial, between_joints: false })
    }

    fn inertial(&mut self, node: Node<'_, '_>, site: Site<'_>) -> Result<Link> {
        let origin = self.origin(node, site)?.0;
        let mass = required(node, "mass", site, INERTIAL)?;
        let [mass] = required_numbers::<1>(mass, "value", site)?;
        let inertia = required(node, "inertia", site, INERTIAL)?;
        let mut components = [0.0; 6];
        for (c, attr) in components.iter_mut().zip(INERTIA) {
            *c = required_numbers::<1>(inertia, attr, site)?[0];
        }
        Ok(inertial_link(mass, components, &origin))
    }

    /// An element's `<origin>`: the pose and the element's span (identity without one).
    fn origin(&mut self, node: Node<'_, '_>, site: Site<'_>) -> Result<(Isometry3<f64>, Option<Range<usize>>)> {
        let Some(origin) = single(node, "origin", site)? else { return Ok((Isometry3::identity(), None)) };
        let xyz = numbers::<3>(origin, "xyz", site)?.unwrap_or([0.0; 3]);
        let rpy = numbers::<3>(origin, "rpy", site)?;
        let quaternion = numbers::<4>(origin, "quat_xyzw", site)?;
        let pose = match quaternion {
            Some(_) if !self.quaternions => {
                self.warnings.push(format!(
                    "{}: <origin quat_xyzw> is ignored, as URDF 1.0 readers do: it needs <robot version=\"1.1\">",
                    site.element()
                ));
                from_xyz_rpy(xyz, rpy.unwrap_or([0.0; 3]))
            }
            Some(_) if rpy.is_some() => {
                return Err(site
                    .error(ErrorKind::Format, "<origin> has both rpy and quat_xyzw: give one orientation")
                    .with_quantity("origin")
                    .with_span(head(origin)))
            }
            Some([x, y, z, w]) => {
                let q = Quaternion::new(w, x, y, z);
                // A scale keeps the norm of large entries from overflowing.
                let scale = q.coords.amax();
                if scale == 0.0 {
                    return Err(site
                        .error(
                            ErrorKind::Format,
                            "<origin quat_xyzw=\"0 0 0 0\">: a rotation needs a nonzero quaternion",
                        )
                        .with_quantity("quat_xyzw")
                        .with_span(value_span(origin, "quat_xyzw").unwrap_or_else(|| head(origin))));
                }
                let rotation = UnitQuaternion::from_quaternion(q / scale);
                Isometry3::from_parts(Translation3::new(xyz[0], xyz[1], xyz[2]), rotation)
            }
            None => from_xyz_rpy(xyz, rpy.unwrap_or([0.0; 3])),
        };
        Ok((pose, Some(head(origin))))
    }

    fn joint<'a>(&mut self, node: Node<'a, '_>) -> Result<JointElement<'a>> {
        let name = required_name(node, "name", Site::Joint("(unnamed)"))?;
        let site = Site::Joint(name);
        let span = head(node);
        let Some(kind) = node.attributes().find(|a| a.name() == "type" && a.namespace().is_none()) else {
            return Err(site
                .error(ErrorKind::Format, "<joint> has no type attribute")
                .with_quantity("type")
                .with_help(JOINT_TYPES)
                .with_span(span));
        };
        // A type scara does not model is shown at the joint, one URDF lacks at the word.
        let kind = kind_of(kind.value(), site).map_err(|e| {
            let at = if e.kind == ErrorKind::Unsupported { span.clone() } else { kind.range_value() };
            e.with_span(at)
        })?;
        let link = |role: &str| -> Result<&'a str> {
            let help = format!("<{role} link=\"…\"/> naming a <link>");
            let element = required(node, role, site, &help)?;
            required_name(element, "link", site).map_err(|e| e.with_quantity(role))
        };
        let parent = link("parent")?;
        let child = link("child")?;
        let (origin, origin_span) = self.origin(node, site)?;
        let moving = kind != Kind::Fixed;
        let mut axis = Vector3::x();
        let mut limit = None;
        let mut dynamics = None;
        let mut mimic = None;
        if moving {
            if let Some(a) = single(node, "axis", site)? {
                axis = Vector3::from(required_numbers::<3>(a, "xyz", site)?);
            }
            if let Some(l) = single(node, "limit", site)? {
                limit = Some(read_limit(l, site)?);
            }
            if let Some(d) = single(node, "dynamics", site)? {
                let damping = numbers::<1>(d, "damping", site)?.map_or(0.0, |[v]| v);
                let friction = numbers::<1>(d, "friction", site)?.map_or(0.0, |[v]| v);
                dynamics = Some(([damping, friction], head(d)));
            }
            if let Some(m) = single(node, "mimic", site)? {
                mimic = Some((required_name(m, "joint", site)?, head(m)));
            }
        }
        let child_offset = Isometry3::identity();
        Ok(JointElement {
            name,
            span,
            kind,
            parent,
            child,
            origin,
            child_offset,
            origin_span,
            axis,
            limit,
            dynamics,
            mimic,
        })
    }
}

/// The attributes of `<limit>` that are zero or positive, and the quantity each is.
pub(crate) const RATE_LIMITS: [(&str, &str); 2] = [("effort", "effort_limit"), ("velocity", "velocity_limit")];

/// `<limit attr="v">` (effort or velocity) as a limit: zero or positive.
pub(crate) fn not_negative(attr: &str, quantity: &str, v: f64, site: Site<'_>) -> Result<()> {
    if v >= 0.0 {
        return Ok(());
    }
    Err(site
        .error(ErrorKind::Physics, format!("<limit {attr}=\"{v}\">: the {attr} limit is negative"))
        .with_quantity(quantity)
        .with_help("<limit velocity=\"…\" effort=\"…\"/>, zero or positive"))
}

/// A `<limit>`; effort and velocity, where given, are zero or positive.
fn read_limit(node: Node<'_, '_>, site: Site<'_>) -> Result<Limit> {
    let one = |attr: &str| numbers::<1>(node, attr, site).map(|v| v.map(|[x]| x));
    let mut limit =
        Limit { lower: one("lower")?, upper: one("upper")?, effort: None, velocity: None, span: head(node) };
    for (attr, quantity) in RATE_LIMITS {
        let value = one(attr)?;
        if let Some(v) = value {
            not_negative(attr, quantity, v, site)
                .map_err(|e| e.with_span(value_span(node, attr).unwrap_or_else(|| head(node))))?;
        }
        match attr {
            "effort" => limit.effort = value,
            _ => limit.velocity = value,
        }
    }
    Ok(limit)
}

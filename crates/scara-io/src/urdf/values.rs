//! URDF robots given as [`urdf_rs`] values, as the openrr stack (`k`,
//! `urdf-viz`) holds them: mapped into the links and joints scara's own
//! reader produces, so that one path builds, validates and warns of both.
//!
//! Each number is checked as the reader checks the same number written in a
//! file, element by element, links first and then joints. A value carries
//! neither text nor lines: its errors name the link or joint and the
//! quantity. What urdf-rs cannot tell apart is read as the file would most
//! often mean it:
//!
//! - before URDF 1.2, bounds of 0 and 0 are none (urdf-rs's value for both
//!   left out, as in `<limit effort="…" velocity="…"/>`), and a `JointLimit`
//!   of zeros is the `<limit>` of zeros exporters write (urdf-rs's value for
//!   a `<limit>` left out too, which a revolute or prismatic joint needs);
//!   from URDF 1.2, where urdf-rs writes a bound left out as infinite, a
//!   `JointLimit` of zeros is no `<limit>` and an infinite bound is none;
//! - a robot named `""` is called `robot`, as a file without a name is.
//!
//! urdf-rs has already turned a URDF 1.1 `quat_xyzw` into `rpy` (so the
//! rotation is rebuilt from angles, to rounding) and dropped one in an older
//! file without saying so: the reader's warning for it cannot be given.

use scara_core::nalgebra::{Isometry3, Vector3};
use urdf_rs::{JointLimit, JointType};

use crate::error::Result;
use crate::pose::from_xyz_rpy;
use crate::urdf::document::{checked_name, finite, Dialect, Site};
use crate::urdf::elements::{
    inertial_link, kind_of, not_negative, version, Elements, JointElement, Kind, Limit, LinkElement, INERTIA,
    RATE_LIMITS,
};

/// The links and joints of `robot`, checked as the reader checks a file's.
pub(super) fn elements(robot: &urdf_rs::Robot) -> Result<Elements<'_>> {
    let name = match robot.name.as_str() {
        "" => "robot",
        name => checked_name("robot", "name", name, Site::Robot)?,
    };
    // urdf-rs writes a bound left out as zero before URDF 1.2, as infinite from it.
    let unbounded_zeros = version(robot.version.as_deref()) < (1, 2);
    let links = robot.links.iter().map(link).collect::<Result<_>>()?;
    let joints = robot.joints.iter().map(|j| joint(j, unbounded_zeros)).collect::<Result<_>>()?;
    Ok(Elements { name, span: 0..0, links, joints, frames: Vec::new(), warnings: Vec::new(), dialect: Dialect::Urdf })
}

/// An `<origin>`.
fn pose(pose: &urdf_rs::Pose, site: Site<'_>) -> Result<Isometry3<f64>> {
    let xyz = finite("origin", "xyz", pose.xyz.0, site)?;
    let rpy = finite("origin", "rpy", pose.rpy.0, site)?;
    Ok(from_xyz_rpy(xyz, rpy))
}

fn link(link: &urdf_rs::Link) -> Result<LinkElement<'_>> {
    let name = checked_name("link", "name", &link.name, Site::Link("(unnamed)"))?;
    let site = Site::Link(name);
    let urdf_rs::Inertial { origin, mass, inertia } = &link.inertial;
    let at = pose(origin, site)?;
    let [mass] = finite("mass", "value", [mass.value], site)?;
    let given = [inertia.ixx, inertia.iyy, inertia.izz, inertia.ixy, inertia.ixz, inertia.iyz];
    let mut components = [0.0; 6];
    for ((c, attr), v) in components.iter_mut().zip(INERTIA).zip(given) {
        [*c] = finite("inertia", attr, [v], site)?;
    }
    // urdf-rs gives a link without <inertial> one of zeros, which the tree
    // takes as it takes no <inertial>: a massless frame.
    Ok(LinkElement { name, span: 0..0, inertial: Some(inertial_link(mass, components, &at)), between_joints: false })
}

fn joint(joint: &urdf_rs::Joint, unbounded_zeros: bool) -> Result<JointElement<'_>> {
    let name = checked_name("joint", "name", &joint.name, Site::Joint("(unnamed)"))?;
    let site = Site::Joint(name);
    let kind = kind_of(
        match joint.joint_type {
            JointType::Revolute => "revolute",
            JointType::Continuous => "continuous",
            JointType::Prismatic => "prismatic",
            JointType::Fixed => "fixed",
            JointType::Floating => "floating",
            JointType::Planar => "planar",
            JointType::Spherical => "spherical",
        },
        site,
    )?;
    let parent = end("parent", &joint.parent.link, site)?;
    let child = end("child", &joint.child.link, site)?;
    let origin = pose(&joint.origin, site)?;
    let mut element = JointElement {
        name,
        span: 0..0,
        kind,
        parent,
        child,
        origin,
        child_offset: Isometry3::identity(),
        origin_span: None,
        axis: Vector3::x(),
        limit: None,
        dynamics: None,
        mimic: None,
    };
    // As the reader, which reads these elements of moving joints alone.
    if kind != Kind::Fixed {
        element.axis = Vector3::from(finite("axis", "xyz", joint.axis.xyz.0, site)?);
        element.limit = limit(&joint.limit, unbounded_zeros, site)?;
        if let Some(d) = &joint.dynamics {
            let [damping] = finite("dynamics", "damping", [d.damping], site)?;
            let [friction] = finite("dynamics", "friction", [d.friction], site)?;
            element.dynamics = Some(([damping, friction], 0..0));
        }
        if let Some(m) = &joint.mimic {
            element.mimic = Some((checked_name("mimic", "joint", &m.joint, site)?, 0..0));
        }
    }
    Ok(element)
}

/// `<parent link>` or `<child link>`, by `role`.
fn end<'a>(role: &str, link: &'a str, site: Site<'_>) -> Result<&'a str> {
    checked_name(role, "link", link, site).map_err(|e| e.with_quantity(role))
}

/// A `<limit>`, each attribute `None` where urdf-rs's value says it was left out.
fn limit(limit: &JointLimit, unbounded_zeros: bool, site: Site<'_>) -> Result<Option<Limit>> {
    if !unbounded_zeros && *limit == JointLimit::default() {
        return Ok(None);
    }
    let one = |attr: &str, v: f64, left_out: f64| {
        if v == left_out {
            return Ok(None);
        }
        finite("limit", attr, [v], site).map(|[v]| Some(v))
    };
    let (lower, upper) = if unbounded_zeros && limit.lower == 0.0 && limit.upper == 0.0 {
        (None, None)
    } else {
        (one("lower", limit.lower, f64::NEG_INFINITY)?, one("upper", limit.upper, f64::INFINITY)?)
    };
    let mut rates = [None; 2];
    for ((rate, (attr, quantity)), v) in rates.iter_mut().zip(RATE_LIMITS).zip([limit.effort, limit.velocity]) {
        *rate = one(attr, v, f64::INFINITY)?;
        if let Some(v) = *rate {
            not_negative(attr, quantity, v, site)?;
        }
    }
    let [effort, velocity] = rates;
    Ok(Some(Limit { lower, upper, effort, velocity, span: 0..0 }))
}

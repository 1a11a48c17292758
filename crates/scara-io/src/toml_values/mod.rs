//! Readers of the values a TOML file holds, whatever table holds them: the
//! numbers, vectors and poses of a robot file and of a motion, a body's
//! inertia given as components or a shape, and a payload. The robot file's
//! reader and the motion's share them.

mod reader;
mod shapes;

use scara_core::nalgebra::Vector3;
use scara_core::Link;
use serde::Deserialize;
use toml::Spanned;

use crate::error::Result;

pub(crate) use reader::Reader;
pub(crate) use shapes::inertia;

/// `base`, `tool`, and a joint's `placement` and `link_frame`: `{ xyz = [x,
/// y, z], rpy = [roll, pitch, yaw] }` or `{ xyz = …, quat = [w, x, y, z] }`;
/// the tool may name the joint whose link carries it (`link = "elbow"`; the
/// last joint's by default).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PoseToml {
    pub(crate) xyz: Option<Spanned<Vec<f64>>>,
    pub(crate) rpy: Option<Spanned<Vec<f64>>>,
    pub(crate) quat: Option<Spanned<Vec<f64>>>,
    pub(crate) link: Option<Spanned<String>>,
}

/// The `[payload]` table: a body fixed to the tool frame.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PayloadToml {
    pub(crate) mass: Option<Spanned<f64>>,
    pub(crate) com: Option<Spanned<Vec<f64>>>,
    pub(crate) inertia: Option<Spanned<toml::Value>>,
}

/// A payload's body from its `mass`, `com` and `inertia` keys (as the
/// `[payload]` table and a motion's payload events write them); whether it
/// is a body the core accepts is the core's to say.
pub(crate) fn payload_link(
    mass: &Option<Spanned<f64>>,
    com: &Option<Spanned<Vec<f64>>>,
    inertia_value: &Option<Spanned<toml::Value>>,
) -> Result<Link> {
    let mut inner = Vec::new();
    let mut r = Reader { joint: None, spans: &mut inner };
    let mass = r.number("mass", mass, 0.0, "payload mass: kg, zero or positive")?;
    let com = Vector3::from(r.vector("com", com, [0.0; 3], "payload com = [x, y, z] in m, in the tool frame")?);
    match inertia_value {
        None => Ok(Link::point_mass(mass, com)),
        Some(v) => inertia(v, mass, com, None),
    }
}

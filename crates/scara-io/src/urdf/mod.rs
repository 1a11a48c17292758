//! URDF robots: the file parsed once as XML, its links and joints read with
//! their positions, fixed joints merged, axes folded, the tree walked
//! depth-first in Pinocchio's order.
//!
//! The model is built from the XML document itself rather than through a
//! URDF crate, because scara must know what the file says and where: whether
//! an element is there at all (a `<limit>`, an `<inertial>`, an `<inertia>`),
//! the line of every value, and every number as written (a vector with a word
//! in it is an error, not three numbers found among four tokens).

use std::sync::Arc;

use scara_core::Quantity;

use crate::build::{build_robot, Built};
use crate::error::Result;
use crate::robot::SourceFormat;

mod document;
mod elements;
mod tree;
#[cfg(feature = "urdf-rs")]
mod values;

#[cfg(test)]
mod tests;

/// Loads a robot from URDF text.
pub(crate) fn load(text: &Arc<str>) -> Result<Built> {
    let doc = document::parse(text)?;
    let robot = document::robot(&doc)?;
    build(elements::read(robot)?, Some(text))
}

/// The robot of `robot`'s values, built as [`load`] builds a file's.
#[cfg(feature = "urdf-rs")]
pub(crate) fn from_values(robot: &urdf_rs::Robot) -> Result<Built> {
    build(values::elements(robot)?, None)
}

/// The robot of a URDF's links and joints, read from `text` (which their
/// spans point into) or, without it, given as values: the one path of
/// tree, validation and warnings every URDF robot takes.
fn build(elements: elements::Elements<'_>, text: Option<&str>) -> Result<Built> {
    let name = elements.name.to_string();
    let tree::Model { build, spans, warnings } = tree::model(text, elements)?;
    let locate = |joint: Option<usize>, quantity: Option<Quantity>| {
        text?;
        let spans = spans.get(joint?)?;
        Some(match quantity {
            // Link properties point at the child link.
            Some(Quantity::Mass | Quantity::CenterOfMass | Quantity::Inertia) => spans.link.clone(),
            Some(Quantity::PositionLimits | Quantity::VelocityLimit | Quantity::EffortLimit) => {
                spans.limit.clone().unwrap_or_else(|| spans.joint.clone())
            }
            Some(Quantity::Viscous | Quantity::Coulomb) => {
                spans.dynamics.clone().unwrap_or_else(|| spans.joint.clone())
            }
            Some(Quantity::Placement) => spans.origin.clone().unwrap_or_else(|| spans.joint.clone()),
            _ => spans.joint.clone(),
        })
    };
    let mut built = build_robot(build, name, SourceFormat::Urdf, locate)?;
    built.loaded.warnings = warnings;
    Ok(built)
}

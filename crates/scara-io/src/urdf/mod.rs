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

use crate::build::{build_robot, Built, RobotBuild};
use crate::error::Result;
use crate::robot::SourceFormat;

pub(crate) mod document;
pub(crate) mod elements;
mod tree;
#[cfg(feature = "urdf-rs")]
mod values;

#[cfg(test)]
mod tests;

/// Loads a robot from a URDF file's text, parsed once as `doc`.
pub(crate) fn load(doc: &roxmltree::Document<'_>, text: &Arc<str>) -> Result<Built> {
    let robot = document::robot(doc)?;
    build(elements::read(robot)?, Some(text), |_| Ok(()))
}

/// The robot of `robot`'s values, built as [`load`] builds a file's.
#[cfg(feature = "urdf-rs")]
pub(crate) fn from_values(robot: &urdf_rs::Robot) -> Result<Built> {
    build(values::elements(robot)?, None, |_| Ok(()))
}

/// The robot of a URDF's links and joints, read from `text` (which their
/// spans point into) or, without it, given as values: the one path of
/// tree, validation and warnings every URDF robot takes, MJCF's too, which
/// `complete` gives what URDF cannot say (armature, drives, gravity)
/// before the core validates it.
pub(crate) fn build(
    elements: elements::Elements<'_>,
    text: Option<&str>,
    complete: impl FnOnce(&mut RobotBuild) -> Result<()>,
) -> Result<Built> {
    let format = match elements.dialect {
        document::Dialect::Urdf => SourceFormat::Urdf,
        document::Dialect::Mjcf => SourceFormat::Mjcf,
    };
    let name = elements.name.to_string();
    let tree::Model { mut build, spans, warnings } = tree::model(text, elements)?;
    complete(&mut build)?;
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
    let mut built = build_robot(build, name, format, locate)?;
    built.loaded.warnings = warnings;
    Ok(built)
}

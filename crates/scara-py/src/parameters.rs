//! A joint's parameters given as Python keywords: the link (mass, com,
//! inertia), friction, drive and limits, read onto a core joint. The rows
//! of `Robot.dh` and `Robot.mdh`, `replace_link` and `replace_joint` all read
//! them here, with the Robotics Toolbox's spellings beside scara's.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use scara_core::{Joint, Link};

use crate::link::PyLink;
use crate::values::{coulomb_pair, inertia, number, optional_number, qlim, vector3};

/// One keyword: scara's name and the Robotics Toolbox's, if it has another.
pub struct Key {
    pub name: &'static str,
    pub rtb: Option<&'static str>,
}

const fn key(name: &'static str, rtb: Option<&'static str>) -> Key {
    Key { name, rtb }
}

/// The link's keywords.
pub const LINK_KEYS: [Key; 3] = [key("mass", Some("m")), key("com", Some("r")), key("inertia", Some("I"))];

/// The joint's own keywords: friction, drive and limits.
pub const JOINT_KEYS: [Key; 10] = [
    key("viscous", None),
    key("coulomb", None),
    key("armature", None),
    key("gear_ratio", Some("G")),
    key("motor_inertia", Some("Jm")),
    key("motor_viscous", Some("B")),
    key("motor_coulomb", Some("Tc")),
    key("qlim", None),
    key("velocity_limit", None),
    key("effort_limit", None),
];

/// The keywords given, each under scara's name; `TypeError` for an unknown
/// keyword (with the accepted ones) or one given under both its names.
pub fn keywords<'py>(
    kwargs: Option<&Bound<'py, PyDict>>,
    keys: &[&[Key]],
    extra: &[&str],
    what: &str,
) -> PyResult<Vec<(&'static str, Bound<'py, PyAny>)>> {
    let mut found: Vec<(&'static str, Bound<'py, PyAny>)> = Vec::new();
    let Some(kwargs) = kwargs else { return Ok(found) };
    for (k, value) in kwargs.iter() {
        let given: String = k.extract()?;
        if extra.contains(&given.as_str()) {
            continue;
        }
        let known = keys.iter().flat_map(|ks| ks.iter()).find(|key| key.name == given || key.rtb == Some(&given));
        let Some(known) = known else {
            let mut names: Vec<String> = Vec::new();
            for key in keys.iter().flat_map(|ks| ks.iter()) {
                names.push(match key.rtb {
                    Some(r) => format!("{} ({r})", key.name),
                    None => key.name.to_string(),
                });
            }
            names.extend(extra.iter().map(|e| e.to_string()));
            return Err(PyTypeError::new_err(format!(
                "{what} got an unexpected keyword argument {given:?}; accepted: {}",
                names.join(", ")
            )));
        };
        if found.iter().any(|(name, _)| *name == known.name) {
            let rtb = known.rtb.unwrap_or_default();
            return Err(PyTypeError::new_err(format!(
                "{what} got both {} and {rtb}, two names of one quantity: give one",
                known.name
            )));
        }
        found.push((known.name, value));
    }
    Ok(found)
}

/// Sets the link's keywords on `link`. A `scara.Link` (a shape) given as
/// `inertia` brings its mass and centre of mass too, unless they are given.
pub fn apply_link(link: &mut Link, given: &[(&'static str, Bound<'_, PyAny>)]) -> PyResult<()> {
    let find = |name: &str| given.iter().find(|(n, _)| *n == name).map(|(_, v)| v);
    let (mass, com) = (find("mass"), find("com"));
    if let Some(value) = find("inertia") {
        if let Ok(shape) = value.cast::<PyLink>() {
            let shape = shape.get().link;
            if let Some(m) = mass {
                let m = number(m, "mass")?;
                if m != shape.mass {
                    return Err(PyValueError::new_err(format!(
                        "inertia is a shape of {} kg but mass is {m} kg: give the mass once, to the shape",
                        shape.mass
                    )));
                }
            }
            link.mass = shape.mass;
            link.com = shape.com;
            link.inertia = shape.inertia;
        } else {
            link.inertia = inertia(value, "inertia")?;
        }
    }
    if let Some(m) = mass {
        link.mass = number(m, "mass")?;
    }
    if let Some(c) = com {
        link.com = vector3(c, "com")?;
    }
    Ok(())
}

/// Sets the joint's own keywords (friction, drive, limits) on `joint`.
pub fn apply_joint(joint: &mut Joint, given: &[(&'static str, Bound<'_, PyAny>)]) -> PyResult<()> {
    for (name, value) in given {
        match *name {
            "viscous" => joint.friction.viscous = number(value, name)?,
            "coulomb" => joint.friction.coulomb = coulomb_pair(value, name)?,
            "armature" => joint.armature = number(value, name)?,
            "qlim" => joint.limits.position = qlim(value)?,
            "velocity_limit" => joint.limits.velocity = optional_number(value, name)?,
            "effort_limit" => joint.limits.effort = optional_number(value, name)?,
            "gear_ratio" => joint.drive.gear_ratio = number(value, name)?,
            "motor_inertia" => joint.drive.motor_inertia = number(value, name)?,
            "motor_viscous" => joint.drive.motor_viscous = number(value, name)?,
            "motor_coulomb" => joint.drive.motor_coulomb = coulomb_pair(value, name)?,
            _ => {}
        }
    }
    Ok(())
}

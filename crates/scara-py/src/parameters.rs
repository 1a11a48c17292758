//! A joint's parameters given as Python keywords: the link (mass, com,
//! inertia), friction, drive and limits, read onto a core joint. The rows
//! of `Robot.dh` and `Robot.mdh`, `replace_link` and `replace_joint` all read
//! them here, with the Robotics Toolbox's spellings beside scara's.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyCFunction, PyDict, PyType};
use pyo3::IntoPyObjectExt;
use scara_core::{Joint, Link};
use scara_io::parameters::{python_parameter, Access, Parameter, Value, PARAMETERS};
use std::sync::LazyLock;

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

/// The joint's own keywords: friction, drive and limits, one per parameter
/// of [`scara_io::parameters::PARAMETERS`], with the toolbox's name beside.
pub static JOINT_KEYS: LazyLock<Vec<Key>> = LazyLock::new(|| {
    PARAMETERS.iter().map(|p| Key { name: p.python_name(), rtb: p.rtb.filter(|r| *r != p.python_name()) }).collect()
});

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

/// Sets the joint's own keywords (friction, drive, limits) on `joint`,
/// each read as its parameter's [`Access`] says.
pub fn apply_joint(joint: &mut Joint, given: &[(&'static str, Bound<'_, PyAny>)]) -> PyResult<()> {
    for (name, value) in given {
        if let Some(p) = python_parameter(name) {
            apply_parameter(joint, p, value, name)?;
        }
    }
    Ok(())
}

/// Sets parameter `p` on `joint` from `value`, called `label` in messages.
pub fn apply_parameter(joint: &mut Joint, p: &Parameter, value: &Bound<'_, PyAny>, label: &str) -> PyResult<()> {
    match p.access {
        Access::Number { set, .. } => set(joint, number(value, label)?),
        Access::Coulomb { set, .. } => set(joint, coulomb_pair(value, label)?),
        Access::Limits { set, .. } => set(joint, qlim(value)?),
        Access::OptionalNumber { set, .. } => set(joint, optional_number(value, label)?),
    }
    Ok(())
}

/// A parameter's value as Python sees it: a float, a pair, or None.
pub fn value_object<'py>(py: Python<'py>, value: Value) -> PyResult<Bound<'py, PyAny>> {
    match value {
        Value::Number(x) => x.into_bound_py_any(py),
        Value::Coulomb([p, n]) => (p, n).into_bound_py_any(py),
        Value::Limits(limits) => limits.map(|[l, u]| (l, u)).into_bound_py_any(py),
        Value::OptionalNumber(x) => x.into_bound_py_any(py),
    }
}

/// Adds to `class` a read-only property per parameter, reading the joint
/// `joint_of` finds in an instance: the views of a joint (`robot.joints[i]`,
/// a DH row) show every parameter of the table, documented by it.
pub fn add_parameter_properties(
    class: &Bound<'_, PyType>,
    joint_of: fn(&Bound<'_, PyAny>) -> PyResult<Joint>,
) -> PyResult<()> {
    let py = class.py();
    let property = py.import("builtins")?.getattr("property")?;
    for p in &PARAMETERS {
        let get = PyCFunction::new_closure(py, None, None, move |args, _| -> PyResult<Py<PyAny>> {
            let py = args.py();
            let joint = joint_of(&args.get_item(0)?)?;
            Ok(value_object(py, p.get(&joint))?.unbind())
        })?;
        let doc = format!("{}, {}.", capitalised(p.description), p.units_text());
        class.setattr(p.python_name(), property.call1((get, py.None(), py.None(), doc))?)?;
    }
    Ok(())
}

/// `text` with its first letter a capital.
fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map(|c| c.to_uppercase().chain(chars).collect()).unwrap_or_default()
}

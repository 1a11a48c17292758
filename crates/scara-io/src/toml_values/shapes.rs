//! A link's inertia: six components, or a shape (rod, cylinder, box, sphere)
//! of the link's mass.

use scara_core::nalgebra::Vector3;
use scara_core::{Axis, Link};
use toml::Spanned;

use crate::error::{did_you_mean, ErrorKind, LoadError, Result};

const INERTIA_HELP: &str = "inertia = [ixx, iyy, izz, ixy, ixz, iyz] in kg·m² about the centre of mass, or a shape: \
{ rod = { length = 1.0, axis = \"x\" } }, { cylinder = { radius = 0.05, length = 1.0, axis = \"z\" } }, \
{ box = { size = [0.1, 0.1, 0.5] } }, { sphere = { radius = 0.1 } }";

/// The link's inertia about its centre of mass, from components or a shape.
/// The payload's (`joint` is `None`) or a joint's link's.
pub(crate) fn inertia(value: &Spanned<toml::Value>, mass: f64, com: Vector3<f64>, joint: Option<&str>) -> Result<Link> {
    let fault = |message: String| {
        let mut e = LoadError::new(ErrorKind::Format, message)
            .with_span(value.span())
            .with_quantity("inertia")
            .with_help(INERTIA_HELP);
        e.joint = joint.map(str::to_string);
        e
    };
    let number = |v: &toml::Value, what: &str| -> Result<f64> {
        let x = match v {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(i) => *i as f64,
            other => return Err(fault(format!("inertia: {what} is {}, not a number", other.type_str()))),
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(fault(format!("inertia: {what} is {x}, not a finite number")))
        }
    };
    match value.get_ref() {
        toml::Value::Array(items) => {
            if items.len() != 6 {
                return Err(fault(format!("inertia has {} numbers, expected 6", items.len())));
            }
            let mut i = [0.0; 6];
            for (k, item) in items.iter().enumerate() {
                i[k] = number(item, "an entry")?;
            }
            Ok(Link::from_components(mass, com, i))
        }
        toml::Value::Table(table) => {
            let shapes = ["rod", "cylinder", "box", "sphere"];
            if table.len() != 1 {
                return Err(fault(format!("inertia has {} shapes, expected one", table.len())));
            }
            let Some((shape, params)) = table.iter().next() else { unreachable!("one entry") };
            let Some(params) = params.as_table() else {
                return Err(fault(format!("inertia: {shape} must be a table such as {{ length = 1.0 }}")));
            };
            let allowed: &[&str] = match shape.as_str() {
                "rod" => &["length", "axis"],
                "cylinder" => &["radius", "length", "axis"],
                "box" => &["size"],
                "sphere" => &["radius"],
                other => {
                    let hint =
                        did_you_mean(other, shapes).map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default();
                    return Err(fault(format!("inertia: unknown shape `{other}`{hint}")));
                }
            };
            if let Some(extra) = params.keys().find(|k| !allowed.contains(&k.as_str())) {
                let hint = did_you_mean(extra, allowed.iter().copied())
                    .map(|s| format!(" (did you mean `{s}`?)"))
                    .unwrap_or_default();
                return Err(fault(format!(
                    "inertia: unknown key `{extra}` of {shape}{hint}; accepted: {}",
                    allowed.join(", ")
                )));
            }
            let get = |key: &str| -> Result<f64> {
                let v = params.get(key).ok_or_else(|| fault(format!("inertia: {shape} needs `{key}`")))?;
                let x = number(v, key)?;
                if x < 0.0 {
                    return Err(fault(format!("inertia: {shape} {key} is {x}, but must be zero or positive")));
                }
                Ok(x)
            };
            let axis = || -> Result<Axis> {
                match params.get("axis").map(|a| a.as_str()) {
                    None => Ok(Axis::Z),
                    Some(Some("x")) => Ok(Axis::X),
                    Some(Some("y")) => Ok(Axis::Y),
                    Some(Some("z")) => Ok(Axis::Z),
                    Some(_) => Err(fault(format!("inertia: {shape} axis must be \"x\", \"y\" or \"z\""))),
                }
            };
            match shape.as_str() {
                "rod" => Ok(Link::rod(mass, get("length")?, axis()?, com)),
                "cylinder" => Ok(Link::cylinder(mass, get("radius")?, get("length")?, axis()?, com)),
                "sphere" => Ok(Link::sphere(mass, get("radius")?, com)),
                _ => {
                    let size = params.get("size").and_then(|s| s.as_array());
                    let Some(size) = size.filter(|s| s.len() == 3) else {
                        return Err(fault("inertia: box needs size = [x, y, z] in m".into()));
                    };
                    let mut s = [0.0; 3];
                    for (k, v) in size.iter().enumerate() {
                        s[k] = number(v, "a size")?;
                        if s[k] < 0.0 {
                            return Err(fault(format!("inertia: box size holds {}, but must be positive", s[k])));
                        }
                    }
                    Ok(Link::cuboid(mass, Vector3::from(s), com))
                }
            }
        }
        other => Err(fault(format!("inertia is {}, expected six numbers or a shape", other.type_str()))),
    }
}

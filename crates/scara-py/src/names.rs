//! Robot and joint names as a robot holds them, checked by scara-io's one
//! rule of names (as the TOML and URDF readers check theirs): shared by the
//! robots built in Python and those unpickled.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use scara_io::{name_fault, NameRole};

/// The joints' names: each row's own, or j1, j2, … by its place; checked as
/// a robot file's are (a `ValueError` naming the row).
pub fn joint_names(given: &[Option<String>]) -> PyResult<Vec<String>> {
    let mut names: Vec<String> = Vec::with_capacity(given.len());
    for (i, name) in given.iter().enumerate() {
        let name = name.clone().unwrap_or_else(|| format!("j{}", i + 1));
        if let Some(fault) = name_fault(&name, NameRole::Joint) {
            return Err(PyValueError::new_err(format!("row {}: the joint's name {} {fault}", i + 1, shown(&name))));
        }
        if let Some(k) = names.iter().position(|n| *n == name) {
            return Err(PyValueError::new_err(format!(
                "row {} is named {}, as row {} is: every joint needs its own name",
                i + 1,
                shown(&name),
                k + 1
            )));
        }
        names.push(name);
    }
    Ok(names)
}

/// The robot's name, checked as a robot file's is (a `ValueError`).
pub fn robot_name(name: String) -> PyResult<String> {
    match name_fault(&name, NameRole::Robot) {
        None => Ok(name),
        Some(fault) => Err(PyValueError::new_err(format!("the robot's name {} {fault}", shown(&name)))),
    }
}

/// A name quoted for a message: at most 60 characters, those that do not
/// print as themselves escaped.
fn shown(name: &str) -> String {
    let cut: String = name.chars().take(60).collect();
    let more = if cut.len() < name.len() { "…" } else { "" };
    format!("\"{}{more}\"", scara_io::escape_controls(&cut))
}

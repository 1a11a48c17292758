//! Joint names as a robot holds them: one per joint, each one a robot file
//! could hold, shared by the robots built in Python and those unpickled.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The joints' names: each row's own, or j1, j2, … by its place; checked as
/// a robot file's are (a `ValueError` naming the row).
pub fn joint_names(given: &[Option<String>]) -> PyResult<Vec<String>> {
    let mut names: Vec<String> = Vec::with_capacity(given.len());
    for (i, name) in given.iter().enumerate() {
        let name = name.clone().unwrap_or_else(|| format!("j{}", i + 1));
        check_name(&name, i)?;
        if let Some(k) = names.iter().position(|n| *n == name) {
            return Err(PyValueError::new_err(format!(
                "row {} is named {name:?}, as row {} is: every joint needs its own name",
                i + 1,
                k + 1
            )));
        }
        names.push(name);
    }
    Ok(names)
}

/// A joint's name a robot file can hold (see scara-io's TOML reader).
fn check_name(name: &str, i: usize) -> PyResult<()> {
    let fault = |why: &str| PyValueError::new_err(format!("row {}: the joint's name {name:?} {why}", i + 1));
    if name.is_empty() {
        return Err(fault("is empty"));
    }
    if name.chars().any(char::is_control) {
        return Err(fault("holds a control character"));
    }
    if name.chars().count() > 256 {
        return Err(fault("is longer than 256 characters"));
    }
    if name == "base" || name == "tool" {
        return Err(fault("names one of the robot's frames (base, tool)"));
    }
    Ok(())
}

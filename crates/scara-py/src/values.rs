//! Parameter values given from Python: numbers, vectors, an inertia in any
//! of its three forms, Coulomb pairs and position limits, each read with an
//! error that names it.

use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use scara_core::nalgebra::{Matrix3, Vector3};
use scara_core::Link;

use crate::errors::dimension_error;
use crate::states::array_arg;

/// The type of `ob` as a message names it, with its article: "an int", "a str".
pub fn a_type(ob: &Bound<'_, PyAny>) -> String {
    let name = ob.get_type().name().map(|n| n.to_string()).unwrap_or_default();
    let article = if name.starts_with(['a', 'e', 'i', 'o', 'u', 'A', 'E', 'I', 'O', 'U']) { "an" } else { "a" };
    format!("{article} {name}")
}

/// A float argument: a `ValueError` for an int too large for a float (10**400), a
/// `TypeError` for what is no number.
pub fn number(value: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    value.extract::<f64>().map_err(|err| {
        if err.is_instance_of::<PyOverflowError>(value.py()) {
            PyValueError::new_err(format!("{name} is an int too large for a float (at most about 1.8e308)"))
        } else {
            PyTypeError::new_err(format!("{name} is {}, expected a number", a_type(value)))
        }
    })
}

/// A float argument, or `None`.
pub fn optional_number(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Option<f64>> {
    if value.is_none() {
        Ok(None)
    } else {
        number(value, name).map(Some)
    }
}

/// A vector of `n` numbers.
pub fn fixed<const N: usize>(value: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; N]> {
    let (values, _) = array_arg(value, name, &[Some(N)], &format!("({N},)"))?;
    let mut out = [0.0; N];
    out.copy_from_slice(&values);
    Ok(out)
}

/// A 3-vector.
pub fn vector3(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Vector3<f64>> {
    fixed::<3>(value, name).map(Vector3::from)
}

/// An inertia tensor about the centre of mass: a 3×3 matrix, the six
/// components [ixx, iyy, izz, ixy, ixz, iyz], or the three principal moments.
pub fn inertia(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Matrix3<f64>> {
    let expected = "(3, 3), (6,) [ixx, iyy, izz, ixy, ixz, iyz] or (3,) [ixx, iyy, izz]";
    let py = value.py();
    let ndim: usize = py.import("numpy")?.getattr("ndim")?.call1((value,))?.extract()?;
    if ndim == 2 {
        let (v, _) = array_arg(value, name, &[Some(3), Some(3)], expected)?;
        return Ok(Matrix3::from_row_slice(&v));
    }
    let (v, shape) = array_arg(value, name, &[None], expected)?;
    match v.len() {
        6 => Ok(Link::from_components(0.0, Vector3::zeros(), [v[0], v[1], v[2], v[3], v[4], v[5]]).inertia),
        3 => Ok(Matrix3::from_diagonal(&Vector3::new(v[0], v[1], v[2]))),
        _ => Err(dimension_error(py, name, expected, &shape)),
    }
}

/// Coulomb friction: one value c (c at q̇ > 0, −c at q̇ < 0) or the pair
/// [at q̇ > 0, at q̇ < 0], signed.
pub fn coulomb_pair(value: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; 2]> {
    if let Ok(c) = value.extract::<f64>() {
        return Ok([c, -c]);
    }
    let (v, shape) = array_arg(value, name, &[None], "a number, or (2,) [at q̇ > 0, at q̇ < 0]")?;
    match v[..] {
        [p, n] => Ok([p, n]),
        _ => Err(dimension_error(value.py(), name, "a number, or (2,) [at q̇ > 0, at q̇ < 0]", &shape)),
    }
}

/// Position limits [lower, upper], or `None` for none.
pub fn qlim(value: &Bound<'_, PyAny>) -> PyResult<Option<[f64; 2]>> {
    if value.is_none() {
        return Ok(None);
    }
    fixed::<2>(value, "qlim").map(Some)
}

//! `scara.Link`, a rigid link's mass properties, and the shapes that make
//! one (rod, cylinder, cuboid, sphere), as the robot file's shapes.

use numpy::{IntoPyArray, PyArray2};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::nalgebra::{Matrix3, Vector3};
use scara_core::{Axis, Link};

use crate::values::vector3;

/// A rigid link's mass properties: mass (kg), centre of mass (m) and the
/// inertia tensor about the centre of mass (kg·m²), in the link's frame.
///
/// ``scara.Link(mass, com=(0, 0, 0), inertia=(0, 0, 0))``; ``inertia`` is a
/// 3×3 matrix, the six components ``[ixx, iyy, izz, ixy, ixz, iyz]`` or the
/// three principal moments ``[ixx, iyy, izz]``. The shapes ``scara.rod``,
/// ``cylinder``, ``cuboid`` and ``sphere`` make one too. A ``Link`` can be
/// given as a row's ``inertia`` (its mass and com come with it) and is what
/// ``robot.links[i]`` returns.
#[pyclass(name = "Link", module = "scara", frozen)]
pub struct PyLink {
    pub link: Link,
}

impl PyLink {
    pub fn object(py: Python<'_>, link: Link) -> PyResult<Py<PyLink>> {
        Py::new(py, PyLink { link })
    }
}

/// A 3×3 matrix as a float64 array.
pub fn matrix<'py>(py: Python<'py>, m: &Matrix3<f64>) -> Bound<'py, PyArray2<f64>> {
    let rows: Vec<Vec<f64>> = (0..3).map(|r| (0..3).map(|c| m[(r, c)]).collect()).collect();
    PyArray2::from_vec2(py, &rows).expect("three rows of three")
}

/// The six components [ixx, iyy, izz, ixy, ixz, iyz] of an inertia.
pub fn components(i: &Matrix3<f64>) -> [f64; 6] {
    [i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]]
}

#[pymethods]
impl PyLink {
    #[new]
    #[pyo3(signature = (mass = 0.0, com = None, inertia = None))]
    fn new(mass: f64, com: Option<&Bound<'_, PyAny>>, inertia: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let com = com.map(|c| vector3(c, "com")).transpose()?.unwrap_or_else(Vector3::zeros);
        if let Some(i) = inertia {
            if i.cast::<PyLink>().is_ok() {
                return Err(PyTypeError::new_err("inertia of a Link is a tensor, not another Link"));
            }
        }
        let inertia = inertia.map(|i| crate::values::inertia(i, "inertia")).transpose()?;
        Ok(PyLink { link: Link::new(mass, com, inertia.unwrap_or_else(Matrix3::zeros)) })
    }

    /// Mass, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.link.mass
    }

    /// Centre of mass in the link frame, m, shape (3,).
    #[getter]
    fn com<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.link.com.as_slice().to_vec().into_pyarray(py).into_any()
    }

    /// Inertia tensor about the centre of mass, link-frame axes, kg·m², shape (3, 3).
    #[getter]
    fn inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.link.inertia).into_any()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<PyLink>().is_ok_and(|o| o.get().link == self.link)
    }

    fn __repr__(&self) -> String {
        let c = self.link.com;
        let i = components(&self.link.inertia);
        format!(
            "Link(mass={:?}, com=[{:?}, {:?}, {:?}], inertia=[{:?}, {:?}, {:?}, {:?}, {:?}, {:?}])",
            self.link.mass, c.x, c.y, c.z, i[0], i[1], i[2], i[3], i[4], i[5]
        )
    }

    /// Pickling and copying: the mass, com and inertia.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let link = slf.get().link;
        let args = (link.mass, link.com.as_slice().to_vec(), components(&link.inertia).to_vec()).into_pyobject(py)?;
        Ok((slf.get_type().into_any(), args))
    }
}

fn axis_arg(axis: &str) -> PyResult<Axis> {
    match axis {
        "x" => Ok(Axis::X),
        "y" => Ok(Axis::Y),
        "z" => Ok(Axis::Z),
        other => {
            Err(PyValueError::new_err(format!("axis is {}, expected \"x\", \"y\" or \"z\"", scara_io::quote(other))))
        }
    }
}

fn size_arg(value: f64, name: &str, shape: &str) -> PyResult<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(PyValueError::new_err(format!(
            "{shape}: {name} is {}, expected a length in m, zero or positive",
            scara_io::short_number(value)
        )))
    }
}

fn com_arg(com: Option<&Bound<'_, PyAny>>) -> PyResult<Vector3<f64>> {
    Ok(com.map(|c| vector3(c, "com")).transpose()?.unwrap_or_else(Vector3::zeros))
}

/// A thin rod of ``mass`` (kg) and ``length`` (m) along ``axis`` (``"x"``,
/// ``"y"`` or ``"z"``), centred on ``com``: m·L²/12 across, 0 along (the
/// seed's links). A ``Link``, as the TOML ``{ rod = { length, axis } }``.
#[pyfunction]
#[pyo3(signature = (mass, length, axis = "z", com = None))]
pub fn rod(mass: f64, length: f64, axis: &str, com: Option<&Bound<'_, PyAny>>) -> PyResult<PyLink> {
    let length = size_arg(length, "length", "rod")?;
    Ok(PyLink { link: Link::rod(mass, length, axis_arg(axis)?, com_arg(com)?) })
}

/// A solid cylinder of ``mass`` (kg), ``radius`` and ``length`` (m) along
/// ``axis``, centred on ``com``. A ``Link``, as the TOML ``{ cylinder = … }``.
#[pyfunction]
#[pyo3(signature = (mass, radius, length, axis = "z", com = None))]
pub fn cylinder(mass: f64, radius: f64, length: f64, axis: &str, com: Option<&Bound<'_, PyAny>>) -> PyResult<PyLink> {
    let (radius, length) = (size_arg(radius, "radius", "cylinder")?, size_arg(length, "length", "cylinder")?);
    Ok(PyLink { link: Link::cylinder(mass, radius, length, axis_arg(axis)?, com_arg(com)?) })
}

/// A solid box of ``mass`` (kg) with edges ``size`` = (x, y, z) (m),
/// centred on ``com``. A ``Link``, as the TOML ``{ box = { size } }``.
#[pyfunction]
#[pyo3(signature = (mass, size, com = None))]
pub fn cuboid(mass: f64, size: &Bound<'_, PyAny>, com: Option<&Bound<'_, PyAny>>) -> PyResult<PyLink> {
    let size = vector3(size, "size")?;
    for s in size.iter() {
        size_arg(*s, "size", "cuboid")?;
    }
    Ok(PyLink { link: Link::cuboid(mass, size, com_arg(com)?) })
}

/// A solid sphere of ``mass`` (kg) and ``radius`` (m) centred on ``com``.
/// A ``Link``, as the TOML ``{ sphere = { radius } }``.
#[pyfunction]
#[pyo3(signature = (mass, radius, com = None))]
pub fn sphere(mass: f64, radius: f64, com: Option<&Bound<'_, PyAny>>) -> PyResult<PyLink> {
    Ok(PyLink { link: Link::sphere(mass, size_arg(radius, "radius", "sphere")?, com_arg(com)?) })
}

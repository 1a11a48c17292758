//! `Robot.from_rtb`: a Robotics Toolbox for Python `DHRobot`, read by its
//! attributes (duck-typed: scara does not import the toolbox), with its
//! dynamics and drives.

use pyo3::exceptions::{PyAttributeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use scara_core::nalgebra::{Matrix3, Vector3};
use scara_core::{Joint, JointType, Link};

use crate::builder::{each_row, pose_arg, robot_of_rows, Convention, Row};
use crate::parameters::apply_parameter;
use crate::robot::PyRobot;
use crate::values::{fixed, inertia, number};
use scara_io::parameters::PARAMETERS;

/// Attribute `name` of `ob`, None where it is missing (an `AttributeError`)
/// or None. Any other exception its property raises (a `KeyboardInterrupt`,
/// a `MemoryError`, a bug in the object) is raised: it says nothing about the
/// robot, so no default stands in for the value.
fn attr<'py>(ob: &Bound<'py, PyAny>, name: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
    match ob.getattr(name) {
        Ok(v) if v.is_none() => Ok(None),
        Ok(v) => Ok(Some(v)),
        Err(err) if err.is_instance_of::<PyAttributeError>(ob.py()) => Ok(None),
        Err(err) => Err(err),
    }
}

/// A number attribute of link `i`, `default` where it is missing or None.
fn link_number(link: &Bound<'_, PyAny>, i: usize, name: &str, default: f64) -> PyResult<f64> {
    attr(link, name)?.map(|v| number(&v, &format!("links[{i}].{name}"))).transpose().map(|v| v.unwrap_or(default))
}

/// The joint of one toolbox link: its dynamics (m, r, I) and drive (B, Tc, G, Jm).
fn link_row(link: &Bound<'_, PyAny>, i: usize) -> PyResult<Row> {
    let what = |name: &str| format!("links[{i}].{name}");
    let prismatic = match (attr(link, "isprismatic")?, attr(link, "isrevolute")?) {
        (Some(p), _) => p.is_truthy()?,
        (None, Some(r)) => !r.is_truthy()?,
        (None, None) => {
            return Err(PyTypeError::new_err(format!(
                "links[{i}] has neither isrevolute nor isprismatic: not a Robotics Toolbox DH link"
            )))
        }
    };
    if let Some(flip) = attr(link, "flip")? {
        if flip.is_truthy()? {
            return Err(PyValueError::new_err(format!("links[{i}].flip is set: scara has no flipped joints")));
        }
    }
    let kind = if prismatic { JointType::Prismatic } else { JointType::Revolute };
    let (d, a, alpha) =
        (link_number(link, i, "d", 0.0)?, link_number(link, i, "a", 0.0)?, link_number(link, i, "alpha", 0.0)?);
    let (theta, offset) = (link_number(link, i, "theta", 0.0)?, link_number(link, i, "offset", 0.0)?);
    // The toolbox adds q and the offset to θ (revolute) or d (prismatic);
    // the other constant is the row's own.
    let (theta, d) = if prismatic { (theta, offset) } else { (offset, d) };
    let mass = link_number(link, i, "m", 0.0)?;
    let com = attr(link, "r")?.map(|r| fixed::<3>(&r, &what("r"))).transpose()?.unwrap_or_default();
    let inertia = attr(link, "I")?.map(|v| inertia(&v, &what("I"))).transpose()?.unwrap_or_else(Matrix3::zeros);
    let mut joint = Joint { kind, link: Link::new(mass, Vector3::from(com), inertia), ..Joint::default() };
    // The parameters the toolbox has: qlim and the drive, gear ratio G,
    // motor inertia Jm, motor viscous B and Coulomb Tc = [Tc⁺, Tc⁻], on the motor side.
    for p in PARAMETERS.iter() {
        if let Some(value) = p.rtb.map(|name| attr(link, name)).transpose()?.flatten() {
            apply_parameter(&mut joint, p, &value, &what(p.rtb.unwrap_or(p.key)))?;
        }
    }
    let name = attr(link, "name")?.map(|n| n.extract::<String>()).transpose()?.filter(|n| !n.is_empty());
    Ok(Row { kind, name, theta, d, a, alpha, joint })
}

#[pymethods]
impl PyRobot {
    /// The robot of a Robotics Toolbox for Python ``DHRobot`` (standard or
    /// modified DH), read by its attributes: the robot's ``links``,
    /// ``mdh``, ``gravity``, ``base``, ``tool`` and ``name``, and each
    /// link's ``isrevolute``/``isprismatic``, ``d``, ``a``, ``alpha``,
    /// ``theta``, ``offset``, ``qlim``, dynamics ``m``, ``r``, ``I`` and
    /// drive ``G``, ``Jm``, ``B``, ``Tc`` (motor side, reflected to the
    /// joint as the toolbox's ``rne`` does). scara does not import the
    /// toolbox. Links with an empty name are called j1, j2, …, and a robot
    /// with none (or an empty one) ``robot``. The literature inertias that
    /// break the triangle inequality (the Puma 560's, the Stanford arm's)
    /// are computed as given with a ``PhysicalConsistencyWarning``;
    /// ``strict=True`` refuses them.
    ///
    /// Raises:
    ///     TypeError: an object that is not a toolbox ``DHRobot``.
    ///     RobotError: its numbers are not a valid robot.
    #[staticmethod]
    #[pyo3(signature = (robot, *, strict = false))]
    fn from_rtb(py: Python<'_>, robot: &Bound<'_, PyAny>, strict: bool) -> PyResult<Self> {
        let links = attr(robot, "links")?.ok_or_else(|| {
            PyTypeError::new_err("from_rtb takes a Robotics Toolbox DHRobot: this object has no links")
        })?;
        let mdh = attr(robot, "mdh")?.map(|m| m.is_truthy()).transpose()?.unwrap_or(false);
        let mut rows = Vec::new();
        each_row(&links, "links", |i, link| {
            rows.push(link_row(&link, i)?);
            Ok(())
        })?;
        let gravity = match attr(robot, "gravity")? {
            Some(g) => Vector3::from(fixed::<3>(&g, "gravity")?),
            None => Vector3::from(scara_io::DEFAULT_GRAVITY),
        };
        let base = pose_arg(attr(robot, "base")?.as_ref(), "base")?;
        let tool = pose_arg(attr(robot, "tool")?.as_ref(), "tool")?;
        // The toolbox names a robot "" unless told otherwise: that is no name, as a missing one.
        let name = attr(robot, "name")?.map(|n| n.extract::<String>()).transpose()?.filter(|n| !n.is_empty());
        let name = name.unwrap_or_else(|| "robot".into());
        let convention = if mdh { Convention::Mdh } else { Convention::Dh };
        robot_of_rows(py, &rows, convention, name, gravity, base, tool, strict).map(PyRobot::new)
    }
}

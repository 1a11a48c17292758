//! Prescribed motions and torque inputs as Python objects: each is a thin
//! wrapper over scara-io's one description of it (`MotionSpec`,
//! `TorqueSpec`, checked when made), which the CLI uses too.

use std::sync::Arc;

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::motion::Interpolation;
use scara_core::Result as CoreResult;
use scara_io::{MotionSpec, TorqueSpec};

use crate::errors::{dimension_error, input_error, motion_error};
use crate::robot::PyRobot;
use crate::states::array_arg;

/// The motion that argument `ob` (a ConstantAcceleration, Waypoints or Samples) holds.
pub fn motion_arg(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Arc<MotionSpec>> {
    if let Ok(m) = ob.cast::<Motion>() {
        return Ok(m.get().spec.clone());
    }
    let type_name = ob.get_type().name().map(|n| n.to_string()).unwrap_or_default();
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "{name} must be a scara.ConstantAcceleration, scara.Waypoints or scara.Samples, not {type_name}"
    )))
}

/// A joint vector of any length (the motion fixes dof), finite.
fn vector(ob: &Bound<'_, PyAny>, name: &str, len: Option<usize>) -> PyResult<Vec<f64>> {
    let expected = len.map_or("(dof,)".to_string(), |n| format!("({n},) like q0"));
    Ok(array_arg(ob, name, &[len], &expected)?.0)
}

/// Rows of a series: shape (K, dof), with K and dof fixed where given.
fn rows(ob: &Bound<'_, PyAny>, name: &str, k: usize, dof: Option<usize>) -> PyResult<(Vec<f64>, usize)> {
    let expected = match dof {
        Some(d) => format!("({k}, {d}): one row per time, one column per joint"),
        None => format!("({k}, dof): one row per time"),
    };
    let (values, shape) = array_arg(ob, name, &[Some(k), dof], &expected)?;
    Ok((values, shape[1]))
}

/// Rows of a series that may be left out (None): shape (K, dof).
fn optional_rows(ob: Option<&Bound<'_, PyAny>>, name: &str, k: usize, dof: usize) -> PyResult<Option<Vec<f64>>> {
    ob.filter(|a| !a.is_none()).map(|a| rows(a, name, k, Some(dof)).map(|(values, _)| values)).transpose()
}

/// Times of a series: shape (K,) with K ≥ 2.
fn times(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let expected = "(K,) with K ≥ 2";
    let times = array_arg(ob, name, &[None], expected)?.0;
    if times.len() < 2 {
        return Err(dimension_error(ob.py(), name, expected, &[times.len()]));
    }
    Ok(times)
}

/// A description scara-io made, its error that of the caller's input.
fn made<T>(py: Python<'_>, made: CoreResult<T>) -> PyResult<T> {
    made.map_err(|e| input_error(py, &e, &[]))
}

/// q, q̇, q̈ of `motion` at the time or times `t`, as a tuple of arrays of
/// shape (dof,) for one time or (K, dof) for K times.
fn sample<'py>(py: Python<'py>, motion: &MotionSpec, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
    let dof = motion.dof();
    let (ts, one) = match t.extract::<f64>() {
        Ok(t) => (vec![t], true),
        Err(_) => (array_arg(t, "t", &[None], "a float or (K,)")?.0, false),
    };
    let (q, qd, qdd) = made(py, motion.sample_rows(&ts))?;
    let array = |v: Vec<f64>| -> PyResult<Bound<'py, PyAny>> {
        if one {
            Ok(v.into_pyarray(py).into_any())
        } else {
            let a = Array2::from_shape_vec((ts.len(), dof), v)
                .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
            Ok(a.into_pyarray(py).into_any())
        }
    };
    PyTuple::new(py, [array(q)?, array(qd)?, array(qdd)?])
}

/// A prescribed motion of the joints over time: the base class of
/// ``ConstantAcceleration``, ``Waypoints`` and ``Samples``, which make one.
#[pyclass(module = "scara", frozen, subclass)]
pub struct Motion {
    spec: Arc<MotionSpec>,
}

impl Motion {
    /// The Python object of `spec`: a ConstantAcceleration, Waypoints or Samples.
    pub fn object(py: Python<'_>, spec: MotionSpec) -> PyResult<Py<PyAny>> {
        Ok(match spec.numbers() {
            scara_io::MotionNumbers::ConstantAcceleration { .. } => {
                Py::new(py, Motion::init(spec, ConstantAcceleration))?.into_any()
            }
            scara_io::MotionNumbers::Waypoints { .. } => Py::new(py, Motion::init(spec, Waypoints))?.into_any(),
            scara_io::MotionNumbers::Samples { .. } => Py::new(py, Motion::init(spec, Samples))?.into_any(),
        })
    }

    /// The initializer of subclass `T`'s object that holds `spec`.
    fn init<T: pyo3::PyClass<BaseType = Motion>>(spec: MotionSpec, motion: T) -> PyClassInitializer<T> {
        PyClassInitializer::from(Motion { spec: Arc::new(spec) }).add_subclass(motion)
    }
}

#[pymethods]
impl Motion {
    /// Number of joints the motion drives.
    #[getter]
    fn dof(&self) -> usize {
        self.spec.dof()
    }

    /// q, q̇, q̈ at time ``t`` (s, a float or an array of K times): a tuple of
    /// three float64 arrays of shape (dof,) or (K, dof).
    fn sample<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        sample(py, &self.spec, t)
    }

    fn __repr__(&self) -> String {
        let dof = self.spec.dof();
        match (self.spec.interpolation(), self.spec.times()) {
            (Some(_), Some(times)) => {
                format!("<scara.Waypoints: {} {} waypoints of {dof} joints>", times.len(), self.spec.kind_name())
            }
            (None, Some(_)) => format!("<scara.Samples of {dof} joints>"),
            _ => format!("<scara.ConstantAcceleration of {dof} joints>"),
        }
    }
}

/// Constant acceleration of every joint from an initial state:
/// q(t) = q0 + qd0·t + ½·qdd·t², q̇(t) = qd0 + qdd·t, q̈(t) = qdd.
/// The seed's motion is ``ConstantAcceleration([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1])``.
///
/// Args:
///     q0: positions at t = 0, rad or m; shape (dof,).
///     qd0: velocities at t = 0, rad/s or m/s; shape (dof,).
///     qdd: the constant accelerations, rad/s² or m/s²; shape (dof,).
///
/// Raises:
///     DimensionError: the three vectors differ in length or are not 1-D.
///     MotionError: a number is not finite.
#[pyclass(module = "scara", frozen, extends = Motion)]
pub struct ConstantAcceleration;

#[pymethods]
impl ConstantAcceleration {
    #[new]
    fn new(
        py: Python<'_>,
        q0: &Bound<'_, PyAny>,
        qd0: &Bound<'_, PyAny>,
        qdd: &Bound<'_, PyAny>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let q0 = vector(q0, "q0", None)?;
        let qd0 = vector(qd0, "qd0", Some(q0.len()))?;
        let qdd = vector(qdd, "qdd", Some(q0.len()))?;
        Ok(Motion::init(made(py, MotionSpec::constant_acceleration(q0, qd0, qdd))?, ConstantAcceleration))
    }
}

/// Polynomials between waypoints, joint by joint: quintic (position,
/// velocity and acceleration met at every waypoint) or cubic (position and
/// velocity). Before the first waypoint and after the last the robot rests
/// at the nearer end: q is that waypoint's position, q̇ = q̈ = 0.
///
/// Args:
///     times: the waypoints' times, s; shape (K,), K ≥ 2, strictly increasing.
///     q: positions, rad or m; shape (K, dof).
///     qd: velocities, rad/s or m/s, shape (K, dof); None for zero
///         velocities at every waypoint.
///     qdd: accelerations, rad/s² or m/s², shape (K, dof), for a quintic;
///         None for zero accelerations at every waypoint. Not used by a cubic
///         (giving it with ``interpolation="cubic"`` is an error).
///     interpolation: ``"quintic"`` (the default) or ``"cubic"``.
///
/// Raises:
///     DimensionError: an array's shape is wrong.
///     MotionError: the times do not increase, a number is not finite, or an
///         unknown interpolation.
#[pyclass(module = "scara", frozen, extends = Motion)]
pub struct Waypoints;

#[pymethods]
impl Waypoints {
    #[new]
    #[pyo3(signature = (times, q, qd = None, qdd = None, interpolation = "quintic"))]
    fn new(
        py: Python<'_>,
        times: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        qd: Option<&Bound<'_, PyAny>>,
        qdd: Option<&Bound<'_, PyAny>>,
        interpolation: &str,
    ) -> PyResult<PyClassInitializer<Self>> {
        let interpolation = match interpolation {
            "quintic" => Interpolation::Quintic,
            "cubic" => Interpolation::Cubic,
            other => {
                let message = format!("interpolation is {other:?}, expected \"quintic\" or \"cubic\"");
                return Err(motion_error(py, "interpolation", message));
            }
        };
        let times = self::times(times, "times")?;
        let (q, dof) = rows(q, "q", times.len(), None)?;
        let (qd, qdd) = (optional_rows(qd, "qd", times.len(), dof)?, optional_rows(qdd, "qdd", times.len(), dof)?);
        if qdd.is_some() && interpolation == Interpolation::Cubic {
            let message = "qdd is given, but a cubic meets positions and velocities only: \
                           leave qdd out or use interpolation=\"quintic\""
                .to_string();
            return Err(motion_error(py, "qdd", message));
        }
        let spec = made(py, MotionSpec::waypoints(interpolation, dof, times, q, qd, qdd))?;
        Ok(Motion::init(spec, Waypoints))
    }
}

/// A sampled trajectory: times and positions, with velocities and
/// accelerations where known. Missing derivatives come from a natural cubic
/// spline through the samples (q̇ and q̈ from q, or q̈ from q̇); between
/// samples the motion is the quintic through the samples' (q, q̇, q̈).
/// Before the first sample and after the last the robot rests at the nearer
/// end: q is that sample's position, q̇ = q̈ = 0.
///
/// Args:
///     t: the sample times, s; shape (K,), K ≥ 2, strictly increasing.
///     q: positions, rad or m; shape (K, dof).
///     qd: velocities, rad/s or m/s, shape (K, dof); or None.
///     qdd: accelerations, rad/s² or m/s², shape (K, dof); or None.
///
/// Raises:
///     DimensionError: an array's shape is wrong.
///     MotionError: the times do not increase, or a number is not finite.
#[pyclass(module = "scara", frozen, extends = Motion)]
pub struct Samples;

#[pymethods]
impl Samples {
    #[new]
    #[pyo3(signature = (t, q, qd = None, qdd = None))]
    fn new(
        py: Python<'_>,
        t: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        qd: Option<&Bound<'_, PyAny>>,
        qdd: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let t = times(t, "t")?;
        let (q, dof) = rows(q, "q", t.len(), None)?;
        let (qd, qdd) = (optional_rows(qd, "qd", t.len(), dof)?, optional_rows(qdd, "qdd", t.len(), dof)?);
        Ok(Motion::init(made(py, MotionSpec::samples(dof, t, q, qd, qdd))?, Samples))
    }
}

/// A recorded torque series as the input of ``Robot.simulate``: τ between
/// the recorded times follows cubic Hermite segments whose slopes are the
/// series' finite differences; outside the recorded span it holds the first
/// or last value. ``RecordedTorque(run.t, run.tau)`` replays the torques of a
/// ``Robot.prescribed`` run.
///
/// Args:
///     t: times, s; shape (K,), K ≥ 2, strictly increasing.
///     tau: torques and forces, N·m or N; shape (K, dof).
///
/// Raises:
///     DimensionError: an array's shape is wrong.
///     MotionError: the times do not increase, or a number is not finite.
#[pyclass(module = "scara", frozen)]
pub struct RecordedTorque {
    pub spec: TorqueSpec,
}

#[pymethods]
impl RecordedTorque {
    #[new]
    fn new(py: Python<'_>, t: &Bound<'_, PyAny>, tau: &Bound<'_, PyAny>) -> PyResult<Self> {
        let times = times(t, "t")?;
        let (tau, dof) = rows(tau, "tau", times.len(), None)?;
        Ok(RecordedTorque { spec: made(py, TorqueSpec::recorded(dof, times, tau))? })
    }

    /// Number of joints the series drives.
    #[getter]
    fn dof(&self) -> usize {
        self.spec.dof().unwrap_or(0)
    }

    fn __repr__(&self) -> String {
        let samples = self.spec.recorded_series().map_or(0, |(times, _)| times.len());
        format!("<scara.RecordedTorque: {samples} samples of {} joints>", self.dof())
    }
}

/// Computed-torque control as the input of ``Robot.simulate``: it tracks a
/// prescribed motion with τ = ID_model(q, q̇, q̈_d + Kd·(q̇_d − q̇) + Kp·(q_d − q)),
/// the inverse dynamics (friction and armature included) of the controller's
/// model.
///
/// Args:
///     motion: the motion to track (ConstantAcceleration, Waypoints or Samples).
///     kp: position gains, 1/s²; a float for every joint or shape (dof,); ≥ 0.
///     kd: velocity gains, 1/s; a float or shape (dof,); ≥ 0. Kp = ω², Kd = 2ω
///         makes each joint's error critically damped at ω rad/s when the
///         model is exact.
///     model: the controller's robot model; None for the simulated robot
///         itself. A model with other masses simulates a model mismatch.
///
/// Raises:
///     DimensionError: kp or kd is neither a float nor 1-D.
///     MotionError: a gain is negative or not finite.
#[pyclass(module = "scara", frozen)]
pub struct ComputedTorque {
    pub spec: TorqueSpec,
}

/// Gains given as a float or a 1-D array.
fn gains(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    match ob.extract::<f64>() {
        Ok(v) => Ok(vec![v]),
        Err(_) => Ok(array_arg(ob, name, &[None], "a float or (dof,)")?.0),
    }
}

#[pymethods]
impl ComputedTorque {
    #[new]
    #[pyo3(signature = (motion, kp, kd, model = None))]
    fn new(
        py: Python<'_>,
        motion: &Bound<'_, PyAny>,
        kp: &Bound<'_, PyAny>,
        kd: &Bound<'_, PyAny>,
        model: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let motion = motion_arg(motion, "motion")?;
        let (kp, kd) = (gains(kp, "kp")?, gains(kd, "kd")?);
        // Each set of gains alone first, so that an error names the argument at fault.
        for (name, alone) in [("kp", (&kp, &vec![0.0])), ("kd", (&vec![0.0], &kd))] {
            TorqueSpec::computed(motion.clone(), alone.0.clone(), alone.1.clone())
                .map_err(|e| prefixed(input_error(py, &e, &[]), py, name))?;
        }
        let mut spec = made(py, TorqueSpec::computed(motion, kp, kd))?;
        if let Some(m) = model.filter(|m| !m.is_none()) {
            let Ok(robot) = m.cast::<PyRobot>() else {
                let type_name = m.get_type().name().map(|n| n.to_string()).unwrap_or_default();
                let message = format!("model must be a scara.Robot or None, not {type_name}");
                return Err(pyo3::exceptions::PyTypeError::new_err(message));
            };
            spec = made(py, spec.with_model(robot.get().model().robot.clone()))?;
        }
        Ok(ComputedTorque { spec })
    }

    /// Number of joints the tracked motion drives.
    #[getter]
    fn dof(&self) -> usize {
        self.spec.dof().unwrap_or(0)
    }

    fn __repr__(&self) -> String {
        let model = if self.spec.model().is_some() { "its own model" } else { "the simulated robot as model" };
        format!("<scara.ComputedTorque tracking {} joints with {model}>", self.dof())
    }
}

/// The exception `err` about argument `name`: its message begins with the
/// name, and its `quantity` is the name.
fn prefixed(err: PyErr, py: Python<'_>, name: &str) -> PyErr {
    let value = err.value(py);
    let message = value.str().map(|s| s.to_string()).unwrap_or_default();
    let _ = value.setattr("args", (format!("{name}: {message}"),));
    let _ = value.setattr("quantity", name);
    err
}

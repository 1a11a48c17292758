//! Prescribed motions and torque inputs as Python objects: each holds its
//! own numbers (validated by the core when made) and lends the core's
//! borrowed view of them to a run.

use std::sync::Arc;

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::motion::{
    ConstantAcceleration as CoreConstant, Interpolation, Motion as CoreMotion, SampledMotion,
    Waypoints as CoreWaypoints,
};
use scara_core::Result as CoreResult;

use crate::errors::{dimension_error, input_error, motion_error};
use crate::robot::PyRobot;
use crate::states::array_arg;

/// The numbers of a prescribed motion, in row-major K × dof layout.
pub enum MotionData {
    Constant { q0: Vec<f64>, qd0: Vec<f64>, qdd: Vec<f64> },
    Waypoints { interpolation: Interpolation, dof: usize, times: Vec<f64>, q: Vec<f64>, qd: Vec<f64>, qdd: Vec<f64> },
    Sampled(SampledMotion),
}

impl MotionData {
    pub fn dof(&self) -> usize {
        match self {
            MotionData::Constant { q0, .. } => q0.len(),
            MotionData::Waypoints { dof, .. } => *dof,
            MotionData::Sampled(m) => m.dof(),
        }
    }

    /// Runs `f` with the core's motion over these numbers.
    pub fn with<R>(&self, f: impl FnOnce(&dyn CoreMotion) -> CoreResult<R>) -> CoreResult<R> {
        match self {
            MotionData::Constant { q0, qd0, qdd } => f(&CoreConstant::new(q0, qd0, qdd)?),
            MotionData::Waypoints { interpolation, dof, times, q, qd, qdd } => {
                f(&CoreWaypoints::new(*interpolation, *dof, times, q, qd, qdd)?)
            }
            MotionData::Sampled(m) => f(m),
        }
    }
}

/// The motion that argument `ob` (a ConstantAcceleration, Waypoints or Samples) holds.
pub fn motion_arg(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Arc<MotionData>> {
    if let Ok(m) = ob.cast::<Motion>() {
        return Ok(m.get().data.clone());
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

/// Times of a series: shape (K,) with K ≥ 2.
fn times(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let expected = "(K,) with K ≥ 2";
    let times = array_arg(ob, name, &[None], expected)?.0;
    if times.len() < 2 {
        return Err(dimension_error(ob.py(), name, expected, &[times.len()]));
    }
    Ok(times)
}

fn check(py: Python<'_>, made: CoreResult<()>) -> PyResult<()> {
    made.map_err(|e| input_error(py, &e, &[]))
}

/// q, q̇, q̈ of `data` at the time or times `t`, as a tuple of arrays of
/// shape (dof,) for one time or (K, dof) for K times.
fn sample<'py>(py: Python<'py>, data: &MotionData, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
    let dof = data.dof();
    let (ts, one) = match t.extract::<f64>() {
        Ok(t) => (vec![t], true),
        Err(_) => (array_arg(t, "t", &[None], "a float or (K,)")?.0, false),
    };
    if ts.iter().any(|t| !t.is_finite()) {
        return Err(motion_error(py, "t", "t is not a finite number".to_string()));
    }
    let k = ts.len();
    let (mut q, mut qd, mut qdd) = (vec![0.0; k * dof], vec![0.0; k * dof], vec![0.0; k * dof]);
    check(
        py,
        data.with(|m| {
            for (j, &t) in ts.iter().enumerate() {
                let at = j * dof..(j + 1) * dof;
                m.sample(t, &mut q[at.clone()], &mut qd[at.clone()], &mut qdd[at]);
            }
            Ok(())
        }),
    )?;
    let array = |v: Vec<f64>| -> PyResult<Bound<'py, PyAny>> {
        if one {
            Ok(v.into_pyarray(py).into_any())
        } else {
            let a = Array2::from_shape_vec((k, dof), v)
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
    data: Arc<MotionData>,
}

impl Motion {
    /// The initializer of subclass `T`'s object that holds `data`.
    fn init<T: pyo3::PyClass<BaseType = Motion>>(data: MotionData, motion: T) -> PyClassInitializer<T> {
        PyClassInitializer::from(Motion { data: Arc::new(data) }).add_subclass(motion)
    }
}

#[pymethods]
impl Motion {
    /// Number of joints the motion drives.
    #[getter]
    fn dof(&self) -> usize {
        self.data.dof()
    }

    /// q, q̇, q̈ at time ``t`` (s, a float or an array of K times): a tuple of
    /// three float64 arrays of shape (dof,) or (K, dof).
    fn sample<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        sample(py, &self.data, t)
    }

    fn __repr__(&self) -> String {
        let dof = self.data.dof();
        match &*self.data {
            MotionData::Constant { .. } => format!("<scara.ConstantAcceleration of {dof} joints>"),
            MotionData::Waypoints { interpolation, times, .. } => {
                let kind = if *interpolation == Interpolation::Cubic { "cubic" } else { "quintic" };
                format!("<scara.Waypoints: {} {kind} waypoints of {dof} joints>", times.len())
            }
            MotionData::Sampled(_) => format!("<scara.Samples of {dof} joints>"),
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
        check(py, CoreConstant::new(&q0, &qd0, &qdd).map(|_| ()))?;
        Ok(Motion::init(MotionData::Constant { q0, qd0, qdd }, ConstantAcceleration))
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
///     qd: velocities, rad/s or m/s; shape (K, dof).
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
    #[pyo3(signature = (times, q, qd, qdd = None, interpolation = "quintic"))]
    fn new(
        py: Python<'_>,
        times: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        qd: &Bound<'_, PyAny>,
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
        let k = times.len();
        let (q, dof) = rows(q, "q", k, None)?;
        let (qd, _) = rows(qd, "qd", k, Some(dof))?;
        let qdd = match (qdd.filter(|a| !a.is_none()), interpolation) {
            (Some(_), Interpolation::Cubic) => {
                let message = "qdd is given, but a cubic meets positions and velocities only: \
                               leave qdd out or use interpolation=\"quintic\""
                    .to_string();
                return Err(motion_error(py, "qdd", message));
            }
            (Some(a), Interpolation::Quintic) => rows(a, "qdd", k, Some(dof))?.0,
            (None, Interpolation::Quintic) => vec![0.0; k * dof],
            (None, Interpolation::Cubic) => Vec::new(),
        };
        check(py, CoreWaypoints::new(interpolation, dof, &times, &q, &qd, &qdd).map(|_| ()))?;
        Ok(Motion::init(MotionData::Waypoints { interpolation, dof, times, q, qd, qdd }, Waypoints))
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
        let k = t.len();
        let (q, dof) = rows(q, "q", k, None)?;
        let optional = |a: Option<&Bound<'_, PyAny>>, name| -> PyResult<Option<Vec<f64>>> {
            a.filter(|a| !a.is_none()).map(|a| rows(a, name, k, Some(dof)).map(|r| r.0)).transpose()
        };
        let (qd, qdd) = (optional(qd, "qd")?, optional(qdd, "qdd")?);
        let motion = SampledMotion::new(dof, t, q, qd, qdd).map_err(|e| input_error(py, &e, &[]))?;
        Ok(Motion::init(MotionData::Sampled(motion), Samples))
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
    pub times: Vec<f64>,
    pub tau: Vec<f64>,
    pub dof: usize,
}

#[pymethods]
impl RecordedTorque {
    #[new]
    fn new(py: Python<'_>, t: &Bound<'_, PyAny>, tau: &Bound<'_, PyAny>) -> PyResult<Self> {
        let times = times(t, "t")?;
        let (tau, dof) = rows(tau, "tau", times.len(), None)?;
        check(py, scara_core::simulate::RecordedTorque::new(dof, &times, &tau).map(|_| ()))?;
        if tau.iter().any(|v| !v.is_finite()) {
            return Err(motion_error(py, "tau", "tau is not a finite number".to_string()));
        }
        Ok(RecordedTorque { times, tau, dof })
    }

    /// Number of joints the series drives.
    #[getter]
    fn dof(&self) -> usize {
        self.dof
    }

    fn __repr__(&self) -> String {
        format!("<scara.RecordedTorque: {} samples of {} joints>", self.times.len(), self.dof)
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
    pub motion: Arc<MotionData>,
    pub kp: Vec<f64>,
    pub kd: Vec<f64>,
    pub model: Option<Py<PyAny>>,
}

fn gains(py: Python<'_>, ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let values = match ob.extract::<f64>() {
        Ok(v) => vec![v],
        Err(_) => array_arg(ob, name, &[None], "a float or (dof,)")?.0,
    };
    if values.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
        return Err(motion_error(py, name, format!("{name} must be finite and zero or positive, got {values:?}")));
    }
    Ok(values)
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
        let (kp, kd) = (gains(py, kp, "kp")?, gains(py, kd, "kd")?);
        let model = match model.filter(|m| !m.is_none()) {
            Some(m) if m.cast::<PyRobot>().is_ok() => Some(m.clone().unbind()),
            Some(m) => {
                let type_name = m.get_type().name().map(|n| n.to_string()).unwrap_or_default();
                let message = format!("model must be a scara.Robot or None, not {type_name}");
                return Err(pyo3::exceptions::PyTypeError::new_err(message));
            }
            None => None,
        };
        Ok(ComputedTorque { motion, kp, kd, model })
    }

    /// Number of joints the tracked motion drives.
    #[getter]
    fn dof(&self) -> usize {
        self.motion.dof()
    }

    fn __repr__(&self) -> String {
        let model = if self.model.is_some() { "its own model" } else { "the simulated robot as model" };
        format!("<scara.ComputedTorque tracking {} joints with {model}>", self.motion.dof())
    }
}

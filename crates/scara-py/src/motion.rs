//! Prescribed motions as Python objects: thin wrappers over scara-io's one
//! description of a motion, `MotionSpec` (checked when made), which the CLI
//! uses too.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::motion::Interpolation;
use scara_io::MotionSpec;

use crate::errors::{internal_error, made, motion_error};
use crate::limits::{self, SignalClock};
use crate::states::{array_arg, JointSeries};
use crate::values::a_type;

/// The motion that argument `ob` (a ConstantAcceleration, Waypoints or Samples) holds.
pub fn motion_arg(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Arc<MotionSpec>> {
    if let Ok(m) = ob.cast::<Motion>() {
        return Ok(m.get().spec.clone());
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "{name} must be a scara.ConstantAcceleration, scara.Waypoints, scara.Samples or scara.CartesianPath, not {}",
        a_type(ob)
    )))
}

/// A joint vector of any length (the motion fixes dof), finite.
fn vector(ob: &Bound<'_, PyAny>, name: &str, len: Option<usize>) -> PyResult<Vec<f64>> {
    let expected = len.map_or("(dof,)".to_string(), |n| format!("({n},) like q0"));
    Ok(array_arg(ob, name, &[len], &expected)?.0)
}

/// q, q̇, q̈ of `motion` at the time or times `t`, as a tuple of arrays of
/// shape (dof,) for one time or (K, dof) for K times.
fn sample<'py>(py: Python<'py>, motion: &MotionSpec, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
    sample_with(py, motion.dof(), t, |ts, q, qd, qdd| motion.sample_rows_into(ts, q, qd, qdd))
}

/// Times sampled between two looks for Ctrl-C.
const SAMPLE_BLOCK: usize = 1 << 14;

/// q, q̇, q̈ of `dof` joints at the time or times `t`, as [`sample`] gives
/// them, from `rows`, which samples a block of times into its rows (without
/// the GIL, looking for Ctrl-C between blocks). The result's size is checked
/// before the times are copied, and its memory asked for fallibly: a
/// `MemoryError` where it cannot be had (a process memory limit).
pub fn sample_with<'py>(
    py: Python<'py>,
    dof: usize,
    t: &Bound<'py, PyAny>,
    rows: impl Fn(&[f64], &mut [f64], &mut [f64], &mut [f64]) -> scara_core::Result<()> + Send + Sync,
) -> PyResult<Bound<'py, PyTuple>> {
    let what = |k: usize| move || format!("the samples of {k} times of {dof} joints");
    // The samples' size from the times' shape, before the times are copied.
    if let Ok(times) = t.cast::<numpy::PyUntypedArray>() {
        let k = numpy::PyUntypedArrayMethods::len(times);
        limits::values(py, what(k), &[k, dof.max(1), 3])?;
    }
    let (ts, one) = match t.extract::<f64>() {
        Ok(t) => (vec![t], true),
        Err(_) => (array_arg(t, "t", &[None], "a float or (K,)")?.0, false),
    };
    let k = ts.len();
    limits::values(py, what(k), &[k, dof.max(1), 3])?;
    let zeros = || -> PyResult<Vec<f64>> {
        let mut values = limits::vec_with_capacity(py, what(k), k * dof)?;
        values.resize(k * dof, 0.0);
        Ok(values)
    };
    let (mut q, mut qd, mut qdd) = (zeros()?, zeros()?, zeros()?);
    let sampled = py.detach(|| {
        catch_unwind(AssertUnwindSafe(|| {
            let mut clock = SignalClock::new();
            for (b, times) in ts.chunks(SAMPLE_BLOCK).enumerate() {
                clock.check().map_err(Err)?;
                let first = b * SAMPLE_BLOCK;
                let at = first * dof..(first + times.len()) * dof;
                rows(times, &mut q[at.clone()], &mut qd[at.clone()], &mut qdd[at]).map_err(Ok)?;
            }
            Ok::<(), Result<scara_core::Error, PyErr>>(())
        }))
    });
    match sampled.map_err(|payload| internal_error(py, payload))? {
        Ok(()) => {}
        Err(Ok(err)) => made(py, Err::<(), _>(err))?,
        Err(Err(interrupted)) => return Err(interrupted),
    }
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

    /// The motion it holds.
    pub(crate) fn spec(&self) -> &MotionSpec {
        &self.spec
    }

    /// The initializer of subclass `T`'s object that holds `spec`.
    pub(crate) fn init<T: pyo3::PyClass<BaseType = Motion>>(spec: MotionSpec, motion: T) -> PyClassInitializer<T> {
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

    /// Pickling (and copying): the class and the numbers the motion was made from.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let spec = &slf.get().spec;
        let dof = spec.dof();
        let vector = |v: &[f64]| v.to_vec().into_pyarray(py).into_any();
        // One row per time, so that a motion of no joints keeps its times' count.
        let count = spec.times().map_or(0, <[f64]>::len);
        let rows = |v: &[f64]| -> PyResult<Bound<'py, PyAny>> {
            let a = Array2::from_shape_vec((count, dof), v.to_vec())
                .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
            Ok(a.into_pyarray(py).into_any())
        };
        let none = || py.None().into_bound(py);
        let args = match spec.numbers() {
            scara_io::MotionNumbers::ConstantAcceleration { q0, qd0, qdd } => {
                PyTuple::new(py, [vector(q0), vector(qd0), vector(qdd)])?
            }
            scara_io::MotionNumbers::Waypoints { interpolation, times, q, qd, qdd } => {
                let (qdd, name) = match interpolation {
                    Interpolation::Cubic => (none(), "cubic"),
                    Interpolation::Quintic => (rows(qdd)?, "quintic"),
                };
                let name = name.into_pyobject(py)?.into_any();
                PyTuple::new(py, [vector(times), rows(q)?, rows(qd)?, qdd, name])?
            }
            scara_io::MotionNumbers::Samples { times, q, qd, qdd } => {
                let qd = qd.map(rows).transpose()?.unwrap_or_else(none);
                let qdd = qdd.map(rows).transpose()?.unwrap_or_else(none);
                PyTuple::new(py, [vector(times), rows(q)?, qd, qdd])?
            }
        };
        Ok((slf.get_type().into_any(), args))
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
                let message = format!("interpolation is {}, expected \"quintic\" or \"cubic\"", scara_io::quote(other));
                return Err(motion_error(py, "interpolation", message));
            }
        };
        let JointSeries { times, dof, q, qd, qdd } = JointSeries::new(times, "times", q, qd, qdd)?;
        if qdd.is_some() && interpolation == Interpolation::Cubic {
            let message = "qdd is given, but a cubic meets positions and velocities only: \
                           leave qdd out or use interpolation=\"quintic\""
                .to_string();
            return Err(motion_error(py, "qdd", message));
        }
        let spec = made(py, MotionSpec::waypoints(interpolation, dof, times, q, qd, qdd).map_err(Into::into))?;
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
        let JointSeries { times, dof, q, qd, qdd } = JointSeries::new(t, "t", q, qd, qdd)?;
        Ok(Motion::init(made(py, MotionSpec::samples(dof, times, q, qd, qdd).map_err(Into::into))?, Samples))
    }
}

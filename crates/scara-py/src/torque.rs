//! Torque inputs of `Robot.simulate` as Python objects: thin wrappers over
//! scara-run's one description of a torque input, `TorqueSpec` (checked when
//! made), which the CLI uses too.

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_io::{AnyRobot, LoadedRobot, MotionSpec, SourceFormat};
use scara_run::TorqueSpec;

use crate::errors::{input_error, joint_count_error, made};
use crate::motion::{motion_arg, Motion};
use crate::robot::PyRobot;
use crate::states::{array_arg, rows, times};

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

    /// Pickling (and copying): the times and torques.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let spec = &slf.get().spec;
        let (times, tau) = spec.recorded_series().unwrap_or((&[], &[]));
        let dof = spec.dof().unwrap_or(0).max(1);
        let tau = Array2::from_shape_vec((tau.len() / dof, dof), tau.to_vec())
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        let args = PyTuple::new(py, [times.to_vec().into_pyarray(py).into_any(), tau.into_pyarray(py).into_any()])?;
        Ok((slf.get_type().into_any(), args))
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
                let message = format!("model must be a scara.Robot or None, not {}", crate::values::a_type(m));
                return Err(pyo3::exceptions::PyTypeError::new_err(message));
            };
            let model = robot.get().model();
            let (found, dof) = (model.robot.dof(), spec.dof().unwrap_or(0));
            if found != dof {
                // The core's sentence, with the DimensionError's quantity and sizes.
                let message = scara_core::Error::ModelJoints { model: found, joints: dof }.to_string();
                return Err(joint_count_error(py, "model", message, dof, found));
            }
            spec = made(py, spec.with_model(model.robot.clone()))?;
        }
        Ok(ComputedTorque { spec })
    }

    /// Number of joints the tracked motion drives.
    #[getter]
    fn dof(&self) -> usize {
        self.spec.dof().unwrap_or(0)
    }

    /// Pickling (and copying): the motion, the gains and the model.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let spec = &slf.get().spec;
        let motion = match spec.tracked_motion() {
            Some(m) => Motion::object(py, MotionSpec::clone(m))?.into_bound(py),
            None => py.None().into_bound(py),
        };
        let (kp, kd) = spec.gains().unwrap_or((&[], &[]));
        let model = match spec.model() {
            Some(robot) => {
                let names = (1..=robot.dof()).map(|i| format!("j{i}")).collect();
                let loaded = LoadedRobot::new(AnyRobot::clone(robot), "model".to_string(), names, SourceFormat::Toml);
                Py::new(py, PyRobot::new(loaded))?.into_bound(py).into_any()
            }
            None => py.None().into_bound(py),
        };
        let gains = |g: &[f64]| g.to_vec().into_pyarray(py).into_any();
        let args = PyTuple::new(py, [motion, gains(kp), gains(kd), model])?;
        Ok((slf.get_type().into_any(), args))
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

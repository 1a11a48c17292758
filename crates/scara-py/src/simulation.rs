//! Motion over time from Python: inverse dynamics along a prescribed motion
//! and forward integration under a torque input, each run in Rust with the
//! GIL released, its samples returned as NumPy arrays.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use numpy::ndarray::{Array1, Array2};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use scara_core::simulate::{
    forward, prescribed as core_prescribed, ComputedTorque as CoreComputed, ConstantTorque, ForwardStats, Integrator,
    RecordedTorque as CoreRecorded, TimeGrid, TorqueInput, ZeroTorque,
};
use scara_core::{Error as CoreError, Quantity, Result as CoreResult};
use scara_io::CAPACITY;

use crate::batch::with_scratch;
use crate::errors::{dimension_error, input_error, internal_error, motion_error};
use crate::motion::{motion_arg, ComputedTorque, MotionData, RecordedTorque};
use crate::states::array_arg;
use crate::{friction_switch, joint_types, Model, PyRobot};

/// The most joint values one array of a run may hold (8 bytes each).
/// `TimeGrid` bounds the samples of a run; this bounds samples × dof, which
/// it cannot see, so that a many-jointed robot cannot ask for more memory
/// than a machine has (an allocation that fails aborts the interpreter).
const MAX_VALUES: usize = TimeGrid::MAX_SAMPLES;

/// Samples of joint vectors, one row per time.
struct Series {
    dof: usize,
    values: Vec<f64>,
}

impl Series {
    fn new(dof: usize, samples: usize) -> Self {
        Series { dof, values: Vec::with_capacity(samples * dof) }
    }

    fn push(&mut self, row: &[f64]) {
        self.values.extend_from_slice(row);
    }

    fn into_array(self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let rows = self.values.len() / self.dof.max(1);
        let array = Array2::from_shape_vec((rows, self.dof), self.values)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("internal error in scara: {e}")))?;
        Ok(array.into_pyarray(py).into_any().unbind())
    }
}

fn times_array(py: Python<'_>, t: Vec<f64>) -> Py<PyAny> {
    Array1::from_vec(t).into_pyarray(py).into_any().unbind()
}

/// The time grid of a run, checked by `TimeGrid::new`, its errors worded
/// after the arguments `duration` and `dt`.
fn grid(py: Python<'_>, duration: f64, dt: f64, dof: usize) -> PyResult<TimeGrid> {
    let grid = TimeGrid::new(duration, dt).map_err(|err| match err {
        CoreError::NotPositive { quantity: Quantity::Step, .. } => {
            motion_error(py, "dt", format!("dt is {dt} s, but must be positive and finite"))
        }
        CoreError::NotPositive { .. } => {
            motion_error(py, "duration", format!("duration is {duration} s, but must be zero or positive and finite"))
        }
        CoreError::TooManySamples { samples, limit } => motion_error(
            py,
            "dt",
            format!(
                "duration / dt = {duration} / {dt} asks for {samples} samples, more than the {limit} a run may make: \
                 use a larger dt or a shorter duration"
            ),
        ),
        other => input_error(py, &other, &[]),
    })?;
    let samples = grid.samples();
    if samples.saturating_mul(dof) > MAX_VALUES {
        let message = format!(
            "duration / dt = {duration} / {dt} asks for {samples} samples of {dof} joints, more than the \
             {MAX_VALUES} joint values scara returns in one array: use a larger dt or a shorter duration"
        );
        return Err(motion_error(py, "dt", message));
    }
    Ok(grid)
}

/// Runs `run` without the GIL, a panic caught; a core error becomes the
/// exception of a run's input.
fn detached<T: Send>(py: Python<'_>, model: &Model, run: impl FnOnce() -> CoreResult<T> + Send) -> PyResult<T> {
    match py.detach(|| catch_unwind(AssertUnwindSafe(run))) {
        Ok(Ok(value)) => Ok(value),
        Ok(Err(err)) => Err(input_error(py, &err, &model.joint_names)),
        Err(payload) => Err(internal_error(py, payload)),
    }
}

/// The samples of ``Robot.prescribed``: a prescribed motion and the joint
/// torques and forces that drive it, one row per time.
///
/// Attributes:
///     t: times, s; float64 of shape (K,).
///     q, qd, qdd: the motion, rad (m), rad/s (m/s), rad/s² (m/s²); (K, dof).
///     tau: τ by Recursive Newton-Euler, N·m or N; (K, dof).
///     tau_lagrange: τ by Euler-Lagrange (Uicker's form), (K, dof).
///     tau_closed_form: τ by the SCARA closed form, (K, dof), for robots of
///         the seed SCARA's shape; None for any other robot.
///     joint_names, joint_types: of the robot, in the order of the columns.
#[pyclass(module = "scara", frozen)]
pub struct PrescribedResult {
    /// Times, s, shape (K,).
    #[pyo3(get)]
    t: Py<PyAny>,
    /// Positions, rad or m, shape (K, dof).
    #[pyo3(get)]
    q: Py<PyAny>,
    /// Velocities, rad/s or m/s, shape (K, dof).
    #[pyo3(get)]
    qd: Py<PyAny>,
    /// Accelerations, rad/s² or m/s², shape (K, dof).
    #[pyo3(get)]
    qdd: Py<PyAny>,
    /// τ by Recursive Newton-Euler, N·m or N, shape (K, dof).
    #[pyo3(get)]
    tau: Py<PyAny>,
    /// τ by Euler-Lagrange, N·m or N, shape (K, dof).
    #[pyo3(get)]
    tau_lagrange: Py<PyAny>,
    /// τ by the SCARA closed form, shape (K, dof); None where it does not apply.
    #[pyo3(get)]
    tau_closed_form: Py<PyAny>,
    /// The robot's joint names, in the order of the columns.
    #[pyo3(get)]
    joint_names: Vec<String>,
    /// Each joint's type, ``"revolute"`` or ``"prismatic"``.
    #[pyo3(get)]
    joint_types: Vec<&'static str>,
}

#[pymethods]
impl PrescribedResult {
    fn __repr__(&self, py: Python<'_>) -> String {
        let k = self.t.bind(py).len().unwrap_or(0);
        format!("<scara.PrescribedResult: {k} samples of {} joints>", self.joint_names.len())
    }
}

/// The samples of ``Robot.simulate``: the motion that a torque input gives,
/// one row per output time.
///
/// Attributes:
///     t: output times, s; float64 of shape (K,).
///     q, qd: the state reached, rad (m) and rad/s (m/s); (K, dof).
///     qdd: the accelerations the applied torque gives there, rad/s² (m/s²); (K, dof).
///     tau: the torques and forces applied, N·m or N; (K, dof).
///     steps, rejected, evaluations: integrator steps taken, steps rejected
///         (adaptive only) and evaluations of forward dynamics.
///     joint_names, joint_types: of the robot, in the order of the columns.
#[pyclass(module = "scara", frozen)]
pub struct SimulationResult {
    /// Output times, s, shape (K,).
    #[pyo3(get)]
    t: Py<PyAny>,
    /// Positions, rad or m, shape (K, dof).
    #[pyo3(get)]
    q: Py<PyAny>,
    /// Velocities, rad/s or m/s, shape (K, dof).
    #[pyo3(get)]
    qd: Py<PyAny>,
    /// Accelerations, rad/s² or m/s², shape (K, dof).
    #[pyo3(get)]
    qdd: Py<PyAny>,
    /// Applied torques and forces, N·m or N, shape (K, dof).
    #[pyo3(get)]
    tau: Py<PyAny>,
    /// Integrator steps taken (accepted, for the adaptive one).
    #[pyo3(get)]
    steps: usize,
    /// Steps rejected by the adaptive integrator.
    #[pyo3(get)]
    rejected: usize,
    /// Evaluations of forward dynamics.
    #[pyo3(get)]
    evaluations: usize,
    /// The robot's joint names, in the order of the columns.
    #[pyo3(get)]
    joint_names: Vec<String>,
    /// Each joint's type, ``"revolute"`` or ``"prismatic"``.
    #[pyo3(get)]
    joint_types: Vec<&'static str>,
}

#[pymethods]
impl SimulationResult {
    fn __repr__(&self, py: Python<'_>) -> String {
        let k = self.t.bind(py).len().unwrap_or(0);
        format!("<scara.SimulationResult: {k} samples of {} joints, {} steps>", self.joint_names.len(), self.steps)
    }
}

fn check_motion_dof(py: Python<'_>, motion: &MotionData, dof: usize, what: &str) -> PyResult<()> {
    if motion.dof() != dof {
        let message = format!("{what} drives {} joints, but the robot has {dof}", motion.dof());
        let err = dimension_error(py, what, &format!("{dof} joints"), &[motion.dof()]);
        let value = err.value(py);
        let _ = value.setattr("args", (message,));
        return Err(err);
    }
    Ok(())
}

/// ``Robot.prescribed``: see its docstring in lib.rs.
pub fn prescribed(
    py: Python<'_>,
    model: Arc<Model>,
    motion: &Bound<'_, PyAny>,
    duration: f64,
    dt: f64,
    friction: bool,
) -> PyResult<PrescribedResult> {
    let motion = motion_arg(motion, "motion")?;
    let dof = model.robot.dof();
    check_motion_dof(py, &motion, dof, "motion")?;
    let grid = grid(py, duration, dt, dof)?;
    let samples = grid.samples();
    let friction = friction_switch(friction);
    let robot = &model.robot;
    let (t, series, closed_form) = detached(py, &model, || {
        let mut t = Vec::with_capacity(samples);
        let mut series: [Series; 6] = std::array::from_fn(|_| Series::new(dof, samples));
        let mut closed_form = true;
        with_scratch(|s| {
            motion.with(|m| {
                core_prescribed(robot, &mut s.ws, &m, grid, friction, |sample| {
                    t.push(sample.t);
                    let [q, qd, qdd, rnea, lagrange, closed] = &mut series;
                    q.push(sample.q);
                    qd.push(sample.qd);
                    qdd.push(sample.qdd);
                    rnea.push(sample.rnea);
                    lagrange.push(sample.lagrange);
                    match sample.closed_form {
                        Some(tau) => closed.push(tau),
                        None => closed_form = false,
                    }
                    Ok(())
                })
            })
        })?;
        Ok((t, series, closed_form))
    })?;
    let [q, qd, qdd, rnea, lagrange, closed] = series;
    Ok(PrescribedResult {
        t: times_array(py, t),
        q: q.into_array(py)?,
        qd: qd.into_array(py)?,
        qdd: qdd.into_array(py)?,
        tau: rnea.into_array(py)?,
        tau_lagrange: lagrange.into_array(py)?,
        tau_closed_form: if closed_form { closed.into_array(py)? } else { py.None() },
        joint_names: model.joint_names.clone(),
        joint_types: joint_types(robot),
    })
}

/// The torque input of a simulation, with the numbers it borrows.
enum Torque {
    Zero,
    Constant(Vec<f64>),
    Recorded { times: Vec<f64>, tau: Vec<f64> },
    Computed { model: Option<Arc<Model>>, motion: Arc<MotionData>, kp: Vec<f64>, kd: Vec<f64> },
}

/// Gains given as one float for every joint, or one per joint.
fn per_joint(py: Python<'_>, gains: &[f64], dof: usize, name: &str) -> PyResult<Vec<f64>> {
    match gains.len() {
        1 => Ok(vec![gains[0]; dof]),
        n if n == dof => Ok(gains.to_vec()),
        n => Err(dimension_error(py, name, &format!("a float or ({dof},)"), &[n])),
    }
}

fn torque_arg(py: Python<'_>, torque: Option<&Bound<'_, PyAny>>, dof: usize) -> PyResult<Torque> {
    let Some(torque) = torque.filter(|t| !t.is_none()) else { return Ok(Torque::Zero) };
    if let Ok(recorded) = torque.cast::<RecordedTorque>() {
        let recorded = recorded.get();
        if recorded.dof != dof {
            return Err(dimension_error(py, "torque", &format!("(K, {dof})"), &[recorded.times.len(), recorded.dof]));
        }
        return Ok(Torque::Recorded { times: recorded.times.clone(), tau: recorded.tau.clone() });
    }
    if let Ok(computed) = torque.cast::<ComputedTorque>() {
        let computed = computed.get();
        check_motion_dof(py, &computed.motion, dof, "torque.motion")?;
        let model = match &computed.model {
            Some(robot) => {
                let model = robot.bind(py).cast::<PyRobot>()?.get().model();
                if model.robot.dof() != dof {
                    let expected = format!("a model of {dof} joints");
                    return Err(dimension_error(py, "torque.model", &expected, &[model.robot.dof()]));
                }
                Some(model)
            }
            None => None,
        };
        let (kp, kd) = (per_joint(py, &computed.kp, dof, "kp")?, per_joint(py, &computed.kd, dof, "kd")?);
        return Ok(Torque::Computed { model, motion: computed.motion.clone(), kp, kd });
    }
    let expected = format!("({dof},), a RecordedTorque, a ComputedTorque or None");
    let (tau, _) = array_arg(torque, "torque", &[Some(dof)], &expected)?;
    if tau.iter().any(|v| !v.is_finite()) {
        return Err(motion_error(py, "torque", "torque is not a finite number".to_string()));
    }
    Ok(Torque::Constant(tau))
}

fn integrator_arg(py: Python<'_>, name: &str, rtol: f64, atol: f64) -> PyResult<Integrator> {
    match name {
        "rk4" => Ok(Integrator::Rk4),
        "euler" => Ok(Integrator::SemiImplicitEuler),
        "dopri" => {
            for (value, what) in [(rtol, "rtol"), (atol, "atol")] {
                if !(value.is_finite() && value > 0.0) {
                    return Err(motion_error(py, what, format!("{what} is {value}, but must be positive")));
                }
            }
            Ok(Integrator::DormandPrince { rtol, atol })
        }
        other => Err(motion_error(
            py,
            "integrator",
            format!("integrator is {other:?}, expected \"rk4\", \"euler\" (semi-implicit) or \"dopri\" (Dormand-Prince 5(4))"),
        )),
    }
}

fn joint_vector(py: Python<'_>, ob: &Bound<'_, PyAny>, name: &str, dof: usize) -> PyResult<Vec<f64>> {
    let (values, _) = array_arg(ob, name, &[Some(dof)], &format!("({dof},)"))?;
    if values.iter().any(|v| !v.is_finite()) {
        return Err(motion_error(py, name, format!("{name} is not a finite number")));
    }
    Ok(values)
}

/// ``Robot.simulate``: see its docstring in lib.rs.
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    py: Python<'_>,
    model: Arc<Model>,
    q0: &Bound<'_, PyAny>,
    qd0: &Bound<'_, PyAny>,
    duration: f64,
    dt: f64,
    torque: Option<&Bound<'_, PyAny>>,
    integrator: &str,
    rtol: f64,
    atol: f64,
    friction: bool,
) -> PyResult<SimulationResult> {
    let dof = model.robot.dof();
    let (q0, qd0) = (joint_vector(py, q0, "q0", dof)?, joint_vector(py, qd0, "qd0", dof)?);
    let grid = grid(py, duration, dt, dof)?;
    let samples = grid.samples();
    let integrator = integrator_arg(py, integrator, rtol, atol)?;
    let torque = torque_arg(py, torque, dof)?;
    let friction = friction_switch(friction);
    let robot = &model.robot;
    let (t, series, stats) = detached(py, &model, || {
        let mut t = Vec::with_capacity(samples);
        let mut series: [Series; 4] = std::array::from_fn(|_| Series::new(dof, samples));
        let stats = with_scratch(|s| {
            let mut run = |input: &mut dyn TorqueInput<CAPACITY>| {
                forward(robot, &mut s.ws, &mut Dyn(input), &q0, &qd0, grid, integrator, friction, |sample| {
                    t.push(sample.t);
                    let [q, qd, qdd, tau] = &mut series;
                    q.push(sample.q);
                    qd.push(sample.qd);
                    qdd.push(sample.qdd);
                    tau.push(sample.tau);
                    Ok(())
                })
            };
            match &torque {
                Torque::Zero => run(&mut ZeroTorque),
                Torque::Constant(tau) => run(&mut ConstantTorque(tau)),
                Torque::Recorded { times, tau } => run(&mut CoreRecorded::new(dof, times, tau)?),
                Torque::Computed { model: controller, motion, kp, kd } => {
                    let controller = controller.as_ref().map_or(robot, |m| &m.robot);
                    motion.with(|m| run(&mut CoreComputed { model: controller, motion: m, kp, kd }))
                }
            }
        })?;
        Ok((t, series, stats))
    })?;
    let ForwardStats { steps, rejected, evaluations } = stats;
    let [q, qd, qdd, tau] = series;
    Ok(SimulationResult {
        t: times_array(py, t),
        q: q.into_array(py)?,
        qd: qd.into_array(py)?,
        qdd: qdd.into_array(py)?,
        tau: tau.into_array(py)?,
        steps,
        rejected,
        evaluations,
        joint_names: model.joint_names.clone(),
        joint_types: joint_types(robot),
    })
}

/// A torque input behind a trait object, so that one monomorphic run of the
/// integrator serves every kind of input.
struct Dyn<'a>(&'a mut dyn TorqueInput<CAPACITY>);

impl TorqueInput<CAPACITY> for Dyn<'_> {
    fn torque(
        &mut self,
        ws: &mut scara_core::Workspace<CAPACITY>,
        t: f64,
        q: &[f64],
        qd: &[f64],
        tau: &mut [f64],
    ) -> CoreResult<()> {
        self.0.torque(ws, t, q, qd, tau)
    }
}

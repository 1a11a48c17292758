//! The results of a run over time, as Python objects of NumPy arrays: the
//! samples every run gives (`Trajectory`) and what each kind of run adds.

use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use scara_core::{JointType, Limits, Quantity};
use scara_io::LoadedRobot;
use scara_run::{JointSummary, RunSummary};

use crate::model::joint_types;
use crate::pickle::not_pickled;

/// Samples of joint vectors, one row per time, gathered during a run.
pub struct Series {
    dof: usize,
    values: Vec<f64>,
}

impl Series {
    pub fn new(dof: usize, samples: usize) -> Self {
        Series { dof, values: Vec::with_capacity(samples * dof) }
    }

    pub fn push(&mut self, row: &[f64]) {
        self.values.extend_from_slice(row);
    }

    /// The rows as a float64 array of shape (K, dof).
    pub fn into_array(self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let rows = self.values.len() / self.dof.max(1);
        let array = Array2::from_shape_vec((rows, self.dof), self.values)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("internal error in scara: {e}")))?;
        Ok(array.into_pyarray(py).into_any().unbind())
    }
}

/// The samples of a run over time, one row per time: the motion and the
/// torques and forces that go with it. The base class of
/// ``PrescribedResult`` and ``SimulationResult``.
///
/// Attributes:
///     t: times, s; float64 of shape (K,).
///     q, qd, qdd: the motion, rad (m), rad/s (m/s), rad/s² (m/s²); (K, dof).
///     tau: the joint torques and forces, N·m or N; (K, dof).
///     joint_names, joint_types: of the robot, in the order of the columns.
///     robot_name: the robot's name; motion: what the run was, in words
///         (the titles of ``scara.plot``).
#[pyclass(module = "scara", frozen, subclass)]
pub struct Trajectory {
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
    /// Joint torques and forces, N·m or N, shape (K, dof).
    #[pyo3(get)]
    tau: Py<PyAny>,
    /// The robot's joint names, in the order of the columns.
    #[pyo3(get)]
    joint_names: Vec<String>,
    /// Each joint's type, ``"revolute"`` or ``"prismatic"``.
    #[pyo3(get)]
    joint_types: Vec<&'static str>,
    /// The robot's name.
    #[pyo3(get)]
    robot_name: String,
    /// What the run was: the motion and how it was made, in words.
    #[pyo3(get)]
    motion: String,
    /// Each joint's effort and velocity limits, for ``summary()``.
    limits: Vec<Limits>,
}

impl Trajectory {
    /// The samples `t` and `[q, qd, qdd, tau]` of a run of `robot`, the run described by `motion`.
    pub fn new(
        py: Python<'_>,
        t: Vec<f64>,
        [q, qd, qdd, tau]: [Series; 4],
        robot: &LoadedRobot,
        motion: String,
    ) -> PyResult<Self> {
        Ok(Trajectory {
            t: Array1::from_vec(t).into_pyarray(py).into_any().unbind(),
            q: q.into_array(py)?,
            qd: qd.into_array(py)?,
            qdd: qdd.into_array(py)?,
            tau: tau.into_array(py)?,
            joint_names: robot.joint_names.clone(),
            joint_types: joint_types(robot),
            robot_name: robot.name.clone(),
            motion,
            limits: robot.robot.joints().iter().map(|j| j.limits).collect(),
        })
    }

    /// "robot, motion: K samples of dof joints", for a result's repr.
    fn described(&self, py: Python<'_>) -> String {
        let k = self.t.bind(py).len().unwrap_or(0);
        format!("{}, {}: {k} samples of {} joints", self.robot_name, self.motion, self.joint_names.len())
    }
}

/// The samples of ``Robot.prescribed``: a prescribed motion and the joint
/// torques and forces that drive it, one row per time (the attributes of
/// ``Trajectory``, ``tau`` by Recursive Newton-Euler, and):
///
/// Attributes:
///     tau_lagrange: τ by Euler-Lagrange (Uicker's form), (K, dof); None
///         unless the run was made with ``methods="all"``.
///     tau_closed_form: τ by the SCARA closed form, (K, dof), for robots of
///         the seed SCARA's shape run with ``methods="all"``; None otherwise.
#[pyclass(module = "scara", frozen, extends = Trajectory)]
pub struct PrescribedResult {
    /// τ by Euler-Lagrange, N·m or N, shape (K, dof); None where not computed.
    #[pyo3(get)]
    tau_lagrange: Py<PyAny>,
    /// τ by the SCARA closed form, shape (K, dof); None where it does not apply.
    #[pyo3(get)]
    tau_closed_form: Py<PyAny>,
}

impl PrescribedResult {
    /// The result of samples `run`, with τ by Lagrange and by the closed form
    /// (None where not computed or where it does not apply).
    pub fn new(
        py: Python<'_>,
        run: Trajectory,
        lagrange: Option<Series>,
        closed_form: Option<Series>,
    ) -> PyResult<Py<PrescribedResult>> {
        let array = |series: Option<Series>| match series {
            Some(series) => series.into_array(py),
            None => Ok(py.None()),
        };
        let result = PrescribedResult { tau_lagrange: array(lagrange)?, tau_closed_form: array(closed_form)? };
        Py::new(py, PyClassInitializer::from(run).add_subclass(result))
    }
}

/// The Python objects of a trajectory's samples, for pickling: t, q, qd,
/// qdd, tau, joint_names, joint_types, robot_name, motion, and each joint's
/// (effort, velocity) limits.
type TrajectoryState = (
    Py<PyAny>,
    Py<PyAny>,
    Py<PyAny>,
    Py<PyAny>,
    Py<PyAny>,
    Vec<String>,
    Vec<String>,
    String,
    String,
    Vec<(Option<f64>, Option<f64>)>,
);

impl Trajectory {
    fn pickled(&self, py: Python<'_>) -> TrajectoryState {
        (
            self.t.clone_ref(py),
            self.q.clone_ref(py),
            self.qd.clone_ref(py),
            self.qdd.clone_ref(py),
            self.tau.clone_ref(py),
            self.joint_names.clone(),
            self.joint_types.iter().map(|t| t.to_string()).collect(),
            self.robot_name.clone(),
            self.motion.clone(),
            self.limits.iter().map(|l| (l.effort, l.velocity)).collect(),
        )
    }

    fn unpickled(py: Python<'_>, state: TrajectoryState) -> PyResult<Self> {
        let (t, q, qd, qdd, tau, joint_names, types, robot_name, motion, limits) = state;
        let dof = joint_names.len();
        if types.len() != dof || limits.len() != dof {
            return Err(not_pickled(
                RUN,
                format!("{dof} joint names, {} types and {} limits", types.len(), limits.len()),
            ));
        }
        let samples = finite_samples(py, &t, None, "t")?;
        for (array, name) in [(&q, "q"), (&qd, "qd"), (&qdd, "qdd"), (&tau, "tau")] {
            finite_samples(py, array, Some((samples, dof)), name)?;
        }
        let joint_types = types
            .iter()
            .map(|t| match t.as_str() {
                "revolute" => Ok("revolute"),
                "prismatic" => Ok("prismatic"),
                other => Err(pyo3::exceptions::PyValueError::new_err(format!("not a joint type: {other:?}"))),
            })
            .collect::<PyResult<_>>()?;
        let limits = limits.into_iter().map(|(effort, velocity)| Limits { effort, velocity, position: None }).collect();
        Ok(Trajectory { t, q, qd, qdd, tau, joint_names, joint_types, robot_name, motion, limits })
    }
}

/// The pickled form [`Trajectory::unpickled`] reads, as its messages name it.
const RUN: &str = "scara run";

/// The length of a pickled run's array `name`: float64 and finite, of shape
/// (K,) for `None`, else `Some((K, dof))`.
fn finite_samples(py: Python<'_>, array: &Py<PyAny>, shape: Option<(usize, usize)>, name: &str) -> PyResult<usize> {
    let array = array.bind(py);
    let (len, finite) = match shape {
        None => {
            let a: PyReadonlyArray1<'_, f64> =
                array.extract().map_err(|_| not_pickled(RUN, format!("{name} is not (K,)")))?;
            let a = a.as_array();
            (a.len(), a.iter().all(|x| x.is_finite()))
        }
        Some((k, dof)) => {
            let a: PyReadonlyArray2<'_, f64> =
                array.extract().map_err(|_| not_pickled(RUN, format!("{name} is not 2-D")))?;
            let a = a.as_array();
            if a.shape() != [k, dof] {
                let [rows, columns] = [a.nrows(), a.ncols()];
                return Err(not_pickled(RUN, format!("{name} has shape ({rows}, {columns}), not ({k}, {dof})")));
            }
            (k, a.iter().all(|x| x.is_finite()))
        }
    };
    if !finite {
        return Err(not_pickled(RUN, format!("{name} holds a number that is not finite")));
    }
    Ok(len)
}

#[pymethods]
impl Trajectory {
    /// What each joint's motor must deliver over the run, for sizing it:
    /// per joint the peak |τ|, the RMS τ, the peak |q̇|, the peak mechanical
    /// power |τ·q̇| and the share of the joint's effort and velocity limits,
    /// flagged where exceeded. The torques are ``tau`` (RNEA's for a
    /// prescribed run, the applied ones for a simulation).
    ///
    /// Returns:
    ///     a ``Summary`` of arrays of shape (dof,); ``print`` it for a table.
    fn summary(&self, py: Python<'_>) -> PyResult<Summary> {
        let tau: PyReadonlyArray2<'_, f64> = self.tau.bind(py).extract()?;
        let qd: PyReadonlyArray2<'_, f64> = self.qd.bind(py).extract()?;
        let (tau, qd) = (tau.as_array(), qd.as_array());
        let (tau, qd) = (tau.iter().copied().collect::<Vec<_>>(), qd.iter().copied().collect::<Vec<_>>());
        let summary = RunSummary::new(&self.joint_names, &self.limits, &tau, &qd);
        Ok(Summary::new(py, &summary, &self.joint_types))
    }
}

/// The per-joint figures of a run for sizing motors (``Trajectory.summary``),
/// each an array of shape (dof,) in the order of ``joint_names``.
///
/// Units are the joint's: N·m, rad/s for revolute joints, N, m/s for
/// prismatic ones; power in W. Limits and shares are NaN where the joint has
/// no such limit (a limit of zero, as URDF files write for none, counts as
/// none); a share is the peak over the limit, 1 for the whole of it.
///
/// Attributes:
///     joint_names, joint_types: of the robot.
///     peak_effort, rms_effort: the largest |τ| and the RMS τ over the samples.
///     peak_velocity: the largest |q̇|.
///     peak_power: the largest |τ·q̇|, W.
///     effort_limit, velocity_limit: the joint's limits (NaN for none).
///     effort_share, velocity_share: peak over limit (NaN for no limit).
///     effort_exceeded, velocity_exceeded: bool arrays, True where the peak
///         is above the limit.
#[pyclass(module = "scara", frozen, get_all)]
pub struct Summary {
    joint_names: Vec<String>,
    joint_types: Vec<&'static str>,
    peak_effort: Py<PyAny>,
    rms_effort: Py<PyAny>,
    peak_velocity: Py<PyAny>,
    peak_power: Py<PyAny>,
    effort_limit: Py<PyAny>,
    velocity_limit: Py<PyAny>,
    effort_share: Py<PyAny>,
    velocity_share: Py<PyAny>,
    effort_exceeded: Py<PyAny>,
    velocity_exceeded: Py<PyAny>,
}

impl Summary {
    fn new(py: Python<'_>, s: &RunSummary, joint_types: &[&'static str]) -> Self {
        let floats = |f: &dyn Fn(&JointSummary) -> f64| {
            Array1::from_iter(s.joints.iter().map(f)).into_pyarray(py).into_any().unbind()
        };
        let flags = |f: &dyn Fn(&JointSummary) -> bool| {
            Array1::from_iter(s.joints.iter().map(f)).into_pyarray(py).into_any().unbind()
        };
        let nan = |x: Option<f64>| x.unwrap_or(f64::NAN);
        Summary {
            joint_names: s.joints.iter().map(|j| j.joint.clone()).collect(),
            joint_types: joint_types.to_vec(),
            peak_effort: floats(&|j| j.peak_effort),
            rms_effort: floats(&|j| j.rms_effort),
            peak_velocity: floats(&|j| j.peak_velocity),
            peak_power: floats(&|j| j.peak_power),
            effort_limit: floats(&|j| nan(j.effort_limit)),
            velocity_limit: floats(&|j| nan(j.velocity_limit)),
            effort_share: floats(&|j| nan(j.effort_share)),
            velocity_share: floats(&|j| nan(j.velocity_share)),
            effort_exceeded: flags(&|j| j.effort_exceeded),
            velocity_exceeded: flags(&|j| j.velocity_exceeded),
        }
    }
}

#[pymethods]
impl Summary {
    /// A table: one row per joint, shares in percent, exceeded limits flagged.
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let column = |a: &Py<PyAny>| -> PyResult<Vec<f64>> {
            let a: PyReadonlyArray1<'_, f64> = a.bind(py).extract()?;
            Ok(a.as_array().to_vec())
        };
        let flags = |a: &Py<PyAny>| -> PyResult<Vec<bool>> { a.bind(py).extract() };
        let (peak, rms, speed, power) = (
            column(&self.peak_effort)?,
            column(&self.rms_effort)?,
            column(&self.peak_velocity)?,
            column(&self.peak_power)?,
        );
        let (effort_share, velocity_share) = (column(&self.effort_share)?, column(&self.velocity_share)?);
        let (effort_over, velocity_over) = (flags(&self.effort_exceeded)?, flags(&self.velocity_exceeded)?);
        let width = self.joint_names.iter().map(|n| n.chars().count()).max().unwrap_or(5).max(5);
        let mut out = format!(
            "<scara.Summary\n{:<width$} {:>12} {:>12} {:>5} {:>12} {:>12} {:>8} {:>8}\n",
            "joint", "peak |tau|", "rms tau", "unit", "peak |qd|", "peak W", "effort", "speed"
        );
        let share = |s: f64, over: bool| {
            if s.is_nan() {
                "-".to_string()
            } else {
                format!("{:.0}%{}", 100.0 * s, if over { "!" } else { "" })
            }
        };
        for (i, name) in self.joint_names.iter().enumerate() {
            let kind = if self.joint_types[i] == "prismatic" { JointType::Prismatic } else { JointType::Revolute };
            let unit = scara_io::parameters::unit(Quantity::Torque, kind).unwrap_or_default();
            out.push_str(&format!(
                "{name:<width$} {:>12.6} {:>12.6} {unit:>5} {:>12.6} {:>12.6} {:>8} {:>8}\n",
                peak[i],
                rms[i],
                speed[i],
                power[i],
                share(effort_share[i], effort_over[i]),
                share(velocity_share[i], velocity_over[i]),
            ));
        }
        out.push('>');
        Ok(out)
    }
}

#[pymethods]
impl PrescribedResult {
    /// Pickling (and copying): every array and name.
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (TrajectoryState, Py<PyAny>, Py<PyAny>))> {
        let py = slf.py();
        let this = slf.get();
        let state = slf.as_super().get().pickled(py);
        let args = (state, this.tau_lagrange.clone_ref(py), this.tau_closed_form.clone_ref(py));
        Ok((slf.get_type().getattr("_from_pickle")?, args))
    }

    /// The result of a pickled form (see ``__reduce__``).
    #[staticmethod]
    fn _from_pickle(
        py: Python<'_>,
        state: TrajectoryState,
        tau_lagrange: Py<PyAny>,
        tau_closed_form: Py<PyAny>,
    ) -> PyResult<Py<PrescribedResult>> {
        let run = Trajectory::unpickled(py, state)?;
        let shape = Some((run.t.bind(py).len()?, run.joint_names.len()));
        for (array, name) in [(&tau_lagrange, "tau_lagrange"), (&tau_closed_form, "tau_closed_form")] {
            if !array.is_none(py) {
                finite_samples(py, array, shape, name)?;
            }
        }
        let result = PrescribedResult { tau_lagrange, tau_closed_form };
        Py::new(py, PyClassInitializer::from(run).add_subclass(result))
    }

    fn __repr__(slf: &Bound<'_, Self>) -> String {
        format!("<scara.PrescribedResult: {}>", slf.as_super().get().described(slf.py()))
    }
}

/// The samples of ``Robot.simulate``: the motion that a torque input gives,
/// one row per output time (the attributes of ``Trajectory``: q and qd the
/// state reached, qdd the accelerations the applied torque gives there, tau
/// the torques and forces applied; and):
///
/// Attributes:
///     steps, rejected, evaluations: integrator steps taken, steps rejected
///         (adaptive only) and evaluations of forward dynamics.
#[pyclass(module = "scara", frozen, extends = Trajectory)]
pub struct SimulationResult {
    /// Integrator steps taken (accepted, for the adaptive one).
    #[pyo3(get)]
    steps: usize,
    /// Steps rejected by the adaptive integrator.
    #[pyo3(get)]
    rejected: usize,
    /// Evaluations of forward dynamics.
    #[pyo3(get)]
    evaluations: usize,
}

impl SimulationResult {
    /// The result of samples `run` and the integrator's counts.
    pub fn new(
        py: Python<'_>,
        run: Trajectory,
        stats: scara_core::simulate::ForwardStats,
    ) -> PyResult<Py<SimulationResult>> {
        let scara_core::simulate::ForwardStats { steps, rejected, evaluations } = stats;
        Py::new(py, PyClassInitializer::from(run).add_subclass(SimulationResult { steps, rejected, evaluations }))
    }
}

#[pymethods]
impl SimulationResult {
    /// Pickling (and copying): every array, name and count.
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (TrajectoryState, usize, usize, usize))> {
        let py = slf.py();
        let this = slf.get();
        let state = slf.as_super().get().pickled(py);
        Ok((slf.get_type().getattr("_from_pickle")?, (state, this.steps, this.rejected, this.evaluations)))
    }

    /// The result of a pickled form (see ``__reduce__``).
    #[staticmethod]
    fn _from_pickle(
        py: Python<'_>,
        state: TrajectoryState,
        steps: usize,
        rejected: usize,
        evaluations: usize,
    ) -> PyResult<Py<SimulationResult>> {
        let result = SimulationResult { steps, rejected, evaluations };
        Py::new(py, PyClassInitializer::from(Trajectory::unpickled(py, state)?).add_subclass(result))
    }

    fn __repr__(slf: &Bound<'_, Self>) -> String {
        let steps = slf.get().steps;
        format!("<scara.SimulationResult: {}, {steps} steps>", slf.as_super().get().described(slf.py()))
    }
}

//! The results of a run over time, as Python objects of NumPy arrays: the
//! samples every run gives (`Trajectory`) and what each kind of run adds.

use numpy::ndarray::{Array1, Array2};
use numpy::IntoPyArray;
use pyo3::prelude::*;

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
}

impl Trajectory {
    /// The samples `t` and `[q, qd, qdd, tau]` of a run of a robot with these joints.
    pub fn new(
        py: Python<'_>,
        t: Vec<f64>,
        [q, qd, qdd, tau]: [Series; 4],
        joint_names: Vec<String>,
        joint_types: Vec<&'static str>,
    ) -> PyResult<Self> {
        Ok(Trajectory {
            t: Array1::from_vec(t).into_pyarray(py).into_any().unbind(),
            q: q.into_array(py)?,
            qd: qd.into_array(py)?,
            qdd: qdd.into_array(py)?,
            tau: tau.into_array(py)?,
            joint_names,
            joint_types,
        })
    }

    /// "K samples of dof joints", for a result's repr.
    fn summary(&self, py: Python<'_>) -> String {
        let k = self.t.bind(py).len().unwrap_or(0);
        format!("{k} samples of {} joints", self.joint_names.len())
    }
}

/// The samples of ``Robot.prescribed``: a prescribed motion and the joint
/// torques and forces that drive it, one row per time (the attributes of
/// ``Trajectory``, ``tau`` by Recursive Newton-Euler, and):
///
/// Attributes:
///     tau_lagrange: τ by Euler-Lagrange (Uicker's form), (K, dof).
///     tau_closed_form: τ by the SCARA closed form, (K, dof), for robots of
///         the seed SCARA's shape; None for any other robot.
#[pyclass(module = "scara", frozen, extends = Trajectory)]
pub struct PrescribedResult {
    /// τ by Euler-Lagrange, N·m or N, shape (K, dof).
    #[pyo3(get)]
    tau_lagrange: Py<PyAny>,
    /// τ by the SCARA closed form, shape (K, dof); None where it does not apply.
    #[pyo3(get)]
    tau_closed_form: Py<PyAny>,
}

impl PrescribedResult {
    /// The result of samples `run`, with τ by Lagrange and by the closed form
    /// (None where it does not apply).
    pub fn new(
        py: Python<'_>,
        run: Trajectory,
        lagrange: Series,
        closed_form: Option<Series>,
    ) -> PyResult<Py<PrescribedResult>> {
        let tau_closed_form = match closed_form {
            Some(series) => series.into_array(py)?,
            None => py.None(),
        };
        let result = PrescribedResult { tau_lagrange: lagrange.into_array(py)?, tau_closed_form };
        Py::new(py, PyClassInitializer::from(run).add_subclass(result))
    }
}

/// The Python objects of a trajectory's samples, for pickling: t, q, qd,
/// qdd, tau, joint_names, joint_types.
type TrajectoryState = (Py<PyAny>, Py<PyAny>, Py<PyAny>, Py<PyAny>, Py<PyAny>, Vec<String>, Vec<String>);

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
        )
    }

    fn unpickled(state: TrajectoryState) -> PyResult<Self> {
        let (t, q, qd, qdd, tau, joint_names, types) = state;
        let joint_types = types
            .iter()
            .map(|t| match t.as_str() {
                "revolute" => Ok("revolute"),
                "prismatic" => Ok("prismatic"),
                other => Err(pyo3::exceptions::PyValueError::new_err(format!("not a joint type: {other:?}"))),
            })
            .collect::<PyResult<_>>()?;
        Ok(Trajectory { t, q, qd, qdd, tau, joint_names, joint_types })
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
        let result = PrescribedResult { tau_lagrange, tau_closed_form };
        Py::new(py, PyClassInitializer::from(Trajectory::unpickled(state)?).add_subclass(result))
    }

    fn __repr__(slf: &Bound<'_, Self>) -> String {
        format!("<scara.PrescribedResult: {}>", slf.as_super().get().summary(slf.py()))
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
        Py::new(py, PyClassInitializer::from(Trajectory::unpickled(state)?).add_subclass(result))
    }

    fn __repr__(slf: &Bound<'_, Self>) -> String {
        let steps = slf.get().steps;
        format!("<scara.SimulationResult: {}, {steps} steps>", slf.as_super().get().summary(slf.py()))
    }
}

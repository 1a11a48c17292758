//! The results of a run over time, as Python objects of NumPy arrays: the
//! samples every run gives (`Trajectory`) and what each kind of run adds.

use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use scara_core::{JointType, Limits, Quantity};
use scara_io::LoadedRobot;
use scara_io::{MotorEnvelope, MOTOR_KEYS};
use scara_run::{JointSummary, RunSummary, SizedJoint};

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
    /// Each joint's limits, drive and motor envelope, for ``summary()``.
    sized: Vec<SizedJoint>,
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
            sized: SizedJoint::of(robot),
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
/// [`Sizing`].
type TrajectoryState =
    (Py<PyAny>, Py<PyAny>, Py<PyAny>, Py<PyAny>, Py<PyAny>, Vec<String>, Vec<String>, String, String, Vec<Sizing>);

/// A joint's pickled sizing: effort and velocity limits, gear ratio, whether
/// it has a drive, and its motor's rated torque, peak torque and maximum speed.
type Sizing = (Option<f64>, Option<f64>, f64, bool, [Option<f64>; 3]);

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
            self.sized
                .iter()
                .map(|j| (j.limits.effort, j.limits.velocity, j.gear_ratio, j.drive, j.motor.values()))
                .collect(),
        )
    }

    fn unpickled(py: Python<'_>, state: TrajectoryState) -> PyResult<Self> {
        let (t, q, qd, qdd, tau, joint_names, types, robot_name, motion, sizing) = state;
        let dof = joint_names.len();
        if types.len() != dof || sizing.len() != dof {
            return Err(not_pickled(
                RUN,
                format!("{dof} joint names, {} types and {} limits", types.len(), sizing.len()),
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
        let sized = joint_names
            .iter()
            .zip(sizing)
            .map(|(name, (effort, velocity, gear_ratio, drive, motor))| {
                let motor = MotorEnvelope::from_values(motor);
                if let Some((_, why)) = motor.fault(gear_ratio) {
                    return Err(not_pickled(RUN, format!("joint {name:?}: {why}")));
                }
                let limits = Limits { effort, velocity, position: None };
                Ok(SizedJoint { gear_ratio, drive, motor, ..SizedJoint::new(name, limits) })
            })
            .collect::<PyResult<_>>()?;
        Ok(Trajectory { t, q, qd, qdd, tau, joint_names, joint_types, robot_name, motion, sized })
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
    /// per joint the peak |τ|, the RMS τ, the peak |q̇|, the mechanical
    /// power τ·q̇ (peak, mean, RMS), the energy the drive supplies and the
    /// energy it takes back, and the share of the joint's effort and velocity
    /// limits; for a joint with a drive the motor side (τ/G, G·q̇) against the
    /// motor's envelope; each exceeded figure flagged. The torques are ``tau``
    /// (RNEA's for a prescribed run, the applied ones for a simulation).
    ///
    /// Args:
    ///     motor_rated_torque, motor_peak_torque, motor_max_speed: the
    ///         motors' envelope, motor side (N·m, N·m, rad/s), one number per
    ///         joint, NaN for none; each given replaces the robot file's keys
    ///         of that name for every joint. A joint given a motor and no
    ///         drive is a direct drive (G = 1).
    ///
    /// Returns:
    ///     a ``Summary`` of arrays of shape (dof,); ``print`` it for a table.
    #[pyo3(signature = (*, motor_rated_torque=None, motor_peak_torque=None, motor_max_speed=None))]
    fn summary(
        &self,
        py: Python<'_>,
        motor_rated_torque: Option<Vec<f64>>,
        motor_peak_torque: Option<Vec<f64>>,
        motor_max_speed: Option<Vec<f64>>,
    ) -> PyResult<Summary> {
        let tau: PyReadonlyArray2<'_, f64> = self.tau.bind(py).extract()?;
        let qd: PyReadonlyArray2<'_, f64> = self.qd.bind(py).extract()?;
        let t: PyReadonlyArray1<'_, f64> = self.t.bind(py).extract()?;
        let (tau, qd) = (tau.as_array(), qd.as_array());
        let (tau, qd) = (tau.iter().copied().collect::<Vec<_>>(), qd.iter().copied().collect::<Vec<_>>());
        let t = t.as_array().to_vec();
        let mut sized = self.sized.clone();
        let given = [motor_rated_torque, motor_peak_torque, motor_max_speed];
        for (k, (key, values)) in MOTOR_KEYS.iter().zip(given).enumerate() {
            let Some(values) = values else { continue };
            if values.len() != sized.len() {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "{key} has {} numbers, expected {} (one per joint: {}; NaN for none)",
                    values.len(),
                    sized.len(),
                    self.joint_names.join(", ")
                )));
            }
            for (joint, x) in sized.iter_mut().zip(values) {
                let mut motor = joint.motor.values();
                motor[k] = (!x.is_nan()).then_some(x);
                joint.motor = MotorEnvelope::from_values(motor);
            }
        }
        for joint in &sized {
            if let Some((_, why)) = joint.motor.fault(joint.gear_ratio) {
                return Err(pyo3::exceptions::PyValueError::new_err(format!("joint {:?}: {why}", joint.name)));
            }
        }
        let summary = RunSummary::new(&sized, &t, &tau, &qd);
        Ok(Summary::new(py, &summary, &self.joint_types))
    }
}

/// The per-joint figures of a run for sizing motors (``Trajectory.summary``),
/// each an array of shape (dof,) in the order of ``joint_names``, and the
/// robot's totals.
///
/// Units are the joint's: N·m, rad/s for revolute joints, N, m/s for
/// prismatic ones; power in W, energy in J; the motor side in N·m and rad/s.
/// Limits and shares are NaN where the joint has no such limit (a limit of
/// zero, as URDF files write for none, counts as none); a share is the value
/// over the limit, 1 for the whole of it. The motor side is NaN for joints
/// without a drive (neither a gear ratio other than 1, a motor's inertia or
/// friction, nor a motor envelope). Mean and RMS power and the energies are
/// integrals over the run's times by the trapezoid rule.
///
/// Attributes:
///     joint_names, joint_types: of the robot.
///     peak_effort, rms_effort: the largest |τ| and the RMS τ over the samples.
///     peak_velocity, rms_velocity: the largest |q̇| and the RMS q̇.
///     peak_power: the largest |τ·q̇|, W.
///     mean_power, rms_power: the mean (signed) and RMS of τ·q̇, W.
///     energy: the work the drive supplies, ∫(τ·q̇)⁺ dt, J.
///     regenerated_energy: the work the joint returns, ∫(τ·q̇)⁻ dt as a positive number, J.
///     effort_limit, velocity_limit: the joint's limits (NaN for none).
///     effort_share, velocity_share: peak over limit (NaN for no limit).
///     effort_exceeded, velocity_exceeded: bool arrays, True where the peak
///         is above the limit.
///     gear_ratio: G, motor speed over joint speed (NaN without a drive).
///     peak_motor_torque, rms_motor_torque: |τ/G| at its peak and its RMS, N·m.
///     peak_motor_speed, rms_motor_speed: |G·q̇| at its peak and its RMS, rad/s.
///     motor_rated_torque, motor_peak_torque, motor_max_speed: the motor's envelope (NaN for none).
///     rated_torque_share, peak_torque_share, max_speed_share: RMS motor torque
///         over the rated torque, peak over peak, peak speed over the maximum.
///     rated_torque_exceeded, peak_torque_exceeded, max_speed_exceeded: bool arrays.
///     total_peak_power, total_mean_power, total_rms_power: of the robot's
///         net power Σ τ·q̇ at each time, W (floats).
///     total_energy, total_regenerated_energy: the sums of the joints', J (floats).
#[pyclass(module = "scara", frozen, get_all)]
pub struct Summary {
    joint_names: Vec<String>,
    joint_types: Vec<&'static str>,
    peak_effort: Py<PyAny>,
    rms_effort: Py<PyAny>,
    peak_velocity: Py<PyAny>,
    rms_velocity: Py<PyAny>,
    peak_power: Py<PyAny>,
    mean_power: Py<PyAny>,
    rms_power: Py<PyAny>,
    energy: Py<PyAny>,
    regenerated_energy: Py<PyAny>,
    effort_limit: Py<PyAny>,
    velocity_limit: Py<PyAny>,
    effort_share: Py<PyAny>,
    velocity_share: Py<PyAny>,
    effort_exceeded: Py<PyAny>,
    velocity_exceeded: Py<PyAny>,
    gear_ratio: Py<PyAny>,
    peak_motor_torque: Py<PyAny>,
    rms_motor_torque: Py<PyAny>,
    peak_motor_speed: Py<PyAny>,
    rms_motor_speed: Py<PyAny>,
    motor_rated_torque: Py<PyAny>,
    motor_peak_torque: Py<PyAny>,
    motor_max_speed: Py<PyAny>,
    rated_torque_share: Py<PyAny>,
    peak_torque_share: Py<PyAny>,
    max_speed_share: Py<PyAny>,
    rated_torque_exceeded: Py<PyAny>,
    peak_torque_exceeded: Py<PyAny>,
    max_speed_exceeded: Py<PyAny>,
    total_peak_power: f64,
    total_mean_power: f64,
    total_rms_power: f64,
    total_energy: f64,
    total_regenerated_energy: f64,
}

impl Summary {
    fn new(py: Python<'_>, s: &RunSummary, joint_types: &[&'static str]) -> Self {
        let floats = |f: &dyn Fn(&JointSummary) -> f64| {
            Array1::from_iter(s.joints.iter().map(f)).into_pyarray(py).into_any().unbind()
        };
        let optional = |f: &dyn Fn(&JointSummary) -> Option<f64>| floats(&|j| f(j).unwrap_or(f64::NAN));
        let flags = |f: &dyn Fn(&JointSummary) -> bool| {
            Array1::from_iter(s.joints.iter().map(f)).into_pyarray(py).into_any().unbind()
        };
        Summary {
            joint_names: s.joints.iter().map(|j| j.joint.clone()).collect(),
            joint_types: joint_types.to_vec(),
            peak_effort: floats(&|j| j.peak_effort),
            rms_effort: floats(&|j| j.rms_effort),
            peak_velocity: floats(&|j| j.peak_velocity),
            rms_velocity: floats(&|j| j.rms_velocity),
            peak_power: floats(&|j| j.peak_power),
            mean_power: floats(&|j| j.mean_power),
            rms_power: floats(&|j| j.rms_power),
            energy: floats(&|j| j.energy),
            regenerated_energy: floats(&|j| j.regenerated_energy),
            effort_limit: optional(&|j| j.effort_limit),
            velocity_limit: optional(&|j| j.velocity_limit),
            effort_share: optional(&|j| j.effort_share),
            velocity_share: optional(&|j| j.velocity_share),
            effort_exceeded: flags(&|j| j.effort_exceeded),
            velocity_exceeded: flags(&|j| j.velocity_exceeded),
            gear_ratio: optional(&|j| j.gear_ratio),
            peak_motor_torque: optional(&|j| j.peak_motor_torque),
            rms_motor_torque: optional(&|j| j.rms_motor_torque),
            peak_motor_speed: optional(&|j| j.peak_motor_speed),
            rms_motor_speed: optional(&|j| j.rms_motor_speed),
            motor_rated_torque: optional(&|j| j.motor_rated_torque),
            motor_peak_torque: optional(&|j| j.motor_peak_torque),
            motor_max_speed: optional(&|j| j.motor_max_speed),
            rated_torque_share: optional(&|j| j.rated_torque_share),
            peak_torque_share: optional(&|j| j.peak_torque_share),
            max_speed_share: optional(&|j| j.max_speed_share),
            rated_torque_exceeded: flags(&|j| j.rated_torque_exceeded),
            peak_torque_exceeded: flags(&|j| j.peak_torque_exceeded),
            max_speed_exceeded: flags(&|j| j.max_speed_exceeded),
            total_peak_power: s.total.peak_power,
            total_mean_power: s.total.mean_power,
            total_rms_power: s.total.rms_power,
            total_energy: s.total.energy,
            total_regenerated_energy: s.total.regenerated_energy,
        }
    }
}

#[pymethods]
impl Summary {
    /// A table: one row per joint, shares in percent, exceeded limits and
    /// envelopes flagged; then the robot's totals.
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
        let (energy, regenerated) = (column(&self.energy)?, column(&self.regenerated_energy)?);
        let shares = [
            (column(&self.effort_share)?, flags(&self.effort_exceeded)?),
            (column(&self.velocity_share)?, flags(&self.velocity_exceeded)?),
            (column(&self.rated_torque_share)?, flags(&self.rated_torque_exceeded)?),
            (column(&self.peak_torque_share)?, flags(&self.peak_torque_exceeded)?),
            (column(&self.max_speed_share)?, flags(&self.max_speed_exceeded)?),
        ];
        let width = self.joint_names.iter().map(|n| n.chars().count()).max().unwrap_or(5).max(5);
        let mut out = format!(
            "<scara.Summary\n{:<width$} {:>12} {:>12} {:>5} {:>12} {:>12} {:>12} {:>12} {:>8} {:>8} {:>8} {:>8} {:>8}\n",
            "joint",
            "peak |tau|",
            "rms tau",
            "unit",
            "peak |qd|",
            "peak W",
            "energy J",
            "regen J",
            "effort",
            "speed",
            "rated",
            "peak",
            "motor w"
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
            let shares: Vec<String> = shares.iter().map(|(s, over)| format!(" {:>8}", share(s[i], over[i]))).collect();
            out.push_str(&format!(
                "{name:<width$} {:>12.6} {:>12.6} {unit:>5} {:>12.6} {:>12.6} {:>12.6} {:>12.6}{}\n",
                peak[i],
                rms[i],
                speed[i],
                power[i],
                energy[i],
                regenerated[i],
                shares.concat(),
            ));
        }
        out.push_str(&format!(
            "robot: peak {:.6} W, mean {:.6} W, rms {:.6} W, energy {:.6} J, regenerated {:.6} J\n>",
            self.total_peak_power,
            self.total_mean_power,
            self.total_rms_power,
            self.total_energy,
            self.total_regenerated_energy
        ));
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

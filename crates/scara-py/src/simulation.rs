//! Motion over time from Python: inverse dynamics along a prescribed motion
//! (`Robot.prescribed`) and forward integration under a torque input
//! (`Robot.simulate`), each run in Rust with the GIL released, its samples
//! returned as NumPy arrays.

use std::panic::{catch_unwind, AssertUnwindSafe};

use pyo3::prelude::*;
use scara_core::simulate::{forward_by, Integrator, TimeGrid, TorqueInput};
use scara_core::{Error as CoreError, Quantity, Result as CoreResult, State, Workspace};
use scara_io::{quote, short_number, LoadedRobot, MotionSpec};
use scara_run::{on_fitted, prescribed_carrying, TorqueSpec};

use crate::batch::with_scratch;
use crate::errors::{core_error, dimension_error, input_error, internal_error, joint_count_error, motion_error};
use crate::limits;
use crate::model::{forward_method, friction_switch};
use crate::motion::motion_arg;
use crate::results::{PrescribedResult, Series, SimulationResult, Trajectory};
use crate::robot::PyRobot;
use crate::states::array_arg;
use crate::torque::{ComputedTorque, RecordedTorque};

/// The most joint values one array of a run may hold (8 bytes each).
/// `TimeGrid` bounds the samples of a run; this bounds samples × dof, which
/// it cannot see, so that a many-jointed robot cannot ask for more memory
/// than a machine has (an allocation that fails aborts the interpreter).
const MAX_VALUES: usize = TimeGrid::MAX_SAMPLES;

#[pymethods]
impl PyRobot {
    /// Inverse dynamics along a prescribed motion, as a multibody simulator
    /// records it: at every time 0, dt, 2·dt, …, duration, the motion's q, q̇,
    /// q̈ and the torques and forces that drive it, by Recursive Newton-Euler,
    /// and with ``methods="all"`` also by Euler-Lagrange and (for the seed
    /// SCARA's shape) by the closed form, as a cross-check.
    /// Runs in Rust with the GIL released.
    ///
    /// Args:
    ///     motion: a ``ConstantAcceleration``, ``Waypoints`` or ``Samples``
    ///         of dof joints.
    ///     duration: s, ≥ 0; the last sample is the last at or before it.
    ///     dt: the sample spacing, s, > 0.
    ///     friction: include joint friction in τ (viscous and Coulomb);
    ///         armature is always included.
    ///     methods: ``"rnea"`` (the default: Recursive Newton-Euler alone,
    ///         the fastest) or ``"all"`` (Euler-Lagrange, O(n⁴) per sample,
    ///         and the closed form beside it).
    ///
    /// Returns:
    ///     a ``PrescribedResult`` with ``t`` (K,), ``q``, ``qd``, ``qdd``,
    ///     ``tau`` (RNEA), ``tau_lagrange`` and ``tau_closed_form`` (None
    ///     unless ``methods="all"``, and for the closed form unless it
    ///     applies), each (K, dof), K = ⌊duration/dt⌋ + 1.
    ///
    /// Raises:
    ///     DimensionError: the motion drives another number of joints.
    ///     MotionError: duration or dt not valid.
    ///     ValueError: methods is neither ``"rnea"`` nor ``"all"``.
    #[pyo3(signature = (motion, duration, dt, friction = true, methods = "rnea"))]
    fn prescribed(
        &self,
        py: Python<'_>,
        motion: &Bound<'_, PyAny>,
        duration: f64,
        dt: f64,
        friction: bool,
        methods: &str,
    ) -> PyResult<Py<PrescribedResult>> {
        let all = match methods {
            "rnea" => false,
            "all" => true,
            other => {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "methods is {}, expected \"rnea\" (RNEA alone) or \"all\" (Euler-Lagrange and the closed form beside it)",
                    quote(other)
                )))
            }
        };
        let model = self.model();
        let motion = motion_arg(motion, "motion")?;
        let dof = model.robot.dof();
        check_motion_dof(py, &motion, dof, "motion")?;
        let grid = grid(py, duration, dt, dof)?;
        let samples = grid.samples();
        let friction = friction_switch(friction);
        let fitted = model.fitted();
        let (t, series, closed_form) = detached(py, &model, |stop| {
            let mut t = Vec::with_capacity(samples);
            let mut series: [Series; 5] = std::array::from_fn(|_| Series::new(dof, samples));
            let mut closed_form = all.then(|| Series::new(dof, samples));
            on_fitted!(fitted, |robot| with_scratch(|s| {
                motion.with(|m| {
                    prescribed_carrying(robot, &mut s.ws, &m, motion.payloads(), grid, friction, all, |sample| {
                        stop.look()?;
                        t.push(sample.t);
                        let [q, qd, qdd, rnea, lagrange] = &mut series;
                        q.push(sample.q);
                        qd.push(sample.qd);
                        qdd.push(sample.qdd);
                        rnea.push(sample.rnea);
                        lagrange.push(sample.lagrange);
                        match (sample.closed_form, closed_form.as_mut()) {
                            (Some(tau), Some(closed)) => closed.push(tau),
                            (None, _) => closed_form = None,
                            (Some(_), None) => {}
                        }
                        Ok(())
                    })
                })
            }))?;
            Ok((t, series, closed_form))
        })?;
        let [q, qd, qdd, rnea, lagrange] = series;
        let what = format!("prescribed {} motion", motion.kind_name());
        let run = Trajectory::new(py, t, [q, qd, qdd, rnea], &model, what)?;
        PrescribedResult::new(py, run, all.then_some(lagrange), closed_form)
    }

    /// Forward simulation: integrates q̈ = D(q)⁻¹ (τ − h − g − friction) in
    /// time from (q0, qd0) at t = 0 under a torque input, and returns the state
    /// at every time 0, dt, …, duration. Runs in Rust with the GIL released.
    ///
    /// Args:
    ///     q0: initial positions, rad or m; shape (dof,).
    ///     qd0: initial velocities, rad/s or m/s; shape (dof,).
    ///     duration: s, ≥ 0; the last sample is the last at or before it.
    ///     dt: the step of the fixed-step integrators and the output spacing
    ///         of all, s, > 0.
    ///     torque: the applied torques and forces: None for none (the robot
    ///         falls and swings under gravity); an array of shape (dof,), N·m or
    ///         N, held constant; a ``RecordedTorque`` series; or a
    ///         ``ComputedTorque`` controller tracking a motion.
    ///     integrator: ``"rk4"`` (classical Runge-Kutta, fixed step dt),
    ///         ``"euler"`` (semi-implicit Euler, fixed step dt) or ``"dopri"``
    ///         (adaptive Dormand-Prince 5(4), landing on every output time).
    ///     rtol: relative tolerance of ``"dopri"``; None for scara's default,
    ///         1e-8 (the CLI's too).
    ///     atol: absolute tolerance of ``"dopri"``, rad or m (rad/s or m/s
    ///         for velocities); None for scara's default, 1e-10.
    ///     friction: include joint friction (viscous and Coulomb) in the
    ///         simulated robot; armature is always included.
    ///     method: how q̈ is computed: ``"auto"`` (the default), the faster
    ///         for the robot's size as measured (CRBA and Cholesky up to 6
    ///         joints, the articulated-body algorithm from 7), ``"crba"`` or
    ///         ``"aba"``; the same motion to rounding.
    ///
    /// Returns:
    ///     a ``SimulationResult`` with ``t`` (K,), ``q``, ``qd``, ``qdd`` and
    ///     ``tau`` (the applied torque), each (K, dof), and the integrator's
    ///     ``steps``, ``rejected`` and ``evaluations``.
    ///
    /// Raises:
    ///     DimensionError: q0, qd0 or the torque input has the wrong size.
    ///     MotionError: duration, dt, integrator or tolerances not valid.
    ///     ValueError: ``method`` is not ``"auto"``, ``"crba"`` or ``"aba"``.
    ///     IntegrationError: ``"dopri"`` cannot meet its tolerances.
    ///     RobotError: the mass matrix became singular.
    #[pyo3(signature = (q0, qd0, duration, dt, torque = None, integrator = "rk4", rtol = None, atol = None, friction = true, method = "auto"))]
    #[allow(clippy::too_many_arguments)]
    fn simulate(
        &self,
        py: Python<'_>,
        q0: &Bound<'_, PyAny>,
        qd0: &Bound<'_, PyAny>,
        duration: f64,
        dt: f64,
        torque: Option<&Bound<'_, PyAny>>,
        integrator: &str,
        rtol: Option<f64>,
        atol: Option<f64>,
        friction: bool,
        method: &str,
    ) -> PyResult<Py<SimulationResult>> {
        let method = forward_method(method)?;
        let model = self.model();
        let dof = model.robot.dof();
        let (q0, qd0) = (joint_vector(py, q0, "q0", dof)?, joint_vector(py, qd0, "qd0", dof)?);
        let grid = grid(py, duration, dt, dof)?;
        let samples = grid.samples();
        let integrator_name = integrator.to_string();
        let integrator = integrator_arg(py, integrator, rtol, atol)?;
        let torque = torque_arg(py, torque, dof)?;
        let friction = friction_switch(friction);
        let fitted = model.fitted();
        let (t, series, stats) = detached(py, &model, |stop| {
            let mut t = Vec::with_capacity(samples);
            let mut series: [Series; 4] = std::array::from_fn(|_| Series::new(dof, samples));
            let stats = on_fitted!(fitted, |robot| with_scratch(|s| {
                torque.with_input(robot, |input| {
                    let mut input = Watched { input, watch: stop };
                    let input = &mut input;
                    forward_by(
                        robot,
                        &mut s.ws,
                        input,
                        &State::new(&q0, &qd0),
                        grid,
                        integrator,
                        friction,
                        method,
                        |sample| {
                            stop.look()?;
                            t.push(sample.t);
                            let [q, qd, qdd, tau] = &mut series;
                            q.push(sample.q);
                            qd.push(sample.qd);
                            qdd.push(sample.qdd);
                            tau.push(sample.tau);
                            Ok(())
                        },
                    )
                })
            }))?;
            Ok((t, series, stats))
        })?;
        let what = format!("forward run under {} torque ({integrator_name})", torque.kind_name());
        let run = Trajectory::new(py, t, series, &model, what)?;
        SimulationResult::new(py, run, stats)
    }
}

/// The time grid of a run, checked by `TimeGrid::new`, its errors worded
/// after the arguments `duration` and `dt`.
fn grid(py: Python<'_>, duration: f64, dt: f64, dof: usize) -> PyResult<TimeGrid> {
    let grid = TimeGrid::new(duration, dt).map_err(|err| match err {
        CoreError::NotPositive { quantity: Quantity::Step, .. } => {
            motion_error(py, "dt", format!("dt is {} s, but must be positive and finite", short_number(dt)))
        }
        CoreError::NotPositive { .. } => motion_error(
            py,
            "duration",
            format!("duration is {} s, but must be zero or positive and finite", short_number(duration)),
        ),
        CoreError::TooManySamples { samples, limit } => motion_error(
            py,
            "dt",
            format!(
                "duration / dt = {} / {} asks for {} samples, more than the {limit} a run may make: \
                 use a larger dt or a shorter duration",
                short_number(duration),
                short_number(dt),
                short_number(samples)
            ),
        ),
        other => input_error(py, &other, &[]),
    })?;
    let samples = grid.samples();
    if samples.saturating_mul(dof) > MAX_VALUES {
        let message = format!(
            "duration / dt = {} / {} asks for {samples} samples of {dof} joints, more than the \
             {MAX_VALUES} joint values scara returns in one array: use a larger dt or a shorter duration",
            short_number(duration),
            short_number(dt)
        );
        return Err(motion_error(py, "dt", message));
    }
    // The samples of up to six series (t, q, q̇, q̈ and two or three τ) of `dof` joints.
    let what = || format!("a run of {samples} samples of {dof} joints");
    limits::values(py, what, &[samples, dof.max(1), 6])?;
    Ok(grid)
}

/// What a run looks for besides its samples: Ctrl-C, at least every
/// [`SIGNAL_INTERVAL`](limits::SIGNAL_INTERVAL) of work, seen at each sample
/// and at each evaluation of the dynamics (an adaptive integrator may take
/// thousands of steps between two samples). The samples themselves need no
/// check: the core hands a sink finite samples only, and stops a run that
/// overflows with an error giving its time (`Diverged`, `NonFiniteSample`).
struct Watch(limits::Watch);

impl Watch {
    /// Looks for signals if it is time to; one whose handler raises stops
    /// the run (the exception kept) with an error the integrators pass
    /// on unchanged: a step that fails with it is not retried.
    fn look(&self) -> CoreResult<()> {
        if self.0.interrupted() {
            return Err(CoreError::TooManySteps { t: f64::NAN, steps: 0 });
        }
        Ok(())
    }
}

/// A torque input that looks for signals at each evaluation of the dynamics.
struct Watched<'a, I> {
    input: &'a mut I,
    watch: &'a Watch,
}

impl<const N: usize, I: TorqueInput<N>> TorqueInput<N> for Watched<'_, I> {
    fn torque(&mut self, ws: &mut Workspace<N>, t: f64, state: &State<'_>, tau: &mut [f64]) -> CoreResult<()> {
        self.watch.look()?;
        self.input.torque(ws, t, state, tau)
    }
}

/// Runs `run` without the GIL, a panic caught; a core error becomes the
/// exception of a run's input, an overflow of the run a `NumericalError`.
fn detached<T: Send>(
    py: Python<'_>,
    model: &LoadedRobot,
    run: impl FnOnce(&Watch) -> CoreResult<T> + Send,
) -> PyResult<T> {
    let watch = Watch(limits::Watch::new());
    let outcome = py.detach(|| catch_unwind(AssertUnwindSafe(|| run(&watch))));
    let names = &model.joint_names;
    match (outcome, watch.0.into_error()) {
        (Ok(Ok(value)), _) => Ok(value),
        (Ok(Err(_)), Some(err)) => Err(err),
        // The core saw the state or a sample overflow: a numerical error, not the input's.
        (
            Ok(Err(
                err @ (CoreError::Diverged { .. }
                | CoreError::NonFiniteSample { .. }
                | CoreError::NonFinite {
                    quantity: Quantity::Position | Quantity::Velocity | Quantity::Acceleration | Quantity::Torque,
                    ..
                }),
            )),
            None,
        ) => Err(core_error(py, &err, names)),
        (Ok(Err(err)), None) => Err(input_error(py, &err, names)),
        (Err(payload), _) => Err(internal_error(py, payload)),
    }
}

fn check_motion_dof(py: Python<'_>, motion: &MotionSpec, dof: usize, what: &str) -> PyResult<()> {
    if motion.dof() != dof {
        let message = format!("{what} drives {} joints, but the robot has {dof}", motion.dof());
        return Err(joint_count_error(py, what, message, dof, motion.dof()));
    }
    Ok(())
}

/// The torque input of a run of a robot of `dof` joints: None (zero), a
/// (dof,) array (constant), a RecordedTorque or a ComputedTorque.
fn torque_arg(py: Python<'_>, torque: Option<&Bound<'_, PyAny>>, dof: usize) -> PyResult<TorqueSpec> {
    let Some(torque) = torque.filter(|t| !t.is_none()) else { return Ok(TorqueSpec::zero()) };
    if let Ok(recorded) = torque.cast::<RecordedTorque>() {
        let spec = &recorded.get().spec;
        if let Some((times, tau)) = spec.recorded_series().filter(|_| spec.dof() != Some(dof)) {
            let found = [times.len(), tau.len() / times.len().max(1)];
            return Err(dimension_error(py, "torque", &format!("(K, {dof})"), &found));
        }
        return Ok(spec.clone());
    }
    if let Ok(computed) = torque.cast::<ComputedTorque>() {
        let spec = &computed.get().spec;
        if let Some(motion) = spec.tracked_motion() {
            check_motion_dof(py, motion, dof, "torque.motion")?;
            if !motion.payloads().is_empty() {
                let message = "torque.motion picks up and puts down loads, which a forward run does not model (its \
                               robot is one body throughout): run it with robot.prescribed"
                    .to_string();
                return Err(motion_error(py, "torque.motion", message));
            }
        }
        if let Some(model) = spec.model().filter(|m| m.dof() != dof) {
            return Err(core_error(py, &scara_core::Error::ModelJoints { model: model.dof(), joints: dof }, &[]));
        }
        return Ok(spec.clone());
    }
    let expected = format!("({dof},), a RecordedTorque, a ComputedTorque or None");
    let (tau, _) = array_arg(torque, "torque", &[Some(dof)], &expected)?;
    TorqueSpec::constant(tau).map_err(|e| input_error(py, &e, &[]))
}

/// The integrator `name`; rtol and atol (of "dopri" only) default to the core's.
fn integrator_arg(py: Python<'_>, name: &str, rtol: Option<f64>, atol: Option<f64>) -> PyResult<Integrator> {
    scara_run::integrator(name, rtol, atol).map_err(|e| motion_error(py, e.quantity(), e.to_string()))
}

fn joint_vector(py: Python<'_>, ob: &Bound<'_, PyAny>, name: &str, dof: usize) -> PyResult<Vec<f64>> {
    let (values, _) = array_arg(ob, name, &[Some(dof)], &format!("({dof},)"))?;
    if values.iter().any(|v| !v.is_finite()) {
        return Err(motion_error(py, name, format!("{name} is not a finite number")));
    }
    Ok(values)
}

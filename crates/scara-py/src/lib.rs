//! The native module `scara._core` of the Python package `scara`.
//!
//! A thin layer over scara-core: convert the arrays, call the core (in Rust,
//! the GIL released and the states split across cores for a batch), map the
//! errors to the package's exceptions.

use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};

use numpy::ndarray::IxDyn;
use numpy::{IntoPyArray, PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use pyo3::types::PyFloat;
use scara_core::nalgebra::{DMatrixViewMut, Vector3};
use scara_core::{
    closed_form_into, coriolis_matrix_into, forward_dynamics_into, forward_kinematics_into, gravity_torques_into,
    jacobian_into, kinetic_energy, lagrange_into, mass_matrix_into, potential_energy, rnea_batch_into, rnea_into,
    robots, velocity_terms_into, Frame, Friction, JointType, Result as CoreResult, ScaraParameters,
};
use scara_io::{AnyRobot, SourceFormat};

mod batch;
mod errors;
mod motion;
mod simulation;
mod states;

use batch::{Inputs, Scratch};
use errors::{core_error, dimension_error, error, internal_error, Kind};
use states::{common_batch, state_arg, StateArg};

/// Batches at least this long are split across cores, by the cost of one state.
const PARALLEL_FROM_FAST: usize = 2048;
const PARALLEL_FROM_SLOW: usize = 64;

/// The name the CLI and scara's robot files give joint `i` (0-based) of a
/// built-in robot: `j1`, `j2`, ….
fn builtin_joint_name(i: usize) -> String {
    format!("j{}", i + 1)
}

/// A robot with the names its description gave.
#[derive(Clone)]
struct Model {
    robot: AnyRobot,
    name: String,
    joint_names: Vec<String>,
}

impl Model {
    fn new(robot: AnyRobot, name: &str) -> Self {
        let joint_names = (0..robot.dof()).map(builtin_joint_name).collect();
        Model { robot, name: name.to_string(), joint_names }
    }
}

/// Loads a robot file (or its text) of `format` through scara-io, the one
/// loader the CLI uses too; its warnings become Python `UserWarning`s.
fn load(py: Python<'_>, source: Source<'_>, format: SourceFormat) -> PyResult<PyRobot> {
    let loaded = match source {
        Source::Path(path) => match std::fs::read_to_string(path) {
            Ok(text) => scara_io::load_str(&text, format, Some(path)),
            Err(e) => {
                let reason = match e.kind() {
                    std::io::ErrorKind::NotFound => "no such file".to_string(),
                    std::io::ErrorKind::InvalidData => "is not a text file (not UTF-8)".to_string(),
                    _ if path.is_dir() => "is a directory, not a robot file".to_string(),
                    _ => e.to_string(),
                };
                let message = format!("cannot read the file: {reason}");
                Err(scara_io::LoadError::new(scara_io::ErrorKind::Io, message).with_path(path))
            }
        },
        Source::Text(text) => scara_io::load_str(text, format, None),
    }
    .map_err(|e| errors::load_error(py, &e))?;
    let category = py.get_type::<PyUserWarning>();
    for warning in &loaded.warnings {
        let text = CString::new(warning.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &category, &text, 2)?;
    }
    let scara_io::LoadedRobot { robot, name, joint_names, .. } = loaded;
    Ok(PyRobot::from_model(Model { robot, name, joint_names }))
}

enum Source<'a> {
    Path(&'a Path),
    Text(&'a str),
}

/// A robot: immutable joints and links, and a settable gravity vector.
///
/// Make one from a robot file with ``Robot.from_toml(path)`` or
/// ``Robot.from_urdf(path)`` (or from its text, ``from_toml_str`` and
/// ``from_urdf_str``), or take a built-in one: ``Robot.seed_scara()``,
/// ``Robot.puma560()``.
///
/// Units are SI throughout: q in rad (revolute) or m (prismatic), q̇ in rad/s
/// or m/s, q̈ in rad/s² or m/s², τ in N·m or N, lengths in m, masses in kg.
///
/// Every method takes one state, shape ``(dof,)``, or a batch, shape
/// ``(N, dof)``: NumPy arrays of any dtype and memory order, or lists. A
/// single state given beside a batch is used for every state of the batch.
/// The results are float64 arrays, with the batch dimension first when there
/// is one. A batch is computed in Rust in one call, with the GIL released, and
/// split across cores when it is large.
#[pyclass(name = "Robot", module = "scara", frozen)]
struct PyRobot {
    // Replaced whole when gravity is set; a call takes its own reference, so
    // that a batch running without the GIL sees one robot throughout.
    model: RwLock<Arc<Model>>,
}

impl PyRobot {
    fn from_model(model: Model) -> Self {
        PyRobot { model: RwLock::new(Arc::new(model)) }
    }

    fn model(&self) -> Arc<Model> {
        self.model.read().unwrap_or_else(|poisoned| poisoned.into_inner()).clone()
    }

    /// Runs `kernel` on the state arguments `args` (each of shape `(dof,)` or
    /// `(N, dof)`), with `per_state` the shape of one state's result (empty for
    /// a scalar).
    fn compute<'py, const K: usize, F>(
        &self,
        py: Python<'py>,
        args: [(&Bound<'py, PyAny>, &str); K],
        per_state: &[usize],
        parallel_from: usize,
        kernel: F,
    ) -> PyResult<Bound<'py, PyAny>>
    where
        F: Fn(&AnyRobot, &mut Scratch, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
    {
        let stride: usize = per_state.iter().product();
        self.compute_chunks(py, args, per_state, parallel_from, |robot, scratch, inputs, first, out| {
            for (k, state_out) in out.chunks_exact_mut(stride.max(1)).enumerate() {
                kernel(robot, scratch, inputs.state(first + k), state_out)?;
            }
            Ok(())
        })
    }

    /// As [`Robot::compute`], with a kernel that computes a whole chunk of
    /// consecutive states (from state `first`) into its part of the output.
    fn compute_chunks<'py, const K: usize, F>(
        &self,
        py: Python<'py>,
        args: [(&Bound<'py, PyAny>, &str); K],
        per_state: &[usize],
        parallel_from: usize,
        kernel: F,
    ) -> PyResult<Bound<'py, PyAny>>
    where
        F: Fn(&AnyRobot, &mut Scratch, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync,
    {
        let model = self.model();
        let dof = model.robot.dof();
        let mut parsed: Vec<StateArg<'py>> = Vec::with_capacity(K);
        for (ob, name) in args {
            parsed.push(state_arg(ob, name, &[dof])?);
        }
        let named: Vec<(&StateArg<'_>, &str)> = parsed.iter().zip(args.iter().map(|(_, name)| *name)).collect();
        let batch = common_batch(py, &named, dof)?;
        let n = batch.unwrap_or(1);
        let stride: usize = per_state.iter().product();
        let inputs = Inputs {
            values: std::array::from_fn(|k| parsed[k].values()),
            batched: std::array::from_fn(|k| parsed[k].batch.is_some()),
            dof,
        };
        let scalar = batch.is_none() && per_state.is_empty();
        let mut shape = Vec::with_capacity(per_state.len() + 1);
        shape.extend(batch);
        shape.extend_from_slice(per_state);
        // The result is written in place into a fresh NumPy array.
        let array = PyArrayDyn::<f64>::zeros(py, IxDyn(if scalar { &[1] } else { &shape }), false);
        // SAFETY: the array was made just above and no other reference to it
        // exists yet, so this is the only view of its (initialised) data.
        let out = unsafe { array.as_slice_mut() }
            .map_err(|e| error(py, Kind::Internal, format!("internal error in scara: {e}"), &[]))?;
        let robot = &model.robot;
        let mut parallel = || {
            catch_unwind(AssertUnwindSafe(|| {
                batch::run_chunks(n, out, stride, parallel_from, |scratch, first, out| {
                    kernel(robot, scratch, &inputs, first, out)
                })
            }))
        };
        let outcome = if batch.is_some() { py.detach(parallel) } else { parallel() };
        match outcome {
            Ok(Ok(())) => {}
            Ok(Err(err)) => return Err(core_error(py, &err, &model.joint_names)),
            Err(payload) => return Err(internal_error(py, payload)),
        }
        if scalar {
            let value = out.first().copied().unwrap_or(f64::NAN);
            return Ok(PyFloat::new(py, value).into_any());
        }
        Ok(array.into_any())
    }
}

/// The friction switch of a call's `friction` argument.
fn friction_switch(friction: bool) -> Friction {
    if friction {
        Friction::Included
    } else {
        Friction::Excluded
    }
}

/// Each joint's type, ``"revolute"`` or ``"prismatic"``, in the order of q.
fn joint_types(robot: &AnyRobot) -> Vec<&'static str> {
    robot.joints().iter().map(|j| scara_io::joint_type_name(j.kind)).collect()
}

/// Copies a column-major `rows × cols` matrix into row-major `out`.
fn to_row_major(column_major: &[f64], rows: usize, cols: usize, out: &mut [f64]) {
    for r in 0..rows {
        for c in 0..cols {
            out[r * cols + c] = column_major[c * rows + r];
        }
    }
}

/// Turns a square column-major matrix in place into row-major.
fn transpose_square(m: &mut [f64], n: usize) {
    for i in 0..n {
        for j in i + 1..n {
            m.swap(i * n + j, j * n + i);
        }
    }
}

#[pymethods]
impl PyRobot {
    /// The 3-axis SCARA of the seed: two 1 m thin-rod arms of 1 kg turning
    /// about vertical axes, and a 0.5 kg vertical quill (prismatic, 1 m rod),
    /// without friction. Standard DH: (θ, d, a, α) = (q₁, 0, 1 m, 180°),
    /// (q₂, 0, 1 m, 0), (0, q₃, 0, 0). Gravity (0, 0, −9.81) m/s².
    ///
    /// At q = (0, 0, 0.5 m), q̇ = (0.5, 0.25, 0.125), q̈ = (1, 1, 1) its
    /// inverse dynamics is τ = (17/6 N·m, −1 N·m, 0.5 − 0.5·9.81 N).
    ///
    /// Named ``seed-scara``, its joints ``j1``, ``j2``, ``j3``, as in scara's
    /// CLI.
    #[staticmethod]
    fn seed_scara() -> Self {
        PyRobot::from_model(Model::new(robots::seed_scara(), "seed-scara"))
    }

    /// Loads a robot from a TOML robot file (the format of scara's CLI: DH,
    /// modified DH or URDF-style placements, SI units unless the file says
    /// otherwise).
    ///
    /// Args:
    ///     path: the file, str or os.PathLike.
    ///
    /// Raises:
    ///     RobotFileError: the file cannot be read, is not valid TOML, or does
    ///         not describe a valid robot; the message and the attributes give
    ///         the file, line, column, joint and quantity at fault.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        load(py, Source::Path(&path), SourceFormat::Toml)
    }

    /// Loads a robot from the text of a TOML robot file; see ``from_toml``.
    ///
    /// Raises:
    ///     RobotFileError: the text is not valid TOML or not a valid robot
    ///         (with line, column, joint and quantity).
    #[staticmethod]
    fn from_toml_str(py: Python<'_>, text: &str) -> PyResult<Self> {
        load(py, Source::Text(text), SourceFormat::Toml)
    }

    /// Loads a robot from a URDF file: fixed joints merged into their parent
    /// link, any joint axis, trees of revolute, continuous and prismatic
    /// joints; ``<dynamics damping friction>`` as viscous and Coulomb friction.
    /// Meshes are never read. What scara cannot model is reported as a
    /// ``UserWarning``.
    ///
    /// Args:
    ///     path: the file, str or os.PathLike.
    ///
    /// Raises:
    ///     RobotFileError: the file cannot be read, is not valid XML, or does
    ///         not describe a robot scara can model (floating joints, …).
    #[staticmethod]
    fn from_urdf(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        load(py, Source::Path(&path), SourceFormat::Urdf)
    }

    /// Loads a robot from the text of a URDF file; see ``from_urdf``.
    ///
    /// Raises:
    ///     RobotFileError: the text is not a valid URDF robot scara can model.
    #[staticmethod]
    fn from_urdf_str(py: Python<'_>, text: &str) -> PyResult<Self> {
        load(py, Source::Text(text), SourceFormat::Urdf)
    }

    /// The Unimation Puma 560 in standard DH, with the rigid-body parameters
    /// of Armstrong, Khatib and Burdick (1986) as the Robotics Toolbox gives
    /// them (``mdl_puma560``), without motor inertia or friction.
    ///
    /// Named ``puma560``, its joints ``j1`` … ``j6``.
    #[staticmethod]
    fn puma560() -> Self {
        PyRobot::from_model(Model::new(robots::puma560(), "puma560"))
    }

    /// The robot's name (from its file, or of the built-in robot).
    #[getter]
    fn name(&self) -> String {
        self.model().name.clone()
    }

    /// Degrees of freedom: the number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.model().robot.dof()
    }

    /// The joints' names, in the order of q.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.model().joint_names.clone()
    }

    /// Each joint's type, in the order of q: ``"revolute"`` (q in rad, τ in
    /// N·m) or ``"prismatic"`` (q in m, τ in N).
    #[getter]
    fn joint_types(&self) -> Vec<&'static str> {
        joint_types(&self.model().robot)
    }

    /// Gravity, a vector in the world frame, m/s², shape (3,); (0, 0, −9.81)
    /// by default. Settable: ``robot.gravity = (0, 0, -1.62)``.
    #[getter]
    fn get_gravity<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let g = self.model().robot.gravity();
        vec![g.x, g.y, g.z].into_pyarray(py).into_any()
    }

    #[setter]
    fn set_gravity(&self, py: Python<'_>, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let arg = state_arg(value, "gravity", &[3])?;
        if arg.batch.is_some() {
            return Err(dimension_error(py, "gravity", "(3,)", &[arg.batch.unwrap_or(0), 3]));
        }
        let g = arg.values();
        let mut guard = self.model.write().unwrap_or_else(|poisoned| poisoned.into_inner());
        let mut model = Model::clone(&guard);
        model.robot = model
            .robot
            .with_gravity(Vector3::new(g[0], g[1], g[2]))
            .map_err(|e| core_error(py, &e, &model.joint_names))?;
        *guard = Arc::new(model);
        Ok(())
    }

    fn __repr__(&self) -> String {
        let model = self.model();
        let letters: String = model
            .robot
            .joints()
            .iter()
            .map(|j| match j.kind {
                JointType::Revolute => 'R',
                JointType::Prismatic => 'P',
            })
            .collect();
        format!("<scara.Robot {:?}: {} joints ({letters})>", model.name, model.robot.dof())
    }

    /// Inverse dynamics by Recursive Newton-Euler: the joint torques and
    /// forces τ that give accelerations ``qdd`` at positions ``q`` and
    /// velocities ``qd``, gravity included.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     qdd: joint accelerations, rad/s² or m/s²; same shapes.
    ///     friction: include joint friction (viscous b·q̇ and Coulomb
    ///         f_c·sign(q̇)); False leaves it out. Armature is part of the
    ///         model and always included.
    ///
    /// Returns:
    ///     τ, N·m (revolute) or N (prismatic), float64, shape (dof,) or (N, dof).
    ///
    /// Raises:
    ///     DimensionError: an argument's shape is not (dof,) or (N, dof), or
    ///         two batches differ in N.
    #[pyo3(signature = (q, qd, qdd, friction = true))]
    fn rnea<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let dt = friction_switch(friction);
        let dof = self.model().robot.dof();
        self.compute_chunks(
            py,
            [(q, "q"), (qd, "qd"), (qdd, "qdd")],
            &[dof],
            PARALLEL_FROM_FAST,
            |r, s, inputs, first, out| {
                // Whole batches go four states at a time through SIMD lanes, with the same digits.
                match inputs.rows(first, out.len() / dof.max(1)) {
                    Some([q, qd, qdd]) => rnea_batch_into(r, &mut s.ws, &mut s.batch, q, qd, qdd, dt, out),
                    None => out.chunks_exact_mut(dof).enumerate().try_for_each(|(k, out)| {
                        let [q, qd, qdd] = inputs.state(first + k);
                        rnea_into(r, &mut s.ws, q, qd, qdd, dt, out)
                    }),
                }
            },
        )
    }

    /// Forward dynamics: the accelerations q̈ = D(q)⁻¹ (τ − h(q, q̇) − C(q) −
    /// friction) that torques and forces ``tau`` give at positions ``q`` and
    /// velocities ``qd``, gravity included; the inverse of ``rnea``. By the
    /// composite-rigid-body mass matrix and a Cholesky solve.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     tau: joint torques and forces, N·m or N; same shapes.
    ///     friction: include joint friction (viscous and Coulomb, resisting
    ///         q̇); False leaves it out. Armature is always in D.
    ///
    /// Returns:
    ///     q̈, rad/s² or m/s², float64, shape (dof,) or (N, dof).
    ///
    /// Raises:
    ///     DimensionError: an argument's shape is wrong.
    ///     RobotError: the mass matrix is singular (massless links without armature).
    #[pyo3(signature = (q, qd, tau, friction = true))]
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let dt = friction_switch(friction);
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q"), (qd, "qd"), (tau, "tau")], &[dof], PARALLEL_FROM_SLOW, |r, s, [q, qd, tau], out| {
            forward_dynamics_into(r, &mut s.ws, q, qd, tau, dt, out)
        })
    }

    /// Inverse dynamics along a prescribed motion, as a multibody simulator
    /// records it: at every time 0, dt, 2·dt, …, duration, the motion's q, q̇,
    /// q̈ and the torques and forces that drive it, by Recursive Newton-Euler,
    /// by Euler-Lagrange and (for the seed SCARA's shape) by the closed form.
    /// Runs in Rust with the GIL released.
    ///
    /// Args:
    ///     motion: a ``ConstantAcceleration``, ``Waypoints`` or ``Samples``
    ///         of dof joints.
    ///     duration: s, ≥ 0; rounded to a whole number of steps.
    ///     dt: the sample spacing, s, > 0.
    ///     friction: include joint friction in τ (viscous and Coulomb);
    ///         armature is always included.
    ///
    /// Returns:
    ///     a ``PrescribedResult`` with ``t`` (K,), ``q``, ``qd``, ``qdd``,
    ///     ``tau`` (RNEA), ``tau_lagrange`` and ``tau_closed_form`` (None
    ///     unless the closed form applies), each (K, dof), K = duration/dt + 1.
    ///
    /// Raises:
    ///     DimensionError: the motion drives another number of joints.
    ///     MotionError: duration or dt not valid.
    #[pyo3(signature = (motion, duration, dt, friction = true))]
    fn prescribed(
        &self,
        py: Python<'_>,
        motion: &Bound<'_, PyAny>,
        duration: f64,
        dt: f64,
        friction: bool,
    ) -> PyResult<simulation::PrescribedResult> {
        simulation::prescribed(py, self.model(), motion, duration, dt, friction)
    }

    /// Forward simulation: integrates q̈ = D(q)⁻¹ (τ − h − C − friction) in
    /// time from (q0, qd0) at t = 0 under a torque input, and returns the state
    /// at every time 0, dt, …, duration. Runs in Rust with the GIL released.
    ///
    /// Args:
    ///     q0: initial positions, rad or m; shape (dof,).
    ///     qd0: initial velocities, rad/s or m/s; shape (dof,).
    ///     duration: s, ≥ 0; rounded to a whole number of steps.
    ///     dt: the step of the fixed-step integrators and the output spacing
    ///         of all, s, > 0.
    ///     torque: the applied torques and forces: None for none (the robot
    ///         falls and swings under gravity); an array of shape (dof,), N·m or
    ///         N, held constant; a ``RecordedTorque`` series; or a
    ///         ``ComputedTorque`` controller tracking a motion.
    ///     integrator: ``"rk4"`` (classical Runge-Kutta, fixed step dt),
    ///         ``"euler"`` (semi-implicit Euler, fixed step dt) or ``"dopri"``
    ///         (adaptive Dormand-Prince 5(4), landing on every output time).
    ///     rtol: relative tolerance of ``"dopri"``.
    ///     atol: absolute tolerance of ``"dopri"``, rad or m (rad/s or m/s
    ///         for velocities).
    ///     friction: include joint friction (viscous and Coulomb) in the
    ///         simulated robot; armature is always included.
    ///
    /// Returns:
    ///     a ``SimulationResult`` with ``t`` (K,), ``q``, ``qd``, ``qdd`` and
    ///     ``tau`` (the applied torque), each (K, dof), and the integrator's
    ///     ``steps``, ``rejected`` and ``evaluations``.
    ///
    /// Raises:
    ///     DimensionError: q0, qd0 or the torque input has the wrong size.
    ///     MotionError: duration, dt, integrator or tolerances not valid.
    ///     IntegrationError: ``"dopri"`` cannot meet its tolerances.
    ///     RobotError: the mass matrix became singular.
    #[pyo3(signature = (q0, qd0, duration, dt, torque = None, integrator = "rk4", rtol = 1e-6, atol = 1e-9, friction = true))]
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
        rtol: f64,
        atol: f64,
        friction: bool,
    ) -> PyResult<simulation::SimulationResult> {
        simulation::simulate(py, self.model(), q0, qd0, duration, dt, torque, integrator, rtol, atol, friction)
    }

    /// Inverse dynamics by Euler-Lagrange in Uicker's 4×4 form,
    /// τ = D(q) q̈ + h(q, q̇) + C(q): the same τ as ``rnea`` by an independent
    /// algorithm (O(dof⁴), slower).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///     qdd: joint accelerations, rad/s² or m/s²; same shapes.
    ///     friction: include joint friction (viscous and Coulomb); False
    ///         leaves it out. Armature is always included.
    ///
    /// Returns:
    ///     τ, N·m or N, float64, shape (dof,) or (N, dof).
    ///
    /// Raises:
    ///     DimensionError: an argument's shape is wrong.
    #[pyo3(signature = (q, qd, qdd, friction = true))]
    fn lagrange<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let dt = friction_switch(friction);
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q"), (qd, "qd"), (qdd, "qdd")], &[dof], PARALLEL_FROM_SLOW, |r, s, [q, qd, qdd], out| {
            lagrange_into(r, &mut s.ws, q, qd, qdd, dt, out)
        })
    }

    /// Inverse dynamics by the closed form of the seed's 3-axis SCARA
    /// (Schilling, ch. 6, with the seed's two typos corrected): a third,
    /// independent check of ``rnea`` and ``lagrange``.
    ///
    /// Args:
    ///     q: (θ₁ rad, θ₂ rad, d₃ m); shape (3,) or (N, 3).
    ///     qd: joint velocities, rad/s, rad/s, m/s; same shapes.
    ///     qdd: joint accelerations, rad/s², rad/s², m/s²; same shapes.
    ///     friction: include joint friction (the seed's b₁..b₃, Coulomb
    ///         friction); armature is always included.
    ///
    /// Returns:
    ///     (τ₁ N·m, τ₂ N·m, f₃ N), float64, shape (3,) or (N, 3).
    ///
    /// Raises:
    ///     NotApplicableError: the robot does not have the seed's SCARA shape
    ///         (R, R, P chain with the seed's DH table, thin-rod arms, gravity
    ///         along frame 0's z axis).
    ///     DimensionError: an argument's shape is wrong.
    #[pyo3(signature = (q, qd, qdd, friction = true))]
    fn closed_form<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        ScaraParameters::from_robot(&model.robot).map_err(|e| core_error(py, &e, &model.joint_names))?;
        let dt = friction_switch(friction);
        let dof = model.robot.dof();
        self.compute(py, [(q, "q"), (qd, "qd"), (qdd, "qdd")], &[dof], PARALLEL_FROM_FAST, |r, _, [q, qd, qdd], out| {
            closed_form_into(r, q, qd, qdd, dt, out)
        })
    }

    /// The mass matrix D(q) (joint-space inertia), armature included:
    /// symmetric positive definite, entries in kg·m², kg·m or kg.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///
    /// Returns:
    ///     float64, shape (dof, dof) or (N, dof, dof).
    fn mass_matrix<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q")], &[dof, dof], PARALLEL_FROM_SLOW, |r, s, [q], out| {
            // D is symmetric, so its column-major and row-major layouts agree.
            mass_matrix_into(r, &mut s.ws, q, DMatrixViewMut::from_slice(out, dof, dof))
        })
    }

    /// The velocity terms h(q, q̇): Coriolis and centrifugal joint torques
    /// and forces, N·m or N, so that τ = D(q) q̈ + h(q, q̇) + C(q).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///
    /// Returns:
    ///     float64, shape (dof,) or (N, dof).
    fn velocity_terms<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q"), (qd, "qd")], &[dof], PARALLEL_FROM_SLOW, |r, s, [q, qd], out| {
            velocity_terms_into(r, &mut s.ws, q, qd, out)
        })
    }

    /// The gravity torques C(q) (the seed's C): the joint torques and forces
    /// that hold the robot still at q against gravity, N·m or N.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///
    /// Returns:
    ///     float64, shape (dof,) or (N, dof).
    fn gravity_torques<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q")], &[dof], PARALLEL_FROM_SLOW, |r, s, [q], out| {
            gravity_torques_into(r, &mut s.ws, q, out)
        })
    }

    /// The Coriolis matrix C(q, q̇) in Christoffel form: Ṁ − 2C is skew
    /// symmetric and C(q, q̇)·q̇ = h(q, q̇). Entries in N·m·s/rad, N·s/m or
    /// mixed units, as D's.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///
    /// Returns:
    ///     float64, shape (dof, dof) or (N, dof, dof).
    fn coriolis_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q"), (qd, "qd")], &[dof, dof], PARALLEL_FROM_SLOW, |r, s, [q, qd], out| {
            coriolis_matrix_into(r, &mut s.ws, q, qd, DMatrixViewMut::from_slice(out, dof, dof))?;
            transpose_square(out, dof);
            Ok(())
        })
    }

    /// Forward kinematics: the world pose ⁰Tᵢ of every link frame (DH frame
    /// i, or the URDF link frame), as 4×4 homogeneous transforms with
    /// translations in m.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///
    /// Returns:
    ///     float64, shape (dof, 4, 4) or (N, dof, 4, 4); frame i is the link
    ///     moved by joint i (0-based).
    fn forward_kinematics<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q")], &[dof, 4, 4], PARALLEL_FROM_FAST, |r, s, [q], out| {
            let Scratch { ws, frames, .. } = s;
            forward_kinematics_into(r, ws, q, &mut frames[..dof])?;
            for (frame, out) in frames[..dof].iter().zip(out.chunks_exact_mut(16)) {
                to_row_major(frame.as_slice(), 4, 4, out);
            }
            Ok(())
        })
    }

    /// The world pose of the tool frame (on the last link), a 4×4
    /// homogeneous transform with its translation in m.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///
    /// Returns:
    ///     float64, shape (4, 4) or (N, 4, 4).
    fn tool_pose<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let dof = self.model().robot.dof();
        self.compute(py, [(q, "q")], &[4, 4], PARALLEL_FROM_FAST, |r, s, [q], out| {
            let Scratch { ws, frames, .. } = s;
            let tool = forward_kinematics_into(r, ws, q, &mut frames[..dof])?;
            to_row_major(tool.as_slice(), 4, 4, out);
            Ok(())
        })
    }

    /// The geometric Jacobian of a frame: rows 0–2 map q̇ to the linear
    /// velocity of the frame's origin (m/s), rows 3–5 to the frame's angular
    /// velocity (rad/s), both in world coordinates. Columns of joints that do
    /// not move the frame are zero.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     frame: None or ``"tool"`` for the tool frame; an int i for link
    ///         frame i (0-based, negative counts from the last link); or a
    ///         joint's name for the link it moves.
    ///
    /// Returns:
    ///     float64, shape (6, dof) or (N, 6, dof).
    ///
    /// Raises:
    ///     FrameError: the robot has no such frame.
    #[pyo3(signature = (q, frame = None))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        let frame = parse_frame(py, &model, frame)?;
        let dof = model.robot.dof();
        self.compute(py, [(q, "q")], &[6, dof], PARALLEL_FROM_FAST, |r, s, [q], out| {
            let Scratch { ws, matrix, .. } = s;
            let matrix = &mut matrix[..6 * dof];
            jacobian_into(r, ws, q, frame, DMatrixViewMut::from_slice(matrix, 6, dof))?;
            to_row_major(matrix, 6, dof, out);
            Ok(())
        })
    }

    /// Kinetic energy ½ q̇ᵀ D(q) q̇, J (armature included).
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///     qd: joint velocities, rad/s or m/s; same shapes.
    ///
    /// Returns:
    ///     a float for one state, or float64 of shape (N,).
    fn kinetic_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.compute(py, [(q, "q"), (qd, "qd")], &[], PARALLEL_FROM_SLOW, |r, s, [q, qd], out| {
            out[0] = kinetic_energy(r, &mut s.ws, q, qd)?;
            Ok(())
        })
    }

    /// Potential energy of the links in gravity, J, zero with every centre of
    /// mass at frame 0's origin.
    ///
    /// Args:
    ///     q: joint positions, rad or m; shape (dof,) or (N, dof).
    ///
    /// Returns:
    ///     a float for one state, or float64 of shape (N,).
    fn potential_energy<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.compute(py, [(q, "q")], &[], PARALLEL_FROM_FAST, |r, s, [q], out| {
            out[0] = potential_energy(r, &mut s.ws, q)?;
            Ok(())
        })
    }
}

/// The frame a `jacobian` call names.
fn parse_frame(py: Python<'_>, model: &Model, frame: Option<&Bound<'_, PyAny>>) -> PyResult<Frame> {
    let dof = model.robot.dof();
    let no_such = |what: String| {
        error(
            py,
            Kind::Frame,
            format!("frame {what} does not exist: the robot has link frames 0 to {}, or 'tool'", dof - 1),
            &[],
        )
    };
    let Some(frame) = frame else { return Ok(Frame::Tool) };
    if frame.is_none() {
        return Ok(Frame::Tool);
    }
    if let Ok(name) = frame.extract::<String>() {
        if name == "tool" {
            return Ok(Frame::Tool);
        }
        return match model.joint_names.iter().position(|n| *n == name) {
            Some(i) => Ok(Frame::Link(i)),
            None => Err(no_such(format!("{name:?}"))),
        };
    }
    let index: i64 = frame.extract()?;
    let resolved = if index < 0 { index + dof as i64 } else { index };
    if resolved < 0 || resolved >= dof as i64 {
        return Err(no_such(index.to_string()));
    }
    Ok(Frame::Link(resolved as usize))
}

/// Robot dynamics for serial manipulators: inverse dynamics by Recursive
/// Newton-Euler and Euler-Lagrange, mass matrix, Coriolis and gravity terms,
/// kinematics, one state or a batch.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRobot>()?;
    m.add_class::<motion::ConstantAcceleration>()?;
    m.add_class::<motion::Waypoints>()?;
    m.add_class::<motion::Samples>()?;
    m.add_class::<motion::RecordedTorque>()?;
    m.add_class::<motion::ComputedTorque>()?;
    m.add_class::<simulation::PrescribedResult>()?;
    m.add_class::<simulation::SimulationResult>()?;
    errors::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("CAPACITY", scara_io::CAPACITY)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn column_major_to_row_major() {
        // The 2 × 3 matrix [[1, 2, 3], [4, 5, 6]], column after column.
        let mut out = [0.0; 6];
        to_row_major(&[1.0, 4.0, 2.0, 5.0, 3.0, 6.0], 2, 3, &mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let mut square = [1.0, 4.0, 7.0, 2.0, 5.0, 8.0, 3.0, 6.0, 9.0];
        transpose_square(&mut square, 3);
        assert_eq!(square, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    }

    #[test]
    fn shapes_print_as_python_does() {
        assert_eq!(errors::shape_text(&[3]), "(3,)");
        assert_eq!(errors::shape_text(&[2, 3]), "(2, 3)");
        assert_eq!(errors::shape_text(&[]), "()");
    }
}

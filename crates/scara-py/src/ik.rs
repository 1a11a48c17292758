//! `Robot.ik`: joint positions that put a frame at a pose, for one pose, a
//! batch of poses solved across cores, or an ordered path solved pose after
//! pose from the previous solution; and `scara.IkResult`, what it returns.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use numpy::ndarray::{Array1, Array2};
use numpy::IntoPyArray;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use scara_core::nalgebra::Isometry3;
use scara_core::{
    analytic_ik_into, inverse_kinematics_into, Error as CoreError, Frame, IkOptions, Robot, Workspace,
    MAX_ANALYTIC_SOLUTIONS,
};
use scara_run::on_fitted;

use crate::batch::{run_chunks, warn_thread_cap, Scratch};
use crate::builder::{homogeneous_matrix, rigid_fault, rigid_transform};
use crate::compute::check_finite_argument;
use crate::errors::{core_error, dimension_error, error, internal_error, Kind};
use crate::frames::parse_frame;
use crate::limits::{self, Watch};
use crate::pickle::not_pickled;
use crate::robot::PyRobot;
use crate::states::state_arg;
use scara_io::LoadedRobot;

/// Batches of at least this many poses are split across cores: a solve
/// takes tens of microseconds (milliseconds when the pose is out of reach).
const PARALLEL_FROM_IK: usize = 8;

/// The values a solve writes after its q: success (0 or 1), the position
/// and rotation errors, the iterations and the restarts.
const REPORT: usize = 5;

/// What ``Robot.ik`` returns: the joint positions found and how well they
/// reach the pose. For one pose, ``q`` has shape (dof,) and the others are a
/// bool, floats and ints; for a batch of N poses, ``q`` has shape (N, dof)
/// and the others shape (N,).
///
/// Attributes:
///     q: joint positions, rad or m: the solution, or the nearest q found
///         when there is none; always within the joint limits.
///     success: whether the frame's pose at q meets both tolerances (on the
///         components the mask keeps) with q within the limits.
///     position_error: ‖p_target − p(q)‖ over the masked components, m.
///     rotation_error: the angle of the rotation from the frame's
///         orientation at q to the target's (masked components of its
///         rotation vector), rad.
///     iterations: steps taken, over every attempt.
///     restarts: attempts from random joint positions after the first.
#[pyclass(name = "IkResult", module = "scara", frozen)]
pub struct IkResult {
    #[pyo3(get)]
    q: Py<PyAny>,
    #[pyo3(get)]
    success: Py<PyAny>,
    #[pyo3(get)]
    position_error: Py<PyAny>,
    #[pyo3(get)]
    rotation_error: Py<PyAny>,
    #[pyo3(get)]
    iterations: Py<PyAny>,
    #[pyo3(get)]
    restarts: Py<PyAny>,
    described: String,
}

/// The pickled form of an `IkResult`: its arrays (or scalars) and its description.
type IkState = (Py<PyAny>, Py<PyAny>, Py<PyAny>, Py<PyAny>, Py<PyAny>, Py<PyAny>, String);

#[pymethods]
impl IkResult {
    fn __repr__(&self) -> String {
        format!("<scara.IkResult: {}>", self.described)
    }

    /// Pickling (and copying): every value and the description.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, IkState)> {
        let (py, this) = (slf.py(), slf.get());
        let state = (
            this.q.clone_ref(py),
            this.success.clone_ref(py),
            this.position_error.clone_ref(py),
            this.rotation_error.clone_ref(py),
            this.iterations.clone_ref(py),
            this.restarts.clone_ref(py),
            this.described.clone(),
        );
        Ok((slf.get_type().getattr("_from_pickle")?, state))
    }

    /// The result of a pickled form (see ``__reduce__``): q a float64 array.
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _from_pickle(
        py: Python<'_>,
        q: Py<PyAny>,
        success: Py<PyAny>,
        position_error: Py<PyAny>,
        rotation_error: Py<PyAny>,
        iterations: Py<PyAny>,
        restarts: Py<PyAny>,
        described: String,
    ) -> PyResult<Self> {
        if q.bind(py).cast::<numpy::PyArrayDyn<f64>>().is_err() {
            return Err(not_pickled("scara.IkResult", "q is not a float64 array"));
        }
        Ok(IkResult { q, success, position_error, rotation_error, iterations, restarts, described })
    }
}

/// The reports of `n` solves, `stride` values each (q, then [`REPORT`]), as
/// an `IkResult`: arrays with the batch first, or one pose's scalars.
fn ik_result(py: Python<'_>, values: &[f64], dof: usize, batch: Option<usize>) -> PyResult<IkResult> {
    let stride = dof + REPORT;
    let column = |i: usize| values.chunks_exact(stride).map(move |s| s[dof + i]);
    let q: Vec<f64> = values.chunks_exact(stride).flat_map(|s| s[..dof].iter().copied()).collect();
    let success: Vec<bool> = column(0).map(|s| s != 0.0).collect();
    let (position, rotation): (Vec<f64>, Vec<f64>) = (column(1).collect(), column(2).collect());
    let (iterations, restarts): (Vec<i64>, Vec<i64>) =
        (column(3).map(|v| v as i64).collect(), column(4).map(|v| v as i64).collect());
    let worst = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    let Some(n) = batch else {
        let described = format!(
            "{}, position error {:.3e} m, rotation error {:.3e} rad, {} iterations, {} restarts, q = {:?}",
            if success[0] { "solved" } else { "not solved" },
            position[0],
            rotation[0],
            iterations[0],
            restarts[0],
            q
        );
        return Ok(IkResult {
            q: q.into_pyarray(py).into_any().unbind(),
            success: success[0].into_pyobject(py)?.to_owned().into_any().unbind(),
            position_error: position[0].into_pyobject(py)?.into_any().unbind(),
            rotation_error: rotation[0].into_pyobject(py)?.into_any().unbind(),
            iterations: iterations[0].into_pyobject(py)?.into_any().unbind(),
            restarts: restarts[0].into_pyobject(py)?.into_any().unbind(),
            described,
        });
    };
    let described = format!(
        "{} of {n} poses solved, position error at most {:.3e} m, rotation error at most {:.3e} rad",
        success.iter().filter(|&&s| s).count(),
        worst(&position),
        worst(&rotation)
    );
    let q = Array2::from_shape_vec((n, dof), q)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("internal error in scara: {e}")))?;
    Ok(IkResult {
        q: q.into_pyarray(py).into_any().unbind(),
        success: Array1::from(success).into_pyarray(py).into_any().unbind(),
        position_error: Array1::from(position).into_pyarray(py).into_any().unbind(),
        rotation_error: Array1::from(rotation).into_pyarray(py).into_any().unbind(),
        iterations: Array1::from(iterations).into_pyarray(py).into_any().unbind(),
        restarts: Array1::from(restarts).into_pyarray(py).into_any().unbind(),
        described,
    })
}

/// A count argument (iterations, restarts, a random seed): an int ≥ 0.
fn count(value: i64, name: &str) -> PyResult<usize> {
    usize::try_from(value).map_err(|_| PyValueError::new_err(format!("{name} must be ≥ 0, not {value}")))
}

/// The components a solve aims for, from ``position_only`` and ``mask``.
fn mask_arg(position_only: bool, mask: Option<&Bound<'_, PyAny>>) -> PyResult<[bool; 6]> {
    let Some(mask) = mask.filter(|m| !m.is_none()) else {
        return Ok(if position_only { IkOptions::position_only().mask } else { IkOptions::default().mask });
    };
    if position_only {
        return Err(PyValueError::new_err("give position_only=True or a mask, not both"));
    }
    // Bools, or the 0s and 1s of an integer array.
    let bits = || mask.extract::<Vec<i64>>().ok().filter(|v| v.iter().all(|&b| b == 0 || b == 1));
    let values: Vec<bool> = match mask.extract::<Vec<bool>>() {
        Ok(values) => values,
        Err(_) => bits().map(|v| v.iter().map(|&b| b == 1).collect()).ok_or_else(|| {
            PyTypeError::new_err("mask must be 6 bools: position x, y, z, then rotation about x, y, z (world axes)")
        })?,
    };
    let mask: [bool; 6] = values.as_slice().try_into().map_err(|_| {
        dimension_error(mask.py(), "mask", "(6,): position x, y, z, then rotation about x, y, z", &[values.len()])
    })?;
    if !mask.contains(&true) {
        return Err(PyValueError::new_err("mask keeps no component of the pose: every q would reach it"));
    }
    Ok(mask)
}

/// The time budget of one solve: None, or a number of seconds > 0
/// (infinity, or one too long for a clock, is no budget).
fn timeout_arg(timeout: Option<f64>) -> PyResult<Option<Duration>> {
    match timeout {
        None => Ok(None),
        Some(t) if t > 0.0 => Ok(Duration::try_from_secs_f64(t).ok()),
        Some(t) => Err(PyValueError::new_err(format!("timeout must be None or a number of seconds > 0, not {t}"))),
    }
}

/// How every pose of a call is solved.
struct Solve<'a> {
    frame: Frame,
    options: IkOptions,
    timeout: Option<Duration>,
    /// The poses, 16 values each (row-major 4×4), checked rigid.
    poses: &'a [f64],
    /// One seed for every pose, or one a pose (dof values each).
    seeds: &'a [f64],
    seeds_batched: bool,
    /// Each pose seeded with the previous one's q (the first with the seed).
    path: bool,
}

impl Solve<'_> {
    /// Solves poses `first..` into `out` (dof + [`REPORT`] values a pose).
    /// `previous` holds the q of the pose before, on a path. `Err(None)`:
    /// stopped by a signal, whose exception `watch` keeps.
    fn chunk<const N: usize>(
        &self,
        robot: &Robot<N>,
        scratch: &mut Scratch<N>,
        first: usize,
        out: &mut [f64],
        previous: &Mutex<Option<Vec<f64>>>,
        watch: &Watch,
    ) -> Result<(), Option<CoreError>> {
        let dof = robot.dof();
        let mut seed = [0.0; N];
        for (k, solved) in out.chunks_exact_mut(dof + REPORT).enumerate() {
            let s = first + k;
            let from_previous =
                if self.path { previous.lock().unwrap_or_else(PoisonError::into_inner).clone() } else { None };
            match from_previous {
                Some(q) => seed[..dof].copy_from_slice(&q),
                None => {
                    let from = if self.seeds_batched { s * dof } else { 0 };
                    seed[..dof].copy_from_slice(&self.seeds[from..from + dof]);
                }
            }
            let target = pose_at(self.poses, s)
                .map_err(|_| CoreError::NonFinite { joint: None, quantity: scara_core::Quantity::Target })?;
            let deadline = self.timeout.and_then(|t| Instant::now().checked_add(t));
            // A long solve (a pose out of reach, many restarts) still sees Ctrl-C.
            let stop = || watch.interrupted() || deadline.is_some_and(|d| Instant::now() >= d);
            let (q, report) = solved.split_at_mut(dof);
            let r = inverse_kinematics_into(
                robot,
                &mut scratch.ws,
                self.frame,
                &target,
                &seed[..dof],
                &self.options,
                stop,
                q,
            )?;
            if self.path {
                *previous.lock().unwrap_or_else(PoisonError::into_inner) = Some(q.to_vec());
            }
            report.copy_from_slice(&[
                f64::from(u8::from(r.success)),
                r.position_error,
                r.rotation_error,
                r.iterations as f64,
                r.restarts as f64,
            ]);
        }
        Ok(())
    }
}

/// Where a solve starts and solutions are sorted from when the caller does
/// not say: the middle of each joint's limits, 0 for a joint without them.
fn middle_of_limits(model: &LoadedRobot) -> Vec<f64> {
    let joints = model.robot.joints();
    joints.iter().map(|j| j.limits.middle()).collect()
}

/// Pose `s` of `poses` (16 values each, row-major) as a rigid transform.
fn pose_at(poses: &[f64], s: usize) -> Result<Isometry3<f64>, &'static str> {
    rigid_fault(&poses[16 * s..16 * (s + 1)])
}

#[pymethods]
impl PyRobot {
    /// Inverse kinematics: joint positions q at which ``frame`` reaches
    /// ``pose``, by damped least squares (Sugihara's adaptive damping) with
    /// every step clamped into the joint limits, and random restarts within
    /// them when an attempt stalls. A pose that cannot be reached is no
    /// error: the result says ``success`` False, with the nearest q found.
    ///
    /// Args:
    ///     pose: the frame's world pose, a 4×4 homogeneous transform
    ///         [[R, p], [0, 0, 0, 1]] (p in m, R a rotation to 1e-9), or a
    ///         batch of shape (N, 4, 4); or an object with one as ``.A``
    ///         (spatialmath's ``SE3``).
    ///     frame: the frame to place, as ``jacobian`` names it: None or
    ///         ``"tool"``, a link index, a joint's name, or a URDF link or
    ///         fixed joint such as ``"tool0"``.
    ///     seed: keyword only: where the solve starts, shape (dof,) or, for a
    ///         batch, (N, dof); clamped into the limits. None: the middle of
    ///         each joint's limits (0 for a joint without them).
    ///     position_only: reach the frame's origin alone, any orientation.
    ///     mask: 6 bools, the components of the pose error that count:
    ///         position x, y, z, then rotation about x, y, z (world axes).
    ///         Not with ``position_only``.
    ///     position_tolerance: the largest position error of a solution, m.
    ///     rotation_tolerance: the largest rotation error of a solution, rad.
    ///     max_iterations: steps of each attempt.
    ///     restarts: attempts from random joint positions (within the
    ///         limits) after the one from the seed.
    ///     timeout: seconds one pose's solve may take, or None for no budget.
    ///     random_seed: seed of the restarts' random joint positions: a
    ///         solve is repeatable, and a pose solves to the same q alone or
    ///         in a batch.
    ///     path: for a batch: the poses are an ordered path, each seeded
    ///         with the previous pose's q (the first with ``seed``, which is
    ///         then of shape (dof,)) and solved in order, so that the joints
    ///         move continuously where the poses do.
    ///
    /// Returns:
    ///     IkResult: q of shape (dof,) or (N, dof), always within the joint
    ///     limits (a continuous joint within π of the seed), success, the
    ///     position and rotation errors, iterations and restarts.
    ///
    /// Raises:
    ///     DimensionError: pose not of shape (4, 4) or (N, 4, 4), or seed
    ///         not of shape (dof,) or (N, dof).
    ///     ValueError: a pose that is not a rigid transform, a tolerance or
    ///         timeout that is not > 0, a negative count.
    ///     NumericalError: a seed that is not finite.
    ///     FrameError: the robot has no such frame.
    #[pyo3(signature = (
        pose, frame = None, *, seed = None, position_only = false, mask = None,
        position_tolerance = 1e-6, rotation_tolerance = 1e-6, max_iterations = 100, restarts = 100,
        timeout = None, random_seed = 0, path = false
    ))]
    #[allow(clippy::too_many_arguments)]
    fn ik(
        &self,
        py: Python<'_>,
        pose: &Bound<'_, PyAny>,
        frame: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
        position_only: bool,
        mask: Option<&Bound<'_, PyAny>>,
        position_tolerance: f64,
        rotation_tolerance: f64,
        max_iterations: i64,
        restarts: i64,
        timeout: Option<f64>,
        random_seed: i64,
        path: bool,
    ) -> PyResult<IkResult> {
        let model = self.model();
        let dof = model.robot.dof();
        let options = IkOptions {
            mask: mask_arg(position_only, mask)?,
            position_tolerance,
            rotation_tolerance,
            iterations: count(max_iterations, "max_iterations")?,
            restarts: count(restarts, "restarts")?,
            random_seed: count(random_seed, "random_seed")? as u64,
        };
        options.check().map_err(|e| core_error(py, &e, &model.joint_names))?;
        let timeout = timeout_arg(timeout)?;
        let frame = parse_frame(py, &model, frame)?;

        let poses = state_arg(&homogeneous_matrix(pose)?, "pose", &[4, 4])?;
        let batch = poses.batch;
        let n = batch.unwrap_or(1);
        if path && batch.is_none() {
            return Err(PyValueError::new_err("path=True takes a batch of poses, shape (N, 4, 4)"));
        }
        for (s, m) in poses.values().chunks_exact(16).enumerate() {
            if rigid_fault(m).is_err() {
                let name = if batch.is_some() { format!("pose[{s}]") } else { "pose".to_string() };
                rigid_transform(m, &name)?;
            }
        }

        let middle: Vec<f64>;
        let (seeds, seeds_batched) = match seed.filter(|s| !s.is_none()) {
            None => {
                middle = middle_of_limits(&model);
                (None, false)
            }
            Some(seed) => {
                middle = Vec::new();
                let seeds = state_arg(seed, "seed", &[dof])?;
                let expected = match (batch, path) {
                    (Some(n), false) => format!("({dof},) or ({n}, {dof}), one a pose"),
                    _ => format!("({dof},)"),
                };
                if seeds.batch.is_some() && (seeds.batch != batch || path) {
                    let found = [seeds.batch.unwrap_or(0), dof];
                    return Err(dimension_error(py, "seed", &expected, &found));
                }
                check_finite_argument(py, seeds.values(), "seed", dof, seeds.batch.is_some(), &model.joint_names)?;
                let batched = seeds.batch.is_some();
                (Some(seeds), batched)
            }
        };
        let seeds_values = seeds.as_ref().map_or(&middle[..], |s| s.values());

        let stride = dof + REPORT;
        let what = || format!("the results of {n} poses");
        let mut out = limits::vec_with_capacity(py, what, n * stride)?;
        out.resize(n * stride, 0.0);
        let solve = Solve { frame, options, timeout, poses: poses.values(), seeds: seeds_values, seeds_batched, path };
        let parallel_from = if path { usize::MAX } else { PARALLEL_FROM_IK };
        if batch.is_some_and(|n| n >= parallel_from) {
            warn_thread_cap(py)?;
        }
        let previous = Mutex::new(None);
        let watch = Watch::new();
        let outcome = py.detach(|| {
            catch_unwind(AssertUnwindSafe(|| {
                let between = || if watch.interrupted() { Err(None) } else { Ok(()) };
                on_fitted!(model.fitted(), |robot| {
                    run_chunks(n, &mut out, stride, parallel_from, between, |scratch, first, out| {
                        solve.chunk(robot, scratch, first, out, &previous, &watch)
                    })
                })
            }))
        });
        if let Some(interrupted) = watch.into_error() {
            return Err(interrupted);
        }
        match outcome {
            Ok(Ok(())) => ik_result(py, &out, dof, batch),
            Ok(Err(Some(err))) => Err(core_error(py, &err, &model.joint_names)),
            Ok(Err(None)) => {
                Err(error(py, Kind::Internal, "internal error in scara: a solve stopped".to_string(), &[]))
            }
            Err(payload) => Err(internal_error(py, payload)),
        }
    }

    /// Every analytic solution: all joint positions at which ``frame``
    /// reaches ``pose``, in closed form, for the arms that have one: SCARA
    /// arms (RRP and RRPR, both elbows), six revolute joints with a
    /// spherical wrist (the Puma 560; Pieper's quartic where the first three
    /// joints are in general position), and six revolute joints with joints 1, 2, 3 parallel
    /// (Universal Robots' arms). The family is read off the robot's axes to
    /// 1e-9. Each solution reaches the pose to 1e-9 m and rad by forward
    /// kinematics (an RRP SCARA its position alone) and is within the joint
    /// limits (a joint without limits within π of ``reference``).
    ///
    /// Args:
    ///     pose: the frame's world pose, a 4×4 homogeneous transform (or an
    ///         object with one as ``.A``, spatialmath's ``SE3``).
    ///     frame: as for ``ik``: None or ``"tool"``, or another frame on the
    ///         last link.
    ///     reference: keyword only: the solutions are sorted by their
    ///         distance to it, nearest first; shape (dof,). None: the middle
    ///         of each joint's limits (0 for a joint without them).
    ///
    /// Returns:
    ///     numpy.ndarray: shape (k, dof), k between 0 (out of reach) and 8.
    ///
    /// Raises:
    ///     NotApplicableError: no closed form fits the robot (the message
    ///         says what its geometry lacks), or the frame is not on the
    ///         last link.
    ///     DimensionError: pose not of shape (4, 4), or reference not (dof,).
    ///     ValueError: a pose that is not a rigid transform.
    ///     NumericalError: a reference that is not finite.
    ///     FrameError: the robot has no such frame.
    #[pyo3(signature = (pose, frame = None, *, reference = None))]
    fn ik_all<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
        frame: Option<&Bound<'py, PyAny>>,
        reference: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.model();
        let dof = model.robot.dof();
        let frame = parse_frame(py, &model, frame)?;
        let pose = state_arg(&homogeneous_matrix(pose)?, "pose", &[4, 4])?;
        if let Some(n) = pose.batch {
            return Err(dimension_error(
                py,
                "pose",
                "(4, 4): one pose (its solutions are a (k, dof) array)",
                &[n, 4, 4],
            ));
        }
        let target = rigid_transform(pose.values(), "pose")?;
        let reference = match reference.filter(|r| !r.is_none()) {
            None => middle_of_limits(&model),
            Some(r) => {
                let r = state_arg(r, "reference", &[dof])?;
                if let Some(n) = r.batch {
                    return Err(dimension_error(py, "reference", &format!("({dof},)"), &[n, dof]));
                }
                check_finite_argument(py, r.values(), "reference", dof, false, &model.joint_names)?;
                r.values().to_vec()
            }
        };
        let solutions = on_fitted!(model.fitted(), |robot| {
            let mut rows = [[0.0; _]; MAX_ANALYTIC_SOLUTIONS];
            analytic_ik_into(robot, &mut Workspace::new(), frame, &target, &reference, &mut rows)
                .map(|k| rows[..k].iter().flat_map(|q| q[..dof].iter().copied()).collect::<Vec<f64>>())
        })
        .map_err(|e| core_error(py, &e, &model.joint_names))?;
        let k = solutions.len() / dof;
        let array = Array2::from_shape_vec((k, dof), solutions)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("internal error in scara: {e}")))?;
        Ok(array.into_pyarray(py).into_any())
    }
}

//! Inverse kinematics: joint positions that put a frame at a pose.
//!
//! Damped least squares with Sugihara's adaptive damping (T. Sugihara,
//! "Solvability-unconcerned inverse kinematics by the Levenberg-Marquardt
//! method", IEEE T-RO 27(5), 2011). With e the pose error at q (the position
//! error in m and the rotation vector of ᵗR Rᵀ in rad, both in world
//! coordinates, the components the mask leaves out zeroed), E = ½ eᵀe and J
//! the frame's world-aligned Jacobian (its masked rows zeroed), each step
//! solves
//!
//! ```text
//! (JᵀJ + (E + λ̄) I) Δq = Jᵀ e
//! ```
//!
//! and takes q + Δq, clamped into the joint limits, when it lowers E; when it
//! does not, λ̄ grows tenfold and the step is tried again. Damping that grows
//! with the error keeps far-away steps short and lets the last ones converge
//! as Gauss-Newton does; near a singularity or against a limit λ̄ takes over.
//! An attempt that stalls (λ̄ past 10⁶, or its iterations spent) restarts from
//! a random q within the limits, up to the options' restarts; the attempt
//! whose q came nearest is returned when none succeeds.
//!
//! A joint with position limits never leaves them. A revolute joint without
//! them is continuous: any angle, returned within π of the seed. A prismatic
//! joint without them is unbounded and restarts keep the seed's value.

use nalgebra::{DMatrixViewMut, Isometry3, Matrix3, Matrix4, Rotation3, UnitQuaternion, Vector3, Vector6};

use crate::error::{check_finite_output, Error, Quantity, Result};
use crate::forward::{cholesky_factor, cholesky_substitute};
use crate::kinematics::{jacobian_at_poses, update_poses, Frame, Placement};
use crate::model::{JointType, Robot};
use crate::workspace::Workspace;

/// A step that keeps more than this share of E is slow; this many slow
/// steps in a row, and the attempt has stalled in a local minimum.
const SLOW: f64 = 0.99;
const STALLED: usize = 5;

/// What an inverse-kinematics solve aims for and how hard it tries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions {
    /// Which components of the pose error count, in world coordinates:
    /// position x, y, z, then rotation about x, y, z. All six by default;
    /// [`IkOptions::position_only`] keeps the first three.
    pub mask: [bool; 6],
    /// Largest position error of a solution, m (1e-6 by default).
    pub position_tolerance: f64,
    /// Largest rotation error of a solution, rad (1e-6 by default).
    pub rotation_tolerance: f64,
    /// Steps per attempt (100 by default).
    pub iterations: usize,
    /// Attempts from random joint positions after the one from the seed
    /// (100 by default).
    pub restarts: usize,
    /// Seed of the random restarts, so that a solve can be repeated (0 by default).
    pub random_seed: u64,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            mask: [true; 6],
            position_tolerance: 1e-6,
            rotation_tolerance: 1e-6,
            iterations: 100,
            restarts: 100,
            random_seed: 0,
        }
    }
}

impl IkOptions {
    /// The default options, the frame's origin alone to reach (any rotation).
    pub fn position_only() -> Self {
        IkOptions { mask: [true, true, true, false, false, false], ..IkOptions::default() }
    }

    /// Whether the options are valid, as a solve checks them first: for a
    /// caller that reads them once for many solves.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::NotPositive`] for a tolerance that is
    /// not finite or not > 0.
    pub fn check(&self) -> Result<()> {
        for value in [self.position_tolerance, self.rotation_tolerance] {
            if !value.is_finite() {
                return Err(Error::NonFinite { joint: None, quantity: Quantity::Tolerance });
            }
            if value <= 0.0 {
                return Err(Error::NotPositive { quantity: Quantity::Tolerance, value });
            }
        }
        Ok(())
    }
}

/// How an inverse-kinematics solve ended. The joint positions themselves are
/// written into the caller's slice: the solution, or the nearest q found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkReport {
    /// Whether the frame's pose at the returned q meets both tolerances (on
    /// the masked components). The returned q is within the limits either way.
    pub success: bool,
    /// The position error at the returned q, m (the norm of its masked components).
    pub position_error: f64,
    /// The rotation error at the returned q, rad (the norm of the masked
    /// components of the rotation vector from the frame's rotation to the target's).
    pub rotation_error: f64,
    /// Steps taken, over every attempt.
    pub iterations: usize,
    /// Attempts made after the first.
    pub restarts: usize,
}

/// The rotation vector ω of `r` (exp([ω]ₓ) = r), accurate at every angle.
pub(crate) fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    let quaternion = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let (w, v) =
        if quaternion.w < 0.0 { (-quaternion.w, -quaternion.imag()) } else { (quaternion.w, quaternion.imag()) };
    let s = v.norm();
    if s == 0.0 {
        return Vector3::zeros();
    }
    v * (2.0 * libm::atan2(s, w) / s)
}

/// A target pose as the 4×4 the solvers compare with, refused if not finite.
pub(crate) fn finite_target(target: &Isometry3<f64>) -> Result<Matrix4<f64>> {
    let target = target.to_homogeneous();
    if target.iter().any(|x| !x.is_finite()) {
        return Err(Error::NonFinite { joint: None, quantity: Quantity::Target });
    }
    Ok(target)
}

/// The masked pose error e of `pose` against `target`: ᵗp − p, then the rotation vector of ᵗR Rᵀ.
pub(crate) fn pose_error(target: &Matrix4<f64>, pose: &Matrix4<f64>, mask: &[bool; 6]) -> Vector6<f64> {
    let position = target.fixed_view::<3, 1>(0, 3) - pose.fixed_view::<3, 1>(0, 3);
    let rotation = rotation_vector(&(target.fixed_view::<3, 3>(0, 0) * pose.fixed_view::<3, 3>(0, 0).transpose()));
    let mut e = Vector6::new(position.x, position.y, position.z, rotation.x, rotation.y, rotation.z);
    for (value, &counts) in e.iter_mut().zip(mask) {
        if !counts {
            *value = 0.0;
        }
    }
    e
}

/// The position and rotation error norms of e.
pub(crate) fn error_norms(e: &Vector6<f64>) -> (f64, f64) {
    (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm())
}

/// SplitMix64: the restarts' random numbers, uniform in [0, 1).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Joint i's position limits, if it has them.
pub(crate) fn limits<const N: usize>(robot: &Robot<N>, i: usize) -> Option<[f64; 2]> {
    robot.joints()[i].limits.position
}

/// x clamped into joint i's limits.
fn clamp<const N: usize>(robot: &Robot<N>, i: usize, x: f64) -> f64 {
    limits(robot, i).map_or(x, |[lower, upper]| x.clamp(lower, upper))
}

/// Inverse kinematics without allocation: joint positions q (into `q`, dof
/// long) at which `frame` reaches `target`, a world pose, within the options'
/// tolerances on the components their mask keeps, starting from `seed`
/// (clamped into the limits). `stop` is asked before every step and ends
/// the solve when it returns true: a time budget where there is a clock.
///
/// # Examples
///
/// ```
/// use scara_core::{frame_pose_into, inverse_kinematics_into, robots, Frame, IkOptions, Robot, Workspace};
///
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// // A pose the arm reaches: the tool's at some q.
/// let target = frame_pose_into(&robot, &mut ws, &[0.3, -0.5, 0.8, 0.2, 0.6, -0.4], Frame::Tool)?;
/// let target = scara_core::nalgebra::try_convert(target).expect("a rigid transform");
/// let mut q = [0.0; 6];
/// let report =
///     inverse_kinematics_into(&robot, &mut ws, Frame::Tool, &target, &[0.0; 6], &IkOptions::default(), || false, &mut q)?;
/// assert!(report.success);
/// let reached = frame_pose_into(&robot, &mut ws, &q, Frame::Tool)?;
/// assert!((reached.fixed_view::<3, 1>(0, 3) - target.translation.vector).norm() <= 1e-6);
/// # Ok::<(), scara_core::Error>(())
/// ```
///
/// # Errors
/// [`Error::DimensionMismatch`] if `seed` or `q` is not dof long,
/// [`Error::NonFinite`] for a seed or target that is not finite or a
/// tolerance that is not, [`Error::NotPositive`] for a tolerance ≤ 0, and
/// [`Error::NoSuchFrame`]. An unreachable target is no error: the report
/// says `success: false`.
#[allow(clippy::too_many_arguments)]
pub fn inverse_kinematics_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    frame: Frame,
    target: &Isometry3<f64>,
    seed: &[f64],
    options: &IkOptions,
    mut stop: impl FnMut() -> bool,
    q: &mut [f64],
) -> Result<IkReport> {
    let n = robot.dof();
    robot.check_len(Quantity::Position, seed.len())?;
    robot.check_len(Quantity::Output, q.len())?;
    check_finite_output(Quantity::Position, seed, n)?;
    let target = finite_target(target)?;
    options.check()?;
    let placement = Placement::new(robot, frame)?;
    let error_at = |ws: &mut Workspace<N>, q: &[f64]| {
        update_poses(robot, ws, q);
        pose_error(&target, &placement.pose(&ws.poses), &options.mask)
    };

    let mut random = Random(options.random_seed);
    let (mut current, mut trial, mut step) = ([0.0; N], [0.0; N], [0.0; N]);
    let mut jacobian = [[0.0; 6]; N];
    let mut best = f64::INFINITY;
    let mut report = IkReport { success: false, position_error: 0.0, rotation_error: 0.0, iterations: 0, restarts: 0 };
    let met = |e: &Vector6<f64>| {
        let (position, rotation) = error_norms(e);
        position <= options.position_tolerance && rotation <= options.rotation_tolerance
    };
    // Until an attempt comes nearer, the answer is the seed within the limits.
    for i in 0..n {
        q[i] = clamp(robot, i, seed[i]);
    }
    let mut stopped = false;
    for attempt in 0..=options.restarts {
        for i in 0..n {
            current[i] = match (attempt, limits(robot, i), robot.joints()[i].kind) {
                (0, ..) => clamp(robot, i, seed[i]),
                (_, Some([lower, upper]), _) => lower + (upper - lower) * random.next(),
                (_, None, JointType::Revolute) => seed[i] + core::f64::consts::PI * (2.0 * random.next() - 1.0),
                (_, None, JointType::Prismatic) => seed[i],
            };
        }
        report.restarts = attempt;
        let mut e = error_at(ws, &current[..n]);
        let mut energy = 0.5 * e.norm_squared();
        if !energy.is_finite() {
            // A start whose pose overflows (a joint without limits seeded near f64's range): no step from it.
            continue;
        }
        let (mut bias, mut slow) = (1e-3, 0);
        for _ in 0..options.iterations {
            stopped = stop();
            if met(&e) || stopped {
                break;
            }
            report.iterations += 1;
            // The poses in `ws` are current's: its first pose or its last accepted trial's.
            let view = DMatrixViewMut::from_slice(&mut jacobian.as_flattened_mut()[..6 * n], 6, n);
            jacobian_at_poses(robot, ws, &placement, view);
            for column in &mut jacobian[..n] {
                for (value, &counts) in column.iter_mut().zip(&options.mask) {
                    if !counts {
                        *value = 0.0;
                    }
                }
            }
            // λ̄ grows until a step lowers E; past 10⁶ the attempt has stalled.
            while bias <= 1e6 {
                for i in 0..n {
                    for j in 0..=i {
                        let dot: f64 = jacobian[i].iter().zip(&jacobian[j]).map(|(a, b)| a * b).sum();
                        ws.mass[i][j] = dot + if i == j { energy + bias } else { 0.0 };
                    }
                    step[i] = jacobian[i].iter().zip(e.iter()).map(|(a, b)| a * b).sum();
                }
                cholesky_factor(&mut ws.mass, n)?;
                cholesky_substitute(&ws.mass, &mut step[..n], n);
                for i in 0..n {
                    trial[i] = clamp(robot, i, current[i] + step[i]);
                }
                let e_trial = error_at(ws, &trial[..n]);
                let energy_trial = 0.5 * e_trial.norm_squared();
                if energy_trial < energy {
                    slow = if energy_trial > SLOW * energy { slow + 1 } else { 0 };
                    (current, e, energy) = (trial, e_trial, energy_trial);
                    bias = (bias * 0.1).max(1e-9);
                    break;
                }
                bias *= 10.0;
            }
            if bias > 1e6 || slow == STALLED {
                break;
            }
        }
        // An attempt's E only falls: its last q is its nearest.
        if energy < best || met(&e) {
            best = energy;
            q.copy_from_slice(&current[..n]);
        }
        if met(&e) || stopped {
            break;
        }
    }

    // Continuous joints within π of the seed; then the report of what q reaches.
    for i in 0..n {
        if limits(robot, i).is_none() && robot.joints()[i].kind == JointType::Revolute {
            let turns = libm::round((q[i] - seed[i]) / core::f64::consts::TAU);
            q[i] -= turns * core::f64::consts::TAU;
        }
    }
    let e = error_at(ws, q);
    (report.position_error, report.rotation_error) = error_norms(&e);
    report.success = met(&e) && (0..n).all(|i| clamp(robot, i, q[i]) == q[i]);
    Ok(report)
}

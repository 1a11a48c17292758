//! Forward simulation: forward dynamics integrated in time, one step
//! function per integrator.

use super::{positive, TimeGrid, TorqueInput};
use crate::aba::aba_into;
use crate::error::{Error, Quantity, Result};
use crate::forward::forward_dynamics_into;
use crate::friction::Friction;
use crate::model::Robot;
use crate::state::State;
use crate::workspace::Workspace;

/// How forward dynamics is integrated in time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classical fixed-step Runge-Kutta of order 4.
    Rk4,
    /// Fixed-step semi-implicit (symplectic) Euler: q̇ first, then q with the new q̇.
    SemiImplicitEuler,
    /// Adaptive Dormand-Prince 5(4), steps chosen to meet the tolerances and
    /// to land on every output time.
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance, rad or m (and per second for velocities).
        atol: f64,
    },
}

impl Integrator {
    /// The most steps (accepted and rejected) the adaptive integrator takes
    /// per output interval of a grid, and at least [`Integrator::MIN_STEP_BUDGET`]
    /// in all: a stiff robot stops with [`Error::TooManySteps`] instead of
    /// running for hours.
    pub const STEPS_PER_SAMPLE: usize = 1000;
    /// The fewest steps a run of the adaptive integrator may take before it stops.
    pub const MIN_STEP_BUDGET: usize = 100_000;

    /// The relative tolerance of Dormand-Prince unless told otherwise (CLI and Python).
    pub const DEFAULT_RTOL: f64 = 1e-8;
    /// The absolute tolerance of Dormand-Prince unless told otherwise (CLI and Python).
    pub const DEFAULT_ATOL: f64 = 1e-10;
}

/// One sample of a forward simulation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForwardSample<'a> {
    /// Time, s.
    pub t: f64,
    /// q reached.
    pub q: &'a [f64],
    /// q̇ reached.
    pub qd: &'a [f64],
    /// q̈ that the applied torque gives at (t, q, q̇).
    pub qdd: &'a [f64],
    /// τ applied at (t, q, q̇).
    pub tau: &'a [f64],
}

/// What a forward simulation did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ForwardStats {
    /// Steps taken (accepted, for the adaptive integrator).
    pub steps: usize,
    /// Steps rejected by the adaptive integrator.
    pub rejected: usize,
    /// Evaluations of forward dynamics.
    pub evaluations: usize,
}

/// A point (q, q̇) of the phase space of up to N joints, or its derivative (q̇, q̈).
#[derive(Clone, Copy, Debug)]
struct Phase<const N: usize> {
    q: [f64; N],
    qd: [f64; N],
}

impl<const N: usize> Phase<N> {
    const ZERO: Self = Phase { q: [0.0; N], qd: [0.0; N] };

    /// Whether the first n entries of q and q̇ are all finite.
    fn is_finite(&self, n: usize) -> bool {
        self.q[..n].iter().chain(&self.qd[..n]).all(|v| v.is_finite())
    }

    /// Entry i of the 2n-vector (q, q̇).
    fn get(&self, i: usize, n: usize) -> f64 {
        if i < n {
            self.q[i]
        } else {
            self.qd[i - n]
        }
    }
}

/// y + h Σ bⱼ kⱼ, into out.
fn combine<const N: usize>(out: &mut Phase<N>, n: usize, y: &Phase<N>, h: f64, terms: &[(f64, &Phase<N>)]) {
    for i in 0..n {
        out.q[i] = y.q[i] + h * terms.iter().map(|(b, k)| b * k.q[i]).sum::<f64>();
        out.qd[i] = y.qd[i] + h * terms.iter().map(|(b, k)| b * k.qd[i]).sum::<f64>();
    }
}

/// The algorithm a forward simulation computes q̈ by; the same q̈ to rounding.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ForwardDynamics {
    /// The faster of the two for the robot's size, as measured by
    /// `cargo bench -p scara-benches --bench derivatives` (`aba/…` against
    /// `forward_dynamics_crba/…`): CRBA and Cholesky up to six joints, the
    /// articulated-body algorithm from seven.
    #[default]
    Fastest,
    /// The composite-rigid-body mass matrix and a Cholesky solve,
    /// [`forward_dynamics_into`](crate::forward_dynamics_into), O(dof³).
    Crba,
    /// The articulated-body algorithm, [`aba_into`](crate::aba_into), O(dof).
    Aba,
}

impl ForwardDynamics {
    /// The most joints for which [`ForwardDynamics::Fastest`] is CRBA.
    pub const CRBA_UP_TO: usize = 6;

    /// Crba or Aba: what this choice is for a robot of `dof` joints.
    pub fn for_dof(self, dof: usize) -> Self {
        match self {
            ForwardDynamics::Fastest if dof <= Self::CRBA_UP_TO => ForwardDynamics::Crba,
            ForwardDynamics::Fastest => ForwardDynamics::Aba,
            chosen => chosen,
        }
    }
}

/// The state derivative (q̇, q̈) of a robot under a torque input.
struct Dynamics<'r, 'i, const N: usize, I> {
    robot: &'r Robot<N>,
    input: &'i mut I,
    friction: Friction,
    /// Crba or Aba.
    method: ForwardDynamics,
    evaluations: usize,
    /// The largest |q| or |q̇| of any state evaluated so far.
    reach: f64,
}

/// How many times its start (at least 1) a state may grow before a fault of
/// the model at it is taken for the integration's divergence.
const DIVERGED_GROWTH: f64 = 1e6;

impl<const N: usize, I: TorqueInput<N>> Dynamics<'_, '_, N, I> {
    /// q̈ and τ at (t, q, q̇).
    fn accelerate(
        &mut self,
        ws: &mut Workspace<N>,
        t: f64,
        state: &State<'_>,
        qdd: &mut [f64],
        tau: &mut [f64],
    ) -> Result<()> {
        self.evaluations += 1;
        self.reach = state.q.iter().chain(state.qd).fold(self.reach, |m, v| m.max(v.abs()));
        self.input.torque(ws, t, state, tau)?;
        match self.method {
            ForwardDynamics::Aba => aba_into(self.robot, ws, state, tau, self.friction, qdd),
            _ => forward_dynamics_into(self.robot, ws, state, tau, self.friction, qdd),
        }
    }

    /// The derivative of y = (q, q̇) at t.
    fn derivative(&mut self, ws: &mut Workspace<N>, t: f64, y: &Phase<N>) -> Result<Phase<N>> {
        let n = self.robot.dof();
        let (mut dy, mut tau) = (Phase::ZERO, [0.0; N]);
        dy.q[..n].copy_from_slice(&y.qd[..n]);
        self.accelerate(ws, t, &State::new(&y.q[..n], &y.qd[..n]), &mut dy.qd[..n], &mut tau[..n])?;
        Ok(dy)
    }
}

/// The Dormand-Prince 5(4) tableau: nodes c and stages a (the last row is
/// also the 5th-order weights: first same as last), and the error weights
/// b − b̂.
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
const DP_E: [f64; 7] =
    [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

/// One RK4 step of length h from (t, y).
fn rk4_step<const N: usize, I: TorqueInput<N>>(
    f: &mut Dynamics<'_, '_, N, I>,
    ws: &mut Workspace<N>,
    t: f64,
    h: f64,
    y: &Phase<N>,
) -> Result<Phase<N>> {
    let n = f.robot.dof();
    let mut trial = Phase::ZERO;
    let k1 = f.derivative(ws, t, y)?;
    combine(&mut trial, n, y, h / 2.0, &[(1.0, &k1)]);
    let k2 = f.derivative(ws, t + h / 2.0, &trial)?;
    combine(&mut trial, n, y, h / 2.0, &[(1.0, &k2)]);
    let k3 = f.derivative(ws, t + h / 2.0, &trial)?;
    combine(&mut trial, n, y, h, &[(1.0, &k3)]);
    let k4 = f.derivative(ws, t + h, &trial)?;
    combine(&mut trial, n, y, h, &[(1.0 / 6.0, &k1), (1.0 / 3.0, &k2), (1.0 / 3.0, &k3), (1.0 / 6.0, &k4)]);
    Ok(trial)
}

/// One semi-implicit Euler step of length h from (t, y): q̇ first, then q with the new q̇.
fn semi_implicit_euler_step<const N: usize, I: TorqueInput<N>>(
    f: &mut Dynamics<'_, '_, N, I>,
    ws: &mut Workspace<N>,
    t: f64,
    h: f64,
    y: &Phase<N>,
) -> Result<Phase<N>> {
    let n = f.robot.dof();
    let mut next = *y;
    let dy = f.derivative(ws, t, y)?;
    for i in 0..n {
        next.qd[i] += h * dy.qd[i];
        next.q[i] += h * next.qd[i];
    }
    Ok(next)
}

/// One Dormand-Prince 5(4) trial step of length h from (t, y): the 5th-order
/// state and its error estimate in the RMS norm scaled by the tolerances
/// (≤ 1 to accept).
#[allow(clippy::too_many_arguments)]
fn dormand_prince_step<const N: usize, I: TorqueInput<N>>(
    f: &mut Dynamics<'_, '_, N, I>,
    ws: &mut Workspace<N>,
    t: f64,
    h: f64,
    y: &Phase<N>,
    rtol: f64,
    atol: f64,
) -> Result<(Phase<N>, f64)> {
    let n = f.robot.dof();
    let mut k = [Phase::ZERO; 7];
    let mut trial = Phase::ZERO;
    k[0] = f.derivative(ws, t, y)?;
    for s in 1..7 {
        let terms: [(f64, &Phase<N>); 6] = core::array::from_fn(|j| (DP_A[s][j], &k[j]));
        combine(&mut trial, n, y, h, &terms[..s]);
        k[s] = f.derivative(ws, t + DP_C[s] * h, &trial)?;
    }
    let mut sum = 0.0;
    for i in 0..2 * n {
        let e = h * k.iter().zip(DP_E).map(|(k, w)| w * k.get(i, n)).sum::<f64>();
        let scale = atol + rtol * y.get(i, n).abs().max(trial.get(i, n).abs());
        sum += (e / scale) * (e / scale);
    }
    Ok((trial, nalgebra::ComplexField::sqrt(sum / (2 * n) as f64)))
}

/// A fixed step's result, or [`Error::Diverged`] where the step from t of
/// length h left the finite numbers (a stage or the state reached NaN or
/// infinity), or where the mass matrix turned singular at a state that had
/// `grown` by orders of magnitude: the model was sound where the run began,
/// and rounding at 10⁹ m or rad is the integration's doing, not the model's.
fn finite_step<const N: usize>(step: Result<Phase<N>>, n: usize, t: f64, h: f64, grown: bool) -> Result<Phase<N>> {
    match step {
        Ok(y) if y.is_finite(n) => Ok(y),
        Ok(_) | Err(Error::NonFinite { .. }) => Err(Error::Diverged { t, step: h }),
        Err(Error::SingularMassMatrix { .. }) if grown => Err(Error::Diverged { t, step: h }),
        Err(e) => Err(e),
    }
}

/// Forward simulation: integrates q̈ = D⁻¹(τ − h − g − friction) from the
/// state `initial` (q₀, q̇₀) at the grid's start, under `input`, and hands `sink` the state at every
/// grid time. The fixed-step integrators step by the grid's dt; the adaptive
/// one chooses its steps and lands on every grid time. q̈ is computed by
/// [`ForwardDynamics::Fastest`]; [`forward_by`] takes the algorithm.
///
/// # Errors
/// [`Error::NonFinite`] for an initial state or torque that is not finite;
/// [`Error::Diverged`] when the state stops being finite (the time and step
/// size are in the error); [`Error::StepTooSmall`] when the adaptive
/// integrator cannot meet its tolerances, [`Error::TooManySteps`] when it
/// would take more steps than its budget; the errors of forward dynamics.
///
/// # Examples
///
/// ```
/// use scara_core::simulate::{forward, Integrator, TimeGrid, ZeroTorque};
/// use scara_core::{robots, Friction, Robot, State, Workspace};
///
/// // The seed's SCARA let go at rest: the arms stay, the quill falls freely,
/// // q₃ = 0.5 m + ½ g t² (its axis points down), which RK4 follows exactly.
/// let robot: Robot<3> = robots::seed_scara();
/// let grid = TimeGrid::new(1.0, 0.01)?;
/// let start = State::new(&[0.0, 0.0, 0.5], &[0.0; 3]);
/// let mut last = [0.0; 3];
/// forward(&robot, &mut Workspace::new(), &mut ZeroTorque, &start, grid, Integrator::Rk4, Friction::Included, |s| {
///     last.copy_from_slice(s.q);
///     Ok(())
/// })?;
/// assert!(last[0].abs() < 1e-12 && last[1].abs() < 1e-12);
/// assert!((last[2] - (0.5 + 0.5 * 9.81)).abs() < 1e-9);
/// # Ok::<(), scara_core::Error>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn forward<const N: usize, I: TorqueInput<N>>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    input: &mut I,
    initial: &State<'_>,
    grid: TimeGrid,
    integrator: Integrator,
    friction: Friction,
    sink: impl FnMut(&ForwardSample<'_>) -> Result<()>,
) -> Result<ForwardStats> {
    forward_by(robot, ws, input, initial, grid, integrator, friction, ForwardDynamics::Fastest, sink)
}

/// [`forward`], with q̈ computed by `method`.
///
/// # Errors
/// As [`forward`].
#[allow(clippy::too_many_arguments)]
pub fn forward_by<const N: usize, I: TorqueInput<N>>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    input: &mut I,
    initial: &State<'_>,
    grid: TimeGrid,
    integrator: Integrator,
    friction: Friction,
    method: ForwardDynamics,
    mut sink: impl FnMut(&ForwardSample<'_>) -> Result<()>,
) -> Result<ForwardStats> {
    let n = robot.dof();
    initial.check(robot)?;
    let State { q: q0, qd: qd0 } = *initial;
    if let Integrator::DormandPrince { rtol, atol } = integrator {
        positive(Quantity::Tolerance, rtol)?;
        positive(Quantity::Tolerance, atol)?;
    }
    let mut f = Dynamics { robot, input, friction, method: method.for_dof(n), evaluations: 0, reach: 0.0 };
    let start = q0.iter().chain(qd0).fold(1.0_f64, |m, v| m.max(v.abs()));
    let grown = |f: &Dynamics<'_, '_, N, I>| f.reach > DIVERGED_GROWTH * start;
    let mut stats = ForwardStats::default();
    let mut y = Phase::ZERO;
    y.q[..n].copy_from_slice(q0);
    y.qd[..n].copy_from_slice(qd0);
    let (mut qdd, mut tau) = ([0.0; N], [0.0; N]);
    let (mut t, mut h) = (grid.start, grid.dt);
    let budget = grid.steps.saturating_mul(Integrator::STEPS_PER_SAMPLE).max(Integrator::MIN_STEP_BUDGET);
    for step in 0..=grid.steps {
        let t_out = grid.time(step);
        while t < t_out {
            match integrator {
                Integrator::Rk4 => {
                    // The step is told as the grid's, not as its rounding.
                    let stepped = rk4_step(&mut f, ws, t, t_out - t, &y);
                    y = finite_step(stepped, n, t, grid.dt, grown(&f))?;
                    t = t_out;
                    stats.steps += 1;
                }
                Integrator::SemiImplicitEuler => {
                    let stepped = semi_implicit_euler_step(&mut f, ws, t, t_out - t, &y);
                    y = finite_step(stepped, n, t, grid.dt, grown(&f))?;
                    t = t_out;
                    stats.steps += 1;
                }
                Integrator::DormandPrince { rtol, atol } => {
                    if stats.steps + stats.rejected >= budget {
                        return Err(Error::TooManySteps { t, steps: stats.steps + stats.rejected });
                    }
                    h = h.min(t_out - t);
                    // A trial that leaves the finite numbers (or whose stages reach
                    // states where D(q) is numerically singular: a trial is not yet the
                    // motion) is rejected like one too inaccurate, and the step shrinks
                    // as far as it may. An accepted state's faults are told at its sample.
                    let error = match dormand_prince_step(&mut f, ws, t, h, &y, rtol, atol) {
                        Ok((trial, error)) if trial.is_finite(n) => {
                            // A finite trial whose error estimate overflowed (tolerances
                            // near zero) is only too inaccurate, not diverged.
                            let error = if error.is_finite() { error } else { f64::MAX };
                            if error <= 1.0 {
                                let reached = t + h;
                                y = trial;
                                t = if t_out - reached <= 1e-12 * t_out.abs().max(1.0) { t_out } else { reached };
                                stats.steps += 1;
                            } else {
                                stats.rejected += 1;
                            }
                            error
                        }
                        Ok(_) | Err(Error::NonFinite { .. } | Error::SingularMassMatrix { .. }) => {
                            stats.rejected += 1;
                            f64::INFINITY
                        }
                        Err(e) => return Err(e),
                    };
                    let factor = if error == 0.0 {
                        5.0
                    } else if error.is_finite() {
                        0.9 * nalgebra::ComplexField::powf(error, -0.2)
                    } else {
                        0.2
                    };
                    h *= factor.clamp(0.2, 5.0);
                    if h <= 1e-12 * t.abs().max(1.0) {
                        return Err(if error.is_finite() {
                            Error::StepTooSmall { t, step: h }
                        } else {
                            Error::Diverged { t, step: h }
                        });
                    }
                }
            }
        }
        let at = f.accelerate(ws, t, &State::new(&y.q[..n], &y.qd[..n]), &mut qdd[..n], &mut tau[..n]);
        match at {
            // The first sample is the initial state: its faults are the caller's.
            Err(Error::NonFinite { .. }) if step > 0 => return Err(Error::Diverged { t, step: h }),
            Err(Error::SingularMassMatrix { .. }) if step > 0 && grown(&f) => {
                return Err(Error::Diverged { t, step: h })
            }
            at => at?,
        }
        sink(&ForwardSample { t, q: &y.q[..n], qd: &y.qd[..n], qdd: &qdd[..n], tau: &tau[..n] })?;
    }
    stats.evaluations = f.evaluations;
    Ok(stats)
}

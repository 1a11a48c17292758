//! Motion over time, both ways: a prescribed motion to the torques that
//! drive it (as a multibody simulator records them), and torques to the
//! motion they cause (forward dynamics integrated in time). Nothing here
//! allocates: samples are handed to a caller's closure as they are made.

use crate::closed_form::{closed_form_into, ScaraParameters};
use crate::drivetrain::Drivetrain;
use crate::error::{Error, Quantity, Result};
use crate::forward::forward_dynamics_into;
use crate::lagrange::lagrange_into;
use crate::model::{check_len, Robot};
use crate::motion::{check_times, evaluate, locate, segment, Interpolation, Motion};
use crate::rnea::rnea_into;
use crate::workspace::Workspace;

/// Evenly spaced sample times t₀ + k·dt, k = 0…steps, covering a duration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeGrid {
    /// First time, s.
    pub start: f64,
    /// Spacing, s.
    pub dt: f64,
    /// Number of intervals; there are steps + 1 samples.
    pub steps: usize,
}

impl TimeGrid {
    /// The most samples a grid may have: 10⁸, some gigabytes of output.
    pub const MAX_SAMPLES: usize = 100_000_000;

    /// Samples every `dt` from 0 to `duration` (s), both ends included; the
    /// duration is rounded to a whole number of steps.
    ///
    /// # Errors
    /// [`Error::NotPositive`] for a dt that is not positive and finite or a
    /// negative or infinite duration; [`Error::TooManySamples`] past
    /// [`TimeGrid::MAX_SAMPLES`].
    pub fn new(duration: f64, dt: f64) -> Result<Self> {
        positive(Quantity::Step, dt)?;
        if !(duration >= 0.0 && duration.is_finite()) {
            return Err(Error::NotPositive { quantity: Quantity::Time, value: duration });
        }
        let steps = libm::floor(duration / dt + 0.5);
        if steps + 1.0 > Self::MAX_SAMPLES as f64 {
            return Err(Error::TooManySamples { samples: steps + 1.0, limit: Self::MAX_SAMPLES });
        }
        Ok(TimeGrid { start: 0.0, dt, steps: steps as usize })
    }

    /// The number of samples, steps + 1.
    pub fn samples(&self) -> usize {
        self.steps + 1
    }

    /// The k-th time.
    pub fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.dt
    }
}

fn positive(quantity: Quantity, value: f64) -> Result<()> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(Error::NotPositive { quantity, value })
    }
}

/// One sample of a prescribed motion and the torques that drive it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrescribedSample<'a> {
    /// Time, s.
    pub t: f64,
    /// q, q̇, q̈ of the motion.
    pub q: &'a [f64],
    /// q̇.
    pub qd: &'a [f64],
    /// q̈.
    pub qdd: &'a [f64],
    /// τ by Recursive Newton-Euler.
    pub rnea: &'a [f64],
    /// τ by Euler-Lagrange.
    pub lagrange: &'a [f64],
    /// τ by the SCARA closed form, where it applies.
    pub closed_form: Option<&'a [f64]>,
}

/// Inverse dynamics along a prescribed motion: at every time of `grid`,
/// the motion's (q, q̇, q̈) and τ by every method that applies, handed to
/// `sink`. The closed form is computed for robots of the seed SCARA's shape.
pub fn prescribed<const N: usize, M: Motion>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    motion: &M,
    grid: TimeGrid,
    drivetrain: Drivetrain,
    mut sink: impl FnMut(&PrescribedSample<'_>) -> Result<()>,
) -> Result<()> {
    let n = robot.dof();
    check_len(Quantity::Position, n, motion.dof())?;
    let scara = ScaraParameters::from_robot(robot).is_ok();
    let ([mut q, mut qd, mut qdd], [mut by_rnea, mut by_lagrange, mut by_closed_form]) = ([[0.0; N]; 3], [[0.0; N]; 3]);
    for k in 0..=grid.steps {
        let t = grid.time(k);
        motion.sample(t, &mut q[..n], &mut qd[..n], &mut qdd[..n]);
        let (q, qd, qdd) = (&q[..n], &qd[..n], &qdd[..n]);
        rnea_into(robot, ws, q, qd, qdd, drivetrain, &mut by_rnea[..n])?;
        lagrange_into(robot, ws, q, qd, qdd, drivetrain, &mut by_lagrange[..n])?;
        if scara {
            closed_form_into(robot, q, qd, qdd, drivetrain, &mut by_closed_form[..n])?;
        }
        sink(&PrescribedSample {
            t,
            q,
            qd,
            qdd,
            rnea: &by_rnea[..n],
            lagrange: &by_lagrange[..n],
            closed_form: scara.then_some(&by_closed_form[..n]),
        })?;
    }
    Ok(())
}

/// The torques and forces applied to a robot, as a function of (t, q, q̇).
pub trait TorqueInput<const N: usize> {
    /// Writes τ (N·m or N, length dof) at time `t` (s) and state (q, q̇).
    fn torque(&mut self, ws: &mut Workspace<N>, t: f64, q: &[f64], qd: &[f64], tau: &mut [f64]) -> Result<()>;
}

/// No torque: the robot falls and swings under gravity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ZeroTorque;

impl<const N: usize> TorqueInput<N> for ZeroTorque {
    fn torque(&mut self, _: &mut Workspace<N>, _: f64, _: &[f64], _: &[f64], tau: &mut [f64]) -> Result<()> {
        tau.fill(0.0);
        Ok(())
    }
}

/// The same torque at all times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantTorque<'a>(pub &'a [f64]);

impl<const N: usize> TorqueInput<N> for ConstantTorque<'_> {
    fn torque(&mut self, _: &mut Workspace<N>, _: f64, _: &[f64], _: &[f64], tau: &mut [f64]) -> Result<()> {
        check_len(Quantity::Torque, tau.len(), self.0.len())?;
        tau.copy_from_slice(self.0);
        Ok(())
    }
}

/// A recorded torque series, one row of dof values per time (row-major),
/// joined by cubic Hermite segments whose slopes are the series' finite
/// differences; held at the ends outside the recorded span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecordedTorque<'a> {
    times: &'a [f64],
    tau: &'a [f64],
}

impl<'a> RecordedTorque<'a> {
    /// Checks that the times increase and that `tau` has one row per time.
    pub fn new(dof: usize, times: &'a [f64], tau: &'a [f64]) -> Result<Self> {
        check_times(times)?;
        check_len(Quantity::Torque, times.len() * dof, tau.len())?;
        Ok(RecordedTorque { times, tau })
    }

    fn slope(&self, k: usize, i: usize, dof: usize) -> f64 {
        let (before, after) = (k.saturating_sub(1), (k + 1).min(self.times.len() - 1));
        (self.tau[after * dof + i] - self.tau[before * dof + i]) / (self.times[after] - self.times[before])
    }
}

impl<const N: usize> TorqueInput<N> for RecordedTorque<'_> {
    fn torque(&mut self, _: &mut Workspace<N>, t: f64, _: &[f64], _: &[f64], tau: &mut [f64]) -> Result<()> {
        let dof = tau.len();
        let (k, t, _) = locate(self.times, t);
        let span = self.times[k + 1] - self.times[k];
        for (i, tau_i) in tau.iter_mut().enumerate() {
            let start = [self.tau[k * dof + i], self.slope(k, i, dof), 0.0];
            let end = [self.tau[(k + 1) * dof + i], self.slope(k + 1, i, dof), 0.0];
            *tau_i = evaluate(&segment(Interpolation::Cubic, span, start, end), t - self.times[k])[0];
        }
        Ok(())
    }
}

/// Computed-torque control tracking a prescribed motion with a model of the
/// robot (which may differ from the robot simulated):
/// τ = inverse dynamics of q̈_d + K_d (q̇_d − q̇) + K_p (q_d − q).
#[derive(Clone, Debug)]
pub struct ComputedTorque<'a, const N: usize, M: Motion> {
    /// The controller's model of the robot.
    pub model: &'a Robot<N>,
    /// The motion to track.
    pub motion: M,
    /// Position gains K_p, 1/s² (one per joint).
    pub kp: &'a [f64],
    /// Velocity gains K_d, 1/s (one per joint).
    pub kd: &'a [f64],
}

impl<const N: usize, M: Motion> TorqueInput<N> for ComputedTorque<'_, N, M> {
    fn torque(&mut self, ws: &mut Workspace<N>, t: f64, q: &[f64], qd: &[f64], tau: &mut [f64]) -> Result<()> {
        let n = self.model.dof();
        check_len(Quantity::Gain, n, self.kp.len())?;
        check_len(Quantity::Gain, n, self.kd.len())?;
        let ([mut q_d, mut qd_d, mut qdd_d], mut command) = ([[0.0; N]; 3], [0.0; N]);
        self.motion.sample(t, &mut q_d[..n], &mut qd_d[..n], &mut qdd_d[..n]);
        for i in 0..n {
            command[i] = qdd_d[i] + self.kd[i] * (qd_d[i] - qd[i]) + self.kp[i] * (q_d[i] - q[i]);
        }
        rnea_into(self.model, ws, q, qd, &command[..n], Drivetrain::Included, tau)
    }
}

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

/// A state (q, q̇) of up to N joints, or its derivative (q̇, q̈).
#[derive(Clone, Copy, Debug)]
struct State<const N: usize> {
    q: [f64; N],
    qd: [f64; N],
}

impl<const N: usize> State<N> {
    const ZERO: Self = State { q: [0.0; N], qd: [0.0; N] };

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
fn combine<const N: usize>(out: &mut State<N>, n: usize, y: &State<N>, h: f64, terms: &[(f64, &State<N>)]) {
    for i in 0..n {
        out.q[i] = y.q[i] + h * terms.iter().map(|(b, k)| b * k.q[i]).sum::<f64>();
        out.qd[i] = y.qd[i] + h * terms.iter().map(|(b, k)| b * k.qd[i]).sum::<f64>();
    }
}

/// The state derivative (q̇, q̈) of a robot under a torque input.
struct Dynamics<'r, 'i, const N: usize, I> {
    robot: &'r Robot<N>,
    input: &'i mut I,
    drivetrain: Drivetrain,
    evaluations: usize,
}

impl<const N: usize, I: TorqueInput<N>> Dynamics<'_, '_, N, I> {
    /// q̈ and τ at (t, q, q̇).
    fn accelerate(
        &mut self,
        ws: &mut Workspace<N>,
        t: f64,
        q: &[f64],
        qd: &[f64],
        qdd: &mut [f64],
        tau: &mut [f64],
    ) -> Result<()> {
        self.evaluations += 1;
        self.input.torque(ws, t, q, qd, tau)?;
        forward_dynamics_into(self.robot, ws, q, qd, tau, self.drivetrain, qdd)
    }

    /// The derivative of y = (q, q̇) at t.
    fn derivative(&mut self, ws: &mut Workspace<N>, t: f64, y: &State<N>) -> Result<State<N>> {
        let n = self.robot.dof();
        let (mut dy, mut tau) = (State::ZERO, [0.0; N]);
        dy.q[..n].copy_from_slice(&y.qd[..n]);
        self.accelerate(ws, t, &y.q[..n], &y.qd[..n], &mut dy.qd[..n], &mut tau[..n])?;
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

/// Forward simulation: integrates q̈ = D⁻¹(τ − h − C − friction) from (q0, q̇0)
/// at the grid's start, under `input`, and hands `sink` the state at every
/// grid time. The fixed-step integrators step by the grid's dt; the adaptive
/// one chooses its steps and lands on every grid time.
#[allow(clippy::too_many_arguments)]
pub fn forward<const N: usize, I: TorqueInput<N>>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    input: &mut I,
    q0: &[f64],
    qd0: &[f64],
    grid: TimeGrid,
    integrator: Integrator,
    drivetrain: Drivetrain,
    mut sink: impl FnMut(&ForwardSample<'_>) -> Result<()>,
) -> Result<ForwardStats> {
    let n = robot.dof();
    robot.check_len(Quantity::Position, q0.len())?;
    robot.check_len(Quantity::Velocity, qd0.len())?;
    if let Integrator::DormandPrince { rtol, atol } = integrator {
        positive(Quantity::Tolerance, rtol)?;
        positive(Quantity::Tolerance, atol)?;
    }
    let mut f = Dynamics { robot, input, drivetrain, evaluations: 0 };
    let mut stats = ForwardStats::default();
    let mut y = State::ZERO;
    y.q[..n].copy_from_slice(q0);
    y.qd[..n].copy_from_slice(qd0);
    let (mut qdd, mut tau) = ([0.0; N], [0.0; N]);
    let (mut t, mut h) = (grid.start, grid.dt);
    for step in 0..=grid.steps {
        let t_out = grid.time(step);
        while t < t_out {
            match integrator {
                Integrator::Rk4 => {
                    let h = t_out - t;
                    let mut trial = State::ZERO;
                    let k1 = f.derivative(ws, t, &y)?;
                    combine(&mut trial, n, &y, h / 2.0, &[(1.0, &k1)]);
                    let k2 = f.derivative(ws, t + h / 2.0, &trial)?;
                    combine(&mut trial, n, &y, h / 2.0, &[(1.0, &k2)]);
                    let k3 = f.derivative(ws, t + h / 2.0, &trial)?;
                    combine(&mut trial, n, &y, h, &[(1.0, &k3)]);
                    let k4 = f.derivative(ws, t + h, &trial)?;
                    let weights = [(1.0 / 6.0, &k1), (1.0 / 3.0, &k2), (1.0 / 3.0, &k3), (1.0 / 6.0, &k4)];
                    combine(&mut trial, n, &y, h, &weights);
                    y = trial;
                    t = t_out;
                    stats.steps += 1;
                }
                Integrator::SemiImplicitEuler => {
                    let h = t_out - t;
                    f.accelerate(ws, t, &y.q[..n], &y.qd[..n], &mut qdd[..n], &mut tau[..n])?;
                    for ((q, qd), qdd) in y.q.iter_mut().zip(&mut y.qd).zip(&qdd).take(n) {
                        *qd += h * qdd;
                        *q += h * *qd;
                    }
                    t = t_out;
                    stats.steps += 1;
                }
                Integrator::DormandPrince { rtol, atol } => {
                    h = h.min(t_out - t);
                    let mut k = [State::ZERO; 7];
                    let mut trial = State::ZERO;
                    k[0] = f.derivative(ws, t, &y)?;
                    for s in 1..7 {
                        let terms: [(f64, &State<N>); 6] = core::array::from_fn(|j| (DP_A[s][j], &k[j]));
                        combine(&mut trial, n, &y, h, &terms[..s]);
                        k[s] = f.derivative(ws, t + DP_C[s] * h, &trial)?;
                    }
                    // The error estimate in the RMS norm scaled by the tolerances.
                    let mut sum = 0.0;
                    for i in 0..2 * n {
                        let e = h * k.iter().zip(DP_E).map(|(k, w)| w * k.get(i, n)).sum::<f64>();
                        let scale = atol + rtol * y.get(i, n).abs().max(trial.get(i, n).abs());
                        sum += (e / scale) * (e / scale);
                    }
                    let error = nalgebra::ComplexField::sqrt(sum / (2 * n) as f64);
                    if error <= 1.0 {
                        let reached = t + h;
                        y = trial;
                        t = if t_out - reached <= 1e-12 * t_out.abs().max(1.0) { t_out } else { reached };
                        stats.steps += 1;
                    } else {
                        stats.rejected += 1;
                    }
                    let factor = if error == 0.0 { 5.0 } else { 0.9 * nalgebra::ComplexField::powf(error, -0.2) };
                    h *= factor.clamp(0.2, 5.0);
                    if h <= 1e-12 * t.abs().max(1.0) {
                        return Err(Error::StepTooSmall { t, step: h });
                    }
                }
            }
        }
        f.accelerate(ws, t, &y.q[..n], &y.qd[..n], &mut qdd[..n], &mut tau[..n])?;
        sink(&ForwardSample { t, q: &y.q[..n], qd: &y.qd[..n], qdd: &qdd[..n], tau: &tau[..n] })?;
    }
    stats.evaluations = f.evaluations;
    Ok(stats)
}

//! Motion over time, both ways: a prescribed motion to the torques that
//! drive it (as a multibody simulator records them), and torques to the
//! motion they cause (forward dynamics integrated in time). Nothing here
//! allocates: samples are handed to a caller's closure as they are made.

mod integrate;

pub use integrate::{forward, forward_by, ForwardDynamics, ForwardSample, ForwardStats, Integrator};

use crate::closed_form::{closed_form_into, ScaraParameters};
use crate::error::{check_finite_output, Error, Quantity, Result};
use crate::friction::Friction;
use crate::lagrange::lagrange_into;
use crate::model::{check_len, Robot};
use crate::motion::{check_times, evaluate, locate, segment, Interpolation, Motion};
use crate::rnea::rnea_into;
use crate::state::State;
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

    /// The sample spacing the CLI and Python use unless told otherwise: 1 ms.
    pub const DEFAULT_DT: f64 = 1e-3;

    /// Samples every `dt` from 0 to `duration` (s), both ends included when
    /// the duration is a whole number of steps; else the last sample is the
    /// last one before the duration, never past it. A duration that is a
    /// whole number of steps but for rounding (1 s at dt = 0.1 s, whose
    /// quotient is 9.999…) keeps its last step.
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
        // The quotient's rounding is a few ulps of it: within them the last
        // step fits; beyond them it would pass the duration.
        let ratio = duration / dt;
        let below = libm::floor(ratio);
        let steps = if below + 1.0 - ratio <= 8.0 * f64::EPSILON * ratio.max(1.0) { below + 1.0 } else { below };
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

pub(crate) fn positive(quantity: Quantity, value: f64) -> Result<()> {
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
    /// τ by Euler-Lagrange; empty where [`prescribed_with`] was told to leave it out.
    pub lagrange: &'a [f64],
    /// τ by the SCARA closed form, where it applies.
    pub closed_form: Option<&'a [f64]>,
}

/// Inverse dynamics along a prescribed motion: at every time of `grid`,
/// the motion's (q, q̇, q̈) and τ by every method that applies, handed to
/// `sink`. The closed form is computed for robots of the seed SCARA's shape.
///
/// # Errors
/// [`Error::NonFiniteSample`] (with the time, joint and quantity) where the
/// motion or a torque is not finite; the errors of `sink`.
pub fn prescribed<const N: usize, M: Motion>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    motion: &M,
    grid: TimeGrid,
    friction: Friction,
    sink: impl FnMut(&PrescribedSample<'_>) -> Result<()>,
) -> Result<()> {
    prescribed_with(robot, ws, motion, grid, friction, true, sink)
}

/// [`prescribed`], with Euler-Lagrange (O(n⁴) per sample) only when
/// `lagrange` is true; otherwise [`PrescribedSample::lagrange`] is empty.
/// Front ends leave it out where a run would take too long.
///
/// # Errors
/// As [`prescribed`].
pub fn prescribed_with<const N: usize, M: Motion>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    motion: &M,
    grid: TimeGrid,
    friction: Friction,
    lagrange: bool,
    mut sink: impl FnMut(&PrescribedSample<'_>) -> Result<()>,
) -> Result<()> {
    let n = robot.dof();
    check_len(Quantity::Position, n, motion.dof())?;
    let scara = ScaraParameters::from_robot(robot).is_ok();
    let ([mut q, mut qd, mut qdd], [mut by_rnea, mut by_lagrange, mut by_closed_form]) = ([[0.0; N]; 3], [[0.0; N]; 3]);
    let lagrange_len = if lagrange { n } else { 0 };
    for k in 0..=grid.steps {
        let t = grid.time(k);
        motion.sample(t, &mut q[..n], &mut qd[..n], &mut qdd[..n]);
        let (q, qd, qdd) = (&q[..n], &qd[..n], &qdd[..n]);
        let at_t = |e: Error| match e {
            Error::NonFinite { joint, quantity } => Error::NonFiniteSample { t, joint, quantity },
            e => e,
        };
        for (quantity, values) in [(Quantity::Position, q), (Quantity::Velocity, qd), (Quantity::Acceleration, qdd)] {
            check_finite_output(quantity, values, n).map_err(at_t)?;
        }
        let state = State::new(q, qd);
        rnea_into(robot, ws, &state, qdd, friction, &mut by_rnea[..n])?;
        check_finite_output(Quantity::Torque, &by_rnea[..n], n).map_err(at_t)?;
        if lagrange {
            lagrange_into(robot, ws, &state, qdd, friction, &mut by_lagrange[..n])?;
            check_finite_output(Quantity::Torque, &by_lagrange[..n], n).map_err(at_t)?;
        }
        if scara {
            closed_form_into(robot, &state, qdd, friction, &mut by_closed_form[..n])?;
            check_finite_output(Quantity::Torque, &by_closed_form[..n], n).map_err(at_t)?;
        }
        sink(&PrescribedSample {
            t,
            q,
            qd,
            qdd,
            rnea: &by_rnea[..n],
            lagrange: &by_lagrange[..lagrange_len],
            closed_form: scara.then_some(&by_closed_form[..n]),
        })?;
    }
    Ok(())
}

/// The torques and forces applied to a robot, as a function of (t, q, q̇).
pub trait TorqueInput<const N: usize> {
    /// Writes τ (N·m or N, length dof) at time `t` (s) and state (q, q̇).
    fn torque(&mut self, ws: &mut Workspace<N>, t: f64, state: &State<'_>, tau: &mut [f64]) -> Result<()>;
}

/// No torque: the robot falls and swings under gravity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ZeroTorque;

impl<const N: usize> TorqueInput<N> for ZeroTorque {
    fn torque(&mut self, _: &mut Workspace<N>, _: f64, _: &State<'_>, tau: &mut [f64]) -> Result<()> {
        tau.fill(0.0);
        Ok(())
    }
}

/// The same torque at all times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantTorque<'a>(pub &'a [f64]);

impl<const N: usize> TorqueInput<N> for ConstantTorque<'_> {
    fn torque(&mut self, _: &mut Workspace<N>, _: f64, _: &State<'_>, tau: &mut [f64]) -> Result<()> {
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
    fn torque(&mut self, _: &mut Workspace<N>, t: f64, _: &State<'_>, tau: &mut [f64]) -> Result<()> {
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
    fn torque(&mut self, ws: &mut Workspace<N>, t: f64, state: &State<'_>, tau: &mut [f64]) -> Result<()> {
        let State { q, qd } = *state;
        let n = self.model.dof();
        if n != q.len() {
            return Err(Error::ModelJoints { model: n, joints: q.len() });
        }
        check_len(Quantity::Gain, n, self.kp.len())?;
        check_len(Quantity::Gain, n, self.kd.len())?;
        let ([mut q_d, mut qd_d, mut qdd_d], mut command) = ([[0.0; N]; 3], [0.0; N]);
        self.motion.sample(t, &mut q_d[..n], &mut qd_d[..n], &mut qdd_d[..n]);
        for i in 0..n {
            command[i] = qdd_d[i] + self.kd[i] * (qd_d[i] - qd[i]) + self.kp[i] * (q_d[i] - q[i]);
        }
        rnea_into(self.model, ws, state, &command[..n], Friction::Included, tau)
    }
}

#[cfg(test)]
mod tests {
    use super::TimeGrid;

    #[test]
    fn a_grid_never_passes_its_duration_but_keeps_a_last_step_lost_to_rounding() {
        // (duration, dt, steps): 1 / 0.6 is 1.67 steps, one of which fits;
        // 1 / 0.1 and 0.7 / 0.1 are whole numbers but for the quotient's rounding.
        for (duration, dt, steps) in
            [(1.0, 0.6, 1), (1.0, 0.3, 3), (1.0, 0.1, 10), (0.7, 0.1, 7), (0.3, 0.1, 3), (1.0, 1.5, 0), (0.0, 0.1, 0)]
        {
            let grid = TimeGrid::new(duration, dt).unwrap();
            assert_eq!(grid.steps, steps, "{duration} / {dt}");
            assert!(grid.time(grid.steps) <= duration * (1.0 + 1e-12), "{duration} / {dt}");
        }
        let huge = TimeGrid::new(1e300, 1.0).unwrap_err();
        assert_eq!(huge, crate::Error::TooManySamples { samples: 1e300, limit: TimeGrid::MAX_SAMPLES });
    }
}

//! The one description of a forward run's torque input that scara's front
//! ends share: none, constant, a recorded series, or computed-torque control
//! tracking a motion. A [`TorqueSpec`] owns its numbers, is checked when
//! made, and lends the core's [`TorqueInput`] to a run.

use std::sync::Arc;

use scara_core::simulate::{ComputedTorque, ConstantTorque, RecordedTorque, TorqueInput, ZeroTorque};
use scara_core::{Error, Quantity, Result, Robot, Workspace};

use crate::motion_spec::{MotionSpec, MotionView};
use crate::robot::{to_capacity, AnyRobot};

/// The torques and forces applied in a forward run, valid by construction.
#[derive(Clone, Debug)]
pub struct TorqueSpec {
    kind: Kind,
}

#[derive(Clone, Debug)]
enum Kind {
    Zero,
    Constant(Vec<f64>),
    Recorded { dof: usize, times: Vec<f64>, tau: Vec<f64> },
    Computed { motion: Arc<MotionSpec>, kp: Vec<f64>, kd: Vec<f64>, model: Option<Arc<AnyRobot>> },
}

/// A [`TorqueSpec`] lent to one run: the scara-core torque input over its numbers.
pub struct TorqueRun<'a, const N: usize> {
    input: Input<'a, N>,
}

enum Input<'a, const N: usize> {
    Zero(ZeroTorque),
    Constant(ConstantTorque<'a>),
    Recorded(RecordedTorque<'a>),
    Computed(ComputedTorque<'a, N, MotionView<'a>>),
}

impl<const N: usize> TorqueInput<N> for TorqueRun<'_, N> {
    fn torque(&mut self, ws: &mut Workspace<N>, t: f64, q: &[f64], qd: &[f64], tau: &mut [f64]) -> Result<()> {
        match &mut self.input {
            Input::Zero(input) => TorqueInput::<N>::torque(input, ws, t, q, qd, tau),
            Input::Constant(input) => TorqueInput::<N>::torque(input, ws, t, q, qd, tau),
            Input::Recorded(input) => TorqueInput::<N>::torque(input, ws, t, q, qd, tau),
            Input::Computed(input) => input.torque(ws, t, q, qd, tau),
        }
    }
}

/// Checks that every number is finite.
fn finite(quantity: Quantity, values: &[f64]) -> Result<()> {
    match values.iter().any(|v| !v.is_finite()) {
        true => Err(Error::NonFinite { joint: None, quantity }),
        false => Ok(()),
    }
}

/// Gains of `dof` joints: one value for every joint, or one per joint; each finite and ≥ 0.
fn gains(values: Vec<f64>, dof: usize) -> Result<Vec<f64>> {
    let values = match values.len() {
        1 => vec![values[0]; dof],
        n if n == dof => values,
        n => return Err(Error::DimensionMismatch { quantity: Quantity::Gain, expected: dof, found: n }),
    };
    for (joint, &value) in values.iter().enumerate() {
        if !value.is_finite() {
            return Err(Error::NonFinite { joint: Some(joint), quantity: Quantity::Gain });
        }
        if value < 0.0 {
            return Err(Error::Negative { joint, quantity: Quantity::Gain, value });
        }
    }
    Ok(values)
}

impl TorqueSpec {
    /// The position gain K_p of computed-torque control when none is given, 1/s².
    pub const DEFAULT_KP: f64 = 100.0;
    /// The velocity gain K_d of computed-torque control when none is given, 1/s
    /// (with [`TorqueSpec::DEFAULT_KP`], critically damped at 10 rad/s).
    pub const DEFAULT_KD: f64 = 20.0;

    /// No torque: the robot falls and swings under gravity.
    pub fn zero() -> Self {
        TorqueSpec { kind: Kind::Zero }
    }

    /// The same torque at all times, one value per joint (N·m or N).
    ///
    /// # Errors
    /// [`Error::NonFinite`] when a value is not finite.
    pub fn constant(tau: Vec<f64>) -> Result<Self> {
        finite(Quantity::Torque, &tau)?;
        Ok(TorqueSpec { kind: Kind::Constant(tau) })
    }

    /// A recorded series of `dof` joints, one row of `tau` per time, joined by
    /// cubic Hermite segments (see [`RecordedTorque`]).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] for fewer than two times or rows of the
    /// wrong length, [`Error::TimesNotIncreasing`], [`Error::NonFinite`].
    pub fn recorded(dof: usize, times: Vec<f64>, tau: Vec<f64>) -> Result<Self> {
        RecordedTorque::new(dof, &times, &tau)?;
        finite(Quantity::Torque, &tau)?;
        Ok(TorqueSpec { kind: Kind::Recorded { dof, times, tau } })
    }

    /// Computed-torque control tracking `motion`:
    /// τ = ID_model(q, q̇, q̈_d + K_d (q̇_d − q̇) + K_p (q_d − q)), the model
    /// being the simulated robot unless [`TorqueSpec::with_model`] gives
    /// another. `kp` (1/s²) and `kd` (1/s) hold one gain for every joint or
    /// one per joint.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] (of [`Quantity::Gain`]) for a gain list
    /// of another length, [`Error::NonFinite`] or [`Error::Negative`] for a gain.
    pub fn computed(motion: impl Into<Arc<MotionSpec>>, kp: Vec<f64>, kd: Vec<f64>) -> Result<Self> {
        let motion = motion.into();
        let dof = motion.dof();
        let (kp, kd) = (gains(kp, dof)?, gains(kd, dof)?);
        Ok(TorqueSpec { kind: Kind::Computed { motion, kp, kd, model: None } })
    }

    /// The same computed-torque control with the controller's own model of
    /// the robot (a model with other masses simulates a model mismatch);
    /// other inputs are returned unchanged.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] (of [`Quantity::Position`]) when the
    /// model's joints are not the tracked motion's.
    pub fn with_model(self, robot: impl Into<Arc<AnyRobot>>) -> Result<Self> {
        match self.kind {
            Kind::Computed { motion, kp, kd, .. } => {
                let robot = robot.into();
                if robot.dof() != motion.dof() {
                    let (expected, found) = (motion.dof(), robot.dof());
                    return Err(Error::DimensionMismatch { quantity: Quantity::Position, expected, found });
                }
                Ok(TorqueSpec { kind: Kind::Computed { motion, kp, kd, model: Some(robot) } })
            }
            kind => Ok(TorqueSpec { kind }),
        }
    }

    /// `"zero"`, `"constant"`, `"recorded"` or `"computed"`.
    pub fn kind_name(&self) -> &'static str {
        match &self.kind {
            Kind::Zero => "zero",
            Kind::Constant(_) => "constant",
            Kind::Recorded { .. } => "recorded",
            Kind::Computed { .. } => "computed",
        }
    }

    /// The number of joints the input drives; none for zero torque, which fits any robot.
    pub fn dof(&self) -> Option<usize> {
        match &self.kind {
            Kind::Zero => None,
            Kind::Constant(tau) => Some(tau.len()),
            Kind::Recorded { dof, .. } => Some(*dof),
            Kind::Computed { motion, .. } => Some(motion.dof()),
        }
    }

    /// The torque of a constant input.
    pub fn constant_torque(&self) -> Option<&[f64]> {
        match &self.kind {
            Kind::Constant(tau) => Some(tau),
            _ => None,
        }
    }

    /// The times (s) and rows of torques of a recorded input.
    pub fn recorded_series(&self) -> Option<(&[f64], &[f64])> {
        match &self.kind {
            Kind::Recorded { times, tau, .. } => Some((times, tau)),
            _ => None,
        }
    }

    /// The gains (K_p, K_d) of computed-torque control, one per joint.
    pub fn gains(&self) -> Option<(&[f64], &[f64])> {
        match &self.kind {
            Kind::Computed { kp, kd, .. } => Some((kp, kd)),
            _ => None,
        }
    }

    /// The motion computed-torque control tracks.
    pub fn tracked_motion(&self) -> Option<&Arc<MotionSpec>> {
        match &self.kind {
            Kind::Computed { motion, .. } => Some(motion),
            _ => None,
        }
    }

    /// The controller's own model, if [`TorqueSpec::with_model`] gave one.
    pub fn model(&self) -> Option<&Arc<AnyRobot>> {
        match &self.kind {
            Kind::Computed { model, .. } => model.as_ref(),
            _ => None,
        }
    }

    /// Runs `f` with the scara-core torque input of a run of `robot` (the
    /// simulated robot, the controller's model unless the input has its own).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] when the input drives another number of
    /// joints than `robot` has; [`Error::TooManyJoints`] should the
    /// controller's model not fit capacity `N`; or `f`'s.
    pub fn with_input<const N: usize, R>(
        &self,
        robot: &Robot<N>,
        f: impl FnOnce(&mut TorqueRun<'_, N>) -> Result<R>,
    ) -> Result<R> {
        if let Some(dof) = self.dof() {
            let quantity =
                if matches!(self.kind, Kind::Computed { .. }) { Quantity::Position } else { Quantity::Torque };
            if dof != robot.dof() {
                return Err(Error::DimensionMismatch { quantity, expected: robot.dof(), found: dof });
            }
        }
        let run = |input: Input<'_, N>| f(&mut TorqueRun { input });
        match &self.kind {
            Kind::Zero => run(Input::Zero(ZeroTorque)),
            Kind::Constant(tau) => run(Input::Constant(ConstantTorque(tau))),
            Kind::Recorded { dof, times, tau } => run(Input::Recorded(RecordedTorque::new(*dof, times, tau)?)),
            Kind::Computed { motion, kp, kd, model } => {
                let motion = motion.view()?;
                let own: Option<Robot<N>> = model.as_deref().map(to_capacity).transpose()?;
                let model = own.as_ref().unwrap_or(robot);
                run(Input::Computed(ComputedTorque { model, motion, kp, kd }))
            }
        }
    }
}

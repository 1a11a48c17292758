//! The one description of a forward run's torque input that scara's front
//! ends share: none, constant, a recorded series, or computed-torque control
//! tracking a motion. A [`TorqueSpec`] owns its numbers, is checked when
//! made, and lends the core's [`TorqueInput`] to a run.

use std::any::Any;
use std::sync::Arc;

use scara_core::simulate::{ComputedTorque, ConstantTorque, RecordedTorque, TorqueInput, ZeroTorque};
use scara_core::{Error, Quantity, Result, Robot, State, Workspace};

use scara_io::{to_capacity, AnyRobot, MotionSpec, MotionView};

/// The torques and forces applied in a forward run, valid by construction.
///
/// ```
/// use scara_run::TorqueSpec;
/// let held = TorqueSpec::constant(vec![1.0, -2.0, 0.5])?;
/// assert_eq!((held.kind_name(), held.constant_torque()), ("constant", Some(&[1.0, -2.0, 0.5][..])));
/// // A recorded series: two times of three joints, row by row.
/// let recorded = TorqueSpec::recorded(3, vec![0.0, 0.1], vec![0.0; 6])?;
/// assert_eq!(recorded.dof(), Some(3));
/// // Times that do not increase make no input.
/// let err = TorqueSpec::recorded(3, vec![0.1, 0.1], vec![0.0; 6]).unwrap_err();
/// assert_eq!(err, scara_core::Error::TimesNotIncreasing { index: 1 });
/// # Ok::<(), scara_core::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct TorqueSpec {
    kind: Kind,
}

#[derive(Clone, Debug, PartialEq)]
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
    fn torque(&mut self, ws: &mut Workspace<N>, t: f64, state: &State<'_>, tau: &mut [f64]) -> Result<()> {
        match &mut self.input {
            Input::Zero(input) => TorqueInput::<N>::torque(input, ws, t, state, tau),
            Input::Constant(input) => TorqueInput::<N>::torque(input, ws, t, state, tau),
            Input::Recorded(input) => TorqueInput::<N>::torque(input, ws, t, state, tau),
            Input::Computed(input) => input.torque(ws, t, state, tau),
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
    /// [`Error::ModelJoints`] when the model's joints are not the tracked motion's.
    pub fn with_model(self, robot: impl Into<Arc<AnyRobot>>) -> Result<Self> {
        match self.kind {
            Kind::Computed { motion, kp, kd, .. } => {
                let robot = robot.into();
                if robot.dof() != motion.dof() {
                    return Err(Error::ModelJoints { model: robot.dof(), joints: motion.dof() });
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
                // The controller's own model as it is when the run has the loader's
                // capacity, else in a model of the run's.
                let same = model.as_deref().and_then(|m| (m as &dyn Any).downcast_ref::<Robot<N>>());
                let resized: Option<Robot<N>> = match same {
                    Some(_) => None,
                    None => model.as_deref().map(to_capacity).transpose()?,
                };
                let model = same.or(resized.as_ref()).unwrap_or(robot);
                run(Input::Computed(ComputedTorque { model, motion, kp, kd }))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use scara_core::simulate::{forward, Integrator, TimeGrid};
    use scara_core::{rnea_into, robots, Friction, Link};

    use super::*;

    /// τ of `spec` on `robot` at (t, q, q̇).
    fn torque<const N: usize>(spec: &TorqueSpec, robot: &Robot<N>, t: f64, q: &[f64], qd: &[f64]) -> Result<Vec<f64>> {
        let mut ws = Workspace::new();
        let mut tau = vec![0.0; robot.dof()];
        spec.with_input(robot, |input| input.torque(&mut ws, t, &State::new(q, qd), &mut tau))?;
        Ok(tau)
    }

    fn rnea<const N: usize>(robot: &Robot<N>, state: &State<'_>, qdd: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; robot.dof()];
        rnea_into(robot, &mut Workspace::new(), state, qdd, Friction::Included, &mut tau).unwrap();
        tau
    }

    fn seed_motion() -> MotionSpec {
        let s = robots::SEED_STATE;
        MotionSpec::constant_acceleration(s.q.to_vec(), s.qd.to_vec(), s.qdd.to_vec()).unwrap()
    }

    #[test]
    fn zero_and_constant_torque() {
        let robot: Robot<3> = robots::seed_scara();
        let (q, qd) = ([0.1, 0.2, 0.3], [1.0, -1.0, 0.5]);
        assert_eq!(torque(&TorqueSpec::zero(), &robot, 0.3, &q, &qd).unwrap(), [0.0; 3]);
        let constant = TorqueSpec::constant(vec![1.0, -2.0, 3.5]).unwrap();
        assert_eq!(torque(&constant, &robot, 7.0, &q, &qd).unwrap(), [1.0, -2.0, 3.5]);
        assert_eq!((constant.kind_name(), constant.dof()), ("constant", Some(3)));
        assert_eq!(
            TorqueSpec::constant(vec![0.0, f64::NAN]).unwrap_err(),
            Error::NonFinite { joint: None, quantity: Quantity::Torque }
        );
        let two = TorqueSpec::constant(vec![1.0, 2.0]).unwrap();
        assert_eq!(
            torque(&two, &robot, 0.0, &q, &qd).unwrap_err(),
            Error::DimensionMismatch { quantity: Quantity::Torque, expected: 3, found: 2 }
        );
    }

    #[test]
    fn a_recorded_series_meets_its_samples() {
        let robot: Robot<3> = robots::seed_scara();
        let times = vec![0.0, 0.2, 0.5, 0.6];
        let tau: Vec<f64> = (0..12).map(|k| (k as f64 * 0.7).sin()).collect();
        let spec = TorqueSpec::recorded(3, times.clone(), tau.clone()).unwrap();
        for (k, &t) in times.iter().enumerate() {
            let found = torque(&spec, &robot, t, &[0.0; 3], &[0.0; 3]).unwrap();
            assert!(found.iter().zip(&tau[3 * k..]).all(|(a, b)| (a - b).abs() < 1e-12), "{found:?} at t = {t}");
        }
        // Held at the ends outside the recorded span.
        let held = torque(&spec, &robot, 9.0, &[0.0; 3], &[0.0; 3]).unwrap();
        assert!(held.iter().zip(&tau[9..]).all(|(a, b)| (a - b).abs() < 1e-12), "{held:?}");
        assert_eq!(spec.recorded_series(), Some((&times[..], &tau[..])));
        let bad = TorqueSpec::recorded(3, vec![0.0, 0.2, 0.2, 0.6], tau.clone());
        assert_eq!(bad.unwrap_err(), Error::TimesNotIncreasing { index: 2 });
        let short = TorqueSpec::recorded(3, times.clone(), tau[..11].to_vec());
        assert_eq!(
            short.unwrap_err(),
            Error::DimensionMismatch { quantity: Quantity::Torque, expected: 12, found: 11 }
        );
        let mut nan = tau;
        nan[4] = f64::NAN;
        assert!(matches!(TorqueSpec::recorded(3, times, nan), Err(Error::NonFinite { .. })));
    }

    #[test]
    fn computed_torque_is_the_models_inverse_dynamics_of_the_commanded_acceleration() {
        let robot: Robot<3> = robots::seed_scara();
        let spec =
            TorqueSpec::computed(seed_motion(), vec![TorqueSpec::DEFAULT_KP], vec![TorqueSpec::DEFAULT_KD]).unwrap();
        let t = 0.2;
        let (q_d, qd_d, qdd_d) = seed_motion().sample_rows(&[t]).unwrap();
        // On the tracked state, the feedback is zero: τ = RNEA(q_d, q̇_d, q̈_d).
        assert_eq!(torque(&spec, &robot, t, &q_d, &qd_d).unwrap(), rnea(&robot, &State::new(&q_d, &qd_d), &qdd_d));
        // Off it, q̈ = q̈_d + K_d (q̇_d − q̇) + K_p (q_d − q).
        let q: Vec<f64> = q_d.iter().map(|x| x + 0.01).collect();
        let qd: Vec<f64> = qd_d.iter().map(|x| x - 0.1).collect();
        let command: Vec<f64> = qdd_d.iter().map(|a| a + 20.0 * 0.1 - 100.0 * 0.01).collect();
        let (expected, found) =
            (rnea(&robot, &State::new(&q, &qd), &command), torque(&spec, &robot, t, &q, &qd).unwrap());
        assert!(expected.iter().zip(&found).all(|(a, b)| (a - b).abs() < 1e-12), "{expected:?} vs {found:?}");
    }

    #[test]
    fn computed_torque_uses_the_controllers_own_model() {
        let robot: Robot<3> = robots::seed_scara();
        let mut joints = robot.joints().to_vec();
        joints[1] = joints[1].with_link(Link { mass: 2.0 * joints[1].link.mass, ..joints[1].link });
        let model: AnyRobot = Robot::chain(&joints).unwrap();
        let spec =
            TorqueSpec::computed(seed_motion(), vec![5.0], vec![1.0]).unwrap().with_model(model.clone()).unwrap();
        assert_eq!(spec.model().map(|m| &**m), Some(&model));
        let (q_d, qd_d, qdd_d) = seed_motion().sample_rows(&[0.1]).unwrap();
        let found = torque(&spec, &robot, 0.1, &q_d, &qd_d).unwrap();
        assert_eq!(found, rnea(&model, &State::new(&q_d, &qd_d), &qdd_d));
        assert_ne!(found, rnea(&robot, &State::new(&q_d, &qd_d), &qdd_d));
        // The same from a run at the loader's capacity, where the model is used as it is.
        let loaded: AnyRobot = robots::seed_scara();
        assert_eq!(torque(&spec, &loaded, 0.1, &q_d, &qd_d).unwrap(), found);
        let puma: AnyRobot = robots::puma560();
        let mismatch = TorqueSpec::computed(seed_motion(), vec![1.0], vec![1.0]).unwrap().with_model(puma);
        assert_eq!(mismatch.unwrap_err(), Error::ModelJoints { model: 6, joints: 3 });
    }

    #[test]
    fn gains_are_one_for_every_joint_or_one_per_joint() {
        let spec = TorqueSpec::computed(seed_motion(), vec![4.0], vec![1.0, 2.0, 3.0]).unwrap();
        assert_eq!(spec.gains(), Some((&[4.0; 3][..], &[1.0, 2.0, 3.0][..])));
        assert_eq!((spec.kind_name(), spec.dof()), ("computed", Some(3)));
        assert_eq!(spec.tracked_motion().map(|m| &**m), Some(&seed_motion()));
        let gains = |kp: Vec<f64>| TorqueSpec::computed(seed_motion(), kp, vec![1.0]).unwrap_err();
        assert_eq!(gains(vec![1.0, 2.0]), Error::DimensionMismatch { quantity: Quantity::Gain, expected: 3, found: 2 });
        assert_eq!(gains(vec![1.0, -1.0, 1.0]), Error::Negative { joint: 1, quantity: Quantity::Gain, value: -1.0 });
        assert_eq!(gains(vec![f64::NAN]), Error::NonFinite { joint: Some(0), quantity: Quantity::Gain });
        let other = TorqueSpec::computed(seed_motion(), vec![1.0], vec![1.0]).unwrap();
        let puma: Robot<6> = robots::puma560();
        assert_eq!(
            torque(&other, &puma, 0.0, &[0.0; 6], &[0.0; 6]).unwrap_err(),
            Error::DimensionMismatch { quantity: Quantity::Position, expected: 6, found: 3 }
        );
    }

    #[test]
    fn computed_torque_with_the_exact_model_tracks_its_motion_in_a_forward_run() {
        // The seed's robot at the loader's capacity, simulated in a small one.
        let loaded: AnyRobot = robots::seed_scara();
        let robot: Robot<8> = to_capacity(&loaded).unwrap();
        let motion = seed_motion();
        let spec = TorqueSpec::computed(motion.clone(), vec![100.0], vec![20.0]).unwrap().with_model(loaded).unwrap();
        let grid = TimeGrid::new(0.25, 1e-3).unwrap();
        let s = robots::SEED_STATE;
        let mut worst: f64 = 0.0;
        let mut ws = Workspace::new();
        spec.with_input(&robot, |input| {
            forward(&robot, &mut ws, input, &s.state(), grid, Integrator::Rk4, Friction::Included, |sample| {
                let (q_d, _, _) = motion.sample_rows(&[sample.t])?;
                worst = q_d.iter().zip(sample.q).fold(worst, |w, (a, b)| w.max((a - b).abs()));
                Ok(())
            })
        })
        .unwrap();
        assert!(worst < 1e-9, "tracking error {worst}");
    }
}

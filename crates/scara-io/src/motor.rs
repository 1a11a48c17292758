//! A joint's motor as its datasheet rates it, motor side: the continuous
//! (rated) torque, the peak torque and the maximum speed. The robot file
//! gives them beside the drive's keys; the sizing report checks a run
//! against them. The core's [`Drive`](scara_core::Drive) is dynamics only,
//! so they are held here, beside the model, in [`LoadedRobot::motors`](crate::LoadedRobot::motors).

use serde::Serialize;

/// The keys of a joint table that give its motor's envelope, in the order of [`MotorEnvelope`]'s fields.
pub const MOTOR_KEYS: [&str; 3] = ["motor_rated_torque", "motor_peak_torque", "motor_max_speed"];

/// What a joint's motor may deliver, motor side, each `None` where not given.
///
/// Torques are N·m and the speed rad/s at the motor shaft, whatever the joint
/// (a prismatic joint's motor turns too, its gear ratio in rad/m) and whatever
/// the file's `angles` unit, as the drive's other motor-side keys are.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct MotorEnvelope {
    /// The torque the motor may deliver continuously (its RMS over a cycle), N·m.
    pub rated_torque: Option<f64>,
    /// The largest torque it may deliver for a moment, N·m.
    pub peak_torque: Option<f64>,
    /// The largest speed it may turn at, rad/s.
    pub max_speed: Option<f64>,
}

impl MotorEnvelope {
    /// The values in the order of [`MOTOR_KEYS`].
    pub fn values(&self) -> [Option<f64>; 3] {
        [self.rated_torque, self.peak_torque, self.max_speed]
    }

    /// The envelope of values in the order of [`MOTOR_KEYS`].
    pub fn from_values([rated_torque, peak_torque, max_speed]: [Option<f64>; 3]) -> Self {
        MotorEnvelope { rated_torque, peak_torque, max_speed }
    }

    /// Whether any value is given.
    pub fn is_given(&self) -> bool {
        self.values().iter().any(Option::is_some)
    }

    /// Why the envelope is not one a motor behind `gear_ratio` has, naming
    /// the key at fault: a value that is not a positive finite number, a peak
    /// torque below the rated one (a datasheet's peak is at least its
    /// continuous torque), or a gear ratio of 0 (a motor that never turns).
    pub fn fault(&self, gear_ratio: f64) -> Option<(&'static str, String)> {
        for (key, value) in MOTOR_KEYS.iter().zip(self.values()) {
            match value {
                Some(x) if !x.is_finite() => return Some((key, format!("{key} is {x}, not a finite number"))),
                Some(x) if x <= 0.0 => return Some((key, format!("{key} is {x}, but must be positive"))),
                _ => {}
            }
        }
        match (self.rated_torque, self.peak_torque) {
            (Some(rated), Some(peak)) if peak < rated => Some((
                "motor_peak_torque",
                format!("motor_peak_torque {peak} is below motor_rated_torque {rated}: a motor's peak torque is at least its continuous one"),
            )),
            _ if gear_ratio == 0.0 => {
                let (key, _) = MOTOR_KEYS.iter().zip(self.values()).find(|(_, v)| v.is_some())?;
                Some((key, format!("{key} beside gear_ratio = 0: a motor behind a gear ratio of 0 never turns")))
            }
            _ => None,
        }
    }
}

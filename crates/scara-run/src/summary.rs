//! Sizing motors from a run: per joint the peak and RMS torque, the peak
//! speed and mechanical power, and how much of the joint's effort and
//! velocity limits the run uses. The CLI's `simulate --report` and Python's
//! `result.summary()` both present this one computation.
//!
//! ```
//! use scara_core::Limits;
//! // Two samples of one joint: τ = 3 then −4 N·m at q̇ = 1 then 0.5 rad/s.
//! let limits = [Limits { effort: Some(5.0), velocity: Some(0.8), position: None }];
//! let s = scara_run::RunSummary::new(&["j1".to_string()], &limits, &[3.0, -4.0], &[1.0, 0.5]);
//! let j = &s.joints[0];
//! assert_eq!((j.peak_effort, j.peak_velocity, j.peak_power), (4.0, 1.0, 3.0));
//! assert_eq!(j.rms_effort, 12.5f64.sqrt());
//! assert_eq!((j.effort_share, j.effort_exceeded), (Some(0.8), false));
//! assert!(j.velocity_exceeded);
//! ```

use scara_core::Limits;
use serde::Serialize;

/// What one joint does over a run, and how that compares with its limits.
///
/// Units are the joint's: N·m, rad/s and W for a revolute joint, N, m/s
/// and W for a prismatic one. A limit of zero (URDF files often write
/// `effort="0"` for "not given") counts as no limit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointSummary {
    /// The joint's name.
    pub joint: String,
    /// The largest |τ| over the run.
    pub peak_effort: f64,
    /// The root mean square of τ over the samples.
    pub rms_effort: f64,
    /// The largest |q̇|.
    pub peak_velocity: f64,
    /// The largest mechanical power |τ·q̇|, W.
    pub peak_power: f64,
    /// The joint's effort limit, if it has one.
    pub effort_limit: Option<f64>,
    /// The joint's velocity limit, if it has one.
    pub velocity_limit: Option<f64>,
    /// Peak |τ| over the effort limit (1 is the whole of it).
    pub effort_share: Option<f64>,
    /// Peak |q̇| over the velocity limit.
    pub velocity_share: Option<f64>,
    /// Whether the peak |τ| is above the effort limit.
    pub effort_exceeded: bool,
    /// Whether the peak |q̇| is above the velocity limit.
    pub velocity_exceeded: bool,
}

/// The [`JointSummary`] of every joint of a run, in the robot's order.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSummary {
    /// One summary per joint.
    pub joints: Vec<JointSummary>,
}

impl RunSummary {
    /// The summary of a run of the joints `names` with `limits`, from its
    /// samples: `tau` and `qd` hold one row of dof values per sample (row-major).
    /// A run of no samples has peaks and RMS of zero.
    pub fn new(names: &[String], limits: &[Limits], tau: &[f64], qd: &[f64]) -> Self {
        let dof = names.len();
        let joints = names
            .iter()
            .zip(limits)
            .enumerate()
            .map(|(i, (name, limits))| {
                let column = |values: &'_ [f64]| values.iter().skip(i).step_by(dof.max(1)).copied().collect::<Vec<_>>();
                joint_summary(name, limits, &column(tau), &column(qd))
            })
            .collect();
        RunSummary { joints }
    }

    /// Whether any joint exceeds a limit.
    pub fn exceeded(&self) -> bool {
        self.joints.iter().any(|j| j.effort_exceeded || j.velocity_exceeded)
    }
}

/// The summary of one joint from its τ and q̇ at every sample.
fn joint_summary(name: &str, limits: &Limits, tau: &[f64], qd: &[f64]) -> JointSummary {
    let peak = |values: &mut dyn Iterator<Item = f64>| values.fold(0.0, |m: f64, x| m.max(x.abs()));
    let peak_effort = peak(&mut tau.iter().copied());
    let peak_velocity = peak(&mut qd.iter().copied());
    let peak_power = peak(&mut tau.iter().zip(qd).map(|(t, v)| t * v));
    let mean_square = if tau.is_empty() { 0.0 } else { tau.iter().map(|t| t * t).sum::<f64>() / tau.len() as f64 };
    let limit = |l: Option<f64>| l.filter(|l| *l > 0.0 && l.is_finite());
    let (effort_limit, velocity_limit) = (limit(limits.effort), limit(limits.velocity));
    JointSummary {
        joint: name.to_string(),
        peak_effort,
        rms_effort: mean_square.sqrt(),
        peak_velocity,
        peak_power,
        effort_limit,
        velocity_limit,
        effort_share: effort_limit.map(|l| peak_effort / l),
        velocity_share: velocity_limit.map(|l| peak_velocity / l),
        effort_exceeded: effort_limit.is_some_and(|l| peak_effort > l),
        velocity_exceeded: velocity_limit.is_some_and(|l| peak_velocity > l),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_joints_and_zero_limits_are_none() {
        let names = ["a".to_string(), "b".to_string()];
        let limits = [Limits { effort: Some(0.0), velocity: None, position: None }, Limits::default()];
        // Rows (τa, τb) and (q̇a, q̇b) at two samples.
        let s = RunSummary::new(&names, &limits, &[1.0, -2.0, -3.0, 0.0], &[2.0, 1.0, 0.5, -4.0]);
        let [a, b] = [&s.joints[0], &s.joints[1]];
        assert_eq!((a.peak_effort, a.peak_velocity, a.peak_power), (3.0, 2.0, 2.0));
        assert_eq!((b.peak_effort, b.peak_velocity, b.peak_power), (2.0, 4.0, 2.0));
        assert_eq!((a.effort_limit, a.effort_share), (None, None));
        assert!(!s.exceeded());
        let empty = RunSummary::new(&names, &limits, &[], &[]);
        assert_eq!(empty.joints[1].rms_effort, 0.0);
    }
}

//! Sizing motors from a run: per joint the peak and RMS torque, the peak
//! speed, the mechanical power (peak, mean, RMS), the energy the drive
//! supplies and the energy it takes back, the motor side through the gear
//! ratio, and how much of the joint's limits and of its motor's envelope the
//! run uses. The CLI's `simulate --report` and Python's `result.summary()`
//! both present this one computation.
//!
//! Power is P = τ·q̇ at each sample. Its mean and RMS, the energy ∫P⁺ dt and
//! the regenerated energy ∫P⁻ dt (a positive number) are integrals over the
//! samples' times by the trapezoid rule; an interval over which P changes
//! sign is split where its straight line crosses zero, so that energy less
//! regenerated energy is the trapezoid rule's ∫P dt exactly.
//!
//! The motor side of a joint with a drive (a gear ratio G, motor speed over
//! joint speed): τ_m = τ/G and ω_m = G·q̇. The core reflects the motor's
//! inertia and friction to the joint (τ already holds G²·J_m·q̈, G²·B·q̇ and
//! |G|·T_c), so τ/G is the torque the motor's shaft delivers through a
//! lossless gearbox: its own rotor and friction included.
//!
//! ```
//! use scara_core::Limits;
//! use scara_run::{RunSummary, SizedJoint};
//! // One joint behind a 50:1 gearbox, three samples 0.5 s apart: τ = 10 N·m at q̇ = 2 rad/s.
//! let joint = SizedJoint { gear_ratio: 50.0, drive: true, ..SizedJoint::new("j1", Limits::default()) };
//! let s = RunSummary::new(&[joint], &[0.0, 0.5, 1.0], &[10.0; 3], &[2.0; 3]);
//! let j = &s.joints[0];
//! assert_eq!((j.energy, j.regenerated_energy, j.mean_power), (20.0, 0.0, 20.0));
//! assert_eq!((j.peak_motor_torque, j.peak_motor_speed), (Some(0.2), Some(100.0)));
//! assert_eq!(s.total.energy, 20.0);
//! ```

use scara_core::{Drive, Limits};
use scara_io::{LoadedRobot, MotorEnvelope};
use serde::Serialize;

/// What a summary knows of a joint beside its samples: its name, limits,
/// drive and motor envelope.
#[derive(Clone, Debug, PartialEq)]
pub struct SizedJoint {
    /// The joint's name.
    pub name: String,
    /// Its effort and velocity limits.
    pub limits: Limits,
    /// Its drive's gear ratio G, motor speed over joint speed (1 without a gearbox).
    pub gear_ratio: f64,
    /// Whether the robot models a drive at the joint (a gear ratio other
    /// than 1 or a motor's inertia or friction).
    pub drive: bool,
    /// Its motor's envelope, motor side.
    pub motor: MotorEnvelope,
}

impl SizedJoint {
    /// A joint named `name` with `limits`, without a drive or a motor.
    pub fn new(name: &str, limits: Limits) -> Self {
        SizedJoint { name: name.to_string(), limits, gear_ratio: 1.0, drive: false, motor: MotorEnvelope::default() }
    }

    /// Every joint of `loaded`, in the robot's order.
    pub fn of(loaded: &LoadedRobot) -> Vec<SizedJoint> {
        let joints = loaded.robot.joints();
        loaded
            .joint_names
            .iter()
            .zip(joints)
            .enumerate()
            .map(|(i, (name, j))| SizedJoint {
                gear_ratio: j.drive.gear_ratio,
                drive: j.drive != Drive::default(),
                motor: loaded.motor(i),
                ..SizedJoint::new(name, j.limits)
            })
            .collect()
    }

    /// The gear ratio the motor side is reported through: the joint's where
    /// it has a drive or a motor envelope, `None` otherwise and for a gear
    /// ratio of 0 (a drive without a motor).
    pub fn motor_ratio(&self) -> Option<f64> {
        ((self.drive || self.motor.is_given()) && self.gear_ratio != 0.0).then_some(self.gear_ratio)
    }
}

/// What one joint does over a run, and how that compares with its limits
/// and its motor's envelope.
///
/// Units are the joint's: N·m, rad/s for a revolute joint, N, m/s for a
/// prismatic one; power in W and energy in J; the motor side in N·m and
/// rad/s. A limit of zero (URDF files often write `effort="0"` for "not
/// given") counts as no limit. The motor-side figures are `None` for a
/// joint without a drive ([`SizedJoint::motor_ratio`]).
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
    /// The root mean square of q̇ over the samples.
    pub rms_velocity: f64,
    /// The largest mechanical power |τ·q̇|, W.
    pub peak_power: f64,
    /// The mean of τ·q̇ over the run's time, signed, W.
    pub mean_power: f64,
    /// The root mean square of τ·q̇ over the run's time, W.
    pub rms_power: f64,
    /// The work the drive supplies, ∫(τ·q̇)⁺ dt, J.
    pub energy: f64,
    /// The work the joint returns to the drive, ∫(τ·q̇)⁻ dt as a positive number, J.
    pub regenerated_energy: f64,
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
    /// The gear ratio G the motor side is seen through.
    pub gear_ratio: Option<f64>,
    /// The largest motor torque |τ/G|, N·m.
    pub peak_motor_torque: Option<f64>,
    /// The RMS motor torque, RMS τ over |G|, N·m.
    pub rms_motor_torque: Option<f64>,
    /// The largest motor speed |G·q̇|, rad/s.
    pub peak_motor_speed: Option<f64>,
    /// The RMS motor speed, |G| times RMS q̇, rad/s.
    pub rms_motor_speed: Option<f64>,
    /// The motor's rated (continuous) torque, N·m, if given.
    pub motor_rated_torque: Option<f64>,
    /// The motor's peak torque, N·m, if given.
    pub motor_peak_torque: Option<f64>,
    /// The motor's maximum speed, rad/s, if given.
    pub motor_max_speed: Option<f64>,
    /// RMS motor torque over the rated torque.
    pub rated_torque_share: Option<f64>,
    /// Peak motor torque over the motor's peak torque.
    pub peak_torque_share: Option<f64>,
    /// Peak motor speed over the motor's maximum speed.
    pub max_speed_share: Option<f64>,
    /// Whether the RMS motor torque is above the rated torque.
    pub rated_torque_exceeded: bool,
    /// Whether the peak motor torque is above the motor's peak torque.
    pub peak_torque_exceeded: bool,
    /// Whether the peak motor speed is above the motor's maximum speed.
    pub max_speed_exceeded: bool,
}

impl JointSummary {
    /// Whether the run goes beyond any of the joint's limits or its motor's envelope.
    pub fn exceeded(&self) -> bool {
        self.effort_exceeded
            || self.velocity_exceeded
            || self.rated_torque_exceeded
            || self.peak_torque_exceeded
            || self.max_speed_exceeded
    }
}

/// The robot's power and energy over a run: the energies are the sums of
/// the joints' (each drive supplies and takes back its own); the powers are
/// of the robot's net power Σ τ·q̇ at each time, what a supply shared by
/// the drives delivers.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct RobotTotal {
    /// The largest |Σ τ·q̇|, W.
    pub peak_power: f64,
    /// The mean of Σ τ·q̇ over the run's time, W.
    pub mean_power: f64,
    /// The RMS of Σ τ·q̇ over the run's time, W.
    pub rms_power: f64,
    /// The sum of the joints' energies, J.
    pub energy: f64,
    /// The sum of the joints' regenerated energies, J.
    pub regenerated_energy: f64,
}

/// The [`JointSummary`] of every joint of a run, in the robot's order, and the robot's total.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSummary {
    /// One summary per joint.
    pub joints: Vec<JointSummary>,
    /// The robot's power and energy.
    pub total: RobotTotal,
}

impl RunSummary {
    /// The summary of a run of `joints`, from its samples: the times `t`,
    /// s (increasing), and `tau` and `qd`, one row of dof values per sample
    /// (row-major). A run of no samples has peaks, RMS and energies of zero;
    /// a run of one sample lasts no time, and has no energy.
    pub fn new(joints: &[SizedJoint], t: &[f64], tau: &[f64], qd: &[f64]) -> Self {
        let dof = joints.len().max(1);
        let column = |values: &[f64], i: usize| values.iter().skip(i).step_by(dof).copied().collect::<Vec<_>>();
        let summaries: Vec<JointSummary> =
            joints.iter().enumerate().map(|(i, j)| joint_summary(j, t, &column(tau, i), &column(qd, i))).collect();
        let net: Vec<f64> =
            tau.chunks(dof).zip(qd.chunks(dof)).map(|(t, v)| t.iter().zip(v).map(|(t, v)| t * v).sum()).collect();
        let work = Work::of(t, &net);
        let total = RobotTotal {
            peak_power: peak(&net),
            mean_power: work.mean,
            rms_power: work.rms,
            energy: summaries.iter().map(|j| j.energy).sum(),
            regenerated_energy: summaries.iter().map(|j| j.regenerated_energy).sum(),
        };
        RunSummary { joints: summaries, total }
    }

    /// Whether any joint exceeds a limit or its motor's envelope.
    pub fn exceeded(&self) -> bool {
        self.joints.iter().any(JointSummary::exceeded)
    }
}

/// The largest |x|, 0 for none.
fn peak(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// The root mean square over the samples, 0 for none.
fn rms(values: &[f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    (values.iter().map(|x| x * x).sum::<f64>() / values.len() as f64).sqrt()
}

/// A power's integrals over a run's time, by the trapezoid rule.
#[derive(Debug, PartialEq)]
struct Work {
    mean: f64,
    rms: f64,
    /// ∫P⁺ dt.
    supplied: f64,
    /// ∫P⁻ dt, positive.
    returned: f64,
}

impl Work {
    /// The integrals of the power `p` sampled at the times `t`; over a run
    /// that lasts no time, the mean and RMS of its samples.
    fn of(t: &[f64], p: &[f64]) -> Self {
        let (mut integral, mut square, mut supplied, mut returned) = (0.0, 0.0, 0.0, 0.0);
        for (t, p) in t.windows(2).zip(p.windows(2)) {
            let (dt, a, b) = (t[1] - t[0], p[0], p[1]);
            integral += 0.5 * (a + b) * dt;
            square += 0.5 * (a * a + b * b) * dt;
            if a * b < 0.0 {
                // The straight line from a to b crosses zero a/(a − b) of the way along.
                let s = a / (a - b);
                let (first, second) = (0.5 * a * s * dt, 0.5 * b * (1.0 - s) * dt);
                let (up, down) = if a > 0.0 { (first, -second) } else { (second, -first) };
                supplied += up;
                returned += down;
            } else if a + b > 0.0 {
                supplied += 0.5 * (a + b) * dt;
            } else {
                returned -= 0.5 * (a + b) * dt;
            }
        }
        let duration = match (t.first(), t.last()) {
            (Some(t0), Some(t1)) => t1 - t0,
            _ => 0.0,
        };
        let (mean, rms) = if duration > 0.0 {
            (integral / duration, (square / duration).sqrt())
        } else if p.is_empty() {
            (0.0, 0.0)
        } else {
            (p.iter().sum::<f64>() / p.len() as f64, rms(p))
        };
        Work { mean, rms, supplied, returned }
    }
}

/// The share of `limit` that `value` uses, and whether it goes beyond it.
fn against(value: Option<f64>, limit: Option<f64>) -> (Option<f64>, bool) {
    match (value, limit) {
        (Some(v), Some(l)) => (Some(v / l), v > l),
        _ => (None, false),
    }
}

/// The summary of one joint from the times and its τ and q̇ at every sample.
fn joint_summary(joint: &SizedJoint, t: &[f64], tau: &[f64], qd: &[f64]) -> JointSummary {
    let power: Vec<f64> = tau.iter().zip(qd).map(|(t, v)| t * v).collect();
    let work = Work::of(t, &power);
    let (peak_effort, rms_effort) = (peak(tau), rms(tau));
    let (peak_velocity, rms_velocity) = (peak(qd), rms(qd));
    let limit = |l: Option<f64>| l.filter(|l| *l > 0.0 && l.is_finite());
    let (effort_limit, velocity_limit) = (limit(joint.limits.effort), limit(joint.limits.velocity));
    let gear_ratio = joint.motor_ratio();
    let g = gear_ratio.map(f64::abs);
    let (peak_motor_torque, rms_motor_torque) = (g.map(|g| peak_effort / g), g.map(|g| rms_effort / g));
    let (peak_motor_speed, rms_motor_speed) = (g.map(|g| g * peak_velocity), g.map(|g| g * rms_velocity));
    let motor = joint.motor;
    let (rated_torque_share, rated_torque_exceeded) = against(rms_motor_torque, motor.rated_torque);
    let (peak_torque_share, peak_torque_exceeded) = against(peak_motor_torque, motor.peak_torque);
    let (max_speed_share, max_speed_exceeded) = against(peak_motor_speed, motor.max_speed);
    let (effort_share, effort_exceeded) = against(Some(peak_effort), effort_limit);
    let (velocity_share, velocity_exceeded) = against(Some(peak_velocity), velocity_limit);
    JointSummary {
        joint: joint.name.clone(),
        peak_effort,
        rms_effort,
        peak_velocity,
        rms_velocity,
        peak_power: peak(&power),
        mean_power: work.mean,
        rms_power: work.rms,
        energy: work.supplied,
        regenerated_energy: work.returned,
        effort_limit,
        velocity_limit,
        effort_share,
        velocity_share,
        effort_exceeded,
        velocity_exceeded,
        gear_ratio,
        peak_motor_torque,
        rms_motor_torque,
        peak_motor_speed,
        rms_motor_speed,
        motor_rated_torque: motor.rated_torque,
        motor_peak_torque: motor.peak_torque,
        motor_max_speed: motor.max_speed,
        rated_torque_share,
        peak_torque_share,
        max_speed_share,
        rated_torque_exceeded,
        peak_torque_exceeded,
        max_speed_exceeded,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn joints(names: &[&str], limits: &[Limits]) -> Vec<SizedJoint> {
        names.iter().zip(limits).map(|(n, l)| SizedJoint::new(n, *l)).collect()
    }

    #[test]
    fn columns_are_joints_and_zero_limits_are_none() {
        let limits = [Limits { effort: Some(0.0), velocity: None, position: None }, Limits::default()];
        let joints = joints(&["a", "b"], &limits);
        // Rows (τa, τb) and (q̇a, q̇b) at two samples.
        let s = RunSummary::new(&joints, &[0.0, 1.0], &[1.0, -2.0, -3.0, 0.0], &[2.0, 1.0, 0.5, -4.0]);
        let [a, b] = [&s.joints[0], &s.joints[1]];
        assert_eq!((a.peak_effort, a.peak_velocity, a.peak_power), (3.0, 2.0, 2.0));
        assert_eq!((b.peak_effort, b.peak_velocity, b.peak_power), (2.0, 4.0, 2.0));
        assert_eq!((a.effort_limit, a.effort_share), (None, None));
        assert_eq!((a.gear_ratio, a.peak_motor_torque), (None, None), "no drive, no motor side");
        assert!(!s.exceeded());
        let empty = RunSummary::new(&joints, &[], &[], &[]);
        assert_eq!((empty.joints[1].rms_effort, empty.joints[1].energy, empty.total.rms_power), (0.0, 0.0, 0.0));
    }

    /// The times 0, dt, …, T of `n` intervals.
    fn times(n: usize, duration: f64) -> Vec<f64> {
        (0..=n).map(|k| duration * k as f64 / n as f64).collect()
    }

    #[test]
    fn constant_torque_at_constant_speed_supplies_tau_qd_t() {
        // τ = 3 N·m at q̇ = 1.5 rad/s for 2 s: P = 4.5 W throughout, 9 J.
        let t = times(7, 2.0);
        let joint = [SizedJoint::new("j", Limits::default())];
        let s = RunSummary::new(&joint, &t, &vec![3.0; t.len()], &vec![1.5; t.len()]);
        let j = &s.joints[0];
        assert!((j.energy - 9.0).abs() < 1e-14, "{}", j.energy);
        assert_eq!((j.regenerated_energy, j.mean_power, j.rms_power), (0.0, 4.5, 4.5));
        // Driven backwards (τ and q̇ opposed), the same work comes back.
        let back = RunSummary::new(&joint, &t, &vec![-3.0; t.len()], &vec![1.5; t.len()]);
        assert!((back.joints[0].regenerated_energy - 9.0).abs() < 1e-14);
        assert_eq!((back.joints[0].energy, back.joints[0].mean_power), (0.0, -4.5));
    }

    #[test]
    fn a_sinusoid_has_its_analytic_mean_and_rms_power() {
        // τ = A sin ωt, q̇ = B sin(ωt + φ) over one period T = 1 s: P = (AB/2)(cos φ − cos(2ωt + φ)),
        // of mean AB cos φ / 2, mean square (AB)² (2 + cos 2φ) / 8, and ∫|P| dt = (AB/π)(sin φ + (π/2 − φ) cos φ).
        let (a, b, w, phi) = (4.0, 0.5, 2.0 * std::f64::consts::PI, 0.6f64);
        let t = times(20_000, 1.0);
        let tau: Vec<f64> = t.iter().map(|t| a * (w * t).sin()).collect();
        let qd: Vec<f64> = t.iter().map(|t| b * (w * t + phi).sin()).collect();
        let s = RunSummary::new(&[SizedJoint::new("j", Limits::default())], &t, &tau, &qd);
        let j = &s.joints[0];
        let mean = a * b * phi.cos() / 2.0;
        let rms = a * b * ((2.0 + (2.0 * phi).cos()) / 8.0).sqrt();
        let absolute = a * b / std::f64::consts::PI * (phi.sin() + (std::f64::consts::FRAC_PI_2 - phi) * phi.cos());
        assert!((j.mean_power - mean).abs() < 1e-8, "{} vs {mean}", j.mean_power);
        assert!((j.rms_power - rms).abs() < 1e-8, "{} vs {rms}", j.rms_power);
        assert!((j.energy - j.regenerated_energy - mean).abs() < 1e-8);
        let both = j.energy + j.regenerated_energy;
        assert!((both - absolute).abs() < 1e-7, "{both} vs {absolute}");
    }

    #[test]
    fn a_sign_change_splits_the_interval_where_power_crosses_zero() {
        // P from 2 W to −1 W over 3 s crosses zero after 2 s: 2 J supplied, 0.5 J returned.
        let work = Work::of(&[0.0, 3.0], &[2.0, -1.0]);
        assert_eq!((work.supplied, work.returned), (2.0, 0.5));
        let work = Work::of(&[0.0, 3.0], &[-1.0, 2.0]);
        assert_eq!((work.supplied, work.returned), (2.0, 0.5));
        // One sample lasts no time: no work, the sample's power as mean and RMS.
        assert_eq!(Work::of(&[1.0], &[-2.0]), Work { mean: -2.0, rms: 2.0, supplied: 0.0, returned: 0.0 });
    }

    #[test]
    fn the_motor_side_is_the_joint_side_through_the_gear_ratio() {
        let motor = MotorEnvelope { rated_torque: Some(0.1), peak_torque: Some(0.5), max_speed: Some(300.0) };
        let geared = SizedJoint { gear_ratio: -40.0, drive: true, motor, ..SizedJoint::new("g", Limits::default()) };
        // A motor envelope without a drive is a direct drive: G = 1.
        let direct = SizedJoint { motor, ..SizedJoint::new("d", Limits::default()) };
        // The geared joint at τ = ±8 N·m, q̇ = 5 then −10 rad/s; the direct one well within its motor.
        let (tau, qd) = ([8.0, 0.08, -8.0, 0.04], [5.0, 0.1, -10.0, 0.2]);
        let s = RunSummary::new(&[geared, direct], &[0.0, 1.0], &tau, &qd);
        let [g, d] = [&s.joints[0], &s.joints[1]];
        assert_eq!(g.gear_ratio, Some(-40.0));
        assert_eq!((g.peak_motor_torque, g.rms_motor_torque), (Some(0.2), Some(0.2)));
        assert_eq!((g.peak_motor_speed, g.rms_motor_speed), (Some(400.0), Some(40.0 * 62.5f64.sqrt())));
        // RMS 0.2 of a rated 0.1, peak 0.2 of 0.5, 400 rad/s of 300.
        assert_eq!((g.rated_torque_share, g.peak_torque_share), (Some(2.0), Some(0.4)));
        assert_eq!(g.max_speed_share, Some(400.0 / 300.0));
        assert_eq!((g.rated_torque_exceeded, g.peak_torque_exceeded, g.max_speed_exceeded), (true, false, true));
        assert_eq!((d.gear_ratio, d.peak_motor_torque, d.peak_motor_speed), (Some(1.0), Some(0.08), Some(0.2)));
        assert!(!d.exceeded() && s.exceeded());
        // A gear ratio of 0 is a drive without a motor: no motor side.
        let none = SizedJoint { gear_ratio: 0.0, drive: true, ..SizedJoint::new("z", Limits::default()) };
        assert_eq!(none.motor_ratio(), None);
    }

    #[test]
    fn the_robot_total_sums_energies_and_nets_power() {
        // Joint a supplies 2 W while b returns 2 W: the net power is zero.
        let joints = joints(&["a", "b"], &[Limits::default(); 2]);
        let s = RunSummary::new(
            &joints,
            &[0.0, 1.0, 2.0],
            &[1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
            &[2.0, -2.0, 2.0, -2.0, 2.0, -2.0],
        );
        assert_eq!(
            s.total,
            RobotTotal { peak_power: 0.0, mean_power: 0.0, rms_power: 0.0, energy: 4.0, regenerated_energy: 4.0 }
        );
    }
}

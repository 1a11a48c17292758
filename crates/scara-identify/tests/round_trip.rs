//! Identification end to end on the Puma 560: an exciting motion, torques
//! of the true robot with 1 % noise, identification from a robot whose
//! masses and inertias are 70 % off, predictions on a fresh motion, a
//! consistent robot; and an exact fit on 10⁵ noiseless samples (its time is
//! a benchmark: `cargo bench -p scara-benches --bench identification`).
#![allow(clippy::needless_range_loop)]

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::{rnea_into, robots, Friction, Link, Robot, State, Workspace};
use scara_identify::{
    base_parameters, consistent_parameters, excitation, identify, is_consistent, predict, robot_with_parameters, Data,
    Excitation, ExcitationLimits, Weights, BASE_SEED,
};

fn samples(e: &Excitation, n: usize, dt: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let dof = e.dof();
    let (mut q, mut qd, mut qdd) = (vec![0.0; n * dof], vec![0.0; n * dof], vec![0.0; n * dof]);
    for k in 0..n {
        let at = k * dof..(k + 1) * dof;
        e.sample(k as f64 * dt, &mut q[at.clone()], &mut qd[at.clone()], &mut qdd[at]);
    }
    (q, qd, qdd)
}

fn torques<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
    let dof = robot.dof();
    let mut ws = Workspace::new();
    let mut tau = vec![0.0; q.len()];
    for (k, out) in tau.chunks_exact_mut(dof).enumerate() {
        let at = k * dof..(k + 1) * dof;
        rnea_into(robot, &mut ws, &State::new(&q[at.clone()], &qd[at.clone()]), &qdd[at], Friction::Included, out)
            .unwrap();
    }
    tau
}

fn with_friction(robot: Robot<6>) -> Robot<6> {
    let joints: Vec<_> = robot.joints().iter().map(|j| j.with_friction(1.0, 0.5).with_armature(0.2)).collect();
    Robot::chain(&joints).unwrap()
}

/// The same kinematics, masses and inertias scaled by 1.7 and 0.3 in turn.
fn wrong(robot: &Robot<6>) -> Robot<6> {
    let joints: Vec<_> = robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let f = if i % 2 == 0 { 1.7 } else { 0.3 };
            j.with_link(Link::new(j.link.mass * f, j.link.com, j.link.inertia * f))
        })
        .collect();
    Robot::chain(&joints).unwrap()
}

#[test]
fn puma_round_trip() {
    let truth = with_friction(robots::puma560());
    let base = base_parameters(&truth, Friction::Included, BASE_SEED).unwrap();
    let limits = ExcitationLimits::of(&truth);
    let e = excitation(&truth, &base, 10.0, 5, 0, &limits, 200).unwrap();
    let (q, qd, qdd) = samples(&e, 5000, 0.002);
    let mut tau = torques(&truth, &q, &qd, &qdd);
    let dof = 6;
    let range: Vec<f64> = (0..dof)
        .map(|j| {
            let column = tau.iter().skip(j).step_by(dof);
            column.clone().fold(f64::NEG_INFINITY, |m, &x| m.max(x)) - column.fold(f64::INFINITY, |m, &x| m.min(x))
        })
        .collect();
    let mut rng = StdRng::seed_from_u64(3);
    for (k, t) in tau.iter_mut().enumerate() {
        *t += 0.01 * range[k % dof] * rng.random_range(-1.0..1.0) * 3f64.sqrt();
    }
    let prior = wrong(&truth);
    let prior_base = base_parameters(&prior, Friction::Included, BASE_SEED).unwrap();
    assert_eq!(prior_base.independent, base.independent);
    let names: Vec<String> = (1..=dof).map(|j| format!("j{j}")).collect();
    let fit =
        identify(&prior, &prior_base, &Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau }, &Weights::Auto, &names).unwrap();
    for k in 0..base.len() {
        let off = (fit.estimates[k] - base.values[k]).abs();
        assert!(
            off <= 4.0 * fit.std_devs[k] + 1e-9,
            "{}: {} vs {} ± {}",
            base.names[k],
            fit.estimates[k],
            base.values[k],
            fit.std_devs[k]
        );
    }
    for j in 0..dof {
        // Uniform noise of half-width √3·1 % has RMS 1 % of the range.
        assert!(fit.residual_rms[j] < 1.1 * 0.01 * range[j], "joint {j}: {} vs {}", fit.residual_rms[j], range[j]);
    }
    // A fresh motion.
    let e2 = excitation(&truth, &base, 7.0, 4, 9, &limits, 20).unwrap();
    let (q2, qd2, qdd2) = samples(&e2, 2000, 0.0035);
    let predicted = predict(&prior, &prior_base, &fit.estimates, &q2, &qd2, &qdd2).unwrap();
    let exact = torques(&truth, &q2, &qd2, &qdd2);
    for j in 0..dof {
        let rms = (predicted.iter().zip(&exact).skip(j).step_by(dof).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
            / 2000.0)
            .sqrt();
        assert!(rms < 0.01 * range[j], "joint {j}: prediction error {rms} vs noise {}", 0.01 * range[j]);
    }
    let pi = consistent_parameters(&prior, &prior_base, &fit.estimates, &fit.std_devs).unwrap();
    let robot = robot_with_parameters(&prior, Friction::Included, &pi).unwrap();
    assert!(is_consistent(&robot, 1e-9));
    let again = base_parameters(&robot, Friction::Included, BASE_SEED).unwrap();
    for k in 0..base.len() {
        assert!(
            (again.values[k] - fit.estimates[k]).abs() <= 3.0 * fit.std_devs[k] + 1e-6 * fit.estimates[k].abs() + 1e-9
        );
    }
}

#[test]
fn hundred_thousand_noiseless_samples_fit_exactly() {
    let truth = with_friction(robots::puma560());
    let base = base_parameters(&truth, Friction::Included, BASE_SEED).unwrap();
    let e = excitation(&truth, &base, 10.0, 5, 0, &ExcitationLimits::of(&truth), 8).unwrap();
    let (q, qd, qdd) = samples(&e, 100_000, 1e-4);
    let tau = torques(&truth, &q, &qd, &qdd);
    let names: Vec<String> = (1..=6).map(|j| format!("j{j}")).collect();
    let fit = identify(&truth, &base, &Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau }, &Weights::None, &names).unwrap();
    let largest = tau.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
    assert!(fit.residual_rms.iter().all(|r| *r < 1e-5 * largest), "{:?}", fit.residual_rms);
}

/// A search or a motion too large to finish or to hold is refused up front.
#[test]
fn excitations_past_their_bounds_are_refused_before_any_work() {
    let robot: Robot<6> = robots::puma560();
    let base = base_parameters(&robot, Friction::Excluded, BASE_SEED).unwrap();
    let limits = ExcitationLimits::of(&robot);
    let e = excitation(&robot, &base, 10.0, 5, 0, &limits, 100_000_000).unwrap_err();
    assert!(e.to_string().contains("ask for fewer evaluations"), "{e}");
    let e = excitation(&robot, &base, 10.0, 5, 0, &limits, 8).unwrap();
    assert!(e.motion(1e-3).is_ok());
    for step in [1e-9, 0.0, -1.0, f64::NAN] {
        let refused = e.motion(step).unwrap_err();
        assert!(refused.to_string().contains("waypoints"), "{step}: {refused}");
    }
}

/// Finite data whose products overflow are a numerical error naming the
/// sample and the joint, not data that fail to excite the parameters.
#[test]
fn data_whose_products_overflow_are_refused_as_such() {
    let robot: Robot<6> = robots::puma560();
    let base = base_parameters(&robot, Friction::Excluded, BASE_SEED).unwrap();
    let names: Vec<String> = (1..=6).map(|j| format!("j{j}")).collect();
    let n = 200;
    let q: Vec<f64> = (0..n * 6).map(|k| (k as f64 * 0.37).sin()).collect();
    let qdd = vec![0.5; n * 6];
    let tau = vec![1.0; n * 6];
    for speed in [1e100, 1e160] {
        let mut qd: Vec<f64> = (0..n * 6).map(|k| (k as f64 * 0.11).cos()).collect();
        qd[7 * 6 + 2] = speed;
        let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
        let e = identify(&robot, &base, &data, &Weights::None, &names).unwrap_err();
        assert!(matches!(e, scara_identify::IdentifyError::NonFinite { .. }), "{speed:e}: {e}");
        assert!(e.to_string().contains("at sample"), "{e}");
    }
}

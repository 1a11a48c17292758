//! The rules of a fit: noise-free data fit exactly under automatic weights,
//! given weights are bounded in ratio, one rank rule for the base parameters
//! and the fit (a well-excited 7-axis arm is identified, a weakly excited
//! combination warned of, not refused), the standard parameters the torques
//! cannot determine named, a second recording predicted, and the loops
//! stoppable from outside.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::FRAC_PI_2;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::nalgebra::Vector3;
use scara_core::{rnea_into, robots, Friction, Joint, JointType, Link, Robot, State, Workspace};
use scara_identify::{
    base_parameters, identify, interruptible, parameter_names, validate, Data, IdentifyError, Weights, BASE_SEED,
};

/// A 7-axis arm of the Panda's proportions, with friction and armature.
fn seven_axis() -> Robot<7> {
    let r = JointType::Revolute;
    let rows = [
        (0.333, 0.0, -FRAC_PI_2, 4.97),
        (0.0, 0.0, FRAC_PI_2, 0.646),
        (0.316, 0.0825, FRAC_PI_2, 3.228),
        (0.0, -0.0825, -FRAC_PI_2, 3.587),
        (0.384, 0.0, FRAC_PI_2, 1.225),
        (0.0, 0.088, FRAC_PI_2, 1.666),
        (0.107, 0.0, 0.0, 0.19),
    ];
    let joints: Vec<Joint> = rows
        .iter()
        .enumerate()
        .map(|(i, &(d, a, alpha, m))| {
            let c = Vector3::new(0.01 * (i as f64 + 1.0), -0.02, 0.03 - 0.005 * i as f64);
            let moments = [0.02 * m, 0.025 * m, 0.015 * m, 0.001 * m, -0.0005 * m, 0.0008 * m];
            Joint::dh(r, 0.0, d, a, alpha)
                .with_link(Link::from_components(m, c, moments))
                .with_friction(0.3 + 0.1 * i as f64, 0.2)
                .with_armature(0.05)
        })
        .collect();
    Robot::chain(&joints).unwrap()
}

fn names(dof: usize) -> Vec<String> {
    (1..=dof).map(|j| format!("j{j}")).collect()
}

/// `states` random states and the robot's torques at them, with uniform
/// noise of RMS `noise` times each joint's torque range.
fn random_data<const N: usize>(robot: &Robot<N>, states: usize, noise: f64, seed: u64) -> [Vec<f64>; 4] {
    let dof = robot.dof();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut draw =
        |scale: f64| -> Vec<f64> { (0..states * dof).map(|_| scale * rng.random_range(-1.0..1.0)).collect() };
    let (q, qd, qdd) = (draw(3.0), draw(2.0), draw(5.0));
    let mut tau = vec![0.0; states * dof];
    let mut ws = Workspace::new();
    for (k, out) in tau.chunks_exact_mut(dof).enumerate() {
        let at = k * dof..(k + 1) * dof;
        rnea_into(robot, &mut ws, &State::new(&q[at.clone()], &qd[at.clone()]), &qdd[at], Friction::Included, out)
            .unwrap();
    }
    let range: Vec<f64> = (0..dof)
        .map(|j| {
            let column = tau.iter().skip(j).step_by(dof);
            column.clone().fold(f64::NEG_INFINITY, |m, &x| m.max(x)) - column.fold(f64::INFINITY, |m, &x| m.min(x))
        })
        .collect();
    for (k, t) in tau.iter_mut().enumerate() {
        *t += noise * range[k % dof] * rng.random_range(-1.0..1.0) * 3f64.sqrt();
    }
    [q, qd, qdd, tau]
}

/// The Puma 560, its base parameters, and 400 random states with its
/// noise-free torques.
fn noise_free_puma(seed: u64) -> (Robot<6>, scara_identify::BaseParameters, [Vec<f64>; 4]) {
    let truth: Robot<6> = robots::puma560();
    let base = base_parameters(&truth, Friction::Included, BASE_SEED).unwrap();
    let data = random_data(&truth, 400, 0.0, seed);
    (truth, base, data)
}

/// Noise-free torques leave residuals of rounding (often exactly 0): their
/// automatic weights must not be 1/0, and the fit is exact.
#[test]
fn noise_free_data_fit_exactly_with_automatic_weights() {
    let (truth, base, [q, qd, qdd, tau]) = noise_free_puma(1);
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    for weights in [Weights::Auto, Weights::None] {
        let fit = identify(&truth, &base, &data, &weights, &names(6)).unwrap();
        assert!(fit.weights.iter().all(|w| w.is_finite() && *w > 0.0 && *w <= 1.0), "{:?}", fit.weights);
        for k in 0..base.len() {
            let off = (fit.estimates[k] - base.values[k]).abs();
            assert!(off <= 1e-6 * (1.0 + base.values[k].abs()), "{weights:?} {}: {off:e}", base.names[k]);
        }
    }
    // A joint whose torques are exactly zero (no friction, no gravity load on it) fits too.
    let mut zero = tau.clone();
    zero.iter_mut().skip(5).step_by(6).for_each(|t| *t = 0.0);
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &zero };
    let fit = identify(&truth, &base, &data, &Weights::Auto, &names(6)).unwrap();
    assert!(fit.estimates.iter().all(|x| x.is_finite()), "{:?}", fit.estimates);
    // Every residual exactly zero (torques all zero, fitted by β = 0): the
    // weights fall back to ordinary least squares, not 1/0.
    let none = vec![0.0; tau.len()];
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &none };
    let fit = identify(&truth, &base, &data, &Weights::Auto, &names(6)).unwrap();
    assert!(fit.weights.iter().all(|w| *w == 1.0), "{:?}", fit.weights);
    assert!(fit.estimates.iter().all(|x| *x == 0.0), "{:?}", fit.estimates);
}

/// One vertical joint always turning one way at nearly one speed: its
/// viscous and Coulomb columns (q̇ and sign q̇ = 1) differ by `wobble`.
fn turning_at_nearly_one_speed(wobble: f64) -> (Robot<1>, [Vec<f64>; 4]) {
    let joint = Joint::dh(JointType::Revolute, 0.0, 0.0, 0.5, 0.0)
        .with_link(Link::from_components(2.0, Vector3::new(-0.25, 0.0, 0.0), [0.01, 0.2, 0.2, 0.0, 0.0, 0.0]))
        .with_friction(0.4, 0.3)
        .with_armature(0.05);
    let robot: Robot<1> = Robot::chain(&[joint]).unwrap();
    let n = 2000;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * 0.01).collect();
    let qd: Vec<f64> = t.iter().map(|t| 1.0 + wobble * (3.0 * t).sin()).collect();
    let qdd: Vec<f64> = t.iter().map(|t| 3.0 * wobble * (3.0 * t).cos() + (0.7 * t).sin()).collect();
    let q: Vec<f64> = t.clone();
    let mut tau = vec![0.0; n];
    let mut ws = Workspace::new();
    for k in 0..n {
        rnea_into(
            &robot,
            &mut ws,
            &State::new(&q[k..k + 1], &qd[k..k + 1]),
            &qdd[k..k + 1],
            Friction::Included,
            &mut tau[k..k + 1],
        )
        .unwrap();
    }
    (robot, [q, qd, qdd, tau])
}

/// The fit refuses by the rank rule that chose the base parameters
/// (relative singular value 1e-8), not by a stricter one of its own: a
/// direction excited at 10⁻⁷ is identified, warned of with its σ; one at
/// 10⁻¹¹ is refused.
#[test]
fn a_weakly_excited_combination_is_warned_of_and_an_unexcited_one_refused() {
    let (robot, [q, qd, qdd, tau]) = turning_at_nearly_one_speed(1e-6);
    let base = base_parameters(&robot, Friction::Included, BASE_SEED).unwrap();
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    let fit = identify(&robot, &base, &data, &Weights::Auto, &names(1)).unwrap();
    let warnings = fit.warnings(&base, &parameter_names(1, Friction::Included));
    assert!(!fit.weakly_identified.is_empty(), "{warnings:?}");
    assert!(warnings.iter().any(|w| w.contains("weakly identified") && w.contains(" ± ")), "{warnings:?}");
    let (robot, [q, qd, qdd, tau]) = turning_at_nearly_one_speed(1e-11);
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    let e = identify(&robot, &base, &data, &Weights::Auto, &names(1)).unwrap_err();
    assert!(matches!(e, IdentifyError::RankDeficient { .. }), "{e}");
}

/// Given weights whose ratio f64 cannot carry are refused naming the joint,
/// whichever end is extreme; weights within it scale out of the estimates.
#[test]
fn given_weights_past_what_f64_carries_are_refused_naming_the_joint() {
    let (truth, base, [q, qd, qdd, tau]) = noise_free_puma(2);
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    for (w1, lightest) in [(1e-50, "j1"), (1e20, "j2"), (1e-13, "j1")] {
        let weights = Weights::Given(vec![w1, 1.0, 1.0, 1.0, 1.0, 1.0]);
        let e = identify(&truth, &base, &data, &weights, &names(6)).unwrap_err();
        assert!(matches!(e, IdentifyError::Weights { .. }), "{w1:e}: {e}");
        assert!(e.to_string().contains(&format!("joint {lightest}'s weight")), "{w1:e}: {e}");
    }
    for w1 in [1e-11, 1e11, 1e-300] {
        let scaled = Weights::Given(vec![w1; 6]);
        let fit = identify(&truth, &base, &data, &scaled, &names(6)).unwrap();
        assert!(fit.weights.iter().all(|w| *w == 1.0));
    }
    let fit = identify(&truth, &base, &data, &Weights::Given(vec![1e-11, 1.0, 1.0, 1.0, 1.0, 1.0]), &names(6)).unwrap();
    for k in 0..base.len() {
        let off = (fit.estimates[k] - base.values[k]).abs();
        assert!(off <= 1e-6 * (1.0 + base.values[k].abs()), "{}: {off:e}", base.names[k]);
    }
}

/// 3,000 random states of a 7-axis arm with 0.1 % noise excite every base
/// parameter the base parameters kept: identified, predicting a second
/// recording at the noise level, any weak combination warned of.
#[test]
fn well_excited_seven_axis_data_are_identified_not_refused() {
    let truth = seven_axis();
    let base = base_parameters(&truth, Friction::Included, BASE_SEED).unwrap();
    let [q, qd, qdd, tau] = random_data(&truth, 3000, 0.001, 3);
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    let [q2, qd2, qdd2, tau2] = random_data(&truth, 1000, 0.0, 4);
    let second = Data { q: &q2, qd: &qd2, qdd: &qdd2, tau: &tau2 };
    for weights in [Weights::Auto, Weights::None] {
        let fit = identify(&truth, &base, &data, &weights, &names(7)).unwrap();
        let rms = validate(&truth, &base, &fit.estimates, &second, &names(7)).unwrap();
        for j in 0..7 {
            assert!(
                rms[j] <= 2.0 * fit.residual_rms[j],
                "{weights:?} joint {j}: {} vs {}",
                rms[j],
                fit.residual_rms[j]
            );
        }
        let warnings = fit.warnings(&base, &parameter_names(7, Friction::Included));
        for &k in &fit.weakly_identified {
            assert!(warnings.iter().any(|w| w.contains(&base.names[k]) && w.contains("weakly")), "{warnings:?}");
        }
    }
}

/// The torques never determine the last link's mass of an arm alone (only
/// its first moments and inertias act about the last axis): it is named,
/// and a parameter that is determined (the first joint's viscous friction)
/// is not.
#[test]
fn standard_parameters_the_torques_cannot_determine_are_named() {
    let truth = seven_axis();
    let base = base_parameters(&truth, Friction::Included, BASE_SEED).unwrap();
    let standard = parameter_names(7, Friction::Included);
    let undetermined: Vec<&str> = base.undetermined().iter().map(|&c| standard[c].as_str()).collect();
    assert!(undetermined.contains(&"m7") && undetermined.contains(&"m1"), "{undetermined:?}");
    assert!(!undetermined.contains(&"fv1") && !undetermined.contains(&"fc7"), "{undetermined:?}");
    let [q, qd, qdd, tau] = random_data(&truth, 500, 0.0, 5);
    let fit =
        identify(&truth, &base, &Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau }, &Weights::Auto, &names(7)).unwrap();
    let warnings = fit.warnings(&base, &standard);
    assert!(warnings.iter().any(|w| w.contains("not determined") && w.contains("m7")), "{warnings:?}");
}

/// Data that excite no direction of a base parameter (the robot at rest)
/// are still refused, by the same rank rule.
#[test]
fn unexciting_data_are_refused_by_the_rank_rule() {
    let truth: Robot<6> = robots::puma560();
    let base = base_parameters(&truth, Friction::Included, BASE_SEED).unwrap();
    let still = vec![0.0; 600];
    let data = Data { q: &still, qd: &still, qdd: &still, tau: &still };
    let e = identify(&truth, &base, &data, &Weights::Auto, &names(6)).unwrap_err();
    assert!(matches!(e, IdentifyError::RankDeficient { .. }) && e.to_string().contains("rank tolerance"), "{e}");
}

/// A hook that says stop ends the loops with `Interrupted`; without one, or
/// after, the same work runs.
#[test]
fn the_loops_poll_the_interrupt_hook() {
    let truth: Robot<6> = robots::puma560();
    let stopped = interruptible(|| true, || base_parameters(&truth, Friction::Included, BASE_SEED));
    assert_eq!(stopped.unwrap_err(), IdentifyError::Interrupted);
    let base = base_parameters(&truth, Friction::Included, BASE_SEED).unwrap();
    let [q, qd, qdd, tau] = random_data(&truth, 100, 0.0, 6);
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    let stopped = interruptible(|| true, || identify(&truth, &base, &data, &Weights::Auto, &names(6)));
    assert!(matches!(stopped, Err(IdentifyError::Interrupted)));
    let calls = std::rc::Rc::new(std::cell::Cell::new(0));
    let counted = calls.clone();
    let fit = interruptible(
        move || {
            counted.set(counted.get() + 1);
            false
        },
        || identify(&truth, &base, &data, &Weights::Auto, &names(6)),
    );
    assert!(fit.is_ok() && calls.get() >= 100, "{}", calls.get());
}

/// Validation needs a sample, and finite data whose regressor overflows are
/// an error naming the sample and joint, not an RMS of infinity.
#[test]
fn validation_refuses_an_empty_or_overflowing_recording() {
    let (truth, base, [q, qd, qdd, tau]) = noise_free_puma(8);
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    let fit = identify(&truth, &base, &data, &Weights::Auto, &names(6)).unwrap();
    let empty = Data { q: &[], qd: &[], qdd: &[], tau: &[] };
    let e = validate(&truth, &base, &fit.estimates, &empty, &names(6)).unwrap_err();
    assert!(matches!(e, IdentifyError::NoSamples { .. }), "{e}");
    let fast: Vec<f64> = qd.iter().map(|v| v * 1e200).collect();
    let data = Data { q: &q, qd: &fast, qdd: &qdd, tau: &tau };
    let e = validate(&truth, &base, &fit.estimates, &data, &names(6)).unwrap_err();
    assert!(e.to_string().contains("overflow") && e.to_string().contains("of joint j"), "{e}");
}

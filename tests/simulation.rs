//! Motion over time: the seed's multibody run, forward integration that
//! round-trips inverse dynamics, energy conservation, computed-torque tracking.

use crate::common;

use common::*;
use scara_core::motion::{ConstantAcceleration, Interpolation, Motion, SampledMotion, Waypoints};
use scara_core::simulate::{
    forward, forward_by, prescribed, ComputedTorque, ForwardDynamics, Integrator, RecordedTorque, TimeGrid, ZeroTorque,
};
use scara_core::{kinetic_energy, potential_energy, robots, Friction, Joint, Link, Robot, State, Workspace};

/// The seed's prescribed motion: q̈ = (1, 1, 1) from its state.
fn seed_motion() -> ConstantAcceleration<'static> {
    let s = &robots::SEED_STATE;
    ConstantAcceleration::new(&s.q, &s.qd, &s.qdd).unwrap()
}

#[test]
fn the_seeds_multibody_run() {
    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();
    let grid = TimeGrid::new(0.25, 0.001).unwrap();
    let mut samples = 0;
    prescribed(&robot, &mut ws, &seed_motion(), grid, Friction::Included, |s| {
        let closed_form = s.closed_form.expect("the closed form applies to the seed SCARA");
        if s.t == 0.0 {
            let seed = [17.0 / 6.0, -1.0, 0.5 - 0.5 * 9.81];
            for method in [s.rnea, s.lagrange, closed_form] {
                assert_close(method, closed_form, 1e-12, "t = 0 against the closed form");
                assert_close(method, &seed, 1e-12, "t = 0 against the seed's figures");
            }
        }
        assert_close(s.rnea, closed_form, 1e-10, "RNEA vs closed form");
        assert_close(s.lagrange, closed_form, 1e-10, "Lagrange vs closed form");
        // The motion is the seed's: q̇ = (t + 0.5, t + 0.25, t + 0.125).
        assert_close(s.qd, &[s.t + 0.5, s.t + 0.25, s.t + 0.125], 1e-15, "the seed's velocities");
        samples += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(samples, 251);
}

#[test]
fn forward_integration_of_recorded_torques_reproduces_the_motion() {
    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();
    let grid = TimeGrid::new(0.25, 0.001).unwrap();
    let (mut times, mut taus, mut motion) = (vec![], vec![], vec![]);
    prescribed(&robot, &mut ws, &seed_motion(), grid, Friction::Included, |s| {
        times.push(s.t);
        taus.extend_from_slice(s.rnea);
        motion.push(s.q.to_vec());
        Ok(())
    })
    .unwrap();
    let mut input = RecordedTorque::new(3, &times, &taus).unwrap();
    let s = robots::SEED_STATE;
    let mut worst: f64 = 0.0;
    let mut k = 0;
    forward(&robot, &mut ws, &mut input, &s.state(), grid, Integrator::Rk4, Friction::Included, |f| {
        for (a, b) in f.q.iter().zip(&motion[k]) {
            worst = worst.max((a - b).abs());
        }
        k += 1;
        Ok(())
    })
    .unwrap();
    println!("round trip, RK4 at dt = 1 ms over 0.25 s: largest position error {worst:.3e}");
    assert!(worst <= 1e-8, "position error {worst:e}");
}

/// Total energy along a frictionless, unforced run of a 6-axis arm.
fn energy_drift(integrator: Integrator) -> (f64, usize) {
    let robot: Robot<6> = robots::puma560();
    let mut ws = Workspace::new();
    let mut energy_ws = Workspace::new();
    let (q0, qd0) = ([0.3, -0.8, 0.5, 0.2, -0.4, 0.9], [0.5, -0.3, 0.2, 1.0, -0.6, 0.4]);
    let mut energies = vec![];
    let grid = TimeGrid::new(2.0, 0.001).unwrap();
    let stats =
        forward(&robot, &mut ws, &mut ZeroTorque, &State::new(&q0, &qd0), grid, integrator, Friction::Excluded, |f| {
            let e = kinetic_energy(&robot, &mut energy_ws, &State::new(f.q, f.qd))?
                + potential_energy(&robot, &mut energy_ws, f.q)?;
            energies.push(e);
            Ok(())
        })
        .unwrap();
    let e0 = energies[0];
    let kinetic0 = kinetic_energy(&robot, &mut energy_ws, &State::new(&q0, &qd0)).unwrap();
    let drift = energies.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max) / kinetic0.max(e0.abs());
    (drift, stats.evaluations)
}

#[test]
fn an_unforced_frictionless_arm_conserves_energy() {
    let (rk4, rk4_evaluations) = energy_drift(Integrator::Rk4);
    let (dopri, dopri_evaluations) = energy_drift(Integrator::DormandPrince { rtol: 1e-10, atol: 1e-10 });
    println!("Puma 560, 2 s unforced: relative energy drift RK4 (1 ms) {rk4:.2e} ({rk4_evaluations} evaluations), Dormand-Prince (1e-10) {dopri:.2e} ({dopri_evaluations} evaluations)");
    assert!(rk4 < 1e-8, "RK4 drift {rk4:e}");
    assert!(dopri < 1e-7, "Dormand-Prince drift {dopri:e}");
}

#[test]
fn semi_implicit_euler_converges_to_rk4() {
    let robot: Robot<6> = robots::puma560();
    let mut ws = Workspace::new();
    let (q0, qd0) = ([0.3, -0.8, 0.5, 0.2, -0.4, 0.9], [0.5, -0.3, 0.2, 1.0, -0.6, 0.4]);
    let mut end = |integrator, dt| {
        let mut last = vec![];
        let grid = TimeGrid::new(0.5, dt).unwrap();
        forward(&robot, &mut ws, &mut ZeroTorque, &State::new(&q0, &qd0), grid, integrator, Friction::Included, |f| {
            last = f.q.to_vec();
            Ok(())
        })
        .unwrap();
        last
    };
    let reference = end(Integrator::Rk4, 1e-4);
    let mut error = |dt| {
        end(Integrator::SemiImplicitEuler, dt).iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
    };
    let (coarse, fine) = (error(2e-3), error(1e-3));
    // First order: halving the step halves the error.
    assert!(fine < 0.6 * coarse && fine > 0.4 * coarse, "errors {coarse:e} then {fine:e}");
}

#[test]
fn computed_torque_tracks_a_quintic_with_a_mismatched_model() {
    let mut rng = rng(21);
    let robot = random_arm(&mut rng);
    // The controller believes every link 10 % heavier than it is.
    let believed: Vec<Joint> = robot
        .joints()
        .iter()
        .map(|j| j.with_link(Link { mass: j.link.mass * 1.1, inertia: j.link.inertia * 1.1, ..j.link }))
        .collect();
    let model: Robot<CAP> = Robot::chain(&believed).unwrap();
    let times = [0.0, 1.0, 2.0];
    let q: Vec<f64> = (0..18).map(|k| if k < 6 { 0.0 } else { uniform(&mut rng, -1.0, 1.0) }).collect();
    let zeros = vec![0.0; 18];
    let motion = Waypoints::new(Interpolation::Quintic, 6, &times, &q, &zeros, &zeros).unwrap();
    // Critically damped error dynamics: K_d = 2√K_p.
    let (kp, kd) = ([400.0; 6], [40.0; 6]);
    let mut input = ComputedTorque { model: &model, motion, kp: &kp, kd: &kd };
    // Start off the motion by 0.2 rad or m on every joint.
    let (q0, qd0) = ([0.2; 6], [0.0; 6]);
    let mut errors = vec![];
    let (mut ws, mut desired) = (Workspace::new(), [[0.0; 6]; 3]);
    let grid = TimeGrid::new(2.0, 0.001).unwrap();
    forward(&robot, &mut ws, &mut input, &State::new(&q0, &qd0), grid, Integrator::Rk4, Friction::Included, |f| {
        let [q_d, qd_d, qdd_d] = &mut desired;
        motion.sample(f.t, q_d, qd_d, qdd_d);
        errors.push(f.q.iter().zip(q_d.iter()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max));
        Ok(())
    })
    .unwrap();
    let (first, last) = (errors[0], *errors.last().unwrap());
    println!("computed torque, 10 % mass error: tracking error {first:.3e} at t = 0, {last:.3e} at t = 2 s");
    assert!((first - 0.2).abs() < 1e-12);
    // The model error leaves a small residue (its gravity torque over K_p), not zero.
    assert!(last < 0.05 * first, "the error must decay: {first} → {last}");
    // And it stays down once the transient (time constant 1/20 s) has passed.
    let after = errors[500..].iter().fold(0.0_f64, |m, e| m.max(*e));
    assert!(after < 0.05 * first, "largest error after 0.5 s: {after}");
}

#[test]
fn waypoint_polynomials_meet_their_boundary_conditions() {
    let times = [0.0, 0.5, 1.5];
    let q = [0.0, 1.0, 0.3, -0.2, -1.0, 0.4];
    let qd = [0.0, 0.5, 1.0, 0.0, -0.5, 0.0];
    let qdd = [0.0, 1.0, -2.0, 0.5, 0.0, 3.0];
    for interpolation in [Interpolation::Cubic, Interpolation::Quintic] {
        let motion = Waypoints::new(interpolation, 2, &times, &q, &qd, &qdd).unwrap();
        for (k, &t) in times.iter().enumerate() {
            let sides: &[f64] = match k {
                0 => &[1e-12],
                2 => &[-1e-12],
                _ => &[-1e-12, 1e-12],
            };
            for &side in sides {
                let (mut a, mut b, mut c) = ([0.0; 2], [0.0; 2], [0.0; 2]);
                motion.sample(t + side, &mut a, &mut b, &mut c);
                assert_close(&a, &q[2 * k..2 * k + 2], 1e-9, "position at a waypoint");
                assert_close(&b, &qd[2 * k..2 * k + 2], 1e-9, "velocity at a waypoint");
                if interpolation == Interpolation::Quintic {
                    assert_close(&c, &qdd[2 * k..2 * k + 2], 1e-9, "acceleration at a waypoint");
                }
            }
        }
    }
    // Outside the waypoints' span the robot rests at the nearer end.
    let motion = Waypoints::new(Interpolation::Quintic, 2, &times, &q, &qd, &qdd).unwrap();
    for (t, k) in [(-0.5, 0), (2.0, 2)] {
        let (mut a, mut b, mut c) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        motion.sample(t, &mut a, &mut b, &mut c);
        assert_close(&a, &q[2 * k..2 * k + 2], 1e-12, "position outside the span");
        assert_eq!((b, c), ([0.0; 2], [0.0; 2]), "at rest outside the span");
    }
    assert!(Waypoints::new(Interpolation::Cubic, 2, &[0.0, 0.0, 1.0], &q, &qd, &[]).is_err());
}

#[test]
fn time_grids_are_bounded() {
    assert_eq!(TimeGrid::new(0.25, 0.001).unwrap().samples(), 251);
    assert!(matches!(TimeGrid::new(1e12, 1e-6), Err(scara_core::Error::TooManySamples { .. })));
    assert!(matches!(TimeGrid::new(1.0, 1e-300), Err(scara_core::Error::TooManySamples { .. })));
    assert!(matches!(TimeGrid::new(1.0, 0.0), Err(scara_core::Error::NotPositive { .. })));
    assert!(matches!(TimeGrid::new(-1.0, 0.1), Err(scara_core::Error::NotPositive { .. })));
}

#[test]
fn sampled_trajectories_get_smooth_derivatives() {
    // q = sin(2t), sampled every 10 ms without derivatives.
    let times: Vec<f64> = (0..=200).map(|k| k as f64 * 0.01).collect();
    let q: Vec<f64> = times.iter().map(|t| (2.0 * t).sin()).collect();
    let motion = SampledMotion::new(1, times, q, None, None).unwrap();
    for t in [0.3, 0.755, 1.2, 1.5] {
        let (mut a, mut b, mut c) = ([0.0], [0.0], [0.0]);
        motion.sample(t, &mut a, &mut b, &mut c);
        assert!((a[0] - (2.0 * t).sin()).abs() < 1e-6, "q at {t}");
        assert!((b[0] - 2.0 * (2.0 * t).cos()).abs() < 1e-3, "q̇ at {t}: {}", b[0]);
        assert!((c[0] + 4.0 * (2.0 * t).sin()).abs() < 1e-2, "q̈ at {t}: {}", c[0]);
    }
}

#[test]
fn a_forward_run_is_the_same_motion_by_crba_and_by_aba() {
    // Up to six joints the fastest is CRBA, from seven ABA.
    assert_eq!(ForwardDynamics::Fastest.for_dof(6), ForwardDynamics::Crba);
    assert_eq!(ForwardDynamics::Fastest.for_dof(7), ForwardDynamics::Aba);
    assert_eq!(ForwardDynamics::Aba.for_dof(3), ForwardDynamics::Aba);
    let mut rng = rng(41);
    for robot in [random_arm(&mut rng), random_tree(&mut rng, 8)] {
        let n = robot.dof();
        let (q0, qd0, _) = state(&mut rng, n);
        let grid = TimeGrid::new(0.2, 0.002).unwrap();
        let run = |method| {
            let mut q = vec![];
            let integrator = Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 };
            forward_by(
                &robot,
                &mut Workspace::new(),
                &mut ZeroTorque,
                &State::new(&q0, &qd0),
                grid,
                integrator,
                Friction::Included,
                method,
                |f| {
                    q.extend_from_slice(f.q);
                    Ok(())
                },
            )
            .unwrap();
            q
        };
        let (crba, aba, fastest) =
            (run(ForwardDynamics::Crba), run(ForwardDynamics::Aba), run(ForwardDynamics::Fastest));
        assert_close(&crba, &aba, 1e-8, "CRBA against ABA");
        assert_ne!(crba, aba, "the two algorithms round differently, so both ran");
        let expected = if n <= ForwardDynamics::CRBA_UP_TO { &crba } else { &aba };
        assert_eq!(&fastest, expected, "Fastest is the algorithm for {n} joints");
    }
}

#[test]
fn a_run_that_blows_up_is_diverged_not_a_fault_of_the_model() {
    // Computed torque with K_p = 1e12 at a 1 ms step: h²K_p = 10⁶, far past
    // RK4's stability, so the state grows by orders of magnitude each step.
    // Either forward dynamics, at states of 10⁹ and more, may find the mass
    // matrix numerically singular: the run's fault, not the model's.
    let robot: Robot<3> = robots::seed_scara();
    let s = &robots::SEED_STATE;
    for kp in [1e10, 1e12, 1e14] {
        for method in [ForwardDynamics::Aba, ForwardDynamics::Crba] {
            for integrator in [Integrator::Rk4, Integrator::SemiImplicitEuler] {
                let (kp, kd) = ([kp; 3], [0.0; 3]);
                let mut input = ComputedTorque { model: &robot, motion: seed_motion(), kp: &kp, kd: &kd };
                let grid = TimeGrid::new(1.0, 0.001).unwrap();
                let (q0, qd0) = (&s.q, &s.qd);
                let run = forward_by(
                    &robot,
                    &mut Workspace::new(),
                    &mut input,
                    &State::new(q0, qd0),
                    grid,
                    integrator,
                    Friction::Included,
                    method,
                    |_| Ok(()),
                );
                let err = run.unwrap_err();
                let what = format!("K_p {kp:?}, {method:?}, {integrator:?}: {err}");
                assert!(matches!(err, scara_core::Error::Diverged { t, step } if t < 1.0 && step == 0.001), "{what}");
            }
        }
    }
}

#[test]
fn a_controller_whose_model_has_other_joints_says_so() {
    let robot: Robot<6> = robots::seed_scara();
    let puma: Robot<6> = robots::puma560();
    let (kp, kd) = ([1.0; 6], [1.0; 6]);
    let zeros = [0.0; 6];
    let motion = ConstantAcceleration::new(&zeros, &zeros, &zeros).unwrap();
    let mut input = ComputedTorque { model: &puma, motion, kp: &kp, kd: &kd };
    let grid = TimeGrid::new(0.01, 0.001).unwrap();
    let s = &robots::SEED_STATE;
    let err = forward(
        &robot,
        &mut Workspace::new(),
        &mut input,
        &s.state(),
        grid,
        Integrator::Rk4,
        Friction::Included,
        |_| Ok(()),
    )
    .unwrap_err();
    assert_eq!(err, scara_core::Error::ModelJoints { model: 6, joints: 3 });
    assert_eq!(err.category(), scara_core::Category::Dimension);
    let text = err.to_string();
    assert!(text.contains("the controller's model has 6 joints") && text.contains("has 3"), "{text}");
}

//! Numbers at the edge of f64: results that overflow are errors naming the
//! joint and quantity, a singular mass matrix is told from an overflowed
//! one, and a forward simulation that diverges stops with its time and step.

use scara_core::motion::ConstantAcceleration;
use scara_core::nalgebra::Vector3;
use scara_core::simulate::{forward, prescribed, prescribed_with, ConstantTorque, Integrator, TimeGrid, ZeroTorque};
use scara_core::{
    check_finite_output, forward_dynamics_into, robots, Error, Friction, Joint, JointType, Link, Quantity, Robot,
    State, Workspace,
};

/// A planar two-link arm (revolute z axes, links along x) with these links.
fn two_link(first: Link, second: Link) -> Robot<4> {
    Robot::chain(&[
        Joint::dh(JointType::Revolute, 0.0, 0.0, 0.5, 0.0).with_link(first),
        Joint::dh(JointType::Revolute, 0.0, 0.0, 0.5, 0.0).with_link(second),
    ])
    .expect("a valid robot")
}

fn rod() -> Link {
    Link::point_mass(1.0, Vector3::new(-0.25, 0.0, 0.0))
}

#[test]
fn check_finite_output_names_the_joint_of_the_first_non_finite_value() {
    assert_eq!(check_finite_output(Quantity::Torque, &[], 3), Ok(()));
    assert_eq!(check_finite_output(Quantity::Torque, &[0.0, -0.0, 1e308], 3), Ok(()));
    for (bad, joint) in [(f64::NAN, 2), (f64::INFINITY, 2), (f64::NEG_INFINITY, 2)] {
        let values = [1.0, 2.0, 3.0, 4.0, 5.0, bad];
        assert_eq!(
            check_finite_output(Quantity::MassMatrix, &values, 3),
            Err(Error::NonFinite { joint: Some(joint), quantity: Quantity::MassMatrix })
        );
    }
    // A result that belongs to no joint names none.
    assert_eq!(
        check_finite_output(Quantity::Pose, &[f64::NAN], 0),
        Err(Error::NonFinite { joint: None, quantity: Quantity::Pose })
    );
    let message = Error::NonFinite { joint: Some(1), quantity: Quantity::Torque }.to_string();
    assert_eq!(message, "joint 1: tau is not a finite number");
}

#[test]
fn forward_dynamics_reports_an_overflowed_mass_matrix_as_non_finite_not_singular() {
    // m |c|² = 1e300 · 1e20 overflows: D is infinite, not singular.
    let huge = Link::point_mass(1e300, Vector3::new(1e10, 0.0, 0.0));
    let robot = two_link(huge, rod());
    let mut qdd = [0.0; 2];
    let err = forward_dynamics_into(
        &robot,
        &mut Workspace::new(),
        &State::new(&[0.0; 2], &[0.0; 2]),
        &[0.0; 2],
        Friction::Included,
        &mut qdd,
    )
    .unwrap_err();
    assert!(matches!(err, Error::NonFinite { quantity: Quantity::MassMatrix | Quantity::Acceleration, .. }), "{err:?}");
    assert!(!matches!(err, Error::SingularMassMatrix { .. }));
}

#[test]
fn forward_dynamics_still_reports_a_singular_mass_matrix_as_singular() {
    let massless = Link::point_mass(0.0, Vector3::zeros());
    let robot = two_link(rod(), massless);
    let mut qdd = [0.0; 2];
    let err = forward_dynamics_into(
        &robot,
        &mut Workspace::new(),
        &State::new(&[0.0; 2], &[0.0; 2]),
        &[0.0; 2],
        Friction::Included,
        &mut qdd,
    )
    .unwrap_err();
    assert_eq!(err, Error::SingularMassMatrix { joint: 1 });
}

#[test]
fn forward_dynamics_refuses_a_state_or_torque_that_is_not_finite() {
    let robot = two_link(rod(), rod());
    let mut ws = Workspace::new();
    let mut qdd = [0.0; 2];
    let finite = [0.1, 0.2];
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let broken = [0.1, bad];
        let cases = [
            (broken, finite, finite, Quantity::Position),
            (finite, broken, finite, Quantity::Velocity),
            (finite, finite, broken, Quantity::Torque),
        ];
        for (q, qd, tau, quantity) in cases {
            let err = forward_dynamics_into(&robot, &mut ws, &State::new(&q, &qd), &tau, Friction::Included, &mut qdd)
                .unwrap_err();
            assert_eq!(err, Error::NonFinite { joint: Some(1), quantity });
        }
    }
}

#[test]
fn forward_dynamics_reports_an_overflowed_acceleration() {
    // q̇ = 1e155: the centripetal terms (q̇²) overflow, the mass matrix does not.
    let robot = two_link(rod(), rod());
    let mut qdd = [0.0; 2];
    let err = forward_dynamics_into(
        &robot,
        &mut Workspace::new(),
        &State::new(&[0.0, 0.5], &[1e155, 1e155]),
        &[0.0; 2],
        Friction::Included,
        &mut qdd,
    )
    .unwrap_err();
    assert!(matches!(err, Error::NonFinite { quantity: Quantity::Acceleration, joint: Some(_) }), "{err:?}");
}

/// A stiff robot: viscous friction 1e10 N·m·s/rad on a link of about 0.1 kg·m²,
/// far past what an explicit step of 1 ms can follow.
fn stiff() -> Robot<4> {
    Robot::chain(&[Joint::dh(JointType::Revolute, 0.0, 0.0, 0.5, 0.0).with_link(rod()).with_friction(1e10, 0.0)])
        .expect("a valid robot")
}

#[test]
fn a_diverging_forward_simulation_stops_with_its_time_and_step() {
    let robot = stiff();
    let grid = TimeGrid::new(1.0, 1e-3).unwrap();
    for integrator in [Integrator::Rk4, Integrator::SemiImplicitEuler] {
        let mut last = f64::NAN;
        let err = forward(
            &robot,
            &mut Workspace::new(),
            &mut ZeroTorque,
            &State::new(&[0.0], &[1.0]),
            grid,
            integrator,
            Friction::Included,
            |s| {
                assert!(
                    s.q.iter().chain(s.qd).chain(s.qdd).chain(s.tau).all(|x| x.is_finite()),
                    "a sample at t = {}",
                    s.t
                );
                last = s.t;
                Ok(())
            },
        )
        .unwrap_err();
        let Error::Diverged { t, step } = err else { panic!("{integrator:?}: {err:?}") };
        // The time is that of the last finite state: the last sample, or the step after it.
        assert!(
            t > 0.0 && t >= last && t - last <= 1e-3 + 1e-12,
            "{integrator:?}: diverged at {t}, last sample {last}"
        );
        assert!((step - 1e-3).abs() < 1e-12, "{integrator:?}: step {step}");
        assert!(
            err.to_string().contains(&format!("t = {t} s")) && err.to_string().contains(&format!("step of {step} s"))
        );
    }
}

#[test]
fn an_adaptive_simulation_of_an_overflowing_state_ends_with_an_error() {
    // q̇ = 1e150 on a two-link arm: q̈ ~ q̇² overflows within the first steps.
    let robot = two_link(rod(), rod());
    let grid = TimeGrid::new(1.0, 1e-3).unwrap();
    let integrator = Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 };
    let result = forward(
        &robot,
        &mut Workspace::new(),
        &mut ZeroTorque,
        &State::new(&[0.0, 0.5], &[1e150, 1e150]),
        grid,
        integrator,
        Friction::Included,
        |_| Ok(()),
    );
    match result {
        Err(Error::Diverged { .. } | Error::StepTooSmall { .. } | Error::NonFinite { .. }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_forward_simulation_refuses_an_initial_state_or_torque_that_is_not_finite() {
    let robot = two_link(rod(), rod());
    let grid = TimeGrid::new(0.01, 1e-3).unwrap();
    let run = |q: [f64; 2], qd: [f64; 2], tau: [f64; 2]| {
        forward(
            &robot,
            &mut Workspace::new(),
            &mut ConstantTorque(&tau),
            &State::new(&q, &qd),
            grid,
            Integrator::Rk4,
            Friction::Included,
            |_| Ok(()),
        )
        .unwrap_err()
    };
    assert_eq!(
        run([f64::NAN, 0.0], [0.0; 2], [0.0; 2]),
        Error::NonFinite { joint: Some(0), quantity: Quantity::Position }
    );
    assert_eq!(
        run([0.0; 2], [0.0, f64::INFINITY], [0.0; 2]),
        Error::NonFinite { joint: Some(1), quantity: Quantity::Velocity }
    );
    assert_eq!(
        run([0.0; 2], [0.0; 2], [f64::NEG_INFINITY, 0.0]),
        Error::NonFinite { joint: Some(0), quantity: Quantity::Torque }
    );
}

#[test]
fn a_prescribed_run_names_the_time_joint_and_quantity_of_an_overflowed_torque() {
    let robot = two_link(rod(), rod());
    let (q0, qd0, qdd) = ([0.0, 0.5], [1e155, 1e155], [0.0, 0.0]);
    let motion = ConstantAcceleration::new(&q0, &qd0, &qdd).unwrap();
    let grid = TimeGrid::new(0.01, 1e-3).unwrap();
    let mut samples = 0;
    let err = prescribed(&robot, &mut Workspace::new(), &motion, grid, Friction::Included, |_| {
        samples += 1;
        Ok(())
    })
    .unwrap_err();
    assert_eq!(samples, 0, "no non-finite sample reaches the caller");
    let Error::NonFiniteSample { t, joint: Some(_), quantity: Quantity::Torque } = err else { panic!("{err:?}") };
    assert_eq!(t, 0.0);
    assert!(err.to_string().starts_with("at t = 0 s: joint "), "{err}");
    // A motion that overflows later in its run: q̈ = 1e300 is fine at t = 0,
    // but by t = 0.5 s q̇² overflows.
    let (qd0, qdd) = ([0.0, 0.0], [1e300, 0.0]);
    let motion = ConstantAcceleration::new(&q0, &qd0, &qdd).unwrap();
    let mut times = Vec::new();
    let err =
        prescribed(&robot, &mut Workspace::new(), &motion, TimeGrid::new(2.0, 0.5).unwrap(), Friction::Included, |s| {
            times.push(s.t);
            Ok(())
        })
        .unwrap_err();
    assert_eq!(times, [0.0]);
    assert!(matches!(err, Error::NonFiniteSample { t: 0.5, joint: Some(_), quantity: Quantity::Torque }), "{err:?}");
}

#[test]
fn a_prescribed_run_may_leave_out_euler_lagrange() {
    let robot: Robot<3> = robots::seed_scara();
    let s = robots::SEED_STATE;
    let motion = ConstantAcceleration::new(&s.q, &s.qd, &s.qdd).unwrap();
    let grid = TimeGrid::new(0.05, 1e-3).unwrap();
    let (mut with, mut without) = (Vec::new(), Vec::new());
    prescribed(&robot, &mut Workspace::new(), &motion, grid, Friction::Included, |s| {
        assert_eq!(s.lagrange.len(), 3);
        with.extend_from_slice(s.rnea);
        Ok(())
    })
    .unwrap();
    prescribed_with(&robot, &mut Workspace::new(), &motion, grid, Friction::Included, false, |s| {
        assert!(s.lagrange.is_empty());
        without.extend_from_slice(s.rnea);
        Ok(())
    })
    .unwrap();
    assert_eq!(with, without);
}

#[test]
fn a_stiff_adaptive_simulation_stops_within_its_step_budget() {
    // Viscous friction 1e8 N·m·s/rad needs steps of about 1e-9 s: 2.5e8 of them for 0.25 s.
    let robot: Robot<4> =
        Robot::chain(&[Joint::dh(JointType::Revolute, 0.0, 0.0, 0.5, 0.0).with_link(rod()).with_friction(1e8, 0.0)])
            .expect("a valid robot");
    let grid = TimeGrid::new(0.25, 1e-3).unwrap();
    let integrator = Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 };
    let err = forward(
        &robot,
        &mut Workspace::new(),
        &mut ZeroTorque,
        &State::new(&[0.0], &[1.0]),
        grid,
        integrator,
        Friction::Included,
        |_| Ok(()),
    )
    .unwrap_err();
    let Error::TooManySteps { t, steps } = err else { panic!("{err:?}") };
    assert_eq!(steps, (grid.steps * Integrator::STEPS_PER_SAMPLE).max(Integrator::MIN_STEP_BUDGET));
    assert!(t < 0.25, "{t}");
    assert!(err.to_string().contains("the problem is stiff"), "{err}");
}

#[test]
fn every_allocating_call_checks_its_result_finite() {
    // m |c|² = 1e300 · 1e20 overflows every matrix of the first joint.
    let robot = two_link(Link::point_mass(1e300, Vector3::new(1e10, 0.0, 0.0)), rod());
    let q = [0.0; 2];
    let overflowed = |quantity| Err::<(), _>(Error::NonFinite { joint: Some(0), quantity });
    assert_eq!(scara_core::mass_matrix(&robot, &q).map(drop), overflowed(Quantity::MassMatrix));
    assert_eq!(scara_core::lagrange_mass_matrix(&robot, &q).map(drop), overflowed(Quantity::MassMatrix));
    let qd = [1e160, 0.0];
    assert_eq!(
        scara_core::velocity_terms(&robot, &State::new(&q, &qd)).map(drop).unwrap_err().quantity(),
        Some(Quantity::VelocityTerms)
    );
    assert_eq!(
        scara_core::coriolis_matrix(&robot, &State::new(&q, &qd)).map(drop).unwrap_err().quantity(),
        Some(Quantity::CoriolisMatrix)
    );
    // The _into form leaves its outputs to the caller, as the crate documents.
    let mut d = scara_core::nalgebra::DMatrix::zeros(2, 2);
    scara_core::crba_into(&robot, &mut Workspace::new(), &q, d.as_view_mut()).unwrap();
    assert!(!d[(0, 0)].is_finite());
}

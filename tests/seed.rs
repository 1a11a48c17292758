//! The seed's figures: τ = (17/6, −1, 0.5 − 0.5·9.81) at the seed's state,
//! from every method, to 1e-12.

use scara_core::{
    closed_form_into, lagrange, lagrange_into, rnea, rnea_into, robots, Friction, Robot, ScaraParameters, Workspace,
};

const EXPECTED: [f64; 3] = [17.0 / 6.0, -1.0, 0.5 - 0.5 * 9.81];

fn assert_seed(tau: &[f64], method: &str) {
    for (i, (t, e)) in tau.iter().zip(EXPECTED).enumerate() {
        assert!((t - e).abs() <= 1e-12, "{method}: τ{} = {t}, expected {e}", i + 1);
    }
}

#[test]
fn every_method_gives_the_seeds_torques() {
    let robot: Robot<3> = robots::seed_scara();
    let s = robots::SEED_STATE;
    let mut ws = Workspace::new();
    let mut tau = [0.0; 3];
    rnea_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau).unwrap();
    assert_seed(&tau, "rnea");
    lagrange_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau).unwrap();
    assert_seed(&tau, "lagrange");
    closed_form_into(&robot, &s.state(), &s.qdd, Friction::Included, &mut tau).unwrap();
    assert_seed(&tau, "closed form");
    assert_seed(&ScaraParameters::SEED.torques(9.81, &s.q, &s.qd, &s.qdd), "closed form, parameters");
}

#[test]
fn allocating_calls_give_the_seeds_torques() {
    let robot: Robot<16> = robots::seed_scara();
    let s = robots::SEED_STATE;
    assert_seed(&rnea(&robot, &s.state(), &s.qdd).unwrap(), "rnea");
    assert_seed(&lagrange(&robot, &s.state(), &s.qdd).unwrap(), "lagrange");
}

#[test]
fn seed_friction_enters_as_b_qd() {
    // The seed's b1..b3 are zero; with b = (0.1, 0.2, 0.3) each τ gains b·q̇.
    let b = [0.1, 0.2, 0.3];
    let joints = ScaraParameters::SEED.joints();
    let joints: Vec<_> = joints.iter().zip(b).map(|(j, b)| j.with_friction(b, 0.0)).collect();
    let robot: Robot<3> = Robot::chain(&joints).unwrap();
    let s = robots::SEED_STATE;
    let expected: Vec<f64> = EXPECTED.iter().zip(b).zip(s.qd).map(|((e, b), qd)| e + b * qd).collect();
    let mut ws = Workspace::new();
    let mut tau = [0.0; 3];
    for method in ["rnea", "lagrange", "closed form"] {
        match method {
            "rnea" => rnea_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau),
            "lagrange" => lagrange_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau),
            _ => closed_form_into(&robot, &s.state(), &s.qdd, Friction::Included, &mut tau),
        }
        .unwrap();
        for (t, e) in tau.iter().zip(&expected) {
            assert!((t - e).abs() <= 1e-12, "{method}: {tau:?} vs {expected:?}");
        }
        // Switched off, the rigid bodies alone give the seed's figures again.
        match method {
            "rnea" => rnea_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Excluded, &mut tau),
            "lagrange" => lagrange_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Excluded, &mut tau),
            _ => closed_form_into(&robot, &s.state(), &s.qdd, Friction::Excluded, &mut tau),
        }
        .unwrap();
        assert_seed(&tau, method);
    }
}

#[test]
fn scara_parameters_are_read_back_from_the_robot() {
    let params = ScaraParameters { m1: 2.0, m2: 1.5, m3: 0.7, a1: 0.8, a2: 0.6, a3: 0.4, d1: 0.3 };
    let robot: Robot<3> = Robot::chain(&params.joints()).unwrap();
    let found = ScaraParameters::from_robot(&robot).unwrap();
    assert_eq!((found.m1, found.m2, found.m3), (2.0, 1.5, 0.7));
    assert!((found.a1 - 0.8).abs() < 1e-15 && (found.a2 - 0.6).abs() < 1e-15 && (found.d1 - 0.3).abs() < 1e-15);
}

#[test]
fn the_closed_form_applies_to_the_seed_scara_written_in_modified_dh() {
    use scara_core::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
    use scara_core::{Axis, Joint, JointType, Link};
    // Craig's frames sit on the joint axes: the arms' centres of mass are at +a/2.
    let arm = |m: f64| Link::rod(m, 1.0, Axis::X, Vector3::new(0.5, 0.0, 0.0));
    let joints = [
        Joint::mdh(JointType::Revolute, 0.0, 0.0, 0.0, 0.0).with_link(arm(1.0)),
        Joint::mdh(JointType::Revolute, std::f64::consts::PI, 1.0, 0.0, 0.0).with_link(arm(1.0)),
        Joint::mdh(JointType::Prismatic, 0.0, 1.0, 0.0, 0.0).with_link(Link::rod(0.5, 1.0, Axis::Z, Vector3::zeros())),
    ];
    let robot: Robot<3> = Robot::chain(&joints).unwrap();
    let params = ScaraParameters::from_robot(&robot).unwrap();
    assert!((params.a1 - 1.0).abs() < 1e-15 && (params.a2 - 1.0).abs() < 1e-15);
    let s = robots::SEED_STATE;
    let mut tau = [0.0; 3];
    closed_form_into(&robot, &s.state(), &s.qdd, Friction::Included, &mut tau).unwrap();
    assert_seed(&tau, "closed form, modified DH");
    // And as URDF would place it: the elbow a placement Tx(a1)·Rx(π).
    let elbow = Isometry3::from_parts(
        Translation3::new(1.0, 0.0, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
    );
    let mut urdf_like = joints;
    urdf_like[1] = Joint::new(JointType::Revolute, elbow).with_link(arm(1.0));
    let robot: Robot<3> = Robot::chain(&urdf_like).unwrap();
    closed_form_into(&robot, &s.state(), &s.qdd, Friction::Included, &mut tau).unwrap();
    assert_seed(&tau, "closed form, URDF placements");
}

//! The joint-torque regressor: Y(q, q̇, q̈)·π is the RNEA's τ at random states
//! of random robots (standard and modified DH, URDF-like trees with arbitrary
//! link frames, payloads, friction, drives and armature), and each link column
//! is the derivative of τ with respect to that parameter.

use crate::common;

use common::*;
use scara_core::nalgebra::{DMatrix, Vector3};
use scara_core::regressor::{link_from_parameters, link_parameters, LINK_PARAMETERS};
use scara_core::{
    parameter_count, parameters, regressor, rnea_into, Drive, Friction, Joint, JointType, Link, Robot, State, Workspace,
};

fn rnea_of<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64], f: Friction) -> Vec<f64> {
    let mut tau = vec![0.0; robot.dof()];
    rnea_into(robot, &mut Workspace::new(), &State::new(q, qd), qdd, f, &mut tau).unwrap();
    tau
}

fn y_pi<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64], f: Friction) -> Vec<f64> {
    let y = regressor(robot, &State::new(q, qd), qdd, f).unwrap();
    assert_eq!(y.ncols(), parameter_count(robot.dof(), f));
    let p = DMatrix::from_column_slice(y.ncols(), 1, &parameters(robot, f));
    (y * p).as_slice().to_vec()
}

/// A modified-DH arm with drives (gear ratio, motor inertia and friction).
fn mdh_arm(rng: &mut rand::rngs::StdRng) -> Robot<CAP> {
    let joints: Vec<Joint> = (0..5)
        .map(|i| {
            let kind = if i == 2 { JointType::Prismatic } else { JointType::Revolute };
            let [a, b, c, d] = dh_row(rng);
            let g = uniform(rng, -50.0, 50.0);
            let drive = Drive { gear_ratio: g, motor_inertia: 1e-5, motor_viscous: 1e-4, motor_coulomb: [0.01, -0.01] };
            Joint::mdh(kind, d, c, a, b).with_link(link(rng)).with_friction(0.5, 0.2).with_drive(drive)
        })
        .collect();
    Robot::chain(&joints).unwrap()
}

#[test]
fn regressor_times_parameters_is_the_rnea() {
    let mut rng = rng(11);
    for k in 0..24 {
        let mut robot = match k % 3 {
            0 | 1 => random_robot(&mut rng, k),
            _ => mdh_arm(&mut rng),
        };
        if k % 4 == 0 {
            let payload = Link::new(1.5, vector(&mut rng, 0.1), link(&mut rng).inertia);
            robot = robot.with_tool(pose(&mut rng, 0.2)).unwrap().with_payload(payload).unwrap();
        }
        for _ in 0..5 {
            let (q, qd, qdd) = state(&mut rng, robot.dof());
            for f in [Friction::Included, Friction::Excluded] {
                let expected = rnea_of(&robot, &q, &qd, &qdd, f);
                assert_close(&y_pi(&robot, &q, &qd, &qdd, f), &expected, 1e-11, "Y π vs RNEA");
            }
        }
    }
}

#[test]
fn link_columns_are_derivatives_of_tau() {
    let mut rng = rng(12);
    for k in 0..6 {
        let robot = random_robot(&mut rng, k);
        let (q, qd, qdd) = state(&mut rng, robot.dof());
        let y = regressor(&robot, &State::new(&q, &qd), &qdd, Friction::Included).unwrap();
        let pi = parameters(&robot, Friction::Excluded);
        // τ is linear in the link parameters, so a central difference is exact
        // to rounding; the link is rebuilt from the parameters each time.
        let tau_at = |i: usize, c: usize, step: f64| {
            let mut p: [f64; LINK_PARAMETERS] = pi[LINK_PARAMETERS * i..][..LINK_PARAMETERS].try_into().unwrap();
            p[c] += step;
            let mut joints = robot.joints().to_vec();
            joints[i].link = link_from_parameters(&p);
            // A step of 1e-4 keeps these links physical, so the robot validates.
            let r: Robot<CAP> =
                Robot::tree(&joints).unwrap().with_base(robot.base()).unwrap().with_gravity(robot.gravity()).unwrap();
            rnea_of(&r, &q, &qd, &qdd, Friction::Included)
        };
        for i in 0..robot.dof() {
            for c in 0..LINK_PARAMETERS {
                let h = 1e-4;
                let (plus, minus) = (tau_at(i, c, h), tau_at(i, c, -h));
                let fd: Vec<f64> = plus.iter().zip(&minus).map(|(a, b)| (a - b) / (2.0 * h)).collect();
                let column: Vec<f64> = y.column(LINK_PARAMETERS * i + c).iter().copied().collect();
                assert_close(&column, &fd, 1e-6, &format!("robot {k}, link {i}, parameter {c}"));
            }
        }
    }
}

#[test]
fn link_parameters_round_trip() {
    let mut rng = rng(13);
    for _ in 0..20 {
        let l = link(&mut rng);
        let back = link_from_parameters(&link_parameters(&l));
        assert!((back.mass - l.mass).abs() < 1e-12);
        assert!((back.com - l.com).norm() < 1e-12);
        assert!((back.inertia - l.inertia).norm() < 1e-12);
    }
    let origin = link_parameters(&Link::point_mass(2.0, Vector3::new(0.5, 0.0, 0.0)));
    // A point mass 0.5 m along x: Iyy = Izz = m·0.25 about the origin.
    assert_eq!(origin, [2.0, 1.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.0, 0.0, 0.0]);
}

#[test]
fn regressor_rejects_wrong_lengths() {
    let robot: Robot<CAP> = random_arm(&mut rng(14));
    let mut ws = Workspace::new();
    let mut y = DMatrix::zeros(6, parameter_count(6, Friction::Included));
    let bad = scara_core::regressor_into(
        &robot,
        &mut ws,
        &State::new(&[0.0; 5], &[0.0; 6]),
        &[0.0; 6],
        Friction::Included,
        y.as_view_mut(),
    );
    assert!(bad.is_err());
    let mut small = DMatrix::zeros(6, 60);
    let bad = scara_core::regressor_into(
        &robot,
        &mut ws,
        &State::new(&[0.0; 6], &[0.0; 6]),
        &[0.0; 6],
        Friction::Included,
        small.as_view_mut(),
    );
    assert!(bad.is_err());
}

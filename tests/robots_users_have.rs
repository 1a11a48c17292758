//! The robots users have: external wrenches, payloads, drives as the
//! Robotics Toolbox models them, frames welded to links, the tool on any
//! link, and literature inertias that break the triangle inequality. Each is
//! checked against a truth computed another way: the Jacobian's transpose, a
//! payload carried by one more joint held still, the drive's formula written
//! out, finite differences.

use crate::common;

use common::*;
use rand::Rng;
use scara_core::nalgebra::{DMatrix, Isometry3, Matrix3, Matrix4, Vector3};
use scara_core::{
    crba_into, forward_dynamics_into, frame_pose, jacobian, lagrange_into, rnea_into, rnea_with_wrenches_into,
    robots::puma560, Drive, Error, Frame, Friction, Joint, JointType, Link, Quantity, Robot, State, Workspace,
    Wrenches,
};

fn rnea_of<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64], f: Friction) -> Vec<f64> {
    let mut tau = vec![0.0; robot.dof()];
    rnea_into(robot, &mut Workspace::new(), &State::new(q, qd), qdd, f, &mut tau).unwrap();
    tau
}

fn lagrange_of<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64], f: Friction) -> Vec<f64> {
    let mut tau = vec![0.0; robot.dof()];
    lagrange_into(robot, &mut Workspace::new(), &State::new(q, qd), qdd, f, &mut tau).unwrap();
    tau
}

fn wrenched<const N: usize>(
    robot: &Robot<N>,
    (q, qd, qdd): (&[f64], &[f64], &[f64]),
    wrenches: &Wrenches<'_>,
) -> scara_core::Result<Vec<f64>> {
    let mut tau = vec![0.0; robot.dof()];
    rnea_with_wrenches_into(
        robot,
        &mut Workspace::new(),
        &State::new(q, qd),
        qdd,
        Friction::Included,
        wrenches,
        &mut tau,
    )?;
    Ok(tau)
}

fn crba_of<const N: usize>(robot: &Robot<N>, q: &[f64]) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(robot.dof(), robot.dof());
    crba_into(robot, &mut Workspace::new(), q, m.as_view_mut()).unwrap();
    m
}

fn forward_of<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], tau: &[f64]) -> Vec<f64> {
    let mut qdd = vec![0.0; robot.dof()];
    forward_dynamics_into(robot, &mut Workspace::new(), &State::new(q, qd), tau, Friction::Included, &mut qdd).unwrap();
    qdd
}

/// The same robot with other joints: gravity, base, tool and payload kept.
fn with_joints(robot: &Robot<CAP>, joints: &[Joint]) -> Robot<CAP> {
    Robot::tree(joints)
        .and_then(|r| r.with_gravity(robot.gravity()))
        .and_then(|r| r.with_base(robot.base()))
        .and_then(|r| r.with_tool_on(robot.tool_parent(), robot.tool()))
        .and_then(|r| r.with_payload(robot.payload()))
        .unwrap()
}

fn random_wrench(rng: &mut rand::rngs::StdRng) -> [f64; 6] {
    std::array::from_fn(|_| uniform(rng, -20.0, 20.0))
}

/// τ₀ − Jᵀw, the torques the wrench `w` on `frame` leaves to the joints.
fn minus_jt_w(tau0: &[f64], j: &DMatrix<f64>, w: &[f64; 6]) -> Vec<f64> {
    let jt_w = j.transpose() * DMatrix::from_column_slice(6, 1, w);
    tau0.iter().zip(jt_w.iter()).map(|(t, f)| t - f).collect()
}

#[test]
fn a_tool_wrench_takes_off_the_jacobians_transpose_times_it() {
    let mut rng = rng(101);
    for k in 0..60 {
        let robot = random_robot(&mut rng, k);
        // A tool off the last link's origin, and on another link in a tree.
        let on = if k % 4 == 1 { k % robot.dof() } else { robot.dof() - 1 };
        let robot = robot.with_tool_on(on, pose(&mut rng, 0.5)).unwrap();
        for _ in 0..10 {
            let (q, qd, qdd) = state(&mut rng, robot.dof());
            let w = random_wrench(&mut rng);
            let tau0 = rnea_of(&robot, &q, &qd, &qdd, Friction::Included);
            let got = wrenched(&robot, (&q, &qd, &qdd), &Wrenches { tool: Some(w), links: &[] }).unwrap();
            let expected = minus_jt_w(&tau0, &jacobian(&robot, &q, Frame::Tool).unwrap(), &w);
            assert_close(&got, &expected, 1e-10, "τ under a tool wrench");
        }
    }
}

#[test]
fn link_wrenches_take_off_each_links_jacobian_transpose() {
    let mut rng = rng(102);
    for k in 0..60 {
        let robot = random_robot(&mut rng, k).with_tool(pose(&mut rng, 0.5)).unwrap();
        let n = robot.dof();
        for _ in 0..10 {
            let (q, qd, qdd) = state(&mut rng, n);
            let links: Vec<[f64; 6]> = (0..n).map(|_| random_wrench(&mut rng)).collect();
            let tool = random_wrench(&mut rng);
            let mut expected = rnea_of(&robot, &q, &qd, &qdd, Friction::Included);
            for (i, w) in links.iter().enumerate() {
                expected = minus_jt_w(&expected, &jacobian(&robot, &q, Frame::Link(i)).unwrap(), w);
            }
            let got = wrenched(&robot, (&q, &qd, &qdd), &Wrenches { tool: None, links: &links }).unwrap();
            assert_close(&got, &expected, 1e-10, "τ under link wrenches");
            // The tool's and the links' wrenches add.
            expected = minus_jt_w(&expected, &jacobian(&robot, &q, Frame::Tool).unwrap(), &tool);
            let got = wrenched(&robot, (&q, &qd, &qdd), &Wrenches { tool: Some(tool), links: &links }).unwrap();
            assert_close(&got, &expected, 1e-10, "τ under link and tool wrenches");
        }
    }
}

#[test]
fn no_wrench_is_plain_rnea() {
    let mut rng = rng(103);
    for k in 0..20 {
        let robot = random_robot(&mut rng, k);
        let (q, qd, qdd) = state(&mut rng, robot.dof());
        let got = wrenched(&robot, (&q, &qd, &qdd), &Wrenches::default()).unwrap();
        assert_close(&got, &rnea_of(&robot, &q, &qd, &qdd, Friction::Included), 1e-14, "no wrench");
        let zeros = vec![[0.0; 6]; robot.dof()];
        let got = wrenched(&robot, (&q, &qd, &qdd), &Wrenches { tool: Some([0.0; 6]), links: &zeros }).unwrap();
        assert_close(&got, &rnea_of(&robot, &q, &qd, &qdd, Friction::Included), 1e-14, "zero wrenches");
    }
}

#[test]
fn a_payloads_weight_is_a_tool_wrench() {
    // Held still, a payload of mass m with its centre c (tool frame) weighs
    // m·g at c: the environment's wrench on the tool is [m g, (R c) × m g].
    let mut rng = rng(104);
    for k in 0..40 {
        let robot = random_robot(&mut rng, k).with_tool(pose(&mut rng, 0.5)).unwrap();
        let payload = Link { com: vector(&mut rng, 0.3), ..link(&mut rng) };
        let carrying = robot.clone().with_payload(payload).unwrap();
        let n = robot.dof();
        for _ in 0..5 {
            let (q, _, _) = state(&mut rng, n);
            let tool: Matrix4<f64> = frame_pose(&robot, &q, Frame::Tool).unwrap();
            let lever = tool.fixed_view::<3, 3>(0, 0) * payload.com;
            let weight = robot.gravity() * payload.mass;
            let moment = lever.cross(&weight);
            let w = [weight.x, weight.y, weight.z, moment.x, moment.y, moment.z];
            let zero = vec![0.0; n];
            let got = rnea_of(&carrying, &q, &zero, &zero, Friction::Included);
            let expected = wrenched(&robot, (&q, &zero, &zero), &Wrenches { tool: Some(w), links: &[] }).unwrap();
            assert_close(&got, &expected, 1e-10, "payload as its weight");
        }
    }
}

#[test]
fn a_link_wrench_is_a_tool_wrench_at_that_links_frame() {
    let mut rng = rng(105);
    for k in 0..30 {
        let robot = random_robot(&mut rng, k);
        let n = robot.dof();
        let i = k % n;
        let tool_there = robot.clone().with_tool_on(i, Isometry3::identity()).unwrap();
        let (q, qd, qdd) = state(&mut rng, n);
        let w = random_wrench(&mut rng);
        let mut links = vec![[0.0; 6]; n];
        links[i] = w;
        let by_link = wrenched(&robot, (&q, &qd, &qdd), &Wrenches { tool: None, links: &links }).unwrap();
        let by_tool = wrenched(&tool_there, (&q, &qd, &qdd), &Wrenches { tool: Some(w), links: &[] }).unwrap();
        assert_close(&by_link, &by_tool, 1e-12, "link wrench vs tool wrench");
    }
}

#[test]
fn wrenches_of_the_wrong_length_or_not_finite_are_refused() {
    let robot = random_arm(&mut rng(106));
    let zero = [0.0; 6];
    let state = (&zero[..], &zero[..], &zero[..]);
    let three = [[1.0; 6]; 3];
    let e = wrenched(&robot, state, &Wrenches { tool: None, links: &three }).unwrap_err();
    assert!(matches!(e, Error::DimensionMismatch { quantity: Quantity::Wrench, expected: 6, found: 3 }), "{e:?}");
    let mut tool = [1.0; 6];
    tool[4] = f64::NAN;
    let e = wrenched(&robot, state, &Wrenches { tool: Some(tool), links: &[] }).unwrap_err();
    assert!(matches!(e, Error::NonFinite { joint: None, quantity: Quantity::Wrench }), "{e:?}");
    let mut links = [[1.0; 6]; 6];
    links[2][0] = f64::INFINITY;
    let e = wrenched(&robot, state, &Wrenches { tool: None, links: &links }).unwrap_err();
    assert!(matches!(e, Error::NonFinite { joint: Some(2), quantity: Quantity::Wrench }), "{e:?}");
}

/// The robot with one more revolute joint on the tool's link, at the tool
/// frame, whose link is `payload`: held at q = q̇ = q̈ = 0 it is the payload.
fn carried_by_a_joint(robot: &Robot<CAP>, payload: Link) -> Robot<CAP> {
    let mut joints = robot.joints().to_vec();
    joints
        .push(Joint::new(JointType::Revolute, robot.tool()).with_parent(Some(robot.tool_parent())).with_link(payload));
    Robot::tree(&joints).unwrap().with_gravity(robot.gravity()).unwrap().with_base(robot.base()).unwrap()
}

fn held(v: &[f64]) -> Vec<f64> {
    v.iter().copied().chain([0.0]).collect()
}

#[test]
fn a_payload_is_a_link_on_one_more_joint_held_still() {
    let mut rng = rng(107);
    for k in 0..60 {
        let mut robot = random_robot(&mut rng, k);
        if robot.dof() == CAP {
            continue;
        }
        let on = if k % 4 == 3 { k % robot.dof() } else { robot.dof() - 1 };
        robot = robot.with_tool_on(on, pose(&mut rng, 0.5)).unwrap();
        let payload = Link { com: vector(&mut rng, 0.3), ..link(&mut rng) };
        let carrying = robot.clone().with_payload(payload).unwrap();
        let extended = carried_by_a_joint(&robot, payload);
        let n = robot.dof();
        for _ in 0..10 {
            let (q, qd, qdd) = state(&mut rng, n);
            let (qe, qde, qdde) = (held(&q), held(&qd), held(&qdd));
            for friction in [Friction::Included, Friction::Excluded] {
                let truth = &rnea_of(&extended, &qe, &qde, &qdde, friction)[..n];
                assert_close(&rnea_of(&carrying, &q, &qd, &qdd, friction), truth, 1e-10, "payload, RNEA");
                assert_close(&lagrange_of(&carrying, &q, &qd, &qdd, friction), truth, 1e-10, "payload, Lagrange");
            }
            let m = crba_of(&carrying, &q);
            let truth = crba_of(&extended, &qe).view((0, 0), (n, n)).into_owned();
            assert_close(m.as_slice(), truth.as_slice(), 1e-10, "payload, CRBA");
            let tau: Vec<f64> = (0..n).map(|_| uniform(&mut rng, -20.0, 20.0)).collect();
            let qdd = forward_of(&carrying, &q, &qd, &tau);
            let back = &rnea_of(&extended, &qe, &qde, &held(&qdd), Friction::Included)[..n];
            assert_close(back, &tau, 1e-9, "payload, forward dynamics");
        }
    }
}

#[test]
fn a_payload_stays_in_the_tool_frame_when_the_tool_moves() {
    let mut rng = rng(108);
    for k in 0..20 {
        let robot = random_robot(&mut rng, k);
        if robot.dof() == CAP {
            continue;
        }
        let payload = link(&mut rng);
        let tool = pose(&mut rng, 0.5);
        let late = robot.clone().with_payload(payload).unwrap().with_tool(tool).unwrap();
        let extended = carried_by_a_joint(&robot.with_tool(tool).unwrap(), payload);
        let (q, qd, qdd) = state(&mut rng, late.dof());
        let truth = &rnea_of(&extended, &held(&q), &held(&qd), &held(&qdd), Friction::Included)[..late.dof()];
        assert_close(&rnea_of(&late, &q, &qd, &qdd, Friction::Included), truth, 1e-10, "tool set after payload");
    }
}

#[test]
fn a_second_payload_replaces_the_first_and_a_zero_one_changes_nothing() {
    let mut rng = rng(109);
    for k in 0..20 {
        let robot = random_robot(&mut rng, k).with_tool(pose(&mut rng, 0.5)).unwrap();
        let (first, second) = (link(&mut rng), link(&mut rng));
        let replaced = robot.clone().with_payload(first).unwrap().with_payload(second).unwrap();
        let only = robot.clone().with_payload(second).unwrap();
        let removed = robot.clone().with_payload(first).unwrap().with_payload(Link::default()).unwrap();
        let zero = robot.clone().with_payload(Link::default()).unwrap();
        assert_eq!(replaced.payload(), second);
        let (q, qd, qdd) = state(&mut rng, robot.dof());
        let of = |r: &Robot<CAP>| rnea_of(r, &q, &qd, &qdd, Friction::Included);
        assert_eq!(of(&replaced), of(&only), "a second payload replaces the first");
        assert_eq!(of(&zero), of(&robot), "a zero payload is no payload, to the bit");
        assert_eq!(of(&removed), of(&robot), "a zero payload removes the first, to the bit");
        assert_eq!(crba_of(&zero, &q), crba_of(&robot, &q));
        assert_ne!(of(&only), of(&robot), "a payload changes τ");
    }
}

#[test]
fn invalid_payloads_are_refused() {
    let robot = random_arm(&mut rng(110));
    let good = Link::from_components(1.0, Vector3::new(0.0, 0.0, 0.1), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    let mut asymmetric = good.inertia;
    asymmetric[(0, 1)] = 0.004;
    let bad = [
        Link { mass: -1.0, ..good },
        Link { mass: f64::NAN, ..good },
        Link { mass: f64::INFINITY, ..good },
        Link { com: Vector3::new(0.0, f64::NAN, 0.0), ..good },
        Link { inertia: Matrix3::from_diagonal(&Vector3::new(-0.01, 0.01, 0.01)), ..good },
        Link { inertia: Matrix3::from_diagonal(&Vector3::new(0.01, f64::INFINITY, 0.01)), ..good },
        Link { inertia: asymmetric, ..good },
    ];
    for payload in bad {
        match robot.clone().with_payload(payload) {
            Err(e @ Error::InvalidPayload { .. }) => assert_eq!(e.quantity(), Some(Quantity::Payload)),
            other => panic!("{payload:?} gave {other:?}"),
        }
    }
    assert!(robot.with_payload(good).is_ok());
}

/// The drives' numbers: joint-side viscous, asymmetric Coulomb and armature,
/// and a motor with a gearbox (G of either sign).
fn random_drive(rng: &mut rand::rngs::StdRng, joint: Joint) -> Joint {
    let g = uniform(rng, 5.0, 100.0) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    Joint {
        friction: scara_core::JointFriction {
            viscous: uniform(rng, 0.0, 2.0),
            coulomb: [uniform(rng, 0.0, 1.0), -uniform(rng, 0.0, 1.0)],
        },
        armature: uniform(rng, 0.0, 0.5),
        drive: Drive {
            gear_ratio: g,
            motor_inertia: uniform(rng, 0.0, 1e-3),
            motor_viscous: uniform(rng, 0.0, 1e-3),
            motor_coulomb: [uniform(rng, 0.0, 0.5), -uniform(rng, 0.0, 0.5)],
        },
        ..joint
    }
}

#[test]
fn drives_add_the_toolboxs_reflected_terms_to_the_rigid_torques() {
    let mut rng = rng(111);
    for k in 0..60 {
        let robot = random_robot(&mut rng, k);
        let bare: Vec<Joint> = robot
            .joints()
            .iter()
            .map(|j| Joint { friction: Default::default(), armature: 0.0, drive: Drive::default(), ..*j })
            .collect();
        let driven: Vec<Joint> = bare.iter().map(|&j| random_drive(&mut rng, j)).collect();
        let (rigid, robot) = (with_joints(&robot, &bare), with_joints(&robot, &driven));
        let n = robot.dof();
        for s in 0..10_usize {
            let (q, mut qd, qdd) = state(&mut rng, n);
            if s.is_multiple_of(3) {
                // At rest there is no Coulomb friction.
                qd[k % n] = 0.0;
            }
            let rigid_tau = rnea_of(&rigid, &q, &qd, &qdd, Friction::Excluded);
            let mut expected = rigid_tau.clone();
            let mut inertial = rigid_tau.clone();
            for (i, j) in driven.iter().enumerate() {
                let (d, g) = (&j.drive, j.drive.gear_ratio);
                let armature = j.armature + g * g * d.motor_inertia;
                let viscous = j.friction.viscous + g * g * d.motor_viscous;
                let coulomb = if qd[i] > 0.0 {
                    j.friction.coulomb[0] + g.abs() * d.motor_coulomb[0]
                } else if qd[i] < 0.0 {
                    j.friction.coulomb[1] + g.abs() * d.motor_coulomb[1]
                } else {
                    0.0
                };
                inertial[i] += armature * qdd[i];
                expected[i] += armature * qdd[i] + viscous * qd[i] + coulomb;
            }
            for (name, tau) in [
                ("RNEA", rnea_of(&robot, &q, &qd, &qdd, Friction::Included)),
                ("Lagrange", lagrange_of(&robot, &q, &qd, &qdd, Friction::Included)),
            ] {
                assert_close(&tau, &expected, 1e-10, &format!("drive, {name}"));
            }
            let without = rnea_of(&robot, &q, &qd, &qdd, Friction::Excluded);
            assert_close(&without, &inertial, 1e-10, "drive, friction excluded");
            let back = forward_of(&robot, &q, &qd, &expected);
            assert_close(&back, &qdd, 1e-8, "drive, forward dynamics");
        }
        let (q, _, _) = state(&mut rng, n);
        let added = crba_of(&robot, &q) - crba_of(&rigid, &q);
        let diagonal: Vec<f64> =
            driven.iter().map(|j| j.armature + j.drive.gear_ratio.powi(2) * j.drive.motor_inertia).collect();
        assert_close(added.as_slice(), DMatrix::from_diagonal(&diagonal.into()).as_slice(), 1e-10, "drive, M");
    }
}

#[test]
fn coulomb_friction_takes_the_side_of_the_motion() {
    let joint = Joint::dh(JointType::Revolute, 0.0, 0.0, 0.3, 0.0)
        .with_link(Link::point_mass(1.0, Vector3::new(-0.15, 0.0, 0.0)))
        .with_coulomb([0.7, -0.2])
        .with_drive(Drive { gear_ratio: -10.0, motor_coulomb: [0.01, -0.03], ..Drive::default() });
    let robot: Robot<1> = Robot::chain(&[joint]).unwrap().with_gravity(Vector3::zeros()).unwrap();
    let tau = |qd: f64| rnea_of(&robot, &[0.0], &[qd], &[0.0], Friction::Included)[0];
    assert_eq!(tau(0.0), 0.0);
    assert_eq!(tau(1e-300), 0.7 + 10.0 * 0.01);
    assert_eq!(tau(-1e-300), -0.2 - 10.0 * 0.03);
}

#[test]
fn friction_on_one_drive_alone_is_not_skipped() {
    // A robot without friction skips the friction loop; one motor's Coulomb
    // friction on the last of two joints is enough to keep it.
    let rigid = Joint::dh(JointType::Revolute, 0.0, 0.0, 0.3, 0.0).with_link(Link::point_mass(1.0, Vector3::zeros()));
    let geared = rigid.with_drive(Drive { gear_ratio: 5.0, motor_coulomb: [0.02, -0.02], ..Drive::default() });
    let robot: Robot<2> = Robot::chain(&[rigid, geared]).unwrap();
    let frictionless: Robot<2> = Robot::chain(&[rigid, rigid]).unwrap();
    let (q, qd, qdd) = ([0.3, -0.2], [0.5, -1.5], [0.1, 0.2]);
    let with = rnea_of(&robot, &q, &qd, &qdd, Friction::Included);
    let without = rnea_of(&frictionless, &q, &qd, &qdd, Friction::Included);
    assert_eq!(with[0], without[0]);
    assert_eq!(with[1], without[1] - 5.0 * 0.02);
}

#[test]
fn drives_that_no_motor_has_are_refused() {
    let base = Joint::dh(JointType::Revolute, 0.0, 0.0, 0.3, 0.0).with_link(Link::point_mass(1.0, Vector3::zeros()));
    let second = |d: Drive| [base, base.with_drive(d)];
    let with_drive = |d: Drive| Robot::<2>::chain(&second(d)).unwrap_err();
    let with_coulomb = |c: [f64; 2]| Robot::<2>::chain(&[base, base.with_coulomb(c)]).unwrap_err();
    let d = Drive::default();
    let cases = [
        (with_drive(Drive { motor_inertia: -1e-4, ..d }), Quantity::MotorInertia),
        (with_drive(Drive { motor_viscous: -1e-4, ..d }), Quantity::MotorViscous),
        (with_drive(Drive { motor_coulomb: [-0.1, -0.1], ..d }), Quantity::MotorCoulomb),
        (with_drive(Drive { motor_coulomb: [0.1, 0.1], ..d }), Quantity::MotorCoulomb),
        (with_drive(Drive { gear_ratio: f64::NAN, ..d }), Quantity::GearRatio),
        (with_drive(Drive { gear_ratio: f64::INFINITY, ..d }), Quantity::GearRatio),
        (with_drive(Drive { motor_inertia: f64::NAN, ..d }), Quantity::MotorInertia),
        (with_drive(Drive { motor_coulomb: [0.1, f64::NEG_INFINITY], ..d }), Quantity::MotorCoulomb),
        // A ratio whose square overflows: G²·Jm is not finite, and is named so.
        (with_drive(Drive { gear_ratio: 1e200, motor_inertia: 1.0, ..d }), Quantity::ReflectedInertia),
        (with_drive(Drive { gear_ratio: 1e200, motor_viscous: 1.0, ..d }), Quantity::ReflectedFriction),
        (with_coulomb([0.1, 0.2]), Quantity::Coulomb),
        (with_coulomb([-0.1, -0.2]), Quantity::Coulomb),
    ];
    for (e, quantity) in cases {
        assert_eq!(e.quantity(), Some(quantity), "{e:?}");
        assert!(
            matches!(
                e,
                Error::Negative { joint: 1, .. }
                    | Error::NonFinite { joint: Some(1), .. }
                    | Error::CoulombSign { joint: 1, .. }
            ),
            "{e:?}"
        );
    }
    assert!(matches!(with_drive(Drive { motor_coulomb: [0.1, 0.1], ..d }), Error::CoulombSign { value: 0.1, .. }));
    assert!(matches!(with_coulomb([0.1, 0.2]), Error::CoulombSign { value: 0.2, .. }));
    // A negative ratio is a motor turning the other way: allowed.
    assert!(Robot::<2>::chain(&second(Drive { gear_ratio: -50.0, motor_inertia: 1e-4, ..d })).is_ok());
    // A ratio of 0 is a motor that never turns; without a motor, any ratio reflects nothing.
    for motor in [
        Drive { motor_inertia: 1e-4, ..d },
        Drive { motor_viscous: 1e-3, ..d },
        Drive { motor_coulomb: [0.1, 0.0], ..d },
    ] {
        let e = with_drive(Drive { gear_ratio: 0.0, ..motor });
        assert_eq!(e, Error::MotorNeverTurns { joint: 1 });
        assert_eq!(e.quantity(), Some(Quantity::GearRatio));
    }
    for gear_ratio in [0.0, 1e200, -1e300] {
        assert!(Robot::<2>::chain(&second(Drive { gear_ratio, ..d })).is_ok(), "{gear_ratio}");
    }
}

#[test]
fn a_welded_frame_moves_with_its_link() {
    let mut rng = rng(112);
    let h = 1e-6;
    for k in 0..40 {
        let robot = random_robot(&mut rng, k);
        let n = robot.dof();
        let (q, _, _) = state(&mut rng, n);
        let offset = pose(&mut rng, 0.5);
        let on = k % n;
        let welded = Frame::Fixed { link: Some(on), offset };
        let link_pose = frame_pose(&robot, &q, Frame::Link(on)).unwrap();
        assert_close(
            frame_pose(&robot, &q, welded).unwrap().as_slice(),
            (link_pose * offset.to_homogeneous()).as_slice(),
            1e-14,
            "welded pose",
        );
        let j = jacobian(&robot, &q, welded).unwrap();
        for c in 0..n {
            let shifted = |s: f64| {
                let mut q = q.clone();
                q[c] += s;
                frame_pose(&robot, &q, welded).unwrap()
            };
            let (plus, minus) = (shifted(h), shifted(-h));
            let linear = (plus.fixed_view::<3, 1>(0, 3) - minus.fixed_view::<3, 1>(0, 3)) / (2.0 * h);
            let r_dot: Matrix3<f64> = (plus.fixed_view::<3, 3>(0, 0) - minus.fixed_view::<3, 3>(0, 0)) / (2.0 * h);
            let w = r_dot * frame_pose(&robot, &q, welded).unwrap().fixed_view::<3, 3>(0, 0).transpose();
            let angular = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            let expected: Vec<f64> = linear.iter().chain(angular.iter()).copied().collect();
            assert_close(j.column(c).as_slice(), &expected, 1e-7, "welded frame's Jacobian");
            if !robot.supports(c, on) {
                assert!(j.column(c).iter().all(|&x| x == 0.0), "a joint off the frame's path moves it");
            }
        }
        // Welded to the base: the base pose times the offset, and still.
        let on_base = Frame::Fixed { link: None, offset };
        let expected = robot.base().to_homogeneous() * offset.to_homogeneous();
        assert_close(frame_pose(&robot, &q, on_base).unwrap().as_slice(), expected.as_slice(), 1e-14, "on the base");
        assert!(jacobian(&robot, &q, on_base).unwrap().iter().all(|&x| x == 0.0));
        // No such link.
        let beyond = Frame::Fixed { link: Some(n), offset };
        assert!(
            matches!(frame_pose(&robot, &q, beyond), Err(Error::NoSuchFrame { index, last }) if index == n && last == n - 1)
        );
    }
}

#[test]
fn a_tool_on_a_link_is_the_frame_welded_there() {
    let mut rng = rng(113);
    for k in 0..30 {
        let robot = random_robot(&mut rng, k);
        let n = robot.dof();
        assert_eq!(robot.tool_parent(), n - 1);
        let (on, at) = (k % n, pose(&mut rng, 0.5));
        let tooled = robot.clone().with_tool_on(on, at).unwrap();
        assert_eq!(tooled.tool_parent(), on);
        let (q, _, _) = state(&mut rng, n);
        let welded = Frame::Fixed { link: Some(on), offset: at };
        assert_eq!(frame_pose(&tooled, &q, Frame::Tool).unwrap(), frame_pose(&robot, &q, welded).unwrap());
        assert_eq!(jacobian(&tooled, &q, Frame::Tool).unwrap(), jacobian(&robot, &q, welded).unwrap());
        // with_tool keeps the link the tool is on.
        let moved = tooled.with_tool(Isometry3::identity()).unwrap();
        assert_eq!(moved.tool_parent(), on);
        assert_eq!(frame_pose(&moved, &q, Frame::Tool).unwrap(), frame_pose(&robot, &q, Frame::Link(on)).unwrap());
        assert!(matches!(robot.with_tool_on(n, at), Err(Error::NoSuchFrame { .. })));
    }
}

#[test]
fn the_puma_560s_published_inertias_break_the_triangle_inequality_at_links_1_and_3() {
    let puma: Robot<6> = puma560();
    let violations: Vec<(Option<usize>, [f64; 3])> = puma.triangle_violations().collect();
    let joints: Vec<Option<usize>> = violations.iter().map(|(j, _)| *j).collect();
    assert_eq!(joints, [Some(0), Some(2)]);
    // The tables' own numbers, as a diagonal tensor gives them.
    assert_eq!(violations[0].1, [0.0, 0.35, 0.0]);
    assert_eq!(violations[1].1, [0.066, 0.086, 0.0125]);
    // A turned tensor gives its principal moments.
    let r = rotation(&mut rng(115));
    let turned = Link { inertia: r * puma.joints()[2].link.inertia * r.transpose(), ..puma.joints()[2].link };
    let mut moments = turned.triangle_violation().expect("still not a rigid body");
    moments.sort_by(f64::total_cmp);
    assert_close(&moments, &[0.0125, 0.066, 0.086], 1e-12, "link 3's principal moments, turned");
    assert!(matches!(puma.check_triangle_inequality(), Err(Error::InertiaTriangle { joint: 0, .. })));
    // A random arm is physical; a payload that is not shows as `None`.
    let arm = random_arm(&mut rng(114));
    assert_eq!(arm.triangle_violations().count(), 0);
    assert!(arm.check_triangle_inequality().is_ok());
    let rod_like = Link::from_components(1.0, Vector3::zeros(), [0.1, 0.01, 0.01, 0.0, 0.0, 0.0]);
    let carrying = arm.with_payload(rod_like).unwrap();
    assert_eq!(carrying.triangle_violations().map(|(j, _)| j).collect::<Vec<_>>(), [None]);
    assert!(matches!(carrying.check_triangle_inequality(), Err(Error::InvalidPayload { .. })));
}

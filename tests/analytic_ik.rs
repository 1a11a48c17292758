//! Analytic inverse kinematics: for each family (SCARA RRP and RRPR, 6R
//! arms with a spherical wrist, 6R arms with three parallel joints), fixed
//! robots and random ones of the same geometry. Targets come from forward
//! kinematics of random q; every solution is checked by the allocating
//! forward kinematics (a second way to the pose), the q the target came
//! from must be among them, and the count must be the geometry's.
//! Robots that fit no family, by as little as 1e-6, must be refused.

use crate::common;

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use common::*;
use rand::rngs::StdRng;
use rand::Rng;
use scara_core::nalgebra::{try_convert, Isometry3, Matrix4, Translation3, UnitQuaternion, Vector3};
use scara_core::{
    analytic_ik, analytic_ik_into, forward_kinematics, inverse_kinematics_into, robots, AnalyticMismatch, Category,
    Error, Frame, IkOptions, Joint, JointType, Link, Robot, Workspace, MAX_ANALYTIC_SOLUTIONS,
};

const R: JointType = JointType::Revolute;
const P: JointType = JointType::Prismatic;

fn rigid(m: Matrix4<f64>) -> Isometry3<f64> {
    try_convert(m).expect("a rigid transform")
}

fn tool_pose<const N: usize>(robot: &Robot<N>, q: &[f64]) -> Matrix4<f64> {
    forward_kinematics(robot, q).unwrap().tool
}

/// Every analytic solution of `target`, sorted from `reference`.
fn solve<const N: usize>(robot: &Robot<N>, target: &Matrix4<f64>, reference: &[f64]) -> Result<Vec<Vec<f64>>, Error> {
    let mut solutions = [[f64::NAN; N]; MAX_ANALYTIC_SOLUTIONS];
    let count =
        analytic_ik_into(robot, &mut Workspace::new(), Frame::Tool, &rigid(*target), reference, &mut solutions)?;
    Ok(solutions[..count].iter().map(|q| q[..robot.dof()].to_vec()).collect())
}

/// Whether q and p are the same joint position, revolute joints up to whole turns.
fn same_up_to_turns<const N: usize>(robot: &Robot<N>, q: &[f64], p: &[f64], tol: f64) -> bool {
    robot.joints().iter().zip(q.iter().zip(p)).all(|(j, (a, b))| {
        let d = a - b;
        match j.kind {
            JointType::Revolute => (d - TAU * (d / TAU).round()).abs() < tol,
            JointType::Prismatic => d.abs() < tol,
        }
    })
}

fn distance(q: &[f64], p: &[f64]) -> f64 {
    q.iter().zip(p).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt()
}

/// The checks every solve must pass: each solution reaches the target by
/// forward kinematics to 1e-9, is within the limits, none repeats, they are
/// sorted from the reference, and `truth` (if given) is among them.
fn check<const N: usize>(
    robot: &Robot<N>,
    target: &Matrix4<f64>,
    reference: &[f64],
    solutions: &[Vec<f64>],
    truth: Option<&[f64]>,
) {
    for q in solutions {
        let reached = tool_pose(robot, q);
        let (a, b) = (rigid(reached), rigid(*target));
        let position = (a.translation.vector - b.translation.vector).norm();
        // An RRP SCARA reaches positions; its rotation follows the elbow.
        let rotation = if robot.dof() == 3 { 0.0 } else { a.rotation.angle_to(&b.rotation) };
        assert!(position <= 1e-9 && rotation <= 1e-9, "{q:?} misses the target by {position:e} m, {rotation:e} rad");
        for (j, &x) in robot.joints().iter().zip(q) {
            if let Some([lo, hi]) = j.limits.position {
                assert!((lo..=hi).contains(&x), "{q:?} outside the limits");
            } else if j.kind == R {
                let r = reference[q.iter().position(|y| *y == x).unwrap()];
                assert!((x - r).abs() <= PI + 1e-12, "{q:?}: a continuous joint is not within π of the reference");
            }
        }
    }
    for (i, q) in solutions.iter().enumerate() {
        for p in &solutions[..i] {
            assert!(!same_up_to_turns(robot, q, p, 1e-9) || distance(q, p) > 1e-9, "{q:?} repeats");
        }
    }
    for pair in solutions.windows(2) {
        assert!(distance(&pair[0], reference) <= distance(&pair[1], reference), "not sorted: {pair:?}");
    }
    if let Some(truth) = truth {
        assert!(
            solutions.iter().any(|q| same_up_to_turns(robot, q, truth, 1e-7)),
            "{truth:?} is not among {solutions:?}"
        );
    }
}

/// Random q within the limits (±π, and ±0.5 m for a prismatic joint, without them).
fn random_q<const N: usize>(robot: &Robot<N>, rng: &mut StdRng) -> Vec<f64> {
    robot
        .joints()
        .iter()
        .map(|j| {
            let [lo, hi] = j.limits.position.unwrap_or(if j.kind == R { [-PI, PI] } else { [-0.5, 0.5] });
            uniform(rng, lo, hi)
        })
        .collect()
}

/// How many solutions a family's poses have.
#[derive(Clone, Copy)]
enum Count {
    /// Always this many (a SCARA's 2, the Puma's 8).
    Exactly(usize),
    /// Up to 8, two per branch within reach, some poses all 8 (a UR's, a
    /// random 6R arm's): then the numerical solver from random seeds must
    /// find no solution the analytic one lacks.
    Branches,
}

/// Whether the numerical solver, from `seeds` random seeds, finds only
/// solutions among `solutions`; the number of its successes.
fn numerical_finds_no_other<const N: usize>(
    robot: &Robot<N>,
    rng: &mut StdRng,
    target: &Matrix4<f64>,
    solutions: &[Vec<f64>],
    seeds: usize,
) -> usize {
    let options =
        IkOptions { position_tolerance: 1e-10, rotation_tolerance: 1e-10, restarts: 0, ..IkOptions::default() };
    let mut q = vec![0.0; robot.dof()];
    let mut successes = 0;
    for _ in 0..seeds {
        let seed = random_q(robot, rng);
        let report = inverse_kinematics_into(
            robot,
            &mut Workspace::new(),
            Frame::Tool,
            &rigid(*target),
            &seed,
            &options,
            || false,
            &mut q,
        )
        .unwrap();
        if report.success {
            successes += 1;
            // Near a singularity 1e-10 in the pose leaves microradians in q.
            assert!(
                solutions.iter().any(|s| same_up_to_turns(robot, s, &q, 1e-5)),
                "the numerical solver found {q:?}, not among {solutions:?}"
            );
        }
    }
    successes
}

/// `trials` random poses of `robot`: each solved from a random reference,
/// checked, and its count compared with `count`.
fn round_trips<const N: usize>(robot: &Robot<N>, rng: &mut StdRng, trials: usize, count: Count) {
    let mut eights = 0;
    for _ in 0..trials {
        let q = random_q(robot, rng);
        let target = tool_pose(robot, &q);
        let reference = random_q(robot, rng);
        let solutions = solve(robot, &target, &reference).unwrap();
        check(robot, &target, &reference, &solutions, Some(&q));
        match count {
            Count::Exactly(count) => assert_eq!(solutions.len(), count, "at q = {q:?}: {solutions:?}"),
            Count::Branches => {
                assert!(solutions.len() <= 8 && solutions.len() % 2 == 0, "at q = {q:?}: {solutions:?}");
                eights += usize::from(solutions.len() == 8);
                numerical_finds_no_other(robot, rng, &target, &solutions, 4);
            }
        }
    }
    if matches!(count, Count::Branches) && trials >= 20 {
        assert!(eights > 0, "no pose of {trials} had 8 solutions");
    }
}

/// `robot` with joint i's position limits `limits[i]`.
fn with_limits<const N: usize>(robot: &Robot<N>, limits: &[[f64; 2]]) -> Robot<N> {
    limited(robot, |i, _| Some(limits[i]))
}

fn puma() -> Robot<CAP> {
    robots::puma560()
}

/// The Puma 560 within the Robotics Toolbox's limits.
fn limited_puma() -> Robot<CAP> {
    let deg = [[-160.0, 160.0], [-110.0, 110.0], [-135.0, 135.0], [-266.0, 266.0], [-100.0, 100.0], [-266.0, 266.0]];
    with_limits(&puma(), &deg.map(|l: [f64; 2]| l.map(f64::to_radians)))
}

/// A UR5 by Universal Robots' standard DH table, limits ±2π.
fn ur5() -> Robot<CAP> {
    let rows = [
        (0.089159, 0.0, FRAC_PI_2),
        (0.0, -0.425, 0.0),
        (0.0, -0.39225, 0.0),
        (0.10915, 0.0, FRAC_PI_2),
        (0.09465, 0.0, -FRAC_PI_2),
        (0.0823, 0.0, 0.0),
    ];
    let joints: Vec<_> = rows
        .iter()
        .map(|&(d, a, alpha)| Joint::dh(R, 0.0, d, a, alpha).with_link(Link::point_mass(1.0, Vector3::zeros())))
        .collect();
    with_limits(&Robot::chain(&joints).unwrap(), &[[-TAU, TAU]; 6])
}

/// An RRPR SCARA in DH: two arms, the quill, a turning tool with an offset.
fn rrpr() -> Robot<CAP> {
    let joints = [
        Joint::dh(R, 0.0, 0.4, 0.35, 0.0),
        Joint::dh(R, 0.0, 0.0, 0.3, PI),
        Joint::dh(P, 0.0, 0.0, 0.0, 0.0),
        Joint::dh(R, 0.0, 0.1, 0.0, 0.0),
    ];
    let joints = joints.map(|j| j.with_link(Link::point_mass(1.0, Vector3::zeros())));
    let tool =
        Isometry3::from_parts(Translation3::new(0.05, 0.02, 0.1), UnitQuaternion::from_euler_angles(0.0, 0.0, 0.3));
    Robot::chain(&joints).unwrap().with_tool(tool).unwrap()
}

/// A joint at `placement` carrying a random link.
fn placed(rng: &mut StdRng, kind: JointType, placement: Isometry3<f64>) -> Joint {
    Joint { link_frame: pose(rng, 0.3), ..Joint::new(kind, placement) }.with_link(link(rng))
}

/// A placement that keeps the parent's z axis (turned about it, or flipped
/// to −z), the origin anywhere: the next axis parallel to this one.
fn parallel(rng: &mut StdRng, scale: f64) -> Isometry3<f64> {
    let flip = if rng.random_bool(0.5) { PI } else { 0.0 };
    Isometry3::from_parts(
        Translation3::from(vector(rng, scale)),
        UnitQuaternion::from_euler_angles(0.0, 0.0, uniform(rng, -PI, PI))
            * UnitQuaternion::from_euler_angles(flip, 0.0, 0.0),
    )
}

/// A placement whose origin is on the parent's z axis: the axes meet there.
fn meeting(rng: &mut StdRng, along: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::new(0.0, 0.0, along), rotation(rng).into())
}

/// A chain in URDF form of joints at `placements`, each given from the
/// parent's moved joint frame (so that the axes keep the relation the
/// placement gives them), each link frame random, at a random base with a
/// random tool.
fn urdf_chain(rng: &mut StdRng, kinds: &[JointType], placements: &[Isometry3<f64>]) -> Robot<CAP> {
    let mut joints: Vec<Joint> = Vec::new();
    for (&kind, &placement) in kinds.iter().zip(placements) {
        let parent_link_frame = joints.last().map_or(Isometry3::identity(), |j| j.link_frame);
        joints.push(placed(rng, kind, parent_link_frame.inverse() * placement));
    }
    let (base, tool) = (pose(rng, 1.0), pose(rng, 0.3));
    Robot::chain(&joints).unwrap().with_base(base).unwrap().with_tool(tool).unwrap()
}

/// A random SCARA, every axis parallel (some flipped), in URDF placements.
fn random_scara(rng: &mut StdRng, kinds: &[JointType]) -> Robot<CAP> {
    let mut placements = vec![pose(rng, 0.5)];
    for _ in 1..kinds.len() {
        placements.push(parallel(rng, 0.5));
    }
    urdf_chain(rng, kinds, &placements)
}

/// A random 6R arm with joints 1 and 2 parallel and a spherical wrist.
fn random_spherical(rng: &mut StdRng) -> Robot<CAP> {
    let placements =
        [pose(rng, 0.5), pose(rng, 0.5), parallel(rng, 0.6), pose(rng, 0.5), meeting(rng, 0.4), meeting(rng, 0.0)];
    urdf_chain(rng, &[R; 6], &placements)
}

/// A random 6R arm with joints 0 and 1 meeting and a spherical wrist.
fn random_spherical_shoulder(rng: &mut StdRng) -> Robot<CAP> {
    let placements =
        [pose(rng, 0.5), meeting(rng, 0.3), pose(rng, 0.6), pose(rng, 0.5), meeting(rng, 0.4), meeting(rng, 0.0)];
    urdf_chain(rng, &[R; 6], &placements)
}

/// A random 6R arm with a spherical wrist and its first three joints in
/// general position (Pieper's quartic).
fn random_spherical_general(rng: &mut StdRng) -> Robot<CAP> {
    let placements =
        [pose(rng, 0.5), pose(rng, 0.5), pose(rng, 0.6), pose(rng, 0.5), meeting(rng, 0.4), meeting(rng, 0.0)];
    urdf_chain(rng, &[R; 6], &placements)
}

/// A random 6R arm with joints 1, 2, 3 parallel and joints 4 and 5 meeting.
fn random_three_parallel(rng: &mut StdRng) -> Robot<CAP> {
    let placements =
        [pose(rng, 0.5), pose(rng, 0.5), parallel(rng, 0.6), parallel(rng, 0.6), pose(rng, 0.4), meeting(rng, 0.3)];
    urdf_chain(rng, &[R; 6], &placements)
}

#[test]
fn seed_scara_has_both_elbows_as_derived_by_hand() {
    let robot: Robot<CAP> = robots::seed_scara();
    let s = scara_core::ScaraParameters::SEED;
    let mut rng = rng(1);
    for _ in 0..200 {
        let q = random_q(&robot, &mut rng);
        let target = tool_pose(&robot, &q);
        let solutions = solve(&robot, &target, &q).unwrap();
        check(&robot, &target, &q, &solutions, Some(&q));
        assert_eq!(solutions.len(), 2);
        // By hand: link 1 flips the z axis, so the tool is at
        // a₁ e^{iθ₁} + a₂ e^{i(θ₁ − θ₂)} and z = d₁ − d; the elbow from the
        // cosine rule, the shoulder from the angle of the tool.
        let (x, y, z) = (target[(0, 3)], target[(1, 3)], target[(2, 3)]);
        let cos2 = (x * x + y * y - s.a1 * s.a1 - s.a2 * s.a2) / (2.0 * s.a1 * s.a2);
        for sign in [1.0, -1.0] {
            let theta2 = sign * cos2.clamp(-1.0, 1.0).acos();
            let theta1 = y.atan2(x) - (-s.a2 * theta2.sin()).atan2(s.a1 + s.a2 * theta2.cos());
            let hand = [theta1, theta2, s.d1 - z];
            assert!(
                solutions.iter().any(|q| same_up_to_turns(&robot, q, &hand, 1e-9)),
                "{hand:?} not in {solutions:?}"
            );
        }
    }
}

#[test]
fn rrpr_scara_has_two_solutions() {
    round_trips(&rrpr(), &mut rng(2), 200, Count::Exactly(2));
}

#[test]
fn puma560_has_eight_solutions() {
    round_trips(&puma(), &mut rng(3), 300, Count::Exactly(8));
}

#[test]
fn ur5_has_up_to_eight_solutions_and_no_other() {
    round_trips(&ur5(), &mut rng(4), 100, Count::Branches);
}

#[test]
fn random_robots_of_each_family() {
    let mut rng = rng(5);
    for _ in 0..40 {
        let robot = random_scara(&mut rng, &[R, R, P]);
        round_trips(&robot, &mut rng, 5, Count::Exactly(2));
        let robot = random_scara(&mut rng, &[R, R, P, R]);
        round_trips(&robot, &mut rng, 5, Count::Exactly(2));
        let robot = random_spherical(&mut rng);
        round_trips(&robot, &mut rng, 5, Count::Branches);
        let robot = random_spherical_shoulder(&mut rng);
        round_trips(&robot, &mut rng, 5, Count::Branches);
        let robot = random_three_parallel(&mut rng);
        round_trips(&robot, &mut rng, 5, Count::Branches);
        let robot = random_spherical_general(&mut rng);
        round_trips(&robot, &mut rng, 5, Count::Branches);
    }
}

#[test]
fn spherical_wrist_arms_in_general_position_have_up_to_eight_solutions_and_no_other() {
    let mut rng = rng(12);
    for _ in 0..5 {
        let robot = random_spherical_general(&mut rng);
        round_trips(&robot, &mut rng, 20, Count::Branches);
    }
}

#[test]
fn limits_are_respected_and_turns_taken_nearest_the_reference() {
    let mut rng = rng(6);
    let robot = limited_puma();
    for _ in 0..300 {
        let q = random_q(&robot, &mut rng);
        let target = tool_pose(&robot, &q);
        let reference = random_q(&robot, &mut rng);
        let solutions = solve(&robot, &target, &reference).unwrap();
        check(&robot, &target, &reference, &solutions, Some(&q));
        assert!(solutions.len() <= 8);
    }
    // The UR5's ±2π: every joint has two turns within its limits; from the
    // true q as reference, the nearest solution is that q itself, not a turn away.
    let robot = ur5();
    for _ in 0..300 {
        let q: Vec<f64> = (0..6).map(|_| uniform(&mut rng, -TAU, TAU)).collect();
        let target = tool_pose(&robot, &q);
        let solutions = solve(&robot, &target, &q).unwrap();
        check(&robot, &target, &q, &solutions, Some(&q));
        assert!(distance(&solutions[0], &q) < 1e-7, "{:?} for {q:?}", solutions[0]);
    }
    // A limit that leaves the true angle but no other: joint 0 within ±0.2 rad of it.
    let q = [0.4, -0.5, 0.8, 0.2, 0.6, -0.4];
    let mut limits = [[-TAU, TAU]; 6];
    limits[0] = [0.2, 0.6];
    let robot = with_limits(&puma(), &limits);
    let solutions = solve(&robot, &tool_pose(&robot, &q), &[0.0; 6]).unwrap();
    assert_eq!(solutions.len(), 4, "the shoulder's other side is outside the limits: {solutions:?}");
    assert!(solutions.iter().all(|s| (s[0] - 0.4).abs() < 1e-9));
    // A pose whose q has joints at their limits: the q is found, on them.
    let robot = limited_puma();
    for side in [0, 1] {
        let q: Vec<f64> = robot.joints().iter().map(|j| j.limits.position.unwrap()[side]).collect();
        let target = tool_pose(&robot, &q);
        let solutions = solve(&robot, &target, &q).unwrap();
        check(&robot, &target, &q, &solutions, Some(&q));
    }
}

#[test]
fn a_short_slice_gets_the_nearest() {
    let robot = puma();
    let q = [0.3, -0.5, 0.8, 0.2, 0.6, -0.4];
    let target = tool_pose(&robot, &q);
    let all = solve(&robot, &target, &[0.0; 6]).unwrap();
    let mut three = [[0.0; CAP]; 3];
    let count =
        analytic_ik_into(&robot, &mut Workspace::new(), Frame::Tool, &rigid(target), &[0.0; 6], &mut three).unwrap();
    assert_eq!(count, 3);
    for (short, full) in three.iter().zip(&all) {
        assert_eq!(&short[..6], &full[..]);
    }
    let count =
        analytic_ik_into(&robot, &mut Workspace::new(), Frame::Tool, &rigid(target), &[0.0; 6], &mut []).unwrap();
    assert_eq!(count, 0);
    // The allocating call gives them all.
    assert_eq!(analytic_ik(&robot, Frame::Tool, &rigid(target), &[0.0; 6]).unwrap(), all);
}

#[test]
fn unreachable_poses_have_no_solutions() {
    let mut rng = rng(7);
    let far = |m: Matrix4<f64>| {
        let mut m = m;
        m[(0, 3)] += 10.0;
        m
    };
    let seed: Robot<CAP> = robots::seed_scara();
    for robot in [puma(), ur5(), rrpr(), seed] {
        for _ in 0..20 {
            let q = random_q(&robot, &mut rng);
            let target = far(tool_pose(&robot, &q));
            assert_eq!(solve(&robot, &target, &q).unwrap(), Vec::<Vec<f64>>::new());
        }
    }
    // An RRPR SCARA's tool cannot tilt: a reachable position at a tilted rotation has none.
    let robot = rrpr();
    let tilt = Isometry3::rotation(Vector3::new(1e-6, 0.0, 0.0)).to_homogeneous();
    let target = tool_pose(&robot, &[0.3, 0.4, 0.2, -0.5]) * tilt;
    assert!(solve(&robot, &target, &[0.0; 4]).unwrap().is_empty());
    // An RRP one reaches positions: the same tilt changes nothing.
    let robot: Robot<CAP> = robots::seed_scara();
    let target = tool_pose(&robot, &[0.3, 0.4, 0.2]) * tilt;
    assert_eq!(solve(&robot, &target, &[0.0; 3]).unwrap().len(), 2);
}

#[test]
fn agrees_with_the_numerical_solver() {
    let mut rng = rng(8);
    for robot in [puma(), ur5(), limited_puma(), rrpr()] {
        let n = robot.dof();
        for _ in 0..30 {
            let target = tool_pose(&robot, &random_q(&robot, &mut rng));
            let seed = random_q(&robot, &mut rng);
            let mut q = vec![0.0; n];
            let options = IkOptions { position_tolerance: 1e-10, rotation_tolerance: 1e-10, ..IkOptions::default() };
            let report = inverse_kinematics_into(
                &robot,
                &mut Workspace::new(),
                Frame::Tool,
                &rigid(target),
                &seed,
                &options,
                || false,
                &mut q,
            )
            .unwrap();
            assert!(report.success);
            let solutions = solve(&robot, &target, &q).unwrap();
            assert!(distance(&solutions[0], &q) < 1e-6, "numerical {q:?}, analytic {solutions:?}");
        }
    }
}

/// The refusal of `robot`, checked to be one and to say why.
fn refusal<const N: usize>(robot: &Robot<N>) -> AnalyticMismatch {
    let target = tool_pose(robot, &vec![0.1; robot.dof()]);
    match solve(robot, &target, &vec![0.0; robot.dof()]) {
        Err(e @ Error::NoAnalyticIk { mismatch }) => {
            assert_eq!(e.category(), Category::NotApplicable);
            assert!(e.to_string().starts_with("no analytic inverse kinematics fits the robot: "), "{e}");
            mismatch
        }
        other => panic!("not refused: {other:?}"),
    }
}

#[test]
fn robots_that_fit_no_family_are_refused() {
    let mut rng = rng(9);
    for _ in 0..50 {
        let robot = random_tree(&mut rng, 6);
        let joints: Vec<_> = robot.joints().iter().map(|j| Joint { kind: R, parent: None, ..*j }).collect();
        let robot: Robot<CAP> = Robot::chain(&joints).unwrap();
        assert!(matches!(refusal(&robot), AnalyticMismatch::SixAxis { .. }));
    }
    // Seven joints; a tree; a prismatic 6-axis arm.
    let seven: Vec<_> = (0..7)
        .map(|_| {
            let placement = pose(&mut rng, 0.4);
            placed(&mut rng, R, placement)
        })
        .collect();
    let seven: Robot<CAP> = Robot::chain(&seven).unwrap();
    assert_eq!(refusal(&seven), AnalyticMismatch::JointTypes);
    let joints: Vec<_> =
        puma().joints().iter().enumerate().map(|(i, j)| j.with_parent(i.checked_sub(1 + (i == 5) as usize))).collect();
    assert_eq!(refusal(&Robot::<CAP>::tree(&joints).unwrap()), AnalyticMismatch::NotAChain);
    assert_eq!(refusal(&random_arm(&mut rng)), AnalyticMismatch::JointTypes);
    // A tool on another link than the last.
    let robot = puma().with_tool_on(4, Isometry3::identity()).unwrap();
    assert_eq!(refusal(&robot), AnalyticMismatch::NotAChain);
    // A SCARA whose first arm has no length: joints 0 and 1 on one line.
    let joints = [Joint::dh(R, 0.0, 0.3, 0.0, 0.0), Joint::dh(R, 0.0, 0.0, 0.4, 0.0), Joint::dh(P, 0.0, 0.0, 0.0, 0.0)];
    assert_eq!(refusal(&Robot::<CAP>::chain(&joints).unwrap()), AnalyticMismatch::CoincidentAxes);
    // A Puma whose waist turns about the shoulder's direction (joints 0, 1, 2 parallel).
    let mut joints: Vec<_> = puma().joints().to_vec();
    joints[0] = Joint::dh(R, 0.0, 0.0, 0.2, 0.0);
    assert_eq!(refusal(&Robot::<CAP>::chain(&joints).unwrap()), AnalyticMismatch::FirstAxisParallel);
}

#[test]
fn a_geometry_off_by_a_micrometre_or_microradian_is_refused() {
    let tilt = Isometry3::rotation(Vector3::new(1e-6, 0.0, 0.0));
    // A SCARA whose elbow axis is tilted by 1e-6 rad.
    let mut joints: Vec<_> = robots::seed_scara::<CAP>().joints().to_vec();
    joints[1].placement *= tilt;
    let robot: Robot<CAP> = Robot::chain(&joints).unwrap();
    match refusal(&robot) {
        AnalyticMismatch::NotParallel { joint: 1, angle } => assert!((angle - 1e-6).abs() < 1e-9, "{angle}"),
        other => panic!("{other:?}"),
    }
    let message = solve(&robot, &Matrix4::identity(), &[0.0; 3]).unwrap_err().to_string();
    assert!(message.contains("joint 1 is 9.99") && message.contains("rad from parallel"), "{message}");
    // A Puma whose wrist is 1 µm from one point.
    let mut joints: Vec<_> = puma().joints().to_vec();
    joints[5].placement = Isometry3::translation(1e-6, 0.0, 0.0) * joints[5].placement;
    let robot: Robot<CAP> = Robot::chain(&joints).unwrap();
    match refusal(&robot) {
        AnalyticMismatch::SixAxis { wrist, .. } => assert!((wrist - 1e-6).abs() < 1e-9, "{wrist}"),
        other => panic!("{other:?}"),
    }
    // A UR5 whose elbow axis is tilted by 1e-6 rad.
    let mut joints: Vec<_> = ur5().joints().to_vec();
    joints[2].placement *= tilt;
    let robot: Robot<CAP> = Robot::chain(&joints).unwrap();
    match refusal(&robot) {
        AnalyticMismatch::SixAxis { parallel, .. } => assert!((parallel - 1e-6).abs() < 1e-9, "{parallel}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn refusals_name_the_joints_as_the_front_ends_do() {
    let tilted = Error::NoAnalyticIk { mismatch: AnalyticMismatch::NotParallel { joint: 2, angle: 1e-6 } };
    assert_eq!(tilted.joint(), Some(2));
    assert_eq!(
        tilted.display_with(&["\"shoulder\"", "\"elbow\"", "\"quill\""]).to_string(),
        "no analytic inverse kinematics fits the robot: a SCARA needs every axis parallel to that of joint \
         \"shoulder\", but joint \"quill\" is 1e-6 rad from parallel"
    );
    let six =
        Error::NoAnalyticIk { mismatch: AnalyticMismatch::SixAxis { wrist: 1.2e-3, parallel: 0.5, forearm: 0.02 } };
    let names = ["a", "b", "c", "d", "e", "f"];
    let message = six.display_with(&names).to_string();
    assert!(message.contains("joint d, joint e and joint f are 0.0012 m from one point"), "{message}");
    assert!(message.contains("joint e and joint f 0.02 m apart"), "{message}");
}

#[test]
fn bad_arguments_are_errors() {
    let robot = puma();
    let target = rigid(tool_pose(&robot, &[0.0; 6]));
    let mut out = [[0.0; CAP]; 8];
    let mut ws = Workspace::new();
    assert!(matches!(
        analytic_ik_into(&robot, &mut ws, Frame::Tool, &target, &[0.0; 5], &mut out),
        Err(Error::DimensionMismatch { .. })
    ));
    assert!(matches!(
        analytic_ik_into(&robot, &mut ws, Frame::Tool, &target, &[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0], &mut out),
        Err(Error::NonFinite { joint: Some(2), .. })
    ));
    let mut nan = target;
    nan.translation.x = f64::INFINITY;
    assert!(matches!(
        analytic_ik_into(&robot, &mut ws, Frame::Tool, &nan, &[0.0; 6], &mut out),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn singular_poses_give_only_solutions_that_reach() {
    // The seed's arm stretched out: the two elbows are one.
    let robot: Robot<CAP> = robots::seed_scara();
    let q = [0.3, 0.0, 0.2];
    let target = tool_pose(&robot, &q);
    let solutions = solve(&robot, &target, &q).unwrap();
    check(&robot, &target, &q, &solutions, Some(&q));
    assert_eq!(solutions.len(), 1, "{solutions:?}");
    // The Puma's wrist straight (joint 4 at 0): joints 3 and 5 share one
    // axis and only their sum is fixed; every solution given reaches the pose.
    let robot = puma();
    for q in [[0.3, -0.5, 0.8, 0.2, 0.0, -0.4], [0.0; 6], [0.3, -0.5, 0.8, 0.2, 1e-9, -0.4]] {
        let target = tool_pose(&robot, &q);
        let solutions = solve(&robot, &target, &q).unwrap();
        check(&robot, &target, &q, &solutions, None);
        assert!(!solutions.is_empty(), "none at {q:?}");
    }
    // A UR5 with its wrist's joint 4 at 0 (joints 3 and 5 parallel).
    let robot = ur5();
    let q = [0.3, -0.5, 0.8, 0.2, 0.0, -0.4];
    let target = tool_pose(&robot, &q);
    check(&robot, &target, &q, &solve(&robot, &target, &q).unwrap(), None);
}

#[test]
fn a_quill_outside_its_limits_leaves_no_solution() {
    let seed: Robot<CAP> = robots::seed_scara();
    let robot = with_limits(&seed, &[[-PI, PI], [-PI, PI], [0.0, 0.3]]);
    let inside = tool_pose(&robot, &[0.3, 0.4, 0.2]);
    assert_eq!(solve(&robot, &inside, &[0.0; 3]).unwrap().len(), 2);
    let outside = tool_pose(&robot, &[0.3, 0.4, 0.35]);
    assert!(solve(&robot, &outside, &[0.0; 3]).unwrap().is_empty());
}

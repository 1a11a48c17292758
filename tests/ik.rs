//! Inverse kinematics: every q returned is checked by forward kinematics
//! (the allocating call, a second way to the pose) against the target and
//! against the joint limits, reachable or not; the success a report claims
//! must be the success that check finds.

use crate::common;

use common::*;
use rand::Rng;
use scara_core::nalgebra::{try_convert, Isometry3, Matrix4, Translation3};
use scara_core::{
    forward_kinematics, inverse_kinematics_into, robots, Error, Frame, IkOptions, IkReport, JointType, Quantity, Robot,
    Workspace,
};

/// The Puma 560's limits as the Robotics Toolbox gives them (deg).
fn puma() -> Robot<8> {
    const DEG: [[f64; 2]; 6] =
        [[-160.0, 160.0], [-110.0, 110.0], [-135.0, 135.0], [-266.0, 266.0], [-100.0, 100.0], [-266.0, 266.0]];
    limited(&robots::puma560(), |i, _| Some(DEG[i].map(f64::to_radians)))
}

/// The tool's world pose at q, by forward kinematics.
fn tool_pose<const N: usize>(robot: &Robot<N>, q: &[f64]) -> Matrix4<f64> {
    forward_kinematics(robot, q).unwrap().tool
}

fn rigid(m: Matrix4<f64>) -> Isometry3<f64> {
    try_convert(m).expect("a rigid transform")
}

/// Position error (m) and rotation angle (rad) between two poses, as a
/// user would measure them: ‖Δp‖ and the angle of Rₐᵀ R_b from its quaternion.
fn distance(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
    let (a, b) = (rigid(*a), rigid(*b));
    ((a.translation.vector - b.translation.vector).norm(), a.rotation.angle_to(&b.rotation))
}

fn within_limits<const N: usize>(robot: &Robot<N>, q: &[f64]) -> bool {
    robot.joints().iter().zip(q).all(|(j, &x)| j.limits.position.is_none_or(|[lo, hi]| (lo..=hi).contains(&x)))
}

/// A uniformly random q within the limits (±π for a joint without them).
fn random_q<const N: usize>(robot: &Robot<N>, rng: &mut rand::rngs::StdRng) -> Vec<f64> {
    let range = |j: &scara_core::Joint| j.limits.position.unwrap_or([-3.0, 3.0]);
    robot.joints().iter().map(range).map(|[lo, hi]| uniform(rng, lo, hi)).collect()
}

/// The middle of the limits, where TRAC-IK's figures seed.
fn middle<const N: usize>(robot: &Robot<N>) -> Vec<f64> {
    robot.joints().iter().map(|j| j.limits.position.map_or(0.0, |[lo, hi]| 0.5 * (lo + hi))).collect()
}

/// Solves, then checks the report against forward kinematics of the q returned.
fn solve<const N: usize>(
    robot: &Robot<N>,
    target: &Matrix4<f64>,
    seed: &[f64],
    options: &IkOptions,
) -> (Vec<f64>, IkReport) {
    let mut q = vec![0.0; robot.dof()];
    let report = inverse_kinematics_into(
        robot,
        &mut Workspace::new(),
        Frame::Tool,
        &rigid(*target),
        seed,
        options,
        || false,
        &mut q,
    )
    .unwrap();
    assert!(within_limits(robot, &q), "q {q:?} outside the limits");
    let reached = tool_pose(robot, &q);
    if options.mask == [true; 6] {
        let (position, rotation) = distance(&reached, target);
        assert!((position - report.position_error).abs() <= 1e-12, "{report:?}: position error {position:e}");
        assert!((rotation - report.rotation_error).abs() <= 1e-9, "{report:?}: rotation error {rotation:e}");
        let met = position <= options.position_tolerance && rotation <= options.rotation_tolerance;
        assert_eq!(report.success, met, "{report:?}: reached at {position:e} m, {rotation:e} rad");
    }
    (q, report)
}

/// Solves `count` targets, each the tool's pose at a random q within the limits,
/// seeded at the middle of the limits; returns how many succeeded.
fn solve_reachable<const N: usize>(robot: &Robot<N>, count: usize, rng: &mut rand::rngs::StdRng) -> usize {
    let seed = middle(robot);
    let reports: Vec<IkReport> = (0..count)
        .map(|_| solve(robot, &tool_pose(robot, &random_q(robot, rng)), &seed, &IkOptions::default()).1)
        .collect();
    let mean = |f: fn(&IkReport) -> usize| reports.iter().map(f).sum::<usize>() as f64 / count as f64;
    println!("{:.1} steps and {:.2} restarts a solve", mean(|r| r.iterations), mean(|r| r.restarts));
    reports.iter().filter(|r| r.success).count()
}

#[test]
fn reachable_poses_of_the_puma_are_solved_within_the_tolerances_and_the_limits() {
    let solved = solve_reachable(&puma(), 500, &mut rng(21));
    println!("Puma 560: {solved} of 500 solved");
    assert!(solved >= 495, "{solved} of 500 solved");
}

#[test]
fn reachable_poses_of_random_arms_and_trees_are_solved() {
    let mut rng = rng(22);
    let (mut solved, mut total) = (0, 0);
    for k in 0..12 {
        let robot = random_robot(&mut rng, k);
        let robot = limited(&robot, |_, kind| match kind {
            JointType::Revolute => Some([-2.5, 2.5]),
            JointType::Prismatic => Some([-0.4, 0.4]),
        });
        solved += solve_reachable(&robot, 40, &mut rng);
        total += 40;
    }
    println!("random arms and trees: {solved} of {total} solved");
    assert!(solved * 100 >= total * 97, "{solved} of {total} solved");
}

#[test]
fn an_unreachable_pose_fails_with_the_nearest_q_found_within_the_limits() {
    let robot = puma();
    let target = Translation3::new(5.0, 0.0, 0.0).to_homogeneous();
    let options = IkOptions { restarts: 5, ..IkOptions::default() };
    let (q, report) = solve(&robot, &target, &middle(&robot), &options);
    assert!(!report.success && report.restarts == 5, "{report:?}");
    // The arm reaches about 0.9 m: the nearest it gets is ≥ 4 m away, ≤ 5 m.
    assert!((4.0..5.0).contains(&report.position_error), "{report:?} at {q:?}");
}

#[test]
fn a_target_only_past_the_limits_is_not_reached_by_leaving_them() {
    // Joint 2 (the elbow) held to a narrow range: poses of elbows outside it are refused.
    let robot = limited(&robots::puma560::<8>(), |i, _| Some(if i == 2 { [0.0, 0.1] } else { [-3.0, 3.0] }));
    let mut rng = rng(23);
    for _ in 0..20 {
        let mut q = random_q(&robot, &mut rng);
        q[2] = uniform(&mut rng, 1.0, 2.0);
        let (_, report) =
            solve(&robot, &tool_pose(&robot, &q), &middle(&robot), &IkOptions { restarts: 3, ..IkOptions::default() });
        // solve() has checked the limits and the report's honesty; a success is a second elbow within them.
        assert!(report.iterations > 0);
    }
}

#[test]
fn continuous_joints_are_returned_within_half_a_turn_of_the_seed() {
    let robot: Robot<8> = robots::puma560();
    let mut rng = rng(24);
    for _ in 0..50 {
        let target = tool_pose(&robot, &random_q(&robot, &mut rng));
        let seed: Vec<f64> = (0..6).map(|_| uniform(&mut rng, -20.0, 20.0)).collect();
        let (q, report) = solve(&robot, &target, &seed, &IkOptions::default());
        assert!(report.success, "{report:?}");
        for (x, s) in q.iter().zip(&seed) {
            assert!((x - s).abs() <= std::f64::consts::PI + 1e-12, "{q:?} from {seed:?}");
        }
    }
}

#[test]
fn masks_leave_out_the_components_asked() {
    // The seed SCARA (RRP) cannot tilt its tool: a tilted target is reachable in position alone.
    let robot = limited(&robots::seed_scara::<8>(), |_, kind| match kind {
        JointType::Revolute => Some([-2.5, 2.5]),
        JointType::Prismatic => Some([0.0, 0.3]),
    });
    let mut rng = rng(25);
    for _ in 0..50 {
        let q_true = random_q(&robot, &mut rng);
        let upright = tool_pose(&robot, &q_true);
        let tilt = Isometry3::rotation(vector(&mut rng, 1.0)).to_homogeneous();
        let tilted = upright * tilt;
        let seed = middle(&robot);
        let full = solve(&robot, &tilted, &seed, &IkOptions::default()).1;
        assert!(!full.success && full.rotation_error > 1e-3, "{full:?}");
        let (q, position) = solve(&robot, &tilted, &seed, &IkOptions::position_only());
        let reached = tool_pose(&robot, &q);
        let gap = (reached.fixed_view::<3, 1>(0, 3) - tilted.fixed_view::<3, 1>(0, 3)).norm();
        assert!(position.success && gap <= 1e-6 && position.rotation_error == 0.0, "{position:?}: {gap:e}");
        // x, y, z and the rotation about z: the SCARA's four task coordinates, of the upright pose.
        let options = IkOptions { mask: [true, true, true, false, false, true], ..IkOptions::default() };
        let (q, four) = solve(&robot, &upright, &seed, &options);
        let (gap, angle) = distance(&tool_pose(&robot, &q), &upright);
        assert!(four.success && gap <= 1e-6 && angle <= 1e-6, "{four:?}: {gap:e} m, {angle:e} rad");
    }
}

#[test]
fn the_stop_callback_ends_a_solve_and_returns_its_nearest_q() {
    let robot = puma();
    let target = Translation3::new(5.0, 0.0, 0.0).to_homogeneous();
    let mut asked = 0;
    let mut q = [0.0; 6];
    let stop = || {
        asked += 1;
        asked > 3
    };
    let report = inverse_kinematics_into(
        &robot,
        &mut Workspace::new(),
        Frame::Tool,
        &rigid(target),
        &middle(&robot),
        &IkOptions::default(),
        stop,
        &mut q,
    )
    .unwrap();
    assert_eq!((report.iterations, report.restarts, report.success), (3, 0, false), "{report:?}");
    assert!(within_limits(&robot, &q) && report.position_error < 5.0);
}

#[test]
fn bad_arguments_are_errors_naming_the_quantity() {
    let robot = puma();
    let mut ws = Workspace::new();
    let target = rigid(tool_pose(&robot, &[0.0; 6]));
    let mut q = [0.0; 6];
    let mut call = |frame: Frame, target: &Isometry3<f64>, seed: &[f64], options: IkOptions, q: &mut [f64]| {
        inverse_kinematics_into(&robot, &mut ws, frame, target, seed, &options, || false, q).unwrap_err()
    };
    let default = IkOptions::default();
    let mut nan = target;
    nan.translation.x = f64::NAN;
    assert_eq!(
        call(Frame::Tool, &nan, &[0.0; 6], default, &mut q),
        Error::NonFinite { joint: None, quantity: Quantity::Target }
    );
    let e = call(Frame::Tool, &target, &[0.0, 0.0, f64::INFINITY, 0.0, 0.0, 0.0], default, &mut q);
    assert_eq!(e, Error::NonFinite { joint: Some(2), quantity: Quantity::Position });
    assert!(matches!(call(Frame::Tool, &target, &[0.0; 5], default, &mut q), Error::DimensionMismatch { .. }));
    assert!(matches!(call(Frame::Tool, &target, &[0.0; 6], default, &mut q[..5]), Error::DimensionMismatch { .. }));
    for value in [0.0, -1e-6] {
        let options = IkOptions { rotation_tolerance: value, ..default };
        let e = call(Frame::Tool, &target, &[0.0; 6], options, &mut q);
        assert_eq!(e, Error::NotPositive { quantity: Quantity::Tolerance, value });
    }
    let options = IkOptions { position_tolerance: f64::NAN, ..default };
    let e = call(Frame::Tool, &target, &[0.0; 6], options, &mut q);
    assert_eq!(e, Error::NonFinite { joint: None, quantity: Quantity::Tolerance });
    assert!(matches!(call(Frame::Link(6), &target, &[0.0; 6], default, &mut q), Error::NoSuchFrame { index: 6, .. }));
}

#[test]
fn a_random_restart_sequence_repeats_with_its_seed() {
    let robot = puma();
    let mut rng = rng(26);
    let target = tool_pose(&robot, &random_q(&robot, &mut rng));
    let seed: Vec<f64> = middle(&robot).iter().map(|x| x + rng.random_range(-0.1..0.1)).collect();
    let options = IkOptions { iterations: 3, restarts: 20, random_seed: 7, ..IkOptions::default() };
    assert_eq!(solve(&robot, &target, &seed, &options), solve(&robot, &target, &seed, &options));
}

#[test]
fn a_seed_whose_pose_overflows_is_a_failure_within_the_limits_not_an_error() {
    // A prismatic joint without limits seeded at 1e300 m: no pose is finite from there.
    let robot = limited(&robots::seed_scara::<8>(), |_, kind| match kind {
        JointType::Revolute => Some([-2.5, 2.5]),
        JointType::Prismatic => None,
    });
    let target = rigid(tool_pose(&robot, &[0.1, 0.2, 0.1]));
    let seed = [3.0, 0.2, 1e300];
    let mut q = [7.0; 3];
    let report = inverse_kinematics_into(
        &robot,
        &mut Workspace::new(),
        Frame::Tool,
        &target,
        &seed,
        &IkOptions { restarts: 3, ..IkOptions::default() },
        || false,
        &mut q,
    )
    .unwrap();
    assert!(!report.success, "{report:?}");
    assert_eq!(q, [2.5, 0.2, 1e300], "the seed within the limits");
}

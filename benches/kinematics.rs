//! Inverse kinematics, as TRAC-IK's published figures measure it: full
//! poses of random configurations within the joint limits, seeded at the
//! middle of the limits, to 1e-6 m and rad (TRAC-IK's are to 1e-5). Its
//! figures on 6- and 7-axis arms are 0.26–0.43 ms a solve; the goal is to be
//! faster. Each iteration below is one solve, cycling through 256 targets.
//! Beside them, analytic inverse kinematics: all solutions of one pose per
//! iteration (the goal for the UR10 and the Puma 560 is 5 µs).
//! Run with `cargo bench -p scara-benches --bench kinematics`.

use criterion::{criterion_group, criterion_main, Criterion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::nalgebra::{try_convert, Isometry3, Matrix3, Vector3};
use scara_core::{
    analytic_ik_into, frame_pose_into, inverse_kinematics_into, robots, AnalyticIk, Frame, IkOptions, Joint, JointType,
    Limits, Link, Robot, Workspace, MAX_ANALYTIC_SOLUTIONS,
};

/// `robot` with joint i's position limits `limits[i]`.
fn limited<const N: usize>(robot: &Robot<N>, limits: &[[f64; 2]]) -> Robot<N> {
    let joints: Vec<_> = robot
        .joints()
        .iter()
        .zip(limits)
        .map(|(j, &position)| j.with_limits(Limits { position: Some(position), ..j.limits }))
        .collect();
    Robot::chain(&joints).unwrap().with_tool(robot.tool()).unwrap()
}

/// The Puma 560 within the Robotics Toolbox's limits.
fn puma560() -> Robot<6> {
    let deg = [[-160.0, 160.0], [-110.0, 110.0], [-135.0, 135.0], [-266.0, 266.0], [-100.0, 100.0], [-266.0, 266.0]];
    limited(&robots::puma560(), &deg.map(|l: [f64; 2]| l.map(f64::to_radians)))
}

/// A Universal Robots arm by its standard DH table (d, a, α, mass per
/// joint: the maker's figures), within the limits of example-robot-data's
/// URDFs (±2π, the elbow ±π).
fn universal(rows: [(f64, f64, f64, f64); 6]) -> Robot<6> {
    use core::f64::consts::{PI, TAU};
    let joints: Vec<_> = rows
        .iter()
        .map(|&(d, a, alpha, mass)| {
            let link = Link::new(mass, Vector3::zeros(), Matrix3::from_diagonal_element(0.01 * mass));
            Joint::dh(JointType::Revolute, 0.0, d, a, alpha).with_link(link)
        })
        .collect();
    let limits = [[-TAU, TAU], [-TAU, TAU], [-PI, PI], [-TAU, TAU], [-TAU, TAU], [-TAU, TAU]];
    limited(&Robot::chain(&joints).unwrap(), &limits)
}

fn ur5() -> Robot<6> {
    use core::f64::consts::FRAC_PI_2;
    universal([
        (0.089159, 0.0, FRAC_PI_2, 3.7),
        (0.0, -0.425, 0.0, 8.393),
        (0.0, -0.39225, 0.0, 2.275),
        (0.10915, 0.0, FRAC_PI_2, 1.219),
        (0.09465, 0.0, -FRAC_PI_2, 1.219),
        (0.0823, 0.0, 0.0, 0.1879),
    ])
}

fn ur10() -> Robot<6> {
    use core::f64::consts::FRAC_PI_2;
    universal([
        (0.1273, 0.0, FRAC_PI_2, 7.1),
        (0.0, -0.612, 0.0, 12.7),
        (0.0, -0.5723, 0.0, 4.27),
        (0.163941, 0.0, FRAC_PI_2, 2.0),
        (0.1157, 0.0, -FRAC_PI_2, 2.0),
        (0.0922, 0.0, 0.0, 0.365),
    ])
}

/// 256 tool poses at random q within the limits, and the middle of the limits.
fn targets(robot: &Robot<6>) -> (Vec<Isometry3<f64>>, Vec<f64>) {
    let mut rng = StdRng::seed_from_u64(21);
    let mut ws = Workspace::new();
    let limits: Vec<[f64; 2]> = robot.joints().iter().map(|j| j.limits.position.unwrap()).collect();
    let targets = (0..256)
        .map(|_| {
            let q: Vec<f64> = limits.iter().map(|&[lo, hi]| rng.random_range(lo..hi)).collect();
            try_convert(frame_pose_into(robot, &mut ws, &q, Frame::Tool).unwrap()).unwrap()
        })
        .collect();
    (targets, limits.iter().map(|[lo, hi]| 0.5 * (lo + hi)).collect())
}

fn ik_on(c: &mut Criterion, name: &str, robot: &Robot<6>) {
    let mut ws = Workspace::new();
    let (targets, seed) = targets(robot);
    let options = IkOptions::default();
    let mut q = [0.0; 6];
    let mut k = 0;
    c.bench_function(&format!("ik/{name}_full_pose"), |b| {
        b.iter(|| {
            k = (k + 1) % targets.len();
            inverse_kinematics_into(robot, &mut ws, Frame::Tool, &targets[k], &seed, &options, || false, &mut q)
                .unwrap()
        })
    });
}

/// All solutions of one pose an iteration: by a solver made once for the
/// robot, as a path or a batch solves (`analytic_ik/<arm>`), and by
/// `analytic_ik_into`, which reads the arm's geometry at every call
/// (`analytic_ik/<arm>_one_call`).
fn analytic_ik_on(c: &mut Criterion, name: &str, robot: &Robot<6>) {
    let mut ws = Workspace::new();
    let (targets, reference) = targets(robot);
    let mut solutions = [[0.0; 6]; MAX_ANALYTIC_SOLUTIONS];
    let solver = AnalyticIk::new(robot, &mut ws, Frame::Tool).unwrap();
    let mut k = 0;
    c.bench_function(&format!("analytic_ik/{name}"), |b| {
        b.iter(|| {
            k = (k + 1) % targets.len();
            solver.solve_into(&mut ws, &targets[k], &reference, &mut solutions).unwrap()
        })
    });
    c.bench_function(&format!("analytic_ik/{name}_one_call"), |b| {
        b.iter(|| {
            k = (k + 1) % targets.len();
            analytic_ik_into(robot, &mut ws, Frame::Tool, &targets[k], &reference, &mut solutions).unwrap()
        })
    });
}

fn ik(c: &mut Criterion) {
    ik_on(c, "puma560", &puma560());
    ik_on(c, "ur5", &ur5());
    analytic_ik_on(c, "puma560", &puma560());
    analytic_ik_on(c, "ur5", &ur5());
    analytic_ik_on(c, "ur10", &ur10());
}

criterion_group!(benches, ik);
criterion_main!(benches);

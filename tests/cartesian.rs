//! Cartesian paths: the poses lie on the segments' lines and arcs, the
//! twist and its derivative are the poses' own (by central differences),
//! the limits hold, and the joint motion carries the frame along the path
//! (forward kinematics and J q̇, J q̈ + J̇ q̇ against the path); what cannot be
//! carried out is refused by segment and time.

use scara_core::cartesian::{
    cartesian_motion, CartesianLimits, CartesianPath, Profile, Segment, DEFAULT_MIN_MANIPULABILITY,
};
use scara_core::motion::Motion;
use scara_core::nalgebra::{try_convert, Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};
use scara_core::{
    frame_pose, jacobian, jacobian_dot, robots, Error, Frame, IkOptions, Limits, Quantity, Robot, State, Workspace,
};

const LIMITS: CartesianLimits =
    CartesianLimits { speed: 0.5, acceleration: 2.0, angular_speed: 1.0, angular_acceleration: 4.0 };

fn pose(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

fn tool<const N: usize>(robot: &Robot<N>, q: &[f64]) -> Isometry3<f64> {
    try_convert(frame_pose(robot, q, Frame::Tool).unwrap()).unwrap()
}

/// The twist that takes pose a to pose b in time h: (Δp, rotation vector of R_b R_aᵀ) / h.
fn difference(a: &Isometry3<f64>, b: &Isometry3<f64>, h: f64) -> Vector6<f64> {
    let v = (b.translation.vector - a.translation.vector) / h;
    let w = (b.rotation * a.rotation.inverse()).scaled_axis() / h;
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

fn puma() -> Robot<6> {
    let joints: Vec<_> = robots::puma560::<6>()
        .joints()
        .iter()
        .map(|j| j.with_limits(Limits { position: Some([-2.8, 2.8]), ..j.limits }))
        .collect();
    Robot::chain(&joints).unwrap()
}

#[test]
fn a_path_of_lines_and_arcs_has_the_twist_of_its_poses_within_its_limits() {
    let start = pose([0.5, 0.1, 0.2], [0.0, 0.0, 0.0]);
    let segments = [
        Segment::Line(pose([0.4, -0.2, 0.3], [0.3, -0.2, 0.5])),
        Segment::Arc { via: Vector3::new(0.2, -0.3, 0.35), to: pose([0.1, -0.1, 0.2], [0.3, -0.2, 1.5]) },
        Segment::Line(pose([0.1, -0.1, 0.2], [0.0, 0.0, 0.0])),
    ];
    for profile in [Profile::Trapezoidal, Profile::Quintic] {
        let path = CartesianPath::new(start, &segments, LIMITS, profile).unwrap();
        let duration = path.duration();
        assert!(duration > 1.0 && duration < 10.0, "{duration}");
        // Rest at each end; each waypoint passed at rest.
        for (t, at) in [(0.0, start), (duration, *path.waypoint(3))] {
            let s = path.sample(t);
            assert!(difference(&s.pose, &at, 1.0).norm() < 1e-12 && s.twist.norm() < 1e-12, "{t}: {s:?}");
        }
        let h = 1e-6;
        for k in 1..400 {
            let t = duration * k as f64 / 400.0;
            let (before, now, after) = (path.sample(t - h), path.sample(t), path.sample(t + h));
            if before.segment != after.segment {
                continue;
            }
            let twist = difference(&before.pose, &after.pose, 2.0 * h);
            assert!((twist - now.twist).norm() < 1e-6, "t = {t}: {twist} against {}", now.twist);
            let acceleration = (after.twist - before.twist) / (2.0 * h);
            assert!((acceleration - now.acceleration).norm() < 1e-4 * (1.0 + acceleration.norm()), "t = {t}");
            let (v, w) = (now.twist.fixed_rows::<3>(0), now.twist.fixed_rows::<3>(3));
            assert!(
                v.norm() <= LIMITS.speed * (1.0 + 1e-9) && w.norm() <= LIMITS.angular_speed * (1.0 + 1e-9),
                "t = {t}"
            );
            // Along the path: the acceleration's part along the velocity.
            if v.norm() > 1e-9 {
                let along = now.acceleration.fixed_rows::<3>(0).dot(&v) / v.norm();
                assert!(along.abs() <= LIMITS.acceleration * (1.0 + 1e-9), "t = {t}: {along}");
            }
        }
    }
}

#[test]
fn a_line_stays_on_its_line_and_an_arc_on_its_circle_through_the_via_point() {
    let (a, b, c) = (Vector3::new(0.3, 0.0, 0.1), Vector3::new(0.0, 0.3, 0.1), Vector3::new(-0.3, 0.0, 0.1));
    let at = |p: Vector3<f64>| Isometry3::from_parts(Translation3::from(p), UnitQuaternion::identity());
    let segments = [Segment::Arc { via: b, to: at(c) }, Segment::Line(at(a))];
    let path = CartesianPath::new(at(a), &segments, LIMITS, Profile::Trapezoidal).unwrap();
    let (mut nearest_via, mut on_arc) = (f64::INFINITY, 0);
    for k in 0..=1000 {
        let s = path.sample(path.duration() * k as f64 / 1000.0);
        let p = s.pose.translation.vector;
        if s.segment == 0 {
            // The circle through the three points: centre (0, 0, 0.1), radius 0.3.
            assert!(((p - Vector3::new(0.0, 0.0, 0.1)).norm() - 0.3).abs() < 1e-12 && (p.z - 0.1).abs() < 1e-12);
            nearest_via = nearest_via.min((p - b).norm());
            on_arc += 1;
        } else {
            let off_line = (p - c).cross(&(a - c)).norm() / (a - c).norm();
            assert!(off_line < 1e-12 && p.x >= c.x - 1e-12 && p.x <= a.x + 1e-12, "{p}");
        }
    }
    assert!(on_arc > 100 && nearest_via < 2e-3, "{on_arc} samples on the arc, via missed by {nearest_via}");
}

#[test]
fn the_trapezoid_cruises_at_the_speed_limit_and_the_quintic_stays_below() {
    let segments = [Segment::Line(pose([2.0, 0.0, 0.0], [0.0, 0.0, 0.0]))];
    let start = pose([0.0; 3], [0.0; 3]);
    let trapezoid = CartesianPath::new(start, &segments, LIMITS, Profile::Trapezoidal).unwrap();
    // 2 m at 0.5 m/s with 2 m/s² ramps: 0.25 s up, 3.75 s cruising, 0.25 s down.
    assert!((trapezoid.duration() - 4.25).abs() < 1e-12, "{}", trapezoid.duration());
    assert!((trapezoid.sample(2.0).twist.x - 0.5).abs() < 1e-12);
    let quintic = CartesianPath::new(start, &segments, LIMITS, Profile::Quintic).unwrap();
    // 15/8 · 2 m / 0.5 m/s = 7.5 s, its speed peaking at the limit mid-way.
    assert!((quintic.duration() - 7.5).abs() < 1e-12 && (quintic.sample(3.75).twist.x - 0.5).abs() < 1e-12);
}

#[test]
fn the_joint_motion_carries_the_tool_along_the_path() {
    let robot = puma();
    let q0 = [0.2, -0.6, 0.4, 0.3, 0.7, -0.2];
    let start = tool(&robot, &q0);
    let shift = |d: [f64; 3], turn: [f64; 3]| {
        Isometry3::from_parts(
            Translation3::new(d[0], d[1], d[2]),
            UnitQuaternion::from_euler_angles(turn[0], turn[1], turn[2]),
        ) * start
    };
    let via = start.translation.vector + Vector3::new(0.05, 0.08, 0.0);
    let segments = [
        Segment::Line(shift([0.0, 0.1, -0.05], [0.0, 0.2, 0.1])),
        Segment::Arc { via, to: shift([0.1, 0.0, 0.0], [0.1, 0.0, 0.0]) },
    ];
    let path = CartesianPath::new(start, &segments, LIMITS, Profile::Quintic).unwrap();
    let options = IkOptions::default();
    let motion = cartesian_motion(
        &robot,
        &mut Workspace::new(),
        Frame::Tool,
        &path,
        0.01,
        &q0,
        &options,
        DEFAULT_MIN_MANIPULABILITY,
    )
    .unwrap();
    let (mut q, mut qd, mut qdd) = ([0.0; 6], [0.0; 6], [0.0; 6]);
    let samples = (path.duration() / 0.01) as usize;
    // At the samples, and half-way between them where the quintic through them carries the motion.
    for k in 0..=2 * samples {
        let t = 0.005 * k as f64;
        let at_sample = k % 2 == 0;
        motion.sample(t, &mut q, &mut qd, &mut qdd);
        let wanted = path.sample(t);
        let reached = tool(&robot, &q);
        let (pose, twist, acceleration) = if at_sample { (1.5e-6, 1e-6, 1e-5) } else { (1e-5, 1e-3, 5e-2) };
        let gap = difference(&reached, &wanted.pose, 1.0).norm();
        assert!(gap < pose, "t = {t}: {gap:e}");
        let j = jacobian(&robot, &q, Frame::Tool).unwrap();
        let jqd = &j * Vector6::from_column_slice(&qd);
        assert!((&jqd - wanted.twist).norm() < twist, "t = {t}: J q̇ = {jqd}, the path's {}", wanted.twist);
        let j_dot = jacobian_dot(&robot, &State::new(&q, &qd), Frame::Tool).unwrap();
        let a = &j * Vector6::from_column_slice(&qdd) + j_dot * Vector6::from_column_slice(&qd);
        let gap = (&a - wanted.acceleration).norm();
        assert!(
            gap < acceleration * (1.0 + wanted.acceleration.norm()),
            "t = {t}: {a} against {}",
            wanted.acceleration
        );
    }
}

#[test]
fn what_cannot_be_carried_out_is_refused_by_segment_and_time() {
    let robot = puma();
    let mut ws = Workspace::new();
    let q0 = [0.2, -0.6, 0.4, 0.3, 0.7, -0.2];
    let start = tool(&robot, &q0);
    let run = |robot: &Robot<6>, ws: &mut Workspace<6>, start: Isometry3<f64>, segments: &[Segment], seed: &[f64]| {
        let path = CartesianPath::new(start, segments, LIMITS, Profile::Trapezoidal).unwrap();
        cartesian_motion(
            robot,
            ws,
            Frame::Tool,
            &path,
            0.01,
            seed,
            &IkOptions { restarts: 2, ..IkOptions::default() },
            1e-4,
        )
        .unwrap_err()
    };
    // Out of reach: 3 m away, in the second segment.
    let far = Translation3::new(3.0, 0.0, 0.0) * start;
    let e = run(
        &robot,
        &mut ws,
        start,
        &[Segment::Line(tool(&robot, &[0.3, -0.6, 0.4, 0.3, 0.7, -0.2])), Segment::Line(far)],
        &q0,
    );
    assert!(matches!(e, Error::PathUnreachable { segment: 1, time, .. } if time > 0.0), "{e}");
    assert!(e.to_string().contains("between waypoints 1 and 2"), "{e}");
    // The wrist's singularity (q₅ = 0) at the start.
    let wrist = [0.2, -0.6, 0.4, 0.3, 0.0, -0.2];
    let e = run(&robot, &mut ws, tool(&robot, &wrist), &[Segment::Line(start)], &wrist);
    assert!(matches!(e, Error::PathSingular { segment: 0, time: 0.0, .. }), "{e}");
    // Joint 0 held within ±0.3 rad; the path turns the arm to 0.8 rad.
    let joints: Vec<_> = robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| if i == 0 { j.with_limits(Limits { position: Some([-0.3, 0.3]), ..j.limits }) } else { *j })
        .collect();
    let narrow = Robot::<6>::chain(&joints).unwrap();
    let end = tool(&narrow, &[0.8, -0.6, 0.4, 0.3, 0.7, -0.2]);
    let e = run(&narrow, &mut ws, tool(&narrow, &q0), &[Segment::Line(end)], &q0);
    assert!(matches!(e, Error::PathJointLimit { joint: 0, segment: 0, time } if time > 0.0), "{e}");
    // An arc whose via point is on its chord; limits that are not positive.
    let at = |x: f64| pose([x, 0.0, 0.5], [0.0; 3]);
    let arc = [Segment::Arc { via: Vector3::new(0.3, 0.0, 0.5), to: at(0.4) }];
    let e = CartesianPath::new(at(0.2), &arc, LIMITS, Profile::Quintic).unwrap_err();
    assert_eq!(e, Error::DegenerateArc { segment: 0 });
    for value in [0.0, -1.0] {
        let limits = CartesianLimits { angular_speed: value, ..LIMITS };
        let e = CartesianPath::new(at(0.2), &arc, limits, Profile::Quintic).unwrap_err();
        assert_eq!(e, Error::NotPositive { quantity: Quantity::CartesianLimit, value });
    }
    let nan = CartesianLimits { speed: f64::NAN, ..LIMITS };
    assert!(matches!(CartesianPath::new(at(0.2), &[], nan, Profile::Quintic), Err(Error::NonFinite { .. })));
}

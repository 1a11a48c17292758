//! Cartesian motions in robot and motion files: the joint motion read from
//! waypoints carries the tool along the path the file describes, within its
//! limits; payload events land on the times the waypoints are reached; and
//! what cannot be carried out, or is written wrong, is refused at the
//! waypoint's line, naming it.

// LoadError carries its excerpt and help, as the library does (see its lib.rs).

use std::path::Path;

use scara_core::motion::Motion;
use scara_core::nalgebra::{DVector, Matrix4, Vector3};
use scara_core::{frame_pose, jacobian, Frame};
use scara_io::{load_motion_str, load_str, LoadedRobot, SourceFormat};

/// [`PICK_AND_PLACE`] sampled every 10 ms rather than every 1 ms, for the
/// tests of what a path is, not of how finely it is sampled.
fn coarse(motion: &str) -> String {
    motion.replacen("q0 = [0.5, 1.2, 0.3]\n", "q0 = [0.5, 1.2, 0.3]\ndt = 0.01\n", 1)
}

/// The seed's SCARA, as its example file describes it.
const SCARA: &str = include_str!("../../../examples/scara.toml");
const PUMA_FILE: &str = include_str!("../../../examples/puma560.toml");

/// A pick-and-place of the seed SCARA's tool, its rotation free (three
/// joints place a point): a line, an arc through a via point, a line back.
const PICK_AND_PLACE: &str = r#"
[motion]
kind = "cartesian"
position_only = true
speed = 0.5
acceleration = 2.0
q0 = [0.5, 1.2, 0.3]

[[motion.waypoints]]
xyz = [1.642425, -0.164792, -0.3]

[[motion.waypoints]]
xyz = [1.2, 0.5, -0.4]
pick = { mass = 2.0, com = [0.0, 0.0, 0.05] }

[[motion.waypoints]]
xyz = [0.8, 0.9, -0.4]
via = [1.1, 0.9, -0.4]

[[motion.waypoints]]
xyz = [1.2, 0.5, -0.3]
place = true
"#;

/// The Puma's robot file without its own motion.
fn puma() -> &'static str {
    PUMA_FILE.split("[motion]").next().unwrap()
}

fn toml(text: &str) -> scara_io::Result<Box<LoadedRobot>> {
    load_str(text, SourceFormat::Toml, Some(Path::new("arm.toml"))).map(Box::new)
}

/// The error of loading `text`, which must be refused (the robot it would be is too long to print).
fn refusal(text: &str) -> scara_io::LoadError {
    match toml(text) {
        Ok(_) => panic!("accepted: {}", &text[text.len().saturating_sub(600)..]),
        Err(e) => e,
    }
}

/// The robot file of `robot` with `motion` after it.
fn with_motion(robot: &str, motion: &str) -> scara_io::Result<Box<LoadedRobot>> {
    toml(&format!("{robot}\n{motion}"))
}

/// The 1-based line of the `nth` line (0-based) of `text` that starts with `start`.
fn line_in(text: &str, start: &str, nth: usize) -> usize {
    let found = text.lines().enumerate().filter(|(_, l)| l.trim_start().starts_with(start)).nth(nth);
    found.unwrap_or_else(|| panic!("no line {start}")).0 + 1
}

fn tool(robot: &LoadedRobot, q: &[f64]) -> Matrix4<f64> {
    frame_pose(&robot.robot, q, Frame::Tool).unwrap()
}

fn origin(pose: &Matrix4<f64>) -> Vector3<f64> {
    pose.fixed_view::<3, 1>(0, 3).into_owned()
}

/// The motion's q, q̇ at time t.
fn at(robot: &LoadedRobot, t: f64) -> (Vec<f64>, Vec<f64>) {
    let spec = &robot.motion.as_ref().expect("a motion").spec;
    let n = spec.dof();
    let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    spec.view().unwrap().sample(t, &mut q, &mut qd, &mut qdd);
    (q, qd)
}

#[test]
fn a_line_carries_the_tool_along_it_within_the_speed_limit() {
    // The pick-and-place's first segment, to another end, slower.
    let first = PICK_AND_PLACE.split("pick =").next().unwrap();
    let motion =
        first.replace("xyz = [1.2, 0.5, -0.4]", "xyz = [1.0, 0.6, -0.45]").replace("speed = 0.5", "speed = 0.4");
    let motion = motion.replace("acceleration = 2.0", "acceleration = 1.5").replace("kind =", "type =");
    let robot = with_motion(SCARA, &motion).unwrap();
    let spec = &robot.motion.as_ref().unwrap().spec;
    assert_eq!(spec.kind_name(), "samples");
    let (a, b) = (Vector3::new(1.642425, -0.164792, -0.3), Vector3::new(1.0, 0.6, -0.45));
    let end = spec.end_time().unwrap();
    // The trapezoid's duration: the ramps at 1.5 m/s² to 0.4 m/s, the rest cruising.
    let length: f64 = (b - a).norm();
    assert!((end - (length / 0.4 + 0.4 / 1.5)).abs() < 1e-9, "{end}");
    let (mut fastest, mut farthest): (f64, f64) = (0.0, 0.0);
    // At the samples (1 ms apart) and half-way between them.
    for k in 0..=(2.0 * end / 1e-3) as usize {
        let t = (k as f64 * 0.5e-3).min(end);
        let (q, qd) = at(&robot, t);
        let p = origin(&tool(&robot, &q));
        let off_line = (p - a).cross(&(b - a)).norm() / length;
        let along = (p - a).dot(&(b - a)) / length;
        farthest = farthest.max(off_line);
        assert!(along > -1e-9 && along < length + 1e-9, "t = {t}: {along} m along");
        let v = (jacobian(&robot.robot, &q, Frame::Tool).unwrap() * DVector::from_column_slice(&qd))
            .fixed_rows::<3>(0)
            .norm();
        fastest = fastest.max(v);
    }
    assert!(farthest < 1e-9, "the tool strays {farthest:e} m from the line");
    assert!(fastest <= 0.4 * (1.0 + 1e-6) && fastest > 0.4 * (1.0 - 1e-6), "peak speed {fastest}");
    // At the start and the end: the waypoints, at rest.
    for (t, p) in [(0.0, a), (end, b)] {
        let (q, qd) = at(&robot, t);
        assert!((origin(&tool(&robot, &q)) - p).norm() < 1e-9 && qd.iter().all(|v| v.abs() < 1e-9), "t = {t}");
    }
}

#[test]
fn a_full_pose_path_of_the_puma_reaches_its_waypoints_rotations_in_degrees() {
    // Waypoints in the file's degrees, the tool turned 20° about its x between them.
    let motion = r#"
[motion]
type = "cartesian"
speed = 0.3
acceleration = 1.0
angular_speed = 30
angular_acceleration = 90
profile = "quintic"
q0 = [11.5, -34.4, 22.9, 17.2, 40.1, -11.5]
dt = 0.005

[[motion.waypoints]]
xyz = [0.48, -0.05, 0.18]
rpy = [10, -28, 13]

[[motion.waypoints]]
xyz = [0.45, 0.05, 0.1]
rpy = [30, -28, 13]
"#;
    let robot = with_motion(puma(), motion).unwrap();
    let end = robot.motion.as_ref().unwrap().spec.end_time().unwrap();
    let deg = std::f64::consts::PI / 180.0;
    for (t, xyz, rpy) in
        [(0.0, [0.48, -0.05, 0.18], [10.0, -28.0, 13.0]), (end, [0.45, 0.05, 0.1], [30.0, -28.0, 13.0])]
    {
        let (q, _) = at(&robot, t);
        let pose = tool(&robot, &q);
        let wanted = scara_core::nalgebra::Rotation3::from_euler_angles(rpy[0] * deg, rpy[1] * deg, rpy[2] * deg);
        let rotation = pose.fixed_view::<3, 3>(0, 0).into_owned();
        assert!((origin(&pose) - Vector3::from(xyz)).norm() < 1e-9, "t = {t}: {}", origin(&pose));
        assert!((rotation - wanted.matrix()).norm() < 1e-9, "t = {t}");
    }
    // 20° at 30°/s with a quintic: at least 15/8 · 20/30 s.
    assert!(end >= 1.875 * 20.0 / 30.0 - 1e-9, "{end}");
}

#[test]
fn a_pick_and_place_carries_its_load_from_the_pick_to_the_place() {
    let robot = with_motion(SCARA, PICK_AND_PLACE).unwrap();
    let spec = &robot.motion.as_ref().unwrap().spec;
    let [event] = spec.payloads() else { panic!("one load: {:?}", spec.payloads()) };
    assert_eq!((event.payload.mass, event.payload.com), (2.0, Vector3::new(0.0, 0.0, 0.05)));
    // Picked up when the tool reaches waypoint 2, put down when it is back at waypoint 4.
    let reach = |t: f64| origin(&tool(&robot, &at(&robot, t).0));
    let (picked, placed) =
        (reach(event.from) - Vector3::new(1.2, 0.5, -0.4), reach(event.to) - Vector3::new(1.2, 0.5, -0.3));
    // Between two samples 1 ms apart, where the acceleration of the path changes sign.
    assert!(picked.norm() < 1e-7 && placed.norm() < 1e-9, "{picked}, {placed}");
    assert!((event.to - spec.end_time().unwrap()).abs() < 1e-9 && event.from > 0.5 && event.from < event.to);
    // A robot file written from it keeps the joint motion and the load's times.
    let written = toml(&scara_io::to_toml(&robot, "a test")).unwrap();
    assert_eq!(written.motion.as_ref().map(|m| &m.spec), Some(spec));
    // The robot with it: the load on the tool.
    let holder = event.holder(&robot.robot).unwrap();
    assert_eq!(holder.payload().mass, robot.robot.payload().mass + 2.0);
}

#[test]
fn a_motion_file_holds_the_same_cartesian_motion() {
    let robot = toml(SCARA).unwrap();
    let text = coarse(PICK_AND_PLACE).replace("[motion]\n", "").replace("motion.waypoints", "waypoints");
    let motion = load_motion_str(&text, false, &robot, None).unwrap();
    let in_robot = with_motion(SCARA, &coarse(PICK_AND_PLACE)).unwrap();
    assert_eq!(Some(&motion.spec), in_robot.motion.as_ref().map(|m| &m.spec));
    // Its errors point into the motion file.
    let far = text.replacen("xyz = [1.2, 0.5, -0.4]", "xyz = [2.5, 0.5, -0.4]", 1);
    let e = load_motion_str(&far, false, &robot, None).unwrap_err();
    assert_eq!(e.line, Some(line_in(&far, "xyz", 1)), "{e}");
    assert!(e.message.starts_with("motion waypoint 2: at t = "), "{e}");
}

#[test]
fn joint_motions_carry_loads_between_times() {
    let motion = r#"
[motion]
type = "quintic"
times = [0, 1, 2]
q = [[0, 1, 0.2], [0.5, 1.2, 0.3], [1, 1, 0.2]]

[[motion.payload]]
from = 0.5
to = 1.5
mass = 1.5
inertia = { sphere = { radius = 0.05 } }

[[motion.payload]]
from = 1.5
mass = 0.5
"#;
    let robot = with_motion(SCARA, motion).unwrap();
    let events = robot.motion.as_ref().unwrap().spec.payloads();
    assert_eq!(events.len(), 2);
    assert_eq!((events[0].from, events[0].to, events[0].payload.mass), (0.5, 1.5, 1.5));
    assert_eq!((events[1].from, events[1].to), (1.5, f64::INFINITY));
    // 2/5 m r² about each axis for a sphere.
    assert!((events[0].payload.inertia[(0, 0)] - 0.4 * 1.5 * 0.0025).abs() < 1e-15);
    let out_of_order = motion.replace("from = 1.5\nmass", "from = 1.4\nmass");
    let e = refusal(&format!("{SCARA}\n{out_of_order}"));
    assert!(e.message.starts_with("motion payload 2: its times are out of order"), "{e}");
    assert_eq!(e.line, Some(line_in(&format!("{SCARA}\n{out_of_order}"), "[[motion.payload]]", 1)), "{e}");
    let negative = motion.replace("mass = 1.5", "mass = -1.5");
    let e = refusal(&format!("{SCARA}\n{negative}"));
    assert!(e.message.starts_with("motion payload 1:") && e.message.contains("mass"), "{e}");
}

/// Each fault of a waypoint: the edit of [`PICK_AND_PLACE`], the start of
/// the line it points at (and which of the lines so starting), and what the message says.
#[test]
fn faults_are_refused_at_the_waypoints_line() {
    let cases: [(&str, &str, &str, usize, &str); 15] = [
        // Out of the arm's 2 m reach.
        ("xyz = [0.8, 0.9, -0.4]", "xyz = [2.8, 0.9, -0.4]", "xyz", 2, "motion waypoint 3: at t = "),
        ("xyz = [1.2, 0.5, -0.4]", "xyz = [1.2, 0.5, -0.4]\nrpy = [0, 0]", "rpy", 0, "motion waypoint 2: a rotation is given"),
        // The whole pose: three joints cannot hold the tool's rotation along a line.
        // (the first waypoint, written to six digits, is off the seed's pose by 1.5e-7 m).
        ("position_only = true", "angular_speed = 1\nangular_acceleration = 1", "xyz", 0, "motion waypoint 1: at t = 0 s, the pose is out of reach"),
        ("xyz = [0.8, 0.9, -0.4]", "xyz = [nan, 0.9, -0.4]", "xyz", 2, "motion waypoint 3: xyz holds NaN"),
        ("via = [1.1, 0.9, -0.4]", "via = [1.0, 0.7, -0.4]", "via", 0, "motion waypoint 3: its via point lies on the line"),
        ("via = [1.1, 0.9, -0.4]", "vias = [1.1, 0.9, -0.4]", "vias", 0, "unknown key `vias`"),
        ("place = true", "place = true\npick = { mass = 1.0 }\n\n[[motion.waypoints]]\nxyz = [1.2, 0.5, -0.2]\nplace = true\nplace = true", "place", 2, "duplicate key"),
        ("place = true", "pick = { mass = 1.0 }", "pick", 1, "motion waypoint 4: it picks a load while the one of waypoint 2 is still held"),
        ("pick = { mass = 2.0, com = [0.0, 0.0, 0.05] }", "place = true", "place", 0, "motion waypoint 2: place = true, but no load is held"),
        ("pick = { mass = 2.0, com = [0.0, 0.0, 0.05] }", "pick = { mass = 2.0, com = [0.0, 0.05] }", "pick", 0, "motion waypoint 2 pick: com has 2 numbers"),
        ("via = [1.1, 0.9, -0.4]", "via = [1.1, 0.9, -0.4, 0]", "via", 0, "motion waypoint 3: via has 4 numbers, expected 3"),
        ("xyz = [1.2, 0.5, -0.3]", "xyz = [2.2, 0.5, -0.3]", "xyz", 3, "motion waypoint 4: at t = "),
        // A path that goes nowhere, and one too far to time.
        ("xyz = [1.2, 0.5, -0.4]\npick = { mass = 2.0, com = [0.0, 0.0, 0.05] }\n\n[[motion.waypoints]]\nxyz = [0.8, 0.9, -0.4]\nvia = [1.1, 0.9, -0.4]\n\n[[motion.waypoints]]\nxyz = [1.2, 0.5, -0.3]\nplace = true", "xyz = [1.642425, -0.164792, -0.3]", "xyz", 1, "every waypoint is at the first one's pose"),
        ("xyz = [1.2, 0.5, -0.3]", "xyz = [1e308, 0.5, -0.3]", "speed", 0, "the path makes inf joint samples"),
        // 5 s of path at 0.1 µs: refused before any of the work.
        ("q0 = [0.5, 1.2, 0.3]", "q0 = [0.5, 1.2, 0.3]\ndt = 1e-7", "dt", 0, "more than the 1000000 a cartesian motion may make"),
    ];
    for (from, to, start, nth, says) in cases {
        assert!(PICK_AND_PLACE.contains(from), "{from}");
        // The faults of the sampling itself are found at the table's keys, without a `dt` given.
        let text = PICK_AND_PLACE.replacen(from, to, 1);
        let text = if to.contains("dt =") || says.contains("samples") { text } else { coarse(&text) };
        let e = refusal(&format!("{SCARA}\n{text}"));
        assert!(e.message.contains(says), "{to}: {e}");
        assert_eq!(e.line, Some(line_in(&format!("{SCARA}\n{text}"), start, nth)), "{to}: {e}");
    }
}

#[test]
fn the_motion_tables_keys_are_checked() {
    let refused = |from: &str, to: &str| {
        let text = coarse(&PICK_AND_PLACE.replacen(from, to, 1));
        refusal(&format!("{SCARA}\n{text}"))
    };
    // Each edit of the table, and what its refusal says.
    let cases = [
        ("speed = 0.5\n", "", "needs `speed`"),
        ("speed = 0.5", "speed = -0.5", "motion speed is -0.5"),
        ("position_only = true\n", "position_only = false\nangular_speed = 1.0\n", "needs `angular_acceleration`"),
        ("q0 = [0.5, 1.2, 0.3]", "q0 = [0.5, 1.2]", "motion q0 has 2 numbers, expected 3"),
        ("q0 = [0.5, 1.2, 0.3]", "q0 = [0.5, 1.2, 0.3]\nframe = \"gripper\"", "no frame named \"gripper\""),
        (
            "q0 = [0.5, 1.2, 0.3]",
            "q0 = [0.5, 1.2, 0.3]\ntimes = [0, 1]",
            "key `times` does not belong to a motion of type = \"cartesian\"",
        ),
        ("q0 = [0.5, 1.2, 0.3]", "q0 = [0.5, 1.2, 0.3]\nprofile = \"cubic\"", "unknown value \"cubic\""),
        ("kind = \"cartesian\"", "kind = \"cartesian\"\ntype = \"cartesian\"", "duplicate"),
    ];
    for (from, to, says) in cases {
        let e = refused(from, to);
        assert!(e.message.contains(says), "{to}: {e}");
    }
    let e = refused("speed = 0.5", "speed = -0.5");
    assert_eq!(e.line, Some(line_in(&format!("{SCARA}\n{PICK_AND_PLACE}"), "speed", 0)), "{e}");
    let one = PICK_AND_PLACE.split("\n[[motion.waypoints]]\nxyz = [1.2, 0.5, -0.4]").next().unwrap();
    let e = refusal(&format!("{SCARA}\n{one}"));
    assert!(e.message.contains("1 waypoint(s), expected at least 2"), "{e}");
    // Without q0 the path's first pose is solved from [state]'s q (the arm stretched out).
    let robot = with_motion(SCARA, &PICK_AND_PLACE.replacen("q0 = [0.5, 1.2, 0.3]\n", "", 1)).unwrap();
    let (q, _) = at(&robot, 0.0);
    assert!((origin(&tool(&robot, &q)) - Vector3::new(1.642425, -0.164792, -0.3)).norm() < 1e-9);
}

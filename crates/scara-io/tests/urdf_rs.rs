//! Robots given as `urdf_rs` values (the `urdf-rs` feature) are the robots
//! of the URDF text they stand for: every URDF of example-robot-data that
//! urdf-rs reads loads both ways into the same joints, names, frames,
//! warnings and torques, bit for bit; and hostile values built in code fail
//! with the error the equivalent XML gives, without its line.
//!
//! The models come from the folder `SCARA_ROBOT_DATA` names (`scripts/test`
//! points it at the virtual environment's example-robot-data). Without it the
//! comparison is skipped, and under `CI=true` it fails.

// LoadError carries its excerpt and help, as the library does (see its lib.rs).
#![allow(clippy::result_large_err)]

use std::path::{Path, PathBuf};

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_io::{from_urdf_rs, load_str_with, LoadError, LoadOptions, LoadedRobot, SourceFormat};
use urdf_rs::{Inertial, Joint, JointLimit, JointType, Link, LinkName, Mass, Pose, Robot, Vec3};

/// Runs a test on a large stack: robots of 128 joints are large values.
fn on_a_large_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new().stack_size(64 << 20).spawn(f).expect("a thread").join().expect("no panic");
}

fn file(text: &str) -> Result<LoadedRobot, LoadError> {
    load_str_with(text, SourceFormat::Urdf, None, &LoadOptions::default())
}

fn value(robot: &Robot) -> Result<LoadedRobot, LoadError> {
    from_urdf_rs(robot, &LoadOptions::default())
}

/// A message of the file loader without what only a text has: the line of
/// another element (`: on line 3 and here`, ` (line 3)`), and a warning's
/// location (`line 3, column 5: `).
fn without_lines(message: &str) -> String {
    let mut out = message.to_string();
    for (open, close) in [(": on line ", " and here"), (" (line ", ")")] {
        while let Some(start) = out.find(open) {
            let digits = &out[start + open.len()..];
            let n = digits.bytes().take_while(u8::is_ascii_digit).count();
            if n == 0 || !digits[n..].starts_with(close) {
                break;
            }
            out.replace_range(start..start + open.len() + n + close.len(), "");
        }
    }
    if let Some(rest) = out.strip_prefix("line ") {
        if let Some((_, after)) = rest.split_once(": ") {
            out = after.to_string();
        }
    }
    out
}

/// The error of a value is the error of its text, without a line.
fn same_error(from_file: &LoadError, from_value: &LoadError, case: &str) {
    let seen = |e: &LoadError| (e.kind, e.joint.clone(), e.quantity.clone(), e.help.clone());
    assert_eq!(seen(from_value), seen(from_file), "{case}: {from_value} against the file's {from_file}");
    assert_eq!(from_value.message, without_lines(&from_file.message), "{case}");
    assert_eq!((from_value.line, from_value.column, &from_value.span), (None, None, &None), "{case}");
    assert!(from_file.line.is_some(), "{case}: the file's error has its line: {from_file}");
}

/// Positions, velocities and accelerations in ±2.
fn random_state(rng: &mut StdRng, dof: usize) -> [Vec<f64>; 3] {
    std::array::from_fn(|_| (0..dof).map(|_| rng.random_range(-2.0..2.0)).collect())
}

/// The torques of both robots at a few random states, bit for bit.
fn same_torques(a: &LoadedRobot, b: &LoadedRobot, case: &str) {
    let mut rng = StdRng::seed_from_u64(20);
    for _ in 0..4 {
        let [q, qd, qdd] = random_state(&mut rng, a.robot.dof());
        let tau =
            |r: &LoadedRobot| scara_core::rnea(&r.robot, &scara_core::State::new(&q, &qd), &qdd).expect("torques");
        let bits = |t: Vec<f64>| t.into_iter().map(f64::to_bits).collect::<Vec<_>>();
        assert_eq!(bits(tau(b)), bits(tau(a)), "{case}: torques at q = {q:?}");
    }
}

/// The two loads of one robot are the same robot.
fn same_robot(from_file: &LoadedRobot, from_value: &LoadedRobot, case: &str) {
    assert_eq!(from_value.name, from_file.name, "{case}");
    assert_eq!(from_value.joint_names, from_file.joint_names, "{case}");
    let (a, b) = (&from_file.robot, &from_value.robot);
    assert_eq!(b.joints().len(), a.joints().len(), "{case}");
    for (k, (ja, jb)) in a.joints().iter().zip(b.joints()).enumerate() {
        let mut jb = *jb;
        // urdf-rs writes bounds a URDF 1.0 file leaves out as 0 and 0, so a
        // file's explicit [0, 0] comes through it as no bounds.
        if ja.limits.position == Some([0.0, 0.0]) && jb.limits.position.is_none() {
            jb.limits.position = ja.limits.position;
        }
        assert_eq!(jb, *ja, "{case}: joint {}", from_file.joint_names[k]);
    }
    assert_eq!((b.gravity(), b.base(), b.tool(), b.tool_parent()), (a.gravity(), a.base(), a.tool(), a.tool_parent()));
    assert_eq!(from_value.frames, from_file.frames, "{case}");
    let only = |a: &[String], b: &[String]| a.iter().filter(|w| !b.contains(w)).cloned().collect::<Vec<_>>();
    assert!(
        from_value.warnings == from_file.warnings,
        "{case}: warnings of the value alone {:?}, of the file alone {:?}",
        only(&from_value.warnings, &from_file.warnings),
        only(&from_file.warnings, &from_value.warnings)
    );
    let physical: Vec<String> = from_file.physical_warnings.iter().map(|w| without_lines(w)).collect();
    assert_eq!(from_value.physical_warnings, physical, "{case}");
    same_torques(from_file, from_value, case);
}

/// Every `.urdf` below `dir`.
fn urdf_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> =
        std::fs::read_dir(dir).expect("a readable folder").map(|e| e.expect("an entry").path()).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            urdf_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "urdf") {
            out.push(path);
        }
    }
}

/// The folder of example-robot-data's models, or `None` (and why) where it is not given.
fn robot_data() -> Option<PathBuf> {
    let ci = matches!(std::env::var("CI").as_deref(), Ok("true" | "1" | "yes"));
    let dir = std::env::var_os("SCARA_ROBOT_DATA").map(PathBuf::from).filter(|d| d.is_dir());
    if dir.is_none() {
        let why = "SCARA_ROBOT_DATA does not name example-robot-data's robots folder \
                   (.venv/lib/python3.*/site-packages/cmeel.prefix/share/example-robot-data/robots)";
        assert!(!ci, "{why}; under CI=true the comparison must run");
        eprintln!("SKIPPED: {why}");
    }
    dir
}

#[test]
fn every_example_robot_data_urdf_that_urdf_rs_reads_loads_alike_both_ways() {
    let Some(dir) = robot_data() else { return };
    on_a_large_stack(move || {
        let mut paths = Vec::new();
        urdf_files(&dir, &mut paths);
        let (mut compared, mut refused, mut unread) = (0, 0, Vec::new());
        for path in &paths {
            let case = path.display().to_string();
            let text = std::fs::read_to_string(path).expect("a URDF file");
            let Ok(parsed) = urdf_rs::read_from_string(&text) else {
                unread.push(case);
                continue;
            };
            match (file(&text), value(&parsed)) {
                (Ok(a), Ok(b)) => {
                    same_robot(&a, &b, &case);
                    compared += 1;
                }
                (Err(a), Err(b)) => {
                    same_error(&a, &b, &case);
                    refused += 1;
                }
                (a, b) => panic!("{case}: the file gives {:?}, the value {:?}", a.err(), b.err()),
            }
        }
        eprintln!(
            "{compared} robots alike, {refused} refused alike, of {} files; urdf-rs reads none of {unread:?}",
            paths.len()
        );
        // The models are real robots: nearly all load, and urdf-rs reads most of them.
        assert!(compared >= 40 && compared >= 2 * unread.len(), "{compared} compared of {}", paths.len());
    });
}

fn vec3(v: [f64; 3]) -> Vec3 {
    Vec3(v)
}

/// A link of 1 kg with a small inertia about its centre.
fn link(name: &str) -> Link {
    let inertia = urdf_rs::Inertia { ixx: 0.01, iyy: 0.01, izz: 0.01, ixy: 0.0, ixz: 0.0, iyz: 0.0 };
    Link {
        name: name.into(),
        inertial: Inertial { origin: Pose::default(), mass: Mass { value: 1.0 }, inertia },
        visual: Vec::new(),
        collision: Vec::new(),
    }
}

/// A revolute joint about z, 0.5 m along x from its parent.
fn joint(name: &str, parent: &str, child: &str) -> Joint {
    Joint {
        name: name.into(),
        joint_type: JointType::Revolute,
        origin: Pose { xyz: vec3([0.5, 0.0, 0.0]), rpy: vec3([0.0, 0.0, 0.0]) },
        parent: LinkName { link: parent.into() },
        child: LinkName { link: child.into() },
        axis: urdf_rs::Axis { xyz: vec3([0.0, 0.0, 1.0]) },
        limit: JointLimit { lower: -1.0, upper: 1.0, effort: 10.0, velocity: 2.0, ..JointLimit::default() },
        calibration: None,
        dynamics: None,
        mimic: None,
        safety_controller: None,
    }
}

/// A chain of `n` revolute joints from link `base`.
fn chain(n: usize) -> Robot {
    let mut links = vec![link("base")];
    let mut joints = Vec::new();
    for i in 1..=n {
        links.push(link(&format!("l{i}")));
        let parent = if i == 1 { "base".to_string() } else { format!("l{}", i - 1) };
        joints.push(joint(&format!("j{i}"), &parent, &format!("l{i}")));
    }
    Robot { name: "chain".into(), version: None, links, joints, materials: Vec::new() }
}

/// The robot as URDF text, as urdf-rs writes it.
fn text_of(robot: &Robot) -> String {
    urdf_rs::write_to_string(robot).expect("urdf-rs writes the robot")
}

/// A chain of `n` massless links, as [`chain`] but for the inertials, and
/// its text written short: urdf-rs's text of 10⁴ joints is larger than a
/// robot file may be.
fn massless_chain(n: usize) -> (Robot, String) {
    let mut robot = chain(n);
    let mut text = String::from("<robot name=\"chain\">\n");
    for l in &mut robot.links {
        l.inertial = Inertial::default();
        text.push_str(&format!("<link name=\"{}\"/>\n", l.name));
    }
    for j in &robot.joints {
        text.push_str(&format!(
            "<joint name=\"{}\" type=\"revolute\"><origin xyz=\"0.5 0 0\"/><parent link=\"{}\"/>\
             <child link=\"{}\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n",
            j.name, j.parent.link, j.child.link
        ));
    }
    text.push_str("</robot>\n");
    (robot, text)
}

/// The value and the text urdf-rs writes of it fail alike.
fn fails_alike(robot: &Robot, case: &str) -> LoadError {
    fails_as(robot, &text_of(robot), case)
}

/// The value and `text`, the same robot, fail alike.
fn fails_as(robot: &Robot, text: &str, case: &str) -> LoadError {
    let from_file = file(text).expect_err(case);
    let from_value = value(robot).expect_err(case);
    same_error(&from_file, &from_value, case);
    from_value
}

#[test]
fn a_chain_given_as_values_is_the_chain_urdf_rs_writes() {
    on_a_large_stack(|| {
        let mut robot = chain(3);
        robot.joints[1].dynamics = Some(urdf_rs::Dynamics { damping: 0.2, friction: 0.1 });
        robot.joints[2].joint_type = JointType::Continuous;
        let from_value = value(&robot).unwrap();
        assert_eq!(from_value.joint_names, ["j1", "j2", "j3"]);
        same_robot(&file(&text_of(&robot)).unwrap(), &from_value, "chain");
        // Bounds left out: 0 and 0 before URDF 1.2 (`<limit effort velocity/>`), infinite from it.
        let mut unbounded = chain(3);
        unbounded.joints[0].limit.lower = 0.0;
        unbounded.joints[0].limit.upper = 0.0;
        let text = text_of(&unbounded).replacen(" lower=\"0\" upper=\"0\"", "", 1);
        assert!(!text.contains("lower=\"0\""), "{text}");
        let from_value = value(&unbounded).unwrap();
        assert_eq!(from_value.robot.joints()[0].limits.position, None);
        same_robot(&file(&text).unwrap(), &from_value, "URDF 1.0 bounds left out");
        let mut unbounded = chain(3);
        unbounded.version = Some("1.2".into());
        unbounded.joints[1].limit = JointLimit { upper: 0.5, ..JointLimit::default() };
        unbounded.joints[1].limit.lower = f64::NEG_INFINITY;
        unbounded.joints[1].limit.effort = f64::INFINITY;
        unbounded.joints[1].limit.velocity = f64::INFINITY;
        let from_value = value(&unbounded).unwrap();
        assert_eq!(from_value.robot.joints()[1].limits.position, Some([f64::NEG_INFINITY, 0.5]));
        same_robot(&file(&text_of(&unbounded)).unwrap(), &from_value, "URDF 1.2 bounds left out");
    });
}

#[test]
fn hostile_values_fail_with_the_error_of_their_text() {
    on_a_large_stack(|| {
        // Each case, and the quantity its error names (`None`: its message names the links or joints).
        let mut cases: Vec<(&str, Robot, Option<&str>)> = Vec::new();
        let with = |f: &dyn Fn(&mut Robot)| {
            let mut r = chain(3);
            f(&mut r);
            r
        };
        cases.push(("NaN mass", with(&|r| r.links[2].inertial.mass.value = f64::NAN), Some("value")));
        cases.push(("infinite mass", with(&|r| r.links[1].inertial.mass.value = f64::INFINITY), Some("value")));
        cases.push(("negative mass", with(&|r| r.links[2].inertial.mass.value = -1.0), Some("mass")));
        cases.push(("negative inertia", with(&|r| r.links[3].inertial.inertia.ixx = -0.5), Some("inertia")));
        cases.push(("NaN inertia", with(&|r| r.links[3].inertial.inertia.iyz = f64::NAN), Some("iyz")));
        cases.push(("NaN origin", with(&|r| r.joints[0].origin.xyz = vec3([0.0, f64::NAN, 0.0])), Some("xyz")));
        cases.push(("NaN axis", with(&|r| r.joints[1].axis.xyz = vec3([f64::NAN, 0.0, 1.0])), Some("xyz")));
        cases.push(("zero axis", with(&|r| r.joints[1].axis.xyz = vec3([0.0; 3])), Some("axis")));
        cases.push(("negative effort", with(&|r| r.joints[2].limit.effort = -3.0), Some("effort_limit")));
        cases.push(("lower above upper", with(&|r| r.joints[2].limit.lower = 2.0), Some("limits")));
        cases.push((
            "negative damping",
            with(&|r| r.joints[0].dynamics = Some(urdf_rs::Dynamics { damping: -1.0, friction: 0.0 })),
            Some("viscous"),
        ));
        cases.push(("missing parent", with(&|r| r.joints[1].parent.link = "l_1".into()), Some("parent")));
        cases.push(("missing child", with(&|r| r.joints[2].child.link = "nowhere".into()), Some("child")));
        cases.push(("cycle", with(&|r| r.joints[0].parent.link = "l3".into()), None));
        cases.push(("self loop", with(&|r| r.joints[0].child.link = "base".into()), None));
        cases.push(("two parents", with(&|r| r.joints[2].child.link = "l1".into()), None));
        cases.push(("two roots", with(&|r| r.links.push(link("loose"))), None));
        cases.push(("empty link name", with(&|r| r.links[1].name = String::new()), Some("name")));
        cases.push(("empty joint name", with(&|r| r.joints[1].name = String::new()), Some("name")));
        cases.push(("empty parent name", with(&|r| r.joints[1].parent.link = String::new()), Some("parent")));
        cases.push(("unprintable name", with(&|r| r.joints[0].name = "elbow\u{202e}".into()), Some("name")));
        cases.push(("long name", with(&|r| r.links[0].name = "b".repeat(300)), Some("name")));
        cases.push(("duplicate link", with(&|r| r.links[2].name = "l1".into()), None));
        cases.push(("duplicate joint", with(&|r| r.joints[2].name = "j1".into()), None));
        cases.push(("floating joint", with(&|r| r.joints[1].joint_type = JointType::Floating), Some("type")));
        cases.push(("negative velocity", with(&|r| r.joints[0].limit.velocity = -2.0), Some("velocity_limit")));
        cases.push((
            "NaN inertial rpy",
            with(&|r| r.links[1].inertial.origin.rpy = vec3([0.0, 0.0, f64::NAN])),
            Some("rpy"),
        ));
        cases.push((
            "NaN friction",
            with(&|r| r.joints[1].dynamics = Some(urdf_rs::Dynamics { damping: 0.0, friction: f64::NAN })),
            Some("friction"),
        ));
        cases.push((
            "empty mimic",
            with(&|r| r.joints[1].mimic = Some(urdf_rs::Mimic { joint: String::new(), ..urdf_rs::Mimic::default() })),
            Some("joint"),
        ));
        cases.push((
            "no moving joints",
            with(&|r| r.joints.iter_mut().for_each(|j| j.joint_type = JointType::Fixed)),
            None,
        ));
        cases.push((
            "no links",
            Robot { name: "empty".into(), version: None, links: Vec::new(), joints: Vec::new(), materials: Vec::new() },
            None,
        ));
        for (case, robot, quantity) in &cases {
            let e = fails_alike(robot, case);
            assert_eq!(e.quantity.as_deref(), *quantity, "{case}: {e}");
            assert!(!e.to_string().contains("line"), "{case}: {e}");
        }
        assert_eq!(cases.len(), 31);
        // urdf-rs writes no bound that is not finite: the text says NaN by hand.
        let nan_lower = with(&|r| r.joints[2].limit.lower = f64::NAN);
        let text = text_of(&chain(3));
        let at = text.rfind("lower=\"-1\"").expect("j3's lower bound");
        let text = format!("{}lower=\"NaN\"{}", &text[..at], &text[at + "lower=\"-1\"".len()..]);
        assert_eq!(fails_as(&nan_lower, &text, "NaN lower").quantity.as_deref(), Some("lower"));
        let (robot, text) = massless_chain(10_000);
        let e = fails_as(&robot, &text, "10⁴ joints");
        assert!(e.message.contains("10000 joints, more than"), "{e}");
        // The same chain within the capacity loads alike both ways, massless links and all.
        let (robot, text) = massless_chain(100);
        same_robot(&file(&text).unwrap(), &value(&robot).unwrap(), "100 massless joints");
    });
}

//! The MJCF reader on hand-written and hostile models: each fault a clear
//! error at its file, line, joint and quantity, never a panic, a hang or a
//! silently different robot. (Its agreement with MuJoCo's own compiler and
//! inverse dynamics is checked in Python, against MuJoCo itself.)

// LoadError is large by design (see the crate root); tests return it as the loader does.

// The mutation harness's invariants, of which these tests check errors' and robots'.
#[allow(dead_code)]
use crate::common;

use std::path::{Path, PathBuf};

use scara_io::{load_str_with, load_with, ErrorKind, LoadError, LoadOptions, LoadedRobot, SourceFormat};

use common::invariants;

const PATH: &str = "arm.xml";

fn load(text: &str) -> Result<Box<LoadedRobot>, LoadError> {
    load_str_with(text, SourceFormat::Urdf, Some(Path::new(PATH)), &LoadOptions::default()).map(Box::new)
}

fn loads(text: &str) -> Box<LoadedRobot> {
    let loaded = load(text).unwrap_or_else(|e| panic!("{e}\n{}", &text[..text.len().min(2000)]));
    invariants::loaded_robot(&loaded).unwrap_or_else(|broken| panic!("{broken}"));
    loaded
}

/// The error of a model that must be refused, one that keeps the loader's
/// invariants (a line, short, printable).
fn refused(text: &str) -> LoadError {
    let e = match load(text) {
        Ok(r) => panic!("accepted ({} joints): {}", r.robot.dof(), &text[..text.len().min(2000)]),
        Err(e) => e,
    };
    invariants::error(&e, text, Some(Path::new(PATH))).unwrap_or_else(|broken| panic!("{broken}"));
    e
}

/// The 1-based line of the first occurrence of `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text.find(needle).unwrap_or_else(|| panic!("{needle} not in the text"));
    text[..at].matches('\n').count() + 1
}

const MASS: &str = "<inertial pos=\"0 0 0.1\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>";

/// A model of two hinges, the second body's joint and anything else given.
fn model(compiler: &str, elbow: &str, extra_body: &str, after: &str) -> String {
    format!(
        "<mujoco model=\"arm\">\n{compiler}\n<worldbody>\n<body name=\"upper\" pos=\"0 0 0.5\">\n\
         <joint name=\"shoulder\" axis=\"0 1 0\"/>\n{MASS}\n\
         <body name=\"fore\" pos=\"0 0 0.4\">\n<joint name=\"elbow\" {elbow}/>\n{MASS}\n{extra_body}\n</body>\n\
         </body>\n</worldbody>\n{after}\n</mujoco>\n"
    )
}

#[test]
fn joints_come_in_the_files_order_with_degrees_read_as_mjcf_says() {
    // Siblings in the file's order (zeta before alpha), as MuJoCo numbers them, not by name.
    let text = "<mujoco><worldbody>\
        <body name=\"a\"><joint name=\"zeta\" range=\"-90 90\"/>"
        .to_string()
        + MASS
        + "</body><body name=\"b\"><joint name=\"alpha\" type=\"slide\" range=\"-0.5 0.5\"/>"
        + MASS
        + "</body></worldbody></mujoco>";
    let loaded = loads(&text);
    assert_eq!(loaded.format, SourceFormat::Mjcf);
    assert_eq!(loaded.joint_names, ["zeta", "alpha"]);
    let joints = loaded.robot.joints();
    let half = std::f64::consts::FRAC_PI_2;
    assert_eq!(joints[0].limits.position, Some([-90.0 / 180.0 * std::f64::consts::PI, half]));
    // A slide's range is a length: never converted.
    assert_eq!(joints[1].limits.position, Some([-0.5, 0.5]));
    // MuJoCo's gravity, not scara's standard one.
    assert_eq!(loaded.robot.gravity().z, -9.81);
    assert_eq!(loaded.name, "robot");
}

#[test]
fn a_body_with_two_joints_turns_through_a_massless_link_of_the_first() {
    let text = model("", "axis=\"1 0 0\"/><joint name=\"wrist\" axis=\"0 0 1\" pos=\"0.1 0 0\"", "", "");
    let loaded = loads(&text);
    assert_eq!(loaded.joint_names, ["shoulder", "elbow", "wrist"]);
    let joints = loaded.robot.joints();
    assert_eq!((joints[1].link.mass, joints[2].link.mass), (0.0, 1.0));
    assert_eq!((joints[1].parent, joints[2].parent), (Some(0), Some(1)));
    // No warning that the link between them is massless: the file has no such link.
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    // The body's frame is a named frame, on the last joint's link.
    let fore = loaded.frame("fore");
    assert!(
        matches!(fore, Ok(scara_core::Frame::Fixed { link: Some(2), .. } | scara_core::Frame::Link(2))),
        "{fore:?}"
    );
}

#[test]
fn sites_are_named_frames_and_can_be_the_tool() {
    let text = model("", "axis=\"1 0 0\"", "<site name=\"tip\" pos=\"0.3 0 0\"/>", "");
    let tool = LoadOptions { tool: Some("tip".into()), ..LoadOptions::default() };
    let loaded = load_str_with(&text, SourceFormat::Mjcf, None, &tool).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.robot.tool_parent(), 1);
    assert_eq!(loaded.robot.tool().translation.vector.x, 0.3);
}

#[test]
fn free_and_ball_joints_equality_and_tendons_are_refused_by_name() {
    for (elbow, extra, after, what) in [
        ("type=\"free\"", "", "", "a free joint"),
        ("type=\"ball\"", "", "", "a ball joint"),
        ("axis=\"1 0 0\"", "<freejoint/>", "", "<freejoint>"),
        ("axis=\"1 0 0\"", "", "<equality><weld body1=\"upper\" body2=\"fore\"/></equality>", "<equality><weld>"),
        ("axis=\"1 0 0\"", "", "<tendon><fixed name=\"t\"/></tendon>", "<tendon><fixed>"),
        ("axis=\"1 0 0\"", "<composite type=\"grid\"/>", "", "<composite>"),
    ] {
        let text = model("", elbow, extra, after);
        let e = refused(&text);
        assert_eq!(e.kind, ErrorKind::Unsupported, "{e}");
        assert!(e.message.contains(what), "{e}");
        assert!(e.line.is_some(), "{e}");
    }
}

#[test]
fn a_mesh_needed_for_an_inertia_is_an_error_naming_it() {
    let geom = "<geom name=\"shell\" type=\"mesh\" mesh=\"forearm\"/>";
    let text =
        model("", "axis=\"1 0 0\"", "", "").replace(&format!("{MASS}\n\n</body>"), &format!("{geom}\n\n</body>"));
    let e = refused(&text);
    assert_eq!((e.kind, e.line), (ErrorKind::Unsupported, Some(line_of(&text, geom))), "{e}");
    assert!(e.message.contains("geom \"shell\"") && e.message.contains("body \"fore\""), "{e}");
    // Beside an <inertial>, or of no mass, the mesh is not needed.
    assert_eq!(loads(&model("", "axis=\"1 0 0\"", geom, "")).robot.dof(), 2);
    let massless = text.replace("mesh=\"forearm\"", "mesh=\"forearm\" mass=\"0\"");
    assert!(loads(&massless).warnings.iter().any(|w| w.contains("body \"fore\" has no mass")));
}

#[test]
fn numbers_that_are_no_numbers_are_located() {
    for (bad, quantity) in [
        ("pos=\"0 nan 0\"", "pos"),
        ("pos=\"0 0\"", "pos"),
        ("axis=\"1 0 inf\"", "axis"),
        ("axis=\"0 0 0\"", "axis"),
        ("range=\"-1e999 1\"", "range"),
        ("damping=\"x\"", "damping"),
    ] {
        let text = model("", bad, "", "");
        let e = refused(&text);
        assert_eq!((e.line, e.quantity.as_deref()), (Some(line_of(&text, bad)), Some(quantity)), "{bad}: {e}");
        assert_eq!(e.joint.as_deref(), Some("elbow"), "{e}");
    }
    let text = model("", "axis=\"1 0 0\"", "", "").replace("pos=\"0 0 0.4\"", "pos=\"0 0 0.4\" quat=\"0 0 0 0\"");
    let e = refused(&text);
    assert_eq!((e.quantity.as_deref(), e.line), (Some("quat"), Some(line_of(&text, "quat"))), "{e}");
    let e =
        refused(&model("", "axis=\"1 0 0\"", "", "").replace("pos=\"0 0 0.4\"", "euler=\"0 0 1\" quat=\"1 0 0 0\""));
    assert!(e.message.contains("orientation twice"), "{e}");
}

#[test]
fn degrees_where_radians_were_meant_warn() {
    let radian = "<compiler angle=\"radian\"/>";
    let loaded = loads(&model(radian, "axis=\"1 0 0\" range=\"-170 170\"", "", ""));
    assert!(
        loaded.warnings.iter().any(|w| w.contains("elbow") && w.contains("past a full turn")),
        "{:?}",
        loaded.warnings
    );
    let loaded = loads(&model("", "axis=\"1 0 0\" range=\"-3.14 3.14\"", "", ""));
    assert!(loaded.warnings.iter().any(|w| w.contains("elbow") && w.contains("in degrees")), "{:?}", loaded.warnings);
    // Neither for a range plausible in its unit.
    assert!(loads(&model(radian, "axis=\"1 0 0\" range=\"-3.14 3.14\"", "", "")).warnings.is_empty());
    assert!(loads(&model("", "axis=\"1 0 0\" range=\"-170 170\"", "", "")).warnings.is_empty());
}

#[test]
fn the_compilers_limits_rules_are_mujocos() {
    let e = refused(&model("<compiler autolimits=\"false\"/>", "axis=\"1 0 0\" range=\"-10 10\"", "", ""));
    assert_eq!(e.quantity.as_deref(), Some("range"), "{e}");
    assert!(e.message.contains("autolimits"), "{e}");
    let loaded =
        loads(&model("<compiler autolimits=\"false\"/>", "axis=\"1 0 0\" limited=\"true\" range=\"-10 10\"", "", ""));
    assert!(loaded.robot.joints()[1].limits.position.is_some());
    let e = refused(&model("", "axis=\"1 0 0\" limited=\"true\" range=\"10 -10\"", "", ""));
    assert_eq!((e.kind, e.quantity.as_deref()), (ErrorKind::Physics, Some("range")), "{e}");
    let e = refused(&model("<compiler angle=\"gradian\"/>", "axis=\"1 0 0\"", "", ""));
    assert_eq!(e.quantity.as_deref(), Some("angle"), "{e}");
    let e = refused(&model("<compiler eulerseq=\"xyw\"/>", "axis=\"1 0 0\"", "", ""));
    assert!(e.message.contains("not three of x, y, z"), "{e}");
}

#[test]
fn classes_must_exist_and_be_named_once() {
    let defaults = "<default><default class=\"a\"><joint damping=\"2\"/></default></default>";
    let e = refused(&model(defaults, "class=\"b\" axis=\"1 0 0\"", "", ""));
    assert_eq!(e.quantity.as_deref(), Some("class"), "{e}");
    assert!(e.message.contains("\"b\""), "{e}");
    let twice = "<default><default class=\"a\"/><default class=\"a\"/></default>";
    assert!(refused(&model(twice, "axis=\"1 0 0\"", "", "")).message.contains("two default classes"));
    let loaded = loads(&model(defaults, "class=\"a\" axis=\"1 0 0\"", "", ""));
    assert_eq!(loaded.robot.joints()[1].friction.viscous, 2.0);
    // A bad value in a class is shown where the class holds it, for the joint that takes it.
    let bad = "<default><default class=\"a\"><joint damping=\"two\"/></default></default>";
    let text = model(bad, "class=\"a\" axis=\"1 0 0\"", "", "");
    let e = refused(&text);
    assert_eq!((e.line, e.joint.as_deref()), (Some(line_of(&text, "damping=\"two\"")), Some("elbow")), "{e}");
}

#[test]
fn motors_with_asymmetric_ranges_warn_and_set_no_limit() {
    let motor = "<actuator><motor joint=\"elbow\" gear=\"10\" ctrlrange=\"-1 2\"/>\
                 <position joint=\"shoulder\" kp=\"10\"/></actuator>";
    let loaded = loads(&model("", "axis=\"1 0 0\"", "", motor));
    let joints = loaded.robot.joints();
    assert_eq!((joints[1].drive.gear_ratio, joints[1].limits.effort), (10.0, None));
    assert!(loaded.warnings.iter().any(|w| w.contains("not symmetric")), "{:?}", loaded.warnings);
    assert!(loaded.warnings.iter().any(|w| w.contains("<position>")), "{:?}", loaded.warnings);
    // A range past any torque limits nothing.
    let unbounded = "<actuator><motor joint=\"elbow\" gear=\"100\" ctrlrange=\"-1e308 1e308\"/></actuator>";
    assert_eq!(loads(&model("", "axis=\"1 0 0\"", "", unbounded)).robot.joints()[1].limits.effort, None);
    let e = refused(&model("", "axis=\"1 0 0\"", "", "<actuator><motor joint=\"wrist\"/></actuator>"));
    assert!(e.message.contains("\"wrist\""), "{e}");
}

#[test]
fn entities_deep_nesting_and_size_are_bounded_as_for_urdf() {
    // MuJoCo's parser expands no entities: a DTD would make another model,
    // whatever root it names.
    let laughs = format!(
        "<!DOCTYPE mujoco [<!ENTITY a \"{}\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;\">]>\n{}",
        "ha".repeat(10),
        model("", "axis=\"1 0 0\"", "&b;", "")
    );
    let plain = format!("<!DOCTYPE robot [<!ENTITY m '{MASS}'>]>\n{}", model("", "axis=\"1 0 0\"", "&m;", ""));
    for text in [laughs, plain] {
        let e = refused(&text);
        assert!(e.message.starts_with("not a valid MJCF: it has a DTD"), "{e}");
    }
    // Bodies nested far deeper than any robot: neither recursion nor quadratic time.
    let n = 20_000;
    let deep = format!("{}{}", "<body><geom size=\"0.1\"/>".repeat(n), "</body>".repeat(n));
    let start = std::time::Instant::now();
    let text = model("", "axis=\"1 0 0\"", &deep, "");
    let loaded = std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(move || load(&text).map(|r| r.robot.dof()))
        .expect("a thread")
        .join()
        .expect("no stack overflow");
    assert_eq!(loaded.map_err(|e| e.to_string()), Ok(2));
    assert!(start.elapsed() < std::time::Duration::from_secs(20), "{:?}", start.elapsed());
    let big = format!("<mujoco><!--{}--></mujoco>", "x".repeat(scara_io::MAX_FILE_BYTES as usize));
    assert_eq!(refused(&big).kind, ErrorKind::Io);
}

/// A folder of files for a test, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(name: &str) -> Folder {
        let dir = std::env::temp_dir().join(format!("scara-mjcf-{name}-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("parts")).expect("a folder");
        Folder(dir)
    }

    fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, text).expect("written");
        path
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn includes_are_spliced_in_from_the_models_folder_only() {
    let folder = Folder::new("include");
    folder.write("parts/defaults.xml", "<mujoco><default><joint damping=\"3\"/></default></mujoco>");
    folder.write(
        "parts/hand.xml",
        &format!("<mujoco><body name=\"hand\" pos=\"0.2 0 0\"><joint name=\"wrist\"/>{MASS}</body></mujoco>"),
    );
    let main =
        model("<include file=\"parts/defaults.xml\"/>", "axis=\"1 0 0\"", "<include file=\"parts/hand.xml\"/>", "");
    let path = folder.write("arm.xml", &main);
    let loaded = load_with(&path, SourceFormat::Urdf, &LoadOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.joint_names, ["shoulder", "elbow", "wrist"]);
    assert!(loaded.robot.joints().iter().all(|j| j.friction.viscous == 3.0));

    // A fault in an included file is shown in that file, at its line.
    folder.write(
        "parts/hand.xml",
        "<mujoco>\n<body name=\"hand\">\n<joint name=\"wrist\" axis=\"0 0 nan\"/></body></mujoco>",
    );
    let e = load_with(&path, SourceFormat::Urdf, &LoadOptions::default()).unwrap_err();
    assert_eq!((e.line, e.joint.as_deref()), (Some(3), Some("wrist")), "{e}");
    assert!(e.to_string().contains("hand.xml:3:"), "{e}");

    for (file, what) in [
        ("../outside.xml", "outside the model's folder"),
        ("/etc/passwd", "outside the model's folder"),
        ("parts/none.xml", "no such file"),
        ("arm.xml", "the model's own file"),
        ("parts/defaults.xml", "a second time"),
    ] {
        let text = main.replace("parts/hand.xml", file);
        let path = folder.write("arm.xml", &text);
        let e = load_with(&path, SourceFormat::Urdf, &LoadOptions::default()).unwrap_err();
        assert!(e.message.contains(what), "{file}: {e}");
        // At the include that names it again: the last one.
        let line = text[..text.rfind(file).expect("named")].matches('\n').count() + 1;
        assert_eq!((e.quantity.as_deref(), e.line), (Some("include"), Some(line)), "{e}");
    }
    // A file that includes itself loops no further.
    folder.write("parts/loop.xml", "<mujoco><include file=\"parts/loop.xml\"/></mujoco>");
    let path = folder.write("arm.xml", &main.replace("parts/hand.xml", "parts/loop.xml"));
    let e = load_with(&path, SourceFormat::Urdf, &LoadOptions::default()).unwrap_err();
    assert!(e.message.contains("a second time"), "{e}");
}

#[test]
fn a_model_given_as_mjcf_must_be_one() {
    let e = load_str_with("<robot name=\"r\"/>", SourceFormat::Mjcf, None, &LoadOptions::default()).unwrap_err();
    assert!(e.message.contains("not <mujoco>"), "{e}");
    let e = refused("<mujoco><worldbody><body name=\"a\"><joint/>");
    assert!(e.message.starts_with("not a valid MJCF: malformed XML"), "{e}");
    let e = refused("<mujoco/>");
    assert!(e.message.contains("no <worldbody>"), "{e}");
}

#[test]
fn top_level_defaults_are_one_main_class_and_bodies_may_share_a_joints_name() {
    // Two top-level <default>s (one from an include, say) set the one class
    // "main"; a body without joints named as a joint is welded all the same.
    let defaults = "<default><joint damping=\"1\"/></default><default><joint armature=\"0.5\"/></default>";
    let text =
        model(defaults, "axis=\"1 0 0\"", "<body name=\"elbow\" pos=\"0.1 0 0\"><geom size=\"0.1\"/></body>", "");
    let loaded = loads(&text);
    let elbow = &loaded.robot.joints()[1];
    assert_eq!((elbow.friction.viscous, elbow.armature), (1.0, 0.5));
    // The sphere of 1000 kg/m³ welded to the forearm.
    let sphere = 4.0 / 3.0 * std::f64::consts::PI * 1e-3 * 1000.0;
    assert!((elbow.link.mass - (1.0 + sphere)).abs() < 1e-12, "{}", elbow.link.mass);
}

#[test]
fn a_primitive_fitted_to_a_mesh_and_a_medium_are_named() {
    let fitted = model("", "axis=\"1 0 0\"", "", "")
        .replace(&format!("{MASS}\n\n</body>"), "<geom name=\"case\" type=\"box\" mesh=\"cube\"/>\n\n</body>");
    let e = refused(&fitted);
    assert!(e.message.contains("geom \"case\"") && e.message.contains("fitted to a mesh"), "{e}");
    let loaded = loads(&model("<option density=\"1.2\"/>", "axis=\"1 0 0\" springdamper=\"0.1 1\"", "", ""));
    assert!(loaded.warnings.iter().any(|w| w.contains("<option density>")), "{:?}", loaded.warnings);
    assert!(loaded.warnings.iter().any(|w| w.contains("\"elbow\": its springdamper")), "{:?}", loaded.warnings);
}

#[test]
fn classes_nest_boundedly_and_are_looked_up_in_time() {
    let nested = |depth: usize| {
        let opens: String = (0..depth).map(|k| format!("<default class=\"c{k}\"><geom density=\"{k}\"/>")).collect();
        format!("<default>{opens}{}</default>", "</default>".repeat(depth))
    };
    let e = refused(&model(&nested(100), "axis=\"1 0 0\"", "", ""));
    assert!(e.message.contains("nest more than 64 deep"), "{e}");
    // Many geoms of the deepest class allowed, each attribute looked for up its classes.
    let geoms = "<geom class=\"c62\" size=\"0.01 0.01 0.01\" type=\"box\"/>".repeat(20_000);
    let start = std::time::Instant::now();
    let loaded = loads(&model(&nested(63), "axis=\"1 0 0\"", &format!("<body name=\"many\">{geoms}</body>"), ""));
    assert!(start.elapsed() < std::time::Duration::from_secs(20), "{:?}", start.elapsed());
    let boxes = 20_000.0 * 8e-6 * 62.0;
    assert!(
        (loaded.robot.joints()[1].link.mass - (1.0 + boxes)).abs() < 1e-9,
        "{}",
        loaded.robot.joints()[1].link.mass
    );
}

#[test]
fn bodies_of_one_name_are_refused_at_once() {
    let n = 20_000;
    let twins = "<body name=\"twin\"><geom size=\"0.1\"/></body>".repeat(n);
    let start = std::time::Instant::now();
    let e = refused(&model("", "axis=\"1 0 0\"", &format!("{twins}<joint name=\"twin (2)\"/>"), ""));
    assert!(e.message.contains("two bodies are named \"twin\""), "{e}");
    assert!(start.elapsed() < std::time::Duration::from_secs(10), "{:?}", start.elapsed());
}

// The writer: `to_mjcf`, read back by the reader. (MuJoCo's own reading of
// what it writes is checked in Python, against MuJoCo itself.)

/// `loaded` written as MJCF, read back, and written again.
fn exported(loaded: &LoadedRobot) -> (String, Vec<String>, Box<LoadedRobot>) {
    let (text, warnings) = scara_io::to_mjcf(loaded, "scara-io tests");
    let back = Box::new(
        scara_io::load_str(&text, SourceFormat::Mjcf, None).unwrap_or_else(|e| panic!("{}\n{text}", e.report())),
    );
    (text, warnings, back)
}

fn torques(loaded: &LoadedRobot, q: &[f64]) -> Vec<f64> {
    let qd: Vec<f64> = q.iter().map(|x| 0.7 - x).collect();
    let qdd: Vec<f64> = q.iter().map(|x| 2.0 * x + 0.3).collect();
    scara_core::rnea(&loaded.robot, &scara_core::State::new(q, &qd), &qdd).expect("torques")
}

fn example(name: &str) -> Box<LoadedRobot> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    Box::new(load_with(&path, SourceFormat::from_path(&path), &LoadOptions::default()).expect("an example"))
}

#[test]
fn an_export_reads_back_as_the_robot_and_writes_again_as_the_same_text() {
    for name in ["scara.toml", "arm_mdh.toml", "flywheel.toml", "gripper.urdf", "arm.xml"] {
        let loaded = example(name);
        let (text, _, back) = exported(&loaded);
        assert!(text.contains("<compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\""), "{text}");
        assert_eq!(back.joint_names, loaded.joint_names, "{name}");
        for k in 0..5 {
            let q: Vec<f64> = (0..loaded.robot.dof()).map(|i| 0.3 * k as f64 - 0.17 * i as f64).collect();
            let (a, b) = (torques(&loaded, &q), torques(&back, &q));
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() <= 1e-10 * (1.0 + y.abs()), "{name}: {a:?} vs {b:?}\n{text}");
            }
        }
        // A model scara wrote is one it reads back exactly, and writes again as it was.
        let (again, _, twice) = exported(&back);
        assert_eq!(again, text, "{name}");
        assert_eq!(twice.robot, back.robot, "{name}");
        assert_eq!(twice.frames, back.frames, "{name}");
    }
    // A model read from MJCF comes back bit for bit, inertias from geoms
    // included, with the same frames and names, its body of two joints one
    // body again.
    let arm = example("arm.xml");
    let (text, _, back) = exported(&arm);
    assert_eq!((&back.frames, &back.joint_names), (&arm.frames, &arm.joint_names));
    assert_eq!(back.robot, arm.robot, "{text}");
    assert_eq!(text.matches("<body ").count(), 4, "{text}");
    // One of inertials, quaternions and several joints to a body, bit for bit.
    let given = model(
        "<compiler angle=\"radian\"/>",
        "axis=\"0 0.6 0.8\" pos=\"0.01 0 0.02\" range=\"-1 2\" damping=\"0.3\" armature=\"0.01\"/>\
         <joint name=\"roll\" axis=\"1 0 0\" pos=\"0 0.05 0\"",
        "<site name=\"tip\" pos=\"0.1 0.2 0.3\" quat=\"0.8 0.2 -0.4 0.3\"/>",
        "<actuator><motor joint=\"elbow\" gear=\"30\" forcerange=\"-2 2\"/></actuator>",
    )
    .replacen("<body name=\"fore\" pos=\"0 0 0.4\"", "<body name=\"fore\" pos=\"0 0 0.4\" quat=\"0.9 0.1 0.3 0.2\"", 1)
    .replacen(
        MASS,
        "<inertial pos=\"0.05 0.02 0.1\" mass=\"2.5\" fullinertia=\"0.03 0.02 0.015 0.001 -0.002 0.0005\"/>",
        1,
    );
    let first = loads(&given);
    let (text, _, back) = exported(&first);
    assert_eq!(back.robot.joints(), first.robot.joints(), "{given}\n{text}");
    assert_eq!(back.frames, first.frames, "{given}\n{text}");
    assert_eq!(back.robot, first.robot, "{given}\n{text}");
    assert_eq!(back.joint_names, first.joint_names);
}

/// A link of mass and inertia.
const LINK: &str = "mass = 1.0\ncom = [-0.2, 0, 0]\ninertia = [0.01, 0.02, 0.02, 0, 0, 0]";

/// A robot file of two joints, `extra` after the first joint's keys.
fn two_joints(top: &str, extra: &str) -> Box<LoadedRobot> {
    two_joints_with(top, LINK, extra)
}

/// A robot file of two joints, the first joint's link `link`.
fn two_joints_with(top: &str, link: &str, extra: &str) -> Box<LoadedRobot> {
    let text = format!(
        "name = \"two\"\nangles = \"rad\"\n{top}\n[[joints]]\nname = \"a\"\na = 0.5\n{link}\n{extra}\n[[joints]]\nname = \"b\"\na = 0.4\nmass = 1.0\n\
         com = [-0.2, 0, 0]\ninertia = [0.01, 0.02, 0.02, 0, 0, 0]\n"
    );
    Box::new(scara_io::load_str(&text, SourceFormat::Toml, None).unwrap_or_else(|e| panic!("{}\n{text}", e.report())))
}

#[test]
fn what_mjcf_cannot_say_warns_and_is_written_as_near_as_it_can_be() {
    let cases: [(&str, &str, &[&str], &str); 9] = [
        (
            "",
            "limits = [0.5, 0.5]",
            &["range of one point", "\"a\"'s limits is not written"],
            "name=\"a\" type=\"hinge\" pos=\"-0.5 0 0\" axis=\"0 0 1\" armature",
        ),
        (
            "",
            "effort_limit = 0.0",
            &["range of one point", "\"a\"'s effort limit"],
            "<motor name=\"a\" joint=\"a\" gear=\"1\"/>",
        ),
        ("", "coulomb = [0.4, -0.2]", &["symmetric part", "\"a\" [0.4, -0.2]"], "frictionloss=\"0.30000000000000004\""),
        ("", "velocity_limit = 2.0", &["no velocity limits", "\"a\""], "name=\"a\""),
        (
            "",
            "effort_limit = 1e300\ngear_ratio = 1e-10",
            &["joint \"a\": its effort limit over its gear ratio is beyond"],
            "<motor name=\"a\" joint=\"a\" gear=\"1e-10\"/>",
        ),
        ("", "motor_rated_torque = 1.5", &["no envelope", "motor_rated_torque", "\"a\""], "name=\"a\""),
        ("", "limits = [-inf, 1.0]", &["open side", "1e6"], "range=\"-1000000 1\""),
        ("", "gear_ratio = 10.0\nmotor_inertia = 0.001", &["folded into", "\"a\""], "armature=\"0.1\""),
        ("[state]\nq = [0.1, 0.2]\nqd = [0, 0]\nqdd = [0, 0]", "", &["no [state] or [motion]"], "name=\"b\""),
    ];
    for (top, extra, fragments, written) in cases {
        let loaded = two_joints(top, extra);
        let (text, warnings, back) = exported(&loaded);
        for f in fragments {
            assert!(warnings.iter().any(|w| w.contains(f)), "{f:?} not in {warnings:?}");
        }
        assert!(text.contains(written), "{written:?} not in\n{text}");
        assert_eq!(back.joint_names, loaded.joint_names);
    }
    // Moments no rigid body has: MuJoCo refuses them, and the model holds their mean, as MuJoCo's
    // balanceinertia makes it; a massless link gets the least mass MuJoCo takes.
    let loaded = two_joints_with("", "mass = 0.0\ninertia = [0.0, 0.3, 0.0, 0.0, 0.0, 0.0]", "");
    let (_, warnings, back) = exported(&loaded);
    for f in ["triangle inequality", "without mass or inertia"] {
        assert!(warnings.iter().any(|w| w.contains(f) && w.contains("joint \"a\"")), "{f:?} not in {warnings:?}");
    }
    let link = &back.robot.joints()[0].link;
    assert_eq!(link.mass, 1e-14);
    assert!(link.inertia == scara_core::nalgebra::Matrix3::from_diagonal_element(link.inertia[(0, 0)]), "{link:?}");
    assert!((link.inertia.trace() - 0.3).abs() < 1e-12, "{link:?}");
    // Nothing to say of a robot MJCF holds whole.
    let (_, warnings, _) =
        exported(&two_joints("", "effort_limit = 3.0\nviscous = 0.2\ncoulomb = 0.1\narmature = 0.01"));
    assert!(warnings.is_empty(), "{warnings:?}");
}

#[test]
fn point_masses_and_massless_links_get_the_least_mujoco_takes() {
    // A point mass (no inertia) and a massless link between two joints with an offset between them.
    let text = "[[joints]]\nname = \"a\"\na = 0.5\nmass = 1.0\ncom = [-0.2, 0, 0]\n\
                [[joints]]\nname = \"b\"\nd = 0.1\na = 0.2\n\
                [[joints]]\nname = \"c\"\na = 0.4\nmass = 1.0\ncom = [-0.2, 0, 0]\ninertia = [0.01, 0.02, 0.02, 0, 0, 0]\n";
    let loaded = Box::new(scara_io::load_str(text, SourceFormat::Toml, None).expect("loads"));
    let (model, warnings, back) = exported(&loaded);
    assert!(model.contains("mass=\"1\" diaginertia=\"1e-14 1e-14 1e-14\""), "{model}");
    assert!(warnings.iter().any(|w| w.contains("\"a\", \"b\"") && w.contains("1e-14")), "{warnings:?}");
    let b = &back.robot.joints()[1].link;
    assert_eq!((b.mass, b.inertia.trace()), (1e-14, 3e-14));
    assert_eq!(back.robot.joints()[2].link, loaded.robot.joints()[2].link);
}

#[test]
fn names_mjcf_cannot_hold_as_they_are_are_written_otherwise_and_said() {
    let mut loaded = two_joints("", "");
    loaded.name = "a <robot> & \"more\"\u{7}".into();
    loaded.joint_names = vec!["tool".into(), "x<y>&'z\"\t".into()];
    loaded.frames.push(scara_io::NamedFrame {
        name: "tool".into(),
        link: Some(0),
        offset: scara_core::nalgebra::Isometry3::translation(0.0, 0.0, 1.0),
    });
    let (model, warnings, back) = exported(&loaded);
    assert_eq!(back.name, "a <robot> & \"more\"_");
    assert_eq!(back.joint_names, ["tool_joint", "x<y>&'z\"_"]);
    assert!(warnings.iter().any(|w| w.contains("\"tool\" is written as \"tool_joint\"")), "{warnings:?}");
    // The file's frame "tool" leaves the name to the robot's tool, which the reader takes by it.
    assert!(warnings.iter().any(|w| w.contains("\"tool\" as \"tool_2\"")), "{warnings:?}");
    assert_eq!(back.robot.tool(), loaded.robot.tool());
    assert_eq!(back.robot.tool_parent(), loaded.robot.tool_parent());
    assert!(model.contains("x&lt;y&gt;&amp;&apos;z&quot;_"), "{model}");
    assert!(!model.chars().any(|c| c.is_control() && c != '\n'), "{model}");
}

#[test]
fn a_tree_is_written_in_mujocos_order_and_said_so() {
    let text =
        "[[joints]]\nname = \"a\"\na = 0.5\nmass = 1.0\ncom = [-0.2, 0, 0]\ninertia = [0.01, 0.02, 0.02, 0, 0, 0]\n\
                [[joints]]\nname = \"b\"\nparent = \"base\"\na = 0.4\nmass = 1.0\ncom = [-0.2, 0, 0]\n\
                inertia = [0.01, 0.02, 0.02, 0, 0, 0]\n[[joints]]\nname = \"c\"\nparent = \"a\"\na = 0.3\nmass = 1.0\n\
                com = [-0.1, 0, 0]\ninertia = [0.01, 0.02, 0.02, 0, 0, 0]\n";
    let loaded = Box::new(scara_io::load_str(text, SourceFormat::Toml, None).expect("loads"));
    let (_, warnings, back) = exported(&loaded);
    assert_eq!(back.joint_names, ["a", "c", "b"]);
    assert!(warnings.iter().any(|w| w.contains("depth first") && w.contains("\"a\", \"c\", \"b\"")), "{warnings:?}");
}

#[test]
fn a_payload_is_a_body_welded_where_the_tool_is() {
    let loaded = two_joints("tool = { xyz = [0, 0, 0.1] }\n[payload]\nmass = 2.0\ncom = [0, 0, 0.05]", "");
    let (model, _, back) = exported(&loaded);
    assert!(model.contains("<body name=\"tool\" pos=\"0 0 0.1\""), "{model}");
    for k in 0..4 {
        let q = [0.4 * k as f64, -0.3];
        let (a, b) = (torques(&loaded, &q), torques(&back, &q));
        assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-10), "{a:?} vs {b:?}");
    }
    assert_eq!(back.robot.tool(), loaded.robot.tool());
}

/// A frame named `tool` beside a payload's body of that name is renamed, so
/// that the model read back has its tool where the robot has it.
#[test]
fn a_frame_named_tool_beside_a_payload_is_renamed() {
    let mut loaded = two_joints("tool = { xyz = [0, 0, 0.1] }\n[payload]\nmass = 2.0", "");
    loaded.frames.push(scara_io::NamedFrame {
        name: "tool".into(),
        link: Some(0),
        offset: scara_core::nalgebra::Isometry3::translation(0.0, 0.0, 1.0),
    });
    let (model, warnings, back) = exported(&loaded);
    assert!(warnings.iter().any(|w| w.contains("sites have names of their own")), "{warnings:?}\n{model}");
    assert_eq!(back.robot.tool_parent(), loaded.robot.tool_parent(), "{model}");
    assert_eq!(back.robot.tool(), loaded.robot.tool());
}

/// The open side of a one-sided limit is written past the finite side, even
/// where that is beyond the placeholder: MuJoCo refuses a reversed range.
#[test]
fn one_sided_limits_beyond_the_placeholder_stay_ordered() {
    for (limits, range) in [
        ("[2e6, inf]", "range=\"2000000 1.7976931348623157e308\""),
        ("[1e6, inf]", "range=\"1000000 1.7976931348623157e308\""),
        ("[-inf, -3e6]", "range=\"-1.7976931348623157e308 -3000000\""),
        ("[-inf, inf]", "range=\"-1000000 1000000\""),
        ("[0.5, inf]", "range=\"0.5 1000000\""),
    ] {
        let loaded = two_joints("", &format!("limits = {limits}"));
        let (model, warnings, back) = exported(&loaded);
        assert!(model.contains(range), "{limits}: {range} not in\n{model}");
        assert!(warnings.iter().any(|w| w.contains("open side")), "{limits}: {warnings:?}");
        let [lower, upper] = back.robot.joints()[0].limits.position.expect("limits read back");
        assert!(lower < upper, "{limits}: read back as {lower}, {upper}");
    }
}

/// Principal moments a rounding short of the triangle inequality, which
/// MuJoCo checks exactly, are written meeting it, diagonal or turned.
#[test]
fn moments_within_rounding_of_the_triangle_inequality_are_written_meeting_it() {
    for inertia in ["[1.0, 1.0, 2.000000001, 0, 0, 0]", "[2.000000001, 1.0, 1.0, 0, 0, 0]"] {
        let loaded = two_joints_with("", &format!("mass = 1.0\ninertia = {inertia}"), "");
        let (model, warnings, _) = exported(&loaded);
        assert!(!warnings.iter().any(|w| w.contains("triangle")), "{inertia}: {warnings:?}");
        let line = model.lines().find(|l| l.contains("diaginertia")).expect("an inertial");
        let moments: Vec<f64> = line
            .split("diaginertia=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .split(' ')
            .map(|x| x.parse().unwrap())
            .collect();
        let largest = moments.iter().copied().fold(0.0, f64::max);
        assert!(moments.iter().sum::<f64>() - largest >= largest, "{inertia}: {line}");
    }
    // A payload's moments that break it are balanced and said so.
    let loaded = two_joints("[payload]\nmass = 2.0\ninertia = [0.0, 0.3, 0.0, 0.0, 0.0, 0.0]", "");
    let (_, warnings, _) = exported(&loaded);
    assert!(warnings.iter().any(|w| w.contains("payload's principal moments")), "{warnings:?}");
}

//! Hostile and odd URDF files: each fault a clear, located error, never a
//! panic, a hang or a silently different robot.
//!
//! The reader itself runs on a 256 kB stack here, so that a recursion over
//! the input's depth would fail; whole loads run on the test's thread, the
//! loaded robot boxed (a model of the loader's capacity is over 100 kB).

use std::time::{Duration, Instant};

use std::sync::Arc;

use crate::error::{ErrorKind, LoadError};
use crate::robot::LoadedRobot;

/// `f` on a thread of `kb` kB of stack.
fn on_stack<T: Send + 'static>(kb: usize, f: impl FnOnce() -> T + Send + 'static) -> T {
    let thread = std::thread::Builder::new().stack_size(kb << 10).spawn(f).expect("a thread");
    thread.join().unwrap_or_else(|e| std::panic::resume_unwind(e))
}

fn load(text: &str) -> Result<Box<LoadedRobot>, LoadError> {
    // As `load_str` does: the text attached, for the line and column.
    let text: Arc<str> = Arc::from(text);
    let doc = super::document::parse(&text, super::document::Dialect::Urdf).map_err(|e| e.with_source(&text))?;
    super::load(&doc, &text).map(|b| b.loaded).map_err(|e| e.with_source(&text))
}

/// The reader alone (XML, elements, tree: no core validation) on a small
/// stack: the number of moving joints, or its error.
fn read_on_small_stack(text: String) -> Result<usize, String> {
    on_stack(256, move || {
        let doc = super::document::parse(&text, super::document::Dialect::Urdf).map_err(|e| e.to_string())?;
        let robot = super::document::robot(&doc).map_err(|e| e.to_string())?;
        let elements = super::elements::read(robot).map_err(|e| e.to_string())?;
        let model = super::tree::model(Some(&text), elements).map_err(|e| e.to_string())?;
        Ok(model.build.joints.len())
    })
}

fn loads(text: &str) -> Box<LoadedRobot> {
    load(text).unwrap_or_else(|e| panic!("{e}\n{}", &text[..text.len().min(2000)]))
}

/// The error of a file that must be refused, checked to be one readable,
/// harmless line: no control characters, no megabytes of echoed input.
fn refused(text: &str) -> LoadError {
    let e = match load(text) {
        Ok(r) => panic!("accepted ({} joints): {}", r.robot.dof(), &text[..text.len().min(2000)]),
        Err(e) => e,
    };
    let shown = e.to_string();
    assert!(shown.len() < 600, "{} bytes: {}", shown.len(), &shown[..600]);
    assert!(!shown.chars().any(char::is_control), "{shown:?}");
    if let Some(help) = &e.help {
        assert!(help.len() < 600 && !help.chars().any(char::is_control), "{help:?}");
    }
    e
}

/// The 1-based line of the first occurrence of `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text.find(needle).unwrap_or_else(|| panic!("{needle} not in the text"));
    text[..at].matches('\n').count() + 1
}

const INERTIAL: &str =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial>";

fn link(name: &str) -> String {
    format!("<link name=\"{name}\">{INERTIAL}</link>\n")
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    format!(
        "<joint name=\"{name}\" type=\"revolute\">\n  <parent link=\"{parent}\"/><child link=\"{child}\"/>\n  \
         <origin xyz=\"0 0 0.5\"/><axis xyz=\"0 1 0\"/>\n  <limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>\n</joint>\n"
    )
}

fn robot(body: &str) -> String {
    format!("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n{body}</robot>\n")
}

/// `text` with `from` replaced by `to` in joint "j2" only (it is written after "j1").
fn in_j2(text: &str, from: &str, to: &str) -> String {
    let at = text.find("<joint name=\"j2\"").expect("joint j2");
    format!("{}{}", &text[..at], text[at..].replacen(from, to, 1))
}

/// Two revolute joints a → b → c.
fn two_joints() -> String {
    format!("<link name=\"a\"/>\n{}{}{}{}", link("b"), link("c"), revolute("j1", "a", "b"), revolute("j2", "b", "c"))
}

#[test]
fn a_comment_that_names_a_tag_hides_nothing() {
    let plain = loads(&robot(&two_joints()));
    assert_eq!(plain.joint_names, ["j1", "j2"]);
    let j2 = revolute("j2", "b", "c");
    let mut inputs = 0;
    for (open, close) in [
        ("<!-- <visual> -->", "<!-- </visual> -->"),
        ("<!-- <collision> -->", "<!-- </collision> -->"),
        ("<!-- <material name=\"m\"> -->", "<!-- </material> -->"),
        ("<!-- <visual -->", "<!-- /> -->"),
        ("<![CDATA[ <visual> ]]>", "<![CDATA[ </visual> ]]>"),
        ("<?pi <visual> ?>", "<?pi </visual> ?>"),
        ("<!-- <joint name=\"j2\" type=\"fixed\"> -->", "<!-- </joint> -->"),
        ("<!-- <link name=\"c\"> -->", ""),
    ] {
        let body = two_joints().replace(&j2, &format!("{open}\n{j2}{close}\n"));
        let commented = loads(&robot(&body));
        assert_eq!(commented.joint_names, plain.joint_names, "{open}");
        assert_eq!(commented.robot, plain.robot, "{open}");
        inputs += 1;
    }
    // A <visual> that is really there is skipped, whatever it holds.
    let body = two_joints().replace(
        &link("c"),
        &format!("<link name=\"c\"><visual><geometry><mesh filename=\"/dev/zero\" scale=\"x\"/></geometry><material/></visual>{INERTIAL}</link>\n"),
    );
    assert_eq!(loads(&robot(&body)).robot, plain.robot);
    assert_eq!(inputs + 1, 9);
}

#[test]
fn deep_nesting_and_long_chains_neither_recurse_nor_take_long() {
    let start = Instant::now();
    // 100,000 nested unknown elements in a link: skipped, as any unknown element.
    let n = 100_000;
    let deep = format!("<link name=\"c\">{}{}{INERTIAL}</link>\n", "<x>".repeat(n), "</x>".repeat(n));
    let body = two_joints().replace(&link("c"), &deep);
    assert_eq!(loads(&robot(&body)).joint_names, ["j1", "j2"]);
    assert_eq!(read_on_small_stack(robot(&body)), Ok(2));
    // 100,000 fixed joints in a chain, read on a 256 kB stack: no recursion.
    let mut long = String::from("<link name=\"l0\"/>\n");
    for i in 1..=100_000 {
        long.push_str(&format!(
            "<link name=\"l{i}\"/><joint name=\"f{i}\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"l{i}\"/></joint>\n",
            i - 1
        ));
    }
    long.push_str(&format!("{}{}", link("tip"), revolute("j", "l100000", "tip")));
    assert_eq!(read_on_small_stack(robot(&long)), Ok(1));
    // A chain of 10,000 fixed joints ahead of the moving one: their links
    // all merge into the base, and the chain's placements compose.
    let chain = 10_000;
    let mut body = String::from("<link name=\"l0\"/>\n");
    for i in 1..=chain {
        body.push_str(&link(&format!("l{i}")));
        body.push_str(&format!(
            "<joint name=\"f{i}\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0 0 0.001\"/></joint>\n",
            i - 1
        ));
    }
    body.push_str(&link("tip"));
    body.push_str(&revolute("j", &format!("l{chain}"), "tip"));
    let r = loads(&robot(&body));
    assert_eq!(r.joint_names, ["j"]);
    let z = r.robot.joints()[0].placement.translation.vector.z;
    assert!((z - (chain as f64 * 0.001 + 0.5)).abs() < 1e-9, "{z}");
    // The same chain hanging from the moving joint merges into its link: 10,001 kg.
    let mut body = format!("<link name=\"a\"/>\n{}{}", link("l0"), revolute("j", "a", "l0"));
    for i in 1..=chain {
        body.push_str(&link(&format!("l{i}")));
        body.push_str(&format!(
            "<joint name=\"f{i}\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"l{i}\"/></joint>\n",
            i - 1
        ));
    }
    let r = loads(&robot(&body));
    assert_eq!(r.robot.joints()[0].link.mass, (chain + 1) as f64);
    // 200,000 unclosed tags: an error where the file ends, in linear time.
    let unclosed = format!("<robot name=\"r\">\n{}", "<a>".repeat(200_000));
    let e = refused(&unclosed);
    assert_eq!((e.kind, e.line), (ErrorKind::Syntax, Some(1)), "{e}");
    assert!(e.message.contains("malformed XML: the root node was opened but never closed"), "{e}");
    // 10,000 moving joints: the capacity error, before any model is built.
    let mut body = String::from("<link name=\"l0\"/>\n");
    for i in 1..=10_000 {
        body.push_str(&format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"continuous\"><parent link=\"l{}\"/><child link=\"l{i}\"/></joint>\n",
            i - 1
        ));
    }
    let e = refused(&robot(&body));
    assert!(e.message.contains("128") && e.message.contains("10000"), "{e}");
    // A misspelt link among 100,000: the error without a suggestion, at once.
    let links: String = (0..100_000).map(|i| format!("<link name=\"link_number_{i}\"/>\n")).collect();
    let e = refused(&robot(&format!("{links}{}", revolute("j", "link_number_0", "link_numbr_1"))));
    assert!(e.message.contains("\"link_numbr_1\" is not defined") && e.help.is_none(), "{e}");
    // More nodes than the documented limit.
    let e = refused(&robot(&"<x/>".repeat(super::document::MAX_NODES as usize + 1)));
    assert!(e.message.contains("more than 1000000"), "{e}");
    // A guard against quadratic work (minutes at these sizes), not a speed
    // goal: it holds on a loaded two-core machine with room to spare.
    assert!(start.elapsed() < Duration::from_secs(90), "{:?}", start.elapsed());
}

#[test]
fn a_file_holds_one_robot_and_nothing_after_it() {
    let one = robot(&two_joints());
    let lines = one.lines().count();
    for (trailing, what) in [
        ("junk", "content after the end"),
        ("<link name=\"d\"/>", "content after the end"),
        ("<robot name=\"second\"><link name=\"z\"/></robot>", "a second <robot>"),
    ] {
        let e = refused(&format!("{one}{trailing}\n"));
        assert_eq!((e.kind, e.line, e.column), (ErrorKind::Syntax, Some(lines + 1), Some(1)), "{e}");
        assert!(e.message.contains(what), "{e}");
    }
    // Comments and whitespace after it are XML's own.
    assert_eq!(loads(&format!("{one}<!-- end -->\n\n")).joint_names, ["j1", "j2"]);
    let e = refused(&format!("<?xml version=\"1.0\"?>\n<model name=\"r\">\n{}</model>\n", two_joints()));
    assert_eq!((e.kind, e.line), (ErrorKind::Format, Some(2)), "{e}");
    assert!(e.message.contains("<model>, not <robot>"), "{e}");
    // <link> and <joint> count as children of <robot> only, not of another element.
    let e = refused(&robot(&format!("<gazebo>{}</gazebo>{}", link("b"), two_joints().replace(&link("b"), ""))));
    assert!(e.message.contains("\"b\" is not defined"), "{e}");
}

#[test]
fn two_joints_or_links_of_one_name_are_refused_naming_both_lines() {
    let text = robot(&format!("{}{}{}", two_joints(), link("d"), revolute("j1", "c", "d")));
    let e = refused(&text);
    let first = line_of(&text, "<joint name=\"j1\"");
    let second = text.rfind("<joint name=\"j1\"").map(|at| text[..at].matches('\n').count() + 1);
    assert_eq!((e.kind, e.line, e.joint.as_deref()), (ErrorKind::Format, second, Some("j1")), "{e}");
    assert!(e.message.contains(&format!("two joints are named \"j1\": on line {first} and here")), "{e}");
    let text = robot(&format!("{}{}", two_joints(), link("b")));
    let e = refused(&text);
    assert_eq!(e.line, Some(text.lines().count() - 1), "{e}");
    assert!(e.message.contains(&format!("two links are named \"b\": on line {}", line_of(&text, "<link name=\"b\""))));
}

#[test]
fn limits_are_kept_as_written_or_refused() {
    // Negative effort or velocity: an error naming joint, quantity and line.
    for (attrs, quantity) in [
        ("effort=\"-5\" velocity=\"-3\"", "effort_limit"),
        ("effort=\"5\" velocity=\"-3\"", "velocity_limit"),
        ("effort=\"-0.001\" velocity=\"1\"", "effort_limit"),
    ] {
        let text = in_j2(&robot(&two_joints()), "effort=\"10\" velocity=\"2\"", attrs);
        let e = refused(&text);
        assert_eq!(
            (e.kind, e.joint.as_deref(), e.quantity.as_deref()),
            (ErrorKind::Physics, Some("j2"), Some(quantity))
        );
        assert_eq!(e.line, Some(line_of(&text, attrs)), "{e}");
        assert!(e.message.contains("is negative"), "{e}");
    }
    let limits = |text: &str| {
        let r = loads(text);
        (r.robot.joints()[1].limits, r.warnings)
    };
    let ok = robot(&two_joints());
    let (l, warnings) = limits(&ok);
    assert_eq!((l.position, l.effort, l.velocity), (Some([-1.0, 1.0]), Some(10.0), Some(2.0)));
    assert!(warnings.is_empty(), "{warnings:?}");
    // No <limit> on a revolute joint: no limits at all, and a warning that says so.
    let no_limit = ok.replacen("<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>", "", 2);
    let (l, warnings) = limits(&no_limit);
    assert_eq!(l, scara_core::Limits::default());
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    assert!(warnings[1].contains("joint \"j2\" is revolute but has no <limit>"), "{warnings:?}");
    // A bound not given is no bound on that side.
    let (l, _) = limits(&ok.replace("lower=\"-1\" upper=\"1\" ", ""));
    assert_eq!(l.position, None);
    let (l, _) = limits(&ok.replace("upper=\"1\" ", ""));
    assert_eq!(l.position, Some([-1.0, f64::INFINITY]));
    // Zero effort and velocity are read as "not given", as exporters mean them.
    let (l, _) = limits(&ok.replace("effort=\"10\" velocity=\"2\"", "effort=\"0\" velocity=\"0\""));
    assert_eq!((l.effort, l.velocity), (None, None));
    // Reversed bounds: the core's error, at the <limit>.
    let text = ok.replacen("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\"", 1);
    let e = refused(&text);
    assert_eq!((e.joint.as_deref(), e.line), (Some("j1"), Some(line_of(&text, "<limit lower=\"1\""))), "{e}");
}

/// A robot whose joint "j" moves link "b", to which "w" welds link "c";
/// link "s" is welded to the base "a" by "base_weld".
fn welded() -> String {
    format!(
        "<link name=\"a\"/>\n{}{}{}{}\
         <joint name=\"base_weld\" type=\"fixed\">\n  <parent link=\"a\"/><child link=\"s\"/>\n  <origin xyz=\"0 0 1\"/>\n</joint>\n\
         <joint name=\"w\" type=\"fixed\">\n  <parent link=\"b\"/><child link=\"c\"/>\n  <origin xyz=\"0.5 0 0\"/>\n</joint>\n",
        link("b"),
        link("c"),
        link("s"),
        revolute("j", "a", "b")
    )
}

#[test]
fn welded_links_are_checked_and_faults_found_where_they_are() {
    let ok = loads(&robot(&welded()));
    assert_eq!(ok.joint_names, ["j"]);
    assert_eq!(ok.robot.joints()[0].link.mass, 2.0);
    let s_mass = |value: &str| {
        robot(&welded()).replace(
            &link("s"),
            &format!("<link name=\"s\">\n<inertial><mass value=\"{value}\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n"),
        )
    };
    // A negative mass welded to the base: refused, at the link, naming the weld.
    let text = s_mass("-1");
    let e = refused(&text);
    assert_eq!(
        (e.kind, e.joint.as_deref(), e.quantity.as_deref()),
        (ErrorKind::Physics, Some("base_weld"), Some("mass"))
    );
    assert_eq!(e.line, Some(line_of(&text, "<link name=\"s\"")), "{e}");
    assert!(e.message.starts_with("link \"s\": mass is -1"), "{e}");
    // NaN, infinite or overflowing: refused where written, not as a merged body.
    for value in ["nan", "NaN", "inf", "-infinity", "1e999"] {
        let text = s_mass(value);
        let e = refused(&text);
        assert_eq!((e.kind, e.line), (ErrorKind::Format, Some(line_of(&text, &format!("\"{value}\"")))), "{e}");
        assert!(e.message.starts_with("link \"s\": <mass value="), "{e}");
    }
    // A NaN in a fixed joint's origin: that joint, that line.
    let text = robot(&welded()).replace("<origin xyz=\"0.5 0 0\"/>", "<origin xyz=\"0.5 nan 0\"/>");
    let e = refused(&text);
    assert_eq!((e.joint.as_deref(), e.quantity.as_deref()), (Some("w"), Some("xyz")), "{e}");
    assert_eq!(e.line, Some(line_of(&text, "0.5 nan 0")), "{e}");
    // An origin that overflows only once composed: the fixed joint where it does.
    let text = robot(&welded())
        .replace("<origin xyz=\"0 0 0.5\"/>", "<origin xyz=\"1e308 0 0\"/>")
        .replace("<origin xyz=\"0.5 0 0\"/>", "<origin xyz=\"1e308 0 0\"/>");
    let e = refused(&text);
    assert_eq!(e.joint.as_deref(), Some("w"), "{e}");
    assert!(e.message.contains("overflow"), "{e}");
    // A merged link's fault is at that link.
    let text = robot(&welded()).replace(
        &link("c"),
        "<link name=\"c\">\n<inertial><mass value=\"-2\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n",
    );
    let e = refused(&text);
    assert_eq!((e.joint.as_deref(), e.line), (Some("w"), Some(line_of(&text, "<link name=\"c\""))), "{e}");
}

/// An `<inertial>` of zeros, as exporters write for sensor and tool frames.
const ZEROS: &str = "<inertial><mass value=\"0\"/><origin xyz=\"0 0 0\"/>\
                     <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>";

#[test]
fn a_weightless_link_welded_on_leaves_its_body_bit_for_bit() {
    // A body whose centre of mass times its mass, divided again, is not itself.
    let torso = "<link name=\"b\"><inertial><mass value=\"17.574\"/><origin xyz=\"0.003673 0.000059 0.160289\"/>\
                 <inertia ixx=\"0.25\" ixy=\"0\" ixz=\"0\" iyy=\"0.16\" iyz=\"0\" izz=\"0.15\"/></inertial></link>\n";
    let alone = robot(&format!("<link name=\"a\"/>\n{torso}{}", revolute("j", "a", "b")));
    let with_imu = robot(&format!(
        "<link name=\"a\"/>\n{torso}<link name=\"imu\">{ZEROS}</link>\n{}\
         <joint name=\"imu_joint\" type=\"fixed\"><parent link=\"b\"/><child link=\"imu\"/><origin xyz=\"0.1 0 0.2\"/></joint>\n",
        revolute("j", "a", "b")
    ));
    let (alone, with_imu) = (loads(&alone), loads(&with_imu));
    let bits = |r: &LoadedRobot| {
        let link = r.robot.joints()[0].link;
        (link.mass.to_bits(), link.com.map(f64::to_bits), link.inertia.map(f64::to_bits))
    };
    assert_eq!(bits(&with_imu), bits(&alone));
    assert_eq!(with_imu.robot.joints()[0].link.com.x, 0.003673);
    assert!(with_imu.warnings.is_empty(), "{:?}", with_imu.warnings);
}

#[test]
fn a_moving_link_of_zeros_is_warned_of_as_one_without_an_inertial() {
    let without = loads(&robot(&two_joints().replace(&link("c"), "<link name=\"c\"/>\n")));
    let zeros = loads(&robot(&two_joints().replace(&link("c"), &format!("<link name=\"c\">{ZEROS}</link>\n"))));
    assert_eq!(zeros.warnings, without.warnings);
    assert_eq!(zeros.warnings.len(), 1, "{:?}", zeros.warnings);
    // Inertia alone (a rotor's) is something to move.
    let rotor = ZEROS.replace("izz=\"0\"", "izz=\"0.001\"");
    let rotor = loads(&robot(&two_joints().replace(&link("c"), &format!("<link name=\"c\">{rotor}</link>\n"))));
    assert!(rotor.warnings.is_empty(), "{:?}", rotor.warnings);
}

#[test]
fn a_missing_inertial_warns_and_a_missing_inertia_is_located() {
    let text = robot(&two_joints().replace(&link("c"), "<link name=\"c\"/>\n"));
    let r = loads(&text);
    assert_eq!(r.robot.joints()[1].link.mass, 0.0);
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    assert!(
        r.warnings[0].contains("link \"c\" has no mass or inertia (no <inertial>") && r.warnings[0].contains("\"j2\"")
    );
    // A frame link welded to a massive one, and the base, need no word.
    let r = loads(&robot(&format!(
        "{}<link name=\"tool\"/><joint name=\"t\" type=\"fixed\"><parent link=\"c\"/><child link=\"tool\"/></joint>\n",
        two_joints()
    )));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    for (inertial, missing, quantity) in [
        ("<inertial><mass value=\"1\"/></inertial>", "has no <inertia> element", "inertia"),
        (
            "<inertial><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>",
            "has no <mass> element",
            "mass",
        ),
        (
            "<inertial><mass/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>",
            "<mass> has no value",
            "value",
        ),
        (
            "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>",
            "<inertia> has no ixy",
            "ixy",
        ),
        ("<inertial><mass value=\"1\"/><mass value=\"2\"/></inertial>", "a second <mass>", "mass"),
    ] {
        let text = robot(&two_joints().replace(&link("c"), &format!("<link name=\"c\">\n{inertial}</link>\n")));
        let e = refused(&text);
        assert_eq!((e.kind, e.quantity.as_deref()), (ErrorKind::Format, Some(quantity)), "{e}");
        assert_eq!(e.line, Some(line_of(&text, "<link name=\"c\"") + 1), "{e}");
        assert!(e.message.starts_with("link \"c\": ") && e.message.contains(missing), "{e}");
    }
}

#[test]
fn hostile_values_and_structures_are_located_errors() {
    let ok = robot(&two_joints());
    let mut inputs = 0;
    // Numbers as an attacker writes them, in an origin: (value, what the error says).
    for (xyz, says) in [
        ("0 0 1e999", "is too large"),
        ("0 0 -1e400", "is too large"),
        ("0 0 nan", "not a finite number"),
        ("0 0 inf", "not a finite number"),
        ("0 0 0x10", "`0x10` is not a number"),
        ("0 0 1,5", "`1,5` is not a number"),
        ("1 2 x 3", "`x` is not a number"),
        ("1 2", "holds 2 numbers, but must hold 3"),
        ("1 2 3 4", "holds 4 numbers, but must hold 3"),
        ("", "is empty"),
        ("0 0 1&#x85;", "`1\\u{85}` is not a number"),
    ] {
        let text = ok.replacen("<origin xyz=\"0 0 0.5\"/>", &format!("<origin xyz=\"{xyz}\"/>"), 1);
        let e = refused(&text);
        assert!(e.message.contains(says), "{xyz}: {e}");
        assert_eq!((e.joint.as_deref(), e.quantity.as_deref()), (Some("j1"), Some("xyz")), "{e}");
        assert_eq!(e.line, Some(line_of(&text, &format!("<origin xyz=\"{xyz}\""))), "{e}");
        inputs += 1;
    }
    // A control character XML forbids, even as a reference.
    let e = refused(&ok.replacen("<origin xyz=\"0 0 0.5\"/>", "<origin xyz=\"0 0 &#27;[2J\"/>", 1));
    assert!(e.message.contains("malformed XML"), "{e}");
    inputs += 1;
    // A megabyte of a value is quoted in a few characters.
    let huge = "9".repeat(1 << 20);
    let e = refused(&ok.replacen("<origin xyz=\"0 0 0.5\"/>", &format!("<origin xyz=\"0 0 {huge}x\"/>"), 1));
    assert!(e.message.contains('…'), "{e}");
    inputs += 1;
    // Names: empty, with control characters, too long, missing.
    for (name, says) in [
        ("", "is empty"),
        ("j&#9;1", "control character"),
        ("a&#x85;b", "control character"),
        ("a&#x200B;b", "format character \\u{200b}"),
        ("a&#x202E;b", "format character"),
    ] {
        let e = refused(&ok.replacen("<joint name=\"j1\"", &format!("<joint name=\"{name}\""), 1));
        assert!(e.message.contains(says), "{e}");
        inputs += 1;
    }
    let e = refused(&ok.replacen("<link name=\"b\"", &format!("<link name=\"{}\"", "b".repeat(5000)), 1));
    assert!(e.message.contains("5000 characters long, more than 256"), "{e}");
    let e = refused(&ok.replacen("<joint name=\"j1\"", "<joint", 1));
    assert!(e.message.contains("<joint> has no name"), "{e}");
    inputs += 2;
    // Structures: (from, to, what the error says, the joint it names).
    let structural: &[(&str, &str, &str, Option<&str>)] = &[
        ("type=\"revolute\"", "type=\"floating\"", "\"floating\" is not supported", Some("j1")),
        ("type=\"revolute\"", "type=\"planar\"", "\"planar\" is not supported", Some("j1")),
        ("type=\"revolute\"", "type=\"spherical\"", "\"spherical\" is not supported", Some("j1")),
        ("type=\"revolute\"", "type=\"hinge\"", "\"hinge\" is not a URDF joint type", Some("j1")),
        ("type=\"revolute\"", "", "has no type", Some("j1")),
        ("<child link=\"b\"/>", "<child link=\"a\"/>", "parent and child are both link \"a\"", Some("j1")),
        ("<child link=\"c\"/>", "<child link=\"cc\"/>", "its child link \"cc\" is not defined", Some("j2")),
        ("<parent link=\"b\"/>", "", "<joint> has no <parent> element", Some("j2")),
        ("<child link=\"c\"/>", "<child/>", "<child> has no link attribute", Some("j2")),
        ("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>", "a joint axis needs a direction", Some("j1")),
        ("<axis xyz=\"0 1 0\"/>", "<axis/>", "<axis> has no xyz", Some("j1")),
        ("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1 0\"/><axis xyz=\"1 0 0\"/>", "a second <axis>", Some("j1")),
        ("<origin xyz=\"0 0 0.5\"/>", "<origin/><origin xyz=\"1 0 0\"/>", "a second <origin>", Some("j1")),
    ];
    for (from, to, says, joint) in structural {
        let e = refused(&ok.replacen(from, to, 1));
        assert!(e.message.contains(says), "{to}: {e}");
        assert_eq!(e.joint.as_deref(), *joint, "{e}");
        assert!(e.line.is_some(), "{e}");
        inputs += 1;
    }
    let text = ok.replace("</robot>", &format!("{}</robot>", revolute("j3", "a", "c")));
    let e = refused(&text);
    let line = line_of(&text, "<joint name=\"j2\"");
    assert!(e.message.contains(&format!("link \"c\" is the child of both \"j2\" (line {line}) and \"j3\"")), "{e}");
    assert_eq!((e.joint.as_deref(), e.line), (Some("j3"), Some(line_of(&text, "<joint name=\"j3\""))));
    inputs += 1;
    // Axes that overflow when normalised are still directions.
    let r = loads(&ok.replacen("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1e308 1e308\"/>", 1));
    let along = r.robot.joints()[0].placement.rotation * scara_core::nalgebra::Vector3::z();
    assert!((along - scara_core::nalgebra::Vector3::new(0.0, 1.0, 1.0).normalize()).amax() < 1e-12);
    // A loop apart from the root: every joint is reached or the loop is named.
    let cut_off = format!("{}{}{}{}", link("d"), link("e"), revolute("de", "d", "e"), revolute("ed", "e", "d"));
    let e = refused(&robot(&format!("{}{cut_off}", two_joints())));
    assert!(e.message.contains("the joints \"de\", \"ed\" form a loop"), "{e}");
    let e = refused(&robot(&format!("{}{}", two_joints(), link("d"))));
    assert!(e.message.contains("2 root links: a, d"), "{e}");
    // Many roots are counted, not all listed.
    let many: String = (0..1000).map(|i| format!("<link name=\"x{i}\"/>")).collect();
    let e = refused(&robot(&format!("{}{many}", two_joints())));
    assert!(e.message.contains("1001 root links") && e.message.contains("and 996 more"), "{e}");
    inputs += 4;
    // A typo in a link's name gets a suggestion.
    let e = refused(&ok.replacen("<child link=\"c\"/>", "<child link=\"cc\"/>", 1));
    assert_eq!(e.help.as_deref(), Some("did you mean \"c\"?"));
    // A mimic joint is independent, with a warning, even of a joint not in the file.
    for (target, says) in [("j1", "joint \"j2\" mimics \"j1\": it is"), ("ghost", "which is not a joint of this file")]
    {
        let r =
            loads(&in_j2(&ok, "<axis xyz=\"0 1 0\"/>", &format!("<axis xyz=\"0 1 0\"/><mimic joint=\"{target}\"/>")));
        assert!(r.warnings.iter().any(|w| w.contains(says)), "{:?}", r.warnings);
        inputs += 1;
    }
    // XML's own attacks: entity expansion and external entities.
    let laughs = format!(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY a \"aaaaaaaaaa\">{}]>\n<robot name=\"&z;\">{}</robot>",
        (b'b'..=b'z')
            .map(|c| format!("<!ENTITY {} \"{}\">", c as char, format!("&{};", (c - 1) as char).repeat(10)))
            .collect::<String>(),
        two_joints()
    );
    let e = refused(&laughs);
    assert!(e.kind == ErrorKind::Format && e.to_string().contains("entity within an entity"), "{e}");
    // One long entity referenced many times: gigabytes if expanded.
    let long = format!(
        "<!DOCTYPE robot [<!ENTITY a \"{}\">]>\n<robot name=\"r\">{}<x y=\"{}\"/></robot>",
        "x".repeat(100_000),
        two_joints(),
        "&a;".repeat(1000)
    );
    let e = refused(&long);
    assert!(e.kind == ErrorKind::Format && e.to_string().contains("1000 entity references"), "{e}");
    let external =
        format!("<!DOCTYPE robot [<!ENTITY x SYSTEM \"/etc/passwd\">]>\n<robot name=\"&x;\">{}</robot>", two_joints());
    let e = refused(&external);
    assert!(!e.to_string().contains("root:"), "{e}");
    // An internal entity is plain XML, and a DTD is allowed.
    let entity = format!(
        "<!DOCTYPE robot [<!ENTITY b \"b\">]>\n<robot name=\"r\">{}</robot>",
        two_joints().replace("child link=\"b\"", "child link=\"&b;\"")
    );
    assert_eq!(loads(&entity).joint_names, ["j1", "j2"]);
    // xacro left unexpanded.
    let e = refused(&format!("<robot name=\"r\">\n<xacro:property name=\"x\" value=\"1\"/>{}</robot>", two_joints()));
    assert!(e.help.as_deref().is_some_and(|h| h.contains("xacro")), "{e}");
    inputs += 5;
    // URDF 1.1's quaternions, and URDF 1.0 ignoring them as its readers do.
    let quat = |version: &str| {
        let text = ok.replacen(
            "<origin xyz=\"0 0 0.5\"/>",
            "<origin xyz=\"0 0 0.5\" quat_xyzw=\"0 0 0.7071067811865476 0.7071067811865476\"/>",
            1,
        );
        loads(&text.replacen("<robot name=\"r\">", &format!("<robot name=\"r\" version=\"{version}\">"), 1))
    };
    let turned = quat("1.1");
    let yaw = scara_core::nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_2);
    let plain = loads(&ok);
    let expected = yaw * plain.robot.joints()[0].placement.rotation;
    assert!(turned.robot.joints()[0].placement.rotation.angle_to(&expected) < 1e-12);
    let ignored = quat("1.0");
    assert_eq!(ignored.robot, plain.robot);
    assert!(ignored.warnings[0].contains("quat_xyzw> is ignored"), "{:?}", ignored.warnings);
    inputs += 2;
    assert_eq!(inputs, 47);
}

//! Hostile URDF files through the binary, as a user or an attacker runs it:
//! files that used to crash the process (a stack overflow is a signal, not
//! an exit code), hang it, or load as a different robot. Each must exit 0
//! with the right robot, or exit 2 with one located line, in bounded time.

use crate::common;

use std::time::{Duration, Instant};

use common::{floats, ok_json, run, s, temp_file, text};

const INERTIAL: &str =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial>";

fn link(name: &str) -> String {
    format!("<link name=\"{name}\">{INERTIAL}</link>\n")
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    format!(
        "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
         <origin xyz=\"0 0 0.5\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n"
    )
}

fn robot(body: &str) -> String {
    format!("<robot name=\"r\">\n{body}</robot>\n")
}

fn two_joints() -> String {
    format!("<link name=\"a\"/>\n{}{}{}{}", link("b"), link("c"), revolute("j1", "a", "b"), revolute("j2", "b", "c"))
}

/// Runs `info` on the file and expects exit 2 within `limit`, with a first
/// line on stderr that says where and what, short and printable: the
/// returned text. (The source snippet below it is the renderer's.)
fn refused(name: &str, content: &str, fragments: &[&str], limit: Duration) -> String {
    let path = temp_file(name, content.as_bytes());
    let start = Instant::now();
    let o = run(&["info", s(&path)]);
    let took = start.elapsed();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{name}: {:?}\n{}", o.status, &err[..err.len().min(2000)]);
    assert!(took < limit, "{name}: {took:?}");
    assert!(err.contains(&format!("{name}:")), "{name}: no location in {err}");
    for f in fragments {
        assert!(err.contains(f), "{name}: {f:?} not in {err}");
    }
    let first = err.lines().next().unwrap_or("");
    assert!(first.starts_with("error: ") && first.len() < 600, "{name}: {first}");
    assert!(!first.chars().any(char::is_control), "{name}: {first:?}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    first.to_string()
}

#[test]
fn a_commented_out_tag_hides_no_joint_from_the_cli() {
    let plain = temp_file("plain.urdf", robot(&two_joints()));
    let j2 = revolute("j2", "b", "c");
    let commented = two_joints().replace(&j2, &format!("<!-- <visual> -->\n{j2}<!-- </visual> -->\n"));
    let commented = temp_file("commented.urdf", robot(&commented));
    let q = ["--q=0.3,-0.7", "--qd=1,2", "--qdd=-1,0.5"];
    let torques = |path| {
        let mut args = vec!["torques", s(path)];
        args.extend(q);
        let j = ok_json(&args);
        (j["joints"].clone(), floats(&j["torques"]["rnea"]))
    };
    assert_eq!(ok_json(&["info", s(&commented)])["dof"], 2);
    assert_eq!(torques(&commented), torques(&plain));
}

#[test]
fn deep_nesting_and_long_fixed_chains_do_not_overflow_the_stack() {
    // 100,000 nested unknown elements: skipped, the robot loads.
    let n = 100_000;
    let deep = format!("<link name=\"c\">{}{}{INERTIAL}</link>\n", "<x>".repeat(n), "</x>".repeat(n));
    let path = temp_file("deep.urdf", robot(&two_joints().replace(&link("c"), &deep)));
    assert_eq!(ok_json(&["info", s(&path)])["dof"], 2);
    // 10,000 fixed joints in a chain ahead of one moving joint, and a chain behind it.
    let mut body = String::from("<link name=\"l0\"/>\n");
    for i in 1..=10_000 {
        body.push_str(&format!(
            "<link name=\"l{i}\">{INERTIAL}</link><joint name=\"f{i}\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"l{i}\"/></joint>\n",
            i - 1
        ));
    }
    body.push_str(&format!("{}{}", link("m0"), revolute("j", "l10000", "m0")));
    // Behind it, 5,000 more: the file stays under the 4 MiB robot-file limit.
    for i in 1..=5_000 {
        body.push_str(&format!(
            "<link name=\"m{i}\">{INERTIAL}</link><joint name=\"g{i}\" type=\"fixed\"><parent link=\"m{}\"/><child link=\"m{i}\"/></joint>\n",
            i - 1
        ));
    }
    let path = temp_file("fixed_chain.urdf", robot(&body));
    let j = ok_json(&["info", s(&path)]);
    assert_eq!(j["dof"], 1);
    assert_eq!(j["joints"][0]["mass"], 5_001.0);
}

#[test]
fn unclosed_and_hostile_xml_fails_fast_with_a_location() {
    let fast = Duration::from_secs(10);
    let unclosed = format!("<robot name=\"r\">\n{}", "<a>".repeat(200_000));
    refused("unclosed.urdf", &unclosed, &["unclosed.urdf:1:1", "never closed"], fast);
    let nested_unclosed = format!("<robot name=\"r\">\n{}{}", two_joints(), "<visual>".repeat(200_000));
    refused("unclosed_visual.urdf", &nested_unclosed, &["never closed"], fast);
    let one = robot(&two_joints());
    let line = one.lines().count() + 1;
    refused("trailing.urdf", &format!("{one}junk"), &[&format!("trailing.urdf:{line}:1"), "after the end"], fast);
    refused(
        "second.urdf",
        &format!("{one}<robot name=\"x\"/>"),
        &[&format!("second.urdf:{line}:1"), "a second <robot>"],
        fast,
    );
    let nodes = robot(&"<x/>".repeat(1_000_001));
    refused("nodes.urdf", &nodes, &["more than 1000000"], fast);
    let laughs = format!(
        "<!DOCTYPE robot [<!ENTITY a \"aaaaaaaaaa\">{}]>\n<robot name=\"&z;\">{}</robot>",
        (b'b'..=b'z')
            .map(|c| format!("<!ENTITY {} \"{}\">", c as char, format!("&{};", (c - 1) as char).repeat(10)))
            .collect::<String>(),
        two_joints()
    );
    refused("laughs.urdf", &laughs, &["an entity within an entity"], fast);
}

#[test]
fn urdf_faults_exit_2_naming_joint_quantity_and_line() {
    let fast = Duration::from_secs(10);
    let ok = robot(&two_joints());
    let j2 = ok.find("<joint name=\"j2\"").expect("j2");
    let in_j2 = |from: &str, to: &str| format!("{}{}", &ok[..j2], ok[j2..].replacen(from, to, 1));
    let line_of = |text: &str, needle: &str| text[..text.find(needle).expect("needle")].matches('\n').count() + 1;
    let duplicate = robot(&format!("{}{}{}", two_joints(), link("d"), revolute("j1", "c", "d")));
    refused(
        "duplicate.urdf",
        &duplicate,
        &[&format!("two joints are named \"j1\": on line {}", line_of(&duplicate, "<joint name=\"j1\""))],
        fast,
    );
    let negative = in_j2("effort=\"10\" velocity=\"2\"", "effort=\"-5\" velocity=\"-3\"");
    refused(
        "negative_limit.urdf",
        &negative,
        &[
            &format!("negative_limit.urdf:{}:", line_of(&negative, "effort=\"-5\"")),
            "joint \"j2\"",
            "effort limit is negative",
        ],
        fast,
    );
    let no_inertia = ok.replacen(&link("c"), "<link name=\"c\"><inertial><mass value=\"1\"/></inertial></link>\n", 1);
    refused(
        "no_inertia.urdf",
        &no_inertia,
        &[&format!("no_inertia.urdf:{}:", line_of(&no_inertia, "<link name=\"c\"")), "link \"c\"", "no <inertia>"],
        fast,
    );
    let huge = ok.replacen("<origin xyz=\"0 0 0.5\"/>", &format!("<origin xyz=\"0 0 {}x\"/>", "9".repeat(1 << 20)), 1);
    refused("huge_value.urdf", &huge, &["joint \"j1\"", "is not a number"], fast);
    let overflow = ok.replacen("<origin xyz=\"0 0 0.5\"/>", "<origin xyz=\"0 0 1e999\"/>", 1);
    refused("overflow.urdf", &overflow, &["joint \"j1\"", "`1e999` is too large"], fast);
}

#[test]
fn a_revolute_joint_without_limit_has_none_and_says_so() {
    let ok = robot(&two_joints());
    let path =
        temp_file("no_limit.urdf", ok.replace("<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>", ""));
    let j = ok_json(&["info", s(&path)]);
    for joint in j["joints"].as_array().expect("joints") {
        assert_eq!(joint["limits"], serde_json::Value::Null, "{joint}");
        assert_eq!(joint["effort_limit"], serde_json::Value::Null, "{joint}");
    }
    let warnings: Vec<&str> = j["warnings"].as_array().expect("warnings").iter().filter_map(|w| w.as_str()).collect();
    assert!(warnings.iter().any(|w| w.contains("joint \"j1\" is revolute but has no <limit>")), "{warnings:?}");
}

//! `scara-cli convert` and the frames it writes, run as a user runs it: a
//! robot converted and read back is the same robot, with its tool where it
//! was and every frame under a name of its own; names that do not print as
//! themselves never get in.

use crate::common;

use std::path::{Path, PathBuf};

use serde_json::Value;

use common::{example, floats, ok, ok_json, run, s, temp_file, text};

fn converted(from: &Path, to: &str, name: &str) -> PathBuf {
    temp_file(name, ok(&["convert", s(from), "--to", to]).as_bytes())
}

fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: {a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol * (1.0 + y.abs()), "{what}: {a:?} vs {b:?}");
    }
}

/// Runs and expects exit 2 with every fragment in stderr, nothing on stdout.
fn refused(args: &[&str], fragments: &[&str]) -> String {
    let o = run(args);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}\nstderr: {err}");
    for f in fragments {
        assert!(err.contains(f), "{f:?} not in:\n{err}");
    }
    assert!(o.stdout.is_empty() && !err.contains("panicked"), "{err}");
    err
}

/// The names and positions of `fk`'s frames.
fn fk_frames(robot: &Path, q: &str) -> Vec<(String, Vec<f64>)> {
    let j = ok_json(&["fk", s(robot), "--q", q]);
    let frames = j["frames"].as_array().expect("frames");
    frames.iter().map(|f| (f["name"].as_str().expect("a name").to_string(), floats(&f["position"]))).collect()
}

#[test]
fn a_tool_on_an_inner_link_keeps_its_jacobian_wrench_and_payload_torques_through_urdf() {
    let original = robot("inner_tool.toml");
    let urdf = converted(&original, "urdf", "inner_tool.urdf");
    let back = converted(&urdf, "toml", "inner_tool.back.toml");
    let q = "--q=0.4,-0.7,1.1";
    let jacobian = |p: &Path| ok_json(&["jacobian", s(p), q])["jacobian"].clone();
    let torques = |p: &Path, extra: &[&str]| {
        let mut args = vec!["torques", s(p), "--method", "rnea", q, "--qd=0.3,0.2,-0.1", "--qdd=1,-1,0.5"];
        args.extend(extra);
        floats(&ok_json(&args)["torques"]["rnea"])
    };
    let rows = |v: Value| v.as_array().expect("rows").iter().flat_map(floats).collect::<Vec<f64>>();
    for robot in [&urdf, &back] {
        assert_close(&rows(jacobian(robot)), &rows(jacobian(&original)), 1e-10, "the tool's Jacobian");
        for extra in [&["--wrench", "1,2,3,0.1,0.2,0.3"][..], &["--payload", "2@0,0,0.1"], &[]] {
            assert_close(&torques(robot, extra), &torques(&original, extra), 1e-10, &format!("torques {extra:?}"));
        }
    }
}

#[test]
fn converted_urdf_gives_each_frame_a_name_of_its_own() {
    // Joint `b`'s link would be called `b_link`, which is the next joint's name.
    let original = temp_file(
        "link_names.toml",
        "[[joints]]\nname = \"b\"\na = 1.0\n[[joints]]\nname = \"b_link\"\na = 0.5\n[[joints]]\nname = \"base_link\"\n",
    );
    let urdf = converted(&original, "urdf", "link_names.urdf");
    let frames = fk_frames(&urdf, "0.3,0.5,0.1");
    let mut names: Vec<&str> = frames.iter().map(|(n, _)| n.as_str()).collect();
    names.sort_unstable();
    let count = names.len();
    names.dedup();
    assert_eq!(names.len(), count, "{frames:?}");
    // Each joint's frame is where the original robot's link frame sits on its axis.
    let before = fk_frames(&original, "0.3,0.5,0.1");
    for joint in ["b", "b_link"] {
        let jac = |p: &Path| floats(&ok_json(&["jacobian", s(p), "--q=0.3,0.5,0.1", "--frame", joint])["jacobian"][5]);
        assert_close(&jac(&urdf), &jac(&original), 1e-12, joint);
    }
    assert_eq!(before.len(), 5, "base, three joints, tool: {before:?}");
}

/// A robot file of these tests.
fn robot(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/robots").join(name)
}

#[test]
fn a_name_two_frames_share_is_refused_as_ambiguous_and_listed_apart() {
    let urdf = robot("shared_frame_name.urdf");
    let frames = fk_frames(&urdf, "0.2");
    let names: Vec<&str> = frames.iter().map(|(n, _)| n.as_str()).collect();
    assert!(names.contains(&"x (joint)") && names.contains(&"x (file)"), "{names:?}");
    // The file's link `base` is `base`: one row, not frame 0 beside it.
    assert_eq!(names.iter().filter(|n| n.starts_with("base")).count(), 1, "{names:?}");
    let err = refused(&["jacobian", s(&urdf), "--q", "0.2", "--frame", "x"], &["ambiguous", "joint \"x\"", "\"x\""]);
    assert!(err.contains("also called \"tool\" and \"fix\""), "{err}");
    // Unambiguous names still work.
    ok(&["jacobian", s(&urdf), "--q", "0.2", "--frame", "arm"]);
}

#[test]
fn names_that_do_not_print_as_themselves_are_refused_at_their_line() {
    for (c, what) in
        [('\u{202e}', "format character \\u{202e}"), ('\u{200b}', "format character"), ('\u{2028}', "separator")]
    {
        let toml = temp_file("bidi.toml", format!("name = \"arm\"\n[[joints]]\nname = \"el{c}bow\"\n"));
        refused(&["info", s(&toml)], &["bidi.toml:3", what]);
        let shared = std::fs::read_to_string(robot("shared_frame_name.urdf")).expect("the file");
        let urdf = temp_file("bidi.urdf", shared.replace("\"arm\"", &format!("\"ar{c}m\"")));
        refused(&["info", s(&urdf)], &["bidi.urdf:5", what]);
    }
}

#[test]
fn a_dh_robot_converts_to_its_dh_table_with_the_same_frames() {
    for (name, convention) in [("puma560.toml", "dh"), ("arm_mdh.toml", "mdh"), ("scara.toml", "dh")] {
        let toml = ok(&["convert", s(&example(name)), "--to", "toml"]);
        assert!(toml.starts_with("# written by scara-cli convert\n"), "{toml}");
        assert!(toml.contains(&format!("convention = \"{convention}\"")), "{toml}");
        let back = temp_file(&format!("{name}.dh.toml"), &toml);
        let q = "0.1,0.2,0.3,0.4,0.5,0.6";
        let dof = ok_json(&["info", s(&example(name))])["dof"].as_u64().expect("dof") as usize;
        let q: Vec<&str> = q.split(',').take(dof).collect();
        let q = q.join(",");
        let (a, b) = (fk_frames(&example(name), &q), fk_frames(&back, &q));
        assert_eq!(a.iter().map(|f| &f.0).collect::<Vec<_>>(), b.iter().map(|f| &f.0).collect::<Vec<_>>());
        for ((name, x), (_, y)) in a.iter().zip(&b) {
            assert_close(x, y, 1e-15, name);
        }
    }
}

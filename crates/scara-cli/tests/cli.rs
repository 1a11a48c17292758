//! The `scara-cli` binary, run as a user runs it: every command, every
//! format, and the error paths. Truths are independent of the code under
//! test: the seed's figures, closed-form values, scara-core called directly,
//! identities between commands.

use crate::common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Output, Stdio};

use serde_json::Value;

use common::{bin, example, floats, ok, ok_json, run, s, temp_file, text, SEED_TAU};

fn stdout(o: &Output) -> String {
    text(&o.stdout)
}

fn stderr(o: &Output) -> String {
    text(&o.stderr)
}

fn assert_close(a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol * (1.0 + y.abs()), "{a:?} vs {b:?}");
    }
}

#[test]
fn seed_table_is_the_golden_output() {
    let golden =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/seed_torques_rnea.txt"))
            .expect("golden file");
    assert_eq!(ok(&["torques", "--method", "rnea"]), golden);
    // The golden figures are the seed's, printed to six decimals.
    for figure in ["2.833333", "-1.000000", "-4.405000"] {
        assert!(golden.contains(figure), "{figure} missing from the golden output");
    }
}

#[test]
fn seed_without_a_robot_prints_the_seeds_figures_by_every_method() {
    let j = ok_json(&["torques"]);
    assert_eq!(j["robot"], "seed-scara");
    assert_eq!(j["joints"], serde_json::json!(["j1", "j2", "j3"]));
    for method in ["rnea", "lagrange", "closed_form"] {
        assert_close(&floats(&j["torques"][method]), &SEED_TAU, 1e-12);
    }
    assert!(j["max_difference"].as_f64().expect("a number") < 1e-12);
    assert_close(&floats(&j["q"]), &[0.0, 0.0, 0.5], 0.0);
    assert_close(&floats(&j["qd"]), &[0.5, 0.25, 0.125], 0.0);
    assert_close(&floats(&j["qdd"]), &[1.0, 1.0, 1.0], 0.0);
    let table = ok(&["torques"]);
    assert!(table.contains("max difference between methods"));
}

#[test]
fn example_scara_file_is_the_seed() {
    let j = ok_json(&["torques", s(&example("scara.toml"))]);
    assert_eq!(j["robot"], "scara-3axis");
    for method in ["rnea", "lagrange", "closed_form"] {
        assert_close(&floats(&j["torques"][method]), &SEED_TAU, 1e-12);
    }
}

#[test]
fn csv_has_a_header_and_one_row_per_joint() {
    let csv = ok(&["torques", "--format", "csv"]);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "joint,type,q,qd,qdd,rnea,lagrange,closed_form,unit");
    assert_eq!(lines.len(), 4);
    for (line, expected) in lines[1..].iter().zip(SEED_TAU) {
        let cells: Vec<&str> = line.split(',').collect();
        for cell in &cells[5..8] {
            let x: f64 = cell.parse().expect("a number");
            assert!((x - expected).abs() < 1e-12);
        }
    }
}

#[test]
fn closed_form_at_other_states_agrees_with_rnea() {
    // Catches the seed's two typos, which vanish at its own state.
    let args = ["torques", "--q=0.3,-1.1,0.2", "--qd=0.7,-0.4,0.3", "--qdd=-0.5,2.0,0.1"];
    let j = ok_json(&args);
    assert_close(&floats(&j["torques"]["closed_form"]), &floats(&j["torques"]["rnea"]), 1e-12);
    assert_close(&floats(&j["torques"]["lagrange"]), &floats(&j["torques"]["rnea"]), 1e-12);
}

#[test]
fn degrees_on_the_command_line_are_radians_inside() {
    let rad = ok_json(&["torques", "--q=0.5235987755982988,0.7853981633974483,0.1", "--qd=1,2,3", "--qdd=1,1,1"]);
    let deg = ok_json(&[
        "torques",
        "--deg",
        "--q=30,45,0.1",
        "--qd=57.29577951308232,114.59155902616465,3",
        "--qdd=57.29577951308232,57.29577951308232,1",
    ]);
    assert_close(&floats(&deg["torques"]["rnea"]), &floats(&rad["torques"]["rnea"]), 1e-12);
}

#[test]
fn a_list_with_an_empty_entry_is_refused_not_shortened() {
    for list in ["--q=1,,2,3", "--q=1,2,3,", "--qd=,1,2,3"] {
        let o = run(&["torques", list]);
        assert_eq!(o.status.code(), Some(2), "{list}");
        assert!(text(&o.stderr).contains("an empty entry between commas"), "{list}: {}", text(&o.stderr));
    }
    // Spaces after the commas, or instead of them, are separators.
    let spaced = ok_json(&["torques", "--q=0.3, -1.1, 0.2"]);
    assert_eq!(spaced["torques"], ok_json(&["torques", "--q=0.3 -1.1 0.2"])["torques"]);
    assert_eq!(spaced["torques"], ok_json(&["torques", "--q=0.3,-1.1,0.2"])["torques"]);
}

#[test]
fn negative_numbers_need_no_equals_sign() {
    let a = ok_json(&["torques", "--q", "-0.5,0.2,0.1"]);
    let b = ok_json(&["torques", "--q=-0.5,0.2,0.1"]);
    assert_eq!(a["torques"], b["torques"]);
}

#[test]
fn puma560_file_matches_the_core_built_in() {
    let robot: scara_core::Robot<6> = scara_core::robots::puma560();
    let q = [0.1, -0.4, 0.9, 0.3, -1.2, 2.0];
    let qd = [0.5, -0.3, 0.8, -1.0, 0.4, 0.2];
    let qdd = [1.0, 0.5, -0.5, 2.0, -1.0, 0.3];
    let expected = scara_core::rnea(&robot, &scara_core::State::new(&q, &qd), &qdd).expect("rnea");
    let list = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
    let j = ok_json(&[
        "torques",
        s(&example("puma560.toml")),
        &format!("--q={}", list(&q)),
        &format!("--qd={}", list(&qd)),
        &format!("--qdd={}", list(&qdd)),
    ]);
    assert_close(&floats(&j["torques"]["rnea"]), &expected, 1e-12);
    assert_close(&floats(&j["torques"]["lagrange"]), &expected, 1e-10);
    assert!(j["torques"].get("closed_form").is_none());
}

#[test]
fn friction_and_armature_are_the_files_coefficients() {
    // arm_mdh.toml: viscous, coulomb, armature per joint (read off the file here).
    let viscous = [0.8, 0.6, 0.4, 0.1];
    let coulomb = [0.3, 0.25, 0.15, 0.05];
    let armature = [0.05, 0.05, 0.02, 0.005];
    let state = ["--q=0.1,0.2,0.3,0.4", "--qd=0.5,-0.5,0.0,2.0", "--qdd=1.0,-2.0,3.0,0.5"];
    let path = example("arm_mdh.toml");
    let mut with = vec!["torques", s(&path), "--method", "rnea"];
    with.extend(state);
    let mut without = with.clone();
    without.push("--no-friction");
    let a = floats(&ok_json(&with)["torques"]["rnea"]);
    let b = floats(&ok_json(&without)["torques"]["rnea"]);
    let qd = [0.5, -0.5, 0.0, 2.0];
    for i in 0..4 {
        let sign = if qd[i] > 0.0 {
            1.0
        } else if qd[i] < 0.0 {
            -1.0
        } else {
            0.0
        };
        // --no-friction leaves friction out; the armature is part of the model in both.
        let friction = viscous[i] * qd[i] + coulomb[i] * sign;
        assert!((a[i] - b[i] - friction).abs() < 1e-12, "joint {i}: {} vs {friction}", a[i] - b[i]);
    }
    // The armature is the file's: at rest, τ(q, 0, eᵢ) − τ(q, 0, 0) loses it with the armature zeroed.
    let zeroed = temp_file(
        "arm_mdh_no_armature.toml",
        std::fs::read_to_string(&path).expect("example").replace("armature", "# armature").as_bytes(),
    );
    let column = |p: &Path, qdd: &str| {
        floats(
            &ok_json(&["torques", s(p), "--method", "rnea", "--q=0.1,0.2,0.3,0.4", "--qd=0,0,0,0", qdd])["torques"]
                ["rnea"],
        )
    };
    for (i, armature) in armature.iter().enumerate() {
        let unit: Vec<&str> = (0..4).map(|k| if k == i { "1" } else { "0" }).collect();
        let qdd = format!("--qdd={}", unit.join(","));
        let rest = "--qdd=0,0,0,0";
        let with_rotor = column(&path, &qdd)[i] - column(&path, rest)[i];
        let without_rotor = column(&zeroed, &qdd)[i] - column(&zeroed, rest)[i];
        assert!((with_rotor - without_rotor - armature).abs() < 1e-12, "joint {i}");
    }
}

#[test]
fn standard_and_modified_dh_describe_the_same_arm() {
    // A planar 2R arm: standard DH puts link i's frame at its tip, modified DH at its joint.
    let dh = temp_file(
        "two_link_dh.toml",
        br#"
convention = "dh"
gravity = [0, -9.81, 0]
[[joints]]
a = 0.7
mass = 2.0
com = [-0.35, 0, 0]
inertia = { rod = { length = 0.7, axis = "x" } }
[[joints]]
a = 0.5
mass = 1.0
com = [-0.25, 0.0, 0.0]
inertia = { rod = { length = 0.5, axis = "x" } }
"#,
    );
    let mdh = temp_file(
        "two_link_mdh.toml",
        br#"
convention = "mdh"
gravity = [0, -9.81, 0]
tool = { xyz = [0.5, 0, 0] }
[[joints]]
mass = 2.0
com = [0.35, 0, 0]
inertia = { rod = { length = 0.7, axis = "x" } }
[[joints]]
a = 0.7
mass = 1.0
com = [0.25, 0.0, 0.0]
inertia = { rod = { length = 0.5, axis = "x" } }
"#,
    );
    let state = ["--q=0.4,-1.1", "--qd=0.9,1.7", "--qdd=-0.6,0.8"];
    let mut a = vec!["torques", s(&dh)];
    a.extend(state);
    let mut b = vec!["torques", s(&mdh)];
    b.extend(state);
    let ta = floats(&ok_json(&a)["torques"]["rnea"]);
    let tb = floats(&ok_json(&b)["torques"]["rnea"]);
    assert_close(&ta, &tb, 1e-12);
    // And the tool ends at the same point.
    let fa = ok_json(&["fk", s(&dh), "--q=0.4,-1.1"]);
    let fb = ok_json(&["fk", s(&mdh), "--q=0.4,-1.1"]);
    let tool = |j: &Value| floats(&j["frames"].as_array().expect("frames").last().expect("tool")["position"]);
    assert_close(&tool(&fa), &tool(&fb), 1e-12);
    let x = 0.7 * 0.4f64.cos() + 0.5 * (0.4f64 - 1.1).cos();
    let y = 0.7 * 0.4f64.sin() + 0.5 * (0.4f64 - 1.1).sin();
    assert_close(&tool(&fa), &[x, y, 0.0], 1e-12);
}

#[test]
fn info_lists_the_joints_in_order() {
    let j = ok_json(&["info", s(&example("scara.toml"))]);
    assert_eq!(j["dof"], 3);
    let joints = j["joints"].as_array().expect("joints");
    let types: Vec<&str> = joints.iter().map(|x| x["type"].as_str().expect("type")).collect();
    assert_eq!(types, ["revolute", "revolute", "prismatic"]);
    assert_eq!(joints[0]["parent"], Value::Null);
    assert_eq!(joints[1]["parent"], "j1");
    assert_eq!(joints[2]["mass"], 0.5);
    let table = ok(&["info", s(&example("puma560.toml"))]);
    assert!(table.contains("6 degrees of freedom") && table.contains("shoulder"));
    let csv = ok(&["info", s(&example("puma560.toml")), "--format", "csv"]);
    assert_eq!(csv.lines().count(), 7);
}

#[test]
fn info_of_a_urdf_tree_merges_fixed_joints() {
    let j = ok_json(&["info", s(&example("gripper.urdf"))]);
    let joints = j["joints"].as_array().expect("joints");
    let names: Vec<&str> = joints.iter().map(|x| x["name"].as_str().expect("name")).collect();
    assert_eq!(names, ["shoulder", "elbow", "finger_left_joint", "finger_right_joint"]);
    // The forearm carries the flange and the palm: 1.2 + 0.2 + 0.4 kg.
    assert!((joints[1]["mass"].as_f64().expect("mass") - 1.8).abs() < 1e-12);
    assert_eq!(joints[2]["parent"], "elbow");
    assert_eq!(joints[3]["parent"], "elbow");
    assert_eq!(joints[1]["limits"], Value::Null, "continuous: no limits");
    assert_eq!(joints[0]["viscous"], 0.5);
    assert_eq!(joints[0]["coulomb"], serde_json::json!([0.2, -0.2]));
    assert!(j["warnings"][0].as_str().expect("warning").contains("mimics"));
}

#[test]
fn fk_places_the_seed_tool_where_geometry_says() {
    let j = ok_json(&["fk", s(&example("scara.toml")), "--q=0,0,0.5"]);
    let frames = j["frames"].as_array().expect("frames");
    let names: Vec<&str> = frames.iter().map(|f| f["name"].as_str().expect("name")).collect();
    assert_eq!(names, ["base", "j1", "j2", "j3", "tool"]);
    // α₁ = 180° turns z down, so the quill's 0.5 m reach is downward.
    assert_close(&floats(&frames[4]["position"]), &[2.0, 0.0, -0.5], 1e-12);
    let j = ok_json(&["fk", s(&example("scara.toml")), "--deg", "--q=90,0,0.25"]);
    assert_close(&floats(&j["frames"][4]["position"]), &[0.0, 2.0, -0.25], 1e-12);
    let table = ok(&["fk", s(&example("scara.toml")), "--q=0,0,0.5"]);
    assert!(table.contains("tool") && table.contains("2.000000"));
    assert!(ok(&["fk", s(&example("scara.toml")), "--format", "csv"]).starts_with("frame,x,y,z,roll,pitch,yaw\n"));
}

#[test]
fn jacobian_is_the_derivative_of_fk() {
    let path = example("arm_mdh.toml");
    let q = [0.2, 0.4, -0.7, 0.9];
    let list = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
    let jac = ok_json(&["jacobian", s(&path), &format!("--q={}", list(&q))]);
    let rows = jac["jacobian"].as_array().expect("rows");
    assert_eq!(rows.len(), 6);
    let h = 1e-6;
    for k in 0..4 {
        let mut plus = q;
        plus[k] += h;
        let mut minus = q;
        minus[k] -= h;
        let tool = |q: &[f64]| {
            let j = ok_json(&["fk", s(&path), &format!("--q={}", list(q))]);
            floats(&j["frames"].as_array().expect("frames").last().expect("tool")["position"])
        };
        let (p, m) = (tool(&plus), tool(&minus));
        for r in 0..3 {
            let numeric = (p[r] - m[r]) / (2.0 * h);
            let analytic = rows[r][k].as_f64().expect("a number");
            assert!((numeric - analytic).abs() < 1e-7, "row {r} column {k}: {numeric} vs {analytic}");
        }
    }
    let table = ok(&["jacobian", s(&path), "--frame", "elbow_pitch"]);
    assert!(table.contains("wz"));
    let o = run(&["jacobian", s(&path), "--frame", "elbo"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("elbow_pitch"));
}

#[test]
fn terms_are_the_seeds_closed_form_pieces() {
    let j = ok_json(&["terms", s(&example("scara.toml")), "--q=0,0.6,0.2", "--qd=0.5,0.25,0.125"]);
    let d: Vec<Vec<f64>> = j["mass_matrix"].as_array().expect("rows").iter().map(floats).collect();
    // D of the seed's SCARA (m1 = m2 = 1, m3 = 0.5, a1 = a2 = 1), at q2 = 0.6.
    let c2 = 0.6f64.cos();
    let d11 = (1.0 / 3.0 + 1.5) + 2.0 * c2 + (1.0 / 3.0 + 0.5);
    let d12 = -(1.0 * c2 + (1.0 / 3.0 + 0.5));
    assert_close(&d[0], &[d11, d12, 0.0], 1e-12);
    assert_close(&d[1], &[d12, 1.0 / 3.0 + 0.5, 0.0], 1e-12);
    assert_close(&d[2], &[0.0, 0.0, 0.5], 1e-12);
    assert_close(&floats(&j["gravity_torques"]), &[0.0, 0.0, -0.5 * 9.81], 1e-12);
    let coriolis: Vec<Vec<f64>> = j["coriolis_matrix"].as_array().expect("rows").iter().map(floats).collect();
    let h = floats(&j["velocity_terms"]);
    let qd = [0.5, 0.25, 0.125];
    for i in 0..3 {
        let cq: f64 = (0..3).map(|k| coriolis[i][k] * qd[k]).sum();
        assert!((cq - h[i]).abs() < 1e-12, "C q̇ = h");
    }
    assert!(ok(&["terms", s(&example("scara.toml"))]).contains("mass matrix D(q)"));
    assert!(ok(&["terms", s(&example("scara.toml")), "--format", "csv"]).starts_with("term,row,column,value\n"));
}

#[test]
fn terms_name_the_method_of_each_matrix_and_both_mass_matrices_agree() {
    let path = example("puma560.toml");
    let state = ["--q=0.1,-0.4,0.9,0.3,-1.2,2.0", "--qd=0.5,-0.3,0.8,-1.0,0.4,0.2"];
    let mut args = vec!["terms", s(&path)];
    args.extend(state);
    let crba = ok_json(&args);
    assert_eq!(crba["methods"]["mass_matrix"], "crba", "CRBA by default");
    assert_eq!(crba["methods"]["gravity_torques"], "lagrange");
    args.extend(["--method", "lagrange"]);
    let lagrange = ok_json(&args);
    assert_eq!(lagrange["methods"]["mass_matrix"], "lagrange");
    let matrix =
        |j: &Value| -> Vec<f64> { j["mass_matrix"].as_array().expect("rows").iter().flat_map(floats).collect() };
    assert_close(&matrix(&crba), &matrix(&lagrange), 1e-12);
    // D's columns are RNEA's response to unit accelerations at rest, gravity and friction left out.
    let robot: scara_core::Robot<6> = scara_core::robots::puma560();
    let q = [0.1, -0.4, 0.9, 0.3, -1.2, 2.0];
    let zero = [0.0; 6];
    let rest = scara_core::rnea(&robot, &scara_core::State::new(&q, &zero), &zero).expect("rnea");
    for i in 0..6 {
        let mut e = [0.0; 6];
        e[i] = 1.0;
        let tau = scara_core::rnea(&robot, &scara_core::State::new(&q, &zero), &e).expect("rnea");
        let column: Vec<f64> = tau.iter().zip(&rest).map(|(a, b)| a - b).collect();
        let row: Vec<f64> = (0..6).map(|k| matrix(&crba)[k * 6 + i]).collect();
        assert_close(&row, &column, 1e-12);
    }
    let table = ok(&["terms", s(&path)]);
    assert!(table.contains("D(q), by composite rigid body (CRBA)"), "{table}");
    assert!(table.contains("gravity torques g(q)") && !table.contains("C(q)"), "{table}");
}

#[test]
fn check_passes_the_examples_and_fails_strictly_on_warnings() {
    for name in ["scara.toml", "puma560.toml", "arm_mdh.toml", "gripper.urdf"] {
        let out = ok(&["check", s(&example(name))]);
        assert!(out.trim_end().ends_with("ok"), "{name}: {out}");
    }
    let j = ok_json(&["check", s(&example("scara.toml"))]);
    assert_eq!(j["passed"], true);
    let o = run(&["check", "--strict", s(&example("gripper.urdf"))]);
    assert_eq!(o.status.code(), Some(1), "a check that ran and failed");
    assert!(stderr(&o).contains("mimics"));
}

#[test]
fn convert_to_urdf_and_back_keeps_the_torques() {
    for name in ["scara.toml", "puma560.toml", "arm_mdh.toml"] {
        let urdf = ok(&["convert", s(&example(name)), "--to", "urdf"]);
        let path = temp_file(&format!("{name}.urdf"), urdf.as_bytes());
        let toml = ok(&["convert", s(&path), "--to", "toml"]);
        let back = temp_file(&format!("{name}.back.toml"), toml.as_bytes());
        let state = ["--q=0.1,0.2,0.3,0.4,0.5,0.6", "--qd=1,-1,1,-1,1,-1", "--qdd=0.5,0.5,0.5,0.5,0.5,0.5"];
        let dof = ok_json(&["info", s(&example(name))])["dof"].as_u64().expect("dof") as usize;
        let cut = |arg: &str| {
            let (flag, list) = arg.split_once('=').expect("flag=list");
            format!("{flag}={}", list.split(',').take(dof).collect::<Vec<_>>().join(","))
        };
        let state: Vec<String> = state.iter().map(|a| cut(a)).collect();
        let torques = |p: &Path| {
            let mut args = vec!["torques", s(p), "--method", "rnea", "--no-friction"];
            args.extend(state.iter().map(String::as_str));
            floats(&ok_json(&args)["torques"]["rnea"])
        };
        // URDF has no armature (the writer warns): arm_mdh.toml's is lost on the way.
        let armature: &[f64] = if name == "arm_mdh.toml" { &[0.05, 0.05, 0.02, 0.005] } else { &[0.0; 6] };
        let original: Vec<f64> = torques(&example(name)).iter().zip(armature).map(|(t, a)| t - a * 0.5).collect();
        assert_close(&torques(&path), &original, 1e-10);
        assert_close(&torques(&back), &original, 1e-10);
    }
    let out = temp_file("out.urdf", b"");
    let o = run(&["convert", s(&example("scara.toml")), "--to", "urdf", "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(0));
    assert!(std::fs::read_to_string(&out).expect("written").contains("<robot name=\"scara-3axis\">"));
}

/// Runs and expects exit 2 with `fragments` in stderr, no panic, no backtrace.
fn bad(args: &[&str], fragments: &[&str]) -> String {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}\nstderr: {err}");
    for f in fragments {
        assert!(err.contains(f), "{f:?} not in:\n{err}");
    }
    assert!(!err.contains("panicked") && !err.contains("backtrace"), "{err}");
    assert!(o.stdout.is_empty(), "nothing on stdout on bad input");
    err
}

fn bad_file(name: &str, content: &str, fragments: &[&str]) -> String {
    let path = temp_file(name, content.as_bytes());
    bad(&["torques", s(&path)], fragments)
}

#[test]
fn toml_errors_name_file_line_column_joint_quantity_and_what_is_accepted() {
    let text = "name = \"x\"\n\n[[joints]]\nname = \"shoulder\"\nmasss = 1.0\n";
    bad_file("unknown_key.toml", text, &["unknown_key.toml:5:1", "joint \"shoulder\"", "masss", "did you mean `mass`"]);
    bad_file("top_key.toml", "gravty = [0, 0, -9.81]\n[[joints]]\n", &["top_key.toml:1:1", "did you mean `gravity`"]);
    bad_file(
        "kind.toml",
        "[[joints]]\nname = \"a\"\ntype = \"prismatc\"\n",
        &["kind.toml:3:8", "joint \"a\"", "did you mean \"prismatic\""],
    );
    bad_file(
        "negative_mass.toml",
        "[[joints]]\nname = \"elbow\"\na = 1.0\nmass = -2.0\n",
        &["negative_mass.toml:4:8", "joint \"elbow\"", "mass", "zero or positive"],
    );
    bad_file(
        "inertia.toml",
        "strict = true\n[[joints]]\nname = \"wrist\"\nmass = 1.0\ninertia = [1.0, 1.0, 5.0, 0, 0, 0]\n",
        &["inertia.toml:5:11", "joint \"wrist\"", "triangle inequality", "help:", "strict"],
    );
    bad_file(
        "not_psd.toml",
        "[[joints]]\nmass = 1.0\ninertia = [-1.0, 1.0, 1.0, 0, 0, 0]\n",
        &["not_psd.toml:3:11", "joint \"j1\"", "positive semi-definite"],
    );
    bad_file(
        "length.toml",
        "gravity = [0, -9.81]\n[[joints]]\n",
        &["length.toml:1:11", "gravity has 2 numbers, expected 3"],
    );
    bad_file(
        "nan.toml",
        "[[joints]]\nname = \"z\"\na = nan\n",
        &["nan.toml:3:5", "joint \"z\"", "not a finite number"],
    );
    bad_file("inf.toml", "[[joints]]\ncom = [0, inf, 0]\n", &["inf.toml:2:7", "com", "not a finite number"]);
    bad_file("type.toml", "[[joints]]\nmass = \"heavy\"\n", &["type.toml:2:8", "invalid type"]);
    bad_file("syntax.toml", "name = \"x\n[[joints]]\n", &["syntax.toml:1:"]);
    bad_file("nojoints.toml", "name = \"x\"\n", &["no joints"]);
    bad_file("state.toml", "[[joints]]\n[state]\nq = [1, 2]\n", &["state.toml:3:5", "expected 1"]);
    bad_file(
        "parent.toml",
        "[[joints]]\nname = \"arm\"\n[[joints]]\nname = \"finger\"\nparent = \"amr\"\n",
        &["parent.toml:5:10", "did you mean \"arm\""],
    );
    bad_file(
        "shape.toml",
        "[[joints]]\nmass = 1\ninertia = { rood = { length = 1 } }\n",
        &["shape.toml:3:11", "did you mean `rod`"],
    );
    bad_file(
        "limits.toml",
        "[[joints]]\nname = \"k\"\nlimits = [1.0, -1.0]\n",
        &["limits.toml:3:10", "joint \"k\"", "lower limit is above the upper"],
    );
    bad_file(
        "convention.toml",
        "convention = \"urdf\"\n[[joints]]\nalpha = 1.0\n",
        &["convention.toml:3:9", "does not belong"],
    );
}

#[test]
fn urdf_errors_say_what_is_not_supported() {
    let robot = |joints: &str| {
        format!("<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<link name=\"c\"/>\n{joints}\n</robot>\n")
    };
    let revolute = |name: &str, parent: &str, child: &str, axis: &str| {
        format!(
            "<joint name=\"{name}\" type=\"revolute\">\n  <parent link=\"{parent}\"/><child link=\"{child}\"/>\n  <axis xyz=\"{axis}\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n</joint>"
        )
    };
    let ok_pair = revolute("j1", "a", "b", "0 0 1");
    bad_file(
        "floating.urdf",
        &robot(&format!(
            "{ok_pair}\n<joint name=\"free\" type=\"floating\"><parent link=\"b\"/><child link=\"c\"/></joint>"
        )),
        &["floating.urdf:9:1", "joint \"free\"", "floating", "not supported"],
    );
    bad_file(
        "planar.urdf",
        &robot(&format!(
            "{ok_pair}\n<joint name=\"flat\" type=\"planar\"><parent link=\"b\"/><child link=\"c\"/></joint>"
        )),
        &["joint \"flat\"", "planar"],
    );
    bad_file("roots.urdf", &robot(&ok_pair), &["2 root links", "a, c"]);
    bad_file(
        "zero_axis.urdf",
        &robot(&format!("{ok_pair}\n{}", revolute("j2", "b", "c", "0 0 0"))),
        &["zero_axis.urdf:9:1", "joint \"j2\"", "axis"],
    );
    bad_file(
        "loop.urdf",
        &robot(&format!("{ok_pair}\n{}\n{}", revolute("j2", "b", "c", "0 0 1"), revolute("j3", "c", "b", "0 0 1"))),
        &["loop"],
    );
    bad_file(
        "undefined.urdf",
        &robot(&revolute("j1", "a", "nowhere", "0 0 1")),
        &["joint \"j1\"", "\"nowhere\" is not defined"],
    );
    bad_file(
        "malformed.urdf",
        "<robot name=\"r\"><link name=\"a\">\n</robot>",
        &["malformed.urdf", "not a valid URDF"],
    );
    bad_file(
        "negative.urdf",
        "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"><inertial><mass value=\"-1\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>",
        &["negative.urdf:3:1", "joint \"j\"", "mass"],
    );
}

#[test]
fn unreadable_files_are_one_clear_line() {
    let dir = std::env::temp_dir();
    let cases: Vec<(PathBuf, &str)> = vec![
        (PathBuf::from("/definitely/not/here.toml"), "no such file"),
        (dir.clone(), "is a directory"),
        (temp_file("garbage.toml", [0xff, 0xfe, 0x00, 0x13, 0x88, 0x9c, 0x00, 0x01]), "not a text file"),
        (temp_file("empty.toml", b""), "empty"),
        (temp_file("blank.urdf", b"  \n\n"), "empty"),
    ];
    for (path, fragment) in cases {
        let err = bad(&["torques", s(&path)], &[fragment]);
        assert_eq!(err.lines().count(), 1, "{err}");
        for cmd in ["info", "check", "fk", "terms"] {
            bad(&[cmd, s(&path)], &[fragment]);
        }
    }
}

#[test]
fn usage_errors_exit_2() {
    bad(&["torques", "--q=1,2"], &["--q has 2 values", "3 joints"]);
    bad(&["torques", "--qd=1,x,3"], &["`x` is not a number"]);
    bad(&["torques", "--q=1,inf,3"], &["not a finite number"]);
    bad(&["torques", s(&example("puma560.toml")), "--method", "closed-form"], &["closed form does not apply"]);
    let o = run(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["torques", "--format", "xml"]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(stdout(&o).contains("torques"));
}

#[test]
fn a_closed_pipe_is_not_an_error() {
    // The reader is gone before the binary writes a byte; a 64-joint chain
    // makes `info` print more than a pipe buffers, in case it is not.
    let mut text = String::from("name = \"long\"\n");
    for _ in 0..64 {
        text.push_str(
            "[[joints]]\na = 0.1\nmass = 0.1\ncom = [-0.05, 0, 0]\ninertia = [0.001, 0.001, 0.001, 0, 0, 0]\n",
        );
    }
    let path = temp_file("long.toml", text.as_bytes());
    let mut child = bin()
        .args(["info", s(&path), "--format", "json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    drop(child.stdout.take());
    let o = child.wait_with_output().expect("wait");
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"));
    let _ = std::io::stderr().flush();
}

#[test]
fn convert_to_urdf_gives_joints_without_limits_a_large_placeholder() {
    let file = "name = \"bare\"\n[[joints]]\nname = \"free\"\na = 1.0\nmass = 1.0\n\
                [[joints]]\nname = \"held\"\na = 1.0\nmass = 1.0\neffort_limit = 5.0\nvelocity_limit = 2.0\n";
    let path = temp_file("no_limits.toml", file.as_bytes());
    let o = run(&["convert", s(&path), "--to", "urdf"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let urdf = stdout(&o);
    assert!(!urdf.contains("effort=\"0\"") && !urdf.contains("velocity=\"0\""), "{urdf}");
    assert!(urdf.contains("<limit effort=\"1000000\" velocity=\"1000000\"/>"), "{urdf}");
    assert!(urdf.contains("effort=\"5\" velocity=\"2\""), "{urdf}");
    let err = stderr(&o);
    assert!(err.contains("joint \"free\" without them gets the placeholder 1e6"), "{err}");
    assert!(!err.contains("\"held\""), "{err}");
}

#[test]
fn urdf_inertia_errors_help_in_urdf_terms() {
    let urdf = "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"><inertial><mass value=\"1\"/>\
                <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/></inertial></link>\n\
                <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>";
    let path = temp_file("not_positive.urdf", urdf.replace("izz=\"5\"", "izz=\"-5\"").as_bytes());
    let err = bad(&["info", s(&path)], &["joint \"j\"", "positive semi-definite", "<inertia ixx="]);
    assert!(!err.contains("(or a shape)") && !err.contains("[ixx, iyy"), "TOML help for a URDF: {err}");
    let toml =
        temp_file("not_positive.toml", b"[[joints]]\nname = \"j\"\nmass = 1.0\ninertia = [1.0, 1.0, -5.0, 0, 0, 0]\n");
    bad(&["info", s(&toml)], &["[ixx, iyy, izz, ixy, ixz, iyz]", "(or a shape)"]);
}

#[test]
fn inertias_that_break_the_triangle_inequality_warn_with_file_line_joint_and_moments() {
    let urdf = "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"><inertial><mass value=\"1\"/>\
                <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/></inertial></link>\n\
                <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>\
                <axis xyz=\"0 0 1\"/></joint>\n</robot>";
    let path = temp_file("triangle.urdf", urdf.as_bytes());
    let toml =
        temp_file("triangle.toml", b"[[joints]]\nname = \"j\"\nmass = 1.0\ninertia = [1.0, 1.0, 5.0, 0, 0, 0]\n");
    for (file, line) in [(&path, "triangle.urdf:3:"), (&toml, "triangle.toml:4:11")] {
        let o = run(&["torques", s(file), "--q", "0", "--qd", "0", "--qdd", "1"]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let err = stderr(&o);
        for fragment in [line, "warning:", "joint \"j\"", "triangle inequality", "[1.0, 1.0, 5.0]", "computed as given"]
        {
            assert!(err.contains(fragment), "{fragment:?} not in {err}");
        }
        // Computed as given: τ = Izz·q̈ about the joint's z axis, 5 kg·m² × 1 rad/s².
        let tau = floats(&ok_json(&["torques", s(file), "--q", "0", "--qd", "0", "--qdd", "1"])["torques"]["rnea"]);
        assert!((tau[0] - 5.0).abs() < 1e-12, "{tau:?}");
    }
}

#[test]
fn urdf_syntax_errors_point_at_the_line_and_column() {
    // An end tag that does not match: the XML parser's position.
    let err = bad_file(
        "mismatch.urdf",
        "<robot name=\"r\">\n<link name=\"a\">\n</robot>\n",
        &["not a valid URDF", "malformed XML"],
    );
    assert!(err.contains("mismatch.urdf:3:"), "{err}");
    // A number that is not one: the attribute's value.
    let file = "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\">\n  <inertial><mass value=\"1,5\"/></inertial>\n</link>\n\
                <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n";
    let column = file.lines().nth(3).expect("line 4").find("1,5").expect("the value") + 1;
    bad_file(
        "bad_number.urdf",
        file,
        &[&format!("bad_number.urdf:4:{column}"), "<mass value=\"1,5\">", "`1,5` is not a number"],
    );
    let file = "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"revolute\">\n  \
                <parent link=\"a\"/><child link=\"b\"/>\n  <origin xyz=\"0 0 x\"/>\n  \
                <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n</joint>\n</robot>\n";
    bad_file("bad_origin.urdf", file, &["bad_origin.urdf:6:16", "`x` is not a number"]);
}

//! The robot options every command takes (`--strict`, `--tool`, `--payload`)
//! and `torques --wrench`, checked against what the robot file would say and
//! against τ = τ₀ − Jᵀw.

use crate::common;

use common::{example, floats, ok, ok_json, run, s, temp_file, text};

const STATE: [&str; 6] = ["--q", "0.3,-0.5,0.2,0.1", "--qd", "0.5,1,-1,0.2", "--qdd", "1,2,-1,0.5"];
const PUMA_STATE: [&str; 6] =
    ["--q", "0.3,-0.5,0.2,0.1,0.7,-0.4", "--qd", "0.5,1,-1,0.2,0.3,-0.6", "--qdd", "1,2,-1,0.5,-2,1"];

fn with_state<'a>(args: &[&'a str]) -> Vec<&'a str> {
    args.iter().copied().chain(STATE).collect()
}

fn assert_close(a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol * scale, "{a:?} vs {b:?}");
    }
}

fn rnea(args: &[&str]) -> Vec<f64> {
    floats(&ok_json(&with_state(args))["torques"]["rnea"])
}

#[test]
fn strict_refuses_what_otherwise_warns() {
    let puma = example("puma560.toml");
    let o = run(&[&["torques", s(&puma)][..], &PUMA_STATE].concat());
    assert_eq!(o.status.code(), Some(0));
    let err = text(&o.stderr);
    assert!(err.contains("puma560.toml:23:11") && err.contains("joint \"waist\"") && err.contains("triangle"), "{err}");
    assert!(err.contains("joint \"elbow\"") && err.contains("0.0125"), "{err}");
    for command in [vec!["torques", s(&puma)], vec!["info", s(&puma)], vec!["check", s(&puma)]] {
        let o = run(&[command.as_slice(), &["--strict"]].concat());
        assert_eq!(o.status.code(), Some(2), "{command:?}");
        let err = text(&o.stderr);
        assert!(err.contains("puma560.toml:23:11") && err.contains("triangle inequality"), "{err}");
    }
    // check reports it among its warnings.
    let doc = ok_json(&["check", s(&puma)]);
    assert!(doc["warnings"].to_string().contains("triangle inequality"), "{doc}");
}

#[test]
fn a_payload_on_the_command_line_equals_the_files_payload_table() {
    let base = std::fs::read_to_string(example("arm_mdh.toml")).expect("example");
    let table = temp_file("payload.toml", format!("{base}\n[payload]\nmass = 2.5\ncom = [0.01, -0.02, 0.1]\n"));
    let plain = temp_file("plain.toml", &base);
    let from_file = rnea(&["torques", s(&table)]);
    let from_flag = rnea(&["torques", s(&plain), "--payload", "2.5@0.01,-0.02,0.1"]);
    assert_eq!(from_file, from_flag);
    assert_ne!(from_flag, rnea(&["torques", s(&plain)]));
    // Every method sees it.
    let doc = ok_json(&with_state(&["torques", s(&plain), "--payload", "2.5@0.01,-0.02,0.1"]));
    assert!(doc["max_difference"].as_f64().expect("difference") < 1e-9, "{doc}");
    for bad in ["heavy", "-1", "1@0,0", "1@a,b,c", "nan"] {
        let o = run(&with_state(&["torques", s(&plain), "--payload", bad]));
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(text(&o.stderr).contains("--payload"), "{bad}: {}", text(&o.stderr));
    }
}

#[test]
fn a_tool_wrench_takes_j_transpose_w_off_the_torques_by_every_method() {
    let arm = example("arm_mdh.toml");
    let state = ["--q", "0.3,-0.5,0.2,0.1", "--qd", "0.5,1,-1,0.2", "--qdd", "1,2,-1,0.5"];
    let w = [3.0, -2.0, 5.0, 0.4, -0.3, 0.2];
    let wrench = w.map(|x| x.to_string()).join(",");
    let args: Vec<&str> = ["torques", s(&arm)].into_iter().chain(state).collect();
    let plain = ok_json(&args);
    let pushed = ok_json(&[args.as_slice(), &["--wrench", &wrench]].concat());
    let jac_args: Vec<&str> = ["jacobian", s(&arm), "--q", state[1]].into();
    let j = ok_json(&jac_args)["jacobian"].clone();
    let rows: Vec<Vec<f64>> = j.as_array().expect("rows").iter().map(floats).collect();
    let tau0 = floats(&plain["torques"]["rnea"]);
    let expected: Vec<f64> =
        (0..tau0.len()).map(|i| tau0[i] - (0..6).map(|r| rows[r][i] * w[r]).sum::<f64>()).collect();
    assert_close(&floats(&pushed["torques"]["rnea"]), &expected, 1e-12);
    assert_close(&floats(&pushed["torques"]["lagrange"]), &expected, 1e-10);
    for bad in ["1,2,3", "1,2,3,4,5,x", "1,2,3,4,5,inf"] {
        let o = run(&[args.as_slice(), &["--wrench", bad]].concat());
        assert_eq!(o.status.code(), Some(2), "{bad}");
    }
}

#[test]
fn named_urdf_frames_serve_as_jacobian_frames_and_as_the_tool() {
    let gripper = example("gripper.urdf");
    let q = "0.4,-0.7,0.01,0.02";
    let jacobian = |extra: &[&str]| {
        let args: Vec<&str> = ["jacobian", s(&gripper), "--q", q].into_iter().chain(extra.iter().copied()).collect();
        ok_json(&args)["jacobian"].clone()
    };
    assert_eq!(jacobian(&["--frame", "palm"]), jacobian(&["--tool", "palm"]));
    assert_ne!(jacobian(&["--frame", "palm"]), jacobian(&["--frame", "forearm"]));
    // The palm is welded to the forearm: the fingers do not move it.
    let palm = jacobian(&["--frame", "palm"]);
    for row in palm.as_array().expect("rows") {
        assert_eq!(floats(row)[2..], [0.0, 0.0]);
    }
    let fk = ok_json(&["fk", s(&gripper), "--q", q]);
    let names: Vec<&str> =
        fk["frames"].as_array().expect("frames").iter().map(|f| f["name"].as_str().expect("name")).collect();
    for name in ["flange", "palm", "wrist_flange", "finger_left"] {
        assert!(names.contains(&name), "{names:?}");
    }
    let o = run(&["jacobian", s(&gripper), "--q", q, "--frame", "plam"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no frame named \"plam\"") && text(&o.stderr).contains("palm"));
    let o = run(&["jacobian", s(&gripper), "--q", q, "--tool", "plam"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("did you mean \"palm\""), "{}", text(&o.stderr));
}

#[test]
fn info_counts_the_payload_and_shows_the_tool_and_every_drive_in_full() {
    let base = std::fs::read_to_string(example("arm_mdh.toml")).expect("example");
    let plain = temp_file("info_plain.toml", &base);
    let links = ok_json(&["info", s(&plain)])["total_mass"].as_f64().expect("total mass");
    // A [payload] table, --payload and --tool all reach info.
    let table = temp_file("info_payload.toml", format!("{base}\n[payload]\nmass = 2.5\ncom = [0.01, -0.02, 0.1]\n"));
    let doc = ok_json(&["info", s(&table)]);
    assert_eq!(doc["total_mass"].as_f64(), Some(links + 2.5), "{doc}");
    assert_eq!(doc["payload"]["mass"], 2.5, "{doc}");
    assert_eq!(floats(&doc["payload"]["com"]), [0.01, -0.02, 0.1]);
    let flag = ok_json(&["info", s(&plain), "--payload", "1.25@0,0,0.2"]);
    assert_eq!(flag["total_mass"].as_f64(), Some(links + 1.25), "{flag}");
    assert!(ok(&["info", s(&plain), "--payload", "1.25"]).contains("payload: 1.25"));
    let names: Vec<String> = ok_json(&["info", s(&plain)])["joints"]
        .as_array()
        .expect("joints")
        .iter()
        .map(|j| j["name"].as_str().expect("name").to_string())
        .collect();
    let tooled = ok_json(&["info", s(&plain), "--tool", &names[1]]);
    assert_eq!(tooled["tool"]["link"], names[1].as_str(), "{tooled}");
    assert_eq!(ok_json(&["info", s(&plain)])["tool"]["link"], names[names.len() - 1].as_str());

    // A drive's reflected armature and friction show, and CSV keeps every digit.
    let driven = base.replacen(
        "coulomb = 0.3\n",
        "coulomb = [0.1234567891, -0.2]\ngear_ratio = 10\nmotor_inertia = 1e-4\nmotor_viscous = 1e-3\nmotor_coulomb = 0.01\n",
        1,
    );
    let path = temp_file("info_driven.toml", driven);
    let doc = ok_json(&["info", s(&path)]);
    let first = &doc["joints"][0];
    assert_eq!(first["gear_ratio"], 10.0);
    assert_eq!(first["motor_coulomb"], serde_json::json!([0.01, -0.01]));
    let armature = first["armature"].as_f64().expect("armature");
    assert!((first["at_joint"]["armature"].as_f64().expect("at joint") - (armature + 1e-2)).abs() < 1e-15, "{first}");
    assert!((first["at_joint"]["viscous"].as_f64().expect("at joint") - 0.9).abs() < 1e-15, "{first}");
    assert_eq!(first["at_joint"]["coulomb"], serde_json::json!([0.1234567891 + 0.1, -0.2 - 0.1]), "{first}");
    let csv = ok(&["info", s(&path), "-f", "csv"]);
    assert!(csv.contains("0.1234567891"), "{csv}");
    assert!(csv.lines().next().expect("header").contains("armature at joint"), "{csv}");
    let table = ok(&["info", s(&path)]);
    assert!(table.contains("gear_ratio") && table.contains("coulomb at joint"), "{table}");
}

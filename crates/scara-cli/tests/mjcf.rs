//! MuJoCo models (MJCF) through the binary: every command reads one as it
//! reads a URDF, detected by its `<mujoco>` root, and a faulty one exits 2
//! with the file and line.

use crate::common;

use common::{floats, ok, ok_json, run, s, temp_file, text};

/// Two bodies, the second with two joints, inertias from geoms through a
/// default class, a site at the tip.
const ARM: &str = r#"<mujoco model="arm">
  <default><geom density="2700"/><joint damping="0.2"/></default>
  <worldbody>
    <body name="upper" pos="0 0 0.3" euler="0 0 30">
      <joint name="shoulder" axis="0 0 1" range="-170 170"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04"/>
      <body name="fore" pos="0.4 0 0">
        <joint name="elbow" axis="0 1 0" pos="0 0 0.05"/>
        <joint name="wrist" axis="1 0 0" ref="10"/>
        <geom type="box" size="0.15 0.03 0.02" pos="0.15 0 0"/>
        <site name="tip" pos="0.3 0 0"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="shoulder" gear="100" ctrlrange="-1.5 1.5"/></actuator>
</mujoco>
"#;

#[test]
fn every_command_reads_a_model_as_the_robot_its_conversion_is() {
    let model = temp_file("arm.xml", ARM);
    let info = ok(&["info", s(&model)]);
    assert!(info.contains("robot: arm (mjcf), 3 degrees of freedom"), "{info}");
    let state = ["--q", "0.1,-0.4,0.7", "--qd", "0.3,0.2,-0.5", "--qdd", "1,-2,0.5"];
    let torques = |path: &str| {
        let mut args = vec!["torques", path];
        args.extend(state);
        floats(&ok_json(&args)["torques"]["rnea"])
    };
    let converted = temp_file("arm_converted.toml", "");
    ok(&["convert", "--to", "toml", s(&model), "-o", s(&converted)]);
    let (from_model, from_toml) = (torques(s(&model)), torques(s(&converted)));
    for (a, b) in from_model.iter().zip(&from_toml) {
        assert!((a - b).abs() < 1e-12, "{from_model:?} {from_toml:?}");
    }
    // The site is a frame the tool can be.
    let tip = ok_json(&["--tool", "tip", "fk", s(&model), "--q", "0,0,0"]);
    assert!(tip.to_string().contains("tip"), "{tip}");
    let check = ok(&["check", s(&model)]);
    assert!(check.trim_end().ends_with("ok"), "{check}");
}

#[test]
fn a_faulty_model_exits_2_at_its_file_and_line() {
    for (name, content, fragment) in [
        ("nan.xml", ARM.replace("pos=\"0.4 0 0\"", "pos=\"0.4 nan 0\""), "body \"fore\""),
        ("free.xml", ARM.replace("<joint name=\"shoulder\"", "<freejoint/><joint name=\"shoulder\""), "freejoint"),
        ("outside.xml", ARM.replace("<worldbody>", "<include file=\"../../etc/passwd\"/><worldbody>"), "outside"),
        ("tendon.xml", ARM.replace("<actuator>", "<tendon><fixed/></tendon><actuator>"), "tendon"),
    ] {
        let path = temp_file(name, content);
        let o = run(&["torques", s(&path)]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        let first = err.lines().next().unwrap_or("");
        assert!(first.starts_with(&format!("error: {}:", s(&path))), "{name}: {first}");
        assert!(err.contains(fragment), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
}

/// The rigid torques of `robot` at a fixed state.
fn rigid_torques(robot: &str, dof: usize) -> Vec<f64> {
    let list = |f: fn(usize) -> f64| (0..dof).map(|i| f(i).to_string()).collect::<Vec<_>>().join(",");
    let (q, qd, qdd) = (list(|i| 0.3 - 0.2 * i as f64), list(|i| 0.5 + 0.1 * i as f64), list(|i| 1.0 - 0.4 * i as f64));
    let args = ["torques", robot, "--method", "rnea", "--no-friction", "--q", &q, "--qd", &qd, "--qdd", &qdd];
    floats(&ok_json(&args)["torques"]["rnea"])
}

#[test]
fn convert_to_mjcf_writes_a_model_every_command_reads_as_the_robot() {
    let model = temp_file("arm_to_export.xml", ARM);
    for (robot, dof) in [(common::example("scara.toml"), 3), (common::example("gripper.urdf"), 4), (model, 3)] {
        let out =
            temp_file(&format!("exported_{dof}_{}.xml", robot.file_stem().and_then(|n| n.to_str()).unwrap_or("")), "");
        let o = run(&["convert", s(&robot), "--to", "mjcf", "-o", s(&out)]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        assert!(o.stdout.is_empty());
        let written = std::fs::read_to_string(&out).expect("written");
        assert!(written.starts_with("<?xml") && written.trim_end().ends_with("</mujoco>"), "{written}");
        assert!(written.contains("<!-- written by scara-cli convert -->"), "{written}");
        let (a, b) = (rigid_torques(s(&robot), dof), rigid_torques(s(&out), dof));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-10 * (1.0 + x.abs()), "{a:?} vs {b:?}\n{written}");
        }
        // To stdout, the same text.
        assert_eq!(ok(&["convert", s(&robot), "--to", "mjcf"]), written);
    }
}

#[test]
fn convert_to_mjcf_warns_and_never_leaves_a_half_written_model() {
    // What MJCF cannot say is said on stderr, and the model is written all the same.
    let puma = common::example("puma560.toml");
    let out = temp_file("puma_exported.xml", "");
    let o = run(&["convert", s(&puma), "--to", "mjcf", "-o", s(&out)]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(err.contains("warning: MuJoCo refuses inertias that break the triangle inequality"), "{err}");
    assert!(std::fs::read_to_string(&out).expect("written").contains("<mujoco model=\"puma560\">"));
    // A faulty robot: exit 2, and the file of -o as it was.
    let faulty = temp_file("faulty_to_export.xml", ARM.replace("pos=\"0.4 0 0\"", "pos=\"0.4 nan 0\""));
    let folder = common::fresh_dir("half_written");
    let kept = folder.join("kept.xml");
    std::fs::write(&kept, "<!-- a model of mine -->").expect("a model");
    let o = run(&["convert", s(&faulty), "--to", "mjcf", "-o", s(&kept)]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("nan"), "{}", text(&o.stderr));
    assert_eq!(std::fs::read_to_string(&kept).expect("kept"), "<!-- a model of mine -->");
    assert!(common::leftovers(&folder).is_empty(), "{:?}", common::leftovers(&folder));
    // The output may not be the robot it is read from.
    let model = temp_file("self_export.xml", ARM);
    let o = run(&["convert", s(&model), "--to", "mjcf", "-o", s(&model)]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("the robot file"), "{}", text(&o.stderr));
    assert_eq!(std::fs::read_to_string(&model).expect("kept"), ARM);
    // A full disk: exit 2, told.
    #[cfg(unix)]
    {
        let o = run(&["convert", s(&puma), "--to", "mjcf", "-o", "/dev/full"]);
        assert_eq!(o.status.code(), Some(2));
        assert!(text(&o.stderr).contains("cannot write the output to /dev/full"), "{}", text(&o.stderr));
    }
}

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

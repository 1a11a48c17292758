//! `scara-cli codegen`, run as a user runs it: the code it writes compiles
//! and gives the torques `torques` prints, the same robot gives the same
//! bytes, and bad input leaves the folder as it was.

use crate::common;

use std::path::Path;
use std::process::Command;

use common::{example, floats, fresh_dir, leftovers, ok, ok_json, run, s, text};

/// Runs and expects exit 2 with every fragment on stderr.
fn refused(args: &[&str], fragments: &[&str]) {
    let o = run(args);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}\nstderr: {err}");
    for f in fragments {
        assert!(err.contains(f), "{f:?} not in:\n{err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

fn files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("list")
        .map(|e| e.expect("an entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// The torques the generated C's rnea gives at (q, q̇, q̈) for the robot as
/// `options` load it, beside those `torques` prints with the same options.
fn generated_and_printed(label: &str, robot: &Path, options: &[&str], state: [&str; 3]) -> (Vec<f64>, Vec<f64>) {
    let dir = fresh_dir(label);
    let mut args = vec!["codegen", s(robot), "--lang", "c", "--name", "robot", "-o", s(&dir)];
    args.extend(options);
    ok(&args);
    let [q, qd, qdd] = state;
    let main = format!(
        "#include <stdio.h>\n#include \"robot.h\"\nint main(void) {{\n\
         const double q[] = {{{q}}}, qd[] = {{{qd}}}, qdd[] = {{{qdd}}};\n\
         double tau[ROBOT_DOF];\n robot_rnea(q, qd, qdd, tau);\n\
         for (int i = 0; i < ROBOT_DOF; i++) printf(\"%.17g\\n\", tau[i]);\n return 0;\n}}\n"
    );
    std::fs::write(dir.join("main.c"), main).expect("main.c");
    let program = dir.join("torques");
    let cc = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-o"])
        .arg(&program)
        .arg(dir.join("main.c"))
        .arg(dir.join("robot.c"))
        .arg("-lm")
        .output()
        .expect("cc runs");
    assert!(cc.status.success(), "{}", text(&cc.stderr));
    let printed = Command::new(&program).output().expect("the program runs");
    let generated = text(&printed.stdout).lines().map(|l| l.parse().expect("a number")).collect();
    let mut args = vec!["torques", s(robot), "--q", q, "--qd", qd, "--qdd", qdd, "--method", "rnea"];
    args.extend(options);
    let report = ok_json(&args);
    (generated, floats(&report["torques"]["rnea"]))
}

fn assert_close(generated: &[f64], want: &[f64]) {
    assert_eq!(generated.len(), want.len());
    let scale = want.iter().fold(1.0f64, |m, w| m.max(w.abs()));
    for (g, w) in generated.iter().zip(want) {
        assert!((g - w).abs() <= 1e-12 * scale, "{generated:?} against {want:?}");
    }
}

#[test]
fn c_gives_the_torques_the_cli_prints() {
    let dir = fresh_dir("seed");
    let out = ok(&["codegen", s(&example("scara.toml")), "--lang", "c", "-o", s(&dir)]);
    // The name is the robot's, "scara-3axis", made an identifier.
    assert_eq!(files(&dir), ["scara_3axis.c", "scara_3axis.h"]);
    assert!(out.contains("scara_3axis.h") && out.contains("scara_3axis.c"), "{out}");
    let header = std::fs::read_to_string(dir.join("scara_3axis.h")).expect("the header");
    assert!(header.contains("#define SCARA_3AXIS_DOF 3"), "{header}");
    let (generated, want) = generated_and_printed(
        "seed-torques",
        &example("scara.toml"),
        &[],
        ["0.3,-1.1,0.2", "0.5,-0.25,0.125", "1,-2,0.5"],
    );
    assert_close(&generated, &want);
}

/// `--tool` and `--payload` load the robot for codegen as for every command.
#[test]
fn the_tool_and_payload_of_the_command_line() {
    let robot = example("gripper.urdf");
    let state = ["0.3,-1.1,0.02,0.01", "0.5,-0.25,0.1,0.2", "1,-2,0.5,0.3"];
    let loaded = generated_and_printed("plain", &robot, &[], state);
    let options = ["--tool", "palm", "--payload", "1.5@0.01,0,0.05"];
    let (generated, want) = generated_and_printed("payload", &robot, &options, state);
    assert_close(&generated, &want);
    assert!(loaded.0.iter().zip(&generated).any(|(a, b)| (a - b).abs() > 1e-3), "the payload changed nothing");
}

#[test]
fn the_same_robot_gives_the_same_bytes() {
    let (first, second) = (fresh_dir("first"), fresh_dir("second"));
    for dir in [&first, &second] {
        ok(&["codegen", s(&example("gripper.urdf")), "--lang", "rust", "--name", "gripper", "-o", s(dir)]);
    }
    let read = |dir: &Path| std::fs::read(dir.join("gripper.rs")).expect("the module");
    assert_eq!(read(&first), read(&second));
}

#[test]
fn functions_friction_and_stats_as_asked() {
    let dir = fresh_dir("options");
    let robot = example("arm_mdh.toml");
    let stats = ok(&[
        "codegen",
        s(&robot),
        "--lang",
        "c",
        "--name",
        "arm",
        "--scalar",
        "f32",
        "--functions",
        "gravity, rnea",
        "--stats",
        "-o",
        s(&dir),
    ]);
    let rows: Vec<&str> = stats.lines().filter(|l| l.starts_with("rnea") || l.starts_with("gravity")).collect();
    assert_eq!(rows.len(), 2, "{stats}");
    let c = std::fs::read_to_string(dir.join("arm.c")).expect("arm.c");
    assert!(c.contains("void arm_rnea(const float q[ARM_DOF]") && c.contains("sinf(") && !c.contains("arm_fk"), "{c}");
    // The arm's joints have Coulomb friction: a selection on each speed, gone without friction.
    assert!(c.contains("qd[0] > 0.0f"), "{c}");
    ok(&["codegen", s(&robot), "--lang", "c", "--name", "arm", "--no-friction", "-o", s(&dir)]);
    let frictionless = std::fs::read_to_string(dir.join("arm.c")).expect("arm.c");
    assert!(!frictionless.contains("> 0.0 ?") && frictionless.contains("arm_fk"), "{frictionless}");
    let json = ok_json(&["codegen", s(&robot), "--lang", "rust", "--stats", "-o", s(&dir)]);
    let operations = json["operations"].as_array().expect("operations");
    assert_eq!(operations.len(), 7);
    let csv = ok(&["codegen", s(&robot), "--lang", "rust", "--name", "arm", "-f", "csv", "-o", s(&dir)]);
    assert_eq!(csv.lines().collect::<Vec<_>>(), ["file", s(&dir.join("arm.rs"))], "{csv}");
    let totals = |o: &serde_json::Value| (o["total"].as_u64().unwrap_or(0), o["unfolded_total"].as_u64().unwrap_or(0));
    assert!(operations.iter().map(totals).all(|(total, unfolded)| 0 < total && total < unfolded), "{json}");
}

#[test]
fn bad_input_leaves_the_folder_as_it_was() {
    let dir = fresh_dir("hostile");
    let robot = example("scara.toml");
    let r = s(&robot);
    std::fs::write(dir.join("robot.h"), "old").expect("a file");
    let d = s(&dir);
    refused(
        &["codegen", r, "--lang", "c", "--name", "robot", "--functions", "rnea,inverse", "-o", d],
        &["unknown function `inverse`", "rnea, gravity, mass_matrix, forward_dynamics, rnea_derivatives, fk, jacobian"],
    );
    refused(&["codegen", r, "--lang", "c", "--functions", "", "-o", d], &["no function to generate"]);
    refused(&["codegen", r, "--lang", "c", "--functions", "rnea,,fk", "-o", d], &["rnea,,fk", "empty entry"]);
    refused(&["codegen", r, "--lang", "c", "--name", "my-robot", "-o", d], &["`my-robot`", "C identifier"]);
    refused(&["codegen", r, "--lang", "c", "--name", "2dof", "-o", d], &["`2dof`", "not a digit"]);
    refused(&["codegen", r, "--lang", "c", "--name", "", "-o", d], &["empty"]);
    refused(&["codegen", r, "--lang", "rust", "--name", "match", "-o", d], &["Rust keyword"]);
    refused(&["codegen", r, "--lang", "c", "--name", "robot\u{1b}[2J", "-o", d], &["\\u{1b}"]);
    refused(&["codegen", r, "--lang", "c"], &["-o DIR"]);
    refused(&["codegen", r, "--lang", "c", "-o", "-"], &["-o DIR"]);
    refused(&["codegen", r, "--lang", "c", "-o", s(&dir.join("robot.h"))], &["is a file, not a folder"]);
    refused(&["codegen", s(&dir.join("missing.toml")), "--lang", "c", "-o", d], &["missing.toml"]);
    refused(&["codegen", r, "--lang", "fortran", "-o", d], &["fortran"]);
    // One file that cannot be replaced: neither is written.
    let read_only = dir.join("robot.c");
    std::fs::write(&read_only, "kept").expect("a file");
    let mut permissions = std::fs::metadata(&read_only).expect("metadata").permissions();
    permissions.set_readonly(true);
    std::fs::set_permissions(&read_only, permissions).expect("read-only");
    refused(&["codegen", r, "--lang", "c", "--name", "robot", "-o", d], &["robot.c", "read-only"]);
    assert_eq!(std::fs::read_to_string(dir.join("robot.h")).expect("robot.h"), "old");
    assert_eq!(std::fs::read_to_string(&read_only).expect("robot.c"), "kept");
    assert_eq!(files(&dir), ["robot.c", "robot.h"]);
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
    // A folder where a file goes, and the robot file itself as an output.
    std::fs::create_dir(dir.join("folder.c")).expect("a folder");
    refused(&["codegen", r, "--lang", "c", "--name", "folder", "-o", d], &["folder.c"]);
    assert!(!dir.join("folder.h").exists());
    let inside = dir.join("inside.c");
    std::fs::copy(&robot, &inside).expect("the robot, named as an output");
    refused(&["codegen", s(&inside), "--lang", "c", "--name", "inside", "-o", d], &["is the robot file"]);
    assert_eq!(std::fs::read(&inside).expect("kept"), std::fs::read(&robot).expect("the robot"));
    assert!(!dir.join("inside.h").exists() && leftovers(&dir).is_empty());
}

#[test]
fn a_missing_folder_is_made() {
    let dir = fresh_dir("made").join("firmware").join("generated");
    ok(&["codegen", s(&example("puma560.toml")), "--lang", "rust", "-o", s(&dir)]);
    assert_eq!(files(&dir), ["puma560.rs"]);
}

/// Names that would end a comment or start one, in both languages: the
/// code still compiles, as strictly as ever, and says what it was given.
#[test]
fn names_cannot_break_out_of_comments() {
    let dir = fresh_dir("names");
    let robot = common::temp_file(
        "comments.toml",
        r#"name = "a */ int oops; /* ??/"
[[joints]]
name = "x */ #error broken /*"
a = 1.0
mass = 1.0
[[joints]]
name = "y // }\\"
type = "prismatic"
mass = 0.5
"#,
    );
    ok(&["codegen", s(&robot), "--lang", "c", "--name", "robot", "-o", s(&dir)]);
    ok(&["codegen", s(&robot), "--lang", "rust", "--name", "robot", "-o", s(&dir)]);
    let cc = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c", "-o"])
        .arg(dir.join("robot.o"))
        .arg(dir.join("robot.c"))
        .output()
        .expect("cc runs");
    assert!(cc.status.success(), "{}", text(&cc.stderr));
    std::fs::write(dir.join("lib.rs"), "#![no_std]\n#[path = \"robot.rs\"]\npub mod robot;\n").expect("lib.rs");
    let rustc = Command::new("rustc")
        .args(["--edition=2021", "--crate-type=lib", "-D", "warnings", "--emit=metadata", "--out-dir"])
        .arg(&dir)
        .arg(dir.join("lib.rs"))
        .output()
        .expect("rustc runs");
    assert!(rustc.status.success(), "{}", text(&rustc.stderr));
    let c = std::fs::read_to_string(dir.join("robot.c")).expect("robot.c");
    assert!(c.contains("\"x * / #error broken / *\"") && !c.contains("oops; /*"), "{c}");
}

/// f32 code of numbers f32 cannot hold is refused, and nothing is written.
#[test]
fn f32_beyond_its_range_is_refused() {
    let dir = fresh_dir("beyond");
    let robot =
        common::temp_file("heavy.toml", "name = \"heavy\"\n[[joints]]\na = 1.0\nmass = 1e30\ncom = [1e10, 0, 0]\n");
    refused(&["codegen", s(&robot), "--lang", "c", "--scalar", "f32", "-o", s(&dir)], &["exceed f32", "generate f64"]);
    assert!(files(&dir).is_empty());
    ok(&["codegen", s(&robot), "--lang", "c", "-o", s(&dir)]);
}

/// A URDF's rounded quarter turn (1.5708 for π/2) is told on stderr with
/// what exact turns would save, the code still written; a robot whose
/// turns are exact is told nothing.
#[test]
fn rounded_quarter_turns_are_told() {
    let urdf = |quarter: &str| {
        format!(
            "<robot name=\"bent\"><link name=\"base\"/>\
             <link name=\"upper\"><inertial><origin xyz=\"0.1 0.02 0\"/><mass value=\"2\"/>\
             <inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\
             <link name=\"fore\"><inertial><origin xyz=\"0.2 0 0.01\"/><mass value=\"1\"/>\
             <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\
             <joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/><child link=\"upper\"/>\
             <axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"2\"/></joint>\
             <joint name=\"elbow\" type=\"revolute\"><parent link=\"upper\"/><child link=\"fore\"/>\
             <origin xyz=\"0.3 0 0\" rpy=\"{quarter} 0 0\"/>\
             <axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"2\"/></joint></robot>"
        )
    };
    let dir = fresh_dir("quarter");
    let rounded = common::temp_file("rounded.urdf", urdf("1.5708"));
    let o = run(&["codegen", s(&rounded), "--lang", "c", "--functions", "mass_matrix", "-o", s(&dir)]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert_eq!(files(&dir), ["bent.c", "bent.h"]);
    let exact = common::temp_file("exact.urdf", urdf(&std::f64::consts::FRAC_PI_2.to_string()));
    let o = run(&["codegen", s(&exact), "--lang", "rust", "-o", s(&dir)]);
    assert_eq!((o.status.code(), text(&o.stderr)), (Some(0), String::new()));
    // The figures are those --stats gives each file.
    let total = |robot: &Path| {
        let stats =
            ok_json(&["codegen", s(robot), "--lang", "c", "--functions", "mass_matrix", "--stats", "-o", s(&dir)]);
        stats["operations"][0]["total"].as_u64().expect("a total")
    };
    let saving = format!("mass_matrix {} instead of {}", total(&exact), total(&rounded));
    for said in ["warning: the origin of joint \"elbow\" turns within 3.7e-6 rad of a multiple of 90°", &saving] {
        assert!(err.contains(said), "{said:?} not in:\n{err}");
    }
}

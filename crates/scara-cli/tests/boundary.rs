//! The command line at the boundary: hostile, huge and odd inputs give a
//! clear error and exit 2 (or a failed check, exit 1), never NaN torques
//! with exit 0, a hang, an abort or a backtrace.

use crate::common;

use std::process::Output;
use std::time::{Duration, Instant};

use common::*;

fn stderr(o: &Output) -> String {
    text(&o.stderr)
}

/// Runs and expects `code`, a one-or-more-line message on stderr without a
/// Rust panic or backtrace, returning stderr.
fn fails(args: &[&str], code: i32) -> String {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{args:?}\nstdout: {}\nstderr: {err}", text(&o.stdout));
    assert!(err.contains("error") || err.contains("check failed"), "{args:?}: no message: {err}");
    assert!(!err.contains("panicked") && !err.contains("RUST_BACKTRACE"), "{args:?}: {err}");
    err
}

/// A serial chain of `n` revolute joints with unit links.
fn chain(n: usize) -> String {
    let mut s = format!("name = \"chain{n}\"\nconvention = \"dh\"\n");
    for i in 0..n {
        let alpha = if i % 2 == 1 { std::f64::consts::FRAC_PI_2 } else { 0.0 };
        s.push_str(&format!(
            "\n[[joints]]\nname = \"j{i}\"\ntype = \"revolute\"\ntheta = 0\nd = 0.0\na = 0.1\nalpha = {alpha}\n\
             mass = 1.0\ncom = [0.05, 0, 0]\ninertia = [0.01, 0.01, 0.01, 0, 0, 0]\n"
        ));
    }
    s
}

/// The example arm with its first link made 1e300 kg, its centre of mass 1e5 m out.
fn heavy() -> std::path::PathBuf {
    let arm = std::fs::read_to_string(example("arm_mdh.toml")).expect("the example");
    let heavy =
        arm.replacen("mass = 2.0", "mass = 1e300", 1).replacen("com = [0.0, 0.0, -0.1]", "com = [1e5, 0.0, -0.1]", 1);
    assert_ne!(arm, heavy);
    temp_file("heavy.toml", heavy)
}

#[test]
fn overflowing_states_are_an_error_naming_joint_and_quantity() {
    let scara = example("scara.toml");
    for method in ["rnea", "lagrange", "closed-form", "all"] {
        for format in ["table", "json", "csv"] {
            // At q₂ = 0.5 rad the centripetal torques, ~ sin q₂ q̇², overflow by every method.
            let args = [
                "torques",
                s(&scara),
                "--q",
                "0,0.5,0.5",
                "--qd",
                "1e155,1e155,1e155",
                "--method",
                method,
                "-f",
                format,
            ];
            let o = run(&args);
            assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
            assert!(o.stdout.is_empty(), "{args:?}: no torques are printed");
            assert!(stderr(&o).contains("error: joint \"j"), "{}", stderr(&o));
            assert!(stderr(&o).contains("\": tau is not a finite number"), "{}", stderr(&o));
        }
    }
    // Without a file: the seed, q̈ = 1e308 overflows τ = D q̈.
    fails(&["torques", "--qdd", "1e308,1e308,1e308"], 2);
    // Terms, kinematics at 1e308 rad stay finite (sin and cos are bounded); h(q, q̇) does not.
    let err = fails(&["terms", s(&scara), "--qd", "1e200,1,1"], 2);
    assert!(err.contains("velocity terms is not a finite number"), "{err}");
    ok(&["fk", s(&scara), "--q", "1e308,-1e308,1e308"]);
    ok(&["jacobian", s(&scara), "--q", "1e308,-1e308,1e300"]);
}

#[test]
fn overflowing_parameters_are_an_error_not_nan_torques() {
    let heavy = heavy();
    let path = s(&heavy);
    for args in [
        vec!["torques", path],
        vec!["torques", path, "--method", "rnea"],
        vec!["torques", path, "--method", "lagrange"],
        vec!["simulate", path],
        vec!["simulate", path, "--forward"],
        vec!["simulate", path, "--forward", "--integrator", "dopri"],
        vec!["terms", path],
        vec!["terms", path, "--method", "lagrange"],
    ] {
        let err = fails(&args, 2);
        assert!(err.contains("joint \"base_yaw\"") && err.contains("is not a finite number"), "{args:?}: {err}");
        assert!(!err.contains("singular"), "{args:?}: an overflow is not a singular mass matrix: {err}");
    }
    let err = fails(&["simulate", path, "--forward"], 2);
    assert!(err.contains("mass matrix is not a finite number"), "{err}");
}

#[test]
fn check_fails_on_a_robot_whose_torques_are_not_finite() {
    let heavy = heavy();
    // Torques that overflow are bad input, exit 2 as for torques, after the report.
    let o = run(&["check", s(&heavy)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(text(&o.stdout).contains("FAILED") && !text(&o.stdout).contains("pass"), "{}", text(&o.stdout));
    assert!(stderr(&o).contains("error: at the test state q = ["), "{}", stderr(&o));
    assert!(stderr(&o).contains("joint \"base_yaw\": tau is not a finite number"), "{}", stderr(&o));
    let j = run(&["check", s(&heavy), "-f", "json"]);
    let doc: serde_json::Value = serde_json::from_slice(&j.stdout).expect("JSON");
    assert_eq!(doc["passed"], false);
}

#[test]
fn a_prescribed_run_that_overflows_stops_at_the_time_it_does() {
    // q̈ = 1e300: finite at t = 0, q̇² overflows from the next sample on.
    let err = fails(&["simulate", "--qdd", "1e300,0,0"], 2);
    assert!(err.contains("at t = 0.001 s: joint \"j1\""), "{err}");
}

#[test]
fn a_diverging_forward_simulation_exits_2_with_time_and_step() {
    let stiff = chain(1)
        .replace("inertia = [0.01, 0.01, 0.01, 0, 0, 0]", "inertia = [0.01, 0.01, 0.01, 0, 0, 0]\nviscous = 1e10");
    let path = temp_file("stiff.toml", stiff);
    for integrator in ["rk4", "euler"] {
        let err = fails(&["simulate", s(&path), "--forward", "--qd", "1", "--integrator", integrator], 2);
        assert!(err.contains("the simulation diverged at t = 0.0") && err.contains("with a step of 0.001 s"), "{err}");
    }
    // The adaptive integrator neither diverges nor runs for hours: it stops, its steps bounded
    // (tests/numbers.rs runs into the step budget).
    let start = Instant::now();
    let err = fails(&["simulate", s(&path), "--forward", "--qd", "1", "--integrator", "dopri"], 2);
    assert!(err.contains("tolerances cannot be met") || err.contains("the problem is stiff"), "{err}");
    assert!(start.elapsed() < Duration::from_secs(60), "{:?}", start.elapsed());
}

#[test]
fn bad_numbers_on_the_command_line_are_refused() {
    let scara = example("scara.toml");
    let bad = [
        "nan",
        "NaN",
        "-nan",
        "inf",
        "-inf",
        "infinity",
        "+Infinity",
        "1e999",
        "-1e999",
        "\u{2212}1",
        "1e",
        "0x10",
        "1_0",
        "--",
        "\u{0661}",
        "\u{ff11}",
        "1.2.3",
        "e5",
        "true",
        "1;2",
    ];
    for item in bad {
        for flag in ["--q", "--qd", "--qdd"] {
            let list = format!("{item},0,0");
            let err = fails(&["torques", s(&scara), flag, &list], 2);
            assert!(err.contains(&format!("{flag}: `")), "{flag} {list}: {err}");
        }
    }
    // Control characters are never echoed raw: they could clear or retitle a terminal.
    for hostile in ["\u{1b}[2J", "\u{1b}]0;owned\u{7}", "1\r0", "\u{9b}31m"] {
        for args in [
            vec!["torques", "--q", hostile],
            vec!["simulate", "--forward", "--torque", hostile],
            vec!["jacobian", s(&scara), "--frame", hostile],
            vec!["simulate", "--plot", hostile],
        ] {
            let err = fails(&args, 2);
            assert!(!err.chars().any(|c| c.is_control() && c != '\n'), "{args:?}: {err:?}");
            assert!(err.contains("\\u{"), "{args:?}: escaped: {err:?}");
        }
    }
    // Too few or too many: empty, 60 000 entries (an argument may hold 128 KiB); a lone comma is an empty entry.
    let many = vec!["0"; 60_000].join(",");
    for list in ["", "0,0", "0,0,0,0", many.as_str()] {
        let err = fails(&["torques", s(&scara), "--q", list], 2);
        assert!(err.contains("but robot \"scara-3axis\" has 3 joints"), "{err}");
    }
    let err = fails(&["torques", s(&scara), "--q", ","], 2);
    assert!(err.contains("an empty entry between commas"), "{err}");
    // Odd but good numbers stay good.
    ok(&["torques", s(&scara), "--q=-0,+0,0.0", "--qd", "1e-320,-1e-300,5E-1"]);
    for (flag, value) in [
        ("--dt", "nan"),
        ("--dt", "inf"),
        ("--dt", "0"),
        ("--dt", "-0"),
        ("--dt", "-1"),
        ("--dt", "1e-300"),
        ("--dt", "abc"),
        ("--duration", "nan"),
        ("--duration", "inf"),
        ("--duration", "-1"),
        ("--duration", "1e300"),
        ("--duration", "1e5"),
    ] {
        let err = fails(&["simulate", flag, value], 2);
        assert!(err.len() < 400, "{flag} {value}: a short message: {err}");
    }
    for (flag, value) in [("--kp", "nan"), ("--kd", "inf"), ("--kp", "1e999"), ("--kd", "1,2")] {
        fails(&["simulate", "--forward", "--torque", "computed", flag, value], 2);
    }
    for (flag, value) in [("--rtol", "nan"), ("--atol", "inf"), ("--rtol", "-5"), ("--atol", "0")] {
        fails(&["simulate", "--forward", "--integrator", "dopri", flag, value], 2);
    }
    // Steps of 1e300 s: every integrator and the prescribed run stop with the time, in short.
    for args in [
        vec!["simulate", "--dt", "1e300", "--duration", "1e300"],
        vec!["simulate", "--forward", "--dt", "1e300", "--duration", "1e300"],
        vec!["simulate", "--forward", "--integrator", "euler", "--dt", "1e300", "--duration", "1e300"],
        vec!["simulate", "--forward", "--integrator", "dopri", "--dt", "1e300", "--duration", "1e300"],
    ] {
        let err = fails(&args, 2);
        let stopped = ["diverged", "reached only t = "].iter().any(|said| err.contains(said));
        assert!(err.contains(" s: joint \"j") || stopped, "{args:?}: {err}");
        assert!(!err.contains("singular") && err.len() < 300, "{args:?}: {err}");
    }
    ok(&["simulate", "--duration", "1e-320"]);
    fails(&["simulate", "--forward", "--torque", "constant:1e308,1e308,1e308"], 2);
    fails(&["simulate", "--forward", "--torque", "computed", "--kp", "1e308", "--kd", "1e308"], 2);
    fails(&["simulate", "--forward", "--torque", "constant:nan,0,0"], 2);
    fails(&["simulate", "--forward", "--torque", "constant:1e999,0,0"], 2);
}

#[test]
fn flags_that_do_not_apply_are_refused() {
    let scara = example("scara.toml");
    let robot = s(&scara);
    for args in [
        vec!["simulate", "--kp", "abc", "--kd", "xyz", "--rtol", "-5"],
        vec!["simulate", "--kp", "10"],
        vec!["simulate", "--torque", "zero"],
        vec!["simulate", "--integrator", "rk4"],
        vec!["simulate", "--rtol", "1e-6"],
        vec!["simulate", "--atol", "1e-6"],
        vec!["simulate", "--forward", "--kp", "10"],
        vec!["simulate", "--forward", "--torque", "zero", "--kd", "1"],
        vec!["simulate", "--forward", "--rtol", "1e-6"],
        vec!["simulate", "--forward", "--integrator", "rk4", "--atol", "1e-6"],
        vec!["simulate", "--forward", "--qdd", "1,1,1"],
        vec!["simulate", "--deg"],
        vec!["torques", "--deg"],
        vec!["fk", robot, "--qd", "1,2,3"],
        vec!["fk", robot, "--deg"],
        vec!["jacobian", robot, "--qdd", "1,2,3"],
        vec!["terms", robot, "--qdd", "1,2,3"],
        vec!["terms", robot, "--deg"],
        vec!["convert", robot, "--to", "urdf", "-f", "json"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?} is refused: {}", text(&o.stdout));
        assert!(o.stdout.is_empty(), "{args:?}");
        assert!(!stderr(&o).is_empty());
    }
    // The same flags where they apply.
    for args in [
        vec!["simulate", "--forward", "--torque", "computed", "--kp", "10", "--kd", "2", "--duration", "0.01"],
        vec![
            "simulate",
            "--forward",
            "--integrator",
            "dopri",
            "--rtol",
            "1e-6",
            "--atol",
            "1e-8",
            "--duration",
            "0.01",
        ],
        vec!["simulate", "--deg", "--q", "10,20,0.1", "--duration", "0.01"],
        vec!["torques", "--deg", "--q", "90,0,0"],
        vec!["fk", robot, "--deg", "--q", "90,0,0"],
        vec!["terms", robot, "--deg", "--qd", "90,0,0"],
        vec!["info", robot, "-f", "json"],
    ] {
        ok(&args);
    }
}

#[cfg(unix)]
#[test]
fn a_write_to_a_full_disk_is_told_and_exits_2() {
    let scara = example("scara.toml");
    let full = || std::fs::OpenOptions::new().write(true).open("/dev/full").expect("/dev/full");
    for args in [
        vec!["torques"],
        vec!["torques", "-f", "json"],
        vec!["info", s(&scara)],
        vec!["check", s(&scara)],
        vec!["simulate", "-f", "csv"],
        vec!["convert", s(&scara), "--to", "urdf"],
    ] {
        let o = bin().args(&args).stdout(full()).output().expect("runs");
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert_eq!(err.lines().last(), Some("error: cannot write the output: No space left on device"), "{args:?}");
    }
    let err = fails(&["convert", s(&scara), "--to", "toml", "-o", "/dev/full"], 2);
    assert!(err.contains("cannot write the output to /dev/full: No space left on device"), "{err}");
    for ext in ["svg", "png"] {
        let link = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("full-{}.{ext}", std::process::id()));
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink("/dev/full", &link).expect("a symlink");
        let err = fails(&["simulate", "--plot", s(&link), "-f", "json"], 2);
        assert!(err.contains("cannot write the plot") && err.contains("No space left on device"), "{err}");
        assert!(!err.contains("os error"), "{err}");
        let _ = std::fs::remove_file(&link);
    }
}

#[test]
fn a_simulation_too_large_to_hold_is_refused_before_it_allocates() {
    let start = Instant::now();
    let err = fails(&["simulate", "--duration", "20000"], 2);
    assert!(err.contains("GB held in memory, more than the 2 GiB a run may hold"), "{err}");
    let err = fails(&["simulate", "--forward", "--duration", "1e4", "--dt", "1e-3"], 2);
    assert!(err.contains("held in memory"), "{err}");
    assert!(start.elapsed() < Duration::from_secs(10), "refused before the run");
}

#[test]
fn euler_lagrange_is_left_out_past_its_budget_with_a_note() {
    // One state of a 30-joint robot (the PR2's count) is 8·10⁵ of work: run, whatever the joint count.
    let thirty = temp_file("chain30.toml", chain(30));
    let path = s(&thirty);
    let note = "note: Euler-Lagrange left out, RNEA alone";
    let o = run(&["torques", path, "-f", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains(note), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(doc["methods"], serde_json::json!(["rnea", "lagrange"]));
    ok(&["torques", path, "--method", "lagrange"]);
    ok(&["terms", path]);
    // 1,001 samples of it are past the budget: left out of a run with a note.
    let o = run(&["simulate", path, "-f", "json", "--duration", "1", "--method", "all"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains(note), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(doc["methods"], serde_json::json!(["rnea"]));
    // At 128 joints one state is past it: refused by name, left out of check with a note.
    let big = temp_file("chain128_lagrange.toml", chain(128));
    let path = s(&big);
    let err = fails(&["torques", path, "--method", "lagrange"], 2);
    assert!(err.contains("at 128 joints that is 2.7e8 of work, past scara's limit"), "{err}");
    let err = fails(&["terms", path], 2);
    assert!(err.contains("past scara's limit"), "{err}");
    // check: RNEA and CRBA alone, the note not a warning (--strict passes).
    let o = run(&["check", path, "--strict"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains(note) && !text(&o.stdout).contains("RNEA = Euler-Lagrange"));
    // At the capacity, every command's cost is bounded: seconds, not minutes.
    let huge = temp_file("chain128.toml", chain(128));
    let start = Instant::now();
    ok(&["check", s(&huge)]);
    ok(&["torques", s(&huge)]);
    ok(&["simulate", s(&huge), "--duration", "0.1"]);
    assert!(start.elapsed() < Duration::from_secs(60), "{:?}", start.elapsed());
}

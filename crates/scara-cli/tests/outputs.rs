//! What a command writes: `-o` (a file, or `-` for standard output),
//! `--plot`, and what is left of them when the command fails or is
//! interrupted: a command's outputs are put in place together or not at all,
//! never over one of its inputs or a read-only file.

#![cfg(unix)]

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use common::{bin, example, fresh_dir, leftovers, s, text};

/// Runs the binary in `dir` and returns its output.
fn cli(args: &[&str], dir: &Path) -> Output {
    bin().args(args).current_dir(dir).output().expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    text(&o.stderr)
}

/// A copy of the example `name` in `dir`.
fn copy_example(name: &str, dir: &Path) -> PathBuf {
    let to = dir.join(name);
    std::fs::copy(example(name), &to).expect("a copy");
    to
}

#[test]
fn dash_is_standard_output() {
    let dir = fresh_dir("dash-output");
    let robot = example("scara.toml");
    let printed = text(&cli(&["info", s(&robot)], &dir).stdout);
    let o = cli(&["info", s(&robot), "-o", "-"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(text(&o.stdout), printed);
    // Streamed torques too.
    std::fs::write(
        dir.join("states.csv"),
        "q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3\n0,0,0,0,0,0,0,0,0\n0.1,0.2,0.05,0,0,0,1,1,1\n",
    )
    .expect("states");
    let o = cli(&["torques", s(&robot), "--states", "states.csv", "-f", "csv", "-o", "-"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(text(&o.stdout).lines().count(), 3, "{}", text(&o.stdout));
    assert!(!dir.join("-").exists(), "a file named - was created");
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
}

#[test]
fn an_output_that_names_an_input_is_refused_before_anything_is_written() {
    let dir = fresh_dir("output-is-input");
    let robot = copy_example("scara.toml", &dir);
    let original = std::fs::read(&robot).expect("the robot");
    std::fs::write(
        dir.join("states.csv"),
        "q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3\n0,0,0,0,0,0,0,0,0\n",
    )
    .expect("states");
    std::fs::write(dir.join("motion.csv"), "t,q_j1,q_j2,q_j3\n0,0,0,0\n0.1,0.1,0.1,0.01\n").expect("motion");
    std::fs::write(dir.join("data.csv"), "t,q_j1,q_j2,q_j3,tau_j1,tau_j2,tau_j3\n0,0,0,0,0,0,0\n").expect("data");
    std::os::unix::fs::symlink("scara.toml", dir.join("link.toml")).expect("a link");
    std::fs::hard_link(&robot, dir.join("hard.svg")).expect("a hard link");
    let cases: [(&[&str], &str); 8] = [
        (&["info", "scara.toml", "-o", "scara.toml"], "the robot file"),
        (&["convert", "scara.toml", "--to", "toml", "-o", "./sub/../link.toml"], "the robot file"),
        (&["fk", "link.toml", "-o", "hard.svg"], "the robot file"),
        (&["check", "scara.toml", "-o", "hard.svg"], "the robot file"),
        (&["torques", "scara.toml", "--states", "states.csv", "-o", "states.csv"], "the --states file"),
        (&["simulate", "scara.toml", "--motion", "motion.csv", "-o", "motion.csv"], "the --motion file"),
        (&["simulate", "scara.toml", "--plot", "hard.svg"], "the robot file"),
        (&["identify", "scara.toml", "data.csv", "-o", "data.csv"], "the recording"),
    ];
    std::fs::create_dir(dir.join("sub")).expect("a folder");
    for (args, what) in cases {
        let before: Vec<Vec<u8>> =
            ["states.csv", "motion.csv", "data.csv"].iter().map(|f| std::fs::read(dir.join(f)).unwrap()).collect();
        let o = cli(args, &dir);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let message = stderr(&o);
        assert!(message.contains(what) && message.contains("replace an input"), "{args:?}: {message}");
        // Both files named: the output as given, the input as given.
        let output = args[args.iter().position(|a| *a == "-o" || *a == "--plot").unwrap() + 1];
        assert!(message.contains(output), "{args:?}: {message}");
        assert!(o.stdout.is_empty(), "{args:?} computed before refusing");
        assert_eq!(std::fs::read(&robot).unwrap(), original, "{args:?} replaced the robot");
        let after: Vec<Vec<u8>> =
            ["states.csv", "motion.csv", "data.csv"].iter().map(|f| std::fs::read(dir.join(f)).unwrap()).collect();
        assert_eq!(before, after, "{args:?} replaced an input");
    }
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
    // Another file of the same name elsewhere is not an input.
    std::fs::create_dir(dir.join("out")).expect("a folder");
    let o = cli(&["info", "scara.toml", "-o", "out/scara.toml"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn a_read_only_file_is_not_replaced_whoever_runs_the_command() {
    use std::os::unix::fs::PermissionsExt;
    let dir = fresh_dir("read-only-output");
    let robot = example("scara.toml");
    let target = dir.join("locked.txt");
    std::fs::write(&target, "previous\n").expect("a file");
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o444)).expect("chmod");
    // Root could write it: the rule is the file's permission bits.
    let o = cli(&["info", s(&robot), "-o", "locked.txt"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("locked.txt") && stderr(&o).contains("read-only"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "previous\n");
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
    // The same through a link, and for a plot.
    std::os::unix::fs::symlink("locked.txt", dir.join("link.svg")).expect("a link");
    let o = cli(&["simulate", "--plot", "link.svg"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("read-only"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "previous\n");
    // Writable again, it is replaced.
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o644)).expect("chmod");
    let o = cli(&["info", s(&robot), "-o", "locked.txt"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_ne!(std::fs::read_to_string(&target).unwrap(), "previous\n");
}

/// The binary as a user who is not root (nobody), where the tests run as
/// root: a copy of it in `dir`, a folder of the system's temporary folder,
/// so that nobody reaches it wherever the checkout lies (a home folder of
/// mode 0700, say).
fn as_user(dir: &Path) -> Command {
    use std::os::unix::process::CommandExt;
    if unsafe { libc::geteuid() } != 0 {
        return bin();
    }
    let copy = dir.join("scara-cli");
    std::fs::copy(env!("CARGO_BIN_EXE_scara-cli"), &copy).expect("a copy of the binary");
    let mut command = Command::new(copy);
    command.uid(65534).gid(65534);
    command
}

#[test]
fn a_writable_file_in_a_read_only_folder_is_refused_naming_the_folder() {
    use std::os::unix::fs::PermissionsExt;
    let dir = std::env::temp_dir().join(format!("scara-cli-read-only-folder-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a fresh folder");
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    let folder = dir.join("shut");
    std::fs::create_dir(&folder).expect("a folder");
    let target = folder.join("open.txt");
    std::fs::write(&target, "previous\n").expect("a file");
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o666)).expect("chmod");
    std::fs::set_permissions(&folder, std::fs::Permissions::from_mode(0o555)).expect("chmod");
    let robot = dir.join("scara.toml");
    std::fs::copy(example("scara.toml"), &robot).expect("the robot");
    std::fs::set_permissions(&robot, std::fs::Permissions::from_mode(0o644)).expect("chmod");
    let o = as_user(&dir).args(["info", s(&robot), "-o", s(&target)]).output().expect("runs");
    std::fs::set_permissions(&folder, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let message = stderr(&o);
    assert!(message.contains(&format!("in the folder {}:", s(&folder))), "{message}");
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "previous\n");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_failed_output_leaves_no_plot() {
    let dir = fresh_dir("plot-with-failed-output");
    std::fs::write(dir.join("old.svg"), "earlier plot\n").expect("a plot");
    // A device that takes no data, a folder that is not there.
    for output in ["/dev/full", "missing/out.csv", "folder/"] {
        for plot in ["new.svg", "old.svg", "new.png"] {
            let o = cli(&["simulate", "--plot", plot, "-o", output], &dir);
            assert_eq!(o.status.code(), Some(2), "{output} {plot}: {}", stderr(&o));
            assert!(stderr(&o).contains("cannot write the output"), "{}", stderr(&o));
            assert!(!dir.join("new.svg").exists() && !dir.join("new.png").exists(), "{output}: a plot was left");
            assert_eq!(std::fs::read_to_string(dir.join("old.svg")).unwrap(), "earlier plot\n");
            assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
        }
    }
    // A command that succeeds writes both.
    let o = cli(&["simulate", "--plot", "old.svg", "-o", "out.txt"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(std::fs::read_to_string(dir.join("old.svg")).unwrap().starts_with("<svg"));
    assert!(dir.join("out.txt").exists());
}

/// Sends `signal` to a streaming `torques --states - -o` whose input stays
/// open, once its temporary file exists, and returns its exit code.
fn interrupted(signal: libc::c_int, dir: &Path) -> Option<i32> {
    use std::io::Write;
    let robot = example("scara.toml");
    let mut child = bin()
        .args(["torques", s(&robot), "--states", "-", "-f", "csv", "-o", "out.csv"])
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawns");
    let mut input = child.stdin.take().expect("stdin");
    let mut rows = String::from("q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3\n");
    for k in 0..10_000 {
        rows += &format!("{},0.5,0.01,0,0,0,1,1,1\n", k as f64 * 1e-4);
    }
    input.write_all(rows.as_bytes()).expect("states written");
    let started = std::time::Instant::now();
    while leftovers(dir).is_empty() {
        assert!(started.elapsed().as_secs() < 60, "no temporary file appeared");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, signal) }, 0);
    let status = child.wait().expect("ends");
    drop(input);
    status.code()
}

#[test]
fn an_interrupted_stream_leaves_no_temporary_file_and_the_old_output() {
    let dir = fresh_dir("interrupted-stream");
    for (signal, code) in [(libc::SIGINT, 130), (libc::SIGTERM, 143), (libc::SIGHUP, 129)] {
        std::fs::write(dir.join("out.csv"), "earlier torques\n").expect("an output");
        assert_eq!(interrupted(signal, &dir), Some(code), "signal {signal}");
        assert!(leftovers(&dir).is_empty(), "signal {signal} left {:?}", leftovers(&dir));
        assert_eq!(std::fs::read_to_string(dir.join("out.csv")).unwrap(), "earlier torques\n");
    }
}

/// The tick labels of each panel of an SVG plot: the numbers at the left of
/// its value axis (right-aligned text), after the panel's caption.
fn value_labels(svg: &str) -> Vec<Vec<String>> {
    let mut panels: Vec<Vec<String>> = Vec::new();
    for piece in svg.split("<text").skip(1) {
        let (attributes, rest) = piece.split_once('>').expect("a text element");
        let content = rest.split("</text>").next().unwrap_or("").trim().to_string();
        if attributes.contains("text-anchor=\"end\"") {
            panels.last_mut().expect("a panel").push(content);
        } else if content.ends_with("(N·m)") || content.ends_with("(N)") {
            panels.push(Vec::new());
        }
    }
    panels
}

#[test]
fn plot_ticks_are_distinct_and_short_at_any_scale() {
    let dir = fresh_dir("plot-ticks");
    // Arm 1 of 1e299 kg (torques of 1e298 N·m and more), a quill of 1e-9 kg
    // whose force of about 1e-8 N varies by 1e-13 N through a viscous friction of 1e-12.
    let seed = std::fs::read_to_string(example("scara.toml")).expect("the example");
    let mut joints: Vec<String> = seed.split("[[joints]]").map(str::to_string).collect();
    joints[1] = joints[1].replace("mass = 1.0", "mass = 1e299");
    joints[3] = joints[3].replace("mass = 0.5", "mass = 1e-9").replace("viscous = 0.0", "viscous = 1e-12");
    std::fs::write(dir.join("scales.toml"), joints.join("[[joints]]")).expect("a robot");
    let o = cli(&["simulate", "scales.toml", "--plot", "scales.svg", "--layout", "joints", "-o", "run.txt"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = std::fs::read_to_string(dir.join("scales.svg")).expect("the plot");
    let panels = value_labels(&svg);
    assert_eq!(panels.len(), 3, "{panels:?}");
    for (joint, labels) in panels.iter().enumerate() {
        assert!(labels.len() >= 2, "joint {joint}: {labels:?}");
        let mut distinct = labels.clone();
        distinct.sort();
        distinct.dedup();
        assert_eq!(distinct.len(), labels.len(), "joint {joint}: {labels:?}");
        assert!(labels.iter().all(|l| l.chars().count() <= 8), "joint {joint}: {labels:?}");
    }
    // The scale and the offset are said once, on the axis.
    assert!(svg.contains("×1e298"), "no scale on the axis of arm 1");
    assert!(svg.contains("8.81e-9"), "no offset on the axis of the quill");
}

#[test]
fn excite_writes_the_format_asked_for() {
    let dir = fresh_dir("excite-formats");
    let robot = example("scara.toml");
    let search = ["--period", "2", "--harmonics", "2", "--evaluations", "5", "--step", "0.1"];
    let excite = |format: &[&str]| {
        let mut args = vec!["excite", s(&robot)];
        args.extend(search);
        args.extend(format);
        cli(&args, &dir)
    };
    let toml = excite(&[]);
    assert_eq!(toml.status.code(), Some(0), "{}", stderr(&toml));
    assert!(text(&toml.stdout).contains("type = \"quintic\""));
    // JSON: the series per joint, and the waypoints the TOML file holds.
    let json = excite(&["-f", "json"]);
    assert_eq!(json.status.code(), Some(0), "{}", stderr(&json));
    let doc: serde_json::Value = serde_json::from_slice(&json.stdout).expect("a JSON document");
    let names: Vec<&str> = doc["joints"].as_array().unwrap().iter().map(|j| j["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["j1", "j2", "j3"]);
    assert_eq!(doc["joints"][0]["a"].as_array().unwrap().len(), 2);
    let times = doc["motion"]["times"].as_array().unwrap();
    assert_eq!(times.len(), 21);
    assert_eq!(doc["motion"]["q"].as_array().unwrap().len(), 21);
    assert_eq!(doc["motion"]["qdd"][20].as_array().unwrap().len(), 3);
    // CSV: a samples file simulate reads, of the same numbers.
    let csv = excite(&["-f", "csv", "-o", "motion.csv"]);
    assert_eq!(csv.status.code(), Some(0), "{}", stderr(&csv));
    let written = std::fs::read_to_string(dir.join("motion.csv")).expect("written");
    let rows: Vec<&str> = written.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[0], "t,q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3");
    assert_eq!(rows.len(), 22);
    let last: Vec<f64> = rows[21].split(',').map(|c| c.parse().unwrap()).collect();
    // serde_json reads numbers to within a rounding, not exactly.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * a.abs().max(1.0);
    assert!(close(last[0], times[20].as_f64().unwrap()), "{last:?}");
    assert!(close(last[1], doc["motion"]["q"][20][0].as_f64().unwrap()), "{last:?}");
    let run = cli(&["simulate", s(&robot), "--motion", "motion.csv", "--dt", "0.5", "-f", "json"], &dir);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    // A table is no motion file.
    let table = excite(&["-f", "table"]);
    assert_eq!(table.status.code(), Some(2), "{}", stderr(&table));
    assert!(stderr(&table).contains("-f csv") && stderr(&table).contains("-f json"), "{}", stderr(&table));
}

#[test]
fn excite_numbers_out_of_range_say_which_and_why() {
    let dir = fresh_dir("excite-numbers");
    let robot = example("scara.toml");
    for (flag, value) in [("--period", "-1"), ("--step", "-1"), ("--max-acceleration", "-2"), ("--period", "0")] {
        let o = cli(&["excite", s(&robot), flag, value, "--evaluations", "2"], &dir);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {}", stderr(&o));
        let message = stderr(&o);
        assert!(message.contains(&format!("{flag} is {value}")) && !message.contains("tip"), "{message}");
    }
    // A step too short for the period: told with the step as a number of a few characters.
    let o = cli(&["excite", s(&robot), "--period", "1", "--step", "1e-300", "--evaluations", "2"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("every 1e-300 s makes") && stderr(&o).len() < 300, "{}", stderr(&o));
    // Counts are read as numbers too, and refused as no count.
    let o = cli(&["excite", s(&robot), "--harmonics", "-1"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("invalid value '-1' for '--harmonics") && !stderr(&o).contains("tip"),
        "{}",
        stderr(&o)
    );
    // Too short a period for any motion: the joint that cannot move, by name.
    let o = cli(&["excite", s(&robot), "--period", "1e-300", "--evaluations", "2"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let message = stderr(&o);
    assert!(message.contains("--period 1e-300 s is too short") && message.contains("joint \"j1\""), "{message}");
    assert!(!message.contains("joint 0"), "{message}");
}

#[test]
fn samples_too_close_name_the_joint_the_times_and_the_row() {
    let dir = fresh_dir("samples-too-close");
    let robot = example("scara.toml");
    std::fs::write(dir.join("close.csv"), "t,q1,q2,q3\n0,0,0,0\n1e-300,0,0,0\n").expect("samples");
    std::fs::write(
        dir.join("close.toml"),
        "type = \"quintic\"\ntimes = [0, 1e-300, 1]\nq = [[0,0,0],[1,1,0],[0,0,0]]\n",
    )
    .expect("waypoints");
    for (file, at) in [("close.csv", "close.csv:3:1:"), ("close.toml", "close.toml:2:9:")] {
        let o = cli(&["simulate", s(&robot), "--motion", file], &dir);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        let message = stderr(&o);
        assert!(message.contains(at), "{message}");
        assert!(message.contains("joint \"j1\"") && message.contains("t = 0 s and t = 1e-300 s"), "{message}");
        assert!(message.contains("too close") && !message.contains("joint 0"), "{message}");
    }
}

#[test]
fn an_output_that_names_the_samples_file_a_motion_names_is_refused() {
    let dir = fresh_dir("output-is-samples-file");
    let robot = copy_example("scara.toml", &dir);
    let mut text = std::fs::read_to_string(&robot).expect("the robot");
    text += "\n[motion]\ntype = \"samples\"\nfile = \"samples.csv\"\n";
    std::fs::write(dir.join("with-motion.toml"), text).expect("a robot with a motion");
    std::fs::write(dir.join("motion.toml"), "type = \"samples\"\nfile = \"samples.csv\"\n").expect("a motion file");
    let samples = "t,q1,q2,q3\n0,0,0,0\n0.1,0.1,0.1,0.01\n";
    std::fs::write(dir.join("samples.csv"), samples).expect("samples");
    let cases: [&[&str]; 4] = [
        &["info", "with-motion.toml", "-o", "samples.csv"],
        &["check", "with-motion.toml", "-o", "./samples.csv"],
        &["simulate", "with-motion.toml", "-o", "samples.csv"],
        &["simulate", "scara.toml", "--motion", "motion.toml", "-o", "samples.csv"],
    ];
    for args in cases {
        let o = cli(args, &dir);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("is the samples file of the motion"), "{args:?}: {}", stderr(&o));
        assert!(o.stdout.is_empty(), "{args:?} computed before refusing");
        assert_eq!(std::fs::read_to_string(dir.join("samples.csv")).unwrap(), samples, "{args:?}");
    }
}

/// The example SCARA with `from` replaced by `to` wherever it occurs, as `name` in `dir`.
fn variant(dir: &Path, name: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(example("scara.toml")).expect("the example").replace(from, to);
    let path = dir.join(name);
    std::fs::write(&path, text).expect("a robot");
    path
}

#[test]
fn numbers_past_their_range_are_told_as_bad_input_in_their_own_terms() {
    let dir = fresh_dir("numbers-past-range");
    // A mass whose torques overflow: bad input (2) for check as for torques, not a failed check (1).
    let huge = variant(&dir, "huge.toml", "mass = 1.0", "mass = 1e308");
    for command in ["check", "torques"] {
        let o = cli(&[command, s(&huge)], &dir);
        assert_eq!(o.status.code(), Some(2), "{command}: {}", stderr(&o));
        assert!(stderr(&o).contains("joint \"j1\": tau is not a finite number"), "{command}: {}", stderr(&o));
    }
    // A subnormal effort limit: a share past any number, not "inf %".
    let tiny = variant(&dir, "tiny.toml", "viscous = 0.0", "viscous = 0.0\neffort_limit = 5e-324");
    let o = cli(&["simulate", s(&tiny), "--report"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let (out, err) = (text(&o.stdout), stderr(&o));
    assert!(!out.contains("inf") && !err.contains("inf %"), "{out}\n{err}");
    assert!(out.contains("more than 1e308 %") && err.contains("more than 1e308 % of its effort limit 5e-324"), "{err}");
    // Samples at negative times, no --duration given: the motion's end is at fault, not a flag never given.
    std::fs::write(dir.join("before.csv"), "t,q1,q2,q3\n-5,0,0,0\n-4,0.1,0,0\n").expect("samples");
    let o = cli(&["simulate", example("scara.toml").to_str().unwrap(), "--motion", "before.csv"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("the motion ends at t = -4 s") && !stderr(&o).contains("--duration is"),
        "{}",
        stderr(&o)
    );
    // Given, --duration is the flag at fault.
    let o = cli(&["simulate", "--duration", "-4"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--duration is -4"), "{}", stderr(&o));
}

//! Hostile, huge and odd robot and motion files, as an adversarial user
//! would write them: every one is refused (or loaded) with a clear, located
//! message, quickly, in bounded memory, and nothing the file holds reaches
//! the terminal raw.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::{Duration, Instant};

use common::{run, s, text};

/// A joint as the tests write one.
const JOINT: &str = "[[joints]]\na = 0.5\nmass = 1.0\n";

/// A fresh folder of this test process.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("hostile-{}", std::process::id())).join(name);
    std::fs::create_dir_all(&dir).expect("a folder");
    dir
}

fn write(dir: &Path, name: &str, content: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, content).expect("write");
    path
}

fn stderr(o: &Output) -> String {
    text(&o.stderr)
}

/// No control character but the newline ends up on the terminal.
fn assert_printable(out: &str) {
    assert!(!out.chars().any(|c| c.is_control() && c != '\n'), "a raw control character: {out:?}");
}

/// `check` refuses the file with exit 2 and a message holding every fragment.
fn refused(path: &Path, fragments: &[&str]) -> String {
    let o = run(&["check", s(path)]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{path:?}\nstdout: {}\nstderr: {err}", text(&o.stdout));
    for f in fragments {
        assert!(err.contains(f), "missing {f:?} in:\n{err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert_printable(&err);
    err
}

fn refused_text(name: &str, content: &str, fragments: &[&str]) -> String {
    let dir = folder("texts");
    refused(&write(&dir, name, content), fragments)
}

#[test]
fn a_default_joint_name_never_collides_with_a_given_one() {
    // Joint 1 named "j2", joint 2 unnamed (so "j2" by default): both lines are named.
    let err = refused_text(
        "default_after.toml",
        "[[joints]]\nname = \"j2\"\na = 1\n[[joints]]\na = 1\n",
        &["default_after.toml:4", "joint 2 is named \"j2\" by default", "joint 1 (line 2)"],
    );
    assert!(err.contains("help:"), "{err}");
    // Joint 1 unnamed ("j1"), joint 2 named "j1".
    refused_text(
        "default_before.toml",
        "[[joints]]\na = 1\n[[joints]]\nname = \"j1\"\n",
        &["default_before.toml:4:8", "joint 2 is named \"j1\" by its `name`", "joint 1 (line 1) is by default"],
    );
    // Two given names alike.
    refused_text(
        "twice.toml",
        "[[joints]]\nname = \"elbow\"\n[[joints]]\nname = \"elbow\"\n",
        &["twice.toml:4:8", "joint 2 is named \"elbow\"", "joint 1 (line 2)"],
    );
}

#[test]
fn base_and_tool_are_not_joint_names() {
    for frame in ["base", "tool"] {
        let content = format!("[[joints]]\na = 1\n[[joints]]\nname = \"{frame}\"\na = 1\n");
        refused_text(
            &format!("{frame}.toml"),
            &content,
            &[&format!("{frame}.toml:4:8"), &format!("may not be named \"{frame}\""), "frame"],
        );
    }
    // Other names that merely start so are fine.
    let dir = folder("frames");
    let fine = write(&dir, "fine.toml", "[[joints]]\nname = \"base_joint\"\n[[joints]]\nname = \"toolbox\"\n");
    let o = run(&["check", s(&fine)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn control_characters_in_names_are_refused_and_never_printed() {
    let cases = [
        // Clears the terminal.
        ("clear.toml", "[[joints]]\nname = \"\\u001b[2J\\u001b[H\"\n", "name"),
        // Sets the terminal's title.
        ("title.toml", "[[joints]]\nname = \"\\u001b]0;owned\\u0007\"\n", "name"),
        ("tab.toml", "[[joints]]\nname = \"a\\tb\"\n", "name"),
        ("newline.toml", "[[joints]]\nname = \"a\\nb\"\n", "name"),
        ("delete.toml", "[[joints]]\nname = \"a\\u007f\"\n", "name"),
        ("c1.toml", "[[joints]]\nname = \"a\\u009b31m\"\n", "name"),
        ("robot.toml", "name = \"\\u001b[31mred\"\n[[joints]]\na = 1\n", "the robot's name"),
    ];
    for (file, content, what) in cases {
        let err = refused_text(file, content, &[&format!("{file}:"), what, "control character"]);
        assert!(err.contains("\\u{"), "the character is shown escaped: {err}");
    }
    // A parent, a key, a value, a cell: echoed escaped.
    refused_text(
        "parent.toml",
        "[[joints]]\na = 1\n[[joints]]\nparent = \"\\u001b[2J\"\n",
        &["parent.toml:4", "parent \"\\u{1b}[2J\" is not an earlier joint"],
    );
    refused_text("key.toml", "\"\\u001b[2J\" = 1\n[[joints]]\n", &["key.toml:1", "unknown key"]);
    refused_text("value.toml", "convention = \"\\u001b[2J\"\n[[joints]]\n", &["value.toml:1", "unknown value"]);
    // Raw control characters in the text itself, where TOML forbids them.
    refused_text("raw.toml", "name = \"a\u{1b}[2Jb\"\n[[joints]]\n", &["raw.toml:1"]);
    refused_text("rawcomment.toml", "# \u{1b}]0;title\u{7}\n[[joints]]\nbogus = 1\n", &["rawcomment.toml"]);
}

#[test]
fn empty_and_overlong_names_are_refused() {
    refused_text("empty_name.toml", "[[joints]]\nname = \"\"\n", &["empty_name.toml:2:8", "is empty"]);
    let long = "x".repeat(300);
    let err =
        refused_text("long_name.toml", &format!("[[joints]]\nname = \"{long}\"\n"), &["300 characters long", "256"]);
    assert!(err.lines().all(|l| l.chars().count() < 200), "{err}");
}

#[test]
fn a_file_of_very_many_joints_is_refused_quickly() {
    let dir = folder("many");
    for (name, count, inline) in
        [("tables.toml", 100_000, false), ("inline.toml", 20_000, true), ("129.toml", 129, false)]
    {
        let content = if inline {
            format!("joints = [{}]\n", vec!["{ a = 0.5, mass = 1.0 }"; count].join(", "))
        } else {
            JOINT.repeat(count)
        };
        let path = write(&dir, name, content);
        let start = Instant::now();
        let err = refused(&path, &[&format!("the robot has {count} joints, more than this build's capacity of 128")]);
        assert!(start.elapsed() < Duration::from_secs(10), "{name}: {:?}", start.elapsed());
        assert!(err.lines().all(|l| l.chars().count() < 200), "{err}");
    }
    // 128 joints load.
    let path = write(&dir, "128.toml", JOINT.repeat(128));
    assert_eq!(run(&["info", s(&path)]).status.code(), Some(0));
}

#[test]
fn quoted_lines_are_cut_to_a_bounded_width() {
    // A long line with the fault at its end, in its middle and at its start.
    let numbers = vec!["1.0"; 100_000].join(", ");
    for content in [
        format!("gravity = [{numbers}, \"x\"]\n[[joints]]\n"),
        format!("gravity = [{numbers}]\n[[joints]]\n"),
        format!("[[joints]]\nname = \"a\"\nlimits = [\"x\", {numbers}]\n"),
        format!("[[joints]]\n{} = 1\n", "k".repeat(50_000)),
    ] {
        let err = refused_text("long_line.toml", &content, &[]);
        assert!(err.lines().all(|l| l.chars().count() <= 200), "{}", &err[..err.len().min(2000)]);
        // The caret still points into the excerpt.
        let lines: Vec<&str> = err.lines().collect();
        if let Some(k) =
            lines.iter().position(|l| l.trim_start().starts_with('^') || l.contains("| ^") || l.ends_with('^'))
        {
            assert!(lines[k].chars().count() <= lines[k - 1].chars().count() + 1, "{err}");
        }
    }
}

#[test]
fn a_caret_under_a_cut_line_points_at_the_fault() {
    let pad = "0.0, ".repeat(60);
    let content = format!("[[joints]]\nmass = 1\ncom = [{pad}0.0]\n");
    let err = refused_text("caret.toml", &content, &["caret.toml:3:7", "com has"]);
    let lines: Vec<&str> = err.lines().collect();
    let quoted = lines.iter().position(|l| l.starts_with("3 | ")).expect("the quoted line");
    let caret = lines[quoted + 1].find('^').expect("a caret");
    assert_eq!(&lines[quoted][caret..caret + 1], "[", "{err}");
}

#[test]
fn files_larger_than_the_limit_are_refused_before_reading() {
    let dir = folder("large");
    let path = dir.join("huge.toml");
    let file = std::fs::File::create(&path).expect("create");
    // Sparse: no time or disk spent.
    file.set_len(scara_io::MAX_FILE_BYTES + 1).expect("set_len");
    refused(&path, &["huge.toml", "too large for a robot file", "4 MiB"]);
    let motion = dir.join("huge.csv");
    std::fs::File::create(&motion).expect("create").set_len(64 * 1024 * 1024).expect("set_len");
    let o = run(&["simulate", "--motion", s(&motion)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("too large for a motion file") && stderr(&o).contains("16 MiB"), "{}", stderr(&o));
    // A samples file a robot file names likewise.
    let robot = write(&dir, "robot.toml", format!("{JOINT}[motion]\ntype = \"samples\"\nfile = \"huge.csv\"\n"));
    refused(&robot, &["robot.toml:6:8", "too large for a samples file", "16 MiB"]);
}

#[test]
fn devices_fifos_and_directories_are_refused() {
    let dir = folder("special");
    let fifo = dir.join("robot.toml");
    let _ = std::fs::remove_file(&fifo);
    let made = std::process::Command::new("mkfifo").arg(&fifo).status().map(|s| s.success()).unwrap_or(false);
    let mut cases = vec![
        (PathBuf::from("/dev/zero"), "not a regular file"),
        (PathBuf::from("/dev/null"), "not a regular file"),
        (dir.clone(), "is a directory"),
    ];
    if made {
        cases.push((fifo, "not a regular file"));
    }
    for (path, fragment) in cases {
        let start = Instant::now();
        refused(&path, &[fragment]);
        let o = run(&["simulate", "--motion", s(&path)]);
        assert_eq!(o.status.code(), Some(2), "{path:?}");
        assert!(stderr(&o).contains(fragment), "{}", stderr(&o));
        assert!(start.elapsed() < Duration::from_secs(10));
    }
}

fn samples_robot(dir: &Path, file: &str) -> PathBuf {
    write(dir, "robot.toml", format!("{JOINT}[motion]\ntype = \"samples\"\nfile = \"{file}\"\n"))
}

#[test]
fn files_a_robot_file_names_stay_in_its_folder_and_are_never_echoed() {
    let outer = folder("confine");
    let dir = outer.join("robot");
    std::fs::create_dir_all(&dir).expect("a folder");
    let secret = "t,q1\nTOP-SECRET-LINE,1\n";
    write(&outer, "secret.csv", secret);
    let _ = std::fs::remove_file(dir.join("link.csv"));
    #[cfg(unix)]
    std::os::unix::fs::symlink(outer.join("secret.csv"), dir.join("link.csv")).expect("a link");
    for file in ["/etc/passwd", "../secret.csv", "link.csv", "sub/../../secret.csv", "/etc/../etc/hosts.csv"] {
        let robot = samples_robot(&dir, file);
        let err = refused(&robot, &["robot.toml:", "`file`".trim_matches('`'), "motion file"]);
        assert!(!err.contains("TOP-SECRET") && !err.contains("root:"), "{err}");
        if !file.ends_with(".csv") {
            assert!(err.contains("not a .csv file"), "{err}");
        } else if file != "/etc/../etc/hosts.csv" {
            assert!(err.contains("outside this file's folder"), "{err}");
        }
    }
    // A motion file given on the command line is confined likewise.
    let motion = write(&dir, "motion.toml", "type = \"samples\"\nfile = \"../secret.csv\"\n");
    let o = run(&["simulate", "--motion", s(&motion), s(&samples_robot(&dir, "good.csv"))]);
    assert_eq!(o.status.code(), Some(2));
    // A confined CSV loads, and its own faults are quoted from it.
    write(&dir, "good.csv", "t,q1\n0,0\n1,1\n");
    let robot = samples_robot(&dir, "good.csv");
    assert_eq!(run(&["check", s(&robot)]).status.code(), Some(0), "{}", stderr(&run(&["check", s(&robot)])));
    write(&dir, "sub.csv", "t,q1\n0,0\n1,oops\n");
    refused(&samples_robot(&dir, "sub.csv"), &["sub.csv:3:3", "`oops` is not a finite number", "1,oops"]);
    refused(&samples_robot(&dir, "missing.csv"), &["robot.toml:", "no such file"]);
}

#[test]
fn a_samples_csv_of_very_many_columns_or_cells_is_refused_quickly() {
    let dir = folder("wide");
    let cases = [
        ("wide.csv", format!("t,q1\n0,{}\n", vec!["1"; 2_000_000].join(","))),
        ("header.csv", format!("{}\n0,1\n", vec!["q"; 2_000_000].join(","))),
        ("cell.csv", format!("t,q1\n0,{}\n1,1\n", "9".repeat(5_000_000) + "x")),
        ("escape.csv", "t,q1\n0,\u{1b}[2J\n1,1\n".to_string()),
        ("crlf.csv", "t,q1\r\n0,0\r\n1,x\r\n".to_string()),
    ];
    for (name, content) in cases {
        write(&dir, name, &content);
        let start = Instant::now();
        let err = refused(&samples_robot(&dir, name), &[name]);
        assert!(start.elapsed() < Duration::from_secs(10), "{name}");
        assert!(err.lines().all(|l| l.chars().count() <= 200), "{name}: {}", &err[..err.len().min(1000)]);
        assert!(!err.contains('\r'));
    }
}

#[test]
fn a_massless_link_with_inertia_is_warned_about() {
    let dir = folder("massless");
    let path = write(&dir, "m.toml", "[[joints]]\nname = \"rotor\"\nmass = 0\ninertia = [0.1, 0.1, 0.2, 0, 0, 0]\n");
    let o = run(&["check", s(&path)]);
    assert_eq!(o.status.code(), Some(0));
    assert!(stderr(&o).contains("joint \"rotor\": the link's mass is 0 but its inertia is not"), "{}", stderr(&o));
    assert_eq!(run(&["check", "--strict", s(&path)]).status.code(), Some(1));
    // With its mass, no word.
    let path = write(&dir, "fine.toml", "[[joints]]\nmass = 1\ninertia = [0.1, 0.1, 0.2, 0, 0, 0]\n");
    let o = run(&["check", "--strict", s(&path)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // A payload is a body as a link is: the same word, the same --strict.
    let payload = "[[joints]]\nmass = 1\n[payload]\nmass = 0\ninertia = [0.1, 0.1, 0.2, 0, 0, 0]\n";
    let path = write(&dir, "payload.toml", payload);
    let o = run(&["check", s(&path)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("the payload's mass is 0 but its inertia is not"), "{}", stderr(&o));
    assert_eq!(run(&["check", "--strict", s(&path)]).status.code(), Some(1));
    let path = write(&dir, "payload_fine.toml", payload.replace("mass = 0", "mass = 2"));
    assert_eq!(run(&["check", "--strict", s(&path)]).status.code(), Some(0));
}

#[test]
fn inertia_near_the_largest_float_is_checked_without_overflow() {
    // Each of these overflows to infinity when its moments are computed unscaled.
    let content = "[[joints]]\nname = \"big\"\nmass = 1\ninertia = [1e308, 1e308, 1e308, 1.7e308, 0, 0]\n";
    refused_text("big_inertia.toml", content, &["big_inertia.toml:4", "joint \"big\"", "positive semi-definite"]);
    // Every entry 1e308: finite, but its principal moment (3e308) is past
    // float64, and its two others are zero to rounding: refused, not warned of
    // with moments [inf, -2e292, 0].
    let content = "[[joints]]\nname = \"big\"\nmass = 1\ninertia = [1e308, 1e308, 1e308, 1e308, 1e308, 1e308]\n";
    refused_text("all_big.toml", content, &["all_big.toml:4", "joint \"big\"", "past the range of float64"]);
    // Finite and positive, but no rigid body's: a warning with finite moments
    // (the check is scaled); the torques are finite about z with Izz = 1e300.
    let cases = [("[1.7e308, 1e300, 1e300, 0, 0, 0]", "1.7e308", 0)];
    for (inertia, moment, code) in cases {
        let content = format!("[[joints]]\nname = \"big\"\nmass = 1\ninertia = {inertia}\n");
        let path = write(&folder("big"), "big_triangle.toml", &content);
        let o = run(&["check", s(&path)]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(code), "{err}");
        for fragment in ["big_triangle.toml:4", "joint \"big\"", "triangle inequality", moment] {
            assert!(err.contains(fragment), "{fragment:?} not in {err}");
        }
        assert_eq!(err.contains("tau is not a finite number"), code == 2, "{err}");
        let strict = format!("strict = true\n{content}");
        refused_text("big_inertia.toml", &strict, &["big_inertia.toml:5", "triangle inequality"]);
    }
}

#[test]
fn an_axis_of_huge_entries_keeps_its_direction() {
    let dir = folder("axis");
    let torques = |axis: &str| {
        let content =
            format!("convention = \"urdf\"\n[[joints]]\naxis = {axis}\nmass = 1\ncom = [0.3, 0.1, 0.2]\n[[joints]]\nxyz = [0.5, 0, 0]\nmass = 1\n");
        let path = write(&dir, "axis.toml", content);
        let o = run(&["torques", s(&path), "--q=0.3,0.2", "--qd=1,2", "--qdd=0.5,-1", "--format", "json"]);
        assert_eq!(o.status.code(), Some(0), "{axis}: {}", stderr(&o));
        text(&o.stdout)
    };
    assert_eq!(torques("[1e308, 1e308, 0]"), torques("[1, 1, 0]"));
    refused_text(
        "zero_axis.toml",
        "convention = \"urdf\"\n[[joints]]\naxis = [0, 0, 0]\n",
        &["zero_axis.toml:3", "axis is zero"],
    );
}

#[test]
fn inline_joint_errors_name_the_joint() {
    // Faults the TOML reader finds.
    refused_text(
        "inline_key.toml",
        "joints = [\n  { a = 1 },\n  { name = \"elbow\", bogus = 1 },\n]\n",
        &["inline_key.toml:3", "joint \"elbow\"", "unknown key `bogus`"],
    );
    refused_text(
        "inline_type.toml",
        "joints = [\n  { a = 1 },\n  { mass = \"heavy\" },\n]\n",
        &["inline_type.toml:3", "joint \"j2\""],
    );
    // Faults the model finds, in a joint without a name: its own line.
    refused_text(
        "inline_mass.toml",
        "joints = [\n  { a = 1 },\n  { a = 1, mass = -1 },\n]\n",
        &["inline_mass.toml:3", "joint \"j2\"", "mass is -1"],
    );
    refused_text(
        "inline_frame.toml",
        "joints = [\n  { a = 1 },\n  { name = \"tool\" },\n]\n",
        &["inline_frame.toml:3", "may not be named \"tool\""],
    );
}

#[test]
fn odd_text_is_read_or_refused_plainly() {
    let dir = folder("odd");
    // A byte order mark is dropped.
    let bom = write(&dir, "bom.toml", format!("\u{feff}{JOINT}"));
    assert_eq!(run(&["check", s(&bom)]).status.code(), Some(0), "{}", stderr(&run(&["check", s(&bom)])));
    let bom_urdf = write(
        &dir,
        "bom.urdf",
        "\u{feff}<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>",
    );
    assert_eq!(run(&["check", s(&bom_urdf)]).status.code(), Some(0), "{}", stderr(&run(&["check", s(&bom_urdf)])));
    refused(&write(&dir, "nul.toml", format!("{JOINT}\0")), &["NUL"]);
    refused(&write(&dir, "latin1.toml", b"name = \"caf\xe9\"\n[[joints]]\n"), &["not UTF-8"]);
    refused(&write(&dir, "only_bom.toml", "\u{feff}"), &["empty"]);
    // CRLF line endings: the message holds no carriage return.
    let err = refused(&write(&dir, "crlf.toml", "[[joints]]\r\nmass = -1\r\n"), &["crlf.toml:2", "mass is -1"]);
    assert!(!err.contains('\r'));
    // Deep nesting and many keys are refused plainly.
    refused(
        &write(&dir, "deep.toml", format!("x = {}1{}\n", "[".repeat(100_000), "]".repeat(100_000))),
        &["deep.toml"],
    );
    let keys: String = (0..100_000).map(|k| format!("k{k} = 1\n")).collect();
    refused(&write(&dir, "keys.toml", format!("{keys}{JOINT}")), &["keys.toml:1", "unknown key `k0`"]);
}

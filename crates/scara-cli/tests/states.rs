//! `torques --states`: a CSV of joint states in, one row of torques per state
//! out, equal to `torques` of each state alone; and `-o`, which writes a
//! file whole or not at all.

use crate::common;

use std::io::Write;
use std::process::Stdio;

use common::{bin, example, floats, fresh_dir, leftovers, ok, ok_json, run, s, temp_file, text};

const PUMA: [&str; 6] = ["waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "flange"];

/// A CSV of `rows` states of the Puma 560, its columns shuffled and a time column beside them.
fn puma_states(rows: usize) -> (String, Vec<[Vec<f64>; 3]>) {
    let mut header = vec!["t".to_string()];
    for p in ["qdd", "q", "qd"] {
        header.extend(PUMA.iter().map(|j| format!("{p}_{j}")));
    }
    let mut csv = header.join(",") + "\n";
    let mut states = Vec::new();
    for k in 0..rows {
        let value = |p: usize, i: usize| ((k * 7 + p * 3 + i) as f64 * 0.37).sin() * (1.0 + p as f64);
        let [qdd, q, qd]: [Vec<f64>; 3] = std::array::from_fn(|p| (0..6).map(|i| value(p, i)).collect());
        let cells: Vec<String> = [&qdd, &q, &qd].iter().flat_map(|v| v.iter().map(|x| format!("{x}"))).collect();
        csv.push_str(&format!("{k},{}\n", cells.join(",")));
        states.push([q, qd, qdd]);
    }
    (csv, states)
}

fn list(v: &[f64]) -> String {
    v.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(",")
}

fn csv_rows(out: &str) -> Vec<Vec<f64>> {
    out.lines().skip(1).map(|l| l.split(',').map(|c| c.parse().expect("a number")).collect()).collect()
}

#[test]
fn every_row_equals_torques_of_its_state_alone() {
    // Nine states: two SIMD blocks of four and one state left over.
    let (csv, states) = puma_states(9);
    let file = temp_file("puma-states.csv", &csv);
    let robot = example("puma560.toml");
    let out = ok(&["torques", s(&robot), "--states", s(&file), "-f", "csv"]);
    assert_eq!(out.lines().next(), Some(PUMA.map(|j| format!("tau_{j}")).join(",").as_str()));
    let rows = csv_rows(&out);
    assert_eq!(rows.len(), states.len());
    for (row, [q, qd, qdd]) in rows.iter().zip(&states) {
        let (q, qd, qdd) = (list(q), list(qd), list(qdd));
        let args = ["torques", s(&robot), "--method", "rnea", "--q", &q, "--qd", &qd, "--qdd", &qdd];
        let alone = floats(&ok_json(&args)["torques"]["rnea"]);
        for (a, b) in row.iter().zip(&alone) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{row:?} != {alone:?}");
        }
    }
    // JSON: an array of one array of dof torques per state, the same numbers.
    let json: serde_json::Value =
        serde_json::from_str(&ok(&["torques", s(&robot), "--states", s(&file), "-f", "json"])).expect("JSON");
    let json: Vec<Vec<f64>> = json.as_array().expect("an array").iter().map(floats).collect();
    assert_eq!(json.len(), rows.len());
    // serde_json reads numbers back to within an ulp or so, not always to the bit.
    for (a, b) in json.iter().flatten().zip(rows.iter().flatten()) {
        assert!((a - b).abs() <= 1e-15 * b.abs(), "{a} != {b}");
    }
}

#[test]
fn standard_input_and_the_seed() {
    let csv = "q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3\n0,0,0,0,0,0,1,1,1\n";
    let mut child = bin()
        .args(["torques", "--states", "-", "-f", "csv", "--no-friction"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("runs");
    child.stdin.take().expect("stdin").write_all(csv.as_bytes()).expect("write");
    let o = child.wait_with_output().expect("waits");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let seed = floats(&ok_json(&["torques", "--method", "rnea", "--no-friction"])["torques"]["rnea"]);
    assert_eq!(csv_rows(&text(&o.stdout)), [seed]);
}

#[test]
fn a_bad_cell_names_file_line_column_and_joint() {
    let (mut csv, _) = puma_states(5);
    csv.push_str(&format!("5,{}\n", ["1"; 17].join(",") + ",oops"));
    let file = temp_file("bad-states.csv", &csv);
    let o = run(&["torques", s(&example("puma560.toml")), "--states", s(&file), "-f", "csv"]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let at = format!("{}:7:", s(&file));
    assert!(err.contains(&at) && err.contains("joint \"flange\"") && err.contains("column qd_flange"), "{err}");
    assert!(err.contains("`oops` is not a finite number") && !err.contains("panicked"), "{err}");
}

#[test]
fn headers_that_miss_a_joint_and_flags_that_do_not_apply_are_refused() {
    let file = temp_file("no-qd.csv", "q_j1,q_j2,q_j3,qdd_j1,qdd_j2,qdd_j3\n0,0,0,0,0,0\n");
    let o = run(&["torques", "--states", s(&file)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no column qd_j1"), "{}", text(&o.stderr));
    for extra in [&["--method", "lagrange"][..], &["--q", "0,0,0"]] {
        let mut args = vec!["torques", "--states", s(&file)];
        args.extend(extra);
        assert_eq!(run(&args).status.code(), Some(2), "{args:?}");
    }
    let o = run(&["torques", "--states", "/nonexistent/states.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no such file"), "{}", text(&o.stderr));
}

#[test]
fn output_files_are_written_whole_or_not_at_all() {
    let (csv, _) = puma_states(6);
    let good = temp_file("good-states.csv", &csv);
    let robot = example("puma560.toml");
    let target = temp_file("tau.csv", "previous contents\n");
    let printed = ok(&["torques", s(&robot), "--states", s(&good), "-f", "csv"]);
    assert_eq!(ok(&["torques", s(&robot), "--states", s(&good), "-f", "csv", "-o", s(&target)]), "");
    assert_eq!(std::fs::read_to_string(&target).expect("written"), printed);
    // A fault on the last line: the states before it were computed, but the file stays as it was.
    let bad = temp_file("late-bad-states.csv", csv + "1,2,3\n");
    std::fs::write(&target, "previous contents\n").expect("reset");
    assert_eq!(run(&["torques", s(&robot), "--states", s(&bad), "-o", s(&target)]).status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&target).expect("kept"), "previous contents\n");
    let left = leftovers(target.parent().expect("a folder"));
    assert!(left.is_empty(), "{left:?}");
    // Every command that writes data takes -o.
    for args in [
        vec!["info", s(&robot)],
        vec!["fk", s(&robot)],
        vec!["terms", s(&robot)],
        vec!["torques", s(&robot), "-f", "json"],
        vec!["simulate", "-f", "csv"],
        vec!["convert", s(&robot), "--to", "urdf"],
    ] {
        let printed = ok(&args);
        let out = temp_file("out.txt", "");
        let mut with_file = args.clone();
        with_file.extend(["-o", s(&out)]);
        assert_eq!(ok(&with_file), "", "{args:?}");
        assert_eq!(std::fs::read_to_string(&out).expect("written"), printed, "{args:?}");
    }
}

#[cfg(unix)]
#[test]
fn output_through_a_symbolic_link_replaces_what_it_points_at() {
    use std::os::unix::fs::{symlink, FileTypeExt, PermissionsExt};
    let dir = fresh_dir("links");
    let printed = ok(&["torques"]);
    let written = |path: &std::path::Path| {
        assert_eq!(ok(&["torques", "-o", s(path)]), "", "{path:?}");
    };
    let is_link = |path: &std::path::Path| std::fs::symlink_metadata(path).expect("there").file_type().is_symlink();
    // A link to a regular file: the file gets the data, the link stays.
    std::fs::write(dir.join("real.txt"), "previous\n").expect("a file");
    symlink("real.txt", dir.join("link.txt")).expect("a link");
    written(&dir.join("link.txt"));
    assert!(is_link(&dir.join("link.txt")));
    assert_eq!(std::fs::read_to_string(dir.join("real.txt")).expect("written"), printed);
    // A relative link in a subfolder, to a file not there yet.
    std::fs::create_dir(dir.join("sub")).expect("a folder");
    symlink("../new.txt", dir.join("sub/link.txt")).expect("a link");
    written(&dir.join("sub/link.txt"));
    assert!(is_link(&dir.join("sub/link.txt")));
    assert_eq!(std::fs::read_to_string(dir.join("new.txt")).expect("created"), printed);
    // A replaced file keeps its permissions, private or not.
    for mode in [0o600, 0o640] {
        let private = dir.join(format!("mode-{mode:o}.txt"));
        std::fs::write(&private, "previous\n").expect("a file");
        std::fs::set_permissions(&private, std::fs::Permissions::from_mode(mode)).expect("chmod");
        written(&private);
        assert_eq!(std::fs::metadata(&private).expect("there").permissions().mode() & 0o777, mode);
    }
    // A link to a device: written directly, the device and the link left as they are.
    symlink("/dev/null", dir.join("null")).expect("a link");
    written(&dir.join("null"));
    assert!(is_link(&dir.join("null")));
    assert!(std::fs::metadata("/dev/null").expect("/dev/null").file_type().is_char_device());
    // A link to a FIFO: the reader gets the data, the FIFO stays a FIFO.
    let fifo = dir.join("fifo");
    let c_path = std::ffi::CString::new(s(&fifo)).expect("a C string");
    // SAFETY: mkfifo reads the C string only.
    if unsafe { libc::mkfifo(c_path.as_ptr(), 0o600) } != 0 {
        println!("note: no FIFO here ({}); its case is skipped", std::io::Error::last_os_error());
    } else {
        symlink("fifo", dir.join("to-fifo")).expect("a link");
        let reader = std::thread::spawn({
            let fifo = fifo.clone();
            move || std::fs::read_to_string(fifo).expect("read the FIFO")
        });
        written(&dir.join("to-fifo"));
        assert_eq!(reader.join().expect("the reader"), printed);
        assert!(std::fs::metadata(&fifo).expect("there").file_type().is_fifo());
        assert!(is_link(&dir.join("to-fifo")));
    }
    let left = leftovers(&dir);
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn output_takes_any_name_the_filesystem_takes() {
    let dir = fresh_dir("long-name");
    let target = dir.join("a".repeat(250));
    // Every filesystem scara's tests run on takes names of 255 bytes: one
    // that does not is a failure to look into, never a pass.
    std::fs::write(&target, "").expect("this filesystem takes a 250-byte name");
    std::fs::remove_file(&target).expect("removed");
    assert_eq!(ok(&["torques", "-o", s(&target)]), "");
    assert_eq!(std::fs::read_to_string(&target).expect("written"), ok(&["torques"]));
}

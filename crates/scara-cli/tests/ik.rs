//! `scara-cli ik`: poses in, joint positions out, checked by forward
//! kinematics of the answers (the library's, a code path apart from the
//! solvers'); `--all`, `--poses` batches and paths, and hostile input.

use crate::common;

use std::io::Write;
use std::path::{Path, PathBuf};

use scara_core::nalgebra::{Matrix4, UnitQuaternion};
use serde_json::Value;

use common::{bin, example, floats, fresh_dir, leftovers, ok, run, run_with_stdin, s, spawn_piped, temp_file, text};

/// The tool's world pose of the robot file `robot` at `q`.
fn tool_pose(robot: &Path, q: &[f64]) -> Matrix4<f64> {
    let loaded = scara_io::load(robot).expect("loads");
    scara_core::forward_kinematics(&loaded.robot, q).expect("fk").tool
}

/// A pose's translation and URDF roll-pitch-yaw.
fn xyz_rpy(pose: &Matrix4<f64>) -> ([f64; 3], [f64; 3]) {
    let r = pose.fixed_view::<3, 3>(0, 0).into_owned();
    ([pose[(0, 3)], pose[(1, 3)], pose[(2, 3)]], scara_io::rpy(&r))
}

fn list(v: &[f64]) -> String {
    v.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(",")
}

/// How far apart two poses are: their positions (m) and rotations (the largest entry of the difference).
fn apart(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
    let position = (a.fixed_view::<3, 1>(0, 3) - b.fixed_view::<3, 1>(0, 3)).norm();
    let rotation = (a.fixed_view::<3, 3>(0, 0) - b.fixed_view::<3, 3>(0, 0)).amax();
    (position, rotation)
}

/// Runs `args` with `-f json` and returns the exit code and the document.
fn json(args: &[&str]) -> (Option<i32>, Value, String) {
    let mut all = args.to_vec();
    all.extend(["-f", "json"]);
    let o = run(&all);
    let document = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {}\n{}", text(&o.stdout), text(&o.stderr)));
    (o.status.code(), document, text(&o.stderr))
}

fn scara() -> PathBuf {
    example("scara.toml")
}

fn puma() -> PathBuf {
    example("puma560.toml")
}

#[test]
fn a_pose_of_a_known_q_solves_back_to_that_pose_on_the_seed_scara_and_the_puma() {
    let cases: [(PathBuf, Vec<Vec<f64>>); 2] = [
        (scara(), vec![vec![0.4, 0.8, 0.1], vec![-1.2, -2.0, -0.3], vec![2.5, 0.3, 0.45]]),
        (puma(), vec![vec![0.3, -0.5, 0.8, 0.2, 0.6, -0.4], vec![-1.0, 0.4, -0.3, 1.1, -0.9, 2.0]]),
    ];
    for (robot, qs) in &cases {
        for q in qs {
            let pose = tool_pose(robot, q);
            let (xyz, rpy) = xyz_rpy(&pose);
            let r = UnitQuaternion::from_matrix(&pose.fixed_view::<3, 3>(0, 0).into_owned());
            let quat = [r.w, r.i, r.j, r.k];
            for orientation in [["--rpy", &list(&rpy)], ["--quat", &list(&quat)]] {
                let (code, doc, stderr) = json(&["ik", s(robot), "--xyz", &list(&xyz), orientation[0], orientation[1]]);
                assert_eq!(code, Some(0), "{robot:?} {q:?}: {stderr}");
                assert_eq!(doc["method"], "numerical");
                let solution = &doc["solutions"][0];
                assert_eq!(solution["success"], true);
                let answer = floats(&solution["q"]);
                let (position, rotation) = apart(&tool_pose(robot, &answer), &pose);
                assert!(position <= 1e-6 && rotation <= 2e-6, "{robot:?} {q:?} -> {answer:?}: {position} {rotation}");
                assert!(solution["position_error"].as_f64().expect("a number") <= 1e-6);
            }
        }
    }
    // Another frame than the tool: the elbow's link frame of the Puma, its origin alone.
    let q = [0.3, -0.5, 0.8, 0.2, 0.6, -0.4];
    let loaded = scara_io::load(&puma()).expect("loads");
    let elbow = scara_core::frame_pose(&loaded.robot, &q, scara_core::Frame::Link(2)).expect("fk");
    let (xyz, _) = xyz_rpy(&elbow);
    let robot = puma();
    let (code, doc, stderr) = json(&["ik", s(&robot), "--xyz", &list(&xyz), "--position-only", "--frame", "elbow"]);
    assert_eq!(code, Some(0), "{stderr}");
    let answer = floats(&doc["solutions"][0]["q"]);
    let reached = scara_core::frame_pose(&loaded.robot, &answer, scara_core::Frame::Link(2)).expect("fk");
    assert!(apart(&reached, &elbow).0 <= 1e-6, "{answer:?}");
    // Without a robot file, the built-in seed SCARA: the same robot as the example.
    let q = [0.4, 0.8, 0.1];
    let (xyz, rpy) = xyz_rpy(&tool_pose(&scara(), &q));
    let (code, doc, _) = json(&["ik", "--xyz", &list(&xyz), "--rpy", &list(&rpy)]);
    assert_eq!((code, doc["robot"].as_str()), (Some(0), Some("seed-scara")));
    let (position, _) = apart(&tool_pose(&scara(), &floats(&doc["solutions"][0]["q"])), &tool_pose(&scara(), &q));
    assert!(position <= 1e-6);
}

#[test]
fn degrees_read_the_angles_and_the_seed_as_degrees() {
    let q = [0.3, -0.5, 0.8, 0.2, 0.6, -0.4];
    let pose = tool_pose(&puma(), &q);
    let (xyz, rpy) = xyz_rpy(&pose);
    let degrees = rpy.map(f64::to_degrees);
    let seed = q.map(f64::to_degrees);
    let robot = puma();
    let args = ["ik", s(&robot), "--xyz", &list(&xyz), "--rpy", &list(&degrees), "--deg", "--q0", &list(&seed)];
    let (code, doc, stderr) = json(&args);
    assert_eq!(code, Some(0), "{stderr}");
    // Seeded at the answer, the solve is already there.
    let answer = floats(&doc["solutions"][0]["q"]);
    assert!(answer.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6), "{answer:?}");
    assert_eq!(doc["solutions"][0]["iterations"].as_u64(), Some(0), "{doc}");
}

#[test]
fn all_gives_both_elbows_of_the_seed_scara_and_the_eight_of_the_puma() {
    let q = [0.4, 0.8, 0.1];
    let pose = tool_pose(&scara(), &q);
    let (xyz, _) = xyz_rpy(&pose);
    let robot = scara();
    let args = ["ik", s(&robot), "--xyz", &list(&xyz), "--position-only", "--all", "--q0", &list(&q)];
    let (code, doc, stderr) = json(&args);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(doc["method"], "analytic");
    let solutions = doc["solutions"].as_array().expect("solutions");
    assert_eq!(solutions.len(), 2, "{doc}");
    let qs: Vec<Vec<f64>> = solutions.iter().map(|s| floats(&s["q"])).collect();
    // Nearest --q0 first: the q the pose came from; then the other elbow.
    assert!(qs[0].iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9), "{qs:?}");
    assert!((qs[1][1] + q[1]).abs() < 1e-9, "the other elbow: {qs:?}");
    for (s, answer) in solutions.iter().zip(&qs) {
        assert_eq!(s["success"], true);
        let (position, _) = apart(&tool_pose(&scara(), answer), &pose);
        assert!(position <= 1e-9, "{answer:?}");
    }
    // CSV: the columns of a batch, a row per solution.
    let out = ok(&[&args[..], &["-f", "csv"]].concat());
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("q_j1,q_j2,q_j3,success,position_error,rotation_error,iterations,restarts"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2);
    for (row, answer) in rows.iter().zip(&qs) {
        let read: Vec<f64> = row[..3].iter().map(|c| c.parse().expect("a number")).collect();
        assert_eq!(&read, answer);
        assert_eq!(row[3], "true");
    }
    // The table numbers them.
    let table = ok(&args);
    assert!(
        table.contains("solution") && table.lines().filter(|l| l.starts_with("1 ") || l.starts_with("2 ")).count() == 2,
        "{table}"
    );

    let q = [0.3, -0.5, 0.8, 0.2, 0.6, -0.4];
    let pose = tool_pose(&puma(), &q);
    let (xyz, rpy) = xyz_rpy(&pose);
    let robot = puma();
    let (code, doc, stderr) =
        json(&["ik", s(&robot), "--xyz", &list(&xyz), "--rpy", &list(&rpy), "--all", "--q0", &list(&q)]);
    assert_eq!(code, Some(0), "{stderr}");
    let solutions = doc["solutions"].as_array().expect("solutions");
    // Of the arm's eight, those within the example file's joint limits; the q the pose came from first.
    assert!(solutions.len() >= 2, "{doc}");
    let qs: Vec<Vec<f64>> = solutions.iter().map(|s| floats(&s["q"])).collect();
    assert!(qs[0].iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9), "{qs:?}");
    for (k, (s, answer)) in solutions.iter().zip(&qs).enumerate() {
        let (position, rotation) = apart(&tool_pose(&puma(), answer), &pose);
        assert!(position <= 1e-8 && rotation <= 1e-8 && s["success"] == true, "{s}");
        assert!(
            qs[..k].iter().all(|other| other.iter().zip(answer).any(|(a, b)| (a - b).abs() > 1e-6)),
            "twice: {qs:?}"
        );
    }
    // A frame on the last link named by --frame: the flange's link frame.
    let loaded = scara_io::load(&robot).expect("loads");
    let flange = scara_core::frame_pose(&loaded.robot, &q, scara_core::Frame::Link(5)).expect("fk");
    let (xyz, rpy) = xyz_rpy(&flange);
    let args = ["ik", s(&robot), "--xyz", &list(&xyz), "--rpy", &list(&rpy), "--all", "--frame", "flange"];
    let (code, doc, stderr) = json(&[&args[..], &["--q0", &list(&q)]].concat());
    assert_eq!(code, Some(0), "{stderr}");
    let solutions = doc["solutions"].as_array().expect("solutions");
    assert!(solutions.len() >= 2, "{doc}");
    for s in solutions {
        let answer = floats(&s["q"]);
        let reached = scara_core::frame_pose(&loaded.robot, &answer, scara_core::Frame::Link(5)).expect("fk");
        let (position, rotation) = apart(&reached, &flange);
        assert!(position <= 1e-8 && rotation <= 1e-8 && s["success"] == true, "{s}");
    }
}

#[test]
fn an_unreachable_pose_exits_1_with_the_nearest_q_and_success_false() {
    // The seed's arms reach 2 m at most.
    let robot = scara();
    let base = ["ik", s(&robot), "--xyz", "3,0.5,0.1", "--position-only", "--restarts", "3"];
    let (code, doc, stderr) = json(&base);
    assert_eq!(code, Some(1), "{stderr}");
    let solution = &doc["solutions"][0];
    assert_eq!(solution["success"], false);
    assert_eq!(solution["restarts"].as_u64(), Some(3));
    // The nearest q found: the arm stretched out towards the target, 3 − 2 m short of it.
    let error = solution["position_error"].as_f64().expect("a number");
    assert!((error - (3.0f64.hypot(0.5) - 2.0)).abs() < 1e-4, "{error}");
    assert!(stderr.contains("no solution: the nearest q found is"), "{stderr}");
    // Every format is well-formed all the same.
    let o = run(&[&base[..], &["-f", "csv"]].concat());
    assert_eq!(o.status.code(), Some(1));
    let csv = text(&o.stdout);
    assert_eq!(csv.lines().count(), 2, "{csv}");
    assert_eq!(csv.lines().nth(1).map(|l| l.split(',').nth(3)), Some(Some("false")), "{csv}");
    // Analytic: no solution at all, an empty list.
    let (code, doc, stderr) = json(&["ik", s(&scara()), "--xyz", "3,0.5,0.1", "--position-only", "--all"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert_eq!(doc["solutions"], serde_json::json!([]));
    assert!(stderr.contains("no analytic solution"), "{stderr}");
}

/// A CSV of the Puma's tool poses along a joint path, with angles or a quaternion.
fn puma_path(steps: usize, quaternion: bool) -> (String, Vec<Matrix4<f64>>) {
    let mut csv = String::from(if quaternion { "x,y,z,qw,qx,qy,qz,note\n" } else { "roll,pitch,yaw,x,y,z\n" });
    let mut poses = Vec::new();
    for k in 0..steps {
        let t = k as f64 * 0.05;
        let q = [0.3 + t, -0.5 + 0.5 * t, 0.8 - t, 0.2, 0.6 + 0.3 * t, -0.4];
        let pose = tool_pose(&puma(), &q);
        let (xyz, rpy) = xyz_rpy(&pose);
        if quaternion {
            let r = UnitQuaternion::from_matrix(&pose.fixed_view::<3, 3>(0, 0).into_owned());
            csv += &format!("{},{},{},{},{},\"step, {k}\"\n", list(&xyz), r.w, r.i, r.j, r.k);
        } else {
            csv += &format!("{},{}\n", list(&rpy), list(&xyz));
        }
        poses.push(pose);
    }
    (csv, poses)
}

fn csv_rows(out: &str) -> Vec<Vec<String>> {
    out.lines().skip(1).map(|l| l.split(',').map(String::from).collect()).collect()
}

#[test]
fn a_batch_of_poses_along_a_path_solves_each_pose_and_moves_the_joints_continuously() {
    let (csv, poses) = puma_path(12, false);
    let file = temp_file("puma-path.csv", &csv);
    let first = "0.3,-0.5,0.8,0.2,0.6,-0.4";
    let out = ok(&["ik", s(&puma()), "--poses", s(&file), "--path", "--q0", first, "-f", "csv"]);
    let header: Vec<&str> = out.lines().next().expect("a header").split(',').collect();
    assert_eq!(header[..2], ["q_waist", "q_shoulder"]);
    assert_eq!(header[6..], ["success", "position_error", "rotation_error", "iterations", "restarts"]);
    let rows = csv_rows(&out);
    assert_eq!(rows.len(), poses.len());
    let mut previous: Option<Vec<f64>> = None;
    for (row, pose) in rows.iter().zip(&poses) {
        let q: Vec<f64> = row[..6].iter().map(|c| c.parse().expect("a number")).collect();
        assert_eq!(row[6], "true", "{row:?}");
        let (position, rotation) = apart(&tool_pose(&puma(), &q), pose);
        assert!(position <= 1e-6 && rotation <= 2e-6, "{row:?}");
        // Steps of at most 0.05 rad a joint: no branch flip.
        if let Some(p) = &previous {
            let step = q.iter().zip(p).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(step < 0.1, "a jump of {step} rad: {p:?} -> {q:?}");
        }
        previous = Some(q);
    }
    // Each pose after the first solved from the previous pose's answer: as a
    // solve of that pose alone seeded there, to the bit.
    for k in 1..4 {
        let (xyz, rpy) = xyz_rpy(&poses[k]);
        let seed = rows[k - 1][..6].join(",");
        let alone = ok(&["ik", s(&puma()), "--xyz", &list(&xyz), "--rpy", &list(&rpy), "--q0", &seed, "-f", "csv"]);
        assert_eq!(alone.lines().nth(1).map(String::from), Some(rows[k].join(",")), "pose {k}");
    }
    // The same poses as quaternions (and a quoted column beside), from standard input, as JSON.
    let (csv, _) = puma_path(12, true);
    let robot = puma();
    let o = run_with_stdin(&["ik", s(&robot), "--poses", "-", "--path", "--q0", first, "-f", "json"], csv.as_bytes());
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let doc: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let rows_json = doc.as_array().expect("an array");
    assert_eq!(rows_json.len(), rows.len());
    for (object, row) in rows_json.iter().zip(&rows) {
        assert_eq!(object["success"], true);
        let q = floats(&object["q"]);
        let expected: Vec<f64> = row[..6].iter().map(|c| c.parse().expect("a number")).collect();
        assert!(q.iter().zip(&expected).all(|(a, b)| (a - b).abs() < 1e-6), "{q:?} {expected:?}");
    }
}

#[test]
fn a_batch_with_an_unreachable_pose_writes_every_row_and_exits_1() {
    let csv = "x,y,z\n1.2,0.5,0.3\n3,0,0\n\n# a comment\n1.1,0.6,0.3\n";
    let file = temp_file("scara-batch.csv", csv);
    for format in ["csv", "table"] {
        let o = run(&["ik", s(&scara()), "--poses", s(&file), "--position-only", "--restarts", "2", "-f", format]);
        assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
        assert!(text(&o.stderr).contains("1 of 3 poses not solved"), "{}", text(&o.stderr));
        let out = text(&o.stdout);
        let success: Vec<&str> =
            out.lines().skip(1).map(|l| l.split([',', ' ']).filter(|c| !c.is_empty()).nth(3).unwrap_or("")).collect();
        assert_eq!(success, ["true", "false", "true"], "{out}");
    }
    // With -o, the file is written whole, failures and all.
    let dir = fresh_dir("batch-output");
    let o = bin()
        .args([
            "ik",
            s(&scara()),
            "--poses",
            s(&file),
            "--position-only",
            "--restarts",
            "2",
            "-f",
            "csv",
            "-o",
            "q.csv",
        ])
        .current_dir(&dir)
        .output()
        .expect("runs");
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    assert_eq!(std::fs::read_to_string(dir.join("q.csv")).expect("written").lines().count(), 4);
    assert!(leftovers(&dir).is_empty());
}

/// Runs `args` and expects exit 2 with a message holding every one of `needles`, and no panic.
#[track_caller]
fn refused(args: &[&str], needles: &[&str]) {
    let o = run(args);
    let stderr = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
    for needle in needles {
        assert!(stderr.contains(needle), "{args:?}: no {needle:?} in {stderr}");
    }
    assert!(!stderr.contains("internal error") && !stderr.contains("panicked"), "{stderr}");
}

#[test]
fn hostile_command_lines_exit_2_naming_the_flag_and_the_quantity() {
    let robot = scara();
    let r = s(&robot);
    let p = puma();
    let at = ["--xyz", "1.2,0.5,0.3"];
    let with = |more: &[&'static str]| -> Vec<String> {
        ["ik", r].iter().chain(&at).chain(more).map(|x| x.to_string()).collect()
    };
    let cases: Vec<(Vec<String>, Vec<&str>)> = vec![
        (
            vec!["ik".into(), r.into(), "--xyz".into(), "1,2".into(), "--position-only".into()],
            vec!["--xyz 1,2", "2 numbers, not 3"],
        ),
        (
            vec!["ik".into(), r.into(), "--xyz".into(), "1,nan,2".into(), "--position-only".into()],
            vec!["--xyz", "`nan` is not a finite number"],
        ),
        (
            vec!["ik".into(), r.into(), "--xyz".into(), "1,2,inf".into(), "--position-only".into()],
            vec!["`inf` is not a finite number"],
        ),
        (
            vec!["ik".into(), r.into(), "--xyz".into(), "1,,2".into(), "--position-only".into()],
            vec!["`` is not a finite number"],
        ),
        (
            vec!["ik".into(), r.into(), "--xyz".into(), "1,2,3,4".into(), "--position-only".into()],
            vec!["4 numbers, not 3"],
        ),
        (with(&["--rpy", "0,0"]), vec!["--rpy 0,0", "2 numbers, not 3"]),
        (with(&["--rpy", "0,x,0"]), vec!["--rpy", "`x` is not a finite number"]),
        (with(&["--quat", "0,0,0,0"]), vec!["--quat 0,0,0,0", "not a unit quaternion: its norm is 0"]),
        (with(&["--quat", "1,1,0,0"]), vec!["not a unit quaternion: its norm is 1.414"]),
        (with(&["--quat", "1,0,0"]), vec!["3 numbers, not 4"]),
        (with(&[]), vec!["give the orientation with --rpy R,P,Y or --quat W,X,Y,Z, or --position-only"]),
        (with(&["--rpy", "0,0,0", "--quat", "1,0,0,0"]), vec!["cannot be used with"]),
        (with(&["--rpy", "0,0,0", "--position-only"]), vec!["cannot be used with"]),
        (with(&["--position-only", "--frame", "nowhere"]), vec!["--frame", "nowhere", "its frames"]),
        (with(&["--position-only", "--q0", "1,2"]), vec!["--q0 has 2 values", "3 joints (j1, j2, j3)"]),
        (with(&["--position-only", "--q0", "1,a,2"]), vec!["--q0: `a` is not a number"]),
        (with(&["--position-only", "--q0", "1,NaN,2"]), vec!["--q0: `NaN` is not a finite number"]),
        (with(&["--position-only", "--position-tolerance", "0"]), vec!["--position-tolerance 0"]),
        (with(&["--position-only", "--rotation-tolerance", "-1"]), vec!["--rotation-tolerance -1"]),
        (with(&["--position-only", "--position-tolerance", "nan"]), vec!["--position-tolerance NaN"]),
        (with(&["--position-only", "--timeout", "0"]), vec!["--timeout 0: expected a number of seconds > 0"]),
        (with(&["--position-only", "--timeout", "-2"]), vec!["--timeout -2"]),
        (with(&["--position-only", "--restarts", "-1"]), vec!["--restarts"]),
        (with(&["--position-only", "--max-iterations", "many"]), vec!["--max-iterations"]),
        (with(&["--position-only", "--path"]), vec!["cannot be used with '--path'"]),
        (with(&["--position-only", "--deg"]), vec!["--deg"]),
        (
            with(&["--position-only", "--all", "--frame", "j2"]),
            vec!["no analytic inverse kinematics", "frame on the last link"],
        ),
        (with(&["--position-only", "--all", "--restarts", "3"]), vec!["cannot be used with"]),
        (vec!["ik".into(), r.into()], vec!["--xyz"]),
        (
            vec!["ik".into(), r.into(), "--xyz".into(), "1e300,0,0".into(), "--position-only".into()],
            vec!["--xyz: the distance to the target is too large"],
        ),
        (
            vec!["ik".into(), r.into(), "--xyz".into(), "1e400,0,0".into(), "--position-only".into()],
            vec!["`1e400` is not a finite number"],
        ),
        (
            vec![
                "ik".into(),
                s(&p).into(),
                "--xyz".into(),
                "0.4,0.1,0.3".into(),
                "--position-only".into(),
                "--all".into(),
            ],
            vec!["infinitely many solutions", "6 joints"],
        ),
        (
            vec![
                "ik".into(),
                s(&example("arm_mdh.toml")).into(),
                "--xyz".into(),
                "0.3,0.1,0.2".into(),
                "--rpy".into(),
                "0,0,0".into(),
                "--all".into(),
            ],
            vec!["no analytic inverse kinematics fits the robot"],
        ),
        (
            vec!["ik".into(), "missing.toml".into(), "--xyz".into(), "0,0,0".into(), "--position-only".into()],
            vec!["missing.toml"],
        ),
    ];
    for (args, needles) in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        refused(&args, needles);
    }
    assert_eq!(cases.len(), 34);
}

#[test]
fn hostile_pose_files_exit_2_naming_the_file_line_and_column() {
    let robot = scara();
    let r = s(&robot);
    let cases: [(&str, &str, bool, &[&str]); 12] = [
        ("no-z.csv", "x,y,roll,pitch,yaw\n1,2,0,0,0\n", false, &["no-z.csv:1:", "no column z"]),
        ("no-orientation.csv", "x,y,z\n1,2,3\n", false, &["no-orientation.csv:1:", "gives no orientation"]),
        ("no-yaw.csv", "x,y,z,roll,pitch\n1,2,3,0,0\n", false, &[":1:", "no column yaw"]),
        ("both.csv", "x,y,z,roll,pitch,yaw,qw,qx,qy,qz\n", false, &["give one of them"]),
        ("twice.csv", "x,y,z,x\n1,2,3,4\n", true, &["twice.csv:1:7", "given twice"]),
        (
            "nan.csv",
            "x,y,z,roll,pitch,yaw\n1.2,0.5,0.3,0,0,0\n1,nan,0,0,0,0\n",
            false,
            &["nan.csv:3:3", "column y: `nan`"],
        ),
        ("zero.csv", "x,y,z,qw,qx,qy,qz\n1,2,3,0,0,0,0\n", false, &["zero.csv:2:7", "its norm is 0"]),
        (
            "short.csv",
            "x,y,z\n1.2,0.5,0.3\n1,2\n",
            true,
            &["short.csv:3:", "this row has 2 columns, but the header has 3"],
        ),
        ("numbers.csv", "1,2,3\n", true, &["numbers.csv:1:", "no header"]),
        ("empty.csv", "", true, &["empty.csv", "is empty"]),
        ("text.csv", "x,y,z\n1,2,three\n", true, &["text.csv:2:5", "column z: `three`"]),
        ("far.csv", "x,y,z\n1.2,0.5,0.3\n1e300,0,0\n", true, &["far.csv:3: the distance to the target is too large"]),
    ];
    for (name, csv, position_only, needles) in cases {
        let file = temp_file(name, csv);
        let mut args = vec!["ik", r, "--poses", s(&file), "-f", "csv"];
        if position_only {
            args.push("--position-only");
        }
        refused(&args, needles);
    }
    let dir = fresh_dir("pose-file-inputs");
    refused(&["ik", r, "--poses", s(&dir.join("missing.csv")), "--position-only"], &["missing.csv", "no such file"]);
    refused(&["ik", r, "--poses", s(&dir), "--position-only"], &["is a directory, not a poses file"]);
    refused(&["ik", r, "--poses", s(&dir), "--xyz", "1,2,3"], &["cannot be used with"]);
    // -o over the poses file would replace the input it reads.
    let file = temp_file("in-and-out.csv", "x,y,z\n1.2,0.5,0.3\n");
    refused(&["ik", r, "--poses", s(&file), "--position-only", "-o", s(&file)], &["is the --poses file"]);
    assert_eq!(std::fs::read_to_string(&file).expect("kept"), "x,y,z\n1.2,0.5,0.3\n");
    // A bad row after good ones: the rows before it were written (streamed), the error names its line.
    let file = temp_file("late.csv", "x,y,z\n1.2,0.5,0.3\n1.1,0.6,0.3\n1,2,oops\n");
    let o = run(&["ik", r, "--poses", s(&file), "--position-only", "-f", "csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(text(&o.stdout).lines().count(), 3, "{}", text(&o.stdout));
    assert!(text(&o.stderr).contains("late.csv:4:5"), "{}", text(&o.stderr));
}

#[cfg(unix)]
#[test]
fn each_pose_of_a_stream_is_written_as_it_is_solved_and_ctrl_c_keeps_the_rows() {
    use std::io::BufRead;
    let robot = scara();
    let mut child = spawn_piped(&["ik", s(&robot), "--poses", "-", "--position-only", "-f", "csv"]);
    let mut input = child.stdin.take().expect("stdin");
    input.write_all(b"x,y,z\n1.2,0.5,0.3\n1.1,0.6,0.3\n").expect("poses written");
    input.flush().expect("flushed");
    // The input stays open: the rows of the poses read so far come all the same.
    let (sender, received) = std::sync::mpsc::channel();
    let stdout = child.stdout.take().expect("stdout");
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines() {
            let Ok(line) = line else { return };
            if sender.send(line).is_err() {
                return;
            }
        }
    });
    let mut lines = Vec::new();
    while lines.len() < 3 {
        let line = received.recv_timeout(std::time::Duration::from_secs(60)).expect("a row while the input is open");
        lines.push(line);
    }
    assert!(lines[1].ends_with(",true,") || lines[1].contains(",true,"), "{lines:?}");
    assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) }, 0);
    let status = child.wait().expect("ends");
    drop(input);
    assert_eq!(status.code(), Some(130));
    assert_eq!(lines[0], "q_j1,q_j2,q_j3,success,position_error,rotation_error,iterations,restarts");
}

#[test]
fn a_timeout_bounds_each_solve_and_a_reader_that_leaves_ends_the_stream_quietly() {
    let robot = scara();
    let started = std::time::Instant::now();
    let many = ["--restarts", "100000000", "--max-iterations", "1000"];
    let (code, doc, _) =
        json(&[&["ik", s(&robot), "--xyz", "3,0,0", "--position-only", "--timeout", "0.05"][..], &many].concat());
    assert_eq!(code, Some(1));
    assert!(started.elapsed().as_secs() < 30, "{:?}", started.elapsed());
    let restarts = doc["solutions"][0]["restarts"].as_u64().expect("a count");
    assert!(restarts < 100_000_000, "{restarts}");
    // `| head -2`: the rows stop once their reader has gone, without an error.
    let rows: String =
        (0..3000).map(|k| format!("{},{},0.3\n", 1.2 - k as f64 * 1e-4, 0.5 + k as f64 * 1e-4)).collect();
    let file = temp_file("long.csv", format!("x,y,z\n{rows}"));
    let mut child = spawn_piped(&["ik", s(&robot), "--poses", s(&file), "--position-only", "--path", "-f", "csv"]);
    let mut stdout = child.stdout.take().expect("stdout");
    let mut first = [0u8; 64];
    std::io::Read::read_exact(&mut stdout, &mut first).expect("the first bytes");
    drop(stdout);
    let o = child.wait_with_output().expect("ends");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stderr).is_empty(), "{}", text(&o.stderr));
}

/// The fenced `console` blocks of docs/ik.md: each `$ ` line's command and the lines under it.
fn documented_runs() -> Vec<(String, String)> {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/ik.md")).expect("docs");
    let mut runs = Vec::new();
    let mut block: Option<Vec<&str>> = None;
    for line in doc.lines() {
        match (&mut block, line) {
            (None, "```console") => block = Some(Vec::new()),
            (Some(lines), "```") => {
                let command = lines[0].strip_prefix("$ ").expect("a command first").to_string();
                let output = lines[1..].iter().map(|l| format!("{l}\n")).collect();
                runs.push((command, output));
                block = None;
            }
            (Some(lines), _) => lines.push(line),
            (None, _) => {}
        }
    }
    runs
}

#[test]
fn the_documented_examples_print_what_the_docs_say() {
    let runs = documented_runs();
    assert!(runs.len() >= 3, "{runs:?}");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    for (command, expected) in runs {
        let words: Vec<&str> = command.split_whitespace().collect();
        assert_eq!(words[0], "scara-cli", "{command}");
        let o = bin().args(&words[1..]).current_dir(&root).output().expect("runs");
        assert!(matches!(o.status.code(), Some(0 | 1)), "{command}: {}", text(&o.stderr));
        assert_eq!(text(&o.stdout), expected, "{command}");
    }
}

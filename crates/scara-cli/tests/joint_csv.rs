//! The CSV files of joint columns the CLI writes and reads: whatever a
//! joint's name holds (a comma, a quote, spaces), `simulate -f csv` reads
//! back in `torques --states`, `identify` and `simulate --motion`; the table
//! of `torques --states` keeps its columns apart; files with old Mac line
//! endings read as the same file with LF.

use crate::common;

use common::{fresh_dir, ok, ok_json, run, s, text};

/// Three joints whose names a naive CSV reader or writer gets wrong.
const ODD_NAMES: [&str; 3] = ["a,b", "a\"b", " inner space "];

/// A planar arm of three revolute joints named `names`, moving through
/// waypoints that excite every base parameter.
fn odd_robot(names: [&str; 3]) -> String {
    let mut toml = "name = \"odd\"\n".to_string();
    for (k, name) in names.iter().enumerate() {
        let a = 0.5 - 0.1 * k as f64;
        let escaped = name.replace('"', "\\\"");
        toml.push_str(&format!(
            "[[joints]]\nname = \"{escaped}\"\na = {a}\nmass = {}\ncom = [{}, 0, 0]\n",
            1.0,
            -a / 2.0
        ));
    }
    toml.push_str(
        "[motion]\ntype = \"quintic\"\ntimes = [0, 0.4, 0.8, 1.2, 1.6, 2.0, 2.4, 2.8, 3.2, 3.6, 4.0]\n\
         q = [[-1.4, 1.3, 1.0], [-0.9, 0.0, -0.2], [0.6, 1.1, -1.6], [-1.8, 1.3, -0.2], [1.0, -1.9, -0.2], \
         [0.8, -1.0, 1.7], [1.6, -1.8, -1.8], [0.1, 1.7, -0.4], [-1.1, -0.3, -1.8], [-1.1, -0.2, 0.0], [-1.0, -1.0, -1.1]]\n\
         qd = [[-0.2, -1.2, -2.8], [2.0, 0.3, 0.8], [-1.8, 2.9, 2.1], [-2.2, -1.0, 1.3], [1.2, 2.6, -0.4], \
         [1.9, 1.0, -1.1], [0.5, 2.2, 2.0], [0.0, 0.5, -2.7], [-1.5, 1.7, -0.5], [-1.9, 0.2, 1.2], [1.0, -0.7, -0.3]]\n",
    );
    toml
}

/// The numbers of a CSV's rows (its header skipped).
fn numbers(csv: &str) -> Vec<Vec<f64>> {
    csv.lines().skip(1).map(|l| l.split(',').map(|c| c.parse().expect("a number")).collect()).collect()
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance * b.abs().max(1.0)
}

#[test]
fn joints_named_with_commas_quotes_and_spaces_round_trip_simulate_states_and_identify() {
    let dir = fresh_dir("odd-names");
    let robot = dir.join("odd.toml");
    std::fs::write(&robot, odd_robot(ODD_NAMES)).unwrap();
    let run_csv = dir.join("run.csv");
    ok(&["simulate", s(&robot), "--dt", "0.01", "-f", "csv", "-o", s(&run_csv)]);
    let written = std::fs::read_to_string(&run_csv).unwrap();
    assert!(written.starts_with("t,\"q_a,b\",\"q_a\"\"b\",q_ inner space ,"), "{written:.80}");
    let simulated = numbers(&written);
    assert!(simulated.len() > 100);

    // torques --states: the same torques as simulate's rnea_ columns, under quoted titles.
    let tau = ok(&["torques", s(&robot), "--states", s(&run_csv), "-f", "csv"]);
    assert_eq!(tau.lines().next(), Some("\"tau_a,b\",\"tau_a\"\"b\",tau_ inner space "));
    let rows = numbers(&tau);
    assert_eq!(rows.len(), simulated.len());
    for (row, sample) in rows.iter().zip(&simulated) {
        let rnea = &sample[sample.len() - 3..];
        assert!(row.iter().zip(rnea).all(|(a, b)| close(*a, *b, 1e-12)), "{row:?} != {rnea:?}");
    }

    // identify: every joint found, the robot file's parameters recovered.
    let report = ok_json(&["identify", s(&robot), s(&run_csv), "--ols"]);
    let joints: Vec<&str> = report["joints"].as_array().unwrap().iter().map(|j| j["name"].as_str().unwrap()).collect();
    assert_eq!(joints, ODD_NAMES);
    for p in report["base_parameters"].as_array().unwrap() {
        let (estimate, prior) = (p["estimate"].as_f64().unwrap(), p["prior"].as_f64().unwrap());
        assert!(close(estimate, prior, 1e-6), "{p}");
    }

    // The same CSV as a motion: its columns found by name, the torques again.
    let again = ok(&["simulate", s(&robot), "--motion", s(&run_csv), "--dt", "0.01", "-f", "csv"]);
    let again = numbers(&again);
    assert_eq!(again.len(), simulated.len());
    for (a, b) in again.iter().zip(&simulated) {
        assert!(a.iter().zip(b).all(|(x, y)| close(*x, *y, 1e-9)), "{a:?} != {b:?}");
    }
}

#[test]
fn a_joint_differing_only_by_spaces_is_told_apart_by_the_quoted_name() {
    let dir = fresh_dir("space-names");
    let robot = dir.join("spaces.toml");
    std::fs::write(&robot, odd_robot(["e", " e", "e "])).unwrap();
    let run_csv = dir.join("run.csv");
    ok(&["simulate", s(&robot), "--duration", "0.5", "--dt", "0.01", "-f", "csv", "-o", s(&run_csv)]);
    let tau = ok(&["torques", s(&robot), "--states", s(&run_csv), "-f", "csv"]);
    let simulated = numbers(&std::fs::read_to_string(&run_csv).unwrap());
    for (row, sample) in numbers(&tau).iter().zip(&simulated) {
        assert!(row.iter().zip(&sample[sample.len() - 3..]).all(|(a, b)| close(*a, *b, 1e-12)));
    }
    // A hand-written space that could stand for two joints is refused, naming both.
    let states = dir.join("hand.csv");
    std::fs::write(&states, "q_e,q_ e,q_e , qd_e,qd_ e,qd_e ,qdd_e,qdd_ e,qdd_e \n").unwrap();
    let o = run(&["torques", s(&robot), "--states", s(&states)]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("hand.csv:1:15:") && err.contains("could be joint \"e\" or \" e\" or \"e \""), "{err}");
}

#[test]
fn the_states_table_keeps_long_titles_apart_and_aligned() {
    let dir = fresh_dir("long-titles");
    let robot = dir.join("arm.toml");
    std::fs::write(&robot, odd_robot(["shoulder_pan_joint", "shoulder_lift_joint", "e"])).unwrap();
    let states = dir.join("states.csv");
    let header = "q_shoulder_pan_joint,q_shoulder_lift_joint,q_e,qd_shoulder_pan_joint,qd_shoulder_lift_joint,qd_e,\
                  qdd_shoulder_pan_joint,qdd_shoulder_lift_joint,qdd_e";
    std::fs::write(&states, format!("{header}\n0,0,0,0,0,0,1,2,3\n1,2,3,4,5,6,-100,200,-300\n")).unwrap();
    let table = ok(&["torques", s(&robot), "--states", s(&states)]);
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(lines.len(), 3, "{table}");
    let titles: Vec<&str> = lines[0].split_whitespace().collect();
    assert_eq!(titles, ["tau_shoulder_pan_joint", "tau_shoulder_lift_joint", "tau_e"], "{table}");
    // Right-aligned: every row's numbers end where the titles end.
    let ends = |line: &str| -> Vec<usize> {
        let chars: Vec<char> = line.chars().collect();
        (0..chars.len()).filter(|&i| chars[i] != ' ' && chars.get(i + 1).is_none_or(|c| *c == ' ')).collect()
    };
    for line in &lines[1..] {
        assert_eq!(ends(line), ends(lines[0]), "{table}");
    }
}

#[test]
fn files_with_old_mac_line_endings_read_as_with_line_feeds() {
    let dir = fresh_dir("cr-only");
    let toml = odd_robot(["j1", "j2", "j3"]);
    let (lf, cr) = (dir.join("lf.toml"), dir.join("cr.toml"));
    std::fs::write(&lf, &toml).unwrap();
    std::fs::write(&cr, toml.replace('\n', "\r")).unwrap();
    assert_eq!(ok(&["info", s(&cr), "-f", "json"]), ok(&["info", s(&lf), "-f", "json"]));
    // A fault in such a file is on the line an editor shows it on.
    std::fs::write(&cr, toml.replacen("mass = 1", "mass = -1", 1).replace('\n', "\r")).unwrap();
    let o = run(&["check", s(&cr)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("cr.toml:5:"), "{}", text(&o.stderr));
    // URDF likewise.
    let urdf = dir.join("lf.urdf");
    ok(&["convert", s(&lf), "--to", "urdf", "-o", s(&urdf)]);
    let cr_urdf = dir.join("cr.urdf");
    std::fs::write(&cr_urdf, std::fs::read_to_string(&urdf).unwrap().replace('\n', "\r")).unwrap();
    assert_eq!(ok(&["info", s(&cr_urdf), "-f", "json"]), ok(&["info", s(&urdf), "-f", "json"]));
    // And the CSVs: states, a recording and a motion.
    let run_csv = dir.join("run.csv");
    ok(&["simulate", s(&lf), "--dt", "0.01", "-f", "csv", "-o", s(&run_csv)]);
    let cr_csv = dir.join("cr.csv");
    std::fs::write(&cr_csv, std::fs::read_to_string(&run_csv).unwrap().replace('\n', "\r")).unwrap();
    for args in [
        vec!["torques", s(&lf), "--states"],
        vec!["identify", s(&lf), "--ols", "-f", "csv"],
        vec!["simulate", s(&lf), "--dt", "0.01", "-f", "csv", "--motion"],
    ] {
        let with = |file: &str| ok(&[args.as_slice(), &[file]].concat()).replace(file, "FILE");
        assert_eq!(with(s(&cr_csv)), with(s(&run_csv)), "{args:?}");
    }
}

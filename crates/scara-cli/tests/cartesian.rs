//! `simulate` on a Cartesian motion: a pick-and-place of the seed SCARA
//! given as tool positions, in the robot file or by `--motion`, sized by
//! `--report`; its torques are the empty robot's before the pick and after
//! the place, and the loaded robot's in between (checked by `torques
//! --states` on a robot file with that `[payload]`, at the run's own states).

use crate::common;

use common::{example, ok, ok_json, run, s, temp_file, text};

/// The seed SCARA's file with the example pick-and-place as its `[motion]`.
fn robot_with_motion() -> String {
    let robot = std::fs::read_to_string(example("scara.toml")).expect("the seed's file");
    let motion = std::fs::read_to_string(example("motions/pick_and_place.toml")).expect("the example motion");
    format!("{robot}\n[motion]\n{}", motion.replace("[[waypoints]]", "[[motion.waypoints]]"))
}

/// The rows of a CSV as numbers, with the header.
fn table(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines.next().expect("a header").split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.parse().expect("a number")).collect()).collect();
    (header, rows)
}

/// The columns of `header` that start with `prefix`.
fn columns(header: &[String], prefix: &str) -> Vec<usize> {
    (0..header.len()).filter(|&k| header[k].starts_with(prefix)).collect()
}

#[test]
fn a_pick_and_place_given_as_poses_is_sized_with_its_load() {
    let robot = temp_file("pick.toml", robot_with_motion());
    let doc = ok_json(&["simulate", s(&robot), "--report"]);
    let joints = doc["joints"].as_array().expect("joints");
    assert_eq!(joints.len(), 3);
    // The same report from the robot file and from the motion file beside the seed's.
    let by_flag = ok_json(&[
        "simulate",
        s(&example("scara.toml")),
        "--motion",
        s(&example("motions/pick_and_place.toml")),
        "--report",
    ]);
    assert_eq!(by_flag["joints"], doc["joints"]);
    // The quill holds the 2 kg load against gravity: its peak force is the
    // empty quill's and the load's weight, 0.5 · 9.81 + 2 · 9.81 N.
    let quill = joints[2]["peak_effort"].as_f64().expect("a number");
    assert!(quill > 2.5 * 9.81 - 1e-6 && quill < 2.5 * 9.81 + 2.0, "{quill}");

    let csv = ok(&["simulate", s(&robot), "-f", "csv"]);
    let (header, rows) = table(&csv);
    let rnea = columns(&header, "rnea_");
    let empty = temp_file("empty.toml", std::fs::read_to_string(example("scara.toml")).unwrap());
    let loaded = temp_file(
        "loaded.toml",
        format!(
            "{}\n[payload]\nmass = 2.0\ncom = [0.0, 0.0, 0.05]\ninertia = {{ box = {{ size = [0.1, 0.1, 0.1] }} }}\n",
            std::fs::read_to_string(example("scara.toml")).unwrap()
        ),
    );
    let states = temp_file("states.csv", &csv);
    let torques = |file: &std::path::Path| table(&ok(&["torques", s(file), "--states", s(&states), "-f", "csv"])).1;
    let (without, with) = (torques(&empty), torques(&loaded));
    // Which robot each sample was computed on: every sample is one or the other's, to rounding.
    let near = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-9 * (1.0 + y.abs()));
    let mut held = Vec::new();
    for (k, row) in rows.iter().enumerate() {
        let tau: Vec<f64> = rnea.iter().map(|&c| row[c]).collect();
        let (free, holding) = (near(&tau, &without[k]), near(&tau, &with[k]));
        assert!(free != holding, "t = {}: {tau:?} against {:?} and {:?}", row[0], without[k], with[k]);
        held.push(holding);
    }
    // Free, then holding over one span, then free again: the load is picked once and placed once.
    let changes: Vec<usize> = (1..held.len()).filter(|&k| held[k] != held[k - 1]).collect();
    assert_eq!(changes.len(), 2, "{changes:?}");
    assert!(!held[0] && held[changes[0]] && !held[changes[1]] && !held[held.len() - 1]);
    // At the pick, a step in the quill's force: what the load adds there,
    // nearly its weight (the tool barely moving), beside the empty quill's
    // own step as the path turns from slowing down to speeding up; none the millisecond before.
    let (quill_at, pick) = (|k: usize| rows[k][rnea[2]], changes[0]);
    let (step, load) = (quill_at(pick) - quill_at(pick - 1), with[pick][2] - without[pick][2]);
    let own = without[pick][2] - without[pick - 1][2];
    assert!((step - load - own).abs() < 1e-9 && (load.abs() - 2.0 * 9.81).abs() < 0.5, "{step} N: {load} + {own} N");
    assert!(own.abs() < 0.2 && step.abs() > 19.0, "{step} N: {load} + {own} N");
    assert!((quill_at(pick - 1) - quill_at(pick - 2)).abs() < 0.05);
}

#[test]
fn a_forward_run_of_a_motion_with_loads_is_refused() {
    let robot = temp_file("forward.toml", robot_with_motion());
    let o = run(&["simulate", s(&robot), "--forward", "--torque", "computed"]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("picks up and puts down loads, which a forward run does not model"), "{err}");
    assert!(o.stdout.is_empty());
}

#[test]
fn an_unreachable_waypoint_is_refused_at_its_line() {
    let motion = std::fs::read_to_string(example("motions/pick_and_place.toml")).unwrap();
    let far = motion.replacen("xyz = [0.8, 0.9, -0.4]", "xyz = [2.8, 0.9, -0.4]", 1);
    let file = temp_file("far.toml", &far);
    let o = run(&["simulate", s(&example("scara.toml")), "--motion", s(&file)]);
    assert_eq!(o.status.code(), Some(2));
    let line = 1 + far.lines().position(|l| l.starts_with("xyz = [2.8")).unwrap();
    let err = text(&o.stderr);
    assert!(err.contains(&format!("far.toml:{line}:")) && err.contains("motion waypoint 3: at t = "), "{err}");
    assert!(err.contains("out of reach"), "{err}");
}

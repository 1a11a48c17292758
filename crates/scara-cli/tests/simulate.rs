//! `scara-cli simulate`, run as a user runs it. Truths are independent of
//! the code under test: the seed's figures, the closed-form motion q(t) of a
//! constant acceleration, free fall, the `terms` command's mass matrix for
//! the energy, and hand-written motion files.

use crate::common;

use serde_json::Value;

use common::{example, floats, fresh_dir, leftovers, ok, ok_json, run, s, temp_file, text, SEED_TAU};

/// Runs, expects exit 2, returns stderr.
fn bad(args: &[&str]) -> String {
    let o = run(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}\nstdout: {}\nstderr: {}", text(&o.stdout), text(&o.stderr));
    text(&o.stderr)
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

const SEED_Q0: [f64; 3] = [0.0, 0.0, 0.5];
const SEED_QD0: [f64; 3] = [0.5, 0.25, 0.125];

/// q(t) of the seed's constant acceleration q̈ = (1, 1, 1).
fn seed_q(t: f64) -> Vec<f64> {
    (0..3).map(|i| SEED_Q0[i] + SEED_QD0[i] * t + 0.5 * t * t).collect()
}

#[test]
fn seed_run_has_251_samples_and_the_seed_figures_at_t0() {
    let doc = ok_json(&["simulate"]);
    assert_eq!(doc["robot"], "seed-scara");
    assert_eq!(doc["joints"], serde_json::json!(["j1", "j2", "j3"]));
    let samples = doc["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 251);
    let first = &samples[0];
    assert_eq!(first["t"].as_f64(), Some(0.0));
    for method in ["rnea", "lagrange", "closed_form"] {
        let tau = floats(&first["torques"][method]);
        assert!(max_abs_diff(&tau, &SEED_TAU) <= 1e-12, "{method}: {tau:?}");
    }
    let last = samples.last().expect("a last sample");
    assert!((last["t"].as_f64().expect("t") - 0.25).abs() < 1e-12);
    for (k, sample) in samples.iter().enumerate() {
        let t = sample["t"].as_f64().expect("t");
        assert!((t - k as f64 * 1e-3).abs() < 1e-12);
        assert!(max_abs_diff(&floats(&sample["q"]), &seed_q(t)) <= 1e-12);
        assert!(max_abs_diff(&floats(&sample["qdd"]), &[1.0, 1.0, 1.0]) == 0.0);
        let rnea = floats(&sample["torques"]["rnea"]);
        let lagrange = floats(&sample["torques"]["lagrange"]);
        let closed = floats(&sample["torques"]["closed_form"]);
        assert!(max_abs_diff(&rnea, &lagrange) <= 1e-10, "t = {t}");
        assert!(max_abs_diff(&rnea, &closed) <= 1e-10, "t = {t}");
    }
}

#[test]
fn seed_file_gives_the_same_run_as_the_built_in_seed() {
    let built_in = ok_json(&["simulate"]);
    let file = ok_json(&["simulate", s(&example("scara.toml")), "--method", "all"]);
    assert_eq!(file["motion_source"], "[state]");
    assert_eq!(built_in["samples"], file["samples"]);
    // The seed's own run cross-checks its three methods; a robot file's run is RNEA's unless asked.
    assert_eq!(built_in["methods"], serde_json::json!(["rnea", "lagrange", "closed_form"]));
    let rnea = ok_json(&["simulate", s(&example("scara.toml"))]);
    assert_eq!(rnea["methods"], serde_json::json!(["rnea"]));
    for (a, b) in rnea["samples"].as_array().expect("samples").iter().zip(file["samples"].as_array().expect("samples"))
    {
        assert_eq!(a["torques"]["rnea"], b["torques"]["rnea"]);
        assert!(a["torques"].get("lagrange").is_none());
    }
    let rnea_only = ok_json(&["simulate", "--method", "rnea"]);
    assert_eq!(rnea_only["methods"], serde_json::json!(["rnea"]));
    bad(&["simulate", "--forward", "--method", "all"]);
}

#[test]
fn duration_and_dt_set_the_grid() {
    let doc = ok_json(&["simulate", "--duration", "0.1", "--dt", "0.01"]);
    let samples = doc["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 11);
    assert!((samples[10]["t"].as_f64().expect("t") - 0.1).abs() < 1e-12);
}

#[test]
fn csv_has_a_header_and_one_row_per_sample() {
    let out = ok(&["simulate", "--format", "csv"]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 252);
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header.len(), 1 + 6 * 3);
    assert_eq!(&header[..4], ["t", "q_j1", "q_j2", "q_j3"]);
    let rnea = header.iter().position(|h| *h == "rnea_j1").expect("rnea columns");
    assert!(header.contains(&"closed_form_j3"));
    let row: Vec<f64> = lines[1].split(',').map(|c| c.parse().expect("a number")).collect();
    assert!(max_abs_diff(&row[rnea..rnea + 3], &SEED_TAU) <= 1e-12);
}

#[test]
fn table_shows_the_seed_figures_and_the_agreement() {
    let out = ok(&["simulate"]);
    let first = out.lines().nth(2).expect("the first sample");
    for figure in ["2.833333", "-1.000000", "-4.405000"] {
        assert!(first.contains(figure), "{first}");
    }
    assert!(out.contains("251 samples"), "{out}");
    assert!(out.contains("max difference between methods"), "{out}");
    assert!(out.contains("tau j3 (N)") && out.contains("tau j1 (N·m)"), "{out}");
}

#[test]
fn computed_torque_forward_reproduces_the_seed_motion() {
    let doc = ok_json(&["simulate", "--forward", "--torque", "computed"]);
    assert_eq!(doc["mode"], "forward");
    let samples = doc["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 251);
    let mut worst: f64 = 0.0;
    for sample in samples {
        let t = sample["t"].as_f64().expect("t");
        worst = worst.max(max_abs_diff(&floats(&sample["q"]), &seed_q(t)));
    }
    assert!(worst <= 1e-8, "tracking error {worst}");
    // At t = 0 the controller applies exactly the inverse dynamics of the seed's state.
    assert!(max_abs_diff(&floats(&samples[0]["tau"]), &SEED_TAU) <= 1e-9);
}

#[test]
fn zero_torque_the_quill_falls_freely_and_energy_is_conserved() {
    let doc = ok_json(&["simulate", "--forward", "--torque", "zero", "--duration", "0.5"]);
    let samples = doc["samples"].as_array().expect("samples");
    let energy = |sample: &Value| {
        let q = floats(&sample["q"]);
        let qd = floats(&sample["qd"]);
        let list = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
        let terms = ok_json(&["terms", s(&example("scara.toml")), "--q", &list(&q), "--qd", &list(&qd)]);
        let d: Vec<Vec<f64>> = terms["mass_matrix"].as_array().expect("D").iter().map(floats).collect();
        let kinetic: f64 = (0..3).map(|i| (0..3).map(|k| 0.5 * qd[i] * d[i][k] * qd[k]).sum::<f64>()).sum();
        // The SCARA's gravity torques C = ∂V/∂q do not depend on q: V = C·q.
        let gravity = floats(&terms["gravity_torques"]);
        kinetic + gravity.iter().zip(&q).map(|(c, q)| c * q).sum::<f64>()
    };
    let e0 = energy(&samples[0]);
    for sample in [&samples[125], &samples[250], &samples[500]] {
        let drift = (energy(sample) - e0).abs() / e0.abs();
        assert!(drift <= 1e-9, "relative energy drift {drift}");
        // The quill is a free mass along the vertical: q̈3 = −g along its axis, whatever the arms do.
        let qdd = floats(&sample["qdd"]);
        assert!((qdd[2].abs() - 9.81).abs() <= 1e-9, "{qdd:?}");
        assert_eq!(floats(&sample["tau"]), [0.0, 0.0, 0.0]);
    }
}

#[test]
fn integrators_agree_and_report_their_work() {
    let rk4 = ok_json(&["simulate", "--forward", "--integrator", "rk4"]);
    let dopri = ok_json(&["simulate", "--forward", "--integrator", "dopri", "--rtol", "1e-10", "--atol", "1e-10"]);
    let euler = ok_json(&["simulate", "--forward", "--integrator", "euler"]);
    let last = |d: &Value| floats(&d["samples"][250]["q"]);
    assert!(max_abs_diff(&last(&rk4), &last(&dopri)) <= 1e-8);
    // Semi-implicit Euler is first order: near, not equal.
    let e = max_abs_diff(&last(&rk4), &last(&euler));
    assert!(e > 1e-6 && e < 1e-2, "{e}");
    assert_eq!(rk4["stats"]["steps"], 250);
    assert_eq!(dopri["integrator"], "dopri");
    assert!(dopri["stats"]["evaluations"].as_u64().is_some_and(|n| n > 0));
}

#[test]
fn forward_dynamics_by_crba_and_by_aba_give_the_same_motion() {
    let last = |d: &Value| floats(&d["samples"][250]["q"]);
    let run = |method: &str| ok_json(&["simulate", "--forward", "--forward-dynamics", method]);
    let (crba, aba, auto) = (run("crba"), run("aba"), run("auto"));
    assert!(max_abs_diff(&last(&crba), &last(&aba)) <= 1e-10);
    assert_ne!(last(&crba), last(&aba), "the two algorithms round differently, so both ran");
    // The seed's three joints: auto is CRBA, and so is the default.
    assert_eq!(last(&auto), last(&crba));
    assert_eq!(last(&ok_json(&["simulate", "--forward"])), last(&crba));
    assert!(bad(&["simulate", "--forward-dynamics", "aba"]).contains("--forward"));
}

#[test]
fn constant_torque_is_applied_and_initial_state_from_the_command_line() {
    let doc = ok_json(&[
        "simulate",
        "--forward",
        "--torque",
        "constant:1,-2,4.905",
        "--q",
        "0,0,0",
        "--qd",
        "0,0,0",
        "--duration",
        "0.1",
    ]);
    let samples = doc["samples"].as_array().expect("samples");
    for sample in samples {
        assert_eq!(floats(&sample["tau"]), [1.0, -2.0, 4.905]);
    }
    assert_eq!(floats(&samples[0]["q"]), [0.0, 0.0, 0.0]);
    assert_eq!(floats(&doc["q0"]), [0.0, 0.0, 0.0]);
}

#[test]
fn forward_formats_csv_and_table() {
    let csv = ok(&["simulate", "--forward", "--format", "csv", "--duration", "0.01"]);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 12);
    assert!(lines[0].starts_with("t,q_j1,q_j2,q_j3,qd_j1"), "{}", lines[0]);
    assert!(lines[0].ends_with("tau_j1,tau_j2,tau_j3"), "{}", lines[0]);
    let table = ok(&["simulate", "--forward", "--duration", "0.01"]);
    assert!(table.contains("forward dynamics, rk4 integrator, zero torque"), "{table}");
}

#[test]
fn svg_plot_has_the_joints_and_the_axis_labels() {
    let path = temp_file("seed.svg", "");
    ok(&["simulate", "--plot", s(&path)]);
    let svg = std::fs::read_to_string(&path).expect("an SVG file");
    assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"), "{}", &svg[..80.min(svg.len())]);
    let title = "seed-scara: torques of the prescribed constant-acceleration motion from [motion]";
    for label in [title, "time t (s)", "joint torque / force (N·m / N)", "j1 (N·m)", "j2 (N·m)", "j3 (N)"] {
        assert!(svg.contains(label), "the SVG lacks {label}");
    }
    assert!(!svg.contains("MBD Simulation Result"));
    // The legend stands clear of the curves, to their right: j1's key starts past its curve's last point.
    let xs = |width: &str| -> Vec<f64> {
        let tag = format!("stroke=\"#1F77B4\" stroke-width=\"{width}\" points=\"");
        let points = svg.split(&tag).nth(1).expect("a polyline").split('"').next().expect("points");
        points.split_whitespace().map(|p| p.split(',').next().expect("x").parse().expect("a number")).collect()
    };
    let (curve, key) = (xs("2"), xs("3"));
    assert!(curve.len() > 100 && key.len() == 2);
    assert!(curve.iter().cloned().fold(f64::MIN, f64::max) < key.iter().cloned().fold(f64::MAX, f64::min));
    // One panel per joint: each titled with its joint and unit, no shared torque axis.
    ok(&["simulate", "--plot", s(&path), "--layout", "joints"]);
    let svg = std::fs::read_to_string(&path).expect("an SVG file");
    for label in [title, "j1 (N·m)", "j2 (N·m)", "j3 (N)"] {
        assert_eq!(svg.matches(label).count(), 1, "{label}");
    }
    assert!(!svg.contains("joint torque / force"));
    bad(&["simulate", "--layout", "joints"]);
}

#[test]
fn png_plot_is_a_png_of_some_size() {
    let path = temp_file("forward.png", "");
    ok(&["simulate", "--forward", "--torque", "computed", "--plot", s(&path)]);
    let png = std::fs::read(&path).expect("a PNG file");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(png.len() > 20_000, "{} bytes", png.len());
}

#[test]
fn plot_needs_svg_or_png() {
    let err = bad(&["simulate", "--plot", "out.pdf"]);
    assert!(err.contains(".svg or .png"), "{err}");
}

const TWO_LINK: &str = r#"
name = "two-link"
angles = "deg"
[[joints]]
name = "shoulder"
a = 1.0
mass = 1.0
com = [-0.5, 0, 0]
[[joints]]
name = "elbow"
a = 1.0
mass = 1.0
com = [-0.5, 0, 0]
"#;

#[test]
fn motion_table_quintic_in_degrees_meets_its_waypoints() {
    let file = format!(
        "{TWO_LINK}\n[motion]\ntype = \"quintic\"\ntimes = [0, 1, 2]\nq = [[0, 0], [90, -45], [180, 0]]\n\
         qd = [[0, 0], [90, 0], [0, 0]]\nqdd = [[0, 0], [0, 0], [0, 0]]\n"
    );
    let path = temp_file("two_link.toml", &file);
    let doc = ok_json(&["simulate", s(&path), "--dt", "0.01", "--method", "all"]);
    assert_eq!(doc["motion"], "quintic");
    let samples = doc["samples"].as_array().expect("samples");
    // The duration defaults to the last waypoint.
    assert_eq!(samples.len(), 201);
    let deg = std::f64::consts::PI / 180.0;
    let at = |k: usize, key: &str| floats(&samples[k][key]);
    assert!(max_abs_diff(&at(100, "q"), &[90.0 * deg, -45.0 * deg]) <= 1e-12);
    assert!(max_abs_diff(&at(100, "qd"), &[90.0 * deg, 0.0]) <= 1e-12);
    assert!(max_abs_diff(&at(200, "q"), &[180.0 * deg, 0.0]) <= 1e-12);
    assert!(max_abs_diff(&at(0, "qd"), &[0.0, 0.0]) <= 1e-12);
    // No closed form for this robot: RNEA and Lagrange only, in agreement.
    assert_eq!(doc["methods"], serde_json::json!(["rnea", "lagrange"]));
    assert!(doc["max_difference"].as_f64().expect("a number") <= 1e-10);
}

#[test]
fn puma_example_motion_runs() {
    let doc = ok_json(&["simulate", s(&example("puma560.toml")), "--dt", "0.01"]);
    assert_eq!(doc["motion"], "quintic");
    assert_eq!(doc["samples"].as_array().expect("samples").len(), 101);
    let deg = std::f64::consts::PI / 180.0;
    let q = floats(&doc["samples"][50]["q"]);
    assert!(max_abs_diff(&q, &[30.0 * deg, 60.0 * deg, -60.0 * deg, 20.0 * deg, 45.0 * deg, 10.0 * deg]) <= 1e-12);
}

#[test]
fn motion_file_toml_and_csv() {
    let robot = temp_file("two_link_plain.toml", TWO_LINK);
    // A cubic in radians (a motion file's own unit), from rest to rest.
    let toml = temp_file("cubic.toml", "type = \"cubic\"\ntimes = [0, 0.5]\nq = [[0, 0], [1, -1]]\n");
    let doc = ok_json(&["simulate", s(&robot), "--motion", s(&toml), "--dt", "0.05"]);
    assert_eq!(doc["motion"], "cubic");
    let samples = doc["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 11);
    // A cubic from rest to rest: q(T/2) half-way, q̇(T/2) = 1.5 Δq / T.
    assert!(max_abs_diff(&floats(&samples[5]["q"]), &[0.5, -0.5]) <= 1e-12);
    assert!(max_abs_diff(&floats(&samples[5]["qd"]), &[3.0, -3.0]) <= 1e-12);

    // The same motion sampled finely with its velocities and accelerations, as CSV.
    let mut csv = String::from("t,q1,q2,qd1,qd2,qdd1,qdd2\n");
    for k in 0..=50 {
        let t = k as f64 * 0.01;
        let (s, v, a) = (
            3.0 * (t / 0.5f64).powi(2) - 2.0 * (t / 0.5f64).powi(3),
            (6.0 * t - 12.0 * t * t) / 0.25,
            (6.0 - 24.0 * t) / 0.25,
        );
        csv.push_str(&format!("{t},{s},{},{v},{},{a},{}\n", -s, -v, -a));
    }
    let csv = temp_file("cubic.csv", &csv);
    let from_csv = ok_json(&["simulate", s(&robot), "--motion", s(&csv), "--dt", "0.05"]);
    assert_eq!(from_csv["motion"], "samples");
    let sampled = from_csv["samples"].as_array().expect("samples");
    assert_eq!(sampled.len(), 11);
    for (a, b) in samples.iter().zip(sampled) {
        assert!(max_abs_diff(&floats(&a["q"]), &floats(&b["q"])) <= 1e-9);
        assert!(max_abs_diff(&floats(&a["torques"]["rnea"]), &floats(&b["torques"]["rnea"])) <= 1e-6);
    }

    // Positions only: derivatives come from the smooth fit, close to the cubic's in the middle.
    let mut positions = String::from("t,q1,q2\n");
    for k in 0..=50 {
        let t = k as f64 * 0.01;
        let s = 3.0 * (t / 0.5f64).powi(2) - 2.0 * (t / 0.5f64).powi(3);
        positions.push_str(&format!("{t},{s},{}\n", -s));
    }
    let positions = temp_file("positions.csv", &positions);
    let fitted = ok_json(&["simulate", s(&robot), "--motion", s(&positions), "--dt", "0.05"]);
    let qd = floats(&fitted["samples"][5]["qd"]);
    assert!(max_abs_diff(&qd, &[3.0, -3.0]) <= 1e-3, "{qd:?}");
}

#[test]
fn samples_file_named_in_the_motion_table() {
    temp_file("near.csv", "t,q1,q2\n0,0,0\n0.1,0.1,0.2\n0.2,0.4,0.8\n");
    let robot =
        temp_file("with_samples.toml", format!("{TWO_LINK}\n[motion]\ntype = \"samples\"\nfile = \"near.csv\"\n"));
    let doc = ok_json(&["simulate", s(&robot), "--dt", "0.1"]);
    assert_eq!(doc["motion"], "samples");
    assert!(max_abs_diff(&floats(&doc["samples"][2]["q"]), &[0.4, 0.8]) <= 1e-12);
}

#[test]
fn bad_motion_key_points_at_its_line() {
    let file = format!("{TWO_LINK}\n[motion]\ntype = \"quintic\"\nq = [[0, 0], [1, 1]]\ntims = [0, 1]\n");
    let line = file.lines().position(|l| l.starts_with("tims")).expect("the line") + 1;
    let path = temp_file("bad_key.toml", &file);
    let err = bad(&["simulate", s(&path)]);
    assert!(err.contains(&format!("bad_key.toml:{line}:1")), "{err}");
    assert!(err.contains("unknown key `tims`"), "{err}");
    assert!(err.contains("did you mean `times`"), "{err}");
}

#[test]
fn motion_table_errors_name_the_quantity() {
    let file = format!("{TWO_LINK}\n[motion]\ntype = \"cubic\"\ntimes = [0, 1]\nq = [[0, 0], [1, 1, 1]]\n");
    let path = temp_file("bad_row.toml", &file);
    let err = bad(&["simulate", s(&path)]);
    assert!(err.contains("motion q row 2 has 3 numbers, expected 2"), "{err}");
    let line = file.lines().position(|l| l.starts_with("q =")).expect("the line") + 1;
    assert!(err.contains(&format!("bad_row.toml:{line}:")), "{err}");

    let file = format!("{TWO_LINK}\n[motion]\ntype = \"cubic\"\ntimes = [0, 1, 1]\nq = [[0, 0], [1, 1], [2, 2]]\n");
    let err = bad(&["simulate", s(&temp_file("bad_times.toml", &file))]);
    assert!(err.contains("does not come after"), "{err}");

    let file = format!("{TWO_LINK}\n[motion]\ntype = \"constant-acceleration\"\ntimes = [0, 1]\n");
    let err = bad(&["simulate", s(&temp_file("misplaced.toml", &file))]);
    assert!(err.contains("key `times` does not belong to a motion of type = \"constant-acceleration\""), "{err}");

    let file = format!("{TWO_LINK}\n[motion]\ntype = \"quintik\"\n");
    let err = bad(&["simulate", s(&temp_file("bad_type.toml", &file))]);
    assert!(err.contains("did you mean \"quintic\""), "{err}");
}

#[test]
fn csv_with_a_wrong_column_count_points_at_the_row() {
    let robot = temp_file("two_link_for_csv.toml", TWO_LINK);
    let csv = temp_file("short_row.csv", "t,q1,q2\n0,0,0\n0.1,0.1\n");
    let err = bad(&["simulate", s(&robot), "--motion", s(&csv)]);
    assert!(err.contains("short_row.csv:3:1"), "{err}");
    assert!(err.contains("this row has 2 columns, but the header has 3"), "{err}");

    let csv = temp_file("wide.csv", "t,q1,q2,x\n0,0,0,0\n");
    let err = bad(&["simulate", s(&robot), "--motion", s(&csv)]);
    assert!(err.contains("the CSV header has 4 columns, expected 3, 5 or 7"), "{err}");

    let csv = temp_file("not_number.csv", "t,q1,q2\n0,0,0\n0.1,abc,0\n");
    let err = bad(&["simulate", s(&robot), "--motion", s(&csv)]);
    assert!(err.contains("not_number.csv:3:5"), "{err}");
}

#[test]
fn bad_arguments_exit_2() {
    assert!(bad(&["simulate", "--dt", "-0.001"]).contains("--dt is -0.001"));
    assert!(bad(&["simulate", "--dt", "0"]).contains("--dt is 0"));
    assert!(bad(&["simulate", "--duration", "-1"]).contains("--duration is -1"));
    assert!(bad(&["simulate", "--forward", "--torque", "wild"]).contains("--torque `wild`"));
    assert!(bad(&["simulate", "--forward", "--torque", "constant:1,2"]).contains("has 2 values"));
    // Gains are checked where the Python package checks them, and said in the same sentence.
    let err = bad(&["simulate", "--forward", "--torque", "computed", "--kp=1,-1,1"]);
    assert!(err.contains("joint \"j2\": gain is -1, but must be zero or positive"), "{err}");
    assert!(bad(&["simulate", "--forward", "--integrator", "dopri", "--rtol", "-1"])
        .contains("--rtol: rtol is -1, but a tolerance must be a positive number"));
    assert!(bad(&["simulate", "--motion", "/no/such/motion.toml"]).contains("no such file"));
}

#[test]
fn piped_output_has_no_progress_bar() {
    // Long enough to pass the progress threshold; stderr is a pipe here.
    let o = run(&["simulate", "--duration", "10", "--dt", "0.001", "--format", "csv"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(o.stderr.is_empty(), "{}", text(&o.stderr));
}

#[test]
fn a_long_chain_runs_too() {
    // Ten joints: past the small capacity, so the robot runs at the loader's.
    let mut file = String::from("name = \"ten\"\n");
    for _ in 0..10 {
        file.push_str(
            "[[joints]]\na = 0.2\nalpha = 1.2\nmass = 0.5\ncom = [-0.1, 0, 0]\ninertia = [0.01, 0.01, 0.01, 0, 0, 0]\n",
        );
    }
    file.push_str(
        "[state]\nq = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]\nqd = [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n",
    );
    file.push_str("qdd = [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n");
    let path = temp_file("ten.toml", &file);
    let doc = ok_json(&["simulate", s(&path), "--duration", "0.05"]);
    assert!(doc["max_difference"].as_f64().expect("a number") <= 1e-9);
    let doc = ok_json(&["simulate", s(&path), "--duration", "0.05", "--forward", "--torque", "computed"]);
    for sample in doc["samples"].as_array().expect("samples") {
        let t = sample["t"].as_f64().expect("t");
        let expected: Vec<f64> = (0..10).map(|i| 0.1 * (i + 1) as f64 + t + 0.5 * t * t).collect();
        assert!(max_abs_diff(&floats(&sample["q"]), &expected) <= 1e-8);
    }
}

#[test]
fn huge_grids_are_refused_at_once() {
    // Beyond the core's sample limit: refused before any memory is taken or any step is run.
    for args in [
        ["simulate", "--duration", "1e12", "--dt", "1e-6"],
        ["simulate", "--duration", "0.25", "--dt", "1e-300"],
        ["simulate", "--duration", "1", "--dt", "5e-324"],
    ] {
        let start = std::time::Instant::now();
        let err = bad(&args);
        assert!(start.elapsed() < std::time::Duration::from_secs(10), "{args:?} took {:?}", start.elapsed());
        assert!(err.contains("--dt") && err.contains("--duration"), "{err}");
        assert!(err.contains("more than the 100000000"), "{err}");
    }
    let err = bad(&["simulate", "--forward", "--duration", "1e12", "--dt", "1e-6"]);
    assert!(err.contains("lengthen --dt"), "{err}");
    assert!(bad(&["simulate", "--dt", "nan"]).contains("--dt is NaN"));
    assert!(bad(&["simulate", "--duration", "inf"]).contains("--duration is inf"));
}

#[test]
fn csv_errors_through_a_motion_file_name_the_csv() {
    let robot = temp_file("two_link_for_nested_csv.toml", TWO_LINK);
    temp_file("nested_bad.csv", "t,q1,q2\n0,0,0\n0.1,abc,0\n");
    let motion = temp_file("nested_motion.toml", "type = \"samples\"\nfile = \"nested_bad.csv\"\n");
    let err = bad(&["simulate", s(&robot), "--motion", s(&motion)]);
    assert!(err.contains("nested_bad.csv:3:5"), "{err}");
    assert!(!err.contains("nested_motion.toml"), "{err}");
    // The motion file's own faults still name it.
    let motion = temp_file("nested_missing.toml", "type = \"samples\"\n");
    let err = bad(&["simulate", s(&robot), "--motion", s(&motion)]);
    assert!(err.contains("nested_missing.toml"), "{err}");
}

#[test]
fn core_errors_name_the_joint() {
    // The last link is massless and has no armature: its joint cannot be accelerated.
    let file = "name = \"massless-tip\"\n[[joints]]\nname = \"shoulder\"\na = 1.0\nmass = 1.0\ncom = [-0.5, 0, 0]\n\
                inertia = [0.01, 0.01, 0.01, 0, 0, 0]\n[[joints]]\nname = \"wrist\"\na = 1.0\nmass = 0.0\n";
    let path = temp_file("massless_tip.toml", file);
    let err = bad(&["simulate", s(&path), "--forward", "--duration", "0.01"]);
    assert!(err.contains("the mass matrix is singular at joint \"wrist\""), "{err}");
    assert!(!err.contains("joint 1"), "{err}");
}

#[test]
fn an_unwritable_plot_is_refused_before_the_run() {
    // A run that would take long: the refusal must come first.
    let start = std::time::Instant::now();
    let err = bad(&["simulate", "--duration", "1000", "--dt", "1e-5", "--plot", "out.pdf"]);
    assert!(start.elapsed() < std::time::Duration::from_secs(10), "took {:?}", start.elapsed());
    assert!(err.contains("--plot out.pdf: the file must end in .svg or .png"), "{err}");
    let err = bad(&["simulate", "--forward", "--plot", "no_extension"]);
    assert!(err.contains(".svg or .png"), "{err}");
}

#[cfg(unix)]
#[test]
fn a_plot_that_cannot_be_written_leaves_the_earlier_one() {
    use std::os::unix::process::CommandExt;
    let dir = fresh_dir("plot-limit");
    for ext in ["svg", "png"] {
        let path = dir.join(format!("p.{ext}"));
        std::fs::write(&path, "an earlier plot").expect("a file");
        let mut command = common::bin();
        command.args(["simulate", "--plot", s(&path), "-f", "json"]);
        // SAFETY: between fork and exec, only setrlimit and signal, both async-signal-safe.
        unsafe {
            command.pre_exec(|| {
                // Files of at most 8 KiB, a write past that an error (EFBIG), not a signal.
                let limit = libc::rlimit { rlim_cur: 8192, rlim_max: 8192 };
                libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
                if libc::setrlimit(libc::RLIMIT_FSIZE, &limit) != 0 {
                    return Err(std::io::Error::last_os_error());
                }
                Ok(())
            });
        }
        let o = command.output().expect("runs");
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{ext}: {err}");
        let said = format!("error: --plot {}: cannot write the plot: File too large", s(&path));
        assert_eq!(err.lines().last(), Some(said.as_str()), "{ext}: {err}");
        assert_eq!(std::fs::read_to_string(&path).expect("kept"), "an earlier plot", "{ext}");
        let left = leftovers(&dir);
        assert!(left.is_empty(), "{ext}: {left:?}");
    }
}

#[test]
fn output_and_plot_of_one_file_are_refused() {
    let dir = fresh_dir("plot-and-output");
    let plot = dir.join("p.svg");
    for output in
        [plot.clone(), dir.join(".").join("p.svg"), dir.join("..").join(dir.file_name().unwrap()).join("p.svg")]
    {
        let err = bad(&["simulate", "--plot", s(&plot), "-o", s(&output)]);
        assert!(err.contains("-o and --plot name the same file"), "{err}");
        assert!(!plot.exists());
    }
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("p.svg", dir.join("link.svg")).expect("a link");
        let err = bad(&["simulate", "--plot", s(&plot), "-o", s(&dir.join("link.svg"))]);
        assert!(err.contains("-o and --plot name the same file"), "{err}");
    }
    // Two files: both written.
    ok(&["simulate", "--plot", s(&plot), "-o", s(&dir.join("p.txt"))]);
    assert!(plot.exists() && dir.join("p.txt").exists());
}

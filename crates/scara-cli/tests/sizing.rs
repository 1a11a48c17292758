//! `simulate --report`: per joint the peak and RMS torque, peak speed and
//! power, and the share of the joint's limits, equal to those figures
//! computed here from the run's own samples (`simulate -f csv`).

use crate::common;

use common::{ok, ok_json, run, s, temp_file, text};

const LIMITED: &str = r#"
name = "two-link"
[[joints]]
name = "shoulder"
a = 1.0
mass = 1.0
com = [-0.5, 0, 0]
effort_limit = 2.0
velocity_limit = 10.0
[[joints]]
name = "elbow"
a = 1.0
mass = 1.0
com = [-0.5, 0, 0]
[state]
q = [0, 0]
qd = [1, -2]
qdd = [3, 1]
"#;

/// The columns `prefix_<joint>` of a CSV run, one Vec per sample.
fn columns(csv: &str, prefix: &str) -> Vec<Vec<f64>> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let at: Vec<usize> = (0..header.len()).filter(|&k| header[k].starts_with(prefix)).collect();
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .map(|c| at.iter().map(|&k| c[k].parse().expect("a number")).collect())
        .collect()
}

#[test]
fn the_report_equals_the_figures_of_the_samples() {
    let robot = temp_file("limited.toml", LIMITED);
    let args = ["simulate", s(&robot), "--duration", "0.5"];
    let csv = ok(&[&args[..], &["-f", "csv"]].concat());
    let (tau, qd) = (columns(&csv, "rnea_"), columns(&csv, "qd_"));
    let doc = ok_json(&[&args[..], &["--report"]].concat());
    let joints = doc["joints"].as_array().expect("joints");
    for (i, j) in joints.iter().enumerate() {
        let peak = tau.iter().map(|r| r[i].abs()).fold(0.0, f64::max);
        let rms = (tau.iter().map(|r| r[i] * r[i]).sum::<f64>() / tau.len() as f64).sqrt();
        let speed = qd.iter().map(|r| r[i].abs()).fold(0.0, f64::max);
        let power = tau.iter().zip(&qd).map(|(t, v)| (t[i] * v[i]).abs()).fold(0.0, f64::max);
        for (key, value) in
            [("peak_effort", peak), ("rms_effort", rms), ("peak_velocity", speed), ("peak_power", power)]
        {
            let got = j[key].as_f64().expect("a number");
            assert!((got - value).abs() <= 1e-12 * value.abs().max(1.0), "{key} of joint {i}: {got} != {value}");
        }
    }
    // The shoulder's effort limit is 2 N·m, which this motion exceeds; the elbow has no limits.
    let shoulder = &joints[0];
    let peak = shoulder["peak_effort"].as_f64().expect("peak");
    assert!(peak > 2.0);
    assert_eq!(shoulder["effort_share"].as_f64(), Some(peak / 2.0));
    assert_eq!(shoulder["effort_exceeded"], true);
    assert_eq!(shoulder["velocity_exceeded"], false);
    assert!(joints[1]["effort_limit"].is_null() && joints[1]["effort_share"].is_null());
    assert_eq!(doc["exceeded"], true);
    let o = run(&[&args[..], &["--report"]].concat());
    assert_eq!(o.status.code(), Some(0));
    let (out, err) = (text(&o.stdout), text(&o.stderr));
    assert!(
        out.contains("effort share") && out.lines().any(|l| l.starts_with("shoulder") && l.ends_with("effort")),
        "{out}"
    );
    assert!(err.contains("joint \"shoulder\": peak |τ|") && err.contains("of its effort limit 2 N·m"), "{err}");
}

/// examples/flywheel.toml: one link turning about z, no gravity and no
/// friction, a point mass of 2 kg at 0.5 m (I = 0.5 kg·m²), behind a 10:1
/// gearbox with a rotor of 1e-3 kg·m² (G²·Jm = 0.1 kg·m² at the joint):
/// braked from 2 rad/s to rest in 0.5 s by its `[state]`.
fn flywheel() -> std::path::PathBuf {
    common::example("flywheel.toml")
}

#[test]
fn a_braked_link_returns_its_kinetic_energy_and_the_motor_side_is_through_the_gear() {
    let robot = flywheel();
    let args = ["simulate", s(&robot), "--duration", "0.5", "--report"];
    let doc = ok_json(&args);
    let hub = &doc["joints"][0];
    let number = |key: &str| hub[key].as_f64().unwrap_or_else(|| panic!("{key}: {hub}"));
    // ½ I ω² with I = m r² + G² Jm = 0.5 + 0.1 kg·m²: 1.2 J, all of it returned, none supplied.
    let kinetic = 0.5 * (2.0 * 0.25 + 100.0 * 1e-3) * 4.0;
    assert!((number("regenerated_energy") - kinetic).abs() < 1e-9, "{hub}");
    assert_eq!(number("energy"), 0.0, "{hub}");
    // τ = I q̈ = −2.4 N·m throughout; q̇ falls linearly: the mean power is −E/T.
    assert!((number("mean_power") + kinetic / 0.5).abs() < 1e-9, "{hub}");
    assert!((number("peak_effort") - 2.4).abs() < 1e-12, "{hub}");
    // The motor: τ/G = 0.24 N·m and G·q̇ up to 20 rad/s.
    assert_eq!(number("gear_ratio"), 10.0);
    assert!((number("peak_motor_torque") - 0.24).abs() < 1e-12 && (number("rms_motor_torque") - 0.24).abs() < 1e-12);
    assert!((number("peak_motor_speed") - 20.0).abs() < 1e-12, "{hub}");
    // Against the envelope: RMS 0.24 of a rated 0.05, peak 0.24 of 0.5, 20 of 15 rad/s.
    assert_eq!(
        (hub["rated_torque_exceeded"].clone(), hub["peak_torque_exceeded"].clone()),
        (true.into(), false.into())
    );
    assert_eq!(hub["max_speed_exceeded"], true);
    assert!(
        (number("rated_torque_share") - 4.8).abs() < 1e-12 && (number("max_speed_share") - 20.0 / 15.0).abs() < 1e-12
    );
    assert_eq!(doc["exceeded"], true);
    assert!((doc["total"]["regenerated_energy"].as_f64().unwrap() - kinetic).abs() < 1e-9, "{doc}");
    // The text: the motor side in a table of its own, each exceeded figure a warning.
    let o = run(&[&args[..4], &["--report"]].concat());
    assert_eq!(o.status.code(), Some(0));
    let (out, err) = (text(&o.stdout), text(&o.stderr));
    assert!(out.contains("motor side") && out.contains("rated share") && out.contains("(robot)"), "{out}");
    assert!(out.lines().any(|l| l.starts_with("hub") && l.ends_with("rated torque, max speed")), "{out}");
    assert!(err.contains("joint \"hub\": RMS motor torque 0.24"), "{err}");
    assert!(err.contains("N·m is 480 % of its motor's rated torque 0.05 N·m"), "{err}");
    assert!(
        err.contains("joint \"hub\": peak motor speed 20 rad/s is 133 % of its motor's maximum speed 15 rad/s"),
        "{err}"
    );
    assert!(!err.contains("peak motor torque"), "{err}");
}

#[test]
fn the_csv_report_has_both_sides_in_one_row_per_joint() {
    let robot = temp_file(
        "limited-csv.toml",
        LIMITED.replace("velocity_limit = 10.0\n", "velocity_limit = 10.0\ngear_ratio = -4\n"),
    );
    let csv = ok(&["simulate", s(&robot), "--duration", "0.5", "--report", "-f", "csv"]);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2, "one row per joint, no total: {csv}");
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}: {csv}"));
    let value = |row: usize, name: &str| rows[row][at(name)].parse::<f64>().unwrap_or_else(|_| panic!("{name}: {csv}"));
    for name in ["energy (J)", "regenerated (J)", "mean power (W)", "rms power (W)"] {
        assert!(value(0, name).is_finite() && value(1, name).is_finite(), "{name}: {csv}");
    }
    // The shoulder's motor through G = −4: a quarter of the torque, four times the speed; the elbow has no drive.
    assert_eq!(value(0, "gear ratio"), -4.0);
    assert_eq!(value(0, "peak |tau_m| (N·m)"), value(0, "peak |tau|") / 4.0);
    assert_eq!(value(0, "peak |w_m| (rad/s)"), value(0, "peak |qd|") * 4.0);
    assert_eq!(rows[1][at("gear ratio")], "", "{csv}");
    assert_eq!(rows[1][at("peak |tau_m| (N·m)")], "", "{csv}");
}

/// The points of the SVG polylines drawn in `color` (`#RRGGBB`), each as (x, y).
fn polylines(svg: &str, color: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| p.split('>').next().is_some_and(|tag| tag.contains(&format!("stroke=\"{color}\""))))
        .map(|p| {
            let points = p.split("points=\"").nth(1).expect("points").split('"').next().expect("points");
            points
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').expect("x,y");
                    (x.parse().expect("x"), y.parse().expect("y"))
                })
                .collect()
        })
        .collect()
}

#[test]
fn the_envelope_plot_draws_the_run_within_the_motor_lines() {
    let dir = common::fresh_dir("envelope-plot");
    let robot = flywheel();
    let path = dir.join("hub.svg");
    ok(&["simulate", s(&robot), "--duration", "0.5", "--report", "--plot-envelope", s(&path)]);
    let svg = std::fs::read_to_string(&path).expect("an SVG file");
    for label in ["flywheel: motor torque against speed", "hub (G = 10)", "motor speed (rad/s)", "motor torque (N·m)"]
    {
        assert!(svg.contains(label), "the SVG lacks {label}");
    }
    // The run: 501 samples at τ/G = −0.24 N·m, from 20 rad/s down to 0, one line and a mark every other sample.
    let run = polylines(&svg, "#1F77B4");
    let samples = run.iter().find(|p| p.len() == 501).expect("the run's line");
    assert!(samples.windows(2).all(|w| w[1].0 <= w[0].0 && w[1].1 == w[0].1), "{samples:?}");
    assert_eq!(svg.matches("<circle").count(), 251);
    // Its torque lies between the rated (±0.05) and the peak (±0.5) lines, below zero (SVG's y grows downwards).
    let level = |lines: Vec<Vec<(f64, f64)>>| -> Vec<f64> { lines.iter().map(|l| l[0].1).collect() };
    let (rated, peak) = (level(polylines(&svg, "#2CA02C")), level(polylines(&svg, "#D62728")));
    assert_eq!((rated.len(), peak.len()), (2, 2), "two lines each");
    let y = samples[0].1;
    assert!(rated.iter().all(|r| *r < y) && peak.iter().any(|p| *p > y) && peak.iter().any(|p| *p < y));
    // The maximum speed's lines at ±15 rad/s: the run starts past the one at +15.
    let speed: Vec<f64> = polylines(&svg, "#7F7F7F").iter().map(|l| l[0].0).collect();
    assert_eq!(speed.len(), 2);
    assert!(samples[0].0 > speed.iter().cloned().fold(f64::MIN, f64::max));
    assert!(common::leftovers(&dir).is_empty(), "{:?}", common::leftovers(&dir));
}

#[test]
fn a_bad_envelope_plot_is_refused_before_the_run_and_leaves_no_file() {
    let dir = common::fresh_dir("envelope-refused");
    let braked = temp_file("braked-refused.toml", std::fs::read_to_string(flywheel()).expect("the example"));
    let limited = temp_file("limited-refused.toml", LIMITED);
    let svg = dir.join("e.svg");
    let cases: [(Vec<&str>, &str); 6] = [
        (
            vec![s(&limited), "--report", "--plot-envelope", s(&svg)],
            "no joint of two-link has a drive or a motor envelope",
        ),
        (vec![s(&braked), "--plot-envelope", s(&svg)], "--report"),
        (
            vec![s(&braked), "--report", "--plot-envelope", "e.pdf"],
            "--plot-envelope e.pdf: the file must end in .svg or .png",
        ),
        (
            vec![s(&braked), "--report", "--plot-envelope", s(&svg), "--plot", s(&svg)],
            "--plot and --plot-envelope name the same file",
        ),
        (
            vec![s(&braked), "--report", "--plot-envelope", s(&svg), "-o", s(&svg)],
            "-o and --plot-envelope name the same file",
        ),
        (vec![s(&braked), "--report", "--plot-envelope", s(&braked)], "--plot-envelope"),
    ];
    for (args, says) in cases {
        let o = run(&[&["simulate"][..], &args[..]].concat());
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!svg.exists() && common::leftovers(&dir).is_empty(), "{args:?}: {:?}", common::leftovers(&dir));
    }
    let example = std::fs::read_to_string(flywheel()).expect("the example");
    assert_eq!(std::fs::read_to_string(&braked).expect("the robot"), example, "the input is never replaced");
    // A folder that does not exist: an error naming the flag, nothing written.
    let o = run(&["simulate", s(&braked), "--report", "--plot-envelope", s(&dir.join("none").join("e.png"))]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("--plot-envelope") && text(&o.stderr).contains("cannot write the plot"),
        "{}",
        text(&o.stderr)
    );
}

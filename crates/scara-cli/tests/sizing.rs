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

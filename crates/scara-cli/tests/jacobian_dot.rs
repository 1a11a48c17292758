//! `scara-cli jacobian --dot`: J̇(q, q̇), the time derivative of the Jacobian
//! that `jacobian` prints, checked against central differences of it along
//! q + t q̇.

use crate::common;

use common::{example, ok, ok_json, run, s};
use serde_json::Value;

fn list(v: &[f64]) -> String {
    v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",")
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array()
        .expect("rows")
        .iter()
        .map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect())
        .collect()
}

#[test]
fn jacobian_dot_is_the_time_derivative_of_the_jacobian() {
    for (file, frame, q, qd) in [
        ("arm_mdh.toml", "tool", vec![0.2, 0.4, -0.7, 0.9], vec![0.5, -1.1, 0.8, 0.3]),
        ("puma560.toml", "tool", vec![0.1, -0.4, 0.3, 1.0, -0.2, 0.5], vec![0.3, 0.7, -0.5, 1.2, -0.9, 0.4]),
        ("scara.toml", "tool", vec![0.3, -0.6, 0.2], vec![0.5, 0.25, 0.125]),
    ] {
        let path = example(file);
        let report = ok_json(&[
            "jacobian",
            s(&path),
            "--frame",
            frame,
            "--dot",
            &format!("--q={}", list(&q)),
            &format!("--qd={}", list(&qd)),
        ]);
        assert!(report.get("jacobian").is_none(), "{file}: --dot reports jacobian_dot only");
        let dot = matrix(&report["jacobian_dot"]);
        let h = 1e-6;
        let at = |t: f64| {
            let x: Vec<f64> = q.iter().zip(&qd).map(|(q, v)| q + t * v).collect();
            matrix(&ok_json(&["jacobian", s(&path), "--frame", frame, &format!("--q={}", list(&x))])["jacobian"])
        };
        let (plus, minus) = (at(h), at(-h));
        for (r, row) in dot.iter().enumerate() {
            for (c, value) in row.iter().enumerate() {
                let by_differences = (plus[r][c] - minus[r][c]) / (2.0 * h);
                assert!(
                    (value - by_differences).abs() < 1e-6,
                    "{file}: J̇[{r}][{c}] = {value}, differences {by_differences}"
                );
            }
        }
    }
}

#[test]
fn jacobian_dot_prints_a_table_and_needs_dot_for_qd() {
    let path = example("scara.toml");
    let table = ok(&["jacobian", s(&path), "--dot", "--q=0,0,0.5", "--qd=0.5,0.25,0.125"]);
    assert!(table.contains("time derivative"), "{table}");
    let o = run(&["jacobian", s(&path), "--qd=1,1,1"]);
    assert_eq!(o.status.code(), Some(2), "--qd without --dot is a usage error");
}

//! A robot as text: its table for `repr` and notebooks (the DH table where
//! the robot is one, else each joint's placement), and the robot files
//! scara-io writes (TOML, URDF).

use std::ffi::CString;
use std::fmt::Write as _;

use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use scara_core::nalgebra::Isometry3;
use scara_core::JointType;
use scara_io::LoadedRobot;

use crate::builder::Convention;
use crate::robot::PyRobot;
use crate::views::{dh_rows, letters};

/// A number in few characters: up to five decimals, trailing zeros dropped.
fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    if x.abs() < 1e-3 || x.abs() >= 1e5 {
        return format!("{x:.3e}");
    }
    let s = format!("{x:.5}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

fn degrees(x: f64) -> String {
    format!("{}°", num(x.to_degrees()))
}

/// q plus an offset, as the table shows a joint's moving entry.
fn moving(offset: String) -> String {
    if offset == "0" || offset == "0°" {
        "q".to_string()
    } else if let Some(minus) = offset.strip_prefix('-') {
        format!("q − {minus}")
    } else {
        format!("q + {offset}")
    }
}

fn triple(v: [f64; 3], each: fn(f64) -> String) -> String {
    format!("[{}]", v.map(each).join(", "))
}

fn pose_text(pose: &Isometry3<f64>) -> String {
    let t = pose.translation.vector;
    let (r, p, y) = pose.rotation.euler_angles();
    format!("xyz {} m, rpy {}", triple([t.x, t.y, t.z], num), triple([r, p, y], degrees))
}

fn is_identity(pose: &Isometry3<f64>) -> bool {
    pose.translation.vector.amax() == 0.0 && pose.rotation.angle() == 0.0
}

/// The robot's summary line and table: header, then one row per joint.
fn table(loaded: &LoadedRobot) -> (String, Vec<String>, Vec<Vec<String>>) {
    let robot = &loaded.robot;
    let joints = robot.joints();
    let limit = |kind: JointType, position: Option<[f64; 2]>| match position {
        None => String::new(),
        Some([l, u]) if kind == JointType::Revolute => format!("{} … {}", degrees(l), degrees(u)),
        Some([l, u]) => format!("{} … {} m", num(l), num(u)),
    };
    let dh = dh_rows(loaded);
    let how = dh.as_ref().map_or("URDF-style placements", |(c, _)| c.describe());
    let g = robot.gravity();
    let mut summary = format!(
        "Robot {:?}: {} joints ({}), {how}; gravity {} m/s²",
        loaded.name,
        robot.dof(),
        letters(robot),
        triple([g.x, g.y, g.z], num)
    );
    for (frame, pose) in [("base", robot.base()), ("tool", robot.tool())] {
        if !is_identity(&pose) {
            let _ = write!(summary, "; {frame} {}", pose_text(&pose));
        }
    }
    let (header, rows): (Vec<String>, Vec<Vec<String>>) = match &dh {
        Some((convention, rows)) => {
            let (a, alpha) = match convention {
                Convention::Dh => ("a", "α"),
                Convention::Mdh => ("a₍ᵢ₋₁₎", "α₍ᵢ₋₁₎"),
            };
            let cells = rows
                .iter()
                .zip(&loaded.joint_names)
                .map(|(r, name)| {
                    let (theta, d) = match r.kind {
                        JointType::Revolute => (moving(degrees(r.theta)), num(r.d)),
                        JointType::Prismatic => (degrees(r.theta), moving(num(r.d))),
                    };
                    let j = &r.joint;
                    vec![
                        name.clone(),
                        theta,
                        d,
                        num(r.a),
                        degrees(r.alpha),
                        num(j.link.mass),
                        limit(r.kind, j.limits.position),
                    ]
                })
                .collect();
            let header = ["joint", "θ", "d (m)", &format!("{a} (m)"), alpha, "mass (kg)", "qlim"];
            (header.map(str::to_string).to_vec(), cells)
        }
        None => {
            let cells = joints
                .iter()
                .zip(&loaded.joint_names)
                .map(|(j, name)| {
                    let t = j.placement.translation.vector;
                    let (r, p, y) = j.placement.rotation.euler_angles();
                    let parent = j.parent.map_or("base".to_string(), |p| loaded.joint_names[p].clone());
                    vec![
                        name.clone(),
                        scara_io::joint_type_name(j.kind).to_string(),
                        parent,
                        triple([t.x, t.y, t.z], num),
                        triple([r, p, y], degrees),
                        num(j.link.mass),
                        limit(j.kind, j.limits.position),
                    ]
                })
                .collect();
            let header = ["joint", "type", "parent", "xyz (m)", "rpy", "mass (kg)", "qlim"];
            (header.map(str::to_string).to_vec(), cells)
        }
    };
    (summary, header, rows)
}

/// The table as text, columns aligned.
pub fn text(loaded: &LoadedRobot) -> String {
    let (summary, header, rows) = table(loaded);
    let width = |k: usize| {
        std::iter::once(&header[k]).chain(rows.iter().map(|r| &r[k])).map(|s| s.chars().count()).max().unwrap_or(0)
    };
    let widths: Vec<usize> = (0..header.len()).map(width).collect();
    let line = |cells: &[String]| {
        let padded: Vec<String> =
            cells.iter().zip(&widths).map(|(c, w)| format!("{c}{}", " ".repeat(w - c.chars().count()))).collect();
        format!("  {}", padded.join("  ").trim_end())
    };
    let mut out = summary;
    out.push('\n');
    out.push_str(&line(&header));
    for row in &rows {
        out.push('\n');
        out.push_str(&line(row));
    }
    out
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The table as HTML, for notebooks.
pub fn html(loaded: &LoadedRobot) -> String {
    let (summary, header, rows) = table(loaded);
    let mut out = format!("<div><p><b>scara.Robot</b> {}</p><table>\n<thead><tr>", html_escape(&summary));
    for h in &header {
        let _ = write!(out, "<th>{}</th>", html_escape(h));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in &rows {
        out.push_str("<tr>");
        for c in row {
            let _ = write!(out, "<td>{}</td>", html_escape(c));
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody></table></div>");
    out
}

#[pymethods]
impl PyRobot {
    fn __repr__(&self) -> String {
        text(&self.model())
    }

    /// The robot's table as HTML (Jupyter shows it).
    fn _repr_html_(&self) -> String {
        html(&self.model())
    }

    /// The robot as the text of a TOML robot file, angles in rad, as
    /// ``scara-cli convert`` writes it: a robot of DH rows (``Robot.dh``,
    /// ``Robot.mdh``, a DH robot file) as its DH table (``convention = "dh"``
    /// or ``"mdh"``), every other one with ``convention = "urdf"``
    /// placements (a rotation no roll-pitch-yaw angles rebuild exactly as a
    /// quaternion, ``quat``). ``Robot.from_toml_str(robot.to_toml()) ==
    /// robot`` for every robot loaded from TOML or built in Python, every
    /// number to the last bit (one from URDF reads back equal but for its
    /// ``format``): this text is what a pickled robot holds.
    fn to_toml(&self) -> String {
        scara_io::to_toml(&self.model(), "scara Python to_toml")
    }

    /// The robot as the text of a URDF file, as ``scara-cli convert`` writes
    /// it. What URDF cannot say (gravity other than (0, 0, −9.81), armature,
    /// missing effort or velocity limits) is reported as a ``UserWarning``.
    fn to_urdf(&self, py: Python<'_>) -> PyResult<String> {
        warned(py, scara_io::to_urdf(&self.model(), "scara Python to_urdf"))
    }

    /// The robot as the text of an MJCF model for MuJoCo, as ``scara-cli
    /// convert --to mjcf`` writes it: a body per link, a motor per joint, the
    /// named frames as sites. What MJCF cannot say (asymmetric Coulomb
    /// friction, velocity limits, links MuJoCo refuses) is reported as a
    /// ``UserWarning``.
    fn to_mjcf(&self, py: Python<'_>) -> PyResult<String> {
        warned(py, scara_io::to_mjcf(&self.model(), "scara Python to_mjcf"))
    }
}

/// A written file's text, each of its warnings raised as a ``UserWarning``.
fn warned(py: Python<'_>, (text, warnings): (String, Vec<String>)) -> PyResult<String> {
    for warning in warnings {
        user_warning(py, &warning)?;
    }
    Ok(text)
}

/// `message` raised as a ``UserWarning`` at the caller's line.
pub(crate) fn user_warning(py: Python<'_>, message: &str) -> PyResult<()> {
    let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
    PyErr::warn(py, &py.get_type::<PyUserWarning>(), &message, 1)
}

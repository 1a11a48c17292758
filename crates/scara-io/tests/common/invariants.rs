//! What every load must keep, whatever its input: the invariants the
//! mutation harness (`tests/loader_mutations.rs`) and the fuzz targets
//! (`fuzz/`) check on each result.
//!
//! Each check returns `Err(violation)`, one sentence naming the broken
//! invariant first (`"invariant-name: details"`), so that failures group by
//! their first word.

use std::path::{Path, PathBuf};

use scara_io::{ErrorKind, LoadError, LoadedRobot, SourceFormat};

/// The longest `Display` of an error that is acceptable: quoted source lines
/// and names are cut, never printed whole.
pub const MAX_MESSAGE_CHARS: usize = 2_000;

/// The folder a robot or motion file in the checks is said to live in: it
/// holds `samples.csv`, a valid sample file for the 3-joint seed robot.
pub fn fixture_dir() -> PathBuf {
    let dir = std::env::temp_dir().join("scara-loader-invariants");
    let samples = dir.join("samples.csv");
    if !samples.exists() {
        let _ = std::fs::create_dir_all(&dir);
        let _ = std::fs::write(&samples, "t,q1,q2,q3\n0,0,0,0.5\n0.1,0.1,0.05,0.5\n0.3,0.2,0.0,0.45\n");
    }
    dir
}

/// A text that the loader must never echo: the first line of `/etc/passwd`.
const FOREIGN_CONTENT: &str = "root:x:0:0";

/// Loads `text` as a robot of `format` (said to be `robot.<ext>` in
/// [`fixture_dir`]) and checks the result.
pub fn robot(text: &str, format: SourceFormat) -> Result<(), String> {
    let ext = match format {
        SourceFormat::Toml => "toml",
        SourceFormat::Urdf => "urdf",
        SourceFormat::Mjcf => "xml",
    };
    let path = fixture_dir().join(format!("robot.{ext}"));
    // Boxed: a robot of the loader's capacity is over 100 kB, too much to keep
    // copies of in the frames of an unoptimised build on a test thread.
    match scara_io::load_str(text, format, Some(&path)).map(Box::new) {
        Ok(loaded) => {
            if format == SourceFormat::Urdf {
                urdf_joints(&loaded, text)?;
            }
            loaded_robot(&loaded)
        }
        Err(e) => error(&e, text, Some(&path)),
    }
}

/// A robot loaded from URDF is the XML's robot: the text is one well-formed
/// XML document (nothing after `</robot>`), and the robot's joints are its
/// `<joint>` elements of a moving type, by name (an independent parse by
/// roxmltree, comments and all).
fn urdf_joints(loaded: &LoadedRobot, text: &str) -> Result<(), String> {
    // Internal DTD entities are XML, and the loader reads them.
    let options = roxmltree::ParsingOptions { allow_dtd: true, ..roxmltree::ParsingOptions::default() };
    let doc = match roxmltree::Document::parse_with_options(text, options) {
        Ok(doc) => doc,
        Err(e) => return Err(format!("urdf-well-formed: loads, but is not one well-formed XML document: {e}")),
    };
    let mut moving: Vec<String> = doc
        .root_element()
        .children()
        .filter(|n| n.has_tag_name("joint"))
        .filter(|n| matches!(n.attribute("type"), Some("revolute" | "continuous" | "prismatic")))
        .map(|n| n.attribute("name").unwrap_or("").to_string())
        .collect();
    let mut names = loaded.joint_names.clone();
    moving.sort();
    names.sort();
    if moving != names {
        return Err(format!("urdf-joints: the file's moving joints are {moving:?}, the robot's {names:?}"));
    }
    Ok(())
}

/// Loads `text` as a motion file (CSV samples when `csv`) for `robot`, its
/// `file` relative to [`fixture_dir`], and checks the result.
pub fn motion(text: &str, csv: bool, robot: &LoadedRobot) -> Result<(), String> {
    match scara_io::load_motion_str(text, csv, robot, Some(fixture_dir())) {
        Ok(loaded) => {
            let spec = &loaded.spec;
            if spec.dof() != robot.robot.dof() {
                return Err(format!(
                    "motion-dof: a motion of {} joints for a robot of {}",
                    spec.dof(),
                    robot.robot.dof()
                ));
            }
            if let Some(d) = loaded.duration {
                if !(d.is_finite() && d >= 0.0) {
                    return Err(format!("motion-duration: duration {d} accepted"));
                }
            }
            sampled_finite(spec)
        }
        Err(e) => error(&e, text, None),
    }
}

/// A motion's q, q̇, q̈ at its start, middle and end are finite, or an error.
fn sampled_finite(spec: &scara_io::MotionSpec) -> Result<(), String> {
    let end = spec.end_time().unwrap_or(0.25);
    let times = [0.0, end * 0.5, end];
    match spec.sample_rows(&times) {
        Ok((q, qd, qdd)) => {
            if let Some(x) = q.iter().chain(&qd).chain(&qdd).find(|x| !x.is_finite()) {
                return Err(format!("motion-finite: the motion samples to {x} (ends at t = {end})"));
            }
            Ok(())
        }
        Err(_) => Ok(()),
    }
}

/// A loaded robot is consistent, computes finite torques (or a clean error)
/// at rest and at its file's state, and survives a round trip through TOML.
pub fn loaded_robot(loaded: &LoadedRobot) -> Result<(), String> {
    let n = loaded.robot.dof();
    if loaded.joint_names.len() != n {
        return Err(format!("names-count: {} names for {n} joints", loaded.joint_names.len()));
    }
    let mut names: Vec<&str> = loaded.joint_names.iter().map(String::as_str).collect();
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("names-unique: two joints named {:?}", w[0]));
    }
    let zeros = vec![0.0; n];
    torques_finite(loaded, &zeros, &zeros, &zeros, "at rest")?;
    if let Some(s) = &loaded.state {
        if s.q.len() != n || s.qd.len() != n || s.qdd.len() != n {
            return Err(format!(
                "state-length: a state of {}/{}/{} for {n} joints",
                s.q.len(),
                s.qd.len(),
                s.qdd.len()
            ));
        }
        torques_finite(loaded, &s.q, &s.qd, &s.qdd, "at the file's state")?;
    }
    for text in &loaded.warnings {
        if text.chars().count() > MAX_MESSAGE_CHARS {
            return Err(format!("warning-length: a warning of {} characters", text.chars().count()));
        }
    }
    for w in &loaded.warnings {
        if let Some(c) = w.chars().find(|&c| c.is_control() && c != '\t') {
            return Err(format!("warning-control: a warning holds the raw control character {c:?}"));
        }
    }
    round_trip(loaded)
}

fn torques_finite(loaded: &LoadedRobot, q: &[f64], qd: &[f64], qdd: &[f64], at: &str) -> Result<(), String> {
    match scara_core::rnea(&loaded.robot, &scara_core::State::new(q, qd), qdd) {
        Ok(tau) => match tau.iter().position(|t| !t.is_finite()) {
            Some(i) => Err(format!(
                "torque-finite: joint {:?} gets torque {} {at}, with no error",
                loaded.joint_names.get(i).map_or("?", String::as_str),
                tau[i]
            )),
            None => Ok(()),
        },
        Err(e) => {
            if loaded.describe(&e).trim().is_empty() {
                Err("torque-error-message: a torque error without a message".into())
            } else {
                Ok(())
            }
        }
    }
}

/// The robot written as TOML loads again, with the same joints and names.
fn round_trip(loaded: &LoadedRobot) -> Result<(), String> {
    let toml = scara_io::to_toml(loaded, "scara-io tests");
    match scara_io::load_str(&toml, SourceFormat::Toml, None).map(Box::new) {
        Ok(again) => {
            if again.robot.dof() != loaded.robot.dof() || again.joint_names != loaded.joint_names {
                return Err(format!(
                    "round-trip-same: written as TOML it reloads as {:?}, not {:?}",
                    again.joint_names, loaded.joint_names
                ));
            }
            Ok(())
        }
        Err(e) => Err(format!("round-trip-loads: written as TOML it does not load again: {e}")),
    }
}

/// An error has a message, says where in the text it is when the text is at
/// fault, prints on one line without control characters, and is short.
pub fn error(e: &LoadError, text: &str, path: Option<&Path>) -> Result<(), String> {
    let shown = e.to_string();
    if e.message.trim().is_empty() {
        return Err(format!("error-message: an error of kind {:?} without a message", e.kind));
    }
    if let Some(c) = shown.chars().find(|&c| c.is_control() && c != '\t') {
        return Err(format!(
            "error-control: the error prints the raw control character {c:?}: {}",
            shown.escape_debug()
        ));
    }
    if shown.chars().count() > MAX_MESSAGE_CHARS {
        return Err(format!("error-length: an error of {} characters", shown.chars().count()));
    }
    if shown.contains(FOREIGN_CONTENT) {
        return Err(format!("error-foreign: the error echoes another file's content: {shown}"));
    }
    if e.kind != ErrorKind::Io && !text.trim().is_empty() && e.line.is_none() && e.path.as_deref() == path {
        return Err(format!("error-line: a {} error without a line: {shown}", e.kind.name()));
    }
    if let Some(line) = e.line {
        let lines = text.lines().count().max(1);
        // The line of an error in this text (not in a file it names) is one of its lines.
        if e.path.as_deref() == path && (line == 0 || line > lines + 1) {
            return Err(format!("error-line-range: line {line} of a text of {lines} lines: {shown}"));
        }
    }
    Ok(())
}

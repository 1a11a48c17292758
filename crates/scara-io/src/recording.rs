//! Recordings to identify a robot from: a CSV of `t`, every joint's `q_` and
//! measured torque `tau_` (or `rnea_`, as `scara-cli simulate -f csv` writes
//! it), and optionally every joint's `qd_` and `qdd_`, read as every CSV of
//! joint columns is.

use std::path::Path;

use crate::error::{ErrorKind, LoadError, Result};
use crate::file::{read_text, MAX_RECORDING_BYTES};
use crate::joint_csv::{JointCsv, Layout, Need, Quantity};
use crate::robot::LoadedRobot;
use crate::toml_messages::plural;

/// The columns of a recording.
const RECORDING: Layout = Layout {
    what: "recording",
    time: Need::Required,
    quantities: &[
        Quantity::required("q"),
        Quantity { prefix: "tau", also: Some("rnea"), need: Need::Required },
        Quantity::optional("qd"),
        Quantity::optional("qdd"),
    ],
    positional: false,
    units: "s, rad or m, per s, per s², N·m or N",
};

/// A recording's samples, in SI units: one row of dof values per sample
/// (row-major), q̇ and q̈ where the file has them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recording {
    /// The sample times, s.
    pub t: Vec<f64>,
    /// Positions, rad or m.
    pub q: Vec<f64>,
    /// Velocities, rad/s or m/s.
    pub qd: Option<Vec<f64>>,
    /// Accelerations, rad/s² or m/s².
    pub qdd: Option<Vec<f64>>,
    /// Joint torques and forces, N·m or N.
    pub tau: Vec<f64>,
}

/// Reads the recording at `path` for `robot`: a regular file of at most
/// [`MAX_RECORDING_BYTES`] with at least two samples.
///
/// # Errors
/// A [`LoadError`] naming the path, and where the content is at fault the
/// line, column, joint and quantity.
///
/// # Example
/// ```
/// use std::path::Path;
/// let seed = scara_io::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
/// let dir = std::env::temp_dir().join(format!("scara-io-doc-recording-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).expect("a folder");
/// let path = dir.join("run.csv");
/// // Columns by name, in any order; q̇ and q̈ are optional.
/// let csv = "t,tau_j1,tau_j2,tau_j3,q_j1,q_j2,q_j3\n0,1,2,3,0,0,0.5\n0.01,1.5,2.5,3.5,0.01,0,0.5\n";
/// std::fs::write(&path, csv).expect("written");
/// let recording = scara_io::read_recording(&path, &seed)?;
/// assert_eq!(recording.t, [0.0, 0.01]);
/// assert_eq!(recording.tau, [1.0, 2.0, 3.0, 1.5, 2.5, 3.5]);
/// assert!(recording.qd.is_none());
/// // A missing joint is named.
/// std::fs::write(&path, "t,q_j1,q_j2,tau_j1,tau_j2,tau_j3\n0,0,0,0,0,0\n").expect("written");
/// let err = scara_io::read_recording(&path, &seed).unwrap_err();
/// assert_eq!(err.joint.as_deref(), Some("j3"), "{err}");
/// # std::fs::remove_dir_all(&dir).ok();
/// # Ok::<(), scara_io::LoadError>(())
/// ```
pub fn read_recording(path: &Path, robot: &LoadedRobot) -> Result<Recording> {
    let text = read_text(path, "recording", MAX_RECORDING_BYTES)?;
    let mut csv = JointCsv::new(text.as_bytes(), Some(path), &robot.joint_names, RECORDING)?;
    let mut r = Recording::default();
    let mut qd = Vec::new();
    let mut qdd = Vec::new();
    while csv.next_row()? {
        r.t.push(csv.time());
        for (i, out) in [&mut r.q, &mut r.tau, &mut qd, &mut qdd].into_iter().enumerate() {
            out.extend_from_slice(csv.values(i).unwrap_or(&[]));
        }
    }
    r.qd = csv.values(2).is_some().then_some(qd);
    r.qdd = csv.values(3).is_some().then_some(qdd);
    if r.t.len() < 2 {
        let message = format!("the recording has {} sample{}, expected at least 2", r.t.len(), plural(r.t.len()));
        return Err(LoadError::new(ErrorKind::Format, message).with_path(path));
    }
    Ok(r)
}

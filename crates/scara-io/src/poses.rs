//! Target poses from a CSV file, one a row, read one at a time: a batch of
//! poses of any length for inverse kinematics, solved as it is read.
//!
//! The header names the columns `x`, `y`, `z` (m, world frame) and the
//! orientation as `roll`, `pitch`, `yaw` (rad, URDF's fixed axes: R =
//! Rz(yaw)·Ry(pitch)·Rx(roll), as robot files give poses) or as `qw`, `qx`,
//! `qy`, `qz` (a unit quaternion, normalised when its norm is within 10⁻³
//! of 1, as in robot files); a reader of positions alone takes no
//! orientation. Columns of other names are ignored, and the file is read as
//! every CSV of scara is (RFC 4180 quoting, blank lines and `#` comments
//! skipped; see the crate's CSV reader); every error names the file, line
//! and column.
//!
//! ```
//! use scara_io::PoseReader;
//! let csv = "x,y,z,roll,pitch,yaw\n0.5,0.2,0.1,0,0,1.5\n";
//! let mut reader = PoseReader::new(csv.as_bytes(), "poses.csv", false)?;
//! let target = reader.next_pose()?.expect("a pose");
//! assert_eq!((target.line, target.pose.translation.vector.x), (2, 0.5));
//! assert!(reader.next_pose()?.is_none());
//! # Ok::<(), scara_io::LoadError>(())
//! ```

use std::io::BufRead;
use std::path::Path;

use scara_core::nalgebra::{Isometry3, Translation3};

use crate::error::{LoadError, Result};
use crate::joint_csv::{open_csv, Columns, JointCsv, Layout};
use crate::pose::{from_xyz_rpy, quaternion};

/// The columns of a poses file, by index: x, y, z, then the angles, then the quaternion.
const NAMES: &[&str] = &["x", "y", "z", "roll", "pitch", "yaw", "qw", "qx", "qy", "qz"];

/// Where each part of a pose is in [`NAMES`].
const POSITION: std::ops::Range<usize> = 0..3;
const ANGLES: std::ops::Range<usize> = 3..6;
const QUATERNION: std::ops::Range<usize> = 6..10;

/// No column per joint: a poses file is read by its named columns alone.
const POSES: Layout = Layout {
    what: "poses CSV",
    time: crate::joint_csv::Need::Ignored,
    quantities: &[],
    positional: false,
    units: "m, rad",
};

const HELP: &str = "a header row naming x, y, z (m, world frame) and the orientation as roll, pitch, yaw (rad, \
                    URDF's fixed axes: R = Rz(yaw)·Ry(pitch)·Rx(roll)) or as qw, qx, qy, qz (a unit quaternion); \
                    other columns are ignored";

const HELP_POSITIONS: &str = "a header row naming x, y, z (m, world frame); other columns are ignored";

/// How the rows of a file give the orientation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Orientation {
    Angles,
    Quaternion,
    /// Positions alone: the pose's rotation is the identity.
    None,
}

/// One pose of the file and the line it came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TargetPose {
    /// The world pose (the identity rotation for a reader of positions alone).
    pub pose: Isometry3<f64>,
    /// The 1-based line of the file.
    pub line: usize,
}

/// A reader of target poses from CSV text, header first, then one pose at a time.
pub struct PoseReader<R> {
    csv: JointCsv<R>,
    orientation: Orientation,
}

impl PoseReader<std::io::BufReader<std::fs::File>> {
    /// The reader of the poses file at `path` (its header read); see [`PoseReader::new`].
    ///
    /// # Errors
    /// As [`PoseReader::new`]; and a file that is missing, a directory or unreadable.
    pub fn open(path: &Path, positions_only: bool) -> Result<Self> {
        PoseReader::new(open_csv(path, "poses file")?, path, positions_only)
    }
}

impl<R: BufRead> PoseReader<R> {
    /// Reads the header of `input` (named `path` in messages): x, y, z and,
    /// unless `positions_only`, one orientation, each of its columns.
    ///
    /// # Errors
    /// A [`LoadError`] with the path and line: no header, a column of the
    /// position missing or given twice, no orientation or two of them, or
    /// one with a column missing.
    pub fn new(input: R, path: impl AsRef<Path>, positions_only: bool) -> Result<Self> {
        let (names, help) = if positions_only { (&NAMES[POSITION], HELP_POSITIONS) } else { (NAMES, HELP) };
        let columns = Some(Columns { names, help });
        let csv = JointCsv::with_columns(input, Some(path.as_ref()), &[], POSES, columns)?;
        let has = |range: std::ops::Range<usize>| range.filter(|&c| csv.column(c).is_some()).count();
        if let Some(c) = POSITION.clone().find(|&c| csv.column(c).is_none()) {
            return Err(csv.header_fault(format!("the header has no column {} of the target's position", NAMES[c])));
        }
        let orientation = if positions_only {
            Orientation::None
        } else {
            for part in [ANGLES, QUATERNION] {
                let given = has(part.clone());
                if given > 0 && given < part.len() {
                    let missing = part.clone().find(|&c| csv.column(c).is_none()).unwrap_or(part.start);
                    let listed = NAMES[part].join(", ");
                    return Err(csv.header_fault(format!(
                        "the header has no column {} of the orientation {listed}: give all of them",
                        NAMES[missing]
                    )));
                }
            }
            match (has(ANGLES) > 0, has(QUATERNION) > 0) {
                (true, false) => Orientation::Angles,
                (false, true) => Orientation::Quaternion,
                (true, true) => {
                    return Err(csv.header_fault(
                        "both roll, pitch, yaw and qw, qx, qy, qz give the orientation: give one of them".into(),
                    ))
                }
                (false, false) => {
                    return Err(csv.header_fault(
                        "the header gives no orientation: columns roll, pitch, yaw or qw, qx, qy, qz (or read \
                         positions alone)"
                            .into(),
                    ))
                }
            }
        };
        Ok(PoseReader { csv, orientation })
    }

    /// The file as messages name it (`<stdin>` for standard input).
    pub fn path(&self) -> &Path {
        self.csv.path().unwrap_or(Path::new("<stdin>"))
    }

    /// The next pose of the file; `None` at its end.
    ///
    /// # Errors
    /// A [`LoadError`] naming the file, line and column of a cell that is
    /// not a finite number, of a row of the wrong length, or of a quaternion
    /// that is not of unit norm.
    pub fn next_pose(&mut self) -> Result<Option<TargetPose>> {
        if !self.csv.next_row()? {
            return Ok(None);
        }
        let value = |c: usize| self.csv.column(c).unwrap_or(0.0);
        let xyz = [0, 1, 2].map(value);
        let pose = match self.orientation {
            Orientation::Angles => from_xyz_rpy(xyz, [3, 4, 5].map(value)),
            Orientation::None => Isometry3::translation(xyz[0], xyz[1], xyz[2]),
            Orientation::Quaternion => {
                let rotation = quaternion([6, 7, 8, 9].map(value))
                    .map_err(|why| self.fault(QUATERNION.start, format!("qw, qx, qy, qz = {why}")))?;
                Isometry3::from_parts(Translation3::new(xyz[0], xyz[1], xyz[2]), rotation)
            }
        };
        Ok(Some(TargetPose { pose, line: self.csv.line() }))
    }

    /// An error at the current row's column `column`.
    fn fault(&self, column: usize, message: String) -> LoadError {
        self.csv.column_fault(column, message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poses(csv: &str, positions_only: bool) -> Result<Vec<TargetPose>> {
        let mut reader = PoseReader::new(csv.as_bytes(), "p.csv", positions_only)?;
        let mut out = Vec::new();
        while let Some(p) = reader.next_pose()? {
            out.push(p);
        }
        Ok(out)
    }

    #[test]
    fn angles_and_quaternions_give_the_same_rotation() {
        let angles = poses("yaw,x,y,z,roll,pitch,t\n0.3,1,2,3,0.1,0.2,9\n", false).expect("angles");
        let r = angles[0].pose.rotation;
        let q = r.quaternion();
        let csv = format!("x,y,z,qw,qx,qy,qz\n1,2,3,{},{},{},{}\n", q.w, q.i, q.j, q.k);
        let quaternion = poses(&csv, false).expect("quaternion");
        assert!(quaternion[0].pose.rotation.angle_to(&r) < 1e-15);
        assert_eq!(angles[0].pose.translation.vector, quaternion[0].pose.translation.vector);
        assert_eq!(angles[0].line, 2);
        // A quaternion written to a few digits is normalised.
        assert!(poses("x,y,z,qw,qx,qy,qz\n0,0,0,0.7071,0.7071,0,0\n", false).is_ok());
    }

    #[test]
    fn positions_alone_ignore_the_orientation_columns() {
        let got = poses("x,y,z,roll\n1,2,3,nonsense\n", true).expect("positions");
        assert_eq!(got[0].pose, Isometry3::translation(1.0, 2.0, 3.0));
    }

    #[test]
    fn bad_headers_and_cells_are_located() {
        let e = poses("x,y,roll,pitch,yaw\n", false).expect_err("no z");
        assert!(e.message.contains("no column z"), "{e}");
        assert_eq!(e.line, Some(1));
        let e = poses("x,y,z\n1,2,3\n", false).expect_err("no orientation");
        assert!(e.message.contains("no orientation"), "{e}");
        let e = poses("x,y,z,roll,pitch\n", false).expect_err("no yaw");
        assert!(e.message.contains("no column yaw"), "{e}");
        let e = poses("x,y,z,roll,pitch,yaw,qw,qx,qy,qz\n", false).expect_err("both");
        assert!(e.message.contains("give one of them"), "{e}");
        let e = poses("x,y,z,x,roll,pitch,yaw\n", false).expect_err("twice");
        assert!(e.message.contains("given twice (columns 1 and 4)"), "{e}");
        let e = poses("x,y,z,roll,pitch,yaw\n1,2,3,0,0,0\n1,2,nan,0,0,0\n", false).expect_err("nan");
        assert_eq!((e.line, e.column, e.quantity.as_deref()), (Some(3), Some(5), Some("z")), "{e}");
        assert!(e.to_string().starts_with("p.csv:3:5: column z: `nan` is not a finite number"), "{e}");
        let e = poses("x,y,z,qw,qx,qy,qz\n1,2,3,0,0,0,0\n", false).expect_err("zero quaternion");
        assert_eq!((e.line, e.column, e.quantity.as_deref()), (Some(2), Some(7), Some("qw")), "{e}");
        assert!(e.message.contains("not a unit quaternion: its norm is 0"), "{e}");
        let e = poses("x,y,z,roll,pitch,yaw\n1,2,3\n", false).expect_err("short");
        assert!(e.message.contains("this row has 3 columns, but the header has 6"), "{e}");
        assert!(poses("1,2,3\n", true).expect_err("numbers").message.contains("no header"));
    }
}

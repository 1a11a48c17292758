//! Joint states from a CSV file, read in chunks: a batch of (q, q̇, q̈) of
//! any length in bounded memory, for inverse dynamics state by state.
//!
//! The header names every column after a quantity and a joint of the robot:
//! `q_<joint>`, `qd_<joint>` and `qdd_<joint>` (rad or m, and per s, per s²),
//! in any order; columns of other names (a time `t`, a torque of a previous
//! run) are ignored, so that the CSV of `scara-cli simulate` reads back. The
//! file is read as every CSV of joint columns is (quoted names, blank lines
//! and `#` comments skipped; see the crate's CSV reader).
//!
//! ```
//! use std::path::Path;
//! // The seed's SCARA, joints j1, j2 and j3.
//! let seed = scara_io::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
//! let csv = "t,q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3\n0,0,0,0,0,0,0,1,1,1\n";
//! let mut reader = scara_io::StateReader::new(csv.as_bytes(), "states.csv", &seed)?;
//! let mut batch = scara_io::StateBatch::default();
//! assert_eq!(reader.read_chunk(4096, &mut batch)?, 1);
//! assert_eq!(batch.qdd, [1.0, 1.0, 1.0]);
//! assert_eq!(reader.read_chunk(4096, &mut batch)?, 0);
//! # Ok::<(), scara_io::LoadError>(())
//! ```

use std::io::BufRead;
use std::path::Path;

use crate::error::Result;
use crate::joint_csv::{open_csv, JointCsv, Layout, Need, Quantity};
use crate::robot::LoadedRobot;

/// The columns of a states file: every joint's q, q̇ and q̈; `t` is ignored.
const STATES: Layout = Layout {
    what: "states CSV",
    time: Need::Ignored,
    quantities: &[Quantity::required("q"), Quantity::required("qd"), Quantity::required("qdd")],
    positional: false,
    units: "rad or m, per s, per s²",
};

/// Rows of joint states: `q`, `qd` and `qdd` hold one row of dof values per
/// state (row-major), `lines` the 1-based line of the file each came from.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StateBatch {
    /// Positions, rad or m.
    pub q: Vec<f64>,
    /// Velocities, rad/s or m/s.
    pub qd: Vec<f64>,
    /// Accelerations, rad/s² or m/s².
    pub qdd: Vec<f64>,
    /// The line of each state in the file.
    pub lines: Vec<usize>,
}

impl StateBatch {
    fn clear(&mut self) {
        self.q.clear();
        self.qd.clear();
        self.qdd.clear();
        self.lines.clear();
    }
}

/// A reader of joint states from CSV text, header first, then rows on demand.
pub struct StateReader<R> {
    csv: JointCsv<R>,
}

impl StateReader<std::io::BufReader<std::fs::File>> {
    /// The reader of the states file at `path` (its header read).
    ///
    /// # Errors
    /// As [`StateReader::new`]; and a file that is missing, a directory or unreadable.
    pub fn open(path: &Path, robot: &LoadedRobot) -> Result<Self> {
        StateReader::new(open_csv(path, "states file")?, path, robot)
    }
}

impl<R: BufRead> StateReader<R> {
    /// Reads the header of `input` (named `path` in messages) and matches its
    /// columns to the joints of `robot`.
    ///
    /// # Errors
    /// A [`LoadError`](crate::LoadError) with the path and line: no header, a column given
    /// twice, a joint's q, q̇ or q̈ missing, text that cannot be read.
    pub fn new(input: R, path: impl AsRef<Path>, robot: &LoadedRobot) -> Result<Self> {
        Ok(StateReader { csv: JointCsv::new(input, Some(path.as_ref()), &robot.joint_names, STATES)? })
    }

    /// The file as messages name it (`<stdin>` for standard input).
    pub fn path(&self) -> &Path {
        self.csv.path().unwrap_or(Path::new("<stdin>"))
    }

    /// Reads up to `rows` states into `batch` (cleared first); the number
    /// read, 0 at the end of the input.
    ///
    /// # Errors
    /// A [`LoadError`](crate::LoadError) naming the file, line, column, joint and quantity of a
    /// cell that is not a finite number, or of a row of the wrong length.
    pub fn read_chunk(&mut self, rows: usize, batch: &mut StateBatch) -> Result<usize> {
        batch.clear();
        while batch.lines.len() < rows && self.csv.next_row()? {
            for (i, block) in [&mut batch.q, &mut batch.qd, &mut batch.qdd].into_iter().enumerate() {
                block.extend_from_slice(self.csv.values(i).unwrap_or(&[]));
            }
            batch.lines.push(self.csv.line());
        }
        Ok(batch.lines.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(csv: &str) -> Result<Vec<StateBatch>> {
        let seed = crate::robot::tests::seed();
        let mut reader = StateReader::new(csv.as_bytes(), "s.csv", &seed)?;
        let mut chunks = Vec::new();
        loop {
            let mut batch = StateBatch::default();
            if reader.read_chunk(2, &mut batch)? == 0 {
                return Ok(chunks);
            }
            chunks.push(batch);
        }
    }

    const HEADER: &str = "qdd_j1,qdd_j2,qdd_j3,q_j1,q_j2,q_j3,t,qd_j1,qd_j2,qd_j3\n";

    #[test]
    fn columns_go_to_their_joint_in_any_order() {
        let csv = format!("{HEADER}7,8,9,1,2,3,0.5,4,5,6\n# a comment\n\n1,1,1,1,1,1,1,1,1,1\n2,2,2,2,2,2,2,2,2,2\n");
        let chunks = read(&csv).expect("reads");
        assert_eq!(chunks.len(), 2);
        assert_eq!(chunks[0].q, [1.0, 2.0, 3.0, 1.0, 1.0, 1.0]);
        assert_eq!(chunks[0].qd, [4.0, 5.0, 6.0, 1.0, 1.0, 1.0]);
        assert_eq!(chunks[0].qdd, [7.0, 8.0, 9.0, 1.0, 1.0, 1.0]);
        assert_eq!(chunks[0].lines, [2, 5]);
        assert_eq!(chunks[1].lines, [6]);
    }

    #[test]
    fn a_bad_cell_names_line_column_and_joint() {
        let e = read(&format!("{HEADER}7,8,9,1,x,3,0.5,4,5,6\n")).expect_err("refused");
        assert_eq!((e.line, e.column), (Some(2), Some(9)));
        assert_eq!(e.joint.as_deref(), Some("j2"));
        assert_eq!(e.quantity.as_deref(), Some("q"));
        assert!(e.to_string().starts_with("s.csv:2:9: joint \"j2\": column q_j2"), "{e}");
        assert!(e.report().contains("2 | 7,8,9,1,x,3"), "{}", e.report());
    }

    #[test]
    fn a_missing_column_is_named() {
        let e = read("q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j3\n").expect_err("refused");
        assert_eq!(e.joint.as_deref(), Some("j2"));
        assert!(e.message.contains("no column qdd_j2"), "{e}");
    }

    #[test]
    fn short_rows_twice_given_columns_and_headerless_files_are_refused() {
        assert!(read(&format!("{HEADER}1,2\n")).expect_err("short").message.contains("has 2 columns"));
        let twice = "q_j1,q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3\n";
        assert!(read(twice).expect_err("twice").message.contains("given twice"));
        assert!(read("1,2,3\n").expect_err("numbers").message.contains("no header"));
        assert!(read("").expect_err("empty").message.contains("empty"));
        assert!(read(&format!("{HEADER}1,2,3,4,5,6,7,8,9,inf\n")).is_err());
    }
}

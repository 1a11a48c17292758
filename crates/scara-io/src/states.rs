//! Joint states from a CSV file, read in chunks: a batch of (q, q̇, q̈) of
//! any length in bounded memory, for inverse dynamics state by state.
//!
//! The header names every column after a quantity and a joint of the robot:
//! `q_<joint>`, `qd_<joint>` and `qdd_<joint>` (rad or m, and per s, per s²),
//! in any order; columns of other names (a time `t`, a torque of a previous
//! run) are ignored, so that the CSV of `scara-cli simulate` reads back.
//! Blank lines and lines starting with `#` are skipped.
//!
//! ```
//! let seed = scara_io::builtin::seed_scara();
//! let csv = "t,q_j1,q_j2,q_j3,qd_j1,qd_j2,qd_j3,qdd_j1,qdd_j2,qdd_j3\n0,0,0,0,0,0,0,1,1,1\n";
//! let mut reader = scara_io::StateReader::new(csv.as_bytes(), "states.csv", &seed)?;
//! let mut batch = scara_io::StateBatch::default();
//! assert_eq!(reader.read_chunk(4096, &mut batch)?, 1);
//! assert_eq!(batch.qdd, [1.0, 1.0, 1.0]);
//! assert_eq!(reader.read_chunk(4096, &mut batch)?, 0);
//! # Ok::<(), scara_io::LoadError>(())
//! ```

use std::io::{BufRead, Read};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::error::{name_list, quote, shorten, ErrorKind, LoadError, Result};
use crate::robot::LoadedRobot;

/// The longest line of a states CSV, in bytes (1 MiB): thousands of joints'
/// numbers; a longer line is refused before it is held.
pub const MAX_STATE_LINE_BYTES: u64 = 1024 * 1024;

/// The quantities of a state, as the header's prefixes spell them.
const QUANTITIES: [&str; 3] = ["q", "qd", "qdd"];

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

    fn block(&mut self, quantity: usize) -> &mut Vec<f64> {
        match quantity {
            0 => &mut self.q,
            1 => &mut self.qd,
            _ => &mut self.qdd,
        }
    }
}

/// Where a column's numbers go: quantity (0 q, 1 q̇, 2 q̈) and joint.
#[derive(Clone, Copy, Debug)]
struct Slot {
    quantity: usize,
    joint: usize,
}

/// A reader of joint states from CSV text, header first, then rows on demand.
pub struct StateReader<R> {
    input: R,
    /// The file as messages name it (`<stdin>` for standard input).
    path: PathBuf,
    joint_names: Vec<String>,
    /// One entry per column of the header: where its numbers go, if anywhere.
    slots: Vec<Option<Slot>>,
    /// The header's column names, for messages.
    header: Vec<String>,
    /// The 1-based number of the last line read.
    line: usize,
    text: String,
    row: Vec<f64>,
}

impl StateReader<std::io::BufReader<std::fs::File>> {
    /// The reader of the states file at `path` (its header read).
    ///
    /// # Errors
    /// As [`StateReader::new`]; and a file that is missing, a directory or unreadable.
    pub fn open(path: &Path, robot: &LoadedRobot) -> Result<Self> {
        let refused = |reason: String| LoadError::new(ErrorKind::Io, reason).with_path(path);
        if path.is_dir() {
            return Err(refused("is a directory, not a states file".into()));
        }
        let file = std::fs::File::open(path).map_err(|e| {
            refused(match e.kind() {
                std::io::ErrorKind::NotFound => "cannot read the states file: no such file".into(),
                std::io::ErrorKind::PermissionDenied => "cannot read the states file: permission denied".into(),
                _ => format!("cannot read the states file: {e}"),
            })
        })?;
        StateReader::new(std::io::BufReader::with_capacity(1 << 16, file), path, robot)
    }
}

impl<R: BufRead> StateReader<R> {
    /// Reads the header of `input` (named `path` in messages) and matches its
    /// columns to the joints of `robot`.
    ///
    /// # Errors
    /// A [`LoadError`] with the path and line: no header, a column given
    /// twice, a joint's q, q̇ or q̈ missing, text that cannot be read.
    pub fn new(input: R, path: impl AsRef<Path>, robot: &LoadedRobot) -> Result<Self> {
        let mut reader = StateReader {
            input,
            path: path.as_ref().to_path_buf(),
            joint_names: robot.joint_names.clone(),
            slots: Vec::new(),
            header: Vec::new(),
            line: 0,
            text: String::new(),
            row: vec![0.0; 3 * robot.joint_names.len()],
        };
        if !reader.next_line()? {
            return Err(reader.fault(0..0, "the states CSV is empty".into()));
        }
        reader.read_header()?;
        Ok(reader)
    }

    /// The file as messages name it (`<stdin>` for standard input).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The help every error of the file ends with: which columns it needs.
    fn help(&self) -> String {
        format!(
            "a header row naming q_<joint>, qd_<joint> and qdd_<joint> for every joint ({}), in SI units (rad or m, \
             per s, per s²); other columns are ignored",
            name_list(&self.joint_names)
        )
    }

    /// An error at byte range `span` of the current line.
    fn fault(&self, span: std::ops::Range<usize>, message: String) -> LoadError {
        let error = LoadError::new(ErrorKind::Format, message).with_help(self.help()).with_path(&self.path);
        at_line(error, self.line, self.text.trim_end_matches(['\n', '\r']), span)
    }

    /// Reads the next line that is neither blank nor a comment into `text`;
    /// false at the end of the input.
    fn next_line(&mut self) -> Result<bool> {
        loop {
            self.text.clear();
            let read = (&mut self.input).take(MAX_STATE_LINE_BYTES + 1).read_line(&mut self.text);
            let n = read.map_err(|e| {
                let reason = match e.kind() {
                    std::io::ErrorKind::InvalidData => "is not a text file (not UTF-8)".to_string(),
                    _ => format!("cannot be read: {e}"),
                };
                LoadError::new(ErrorKind::Io, format!("line {}: {reason}", self.line + 1)).with_path(&self.path)
            })?;
            if n == 0 {
                return Ok(false);
            }
            self.line += 1;
            if n as u64 > MAX_STATE_LINE_BYTES {
                let message = format!("line {} is longer than {MAX_STATE_LINE_BYTES} bytes", self.line);
                return Err(LoadError::new(ErrorKind::Format, message).with_path(&self.path));
            }
            let content = self.text.trim();
            if !(content.is_empty() || content.starts_with('#')) {
                return Ok(true);
            }
        }
    }

    /// Matches the header's columns to joints and quantities.
    fn read_header(&mut self) -> Result<()> {
        let content = self.text.trim_end_matches(['\n', '\r']).trim_start_matches('\u{feff}').to_string();
        let offset = self.text.len() - self.text.trim_start_matches('\u{feff}').len();
        let mut seen: Vec<Option<usize>> = vec![None; self.row.len()];
        for (k, (name, span)) in cells(&content).enumerate() {
            let span = span.start + offset..span.end + offset;
            if name.parse::<f64>().is_ok() {
                return Err(self.fault(span, "the states CSV has no header row: its first row is numbers".into()));
            }
            let slot = self.slot(name);
            if let Some(s) = slot {
                let index = s.quantity * self.joint_names.len() + s.joint;
                if let Some(first) = seen[index] {
                    let message =
                        format!("column {} is given twice (columns {} and {})", quote(name), first + 1, k + 1);
                    return Err(self.fault(span, message));
                }
                seen[index] = Some(k);
            }
            self.slots.push(slot);
            self.header.push(name.to_string());
        }
        if let Some(index) = seen.iter().position(Option::is_none) {
            let dof = self.joint_names.len();
            let (quantity, joint) = (QUANTITIES[index / dof], &self.joint_names[index % dof]);
            let message = format!("the header has no column {quantity}_{joint} for joint {}", quote(joint));
            return Err(self.fault(0..content.len().max(1), message).with_joint(joint.clone()).with_quantity(quantity));
        }
        Ok(())
    }

    /// Where a column named `name` goes, if it names a quantity of a joint.
    fn slot(&self, name: &str) -> Option<Slot> {
        // Longest prefix first: "qdd_" before "qd_" before "q_".
        (0..QUANTITIES.len()).rev().find_map(|quantity| {
            let joint = name.strip_prefix(QUANTITIES[quantity])?.strip_prefix('_')?;
            let joint = self.joint_names.iter().position(|j| j == joint)?;
            Some(Slot { quantity, joint })
        })
    }

    /// Reads up to `rows` states into `batch` (cleared first); the number
    /// read, 0 at the end of the input.
    ///
    /// # Errors
    /// A [`LoadError`] naming the file, line, column, joint and quantity of a
    /// cell that is not a finite number, or of a row of the wrong length.
    pub fn read_chunk(&mut self, rows: usize, batch: &mut StateBatch) -> Result<usize> {
        batch.clear();
        while batch.lines.len() < rows && self.next_line()? {
            self.read_row()?;
            let dof = self.joint_names.len();
            for quantity in 0..QUANTITIES.len() {
                batch.block(quantity).extend_from_slice(&self.row[quantity * dof..(quantity + 1) * dof]);
            }
            batch.lines.push(self.line);
        }
        Ok(batch.lines.len())
    }

    /// Parses the current line into `row` (q, then q̇, then q̈ of every joint).
    fn read_row(&mut self) -> Result<()> {
        let content = self.text.trim_end_matches(['\n', '\r']);
        let mut count = 0;
        for (k, (cell, span)) in cells(content).enumerate() {
            count += 1;
            let Some(slot) = self.slots.get(k) else { continue };
            let Some(slot) = *slot else { continue };
            match cell.parse::<f64>() {
                Ok(x) if x.is_finite() => self.row[slot.quantity * self.joint_names.len() + slot.joint] = x,
                _ => {
                    let joint = self.joint_names[slot.joint].clone();
                    let quantity = QUANTITIES[slot.quantity];
                    let message = format!(
                        "column {}_{} (joint {}): `{}` is not a finite number",
                        quantity,
                        shorten(&joint),
                        quote(&joint),
                        shorten(cell)
                    );
                    return Err(self.fault(span, message).with_joint(joint).with_quantity(quantity));
                }
            }
        }
        if count != self.slots.len() {
            let message = format!("this row has {count} columns, but the header has {}", self.slots.len());
            return Err(self.fault(0..content.len().max(1), message));
        }
        Ok(())
    }
}

/// The cells of a CSV line, trimmed, with their byte ranges in the line.
fn cells(line: &str) -> impl Iterator<Item = (&str, std::ops::Range<usize>)> {
    let mut at = 0;
    line.split(',').map(move |cell| {
        let start = at;
        at += cell.len() + 1;
        let lead = cell.len() - cell.trim_start().len();
        let trimmed = cell.trim();
        (trimmed, start + lead..start + lead + trimmed.len().max(1))
    })
}

/// The most lines an error pads its quoted line with, so that a fault deep
/// in a long file keeps its line number without holding that many lines.
const QUOTED_LINE_MAX: usize = 1 << 20;

/// `error` located at byte range `span` of `text`, line `line` of the file:
/// line and column set, and the line quoted where that is cheap.
fn at_line(error: LoadError, line: usize, text: &str, span: std::ops::Range<usize>) -> LoadError {
    if line == 0 {
        return error;
    }
    let column = text.get(..span.start.min(text.len())).map_or(1, |s| s.chars().count() + 1);
    let mut error = if line <= QUOTED_LINE_MAX {
        // The error quotes its line from a text of `line` lines: the ones before are empty.
        let padding = line - 1;
        let source: Arc<str> = Arc::from(format!("{}{text}", "\n".repeat(padding)));
        error.with_span(span.start + padding..span.end + padding).with_source(&source)
    } else {
        error
    };
    error.line = Some(line);
    error.column = Some(column);
    error
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(csv: &str) -> Result<Vec<StateBatch>> {
        let seed = crate::builtin::seed_scara();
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

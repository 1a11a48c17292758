//! The one reader of CSV files with a column per joint and quantity: the
//! states of `torques --states`, the recordings `identify` fits and the CSV
//! motions `simulate` follows all read through it, so that each file scara
//! writes reads back into the others the same way.
//!
//! A header row names the columns: `t` (s) and `<quantity>_<joint>` (for
//! example `q_elbow`, `qd_elbow`), in any order; a caller says which
//! quantities it needs, which it takes when present (for every joint or for
//! none) and whether it reads `t`. Columns of other names are ignored.
//!
//! Fields are read as RFC 4180 has them: a field in double quotes may hold
//! commas, doubled quotes (`""`) and line breaks, so that a joint called
//! `a,b` or `a"b` is found by its name. A header field is matched as it is
//! written first, and else with the spaces around it dropped (a hand-written
//! `t, q_j1`), so that a joint whose name begins or ends with a space is
//! still found in the files scara writes. Numbers may have spaces around
//! them. Lines end in LF, CRLF or a lone CR (old Mac files); blank lines and
//! lines starting with `#` are skipped; a leading byte order mark is dropped.
//!
//! Every error names the file, the line, the column, and where it is about
//! one the joint and the quantity; the line is quoted with a mark under the
//! field. Lines are read one record at a time, each at most
//! [`MAX_CSV_LINE_BYTES`], so that a file of any length reads in bounded
//! memory.

use std::collections::HashMap;
use std::io::BufRead;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use csv_core::ReadFieldResult;

use crate::error::{name_list, quote, shorten, ErrorKind, LoadError, Result};
use crate::toml_messages::plural;

/// The longest line (record) of a CSV of joint columns, in bytes (1 MiB):
/// thousands of joints' numbers; a longer line is refused before it is held.
pub const MAX_CSV_LINE_BYTES: u64 = 1024 * 1024;

/// How a caller takes a column or a quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Need {
    /// The file must have it (for every joint).
    Required,
    /// Taken when the file has it, which it has for every joint or for none.
    Optional,
    /// Not read: a column of that name is ignored like any other.
    Ignored,
}

/// A quantity read per joint: its column prefix and how it is needed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Quantity {
    /// The prefix of its columns, before `_<joint>` (`q`, `qd`, `tau`).
    pub prefix: &'static str,
    /// Another prefix read as the same quantity when no column has the
    /// first (`rnea` for `tau`: the torques `simulate` writes).
    pub also: Option<&'static str>,
    pub need: Need,
}

impl Quantity {
    /// A quantity the file must have, for every joint.
    pub(crate) const fn required(prefix: &'static str) -> Self {
        Quantity { prefix, also: None, need: Need::Required }
    }

    /// A quantity taken where the file has it, for every joint or for none.
    pub(crate) const fn optional(prefix: &'static str) -> Self {
        Quantity { prefix, also: None, need: Need::Optional }
    }
}

/// The columns a caller reads.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Layout {
    /// The file as messages call it ("states CSV", "recording").
    pub what: &'static str,
    /// The column `t`, the sample times (s).
    pub time: Need,
    /// The quantities, in the order a header without names lists them.
    pub quantities: &'static [Quantity],
    /// Whether a header that names no column may stand for `t` and then
    /// the quantities in order, each for every joint (the form CSV motions
    /// had before their columns were named).
    pub positional: bool,
    /// The units of the numbers, for the help of every error.
    pub units: &'static str,
}

/// Where a column's numbers go.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Time,
    /// Quantity (index into the layout's) and joint.
    Value(usize, usize),
    /// A column named on its own (an index into the caller's names).
    Column(usize),
}

/// Columns named on their own rather than per joint (a pose's `x`, `y`,
/// `z`), each taken where the header has it: the caller says which it needs,
/// and the help its errors end with.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Columns {
    pub names: &'static [&'static str],
    pub help: &'static str,
}

/// One field of the current record: where it is in the raw text, and its
/// value (quotes undone) in the output buffer.
#[derive(Clone, Debug)]
struct Field {
    raw: Range<usize>,
    value: Range<usize>,
}

/// A reader of a CSV of joint columns: the header matched at construction,
/// then one row at a time.
pub(crate) struct JointCsv<R> {
    input: R,
    /// The file as messages name it, if it is named.
    path: Option<PathBuf>,
    joint_names: Vec<String>,
    layout: Layout,
    /// One entry per column of the header.
    slots: Vec<Option<Slot>>,
    /// The quantities of the layout the file has.
    present: Vec<bool>,
    /// The 1-based number of the last physical line read.
    last_line: usize,
    /// The 1-based line the current record starts on.
    record_line: usize,
    /// The raw text of the current record, with its line ending.
    text: Vec<u8>,
    /// The fields' values, unquoted.
    out: Vec<u8>,
    fields: Vec<Field>,
    /// The number of fields of the current record (more than `fields` holds
    /// when a row is longer than the header).
    count: usize,
    parser: csv_core::Reader,
    /// The current row's numbers: quantity by quantity, joint by joint.
    values: Vec<f64>,
    time: f64,
    /// The columns named on their own, if the caller reads any.
    columns: Option<Columns>,
    /// The current row's value of each of them (0 where the header has none).
    column_values: Vec<f64>,
    /// The header's field of each of them.
    column_fields: Vec<Option<usize>>,
}

impl<R: BufRead> JointCsv<R> {
    /// Reads the header of `input` and matches its columns to `joint_names`
    /// as `layout` asks.
    ///
    /// # Errors
    /// A [`LoadError`] with the path and line: an empty file, no header, a
    /// column given twice, a needed column missing, text that cannot be read.
    pub(crate) fn new(input: R, path: Option<&Path>, joint_names: &[String], layout: Layout) -> Result<Self> {
        Self::with_columns(input, path, joint_names, layout, None)
    }

    /// [`JointCsv::new`], reading `columns` besides.
    pub(crate) fn with_columns(
        input: R,
        path: Option<&Path>,
        joint_names: &[String],
        layout: Layout,
        columns: Option<Columns>,
    ) -> Result<Self> {
        let named = columns.map_or(0, |c| c.names.len());
        let mut reader = JointCsv {
            input,
            path: path.map(Path::to_path_buf),
            joint_names: joint_names.to_vec(),
            layout,
            slots: Vec::new(),
            present: vec![false; layout.quantities.len()],
            last_line: 0,
            record_line: 0,
            text: Vec::new(),
            out: Vec::new(),
            fields: Vec::new(),
            count: 0,
            parser: csv_core::Reader::new(),
            values: vec![0.0; layout.quantities.len() * joint_names.len()],
            time: 0.0,
            columns,
            column_values: vec![0.0; named],
            column_fields: vec![None; named],
        };
        if !reader.next_record(usize::MAX)? {
            return Err(reader.fault(0..0, format!("the {} is empty", layout.what)));
        }
        reader.read_header()?;
        Ok(reader)
    }

    /// The file as messages name it.
    pub(crate) fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    /// The 1-based line the current row starts on.
    pub(crate) fn line(&self) -> usize {
        self.record_line
    }

    /// The current row's time (0 where the layout does not read `t`).
    pub(crate) fn time(&self) -> f64 {
        self.time
    }

    /// The current row's values of quantity `quantity` (an index into the
    /// layout's), one per joint; `None` where the file does not have it.
    pub(crate) fn values(&self, quantity: usize) -> Option<&[f64]> {
        let dof = self.joint_names.len();
        self.present[quantity].then(|| &self.values[quantity * dof..(quantity + 1) * dof])
    }

    /// The current row's value of column `column` (an index into the
    /// caller's names); `None` where the header does not have it.
    pub(crate) fn column(&self, column: usize) -> Option<f64> {
        self.column_fields[column].map(|_| self.column_values[column])
    }

    /// An error about the header, for a caller that checks its columns
    /// before the first row is read.
    pub(crate) fn header_fault(&self, message: String) -> LoadError {
        self.record_fault(message)
    }

    /// An error at the current row's field of column `column` (one the header has).
    pub(crate) fn column_fault(&self, column: usize, message: String) -> LoadError {
        let name = self.columns.map_or("", |c| c.names[column]);
        self.field_fault(self.column_fields[column].unwrap_or(0), message).with_quantity(name)
    }

    /// The help every error of the file ends with: which columns it needs.
    fn help(&self) -> String {
        if let Some(columns) = self.columns {
            return columns.help.to_string();
        }
        let mut columns = Vec::new();
        if self.layout.time == Need::Required {
            columns.push("t".to_string());
        }
        for q in self.layout.quantities {
            let name = match q.also {
                Some(also) => format!("{}_<joint> (or {also}_<joint>)", q.prefix),
                None => format!("{}_<joint>", q.prefix),
            };
            match q.need {
                Need::Required => columns.push(name),
                Need::Optional => columns.push(format!("optionally {name}")),
                Need::Ignored => {}
            }
        }
        let mut help = format!(
            "a header row naming {} for every joint ({}), in SI units ({}); other columns are ignored",
            columns.join(", "),
            name_list(&self.joint_names),
            self.layout.units
        );
        if self.layout.positional {
            help.push_str(
                "; or a header of any names over t, then every joint's q, optionally followed by every qd, then every \
                 qdd, in that order",
            );
        }
        help
    }

    /// The current record as text, without its final line ending.
    fn record_text(&self) -> &str {
        // Checked to be UTF-8 as it was read.
        std::str::from_utf8(&self.text).unwrap_or("").trim_end_matches(['\n', '\r'])
    }

    /// An error at byte range `span` of the current record.
    fn fault(&self, span: Range<usize>, message: String) -> LoadError {
        let mut error = LoadError::new(ErrorKind::Format, message).with_help(self.help());
        if let Some(path) = &self.path {
            error = error.with_path(path);
        }
        at_line(error, self.record_line, self.record_text(), span)
    }

    /// An error about the whole current record.
    fn record_fault(&self, message: String) -> LoadError {
        self.fault(0..self.record_text().len().max(1), message)
    }

    /// An error at the field of column `k` of the current record.
    fn field_fault(&self, k: usize, message: String) -> LoadError {
        let span = self.fields[k].raw.clone();
        let span = span.start..span.end.max(span.start + 1);
        self.fault(span, message)
    }

    /// An error at the current row's `t`, as a caller that checks the times
    /// reports it.
    pub(crate) fn time_fault(&self, message: String, help: &str) -> LoadError {
        let k = self.slots.iter().position(|s| *s == Some(Slot::Time)).unwrap_or(0);
        let mut error = self.field_fault(k, message).with_quantity("t");
        error.help = Some(help.to_string());
        error
    }

    /// The value of field `k`, quotes undone.
    fn value(&self, k: usize) -> &str {
        std::str::from_utf8(&self.out[self.fields[k].value.clone()]).unwrap_or("")
    }

    /// An I/O error while reading line `line`.
    fn io_fault(&self, e: &std::io::Error) -> LoadError {
        let reason = match e.kind() {
            std::io::ErrorKind::InvalidData => "is not a text file (not UTF-8)".to_string(),
            _ => format!("cannot be read: {e}"),
        };
        let error = LoadError::new(ErrorKind::Io, format!("line {}: {reason}", self.last_line + 1));
        match &self.path {
            Some(path) => error.with_path(path),
            None => error,
        }
    }

    /// Appends the next physical line (with its ending: LF, CRLF or CR) to
    /// `text`; false at the end of the input.
    fn read_line(&mut self) -> Result<bool> {
        let start = self.text.len();
        loop {
            let buffer = match self.input.fill_buf() {
                Ok(b) => b,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(self.io_fault(&e)),
            };
            if buffer.is_empty() {
                break;
            }
            let (take, ended) = match memchr::memchr2(b'\n', b'\r', buffer) {
                Some(i) => (i + 1, Some(buffer[i])),
                None => (buffer.len(), None),
            };
            let long = (self.text.len() - start + take) as u64 > MAX_CSV_LINE_BYTES + 2;
            let head = if self.text.is_empty() { &buffer[..take] } else { &self.text[..] };
            if long && start == 0 && head.trim_ascii_start().starts_with(b"#") {
                // A comment of any length is skipped without being held.
                self.text.clear();
                self.text.push(b'#');
            } else if long {
                let message = format!("line {} is longer than {MAX_CSV_LINE_BYTES} bytes", self.last_line + 1);
                let error = LoadError::new(ErrorKind::Format, message);
                return Err(match &self.path {
                    Some(path) => error.with_path(path),
                    None => error,
                });
            }
            let kept = match (self.text == b"#", ended) {
                (true, Some(_)) => &buffer[take - 1..take],
                (true, None) => &[],
                (false, _) => &buffer[..take],
            };
            self.text.extend_from_slice(kept);
            self.input.consume(take);
            match ended {
                Some(b'\r') => {
                    // A CR may be the first half of a CRLF.
                    match self.input.fill_buf() {
                        Ok(next) if next.first() == Some(&b'\n') => {
                            self.text.push(b'\n');
                            self.input.consume(1);
                        }
                        Ok(_) => {}
                        Err(e) => return Err(self.io_fault(&e)),
                    }
                    break;
                }
                Some(_) => break,
                None => {}
            }
        }
        if self.text.len() == start {
            return Ok(false);
        }
        if !self.text.ends_with(b"\n") && !self.text.ends_with(b"\r") {
            // The last line of a file without a final line ending.
            self.text.push(b'\n');
        }
        self.last_line += 1;
        if std::str::from_utf8(&self.text[start..]).is_err() {
            let error =
                LoadError::new(ErrorKind::Io, format!("line {}: is not a text file (not UTF-8)", self.last_line));
            return Err(match &self.path {
                Some(path) => error.with_path(path),
                None => error,
            });
        }
        Ok(true)
    }

    /// Reads the next record that is neither blank nor a comment, keeping
    /// at most `keep` of its fields (the rest are counted); false at the end
    /// of the input.
    fn next_record(&mut self, keep: usize) -> Result<bool> {
        loop {
            self.text.clear();
            if !self.read_line()? {
                return Ok(false);
            }
            if self.last_line == 1 && self.text.starts_with("\u{feff}".as_bytes()) {
                self.text.drain(..3);
            }
            let content = self.record_text().trim();
            if !(content.is_empty() || content.starts_with('#')) {
                break;
            }
        }
        self.record_line = self.last_line;
        self.fields.clear();
        self.count = 0;
        if memchr::memchr(b'"', &self.text).is_none() {
            // Without a quote, a record's fields are its text between commas,
            // as the parser would find them: split there, at a fraction of the cost.
            let content = self.record_text().len();
            self.out.clear();
            self.out.extend_from_slice(&self.text[..content]);
            let mut start = 0;
            for end in memchr::memchr_iter(b',', &self.text[..content]).chain(std::iter::once(content)) {
                if self.fields.len() < keep {
                    self.fields.push(Field { raw: start..end, value: start..end });
                }
                self.count += 1;
                start = end + 1;
            }
            return Ok(true);
        }
        self.parser.reset();
        let (mut at, mut written) = (0, 0);
        let (mut field_start, mut value_start) = (0, 0);
        loop {
            // The values are never longer than the text they are read from.
            if self.out.len() < self.text.len() + 1 {
                self.out.resize(self.text.len() + 1, 0);
            }
            let (result, read, wrote) = self.parser.read_field(&self.text[at..], &mut self.out[written..]);
            at += read;
            written += wrote;
            match result {
                ReadFieldResult::InputEmpty => {
                    if at < self.text.len() {
                        continue;
                    }
                    // A quoted field holds a line break: the record goes on.
                    let opened = self.record_line + self.text[..field_start].iter().filter(|&&b| b == b'\n').count();
                    let before = self.text.len();
                    if (before as u64) > MAX_CSV_LINE_BYTES || !self.read_line()? {
                        if self.fields.len() < keep {
                            self.fields.push(Field { raw: field_start..before, value: value_start..written });
                        }
                        let message = format!(
                            "a quoted field opened on line {opened} is not closed{}",
                            if before as u64 > MAX_CSV_LINE_BYTES {
                                format!(" within {MAX_CSV_LINE_BYTES} bytes")
                            } else {
                                " before the end of the file".to_string()
                            }
                        );
                        return Err(match self.fields.len() {
                            0 => self.record_fault(message),
                            n => self.field_fault(n - 1, message),
                        });
                    }
                }
                ReadFieldResult::OutputFull => {
                    let grown = self.out.len() * 2;
                    self.out.resize(grown, 0);
                }
                ReadFieldResult::Field { record_end } => {
                    // The raw field ends before its comma, or before the line ending.
                    let mut end = if record_end { at } else { at - 1 };
                    while record_end && end > field_start && matches!(self.text[end - 1], b'\n' | b'\r') {
                        end -= 1;
                    }
                    if self.fields.len() < keep {
                        self.fields.push(Field { raw: field_start..end, value: value_start..written });
                    }
                    self.count += 1;
                    (field_start, value_start) = (at, written);
                    if record_end {
                        return Ok(true);
                    }
                }
                ReadFieldResult::End => return Ok(true),
            }
        }
    }
}

impl<R: BufRead> JointCsv<R> {
    /// Matches the header's columns to `t` and the joints' quantities.
    fn read_header(&mut self) -> Result<()> {
        let dof = self.joint_names.len();
        let quantities = self.layout.quantities;
        if (0..self.fields.len()).all(|k| self.value(k).trim().parse::<f64>().is_ok()) {
            return Err(
                self.record_fault(format!("the {} has no header row: its first row is numbers", self.layout.what))
            );
        }
        // Each joint by its name, and by its name without spaces around it.
        let mut exact: HashMap<&str, usize> = HashMap::new();
        let mut trimmed: HashMap<&str, Vec<usize>> = HashMap::new();
        for (j, name) in self.joint_names.iter().enumerate() {
            exact.insert(name, j);
            trimmed.entry(name.trim()).or_default().push(j);
        }
        // Spellings: each quantity's prefix, then its other prefix.
        let spellings: Vec<(usize, &str)> = quantities
            .iter()
            .enumerate()
            .filter(|(_, q)| q.need != Need::Ignored)
            .flat_map(|(i, q)| std::iter::once((i, q.prefix)).chain(q.also.map(|a| (i, a))))
            .collect();
        // The column of each spelling and joint, and of `t`.
        let mut found: Vec<Option<usize>> = vec![None; spellings.len() * dof];
        let mut time: Option<usize> = None;
        let mut matched: Vec<Option<(usize, usize)>> = Vec::with_capacity(self.fields.len());
        for k in 0..self.fields.len() {
            let name = self.value(k);
            let names = self.columns.map_or(&[][..], |c| c.names);
            // A name of the caller's as written, else without the spaces around it.
            if let Some(c) =
                names.iter().position(|n| *n == name).or_else(|| names.iter().position(|n| *n == name.trim()))
            {
                if let Some(first) = self.column_fields[c] {
                    let message =
                        format!("column {} is given twice (columns {} and {})", quote(name), first + 1, k + 1);
                    return Err(self.field_fault(k, message));
                }
                self.column_fields[c] = Some(k);
                matched.push(None);
                continue;
            }
            let column = self.column_of(name, &spellings, &exact, &trimmed).map_err(|m| self.field_fault(k, m))?;
            let earlier = match column {
                None => None,
                Some(None) => time.replace(k),
                Some(Some((s, j))) => found[s * dof + j].replace(k),
            };
            if let Some(first) = earlier {
                let message = format!("column {} is given twice (columns {} and {})", quote(name), first + 1, k + 1);
                return Err(self.field_fault(k, message));
            }
            matched.push(column.flatten());
        }
        let named = found.iter().any(Option::is_some);
        if !named && self.layout.positional {
            return self.positional();
        }
        // Which spelling each quantity is read under: its own, else the other.
        let mut chosen: Vec<Option<usize>> = vec![None; quantities.len()];
        for (s, (i, _)) in spellings.iter().enumerate() {
            if chosen[*i].is_none() && found[s * dof..(s + 1) * dof].iter().any(Option::is_some) {
                chosen[*i] = Some(s);
            }
        }
        if self.layout.time == Need::Required && time.is_none() {
            let message = format!("the header has no column `t` (the sample times, s); it has {}", self.header_list());
            return Err(self.record_fault(message).with_quantity("t"));
        }
        for (i, q) in quantities.iter().enumerate() {
            let missing = match chosen[i] {
                None if q.need == Need::Required => Some(0),
                None => None,
                Some(s) => found[s * dof..(s + 1) * dof].iter().position(Option::is_none),
            };
            let Some(j) = missing else { continue };
            let joint = self.joint_names[j].clone();
            let message = match (chosen[i], q.also) {
                (Some(s), _) if q.need == Need::Optional => format!(
                    "the header has {}_ columns but none for joint {} (give one for every joint, or none)",
                    spellings[s].1,
                    quote(&joint)
                ),
                (Some(s), _) => format!(
                    "the header has no column {}_{} for joint {}",
                    spellings[s].1,
                    shorten(&joint),
                    quote(&joint)
                ),
                (None, Some(also)) => format!(
                    "the header has no column {}_{} (nor {also}_{}) for joint {}",
                    q.prefix,
                    shorten(&joint),
                    shorten(&joint),
                    quote(&joint)
                ),
                (None, None) => {
                    format!("the header has no column {}_{} for joint {}", q.prefix, shorten(&joint), quote(&joint))
                }
            };
            return Err(self.record_fault(message).with_joint(joint).with_quantity(q.prefix));
        }
        self.slots = matched
            .into_iter()
            .enumerate()
            .map(|(k, m)| match m {
                _ if time == Some(k) => (self.layout.time != Need::Ignored).then_some(Slot::Time),
                Some((s, j)) if chosen[spellings[s].0] == Some(s) => Some(Slot::Value(spellings[s].0, j)),
                _ => None,
            })
            .collect();
        for (c, k) in self.column_fields.iter().enumerate() {
            if let Some(k) = k {
                self.slots[*k] = Some(Slot::Column(c));
            }
        }
        for (i, c) in chosen.iter().enumerate() {
            self.present[i] = c.is_some();
        }
        Ok(())
    }

    /// What column `name` is: `t` (`Some(None)`), a spelling and joint, or
    /// none of the layout's (`None`); an error where its name without the
    /// spaces around it could be two joints'.
    #[allow(clippy::type_complexity)]
    fn column_of(
        &self,
        name: &str,
        spellings: &[(usize, &str)],
        exact: &HashMap<&str, usize>,
        trimmed: &HashMap<&str, Vec<usize>>,
    ) -> std::result::Result<Option<Option<(usize, usize)>>, String> {
        if self.layout.time != Need::Ignored && name.trim() == "t" {
            return Ok(Some(None));
        }
        let joint_part = |name: &'_ str, prefix: &str| name.strip_prefix(prefix)?.strip_prefix('_').map(str::to_string);
        for (s, (_, prefix)) in spellings.iter().enumerate() {
            if let Some(j) = joint_part(name, prefix).and_then(|joint| exact.get(joint.as_str()).copied()) {
                return Ok(Some(Some((s, j))));
            }
        }
        for (s, (_, prefix)) in spellings.iter().enumerate() {
            let Some(joint) = joint_part(name.trim(), prefix) else { continue };
            match trimmed.get(joint.trim()).map(Vec::as_slice) {
                Some([j]) => return Ok(Some(Some((s, *j)))),
                Some(several) if several.len() > 1 => {
                    let names: Vec<String> = several.iter().map(|&j| quote(&self.joint_names[j])).collect();
                    return Err(format!(
                        "column {} could be joint {}: write the name exactly, spaces and all, in double quotes",
                        quote(name),
                        names.join(" or ")
                    ));
                }
                _ => {}
            }
        }
        Ok(None)
    }

    /// The header's columns, for a message.
    fn header_list(&self) -> String {
        let names: Vec<String> = (0..self.fields.len()).map(|k| quote(self.value(k))).collect();
        format!("columns {}", name_list(&names))
    }

    /// Columns by position: `t`, then each quantity of the layout for every joint, in order.
    fn positional(&mut self) -> Result<()> {
        let (dof, n) = (self.joint_names.len(), self.fields.len());
        let counts: Vec<usize> = (1..=self.layout.quantities.len()).map(|blocks| 1 + blocks * dof).collect();
        let Some(blocks) = counts.iter().position(|&c| c == n).map(|b| b + 1) else {
            let list: Vec<String> = counts.iter().map(usize::to_string).collect();
            let message = format!(
                "the CSV header has {n} columns, expected {} for a robot of {dof} joints: it names no q_<joint> \
                 column, so its columns are read by position (t, every joint's q, then qd, then qdd)",
                match list.split_last() {
                    Some((last, [])) => last.clone(),
                    Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
                    None => String::new(),
                }
            );
            return Err(self.record_fault(message));
        };
        self.slots = std::iter::once(Some(Slot::Time))
            .chain((0..blocks * dof).map(|k| Some(Slot::Value(k / dof, k % dof))))
            .collect();
        for (i, p) in self.present.iter_mut().enumerate() {
            *p = i < blocks;
        }
        Ok(())
    }

    /// Reads the next row into the values; false at the end of the input.
    ///
    /// # Errors
    /// A [`LoadError`] naming the file, line, column, joint and quantity of a
    /// cell that is not a finite number, or of a row of the wrong length.
    pub(crate) fn next_row(&mut self) -> Result<bool> {
        if !self.next_record(self.slots.len())? {
            return Ok(false);
        }
        if self.count != self.slots.len() {
            let message = format!(
                "this row has {} column{}, but the header has {}",
                self.count,
                plural(self.count),
                self.slots.len()
            );
            return Err(self.record_fault(message));
        }
        let dof = self.joint_names.len();
        for k in 0..self.slots.len() {
            let Some(slot) = self.slots[k] else { continue };
            let cell = self.value(k).trim();
            let x = match cell.parse::<f64>() {
                Ok(x) if x.is_finite() => x,
                _ => {
                    let cell = shorten(cell);
                    return Err(match slot {
                        Slot::Time => {
                            self.field_fault(k, format!("column t: `{cell}` is not a finite number")).with_quantity("t")
                        }
                        Slot::Value(i, j) => {
                            let (joint, prefix) = (self.joint_names[j].clone(), self.layout.quantities[i].prefix);
                            let message = format!(
                                "column {prefix}_{} (joint {}): `{cell}` is not a finite number",
                                shorten(&joint),
                                quote(&joint)
                            );
                            self.field_fault(k, message).with_joint(joint).with_quantity(prefix)
                        }
                        Slot::Column(c) => {
                            let name = self.columns.map_or("", |n| n.names[c]);
                            self.field_fault(k, format!("column {name}: `{cell}` is not a finite number"))
                                .with_quantity(name)
                        }
                    });
                }
            };
            match slot {
                Slot::Time => self.time = x,
                Slot::Column(c) => self.column_values[c] = x,
                Slot::Value(i, j) => self.values[i * dof + j] = x,
            }
        }
        Ok(true)
    }
}

/// The file at `path`, open to be read as a CSV (`what` names it in
/// messages: "states file"); refused when missing, a folder or unreadable.
pub(crate) fn open_csv(path: &Path, what: &str) -> Result<std::io::BufReader<std::fs::File>> {
    let refused = |reason: String| LoadError::new(ErrorKind::Io, reason).with_path(path);
    if path.is_dir() {
        return Err(refused(format!("is a directory, not a {what}")));
    }
    let file = std::fs::File::open(path).map_err(|e| {
        refused(match e.kind() {
            std::io::ErrorKind::NotFound => format!("cannot read the {what}: no such file"),
            std::io::ErrorKind::PermissionDenied => format!("cannot read the {what}: permission denied"),
            _ => format!("cannot read the {what}: {e}"),
        })
    })?;
    Ok(std::io::BufReader::with_capacity(1 << 16, file))
}

/// The most lines an error pads its quoted line with, so that a fault deep
/// in a long file keeps its line number without holding that many lines.
const QUOTED_LINE_MAX: usize = 1 << 20;

/// `error` located at byte range `span` of `text`, a record starting on
/// line `line` of the file: line and column set, and the line quoted where
/// that is cheap.
pub(crate) fn at_line(error: LoadError, line: usize, text: &str, span: Range<usize>) -> LoadError {
    if line == 0 {
        return error;
    }
    let start = floor_boundary(text, span.start);
    let before = &text[..start];
    // A record may run over several lines (a quoted field holding a line break).
    let lines_before = before.matches('\n').count();
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    let mut error = if line + lines_before <= QUOTED_LINE_MAX {
        // The error quotes its line from a text of `line` lines: the ones before are empty.
        let padding = line - 1;
        let source: Arc<str> = Arc::from(format!("{}{text}", "\n".repeat(padding)));
        error.with_span(span.start + padding..span.end + padding).with_source(&source)
    } else {
        error
    };
    error.line = Some(line + lines_before);
    error.column = Some(column);
    error
}

/// The largest char boundary of `text` at or before `i`.
fn floor_boundary(text: &str, i: usize) -> usize {
    let mut i = i.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: Layout = Layout {
        what: "test CSV",
        time: Need::Required,
        quantities: &[
            Quantity::required("q"),
            Quantity { prefix: "tau", also: Some("rnea"), need: Need::Required },
            Quantity::optional("qd"),
        ],
        positional: false,
        units: "s",
    };

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    /// Every row of `csv` as (t, q, tau, qd), or the first error.
    /// A row as the tests see it: t, q, τ and q̇ if given.
    type Row = (f64, Vec<f64>, Vec<f64>, Option<Vec<f64>>);

    fn rows(csv: &str, joints: &[&str], layout: Layout) -> Result<Vec<Row>> {
        let mut reader = JointCsv::new(csv.as_bytes(), Some(Path::new("x.csv")), &names(joints), layout)?;
        let mut out = Vec::new();
        while reader.next_row()? {
            let get = |i: usize| reader.values(i).map(<[f64]>::to_vec);
            out.push((reader.time(), get(0).unwrap_or_default(), get(1).unwrap_or_default(), get(2)));
        }
        Ok(out)
    }

    #[test]
    fn quoted_names_with_commas_quotes_and_spaces_find_their_joint() {
        let joints = ["a,b", "a\"b", " sp in "];
        let csv = "t,\"q_a,b\",\"q_a\"\"b\",q_ sp in ,rnea_ sp in ,\"rnea_a,b\",\"rnea_a\"\"b\"\n0.5,1,2,3,6,4,5\n";
        let got = rows(csv, &joints, ALL).expect("reads");
        assert_eq!(got, [(0.5, vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0], None)]);
        // The same names quoted, spaces and all.
        let csv =
            "\"t\",\"q_a,b\",\"q_a\"\"b\",\"q_ sp in \",\"tau_a,b\",\"tau_a\"\"b\",\"tau_ sp in \"\n1,1,2,3,4,5,6\n";
        assert_eq!(rows(csv, &joints, ALL).expect("reads")[0].2, [4.0, 5.0, 6.0]);
    }

    #[test]
    fn hand_written_spaces_around_names_and_numbers_are_dropped() {
        let csv = "t , q_j1,  tau_j1 ,qd_j1\n 0 , 1 ,2,  3\n1,1,1,1\n";
        let got = rows(csv, &["j1"], ALL).expect("reads");
        assert_eq!(got[0], (0.0, vec![1.0], vec![2.0], Some(vec![3.0])));
        // Where the spaces are all that tells two joints apart, the name must be exact.
        let e = rows("t,q_a,q_a ,tau_a,tau_a , q_a\n", &["a", "a "], ALL).expect_err("ambiguous");
        assert!(e.message.contains("could be joint \"a\" or \"a \""), "{e}");
        assert_eq!((e.line, e.column), (Some(1), Some(25)));
    }

    #[test]
    fn lines_may_end_in_lf_crlf_or_a_lone_cr() {
        for end in ["\n", "\r\n", "\r"] {
            let csv = ["t,q_j1,tau_j1", "# a comment", "0,1,2", "", "1,3,4"].join(end);
            let got = rows(&csv, &["j1"], ALL).unwrap_or_else(|e| panic!("{end:?}: {e}"));
            assert_eq!(got.len(), 2, "{end:?}");
            assert_eq!(got[1], (1.0, vec![3.0], vec![4.0], None), "{end:?}");
            let bad = ["t,q_j1,tau_j1", "0,1,2", "1,x,4"].join(end);
            let e = rows(&bad, &["j1"], ALL).expect_err("x");
            assert_eq!((e.line, e.column, e.joint.as_deref()), (Some(3), Some(3), Some("j1")), "{end:?}: {e}");
        }
    }

    #[test]
    fn a_quoted_field_may_span_lines_and_must_be_closed() {
        let csv = "t,note,q_j1,tau_j1\n0,\"two\nlines\",1,2\n1,x,3,4\n";
        let got = rows(csv, &["j1"], ALL).expect("reads");
        assert_eq!(got.len(), 2);
        let e = rows("t,note,q_j1,tau_j1\n0,\"two\nlines\",1,y\n", &["j1"], ALL).expect_err("y");
        assert_eq!((e.line, e.column), (Some(3), Some(10)), "{e}");
        let e = rows("t,q_j1,tau_j1\n0,\"1,2\n\n\n", &["j1"], ALL).expect_err("open");
        assert!(e.message.contains("quoted field opened on line 2 is not closed"), "{e}");
    }

    #[test]
    fn missing_partial_and_twice_given_columns_are_named() {
        let e = rows("t,q_a,q_b,tau_a\n", &["a", "b"], ALL).expect_err("no tau_b");
        assert_eq!((e.joint.as_deref(), e.quantity.as_deref()), (Some("b"), Some("tau")));
        assert!(e.message.contains("no column tau_b"), "{e}");
        let e = rows("t,q_a,q_b\n", &["a", "b"], ALL).expect_err("no torques");
        assert!(e.message.contains("no column tau_a (nor rnea_a)"), "{e}");
        let e = rows("t,q_a,q_b,tau_a,tau_b,qd_b\n", &["a", "b"], ALL).expect_err("partial qd");
        assert!(e.message.contains("qd_ columns but none for joint \"a\""), "{e}");
        let e = rows("q_a,tau_a\n", &["a"], ALL).expect_err("no t");
        assert!(e.message.contains("no column `t`"), "{e}");
        let e = rows("t,q_a,tau_a,q_a\n", &["a"], ALL).expect_err("twice");
        assert!(e.message.contains("given twice (columns 2 and 4)"), "{e}");
        // tau_ is read where it is given, rnea_ beside it is ignored.
        let got = rows("t,q_a,rnea_a,tau_a\n0,1,2,3\n", &["a"], ALL).expect("reads");
        assert_eq!(got[0].2, [3.0]);
    }

    #[test]
    fn rows_of_the_wrong_length_and_bad_numbers_are_located() {
        let e = rows("t,q_a,tau_a\n0,1\n", &["a"], ALL).expect_err("short");
        assert!(e.message.contains("this row has 2 columns, but the header has 3"), "{e}");
        let wide = format!("t,q_a,tau_a\n{}\n", vec!["1"; 100_000].join(","));
        let e = rows(&wide, &["a"], ALL).expect_err("wide");
        assert!(e.message.contains("has 100000 columns"), "{e}");
        let e = rows("t,q_a,tau_a\n0,1,2\nnan,1,2\n", &["a"], ALL).expect_err("nan");
        assert_eq!((e.line, e.column, e.quantity.as_deref()), (Some(3), Some(1), Some("t")), "{e}");
        assert!(rows("1,2,3\n", &["a"], ALL).expect_err("numbers").message.contains("no header"));
        assert!(rows("\n\n# only\n", &["a"], ALL).expect_err("empty").message.contains("is empty"));
    }

    #[test]
    fn line_length_is_bounded_but_a_comment_of_any_length_is_skipped() {
        let long = "1".repeat(MAX_CSV_LINE_BYTES as usize + 10);
        let e = rows(&format!("t,q_a,tau_a\n0,{long},1\n"), &["a"], ALL).expect_err("long");
        assert!(e.message.contains("line 2 is longer than"), "{e}");
        let got = rows(&format!("#{long}\nt,q_a,tau_a\n0,1,2\n"), &["a"], ALL).expect("comment skipped");
        assert_eq!(got.len(), 1);
    }

    #[test]
    fn a_header_of_other_names_reads_by_position_where_the_layout_allows() {
        let layout = Layout { positional: true, ..ALL };
        let got = rows("time,x,y\n0,1,2\n", &["a"], layout).expect("positional");
        assert_eq!(got[0], (0.0, vec![1.0], vec![2.0], None));
        let e = rows("time,x\n0,1\n", &["a", "b"], layout).expect_err("count");
        assert!(e.message.contains("has 2 columns, expected 3, 5 or 7"), "{e}");
        assert!(rows("time,x,y\n0,1,2\n", &["a"], ALL).is_err());
    }
}

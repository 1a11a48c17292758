//! Output formats: every command's report as aligned tables for people, JSON
//! or CSV for programs. Commands build a [`Report`]; [`emit`] is the one
//! place that chooses between the formats.

use std::io::Write;

use serde::Serialize;

use crate::failure::Failure;

/// How results are printed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum OutputFormat {
    /// Aligned columns, six decimals.
    #[default]
    Table,
    /// One JSON document, full precision.
    Json,
    /// Comma-separated values with a header row, full precision.
    Csv,
}

/// What a command found, in the three forms it can be printed in: the JSON
/// document is the report's `Serialize`, the text and the CSV table are built
/// by the report, each once, whatever the format asked for.
pub trait Report: Serialize {
    /// The report for people: lines and tables in order.
    fn text(&self) -> Text;

    /// The report for programs as one table; by default the table of [`Report::text`].
    fn csv(&self) -> Table {
        self.text().into_table()
    }

    /// What the user should know but that did not stop the command.
    fn warnings(&self) -> &[String];

    /// What the command left out, and why (not a warning: `check --strict` does not fail on it).
    fn notes(&self) -> &[String] {
        &[]
    }

    /// A check the report records as failed (exit 1, after the report is printed).
    fn verdict(&self) -> Result<(), Failure> {
        Ok(())
    }
}

/// Plots written beside their targets, to be put in place with a command's text.
pub struct Plots(pub Vec<crate::destination::Ready>);

/// What a command prints: the text for stdout (or the file of `-o`) and the
/// warnings and notes for stderr.
pub struct Output {
    pub stdout: String,
    pub warnings: Vec<String>,
    pub notes: Vec<String>,
    /// Whether the data was written already, as it was made (`torques --states`).
    pub streamed: bool,
    /// The plots of `--plot` and `--plot-envelope`, written, and put in place
    /// once this output is (boxed: an output travels in every command's
    /// error, kept small).
    pub plots: Option<Box<Plots>>,
}

impl Output {
    /// Output of `stdout`, with the warnings and notes to tell on stderr.
    pub fn new(stdout: String, warnings: Vec<String>, notes: Vec<String>) -> Self {
        Output { stdout, warnings, notes, streamed: false, plots: None }
    }

    /// Writes the warnings to `stderr` and the text to stdout, or to the
    /// file `to` (whole or not at all). False, after a line on `stderr`
    /// saying why, if the text could not be written (a full disk, a closed
    /// file); a closed pipe (`| head`) is the reader's choice, not a failure.
    /// The plot is put in place only once the text is written.
    pub fn print(self, stderr: &mut impl Write, to: Option<&std::path::Path>) -> bool {
        for w in &self.warnings {
            let _ = writeln!(stderr, "warning: {w}");
        }
        for n in &self.notes {
            let _ = writeln!(stderr, "note: {n}");
        }
        if self.streamed {
            return true;
        }
        match crate::destination::write_text(to, &self.stdout, self.plots.map_or_else(Vec::new, |p| p.0)) {
            Ok(()) => true,
            Err(failure) => {
                failure.print(stderr);
                false
            }
        }
    }
}

/// A report in `format`, or why there is none; a report whose check failed
/// comes with its output, to print before the failure.
pub fn emit<R: Report>(report: Result<R, Failure>, format: OutputFormat) -> Result<Output, (Failure, Option<Output>)> {
    let report = report.map_err(|f| (f, None))?;
    let stdout = match format {
        OutputFormat::Table => report.text().render(),
        OutputFormat::Json => json(&report),
        OutputFormat::Csv => report.csv().csv(),
    };
    let output = Output::new(stdout, report.warnings().to_vec(), report.notes().to_vec());
    match report.verdict() {
        Ok(()) => Ok(output),
        Err(f) => Err((f, Some(output))),
    }
}

/// A JSON document, pretty-printed, ending in a newline.
fn json(report: &impl Serialize) -> String {
    let mut s = serde_json::to_string_pretty(report).unwrap_or_else(|_| "null".into());
    s.push('\n');
    s
}

/// A number for a table: six decimals, no "-0.000000"; with an exponent
/// from 10¹⁵ on, where six decimals would be a line of digits.
pub fn fixed(x: f64) -> String {
    if x.abs() >= 1e15 {
        return format!("{x:.6e}");
    }
    let s = format!("{x:.6}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// A number for a message: scara-io's one rule, which Python's messages follow too.
pub use scara_io::short_number as short;

/// A number for CSV: the shortest text that reads back to the same f64.
pub fn exact(x: f64) -> String {
    format!("{x}")
}

/// A table cell: text as it is, or a number or list of numbers, [`fixed`]
/// in a table and [`exact`] in CSV.
pub enum Cell {
    Text(String),
    Number(f64),
    List(Vec<f64>),
}

impl From<&str> for Cell {
    fn from(s: &str) -> Self {
        Cell::Text(s.to_string())
    }
}

impl From<String> for Cell {
    fn from(s: String) -> Self {
        Cell::Text(s)
    }
}

impl From<f64> for Cell {
    fn from(x: f64) -> Self {
        Cell::Number(x)
    }
}

impl Cell {
    fn fixed(&self) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Number(x) => fixed(*x),
            Cell::List(v) => format!("[{}]", v.iter().map(|x| fixed(*x)).collect::<Vec<_>>().join(", ")),
        }
    }

    fn exact(&self) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Number(x) => exact(*x),
            Cell::List(v) => format!("[{}]", v.iter().map(|x| exact(*x)).collect::<Vec<_>>().join(", ")),
        }
    }
}

/// The space between two columns of a table.
pub const COLUMN_GAP: &str = "  ";

/// A table of rows under a header, columns padded to their widest cell;
/// the first column left-aligned, the others right-aligned.
#[derive(Default)]
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<Cell>>,
}

impl Table {
    /// A table with these column titles.
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Self {
        Table { header: header.into_iter().map(Into::into).collect(), rows: Vec::new() }
    }

    /// Adds a row.
    pub fn row(&mut self, cells: Vec<Cell>) {
        self.rows.push(cells);
    }

    /// The table as text, numbers to six decimals, ending in a newline.
    pub fn render(&self) -> String {
        let rows: Vec<Vec<String>> = self.rows.iter().map(|r| r.iter().map(Cell::fixed).collect()).collect();
        let columns = self.header.len();
        let mut widths = vec![0; columns];
        for row in std::iter::once(&self.header).chain(&rows) {
            for (w, cell) in widths.iter_mut().zip(row) {
                *w = (*w).max(cell.chars().count());
            }
        }
        let mut out = String::new();
        for row in std::iter::once(&self.header).chain(&rows) {
            let mut line = String::new();
            for (k, (cell, w)) in row.iter().zip(&widths).enumerate() {
                let pad = w - cell.chars().count();
                if k == 0 {
                    line.push_str(cell);
                    line.push_str(&" ".repeat(pad));
                } else {
                    line.push_str(COLUMN_GAP);
                    line.push_str(&" ".repeat(pad));
                    line.push_str(cell);
                }
            }
            out.push_str(line.trim_end());
            out.push('\n');
        }
        out
    }

    /// The table as CSV (the header, then the rows), numbers in full, ending in a newline.
    pub fn csv(&self) -> String {
        let rows = self.rows.iter().map(|row| row.iter().map(Cell::exact).collect::<Vec<_>>());
        csv_records(std::iter::once(self.header.clone()).chain(rows))
    }
}

/// Records as CSV lines, each ending in a newline, fields quoted as RFC 4180
/// has it where they hold a comma, a quote or a line break (a joint named
/// `a,b` is written `"a,b"`), so that scara's readers and others read them back.
pub fn csv_records<R: IntoIterator<Item = S>, S: AsRef<[u8]>>(records: impl IntoIterator<Item = R>) -> String {
    let mut writer = csv::WriterBuilder::new().flexible(true).from_writer(Vec::new());
    for record in records {
        // Writing to memory cannot fail, and records of any length are allowed.
        let _ = writer.write_record(record);
    }
    let bytes = writer.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

/// The text form of a report: lines and tables, in order.
#[derive(Default)]
pub struct Text {
    blocks: Vec<Block>,
}

enum Block {
    Line(String),
    Table(Table),
}

impl Text {
    /// Adds a line of text (without its newline).
    pub fn line(&mut self, line: impl Into<String>) {
        self.blocks.push(Block::Line(line.into()));
    }

    /// Adds a table.
    pub fn table(&mut self, table: Table) {
        self.blocks.push(Block::Table(table));
    }

    /// The text, ending in a newline.
    pub fn render(&self) -> String {
        let mut out = String::new();
        for block in &self.blocks {
            match block {
                Block::Line(line) => {
                    out.push_str(line);
                    out.push('\n');
                }
                Block::Table(table) => out.push_str(&table.render()),
            }
        }
        out
    }

    /// The first table, for a report whose CSV form is its one table.
    fn into_table(self) -> Table {
        self.blocks
            .into_iter()
            .find_map(|b| match b {
                Block::Table(t) => Some(t),
                Block::Line(_) => None,
            })
            .unwrap_or_default()
    }
}

/// A value of a streamed row ([`RowPrinter`]).
#[derive(Clone, Copy, Debug)]
pub enum Value {
    /// [`fixed`] in a table, [`exact`] in CSV and JSON.
    Number(f64),
    /// `true` or `false`.
    Flag(bool),
    /// A whole number.
    Count(usize),
}

/// How a stream of rows is written, a row at a time as it is computed, in
/// each format: CSV and the table under a header, JSON one array with an
/// element per row. Each row is written into a `String` the caller sends on.
pub struct RowPrinter {
    format: OutputFormat,
    header: Vec<String>,
    /// The width of each column of the table format: its title's, at least the narrowest given.
    widths: Vec<usize>,
}

impl RowPrinter {
    /// Rows under the column titles `header`, no table column narrower than `narrowest`.
    pub fn new(format: OutputFormat, header: Vec<String>, narrowest: usize) -> Self {
        let widths = header.iter().map(|h| h.chars().count().max(narrowest)).collect();
        RowPrinter { format, header, widths }
    }

    /// The header, or the opening of the JSON array.
    pub fn begin(&self, text: &mut String) {
        match self.format {
            OutputFormat::Csv => text.push_str(&csv_records([&self.header])),
            OutputFormat::Table => {
                let titles = self.header.iter().zip(&self.widths).map(|(h, w)| format!("{h:>w$}"));
                text.push_str(&titles.collect::<Vec<_>>().join(COLUMN_GAP));
                text.push('\n');
            }
            OutputFormat::Json => text.push('['),
        }
    }

    /// One row: a CSV row, a table row, or a JSON array of its values.
    pub fn row(&self, text: &mut String, values: impl IntoIterator<Item = Value>, first: bool) {
        use std::fmt::Write as _;
        if self.format == OutputFormat::Json {
            text.push_str(if first { "\n[" } else { ",\n[" });
        }
        for (i, (value, w)) in values.into_iter().zip(&self.widths).enumerate() {
            let gap = match (i, self.format) {
                (0, _) => "",
                (_, OutputFormat::Table) => COLUMN_GAP,
                _ => ",",
            };
            // Numbers as `exact` writes them (the shortest text that reads back), without a String per number.
            let _ = match (value, self.format) {
                (Value::Number(x), OutputFormat::Table) => write!(text, "{gap}{:>w$}", fixed(x)),
                (Value::Number(x), _) => write!(text, "{gap}{x}"),
                (Value::Flag(b), OutputFormat::Table) => write!(text, "{gap}{b:>w$}"),
                (Value::Flag(b), _) => write!(text, "{gap}{b}"),
                (Value::Count(n), OutputFormat::Table) => write!(text, "{gap}{n:>w$}"),
                (Value::Count(n), _) => write!(text, "{gap}{n}"),
            };
        }
        text.push_str(if self.format == OutputFormat::Json { "]" } else { "\n" });
    }

    /// One row as a JSON object, `item`'s `Serialize`, in the JSON format's array.
    pub fn object(&self, text: &mut String, item: &impl Serialize, first: bool) {
        text.push_str(if first { "\n" } else { ",\n" });
        text.push_str(&serde_json::to_string(item).unwrap_or_else(|_| "null".into()));
    }

    /// The end of the JSON array.
    pub fn end(&self, text: &mut String) {
        if self.format == OutputFormat::Json {
            text.push_str("\n]\n");
        }
    }
}

/// A matrix as rows, the shape its JSON takes.
pub fn rows(m: &scara_core::nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|k| m[(i, k)]).collect()).collect()
}

/// Values by name, in order, serialized as a JSON object.
pub struct Named<'a, T>(pub Vec<(&'a str, T)>);

impl<T: Serialize> Serialize for Named<'_, T> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, value) in &self.0 {
            map.serialize_entry(name, value)?;
        }
        map.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_fixed_in_tables_and_exact_in_csv() {
        let mut t = Table::new(["name", "x"]);
        t.row(vec!["a,b".into(), 0.1f64.into()]);
        t.row(vec!["c".into(), (-1e-9f64).into()]);
        assert_eq!(t.render(), "name         x\na,b   0.100000\nc     0.000000\n");
        assert_eq!(t.csv(), "name,x\n\"a,b\",0.1\nc,-0.000000001\n");
    }

    #[test]
    fn huge_numbers_in_tables_have_an_exponent() {
        assert_eq!(fixed(1e300), "1.000000e300");
        assert_eq!(fixed(-2.5e20), "-2.500000e20");
        assert_eq!(fixed(123456.0), "123456.000000");
    }

    #[test]
    fn named_values_keep_their_order() {
        let named = Named(vec![("z", 1), ("a", 2)]);
        assert_eq!(serde_json::to_string(&named).expect("json"), r#"{"z":1,"a":2}"#);
    }
}

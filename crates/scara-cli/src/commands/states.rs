//! `scara-cli torques --states FILE`: the joint torques of a batch of states,
//! read from a CSV ([`scara_io::StateReader`]) and written as they are
//! computed, a chunk at a time, so that a file of any length runs in bounded
//! memory. The torques are RNEA's, four states at a time in SIMD lanes
//! ([`scara_core::rnea_batch_into`]).

use std::io::{BufRead, Write};
use std::path::Path;

use scara_core::{rnea_batch_into, BatchWorkspace, Friction, Robot, State, Workspace};
use scara_io::{LoadedRobot, StateBatch, StateReader};
use scara_run::{on_fitting_capacity, OnRobot};

use crate::args::{Method, TorquesArgs};
use crate::destination::{reader_left, Destination};
use crate::failure::{core_failure, printable_path, Failure};
use crate::render::{csv_records, fixed, Output, OutputFormat, COLUMN_GAP};
use crate::robot_input::load_or_seed;

/// States read and computed at a time.
pub const CHUNK: usize = 4096;

/// The narrowest column of the table format: a torque to six decimals.
const TABLE_WIDTH: usize = 16;

pub fn run(args: &TorquesArgs, to: Option<&Path>, format: OutputFormat) -> Result<Output, Failure> {
    let loaded = load_or_seed(args.robot.as_deref())?;
    if let Some(method) = args.method.filter(|m| *m != Method::Rnea) {
        let name = clap::ValueEnum::to_possible_value(&method).map_or(String::new(), |v| v.get_name().to_string());
        return Err(Failure::Usage(format!(
            "--states computes the torques by RNEA (four states at a time); --method {name} does not apply"
        )));
    }
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let path = args.states.as_deref().unwrap_or(Path::new("-"));
    let job = Job { loaded: &loaded, friction, format, to };
    if path == Path::new("-") {
        job.read(StateReader::new(std::io::stdin().lock(), "<stdin>", &loaded)?)?;
    } else {
        job.read(StateReader::open(path, &loaded)?)?;
    }
    Ok(Output { streamed: true, ..Output::new(String::new(), loaded.warnings.clone(), Vec::new()) })
}

/// A job with the states it reads, to run at the robot's capacity.
struct Streamed<'a, R> {
    job: &'a Job<'a>,
    reader: StateReader<R>,
}

impl<R: BufRead> OnRobot for Streamed<'_, R> {
    type Output = Result<(), Failure>;
    fn run<const N: usize>(self, robot: &Robot<N>) -> Self::Output {
        self.job.stream(robot, self.reader)
    }
}

/// A run of `--states`: the robot, and how its torques are written.
struct Job<'a> {
    loaded: &'a LoadedRobot,
    friction: Friction,
    format: OutputFormat,
    to: Option<&'a Path>,
}

impl Job<'_> {
    /// Computes the states of `reader` in a model of a capacity fit for the robot.
    fn read<R: BufRead>(&self, reader: StateReader<R>) -> Result<(), Failure> {
        on_fitting_capacity(&self.loaded.robot, Streamed { job: self, reader }).map_err(core_failure(self.loaded))?
    }

    /// Reads, computes and writes a chunk at a time; the destination is
    /// completed only once every state is.
    fn stream<const N: usize, R: BufRead>(&self, robot: &Robot<N>, mut reader: StateReader<R>) -> Result<(), Failure> {
        let mut out = Destination::open(self.to)?;
        let (mut ws, mut lanes) = (Workspace::<N>::new(), BatchWorkspace::<N>::new());
        let (mut batch, mut tau, mut text) = (StateBatch::default(), Vec::new(), String::new());
        let printer = Printer::new(self.format, &self.loaded.joint_names);
        printer.begin(&mut text);
        let mut first = true;
        while reader.read_chunk(CHUNK, &mut batch)? > 0 {
            tau.resize(batch.q.len(), 0.0);
            rnea_batch_into(
                robot,
                &mut ws,
                &mut lanes,
                &State::new(&batch.q, &batch.qd),
                &batch.qdd,
                self.friction,
                &mut tau,
            )
            .map_err(core_failure(self.loaded))?;
            self.check_finite(&tau, &batch, reader.path())?;
            for row in tau.chunks_exact(robot.dof().max(1)) {
                printer.row(&mut text, row, first);
                first = false;
            }
            if !self.write(&mut out, &mut text)? {
                return Ok(());
            }
        }
        printer.end(&mut text);
        if !self.write(&mut out, &mut text)? {
            return Ok(());
        }
        out.commit()
    }

    /// Writes `text` and clears it; false if the reader of stdout went away.
    fn write(&self, out: &mut Destination, text: &mut String) -> Result<bool, Failure> {
        let written = out.write_all(text.as_bytes());
        text.clear();
        match written {
            Ok(()) => Ok(true),
            Err(e) if self.to.is_none() && reader_left(&e) => Ok(false),
            Err(e) => Err(out.failure(&e)),
        }
    }

    /// Refuses a torque that overflowed, naming the line of its state and the joint.
    fn check_finite(&self, tau: &[f64], batch: &StateBatch, path: &Path) -> Result<(), Failure> {
        let dof = self.loaded.robot.dof().max(1);
        let Some(at) = tau.iter().position(|t| !t.is_finite()) else { return Ok(()) };
        let joint = scara_io::escape_controls(&self.loaded.joint_names[at % dof]).into_owned();
        Err(Failure::Usage(format!(
            "{}:{}: the torque of joint \"{joint}\" is not finite: the state's numbers are too large",
            printable_path(path),
            batch.lines[at / dof]
        )))
    }
}

/// How rows of torques are written in each format.
struct Printer {
    format: OutputFormat,
    /// The `tau_<joint>` column titles.
    header: Vec<String>,
    /// The width of each column of the table format: its title's, at least [`TABLE_WIDTH`].
    widths: Vec<usize>,
}

impl Printer {
    fn new(format: OutputFormat, names: &[String]) -> Self {
        let header: Vec<String> = names.iter().map(|n| format!("tau_{n}")).collect();
        let widths = header.iter().map(|h| h.chars().count().max(TABLE_WIDTH)).collect();
        Printer { format, header, widths }
    }

    /// The header: `tau_<joint>` columns, or the opening of a JSON array.
    fn begin(&self, text: &mut String) {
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

    /// One state's torques: a CSV row, a table row, or a JSON array of dof numbers.
    fn row(&self, text: &mut String, tau: &[f64], first: bool) {
        use std::fmt::Write as _;
        match self.format {
            OutputFormat::Csv => {
                for (i, t) in tau.iter().enumerate() {
                    // `t` as render::exact writes it (the shortest text that reads back), without a String per number.
                    let _ = write!(text, "{}{t}", if i == 0 { "" } else { "," });
                }
                text.push('\n');
            }
            OutputFormat::Table => {
                for (i, (t, w)) in tau.iter().zip(&self.widths).enumerate() {
                    let _ = write!(text, "{}{:>w$}", if i == 0 { "" } else { COLUMN_GAP }, fixed(*t));
                }
                text.push('\n');
            }
            OutputFormat::Json => {
                text.push_str(if first { "\n[" } else { ",\n[" });
                for (i, t) in tau.iter().enumerate() {
                    let _ = write!(text, "{}{t}", if i == 0 { "" } else { "," });
                }
                text.push(']');
            }
        }
    }

    /// The end of a JSON array.
    fn end(&self, text: &mut String) {
        if self.format == OutputFormat::Json {
            text.push_str("\n]\n");
        }
    }
}

//! `scara-cli torques --states FILE`: the joint torques of a batch of states,
//! read from a CSV ([`scara_io::StateReader`]) and written as they are
//! computed, a chunk at a time, so that a file of any length runs in bounded
//! memory. The torques are RNEA's, four states at a time in SIMD lanes
//! ([`scara_core::rnea_batch_into`]).

use std::io::BufRead;
use std::path::Path;

use scara_core::{rnea_batch_into, BatchWorkspace, Friction, Robot, State, Workspace};
use scara_io::{LoadedRobot, StateBatch, StateReader};
use scara_run::{on_fitting_capacity, OnRobot};

use crate::args::{Method, TorquesArgs};
use crate::destination::{write_streamed, Destination};
use crate::failure::{core_failure, printable_path, Failure};
use crate::render::{Output, OutputFormat, RowPrinter, Value};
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
        let header = self.loaded.joint_names.iter().map(|n| format!("tau_{n}")).collect();
        let printer = RowPrinter::new(self.format, header, TABLE_WIDTH);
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
                printer.row(&mut text, row.iter().map(|t| Value::Number(*t)), first);
                first = false;
            }
            if !write_streamed(&mut out, &mut text, false)? {
                return Ok(());
            }
        }
        printer.end(&mut text);
        if !write_streamed(&mut out, &mut text, false)? {
            return Ok(());
        }
        out.commit()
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

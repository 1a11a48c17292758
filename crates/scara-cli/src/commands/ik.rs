//! `scara-cli ik`: joint positions at which a frame reaches a pose, by the
//! core's numerical solver ([`scara_core::inverse_kinematics_into`]) or,
//! with `--all`, every analytic solution ([`scara_core::analytic_ik_into`]);
//! and with `--poses` a CSV of poses ([`scara_io::PoseReader`]), each row
//! written as it is solved.
//!
//! A pose without a solution is no error: its row says `success` false
//! with the nearest q found, and the command exits 1 once every row is
//! written. Whether a q is a solution is the core's one rule (the
//! tolerances met, q within the limits): an analytic solution is reported
//! through it too, as a solve of no steps from that q.

use std::io::BufRead;
use std::path::Path;
use std::time::{Duration, Instant};

use serde::Serialize;

use scara_core::nalgebra::{Isometry3, Translation3};
use scara_core::{
    analytic_ik_into, inverse_kinematics_into, Frame, IkOptions, IkReport, Robot, Workspace, MAX_ANALYTIC_SOLUTIONS,
};
use scara_io::{escape_controls, LoadedRobot, PoseReader};
use scara_run::{on_fitting_capacity, OnRobot};

use crate::args::IkArgs;
use crate::commands::kinematics::named_frame;
use crate::destination::{write_streamed, Destination};
use crate::failure::{core_failure, printable_path, Failure};
use crate::joints::{kinds, position_unit};
use crate::render::{emit, short, Cell, Output, OutputFormat, Report, RowPrinter, Table, Text, Value};
use crate::robot_input::{load_or_seed, numbers, parse_list};

/// The narrowest column of a streamed table: a joint position to six decimals.
const TABLE_WIDTH: usize = 12;

/// What every pose of a run is solved with.
struct Setup {
    frame: Frame,
    options: IkOptions,
    /// The budget of one pose's solve.
    timeout: Option<Duration>,
    /// The seed of a solve (of the first on a path), and the reference of `--all`.
    seed: Vec<f64>,
}

impl Setup {
    fn new(loaded: &LoadedRobot, args: &IkArgs) -> Result<Self, Failure> {
        let mut options = if args.position_only { IkOptions::position_only() } else { IkOptions::default() };
        options.position_tolerance = args.position_tolerance;
        options.rotation_tolerance = args.rotation_tolerance;
        options.iterations = args.max_iterations;
        options.restarts = args.restarts;
        options.random_seed = args.random_seed;
        // Each tolerance by the core's rule, its flag named.
        for (flag, value) in
            [("position-tolerance", args.position_tolerance), ("rotation-tolerance", args.rotation_tolerance)]
        {
            let alone = IkOptions { position_tolerance: value, rotation_tolerance: value, ..options };
            alone.check().map_err(|e| Failure::Usage(format!("--{flag} {}: {}", short(value), loaded.describe(&e))))?;
        }
        let timeout = match args.timeout {
            None => None,
            // A budget too long for a clock is no budget.
            Some(t) if t > 0.0 => Duration::try_from_secs_f64(t).ok(),
            Some(t) => return Err(Failure::Usage(format!("--timeout {}: expected a number of seconds > 0", short(t)))),
        };
        let frame = named_frame(loaded, &args.frame)?;
        let seed = match &args.q0 {
            Some(text) => parse_list("q0", text, loaded, args.deg)?,
            None => loaded.robot.joints().iter().map(|j| j.limits.middle()).collect(),
        };
        Ok(Setup { frame, options, timeout, seed })
    }

    /// Solves `target` from `seed` into `q`.
    fn solve<const N: usize>(
        &self,
        robot: &Robot<N>,
        ws: &mut Workspace<N>,
        target: &Isometry3<f64>,
        seed: &[f64],
        q: &mut [f64],
    ) -> scara_core::Result<IkReport> {
        let deadline = self.timeout.and_then(|t| Instant::now().checked_add(t));
        let stop = || deadline.is_some_and(|d| Instant::now() >= d);
        inverse_kinematics_into(robot, ws, self.frame, target, seed, &self.options, stop, q)
    }
}

/// One joint solution and how well it reaches the pose.
#[derive(Serialize)]
struct Solution {
    /// Joint positions, rad or m.
    q: Vec<f64>,
    success: bool,
    /// m.
    position_error: f64,
    /// rad.
    rotation_error: f64,
    iterations: usize,
    restarts: usize,
}

impl Solution {
    fn new(q: &[f64], r: &IkReport) -> Self {
        Solution {
            q: q.to_vec(),
            success: r.success,
            position_error: r.position_error,
            rotation_error: r.rotation_error,
            iterations: r.iterations,
            restarts: r.restarts,
        }
    }

    /// The row's values after the joints', in the order of [`REPORTED`].
    fn values(&self) -> impl Iterator<Item = Value> + '_ {
        self.q.iter().map(|x| Value::Number(*x)).chain([
            Value::Flag(self.success),
            Value::Number(self.position_error),
            Value::Number(self.rotation_error),
            Value::Count(self.iterations),
            Value::Count(self.restarts),
        ])
    }

    /// Refuses a solution whose numbers overflowed, naming where it came
    /// from (`at`): a target so far out that its distance has no f64, or a
    /// robot of lengths near f64's range.
    fn check_finite(&self, at: impl Fn() -> String) -> Result<(), Failure> {
        let why = if !self.q.iter().all(|x| x.is_finite()) {
            "the solution is not a finite number: the robot's lengths are too large"
        } else if !(self.position_error.is_finite() && self.rotation_error.is_finite()) {
            "the distance to the target is too large to be a number: the target is out of every reach"
        } else {
            return Ok(());
        };
        Err(Failure::Usage(format!("{}: {why}", at())))
    }
}

/// The columns after the joints' `q_<joint>`.
const REPORTED: [&str; 5] = ["success", "position_error", "rotation_error", "iterations", "restarts"];

/// The column titles of solutions: `q_<joint>`, then [`REPORTED`].
fn header(loaded: &LoadedRobot) -> Vec<String> {
    loaded.joint_names.iter().map(|n| format!("q_{n}")).chain(REPORTED.map(String::from)).collect()
}

/// The target of one pose, as the report shows it.
#[derive(Serialize)]
struct Target {
    /// m.
    xyz: [f64; 3],
    /// URDF roll-pitch-yaw, rad; none when the position alone counts.
    rpy: Option<[f64; 3]>,
}

/// The solutions of one pose.
#[derive(Serialize)]
pub struct IkOutcome {
    robot: String,
    frame: String,
    joints: Vec<String>,
    units: Vec<&'static str>,
    target: Target,
    /// "numerical", or "analytic" with --all.
    method: &'static str,
    /// The numerical solve's q (a solution or the nearest found), or every analytic solution.
    solutions: Vec<Solution>,
    #[serde(skip)]
    header: Vec<String>,
    #[serde(skip)]
    tolerances: [f64; 2],
    warnings: Vec<String>,
}

impl IkOutcome {
    /// The solutions as a table, each row numbered first if `numbered`.
    fn table(&self, numbered: bool) -> Table {
        let mut titles = if numbered { vec!["solution".to_string()] } else { Vec::new() };
        titles.extend(self.header.iter().cloned());
        let mut table = Table::new(titles);
        for (k, s) in self.solutions.iter().enumerate() {
            let mut row: Vec<Cell> = if numbered { vec![(k + 1).to_string().into()] } else { Vec::new() };
            row.extend(s.values().map(|v| match v {
                Value::Number(x) => Cell::Number(x),
                Value::Flag(b) => Cell::Text(b.to_string()),
                Value::Count(n) => Cell::Text(n.to_string()),
            }));
            table.row(row);
        }
        table
    }
}

impl Report for IkOutcome {
    fn text(&self) -> Text {
        let mut text = Text::default();
        let units: Vec<String> = self.joints.iter().zip(&self.units).map(|(j, u)| format!("{j} {u}")).collect();
        text.line(format!(
            "robot: {} — inverse kinematics of frame \"{}\" ({}), {}",
            self.robot,
            escape_controls(&self.frame),
            self.method,
            units.join(", ")
        ));
        let [x, y, z] = self.target.xyz.map(short);
        text.line(match self.target.rpy {
            Some(rpy) => {
                let [r, p, yaw] = rpy.map(short);
                format!("target: xyz {x}, {y}, {z} m; rpy {r}, {p}, {yaw} rad")
            }
            None => format!("target: xyz {x}, {y}, {z} m, any orientation"),
        });
        text.table(self.table(true));
        if self.solutions.is_empty() {
            text.line("no solution".to_string());
        }
        text
    }

    fn csv(&self) -> Table {
        self.table(false)
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn verdict(&self) -> Result<(), Failure> {
        if self.solutions.iter().any(|s| s.success) {
            return Ok(());
        }
        let [position, rotation] = self.tolerances.map(short);
        Err(Failure::CheckFailed(match (self.method, self.solutions.first()) {
            ("analytic", None) => "no analytic solution: the pose is out of reach within the joint limits".into(),
            ("analytic", Some(_)) => {
                format!("no analytic solution meets the tolerances ({position} m, {rotation} rad)")
            }
            (_, Some(s)) => format!(
                "no solution: the nearest q found is {} m and {} rad from the pose (tolerances {position} m, \
                 {rotation} rad), after {} restarts",
                short(s.position_error),
                short(s.rotation_error),
                s.restarts
            ),
            (_, None) => "no solution".into(),
        }))
    }
}

/// The target of `--xyz` with `--rpy` or `--quat`.
fn target(args: &IkArgs) -> Result<(Isometry3<f64>, Target), Failure> {
    let xyz: [f64; 3] = numbers("xyz", args.xyz.as_deref().unwrap_or_default(), "X,Y,Z in m")?;
    let mut given = None;
    let pose = match (&args.rpy, &args.quat) {
        (Some(text), _) => {
            let mut rpy: [f64; 3] = numbers("rpy", text, "R,P,Y, URDF's roll, pitch, yaw")?;
            if args.deg {
                rpy = rpy.map(f64::to_radians);
            }
            given = Some(rpy);
            scara_io::from_xyz_rpy(xyz, rpy)
        }
        (None, Some(text)) => {
            let wxyz: [f64; 4] = numbers("quat", text, "W,X,Y,Z, a unit quaternion, w first")?;
            let rotation = scara_io::quaternion(wxyz)
                .map_err(|why| Failure::Usage(format!("--quat {}: {why}", escape_controls(text))))?;
            Isometry3::from_parts(Translation3::from(xyz), rotation)
        }
        (None, None) if args.position_only => Isometry3::translation(xyz[0], xyz[1], xyz[2]),
        (None, None) => {
            return Err(Failure::Usage(
                "ik: give the orientation with --rpy R,P,Y or --quat W,X,Y,Z, or --position-only to reach the \
                 position in any orientation"
                    .into(),
            ))
        }
    };
    // The angles as given, else those of the quaternion.
    let rpy = given
        .or_else(|| (!args.position_only).then(|| scara_io::rpy(&pose.rotation.to_rotation_matrix().into_inner())));
    Ok((pose, Target { xyz, rpy }))
}

pub fn run(args: &IkArgs, to: Option<&Path>, format: OutputFormat) -> Result<Output, (Failure, Option<Output>)> {
    let loaded = load_or_seed(args.robot.as_deref()).map_err(|f| (f, None))?;
    let setup = Setup::new(&loaded, args).map_err(|f| (f, None))?;
    let Some(path) = &args.poses else { return emit(one(&loaded, &setup, args), format) };
    let stream = Stream { loaded: &loaded, setup: &setup, format, to, path: args.path };
    let (count, failed) = if path == Path::new("-") {
        let reader =
            PoseReader::new(std::io::stdin().lock(), "<stdin>", args.position_only).map_err(|e| (e.into(), None))?;
        stream.read(reader)
    } else {
        let reader = PoseReader::open(path, args.position_only).map_err(|e| (e.into(), None))?;
        stream.read(reader)
    }
    .map_err(|f| (f, None))?;
    let output = Output { streamed: true, ..Output::new(String::new(), loaded.warnings.clone(), Vec::new()) };
    if failed == 0 {
        return Ok(output);
    }
    let message =
        format!("{failed} of {count} poses not solved: their rows say success false, with the nearest q found");
    Err((Failure::CheckFailed(message), Some(output)))
}

/// The solutions of the one pose of `--xyz`.
fn one(loaded: &LoadedRobot, setup: &Setup, args: &IkArgs) -> Result<IkOutcome, Failure> {
    let (pose, target) = target(args)?;
    if args.all && args.position_only && loaded.robot.dof() > 3 {
        return Err(Failure::Usage(format!(
            "--all --position-only: a position alone has infinitely many solutions for an arm of {} joints; give \
             the orientation with --rpy or --quat",
            loaded.robot.dof()
        )));
    }
    let job = One { setup, target: &pose, all: args.all };
    let solutions =
        on_fitting_capacity(&loaded.robot, job).map_err(core_failure(loaded))?.map_err(core_failure(loaded))?;
    for s in &solutions {
        s.check_finite(|| "--xyz".to_string())?;
    }
    let kinds = kinds(loaded);
    Ok(IkOutcome {
        robot: loaded.name.clone(),
        frame: args.frame.clone(),
        joints: loaded.joint_names.clone(),
        units: kinds.iter().map(|k| position_unit(*k)).collect(),
        target,
        method: if args.all { "analytic" } else { "numerical" },
        solutions,
        header: header(loaded),
        tolerances: [setup.options.position_tolerance, setup.options.rotation_tolerance],
        warnings: loaded.warnings.clone(),
    })
}

/// The solve of one pose, at the robot's capacity.
struct One<'a> {
    setup: &'a Setup,
    target: &'a Isometry3<f64>,
    all: bool,
}

impl OnRobot for One<'_> {
    type Output = scara_core::Result<Vec<Solution>>;
    fn run<const N: usize>(self, robot: &Robot<N>) -> Self::Output {
        let (n, setup) = (robot.dof(), self.setup);
        let mut ws = Box::new(Workspace::<N>::new());
        let mut q = vec![0.0; n];
        if !self.all {
            let report = setup.solve(robot, &mut ws, self.target, &setup.seed, &mut q)?;
            return Ok(vec![Solution::new(&q, &report)]);
        }
        let mut found = [[0.0; N]; MAX_ANALYTIC_SOLUTIONS];
        let count = analytic_ik_into(robot, &mut ws, setup.frame, self.target, &setup.seed, &mut found)?;
        // Each solution as a solve of no steps from it: its errors and success by the one rule.
        let measure = IkOptions { iterations: 0, restarts: 0, ..setup.options };
        let mut solutions = Vec::with_capacity(count);
        for candidate in &found[..count] {
            let report = inverse_kinematics_into(
                robot,
                &mut ws,
                setup.frame,
                self.target,
                &candidate[..n],
                &measure,
                || false,
                &mut q,
            )?;
            solutions.push(Solution::new(&q, &report));
        }
        Ok(solutions)
    }
}

/// A run of `--poses`: how each pose is solved and its row written.
struct Stream<'a> {
    loaded: &'a LoadedRobot,
    setup: &'a Setup,
    format: OutputFormat,
    to: Option<&'a Path>,
    /// Each pose seeded with the previous one's q.
    path: bool,
}

/// A stream with the poses it reads, to run at the robot's capacity.
struct Streamed<'a, R> {
    stream: &'a Stream<'a>,
    reader: PoseReader<R>,
}

impl<R: BufRead> OnRobot for Streamed<'_, R> {
    type Output = Result<(usize, usize), Failure>;
    fn run<const N: usize>(self, robot: &Robot<N>) -> Self::Output {
        self.stream.solve_all(robot, self.reader)
    }
}

impl Stream<'_> {
    /// Solves every pose of `reader`: how many there were, and how many found no solution.
    fn read<R: BufRead>(&self, reader: PoseReader<R>) -> Result<(usize, usize), Failure> {
        on_fitting_capacity(&self.loaded.robot, Streamed { stream: self, reader }).map_err(core_failure(self.loaded))?
    }

    /// Reads, solves and writes a pose at a time; the destination is
    /// completed only once every pose is.
    fn solve_all<const N: usize, R: BufRead>(
        &self,
        robot: &Robot<N>,
        mut reader: PoseReader<R>,
    ) -> Result<(usize, usize), Failure> {
        let mut out = Destination::open(self.to)?;
        let printer = RowPrinter::new(self.format, header(self.loaded), TABLE_WIDTH);
        let mut ws = Box::new(Workspace::<N>::new());
        let (mut seed, mut q) = (self.setup.seed.clone(), vec![0.0; robot.dof()]);
        let (mut count, mut failed) = (0, 0);
        let mut text = String::new();
        printer.begin(&mut text);
        while let Some(target) = reader.next_pose()? {
            let at = || format!("{}:{}", printable_path(reader.path()), target.line);
            let report = self
                .setup
                .solve(robot, &mut ws, &target.pose, &seed, &mut q)
                .map_err(|e| Failure::Usage(format!("{}: {}", at(), self.loaded.describe(&e))))?;
            let solution = Solution::new(&q, &report);
            solution.check_finite(at)?;
            match self.format {
                OutputFormat::Json => printer.object(&mut text, &solution, count == 0),
                _ => printer.row(&mut text, solution.values(), count == 0),
            }
            count += 1;
            failed += usize::from(!report.success);
            if self.path {
                seed.copy_from_slice(&q);
            }
            // Flushed row by row: a reader sees each as it is solved (a pose
            // from standard input may be the last for a while), an
            // interruption keeps it, and the write costs little beside the solve.
            if !write_streamed(&mut out, &mut text, true)? {
                return Ok((count, failed));
            }
        }
        printer.end(&mut text);
        if !write_streamed(&mut out, &mut text, false)? {
            return Ok((count, failed));
        }
        out.commit()?;
        Ok((count, failed))
    }
}

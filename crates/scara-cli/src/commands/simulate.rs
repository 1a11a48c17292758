//! `scara-cli simulate`: a prescribed motion and the torques that drive it
//! (the seed's multibody simulation), or with `--forward` the motion that
//! torques cause, integrated in time.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Serialize, Serializer};

use scara_core::motion::Motion;
use scara_core::simulate::{forward_by, ForwardDynamics, ForwardStats, Integrator, TimeGrid, TorqueInput};
use scara_core::{Friction, JointType, Quantity, Robot, State, Workspace};
use scara_io::{JointState, LoadedMotion, LoadedRobot, MotionSpec};
use scara_run::builtin::SEED_DURATION;
use scara_run::{on_fitting_capacity, prescribed_carrying, OnRobot, RunSummary, SizedJoint, TorqueSpec};

use crate::args::{ForwardDynamicsName, IntegratorName, RunMethods, SimulateArgs};
use crate::commands::sizing::SizingReport;
use crate::cost::{lagrange_affordable, lagrange_left_out};
use crate::destination::Ready;
use crate::failure::{core_failure, Failure};
use crate::joints::{effort_unit, effort_units, kinds, max_difference, position_unit, type_names};
use crate::plot::{plot, plot_envelopes, plot_format, EnvelopeJoint, EnvelopeRequest, PlotRequest};
use crate::render::{short, Cell, Named, Report, Table, Text};
use crate::robot_input::{load_or_seed, parse_list, state, vector};

/// Runs with this many samples or more show a progress bar (on stderr, when it is a terminal).
const PROGRESS_FROM: usize = 5000;

/// The most memory a run may hold, bytes: its samples and their printed
/// output are held until the run ends (a plot needs them all), so a run is
/// refused before it starts if its estimate is larger.
pub const MEMORY_LIMIT: f64 = 2.0 * (1u64 << 30) as f64;

/// The memory a number of a run takes, held and printed, bytes (an upper
/// estimate: 8 held, the rest for its text in a table, CSV or JSON).
const BYTES_PER_NUMBER: f64 = 110.0;

/// The memory a run of `samples` samples of `blocks` blocks of `dof` values takes, bytes.
fn memory_estimate(samples: usize, blocks: usize, dof: usize) -> f64 {
    samples as f64 * (1.0 + (blocks * dof) as f64) * BYTES_PER_NUMBER
}

/// Refuses a run whose samples would not fit in [`MEMORY_LIMIT`].
fn check_memory(args: &SimulateArgs, grid: &TimeGrid, blocks: usize, dof: usize) -> Result<(), Failure> {
    let bytes = memory_estimate(grid.samples(), blocks, dof);
    if bytes <= MEMORY_LIMIT {
        return Ok(());
    }
    Err(Failure::Usage(format!(
        "--duration {} s at --dt {} s makes {} samples of {} numbers, about {:.1} GB held in memory, more than the \
         {:.0} GiB a run may hold: lengthen --dt or shorten --duration",
        short(grid.time(grid.steps)),
        short(args.dt),
        grid.samples(),
        1 + blocks * dof,
        bytes / 1e9,
        MEMORY_LIMIT / (1u64 << 30) as f64
    )))
}

/// Samples of a run: times, and blocks of one row of dof values per time.
struct Record {
    dof: usize,
    t: Vec<f64>,
    blocks: Vec<(&'static str, Vec<f64>)>,
}

impl Record {
    /// Room for all `samples` samples, reserved before the run (its size was
    /// estimated by [`check_memory`]); an allocation that fails is an error, not an abort.
    fn new(names: &[&'static str], samples: usize, dof: usize) -> Result<Self, Failure> {
        let mut record = Record { dof, t: Vec::new(), blocks: names.iter().map(|n| (*n, Vec::new())).collect() };
        let refused = |_| Failure::Usage(format!("cannot allocate the memory for {samples} samples: shorten the run"));
        record.t.try_reserve_exact(samples).map_err(refused)?;
        for (_, block) in &mut record.blocks {
            block.try_reserve_exact(samples.saturating_mul(dof)).map_err(refused)?;
        }
        Ok(record)
    }

    fn block(&self, name: &str) -> &[f64] {
        self.blocks.iter().find(|(n, _)| *n == name).map_or(&[], |(_, v)| v.as_slice())
    }

    /// The values of sample `k` in `block`.
    fn row<'b>(&self, block: &'b [f64], k: usize) -> &'b [f64] {
        block.get(k * self.dof..(k + 1) * self.dof).unwrap_or(&[])
    }

    /// Whether the torques were applied (a forward run) rather than computed.
    fn is_forward(&self) -> bool {
        self.blocks.iter().any(|(n, _)| *n == "tau")
    }

    /// The torques a plot and the table show: the applied ones, else RNEA's.
    fn torque_block(&self) -> &'static str {
        if self.is_forward() {
            "tau"
        } else {
            "rnea"
        }
    }

    /// The inverse-dynamics methods of a prescribed run.
    fn methods(&self) -> Vec<&'static str> {
        self.blocks.iter().map(|(name, _)| *name).filter(|b| !STATE_BLOCKS.contains(b) && *b != "tau").collect()
    }
}

/// The blocks of the joint state.
const STATE_BLOCKS: [&str; 3] = ["q", "qd", "qdd"];

/// The samples as JSON: one object per time, with t, q, qd, qdd, and the
/// applied `tau` of a forward run or the `torques` of every method.
impl Serialize for Record {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut seq = serializer.serialize_seq(Some(self.t.len()))?;
        for k in 0..self.t.len() {
            seq.serialize_element(&Sample { record: self, k })?;
        }
        seq.end()
    }
}

struct Sample<'r> {
    record: &'r Record,
    k: usize,
}

impl Serialize for Sample<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (r, k) = (self.record, self.k);
        let mut map = serializer.serialize_map(None)?;
        map.serialize_entry("t", &r.t[k])?;
        for b in STATE_BLOCKS {
            map.serialize_entry(b, r.row(r.block(b), k))?;
        }
        if r.is_forward() {
            map.serialize_entry("tau", r.row(r.block("tau"), k))?;
        } else {
            let torques: Vec<(&str, &[f64])> = r.methods().into_iter().map(|m| (m, r.row(r.block(m), k))).collect();
            map.serialize_entry("torques", &Named(torques))?;
        }
        map.end()
    }
}

fn progress(samples: usize) -> ProgressBar {
    // For someone watching stderr; stdout is usually redirected to a file then.
    if samples < PROGRESS_FROM || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(samples as u64), ProgressDrawTarget::stderr_with_hz(10));
    if let Ok(style) = ProgressStyle::with_template("{spinner} simulating [{bar:40}] {pos}/{len} samples, {eta} left") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Where the motion comes from: `--motion`, the file's `[motion]`, or a
/// constant acceleration from the state (given flags, else `[state]`).
fn choose_motion(
    loaded: &LoadedRobot,
    args: &SimulateArgs,
    warnings: &mut Vec<String>,
) -> Result<(LoadedMotion, String), Failure> {
    let flags = args.state.q.is_some() || args.state.qd.is_some() || args.state.qdd.is_some();
    if let Some(path) = &args.motion {
        if flags && !args.forward {
            return Err(Failure::Usage(
                "--motion and --q/--qd/--qdd both give the motion: use one (with --forward, --q/--qd are the \
                 initial state)"
                    .into(),
            ));
        }
        let motion = scara_io::load_motion(path, loaded)?;
        crate::robot_input::not_an_output(Some(&motion))?;
        return Ok((motion, crate::failure::printable_path(path)));
    }
    match &loaded.motion {
        Some(motion) if args.forward || !flags => Ok((motion.clone(), "[motion]".into())),
        _ => {
            let s = state(loaded, &args.state, warnings)?;
            let spec = MotionSpec::constant_acceleration(s.q, s.qd, s.qdd).map_err(core_failure(loaded))?;
            let source = if flags { "the command line" } else { "[state]" };
            Ok((LoadedMotion { spec, duration: None, samples_file: None }, source.into()))
        }
    }
}

fn grid(args: &SimulateArgs, motion: &LoadedMotion) -> Result<TimeGrid, Failure> {
    let duration = args.duration.or(motion.duration).or(motion.spec.end_time()).unwrap_or(SEED_DURATION);
    // The core's grid is the one check of dt and duration; its errors are put in the flags' terms.
    TimeGrid::new(duration, args.dt).map_err(|e| {
        Failure::Usage(match e {
            scara_core::Error::NotPositive { quantity: Quantity::Step, value } => {
                format!("--dt is {}: the time step must be a positive number of seconds", short(value))
            }
            scara_core::Error::NotPositive { value, .. } if args.duration.is_some() => {
                format!("--duration is {}: expected zero or a positive number of seconds", short(value))
            }
            // No --duration given: the run would end where the motion does, before it starts at t = 0.
            scara_core::Error::NotPositive { value, .. } => format!(
                "the motion ends at t = {} s, before a run's start at t = 0: give its times from 0 on, or --duration",
                short(value)
            ),
            scara_core::Error::TooManySamples { samples, limit } => format!(
                "--duration {} s at --dt {} s makes {samples:.3e} samples, more than the {limit} a run may \
                 make: lengthen --dt or shorten --duration",
                short(duration),
                short(args.dt)
            ),
            e => e.to_string(),
        })
    })
}

/// A gain list: one number for every joint, or one per joint.
fn gains(flag: &str, text: &str, loaded: &LoadedRobot) -> Result<Vec<f64>, Failure> {
    match text.trim().parse::<f64>() {
        Ok(x) => Ok(vec![x]),
        Err(_) => parse_list(flag, text, loaded, false),
    }
}

/// The torque input of `--torque`, its gains `--kp` and `--kd` for computed-torque control of `motion`.
fn torque_input(args: &SimulateArgs, loaded: &LoadedRobot, motion: &MotionSpec) -> Result<TorqueSpec, Failure> {
    let torque = args.torque.as_deref().unwrap_or("zero").trim();
    let shown = scara_io::escape_controls(torque);
    if torque != "computed" && (args.kp.is_some() || args.kd.is_some()) {
        return Err(Failure::Usage(format!(
            "--kp and --kd are the gains of --torque computed; they do not apply to --torque {shown}"
        )));
    }
    if torque == "zero" {
        Ok(TorqueSpec::zero())
    } else if torque == "computed" {
        let (default_kp, default_kd) = (TorqueSpec::DEFAULT_KP.to_string(), TorqueSpec::DEFAULT_KD.to_string());
        let kp = gains("kp", args.kp.as_deref().unwrap_or(&default_kp), loaded)?;
        let kd = gains("kd", args.kd.as_deref().unwrap_or(&default_kd), loaded)?;
        TorqueSpec::computed(motion.clone(), kp, kd)
            .map_err(|e| Failure::Usage(format!("--kp, --kd: {}", loaded.describe(&e))))
    } else if let Some(list) = torque.strip_prefix("constant:") {
        let tau = parse_list("torque constant:", list, loaded, false)?;
        TorqueSpec::constant(tau).map_err(core_failure(loaded))
    } else {
        Err(Failure::Usage(format!(
            "--torque `{shown}`: expected zero, computed, or constant:<one number per joint, comma-separated>"
        )))
    }
}

/// A run: the robot, how it was driven, and its samples.
#[derive(Serialize)]
pub struct SimulateReport {
    robot: String,
    /// `prescribed` or `forward`.
    mode: &'static str,
    dof: usize,
    joints: Vec<String>,
    types: Vec<&'static str>,
    units: Vec<&'static str>,
    friction: bool,
    duration: f64,
    dt: f64,
    motion: &'static str,
    motion_source: String,
    #[serde(flatten)]
    forward: Option<ForwardRun>,
    #[serde(flatten)]
    agreement: Option<Agreement>,
    samples: Record,
    warnings: Vec<String>,
    notes: Vec<String>,
    #[serde(skip)]
    kinds: Vec<JointType>,
    /// Each joint's limits, drive and motor, for the report.
    #[serde(skip)]
    sized: Vec<SizedJoint>,
}

impl SimulateReport {
    /// The run's per-joint summary for sizing motors (`--report`), from
    /// the torques that drive it (the applied ones, else RNEA's) and its velocities.
    pub fn sizing(self) -> SizingReport {
        let record = &self.samples;
        let summary = RunSummary::new(&self.sized, &record.t, record.block(record.torque_block()), record.block("qd"));
        let run = format!(
            "{} run, {} samples, dt = {} s, {}",
            self.mode,
            record.t.len(),
            self.dt,
            if self.friction { "friction included" } else { "friction left out" }
        );
        SizingReport::new(self.robot, run, &self.kinds, summary, self.warnings, self.notes)
    }
}

/// How a forward run was driven and integrated.
#[derive(Serialize)]
struct ForwardRun {
    #[serde(skip_serializing_if = "Option::is_none")]
    rtol: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    atol: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    kp: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    kd: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    constant_torque: Option<Vec<f64>>,
    /// `zero`, `computed` or `constant`.
    torque: &'static str,
    integrator: &'static str,
    q0: Vec<f64>,
    qd0: Vec<f64>,
    stats: Stats,
}

/// The integrator's work.
#[derive(Serialize)]
struct Stats {
    steps: usize,
    rejected: usize,
    evaluations: usize,
}

/// How far apart the inverse-dynamics methods of a prescribed run are, over all samples.
#[derive(Serialize)]
struct Agreement {
    methods: Vec<&'static str>,
    max_difference: f64,
}

/// The run's report, and its plots with `--plot` and `--plot-envelope`,
/// written and waiting to be put in place with the report's output (a run
/// whose output fails leaves no plot).
pub fn run(args: &SimulateArgs) -> Result<(SimulateReport, Vec<Ready>), Failure> {
    let loaded = load_or_seed(args.robot.as_deref())?;
    // A plot that cannot be written is refused before the run, not after it.
    if let Some(path) = &args.plot {
        plot_format("--plot", path)?;
    }
    let sized = SizedJoint::of(&loaded);
    if let Some(path) = &args.plot_envelope {
        plot_format("--plot-envelope", path)?;
        if sized.iter().all(|j| j.motor_ratio().is_none()) {
            return Err(Failure::Usage(format!(
                "--plot-envelope {}: no joint of {} has a drive or a motor envelope (gear_ratio, motor_inertia, \
                 motor_rated_torque, …), so there is no motor side to draw",
                crate::failure::printable_path(path),
                scara_io::escape_controls(&loaded.name)
            )));
        }
    }
    let mut warnings = loaded.warnings.clone();
    let (motion, source) = choose_motion(&loaded, args, &mut warnings)?;
    let grid = grid(args, &motion)?;
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let view = motion.spec.view().map_err(core_failure(&loaded))?;
    let dof = loaded.robot.dof();
    let bar = progress(grid.samples());
    let mut setup = None;
    if args.forward {
        if !motion.spec.payloads().is_empty() {
            return Err(Failure::Usage(format!(
                "the motion of {source} picks up and puts down loads, which a forward run does not model (its robot \
                 is one body throughout): run it prescribed, without --forward"
            )));
        }
        if args.state.qdd.is_some() {
            return Err(Failure::Usage(
                "--qdd does not apply with --forward: the initial state is --q and --qd, and forward dynamics gives q̈"
                    .into(),
            ));
        }
        let name = integrator_name(args.integrator.unwrap_or(IntegratorName::Rk4));
        let integrator = scara_run::integrator(name, args.rtol, args.atol)
            .map_err(|e| Failure::Usage(format!("--{}: {e}", e.quantity())))?;
        let initial = initial_state(&loaded, args, &view, &mut warnings)?;
        setup = Some((torque_input(args, &loaded, &motion.spec)?, integrator, initial));
    }
    // Euler-Lagrange beside RNEA only within its budget; the closed form where it applies.
    let mut notes = Vec::new();
    let all_methods = match args.method {
        Some(_) if args.forward => {
            return Err(Failure::Usage(
                "--method applies to prescribed runs: a forward run's torques are its --torque input".into(),
            ))
        }
        Some(methods) => methods == RunMethods::All,
        None => args.robot.is_none(),
    };
    let names: Vec<&'static str> = if setup.is_some() {
        vec!["q", "qd", "qdd", "tau"]
    } else if !all_methods {
        vec!["q", "qd", "qdd", "rnea"]
    } else {
        let mut names = vec!["q", "qd", "qdd", "rnea"];
        if lagrange_affordable(dof, grid.samples()) {
            names.push("lagrange");
        } else {
            notes.push(lagrange_left_out(dof, grid.samples()));
        }
        if scara_core::ScaraParameters::from_robot(&loaded.robot).is_ok() {
            names.push("closed_form");
        }
        names
    };
    check_memory(args, &grid, names.len(), dof)?;
    let mut record = Record::new(&names, grid.samples(), dof)?;
    let dynamics = match args.forward_dynamics.unwrap_or(ForwardDynamicsName::Auto) {
        ForwardDynamicsName::Auto => ForwardDynamics::Fastest,
        ForwardDynamicsName::Crba => ForwardDynamics::Crba,
        ForwardDynamicsName::Aba => ForwardDynamics::Aba,
    };
    let payloads = motion.spec.payloads();
    let plan = Plan { grid, friction, dynamics, motion: &view, payloads, torque: setup.as_ref() };
    // The integrator's scratch is sized by the robot's capacity: small robots run in a small one.
    let stats = on_fitting_capacity(&loaded.robot, Planned { plan: &plan, record: &mut record, bar: &bar })
        .and_then(|stats| stats)
        .map_err(core_failure(&loaded))?;
    let forward_run = setup.zip(stats).map(|((input, integrator, initial), stats)| {
        let tolerances = match integrator {
            Integrator::DormandPrince { rtol, atol } => (Some(rtol), Some(atol)),
            _ => (None, None),
        };
        let gains = input.gains();
        ForwardRun {
            rtol: tolerances.0,
            atol: tolerances.1,
            kp: gains.map(|(kp, _)| kp.to_vec()),
            kd: gains.map(|(_, kd)| kd.to_vec()),
            constant_torque: input.constant_torque().map(<[f64]>::to_vec),
            torque: input.kind_name(),
            integrator: integrator_name(args.integrator.unwrap_or(IntegratorName::Rk4)),
            q0: initial.q,
            qd0: initial.qd,
            stats: Stats { steps: stats.steps, rejected: stats.rejected, evaluations: stats.evaluations },
        }
    });
    bar.finish_and_clear();
    let kinds = kinds(&loaded);
    let mut plotted = Vec::new();
    if let Some(path) = &args.plot {
        let motion_name = format!("{} from {source}", motion_title(&motion.spec));
        let title = match &forward_run {
            Some(f) if f.torque == "computed" => {
                format!("{}: computed torque tracking the {motion_name}, by {}", loaded.name, f.integrator)
            }
            Some(f) => format!("{}: forward run under {} torque, by {}", loaded.name, f.torque, f.integrator),
            None => format!("{}: torques of the prescribed {motion_name}", loaded.name),
        };
        plotted.push(plot(&PlotRequest {
            path,
            title: &title,
            layout: args.layout.unwrap_or_default(),
            joints: &loaded.joint_names,
            kinds: &kinds,
            t: &record.t,
            values: record.block(record.torque_block()),
        })?);
    }
    if let Some(path) = &args.plot_envelope {
        let motors: Vec<EnvelopeJoint<'_>> = sized
            .iter()
            .enumerate()
            .filter_map(|(index, j)| {
                Some(EnvelopeJoint { name: &j.name, index, gear_ratio: j.motor_ratio()?, motor: j.motor })
            })
            .collect();
        let title = format!("{}: motor torque against speed, {}", loaded.name, motion_title(&motion.spec));
        plotted.push(plot_envelopes(&EnvelopeRequest {
            path,
            title: &title,
            motors: &motors,
            dof,
            tau: record.block(record.torque_block()),
            qd: record.block("qd"),
        })?);
    }
    let agreement = forward_run.is_none().then(|| {
        let methods = record.methods();
        let max_difference = max_difference(&methods.iter().map(|m| record.block(m)).collect::<Vec<_>>());
        Agreement { methods, max_difference }
    });
    let report = SimulateReport {
        robot: loaded.name,
        mode: if args.forward { "forward" } else { "prescribed" },
        dof,
        joints: loaded.joint_names,
        types: type_names(&kinds),
        units: effort_units(&kinds),
        friction: !args.no_friction,
        duration: grid.time(grid.steps),
        dt: grid.dt,
        motion: motion.spec.kind_name(),
        motion_source: source,
        forward: forward_run,
        agreement,
        samples: record,
        warnings,
        notes,
        kinds,
        sized,
    };
    Ok((report, plotted))
}

/// A motion as a plot's title names it.
fn motion_title(motion: &MotionSpec) -> &'static str {
    match motion.kind_name() {
        "constant-acceleration" => "constant-acceleration motion",
        "cubic" => "motion through waypoints (cubic)",
        "quintic" => "motion through waypoints (quintic)",
        _ => "sampled motion",
    }
}

/// A plan with where it records, to run at the robot's capacity.
struct Planned<'a, 'm> {
    plan: &'a Plan<'m>,
    record: &'a mut Record,
    bar: &'a ProgressBar,
}

impl OnRobot for Planned<'_, '_> {
    type Output = scara_core::Result<Option<ForwardStats>>;
    fn run<const N: usize>(self, robot: &Robot<N>) -> Self::Output {
        self.plan.run(robot, self.record, self.bar)
    }
}

/// What to simulate: the grid, the motion, and for a forward run the torque input, integrator and initial state.
struct Plan<'m> {
    grid: TimeGrid,
    friction: Friction,
    /// How a forward run computes q̈.
    dynamics: ForwardDynamics,
    motion: &'m dyn Motion,
    /// The loads the motion carries, each on its span of time.
    payloads: &'m [scara_io::PayloadEvent],
    torque: Option<&'m (TorqueSpec, Integrator, JointState)>,
}

impl Plan<'_> {
    /// Runs into `record`, whose blocks say which methods a prescribed run computes.
    fn run<const N: usize>(
        &self,
        robot: &Robot<N>,
        record: &mut Record,
        bar: &ProgressBar,
    ) -> scara_core::Result<Option<ForwardStats>> {
        let mut ws: Workspace<N> = Workspace::new();
        let Some((input, integrator, initial)) = self.torque else {
            let lagrange = record.blocks.iter().any(|(n, _)| *n == "lagrange");
            let events = self.payloads;
            prescribed_carrying(robot, &mut ws, &self.motion, events, self.grid, self.friction, lagrange, |s| {
                record.t.push(s.t);
                for (name, block) in &mut record.blocks {
                    let values = match *name {
                        "q" => s.q,
                        "qd" => s.qd,
                        "qdd" => s.qdd,
                        "rnea" => s.rnea,
                        "lagrange" => s.lagrange,
                        _ => s.closed_form.unwrap_or(&[]),
                    };
                    block.extend_from_slice(values);
                }
                bar.inc(1);
                Ok(())
            })?;
            return Ok(None);
        };
        let stats =
            input.with_input(robot, |input| self.forward(robot, &mut ws, input, *integrator, initial, record, bar))?;
        Ok(Some(stats))
    }

    #[allow(clippy::too_many_arguments)]
    fn forward<const N: usize, I: TorqueInput<N>>(
        &self,
        robot: &Robot<N>,
        ws: &mut Workspace<N>,
        input: &mut I,
        integrator: Integrator,
        initial: &JointState,
        record: &mut Record,
        bar: &ProgressBar,
    ) -> scara_core::Result<ForwardStats> {
        let (grid, friction, dynamics) = (self.grid, self.friction, self.dynamics);
        forward_by(robot, ws, input, &State::new(&initial.q, &initial.qd), grid, integrator, friction, dynamics, |s| {
            record.t.push(s.t);
            for (block, values) in record.blocks.iter_mut().zip([s.q, s.qd, s.qdd, s.tau]) {
                block.1.extend_from_slice(values);
            }
            bar.inc(1);
            Ok(())
        })
    }
}

fn integrator_name(i: IntegratorName) -> &'static str {
    match i {
        IntegratorName::Rk4 => "rk4",
        IntegratorName::Euler => "euler",
        IntegratorName::Dopri => "dopri",
    }
}

/// The initial state of a forward run: --q/--qd, else the file's `[state]`, else the motion at t = 0.
fn initial_state(
    loaded: &LoadedRobot,
    args: &SimulateArgs,
    motion: &dyn Motion,
    warnings: &mut Vec<String>,
) -> Result<JointState, Failure> {
    let dof = loaded.robot.dof();
    let (mut q, mut qd, mut qdd) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    motion.sample(0.0, &mut q, &mut qd, &mut qdd);
    let pick = |flag: &str, given: &Option<String>, from_motion: Vec<f64>, warnings: &mut Vec<String>| {
        if given.is_some() || loaded.state.is_some() {
            vector(loaded, flag, given, args.state.deg, warnings)
        } else {
            Ok(from_motion)
        }
    };
    Ok(JointState {
        q: pick("q", &args.state.q, q, warnings)?,
        qd: pick("qd", &args.state.qd, qd, warnings)?,
        qdd: Vec::new(),
    })
}

impl Report for SimulateReport {
    /// The positions and the torques that drive them (RNEA's for a prescribed run) at every sample.
    fn text(&self) -> Text {
        let record = &self.samples;
        let (names, kinds) = (&self.joints, &self.kinds);
        let mut header = vec!["t (s)".to_string()];
        header.extend(names.iter().zip(kinds).map(|(j, k)| format!("q {j} ({})", position_unit(*k))));
        header.extend(names.iter().zip(kinds).map(|(j, k)| format!("tau {j} ({})", effort_unit(*k))));
        let mut table = Table::new(header);
        for k in 0..record.t.len() {
            let mut cells: Vec<Cell> = vec![format!("{:.4}", record.t[k]).into()];
            cells.extend(record.row(record.block("q"), k).iter().map(|x| (*x).into()));
            cells.extend(record.row(record.block(record.torque_block()), k).iter().map(|x| (*x).into()));
            table.row(cells);
        }
        let friction = if self.friction { "friction included" } else { "friction left out" };
        let what = match &self.forward {
            Some(f) => format!("forward dynamics, {} integrator, {} torque", f.integrator, f.torque),
            None => "prescribed motion, torques by RNEA".to_string(),
        };
        let mut text = Text::default();
        text.line(format!(
            "robot: {} ({} joints, {friction}) — {what}, {} samples, dt = {} s",
            self.robot,
            self.dof,
            record.t.len(),
            self.dt
        ));
        text.table(table);
        if let Some(a) = self.agreement.as_ref().filter(|a| a.methods.len() > 1) {
            text.line(format!("max difference between methods ({}): {:.3e}", a.methods.join(", "), a.max_difference));
        }
        text
    }

    /// Every block of every sample: t, then one column per block and joint.
    fn csv(&self) -> Table {
        let record = &self.samples;
        let mut header = vec!["t".to_string()];
        for (block, _) in &record.blocks {
            header.extend(self.joints.iter().map(|j| format!("{block}_{j}")));
        }
        let mut table = Table::new(header);
        for k in 0..record.t.len() {
            let mut cells: Vec<Cell> = vec![record.t[k].into()];
            for (_, values) in &record.blocks {
                cells.extend(record.row(values, k).iter().map(|x| (*x).into()));
            }
            table.row(cells);
        }
        table
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn notes(&self) -> &[String] {
        &self.notes
    }
}

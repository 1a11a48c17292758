//! `scara-cli simulate`: a prescribed motion and the torques that drive it
//! (the seed's multibody simulation), or with `--forward` the motion that
//! torques cause, integrated in time.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{json, Map, Value};

use scara_core::motion::Motion;
use scara_core::simulate::{
    forward, prescribed, ComputedTorque, ConstantTorque, ForwardStats, Integrator, TimeGrid, TorqueInput, ZeroTorque,
};
use scara_core::{Friction, JointType, Quantity, Robot, Workspace};
use scara_io::{joint_type_name, AnyRobot, JointState, LoadedMotion, LoadedRobot, MotionSpec};

use crate::commands::{core_failure, kinds, load, max_difference, parse_list, seed, state, unit, vector};
use crate::plot::{plot, PlotRequest};
use crate::render::{exact, fixed, json as json_text, OutputFormat, Table};
use crate::{Failure, IntegratorName, Output, SimulateArgs};

/// The duration of the seed's run, s, when neither the command line nor the motion gives one.
pub const DEFAULT_DURATION: f64 = 0.25;

/// Runs with this many samples or more show a progress bar (stderr and stdout on a terminal only).
const PROGRESS_FROM: usize = 5000;

/// The most samples a record reserves room for before the run: the grid
/// bounds a run (`TimeGrid::MAX_SAMPLES`), this bounds the memory taken up front.
const PREALLOCATE: usize = 1 << 16;

/// The seed's prescribed motion: q̈ = (1, 1, 1) from the seed's state, for 0.25 s.
pub fn seed_motion() -> LoadedMotion {
    let s = scara_core::robots::SEED_STATE;
    LoadedMotion {
        spec: MotionSpec::ConstantAcceleration { q0: s.q.to_vec(), qd0: s.qd.to_vec(), qdd: s.qdd.to_vec() },
        duration: Some(DEFAULT_DURATION),
    }
}

/// Samples of a run: times, and blocks of one row of dof values per time.
struct Record {
    t: Vec<f64>,
    blocks: Vec<(&'static str, Vec<f64>)>,
}

impl Record {
    /// Room for `samples` samples, up to [`PREALLOCATE`]; longer runs grow as they go.
    fn new(names: &[&'static str], samples: usize, dof: usize) -> Self {
        let capacity = samples.min(PREALLOCATE);
        Record {
            t: Vec::with_capacity(capacity),
            blocks: names.iter().map(|n| (*n, Vec::with_capacity(capacity * dof))).collect(),
        }
    }

    fn block(&self, name: &str) -> &[f64] {
        self.blocks.iter().find(|(n, _)| *n == name).map_or(&[], |(_, v)| v.as_slice())
    }
}

fn progress(samples: usize) -> ProgressBar {
    // Only for someone watching: both stderr and stdout on a terminal, never when the output is piped.
    if samples < PROGRESS_FROM || !std::io::stderr().is_terminal() || !std::io::stdout().is_terminal() {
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
        return Ok((scara_io::load_motion(path, loaded)?, path.display().to_string()));
    }
    if (flags && !args.forward) || loaded.motion.is_none() {
        let s = state(loaded, &args.state, warnings)?;
        let spec = MotionSpec::ConstantAcceleration { q0: s.q, qd0: s.qd, qdd: s.qdd };
        let source = if flags { "the command line" } else { "[state]" };
        return Ok((LoadedMotion { spec, duration: None }, source.into()));
    }
    let motion = loaded.motion.clone().unwrap_or_else(seed_motion);
    Ok((motion, "[motion]".into()))
}

fn grid(args: &SimulateArgs, motion: &LoadedMotion) -> Result<TimeGrid, Failure> {
    let duration = args.duration.or(motion.duration).or(motion.spec.end_time()).unwrap_or(DEFAULT_DURATION);
    // The core's grid is the one check of dt and duration; its errors are put in the flags' terms.
    TimeGrid::new(duration, args.dt).map_err(|e| {
        Failure::Usage(match e {
            scara_core::Error::NotPositive { quantity: Quantity::Step, value } => {
                format!("--dt is {value}: the time step must be a positive number of seconds")
            }
            scara_core::Error::NotPositive { value, .. } => {
                format!("--duration is {value}: expected zero or a positive number of seconds")
            }
            scara_core::Error::TooManySamples { samples, limit } => format!(
                "--duration {duration} s at --dt {} s makes {samples:.3e} samples, more than the {limit} a run may \
                 make: lengthen --dt or shorten --duration",
                args.dt
            ),
            e => e.to_string(),
        })
    })
}

/// A gain list: one number for every joint, or one per joint.
fn gains(flag: &str, text: &str, loaded: &LoadedRobot) -> Result<Vec<f64>, Failure> {
    let dof = loaded.robot.dof();
    let values = match text.trim().parse::<f64>() {
        Ok(x) => vec![x; dof],
        Err(_) => parse_list(flag, text, loaded, false)?,
    };
    if let Some(x) = values.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
        return Err(Failure::Usage(format!("--{flag}: {x} is not a gain (zero or positive)")));
    }
    Ok(values)
}

pub fn simulate(args: &SimulateArgs, format: OutputFormat) -> Result<Output, Failure> {
    let loaded = match &args.robot {
        Some(p) => load(p)?,
        None => {
            let mut s = seed();
            s.motion = Some(seed_motion());
            s
        }
    };
    // A plot that cannot be written is refused before the run, not after it.
    if let Some(path) = &args.plot {
        plot_format(path)?;
    }
    let mut warnings = loaded.warnings.clone();
    let (motion, source) = choose_motion(&loaded, args, &mut warnings)?;
    let grid = grid(args, &motion)?;
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let built = motion.spec.build().map_err(core_failure(&loaded))?;
    let dof = loaded.robot.dof();
    let samples = grid.samples();
    let bar = progress(samples);
    let mut info = Map::new();
    info.insert("motion".into(), json!(motion.spec.kind_name()));
    info.insert("motion_source".into(), json!(source));
    let mut plan = Plan { grid, friction, motion: &*built, torque: None };
    if args.forward {
        let kp = gains("kp", &args.kp, &loaded)?;
        let kd = gains("kd", &args.kd, &loaded)?;
        let integrator = match args.integrator {
            IntegratorName::Rk4 => Integrator::Rk4,
            IntegratorName::Euler => Integrator::SemiImplicitEuler,
            IntegratorName::Dopri => Integrator::DormandPrince { rtol: args.rtol, atol: args.atol },
        };
        if let Integrator::DormandPrince { rtol, atol } = integrator {
            if !(rtol > 0.0 && rtol.is_finite() && atol > 0.0 && atol.is_finite()) {
                return Err(Failure::Usage(format!("--rtol {rtol}, --atol {atol}: tolerances must be positive")));
            }
            info.insert("rtol".into(), json!(rtol));
            info.insert("atol".into(), json!(atol));
        }
        let initial = initial_state(&loaded, args, &*built, &mut warnings)?;
        let torque = args.torque.trim();
        let input = if torque == "zero" {
            Input::Zero
        } else if torque == "computed" {
            info.insert("kp".into(), json!(kp));
            info.insert("kd".into(), json!(kd));
            Input::Computed { kp, kd }
        } else if let Some(list) = torque.strip_prefix("constant:") {
            let tau = parse_list("torque constant:", list, &loaded, false)?;
            info.insert("constant_torque".into(), json!(tau));
            Input::Constant(tau)
        } else {
            return Err(Failure::Usage(format!(
                "--torque `{torque}`: expected zero, computed, or constant:<one number per joint, comma-separated>"
            )));
        };
        info.insert("torque".into(), json!(torque.split(':').next().unwrap_or(torque)));
        info.insert("integrator".into(), json!(integrator_name(args.integrator)));
        info.insert("q0".into(), json!(initial.q));
        info.insert("qd0".into(), json!(initial.qd));
        plan.torque = Some((input, integrator, initial));
    }
    // The integrator's scratch is sized by the robot's capacity: small robots run in a small one.
    let (record, stats) = if dof <= SMALL {
        let small = shrink::<SMALL>(&loaded.robot).map_err(core_failure(&loaded))?;
        plan.run(&small, &bar)
    } else {
        plan.run(&loaded.robot, &bar)
    }
    .map_err(core_failure(&loaded))?;
    if let Some(stats) = stats {
        info.insert(
            "stats".into(),
            json!({"steps": stats.steps, "rejected": stats.rejected, "evaluations": stats.evaluations}),
        );
    }
    bar.finish_and_clear();
    let mode = if args.forward { "forward" } else { "prescribed" };
    if let Some(path) = &args.plot {
        let torque_block = if args.forward { "tau" } else { "rnea" };
        let kinds = kinds(&loaded);
        let subtitle = if args.forward {
            format!(
                "forward, {}, {} torque",
                integrator_name(args.integrator),
                args.torque.split(':').next().unwrap_or("")
            )
        } else {
            format!("prescribed {} motion", motion.spec.kind_name())
        };
        plot(&PlotRequest {
            path,
            title: &format!("MBD Simulation Result: {} ({subtitle})", loaded.name),
            joints: &loaded.joint_names,
            kinds: &kinds,
            t: &record.t,
            values: record.block(torque_block),
        })?;
    }
    let stdout = render(&loaded, &record, mode, info, grid, args, &warnings, format);
    Ok(Output { stdout, warnings })
}

/// The capacity small robots (up to this many joints) are simulated in.
const SMALL: usize = 8;

/// The same robot in a model of another capacity.
fn shrink<const N: usize>(robot: &AnyRobot) -> scara_core::Result<Robot<N>> {
    Robot::tree(robot.joints())?.with_gravity(robot.gravity())?.with_base(robot.base())?.with_tool(robot.tool())
}

/// The torque input of a forward run.
enum Input {
    Zero,
    Constant(Vec<f64>),
    Computed { kp: Vec<f64>, kd: Vec<f64> },
}

/// What to simulate: the grid, the motion, and for a forward run the torque input, integrator and initial state.
struct Plan<'m> {
    grid: TimeGrid,
    friction: Friction,
    motion: &'m dyn Motion,
    torque: Option<(Input, Integrator, JointState)>,
}

impl Plan<'_> {
    fn run<const N: usize>(
        &self,
        robot: &Robot<N>,
        bar: &ProgressBar,
    ) -> scara_core::Result<(Record, Option<ForwardStats>)> {
        let (dof, samples) = (robot.dof(), self.grid.samples());
        let mut ws: Workspace<N> = Workspace::new();
        let Some((input, integrator, initial)) = &self.torque else {
            let scara = scara_core::ScaraParameters::from_robot(robot).is_ok();
            let names: &[&'static str] = if scara {
                &["q", "qd", "qdd", "rnea", "lagrange", "closed_form"]
            } else {
                &["q", "qd", "qdd", "rnea", "lagrange"]
            };
            let mut record = Record::new(names, samples, dof);
            prescribed(robot, &mut ws, &self.motion, self.grid, self.friction, |s| {
                record.t.push(s.t);
                let values = [s.q, s.qd, s.qdd, s.rnea, s.lagrange, s.closed_form.unwrap_or(&[])];
                for (block, values) in record.blocks.iter_mut().zip(values) {
                    block.1.extend_from_slice(values);
                }
                bar.inc(1);
                Ok(())
            })?;
            return Ok((record, None));
        };
        let mut record = Record::new(&["q", "qd", "qdd", "tau"], samples, dof);
        let stats = match input {
            Input::Zero => self.forward(robot, &mut ws, &mut ZeroTorque, *integrator, initial, &mut record, bar),
            Input::Constant(tau) => {
                self.forward(robot, &mut ws, &mut ConstantTorque(tau), *integrator, initial, &mut record, bar)
            }
            Input::Computed { kp, kd } => {
                let mut input = ComputedTorque { model: robot, motion: self.motion, kp, kd };
                self.forward(robot, &mut ws, &mut input, *integrator, initial, &mut record, bar)
            }
        }?;
        Ok((record, Some(stats)))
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
        forward(robot, ws, input, &initial.q, &initial.qd, self.grid, integrator, self.friction, |s| {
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

#[allow(clippy::too_many_arguments)]
fn render(
    loaded: &LoadedRobot,
    record: &Record,
    mode: &str,
    info: Map<String, Value>,
    grid: TimeGrid,
    args: &SimulateArgs,
    warnings: &[String],
    format: OutputFormat,
) -> String {
    let n = loaded.robot.dof();
    let kinds = kinds(loaded);
    let row = |block: &[f64], k: usize| -> Vec<f64> { block.get(k * n..(k + 1) * n).unwrap_or(&[]).to_vec() };
    let methods: Vec<&str> =
        record.blocks.iter().map(|(name, _)| *name).filter(|b| !["q", "qd", "qdd", "tau"].contains(b)).collect();
    let max_difference = max_difference(&methods.iter().map(|m| record.block(m)).collect::<Vec<_>>());
    match format {
        OutputFormat::Json => {
            let samples: Vec<Value> = (0..record.t.len())
                .map(|k| {
                    let mut s = Map::new();
                    s.insert("t".into(), json!(record.t[k]));
                    for b in ["q", "qd", "qdd"] {
                        s.insert(b.into(), json!(row(record.block(b), k)));
                    }
                    if mode == "forward" {
                        s.insert("tau".into(), json!(row(record.block("tau"), k)));
                    } else {
                        let torques: Map<String, Value> =
                            methods.iter().map(|m| (m.to_string(), json!(row(record.block(m), k)))).collect();
                        s.insert("torques".into(), Value::Object(torques));
                    }
                    Value::Object(s)
                })
                .collect();
            let mut doc = Map::new();
            doc.insert("robot".into(), json!(loaded.name));
            doc.insert("mode".into(), json!(mode));
            doc.insert("dof".into(), json!(n));
            doc.insert("joints".into(), json!(loaded.joint_names));
            doc.insert("types".into(), json!(kinds.iter().map(|k| joint_type_name(*k)).collect::<Vec<_>>()));
            doc.insert("units".into(), json!(kinds.iter().map(|k| unit(*k)).collect::<Vec<_>>()));
            doc.insert("friction".into(), json!(!args.no_friction));
            doc.insert("duration".into(), json!(grid.time(grid.steps)));
            doc.insert("dt".into(), json!(grid.dt));
            doc.extend(info);
            if mode == "prescribed" {
                doc.insert("methods".into(), json!(methods));
                doc.insert("max_difference".into(), json!(max_difference));
            }
            doc.insert("samples".into(), Value::Array(samples));
            doc.insert("warnings".into(), json!(warnings));
            json_text(&Value::Object(doc))
        }
        OutputFormat::Csv => {
            let mut header = vec!["t".to_string()];
            for (block, _) in &record.blocks {
                header.extend(loaded.joint_names.iter().map(|j| format!("{block}_{j}")));
            }
            let mut table = Table::new(header);
            for k in 0..record.t.len() {
                let mut cells = vec![exact(record.t[k])];
                for (_, values) in &record.blocks {
                    cells.extend(row(values, k).into_iter().map(exact));
                }
                table.row(cells);
            }
            table.csv()
        }
        OutputFormat::Table => {
            let torque_block = if mode == "forward" { "tau" } else { "rnea" };
            let mut header = vec!["t (s)".to_string()];
            header.extend(loaded.joint_names.iter().zip(&kinds).map(|(j, k)| format!("q {j} ({})", position_unit(*k))));
            header.extend(loaded.joint_names.iter().zip(&kinds).map(|(j, k)| format!("tau {j} ({})", unit(*k))));
            let mut table = Table::new(header);
            for k in 0..record.t.len() {
                let mut cells = vec![format!("{:.4}", record.t[k])];
                cells.extend(row(record.block("q"), k).into_iter().map(fixed));
                cells.extend(row(record.block(torque_block), k).into_iter().map(fixed));
                table.row(cells);
            }
            let friction = if args.no_friction { "friction and armature left out" } else { "friction included" };
            let what = if mode == "forward" {
                format!(
                    "forward dynamics, {} integrator, {} torque",
                    integrator_name(args.integrator),
                    args.torque.split(':').next().unwrap_or("")
                )
            } else {
                "prescribed motion, torques by RNEA".to_string()
            };
            let mut out = format!(
                "robot: {} ({n} joints, {friction}) — {what}, {} samples, dt = {} s\n",
                loaded.name,
                record.t.len(),
                grid.dt
            );
            out.push_str(&table.render());
            if mode == "prescribed" && methods.len() > 1 {
                out.push_str(&format!(
                    "max difference between methods ({}): {max_difference:.3e}\n",
                    methods.join(", ")
                ));
            }
            out
        }
    }
}

fn position_unit(kind: JointType) -> &'static str {
    match kind {
        JointType::Revolute => "rad",
        JointType::Prismatic => "m",
    }
}

/// The format a plot is written in, by the path's extension: `svg` or `png`.
pub fn plot_format(path: &Path) -> Result<&'static str, Failure> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("svg") => Ok("svg"),
        Some("png") => Ok("png"),
        _ => Err(Failure::Usage(format!("--plot {}: the file must end in .svg or .png", path.display()))),
    }
}

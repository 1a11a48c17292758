//! `scara-cli`: joint torques, kinematics and the Euler-Lagrange terms of
//! robots described in TOML or URDF files.
//!
//! Exit codes: 0 success, 1 a check that ran and failed, 2 bad input or usage.

mod commands;
mod plot;
mod render;
mod simulate;

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use render::OutputFormat;

#[derive(Parser)]
#[command(name = "scara-cli", version, about = "Robot dynamics of TOML and URDF robots: torques, kinematics, terms")]
struct Cli {
    /// Output format.
    #[arg(long, short = 'f', value_enum, global = true, default_value_t = OutputFormat::Table)]
    format: OutputFormat,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Joint torques and forces by inverse dynamics (no ROBOT: the built-in seed SCARA at its state).
    Torques(TorquesArgs),
    /// Degrees of freedom, joints in order, limits, friction and link masses.
    Info(RobotArg),
    /// Forward kinematics: the world pose of every link frame and of the tool.
    Fk(FkArgs),
    /// The geometric Jacobian (6 × dof, linear rows then angular, world frame).
    Jacobian(JacobianArgs),
    /// The Euler-Lagrange terms: mass matrix D(q), velocity terms h(q, q̇),
    /// gravity torques C(q) and the Coriolis matrix.
    Terms(TermsArgs),
    /// Validates a robot file and checks its dynamics for consistency.
    Check(CheckArgs),
    /// Writes a robot as URDF or as TOML.
    Convert(ConvertArgs),
    /// Motion over time: the torques along a prescribed motion (no ROBOT: the
    /// seed SCARA's 0.25 s run), or with --forward the motion under a torque input.
    Simulate(SimulateArgs),
}

#[derive(Args)]
struct RobotArg {
    /// Robot file: .toml, or .urdf / .xml.
    robot: PathBuf,
}

/// A joint state from the command line; each vector defaults to the file's `[state]`, else zeros.
#[derive(Args, Clone, Default)]
pub struct StateArgs {
    /// Joint positions, comma-separated (rad or m; degrees with --deg).
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub q: Option<String>,
    /// Joint velocities, comma-separated (rad/s or m/s).
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub qd: Option<String>,
    /// Joint accelerations, comma-separated (rad/s² or m/s²).
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub qdd: Option<String>,
    /// Read the revolute joints' entries of --q, --qd, --qdd in degrees.
    #[arg(long)]
    pub deg: bool,
}

/// Which inverse-dynamics algorithm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Method {
    /// Recursive Newton-Euler.
    Rnea,
    /// Euler-Lagrange (Uicker's 4×4 form).
    Lagrange,
    /// The closed form of the seed's 3-axis SCARA.
    ClosedForm,
    /// Every method that applies, with the largest difference between them.
    All,
}

#[derive(Args)]
struct TorquesArgs {
    /// Robot file (.toml or .urdf); without it, the built-in seed SCARA.
    robot: Option<PathBuf>,
    #[command(flatten)]
    state: StateArgs,
    /// Inverse-dynamics method.
    #[arg(long, value_enum, default_value_t = Method::All)]
    method: Method,
    /// Leave out joint friction and armature: the rigid bodies alone.
    #[arg(long)]
    no_friction: bool,
}

#[derive(Args)]
struct FkArgs {
    robot: PathBuf,
    #[command(flatten)]
    state: StateArgs,
}

#[derive(Args)]
struct JacobianArgs {
    robot: PathBuf,
    #[command(flatten)]
    state: StateArgs,
    /// The frame: a joint's name (its link frame) or "tool".
    #[arg(long, default_value = "tool")]
    frame: String,
}

#[derive(Args)]
struct TermsArgs {
    robot: PathBuf,
    #[command(flatten)]
    state: StateArgs,
}

#[derive(Args)]
struct CheckArgs {
    robot: PathBuf,
    /// Fail (exit 1) on warnings too.
    #[arg(long)]
    strict: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Target {
    /// URDF (XML), for ROS, MuJoCo and Pinocchio.
    Urdf,
    /// The TOML robot format (convention = "urdf").
    Toml,
}

#[derive(Args)]
struct ConvertArgs {
    robot: PathBuf,
    /// Format to write.
    #[arg(long, value_enum)]
    to: Target,
    /// Write to this file instead of standard output.
    #[arg(long, short = 'o')]
    output: Option<PathBuf>,
}

/// How a forward simulation is integrated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum IntegratorName {
    /// Classical fixed-step Runge-Kutta 4, step --dt.
    Rk4,
    /// Fixed-step semi-implicit (symplectic) Euler, step --dt.
    Euler,
    /// Adaptive Dormand-Prince 5(4) with --rtol and --atol, landing on every --dt.
    Dopri,
}

#[derive(Args)]
pub struct SimulateArgs {
    /// Robot file (.toml or .urdf); without it, the built-in seed SCARA and the seed's motion.
    pub robot: Option<PathBuf>,
    /// Simulated time, s [default: the motion's `duration`, else its last time, else 0.25].
    #[arg(long, allow_hyphen_values = true, value_name = "S")]
    pub duration: Option<f64>,
    /// Time step, s: the spacing of the samples, and the step of rk4 and euler.
    #[arg(long, default_value_t = 0.001, allow_hyphen_values = true, value_name = "S")]
    pub dt: f64,
    /// A motion file: TOML (the keys of a [motion] table at the top level) or a CSV of samples
    /// (header row, then t,q1..qn[,qd1..qdn[,qdd1..qddn]]) [default: the robot file's [motion],
    /// else constant acceleration from its [state]].
    #[arg(long, value_name = "FILE")]
    pub motion: Option<PathBuf>,
    /// Integrate forward dynamics under --torque instead of prescribing the motion.
    #[arg(long)]
    pub forward: bool,
    /// With --forward: zero, computed (computed-torque tracking of the motion), or
    /// constant:<one number per joint, comma-separated, N·m or N>.
    #[arg(long, default_value = "zero", allow_hyphen_values = true, value_name = "INPUT")]
    pub torque: String,
    /// Position gains of --torque computed, 1/s²: one number for all joints, or one per joint.
    #[arg(long, default_value = "100", value_name = "GAINS")]
    pub kp: String,
    /// Velocity gains of --torque computed, 1/s: one number for all joints, or one per joint.
    #[arg(long, default_value = "20", value_name = "GAINS")]
    pub kd: String,
    /// With --forward: the integrator.
    #[arg(long, value_enum, default_value_t = IntegratorName::Rk4)]
    pub integrator: IntegratorName,
    /// Relative tolerance of --integrator dopri.
    #[arg(long, default_value_t = 1e-8, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Absolute tolerance of --integrator dopri (rad or m, and per s).
    #[arg(long, default_value_t = 1e-8, allow_hyphen_values = true)]
    pub atol: f64,
    /// Prescribed: --q/--qd/--qdd make a constant-acceleration motion. With --forward: the initial
    /// --q/--qd [default: the file's [state], else the motion at t = 0].
    #[command(flatten)]
    pub state: StateArgs,
    /// Leave out joint friction and armature: the rigid bodies alone.
    #[arg(long)]
    pub no_friction: bool,
    /// Also draw the joint torques against time into this file (.svg or .png).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

/// Why a command did not succeed.
pub enum Failure {
    /// Bad input or usage: exit 2.
    Input(Box<scara_io::LoadError>),
    /// Bad input or usage, said in a line: exit 2.
    Usage(String),
    /// A check that ran and failed: exit 1, after printing the output.
    CheckFailed(String),
}

impl From<scara_io::LoadError> for Failure {
    fn from(e: scara_io::LoadError) -> Self {
        Failure::Input(Box::new(e))
    }
}

/// What a command prints.
pub struct Output {
    pub stdout: String,
    pub warnings: Vec<String>,
}

fn run(cli: Cli) -> Result<Output, (Failure, Option<Output>)> {
    let format = cli.format;
    match cli.command {
        Command::Torques(a) => commands::torques(a.robot.as_deref(), &a.state, a.method, a.no_friction, format),
        Command::Info(a) => commands::info(&a.robot, format),
        Command::Fk(a) => commands::fk(&a.robot, &a.state, format),
        Command::Jacobian(a) => commands::jacobian(&a.robot, &a.state, &a.frame, format),
        Command::Terms(a) => commands::terms(&a.robot, &a.state, format),
        Command::Check(a) => return commands::check(&a.robot, a.strict, format),
        Command::Convert(a) => commands::convert(&a.robot, a.to, a.output.as_deref()),
        Command::Simulate(a) => simulate::simulate(&a, format),
    }
    .map_err(|f| (f, None))
}

/// Prints a load error: one line with the location, then the line at fault and what would be accepted.
fn report(stderr: &mut impl Write, e: &scara_io::LoadError) {
    let _ = writeln!(stderr, "error: {e}");
    if let (Some(line), Some(text)) = (e.line, e.source_line()) {
        let number = line.to_string();
        let pad = " ".repeat(number.len());
        let column = e.column.unwrap_or(1);
        let width = e.span.as_ref().map_or(1, |s| s.len().min(text.chars().count().saturating_sub(column - 1)).max(1));
        let _ = writeln!(stderr, "{pad} |");
        let _ = writeln!(stderr, "{number} | {text}");
        let _ = writeln!(stderr, "{pad} | {}{}", " ".repeat(column - 1), "^".repeat(width));
    }
    if let Some(help) = &e.help {
        let _ = writeln!(stderr, "help: {help}");
    }
}

fn write_stdout(text: &str) -> bool {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => true,
        // A closed pipe (`| head`) is the reader's choice, not a failure.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => true,
        Err(_) => false,
    }
}

fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        let _ = writeln!(std::io::stderr(), "scara-cli: internal error: {info}");
    }));
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let mut stderr = std::io::stderr().lock();
    let result = run(cli);
    let (code, output) = match result {
        Ok(output) => (0, Some(output)),
        Err((Failure::Input(e), output)) => {
            report(&mut stderr, &e);
            (2, output)
        }
        Err((Failure::Usage(message), output)) => {
            let _ = writeln!(stderr, "error: {message}");
            (2, output)
        }
        Err((Failure::CheckFailed(message), output)) => {
            if let Some(o) = &output {
                for w in &o.warnings {
                    let _ = writeln!(stderr, "warning: {w}");
                }
                write_stdout(&o.stdout);
            }
            let _ = writeln!(stderr, "check failed: {message}");
            return ExitCode::from(1);
        }
    };
    if let Some(output) = output {
        for w in &output.warnings {
            let _ = writeln!(stderr, "warning: {w}");
        }
        if !write_stdout(&output.stdout) {
            return ExitCode::from(2);
        }
    }
    ExitCode::from(code)
}

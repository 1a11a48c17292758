//! The command line: every command, its arguments and their defaults (clap derive).
//!
//! Flags that do not apply to a command are refused, not ignored: clap's
//! `requires` where it can say so (the flags of `--forward`, `--deg` with
//! no list), else a check where the flags are read (`--kp`/`--kd` without
//! `--torque computed`, `--rtol`/`--atol` without `--integrator dopri`,
//! `--format` with `convert`). Defaults of flags that another flag governs
//! are applied where they are read, so that only a flag given is checked.
//!
//! The doc comments below are the commands' `--help`, written for a
//! terminal: `q_<joint>` and `[state]` there are placeholders, not HTML tags
//! or links to items.
#![allow(rustdoc::invalid_html_tags, rustdoc::broken_intra_doc_links)]

use std::path::PathBuf;

use clap::{ArgGroup, Args, Parser, Subcommand};
use scara_core::simulate::{Integrator, TimeGrid};
use scara_run::TorqueSpec;

use crate::plot::Layout;
use crate::render::OutputFormat;

#[derive(Parser)]
#[command(name = "scara-cli", version, about = "Robot dynamics of TOML and URDF robots: torques, kinematics, terms")]
pub struct Cli {
    /// Output format [default: table].
    #[arg(long, short = 'f', value_enum, global = true)]
    pub format: Option<OutputFormat>,
    /// Write the data to this file instead of standard output (`-`: standard
    /// output); the file is written whole or not at all (never half-written
    /// on an error), and never over a read-only file or an input of the command.
    #[arg(long, short = 'o', global = true, value_name = "FILE")]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub robot_options: RobotOptions,
    #[command(subcommand)]
    pub command: Command,
}

/// How every command loads its robot.
#[derive(Args, Clone, Debug, Default)]
pub struct RobotOptions {
    /// Refuse inertias no rigid body has (one principal moment above the sum
    /// of the other two) instead of warning and computing them as given; with
    /// `check`, fail on any warning too.
    #[arg(long, global = true)]
    pub strict: bool,
    /// Use this frame as the tool: a joint, or a URDF link or fixed joint
    /// (e.g. tool0).
    #[arg(long, global = true, value_name = "FRAME")]
    pub tool: Option<String>,
    /// Carry a payload at the tool: MASS in kg, or MASS@X,Y,Z with its centre
    /// of mass in the tool frame, m (a point mass).
    #[arg(long, global = true, allow_hyphen_values = true, value_name = "MASS[@X,Y,Z]")]
    pub payload: Option<String>,
}

#[derive(Subcommand)]
pub enum Command {
    /// Joint torques and forces by inverse dynamics (no ROBOT: the built-in seed SCARA at its state).
    Torques(TorquesArgs),
    /// Degrees of freedom, joints in order, limits, friction and link masses.
    Info(RobotArg),
    /// Forward kinematics: the world pose of every link frame and of the tool.
    Fk(FkArgs),
    /// The geometric Jacobian (6 × dof, linear rows then angular, world frame).
    Jacobian(JacobianArgs),
    /// Inverse kinematics: joint positions at which a frame reaches a pose
    /// (--xyz with --rpy or --quat, or --position-only), or a CSV of poses
    /// (--poses); exit 1 when a pose has no solution.
    Ik(IkArgs),
    /// The Euler-Lagrange terms: mass matrix D(q), velocity terms h(q, q̇),
    /// gravity torques g(q) and the Coriolis matrix C(q, q̇).
    Terms(TermsArgs),
    /// Validates a robot file and checks its dynamics for consistency.
    Check(CheckArgs),
    /// Writes a robot as URDF or as TOML.
    Convert(ConvertArgs),
    /// Motion over time: the torques along a prescribed motion (no ROBOT: the
    /// seed SCARA's 0.25 s run), or with --forward the motion under a torque input.
    Simulate(SimulateArgs),
    /// An exciting motion for identification, written as a motion file
    /// (`simulate --motion` reads it; TOML, or -f csv samples, or -f json): a
    /// Fourier series per joint within the limits, its base regressor's condition number minimised.
    Excite(ExciteArgs),
    /// Identifies the base parameters from a recording (DATA.csv: t,
    /// q_<joint>, tau_<joint>, optional qd_, qdd_); -o writes the identified robot file.
    Identify(IdentifyArgs),
    /// Code specialised to the robot, for controllers and firmware: -o DIR
    /// gets NAME.h and NAME.c (C99, only <math.h>) or NAME.rs (no_std Rust).
    Codegen(CodegenArgs),
}

/// The language `codegen` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum CodegenLanguage {
    /// C99: NAME.h and NAME.c.
    C,
    /// Rust: NAME.rs, a module for no_std code.
    Rust,
}

/// The floating-point type `codegen` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum CodegenScalar {
    /// double / f64.
    F64,
    /// float / f32, for single-precision FPUs.
    F32,
}

#[derive(Args)]
pub struct CodegenArgs {
    /// Robot file: .toml, or .urdf / .xml.
    pub robot: PathBuf,
    /// Language of the code.
    #[arg(long, value_enum)]
    pub lang: CodegenLanguage,
    /// Name of the files and prefix of the C names: a C identifier [default: the robot's name, as one].
    #[arg(long)]
    pub name: Option<String>,
    /// Floating-point type.
    #[arg(long, value_enum, default_value = "f64")]
    pub scalar: CodegenScalar,
    /// The functions, comma-separated: rnea, gravity, mass_matrix,
    /// forward_dynamics, rnea_derivatives, fk, jacobian [default: all].
    #[arg(long, value_name = "LIST")]
    pub functions: Option<String>,
    /// Leave the joints' and drives' friction out of the torques.
    #[arg(long)]
    pub no_friction: bool,
    /// Also report the operations of each function (additions, multiplications, sin and cos).
    #[arg(long)]
    pub stats: bool,
}

#[derive(Args)]
pub struct ExciteArgs {
    /// Robot file: .toml, or .urdf / .xml.
    pub robot: PathBuf,
    /// Period of the motion, s.
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true, value_name = "S")]
    pub period: f64,
    /// Harmonics of the Fourier series per joint.
    #[arg(long, default_value_t = 5, allow_negative_numbers = true)]
    pub harmonics: usize,
    /// Seed of the random search.
    #[arg(long, default_value_t = scara_identify::EXCITATION_SEED, allow_negative_numbers = true)]
    pub seed: u64,
    /// Evaluations of the condition number in the search.
    #[arg(long, default_value_t = 400, allow_negative_numbers = true)]
    pub evaluations: usize,
    /// Spacing of the waypoints written, s.
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true, value_name = "S")]
    pub step: f64,
    /// Largest acceleration of every joint (rad/s² or m/s²) [default: 10 rad/s², 2 m/s²].
    #[arg(long, allow_negative_numbers = true)]
    pub max_acceleration: Option<f64>,
    /// Excite the rigid parameters only (no friction columns).
    #[arg(long)]
    pub no_friction: bool,
}

#[derive(Args)]
pub struct IdentifyArgs {
    /// Robot file: .toml, or .urdf / .xml (its kinematics; its masses are the prior).
    pub robot: PathBuf,
    /// The recording: CSV with t, q_<joint>, tau_<joint>, optional qd_<joint>, qdd_<joint>.
    pub data: PathBuf,
    /// Identify the rigid parameters only (the recording has no friction).
    #[arg(long)]
    pub no_friction: bool,
    /// Ordinary least squares instead of weighting each joint by its residuals.
    #[arg(long)]
    pub ols: bool,
    /// Low-pass cutoff, Hz, for q̇ and q̈ from q when the recording has none.
    #[arg(long, default_value_t = 10.0)]
    pub cutoff: f64,
    /// A second recording (same columns) to validate on: the RMS error per
    /// joint of the torques the identified parameters predict along it.
    #[arg(long, value_name = "OTHER.csv")]
    pub validate: Option<PathBuf>,
}

#[derive(Args)]
pub struct RobotArg {
    /// Robot file: .toml, or .urdf / .xml.
    pub robot: PathBuf,
}

/// A joint state from the command line; each vector defaults to the file's `[state]`, else zeros.
#[derive(Args, Clone, Default)]
#[group(skip)]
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
    #[arg(long, requires = "lists")]
    pub deg: bool,
}

/// Joint positions from the command line, for the commands that need no velocities.
#[derive(Args, Clone, Default)]
#[group(skip)]
pub struct PositionArgs {
    /// Joint positions, comma-separated (rad or m; degrees with --deg) [default: the file's [state], else zeros].
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub q: Option<String>,
    /// Read the revolute joints' entries of --q in degrees.
    #[arg(long, requires = "q")]
    pub deg: bool,
}

/// Joint positions and velocities from the command line, for the commands that need no accelerations.
#[derive(Args, Clone, Default)]
#[group(skip)]
pub struct PositionVelocityArgs {
    /// Joint positions, comma-separated (rad or m; degrees with --deg) [default: the file's [state], else zeros].
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub q: Option<String>,
    /// Joint velocities, comma-separated (rad/s or m/s) [default: the file's [state], else zeros].
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub qd: Option<String>,
    /// Read the revolute joints' entries of --q and --qd in degrees.
    #[arg(long, requires = "lists")]
    pub deg: bool,
}

/// Which inverse-dynamics algorithm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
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
#[command(group = ArgGroup::new("lists").args(["q", "qd", "qdd"]).multiple(true))]
pub struct TorquesArgs {
    /// Robot file (.toml or .urdf); without it, the built-in seed SCARA.
    pub robot: Option<PathBuf>,
    #[command(flatten)]
    pub state: StateArgs,
    /// A CSV of joint states, one per row, `-` for standard input: the header names columns
    /// q_<joint>, qd_<joint> and qdd_<joint> (SI units; other columns are ignored). Writes the
    /// torques of every state, as they are computed, by RNEA.
    #[arg(long, value_name = "FILE", conflicts_with = "lists")]
    pub states: Option<PathBuf>,
    /// Inverse-dynamics method [default: all; rnea with --states].
    #[arg(long, value_enum)]
    pub method: Option<Method>,
    /// Leave out joint friction (viscous and Coulomb); the armature stays, it is part of the rigid model.
    #[arg(long)]
    pub no_friction: bool,
    /// A wrench FX,FY,FZ,MX,MY,MZ (N, N·m) exerted by the environment on the
    /// tool, in world axes, the moment about the tool frame's origin:
    /// τ = τ₀ − Jᵀw.
    #[arg(long, allow_hyphen_values = true, value_name = "LIST", conflicts_with = "states")]
    pub wrench: Option<String>,
}

#[derive(Args)]
pub struct FkArgs {
    pub robot: PathBuf,
    #[command(flatten)]
    pub state: PositionArgs,
}

#[derive(Args)]
pub struct JacobianArgs {
    pub robot: PathBuf,
    #[command(flatten)]
    pub state: PositionArgs,
    /// The frame: "tool", "base", a joint's name (its link frame), or a URDF link or fixed joint (e.g. tool0).
    #[arg(long, default_value = "tool")]
    pub frame: String,
    /// Print J̇(q, q̇), the Jacobian's time derivative, instead: the frame's acceleration is J q̈ + J̇ q̇.
    #[arg(long)]
    pub dot: bool,
    /// Joint velocities for --dot, comma-separated (rad/s or m/s; degrees with --deg) [default: the file's [state], else zeros].
    #[arg(long, allow_hyphen_values = true, value_name = "LIST", requires = "dot")]
    pub qd: Option<String>,
}

#[derive(Args)]
#[command(group = ArgGroup::new("in_degrees").args(["q0", "rpy"]).multiple(true))]
pub struct IkArgs {
    /// Robot file (.toml or .urdf); without it, the built-in seed SCARA.
    pub robot: Option<PathBuf>,
    /// The target position X,Y,Z, m, in the world frame.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,Z",
        required_unless_present = "poses",
        conflicts_with = "poses"
    )]
    pub xyz: Option<String>,
    /// The target orientation as URDF roll-pitch-yaw, fixed axes: R = Rz(Y)·Ry(P)·Rx(R), rad (degrees with --deg).
    #[arg(long, allow_hyphen_values = true, value_name = "R,P,Y", conflicts_with_all = ["quat", "poses", "position_only"])]
    pub rpy: Option<String>,
    /// The target orientation as a unit quaternion, w first (normalised if its norm is within 1e-3 of 1).
    #[arg(long, allow_hyphen_values = true, value_name = "W,X,Y,Z", conflicts_with_all = ["poses", "position_only"])]
    pub quat: Option<String>,
    /// Reach the frame's origin alone, in any orientation.
    #[arg(long)]
    pub position_only: bool,
    /// A CSV of poses, one per row, `-` for standard input: the header names x, y, z (m) and
    /// roll, pitch, yaw (rad) or qw, qx, qy, qz (other columns are ignored). Writes q_<joint>,
    /// success, position_error, rotation_error, iterations and restarts of every pose, as it is solved.
    #[arg(long, value_name = "FILE")]
    pub poses: Option<PathBuf>,
    /// With --poses: the poses are a path, each solved from the previous pose's solution (the first from --q0).
    #[arg(long, requires = "poses", conflicts_with = "xyz")]
    pub path: bool,
    /// The frame to place: "tool", "base", a joint's name (its link frame), or a URDF link or fixed joint.
    #[arg(long, default_value = "tool")]
    pub frame: String,
    /// Where the solve starts, one value per joint, comma-separated (rad or m; degrees with --deg)
    /// [default: the middle of each joint's limits, 0 without limits]; with --all, the solutions are sorted by their distance to it.
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub q0: Option<String>,
    /// Read --rpy and the revolute joints' entries of --q0 in degrees.
    #[arg(long, requires = "in_degrees")]
    pub deg: bool,
    /// Every analytic solution of the tool's pose, one row each, nearest --q0 first (a SCARA,
    /// a 6R arm with a spherical wrist, or one with three parallel axes).
    #[arg(long, conflicts_with_all = ["poses", "max_iterations", "restarts", "timeout", "random_seed"])]
    pub all: bool,
    /// The largest position error of a solution, m.
    #[arg(long, default_value_t = 1e-6, allow_negative_numbers = true, value_name = "M")]
    pub position_tolerance: f64,
    /// The largest rotation error of a solution, rad.
    #[arg(long, default_value_t = 1e-6, allow_negative_numbers = true, value_name = "RAD")]
    pub rotation_tolerance: f64,
    /// Steps of each attempt.
    #[arg(long, default_value_t = 100, allow_negative_numbers = true)]
    pub max_iterations: usize,
    /// Attempts from random joint positions within the limits after the one from --q0.
    #[arg(long, default_value_t = 100, allow_negative_numbers = true)]
    pub restarts: usize,
    /// Seconds one pose's solve may take [default: no limit].
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub timeout: Option<f64>,
    /// Seed of the restarts' random joint positions: a solve is repeatable.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    pub random_seed: u64,
}

/// Which algorithm makes the mass matrix D(q) of `terms`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MassMatrixMethod {
    /// The composite-rigid-body algorithm, O(n²).
    Crba,
    /// Euler-Lagrange (Uicker's 4×4 form), beside the other Lagrange terms.
    Lagrange,
}

#[derive(Args)]
#[command(group = ArgGroup::new("lists").args(["q", "qd"]).multiple(true))]
pub struct TermsArgs {
    pub robot: PathBuf,
    #[command(flatten)]
    pub state: PositionVelocityArgs,
    /// The algorithm of the mass matrix D(q); h, g and C are Euler-Lagrange's.
    #[arg(long, value_enum, default_value_t = MassMatrixMethod::Crba)]
    pub method: MassMatrixMethod,
}

#[derive(Args)]
pub struct CheckArgs {
    pub robot: PathBuf,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Target {
    /// URDF (XML), for ROS, MuJoCo and Pinocchio.
    Urdf,
    /// The TOML robot format (convention = "urdf").
    Toml,
    /// MuJoCo's MJCF (XML): a body per link, a motor per joint, frames as sites.
    Mjcf,
}

#[derive(Args)]
pub struct ConvertArgs {
    pub robot: PathBuf,
    /// Format to write.
    #[arg(long, value_enum)]
    pub to: Target,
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

/// How a forward simulation computes q̈; the same motion to rounding.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ForwardDynamicsName {
    /// The faster for the robot's size, as measured: crba up to 6 joints, aba from 7.
    Auto,
    /// The composite-rigid-body mass matrix and a Cholesky solve.
    Crba,
    /// The articulated-body algorithm.
    Aba,
}

#[derive(Args)]
#[command(group = ArgGroup::new("lists").args(["q", "qd", "qdd"]).multiple(true))]
pub struct SimulateArgs {
    /// Robot file (.toml or .urdf); without it, the built-in seed SCARA and the seed's motion.
    pub robot: Option<PathBuf>,
    /// Simulated time, s [default: the motion's `duration`, else its last time, else 0.25].
    #[arg(long, allow_hyphen_values = true, value_name = "S")]
    pub duration: Option<f64>,
    /// Time step, s: the spacing of the samples, and the step of rk4 and euler.
    #[arg(long, default_value_t = TimeGrid::DEFAULT_DT, allow_hyphen_values = true, value_name = "S")]
    pub dt: f64,
    /// A motion file: TOML (the keys of a [motion] table at the top level) or a CSV of samples
    /// (a header naming t, q_<joint>[, qd_<joint>[, qdd_<joint>]], as simulate -f csv writes it; or
    /// any names over t,q1..qn[,qd1..qdn[,qdd1..qddn]] by position) [default: the robot file's
    /// [motion], else constant acceleration from its [state]].
    #[arg(long, value_name = "FILE")]
    pub motion: Option<PathBuf>,
    /// Integrate forward dynamics under --torque instead of prescribing the motion.
    #[arg(long)]
    pub forward: bool,
    /// With --forward: zero, computed (computed-torque tracking of the motion), or
    /// constant:<one number per joint, comma-separated, N·m or N> [default: zero].
    #[arg(long, requires = "forward", allow_hyphen_values = true, value_name = "INPUT")]
    pub torque: Option<String>,
    #[arg(
        long,
        requires = "torque",
        allow_hyphen_values = true,
        value_name = "GAINS",
        help = format!(
            "Position gains of --torque computed, 1/s²: one number for all joints, or one per joint [default: {}]",
            TorqueSpec::DEFAULT_KP
        )
    )]
    pub kp: Option<String>,
    #[arg(
        long,
        requires = "torque",
        allow_hyphen_values = true,
        value_name = "GAINS",
        help = format!(
            "Velocity gains of --torque computed, 1/s: one number for all joints, or one per joint [default: {}]",
            TorqueSpec::DEFAULT_KD
        )
    )]
    pub kd: Option<String>,
    /// With --forward: the integrator [default: rk4].
    #[arg(long, value_enum, requires = "forward")]
    pub integrator: Option<IntegratorName>,
    /// With --forward: how q̈ is computed [default: auto].
    #[arg(long, value_enum, requires = "forward", value_name = "METHOD")]
    pub forward_dynamics: Option<ForwardDynamicsName>,
    #[arg(
        long,
        requires = "integrator",
        allow_hyphen_values = true,
        value_name = "RTOL",
        help = format!("Relative tolerance of --integrator dopri [default: {:e}]", Integrator::DEFAULT_RTOL)
    )]
    pub rtol: Option<f64>,
    #[arg(
        long,
        requires = "integrator",
        allow_hyphen_values = true,
        value_name = "ATOL",
        help = format!(
            "Absolute tolerance of --integrator dopri (rad or m, and per s) [default: {:e}]",
            Integrator::DEFAULT_ATOL
        )
    )]
    pub atol: Option<f64>,
    /// Prescribed: --q/--qd/--qdd make a constant-acceleration motion. With --forward: the initial
    /// --q/--qd [default: the file's [state], else the motion at t = 0].
    #[command(flatten)]
    pub state: StateArgs,
    /// Leave out joint friction (viscous and Coulomb); the armature stays, it is part of the rigid model.
    #[arg(long)]
    pub no_friction: bool,
    /// A prescribed run's torques: by RNEA alone, or by every method that applies (Euler-Lagrange
    /// and the seed SCARA's closed form beside RNEA) with the largest difference between them
    /// [default: all for the seed's own run (no ROBOT), else rnea].
    #[arg(long, value_enum)]
    pub method: Option<RunMethods>,
    /// Print, instead of the samples, per joint the peak |τ|, RMS τ, peak |q̇|, the power τ·q̇
    /// (peak, mean, RMS), the energy supplied and regenerated, and the share of the joint's effort
    /// and velocity limits; for joints with a drive the motor side (τ/G, G·q̇) against the motor's
    /// rated torque, peak torque and maximum speed; each exceeded figure flagged.
    #[arg(long)]
    pub report: bool,
    /// With --report: also draw each motor's torque against its speed over the run, within its
    /// envelope (rated torque, peak torque, maximum speed), into this file (.svg or .png).
    #[arg(long, value_name = "FILE", requires = "report")]
    pub plot_envelope: Option<PathBuf>,
    /// Also draw the joint torques against time into this file (.svg or .png).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// The plot's layout: every joint on one panel, or one panel per joint [default: together].
    #[arg(long, value_enum, requires = "plot")]
    pub layout: Option<Layout>,
}

/// Which inverse-dynamics methods a prescribed run computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum RunMethods {
    /// Recursive Newton-Euler alone.
    Rnea,
    /// Every method that applies, with the largest difference between them.
    All,
}

impl Command {
    /// The files the command reads, each with what it is, as a message names it
    /// (the files those name, such as a `[motion] file`, are found as they are read).
    pub fn inputs(&self) -> Vec<(&'static str, &std::path::Path)> {
        fn robot(path: &std::path::Path) -> (&'static str, &std::path::Path) {
            ("robot file", path)
        }
        /// The robot file and another input, each if given.
        fn robot_and<'a>(
            path: Option<&'a std::path::Path>,
            what: &'static str,
            other: Option<&'a std::path::Path>,
        ) -> Vec<(&'static str, &'a std::path::Path)> {
            path.into_iter().map(robot).chain(other.map(|p| (what, p))).collect()
        }
        match self {
            Command::Torques(a) => robot_and(a.robot.as_deref(), "--states file", a.states.as_deref()),
            Command::Info(RobotArg { robot: r }) | Command::Check(CheckArgs { robot: r }) => vec![robot(r)],
            Command::Fk(FkArgs { robot: r, .. }) | Command::Jacobian(JacobianArgs { robot: r, .. }) => vec![robot(r)],
            Command::Terms(TermsArgs { robot: r, .. }) | Command::Convert(ConvertArgs { robot: r, .. }) => {
                vec![robot(r)]
            }
            Command::Excite(a) => vec![robot(&a.robot)],
            Command::Ik(a) => robot_and(a.robot.as_deref(), "--poses file", a.poses.as_deref()),
            Command::Simulate(a) => robot_and(a.robot.as_deref(), "--motion file", a.motion.as_deref()),
            Command::Identify(a) => vec![robot(&a.robot), ("recording", a.data.as_path())],
            Command::Codegen(a) => vec![robot(&a.robot)],
        }
    }
}

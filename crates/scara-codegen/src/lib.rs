#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod algorithms;
mod c;
mod emit;
mod graph;
mod rust;
mod structure;

use scara_core::JointType;
use scara_io::LoadedRobot;

pub use graph::Counts;

use crate::emit::Lowered;
use crate::graph::{Graph, Id, Input};
use crate::structure::Structure;

/// The language of the generated code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Language {
    /// C99: `NAME.h` and `NAME.c`, needing only `<math.h>`.
    #[default]
    C,
    /// Rust: `NAME.rs`, a module that needs only `core`.
    Rust,
}

/// The floating-point type of the generated code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Scalar {
    /// `double` / `f64`.
    #[default]
    F64,
    /// `float` / `f32`, for single-precision FPUs (Cortex-M4F, M33).
    F32,
}

/// A function the generator writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Function {
    /// `rnea(q, qd, qdd, tau)`: inverse dynamics.
    Rnea,
    /// `gravity(q, g)`: the torques that hold the robot still at q.
    Gravity,
    /// `mass_matrix(q, M)`: the mass matrix, row-major.
    MassMatrix,
    /// `forward_dynamics(q, qd, tau, qdd)`: q̈ from τ, with a status.
    ForwardDynamics,
    /// `rnea_derivatives(q, qd, qdd, dtau_dq, dtau_dqd)`: ∂τ/∂q and ∂τ/∂q̇, row-major.
    RneaDerivatives,
    /// `fk(q, T)`: the tool's world pose, 4 × 4 row-major.
    Fk,
    /// `jacobian(q, J)`: the tool's world-aligned Jacobian, 6 × dof row-major.
    Jacobian,
}

impl Function {
    /// Every function, in the order the files list them.
    pub const ALL: [Function; 7] = [
        Function::Rnea,
        Function::Gravity,
        Function::MassMatrix,
        Function::ForwardDynamics,
        Function::RneaDerivatives,
        Function::Fk,
        Function::Jacobian,
    ];

    /// The function's name, as `--functions` takes it and the code names it
    /// (after `NAME_` in C).
    pub const fn name(self) -> &'static str {
        match self {
            Function::Rnea => "rnea",
            Function::Gravity => "gravity",
            Function::MassMatrix => "mass_matrix",
            Function::ForwardDynamics => "forward_dynamics",
            Function::RneaDerivatives => "rnea_derivatives",
            Function::Fk => "fk",
            Function::Jacobian => "jacobian",
        }
    }

    /// The function of that name.
    ///
    /// # Errors
    /// [`Error::UnknownFunction`], listing the names there are.
    pub fn from_name(name: &str) -> Result<Self, Error> {
        Function::ALL.into_iter().find(|f| f.name() == name).ok_or_else(|| Error::UnknownFunction {
            name: scara_io::escape_controls(name).into_owned(),
            known: Function::ALL.map(Function::name).join(", "),
        })
    }

    /// The functions of a comma-separated list, each once, in [`Function::ALL`]'s order.
    ///
    /// # Errors
    /// [`Error::UnknownFunction`] for a name that is none; [`Error::NoFunctions`] for an empty list.
    pub fn parse_list(list: &str) -> Result<Vec<Self>, Error> {
        let mut functions = Vec::new();
        for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            let f = Function::from_name(name)?;
            if !functions.contains(&f) {
                functions.push(f);
            }
        }
        if functions.is_empty() {
            return Err(Error::NoFunctions);
        }
        functions.sort();
        Ok(functions)
    }

    /// The input arrays it reads, in the order of its parameters.
    fn inputs(self) -> &'static [Input] {
        match self {
            Function::Rnea | Function::RneaDerivatives => &[Input::Position, Input::Velocity, Input::Acceleration],
            Function::ForwardDynamics => &[Input::Position, Input::Velocity, Input::Torque],
            Function::Gravity | Function::MassMatrix | Function::Fk | Function::Jacobian => &[Input::Position],
        }
    }

    /// Its output arrays, in the order of its parameters.
    fn outputs(self) -> &'static [(&'static str, Shape)] {
        match self {
            Function::Rnea => &[("tau", Shape::Dof)],
            Function::Gravity => &[("g", Shape::Dof)],
            Function::MassMatrix => &[("M", Shape::Square)],
            Function::ForwardDynamics => &[("qdd", Shape::Dof)],
            Function::RneaDerivatives => &[("dtau_dq", Shape::Square), ("dtau_dqd", Shape::Square)],
            Function::Fk => &[("T", Shape::Pose)],
            Function::Jacobian => &[("J", Shape::Jacobian)],
        }
    }

    /// What it computes, for the comment above it.
    fn description(self) -> &'static str {
        match self {
            Function::Rnea => {
                "Inverse dynamics by Recursive Newton-Euler: the joint torques tau that give\n\
                 the accelerations qdd at (q, qd), gravity, armature and drives included,\n\
                 friction as generated."
            }
            Function::Gravity => "The joint torques g that hold the robot still at q against gravity: rnea(q, 0, 0).",
            Function::MassMatrix => {
                "The mass matrix M(q), armature on the diagonal, row-major:\n\
                 M[DOF * i + k], by the composite-rigid-body algorithm."
            }
            Function::ForwardDynamics => {
                "Forward dynamics: qdd from the joint torques tau at (q, qd), solving\n\
                 M(q) qdd = tau - rnea(q, qd, 0) by an unrolled L D L^T factorisation.\n\
                 Fails, qdd untouched, when M(q) is not positive definite."
            }
            Function::RneaDerivatives => {
                "The derivatives of rnea at (q, qd, qdd), row-major: dtau_dq[DOF * i + j] is\n\
                 d tau_i / d q_j, dtau_dqd[DOF * i + j] is d tau_i / d qd_j (Coulomb\n\
                 friction, a step at qd = 0, counts as constant on either side)."
            }
            Function::Fk => {
                "The tool's pose in the world frame at q: a 4 x 4 homogeneous transform,\n\
                 row-major, T[4 * row + column], translation in m."
            }
            Function::Jacobian => {
                "The tool's geometric Jacobian at q, world-aligned, 6 x DOF row-major,\n\
                 J[DOF * row + joint]: rows 0-2 map qd to the linear velocity of the tool's\n\
                 origin, rows 3-5 to its angular velocity, both in world axes."
            }
        }
    }
}

/// The length of an output array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Shape {
    /// One entry per joint.
    Dof,
    /// dof × dof.
    Square,
    /// 4 × 4.
    Pose,
    /// 6 × dof.
    Jacobian,
}

impl Shape {
    /// The length for `dof` joints.
    fn len(self, dof: usize) -> usize {
        match self {
            Shape::Dof => dof,
            Shape::Square => dof * dof,
            Shape::Pose => 16,
            Shape::Jacobian => 6 * dof,
        }
    }

    /// The length in terms of the name `dof` of the joint count (the C macro, the Rust const).
    fn written(self, dof: &str) -> String {
        match self {
            Shape::Dof => dof.to_string(),
            Shape::Square => format!("{dof} * {dof}"),
            Shape::Pose => "16".to_string(),
            Shape::Jacobian => format!("6 * {dof}"),
        }
    }
}

/// What the generator writes.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// C or Rust.
    pub language: Language,
    /// The base of the file names and (in C) the prefix of every name: a
    /// C identifier ([`check_name`]).
    pub name: String,
    /// f64 or f32.
    pub scalar: Scalar,
    /// The functions to write.
    pub functions: Vec<Function>,
    /// Whether τ includes the joints' and drives' friction (as the core's
    /// `Friction::Included`, the default).
    pub friction: bool,
}

impl Options {
    /// Every function, in f64 with friction, named `name`.
    pub fn new(language: Language, name: impl Into<String>) -> Self {
        Options { language, name: name.into(), scalar: Scalar::F64, functions: Function::ALL.to_vec(), friction: true }
    }
}

/// A file the generator wrote: its name (in the output folder) and text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// `NAME.h`, `NAME.c` or `NAME.rs`.
    pub name: String,
    /// Its contents.
    pub text: String,
}

/// What the generator refuses.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A function name that is none of [`Function::ALL`].
    #[error("unknown function `{name}` (the functions are {known})")]
    UnknownFunction {
        /// The name given.
        name: String,
        /// The names there are, comma-separated.
        known: String,
    },
    /// An empty list of functions.
    #[error("no function to generate (the functions are {})", Function::ALL.map(Function::name).join(", "))]
    NoFunctions,
    /// A name that cannot name the generated code.
    #[error("`{name}` cannot name generated code: {why}")]
    InvalidName {
        /// The name given, control characters escaped.
        name: String,
        /// Why not.
        why: &'static str,
    },
    /// A robot past what the generator unrolls.
    #[error("the robot has {dof} joints: code is generated for robots of at most {MAX_DOF}")]
    TooManyJoints {
        /// Its joints.
        dof: usize,
    },
}

/// The most joints a robot may have for its code to be generated: forward
/// dynamics unrolls an O(dof³) factorisation, and at 64 joints a function
/// is already some 10⁵ lines.
pub const MAX_DOF: usize = 64;

/// Rust's keywords, which cannot name a module (`mod type;`).
const RUST_KEYWORDS: [&str; 51] = [
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern", "false", "fn",
    "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self", "Self",
    "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where", "while", "abstract", "become",
    "box", "do", "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try",
];

/// The longest name taken: C99 keeps 63 significant characters of an internal name.
pub const NAME_LENGTH: usize = 40;

/// Checks that `name` can name generated code in `language`: a C
/// identifier (ASCII letters, digits and `_`, not starting with a digit),
/// at most [`NAME_LENGTH`] characters, and for Rust no keyword.
///
/// # Errors
/// [`Error::InvalidName`] saying why not.
pub fn check_name(name: &str, language: Language) -> Result<(), Error> {
    let invalid = |why| Err(Error::InvalidName { name: scara_io::escape_controls(name).into_owned(), why });
    let Some(first) = name.chars().next() else { return invalid("it is empty") };
    if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return invalid("a name is ASCII letters, digits and `_` only (a C identifier)");
    }
    if first.is_ascii_digit() {
        return invalid("a name starts with a letter or `_`, not a digit (a C identifier)");
    }
    if name.len() > NAME_LENGTH {
        return invalid("a name has at most 40 characters");
    }
    if language == Language::Rust && RUST_KEYWORDS.contains(&name) {
        return invalid("it is a Rust keyword, which cannot name a module");
    }
    Ok(())
}

/// A name for the code of the robot named `robot_name`: its letters and
/// digits in lower case, other characters as `_`, `robot` if nothing is left.
pub fn default_name(robot_name: &str) -> String {
    let mut name = String::new();
    for c in robot_name.chars() {
        if c.is_ascii_alphanumeric() {
            name.push(c.to_ascii_lowercase());
        } else if !name.ends_with('_') && !name.is_empty() {
            name.push('_');
        }
    }
    let mut name = name.trim_end_matches('_').to_string();
    name.truncate(NAME_LENGTH);
    let name = name.trim_end_matches('_');
    if name.is_empty() {
        return "robot".into();
    }
    if name.starts_with(|c: char| c.is_ascii_digit()) || RUST_KEYWORDS.contains(&name) {
        return format!("robot_{name}").chars().take(NAME_LENGTH).collect();
    }
    name.to_string()
}

/// One generated function, built and lowered.
struct Built {
    graph: Graph,
    outputs: Vec<Id>,
    /// Values that must be positive for the outputs to be written.
    positive: Vec<Id>,
}

fn build(function: Function, s: &Structure) -> Built {
    let mut g = Graph::new();
    let dof = s.dof();
    let q = algorithms::inputs(&mut g, Input::Position, dof);
    let mut positive = Vec::new();
    let outputs = match function {
        Function::Rnea => {
            let qd = algorithms::inputs(&mut g, Input::Velocity, dof);
            let qdd = algorithms::inputs(&mut g, Input::Acceleration, dof);
            algorithms::rnea(&mut g, s, &q, &qd, &qdd)
        }
        Function::Gravity => {
            let zeros = vec![g.zero(); dof];
            algorithms::rnea(&mut g, s, &q, &zeros, &zeros)
        }
        Function::MassMatrix => algorithms::mass_matrix(&mut g, s, &q),
        Function::ForwardDynamics => {
            let qd = algorithms::inputs(&mut g, Input::Velocity, dof);
            let tau = algorithms::inputs(&mut g, Input::Torque, dof);
            let (qdd, pivots) = algorithms::forward_dynamics(&mut g, s, &q, &qd, &tau);
            positive = pivots;
            qdd
        }
        Function::RneaDerivatives => {
            let qd = algorithms::inputs(&mut g, Input::Velocity, dof);
            let qdd = algorithms::inputs(&mut g, Input::Acceleration, dof);
            let tau = algorithms::rnea(&mut g, s, &q, &qd, &qdd);
            let mut by_q = vec![g.zero(); dof * dof];
            let mut by_qd = vec![g.zero(); dof * dof];
            for (variables, out, what) in [(&q, &mut by_q, "q"), (&qd, &mut by_qd, "qd")] {
                for (j, &x) in variables.iter().enumerate() {
                    g.section(format!("derivatives with respect to {what}[{j}]"));
                    let column = g.derivative(&tau, x);
                    for (i, d) in column.into_iter().enumerate() {
                        out[i * dof + j] = d;
                    }
                }
            }
            by_q.extend(by_qd);
            by_q
        }
        Function::Fk => algorithms::forward_kinematics(&mut g, s, &q),
        Function::Jacobian => algorithms::jacobian(&mut g, s, &q),
    };
    Built { graph: g, outputs, positive }
}

impl Built {
    fn counts(&self) -> Counts {
        self.graph.counts(&self.graph.live(self.outputs.iter().chain(&self.positive).copied()))
    }
}

/// Each entry of a function's outputs, laid end to end in `expressions`:
/// the array's name, the index in it and the expression.
pub(crate) fn output_entries<'a>(
    function: Function,
    dof: usize,
    expressions: &'a [String],
) -> impl Iterator<Item = (&'static str, usize, &'a str)> {
    function
        .outputs()
        .iter()
        .flat_map(move |(name, shape)| (0..shape.len(dof)).map(move |i| (*name, i)))
        .zip(expressions)
        .map(|((name, i), e)| (name, i, e.as_str()))
}

/// What a language's writer is given: the robot's names and each function lowered.
pub(crate) struct Source<'a> {
    pub options: &'a Options,
    pub robot_name: &'a str,
    pub joints: Vec<(String, JointType)>,
    pub is_chain: bool,
    pub functions: Vec<(Function, Lowered)>,
}

impl Source<'_> {
    /// The comment lines that describe the robot, its joints and their units.
    pub(crate) fn preamble(&self) -> Vec<String> {
        let mut lines = vec![
            format!(
                "Generated by scara-codegen {} from the robot \"{}\": do not edit.",
                env!("CARGO_PKG_VERSION"),
                scara_io::escape_controls(self.robot_name)
            ),
            format!(
                "{}, {}{} joints; gravity, base, tool, payload and drives as its file gives them{}.",
                if self.options.scalar == Scalar::F32 { "f32" } else { "f64" },
                if self.is_chain { "a chain of " } else { "a tree of " },
                self.joints.len(),
                if self.options.friction { ", friction included" } else { ", friction left out" }
            ),
            String::new(),
            "Joints, in the order of every array (q, qd, qdd, tau):".into(),
        ];
        for (i, (name, kind)) in self.joints.iter().enumerate() {
            let (position, effort) = match kind {
                JointType::Revolute => ("rad", "N*m"),
                JointType::Prismatic => ("m", "N"),
            };
            lines.push(format!(
                "  {i:>2}  {:<16} {:<9}  q in {position}, qd in {position}/s, qdd in {position}/s^2, tau in {effort}",
                format!("\"{}\"", scara_io::escape_controls(name)),
                scara_io::joint_type_name(*kind)
            ));
        }
        lines
    }
}

/// The code of `options.functions` specialised to the robot: `NAME.h` and
/// `NAME.c`, or `NAME.rs`. The same robot and options give the same bytes.
///
/// # Errors
/// [`Error::InvalidName`] for a name that is not a C identifier,
/// [`Error::NoFunctions`] for no functions, [`Error::TooManyJoints`] past [`MAX_DOF`].
///
/// # Example
///
/// ```
/// use std::path::Path;
/// use scara_codegen::{generate, Language, Options};
///
/// // What a firmware crate's build.rs does with its robot file.
/// let robot = scara_io::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
/// let files = generate(&robot, &Options::new(Language::Rust, "scara"))?;
/// assert_eq!(files[0].name, "scara.rs");
/// assert!(files[0].text.contains("pub const DOF: usize = 3;"));
/// // let out = std::path::PathBuf::from(std::env::var("OUT_DIR")?);
/// // std::fs::write(out.join(&files[0].name), &files[0].text)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn generate(robot: &LoadedRobot, options: &Options) -> Result<Vec<GeneratedFile>, Error> {
    check_name(&options.name, options.language)?;
    if options.functions.is_empty() {
        return Err(Error::NoFunctions);
    }
    let dof = robot.robot.dof();
    if dof > MAX_DOF {
        return Err(Error::TooManyJoints { dof });
    }
    let s = Structure::of(robot, options.friction);
    let syntax: &dyn emit::Syntax = match options.language {
        Language::C => &c::Syntax(options.scalar),
        Language::Rust => &rust::Syntax(options.scalar),
    };
    let mut functions = options.functions.clone();
    functions.sort();
    functions.dedup();
    let functions = functions
        .into_iter()
        .map(|f| {
            let built = build(f, &s);
            (f, emit::lower(&built.graph, &built.outputs, &built.positive, syntax))
        })
        .collect();
    let joints = s.bodies.iter().map(|b| (b.name.clone(), b.kind)).collect();
    let source = Source { options, robot_name: &robot.name, joints, is_chain: s.is_chain(), functions };
    Ok(match options.language {
        Language::C => c::files(&source),
        Language::Rust => vec![rust::file(&source)],
    })
}

/// The operations each of `functions` takes, generated for the robot
/// (`friction` as [`Options::friction`]): the figures behind the claim
/// that generated code does less than a loop over links.
///
/// # Errors
/// [`Error::TooManyJoints`] past [`MAX_DOF`].
pub fn operation_counts(
    robot: &LoadedRobot,
    functions: &[Function],
    friction: bool,
) -> Result<Vec<(Function, Counts)>, Error> {
    let dof = robot.robot.dof();
    if dof > MAX_DOF {
        return Err(Error::TooManyJoints { dof });
    }
    let s = Structure::of(robot, friction);
    Ok(functions.iter().map(|&f| (f, build(f, &s).counts())).collect())
}

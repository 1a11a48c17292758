//! What the generator is asked for: the language, the scalar type, the
//! functions and the name, and what it refuses.

use crate::graph::Input;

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
    /// [`Error::UnknownFunction`] for a name that is none; [`Error::NoFunctions`]
    /// for an empty list; [`Error::EmptyEntry`] for nothing between two commas
    /// or after the last (`rnea,,fk`: a slip, as the command line's lists take it).
    pub fn parse_list(list: &str) -> Result<Vec<Self>, Error> {
        if list.trim().is_empty() {
            return Err(Error::NoFunctions);
        }
        Function::from_names(list.split(','))
    }

    /// The functions of some names, each once, in [`Function::ALL`]'s order,
    /// each name read without the spaces around it.
    ///
    /// # Errors
    /// [`Error::UnknownFunction`] for a name that is none; [`Error::NoFunctions`]
    /// for no names; [`Error::EmptyEntry`] for an empty one.
    pub fn from_names<'a>(names: impl IntoIterator<Item = &'a str>) -> Result<Vec<Self>, Error> {
        let mut functions = Vec::new();
        for name in names.into_iter().map(str::trim) {
            if name.is_empty() {
                return Err(Error::EmptyEntry);
            }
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
    pub(crate) fn inputs(self) -> &'static [Input] {
        match self {
            Function::Rnea | Function::RneaDerivatives => &[Input::Position, Input::Velocity, Input::Acceleration],
            Function::ForwardDynamics => &[Input::Position, Input::Velocity, Input::Torque],
            Function::Gravity | Function::MassMatrix | Function::Fk | Function::Jacobian => &[Input::Position],
        }
    }

    /// Its output arrays, in the order of its parameters.
    pub(crate) fn outputs(self) -> &'static [(&'static str, Shape)] {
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
    pub(crate) fn description(self) -> &'static str {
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
pub(crate) enum Shape {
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
    pub(crate) fn len(self, dof: usize) -> usize {
        match self {
            Shape::Dof => dof,
            Shape::Square => dof * dof,
            Shape::Pose => 16,
            Shape::Jacobian => 6 * dof,
        }
    }

    /// The length in terms of the name `dof` of the joint count (the C macro, the Rust const).
    pub(crate) fn written(self, dof: &str) -> String {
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
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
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
    /// A list of functions with an empty name in it (nothing between two
    /// commas of a comma-separated one).
    #[error("an empty entry where a function's name should be (expected names such as rnea, mass_matrix)")]
    EmptyEntry,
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
    /// A number of the robot, or one the generator multiplied out, that
    /// f32 cannot hold.
    #[error(
        "the robot's numbers exceed f32: {} needs the constant {value:e}, beyond f32's largest, 3.4e38 (generate f64 code, or leave the function out)",
        function.name()
    )]
    BeyondF32 {
        /// The function that needs it.
        function: Function,
        /// The number.
        value: f64,
    },
    /// A robot past what the generator unrolls.
    #[error("the robot has {dof} joints: code is generated for robots of at most {MAX_DOF}")]
    TooManyJoints {
        /// Its joints.
        dof: usize,
    },
}

/// The most joints a robot may have for its code to be generated: forward
/// dynamics unrolls an O(dof³) factorisation and the derivatives O(dof²)
/// passes, and at 64 joints their C is already 3 MB and 17 MB.
pub const MAX_DOF: usize = 64;

/// Rust's keywords, which cannot name a module (`mod type;`), with `gen`,
/// reserved from the 2024 edition.
const RUST_KEYWORDS: [&str; 52] = [
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern", "false", "fn",
    "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self", "Self",
    "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where", "while", "abstract", "become",
    "box", "do", "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// The names Windows keeps for devices, with or without an extension
/// (`con.h` is the console): no file can have them there.
fn windows_device(name: &str) -> bool {
    let numbered = |prefix: &str| {
        name.len() == 4 && name[..3].eq_ignore_ascii_case(prefix) && name[3..].chars().all(|c| matches!(c, '1'..='9'))
    };
    ["con", "prn", "aux", "nul"].iter().any(|device| name.eq_ignore_ascii_case(device))
        || numbered("com")
        || numbered("lpt")
}

/// The longest name taken: C99 keeps 63 significant characters of an internal name.
pub const NAME_LENGTH: usize = 40;

/// Checks that `name` can name generated code in `language`: a C
/// identifier (ASCII letters, digits and `_`, not starting with a digit),
/// at most [`NAME_LENGTH`] characters, no name Windows keeps for a device
/// (`con`, `nul`, `com1`, …), and for Rust no keyword and not `_` alone.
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
    if windows_device(name) {
        return invalid("Windows keeps it for a device, so no file there can have it");
    }
    if language == Language::Rust && RUST_KEYWORDS.contains(&name) {
        return invalid("it is a Rust keyword, which cannot name a module");
    }
    if language == Language::Rust && name == "_" {
        return invalid("`_` alone is no Rust identifier, so it cannot name a module");
    }
    Ok(())
}

/// A name for the code of the robot named `robot_name`: its letters and
/// digits in lower case, other characters as `_`, `robot` if nothing is left,
/// and `robot_` before one that would start with a digit, be a Rust keyword
/// or a Windows device.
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
    // Letters, digits and `_` at most 40 long: what `check_name` can still
    // refuse is a leading digit, a keyword or a device's name.
    if check_name(name, Language::Rust).is_err() {
        return format!("robot_{name}").chars().take(NAME_LENGTH).collect();
    }
    name.to_string()
}

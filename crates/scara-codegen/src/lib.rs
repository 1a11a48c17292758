#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod algorithms;
mod c;
mod derivatives;
mod emit;
mod graph;
mod options;
mod rust;
mod source;
mod structure;
mod trig;

use scara_io::LoadedRobot;

pub use graph::Counts;
pub use options::{
    check_name, default_name, Error, Function, GeneratedFile, Language, Options, Scalar, MAX_DOF, NAME_LENGTH,
};

use crate::graph::{Graph, Id, Input};
use crate::source::Source;
use crate::structure::Structure;

/// One generated function, built and lowered.
struct Built {
    graph: Graph,
    outputs: Vec<Id>,
    /// Values that must be positive for the outputs to be written.
    positive: Vec<Id>,
}

/// `function` built for the robot, folded and shared unless `verbatim`.
fn build(function: Function, s: &Structure, verbatim: bool) -> Built {
    let mut g = if verbatim { Graph::verbatim() } else { Graph::new() };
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
            derivatives::rnea_derivatives(&mut g, s, &q, &qd, &qdd)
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

/// The code of `options.functions` specialised to the robot: `NAME.h` and
/// `NAME.c`, or `NAME.rs`. The same robot and options give the same bytes.
///
/// # Errors
/// [`Error::InvalidName`] for a name that is not a C identifier,
/// [`Error::NoFunctions`] for no functions, [`Error::TooManyJoints`] past
/// [`MAX_DOF`], [`Error::BeyondF32`] for f32 code of numbers f32 cannot hold.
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
        Language::C => &c::Syntax(options.scalar, &options.name),
        Language::Rust => &rust::Syntax(options.scalar),
    };
    let mut functions = options.functions.clone();
    functions.sort();
    functions.dedup();
    let functions = functions
        .into_iter()
        .map(|f| {
            let built = build(f, &s, false);
            if options.scalar == Scalar::F32 {
                let live = built.graph.live(built.outputs.iter().chain(&built.positive).copied());
                let beyond = built.graph.constants(&live).find(|v| v.is_finite() && v.abs() > f64::from(f32::MAX));
                if let Some(value) = beyond {
                    return Err(Error::BeyondF32 { function: f, value });
                }
            }
            Ok((f, emit::lower(&built.graph, &built.outputs, &built.positive, syntax)))
        })
        .collect::<Result<_, Error>>()?;
    let joints = s.bodies.iter().map(|b| (b.name.clone(), b.kind)).collect();
    let source = Source { options, robot_name: &robot.name, joints, is_chain: s.is_chain(), functions };
    Ok(match options.language {
        Language::C => c::files(&source),
        Language::Rust => vec![rust::file(&source)],
    })
}

/// The operations of one generated function, and of the same recursion
/// unrolled with nothing folded or shared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Operations {
    /// The function.
    pub function: Function,
    /// What the generated code computes.
    pub generated: Counts,
    /// What the same unrolled recursion computes with no constant folded
    /// and no value shared (sin and cos still once per joint): about what
    /// a loop over links does, which the library's generic code improves
    /// on only where it special-cases a form (twists of 0, ±90° and 180°,
    /// diagonal inertias).
    pub unfolded: Counts,
}

/// The operations each of `functions` takes, generated for the robot
/// (`friction` as [`Options::friction`]), beside the unfolded recursion's:
/// the figures behind the claim that generated code does less than a loop
/// over links.
///
/// # Errors
/// [`Error::TooManyJoints`] past [`MAX_DOF`].
pub fn operation_counts(robot: &LoadedRobot, functions: &[Function], friction: bool) -> Result<Vec<Operations>, Error> {
    let dof = robot.robot.dof();
    if dof > MAX_DOF {
        return Err(Error::TooManyJoints { dof });
    }
    let s = Structure::of(robot, friction);
    Ok(functions
        .iter()
        .map(|&function| Operations {
            function,
            generated: build(function, &s, false).counts(),
            unfolded: build(function, &s, true).counts(),
        })
        .collect())
}

/// Joints whose constant placement turns by a rounded multiple of 90°
/// (1.5708 for π/2): within a milliradian of quarter turns about the
/// axes, but not within rounding, so that the generated code multiplies by
/// their sines and cosines (for 1.5708, 3.7·10⁻⁶ and 0.99999999999) where
/// exact quarter turns would fold to nothing. The code computes the robot
/// as given; if quarter turns are meant, the file can say so in full
/// (1.5707963267948966), and the figures here say what that saves.
#[derive(Clone, Debug, PartialEq)]
pub struct NearQuarterTurns {
    /// Each such joint's name, and the angle (rad) between its rotation and the quarter turns.
    pub joints: Vec<(String, f64)>,
    /// Each function asked for: its operations as given, and with those turns exact.
    pub operations: Vec<(Function, usize, usize)>,
}

impl NearQuarterTurns {
    /// The advice, in one sentence, naming the joints and what exact turns save.
    pub fn message(&self) -> String {
        let names: Vec<String> =
            self.joints.iter().map(|(name, _)| format!("\"{}\"", scara_io::escape_controls(name))).collect();
        let largest = self.joints.iter().map(|&(_, angle)| angle).fold(0.0, f64::max);
        let (origins, turn) = match names.len() {
            1 => ("origin of joint", "turns"),
            _ => ("origins of joints", "turn"),
        };
        let saved: Vec<String> = self
            .operations
            .iter()
            .filter(|&&(_, given, exact)| exact < given)
            .map(|&(function, given, exact)| format!("{} {exact} instead of {given}", function.name()))
            .collect();
        let fold = if saved.is_empty() {
            String::new()
        } else {
            format!(", and the functions would take {} operations", saved.join(", "))
        };
        format!(
            "the {origins} {} {turn} within {largest:.1e} rad of a multiple of 90° but not to \
             rounding: the generated code computes with the turns as given; if quarter turns are \
             meant, write them in full (π/2 is 1.5707963267948966){fold}",
            names.join(", ")
        )
    }
}

/// The joints whose placement turns by rounded quarter turns (see
/// [`NearQuarterTurns`]), with the operations of `functions` as given and
/// with the turns exact (`friction` as [`Options::friction`]); None where
/// no joint's does, or past [`MAX_DOF`] joints.
///
/// # Example
///
/// ```
/// use std::path::Path;
/// use scara_codegen::{near_quarter_turns, Function};
///
/// // The seed SCARA's twist of 180° is exact.
/// let robot = scara_io::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
/// assert_eq!(near_quarter_turns(&robot, &[Function::MassMatrix], true), None);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn near_quarter_turns(robot: &LoadedRobot, functions: &[Function], friction: bool) -> Option<NearQuarterTurns> {
    if robot.robot.dof() > MAX_DOF {
        return None;
    }
    let s = Structure::of(robot, friction);
    let (exact, near) = s.with_exact_quarter_turns();
    if near.is_empty() {
        return None;
    }
    let total = |function: Function, s: &Structure| build(function, s, false).counts().total();
    let mut functions = functions.to_vec();
    functions.sort();
    functions.dedup();
    Some(NearQuarterTurns {
        joints: near.into_iter().map(|(i, angle)| (s.bodies[i].name.clone(), angle)).collect(),
        operations: functions.into_iter().map(|f| (f, total(f, &s), total(f, &exact))).collect(),
    })
}

//! The robot and the joint state a command works on: the file or the
//! built-in seed, and vectors from the command line or the file's `[state]`.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use scara_core::nalgebra::Vector3;
use scara_core::{JointType, Link, Quantity};
use scara_io::{escape_controls, JointState, LoadOptions, LoadedMotion, LoadedRobot, SourceFormat};

use crate::args::{RobotOptions, StateArgs};
use crate::failure::{finite, Failure};

/// How robots are loaded in this run: the command line's `--strict`,
/// `--tool` and `--payload`, set once by `main`.
static OPTIONS: OnceLock<(LoadOptions, Option<Link>)> = OnceLock::new();

/// The files this run writes (`-o`, `--plot`), each with its flag: no file
/// a robot or motion file names may be one of them.
static OUTPUTS: OnceLock<Vec<(&'static str, PathBuf)>> = OnceLock::new();

/// Reads `--strict`, `--tool` and `--payload` for every robot this run
/// loads, and the files it writes, `outputs`.
pub fn configure(options: &RobotOptions, outputs: Vec<(&'static str, PathBuf)>) -> Result<(), Failure> {
    let payload = options.payload.as_deref().map(parse_payload).transpose()?;
    let load = LoadOptions { strict: options.strict, tool: options.tool.clone() };
    let _ = OPTIONS.set((load, payload));
    let _ = OUTPUTS.set(outputs);
    Ok(())
}

/// Refuses a motion whose samples file is one of this run's outputs, before
/// anything is computed from it ([`crate::destination::not_an_input`]).
pub fn not_an_output(motion: Option<&LoadedMotion>) -> Result<(), Failure> {
    let Some(file) = motion.and_then(|m| m.samples_file.as_deref()) else { return Ok(()) };
    for (flag, output) in OUTPUTS.get().map_or(&[][..], Vec::as_slice) {
        crate::destination::not_an_input(flag, Some(output), &[("samples file of the motion", file)])?;
    }
    Ok(())
}

/// `MASS` or `MASS@X,Y,Z`: a point mass (kg) at X, Y, Z (m) in the tool frame.
fn parse_payload(text: &str) -> Result<Link, Failure> {
    let usage = |why: String| {
        Failure::Usage(format!("--payload {}: {why} (expected MASS in kg, or MASS@X,Y,Z in m)", escape_controls(text)))
    };
    let (mass, at) = text.split_once('@').unwrap_or((text, "0,0,0"));
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|x| x.is_finite());
    let mass = number(mass).ok_or_else(|| usage(format!("`{}` is not a finite number", escape_controls(mass))))?;
    let com: Vec<f64> = at
        .split(',')
        .map(number)
        .collect::<Option<_>>()
        .ok_or_else(|| usage("the centre of mass is not three finite numbers".into()))?;
    let [x, y, z] = com[..] else { return Err(usage(format!("the centre of mass has {} numbers, not 3", com.len()))) };
    Ok(Link::point_mass(mass, Vector3::new(x, y, z)))
}

/// The options of this run, the defaults where `configure` did not run.
fn options() -> &'static (LoadOptions, Option<Link>) {
    OPTIONS.get_or_init(|| (LoadOptions::default(), None))
}

/// The robot file at `path`, loaded as the command line says; inertias no
/// rigid body has are warned of on stderr here, once, whatever the command
/// (but `check` and `info`, which report them: see [`load_reported`]).
pub fn load(path: &Path) -> Result<LoadedRobot, Failure> {
    let loaded = load_reported(path)?;
    for w in &loaded.physical_warnings {
        eprintln!("warning: {w}");
    }
    Ok(loaded)
}

/// [`load`] for a command whose report carries `physical_warnings` itself.
pub fn load_reported(path: &Path) -> Result<LoadedRobot, Failure> {
    let (load, payload) = options();
    let loaded = scara_io::load_with(path, SourceFormat::from_path(path), load)?;
    not_an_output(loaded.motion.as_ref())?;
    with_payload(loaded, payload)
}

/// The robot with the command line's payload, if it gives one.
fn with_payload(mut loaded: LoadedRobot, payload: &Option<Link>) -> Result<LoadedRobot, Failure> {
    if let Some(p) = payload {
        loaded.robot = loaded
            .robot
            .clone()
            .with_payload(*p)
            .map_err(|e| Failure::Usage(format!("--payload: {}", loaded.describe(&e))))?;
    }
    Ok(loaded)
}

/// The robot file at `path`, or without one the built-in seed SCARA at its state, with its motion.
pub fn load_or_seed(path: Option<&Path>) -> Result<LoadedRobot, Failure> {
    match path {
        Some(path) => load(path),
        None => {
            let (load, payload) = options();
            if let Some(tool) = &load.tool {
                return Err(Failure::Usage(format!(
                    "--tool {}: the built-in seed SCARA has no named frames; give a robot file",
                    escape_controls(tool)
                )));
            }
            with_payload(scara_run::builtin::seed_scara(), payload)
        }
    }
}

/// A comma-separated list of `K` finite numbers given with `--flag`, whose
/// form (`FX,FY,FZ,MX,MY,MZ (N, N·m)`) the message names.
pub fn numbers<const K: usize>(flag: &str, text: &str, form: &str) -> Result<[f64; K], Failure> {
    let refused = |why: String| Failure::Usage(format!("--{flag} {}: {why} (expected {form})", escape_controls(text)));
    let mut values = Vec::with_capacity(K);
    for item in text.split(',').map(str::trim) {
        match item.parse::<f64>() {
            Ok(x) if x.is_finite() => values.push(x),
            _ => return Err(refused(format!("`{}` is not a finite number", escape_controls(item)))),
        }
    }
    let count = values.len();
    values.try_into().map_err(|_| refused(format!("{count} number{}, not {K}", if count == 1 { "" } else { "s" })))
}

/// A comma-separated list of one number per joint, revolute entries in degrees when `deg`.
pub fn parse_list(flag: &str, text: &str, loaded: &LoadedRobot, deg: bool) -> Result<Vec<f64>, Failure> {
    // Commas between the numbers (spaces too); an empty entry, as in `1,,2`, is a slip, not nothing.
    if text.split(',').any(|part| part.trim().is_empty()) && !text.trim().is_empty() {
        return Err(Failure::Usage(format!(
            "--{flag} {}: an empty entry between commas (expected a comma-separated list such as 0,0.5,1)",
            escape_controls(text)
        )));
    }
    let items: Vec<&str> = text.split([',', ' ']).map(str::trim).filter(|s| !s.is_empty()).collect();
    let mut values = Vec::with_capacity(items.len());
    for item in &items {
        match item.parse::<f64>() {
            Ok(x) if x.is_finite() => values.push(x),
            Ok(_) => {
                return Err(Failure::Usage(format!("--{flag}: `{}` is not a finite number", escape_controls(item))))
            }
            Err(_) => {
                return Err(Failure::Usage(format!(
                    "--{flag}: `{}` is not a number (expected a comma-separated list such as 0,0.5,1)",
                    escape_controls(item)
                )))
            }
        }
    }
    let dof = loaded.robot.dof();
    if values.len() != dof {
        return Err(Failure::Usage(format!(
            "--{flag} has {} value{}, but robot \"{}\" has {dof} joints ({})",
            values.len(),
            if values.len() == 1 { "" } else { "s" },
            loaded.name,
            loaded.joint_names.join(", ")
        )));
    }
    if deg {
        for (v, j) in values.iter_mut().zip(loaded.robot.joints()) {
            if j.kind == JointType::Revolute {
                *v = v.to_radians();
            }
        }
    }
    Ok(values)
}

/// One state vector: from the command line, else the file's `[state]`, else zeros (with a warning).
pub fn vector(
    loaded: &LoadedRobot,
    flag: &str,
    given: &Option<String>,
    deg: bool,
    warnings: &mut Vec<String>,
) -> Result<Vec<f64>, Failure> {
    let from_file = loaded.state.as_ref().map(|s| match flag {
        "q" => s.q.clone(),
        "qd" => s.qd.clone(),
        _ => s.qdd.clone(),
    });
    match (given, from_file) {
        (Some(text), _) => parse_list(flag, text, loaded, deg),
        (None, Some(v)) => {
            // The file's [state] is checked where it is read; checked here too, at the boundary.
            let quantity = match flag {
                "q" => Quantity::Position,
                "qd" => Quantity::Velocity,
                _ => Quantity::Acceleration,
            };
            finite(loaded, quantity, &v)?;
            Ok(v)
        }
        (None, None) => {
            // One warning for all the vectors left at zero.
            let prefix = "the robot file has no [state] and the command line gives no";
            match warnings.iter_mut().find(|w| w.starts_with(prefix)) {
                Some(w) => *w = w.replace(": using zeros", &format!(", --{flag}: using zeros")),
                None => warnings.push(format!("{prefix} --{flag}: using zeros")),
            }
            Ok(vec![0.0; loaded.robot.dof()])
        }
    }
}

/// The state q, q̇, q̈.
pub fn state(loaded: &LoadedRobot, args: &StateArgs, warnings: &mut Vec<String>) -> Result<JointState, Failure> {
    Ok(JointState {
        q: vector(loaded, "q", &args.q, args.deg, warnings)?,
        qd: vector(loaded, "qd", &args.qd, args.deg, warnings)?,
        qdd: vector(loaded, "qdd", &args.qdd, args.deg, warnings)?,
    })
}

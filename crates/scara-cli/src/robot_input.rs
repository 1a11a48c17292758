//! The robot and the joint state a command works on: the file or the
//! built-in seed, and vectors from the command line or the file's `[state]`.

use std::path::Path;

use scara_core::{JointType, Quantity};
use scara_io::{escape_controls, JointState, LoadedRobot};

use crate::args::StateArgs;
use crate::failure::{finite, Failure};

/// The robot file at `path`; inertias no rigid body has are warned of on
/// stderr here, once, whatever the command.
pub fn load(path: &Path) -> Result<LoadedRobot, Failure> {
    let loaded = scara_io::load(path)?;
    for w in &loaded.physical_warnings {
        eprintln!("warning: {w}");
    }
    Ok(loaded)
}

/// The robot file at `path`, or without one the built-in seed SCARA at its state, with its motion.
pub fn load_or_seed(path: Option<&Path>) -> Result<LoadedRobot, Failure> {
    path.map_or_else(|| Ok(scara_io::builtin::seed_scara()), load)
}

/// A comma-separated list of one number per joint, revolute entries in degrees when `deg`.
pub fn parse_list(flag: &str, text: &str, loaded: &LoadedRobot, deg: bool) -> Result<Vec<f64>, Failure> {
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

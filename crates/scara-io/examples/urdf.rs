//! A URDF loaded through scara-io, and its joint torques.
//!
//! ```sh
//! cargo run -p scara-io --example urdf                   # examples/gripper.urdf
//! cargo run -p scara-io --example urdf -- my_robot.urdf  # any URDF, or a TOML robot file
//! ```
//!
//! Prints the torques that hold the robot still at q = 0 against gravity,
//! and those that drive every joint at q̇ = 1, q̈ = 1 (rad/s, rad/s² or m/s,
//! m/s²) from there, and checks the first against gravity's torques by the
//! other algorithm, Euler-Lagrange's g(q). A file the loader refuses is
//! reported as it reports every error, naming the file, line and joint,
//! with exit code 2.
use std::path::PathBuf;
use std::process::ExitCode;

use scara_core::{gravity_torques, rnea, Quantity, State};
use scara_io::{joint_type_name, parameters::unit, LoadedRobot};

fn main() -> ExitCode {
    let path = std::env::args_os().nth(1).map_or_else(
        || PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/gripper.urdf")),
        PathBuf::from,
    );
    let loaded = match scara_io::load(&path) {
        Ok(loaded) => loaded,
        Err(err) => {
            eprintln!("error: {err}");
            return ExitCode::from(2);
        }
    };
    // What the loader merged, folded or could not model, one sentence each.
    for warning in loaded.warnings.iter().chain(&loaded.physical_warnings) {
        eprintln!("warning: {warning}");
    }
    match print_torques(&loaded) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(err) => {
            eprintln!("error: {}", loaded.describe(&err));
            ExitCode::from(2)
        }
    }
}

/// Prints the table; whether RNEA's holding torques are Euler-Lagrange's g(q).
fn print_torques(loaded: &LoadedRobot) -> Result<bool, scara_core::Error> {
    let robot = &loaded.robot;
    let dof = robot.dof();
    let zero = vec![0.0; dof];
    let one = vec![1.0; dof];
    let holding = rnea(robot, &State::new(&zero, &zero), &zero)?;
    let moving = rnea(robot, &State::new(&zero, &one), &one)?;

    let width = loaded.joint_names.iter().map(|name| name.chars().count()).max().unwrap_or(0).max(5);
    println!("{}: {dof} joints, {} named frames", loaded.name, loaded.frames.len());
    println!("{:<width$}  {:<10} {:>14} {:>14}", "joint", "type", "holding", "moving");
    for (i, joint) in robot.joints().iter().enumerate() {
        let unit = unit(Quantity::Torque, joint.kind).unwrap_or("");
        println!(
            "{:<width$}  {:<10} {:>9.4} {:<4} {:>9.4} {unit}",
            loaded.joint_names[i],
            joint_type_name(joint.kind),
            holding[i],
            unit,
            moving[i],
        );
    }

    let gravity = gravity_torques(robot, &zero)?;
    let scale = gravity.iter().fold(1.0, |m: f64, g| m.max(g.abs()));
    let worst = holding.iter().zip(&gravity).fold(0.0, |m: f64, (h, g)| m.max((h - g).abs()));
    println!("holding = g(q) by Euler-Lagrange to {worst:.1e} (of {scale:.3})");
    Ok(worst <= 1e-12 * scale)
}

//! The command line's tests, one module per file, in one binary: each runs
//! the built `scara-cli` as a user would and checks what it prints, writes
//! and exits with.

mod common;

#[path = "boundary.rs"]
mod boundary;
#[path = "cartesian.rs"]
mod cartesian;
#[path = "cli.rs"]
mod cli;
#[path = "codegen.rs"]
mod codegen;
#[path = "convert.rs"]
mod convert;
#[path = "hostile_toml.rs"]
mod hostile_toml;
#[path = "hostile_urdf.rs"]
mod hostile_urdf;
#[path = "identify.rs"]
mod identify;
#[path = "ik.rs"]
mod ik;
#[path = "jacobian_dot.rs"]
mod jacobian_dot;
#[path = "joint_csv.rs"]
mod joint_csv;
#[path = "mjcf.rs"]
mod mjcf;
#[path = "outputs.rs"]
mod outputs;
#[path = "progress.rs"]
mod progress;
#[path = "robot_options.rs"]
mod robot_options;
#[path = "simulate.rs"]
mod simulate;
#[path = "sizing.rs"]
mod sizing;
#[path = "states.rs"]
mod states;

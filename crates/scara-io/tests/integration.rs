//! scara-io's tests, one module per file, in one binary: robot files and
//! motions read, written and read back, MJCF, and mutated files that must
//! keep the loader's invariants. (urdf-rs's values, behind the `urdf-rs`
//! feature, are a binary of their own.)

#![allow(clippy::result_large_err)]

mod common;

#[path = "cartesian_motion.rs"]
mod cartesian_motion;
#[path = "loader_mutations.rs"]
mod loader_mutations;
#[path = "mjcf.rs"]
mod mjcf;
#[path = "robot_files.rs"]
mod robot_files;
#[path = "round_trip.rs"]
mod round_trip;

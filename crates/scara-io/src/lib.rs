//! Robot files for scara: the TOML robot format and URDF, loaded into
//! [`scara_core`] robots, with errors that point at the line.
//!
//! This is the one loader of the project: the `scara-cli` binary and the
//! Python package both call [`load`] (or [`load_str`]).
//!
//! ```
//! let text = r#"
//! name = "two-link"
//! [[joints]]
//! a = 1.0
//! mass = 1.0
//! com = [-0.5, 0, 0]
//! inertia = { rod = { length = 1.0, axis = "x" } }
//! [[joints]]
//! a = 1.0
//! mass = 1.0
//! "#;
//! let loaded = scara_io::load_str(text, scara_io::SourceFormat::Toml, None)?;
//! assert_eq!(loaded.robot.dof(), 2);
//! assert_eq!(loaded.joint_names, ["j1", "j2"]);
//! # Ok::<(), scara_io::LoadError>(())
//! ```
//!
//! - TOML: standard DH (`convention = "dh"`), modified DH (`"mdh"`) or
//!   URDF-style placements (`"urdf"`); the format is documented key by key in
//!   `docs/robot-file.md`. Unknown keys are errors, with "did you mean".
//! - URDF: fixed joints merged into their parent link, any axis folded into
//!   the joint's placement, trees ordered as Pinocchio orders them
//!   (depth-first, sibling joints by name, which is file order wherever the
//!   file lists siblings in name order), continuous joints as revolute without limits, `<dynamics>` as
//!   friction, mimic joints as independent joints (with a warning). Meshes
//!   are never read.
//!
//! Every failure is a [`LoadError`] carrying the file, line, column, joint
//! and quantity, and what would be accepted; a scara-core error about a
//! loaded robot reads in its joints' names through [`core_error_message`].
//!
//! Beside the loader, this crate holds the vocabulary the front ends share:
//! [`MotionSpec`] (a prescribed motion), [`TorqueSpec`] (a forward run's
//! torque input) and the built-in robots ([`builtin`]).
#![warn(missing_docs)]
// A LoadError is a few hundred bytes of public, structured fields that the
// Python package reads; errors are the cold path, so they are not boxed.
#![allow(clippy::result_large_err)]

mod build;
pub mod builtin;
mod dh;
mod error;
mod file;
mod integrator;
mod joint_csv;
mod load;
mod motion;
mod motion_spec;
mod names;
pub mod parameters;
mod pose;
mod recording;
mod robot;
mod states;
mod summary;
mod toml_messages;
mod toml_robot;
mod torque;
mod urdf;
mod write;

pub use dh::{dh_row, dh_table, DhConvention, DhRow};
pub use error::{
    core_error_message, escape_controls, quote, short_number, ErrorKind, Excerpt, LoadError, Result, QUOTE_WIDTH,
};
pub use file::{MAX_CSV_BYTES, MAX_FILE_BYTES, MAX_RECORDING_BYTES};
pub use integrator::{integrator, integrator_name, IntegratorError, INTEGRATOR_NAMES};
pub use joint_csv::MAX_CSV_LINE_BYTES;
pub use load::{load, load_as, load_motion, load_motion_str, load_str, load_str_with, load_with};
pub use motion_spec::{
    sample_rows, sample_rows_into, LoadedMotion, MotionFault, MotionNumbers, MotionSpec, MotionView, Overflow,
};
pub use names::{name_fault, printable, writable, NameFault, NameRole, FRAME_NAMES, NAME_LENGTH};
pub use pose::rpy;
pub use recording::{read_recording, Recording};
pub use robot::{
    joint_type_name, on_fitting_capacity, small_model, to_capacity, AnyRobot, Fitted, FrameEntry, FrameError,
    FrameSource, JointState, LoadOptions, LoadedRobot, NamedFrame, OnRobot, SourceFormat, CAPACITY, DEFAULT_GRAVITY,
    SMALL_CAPACITY,
};
pub use states::{StateBatch, StateReader};
pub use summary::{JointSummary, RunSummary};
pub use torque::{TorqueRun, TorqueSpec};
pub use write::{to_toml, to_urdf};

/// The README's examples, run as doctests so that they cannot rot.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

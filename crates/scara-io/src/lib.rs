#![doc = include_str!("../README.md")]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![warn(missing_docs)]
// A LoadError is a few hundred bytes of public, structured fields that the
// Python package reads; errors are the cold path, so they are not boxed.
#![allow(clippy::result_large_err)]

mod build;
mod cartesian_spec;
mod dh;
mod error;
mod file;
mod joint_csv;
mod load;
mod mjcf;
mod motion;
mod motion_spec;
mod motor;
mod names;
pub mod parameters;
mod pose;
mod poses;
mod recording;
mod robot;
mod states;
mod toml_messages;
mod toml_robot;
mod toml_values;
mod urdf;
mod write;

pub use cartesian_spec::{CartesianFault, CartesianSpec, WaypointLoad, MAX_PATH_SAMPLES, PATH_TOLERANCE};
pub use dh::{dh_row, dh_table, DhConvention, DhRow};
pub use error::{
    core_error_message, escape_controls, quote, short_number, ErrorKind, Excerpt, LoadError, Result, QUOTE_WIDTH,
};
pub use file::{MAX_CSV_BYTES, MAX_FILE_BYTES, MAX_RECORDING_BYTES};
pub use joint_csv::MAX_CSV_LINE_BYTES;
#[cfg(feature = "urdf-rs")]
pub use load::from_urdf_rs;
pub use load::{load, load_as, load_motion, load_motion_str, load_str, load_str_with, load_with};
pub use mjcf::to_mjcf;
pub use motion_spec::{
    sample_rows, sample_rows_into, LoadedMotion, MotionFault, MotionNumbers, MotionSpec, MotionView, Overflow,
    PayloadEvent,
};
pub use motor::{MotorEnvelope, MOTOR_KEYS};
pub use names::{name_fault, printable, writable, NameFault, NameRole, FRAME_NAMES, NAME_LENGTH};
pub use pose::{from_xyz_rpy, quaternion, rpy};
pub use poses::{PoseReader, TargetPose};
pub use recording::{read_recording, Recording};
pub use robot::{
    joint_type_name, to_capacity, AnyRobot, FrameEntry, FrameError, FrameSource, JointState, LoadOptions, LoadedRobot,
    NamedFrame, SourceFormat, CAPACITY, DEFAULT_GRAVITY,
};
pub use states::{StateBatch, StateReader};
pub use write::{to_toml, to_urdf};

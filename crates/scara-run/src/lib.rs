#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod builtin;
mod capacity;
mod integrator;
mod summary;
mod torque;

pub use capacity::{on_fitting_capacity, OnRobot, SMALL_CAPACITY};
pub use integrator::{integrator, integrator_name, IntegratorError, INTEGRATOR_NAMES};
pub use summary::{JointSummary, RunSummary};
pub use torque::{TorqueRun, TorqueSpec};

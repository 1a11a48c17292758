#![doc = include_str!("../README.md")]
//!
//! | module       | its one job                                                         |
//! |--------------|---------------------------------------------------------------------|
//! | `base`       | the parameters' names, the base parameters and their regrouping      |
//! | `fit`        | OLS and WLS of the base parameters; a physically consistent robot    |
//! | `filter`     | zero-phase Butterworth filtering and central differences             |
//! | `excitation` | Fourier-series trajectories that minimise the regressor's condition |
//! | `interrupt`  | a hook the long loops poll, so a front end can stop them (Ctrl-C)   |
//!
//! The regressor itself, τ = Y(q, q̇, q̈) π, is scara-core's
//! ([`scara_core::regressor_into`]), no_std like the rest of the dynamics.
#![warn(missing_docs)]

pub mod base;
pub mod error;
pub mod excitation;
pub mod filter;
pub mod fit;
pub mod interrupt;

pub use base::{base_parameters, numerical_rank, parameter_names, stacked_regressor, BaseParameters};
pub use error::{IdentifyError, Result};
pub use excitation::{excitation, Excitation, ExcitationLimits};
pub use filter::{derivatives, filtfilt, trim};
pub use fit::{
    consistent_parameters, identify, is_consistent, predict, robot_with_parameters, validate, Data, Identification,
    Weights, MAX_WEIGHT_RATIO, NOISE_FLOOR, WEAKLY_IDENTIFIED,
};
pub use interrupt::interruptible;

/// The seed of the random states scara draws where a user gives none: the
/// states the base parameters are found from, and `scara-cli check`'s.
pub const BASE_SEED: u64 = 0x5ca7a;

/// The default seed of an excitation's random search (`scara-cli excite
/// --seed`, Python's `scara.excitation(seed=…)`), so both give one motion.
pub const EXCITATION_SEED: u64 = 0;

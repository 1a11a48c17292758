#![doc = include_str!("../README.md")]
//!
//! ## Where to start
//!
//! - A robot: [`Robot::chain`] or [`Robot::tree`] of [`Joint`]s (DH rows,
//!   modified DH rows or URDF-style placements) each carrying a [`Link`];
//!   or a built-in one, [`robots::seed_scara`], [`robots::puma560`].
//! - Inverse dynamics: [`rnea_into`] (Recursive Newton-Euler, O(n)) and
//!   [`lagrange_into`] (Euler-Lagrange in Uicker's 4×4 form, which also gives
//!   D(q), h(q, q̇) and g(q) one by one); [`closed_form_into`] for the seed's
//!   SCARA; [`rnea_with_wrenches_into`] under external wrenches.
//! - The mass matrix: [`crba_into`] (composite rigid bodies).
//! - Forward dynamics: [`aba_into`] (articulated bodies, O(n)) and
//!   [`forward_dynamics_into`] (CRBA and Cholesky).
//! - Kinematics: [`forward_kinematics_into`], [`jacobian_into`],
//!   [`jacobian_dot_into`]; inverse kinematics, [`inverse_kinematics_into`]
//!   (numerical, any robot) and [`analytic_ik_into`] (every solution in
//!   closed form for SCARA, spherical-wrist and UR-type 6R arms; the
//!   method in [`mod@analytic_ik`]).
//! - Derivatives: [`rnea_derivatives_into`], [`forward_dynamics_derivatives_into`]
//!   (and [`forward_dynamics_and_derivatives_into`], with q̈).
//! - Identification: [`regressor_into`], τ = Y(q, q̇, q̈) π.
//! - Cartesian motion: [`cartesian`] (lines and arcs through waypoints,
//!   time-scaled to speed and acceleration limits; with `alloc`, the joint
//!   motion that carries them out).
//! - Motion over time: [`motion`] and [`simulate`] (prescribed motions,
//!   inverse dynamics along them, RK4, semi-implicit Euler and Dormand-Prince).
//!   With `std`, `rnea_batch_into` runs many states four at a time in SIMD lanes.
//!
//! The robot ([`Robot`]) is immutable and validated when built; per-call
//! scratch lives in a [`Workspace`]; the mechanical state (q, q̇) is a
//! [`State`]. The `_into` calls allocate nothing and write into
//! caller-owned outputs; with the `alloc` feature, calls of the same name
//! without `_into` return fresh vectors and matrices.
//!
//! ## Which calls check their results finite
//!
//! One rule: every allocating call does (an overflow is [`Error::NonFinite`]
//! naming the joint and the quantity, never a NaN handed on); an `_into` call
//! checks the lengths of its arguments and leaves its outputs' values to the
//! caller ([`check_finite_output`], as the front ends do), so that a loop
//! over many states pays for one check where it wants it, with one
//! exception: forward dynamics ([`forward_dynamics_into`], [`aba_into`] and
//! the derivatives built on them) checks q̈, since the integrators step on it
//! and a NaN there would be reported as a divergence of the run.
//!
//! ## Conventions
//!
//! SI units; gravity a world-frame vector, (0, 0, −9.81) m/s² by default;
//! each link's centre of mass and inertia (about the centre of mass) in its
//! own link frame; τᵢ along joint i's positive axis.
//!
//! ## Features
//!
//! `alloc` (the calls that return fresh vectors and matrices, and sampled
//! trajectories) and `std` (with `alloc`: the batch calls), both opt-in.
//! Without them, the default, the crate builds for bare-metal targets such
//! as `thumbv7em-none-eabihf`.
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![warn(missing_docs)]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod aba;
pub mod analytic_ik;
pub mod cartesian;
mod closed_form;
mod crba;
mod derivatives;
mod error;
mod forward;
mod friction;
mod ik;
mod jacobian_dot;
mod kinematics;
mod lagrange;
mod model;
pub mod motion;
pub mod regressor;
mod rnea;
pub mod robots;
pub mod simulate;
mod spatial;
mod spatial_pass;
mod state;
mod trig;
mod workspace;

pub use aba::aba_into;
pub use analytic_ik::{analytic_ik_into, AnalyticIk, MAX_ANALYTIC_SOLUTIONS};
pub use closed_form::{closed_form_into, ScaraParameters};
pub use crba::crba_into;
pub use derivatives::{
    forward_dynamics_and_derivatives_into, forward_dynamics_derivatives_into, rnea_derivatives_into,
};
pub use error::{
    check_finite_output, AnalyticMismatch, Category, Error, Named, PayloadFault, Quantity, Result, ScaraMismatch,
    Seconds,
};
pub use forward::forward_dynamics_into;
pub use friction::Friction;
pub use ik::{inverse_kinematics_into, IkOptions, IkReport};
pub use jacobian_dot::jacobian_dot_into;
pub use kinematics::{forward_kinematics_into, frame_pose_into, jacobian_into, Frame};
pub use lagrange::{
    coriolis_matrix_into, gravity_torques_into, kinetic_energy, lagrange_into, lagrange_mass_matrix_into,
    potential_energy, velocity_terms_into,
};
pub use model::{Axis, Drive, Joint, JointFriction, JointType, Limits, Link, Robot, STANDARD_GRAVITY};
pub use nalgebra;
pub use regressor::{parameter_count, parameters_into, regressor_into};
pub use state::State;
pub use trig::{SinCosSeries, SIN_COS_SERIES};
pub use workspace::Workspace;

#[cfg(feature = "alloc")]
pub use aba::aba;
#[cfg(feature = "alloc")]
pub use analytic_ik::analytic_ik;
#[cfg(feature = "alloc")]
pub use crba::mass_matrix;
#[cfg(feature = "alloc")]
pub use forward::forward_dynamics;
#[cfg(feature = "alloc")]
pub use jacobian_dot::jacobian_dot;
#[cfg(feature = "alloc")]
pub use kinematics::{forward_kinematics, frame_pose, jacobian, Poses};
#[cfg(feature = "alloc")]
pub use lagrange::{coriolis_matrix, gravity_torques, lagrange, lagrange_mass_matrix, velocity_terms};
#[cfg(feature = "alloc")]
pub use regressor::{parameters, regressor};
#[cfg(feature = "alloc")]
pub use rnea::rnea;
#[cfg(feature = "std")]
pub use rnea::{rnea_batch_into, BatchWorkspace};
pub use rnea::{rnea_into, rnea_with_wrenches_into, Wrenches};

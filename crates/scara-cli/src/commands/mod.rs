//! The commands: each loads a robot, calls scara-core and returns a report
//! (see [`crate::render::Report`]); `convert` writes a robot file instead.

pub mod check;
pub mod codegen;
pub mod convert;
pub mod excite;
pub mod identify;
pub mod ik;
pub mod info;
pub mod kinematics;
pub mod simulate;
pub mod sizing;
pub mod states;
pub mod terms;
pub mod torques;

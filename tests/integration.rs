//! The integration tests of scara-core, one module per file: the seed's
//! figures, identities of the dynamics, validation, simulation, the robots
//! users have, kinematics and inverse kinematics, Cartesian paths, the
//! regressor, derivatives, numbers at the edges of f64, and the module graph.

mod common;

#[path = "analytic_ik.rs"]
mod analytic_ik;
#[path = "cartesian.rs"]
mod cartesian;
#[path = "derivatives.rs"]
mod derivatives;
#[path = "identities.rs"]
mod identities;
#[path = "ik.rs"]
mod ik;
#[path = "module_graph.rs"]
mod module_graph;
#[path = "numbers.rs"]
mod numbers;
#[path = "regressor.rs"]
mod regressor;
#[path = "robots_users_have.rs"]
mod robots_users_have;
#[path = "seed.rs"]
mod seed;
#[path = "simulation.rs"]
mod simulation;
#[path = "validation.rs"]
mod validation;

//! The capacity a loaded robot is computed in: a small robot runs in a
//! small model, whose scratch is a sixteenth of the loader's, so that a
//! front end that runs one robot many times does not pay for the joints it
//! does not have.

use scara_io::{to_capacity, AnyRobot, CAPACITY};

/// The capacity robots of up to this many joints are computed in: their
/// scratch is a sixteenth of the loader's.
pub const SMALL_CAPACITY: usize = 8;

/// A computation that runs on a robot of any capacity, for
/// [`on_fitting_capacity`].
pub trait OnRobot {
    /// What it returns.
    type Output;
    /// Runs it on `robot`.
    fn run<const N: usize>(self, robot: &scara_core::Robot<N>) -> Self::Output;
}

/// Runs `job` on the robot in the smallest model that holds it: a model of
/// [`SMALL_CAPACITY`] for a small robot, the loaded model otherwise. Every
/// front end picks the capacity here, so that each runs a robot alike.
///
/// # Errors
/// What [`to_capacity`] returns (never, for a valid robot).
pub fn on_fitting_capacity<J: OnRobot>(robot: &AnyRobot, job: J) -> scara_core::Result<J::Output> {
    if robot.dof() <= SMALL_CAPACITY {
        Ok(job.run(&to_capacity::<CAPACITY, SMALL_CAPACITY>(robot)?))
    } else {
        Ok(job.run(robot))
    }
}

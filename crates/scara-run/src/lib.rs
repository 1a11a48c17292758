#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

// Defined before the modules, so that they have it in scope.
/// Runs `$body` with `$robot` bound to the model a [`Fitted`] holds, of
/// either capacity: the body is compiled once for each, so that it may call
/// generic code (closures included) as if it were generic over the capacity.
///
/// ```
/// use scara_io::AnyRobot;
/// use scara_run::{on_fitted, small_model, Fitted};
/// let robot: AnyRobot = scara_core::robots::seed_scara();
/// let small = small_model(&robot).unwrap();
/// // The seed's three joints run in a model of eight, a sixteenth of the loader's.
/// let size = on_fitted!(Fitted::new(&robot, small.as_ref()), |r| std::mem::size_of_val(r));
/// assert!(size < std::mem::size_of::<AnyRobot>() / 8);
/// ```
#[macro_export]
macro_rules! on_fitted {
    ($fitted:expr, |$robot:ident| $body:expr) => {
        match $fitted {
            $crate::Fitted::Small($robot) => $body,
            $crate::Fitted::Loaded($robot) => $body,
        }
    };
}

pub mod builtin;
mod capacity;
mod integrator;
mod prescribed;
mod summary;
mod torque;

pub use capacity::{on_fitting_capacity, small_model, Fitted, OnRobot, SMALL_CAPACITY};
pub use integrator::{integrator, integrator_name, IntegratorError, INTEGRATOR_NAMES};
pub use prescribed::prescribed_carrying;
pub use summary::{JointSummary, RobotTotal, RunSummary, SizedJoint};
pub use torque::{TorqueRun, TorqueSpec};

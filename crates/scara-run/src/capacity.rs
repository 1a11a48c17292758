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

/// A robot in the smallest model that holds it, as [`Fitted::new`] picks it:
/// what a front end computes on. `on_fitted!` runs code on either.
#[derive(Clone, Copy, Debug)]
pub enum Fitted<'a> {
    /// A robot of at most [`SMALL_CAPACITY`] joints, in a model of that capacity.
    Small(&'a scara_core::Robot<SMALL_CAPACITY>),
    /// A larger robot, in the loaded model.
    Loaded(&'a AnyRobot),
}

impl<'a> Fitted<'a> {
    /// `robot` in the smallest model that holds it, given `small`, its
    /// [`small_model`] (kept by a front end that computes on one robot many
    /// times, so that a call does not rebuild it).
    pub fn new(robot: &'a AnyRobot, small: Option<&'a scara_core::Robot<SMALL_CAPACITY>>) -> Self {
        match small {
            Some(small) => Fitted::Small(small),
            None => Fitted::Loaded(robot),
        }
    }
}

/// The robot in a model of [`SMALL_CAPACITY`] if it fits one (its scratch is
/// then a sixteenth of the loader's), `None` if it is larger: what
/// [`Fitted::new`] takes.
///
/// # Errors
/// What [`to_capacity`] returns (never, for a valid robot).
pub fn small_model(robot: &AnyRobot) -> scara_core::Result<Option<scara_core::Robot<SMALL_CAPACITY>>> {
    if robot.dof() <= SMALL_CAPACITY {
        to_capacity::<CAPACITY, SMALL_CAPACITY>(robot).map(Some)
    } else {
        Ok(None)
    }
}

/// Runs `job` on the robot in the smallest model that holds it: a model of
/// [`SMALL_CAPACITY`] for a small robot, the loaded model otherwise. Every
/// front end picks the capacity here (or through [`Fitted`] and
/// `on_fitted!`), so that each runs a robot alike.
///
/// # Errors
/// What [`to_capacity`] returns (never, for a valid robot).
pub fn on_fitting_capacity<J: OnRobot>(robot: &AnyRobot, job: J) -> scara_core::Result<J::Output> {
    let small = small_model(robot)?;
    Ok(on_fitted!(Fitted::new(robot, small.as_ref()), |r| job.run(r)))
}

#[cfg(test)]
mod tests {
    use scara_core::{rnea_into, robots, Friction, State, Workspace};

    use super::*;

    /// τ of `fitted` at a moving state, in a scratch of the model's own capacity.
    fn torques(fitted: Fitted<'_>, q: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; q.len()];
        on_fitted!(fitted, |r| {
            let mut ws = Box::new(Workspace::new());
            rnea_into(r, &mut ws, &State::new(q, q), q, Friction::Included, &mut tau).unwrap();
        });
        tau
    }

    #[test]
    fn a_small_robot_runs_in_the_small_model_and_a_large_one_in_the_loaded() {
        let puma: Box<AnyRobot> = Box::new(robots::puma560());
        let small = small_model(&puma).unwrap();
        let fitted = Fitted::new(&puma, small.as_ref());
        assert!(matches!(fitted, Fitted::Small(r) if r.joints() == puma.joints() && r.tool() == puma.tool()));
        // The same numbers, to the bit, as the loaded model computes.
        let q = [0.3, -0.2, 0.5, 1.0, -0.7, 0.4];
        assert_eq!(torques(fitted, &q), torques(Fitted::Loaded(&puma), &q));
        // Nine joints do not fit: the loaded model is used.
        let joints = [puma.joints(), &puma.joints()[..3]].concat();
        let nine: Box<AnyRobot> = Box::new(scara_core::Robot::chain(&joints).unwrap());
        assert_eq!(small_model(&nine).unwrap(), None);
        assert!(matches!(Fitted::new(&nine, None), Fitted::Loaded(r) if std::ptr::eq(r, &*nine)));
    }
}

//! The mechanical state of a robot, (q, q̇): what forward dynamics advances
//! and every dynamics call starts from.

use crate::error::{Quantity, Result};
use crate::model::Robot;

/// A robot's mechanical state: positions q (rad or m) and velocities q̇
/// (rad/s or m/s), one of each per joint in joint order, borrowed from the
/// caller (RigidBodyDynamics.jl's `MechanismState`). Every call that needs
/// both takes one `&State` followed by its one input (q̈ or τ); calls that
/// need only positions (kinematics, Jacobians, the mass matrix, gravity
/// torques) take q alone.
///
/// A state is only two slices: its lengths are checked against the robot by
/// each call, whose [`Error::DimensionMismatch`](crate::Error::DimensionMismatch)
/// names the quantity that is too short or too long. The batch calls
/// (`rnea_batch_into`) take the states of a whole batch in one `State`, one
/// row of dof values per state.
///
/// ```
/// use scara_core::{aba_into, rnea_into, robots, Friction, Robot, State, Workspace};
///
/// let robot: Robot<3> = robots::seed_scara();
/// let mut ws = Workspace::new();
/// let (q, qd) = ([0.1, -0.4, 0.2], [0.5, 0.25, -0.125]);
/// let state = State::new(&q, &qd);
/// let qdd = [1.0, -2.0, 0.5];
/// let (mut tau, mut back) = ([0.0; 3], [0.0; 3]);
/// // Forward dynamics inverts inverse dynamics at the same state.
/// rnea_into(&robot, &mut ws, &state, &qdd, Friction::Included, &mut tau)?;
/// aba_into(&robot, &mut ws, &state, &tau, Friction::Included, &mut back)?;
/// for (a, b) in back.iter().zip(&qdd) {
///     assert!((a - b).abs() < 1e-12);
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<'a> {
    /// Joint positions q, rad or m.
    pub q: &'a [f64],
    /// Joint velocities q̇, rad/s or m/s.
    pub qd: &'a [f64],
}

impl<'a> State<'a> {
    /// The state at positions `q` and velocities `qd`.
    pub const fn new(q: &'a [f64], qd: &'a [f64]) -> Self {
        State { q, qd }
    }

    /// Checks that q and q̇ each hold one value per joint of `robot`.
    pub(crate) fn check<const N: usize>(&self, robot: &Robot<N>) -> Result<()> {
        robot.check_len(Quantity::Position, self.q.len())?;
        robot.check_len(Quantity::Velocity, self.qd.len())
    }
}

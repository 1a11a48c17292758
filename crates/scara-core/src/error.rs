//! The one error type of scara-core.
//!
//! Every failure names what was wrong in the robot's terms: which joint (by its
//! index, 0-based, in the order the robot was built) and which quantity. Front
//! ends map the index to the joint's name and the quantity to a line of the
//! user's file.

use core::fmt;

/// A quantity of the robot model or of a call, named in errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Quantity {
    /// Link mass, kg.
    Mass,
    /// Centre of mass in the link frame, m.
    CenterOfMass,
    /// Inertia tensor about the centre of mass, kg·m².
    Inertia,
    /// Constant placement of a joint in its parent's frame.
    Placement,
    /// Constant transform from a joint's frame to its link's frame.
    LinkFrame,
    /// Viscous friction coefficient, N·m·s/rad or N·s/m.
    Viscous,
    /// Coulomb friction, N·m or N.
    Coulomb,
    /// Reflected rotor inertia, kg·m² or kg.
    Armature,
    /// Gear ratio of a joint's drive, motor speed over joint speed.
    GearRatio,
    /// Motor rotor inertia, kg·m², motor side.
    MotorInertia,
    /// Motor viscous friction, N·m·s/rad, motor side.
    MotorViscous,
    /// Motor Coulomb friction, N·m, motor side.
    MotorCoulomb,
    /// The motor's inertia reflected to the joint, G²·Jm.
    ReflectedInertia,
    /// The motor's friction reflected to the joint, G²·B and |G|·Tc.
    ReflectedFriction,
    /// The payload carried at the tool frame.
    Payload,
    /// An external wrench on the tool or a link.
    Wrench,
    /// Position limits (lower, upper), rad or m.
    PositionLimits,
    /// Velocity limit, rad/s or m/s.
    VelocityLimit,
    /// Effort limit, N·m or N.
    EffortLimit,
    /// A dimension of a shape used to derive an inertia, m.
    Shape,
    /// World gravity vector, m/s².
    Gravity,
    /// Mounting pose of the base frame in the world.
    Base,
    /// Tool frame on the last link.
    Tool,
    /// Parent index of a joint.
    Parent,
    /// Joint positions q.
    Position,
    /// Joint velocities q̇.
    Velocity,
    /// Joint accelerations q̈.
    Acceleration,
    /// Joint torques and forces τ.
    Torque,
    /// An output buffer supplied by the caller.
    Output,
    /// A frame index.
    Frame,
    /// Times of waypoints or samples, s.
    Time,
    /// A step size or duration, s.
    Step,
    /// Integration tolerances.
    Tolerance,
    /// Feedback gains.
    Gain,
    /// The mass matrix D(q), a result.
    MassMatrix,
    /// The velocity terms h(q, q̇), a result.
    VelocityTerms,
    /// The gravity torques g(q), a result.
    GravityTorques,
    /// The Coriolis matrix C(q, q̇), a result.
    CoriolisMatrix,
    /// A frame's world pose, a result.
    Pose,
    /// A geometric Jacobian, a result.
    Jacobian,
}

impl Quantity {
    /// The quantity's name as robot files spell it.
    pub const fn name(self) -> &'static str {
        match self {
            Quantity::Mass => "mass",
            Quantity::CenterOfMass => "com",
            Quantity::Inertia => "inertia",
            Quantity::Placement => "placement",
            Quantity::LinkFrame => "link frame",
            Quantity::Viscous => "viscous",
            Quantity::Coulomb => "coulomb",
            Quantity::Armature => "armature",
            Quantity::GearRatio => "gear_ratio",
            Quantity::MotorInertia => "motor_inertia",
            Quantity::MotorViscous => "motor_viscous",
            Quantity::MotorCoulomb => "motor_coulomb",
            Quantity::ReflectedInertia => "gear_ratio²·motor_inertia",
            Quantity::ReflectedFriction => "gear_ratio²·motor_viscous or |gear_ratio|·motor_coulomb",
            Quantity::Payload => "payload",
            Quantity::Wrench => "wrench",
            Quantity::PositionLimits => "limits",
            Quantity::VelocityLimit => "velocity_limit",
            Quantity::EffortLimit => "effort_limit",
            Quantity::Shape => "shape",
            Quantity::Gravity => "gravity",
            Quantity::Base => "base",
            Quantity::Tool => "tool",
            Quantity::Parent => "parent",
            Quantity::Position => "q",
            Quantity::Velocity => "qd",
            Quantity::Acceleration => "qdd",
            Quantity::Torque => "tau",
            Quantity::Output => "output",
            Quantity::Frame => "frame",
            Quantity::Time => "t",
            Quantity::Step => "dt",
            Quantity::Tolerance => "tolerance",
            Quantity::Gain => "gain",
            Quantity::MassMatrix => "mass matrix",
            Quantity::VelocityTerms => "velocity terms",
            Quantity::GravityTorques => "gravity torques",
            Quantity::CoriolisMatrix => "Coriolis matrix",
            Quantity::Pose => "pose",
            Quantity::Jacobian => "Jacobian",
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a robot could not be built, or a call could not be made.
///
/// `joint` is the 0-based index of the joint in the order the robot was
/// built; `None` where the quantity belongs to the robot as a whole.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A number is NaN or infinite.
    #[error("{}{quantity} is not a finite number", JointPrefix(*joint))]
    NonFinite {
        /// The joint, if the quantity is a joint's.
        joint: Option<usize>,
        /// The quantity at fault.
        quantity: Quantity,
    },
    /// A quantity that must be ≥ 0 (mass, friction, armature, a limit) is negative.
    #[error("{}{quantity} is {value}, but must be zero or positive", JointPrefix(Some(*joint)))]
    Negative {
        /// The joint.
        joint: usize,
        /// The quantity at fault.
        quantity: Quantity,
        /// Its value.
        value: f64,
    },
    /// A Coulomb friction for negative speed, which adds to τ, is positive:
    /// it would push the joint the way it moves.
    #[error("{}{quantity} at negative speed is {value}, but must be zero or negative (it is signed as it adds to τ: [at q̇ > 0, at q̇ < 0])", JointPrefix(Some(*joint)))]
    CoulombSign {
        /// The joint.
        joint: usize,
        /// The quantity at fault.
        quantity: Quantity,
        /// Its value.
        value: f64,
    },
    /// A drive whose gear ratio is 0 has a motor: a motor that never turns.
    #[error("{}gear_ratio is 0, but the joint has a motor (motor_inertia, motor_viscous or motor_coulomb): a motor that never turns drives nothing", JointPrefix(Some(*joint)))]
    MotorNeverTurns {
        /// The joint.
        joint: usize,
    },
    /// The inertia tensor is not symmetric.
    #[error("{}inertia is not symmetric (I[{row}][{col}] ≠ I[{col}][{row}])", JointPrefix(Some(*joint)))]
    InertiaNotSymmetric {
        /// The joint whose link it is.
        joint: usize,
        /// Row of the offending entry.
        row: usize,
        /// Column of the offending entry.
        col: usize,
    },
    /// The inertia tensor has a negative principal moment.
    #[error("{}inertia is not positive semi-definite (principal moment {moment} kg·m²)", JointPrefix(Some(*joint)))]
    InertiaNotPositive {
        /// The joint whose link it is.
        joint: usize,
        /// The most negative principal moment.
        moment: f64,
    },
    /// The principal moments violate the triangle inequality (no rigid body has them).
    #[error("{}inertia violates the triangle inequality: principal moments {moments:?} kg·m², each must be at most the sum of the other two", JointPrefix(Some(*joint)))]
    InertiaTriangle {
        /// The joint whose link it is.
        joint: usize,
        /// The principal moments.
        moments: [f64; 3],
    },
    /// A joint's parent does not come before it.
    #[error("{}parent is joint {parent}, but a parent must come before its children", JointPrefix(Some(*joint)))]
    ParentOrder {
        /// The joint.
        joint: usize,
        /// Its parent index.
        parent: usize,
    },
    /// Lower position limit above the upper.
    #[error("{}limits are [{lower}, {upper}]: the lower limit is above the upper", JointPrefix(Some(*joint)))]
    LimitsReversed {
        /// The joint.
        joint: usize,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A rotation is not orthonormal with determinant +1.
    #[error("{}{quantity} has a rotation that is not a proper rotation", JointPrefix(*joint))]
    NotARotation {
        /// The joint, if the quantity is a joint's.
        joint: Option<usize>,
        /// The quantity at fault.
        quantity: Quantity,
    },
    /// A vector or buffer has the wrong length.
    #[error("{quantity} has length {found}, expected {expected}")]
    DimensionMismatch {
        /// The quantity at fault.
        quantity: Quantity,
        /// The length required.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// More joints than the robot's fixed capacity.
    #[error("the robot has {found} joints, more than this build's capacity of {capacity}")]
    TooManyJoints {
        /// The capacity `N` of `Robot<N>`.
        capacity: usize,
        /// The number of joints given.
        found: usize,
    },
    /// The robot has no joints.
    #[error("the robot has no joints")]
    NoJoints,
    /// A frame index past the last frame.
    #[error("frame {index} does not exist: the robot has frames 0 to {last}")]
    NoSuchFrame {
        /// The index asked for.
        index: usize,
        /// The last valid index.
        last: usize,
    },
    /// A number of a sample along a motion (a state or a torque) is NaN or
    /// infinite: the motion or the torques overflowed at that time.
    #[error("at t = {} s: {}{quantity} is not a finite number", Seconds(*t), JointPrefix(*joint))]
    NonFiniteSample {
        /// Time of the sample, s.
        t: f64,
        /// The joint, if the quantity is a joint's.
        joint: Option<usize>,
        /// The quantity at fault.
        quantity: Quantity,
    },
    /// The mass matrix is singular: a chain of massless links with no armature.
    #[error("the mass matrix is singular at joint {joint}: it and the links it moves have no mass or inertia along its axis, and it has no armature")]
    SingularMassMatrix {
        /// The first joint whose pivot vanished.
        joint: usize,
    },
    /// Waypoint or sample times do not increase.
    #[error("time {index} is not after the one before it: times must increase strictly")]
    TimesNotIncreasing {
        /// Index of the first time that does not increase.
        index: usize,
    },
    /// A step size, duration or tolerance that must be positive is not.
    #[error("{quantity} is {value}, but must be positive")]
    NotPositive {
        /// The quantity at fault.
        quantity: Quantity,
        /// Its value.
        value: f64,
    },
    /// A time grid with more samples than a run may make.
    #[error("{samples} samples (duration / dt + 1) is more than the {limit} a run may make: lengthen dt")]
    TooManySamples {
        /// Samples asked for.
        samples: f64,
        /// The most allowed.
        limit: usize,
    },
    /// An adaptive integration could not meet its tolerance.
    #[error("the step size fell to {} s at t = {} s: the tolerances cannot be met", Seconds(*step), Seconds(*t))]
    StepTooSmall {
        /// Time reached, s.
        t: f64,
        /// The step size, s.
        step: f64,
    },
    /// The adaptive integrator took more steps than a run may take.
    #[error("the adaptive integrator took {steps} steps and reached only t = {} s: the problem is stiff or the tolerances too tight (loosen them, or use a fixed step)", Seconds(*t))]
    TooManySteps {
        /// Time reached, s.
        t: f64,
        /// Steps taken, accepted and rejected.
        steps: usize,
    },
    /// A forward simulation diverged: its state became NaN or infinite.
    #[error("the simulation diverged at t = {} s with a step of {} s: the state is no longer finite (shorten the step, or check the model, the initial state and the torques)", Seconds(*t), Seconds(*step))]
    Diverged {
        /// The time of the last finite state, s.
        t: f64,
        /// The step that left it, s.
        step: f64,
    },
    /// The payload's mass properties are not those of a body.
    #[error("payload: {what}")]
    InvalidPayload {
        /// What is wrong with it.
        what: &'static str,
    },
    /// The closed form of the 3-axis SCARA was asked of a robot of another shape.
    #[error("the SCARA closed form does not apply: {reason}")]
    NotScara {
        /// What differs from the seed's SCARA.
        reason: &'static str,
    },
}

/// Formats "joint {i}: " before a message, or nothing.
struct JointPrefix(Option<usize>);

impl fmt::Display for JointPrefix {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(i) => write!(f, "joint {i}: "),
            None => Ok(()),
        }
    }
}

/// A number as messages write it, a time in seconds above all: plainly
/// from 10⁻³ to 10⁶ (and 0), else with an exponent, so that 1e-300 is not
/// three hundred zeros.
pub struct Seconds(pub f64);

impl fmt::Display for Seconds {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

impl Error {
    /// The joint the error is about, if any.
    pub fn joint(&self) -> Option<usize> {
        match *self {
            Error::NonFinite { joint, .. }
            | Error::NonFiniteSample { joint, .. }
            | Error::NotARotation { joint, .. } => joint,
            Error::Negative { joint, .. }
            | Error::CoulombSign { joint, .. }
            | Error::InertiaNotSymmetric { joint, .. }
            | Error::InertiaNotPositive { joint, .. }
            | Error::InertiaTriangle { joint, .. }
            | Error::ParentOrder { joint, .. }
            | Error::LimitsReversed { joint, .. }
            | Error::SingularMassMatrix { joint }
            | Error::MotorNeverTurns { joint } => Some(joint),
            _ => None,
        }
    }

    /// The quantity the error is about, if any.
    pub fn quantity(&self) -> Option<Quantity> {
        match *self {
            Error::NonFinite { quantity, .. }
            | Error::NonFiniteSample { quantity, .. }
            | Error::Negative { quantity, .. }
            | Error::CoulombSign { quantity, .. }
            | Error::NotARotation { quantity, .. }
            | Error::DimensionMismatch { quantity, .. }
            | Error::NotPositive { quantity, .. } => Some(quantity),
            Error::TimesNotIncreasing { .. } => Some(Quantity::Time),
            Error::MotorNeverTurns { .. } => Some(Quantity::GearRatio),
            Error::StepTooSmall { .. }
            | Error::TooManySamples { .. }
            | Error::Diverged { .. }
            | Error::TooManySteps { .. } => Some(Quantity::Step),
            Error::InertiaNotSymmetric { .. } | Error::InertiaNotPositive { .. } | Error::InertiaTriangle { .. } => {
                Some(Quantity::Inertia)
            }
            Error::ParentOrder { .. } => Some(Quantity::Parent),
            Error::LimitsReversed { .. } => Some(Quantity::PositionLimits),
            Error::NoSuchFrame { .. } => Some(Quantity::Frame),
            Error::SingularMassMatrix { .. } => Some(Quantity::Mass),
            Error::InvalidPayload { .. } => Some(Quantity::Payload),
            _ => None,
        }
    }
}

/// Checks that every number of a result is finite; the front ends call it
/// on everything they hand a user (torques, terms, poses, Jacobians,
/// samples), so that an overflow is an error instead of a NaN in a table.
///
/// `values` holds one or more rows of `dof` numbers, one per joint (a τ, a
/// batch of τ row by row, a matrix whose rows or columns are the joints):
/// the joint named is that of the first value that is not finite, its index
/// modulo `dof` (no joint for `dof` 0).
///
/// # Errors
/// [`Error::NonFinite`] with `quantity` and the joint.
///
/// ```
/// use scara_core::{check_finite_output, Error, Quantity};
/// assert_eq!(check_finite_output(Quantity::Torque, &[1.0, 2.0, 3.0], 3), Ok(()));
/// let err = check_finite_output(Quantity::Torque, &[1.0, 2.0, 3.0, 4.0, f64::NAN, 6.0], 3);
/// assert_eq!(err, Err(Error::NonFinite { joint: Some(1), quantity: Quantity::Torque }));
/// ```
pub fn check_finite_output(quantity: Quantity, values: &[f64], dof: usize) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(Error::NonFinite { joint: (dof > 0).then(|| k % dof), quantity }),
    }
}

/// Result with scara-core's [`Error`].
pub type Result<T, E = Error> = core::result::Result<T, E>;

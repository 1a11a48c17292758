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
    /// The world pose inverse kinematics is to reach, or a Cartesian path's waypoint.
    Target,
    /// A Cartesian path's speed or acceleration limit.
    CartesianLimit,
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
            Quantity::Target => "target pose",
            Quantity::CartesianLimit => "Cartesian limit",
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
///
/// `Display` names a joint by its index (`joint 2: mass is -1, …`); a front
/// end that knows the joints' names prints the same sentence with them
/// through [`Error::display_with`], and picks how to report the error (an
/// exception class, an exit code) from [`Error::category`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A number is NaN or infinite.
    NonFinite {
        /// The joint, if the quantity is a joint's.
        joint: Option<usize>,
        /// The quantity at fault.
        quantity: Quantity,
    },
    /// A quantity that must be ≥ 0 (mass, friction, armature, a limit) is negative.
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
    CoulombSign {
        /// The joint.
        joint: usize,
        /// The quantity at fault.
        quantity: Quantity,
        /// Its value.
        value: f64,
    },
    /// A drive whose gear ratio is 0 has a motor: a motor that never turns.
    MotorNeverTurns {
        /// The joint.
        joint: usize,
    },
    /// The inertia tensor is not symmetric.
    InertiaNotSymmetric {
        /// The joint whose link it is.
        joint: usize,
        /// Row of the offending entry.
        row: usize,
        /// Column of the offending entry.
        col: usize,
    },
    /// The inertia tensor has a negative principal moment.
    InertiaNotPositive {
        /// The joint whose link it is.
        joint: usize,
        /// The most negative principal moment.
        moment: f64,
    },
    /// The inertia tensor's entries are finite but a principal moment is
    /// not: it overflows a float64.
    InertiaOverflow {
        /// The joint whose link it is.
        joint: usize,
        /// The largest entry of the tensor, by magnitude, kg·m².
        largest: f64,
    },
    /// The principal moments violate the triangle inequality (no rigid body has them).
    InertiaTriangle {
        /// The joint whose link it is.
        joint: usize,
        /// The principal moments.
        moments: [f64; 3],
    },
    /// A joint's parent does not come before it.
    ParentOrder {
        /// The joint.
        joint: usize,
        /// Its parent index.
        parent: usize,
    },
    /// Lower position limit above the upper.
    LimitsReversed {
        /// The joint.
        joint: usize,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A rotation is not orthonormal with determinant +1.
    NotARotation {
        /// The joint, if the quantity is a joint's.
        joint: Option<usize>,
        /// The quantity at fault.
        quantity: Quantity,
    },
    /// A vector or buffer has the wrong length.
    DimensionMismatch {
        /// The quantity at fault.
        quantity: Quantity,
        /// The length required.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A controller's model of the robot has another number of joints than
    /// the robot it drives (and the motion it tracks).
    ModelJoints {
        /// The joints of the controller's model.
        model: usize,
        /// The joints of the robot driven, or of the motion tracked.
        joints: usize,
    },
    /// More joints than the robot's fixed capacity.
    TooManyJoints {
        /// The capacity `N` of `Robot<N>`.
        capacity: usize,
        /// The number of joints given.
        found: usize,
    },
    /// The robot has no joints.
    NoJoints,
    /// A frame index past the last frame.
    NoSuchFrame {
        /// The index asked for.
        index: usize,
        /// The last valid index.
        last: usize,
    },
    /// A number of a sample along a motion (a state or a torque) is NaN or
    /// infinite: the motion or the torques overflowed at that time.
    NonFiniteSample {
        /// Time of the sample, s.
        t: f64,
        /// The joint, if the quantity is a joint's.
        joint: Option<usize>,
        /// The quantity at fault.
        quantity: Quantity,
    },
    /// The mass matrix is singular: a chain of massless links with no armature.
    SingularMassMatrix {
        /// The first joint whose pivot vanished.
        joint: usize,
    },
    /// Waypoint or sample times do not increase.
    TimesNotIncreasing {
        /// Index of the first time that does not increase.
        index: usize,
    },
    /// A step size, duration or tolerance that must be positive is not.
    NotPositive {
        /// The quantity at fault.
        quantity: Quantity,
        /// Its value.
        value: f64,
    },
    /// An arc of a Cartesian path whose start, via point and end are on one line.
    DegenerateArc {
        /// The segment (0-based), from waypoint `segment` to `segment + 1`.
        segment: usize,
    },
    /// A pose of a Cartesian path that inverse kinematics cannot reach.
    PathUnreachable {
        /// The segment (0-based), from waypoint `segment` to `segment + 1`.
        segment: usize,
        /// The time on the path, s.
        time: f64,
        /// How far from the pose the nearest q found puts the frame's origin, m.
        distance: f64,
        /// And its rotation, rad.
        angle: f64,
    },
    /// A pose of a Cartesian path reached only past a joint's limit, or by a
    /// jump of the joint from the sample before.
    PathJointLimit {
        /// The joint.
        joint: usize,
        /// The segment (0-based), from waypoint `segment` to `segment + 1`.
        segment: usize,
        /// The time on the path, s.
        time: f64,
    },
    /// A pose of a Cartesian path too near a singularity.
    PathSingular {
        /// The segment (0-based), from waypoint `segment` to `segment + 1`.
        segment: usize,
        /// The time on the path, s.
        time: f64,
        /// Yoshikawa's manipulability there.
        manipulability: f64,
        /// The least allowed.
        threshold: f64,
    },
    /// A time grid with more samples than a run may make.
    TooManySamples {
        /// Samples asked for.
        samples: f64,
        /// The most allowed.
        limit: usize,
    },
    /// An adaptive integration could not meet its tolerance.
    StepTooSmall {
        /// Time reached, s.
        t: f64,
        /// The step size, s.
        step: f64,
    },
    /// The adaptive integrator took more steps than a run may take.
    TooManySteps {
        /// Time reached, s.
        t: f64,
        /// Steps taken, accepted and rejected.
        steps: usize,
    },
    /// A forward simulation diverged: its state left the range of float64,
    /// or grew by orders of magnitude and could not go on.
    Diverged {
        /// The time of the last state that was still sound, s.
        t: f64,
        /// The step that left it, s.
        step: f64,
    },
    /// The payload's mass properties are not those of a body.
    InvalidPayload {
        /// What is wrong with it.
        fault: PayloadFault,
    },
    /// The closed form of the 3-axis SCARA was asked of a robot of another shape.
    NotScara {
        /// What differs from the seed's SCARA.
        mismatch: ScaraMismatch,
    },
    /// Analytic inverse kinematics was asked of a robot no closed form fits.
    NoAnalyticIk {
        /// What the robot has that the closed forms do not allow.
        mismatch: AnalyticMismatch,
    },
}

/// What is wrong with a payload's mass properties.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum PayloadFault {
    /// Its mass or centre of mass is not finite.
    NonFinite,
    /// Its mass is negative.
    NegativeMass(f64),
    /// Its inertia is not a finite number.
    InertiaNonFinite,
    /// Its inertia is not symmetric.
    InertiaNotSymmetric,
    /// Its inertia has a negative principal moment (the most negative).
    InertiaNotPositive(f64),
    /// A principal moment of its inertia overflows a float64.
    InertiaOverflow,
    /// Its principal moments violate the triangle inequality.
    InertiaTriangle([f64; 3]),
    /// Combined with the tool's link, its mass properties overflow.
    Overflow,
}

/// How a robot differs from the seed's SCARA, where the closed form does not apply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ScaraMismatch {
    /// It does not have three joints, revolute, revolute, prismatic.
    JointTypes,
    /// Its joints do not form a chain.
    NotAChain,
    /// Gravity is not along frame 0's z axis.
    Gravity,
    /// The seed's links with this robot's masses and lengths are no rigid bodies.
    NotRigid,
    /// A joint's geometry is not the seed's.
    Geometry {
        /// The first joint whose frame differs.
        joint: usize,
    },
    /// An arm (joint 0 or 1) is not a thin rod with its centre of mass half-way.
    ArmNotRod {
        /// The joint whose link it is.
        joint: usize,
    },
    /// The quill (joint 2) has its centre of mass off its axis, or inertia about it.
    QuillOffAxis {
        /// The joint whose link it is.
        joint: usize,
    },
}

/// Why no closed form of inverse kinematics fits a robot (0-based joints;
/// angles between axes in rad, distances between them in m, at q = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum AnalyticMismatch {
    /// Its joints do not form one chain with the frame on the last link.
    NotAChain,
    /// Its joints are neither revolute, revolute, prismatic (and revolute),
    /// a SCARA's, nor six revolute ones.
    JointTypes,
    /// A SCARA's joint is not parallel to joint 0.
    NotParallel {
        /// The joint.
        joint: usize,
        /// The angle between its axis and joint 0's, rad.
        angle: f64,
    },
    /// A SCARA's joints 0 and 1 turn about one line: it has no arm between them.
    CoincidentAxes,
    /// A 6R arm's joints 0, 1 and 2 are all parallel (with a spherical
    /// wrist), or joint 0 or joint 4 is parallel to joints 1–3 (with them
    /// parallel): it cannot turn out of their plane.
    FirstAxisParallel,
    /// A 6R arm that has neither a spherical wrist (joints 3, 4 and 5
    /// meeting in one point) nor joints 1, 2, 3 parallel with joints 4 and
    /// 5 meeting.
    SixAxis {
        /// How far joints 3, 4 and 5 are from meeting in one point, m
        /// (infinite where joints 3 and 4 are parallel).
        wrist: f64,
        /// The largest angle between joint 1 and joints 2 and 3, rad.
        parallel: f64,
        /// The distance between joints 4 and 5, m (infinite where they are parallel).
        forearm: f64,
    },
}

/// How an error is reported: the kind of fault, whatever its variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Category {
    /// The robot model is not a valid one: a negative mass, an inertia no
    /// body has, a parent after its child, a payload that is no body.
    Model,
    /// The robot has no joints, or more than the build's capacity.
    Size,
    /// An argument has the wrong length.
    Dimension,
    /// A motion's or a run's setting is not valid: times, a step, a
    /// duration, tolerances or gains.
    Motion,
    /// A number is not finite: a state or torque given, a result that
    /// overflowed, or a simulation that diverged.
    Numerical,
    /// An adaptive integration could not meet its tolerances or its step budget.
    Integration,
    /// A method that does not apply to this robot (the SCARA closed form,
    /// analytic inverse kinematics).
    NotApplicable,
    /// A frame the robot does not have.
    Frame,
}

impl Error {
    /// The error's sentence with each joint named by `names[i]` (as its
    /// `Display` prints it, so a front end passes names quoted as it shows
    /// them) in place of "joint {i}"; a joint past the end of `names` keeps
    /// its index.
    ///
    /// ```
    /// use scara_core::{Error, Quantity};
    /// let err = Error::ParentOrder { joint: 1, parent: 1 };
    /// assert_eq!(err.to_string(), "joint 1: parent is joint 1, but a parent must come before its children");
    /// let names = ["\"shoulder\"", "\"elbow\""];
    /// assert_eq!(
    ///     err.display_with(&names).to_string(),
    ///     "joint \"elbow\": parent is joint \"elbow\", but a parent must come before its children"
    /// );
    /// ```
    pub fn display_with<'a, S: fmt::Display>(&'a self, names: &'a [S]) -> Named<'a, S> {
        Named { error: self, names, leading_joint: true }
    }

    /// The kind of fault, by which front ends pick an exception class or an
    /// exit code (one mapping, instead of one list of variants per front end).
    pub fn category(&self) -> Category {
        use Quantity as Q;
        match *self {
            Error::DimensionMismatch { .. } | Error::ModelJoints { .. } => Category::Dimension,
            Error::NotScara { .. } | Error::NoAnalyticIk { .. } => Category::NotApplicable,
            Error::NoSuchFrame { .. } => Category::Frame,
            Error::NoJoints | Error::TooManyJoints { .. } => Category::Size,
            Error::TimesNotIncreasing { .. }
            | Error::NotPositive { .. }
            | Error::TooManySamples { .. }
            | Error::DegenerateArc { .. }
            | Error::PathUnreachable { .. }
            | Error::PathJointLimit { .. }
            | Error::PathSingular { .. } => Category::Motion,
            Error::NonFinite { quantity: Q::Time | Q::Step | Q::Tolerance | Q::Gain, .. } => Category::Motion,
            Error::StepTooSmall { .. } | Error::TooManySteps { .. } => Category::Integration,
            Error::Diverged { .. } | Error::NonFiniteSample { .. } => Category::Numerical,
            Error::NonFinite { quantity, .. } if quantity.is_state_or_result() => Category::Numerical,
            _ => Category::Model,
        }
    }
}

impl Quantity {
    /// Whether the quantity is a joint state, a torque or a computed result
    /// (an output, such as a regressor), rather than a parameter of the model
    /// or of a run.
    pub const fn is_state_or_result(self) -> bool {
        matches!(
            self,
            Quantity::Position
                | Quantity::Velocity
                | Quantity::Acceleration
                | Quantity::Torque
                | Quantity::MassMatrix
                | Quantity::VelocityTerms
                | Quantity::GravityTorques
                | Quantity::CoriolisMatrix
                | Quantity::Pose
                | Quantity::Jacobian
                | Quantity::Output
        )
    }
}

/// An [`Error`]'s sentence with its joints named ([`Error::display_with`]).
#[derive(Clone, Copy, Debug)]
pub struct Named<'a, S> {
    error: &'a Error,
    names: &'a [S],
    leading_joint: bool,
}

impl<S> Named<'_, S> {
    /// The sentence without the joint it starts with ("joint 2: "), for a
    /// front end that shows the joint apart (a file's location line); a
    /// joint inside the sentence stays.
    pub fn without_leading_joint(mut self) -> Self {
        self.leading_joint = false;
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.display_with::<&str>(&[]).fmt(f)
    }
}

impl core::error::Error for Error {}

impl<S: fmt::Display> fmt::Display for Named<'_, S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let joint = |i: usize| JointName { index: i, names: self.names };
        let lead = |f: &mut fmt::Formatter<'_>, i: Option<usize>| match i {
            Some(i) if self.leading_joint => write!(f, "{}: ", joint(i)),
            _ => Ok(()),
        };
        match *self.error {
            Error::NonFinite { joint, quantity } => {
                lead(f, joint)?;
                write!(f, "{quantity} is not a finite number")
            }
            Error::Negative { joint, quantity, value } => {
                lead(f, Some(joint))?;
                write!(f, "{quantity} is {}, but must be zero or positive", Number(value))
            }
            Error::CoulombSign { joint, quantity, value } => {
                lead(f, Some(joint))?;
                write!(
                    f,
                    "{quantity} at negative speed is {}, but must be zero or negative (it is signed as it adds to τ: \
                     [at q̇ > 0, at q̇ < 0])",
                    Number(value)
                )
            }
            Error::MotorNeverTurns { joint } => {
                lead(f, Some(joint))?;
                f.write_str(
                    "gear_ratio is 0, but the joint has a motor (motor_inertia, motor_viscous or motor_coulomb): a \
                     motor that never turns drives nothing",
                )
            }
            Error::InertiaNotSymmetric { joint, row, col } => {
                lead(f, Some(joint))?;
                write!(f, "inertia is not symmetric (I[{row}][{col}] ≠ I[{col}][{row}])")
            }
            Error::InertiaNotPositive { joint, moment } => {
                lead(f, Some(joint))?;
                write!(f, "inertia is not positive semi-definite (principal moment {} kg·m²)", Number(moment))
            }
            Error::InertiaOverflow { joint, largest } => {
                lead(f, Some(joint))?;
                write!(
                    f,
                    "inertia has a principal moment past the range of float64 (entries of {} kg·m²)",
                    Number(largest)
                )
            }
            Error::InertiaTriangle { joint, moments } => {
                lead(f, Some(joint))?;
                write!(
                    f,
                    "inertia violates the triangle inequality: principal moments {} kg·m², each must be at most the \
                     sum of the other two",
                    Moments(moments)
                )
            }
            Error::ParentOrder { joint: i, parent } => {
                lead(f, Some(i))?;
                write!(f, "parent is {}, but a parent must come before its children", joint(parent))
            }
            Error::LimitsReversed { joint, lower, upper } => {
                lead(f, Some(joint))?;
                write!(f, "limits are [{}, {}]: the lower limit is above the upper", Number(lower), Number(upper))
            }
            Error::NotARotation { joint, quantity } => {
                lead(f, joint)?;
                write!(f, "{quantity} has a rotation that is not a proper rotation")
            }
            Error::DimensionMismatch { quantity, expected, found } => {
                write!(f, "{quantity} has length {found}, expected {expected}")
            }
            Error::ModelJoints { model, joints } => write!(
                f,
                "the controller's model has {model} joints, but the robot it drives (and the motion it tracks) has \
                 {joints}: give it a model of the same robot"
            ),
            Error::TooManyJoints { capacity, found } => {
                write!(f, "the robot has {found} joints, more than this build's capacity of {capacity}")
            }
            Error::NoJoints => f.write_str("the robot has no joints"),
            Error::NoSuchFrame { index, last } => {
                write!(f, "frame {index} does not exist: the robot has frames 0 to {last}")
            }
            Error::NonFiniteSample { t, joint, quantity } => {
                write!(f, "at t = {} s: ", Seconds(t))?;
                lead(f, joint)?;
                write!(f, "{quantity} is not a finite number")
            }
            Error::SingularMassMatrix { joint: i } => write!(
                f,
                "the mass matrix is singular at {}: it and the links it moves have no mass or inertia along its axis, \
                 and it has no armature",
                joint(i)
            ),
            Error::TimesNotIncreasing { index } => {
                write!(f, "time {index} is not after the one before it: times must increase strictly")
            }
            Error::NotPositive { quantity, value } => {
                write!(f, "{quantity} is {}, but must be positive", Number(value))
            }
            Error::DegenerateArc { segment } => write!(
                f,
                "the arc from waypoint {segment} to {} has its via point on the line through its ends: no circle passes \
                 through them",
                segment + 1
            ),
            Error::PathUnreachable { segment, time, distance, angle } => write!(
                f,
                "at t = {} s, between waypoints {segment} and {}, the pose is out of reach: the nearest the frame gets \
                 is {} m and {} rad from it",
                Seconds(time),
                segment + 1,
                Number(distance),
                Number(angle)
            ),
            Error::PathJointLimit { joint: i, segment, time } => write!(
                f,
                "at t = {} s, between waypoints {segment} and {}, the path needs {} past its limit or a jump of it",
                Seconds(time),
                segment + 1,
                joint(i)
            ),
            Error::PathSingular { segment, time, manipulability, threshold } => write!(
                f,
                "at t = {} s, between waypoints {segment} and {}, the pose is too near a singularity: manipulability \
                 {}, below {}",
                Seconds(time),
                segment + 1,
                Number(manipulability),
                Number(threshold)
            ),
            Error::TooManySamples { samples, limit } => write!(
                f,
                "{} samples (duration / dt + 1) is more than the {limit} a run may make: lengthen dt",
                Number(samples)
            ),
            Error::StepTooSmall { t, step } => write!(
                f,
                "the step size fell to {} s at t = {} s: the tolerances cannot be met",
                Seconds(step),
                Seconds(t)
            ),
            Error::TooManySteps { t, steps } => write!(
                f,
                "the adaptive integrator took {steps} steps and reached only t = {} s: the problem is stiff or the \
                 tolerances too tight (loosen them, or use a fixed step)",
                Seconds(t)
            ),
            Error::Diverged { t, step } => write!(
                f,
                "the simulation diverged at t = {} s with a step of {} s: the state left the range of float64 or \
                 grew by orders of magnitude and could not go on (shorten the step, or check the gains, the initial state \
                 and the torques)",
                Seconds(t),
                Seconds(step)
            ),
            Error::InvalidPayload { fault } => {
                f.write_str("payload: ")?;
                match fault {
                    PayloadFault::NonFinite => f.write_str("a number is not finite"),
                    PayloadFault::NegativeMass(m) => write!(f, "mass is {}, but must be zero or positive", Number(m)),
                    PayloadFault::InertiaNonFinite => f.write_str("inertia is not a finite number"),
                    PayloadFault::InertiaNotSymmetric => f.write_str("inertia is not symmetric"),
                    PayloadFault::InertiaNotPositive(m) => {
                        write!(f, "inertia is not positive semi-definite (principal moment {} kg·m²)", Number(m))
                    }
                    PayloadFault::InertiaOverflow => {
                        f.write_str("inertia has a principal moment past the range of float64")
                    }
                    PayloadFault::InertiaTriangle(moments) => write!(
                        f,
                        "inertia violates the triangle inequality: principal moments {} kg·m², each must be at most \
                         the sum of the other two",
                        Moments(moments)
                    ),
                    PayloadFault::Overflow => f.write_str("combined with the tool's link it overflows"),
                }
            }
            Error::NotScara { mismatch } => {
                f.write_str("the SCARA closed form does not apply: ")?;
                match mismatch {
                    ScaraMismatch::JointTypes => f.write_str("it needs three joints: revolute, revolute, prismatic"),
                    ScaraMismatch::NotAChain => f.write_str("its joints must form a chain"),
                    ScaraMismatch::Gravity => f.write_str("gravity must be along frame 0's z axis"),
                    ScaraMismatch::NotRigid => f.write_str("its links are not rigid bodies"),
                    ScaraMismatch::Geometry { joint: i } => write!(
                        f,
                        "the geometry of {} is not the seed's (DH α₁ = 180°, all other angles and offsets 0)",
                        joint(i)
                    ),
                    ScaraMismatch::ArmNotRod { joint: i } => write!(
                        f,
                        "the link of {} must be a thin rod along its arm with the centre of mass half-way",
                        joint(i)
                    ),
                    ScaraMismatch::QuillOffAxis { joint: i } => write!(
                        f,
                        "the link of {} must have its centre of mass on the joint's axis and no inertia about it",
                        joint(i)
                    ),
                }
            }
            Error::NoAnalyticIk { mismatch } => analytic_mismatch(f, mismatch, joint),
        }
    }
}

/// The sentence of an [`AnalyticMismatch`], each joint named by `joint`.
fn analytic_mismatch<J: fmt::Display>(
    f: &mut fmt::Formatter<'_>,
    mismatch: AnalyticMismatch,
    joint: impl Fn(usize) -> J,
) -> fmt::Result {
    f.write_str("no analytic inverse kinematics fits the robot: ")?;
    match mismatch {
        AnalyticMismatch::NotAChain => f.write_str("its joints must form one chain with the frame on the last link"),
        AnalyticMismatch::JointTypes => {
            f.write_str("it needs joints revolute, revolute, prismatic (and revolute), a SCARA, or six revolute joints")
        }
        AnalyticMismatch::NotParallel { joint: i, angle } => write!(
            f,
            "a SCARA needs every axis parallel to that of {}, but {} is {} rad from parallel",
            joint(0),
            joint(i),
            Number(angle)
        ),
        AnalyticMismatch::CoincidentAxes => {
            write!(f, "a SCARA needs an arm between {} and {}, but their axes are one line", joint(0), joint(1))
        }
        AnalyticMismatch::FirstAxisParallel => write!(
            f,
            "{} is parallel to {}: the arm cannot turn out of the plane of its parallel joints",
            joint(0),
            joint(1)
        ),
        AnalyticMismatch::SixAxis { wrist, parallel, forearm } => write!(
            f,
            "a 6R arm needs {j3}, {j4} and {j5} to meet in one point (a spherical wrist), or {j1}, {j2} and {j3} \
             parallel with {j4} and {j5} meeting; {j3}, {j4} and {j5} are {} m from one point, {j1}, {j2} and {j3} \
             {} rad from parallel, {j4} and {j5} {} m apart",
            Number(wrist),
            Number(parallel),
            Number(forearm),
            j1 = joint(1),
            j2 = joint(2),
            j3 = joint(3),
            j4 = joint(4),
            j5 = joint(5),
        ),
    }
}

/// "joint {name}", or "joint {i}" where the joint has no name.
struct JointName<'a, S> {
    index: usize,
    names: &'a [S],
}

impl<S: fmt::Display> fmt::Display for JointName<'_, S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.names.get(self.index) {
            Some(name) => write!(f, "joint {name}"),
            None => write!(f, "joint {}", self.index),
        }
    }
}

/// A number as a sentence shows it: plainly from 10⁻⁴ to 10¹⁵ (and 0),
/// else with an exponent, so that 1e308 is not three hundred digits.
struct Number(f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// Principal moments as `[a, b, c]`, as Rust's `{:?}` writes them (`1.0`,
/// `1e308`): a moment is never three hundred digits long.
struct Moments([f64; 3]);

impl fmt::Display for Moments {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", self.0)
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
            | Error::InertiaOverflow { joint, .. }
            | Error::InertiaTriangle { joint, .. }
            | Error::ParentOrder { joint, .. }
            | Error::LimitsReversed { joint, .. }
            | Error::SingularMassMatrix { joint }
            | Error::MotorNeverTurns { joint }
            | Error::PathJointLimit { joint, .. } => Some(joint),
            Error::NotScara {
                mismatch:
                    ScaraMismatch::Geometry { joint }
                    | ScaraMismatch::ArmNotRod { joint }
                    | ScaraMismatch::QuillOffAxis { joint },
            } => Some(joint),
            Error::NoAnalyticIk { mismatch: AnalyticMismatch::NotParallel { joint, .. } } => Some(joint),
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
            Error::InertiaNotSymmetric { .. }
            | Error::InertiaNotPositive { .. }
            | Error::InertiaOverflow { .. }
            | Error::InertiaTriangle { .. } => Some(Quantity::Inertia),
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

//! Every validation error, produced and checked for the joint and quantity it names.

use scara_core::nalgebra::{DMatrix, Isometry3, Matrix3, Matrix4, Quaternion, Translation3, Unit, Vector3};
use scara_core::{
    closed_form_into, forward_kinematics_into, jacobian_into, lagrange_mass_matrix_into, rnea_into, robots, Error,
    Frame, Friction, Joint, JointType, Limits, Link, Quantity, Robot, State, Workspace,
};

fn good() -> Joint {
    Joint::dh(JointType::Revolute, 0.0, 0.1, 0.5, 0.0).with_link(Link::rod(
        1.0,
        0.5,
        scara_core::Axis::X,
        Vector3::zeros(),
    ))
}

/// Builds a two-joint chain whose second joint is `bad`, and returns the error.
fn error_of(bad: Joint) -> Error {
    Robot::<4>::chain(&[good(), bad]).expect_err("the robot must be refused")
}

fn assert_names(err: Error, joint: Option<usize>, quantity: Quantity) {
    assert_eq!(err.joint(), joint, "{err}");
    assert_eq!(err.quantity(), Some(quantity), "{err}");
    let text = err.to_string();
    if let Some(j) = joint {
        assert!(text.contains(&format!("joint {j}")), "message names the joint: {text}");
    }
}

#[test]
fn non_finite_numbers() {
    let cases = [
        (good().with_link(Link::point_mass(f64::NAN, Vector3::zeros())), Quantity::Mass),
        (good().with_link(Link::point_mass(1.0, Vector3::new(0.0, f64::INFINITY, 0.0))), Quantity::CenterOfMass),
        (good().with_link(Link::new(1.0, Vector3::zeros(), Matrix3::from_element(f64::NAN))), Quantity::Inertia),
        (Joint::dh(JointType::Revolute, 0.0, f64::NAN, 0.0, 0.0), Quantity::Placement),
        (Joint::dh(JointType::Revolute, 0.0, 0.0, f64::INFINITY, 0.0), Quantity::LinkFrame),
        (good().with_friction(f64::NAN, 0.0), Quantity::Viscous),
        (good().with_armature(f64::INFINITY), Quantity::Armature),
        (good().with_limits(Limits { position: Some([f64::NAN, 1.0]), ..Limits::default() }), Quantity::PositionLimits),
    ];
    for (joint, quantity) in cases {
        let err = error_of(joint);
        assert!(matches!(err, Error::NonFinite { .. }), "{err:?}");
        assert_names(err, Some(1), quantity);
    }
    let err = robots::seed_scara::<3>().with_gravity(Vector3::new(0.0, f64::NAN, 0.0)).unwrap_err();
    assert_eq!(err, Error::NonFinite { joint: None, quantity: Quantity::Gravity });
    let err = robots::seed_scara::<3>().with_base(Isometry3::translation(f64::NAN, 0.0, 0.0)).unwrap_err();
    assert_eq!(err, Error::NonFinite { joint: None, quantity: Quantity::Base });
    let err = robots::seed_scara::<3>().with_tool(Isometry3::translation(0.0, 0.0, f64::INFINITY)).unwrap_err();
    assert_eq!(err, Error::NonFinite { joint: None, quantity: Quantity::Tool });
}

#[test]
fn negative_quantities() {
    let cases = [
        (good().with_link(Link::point_mass(-1.0, Vector3::zeros())), Quantity::Mass),
        (good().with_friction(-0.1, 0.0), Quantity::Viscous),
        (good().with_friction(0.0, -0.1), Quantity::Coulomb),
        (good().with_armature(-0.5), Quantity::Armature),
        (good().with_limits(Limits { velocity: Some(-1.0), ..Limits::default() }), Quantity::VelocityLimit),
        (good().with_limits(Limits { effort: Some(-1.0), ..Limits::default() }), Quantity::EffortLimit),
    ];
    for (joint, quantity) in cases {
        let err = error_of(joint);
        assert!(matches!(err, Error::Negative { joint: 1, value, .. } if value < 0.0), "{err:?}");
        assert_names(err, Some(1), quantity);
    }
}

#[test]
fn impossible_inertias() {
    let with_inertia = |i: Matrix3<f64>| good().with_link(Link::new(1.0, Vector3::zeros(), i));
    let err = error_of(with_inertia(Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)));
    assert_eq!(err, Error::InertiaNotSymmetric { joint: 1, row: 0, col: 1 });
    assert_names(err, Some(1), Quantity::Inertia);

    let err = error_of(with_inertia(Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -0.5))));
    assert!(matches!(err, Error::InertiaNotPositive { joint: 1, moment } if (moment + 0.5).abs() < 1e-12), "{err:?}");
    assert_names(err, Some(1), Quantity::Inertia);

    // No rigid body has moments (1, 1, 3): built as given, listed, refused by the strict check.
    let strict = |i: Matrix3<f64>| Robot::<4>::chain(&[good(), with_inertia(i)]).unwrap().check_triangle_inequality();
    let impossible = Robot::<4>::chain(&[good(), with_inertia(Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0)))])
        .expect("computed as given");
    assert_eq!(impossible.triangle_violations().collect::<Vec<_>>(), [(Some(1), [1.0, 1.0, 3.0])]);
    let err = impossible.check_triangle_inequality().unwrap_err();
    assert!(matches!(err, Error::InertiaTriangle { joint: 1, .. }), "{err:?}");
    assert_names(err, Some(1), Quantity::Inertia);

    // The limiting cases are bodies: a thin rod (0, I, I) and a flat plate (a, b, a + b),
    // also when printed to seven digits or left with rounding dust.
    for moments in [[0.0, 2.0, 2.0], [1.0, 2.0, 3.0], [0.1, 0.2, 0.3000001], [-5.4e-20, 0.0, 0.0]] {
        strict(Matrix3::from_diagonal(&Vector3::from(moments))).unwrap();
    }
    let err = strict(Matrix3::from_diagonal(&Vector3::new(0.1, 0.2, 0.3001))).unwrap_err();
    assert!(matches!(err, Error::InertiaTriangle { joint: 1, .. }), "{err:?}");
}

#[test]
fn parents_must_come_first() {
    let err = Robot::<4>::tree(&[good(), good().with_parent(Some(1))]).unwrap_err();
    assert_eq!(err, Error::ParentOrder { joint: 1, parent: 1 });
    assert_names(err, Some(1), Quantity::Parent);
    let err = Robot::<4>::tree(&[good(), good().with_parent(Some(0)), good().with_parent(Some(5))]).unwrap_err();
    assert_eq!(err, Error::ParentOrder { joint: 2, parent: 5 });
}

#[test]
fn reversed_limits() {
    let err = error_of(good().with_limits(Limits { position: Some([1.0, -1.0]), ..Limits::default() }));
    assert_eq!(err, Error::LimitsReversed { joint: 1, lower: 1.0, upper: -1.0 });
    assert_names(err, Some(1), Quantity::PositionLimits);
    // Infinite bounds mean no limit on that side.
    Robot::<4>::chain(&[good().with_limits(Limits { position: Some([f64::NEG_INFINITY, 1.0]), ..Limits::default() })])
        .unwrap();
}

#[test]
fn rotations_must_be_proper() {
    let skewed = Unit::new_unchecked(Quaternion::new(2.0, 0.0, 0.0, 0.0));
    let mut joint = good();
    joint.placement = Isometry3::from_parts(Translation3::identity(), skewed);
    let err = error_of(joint);
    assert_eq!(err, Error::NotARotation { joint: Some(1), quantity: Quantity::Placement });
    assert_names(err, Some(1), Quantity::Placement);
    let err = robots::seed_scara::<3>().with_base(Isometry3::from_parts(Translation3::identity(), skewed)).unwrap_err();
    assert_eq!(err, Error::NotARotation { joint: None, quantity: Quantity::Base });
}

#[test]
fn sizes_of_robots() {
    assert_eq!(Robot::<4>::chain(&[]).unwrap_err(), Error::NoJoints);
    assert_eq!(Robot::<2>::chain(&[good(); 3]).unwrap_err(), Error::TooManyJoints { capacity: 2, found: 3 });
    assert_eq!(Robot::<2>::tree(&[good(); 3]).unwrap_err(), Error::TooManyJoints { capacity: 2, found: 3 });
}

#[test]
fn vectors_of_the_wrong_length() {
    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();
    let (ok, short) = ([0.0; 3], [0.0; 2]);
    let mut tau = [0.0; 3];
    let mismatch = |quantity, found| Error::DimensionMismatch { quantity, expected: 3, found };
    type Case<'a> = (&'a [f64], &'a [f64], &'a [f64], Quantity);
    let cases: [Case; 3] = [
        (&short, &ok, &ok, Quantity::Position),
        (&ok, &short, &ok, Quantity::Velocity),
        (&ok, &ok, &short, Quantity::Acceleration),
    ];
    for (q, qd, qdd, quantity) in cases {
        let err = rnea_into(&robot, &mut ws, &State::new(q, qd), qdd, Friction::Included, &mut tau).unwrap_err();
        assert_eq!(err, mismatch(quantity, 2));
        assert_eq!(err.quantity(), Some(quantity));
        let err = closed_form_into(&robot, &State::new(q, qd), qdd, Friction::Included, &mut tau).unwrap_err();
        assert_eq!(err, mismatch(quantity, 2));
    }
    let err = rnea_into(&robot, &mut ws, &State::new(&ok, &ok), &ok, Friction::Included, &mut [0.0; 4]).unwrap_err();
    assert_eq!(err, mismatch(Quantity::Torque, 4));
    let mut d = DMatrix::zeros(3, 2);
    assert_eq!(
        lagrange_mass_matrix_into(&robot, &mut ws, &ok, d.as_view_mut()).unwrap_err(),
        mismatch(Quantity::Output, 2)
    );
    let mut frames = [Matrix4::zeros(); 2];
    assert_eq!(forward_kinematics_into(&robot, &mut ws, &ok, &mut frames).unwrap_err(), mismatch(Quantity::Output, 2));
    let mut j = DMatrix::zeros(6, 3);
    let err = jacobian_into(&robot, &mut ws, &ok, Frame::Link(3), j.as_view_mut()).unwrap_err();
    assert_eq!(err, Error::NoSuchFrame { index: 3, last: 2 });
    assert_eq!(err.quantity(), Some(Quantity::Frame));
}

/// Every call that takes a state checks both of its lengths against the
/// robot, and its error names the one that is wrong.
#[test]
fn every_state_is_checked_by_its_call() {
    use scara_core::simulate::{forward, Integrator, TimeGrid, ZeroTorque};
    use scara_core::{
        aba_into, coriolis_matrix_into, forward_dynamics_derivatives_into, forward_dynamics_into, jacobian_dot_into,
        kinetic_energy, lagrange_into, parameter_count, regressor_into, rnea_batch_into, rnea_derivatives_into,
        rnea_with_wrenches_into, velocity_terms_into, BatchWorkspace, Wrenches,
    };
    type Call = fn(&Robot<3>, &mut Workspace<3>, &State<'_>) -> Result<(), Error>;
    const F: Friction = Friction::Included;
    let calls: [(&str, Call); 15] = [
        ("rnea", |r, ws, s| rnea_into(r, ws, s, &[0.0; 3], F, &mut [0.0; 3])),
        ("wrenches", |r, ws, s| rnea_with_wrenches_into(r, ws, s, &[0.0; 3], F, &Wrenches::default(), &mut [0.0; 3])),
        ("lagrange", |r, ws, s| lagrange_into(r, ws, s, &[0.0; 3], F, &mut [0.0; 3])),
        ("closed form", |r, _, s| closed_form_into(r, s, &[0.0; 3], F, &mut [0.0; 3])),
        ("forward", |r, ws, s| forward_dynamics_into(r, ws, s, &[0.0; 3], F, &mut [0.0; 3])),
        ("aba", |r, ws, s| aba_into(r, ws, s, &[0.0; 3], F, &mut [0.0; 3])),
        ("regressor", |r, ws, s| {
            regressor_into(r, ws, s, &[0.0; 3], F, DMatrix::zeros(3, parameter_count(3, F)).as_view_mut())
        }),
        ("rnea derivatives", |r, ws, s| {
            let [mut a, mut b, mut c] = [(); 3].map(|_| DMatrix::zeros(3, 3));
            rnea_derivatives_into(r, ws, s, &[0.0; 3], F, a.as_view_mut(), b.as_view_mut(), c.as_view_mut())
        }),
        ("forward derivatives", |r, ws, s| {
            let [mut a, mut b, mut c] = [(); 3].map(|_| DMatrix::zeros(3, 3));
            forward_dynamics_derivatives_into(r, ws, s, &[0.0; 3], F, a.as_view_mut(), b.as_view_mut(), c.as_view_mut())
        }),
        ("jacobian dot", |r, ws, s| jacobian_dot_into(r, ws, s, Frame::Tool, DMatrix::zeros(6, 3).as_view_mut())),
        ("coriolis", |r, ws, s| coriolis_matrix_into(r, ws, s, DMatrix::zeros(3, 3).as_view_mut())),
        ("velocity terms", |r, ws, s| velocity_terms_into(r, ws, s, &mut [0.0; 3])),
        ("kinetic energy", |r, ws, s| kinetic_energy(r, ws, s).map(drop)),
        ("batch", |r, ws, s| {
            let mut batch = BatchWorkspace::new();
            rnea_batch_into(r, ws, &mut batch, s, &[0.0; 3], F, &mut [0.0; 3])
        }),
        ("simulation", |r, ws, s| {
            let grid = TimeGrid::new(0.01, 0.01)?;
            forward(r, ws, &mut ZeroTorque, s, grid, Integrator::Rk4, F, |_| Ok(())).map(drop)
        }),
    ];
    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();
    let (ok, short, long) = ([0.0; 3], [0.0; 2], [0.0; 4]);
    for (name, call) in calls {
        assert_eq!(call(&robot, &mut ws, &State::new(&ok, &ok)), Ok(()), "{name}");
        for (state, quantity, found) in [
            (State::new(&short, &ok), Quantity::Position, 2),
            (State::new(&ok, &short), Quantity::Velocity, 2),
            (State::new(&ok, &long), Quantity::Velocity, 4),
        ] {
            let err = call(&robot, &mut ws, &state).expect_err(name);
            assert_eq!(err, Error::DimensionMismatch { quantity, expected: 3, found }, "{name}");
        }
    }
}

#[test]
fn closed_form_only_for_the_scara() {
    let puma: Robot<6> = robots::puma560();
    let err = closed_form_into(&puma, &State::new(&[0.0; 6], &[0.0; 6]), &[0.0; 6], Friction::Included, &mut [0.0; 6])
        .unwrap_err();
    assert!(matches!(err, Error::NotScara { .. }), "{err:?}");
    // A SCARA whose first arm is off-axis, or that is tilted, is not the seed's shape either.
    let mut joints = scara_core::ScaraParameters::SEED.joints();
    joints[0].link.com.y = 0.1;
    let robot: Robot<3> = Robot::chain(&joints).unwrap();
    let err = closed_form_into(&robot, &State::new(&[0.0; 3], &[0.0; 3]), &[0.0; 3], Friction::Included, &mut [0.0; 3]);
    assert!(matches!(err, Err(Error::NotScara { .. })));
    let tilted = robots::seed_scara::<3>().with_gravity(Vector3::new(1.0, 0.0, -9.81)).unwrap();
    let err =
        closed_form_into(&tilted, &State::new(&[0.0; 3], &[0.0; 3]), &[0.0; 3], Friction::Included, &mut [0.0; 3]);
    assert!(matches!(err, Err(Error::NotScara { .. })));
}

#[test]
fn inertias_near_the_float64_limit_are_refused_or_reported_without_negative_moments() {
    let with_inertia = |i: Matrix3<f64>| good().with_link(Link::new(1.0, Vector3::zeros(), i));
    // Every entry 1e308: finite, but its principal moment 3e308 is not.
    let err = error_of(with_inertia(Matrix3::repeat(1e308)));
    assert_eq!(err, Error::InertiaOverflow { joint: 1, largest: 1e308 });
    assert_names(err, Some(1), Quantity::Inertia);
    assert!(err.to_string().contains("1e308 kg·m²"), "{err}");
    // Off-diagonal 1e308 on a unit diagonal: moments of −1e308, no body at all.
    let off = Matrix3::new(1.0, 1e308, 1e308, 1e308, 1.0, 1e308, 1e308, 1e308, 1.0);
    let err = error_of(with_inertia(off));
    assert!(matches!(err, Error::InertiaNotPositive { joint: 1, moment } if moment < -1e307), "{err:?}");
    // The message prints such a number with its exponent, not three hundred digits.
    assert!(err.to_string().len() < 120, "{err}");
    // A large rank-one tensor is a body's as given (a rod), with a warning
    // whose moments are the rod's: none negative, none infinite.
    let rod = Robot::<4>::chain(&[good(), with_inertia(Matrix3::repeat(1e300))]).expect("computed as given");
    let (joint, moments) = rod.triangle_violations().next().expect("a rod breaks the triangle inequality");
    assert_eq!(joint, Some(1));
    assert!(moments.iter().all(|m| m.is_finite() && *m >= 0.0), "{moments:?}");
    assert!((moments.iter().sum::<f64>() - 3e300).abs() < 1e286, "{moments:?}");
    // The payload is held to the same rules.
    let arm = Robot::<4>::chain(&[good(), good()]).unwrap();
    let heavy = Link::new(1.0, Vector3::zeros(), Matrix3::repeat(1e308));
    assert_eq!(
        arm.with_payload(heavy).unwrap_err(),
        Error::InvalidPayload { fault: scara_core::PayloadFault::InertiaOverflow }
    );
}

#[test]
fn every_joint_an_error_names_is_named_through_display_with() {
    use scara_core::{Category, PayloadFault, ScaraMismatch};
    let names = ["\"shoulder\"", "\"elbow\"", "\"quill\""];
    let parent = Error::ParentOrder { joint: 2, parent: 1 };
    let shown = parent.display_with(&names).to_string();
    assert_eq!(shown, "joint \"quill\": parent is joint \"elbow\", but a parent must come before its children");
    assert_eq!(
        parent.display_with(&names).without_leading_joint().to_string(),
        "parent is joint \"elbow\", but a parent must come before its children"
    );
    // Past the names, the index stays; with none, Display is the indexed sentence.
    assert_eq!(
        Error::SingularMassMatrix { joint: 7 }.display_with(&names).to_string(),
        Error::SingularMassMatrix { joint: 7 }.to_string()
    );
    assert!(Error::SingularMassMatrix { joint: 1 }
        .display_with(&names)
        .to_string()
        .contains("singular at joint \"elbow\":"));
    // The closed form's refusal names the joint whose link differs, and says which.
    let mut quill = robots::seed_scara::<3>().joints().to_vec();
    quill[2].link.com.x = 0.1;
    let err = scara_core::ScaraParameters::from_robot(&Robot::<3>::chain(&quill).unwrap()).unwrap_err();
    assert_eq!(err, Error::NotScara { mismatch: ScaraMismatch::QuillOffAxis { joint: 2 } });
    assert_eq!(err.joint(), Some(2));
    assert!(err.display_with(&names).to_string().contains("the link of joint \"quill\""), "{err}");
    let mut arm = robots::seed_scara::<3>().joints().to_vec();
    arm[1].link.com.x = -0.2;
    let err = scara_core::ScaraParameters::from_robot(&Robot::<3>::chain(&arm).unwrap()).unwrap_err();
    assert_eq!(err, Error::NotScara { mismatch: ScaraMismatch::ArmNotRod { joint: 1 } });
    // A payload's faults are structured: the moments are numbers, not text.
    let err = Robot::<4>::chain(&[good()]).unwrap().with_payload(Link::point_mass(-2.0, Vector3::zeros())).unwrap_err();
    assert_eq!(err, Error::InvalidPayload { fault: PayloadFault::NegativeMass(-2.0) });
    assert_eq!(err.to_string(), "payload: mass is -2, but must be zero or positive");
    // One category per error, whatever the variant.
    let cases = [
        (Error::Negative { joint: 0, quantity: Quantity::Mass, value: -1.0 }, Category::Model),
        (err, Category::Model),
        (Error::NoJoints, Category::Size),
        (Error::DimensionMismatch { quantity: Quantity::Position, expected: 3, found: 2 }, Category::Dimension),
        (Error::ModelJoints { model: 6, joints: 3 }, Category::Dimension),
        (Error::NonFinite { joint: Some(1), quantity: Quantity::Position }, Category::Numerical),
        (Error::NonFinite { joint: None, quantity: Quantity::Step }, Category::Motion),
        (Error::NonFinite { joint: Some(1), quantity: Quantity::Mass }, Category::Model),
        (Error::Diverged { t: 1.0, step: 1e-3 }, Category::Numerical),
        (Error::StepTooSmall { t: 1.0, step: 1e-15 }, Category::Integration),
        (Error::NotScara { mismatch: ScaraMismatch::Gravity }, Category::NotApplicable),
        (Error::NoSuchFrame { index: 9, last: 3 }, Category::Frame),
        (Error::TimesNotIncreasing { index: 2 }, Category::Motion),
    ];
    for (err, category) in cases {
        assert_eq!(err.category(), category, "{err}");
    }
}

#[test]
fn with_payload_leaves_the_robot_it_is_called_on_as_it_was() {
    let arm = Robot::<4>::chain(&[good(), good()]).unwrap();
    let load = Link::point_mass(2.0, Vector3::new(0.0, 0.0, 0.1));
    let carrying = arm.with_payload(load).unwrap();
    assert_eq!(arm.payload(), Link::default());
    assert_eq!(carrying.payload(), load);
    let (q, qd, qdd) = ([0.3, -0.2], [0.0; 2], [1.0; 2]);
    let (mut bare, mut loaded) = ([0.0; 2], [0.0; 2]);
    rnea_into(&arm, &mut Workspace::new(), &State::new(&q, &qd), &qdd, Friction::Included, &mut bare).unwrap();
    rnea_into(&carrying, &mut Workspace::new(), &State::new(&q, &qd), &qdd, Friction::Included, &mut loaded).unwrap();
    assert!(bare.iter().zip(&loaded).any(|(a, b)| (a - b).abs() > 1e-3), "{bare:?} {loaded:?}");
}

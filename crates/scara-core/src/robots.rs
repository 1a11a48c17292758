//! Built-in robots: the seed's SCARA and the Puma 560.

use core::f64::consts::FRAC_PI_2;

use nalgebra::Vector3;

use crate::closed_form::ScaraParameters;
use crate::model::{Joint, JointType, Link, Robot};
use crate::state::State;

/// A joint state: positions, velocities and accelerations of every joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointState<const D: usize> {
    /// q, rad or m.
    pub q: [f64; D],
    /// q̇, rad/s or m/s.
    pub qd: [f64; D],
    /// q̈, rad/s² or m/s².
    pub qdd: [f64; D],
}

impl<const D: usize> JointState<D> {
    /// Its mechanical state (q, q̇), as the dynamics calls take it.
    pub fn state(&self) -> State<'_> {
        State::new(&self.q, &self.qd)
    }
}

/// The seed's state of its SCARA: q = (0, 0, 0.5 m), q̇ = (0.5, 0.25, 0.125),
/// q̈ = (1, 1, 1), where τ = (17/6 N·m, −1 N·m, 0.5 − 0.5·9.81 N).
pub const SEED_STATE: JointState<3> = JointState { q: [0.0, 0.0, 0.5], qd: [0.5, 0.25, 0.125], qdd: [1.0, 1.0, 1.0] };

/// The seed's 3-axis SCARA ([`ScaraParameters::SEED`]), no friction.
/// `N` must be at least 3, which the compiler checks.
///
/// # Examples
///
/// ```
/// use scara_core::{closed_form_into, rnea_into, robots, Friction, Robot, State, Workspace};
///
/// let robot: Robot<3> = robots::seed_scara();
/// let (q, qd, qdd) = ([0.7, -0.3, 0.4], [1.0, -0.5, 0.2], [0.3, 2.0, -1.0]);
/// let state = State::new(&q, &qd);
/// // Its closed form and Recursive Newton-Euler agree at any state.
/// let (mut by_rnea, mut by_closed_form) = ([0.0; 3], [0.0; 3]);
/// rnea_into(&robot, &mut Workspace::new(), &state, &qdd, Friction::Included, &mut by_rnea)?;
/// closed_form_into(&robot, &state, &qdd, Friction::Included, &mut by_closed_form)?;
/// for (a, b) in by_rnea.iter().zip(&by_closed_form) {
///     assert!((a - b).abs() < 1e-12);
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn seed_scara<const N: usize>() -> Robot<N> {
    const { assert!(N >= 3, "the SCARA needs a capacity of at least 3 joints") };
    match Robot::chain(&ScaraParameters::SEED.joints()) {
        Ok(robot) => robot,
        // The seed's parameters are valid; this arm only satisfies the type.
        Err(_) => unreachable!("the seed's SCARA is a valid robot"),
    }
}

/// The Unimation Puma 560 in standard DH, with the rigid-body parameters of
/// Armstrong, Khatib and Burdick (1986) exactly as the Robotics Toolbox
/// publishes them (`models.DH.Puma560()`, `mdl_puma560`): masses, centres
/// of mass in DH frame i, principal moments about the centre of mass. No
/// motor inertia, gearing or friction, and no joint limits.
///
/// Two of these inertias are not those of a rigid body, and are kept as
/// published, as every textbook prints them: link 1 is massless with
/// 0.35 kg·m² about its y axis and nothing about the others, and link 3's
/// moments (0.066, 0.086, 0.0125) kg·m² break the triangle inequality
/// (0.086 > 0.066 + 0.0125). Neither changes which torques are computable;
/// [`Robot::triangle_violations`] lists them. `N` must be at least 6.
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{crba_into, robots, Robot, Workspace};
///
/// let puma: Robot<6> = robots::puma560();
/// // The two published inertias that are no rigid body's, links 1 and 3 (0-based 0 and 2).
/// let faulty: Vec<_> = puma.triangle_violations().map(|(joint, _)| joint).collect();
/// assert_eq!(faulty, [Some(0), Some(2)]);
/// // Its mass matrix is symmetric at any q.
/// let mut m = [0.0; 36];
/// crba_into(&puma, &mut Workspace::new(), &[0.1, -0.7, 0.4, 1.2, -0.3, 0.8], DMatrixViewMut::from_slice(&mut m, 6, 6))?;
/// for i in 0..6 {
///     for k in 0..6 {
///         assert_eq!(m[i + 6 * k], m[k + 6 * i]);
///     }
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn puma560<const N: usize>() -> Robot<N> {
    const { assert!(N >= 6, "the Puma 560 needs a capacity of at least 6 joints") };
    let r = JointType::Revolute;
    let link = |m: f64, c: [f64; 3], i: [f64; 3]| {
        Link::from_components(m, Vector3::from(c), [i[0], i[1], i[2], 0.0, 0.0, 0.0])
    };
    let joints = [
        Joint::dh(r, 0.0, 0.0, 0.0, FRAC_PI_2).with_link(link(0.0, [0.0, 0.0, 0.0], [0.0, 0.35, 0.0])),
        Joint::dh(r, 0.0, 0.0, 0.4318, 0.0).with_link(link(17.4, [-0.3638, 0.006, 0.2275], [0.13, 0.524, 0.539])),
        Joint::dh(r, 0.0, 0.15005, 0.0203, -FRAC_PI_2).with_link(link(
            4.8,
            [-0.0203, -0.0141, 0.070],
            [0.066, 0.086, 0.0125],
        )),
        Joint::dh(r, 0.0, 0.4318, 0.0, FRAC_PI_2).with_link(link(0.82, [0.0, 0.019, 0.0], [1.8e-3, 1.3e-3, 1.8e-3])),
        Joint::dh(r, 0.0, 0.0, 0.0, -FRAC_PI_2).with_link(link(0.34, [0.0, 0.0, 0.0], [0.3e-3, 0.4e-3, 0.3e-3])),
        Joint::dh(r, 0.0, 0.0, 0.0, 0.0).with_link(link(0.09, [0.0, 0.0, 0.032], [0.15e-3, 0.15e-3, 0.04e-3])),
    ];
    match Robot::chain(&joints) {
        Ok(robot) => robot,
        Err(e) => unreachable!("the Puma 560 parameters are valid: {e}"),
    }
}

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

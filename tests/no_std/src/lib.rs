//! The seed SCARA's torques on a microcontroller: no std, no alloc.
#![no_std]

use scara_core::{lagrange_into, rnea_into, robots, Friction, Robot, Workspace};

/// Writes the seed SCARA's torques at the seed's state by RNEA into
/// `tau[0..3]` and by Euler-Lagrange into `tau[3..6]`; returns false on error.
#[no_mangle]
pub extern "C" fn scara_seed_torques(tau: &mut [f64; 6]) -> bool {
    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();
    let s = robots::SEED_STATE;
    let (by_rnea, by_lagrange) = tau.split_at_mut(3);
    rnea_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, by_rnea).is_ok()
        && lagrange_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, by_lagrange).is_ok()
}

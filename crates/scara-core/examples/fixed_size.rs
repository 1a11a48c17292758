//! A robot as a firmware holds it: a DH table of plain numbers in a `const`
//! (flash), built into a fixed-size `Robot<3>` and `Workspace<3>` on the
//! stack, and both dynamics algorithms run on it.
//!
//! ```sh
//! cargo run -p scara-core --example fixed_size
//! ```
//!
//! Nothing here needs a heap: run as above, scara-core is built with its
//! default features, which have no allocator API at all, and the `_into`
//! calls write into the caller's arrays (`tests/no_allocation.rs` counts
//! their allocations: none). The same code runs on a microcontroller; the
//! firmware in `tests/firmware` does it on an emulated Cortex-M4F.
use core::f64::consts::FRAC_PI_2;

use scara_core::nalgebra::Vector3;
use scara_core::{lagrange_into, rnea_into, Friction, Joint, JointType, Link, Robot, State, Workspace};

/// One row of the table: standard DH parameters and the link's inertial
/// parameters in DH frame i (SI units).
struct Row {
    theta: f64,
    d: f64,
    a: f64,
    alpha: f64,
    mass: f64,
    com: [f64; 3],
    /// The principal moments `[ixx, iyy, izz]` about the centre of mass,
    /// along the frame's axes.
    inertia: [f64; 3],
}

const fn revolute(d: f64, a: f64, alpha: f64, mass: f64, com: [f64; 3], inertia: [f64; 3]) -> Row {
    Row { theta: 0.0, d, a, alpha, mass, com, inertia }
}

/// A small three-axis arm: a vertical base axis, then shoulder and elbow
/// pitching with 0.3 m and 0.25 m links.
#[rustfmt::skip]
const ARM: [Row; 3] = [
    //        d    a     α          m    centre of mass       moments about it
    revolute(0.2, 0.0,  FRAC_PI_2, 2.0, [0.0,   -0.05, 0.0],  [4e-3, 3e-3,   4e-3]),
    revolute(0.0, 0.3,  0.0,       1.5, [-0.15,  0.0,  0.01], [1e-3, 1.2e-2, 1.2e-2]),
    revolute(0.0, 0.25, 0.0,       0.8, [-0.12,  0.0,  0.0],  [5e-4, 4.5e-3, 4.5e-3]),
];

fn build(table: &[Row; 3]) -> Result<Robot<3>, scara_core::Error> {
    let joint = |row: &Row| {
        let [ixx, iyy, izz] = row.inertia;
        let link = Link::from_components(row.mass, Vector3::from(row.com), [ixx, iyy, izz, 0.0, 0.0, 0.0]);
        Joint::dh(JointType::Revolute, row.theta, row.d, row.a, row.alpha).with_link(link)
    };
    Robot::chain(&[joint(&table[0]), joint(&table[1]), joint(&table[2])])
}

/// The torques at one state by RNEA and by Euler-Lagrange, in the caller's
/// arrays: the firmware's whole control-loop step.
fn torques(robot: &Robot<3>, ws: &mut Workspace<3>, tau: &mut [[f64; 3]; 2]) -> Result<(), scara_core::Error> {
    let q = [0.3, -0.6, 1.1];
    let qd = [0.5, -0.2, 0.8];
    let qdd = [1.0, 2.0, -1.5];
    let [by_rnea, by_lagrange] = tau;
    rnea_into(robot, ws, &State::new(&q, &qd), &qdd, Friction::Included, by_rnea)?;
    lagrange_into(robot, ws, &State::new(&q, &qd), &qdd, Friction::Included, by_lagrange)
}

fn main() -> Result<(), scara_core::Error> {
    let robot = build(&ARM)?;
    let mut ws = Workspace::new();
    let mut tau = [[0.0; 3]; 2];
    torques(&robot, &mut ws, &mut tau)?;

    let [by_rnea, by_lagrange] = tau;
    println!("robot and workspace: {} B on the stack", size_of::<Robot<3>>() + size_of::<Workspace<3>>());
    println!("rnea     (N·m): {by_rnea:?}");
    println!("lagrange (N·m): {by_lagrange:?}");
    let worst = by_rnea.iter().zip(&by_lagrange).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    println!("largest difference: {worst:.1e} N·m");
    // Two independent algorithms, one model: they agree to rounding.
    assert!(worst < 1e-12, "RNEA and Euler-Lagrange differ by {worst:e} N·m");
    Ok(())
}

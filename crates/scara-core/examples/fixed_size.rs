//! A robot as a firmware holds it: a DH table of plain numbers in a `const`
//! (flash), built into a fixed-size `Robot<3>` and `Workspace<3>` on the
//! stack, and both dynamics algorithms run on it without touching a heap.
//!
//! ```sh
//! cargo run -p scara-core --example fixed_size
//! ```
//!
//! On a host the example counts the heap allocations made while the robot is
//! built and its torques computed, and fails unless there are none: what runs
//! here runs on a microcontroller with no allocator at all (the firmware in
//! `tests/firmware` does it on an emulated Cortex-M4F).
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use scara_core::nalgebra::Vector3;
use scara_core::{lagrange_into, rnea_into, Friction, Joint, JointType, Link, Robot, Workspace};

/// One row of the table: standard DH parameters and the link's inertial
/// parameters in DH frame i (SI units).
struct Row {
    theta: f64,
    d: f64,
    a: f64,
    alpha: f64,
    mass: f64,
    com: [f64; 3],
    /// `[ixx, iyy, izz, ixy, ixz, iyz]` about the centre of mass.
    inertia: [f64; 6],
}

/// A small three-axis arm: a vertical base axis, then shoulder and elbow
/// pitching with 0.3 m and 0.25 m links.
const ARM: [Row; 3] = [
    Row {
        theta: 0.0,
        d: 0.2,
        a: 0.0,
        alpha: core::f64::consts::FRAC_PI_2,
        mass: 2.0,
        com: [0.0, -0.05, 0.0],
        inertia: [4e-3, 3e-3, 4e-3, 0.0, 0.0, 0.0],
    },
    Row {
        theta: 0.0,
        d: 0.0,
        a: 0.3,
        alpha: 0.0,
        mass: 1.5,
        com: [-0.15, 0.0, 0.01],
        inertia: [1e-3, 1.2e-2, 1.2e-2, 0.0, 0.0, 0.0],
    },
    Row {
        theta: 0.0,
        d: 0.0,
        a: 0.25,
        alpha: 0.0,
        mass: 0.8,
        com: [-0.12, 0.0, 0.0],
        inertia: [5e-4, 4.5e-3, 4.5e-3, 0.0, 0.0, 0.0],
    },
];

fn build(table: &[Row; 3]) -> Result<Robot<3>, scara_core::Error> {
    let joint = |row: &Row| {
        Joint::dh(JointType::Revolute, row.theta, row.d, row.a, row.alpha).with_link(Link::from_components(
            row.mass,
            Vector3::from(row.com),
            row.inertia,
        ))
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
    rnea_into(robot, ws, &q, &qd, &qdd, Friction::Included, by_rnea)?;
    lagrange_into(robot, ws, &q, &qd, &qdd, Friction::Included, by_lagrange)
}

fn main() -> Result<(), scara_core::Error> {
    let mut tau = [[0.0; 3]; 2];
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let robot = build(&ARM)?;
    let mut ws = Workspace::new();
    torques(&robot, &mut ws, &mut tau)?;
    let allocations = ALLOCATIONS.load(Ordering::SeqCst) - before;

    let [by_rnea, by_lagrange] = tau;
    println!("robot and workspace: {} B on the stack", size_of::<Robot<3>>() + size_of::<Workspace<3>>());
    println!("heap allocations:    {allocations}");
    println!("rnea     (N·m): {by_rnea:?}");
    println!("lagrange (N·m): {by_lagrange:?}");
    let worst = by_rnea.iter().zip(&by_lagrange).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    println!("largest difference: {worst:.1e} N·m");

    assert_eq!(allocations, 0, "building the robot and computing its torques allocated");
    // Two independent algorithms, one model: they agree to rounding.
    assert!(worst < 1e-12, "RNEA and Euler-Lagrange differ by {worst:e} N·m");
    Ok(())
}

/// The system allocator, counting: the example's proof that the dynamics
/// never reach for the heap.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded unchanged to the system allocator.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        // SAFETY: the caller's contract is System's.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: ptr came from System.alloc with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

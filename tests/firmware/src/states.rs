// The states at which the firmware and the host compare the seed SCARA's
// torques: the seed's own, then a few that turn every joint and change sign.
// Included by the firmware (src/main.rs) and by the host's test
// (tests/firmware.rs), so that both compute at the same states.

use scara_core::robots::{JointState, SEED_STATE};

/// The seed's state first, then four others (q₁, q₂ in rad, d₃ in m).
pub const STATES: [JointState<3>; 5] = [
    SEED_STATE,
    JointState { q: [0.3, -1.2, 0.1], qd: [-0.7, 1.9, -0.05], qdd: [2.5, -0.4, 0.3] },
    JointState { q: [-2.9, 2.4, 0.25], qd: [3.1, -2.2, 0.4], qdd: [-1.5, 6.0, -2.0] },
    JointState { q: [1.0e-3, 3.1, 0.0], qd: [0.0, 0.0, 0.0], qdd: [0.0, 0.0, 0.0] },
    JointState { q: [12.5, -7.25, 0.75], qd: [10.0, -20.0, 1.5], qdd: [100.0, -50.0, 9.81] },
];

/// The joint torques (N·m, N·m, N) at which forward dynamics is asked for
/// q̈ at each of `STATES`' (q, q̇): near those of its q̈, and at the fourth
/// those that hold the robot still (q̈ = 0).
pub const TORQUES: [[f64; 3]; 5] =
    [[2.8, -1.0, -4.4], [1.5, 0.25, -3.0], [-20.0, 12.0, -6.0], [0.0, 0.0, -4.905], [150.0, -40.0, 2.5]];

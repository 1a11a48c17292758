//! Inverse dynamics by the Recursive Newton-Euler algorithm (Luh, Walker and
//! Paul 1980), in the seed's and Craig's notation.
//!
//! | symbol | meaning (link i, in joint frame i)                  |
//! |--------|-----------------------------------------------------|
//! | ω, ω̇   | angular velocity and acceleration                   |
//! | v̇      | linear acceleration of the frame origin, with −g     |
//! | v̇c     | linear acceleration of the centre of mass           |
//! | F, N   | net force and moment about the centre of mass        |
//! | f, n   | force and moment exerted on link i by its parent     |
//! | R, P   | ⁱ⁻¹Rᵢ and ⁱ⁻¹Pᵢ, frame i in its parent's frame        |
//! | Pc, I  | centre of mass and inertia about it                 |
//!
//! Gravity enters as an upward acceleration of the base, v̇₀ = −g, so every
//! v̇ includes it. Children are summed into their parent in the inward pass,
//! so trees cost nothing extra.

use nalgebra::Vector3;

use crate::drivetrain::{add_drivetrain, Drivetrain};
use crate::error::{Quantity, Result};
use crate::kinematics::update_joint_transforms;
use crate::model::{JointType, Robot};
use crate::workspace::Workspace;

/// v × (s ẑ), written out because ẑ is sparse.
fn cross_z(v: &Vector3<f64>, s: f64) -> Vector3<f64> {
    Vector3::new(v.y * s, -v.x * s, 0.0)
}

/// Outward iterations: ω, ω̇, v̇ of every link from the base out, then each
/// link's F and N, left in f and n (n about the frame origin) for the inward pass.
fn outward<const N: usize>(robot: &Robot<N>, ws: &mut Workspace<N>, qd: &[f64], qdd: &[f64], g: &Vector3<f64>) {
    for (i, b) in robot.bodies().iter().enumerate() {
        let r = &ws.r[i];
        // The parent's motion seen in frame i: Rᵀω, Rᵀω̇ and Rᵀ(ω̇ × P + ω × (ω × P) + v̇).
        let (omega_in, omega_dot_in, mut v_dot) = match b.parent {
            Some(p) => {
                let (omega, omega_dot, position) = (&ws.omega[p], &ws.omega_dot[p], &ws.p[i]);
                let v_dot = omega_dot.cross(position) + omega.cross(&omega.cross(position)) + ws.v_dot[p];
                (r.tr_mul(omega), r.tr_mul(omega_dot), r.tr_mul(&v_dot))
            }
            // The base is still, and accelerates up at −g to stand in for gravity.
            None => (Vector3::zeros(), Vector3::zeros(), r.tr_mul(&-g)),
        };
        // Then the joint's own motion, q̇ ẑ and q̈ ẑ.
        let (mut omega, mut omega_dot) = (omega_in, omega_dot_in);
        match b.kind {
            JointType::Revolute => {
                omega.z += qd[i];
                omega_dot += cross_z(&omega_in, qd[i]);
                omega_dot.z += qdd[i];
            }
            JointType::Prismatic => {
                v_dot += cross_z(&omega_in, 2.0 * qd[i]);
                v_dot.z += qdd[i];
            }
        }
        let pc = &b.com;
        let v_dot_c = omega_dot.cross(pc) + omega.cross(&omega.cross(pc)) + v_dot;
        let force = v_dot_c * b.mass;
        let moment = b.inertia * omega_dot + omega.cross(&(b.inertia * omega));
        ws.omega[i] = omega;
        ws.omega_dot[i] = omega_dot;
        ws.v_dot[i] = v_dot;
        ws.f[i] = force;
        ws.n[i] = moment + pc.cross(&force);
    }
}

/// Inward iterations: from the leaves in, τᵢ is n·z (revolute) or f·z
/// (prismatic), and each link passes R f and R n + P × R f to its parent.
fn inward<const N: usize>(robot: &Robot<N>, ws: &mut Workspace<N>, tau: &mut [f64]) {
    for (i, b) in robot.bodies().iter().enumerate().rev() {
        tau[i] = match b.kind {
            JointType::Revolute => ws.n[i].z,
            JointType::Prismatic => ws.f[i].z,
        };
        if let Some(parent) = b.parent {
            let f = ws.r[i] * ws.f[i];
            let n = ws.r[i] * ws.n[i] + ws.p[i].cross(&f);
            ws.f[parent] += f;
            ws.n[parent] += n;
        }
    }
}

/// RNEA of the rigid bodies under gravity `g` (frame 0), no checks.
pub(crate) fn rigid_rnea<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: &Vector3<f64>,
    tau: &mut [f64],
) {
    update_joint_transforms(robot, ws, q);
    outward(robot, ws, qd, qdd, g);
    inward(robot, ws, tau);
}

/// Checks the lengths of a state (q, q̇, q̈) and of the output τ.
pub(crate) fn check_state<const N: usize>(
    robot: &Robot<N>,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    tau: &[f64],
) -> Result<()> {
    robot.check_len(Quantity::Position, q.len())?;
    robot.check_len(Quantity::Velocity, qd.len())?;
    robot.check_len(Quantity::Acceleration, qdd.len())?;
    robot.check_len(Quantity::Torque, tau.len())
}

/// Inverse dynamics by Recursive Newton-Euler, without allocation: the joint
/// torques and forces τ (N·m or N, length dof) that give accelerations q̈
/// (rad/s² or m/s²) at positions q (rad or m) and velocities q̇ (rad/s or
/// m/s), gravity included, the drivetrain as `drivetrain` says.
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if a slice's length is not dof.
pub fn rnea_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    drivetrain: Drivetrain,
    tau: &mut [f64],
) -> Result<()> {
    check_state(robot, q, qd, qdd, tau)?;
    rigid_rnea(robot, ws, q, qd, qdd, &robot.gravity_base(), tau);
    add_drivetrain(robot, drivetrain, qd, qdd, tau);
    Ok(())
}

/// Inverse dynamics by Recursive Newton-Euler, drivetrain included; see [`rnea_into`].
#[cfg(feature = "alloc")]
pub fn rnea<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<alloc::vec::Vec<f64>> {
    let mut tau = alloc::vec![0.0; robot.dof()];
    rnea_into(robot, &mut Workspace::new(), q, qd, qdd, Drivetrain::Included, &mut tau)?;
    Ok(tau)
}

//! Forward dynamics by the articulated-body algorithm (Featherstone 1983;
//! *Rigid Body Dynamics Algorithms*, table 7.1), O(n), written in frame 0
//! so that articulated inertias add into the parent without transforms.
//! Symbols as in [`spatial`](crate::spatial), plus
//!
//! | symbol | meaning                                                    |
//! |--------|------------------------------------------------------------|
//! | cᵢ     | velocity-product acceleration ψᵢ q̇ᵢ = (v_λ(i) × Sᵢ) q̇ᵢ     |
//! | Iᴬ, pᴬ | articulated-body inertia and bias force                    |
//! | U, D, u | Iᴬ S, Sᵀ Iᴬ S + Iₐ (armature), τ − friction − Sᵀ pᴬ        |

use crate::error::{check_finite_output, Error, Quantity, Result};
use crate::forward::check_forward_state;
use crate::friction::{add_friction, Friction};
use crate::model::{JointType, Robot};
use crate::spatial::{add_inertia_back, force_back, Motion};
use crate::spatial_pass::{gravity_acceleration, world_velocities, About};
use crate::state::State;
use crate::workspace::Workspace;

/// Forward dynamics by the articulated-body algorithm, without allocation:
/// the accelerations q̈ (into `qdd`) that τ gives at (q, q̇), gravity and
/// armature included, friction as `friction` says. The same q̈ as
/// [`forward_dynamics_into`](crate::forward_dynamics_into) (CRBA and
/// Cholesky) to rounding, in O(dof) instead of O(dof³).
///
/// # Errors
/// As [`forward_dynamics_into`](crate::forward_dynamics_into):
/// [`Error::SingularMassMatrix`] names the first joint (from the leaves) whose
/// articulated inertia about its axis, Dᵢ, is not positive.
///
/// # Examples
///
/// ```
/// use scara_core::{aba_into, forward_dynamics_into, rnea_into, robots, Friction, Robot, State, Workspace};
///
/// // Forward dynamics inverts inverse dynamics: aba(rnea(q̈)) = q̈, by either algorithm.
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let (q, qd, qdd) = ([0.1, -0.7, 0.4, 1.2, -0.3, 0.8], [0.5, 0.2, -0.4, 1.0, 0.3, -0.6], [1.0, -1.0, 0.5, 2.0, 0.0, 1.0]);
/// let state = State::new(&q, &qd);
/// let (mut tau, mut by_aba, mut by_crba) = ([0.0; 6], [0.0; 6], [0.0; 6]);
/// rnea_into(&robot, &mut ws, &state, &qdd, Friction::Included, &mut tau)?;
/// aba_into(&robot, &mut ws, &state, &tau, Friction::Included, &mut by_aba)?;
/// forward_dynamics_into(&robot, &mut ws, &state, &tau, Friction::Included, &mut by_crba)?;
/// for k in 0..6 {
///     assert!((by_aba[k] - qdd[k]).abs() < 1e-9);
///     assert!((by_crba[k] - qdd[k]).abs() < 1e-9);
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn aba_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    tau: &[f64],
    friction: Friction,
    qdd: &mut [f64],
) -> Result<()> {
    check_forward_state(robot, state, tau, qdd)?;
    let State { q, qd } = *state;
    let n = robot.dof();
    let s = &mut ws.spatial;
    world_velocities(robot, &mut ws.links, &mut ws.poses, s, q, qd, About::JointOrigins);
    let origin = &ws.poses.origin;
    let bodies = robot.bodies();
    for (i, &speed) in qd.iter().enumerate() {
        let (v, inertia) = (s.v[i], s.inertia[i]);
        s.c[i] = s.psi[i] * speed;
        s.articulated[i] = inertia.to_matrix();
        s.bias[i] = v.cross_force(&inertia.apply(&v)).to_vector();
    }
    // The friction torque, into qdd until q̈ replaces it.
    qdd.fill(0.0);
    add_friction(robot, friction, qd, qdd);
    for (i, b) in bodies.iter().enumerate().rev() {
        let axis = s.s[i].to_vector();
        // Iᴬ S: about joint i's own origin S is (z, 0) or (0, z), three columns' worth.
        let u_vec = match b.kind {
            JointType::Revolute => s.articulated[i].fixed_columns::<3>(0) * s.s[i].w,
            JointType::Prismatic => s.articulated[i].fixed_columns::<3>(3) * s.s[i].v,
        };
        let d = axis.dot(&u_vec) + b.armature;
        if !d.is_finite() {
            return Err(Error::NonFinite { joint: Some(i), quantity: Quantity::MassMatrix });
        }
        if d <= 0.0 {
            return Err(Error::SingularMassMatrix { joint: i });
        }
        let u = tau[i] - qdd[i] - axis.dot(&s.bias[i]);
        (s.u_vec[i], s.d[i], s.u[i]) = (u_vec, d, u);
        if let Some(parent) = b.parent {
            let ia = s.articulated[i] - u_vec * (u_vec.transpose() / d);
            let pa = s.bias[i] + ia * s.c[i].to_vector() + u_vec * (u / d);
            // From joint i's origin to its parent's.
            let r = origin[i] - origin[parent];
            add_inertia_back(&mut s.articulated[parent], &ia, &r);
            s.bias[parent] += force_back(&pa, &r);
        }
    }
    let gravity = gravity_acceleration(robot);
    for (i, b) in bodies.iter().enumerate() {
        let a_parent = b.parent.map_or(gravity, |p| s.a[p].shifted(&(origin[i] - origin[p])));
        let a: Motion = a_parent + s.c[i];
        qdd[i] = (s.u[i] - s.u_vec[i].dot(&a.to_vector())) / s.d[i];
        s.a[i] = a + s.s[i] * qdd[i];
    }
    check_finite_output(Quantity::Acceleration, qdd, n)
}

/// Forward dynamics by the articulated-body algorithm, friction included;
/// see [`aba_into`].
#[cfg(feature = "alloc")]
pub fn aba<const N: usize>(robot: &Robot<N>, state: &State<'_>, tau: &[f64]) -> Result<alloc::vec::Vec<f64>> {
    let mut qdd = alloc::vec![0.0; robot.dof()];
    aba_into(robot, &mut Workspace::new(), state, tau, Friction::Included, &mut qdd)?;
    Ok(qdd)
}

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
//! | Iₐ     | the joint's armature (reflected rotor inertia)      |
//!
//! Gravity enters as an upward acceleration of the base, v̇₀ = −g, so every
//! v̇ includes it. Children are summed into their parent in the inward pass,
//! so trees cost nothing extra.

use nalgebra::{Matrix3, Vector3};

use crate::error::{Quantity, Result};
use crate::friction::{add_friction, Friction};
use crate::kinematics::{to_joint_frame, to_parent_frame, update_joint_angles, update_poses};
use crate::model::{check_finite, JointType, Robot};
use crate::state::State;
use crate::workspace::{Lanes, LinkQuantities, Workspace};

/// v × (s ẑ), written out because ẑ is sparse.
fn cross_z<T: Lanes>(v: &Vector3<T>, s: T) -> Vector3<T> {
    Vector3::new(v.y * s, -v.x * s, T::zero())
}

/// Outward iterations: ω, ω̇, v̇ of every link from the base out, then each
/// link's F and N, left in f and n (n about the frame origin) for the inward pass.
#[inline(always)]
pub(crate) fn outward<const N: usize, T: Lanes>(
    robot: &Robot<N>,
    s: &mut LinkQuantities<N, T>,
    qd: &[T],
    qdd: &[T],
    g: &Vector3<T>,
) {
    for (i, b) in robot.bodies().iter().enumerate() {
        let rt = |v: &Vector3<T>| to_joint_frame(b, s.cos_sin[i], v);
        // The parent's motion seen in frame i: Rᵀω, Rᵀω̇ and Rᵀ(ω̇ × P + ω × (ω × P) + v̇).
        let (omega_in, omega_dot_in, mut v_dot) = match b.parent {
            Some(p) => {
                let (omega, omega_dot, position) = (&s.omega[p], &s.omega_dot[p], &s.p[i]);
                let v_dot = omega_dot.cross(position) + omega.cross(&omega.cross(position)) + s.v_dot[p];
                (rt(omega), rt(omega_dot), rt(&v_dot))
            }
            // The base is still, and accelerates up at −g to stand in for gravity.
            None => (Vector3::zeros(), Vector3::zeros(), rt(&-g)),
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
                v_dot += cross_z(&omega_in, qd[i] + qd[i]);
                v_dot.z += qdd[i];
            }
        }
        let pc = b.com.map(T::splat);
        let v_dot_c = omega_dot.cross(&pc) + omega.cross(&omega.cross(&pc)) + v_dot;
        let force = v_dot_c * T::splat(b.mass);
        let moment = b.inertia_form.mul(&omega_dot) + omega.cross(&b.inertia_form.mul(&omega));
        s.omega[i] = omega;
        s.omega_dot[i] = omega_dot;
        s.v_dot[i] = v_dot;
        s.f[i] = force;
        s.n[i] = moment + pc.cross(&force);
    }
}

/// Inward iterations: from the leaves in, τᵢ is n·z (revolute) or f·z
/// (prismatic) plus the rotor's Iₐ q̈ᵢ, and each link passes R f and
/// R n + P × R f to its parent.
#[inline(always)]
fn inward<const N: usize, T: Lanes>(robot: &Robot<N>, s: &mut LinkQuantities<N, T>, qdd: &[T], tau: &mut [T]) {
    for (i, b) in robot.bodies().iter().enumerate().rev() {
        let rotor = T::splat(b.armature) * qdd[i];
        tau[i] = rotor
            + match b.kind {
                JointType::Revolute => s.n[i].z,
                JointType::Prismatic => s.f[i].z,
            };
        if let Some(parent) = b.parent {
            let f = to_parent_frame(b, s.cos_sin[i], &s.f[i]);
            let n = to_parent_frame(b, s.cos_sin[i], &s.n[i]) + s.p[i].cross(&f);
            s.f[parent] += f;
            s.n[parent] += n;
        }
    }
}

/// The Newton-Euler recursion without friction, under gravity `g` (frame
/// 0) and without checks, on one state (`T = f64`) or on the lanes of several.
#[inline(always)]
fn newton_euler<const N: usize, T: Lanes>(
    robot: &Robot<N>,
    s: &mut LinkQuantities<N, T>,
    q: &[T],
    qd: &[T],
    qdd: &[T],
    g: &Vector3<f64>,
    tau: &mut [T],
) {
    update_joint_angles(robot, s, q);
    outward(robot, s, qd, qdd, &g.map(T::splat));
    inward(robot, s, qdd, tau);
}

/// τ without friction (armature included) under gravity `g` (frame 0), no checks.
pub(crate) fn rnea_without_friction<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: &Vector3<f64>,
    tau: &mut [f64],
) {
    newton_euler(robot, &mut ws.links, q, qd, qdd, g, tau);
}

/// Checks the lengths of a state (q, q̇), of q̈ and of τ.
pub(crate) fn check_state<const N: usize>(robot: &Robot<N>, state: &State<'_>, qdd: &[f64], tau: &[f64]) -> Result<()> {
    state.check(robot)?;
    robot.check_len(Quantity::Acceleration, qdd.len())?;
    robot.check_len(Quantity::Torque, tau.len())
}

/// Inverse dynamics by Recursive Newton-Euler, without allocation: the joint
/// torques and forces τ (N·m or N, length dof) that give accelerations q̈
/// (rad/s² or m/s²) at the state (q, q̇), gravity and armature included,
/// friction as `friction` says.
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if a slice's length is not dof.
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{crba_into, rnea_into, robots, Friction, Robot, State, Workspace};
///
/// // τ is linear in q̈ with the mass matrix as its slope: τ(q̈ = e_k) − τ(0) is
/// // column k of M(q), here built from RNEA and compared with CRBA's.
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let (q, qd) = ([0.1, -0.7, 0.4, 1.2, -0.3, 0.8], [0.5, 0.2, -0.4, 1.0, 0.3, -0.6]);
/// let state = State::new(&q, &qd);
/// let (mut bias, mut tau) = ([0.0; 6], [0.0; 6]);
/// rnea_into(&robot, &mut ws, &state, &[0.0; 6], Friction::Included, &mut bias)?;
/// let mut m = [0.0; 36];
/// crba_into(&robot, &mut ws, &q, DMatrixViewMut::from_slice(&mut m, 6, 6))?;
/// for k in 0..6 {
///     let mut qdd = [0.0; 6];
///     qdd[k] = 1.0;
///     rnea_into(&robot, &mut ws, &state, &qdd, Friction::Included, &mut tau)?;
///     for i in 0..6 {
///         assert!((tau[i] - bias[i] - m[i + 6 * k]).abs() < 1e-12);
///     }
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn rnea_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    qdd: &[f64],
    friction: Friction,
    tau: &mut [f64],
) -> Result<()> {
    check_state(robot, state, qdd, tau)?;
    rnea_without_friction(robot, ws, state.q, state.qd, qdd, &robot.gravity_base(), tau);
    add_friction(robot, friction, state.qd, tau);
    Ok(())
}

/// External wrenches on a robot, each `[fx, fy, fz, mx, my, mz]` (N, N·m)
/// exerted by the environment on a body, in world axes, the moment about
/// the frame named: so that τ = τ₀ − Jᵀw with [`jacobian_into`]'s rows for
/// that frame (Pinocchio's `fext`, expressed `LOCAL_WORLD_ALIGNED`).
///
/// [`jacobian_into`]: crate::jacobian_into
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrenches<'a> {
    /// On the tool, the moment about the tool frame's origin.
    pub tool: Option<[f64; 6]>,
    /// On each link, the moment about that link frame's origin: empty for
    /// none, else one per joint.
    pub links: &'a [[f64; 6]],
}

impl Wrenches<'_> {
    fn check<const N: usize>(&self, robot: &Robot<N>) -> Result<()> {
        if !self.links.is_empty() {
            robot.check_len(Quantity::Wrench, self.links.len())?;
        }
        for (i, w) in self.links.iter().enumerate() {
            check_finite(Some(i), Quantity::Wrench, w)?;
        }
        check_finite(None, Quantity::Wrench, &self.tool.unwrap_or_default())
    }
}

/// Takes wrench `w` (world axes, moment about the point at `offset` from
/// joint frame i's origin, in that frame) off link i's F and N.
fn subtract_wrench<const N: usize>(
    ws: &mut Workspace<N>,
    base: &Matrix3<f64>,
    i: usize,
    offset: &Vector3<f64>,
    w: &[f64; 6],
) {
    // ⁰Rᵢ of the joint frame, from update_poses, then world axes to joint i's.
    let r = base * ws.poses.rotation[i];
    let force = r.tr_mul(&Vector3::new(w[0], w[1], w[2]));
    let moment = r.tr_mul(&Vector3::new(w[3], w[4], w[5])) + offset.cross(&force);
    ws.links.f[i] -= force;
    ws.links.n[i] -= moment;
}

/// Inverse dynamics by Recursive Newton-Euler under external wrenches,
/// without allocation: [`rnea_into`]'s τ less what the environment's
/// wrenches on the tool and the links carry, τ = τ₀ − Σ Jₖᵀ wₖ.
///
/// # Errors
/// As [`rnea_into`]; [`Error::DimensionMismatch`](crate::Error::DimensionMismatch)
/// if `wrenches.links` is neither empty nor one per joint, and
/// [`Error::NonFinite`](crate::Error::NonFinite) for a wrench that is not finite.
pub fn rnea_with_wrenches_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    qdd: &[f64],
    friction: Friction,
    wrenches: &Wrenches<'_>,
    tau: &mut [f64],
) -> Result<()> {
    check_state(robot, state, qdd, tau)?;
    wrenches.check(robot)?;
    update_poses(robot, ws, state.q);
    outward(robot, &mut ws.links, state.qd, qdd, &robot.gravity_base());
    let base = robot.base().rotation.to_rotation_matrix().into_inner();
    let joints = robot.joints();
    for (i, w) in wrenches.links.iter().enumerate() {
        subtract_wrench(ws, &base, i, &joints[i].link_frame.translation.vector, w);
    }
    if let Some(w) = &wrenches.tool {
        let i = robot.tool_parent();
        let offset = (joints[i].link_frame * robot.tool()).translation.vector;
        subtract_wrench(ws, &base, i, &offset, w);
    }
    inward(robot, &mut ws.links, qdd, tau);
    add_friction(robot, friction, state.qd, tau);
    Ok(())
}

/// Inverse dynamics by Recursive Newton-Euler, friction included, the
/// result checked finite; see [`rnea_into`] (which leaves that check to
/// the caller, to keep its loop lean).
///
/// # Errors
/// As [`rnea_into`], and [`Error::NonFinite`](crate::Error::NonFinite)
/// naming the joint whose τ overflowed.
///
/// # Examples
///
/// ```
/// use scara_core::{lagrange, rnea, robots, Robot, State};
///
/// let robot: Robot<6> = robots::puma560();
/// let (q, qd, qdd) = ([0.1, -0.7, 0.4, 1.2, -0.3, 0.8], [0.5, 0.2, -0.4, 1.0, 0.3, -0.6], [1.0; 6]);
/// let state = State::new(&q, &qd);
/// // Recursive Newton-Euler and Euler-Lagrange, two algorithms, one τ.
/// for (a, b) in rnea(&robot, &state, &qdd)?.iter().zip(lagrange(&robot, &state, &qdd)?) {
///     assert!((a - b).abs() < 1e-10);
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
#[cfg(feature = "alloc")]
pub fn rnea<const N: usize>(robot: &Robot<N>, state: &State<'_>, qdd: &[f64]) -> Result<alloc::vec::Vec<f64>> {
    let mut tau = alloc::vec![0.0; robot.dof()];
    rnea_into(robot, &mut Workspace::new(), state, qdd, Friction::Included, &mut tau)?;
    crate::error::check_finite_output(Quantity::Torque, &tau, robot.dof())?;
    Ok(tau)
}

#[cfg(feature = "std")]
mod batch {
    use alloc::boxed::Box;
    use nalgebra::SimdValue;
    use simba::simd::AutoF64x4;

    use super::*;

    /// Lanes of four states, computed together by SIMD instructions.
    type Four = AutoF64x4;
    const LANES: usize = 4;

    /// Scratch for [`rnea_batch_into`]: the Newton-Euler quantities of four
    /// states at a time. Make one per thread and reuse it.
    #[derive(Clone, Debug)]
    pub struct BatchWorkspace<const N: usize> {
        links: Box<LinkQuantities<N, Four>>,
    }

    impl<const N: usize> BatchWorkspace<N> {
        /// A fresh batch workspace (on the heap: it is large).
        pub fn new() -> Self {
            BatchWorkspace { links: Box::new(LinkQuantities::new()) }
        }
    }

    impl<const N: usize> Default for BatchWorkspace<N> {
        fn default() -> Self {
            Self::new()
        }
    }

    /// Inverse dynamics by Recursive Newton-Euler of a batch of states, four
    /// at a time in SIMD lanes: the states' q and q̇, `qdd` and `tau` hold
    /// one row of dof values per state (row-major). Each τ equals, to the
    /// last bit, what [`rnea_into`] gives for that state alone. On x86-64
    /// CPUs with AVX2 (checked once per call) the lanes run in 256-bit registers.
    pub fn rnea_batch_into<const N: usize>(
        robot: &Robot<N>,
        ws: &mut Workspace<N>,
        batch: &mut BatchWorkspace<N>,
        states: &State<'_>,
        qdd: &[f64],
        friction: Friction,
        tau: &mut [f64],
    ) -> Result<()> {
        let State { q, qd } = *states;
        let dof = robot.dof();
        // A partial row is short of the next whole one.
        crate::model::check_len(Quantity::Position, q.len().div_ceil(dof) * dof, q.len())?;
        crate::model::check_len(Quantity::Velocity, q.len(), qd.len())?;
        crate::model::check_len(Quantity::Acceleration, q.len(), qdd.len())?;
        crate::model::check_len(Quantity::Torque, q.len(), tau.len())?;
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, as just checked.
            unsafe { lanes_avx2(robot, ws, batch, [q, qd, qdd], friction, tau) };
            return Ok(());
        }
        lanes(robot, ws, batch, [q, qd, qdd], friction, tau);
        Ok(())
    }

    /// [`lanes`] compiled for AVX2, whose 256-bit registers hold all four
    /// lanes at once; the same operations in the same order, so the same bits.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn lanes_avx2<const N: usize>(
        robot: &Robot<N>,
        ws: &mut Workspace<N>,
        batch: &mut BatchWorkspace<N>,
        states: [&[f64]; 3],
        friction: Friction,
        tau: &mut [f64],
    ) {
        lanes(robot, ws, batch, states, friction, tau)
    }

    /// The batch, four states at a time, then one at a time for the rest;
    /// inlined whole into each instruction set's copy.
    #[inline(always)]
    fn lanes<const N: usize>(
        robot: &Robot<N>,
        ws: &mut Workspace<N>,
        batch: &mut BatchWorkspace<N>,
        [q, qd, qdd]: [&[f64]; 3],
        friction: Friction,
        tau: &mut [f64],
    ) {
        let dof = robot.dof();
        let rows = q.len() / dof;
        let g = robot.gravity_base();
        let whole = rows / LANES * LANES;
        let mut lanes = [[<Four as SimdValue>::splat(0.0); N]; 4];
        for first in (0..whole).step_by(LANES) {
            // Joint i of state first + l goes to lane l of lanes[·][i].
            for (input, values) in [q, qd, qdd].iter().zip(&mut lanes) {
                for (i, value) in values.iter_mut().enumerate().take(dof) {
                    let at = first * dof + i;
                    *value =
                        simba::simd::AutoSimd([input[at], input[at + dof], input[at + 2 * dof], input[at + 3 * dof]]);
                }
            }
            let [lq, lqd, lqdd, ltau] = &mut lanes;
            newton_euler(robot, &mut batch.links, &lq[..dof], &lqd[..dof], &lqdd[..dof], &g, &mut ltau[..dof]);
            for l in 0..LANES {
                let at = (first + l) * dof;
                for (i, t) in tau[at..at + dof].iter_mut().enumerate() {
                    *t = ltau[i].extract(l);
                }
                add_friction(robot, friction, &qd[at..at + dof], &mut tau[at..at + dof]);
            }
        }
        for k in whole..rows {
            let at = k * dof..(k + 1) * dof;
            let (q, qd, qdd) = (&q[at.clone()], &qd[at.clone()], &qdd[at.clone()]);
            newton_euler(robot, &mut ws.links, q, qd, qdd, &g, &mut tau[at.clone()]);
            add_friction(robot, friction, qd, &mut tau[at]);
        }
    }
}

#[cfg(feature = "std")]
pub use batch::{rnea_batch_into, BatchWorkspace};

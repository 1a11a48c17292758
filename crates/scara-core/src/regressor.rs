//! The joint-torque regressor: τ = Y(q, q̇, q̈) π, linear in the robot's
//! dynamic parameters π (Atkeson, An and Hollerbach 1986; Khalil and
//! Dombre, ch. 14).
//!
//! | symbol      | meaning (link i, in link frame Lᵢ, the user's link frame) |
//! |-------------|-----------------------------------------------------------|
//! | ω, ω̇        | angular velocity and acceleration                         |
//! | a           | linear acceleration of Lᵢ's origin, with −g               |
//! | m, h = m·c  | mass and first moment                                     |
//! | I           | inertia about Lᵢ's origin, Lᵢ's axes                      |
//! | f, n        | the link's net force, and moment about Lᵢ's origin        |
//! | s = (sω, sv)| joint j's unit motion seen at Lᵢ's origin, in Lᵢ's axes   |
//!
//! The link's wrench is linear in its ten parameters,
//! f = m a + ω̇ × h + ω × (ω × h) and n = h × a + I ω̇ + ω × (I ω), and
//! joint j (link i or one of its ancestors) carries τⱼ = sω·n + sv·f of it:
//! for a revolute joint sω = zⱼ and sv = zⱼ × (Oᵢ − oⱼ), for a prismatic one
//! sω = 0 and sv = zⱼ. One outward pass (the RNEA's) gives ω, ω̇, a; the
//! column blocks follow link by link and ancestor by ancestor, O(n²).
//!
//! ## The parameters, in this order
//!
//! Per link i (0-based here, 1-based in names), ten: `[m, m·cx, m·cy, m·cz,
//! Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`, the inertia about the link frame's origin
//! in link-frame axes (Ixy is the tensor's entry, as a URDF's `ixy`). A
//! payload is part of the tool's link. Then per joint its drive:
//!
//! - with [`Friction::Included`], `[b, f_c, Iₐ]`: the total viscous
//!   coefficient (the joint's plus the drive's G²·B), the Coulomb level,
//!   column sign(q̇), and the total armature (the joint's plus G²·Jm);
//! - with [`Friction::Excluded`], `[Iₐ]` alone: armature is part of the rigid
//!   model everywhere in scara, so `friction = false` removes friction only.
//!
//! The Coulomb column is sign(q̇), so [`parameters_into`] gives f_c = (f_c₊ −
//! f_c₋)/2, the mean of the two levels. For symmetric Coulomb friction (every
//! robot file that gives one number) Y·π equals the RNEA's τ to rounding; an
//! asymmetric robot's τ differs by its offset (f_c₊ + f_c₋)/2 at each moving
//! joint, which the regressor does not model.

use nalgebra::{DMatrixViewMut, Matrix3, Vector3};

use crate::error::{Quantity, Result};
use crate::friction::{coulomb, Friction};
use crate::kinematics::update_world_poses;
use crate::model::{check_len, JointType, Link, Robot};
use crate::rnea::outward;
use crate::state::State;
use crate::workspace::Workspace;

/// Inertial parameters per link.
pub const LINK_PARAMETERS: usize = 10;

/// Drive parameters per joint: viscous, Coulomb, armature with friction,
/// armature alone without.
pub const fn drive_parameters(friction: Friction) -> usize {
    match friction {
        Friction::Included => 3,
        Friction::Excluded => 1,
    }
}

/// The number of parameters (the regressor's columns) of a robot of `dof` joints.
pub const fn parameter_count(dof: usize, friction: Friction) -> usize {
    dof * (LINK_PARAMETERS + drive_parameters(friction))
}

/// A link's ten parameters `[m, m·c, Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`, the
/// inertia about the frame's origin.
pub fn link_parameters(link: &Link) -> [f64; LINK_PARAMETERS] {
    let (m, c) = (link.mass, link.com);
    let i = link.inertia + crate::model::shift(m, &c);
    [m, m * c.x, m * c.y, m * c.z, i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]]
}

/// The link of ten parameters (see [`link_parameters`]): its centre of mass
/// h/m and its inertia moved to the centre of mass. A massless link keeps
/// its inertia about the origin and puts its centre there.
pub fn link_from_parameters(p: &[f64; LINK_PARAMETERS]) -> Link {
    let [m, hx, hy, hz, ixx, iyy, izz, ixy, ixz, iyz] = *p;
    let about_origin = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
    if m <= 0.0 {
        return Link::new(m, Vector3::zeros(), about_origin);
    }
    let c = Vector3::new(hx, hy, hz) / m;
    Link::new(m, c, about_origin - crate::model::shift(m, &c))
}

/// The parameters π of `robot` (length [`parameter_count`]), in the order
/// the module describes, so that Y·π is the RNEA's τ.
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `out`
/// is not [`parameter_count`] long.
pub fn parameters_into<const N: usize>(robot: &Robot<N>, friction: Friction, out: &mut [f64]) -> Result<()> {
    let dof = robot.dof();
    check_len(Quantity::Output, parameter_count(dof, friction), out.len())?;
    let (links, drives) = out.split_at_mut(LINK_PARAMETERS * dof);
    for (i, block) in links.chunks_exact_mut(LINK_PARAMETERS).enumerate() {
        block.copy_from_slice(&link_parameters(&robot.carried_link(i)));
    }
    for (joint, block) in robot.joints().iter().zip(drives.chunks_exact_mut(drive_parameters(friction))) {
        let total = joint.total_friction();
        match friction {
            Friction::Included => block.copy_from_slice(&[
                total.viscous,
                (total.coulomb[0] - total.coulomb[1]) / 2.0,
                joint.total_armature(),
            ]),
            Friction::Excluded => block[0] = joint.total_armature(),
        }
    }
    Ok(())
}

/// The joint-torque regressor Y(q, q̇, q̈) without allocation: `out`, dof ×
/// [`parameter_count`], gets the columns of the parameters in the order
/// the module describes, so that Y·π equals [`rnea_into`](crate::rnea_into)'s
/// τ with the same `friction` (symmetric Coulomb friction; see the module).
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if a slice
/// is not dof long, or `out` is not dof × [`parameter_count`].
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{parameter_count, parameters_into, regressor_into, rnea_into, robots, Friction, Robot, State, Workspace};
///
/// // Y(q, q̇, q̈) π = τ: the dynamics are linear in the parameters.
/// let robot: Robot<3> = robots::seed_scara();
/// let mut ws = Workspace::new();
/// let (q, qd, qdd) = ([0.7, -0.3, 0.4], [1.0, -0.5, 0.2], [0.3, 2.0, -1.0]);
/// let state = State::new(&q, &qd);
/// const P: usize = 3 * 10 + 3 * 3; // ten per link, three per drive
/// assert_eq!(parameter_count(3, Friction::Included), P);
/// let (mut y, mut pi, mut tau) = ([0.0; 3 * P], [0.0; P], [0.0; 3]);
/// regressor_into(&robot, &mut ws, &state, &qdd, Friction::Included, DMatrixViewMut::from_slice(&mut y, 3, P))?;
/// parameters_into(&robot, Friction::Included, &mut pi)?;
/// rnea_into(&robot, &mut ws, &state, &qdd, Friction::Included, &mut tau)?;
/// for i in 0..3 {
///     let y_pi: f64 = (0..P).map(|c| y[i + 3 * c] * pi[c]).sum();
///     assert!((y_pi - tau[i]).abs() < 1e-12);
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn regressor_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    state: &State<'_>,
    qdd: &[f64],
    friction: Friction,
    mut out: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    let dof = robot.dof();
    state.check(robot)?;
    robot.check_len(Quantity::Acceleration, qdd.len())?;
    let State { q, qd } = *state;
    check_len(Quantity::Output, dof, out.nrows())?;
    check_len(Quantity::Output, parameter_count(dof, friction), out.ncols())?;
    out.fill(0.0);
    // Joint frame i in frame 0: its rotation and origin (only differences
    // of origins enter).
    update_world_poses(robot, &mut ws.links, &mut ws.poses, q);
    outward(robot, &mut ws.links, qd, qdd, &robot.gravity_base());
    let joints = robot.joints();
    let (rotations, origins) = (&ws.poses.rotation, &ws.poses.origin);
    for (i, joint) in joints.iter().enumerate() {
        let (rl, pl) =
            (joint.link_frame.rotation.to_rotation_matrix().into_inner(), joint.link_frame.translation.vector);
        let s = &ws.links;
        let (omega_j, omega_dot_j) = (s.omega[i], s.omega_dot[i]);
        let a_j = s.v_dot[i] + omega_dot_j.cross(&pl) + omega_j.cross(&omega_j.cross(&pl));
        let (omega, omega_dot, a) = (rl.tr_mul(&omega_j), rl.tr_mul(&omega_dot_j), rl.tr_mul(&a_j));
        // f = K h for the first moment: K = [ω̇]× + [ω]×².
        let k = omega_dot.cross_matrix() + omega.cross_matrix() * omega.cross_matrix();
        // Lᵢ in frame 0.
        let r_link = rotations[i] * rl;
        let origin = origins[i] + rotations[i] * pl;
        let col = LINK_PARAMETERS * i;
        let mut j = Some(i);
        while let Some(jj) = j {
            let z = &rotations[jj].column(2).into_owned();
            let (s_omega, s_v) = match joints[jj].kind {
                JointType::Revolute => {
                    let d = origin - origins[jj];
                    (r_link.tr_mul(z), r_link.tr_mul(&z.cross(&d)))
                }
                JointType::Prismatic => (Vector3::zeros(), r_link.tr_mul(z)),
            };
            let h = k.tr_mul(&s_v) + a.cross(&s_omega);
            let w = s_omega.cross(&omega);
            let (u, od, o) = (&s_omega, &omega_dot, &omega);
            let values = [
                s_v.dot(&a),
                h.x,
                h.y,
                h.z,
                od.x * u.x + o.x * w.x,
                od.y * u.y + o.y * w.y,
                od.z * u.z + o.z * w.z,
                od.x * u.y + od.y * u.x + o.x * w.y + o.y * w.x,
                od.x * u.z + od.z * u.x + o.x * w.z + o.z * w.x,
                od.y * u.z + od.z * u.y + o.y * w.z + o.z * w.y,
            ];
            for (c, v) in values.into_iter().enumerate() {
                out[(jj, col + c)] = v;
            }
            j = joints[jj].parent;
        }
    }
    let drives = LINK_PARAMETERS * dof;
    for i in 0..dof {
        match friction {
            Friction::Included => {
                let at = drives + 3 * i;
                out[(i, at)] = qd[i];
                // sign(q̇), 0 at rest: the RNEA's Coulomb rule with f_c = 1 both ways.
                out[(i, at + 1)] = coulomb(qd[i], [1.0, -1.0]);
                out[(i, at + 2)] = qdd[i];
            }
            Friction::Excluded => out[(i, drives + i)] = qdd[i],
        }
    }
    Ok(())
}

/// The regressor as a fresh dof × [`parameter_count`] matrix; see [`regressor_into`].
///
/// # Errors
/// As [`regressor_into`].
#[cfg(feature = "alloc")]
pub fn regressor<const N: usize>(
    robot: &Robot<N>,
    state: &State<'_>,
    qdd: &[f64],
    friction: Friction,
) -> Result<nalgebra::DMatrix<f64>> {
    let mut y = nalgebra::DMatrix::zeros(robot.dof(), parameter_count(robot.dof(), friction));
    regressor_into(robot, &mut Workspace::new(), state, qdd, friction, y.as_view_mut())?;
    crate::error::check_finite_output(Quantity::Output, y.as_slice(), robot.dof())?;
    Ok(y)
}

/// The parameters π of `robot` as a fresh vector; see [`parameters_into`].
#[cfg(feature = "alloc")]
pub fn parameters<const N: usize>(robot: &Robot<N>, friction: Friction) -> alloc::vec::Vec<f64> {
    let mut p = alloc::vec![0.0; parameter_count(robot.dof(), friction)];
    // The length is right by construction.
    let _ = parameters_into(robot, friction, &mut p);
    p
}

//! The mass matrix by the composite-rigid-body algorithm (Walker and Orin
//! 1982), O(n²): the mass matrix of scara, what forward dynamics and
//! [`mass_matrix`](crate::mass_matrix) (with `alloc`) use. It is an
//! independent route to Euler-Lagrange's D(q),
//! [`lagrange_mass_matrix_into`](crate::lagrange_mass_matrix_into), and the
//! tests hold the two equal.
//!
//! | symbol  | meaning, in joint frame i                                    |
//! |---------|--------------------------------------------------------------|
//! | mᶜ, hᶜ, Iᶜ | mass, first moment m·c and inertia about the origin of link i and every link it carries |
//! | f, n    | force and moment (about the origin) that give the composite body a unit q̈ᵢ |
//! | R, P    | ⁱ⁻¹Rᵢ and ⁱ⁻¹Pᵢ, frame i in its parent's frame               |
//!
//! Dᵢᵢ is the joint's own component of (f, n); carried inward to each
//! supporting joint j, the same force gives Dⱼᵢ.

use nalgebra::{DMatrixViewMut, Matrix3, Vector3};

use crate::error::{Quantity, Result};
use crate::kinematics::update_joint_transforms;
use crate::model::{parallel, shift, JointType, Robot};
use crate::workspace::{Composite, Workspace};

/// A composite body seen from the parent frame, where this frame sits at
/// rotation `r` and origin `p`.
fn to_parent(c: &Composite, r: &Matrix3<f64>, p: &Vector3<f64>) -> Composite {
    let h = r * c.first_moment;
    Composite {
        mass: c.mass,
        first_moment: h + p * c.mass,
        inertia: r * c.inertia * r.transpose() + shift(c.mass, p) + parallel(p, &h) * 2.0,
    }
}

/// The joint's component of a force and moment: n·z (revolute) or f·z (prismatic).
fn along_joint(kind: JointType, f: &Vector3<f64>, n: &Vector3<f64>) -> f64 {
    match kind {
        JointType::Revolute => n.z,
        JointType::Prismatic => f.z,
    }
}

/// Fills the mass matrix, armature on the diagonal, at the q of the last
/// joint-transform update, through `entry(i, k, value)`.
pub(crate) fn composite_rigid_body<const N: usize>(
    robot: &Robot<N>,
    composite: &mut [Composite; N],
    r: &[Matrix3<f64>; N],
    p: &[Vector3<f64>; N],
    mut entry: impl FnMut(usize, usize, f64),
) {
    let bodies = robot.bodies();
    for (c, b) in composite.iter_mut().zip(bodies) {
        *c = b.about_origin;
    }
    for (i, b) in bodies.iter().enumerate().rev() {
        if let Some(parent) = b.parent {
            let seen = to_parent(&composite[i], &r[i], &p[i]);
            let c = &mut composite[parent];
            c.mass += seen.mass;
            c.first_moment += seen.first_moment;
            c.inertia += seen.inertia;
        }
    }
    let z = Vector3::z();
    for (i, b) in bodies.iter().enumerate() {
        let c = &composite[i];
        let (mut f, mut n) = match b.kind {
            JointType::Revolute => (z.cross(&c.first_moment), c.inertia * z),
            JointType::Prismatic => (z * c.mass, c.first_moment.cross(&z)),
        };
        entry(i, i, along_joint(b.kind, &f, &n) + b.armature);
        let mut j = i;
        while let Some(parent) = bodies[j].parent {
            f = r[j] * f;
            n = r[j] * n + p[j].cross(&f);
            j = parent;
            entry(j, i, along_joint(bodies[j].kind, &f, &n));
        }
    }
}

/// The mass matrix D(q) by the composite-rigid-body algorithm, armature
/// included, into `out` (dof × dof), without allocation.
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::DMatrixViewMut;
/// use scara_core::{crba_into, lagrange_mass_matrix_into, robots, Robot, Workspace};
///
/// // The composite-rigid-body D(q) is symmetric and equals Euler-Lagrange's.
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let q = [0.1, -0.7, 0.4, 1.2, -0.3, 0.8];
/// let (mut by_crba, mut by_lagrange) = ([0.0; 36], [0.0; 36]);
/// crba_into(&robot, &mut ws, &q, DMatrixViewMut::from_slice(&mut by_crba, 6, 6))?;
/// lagrange_mass_matrix_into(&robot, &mut ws, &q, DMatrixViewMut::from_slice(&mut by_lagrange, 6, 6))?;
/// for i in 0..6 {
///     for k in 0..6 {
///         assert_eq!(by_crba[i + 6 * k], by_crba[k + 6 * i]);
///         assert!((by_crba[i + 6 * k] - by_lagrange[i + 6 * k]).abs() < 1e-12);
///     }
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn crba_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    q: &[f64],
    mut out: DMatrixViewMut<'_, f64>,
) -> Result<()> {
    robot.check_len(Quantity::Position, q.len())?;
    robot.check_square(&out)?;
    update_joint_transforms(robot, &mut ws.links, q);
    out.fill(0.0);
    composite_rigid_body(robot, &mut ws.composite, &ws.links.r, &ws.links.p, |i, k, value| {
        out[(i, k)] = value;
        out[(k, i)] = value;
    });
    Ok(())
}

/// The mass matrix D(q) by the composite-rigid-body algorithm; see
/// [`crba_into`]. The mass matrix of every front end (Euler-Lagrange's is
/// [`lagrange_mass_matrix`](crate::lagrange_mass_matrix)).
///
/// # Examples
///
/// ```
/// use scara_core::{kinetic_energy, mass_matrix, robots, Robot, State, Workspace};
///
/// // ½ q̇ᵀ M(q) q̇ is the kinetic energy.
/// let robot: Robot<6> = robots::puma560();
/// let (q, qd) = ([0.1, -0.7, 0.4, 1.2, -0.3, 0.8], [0.5, 0.2, -0.4, 1.0, 0.3, -0.6]);
/// let m = mass_matrix(&robot, &q)?;
/// let v = scara_core::nalgebra::DVector::from_column_slice(&qd);
/// let energy = kinetic_energy(&robot, &mut Workspace::new(), &State::new(&q, &qd))?;
/// assert!((0.5 * v.dot(&(&m * &v)) - energy).abs() < 1e-12);
/// # Ok::<(), scara_core::Error>(())
/// ```
#[cfg(feature = "alloc")]
pub fn mass_matrix<const N: usize>(robot: &Robot<N>, q: &[f64]) -> Result<nalgebra::DMatrix<f64>> {
    let mut out = nalgebra::DMatrix::zeros(robot.dof(), robot.dof());
    crba_into(robot, &mut Workspace::new(), q, out.as_view_mut())?;
    crate::error::check_finite_output(Quantity::MassMatrix, out.as_slice(), robot.dof())?;
    Ok(out)
}

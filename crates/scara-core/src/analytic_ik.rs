//! Analytic inverse kinematics: every joint solution of a tool pose, in
//! closed form, for the arm families that have one.
//!
//! The method is that of geometric subproblems (Paden and Kahan; in the
//! form of A. J. Elias and J. T. Wen, "IK-Geo: Unified robot inverse
//! kinematics using subproblem decomposition", Mechanism and Machine Theory
//! 209, 2025). The robot is read as a product of exponentials: at q = 0 each
//! joint i has a world axis hᵢ through a point pᵢ, the tool a pose M, and
//!
//! ```text
//! T(q) = e^{ξ₁q₁} ⋯ e^{ξₙqₙ} M,      g = T M⁻¹ = e^{ξ₁q₁} ⋯ e^{ξₙqₙ}
//! ```
//!
//! so that the axes and points alone decide which subproblems apply: DH
//! tables, modified DH and URDF placements are all the same to it. The
//! subproblems, each with at most two answers:
//!
//! | | finds θ such that |
//! |---|---|
//! | 1 | R(k, θ) p = q |
//! | 2 | R(k₁, θ₁) R(k₂, θ₂) p = q |
//! | 3 | ‖R(k, θ) p − q‖ = δ |
//! | 4 | hᵀ R(k, θ) p = δ |
//!
//! The families, detected from the axes at q = 0 to 1e-9 (m, and rad
//! between axes), with their largest number of solutions:
//!
//! - SCARA, revolute–revolute–prismatic (RRP) or RRPR, every axis parallel:
//!   the two elbows, 2. An RRP arm has three joints and reaches positions:
//!   its solutions put the tool's origin at the target's, the tool turned
//!   about the axes as each elbow leaves it (the target's rotation is not
//!   looked at). An RRPR arm reaches the full pose where the target's z
//!   axis is the tool's at q = 0 turned about the joints' axes.
//! - Six revolute joints with a spherical wrist (joints 3, 4, 5 meeting in
//!   one point, 0-based): 8. With joints 1 and 2 parallel (the Puma 560 and
//!   most industrial arms) or joints 0 and 1 meeting, the subproblems above
//!   suffice; with the first three joints in any other position (Pieper's
//!   general case) the wrist centre's two conditions on joint 1 leave a
//!   polynomial of degree four, whose real roots are the companion matrix's
//!   eigenvalues, each polished by Newton's method.
//! - Six revolute joints with joints 1, 2, 3 parallel and joints 4 and 5
//!   meeting (the Universal Robots UR3/5/10 and their kin): 8.
//!
//! Every candidate is checked by forward kinematics, so that a
//! subproblem's least-squares answer near a singularity is dropped rather
//! than returned; where a joint is free (a wrist at θ = 0), the solutions
//! are those the subproblems give, and fewer than the largest count.

use core::f64::consts::{PI, TAU};

use nalgebra::{Isometry3, Matrix2, Matrix2x3, Matrix3, Matrix4, Schur, Vector2, Vector3};

use crate::error::{check_finite_output, AnalyticMismatch, Error, Quantity, Result};
use crate::ik::{finite_target, limits};
use crate::kinematics::{frame_pose_into, joint_transform, update_poses, Frame, Placement};
use crate::model::{JointType, Robot};
use crate::trig::sin_cos;
use crate::workspace::Workspace;

/// The most solutions a pose has in any family the solver handles (a 6R
/// arm's eight): a slice this long holds them all.
pub const MAX_ANALYTIC_SOLUTIONS: usize = 8;

/// How close, in m and in rad, axes must be to parallel or to meeting for
/// a family to be recognised, and a solution to the target.
const GEOMETRY: f64 = 1e-9;

/// How near ±1 a cosine is taken for a double root.
const DOUBLE_ROOT: f64 = 1e-12;

/// How far past a limit (rad or m) a solution is taken to be at it, by rounding.
const LIMIT_SLACK: f64 = 1e-12;

/// Solutions whose joints all differ by less than this (rad or m) are one.
const SAME: f64 = 1e-9;

/// The arm families with a closed form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Family {
    /// RRP or RRPR, all axes parallel.
    Scara,
    /// Spherical wrist, joints 1 and 2 parallel.
    Spherical,
    /// Spherical wrist, joints 0 and 1 meeting at `shoulder`.
    SphericalShoulder,
    /// Spherical wrist, the first three joints in any other geometry.
    SphericalGeneral,
    /// Joints 1, 2, 3 parallel, joints 4 and 5 meeting.
    ThreeParallel,
}

/// The robot at q = 0 as the subproblems see it.
struct Geometry<const N: usize> {
    family: Family,
    /// The number of joints.
    dof: usize,
    /// Joint i's world axis hᵢ (unit).
    axis: [Vector3<f64>; N],
    /// A point on joint i's axis, its joint frame's origin.
    point: [Vector3<f64>; N],
    /// The tool's world pose at q = 0, M.
    tool: Matrix4<f64>,
    /// The point the family reduces the position to: the wrist centre, the
    /// meeting of joints 4 and 5, or a point on the SCARA's last revolute axis.
    centre: Vector3<f64>,
    /// Where joints 0 and 1 meet, for [`Family::SphericalShoulder`].
    shoulder: Vector3<f64>,
}

/// R(k, θ) = cos θ 1 + sin θ [k]ₓ + (1 − cos θ) k kᵀ (Rodrigues), k a unit vector.
fn rotation(k: &Vector3<f64>, theta: f64) -> Matrix3<f64> {
    let (s, c) = sin_cos(theta);
    Matrix3::from_diagonal_element(c) + k.cross_matrix() * s + k * k.transpose() * (1.0 - c)
}

/// A unit vector perpendicular to the unit vector k.
fn perpendicular(k: &Vector3<f64>) -> Vector3<f64> {
    let other = if k.x.abs() < 0.6 { Vector3::x() } else { Vector3::y() };
    k.cross(&other).normalize()
}

/// The sine of the angle between two unit axes, ‖a × b‖.
fn angle(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.cross(b).norm()
}

/// The distance from point x to the line through p along unit h.
fn distance_to_line(x: &Vector3<f64>, p: &Vector3<f64>, h: &Vector3<f64>) -> f64 {
    let d = x - p;
    (d - h * h.dot(&d)).norm()
}

/// The distance between two lines and the point nearest both (the midpoint
/// of their common perpendicular); `None` for parallel lines.
fn nearest_point(
    p: &Vector3<f64>,
    h: &Vector3<f64>,
    r: &Vector3<f64>,
    k: &Vector3<f64>,
) -> Option<(f64, Vector3<f64>)> {
    let n = h.cross(k);
    let s = n.norm_squared();
    if s <= GEOMETRY * GEOMETRY {
        return None;
    }
    let d = r - p;
    let t = d.cross(k).dot(&n) / s;
    let u = d.cross(h).dot(&n) / s;
    let (a, b) = (p + h * t, r + k * u);
    Some(((a - b).norm(), (a + b) * 0.5))
}

/// Subproblem 1: θ with R(k, θ) p = q, as near as it can be (p and q
/// measured from a point on the axis).
fn subproblem1(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>) -> f64 {
    let (p, q) = (p - k * k.dot(p), q - k * k.dot(q));
    libm::atan2(k.dot(&p.cross(&q)), p.dot(&q))
}

/// ±acos(c), for |c| ≤ 1 up to rounding; `None` past it. Within 1e-12 of
/// ±1 the two are one double root: acos would split it into two angles
/// 1e-6 apart from the rounding of c alone, both reaching the target.
fn two_angles(c: f64) -> Option<[f64; 2]> {
    // NaN, from a degenerate subproblem, is past it too.
    if c.is_nan() || c.abs() > 1.0 + GEOMETRY {
        return None;
    }
    let a = if 1.0 - c.abs() <= DOUBLE_ROOT {
        if c > 0.0 {
            0.0
        } else {
            PI
        }
    } else {
        libm::acos(c)
    };
    Some([a, -a])
}

/// Subproblem 3: θ with ‖R(k, θ) p − q‖ = δ (p, q from a point on the axis).
fn subproblem3(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>, delta: f64) -> Option<[f64; 2]> {
    let along = k.dot(&(p - q));
    let (pp, qp) = (p - k * k.dot(p), q - k * k.dot(q));
    let scale = pp.norm() * qp.norm();
    if scale <= GEOMETRY * GEOMETRY {
        return None;
    }
    let c = (pp.norm_squared() + qp.norm_squared() - (delta * delta - along * along)) / (2.0 * scale);
    let theta0 = subproblem1(k, &pp, &qp);
    two_angles(c).map(|a| a.map(|a| theta0 + a))
}

/// Subproblem 4: θ with hᵀ R(k, θ) p = δ.
fn subproblem4(h: &Vector3<f64>, k: &Vector3<f64>, p: &Vector3<f64>, delta: f64) -> Option<[f64; 2]> {
    // hᵀ R p = hᵀp∥ + cos θ hᵀp⊥ + sin θ hᵀ(k × p).
    let along = k * k.dot(p);
    let (a, b) = (h.dot(&(p - along)), h.dot(&k.cross(p)));
    let r = libm::hypot(a, b);
    if r <= GEOMETRY {
        return None;
    }
    let phi = libm::atan2(b, a);
    two_angles((delta - h.dot(&along)) / r).map(|t| t.map(|t| phi + t))
}

/// Subproblem 2: (θ₁, θ₂) with R(k₁, θ₁) R(k₂, θ₂) p = q, k₁ ∦ k₂.
fn subproblem2(k1: &Vector3<f64>, k2: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>) -> Option<[[f64; 2]; 2]> {
    // c = R(k₂, θ₂) p = R(k₁, −θ₁) q = α k₁ + β k₂ + γ (k₁ × k₂).
    let k12 = k1.dot(k2);
    let n = k1.cross(k2);
    let s = 1.0 - k12 * k12;
    let alpha = (k1.dot(q) - k12 * k2.dot(p)) / s;
    let beta = (k2.dot(p) - k12 * k1.dot(q)) / s;
    let g2 = p.norm_squared() - alpha * alpha - beta * beta - 2.0 * alpha * beta * k12;
    if g2 < -GEOMETRY * p.norm_squared().max(1.0) {
        return None;
    }
    let gamma = libm::sqrt(g2.max(0.0)) / n.norm();
    Some([gamma, -gamma].map(|gamma| {
        let c = k1 * alpha + k2 * beta + n * gamma;
        [subproblem1(k1, &c, q), subproblem1(k2, p, &c)]
    }))
}

/// Reads the family off the robot's axes at q = 0, `frame` its tool, or
/// says why none fits.
fn geometry<const N: usize>(robot: &Robot<N>, ws: &mut Workspace<N>, frame: Frame) -> Result<Geometry<N>> {
    let n = robot.dof();
    let joints = robot.joints();
    let chain = joints.iter().enumerate().all(|(i, j)| j.parent == i.checked_sub(1));
    if !chain || frame.attachment(robot)?.0 != Some(n - 1) {
        return Err(Error::NoAnalyticIk { mismatch: AnalyticMismatch::NotAChain });
    }
    let zero = [0.0; N];
    // It leaves the joint frames at q = 0 in the workspace.
    let tool = frame_pose_into(robot, ws, &zero[..n], frame)?;
    let base = robot.base().to_homogeneous();
    let (mut axis, mut point) = ([Vector3::zeros(); N], [Vector3::zeros(); N]);
    for i in 0..n {
        let frame = base * joint_transform(&ws.poses, i);
        axis[i] = frame.fixed_view::<3, 1>(0, 2).into();
        point[i] = frame.fixed_view::<3, 1>(0, 3).into();
    }
    let mut geometry = Geometry {
        family: Family::Scara,
        dof: n,
        axis,
        point,
        tool,
        centre: Vector3::zeros(),
        shoulder: Vector3::zeros(),
    };
    let (r, p) = (JointType::Revolute, JointType::Prismatic);
    let kinds = |expected: &[JointType]| n == expected.len() && joints.iter().zip(expected).all(|(j, &k)| j.kind == k);
    if kinds(&[r, r, p]) || kinds(&[r, r, p, r]) {
        if let Some(joint) = (1..n).find(|&i| angle(&axis[0], &axis[i]) > GEOMETRY) {
            let angle = libm::asin(angle(&axis[0], &axis[joint]).min(1.0));
            return Err(Error::NoAnalyticIk { mismatch: AnalyticMismatch::NotParallel { joint, angle } });
        }
        if distance_to_line(&point[1], &point[0], &axis[0]) <= GEOMETRY {
            return Err(Error::NoAnalyticIk { mismatch: AnalyticMismatch::CoincidentAxes });
        }
        geometry.centre = if n == 4 { point[3] } else { tool.fixed_view::<3, 1>(0, 3).into() };
        return Ok(geometry);
    }
    if !kinds(&[r; 6]) {
        return Err(Error::NoAnalyticIk { mismatch: AnalyticMismatch::JointTypes });
    }
    let gap = |i: usize, j: usize| nearest_point(&point[i], &axis[i], &point[j], &axis[j]);
    // The wrist: joints 3 and 4 meet, and joint 5 passes through that point.
    let wrist = gap(3, 4).map(|(d, w)| (d.max(distance_to_line(&w, &point[5], &axis[5])), w));
    let shoulder = angle(&axis[1], &axis[2]);
    let parallel = shoulder.max(angle(&axis[1], &axis[3]));
    let forearm = gap(4, 5);
    let first = angle(&axis[0], &axis[1]);
    let base = gap(0, 1);
    if let Some((_, w)) = wrist.filter(|&(d, _)| d <= GEOMETRY) {
        geometry.centre = w;
        if shoulder <= GEOMETRY && first > GEOMETRY {
            geometry.family = Family::Spherical;
            return Ok(geometry);
        }
        if let Some((_, o)) = base.filter(|&(d, _)| d <= GEOMETRY) {
            (geometry.family, geometry.shoulder) = (Family::SphericalShoulder, o);
            return Ok(geometry);
        }
        if shoulder <= GEOMETRY {
            return Err(Error::NoAnalyticIk { mismatch: AnalyticMismatch::FirstAxisParallel });
        }
        geometry.family = Family::SphericalGeneral;
        return Ok(geometry);
    }
    if let Some((_, c)) = forearm.filter(|&(d, _)| d <= GEOMETRY && parallel <= GEOMETRY) {
        if first <= GEOMETRY || angle(&axis[4], &axis[1]) <= GEOMETRY {
            return Err(Error::NoAnalyticIk { mismatch: AnalyticMismatch::FirstAxisParallel });
        }
        (geometry.family, geometry.centre) = (Family::ThreeParallel, c);
        return Ok(geometry);
    }
    Err(Error::NoAnalyticIk {
        mismatch: AnalyticMismatch::SixAxis {
            wrist: wrist.map_or(f64::INFINITY, |(d, _)| d),
            parallel: libm::asin(parallel.min(1.0)),
            forearm: forearm.map_or(f64::INFINITY, |(d, _)| d),
        },
    })
}

/// The candidates, unchecked, of one family: each calls `found` with a q.
fn candidates<const N: usize>(g: &Geometry<N>, target: &Matrix4<f64>, mut found: impl FnMut(&[f64])) {
    let (h, p) = (&g.axis, &g.point);
    // g = T M⁻¹: its rotation and what it does to a point.
    let rotation_g = target.fixed_view::<3, 3>(0, 0) * g.tool.fixed_view::<3, 3>(0, 0).transpose();
    let (tool_origin, target_origin): (Vector3<f64>, Vector3<f64>) =
        (g.tool.fixed_view::<3, 1>(0, 3).into(), target.fixed_view::<3, 1>(0, 3).into());
    let x = rotation_g * (g.centre - tool_origin) + target_origin;
    match g.family {
        Family::Scara => {
            // The rotations keep the component along the axes: it is the quill's travel.
            let d = h[2].dot(&(x - g.centre));
            let y = g.centre + h[2] * d;
            let reach = (x - p[0]).norm();
            for theta1 in subproblem3(&h[1], &(y - p[1]), &(p[0] - p[1]), reach).into_iter().flatten() {
                let elbow = p[1] + rotation(&h[1], theta1) * (y - p[1]);
                let theta0 = subproblem1(&h[0], &(elbow - p[0]), &(x - p[0]));
                let mut q = [theta0, theta1, d, 0.0];
                if g.dof == 4 {
                    let rest = (rotation(&h[0], theta0) * rotation(&h[1], theta1)).transpose() * rotation_g;
                    let v = perpendicular(&h[3]);
                    q[3] = subproblem1(&h[3], &v, &(rest * v));
                }
                found(&q);
            }
        }
        Family::Spherical => {
            // Rotations about the parallel joints 1 and 2 keep the component along them.
            let along = h[1].dot(&(g.centre - p[0]));
            for minus0 in subproblem4(&h[1], &h[0], &(x - p[0]), along).into_iter().flatten() {
                let theta0 = -minus0;
                let r0 = rotation(&h[0], theta0);
                let y = r0.transpose() * (x - p[0]) + p[0];
                let reach = (y - p[1]).norm();
                for theta2 in subproblem3(&h[2], &(g.centre - p[2]), &(p[1] - p[2]), reach).into_iter().flatten() {
                    let r2 = rotation(&h[2], theta2);
                    let theta1 = subproblem1(&h[1], &(p[2] + r2 * (g.centre - p[2]) - p[1]), &(y - p[1]));
                    let wrist = (r0 * rotation(&h[1], theta1) * r2).transpose() * rotation_g;
                    solve_wrist(h, &wrist, [theta0, theta1, theta2], &mut found);
                }
            }
        }
        Family::SphericalShoulder => {
            // Joints 0 and 1 leave their meeting point o where it is: the
            // elbow alone sets the wrist's distance from it.
            let o = g.shoulder;
            let reach = (x - o).norm();
            for theta2 in subproblem3(&h[2], &(g.centre - p[2]), &(o - p[2]), reach).into_iter().flatten() {
                let r2 = rotation(&h[2], theta2);
                let arm = p[2] + r2 * (g.centre - p[2]) - o;
                for [theta0, theta1] in subproblem2(&h[0], &h[1], &arm, &(x - o)).into_iter().flatten() {
                    let wrist = (rotation(&h[0], theta0) * rotation(&h[1], theta1) * r2).transpose() * rotation_g;
                    solve_wrist(h, &wrist, [theta0, theta1, theta2], &mut found);
                }
            }
        }
        Family::SphericalGeneral => {
            for [theta0, theta1, theta2] in pieper(h, p, &g.centre, &x).into_iter().flatten() {
                let wrist = (rotation(&h[0], theta0) * rotation(&h[1], theta1) * rotation(&h[2], theta2)).transpose()
                    * rotation_g;
                solve_wrist(h, &wrist, [theta0, theta1, theta2], &mut found);
            }
        }
        Family::ThreeParallel => {
            let axis = &h[1];
            // Rotations about joints 1–3 keep the component along them, and
            // joints 4 and 5 leave their meeting point where it is.
            let along = axis.dot(&(g.centre - p[0]));
            for minus0 in subproblem4(axis, &h[0], &(x - p[0]), along).into_iter().flatten() {
                let theta0 = -minus0;
                let r0 = rotation(&h[0], theta0);
                let seen = r0.transpose() * rotation_g;
                for theta4 in subproblem4(axis, &h[4], &h[5], axis.dot(&(seen * h[5]))).into_iter().flatten() {
                    let r4 = rotation(&h[4], theta4);
                    let theta5 = subproblem1(&h[5], &(rotation_g.transpose() * r0 * axis), &(r4.transpose() * axis));
                    let r123 = seen * rotation(&h[5], theta5).transpose() * r4.transpose();
                    let v = perpendicular(axis);
                    let theta123 = subproblem1(axis, &v, &(r123 * v));
                    let y = r0.transpose() * (x - p[0]) + p[0];
                    let z = y - r123 * (g.centre - p[3]);
                    let reach = (z - p[1]).norm();
                    for theta2 in subproblem3(&h[2], &(p[3] - p[2]), &(p[1] - p[2]), reach).into_iter().flatten() {
                        let elbow = p[2] + rotation(&h[2], theta2) * (p[3] - p[2]);
                        let theta1 = subproblem1(&h[1], &(elbow - p[1]), &(z - p[1]));
                        // Each parallel joint turns by its angle about ±axis.
                        let sign = |i: usize| h[i].dot(axis).signum();
                        let theta3 = sign(3) * (theta123 - sign(1) * theta1 - sign(2) * theta2);
                        found(&[theta0, theta1, theta2, theta3, theta4, theta5]);
                    }
                }
            }
        }
    }
}

/// The first three joints of a spherical-wrist arm in general position
/// (Pieper's case): (θ₀, θ₁, θ₂) that carry the wrist centre c to x, at most
/// four. With y(θ₀) = p₀ + R(h₀, −θ₀)(x − p₀) and z(θ₂) = p₂ + R(h₂, θ₂)(c − p₂),
/// joint 1 turns z into y, so both have the same height along h₁ and the
/// same distance from p₁: two equations linear in (cos θ₀, sin θ₀) and in
/// (cos θ₂, sin θ₂). Solved for one pair, the other's cos² + sin² = 1 is a
/// trigonometric polynomial of degree 2 (a quartic in tan(θ/2)).
fn pieper<const N: usize>(
    h: &[Vector3<f64>; N],
    p: &[Vector3<f64>; N],
    c: &Vector3<f64>,
    x: &Vector3<f64>,
) -> [Option<[f64; 3]>; 4] {
    // y − p₁ = d₀ + cos θ₀ u⊥ + sin θ₀ w₀ (w₀ = −h₀ × u) and z − p₁ = d₂ + cos θ₂ v⊥ + sin θ₂ w₂.
    let circle = |k: &Vector3<f64>, centre: &Vector3<f64>, r: Vector3<f64>, sign: f64| {
        let along = k * k.dot(&r);
        (centre + along - p[1], r - along, k.cross(&r) * sign)
    };
    let (d0, u, w0) = circle(&h[0], &p[0], x - p[0], -1.0);
    let (d2, v, w2) = circle(&h[2], &p[2], c - p[2], 1.0);
    // Rows: height along h₁, squared distance from p₁; columns: cos, sin, 1.
    let row = |d: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>| {
        Matrix2x3::new(
            h[1].dot(a),
            h[1].dot(b),
            h[1].dot(d),
            2.0 * d.dot(a),
            2.0 * d.dot(b),
            d.norm_squared() + a.norm_squared(),
        )
    };
    let (first, third) = (row(&d0, &u, &w0), row(&d2, &v, &w2));
    // first·(cos θ₀, sin θ₀, 1) = third·(cos θ₂, sin θ₂, 1): solved for the
    // pair whose 2×2 block is the better conditioned (joints 0 and 1
    // parallel leave first's singular).
    let conditioning = |m: &Matrix2x3<f64>| {
        let block = m.fixed_columns::<2>(0);
        block.determinant().abs() / block.norm_squared().max(f64::MIN_POSITIVE)
    };
    let swapped = conditioning(&third) > conditioning(&first);
    let (solved, other) = if swapped { (third, first) } else { (first, third) };
    let mut out = [None; 4];
    let Some(inverse) = solved.fixed_columns::<2>(0).into_owned().try_inverse() else { return out };
    // (cos α, sin α) = G (cos β, sin β) + g, α the solved joint, β the other.
    let gains = inverse * other.fixed_columns::<2>(0);
    let offset = inverse * (other.column(2) - solved.column(2));
    for (slot, beta) in out.iter_mut().zip(unit_circle_roots(&gains, &offset)) {
        let Some(beta) = beta else { continue };
        let cs = gains * Vector2::new(libm::cos(beta), libm::sin(beta)) + offset;
        let alpha = libm::atan2(cs.y, cs.x);
        let (theta0, theta2) = if swapped { (beta, alpha) } else { (alpha, beta) };
        let y = p[0] + rotation(&h[0], -theta0) * (x - p[0]);
        let z = p[2] + rotation(&h[2], theta2) * (c - p[2]);
        *slot = Some([theta0, subproblem1(&h[1], &(z - p[1]), &(y - p[1])), theta2]);
    }
    out
}

/// The angles β with ‖G (cos β, sin β) + g‖ = 1, at most four: the real roots
/// of the quartic in t = tan((β − φ)/2), φ an eighth of a turn chosen so
/// that no root lies near t = ∞, each polished by Newton's method on β.
fn unit_circle_roots(gains: &Matrix2<f64>, offset: &Vector2<f64>) -> [Option<f64>; 4] {
    let f = |beta: f64| (gains * Vector2::new(libm::cos(beta), libm::sin(beta)) + offset).norm_squared() - 1.0;
    // The quartic's leading coefficient is f(φ + π): take the eighth of a
    // turn where it is largest. f, unless it vanishes everywhere, has at
    // most four roots, so most of the eight are none.
    let phi = (0..8)
        .map(|k| f64::from(k) * 0.25 * PI)
        .max_by(|a, b| f(a + PI).abs().total_cmp(&f(b + PI).abs()))
        .unwrap_or(0.0);
    let (sp, cp) = (libm::sin(phi), libm::cos(phi));
    // (cos β, sin β) = R(φ) (cos γ, sin γ).
    let turned = gains * Matrix2::new(cp, -sp, sp, cp);
    let q = turned.transpose() * turned;
    let l = turned.transpose() * offset;
    let k = offset.norm_squared() - 1.0;
    let a = [
        q[(0, 0)] + 2.0 * l.x + k,
        4.0 * q[(0, 1)] + 4.0 * l.y,
        -2.0 * q[(0, 0)] + 4.0 * q[(1, 1)] + 2.0 * k,
        -4.0 * q[(0, 1)] + 4.0 * l.y,
        q[(0, 0)] - 2.0 * l.x + k,
    ];
    let mut out = [None; 4];
    let scale = a.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    // Every eighth of a turn a root (f vanishes everywhere: the joint is
    // free, a continuum of solutions), or no numbers: none to list.
    if a.iter().any(|c| !c.is_finite()) || a[4].abs() <= 1e-12 * scale {
        return out;
    }
    // The companion matrix of t⁴ + (a₃/a₄)t³ + … : its eigenvalues are the roots.
    let companion = Matrix4::new(
        -a[3] / a[4],
        -a[2] / a[4],
        -a[1] / a[4],
        -a[0] / a[4],
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
    );
    let derivative = |beta: f64| {
        let (s, c) = (libm::sin(beta), libm::cos(beta));
        2.0 * (gains * Vector2::new(c, s) + offset).dot(&(gains * Vector2::new(-s, c)))
    };
    // The QR iteration's budget is bounded: a matrix it cannot settle has no roots listed.
    let Some(schur) = Schur::try_new(companion, f64::EPSILON, 500) else { return out };
    for (slot, root) in out.iter_mut().zip(schur.complex_eigenvalues().iter()) {
        // Near-real roots too: a double root splits into a pair a rounding apart.
        if root.im.abs() > 1e-6 * (1.0 + root.re.abs()) {
            continue;
        }
        let mut beta = phi + 2.0 * libm::atan(root.re);
        for _ in 0..4 {
            let slope = derivative(beta);
            if slope == 0.0 {
                break;
            }
            beta -= f(beta) / slope;
        }
        *slot = Some(beta);
    }
    out
}

/// The spherical wrist: R(h₃, θ₃) R(h₄, θ₄) R(h₅, θ₅) = `wrist`.
fn solve_wrist<const N: usize>(
    h: &[Vector3<f64>; N],
    wrist: &Matrix3<f64>,
    arm: [f64; 3],
    found: &mut impl FnMut(&[f64]),
) {
    for [theta3, theta4] in subproblem2(&h[3], &h[4], &h[5], &(wrist * h[5])).into_iter().flatten() {
        let rest = (rotation(&h[3], theta3) * rotation(&h[4], theta4)).transpose() * wrist;
        let v = perpendicular(&h[5]);
        let theta5 = subproblem1(&h[5], &v, &(rest * v));
        found(&[arm[0], arm[1], arm[2], theta3, theta4, theta5]);
    }
}

/// Whether `pose` is `target` to [`GEOMETRY`]: the origins that near (m)
/// and, with `orientation`, the rotations (rad). Rotations θ apart differ
/// by ‖ᵗR − R‖_F = 2√2 sin(θ/2), below √2·GEOMETRY just where θ is below
/// GEOMETRY: no logarithm of the rotation is needed.
fn reaches(target: &Matrix4<f64>, pose: &Matrix4<f64>, orientation: bool) -> bool {
    let position = (target.fixed_view::<3, 1>(0, 3) - pose.fixed_view::<3, 1>(0, 3)).norm();
    let rotation = (target.fixed_view::<3, 3>(0, 0) - pose.fixed_view::<3, 3>(0, 0)).norm();
    position <= GEOMETRY && (!orientation || rotation <= core::f64::consts::SQRT_2 * GEOMETRY)
}

/// q's revolute joints moved by whole turns: a joint without limits to
/// within π of the reference, one with limits to the turn within them
/// nearest the reference. `false` if a joint cannot be brought within its limits.
fn within_limits<const N: usize>(robot: &Robot<N>, q: &mut [f64], reference: &[f64]) -> bool {
    for (i, (x, &r)) in q.iter_mut().zip(reference).enumerate() {
        let revolute = robot.joints()[i].kind == JointType::Revolute;
        if revolute {
            *x -= libm::round((*x - r) / TAU) * TAU;
        }
        if let Some([lower, upper]) = limits(robot, i) {
            // A solution at a limit may come out past it by rounding: the
            // slack takes it in, and the clamp puts it on the limit.
            let inside = (lower - LIMIT_SLACK)..=(upper + LIMIT_SLACK);
            if revolute && !inside.contains(x) {
                // The nearest turn inside, if the limits hold one.
                let up = *x + TAU * libm::ceil((inside.start() - *x) / TAU);
                let down = *x - TAU * libm::ceil((*x - inside.end()) / TAU);
                *x = match (inside.contains(&up), inside.contains(&down)) {
                    (true, true) if (down - r).abs() < (up - r).abs() => down,
                    (true, _) => up,
                    (_, true) => down,
                    _ => return false,
                };
            }
            if !inside.contains(x) {
                return false;
            }
            *x = x.clamp(lower, upper);
        }
    }
    true
}

/// The analytic solver of one robot's frame: the family read off the
/// robot once, for the many poses a path or a batch asks of it.
/// [`analytic_ik_into`] makes one for a single pose.
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::try_convert;
/// use scara_core::{frame_pose_into, robots, AnalyticIk, Frame, Robot, Workspace, MAX_ANALYTIC_SOLUTIONS};
///
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let solver = AnalyticIk::new(&robot, &mut ws, Frame::Tool)?;
/// let mut solutions = [[0.0; 6]; MAX_ANALYTIC_SOLUTIONS];
/// for q in [[0.1, -1.2, 1.4, -0.3, 0.9, 0.2], [-2.0, -0.6, -1.9, 1.1, -0.7, 2.5]] {
///     let target = try_convert(frame_pose_into(&robot, &mut ws, &q, Frame::Tool)?).expect("a rigid transform");
///     let count = solver.solve_into(&mut ws, &target, &q, &mut solutions)?;
///     // Eight at most: shoulder, elbow and wrist each one way or the other.
///     assert!((1..=8).contains(&count));
///     assert!(solutions[0].iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9));
/// }
/// # Ok::<(), scara_core::Error>(())
/// ```
pub struct AnalyticIk<'a, const N: usize> {
    robot: &'a Robot<N>,
    geometry: Geometry<N>,
    placement: Placement,
    /// Whether a solution must meet the target's orientation: an RRP
    /// SCARA's three joints reach positions only.
    orientation: bool,
}

impl<'a, const N: usize> AnalyticIk<'a, N> {
    /// The solver of `frame` of `robot` (a frame on the last link: the
    /// tool, the last link frame, or a named frame fixed to it).
    ///
    /// # Errors
    /// [`Error::NoAnalyticIk`] naming what the robot lacks where no family
    /// fits; [`Error::NoSuchFrame`] for a link frame the robot does not have.
    pub fn new(robot: &'a Robot<N>, ws: &mut Workspace<N>, frame: Frame) -> Result<Self> {
        let geometry = geometry(robot, ws, frame)?;
        // Three joints reach positions: an RRP SCARA's tool turns with its elbow.
        let orientation = robot.dof() > 3;
        Ok(AnalyticIk { robot, geometry, placement: Placement::new(robot, frame)?, orientation })
    }

    /// Every joint solution at which the frame reaches `target`, a world
    /// pose, into `solutions` (each row's first dof entries), sorted by
    /// their distance to `reference`, nearest first; see
    /// [`analytic_ik_into`]. Returns how many it wrote.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] if `reference` is not dof long;
    /// [`Error::NonFinite`] for a reference or target that is not finite.
    pub fn solve_into(
        &self,
        ws: &mut Workspace<N>,
        target: &Isometry3<f64>,
        reference: &[f64],
        solutions: &mut [[f64; N]],
    ) -> Result<usize> {
        let robot = self.robot;
        let n = robot.dof();
        robot.check_len(Quantity::Position, reference.len())?;
        check_finite_output(Quantity::Position, reference, n)?;
        let target = finite_target(target)?;
        let mut kept = [([0.0; N], 0.0); MAX_ANALYTIC_SOLUTIONS];
        let mut count = 0;
        candidates(&self.geometry, &target, |candidate| {
            let mut q = [0.0; N];
            q[..n].copy_from_slice(&candidate[..n]);
            if !within_limits(robot, &mut q[..n], reference) {
                return;
            }
            update_poses(robot, ws, &q[..n]);
            if !reaches(&target, &self.placement.pose(&ws.poses), self.orientation) {
                return;
            }
            let same = |other: &[f64; N]| other[..n].iter().zip(&q[..n]).all(|(a, b)| (a - b).abs() < SAME);
            if count == MAX_ANALYTIC_SOLUTIONS || kept[..count].iter().any(|(other, _)| same(other)) {
                return;
            }
            let distance = q[..n].iter().zip(reference).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
            kept[count] = (q, libm::sqrt(distance));
            count += 1;
        });
        let kept = &mut kept[..count];
        kept.sort_unstable_by(|a, b| a.1.total_cmp(&b.1));
        let written = count.min(solutions.len());
        for (row, (q, _)) in solutions.iter_mut().zip(kept.iter()) {
            *row = *q;
        }
        Ok(written)
    }
}

/// Analytic inverse kinematics without allocation: every joint solution at
/// which `frame` (the tool, or another frame on the last link) reaches
/// `target`, a world pose, into `solutions` (each row's first dof entries),
/// sorted by their distance to `reference` (the Euclidean norm of
/// q − reference), nearest first. Returns how many it wrote.
///
/// The family (SCARA, a 6R arm with a spherical wrist, a 6R arm with three
/// parallel joints; see
/// [the module](mod@crate::analytic_ik)) is read off the robot at every
/// call; [`AnalyticIk`] reads it once for many poses. Each solution reaches
/// the target to 1e-9 m and rad by forward kinematics (an RRP SCARA its
/// position alone) and is within the joint limits: a revolute joint
/// without limits is taken within π of the reference, one with limits at
/// the turn (θ + 2πk) within them nearest the reference, and a solution
/// that no turn brings within them is dropped, as is a prismatic joint
/// outside them. Solutions that agree to 1e-9 are merged. There are at
/// most [`MAX_ANALYTIC_SOLUTIONS`] (8 for a 6R arm, 2 for a SCARA; fewer
/// where some branches are out of reach, as half a UR's often are); a
/// shorter slice receives the nearest that fit, and rows past the count
/// returned are left as they were. An unreachable target has none: 0.
///
/// # Examples
///
/// ```
/// use scara_core::nalgebra::try_convert;
/// use scara_core::{analytic_ik_into, frame_pose_into, robots, Frame, Robot, Workspace, MAX_ANALYTIC_SOLUTIONS};
///
/// let robot: Robot<6> = robots::puma560();
/// let mut ws = Workspace::new();
/// let q = [0.3, -0.5, 0.8, 0.2, 0.6, -0.4];
/// let target = try_convert(frame_pose_into(&robot, &mut ws, &q, Frame::Tool)?).expect("a rigid transform");
/// let mut solutions = [[0.0; 6]; MAX_ANALYTIC_SOLUTIONS];
/// let count = analytic_ik_into(&robot, &mut ws, Frame::Tool, &target, &q, &mut solutions)?;
/// // The arm's eight: shoulder left and right, elbow up and down, wrist flipped or not.
/// assert_eq!(count, 8);
/// // The nearest to the reference is the q the pose came from.
/// assert!(solutions[0].iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9));
/// # Ok::<(), scara_core::Error>(())
/// ```
///
/// # Errors
/// [`Error::NoAnalyticIk`] naming what the robot lacks where no family
/// fits (or that the frame is not on the last link);
/// [`Error::DimensionMismatch`] if `reference` is not dof long;
/// [`Error::NonFinite`] for a reference or target that is not finite.
pub fn analytic_ik_into<const N: usize>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    frame: Frame,
    target: &Isometry3<f64>,
    reference: &[f64],
    solutions: &mut [[f64; N]],
) -> Result<usize> {
    AnalyticIk::new(robot, ws, frame)?.solve_into(ws, target, reference, solutions)
}

/// Every analytic solution at which `frame` reaches `target`, each dof long, nearest `reference`
/// first; see [`analytic_ik_into`].
#[cfg(feature = "alloc")]
pub fn analytic_ik<const N: usize>(
    robot: &Robot<N>,
    frame: Frame,
    target: &Isometry3<f64>,
    reference: &[f64],
) -> Result<alloc::vec::Vec<alloc::vec::Vec<f64>>> {
    let mut solutions = [[0.0; N]; MAX_ANALYTIC_SOLUTIONS];
    let count = analytic_ik_into(robot, &mut Workspace::new(), frame, target, reference, &mut solutions)?;
    Ok(solutions[..count].iter().map(|q| q[..robot.dof()].to_vec()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// f(β) = E sin 2β vanishes at every quarter turn, and only there: its
    /// four roots are found even though no quarter turn can be the shift.
    #[test]
    fn roots_at_every_quarter_turn_are_found() {
        let e = 0.5;
        // GᵀG = [[1, E], [E, 1]], so ‖G (cos β, sin β)‖² − 1 = E sin 2β.
        let gains = Matrix2::new(1.0, e, 0.0, libm::sqrt(1.0 - e * e));
        let mut roots: [f64; 4] = unit_circle_roots(&gains, &Vector2::zeros()).map(|r| {
            let r = r.expect("four roots");
            r - TAU * libm::floor(r / TAU)
        });
        roots.sort_by(f64::total_cmp);
        for (root, quarter) in roots.iter().zip([0.0, 0.5 * PI, PI, 1.5 * PI]) {
            let apart = libm::fabs(root - quarter);
            assert!(apart < 1e-12 || libm::fabs(apart - TAU) < 1e-12, "{roots:?}");
        }
    }
}

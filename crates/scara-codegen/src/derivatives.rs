//! ∂τ/∂q and ∂τ/∂q̇ by the library's analytical passes unrolled: the
//! core's `rnea_derivatives_into` (Carpentier and Mansard's O(n²) passes in
//! frame 0, about the first joint's origin at q = 0), each spatial quantity
//! six nodes, so that the structure's zeros fold as they do in the other
//! functions (S of the revolute joint whose origin the passes are taken
//! about has no linear part, the first joint's ψ is zero, gravity along its
//! axis leaves its c zero). Symbols as in the core's `spatial` and
//! `derivatives` modules:
//!
//! | symbol | meaning, in the fixed frame of the passes, about the reference point |
//! |--------|------------------------------------------------------|
//! | Sᵢ, vᵢ, aᵢ | joint i's motion subspace, link i's velocity and acceleration (a of the base (0, −g)) |
//! | ψᵢ, cᵢ | v_λ(i) × Sᵢ, and a_λ(i) × Sᵢ + v_λ(i) × ψᵢ |
//! | Iᵢ, hᵢ, fᵢ, Bᵢ | spatial inertia, momentum, net force, inertia rate |
//! | Iᶜ, Bᶜ, Hᶜ, F | their sums over link i and all it carries |
//! | Pᵢ, Qᵢ | Iᶜᵢ Sᵢ, and Bᶜᵢ Sᵢ − Sᵢ ×* Hᶜᵢ |
//!
//! For j at or below i on i's path to the base, ∂τᵢ/∂qⱼ = Pᵢ·cⱼ + Qᵢ·ψⱼ and
//! ∂τᵢ/∂q̇ⱼ = Qᵢ·Sⱼ + 2 Pᵢ·ψⱼ; for i strictly below j, ∂τᵢ/∂qⱼ =
//! Sᵢ·(Sⱼ ×* Fⱼ + Iᶜⱼ cⱼ + Bᶜⱼ ψⱼ + ψⱼ ×* Hᶜⱼ) and ∂τᵢ/∂q̇ⱼ = Sᵢ·(Bᶜⱼ Sⱼ +
//! 2 Iᶜⱼ ψⱼ + Sⱼ ×* Hᶜⱼ); zero across branches of a tree. Viscous friction
//! adds to ∂τᵢ/∂q̇ᵢ; Coulomb friction, constant on either side of q̇ = 0,
//! and armature (it multiplies q̈ alone) add nothing.

use scara_core::nalgebra::{Matrix3, Vector3};
use scara_core::JointType;

use crate::algorithms::{inputs, joint_frames, link_title, poses, M3, V3};
use crate::graph::{Graph, Id, Input};
use crate::structure::{snap_rotation, Body, Structure, DUST};

/// A spatial motion vector (ω, v), v the velocity at the reference point.
#[derive(Clone, Copy)]
struct Motion {
    w: V3,
    v: V3,
}

/// A spatial force vector (n, f), n the moment about the reference point.
#[derive(Clone, Copy)]
struct Force {
    n: V3,
    f: V3,
}

/// A (composite) body's spatial inertia about the reference point: mass,
/// first moment h and the symmetric rotational inertia A.
#[derive(Clone, Copy)]
struct Inertia {
    mass: Id,
    h: V3,
    a: M3,
}

/// The upper triangle of a symmetric matrix made by `entry`, mirrored.
fn symmetric(g: &mut Graph, mut entry: impl FnMut(&mut Graph, usize, usize) -> Id) -> M3 {
    let [xx, xy, xz, yy, yz, zz] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)].map(|(r, c)| entry(g, r, c));
    [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
}

impl Motion {
    fn zero(g: &mut Graph) -> Motion {
        Motion { w: g.zeros(), v: g.zeros() }
    }

    fn add(self, g: &mut Graph, x: Motion) -> Motion {
        Motion { w: g.vadd(self.w, x.w), v: g.vadd(self.v, x.v) }
    }

    fn scale(self, g: &mut Graph, s: Id) -> Motion {
        Motion { w: g.scale(s, self.w), v: g.scale(s, self.v) }
    }

    /// self × x.
    fn cross(self, g: &mut Graph, x: Motion) -> Motion {
        let w = g.cross(self.w, x.w);
        let (wv, vw) = (g.cross(self.w, x.v), g.cross(self.v, x.w));
        Motion { w, v: g.vadd(wv, vw) }
    }

    /// self ×* x.
    fn cross_force(self, g: &mut Graph, x: Force) -> Force {
        let (wn, vf) = (g.cross(self.w, x.n), g.cross(self.v, x.f));
        Force { n: g.vadd(wn, vf), f: g.cross(self.w, x.f) }
    }

    /// self·x, the power of x on self.
    fn dot(self, g: &mut Graph, x: Force) -> Id {
        let (n, f) = (g.dot(&self.w, &x.n), g.dot(&self.v, &x.f));
        g.add(n, f)
    }
}

impl Force {
    fn add(self, g: &mut Graph, x: Force) -> Force {
        Force { n: g.vadd(self.n, x.n), f: g.vadd(self.f, x.f) }
    }
}

impl Inertia {
    /// I x = (A ω + h × v, m v − h × ω).
    fn apply(&self, g: &mut Graph, x: Motion) -> Force {
        let (aw, hv) = (g.mat_vec(&self.a, x.w), g.cross(self.h, x.v));
        let (mv, hw) = (g.scale(self.mass, x.v), g.cross(self.h, x.w));
        Force { n: g.vadd(aw, hv), f: g.vsub(mv, hw) }
    }

    /// The rotational block of B = v ×* I − I v× at v = (ω, u): X + Xᵀ +
    /// 2 (u·h) 1 with X = ω×A − h uᵀ, as the core's `Inertia::rate` (each
    /// diagonal entry's u·h over the two other axes, the own axis's share
    /// cancelling against X's). B's other blocks are ±W× with W = m u + ω ×
    /// h, the momentum's linear part: the passes read them from the momentum.
    fn rate(&self, g: &mut Graph, v: Motion) -> M3 {
        let columns = [0, 1, 2].map(|c| g.cross(v.w, [self.a[0][c], self.a[1][c], self.a[2][c]]));
        let hu: [[Id; 3]; 3] = [0, 1, 2].map(|r| [0, 1, 2].map(|c| g.mul(self.h[r], v.v[c])));
        symmetric(g, |g, r, c| {
            if r == c {
                let (j, k) = ((r + 1) % 3, (r + 2) % 3);
                let others = g.add(hu[j][j], hu[k][k]);
                let x = g.add(columns[r][r], others);
                g.add(x, x)
            } else {
                let x_rc = g.sub(columns[c][r], hu[r][c]);
                let x_cr = g.sub(columns[r][c], hu[c][r]);
                g.add(x_rc, x_cr)
            }
        })
    }

    fn add(&self, g: &mut Graph, x: &Inertia) -> Inertia {
        Inertia {
            mass: g.add(self.mass, x.mass),
            h: g.vadd(self.h, x.h),
            a: symmetric(g, |g, r, c| g.add(self.a[r][c], x.a[r][c])),
        }
    }
}

/// What the passes sum over a link and all it carries: Iᶜ, the rotational
/// block of Bᶜ, Hᶜ and F.
#[derive(Clone, Copy)]
struct Composite {
    inertia: Inertia,
    rate: M3,
    momentum: Force,
    force: Force,
}

impl Composite {
    fn add(&self, g: &mut Graph, x: &Composite) -> Composite {
        Composite {
            inertia: self.inertia.add(g, &x.inertia),
            rate: symmetric(g, |g, r, c| g.add(self.rate[r][c], x.rate[r][c])),
            momentum: self.momentum.add(g, x.momentum),
            force: self.force.add(g, x.force),
        }
    }
}

/// One link alone, posed at (r, o): its inertia, momentum, force and inertia rate.
fn link_composite(g: &mut Graph, b: &Body, (r, o): (M3, V3), v: Motion, a: Motion) -> Composite {
    let link = link_inertia(g, b.mass, &b.com, &b.inertia, &r, o);
    let h = link.apply(g, v);
    let (ia, vh) = (link.apply(g, a), v.cross_force(g, h));
    Composite { inertia: link, rate: link.rate(g, v), momentum: h, force: ia.add(g, vh) }
}

/// R I Rᵀ of a constant inertia I = λ 1 + Σ dₖ wₖ wₖᵀ, λ its middle
/// principal moment and wₖ the axes of the others (dₖ their excess over
/// λ): λ 1 + Σ dₖ (R wₖ)(R wₖ)ᵀ, two rank-one terms where a product of
/// three matrices would be, one for a symmetric top, none for a sphere.
/// An axis within rounding of a joint axis is that axis, a moment within
/// rounding of the middle one is it, as the structure's other numbers are.
fn turned_inertia(g: &mut Graph, inertia: &Matrix3<f64>, rotation: &M3) -> M3 {
    let eigen = scara_core::nalgebra::SymmetricEigen::new(*inertia);
    let axes = snap_rotation(&eigen.eigenvectors);
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
    let middle = eigen.eigenvalues[order[1]];
    let scale = eigen.eigenvalues.amax();
    let terms: Vec<(V3, V3)> = [order[0], order[2]]
        .into_iter()
        .filter_map(|k| {
            let excess = eigen.eigenvalues[k] - middle;
            (excess.abs() > DUST * scale).then(|| {
                let axis = g.vector(&axes.column(k).into_owned());
                let turned = g.mat_vec(rotation, axis);
                let excess = g.constant(excess);
                (g.scale(excess, turned), turned)
            })
        })
        .collect();
    let middle = g.constant(middle);
    symmetric(g, |g, r, c| {
        let mut sum = if r == c { middle } else { g.zero() };
        for &(scaled, turned) in &terms {
            let product = g.mul(scaled[r], turned[c]);
            sum = g.add(sum, product);
        }
        sum
    })
}

/// Link i's spatial inertia about the reference point, its joint frame at
/// `rotation` and `origin`: centre c = R·Pc + o, h = m c, A = R I Rᵀ + the
/// point mass's share (each diagonal entry over the two other axes, as the
/// core's parallel-axis term).
fn link_inertia(
    g: &mut Graph,
    mass: f64,
    com: &Vector3<f64>,
    inertia: &Matrix3<f64>,
    rotation: &M3,
    origin: V3,
) -> Inertia {
    let local = g.vector(com);
    let turned = g.mat_vec(rotation, local);
    let centre = g.vadd(turned, origin);
    let mass = g.constant(mass);
    let h = g.scale(mass, centre);
    let turned = turned_inertia(g, inertia, rotation);
    let a = symmetric(g, |g, r, c| {
        let shift = if r == c {
            let (j, k) = ((r + 1) % 3, (r + 2) % 3);
            let (jj, kk) = (g.mul(centre[j], h[j]), g.mul(centre[k], h[k]));
            g.add(jj, kk)
        } else {
            let product = g.mul(centre[r], h[c]);
            g.neg(product)
        };
        g.add(turned[r][c], shift)
    });
    Inertia { mass, h, a }
}

/// ∂τ/∂q then ∂τ/∂q̇, each dof × dof row-major (entry i·dof + j is ∂τᵢ/∂xⱼ),
/// at (q, q̇, q̈), the structure's friction and gravity as `rnea` takes them.
///
/// The passes hold in any fixed frame. The one a joint's frame is in at
/// this q, about its origin, makes that joint's S and its link's inertia
/// constants and every rotation from it one turn shorter (the rotations
/// before it walked back from it); which joint leaves the fewest operations
/// depends on the robot, so the first few from the base are tried, and
/// about any fixed point: a joint's own origin, one several share, or that
/// of one of the first joints (a point on several axes makes their S pure
/// rotations). Where gravity is along the first joint's axis, that joint's
/// angle enters nothing.
pub(crate) fn rnea_derivatives(g: &mut Graph, s: &Structure, q: &[Id], qd: &[Id], qdd: &[Id]) -> Vec<Id> {
    let frame = if g.is_verbatim() {
        (0, Point::Own)
    } else {
        let operations = |&frame: &(usize, Point)| operations_in_frame_of(s, frame);
        let near_base = (0..s.dof()).filter(|&i| s.path_to(i).len() <= FRAMES_TRIED).take(FRAMES_TRIED);
        let best = near_base
            .flat_map(|centre| [(centre, Point::Own), (centre, Point::Shared)])
            .min_by_key(operations)
            .unwrap_or((0, Point::Own));
        // Then, in that frame, about the origin of each of the first joints
        // (but the frame's own, tried already): a wrist's, whose S have no
        // linear part there, can beat a shared one.
        let origins = (0..s.dof().min(POINTS_TRIED)).filter(|&k| k != best.0).map(|k| (best.0, Point::Origin(k)));
        std::iter::once(best).chain(origins).min_by_key(operations).unwrap_or(best)
    };
    in_frame_of(g, s, frame, q, qd, qdd)
}

/// How many operations [`in_frame_of`] leaves for `frame`, in a graph of its own.
fn operations_in_frame_of(s: &Structure, frame: (usize, Point)) -> usize {
    let mut trial = Graph::new();
    let [q, qd, qdd] = [Input::Position, Input::Velocity, Input::Acceleration].map(|x| inputs(&mut trial, x, s.dof()));
    let out = in_frame_of(&mut trial, s, frame, &q, &qd, &qdd);
    trial.counts(&trial.live(out)).total()
}

/// The point the passes are taken about.
#[derive(Clone, Copy, Debug)]
enum Point {
    /// The origin of the joint whose frame they are in.
    Own,
    /// The origin the most joints share, if two or more share one.
    Shared,
    /// The origin of joint k.
    Origin(usize),
}

/// The origin the most joints share (the centre of a spherical wrist, a
/// shoulder's two axes), if two or more share one: the joints there have
/// motion subspaces with no linear part.
fn shared_origin(poses: &[(M3, V3)]) -> Option<V3> {
    let sharing = |o: &V3| poses.iter().filter(|(_, other)| other == o).count();
    let (_, at) = poses.iter().copied().fold(None, |best: Option<(usize, V3)>, (_, o)| {
        let count = sharing(&o);
        match best {
            Some((most, _)) if most >= count => best,
            _ if count >= 2 => Some((count, o)),
            _ => best,
        }
    })?;
    Some(at)
}

/// How many joints from the base (and how far out) [`rnea_derivatives`] tries the frame of.
const FRAMES_TRIED: usize = 3;

/// How many joints, from the first, [`rnea_derivatives`] tries the origin of as the point.
const POINTS_TRIED: usize = 8;

/// [`rnea_derivatives`] in the frame of joint `centre`, about `point`.
fn in_frame_of(
    g: &mut Graph,
    s: &Structure,
    (centre, point): (usize, Point),
    q: &[Id],
    qd: &[Id],
    qdd: &[Id],
) -> Vec<Id> {
    let n = s.dof();
    if n == 0 {
        return Vec::new();
    }
    let frames = joint_frames(g, s, q);
    let identity = g.matrix(&Matrix3::identity());
    let mut posed = vec![None; n];
    posed[centre] = Some((identity, g.zeros()));
    let path = s.path_to(centre);
    let title = format!("pose of the joint frame in joint {centre}'s frame");
    let title = title.as_str();
    for pair in path.windows(2).rev() {
        let (k, j) = (pair[0], pair[1]);
        g.section(link_title(k, &s.bodies[k], title));
        let (r, o) = posed[j].expect("posed from the centre down");
        // Rₖ = Rⱼ Lⱼᵀ row by row (row r of A Lᵀ is L applied to row r of A), oₖ = oⱼ − Rₖ tⱼ.
        let rotation = r.map(|row| frames.rotation[j].apply(g, row));
        let moved = g.mat_vec(&rotation, frames.origin[j]);
        posed[k] = Some((rotation, g.vsub(o, moved)));
    }
    // Frame 0, the root joints' parent, from the root on the path.
    let first = path[0];
    let (r, o) = posed[first].expect("the root of the path is posed");
    let rotation = r.map(|row| frames.rotation[first].apply(g, row));
    let moved = g.mat_vec(&rotation, frames.origin[first]);
    let root = (rotation, g.vsub(o, moved));
    let others: Vec<usize> = (0..n).filter(|&i| posed[i].is_none()).collect();
    let poses = poses(g, s, &frames, &others, posed, root, title);
    let poses: Vec<(M3, V3)> = poses.into_iter().map(|p| p.expect("every joint is posed")).collect();
    let at = match point {
        Point::Own => None,
        Point::Shared => shared_origin(&poses),
        Point::Origin(k) => Some(poses[k].1),
    };
    let poses = match at {
        Some(at) => poses.into_iter().map(|(r, o)| (r, g.vsub(o, at))).collect(),
        None => poses,
    };
    let zero = Motion::zero(g);
    let up = g.vector(&-s.gravity);
    let gravity = Motion { w: g.zeros(), v: g.mat_vec(&root.0, up) };
    let (mut axis, mut v, mut a, mut psi, mut c) =
        (vec![zero; n], vec![zero; n], vec![zero; n], vec![zero; n], vec![zero; n]);
    // Outward: each link's motion.
    for (i, b) in s.bodies.iter().enumerate() {
        let (r, o) = poses[i];
        g.section(link_title(i, b, "motion subspace S, velocity v, acceleration a, psi and c"));
        let z = [r[0][2], r[1][2], r[2][2]];
        axis[i] = match b.kind {
            JointType::Revolute => Motion { w: z, v: g.cross(o, z) },
            JointType::Prismatic => Motion { w: g.zeros(), v: z },
        };
        let (v_parent, a_parent) = b.parent.map_or((zero, gravity), |p| (v[p], a[p]));
        let moving = axis[i].scale(g, qd[i]);
        v[i] = v_parent.add(g, moving);
        psi[i] = v_parent.cross(g, axis[i]);
        let (driven, turning) = (axis[i].scale(g, qdd[i]), psi[i].scale(g, qd[i]));
        let sum = a_parent.add(g, driven);
        a[i] = sum.add(g, turning);
        let (a_s, v_psi) = (a_parent.cross(g, axis[i]), v_parent.cross(g, psi[i]));
        c[i] = a_s.add(g, v_psi);
    }
    // Inward: link i's inertia, momentum, force and inertia rate, made
    // where its composite is (so that they are not held from the outward
    // pass to here), joined to its children's; then row and column i
    // against every joint below it, and the composite joins its parent's.
    let mut carried: Vec<Option<Composite>> = vec![None; n];
    let mut by_q = vec![g.zero(); n * n];
    let mut by_qd = vec![g.zero(); n * n];
    for (i, b) in s.bodies.iter().enumerate().rev() {
        let (s_i, psi_i, c_i) = (axis[i], psi[i], c[i]);
        g.section(link_title(i, b, "spatial inertia I, momentum h, force f and inertia rate B"));
        let own = link_composite(g, b, poses[i], v[i], a[i]);
        let whole = match carried[i] {
            Some(children) => children.add(g, &own),
            None => own,
        };
        g.section(link_title(i, b, "derivatives of tau by the joints it rides on, and theirs by this joint"));
        let Composite { inertia: composite, rate: composite_rate, momentum: h, force: f } = whole;
        let p = composite.apply(g, s_i);
        // Bᶜ x ± x ×* Hᶜ, Bᶜ's off-diagonal blocks ±W× being Hᶜ's linear
        // part's: (R ω + ω × n, 2 ω × f) with the plus, a pure moment
        // R ω − ω × n + 2 f × v with the minus (R the rotational block, (n,
        // f) = Hᶜ), so that Qᵢ has no force part.
        let twice_f = g.vadd(h.f, h.f);
        let plus = |g: &mut Graph, x: Motion| {
            let (rw, wn) = (g.mat_vec(&composite_rate, x.w), g.cross(x.w, h.n));
            Force { n: g.vadd(rw, wn), f: g.cross(x.w, twice_f) }
        };
        let rate_axis = g.mat_vec(&composite_rate, s_i.w);
        let axis_n = g.cross(s_i.w, h.n);
        let fv = g.cross(twice_f, s_i.v);
        let minus = g.vsub(rate_axis, axis_n);
        let q_i = g.vadd(minus, fv);
        // Sᵢ ×* F + Iᶜ c + Bᶜ ψ + ψ ×* Hᶜ and Bᶜ S + S ×* Hᶜ + 2 Iᶜ ψ: τ below i moved by qᵢ and q̇ᵢ.
        let (s_f, i_c, b_psi) = (s_i.cross_force(g, f), composite.apply(g, c_i), plus(g, psi_i));
        let first = s_f.add(g, i_c);
        let moved_by_q = first.add(g, b_psi);
        let i_psi = composite.apply(g, psi_i);
        let twice = i_psi.add(g, i_psi);
        let on_axis = Force { n: g.vadd(rate_axis, axis_n), f: g.cross(s_i.w, twice_f) };
        let moved_by_qd = on_axis.add(g, twice);
        let mut k = Some(i);
        while let Some(j) = k {
            let (c_p, psi_q) = (c[j].dot(g, p), g.dot(&psi[j].w, &q_i));
            by_q[i * n + j] = g.add(c_p, psi_q);
            let (s_q, psi_p) = (g.dot(&axis[j].w, &q_i), psi[j].dot(g, p));
            let twice = g.add(psi_p, psi_p);
            by_qd[i * n + j] = g.add(s_q, twice);
            if j != i {
                by_q[j * n + i] = axis[j].dot(g, moved_by_q);
                by_qd[j * n + i] = axis[j].dot(g, moved_by_qd);
            }
            k = s.bodies[j].parent;
        }
        let viscous = g.constant(b.friction.viscous);
        by_qd[i * n + i] = g.add(by_qd[i * n + i], viscous);
        if let Some(parent) = b.parent {
            carried[parent] = Some(match carried[parent] {
                Some(others) => others.add(g, &whole),
                None => whole,
            });
        }
    }
    by_q.extend(by_qd);
    by_q
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};
    use scara_core::nalgebra::{DMatrixViewMut, Isometry3, Vector3};
    use scara_core::{rnea_derivatives_into, Friction, Joint, JointType, Link, Robot, State, Workspace};
    use scara_io::{LoadedRobot, SourceFormat, CAPACITY};

    use super::{in_frame_of, Point};
    use crate::algorithms::inputs;
    use crate::graph::{Graph, Input, Node};
    use crate::structure::Structure;

    /// Every node's value at (q, q̇, q̈), in the order they were made.
    fn evaluate(g: &Graph, [q, qd, qdd]: [&[f64]; 3]) -> Vec<f64> {
        let mut value: Vec<f64> = Vec::with_capacity(g.len());
        for at in 0..g.len() {
            let x = |id: crate::graph::Id| value[id.0 as usize];
            let v = match g.node(crate::graph::Id(at as u32)) {
                Node::Constant(bits) => f64::from_bits(bits),
                Node::Input(Input::Position, i) => q[i],
                Node::Input(Input::Velocity, i) => qd[i],
                Node::Input(Input::Acceleration, i) => qdd[i],
                Node::Input(Input::Torque, _) => unreachable!("the derivatives read no torque"),
                Node::Sin(i) => q[i].sin(),
                Node::Cos(i) => q[i].cos(),
                Node::Add(a, b) => x(a) + x(b),
                Node::Sub(a, b) => x(a) - x(b),
                Node::Mul(a, b) => x(a) * x(b),
                Node::Div(a, b) => x(a) / x(b),
                Node::Neg(a) => -x(a),
                Node::Coulomb(..) => unreachable!("Coulomb friction has no derivative"),
            };
            value.push(v);
        }
        value
    }

    fn example(name: &str) -> LoadedRobot {
        scara_io::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)).expect("an example")
    }

    /// Two chains on one base, the second's root placed apart and turned,
    /// its first joint prismatic: frame 0 reached from either root.
    fn two_roots() -> LoadedRobot {
        let link =
            |m: f64| Link::from_components(m, Vector3::new(0.1, -0.05, 0.2), [0.02, 0.03, 0.01, 0.001, -0.002, 0.003]);
        let placed = |x: f64, roll: f64| Isometry3::new(Vector3::new(x, 0.2, 0.3), Vector3::new(roll, 0.4, -0.2));
        let mut rubbing = Joint::new(JointType::Revolute, placed(0.2, -0.7)).with_link(link(1.5)).with_parent(Some(0));
        rubbing.friction.viscous = 0.7;
        let joints = [
            Joint::new(JointType::Revolute, placed(0.3, 0.5)).with_link(link(2.0)),
            rubbing,
            Joint::new(JointType::Prismatic, placed(-0.4, 1.1)).with_link(link(1.0)).with_coulomb([0.5, -0.3]),
            Joint::new(JointType::Revolute, placed(0.1, 0.9)).with_link(link(0.5)).with_parent(Some(2)),
            Joint::new(JointType::Revolute, placed(0.0, 0.3)).with_link(link(0.7)).with_parent(Some(1)),
        ];
        let robot: scara_io::AnyRobot = Robot::tree(&joints)
            .and_then(|r| r.with_gravity(Vector3::new(1.0, -2.0, -9.0)))
            .and_then(|r| r.with_base(Isometry3::new(Vector3::new(0.5, 0.0, 1.0), Vector3::new(0.3, 0.0, 0.2))))
            .expect("a tree");
        LoadedRobot::new(
            robot,
            "two roots".into(),
            (0..joints.len()).map(|i| format!("j{i}")).collect(),
            SourceFormat::Toml,
        )
    }

    /// A UR-style arm as its URDF places it: joint frames at the links'
    /// ends, the wrist's three axes apart, so that the last joint's origin
    /// is on two axes and shared by no other joint's.
    fn ur_arm() -> LoadedRobot {
        // Origin and axis of each joint in its parent link, the link's mass, centre height and moments.
        type Joint = (&'static str, &'static str, &'static str, f64, f64, [f64; 3]);
        let joints: [Joint; 6] = [
            ("0 0 0.1273", "0 0 0", "0 0 1", 7.8, 0.0, [0.031, 0.031, 0.022]),
            ("0 0.22 0", "0 1.5707963267948966 0", "0 1 0", 12.9, 0.306, [0.42, 0.42, 0.036]),
            ("0 -0.17 0.612", "0 0 0", "0 1 0", 3.9, 0.286, [0.11, 0.11, 0.011]),
            ("0 0 0.5723", "0 1.5707963267948966 0", "0 1 0", 2.0, 0.0, [0.0051, 0.0051, 0.0055]),
            ("0 0.115 0", "0 0 0", "0 0 1", 2.0, 0.0, [0.0051, 0.0051, 0.0055]),
            ("0 0 0.1157", "0 0 0", "0 1 0", 0.2, 0.0, [0.00053, 0.00053, 0.00057]),
        ];
        let mut urdf = String::from("<robot name=\"ur\"><link name=\"l0\"/>");
        for (i, (xyz, rpy, axis, mass, centre, [ixx, iyy, izz])) in joints.iter().enumerate() {
            let k = i + 1;
            urdf += &format!(
                "<link name=\"l{k}\"><inertial><mass value=\"{mass}\"/><origin xyz=\"0 0 {centre}\"/>\
                 <inertia ixx=\"{ixx}\" ixy=\"0\" ixz=\"0\" iyy=\"{iyy}\" iyz=\"0\" izz=\"{izz}\"/></inertial></link>\
                 <joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{k}\"/>\
                 <origin xyz=\"{xyz}\" rpy=\"{rpy}\"/><axis xyz=\"{axis}\"/>\
                 <limit lower=\"-6\" upper=\"6\" effort=\"100\" velocity=\"3\"/></joint>"
            );
        }
        urdf += "</robot>";
        scara_io::load_str(&urdf, SourceFormat::Urdf, None).expect("a UR-style arm")
    }

    /// About the origin of a joint past the shared ones (the UR's last),
    /// the passes take fewer operations than about any joint's own origin
    /// or a shared one in the frames near the base: the generator finds it.
    #[test]
    fn a_wrist_origin_is_tried_as_the_point() {
        let robot = ur_arm();
        let s = Structure::of(&robot, true);
        let n = s.dof();
        let kept = {
            let mut g = Graph::new();
            let [q, qd, qdd] = [Input::Position, Input::Velocity, Input::Acceleration].map(|x| inputs(&mut g, x, n));
            let out = super::rnea_derivatives(&mut g, &s, &q, &qd, &qdd);
            g.counts(&g.live(out)).total()
        };
        let near_base = (0..super::FRAMES_TRIED)
            .flat_map(|c| [Point::Own, Point::Shared].map(|p| (c, p)))
            .map(|frame| super::operations_in_frame_of(&s, frame))
            .min();
        assert!(
            kept < near_base.expect("frames"),
            "{kept} operations, against {near_base:?} about a joint near the base"
        );
    }

    /// The analytical passes in the frame of every joint, not only the
    /// one the generator keeps, give the library's derivatives.
    #[test]
    fn every_frame_gives_the_library_derivatives() {
        // The loader's capacity takes more stack than a test thread has, unoptimised.
        std::thread::Builder::new().stack_size(256 << 20).spawn(every_frame).expect("a thread").join().expect("passed");
    }

    fn every_frame() {
        let mut rng = StdRng::seed_from_u64(22);
        let mut ws: Box<Workspace<CAPACITY>> = Box::new(Workspace::new());
        for robot in [
            example("scara.toml"),
            example("puma560.toml"),
            example("gripper.urdf"),
            example("arm_mdh.toml"),
            two_roots(),
            ur_arm(),
        ] {
            let s = Structure::of(&robot, true);
            let n = s.dof();
            let points = [Point::Own, Point::Shared].into_iter().chain((0..n).map(Point::Origin));
            for (centre, point) in (0..n).flat_map(|c| points.clone().map(move |p| (c, p))) {
                let mut g = Graph::new();
                let [q, qd, qdd] =
                    [Input::Position, Input::Velocity, Input::Acceleration].map(|x| inputs(&mut g, x, n));
                let out = in_frame_of(&mut g, &s, (centre, point), &q, &qd, &qdd);
                for _ in 0..20 {
                    let mut draw = || (0..n).map(|_| rng.random_range(-3.0..3.0)).collect::<Vec<f64>>();
                    let (q, qd, qdd) = (draw(), draw(), draw());
                    let value = evaluate(&g, [&q, &qd, &qdd]);
                    let (mut by_q, mut by_qd, mut m) = (vec![0.0; n * n], vec![0.0; n * n], vec![0.0; n * n]);
                    rnea_derivatives_into(
                        &robot.robot,
                        &mut ws,
                        &State::new(&q, &qd),
                        &qdd,
                        Friction::Included,
                        DMatrixViewMut::from_slice(&mut by_q, n, n),
                        DMatrixViewMut::from_slice(&mut by_qd, n, n),
                        DMatrixViewMut::from_slice(&mut m, n, n),
                    )
                    .expect("derivatives");
                    // The library's matrices by column, the generated ones by row.
                    let want: Vec<f64> =
                        [&by_q, &by_qd].iter().flat_map(|w| (0..n * n).map(|k| w[k / n + n * (k % n)])).collect();
                    let scale = want.iter().fold(1e-3f64, |m, w| m.max(w.abs()));
                    for (k, (&id, want)) in out.iter().zip(&want).enumerate() {
                        let error = (value[id.0 as usize] - want).abs() / scale;
                        assert!(
                            error <= 1e-12,
                            "{} in the frame of joint {centre} (about {point:?}): entry {k} {error:e} off",
                            robot.name
                        );
                    }
                }
            }
        }
    }
}

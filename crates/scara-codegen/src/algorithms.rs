//! The book's recursions unrolled link by link into a [`Graph`]: the same
//! frames, the same order of passes and the same friction and drive terms
//! as the core's `rnea_into`, `crba_into`, `frame_pose_into` and
//! `jacobian_into`, each quantity a vector of nodes instead of numbers.
//!
//! | symbol | meaning (link i, in joint frame i)                        |
//! |--------|-----------------------------------------------------------|
//! | ω, ω̇   | angular velocity and acceleration                         |
//! | v̇      | linear acceleration of the frame origin, with −g           |
//! | h, K   | first and second moments of the link about the origin: m c, ∫ r rᵀ dm |
//! | f, n   | force and moment on link i from its parent (n about the origin) |
//! | R, P   | ⁱ⁻¹Rᵢ = R₀ Rz(qᵢ) and ⁱ⁻¹Pᵢ, frame i in its parent's frame   |
//! | mᶜ, hᶜ, Iᶜ | the composite body's mass, first moment and inertia about the origin |

use scara_core::nalgebra::{Matrix3, Vector3};
use scara_core::JointType;

use crate::graph::{Graph, Id, Input};
use crate::structure::{Body, Structure};

pub(crate) type V3 = [Id; 3];
/// A 3 × 3 matrix of nodes, row by row.
pub(crate) type M3 = [[Id; 3]; 3];

impl Graph {
    pub(crate) fn vector(&mut self, v: &Vector3<f64>) -> V3 {
        [self.constant(v.x), self.constant(v.y), self.constant(v.z)]
    }

    pub(crate) fn matrix(&mut self, m: &Matrix3<f64>) -> M3 {
        [0, 1, 2].map(|r| [0, 1, 2].map(|c| self.constant(m[(r, c)])))
    }

    pub(crate) fn zeros(&mut self) -> V3 {
        let z = self.zero();
        [z; 3]
    }

    pub(crate) fn vadd(&mut self, a: V3, b: V3) -> V3 {
        [0, 1, 2].map(|k| self.add(a[k], b[k]))
    }

    pub(crate) fn vsub(&mut self, a: V3, b: V3) -> V3 {
        [0, 1, 2].map(|k| self.sub(a[k], b[k]))
    }

    pub(crate) fn scale(&mut self, s: Id, v: V3) -> V3 {
        v.map(|x| self.mul(s, x))
    }

    pub(crate) fn cross(&mut self, a: V3, b: V3) -> V3 {
        let mut component = |i: usize, j: usize| {
            let (x, y) = (self.mul(a[i], b[j]), self.mul(a[j], b[i]));
            self.sub(x, y)
        };
        [component(1, 2), component(2, 0), component(0, 1)]
    }

    /// M v.
    pub(crate) fn mat_vec(&mut self, m: &M3, v: V3) -> V3 {
        [0, 1, 2].map(|r| self.dot(&m[r], &v))
    }

    /// Mᵀ v.
    fn mat_tr_vec(&mut self, m: &M3, v: V3) -> V3 {
        [0, 1, 2].map(|c| {
            let column = [m[0][c], m[1][c], m[2][c]];
            self.dot(&column, &v)
        })
    }

    pub(crate) fn mat_mul(&mut self, a: &M3, b: &M3) -> M3 {
        [0, 1, 2].map(|r| {
            [0, 1, 2].map(|c| {
                let column = [b[0][c], b[1][c], b[2][c]];
                self.dot(&a[r], &column)
            })
        })
    }

    /// R S Rᵀ of a symmetric S, its upper triangle computed and mirrored.
    fn conjugate(&mut self, r: &M3, s: &M3) -> M3 {
        let rs = self.mat_mul(r, s);
        let mut out = [[self.zero(); 3]; 3];
        for i in 0..3 {
            for j in i..3 {
                out[i][j] = self.dot(&rs[i], &r[j]);
                out[j][i] = out[i][j];
            }
        }
        out
    }

    fn madd(&mut self, a: &M3, b: &M3) -> M3 {
        [0, 1, 2].map(|r| [0, 1, 2].map(|c| self.add(a[r][c], b[r][c])))
    }

    /// k [(a·b) 1 − ½(a bᵀ + b aᵀ)], the core's parallel-axis term times
    /// k, each diagonal entry the sum over the two other axes; k and ½k are
    /// multiplied into a, so that for constant a (a joint's origin) the
    /// factor costs nothing.
    fn parallel(&mut self, a: V3, b: V3, k: f64) -> M3 {
        let (whole, half) = (self.constant(k), self.constant(0.5 * k));
        let (ka, half_ka) = (self.scale(whole, a), self.scale(half, a));
        let mut out = [[self.zero(); 3]; 3];
        for i in 0..3 {
            let (j, l) = ((i + 1) % 3, (i + 2) % 3);
            let (along_j, along_l) = (self.mul(ka[j], b[j]), self.mul(ka[l], b[l]));
            out[i][i] = self.add(along_j, along_l);
            for j in i + 1..3 {
                let (ab, ba) = (self.mul(half_ka[i], b[j]), self.mul(half_ka[j], b[i]));
                let sum = self.add(ab, ba);
                out[i][j] = self.neg(sum);
                out[j][i] = out[i][j];
            }
        }
        out
    }
}

/// ⁱ⁻¹Rᵢ = R₀ Rz(qᵢ) of one joint: its constant part and, for a revolute
/// joint, the nodes of cos qᵢ and sin qᵢ.
#[derive(Clone, Copy)]
pub(crate) struct JointRotation {
    fixed: Matrix3<f64>,
    cos_sin: Option<(Id, Id)>,
}

impl JointRotation {
    /// R v = R₀ Rz v.
    pub(crate) fn apply(&self, g: &mut Graph, v: V3) -> V3 {
        let turned = match self.cos_sin {
            Some((c, s)) => {
                let (cx, sy, sx, cy) = (g.mul(c, v[0]), g.mul(s, v[1]), g.mul(s, v[0]), g.mul(c, v[1]));
                [g.sub(cx, sy), g.add(sx, cy), v[2]]
            }
            None => v,
        };
        let fixed = g.matrix(&self.fixed);
        g.mat_vec(&fixed, turned)
    }

    /// Rᵀ v = Rzᵀ R₀ᵀ v.
    pub(crate) fn apply_transposed(&self, g: &mut Graph, v: V3) -> V3 {
        let fixed = g.matrix(&self.fixed);
        let u = g.mat_tr_vec(&fixed, v);
        match self.cos_sin {
            Some((c, s)) => {
                let (cx, sy, cy, sx) = (g.mul(c, u[0]), g.mul(s, u[1]), g.mul(c, u[1]), g.mul(s, u[0]));
                [g.add(cx, sy), g.sub(cy, sx), u[2]]
            }
            None => u,
        }
    }

    /// Rz(qᵢ) alone, as a matrix of nodes.
    fn turn(&self, g: &mut Graph) -> M3 {
        let (zero, one) = (g.zero(), g.constant(1.0));
        match self.cos_sin {
            Some((c, s)) => {
                let minus_s = g.neg(s);
                [[c, minus_s, zero], [s, c, zero], [zero, zero, one]]
            }
            None => [[one, zero, zero], [zero, one, zero], [zero, zero, one]],
        }
    }

    /// `a` R = (`a` R₀) Rz, the constant product folded first.
    pub(crate) fn after(&self, g: &mut Graph, a: &M3) -> M3 {
        let fixed = g.matrix(&self.fixed);
        let a_fixed = g.mat_mul(a, &fixed);
        let turn = self.turn(g);
        g.mat_mul(&a_fixed, &turn)
    }

    /// R S Rᵀ of a symmetric S, as R₀ (Rz S Rzᵀ) R₀ᵀ, each factor either a
    /// product of matrices or, as `turns` says, a turn in one plane.
    fn conjugate(&self, g: &mut Graph, s: &M3, turns: Turns) -> M3 {
        let turned = match self.cos_sin {
            Some((c, sin)) if turns.joint_in_plane => g.conjugate_in_plane(s, 2, c, sin),
            _ => {
                let turn = self.turn(g);
                g.conjugate(&turn, s)
            }
        };
        match plane_turn(&self.fixed).filter(|_| turns.fixed_in_plane) {
            Some((axis, c, sin)) => {
                let (c, sin) = (g.constant(c), g.constant(sin));
                g.conjugate_in_plane(&turned, axis, c, sin)
            }
            None => {
                let fixed = g.matrix(&self.fixed);
                g.conjugate(&fixed, &turned)
            }
        }
    }
}

/// How the composite-rigid-body algorithm turns a composite inertia into
/// its parent's frame. A turn in one plane takes 15 operations where the
/// product of matrices takes 27 (a turn about z), but the product's R S
/// also turns the inertia's column that the mass matrix's column carries
/// up the tree, which the plane's turn leaves to be computed again: which
/// costs less depends on the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Turns {
    /// The joint's own turn Rz(q) in the plane.
    joint_in_plane: bool,
    /// A fixed rotation about one coordinate axis in its plane.
    fixed_in_plane: bool,
}

/// The axis, cosine and sine of a constant rotation about one coordinate
/// axis that is not a signed permutation (whose product with a matrix
/// folds to nothing): a twist of α about x as DH frames and URDF origins
/// give them.
fn plane_turn(r: &Matrix3<f64>) -> Option<(usize, f64, f64)> {
    let signed_permutation = r.iter().all(|&x| x == 0.0 || x.abs() == 1.0);
    if signed_permutation {
        return None;
    }
    (0..3).find_map(|k| {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let about_k = r[(k, k)] == 1.0 && [r[(k, i)], r[(k, j)], r[(i, k)], r[(j, k)]] == [0.0; 4];
        about_k.then(|| (k, r[(i, i)], r[(j, i)]))
    })
}

impl Graph {
    /// R S Rᵀ of a symmetric S and a turn R by an angle with cosine `c`
    /// and sine `s` about coordinate axis `k`, in the plane (i, j) after it:
    /// the entries along k turned as a vector, the trace of the plane's
    /// block kept, and that block's difference of diagonal entries and its
    /// off-diagonal entry turned by the double angle (c² − s², 2cs).
    fn conjugate_in_plane(&mut self, m: &M3, k: usize, c: Id, s: Id) -> M3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let mut out = *m;
        let (ci, sj) = (self.mul(c, m[i][k]), self.mul(s, m[j][k]));
        let (si, cj) = (self.mul(s, m[i][k]), self.mul(c, m[j][k]));
        out[i][k] = self.sub(ci, sj);
        out[j][k] = self.add(si, cj);
        let (cc, ss, cs) = (self.mul(c, c), self.mul(s, s), self.mul(c, s));
        let two_cs = self.add(cs, cs);
        // S'ᵢᵢ = Sᵢᵢ − Δ, S'ⱼⱼ = Sⱼⱼ + Δ, Δ = s² (Sᵢᵢ − Sⱼⱼ) + 2cs Sᵢⱼ.
        let difference = self.sub(m[i][i], m[j][j]);
        let (a, b) = (self.mul(ss, difference), self.mul(two_cs, m[i][j]));
        let delta = self.add(a, b);
        out[i][i] = self.sub(m[i][i], delta);
        out[j][j] = self.add(m[j][j], delta);
        let cos_twice = self.sub(cc, ss);
        let (a, b) = (self.mul(cs, difference), self.mul(cos_twice, m[i][j]));
        out[i][j] = self.add(a, b);
        for (row, column) in [(i, k), (j, k), (i, j)] {
            out[column][row] = out[row][column];
        }
        out
    }
}

/// The joint frames of every link at q: R and P of each, in its parent's frame.
pub(crate) struct JointFrames {
    pub rotation: Vec<JointRotation>,
    pub origin: Vec<V3>,
}

pub(crate) fn link_title(i: usize, b: &Body, quantity: &str) -> String {
    format!("link {i} \"{}\": {quantity}", scara_io::escape_controls(&b.name))
}

/// sin and cos of each revolute joint's q, each made once, and each joint's
/// origin (moved along z by a prismatic joint's q).
pub(crate) fn joint_frames(g: &mut Graph, s: &Structure, q: &[Id]) -> JointFrames {
    let mut rotation = Vec::with_capacity(s.dof());
    let mut origin = Vec::with_capacity(s.dof());
    // All at once, ahead of the links: they depend on q alone.
    g.section("sin and cos of each revolute joint's q");
    let revolute = |b: &Body| b.kind == JointType::Revolute;
    let cos_sin: Vec<Option<(Id, Id)>> =
        s.bodies.iter().enumerate().map(|(i, b)| revolute(b).then(|| (g.cos(i), g.sin(i)))).collect();
    for (i, b) in s.bodies.iter().enumerate() {
        match b.kind {
            JointType::Revolute => {
                rotation.push(JointRotation { fixed: b.rotation, cos_sin: cos_sin[i] });
                origin.push(g.vector(&b.translation));
            }
            JointType::Prismatic => {
                g.section(link_title(i, b, "joint origin, moved along z by q"));
                rotation.push(JointRotation { fixed: b.rotation, cos_sin: None });
                let axis = g.vector(&b.rotation.column(2).into_owned());
                let along = g.scale(q[i], axis);
                let translation = g.vector(&b.translation);
                origin.push(g.vadd(translation, along));
            }
        }
    }
    JointFrames { rotation, origin }
}

/// The input nodes of one array.
pub(crate) fn inputs(g: &mut Graph, input: Input, dof: usize) -> Vec<Id> {
    (0..dof).map(|i| g.input(input, i)).collect()
}

/// v × (s ẑ).
fn cross_z(g: &mut Graph, v: V3, s: Id) -> V3 {
    let (x, y) = (g.mul(v[1], s), g.mul(v[0], s));
    [x, g.neg(y), g.zero()]
}

/// K = ∫ r rᵀ dm of a link about its joint origin, from its inertia about
/// the centre of mass: ½ tr(I) 1 − I + m c cᵀ.
fn second_moment(b: &Body) -> Matrix3<f64> {
    let about_com = Matrix3::identity() * (0.5 * b.inertia.trace()) - b.inertia;
    about_com + b.com * b.com.transpose() * b.mass
}

/// ∫ r × (U r) dm = I ω̇ + ω × I ω of a link of second moment `k` about
/// its origin, as the axial vector of U K − (U K)ᵀ: five products and five
/// sums a component, where I ω̇, I ω and their cross product take fourteen.
/// U's diagonal enters only by the differences of its entries, ωⱼ² − ωᵢ²:
/// its common part −|ω|² times K is symmetric, and drops out.
fn turning_moment(g: &mut Graph, u: &M3, w: V3, k: &Matrix3<f64>) -> V3 {
    let k = g.matrix(k);
    [0, 1, 2].map(|axis| {
        let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
        let (wi, wj) = (g.mul(w[i], w[i]), g.mul(w[j], w[j]));
        let spread = g.sub(wj, wi);
        let plus = g.dot(&[u[j][axis], u[j][i], spread], &[k[axis][i], k[i][i], k[i][j]]);
        let minus = g.dot(&[u[i][axis], u[i][j]], &[k[axis][j], k[j][j]]);
        g.sub(plus, minus)
    })
}

/// U = ω̇× + ω×ω× of a link (Khalil and Kleinfinger's), so that U r = ω̇ ×
/// r + ω × (ω × r) is the acceleration of a point r of the link relative
/// to its origin: made once for its centre of mass and its children's
/// origins, each entry a product or two, where each point's two cross
/// products would cost four times its components.
fn point_acceleration(g: &mut Graph, w: V3, wd: V3) -> M3 {
    let squares = [0, 1, 2].map(|k| g.mul(w[k], w[k]));
    let mut u = [[g.zero(); 3]; 3];
    for k in 0..3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let others = g.add(squares[i], squares[j]);
        u[k][k] = g.neg(others);
        // ω ωᵀ off the diagonal, and ω̇× whose (i, j) entry is −ω̇ₖ.
        let product = g.mul(w[i], w[j]);
        (u[i][j], u[j][i]) = (g.sub(product, wd[k]), g.add(product, wd[k]));
    }
    u
}

/// τ of the Newton-Euler recursion at (q, q̇, q̈), armature and friction as
/// the structure gives them, under the structure's gravity.
pub(crate) fn rnea(g: &mut Graph, s: &Structure, q: &[Id], qd: &[Id], qdd: &[Id]) -> Vec<Id> {
    let frames = joint_frames(g, s, q);
    let n = s.dof();
    let (mut omega, mut omega_dot, mut v_dot) = (vec![g.zeros(); n], vec![g.zeros(); n], vec![g.zeros(); n]);
    let (mut f, mut moment) = (vec![g.zeros(); n], vec![g.zeros(); n]);
    let zero = g.zero();
    let mut rate = vec![[[zero; 3]; 3]; n];
    // Outward: ω, ω̇, v̇ of every link from the base out, then its F and N.
    for (i, b) in s.bodies.iter().enumerate() {
        let rotation = frames.rotation[i];
        g.section(link_title(i, b, "angular velocity omega and acceleration omega_dot"));
        let (omega_in, omega_dot_in, parent_v_dot) = match b.parent {
            Some(p) => {
                let (w, wd) = (omega[p], omega_dot[p]);
                let relative = g.mat_vec(&rate[p], frames.origin[i]);
                let at_origin = g.vadd(relative, v_dot[p]);
                (rotation.apply_transposed(g, w), rotation.apply_transposed(g, wd), at_origin)
            }
            // The base is still, and accelerates up at −g to stand in for gravity.
            None => {
                let zeros = g.zeros();
                let gravity = g.vector(&-s.gravity);
                (zeros, zeros, gravity)
            }
        };
        let (mut w, mut wd) = (omega_in, omega_dot_in);
        let vd = match b.kind {
            JointType::Revolute => {
                w[2] = g.add(w[2], qd[i]);
                let coriolis = cross_z(g, omega_in, qd[i]);
                wd = g.vadd(wd, coriolis);
                wd[2] = g.add(wd[2], qdd[i]);
                g.section(link_title(i, b, "linear acceleration v_dot of the origin"));
                rotation.apply_transposed(g, parent_v_dot)
            }
            JointType::Prismatic => {
                g.section(link_title(i, b, "linear acceleration v_dot of the origin"));
                let mut vd = rotation.apply_transposed(g, parent_v_dot);
                let twice = g.add(qd[i], qd[i]);
                let coriolis = cross_z(g, omega_in, twice);
                vd = g.vadd(vd, coriolis);
                vd[2] = g.add(vd[2], qdd[i]);
                vd
            }
        };
        g.section(link_title(i, b, "force f and moment n of the link about its origin"));
        rate[i] = point_acceleration(g, w, wd);
        // f = m v̇ + U h and n = h × v̇ + ∫ r × (U r) dm, of the first and
        // second moments h and K about the origin.
        let h = g.vector(&(b.com * b.mass));
        let mass = g.constant(b.mass);
        let (m_vd, u_h) = (g.scale(mass, vd), g.mat_vec(&rate[i], h));
        let h_x_vd = g.cross(h, vd);
        let turning = turning_moment(g, &rate[i], w, &second_moment(b));
        (omega[i], omega_dot[i], v_dot[i]) = (w, wd, vd);
        f[i] = g.vadd(m_vd, u_h);
        moment[i] = g.vadd(turning, h_x_vd);
    }
    // Inward: τ from the leaves in, each link passing R f and R n + P × R f to its parent.
    let mut tau = vec![g.zero(); n];
    for (i, b) in s.bodies.iter().enumerate().rev() {
        g.section(link_title(i, b, "joint torque tau"));
        let armature = g.constant(b.armature);
        let rotor = g.mul(armature, qdd[i]);
        let along = match b.kind {
            JointType::Revolute => moment[i][2],
            JointType::Prismatic => f[i][2],
        };
        let rigid = g.add(rotor, along);
        let viscous = g.constant(b.friction.viscous);
        let viscous = g.mul(viscous, qd[i]);
        let coulomb = g.coulomb(qd[i], b.friction.coulomb);
        let friction = g.add(viscous, coulomb);
        tau[i] = g.add(rigid, friction);
        if let Some(p) = b.parent {
            g.section(link_title(i, b, "force f and moment n passed to the parent"));
            let rotation = frames.rotation[i];
            let to_parent_f = rotation.apply(g, f[i]);
            let turned_n = rotation.apply(g, moment[i]);
            let p_x_f = g.cross(frames.origin[i], to_parent_f);
            let to_parent_n = g.vadd(turned_n, p_x_f);
            f[p] = g.vadd(f[p], to_parent_f);
            moment[p] = g.vadd(moment[p], to_parent_n);
        }
    }
    tau
}

/// The mass matrix by the composite-rigid-body algorithm, armature on the
/// diagonal, row-major (dof × dof), its composite inertias turned whichever
/// way leaves the fewest operations.
pub(crate) fn mass_matrix(g: &mut Graph, s: &Structure, q: &[Id]) -> Vec<Id> {
    let products = Turns { joint_in_plane: false, fixed_in_plane: false };
    let turns = if g.is_verbatim() {
        products
    } else {
        let choices = [false, true]
            .map(|joint_in_plane| [false, true].map(|fixed_in_plane| Turns { joint_in_plane, fixed_in_plane }));
        choices.into_iter().flatten().min_by_key(|&turns| operations_turned(s, turns)).unwrap_or(products)
    };
    mass_matrix_turned(g, s, q, turns)
}

/// How many operations [`mass_matrix_turned`] leaves for `turns`, in a graph of its own.
fn operations_turned(s: &Structure, turns: Turns) -> usize {
    let mut trial = Graph::new();
    let q = inputs(&mut trial, Input::Position, s.dof());
    let out = mass_matrix_turned(&mut trial, s, &q, turns);
    trial.counts(&trial.live(out)).total()
}

/// The mass matrix, composite inertias turned as `turns` says.
fn mass_matrix_turned(g: &mut Graph, s: &Structure, q: &[Id], turns: Turns) -> Vec<Id> {
    let frames = joint_frames(g, s, q);
    let n = s.dof();
    // Each link alone, about its origin: m, h = m c, I + m parallel(c, c).
    let mut mass: Vec<f64> = s.bodies.iter().map(|b| b.mass).collect();
    let mut first_moment: Vec<V3> = Vec::with_capacity(n);
    let mut inertia: Vec<M3> = Vec::with_capacity(n);
    for (i, b) in s.bodies.iter().enumerate() {
        g.section(link_title(i, b, "mass properties about the joint origin"));
        let about_com = g.matrix(&b.inertia);
        let m = g.constant(b.mass);
        let c = g.vector(&b.com);
        let shift = g.parallel(c, c, b.mass);
        first_moment.push(g.scale(m, c));
        inertia.push(g.madd(&about_com, &shift));
    }
    let zero = g.zero();
    let mut out = vec![zero; n * n];
    let along = |kind: JointType, f: &V3, n: &V3| match kind {
        JointType::Revolute => n[2],
        JointType::Prismatic => f[2],
    };
    // From the leaves in, each composite complete once its children are in
    // it: its column of M carried up to the base, then the composite added
    // to its parent's, so that each is used as soon as it is made.
    for (i, b) in s.bodies.iter().enumerate().rev() {
        g.section(link_title(i, b, "mass matrix column"));
        let h = first_moment[i];
        let (mut f, mut moment) = match b.kind {
            JointType::Revolute => {
                let minus_hy = g.neg(h[1]);
                ([minus_hy, h[0], zero], [inertia[i][0][2], inertia[i][1][2], inertia[i][2][2]])
            }
            JointType::Prismatic => {
                let minus_hx = g.neg(h[0]);
                ([zero, zero, g.constant(mass[i])], [h[1], minus_hx, zero])
            }
        };
        let armature = g.constant(b.armature);
        let diagonal = along(b.kind, &f, &moment);
        out[i * n + i] = g.add(diagonal, armature);
        let mut j = i;
        while let Some(parent) = s.bodies[j].parent {
            let rotation = frames.rotation[j];
            f = rotation.apply(g, f);
            let turned = rotation.apply(g, moment);
            let p_x_f = g.cross(frames.origin[j], f);
            moment = g.vadd(turned, p_x_f);
            j = parent;
            let entry = along(s.bodies[j].kind, &f, &moment);
            out[j * n + i] = entry;
            out[i * n + j] = entry;
        }
        let Some(p) = b.parent else { continue };
        g.section(link_title(i, b, "composite body seen from the parent"));
        let rotation = frames.rotation[i];
        let origin = frames.origin[i];
        let m = g.constant(mass[i]);
        let h = rotation.apply(g, first_moment[i]);
        let moved = g.scale(m, origin);
        let turned = rotation.conjugate(g, &inertia[i], turns);
        let shift = g.parallel(origin, origin, mass[i]);
        let cross_terms = g.parallel(origin, h, 2.0);
        // The parts known ahead summed first, where they fold into one constant.
        mass[p] += mass[i];
        let known = g.vadd(first_moment[p], moved);
        first_moment[p] = g.vadd(known, h);
        let known = g.madd(&inertia[p], &shift);
        let sum = g.madd(&known, &turned);
        inertia[p] = g.madd(&sum, &cross_terms);
    }
    out
}

/// The world pose (rotation and origin) of each joint frame on the path to
/// joint `last`, the base's pose applied.
fn world_poses(g: &mut Graph, s: &Structure, frames: &JointFrames, last: usize) -> Vec<Option<(M3, V3)>> {
    let base_rotation = g.matrix(&s.base.fixed_view::<3, 3>(0, 0).into_owned());
    let base_origin = g.vector(&s.base.fixed_view::<3, 1>(0, 3).into_owned());
    let unposed = vec![None; s.dof()];
    poses(g, s, frames, &s.path_to(last), unposed, (base_rotation, base_origin), "world pose of the joint frame")
}

/// `poses` with the pose of each of `joints` (every parent before its
/// child) added, each from its parent's, a root joint's from `root`, in
/// the frame those are given in; `quantity` names it.
pub(crate) fn poses(
    g: &mut Graph,
    s: &Structure,
    frames: &JointFrames,
    joints: &[usize],
    mut poses: Vec<Option<(M3, V3)>>,
    root: (M3, V3),
    quantity: &str,
) -> Vec<Option<(M3, V3)>> {
    for &i in joints {
        let b = &s.bodies[i];
        g.section(link_title(i, b, quantity));
        let (r, p) = match b.parent {
            Some(parent) => poses[parent].expect("the parent's pose comes first"),
            None => root,
        };
        let moved = g.mat_vec(&r, frames.origin[i]);
        let origin = g.vadd(p, moved);
        poses[i] = Some((frames.rotation[i].after(g, &r), origin));
    }
    poses
}

/// The tool's world pose: rotation and origin.
fn tool_pose(g: &mut Graph, s: &Structure, poses: &[Option<(M3, V3)>]) -> (M3, V3) {
    let (r, p) = poses[s.tool_parent].expect("the tool's link is posed");
    g.section("tool: world pose");
    let tool_rotation = g.matrix(&s.tool.fixed_view::<3, 3>(0, 0).into_owned());
    let tool_origin = g.vector(&s.tool.fixed_view::<3, 1>(0, 3).into_owned());
    let moved = g.mat_vec(&r, tool_origin);
    (g.mat_mul(&r, &tool_rotation), g.vadd(p, moved))
}

/// The tool's world pose, 4 × 4 row-major.
pub(crate) fn forward_kinematics(g: &mut Graph, s: &Structure, q: &[Id]) -> Vec<Id> {
    let frames = joint_frames(g, s, q);
    let poses = world_poses(g, s, &frames, s.tool_parent);
    let (r, p) = tool_pose(g, s, &poses);
    let (zero, one) = (g.zero(), g.constant(1.0));
    let mut out = Vec::with_capacity(16);
    for row in 0..3 {
        out.extend_from_slice(&r[row]);
        out.push(p[row]);
    }
    out.extend_from_slice(&[zero, zero, zero, one]);
    out
}

/// The tool's geometric Jacobian, world-aligned, 6 × dof row-major: rows
/// 0–2 the linear velocity of its origin, 3–5 its angular velocity.
pub(crate) fn jacobian(g: &mut Graph, s: &Structure, q: &[Id]) -> Vec<Id> {
    let frames = joint_frames(g, s, q);
    let poses = world_poses(g, s, &frames, s.tool_parent);
    let (_, point) = tool_pose(g, s, &poses);
    let n = s.dof();
    let mut out = vec![g.zero(); 6 * n];
    for j in s.path_to(s.tool_parent) {
        let b = &s.bodies[j];
        g.section(link_title(j, b, "Jacobian column"));
        let (r, origin) = poses[j].expect("posed on the path");
        let z = [r[0][2], r[1][2], r[2][2]];
        let (linear, angular) = match b.kind {
            JointType::Revolute => {
                let arm = g.vsub(point, origin);
                (g.cross(z, arm), z)
            }
            JointType::Prismatic => (z, g.zeros()),
        };
        for k in 0..3 {
            out[k * n + j] = linear[k];
            out[(k + 3) * n + j] = angular[k];
        }
    }
    out
}

/// Forward dynamics: M q̈ = τ − RNEA(q, q̇, 0), M factored as L D Lᵀ
/// (unit lower-triangular L, no square roots), unrolled. Returns q̈ and
/// the pivots of D, all positive when M is positive definite.
pub(crate) fn forward_dynamics(g: &mut Graph, s: &Structure, q: &[Id], qd: &[Id], tau: &[Id]) -> (Vec<Id>, Vec<Id>) {
    let n = s.dof();
    let zeros = vec![g.zero(); n];
    let bias = rnea(g, s, q, qd, &zeros);
    let m = mass_matrix(g, s, q);
    g.section("L D L^T factors of the mass matrix");
    let mut l = vec![g.zero(); n * n];
    let mut d = vec![g.zero(); n];
    let mut inverse = vec![g.zero(); n];
    for j in 0..n {
        let mut pivot = m[j * n + j];
        for k in 0..j {
            let ljk_dk = g.mul(l[j * n + k], d[k]);
            let term = g.mul(ljk_dk, l[j * n + k]);
            pivot = g.sub(pivot, term);
        }
        d[j] = pivot;
        let one = g.constant(1.0);
        inverse[j] = g.div(one, pivot);
        for i in j + 1..n {
            let mut sum = m[i * n + j];
            for k in 0..j {
                let ljk_dk = g.mul(l[j * n + k], d[k]);
                let term = g.mul(l[i * n + k], ljk_dk);
                sum = g.sub(sum, term);
            }
            l[i * n + j] = g.mul(sum, inverse[j]);
        }
    }
    g.section("accelerations qdd");
    let mut y: Vec<Id> = (0..n).map(|i| g.sub(tau[i], bias[i])).collect();
    for i in 0..n {
        for k in 0..i {
            let term = g.mul(l[i * n + k], y[k]);
            y[i] = g.sub(y[i], term);
        }
    }
    for i in 0..n {
        y[i] = g.mul(y[i], inverse[i]);
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            let term = g.mul(l[k * n + i], y[k]);
            y[i] = g.sub(y[i], term);
        }
    }
    (y, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two links whose joint frames turn by 1.5708 rad about x, as a
    /// robot's URDF gives them (not π/2: no entry of the rotation folds).
    fn twisted() -> Structure {
        let link = |i: usize| {
            format!(
                "<link name=\"l{i}\"><inertial><origin xyz=\"0.02 -0.1 0.03\"/><mass value=\"1.5\"/>\
                 <inertia ixx=\"0.01\" ixy=\"-2e-4\" ixz=\"3e-4\" iyy=\"0.012\" iyz=\"-1e-3\" izz=\"0.008\"/></inertial></link>"
            )
        };
        let joint = |i: usize| {
            format!(
                "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{}\"/>\
                 <origin rpy=\"1.5708 0 0\" xyz=\"0.05 -0.3 0\"/><axis xyz=\"0 0 1\"/>\
                 <limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"5\"/></joint>",
                i + 1
            )
        };
        let urdf = format!(
            "<robot name=\"twisted\"><link name=\"l0\"/>{}{}{}{}</robot>",
            link(1),
            joint(0),
            link(2),
            joint(1)
        );
        let loaded = scara_io::load_str(&urdf, scara_io::SourceFormat::Urdf, None).expect("a robot");
        Structure::of(&loaded, false)
    }

    /// The operations [`mass_matrix`] leaves, with the turns it chooses.
    fn chosen_operations(s: &Structure) -> usize {
        let mut g = Graph::new();
        let q = inputs(&mut g, Input::Position, s.dof());
        let out = mass_matrix(&mut g, s, &q);
        g.counts(&g.live(out)).total()
    }

    /// Each turn about one axis, the joint's and the frame's, costs less in
    /// its plane than as products of matrices, and the mass matrix takes it.
    #[test]
    fn a_turn_about_one_axis_is_turned_in_its_plane() {
        let s = twisted();
        assert_eq!(plane_turn(&s.bodies[1].rotation).map(|(axis, ..)| axis), Some(0));
        let operations =
            |joint_in_plane, fixed_in_plane| operations_turned(&s, Turns { joint_in_plane, fixed_in_plane });
        let products = operations(false, false);
        assert!(operations(true, false) < products);
        assert!(operations(false, true) < products);
        assert!(chosen_operations(&s) < products);
    }
}

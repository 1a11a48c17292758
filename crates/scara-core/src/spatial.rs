//! Spatial (6-D) vectors and inertias in one fixed frame, frame 0's axes
//! about a fixed reference point, the first joint frame's origin at q = 0
//! (Featherstone, *Rigid Body Dynamics Algorithms*, ch. 2): the
//! quantities the articulated-body algorithm and the derivatives of inverse
//! dynamics are written in. In one fixed frame a joint's motion changes no
//! other body's coordinates, so composite and articulated bodies add up
//! without transforms.
//!
//! | symbol | meaning, frame 0 coordinates, about the reference point     |
//! |--------|-------------------------------------------------------------|
//! | Sᵢ     | joint i's motion subspace: (z, o × z) revolute, (0, z) prismatic |
//! | vᵢ, aᵢ | spatial velocity and acceleration of link i (a₀ = (0, −g))  |
//! | ψᵢ     | Ṡᵢ = v_λ(i) × Sᵢ, the axis' rate                            |
//! | Iᵢ     | spatial inertia of link i                                   |
//! | hᵢ, fᵢ | momentum Iᵢvᵢ and the net force Iᵢaᵢ + vᵢ ×* hᵢ              |
//! | Bᵢ     | İᵢ = vᵢ ×* Iᵢ − Iᵢ vᵢ×, the inertia's rate                   |
//!
//! Motion vectors are (ω, v), force vectors (n, f), and m·f = ω·n + v·f.

use core::ops::{Add, AddAssign, Mul, Neg, Sub};

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// A spatial motion vector (ω, v): v the velocity of the point at the reference point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Motion {
    pub w: Vector3<f64>,
    pub v: Vector3<f64>,
}

/// A spatial force vector (n, f): n the moment about the reference point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Force {
    pub n: Vector3<f64>,
    pub f: Vector3<f64>,
}

impl Motion {
    pub const ZERO: Motion = Motion { w: Vector3::new(0.0, 0.0, 0.0), v: Vector3::new(0.0, 0.0, 0.0) };

    /// m × x, the motion cross product.
    #[inline]
    pub fn cross(&self, x: &Motion) -> Motion {
        Motion { w: self.w.cross(&x.w), v: self.w.cross(&x.v) + self.v.cross(&x.w) }
    }

    /// m ×* f, the force cross product.
    #[inline]
    pub fn cross_force(&self, x: &Force) -> Force {
        Force { n: self.w.cross(&x.n) + self.v.cross(&x.f), f: self.w.cross(&x.f) }
    }

    /// The same motion about a point `r` further on: (ω, v + ω × r).
    #[inline]
    pub fn shifted(&self, r: &Vector3<f64>) -> Motion {
        Motion { w: self.w, v: self.v + self.w.cross(r) }
    }

    /// m·f, the power of f on m.
    #[inline]
    pub fn dot(&self, x: &Force) -> f64 {
        self.w.dot(&x.n) + self.v.dot(&x.f)
    }

    #[inline]
    pub fn to_vector(self) -> Vector6<f64> {
        Vector6::new(self.w.x, self.w.y, self.w.z, self.v.x, self.v.y, self.v.z)
    }
}

impl Force {
    #[inline]
    pub fn to_vector(self) -> Vector6<f64> {
        Vector6::new(self.n.x, self.n.y, self.n.z, self.f.x, self.f.y, self.f.z)
    }
}

macro_rules! linear {
    ($t:ident, $a:ident, $b:ident) => {
        impl Add for $t {
            type Output = $t;
            #[inline]
            fn add(self, x: $t) -> $t {
                $t { $a: self.$a + x.$a, $b: self.$b + x.$b }
            }
        }
        impl Sub for $t {
            type Output = $t;
            #[inline]
            fn sub(self, x: $t) -> $t {
                $t { $a: self.$a - x.$a, $b: self.$b - x.$b }
            }
        }
        impl AddAssign for $t {
            #[inline]
            fn add_assign(&mut self, x: $t) {
                self.$a += x.$a;
                self.$b += x.$b;
            }
        }
        impl Neg for $t {
            type Output = $t;
            #[inline]
            fn neg(self) -> $t {
                $t { $a: -self.$a, $b: -self.$b }
            }
        }
        impl Mul<f64> for $t {
            type Output = $t;
            #[inline]
            fn mul(self, s: f64) -> $t {
                $t { $a: self.$a * s, $b: self.$b * s }
            }
        }
    };
}
linear!(Motion, w, v);
linear!(Force, n, f);

/// Force `f` = (n, f) about a point `r` further on, taken about the nearer
/// point: (n + r × f, f).
#[inline]
pub fn force_back(f: &Vector6<f64>, r: &Vector3<f64>) -> Vector6<f64> {
    let (n, force) = (f.fixed_rows::<3>(0) + r.cross(&f.fixed_rows::<3>(3)), f.fixed_rows::<3>(3));
    Vector6::new(n.x, n.y, n.z, force.x, force.y, force.z)
}

/// Adds to `total` a 6 × 6 inertia `i` (articulated or not) about a point
/// `r` further on, taken about the nearer point: Xᵀ I X with X = [[1, 0],
/// [−r×, 1]] the motion transform between them. For I = [[A, B], [Bᵀ, C]]
/// (A and C symmetric) that is [[A + (r× Bᵀ)ᵀ + r× Uᵀ, U], [Uᵀ, C]] with U
/// = B + r× C, each product by r× three cross products.
#[inline]
pub fn add_inertia_back(total: &mut Matrix6<f64>, i: &Matrix6<f64>, r: &Vector3<f64>) {
    let crossed =
        |m: Matrix3<f64>| Matrix3::from_columns(&[r.cross(&m.column(0)), r.cross(&m.column(1)), r.cross(&m.column(2))]);
    let (a, b, c) = (i.fixed_view::<3, 3>(0, 0), i.fixed_view::<3, 3>(0, 3), i.fixed_view::<3, 3>(3, 3));
    let u = b + crossed(c.into_owned());
    let rotational = a + crossed(b.transpose()).transpose() + crossed(u.transpose());
    for ((row, column), m) in [((0, 0), rotational), ((0, 3), u), ((3, 0), u.transpose()), ((3, 3), c.into_owned())] {
        let mut block = total.fixed_view_mut::<3, 3>(row, column);
        block += m;
    }
}

/// A (composite) body's spatial inertia about the reference point: mass m,
/// first moment h = m·c (c the centre of mass from that point) and rotational inertia A about it.
/// I (ω, v) = (A ω + h × v, m v − h × ω).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Inertia {
    pub mass: f64,
    pub first_moment: Vector3<f64>,
    pub about_origin: Matrix3<f64>,
}

impl Inertia {
    #[inline]
    pub fn apply(&self, x: &Motion) -> Force {
        let h = &self.first_moment;
        Force { n: self.about_origin * x.w + h.cross(&x.v), f: x.v * self.mass - h.cross(&x.w) }
    }

    /// The 6 × 6 matrix, for the articulated-body algorithm.
    #[inline]
    pub fn to_matrix(self) -> Matrix6<f64> {
        let c = self.first_moment.cross_matrix();
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.about_origin);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&c);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&c.transpose());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&Matrix3::from_diagonal_element(self.mass));
        m
    }

    /// B = v ×* I − I v×, the rate of this inertia as the body moves at v
    /// = (ω, u): [[ω×A − Aω× − (u×h× + h×u×), W×], [−W×, 0]] with
    /// W = m u + ω × h (m times the velocity of the centre of mass). As A is
    /// symmetric, Aω× = −(ω×A)ᵀ, and u×h× = h uᵀ − (u·h) 1, so the
    /// rotational block is X + Xᵀ + 2 (u·h) 1 with X = ω×A − h uᵀ.
    #[inline]
    pub fn rate(&self, v: &Motion) -> InertiaRate {
        let (a, h) = (&self.about_origin, &self.first_moment);
        let x = Matrix3::from_columns(&[v.w.cross(&a.column(0)), v.w.cross(&a.column(1)), v.w.cross(&a.column(2))])
            - h * v.v.transpose();
        InertiaRate {
            rotational: x + x.transpose() + Matrix3::from_diagonal_element(2.0 * v.v.dot(h)),
            momentum: v.v * self.mass + v.w.cross(h),
        }
    }
}

impl AddAssign for Inertia {
    #[inline]
    fn add_assign(&mut self, x: Inertia) {
        self.mass += x.mass;
        self.first_moment += x.first_moment;
        self.about_origin += x.about_origin;
    }
}

/// A symmetric inertia rate B = [[rotational, W×], [−W×, 0]], W = `momentum`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct InertiaRate {
    pub rotational: Matrix3<f64>,
    pub momentum: Vector3<f64>,
}

impl InertiaRate {
    #[inline]
    pub fn apply(&self, x: &Motion) -> Force {
        let w = &self.momentum;
        Force { n: self.rotational * x.w + w.cross(&x.v), f: -w.cross(&x.w) }
    }
}

impl AddAssign for InertiaRate {
    #[inline]
    fn add_assign(&mut self, x: InertiaRate) {
        self.rotational += x.rotational;
        self.momentum += x.momentum;
    }
}

/// The spatial quantities of every link, frame 0 coordinates, for the
/// articulated-body algorithm and the derivatives of inverse dynamics.
#[derive(Clone, Debug)]
pub(crate) struct SpatialQuantities<const N: usize> {
    /// Sᵢ, vᵢ, aᵢ, ψᵢ.
    pub s: [Motion; N],
    pub v: [Motion; N],
    pub a: [Motion; N],
    pub psi: [Motion; N],
    /// ∂aₖ/∂qⱼ's part common to every link k that joint j carries:
    /// a_λ(j) × Sⱼ + v_λ(j) × ψⱼ (derivatives); the bias acceleration ψᵢq̇ᵢ (ABA).
    pub c: [Motion; N],
    /// Iᵢ, and the composite inertia Iᶜᵢ of link i and all it carries.
    pub inertia: [Inertia; N],
    pub composite: [Inertia; N],
    /// Pᵢ = Iᶜᵢ Sᵢ, kept from the composites for the derivatives' entries.
    pub composite_axis: [Force; N],
    /// Bᵢ, then the composite Bᶜᵢ.
    pub rate: [InertiaRate; N],
    /// hᵢ, and the composite momentum Hᶜᵢ.
    pub momentum: [Force; N],
    pub composite_momentum: [Force; N],
    /// fᵢ, then the composite force Fᵢ (the force on link i from its parent).
    pub force: [Force; N],
    /// Articulated-body inertia Iᴬᵢ and bias force pᴬᵢ.
    pub articulated: [Matrix6<f64>; N],
    pub bias: [Vector6<f64>; N],
    /// Uᵢ = Iᴬᵢ Sᵢ, Dᵢ = Sᵢᵀ Uᵢ + armature, uᵢ = τᵢ − Sᵢᵀ pᴬᵢ.
    pub u_vec: [Vector6<f64>; N],
    pub d: [f64; N],
    pub u: [f64; N],
}

impl<const N: usize> SpatialQuantities<N> {
    pub fn new() -> Self {
        SpatialQuantities {
            s: [Motion::ZERO; N],
            v: [Motion::ZERO; N],
            a: [Motion::ZERO; N],
            psi: [Motion::ZERO; N],
            c: [Motion::ZERO; N],
            inertia: [Inertia::default(); N],
            composite: [Inertia::default(); N],
            composite_axis: [Force::default(); N],
            rate: [InertiaRate::default(); N],
            momentum: [Force::default(); N],
            composite_momentum: [Force::default(); N],
            force: [Force::default(); N],
            articulated: [Matrix6::zeros(); N],
            bias: [Vector6::zeros(); N],
            u_vec: [Vector6::zeros(); N],
            d: [0.0; N],
            u: [0.0; N],
        }
    }
}

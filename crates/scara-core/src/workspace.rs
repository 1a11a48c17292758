//! Per-call scratch, kept apart from the immutable [`Robot`](crate::Robot).

use nalgebra::{Matrix3, Matrix4, SimdRealField, Vector3};

/// A scalar type the Newton-Euler passes run on: `f64`, or SIMD lanes of
/// several states' `f64`s.
pub(crate) trait Lanes: SimdRealField<Element = f64> + Copy {}

impl<T: SimdRealField<Element = f64> + Copy> Lanes for T {}

/// Scratch for the algorithms of a robot of at most `N` joints.
///
/// Make one per thread and reuse it: the calls that take a workspace
/// allocate nothing. Its contents between calls are unspecified.
#[derive(Clone, Debug)]
pub struct Workspace<const N: usize> {
    /// The joint frames at q and the Newton-Euler quantities of every link.
    pub(crate) links: LinkQuantities<N, f64>,
    /// ⁰Tᵢ: pose of joint frame i in frame 0.
    pub(crate) t: [Matrix4<f64>; N],
    /// Δᵢ = ⁰Tᵢ Qᵢ ⁰Tᵢ⁻¹, so that Uᵢⱼ = Δⱼ ⁰Tᵢ.
    pub(crate) delta: [Matrix4<f64>; N],
    /// Composite rigid body of link i and all it carries: mass, first moment
    /// m·c and inertia about joint frame i's origin, in frame i.
    pub(crate) composite: [Composite; N],
    /// The mass matrix, factored in place by forward dynamics.
    pub(crate) mass: [[f64; N]; N],
    /// Spatial quantities in frame 0: the articulated-body algorithm, the
    /// derivatives of the dynamics and J̇.
    pub(crate) spatial: crate::spatial::SpatialQuantities<N>,
    /// The joint frames in frame 0, for the regressor.
    pub(crate) regressor: JointAxes<N>,
}

/// Each joint frame's rotation, z axis and origin in frame 0.
#[derive(Clone, Debug)]
pub(crate) struct JointAxes<const N: usize> {
    pub rotation: [Matrix3<f64>; N],
    pub axis: [Vector3<f64>; N],
    pub origin: [Vector3<f64>; N],
}

/// The joint transforms at q and the Newton-Euler quantities (velocities,
/// accelerations, forces) of every link, of
/// scalar type `T`: `f64`, or SIMD lanes holding several states at once.
#[derive(Clone, Debug)]
pub(crate) struct LinkQuantities<const N: usize, T: Lanes> {
    /// ⁱ⁻¹Rᵢ: rotation of joint frame i in its parent's joint frame, at q
    /// (formed for the frame-0 algorithms; the Newton-Euler passes apply
    /// R₀ and Rz(qᵢ) in turn instead).
    pub r: [Matrix3<T>; N],
    /// (cos qᵢ, sin qᵢ) of a revolute joint, (1, 0) of a prismatic one:
    /// ⁱ⁻¹Rᵢ = R₀ Rz(qᵢ), R₀ the joint's fixed rotation.
    pub cos_sin: [(T, T); N],
    /// ⁱ⁻¹Pᵢ: origin of joint frame i in its parent's joint frame, at q.
    pub p: [Vector3<T>; N],
    /// ω: angular velocity of link i, in joint frame i.
    pub omega: [Vector3<T>; N],
    /// ω̇: angular acceleration of link i, in joint frame i.
    pub omega_dot: [Vector3<T>; N],
    /// v̇: linear acceleration of joint frame i's origin (gravity included), in frame i.
    pub v_dot: [Vector3<T>; N],
    /// f: force on link i from its parent, in frame i.
    pub f: [Vector3<T>; N],
    /// n: moment on link i from its parent, about frame i's origin, in frame i.
    pub n: [Vector3<T>; N],
}

impl<const N: usize, T: Lanes> LinkQuantities<N, T> {
    pub fn new() -> Self {
        LinkQuantities {
            r: [Matrix3::zeros(); N],
            cos_sin: [(T::one(), T::zero()); N],
            p: [Vector3::zeros(); N],
            omega: [Vector3::zeros(); N],
            omega_dot: [Vector3::zeros(); N],
            v_dot: [Vector3::zeros(); N],
            f: [Vector3::zeros(); N],
            n: [Vector3::zeros(); N],
        }
    }
}

/// A rigid body's mass properties about a frame's origin.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Composite {
    pub mass: f64,
    pub first_moment: Vector3<f64>,
    pub inertia: Matrix3<f64>,
}

impl<const N: usize> Workspace<N> {
    /// A fresh workspace.
    pub fn new() -> Self {
        Workspace {
            links: LinkQuantities::new(),
            t: [Matrix4::zeros(); N],
            delta: [Matrix4::zeros(); N],
            composite: [Composite::default(); N],
            mass: [[0.0; N]; N],
            spatial: crate::spatial::SpatialQuantities::new(),
            regressor: JointAxes {
                rotation: [Matrix3::zeros(); N],
                axis: [Vector3::zeros(); N],
                origin: [Vector3::zeros(); N],
            },
        }
    }
}

impl<const N: usize> Default for Workspace<N> {
    fn default() -> Self {
        Self::new()
    }
}

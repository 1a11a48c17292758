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
    /// Every joint frame's pose in frame 0, from the one outward pass all
    /// frame-0 algorithms share.
    pub(crate) poses: JointPoses<N>,
    /// ⁰Tᵢ: the same poses as 4×4 transforms, Euler-Lagrange's form of them.
    pub(crate) t: [Matrix4<f64>; N],
    /// Δᵢ = ⁰Tᵢ Qᵢ ⁰Tᵢ⁻¹, so that Uᵢⱼ = Δⱼ ⁰Tᵢ.
    pub(crate) delta: [Matrix4<f64>; N],
    /// Composite rigid body of link i and all it carries: mass, first moment
    /// m·c and inertia about joint frame i's origin, in frame i.
    pub(crate) composite: [Composite; N],
    /// The mass matrix, factored in place by forward dynamics.
    pub(crate) mass: [[f64; N]; N],
    /// q̈ where the caller does not ask for it back: the acceleration
    /// forward dynamics' derivatives are taken at.
    pub(crate) qdd: [f64; N],
    /// Two columns of dof × dof matrices, kept aside while the matrices
    /// are overwritten.
    pub(crate) columns: [[f64; N]; 2],
    /// Spatial quantities in frame 0: the articulated-body algorithm, the
    /// derivatives of the dynamics and J̇.
    pub(crate) spatial: crate::spatial::SpatialQuantities<N>,
}

/// Each joint frame's pose in frame 0 at q (⁰Tᵢ as a 4×4:
/// [`joint_transform`](crate::kinematics::joint_transform)), filled by
/// [`update_world_poses`](crate::kinematics::update_world_poses): kinematics,
/// the Jacobians, the spatial algorithms, the regressor and Euler-Lagrange
/// all read this one layout.
#[derive(Clone, Debug)]
pub(crate) struct JointPoses<const N: usize> {
    /// ⁰Rᵢ: rotation of joint frame i in frame 0.
    pub rotation: [Matrix3<f64>; N],
    /// ⁰oᵢ: origin of joint frame i, from `reference`.
    pub origin: [Vector3<f64>; N],
    /// The point of frame 0 the origins are measured from: the first joint
    /// frame's origin at q = 0. Moments and inertias about a point far from
    /// the links (a robot mounted metres from frame 0's origin) would carry
    /// terms in the square of that distance and lose as many digits.
    pub reference: Vector3<f64>,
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
            poses: JointPoses {
                rotation: [Matrix3::zeros(); N],
                origin: [Vector3::zeros(); N],
                reference: Vector3::zeros(),
            },
            t: [Matrix4::zeros(); N],
            delta: [Matrix4::zeros(); N],
            composite: [Composite::default(); N],
            mass: [[0.0; N]; N],
            qdd: [0.0; N],
            columns: [[0.0; N]; 2],
            spatial: crate::spatial::SpatialQuantities::new(),
        }
    }
}

impl<const N: usize> Default for Workspace<N> {
    fn default() -> Self {
        Self::new()
    }
}

//! The robot model: joints, links and their validation.
//!
//! Every joint is stored the same way, whatever front door built it (standard
//! DH, modified DH, URDF): a constant [`Joint::placement`] from the parent's
//! link frame to the joint frame, the joint's motion about (revolute) or along
//! (prismatic) that frame's z axis, then a constant [`Joint::link_frame`] from
//! the moved joint frame to the frame the user describes the link in. The
//! algorithms only see the internal [`Body`] form derived from it when the
//! robot is built.

use nalgebra::{Isometry3, Matrix3, Matrix4, Translation3, UnitQuaternion, Vector3};

use crate::error::{Error, PayloadFault, Quantity, Result};
use crate::workspace::Lanes;

/// Standard gravity, m/s², along the world's −z axis by default.
pub const STANDARD_GRAVITY: f64 = 9.81;

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum JointType {
    /// Rotation about the joint frame's z axis; q in rad, τ in N·m.
    #[default]
    Revolute,
    /// Translation along the joint frame's z axis; q in m, τ in N.
    Prismatic,
}

/// An axis of a frame, for shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// A rigid link's mass properties, in the link's own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, link-frame axes, kg·m².
    pub inertia: Matrix3<f64>,
}

impl Default for Link {
    fn default() -> Self {
        Link::point_mass(0.0, Vector3::zeros())
    }
}

impl Link {
    /// A link with the given mass, centre of mass and inertia about it.
    pub fn new(mass: f64, com: Vector3<f64>, inertia: Matrix3<f64>) -> Self {
        Link { mass, com, inertia }
    }

    /// A link from the six inertia components `[ixx, iyy, izz, ixy, ixz, iyz]`
    /// about the centre of mass (the URDF and Robotics Toolbox order).
    pub fn from_components(mass: f64, com: Vector3<f64>, i: [f64; 6]) -> Self {
        let [ixx, iyy, izz, ixy, ixz, iyz] = i;
        let inertia = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
        Link { mass, com, inertia }
    }

    /// A point mass at `com`.
    pub fn point_mass(mass: f64, com: Vector3<f64>) -> Self {
        Link::new(mass, com, Matrix3::zeros())
    }

    /// A thin rod of `length` along `axis`, centred on `com`: m·L²/12 across
    /// the rod, 0 along it (the seed's links).
    pub fn rod(mass: f64, length: f64, axis: Axis, com: Vector3<f64>) -> Self {
        let across = mass * length * length / 12.0;
        let mut moments = Vector3::repeat(across);
        moments[axis.index()] = 0.0;
        Link::new(mass, com, Matrix3::from_diagonal(&moments))
    }

    /// A solid cylinder of `radius` and `length` along `axis`, centred on `com`.
    pub fn cylinder(mass: f64, radius: f64, length: f64, axis: Axis, com: Vector3<f64>) -> Self {
        let across = mass * (3.0 * radius * radius + length * length) / 12.0;
        let mut moments = Vector3::repeat(across);
        moments[axis.index()] = mass * radius * radius / 2.0;
        Link::new(mass, com, Matrix3::from_diagonal(&moments))
    }

    /// A solid box with edge lengths `size` along x, y, z, centred on `com`.
    pub fn cuboid(mass: f64, size: Vector3<f64>, com: Vector3<f64>) -> Self {
        let s = size.component_mul(&size);
        let moments = Vector3::new(s.y + s.z, s.x + s.z, s.x + s.y) * (mass / 12.0);
        Link::new(mass, com, Matrix3::from_diagonal(&moments))
    }

    /// A solid sphere of `radius` centred on `com`.
    pub fn sphere(mass: f64, radius: f64, com: Vector3<f64>) -> Self {
        let moment = 2.0 * mass * radius * radius / 5.0;
        Link::new(mass, com, Matrix3::from_diagonal_element(moment))
    }

    /// The same body described in another frame: `pose` maps this link's
    /// frame into the new one.
    ///
    /// R·I·Rᵀ is symmetric only to rounding in floating point; the lower
    /// triangle is mirrored from the upper one, so that the tensor stays
    /// one a file's six components state exactly.
    pub fn transformed(&self, pose: &Isometry3<f64>) -> Self {
        let r = pose.rotation.to_rotation_matrix().into_inner();
        let mut inertia = r * self.inertia * r.transpose();
        for (row, column) in [(1, 0), (2, 0), (2, 1)] {
            inertia[(row, column)] = inertia[(column, row)];
        }
        Link { mass: self.mass, com: pose.transform_point(&self.com.into()).coords, inertia }
    }

    /// The rigid union of two links given in the same frame (parallel-axis
    /// theorem). Used to merge links welded by a fixed joint.
    pub fn combined(&self, other: &Link) -> Self {
        let mass = self.mass + other.mass;
        if mass == 0.0 {
            // Massless frames may still carry inertia (a rotor's), which adds.
            return Link::new(0.0, self.com, self.inertia + other.inertia);
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shifted = |l: &Link| l.inertia + shift(l.mass, &(l.com - com));
        Link::new(mass, com, shifted(self) + shifted(other))
    }

    /// The pseudo-inertia J = ∫ r̄ r̄ᵀ dm about the link frame's origin, with
    /// r̄ = (x, y, z, 1): the 4×4 form Uicker's Euler-Lagrange method uses.
    pub fn pseudo_inertia(&self) -> Matrix4<f64> {
        let m = self.mass;
        let c = self.com;
        let second_moment = Matrix3::identity() * (self.inertia.trace() / 2.0) - self.inertia + c * c.transpose() * m;
        let mut j = Matrix4::zeros();
        j.fixed_view_mut::<3, 3>(0, 0).copy_from(&second_moment);
        j.fixed_view_mut::<3, 1>(0, 3).copy_from(&(c * m));
        j.fixed_view_mut::<1, 3>(3, 0).copy_from(&(c * m).transpose());
        j[(3, 3)] = m;
        j
    }
}

/// The parallel-axis term: the inertia of a point mass `m` at `d`, about the origin.
pub(crate) fn shift(m: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    parallel(d, d) * m
}

/// (a·b) 1 − ½(a bᵀ + b aᵀ), the symmetric part of −[a]×[b]×: the
/// parallel-axis term of a point mass (a = b = its offset) and the cross
/// terms of moving a composite body (a its offset, b its first moment).
///
/// Each diagonal entry is the sum over the two other axes (Ixx from y and
/// z), never |a|² less the own axis's share: an offset of 10⁸ m along z
/// would otherwise round the 1 m of x out of Izz, and every mass matrix
/// built on it with it.
pub(crate) fn parallel(a: &Vector3<f64>, b: &Vector3<f64>) -> Matrix3<f64> {
    let (xx, yy, zz) = (a.x * b.x, a.y * b.y, a.z * b.z);
    let xy = -0.5 * (a.x * b.y + a.y * b.x);
    let xz = -0.5 * (a.x * b.z + a.z * b.x);
    let yz = -0.5 * (a.y * b.z + a.z * b.y);
    Matrix3::new(yy + zz, xy, xz, xy, xx + zz, yz, xz, yz, xx + yy)
}

/// A joint's friction on the joint side: viscous b·q̇ plus a Coulomb torque
/// that may differ with the direction of motion.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct JointFriction {
    /// Viscous coefficient b, N·m·s/rad (revolute) or N·s/m (prismatic).
    pub viscous: f64,
    /// Coulomb friction, N·m or N, signed as it adds to τ: `[at q̇ > 0, at
    /// q̇ < 0]`, so `coulomb[0] ≥ 0 ≥ coulomb[1]` (the Robotics Toolbox's
    /// `Tc` convention). Zero at rest.
    pub coulomb: [f64; 2],
}

impl JointFriction {
    /// Viscous `b` and the same Coulomb magnitude `f_c` both ways: b·q̇ + f_c·sign(q̇).
    pub const fn symmetric(viscous: f64, coulomb: f64) -> Self {
        JointFriction { viscous, coulomb: [coulomb, -coulomb] }
    }
}

/// A motor and gearbox driving a joint, as the Robotics Toolbox models them:
/// the motor turns G times as fast as the joint, so its inertia and viscous
/// friction reach the joint multiplied by G², its Coulomb friction by |G|.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// Gear ratio G, motor speed over joint speed (sign allowed; 1 without a gearbox).
    pub gear_ratio: f64,
    /// Motor rotor inertia Jm, kg·m², motor side.
    pub motor_inertia: f64,
    /// Motor viscous friction B, N·m·s/rad, motor side.
    pub motor_viscous: f64,
    /// Motor Coulomb friction Tc, N·m, motor side, signed as
    /// [`JointFriction::coulomb`]: `[at q̇ > 0, at q̇ < 0]`.
    pub motor_coulomb: [f64; 2],
}

impl Default for Drive {
    fn default() -> Self {
        Drive { gear_ratio: 1.0, motor_inertia: 0.0, motor_viscous: 0.0, motor_coulomb: [0.0, 0.0] }
    }
}

impl Drive {
    /// The motor's inertia seen at the joint, G²·Jm.
    pub fn reflected_inertia(&self) -> f64 {
        reflect(self.gear_ratio * self.gear_ratio, self.motor_inertia)
    }

    /// The drive's friction seen at the joint: G²·B and |G|·Tc.
    pub fn reflected_friction(&self) -> JointFriction {
        let g = self.gear_ratio.abs();
        JointFriction {
            viscous: reflect(g * g, self.motor_viscous),
            coulomb: self.motor_coulomb.map(|c| reflect(g, c)),
        }
    }
}

/// A motor-side `value` seen at the joint through `factor` (G² or |G|):
/// no motor parameter is none at the joint, however large G is.
fn reflect(factor: f64, value: f64) -> f64 {
    if value == 0.0 {
        0.0
    } else {
        factor * value
    }
}

/// A joint's limits; `None` where there is none.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Limits {
    /// Lower and upper position, rad or m.
    pub position: Option<[f64; 2]>,
    /// Largest speed, rad/s or m/s.
    pub velocity: Option<f64>,
    /// Largest effort, N·m or N.
    pub effort: Option<f64>,
}

impl Limits {
    /// The middle of the position limits, 0 without them or where a side
    /// is unlimited: where inverse kinematics starts when no seed is given,
    /// as TRAC-IK's protocol seeds it.
    ///
    /// ```
    /// use scara_core::Limits;
    /// assert_eq!(Limits { position: Some([-1.0, 3.0]), ..Limits::default() }.middle(), 1.0);
    /// assert_eq!(Limits { position: Some([f64::NEG_INFINITY, 1.0]), ..Limits::default() }.middle(), 0.0);
    /// assert_eq!(Limits::default().middle(), 0.0);
    /// ```
    pub fn middle(&self) -> f64 {
        match self.position {
            Some([lower, upper]) if lower.is_finite() && upper.is_finite() => 0.5 * (lower + upper),
            _ => 0.0,
        }
    }
}

/// One joint and the link it moves, as the user describes them.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Joint {
    /// Revolute or prismatic.
    pub kind: JointType,
    /// Index of the parent joint, or `None` for the base.
    pub parent: Option<usize>,
    /// From the parent's link frame (or frame 0) to the joint frame at q = 0;
    /// the joint moves about or along this frame's z axis.
    pub placement: Isometry3<f64>,
    /// From the moved joint frame to the link frame the user describes the
    /// link in (DH frame i, or the URDF link frame).
    pub link_frame: Isometry3<f64>,
    /// The link's mass properties, in the link frame.
    pub link: Link,
    /// Joint-side friction.
    pub friction: JointFriction,
    /// Reflected rotor inertia (armature), kg·m² or kg, joint side: part of
    /// the rigid model, on the mass matrix's diagonal in every algorithm.
    pub armature: f64,
    /// The motor and gearbox, reflected to the joint beside `friction` and
    /// `armature`.
    pub drive: Drive,
    /// Position, velocity and effort limits.
    pub limits: Limits,
}

fn rot_x(angle: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), angle))
}

fn rot_z(angle: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), angle))
}

fn trans(x: f64, y: f64, z: f64) -> Isometry3<f64> {
    Isometry3::translation(x, y, z)
}

impl Joint {
    /// A joint with the given placement and no link frame offset.
    pub fn new(kind: JointType, placement: Isometry3<f64>) -> Self {
        Joint { kind, placement, ..Joint::default() }
    }

    /// A row of a standard (distal) DH table: A = Rz(θ + q)·Tz(d)·Tx(a)·Rx(α)
    /// for a revolute joint, Rz(θ)·Tz(d + q)·Tx(a)·Rx(α) for a prismatic one.
    /// θ and d are the offsets; the link is described in DH frame i.
    pub fn dh(kind: JointType, theta: f64, d: f64, a: f64, alpha: f64) -> Self {
        // Rz and Tz commute, so the motion can come after the constant Tz(d)·Rz(θ).
        Joint {
            kind,
            placement: trans(0.0, 0.0, d) * rot_z(theta),
            link_frame: trans(a, 0.0, 0.0) * rot_x(alpha),
            ..Joint::default()
        }
    }

    /// A row of a modified (proximal, Craig) DH table:
    /// A = Rx(α_{i−1})·Tx(a_{i−1})·Rz(θ)·Tz(d), with the motion added to θ
    /// (revolute) or d (prismatic). The link is described in frame i.
    pub fn mdh(kind: JointType, alpha_prev: f64, a_prev: f64, theta: f64, d: f64) -> Self {
        Joint {
            kind,
            placement: rot_x(alpha_prev) * trans(a_prev, 0.0, 0.0) * trans(0.0, 0.0, d) * rot_z(theta),
            ..Joint::default()
        }
    }

    /// With the link it moves.
    pub fn with_link(self, link: Link) -> Self {
        Joint { link, ..self }
    }

    /// With a parent joint (`None` for the base).
    pub fn with_parent(self, parent: Option<usize>) -> Self {
        Joint { parent, ..self }
    }

    /// With viscous and symmetric Coulomb friction, b·q̇ + f_c·sign(q̇).
    pub fn with_friction(self, viscous: f64, coulomb: f64) -> Self {
        Joint { friction: JointFriction::symmetric(viscous, coulomb), ..self }
    }

    /// With Coulomb friction `[at q̇ > 0, at q̇ < 0]`, signed as it adds to τ.
    pub fn with_coulomb(self, coulomb: [f64; 2]) -> Self {
        Joint { friction: JointFriction { coulomb, ..self.friction }, ..self }
    }

    /// With a motor and gearbox.
    pub fn with_drive(self, drive: Drive) -> Self {
        Joint { drive, ..self }
    }

    /// The armature the algorithms use: the joint's own plus the motor's G²·Jm.
    pub fn total_armature(&self) -> f64 {
        self.armature + self.drive.reflected_inertia()
    }

    /// The friction the algorithms use: the joint's own plus the drive's, reflected.
    pub fn total_friction(&self) -> JointFriction {
        let d = self.drive.reflected_friction();
        let f = self.friction;
        JointFriction {
            viscous: f.viscous + d.viscous,
            coulomb: [f.coulomb[0] + d.coulomb[0], f.coulomb[1] + d.coulomb[1]],
        }
    }

    /// With reflected rotor inertia.
    pub fn with_armature(self, armature: f64) -> Self {
        Joint { armature, ..self }
    }

    /// With limits.
    pub fn with_limits(self, limits: Limits) -> Self {
        Joint { limits, ..self }
    }
}

/// A joint's constant rotation R₀ (ⁱ⁻¹Rᵢ at q = 0) in the form cheapest to
/// apply. DH twists α of 0, ±90° and 180° about x (most arms) only swap
/// and negate components.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub(crate) enum FixedRotation {
    /// R₀ = 1.
    #[default]
    Identity,
    /// R₀ = Rx(90°).
    XQuarter,
    /// R₀ = Rx(−90°).
    XMinusQuarter,
    /// R₀ = Rx(180°).
    XHalf,
    /// Any other rotation.
    General(Matrix3<f64>),
}

impl FixedRotation {
    /// `r` in its cheapest form, to the rounding of a rotation built from angles.
    pub(crate) fn of(r: &Matrix3<f64>) -> Self {
        let near = |m: Matrix3<f64>| (r - m).amax() <= 8.0 * f64::EPSILON;
        let x = |y: f64, z: f64| Matrix3::new(1.0, 0.0, 0.0, 0.0, y, -z, 0.0, z, y);
        if near(Matrix3::identity()) {
            FixedRotation::Identity
        } else if near(x(0.0, 1.0)) {
            FixedRotation::XQuarter
        } else if near(x(0.0, -1.0)) {
            FixedRotation::XMinusQuarter
        } else if near(x(-1.0, 0.0)) {
            FixedRotation::XHalf
        } else {
            FixedRotation::General(*r)
        }
    }

    /// R₀ᵀ v.
    #[inline(always)]
    pub(crate) fn tr_mul<T: Lanes>(&self, v: &Vector3<T>) -> Vector3<T> {
        match self {
            FixedRotation::Identity => *v,
            FixedRotation::XQuarter => Vector3::new(v.x, v.z, -v.y),
            FixedRotation::XMinusQuarter => Vector3::new(v.x, -v.z, v.y),
            FixedRotation::XHalf => Vector3::new(v.x, -v.y, -v.z),
            FixedRotation::General(r) => r.map(T::splat).tr_mul(v),
        }
    }

    /// R₀ v.
    #[inline(always)]
    pub(crate) fn mul<T: Lanes>(&self, v: &Vector3<T>) -> Vector3<T> {
        match self {
            FixedRotation::Identity => *v,
            FixedRotation::XQuarter => Vector3::new(v.x, -v.z, v.y),
            FixedRotation::XMinusQuarter => Vector3::new(v.x, v.z, -v.y),
            FixedRotation::XHalf => Vector3::new(v.x, -v.y, -v.z),
            FixedRotation::General(r) => r.map(T::splat) * v,
        }
    }
}

/// A link's inertia about its centre of mass in the form the Newton-Euler
/// passes apply: most links' are diagonal in their joint frame, three
/// products instead of nine. The same bits as the full product (only
/// exact zeros are left out).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum InertiaForm {
    /// I = diag(Ixx, Iyy, Izz).
    Diagonal(Vector3<f64>),
    /// Any other.
    General(Matrix3<f64>),
}

impl Default for InertiaForm {
    fn default() -> Self {
        InertiaForm::Diagonal(Vector3::zeros())
    }
}

impl InertiaForm {
    /// `i` in its cheapest form: diagonal only if every product of inertia is exactly zero.
    pub(crate) fn of(i: &Matrix3<f64>) -> Self {
        let off_diagonal = [i.m12, i.m13, i.m21, i.m23, i.m31, i.m32];
        if off_diagonal.iter().all(|&v| v == 0.0) {
            InertiaForm::Diagonal(i.diagonal())
        } else {
            InertiaForm::General(*i)
        }
    }

    /// I v.
    #[inline(always)]
    pub(crate) fn mul<T: Lanes>(&self, v: &Vector3<T>) -> Vector3<T> {
        match self {
            InertiaForm::Diagonal(d) => Vector3::new(v.x * T::splat(d.x), v.y * T::splat(d.y), v.z * T::splat(d.z)),
            InertiaForm::General(i) => i.map(T::splat) * v,
        }
    }
}

/// A joint in the form the algorithms use: placements relative to the parent's
/// joint frame, the link's mass properties in the joint frame.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub(crate) struct Body {
    pub kind: JointType,
    pub parent: Option<usize>,
    /// Rotation of the joint frame at q = 0 in the parent joint frame.
    pub rotation: Matrix3<f64>,
    /// The same rotation, in the form the Newton-Euler passes apply.
    pub fixed_rotation: FixedRotation,
    /// Origin of the joint frame in the parent joint frame.
    pub translation: Vector3<f64>,
    pub mass: f64,
    /// Centre of mass in the joint frame.
    pub com: Vector3<f64>,
    /// Inertia about the centre of mass, joint-frame axes.
    pub inertia: Matrix3<f64>,
    /// The same inertia, in the form the Newton-Euler passes apply.
    pub inertia_form: InertiaForm,
    /// Pseudo-inertia about the joint frame's origin.
    pub pseudo_inertia: Matrix4<f64>,
    /// The link alone about the joint frame's origin, for the composite-rigid-body algorithm.
    pub about_origin: crate::workspace::Composite,
    /// Reflected rotor inertia Iₐ (kg·m² or kg), the joint's armature plus
    /// its motor's G²·Jm: part of the rigid model, it adds Iₐ q̈ to τ and Iₐ
    /// to the mass matrix's diagonal in every algorithm.
    pub armature: f64,
    /// The joint's friction plus its drive's, reflected to the joint.
    pub friction: JointFriction,
}

impl Body {
    /// Whether every number the algorithms use is finite.
    fn is_finite(&self) -> bool {
        let c = &self.about_origin;
        self.pseudo_inertia.iter().chain(c.inertia.iter()).chain(c.first_moment.iter()).all(|v| v.is_finite())
    }
}

/// An immutable, validated robot of at most `N` joints.
///
/// `N` is the capacity of the fixed-size storage, so a robot needs no heap:
/// `Robot<3>` for the SCARA on a microcontroller, a larger `N` where robots
/// are loaded from files. Build one with [`Robot::chain`] or [`Robot::tree`].
#[derive(Clone, Debug, PartialEq)]
pub struct Robot<const N: usize> {
    dof: usize,
    joints: [Joint; N],
    bodies: [Body; N],
    gravity: Vector3<f64>,
    base: Isometry3<f64>,
    tool: Isometry3<f64>,
    /// The joint whose link frame carries the tool frame.
    tool_parent: usize,
    /// The payload rigidly attached to the tool, in the tool frame.
    payload: Link,
    /// Gravity in frame 0, derived from `gravity` and `base`.
    gravity_base: Vector3<f64>,
    /// Whether no joint has friction, so that a call that includes it may skip it.
    frictionless: bool,
}

const TOLERANCE: f64 = 1e-9;
/// How far, relative to its largest entry, an inertia may miss positivity or the triangle inequality.
const INERTIA_RELATIVE_SLACK: f64 = 1e-6;
/// How far, in kg·m², an inertia may miss positivity or the triangle inequality.
const INERTIA_ABSOLUTE_SLACK: f64 = 1e-12;

pub(crate) fn check_finite(joint: Option<usize>, quantity: Quantity, values: &[f64]) -> Result<()> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite { joint, quantity })
    }
}

fn check_pose(joint: Option<usize>, quantity: Quantity, pose: &Isometry3<f64>) -> Result<()> {
    check_finite(joint, quantity, pose.translation.vector.as_slice())?;
    check_finite(joint, quantity, pose.rotation.coords.as_slice())?;
    if (pose.rotation.coords.norm_squared() - 1.0).abs() > TOLERANCE {
        return Err(Error::NotARotation { joint, quantity });
    }
    Ok(())
}

fn check_nonnegative(joint: usize, quantity: Quantity, value: f64) -> Result<()> {
    check_finite(Some(joint), quantity, &[value])?;
    if value < 0.0 {
        return Err(Error::Negative { joint, quantity, value });
    }
    Ok(())
}

fn check_inertia(joint: usize, inertia: &Matrix3<f64>) -> Result<()> {
    check_finite(Some(joint), Quantity::Inertia, inertia.as_slice())?;
    let scale = inertia.abs().max();
    for row in 0..3 {
        for col in row + 1..3 {
            if (inertia[(row, col)] - inertia[(col, row)]).abs() > TOLERANCE * scale {
                return Err(Error::InertiaNotSymmetric { joint, row, col });
            }
        }
    }
    // Robot files print six to eight digits, so a body on the edge (a rod, a
    // plate) may miss by a few parts in 10⁷; exporters also leave rounding
    // dust such as −5e−20 kg·m² where a moment is zero.
    // The tests run on the tensor divided by its largest entry, so that
    // entries near f64::MAX cannot overflow the moments to infinity.
    if scale == 0.0 {
        return Ok(());
    }
    let slack = INERTIA_RELATIVE_SLACK + INERTIA_ABSOLUTE_SLACK / scale;
    let moments = (inertia / scale).symmetric_eigenvalues();
    let smallest = moments.min();
    if smallest < -slack {
        return Err(Error::InertiaNotPositive { joint, moment: smallest * scale });
    }
    // Finite entries near f64::MAX may still have a principal moment (up to
    // three times the largest entry) that no float64 holds: no algorithm
    // could use such a body, and its moments could not even be reported.
    if !(moments.max() * scale).is_finite() {
        return Err(Error::InertiaOverflow { joint, largest: scale });
    }
    Ok(())
}

impl Link {
    /// The principal moments of the inertia about the centre of mass, when
    /// one exceeds the sum of the other two by more than rounding: no rigid
    /// body has such moments. Tables in the literature (the Puma 560's,
    /// the Stanford arm's) often do; scara computes them as given and warns.
    pub fn triangle_violation(&self) -> Option<[f64; 3]> {
        let scale = self.inertia.abs().max();
        if !(scale > 0.0 && scale.is_finite()) {
            return None;
        }
        let slack = INERTIA_RELATIVE_SLACK + INERTIA_ABSOLUTE_SLACK / scale;
        let i = &self.inertia;
        // A diagonal tensor's moments are its diagonal, exactly as written.
        let diagonal = i[(0, 1)] == 0.0 && i[(0, 2)] == 0.0 && i[(1, 2)] == 0.0;
        let moments = if diagonal { i.diagonal() / scale } else { (i / scale).symmetric_eigenvalues() };
        let sum = moments.sum();
        moments.iter().any(|&m| m > sum - m + slack).then(|| {
            // Rounding leaves a zero moment of a decomposed tensor at a few
            // parts in 10¹⁶ of the largest, of either sign: shown as the 0 it is,
            // since a negative moment would be no body at all.
            let moments =
                if diagonal { i.diagonal() } else { moments.map(|m| if m.abs() <= slack { 0.0 } else { m }) * scale };
            [moments[0], moments[1], moments[2]]
        })
    }
}

fn check_coulomb(joint: usize, quantity: Quantity, [positive, negative]: [f64; 2]) -> Result<()> {
    check_nonnegative(joint, quantity, positive)?;
    check_finite(Some(joint), quantity, &[negative])?;
    if negative > 0.0 {
        return Err(Error::CoulombSign { joint, quantity, value: negative });
    }
    Ok(())
}

fn check_drive(joint: usize, drive: &Drive) -> Result<()> {
    check_finite(Some(joint), Quantity::GearRatio, &[drive.gear_ratio])?;
    check_nonnegative(joint, Quantity::MotorInertia, drive.motor_inertia)?;
    check_nonnegative(joint, Quantity::MotorViscous, drive.motor_viscous)?;
    check_coulomb(joint, Quantity::MotorCoulomb, drive.motor_coulomb)?;
    let has_motor = drive.motor_inertia != 0.0 || drive.motor_viscous != 0.0 || drive.motor_coulomb != [0.0; 2];
    if drive.gear_ratio == 0.0 && has_motor {
        return Err(Error::MotorNeverTurns { joint });
    }
    // The reflected values must stay finite too (a huge G squares to infinity).
    check_finite(Some(joint), Quantity::ReflectedInertia, &[drive.reflected_inertia()])?;
    let reflected = drive.reflected_friction();
    check_finite(
        Some(joint),
        Quantity::ReflectedFriction,
        &[reflected.viscous, reflected.coulomb[0], reflected.coulomb[1]],
    )
}

fn validate_joint(i: usize, joint: &Joint) -> Result<()> {
    if let Some(parent) = joint.parent {
        if parent >= i {
            return Err(Error::ParentOrder { joint: i, parent });
        }
    }
    check_pose(Some(i), Quantity::Placement, &joint.placement)?;
    check_pose(Some(i), Quantity::LinkFrame, &joint.link_frame)?;
    check_nonnegative(i, Quantity::Mass, joint.link.mass)?;
    check_finite(Some(i), Quantity::CenterOfMass, joint.link.com.as_slice())?;
    check_inertia(i, &joint.link.inertia)?;
    check_nonnegative(i, Quantity::Viscous, joint.friction.viscous)?;
    check_coulomb(i, Quantity::Coulomb, joint.friction.coulomb)?;
    check_nonnegative(i, Quantity::Armature, joint.armature)?;
    check_drive(i, &joint.drive)?;
    check_finite(Some(i), Quantity::Armature, &[joint.total_armature()])?;
    if let Some([lower, upper]) = joint.limits.position {
        // Infinite limits are allowed: they mean "no limit on this side".
        if lower.is_nan() || upper.is_nan() {
            return Err(Error::NonFinite { joint: Some(i), quantity: Quantity::PositionLimits });
        }
        if lower > upper {
            return Err(Error::LimitsReversed { joint: i, lower, upper });
        }
    }
    if let Some(v) = joint.limits.velocity {
        check_nonnegative(i, Quantity::VelocityLimit, v)?;
    }
    if let Some(e) = joint.limits.effort {
        check_nonnegative(i, Quantity::EffortLimit, e)?;
    }
    Ok(())
}

impl<const N: usize> Robot<N> {
    /// A robot whose joints form a chain: each joint's parent is the joint
    /// before it (the first is on the base), whatever their `parent` says.
    ///
    /// # Examples
    ///
    /// ```
    /// use scara_core::nalgebra::{DMatrixViewMut, Vector3};
    /// use scara_core::{crba_into, rnea_into, Friction, Joint, JointType, Link, Robot, State, Workspace};
    ///
    /// // One revolute joint, the standard DH row (θ, d, a, α) = (0, 0, 1 m, 0), with
    /// // 2 kg at the arm's tip (its link frame's origin) and gravity across its axis.
    /// let arm = Joint::dh(JointType::Revolute, 0.0, 0.0, 1.0, 0.0).with_link(Link::point_mass(2.0, Vector3::zeros()));
    /// let robot: Robot<1> = Robot::chain(&[arm])?.with_gravity(Vector3::new(0.0, -9.81, 0.0))?;
    /// let mut ws = Workspace::new();
    /// // Held still along x, it needs m g a against gravity; its inertia about the axis is m a².
    /// let mut tau = [0.0];
    /// rnea_into(&robot, &mut ws, &State::new(&[0.0], &[0.0]), &[0.0], Friction::Included, &mut tau)?;
    /// assert!((tau[0] - 2.0 * 9.81).abs() < 1e-12);
    /// let mut m = [0.0];
    /// crba_into(&robot, &mut ws, &[0.0], DMatrixViewMut::from_slice(&mut m, 1, 1))?;
    /// assert!((m[0] - 2.0).abs() < 1e-12);
    /// # Ok::<(), scara_core::Error>(())
    /// ```
    pub fn chain(joints: &[Joint]) -> Result<Self> {
        let mut chained = [Joint::default(); N];
        if joints.len() > N {
            return Err(Error::TooManyJoints { capacity: N, found: joints.len() });
        }
        for (i, (out, joint)) in chained.iter_mut().zip(joints).enumerate() {
            *out = joint.with_parent(i.checked_sub(1));
        }
        Self::tree(&chained[..joints.len()])
    }

    /// A robot whose joints form a tree: each joint names its parent, which
    /// must come before it. Gravity is (0, 0, −9.81) m/s², the base and the
    /// tool frames are the identity; see [`Robot::with_gravity`],
    /// [`Robot::with_base`] and [`Robot::with_tool`].
    pub fn tree(joints: &[Joint]) -> Result<Self> {
        if joints.is_empty() {
            return Err(Error::NoJoints);
        }
        if joints.len() > N {
            return Err(Error::TooManyJoints { capacity: N, found: joints.len() });
        }
        let mut robot = Robot {
            dof: joints.len(),
            joints: [Joint::default(); N],
            bodies: [Body::default(); N],
            gravity: Vector3::new(0.0, 0.0, -STANDARD_GRAVITY),
            base: Isometry3::identity(),
            tool: Isometry3::identity(),
            tool_parent: joints.len() - 1,
            payload: Link::default(),
            gravity_base: Vector3::new(0.0, 0.0, -STANDARD_GRAVITY),
            frictionless: true,
        };
        for (i, joint) in joints.iter().enumerate() {
            validate_joint(i, joint)?;
            robot.joints[i] = *joint;
        }
        robot.derive_bodies();
        Ok(robot)
    }

    /// Derives the algorithms' bodies from the joints, the tool and the payload.
    fn derive_bodies(&mut self) {
        for i in 0..self.dof {
            self.bodies[i] = self.body(i);
        }
        self.frictionless = self.bodies().iter().all(|b| b.friction == JointFriction::default());
    }

    fn body(&self, i: usize) -> Body {
        let joint = &self.joints[i];
        let parent_link_frame = joint.parent.map_or(Isometry3::identity(), |p| self.joints[p].link_frame);
        let placement = parent_link_frame * joint.placement;
        let link = self.carried_link(i).transformed(&joint.link_frame);
        let rotation = placement.rotation.to_rotation_matrix().into_inner();
        Body {
            kind: joint.kind,
            parent: joint.parent,
            rotation,
            fixed_rotation: FixedRotation::of(&rotation),
            translation: placement.translation.vector,
            mass: link.mass,
            com: link.com,
            inertia: link.inertia,
            inertia_form: InertiaForm::of(&link.inertia),
            pseudo_inertia: link.pseudo_inertia(),
            about_origin: crate::workspace::Composite {
                mass: link.mass,
                first_moment: link.com * link.mass,
                inertia: link.inertia + shift(link.mass, &link.com),
            },
            armature: joint.total_armature(),
            friction: joint.total_friction(),
        }
    }

    /// Link `i`'s mass properties in its link frame as the algorithms see
    /// them: the payload included on the link that carries the tool.
    ///
    /// # Panics
    /// If `i` is not a joint of the robot.
    pub fn carried_link(&self, i: usize) -> Link {
        let link = self.joints()[i].link;
        // A payload of zero leaves the link's numbers untouched, to the bit.
        if i == self.tool_parent && self.payload != Link::default() {
            return link.combined(&self.payload.transformed(&self.tool));
        }
        link
    }

    /// The same robot under another gravity vector, in the world frame, m/s².
    pub fn with_gravity(mut self, gravity: Vector3<f64>) -> Result<Self> {
        check_finite(None, Quantity::Gravity, gravity.as_slice())?;
        self.gravity = gravity;
        self.gravity_base = self.base.rotation.inverse_transform_vector(&gravity);
        Ok(self)
    }

    /// The same robot mounted at another pose: frame 0 in the world.
    pub fn with_base(mut self, base: Isometry3<f64>) -> Result<Self> {
        check_pose(None, Quantity::Base, &base)?;
        self.base = base;
        let gravity = self.gravity;
        self.with_gravity(gravity)
    }

    /// The same robot with a tool frame, given in the link frame of the
    /// joint that carries it (the last joint, unless [`Robot::with_tool_on`]
    /// said otherwise). A payload stays fixed in the tool frame.
    pub fn with_tool(self, tool: Isometry3<f64>) -> Result<Self> {
        let parent = self.tool_parent;
        self.with_tool_on(parent, tool)
    }

    /// The same robot with its tool frame on joint `joint`'s link, at
    /// `tool` in that link's frame: for a tree, or a URDF whose tool link
    /// is not on the last joint.
    ///
    /// # Errors
    /// [`Error::NoSuchFrame`] if `joint` is not a joint of the robot.
    pub fn with_tool_on(mut self, joint: usize, tool: Isometry3<f64>) -> Result<Self> {
        check_pose(None, Quantity::Tool, &tool)?;
        if joint >= self.dof {
            return Err(Error::NoSuchFrame { index: joint, last: self.dof - 1 });
        }
        self.tool = tool;
        self.tool_parent = joint;
        self.derive_bodies();
        Ok(self)
    }

    /// A new robot, this one carrying `payload`, a rigid body fixed to the
    /// tool frame and described in it (mass, centre of mass in the tool
    /// frame, inertia about that centre in tool axes). Every algorithm sees
    /// it as part of the tool's link; a second call replaces the first
    /// payload. `self` is left as it was, so one loaded robot can be run
    /// with and without a load (as Python's `Robot.with_payload` does).
    ///
    /// # Errors
    /// [`Error::InvalidPayload`] if its mass is negative or a number is
    /// not finite, or its inertia is not symmetric positive semi-definite.
    pub fn with_payload(&self, payload: Link) -> Result<Self> {
        let fault = |fault| Err(Error::InvalidPayload { fault });
        if !payload.mass.is_finite() || !payload.com.iter().all(|c| c.is_finite()) {
            return fault(PayloadFault::NonFinite);
        }
        if payload.mass < 0.0 {
            return fault(PayloadFault::NegativeMass(payload.mass));
        }
        match check_inertia(0, &payload.inertia) {
            Err(Error::InertiaNotSymmetric { .. }) => return fault(PayloadFault::InertiaNotSymmetric),
            Err(Error::InertiaNotPositive { moment, .. }) => return fault(PayloadFault::InertiaNotPositive(moment)),
            Err(Error::InertiaOverflow { .. }) => return fault(PayloadFault::InertiaOverflow),
            Err(_) => return fault(PayloadFault::InertiaNonFinite),
            Ok(()) => {}
        }
        let mut robot = self.clone();
        if payload == self.payload {
            return Ok(robot);
        }
        robot.payload = payload;
        robot.derive_bodies();
        // The union must be finite as well: a payload near f64::MAX overflows it.
        if self.bodies[self.tool_parent].is_finite() && !robot.bodies[robot.tool_parent].is_finite() {
            return fault(PayloadFault::Overflow);
        }
        Ok(robot)
    }

    /// The links whose inertia breaks the triangle inequality (see
    /// [`Link::triangle_violation`]): joint index (`None` for the payload)
    /// and principal moments.
    pub fn triangle_violations(&self) -> impl Iterator<Item = (Option<usize>, [f64; 3])> + '_ {
        let links = self.joints().iter().enumerate().map(|(i, j)| (Some(i), j.link));
        links.chain(core::iter::once((None, self.payload))).filter_map(|(i, l)| l.triangle_violation().map(|m| (i, m)))
    }

    /// The [`triangle_violations`](Self::triangle_violations) as errors,
    /// [`Error::InertiaTriangle`] naming the joint or
    /// [`Error::InvalidPayload`] for the payload: what a front end warns of,
    /// or refuses in its strict mode.
    pub fn triangle_errors(&self) -> impl Iterator<Item = Error> + '_ {
        self.triangle_violations().map(|(joint, moments)| match joint {
            Some(joint) => Error::InertiaTriangle { joint, moments },
            None => Error::InvalidPayload { fault: PayloadFault::InertiaTriangle(moments) },
        })
    }

    /// Refuses inertias that no rigid body has: the first triangle-inequality
    /// violation as an error, for users who want the strict check.
    ///
    /// # Errors
    /// The first of [`Robot::triangle_errors`].
    pub fn check_triangle_inequality(&self) -> Result<()> {
        self.triangle_errors().next().map_or(Ok(()), Err)
    }

    /// Degrees of freedom: the number of joints.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// The joints, as they were given.
    pub fn joints(&self) -> &[Joint] {
        &self.joints[..self.dof]
    }

    /// Gravity in the world frame, m/s².
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// Pose of frame 0 in the world.
    pub fn base(&self) -> Isometry3<f64> {
        self.base
    }

    /// Tool frame in the link frame of [`Robot::tool_parent`].
    pub fn tool(&self) -> Isometry3<f64> {
        self.tool
    }

    /// The joint whose link carries the tool frame (the last, by default).
    pub fn tool_parent(&self) -> usize {
        self.tool_parent
    }

    /// The payload at the tool, in the tool frame (massless by default).
    pub fn payload(&self) -> Link {
        self.payload
    }

    /// Whether no joint has friction, its own or its drive's.
    pub(crate) fn frictionless(&self) -> bool {
        self.frictionless
    }

    pub(crate) fn bodies(&self) -> &[Body] {
        &self.bodies[..self.dof]
    }

    pub(crate) fn gravity_base(&self) -> Vector3<f64> {
        self.gravity_base
    }

    /// Whether joint `a` is `j` itself or lies on the path from the base to `j`.
    pub fn supports(&self, a: usize, j: usize) -> bool {
        let mut k = Some(j);
        while let Some(i) = k {
            if i == a {
                return true;
            }
            if i < a {
                return false;
            }
            k = self.bodies[i].parent;
        }
        false
    }

    /// Checks that an output matrix is dof × dof.
    pub(crate) fn check_square(&self, out: &nalgebra::DMatrixViewMut<'_, f64>) -> Result<()> {
        check_len(Quantity::Output, self.dof, out.nrows())?;
        check_len(Quantity::Output, self.dof, out.ncols())
    }

    /// Checks that a slice given for `quantity` has one entry per joint.
    pub(crate) fn check_len(&self, quantity: Quantity, len: usize) -> Result<()> {
        check_len(quantity, self.dof, len)
    }
}

pub(crate) fn check_len(quantity: Quantity, expected: usize, found: usize) -> Result<()> {
    if expected == found {
        Ok(())
    } else {
        Err(Error::DimensionMismatch { quantity, expected, found })
    }
}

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

use crate::error::{Error, Quantity, Result};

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
    pub fn transformed(&self, pose: &Isometry3<f64>) -> Self {
        let r = pose.rotation.to_rotation_matrix().into_inner();
        Link {
            mass: self.mass,
            com: pose.transform_point(&self.com.into()).coords,
            inertia: r * self.inertia * r.transpose(),
        }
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
    (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m
}

/// A joint's friction coefficients: viscous b·q̇ and Coulomb f_c·sign(q̇).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct JointFriction {
    /// Viscous coefficient b, N·m·s/rad (revolute) or N·s/m (prismatic).
    pub viscous: f64,
    /// Coulomb friction f_c, N·m or N.
    pub coulomb: f64,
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
    /// Joint friction.
    pub friction: JointFriction,
    /// Reflected rotor inertia (armature), kg·m² or kg: part of the rigid
    /// model, on the mass matrix's diagonal in every algorithm.
    pub armature: f64,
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

    /// With viscous and Coulomb friction.
    pub fn with_friction(self, viscous: f64, coulomb: f64) -> Self {
        Joint { friction: JointFriction { viscous, coulomb }, ..self }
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

/// A joint in the form the algorithms use: placements relative to the parent's
/// joint frame, the link's mass properties in the joint frame.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub(crate) struct Body {
    pub kind: JointType,
    pub parent: Option<usize>,
    /// Rotation of the joint frame at q = 0 in the parent joint frame.
    pub rotation: Matrix3<f64>,
    /// Origin of the joint frame in the parent joint frame.
    pub translation: Vector3<f64>,
    pub mass: f64,
    /// Centre of mass in the joint frame.
    pub com: Vector3<f64>,
    /// Inertia about the centre of mass, joint-frame axes.
    pub inertia: Matrix3<f64>,
    /// Pseudo-inertia about the joint frame's origin.
    pub pseudo_inertia: Matrix4<f64>,
    /// The link alone about the joint frame's origin, for the composite-rigid-body algorithm.
    pub about_origin: crate::workspace::Composite,
    /// Reflected rotor inertia Iₐ (kg·m² or kg): part of the rigid model, it
    /// adds Iₐ q̈ to τ and Iₐ to the mass matrix's diagonal in every algorithm.
    pub armature: f64,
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
    /// Gravity in frame 0, derived from `gravity` and `base`.
    gravity_base: Vector3<f64>,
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
    let sum = moments.sum();
    if moments.iter().any(|&m| m > sum - m + slack) {
        let moments = moments * scale;
        return Err(Error::InertiaTriangle { joint, moments: [moments[0], moments[1], moments[2]] });
    }
    Ok(())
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
    check_nonnegative(i, Quantity::Coulomb, joint.friction.coulomb)?;
    check_nonnegative(i, Quantity::Armature, joint.armature)?;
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
            gravity_base: Vector3::new(0.0, 0.0, -STANDARD_GRAVITY),
        };
        for (i, joint) in joints.iter().enumerate() {
            validate_joint(i, joint)?;
            robot.joints[i] = *joint;
            robot.bodies[i] = robot.body(joint);
        }
        Ok(robot)
    }

    fn body(&self, joint: &Joint) -> Body {
        let parent_link_frame = joint.parent.map_or(Isometry3::identity(), |p| self.joints[p].link_frame);
        let placement = parent_link_frame * joint.placement;
        let link = joint.link.transformed(&joint.link_frame);
        Body {
            kind: joint.kind,
            parent: joint.parent,
            rotation: placement.rotation.to_rotation_matrix().into_inner(),
            translation: placement.translation.vector,
            mass: link.mass,
            com: link.com,
            inertia: link.inertia,
            pseudo_inertia: link.pseudo_inertia(),
            about_origin: crate::workspace::Composite {
                mass: link.mass,
                first_moment: link.com * link.mass,
                inertia: link.inertia + shift(link.mass, &link.com),
            },
            armature: joint.armature,
        }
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

    /// The same robot with a tool frame, given in the last joint's link frame.
    pub fn with_tool(mut self, tool: Isometry3<f64>) -> Result<Self> {
        check_pose(None, Quantity::Tool, &tool)?;
        self.tool = tool;
        Ok(self)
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

    /// Tool frame in the last joint's link frame.
    pub fn tool(&self) -> Isometry3<f64> {
        self.tool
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

//! Cartesian motion: a frame moved through waypoints in straight lines and
//! circular arcs, its rotation slerped, time-scaled to speed and
//! acceleration limits; and, with `alloc`, the joint motion that carries it
//! out, by inverse kinematics along the path.
//!
//! Each segment runs from rest to rest (the frame stops at every waypoint),
//! on a path parameter s from 0 to 1 whose profile, trapezoidal or quintic,
//! keeps both the origin's speed and acceleration (along the path) and the
//! rotation's within their limits. The origin moves along the segment's
//! line or arc while the rotation turns about one fixed world axis, the
//! rotation vector ω of ᵇR ᵃRᵀ, by s·ω: the twist is (s′ dp/ds, s′ ω).

use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};

use crate::error::{Error, Quantity, Result};
use crate::ik::rotation_vector;

/// One piece of a Cartesian path, from the pose the piece before it ended at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    /// The origin along a straight line to the pose's.
    Line(Isometry3<f64>),
    /// The origin along the circular arc through `via` to the pose's.
    Arc {
        /// A point of the arc between its ends, world coordinates, m.
        via: Vector3<f64>,
        /// Where the segment ends.
        to: Isometry3<f64>,
    },
}

impl Segment {
    fn end(&self) -> &Isometry3<f64> {
        match self {
            Segment::Line(to) | Segment::Arc { to, .. } => to,
        }
    }
}

/// How the path parameter runs from 0 to 1 over a segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Profile {
    /// Constant acceleration, cruise, constant deceleration (a triangle
    /// where the segment is too short to reach the cruise).
    Trapezoidal,
    /// s = 10τ³ − 15τ⁴ + 6τ⁵: the acceleration too starts and ends at zero.
    Quintic,
}

/// Speed and acceleration limits of the frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianLimits {
    /// The origin's speed, m/s.
    pub speed: f64,
    /// The origin's acceleration along the path, m/s².
    pub acceleration: f64,
    /// The angular speed, rad/s.
    pub angular_speed: f64,
    /// The angular acceleration, rad/s².
    pub angular_acceleration: f64,
}

/// The frame's pose, twist and its derivative at one time of a path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianSample {
    /// The world pose.
    pub pose: Isometry3<f64>,
    /// Linear velocity of the origin then angular velocity, world coordinates.
    pub twist: Vector6<f64>,
    /// The twist's time derivative: the origin's acceleration, then the angular acceleration.
    pub acceleration: Vector6<f64>,
    /// The segment (0-based): it runs from waypoint `segment` to `segment + 1`.
    pub segment: usize,
}

/// A segment's geometry: the origin at s, its first and second derivatives
/// in s, the path's length, and the rotation vector turned through.
#[derive(Clone, Copy, Debug)]
struct Geometry {
    start: Isometry3<f64>,
    shape: Shape,
    /// ω: the rotation turned through, world axis times angle.
    turn: Vector3<f64>,
}

#[derive(Clone, Copy, Debug)]
enum Shape {
    Line {
        from: Vector3<f64>,
        delta: Vector3<f64>,
    },
    /// Centre, unit normal (the arc turns positively about it), radius vector
    /// of the start from the centre, and the angle swept.
    Arc {
        center: Vector3<f64>,
        normal: Vector3<f64>,
        radius: Vector3<f64>,
        angle: f64,
    },
}

impl Geometry {
    fn new(index: usize, start: &Isometry3<f64>, segment: &Segment) -> Result<Self> {
        let end = segment.end();
        let (a, c) = (start.translation.vector, end.translation.vector);
        let shape = match *segment {
            Segment::Line(_) => Shape::Line { from: a, delta: c - a },
            Segment::Arc { via: b, .. } => {
                // The circumcentre of a, b, c, in the plane their normal n spans.
                let (u, w) = (b - a, c - a);
                let n = u.cross(&w);
                if n.norm() <= 1e-9 * u.norm() * w.norm() || n.norm() == 0.0 {
                    return Err(Error::DegenerateArc { segment: index });
                }
                let center =
                    a + (w.cross(&n) * u.norm_squared() + n.cross(&u) * w.norm_squared()) / (2.0 * n.norm_squared());
                let normal = n.normalize();
                let (from, to) = (a - center, c - center);
                let mut angle = libm::atan2(from.cross(&to).dot(&normal), from.dot(&to));
                if angle <= 0.0 {
                    angle += core::f64::consts::TAU;
                }
                Shape::Arc { center, normal, radius: from, angle }
            }
        };
        let turn = rotation_vector((end.rotation * start.rotation.inverse()).to_rotation_matrix().matrix());
        Ok(Geometry { start: *start, shape, turn })
    }

    /// The path's length, m.
    fn length(&self) -> f64 {
        match self.shape {
            Shape::Line { delta, .. } => delta.norm(),
            Shape::Arc { radius, angle, .. } => radius.norm() * angle,
        }
    }

    /// The origin at s and its first two derivatives in s.
    fn origin(&self, s: f64) -> [Vector3<f64>; 3] {
        match self.shape {
            Shape::Line { from, delta } => [from + delta * s, delta, Vector3::zeros()],
            Shape::Arc { center, normal, radius, angle } => {
                let r = Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(normal), s * angle) * radius;
                [center + r, normal.cross(&r) * angle, -r * (angle * angle)]
            }
        }
    }
}

/// The path parameter's limits, 1/s and 1/s², that keep the origin's and
/// the rotation's within `limits` over a segment of `length` m and `angle` rad.
fn parameter_limits(limits: &CartesianLimits, length: f64, angle: f64) -> (f64, f64) {
    let mut bounds = (f64::INFINITY, f64::INFINITY);
    for (distance, speed, acceleration) in
        [(length, limits.speed, limits.acceleration), (angle, limits.angular_speed, limits.angular_acceleration)]
    {
        if distance > 0.0 {
            bounds = (bounds.0.min(speed / distance), bounds.1.min(acceleration / distance));
        }
    }
    bounds
}

/// A profile of s from 0 to 1 within speed `v` and acceleration `a`.
#[derive(Clone, Copy, Debug)]
struct Timing {
    profile: Profile,
    duration: f64,
    /// Trapezoidal: the acceleration's, and the duration of its ramps.
    a: f64,
    ramp: f64,
}

impl Timing {
    fn new(profile: Profile, v: f64, a: f64) -> Self {
        if !v.is_finite() {
            return Timing { profile, duration: 0.0, a: 0.0, ramp: 0.0 };
        }
        match profile {
            Profile::Trapezoidal => {
                let ramp = if v * v >= a { libm::sqrt(1.0 / a) } else { v / a };
                let cruise = (1.0 - a * ramp * ramp) / (a * ramp);
                Timing { profile, duration: 2.0 * ramp + cruise, a, ramp }
            }
            // Peaks of the quintic: s′ = 15/8 · 1/T, s″ = 10/√3 · 1/T².
            Profile::Quintic => {
                let duration = (1.875 / v).max(libm::sqrt(10.0 / libm::sqrt(3.0) / a));
                Timing { profile, duration, a: 0.0, ramp: 0.0 }
            }
        }
    }

    /// s, s′ and s″ at time t of the segment, 0 ≤ t ≤ duration.
    fn at(&self, t: f64) -> [f64; 3] {
        if self.duration == 0.0 {
            return [1.0, 0.0, 0.0];
        }
        match self.profile {
            Profile::Trapezoidal => {
                let (a, ramp, peak) = (self.a, self.ramp, self.a * self.ramp);
                let left = self.duration - t;
                if t < ramp {
                    [0.5 * a * t * t, a * t, a]
                } else if left < ramp {
                    [1.0 - 0.5 * a * left * left, a * left, -a]
                } else {
                    [0.5 * a * ramp * ramp + peak * (t - ramp), peak, 0.0]
                }
            }
            Profile::Quintic => {
                let (tau, d) = (t / self.duration, self.duration);
                let s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
                let sd = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / d;
                let sdd = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (d * d);
                [s, sd, sdd]
            }
        }
    }
}

/// A Cartesian path: a start pose and the segments that follow it, timed.
#[derive(Clone, Copy, Debug)]
pub struct CartesianPath<'a> {
    start: Isometry3<f64>,
    segments: &'a [Segment],
    limits: CartesianLimits,
    profile: Profile,
}

impl<'a> CartesianPath<'a> {
    /// The path from `start` through `segments`, within `limits`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a pose, via point or limit that is not
    /// finite, [`Error::NotPositive`] for a limit ≤ 0, and
    /// [`Error::DegenerateArc`] for an arc whose three points are on a line.
    pub fn new(
        start: Isometry3<f64>,
        segments: &'a [Segment],
        limits: CartesianLimits,
        profile: Profile,
    ) -> Result<Self> {
        let CartesianLimits { speed, acceleration, angular_speed, angular_acceleration } = limits;
        for value in [speed, acceleration, angular_speed, angular_acceleration] {
            if value.is_nan() || value == f64::INFINITY {
                return Err(Error::NonFinite { joint: None, quantity: Quantity::CartesianLimit });
            }
            if value <= 0.0 {
                return Err(Error::NotPositive { quantity: Quantity::CartesianLimit, value });
            }
        }
        let finite = |pose: &Isometry3<f64>| pose.to_homogeneous().iter().all(|x| x.is_finite());
        let points = segments.iter().map(|s| match s {
            Segment::Line(to) => finite(to),
            Segment::Arc { via, to } => finite(to) && via.iter().all(|x| x.is_finite()),
        });
        if !finite(&start) || points.clone().any(|ok| !ok) {
            return Err(Error::NonFinite { joint: None, quantity: Quantity::Target });
        }
        let path = CartesianPath { start, segments, limits, profile };
        for k in 0..segments.len() {
            path.geometry(k)?;
        }
        Ok(path)
    }

    /// The pose waypoint k is at: the start, then each segment's end.
    pub fn waypoint(&self, k: usize) -> &Isometry3<f64> {
        if k == 0 {
            &self.start
        } else {
            self.segments[k - 1].end()
        }
    }

    fn geometry(&self, k: usize) -> Result<Geometry> {
        Geometry::new(k, self.waypoint(k), &self.segments[k])
    }

    fn timing(&self, geometry: &Geometry) -> Timing {
        let (v, a) = parameter_limits(&self.limits, geometry.length(), geometry.turn.norm());
        Timing::new(self.profile, v, a)
    }

    /// How long the whole path takes, s.
    pub fn duration(&self) -> f64 {
        (0..self.segments.len()).map(|k| self.geometry(k).map_or(0.0, |g| self.timing(&g).duration)).sum()
    }

    /// The frame's pose, twist and acceleration at time t (clamped to the
    /// path's span: at rest at the start before it and at the end after it).
    pub fn sample(&self, t: f64) -> CartesianSample {
        let mut start = 0.0;
        let last = self.segments.len().saturating_sub(1);
        for k in 0..self.segments.len() {
            let Ok(geometry) = self.geometry(k) else { break };
            let timing = self.timing(&geometry);
            if t < start + timing.duration || k == last {
                let [s, sd, sdd] = timing.at((t - start).clamp(0.0, timing.duration));
                let [p, dp, ddp] = geometry.origin(s);
                let turn = UnitQuaternion::from_scaled_axis(geometry.turn * s);
                let pose = Isometry3::from_parts(Translation3::from(p), turn * geometry.start.rotation);
                let linear = [dp * sd, dp * sdd + ddp * (sd * sd)];
                let (v, a) = (linear[0], linear[1]);
                let (w, alpha) = (geometry.turn * sd, geometry.turn * sdd);
                return CartesianSample {
                    pose,
                    twist: Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z),
                    acceleration: Vector6::new(a.x, a.y, a.z, alpha.x, alpha.y, alpha.z),
                    segment: k,
                };
            }
            start += timing.duration;
        }
        CartesianSample { pose: self.start, twist: Vector6::zeros(), acceleration: Vector6::zeros(), segment: 0 }
    }
}

#[cfg(feature = "alloc")]
pub use joint_motion::{cartesian_motion, DEFAULT_MIN_MANIPULABILITY};

#[cfg(feature = "alloc")]
mod joint_motion {
    use alloc::vec::Vec;

    use nalgebra::{DMatrix, DVector};

    use super::*;
    use crate::ik::{inverse_kinematics_into, IkOptions};
    use crate::jacobian_dot::jacobian_dot_into;
    use crate::kinematics::{jacobian_into, Frame};
    use crate::model::Robot;
    use crate::motion::SampledMotion;
    use crate::simulate::TimeGrid;
    use crate::state::State;
    use crate::workspace::Workspace;

    /// The manipulability below which [`cartesian_motion`] refuses a pose as
    /// too near a singularity unless told otherwise: Yoshikawa's
    /// √det(J Jᵀ) of the masked Jacobian rows, 10⁻⁴ (m and rad per rad).
    pub const DEFAULT_MIN_MANIPULABILITY: f64 = 1e-4;

    /// The masked rows of J (6 × dof) as a matrix of their own.
    fn rows(j: &DMatrix<f64>, mask: &[bool; 6]) -> DMatrix<f64> {
        let kept: Vec<usize> = (0..6).filter(|&r| mask[r]).collect();
        j.select_rows(kept.iter())
    }

    /// x with J x = b, J the masked rows: least squares where J has more
    /// rows than columns, the least-norm solution where fewer.
    fn solve(j: &DMatrix<f64>, b: &DVector<f64>) -> Option<DVector<f64>> {
        if j.nrows() >= j.ncols() {
            (j.transpose() * j).cholesky().map(|c| c.solve(&(j.transpose() * b)))
        } else {
            (j * j.transpose()).cholesky().map(|c| j.transpose() * c.solve(b))
        }
    }

    /// Yoshikawa's manipulability of the masked rows: √det of the smaller Gram matrix.
    fn manipulability(j: &DMatrix<f64>) -> f64 {
        let gram = if j.nrows() <= j.ncols() { j * j.transpose() } else { j.transpose() * j };
        libm::sqrt(gram.determinant().max(0.0))
    }

    /// The joint motion that moves `frame` along `path`, sampled every `dt`
    /// (and at the path's end): at each sample q by inverse kinematics seeded
    /// with the sample before (the first with `seed`), q̇ = J⁺ ẋ and
    /// q̈ = J⁺ (ẍ − J̇ q̇) on the rows `options.mask` keeps. Between samples
    /// the motion is the quintic through them, as any sampled motion's.
    ///
    /// # Errors
    /// Those of [`TimeGrid::new`] and of inverse kinematics' arguments;
    /// [`Error::PathUnreachable`] where a pose of the path is out of reach,
    /// [`Error::PathJointLimit`] where reaching it needs a joint past a limit
    /// or a jump of a joint, [`Error::PathSingular`] where the manipulability
    /// falls below `min_manipulability` (see [`DEFAULT_MIN_MANIPULABILITY`]),
    /// each naming the segment and the time.
    #[allow(clippy::too_many_arguments)]
    pub fn cartesian_motion<const N: usize>(
        robot: &Robot<N>,
        ws: &mut Workspace<N>,
        frame: Frame,
        path: &CartesianPath<'_>,
        dt: f64,
        seed: &[f64],
        options: &IkOptions,
        min_manipulability: f64,
    ) -> Result<SampledMotion> {
        let n = robot.dof();
        if !(min_manipulability >= 0.0 && min_manipulability.is_finite()) {
            return Err(Error::NotPositive { quantity: Quantity::Tolerance, value: min_manipulability });
        }
        let duration = path.duration();
        let grid = TimeGrid::new(duration, dt)?;
        let mut times: Vec<f64> = (0..grid.samples()).map(|k| grid.time(k)).collect();
        if times.last().is_some_and(|&t| t < duration) {
            times.push(duration);
        }
        let (mut q, mut qd, mut qdd): (Vec<f64>, Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new(), Vec::new());
        let mut previous = seed.to_vec();
        let mut j = DMatrix::zeros(6, n);
        let mut j_dot = DMatrix::zeros(6, n);
        let mut now = alloc::vec![0.0; n];
        for (k, &time) in times.iter().enumerate() {
            let sample = path.sample(time);
            let segment = sample.segment;
            let report =
                inverse_kinematics_into(robot, ws, frame, &sample.pose, &previous, options, || false, &mut now)?;
            if !report.success {
                let at_limit = robot.joints().iter().zip(&now).position(|(joint, &x)| {
                    joint
                        .limits
                        .position
                        .is_some_and(|[lo, hi]| x <= lo + 1e-9 * (1.0 + lo.abs()) || x >= hi - 1e-9 * (1.0 + hi.abs()))
                });
                return Err(match at_limit {
                    Some(joint) => Error::PathJointLimit { joint, segment, time },
                    None => Error::PathUnreachable {
                        segment,
                        time,
                        distance: report.position_error,
                        angle: report.rotation_error,
                    },
                });
            }
            jacobian_into(robot, ws, &now, frame, j.as_view_mut())?;
            let jm = rows(&j, &options.mask);
            let w = manipulability(&jm);
            let singular = || Error::PathSingular { segment, time, manipulability: w, threshold: min_manipulability };
            if w < min_manipulability {
                return Err(singular());
            }
            let twist =
                DVector::from_iterator(jm.nrows(), (0..6).filter(|&r| options.mask[r]).map(|r| sample.twist[r]));
            let velocity = solve(&jm, &twist).ok_or_else(singular)?;
            jacobian_dot_into(robot, ws, &State::new(&now, velocity.as_slice()), frame, j_dot.as_view_mut())?;
            let bias = rows(&j_dot, &options.mask) * &velocity;
            let accel =
                DVector::from_iterator(jm.nrows(), (0..6).filter(|&r| options.mask[r]).map(|r| sample.acceleration[r]));
            let acceleration = solve(&jm, &(accel - bias)).ok_or_else(singular)?;
            // A joint that moves more between samples than its speeds say has jumped branch.
            if k > 0 {
                let before = &qd[(k - 1) * n..k * n];
                let step = time - times[k - 1];
                for i in 0..n {
                    let expected = 0.5 * (before[i] + velocity[i]) * step;
                    if ((now[i] - previous[i]) - expected).abs() > 1e-2 + 0.5 * expected.abs() {
                        return Err(Error::PathJointLimit { joint: i, segment, time });
                    }
                }
            }
            q.extend_from_slice(&now);
            qd.extend_from_slice(velocity.as_slice());
            qdd.extend_from_slice(acceleration.as_slice());
            previous.copy_from_slice(&now);
        }
        SampledMotion::new(n, times, q, Some(qd), Some(qdd))
    }
}

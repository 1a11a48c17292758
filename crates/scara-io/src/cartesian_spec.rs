//! The one description of a Cartesian motion that scara's front ends share
//! (a robot file's `[motion]` of type "cartesian", Python's
//! `scara.CartesianPath`): waypoints as poses of a frame, straight lines
//! between them or arcs through via points, limits and profile, the seed of
//! the inverse kinematics, and the loads picked and placed at waypoints;
//! and the joint motion that carries it out on a robot, a [`MotionSpec`] of
//! samples carrying the loads as [`PayloadEvent`]s.

use scara_core::cartesian::{
    cartesian_motion, CartesianLimits, CartesianPath, CartesianSample, Profile, Segment, DEFAULT_MIN_MANIPULABILITY,
};
use scara_core::motion::SampledMotion;
use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::simulate::TimeGrid;
use scara_core::{Error, Frame, IkOptions, Link, Robot, Seconds, Workspace};

use crate::error::quote;
use crate::motion_spec::{MotionSpec, PayloadEvent};
use crate::robot::{to_capacity, AnyRobot, JointState, CAPACITY};

/// How near each sample's pose the joint motion puts the frame, m and rad:
/// far closer than a lone pose is solved by default, as Newton's steps from
/// the sample before converge in a few iterations.
pub const PATH_TOLERANCE: f64 = 1e-10;

/// The most joint samples a Cartesian motion may make: each is a solve of
/// inverse kinematics, and the motion is held whole (1000 s at 1 ms).
pub const MAX_PATH_SAMPLES: usize = 1_000_000;

/// The most work a Cartesian motion may ask for, samples times the larger
/// of its joints and its segments (each sample finds its segment, and
/// holds a row of every joint).
const MAX_PATH_WORK: f64 = 1e8;

/// Robots of up to this many joints are carried along the path in a model
/// of this capacity, whose scratch is a sixteenth of the loader's.
const SMALL: usize = 8;

/// A load picked up at one waypoint and put down at a later one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaypointLoad {
    /// The waypoint (0-based) where it is picked up.
    pub pick: usize,
    /// The waypoint where it is put down; `None`: held to the end.
    pub place: Option<usize>,
    /// The load, in the tool frame.
    pub payload: Link,
}

/// A Cartesian motion, as a file or a program describes it.
#[derive(Clone, Debug, PartialEq)]
pub struct CartesianSpec {
    /// The waypoints' poses in the world, the first where the path starts.
    pub waypoints: Vec<Isometry3<f64>>,
    /// Per waypoint, the via point of the arc that arrives at it (world, m);
    /// `None` for a straight line (and for the first).
    pub via: Vec<Option<Vector3<f64>>>,
    /// The frame's speed and acceleration limits.
    pub limits: CartesianLimits,
    /// Trapezoidal or quintic, every segment from rest to rest.
    pub profile: Profile,
    /// The frame moved along the path.
    pub frame: Frame,
    /// The sampling of the joint motion, s.
    pub dt: f64,
    /// The seed of the first pose's inverse kinematics.
    pub seed: Vec<f64>,
    /// Only the frame's origin counts; its rotation is free.
    pub position_only: bool,
    /// The manipulability below which a pose is refused as too near a singularity.
    pub min_manipulability: f64,
    /// The loads picked and placed, in order.
    pub loads: Vec<WaypointLoad>,
}

/// Why a [`CartesianSpec`] makes no joint motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CartesianFault {
    /// The path itself: a limit not positive or not finite, a pose not
    /// finite, an arc whose via point is on its chord (`DegenerateArc`, its
    /// segment arriving at waypoint `segment + 1`), fewer than two waypoints,
    /// every waypoint at one pose (`NotPositive` of [`Quantity::Time`](scara_core::Quantity::Time):
    /// the path takes no time), or more samples than [`MAX_PATH_SAMPLES`]
    /// or work than a path may take (`TooManySamples`).
    Path(Error),
    /// Carrying it out, at waypoint `waypoint` (0-based): a pose out of
    /// reach, a joint past its limit, a singularity (the core's error, with
    /// the segment and time); `at_waypoint` when it happens at the waypoint
    /// itself, else on the way to it.
    Carried {
        /// The waypoint at or towards which it happens.
        waypoint: usize,
        /// At the waypoint, not on the way to it.
        at_waypoint: bool,
        /// The core's error.
        error: Error,
    },
    /// Load `load` (its index in [`CartesianSpec::loads`]): a body the robot
    /// cannot take on, or picked and placed out of order.
    Load {
        /// The load.
        load: usize,
        /// The core's error.
        error: Error,
    },
}

impl CartesianSpec {
    /// The seed where none is given: `state`'s q, else the middle of each
    /// joint's limits (0 where a side is unlimited).
    pub fn default_seed(robot: &AnyRobot, state: Option<&JointState>) -> Vec<f64> {
        if let Some(state) = state {
            return state.q.clone();
        }
        robot.joints().iter().map(|j| j.limits.middle()).collect()
    }

    /// The defaults of what a caller leaves out: the tool, a trapezoid,
    /// 1 ms samples, the whole pose, the core's manipulability threshold, no loads.
    pub fn new(waypoints: Vec<Isometry3<f64>>, limits: CartesianLimits, seed: Vec<f64>) -> Self {
        let via = vec![None; waypoints.len()];
        CartesianSpec {
            waypoints,
            via,
            limits,
            profile: Profile::Trapezoidal,
            frame: Frame::Tool,
            dt: TimeGrid::DEFAULT_DT,
            seed,
            position_only: false,
            min_manipulability: DEFAULT_MIN_MANIPULABILITY,
            loads: Vec::new(),
        }
    }

    /// The segments after the first waypoint: an arc where a via point is given, else a line.
    pub fn segments(&self) -> Vec<Segment> {
        let via = |k: usize| self.via.get(k).copied().flatten();
        (1..self.waypoints.len())
            .map(|k| match via(k) {
                Some(via) => Segment::Arc { via, to: self.waypoints[k] },
                None => Segment::Line(self.waypoints[k]),
            })
            .collect()
    }

    /// Runs `f` with the timed path.
    ///
    /// # Errors
    /// [`CartesianFault::Path`] for a path the core refuses, or fewer than two waypoints.
    pub fn with_path<R>(&self, f: impl FnOnce(&CartesianPath<'_>) -> R) -> Result<R, CartesianFault> {
        if self.waypoints.len() < 2 || self.via.first().is_some_and(Option::is_some) {
            return Err(CartesianFault::Path(Error::DimensionMismatch {
                quantity: scara_core::Quantity::Target,
                expected: 2,
                found: self.waypoints.len(),
            }));
        }
        let segments = self.segments();
        let path = CartesianPath::new(self.waypoints[0], &segments, self.limits, self.profile)
            .map_err(CartesianFault::Path)?;
        Ok(f(&path))
    }

    /// The time the frame reaches waypoint `k` (0-based), s.
    ///
    /// # Errors
    /// As [`CartesianSpec::with_path`].
    pub fn arrival(&self, k: usize) -> Result<f64, CartesianFault> {
        let segments = self.segments();
        let upto = &segments[..k.min(segments.len())];
        self.with_path(|_| ())?;
        CartesianPath::new(self.waypoints[0], upto, self.limits, self.profile)
            .map(|p| p.duration())
            .map_err(CartesianFault::Path)
    }

    /// The frame's pose, twist and acceleration at each of `times` (s).
    ///
    /// # Errors
    /// As [`CartesianSpec::with_path`].
    pub fn samples(&self, times: &[f64]) -> Result<Vec<CartesianSample>, CartesianFault> {
        self.with_path(|path| times.iter().map(|&t| path.sample(t)).collect())
    }

    /// The joint motion that carries the frame along the path on `robot`,
    /// sampled every `dt`, carrying the loads from the time the frame
    /// reaches the waypoint that picks each to the time it reaches the one
    /// that places it. Each load is checked on the robot
    /// ([`PayloadEvent::holder`]).
    ///
    /// # Errors
    /// A [`CartesianFault`] naming the waypoint or load at fault.
    pub fn joint_motion(&self, robot: &AnyRobot) -> Result<MotionSpec, CartesianFault> {
        let segments = self.segments();
        let mut events = Vec::with_capacity(self.loads.len());
        for (i, load) in self.loads.iter().enumerate() {
            let fault = |error| CartesianFault::Load { load: i, error };
            let beyond = |k: usize| k >= self.waypoints.len();
            if beyond(load.pick) || load.place.is_some_and(beyond) {
                let found = load.place.unwrap_or(load.pick).max(load.pick);
                let quantity = scara_core::Quantity::Payload;
                return Err(fault(Error::DimensionMismatch { quantity, expected: self.waypoints.len(), found }));
            }
            let from = self.arrival(load.pick)?;
            let to = load.place.map_or(Ok(f64::INFINITY), |k| self.arrival(k))?;
            let event = PayloadEvent { from, to, payload: load.payload };
            event.holder(robot).map_err(fault)?;
            events.push(event);
        }
        // Refused before the work starts: a path of very many samples or segments.
        let (duration, width) = (self.with_path(|p| p.duration())?, robot.dof().max(segments.len()).max(1));
        if duration == 0.0 {
            // Every waypoint at one pose: no motion to sample.
            return Err(CartesianFault::Path(Error::NotPositive { quantity: scara_core::Quantity::Time, value: 0.0 }));
        }
        let samples = match (duration / self.dt).ceil() + 2.0 {
            s if s.is_nan() => f64::INFINITY,
            s => s,
        };
        let limit = MAX_PATH_SAMPLES.min((MAX_PATH_WORK / width as f64) as usize);
        if self.dt > 0.0 && self.dt.is_finite() && samples > limit as f64 {
            return Err(CartesianFault::Path(Error::TooManySamples { samples, limit }));
        }
        let joint = self.with_path(|path| self.carry(robot, path))?.map_err(|error| {
            let (segment, time) = match error {
                Error::PathUnreachable { segment, time, .. }
                | Error::PathJointLimit { segment, time, .. }
                | Error::PathSingular { segment, time, .. } => (segment, time),
                e => return CartesianFault::Path(e),
            };
            let begins = CartesianPath::new(self.waypoints[0], &segments[..segment], self.limits, self.profile)
                .map_or(0.0, |p| p.duration());
            let at_waypoint = time <= begins + 1e-12 * (1.0 + begins);
            let waypoint = if at_waypoint { segment } else { segment + 1 };
            CartesianFault::Carried { waypoint, at_waypoint, error }
        })?;
        let spec = MotionSpec::from_sampled(joint).map_err(|e| CartesianFault::Path(e.into()))?;
        spec.with_payloads(events).map_err(|error| {
            let load = match error {
                Error::TimesNotIncreasing { index } => index / 2,
                _ => 0,
            };
            CartesianFault::Load { load, error }
        })
    }

    /// The joint motion of `path`, in the smallest model that holds the robot.
    fn carry(&self, robot: &AnyRobot, path: &CartesianPath<'_>) -> scara_core::Result<SampledMotion> {
        let base = if self.position_only { IkOptions::position_only() } else { IkOptions::default() };
        let options = IkOptions { position_tolerance: PATH_TOLERANCE, rotation_tolerance: PATH_TOLERANCE, ..base };
        let (frame, dt, seed, least) = (self.frame, self.dt, &self.seed[..], self.min_manipulability);
        if robot.dof() <= SMALL {
            let small: Box<Robot<SMALL>> = Box::new(to_capacity::<CAPACITY, SMALL>(robot)?);
            let mut ws: Box<Workspace<SMALL>> = Box::default();
            cartesian_motion(&small, &mut ws, frame, path, dt, seed, &options, least)
        } else {
            let mut ws: Box<Workspace<CAPACITY>> = Box::default();
            cartesian_motion(robot, &mut ws, frame, path, dt, seed, &options, least)
        }
    }
}

impl CartesianFault {
    /// What carrying the path out met (`error`, the core's), in words that
    /// number waypoints from 1 and name the joint by `names`, with what would
    /// help: at the waypoint (`at_waypoint`) or on the way to it.
    pub fn carried(error: &Error, at_waypoint: bool, names: &[String]) -> (String, String) {
        let (segment, time, what, help) = match *error {
            Error::PathUnreachable { segment, time, distance, angle } => (
                segment,
                time,
                format!("the pose is out of reach: the nearest the frame gets is {distance:.3e} m and {angle:.3e} rad from it"),
                "a waypoint within reach (or q0, the seed of the first pose, nearer the path)",
            ),
            Error::PathJointLimit { joint, segment, time } => (
                segment,
                time,
                format!(
                    "the path needs joint {} past its limit, or a jump of it",
                    names.get(joint).map_or_else(|| (joint + 1).to_string(), |n| quote(n))
                ),
                "a path within the joint's limits, or q0 on another branch (elbow, wrist) that can follow it",
            ),
            Error::PathSingular { segment, time, manipulability, threshold } => (
                segment,
                time,
                format!("the pose is too near a singularity: manipulability {manipulability:.3e}, below {threshold:.3e}"),
                "a path that stays away from the singularity, or a lower min_manipulability (1e-4 by default)",
            ),
            ref e => return (e.to_string(), String::new()),
        };
        let place = if at_waypoint {
            format!("at t = {} s", Seconds(time))
        } else {
            format!("at t = {} s, on the way from waypoint {} to {}", Seconds(time), segment + 1, segment + 2)
        };
        (format!("{place}, {what}"), help.to_string())
    }
}

//! A Cartesian motion in a file: waypoints as poses of a frame, joined by
//! straight lines (or an arc through a `via` point), timed within speed and
//! acceleration limits, and carried out on the robot the file builds by
//! inverse kinematics along the path (scara-core's `cartesian_motion`). The
//! result is a sampled joint motion like any other, with the payload events
//! its waypoints' `pick` and `place` give; what cannot be carried out is
//! refused at the waypoint's line, naming the waypoint and the time.

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use scara_core::cartesian::{
    cartesian_motion, CartesianLimits, CartesianPath, Profile, Segment, DEFAULT_MIN_MANIPULABILITY,
};
use scara_core::nalgebra::{Isometry3, UnitQuaternion, Vector3};
use scara_core::simulate::TimeGrid;
use scara_core::{Error, Frame, IkOptions, Robot, Seconds, Workspace};

use super::{fault, prefixed, Context, MotionToml};
use crate::error::{quote, ErrorKind, LoadError, Result};
use crate::motion_spec::{MotionSpec, PayloadEvent};
use crate::robot::{to_capacity, CAPACITY};
use crate::toml_robot::{payload_link, PayloadToml, Reader};

/// How the path parameter runs over each segment: `profile = "trapezoidal"` or `"quintic"`.
#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(crate) enum ProfileToml {
    Trapezoidal,
    Quintic,
}

/// One `[[motion.waypoints]]` table: where the frame goes, how (an arc
/// through `via`), and the load it picks up or puts down there.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WaypointToml {
    xyz: Option<Spanned<Vec<f64>>>,
    rpy: Option<Spanned<Vec<f64>>>,
    quat: Option<Spanned<Vec<f64>>>,
    via: Option<Spanned<Vec<f64>>>,
    pick: Option<Spanned<PayloadToml>>,
    place: Option<Spanned<bool>>,
}

/// The robots of up to this many joints are carried along the path in a
/// model of this capacity, whose scratch is a sixteenth of the loader's.
const SMALL: usize = 8;

/// How near each sample's pose the joint motion puts the frame, m and rad.
const PATH_TOLERANCE: f64 = 1e-10;

/// The help of a waypoint table.
const WAYPOINT_HELP: &str = "[[motion.waypoints]] xyz = [x, y, z] in m, rpy = [roll, pitch, yaw] (or quat = [w, x, \
                             y, z]), optionally via = [x, y, z] (an arc from the waypoint before), pick = { mass = …, \
                             com = […], inertia = […] } or place = true";

/// A positive, finite number of the motion table, scaled by `per`; `default` where left out.
fn positive(key: &str, value: &Option<Spanned<f64>>, per: f64, default: Option<f64>, help: &str) -> Result<f64> {
    match (value, default) {
        (Some(v), _) => {
            let x = *v.get_ref();
            if x > 0.0 && x.is_finite() {
                Ok(x * per)
            } else {
                Err(fault(key, v.span(), format!("motion {key} is {x}, expected a positive, finite number"), help))
            }
        }
        (None, Some(d)) => Ok(d),
        (None, None) => Err(LoadError::new(ErrorKind::Format, format!("a cartesian motion needs `{key}`"))
            .with_quantity(key)
            .with_help(help)),
    }
}

/// The seed of the path's inverse kinematics where the file gives no `q0`:
/// the robot file's `[state]` q, else the middle of each joint's limits (0
/// where a side is unlimited).
fn default_seed(cx: &Context<'_>) -> Vec<f64> {
    if let Some(state) = cx.state {
        return state.q.clone();
    }
    cx.robot
        .robot
        .joints()
        .iter()
        .map(|j| match j.limits.position {
            Some([lo, hi]) if lo.is_finite() && hi.is_finite() => 0.5 * (lo + hi),
            _ => 0.0,
        })
        .collect()
}

/// A waypoint's fault, naming it (1-based) and pointing at `span`.
fn at_waypoint(k: usize, key: &str, span: Range<usize>, message: String, help: impl Into<String>) -> LoadError {
    fault(key, span, format!("motion waypoint {}: {message}", k + 1), help)
}

impl MotionToml {
    /// The joint motion that carries out the Cartesian motion of this table
    /// on the robot of `cx`, with the loads its waypoints pick and place;
    /// `angle` is the table's angle unit in radians.
    pub(super) fn read_cartesian(&self, whole: Range<usize>, cx: &Context<'_>, angle: f64) -> Result<MotionSpec> {
        let span_or_whole =
            |key: &str, e: LoadError| if e.span.is_some() { e } else { e.with_span(whole.clone()) }.with_quantity(key);
        let position_only = self.position_only.as_ref().is_some_and(|p| *p.get_ref());
        let linear = "speed = … m/s and acceleration = … m/s², the frame origin's limits along the path";
        let angular = "angular_speed and angular_acceleration in the motion's angle unit per s and per s² (or \
                       position_only = true, where the frame may turn as it will)";
        let speed = positive("speed", &self.speed, 1.0, None, linear).map_err(|e| span_or_whole("speed", e))?;
        let acceleration = positive("acceleration", &self.acceleration, 1.0, None, linear)
            .map_err(|e| span_or_whole("acceleration", e))?;
        // Turning is no limit of a path whose rotation does not count.
        let free = position_only.then_some(f64::MAX);
        let angular_speed = positive("angular_speed", &self.angular_speed, angle, free, angular)
            .map_err(|e| span_or_whole("angular_speed", e))?;
        let angular_acceleration = positive("angular_acceleration", &self.angular_acceleration, angle, free, angular)
            .map_err(|e| span_or_whole("angular_acceleration", e))?;
        let limits = CartesianLimits { speed, acceleration, angular_speed, angular_acceleration };
        let dt = positive("dt", &self.dt, 1.0, Some(TimeGrid::DEFAULT_DT), "dt = the sampling of the path, s")?;
        let min_manipulability = match &self.min_manipulability {
            None => DEFAULT_MIN_MANIPULABILITY,
            Some(m) if *m.get_ref() >= 0.0 && m.get_ref().is_finite() => *m.get_ref(),
            Some(m) => {
                let message =
                    format!("motion min_manipulability is {}, expected zero or a positive number", m.get_ref());
                return Err(fault("min_manipulability", m.span(), message, "min_manipulability = 1e-4 (the default)"));
            }
        };
        let profile = match self.profile.as_ref().map(|p| *p.get_ref()) {
            None | Some(ProfileToml::Trapezoidal) => Profile::Trapezoidal,
            Some(ProfileToml::Quintic) => Profile::Quintic,
        };
        let frame = match &self.frame {
            None => Frame::Tool,
            Some(name) => cx.robot.frame(name.get_ref()).map_err(|e| {
                let help = format!("frame = one of the robot's frames: {}", cx.robot.frame_names().join(", "));
                fault("frame", name.span(), format!("motion frame: {e}"), help)
            })?,
        };
        let seed = match &self.q0 {
            Some(v) => cx.vector("q0", v, angle, None)?,
            None => default_seed(cx),
        };
        let waypoints = self.waypoints.as_deref().unwrap_or_default();
        if waypoints.len() < 2 {
            let span = self.waypoints.as_ref().and_then(|w| w.first()).map_or(whole.clone(), Spanned::span);
            let message = format!("a cartesian motion has {} waypoint(s), expected at least 2", waypoints.len());
            return Err(fault("waypoints", span, message, WAYPOINT_HELP));
        }
        let (poses, segments) = self.poses(waypoints, cx, &seed, frame, angle, position_only)?;
        let path = CartesianPath::new(poses[0], &segments, limits, profile).map_err(|e| match e {
            Error::DegenerateArc { segment } => {
                let via =
                    waypoints[segment + 1].get_ref().via.as_ref().map_or(waypoints[segment + 1].span(), Spanned::span);
                at_waypoint(
                    segment + 1,
                    "via",
                    via,
                    "its via point lies on the line from the waypoint before: no arc passes through the three".into(),
                    "a via point off that line, or no via (a straight line)",
                )
            }
            e => fault("waypoints", whole.clone(), format!("motion: {}", cx.robot.describe(&e)), WAYPOINT_HELP),
        })?;
        // A path is followed far closer than a lone pose is solved by default:
        // Newton's steps from the sample before converge in a few iterations.
        let options = IkOptions {
            position_tolerance: PATH_TOLERANCE,
            rotation_tolerance: PATH_TOLERANCE,
            ..if position_only { IkOptions::position_only() } else { IkOptions::default() }
        };
        let carried = carry(&cx.robot.robot, frame, &path, dt, &seed, &options, min_manipulability);
        let joint_motion =
            carried.map_err(|e| self.path_fault(&e, waypoints, &path, &segments, limits, profile, cx))?;
        let spec = MotionSpec::from_sampled(joint_motion).map_err(|e| {
            fault("waypoints", whole.clone(), format!("motion: {}", cx.robot.describe(&e.into())), WAYPOINT_HELP)
        })?;
        let events = self.waypoint_payloads(waypoints, &path, &segments, limits, profile, cx)?;
        spec.with_payloads(events)
            .map_err(|e| fault("waypoints", whole, format!("motion: {}", cx.robot.describe(&e)), WAYPOINT_HELP))
    }

    /// Each waypoint's pose and the segments between them. A waypoint that
    /// gives no rotation keeps the one before it (the first, the frame's at
    /// the seed); with `position_only` none may give one.
    fn poses(
        &self,
        waypoints: &[Spanned<WaypointToml>],
        cx: &Context<'_>,
        seed: &[f64],
        frame: Frame,
        angle: f64,
        position_only: bool,
    ) -> Result<(Vec<Isometry3<f64>>, Vec<Segment>)> {
        let start = scara_core::frame_pose(&cx.robot.robot, seed, frame)
            .ok()
            .and_then(|m| scara_core::nalgebra::try_convert::<_, Isometry3<f64>>(m))
            .map_or_else(UnitQuaternion::identity, |p| p.rotation);
        let mut rotation = start;
        let (mut poses, mut segments) = (Vec::new(), Vec::new());
        for (k, table) in waypoints.iter().enumerate() {
            let w = table.get_ref();
            let located = |e| prefixed(e, &format!("motion waypoint {}", k + 1));
            let Some(xyz) = &w.xyz else {
                return Err(at_waypoint(k, "xyz", table.span(), "it has no `xyz`".into(), WAYPOINT_HELP));
            };
            if let Some(r) = w.rpy.as_ref().or(w.quat.as_ref()).filter(|_| position_only) {
                let message =
                    "a rotation is given, but the motion is position_only: the frame's rotation is free".into();
                return Err(at_waypoint(k, "rpy", r.span(), message, "leave out rpy and quat, or position_only"));
            }
            let mut spans = Vec::new();
            let mut reader = Reader { joint: None, spans: &mut spans };
            let mut pose = reader.placed(&Some(xyz.clone()), &w.rpy, &w.quat, angle).map_err(located)?;
            if w.rpy.is_none() && w.quat.is_none() {
                pose.rotation = rotation;
            }
            rotation = pose.rotation;
            match &w.via {
                Some(v) if k == 0 => {
                    let message = "the first waypoint is where the path starts: a via point belongs to the arc that \
                                   arrives at a later waypoint"
                        .into();
                    return Err(at_waypoint(k, "via", v.span(), message, "via on a later waypoint"));
                }
                Some(v) => {
                    let via =
                        reader.vector("via", &Some(v.clone()), [0.0; 3], "via = [x, y, z] in m").map_err(located)?;
                    segments.push(Segment::Arc { via: Vector3::from(via), to: pose });
                }
                None if k > 0 => segments.push(Segment::Line(pose)),
                None => {}
            }
            poses.push(pose);
        }
        Ok((poses, segments))
    }

    /// The loads of the waypoints' `pick` and `place`: each held from the
    /// time the frame reaches the waypoint that picks it to the time it
    /// reaches the one that places it (or to the end), each checked on the robot.
    fn waypoint_payloads(
        &self,
        waypoints: &[Spanned<WaypointToml>],
        path: &CartesianPath<'_>,
        segments: &[Segment],
        limits: CartesianLimits,
        profile: Profile,
        cx: &Context<'_>,
    ) -> Result<Vec<PayloadEvent>> {
        let mut events: Vec<PayloadEvent> = Vec::new();
        let mut held: Option<usize> = None;
        let help = "pick = { mass = …, com = [x, y, z], inertia = […] } at one waypoint, place = true at a later one";
        for (k, table) in waypoints.iter().enumerate() {
            let w = table.get_ref();
            let time = arrival(path.waypoint(0), segments, k, limits, profile);
            if let Some(place) = w.place.as_ref().filter(|p| *p.get_ref()) {
                match (held.take(), events.last_mut()) {
                    (Some(_), Some(last)) => last.to = time,
                    _ => {
                        let message = "place = true, but no load is held".into();
                        return Err(at_waypoint(k, "place", place.span(), message, help));
                    }
                }
            }
            if let Some(pick) = &w.pick {
                if let Some(from) = held {
                    let message = format!("it picks a load while the one of waypoint {} is still held", from + 1);
                    return Err(at_waypoint(k, "pick", pick.span(), message, help));
                }
                let p = pick.get_ref();
                let link = payload_link(&p.mass, &p.com, &p.inertia)
                    .map_err(|e| prefixed(e, &format!("motion waypoint {} pick", k + 1)))?;
                let event = PayloadEvent { from: time, to: f64::INFINITY, payload: link };
                event.holder(&cx.robot.robot).map_err(|e| {
                    at_waypoint(k, "pick", pick.span(), format!("pick: {}", cx.robot.describe(&e)), help)
                })?;
                held = Some(k);
                events.push(event);
            }
        }
        Ok(events)
    }

    /// The path's fault in the file's terms: at the waypoint where it
    /// happens (the segment's start, if at it; else the waypoint it heads for).
    #[allow(clippy::too_many_arguments)]
    fn path_fault(
        &self,
        e: &Error,
        waypoints: &[Spanned<WaypointToml>],
        path: &CartesianPath<'_>,
        segments: &[Segment],
        limits: CartesianLimits,
        profile: Profile,
        cx: &Context<'_>,
    ) -> LoadError {
        let (segment, time) = match *e {
            Error::PathUnreachable { segment, time, .. }
            | Error::PathJointLimit { segment, time, .. }
            | Error::PathSingular { segment, time, .. } => (segment, time),
            _ => {
                let whole = waypoints[0].span().start..waypoints[waypoints.len() - 1].span().end;
                return fault("waypoints", whole, format!("motion: {}", cx.robot.describe(e)), WAYPOINT_HELP);
            }
        };
        let begins = arrival(path.waypoint(0), segments, segment, limits, profile);
        let at_start = time <= begins + 1e-12 * (1.0 + begins);
        let k = if at_start { segment } else { segment + 1 };
        let (key, span) = match &waypoints[k].get_ref().xyz {
            Some(xyz) => ("xyz", xyz.span()),
            None => ("waypoints", waypoints[k].span()),
        };
        let place = if at_start {
            format!("at t = {} s", Seconds(time))
        } else {
            format!("at t = {} s, on the way from waypoint {} to {}", Seconds(time), segment + 1, segment + 2)
        };
        let (what, help) = match *e {
            Error::PathUnreachable { distance, angle, .. } => (
                format!("{place}, the pose is out of reach: the nearest the frame gets is {distance:.3e} m and {angle:.3e} rad from it"),
                "a waypoint within reach (or q0, the seed of the first pose, nearer the path)".to_string(),
            ),
            Error::PathJointLimit { joint, .. } => (
                format!(
                    "{place}, the path needs joint {} past its limit, or a jump of it",
                    cx.names.get(joint).map_or_else(|| (joint + 1).to_string(), |n| quote(n))
                ),
                "a path within the joint's limits, or q0 on another branch (elbow, wrist) that can follow it".to_string(),
            ),
            Error::PathSingular { manipulability, threshold, .. } => (
                format!("{place}, the pose is too near a singularity: manipulability {manipulability:.3e}, below {threshold:.3e}"),
                "a path that stays away from the singularity, or a lower min_manipulability (1e-4 by default)".to_string(),
            ),
            _ => unreachable!("matched above"),
        };
        at_waypoint(k, key, span, what, help)
    }
}

/// The time the frame reaches waypoint `k` (0-based): the duration of the
/// path up to it, timed as the whole path is.
fn arrival(start: &Isometry3<f64>, segments: &[Segment], k: usize, limits: CartesianLimits, profile: Profile) -> f64 {
    CartesianPath::new(*start, &segments[..k.min(segments.len())], limits, profile).map_or(0.0, |p| p.duration())
}

/// The joint motion that carries `frame` along `path`, in the smallest model that holds the robot.
fn carry(
    robot: &Robot<CAPACITY>,
    frame: Frame,
    path: &CartesianPath<'_>,
    dt: f64,
    seed: &[f64],
    options: &IkOptions,
    min_manipulability: f64,
) -> scara_core::Result<scara_core::motion::SampledMotion> {
    if robot.dof() <= SMALL {
        let small: Box<Robot<SMALL>> = Box::new(to_capacity(robot)?);
        let mut ws: Box<Workspace<SMALL>> = Box::new(Workspace::new());
        cartesian_motion(&small, &mut ws, frame, path, dt, seed, options, min_manipulability)
    } else {
        let mut ws: Box<Workspace<CAPACITY>> = Box::new(Workspace::new());
        cartesian_motion(robot, &mut ws, frame, path, dt, seed, options, min_manipulability)
    }
}

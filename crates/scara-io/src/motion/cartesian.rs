//! A Cartesian motion in a file: waypoints as poses of a frame, joined by
//! straight lines (or an arc through a `via` point), timed within speed and
//! acceleration limits, with the loads its waypoints `pick` and `place`: read
//! into a [`CartesianSpec`], carried out on the robot the file builds, and
//! refused at the waypoint's line, naming the waypoint and the time, where
//! it cannot be.

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use scara_core::cartesian::{CartesianLimits, Profile, DEFAULT_MIN_MANIPULABILITY};
use scara_core::nalgebra::{Isometry3, UnitQuaternion, Vector3};
use scara_core::simulate::TimeGrid;
use scara_core::{Error, Frame};

use super::{fault, prefixed, Context, MotionToml};
use crate::cartesian_spec::{CartesianFault, CartesianSpec, WaypointLoad};
use crate::error::{ErrorKind, LoadError, Result};
use crate::motion_spec::MotionSpec;
use crate::toml_values::{payload_link, PayloadToml, Reader};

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

/// The help of a waypoint table.
const WAYPOINT_HELP: &str = "[[motion.waypoints]] xyz = [x, y, z] in m, rpy = [roll, pitch, yaw] (or quat = [w, x, \
                             y, z]), optionally via = [x, y, z] (an arc from the waypoint before), pick = { mass = …, \
                             com = […], inertia = […] } or place = true";

/// The help of a pick or place.
const LOAD_HELP: &str =
    "pick = { mass = …, com = [x, y, z], inertia = […] } at one waypoint, place = true at a later one";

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
            None => CartesianSpec::default_seed(&cx.robot.robot, cx.state),
        };
        let tables = self.waypoints.as_deref().unwrap_or_default();
        if tables.len() < 2 {
            let span = self.waypoints.as_ref().and_then(|w| w.first()).map_or(whole.clone(), Spanned::span);
            let message = format!("a cartesian motion has {} waypoint(s), expected at least 2", tables.len());
            return Err(fault("waypoints", span, message, WAYPOINT_HELP));
        }
        let spec = CartesianSpec::new(Vec::new(), limits, seed);
        let mut spec = CartesianSpec { profile, frame, dt, position_only, min_manipulability, ..spec };
        self.waypoint_tables(tables, cx, angle, &mut spec)?;
        spec.joint_motion(&cx.robot.robot).map_err(|e| self.cartesian_fault(e, tables, &whole, cx))
    }

    /// The waypoints' poses, via points and loads into `spec`. A waypoint
    /// that gives no rotation keeps the one before it (the first, the
    /// frame's at the seed); with `position_only` none may give one.
    fn waypoint_tables(
        &self,
        tables: &[Spanned<WaypointToml>],
        cx: &Context<'_>,
        angle: f64,
        spec: &mut CartesianSpec,
    ) -> Result<()> {
        let seeded = scara_core::frame_pose(&cx.robot.robot, &spec.seed, spec.frame)
            .ok()
            .and_then(scara_core::nalgebra::try_convert::<_, Isometry3<f64>>);
        let mut rotation = seeded.map_or_else(UnitQuaternion::identity, |p| p.rotation);
        let mut held: Option<usize> = None;
        for (k, table) in tables.iter().enumerate() {
            let w = table.get_ref();
            let located = |e| prefixed(e, &format!("motion waypoint {}", k + 1));
            let Some(xyz) = &w.xyz else {
                return Err(at_waypoint(k, "xyz", table.span(), "it has no `xyz`".into(), WAYPOINT_HELP));
            };
            if let Some(r) = w.rpy.as_ref().or(w.quat.as_ref()).filter(|_| spec.position_only) {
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
            let via = match &w.via {
                Some(v) if k == 0 => {
                    let message = "the first waypoint is where the path starts: a via point belongs to the arc that \
                                   arrives at a later waypoint"
                        .into();
                    return Err(at_waypoint(k, "via", v.span(), message, "via on a later waypoint"));
                }
                Some(v) => Some(Vector3::from(
                    reader.vector("via", &Some(v.clone()), [0.0; 3], "via = [x, y, z] in m").map_err(located)?,
                )),
                None => None,
            };
            spec.waypoints.push(pose);
            spec.via.push(via);
            if let Some(place) = w.place.as_ref().filter(|p| *p.get_ref()) {
                match (held.take(), spec.loads.last_mut()) {
                    (Some(_), Some(last)) => last.place = Some(k),
                    _ => {
                        let message = "place = true, but no load is held".into();
                        return Err(at_waypoint(k, "place", place.span(), message, LOAD_HELP));
                    }
                }
            }
            if let Some(pick) = &w.pick {
                if let Some(from) = held {
                    let message = format!("it picks a load while the one of waypoint {} is still held", from + 1);
                    return Err(at_waypoint(k, "pick", pick.span(), message, LOAD_HELP));
                }
                let p = pick.get_ref();
                let payload = payload_link(&p.mass, &p.com, &p.inertia)
                    .map_err(|e| prefixed(e, &format!("motion waypoint {} pick", k + 1)))?;
                held = Some(k);
                spec.loads.push(WaypointLoad { pick: k, place: None, payload });
            }
        }
        Ok(())
    }

    /// The fault of the motion in the file's terms, at the waypoint's line.
    fn cartesian_fault(
        &self,
        e: CartesianFault,
        tables: &[Spanned<WaypointToml>],
        whole: &Range<usize>,
        cx: &Context<'_>,
    ) -> LoadError {
        let line_of = |k: usize| match &tables[k].get_ref().xyz {
            Some(xyz) => ("xyz", xyz.span()),
            None => ("waypoints", tables[k].span()),
        };
        match e {
            CartesianFault::Path(Error::DegenerateArc { segment }) => {
                let table = &tables[segment + 1];
                let via = table.get_ref().via.as_ref().map_or(table.span(), Spanned::span);
                at_waypoint(
                    segment + 1,
                    "via",
                    via,
                    "its via point lies on the line from the waypoint before: no arc passes through the three".into(),
                    "a via point off that line, or no via (a straight line)",
                )
            }
            CartesianFault::Path(Error::NotPositive { quantity: scara_core::Quantity::Time, .. }) => at_waypoint(
                1,
                "xyz",
                line_of(1).1,
                "every waypoint is at the first one's pose: the path takes no time".into(),
                WAYPOINT_HELP,
            ),
            CartesianFault::Path(Error::TooManySamples { samples, limit }) => {
                let key = if self.dt.is_some() { "dt" } else { "speed" };
                let span = self.dt.as_ref().or(self.speed.as_ref()).map_or_else(|| whole.clone(), Spanned::span);
                let message = format!(
                    "motion: the path makes {samples:.3e} joint samples at dt, more than the {limit} a cartesian motion \
                     may make (each a solve of inverse kinematics)"
                );
                fault(key, span, message, "a larger dt = … s, or a shorter or faster path")
            }
            CartesianFault::Path(e) => {
                fault("waypoints", whole.clone(), format!("motion: {}", cx.robot.describe(&e)), WAYPOINT_HELP)
            }
            CartesianFault::Load { load, error } => {
                let k = tables
                    .iter()
                    .enumerate()
                    .filter(|(_, t)| t.get_ref().pick.is_some())
                    .nth(load)
                    .map_or(0, |(k, _)| k);
                let span = tables[k].get_ref().pick.as_ref().map_or(tables[k].span(), Spanned::span);
                at_waypoint(k, "pick", span, format!("pick: {}", cx.robot.describe(&error)), LOAD_HELP)
            }
            CartesianFault::Carried { waypoint, at_waypoint: at_it, error } => {
                let (key, span) = line_of(waypoint);
                let (message, help) = CartesianFault::carried(&error, at_it, cx.names);
                at_waypoint(waypoint, key, span, message, help)
            }
        }
    }
}

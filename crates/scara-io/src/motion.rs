//! Prescribed motions in files: the `[motion]` table of a robot file, the
//! same table at the top level of a motion file, and CSV files of samples
//! (documented in `docs/robot-file.md`).
//!
//! Each is read into a [`MotionSpec`] in SI units, against the robot it drives.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::Deserialize;
use toml::Spanned;

use scara_core::motion::Interpolation;
use scara_core::{JointType, Seconds};

use crate::error::{name_list, quote, ErrorKind, LoadError, Result};
use crate::file::{confined, read_text, Refused, MAX_CSV_BYTES};
use crate::joint_csv::{JointCsv, Layout, Need, Quantity};
use crate::motion_spec::{LoadedMotion, MotionFault, MotionSpec, Overflow, PayloadEvent};
use crate::robot::{JointState, LoadedRobot};
use crate::toml_messages::plural;

mod cartesian;

use cartesian::{ProfileToml, WaypointToml};

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum KindToml {
    ConstantAcceleration,
    Cubic,
    Quintic,
    Samples,
    Cartesian,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum AnglesToml {
    Rad,
    Deg,
}

/// A `[motion]` table, or a motion file's top level.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct MotionToml {
    #[serde(rename = "type", alias = "kind")]
    kind: Option<Spanned<KindToml>>,
    duration: Option<Spanned<f64>>,
    angles: Option<Spanned<AnglesToml>>,
    q0: Option<Spanned<toml::Value>>,
    qd0: Option<Spanned<toml::Value>>,
    qdd: Option<Spanned<toml::Value>>,
    times: Option<Spanned<toml::Value>>,
    q: Option<Spanned<toml::Value>>,
    qd: Option<Spanned<toml::Value>>,
    file: Option<Spanned<String>>,
    frame: Option<Spanned<String>>,
    profile: Option<Spanned<ProfileToml>>,
    speed: Option<Spanned<f64>>,
    acceleration: Option<Spanned<f64>>,
    angular_speed: Option<Spanned<f64>>,
    angular_acceleration: Option<Spanned<f64>>,
    dt: Option<Spanned<f64>>,
    position_only: Option<Spanned<bool>>,
    min_manipulability: Option<Spanned<f64>>,
    waypoints: Option<Vec<Spanned<WaypointToml>>>,
    payload: Option<Vec<Spanned<PayloadEventToml>>>,
}

/// One `[[motion.payload]]` table of a joint motion: a load held from
/// `from` to `to` (s; to the end where `to` is left out).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PayloadEventToml {
    from: Option<Spanned<f64>>,
    to: Option<Spanned<f64>>,
    mass: Option<Spanned<f64>>,
    com: Option<Spanned<Vec<f64>>>,
    inertia: Option<Spanned<toml::Value>>,
}

/// What a motion table needs from the robot it drives.
pub(crate) struct Context<'a> {
    /// Joint kinds, base to tip.
    pub kinds: &'a [JointType],
    /// Joint names.
    pub names: &'a [String],
    /// Radians per unit of the robot file's angles.
    pub angle: f64,
    /// The robot file's `[state]` (SI), the default of a constant acceleration.
    pub state: Option<&'a JointState>,
    /// The directory a `file` is relative to.
    pub dir: Option<PathBuf>,
    /// The robot, built: a Cartesian motion is carried out on it.
    pub robot: &'a LoadedRobot,
}

fn fault(key: &str, span: Range<usize>, message: String, help: impl Into<String>) -> LoadError {
    LoadError::new(ErrorKind::Format, message).with_span(span).with_quantity(key).with_help(help)
}

/// `e`, its message said of `what` (a waypoint, a payload event of the motion).
fn prefixed(mut e: LoadError, what: &str) -> LoadError {
    e.message = format!("{what}: {}", e.message);
    e
}

/// A motion the core refused although the reader checked it (it should not happen).
fn core_fault(e: &scara_core::Error, span: Range<usize>) -> LoadError {
    LoadError::new(ErrorKind::Format, format!("motion: {e}")).with_span(span)
}

/// A motion's fault at `span`: an overflow names the joint and the two
/// `knots` ("samples", "waypoints") it lies between, and their times.
fn motion_fault(fault: MotionFault, span: Range<usize>, times: &[f64], names: &[String], knots: &str) -> LoadError {
    let Overflow { span: (a, b), joint, quantity } = match fault {
        MotionFault::Numbers(e) => return core_fault(&e, span),
        MotionFault::Overflow(o) => o,
    };
    let name = names.get(joint).map_or_else(|| format!("{}", joint + 1), |n| quote(n));
    let time = |k: usize| Seconds(times.get(k).copied().unwrap_or(0.0));
    let (ta, tb) = (time(a), time(b));
    let message = if a == b {
        format!("motion: joint {name}'s {quantity} overflows at the last of the {knots}, t = {ta} s: its numbers are too large")
    } else {
        format!(
            "motion: joint {name}'s {quantity} overflows between the {knots} at t = {ta} s and t = {tb} s: {} s apart, \
             they are too close together for their numbers",
            Seconds(tb.0 - ta.0)
        )
    };
    LoadError::new(ErrorKind::Format, message)
        .with_span(span)
        .with_quantity("t")
        .with_help(format!("{knots} farther apart in time, or smaller numbers"))
}

/// The span of the first table of a list of tables, if any.
fn first_span<T>(tables: &Option<Vec<Spanned<T>>>) -> Option<Range<usize>> {
    tables.as_ref().and_then(|w| w.first()).map(Spanned::span)
}

fn number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

impl Context<'_> {
    fn dof(&self) -> usize {
        self.kinds.len()
    }

    /// One vector of dof numbers, revolute entries scaled by `angle`.
    fn vector(&self, key: &str, value: &Spanned<toml::Value>, angle: f64, row: Option<usize>) -> Result<Vec<f64>> {
        let where_ = row.map_or_else(|| format!("motion {key}"), |r| format!("motion {key} row {}", r + 1));
        let help = format!("one number per joint: [{}]", name_list(self.names));
        let items = match value.get_ref() {
            toml::Value::Array(items) => items,
            other => {
                return Err(fault(
                    key,
                    value.span(),
                    format!("{where_} is {}, expected a list", other.type_str()),
                    help,
                ))
            }
        };
        self.row(key, value.span(), &where_, items, angle, &help)
    }

    fn row(
        &self,
        key: &str,
        span: Range<usize>,
        where_: &str,
        items: &[toml::Value],
        angle: f64,
        help: &str,
    ) -> Result<Vec<f64>> {
        let dof = self.dof();
        if items.len() != dof {
            let message =
                format!("{where_} has {} number{}, expected {dof} (one per joint)", items.len(), plural(items.len()));
            return Err(fault(key, span, message, help));
        }
        let mut out = Vec::with_capacity(dof);
        for (item, kind) in items.iter().zip(self.kinds) {
            let Some(x) = number(item) else {
                return Err(fault(key, span, format!("{where_} holds {}, not a number", item.type_str()), help));
            };
            if !x.is_finite() {
                return Err(fault(key, span, format!("{where_} holds {x}, not a finite number"), help));
            }
            out.push(if *kind == JointType::Revolute { x * angle } else { x });
        }
        Ok(out)
    }

    /// `count` rows of dof numbers, row-major.
    fn rows(&self, key: &str, value: &Spanned<toml::Value>, count: usize, angle: f64) -> Result<Vec<f64>> {
        let help = format!("one row per time, each with one number per joint: [[{}], …]", name_list(self.names));
        let Some(rows) = value.get_ref().as_array() else {
            let message = format!("motion {key} is {}, expected a list of rows", value.get_ref().type_str());
            return Err(fault(key, value.span(), message, help));
        };
        if rows.len() != count {
            let message =
                format!("motion {key} has {} row{}, expected {count} (one per time)", rows.len(), plural(rows.len()));
            return Err(fault(key, value.span(), message, help));
        }
        let mut out = Vec::with_capacity(count * self.dof());
        for (r, row) in rows.iter().enumerate() {
            let where_ = format!("motion {key} row {}", r + 1);
            let Some(items) = row.as_array() else {
                let message = format!("{where_} is {}, expected a list of numbers", row.type_str());
                return Err(fault(key, value.span(), message, help));
            };
            out.extend(self.row(key, value.span(), &where_, items, angle, &help)?);
        }
        Ok(out)
    }
}

/// Strictly increasing, finite times, at least two.
fn check_times(key: &str, span: Range<usize>, times: &[f64]) -> Result<()> {
    let help = "times = [t0, t1, …] in s, strictly increasing, at least two";
    if times.len() < 2 {
        return Err(fault(
            key,
            span,
            format!("motion {key} has {} time{}, expected at least 2", times.len(), plural(times.len())),
            help,
        ));
    }
    if let Some(x) = times.iter().find(|x| !x.is_finite()) {
        return Err(fault(key, span, format!("motion {key} holds {x}, not a finite number"), help));
    }
    if let Some(k) = times.windows(2).position(|w| w[1] <= w[0]) {
        let message = format!("motion {key}: time {} ({} s) does not come after {} s", k + 2, times[k + 1], times[k]);
        return Err(fault(key, span, message, help));
    }
    Ok(())
}

impl MotionToml {
    /// Reads the table against the robot, `whole` being the table's span (for what is missing).
    pub(crate) fn read(&self, whole: Range<usize>, cx: &Context<'_>) -> Result<LoadedMotion> {
        let kinds_help = "type = \"constant-acceleration\", \"cubic\", \"quintic\", \"samples\" or \"cartesian\"";
        let Some(kind) = &self.kind else {
            return Err(fault("type", whole, "the motion has no `type`".into(), kinds_help));
        };
        let angle = match &self.angles {
            Some(a) if *a.get_ref() == AnglesToml::Deg => std::f64::consts::PI / 180.0,
            Some(_) => 1.0,
            None => cx.angle,
        };
        let duration = match &self.duration {
            None => None,
            Some(d) => {
                let x = *d.get_ref();
                if !(x >= 0.0 && x.is_finite()) {
                    return Err(fault(
                        "duration",
                        d.span(),
                        format!("motion duration is {x}"),
                        "duration in s, zero or positive",
                    ));
                }
                Some(x)
            }
        };
        let name = match kind.get_ref() {
            KindToml::ConstantAcceleration => "constant-acceleration",
            KindToml::Cubic => "cubic",
            KindToml::Quintic => "quintic",
            KindToml::Samples => "samples",
            KindToml::Cartesian => "cartesian",
        };
        let allowed: &[&str] = match kind.get_ref() {
            KindToml::ConstantAcceleration => &["q0", "qd0", "qdd", "payload"],
            KindToml::Cubic => &["times", "q", "qd", "payload"],
            KindToml::Quintic => &["times", "q", "qd", "qdd", "payload"],
            KindToml::Samples => &["file", "times", "q", "qd", "qdd", "payload"],
            KindToml::Cartesian => &[
                "waypoints",
                "speed",
                "acceleration",
                "angular_speed",
                "angular_acceleration",
                "profile",
                "frame",
                "dt",
                "q0",
                "position_only",
                "min_manipulability",
            ],
        };
        let present: [(&str, Option<Range<usize>>); 18] = [
            ("q0", self.q0.as_ref().map(Spanned::span)),
            ("qd0", self.qd0.as_ref().map(Spanned::span)),
            ("qdd", self.qdd.as_ref().map(Spanned::span)),
            ("times", self.times.as_ref().map(Spanned::span)),
            ("q", self.q.as_ref().map(Spanned::span)),
            ("qd", self.qd.as_ref().map(Spanned::span)),
            ("file", self.file.as_ref().map(Spanned::span)),
            ("frame", self.frame.as_ref().map(Spanned::span)),
            ("profile", self.profile.as_ref().map(Spanned::span)),
            ("speed", self.speed.as_ref().map(Spanned::span)),
            ("acceleration", self.acceleration.as_ref().map(Spanned::span)),
            ("angular_speed", self.angular_speed.as_ref().map(Spanned::span)),
            ("angular_acceleration", self.angular_acceleration.as_ref().map(Spanned::span)),
            ("dt", self.dt.as_ref().map(Spanned::span)),
            ("position_only", self.position_only.as_ref().map(Spanned::span)),
            ("min_manipulability", self.min_manipulability.as_ref().map(Spanned::span)),
            ("waypoints", first_span(&self.waypoints)),
            ("payload", first_span(&self.payload)),
        ];
        for (key, span) in present {
            if let Some(span) = span {
                if !allowed.contains(&key) {
                    return Err(fault(
                        key,
                        span,
                        format!("key `{key}` does not belong to a motion of type = \"{name}\""),
                        format!("a {name} motion takes {} (with type, duration, angles)", allowed.join(", ")),
                    ));
                }
            }
        }
        let dof = cx.dof();
        let mut samples_file = None;
        let spec = match kind.get_ref() {
            KindToml::ConstantAcceleration => {
                let state =
                    |pick: fn(&JointState) -> &Vec<f64>| cx.state.map_or_else(|| vec![0.0; dof], |s| pick(s).clone());
                let read = |key, v: &Option<Spanned<toml::Value>>, default: Vec<f64>| match v {
                    Some(v) => cx.vector(key, v, angle, None),
                    None => Ok(default),
                };
                MotionSpec::constant_acceleration(
                    read("q0", &self.q0, state(|s| &s.q))?,
                    read("qd0", &self.qd0, state(|s| &s.qd))?,
                    read("qdd", &self.qdd, state(|s| &s.qdd))?,
                )
                .map_err(|e| core_fault(&e, whole.clone()))?
            }
            KindToml::Cubic | KindToml::Quintic => {
                let interpolation =
                    if *kind.get_ref() == KindToml::Cubic { Interpolation::Cubic } else { Interpolation::Quintic };
                let (times, times_span, q, qd, qdd) = self.rows_in_time(&whole, name, cx, angle)?;
                MotionSpec::waypoints(interpolation, dof, times.clone(), q, qd, qdd).map_err(|e| {
                    let span = if matches!(e, MotionFault::Overflow(_)) { times_span } else { whole.clone() };
                    motion_fault(e, span, &times, cx.names, "waypoints")
                })?
            }
            KindToml::Samples if self.file.is_none() && (self.times.is_some() || self.q.is_some()) => {
                // Samples in the table itself, as a written robot keeps them.
                let (times, times_span, q, qd, qdd) = self.rows_in_time(&whole, name, cx, angle)?;
                MotionSpec::samples(dof, times.clone(), q, qd, qdd).map_err(|e| {
                    let span = if matches!(e, MotionFault::Overflow(_)) { times_span } else { whole.clone() };
                    motion_fault(e, span, &times, cx.names, "samples")
                })?
            }
            KindToml::Cartesian => self.read_cartesian(whole.clone(), cx, angle)?,
            KindToml::Samples => {
                let Some(file) = &self.file else {
                    return Err(fault(
                        "file",
                        whole,
                        "a samples motion needs `file`, or `times` and `q`".into(),
                        "file = \"samples.csv\", relative to this file, or times = [t0, t1, …] and q = [[…], …]",
                    ));
                };
                if let Some((key, v)) = [("times", &self.times), ("q", &self.q), ("qd", &self.qd), ("qdd", &self.qdd)]
                    .into_iter()
                    .find_map(|(key, v)| Some((key, v.as_ref()?)))
                {
                    return Err(fault(
                        key,
                        v.span(),
                        format!("key `{key}` beside `file`: a samples motion reads its samples from one place"),
                        "file = \"samples.csv\", or times = [t0, t1, …] and q = [[…], …] in this table",
                    ));
                }
                let help = "a CSV file of samples (.csv), in this file's folder or below";
                let refuse = |message: String| {
                    LoadError::new(ErrorKind::Io, message).with_span(file.span()).with_quantity("file").with_help(help)
                };
                let is_csv = Path::new(file.get_ref())
                    .extension()
                    .and_then(|e| e.to_str())
                    .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
                if !is_csv {
                    return Err(refuse(format!(
                        "motion file {} is not a .csv file: a samples motion reads a CSV of samples",
                        quote(file.get_ref())
                    )));
                }
                let path = confined(cx.dir.as_deref(), file.get_ref()).map_err(|refused| match refused {
                    Refused::Outside(p) => refuse(format!(
                        "motion file {} lies outside this file's folder: files a robot or motion file names are \
                         read from its folder and below only",
                        quote(&p.display().to_string())
                    )),
                    Refused::Missing(p) => {
                        refuse(format!("cannot read the motion file {}: no such file", quote(&p.display().to_string())))
                    }
                })?;
                // The error of the samples file itself carries its path, and no
                // location in this file; say which key named it.
                let text = read_text(&path, "samples file", MAX_CSV_BYTES).map_err(|e| {
                    let message = format!("motion file {}: {}", quote(file.get_ref()), e.message);
                    refuse(message)
                })?;
                let shown = cx.dir.as_ref().map_or_else(|| PathBuf::from(file.get_ref()), |d| d.join(file.get_ref()));
                let text: Arc<str> = Arc::from(text.as_str());
                let spec = csv_samples(&text, cx)
                    .map_err(|e| if e.has_source() { e } else { e.with_source(&text) }.with_path(&shown))?;
                samples_file = Some(path);
                spec
            }
        };
        let spec = match &self.payload {
            Some(events) => self.payload_events(spec, events, cx)?,
            None => spec,
        };
        Ok(LoadedMotion { spec, duration, samples_file })
    }

    /// `spec` carrying the loads of the `[[motion.payload]]` tables, each
    /// checked on the robot, their times in order.
    fn payload_events(
        &self,
        spec: MotionSpec,
        tables: &[Spanned<PayloadEventToml>],
        cx: &Context<'_>,
    ) -> Result<MotionSpec> {
        let help = "[[motion.payload]] from = t0, to = t1 (s; to the end if left out), mass = …, com = [x, y, z], \
                    inertia = […]: one table per load, in time order";
        let mut events = Vec::with_capacity(tables.len());
        for (k, table) in tables.iter().enumerate() {
            let t = table.get_ref();
            let located = |e| prefixed(e, &format!("motion payload {}", k + 1));
            let Some(from) = &t.from else {
                let message = format!("motion payload {} has no `from`: the time it is picked up", k + 1);
                return Err(fault("from", table.span(), message, help));
            };
            let to = t.to.as_ref().map_or(f64::INFINITY, |v| *v.get_ref());
            let payload = crate::toml_values::payload_link(&t.mass, &t.com, &t.inertia).map_err(located)?;
            let event = PayloadEvent { from: *from.get_ref(), to, payload };
            event.holder(&cx.robot.robot).map_err(|e| {
                fault("payload", table.span(), format!("motion payload {}: {}", k + 1, cx.robot.describe(&e)), help)
            })?;
            events.push(event);
        }
        spec.with_payloads(events).map_err(|e| {
            let (k, message) = match e {
                scara_core::Error::TimesNotIncreasing { index } => (
                    index / 2,
                    "its times are out of order: each load is picked up (from) before it is put down (to), and put \
                     down no later than the next is picked up"
                        .to_string(),
                ),
                e => (0, cx.robot.describe(&e)),
            };
            fault("payload", tables[k].span(), format!("motion payload {}: {message}", k + 1), help)
        })
    }
}

impl MotionToml {
    /// `times` and the rows of q (and of q̇, q̈ where given), one per time,
    /// of a motion of type `name` (cubic, quintic, samples in the table);
    /// with the span of `times`.
    #[allow(clippy::type_complexity)]
    fn rows_in_time(
        &self,
        whole: &Range<usize>,
        name: &str,
        cx: &Context<'_>,
        angle: f64,
    ) -> Result<(Vec<f64>, Range<usize>, Vec<f64>, Option<Vec<f64>>, Option<Vec<f64>>)> {
        let Some(times_value) = &self.times else {
            return Err(fault(
                "times",
                whole.clone(),
                format!("a {name} motion needs `times`"),
                "times = [t0, t1, …] in s",
            ));
        };
        let Some(q_value) = &self.q else {
            return Err(fault(
                "q",
                whole.clone(),
                format!("a {name} motion needs `q`"),
                "q = [[…], …], one row per time",
            ));
        };
        let times = times_list(times_value)?;
        check_times("times", times_value.span(), &times)?;
        let k = times.len();
        let q = cx.rows("q", q_value, k, angle)?;
        let qd = self.qd.as_ref().map(|v| cx.rows("qd", v, k, angle)).transpose()?;
        let qdd = self.qdd.as_ref().map(|v| cx.rows("qdd", v, k, angle)).transpose()?;
        Ok((times, times_value.span(), q, qd, qdd))
    }
}

fn times_list(value: &Spanned<toml::Value>) -> Result<Vec<f64>> {
    let help = "times = [t0, t1, …] in s, strictly increasing";
    let Some(items) = value.get_ref().as_array() else {
        return Err(fault(
            "times",
            value.span(),
            format!("motion times is {}, expected a list", value.get_ref().type_str()),
            help,
        ));
    };
    items
        .iter()
        .map(|v| {
            number(v).ok_or_else(|| {
                fault("times", value.span(), format!("motion times holds {}, not a number", v.type_str()), help)
            })
        })
        .collect()
}

/// The columns of a CSV of samples: `t`, every joint's q, and optionally
/// every joint's q̇ and q̈; or, under a header naming none of them, the same
/// by position.
const SAMPLES: Layout = Layout {
    what: "CSV",
    time: Need::Required,
    quantities: &[Quantity::required("q"), Quantity::optional("qd"), Quantity::optional("qdd")],
    positional: true,
    units: "s, rad or m, per s, per s²",
};

/// A CSV of samples, read as every CSV of joint columns is; the times
/// increase strictly, and there are at least two.
pub(crate) fn csv_samples(text: &str, cx: &Context<'_>) -> Result<MotionSpec> {
    let dof = cx.dof();
    let mut csv = JointCsv::new(text.as_bytes(), None, cx.names, SAMPLES)?;
    let (mut times, mut q, mut qd, mut qdd) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    // The line each sample starts on, for an error between two samples.
    let mut lines: Vec<usize> = Vec::new();
    while csv.next_row()? {
        let t = csv.time();
        if let Some(&before) = times.last() {
            if t <= before {
                let message = format!("time {t} s does not come after {before} s");
                return Err(csv.time_fault(message, "the times must increase strictly, row by row"));
            }
        }
        times.push(t);
        lines.push(csv.line());
        for (i, out) in [&mut q, &mut qd, &mut qdd].into_iter().enumerate() {
            out.extend_from_slice(csv.values(i).unwrap_or(&[]));
        }
    }
    if times.len() < 2 {
        return Err(LoadError::new(
            ErrorKind::Format,
            format!("the CSV has {} sample{}, expected at least 2", times.len(), plural(times.len())),
        )
        .with_span(0..0));
    }
    let has = |i: usize| csv.values(i).is_some();
    MotionSpec::samples(dof, times.clone(), q, has(1).then_some(qd), has(2).then_some(qdd)).map_err(|e| {
        // An overflow at the start of the later of its two samples' rows.
        let span = match e {
            MotionFault::Overflow(o) => lines.get(o.span.1).map_or(0..0, |&line| line_span(text, line)),
            MotionFault::Numbers(_) => 0..0,
        };
        motion_fault(e, span, &times, cx.names, "samples")
    })
}

/// The first cell of 1-based line `line` of `text`, as a byte range.
fn line_span(text: &str, line: usize) -> Range<usize> {
    let start: usize = text.split_inclusive('\n').take(line.saturating_sub(1)).map(str::len).sum();
    let rest = &text[start.min(text.len())..];
    let cell = rest.find([',', '\n', '\r']).unwrap_or(rest.len());
    start..start + cell.max(1)
}

pub(crate) fn context<'a>(robot: &'a LoadedRobot, kinds: &'a [JointType], dir: Option<PathBuf>) -> Context<'a> {
    Context { kinds, names: &robot.joint_names, angle: 1.0, state: robot.state.as_ref(), dir, robot }
}

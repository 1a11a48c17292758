//! `scara-cli excite`: an exciting motion for identification, written as a
//! motion file (`simulate --motion` reads it): quintic waypoints through a
//! Fourier series per joint whose base regressor is well conditioned.
//!
//! The motion file is TOML by default (the keys of a `[motion]` table, the
//! series' coefficients in comments), a CSV of samples with `-f csv`, or a
//! JSON document of the series and its waypoints with `-f json`.

use std::fmt::Write;

use serde::Serialize;

use scara_core::Friction;
use scara_identify::{Excitation, ExcitationLimits, BASE_SEED};
use scara_io::{LoadedRobot, MotionNumbers};

use crate::args::ExciteArgs;
use crate::failure::Failure;
use crate::render::{csv_records, exact, short, Output, OutputFormat};
use crate::robot_input::load;

/// The smallest excursion, rad or m, a joint's excitation must be able to
/// make within its velocity and acceleration limits over one period: less
/// moves it by nothing a regressor can tell from rounding.
const LEAST_EXCURSION: f64 = 1e-9;

/// The excitation's waypoints: times and rows of dof numbers per time.
struct Waypoints<'a> {
    times: &'a [f64],
    q: &'a [f64],
    qd: &'a [f64],
    qdd: &'a [f64],
}

/// The comment lines that head a TOML or CSV motion file: what made it, and
/// the series, so that the file says what it holds.
fn heading(e: &Excitation, robot: &str, joints: &[String]) -> String {
    let mut text = String::new();
    let _ = writeln!(text, "# An exciting motion for identifying {robot}: scara-cli excite,");
    let _ = writeln!(
        text,
        "# period {} s, {} harmonics, condition number {:.6e}.",
        e.period, e.harmonics, e.condition_number
    );
    let _ = writeln!(text, "# Joints: {}. Radians (and metres).", joints.join(", "));
    let _ = writeln!(text, "# q_j(t) = q0_j + sum_k a_jk/(k w) sin(k w t) - b_jk/(k w) cos(k w t), w = 2 pi / period");
    for (j, joint) in joints.iter().enumerate().take(e.dof()) {
        let (a, b) = coefficients(e, j);
        let _ = writeln!(text, "# {}: q0 = {}, a = [{}], b = [{}]", joint, exact(e.offsets[j]), list(a), list(b));
    }
    text
}

/// Joint `j`'s sine and cosine coefficients.
fn coefficients(e: &Excitation, j: usize) -> (&[f64], &[f64]) {
    let h = e.harmonics;
    (&e.sine[j * h..(j + 1) * h], &e.cosine[j * h..(j + 1) * h])
}

fn list(v: &[f64]) -> String {
    v.iter().map(|x| exact(*x)).collect::<Vec<_>>().join(", ")
}

/// The TOML motion file: the keys of a `[motion]` table, quintic waypoints.
fn motion_toml(heading: &str, e: &Excitation, w: &Waypoints<'_>, dof: usize) -> String {
    let mut text = heading.to_string();
    let _ = writeln!(text, "type = \"quintic\"\nangles = \"rad\"\nduration = {}", exact(e.period));
    let _ = writeln!(text, "times = [{}]", list(w.times));
    for (key, values) in [("q", w.q), ("qd", w.qd), ("qdd", w.qdd)] {
        let _ = writeln!(text, "{key} = [");
        for row in rows(values, dof) {
            let _ = writeln!(text, "  [{}],", list(row));
        }
        let _ = writeln!(text, "]");
    }
    text
}

/// The CSV motion file: a header row `t, q_<joint>…, qd_<joint>…, qdd_<joint>…`, a sample per waypoint.
fn motion_csv(heading: &str, joints: &[String], w: &Waypoints<'_>, dof: usize) -> String {
    let header = std::iter::once("t".to_string())
        .chain(["q", "qd", "qdd"].iter().flat_map(|block| joints.iter().map(move |j| format!("{block}_{j}"))));
    let rows = w.times.iter().enumerate().map(|(k, t)| {
        let values = [w.q, w.qd, w.qdd].into_iter().flat_map(|block| &block[k * dof..(k + 1) * dof]);
        std::iter::once(exact(*t)).chain(values.map(|x| exact(*x))).collect::<Vec<_>>()
    });
    heading.to_string() + &csv_records(std::iter::once(header.collect::<Vec<_>>()).chain(rows))
}

/// The JSON document of `-f json`: the series and the waypoints it passes through.
#[derive(Serialize)]
struct ExcitationJson<'a> {
    robot: &'a str,
    period: f64,
    harmonics: usize,
    condition_number: f64,
    base_parameters: usize,
    joints: Vec<JointSeries<'a>>,
    motion: MotionJson<'a>,
}

#[derive(Serialize)]
struct JointSeries<'a> {
    name: &'a str,
    q0: f64,
    a: &'a [f64],
    b: &'a [f64],
}

/// The motion as a TOML motion file has it; the rows are one per time, one number per joint.
#[derive(Serialize)]
struct MotionJson<'a> {
    r#type: &'static str,
    duration: f64,
    times: &'a [f64],
    q: Vec<&'a [f64]>,
    qd: Vec<&'a [f64]>,
    qdd: Vec<&'a [f64]>,
}

/// `values` as rows of `dof` numbers.
fn rows(values: &[f64], dof: usize) -> Vec<&[f64]> {
    values.chunks_exact(dof.max(1)).collect()
}

fn motion_json(loaded: &LoadedRobot, e: &Excitation, base_parameters: usize, w: &Waypoints<'_>, dof: usize) -> String {
    let doc = ExcitationJson {
        robot: &loaded.name,
        period: e.period,
        harmonics: e.harmonics,
        condition_number: e.condition_number,
        base_parameters,
        joints: (0..dof)
            .map(|j| {
                let (a, b) = coefficients(e, j);
                JointSeries { name: &loaded.joint_names[j], q0: e.offsets[j], a, b }
            })
            .collect(),
        motion: MotionJson {
            r#type: "quintic",
            duration: e.period,
            times: w.times,
            q: rows(w.q, dof),
            qd: rows(w.qd, dof),
            qdd: rows(w.qdd, dof),
        },
    };
    let mut text = serde_json::to_string_pretty(&doc).unwrap_or_else(|_| "null".into());
    text.push('\n');
    text
}

/// Refuses a flag's number that is not positive and finite.
fn positive(flag: &str, value: f64, unit: &str) -> Result<(), Failure> {
    if value.is_finite() && value > 0.0 {
        return Ok(());
    }
    Err(Failure::Usage(format!("{flag} is {}: expected a positive number of {unit}", short(value))))
}

/// Refuses a period too short for any joint to move within its limits: the
/// largest excursion is v/ω within the velocity limit v and a/ω² within the
/// acceleration limit a, ω = 2π/period.
fn period_long_enough(loaded: &LoadedRobot, limits: &ExcitationLimits, period: f64) -> Result<(), Failure> {
    let w = 2.0 * std::f64::consts::PI / period;
    for (j, name) in loaded.joint_names.iter().enumerate() {
        let reach = (limits.velocity[j] / w).min(limits.acceleration[j] / (w * w));
        // NaN (no limit at all) fails too.
        if reach.partial_cmp(&LEAST_EXCURSION).is_none_or(|o| o.is_lt()) {
            let unit = crate::joints::position_unit(loaded.robot.joints()[j].kind);
            return Err(Failure::Usage(format!(
                "--period {} s is too short: within its velocity limit {} {unit}/s and acceleration limit {} {unit}/s², \
                 joint \"{}\" moves at most {} {unit} in a period, too little to excite anything; lengthen --period (or raise \
                 --max-acceleration)",
                short(period),
                short(limits.velocity[j]),
                short(limits.acceleration[j]),
                scara_io::escape_controls(name),
                short(reach)
            )));
        }
    }
    Ok(())
}

pub fn run(args: &ExciteArgs, format: Option<OutputFormat>) -> Result<Output, Failure> {
    if format == Some(OutputFormat::Table) {
        return Err(Failure::Usage(
            "excite writes a motion file: TOML (the default), CSV (-f csv) or JSON (-f json); -f table does not apply"
                .into(),
        ));
    }
    positive("--period", args.period, "seconds")?;
    positive("--step", args.step, "seconds")?;
    if let Some(a) = args.max_acceleration {
        positive("--max-acceleration", a, "rad/s² (or m/s²)")?;
    }
    let loaded = load(&args.robot)?;
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let mut limits = ExcitationLimits::of(&loaded.robot);
    if let Some(a) = args.max_acceleration {
        limits.acceleration = vec![a; loaded.robot.dof()];
    }
    period_long_enough(&loaded, &limits, args.period)?;
    let fail = |e: scara_identify::IdentifyError| Failure::Usage(e.to_string());
    let base = scara_identify::base_parameters(&loaded.robot, friction, BASE_SEED).map_err(fail)?;
    let e = scara_identify::excitation(
        &loaded.robot,
        &base,
        args.period,
        args.harmonics,
        args.seed,
        &limits,
        args.evaluations.max(1),
    )
    .map_err(fail)?;
    let motion = e.motion(args.step).map_err(|err| match err {
        scara_identify::IdentifyError::Core(core) => Failure::Usage(format!(
            "--step {} s over --period {} s puts the waypoints too close: {}; lengthen --step or --period",
            short(args.step),
            short(args.period),
            loaded.describe(&core)
        )),
        other => fail(other),
    })?;
    let MotionNumbers::Waypoints { times, q, qd, qdd, .. } = motion.numbers() else {
        return Err(Failure::Usage("internal: the excitation is not waypoints".to_string()));
    };
    let waypoints = Waypoints { times, q, qd, qdd };
    let dof = e.dof();
    let heading = heading(&e, &loaded.name, &loaded.joint_names);
    let text = match format {
        Some(OutputFormat::Json) => motion_json(&loaded, &e, base.len(), &waypoints, dof),
        Some(OutputFormat::Csv) => motion_csv(&heading, &loaded.joint_names, &waypoints, dof),
        _ => motion_toml(&heading, &e, &waypoints, dof),
    };
    let note = format!(
        "excitation of {} base parameters: condition number {:.4e} over one period of {} s",
        base.len(),
        e.condition_number,
        e.period
    );
    Ok(Output::new(text, loaded.warnings.clone(), vec![note]))
}

//! `scara-cli simulate --report`: what each joint's motor must deliver over
//! a run (peak and RMS torque, peak speed and power) against the joint's
//! limits, computed by [`scara_run::RunSummary`] and presented here.

use serde::Serialize;

use scara_core::JointType;
use scara_run::{JointSummary, RunSummary};

use crate::joints::effort_unit;
use crate::render::{short, Cell, Report, Table, Text};

/// The per-joint summary of a run, and what it was a run of.
#[derive(Serialize)]
pub struct SizingReport {
    robot: String,
    run: String,
    units: Vec<&'static str>,
    velocity_units: Vec<&'static str>,
    #[serde(flatten)]
    summary: RunSummary,
    exceeded: bool,
    warnings: Vec<String>,
    notes: Vec<String>,
}

impl SizingReport {
    /// The report of `summary`, a run of `robot` described by `run`; a limit exceeded is also a warning.
    pub fn new(
        robot: String,
        run: String,
        kinds: &[JointType],
        summary: RunSummary,
        mut warnings: Vec<String>,
        notes: Vec<String>,
    ) -> Self {
        let units: Vec<&'static str> = kinds.iter().map(|k| effort_unit(*k)).collect();
        let velocity_units = kinds.iter().map(|k| velocity_unit(*k)).collect();
        for (j, unit) in summary.joints.iter().zip(&units) {
            warnings.extend(exceeded_warnings(j, unit));
        }
        SizingReport { robot, run, units, velocity_units, exceeded: summary.exceeded(), summary, warnings, notes }
    }

    /// The table: one row per joint; shares in percent for people, as fractions for programs.
    fn table(&self, percent: bool) -> Table {
        let mut table = Table::new([
            "joint",
            "peak |tau|",
            "rms tau",
            "unit",
            "peak |qd|",
            "unit",
            "peak power (W)",
            "effort limit",
            "effort share",
            "velocity limit",
            "velocity share",
            "exceeded",
        ]);
        let share = |s: Option<f64>| -> Cell {
            match s {
                Some(s) if percent => percent_of(s, 1).into(),
                Some(s) => s.into(),
                None => "".into(),
            }
        };
        let limit = |l: Option<f64>| l.map_or(Cell::from(""), Cell::from);
        for ((j, unit), velocity_unit) in self.summary.joints.iter().zip(&self.units).zip(&self.velocity_units) {
            let exceeded = match (j.effort_exceeded, j.velocity_exceeded) {
                (true, true) => "effort, velocity",
                (true, false) => "effort",
                (false, true) => "velocity",
                (false, false) => "",
            };
            table.row(vec![
                j.joint.as_str().into(),
                j.peak_effort.into(),
                j.rms_effort.into(),
                (*unit).into(),
                j.peak_velocity.into(),
                (*velocity_unit).into(),
                j.peak_power.into(),
                limit(j.effort_limit),
                share(j.effort_share),
                limit(j.velocity_limit),
                share(j.velocity_share),
                exceeded.into(),
            ]);
        }
        table
    }
}

fn velocity_unit(kind: JointType) -> &'static str {
    crate::joints::unit(scara_core::Quantity::Velocity, kind)
}

/// A share as a percentage, to `decimals` decimals; with an exponent from
/// 10⁶ % on, and past the largest number (a limit so small, such as a
/// subnormal, that the share overflows) as what it is, not "inf %".
fn percent_of(share: f64, decimals: usize) -> String {
    let p = 100.0 * share;
    if p.is_nan() {
        "NaN %".to_string()
    } else if !p.is_finite() {
        "more than 1e308 %".to_string()
    } else if p.abs() >= 1e6 {
        format!("{p:.3e} %")
    } else {
        format!("{p:.decimals$} %")
    }
}

/// A sentence for each limit a joint's peak goes beyond.
fn exceeded_warnings(j: &JointSummary, unit: &str) -> Vec<String> {
    let name = scara_io::escape_controls(&j.joint).into_owned();
    let mut out = Vec::new();
    if let (true, Some(limit)) = (j.effort_exceeded, j.effort_limit) {
        out.push(format!(
            "joint \"{name}\": peak |τ| {} {unit} is {} of its effort limit {} {unit}",
            short(j.peak_effort),
            percent_of(j.peak_effort / limit, 0),
            short(limit)
        ));
    }
    if let (true, Some(limit)) = (j.velocity_exceeded, j.velocity_limit) {
        out.push(format!(
            "joint \"{name}\": peak |q̇| {} is {} of its velocity limit {}",
            short(j.peak_velocity),
            percent_of(j.peak_velocity / limit, 0),
            short(limit)
        ));
    }
    out
}

impl Report for SizingReport {
    fn text(&self) -> Text {
        let mut text = Text::default();
        text.line(format!("robot: {} — {}", self.robot, self.run));
        text.table(self.table(true));
        if self.exceeded {
            text.line("limits exceeded: see the warnings");
        }
        text
    }

    fn csv(&self) -> Table {
        self.table(false)
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn notes(&self) -> &[String] {
        &self.notes
    }
}

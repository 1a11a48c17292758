//! `scara-cli simulate --report`: what each joint's motor must deliver over
//! a run (peak and RMS torque, peak speed, power and energy), the motor side
//! through the gear ratio, against the joint's limits and the motor's
//! envelope, computed by [`scara_run::RunSummary`] and presented here.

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

    /// The joint side, one row per joint (and in text the robot's total);
    /// shares in percent for people, as fractions for programs.
    fn joint_table(&self, percent: bool) -> Table {
        let mut table = Table::new(JOINT_COLUMNS);
        for ((j, unit), velocity_unit) in self.summary.joints.iter().zip(&self.units).zip(&self.velocity_units) {
            table.row(joint_cells(j, unit, velocity_unit, percent));
        }
        if percent {
            let t = &self.summary.total;
            let mut cells: Vec<Cell> = vec!["(robot)".into()];
            cells.extend(std::iter::repeat_with(|| Cell::from("")).take(5));
            cells.extend([t.peak_power, t.mean_power, t.rms_power, t.energy, t.regenerated_energy].map(Cell::from));
            table.row(cells);
        }
        table
    }

    /// The motor side of the joints with a drive, one row each.
    fn motor_table(&self) -> Table {
        let mut table = Table::new(MOTOR_COLUMNS);
        for j in self.summary.joints.iter().filter(|j| j.gear_ratio.is_some()) {
            let mut cells: Vec<Cell> = vec![j.joint.as_str().into()];
            cells.extend(motor_cells(j, true));
            table.row(cells);
        }
        table
    }

    /// Every column of both sides, one row per joint (the motor side empty without a drive).
    fn csv_table(&self) -> Table {
        let mut table = Table::new(JOINT_COLUMNS.iter().chain(&MOTOR_COLUMNS[1..]).copied());
        for ((j, unit), velocity_unit) in self.summary.joints.iter().zip(&self.units).zip(&self.velocity_units) {
            let mut cells = joint_cells(j, unit, velocity_unit, false);
            cells.extend(motor_cells(j, false));
            table.row(cells);
        }
        table
    }
}

/// The joint side's columns.
const JOINT_COLUMNS: [&str; 16] = [
    "joint",
    "peak |tau|",
    "rms tau",
    "unit",
    "peak |qd|",
    "unit",
    "peak power (W)",
    "mean power (W)",
    "rms power (W)",
    "energy (J)",
    "regenerated (J)",
    "effort limit",
    "effort share",
    "velocity limit",
    "velocity share",
    "exceeded",
];

/// The motor side's columns, the joint first.
const MOTOR_COLUMNS: [&str; 13] = [
    "joint",
    "gear ratio",
    "peak |tau_m| (N·m)",
    "rms tau_m (N·m)",
    "peak |w_m| (rad/s)",
    "rms w_m (rad/s)",
    "rated torque",
    "rated share",
    "peak torque",
    "peak share",
    "max speed",
    "speed share",
    "motor exceeded",
];

/// A share as a cell: in percent for people, a fraction for programs, empty for none.
fn share(s: Option<f64>, percent: bool) -> Cell {
    match s {
        Some(s) if percent => percent_of(s, 1).into(),
        Some(s) => s.into(),
        None => "".into(),
    }
}

/// A value as a cell, empty for none.
fn optional(x: Option<f64>) -> Cell {
    x.map_or(Cell::from(""), Cell::from)
}

/// The names of the flags that are set, comma-separated.
fn flagged(flags: &[(bool, &str)]) -> Cell {
    flags.iter().filter(|(set, _)| *set).map(|(_, name)| *name).collect::<Vec<_>>().join(", ").into()
}

/// A joint's row of [`JOINT_COLUMNS`].
fn joint_cells(j: &JointSummary, unit: &str, velocity_unit: &str, percent: bool) -> Vec<Cell> {
    vec![
        j.joint.as_str().into(),
        j.peak_effort.into(),
        j.rms_effort.into(),
        unit.into(),
        j.peak_velocity.into(),
        velocity_unit.into(),
        j.peak_power.into(),
        j.mean_power.into(),
        j.rms_power.into(),
        j.energy.into(),
        j.regenerated_energy.into(),
        optional(j.effort_limit),
        share(j.effort_share, percent),
        optional(j.velocity_limit),
        share(j.velocity_share, percent),
        flagged(&[(j.effort_exceeded, "effort"), (j.velocity_exceeded, "velocity")]),
    ]
}

/// A joint's row of [`MOTOR_COLUMNS`] past the joint's name: empty cells without a drive.
fn motor_cells(j: &JointSummary, percent: bool) -> Vec<Cell> {
    let exceeded = [
        (j.rated_torque_exceeded, "rated torque"),
        (j.peak_torque_exceeded, "peak torque"),
        (j.max_speed_exceeded, "max speed"),
    ];
    vec![
        optional(j.gear_ratio),
        optional(j.peak_motor_torque),
        optional(j.rms_motor_torque),
        optional(j.peak_motor_speed),
        optional(j.rms_motor_speed),
        optional(j.motor_rated_torque),
        share(j.rated_torque_share, percent),
        optional(j.motor_peak_torque),
        share(j.peak_torque_share, percent),
        optional(j.motor_max_speed),
        share(j.max_speed_share, percent),
        flagged(&exceeded),
    ]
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
    let motor = [
        (j.rated_torque_exceeded, "RMS motor torque", j.rms_motor_torque, j.motor_rated_torque, "rated torque", "N·m"),
        (j.peak_torque_exceeded, "peak motor torque", j.peak_motor_torque, j.motor_peak_torque, "peak torque", "N·m"),
        (j.max_speed_exceeded, "peak motor speed", j.peak_motor_speed, j.motor_max_speed, "maximum speed", "rad/s"),
    ];
    for (exceeded, what, value, limit, of, unit) in motor {
        if let (true, Some(value), Some(limit)) = (exceeded, value, limit) {
            out.push(format!(
                "joint \"{name}\": {what} {} {unit} is {} of its motor's {of} {} {unit}",
                short(value),
                percent_of(value / limit, 0),
                short(limit)
            ));
        }
    }
    out
}

impl Report for SizingReport {
    fn text(&self) -> Text {
        let mut text = Text::default();
        text.line(format!("robot: {} — {}", self.robot, self.run));
        text.table(self.joint_table(true));
        if self.summary.joints.iter().any(|j| j.gear_ratio.is_some()) {
            text.line("motor side (tau_m = tau / G, w_m = G · qd):");
            text.table(self.motor_table());
        }
        if self.exceeded {
            text.line("limits exceeded: see the warnings");
        }
        text
    }

    fn csv(&self) -> Table {
        self.csv_table()
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn notes(&self) -> &[String] {
        &self.notes
    }
}

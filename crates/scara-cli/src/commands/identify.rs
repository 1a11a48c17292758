//! `scara-cli identify ROBOT DATA.csv`: the base parameters of a robot from
//! measured joint torques along a motion, with their standard deviations and
//! the fit's quality; `-o robot.toml` writes the identified robot file (a
//! physically consistent robot nearest the file's, reproducing them).
//!
//! DATA.csv has a header row naming its columns: `t`, then per joint
//! `q_<joint>` and `tau_<joint>` (or `rnea_<joint>`, as `simulate -f csv`
//! writes them), and optionally `qd_<joint>` and
//! `qdd_<joint>` (SI units). Without q̇ and q̈ the positions are filtered
//! (zero-phase Butterworth at `--cutoff`) and differentiated.

use std::io::Write;
use std::path::Path;

use serde::Serialize;

use scara_core::Friction;
use scara_identify::{Data, Weights, BASE_SEED};
use scara_io::LoadedRobot;

use crate::args::IdentifyArgs;
use crate::failure::{printable_path, Failure};
use crate::render::{emit, fixed, Cell, Output, OutputFormat, Report, Table, Text};
use crate::robot_input::load;

/// One base parameter's estimate.
#[derive(Serialize)]
struct Estimate {
    name: String,
    estimate: f64,
    std_dev: f64,
    /// The standard deviation in % of |estimate|.
    relative_std_dev: f64,
    /// The robot file's value.
    prior: f64,
}

/// One joint's fit.
#[derive(Serialize)]
struct JointFit {
    name: String,
    residual_rms: f64,
    weight: f64,
}

/// The identification of a robot from a recording.
#[derive(Serialize)]
pub struct IdentifyReport {
    robot: String,
    data: String,
    samples: usize,
    friction: bool,
    weighting: &'static str,
    condition_number: f64,
    base_parameters: Vec<Estimate>,
    joints: Vec<JointFit>,
    warnings: Vec<String>,
}

impl IdentifyReport {
    /// The base parameters, a row each: name, estimate, std dev, std dev %, prior; under `header`.
    fn parameter_table(&self, header: [&str; 5]) -> Table {
        let mut table = Table::new(header);
        for e in &self.base_parameters {
            table.row(vec![
                Cell::Text(e.name.clone()),
                Cell::Number(e.estimate),
                Cell::Number(e.std_dev),
                Cell::Number(e.relative_std_dev),
                Cell::Number(e.prior),
            ]);
        }
        table
    }
}

impl Report for IdentifyReport {
    fn text(&self) -> Text {
        let mut text = Text::default();
        text.line(format!(
            "robot: {} — identified from {} ({} samples, {}, friction {}), condition number {}",
            self.robot,
            self.data,
            self.samples,
            self.weighting,
            if self.friction { "included" } else { "excluded" },
            fixed(self.condition_number)
        ));
        text.table(self.parameter_table(["base parameter", "estimate", "std dev", "std dev %", "robot file"]));
        let mut joints = Table::new(["joint", "residual RMS", "weight"]);
        for j in &self.joints {
            joints.row(vec![Cell::Text(j.name.clone()), Cell::Number(j.residual_rms), Cell::Number(j.weight)]);
        }
        text.table(joints);
        text
    }

    fn csv(&self) -> Table {
        self.parameter_table(["base_parameter", "estimate", "std_dev", "relative_std_dev_percent", "prior"])
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

pub fn run(args: &IdentifyArgs, to: Option<&Path>, format: OutputFormat) -> Result<Output, (Failure, Option<Output>)> {
    let (report, robot_toml) = identify(args, to.is_some()).map_err(|f| (f, None))?;
    match to {
        None => emit(Ok(report), format),
        Some(_) => {
            // The robot file is the data output; the report goes to stdout beside it.
            let shown = emit(Ok(report), format)?;
            let mut stdout = std::io::stdout().lock();
            let _ = stdout.write_all(shown.stdout.as_bytes());
            Ok(Output::new(robot_toml, shown.warnings, shown.notes))
        }
    }
}

/// The report, and with `write_robot` the identified robot file's text.
fn identify(args: &IdentifyArgs, write_robot: bool) -> Result<(IdentifyReport, String), Failure> {
    let loaded = load(&args.robot)?;
    let dof = loaded.robot.dof();
    let recording = scara_io::read_recording(&args.data, &loaded)?;
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let fail = |e: scara_identify::IdentifyError| Failure::Usage(format!("{}: {e}", printable_path(&args.data)));
    let base = scara_identify::base_parameters(&loaded.robot, friction, BASE_SEED).map_err(fail)?;
    let mut warnings = loaded.warnings.clone();
    let (q, qd, qdd, tau) = match (recording.qd, recording.qdd) {
        (Some(qd), Some(qdd)) => (recording.q, qd, qdd, recording.tau),
        _ => {
            let (q, qd, qdd) =
                scara_identify::derivatives(&recording.t, &recording.q, dof, args.cutoff).map_err(fail)?;
            let h = (recording.t[recording.t.len() - 1] - recording.t[0]) / (recording.t.len() - 1) as f64;
            let cut = scara_identify::trim(recording.t.len(), args.cutoff, 1.0 / h);
            let keep = cut * dof..(recording.t.len() - cut) * dof;
            warnings.push(format!(
                "q̇ and q̈ from q filtered at {} Hz (zero-phase Butterworth) and differentiated; {cut} samples dropped at each end",
                args.cutoff
            ));
            (
                q[keep.clone()].to_vec(),
                qd[keep.clone()].to_vec(),
                qdd[keep.clone()].to_vec(),
                recording.tau[keep].to_vec(),
            )
        }
    };
    let weights = if args.ols { Weights::None } else { Weights::Auto };
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    let fit = scara_identify::identify(&loaded.robot, &base, &data, &weights, &loaded.joint_names).map_err(fail)?;
    let robot_toml = if write_robot {
        let pi =
            scara_identify::consistent_parameters(&loaded.robot, &base, &fit.estimates, &fit.std_devs).map_err(fail)?;
        let robot = scara_identify::robot_with_parameters(&loaded.robot, friction, &pi).map_err(fail)?;
        let identified = LoadedRobot { robot, name: format!("{} (identified)", loaded.name), ..loaded.clone() };
        scara_io::to_toml(&identified)
    } else {
        String::new()
    };
    let report = IdentifyReport {
        robot: loaded.name.clone(),
        data: printable_path(&args.data),
        samples: fit.samples,
        friction: !args.no_friction,
        weighting: if args.ols { "ordinary least squares" } else { "weighted least squares" },
        condition_number: fit.condition_number,
        base_parameters: (0..base.len())
            .map(|k| Estimate {
                name: base.names[k].clone(),
                estimate: fit.estimates[k],
                std_dev: fit.std_devs[k],
                relative_std_dev: 100.0 * fit.std_devs[k] / fit.estimates[k].abs().max(1e-300),
                prior: base.values[k],
            })
            .collect(),
        joints: (0..dof)
            .map(|j| JointFit {
                name: loaded.joint_names[j].clone(),
                residual_rms: fit.residual_rms[j],
                weight: fit.weights[j],
            })
            .collect(),
        warnings,
    };
    Ok((report, robot_toml))
}

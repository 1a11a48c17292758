//! `scara-cli identify ROBOT DATA.csv`: the base parameters of a robot from
//! measured joint torques along a motion, with their standard deviations and
//! the fit's quality; `-o robot.toml` (or `robot.urdf`) writes the
//! identified robot file (a physically consistent robot nearest the file's,
//! reproducing them); `--validate OTHER.csv` predicts a second recording.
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
    /// The RMS error of the torques predicted along the `--validate` recording.
    #[serde(skip_serializing_if = "Option::is_none")]
    validation_rms: Option<f64>,
}

/// The second recording predicted.
#[derive(Serialize)]
struct Validation {
    data: String,
    samples: usize,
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
    /// The standard parameters the torques do not determine alone.
    undetermined_parameters: Vec<String>,
    /// The base parameters the data excite weakly (see the warnings).
    weakly_identified: Vec<String>,
    joints: Vec<JointFit>,
    #[serde(skip_serializing_if = "Option::is_none")]
    validation: Option<Validation>,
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
        let mut joints = match &self.validation {
            None => Table::new(["joint", "residual RMS", "weight"]),
            Some(_) => Table::new(["joint", "residual RMS", "weight", "validation RMS"]),
        };
        for j in &self.joints {
            let mut row = vec![Cell::Text(j.name.clone()), Cell::Number(j.residual_rms), Cell::Number(j.weight)];
            row.extend(j.validation_rms.map(Cell::Number));
            joints.row(row);
        }
        text.table(joints);
        if let Some(v) = &self.validation {
            text.line(format!("validation: the torques of {} ({} samples) predicted", v.data, v.samples));
        }
        text
    }

    fn csv(&self) -> Table {
        self.parameter_table(["base_parameter", "estimate", "std_dev", "relative_std_dev_percent", "prior"])
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

/// The robot file formats `-o` writes, by its extension.
#[derive(Clone, Copy)]
enum RobotFormat {
    Toml,
    Urdf,
}

/// The format of `-o PATH`: `.toml` (or `-`, standard output) or `.urdf`;
/// another extension is refused before any work, not written as TOML.
fn robot_format(to: &Path) -> Result<RobotFormat, Failure> {
    if to == Path::new("-") {
        return Ok(RobotFormat::Toml);
    }
    match to.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("toml") => Ok(RobotFormat::Toml),
        Some("urdf") => Ok(RobotFormat::Urdf),
        _ => Err(Failure::Usage(format!(
            "-o {}: identify writes the identified robot file as .toml or .urdf; name the file so",
            printable_path(to)
        ))),
    }
}

pub fn run(args: &IdentifyArgs, to: Option<&Path>, format: OutputFormat) -> Result<Output, (Failure, Option<Output>)> {
    let written = to.map(robot_format).transpose().map_err(|f| (f, None))?;
    let (report, robot_toml) = identify(args, written).map_err(|f| (f, None))?;
    match to {
        None => emit(Ok(report), format),
        Some(to) => {
            // The robot file is the data output; the report goes beside it, to
            // standard error where the robot file takes standard output.
            let shown = emit(Ok(report), format)?;
            if to == Path::new("-") {
                let _ = std::io::stderr().lock().write_all(shown.stdout.as_bytes());
            } else {
                let _ = std::io::stdout().lock().write_all(shown.stdout.as_bytes());
            }
            Ok(Output::new(robot_toml, shown.warnings, shown.notes))
        }
    }
}

/// The motion and torques of a recording, q̇ and q̈ from filtered q where
/// it has none (the samples at the ends dropped, a warning saying so).
struct Prepared {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    tau: Vec<f64>,
}

impl Prepared {
    fn data(&self) -> Data<'_> {
        Data { q: &self.q, qd: &self.qd, qdd: &self.qdd, tau: &self.tau }
    }
}

fn prepare(path: &Path, loaded: &LoadedRobot, cutoff: f64, warnings: &mut Vec<String>) -> Result<Prepared, Failure> {
    let dof = loaded.robot.dof();
    let recording = scara_io::read_recording(path, loaded)?;
    let fail = |e: scara_identify::IdentifyError| Failure::Usage(format!("{}: {e}", printable_path(path)));
    Ok(match (recording.qd, recording.qdd) {
        (Some(qd), Some(qdd)) => Prepared { q: recording.q, qd, qdd, tau: recording.tau },
        _ => {
            let (q, qd, qdd) = scara_identify::derivatives(&recording.t, &recording.q, dof, cutoff).map_err(fail)?;
            let h = (recording.t[recording.t.len() - 1] - recording.t[0]) / (recording.t.len() - 1) as f64;
            let cut = scara_identify::trim(recording.t.len(), cutoff, 1.0 / h);
            let keep = cut * dof..(recording.t.len() - cut) * dof;
            warnings.push(format!(
                "{}: q̇ and q̈ from q filtered at {cutoff} Hz (zero-phase Butterworth) and differentiated; {cut} samples dropped at each end",
                printable_path(path)
            ));
            Prepared {
                q: q[keep.clone()].to_vec(),
                qd: qd[keep.clone()].to_vec(),
                qdd: qdd[keep.clone()].to_vec(),
                tau: recording.tau[keep].to_vec(),
            }
        }
    })
}

/// The report, and with `written` the identified robot file's text in that format.
fn identify(args: &IdentifyArgs, written: Option<RobotFormat>) -> Result<(IdentifyReport, String), Failure> {
    let loaded = load(&args.robot)?;
    let dof = loaded.robot.dof();
    let mut warnings = loaded.warnings.clone();
    let prepared = prepare(&args.data, &loaded, args.cutoff, &mut warnings)?;
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let fail = |e: scara_identify::IdentifyError| Failure::Usage(format!("{}: {e}", printable_path(&args.data)));
    let base = scara_identify::base_parameters(&loaded.robot, friction, BASE_SEED).map_err(fail)?;
    let weights = if args.ols { Weights::None } else { Weights::Auto };
    let fit = scara_identify::identify(&loaded.robot, &base, &prepared.data(), &weights, &loaded.joint_names)
        .map_err(fail)?;
    let standard = scara_identify::parameter_names(dof, friction);
    warnings.extend(fit.warnings(&base, &standard));
    let validation = match &args.validate {
        None => None,
        Some(path) => {
            let other = prepare(path, &loaded, args.cutoff, &mut warnings)?;
            let rms =
                scara_identify::validate(&loaded.robot, &base, &fit.estimates, &other.data(), &loaded.joint_names)
                    .map_err(|e| Failure::Usage(format!("{}: {e}", printable_path(path))))?;
            Some((Validation { data: printable_path(path), samples: other.q.len() / dof.max(1) }, rms))
        }
    };
    let robot_file = match written {
        None => String::new(),
        Some(format) => {
            let pi = scara_identify::consistent_parameters(&loaded.robot, &base, &fit.estimates, &fit.std_devs)
                .map_err(fail)?;
            let robot = scara_identify::robot_with_parameters(&loaded.robot, friction, &pi).map_err(fail)?;
            let identified = LoadedRobot { robot, name: format!("{} (identified)", loaded.name), ..loaded.clone() };
            let producer = format!("scara-cli identify from {}", printable_path(&args.data));
            match format {
                RobotFormat::Toml => scara_io::to_toml(&identified, &producer),
                RobotFormat::Urdf => {
                    let (text, lost) = scara_io::to_urdf(&identified, &producer);
                    warnings.extend(lost);
                    text
                }
            }
        }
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
        undetermined_parameters: base.undetermined().iter().map(|&c| standard[c].clone()).collect(),
        weakly_identified: fit.weakly_identified.iter().map(|&k| base.names[k].clone()).collect(),
        joints: (0..dof)
            .map(|j| JointFit {
                name: loaded.joint_names[j].clone(),
                residual_rms: fit.residual_rms[j],
                weight: fit.weights[j],
                validation_rms: validation.as_ref().map(|(_, rms)| rms[j]),
            })
            .collect(),
        validation: validation.map(|(v, _)| v),
        warnings,
    };
    Ok((report, robot_file))
}

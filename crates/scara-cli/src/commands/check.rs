//! `scara-cli check`: validates a robot file and checks its dynamics for
//! consistency at a spread of states.

use serde::Serialize;

use scara_core::nalgebra::DMatrix;
use scara_core::{
    check_finite_output, crba_into, lagrange_into, lagrange_mass_matrix, rnea_into, Friction, JointType, Quantity,
    State, Workspace,
};
use scara_io::{JointState, LoadedRobot};

use crate::args::CheckArgs;
use crate::cost::{lagrange_affordable, lagrange_left_out};
use crate::failure::Failure;
use crate::render::{fixed, Report, Table, Text};
use crate::robot_input::load_reported;

/// How far the dynamics may be from an identity, relative to their scale.
const TOLERANCE: f64 = 1e-8;

/// The file, the robot, and the identities its dynamics were checked against.
#[derive(Serialize)]
pub struct CheckReport {
    robot: String,
    file: String,
    /// Always true: a file that does not load has no report.
    valid: bool,
    passed: bool,
    dof: usize,
    revolute: usize,
    prismatic: usize,
    total_mass: f64,
    states_checked: usize,
    checks: Vec<Check>,
    warnings: Vec<String>,
    notes: Vec<String>,
    #[serde(skip)]
    source: &'static str,
    /// A state where the dynamics could not be computed, said in the robot's terms.
    #[serde(skip)]
    failure: Option<String>,
    #[serde(skip)]
    strict: bool,
}

#[derive(Serialize)]
struct Check {
    name: &'static str,
    passed: bool,
    value: f64,
}

/// A deterministic spread of test states: positions inside the limits where
/// they are finite, velocities and accelerations in [−1, 1].
fn test_states(loaded: &LoadedRobot, count: usize) -> Vec<JointState> {
    let mut seed = scara_identify::BASE_SEED;
    let mut next = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64) / ((1u64 << 53) as f64)
    };
    let mut states = Vec::new();
    for _ in 0..count {
        let mut s = JointState::default();
        for j in loaded.robot.joints() {
            let [lo, hi] = match j.limits.position {
                Some([lo, hi]) if lo.is_finite() && hi.is_finite() => [lo, hi],
                _ => [-std::f64::consts::PI, std::f64::consts::PI],
            };
            s.q.push(lo + (hi - lo) * next());
            s.qd.push(2.0 * next() - 1.0);
            s.qdd.push(2.0 * next() - 1.0);
        }
        states.push(s);
    }
    states
}

pub fn run(args: &CheckArgs, strict: bool) -> Result<CheckReport, Failure> {
    let loaded = load_reported(&args.robot)?;
    let robot = &loaded.robot;
    let mut warnings: Vec<String> = loaded.warnings.iter().chain(&loaded.physical_warnings).cloned().collect();
    let mut states = test_states(&loaded, 4);
    if let Some(s) = &loaded.state {
        states.insert(0, s.clone());
    }
    let mut ws = Workspace::new();
    let dof = robot.dof();
    // Euler-Lagrange twice per state (τ and D): within its budget, else RNEA and CRBA alone.
    let cross_check = lagrange_affordable(dof, 2 * states.len());
    let mut notes = Vec::new();
    if !cross_check {
        notes.push(lagrange_left_out(dof, 2 * states.len()));
    }
    let (mut rnea_lagrange, mut asymmetry, mut min_eigen) = (0.0f64, 0.0f64, f64::INFINITY);
    let mut failure = None;
    for s in &states {
        let mut a = vec![0.0; dof];
        let mut b = vec![0.0; dof];
        let run = (|| {
            rnea_into(robot, &mut ws, &State::new(&s.q, &s.qd), &s.qdd, Friction::Included, &mut a)?;
            check_finite_output(Quantity::Torque, &a, dof)?;
            let d = if cross_check {
                lagrange_into(robot, &mut ws, &State::new(&s.q, &s.qd), &s.qdd, Friction::Included, &mut b)?;
                check_finite_output(Quantity::Torque, &b, dof)?;
                lagrange_mass_matrix(robot, &s.q)?
            } else {
                b.copy_from_slice(&a);
                let mut d = DMatrix::zeros(dof, dof);
                crba_into(robot, &mut ws, &s.q, d.as_view_mut())?;
                d
            };
            check_finite_output(Quantity::MassMatrix, d.as_slice(), dof)?;
            Ok::<_, scara_core::Error>(d)
        })();
        let d = match run {
            Ok(d) => d,
            Err(e) => {
                let q: Vec<String> = s.q.iter().map(|x| fixed(*x)).collect();
                failure = Some(format!("at the test state q = [{}]: {}", q.join(", "), loaded.describe(&e)));
                break;
            }
        };
        let scale = 1.0 + a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        rnea_lagrange = rnea_lagrange.max(a.iter().zip(&b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale);
        let dscale = 1.0 + d.amax();
        asymmetry = asymmetry.max((&d - d.transpose()).amax() / dscale);
        let eig = d.clone().symmetric_eigen();
        min_eigen = min_eigen.min(eig.eigenvalues.min() / dscale);
    }
    let mut checks = vec![
        Check { name: "RNEA = Euler-Lagrange", passed: rnea_lagrange <= TOLERANCE, value: rnea_lagrange },
        Check { name: "mass matrix symmetric", passed: asymmetry <= TOLERANCE, value: asymmetry },
        Check { name: "mass matrix positive semi-definite", passed: min_eigen >= -TOLERANCE, value: min_eigen },
    ];
    if !cross_check {
        checks.remove(0);
    }
    if failure.is_some() {
        // The dynamics could not be computed at every state: no identity was checked.
        checks.clear();
    }
    if min_eigen.abs() <= TOLERANCE {
        warnings.push(
            "the mass matrix is singular at some states (a joint moves no mass and has no armature): \
             forward dynamics is not defined there"
                .into(),
        );
    }
    let revolute = robot.joints().iter().filter(|j| j.kind == JointType::Revolute).count();
    Ok(CheckReport {
        robot: loaded.name.clone(),
        file: crate::failure::printable_path(&args.robot),
        valid: true,
        passed: failure.is_none() && checks.iter().all(|c| c.passed),
        dof: robot.dof(),
        revolute,
        prismatic: robot.dof() - revolute,
        total_mass: robot.joints().iter().map(|j| j.link.mass).sum(),
        states_checked: states.len(),
        checks,
        warnings,
        notes,
        source: loaded.format.name(),
        failure,
        strict,
    })
}

impl Report for CheckReport {
    fn text(&self) -> Text {
        let mut table = Table::new(["check", "result", "value"]);
        for c in &self.checks {
            table.row(vec![
                c.name.into(),
                if c.passed { "pass" } else { "FAIL" }.into(),
                format!("{:.3e}", c.value).into(),
            ]);
        }
        let mut text = Text::default();
        text.line(format!(
            "{}: robot \"{}\" ({}), {} joints ({} revolute, {} prismatic), moving mass {} kg",
            self.file,
            self.robot,
            self.source,
            self.dof,
            self.revolute,
            self.prismatic,
            fixed(self.total_mass)
        ));
        match &self.failure {
            Some(f) => text.line(format!("not checked: {f}")),
            None => {
                text.line(format!("checked at {} states:", self.states_checked));
                text.table(table);
            }
        }
        text.line(if self.passed { "ok" } else { "FAILED" });
        text
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn notes(&self) -> &[String] {
        &self.notes
    }

    fn verdict(&self) -> Result<(), Failure> {
        // Numbers that overflow at a test state are the file's, bad input as for `torques`, not a check that failed.
        if let Some(f) = &self.failure {
            return Err(Failure::Usage(f.clone()));
        }
        if !self.passed {
            return Err(Failure::CheckFailed("the dynamics are not consistent (see the table)".into()));
        }
        if self.strict && !self.warnings.is_empty() {
            return Err(Failure::CheckFailed("warnings with --strict".into()));
        }
        Ok(())
    }
}

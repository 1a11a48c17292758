//! `scara-cli terms`: the terms of τ = D(q) q̈ + h(q, q̇) + g(q) and the
//! Coriolis matrix C(q, q̇), each with the method that made it.

use serde::Serialize;

use scara_core::nalgebra::DMatrix;
use scara_core::{
    coriolis_matrix, crba_into, gravity_torques, lagrange_mass_matrix, velocity_terms, Quantity, State, Workspace,
};

use crate::args::{MassMatrixMethod, TermsArgs};
use crate::cost::{lagrange_affordable, lagrange_refused};
use crate::failure::{core_failure, finite, Failure};
use crate::render::{rows, Report, Table, Text};
use crate::robot_input::{load, vector};

/// The Euler-Lagrange terms at one state.
#[derive(Serialize)]
pub struct TermsReport {
    robot: String,
    joints: Vec<String>,
    q: Vec<f64>,
    qd: Vec<f64>,
    methods: Methods,
    /// D(q).
    mass_matrix: Vec<Vec<f64>>,
    /// h(q, q̇), gravity not included.
    velocity_terms: Vec<f64>,
    /// g(q).
    gravity_torques: Vec<f64>,
    /// C(q, q̇), Christoffel form: C q̇ = h.
    coriolis_matrix: Vec<Vec<f64>>,
    warnings: Vec<String>,
}

/// The algorithm that made each term, as JSON names it.
#[derive(Serialize)]
struct Methods {
    mass_matrix: &'static str,
    velocity_terms: &'static str,
    gravity_torques: &'static str,
    coriolis_matrix: &'static str,
}

pub fn run(args: &TermsArgs) -> Result<TermsReport, Failure> {
    let loaded = load(&args.robot)?;
    let mut warnings = loaded.warnings.clone();
    let q = vector(&loaded, "q", &args.state.q, args.state.deg, &mut warnings)?;
    let qd = vector(&loaded, "qd", &args.state.qd, args.state.deg, &mut warnings)?;
    let robot = &loaded.robot;
    if !lagrange_affordable(robot.dof(), 1) {
        return Err(Failure::Usage(lagrange_refused("terms (h, g and C are Euler-Lagrange's)", robot.dof())));
    }
    let (d, d_method) = match args.method {
        MassMatrixMethod::Crba => {
            let mut d = DMatrix::zeros(robot.dof(), robot.dof());
            crba_into(robot, &mut Workspace::new(), &q, d.as_view_mut()).map_err(core_failure(&loaded))?;
            (d, "crba")
        }
        MassMatrixMethod::Lagrange => (lagrange_mass_matrix(robot, &q).map_err(core_failure(&loaded))?, "lagrange"),
    };
    let velocity_terms = velocity_terms(robot, &State::new(&q, &qd)).map_err(core_failure(&loaded))?;
    let gravity_torques = gravity_torques(robot, &q).map_err(core_failure(&loaded))?;
    let coriolis = coriolis_matrix(robot, &State::new(&q, &qd)).map_err(core_failure(&loaded))?;
    // Column-major n × n: entry k is row k mod n, the joint of the row.
    finite(&loaded, Quantity::MassMatrix, d.as_slice())?;
    finite(&loaded, Quantity::VelocityTerms, &velocity_terms)?;
    finite(&loaded, Quantity::GravityTorques, &gravity_torques)?;
    finite(&loaded, Quantity::CoriolisMatrix, coriolis.as_slice())?;
    Ok(TermsReport {
        robot: loaded.name,
        joints: loaded.joint_names,
        q,
        qd,
        methods: Methods {
            mass_matrix: d_method,
            velocity_terms: "lagrange",
            gravity_torques: "lagrange",
            coriolis_matrix: "lagrange",
        },
        mass_matrix: rows(&d),
        velocity_terms,
        gravity_torques,
        coriolis_matrix: rows(&coriolis),
        warnings,
    })
}

/// A method's name for people.
fn method_text(name: &str) -> &'static str {
    match name {
        "crba" => "composite rigid body (CRBA)",
        _ => "Euler-Lagrange (Uicker)",
    }
}

fn matrix_table(m: &[Vec<f64>], names: &[String]) -> Table {
    let mut header = vec![""];
    header.extend(names.iter().map(String::as_str));
    let mut table = Table::new(header);
    for (name, values) in names.iter().zip(m) {
        let mut row = vec![name.as_str().into()];
        row.extend(values.iter().map(|x| (*x).into()));
        table.row(row);
    }
    table
}

impl Report for TermsReport {
    fn text(&self) -> Text {
        let names = &self.joints;
        let mut text = Text::default();
        text.line(format!("robot: {} — Euler-Lagrange terms, τ = D(q) q̈ + h(q, q̇) + g(q)", self.robot));
        text.line("");
        text.line(format!("mass matrix D(q), by {}:", method_text(self.methods.mass_matrix)));
        text.table(matrix_table(&self.mass_matrix, names));
        let mut vectors = Table::new(["joint", "h(q, qd)", "g(q)"]);
        for (i, name) in names.iter().enumerate() {
            vectors.row(vec![name.as_str().into(), self.velocity_terms[i].into(), self.gravity_torques[i].into()]);
        }
        text.line("");
        text.line(format!(
            "velocity terms h(q, q̇) and gravity torques g(q), by {}:",
            method_text(self.methods.velocity_terms)
        ));
        text.table(vectors);
        text.line("");
        text.line(format!(
            "Coriolis matrix C(q, q̇), by {} in Christoffel form (C q̇ = h):",
            method_text(self.methods.coriolis_matrix)
        ));
        text.table(matrix_table(&self.coriolis_matrix, names));
        text
    }

    /// One row per entry: the matrices' entries by row and column, the vectors' by row.
    fn csv(&self) -> Table {
        let names = &self.joints;
        let mut table = Table::new(["term", "row", "column", "value"]);
        for (term, m) in [("mass_matrix", &self.mass_matrix), ("coriolis_matrix", &self.coriolis_matrix)] {
            for (i, values) in m.iter().enumerate() {
                for (k, x) in values.iter().enumerate() {
                    table.row(vec![term.into(), names[i].as_str().into(), names[k].as_str().into(), (*x).into()]);
                }
            }
        }
        for (term, v) in [("velocity_terms", &self.velocity_terms), ("gravity_torques", &self.gravity_torques)] {
            for (i, x) in v.iter().enumerate() {
                table.row(vec![term.into(), names[i].as_str().into(), "".into(), (*x).into()]);
            }
        }
        table
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

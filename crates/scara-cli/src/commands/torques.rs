//! `scara-cli torques`: joint torques and forces by inverse dynamics, by one
//! method or by every method that applies.

use serde::Serialize;

use scara_core::{
    closed_form_into, jacobian, lagrange_into, rnea_with_wrenches_into, Frame, Friction, Quantity, ScaraParameters,
    State, Workspace, Wrenches,
};

use crate::args::{Method, TorquesArgs};
use crate::cost::{lagrange_affordable, lagrange_left_out, lagrange_refused};
use crate::failure::{core_failure, finite, Failure};
use crate::joints::{effort_units, kinds, max_difference, type_names};
use crate::render::{Named, Report, Table, Text};
use crate::robot_input::{load_or_seed, numbers, state};

/// The torques at one state by each method.
#[derive(Serialize)]
pub struct TorquesReport {
    robot: String,
    dof: usize,
    joints: Vec<String>,
    types: Vec<&'static str>,
    units: Vec<&'static str>,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    friction: bool,
    methods: Vec<&'static str>,
    torques: Named<'static, Vec<f64>>,
    max_difference: f64,
    warnings: Vec<String>,
    notes: Vec<String>,
}

pub fn run(args: &TorquesArgs) -> Result<TorquesReport, Failure> {
    let loaded = load_or_seed(args.robot.as_deref())?;
    let mut warnings = loaded.warnings.clone();
    let s = state(&loaded, &args.state, &mut warnings)?;
    let robot = &loaded.robot;
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let scara = ScaraParameters::from_robot(robot);
    let mut notes = Vec::new();
    let affordable = lagrange_affordable(robot.dof(), 1);
    let methods: Vec<Method> = match args.method.unwrap_or(Method::All) {
        Method::All => {
            let mut m = vec![Method::Rnea];
            if affordable {
                m.push(Method::Lagrange);
            } else {
                notes.push(lagrange_left_out(robot.dof(), 1));
            }
            if scara.is_ok() {
                m.push(Method::ClosedForm);
            }
            m
        }
        Method::ClosedForm => {
            if let Err(e) = scara {
                return Err(Failure::Usage(format!("--method closed-form: {}", loaded.describe(&e))));
            }
            vec![Method::ClosedForm]
        }
        Method::Lagrange if !affordable => {
            return Err(Failure::Usage(format!("--method lagrange: {}", lagrange_refused("it", robot.dof()))));
        }
        m => vec![m],
    };
    let form = "FX,FY,FZ,MX,MY,MZ in N and N·m, world axes, the moment about the tool frame's origin";
    let wrench = args.wrench.as_deref().map(|text| numbers::<6>("wrench", text, form)).transpose()?;
    // Jᵀw at the tool, once, for the methods that do not take the wrench in their passes.
    let jt_w: Option<Vec<f64>> = match wrench {
        Some(w) => {
            let j = jacobian(robot, &s.q, Frame::Tool).map_err(core_failure(&loaded))?;
            Some(j.column_iter().map(|column| column.iter().zip(&w).map(|(a, b)| a * b).sum()).collect())
        }
        None => None,
    };
    let mut ws = Workspace::new();
    let mut torques: Vec<(&'static str, Vec<f64>)> = Vec::new();
    for m in &methods {
        let mut tau = vec![0.0; robot.dof()];
        let name = match m {
            Method::Rnea => {
                let wrenches = Wrenches { tool: wrench, links: &[] };
                rnea_with_wrenches_into(
                    robot,
                    &mut ws,
                    &State::new(&s.q, &s.qd),
                    &s.qdd,
                    friction,
                    &wrenches,
                    &mut tau,
                )
                .map_err(core_failure(&loaded))?;
                "rnea"
            }
            Method::Lagrange => {
                lagrange_into(robot, &mut ws, &State::new(&s.q, &s.qd), &s.qdd, friction, &mut tau)
                    .map_err(core_failure(&loaded))?;
                "lagrange"
            }
            _ => {
                closed_form_into(robot, &State::new(&s.q, &s.qd), &s.qdd, friction, &mut tau)
                    .map_err(core_failure(&loaded))?;
                "closed_form"
            }
        };
        if let (Some(jt_w), false) = (&jt_w, *m == Method::Rnea) {
            // The other methods take the wrench as τ − Jᵀw, an independent check of RNEA's.
            for (t, load) in tau.iter_mut().zip(jt_w) {
                *t -= load;
            }
        }
        finite(&loaded, Quantity::Torque, &tau)?;
        torques.push((name, tau));
    }
    let max_difference = max_difference(&torques.iter().map(|(_, t)| t.as_slice()).collect::<Vec<_>>());
    let kinds = kinds(&loaded);
    Ok(TorquesReport {
        robot: loaded.name,
        dof: robot.dof(),
        joints: loaded.joint_names,
        types: type_names(&kinds),
        units: effort_units(&kinds),
        q: s.q,
        qd: s.qd,
        qdd: s.qdd,
        friction: !args.no_friction,
        methods: torques.iter().map(|(n, _)| *n).collect(),
        torques: Named(torques),
        max_difference,
        warnings,
        notes,
    })
}

impl Report for TorquesReport {
    fn text(&self) -> Text {
        let mut header = vec!["joint", "type", "q", "qd", "qdd"];
        header.extend(&self.methods);
        header.push("unit");
        let mut table = Table::new(header);
        for i in 0..self.dof {
            let mut row = vec![
                self.joints[i].as_str().into(),
                self.types[i].into(),
                self.q[i].into(),
                self.qd[i].into(),
                self.qdd[i].into(),
            ];
            row.extend(self.torques.0.iter().map(|(_, t)| t[i].into()));
            row.push(self.units[i].into());
            table.row(row);
        }
        let friction = if self.friction { "friction included" } else { "friction left out" };
        let mut text = Text::default();
        text.line(format!("robot: {} ({} joints, {friction})", self.robot, self.dof));
        text.table(table);
        if self.methods.len() > 1 {
            text.line(format!("max difference between methods: {:.3e}", self.max_difference));
        }
        text
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn notes(&self) -> &[String] {
        &self.notes
    }
}

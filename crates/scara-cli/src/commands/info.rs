//! `scara-cli info`: degrees of freedom, joints in order, limits, friction and link masses.

use std::path::Path;

use serde::Serialize;

use scara_io::joint_type_name;

use crate::failure::Failure;
use crate::render::{fixed, Report, Table, Text};
use crate::robot_input::load_reported;

/// A robot as its file describes it.
#[derive(Serialize)]
pub struct InfoReport {
    robot: String,
    source: &'static str,
    dof: usize,
    gravity: [f64; 3],
    total_mass: f64,
    joints: Vec<JointInfo>,
    has_state: bool,
    warnings: Vec<String>,
}

/// One joint and the link it moves.
#[derive(Serialize)]
struct JointInfo {
    name: String,
    #[serde(rename = "type")]
    kind: &'static str,
    parent: Option<String>,
    limits: LimitsInfo,
    friction: FrictionInfo,
    armature: f64,
    drive: DriveInfo,
    mass: f64,
    com: [f64; 3],
    /// [ixx, iyy, izz, ixy, ixz, iyz] about the centre of mass.
    inertia: [f64; 6],
}

#[derive(Serialize)]
struct LimitsInfo {
    position: Option<[f64; 2]>,
    velocity: Option<f64>,
    effort: Option<f64>,
}

#[derive(Serialize)]
struct FrictionInfo {
    viscous: f64,
    /// At q̇ > 0 and at q̇ < 0, signed as it adds to τ.
    coulomb: [f64; 2],
}

#[derive(Serialize)]
struct DriveInfo {
    gear_ratio: f64,
    motor_inertia: f64,
    motor_viscous: f64,
    motor_coulomb: [f64; 2],
}

/// A Coulomb friction as the table shows it: one number when it is the same both ways.
fn coulomb_text([forward, back]: [f64; 2]) -> String {
    if forward == -back {
        fixed(forward)
    } else {
        format!("{}/{}", fixed(forward), fixed(back))
    }
}

pub fn run(path: &Path) -> Result<InfoReport, Failure> {
    let loaded = load_reported(path)?;
    let robot = &loaded.robot;
    let names = &loaded.joint_names;
    let joints = robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let m = &j.link.inertia;
            JointInfo {
                name: names[i].clone(),
                kind: joint_type_name(j.kind),
                parent: j.parent.map(|p| names[p].clone()),
                limits: LimitsInfo {
                    position: j.limits.position,
                    velocity: j.limits.velocity,
                    effort: j.limits.effort,
                },
                friction: FrictionInfo { viscous: j.friction.viscous, coulomb: j.friction.coulomb },
                armature: j.armature,
                drive: DriveInfo {
                    gear_ratio: j.drive.gear_ratio,
                    motor_inertia: j.drive.motor_inertia,
                    motor_viscous: j.drive.motor_viscous,
                    motor_coulomb: j.drive.motor_coulomb,
                },
                mass: j.link.mass,
                com: [j.link.com.x, j.link.com.y, j.link.com.z],
                inertia: [m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]],
            }
        })
        .collect();
    let g = robot.gravity();
    Ok(InfoReport {
        robot: loaded.name.clone(),
        source: loaded.format.name(),
        dof: robot.dof(),
        gravity: [g.x, g.y, g.z],
        total_mass: robot.joints().iter().map(|j| j.link.mass).sum(),
        joints,
        has_state: loaded.state.is_some(),
        warnings: loaded.warnings.iter().chain(&loaded.physical_warnings).cloned().collect(),
    })
}

fn limits_text(position: Option<[f64; 2]>) -> String {
    match position {
        Some([lo, hi]) => format!("[{}, {}]", fixed(lo), fixed(hi)),
        None => "none".into(),
    }
}

impl Report for InfoReport {
    fn text(&self) -> Text {
        let mut table =
            Table::new(["#", "joint", "type", "parent", "limits", "viscous", "coulomb", "armature", "mass"]);
        for (i, j) in self.joints.iter().enumerate() {
            table.row(vec![
                (i + 1).to_string().into(),
                j.name.as_str().into(),
                j.kind.into(),
                j.parent.as_deref().unwrap_or("base").into(),
                limits_text(j.limits.position).into(),
                j.friction.viscous.into(),
                coulomb_text(j.friction.coulomb).into(),
                j.armature.into(),
                j.mass.into(),
            ]);
        }
        let [gx, gy, gz] = self.gravity;
        let mut text = Text::default();
        text.line(format!(
            "robot: {} ({}), {} degrees of freedom, gravity [{gx}, {gy}, {gz}] m/s²",
            self.robot, self.source, self.dof
        ));
        text.table(table);
        text.line(format!("total moving mass: {} kg", fixed(self.total_mass)));
        text
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

//! `scara-cli info`: degrees of freedom, joints in order, their parameters
//! (every one of [`scara_io::parameters`]) and what the drives add at the
//! joints, link masses, the tool and the payload.

use std::path::Path;

use serde::Serialize;
use serde_json::{json, Map, Value as Json};

use scara_core::{Joint, Link};
use scara_io::parameters::{Value, PARAMETERS};
use scara_io::{joint_type_name, rpy};

use crate::failure::Failure;
use crate::render::{fixed, Cell, Report, Table, Text};
use crate::robot_input::load_reported;

/// A robot as its file describes it, with the command line's `--tool` and `--payload`.
#[derive(Serialize)]
pub struct InfoReport {
    robot: String,
    source: &'static str,
    dof: usize,
    gravity: [f64; 3],
    /// The links' masses and the payload's.
    total_mass: f64,
    /// Each joint: name, type, parent, every parameter by its robot-file
    /// key, `at_joint` (its own friction and armature plus its drive's,
    /// reflected: what the dynamics use), and its link's mass, com and inertia.
    joints: Vec<Map<String, Json>>,
    tool: ToolInfo,
    payload: Option<LinkInfo>,
    has_state: bool,
    warnings: Vec<String>,
    /// The joints' values, for the table.
    #[serde(skip)]
    parts: Vec<Joint>,
}

/// The tool frame: the joint whose link carries it, and its pose in that link's frame.
#[derive(Serialize)]
struct ToolInfo {
    link: String,
    xyz: [f64; 3],
    rpy: [f64; 3],
}

/// A body's mass, centre of mass and inertia [ixx, iyy, izz, ixy, ixz, iyz] about it.
#[derive(Serialize)]
struct LinkInfo {
    mass: f64,
    com: [f64; 3],
    inertia: [f64; 6],
}

fn link_info(link: &Link) -> LinkInfo {
    let m = &link.inertia;
    LinkInfo {
        mass: link.mass,
        com: [link.com.x, link.com.y, link.com.z],
        inertia: [m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]],
    }
}

fn json_of(value: Value) -> Json {
    match value {
        Value::Number(x) => json!(x),
        Value::Coulomb(pair) => json!(pair),
        Value::Limits(limits) => json!(limits),
        Value::OptionalNumber(x) => json!(x),
    }
}

/// A value as the table shows it: a Coulomb friction the same both ways as one number.
fn cell_of(value: Value) -> Cell {
    match value {
        Value::Number(x) | Value::OptionalNumber(Some(x)) => Cell::Number(x),
        Value::Coulomb([forward, back]) if forward == -back => Cell::Number(forward),
        Value::Coulomb(pair) | Value::Limits(Some(pair)) => Cell::List(pair.to_vec()),
        Value::Limits(None) | Value::OptionalNumber(None) => "none".into(),
    }
}

/// The parameters the table always shows, whatever the robot sets.
const ALWAYS_SHOWN: [&str; 4] = ["limits", "viscous", "coulomb", "armature"];

pub fn run(path: &Path) -> Result<InfoReport, Failure> {
    let loaded = load_reported(path)?;
    let robot = &loaded.robot;
    let names = &loaded.joint_names;
    let joints = robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let mut info = Map::new();
            info.insert("name".into(), json!(names[i]));
            info.insert("type".into(), json!(joint_type_name(j.kind)));
            info.insert("parent".into(), json!(j.parent.map(|p| names[p].clone())));
            for p in &PARAMETERS {
                info.insert(p.key.into(), json_of(p.get(j)));
            }
            let friction = j.total_friction();
            let at_joint =
                json!({ "armature": j.total_armature(), "viscous": friction.viscous, "coulomb": friction.coulomb });
            info.insert("at_joint".into(), at_joint);
            let link = link_info(&j.link);
            info.insert("mass".into(), json!(link.mass));
            info.insert("com".into(), json!(link.com));
            info.insert("inertia".into(), json!(link.inertia));
            info
        })
        .collect();
    let g = robot.gravity();
    let payload = robot.payload();
    let tool = robot.tool();
    let t = tool.translation.vector;
    Ok(InfoReport {
        robot: loaded.name.clone(),
        source: loaded.format.name(),
        dof: robot.dof(),
        gravity: [g.x, g.y, g.z],
        total_mass: robot.joints().iter().map(|j| j.link.mass).sum::<f64>() + payload.mass,
        joints,
        tool: ToolInfo {
            link: names[robot.tool_parent()].clone(),
            xyz: [t.x, t.y, t.z],
            rpy: rpy(&tool.rotation.to_rotation_matrix().into_inner()),
        },
        payload: (payload != Link::default()).then(|| link_info(&payload)),
        has_state: loaded.state.is_some(),
        warnings: loaded.warnings.iter().chain(&loaded.physical_warnings).cloned().collect(),
        parts: robot.joints().to_vec(),
    })
}

impl Report for InfoReport {
    fn text(&self) -> Text {
        let shown: Vec<_> = PARAMETERS
            .iter()
            .filter(|p| ALWAYS_SHOWN.contains(&p.key) || self.parts.iter().any(|j| p.is_set(j)))
            .collect();
        let driven = self.parts.iter().any(|j| j.drive != Default::default());
        let mut header: Vec<String> = ["#", "joint", "type", "parent"].map(String::from).to_vec();
        header.extend(shown.iter().map(|p| p.key.to_string()));
        if driven {
            header.extend(["armature at joint", "viscous at joint", "coulomb at joint"].map(String::from));
        }
        header.push("mass".into());
        let mut table = Table::new(header);
        for (i, (j, info)) in self.parts.iter().zip(&self.joints).enumerate() {
            let text = |key: &str| Cell::from(info[key].as_str().unwrap_or("base"));
            let mut row = vec![(i + 1).to_string().into(), text("name"), text("type"), text("parent")];
            row.extend(shown.iter().map(|p| cell_of(p.get(j))));
            if driven {
                let friction = j.total_friction();
                row.extend([
                    Cell::Number(j.total_armature()),
                    Cell::Number(friction.viscous),
                    cell_of(Value::Coulomb(friction.coulomb)),
                ]);
            }
            row.push(j.link.mass.into());
            table.row(row);
        }
        let [gx, gy, gz] = self.gravity;
        let mut text = Text::default();
        text.line(format!(
            "robot: {} ({}), {} degrees of freedom, gravity [{gx}, {gy}, {gz}] m/s²",
            self.robot, self.source, self.dof
        ));
        text.table(table);
        let [x, y, z] = self.tool.xyz;
        let [roll, pitch, yaw] = self.tool.rpy;
        text.line(format!(
            "tool: on the link of joint \"{}\" at xyz [{}, {}, {}] m, rpy [{}, {}, {}] rad",
            self.tool.link,
            fixed(x),
            fixed(y),
            fixed(z),
            fixed(roll),
            fixed(pitch),
            fixed(yaw)
        ));
        if let Some(p) = &self.payload {
            let [x, y, z] = p.com;
            text.line(format!(
                "payload: {} kg, centre of mass [{}, {}, {}] m in the tool frame",
                fixed(p.mass),
                fixed(x),
                fixed(y),
                fixed(z)
            ));
        }
        text.line(format!("total moving mass: {} kg", fixed(self.total_mass)));
        text
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

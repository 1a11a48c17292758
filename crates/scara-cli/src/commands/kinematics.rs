//! `scara-cli fk` and `scara-cli jacobian`: the world poses of the frames,
//! and the geometric Jacobian of one of them.

use serde::Serialize;

use scara_core::nalgebra::Matrix4;
use scara_core::{forward_kinematics, frame_pose, Frame, Quantity, State};
use scara_io::{FrameError, LoadedRobot};

use crate::args::{FkArgs, JacobianArgs};
use crate::failure::{core_failure, finite, Failure};
use crate::render::{rows, Report, Table, Text};
use crate::robot_input::{load, vector};

/// The world pose of every link frame and of the tool.
#[derive(Serialize)]
pub struct FkReport {
    robot: String,
    q: Vec<f64>,
    frames: Vec<Pose>,
    warnings: Vec<String>,
}

/// One frame's world pose.
#[derive(Serialize)]
struct Pose {
    name: String,
    /// m.
    position: [f64; 3],
    /// Rows of the rotation matrix.
    rotation: [[f64; 3]; 3],
    /// URDF roll-pitch-yaw, rad.
    rpy: [f64; 3],
}

impl Pose {
    fn new(name: String, t: &Matrix4<f64>) -> Self {
        let r = t.fixed_view::<3, 3>(0, 0).into_owned();
        Pose {
            name,
            position: [t[(0, 3)], t[(1, 3)], t[(2, 3)]],
            rotation: [0, 1, 2].map(|i| [r[(i, 0)], r[(i, 1)], r[(i, 2)]]),
            rpy: scara_io::rpy(&r),
        }
    }
}

pub fn fk(args: &FkArgs) -> Result<FkReport, Failure> {
    let loaded = load(&args.robot)?;
    let mut warnings = loaded.warnings.clone();
    let q = vector(&loaded, "q", &args.state.q, args.state.deg, &mut warnings)?;
    let poses = forward_kinematics(&loaded.robot, &q).map_err(core_failure(&loaded))?;
    // Entry r of every link's pose, r by r: value k is link k mod dof's.
    let by_entry: Vec<f64> = (0..16).flat_map(|r| poses.links.iter().map(move |t| t[r])).collect();
    finite(&loaded, Quantity::Pose, &by_entry)?;
    if !poses.tool.iter().all(|x| x.is_finite()) {
        return Err(Failure::Usage("the tool's pose is not a finite number".into()));
    }
    // Every named frame once: frame 0 unless the file names a frame `base`,
    // the joints' link frames, the tool, the file's links and fixed joints;
    // two different frames of one name each labelled by what it is.
    let mut frames = Vec::new();
    for entry in loaded.frame_entries() {
        let pose = match entry.frame {
            Frame::Link(i) => poses.links[i],
            Frame::Tool => poses.tool,
            frame => frame_pose(&loaded.robot, &q, frame).map_err(core_failure(&loaded))?,
        };
        if !pose.iter().all(|x| x.is_finite()) {
            return Err(Failure::Usage(format!("the pose of {} is not a finite number", entry.describe())));
        }
        frames.push(Pose::new(entry.label(), &pose));
    }
    Ok(FkReport { robot: loaded.name, q, frames, warnings })
}

impl Report for FkReport {
    fn text(&self) -> Text {
        let mut table = Table::new(["frame", "x", "y", "z", "roll", "pitch", "yaw"]);
        for f in &self.frames {
            let mut row = vec![f.name.as_str().into()];
            row.extend(f.position.iter().chain(&f.rpy).map(|x| (*x).into()));
            table.row(row);
        }
        let mut text = Text::default();
        text.line(format!(
            "robot: {} — world poses, positions in m, rotations as URDF roll-pitch-yaw in rad",
            self.robot
        ));
        text.table(table);
        text
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

/// The rows of a geometric Jacobian: linear velocity, then angular, in the world frame.
const ROWS: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

/// The geometric Jacobian of one frame (6 × dof).
#[derive(Serialize)]
pub struct JacobianReport {
    robot: String,
    frame: String,
    joints: Vec<String>,
    q: Vec<f64>,
    /// With --dot.
    #[serde(skip_serializing_if = "Option::is_none")]
    qd: Option<Vec<f64>>,
    rows: [&'static str; 6],
    /// J, or with --dot J̇ (reported as `jacobian_dot`).
    #[serde(skip_serializing_if = "Option::is_none")]
    jacobian: Option<Vec<Vec<f64>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    jacobian_dot: Option<Vec<Vec<f64>>>,
    warnings: Vec<String>,
}

/// The frame `--frame` names: "tool", "base", a joint, or a named frame of
/// the file; a name two different frames share is refused, naming both.
pub(crate) fn named_frame(loaded: &LoadedRobot, name: &str) -> Result<Frame, Failure> {
    loaded.frame(name).map_err(|e| match e {
        FrameError::Unknown(_) => {
            let names = loaded.frame_names();
            let mut listed: Vec<&str> = names.iter().copied().take(24).collect();
            if names.len() > listed.len() {
                listed.push("…");
            }
            Failure::Usage(format!("--frame: {e}; its frames: {}", scara_io::escape_controls(&listed.join(", "))))
        }
        FrameError::Ambiguous { .. } => Failure::Usage(format!("--frame: {e}")),
    })
}

pub fn jacobian(args: &JacobianArgs) -> Result<JacobianReport, Failure> {
    let loaded = load(&args.robot)?;
    let mut warnings = loaded.warnings.clone();
    let q = vector(&loaded, "q", &args.state.q, args.state.deg, &mut warnings)?;
    let frame = named_frame(&loaded, &args.frame)?;
    let qd = match args.dot {
        true => Some(vector(&loaded, "qd", &args.qd, args.state.deg, &mut warnings)?),
        false => None,
    };
    let j = match &qd {
        Some(qd) => scara_core::jacobian_dot(&loaded.robot, &State::new(&q, qd), frame),
        None => scara_core::jacobian(&loaded.robot, &q, frame),
    }
    .map_err(core_failure(&loaded))?;
    // Column-major 6 × n: the transpose's entry k is column (joint) k mod n.
    finite(&loaded, Quantity::Jacobian, j.transpose().as_slice())?;
    let (jacobian, jacobian_dot) = if args.dot { (None, Some(rows(&j))) } else { (Some(rows(&j)), None) };
    Ok(JacobianReport {
        robot: loaded.name,
        frame: args.frame.clone(),
        joints: loaded.joint_names,
        q,
        qd,
        rows: ROWS,
        jacobian,
        jacobian_dot,
        warnings,
    })
}

impl Report for JacobianReport {
    fn text(&self) -> Text {
        let mut header = vec!["row"];
        header.extend(self.joints.iter().map(String::as_str));
        let mut table = Table::new(header);
        let matrix = self.jacobian.as_ref().or(self.jacobian_dot.as_ref()).into_iter().flatten();
        for (label, values) in self.rows.iter().zip(matrix) {
            let mut row = vec![(*label).into()];
            row.extend(values.iter().map(|x| (*x).into()));
            table.row(row);
        }
        let mut text = Text::default();
        text.line(match self.qd {
            None => format!(
                "robot: {} — Jacobian of frame \"{}\" in the world frame (m/s and rad/s per unit q̇)",
                self.robot, self.frame
            ),
            Some(_) => format!(
                "robot: {} — time derivative J̇ of the Jacobian of frame \"{}\" in the world frame \
                 (m/s² and rad/s² per unit q̇)",
                self.robot, self.frame
            ),
        });
        text.table(table);
        text
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

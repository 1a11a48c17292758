//! The pickled form of a robot: every number of the model as it is (Python
//! floats are float64, so the round trip is exact), its names, what its file
//! said beside it (state, motion, warnings), and its gravity.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::nalgebra::{Isometry3, Matrix3, Quaternion, Translation3, UnitQuaternion, Vector3};
use scara_core::{Joint, JointType, Link};
use scara_io::parameters::{parameter, PARAMETERS};
use scara_io::{AnyRobot, JointState, LoadedMotion, LoadedRobot, NamedFrame, SourceFormat};

use crate::errors::core_error;

/// The version of the pickled form, first in it.
const VERSION: u32 = 3;

/// A pose as (qw, qx, qy, qz, x, y, z): its unit quaternion and translation.
type Pose = [f64; 7];

/// One joint's numbers: type, parent, placement, link frame, mass, com,
/// inertia (row-major), and each parameter of
/// [`scara_io::parameters::PARAMETERS`] by its key, as its numbers.
type JointNumbers = (String, Option<usize>, Pose, Pose, f64, [f64; 3], [f64; 9], Vec<(String, Vec<f64>)>);

/// A link's mass, centre of mass and inertia (row-major).
type LinkNumbers = (f64, [f64; 3], [f64; 9]);

/// The core robot's numbers: gravity, base, tool, the joints, the joint
/// carrying the tool and the payload.
pub type RobotNumbers = ([f64; 3], Pose, Pose, Vec<JointNumbers>, usize, LinkNumbers);

fn link_numbers(link: &Link) -> LinkNumbers {
    let mut inertia = [0.0; 9];
    inertia.copy_from_slice(link.inertia.transpose().as_slice());
    (link.mass, [link.com.x, link.com.y, link.com.z], inertia)
}

fn from_link_numbers((mass, com, inertia): LinkNumbers) -> Link {
    Link::new(mass, Vector3::from(com), Matrix3::from_row_slice(&inertia))
}

fn pose(p: &Isometry3<f64>) -> Pose {
    let q = p.rotation.quaternion();
    let t = p.translation.vector;
    [q.w, q.i, q.j, q.k, t.x, t.y, t.z]
}

/// A pickled form of `class` that is not one this scara wrote: a `ValueError`.
pub fn not_pickled(class: &str, what: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("not a pickled {class}: {what}"))
}

/// The class [`loaded_from_state`] reads, as its messages name it.
const ROBOT: &str = "scara.Robot";

/// The pose of (qw, qx, qy, qz, x, y, z), its quaternion of unit norm to
/// rounding as [`pose`] writes it, so that it is a rigid motion.
fn from_pose(p: &Pose) -> PyResult<Isometry3<f64>> {
    let q = Quaternion::new(p[0], p[1], p[2], p[3]);
    if !(p.iter().all(|x| x.is_finite()) && (q.norm_squared() - 1.0).abs() <= 1e-12) {
        return Err(not_pickled(ROBOT, format!("a pose {p:?} whose rotation is not a unit quaternion")));
    }
    Ok(Isometry3::from_parts(Translation3::new(p[4], p[5], p[6]), UnitQuaternion::new_unchecked(q)))
}

/// The numbers of a core robot.
pub fn robot_numbers(robot: &AnyRobot) -> RobotNumbers {
    let g = robot.gravity();
    let joints = robot
        .joints()
        .iter()
        .map(|j| {
            let (mass, com, inertia) = link_numbers(&j.link);
            let parameters = PARAMETERS.iter().map(|p| (p.key.to_string(), p.numbers(j))).collect();
            (
                scara_io::joint_type_name(j.kind).to_string(),
                j.parent,
                pose(&j.placement),
                pose(&j.link_frame),
                mass,
                com,
                inertia,
                parameters,
            )
        })
        .collect();
    let payload = link_numbers(&robot.payload());
    ([g.x, g.y, g.z], pose(&robot.base()), pose(&robot.tool()), joints, robot.tool_parent(), payload)
}

/// The core robot of `numbers`, checked as every robot is.
pub fn robot_from_numbers(py: Python<'_>, numbers: RobotNumbers, names: &[String]) -> PyResult<AnyRobot> {
    let (gravity, base, tool, joints, tool_parent, payload) = numbers;
    let mut built = Vec::with_capacity(joints.len());
    for (kind, parent, placement, link_frame, mass, com, inertia, parameters) in joints {
        let kind = match kind.as_str() {
            "revolute" => JointType::Revolute,
            "prismatic" => JointType::Prismatic,
            other => return Err(not_pickled(ROBOT, format!("joint type {other:?}"))),
        };
        let mut joint = Joint::new(kind, from_pose(&placement)?);
        joint.parent = parent;
        joint.link_frame = from_pose(&link_frame)?;
        joint.link = from_link_numbers((mass, com, inertia));
        for (key, numbers) in &parameters {
            let fits = parameter(key).is_some_and(|p| p.set_numbers(&mut joint, numbers));
            if !fits {
                return Err(not_pickled(ROBOT, format!("joint parameter {key:?} of {numbers:?}")));
            }
        }
        built.push(joint);
    }
    let (base, tool) = (from_pose(&base)?, from_pose(&tool)?);
    let made = AnyRobot::tree(&built)
        .and_then(|r| r.with_base(base))
        .and_then(|r| r.with_tool_on(tool_parent, tool))
        .and_then(|r| r.with_payload(from_link_numbers(payload)))
        .and_then(|r| r.with_gravity(Vector3::from(gravity)));
    made.map_err(|e| core_error(py, &e, names))
}

/// A `LoadedRobot`'s pickled form, the motion given as its Python object.
pub fn loaded_state<'py>(
    py: Python<'py>,
    loaded: &LoadedRobot,
    motion: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let state = loaded.state.as_ref().map(|s| (s.q.clone(), s.qd.clone(), s.qdd.clone()));
    let duration = loaded.motion.as_ref().and_then(|m| m.duration);
    (
        VERSION,
        loaded.name.clone(),
        loaded.joint_names.clone(),
        loaded.format.name(),
        loaded.warnings.clone(),
        robot_numbers(&loaded.robot),
        state,
        motion,
        duration,
        loaded.physical_warnings.clone(),
        loaded.frames.iter().map(|f| (f.name.clone(), f.link, pose(&f.offset))).collect::<Vec<_>>(),
    )
        .into_pyobject(py)
}

type LoadedNumbers = (
    u32,
    String,
    Vec<String>,
    String,
    Vec<String>,
    RobotNumbers,
    Option<(Vec<f64>, Vec<f64>, Vec<f64>)>,
    Option<Py<PyAny>>,
    Option<f64>,
    Vec<String>,
    Vec<(String, Option<usize>, Pose)>,
);

/// The `LoadedRobot` of a pickled form; `motion_spec` reads the motion's object.
pub fn loaded_from_state(
    py: Python<'_>,
    state: &Bound<'_, PyAny>,
    motion_spec: impl Fn(&Bound<'_, PyAny>) -> PyResult<scara_io::MotionSpec>,
) -> PyResult<LoadedRobot> {
    let (version, name, joint_names, format, warnings, numbers, joint_state, motion, duration, physical, frames): LoadedNumbers =
        state.extract()?;
    if version != VERSION {
        return Err(PyValueError::new_err(format!(
            "a scara.Robot pickled in form {version}, but this scara reads form {VERSION}"
        )));
    }
    // The names as a robot's own are checked, one per joint.
    let name = crate::names::robot_name(name)?;
    let joint_names = crate::names::joint_names(&joint_names.into_iter().map(Some).collect::<Vec<_>>())?;
    let dof = numbers.3.len();
    if joint_names.len() != dof {
        return Err(not_pickled(ROBOT, format!("{dof} joints but {} names", joint_names.len())));
    }
    let robot = robot_from_numbers(py, numbers, &joint_names)?;
    if let Some((q, qd, qdd)) = &joint_state {
        if [q, qd, qdd].iter().any(|v| v.len() != dof || !v.iter().all(|x| x.is_finite())) {
            return Err(not_pickled(ROBOT, format!("a state that is not {dof} finite numbers of each of q, q̇, q̈")));
        }
    }
    let format = if format == "urdf" { SourceFormat::Urdf } else { SourceFormat::Toml };
    let motion = match motion {
        Some(m) => Some(LoadedMotion { spec: motion_spec(m.bind(py))?, duration, samples_file: None }),
        None => None,
    };
    if let Some(m) = motion.as_ref().filter(|m| m.spec.dof() != dof) {
        return Err(not_pickled(ROBOT, format!("a motion of {} joints for a robot of {dof}", m.spec.dof())));
    }
    let mut loaded = LoadedRobot::new(robot, name, joint_names, format);
    loaded.state = joint_state.map(|(q, qd, qdd)| JointState { q, qd, qdd });
    loaded.motion = motion;
    loaded.warnings = warnings;
    loaded.physical_warnings = physical;
    loaded.frames = frames
        .into_iter()
        .map(|(name, link, offset)| match link {
            Some(i) if i >= dof => Err(not_pickled(ROBOT, format!("frame {name:?} on joint {i} of {dof}"))),
            _ => Ok(NamedFrame { name, link, offset: from_pose(&offset)? }),
        })
        .collect::<PyResult<_>>()?;
    Ok(loaded)
}

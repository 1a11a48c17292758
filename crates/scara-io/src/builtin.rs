//! The built-in robots as loaded robots, each made by one constructor: the
//! models and the seed's parameters are scara-core's ([`scara_core::robots`]);
//! here they get their names, and the seed its state and motion.

use scara_core::robots;

use crate::motion_spec::{LoadedMotion, MotionSpec};
use crate::robot::{JointState, LoadedRobot, SourceFormat};

/// The duration of the seed's prescribed motion, s.
pub const SEED_DURATION: f64 = 0.25;

/// The seed's 3-axis SCARA, `seed-scara`, joints `j1`, `j2`, `j3`: its state
/// is the seed's ([`robots::SEED_STATE`]), and its motion the constant
/// acceleration from that state for [`SEED_DURATION`].
pub fn seed_scara() -> LoadedRobot {
    let state = JointState::from(robots::SEED_STATE);
    let spec = match MotionSpec::constant_acceleration(state.q.clone(), state.qd.clone(), state.qdd.clone()) {
        Ok(spec) => spec,
        Err(e) => unreachable!("the seed's state is a valid motion: {e}"),
    };
    LoadedRobot {
        robot: robots::seed_scara(),
        name: "seed-scara".into(),
        joint_names: ["j1", "j2", "j3"].map(String::from).to_vec(),
        state: Some(state),
        warnings: Vec::new(),
        format: SourceFormat::Toml,
        motion: Some(LoadedMotion { spec, duration: Some(SEED_DURATION) }),
    }
}

/// The Puma 560 ([`robots::puma560`]), `puma560`, its joints named as
/// `examples/puma560.toml` names them: `waist`, `shoulder`, `elbow`,
/// `wrist_roll`, `wrist_bend`, `flange`. No state or motion.
pub fn puma560() -> LoadedRobot {
    LoadedRobot {
        robot: robots::puma560(),
        name: "puma560".into(),
        joint_names: ["waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "flange"].map(String::from).to_vec(),
        state: None,
        warnings: Vec::new(),
        format: SourceFormat::Toml,
        motion: None,
    }
}

//! The built-in robots as loaded robots, each made by one constructor: the
//! models and the seed's parameters are scara-core's ([`scara_core::robots`]);
//! here they get their names, and the seed its state and motion.

use scara_core::robots;

use scara_io::{JointState, LoadedMotion, LoadedRobot, MotionSpec, SourceFormat};

/// The duration of the seed's prescribed motion, s.
pub const SEED_DURATION: f64 = 0.25;

/// The seed's 3-axis SCARA, `seed-scara`, joints `j1`, `j2`, `j3`: its state
/// is the seed's ([`robots::SEED_STATE`]), and its motion the constant
/// acceleration from that state for [`SEED_DURATION`].
///
/// ```
/// let seed = scara_run::builtin::seed_scara();
/// assert_eq!((seed.name.as_str(), seed.robot.dof()), ("seed-scara", 3));
/// let motion = seed.motion.expect("the seed's motion");
/// assert_eq!(motion.duration, Some(scara_run::builtin::SEED_DURATION));
/// // The motion starts at the seed's state.
/// let (q, qd, _) = motion.spec.sample_rows(&[0.0])?;
/// let state = seed.state.expect("the seed's state");
/// assert_eq!((q, qd), (state.q, state.qd));
/// # Ok::<(), scara_core::Error>(())
/// ```
pub fn seed_scara() -> LoadedRobot {
    let state = JointState::from(robots::SEED_STATE);
    let spec = match MotionSpec::constant_acceleration(state.q.clone(), state.qd.clone(), state.qdd.clone()) {
        Ok(spec) => spec,
        Err(e) => unreachable!("the seed's state is a valid motion: {e}"),
    };
    let names = ["j1", "j2", "j3"].map(String::from).to_vec();
    let mut loaded = LoadedRobot::new(robots::seed_scara(), "seed-scara".into(), names, SourceFormat::Toml);
    loaded.state = Some(state);
    loaded.motion = Some(LoadedMotion { spec, duration: Some(SEED_DURATION), samples_file: None });
    loaded
}

/// The Puma 560 ([`robots::puma560`]: the published rigid-body parameters,
/// two inertias no rigid body has among them, listed in its
/// `physical_warnings`), `puma560`, its joints named as
/// `examples/puma560.toml` names them: `waist`, `shoulder`, `elbow`,
/// `wrist_roll`, `wrist_bend`, `flange`. No state or motion.
///
/// ```
/// let puma = scara_run::builtin::puma560();
/// assert_eq!(puma.joint_names[1], "shoulder");
/// assert_eq!(puma.physical_warnings.len(), 2, "{:?}", puma.physical_warnings);
/// assert!(puma.physical_warnings[0].starts_with("built-in puma560: "));
/// ```
pub fn puma560() -> LoadedRobot {
    let names = ["waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "flange"].map(String::from).to_vec();
    let mut loaded = LoadedRobot::new(robots::puma560(), "puma560".into(), names, SourceFormat::Toml);
    // The published inertias, kept as they are: said as a file's would be.
    loaded.physical_warnings = loaded
        .robot
        .triangle_errors()
        .map(|e| format!("built-in puma560: {}; computed as given (as published)", loaded.describe(&e)))
        .collect();
    loaded
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use scara_core::{rnea_into, Friction, State, Workspace};

    use super::*;
    use scara_io::{load, to_capacity, AnyRobot, CAPACITY};

    #[test]
    fn the_seed_is_the_cores_robot_with_its_state_and_motion() {
        let seed = seed_scara();
        assert_eq!(seed.robot, robots::seed_scara::<{ CAPACITY }>());
        assert_eq!(
            (seed.name.as_str(), seed.joint_names.clone()),
            ("seed-scara", vec!["j1".into(), "j2".into(), "j3".into()])
        );
        let s = robots::SEED_STATE;
        let state = seed.state.clone().unwrap();
        assert_eq!((state.q, state.qd, state.qdd), (s.q.to_vec(), s.qd.to_vec(), s.qdd.to_vec()));
        let motion = seed.motion.clone().unwrap();
        assert_eq!(motion.duration, Some(0.25));
        assert_eq!(motion.spec.kind_name(), "constant-acceleration");
        // The motion starts at the state and keeps its acceleration: q(t) = q₀ + q̇₀ t + ½ q̈ t².
        let (q, qd, qdd) = motion.spec.sample_rows(&[0.0, 0.25]).unwrap();
        assert_eq!((&q[..3], &qd[..3], &qdd[..3]), (&s.q[..], &s.qd[..], &s.qdd[..]));
        for i in 0..3 {
            let t = 0.25;
            assert!((q[3 + i] - (s.q[i] + s.qd[i] * t + 0.5 * s.qdd[i] * t * t)).abs() < 1e-15);
        }
        assert!(seed.warnings.is_empty());
        assert_eq!(seed.describe(&scara_core::Error::SingularMassMatrix { joint: 2 }).split('"').nth(1), Some("j3"));
    }

    #[test]
    fn the_puma_is_the_cores_robot_named_as_its_example_file() {
        let puma = puma560();
        assert_eq!(puma.robot, robots::puma560::<{ CAPACITY }>());
        assert_eq!(puma.name, "puma560");
        assert!(puma.state.is_none() && puma.motion.is_none());
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/puma560.toml");
        let file = load(&path).unwrap();
        assert_eq!((&file.name, &file.joint_names), (&puma.name, &puma.joint_names));
        // The file is the same robot: the same torques at its ready pose, moving.
        let state = file.state.unwrap();
        let tau = |robot: &AnyRobot| {
            // A small scratch: the loader's capacity would overflow a test thread's stack.
            let robot: scara_core::Robot<6> = to_capacity(robot).unwrap();
            let mut tau = vec![0.0; 6];
            let qd = [0.3, -0.2, 0.5, 1.0, -0.7, 0.4];
            rnea_into(&robot, &mut Workspace::new(), &State::new(&state.q, &qd), &qd, Friction::Included, &mut tau)
                .unwrap();
            tau
        };
        let (a, b) = (tau(&puma.robot), tau(&file.robot));
        assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-9), "{a:?} vs {b:?}");
    }
}

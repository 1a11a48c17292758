//! The robot-file keys of the robots users have: drives, asymmetric Coulomb
//! friction, a payload, strict loading, the tool on a named link, and a
//! URDF's links and fixed joints as named frames. Errors point at the key's
//! line and name the joint.

// LoadError carries its excerpt and help, as the library does (see its lib.rs).

use std::path::Path;

use scara_core::nalgebra::{Isometry3, Matrix4, Translation3, UnitQuaternion, Vector3};
use scara_core::{frame_pose, rnea_into, Drive, Frame, Friction, Link, Quantity, Robot, State, Workspace};
use scara_io::{
    load_str, load_str_with, to_capacity, to_toml, AnyRobot, LoadOptions, LoadedRobot, MotorEnvelope, SourceFormat,
};

// The loaded robots are boxed: a robot of the loader's capacity is over
// 100 kB, and an unoptimised build keeps each value a test holds (and each
// `Result` it unwraps) in the test's frame, more than a test thread's stack.

fn toml(text: &str) -> scara_io::Result<Box<LoadedRobot>> {
    load_str(text, SourceFormat::Toml, Some(Path::new("arm.toml"))).map(Box::new)
}

fn urdf(text: &str) -> Box<LoadedRobot> {
    load_str(text, SourceFormat::Urdf, Some(Path::new("arm.urdf"))).map(Box::new).unwrap()
}

/// [`load_str_with`], boxed.
fn load_with(
    text: &str,
    format: SourceFormat,
    path: Option<&Path>,
    options: &LoadOptions,
) -> scara_io::Result<Box<LoadedRobot>> {
    load_str_with(text, format, path, options).map(Box::new)
}

/// The 1-based line of the first line of `text` that starts with `start`.
fn line_of(text: &str, start: &str) -> usize {
    1 + text.lines().position(|l| l.trim_start().starts_with(start)).unwrap_or_else(|| panic!("no line {start}"))
}

/// The robot in a small model: a scratch of 128 joints is too large for a
/// test thread's stack.
type Small = Robot<8>;

fn small(robot: &AnyRobot) -> Small {
    to_capacity(robot).unwrap()
}

fn rnea_of(robot: &AnyRobot, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
    let mut tau = vec![0.0; robot.dof()];
    rnea_into(&small(robot), &mut Workspace::new(), &State::new(q, qd), qdd, Friction::Included, &mut tau).unwrap();
    tau
}

fn pose_of(robot: &AnyRobot, q: &[f64], frame: Frame) -> Matrix4<f64> {
    frame_pose(&small(robot), q, frame).unwrap()
}

fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths differ");
    let scale = a.iter().chain(b).fold(1.0_f64, |m, x| m.max(x.abs()));
    let diff = a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(diff <= tol * scale, "{what}: {a:?} vs {b:?} differ by {diff:e}");
}

const DRIVEN: &str = r#"name = "driven"
[[joints]]
name = "shoulder"
a = 0.3
mass = 1.5
com = [-0.15, 0, 0]
viscous = 0.1
coulomb = 0.4

[[joints]]
name = "elbow"
a = 0.2
mass = 0.5
com = [-0.1, 0, 0.01]
inertia = [0.002, 0.003, 0.004, 0, 0, 0]
coulomb = [0.3, -0.1]
armature = 0.01
gear_ratio = -62.6
motor_inertia = 2e-4
motor_viscous = 1.5e-3
motor_coulomb = [0.395, -0.435]

[[joints]]
name = "wrist"
type = "prismatic"
alpha = 1.2
mass = 0.2
coulomb = 1
motor_coulomb = 0.05
"#;

#[test]
fn drive_keys_read_as_the_toolbox_writes_them() {
    let loaded = toml(DRIVEN).unwrap();
    let joints = loaded.robot.joints();
    assert_eq!(joints[0].friction.coulomb, [0.4, -0.4], "one Coulomb value is the same both ways");
    assert_eq!(joints[0].friction.viscous, 0.1);
    assert_eq!(joints[0].drive, Drive::default());
    assert_eq!(joints[1].friction.coulomb, [0.3, -0.1]);
    assert_eq!(joints[1].armature, 0.01);
    let elbow = Drive { gear_ratio: -62.6, motor_inertia: 2e-4, motor_viscous: 1.5e-3, motor_coulomb: [0.395, -0.435] };
    assert_eq!(joints[1].drive, elbow);
    assert_eq!(joints[2].friction.coulomb, [1.0, -1.0], "an integer is a number");
    assert_eq!(joints[2].drive.motor_coulomb, [0.05, -0.05]);
    assert_eq!(joints[2].drive.gear_ratio, 1.0, "no gearbox by default");
    assert!(loaded.physical_warnings.is_empty());
}

/// `DRIVEN` with the line that starts with `key` replaced by `with`.
fn driven_with(key: &str, with: &str) -> (String, usize) {
    let line = line_of(DRIVEN, key);
    let text: String = DRIVEN
        .lines()
        .enumerate()
        .map(|(i, l)| if i + 1 == line { format!("{with}\n") } else { format!("{l}\n") })
        .collect();
    (text, line)
}

#[test]
fn bad_drive_keys_are_located_at_their_line_with_the_joint() {
    let cases = [
        ("coulomb = [0.3", "coulomb = [0.3, 0.1]", "coulomb", "negative speed"),
        ("motor_coulomb = [0.395", "motor_coulomb = [0.395, 0.2]", "motor_coulomb", "negative speed"),
        ("coulomb = [0.3", "coulomb = \"high\"", "coulomb", "neither a number nor two numbers"),
        ("coulomb = [0.3", "coulomb = [1, 2, 3]", "coulomb", "neither a number nor two numbers"),
        ("motor_coulomb = [0.395", "motor_coulomb = [0.395, nan]", "motor_coulomb", "not a finite number"),
        ("coulomb = [0.3", "coulomb = -0.3", "coulomb", "must be zero or positive"),
        ("motor_inertia", "motor_inertia = -2e-4", "motor_inertia", "must be zero or positive"),
        ("motor_viscous", "motor_viscous = -1", "motor_viscous", "must be zero or positive"),
        ("gear_ratio", "gear_ratio = 1e200", "gear_ratio²·motor_inertia", "gear_ratio²·motor_inertia is not a finite"),
        ("gear_ratio", "gear_ratio = 0", "gear_ratio", "a motor that never turns"),
        ("armature", "armature = \"x\"", "armature", "armature is string, not a number"),
        ("gear_ratio", "gear_ratio = [1, 2]", "gear_ratio", "gear_ratio is array, not a number"),
        ("gear_ratio", "gear_ratio = -0.0", "gear_ratio", "a motor that never turns"),
    ];
    for (key, with, quantity, says) in cases {
        let (text, line) = driven_with(key, with);
        let e = toml(&text).unwrap_err();
        assert_eq!(e.line, Some(line), "{with}: {e}");
        assert_eq!(e.joint.as_deref(), Some("elbow"), "{with}: {e}");
        assert_eq!(e.quantity.as_deref(), Some(quantity), "{with}: {e}");
        assert!(e.to_string().contains(says), "{with}: {e}");
        assert!(e.to_string().contains(&format!("arm.toml:{line}")), "{with}: {e}");
    }
    // Without the motor's inertia, its friction is what overflows.
    let text = DRIVEN.replace("motor_inertia = 2e-4", "motor_inertia = 0").replace("-62.6", "1e160");
    let e = toml(&text).unwrap_err();
    assert_eq!(
        (e.line, e.quantity.as_deref()),
        (Some(line_of(DRIVEN, "gear_ratio")), Some(Quantity::ReflectedFriction.name())),
        "{e}"
    );
    assert!(e.to_string().contains("gear_ratio²·motor_viscous or |gear_ratio|·motor_coulomb is not a finite"), "{e}");
    // A gear ratio without a motor reflects nothing, however large.
    for g in ["1e200", "1e300", "0"] {
        let text = DRIVEN.replace("viscous = 0.1\n", &format!("viscous = 0.1\ngear_ratio = {g}\n"));
        let loaded = toml(&text).unwrap_or_else(|e| panic!("gear_ratio = {g}: {e}"));
        assert_eq!(loaded.robot.joints()[0].total_armature(), 0.0);
    }
}

#[test]
fn a_motor_envelope_is_read_motor_side_beside_the_drive() {
    let text = DRIVEN.replace(
        "motor_coulomb = [0.395, -0.435]\n",
        "motor_coulomb = [0.395, -0.435]\nmotor_rated_torque = 0.32\nmotor_peak_torque = 1\nmotor_max_speed = 420\n",
    );
    let loaded = toml(&text).unwrap();
    let given = MotorEnvelope { rated_torque: Some(0.32), peak_torque: Some(1.0), max_speed: Some(420.0) };
    assert_eq!(
        [loaded.motor(0), loaded.motor(1), loaded.motor(2)],
        [MotorEnvelope::default(), given, MotorEnvelope::default()]
    );
    // In degrees too the motor's speed is rad/s, as the drive's other motor-side keys.
    let deg = text.replace("name = \"driven\"\n", "name = \"driven\"\nangles = \"deg\"\n");
    assert_eq!(toml(&deg).unwrap().motor(1), given);
    assert!(toml(DRIVEN).unwrap().motors.is_empty(), "no envelope given, none held");
    // URDF has no place for it: said, not silently dropped.
    let (_, warnings) = scara_io::to_urdf(&loaded, "scara-io tests");
    assert!(warnings.iter().any(|w| w.contains("joint \"elbow\"'s motor envelope")), "{warnings:?}");
    assert!(!warnings.iter().any(|w| w.contains("\"wrist\"'s motor envelope")), "{warnings:?}");
}

#[test]
fn bad_motor_envelopes_are_located_at_their_line_with_the_joint() {
    let base = DRIVEN.replace(
        "motor_coulomb = [0.395, -0.435]\n",
        "motor_coulomb = [0.395, -0.435]\nmotor_rated_torque = 0.32\nmotor_peak_torque = 1\nmotor_max_speed = 420\n",
    );
    let cases = [
        ("motor_rated_torque", "motor_rated_torque = -0.32", "motor_rated_torque", "must be positive"),
        ("motor_rated_torque", "motor_rated_torque = 0", "motor_rated_torque", "must be positive"),
        ("motor_peak_torque", "motor_peak_torque = 0.1", "motor_peak_torque", "below motor_rated_torque 0.32"),
        ("motor_max_speed", "motor_max_speed = inf", "motor_max_speed", "not a finite number"),
        ("motor_max_speed", "motor_max_speed = nan", "motor_max_speed", "not a finite number"),
        ("motor_max_speed", "motor_max_speed = \"3000 rpm\"", "motor_max_speed", "string"),
        ("motor_max_speed", "motor_max_sped = 420", "motor_max_sped", "did you mean `motor_max_speed`"),
    ];
    for (key, with, quantity, says) in cases {
        let line = line_of(&base, key);
        let text: String = base
            .lines()
            .enumerate()
            .map(|(i, l)| if i + 1 == line { format!("{with}\n") } else { format!("{l}\n") })
            .collect();
        let e = toml(&text).unwrap_err();
        assert_eq!(e.joint.as_deref(), Some("elbow"), "{with}: {e}");
        assert_eq!(e.quantity.as_deref(), Some(quantity), "{with}: {e}");
        let told = format!("{e} {}", e.help.as_deref().unwrap_or_default());
        assert!(told.contains(says), "{with}: {told}");
        let at = line_of(&text, quantity);
        assert_eq!(e.line, Some(at), "{with}: {e}");
        assert!(e.to_string().contains(&format!("arm.toml:{at}")), "{with}: {e}");
    }
    // A motor behind a gear ratio of 0 never turns, as a motor's inertia or friction there would not.
    let text = DRIVEN.replace("viscous = 0.1\n", "viscous = 0.1\ngear_ratio = 0\nmotor_max_speed = 300\n");
    let e = toml(&text).unwrap_err();
    assert_eq!((e.joint.as_deref(), e.quantity.as_deref()), (Some("shoulder"), Some("motor_max_speed")), "{e}");
    assert_eq!(e.line, Some(line_of(&text, "motor_max_speed")), "{e}");
    assert!(e.to_string().contains("never turns"), "{e}");
}

#[test]
fn a_payload_is_read_in_components_or_as_a_shape() {
    let text = format!(
        "{}\n[payload]\nmass = 2.0\ncom = [0, 0.01, 0.1]\ninertia = [0.01, 0.02, 0.025, 0.001, 0, 0]\n",
        DRIVEN.replace("name = \"driven\"\n", "name = \"driven\"\ntool = { xyz = [0, 0, 0.1] }\n")
    );
    let loaded = toml(&text).unwrap();
    let com = Vector3::new(0.0, 0.01, 0.1);
    assert_eq!(loaded.robot.payload(), Link::from_components(2.0, com, [0.01, 0.02, 0.025, 0.001, 0.0, 0.0]));
    let sphere = text.replace("[0.01, 0.02, 0.025, 0.001, 0, 0]", "{ sphere = { radius = 0.05 } }");
    assert_eq!(toml(&sphere).unwrap().robot.payload(), Link::sphere(2.0, 0.05, com));
    let point = text.replace("inertia = [0.01, 0.02, 0.025, 0.001, 0, 0]\n", "");
    assert_eq!(toml(&point).unwrap().robot.payload(), Link::point_mass(2.0, com));
    // The payload's mass weighs on the robot.
    let without = toml(DRIVEN).unwrap();
    let q = [0.3, -0.2, 0.05];
    assert_ne!(rnea_of(&loaded.robot, &q, &[0.0; 3], &[0.0; 3]), rnea_of(&without.robot, &q, &[0.0; 3], &[0.0; 3]));

    let shape = text.replace("[0.01, 0.02, 0.025, 0.001, 0, 0]", "{ cone = { radius = 0.05 } }");
    let e = toml(&shape).unwrap_err();
    assert_eq!(
        (e.line, e.quantity.as_deref(), e.joint.as_deref()),
        (Some(line_of(&shape, "inertia = { cone")), Some("inertia"), None)
    );
    let negative = text.replace("mass = 2.0", "mass = -2.0");
    let e = toml(&negative).unwrap_err();
    assert!(e.to_string().contains("payload: mass is -2, but must be zero or positive"), "{e}");
    assert_eq!(e.line, Some(line_of(&negative, "[payload]")), "{e}");
    let indefinite = text.replace("[0.01, 0.02, 0.025, 0.001, 0, 0]", "[-0.01, 0.02, 0.025, 0, 0, 0]");
    let e = toml(&indefinite).unwrap_err();
    assert!(e.to_string().contains("payload"), "{e}");
    assert!(e.line.is_some(), "{e}");
    let unknown = text.replace("com = [0, 0.01, 0.1]", "centre = [0, 0.01, 0.1]");
    let e = toml(&unknown).unwrap_err();
    assert_eq!(e.line, Some(line_of(&unknown, "centre")), "{e}");
}

/// A two-joint arm whose elbow link has the Puma 560's link-3 moments,
/// which break the triangle inequality (0.086 > 0.066 + 0.0125).
const NOT_RIGID: &str = r#"[[joints]]
name = "shoulder"
a = 0.4
mass = 2.0

[[joints]]
name = "elbow"
a = 0.3
mass = 4.8
inertia = [0.066, 0.086, 0.0125, 0, 0, 0]
"#;

#[test]
fn the_triangle_inequality_warns_unless_strict() {
    let line = line_of(NOT_RIGID, "inertia");
    let loaded = toml(NOT_RIGID).unwrap();
    assert_eq!(loaded.physical_warnings.len(), 1, "{:?}", loaded.physical_warnings);
    let warning = &loaded.physical_warnings[0];
    for part in [&format!("arm.toml:{line}") as &str, "elbow", "[0.066, 0.086, 0.0125] kg·m²", "computed as given"] {
        assert!(warning.contains(part), "{part:?} missing from {warning}");
    }
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    for strict in [
        toml(&format!("strict = true\n{NOT_RIGID}")).unwrap_err(),
        load_with(NOT_RIGID, SourceFormat::Toml, None, &LoadOptions { strict: true, tool: None }).unwrap_err(),
    ] {
        assert_eq!(strict.joint.as_deref(), Some("elbow"), "{strict}");
        assert_eq!(strict.quantity.as_deref(), Some("inertia"), "{strict}");
        assert!(strict.line.is_some_and(|l| l == line || l == line + 1), "{strict}");
        assert!(strict.help.as_deref().unwrap_or_default().contains("strict"), "{strict}");
    }
    assert!(toml(&format!("strict = false\n{NOT_RIGID}")).is_ok());
    // A rigid body's inertia passes strict loading.
    let rigid = NOT_RIGID.replace("0.086", "0.07");
    assert!(toml(&format!("strict = true\n{rigid}")).unwrap().physical_warnings.is_empty());
}

#[test]
fn the_tool_may_sit_on_a_named_joints_link() {
    let text = format!("tool = {{ xyz = [0, 0, 0.1], link = \"elbow\" }}\n{DRIVEN}");
    let loaded = toml(&text).unwrap();
    assert_eq!(loaded.robot.tool_parent(), 1);
    assert_eq!(loaded.robot.tool(), Isometry3::translation(0.0, 0.0, 0.1));
    let bad = text.replace("link = \"elbow\"", "link = \"elbo\"");
    let e = toml(&bad).unwrap_err();
    assert_eq!((e.line, e.quantity.as_deref()), (Some(1), Some("tool")), "{e}");
    assert!(e.help.as_deref().unwrap_or_default().contains("did you mean \"elbow\""), "{e:?}");
    let base = format!("base = {{ link = \"elbow\" }}\n{DRIVEN}");
    let e = toml(&base).unwrap_err();
    assert_eq!((e.line, e.quantity.as_deref()), (Some(1), Some("base")), "{e}");
    // The loader's option picks a joint's link frame as the tool.
    let options = LoadOptions { strict: false, tool: Some("shoulder".into()) };
    let chosen = load_with(DRIVEN, SourceFormat::Toml, None, &options).unwrap();
    assert_eq!((chosen.robot.tool_parent(), chosen.robot.tool()), (0, Isometry3::identity()));
    let options = LoadOptions { strict: false, tool: Some("sholder".into()) };
    let e = load_with(DRIVEN, SourceFormat::Toml, Some(Path::new("arm.toml")), &options).unwrap_err();
    assert!(e.to_string().contains("tool \"sholder\" is not a frame of the robot"), "{e}");
    assert!(e.help.as_deref().unwrap_or_default().contains("did you mean \"shoulder\""), "{e:?}");
}

fn origin(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(Vector3::from(xyz)),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

fn about(axis: [f64; 3], q: f64) -> Isometry3<f64> {
    let axis = scara_core::nalgebra::Unit::new_normalize(Vector3::from(axis));
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&axis, q))
}

/// A UR-like chain: its last moving link carries `flange` and `tool0` on
/// fixed joints (as ur_description writes them), and a `sensor` hangs off
/// it nearer; the base carries ROS-Industrial's `base` frame, turned by π.
const UR_LIKE: &str = r#"<?xml version="1.0"?>
<robot name="ur_like">
  <link name="base_link"><inertial><mass value="4"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="base"/>
  <joint name="base_link-base_fixed_joint" type="fixed">
    <parent link="base_link"/><child link="base"/><origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <link name="shoulder_link"><inertial><mass value="3.7"/><origin xyz="0 0 0.01"/><inertia ixx="0.01" iyy="0.01" izz="0.007" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/><origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="150" velocity="3.15"/>
  </joint>
  <link name="upper_arm_link"><inertial><mass value="8.4"/><origin xyz="0 0 0.28"/><inertia ixx="0.22" iyy="0.22" izz="0.015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/><origin xyz="0 0.13585 0" rpy="0 1.570796325 0"/>
    <axis xyz="0 1 0"/><limit lower="-6.28" upper="6.28" effort="150" velocity="3.15"/>
  </joint>
  <link name="wrist_3_link"><inertial><mass value="0.19"/><origin xyz="0 0.06 0"/><inertia ixx="0.0002" iyy="0.0002" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="wrist_3_link"/><origin xyz="0 -0.1197 0.425" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-6.28" upper="6.28" effort="28" velocity="3.2"/>
  </joint>
  <link name="flange"/>
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/><origin xyz="0 0.0823 0" rpy="0 0 1.570796325"/>
  </joint>
  <link name="tool0"/>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/><child link="tool0"/><origin xyz="0 0 0" rpy="1.570796325 0 1.570796325"/>
  </joint>
  <link name="sensor"/>
  <joint name="wrist_3-sensor" type="fixed">
    <parent link="wrist_3_link"/><child link="sensor"/><origin xyz="0.02 0 0.01" rpy="0 0.5 0"/>
  </joint>
</robot>
"#;

/// World poses of wrist_3_link, flange and tool0 at q, composed from the
/// URDF's origins and axes by hand.
fn by_hand(q: &[f64]) -> [Isometry3<f64>; 3] {
    let pan = origin([0.0, 0.0, 0.089159], [0.0; 3]) * about([0.0, 0.0, 1.0], q[0]);
    let lift = pan * origin([0.0, 0.13585, 0.0], [0.0, 1.570796325, 0.0]) * about([0.0, 1.0, 0.0], q[1]);
    let wrist = lift * origin([0.0, -0.1197, 0.425], [0.3, 0.0, 0.0]) * about([0.0, 1.0, 0.0], q[2]);
    let flange = wrist * origin([0.0, 0.0823, 0.0], [0.0, 0.0, 1.570796325]);
    let tool0 = flange * origin([0.0; 3], [1.570796325, 0.0, 1.570796325]);
    [wrist, flange, tool0]
}

fn close_poses(a: &Matrix4<f64>, b: &Isometry3<f64>, what: &str) {
    assert_close(a.as_slice(), b.to_homogeneous().as_slice(), 1e-12, what);
}

#[test]
fn a_urdfs_links_and_fixed_joints_are_named_frames_and_tool0_is_the_tool() {
    let loaded = urdf(UR_LIKE);
    let names = loaded.frame_names();
    for name in [
        "base_link",
        "base",
        "base_link-base_fixed_joint",
        "shoulder_link",
        "upper_arm_link",
        "wrist_3_link",
        "flange",
        "wrist_3-flange",
        "tool0",
        "flange-tool0",
        "sensor",
        "wrist_3-sensor",
        "shoulder_pan_joint",
        "tool",
    ] {
        assert!(names.contains(&name), "{name} is not among {names:?}");
        assert!(loaded.frame(name).is_ok(), "{name}");
    }
    assert_eq!(loaded.robot.dof(), 3);
    assert_eq!(loaded.robot.tool_parent(), 2);
    for q in [[0.0, 0.0, 0.0], [0.3, -1.1, 2.0], [-2.5, 0.7, -0.4]] {
        let [wrist, flange, tool0] = by_hand(&q);
        let pose = |frame: Frame| pose_of(&loaded.robot, &q, frame);
        close_poses(&pose(Frame::Tool), &tool0, "the default tool is tool0");
        close_poses(&pose(loaded.frame("tool0").unwrap()), &tool0, "tool0");
        close_poses(&pose(loaded.frame("flange-tool0").unwrap()), &tool0, "the fixed joint flange-tool0");
        close_poses(&pose(loaded.frame("flange").unwrap()), &flange, "flange");
        close_poses(&pose(loaded.frame("wrist_3_link").unwrap()), &wrist, "wrist_3_link");
        close_poses(&pose(loaded.frame("wrist_3_joint").unwrap()), &wrist, "wrist_3_joint's link frame");
        // A URDF link called `base` is that link, not frame 0.
        close_poses(&pose(loaded.frame("base").unwrap()), &origin([0.0; 3], [0.0, 0.0, std::f64::consts::PI]), "base");
        close_poses(&pose(loaded.frame("base_link").unwrap()), &Isometry3::identity(), "base_link");
    }
    // The loader's option moves the tool to another frame.
    let options = LoadOptions { strict: false, tool: Some("flange".into()) };
    let on_flange = load_with(UR_LIKE, SourceFormat::Urdf, None, &options).unwrap();
    let q = [0.3, -1.1, 2.0];
    close_poses(&pose_of(&on_flange.robot, &q, Frame::Tool), &by_hand(&q)[1], "tool on flange");
    for fixed in ["base_link", "base"] {
        let options = LoadOptions { strict: false, tool: Some(fixed.into()) };
        let e = load_with(UR_LIKE, SourceFormat::Urdf, None, &options).unwrap_err();
        assert!(e.to_string().contains("fixed to the base"), "{e}");
    }
}

#[test]
fn written_as_toml_a_robot_keeps_its_drives_payload_and_tool_link() {
    let text = format!(
        "tool = {{ xyz = [0.01, 0, 0.1], rpy = [0.1, 0.2, 0.3], link = \"elbow\" }}\n{DRIVEN}\n[payload]\nmass = \
         2.0\ncom = [0, 0.01, 0.1]\ninertia = [0.01, 0.02, 0.025, 0.001, 0, 0]\n"
    );
    let loaded = toml(&text).unwrap();
    let written = to_toml(&loaded, "scara-io tests");
    let again = toml(&written).unwrap_or_else(|e| panic!("{e}\n{written}"));
    let (a, b) = (&loaded.robot, &again.robot);
    assert_eq!(b.tool_parent(), 1, "{written}");
    assert_eq!(a.payload(), b.payload(), "{written}");
    for (x, y) in a.joints().iter().zip(b.joints()) {
        assert_eq!((x.friction, x.armature, x.drive), (y.friction, y.armature, y.drive), "{written}");
    }
    let states = [
        ([0.3, -0.2, 0.05], [0.5, -1.0, 0.2], [1.0, 2.0, -3.0]),
        ([-1.0, 2.0, -0.1], [-0.5, 0.0, -0.2], [0.0, -2.0, 3.0]),
    ];
    for (q, qd, qdd) in states {
        assert_close(&rnea_of(a, &q, &qd, &qdd), &rnea_of(b, &q, &qd, &qdd), 1e-12, "τ after a round trip");
        let tool = |r: &AnyRobot| pose_of(r, &q, Frame::Tool);
        assert_close(tool(a).as_slice(), tool(b).as_slice(), 1e-12, "the tool after a round trip");
    }
    // The URDF's tool0, written and read again.
    let ur = urdf(UR_LIKE);
    let again = toml(&to_toml(&ur, "scara-io tests")).unwrap();
    let q = [0.3, -1.1, 2.0];
    close_poses(&pose_of(&again.robot, &q, Frame::Tool), &by_hand(&q)[2], "tool0 written as TOML");
}

#[test]
fn every_joint_parameter_is_written_and_read_back() {
    use scara_io::parameters::{Access, PARAMETERS};
    let mut loaded = toml(DRIVEN).unwrap();
    let mut joints = loaded.robot.joints().to_vec();
    for (k, p) in PARAMETERS.iter().enumerate() {
        let x = 0.1 + k as f64 / 7.0;
        match p.access {
            Access::Number { set, .. } => set(&mut joints[0], x),
            Access::Coulomb { set, .. } => set(&mut joints[0], [x, -x / 3.0]),
            Access::Limits { set, .. } => set(&mut joints[0], Some([-x, f64::INFINITY])),
            Access::OptionalNumber { set, .. } => set(&mut joints[0], Some(x)),
        }
    }
    loaded.robot = AnyRobot::tree(&joints).unwrap();
    let text = to_toml(&loaded, "scara-cli convert");
    let back = toml(&text).unwrap();
    for p in &PARAMETERS {
        assert!(text.contains(&format!("\n{} = ", p.key)), "{} is not written: {text}", p.key);
        for (i, joint) in joints.iter().enumerate() {
            assert_eq!(p.get(&back.robot.joints()[i]), p.get(joint), "{} of joint {i}", p.key);
        }
    }
}

#[test]
fn a_written_robot_file_keeps_its_motion() {
    let motions = [
        "[motion]\ntype = \"constant-acceleration\"\nduration = 0.75\nq0 = [0.1, -0.2, 0.03]\nqdd = [1, 2, 0.3]\n",
        "[motion]\ntype = \"cubic\"\nangles = \"deg\"\ntimes = [0, 0.4, 1]\nq = [[0, 10, 0.1], [20, -10, 0.2], [0, 0, 0]]\n",
        "[motion]\ntype = \"quintic\"\ntimes = [0, 1]\nq = [[0, 0, 0], [1, 1, 0.1]]\nqd = [[0, 0.5, 0], [0, 0, 0]]\nqdd = [[0, 0, 1e-300], [0, 0, 0]]\n",
    ];
    for motion in motions {
        let text = format!("{DRIVEN}\n{motion}");
        let loaded = toml(&text).unwrap_or_else(|e| panic!("{motion}: {e}"));
        let written = to_toml(&loaded, "scara-cli convert");
        let back = toml(&written).unwrap_or_else(|e| panic!("{written}: {e}"));
        assert!(loaded.motion.is_some(), "{motion}");
        assert_eq!(back.motion, loaded.motion, "{written}");
    }
}

#[test]
fn every_example_robot_loads_on_a_test_threads_stack() {
    // An unoptimised loader once kept a dozen copies of the 130 kB model in
    // its frames: a load took more stack than a thread is given by default.
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut loaded = 0;
    for entry in std::fs::read_dir(&examples).unwrap() {
        let path = entry.unwrap().path();
        if matches!(path.extension().and_then(|e| e.to_str()), Some("toml" | "urdf" | "xml")) {
            let robot = scara_io::load(&path).map(Box::new).unwrap_or_else(|e| panic!("{e}"));
            assert!(robot.robot.dof() > 0, "{}", path.display());
            loaded += 1;
        }
    }
    assert!(loaded >= 5, "{loaded} example robots");
}

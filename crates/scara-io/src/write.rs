//! Writers: any loaded robot as URDF, and as TOML (its DH table where it
//! is one, else URDF-style placements), the TOML exact for every robot.
//!
//! URDF goes through a tree form in which each link frame is the moved joint
//! frame turned by the rotation of the user's link frame. A URDF link frame
//! must sit on its joint's axis, so where the user's frame does not (a DH
//! frame i lies a_i along x from joint i's axis) the offset moves into the
//! link's centre of mass and the children's origins; the dynamics are the
//! same, and a URDF loaded and written again keeps its own frames. A TOML
//! file can state the model's own frames, so it keeps every link frame.

use std::collections::HashSet;
use std::fmt::Write as _;

use scara_core::motion::Interpolation;
use scara_core::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use scara_core::{Drive, Joint, JointFriction, JointType, Limits, Link};

use crate::dh::{exact_dh_table, DhRow};
use crate::error::escape_controls;
use crate::motion_spec::{LoadedMotion, MotionNumbers};
use crate::motor::MOTOR_KEYS;
use crate::names::{printable, writable, FRAME_NAMES, NAME_LENGTH};
use crate::parameters::{Parameter, Value, PARAMETERS};
use crate::pose::{axis_joint, exact_rpy, quaternion_numbers, to_xyz_rpy, unit_quaternion};
use crate::robot::{joint_type_name, LoadedRobot, SourceFormat, DEFAULT_GRAVITY};
use crate::urdf::elements::without_dust;

struct TreeJoint {
    name: String,
    kind: JointType,
    parent: Option<usize>,
    origin: Isometry3<f64>,
    axis: Vector3<f64>,
    link: Link,
    limits: Limits,
    friction: JointFriction,
    armature: f64,
    drive: Drive,
}

fn rotation_part(pose: &Isometry3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), pose.rotation)
}

/// Joint names both formats load back: the loaded names, except that an
/// empty one, one holding characters that do not print as themselves (each
/// becomes `_`), a longer one than a robot file allows, `base` or `tool`
/// (the robot's frames, and the written link `base_link` and joint `tool`),
/// and a repeated one get a name of their own; with each (old, new) pair renamed.
pub(crate) fn writable_names(names: &[String]) -> (Vec<String>, Vec<(String, String)>) {
    let mut used: HashSet<String> = HashSet::new();
    let mut out = Vec::with_capacity(names.len());
    let mut renamed = Vec::new();
    // A name a later joint keeps is not taken by an earlier renamed one.
    let kept: HashSet<&str> = names.iter().map(String::as_str).collect();
    for (i, name) in names.iter().enumerate() {
        let mut base = writable(name);
        if base.is_empty() {
            base = format!("j{}", i + 1);
        }
        if FRAME_NAMES.contains(&base.as_str()) {
            base.push_str("_joint");
        }
        let candidate = if base == *name && !used.contains(&base) {
            base
        } else {
            fresh(&base, |c| used.contains(c) || (c != name && kept.contains(c)))
        };
        if candidate != *name {
            renamed.push((name.clone(), candidate.clone()));
        }
        used.insert(candidate.clone());
        out.push(candidate);
    }
    (out, renamed)
}

/// `base`, or else `base_2`, `base_3`, … (cut to stay within a name's
/// length): the first that is not `taken`.
pub(crate) fn fresh(base: &str, taken: impl Fn(&str) -> bool) -> String {
    if !taken(base) {
        return base.to_string();
    }
    let stem: String = base.chars().take(NAME_LENGTH - 8).collect();
    (2..).map(|k| format!("{stem}_{k}")).find(|c| !taken(c)).expect("a free name")
}

/// The robot's name as written: [`writable`], and `robot` for an empty one.
pub(crate) fn robot_name(name: &str) -> String {
    match writable(name) {
        n if n.is_empty() => "robot".to_string(),
        n => n,
    }
}

/// The robot's name as an XML writer writes it, and the warnings of the
/// names it changes: the robot's and each of the joints `renamed` (see
/// [`writable_names`]).
pub(crate) fn renamings(loaded: &LoadedRobot, renamed: &[(String, String)]) -> (String, Vec<String>) {
    let mut warnings: Vec<String> = renamed
        .iter()
        .map(|(old, new)| format!("joint {} is written as {}: {}", shown(old), shown(new), RENAMED_WHY))
        .collect();
    let written_name = robot_name(&loaded.name);
    if written_name != loaded.name {
        warnings.push(format!(
            "the robot's name {} is written as {}: {}",
            shown(&loaded.name),
            shown(&written_name),
            NAME_WHY
        ));
    }
    (written_name, warnings)
}

/// Why the robot's name is written otherwise.
pub(crate) const NAME_WHY: &str = "a robot file's names are 1 to 256 characters, each printing as itself";

/// A name quoted for a warning or a comment: control characters escaped.
pub(crate) fn shown(name: &str) -> String {
    format!("\"{}\"", escape_controls(name))
}

/// The tree form, with the tool in its link's frame, and the base folded
/// into the roots' origins; the joints renamed as [`writable_names`] says.
fn tree(loaded: &LoadedRobot) -> (Vec<TreeJoint>, Isometry3<f64>, Vec<(String, String)>) {
    let (names, renamed) = writable_names(&loaded.joint_names);
    let robot = &loaded.robot;
    let joints = robot.joints();
    let turn: Vec<Isometry3<f64>> = joints.iter().map(|j| rotation_part(&j.link_frame)).collect();
    let out = joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let parent_side = match j.parent {
                Some(p) => turn[p].inverse() * joints[p].link_frame,
                None => robot.base(),
            };
            TreeJoint {
                name: names[i].clone(),
                kind: j.kind,
                parent: j.parent,
                origin: parent_side * j.placement * turn[i],
                axis: turn[i].inverse_transform_vector(&Vector3::z()),
                link: j.link.transformed(&(turn[i].inverse() * j.link_frame)),
                limits: j.limits,
                friction: j.friction,
                armature: j.armature,
                drive: j.drive,
            }
        })
        .collect();
    let on = robot.tool_parent();
    let tool = turn[on].inverse() * joints[on].link_frame * robot.tool();
    (out, tool, renamed)
}

/// Text as an XML attribute value between double quotes: markup escaped,
/// whitespace other than spaces as character references (attribute values
/// turn them into spaces otherwise), and the characters XML 1.0 cannot hold
/// at all (the other C0 controls, U+FFFE, U+FFFF) as U+FFFD.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => {
                let _ = write!(out, "&#{};", c as u32);
            }
            '\u{0}'..='\u{1f}' | '\u{fffe}' | '\u{ffff}' => out.push('\u{fffd}'),
            c if c.is_control() => {
                let _ = write!(out, "&#x{:x};", c as u32);
            }
            c => out.push(c),
        }
    }
    out
}

fn triple(v: [f64; 3]) -> String {
    format!("{} {} {}", without_dust(v[0]), without_dust(v[1]), without_dust(v[2]))
}

fn origin_xml(pose: &Isometry3<f64>) -> String {
    let (xyz, rpy) = to_xyz_rpy(pose);
    format!("<origin xyz=\"{}\" rpy=\"{}\"/>", triple(xyz), triple(rpy))
}

fn is_identity(pose: &Isometry3<f64>) -> bool {
    pose.translation.vector.norm() < 1e-15 && pose.rotation.angle() < 1e-15
}

fn inertial_xml(out: &mut String, link: &Link) {
    let i = &link.inertia;
    let _ = writeln!(out, "    <inertial>");
    let _ = writeln!(out, "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>", triple(link.com.into()));
    let _ = writeln!(out, "      <mass value=\"{}\"/>", link.mass);
    let _ = writeln!(
        out,
        "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>",
        without_dust(i[(0, 0)]),
        without_dust(i[(0, 1)]),
        without_dust(i[(0, 2)]),
        without_dust(i[(1, 1)]),
        without_dust(i[(1, 2)]),
        without_dust(i[(2, 2)])
    );
    let _ = writeln!(out, "    </inertial>");
}

/// Why a joint is written under another name.
pub(crate) const RENAMED_WHY: &str =
    "a robot file's joint names are unique, 1 to 256 characters each printing as itself, \
and not \"base\" or \"tool\"";

/// The effort (N·m or N) and velocity (rad/s or m/s) limit written to URDF
/// for a joint that has none: URDF requires both, and 0 would forbid motion.
pub(crate) const NO_LIMIT: f64 = 1e6;

/// The robot as URDF, for ROS, MuJoCo and Pinocchio, with the warnings of
/// what URDF cannot say (gravity other than (0, 0, −9.81), armature, a
/// joint without effort or velocity limits: these get 1e6).
///
/// Links are named `base_link` and `<joint>_link`, or `<joint>_link_2`, …
/// where a joint has that name, so that every frame the file names has a
/// name of its own; a tool frame other than the identity, on a link other
/// than the last or holding a payload becomes a fixed joint `tool` to a
/// link `tool_link` (which the URDF reader takes as the tool). The header
/// says who wrote the file (`writer`, e.g. `"scara-cli convert"`).
///
/// # Example
/// ```
/// use std::path::Path;
/// use scara_io::{load, load_str, to_urdf, SourceFormat};
/// let seed = load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
/// let (urdf, warnings) = to_urdf(&seed, "my program");
/// assert!(urdf.contains("<joint name=\"j3\" type=\"prismatic\">"), "{urdf}");
/// // The file's joints have no limits: URDF needs them, and is told so.
/// assert!(warnings.iter().any(|w| w.contains("1e6")), "{warnings:?}");
/// let back = load_str(&urdf, SourceFormat::Urdf, None)?;
/// assert_eq!((back.name, back.joint_names), (seed.name, seed.joint_names));
/// # Ok::<(), scara_io::LoadError>(())
/// ```
pub fn to_urdf(loaded: &LoadedRobot, writer: &str) -> (String, Vec<String>) {
    let (joints, tool, renamed) = tree(loaded);
    let (base_link, links, tool_link) = link_names(&joints);
    let (written_name, mut warnings) = renamings(loaded, &renamed);
    let g = loaded.robot.gravity();
    if (g - Vector3::from(DEFAULT_GRAVITY)).norm() > 1e-12 {
        let [x, y, z] = DEFAULT_GRAVITY;
        warnings.push(format!(
            "URDF has no gravity: this robot's gravity [{}, {}, {}] m/s² is not written (URDF users assume [{x}, {y}, {z}])",
            g.x, g.y, g.z
        ));
    }
    let link_name = |i: Option<usize>| match i {
        Some(i) => links[i].as_str(),
        None => base_link.as_str(),
    };
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\"?>");
    let _ = writeln!(out, "<!-- written by {}: link frames sit on their joints' axes -->", comment_text(writer));
    let _ = writeln!(out, "<robot name=\"{}\">", escape(&written_name));
    let _ = writeln!(out, "  <link name=\"{}\"/>", escape(&base_link));
    let mut unlimited = Vec::new();
    let mut forbidden = Vec::new();
    for (i, j) in joints.iter().enumerate() {
        if j.armature != 0.0 {
            warnings.push(format!(
                "URDF has no armature: joint \"{}\"'s armature {} is written as a comment only",
                j.name, j.armature
            ));
        }
        if j.drive != Drive::default() {
            warnings.push(format!(
                "URDF has no motors or gears: joint \"{}\"'s drive (gear_ratio, motor_inertia, motor_viscous, \
                 motor_coulomb) is not written",
                j.name
            ));
        }
        if loaded.motor(i).is_given() {
            warnings.push(format!(
                "URDF has no motors: joint \"{}\"'s motor envelope ({}) is not written",
                j.name,
                MOTOR_KEYS.join(", ")
            ));
        }
        let [forward, back] = j.friction.coulomb;
        if forward != -back {
            warnings.push(format!(
                "URDF friction is the same both ways: joint \"{}\"'s coulomb [{forward}, {back}] is written as {forward}",
                j.name
            ));
        }
        let _ = writeln!(out, "  <link name=\"{}\">", escape(link_name(Some(i))));
        inertial_xml(&mut out, &j.link);
        let _ = writeln!(out, "  </link>");
        let kind = match (j.kind, j.limits.position) {
            (JointType::Prismatic, _) => "prismatic",
            (JointType::Revolute, Some(_)) => "revolute",
            (JointType::Revolute, None) => "continuous",
        };
        let _ = writeln!(out, "  <joint name=\"{}\" type=\"{kind}\">", escape(&j.name));
        let _ = writeln!(out, "    <parent link=\"{}\"/>", escape(link_name(j.parent)));
        let _ = writeln!(out, "    <child link=\"{}\"/>", escape(link_name(Some(i))));
        let _ = writeln!(out, "    {}", origin_xml(&j.origin));
        let _ = writeln!(out, "    <axis xyz=\"{}\"/>", triple(j.axis.into()));
        // URDF requires limits on revolute and prismatic joints; a prismatic
        // joint without them gets a range no robot reaches.
        let [lower, upper] = j.limits.position.unwrap_or([-NO_LIMIT, NO_LIMIT]);
        // URDF requires effort and velocity too, and 0 would mean "cannot move"
        // to ROS controllers: a joint without them gets a placeholder no robot reaches.
        let effort = j.limits.effort.unwrap_or(NO_LIMIT);
        if j.limits.effort == Some(0.0) {
            forbidden.push(format!("\"{}\"", j.name));
        }
        let velocity = j.limits.velocity.unwrap_or(NO_LIMIT);
        if j.limits.effort.is_none() || j.limits.velocity.is_none() {
            unlimited.push(format!("\"{}\"", j.name));
        }
        if kind == "continuous" {
            let _ = writeln!(out, "    <limit effort=\"{effort}\" velocity=\"{velocity}\"/>");
        } else {
            let _ = writeln!(
                out,
                "    <limit lower=\"{lower}\" upper=\"{upper}\" effort=\"{effort}\" velocity=\"{velocity}\"/>"
            );
        }
        if j.friction.viscous != 0.0 || forward != 0.0 {
            let _ = writeln!(out, "    <dynamics damping=\"{}\" friction=\"{}\"/>", j.friction.viscous, forward);
        }
        if j.armature != 0.0 {
            let _ = writeln!(out, "    <!-- armature {} -->", j.armature);
        }
        let _ = writeln!(out, "  </joint>");
    }
    let payload = loaded.robot.payload();
    let on = loaded.robot.tool_parent();
    let has_payload = payload != Link::default();
    if !is_identity(&tool) || on != joints.len() - 1 || has_payload {
        if has_payload {
            // A fixed link's mass joins its parent's as the payload joins the tool's link.
            let _ = writeln!(out, "  <link name=\"{}\">", escape(&tool_link));
            inertial_xml(&mut out, &payload);
            let _ = writeln!(out, "  </link>");
        } else {
            let _ = writeln!(out, "  <link name=\"{}\"/>", escape(&tool_link));
        }
        let _ = writeln!(out, "  <joint name=\"tool\" type=\"fixed\">");
        let _ = writeln!(out, "    <parent link=\"{}\"/>", escape(link_name(Some(on))));
        let _ = writeln!(out, "    <child link=\"{}\"/>", escape(&tool_link));
        let _ = writeln!(out, "    {}", origin_xml(&tool));
        let _ = writeln!(out, "  </joint>");
    }
    let _ = writeln!(out, "</robot>");
    if !unlimited.is_empty() {
        warnings.push(format!(
            "URDF requires effort and velocity limits: joint{} {} without them get{} the placeholder {NO_LIMIT:e} \
             (N·m or N, rad/s or m/s)",
            if unlimited.len() == 1 { "" } else { "s" },
            unlimited.join(", "),
            if unlimited.len() == 1 { "s" } else { "" },
        ));
    }
    if !forbidden.is_empty() {
        warnings.push(format!(
            "URDF readers take effort=\"0\" as no limit: joint{} {} with effort_limit 0 read{} back without one",
            if forbidden.len() == 1 { "" } else { "s" },
            forbidden.join(", "),
            if forbidden.len() == 1 { "s" } else { "" },
        ));
    }
    (out, warnings)
}

/// The written links' names: the base's, each joint's child link and the
/// tool's, `base_link`, `<joint>_link` and `tool_link` where no joint (nor
/// the written fixed joint `tool`, nor an earlier link) has that name, so
/// that no two frames of the file share one.
fn link_names(joints: &[TreeJoint]) -> (String, Vec<String>, String) {
    let mut taken: HashSet<String> = joints.iter().map(|j| j.name.clone()).collect();
    taken.insert("tool".to_string());
    let mut claim = |base: &str| {
        let name = fresh(base, |c| taken.contains(c));
        taken.insert(name.clone());
        name
    };
    let base = claim("base_link");
    let suffixed = |name: &str| format!("{}_link", name.chars().take(NAME_LENGTH - 5).collect::<String>());
    let links = joints.iter().map(|j| claim(&suffixed(&j.name))).collect();
    let tool = claim("tool_link");
    (base, links, tool)
}

/// Text for an XML comment, which may not hold `--`: runs of `-` as one,
/// and characters that do not print as themselves left out.
pub(crate) fn comment_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars().filter(|&c| printable(c)) {
        if !(c == '-' && out.ends_with('-')) {
            out.push(c);
        }
    }
    out
}

fn toml_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Numbers as a TOML list, every digit kept (`-0` written as `0`), so that
/// the file loads back as the very numbers written.
fn toml_list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{:?}", x + 0.0)).collect();
    format!("[{}]", items.join(", "))
}

/// A rotation as a robot file states it: URDF roll-pitch-yaw angles where
/// they rebuild it bit for bit, else its unit quaternion, which always does.
enum WrittenRotation {
    Rpy([f64; 3]),
    Quat([f64; 4]),
}

impl WrittenRotation {
    fn of(rotation: &UnitQuaternion<f64>) -> Self {
        match exact_rpy(rotation) {
            Some(rpy) => WrittenRotation::Rpy(rpy),
            None => WrittenRotation::Quat(quaternion_numbers(rotation)),
        }
    }

    /// The rotation the loader reads back from the written numbers.
    fn read_back(&self) -> Option<UnitQuaternion<f64>> {
        match *self {
            WrittenRotation::Rpy(r) => Some(UnitQuaternion::from_euler_angles(r[0] + 0.0, r[1] + 0.0, r[2] + 0.0)),
            WrittenRotation::Quat(q) => unit_quaternion(q.map(|x| x + 0.0)),
        }
    }

    /// As the key of a pose: `rpy = […]` or `quat = […]`.
    fn key(&self) -> String {
        match self {
            WrittenRotation::Rpy(r) => format!("rpy = {}", toml_list(r)),
            WrittenRotation::Quat(q) => format!("quat = {}", toml_list(q)),
        }
    }
}

/// The keys of a pose, `xyz = […]` and its rotation, joined by `separator`.
fn pose_keys(pose: &Isometry3<f64>, separator: &str) -> String {
    let t = pose.translation.vector;
    format!("xyz = {}{separator}{}", toml_list(&[t.x, t.y, t.z]), WrittenRotation::of(&pose.rotation).key())
}

/// A pose as an inline table, with `more` keys after its own.
fn toml_pose(pose: &Isometry3<f64>, more: &str) -> String {
    format!("{{ {}{more} }}", pose_keys(pose, ", "))
}

/// The placement keys of a joint of `convention = "urdf"`: its origin
/// (xyz, rpy or quat) and axis where the loader rebuilds this very joint
/// from them, as it does a joint read from URDF; else the joint's frames in
/// the model's own terms, `placement` and `link_frame`, which state any
/// joint exactly.
fn urdf_placement(joint: &Joint) -> String {
    // A joint read from an axis: placement = origin · fold, link_frame = fold⁻¹.
    let origin = joint.placement * joint.link_frame;
    let rotation = WrittenRotation::of(&origin.rotation);
    let axis = joint.link_frame.inverse_transform_vector(&Vector3::z()).map(|x| x + 0.0);
    let t = origin.translation.vector.map(|x| x + 0.0);
    let rebuilt = rotation
        .read_back()
        .and_then(|r| axis_joint(joint.kind, Isometry3::from_parts(Translation3::from(t), r), axis));
    match rebuilt {
        Some(again) if again.placement == joint.placement && again.link_frame == joint.link_frame => {
            format!("xyz = {}\n{}\naxis = {}", toml_list(t.as_slice()), rotation.key(), toml_list(axis.as_slice()))
        }
        _ => format!(
            "placement = {}\nlink_frame = {}",
            toml_pose(&joint.placement, ""),
            toml_pose(&joint.link_frame, "")
        ),
    }
}

/// `[ixx, iyy, izz, ixy, ixz, iyz]` about the centre of mass.
fn toml_inertia(link: &Link) -> String {
    let m = &link.inertia;
    toml_list(&[m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]])
}

/// Parameter `p` of `joint` as a TOML value, `None` where it is the default.
fn toml_parameter(p: &Parameter, joint: &Joint) -> Option<String> {
    if !p.is_set(joint) {
        return None;
    }
    Some(match p.get(joint) {
        Value::Number(x) | Value::OptionalNumber(Some(x)) => format!("{x:?}"),
        Value::Coulomb([forward, back]) if forward == -back => format!("{forward:?}"),
        Value::Coulomb(pair) | Value::Limits(Some(pair)) => toml_list(&pair),
        Value::Limits(None) | Value::OptionalNumber(None) => return None,
    })
}

/// The robot as a TOML robot file, angles in radians, its header saying who
/// wrote it (`writer`, e.g. `"scara-cli convert"`): the one serialisation
/// of a robot, which loads back as this very robot, bit for bit (names a
/// robot file cannot hold aside, which are renamed and said so in a comment).
///
/// A chain of DH rows that did not come from URDF is written as its DH
/// table (`convention = "dh"` or `"mdh"`) where rows read back rebuild each
/// joint bit for bit. Every other robot, trees among them, is written with
/// `convention = "urdf"`: each joint's origin (xyz, rpy) and axis in its
/// parent's link frame where they rebuild the joint exactly, else its
/// `placement` and `link_frame`. A rotation is written as roll-pitch-yaw
/// angles where they rebuild it exactly, else as a unit quaternion (`quat`).
/// The named frames, the state and the motion (a sampled one with its
/// samples) are written too.
///
/// # Example
/// ```
/// use std::path::Path;
/// use scara_io::{load, load_str, to_toml, SourceFormat};
/// let arm = load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/arm_mdh.toml")))?;
/// let text = to_toml(&arm, "my program");
/// // A modified-DH robot is written as its DH table, and loads as the same robot.
/// assert!(text.contains("convention = \"mdh\""), "{text}");
/// let back = load_str(&text, SourceFormat::Toml, None)?;
/// assert_eq!((&back.robot, &back.joint_names), (&arm.robot, &arm.joint_names));
/// # Ok::<(), scara_io::LoadError>(())
/// ```
pub fn to_toml(loaded: &LoadedRobot, writer: &str) -> String {
    let robot = &loaded.robot;
    let dh = match exact_dh_table(robot) {
        Some(table) if loaded.format == SourceFormat::Toml => Some(table),
        _ => None,
    };
    let (names, renamed) = writable_names(&loaded.joint_names);
    let mut out = String::new();
    let _ = writeln!(out, "# written by {}", writable(writer));
    for (old, new) in &renamed {
        let _ = writeln!(out, "# joint {} is written as {}: {}", shown(old), shown(new), RENAMED_WHY);
    }
    let written_name = robot_name(&loaded.name);
    if written_name != loaded.name {
        let _ = writeln!(
            out,
            "# the robot's name {} is written as {}: {}",
            shown(&loaded.name),
            shown(&written_name),
            NAME_WHY
        );
    }
    let _ = writeln!(out, "name = {}", toml_string(&written_name));
    let convention = dh.as_ref().map_or("urdf", |(convention, _)| convention.key());
    let _ = writeln!(out, "convention = \"{convention}\"");
    let _ = writeln!(out, "angles = \"rad\"");
    let g = robot.gravity();
    let _ = writeln!(out, "gravity = {}", toml_list(&[g.x, g.y, g.z]));
    if robot.base() != Isometry3::identity() {
        let _ = writeln!(out, "base = {}", toml_pose(&robot.base(), ""));
    }
    let on = robot.tool_parent();
    if on != names.len() - 1 {
        let _ = writeln!(out, "tool = {}", toml_pose(&robot.tool(), &format!(", link = {}", toml_string(&names[on]))));
    } else if robot.tool() != Isometry3::identity() {
        let _ = writeln!(out, "tool = {}", toml_pose(&robot.tool(), ""));
    }
    let payload = robot.payload();
    if payload != Link::default() {
        let _ = writeln!(out, "\n[payload]");
        let _ = writeln!(out, "mass = {:?}", payload.mass);
        let _ = writeln!(out, "com = {}", toml_list(payload.com.as_slice()));
        let _ = writeln!(out, "inertia = {}", toml_inertia(&payload));
    }
    for (i, joint) in robot.joints().iter().enumerate() {
        let _ = writeln!(out, "\n[[joints]]");
        let _ = writeln!(out, "name = {}", toml_string(&names[i]));
        let _ = writeln!(out, "type = \"{}\"", joint_type_name(joint.kind));
        if joint.parent != i.checked_sub(1) {
            let parent = joint.parent.map_or("base", |p| names[p].as_str());
            let _ = writeln!(out, "parent = {}", toml_string(parent));
        }
        match &dh {
            Some((_, rows)) => {
                // Exactly as read back: the numbers that rebuild the joint.
                let DhRow { theta, d, a, alpha } = rows[i];
                let _ = writeln!(out, "theta = {theta:?}\nd = {d:?}\na = {a:?}\nalpha = {alpha:?}");
            }
            None => {
                let _ = writeln!(out, "{}", urdf_placement(joint));
            }
        }
        joint_parameters(&mut out, joint);
        for (key, value) in MOTOR_KEYS.iter().zip(loaded.motor(i).values()) {
            if let Some(x) = value {
                let _ = writeln!(out, "{key} = {x:?}");
            }
        }
    }
    for frame in &loaded.frames {
        let _ = writeln!(out, "\n[[frames]]");
        let _ = writeln!(out, "name = {}", toml_string(&frame.name));
        let _ = writeln!(out, "link = {}", toml_string(frame.link.map_or("base", |i| names[i].as_str())));
        let _ = writeln!(out, "{}", pose_keys(&frame.offset, "\n"));
    }
    if let Some(s) = &loaded.state {
        let _ = writeln!(out, "\n[state]");
        let _ = writeln!(out, "q = {}", toml_list(&s.q));
        let _ = writeln!(out, "qd = {}", toml_list(&s.qd));
        let _ = writeln!(out, "qdd = {}", toml_list(&s.qdd));
    }
    if let Some(motion) = &loaded.motion {
        toml_motion(&mut out, motion);
    }
    out
}

/// A joint's link, friction, drive and limits as TOML keys, whichever way it
/// is placed: the link in its own frame, the rest from the one parameter table.
fn joint_parameters(out: &mut String, joint: &Joint) {
    let _ = writeln!(out, "mass = {:?}", joint.link.mass);
    let _ = writeln!(out, "com = {}", toml_list(joint.link.com.as_slice()));
    let _ = writeln!(out, "inertia = {}", toml_inertia(&joint.link));
    for p in &PARAMETERS {
        if let Some(value) = toml_parameter(p, joint) {
            let _ = writeln!(out, "{} = {value}", p.key);
        }
    }
}

/// Rows of `dof` numbers as a TOML list of lists.
fn exact_rows(v: &[f64], dof: usize) -> String {
    let rows: Vec<String> = v.chunks(dof.max(1)).map(toml_list).collect();
    format!("[{}]", rows.join(", "))
}

/// The `[motion]` table of `motion`, in radians and every digit: a robot
/// file keeps its motion when written again, a sampled one with its samples
/// in the table.
fn toml_motion(out: &mut String, motion: &LoadedMotion) {
    let spec = &motion.spec;
    let dof = spec.dof();
    let _ = writeln!(out, "\n[motion]");
    let _ = writeln!(out, "angles = \"rad\"");
    if let Some(d) = motion.duration {
        let _ = writeln!(out, "duration = {d:?}");
    }
    match spec.numbers() {
        MotionNumbers::ConstantAcceleration { q0, qd0, qdd } => {
            let _ = writeln!(out, "type = \"constant-acceleration\"");
            let _ = writeln!(out, "q0 = {}\nqd0 = {}\nqdd = {}", toml_list(q0), toml_list(qd0), toml_list(qdd));
        }
        MotionNumbers::Waypoints { interpolation, times, q, qd, qdd } => {
            let quintic = interpolation == Interpolation::Quintic;
            let _ = writeln!(out, "type = \"{}\"", if quintic { "quintic" } else { "cubic" });
            let _ = writeln!(out, "times = {}", toml_list(times));
            let _ = writeln!(out, "q = {}\nqd = {}", exact_rows(q, dof), exact_rows(qd, dof));
            if quintic {
                let _ = writeln!(out, "qdd = {}", exact_rows(qdd, dof));
            }
        }
        MotionNumbers::Samples { times, q, qd, qdd } => {
            let _ = writeln!(out, "type = \"samples\"");
            let _ = writeln!(out, "times = {}", toml_list(times));
            let _ = writeln!(out, "q = {}", exact_rows(q, dof));
            for (key, rows) in [("qd", qd), ("qdd", qdd)] {
                if let Some(rows) = rows {
                    let _ = writeln!(out, "{key} = {}", exact_rows(rows, dof));
                }
            }
        }
    }
    // The loads it carries, each on its span of time (a Cartesian motion's pick and place as times).
    for event in spec.payloads() {
        let _ = writeln!(out, "\n[[motion.payload]]\nfrom = {:?}", event.from);
        if event.to.is_finite() {
            let _ = writeln!(out, "to = {:?}", event.to);
        }
        let _ = writeln!(out, "mass = {:?}", event.payload.mass);
        let _ = writeln!(out, "com = {}", toml_list(event.payload.com.as_slice()));
        let _ = writeln!(out, "inertia = {}", toml_inertia(&event.payload));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::load_str;
    use crate::robot::AnyRobot;

    /// The robot of `text`, boxed: a robot of the loader's capacity is over
    /// 100 kB, and an unoptimised build keeps each value a test holds in the
    /// test's frame, more than a test thread's stack.
    fn loaded(text: &str, format: SourceFormat) -> crate::Result<Box<LoadedRobot>> {
        load_str(text, format, None).map(Box::new)
    }

    fn hostile() -> Box<LoadedRobot> {
        let mut robot =
            Box::new(LoadedRobot::new(scara_core::robots::puma560(), String::new(), Vec::new(), SourceFormat::Toml));
        robot.name = "r\u{7}obot <&> \"x\"\n".into();
        robot.joint_names =
            ["a<b&\"c'>", "tab\there", "\u{1b}[2J", "base", "tool", "tab_here"].map(String::from).to_vec();
        robot
    }

    #[test]
    fn written_urdf_is_xml_that_loads_back_whatever_the_names_hold() {
        let robot = hostile();
        let (urdf, warnings) = to_urdf(&robot, "scara-io tests");
        roxmltree::Document::parse(&urdf).expect("well-formed XML");
        assert!(!urdf.chars().any(|c| c.is_control() && c != '\n'), "{urdf}");
        let back = loaded(&urdf, SourceFormat::Urdf).expect("loads back");
        assert_eq!(back.joint_names, ["a<b&\"c'>", "tab_here_2", "_[2J", "base_joint", "tool_joint", "tab_here"]);
        assert_eq!(back.name, "r_obot <&> \"x\"_");
        // Each renaming is said once, escaped.
        assert_eq!(warnings.iter().filter(|w| w.contains("is written as")).count(), 5, "{warnings:?}");
        assert!(warnings.iter().all(|w| !w.chars().any(char::is_control)), "{warnings:?}");
    }

    #[test]
    fn written_toml_loads_back_whatever_the_names_hold() {
        let robot = hostile();
        let toml = to_toml(&robot, "scara-io tests");
        assert!(!toml.chars().any(|c| c.is_control() && c != '\n'), "{toml}");
        let back = loaded(&toml, SourceFormat::Toml).expect("loads back");
        let (urdf, _) = to_urdf(&robot, "scara-io tests");
        let via_urdf = loaded(&urdf, SourceFormat::Urdf).expect("loads back");
        assert_eq!(back.joint_names, via_urdf.joint_names);
        assert_eq!(back.name, via_urdf.name);
        assert_eq!(toml.lines().filter(|l| l.starts_with("# joint")).count(), 4, "{toml}");
        assert!(toml.contains("# the robot's name \"r\\u{7}obot"), "{toml}");
    }

    fn toml(text: &str) -> Box<LoadedRobot> {
        loaded(text, SourceFormat::Toml).unwrap_or_else(|e| panic!("{e}\n{text}"))
    }

    fn urdf(text: &str) -> Box<LoadedRobot> {
        loaded(text, SourceFormat::Urdf).unwrap_or_else(|e| panic!("{e}\n{text}"))
    }

    #[test]
    fn a_dh_robot_is_written_as_its_table_and_loads_back_as_the_same_robot() {
        let tilted = "name = \"tilted\"\nangles = \"deg\"\nbase = { xyz = [0.1, 0.2, 0.3], rpy = [10, 20, 30] }\n\
                      tool = { xyz = [0, 0, 0.1], rpy = [0, 90, 0], link = \"b\" }\n\
                      [[joints]]\nname = \"a\"\ntheta = 12.5\nd = 0.3\na = 0.7\nalpha = -90\nmass = 1.5\n\
                      com = [-0.35, 0, 0.01]\n[[joints]]\nname = \"b\"\ntype = \"prismatic\"\ntheta = 33.3\n\
                      d = 0.2\nalpha = 45\nmass = 0.5\ncom = [0, 0.1, 0]\n[[joints]]\nname = \"c\"\nalpha = 180\n\
                      a = 0.25\nmass = 0.25\n";
        // Numbers far below 1e-15 are numbers still, not rounding dust to drop.
        let tiny = "name = \"tiny\"\n[[joints]]\na = 1\nmass = 1\ncom = [1e-16, 0, 3e-300]\n\
                    inertia = [1e-3, 1e-3, 1e-3, 1e-17, 0, 0]\nlimits = [-1e-16, 1]\ncoulomb = [1e-16, -0.5]\n";
        for (text, convention) in [
            (tiny, "dh"),
            (include_str!("../../../examples/puma560.toml"), "dh"),
            (include_str!("../../../examples/arm_mdh.toml"), "mdh"),
            (include_str!("../../../examples/scara.toml"), "dh"),
            (tilted, "dh"),
            (&tilted.replacen("angles", "convention = \"mdh\"\nangles", 1), "mdh"),
        ] {
            let loaded = toml(text);
            let written = to_toml(&loaded, "scara-cli convert");
            assert!(written.starts_with("# written by scara-cli convert\n"), "{written}");
            assert!(written.contains(&format!("convention = \"{convention}\"")), "{written}");
            let back = toml(&written);
            // Bit for bit: the rows, link frames, links, base, tool and names.
            assert_eq!(back.robot.joints(), loaded.robot.joints(), "{written}");
            assert_eq!(back.robot.tool_parent(), loaded.robot.tool_parent(), "{written}");
            assert_eq!(back.joint_names, loaded.joint_names);
            assert_eq!(back.state, loaded.state);
            assert_eq!(back.robot, loaded.robot, "{written}");
        }
    }

    #[test]
    fn a_tree_or_a_urdf_robot_is_written_with_urdf_placements() {
        // A URDF robot without a name is called as a TOML one without one is.
        let unnamed = include_str!("../../../examples/gripper.urdf").replacen("<robot name=\"", "<robot x=\"", 1);
        assert_eq!(urdf(&unnamed).name, "robot");
        let gripper = urdf(include_str!("../../../examples/gripper.urdf"));
        assert!(to_toml(&gripper, "x").contains("convention = \"urdf\""));
        let tree = toml("[[joints]]\nname = \"a\"\n[[joints]]\nname = \"b\"\nparent = \"base\"\n");
        let written = to_toml(&tree, "x");
        assert!(written.contains("convention = \"urdf\""), "{written}");
        assert_eq!(toml(&written).robot.joints()[1].parent, None);
    }

    /// A robot whose tool sits on the link of joint `b`, the middle one of three.
    const INNER_TOOL: &str = "tool = { xyz = [0.1, 0.0, 0.2], rpy = [0.3, 0.0, 0.0], link = \"b\" }\n\
        [[joints]]\nname = \"a\"\na = 0.5\nmass = 1.0\ncom = [-0.25, 0, 0]\n\
        [[joints]]\nname = \"b\"\na = 0.4\nalpha = 1.2\nmass = 1.0\ncom = [-0.2, 0, 0]\n\
        [[joints]]\nname = \"c\"\na = 0.3\nmass = 1.0\ncom = [-0.15, 0, 0]\n";

    #[test]
    fn a_tool_on_an_inner_link_stays_there_through_urdf() {
        for payload in ["", "\n[payload]\nmass = 2.0\ncom = [0, 0, 0.05]\n"] {
            let loaded = toml(&format!("{INNER_TOOL}{payload}"));
            let (text, _) = to_urdf(&loaded, "scara-cli convert");
            let back = urdf(&text);
            assert_eq!(back.robot.tool_parent(), 1, "{text}");
            let q = [0.4, -0.7, 1.1];
            let pose = |r: &AnyRobot| scara_core::frame_pose(r, &q, scara_core::Frame::Tool).expect("a pose");
            assert!((pose(&back.robot) - pose(&loaded.robot)).amax() < 1e-12, "{text}");
            let jacobian = |r: &AnyRobot| scara_core::jacobian(r, &q, scara_core::Frame::Tool).expect("J");
            assert!((jacobian(&back.robot) - jacobian(&loaded.robot)).amax() < 1e-12, "{text}");
            // And on through TOML again.
            let again = toml(&to_toml(&back, "x"));
            assert_eq!(again.robot.tool_parent(), 1);
            assert!((pose(&again.robot) - pose(&loaded.robot)).amax() < 1e-12);
        }
    }

    #[test]
    fn written_urdf_gives_every_frame_a_name_of_its_own() {
        // Joint `b`'s link would be `b_link`, the name of another joint;
        // `base_link` and `tool_link` are joints' names too.
        let text = "tool = { xyz = [0, 0, 0.1], link = \"b\" }\n[[joints]]\nname = \"b\"\na = 1.0\n\
                    [[joints]]\nname = \"b_link\"\na = 0.5\n[[joints]]\nname = \"base_link\"\n\
                    [[joints]]\nname = \"tool_link\"\na = 0.2\n";
        let loaded = toml(text);
        let (written, _) = to_urdf(&loaded, "scara-cli convert");
        let back = urdf(&written);
        let entries = back.frame_entries();
        assert!(entries.iter().all(|e| !e.ambiguous), "{entries:?}\n{written}");
        let names: HashSet<&str> = entries.iter().map(|e| e.name).collect();
        assert_eq!(names.len(), entries.len(), "{written}");
        let q = [0.3, 0.5, -0.2, 0.9];
        for (i, name) in loaded.joint_names.iter().enumerate() {
            let frame = back.frame(name).expect("a frame");
            let at = |r: &AnyRobot, f| scara_core::frame_pose(r, &q, f).expect("a pose");
            let original = at(&loaded.robot, scara_core::Frame::Link(i));
            // URDF link frames sit on the joints' axes: the same origin as
            // joint i's own, for these rows of zero d.
            let axis_origin = at(&back.robot, frame);
            let own = at(&loaded.robot, scara_core::Frame::Link(i))
                * scara_core::nalgebra::Translation3::new(-loaded.robot.joints()[i].link_frame.translation.x, 0.0, 0.0)
                    .to_homogeneous();
            assert!((axis_origin - own).amax() < 1e-12, "{name}: {original} {axis_origin}");
        }
        // Joints of names as long as a name may be: their links' names stay within it.
        let long = ["x".repeat(256), format!("{}y", "x".repeat(255))];
        let text = format!("[[joints]]\nname = \"{}\"\n[[joints]]\nname = \"{}\"\n", long[0], long[1]);
        let (written, _) = to_urdf(&toml(&text), "x");
        let back = urdf(&written);
        assert_eq!(back.joint_names, long);
        assert!(back.frame_entries().iter().all(|e| !e.ambiguous));
    }

    #[test]
    fn an_effort_limit_of_zero_is_said_to_read_back_as_none() {
        let loaded = toml("[[joints]]\nname = \"held\"\neffort_limit = 0\nvelocity_limit = 1\n");
        let (_, warnings) = to_urdf(&loaded, "x");
        assert!(
            warnings.iter().any(|w| w.contains("effort=\"0\" as no limit") && w.contains("\"held\"")),
            "{warnings:?}"
        );
    }

    #[test]
    fn xml_escaping_keeps_every_character_xml_can_hold() {
        assert_eq!(escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
        assert_eq!(escape("t\tn\nr\r"), "t&#9;n&#10;r&#13;");
        assert_eq!(escape("\u{1b}\u{0}\u{fffe}"), "\u{fffd}\u{fffd}\u{fffd}");
        assert_eq!(escape("\u{7f}\u{85}é"), "&#x7f;&#x85;é");
        let names = ["x".repeat(256), "x".repeat(256), String::new()];
        let (written, renamed) = writable_names(&names);
        assert_eq!(written[0], names[0]);
        assert!(written[1].chars().count() <= 256 && written[1] != written[0], "{written:?}");
        assert_eq!(written[2], "j3");
        assert_eq!(renamed.len(), 2);
    }
}

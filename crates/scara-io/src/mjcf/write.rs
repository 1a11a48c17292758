//! Any robot as an MJCF model MuJoCo loads: a body per link (its frame the
//! link frame), a hinge or slide joint in it, a `<motor>` per joint, named
//! frames as sites.
//!
//! Each number is written with the fewest digits that the reader of this
//! crate rebuilds the robot's very value from (every digit where none do),
//! checked by the reader's own steps: a model written by scara reads back as
//! the robot it was written from, and writes again as the same text.

use std::collections::HashSet;
use std::fmt::Write as _;

use scara_core::nalgebra::{Isometry3, Matrix3, Rotation3, SymmetricEigen, Translation3, UnitQuaternion, Vector3};
use scara_core::{Joint, JointType, Link};

use super::bodies::joint_origin;
use super::orientation::{direction, normalised};
use crate::motor::MOTOR_KEYS;
use crate::pose::axis_joint;
use crate::robot::LoadedRobot;
use crate::urdf::elements::without_dust;
use crate::write::{comment_text, escape, fresh, renamings, shown, writable_names, NO_LIMIT};

/// The least mass (kg) and principal moment (kg·m²) of a moving body in a
/// written model: MuJoCo refuses moving bodies below its `mjMINVAL`
/// (1e-15), and this is ten times that, far below any torque's rounding.
const LEAST: f64 = 1e-14;

/// How far below the triangle inequality (relative to the largest moment)
/// principal moments may be and count as rounding: MuJoCo checks it exactly.
const TRIANGLE_ROUNDING: f64 = 1e-9;

/// A pose as MJCF writes it: `pos` (3 numbers) and `quat` (w x y z).
type PoseNumbers = [f64; 7];

/// A joint in its body's frame: `pos` (its anchor) and `axis`.
type AxisNumbers = [f64; 6];

const IDENTITY: PoseNumbers = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];

/// A number in the shortest form that reads back as it, `-0` as `0`.
fn number(x: f64) -> String {
    let text = format!("{:?}", x + 0.0);
    match text.strip_suffix(".0") {
        Some(whole) => whole.to_string(),
        None => text,
    }
}

fn numbers(values: &[f64]) -> String {
    values.iter().map(|x| number(*x)).collect::<Vec<_>>().join(" ")
}

/// `values` to the fewest significant digits (entries below 1e-15 as 0,
/// rounding dust) that `fits`.
fn fewest_digits<const N: usize>(values: [f64; N], fits: impl Fn(&[f64; N]) -> bool) -> Option<[f64; N]> {
    (1..=17).map(|digits| rounded(values, digits)).find(|candidate| fits(candidate))
}

fn rounded<const N: usize>(values: [f64; N], digits: usize) -> [f64; N] {
    values.map(|x| if without_dust(x) == 0.0 { 0.0 } else { format!("{:.*e}", digits - 1, x).parse().unwrap_or(x) })
}

/// The most times [`written`] reads its numbers back looking for a value
/// they rebuild exactly (normalising a quaternion again may move its last
/// bit; a few rounds settle it).
const SETTLE: usize = 8;

/// The numbers to write for `target`: the fewest digits of `numbers_of`
/// it that `read` rebuilds it from exactly; where none do, those of what
/// every digit reads back as (read back again until that is exact), so that
/// the model written reads back as a robot that writes again as the same text.
fn written<const N: usize, T: PartialEq>(
    target: &T,
    numbers_of: impl Fn(&T) -> [f64; N],
    read: impl Fn(&[f64; N]) -> Option<T>,
) -> [f64; N] {
    let exact = |target: &T| fewest_digits(numbers_of(target), |n| read(n).as_ref() == Some(target));
    if let Some(numbers) = exact(target) {
        return numbers;
    }
    let mut every = rounded(numbers_of(target), 17);
    for _ in 0..SETTLE {
        let Some(near) = read(&every) else { break };
        if let Some(numbers) = exact(&near) {
            return numbers;
        }
        every = rounded(numbers_of(&near), 17);
    }
    every
}

/// The pose the reader makes of `pos` and `quat` numbers.
fn read_pose(n: &PoseNumbers) -> Option<Isometry3<f64>> {
    Some(Isometry3::from_parts(Translation3::new(n[0], n[1], n[2]), normalised([n[3], n[4], n[5], n[6]])?))
}

fn pose_numbers(pose: &Isometry3<f64>) -> PoseNumbers {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion();
    [t.x, t.y, t.z, q.w, q.i, q.j, q.k]
}

/// The numbers of a site's `pose`.
fn site_pose(pose: &Isometry3<f64>) -> PoseNumbers {
    written(pose, pose_numbers, read_pose)
}

/// The placement and link frame the reader builds of a joint of `kind` at
/// `axis` in a body at `pose` (the identity for a body's joints after its
/// first), as it builds them: [`joint_origin`], then the axis folded in.
fn rebuilt(kind: JointType, pose: &PoseNumbers, axis: &AxisNumbers) -> Option<(Isometry3<f64>, Isometry3<f64>)> {
    let body = read_pose(pose)?;
    let direction = direction(Vector3::new(axis[3], axis[4], axis[5]))?;
    let (origin, offset) = joint_origin(body, Vector3::new(axis[0], axis[1], axis[2]), Isometry3::identity());
    let mut joint = axis_joint(kind, origin, direction)?;
    joint.link_frame *= offset;
    Some((joint.placement, joint.link_frame))
}

/// A joint's anchor and axis in its link's frame (the body's), the link
/// frame seen from the joint frame being `link_frame`, the axis the joint
/// frame's z; and the link frame they read back as.
fn axis_numbers(joint: &Joint) -> (AxisNumbers, Isometry3<f64>) {
    let of = |link_frame: &Isometry3<f64>| {
        let to_joint = link_frame.inverse();
        let (anchor, axis) = (to_joint.translation.vector, to_joint.rotation * Vector3::z());
        [anchor.x, anchor.y, anchor.z, axis.x, axis.y, axis.z]
    };
    let read = |n: &AxisNumbers| rebuilt(joint.kind, &IDENTITY, n).map(|(_, link_frame)| link_frame);
    let numbers = written(&joint.link_frame, of, read);
    (numbers, read(&numbers).unwrap_or(joint.link_frame))
}

/// The pose numbers of the body whose first joint is `joint`, placed at
/// `placement` (the base's included at the root), at `axis` that reads back
/// as `link_frame`.
fn body_pose(
    joint: &Joint,
    placement: &Isometry3<f64>,
    axis: &AxisNumbers,
    link_frame: &Isometry3<f64>,
) -> PoseNumbers {
    let of = |placement: &Isometry3<f64>| pose_numbers(&(placement * link_frame));
    written(placement, of, |n| rebuilt(joint.kind, n, axis).map(|(placement, _)| placement))
}

/// Whether a link has neither mass nor inertia.
fn massless(link: &Link) -> bool {
    link.mass == 0.0 && link.inertia.iter().all(|x| *x == 0.0)
}

/// Principal moments, smallest first, and their axes, of a symmetric inertia.
fn principal(inertia: &Matrix3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
    let eigen = SymmetricEigen::new(*inertia);
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
    let moments = Vector3::from_fn(|k, _| eigen.eigenvalues[order[k]].max(0.0));
    let mut axes = Matrix3::from_fn(|r, c| eigen.eigenvectors[(r, order[c])]);
    if axes.determinant() < 0.0 {
        axes.set_column(2, &-axes.column(2));
    }
    (moments, axes)
}

/// Whether moments break the triangle inequality by more than rounding.
fn breaks_triangle(moments: &[f64; 3]) -> bool {
    let mut m = *moments;
    m.sort_by(f64::total_cmp);
    m[0] + m[1] < m[2] * (1.0 - TRIANGLE_ROUNDING)
}

/// A link's `<inertial>` in its body's frame, as MuJoCo takes it, and what
/// MuJoCo's rules changed: whether the mass or a moment was raised to
/// [`LEAST`] (for a `moving` body) and whether the moments, breaking the
/// triangle inequality, were set to their mean (as MuJoCo's
/// `balanceinertia` does). `diaginertia` where the inertia is diagonal,
/// `fullinertia` where MuJoCo takes the matrix as it is (positive, within
/// the inequality past rounding), else the principal moments
/// (`diaginertia`) in their axes (`quat`). Entries below 1e-15 kg·m² are
/// written as 0, as the reader reads them.
fn inertial(link: &Link, moving: bool) -> (Option<String>, bool, bool) {
    let i = link.inertia.map(without_dust);
    let light = |mass: f64, least_moment: f64| moving && (mass < LEAST || least_moment < LEAST);
    if !moving && link.mass == 0.0 && i.iter().all(|x| *x == 0.0) {
        return (None, false, false);
    }
    let pos = numbers(link.com.as_slice());
    let diagonal = i[(0, 1)] == 0.0 && i[(0, 2)] == 0.0 && i[(1, 2)] == 0.0;
    let (moments, axes) = if diagonal {
        (Vector3::new(i[(0, 0)], i[(1, 1)], i[(2, 2)]), None)
    } else {
        let (moments, axes) = principal(&i);
        (moments, Some(axes))
    };
    // A moment a hair below zero (rounding, which the core accepts) is zero to MuJoCo.
    let moments = moments.map(|m| m.max(0.0));
    let bounded = light(link.mass, moments.min());
    let mass = if bounded { link.mass.max(LEAST) } else { link.mass };
    let mut moments = if bounded { moments.map(|m| m.max(LEAST)) } else { moments };
    let balanced = breaks_triangle(&[moments[0], moments[1], moments[2]]);
    if balanced {
        moments = Vector3::repeat(moments.sum() / 3.0);
    }
    // Within rounding of the inequality, which MuJoCo checks exactly: the
    // largest moment is made the sum of the other two.
    let largest = moments.imax();
    let others = moments[(largest + 1) % 3] + moments[(largest + 2) % 3];
    if others < moments[largest] {
        moments[largest] = others;
    }
    let mass = number(mass);
    let Some(axes) = axes else {
        let text = format!("<inertial pos=\"{pos}\" mass=\"{mass}\" diaginertia=\"{}\"/>", numbers(moments.as_slice()));
        return (Some(text), bounded, balanced);
    };
    let triangle = moments[0] + moments[1] - moments[2];
    if !bounded && !balanced && moments[0] > 1e-6 * moments[2] && triangle > TRIANGLE_ROUNDING * moments[2] {
        let full = [i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]];
        let text = format!("<inertial pos=\"{pos}\" mass=\"{mass}\" fullinertia=\"{}\"/>", numbers(&full));
        return (Some(text), false, false);
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(axes));
    let q = rotation.quaternion();
    let text = format!(
        "<inertial pos=\"{pos}\" quat=\"{}\" mass=\"{mass}\" diaginertia=\"{}\"/>",
        numbers(&[q.w, q.i, q.j, q.k]),
        numbers(moments.as_slice())
    );
    (Some(text), bounded, balanced)
}

/// Limits with an open side as MJCF's two-sided range: the open side at the
/// placeholder [`NO_LIMIT`], or past the finite side where that is beyond it.
fn two_sided(lower: f64, upper: f64) -> [f64; 2] {
    let open = |finite: f64, sign: f64| {
        if finite.is_finite() && finite * sign >= NO_LIMIT {
            f64::MAX.copysign(sign)
        } else {
            NO_LIMIT.copysign(sign)
        }
    };
    [
        if lower.is_finite() { lower } else { open(upper, -1.0) },
        if upper.is_finite() { upper } else { open(lower, 1.0) },
    ]
}

/// The start of an element placed in its body: `<tag name="…" pos="…" quat="…"`.
fn placed(tag: &str, name: &str, pose: &PoseNumbers) -> String {
    format!("<{tag} name=\"{}\" pos=\"{}\" quat=\"{}\"", escape(name), numbers(&pose[..3]), numbers(&pose[3..]))
}

/// Joints as a warning names them: `joint "a"`, `joints "a", "b"`.
fn of_joints(names: &[String]) -> String {
    let listed: Vec<String> = names.iter().map(|n| shown(n)).collect();
    format!("{} {}", if names.len() == 1 { "joint" } else { "joints" }, listed.join(", "))
}

/// One body of the written model: the joints it holds (a massless link
/// between two joints, as MJCF writes a body of several joints, joins the
/// next joint's body), its pose and each joint's anchor and axis.
struct Body {
    joints: Vec<usize>,
    /// The `<inertial>` of the last joint's link.
    inertial: Option<String>,
    pose: PoseNumbers,
    axes: Vec<AxisNumbers>,
    name: String,
}

/// The robot as an MJCF model, for MuJoCo: `<compiler angle="radian"
/// autolimits="true" inertiafromgeom="false">`, gravity in `<option>`, a
/// body per link (the link frame, with its `<inertial>`), the base folded
/// into the bodies at the root; each joint a `hinge` or `slide` with its
/// `range` (limits), `armature` (its own and the drive's G²·Jm, as scara's
/// mass matrix counts it), `damping` (viscous friction, the drive's G²·B
/// included) and `frictionloss` (Coulomb, the drive's |G|·Tc included), and
/// `actuatorfrcrange` (the effort limit); a `<motor>` per joint, its `gear`
/// the drive's gear ratio and its `forcerange` and `ctrlrange` the effort
/// limit at the motor; the tool and every named frame as `<site>`s (the tool
/// with a payload as a body welded to its link). The header says who wrote
/// the file (`writer`, e.g. `"scara-cli convert"`).
///
/// What MJCF cannot say is written as near as it can be, with a warning
/// each: asymmetric Coulomb friction as its symmetric part, one-sided
/// position limits with the placeholder 1e6 for the open side, limits of
/// one point (which MuJoCo reads as none), velocity limits and motor
/// envelopes not at all, and a link MuJoCo refuses as
/// MuJoCo's compiler would mend it: a mass or principal moment below 1e-14
/// raised to it (`boundmass`, `boundinertia`), moments breaking the
/// triangle inequality set to their mean (`balanceinertia`).
///
/// # Example
/// ```
/// use std::path::Path;
/// use scara_io::{load, load_str, to_mjcf, SourceFormat};
/// let seed = load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
/// let (mjcf, _warnings) = to_mjcf(&seed, "my program");
/// assert!(mjcf.contains("<joint name=\"j3\" type=\"slide\""), "{mjcf}");
/// let back = load_str(&mjcf, SourceFormat::Mjcf, None)?;
/// assert_eq!((back.name, back.joint_names), (seed.name, seed.joint_names));
/// # Ok::<(), scara_io::LoadError>(())
/// ```
pub fn to_mjcf(loaded: &LoadedRobot, writer: &str) -> (String, Vec<String>) {
    let robot = &loaded.robot;
    let joints = robot.joints();
    let (names, renamed) = writable_names(&loaded.joint_names);
    let (written_name, mut warnings) = renamings(loaded, &renamed);
    let children: Vec<Vec<usize>> =
        (0..joints.len()).map(|i| (0..joints.len()).filter(|&k| joints[k].parent == Some(i)).collect()).collect();
    let on_link = |i: Option<usize>| loaded.frames.iter().filter(move |f| f.link == i);
    let tool_parent = robot.tool_parent();
    // A massless link between two joints, with no frame of its own, is
    // what the reader makes of a body of several joints: it joins its
    // child's body where the child's joint is in the body's frame exactly.
    let joins_child = |i: usize| -> Option<(usize, AxisNumbers)> {
        let &[child] = children[i].as_slice() else { return None };
        let own = |f: &&crate::robot::NamedFrame| {
            f.offset == Isometry3::identity()
                && (f.name == loaded.joint_names[i] || f.name.ends_with(&format!("/{}", loaded.joint_names[i])))
        };
        if !massless(&joints[i].link) || i == tool_parent || !on_link(Some(i)).all(|f| own(&f)) {
            return None;
        }
        let (axis, _) = axis_numbers(&joints[child]);
        let exact =
            rebuilt(joints[child].kind, &IDENTITY, &axis) == Some((joints[child].placement, joints[child].link_frame));
        exact.then_some((child, axis))
    };
    let mut body_names: HashSet<String> = HashSet::from(["world".to_string()]);
    let mut named_bodies: HashSet<(usize, String)> = HashSet::new();
    let mut bodies: Vec<Body> = Vec::new();
    // The joints whose links MuJoCo would refuse as they are.
    let (mut light, mut unbalanced, mut payload_balanced) = (Vec::new(), Vec::new(), false);
    // The bodies in MuJoCo's order (depth first), each with its children's indices.
    let mut tree: Vec<(usize, Vec<usize>)> = Vec::new();
    let mut roots = Vec::new();
    let mut stack: Vec<(usize, Option<usize>)> =
        (0..joints.len()).rev().filter(|&i| joints[i].parent.is_none()).map(|i| (i, None)).collect();
    while let Some((head, parent_body)) = stack.pop() {
        let mut chain = vec![head];
        let (first_axis, link_frame) = axis_numbers(&joints[head]);
        let mut axes = vec![first_axis];
        while let Some((child, axis)) = joins_child(*chain.last().expect("a joint")) {
            chain.push(child);
            axes.push(axis);
        }
        let first = &joints[head];
        let placement = if first.parent.is_none() { robot.base() * first.placement } else { first.placement };
        let pose = body_pose(first, &placement, &axes[0], &link_frame);
        let last = *chain.last().expect("a joint");
        let frame_name = on_link(Some(last))
            .find(|f| f.offset == Isometry3::identity() && !body_names.contains(&f.name))
            .map(|f| f.name.clone());
        let name = match frame_name {
            Some(n) => {
                named_bodies.insert((last, n.clone()));
                n
            }
            None => fresh(&names[last], |c| body_names.contains(c)),
        };
        body_names.insert(name.clone());
        let k = bodies.len();
        let (inertial, bounded, balanced) = inertial(&joints[last].link, true);
        if bounded {
            light.push(names[last].clone());
        }
        if balanced {
            unbalanced.push(names[last].clone());
        }
        bodies.push(Body { joints: chain, inertial, pose, axes, name });
        tree.push((k, Vec::new()));
        match parent_body {
            Some(p) => tree[p].1.push(k),
            None => roots.push(k),
        }
        stack.extend(children[last].iter().rev().map(|&c| (c, Some(k))));
    }
    let order: Vec<usize> = bodies.iter().flat_map(|b| b.joints.iter().copied()).collect();
    if order.iter().copied().ne(0..joints.len()) {
        let shown_order: Vec<String> = order.iter().map(|&i| names[i].clone()).collect();
        warnings.push(format!(
            "MuJoCo numbers joints depth first, as the bodies nest: the joints are written in the order {}",
            of_joints(&shown_order).trim_start_matches("joints ")
        ));
    }
    let payload = robot.payload();
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\"?>");
    let _ = writeln!(out, "<!-- written by {} -->", comment_text(writer));
    let _ = writeln!(out, "<mujoco model=\"{}\">", escape(&written_name));
    let _ = writeln!(out, "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>");
    let g = robot.gravity();
    let _ = writeln!(out, "  <option gravity=\"{}\"/>", numbers(&[g.x, g.y, g.z]));
    let _ = writeln!(out, "  <worldbody>");
    // Sites: named frames (but those that name a body) and the tool, each name once.
    let tool = robot.tool();
    let with_payload = payload != Link::default();
    let tool_named = on_link(Some(tool_parent)).any(|f| f.name == "tool" && f.offset == tool);
    // The reader's tool without a frame of that name: the link frame of the first joint of the
    // longest chain, in MuJoCo's order, where no frame is named `tool` or `tool0`.
    let mut chain_length = vec![0; joints.len()];
    for &i in &order {
        chain_length[i] = 1 + joints[i].parent.map_or(0, |p| chain_length[p]);
    }
    let longest = chain_length.iter().copied().max().unwrap_or(0);
    let by_default = order.iter().find(|&&i| chain_length[i] == longest) == Some(&tool_parent)
        && tool == Isometry3::identity()
        && !loaded.frames.iter().any(|f| f.name == "tool" || f.name == "tool0");
    let tool_site = !tool_named && !with_payload && !by_default;
    let mut site_names: HashSet<String> = HashSet::new();
    let mut renamed_sites = Vec::new();
    // The tool's site (or a payload's body) is `tool`, the name the reader
    // takes the tool by: another frame of that name is renamed.
    let mut site = |out: &mut String, name: &str, offset: &Isometry3<f64>, indent: &str, is_tool: bool| {
        let taken = |c: &str| site_names.contains(c) || ((tool_site || with_payload) && !is_tool && c == "tool");
        let written = fresh(&crate::names::writable(name), taken);
        if written != name {
            renamed_sites.push(format!("{} as {}", shown(name), shown(&written)));
        }
        site_names.insert(written.clone());
        let _ = writeln!(out, "{indent}{}/>", placed("site", &written, &site_pose(offset)));
    };
    let base = robot.base();
    for frame in on_link(None) {
        if frame.name == "world" && frame.offset == Isometry3::identity() {
            continue;
        }
        site(&mut out, &frame.name, &(base * frame.offset), "    ", false);
    }
    // Bodies, depth first, closed after their children.
    enum Step {
        Open(usize, usize),
        Close(usize),
    }
    let mut steps: Vec<Step> = roots.iter().rev().map(|&k| Step::Open(k, 2)).collect();
    let mut one_sided = Vec::new();
    let mut asymmetric = Vec::new();
    let mut folded = Vec::new();
    // Limits of one point (a range from x to x, an effort limit of 0), which MuJoCo reads as none.
    let mut points = Vec::new();
    while let Some(step) = steps.pop() {
        let (k, depth) = match step {
            Step::Close(depth) => {
                let _ = writeln!(out, "{}</body>", "  ".repeat(depth));
                continue;
            }
            Step::Open(k, depth) => (k, depth),
        };
        let body = &bodies[k];
        let pad = "  ".repeat(depth);
        let inner = "  ".repeat(depth + 1);
        let _ = writeln!(out, "{pad}{}>", placed("body", &body.name, &body.pose));
        let last = *body.joints.last().expect("a joint");
        if let Some(text) = &body.inertial {
            let _ = writeln!(out, "{inner}{text}");
        }
        for (&i, axis) in body.joints.iter().zip(&body.axes) {
            let j = &joints[i];
            let kind = if j.kind == JointType::Revolute { "hinge" } else { "slide" };
            let friction = j.total_friction();
            let [forward, back] = friction.coulomb;
            if forward != -back {
                asymmetric.push(format!("{} [{}, {}]", shown(&names[i]), number(forward), number(back)));
            }
            let drive = j.drive;
            if drive.motor_inertia != 0.0 || drive.motor_viscous != 0.0 || drive.motor_coulomb != [0.0; 2] {
                folded.push(names[i].clone());
            }
            let mut attributes = format!(
                "name=\"{}\" type=\"{kind}\" pos=\"{}\" axis=\"{}\"",
                escape(&names[i]),
                numbers(&axis[..3]),
                numbers(&axis[3..])
            );
            if let Some([lower, upper]) = j.limits.position.filter(|[lower, upper]| lower < upper) {
                if !lower.is_finite() || !upper.is_finite() {
                    one_sided.push(names[i].clone());
                }
                let _ = write!(attributes, " range=\"{}\"", numbers(&two_sided(lower, upper)));
            }
            let _ = write!(
                attributes,
                " armature=\"{}\" damping=\"{}\" frictionloss=\"{}\"",
                number(j.total_armature()),
                number(friction.viscous),
                number((forward - back) / 2.0)
            );
            if j.limits.position.is_some_and(|[lower, upper]| lower >= upper) {
                points.push(format!("{}'s limits", shown(&names[i])));
            }
            match j.limits.effort {
                Some(effort) if effort > 0.0 => {
                    let _ = write!(attributes, " actuatorfrcrange=\"{}\"", numbers(&[-effort, effort]));
                }
                Some(_) => points.push(format!("{}'s effort limit", shown(&names[i]))),
                None => {}
            }
            let _ = writeln!(out, "{inner}<joint {attributes}/>");
        }
        for frame in on_link(Some(last)) {
            if named_bodies.contains(&(last, frame.name.clone())) && frame.offset == Isometry3::identity() {
                continue;
            }
            site(&mut out, &frame.name, &frame.offset, &inner, false);
        }
        if last == tool_parent {
            if tool_site {
                site(&mut out, "tool", &tool, &inner, true);
            } else if with_payload {
                // A payload is a body welded to the tool's link, named for the reader to take as the tool.
                let name = fresh("tool", |c| body_names.contains(c));
                let _ = writeln!(out, "{inner}{}>", placed("body", &name, &site_pose(&tool)));
                let (text, _, balanced) = inertial(&payload, false);
                payload_balanced |= balanced;
                if let Some(text) = text {
                    let _ = writeln!(out, "{inner}  {text}");
                }
                let _ = writeln!(out, "{inner}</body>");
            }
        }
        steps.push(Step::Close(depth));
        steps.extend(tree[k].1.iter().rev().map(|&c| Step::Open(c, depth + 1)));
    }
    let _ = writeln!(out, "  </worldbody>");
    let _ = writeln!(out, "  <actuator>");
    // Motors whose effort limit over the gear ratio is beyond f64: written without a force range.
    let mut overflowing = Vec::new();
    for &i in &order {
        let j = &joints[i];
        let gear = j.drive.gear_ratio;
        let mut attributes =
            format!("name=\"{}\" joint=\"{}\" gear=\"{}\"", escape(&names[i]), escape(&names[i]), number(gear));
        let motor = j.limits.effort.filter(|e| *e > 0.0 && gear != 0.0).map(|effort| motor_bound(effort, gear.abs()));
        match motor {
            Some(motor) if motor.is_finite() => {
                let range = numbers(&[-motor, motor]);
                let _ = write!(attributes, " forcerange=\"{range}\" ctrlrange=\"{range}\"");
            }
            Some(_) => overflowing.push(names[i].clone()),
            None => {}
        }
        let _ = writeln!(out, "    <motor {attributes}/>");
    }
    let _ = writeln!(out, "  </actuator>");
    let _ = writeln!(out, "</mujoco>");
    if !asymmetric.is_empty() {
        warnings.push(format!(
            "MuJoCo's frictionloss is the same both ways: the Coulomb friction of {} is written as its symmetric \
             part, half their difference",
            asymmetric.join(", ")
        ));
    }
    if !points.is_empty() {
        warnings.push(format!(
            "MuJoCo reads a range of one point as no limit: {} {} not written",
            points.join(", "),
            if points.len() == 1 { "is" } else { "are" }
        ));
    }
    let fast: Vec<String> =
        (0..joints.len()).filter(|&i| joints[i].limits.velocity.is_some()).map(|i| names[i].clone()).collect();
    let enveloped: Vec<String> =
        (0..joints.len()).filter(|&i| loaded.motor(i).is_given()).map(|i| names[i].clone()).collect();
    let envelope = MOTOR_KEYS.join(", ");
    let least = number(LEAST);
    let per_joint: [(&[String], String); 7] = [
        (
            &light,
            format!(
                "MuJoCo refuses moving bodies without mass or inertia: the links of {{}} are written with at least \
                 {least} kg and kg·m² about each principal axis"
            ),
        ),
        (
            &unbalanced,
            "MuJoCo refuses inertias that break the triangle inequality: the principal moments of the links of {} \
             are written as their mean, as MuJoCo's balanceinertia sets them"
                .to_string(),
        ),
        (
            &folded,
            "MJCF has no motor inertia or friction: the drive of {} is written folded into the joint's armature, \
             damping and frictionloss (G²·Jm, G²·B, |G|·Tc), its gear as the motor's"
                .to_string(),
        ),
        (
            &one_sided,
            format!(
                "MJCF ranges have two sides: the open side of the limits of {{}} is written as the placeholder \
                 {NO_LIMIT:e} (the largest number where the other side is beyond it)"
            ),
        ),
        (&fast, "MJCF has no velocity limits: those of {} are not written".to_string()),
        (
            &overflowing,
            "the motor of {}: its effort limit over its gear ratio is beyond f64's range, so the motor is written \
             without a force range"
                .to_string(),
        ),
        (&enveloped, format!("MJCF motors have no envelope: the {envelope} of {{}} are not written")),
    ];
    for (listed, message) in per_joint {
        if !listed.is_empty() {
            warnings.push(message.replacen("{}", &of_joints(listed), 1));
        }
    }
    if payload_balanced {
        warnings.push(
            "MuJoCo refuses inertias that break the triangle inequality: the payload's principal moments are \
             written as their mean, as MuJoCo's balanceinertia sets them"
                .to_string(),
        );
    }
    if !renamed_sites.is_empty() {
        warnings
            .push(format!("MuJoCo's sites have names of their own: frames are written {}", renamed_sites.join(", ")));
    }
    if loaded.state.is_some() || loaded.motion.is_some() {
        warnings.push("MJCF robots have no [state] or [motion]: the file's are not written".to_string());
    }
    (out, warnings)
}

/// The motor's force bound of an effort limit through a gear `gear` (> 0):
/// the least number whose product with the gear is not below the limit, so
/// that the joint's `actuatorfrcrange` (the limit itself) is the one that
/// binds, and the reader takes the limit back exactly.
fn motor_bound(effort: f64, gear: f64) -> f64 {
    let mut bound = effort / gear;
    while bound * gear < effort && bound.is_finite() {
        bound = f64::from_bits(bound.to_bits() + 1);
    }
    bound
}

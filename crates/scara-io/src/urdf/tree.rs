//! From the links and joints of a URDF file to scara's joints: one tree
//! (unique names, every link named by a joint defined, one root, no loop),
//! walked depth-first with an explicit stack (no recursion, so a chain of any
//! length cannot exhaust the stack), fixed joints merged into their parent
//! link, axes folded into the placements.

use std::collections::HashMap;
use std::ops::Range;

use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::{Joint, JointType, Limits, Link};

use crate::build::{build_robot, RobotBuild};
use crate::error::{did_you_mean, ErrorKind, LoadError, Result};
use crate::pose::axis_joint;
use crate::robot::{NamedFrame, SourceFormat, CAPACITY};
use crate::urdf::document::{line_at, quoted, Dialect};
use crate::urdf::elements::{Elements, FrameElement, JointElement, Kind, LinkElement};

/// Where each model joint's parts are in the file, for the core's errors.
pub(crate) struct Spans {
    pub joint: Range<usize>,
    /// The child link.
    pub link: Range<usize>,
    pub limit: Option<Range<usize>>,
    pub dynamics: Option<Range<usize>>,
    pub origin: Option<Range<usize>>,
}

/// scara's joints, before the core validates them, with their spans and the
/// loader's warnings.
pub(crate) struct Model {
    pub build: RobotBuild,
    pub spans: Vec<Spans>,
    pub warnings: Vec<String>,
}

fn finite_pose(pose: &Isometry3<f64>) -> bool {
    pose.translation.vector.iter().chain(pose.rotation.coords.iter()).all(|v| v.is_finite())
}

/// Whether a link has mass or inertia: one of neither is a frame, however
/// the file says so (no `<inertial>`, or one of zeros).
fn weighs(link: &Link) -> bool {
    link.mass != 0.0 || link.inertia.iter().any(|v| *v != 0.0)
}

fn finite_link(link: &Link) -> bool {
    link.mass.is_finite() && link.com.iter().all(|v| v.is_finite()) && link.inertia.iter().all(|v| v.is_finite())
}

/// The first of several names, for a message: at most five, each cut and
/// escaped as [`quoted`] does (in quotes or not), and how many more.
fn listed<'a>(names: impl ExactSizeIterator<Item = &'a str>, in_quotes: bool) -> String {
    let total = names.len();
    let show = |name: &str| {
        let q = quoted(name);
        if in_quotes {
            q
        } else {
            q[1..q.len() - 1].to_string()
        }
    };
    let mut shown: Vec<String> = names.take(5).map(show).collect();
    if total > 5 {
        shown.push(format!("and {} more", total - 5));
    }
    shown.join(", ")
}

/// Where a second element of a name is, beside the first at `first` in the
/// file's text: `": on line 3 and here"`; nothing where the elements came
/// as values, with no text.
fn and_here(text: Option<&str>, first: &Range<usize>) -> String {
    text.map_or(String::new(), |text| format!(": on line {} and here", line_at(text, first.start)))
}

/// Builds the model of a robot's links and joints, read from `text` (which
/// their spans point into) or, without it, given as values.
pub(crate) fn model(text: Option<&str>, elements: Elements<'_>) -> Result<Model> {
    let Elements { links, joints, frames, mut warnings, span, dialect, .. } = elements;
    if links.is_empty() {
        return Err(LoadError::new(ErrorKind::Format, "the robot has no <link> elements").with_span(span).with_help(
            "a URDF robot: <robot name=\"…\"> with <link> and <joint> elements (expand xacro files first)",
        ));
    }
    let mut link_index: HashMap<&str, usize> = HashMap::with_capacity(links.len());
    let (links_are, each) = match dialect {
        Dialect::Urdf => ("links", "every link"),
        Dialect::Mjcf => ("bodies", "every body"),
    };
    for (i, link) in links.iter().enumerate() {
        if let Some(first) = link_index.insert(link.name, i) {
            return Err(LoadError::new(
                ErrorKind::Format,
                format!("two {links_are} are named {}{}", quoted(link.name), and_here(text, &links[first].span)),
            )
            .with_help(format!("{each} has a name of its own"))
            .with_span(link.span.clone()));
        }
    }
    let mut joint_index: HashMap<&str, usize> = HashMap::with_capacity(joints.len());
    for (i, joint) in joints.iter().enumerate() {
        if let Some(first) = joint_index.insert(joint.name, i) {
            return Err(LoadError::new(
                ErrorKind::Format,
                format!("two joints are named {}{}", quoted(joint.name), and_here(text, &joints[first].span)),
            )
            .with_joint(joint.name)
            .with_help("every joint has a name of its own")
            .with_span(joint.span.clone()));
        }
    }
    let topology = Topology::of(text, &links, &joints, &link_index, dialect)?;
    for (i, link) in links.iter().enumerate() {
        check_link(link, topology.parent_of[i].map(|j| &joints[j]))?;
    }
    let moving = joints.iter().filter(|j| j.kind != Kind::Fixed).count();
    if moving > CAPACITY {
        let e = scara_core::Error::TooManyJoints { capacity: CAPACITY, found: moving };
        // Shown at the first moving joint past the capacity.
        let past =
            joints.iter().filter(|j| j.kind != Kind::Fixed).nth(CAPACITY).map_or(span.clone(), |j| j.span.clone());
        return Err(LoadError::new(ErrorKind::Format, e.to_string()).with_span(past));
    }
    let mut on_link: Vec<Vec<&FrameElement<'_>>> = links.iter().map(|_| Vec::new()).collect();
    for frame in &frames {
        // The reader names only links it read.
        if let Some(&i) = link_index.get(frame.link) {
            on_link[i].push(frame);
        }
    }
    let mut walk = Walk::run(&links, &joints, &topology, &joint_index, &on_link, dialect)?;
    if let Some(unreached) = (0..joints.len()).find(|&j| !walk.reached[j]) {
        return Err(topology.loop_error(&joints, unreached));
    }
    if walk.joints.is_empty() {
        return Err(LoadError::new(ErrorKind::Format, "the robot has no moving joints")
            .with_span(span.clone())
            .with_help("at least one revolute, continuous or prismatic joint"));
    }
    warnings.extend(std::mem::take(&mut walk.warnings));
    for (b, source) in walk.sources.iter().enumerate() {
        let joint = &joints[*source];
        if !walk.massive[b] && !links[topology.child[*source]].between_joints {
            warnings.push(match dialect {
                Dialect::Urdf => format!(
                    "link {} has no mass or inertia (no <inertial>, or one of zeros): it is loaded as massless \
                     (moved by joint {})",
                    quoted(joint.child),
                    quoted(joint.name)
                ),
                Dialect::Mjcf => format!(
                    "body {} has no mass or inertia (no <inertial> nor geoms of mass): it is loaded as massless \
                     (moved by joint {})",
                    quoted(joint.child),
                    quoted(joint.name)
                ),
            });
        }
    }
    let spans = walk
        .sources
        .iter()
        .map(|&j| {
            let joint = &joints[j];
            Spans {
                joint: joint.span.clone(),
                link: links[topology.child[j]].span.clone(),
                limit: joint.limit.as_ref().map(|l| l.span.clone()),
                dynamics: joint.dynamics.as_ref().map(|d| d.1.clone()),
                origin: joint.origin_span.clone(),
            }
        })
        .collect();
    let names = walk.sources.iter().map(|&j| joints[j].name.to_string()).collect();
    let (tool_parent, tool) = walk.default_tool();
    let frames = walk.frames.into_iter().map(|(frame, _)| frame).collect();
    let build = RobotBuild { tool, tool_parent: Some(tool_parent), frames, ..RobotBuild::new(walk.joints, names) };
    Ok(Model { build, spans, warnings })
}

/// A link's own mass, checked before it merges with any other, so that a
/// negative mass is reported at the link where it is (and the joint that
/// holds it), whether the link moves, is welded to another or to the base.
/// (Its inertia is checked as part of the body it joins: exporters write
/// point-like inertias for welded frames that are only physical together.)
fn check_link(link: &LinkElement<'_>, parent: Option<&JointElement<'_>>) -> Result<()> {
    let Some(body) = link.inertial else { return Ok(()) };
    let alone = Joint::default().with_link(Link::point_mass(body.mass, Vector3::zeros()));
    if scara_core::Robot::<1>::tree(&[alone]).is_ok() {
        return Ok(());
    }
    // The fault in the loader's own words: the same validation, on this link alone.
    let build = RobotBuild::new(vec![alone], parent.map(|j| j.name.to_string()).into_iter().collect());
    match build_robot(build, String::new(), SourceFormat::Urdf, |_, _| Some(link.span.clone())) {
        Ok(_) => Ok(()),
        Err(mut e) => {
            e.message = format!("link {}: {}", quoted(link.name), e.message);
            Err(e)
        }
    }
}

/// How the links are connected: each link's parent joint and child joints.
struct Topology {
    /// The joint whose child each link is.
    parent_of: Vec<Option<usize>>,
    /// Each joint's parent and child link.
    parent: Vec<usize>,
    child: Vec<usize>,
    /// Each link's child joints, in Pinocchio's order.
    children: Vec<Vec<usize>>,
    root: usize,
    /// Each joint's span and name, for loop errors.
    text_lines: Vec<Range<usize>>,
}

impl Topology {
    fn of(
        text: Option<&str>,
        links: &[LinkElement<'_>],
        joints: &[JointElement<'_>],
        link_index: &HashMap<&str, usize>,
        dialect: Dialect,
    ) -> Result<Topology> {
        let mut parent_of = vec![None; links.len()];
        let mut parent = Vec::with_capacity(joints.len());
        let mut child = Vec::with_capacity(joints.len());
        let mut children = vec![Vec::new(); links.len()];
        for (j, joint) in joints.iter().enumerate() {
            let mut ends = [0; 2];
            for (end, (role, link)) in ends.iter_mut().zip([("parent", joint.parent), ("child", joint.child)]) {
                let Some(&i) = link_index.get(link) else {
                    let mut e =
                        LoadError::new(ErrorKind::Format, format!("its {role} link {} is not defined", quoted(link)))
                            .with_joint(joint.name)
                            .with_quantity(role)
                            .with_span(joint.span.clone());
                    // Typos are short, and looked for among a robot's worth of links:
                    // the distance is quadratic in a name's length.
                    if link.len() <= 64 && links.len() <= 10_000 {
                        let close = did_you_mean(link, links.iter().map(|l| l.name).filter(|n| n.len() <= 64));
                        if let Some(close) = close {
                            e = e.with_help(format!("did you mean {}?", quoted(close)));
                        }
                    }
                    return Err(e);
                };
                *end = i;
            }
            let [p, c] = ends;
            if p == c {
                return Err(LoadError::new(
                    ErrorKind::Unsupported,
                    format!("its parent and child are both link {}: the joint is a loop", quoted(joint.parent)),
                )
                .with_joint(joint.name)
                .with_help("a joint connects two links")
                .with_span(joint.span.clone()));
            }
            if let Some(first) = parent_of[c].replace(j) {
                let first: &JointElement<'_> = &joints[first];
                let line = text.map_or(String::new(), |text| format!(" (line {})", line_at(text, first.span.start)));
                return Err(LoadError::new(
                    ErrorKind::Unsupported,
                    format!(
                        "link {} is the child of both {}{line} and {}: the joints form a loop",
                        quoted(joint.child),
                        quoted(first.name),
                        quoted(joint.name)
                    ),
                )
                .with_joint(joint.name)
                .with_help("URDF describes trees: every link has at most one parent joint")
                .with_span(joint.span.clone()));
            }
            parent.push(p);
            child.push(c);
            children[p].push(j);
        }
        // Pinocchio's order: depth-first, and siblings by joint name, as urdfdom
        // (whose joint map is sorted by name) hands them over. File order would
        // differ from Pinocchio's wherever siblings are not written in name order.
        // MJCF's order is the file's, which MuJoCo numbers its joints in.
        if dialect == Dialect::Urdf {
            for siblings in &mut children {
                siblings.sort_by(|&a, &b| joints[a].name.as_bytes().cmp(joints[b].name.as_bytes()));
            }
        }
        let roots: Vec<usize> = (0..links.len()).filter(|&i| parent_of[i].is_none()).collect();
        let root = match roots.as_slice() {
            [root] => *root,
            [] => {
                return Err(LoadError::new(
                    ErrorKind::Unsupported,
                    "the robot has no root link: its joints form a loop",
                )
                .with_help("URDF describes trees: one link, the base, has no parent joint"))
            }
            several => {
                return Err(LoadError::new(
                    ErrorKind::Unsupported,
                    format!(
                        "the robot has {} root links: {}",
                        several.len(),
                        listed(several.iter().map(|&i| links[i].name), false)
                    ),
                )
                .with_help("one link, the base, may have no parent joint; connect the others with joints")
                .with_span(links[several[1]].span.clone()))
            }
        };
        let text_lines = joints.iter().map(|j| j.span.clone()).collect();
        Ok(Topology { parent_of, parent, child, children, root, text_lines })
    }

    /// The loop that joint `unreached` is on or below: with one root and one
    /// parent per link, a joint the walk from the root never reached hangs
    /// from a loop, found by climbing parents until a link repeats.
    fn loop_error(&self, joints: &[JointElement<'_>], unreached: usize) -> LoadError {
        let mut seen: HashMap<usize, usize> = HashMap::new();
        let mut path = Vec::new();
        let mut link = self.child[unreached];
        while let Some(j) = self.parent_of[link] {
            if let Some(&at) = seen.get(&link) {
                path.drain(..at);
                break;
            }
            seen.insert(link, path.len());
            path.push(j);
            link = self.parent[j];
        }
        path.sort_unstable();
        let first = path.first().copied().unwrap_or(unreached);
        LoadError::new(
            ErrorKind::Unsupported,
            format!(
                "the joints {} form a loop, apart from the root link",
                listed(path.iter().map(|&j| joints[j].name), true)
            ),
        )
        .with_joint(joints[first].name)
        .with_help(
            "URDF describes trees: every link but the base is the child of one joint, and all hang from the base",
        )
        .with_span(self.text_lines[first].clone())
    }
}

/// The depth-first walk from the root: scara's joints in Pinocchio's order.
struct Walk {
    joints: Vec<Joint>,
    /// The URDF joint of each model joint.
    sources: Vec<usize>,
    /// Whether each model joint's body has mass or inertia anywhere.
    massive: Vec<bool>,
    reached: Vec<bool>,
    warnings: Vec<String>,
    /// Each model joint's count of moving joints from the base to it, itself included.
    chain_length: Vec<usize>,
    /// Every link and fixed joint as a named frame, in walk order, with its
    /// depth: the number of joints, fixed ones included, from the root.
    frames: Vec<(NamedFrame, usize)>,
}

/// A joint to visit: it hangs from the body of model joint `owner` (`None`:
/// the base), whose link frame holds the joint's parent link at `parent_in_owner`.
struct Visit {
    joint: usize,
    owner: Option<usize>,
    parent_in_owner: Isometry3<f64>,
    /// Joints from the root to this one, itself included.
    depth: usize,
}

impl Walk {
    fn run(
        links: &[LinkElement<'_>],
        joints: &[JointElement<'_>],
        topology: &Topology,
        joint_index: &HashMap<&str, usize>,
        on_link: &[Vec<&FrameElement<'_>>],
        dialect: Dialect,
    ) -> Result<Walk> {
        let mut walk = Walk {
            joints: Vec::new(),
            sources: Vec::new(),
            massive: Vec::new(),
            reached: vec![false; joints.len()],
            warnings: Vec::new(),
            chain_length: Vec::new(),
            frames: Vec::new(),
        };
        let below = |link: usize, owner: Option<usize>, frame: Isometry3<f64>, depth: usize| {
            topology.children[link].iter().rev().map(move |&joint| Visit {
                joint,
                owner,
                parent_in_owner: frame,
                depth: depth + 1,
            })
        };
        let named = |name: &str, link: Option<usize>, offset: Isometry3<f64>| NamedFrame {
            name: name.to_string(),
            link,
            offset,
        };
        let link_frames = |walk: &mut Walk, link: usize, owner: Option<usize>, frame: Isometry3<f64>, depth: usize| {
            walk.frames.push((named(links[link].name, owner, frame), depth));
            for site in &on_link[link] {
                walk.frames.push((named(site.name, owner, frame * site.pose), depth));
            }
        };
        link_frames(&mut walk, topology.root, None, Isometry3::identity(), 0);
        // Children go on the stack last first, so that they come off in order:
        // the preorder of the recursive walk, without its recursion.
        let mut stack: Vec<Visit> = below(topology.root, None, Isometry3::identity(), 0).collect();
        while let Some(Visit { joint: j, owner, parent_in_owner, depth }) = stack.pop() {
            walk.reached[j] = true;
            let joint = &joints[j];
            let child = topology.child[j];
            let origin = parent_in_owner * joint.origin;
            if !finite_pose(&origin) {
                return Err(LoadError::new(
                    ErrorKind::Physics,
                    "its placement, through the fixed joints above it, is too large to compute (it overflows)",
                )
                .with_joint(joint.name)
                .with_quantity("origin")
                .with_help("<origin xyz=\"…\"/> of a robot's size, in m")
                .with_span(joint.origin_span.clone().unwrap_or_else(|| joint.span.clone())));
            }
            let body = links[child].inertial;
            let (owner, frame) = match joint.kind {
                Kind::Fixed => {
                    // A link of no mass and no inertia (a sensor's or a tool's frame) adds
                    // nothing: welding it would only round the body's centre of mass.
                    if let (Some(b), Some(body)) = (owner, body.filter(weighs)) {
                        let merged = walk.joints[b].link.combined(&body.transformed(&origin));
                        if !finite_link(&merged) {
                            return Err(LoadError::new(
                                ErrorKind::Physics,
                                format!(
                                    "link {}, welded by this fixed joint, makes the mass properties of the body it \
                                     joins overflow",
                                    quoted(joint.child)
                                ),
                            )
                            .with_joint(joint.name)
                            .with_quantity("inertia")
                            .with_span(links[child].span.clone()));
                        }
                        walk.joints[b].link = merged;
                        walk.massive[b] = true;
                    }
                    (owner, origin)
                }
                kind => {
                    let model = walk.moving(joint, kind, origin, body, owner, joint_index)?;
                    walk.joints.push(model);
                    walk.sources.push(j);
                    walk.massive.push(body.is_some_and(|b| weighs(&b)));
                    walk.chain_length.push(1 + owner.map_or(0, |o| walk.chain_length[o]));
                    (Some(walk.joints.len() - 1), Isometry3::identity())
                }
            };
            link_frames(&mut walk, child, owner, frame, depth);
            // MJCF's welds are no elements of the file: their bodies are the frames.
            if joint.kind == Kind::Fixed && dialect == Dialect::Urdf {
                walk.frames.push((named(joint.name, owner, frame), depth));
            }
            stack.extend(below(child, owner, frame, depth));
        }
        Ok(walk)
    }

    /// The tool by default: the deepest link (fixed links included) on the
    /// link of the main chain's last joint, the moving joint with the most
    /// moving joints above it (the first such in walk order). Among links
    /// equally deep, `tool0` (ROS-Industrial's name for the tool flange)
    /// wins, else the first in walk order: for UR arms, `tool0`. A link or
    /// fixed joint named `tool` on a moving link comes before all these:
    /// it is the tool frame scara writes, which may sit on an inner link.
    fn default_tool(&self) -> (usize, Isometry3<f64>) {
        let named_tool = self.frames.iter().find(|(frame, _)| frame.name == "tool" && frame.link.is_some());
        if let Some((NamedFrame { link: Some(link), offset, .. }, _)) = named_tool {
            return (*link, *offset);
        }
        let longest = self.chain_length.iter().copied().max().unwrap_or(0);
        let last = self.chain_length.iter().position(|&n| n == longest).unwrap_or(0);
        let on_last = || self.frames.iter().filter(|(frame, _)| frame.link == Some(last));
        let deepest = on_last().map(|(_, depth)| *depth).max().unwrap_or(0);
        let mut candidates = on_last().filter(|(_, depth)| *depth == deepest).map(|(frame, _)| frame);
        let first = candidates.clone().next();
        let chosen = candidates.find(|frame| frame.name == "tool0").or(first);
        (last, chosen.map_or(Isometry3::identity(), |frame| frame.offset))
    }

    /// The model joint of a moving URDF joint.
    fn moving(
        &mut self,
        joint: &JointElement<'_>,
        kind: Kind,
        origin: Isometry3<f64>,
        body: Option<Link>,
        owner: Option<usize>,
        joint_index: &HashMap<&str, usize>,
    ) -> Result<Joint> {
        let model_kind = if kind == Kind::Prismatic { JointType::Prismatic } else { JointType::Revolute };
        // A direction is the same at any scale: scaling large entries down keeps its norm finite.
        let largest = joint.axis.amax();
        let axis = if largest > 1.0 { joint.axis / largest } else { joint.axis };
        let Some(mut model) = axis_joint(model_kind, origin, axis) else {
            return Err(LoadError::new(
                ErrorKind::Unsupported,
                format!("axis is {:?}: a joint axis needs a direction", [joint.axis.x, joint.axis.y, joint.axis.z]),
            )
            .with_joint(joint.name)
            .with_quantity("axis")
            .with_help("<axis xyz=\"x y z\"/> with x, y, z not all zero")
            .with_span(joint.span.clone()));
        };
        model.link_frame *= joint.child_offset;
        model.link = body.unwrap_or_default();
        model.parent = owner;
        // A limit of zero is read as none: exporters write effort="0" velocity="0" for "not given".
        let positive = |v: Option<f64>| v.filter(|v| *v > 0.0);
        model.limits = match (&joint.limit, kind) {
            (Some(l), Kind::Continuous) => {
                Limits { position: None, velocity: positive(l.velocity), effort: positive(l.effort) }
            }
            (Some(l), _) => Limits {
                // A side without a bound is unbounded (URDF 1.2 reads an omitted bound so).
                position: match (l.lower, l.upper) {
                    (None, None) => None,
                    (lower, upper) => Some([lower.unwrap_or(f64::NEG_INFINITY), upper.unwrap_or(f64::INFINITY)]),
                },
                velocity: positive(l.velocity),
                effort: positive(l.effort),
            },
            (None, Kind::Continuous) => Limits::default(),
            (None, _) => {
                let kind = if kind == Kind::Prismatic { "prismatic" } else { "revolute" };
                self.warnings.push(format!(
                    "joint {} is {kind} but has no <limit>: it is loaded without position, velocity or effort limits",
                    quoted(joint.name)
                ));
                Limits::default()
            }
        };
        if let Some(([damping, friction], _)) = joint.dynamics {
            model.friction.viscous = damping;
            model.friction.coulomb = [friction, -friction];
        }
        if let Some((target, _)) = joint.mimic {
            let missing = if joint_index.contains_key(target) { "" } else { ", which is not a joint of this file" };
            self.warnings.push(format!(
                "joint {} mimics {}{missing}: it is loaded as an independent joint",
                quoted(joint.name),
                quoted(target)
            ));
        }
        Ok(model)
    }
}

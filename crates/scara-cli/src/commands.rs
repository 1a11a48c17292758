//! The commands: each loads a robot, calls scara-core and renders the result.

use std::path::Path;

use serde_json::{json, Value};

use scara_core::nalgebra::{DMatrix, Matrix4};
use scara_core::{
    closed_form_into, coriolis_matrix, forward_kinematics, gravity_torques, lagrange_into, mass_matrix, rnea_into,
    robots, velocity_terms, Frame, Friction, JointType, ScaraParameters, Workspace,
};
use scara_io::{joint_type_name, JointState, LoadedRobot, SourceFormat};

use crate::render::{exact, fixed, json, json_matrix, OutputFormat, Table};
use crate::{Failure, Method, Output, StateArgs, Target};

type Outcome = Result<Output, Failure>;

pub(crate) fn load(path: &Path) -> Result<LoadedRobot, Failure> {
    Ok(scara_io::load(path)?)
}

/// The seed's SCARA and state, as `scara-cli torques` with no robot file uses them.
pub(crate) fn seed() -> LoadedRobot {
    let s = robots::SEED_STATE;
    LoadedRobot {
        robot: robots::seed_scara(),
        name: "seed-scara".into(),
        joint_names: vec!["j1".into(), "j2".into(), "j3".into()],
        state: Some(JointState { q: s.q.to_vec(), qd: s.qd.to_vec(), qdd: s.qdd.to_vec() }),
        warnings: Vec::new(),
        format: SourceFormat::Toml,
        motion: None,
    }
}

pub(crate) fn kinds(loaded: &LoadedRobot) -> Vec<JointType> {
    loaded.robot.joints().iter().map(|j| j.kind).collect()
}

pub(crate) fn unit(kind: JointType) -> &'static str {
    match kind {
        JointType::Revolute => "N·m",
        JointType::Prismatic => "N",
    }
}

/// A comma-separated list of one number per joint, revolute entries in degrees when `deg`.
pub(crate) fn parse_list(flag: &str, text: &str, loaded: &LoadedRobot, deg: bool) -> Result<Vec<f64>, Failure> {
    let items: Vec<&str> = text.split([',', ' ']).map(str::trim).filter(|s| !s.is_empty()).collect();
    let mut values = Vec::with_capacity(items.len());
    for item in &items {
        match item.parse::<f64>() {
            Ok(x) if x.is_finite() => values.push(x),
            Ok(x) => return Err(Failure::Usage(format!("--{flag}: {x} is not a finite number"))),
            Err(_) => {
                return Err(Failure::Usage(format!(
                    "--{flag}: `{item}` is not a number (expected a comma-separated list such as 0,0.5,1)"
                )))
            }
        }
    }
    let dof = loaded.robot.dof();
    if values.len() != dof {
        return Err(Failure::Usage(format!(
            "--{flag} has {} value{}, but robot \"{}\" has {dof} joints ({})",
            values.len(),
            if values.len() == 1 { "" } else { "s" },
            loaded.name,
            loaded.joint_names.join(", ")
        )));
    }
    if deg {
        for (v, k) in values.iter_mut().zip(kinds(loaded)) {
            if k == JointType::Revolute {
                *v = v.to_radians();
            }
        }
    }
    Ok(values)
}

/// One state vector: from the command line, else the file's `[state]`, else zeros (with a warning).
pub(crate) fn vector(
    loaded: &LoadedRobot,
    flag: &str,
    given: &Option<String>,
    deg: bool,
    warnings: &mut Vec<String>,
) -> Result<Vec<f64>, Failure> {
    let from_file = loaded.state.as_ref().map(|s| match flag {
        "q" => s.q.clone(),
        "qd" => s.qd.clone(),
        _ => s.qdd.clone(),
    });
    match (given, from_file) {
        (Some(text), _) => parse_list(flag, text, loaded, deg),
        (None, Some(v)) => Ok(v),
        (None, None) => {
            // One warning for all the vectors left at zero.
            let prefix = "the robot file has no [state] and the command line gives no";
            match warnings.iter_mut().find(|w| w.starts_with(prefix)) {
                Some(w) => *w = w.replace(": using zeros", &format!(", --{flag}: using zeros")),
                None => warnings.push(format!("{prefix} --{flag}: using zeros")),
            }
            Ok(vec![0.0; loaded.robot.dof()])
        }
    }
}

/// The state q, q̇, q̈.
pub(crate) fn state(loaded: &LoadedRobot, args: &StateArgs, warnings: &mut Vec<String>) -> Result<JointState, Failure> {
    Ok(JointState {
        q: vector(loaded, "q", &args.q, args.deg, warnings)?,
        qd: vector(loaded, "qd", &args.qd, args.deg, warnings)?,
        qdd: vector(loaded, "qdd", &args.qdd, args.deg, warnings)?,
    })
}

/// A core error's message with the joint it is about named as the robot
/// file names it: the core counts joints from 0, users know them by name.
pub(crate) fn core_message(loaded: &LoadedRobot, e: &scara_core::Error) -> String {
    let message = e.to_string();
    let Some((i, name)) = e.joint().and_then(|i| Some((i, loaded.joint_names.get(i)?))) else {
        return message;
    };
    // The core writes "joint {i}: …" first, or "… at joint {i}: …"; the first
    // mention (not a longer number) is the joint at fault.
    let needle = format!("joint {i}");
    let mut from = 0;
    while let Some(k) = message[from..].find(&needle) {
        let (at, end) = (from + k, from + k + needle.len());
        if !message[end..].starts_with(|c: char| c.is_ascii_digit()) {
            return format!("{}joint \"{name}\"{}", &message[..at], &message[end..]);
        }
        from = end;
    }
    message
}

/// A core error as a failure of bad input, its joint named (see [`core_message`]).
pub(crate) fn core_failure(loaded: &LoadedRobot) -> impl Fn(scara_core::Error) -> Failure + '_ {
    move |e| Failure::Usage(core_message(loaded, &e))
}

/// The largest difference between any two methods' values, entry by entry.
pub(crate) fn max_difference(methods: &[&[f64]]) -> f64 {
    let mut worst: f64 = 0.0;
    for (i, a) in methods.iter().enumerate() {
        for b in &methods[i + 1..] {
            for (x, y) in a.iter().zip(b.iter()) {
                worst = worst.max((x - y).abs());
            }
        }
    }
    worst
}

pub fn torques(
    path: Option<&Path>,
    args: &StateArgs,
    method: Method,
    no_friction: bool,
    format: OutputFormat,
) -> Outcome {
    let loaded = match path {
        Some(p) => load(p)?,
        None => seed(),
    };
    let mut warnings = loaded.warnings.clone();
    let s = state(&loaded, args, &mut warnings)?;
    let robot = &loaded.robot;
    let friction = if no_friction { Friction::Excluded } else { Friction::Included };
    let scara = ScaraParameters::from_robot(robot);
    let methods: Vec<Method> = match method {
        Method::All => {
            let mut m = vec![Method::Rnea, Method::Lagrange];
            if scara.is_ok() {
                m.push(Method::ClosedForm);
            }
            m
        }
        Method::ClosedForm => {
            if let Err(e) = scara {
                return Err(Failure::Usage(format!("--method closed-form: {}", core_message(&loaded, &e))));
            }
            vec![Method::ClosedForm]
        }
        m => vec![m],
    };
    let mut ws = Workspace::new();
    let mut results: Vec<(&'static str, Vec<f64>)> = Vec::new();
    for m in &methods {
        let mut tau = vec![0.0; robot.dof()];
        let name = match m {
            Method::Rnea => {
                rnea_into(robot, &mut ws, &s.q, &s.qd, &s.qdd, friction, &mut tau).map_err(core_failure(&loaded))?;
                "rnea"
            }
            Method::Lagrange => {
                lagrange_into(robot, &mut ws, &s.q, &s.qd, &s.qdd, friction, &mut tau)
                    .map_err(core_failure(&loaded))?;
                "lagrange"
            }
            _ => {
                closed_form_into(robot, &s.q, &s.qd, &s.qdd, friction, &mut tau).map_err(core_failure(&loaded))?;
                "closed_form"
            }
        };
        results.push((name, tau));
    }
    let max_difference = max_difference(&results.iter().map(|(_, t)| t.as_slice()).collect::<Vec<_>>());
    let kinds = kinds(&loaded);
    let stdout = match format {
        OutputFormat::Json => {
            let torques: serde_json::Map<String, Value> =
                results.iter().map(|(n, t)| (n.to_string(), json!(t))).collect();
            json(&json!({
                "robot": loaded.name,
                "dof": robot.dof(),
                "joints": loaded.joint_names,
                "types": kinds.iter().map(|k| joint_type_name(*k)).collect::<Vec<_>>(),
                "units": kinds.iter().map(|k| unit(*k)).collect::<Vec<_>>(),
                "q": s.q,
                "qd": s.qd,
                "qdd": s.qdd,
                "friction": !no_friction,
                "methods": results.iter().map(|(n, _)| *n).collect::<Vec<_>>(),
                "torques": torques,
                "max_difference": max_difference,
                "warnings": warnings,
            }))
        }
        OutputFormat::Table | OutputFormat::Csv => {
            let mut header = vec!["joint".to_string(), "type".into(), "q".into(), "qd".into(), "qdd".into()];
            header.extend(results.iter().map(|(n, _)| n.to_string()));
            header.push("unit".into());
            let mut table = Table::new(header);
            let number = if format == OutputFormat::Csv { exact } else { fixed };
            for i in 0..robot.dof() {
                let mut row = vec![
                    loaded.joint_names[i].clone(),
                    joint_type_name(kinds[i]).to_string(),
                    number(s.q[i]),
                    number(s.qd[i]),
                    number(s.qdd[i]),
                ];
                row.extend(results.iter().map(|(_, t)| number(t[i])));
                row.push(unit(kinds[i]).to_string());
                table.row(row);
            }
            if format == OutputFormat::Csv {
                table.csv()
            } else {
                let friction = if no_friction { "friction and armature left out" } else { "friction included" };
                let mut out = format!("robot: {} ({} joints, {friction})\n", loaded.name, robot.dof());
                out.push_str(&table.render());
                if results.len() > 1 {
                    out.push_str(&format!("max difference between methods: {max_difference:.3e}\n"));
                }
                out
            }
        }
    };
    Ok(Output { stdout, warnings })
}

fn limits_text(limits: &scara_core::Limits) -> String {
    match limits.position {
        Some([lo, hi]) => format!("[{}, {}]", fixed(lo), fixed(hi)),
        None => "none".into(),
    }
}

pub fn info(path: &Path, format: OutputFormat) -> Outcome {
    let loaded = load(path)?;
    let robot = &loaded.robot;
    let parent_name = |p: Option<usize>| p.map(|p| loaded.joint_names[p].clone());
    let total_mass: f64 = robot.joints().iter().map(|j| j.link.mass).sum();
    let g = robot.gravity();
    let stdout = match format {
        OutputFormat::Json => {
            let joints: Vec<Value> = robot
                .joints()
                .iter()
                .enumerate()
                .map(|(i, j)| {
                    let m = &j.link.inertia;
                    json!({
                        "name": loaded.joint_names[i],
                        "type": joint_type_name(j.kind),
                        "parent": parent_name(j.parent),
                        "limits": {
                            "position": j.limits.position,
                            "velocity": j.limits.velocity,
                            "effort": j.limits.effort,
                        },
                        "friction": { "viscous": j.friction.viscous, "coulomb": j.friction.coulomb },
                        "armature": j.armature,
                        "mass": j.link.mass,
                        "com": [j.link.com.x, j.link.com.y, j.link.com.z],
                        "inertia": [m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]],
                    })
                })
                .collect();
            json(&json!({
                "robot": loaded.name,
                "source": loaded.format.name(),
                "dof": robot.dof(),
                "gravity": [g.x, g.y, g.z],
                "total_mass": total_mass,
                "joints": joints,
                "has_state": loaded.state.is_some(),
                "warnings": loaded.warnings,
            }))
        }
        OutputFormat::Table | OutputFormat::Csv => {
            let mut table =
                Table::new(["#", "joint", "type", "parent", "limits", "viscous", "coulomb", "armature", "mass"]);
            for (i, j) in robot.joints().iter().enumerate() {
                let number = if format == OutputFormat::Csv { exact } else { fixed };
                table.row(vec![
                    (i + 1).to_string(),
                    loaded.joint_names[i].clone(),
                    joint_type_name(j.kind).into(),
                    parent_name(j.parent).unwrap_or_else(|| "base".into()),
                    limits_text(&j.limits),
                    number(j.friction.viscous),
                    number(j.friction.coulomb),
                    number(j.armature),
                    number(j.link.mass),
                ]);
            }
            if format == OutputFormat::Csv {
                table.csv()
            } else {
                let mut out = format!(
                    "robot: {} ({}), {} degrees of freedom, gravity [{}, {}, {}] m/s²\n",
                    loaded.name,
                    loaded.format.name(),
                    robot.dof(),
                    g.x,
                    g.y,
                    g.z
                );
                out.push_str(&table.render());
                out.push_str(&format!("total moving mass: {} kg\n", fixed(total_mass)));
                out
            }
        }
    };
    Ok(Output { stdout, warnings: loaded.warnings.clone() })
}

fn pose_json(name: &str, t: &Matrix4<f64>) -> Value {
    let r = t.fixed_view::<3, 3>(0, 0).into_owned();
    let [roll, pitch, yaw] = scara_io::rpy(&r);
    json!({
        "name": name,
        "position": [t[(0, 3)], t[(1, 3)], t[(2, 3)]],
        "rotation": [[r[(0, 0)], r[(0, 1)], r[(0, 2)]], [r[(1, 0)], r[(1, 1)], r[(1, 2)]], [r[(2, 0)], r[(2, 1)], r[(2, 2)]]],
        "rpy": [roll, pitch, yaw],
    })
}

pub fn fk(path: &Path, args: &StateArgs, format: OutputFormat) -> Outcome {
    let loaded = load(path)?;
    let mut warnings = loaded.warnings.clone();
    let q = vector(&loaded, "q", &args.q, args.deg, &mut warnings)?;
    let poses = forward_kinematics(&loaded.robot, &q).map_err(core_failure(&loaded))?;
    let mut frames: Vec<(String, Matrix4<f64>)> = vec![("base".into(), loaded.robot.base().to_homogeneous())];
    frames.extend(loaded.joint_names.iter().cloned().zip(poses.links.iter().copied()));
    frames.push(("tool".into(), poses.tool));
    let stdout = match format {
        OutputFormat::Json => json(&json!({
            "robot": loaded.name,
            "q": q,
            "frames": frames.iter().map(|(n, t)| pose_json(n, t)).collect::<Vec<_>>(),
            "warnings": warnings,
        })),
        _ => {
            let mut table = Table::new(["frame", "x", "y", "z", "roll", "pitch", "yaw"]);
            let number = if format == OutputFormat::Csv { exact } else { fixed };
            for (name, t) in &frames {
                let r = t.fixed_view::<3, 3>(0, 0).into_owned();
                let [roll, pitch, yaw] = scara_io::rpy(&r);
                table.row(vec![
                    name.clone(),
                    number(t[(0, 3)]),
                    number(t[(1, 3)]),
                    number(t[(2, 3)]),
                    number(roll),
                    number(pitch),
                    number(yaw),
                ]);
            }
            if format == OutputFormat::Csv {
                table.csv()
            } else {
                let mut out = format!(
                    "robot: {} — world poses, positions in m, rotations as URDF roll-pitch-yaw in rad\n",
                    loaded.name
                );
                out.push_str(&table.render());
                out
            }
        }
    };
    Ok(Output { stdout, warnings })
}

pub fn jacobian(path: &Path, args: &StateArgs, frame_name: &str, format: OutputFormat) -> Outcome {
    let loaded = load(path)?;
    let mut warnings = loaded.warnings.clone();
    let q = vector(&loaded, "q", &args.q, args.deg, &mut warnings)?;
    let frame = if frame_name == "tool" {
        Frame::Tool
    } else if let Some(i) = loaded.joint_index(frame_name) {
        Frame::Link(i)
    } else {
        return Err(Failure::Usage(format!(
            "--frame: no joint named \"{frame_name}\"; use \"tool\" or one of: {}",
            loaded.joint_names.join(", ")
        )));
    };
    let j = scara_core::jacobian(&loaded.robot, &q, frame).map_err(core_failure(&loaded))?;
    let rows = ["vx", "vy", "vz", "wx", "wy", "wz"];
    let stdout = match format {
        OutputFormat::Json => json(&json!({
            "robot": loaded.name,
            "frame": frame_name,
            "joints": loaded.joint_names,
            "q": q,
            "rows": rows,
            "jacobian": json_matrix(&j),
            "warnings": warnings,
        })),
        _ => {
            let mut header = vec!["row".to_string()];
            header.extend(loaded.joint_names.iter().cloned());
            let mut table = Table::new(header);
            let number = if format == OutputFormat::Csv { exact } else { fixed };
            for (r, label) in rows.iter().enumerate() {
                let mut row = vec![label.to_string()];
                row.extend((0..j.ncols()).map(|c| number(j[(r, c)])));
                table.row(row);
            }
            if format == OutputFormat::Csv {
                table.csv()
            } else {
                let mut out = format!(
                    "robot: {} — Jacobian of frame \"{frame_name}\" in the world frame (m/s and rad/s per unit q̇)\n",
                    loaded.name
                );
                out.push_str(&table.render());
                out
            }
        }
    };
    Ok(Output { stdout, warnings })
}

fn matrix_table(m: &DMatrix<f64>, names: &[String]) -> String {
    let mut header = vec![String::new()];
    header.extend(names.iter().cloned());
    let mut table = Table::new(header);
    for (i, name) in names.iter().enumerate() {
        let mut row = vec![name.clone()];
        row.extend((0..m.ncols()).map(|k| fixed(m[(i, k)])));
        table.row(row);
    }
    table.render()
}

pub fn terms(path: &Path, args: &StateArgs, format: OutputFormat) -> Outcome {
    let loaded = load(path)?;
    let mut warnings = loaded.warnings.clone();
    let s = JointState {
        q: vector(&loaded, "q", &args.q, args.deg, &mut warnings)?,
        qd: vector(&loaded, "qd", &args.qd, args.deg, &mut warnings)?,
        qdd: Vec::new(),
    };
    let robot = &loaded.robot;
    let d = mass_matrix(robot, &s.q).map_err(core_failure(&loaded))?;
    let h = velocity_terms(robot, &s.q, &s.qd).map_err(core_failure(&loaded))?;
    let c = gravity_torques(robot, &s.q).map_err(core_failure(&loaded))?;
    let coriolis = coriolis_matrix(robot, &s.q, &s.qd).map_err(core_failure(&loaded))?;
    let names = &loaded.joint_names;
    let stdout = match format {
        OutputFormat::Json => json(&json!({
            "robot": loaded.name,
            "joints": names,
            "q": s.q,
            "qd": s.qd,
            "mass_matrix": json_matrix(&d),
            "velocity_terms": h,
            "gravity_torques": c,
            "coriolis_matrix": json_matrix(&coriolis),
            "warnings": warnings,
        })),
        OutputFormat::Csv => {
            let mut table = Table::new(["term", "row", "column", "value"]);
            for (term, m) in [("mass_matrix", &d), ("coriolis_matrix", &coriolis)] {
                for i in 0..m.nrows() {
                    for k in 0..m.ncols() {
                        table.row(vec![term.into(), names[i].clone(), names[k].clone(), exact(m[(i, k)])]);
                    }
                }
            }
            for (term, v) in [("velocity_terms", &h), ("gravity_torques", &c)] {
                for (i, x) in v.iter().enumerate() {
                    table.row(vec![term.into(), names[i].clone(), String::new(), exact(*x)]);
                }
            }
            table.csv()
        }
        OutputFormat::Table => {
            let mut out = format!("robot: {} — Euler-Lagrange terms, τ = D(q) q̈ + h(q, q̇) + C(q)\n", loaded.name);
            out.push_str("\nmass matrix D(q):\n");
            out.push_str(&matrix_table(&d, names));
            let mut vectors = Table::new(["joint", "h(q, qd)", "C(q)"]);
            for i in 0..names.len() {
                vectors.row(vec![names[i].clone(), fixed(h[i]), fixed(c[i])]);
            }
            out.push_str("\nvelocity terms h(q, q̇) and gravity torques C(q):\n");
            out.push_str(&vectors.render());
            out.push_str("\nCoriolis matrix C(q, q̇) (Christoffel form, C q̇ = h):\n");
            out.push_str(&matrix_table(&coriolis, names));
            out
        }
    };
    Ok(Output { stdout, warnings })
}

/// A deterministic spread of test states: positions inside the limits where
/// they are finite, velocities and accelerations in [−1, 1].
fn test_states(loaded: &LoadedRobot, count: usize) -> Vec<JointState> {
    let mut seed: u64 = 0x5ca7a;
    let mut next = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64) / ((1u64 << 53) as f64)
    };
    let mut states = Vec::new();
    for _ in 0..count {
        let mut s = JointState::default();
        for j in loaded.robot.joints() {
            let [lo, hi] = match j.limits.position {
                Some([lo, hi]) if lo.is_finite() && hi.is_finite() => [lo, hi],
                _ => [-std::f64::consts::PI, std::f64::consts::PI],
            };
            s.q.push(lo + (hi - lo) * next());
            s.qd.push(2.0 * next() - 1.0);
            s.qdd.push(2.0 * next() - 1.0);
        }
        states.push(s);
    }
    states
}

pub fn check(path: &Path, strict: bool, format: OutputFormat) -> Result<Output, (Failure, Option<Output>)> {
    let loaded = load(path).map_err(|f| (f, None))?;
    let robot = &loaded.robot;
    let mut warnings = loaded.warnings.clone();
    let mut states = test_states(&loaded, 4);
    if let Some(s) = &loaded.state {
        states.insert(0, s.clone());
    }
    let mut ws = Workspace::new();
    let (mut rnea_lagrange, mut asymmetry, mut min_eigen) = (0.0f64, 0.0f64, f64::INFINITY);
    let mut failure = None;
    for s in &states {
        let mut a = vec![0.0; robot.dof()];
        let mut b = vec![0.0; robot.dof()];
        let run = rnea_into(robot, &mut ws, &s.q, &s.qd, &s.qdd, Friction::Included, &mut a)
            .and_then(|()| lagrange_into(robot, &mut ws, &s.q, &s.qd, &s.qdd, Friction::Included, &mut b))
            .and_then(|()| mass_matrix(robot, &s.q));
        let d = match run {
            Ok(d) => d,
            Err(e) => {
                failure = Some(core_message(&loaded, &e));
                break;
            }
        };
        let scale = 1.0 + a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        rnea_lagrange = rnea_lagrange.max(a.iter().zip(&b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale);
        let dscale = 1.0 + d.amax();
        asymmetry = asymmetry.max((&d - d.transpose()).amax() / dscale);
        let eig = d.clone().symmetric_eigen();
        min_eigen = min_eigen.min(eig.eigenvalues.min() / dscale);
    }
    let tolerance = 1e-8;
    let checks = [
        ("RNEA = Euler-Lagrange", rnea_lagrange <= tolerance, rnea_lagrange),
        ("mass matrix symmetric", asymmetry <= tolerance, asymmetry),
        ("mass matrix positive semi-definite", min_eigen >= -tolerance, min_eigen),
    ];
    if min_eigen.abs() <= tolerance {
        warnings.push(
            "the mass matrix is singular at some states (a joint moves no mass and has no armature): \
             forward dynamics is not defined there"
                .into(),
        );
    }
    let passed = failure.is_none() && checks.iter().all(|c| c.1);
    let kinds = kinds(&loaded);
    let revolute = kinds.iter().filter(|k| **k == JointType::Revolute).count();
    let total_mass: f64 = robot.joints().iter().map(|j| j.link.mass).sum();
    let stdout = match format {
        OutputFormat::Json => json(&json!({
            "robot": loaded.name,
            "file": path.display().to_string(),
            "valid": true,
            "passed": passed,
            "dof": robot.dof(),
            "revolute": revolute,
            "prismatic": robot.dof() - revolute,
            "total_mass": total_mass,
            "states_checked": states.len(),
            "checks": checks.iter().map(|(n, ok, v)| json!({"name": n, "passed": ok, "value": v})).collect::<Vec<_>>(),
            "warnings": warnings,
        })),
        _ => {
            let mut table = Table::new(["check", "result", "value"]);
            for (name, ok, v) in &checks {
                table.row(vec![name.to_string(), if *ok { "pass" } else { "FAIL" }.into(), format!("{v:.3e}")]);
            }
            if format == OutputFormat::Csv {
                table.csv()
            } else {
                let mut out = format!(
                    "{}: robot \"{}\" ({}), {} joints ({revolute} revolute, {} prismatic), moving mass {} kg\n",
                    path.display(),
                    loaded.name,
                    loaded.format.name(),
                    robot.dof(),
                    robot.dof() - revolute,
                    fixed(total_mass)
                );
                out.push_str(&format!("checked at {} states:\n", states.len()));
                out.push_str(&table.render());
                out.push_str(if passed { "ok\n" } else { "FAILED\n" });
                out
            }
        }
    };
    let strict_failure = strict && !warnings.is_empty();
    let output = Output { stdout, warnings };
    if let Some(f) = failure {
        return Err((Failure::CheckFailed(f), Some(output)));
    }
    if !passed {
        return Err((Failure::CheckFailed("the dynamics are not consistent (see the table)".into()), Some(output)));
    }
    if strict_failure {
        return Err((Failure::CheckFailed("warnings with --strict".into()), Some(output)));
    }
    Ok(output)
}

pub fn convert(path: &Path, to: Target, output: Option<&Path>) -> Outcome {
    let loaded = load(path)?;
    let mut warnings = loaded.warnings.clone();
    let text = match to {
        Target::Urdf => {
            let (text, w) = scara_io::to_urdf(&loaded);
            warnings.extend(w);
            text
        }
        Target::Toml => scara_io::to_toml(&loaded),
    };
    match output {
        Some(out) => {
            std::fs::write(out, &text).map_err(|e| Failure::Usage(format!("cannot write {}: {e}", out.display())))?;
            Ok(Output { stdout: String::new(), warnings })
        }
        None => Ok(Output { stdout: text, warnings }),
    }
}

#[cfg(test)]
mod tests {
    use super::max_difference;

    #[test]
    fn max_difference_is_the_largest_gap_between_any_two_methods() {
        assert_eq!(max_difference(&[]), 0.0);
        assert_eq!(max_difference(&[&[1.0, 2.0]]), 0.0);
        assert_eq!(max_difference(&[&[1.0, 2.0], &[1.5, 2.0], &[1.0, -1.0]]), 3.0);
    }
}

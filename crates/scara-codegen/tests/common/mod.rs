//! Robots to generate code for, generated code compiled and run on
//! states, and the generic algorithms' answers at the same states.

#![allow(dead_code)]

pub mod invariants;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_codegen::{generate, Language, Options, Scalar};
use scara_core::nalgebra::{DMatrixViewMut, Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use scara_core::{
    crba_into, forward_dynamics_into, frame_pose_into, jacobian_into, rnea_derivatives_into, rnea_into, Drive, Frame,
    Friction, Joint, JointType, Link, Robot, State, Workspace,
};
use scara_io::{AnyRobot, LoadedRobot, SourceFormat};

pub fn example(file: &str) -> LoadedRobot {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(file);
    scara_io::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

pub fn named(robot: AnyRobot, name: &str) -> LoadedRobot {
    let names = (0..robot.dof()).map(|i| format!("joint_{i}")).collect();
    LoadedRobot::new(robot, name.into(), names, SourceFormat::Toml)
}

pub fn puma560() -> LoadedRobot {
    named(scara_core::robots::puma560(), "puma560")
}

fn rotation(rng: &mut StdRng) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(
        rng.random_range(-3.0..3.0),
        rng.random_range(-1.5..1.5),
        rng.random_range(-3.0..3.0),
    )
}

fn pose(rng: &mut StdRng) -> Isometry3<f64> {
    let t = Translation3::new(rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3));
    Isometry3::from_parts(t, rotation(rng))
}

/// A rigid body: principal moments that keep the triangle inequality, turned.
fn link(rng: &mut StdRng) -> Link {
    let (a, b): (f64, f64) = (rng.random_range(0.01..0.1), rng.random_range(0.01..0.1));
    let c = rng.random_range((a - b).abs() + 0.001..a + b);
    let r = rotation(rng).to_rotation_matrix().into_inner();
    let inertia: Matrix3<f64> = r * Matrix3::from_diagonal(&Vector3::new(a, b, c)) * r.transpose();
    let inertia = (inertia + inertia.transpose()) * 0.5;
    let com = Vector3::new(rng.random_range(-0.2..0.2), rng.random_range(-0.2..0.2), rng.random_range(-0.2..0.2));
    Link::new(rng.random_range(0.5..5.0), com, inertia)
}

/// One of the twists arms have (0, ±90°, 180°) or any other.
fn angle(rng: &mut StdRng) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    match rng.random_range(0..5) {
        0 => 0.0,
        1 => FRAC_PI_2,
        2 => -FRAC_PI_2,
        3 => PI,
        _ => rng.random_range(-PI..PI),
    }
}

/// A random robot of `dof` joints, some prismatic: a tree when `tree`,
/// with friction, drives, armature, payload, tool, base and a turned
/// gravity when `everything`.
pub fn random_robot(seed: u64, dof: usize, tree: bool, everything: bool) -> LoadedRobot {
    let mut rng = StdRng::seed_from_u64(seed);
    let joints: Vec<Joint> = (0..dof)
        .map(|i| {
            let kind = if rng.random_range(0..3) == 0 { JointType::Prismatic } else { JointType::Revolute };
            let length = |rng: &mut StdRng| if rng.random_range(0..3) == 0 { 0.0 } else { rng.random_range(-0.5..0.5) };
            let (theta, d, a, alpha) = (angle(&mut rng), length(&mut rng), length(&mut rng), angle(&mut rng));
            let mut joint = match rng.random_range(0..3) {
                0 => Joint::mdh(kind, alpha, a, theta, d),
                1 => Joint::new(kind, pose(&mut rng)),
                _ => Joint::dh(kind, theta, d, a, alpha),
            }
            .with_link(link(&mut rng));
            if tree {
                joint = joint.with_parent(i.checked_sub(1).map(|_| rng.random_range(0..i)));
            }
            if everything {
                joint = joint
                    .with_coulomb([rng.random_range(0.0..2.0), -rng.random_range(0.0..2.0)])
                    .with_armature(rng.random_range(0.0..0.5));
                joint.friction.viscous = rng.random_range(0.0..1.0);
                joint = joint.with_drive(Drive {
                    gear_ratio: rng.random_range(-50.0..50.0),
                    motor_inertia: rng.random_range(0.0..1e-4),
                    motor_viscous: rng.random_range(0.0..1e-3),
                    motor_coulomb: [rng.random_range(0.0..0.01), -rng.random_range(0.0..0.01)],
                });
            }
            joint
        })
        .collect();
    let mut robot: AnyRobot = if tree { Robot::tree(&joints) } else { Robot::chain(&joints) }.expect("a valid robot");
    if everything {
        let g = Vector3::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0), rng.random_range(-10.0..-5.0));
        robot = robot.with_gravity(g).and_then(|r| r.with_base(pose(&mut rng))).expect("gravity and base");
        let carrier = rng.random_range(0..dof);
        robot = robot.with_tool_on(carrier, pose(&mut rng)).expect("a tool");
        robot = robot.with_payload(link(&mut rng)).expect("a payload");
    }
    let kind = if tree { "tree" } else { "chain" };
    named(robot, &format!("random {kind} {seed}"))
}

/// Random states: q, q̇, q̈ and τ, each dof long.
pub fn states(robot: &LoadedRobot, count: usize, seed: u64) -> Vec<[Vec<f64>; 4]> {
    let mut rng = StdRng::seed_from_u64(seed);
    let joints = robot.robot.joints();
    (0..count)
        .map(|_| {
            let q = joints
                .iter()
                .map(|j| match j.kind {
                    JointType::Revolute => rng.random_range(-4.0..4.0),
                    JointType::Prismatic => rng.random_range(-0.5..0.5),
                })
                .collect();
            let mut vector = |range: f64| (0..joints.len()).map(|_| rng.random_range(-range..range)).collect();
            [q, vector(2.0), vector(5.0), vector(20.0)]
        })
        .collect()
}

/// What every function gives at one state, in the harness's order: τ, g,
/// M (row-major), the forward-dynamics status and q̈, T (row-major), J (row-major).
#[derive(Clone, Debug, Default)]
pub struct Outputs {
    pub tau: Vec<f64>,
    pub gravity: Vec<f64>,
    pub mass_matrix: Vec<f64>,
    pub status: f64,
    pub qdd: Vec<f64>,
    pub dtau_dq: Vec<f64>,
    pub dtau_dqd: Vec<f64>,
    pub fk: Vec<f64>,
    pub jacobian: Vec<f64>,
}

impl Outputs {
    pub fn named(&self) -> [(&'static str, &[f64]); 8] {
        [
            ("rnea", &self.tau),
            ("gravity", &self.gravity),
            ("mass_matrix", &self.mass_matrix),
            ("forward_dynamics", &self.qdd),
            ("rnea_derivatives dtau_dq", &self.dtau_dq),
            ("rnea_derivatives dtau_dqd", &self.dtau_dqd),
            ("fk", &self.fk),
            ("jacobian", &self.jacobian),
        ]
    }

    fn read(dof: usize, numbers: &mut impl Iterator<Item = f64>) -> Self {
        let mut take = |n: usize| (0..n).map(|_| numbers.next().expect("a number")).collect::<Vec<f64>>();
        let tau = take(dof);
        let gravity = take(dof);
        let mass_matrix = take(dof * dof);
        let status = take(1)[0];
        let qdd = take(dof);
        let dtau_dq = take(dof * dof);
        let dtau_dqd = take(dof * dof);
        let fk = take(16);
        let jacobian = take(6 * dof);
        Outputs { tau, gravity, mass_matrix, status, qdd, dtau_dq, dtau_dqd, fk, jacobian }
    }
}

/// The generic algorithms' answers.
pub fn generic(robot: &LoadedRobot, state: &[Vec<f64>; 4], friction: bool) -> Outputs {
    let r = &robot.robot;
    let n = r.dof();
    let mut ws: Box<Workspace<{ scara_io::CAPACITY }>> = Box::new(Workspace::new());
    let [q, qd, qdd, tau_in] = state;
    let friction = if friction { Friction::Included } else { Friction::Excluded };
    let s = State::new(q, qd);
    let mut tau = vec![0.0; n];
    rnea_into(r, &mut ws, &s, qdd, friction, &mut tau).unwrap();
    let mut gravity = vec![0.0; n];
    let zeros = vec![0.0; n];
    rnea_into(r, &mut ws, &State::new(q, &zeros), &zeros, friction, &mut gravity).unwrap();
    let mut mass_matrix = vec![0.0; n * n];
    crba_into(r, &mut ws, q, DMatrixViewMut::from_slice(&mut mass_matrix, n, n)).unwrap();
    let mut accel = vec![0.0; n];
    let status = match forward_dynamics_into(r, &mut ws, &s, tau_in, friction, &mut accel) {
        Ok(()) => 0.0,
        Err(_) => 1.0,
    };
    let (mut by_q, mut by_qd, mut m) = (vec![0.0; n * n], vec![0.0; n * n], vec![0.0; n * n]);
    rnea_derivatives_into(
        r,
        &mut ws,
        &s,
        qdd,
        friction,
        DMatrixViewMut::from_slice(&mut by_q, n, n),
        DMatrixViewMut::from_slice(&mut by_qd, n, n),
        DMatrixViewMut::from_slice(&mut m, n, n),
    )
    .unwrap();
    let row_major = |by_column: &[f64]| (0..n * n).map(|k| by_column[k / n + n * (k % n)]).collect();
    let (dtau_dq, dtau_dqd) = (row_major(&by_q), row_major(&by_qd));
    let pose = frame_pose_into(r, &mut ws, q, Frame::Tool).unwrap();
    let fk = (0..16).map(|k| pose[(k / 4, k % 4)]).collect();
    let mut by_column = vec![0.0; 6 * n];
    jacobian_into(r, &mut ws, q, Frame::Tool, DMatrixViewMut::from_slice(&mut by_column, 6, n)).unwrap();
    let jacobian = (0..6 * n).map(|k| by_column[k / n + 6 * (k % n)]).collect();
    // The mass matrix is symmetric: row-major is column-major.
    Outputs { tau, gravity, mass_matrix, status, qdd: accel, dtau_dq, dtau_dqd, fk, jacobian }
}

/// A fresh folder for one build.
pub fn scratch(label: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("scara-codegen-{}-{label}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

fn write_generated(dir: &Path, robot: &LoadedRobot, options: &Options) {
    for file in generate(robot, options).expect("code") {
        std::fs::write(dir.join(&file.name), &file.text).expect("written");
    }
}

fn run(command: &mut Command, what: &str) {
    let output = command.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(
        output.status.success(),
        "{what} failed:\n{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
}

/// The C harness: reads the states, prints every function's outputs.
fn c_harness(name: &str, scalar: Scalar) -> String {
    let (real, format) = match scalar {
        Scalar::F64 => ("double", "%.17g"),
        Scalar::F32 => ("float", "%.9g"),
    };
    let n = format!("{}_DOF", name.to_ascii_uppercase());
    format!(
        r#"#include <stdio.h>
#include "{name}.h"
#define N {n}
typedef {real} real;
static int read(real *v, int count) {{
    for (int i = 0; i < count; i++) {{
        double x;
        if (scanf("%lf", &x) != 1) return 0;
        v[i] = (real)x;
    }}
    return 1;
}}
static void show(const real *v, int count) {{
    for (int i = 0; i < count; i++) printf("{format} ", (double)v[i]);
}}
int main(void) {{
    int count;
    if (scanf("%d", &count) != 1) return 2;
    for (int k = 0; k < count; k++) {{
        real q[N], qd[N], qdd[N], tau[N], out[N], g[N], M[N * N], a[N], T[16], J[6 * N], Dq[N * N], Dqd[N * N];
        if (!read(q, N) || !read(qd, N) || !read(qdd, N) || !read(tau, N)) return 2;
        {name}_rnea(q, qd, qdd, out);
        {name}_gravity(q, g);
        {name}_mass_matrix(q, M);
        for (int i = 0; i < N; i++) a[i] = 0;
        int status = {name}_forward_dynamics(q, qd, tau, a);
        {name}_rnea_derivatives(q, qd, qdd, Dq, Dqd);
        {name}_fk(q, T);
        {name}_jacobian(q, J);
        show(out, N); show(g, N); show(M, N * N); printf("%d ", status); show(a, N); show(Dq, N * N); show(Dqd, N * N); show(T, 16); show(J, 6 * N);
        printf("\n");
    }}
    return 0;
}}
"#
    )
}

fn rust_harness(name: &str, scalar: Scalar) -> String {
    let real = match scalar {
        Scalar::F64 => "f64",
        Scalar::F32 => "f32",
    };
    format!(
        r#"#[path = "{name}.rs"]
mod robot;
use robot::DOF;
use std::io::Read;
type Real = {real};
fn show(out: &mut String, v: &[Real]) {{
    for x in v {{
        out.push_str(&format!("{{:e}} ", x));
    }}
}}
fn main() {{
    let mut text = String::new();
    std::io::stdin().read_to_string(&mut text).unwrap();
    let mut numbers = text.split_whitespace();
    let count: usize = numbers.next().unwrap().parse().unwrap();
    let mut out = String::new();
    for _ in 0..count {{
        let mut next = || -> [Real; DOF] {{ core::array::from_fn(|_| numbers.next().unwrap().parse::<f64>().unwrap() as Real) }};
        let (q, qd, qdd, tau) = (next(), next(), next(), next());
        let mut t = [0.0; DOF];
        robot::rnea(&q, &qd, &qdd, &mut t);
        let mut g = [0.0; DOF];
        robot::gravity(&q, &mut g);
        let mut m = [0.0; DOF * DOF];
        robot::mass_matrix(&q, &mut m);
        let mut a = [0.0; DOF];
        let status = robot::forward_dynamics(&q, &qd, &tau, &mut a).map_or(1, |()| 0);
        let (mut dq, mut dqd) = ([0.0; DOF * DOF], [0.0; DOF * DOF]);
        robot::rnea_derivatives(&q, &qd, &qdd, &mut dq, &mut dqd);
        let mut pose = [0.0; 16];
        robot::fk(&q, &mut pose);
        let mut j = [0.0; 6 * DOF];
        robot::jacobian(&q, &mut j);
        show(&mut out, &t);
        show(&mut out, &g);
        show(&mut out, &m);
        out.push_str(&format!("{{status}} "));
        show(&mut out, &a);
        show(&mut out, &dq);
        show(&mut out, &dqd);
        show(&mut out, &pose);
        show(&mut out, &j);
        out.push('\n');
    }}
    print!("{{out}}");
}}
"#
    )
}

/// Generates every function for `robot` into `dir` and compiles it with a
/// harness (C with the system's `cc`, as strictly as the generated code
/// promises; Rust with `rustc`, and alone as a `no_std` library): the program.
pub fn compiled(dir: &Path, robot: &LoadedRobot, language: Language, scalar: Scalar, friction: bool) -> PathBuf {
    let name = "robot";
    let options = Options { scalar, friction, ..Options::new(language, name) };
    write_generated(dir, robot, &options);
    let program = dir.join("harness");
    match language {
        Language::C => {
            // The generated file alone, under what firmware builds warn of too: no
            // double in f32 code (a soft-float call on a single-precision FPU), no
            // implicit conversion, no shadowing, every function declared.
            run(
                Command::new("cc")
                    .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O1"])
                    .args(["-Wdouble-promotion", "-Wconversion", "-Wshadow", "-Wfloat-equal", "-Wundef"])
                    .args(["-Wmissing-prototypes", "-Wstrict-prototypes", "-Wcast-qual", "-c", "-o"])
                    .arg(dir.join("robot.o"))
                    .arg(dir.join("robot.c")),
                "cc",
            );
            std::fs::write(dir.join("main.c"), c_harness(name, scalar)).unwrap();
            run(
                Command::new("cc")
                    .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-o"])
                    .arg(&program)
                    .arg(dir.join("main.c"))
                    .arg(dir.join("robot.o"))
                    .arg("-lm"),
                "cc",
            );
        }
        Language::Rust => {
            // As a firmware's build.rs output is used: included into a module of a no_std crate.
            std::fs::write(dir.join("lib.rs"), "#![no_std]\npub mod robot {\n    include!(\"robot.rs\");\n}\n")
                .unwrap();
            run(
                Command::new("rustc")
                    .args(["--edition=2021", "--crate-type=lib", "-D", "warnings", "--emit=metadata", "-o"])
                    .arg(dir.join("librobot.rmeta"))
                    .arg(dir.join("lib.rs")),
                "rustc, no_std",
            );
            std::fs::write(dir.join("main.rs"), rust_harness(name, scalar)).unwrap();
            run(
                Command::new("rustc")
                    .args(["--edition=2021", "-C", "opt-level=1", "-D", "warnings", "-o"])
                    .arg(&program)
                    .arg(dir.join("main.rs")),
                "rustc",
            );
        }
    }
    program
}

/// [`compiled`], run on `states`.
pub fn compiled_outputs(
    label: &str,
    robot: &LoadedRobot,
    language: Language,
    scalar: Scalar,
    friction: bool,
    states: &[[Vec<f64>; 4]],
) -> Vec<Outputs> {
    let dir = scratch(label);
    let program = compiled(&dir, robot, language, scalar, friction);
    let mut input = format!("{}\n", states.len());
    for state in states {
        for v in state {
            for x in v {
                input.push_str(&format!("{x:e} "));
            }
        }
        input.push('\n');
    }
    let mut child = Command::new(&program)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{}: {e}", program.display()));
    // Written from another thread, so that neither pipe fills while the other waits.
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || std::io::Write::write_all(&mut stdin, input.as_bytes()));
    let output = child.wait_with_output().expect("the harness ran");
    writer.join().expect("the writer").expect("states written");
    assert!(output.status.success(), "the harness failed");
    let text = String::from_utf8(output.stdout).expect("text");
    let dof = robot.robot.dof();
    let mut numbers = text.split_whitespace().map(|t| t.parse::<f64>().unwrap_or_else(|e| panic!("{t}: {e}")));
    let outputs = (0..states.len()).map(|_| Outputs::read(dof, &mut numbers)).collect();
    assert!(numbers.next().is_none(), "more numbers than states");
    let _ = std::fs::remove_dir_all(&dir);
    outputs
}

/// max |got − want| over the array, relative to its largest |want| (1 at least
/// for the unitless entries of poses, and for arrays that are all zero).
pub fn relative_error(got: &[f64], want: &[f64]) -> f64 {
    assert_eq!(got.len(), want.len());
    let scale = want.iter().fold(0.0f64, |m, w| m.max(w.abs())).max(1e-3);
    got.iter().zip(want).map(|(g, w)| (g - w).abs()).fold(0.0, f64::max) / scale
}

/// Runs `f` on a thread with room for robots of the loader's capacity,
/// which unoptimised test builds keep on the stack.
pub fn with_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new().stack_size(256 << 20).spawn(f).expect("a thread").join().expect("the test passed");
}

/// A URDF chain whose joint origins turn by 1.5708 rad about x (not π/2,
/// so that no entry of the rotations folds), by 0.4 rad about y and by a
/// general rotation, with full inertia tensors off the centres of mass and
/// a prismatic joint: what a robot's own URDF gives.
pub fn twisted_urdf() -> LoadedRobot {
    twisted_urdf_with("1.5708")
}

/// [`twisted_urdf`] with `quarter` written for its turns of ±1.5708 rad.
pub fn twisted_urdf_with(quarter: &str) -> LoadedRobot {
    let (plus, minus) = (format!("{quarter} 0 0"), format!("-{quarter} 0 0"));
    let origins = ["0 0 0", &plus, &minus, "0 0.4 0", &plus, "0.3 -0.5 1.1"];
    let offsets = ["0 0 0.3", "0 0 0", "0 -0.29 0", "0.05 0 0.1", "0.08 -0.34 0", "0 0.02 0.1"];
    let mut text = String::from("<robot name=\"twisted\">\n<link name=\"l0\"/>\n");
    for (i, (rpy, xyz)) in origins.iter().zip(offsets).enumerate() {
        let k = i as f64;
        let kind = if i == 3 { "prismatic" } else { "revolute" };
        text += &format!(
            "<link name=\"l{}\"><inertial><origin xyz=\"{} {} {}\" rpy=\"0 0 0\"/><mass value=\"{}\"/>\
             <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/></inertial></link>\n\
             <joint name=\"j{i}\" type=\"{kind}\"><parent link=\"l{i}\"/><child link=\"l{}\"/>\
             <origin rpy=\"{rpy}\" xyz=\"{xyz}\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"5\"/></joint>\n",
            i + 1,
            0.01 * (k + 1.0),
            -0.03 + 0.02 * k,
            0.05 - 0.01 * k,
            2.5 - 0.3 * k,
            0.012 + 0.001 * k,
            -2e-4 * (k + 1.0),
            3e-4,
            0.011 - 0.001 * k,
            -1.5e-3,
            0.008 + 0.0005 * k,
            i + 1,
        );
    }
    text += "</robot>\n";
    scara_io::load_str(&text, SourceFormat::Urdf, None).unwrap_or_else(|e| panic!("{e}"))
}

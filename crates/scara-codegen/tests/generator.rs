//! What the generator promises beside the numbers: the same bytes for the
//! same robot, what a robot's structure makes known folded away, every
//! sin and cos made once, and clear errors for what it refuses.

mod common;

use common::invariants::all_options;
use common::{compiled, example, named, puma560, random_robot, scratch, twisted_urdf, twisted_urdf_with, with_stack};
use scara_codegen::{
    check_name, default_name, generate, near_quarter_turns, operation_counts, Error, Function, Language, Options,
    Scalar, MAX_DOF,
};
use scara_core::nalgebra::Vector3;
use scara_core::{Joint, JointType, Link};
use scara_io::{AnyRobot, LoadedRobot, SourceFormat};

#[test]
fn the_same_robot_gives_the_same_bytes() {
    with_stack(|| {
        for robot in [example("gripper.urdf"), random_robot(3, 6, true, true)] {
            for options in all_options() {
                // Two generations, two loads of the file where there is one:
                // nothing in the text may depend on a hash map's order or an address.
                let first = generate(&robot, &options).expect("code");
                let again = generate(&robot.clone(), &options).expect("code");
                assert_eq!(first, again, "{options:?}");
            }
        }
        let loaded = || example("arm_mdh.toml");
        let options = Options::new(Language::C, "arm");
        assert_eq!(generate(&loaded(), &options), generate(&loaded(), &options));
    });
}

/// The seed SCARA's axes are vertical: gravity does no work on its
/// revolute joints and a constant one on its quill, so the folded gravity
/// function computes nothing and reads no angle.
#[test]
fn what_the_structure_makes_known_is_folded() {
    let seed = example("scara.toml");
    let counts = operation_counts(&seed, &[Function::Gravity], true).expect("counts");
    assert_eq!(counts[0].generated.total(), 0, "{counts:?}");
    // Unfolded, the same recursion multiplies out every zero.
    assert!(counts[0].unfolded.multiplications > 50, "{counts:?}");
    let c = &generate(&seed, &Options { functions: vec![Function::Gravity], ..Options::new(Language::C, "s") })
        .expect("code")[1]
        .text;
    assert!(c.contains("(void)q;") && !c.contains("sin(") && !c.contains("cos("), "{c}");
    // A frictionless robot has no friction term; the same with friction has one per joint.
    let frictionless = operation_counts(&puma560(), &[Function::Rnea], true).expect("counts")[0].generated;
    assert_eq!(frictionless.selections, 0);
    let arm = example("arm_mdh.toml");
    let with = operation_counts(&arm, &[Function::Rnea], true).expect("counts")[0].generated;
    let without = operation_counts(&arm, &[Function::Rnea], false).expect("counts")[0].generated;
    assert_eq!(with.selections, arm.robot.dof());
    assert!(without.selections == 0 && without.multiplications < with.multiplications, "{with:?} {without:?}");
}

#[test]
fn each_sin_and_cos_is_made_once() {
    with_stack(|| {
        for robot in [example("scara.toml"), puma560(), example("gripper.urdf"), random_robot(5, 7, true, true)] {
            let revolute = robot.robot.joints().iter().filter(|j| j.kind == JointType::Revolute).count();
            for counts in operation_counts(&robot, &Function::ALL, true).expect("counts") {
                let (function, generated, unfolded) = (counts.function, counts.generated, counts.unfolded);
                assert!(generated.sines <= revolute && generated.cosines <= revolute, "{function:?}: {generated:?}");
                assert!(generated.total() < unfolded.total(), "{} {function:?}: {counts:?}", robot.name);
            }
            let text = &generate(&robot, &Options::new(Language::C, "r")).expect("code")[1].text;
            // One call for all the joints' sines and cosines in each function, each angle in it once.
            let calls: Vec<Vec<&str>> = text
                .split("\n}\n")
                .map(|function| function.lines().filter(|l| l.contains("double angle[")).collect())
                .collect();
            assert!(calls.iter().all(|c| c.len() <= 1) && calls.iter().any(|c| c.len() == 1), "{text}");
            for i in 0..robot.robot.dof() {
                assert!(calls.iter().flatten().all(|c| c.matches(&format!("q[{i}]")).count() <= 1), "{text}");
            }
        }
    });
}

/// The derivatives are the library's O(n²) passes unrolled: a few RNEAs'
/// operations per joint and a few dozen per pair of joints, not an RNEA's
/// tangent per joint variable, which grows as fast but twice as steeply.
#[test]
fn the_derivatives_cost_a_few_rneas() {
    with_stack(|| {
        for (robot, bound) in
            [(random_robot(7, 7, false, false), 5.0), (random_robot(41, 12, false, false), 6.5), (puma560(), 6.0)]
        {
            let counts = operation_counts(&robot, &[Function::Rnea, Function::RneaDerivatives], true).expect("counts");
            let ratio = counts[1].generated.total() as f64 / counts[0].generated.total() as f64;
            eprintln!("{} ({} joints): derivatives {:?}, {ratio:.2} RNEAs", robot.name, robot.robot.dof(), counts[1]);
            assert!(ratio <= bound, "{}: {counts:?}, {ratio:.2} RNEAs", robot.name);
        }
    });
}

#[test]
fn comments_name_each_link_and_quantity() {
    let files = generate(&example("arm_mdh.toml"), &Options::new(Language::C, "arm")).expect("code");
    let (header, c) = (&files[0].text, &files[1].text);
    assert!(header.contains("#define ARM_DOF 4") && header.contains("1  \"shoulder_pitch\" revolute"), "{header}");
    assert!(header.contains("q in rad, qd in rad/s, qdd in rad/s^2, tau in N*m"), "{header}");
    assert!(c.contains("/* link 1 \"shoulder_pitch\": angular velocity omega"), "{c}");
    assert!(c.contains("/* link 3 \"wrist_roll\": joint torque tau */"), "{c}");
    // No heap and no globals: the one static thing is a function.
    let statics: Vec<&str> = c.lines().filter(|l| l.contains("static ")).collect();
    assert_eq!(
        statics,
        ["static void arm_sin_cos(int n, const double *ARM_RESTRICT x, double *ARM_RESTRICT sine, double *ARM_RESTRICT cosine)"],
        "{c}"
    );
    assert!(!c.contains("malloc") && c.contains("#include <math.h>"), "{c}");
    let rust = &generate(&example("arm_mdh.toml"), &Options::new(Language::Rust, "arm")).expect("code")[0].text;
    assert!(rust.contains("pub const DOF: usize = 4;") && rust.contains("// link 1 \"shoulder_pitch\""), "{rust}");
    assert!(!rust.contains("std::") && !rust.contains("extern crate"), "{rust}");
}

#[test]
fn unknown_functions_and_names_are_refused() {
    let known = "rnea, gravity, mass_matrix, forward_dynamics, rnea_derivatives, fk, jacobian";
    let e = Function::parse_list("rnea, aba").unwrap_err();
    assert_eq!(e, Error::UnknownFunction { name: "aba".into(), known: known.into() });
    assert!(e.to_string().contains(known), "{e}");
    assert_eq!(Function::parse_list("  "), Err(Error::NoFunctions));
    for slip in [" , ", "rnea,,fk", "rnea,", ",rnea"] {
        assert_eq!(Function::parse_list(slip), Err(Error::EmptyEntry), "{slip:?}");
    }
    assert_eq!(
        Function::parse_list("jacobian,rnea,rnea"),
        Ok(vec![Function::Rnea, Function::Jacobian]),
        "each once, in the files' order"
    );
    let seed = example("scara.toml");
    let none = Options { functions: Vec::new(), ..Options::new(Language::C, "s") };
    assert_eq!(generate(&seed, &none), Err(Error::NoFunctions));
    for (name, language, why) in [
        ("", Language::C, "empty"),
        ("9axis", Language::C, "digit"),
        ("two words", Language::C, "C identifier"),
        ("é", Language::C, "C identifier"),
        ("a-b", Language::Rust, "C identifier"),
        ("fn", Language::Rust, "keyword"),
        ("self", Language::Rust, "keyword"),
        ("gen", Language::Rust, "keyword"),
        ("_", Language::Rust, "Rust identifier"),
        ("con", Language::C, "Windows"),
        ("NUL", Language::Rust, "Windows"),
        ("Com7", Language::C, "Windows"),
        ("lpt1", Language::C, "Windows"),
        ("x\u{7}", Language::C, "C identifier"),
    ] {
        let e = check_name(name, language).unwrap_err();
        assert!(matches!(&e, Error::InvalidName { .. }) && e.to_string().contains(why), "{name:?}: {e}");
        assert!(generate(&seed, &Options::new(language, name)).is_err());
        assert!(!e.to_string().contains('\u{7}'), "control characters are escaped: {e}");
    }
    assert!(check_name(&"a".repeat(41), Language::C).is_err());
    // A C keyword only prefixes C names (fn_rnea), but cannot name a Rust module.
    assert!(check_name("fn", Language::C).is_ok() && check_name("_arm2", Language::Rust).is_ok());
    // `_` is a C identifier; a device name needs the whole name.
    assert!(check_name("_", Language::C).is_ok() && check_name("console", Language::C).is_ok());
    assert!(check_name("com0", Language::C).is_ok() && check_name("lpt10", Language::C).is_ok());
}

#[test]
fn default_names_are_identifiers() {
    for (robot, name) in [
        ("scara-3axis", "scara_3axis"),
        ("Puma 560", "puma_560"),
        ("--arm--", "arm"),
        ("6dof", "robot_6dof"),
        ("", "robot"),
        ("ロボット", "robot"),
        ("type", "robot_type"),
        ("gen", "robot_gen"),
        ("CON", "robot_con"),
    ] {
        assert_eq!(default_name(robot), name);
        check_name(&default_name(robot), Language::Rust).expect("an identifier");
    }
    assert!(default_name(&"x".repeat(100)).len() <= 40);
}

/// Trees are generated as chains are (the recursions follow each joint's
/// parent); a robot past the generator's size is refused, not unrolled.
#[test]
fn trees_are_taken_and_too_many_joints_refused() {
    with_stack(|| {
        let tree = random_robot(13, 6, true, false);
        assert!(tree.robot.joints().iter().enumerate().any(|(i, j)| j.parent != i.checked_sub(1)), "a tree");
        let header = &generate(&tree, &Options::new(Language::C, "tree")).expect("code")[0].text;
        assert!(header.contains("a tree of 6 joints"), "{header}");
        let joints = vec![Joint::dh(JointType::Revolute, 0.0, 0.0, 0.1, 0.0).with_link(Link::default()); MAX_DOF + 1];
        let big: AnyRobot = scara_core::Robot::chain(&joints).expect("a long chain");
        let names = (0..=MAX_DOF).map(|i| format!("j{i}")).collect();
        let big = LoadedRobot::new(big, "snake".into(), names, SourceFormat::Toml);
        let e = generate(&big, &Options::new(Language::C, "snake")).unwrap_err();
        assert_eq!(e, Error::TooManyJoints { dof: MAX_DOF + 1 });
        assert!(e.to_string().contains("65 joints") && e.to_string().contains("at most 64"), "{e}");
        assert_eq!(operation_counts(&big, &[Function::Rnea], true), Err(Error::TooManyJoints { dof: MAX_DOF + 1 }));
    });
}

/// A URDF's 1.5708 for π/2 is 3.7·10⁻⁶ rad off: the joints it places are
/// named with that angle, and what exact turns would cost is what the same
/// file takes with π/2 written in full, which is named nowhere.
#[test]
#[allow(clippy::approx_constant)] // 1.5708: the rounded π/2 under test
fn rounded_quarter_turns_are_named_with_what_exact_ones_cost() {
    with_stack(|| {
        let near = near_quarter_turns(&twisted_urdf(), &Function::ALL, true).expect("rounded quarter turns");
        let names: Vec<&str> = near.joints.iter().map(|(name, _)| name.as_str()).collect();
        assert_eq!(names, ["j1", "j2", "j4"], "the joints turned by ±1.5708 about x");
        let off = 1.5708 - std::f64::consts::FRAC_PI_2;
        for (name, angle) in &near.joints {
            assert!((angle - off).abs() <= 1e-6 * off, "{name}: {angle} rad off, not {off}");
        }
        let full = twisted_urdf_with(&std::f64::consts::FRAC_PI_2.to_string());
        assert_eq!(near_quarter_turns(&full, &Function::ALL, true), None);
        let as_written = operation_counts(&full, &Function::ALL, true).expect("counts");
        for (&(function, given, exact), written) in near.operations.iter().zip(&as_written) {
            assert_eq!((function, exact), (written.function, written.generated.total()));
            assert!(exact <= given, "{function:?}: {exact} exact against {given}");
        }
        let message = near.message();
        let (_, given, exact) = near.operations[2];
        assert_eq!(near.operations[2].0, Function::MassMatrix);
        assert!(exact < given, "the mass matrix folds the exact turns: {exact} against {given}");
        for said in ["\"j1\", \"j2\", \"j4\"", "3.7e-6 rad", &format!("mass_matrix {exact} instead of {given}")] {
            assert!(message.contains(said), "{said} in: {message}");
        }
        // Exact turns and turns far from any quarter are named nowhere.
        for robot in [example("scara.toml"), puma560(), example("arm_mdh.toml")] {
            assert_eq!(near_quarter_turns(&robot, &[Function::Rnea], true), None, "{}", robot.name);
        }
    });
}

/// One revolute link of `mass` at `offset` along x.
fn heavy(mass: f64, offset: f64) -> LoadedRobot {
    let joints = [Joint::dh(JointType::Revolute, 0.0, 0.0, 1.0, 0.5)
        .with_link(Link::point_mass(mass, Vector3::new(offset, 0.0, 0.0)))];
    named(scara_core::Robot::chain(&joints).expect("a valid robot"), "heavy")
}

/// Numbers whose products overflow: f64 code still compiles (the
/// infinities written as the language names them, as the library computes
/// them), f32 code of numbers f32 cannot hold is refused.
#[test]
fn numbers_past_the_scalar() {
    with_stack(|| {
        // Products of 10²⁰⁰ overflow to infinities, and infinities meet as NaN.
        let text = "name = \"huge\"\n[[joints]]\na = 1.0\nalpha = 0.5\nmass = 1e200\ncom = [1e200, 1e200, 1e200]\n\
                    [[joints]]\na = 1e200\nmass = 1e200\ncom = [1e200, 0, 1e200]\n";
        let huge = scara_io::load_str(text, SourceFormat::Toml, None).expect("a robot");
        for language in [Language::C, Language::Rust] {
            let files = generate(&huge, &Options::new(language, "robot")).expect("code");
            let text: String = files.iter().map(|f| f.text.as_str()).collect();
            assert!(text.contains("HUGE_VAL") || text.contains("f64::INFINITY"), "{text}");
            assert!(text.contains("((double)NAN)") || text.contains("f64::NAN"), "{text}");
            assert!(!text.contains("inf ") && !text.contains("inf;"), "{text}");
            let dir = scratch(&format!("huge-{language:?}"));
            assert!(compiled(&dir, &huge, language, Scalar::F64, true).exists());
            let _ = std::fs::remove_dir_all(&dir);
        }
        let beyond = heavy(1e30, 1e10);
        for language in [Language::C, Language::Rust] {
            let f32 = Options { scalar: Scalar::F32, ..Options::new(language, "robot") };
            let e = generate(&beyond, &f32).unwrap_err();
            assert!(matches!(e, Error::BeyondF32 { function: Function::Rnea, value } if value > 3.4e38), "{e}");
            assert!(e.to_string().contains("exceed f32: rnea needs the constant"), "{e}");
            assert!(generate(&beyond, &Options::new(language, "robot")).is_ok(), "f64 holds them");
        }
    });
}

/// Every robot file the loaders' fuzz targets start from or found a fault
/// with (`fuzz/seeds`, `fuzz/regressions`: hostile names, huge and tiny
/// numbers, deep trees, odd frames) and every example that loads keeps
/// `common/invariants.rs`, which the fuzz target `codegen_robot` checks on
/// what libFuzzer makes of them.
#[test]
fn hostile_robot_files_generate_or_are_refused_clearly() {
    with_stack(|| {
        let repo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let mut files: Vec<_> = ["toml_robot", "urdf_robot", "mjcf_robot"]
            .iter()
            .flat_map(|target| [repo.join("fuzz/seeds").join(target), repo.join("fuzz/regressions").join(target)])
            .chain([repo.join("examples")])
            .filter_map(|dir| std::fs::read_dir(dir).ok())
            .flatten()
            .map(|entry| entry.expect("a directory entry").path())
            .collect();
        files.sort();
        let mut generated = 0;
        for path in &files {
            // The format by the file's extension (and an XML file's root), as scara-cli reads it.
            let Ok(robot) = scara_io::load(path) else { continue };
            if robot.robot.dof() > common::invariants::MOST_JOINTS {
                continue;
            }
            common::invariants::generated(&robot).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            generated += 1;
        }
        assert!(generated >= 20, "only {generated} of {} files loaded", files.len());
    });
}

/// M(q) of the Puma 560 depends on neither the first angle (about gravity,
/// as every joint's axis turns with it) nor the last (its flange is
/// symmetric about that axis, its centre of mass on it): the composite
/// inertias turned in each joint's plane leave both out.
#[test]
fn the_mass_matrix_reads_only_the_angles_it_depends_on() {
    let counts = operation_counts(&puma560(), &[Function::MassMatrix], true).expect("counts")[0].generated;
    assert_eq!((counts.sines, counts.cosines), (4, 4), "{counts:?}");
}

/// Each output is written where its value is named, but never before the
/// last read of an input (a caller may pass one array as both), and forward
/// dynamics' only after its check.
#[test]
fn outputs_are_written_early_but_after_every_input_is_read() {
    with_stack(|| {
        // The seed SCARA's pose reads q in T[11], its forward dynamics τ in
        // q̈; the MDH arm's derivatives read q̇ in ∂τ/∂q̇.
        let robots = [("twisted", twisted_urdf()), ("mdh", example("arm_mdh.toml")), ("seed", example("scara.toml"))];
        for language in [Language::C, Language::Rust] {
            let mut early = 0;
            for (label, robot) in &robots {
                let files = generate(robot, &Options::new(language, "robot")).expect("code");
                let text = &files.last().expect("a source file").text;
                for function in Function::ALL {
                    let (inputs, outputs) = arrays(function);
                    let body = function_body(text, function.name());
                    let lines: Vec<&str> = body.lines().collect();
                    let is_output = |l: &str| outputs.iter().any(|o| l.trim_start().starts_with(&format!("{o}[")));
                    let reads = |l: &str| {
                        let right = l.split_once('=').map_or(l, |(_, r)| r);
                        inputs.iter().any(|i| {
                            let indexed = format!("{i}[");
                            right
                                .match_indices(&indexed)
                                .any(|(at, _)| !right[..at].ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_'))
                        })
                    };
                    let first_output = lines.iter().position(|l| is_output(l)).expect("an output");
                    let last_value = lines.iter().rposition(|l| l.contains(" t") && l.contains(" = ") && !is_output(l));
                    if last_value.is_some_and(|v| first_output < v) {
                        early += 1;
                    }
                    assert!(
                        !lines[first_output..].iter().any(|l| reads(l)),
                        "{label} {language:?} {}: an input read after an output is written",
                        function.name()
                    );
                    if function == Function::ForwardDynamics {
                        let check = lines.iter().position(|l| l.contains("not positive definite")).expect("the check");
                        assert!(first_output > check, "{language:?}: q̈ written before the check");
                    }
                }
            }
            assert!(early > 0, "{language:?}: no output written before the end");
        }
    });
}

/// The text of function `name` in a generated file, from its signature to its closing brace.
fn function_body<'a>(text: &'a str, name: &str) -> &'a str {
    let start =
        text.find(&format!("robot_{name}(")).or_else(|| text.find(&format!("fn {name}("))).expect("the function");
    let end = text[start..].find("\n}").expect("its end");
    &text[start..start + end]
}

/// The arrays `function` reads and writes, by their names in the generated code.
fn arrays(function: Function) -> (&'static [&'static str], &'static [&'static str]) {
    match function {
        Function::Rnea => (&["q", "qd", "qdd"], &["tau"]),
        Function::Gravity => (&["q"], &["g"]),
        Function::MassMatrix => (&["q"], &["M"]),
        Function::ForwardDynamics => (&["q", "qd", "tau"], &["qdd"]),
        Function::RneaDerivatives => (&["q", "qd", "qdd"], &["dtau_dq", "dtau_dqd"]),
        Function::Fk => (&["q"], &["T"]),
        Function::Jacobian => (&["q"], &["J"]),
    }
}

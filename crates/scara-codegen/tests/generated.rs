//! Generated C and Rust, compiled and run, against the generic algorithms
//! at random states of several robots, for every function.

mod common;

use common::{
    compiled_outputs, example, generic, puma560, random_robot, relative_error, states, twisted_urdf, with_stack,
};
use scara_codegen::{Language, Scalar};
use scara_io::LoadedRobot;

/// The robots every function is checked on.
fn robots() -> Vec<(&'static str, LoadedRobot)> {
    vec![
        ("seed", example("scara.toml")),
        ("puma", puma560()),
        ("mdh", example("arm_mdh.toml")),
        ("urdf", example("gripper.urdf")),
        ("twisted", twisted_urdf()),
        ("chain", random_robot(7, 7, false, false)),
        ("everything", random_robot(11, 6, false, true)),
        ("tree", random_robot(23, 8, true, true)),
    ]
}

const STATES: usize = 1000;

/// Each function of the generated code equals the generic algorithm's to
/// `tolerance` relative, at every state; the worst error of each is returned.
fn check(
    label: &str,
    robot: &LoadedRobot,
    language: Language,
    scalar: Scalar,
    tolerance: f64,
) -> Vec<(&'static str, f64)> {
    let states = states(robot, STATES, 5);
    let got = compiled_outputs(label, robot, language, scalar, true, &states);
    let mut worst: Vec<(&'static str, f64)> = Vec::new();
    for (k, (state, got)) in states.iter().zip(&got).enumerate() {
        let want = generic(robot, state, true);
        assert_eq!(got.status, want.status, "{label} {language:?}: forward dynamics' status at state {k}");
        for (at, ((function, got), (_, want))) in got.named().into_iter().zip(want.named()).enumerate() {
            let error = relative_error(got, want);
            if worst.len() <= at {
                worst.push((function, 0.0));
            }
            worst[at].1 = worst[at].1.max(error);
            assert!(
                error <= tolerance,
                "{label} {language:?} {scalar:?} {function} at state {k} {state:?}: {got:?} against {want:?}, {error:e} apart"
            );
        }
    }
    worst
}

/// The worst of all functions.
fn overall(worst: &[(&str, f64)]) -> f64 {
    worst.iter().map(|w| w.1).fold(0.0, f64::max)
}

#[test]
fn c_equals_the_generic_algorithms() {
    with_stack(|| {
        for (label, robot) in robots() {
            let worst = check(&format!("c-{label}"), &robot, Language::C, Scalar::F64, 1e-12);
            eprintln!("{label}: worst {:e}", overall(&worst));
        }
    });
}

#[test]
fn rust_equals_the_generic_algorithms() {
    with_stack(|| {
        for (label, robot) in robots() {
            check(&format!("rust-{label}"), &robot, Language::Rust, Scalar::F64, 1e-12);
        }
    });
}

/// f32 code against the generic f64 algorithms: the bound docs/codegen.md states.
#[test]
fn f32_within_its_documented_bound() {
    with_stack(|| {
        for (label, robot) in [("seed", example("scara.toml")), ("puma", puma560()), ("mdh", example("arm_mdh.toml"))] {
            for language in [Language::C, Language::Rust] {
                let worst = check(&format!("f32-{label}-{language:?}"), &robot, language, Scalar::F32, 5e-5);
                eprintln!("{label} {language:?} f32, worst relative errors: {worst:?}");
            }
        }
    });
}

/// Without friction, τ is the generic algorithm's with `Friction::Excluded`.
#[test]
fn without_friction() {
    with_stack(|| {
        let robot = example("arm_mdh.toml");
        let states = states(&robot, 200, 9);
        let got = compiled_outputs("no-friction", &robot, Language::C, Scalar::F64, false, &states);
        let mut differs = false;
        for (state, got) in states.iter().zip(&got) {
            let want = generic(&robot, state, false);
            assert!(relative_error(&got.tau, &want.tau) <= 1e-12);
            differs |= relative_error(&got.tau, &generic(&robot, state, true).tau) > 1e-6;
        }
        assert!(differs, "the robot's friction never showed: the test tells nothing");
    });
}

/// A link with neither mass nor inertia leaves the mass matrix singular at
/// every q: forward dynamics fails at every state, as the library's does,
/// and the rest is still the library's.
#[test]
fn a_singular_mass_matrix_fails_forward_dynamics() {
    with_stack(|| {
        use scara_core::nalgebra::Vector3;
        use scara_core::{Joint, JointType, Link};
        let joints = [
            Joint::dh(JointType::Revolute, 0.0, 0.3, 0.5, 1.2)
                .with_link(Link::point_mass(2.0, Vector3::new(0.1, 0.2, 0.0))),
            Joint::dh(JointType::Revolute, 0.0, 0.0, 0.4, 0.0),
        ];
        let robot = common::named(scara_core::Robot::chain(&joints).expect("a valid robot"), "singular");
        let states = states(&robot, 50, 3);
        for language in [Language::C, Language::Rust] {
            let got = compiled_outputs(&format!("singular-{language:?}"), &robot, language, Scalar::F64, true, &states);
            for (state, got) in states.iter().zip(&got) {
                let want = generic(&robot, state, true);
                assert_eq!((got.status, want.status), (1.0, 1.0), "{language:?}");
                assert_eq!(got.qdd, [0.0, 0.0], "qdd untouched");
                assert!(
                    relative_error(&got.tau, &want.tau) <= 1e-12
                        && relative_error(&got.mass_matrix, &want.mass_matrix) <= 1e-12
                );
            }
        }
    });
}

/// More random robots, of 1 to 8 joints, chains and trees, with and
/// without friction, drives, payload, tool and base: C, 100 states each.
#[test]
fn many_random_robots() {
    with_stack(|| {
        for seed in 100..112u64 {
            let dof = 1 + (seed as usize * 5) % 8;
            let robot = random_robot(seed, dof, seed % 3 == 0, seed % 2 == 0);
            let states = states(&robot, 100, seed);
            let got = compiled_outputs(&format!("many-{seed}"), &robot, Language::C, Scalar::F64, true, &states);
            for (k, (state, got)) in states.iter().zip(&got).enumerate() {
                let want = generic(&robot, state, true);
                assert_eq!(got.status, want.status, "seed {seed}, state {k}");
                for ((function, got), (_, want)) in got.named().into_iter().zip(want.named()) {
                    let error = relative_error(got, want);
                    assert!(error <= 1e-12, "seed {seed} ({dof} joints) {function} at state {k}: {error:e}");
                }
            }
        }
    });
}

/// The generated files' own sine and cosine, seen through the pose of a
/// single revolute joint (T = Rz(q)), over the range their documentation
/// gives, against the standard library's: within about an ulp. Beyond it,
/// C hands the angle to `<math.h>` (infinities and NaN too, which must
/// give NaN).
#[test]
fn the_generated_sine_and_cosine() {
    with_stack(|| {
        use scara_core::nalgebra::Vector3;
        use scara_core::{Joint, JointType, Link};
        let joints =
            [Joint::dh(JointType::Revolute, 0.0, 0.0, 0.0, 0.0).with_link(Link::point_mass(1.0, Vector3::x()))];
        let robot = common::named(scara_core::Robot::chain(&joints).expect("a valid robot"), "turntable");
        for language in [Language::Rust, Language::C] {
            for (scalar, range, tolerance) in [(Scalar::F64, 8e5, 3e-16), (Scalar::F32, 1e4, 1.5e-7)] {
                let mut angles: Vec<f64> = (-2000..=2000).map(|k| k as f64 * range / 2000.0).collect();
                // Quadrant boundaries and their neighbours, where the reduction changes quadrant.
                for k in -40..=40 {
                    let x = k as f64 * std::f64::consts::FRAC_PI_4;
                    angles.extend([x, x + 1e-9, x - 1e-9]);
                }
                angles.extend([0.0, -0.0, 1e-300, -1e-20]);
                if language == Language::C {
                    angles.extend([range * 1.5, -range * 40.0, 1e30, f64::INFINITY, f64::NEG_INFINITY, f64::NAN]);
                }
                let states: Vec<[Vec<f64>; 4]> =
                    angles.iter().map(|&q| [vec![q], vec![0.0], vec![0.0], vec![0.0]]).collect();
                let label = format!("trig-{language:?}-{scalar:?}");
                let got = compiled_outputs(&label, &robot, language, scalar, true, &states);
                let mut worst = 0.0f64;
                for (&q, got) in angles.iter().zip(&got) {
                    // In f32 the angle itself is rounded first.
                    let q = if scalar == Scalar::F32 { q as f32 as f64 } else { q };
                    if !q.is_finite() {
                        assert!(got.fk[0].is_nan() && got.fk[4].is_nan(), "{label} at q = {q}: {:?}", &got.fk[..5]);
                        continue;
                    }
                    let error = (got.fk[0] - q.cos()).abs().max((got.fk[4] - q.sin()).abs());
                    worst = worst.max(error);
                    assert!(
                        error <= tolerance,
                        "{label} at q = {q:e}: cos {:e}, sin {:e}, {error:e} off",
                        got.fk[0],
                        got.fk[4]
                    );
                }
                eprintln!("{label}: worst {worst:e}");
            }
        }
    });
}

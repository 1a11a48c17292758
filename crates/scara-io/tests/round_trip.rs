//! The robot file is a robot's one serialisation: whatever robot a file or
//! URDF describes, `to_toml` writes it so that it loads back as that very
//! robot, bit for bit: every number, name, frame, the tool and its link, the
//! payload, drives and motor envelopes, gravity, DH rows, the state and the motion.

// LoadError carries its excerpt and help, as the library does (see its lib.rs).

use std::fmt::Write as _;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use scara_io::{load_str, to_toml, LoadedRobot, SourceFormat};

/// Runs a test on a large stack: the loader's robots of 128 joints are
/// large values, and unoptimised builds keep several copies on the stack.
fn on_a_large_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new().stack_size(16 << 20).spawn(f).expect("a thread").join().expect("no panic");
}

fn number() -> impl Strategy<Value = f64> {
    -2.0..2.0f64
}

fn triple() -> impl Strategy<Value = [f64; 3]> {
    [number(), number(), number()]
}

/// Four numbers divided by their norm: a unit quaternion as a program
/// (Python's `scipy`, a rotation matrix converted) would hand it over, of
/// unit norm to rounding.
fn quaternion() -> impl Strategy<Value = [f64; 4]> {
    [number(), number(), number(), number()].prop_filter_map("a direction", |q| {
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        (n > 0.1).then(|| q.map(|x| x / n))
    })
}

fn list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", items.join(", "))
}

/// A pose as the keys of an inline table, its rotation by angles or by a quaternion.
fn pose() -> impl Strategy<Value = String> {
    pose_keys(", ")
}

/// A pose's keys, joined by `separator`.
fn pose_keys(separator: &'static str) -> impl Strategy<Value = String> {
    (
        triple(),
        prop_oneof![
            triple().prop_map(|r| format!("rpy = {}", list(&r))),
            quaternion().prop_map(|q| format!("quat = {}", list(&q)))
        ],
    )
        .prop_map(move |(xyz, rotation)| format!("xyz = {}{separator}{rotation}", list(&xyz)))
}

/// A link's mass, centre of mass and inertia, and the joint's friction,
/// drive, motor envelope and limits, each there or not.
fn dynamics() -> impl Strategy<Value = String> {
    let inertia = (0.1..1.0f64, 0.1..1.0f64, 0.1..1.0f64, -0.04..0.04f64, -0.04..0.04f64, -0.04..0.04f64)
        .prop_map(|(a, b, c, xy, xz, yz)| format!("inertia = {}\n", list(&[a + b, b + c, a + c, xy, xz, yz])));
    let optional = |s: BoxedStrategy<String>| prop_oneof![Just(String::new()), s];
    (
        (0.0..5.0f64, triple()).prop_map(|(m, c)| format!("mass = {m:?}\ncom = {}\n", list(&c))),
        optional(inertia.boxed()),
        optional((0.0..1.0f64).prop_map(|b| format!("viscous = {b:?}\n")).boxed()),
        optional((0.0..1.0f64, -1.0..0.0f64).prop_map(|(f, g)| format!("coulomb = [{f:?}, {g:?}]\n")).boxed()),
        optional((0.0..1.0f64).prop_map(|f| format!("coulomb = {f:?}\n")).boxed()),
        optional((0.0..0.1f64).prop_map(|a| format!("armature = {a:?}\n")).boxed()),
        optional(
            (-100.0..100.0f64, 0.0..1e-3f64, 0.0..1e-2f64, 0.0..0.2f64, -0.2..0.0f64)
                .prop_map(|(g, jm, b, tp, tn)| {
                    format!(
                        "gear_ratio = {g:?}\nmotor_inertia = {jm:?}\nmotor_viscous = {b:?}\nmotor_coulomb = [{tp:?}, {tn:?}]\n"
                    )
                })
                .boxed(),
        ),
        optional(
            (0.01..10.0f64, 1.0..3.0f64, 1.0..1000.0f64)
                .prop_map(|(rated, over, speed)| {
                    let peak = rated * over;
                    format!("motor_rated_torque = {rated:?}\nmotor_peak_torque = {peak:?}\nmotor_max_speed = {speed:?}\n")
                })
                .boxed(),
        ),
        optional(
            (-3.0..0.0f64, 0.0..3.0f64, 0.0..10.0f64, 0.0..100.0f64)
                .prop_map(|(lo, hi, v, e)| format!("limits = [{lo:?}, {hi:?}]\nvelocity_limit = {v:?}\neffort_limit = {e:?}\n"))
                .boxed(),
        ),
    )
        .prop_map(|(link, inertia, viscous, coulomb, symmetric, armature, drive, motor, limits)| {
            // One Coulomb key at most.
            let coulomb = if coulomb.is_empty() { symmetric } else { coulomb };
            format!("{link}{inertia}{viscous}{coulomb}{armature}{drive}{motor}{limits}")
        })
}

/// How a random robot file places its joints.
#[derive(Clone, Copy, Debug)]
enum Placing {
    Dh,
    Mdh,
    /// As URDF does: origin and axis, a tree.
    Axis,
    /// In the model's own terms: placement and link frame, a tree.
    Frames,
}

fn placing() -> impl Strategy<Value = Placing> {
    prop_oneof![Just(Placing::Dh), Just(Placing::Mdh), Just(Placing::Axis), Just(Placing::Frames)]
}

/// One joint table's placement keys (and its parent, for trees).
fn placement(placing: Placing, i: usize) -> BoxedStrategy<String> {
    match placing {
        Placing::Dh | Placing::Mdh => (number(), number(), number(), -3.2..3.2f64)
            .prop_map(|(theta, d, a, alpha)| format!("theta = {theta:?}\nd = {d:?}\na = {a:?}\nalpha = {alpha:?}\n"))
            .boxed(),
        Placing::Axis => (
            0..=i,
            triple(),
            prop_oneof![
                triple().prop_map(|r| format!("rpy = {}", list(&r))),
                quaternion().prop_map(|q| format!("quat = {}", list(&q)))
            ],
            prop_oneof![
                triple().prop_filter("a direction", |a| a.iter().any(|x| x.abs() > 0.1)),
                Just([0.0, 0.0, 1.0]),
                Just([0.0, -1.0, 0.0])
            ],
        )
            .prop_map(move |(parent, xyz, rotation, axis)| {
                format!("{}xyz = {}\n{rotation}\naxis = {}\n", parent_key(parent, i), list(&xyz), list(&axis))
            })
            .boxed(),
        Placing::Frames => (0..=i, pose(), pose())
            .prop_map(move |(parent, placement, link_frame)| {
                format!("{}placement = {{ {placement} }}\nlink_frame = {{ {link_frame} }}\n", parent_key(parent, i))
            })
            .boxed(),
    }
}

/// `parent = …` of joint `i`: `parent` is 0 for the base, k for joint k − 1.
fn parent_key(parent: usize, i: usize) -> String {
    match parent {
        p if p == i => String::new(),
        0 => "parent = \"base\"\n".into(),
        p => format!("parent = \"j{p}\"\n"),
    }
}

/// A prescribed motion of `dof` joints: analytic or sampled, in the table.
fn motion(dof: usize) -> BoxedStrategy<String> {
    let row = move || proptest::collection::vec(number(), dof).prop_map(|r| list(&r));
    let rows = move |k: usize| proptest::collection::vec(row(), k).prop_map(|r| format!("[{}]", r.join(", ")));
    let times = (2..5usize).prop_flat_map(|k| {
        proptest::collection::vec(0.1..1.0f64, k).prop_map(|steps| {
            steps
                .iter()
                .scan(0.0, |t, s| {
                    *t += s;
                    Some(*t)
                })
                .collect::<Vec<f64>>()
        })
    });
    prop_oneof![
        Just(String::new()),
        (row(), row(), row(), proptest::option::of(0.0..3.0f64)).prop_map(|(q0, qd0, qdd, duration)| {
            let duration = duration.map(|d| format!("duration = {d:?}\n")).unwrap_or_default();
            format!("\n[motion]\ntype = \"constant-acceleration\"\n{duration}q0 = {q0}\nqd0 = {qd0}\nqdd = {qdd}\n")
        }),
        times
            .prop_flat_map(move |t| {
                let k = t.len();
                (Just(t), rows(k), rows(k), rows(k), prop_oneof![Just("cubic"), Just("quintic"), Just("samples")])
            })
            .prop_map(|(t, q, qd, qdd, kind)| {
                let qdd = if kind == "cubic" { String::new() } else { format!("qdd = {qdd}\n") };
                format!("\n[motion]\ntype = \"{kind}\"\ntimes = {}\nq = {q}\nqd = {qd}\n{qdd}", list(&t))
            }),
    ]
    .boxed()
}

/// A random robot file: DH rows of either convention, or a tree placed by
/// axes or by frames; a base, a tool on any link, a payload, gravity, a
/// state, named frames and a motion, each there or not.
fn robot_file() -> impl Strategy<Value = String> {
    (placing(), 1..6usize)
        .prop_flat_map(|(placing, dof)| {
            let joints: Vec<_> = (0..dof)
                .map(|i| (prop_oneof![Just("revolute"), Just("prismatic")], placement(placing, i), dynamics()))
                .collect();
            let optional = |s: BoxedStrategy<String>| prop_oneof![Just(String::new()), s].boxed();
            (
                Just(placing),
                joints,
                optional(pose().prop_map(|p| format!("base = {{ {p} }}\n")).boxed()),
                optional(
                    (pose(), 0..dof).prop_map(|(p, on)| format!("tool = {{ {p}, link = \"j{}\" }}\n", on + 1)).boxed(),
                ),
                optional(triple().prop_map(|g| format!("gravity = {}\n", list(&g))).boxed()),
                optional(
                    (0.0..3.0f64, triple(), 0.01..0.1f64)
                        .prop_map(|(m, c, i)| {
                            format!(
                                "\n[payload]\nmass = {m:?}\ncom = {}\ninertia = {}\n",
                                list(&c),
                                list(&[i, i, i, 0.0, 0.0, 0.0])
                            )
                        })
                        .boxed(),
                ),
                optional(
                    (0..=dof, pose_keys("\n"), 0..3usize)
                        .prop_map(|(link, p, k)| {
                            let link = if link == 0 { "base".to_string() } else { format!("j{link}") };
                            format!("\n[[frames]]\nname = \"f{k}\"\nlink = \"{link}\"\n{p}\n")
                        })
                        .boxed(),
                ),
                motion(dof),
            )
        })
        .prop_map(|(placing, joints, base, tool, gravity, payload, frames, motion)| {
            let convention = match placing {
                Placing::Dh => "dh",
                Placing::Mdh => "mdh",
                Placing::Axis | Placing::Frames => "urdf",
            };
            let mut text = format!("name = \"random\"\nconvention = \"{convention}\"\n{base}{tool}{gravity}{payload}");
            for (i, (kind, placement, dynamics)) in joints.iter().enumerate() {
                let _ = write!(text, "\n[[joints]]\nname = \"j{}\"\ntype = \"{kind}\"\n{placement}{dynamics}", i + 1);
            }
            text + &frames + &motion
        })
}

/// `loaded`, written and read back, is `loaded` to the last bit; and
/// written again, the same text.
fn survives(loaded: &LoadedRobot, source: &str) -> Result<(), TestCaseError> {
    let written = to_toml(loaded, "scara-io tests");
    let back = load_str(&written, SourceFormat::Toml, None)
        .map_err(|e| TestCaseError::fail(format!("{e}\n{written}\nfrom\n{source}")))?;
    let context = || format!("written\n{written}\nfrom\n{source}");
    let (a, b) = (&back.robot, &loaded.robot);
    let dof = b.dof();
    prop_assert_eq!(&a.joints()[..dof], &b.joints()[..dof], "{}", context());
    prop_assert_eq!(
        (a.base(), a.tool(), a.tool_parent(), a.payload(), a.gravity()),
        (b.base(), b.tool(), b.tool_parent(), b.payload(), b.gravity()),
        "{}",
        context()
    );
    prop_assert!(a == b, "{}", context());
    prop_assert_eq!(&back.joint_names, &loaded.joint_names, "{}", context());
    prop_assert_eq!(&back.name, &loaded.name, "{}", context());
    prop_assert_eq!(&back.frames, &loaded.frames, "{}", context());
    prop_assert_eq!(&back.state, &loaded.state, "{}", context());
    prop_assert_eq!(&back.motors, &loaded.motors, "{}", context());
    prop_assert_eq!(
        back.motion.as_ref().map(|m| (&m.spec, m.duration)),
        loaded.motion.as_ref().map(|m| (&m.spec, m.duration)),
        "{}",
        context()
    );
    // A robot of DH rows stays one.
    prop_assert_eq!(scara_io::dh_table(&back.robot).is_some(), scara_io::dh_table(&loaded.robot).is_some());
    prop_assert_eq!(to_toml(&back, "scara-io tests"), written);
    Ok(())
}

fn run<S: Strategy<Value = String> + 'static>(strategy: fn() -> S, format: SourceFormat) {
    on_a_large_stack(move || {
        const CASES: u32 = 256;
        let strategy = strategy();
        let mut runner = TestRunner::new(Config { cases: CASES, failure_persistence: None, ..Config::default() });
        let loaded_count = std::cell::Cell::new(0_u32);
        let outcome = runner.run(&strategy, |text| {
            // A random robot the loader refuses (a link no rigid body has) is not this test's subject.
            let loaded = match load_str(&text, format, None) {
                Ok(l) => l,
                Err(e) => {
                    eprintln!("REFUSED {}", e.message);
                    return Ok(());
                }
            };
            loaded_count.set(loaded_count.get() + 1);
            survives(&loaded, &text)
        });
        if let Err(e) = outcome {
            panic!("{e}");
        }
        // Most random robots are robots: the property was tested, not skipped.
        assert!(loaded_count.get() >= CASES * 3 / 4, "{} of {CASES} random robots loaded", loaded_count.get());
    });
}

#[test]
fn every_robot_file_survives_to_toml_and_load_bit_for_bit() {
    run(robot_file, SourceFormat::Toml);
}

/// A random URDF chain: origins of any rpy, axes of any direction,
/// inertias turned by their origins, and a link welded to each by a fixed
/// joint, a named frame whose mass merges into its parent's.
fn urdf_file() -> impl Strategy<Value = String> {
    (1..5usize).prop_flat_map(|dof| {
        let joints: Vec<_> = (0..dof)
            .map(|_| {
                (
                    triple(),
                    triple(),
                    triple().prop_filter("a direction", |a| a.iter().any(|x| x.abs() > 0.1)),
                    triple(),
                    triple(),
                )
            })
            .collect();
        joints.prop_map(|joints| {
            let mut text = String::from("<robot name=\"random\">\n<link name=\"l0\"/>\n");
            let three = |v: &[f64; 3]| format!("{:?} {:?} {:?}", v[0], v[1], v[2]);
            for (i, (xyz, rpy, axis, com, frame)) in joints.iter().enumerate() {
                let (parent, child) = (format!("l{i}"), format!("l{}", i + 1));
                let _ = write!(
                    text,
                    "<link name=\"{child}\"><inertial><origin xyz=\"{}\" rpy=\"{}\"/><mass value=\"1.5\"/>\
                     <inertia ixx=\"0.1\" iyy=\"0.12\" izz=\"0.15\" ixy=\"0.01\" ixz=\"0.002\" iyz=\"0\"/></inertial></link>\n\
                     <joint name=\"j{}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
                     <origin xyz=\"{}\" rpy=\"{}\"/><axis xyz=\"{}\"/>\
                     <limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n\
                     <link name=\"frame{i}\"><inertial><origin xyz=\"{}\" rpy=\"{}\"/><mass value=\"0.5\"/>\
                     <inertia ixx=\"0.01\" iyy=\"0.02\" izz=\"0.025\" ixy=\"0.001\" ixz=\"0\" iyz=\"0\"/></inertial></link>\
                     <joint name=\"weld{i}\" type=\"fixed\"><parent link=\"{child}\"/>\
                     <child link=\"frame{i}\"/><origin xyz=\"{}\" rpy=\"{}\"/></joint>\n",
                    three(com),
                    three(frame),
                    i + 1,
                    three(xyz),
                    three(rpy),
                    three(axis),
                    three(com),
                    three(xyz),
                    three(frame),
                    three(rpy),
                );
            }
            text + "</robot>\n"
        })
    })
}

#[test]
fn every_urdf_robot_survives_to_toml_and_load_bit_for_bit() {
    run(urdf_file, SourceFormat::Urdf);
}

fn toml(text: &str) -> scara_io::Result<LoadedRobot> {
    load_str(text, SourceFormat::Toml, None)
}

/// A quaternion of unit norm to rounding is taken as written: normalising
/// it again would move its last bits, and the robot file would not load
/// back as the robot it was written from.
#[test]
fn a_unit_quaternion_keeps_its_bits() {
    on_a_large_stack(|| {
        use scara_core::nalgebra::{Quaternion, UnitQuaternion};
        // Quaternions whose normalising changes a bit, as most do.
        let moved: Vec<[f64; 4]> = (1..200)
            .map(|k| {
                let x = f64::from(k);
                let q = Quaternion::new((x * 0.37).sin(), (x * 0.71).cos(), (x * 1.13).sin(), (x * 0.29).cos());
                let q = q / q.norm();
                [q.w, q.i, q.j, q.k]
            })
            .filter(|&[w, x, y, z]| {
                let again = UnitQuaternion::new_normalize(Quaternion::new(w, x, y, z));
                again.coords.as_slice() != [x, y, z, w]
            })
            .collect();
        assert!(moved.len() > 20, "{}", moved.len());
        for q in moved {
            let text = format!("base = {{ quat = {} }}\n[[joints]]\nname = \"a\"\n", list(&q));
            let loaded = toml(&text).unwrap_or_else(|e| panic!("{e}"));
            let r = loaded.robot.base().rotation;
            assert_eq!([r.w, r.i, r.j, r.k], q, "{text}");
        }
        // A quaternion written to a few digits is normalised.
        let loaded = toml("tool = { quat = [0.7071, 0.7071, 0, 0] }\n[[joints]]\nname = \"a\"\n").unwrap();
        let r = loaded.robot.tool().rotation;
        assert!((r.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((r.quaternion().norm() - 1.0).abs() < 1e-15);
    });
}

/// Each new key is checked as every other: a located error naming the key
/// (and the joint), never a panic or a silently other robot.
#[test]
fn hostile_rotations_frames_and_samples_are_located_errors() {
    on_a_large_stack(|| {
        let joint = "[[joints]]\nname = \"a\"\n";
        let urdf = "convention = \"urdf\"\n[[joints]]\nname = \"a\"\n";
        let cases: Vec<(String, &str, &str, Option<&str>)> = vec![
            (format!("base = {{ rpy = [0, 0, 1], quat = [1, 0, 0, 0] }}\n{joint}"), "quat", "both rpy and quat", None),
            (format!("base = {{ quat = [1, 1, 0, 0] }}\n{joint}"), "quat", "not a unit quaternion", None),
            (format!("tool = {{ quat = [0, 0, 0, 0] }}\n{joint}"), "quat", "not a unit quaternion", None),
            (format!("tool = {{ quat = [1, 0, 0] }}\n{joint}"), "quat", "has 3 numbers, expected 4", None),
            (format!("tool = {{ quat = [1e308, 1e308, 0, 0] }}\n{joint}"), "quat", "not a unit quaternion", None),
            (format!("tool = {{ quat = [nan, 0, 0, 0] }}\n{joint}"), "quat", "not a finite number", None),
            (format!("{urdf}quat = [2, 0, 0, 0]\n"), "quat", "not a unit quaternion", Some("a")),
            (format!("{urdf}rpy = [0, 0, 1]\nquat = [1, 0, 0, 0]\n"), "quat", "both rpy and quat", Some("a")),
            (format!("{joint}quat = [1, 0, 0, 0]\n"), "quat", "does not belong to convention = \"dh\"", Some("a")),
            (format!("{joint}placement = {{ xyz = [1, 0, 0] }}\n"), "placement", "does not belong", Some("a")),
            (
                format!("{urdf}placement = {{ xyz = [1, 0, 0] }}\naxis = [1, 0, 0]\n"),
                "axis",
                "beside `placement`",
                Some("a"),
            ),
            (format!("{urdf}link_frame = {{ xyz = [1, 0, 0], link = \"a\" }}\n"), "link", "have no `link`", Some("a")),
            (format!("{urdf}link_frame = {{ quat = [0.5, 0.5, 0.5] }}\n"), "quat", "has 3 numbers", Some("a")),
            (format!("{urdf}placement = {{ xyz = [1, 0, 0], bogus = 1 }}\n"), "bogus", "unknown", None),
            (format!("{joint}[[frames]]\nname = \"f\"\nlink = \"b\"\n"), "frames", "link \"b\" is not a joint", None),
            (format!("{joint}[[frames]]\nname = \"\"\nlink = \"a\"\n"), "frames", "is empty", None),
            (
                format!("{joint}[[frames]]\nname = \"f\"\nlink = \"a\"\nquat = [3, 0, 0, 0]\n"),
                "quat",
                "not a unit",
                None,
            ),
            (format!("{joint}[[frames]]\nlink = \"a\"\n"), "name", "missing", None),
            (
                format!("{joint}[motion]\ntype = \"samples\"\nfile = \"s.csv\"\ntimes = [0, 1]\nq = [[0], [1]]\n"),
                "times",
                "beside `file`",
                None,
            ),
            (format!("{joint}[motion]\ntype = \"samples\"\ntimes = [0, 1]\n"), "q", "needs `q`", None),
            (
                format!("{joint}[motion]\ntype = \"samples\"\ntimes = [1, 0]\nq = [[0], [1]]\n"),
                "times",
                "does not come after",
                None,
            ),
            (
                format!("{joint}[motion]\ntype = \"samples\"\ntimes = [0, 1]\nq = [[0, 1], [1, 2]]\n"),
                "q",
                "expected 1",
                None,
            ),
            (
                format!("{joint}[motion]\ntype = \"samples\"\ntimes = [0, 1e-300]\nq = [[0], [1]]\n"),
                "t",
                "overflows",
                None,
            ),
        ];
        for (text, quantity, message, joint) in &cases {
            let e = match toml(text) {
                Ok(_) => panic!("accepted:\n{text}"),
                Err(e) => e,
            };
            assert!(e.message.contains(message), "{}\n{text}", e.message);
            assert_eq!(e.quantity.as_deref(), Some(*quantity), "{}\n{text}", e.message);
            assert!(e.line.is_some(), "{}\n{text}", e.message);
            if let Some(j) = joint {
                assert_eq!(e.joint.as_deref(), Some(*j), "{}\n{text}", e.message);
            }
        }
    });
}

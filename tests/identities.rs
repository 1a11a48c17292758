//! Identities the dynamics must satisfy at random states of random robots:
//! the methods agree, the mass matrix from RNEA columns is D, D is symmetric
//! positive definite, Ṁ − 2C is skew, power balances energy, the DH
//! conventions agree, a tree is the sum of its chains.

use crate::common;

use common::*;
use scara_core::nalgebra::{DMatrix, Isometry3, Matrix3, Matrix4, Translation3, UnitQuaternion, Vector3};
use scara_core::{
    closed_form_into, coriolis_matrix, crba_into, forward_dynamics_into, forward_kinematics, frame_pose,
    gravity_torques, jacobian, kinetic_energy, lagrange_into, lagrange_mass_matrix, potential_energy, rnea_into,
    velocity_terms, Frame, Friction, Joint, JointType, Link, Robot, ScaraParameters, State, Workspace,
};

fn rnea_of<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64], d: Friction) -> Vec<f64> {
    let mut tau = vec![0.0; robot.dof()];
    rnea_into(robot, &mut Workspace::new(), &State::new(q, qd), qdd, d, &mut tau).unwrap();
    tau
}

fn lagrange_of<const N: usize>(robot: &Robot<N>, q: &[f64], qd: &[f64], qdd: &[f64], d: Friction) -> Vec<f64> {
    let mut tau = vec![0.0; robot.dof()];
    lagrange_into(robot, &mut Workspace::new(), &State::new(q, qd), qdd, d, &mut tau).unwrap();
    tau
}

#[test]
fn rnea_lagrange_and_closed_form_agree_on_scaras() {
    let mut rng = rng(1);
    for _ in 0..50 {
        let params = ScaraParameters {
            m1: uniform(&mut rng, 0.1, 5.0),
            m2: uniform(&mut rng, 0.1, 5.0),
            m3: uniform(&mut rng, 0.1, 5.0),
            a1: uniform(&mut rng, 0.1, 2.0),
            a2: uniform(&mut rng, 0.1, 2.0),
            a3: uniform(&mut rng, 0.1, 2.0),
            d1: uniform(&mut rng, -1.0, 1.0),
        };
        let joints: Vec<Joint> = params
            .joints()
            .iter()
            .map(|j| j.with_friction(uniform(&mut rng, 0.0, 1.0), uniform(&mut rng, 0.0, 1.0)))
            .collect();
        let robot: Robot<3> = Robot::chain(&joints).unwrap();
        for _ in 0..20 {
            let (q, qd, qdd) = state(&mut rng, 3);
            let by_rnea = rnea_of(&robot, &q, &qd, &qdd, Friction::Included);
            let by_lagrange = lagrange_of(&robot, &q, &qd, &qdd, Friction::Included);
            let mut by_closed_form = [0.0; 3];
            closed_form_into(&robot, &State::new(&q, &qd), &qdd, Friction::Included, &mut by_closed_form).unwrap();
            assert_close(&by_rnea, &by_lagrange, 1e-10, "rnea vs lagrange");
            assert_close(&by_rnea, &by_closed_form, 1e-10, "rnea vs closed form");
        }
    }
}

#[test]
fn rnea_and_lagrange_agree_on_six_axis_arms() {
    let mut rng = rng(2);
    for r in 0..50 {
        let mut robot = random_arm(&mut rng);
        if r % 2 == 1 {
            // Mounted on a wall under a tilted gravity.
            let base = Isometry3::from_parts(Translation3::from(vector(&mut rng, 1.0)), rotation(&mut rng).into());
            robot = robot.with_base(base).unwrap().with_gravity(vector(&mut rng, 10.0)).unwrap();
        }
        for _ in 0..20 {
            let (q, qd, qdd) = state(&mut rng, 6);
            for friction in [Friction::Included, Friction::Excluded] {
                let by_rnea = rnea_of(&robot, &q, &qd, &qdd, friction);
                let by_lagrange = lagrange_of(&robot, &q, &qd, &qdd, friction);
                assert_close(&by_rnea, &by_lagrange, 1e-10, "rnea vs lagrange, 6 axes");
            }
        }
    }
}

#[test]
fn mass_matrix_from_rnea_columns_equals_d() {
    let mut rng = rng(3);
    for _ in 0..100 {
        let robot = random_arm(&mut rng);
        let (q, _, _) = state(&mut rng, 6);
        let zero = vec![0.0; 6];
        let g = rnea_of(&robot, &q, &zero, &zero, Friction::Included);
        let d = lagrange_mass_matrix(&robot, &q).unwrap();
        for i in 0..6 {
            let mut e = zero.clone();
            e[i] = 1.0;
            let column: Vec<f64> =
                rnea_of(&robot, &q, &zero, &e, Friction::Included).iter().zip(&g).map(|(t, g)| t - g).collect();
            assert_close(&column, d.column(i).as_slice(), 1e-12, "RNEA column of D");
        }
    }
}

#[test]
fn mass_matrix_columns_from_rnea_without_friction_include_the_armature() {
    // Armature is part of the rigid model: leaving friction out keeps it, so
    // τ(q, 0, eᵢ) − τ(q, 0, 0) = D(q) eᵢ with friction excluded too, and D
    // is the rigid-body D plus the armature on the diagonal.
    let mut rng = rng(31);
    for _ in 0..100 {
        let robot = random_arm(&mut rng);
        let armature: Vec<f64> = robot.joints().iter().map(|j| j.armature).collect();
        assert!(armature.iter().all(|&a| a > 0.0), "every joint of the random arm has armature");
        let no_rotors: Vec<Joint> = robot.joints().iter().map(|j| j.with_armature(0.0)).collect();
        let rigid: Robot<CAP> = Robot::tree(&no_rotors).unwrap();
        let (q, _, _) = state(&mut rng, 6);
        let zero = vec![0.0; 6];
        let g = rnea_of(&robot, &q, &zero, &zero, Friction::Excluded);
        let (d, mut by_crba) = (lagrange_mass_matrix(&robot, &q).unwrap(), DMatrix::zeros(6, 6));
        crba_into(&robot, &mut Workspace::new(), &q, by_crba.as_view_mut()).unwrap();
        let d_rigid = lagrange_mass_matrix(&rigid, &q).unwrap();
        for i in 0..6 {
            let mut e = zero.clone();
            e[i] = 1.0;
            let column: Vec<f64> =
                rnea_of(&robot, &q, &zero, &e, Friction::Excluded).iter().zip(&g).map(|(t, g)| t - g).collect();
            assert_close(&column, d.column(i).as_slice(), 1e-12, "RNEA column of D, friction excluded");
            assert_close(&column, by_crba.column(i).as_slice(), 1e-12, "RNEA column of CRBA's D, friction excluded");
            let mut expected: Vec<f64> = d_rigid.column(i).iter().copied().collect();
            expected[i] += armature[i];
            assert_close(&column, &expected, 1e-12, "D = rigid D + diag(armature)");
        }
    }
}

#[test]
fn rnea_without_friction_is_lagranges_d_qdd_plus_h_plus_g_with_armature() {
    let mut rng = rng(32);
    for _ in 0..100 {
        let robot = random_arm(&mut rng);
        let (q, qd, qdd) = state(&mut rng, 6);
        let d = lagrange_mass_matrix(&robot, &q).unwrap();
        let d_qdd = &d * DMatrix::from_column_slice(6, 1, &qdd);
        let (h, g) = (velocity_terms(&robot, &State::new(&q, &qd)).unwrap(), gravity_torques(&robot, &q).unwrap());
        let expected: Vec<f64> = (0..6).map(|i| d_qdd[i] + h[i] + g[i]).collect();
        let by_rnea = rnea_of(&robot, &q, &qd, &qdd, Friction::Excluded);
        assert_close(&by_rnea, &expected, 1e-10, "RNEA without friction = D q̈ + h + g");
        assert_close(
            &lagrange_of(&robot, &q, &qd, &qdd, Friction::Excluded),
            &expected,
            1e-10,
            "Lagrange without friction",
        );
        // Forward dynamics without friction inverts it, armature and all.
        let mut back = vec![0.0; 6];
        forward_dynamics_into(
            &robot,
            &mut Workspace::new(),
            &State::new(&q, &qd),
            &by_rnea,
            Friction::Excluded,
            &mut back,
        )
        .unwrap();
        assert_close(&back, &qdd, 1e-9, "FD(τ) = q̈ without friction");
    }
}

#[test]
fn composite_rigid_body_mass_matrix_equals_d() {
    let mut rng = rng(12);
    for _ in 0..200 {
        let robot = random_arm(&mut rng);
        let (q, _, _) = state(&mut rng, 6);
        let mut by_crba = DMatrix::zeros(6, 6);
        crba_into(&robot, &mut Workspace::new(), &q, by_crba.as_view_mut()).unwrap();
        assert_close(
            by_crba.as_slice(),
            lagrange_mass_matrix(&robot, &q).unwrap().as_slice(),
            1e-12,
            "CRBA vs Lagrange D",
        );
    }
}

#[test]
fn the_mass_matrix_is_crbas_and_keeps_its_digits_with_a_quill_far_out() {
    let robot: Robot<3> = scara_core::robots::seed_scara();
    let mut by_crba = DMatrix::zeros(3, 3);
    for quill in [0.5, 1e4, 1e8, 1e12] {
        let q = [0.3, -0.7, quill];
        crba_into(&robot, &mut Workspace::new(), &q, by_crba.as_view_mut()).unwrap();
        // The allocating mass matrix is CRBA's, to the bit.
        assert_eq!(scara_core::mass_matrix(&robot, &q).unwrap(), by_crba, "q3 = {quill}");
        // About the elbow: the rod about its end (1/3) and the quill, 0.5 kg at 1 m (0.5);
        // the quill's height is along the axis and must not round the 1 m away.
        assert!((by_crba[(1, 1)] - (1.0 / 3.0 + 0.5)).abs() < 1e-12, "q3 = {quill}: {by_crba}");
        // Euler-Lagrange, the independent route, agrees as far as its own digits go.
        let by_lagrange = lagrange_mass_matrix(&robot, &q).unwrap();
        if quill <= 1e8 {
            for (a, b) in by_crba.iter().zip(by_lagrange.iter()) {
                assert!((a - b).abs() < 1e-6 * (1.0 + b.abs()), "q3 = {quill}: {by_crba} vs {by_lagrange}");
            }
        }
    }
}

#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    let mut rng = rng(13);
    for r in 0..100 {
        let robot = random_arm(&mut rng);
        for _ in 0..10 {
            let (q, qd, qdd) = state(&mut rng, 6);
            // Coulomb friction makes τ(q̇) discontinuous only at q̇ = 0, which random states avoid.
            let friction = if r % 2 == 0 { Friction::Included } else { Friction::Excluded };
            let tau = rnea_of(&robot, &q, &qd, &qdd, friction);
            let mut back = vec![0.0; 6];
            forward_dynamics_into(&robot, &mut Workspace::new(), &State::new(&q, &qd), &tau, friction, &mut back)
                .unwrap();
            assert_close(&back, &qdd, 1e-10, "FD(ID(q̈)) = q̈");
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = rng(4);
    for _ in 0..200 {
        let robot = random_arm(&mut rng);
        let (q, _, _) = state(&mut rng, 6);
        let d = lagrange_mass_matrix(&robot, &q).unwrap();
        assert_eq!(d, d.transpose(), "D is symmetric");
        assert!(d.clone().cholesky().is_some(), "D is positive definite: {d}");
        assert!(d.symmetric_eigenvalues().min() > 0.0);
    }
}

#[test]
fn velocity_and_gravity_terms_match_rnea() {
    let mut rng = rng(5);
    for _ in 0..200 {
        let robot = random_arm(&mut rng);
        let (q, qd, _) = state(&mut rng, 6);
        let zero = vec![0.0; 6];
        let g = rnea_of(&robot, &q, &zero, &zero, Friction::Excluded);
        assert_close(&gravity_torques(&robot, &q).unwrap(), &g, 1e-12, "g(q) = τ(q, 0, 0)");
        let h: Vec<f64> =
            rnea_of(&robot, &q, &qd, &zero, Friction::Excluded).iter().zip(&g).map(|(t, g)| t - g).collect();
        assert_close(&velocity_terms(&robot, &State::new(&q, &qd)).unwrap(), &h, 1e-10, "h(q, q̇) = τ(q, q̇, 0) − g(q)");
        let c = coriolis_matrix(&robot, &State::new(&q, &qd)).unwrap();
        let c_qd = &c * DMatrix::from_column_slice(6, 1, &qd);
        assert_close(c_qd.as_slice(), &h, 1e-10, "C(q, q̇) q̇ = h");
    }
}

#[test]
fn m_dot_minus_two_c_is_skew() {
    let mut rng = rng(6);
    let step = 1e-6;
    for _ in 0..100 {
        let robot = random_arm(&mut rng);
        let (q, qd, _) = state(&mut rng, 6);
        let at = |s: f64| q.iter().zip(&qd).map(|(q, v)| q + s * v).collect::<Vec<_>>();
        let m_dot = (lagrange_mass_matrix(&robot, &at(step)).unwrap()
            - lagrange_mass_matrix(&robot, &at(-step)).unwrap())
            / (2.0 * step);
        let n = m_dot - coriolis_matrix(&robot, &State::new(&q, &qd)).unwrap() * 2.0;
        let asymmetry = (&n + n.transpose()).abs().max();
        assert!(asymmetry <= 1e-6 * n.abs().max().max(1.0), "Ṁ − 2C is not skew: {n}");
    }
}

#[test]
fn power_balances_the_rate_of_change_of_energy() {
    let mut rng = rng(7);
    for _ in 0..20 {
        // Frictionless but with armature, which is part of the kinetic energy.
        let (kinds, rows, links) = arm6(&mut rng);
        let joints: Vec<Joint> = kinds
            .iter()
            .zip(&rows)
            .zip(&links)
            .map(|((&k, r), &l)| Joint::dh(k, r[0], r[1], r[2], r[3]).with_link(l).with_armature(0.1))
            .collect();
        let robot: Robot<CAP> = Robot::chain(&joints).unwrap();
        let amplitude: Vec<f64> = (0..6).map(|_| uniform(&mut rng, 0.2, 1.5)).collect();
        let omega: Vec<f64> = (0..6).map(|_| uniform(&mut rng, 0.5, 3.0)).collect();
        let phase: Vec<f64> = (0..6).map(|_| uniform(&mut rng, 0.0, 6.0)).collect();
        let motion = |t: f64| {
            let q: Vec<f64> = (0..6).map(|i| amplitude[i] * (omega[i] * t + phase[i]).sin()).collect();
            let qd: Vec<f64> = (0..6).map(|i| amplitude[i] * omega[i] * (omega[i] * t + phase[i]).cos()).collect();
            let qdd: Vec<f64> = (0..6).map(|i| -omega[i] * omega[i] * q[i]).collect();
            (q, qd, qdd)
        };
        let mut ws = Workspace::new();
        let mut energy = |t: f64| {
            let (q, qd, _) = motion(t);
            kinetic_energy(&robot, &mut ws, &State::new(&q, &qd)).unwrap()
                + potential_energy(&robot, &mut ws, &q).unwrap()
        };
        for k in 0..10 {
            let t = 0.1 * k as f64;
            let (q, qd, qdd) = motion(t);
            let tau = rnea_of(&robot, &q, &qd, &qdd, Friction::Included);
            let power: f64 = qd.iter().zip(&tau).map(|(v, f)| v * f).sum();
            // Five-point central difference: error O(h⁴).
            let h = 1e-3;
            let de_dt =
                (energy(t - 2.0 * h) - 8.0 * energy(t - h) + 8.0 * energy(t + h) - energy(t + 2.0 * h)) / (12.0 * h);
            assert!((power - de_dt).abs() <= 1e-8 * power.abs().max(1.0), "q̇ᵀτ = {power}, dE/dt = {de_dt}");
        }
    }
}

fn tx_rx(a: f64, alpha: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::new(a, 0.0, 0.0), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), alpha))
}

#[test]
fn standard_and_modified_dh_give_the_same_robot() {
    let mut rng = rng(8);
    for _ in 0..50 {
        let (kinds, rows, links) = arm6(&mut rng);
        let standard = dh_robot(&mut rng, &kinds, &rows, &links, false);
        // The same arm in Craig's convention: frame i sits on joint i's axis,
        // row i takes a and α of the standard row before it, and each link is
        // re-expressed in the new frame.
        let joints: Vec<Joint> = (0..6)
            .map(|i| {
                let (alpha_prev, a_prev) = if i == 0 { (0.0, 0.0) } else { (rows[i - 1][3], rows[i - 1][2]) };
                let [theta, d, a, alpha] = rows[i];
                Joint::mdh(kinds[i], alpha_prev, a_prev, theta, d).with_link(links[i].transformed(&tx_rx(a, alpha)))
            })
            .collect();
        let modified: Robot<CAP> = Robot::chain(&joints).unwrap().with_tool(tx_rx(rows[5][2], rows[5][3])).unwrap();
        for _ in 0..20 {
            let (q, qd, qdd) = state(&mut rng, 6);
            let a = rnea_of(&standard, &q, &qd, &qdd, Friction::Excluded);
            let b = rnea_of(&modified, &q, &qd, &qdd, Friction::Excluded);
            assert_close(&a, &b, 1e-10, "standard vs modified DH, RNEA");
            let b = lagrange_of(&modified, &q, &qd, &qdd, Friction::Excluded);
            assert_close(&a, &b, 1e-10, "standard vs modified DH, Lagrange");
            let tool_std = forward_kinematics(&standard, &q).unwrap().tool;
            let tool_mdh = forward_kinematics(&modified, &q).unwrap().tool;
            assert_close(tool_std.as_slice(), tool_mdh.as_slice(), 1e-12, "tool pose");
        }
    }
}

#[test]
fn a_tree_is_the_sum_of_the_chains_it_contains() {
    let mut rng = rng(9);
    for _ in 0..50 {
        let arm: Vec<Joint> = (0..3)
            .map(|_| {
                let [theta, d, a, alpha] = dh_row(&mut rng);
                Joint::dh(JointType::Revolute, theta, d, a, alpha).with_link(link(&mut rng))
            })
            .collect();
        // Two fingers on the hand: prismatic joints at either side of the palm.
        let finger = |rng: &mut rand::rngs::StdRng, side: f64| {
            let placement = Isometry3::from_parts(
                Translation3::new(0.05 * side, 0.0, 0.1),
                UnitQuaternion::from_axis_angle(&Vector3::y_axis(), side * std::f64::consts::FRAC_PI_2),
            );
            Joint::new(JointType::Prismatic, placement).with_link(link(rng)).with_parent(Some(2))
        };
        let (left, right) = (finger(&mut rng, 1.0), finger(&mut rng, -1.0));
        let chain = |extra: &[Joint]| -> Robot<CAP> {
            let joints: Vec<Joint> = arm.iter().copied().chain(extra.iter().copied()).collect();
            Robot::chain(&joints).unwrap()
        };
        let tree: Robot<CAP> = Robot::tree(&[
            arm[0].with_parent(None),
            arm[1].with_parent(Some(0)),
            arm[2].with_parent(Some(1)),
            left,
            right,
        ])
        .unwrap();
        let (with_left, with_right, alone) = (chain(&[left]), chain(&[right]), chain(&[]));
        for _ in 0..20 {
            let (q, qd, qdd) = state(&mut rng, 5);
            let pick = |idx: &[usize], v: &[f64]| idx.iter().map(|&i| v[i]).collect::<Vec<_>>();
            let (l, r, a) = ([0, 1, 2, 3], [0, 1, 2, 4], [0, 1, 2]);
            let of = |robot: &Robot<CAP>, idx: &[usize]| {
                rnea_of(robot, &pick(idx, &q), &pick(idx, &qd), &pick(idx, &qdd), Friction::Excluded)
            };
            let (tl, tr, ta) = (of(&with_left, &l), of(&with_right, &r), of(&alone, &a));
            let mut predicted: Vec<f64> = (0..3).map(|i| tl[i] + tr[i] - ta[i]).collect();
            predicted.extend([tl[3], tr[3]]);
            assert_close(&rnea_of(&tree, &q, &qd, &qdd, Friction::Excluded), &predicted, 1e-10, "tree, RNEA");
            assert_close(&lagrange_of(&tree, &q, &qd, &qdd, Friction::Excluded), &predicted, 1e-10, "tree, Lagrange");
        }
    }
}

#[test]
fn jacobian_matches_finite_differences_of_forward_kinematics() {
    let mut rng = rng(10);
    let h = 1e-6;
    for _ in 0..50 {
        let robot = random_arm(&mut rng).with_tool(Isometry3::translation(0.1, 0.2, 0.3)).unwrap();
        let (q, _, _) = state(&mut rng, 6);
        let welded = Frame::Fixed { link: Some(2), offset: Isometry3::translation(0.3, -0.1, 0.2) };
        for frame in [Frame::Link(3), Frame::Tool, welded] {
            let pose = |q: &[f64]| {
                let poses = forward_kinematics(&robot, q).unwrap();
                let at = frame_pose(&robot, q, frame).unwrap();
                match frame {
                    Frame::Link(i) => assert_eq!(poses.links[i], at),
                    Frame::Tool => assert_eq!(poses.tool, at),
                    Frame::Fixed { .. } => {}
                }
                at
            };
            let j = jacobian(&robot, &q, frame).unwrap();
            for c in 0..6 {
                let shifted = |s: f64| {
                    let mut q = q.clone();
                    q[c] += s;
                    pose(&q)
                };
                let (plus, minus): (Matrix4<f64>, Matrix4<f64>) = (shifted(h), shifted(-h));
                let linear = (plus.fixed_view::<3, 1>(0, 3) - minus.fixed_view::<3, 1>(0, 3)) / (2.0 * h);
                let r_dot: Matrix3<f64> = (plus.fixed_view::<3, 3>(0, 0) - minus.fixed_view::<3, 3>(0, 0)) / (2.0 * h);
                let w = r_dot * pose(&q).fixed_view::<3, 3>(0, 0).transpose();
                let angular = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
                let expected: Vec<f64> = linear.iter().chain(angular.iter()).copied().collect();
                assert_close(j.column(c).as_slice(), &expected, 1e-7, "Jacobian column");
            }
        }
    }
}

#[test]
fn mounting_the_base_is_rotating_gravity() {
    let mut rng = rng(11);
    for _ in 0..50 {
        let robot = random_arm(&mut rng);
        let rotation = rotation(&mut rng);
        let base = Isometry3::from_parts(Translation3::from(vector(&mut rng, 1.0)), rotation.into());
        // A robot mounted at R under gravity g feels R⁻¹g in its base frame.
        let g = vector(&mut rng, 10.0);
        let mounted = robot.clone().with_base(base).unwrap().with_gravity(g).unwrap();
        let upright = robot.with_gravity(rotation.inverse() * g).unwrap();
        let (q, qd, qdd) = state(&mut rng, 6);
        assert_close(
            &rnea_of(&mounted, &q, &qd, &qdd, Friction::Included),
            &rnea_of(&upright, &q, &qd, &qdd, Friction::Included),
            1e-12,
            "mounted vs upright",
        );
    }
}

#[test]
fn a_wall_mounted_pendulum_needs_m_g_l_cos_q() {
    // One revolute joint with a 2 kg point at L = 0.7 m along its link's x.
    // Mounted on a wall (base turned 90° about x), its axis is horizontal, the
    // mass sits at (L cos q, 0, L sin q) in the world, and holding it still
    // takes τ = m g L cos q; on the floor (axis vertical) it takes nothing.
    let (m, l) = (2.0, 0.7);
    let joint = Joint::dh(JointType::Revolute, 0.0, 0.0, l, 0.0).with_link(Link::point_mass(m, Vector3::zeros()));
    let floor: Robot<1> = Robot::chain(&[joint]).unwrap();
    let wall = Isometry3::from_parts(
        Translation3::new(0.0, 0.0, 1.5),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2),
    );
    let mounted = floor.clone().with_base(wall).unwrap();
    for q in [0.0_f64, 0.4, 1.3, -2.0] {
        let expected = m * 9.81 * l * q.cos();
        assert!((rnea_of(&mounted, &[q], &[0.0], &[0.0], Friction::Included)[0] - expected).abs() < 1e-12);
        assert!((lagrange_of(&mounted, &[q], &[0.0], &[0.0], Friction::Included)[0] - expected).abs() < 1e-12);
        assert!(rnea_of(&floor, &[q], &[0.0], &[0.0], Friction::Included)[0].abs() < 1e-12);
        let link = forward_kinematics(&mounted, &[q]).unwrap().links[0];
        let expected_position = [l * q.cos(), 0.0, 1.5 + l * q.sin()];
        assert_close(&[link[(0, 3)], link[(1, 3)], link[(2, 3)]], &expected_position, 1e-12, "world position");
    }
}

#[test]
fn a_point_mass_on_a_prismatic_joint_weighs_m_g() {
    // Independent of both algorithms: a vertical slider holding 2 kg at rest
    // needs 2·9.81 N up, and 2·(9.81 + a) N to accelerate up at a.
    let slider =
        Joint::new(JointType::Prismatic, Isometry3::identity()).with_link(Link::point_mass(2.0, Vector3::zeros()));
    let robot: Robot<1> = Robot::chain(&[slider]).unwrap();
    for a in [0.0, 1.5, -3.0] {
        let tau = rnea_of(&robot, &[0.3], &[0.7], &[a], Friction::Included);
        assert!((tau[0] - 2.0 * (9.81 + a)).abs() < 1e-12);
        let tau = lagrange_of(&robot, &[0.3], &[0.7], &[a], Friction::Included);
        assert!((tau[0] - 2.0 * (9.81 + a)).abs() < 1e-12);
    }
}

#[test]
fn combined_links_obey_the_parallel_axis_theorem() {
    // Two 1 kg points 2 m apart: 2 kg at the middle, 2 kg·m² about y and z.
    let a = Link::point_mass(1.0, Vector3::new(-1.0, 0.0, 0.0));
    let b = Link::point_mass(1.0, Vector3::new(1.0, 0.0, 0.0));
    let both = a.combined(&b);
    assert_eq!(both.mass, 2.0);
    assert_close(both.com.as_slice(), &[0.0; 3], 1e-15, "centre of mass");
    assert_close(
        both.inertia.as_slice(),
        Matrix3::from_diagonal(&Vector3::new(0.0, 2.0, 2.0)).as_slice(),
        1e-15,
        "inertia",
    );
    // Massless frames still carry their inertia, such as a rotor's.
    let rotor = Link::new(0.0, Vector3::zeros(), Matrix3::from_diagonal_element(0.01));
    let frame = Link::default();
    assert_eq!(rotor.combined(&frame).inertia, rotor.inertia);
}

#[test]
fn a_batch_in_simd_lanes_gives_each_states_torques_to_the_last_bit() {
    let mut rng = rng(14);
    let mut batch = scara_core::BatchWorkspace::new();
    let mut ws = Workspace::new();
    for count in [1, 3, 4, 5, 13] {
        let robot = random_arm(&mut rng);
        let (mut q, mut qd, mut qdd) = (vec![], vec![], vec![]);
        for _ in 0..count {
            let (a, b, c) = state(&mut rng, 6);
            q.extend(a);
            qd.extend(b);
            qdd.extend(c);
        }
        let mut tau = vec![0.0; 6 * count];
        scara_core::rnea_batch_into(
            &robot,
            &mut ws,
            &mut batch,
            &State::new(&q, &qd),
            &qdd,
            Friction::Included,
            &mut tau,
        )
        .unwrap();
        for k in 0..count {
            let at = 6 * k..6 * k + 6;
            let alone = rnea_of(&robot, &q[at.clone()], &qd[at.clone()], &qdd[at.clone()], Friction::Included);
            assert_eq!(alone, tau[at], "state {k} of {count}");
        }
    }
    // Angles far beyond a turn, where sin and cos take libm's reduction, in some lanes only.
    let puma: Robot<CAP> = scara_core::robots::puma560();
    let q: Vec<f64> = (0..30).map(|k| if k % 7 == 3 { 1e7 + k as f64 } else { k as f64 * 0.37 - 5.0 }).collect();
    let (qd, qdd): (Vec<f64>, Vec<f64>) = q.iter().map(|x| (0.3 * x.sin(), x.cos())).unzip();
    let mut tau = vec![0.0; 30];
    scara_core::rnea_batch_into(&puma, &mut ws, &mut batch, &State::new(&q, &qd), &qdd, Friction::Included, &mut tau)
        .unwrap();
    for k in 0..5 {
        let at = 6 * k..6 * k + 6;
        assert_eq!(rnea_of(&puma, &q[at.clone()], &qd[at.clone()], &qdd[at.clone()], Friction::Included), tau[at]);
    }
    let robot = random_arm(&mut rng);
    let err = scara_core::rnea_batch_into(
        &robot,
        &mut ws,
        &mut batch,
        &State::new(&[0.0; 7], &[0.0; 7]),
        &[0.0; 7],
        Friction::Included,
        &mut [0.0; 7],
    );
    assert!(matches!(err, Err(scara_core::Error::DimensionMismatch { .. })));
}

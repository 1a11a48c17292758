//! Derivatives of the dynamics and of the Jacobian against central finite
//! differences of scara's own RNEA, forward dynamics and Jacobian; the
//! articulated-body algorithm against CRBA + Cholesky; the derivatives' mass
//! matrix against CRBA. Random chains and trees, prismatic joints among
//! them, at random base poses, gravities and tools.

use crate::common;

use common::{assert_close, pose, random_robot, rng, state, CAP};
use scara_core::nalgebra::{DMatrix, Translation3, Vector3};
use scara_core::{
    aba_into, crba_into, forward_dynamics_and_derivatives_into, forward_dynamics_derivatives_into,
    forward_dynamics_into, jacobian_dot_into, jacobian_into, rnea_derivatives_into, rnea_into, Error, Frame, Friction,
    Joint, Robot, State, Workspace,
};

const H: f64 = 1e-6;

/// Random robots with a random tool on a random link.
fn robots() -> Vec<Robot<CAP>> {
    let mut r = rng(12);
    (0..16)
        .map(|k| {
            let robot = random_robot(&mut r, k);
            let on = k % robot.dof();
            robot.with_tool_on(on, pose(&mut r, 0.3)).unwrap()
        })
        .collect()
}

/// The dof × dof matrix of central differences of `f` (a dof-vector function)
/// in each coordinate of `x`.
fn central(x: &[f64], mut f: impl FnMut(&[f64], &mut [f64])) -> DMatrix<f64> {
    let n = x.len();
    let mut out = DMatrix::zeros(f_len(x, &mut f), n);
    for j in 0..n {
        let (mut plus, mut minus) = (x.to_vec(), x.to_vec());
        plus[j] += H;
        minus[j] -= H;
        let (mut fp, mut fm) = (vec![0.0; out.nrows()], vec![0.0; out.nrows()]);
        f(&plus, &mut fp);
        f(&minus, &mut fm);
        for i in 0..out.nrows() {
            out[(i, j)] = (fp[i] - fm[i]) / (2.0 * H);
        }
    }
    out
}

fn f_len(x: &[f64], _f: &mut impl FnMut(&[f64], &mut [f64])) -> usize {
    x.len()
}

fn close(a: &DMatrix<f64>, b: &DMatrix<f64>, tol: f64, what: &str) {
    assert_eq!(a.shape(), b.shape(), "{what}");
    assert_close(a.as_slice(), b.as_slice(), tol, what);
}

#[test]
fn rnea_derivatives_equal_finite_differences_and_their_mass_matrix_crba() {
    let mut r = rng(1);
    let mut ws = Workspace::new();
    for (k, robot) in robots().iter().enumerate() {
        let n = robot.dof();
        let (q, qd, qdd) = state(&mut r, n);
        for friction in [Friction::Excluded, Friction::Included] {
            let (mut dq, mut dqd, mut m) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n), DMatrix::zeros(n, n));
            rnea_derivatives_into(
                robot,
                &mut ws,
                &State::new(&q, &qd),
                &qdd,
                friction,
                dq.as_view_mut(),
                dqd.as_view_mut(),
                m.as_view_mut(),
            )
            .unwrap();
            let mut ws2 = Workspace::<CAP>::new();
            let by_q =
                central(&q, |x, tau| rnea_into(robot, &mut ws2, &State::new(x, &qd), &qdd, friction, tau).unwrap());
            let by_qd =
                central(&qd, |x, tau| rnea_into(robot, &mut ws2, &State::new(&q, x), &qdd, friction, tau).unwrap());
            let by_qdd =
                central(&qdd, |x, tau| rnea_into(robot, &mut ws2, &State::new(&q, &qd), x, friction, tau).unwrap());
            close(&dq, &by_q, 1e-6, &format!("robot {k}: dtau/dq"));
            close(&dqd, &by_qd, 1e-6, &format!("robot {k}: dtau/dqd"));
            close(&m, &by_qdd, 1e-6, &format!("robot {k}: dtau/dqdd"));
            let mut crba = DMatrix::zeros(n, n);
            crba_into(robot, &mut ws2, &q, crba.as_view_mut()).unwrap();
            close(&m, &crba, 1e-12, &format!("robot {k}: M vs CRBA"));
            // Symmetric to the bit: Python returns it as it is, in either order.
            assert_eq!(m, m.transpose(), "robot {k}: M");
        }
    }
}

#[test]
fn aba_equals_crba_and_cholesky() {
    let mut r = rng(2);
    let mut ws = Workspace::new();
    for (k, robot) in robots().iter().enumerate() {
        let n = robot.dof();
        for _ in 0..8 {
            let (q, qd, tau) = state(&mut r, n);
            for friction in [Friction::Excluded, Friction::Included] {
                let (mut by_aba, mut by_crba) = (vec![0.0; n], vec![0.0; n]);
                aba_into(robot, &mut ws, &State::new(&q, &qd), &tau, friction, &mut by_aba).unwrap();
                forward_dynamics_into(robot, &mut ws, &State::new(&q, &qd), &tau, friction, &mut by_crba).unwrap();
                assert_close(&by_aba, &by_crba, 1e-10, &format!("robot {k}: ABA vs CRBA"));
                // And it inverts inverse dynamics.
                let mut back = vec![0.0; n];
                rnea_into(robot, &mut ws, &State::new(&q, &qd), &by_aba, friction, &mut back).unwrap();
                assert_close(&back, &tau, 1e-10, &format!("robot {k}: RNEA(ABA)"));
            }
        }
    }
}

#[test]
fn forward_dynamics_derivatives_equal_finite_differences() {
    let mut r = rng(3);
    let mut ws = Workspace::new();
    for (k, robot) in robots().iter().enumerate() {
        let n = robot.dof();
        let (q, qd, tau) = state(&mut r, n);
        let friction = Friction::Included;
        let (mut dq, mut dqd, mut minv) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        forward_dynamics_derivatives_into(
            robot,
            &mut ws,
            &State::new(&q, &qd),
            &tau,
            friction,
            dq.as_view_mut(),
            dqd.as_view_mut(),
            minv.as_view_mut(),
        )
        .unwrap();
        let mut ws2 = Workspace::<CAP>::new();
        let fd = |ws: &mut Workspace<CAP>, q: &[f64], qd: &[f64], tau: &[f64], out: &mut [f64]| {
            forward_dynamics_into(robot, ws, &State::new(q, qd), tau, friction, out).unwrap()
        };
        let by_q = central(&q, |x, out| fd(&mut ws2, x, &qd, &tau, out));
        let by_qd = central(&qd, |x, out| fd(&mut ws2, &q, x, &tau, out));
        let by_tau = central(&tau, |x, out| fd(&mut ws2, &q, &qd, x, out));
        close(&dq, &by_q, 1e-6, &format!("robot {k}: dqdd/dq"));
        close(&dqd, &by_qd, 1e-6, &format!("robot {k}: dqdd/dqd"));
        close(&minv, &by_tau, 1e-6, &format!("robot {k}: Minv"));
        let mut m = DMatrix::zeros(n, n);
        crba_into(robot, &mut ws2, &q, m.as_view_mut()).unwrap();
        close(&(&m * &minv), &DMatrix::identity(n, n), 1e-10, &format!("robot {k}: M Minv"));
        assert_eq!(minv, minv.transpose(), "robot {k}: Minv symmetric to the bit");
        // With q̈: the same matrices, and the q̈ that τ gives: RNEA's τ at it,
        // ABA's to rounding.
        let (mut qdd, mut by_aba, mut tau_back) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut same = [dq.clone(), dqd.clone(), minv.clone()].map(|m| m * 0.0);
        let [a, b, c] = &mut same;
        let state = State::new(&q, &qd);
        let views = (a.as_view_mut(), b.as_view_mut(), c.as_view_mut());
        forward_dynamics_and_derivatives_into(
            robot, &mut ws, &state, &tau, friction, &mut qdd, views.0, views.1, views.2,
        )
        .unwrap();
        assert_eq!(same, [dq, dqd, minv], "robot {k}");
        aba_into(robot, &mut ws2, &state, &tau, friction, &mut by_aba).unwrap();
        assert_close(&qdd, &by_aba, 1e-10, &format!("robot {k}: qdd"));
        rnea_into(robot, &mut ws2, &state, &qdd, friction, &mut tau_back).unwrap();
        assert_close(&tau_back, &tau, 1e-10, &format!("robot {k}: tau at qdd"));
        let [a, b, c] = &mut same;
        let short = forward_dynamics_and_derivatives_into(
            robot,
            &mut ws,
            &state,
            &tau,
            friction,
            &mut qdd[..n - 1],
            a.as_view_mut(),
            b.as_view_mut(),
            c.as_view_mut(),
        );
        assert!(matches!(short, Err(Error::DimensionMismatch { .. })), "robot {k}: {short:?}");
    }
}

#[test]
fn jacobian_dot_is_the_time_derivative_of_the_jacobian() {
    let mut r = rng(4);
    let mut ws = Workspace::new();
    for (k, robot) in robots().iter().enumerate() {
        let n = robot.dof();
        let (q, qd, _) = state(&mut r, n);
        let frames = [
            Frame::Tool,
            Frame::Link(k % n),
            Frame::Fixed { link: Some(n - 1), offset: pose(&mut r, 0.5) },
            Frame::Fixed { link: None, offset: pose(&mut r, 0.5) },
        ];
        for frame in frames {
            let mut dot = DMatrix::zeros(6, n);
            jacobian_dot_into(robot, &mut ws, &State::new(&q, &qd), frame, dot.as_view_mut()).unwrap();
            // d/dt J(q + t q̇) at t = 0.
            let at = |t: f64, ws: &mut Workspace<CAP>| {
                let x: Vec<f64> = q.iter().zip(&qd).map(|(q, v)| q + t * v).collect();
                let mut j = DMatrix::zeros(6, n);
                jacobian_into(robot, ws, &x, frame, j.as_view_mut()).unwrap();
                j
            };
            let by_differences = (at(H, &mut ws) - at(-H, &mut ws)) / (2.0 * H);
            close(&dot, &by_differences, 1e-6, &format!("robot {k}: J̇ of {frame:?}"));
        }
    }
}

/// The same robot with its root joints moved `offset` from frame 0's origin.
fn moved(robot: &Robot<CAP>, offset: Vector3<f64>) -> Robot<CAP> {
    let joints: Vec<Joint> = robot
        .joints()
        .iter()
        .map(|j| match j.parent {
            None => Joint { placement: Translation3::from(offset) * j.placement, ..*j },
            Some(_) => *j,
        })
        .collect();
    Robot::tree(&joints).unwrap().with_base(robot.base()).unwrap().with_gravity(robot.gravity()).unwrap()
}

/// Joint-space dynamics does not depend on where the robot stands in frame 0,
/// and the frame-0 algorithms must not lose digits to that distance (a
/// robot a kilometre out put errors of 1e-7 into ABA's q̈ when the spatial
/// quantities were taken about frame 0's origin).
#[test]
fn a_robot_far_from_frame_0_has_the_same_forward_dynamics_and_derivatives() {
    let mut r = rng(5);
    let mut ws = Workspace::new();
    for (k, robot) in robots().iter().enumerate() {
        let far = moved(robot, Vector3::new(1000.0, -700.0, 400.0));
        let n = robot.dof();
        let (q, qd, tau) = state(&mut r, n);
        let mut dynamics = |robot: &Robot<CAP>| {
            let mut qdd = vec![0.0; n];
            aba_into(robot, &mut ws, &State::new(&q, &qd), &tau, Friction::Included, &mut qdd).unwrap();
            let (mut dq, mut dqd, mut m) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n), DMatrix::zeros(n, n));
            let (dq_view, dqd_view, m_view) = (dq.as_view_mut(), dqd.as_view_mut(), m.as_view_mut());
            rnea_derivatives_into(
                robot,
                &mut ws,
                &State::new(&q, &qd),
                &qdd,
                Friction::Included,
                dq_view,
                dqd_view,
                m_view,
            )
            .unwrap();
            (qdd, dq, dqd)
        };
        let (qdd, dq, dqd) = dynamics(robot);
        let (far_qdd, far_dq, far_dqd) = dynamics(&far);
        assert_close(&far_qdd, &qdd, 1e-11, &format!("robot {k}: ABA's q̈ far out"));
        close(&far_dq, &dq, 1e-11, &format!("robot {k}: dtau/dq far out"));
        close(&far_dqd, &dqd, 1e-11, &format!("robot {k}: dtau/dqd far out"));
    }
}

/// The same robot in a model of capacity `M`: its joints, base, gravity and tool.
fn in_capacity<const M: usize>(robot: &Robot<CAP>) -> Robot<M> {
    Robot::tree(robot.joints())
        .unwrap()
        .with_base(robot.base())
        .unwrap()
        .with_gravity(robot.gravity())
        .unwrap()
        .with_tool_on(robot.tool_parent(), robot.tool())
        .unwrap()
}

/// The forward-dynamics derivatives of `robot` held in capacity `M`, at (q, q̇, τ).
fn derivatives_in<const M: usize>(robot: &Robot<CAP>, q: &[f64], qd: &[f64], tau: &[f64]) -> [DMatrix<f64>; 3] {
    let n = robot.dof();
    let mut out = [(); 3].map(|_| DMatrix::zeros(n, n));
    let [a, b, c] = &mut out;
    let views = (a.as_view_mut(), b.as_view_mut(), c.as_view_mut());
    let state = State::new(q, qd);
    let robot = in_capacity::<M>(robot);
    forward_dynamics_derivatives_into(
        &robot,
        &mut Workspace::new(),
        &state,
        tau,
        Friction::Included,
        views.0,
        views.1,
        views.2,
    )
    .unwrap();
    out
}

/// The products with M⁻¹ take its rows four entries at a time and the last
/// dof mod 4 entry by entry, whatever the workspace's capacity: a robot of
/// the workspace's full capacity gives the same matrices as a roomy one.
#[test]
fn forward_dynamics_derivatives_do_not_depend_on_the_capacity() {
    let mut r = rng(6);
    let mut tried = 0;
    for (k, robot) in robots().iter().enumerate() {
        let n = robot.dof();
        let (q, qd, tau) = state(&mut r, n);
        let roomy = derivatives_in::<CAP>(robot, &q, &qd, &tau);
        let full = match n {
            5 => derivatives_in::<5>(robot, &q, &qd, &tau),
            6 => derivatives_in::<6>(robot, &q, &qd, &tau),
            7 => derivatives_in::<7>(robot, &q, &qd, &tau),
            _ => continue,
        };
        tried += 1;
        for (full, roomy) in full.iter().zip(&roomy) {
            close(full, roomy, 1e-12, &format!("robot {k} ({n} joints)"));
        }
    }
    assert!(tried >= 3, "only {tried} robots of 5 to 7 joints");
}

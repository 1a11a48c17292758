//! Forward dynamics by the articulated-body algorithm and by CRBA + Cholesky,
//! and the analytical derivatives of inverse and forward dynamics, on the
//! seed's SCARA, the Puma 560 and a 7-axis arm (Panda-like, modified DH).
//! `benches/pinocchio/run` times Pinocchio on the same robots and states.
//! Run with `cargo bench -p scara-benches --bench derivatives`.

use std::f64::consts::FRAC_PI_2;

use criterion::{criterion_group, criterion_main, Criterion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::nalgebra::{DMatrix, Matrix3, Vector3};
use scara_core::{
    aba_into, forward_dynamics_derivatives_into, forward_dynamics_into, rnea_derivatives_into, robots, Friction, Joint,
    JointType, Link, Robot, State, Workspace,
};
use scara_io::CAPACITY;

/// A 7-axis arm with the Franka Panda's modified DH table and round-number
/// links (mass 3 − 0.3 i kg, centre (0.01, −0.02, 0.05) m, inertia
/// diag(0.02, 0.03, 0.01) kg·m²); benches/pinocchio/derivatives.cpp builds the same.
pub fn arm7<const N: usize>() -> Robot<N> {
    let table = [
        (0.0, 0.0, 0.333),
        (-FRAC_PI_2, 0.0, 0.0),
        (FRAC_PI_2, 0.0, 0.316),
        (FRAC_PI_2, 0.0825, 0.0),
        (-FRAC_PI_2, -0.0825, 0.384),
        (FRAC_PI_2, 0.0, 0.0),
        (FRAC_PI_2, 0.088, 0.107),
    ];
    let joints: Vec<Joint> = table
        .iter()
        .enumerate()
        .map(|(i, &(alpha, a, d))| {
            let link = Link::new(
                3.0 - 0.3 * i as f64,
                Vector3::new(0.01, -0.02, 0.05),
                Matrix3::from_diagonal(&Vector3::new(0.02, 0.03, 0.01)),
            );
            Joint::mdh(JointType::Revolute, alpha, a, 0.0, d).with_link(link)
        })
        .collect();
    Robot::chain(&joints).unwrap()
}

/// Random states of `dof` joints in (−3, 3), cycled through: q, q̇ and q̈ or τ.
fn states<const D: usize>() -> Vec<[[f64; D]; 3]> {
    let mut rng = StdRng::seed_from_u64(42);
    let mut v = || core::array::from_fn(|_| rng.random_range(-3.0..3.0));
    (0..1024).map(|_| [v(), v(), v()]).collect()
}

/// The benchmarks of a robot of `D` joints held in a model of capacity `N`.
fn on<const D: usize, const N: usize>(c: &mut Criterion, name: &str, robot: &Robot<N>) {
    let states = states::<D>();
    let mut ws = Workspace::new();
    let mut qdd = [0.0; D];
    let (mut a, mut b, mut m) = (DMatrix::zeros(D, D), DMatrix::zeros(D, D), DMatrix::zeros(D, D));
    let mut k = 0;
    let mut next = || {
        k += 1;
        &states[k % states.len()]
    };
    let friction = Friction::Excluded;
    c.bench_function(&format!("aba/{name}"), |bench| {
        bench.iter(|| {
            let [q, qd, tau] = next();
            aba_into(robot, &mut ws, &State::new(q, qd), tau, friction, &mut qdd).unwrap();
            qdd[0]
        })
    });
    c.bench_function(&format!("forward_dynamics_crba/{name}"), |bench| {
        bench.iter(|| {
            let [q, qd, tau] = next();
            forward_dynamics_into(robot, &mut ws, &State::new(q, qd), tau, friction, &mut qdd).unwrap();
            qdd[0]
        })
    });
    c.bench_function(&format!("rnea_derivatives/{name}"), |bench| {
        bench.iter(|| {
            let [q, qd, qdd] = next();
            let views = (a.as_view_mut(), b.as_view_mut(), m.as_view_mut());
            rnea_derivatives_into(robot, &mut ws, &State::new(q, qd), qdd, friction, views.0, views.1, views.2)
                .unwrap();
        })
    });
    c.bench_function(&format!("forward_dynamics_derivatives/{name}"), |bench| {
        bench.iter(|| {
            let [q, qd, tau] = next();
            let views = (a.as_view_mut(), b.as_view_mut(), m.as_view_mut());
            forward_dynamics_derivatives_into(
                robot,
                &mut ws,
                &State::new(q, qd),
                tau,
                friction,
                views.0,
                views.1,
                views.2,
            )
            .unwrap();
        })
    });
}

fn derivatives(c: &mut Criterion) {
    on::<3, 3>(c, "scara", &robots::seed_scara());
    on::<6, 6>(c, "puma560", &robots::puma560());
    on::<7, 7>(c, "arm7", &arm7());
    // As the loader holds it, and so as Python computes on a robot of more
    // joints than the small capacity (the 9-joint Panda).
    on::<7, CAPACITY>(c, "arm7_loaded", &arm7());
}

criterion_group!(benches, derivatives);
criterion_main!(benches);

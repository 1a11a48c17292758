//! The RNEA hot loop, and the Euler-Lagrange terms for comparison.
//!
//! Goal: RNEA on the seed's SCARA at least 3× faster than Pinocchio's C++
//! RNEA on the same robot and machine (≈ 320 ns there), so ≤ 100 ns.
//! Run with `cargo bench -p scara-benches`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::motion::ConstantAcceleration;
use scara_core::nalgebra::DMatrix;
use scara_core::simulate::{forward, prescribed, Integrator, TimeGrid, ZeroTorque};
use scara_core::{
    coriolis_matrix_into, crba_into, forward_dynamics_into, gravity_torques_into, lagrange_into,
    lagrange_mass_matrix_into, rnea_batch_into, rnea_into, robots, velocity_terms_into, BatchWorkspace, Friction,
    Robot, State, Workspace,
};

/// Random states (q, q̇, q̈) of `dof` joints, cycled through by the benchmarks.
fn states<const D: usize>(count: usize) -> Vec<[[f64; D]; 3]> {
    let mut rng = StdRng::seed_from_u64(42);
    let mut v = || core::array::from_fn(|_| rng.random_range(-3.0..3.0));
    (0..count).map(|_| [v(), v(), v()]).collect()
}

fn rnea_on<const N: usize, const D: usize>(c: &mut Criterion, id: &str, robot: &Robot<N>) {
    let states = states::<D>(1024);
    let mut ws = Workspace::new();
    let mut tau = [0.0; D];
    let mut k = 0;
    c.bench_function(id, |b| {
        b.iter(|| {
            let [q, qd, qdd] = &states[k % states.len()];
            k += 1;
            rnea_into(robot, &mut ws, &State::new(q, qd), qdd, Friction::Included, &mut tau).unwrap();
            tau[0]
        })
    });
}

fn rnea(c: &mut Criterion) {
    rnea_on::<3, 3>(c, "rnea/scara", &robots::seed_scara());
    rnea_on::<64, 3>(c, "rnea/scara_capacity64", &robots::seed_scara());
    rnea_on::<6, 6>(c, "rnea/puma560", &robots::puma560());
    // A batch of 1024 states, four per SIMD step; the time is per batch.
    let puma: Robot<6> = robots::puma560();
    let flat = |k: usize| states::<6>(1024).iter().flat_map(|s| s[k]).collect::<Vec<f64>>();
    let (q, qd, qdd) = (flat(0), flat(1), flat(2));
    let (mut ws, mut batch, mut tau) = (Workspace::new(), BatchWorkspace::new(), vec![0.0; q.len()]);
    c.bench_function("rnea_batch/puma560_1024_states", |b| {
        b.iter(|| {
            rnea_batch_into(&puma, &mut ws, &mut batch, &State::new(&q, &qd), &qdd, Friction::Included, &mut tau)
                .unwrap()
        })
    });
}

fn lagrange_terms(c: &mut Criterion) {
    let scara: Robot<3> = robots::seed_scara();
    let puma: Robot<6> = robots::puma560();
    let mut ws3 = Workspace::new();
    let mut ws6 = Workspace::new();
    let s3 = states::<3>(1);
    let [q3, qd3, qdd3] = &s3[0];
    let s6 = states::<6>(1);
    let [q, qd, qdd] = &s6[0];
    let mut tau3 = [0.0; 3];
    let mut tau = [0.0; 6];
    let mut m = DMatrix::zeros(6, 6);
    let mut group = c.benchmark_group("lagrange");
    group.bench_function("scara", |b| {
        b.iter(|| lagrange_into(&scara, &mut ws3, &State::new(q3, qd3), qdd3, Friction::Included, &mut tau3).unwrap())
    });
    group.bench_function("puma560", |b| {
        b.iter(|| lagrange_into(&puma, &mut ws6, &State::new(q, qd), qdd, Friction::Included, &mut tau).unwrap())
    });
    group.bench_function(BenchmarkId::new("mass_matrix", "puma560"), |b| {
        b.iter(|| lagrange_mass_matrix_into(&puma, &mut ws6, q, m.as_view_mut()).unwrap())
    });
    group.bench_function(BenchmarkId::new("velocity_terms", "puma560"), |b| {
        b.iter(|| velocity_terms_into(&puma, &mut ws6, &State::new(q, qd), &mut tau).unwrap())
    });
    group.bench_function(BenchmarkId::new("gravity_torques", "puma560"), |b| {
        b.iter(|| gravity_torques_into(&puma, &mut ws6, q, &mut tau).unwrap())
    });
    group.bench_function(BenchmarkId::new("coriolis_matrix", "puma560"), |b| {
        b.iter(|| coriolis_matrix_into(&puma, &mut ws6, &State::new(q, qd), m.as_view_mut()).unwrap())
    });
    group.finish();
}

fn forward_dynamics(c: &mut Criterion) {
    let puma: Robot<6> = robots::puma560();
    let mut ws = Workspace::new();
    let s6 = states::<6>(1);
    let [q, qd, tau] = &s6[0];
    let mut qdd = [0.0; 6];
    let mut m = DMatrix::zeros(6, 6);
    c.bench_function("crba/puma560", |b| b.iter(|| crba_into(&puma, &mut ws, q, m.as_view_mut()).unwrap()));
    c.bench_function("forward_dynamics/puma560", |b| {
        b.iter(|| forward_dynamics_into(&puma, &mut ws, &State::new(q, qd), tau, Friction::Included, &mut qdd).unwrap())
    });
    let q0 = [0.3, -0.8, 0.5, 0.2, -0.4, 0.9];
    let grid = TimeGrid::new(1.0, 0.001).unwrap();
    c.bench_function("simulate/puma560_rk4_1s_1khz", |b| {
        b.iter(|| {
            let mut last = 0.0;
            forward(
                &puma,
                &mut ws,
                &mut ZeroTorque,
                &State::new(&q0, &[0.0; 6]),
                grid,
                Integrator::Rk4,
                Friction::Included,
                |s| {
                    last = s.q[0];
                    Ok(())
                },
            )
            .unwrap();
            last
        })
    });
    let scara: Robot<3> = robots::seed_scara();
    let mut ws3 = Workspace::new();
    let seed = robots::SEED_STATE;
    let motion = ConstantAcceleration::new(&seed.q, &seed.qd, &seed.qdd).unwrap();
    let grid = TimeGrid::new(0.25, 0.001).unwrap();
    c.bench_function("prescribed/scara_seed_run_0.25s", |b| {
        b.iter(|| {
            let mut last = 0.0;
            prescribed(&scara, &mut ws3, &motion, grid, Friction::Included, |s| {
                last = s.rnea[0];
                Ok(())
            })
            .unwrap();
            last
        })
    });
}

criterion_group!(benches, rnea, lagrange_terms, forward_dynamics);
criterion_main!(benches);

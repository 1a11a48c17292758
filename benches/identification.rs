//! The joint-torque regressor of a 6-axis arm against one RNEA call on the
//! same states. Goal: the regressor within 3× of the RNEA.
//! Run with `cargo bench -p scara-benches --bench identification`.

use criterion::{criterion_group, criterion_main, Criterion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::nalgebra::DMatrix;
use scara_core::{parameter_count, regressor_into, rnea_into, robots, Friction, Robot, State, Workspace};

fn states(count: usize) -> Vec<[[f64; 6]; 3]> {
    let mut rng = StdRng::seed_from_u64(42);
    let mut v = || core::array::from_fn(|_| rng.random_range(-3.0..3.0));
    (0..count).map(|_| [v(), v(), v()]).collect()
}

fn regressor_vs_rnea(c: &mut Criterion) {
    let puma: Robot<6> = robots::puma560();
    let states = states(1024);
    let mut ws = Workspace::new();
    let mut tau = [0.0; 6];
    let mut k = 0;
    c.bench_function("identification/rnea_puma560", |b| {
        b.iter(|| {
            let [q, qd, qdd] = &states[k % states.len()];
            k += 1;
            rnea_into(&puma, &mut ws, &State::new(q, qd), qdd, Friction::Included, &mut tau).unwrap();
            tau[0]
        })
    });
    let mut y = DMatrix::zeros(6, parameter_count(6, Friction::Included));
    c.bench_function("identification/regressor_puma560", |b| {
        b.iter(|| {
            let [q, qd, qdd] = &states[k % states.len()];
            k += 1;
            regressor_into(&puma, &mut ws, &State::new(q, qd), qdd, Friction::Included, y.as_view_mut()).unwrap();
            y[(0, 0)]
        })
    });
}

criterion_group!(benches, regressor_vs_rnea);
criterion_main!(benches);

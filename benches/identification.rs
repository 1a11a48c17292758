//! The joint-torque regressor of a 6-axis arm against one RNEA call on the
//! same states (goal: the regressor within 3× of the RNEA), and a whole
//! identification of the Puma 560 from 10⁵ samples (goal: under a second).
//! Run with `cargo bench -p scara-benches --bench identification`.

use criterion::{criterion_group, criterion_main, Criterion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::nalgebra::DMatrix;
use scara_core::{parameter_count, regressor_into, rnea_into, robots, Friction, Robot, State, Workspace};
use scara_identify::{base_parameters, identify, Data, Weights, BASE_SEED};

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

/// Least squares over 10⁵ random states of the Puma 560 and their exact
/// torques: the normal equations, the solve and the residuals, as
/// `scara-cli identify` runs them on a recording of that length.
fn identify_puma560(c: &mut Criterion) {
    let puma: Robot<6> = robots::puma560();
    let base = base_parameters(&puma, Friction::Included, BASE_SEED).unwrap();
    let states = states(100_000);
    let mut ws = Workspace::new();
    let rows = |pick: fn(&[[f64; 6]; 3]) -> [f64; 6]| -> Vec<f64> { states.iter().flat_map(pick).collect() };
    let (q, qd, qdd) = (rows(|s| s[0]), rows(|s| s[1]), rows(|s| s[2]));
    let mut tau = vec![0.0; q.len()];
    for (k, out) in tau.chunks_exact_mut(6).enumerate() {
        let [q, qd, qdd] = &states[k];
        rnea_into(&puma, &mut ws, &State::new(q, qd), qdd, Friction::Included, out).unwrap();
    }
    let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
    let names: Vec<String> = (1..=6).map(|j| format!("j{j}")).collect();
    let mut group = c.benchmark_group("identification");
    group.sample_size(10);
    group.bench_function("identify_puma560_100000_samples", |b| {
        b.iter(|| identify(&puma, &base, &data, &Weights::None, &names).unwrap().residual_rms[0])
    });
    group.finish();
}

criterion_group!(benches, regressor_vs_rnea, identify_puma560);
criterion_main!(benches);

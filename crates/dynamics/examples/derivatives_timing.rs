//! Times the analytic dynamics derivatives on the A1 free flyer (f64) and prints one JSON
//! line `{"aba_derivatives_us":..,"rnea_derivatives_us":..,"aba_us":..}`: for each of 10 fixed
//! random states, the best of 20 batches of the per-call time of a batch of 500 calls (a best-of
//! as on the Pinocchio side of `scripts/bench/bench_derivatives.py`: on a shared machine short
//! batches that miss a preemption are the algorithm's time); reported is the best state.
//! Run: `cargo run --release -p lunar-dynamics --example derivatives_timing`.

use std::hint::black_box;
use std::time::Instant;

use lunar_dynamics::{
    Data, DerivativesData, aba, aba_derivatives, random_configuration, rnea_derivatives,
};
use lunar_model::{BaseKind, Model};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const A1: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");
const STATES: usize = 10;
const BATCHES: usize = 20;
const CALLS: usize = 500;

/// `LUNAR_BENCH_SMOKE` set (`scripts/bench/run_all.py --smoke`): a hundredth of `n`, so CI checks
/// that the benchmark runs, not its speed.
fn smoke_scaled(n: usize) -> usize {
    if std::env::var_os("LUNAR_BENCH_SMOKE").is_some() {
        (n / 100).max(1)
    } else {
        n
    }
}

fn time_us(mut f: impl FnMut()) -> f64 {
    for _ in 0..smoke_scaled(CALLS) {
        f();
    }
    let per_call: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..smoke_scaled(CALLS) {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / smoke_scaled(CALLS) as f64
        })
        .collect();
    per_call.into_iter().fold(f64::INFINITY, f64::min)
}

fn main() {
    let model = Model::from_urdf_file(A1, BaseKind::Floating)
        .expect("load A1")
        .model;
    let mut data = Data::new(&model);
    let mut dd = DerivativesData::new(&model);
    let mut r = ChaCha8Rng::seed_from_u64(2024);
    let mut best = [f64::INFINITY; 3];
    for _ in 0..STATES {
        let mut q = vec![0.0; model.nq];
        random_configuration(&model, &mut r, &mut q).expect("q fits the model");
        let v: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
        let tau: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
        let t = [
            time_us(|| {
                aba_derivatives(
                    &model,
                    &mut data,
                    &mut dd,
                    black_box(&q),
                    black_box(&v),
                    black_box(&tau),
                )
                .expect("the A1 state fits the model");
                black_box(dd.daba_dq[(0, 0)]);
            }),
            time_us(|| {
                rnea_derivatives(
                    &model,
                    &mut dd,
                    black_box(&q),
                    black_box(&v),
                    black_box(&tau),
                );
                black_box(dd.dtau_dq[(0, 0)]);
            }),
            time_us(|| {
                black_box(
                    aba(
                        &model,
                        &mut data,
                        black_box(&q),
                        black_box(&v),
                        black_box(&tau),
                        &[],
                    )
                    .expect("the A1 state fits the model")[0],
                );
            }),
        ];
        for k in 0..3 {
            best[k] = best[k].min(t[k]);
        }
    }
    println!(
        "{{\"aba_derivatives_us\":{:.4},\"rnea_derivatives_us\":{:.4},\"aba_us\":{:.4}}}",
        best[0], best[1], best[2]
    );
}

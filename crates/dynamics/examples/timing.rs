//! Times ABA / RNEA / CRBA / FK on the A1 free flyer (f64) and prints one JSON line
//! `{"aba_us":..,"rnea_us":..,"crba_us":..,"fk_us":..}`: for each of 10 fixed random states,
//! the median over 10 batches of the per-call time of a batch of 10k calls (100k calls per
//! state); reported is the best (minimum) of these 10 per-state medians.
//! Run: `cargo run --release -p lunar-dynamics --example timing`.

use std::hint::black_box;
use std::time::Instant;

use lunar_dynamics::{Data, aba, crba, forward_kinematics, random_configuration, rnea};
use lunar_model::{BaseKind, Model};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const A1: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");
const STATES: usize = 10;
const BATCHES: usize = 10;
const CALLS: usize = 10_000;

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
    let mut per_call: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..smoke_scaled(CALLS) {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / smoke_scaled(CALLS) as f64
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    per_call[BATCHES / 2]
}

fn main() {
    let model = Model::from_urdf_file(A1, BaseKind::Floating)
        .expect("load A1")
        .model;
    let mut data = Data::new(&model);
    let mut r = ChaCha8Rng::seed_from_u64(2024);
    let mut best = [f64::INFINITY; 4];
    for _ in 0..STATES {
        let mut q = vec![0.0; model.nq];
        random_configuration(&model, &mut r, &mut q).expect("q fits the A1");
        let v: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
        let tau: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
        let t = [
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
                    .expect("sizes fit the A1")[0],
                );
            }),
            time_us(|| {
                black_box(
                    rnea(
                        &model,
                        &mut data,
                        black_box(&q),
                        black_box(&v),
                        black_box(&tau),
                        &[],
                    )
                    .expect("sizes fit the A1")[0],
                );
            }),
            time_us(|| {
                black_box(crba(&model, &mut data, black_box(&q)).expect("q fits the A1")[(0, 0)]);
            }),
            time_us(|| {
                forward_kinematics(&model, &mut data, black_box(&q), black_box(&v))
                    .expect("sizes fit the A1");
                black_box(data.world_from_body[model.bodies.len() - 1].translation.x);
            }),
        ];
        for k in 0..4 {
            best[k] = best[k].min(t[k]);
        }
    }
    println!(
        "{{\"aba_us\":{:.4},\"rnea_us\":{:.4},\"crba_us\":{:.4},\"fk_us\":{:.4}}}",
        best[0], best[1], best[2], best[3]
    );
}

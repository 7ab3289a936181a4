//! Criterion: control steps per second of the `plane` task (20 ms control over 1 ms physics,
//! MPTG prior + a constant residual), one thread; and a batch of environments stepped in
//! parallel with rayon (reported as environment steps per second of the whole batch).
//!
//! ```sh
//! cargo bench -p lunar-env --bench throughput
//! ```

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM};
use rayon::prelude::*;

/// Control steps per measured iteration (one jump cycle ≈ 150 steps).
const STEPS: usize = 50;

struct Slot {
    env: JumpEnv,
    obs: [f32; OBS_DIM],
}

impl Slot {
    fn new(seed: u64) -> Self {
        let mut env = JumpEnv::new(JumpSettings::default()).expect("plane task");
        let mut obs = [0.0; OBS_DIM];
        env.reset(seed, &mut obs).expect("reset");
        Self { env, obs }
    }

    /// `n` control steps, resetting at the end of an episode.
    fn run(&mut self, n: usize, seed: u64) {
        let action = [0.05f32; ACT_DIM];
        for _ in 0..n {
            let tr = self.env.step(&action, &mut self.obs).expect("step");
            if tr.terminated || tr.truncated {
                self.env.reset(seed, &mut self.obs).expect("reset");
            }
        }
        black_box(&self.obs);
    }
}

fn single(c: &mut Criterion) {
    let mut g = c.benchmark_group("plane");
    g.throughput(Throughput::Elements(STEPS as u64));
    let mut slot = Slot::new(0);
    g.bench_function("control_steps_1_thread", |b| b.iter(|| slot.run(STEPS, 0)));
    g.finish();
}

fn batch(c: &mut Criterion) {
    let threads = rayon::current_num_threads();
    for n in [1usize, 2, 4, 8] {
        let mut g = c.benchmark_group("plane_batch");
        g.throughput(Throughput::Elements((n * STEPS) as u64));
        let mut slots: Vec<Slot> = (0..n as u64).map(Slot::new).collect();
        g.bench_function(format!("{n}_envs_rayon_{threads}_threads"), |b| {
            b.iter(|| {
                slots
                    .par_iter_mut()
                    .enumerate()
                    .for_each(|(i, s)| s.run(STEPS, i as u64))
            })
        });
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = single, batch
}
criterion_main!(benches);

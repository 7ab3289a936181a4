//! Criterion `sac_update`: one full SAC gradient step (batch 256, 2×256 ReLU) at the jump
//! task's sizes (`lunar_env::OBS_DIM` = 55 observations, 12 actions) for v1 (the paper's) and
//! v2, plus batch-1 acting. One thread (faer `Par::Seq`).

use criterion::{Criterion, criterion_group, criterion_main};
use lunar_rl::rng::Rng;
use lunar_rl::{Agent, Algo, Batch, ReplayBuffer, TrainConfig};
use std::hint::black_box;

const OBS: usize = lunar_env::OBS_DIM;
const ACT: usize = lunar_env::ACT_DIM;

fn filled_buffer(rng: &mut Rng) -> ReplayBuffer {
    let mut buf = ReplayBuffer::new(OBS, ACT, 10_000);
    let mut s = vec![0.0f32; OBS];
    let mut a = vec![0.0f32; ACT];
    let mut s2 = vec![0.0f32; OBS];
    for i in 0..10_000u32 {
        s.iter_mut().for_each(|x| *x = rng.uniform_f32(-1.0, 1.0));
        a.iter_mut().for_each(|x| *x = rng.uniform_f32(-1.0, 1.0));
        s2.iter_mut().for_each(|x| *x = rng.uniform_f32(-1.0, 1.0));
        buf.push(
            &s,
            &a,
            rng.uniform_f32(-1.0, 0.0),
            &s2,
            i.is_multiple_of(100),
            0,
        );
    }
    buf
}

fn bench(c: &mut Criterion) {
    let mut rng = Rng::new(0);
    let buf = filled_buffer(&mut rng);
    for algo in [Algo::V1, Algo::V2] {
        let cfg = TrainConfig {
            algo,
            ..TrainConfig::default()
        };
        let mut agent = Agent::new(&cfg, OBS, ACT, &mut rng).unwrap();
        let mut batch = Batch::new(OBS, ACT, cfg.batch_size);
        buf.sample(&mut rng, &mut batch);
        let name = format!("sac_update/{algo:?}_jump_sizes_b256").to_lowercase();
        c.bench_function(&name, |b| {
            b.iter(|| black_box(agent.update(&batch, &mut rng, true)))
        });
        let obs = vec![0.1f32; OBS];
        let mut action = vec![0.0f32; ACT];
        let name = format!("sac_update/{algo:?}_act_batch1",).to_lowercase();
        c.bench_function(&name, |b| {
            b.iter(|| {
                agent.act(black_box(&obs), &mut rng, false, &mut action);
                black_box(action[0])
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_secs(1)).measurement_time(std::time::Duration::from_secs(4));
    targets = bench
}
criterion_main!(benches);

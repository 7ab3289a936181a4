//! A gradient step, a replay sample and acting allocate nothing (after the first call).

use lunar_rl::rng::Rng;
use lunar_rl::{Agent, Algo, Batch, ReplayBuffer, TrainConfig};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// No harness (see Cargo.toml): the process has this one thread, so every allocation counted
/// is the code's own.
fn main() {
    gradient_step_allocates_nothing();
    println!("test gradient_step_allocates_nothing ... ok");
}

fn gradient_step_allocates_nothing() {
    // control: the counter does see an allocation
    let region = Region::new(GLOBAL);
    let v = std::hint::black_box(vec![1u8; 100]);
    assert!(region.change().allocations >= 1);
    drop(v);

    let (o, a) = (60, 12);
    let mut rng = Rng::new(0);
    let mut buf = ReplayBuffer::new(o, a, 512);
    let s = vec![0.3f32; o];
    let u = vec![0.1f32; a];
    for i in 0..512u32 {
        buf.push(&s, &u, -(i as f32) * 1e-3, &s, i.is_multiple_of(50), 0);
    }
    for algo in [Algo::V1, Algo::V2] {
        let cfg = TrainConfig {
            algo,
            hidden: vec![64, 64],
            batch_size: 128,
            ..TrainConfig::default()
        };
        let mut agent = Agent::new(&cfg, o, a, &mut rng).unwrap();
        let mut batch = Batch::new(o, a, cfg.batch_size);
        let mut action = vec![0.0f32; a];
        // warm-up: faer's per-thread scratch space is set up on the first products
        buf.sample(&mut rng, &mut batch);
        agent.update(&batch, &mut rng, true);
        agent.act(&s, &mut rng, false, &mut action);
        let region = Region::new(GLOBAL);
        for _ in 0..3 {
            buf.sample(&mut rng, &mut batch);
            agent.update(&batch, &mut rng, true);
            agent.act(&s, &mut rng, false, &mut action);
            agent.act(&s, &mut rng, true, &mut action);
        }
        let stats = region.change();
        assert_eq!(
            (stats.allocations, stats.reallocations),
            (0, 0),
            "{algo:?}: {stats:?}"
        );
    }
}

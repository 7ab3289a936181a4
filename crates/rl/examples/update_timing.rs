//! Time one SAC gradient step (the same update as the criterion bench `sac_update`) and print
//! JSON with ms per update and GFLOP/s (2 × multiply–adds of the matrix products).
//! Used by scripts/bench/sac_vs_sb3.py.
//!
//! `cargo run --release -p lunar-rl --example update_timing -- [obs] [act] [reps]`
//! (default: the jump task's sizes, 55 and 12, 200 updates).

use lunar_rl::rng::Rng;
use lunar_rl::{Agent, Algo, Batch, ReplayBuffer, TrainConfig};

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (o, a, reps) = (
        *args.first().unwrap_or(&lunar_env::OBS_DIM),
        *args.get(1).unwrap_or(&lunar_env::ACT_DIM),
        *args.get(2).unwrap_or(&200),
    );
    let mut rng = Rng::new(0);
    let mut buf = ReplayBuffer::new(o, a, 10_000);
    let mut s = vec![0.0f32; o];
    let mut u = vec![0.0f32; a];
    for i in 0..10_000u32 {
        s.iter_mut().for_each(|x| *x = rng.uniform_f32(-1.0, 1.0));
        u.iter_mut().for_each(|x| *x = rng.uniform_f32(-1.0, 1.0));
        buf.push(
            &s,
            &u,
            -rng.uniform_f32(0.0, 1.0),
            &s,
            i.is_multiple_of(100),
            0,
        );
    }
    let mut out = Vec::new();
    for algo in [Algo::V1, Algo::V2] {
        let cfg = TrainConfig {
            algo,
            ..TrainConfig::default()
        };
        let mut agent = Agent::new(&cfg, o, a, &mut rng).unwrap();
        let mut batch = Batch::new(o, a, cfg.batch_size);
        for _ in 0..10 {
            buf.sample(&mut rng, &mut batch);
            agent.update(&batch, &mut rng, true);
        }
        let t = std::time::Instant::now();
        for _ in 0..reps {
            buf.sample(&mut rng, &mut batch);
            agent.update(&batch, &mut rng, true);
        }
        let sec = t.elapsed().as_secs_f64() / reps as f64;
        let gflop = 2.0 * agent.macs_per_sample() as f64 * cfg.batch_size as f64 / 1e9;
        let obs = vec![0.1f32; o];
        let mut action = vec![0.0f32; a];
        let t = std::time::Instant::now();
        for _ in 0..2000 {
            agent.act(&obs, &mut rng, false, &mut action);
        }
        let act_us = t.elapsed().as_secs_f64() / 2000.0 * 1e6;
        out.push(format!(
            "{{\"algo\": \"{}\", \"obs\": {o}, \"act\": {a}, \"batch\": {}, \"ms_per_update\": {:.4}, \
             \"gflop_per_update\": {:.4}, \"gflops\": {:.2}, \"act_us\": {:.2}}}",
            format!("{algo:?}").to_lowercase(),
            cfg.batch_size,
            sec * 1e3,
            gflop,
            gflop / sec,
            act_us
        ));
    }
    println!("[{}]", out.join(", "));
}

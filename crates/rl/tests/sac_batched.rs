//! SAC on `num_envs` batched environments: Pendulum learns at an update-to-data ratio of 1,
//! a resumed run is the uninterrupted one bit for bit, and the run is the same for any
//! thread count.

use lunar_env::{Env, Pendulum};
use lunar_rl::evaluate::eval_episodes;
use lunar_rl::{Algo, PendulumTasks, TrainConfig, Trainer, train};
use std::path::Path;

fn batched(n: usize, updates: u32, steps: u64) -> TrainConfig {
    TrainConfig {
        algo: Algo::V2,
        seed: 0,
        total_steps: steps,
        learning_starts: 1000,
        hidden: vec![64, 64],
        batch_size: 128,
        buffer_size: 100_000,
        lr: 1e-3,
        eval_every: 0,
        num_envs: n,
        updates_per_step: updates,
        ..TrainConfig::default()
    }
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-sac-n-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn quiet(_: &lunar_rl::Progress) {}

fn read(dir: &Path, f: &str) -> Vec<u8> {
    std::fs::read(dir.join(f)).unwrap()
}

#[test]
fn sac_on_four_batched_pendulums_learns() {
    // 4 environments, 4 gradient steps per round: the paper's one update per transition
    let cfg = batched(4, 4, 6000);
    let mut tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
    while tr.step < cfg.total_steps {
        tr.step_once().unwrap();
    }
    assert_eq!(tr.step, 6000);
    assert_eq!(
        tr.updates,
        (6000 - 1000) / 4 * 4,
        "one update per transition"
    );
    let mut envs: Vec<Box<dyn Env>> = vec![Box::new(Pendulum::new())];
    let r = eval_episodes(&tr.agents[0], &mut envs, 10, 1000).unwrap();
    let mean = r.iter().sum::<f64>() / r.len() as f64;
    eprintln!("SAC v2, 4 envs, 6000 steps: {mean:.1}");
    assert!(mean > -400.0, "mean return {mean}");
}

#[test]
fn resumed_batched_sac_run_is_bit_identical() {
    let mut cfg = batched(3, 1, 1800);
    cfg.checkpoint_every = 300;
    cfg.eval_every = 600;
    cfg.eval_episodes = 2;
    cfg.learning_starts = 300;
    cfg.log_every = 150;
    let (full, half) = (tmp("full"), tmp("half"));
    train(&cfg, &PendulumTasks::single(), &full, false, &mut quiet).unwrap();
    let first = TrainConfig {
        total_steps: 1000, // stops at the round boundary 1002, mid-episode for every env
        ..cfg.clone()
    };
    train(&first, &PendulumTasks::single(), &half, false, &mut quiet).unwrap();
    train(&cfg, &PendulumTasks::single(), &half, true, &mut quiet).unwrap();
    let log = String::from_utf8(read(&full, "log.csv")).unwrap();
    assert!(log.contains("charts/eval_return") && log.contains("charts/episode_return"));
    for f in ["log.csv", "checkpoint.bin", "policy.safetensors"] {
        assert!(read(&full, f) == read(&half, f), "{f} differs after resume");
    }
    for d in [full, half] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn batched_sac_is_the_same_for_any_thread_count() {
    let cfg = batched(5, 2, 1500);
    let mut states = Vec::new();
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let bytes = pool.install(|| {
            let mut tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
            while tr.step < cfg.total_steps {
                tr.step_once().unwrap();
            }
            tr.take_log();
            tr.checkpoint_payload()
        });
        states.push(bytes);
    }
    assert!(states[0] == states[1], "1 thread vs 2 threads");
}

//! Train SAC on Pendulum-v1 with the paper's settings and print the evaluation.
//!
//! `cargo run --release -p lunar-rl --example pendulum_sac -- v2 0 20000`
//! (algo, seed, env steps). The CLI (`lunar-leap train --task pendulum`) is the full tool;
//! this is the learner alone, for quick checks and timing.

use lunar_env::Pendulum;
use lunar_rl::evaluate::eval_episodes;
use lunar_rl::{Algo, PendulumTasks, TrainConfig, Trainer};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let algo = match args.get(1).map(String::as_str) {
        Some("v1") => Algo::V1,
        _ => Algo::V2,
    };
    let seed = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0);
    let steps = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let cfg = TrainConfig {
        algo,
        seed,
        total_steps: steps,
        eval_every: 0,
        ..TrainConfig::default()
    };
    let mut tr = match Trainer::new(&cfg, &PendulumTasks::single()) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let t0 = std::time::Instant::now();
    while tr.step < cfg.total_steps {
        if let Err(e) = tr.step_once() {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
        if tr.step.is_multiple_of(5000) {
            eprintln!(
                "{} steps, {:.1} s, last return {:?}",
                tr.step,
                t0.elapsed().as_secs_f64(),
                tr.last_episode_return
            );
        }
    }
    let wall = t0.elapsed().as_secs_f64();
    let mut envs: Vec<Box<dyn lunar_env::Env>> = vec![Box::new(Pendulum::new())];
    let r = eval_episodes(&tr.agents[0], &mut envs, 10, 1000).expect("eval");
    let mean = r.iter().sum::<f64>() / r.len() as f64;
    println!(
        "{algo:?} seed {seed}: {steps} steps in {wall:.1} s ({:.0} steps/s), eval mean {mean:.1}",
        steps as f64 / wall
    );
}

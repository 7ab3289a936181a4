//! Short Pendulum learning runs (release mode, a few seconds each): 6000 env steps of SAC v2
//! and of v1 with the paper's fixed α = 0.005 (64×64 networks, batch 128, Adam 1e-3 to keep
//! the test short) beat a uniform random policy on the same 10 evaluation episodes by far, and
//! reach a mean return above [`LEARNED`] = −200 (measured: v2 −143.7, v1 −147.0; the book's
//! SB3 reference is −145; the random policy here scores −1246.5). The bound was −400.

use lunar_env::{Env, Pendulum};
use lunar_rl::evaluate::{EVAL_SEED_BASE, eval_episodes};
use lunar_rl::rng::Rng;
use lunar_rl::{Algo, PendulumTasks, TrainConfig, Trainer};

/// Mean return of uniform random actions on the evaluation episodes.
/// The least mean return a working learner reaches in 6000 steps.
const LEARNED: f64 = -200.0;

fn random_policy_return(episodes: u64) -> f64 {
    let mut env = Pendulum::new();
    let mut rng = Rng::new(12345);
    let mut obs = [0.0f32; 3];
    let mut total = 0.0;
    for i in 0..episodes {
        env.reset(EVAL_SEED_BASE + i, &mut obs).unwrap();
        loop {
            let a = [rng.uniform_f32(-1.0, 1.0)];
            let t = env.step(&a, &mut obs).unwrap();
            total += t.reward;
            if t.truncated || t.terminated {
                break;
            }
        }
    }
    total / episodes as f64
}

fn short_run(algo: Algo, steps: u64) -> f64 {
    let cfg = TrainConfig {
        algo,
        seed: 0,
        total_steps: steps,
        learning_starts: 1000,
        hidden: vec![64, 64],
        batch_size: 128,
        buffer_size: 100_000,
        lr: 1e-3,
        eval_every: 0,
        ..TrainConfig::default()
    };
    let mut tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
    let t0 = std::time::Instant::now();
    while tr.step < cfg.total_steps {
        tr.step_once().unwrap();
    }
    let mut envs: Vec<Box<dyn Env>> = vec![Box::new(Pendulum::new())];
    let r = eval_episodes(&tr.agents[0], &mut envs, 10, 1000).unwrap();
    let mean = r.iter().sum::<f64>() / r.len() as f64;
    eprintln!(
        "{algo:?}: {steps} steps in {:.1} s, eval mean {mean:.1}",
        t0.elapsed().as_secs_f64()
    );
    mean
}

#[test]
fn sac_v2_beats_random_on_pendulum() {
    let random = random_policy_return(10);
    let learned = short_run(Algo::V2, 6000);
    eprintln!("random {random:.1}");
    assert!(random < -1000.0, "random policy return {random}");
    assert!(
        learned > LEARNED && learned > random + 600.0,
        "learned {learned} vs random {random}"
    );
}

#[test]
fn sac_v1_with_the_papers_fixed_alpha_beats_random_on_pendulum() {
    let random = random_policy_return(10);
    let learned = short_run(Algo::V1, 6000);
    assert!(
        learned > LEARNED && learned > random + 600.0,
        "learned {learned} vs random {random}"
    );
}

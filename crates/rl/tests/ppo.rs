//! PPO: Pendulum learns (the known-answer check), a resumed run is the uninterrupted one bit
//! for bit, the run is the same for any thread count, the policy file acts as the trained
//! policy, GAE against a hand computation, and the config's refusals.

use lunar_env::{Env, JumpEnv, JumpSettings, Pendulum, ResetSettings};
use lunar_rl::evaluate::{EVAL_MAX_STEPS, eval_episodes};
use lunar_rl::rng::Rng;
use lunar_rl::rollout::Rollout;
use lunar_rl::{
    FnFactory, PendulumTasks, PpoRunner, TaskPolicy, TrainConfig, Trainer, load_policy, train,
};
use std::path::Path;

/// `assets/train/ppo_pendulum.toml` with `steps` steps.
fn pendulum_config(steps: u64) -> TrainConfig {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/train/ppo_pendulum.toml");
    let mut cfg = TrainConfig::load(&path).unwrap();
    cfg.total_steps = steps;
    cfg
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-ppo-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn quiet(_: &lunar_rl::Progress) {}

#[test]
fn ppo_solves_pendulum_within_300k_steps() {
    // the book's figure: −156.6 on seed 0; SB3 PPO with these settings is in results/bench
    let cfg = pendulum_config(300_000);
    let dir = tmp("pendulum");
    train(&cfg, &PendulumTasks::single(), &dir, false, &mut quiet).unwrap();
    let policy = load_policy(&dir).unwrap();
    let TaskPolicy::Ppo(p) = &policy.actors[0] else {
        panic!("a PPO run loads a PPO policy")
    };
    let mut envs: Vec<Box<dyn Env>> = (0..2).map(|_| Box::new(Pendulum::new()) as _).collect();
    let r = eval_episodes(p, &mut envs, 10, EVAL_MAX_STEPS).unwrap();
    let mean = r.iter().sum::<f64>() / r.len() as f64;
    eprintln!("PPO Pendulum, 300k steps: {mean:.1}");
    assert!(mean >= -200.0, "mean return {mean}");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn read(dir: &Path, f: &str) -> Vec<u8> {
    std::fs::read(dir.join(f)).unwrap()
}

#[test]
fn resumed_ppo_run_is_bit_identical() {
    let mut cfg = pendulum_config(24_576);
    cfg.checkpoint_every = 4096;
    cfg.eval_every = 8192;
    cfg.eval_episodes = 3;
    let (full, half) = (tmp("full"), tmp("half"));
    train(&cfg, &PendulumTasks::single(), &full, false, &mut quiet).unwrap();
    let first = TrainConfig {
        total_steps: 10_000, // stops at the iteration boundary 10240, mid-episode
        ..cfg.clone()
    };
    train(&first, &PendulumTasks::single(), &half, false, &mut quiet).unwrap();
    train(&cfg, &PendulumTasks::single(), &half, true, &mut quiet).unwrap();
    for f in ["log.csv", "checkpoint.bin", "policy.safetensors"] {
        assert!(read(&full, f) == read(&half, f), "{f} differs after resume");
    }
    for d in [full, half] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

/// The plane task with short episodes and reset noise: autoresets and truncations inside a
/// few rollouts.
fn short_plane_factory() -> FnFactory<impl Fn(usize) -> Result<Box<dyn Env>, lunar_env::EnvError>> {
    FnFactory {
        tasks: 2,
        make: |k| {
            let mut s = JumpSettings {
                time_limit: 0.6,
                reset: ResetSettings {
                    joint_noise: 0.02,
                    ..ResetSettings::default()
                },
                ..JumpSettings::default()
            };
            if k == 1 {
                s.task = lunar_env::Task::Platform;
            }
            Ok(Box::new(JumpEnv::new(s)?) as Box<dyn Env>)
        },
    }
}

fn plane_ppo_config() -> TrainConfig {
    let mut cfg = pendulum_config(2 * 4 * 16 * 3);
    cfg.task = "both".into();
    cfg.num_envs = 4;
    cfg.ppo.rollout_steps = 16;
    cfg.ppo.minibatches = 2;
    cfg.ppo.epochs = 2;
    cfg.hidden = vec![32, 32];
    cfg.eval_every = 128;
    cfg.eval_episodes = 3;
    cfg
}

#[test]
fn ppo_run_is_the_same_for_any_thread_count() {
    let cfg = plane_ppo_config();
    let mut logs = Vec::new();
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let dir = tmp(&format!("threads{threads}"));
        pool.install(|| train(&cfg, &short_plane_factory(), &dir, false, &mut quiet))
            .unwrap();
        logs.push((read(&dir, "log.csv"), read(&dir, "checkpoint.bin")));
        std::fs::remove_dir_all(&dir).unwrap();
    }
    let log = String::from_utf8(logs[0].0.clone()).unwrap();
    assert!(
        log.contains("charts/episode_return"),
        "episodes ended: {log}"
    );
    assert!(log.contains("charts/eval_return"));
    assert!(logs[0] == logs[1], "1 thread vs 2 threads");
}

#[test]
fn shared_critic_is_one_network_and_per_task_critics_are_two() {
    let mut cfg = plane_ppo_config();
    let r = PpoRunner::new(&cfg, &short_plane_factory()).unwrap();
    assert_eq!(r.ppo.critics.len(), 1);
    assert_eq!(
        r.ppo.critics[0].input_dim(),
        lunar_env::OBS_DIM + 2,
        "obs + task one-hot"
    );
    cfg.ppo.shared_critic = false;
    let r = PpoRunner::new(&cfg, &short_plane_factory()).unwrap();
    assert_eq!(r.ppo.critics.len(), 2);
    assert_eq!(r.ppo.critics[0].input_dim(), lunar_env::OBS_DIM);
}

#[test]
fn policy_file_acts_as_the_trained_policy() {
    let cfg = plane_ppo_config();
    let dir = tmp("policy");
    let mut runner = PpoRunner::new(&cfg, &short_plane_factory()).unwrap();
    runner.iterate().unwrap();
    runner.iterate().unwrap();
    lunar_rl::ppo_policy_file::write_ppo_policy(
        &dir.join("p.safetensors"),
        &runner.ppo.policies,
        &cfg,
        &["plane", "platform"],
        runner.step,
    )
    .ok();
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("policy.safetensors");
    lunar_rl::ppo_policy_file::write_ppo_policy(
        &path,
        &runner.ppo.policies,
        &cfg,
        &["plane", "platform"],
        runner.step,
    )
    .unwrap();
    let mut loaded = lunar_rl::load_policy_from(&path).unwrap();
    assert_eq!(loaded.trained_steps, runner.step);
    let mut rng = Rng::new(5);
    let mut obs = vec![0.0f32; lunar_env::OBS_DIM];
    let (mut a, mut b) = (vec![0.0f32; 12], vec![0.0f32; 12]);
    for k in 0..2 {
        let p = &runner.ppo.policies[k];
        let mut s = p.scratch(1);
        for _ in 0..20 {
            rng.fill_normal(&mut obs);
            p.act_mean(&mut s, &obs, &mut a);
            loaded.act(k, &obs, &mut b);
            assert_eq!(a, b, "task {k}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn gae_matches_a_hand_computation() {
    // two envs, three steps; env 0's episode ends at t = 1
    let mut r = Rollout::new(3, 2, 1, 1);
    r.reward = vec![1.0, 0.5, 2.0, 0.0, -1.0, 1.0];
    r.value = vec![0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
    r.done = vec![0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    r.last_value = vec![0.7, 0.8];
    let (g, l) = (0.9f32, 0.8f32);
    r.compute_advantages(g, l);
    // env 0: t2 = −1 + 0.9·0.7 − 0.5; t1 ends: 2 − 0.3; t0 = 1 + 0.9·0.3 − 0.1 + 0.72·A1
    let a02 = -1.0 + g * 0.7 - 0.5;
    let a01 = 2.0 - 0.3;
    let a00 = 1.0 + g * 0.3 - 0.1 + g * l * a01;
    // env 1: no end
    let a12 = 1.0 + g * 0.8 - 0.6;
    let a11 = 0.0 + g * 0.6 - 0.4 + g * l * a12;
    let a10 = 0.5 + g * 0.4 - 0.2 + g * l * a11;
    let want = [a00, a10, a01, a11, a02, a12];
    for (s, w) in want.iter().enumerate() {
        assert!(
            (r.adv[s] - w).abs() < 1e-6,
            "sample {s}: {} vs {w}",
            r.adv[s]
        );
        assert!((r.ret[s] - (w + r.value[s])).abs() < 1e-6);
    }
}

#[test]
fn ppo_config_refusals_name_the_field() {
    let base = pendulum_config(1000);
    let cases: [(&str, TrainConfig); 5] = [
        (
            "num_envs",
            TrainConfig {
                num_envs: 0,
                ..base.clone()
            },
        ),
        ("ppo.clip", {
            let mut c = base.clone();
            c.ppo.clip = 0.0;
            c
        }),
        ("ppo.rollout_steps", {
            let mut c = base.clone();
            c.ppo.rollout_steps = 0;
            c
        }),
        ("ppo.minibatches", {
            let mut c = base.clone();
            c.ppo.minibatches = 1_000_000;
            c
        }),
        ("ppo.gae_lambda", {
            let mut c = base.clone();
            c.ppo.gae_lambda = 1.5;
            c
        }),
    ];
    for (field, cfg) in cases {
        let err = cfg.validate().unwrap_err().to_string();
        assert!(err.contains(field), "{field}: {err}");
    }
    // a SAC trainer refuses a PPO config instead of building the wrong learner
    assert!(Trainer::new(&base, &PendulumTasks::single()).is_err());
}

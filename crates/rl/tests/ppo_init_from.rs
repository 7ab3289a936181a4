//! `init_from`: a PPO run that starts from another run's learner acts as that run's policy
//! before its first update, resumes bit for bit, and refuses a source it cannot load (the
//! error names `init_from`, and no run directory is made).

use lunar_rl::rng::Rng;
use lunar_rl::{PendulumTasks, PpoRunner, TrainConfig, checkpoint, load_policy_from, train};
use std::path::{Path, PathBuf};

/// `assets/train/ppo_pendulum.toml` with `steps` steps.
fn pendulum_config(steps: u64) -> TrainConfig {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/train/ppo_pendulum.toml");
    let mut cfg = TrainConfig::load(&path).unwrap();
    cfg.total_steps = steps;
    cfg.eval_every = 0;
    cfg
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-init-from-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn quiet(_: &lunar_rl::Progress) {}

/// A trained source run (8192 steps) in a fresh directory.
fn source(name: &str) -> PathBuf {
    let dir = tmp(name);
    train(
        &pendulum_config(8192),
        &PendulumTasks::single(),
        &dir,
        false,
        &mut quiet,
    )
    .unwrap();
    dir
}

fn warm_config(src: &Path, steps: u64) -> TrainConfig {
    TrainConfig {
        seed: 7,
        init_from: Some(src.display().to_string()),
        ..pendulum_config(steps)
    }
}

#[test]
fn warm_started_run_acts_as_its_source_before_the_first_update() {
    let src = source("acts");
    let cfg = warm_config(&src, 4096);
    let fresh = PpoRunner::new(&cfg, &PendulumTasks::single()).unwrap();
    let mut warm = PpoRunner::new(&cfg, &PendulumTasks::single()).unwrap();
    let path = src.join("checkpoint.bin");
    warm.warm_start(&checkpoint::load_file(&path).unwrap(), &path)
        .unwrap();
    assert_eq!(warm.step, 0, "the step count starts fresh");
    let mut trained = load_policy_from(&src.join("policy.safetensors")).unwrap();
    let mut rng = Rng::new(3);
    let mut obs = vec![0.0f32; 3];
    let (mut a, mut b, mut c) = (vec![0.0f32; 1], vec![0.0f32; 1], vec![0.0f32; 1]);
    let mut differs_from_fresh = false;
    for _ in 0..50 {
        rng.fill_normal(&mut obs);
        let p = &warm.ppo.policies[0];
        p.act_mean(&mut p.scratch(1), &obs, &mut a);
        trained.act(0, &obs, &mut b);
        assert_eq!(a, b, "the warm learner is the source's last policy");
        let q = &fresh.ppo.policies[0];
        q.act_mean(&mut q.scratch(1), &obs, &mut c);
        differs_from_fresh |= a != c;
    }
    assert!(differs_from_fresh, "a fresh learner acts otherwise");
    // and the whole run trains from there
    let out = tmp("acts-out");
    train(&cfg, &PendulumTasks::single(), &out, false, &mut quiet).unwrap();
    let saved = TrainConfig::load(&out.join("config.toml")).unwrap();
    assert_eq!(
        saved.init_from, cfg.init_from,
        "the run's config names its source"
    );
    for d in [src, out] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn resumed_warm_started_run_is_bit_identical() {
    let src = source("resume");
    let mut cfg = warm_config(&src, 12_288);
    cfg.checkpoint_every = 4096;
    let (full, half) = (tmp("resume-full"), tmp("resume-half"));
    train(&cfg, &PendulumTasks::single(), &full, false, &mut quiet).unwrap();
    let first = TrainConfig {
        total_steps: 6000,
        ..cfg.clone()
    };
    train(&first, &PendulumTasks::single(), &half, false, &mut quiet).unwrap();
    train(&cfg, &PendulumTasks::single(), &half, true, &mut quiet).unwrap();
    for f in ["log.csv", "checkpoint.bin", "policy.safetensors"] {
        let (a, b) = (
            std::fs::read(full.join(f)).unwrap(),
            std::fs::read(half.join(f)).unwrap(),
        );
        assert!(a == b, "{f} differs after resume");
    }
    for d in [src, full, half] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn init_from_refusals_name_the_field_and_make_no_run() {
    let src = source("refuse");
    let other_net = TrainConfig {
        hidden: vec![32, 32],
        ..warm_config(&src, 4096)
    };
    let missing = warm_config(&src.join("no-such-run"), 4096);
    for (what, cfg) in [("hidden", other_net), ("no-such-run", missing)] {
        let out = tmp("refuse-out");
        let err = train(&cfg, &PendulumTasks::single(), &out, false, &mut quiet)
            .unwrap_err()
            .to_string();
        assert!(err.contains(what), "{what}: {err}");
        if what == "hidden" {
            assert!(err.contains("init_from"), "{err}");
        }
        assert!(!out.exists(), "{what}: no run directory is made");
    }
    let sac = TrainConfig {
        algo: lunar_rl::Algo::V1,
        ..warm_config(&src, 4096)
    };
    let err = sac.validate().unwrap_err().to_string();
    assert!(err.contains("init_from"), "{err}");
    std::fs::remove_dir_all(src).unwrap();
}

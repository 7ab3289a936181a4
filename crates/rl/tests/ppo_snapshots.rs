//! `snapshot_every` (PPO): the run writes its policy at every multiple of the interval it
//! crosses, under `policies/policy-<step>.safetensors`; the snapshots change nothing in the
//! training (the last policy equals an unsnapshotted run's byte for byte), a resumed run writes
//! the same snapshots as an uninterrupted one, and a SAC config with the key is refused by name.

use lunar_rl::rng::Rng;
use lunar_rl::{
    Algo, PendulumTasks, SNAPSHOT_DIR, TrainConfig, load_policy_from, snapshot_path, train,
};
use std::path::{Path, PathBuf};

/// The two policy files act alike, bit for bit, on 50 random observations (their metadata,
/// e.g. the config's `total_steps`, may differ).
fn assert_same_actions(a: &Path, b: &Path) {
    let (mut pa, mut pb) = (load_policy_from(a).unwrap(), load_policy_from(b).unwrap());
    assert_eq!(pa.trained_steps, pb.trained_steps);
    let mut rng = Rng::new(5);
    let mut obs = vec![0.0f32; 3];
    let (mut x, mut y) = (vec![0.0f32; 1], vec![0.0f32; 1]);
    for _ in 0..50 {
        rng.fill_normal(&mut obs);
        pa.act(0, &obs, &mut x);
        pb.act(0, &obs, &mut y);
        assert_eq!(x, y, "{} vs {}", a.display(), b.display());
    }
}

fn pendulum_config(steps: u64, snapshot_every: u64) -> TrainConfig {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/train/ppo_pendulum.toml");
    let mut cfg = TrainConfig::load(&path).unwrap();
    cfg.total_steps = steps;
    cfg.eval_every = 0;
    cfg.snapshot_every = snapshot_every;
    cfg
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-snapshots-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn quiet(_: &lunar_rl::Progress) {}

/// Trains (or with `resume`, continues) the Pendulum run `cfg` in `dir`.
fn train_to(cfg: &TrainConfig, dir: &Path, resume: bool) {
    train(cfg, &PendulumTasks::single(), dir, resume, &mut quiet).unwrap();
}

/// The snapshot files of a run, sorted by name.
fn snapshots(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir.join(SNAPSHOT_DIR))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    v.sort();
    v
}

#[test]
fn snapshots_are_written_at_each_interval_and_change_nothing() {
    let cfg = pendulum_config(8192, 3000);
    let batch = cfg.num_envs as u64 * cfg.ppo.rollout_steps as u64;
    let out = tmp("every");
    train_to(&cfg, &out, false);
    let files = snapshots(&out);
    // The first step at or past each multiple of 3000 that a batch ends on.
    let want: Vec<u64> = (1..=8192u64 / 3000)
        .map(|k| (k * 3000u64).div_ceil(batch) * batch)
        .collect();
    assert_eq!(files.len(), want.len(), "{files:?}");
    for (f, step) in files.iter().zip(&want) {
        assert_eq!(f, &snapshot_path(&out, *step));
        let p = load_policy_from(f).unwrap();
        assert_eq!(p.trained_steps, *step, "{}", f.display());
    }
    let plain = tmp("plain");
    train_to(&pendulum_config(8192, 0), &plain, false);
    assert!(!plain.join(SNAPSHOT_DIR).exists(), "off by default");
    // Snapshots change nothing in the training, and the one at 6144 steps is what a
    // 6144-step run ends with.
    assert_same_actions(
        &out.join("policy.safetensors"),
        &plain.join("policy.safetensors"),
    );
    let short = tmp("short");
    train_to(&pendulum_config(6144, 0), &short, false);
    assert_same_actions(&files[1], &short.join("policy.safetensors"));
}

#[test]
fn a_resumed_run_writes_the_same_snapshots() {
    let whole = tmp("whole");
    train_to(&pendulum_config(8192, 2048), &whole, false);
    let split = tmp("split");
    train_to(&pendulum_config(4096, 2048), &split, false);
    train_to(&pendulum_config(8192, 2048), &split, true);
    let (a, b) = (snapshots(&whole), snapshots(&split));
    assert_eq!(a.len(), 4);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.file_name(), y.file_name());
        assert_same_actions(x, y);
    }
}

#[test]
fn sac_refuses_snapshot_every_by_name() {
    let cfg = TrainConfig {
        algo: Algo::V1,
        snapshot_every: 1000,
        ..TrainConfig::default()
    };
    let err = cfg.validate().unwrap_err().to_string();
    assert!(err.contains("snapshot_every"), "{err}");
}

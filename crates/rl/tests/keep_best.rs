//! `keep_best`: `policy_best.safetensors` holds the actors of the best evaluations in the log —
//! on the mean over the tasks, every actor from one evaluation; per task, each actor from its
//! own task's best — bit for bit the actors a run stopped at that step ends with; a resumed run
//! keeps the same; and the settings that cannot select are refused.

use lunar_rl::train::LOG_FILE;
use lunar_rl::{
    BEST_POLICY_FILE, POLICY_FILE, PendulumTasks, RlError, TrainConfig, load_policy_from,
    read_policy, train,
};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-rl-best-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Two Pendulum tasks (Earth and lunar gravity), an evaluation every 400 steps.
fn config(per_task: bool, steps: u64) -> TrainConfig {
    TrainConfig {
        task: "pendulum".into(),
        seed: 5,
        total_steps: steps,
        learning_starts: 300,
        hidden: vec![32, 32],
        batch_size: 64,
        buffer_size: 5000,
        eval_every: 400,
        eval_episodes: 2,
        log_every: 100,
        checkpoint_every: 0,
        keep_best: true,
        keep_best_per_task: per_task,
        ..TrainConfig::default()
    }
}

fn tasks() -> PendulumTasks {
    PendulumTasks {
        gravities: vec![10.0, 1.62],
    }
}

fn run(cfg: &TrainConfig, dir: &Path, resume: bool) -> Result<(), RlError> {
    train(cfg, &tasks(), dir, resume, &mut |_| {}).map(|_| ())
}

/// A fresh run of `cfg` in `dir` stopped at `steps` (to be resumed).
fn run_until(cfg: &TrainConfig, dir: &Path, steps: u64) {
    let cut = TrainConfig {
        total_steps: steps,
        ..cfg.clone()
    };
    run(&cut, dir, false).unwrap();
}

/// `charts/eval_return` of the log: per step, one value per task.
fn evals(dir: &Path) -> BTreeMap<u64, Vec<f64>> {
    let text = std::fs::read_to_string(dir.join(LOG_FILE)).unwrap();
    let mut out: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f[2] == "charts/eval_return" {
            out.entry(f[0].parse().unwrap())
                .or_default()
                .push(f[3].parse().unwrap());
        }
    }
    out
}

/// The first step at which `score` of an evaluation is highest.
fn argmax(evals: &BTreeMap<u64, Vec<f64>>, score: impl Fn(&[f64]) -> f64) -> u64 {
    let mut best: Option<(u64, f64)> = None;
    for (&step, v) in evals {
        if best.is_none_or(|(_, b)| score(v) > b) {
            best = Some((step, score(v)));
        }
    }
    best.unwrap().0
}

/// Task `k`'s actor parameters in a policy file.
fn actor(path: &Path, k: usize) -> Vec<f32> {
    read_policy(path).unwrap().actors[k].params.clone()
}

/// The last actor of task `k` in the same run stopped at `step`.
fn actor_at(per_task: bool, step: u64, k: usize) -> Vec<f32> {
    let dir = tmp(&format!("at-{per_task}-{step}"));
    run(&config(per_task, step), &dir, false).unwrap();
    actor(&dir.join(POLICY_FILE), k)
}

#[test]
fn keep_best_per_task_keeps_each_tasks_own_best_evaluation() {
    let dir = tmp("per-task");
    run(&config(true, 4000), &dir, false).unwrap();
    let evals = evals(&dir);
    let want: Vec<u64> = (0..2).map(|k| argmax(&evals, |v| v[k])).collect();
    assert_ne!(
        want[0], want[1],
        "the two tasks' best evaluations fall at different steps (else this shows nothing)"
    );
    let best = read_policy(&dir.join(BEST_POLICY_FILE)).unwrap();
    assert_eq!(best.task_steps, want);
    assert_eq!(best.trained_steps, want[0].max(want[1]));
    let policy = load_policy_from(&dir.join(BEST_POLICY_FILE)).unwrap();
    assert_eq!(policy.task_steps, want, "what eval reports per task");
    for (k, &step) in want.iter().enumerate() {
        assert_eq!(best.actors[k].params, actor_at(true, step, k), "task {k}");
    }
}

#[test]
fn keep_best_on_the_mean_keeps_every_actor_from_one_evaluation() {
    let dir = tmp("mean");
    run(&config(false, 4000), &dir, false).unwrap();
    let step = argmax(&evals(&dir), |v| (v[0] + v[1]) / 2.0);
    let best = read_policy(&dir.join(BEST_POLICY_FILE)).unwrap();
    assert_eq!((best.trained_steps, best.task_steps), (step, vec![step; 2]));
    for k in 0..2 {
        assert_eq!(best.actors[k].params, actor_at(false, step, k), "task {k}");
    }
}

#[test]
fn resumed_keep_best_per_task_keeps_the_same_actors() {
    let (whole, cut) = (tmp("whole"), tmp("cut"));
    run(&config(true, 4000), &whole, false).unwrap();
    let cfg = TrainConfig {
        checkpoint_every: 500,
        ..config(true, 4000)
    };
    run_until(&cfg, &cut, 2300);
    run(&cfg, &cut, true).unwrap();
    let (a, b) = (
        read_policy(&whole.join(BEST_POLICY_FILE)).unwrap(),
        read_policy(&cut.join(BEST_POLICY_FILE)).unwrap(),
    );
    assert_eq!(a.task_steps, b.task_steps);
    for k in 0..2 {
        assert_eq!(a.actors[k].params, b.actors[k].params, "task {k}");
    }
}

#[test]
fn resumed_keep_best_per_task_without_its_file_is_an_error_naming_it() {
    let dir = tmp("lost");
    let cfg = TrainConfig {
        checkpoint_every: 500,
        ..config(true, 2000)
    };
    run_until(&cfg, &dir, 1000);
    std::fs::remove_file(dir.join(BEST_POLICY_FILE)).unwrap();
    let log = std::fs::read(dir.join(LOG_FILE)).unwrap();
    let err = run(&cfg, &dir, true).unwrap_err().to_string();
    assert!(err.contains(BEST_POLICY_FILE), "{err}");
    assert_eq!(
        std::fs::read(dir.join(LOG_FILE)).unwrap(),
        log,
        "state unchanged"
    );
}

#[test]
fn keep_best_settings_that_cannot_select_are_refused() {
    let field = |cfg: TrainConfig| match cfg.validate() {
        Err(RlError::Config { field, .. }) => field,
        other => panic!("expected a config error, got {other:?}"),
    };
    let cfg = config(true, 1000);
    let no_keep = TrainConfig {
        keep_best: false,
        ..cfg.clone()
    };
    assert_eq!(field(no_keep), "keep_best_per_task");
    let no_eval = TrainConfig {
        eval_every: 0,
        ..cfg
    };
    assert_eq!(field(no_eval), "keep_best");
}

//! Training runs on disk: bit-identical logs for the same seed, bit-identical resume,
//! corrupt / missing checkpoints, save → load → identical actions, size mismatches, and
//! multitask experience sharing (Algorithm 2).

use lunar_env::{Env, EnvError, Pendulum, Transition};
use lunar_rl::train::{CHECKPOINT_FILE, LOG_FILE};
use lunar_rl::{
    Algo, FnFactory, MultitaskConfig, PendulumTasks, RlError, TrainConfig, Trainer, evaluate,
    load_policy, train,
};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-rl-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn small(algo: Algo, seed: u64, steps: u64) -> TrainConfig {
    TrainConfig {
        algo,
        seed,
        total_steps: steps,
        learning_starts: 300,
        hidden: vec![32, 32],
        batch_size: 64,
        buffer_size: 5000,
        eval_every: 500,
        eval_episodes: 2,
        log_every: 100,
        checkpoint_every: 0,
        ..TrainConfig::default()
    }
}

fn run(cfg: &TrainConfig, dir: &Path, resume: bool) -> Result<lunar_rl::TrainSummary, RlError> {
    train(cfg, &PendulumTasks::single(), dir, resume, &mut |_| {})
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap()
}

#[test]
fn same_seed_gives_bit_identical_logs_and_checkpoints() {
    for algo in [Algo::V1, Algo::V2] {
        let (a, b, c) = (
            tmp(&format!("same-a-{algo:?}")),
            tmp(&format!("same-b-{algo:?}")),
            tmp(&format!("same-c-{algo:?}")),
        );
        run(&small(algo, 4, 1000), &a, false).unwrap();
        run(&small(algo, 4, 1000), &b, false).unwrap();
        run(&small(algo, 5, 1000), &c, false).unwrap();
        let log = String::from_utf8(read(&a.join(LOG_FILE))).unwrap();
        assert!(log.starts_with("step,task,key,value\n"));
        for key in [
            "charts/episode_return",
            "losses/q0",
            "losses/actor",
            "charts/eval_return",
        ] {
            assert!(log.contains(key), "{key} missing from the log");
        }
        assert_eq!(read(&a.join(LOG_FILE)), read(&b.join(LOG_FILE)));
        assert_eq!(
            read(&a.join(CHECKPOINT_FILE)),
            read(&b.join(CHECKPOINT_FILE))
        );
        assert_ne!(read(&a.join(LOG_FILE)), read(&c.join(LOG_FILE)));
        for d in [a, b, c] {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

#[test]
fn resume_continues_bit_identically() {
    for algo in [Algo::V1, Algo::V2] {
        let straight = tmp(&format!("straight-{algo:?}"));
        let split = tmp(&format!("split-{algo:?}"));
        let mut cfg = small(algo, 9, 1500);
        cfg.checkpoint_every = 250;
        run(&cfg, &straight, false).unwrap();
        // stop at 730 steps: mid-episode (episodes are 200 steps), after learning started
        let first = TrainConfig {
            total_steps: 730,
            ..cfg.clone()
        };
        run(&first, &split, false).unwrap();
        // a second fresh run into the same directory is refused and touches nothing
        let before = read(&split.join(CHECKPOINT_FILE));
        assert!(matches!(
            run(&first, &split, false),
            Err(RlError::RunExists(_))
        ));
        assert_eq!(read(&split.join(CHECKPOINT_FILE)), before);
        // resuming with a changed setting other than total_steps is refused
        let changed = TrainConfig {
            gamma: 0.95,
            ..cfg.clone()
        };
        match run(&changed, &split, true) {
            Err(RlError::ResumeConfigMismatch { field, .. }) => assert_eq!(field, "gamma"),
            other => panic!("{other:?}"),
        }
        let s = run(&cfg, &split, true).unwrap();
        assert_eq!(s.steps, 1500);
        assert_eq!(read(&straight.join(LOG_FILE)), read(&split.join(LOG_FILE)));
        assert_eq!(
            read(&straight.join(CHECKPOINT_FILE)),
            read(&split.join(CHECKPOINT_FILE))
        );
        for d in [straight, split] {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

#[test]
fn missing_and_corrupt_checkpoints_are_errors_and_nothing_is_overwritten() {
    let dir = tmp("corrupt");
    let cfg = small(Algo::V2, 1, 400);
    // missing: resume into an empty place
    assert!(matches!(
        run(&cfg, &dir, true),
        Err(RlError::MissingCheckpoint(_))
    ));
    assert!(!dir.exists(), "a failed resume created the run directory");
    assert!(matches!(
        load_policy(&dir),
        Err(RlError::MissingCheckpoint(_))
    ));

    run(&cfg, &dir, false).unwrap();
    let ck = dir.join(CHECKPOINT_FILE);
    let good = read(&ck);
    let log = read(&dir.join(LOG_FILE));
    let bigger = TrainConfig {
        total_steps: 800,
        ..cfg.clone()
    };
    let corruptions: Vec<(&str, Vec<u8>)> = vec![
        ("flipped payload byte", {
            let mut b = good.clone();
            let n = b.len();
            b[n / 2] ^= 0x40;
            b
        }),
        ("truncated", good[..good.len() - 17].to_vec()),
        ("bad magic", {
            let mut b = good.clone();
            b[0] = b'X';
            b
        }),
        ("empty", vec![]),
    ];
    for (what, bytes) in corruptions {
        std::fs::write(&ck, &bytes).unwrap();
        let e = run(&bigger, &dir, true);
        assert!(
            matches!(e, Err(RlError::CorruptCheckpoint { .. })),
            "{what}: {e:?}"
        );
        assert!(
            matches!(load_policy(&dir), Err(RlError::CorruptCheckpoint { .. })),
            "{what}"
        );
        assert!(matches!(
            evaluate(&dir, 1, &PendulumTasks::single()),
            Err(RlError::CorruptCheckpoint { .. })
        ));
        assert_eq!(read(&ck), bytes, "{what}: checkpoint was overwritten");
        assert_eq!(read(&dir.join(LOG_FILE)), log, "{what}: log was touched");
    }
    std::fs::write(&ck, &good).unwrap();
    run(&bigger, &dir, true).unwrap();
    let _ = std::fs::remove_dir_all(dir);
}

/// Pendulum with a padded observation (4 values), to make size mismatches.
struct Padded(Pendulum);

impl Env for Padded {
    fn name(&self) -> &'static str {
        "padded"
    }
    fn obs_dim(&self) -> usize {
        4
    }
    fn act_dim(&self) -> usize {
        1
    }
    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        obs[3] = 0.0;
        self.0.reset(seed, &mut obs[..3])
    }
    fn step(&mut self, action: &[f32], obs: &mut [f32]) -> Result<Transition, EnvError> {
        obs[3] = 0.0;
        self.0.step(action, &mut obs[..3])
    }
}

#[test]
fn saved_policy_acts_like_the_trained_one_and_sizes_are_checked() {
    let dir = tmp("policy");
    let cfg = small(Algo::V1, 2, 600);
    run(&cfg, &dir, false).unwrap();
    // the same run in memory
    let mut tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
    while tr.step < cfg.total_steps {
        tr.step_once().unwrap();
    }
    let mut policy = load_policy(&dir).unwrap();
    assert_eq!(
        (policy.obs_dim(), policy.act_dim(), policy.trained_steps),
        (3, 1, 600)
    );
    let mut rng = lunar_rl::Rng::new(0);
    for i in 0..20 {
        let obs = [
            (i as f32 * 0.3).cos(),
            (i as f32 * 0.3).sin(),
            i as f32 * 0.2 - 2.0,
        ];
        let (mut a, mut b) = ([0.0f32], [0.0f32]);
        policy.act(0, &obs, &mut a);
        tr.agents[0].act(&obs, &mut rng, true, &mut b);
        assert_eq!(a[0].to_bits(), b[0].to_bits());
    }
    let e1 = evaluate(&dir, 3, &PendulumTasks::single()).unwrap();
    let e2 = evaluate(&dir, 3, &PendulumTasks::single()).unwrap();
    assert_eq!(e1.tasks[0].returns, e2.tasks[0].returns);
    assert_eq!(e1.tasks[0].returns.len(), 3);

    let padded = FnFactory {
        tasks: 1,
        make: |_| Ok(Box::new(Padded(Pendulum::new())) as Box<dyn Env>),
    };
    match evaluate(&dir, 1, &padded) {
        Err(RlError::DimMismatch {
            what,
            expected,
            got,
            ..
        }) => {
            assert_eq!((what, expected, got), ("observation", 3, 4))
        }
        other => panic!("{other:?}"),
    }
    // resuming the run on a task of another size is refused, nothing overwritten
    let before = read(&dir.join(CHECKPOINT_FILE));
    let bigger = TrainConfig {
        total_steps: 900,
        ..cfg.clone()
    };
    let e = train(&bigger, &padded, &dir, true, &mut |_| {});
    assert!(matches!(e, Err(RlError::DimMismatch { .. })), "{e:?}");
    assert_eq!(read(&dir.join(CHECKPOINT_FILE)), before);
    // tasks of different sizes in one run are refused
    let mixed = FnFactory {
        tasks: 2,
        make: |k| {
            if k == 0 {
                Ok(Box::new(Pendulum::new()) as Box<dyn Env>)
            } else {
                Ok(Box::new(Padded(Pendulum::new())) as Box<dyn Env>)
            }
        },
    };
    assert!(matches!(
        Trainer::new(&cfg, &mixed),
        Err(RlError::DimMismatch { task: 1, .. })
    ));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn multitask_updates_only_the_current_task_and_switches_every_r_episodes() {
    for shared in [true, false] {
        let cfg = TrainConfig {
            multitask: MultitaskConfig {
                switch_every_episodes: 2,
                shared_buffer: shared,
            },
            eval_every: 0,
            ..small(Algo::V2, 3, 2000)
        };
        let tasks = PendulumTasks {
            gravities: vec![10.0, 1.62],
        };
        let mut tr = Trainer::new(&cfg, &tasks).unwrap();
        assert_eq!(tr.buffers.len(), if shared { 1 } else { 2 });
        let mut episode_tasks = Vec::new();
        while tr.step < cfg.total_steps {
            let task = tr.task;
            let before: Vec<Vec<u8>> = tr.agents.iter().map(|a| a.state_bytes()).collect();
            // agent `task` learns once past learning_starts with a batch in the buffer it uses
            let used = if shared { 0 } else { task };
            let learning =
                tr.step >= cfg.learning_starts && tr.buffers[used].len() + 1 >= cfg.batch_size;
            if tr.step_once().unwrap() {
                episode_tasks.push(task);
            }
            for (k, b) in before.iter().enumerate() {
                let changed = tr.agents[k].state_bytes() != *b;
                if k == task && learning {
                    assert!(
                        changed,
                        "task {k}'s networks did not learn at step {}",
                        tr.step
                    );
                } else {
                    assert!(
                        !changed,
                        "task {k}'s networks changed while task {task} ran (step {})",
                        tr.step
                    );
                }
            }
        }
        // 10 episodes of 200 steps: tasks 0, 0, 1, 1, 0, 0, ...
        assert_eq!(episode_tasks, vec![0, 0, 1, 1, 0, 0, 1, 1, 0, 0]);
        // each transition carries its task id; one buffer holds both tasks, or each its own
        let ids =
            |b: &lunar_rl::ReplayBuffer| (0..b.len()).map(|i| b.task_at(i)).collect::<Vec<_>>();
        if shared {
            let v = ids(&tr.buffers[0]);
            assert_eq!(v.len(), 2000);
            assert_eq!(v.iter().filter(|&&t| t == 1).count(), 800);
        } else {
            assert!(ids(&tr.buffers[0]).iter().all(|&t| t == 0));
            assert!(ids(&tr.buffers[1]).iter().all(|&t| t == 1));
            assert_eq!((tr.buffers[0].len(), tr.buffers[1].len()), (1200, 800));
        }
    }
}

/// Regression: a run continued with `--resume` to more steps kept the first `total_steps` in
/// its `config.toml`, so the directory misstated what was trained.
#[test]
fn resumed_run_with_more_steps_records_its_new_total() {
    for algo in [Algo::V2, Algo::Ppo] {
        let dir = tmp(&format!("new-total-{algo:?}"));
        let mut cfg = small(algo, 0, 1000);
        if algo == Algo::Ppo {
            cfg.num_envs = 2;
            cfg.ppo.rollout_steps = 64;
            cfg.ppo.minibatches = 2;
        }
        run(&cfg, &dir, false).unwrap();
        let more = TrainConfig {
            total_steps: 2000,
            ..cfg.clone()
        };
        let summary = run(&more, &dir, true).unwrap();
        assert!(summary.steps >= 2000, "{algo:?}: trained {}", summary.steps);
        let saved = TrainConfig::load(&dir.join("config.toml")).unwrap();
        assert_eq!(saved.total_steps, 2000, "{algo:?}");
        assert_eq!(
            TrainConfig {
                total_steps: 1000,
                ..saved
            }
            .to_toml(),
            cfg.to_toml(),
            "{algo:?}: nothing else changes"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

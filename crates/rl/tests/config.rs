//! `TrainConfig::validate` names the culprit; TOML parsing rejects unknown keys.

use lunar_rl::{Algo, RlError, TrainConfig};

fn field_of(c: &TrainConfig) -> String {
    match c.validate() {
        Err(RlError::Config { field, .. }) => field,
        other => panic!("expected a config error, got {other:?}"),
    }
}

#[test]
fn paper_defaults_validate() {
    let c = TrainConfig::default();
    c.validate().unwrap();
    assert_eq!(c.algo, Algo::V1);
    assert_eq!((c.alpha, c.tau, c.gamma, c.lr), (0.005, 0.005, 0.99, 3e-4));
    assert_eq!((c.batch_size, c.hidden.clone()), (256, vec![256, 256]));
    assert_eq!(c.buffer_size, 1_000_000);
}

#[test]
fn each_bad_value_is_named() {
    let d = TrainConfig::default;
    let mut cases: Vec<(TrainConfig, &str)> = vec![
        (
            TrainConfig {
                task: " ".into(),
                ..d()
            },
            "task",
        ),
        (
            TrainConfig {
                total_steps: 0,
                ..d()
            },
            "total_steps",
        ),
        (
            TrainConfig {
                updates_per_step: 0,
                ..d()
            },
            "updates_per_step",
        ),
        (
            TrainConfig {
                batch_size: 0,
                ..d()
            },
            "batch_size",
        ),
        (
            TrainConfig {
                buffer_size: 100,
                ..d()
            },
            "buffer_size",
        ),
        (
            TrainConfig {
                buffer_size: 1 << 40,
                ..d()
            },
            "buffer_size",
        ),
        (
            TrainConfig {
                batch_size: 1 << 20,
                buffer_size: 1 << 21,
                ..d()
            },
            "batch_size",
        ),
        (
            TrainConfig {
                hidden: vec![256, 1 << 20],
                ..d()
            },
            "hidden",
        ),
        (TrainConfig { gamma: 1.0, ..d() }, "gamma"),
        (
            TrainConfig {
                gamma: f64::NAN,
                ..d()
            },
            "gamma",
        ),
        (TrainConfig { tau: 0.0, ..d() }, "tau"),
        (TrainConfig { tau: 1.5, ..d() }, "tau"),
        (TrainConfig { lr: -1e-3, ..d() }, "lr"),
        (
            TrainConfig {
                lr: f64::INFINITY,
                ..d()
            },
            "lr",
        ),
        (
            TrainConfig {
                hidden: vec![],
                ..d()
            },
            "hidden",
        ),
        (
            TrainConfig {
                hidden: vec![256, 0],
                ..d()
            },
            "hidden",
        ),
        (TrainConfig { alpha: -0.1, ..d() }, "alpha"),
        (
            TrainConfig {
                alpha_init: 0.0,
                ..d()
            },
            "alpha_init",
        ),
        (
            TrainConfig {
                target_entropy: Some(f64::NAN),
                ..d()
            },
            "target_entropy",
        ),
        (
            TrainConfig {
                log_std_min: 3.0,
                ..d()
            },
            "log_std_min",
        ),
        (
            TrainConfig {
                reward_scale: 0.0,
                ..d()
            },
            "reward_scale",
        ),
        (
            TrainConfig {
                eval_episodes: 0,
                ..d()
            },
            "eval_episodes",
        ),
        (
            TrainConfig {
                log_every: 0,
                ..d()
            },
            "log_every",
        ),
        (
            TrainConfig {
                multitask: lunar_rl::MultitaskConfig {
                    switch_every_episodes: 0,
                    shared_buffer: true,
                },
                ..d()
            },
            "multitask.switch_every_episodes",
        ),
    ];
    cases.push((
        TrainConfig {
            warmup_action_scale: 1.5,
            ..d()
        },
        "warmup_action_scale",
    ));
    cases.push((
        TrainConfig {
            actor_output_scale: 0.0,
            ..d()
        },
        "actor_output_scale",
    ));
    cases.push((
        TrainConfig {
            actor_init_log_std: Some(5.0),
            ..d()
        },
        "actor_init_log_std",
    ));
    for (c, want) in cases {
        assert_eq!(field_of(&c), want);
        let msg = c.validate().unwrap_err().to_string();
        assert!(msg.contains(want), "{msg}");
    }
}

#[test]
fn toml_round_trip_unknown_keys_and_bad_values() {
    let c = TrainConfig {
        algo: Algo::V2,
        seed: 5,
        hidden: vec![64, 32],
        ..TrainConfig::default()
    };
    let back = TrainConfig::from_toml_str(&c.to_toml()).unwrap();
    assert_eq!(back, c);
    let partial = TrainConfig::from_toml_str("algo = \"v2\"\ntotal_steps = 500\n").unwrap();
    assert_eq!(
        (partial.algo, partial.total_steps, partial.batch_size),
        (Algo::V2, 500, 256)
    );
    match TrainConfig::from_toml_str("gama = 0.9\n") {
        Err(RlError::ConfigParse(m)) => assert!(m.contains("gama"), "{m}"),
        other => panic!("{other:?}"),
    }
    match TrainConfig::from_toml_str("algo = \"v3\"\n") {
        Err(RlError::ConfigParse(m)) => assert!(m.contains("v3"), "{m}"),
        other => panic!("{other:?}"),
    }
    match TrainConfig::from_toml_str("gamma = 1.5\n") {
        Err(RlError::Config { field, .. }) => assert_eq!(field, "gamma"),
        other => panic!("{other:?}"),
    }
    assert!(TrainConfig::load(std::path::Path::new("/nonexistent/x.toml")).is_err());
}

#[test]
fn actor_init_options_shape_the_initial_policy_and_warmup() {
    use lunar_rl::rng::Rng;
    let base = TrainConfig::default();
    let small = TrainConfig {
        actor_output_scale: 0.01,
        actor_init_log_std: Some(-2.0),
        ..TrainConfig::default()
    };
    for algo in [Algo::V1, Algo::V2] {
        let a = lunar_rl::Agent::new(
            &TrainConfig {
                algo,
                ..base.clone()
            },
            5,
            2,
            &mut Rng::new(1),
        )
        .unwrap();
        let b = lunar_rl::Agent::new(
            &TrainConfig {
                algo,
                ..small.clone()
            },
            5,
            2,
            &mut Rng::new(1),
        )
        .unwrap();
        let (pa, pb) = (&a.actor().params, &b.actor().params);
        let n = pa.len();
        // last layer: 256·4 weights then 4 biases (μ0, μ1, log σ0, log σ1)
        let w0 = n - 4 - 256 * 4;
        assert_eq!(pa[..w0], pb[..w0], "hidden layers must be untouched");
        for i in w0..n - 2 {
            assert_eq!(pb[i], pa[i] * 0.01f32);
        }
        assert_eq!(&pb[n - 2..], &[-2.0, -2.0]);
    }
    // zero warm-up: every action before learning_starts is 0
    let cfg = TrainConfig {
        warmup_action_scale: 0.0,
        learning_starts: 300,
        buffer_size: 1000,
        batch_size: 32,
        hidden: vec![16],
        eval_every: 0,
        total_steps: 300,
        ..TrainConfig::default()
    };
    let mut tr = lunar_rl::Trainer::new(&cfg, &lunar_rl::PendulumTasks::single()).unwrap();
    let mut batch = lunar_rl::Batch::new(3, 1, 256);
    while tr.step < 300 {
        tr.step_once().unwrap();
    }
    tr.buffers[0].sample(&mut Rng::new(0), &mut batch);
    assert!(batch.act.iter().all(|&a| a == 0.0));
}

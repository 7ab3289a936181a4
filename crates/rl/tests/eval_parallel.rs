//! Evaluation runs its episodes in parallel: the returns equal the serial episode loop's, for
//! any number of environments and threads.

use lunar_env::{Env, JumpEnv, JumpSettings, ResetSettings};
use lunar_rl::evaluate::{
    EVAL_SEED_BASE, eval_episode_stats, eval_episodes, eval_jump_rows, run_episode,
};
use lunar_rl::rng::Rng;
use lunar_rl::{Agent, TrainConfig};

fn plane() -> Box<dyn Env> {
    Box::new(
        JumpEnv::new(JumpSettings {
            time_limit: 1.0,
            reset: ResetSettings {
                joint_noise: 0.03,
                attitude_noise: 0.03,
                ..ResetSettings::default()
            },
            ..JumpSettings::default()
        })
        .unwrap(),
    )
}

#[test]
fn parallel_evaluation_equals_the_serial_episode_loop() {
    let cfg = TrainConfig {
        hidden: vec![32, 32],
        ..TrainConfig::default()
    };
    let mut agent = Agent::new(
        &cfg,
        lunar_env::OBS_DIM,
        lunar_env::ACT_DIM,
        &mut Rng::new(3),
    )
    .unwrap();
    let episodes = 5;
    // the serial loop, one environment, the agent's own acting
    let mut env = plane();
    let mut dummy = Rng::new(0);
    let serial: Vec<u64> = (0..episodes)
        .map(|i| {
            run_episode(
                env.as_mut(),
                EVAL_SEED_BASE + i,
                10_000,
                &mut |o, a| agent.act(o, &mut dummy, true, a),
                &mut |_, _| false,
            )
            .unwrap()
            .ret
            .to_bits()
        })
        .collect();
    assert!(
        serial.windows(2).any(|w| w[0] != w[1]),
        "the reset noise varies the episodes"
    );
    for (threads, envs) in [(1, 1), (2, 2), (2, 3), (3, 5)] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let mut batch: Vec<Box<dyn Env>> = (0..envs).map(|_| plane()).collect();
        let r = pool
            .install(|| eval_episodes(&agent, &mut batch, episodes, 10_000))
            .unwrap();
        let bits: Vec<u64> = r.iter().map(|x| x.to_bits()).collect();
        assert_eq!(bits, serial, "{threads} threads, {envs} environments");
    }
}

#[test]
fn evaluation_reports_each_episodes_jumps_as_the_env_counts_them() {
    // MPTG alone (a zero action) jumps; the stats equal the environment's own metrics
    let mut env = JumpEnv::new(JumpSettings {
        time_limit: 8.0,
        ..JumpSettings::default()
    })
    .unwrap();
    let end = run_episode(
        &mut env,
        EVAL_SEED_BASE,
        10_000,
        &mut |_, a| a.fill(0.0),
        &mut |_, _| false,
    )
    .unwrap();
    let m = env.metrics();
    assert!(!m.jumps.is_empty(), "the prior jumps within 8 s");
    struct Zero;
    impl lunar_rl::Actor for Zero {
        fn acting(&self) -> lunar_rl::evaluate::ActFn<'_> {
            Box::new(|_, a| a.fill(0.0))
        }
    }
    let mut batch: Vec<Box<dyn Env>> = vec![Box::new(
        JumpEnv::new(JumpSettings {
            time_limit: 8.0,
            ..JumpSettings::default()
        })
        .unwrap(),
    )];
    let eps = eval_episode_stats(&Zero, &mut batch, 1, 10_000).unwrap();
    assert_eq!(eps[0].ret.to_bits(), end.ret.to_bits());
    let s = eps[0].stats.expect("a jump task has stats");
    assert_eq!(s.jumps, m.jumps.len());
    assert_eq!(s.mean_apex.to_bits(), m.apex.mean.to_bits());
    assert_eq!(s.mean_distance.to_bits(), m.distance.mean.to_bits());
    assert_eq!(s.fell, m.fell);
    let rows = eval_jump_rows(&eps);
    let get = |k: &str| rows.iter().find(|(key, _)| *key == k).map(|(_, v)| *v);
    assert_eq!(get("charts/eval_jumps"), Some(m.jumps.len() as f64));
    assert_eq!(get("charts/eval_apex"), Some(m.apex.mean));
    assert_eq!(
        get("charts/eval_fell"),
        Some(if m.fell { 1.0 } else { 0.0 })
    );
    // a task without jumps adds no rows
    assert!(
        eval_jump_rows(&[lunar_rl::EvalEpisode {
            ret: 1.0,
            stats: None
        }])
        .is_empty()
    );
}

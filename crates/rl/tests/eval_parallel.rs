//! Evaluation runs its episodes in parallel: the returns equal the serial episode loop's, for
//! any number of environments and threads.

use lunar_env::{Env, JumpEnv, JumpSettings, ResetSettings};
use lunar_rl::evaluate::{EVAL_SEED_BASE, eval_episodes, run_episode};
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

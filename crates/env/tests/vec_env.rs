//! [`VecEnv`]: the same bytes for any thread count and as the environments stepped one by one,
//! autoreset keeps the final observation (SAME_STEP) or resets a step later (NEXT_STEP), bad
//! actions change nothing.

use lunar_env::{
    ACT_DIM, AutoresetMode, Env, EnvError, JumpEnv, JumpSettings, OBS_DIM, Pendulum, VecEnv,
};
use lunar_env::{ResetSettings, episode_seed};

/// The plane task with short episodes (2 s: autoresets within the test) and reset noise.
fn short_plane() -> JumpSettings {
    JumpSettings {
        time_limit: 2.0,
        reset: ResetSettings {
            joint_noise: 0.02,
            attitude_noise: 0.02,
            linear_velocity_noise: 0.05,
            angular_velocity_noise: 0.05,
            phase_window: 0.1,
        },
        ..JumpSettings::default()
    }
}

fn plane_batch(n: usize, seed: u64) -> VecEnv {
    let envs: Vec<Box<dyn Env>> = (0..n)
        .map(|_| Box::new(JumpEnv::new(short_plane()).unwrap()) as Box<dyn Env>)
        .collect();
    VecEnv::new(envs, seed).unwrap()
}

/// The action of environment `i` at step `t` (a fixed, varied sequence in [−1, 1]).
fn action(i: usize, t: usize, j: usize) -> f32 {
    (((i * 131 + t * 17 + j * 7) % 200) as f32 / 100.0 - 1.0) * 0.8
}

fn actions(n: usize, t: usize) -> Vec<f32> {
    (0..n)
        .flat_map(|i| (0..ACT_DIM).map(move |j| action(i, t, j)))
        .collect()
}

/// Everything the batch reports over `steps` steps, as bits.
fn trace(batch: &mut VecEnv, steps: usize) -> Vec<u64> {
    let n = batch.num_envs();
    batch.reset().unwrap();
    let mut out: Vec<u64> = batch.obs().iter().map(|x| x.to_bits() as u64).collect();
    for t in 0..steps {
        batch.step(&actions(n, t)).unwrap();
        out.extend(batch.obs().iter().map(|x| x.to_bits() as u64));
        out.extend(batch.final_obs().iter().map(|x| x.to_bits() as u64));
        out.extend(batch.rewards().iter().map(|x| x.to_bits()));
        out.extend(
            (0..n).map(|i| batch.terminated()[i] as u64 | (batch.truncated()[i] as u64) << 1),
        );
    }
    out
}

#[test]
fn batch_is_bit_identical_for_any_thread_count() {
    let (n, steps) = (5, 230); // 2-s episodes of 100 steps: two autoresets each
    for mode in [AutoresetMode::SameStep, AutoresetMode::NextStep] {
        let mut runs = Vec::new();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut batch = plane_batch(n, 7).with_autoreset_mode(mode);
            runs.push(pool.install(|| trace(&mut batch, steps)));
        }
        assert_eq!(runs[0], runs[1], "{mode:?}: 1 vs 2 threads");
        assert_eq!(runs[0], runs[2], "{mode:?}: 1 vs 3 threads");
    }
}

#[test]
fn batch_equals_each_environment_stepped_alone_and_autoreset_keeps_the_final_observation() {
    let (n, steps, seed) = (3, 230, 11);
    let mut batch = plane_batch(n, seed);
    batch.reset().unwrap();
    let mut alone: Vec<JumpEnv> = (0..n)
        .map(|_| JumpEnv::new(short_plane()).unwrap())
        .collect();
    let mut obs = vec![[0.0f32; OBS_DIM]; n];
    let mut episodes = vec![0u64; n];
    let mut ret = vec![0.0f64; n];
    for i in 0..n {
        alone[i]
            .reset(episode_seed(seed, i, 0), &mut obs[i])
            .unwrap();
        assert_eq!(&batch.obs()[i * OBS_DIM..(i + 1) * OBS_DIM], &obs[i][..]);
    }
    let mut ends = 0;
    for t in 0..steps {
        let acts = actions(n, t);
        batch.step(&acts).unwrap();
        for i in 0..n {
            let tr = alone[i]
                .step(&acts[i * ACT_DIM..(i + 1) * ACT_DIM], &mut obs[i])
                .unwrap();
            ret[i] += tr.reward;
            let row = i * OBS_DIM..(i + 1) * OBS_DIM;
            assert_eq!(batch.rewards()[i].to_bits(), tr.reward.to_bits());
            assert_eq!(batch.done(i), tr.terminated || tr.truncated);
            assert_eq!(
                &batch.final_obs()[row.clone()],
                &obs[i][..],
                "env {i} step {t}"
            );
            if tr.terminated || tr.truncated {
                ends += 1;
                assert_eq!(batch.ended_return(i).to_bits(), ret[i].to_bits());
                assert_eq!(batch.ended_length(i), 100);
                episodes[i] += 1;
                ret[i] = 0.0;
                assert_eq!(batch.episodes(i), episodes[i]);
                alone[i]
                    .reset(episode_seed(seed, i, episodes[i]), &mut obs[i])
                    .unwrap();
                // the new episode's first observation, not the final one
                assert_ne!(&batch.obs()[row.clone()], &batch.final_obs()[row.clone()]);
            }
            assert_eq!(&batch.obs()[row], &obs[i][..], "env {i} step {t}");
        }
    }
    assert_eq!(ends, 2 * n, "every environment ended two episodes");
}

#[test]
fn a_bad_action_names_its_environment_and_moves_none() {
    let mut batch = plane_batch(3, 0);
    batch.reset().unwrap();
    let before = batch.obs().to_vec();
    let mut acts = actions(3, 0);
    acts[ACT_DIM + 4] = f32::NAN;
    let err = batch.step(&acts).unwrap_err().to_string();
    assert!(err.contains("environment 1"), "{err}");
    assert_eq!(batch.obs(), &before[..]);
    let err = batch.step(&acts[..ACT_DIM]).unwrap_err();
    assert!(matches!(err, EnvError::ActionSize { .. }), "{err}");
    assert_eq!(batch.obs(), &before[..]);
    // a good step still works after the refusals
    batch.step(&actions(3, 0)).unwrap();
}

#[test]
fn a_batch_holds_one_task() {
    let envs: Vec<Box<dyn Env>> = vec![
        Box::new(Pendulum::default()),
        Box::new(JumpEnv::new(short_plane()).unwrap()),
    ];
    let err = VecEnv::new(envs, 0).unwrap_err().to_string();
    assert!(err.contains("environment 1 is plane"), "{err}");
    assert!(VecEnv::new(Vec::new(), 0).is_err());
}

#[test]
fn restore_replays_an_episode_to_the_same_observation() {
    let mut batch = plane_batch(2, 3);
    batch.reset().unwrap();
    let mut taken = Vec::new();
    for t in 0..30 {
        let acts = actions(2, t);
        taken.extend_from_slice(&acts[ACT_DIM..]);
        batch.step(&acts).unwrap();
    }
    let want = batch.obs()[OBS_DIM..].to_vec();
    let mut fresh = plane_batch(2, 3);
    fresh.restore(1, 0, &taken).unwrap();
    assert_eq!(&fresh.obs()[OBS_DIM..], &want[..]);
    assert_eq!(fresh.episode_steps(1), 30);
}

/// NEXT_STEP as Gymnasium's SyncVectorEnv does it, on environments stepped alone: the step
/// after an end ignores the action, resets (the batch's next episode seed) and reports reward
/// 0 with both flags false.
#[test]
fn next_step_autoreset_resets_a_step_later_with_zero_reward_and_no_flags() {
    let (n, steps, seed) = (3, 230, 11);
    let mut batch = plane_batch(n, seed).with_autoreset_mode(AutoresetMode::NextStep);
    assert_eq!(batch.autoreset_mode(), AutoresetMode::NextStep);
    batch.reset().unwrap();
    let mut alone: Vec<JumpEnv> = (0..n)
        .map(|_| JumpEnv::new(short_plane()).unwrap())
        .collect();
    let mut obs = vec![[0.0f32; OBS_DIM]; n];
    let mut episodes = vec![0u64; n];
    let mut pending = vec![false; n];
    for i in 0..n {
        alone[i]
            .reset(episode_seed(seed, i, 0), &mut obs[i])
            .unwrap();
    }
    let (mut ends, mut resets) = (0, 0);
    for t in 0..steps {
        let acts = actions(n, t);
        batch.step(&acts).unwrap();
        for i in 0..n {
            let row = i * OBS_DIM..(i + 1) * OBS_DIM;
            let (reward, done) = if pending[i] {
                pending[i] = false;
                resets += 1;
                alone[i]
                    .reset(episode_seed(seed, i, episodes[i]), &mut obs[i])
                    .unwrap();
                (0.0, false)
            } else {
                let tr = alone[i]
                    .step(&acts[i * ACT_DIM..(i + 1) * ACT_DIM], &mut obs[i])
                    .unwrap();
                (tr.reward, tr.terminated || tr.truncated)
            };
            if done {
                ends += 1;
                episodes[i] += 1;
                pending[i] = true;
                assert_eq!(batch.ended_length(i), 100);
            }
            assert_eq!(
                batch.rewards()[i].to_bits(),
                f64::to_bits(reward),
                "env {i} step {t}"
            );
            assert_eq!(batch.done(i), done, "env {i} step {t}");
            assert_eq!(batch.episodes(i), episodes[i]);
            assert_eq!(&batch.obs()[row.clone()], &obs[i][..], "env {i} step {t}");
            assert_eq!(&batch.final_obs()[row], &obs[i][..], "env {i} step {t}");
        }
    }
    // 101 steps per episode (its 100 and the reset step): two ends and resets per environment
    assert_eq!((ends, resets), (2 * n, 2 * n));
}

#[test]
fn next_step_batch_reset_drops_a_pending_reset() {
    let mut batch = plane_batch(1, 5).with_autoreset_mode(AutoresetMode::NextStep);
    batch.reset().unwrap();
    for t in 0..100 {
        batch.step(&actions(1, t)).unwrap();
    }
    assert!(batch.done(0), "the 2-s episode ends at its 100th step");
    batch.reset().unwrap();
    let first = batch.obs().to_vec();
    batch.step(&actions(1, 0)).unwrap();
    assert!(
        batch.rewards()[0] != 0.0,
        "a real step, not a pending reset"
    );
    assert_ne!(batch.obs(), &first[..]);
}

#[test]
fn autoreset_mode_parses_gymnasium_names_and_refuses_others() {
    for mode in [AutoresetMode::SameStep, AutoresetMode::NextStep] {
        assert_eq!(mode.name().parse::<AutoresetMode>().unwrap(), mode);
    }
    assert_eq!(
        "next_step".parse::<AutoresetMode>().unwrap(),
        AutoresetMode::NextStep
    );
    let err = "Disabled".parse::<AutoresetMode>().unwrap_err().to_string();
    assert!(
        err.contains("autoreset_mode") && err.contains("Disabled"),
        "{err}"
    );
}

//! `[randomisation]` of the jump task: off is byte-identical to the environment before it
//! existed, on changes what each key says, bad values are refused naming the key.

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, RandomisationSettings, Task};
use lunar_mptg::MainPoints;
use serde_json::Value;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// The 3M-DRL recipe's plane settings (results/history/3m-drl-sac/seed0: its `[env]` and prior).
fn recipe() -> JumpSettings {
    let cfg: toml::Table = toml::from_str(
        &std::fs::read_to_string(format!(
            "{ROOT}/results/history/3m-drl-sac/seed0/config.toml"
        ))
        .unwrap(),
    )
    .unwrap();
    let env = cfg["env"].as_table().unwrap().clone();
    let mut s = JumpSettings::from_toml_table_for(&env, Task::Plane, "[env]").unwrap();
    s.main_points = MainPoints::from_toml_file(format!(
        "{ROOT}/results/history/3m-drl-sac/seed0/main_points.toml"
    ))
    .unwrap();
    s
}

/// Observations of `steps` control steps under constant action `a` from seed `seed`.
fn rollout(settings: JumpSettings, seed: u64, steps: usize, a: f32) -> Vec<[f32; OBS_DIM]> {
    let mut env = JumpEnv::new(settings).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs).unwrap();
    let mut out = vec![obs];
    for _ in 0..steps {
        env.step(&[a; ACT_DIM], &mut obs).unwrap();
        out.push(obs);
    }
    out
}

/// The trace `tests/fixtures/transfer/trace_sac_seed0.json` was written (crates/rl/examples/
/// trace_jump.rs) before `[randomisation]` existed: replaying its actions with the table off
/// gives its observations bit for bit.
#[test]
fn off_reproduces_the_trace_written_before_randomisation_bit_for_bit() {
    let tr: Value = serde_json::from_str(
        &std::fs::read_to_string(format!(
            "{ROOT}/tests/fixtures/transfer/trace_sac_seed0.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let mut env = JumpEnv::new(recipe()).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(tr["seed"].as_u64().unwrap(), &mut obs).unwrap();
    let steps = tr["steps"].as_array().unwrap();
    for (k, row) in steps.iter().enumerate() {
        let seen: Vec<f32> = serde_json::from_value(row["obs"].clone()).unwrap();
        assert_eq!(
            seen.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            obs.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            "observation before step {k}"
        );
        let action: Vec<f32> = serde_json::from_value(row["action"].clone()).unwrap();
        env.step(&action, &mut obs).unwrap();
    }
    assert!(steps.len() >= 40);
}

#[test]
fn an_explicit_default_table_changes_nothing() {
    let text = "[randomisation]\ncontact_stiffness_scale = [1.0, 1.0]\nobs_delay = [0, 0]\n";
    let s = JumpSettings::from_toml_str(text, "test").unwrap();
    assert!(!s.randomisation.is_on());
    assert_eq!(
        rollout(s, 3, 60, 0.2),
        rollout(JumpSettings::default(), 3, 60, 0.2)
    );
}

fn with(r: RandomisationSettings) -> JumpSettings {
    JumpSettings {
        randomisation: r,
        ..JumpSettings::default()
    }
}

#[test]
fn contact_and_friction_are_drawn_per_episode_within_their_ranges() {
    let r = RandomisationSettings {
        contact_stiffness_scale: [0.25, 4.0],
        contact_damping_scale: [0.5, 2.0],
        friction_scale: [0.7, 1.3],
        ..RandomisationSettings::default()
    };
    let base = JumpSettings::default().sim.contact;
    let mut env = JumpEnv::new(with(r)).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    let mut draws = Vec::new();
    for seed in 0..8 {
        env.reset(seed, &mut obs).unwrap();
        let d = env.randomisation();
        let c = &env.world().settings().contact;
        assert!((0.25..=4.0).contains(&d.stiffness_scale), "{d:?}");
        assert!((0.5..=2.0).contains(&d.damping_scale), "{d:?}");
        assert!((0.7..=1.3).contains(&d.friction_scale), "{d:?}");
        assert_eq!(c.stiffness, base.stiffness * d.stiffness_scale);
        assert_eq!(c.damping, base.damping * d.damping_scale);
        assert_eq!(c.friction, base.friction * d.friction_scale);
        draws.push(d.stiffness_scale);
    }
    // per episode: distinct seeds draw distinct episodes, the same seed the same one
    draws.sort_by(f64::total_cmp);
    draws.dedup();
    assert_eq!(draws.len(), 8);
    env.reset(5, &mut obs).unwrap();
    let again = env.randomisation();
    env.reset(5, &mut obs).unwrap();
    assert_eq!(again, env.randomisation());
    // and the contact changes the motion
    assert_ne!(
        rollout(with(r), 1, 40, 0.0),
        rollout(JumpSettings::default(), 1, 40, 0.0)
    );
}

#[test]
fn the_reset_noise_is_unchanged_by_the_randomisation_stream() {
    let mut noisy = recipe();
    noisy.randomisation.obs_delay = [1, 3];
    // the first observation (after settling) is the same: same reset draws, same contact
    assert_eq!(rollout(noisy, 9, 0, 0.0), rollout(recipe(), 9, 0, 0.0));
}

#[test]
fn observation_delay_shows_the_observation_of_k_steps_ago() {
    for k in [1usize, 3] {
        let r = RandomisationSettings {
            obs_delay: [k, k],
            ..RandomisationSettings::default()
        };
        let late = rollout(with(r), 2, 30, 0.1);
        let now = rollout(JumpSettings::default(), 2, 30, 0.1);
        for t in 0..=30 {
            assert_eq!(late[t], now[t.saturating_sub(k)], "delay {k}, step {t}");
        }
    }
}

#[test]
fn pitch_kick_changes_the_pitch_rate_at_lift_off_only() {
    let kick = 0.5;
    let r = RandomisationSettings {
        pitch_kick: kick,
        ..RandomisationSettings::default()
    };
    let mut kicked = JumpEnv::new(with(r)).unwrap();
    let mut plain = JumpEnv::new(JumpSettings::default()).unwrap();
    let (mut o1, mut o2) = ([0.0f32; OBS_DIM], [0.0f32; OBS_DIM]);
    kicked.reset(4, &mut o1).unwrap();
    plain.reset(4, &mut o2).unwrap();
    let mut before_flight = 0;
    for _ in 0..60 {
        kicked.step(&[0.0; ACT_DIM], &mut o1).unwrap();
        plain.step(&[0.0; ACT_DIM], &mut o2).unwrap();
        if !kicked.tracker().in_flight() {
            assert_eq!(o1, o2, "no kick before the lift-off");
            before_flight += 1;
        }
    }
    assert!(kicked.tracker().in_flight() && before_flight > 20);
    // in flight the angular momentum is conserved: the pitch-rate gap stays ≈ the kick
    let gap = kicked.state().ang_vel[1] - plain.state().ang_vel[1];
    assert!(
        gap != 0.0 && gap.abs() <= kick * 1.5,
        "pitch-rate gap {gap}"
    );
}

#[test]
fn bad_values_are_refused_naming_the_key() {
    for (text, key) in [
        (
            "[randomisation]\ncontact_stiffness_scale = [0.0, 2.0]",
            "randomisation.contact_stiffness_scale",
        ),
        (
            "[randomisation]\ncontact_damping_scale = [2.0, 1.0]",
            "randomisation.contact_damping_scale",
        ),
        (
            "[randomisation]\nfriction_scale = [0.5, inf]",
            "randomisation.friction_scale",
        ),
        (
            "[randomisation]\npitch_kick = -0.1",
            "randomisation.pitch_kick",
        ),
        (
            "[randomisation]\npitch_kick = nan",
            "randomisation.pitch_kick",
        ),
        (
            "[randomisation]\nobs_delay = [0, 9]",
            "randomisation.obs_delay",
        ),
        (
            "[randomisation]\nobs_delay = [3, 1]",
            "randomisation.obs_delay",
        ),
        ("[randomisation]\nstiffness = [1.0, 2.0]", "stiffness"),
    ] {
        let e = JumpSettings::from_toml_str(text, "test").unwrap_err();
        assert!(e.to_string().contains(key), "{text}: {e}");
    }
}

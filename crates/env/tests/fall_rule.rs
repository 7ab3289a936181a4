//! `fall_ignores_feet_interior`: our fall rule without the non-foot contact points that lie
//! inside a foot sphere (the A1's calf-box tips). On soft ground the feet sink far enough for
//! those tips to touch at every landing, a "fall" of a robot that keeps standing.

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM};

/// The default settings on ground 10× softer than ours and less damped (stiffness ×0.1,
/// damping ×0.3: the feet sink past the calf tips at the first landing).
fn soft(ignore: bool) -> JumpSettings {
    let mut s = JumpSettings {
        fall_ignores_feet_interior: ignore,
        ..JumpSettings::default()
    };
    s.randomisation.contact_stiffness_scale = [0.1, 0.1];
    s.randomisation.contact_damping_scale = [0.3, 0.3];
    s
}

/// MPTG alone (zero residual) until `jumps` jumps or the episode ends: (jumps, fell, the most
/// non-foot contacts the state reported in one physics step).
fn mptg_alone(settings: JumpSettings, jumps: usize) -> (usize, bool, usize) {
    let mut e = JumpEnv::new(settings).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    e.reset(3, &mut obs).unwrap();
    let mut most = 0;
    for _ in 0..20_000 {
        let tr = e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
        most = most.max(e.state().nontactile_contacts);
        if tr.terminated || tr.truncated || e.metrics().jumps.len() >= jumps {
            break;
        }
    }
    (e.metrics().jumps.len(), e.fell(), most)
}

#[test]
fn on_soft_ground_the_calf_tips_fall_the_default_rule_and_not_the_feet_aware_one() {
    let (jumps, fell, _) = mptg_alone(soft(false), 3);
    assert!(
        fell && jumps <= 1,
        "default rule: {jumps} jumps, fell {fell}"
    );
    let (jumps, fell, most) = mptg_alone(soft(true), 3);
    assert!(
        !fell && jumps >= 3,
        "feet-aware rule: {jumps} jumps, fell {fell}"
    );
    assert!(most <= 1, "counted non-foot contacts {most}");
}

#[test]
fn on_our_ground_both_rules_are_the_same_episode() {
    let run = |ignore| {
        let mut e = JumpEnv::new(JumpSettings {
            fall_ignores_feet_interior: ignore,
            ..JumpSettings::default()
        })
        .unwrap();
        let mut obs = [0.0f32; OBS_DIM];
        e.reset(5, &mut obs).unwrap();
        let mut rewards = Vec::new();
        for _ in 0..400 {
            let tr = e.step(&[0.1; ACT_DIM], &mut obs).unwrap();
            rewards.push(tr.reward);
            if tr.terminated || tr.truncated {
                break;
            }
        }
        (rewards, e.state().q)
    };
    assert_eq!(run(false), run(true));
}

#[test]
fn the_flag_is_not_written_when_false_and_round_trips_when_true() {
    let d = JumpSettings::default();
    assert!(!d.to_toml_string().contains("fall_ignores_feet_interior"));
    let t = JumpSettings::from_toml_str("fall_ignores_feet_interior = true\n", "<t>").unwrap();
    assert!(t.fall_ignores_feet_interior);
    assert_eq!(
        JumpSettings::from_toml_str(&t.to_toml_string(), "<t>").unwrap(),
        t
    );
    assert!(JumpSettings::from_toml_str("fall_ignores_feet_interior = 1\n", "<t>").is_err());
}

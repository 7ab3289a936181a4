//! The jump environment: Gymnasium contract, observation layout, action mapping (eq. 8 and
//! the no-MPTG ablation), errors that leave the state unchanged, termination, settings.

use lunar_env::{
    ACT_DIM, ActionMode, Env, EnvError, JumpEnv, JumpSettings, OBS_DIM, RewardKind, Stage, Task,
};

fn env(settings: JumpSettings) -> (JumpEnv, [f32; OBS_DIM]) {
    let mut e = JumpEnv::new(settings).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    e.reset(7, &mut obs).unwrap();
    (e, obs)
}

#[test]
fn dims_and_first_observation_layout() {
    let (e, obs) = env(JumpSettings::default());
    assert_eq!((e.obs_dim(), e.act_dim()), (OBS_DIM, ACT_DIM));
    assert_eq!(e.name(), "plane");
    assert!(obs.iter().all(|x| x.is_finite()));
    let s = e.state();
    // Standing at rest on the ground after settling, at the start: slot 0 is the height
    // above the surface left (the ground, 0).
    assert!((obs[0] as f64 - s.pos[2]).abs() < 1e-6);
    assert!((0.2..0.35).contains(&s.pos[2]), "{}", s.pos[2]);
    assert!((e.stand_height() - s.pos[2]).abs() < 1e-9);
    assert!(obs[4] > 0.99, "level: quaternion w ≈ 1");
    for k in 11..23 {
        assert!((obs[k] as f64 - s.q[k - 11]).abs() < 1e-6);
    }
    assert_eq!(&obs[47..51], &[1.0; 4], "four feet down");
    // Phase 0 → (sin, cos) = (0, 1).
    assert!(obs[51].abs() < 1e-6 && (obs[52] - 1.0).abs() < 1e-6);
    assert_eq!(e.stage(), Stage::Takeoff);
}

#[test]
fn residual_targets_follow_eq_8() {
    let (mut e, mut obs) = env(JumpSettings {
        velocity_feedforward: false,
        ..JumpSettings::default()
    });
    let mut a = [0.0f32; ACT_DIM];
    a[2] = 1.0;
    a[4] = -0.5;
    a[7] = 3.0; // clipped to 1
    e.step(&a, &mut obs).unwrap();
    let dt = e.settings().sim.dt;
    let t_last = e.time() - dt;
    let prior = e.mptg().joint_targets(t_last);
    let b = e.settings().action_bound;
    let tg = e.targets();
    for j in 0..ACT_DIM {
        let want = prior[j] + b * (a[j].clamp(-1.0, 1.0) as f64);
        assert!(
            (tg[j] - want).abs() < 1e-12,
            "joint {j}: {} vs {want}",
            tg[j]
        );
    }
    assert!((e.time() - 0.02).abs() < 1e-9, "one 20 ms control step");
}

#[test]
fn velocity_feedforward_adds_kd_over_kp_times_the_prior_rate() {
    let (mut e, mut obs) = env(JumpSettings::default());
    assert!(e.settings().velocity_feedforward);
    // Step into the push, where the prior moves fast.
    while e.time() < 0.54 {
        e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
    }
    let dt = e.settings().sim.dt;
    let t = e.time() - dt;
    let (ahead, behind) = (
        e.mptg().joint_targets(t + dt),
        e.mptg().joint_targets(t - dt),
    );
    let prior = e.mptg().joint_targets(t);
    let act = e.world().actuation();
    let mut moved = 0.0f64;
    for j in 0..ACT_DIM {
        let rate = (ahead[j] - behind[j]) / (2.0 * dt);
        let want = prior[j] + act.kd[j] / act.kp[j] * rate;
        assert!((e.targets()[j] - want).abs() < 1e-12, "joint {j}");
        moved = moved.max(rate.abs());
    }
    assert!(moved > 1.0, "the prior moves at {moved} rad/s");
}

#[test]
fn no_mptg_mode_maps_onto_the_joint_range() {
    let (mut e, mut obs) = env(JumpSettings {
        action_mode: ActionMode::NoMptg,
        ..JumpSettings::default()
    });
    let mut a = [0.0f32; ACT_DIM];
    a[0] = 1.0;
    a[1] = -1.0;
    e.step(&a, &mut obs).unwrap();
    let act = e.world().actuation();
    let (lo0, hi0) = act.limits(0);
    let (lo1, _) = act.limits(1);
    let (lo2, hi2) = act.limits(2);
    let tg = e.targets();
    assert!((tg[0] - hi0).abs() < 1e-12 && lo0 < hi0);
    assert!((tg[1] - lo1).abs() < 1e-12);
    assert!((tg[2] - 0.5 * (lo2 + hi2)).abs() < 1e-12);
}

#[test]
fn bad_actions_are_errors_and_change_nothing() {
    let (mut e, mut obs) = env(JumpSettings::default());
    e.step(&[0.1; ACT_DIM], &mut obs).unwrap();
    let before = *e.state();
    let t = e.time();
    let obs_before = obs;
    let mut a = [0.0f32; ACT_DIM];
    a[5] = f32::NAN;
    assert!(matches!(
        e.step(&a, &mut obs),
        Err(EnvError::NonFiniteAction { index: 5, .. })
    ));
    a[5] = f32::INFINITY;
    assert!(matches!(
        e.step(&a, &mut obs),
        Err(EnvError::NonFiniteAction { index: 5, .. })
    ));
    assert!(matches!(
        e.step(&[0.0; 11], &mut obs),
        Err(EnvError::ActionSize {
            expected: 12,
            got: 11
        })
    ));
    let mut short = [0.0f32; 10];
    assert!(matches!(
        e.step(&[0.0; ACT_DIM], &mut short),
        Err(EnvError::ObsSize { .. })
    ));
    assert_eq!(*e.state(), before);
    assert_eq!(e.time(), t);
    assert_eq!(obs, obs_before);
    // And it still steps normally.
    e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
}

#[test]
fn step_before_reset_and_after_the_end_needs_reset() {
    let mut e = JumpEnv::new(JumpSettings {
        time_limit: 0.1,
        ..JumpSettings::default()
    })
    .unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    assert_eq!(
        e.step(&[0.0; ACT_DIM], &mut obs).unwrap_err(),
        EnvError::NeedsReset
    );
    e.reset(0, &mut obs).unwrap();
    let mut n = 0;
    loop {
        let tr = e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
        n += 1;
        assert!(!tr.terminated);
        if tr.truncated {
            break;
        }
    }
    assert_eq!(n, 5, "0.1 s of 20 ms steps");
    assert_eq!(
        e.step(&[0.0; ACT_DIM], &mut obs).unwrap_err(),
        EnvError::NeedsReset
    );
    e.reset(0, &mut obs).unwrap();
    e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
}

#[test]
fn a_fall_terminates_with_the_contact_penalty() {
    // No MPTG, thighs at their upper limit (legs swung back and up): the trunk drops onto the
    // ground — a fall.
    let (mut e, mut obs) = env(JumpSettings {
        action_mode: ActionMode::NoMptg,
        ..JumpSettings::default()
    });
    let mut a = [0.0f32; ACT_DIM];
    for leg in 0..4 {
        a[3 * leg + 1] = 1.0;
    }
    let mut last = None;
    for _ in 0..250 {
        let tr = e.step(&a, &mut obs).unwrap();
        if tr.terminated {
            last = Some(tr);
            break;
        }
        assert!(!tr.truncated);
    }
    let tr = last.expect("falls within 5 s");
    assert!(e.fell() && e.metrics().fell);
    assert!(e.state().nontactile_contacts > e.settings().fall_contacts);
    assert!(tr.reward <= -100.0 + 1.0, "{}", tr.reward);
    let info = e.info();
    let contact = info.iter().find(|(k, _)| *k == "reward/contact").unwrap();
    assert_eq!(contact.1, -100.0);
}

#[test]
fn info_reports_stage_and_the_reward_breakdown() {
    for kind in [RewardKind::Multistage, RewardKind::Generic] {
        let mut s = JumpSettings::default();
        s.reward.kind = kind;
        let (mut e, mut obs) = env(s);
        for _ in 0..60 {
            let tr = e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
            let info = e.info();
            let get = |k: &str| info.iter().find(|(n, _)| *n == k).unwrap().1;
            assert_eq!(get("stage"), e.stage().index() as f64);
            assert_eq!(get("reward"), tr.reward);
            let sum: f64 = info
                .iter()
                .filter(|(n, _)| n.starts_with("reward/"))
                .map(|(_, v)| v)
                .sum();
            assert!(
                (sum - tr.reward).abs() < 1e-9,
                "{kind:?}: {sum} vs {}",
                tr.reward
            );
            assert_eq!(
                info.iter()
                    .filter(|(n, _)| n.starts_with("reward/"))
                    .count(),
                e.reward().terms().len()
            );
        }
    }
}

#[test]
fn same_seed_same_episode() {
    let mut s = JumpSettings::default();
    s.reset.joint_noise = 0.02;
    s.reset.attitude_noise = 0.02;
    s.reset.angular_velocity_noise = 0.1;
    s.reset.phase_window = 0.1;
    let run = |seed: u64| {
        let mut e = JumpEnv::new(s.clone()).unwrap();
        let mut obs = [0.0f32; OBS_DIM];
        e.reset(seed, &mut obs).unwrap();
        for _ in 0..30 {
            e.step(&[0.2; ACT_DIM], &mut obs).unwrap();
        }
        obs
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3), run(4));
}

#[test]
fn platform_task_has_the_box_ahead() {
    let mut s = JumpSettings::for_task(Task::Platform);
    s.platform.distance = 0.6;
    let (e, _) = env(s);
    assert_eq!(e.name(), "platform");
    let terr = e.world().terrain();
    assert_eq!(terr.height_at(0.0, 0.0), Some(0.0));
    assert_eq!(terr.height_at(0.59, 0.0), Some(0.0));
    assert_eq!(terr.height_at(0.61, 0.0), Some(1.0));
    assert_eq!(terr.height_at(1.59, 0.0), Some(1.0));
    assert_eq!(terr.height_at(1.61, 0.0), Some(0.0));
    assert!(e.metrics().checkpoints.is_some());
}

#[test]
fn settings_errors_name_the_culprit() {
    let e = JumpSettings::from_toml_str("control_dt = 0.0205\n", "<t>").unwrap_err();
    assert!(e.to_string().contains("control_dt"), "{e}");
    let e = JumpSettings::from_toml_str("contol_dt = 0.02\n", "<t>").unwrap_err();
    assert!(e.to_string().contains("contol_dt"), "{e}");
    let e = JumpSettings::from_toml_str("[stages]\nsettle_speed = -1.0\n", "<t>").unwrap_err();
    assert!(e.to_string().contains("stages.settle_speed"), "{e}");
    let e = JumpSettings::from_toml_str("[platform]\nheight = 0.0\n", "<t>").unwrap_err();
    assert!(e.to_string().contains("platform.height"), "{e}");
    let e = JumpSettings::from_toml_str("[reward]\nalpha = 0.0\n", "<t>").unwrap_err();
    assert!(e.to_string().contains("reward.alpha"), "{e}");
    let e = JumpSettings::from_toml_str("[sim]\ndt = -1.0\n", "<t>").unwrap_err();
    assert!(e.to_string().contains("dt"), "{e}");
    // Main points: the fourth point out of reach.
    let mut s = JumpSettings::default();
    s.main_points.points[3].z = -0.45;
    let e = JumpEnv::new(s).unwrap_err();
    assert!(matches!(e, EnvError::Mptg(_)));
    assert!(e.to_string().contains("point 4"), "{e}");
    // The TOML form round-trips.
    let s = JumpSettings::for_task(Task::Platform);
    let back = JumpSettings::from_toml_str(&s.to_toml_string(), "<t>").unwrap();
    assert_eq!(back, s);
}

#[test]
fn action_bound_scale_gives_each_joint_type_its_own_bound() {
    let (mut e, mut obs) = env(JumpSettings {
        velocity_feedforward: false,
        action_bound: 0.01,
        action_bound_scale: [0.2, 1.0, 0.0],
        ..JumpSettings::default()
    });
    e.step(&[1.0; ACT_DIM], &mut obs).unwrap();
    let t_last = e.time() - e.settings().sim.dt;
    let prior = e.mptg().joint_targets(t_last);
    for j in 0..ACT_DIM {
        let want = prior[j] + [0.002, 0.01, 0.0][j % 3];
        assert!((e.targets()[j] - want).abs() < 1e-12, "joint {j}");
        assert!((e.joint_bound(j) - [0.002, 0.01, 0.0][j % 3]).abs() < 1e-15);
    }
}

#[test]
fn action_bound_scale_out_of_range_is_named() {
    for (k, bad) in [(0usize, -0.1), (1, 1.5), (2, f64::NAN)] {
        let mut scale = [1.0; 3];
        scale[k] = bad;
        let s = JumpSettings {
            action_bound_scale: scale,
            ..JumpSettings::default()
        };
        match JumpEnv::new(s) {
            Err(EnvError::Setting { key, .. }) => {
                assert_eq!(key, format!("action_bound_scale[{k}]"))
            }
            other => panic!("scale {scale:?}: {:?}", other.err()),
        }
    }
}

#[test]
fn residual_noise_above_the_smallest_joint_bound_is_refused() {
    let s = JumpSettings {
        action_bound: 0.01,
        action_bound_scale: [0.2, 1.0, 0.5],
        ..JumpSettings::default()
    };
    let p = lunar_env::Perturbation {
        residual_noise: 0.003,
        ..Default::default()
    };
    match p.validate(&s) {
        Err(EnvError::Setting { key, reason, .. }) => {
            assert_eq!(key, "residual_noise");
            assert!(reason.contains("0.002"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    let ok = lunar_env::Perturbation {
        residual_noise: 0.002,
        ..Default::default()
    };
    assert!(ok.validate(&s).is_ok());
}

#[test]
fn stance_bound_scale_shrinks_the_residual_only_with_a_foot_down() {
    let (mut e, mut obs) = env(JumpSettings {
        velocity_feedforward: false,
        action_bound: 0.05,
        action_bound_scale: [0.5, 1.0, 1.0],
        stance_bound_scale: 0.1.into(),
        ..JumpSettings::default()
    });
    // after the reset the feet stand on the ground: stance
    assert!(e.state().foot_contact.iter().any(|&c| c));
    let bound: Vec<f64> = (0..ACT_DIM).map(|j| e.joint_bound(j)).collect();
    e.step(&[1.0; ACT_DIM], &mut obs).unwrap();
    let prior = e
        .mptg()
        .joint_targets(e.clock().tau() - e.settings().sim.dt);
    for j in 0..ACT_DIM {
        let want = [0.0025, 0.005, 0.005][j % 3];
        assert!((bound[j] - want).abs() < 1e-15, "joint {j}: {}", bound[j]);
        assert!((e.residual()[j] - want).abs() < 1e-15, "joint {j}");
        assert!(
            (e.targets()[j] - (prior[j] + want)).abs() < 1e-9,
            "joint {j}"
        );
    }
    // zero residual until every foot is in the air, then the full bound
    let mut steps = 0;
    while e.state().foot_contact.iter().any(|&c| c) {
        e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
        steps += 1;
        assert!(steps < 200, "no liftoff within 4 s");
    }
    assert_eq!(e.residual(), &[0.0; ACT_DIM]);
    e.step(&[-1.0; ACT_DIM], &mut obs).unwrap();
    for j in 0..ACT_DIM {
        assert!((e.residual()[j] + [0.025, 0.05, 0.05][j % 3]).abs() < 1e-15);
    }
}

#[test]
fn stage_bound_scale_lets_the_residual_act_in_takeoff_alone() {
    let (mut e, mut obs) = env(JumpSettings {
        velocity_feedforward: false,
        action_bound: 0.05,
        stage_bound_scale: [1.0, 0.0, 0.0, 0.0],
        ..JumpSettings::default()
    });
    // takeoff: the full bound
    assert_eq!(e.stage(), Stage::Takeoff);
    e.step(&[1.0; ACT_DIM], &mut obs).unwrap();
    for j in 0..ACT_DIM {
        assert!((e.residual()[j] - 0.05).abs() < 1e-15, "joint {j}");
    }
    // every later stage: no residual, whatever the action
    let mut seen = [false; 4];
    for _ in 0..400 {
        let stage = e.stage();
        let t = e.step(&[1.0; ACT_DIM], &mut obs).unwrap();
        seen[stage.index()] = true;
        let want = if stage == Stage::Takeoff { 0.05 } else { 0.0 };
        for j in 0..ACT_DIM {
            assert!(
                (e.residual()[j] - want).abs() < 1e-15,
                "stage {stage:?}, joint {j}: {}",
                e.residual()[j]
            );
        }
        if t.terminated || t.truncated {
            break;
        }
    }
    assert!(seen[1], "no flight within 8 s");
}

#[test]
fn stage_bound_scale_out_of_range_is_named() {
    for bad in [-0.1, 1.5, f64::NAN] {
        let mut scale = [1.0; 4];
        scale[2] = bad;
        let s = JumpSettings {
            stage_bound_scale: scale,
            ..JumpSettings::default()
        };
        match JumpEnv::new(s) {
            Err(EnvError::Setting { key, .. }) => assert_eq!(key, "stage_bound_scale[2]"),
            other => panic!("{bad}: {:?}", other.err()),
        }
    }
}

#[test]
fn stance_bound_scale_out_of_range_is_named() {
    for bad in [-0.1, 1.5, f64::NAN, f64::INFINITY] {
        let s = JumpSettings {
            stance_bound_scale: bad.into(),
            ..JumpSettings::default()
        };
        match JumpEnv::new(s) {
            Err(EnvError::Setting { key, .. }) => assert_eq!(key, "stance_bound_scale"),
            other => panic!("{bad}: {:?}", other.err()),
        }
    }
}

#[test]
fn residual_noise_above_the_stance_bound_is_refused() {
    let s = JumpSettings {
        action_bound: 0.05,
        stance_bound_scale: 0.1.into(),
        ..JumpSettings::default()
    };
    let p = lunar_env::Perturbation {
        residual_noise: 0.01,
        ..Default::default()
    };
    match p.validate(&s) {
        Err(EnvError::Setting { key, reason, .. }) => {
            assert_eq!(key, "residual_noise");
            assert!(reason.contains("0.005"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
}

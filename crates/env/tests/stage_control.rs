//! A control period per stage (`stage_control_dt`) and a stance bound per stage
//! (`stance_bound_scale = [..4]`): what a step lasts, what the residual may do, what the reward
//! of a shorter period weighs, and that both keys leave every older file as it was.

use lunar_env::{ACT_DIM, Env, EnvError, JumpEnv, JumpSettings, OBS_DIM, Stage, StanceScale};

fn env(settings: JumpSettings) -> (JumpEnv, [f32; OBS_DIM]) {
    let mut e = JumpEnv::new(settings).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    e.reset(7, &mut obs).unwrap();
    (e, obs)
}

/// 200 Hz in takeoff, 50 Hz elsewhere.
fn fast_takeoff() -> JumpSettings {
    JumpSettings {
        stage_control_dt: Some([0.005, 0.02, 0.02, 0.02]),
        ..JumpSettings::default()
    }
}

#[test]
fn a_step_lasts_its_starting_stage_period() {
    let (mut e, mut obs) = env(fast_takeoff());
    assert_eq!(e.substeps_in(Stage::Takeoff), 5);
    assert_eq!(e.substeps_in(Stage::Flight), 20);
    assert_eq!(e.substeps(), 20);
    let mut seen = [false; 4];
    for _ in 0..2000 {
        let stage = e.stage();
        let t0 = e.time();
        let tr = e.step(&[0.0; ACT_DIM], &mut obs).unwrap();
        let want = if stage == Stage::Takeoff { 0.005 } else { 0.02 };
        assert!(
            (e.time() - t0 - want).abs() < 1e-9,
            "{stage:?}: {}",
            e.time() - t0
        );
        seen[stage.index()] = true;
        if tr.terminated || tr.truncated || seen.iter().all(|&s| s) {
            break;
        }
    }
    assert!(seen[0] && seen[1], "takeoff and flight both seen: {seen:?}");
}

#[test]
fn four_fast_steps_in_the_squat_are_one_slow_step() {
    // All feet stay down in the squat, so each fast step's bound is the slow step's: the same
    // held action over the same 20 physics steps gives the same robot, bit for bit.
    let a = [0.3f32; ACT_DIM];
    let (mut slow, mut o1) = env(JumpSettings::default());
    let (mut fast, mut o2) = env(fast_takeoff());
    slow.step(&a, &mut o1).unwrap();
    for _ in 0..4 {
        assert_eq!(fast.stage(), Stage::Takeoff);
        fast.step(&a, &mut o2).unwrap();
    }
    assert_eq!(slow.time(), fast.time());
    assert_eq!(slow.state().q, fast.state().q);
    assert_eq!(slow.state().pos, fast.state().pos);
    assert_eq!(o1, o2);
}

#[test]
fn a_shorter_period_earns_its_share_of_the_stage_reward() {
    // The same state read by a 5 ms and a 20 ms period: stage terms × 0.25. Start both from
    // the same 15 ms of squat so the last 5 ms period ends where the 20 ms one does. The
    // marginal (energy) term reads the period's mean power, which differs between the two
    // periods, so it is weighted 0 here.
    let mut base = JumpSettings::default();
    base.reward.takeoff.marginal = 0.0;
    let (mut slow, mut o1) = env(base.clone());
    let (mut fast, mut o2) = env(JumpSettings {
        stage_control_dt: Some([0.005, 0.02, 0.02, 0.02]),
        ..base
    });
    let r_slow = slow.step(&[0.0; ACT_DIM], &mut o1).unwrap().reward;
    let mut r_fast = 0.0;
    for _ in 0..4 {
        r_fast = fast.step(&[0.0; ACT_DIM], &mut o2).unwrap().reward;
    }
    assert_eq!(o1, o2, "the same state after 20 ms");
    assert!(r_slow.abs() > 1e-3, "a non-zero takeoff reward: {r_slow}");
    assert!(
        (r_fast - 0.25 * r_slow).abs() < 1e-12 * r_slow.abs(),
        "{r_fast} vs 0.25 × {r_slow}"
    );
}

#[test]
fn unset_and_explicit_equal_periods_are_the_same_env() {
    let (mut a, mut o1) = env(JumpSettings::default());
    let (mut b, mut o2) = env(JumpSettings {
        stage_control_dt: Some([0.02; 4]),
        ..JumpSettings::default()
    });
    let act: [f32; ACT_DIM] = std::array::from_fn(|j| 0.1 * (j as f32 - 5.5) / 6.0);
    for _ in 0..300 {
        let ra = a.step(&act, &mut o1).unwrap();
        let rb = b.step(&act, &mut o2).unwrap();
        assert_eq!(ra.reward, rb.reward);
        assert_eq!(o1, o2);
        if ra.terminated {
            break;
        }
    }
}

#[test]
fn stage_control_dt_not_a_multiple_of_dt_is_named() {
    for (k, bad) in [(0, 0.0), (1, -0.02), (2, 0.0205), (3, f64::NAN)] {
        let mut p = [0.02; 4];
        p[k] = bad;
        let s = JumpSettings {
            stage_control_dt: Some(p),
            ..JumpSettings::default()
        };
        match JumpEnv::new(s) {
            Err(EnvError::Setting { key, .. }) => assert_eq!(key, format!("stage_control_dt[{k}]")),
            other => panic!("{bad}: {:?}", other.err()),
        }
    }
}

#[test]
fn stance_scale_per_stage_keeps_the_feet_down_residual_in_its_stages() {
    // [1, 0, 0, 0]: the full bound with the feet down in takeoff, none on the ground after.
    let s = JumpSettings {
        velocity_feedforward: false,
        action_bound: 0.05,
        stance_bound_scale: StanceScale::PerStage([1.0, 0.0, 0.0, 0.0]),
        ..JumpSettings::default()
    };
    let (mut e, mut obs) = env(s);
    let mut landed_down = 0;
    for _ in 0..600 {
        let stage = e.stage();
        let down = e.state().foot_contact.iter().any(|&c| c);
        let tr = e.step(&[1.0; ACT_DIM], &mut obs).unwrap();
        let want = match (stage, down) {
            (Stage::Takeoff, _) | (_, false) => 0.05,
            _ => 0.0,
        };
        if stage == Stage::Landing && down {
            landed_down += 1;
        }
        for j in 0..ACT_DIM {
            assert_eq!(e.residual()[j], want, "{stage:?}, down {down}, joint {j}");
        }
        if tr.terminated || tr.truncated {
            break;
        }
    }
    assert!(
        landed_down > 0,
        "a landing step with the feet down was seen"
    );
}

#[test]
fn stance_scale_reads_a_number_or_four_and_writes_them_back() {
    let one = JumpSettings::from_toml_str("stance_bound_scale = 0.25\n", "<t>").unwrap();
    assert_eq!(one.stance_bound_scale, StanceScale::All(0.25));
    assert!(one.to_toml_string().contains("stance_bound_scale = 0.25\n"));
    assert!(!one.to_toml_string().contains("stage_control_dt"));
    let four = JumpSettings::from_toml_str(
        "stance_bound_scale = [1.0, 0.0, 0.0, 0.5]\nstage_control_dt = [0.005, 0.02, 0.02, 0.02]\n",
        "<t>",
    )
    .unwrap();
    assert_eq!(
        four.stance_bound_scale,
        StanceScale::PerStage([1.0, 0.0, 0.0, 0.5])
    );
    assert_eq!(four.stance_bound_scale.in_stage(Stage::Recovery), 0.5);
    let again = JumpSettings::from_toml_str(&four.to_toml_string(), "<t>").unwrap();
    assert_eq!(again, four);
    let e = JumpSettings::from_toml_str("stance_bound_scale = [1.0, 0.0, 2.0, 0.0]\n", "<t>")
        .unwrap_err();
    assert!(e.to_string().contains("stance_bound_scale[2]"), "{e}");
}

#[test]
fn a_held_stage_keeps_the_residual_of_its_first_step() {
    // hold in takeoff: the first takeoff step's residual stays, whatever the later actions;
    // the next takeoff stage (after a flight) takes a new one.
    let s = JumpSettings {
        velocity_feedforward: false,
        action_bound: 0.05,
        hold_residual_in_stage: [true, false, false, false],
        ..JumpSettings::default()
    };
    let (mut e, mut obs) = env(s);
    let first = [0.5f32; ACT_DIM];
    e.step(&first, &mut obs).unwrap();
    let held = *e.residual();
    assert!((held[0] - 0.025).abs() < 1e-15, "{}", held[0]);
    let mut k = 1.0f32;
    let mut left_takeoff = false;
    for _ in 0..3000 {
        let stage = e.stage();
        k = -k;
        let tr = e.step(&[k; ACT_DIM], &mut obs).unwrap();
        if stage == Stage::Takeoff && !left_takeoff {
            assert_eq!(e.residual(), &held, "held through the takeoff stage");
        } else if stage != Stage::Takeoff {
            left_takeoff = true;
            assert!(
                (e.residual()[0] - 0.05 * k as f64).abs() < 1e-15,
                "{stage:?}"
            );
        } else {
            // the next takeoff: its first step takes the new action, then holds it
            assert!((e.residual()[0] - 0.05 * k as f64).abs() < 1e-15);
            let again = *e.residual();
            e.step(&[-k; ACT_DIM], &mut obs).unwrap();
            if e.stage() == Stage::Takeoff {
                assert_eq!(e.residual(), &again);
            }
            return;
        }
        if tr.terminated || tr.truncated {
            break;
        }
    }
    panic!("no second takeoff stage within 60 s");
}

#[test]
fn no_held_stage_is_not_written_and_a_held_one_round_trips() {
    let d = JumpSettings::default();
    assert!(!d.to_toml_string().contains("hold_residual_in_stage"));
    let h = JumpSettings::from_toml_str(
        "hold_residual_in_stage = [true, false, false, false]\n",
        "<t>",
    )
    .unwrap();
    assert_eq!(h.hold_residual_in_stage, [true, false, false, false]);
    assert_eq!(
        JumpSettings::from_toml_str(&h.to_toml_string(), "<t>").unwrap(),
        h
    );
}

#[test]
fn takeoff_offset_moves_the_prior_in_takeoff_only() {
    let mut off = [0.0; 12];
    off[1] = -0.075;
    off[4] = -0.075;
    let (mut plain, mut o1) = env(JumpSettings::default());
    let (mut e, mut o2) = env(JumpSettings {
        takeoff_offset: off,
        ..JumpSettings::default()
    });
    let mut seen = [false; 4];
    for _ in 0..600 {
        let stage = e.stage();
        let (p, q) = (plain.prior(), e.prior());
        if stage == Stage::Takeoff && plain.stage() == Stage::Takeoff && !seen[1] {
            // same clock until lift-off: the prior differs by the offset exactly
            for j in 0..12 {
                assert!((q[j] - p[j] - off[j]).abs() < 1e-12, "joint {j}");
            }
        } else if stage != Stage::Takeoff {
            let mptg = e.mptg().joint_targets(e.clock().tau());
            assert_eq!(q, mptg, "{stage:?}: the plain prior");
        }
        seen[stage.index()] = true;
        let t1 = plain.step(&[0.0; ACT_DIM], &mut o1).unwrap();
        let t2 = e.step(&[0.0; ACT_DIM], &mut o2).unwrap();
        if t1.terminated || t2.terminated || seen[2] {
            break;
        }
    }
    assert!(seen[1], "a flight was seen");
    let bad = JumpSettings {
        takeoff_offset: [f64::NAN; 12],
        ..JumpSettings::default()
    };
    match JumpEnv::new(bad) {
        Err(EnvError::Setting { key, .. }) => assert_eq!(key, "takeoff_offset[0]"),
        other => panic!("{:?}", other.err()),
    }
}

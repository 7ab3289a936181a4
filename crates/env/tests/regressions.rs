//! Regression tests of the jump task's bugs, each named after it.

use lunar_env::{
    ACT_DIM, Env, JumpEnv, JumpMetrics, JumpSettings, JumpSummary, OBS_DIM, Perturbation,
    ResetSettings, Task,
};
use lunar_sim::SimSettings;

fn obs() -> [f32; OBS_DIM] {
    [0.0; OBS_DIM]
}

/// A `[sim]` table with one key used to reset every other simulator field to
/// `SimSettings::default()` (Kp 100, Kd 2) instead of the jump task's values.
#[test]
fn sim_table_with_one_key_keeps_the_jump_task_values() {
    let d = JumpSettings::default();
    assert_ne!(d.sim.actuation, SimSettings::default().actuation);
    let s = JumpSettings::from_toml_str("[sim]\ndt = 0.0005\n", "<t>").unwrap();
    assert_eq!(s.sim.dt, 0.0005);
    assert_eq!(s.sim.actuation, d.sim.actuation, "jump gains kept");
    assert_eq!(s.sim.contact, d.sim.contact);
    // Deeper tables merge the same way, whatever the nesting.
    let s = JumpSettings::from_toml_str("[sim.contact]\nfriction = 0.6\n", "<t>").unwrap();
    assert_eq!(s.sim.contact.friction, 0.6);
    assert_eq!(s.sim.contact.stiffness, d.sim.contact.stiffness);
    assert_eq!(s.sim.actuation, d.sim.actuation);
    let s = JumpSettings::from_toml_str("[sim.actuation]\nkp = 90.0\n", "<t>").unwrap();
    assert_eq!(s.sim.actuation.kp, 90.0);
    assert_eq!(s.sim.actuation.kd, d.sim.actuation.kd);
    assert_eq!(s.sim.actuation.gains, d.sim.actuation.gains);
    let s = JumpSettings::from_toml_str("[reward.scales]\nheight = 0.4\n", "<t>").unwrap();
    assert_eq!(s.reward.scales.height, 0.4);
    assert_eq!(s.reward.scales.velocity, d.reward.scales.velocity);
    // Unknown keys at any depth are still rejected, by name and line.
    let e = JumpSettings::from_toml_str("[sim.contact]\nfrction = 0.6\n", "<t>").unwrap_err();
    assert!(e.to_string().contains("frction"), "{e}");
    assert!(e.to_string().contains("at line 2"), "{e}");
}

/// `JumpEnv::pd_torques` re-implemented `Actuation::compute` without its soft limits, damping
/// and friction: the observed, rewarded and plotted torques must be the applied ones.
#[test]
fn observed_torques_are_the_applied_ones_soft_limits_included() {
    let mut s = JumpSettings {
        action_bound: 1.5,
        ..JumpSettings::default()
    };
    s.velocity_feedforward = false;
    let mut env = JumpEnv::new(s).unwrap();
    let mut o = obs();
    env.reset(0, &mut o).unwrap();
    // Drive every knee far past its upper limit (−0.916 rad): the soft limit engages.
    let mut a = [0.0f32; ACT_DIM];
    for leg in 0..4 {
        a[3 * leg + 2] = 1.0;
    }
    let (mut differs, mut steps) = (false, 0);
    while steps < 40 {
        let tr = env.step(&a, &mut o).unwrap();
        steps += 1;
        let act = env.world().actuation();
        let applied = env.world().applied_torques();
        let (q, v) = (env.world().q(), env.world().v());
        for j in 0..ACT_DIM {
            let tau = env.state().tau[j];
            assert_eq!(tau, applied[act.idx_v[j]], "joint {j}");
            let e = act.effort[j];
            assert!(
                (o[35 + j] as f64 - tau / e).abs() < 1e-6,
                "observation slot of joint {j}"
            );
            // The bare clipped PD at the state after the step differs once a limit pushes back.
            let pd = (act.kp[j] * (env.targets()[j] - q[act.idx_q[j]])
                - act.kd[j] * v[act.idx_v[j]])
                .clamp(-e, e);
            let (_, hi) = act.limits(j);
            if q[act.idx_q[j]] > hi && (pd - tau).abs() > 1e-3 {
                differs = true;
            }
        }
        if tr.terminated {
            break;
        }
    }
    assert!(
        differs,
        "the soft knee limit never showed in the applied torques"
    );
}

/// The observation carried x − x₀, y − y₀, which grow without bound over an episode.
#[test]
fn observation_has_no_unbounded_horizontal_position() {
    assert_eq!(OBS_DIM, 53);
    let mut env = JumpEnv::new(JumpSettings::default()).unwrap();
    let mut o = obs();
    env.reset(0, &mut o).unwrap();
    let mut moved = 0.0f64;
    for _ in 0..400 {
        let tr = env.step(&[0.0; ACT_DIM], &mut o).unwrap();
        moved = moved.max(env.state().pos[0].abs());
        assert!(o.iter().all(|x| x.abs() < 5.0), "{o:?}");
        if tr.terminated || tr.truncated {
            break;
        }
    }
    assert!(
        moved > 2.0,
        "the robot travelled {moved} m: the test needs a long episode"
    );
}

/// The −100 penalty fired at one non-foot contact point while termination needed more than
/// one: now one rule (`fall_contacts`) for both, so the penalty comes only with the fall.
#[test]
fn contact_penalty_comes_only_with_the_terminating_fall() {
    // The paper's open-loop prior at friction 0.6 falls within its first jumps.
    let mut s = JumpSettings::default();
    s.clock = lunar_mptg::ClockMode::OpenLoop;
    s.sim.contact.friction = 0.6;
    let mut env = JumpEnv::new(s).unwrap();
    let mut o = obs();
    env.reset(0, &mut o).unwrap();
    let penalty = |env: &JumpEnv| {
        env.info()
            .iter()
            .find(|(k, _)| *k == "reward/contact")
            .unwrap()
            .1
    };
    loop {
        let tr = env.step(&[0.0; ACT_DIM], &mut o).unwrap();
        if tr.terminated {
            assert_eq!(penalty(&env), -100.0);
            assert!(env.fell());
            break;
        }
        assert_eq!(
            penalty(&env),
            0.0,
            "penalty without a fall at t {}",
            env.time()
        );
        assert!(!tr.truncated, "the scenario must fall");
    }
}

/// A policy that fell before its first jump was reported as "0.000 ± 0.000" with status ok.
#[test]
fn no_jump_before_a_fall_is_reported_as_fallen_not_as_zero() {
    let fallen = JumpMetrics {
        fell: true,
        fall_t: Some(0.4),
        ..Default::default()
    };
    let sum = JumpSummary::of(&[fallen.clone(), fallen]);
    assert_eq!(sum.mean_jump_height, None);
    assert_eq!(sum.mean_jump_distance, None);
    assert_eq!(sum.jumps, 0);
    assert_eq!(sum.falls, 2);
    assert!(
        sum.status.contains("fell before its first jump"),
        "{}",
        sum.status
    );
    let json = serde_json::to_string(&sum).unwrap();
    assert!(json.contains("\"mean_jump_height\":null"), "{json}");
}

/// Every reset was identical (`init_noise` 0 and `train` could not set it): the reset noise
/// and start phase now vary episodes by seed, reproducibly.
#[test]
fn resets_vary_with_the_seed_and_repeat_with_it() {
    let mut s = JumpSettings::default();
    s.reset = ResetSettings {
        joint_noise: 0.02,
        attitude_noise: 0.03,
        linear_velocity_noise: 0.05,
        angular_velocity_noise: 0.1,
        phase_window: 0.1,
    };
    let start = |seed: u64| {
        let mut env = JumpEnv::new(s.clone()).unwrap();
        let mut o = obs();
        env.reset(seed, &mut o).unwrap();
        (o, env.clock().tau())
    };
    let (a, ta) = start(1);
    let (b, tb) = start(1);
    let (c, tc) = start(2);
    assert_eq!(a, b);
    assert_eq!(ta, tb);
    assert_ne!(a, c);
    assert_ne!(ta, tc);
    let period = s.main_points.period;
    for t in [ta, tc] {
        assert!(
            t == 0.0 || (period - 0.1..period).contains(&t),
            "start τ {t}"
        );
    }
    // Without noise every seed starts the same.
    let mut env = JumpEnv::new(JumpSettings::default()).unwrap();
    let (mut o1, mut o2) = (obs(), obs());
    env.reset(1, &mut o1).unwrap();
    env.reset(2, &mut o2).unwrap();
    assert_eq!(o1, o2);
    // A start window beyond the standing segment is refused, by name.
    s.reset.phase_window = 1.0;
    let e = JumpEnv::new(s).unwrap_err();
    assert!(e.to_string().contains("reset.phase_window"), "{e}");
}

/// Perturbations are validated before they change anything.
#[test]
fn perturbation_errors_name_the_field() {
    let s = JumpSettings::for_task(Task::Plane);
    for (p, key) in [
        (
            Perturbation {
                residual_noise: -0.1,
                ..Default::default()
            },
            "residual_noise",
        ),
        (
            Perturbation {
                residual_noise: 0.5,
                ..Default::default()
            },
            "action_bound",
        ),
        (
            Perturbation {
                kp_scale: 0.0,
                ..Default::default()
            },
            "kp_scale",
        ),
        (
            Perturbation {
                friction: Some(f64::NAN),
                ..Default::default()
            },
            "friction",
        ),
    ] {
        let e = p.validate(&s).unwrap_err().to_string();
        assert!(e.contains(key), "{e}");
    }
}

/// `hip_splay = 0` was left out of the settings TOML (skipped as a default), so the paper's
/// prior written out and read back merged onto the task's defaults came back with the
/// default's splay (found by `fuzz_settings` once the splayed prior became the default).
#[test]
fn zero_hip_splay_survives_a_settings_round_trip() {
    let s = JumpSettings {
        main_points: lunar_mptg::MainPoints::paper_a1(),
        ..JumpSettings::default()
    };
    assert_eq!(s.main_points.hip_splay, 0.0);
    assert_ne!(JumpSettings::default().main_points.hip_splay, 0.0);
    let text = s.to_toml_string();
    let back = JumpSettings::from_toml_str(&text, "<round trip>").unwrap();
    assert_eq!(back.main_points, s.main_points);
    assert_eq!(back, s);
}

//! The splayed prior (`assets/mptg/splay.toml`, `MainPoints::hip_splay`): the feet stand wider,
//! and MPTG alone survives the random ±0.01 rad per-step residual that fells the paper-shaped
//! prior (`MainPoints::paper_a1`, the default before the splayed one; issue 9's robustness target; `results/priors/splay/README.md` holds the 20-trial table).
//! The splayed platform prior (`assets/mptg/platform-splay.toml`) likewise keeps every checkpoint.
//! Release mode: about 20 s.

use lunar_env::{
    Env, JumpEnv, JumpSettings, OBS_DIM, Perturbation, ResetSettings, Task, run_trials,
};
use lunar_mptg::MainPoints;

fn splayed() -> JumpSettings {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/mptg/splay.toml");
    JumpSettings {
        main_points: MainPoints::from_toml_file(path).unwrap(),
        ..JumpSettings::default()
    }
}

/// The paper-shaped prior, hips at 0.
fn paper() -> JumpSettings {
    JumpSettings {
        main_points: MainPoints::paper_a1(),
        ..JumpSettings::default()
    }
}

#[test]
fn the_splayed_prior_is_the_default() {
    assert_eq!(splayed(), JumpSettings::default());
    assert_ne!(paper(), JumpSettings::default());
}

/// Lateral distance (m) between the right and left feet after the reset's settling (legs
/// FR, FL, RR, RL), and the hip angles (rad).
fn stance(settings: JumpSettings) -> (f64, [f64; 4]) {
    let mut env = JumpEnv::new(settings).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(0, &mut obs).unwrap();
    let s = env.state();
    let width =
        0.5 * ((s.foot_pos[1][1] - s.foot_pos[0][1]) + (s.foot_pos[3][1] - s.foot_pos[2][1]));
    (width, [s.q[0], s.q[3], s.q[6], s.q[9]])
}

#[test]
fn splayed_prior_stands_wider_with_mirrored_hips() {
    let splay = splayed().main_points.hip_splay;
    assert!(splay > 0.1, "{splay}");
    let (narrow, hips0) = stance(paper());
    let (wide, hips) = stance(splayed());
    for h in hips0 {
        assert!(h.abs() < 0.01, "paper hip {h}");
    }
    for (h, sign) in hips.iter().zip([-1.0, 1.0, -1.0, 1.0]) {
        assert!(
            (h - sign * splay).abs() < 0.02,
            "splayed hip {h}, target {}",
            sign * splay
        );
    }
    // each foot ≈ 0.3 m below its hip swings out by ≈ 0.3 · sin(splay)
    assert!(
        wide - narrow > 0.05,
        "feet {wide:.3} m apart against {narrow:.3} m"
    );
}

/// A random per-step residual of ±`rad` on every joint, nothing else perturbed.
fn residual(rad: f64) -> Perturbation {
    Perturbation {
        residual_noise: rad,
        ..Perturbation::default()
    }
}

#[test]
fn splayed_prior_survives_the_residual_that_fells_the_paper_prior() {
    let noise = residual(0.01);
    let wide = run_trials(&splayed(), &noise, 10, 20, 0).unwrap();
    let narrow = run_trials(&paper(), &noise, 10, 20, 0).unwrap();
    eprintln!(
        "survived 20 jumps: splayed {}/10, paper {}/10",
        wide.survived, narrow.survived
    );
    assert!(
        wide.survived >= 9,
        "splayed: {}/10 survive 20 jumps",
        wide.survived
    );
    assert!(
        narrow.survived <= 3,
        "paper: {}/10 survive 20 jumps",
        narrow.survived
    );
    assert!(wide.apex.mean > 1.9, "splayed apex {:.3} m", wide.apex.mean);
}

/// The platform task with reset noise (that of the 3M-DRL configs) on `points`.
fn platform(points: Option<&str>) -> JumpSettings {
    let mut s = JumpSettings::for_task(Task::Platform);
    s.reset = ResetSettings {
        joint_noise: 0.01,
        attitude_noise: 0.01,
        angular_velocity_noise: 0.05,
        phase_window: 0.1,
        ..ResetSettings::default()
    };
    if let Some(p) = points {
        let path = format!("{}/../../assets/mptg/{p}", env!("CARGO_MANIFEST_DIR"));
        s.main_points = MainPoints::from_toml_file(path).unwrap();
    }
    s
}

#[test]
fn splayed_platform_prior_passes_every_checkpoint_under_the_residual() {
    let noise = residual(0.01);
    let wide = run_trials(&platform(Some("platform-splay.toml")), &noise, 10, 10, 0).unwrap();
    let narrow = run_trials(&platform(None), &noise, 10, 10, 0).unwrap();
    let (w, n) = (wide.checkpoints.unwrap(), narrow.checkpoints.unwrap());
    assert!(
        (w.landed_on_platform, w.jumped_off, w.kept_jumping) == (10, 10, 10),
        "splayed: {w:?}"
    );
    // measured: 9/10 and 2/10 reach 10 jumps; the unsplayed prior keeps jumping in 6/10
    assert!(n.kept_jumping <= 8, "unsplayed: {n:?}");
    assert!(
        wide.survived >= 8,
        "splayed: {}/10 reach 10 jumps",
        wide.survived
    );
    assert!(
        narrow.survived <= 4,
        "unsplayed: {}/10 reach 10 jumps",
        narrow.survived
    );
    assert!(wide.apex.mean > 1.4, "splayed apex {:.3} m", wide.apex.mean);
}

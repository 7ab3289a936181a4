//! The splayed prior (`assets/mptg/splay.toml`, `MainPoints::hip_splay`): the feet stand wider,
//! and MPTG alone survives the random ±0.01 rad per-step residual that fells the default
//! (issue 9's robustness target; `results/priors/splay/README.md` holds the 20-trial table).
//! Release mode: about 15 s.

use lunar_env::{Env, JumpEnv, JumpSettings, OBS_DIM, Perturbation, run_trials};
use lunar_mptg::MainPoints;

fn splayed() -> JumpSettings {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/mptg/splay.toml");
    JumpSettings {
        main_points: MainPoints::from_toml_file(path).unwrap(),
        ..JumpSettings::default()
    }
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
    let (narrow, hips0) = stance(JumpSettings::default());
    let (wide, hips) = stance(splayed());
    for h in hips0 {
        assert!(h.abs() < 0.01, "default hip {h}");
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

#[test]
fn splayed_prior_survives_the_residual_that_fells_the_default() {
    let noise = Perturbation {
        residual_noise: 0.01,
        ..Perturbation::default()
    };
    let wide = run_trials(&splayed(), &noise, 10, 20, 0).unwrap();
    let narrow = run_trials(&JumpSettings::default(), &noise, 10, 20, 0).unwrap();
    assert!(
        wide.survived >= 9,
        "splayed: {}/10 survive 20 jumps",
        wide.survived
    );
    assert!(
        narrow.survived <= 3,
        "default: {}/10 survive 20 jumps",
        narrow.survived
    );
    assert!(wide.apex.mean > 1.9, "splayed apex {:.3} m", wide.apex.mean);
}

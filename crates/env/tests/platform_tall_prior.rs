//! The 1.5 m platform prior (`assets/mptg/platform-1.5m.toml`, issue 22 item 5): MPTG alone
//! (zero residual, the recipes' reset noise) lands on a 1.5 m box (3.75× the A1's body height),
//! jumps off it and keeps jumping without a fall, and does the same on the paper's 1 m box;
//! the 1 m box's splayed prior (`assets/mptg/platform-splay.toml`) hits the 1.5 m box's front.
//! `results/platform-1.5m/README.md` holds the 10-episode, 20-jump tables. Release mode: ~2 s.

use lunar_env::{JumpEnv, JumpSettings, ResetSettings, Task, noisy_episode, time_for_jumps};
use lunar_mptg::MainPoints;

/// Onto the platform, off it, two ground jumps.
const JUMPS: usize = 4;

fn points(name: &str) -> MainPoints {
    let path = format!("{}/../../assets/mptg/{name}", env!("CARGO_MANIFEST_DIR"));
    MainPoints::from_toml_file(&path).unwrap()
}

/// The platform task with a box `height` (m) high, the recipes' reset noise and `points`.
fn platform(height: f64, points: MainPoints) -> JumpSettings {
    let mut s = JumpSettings {
        reset: ResetSettings {
            joint_noise: 0.01,
            attitude_noise: 0.01,
            angular_velocity_noise: 0.05,
            phase_window: 0.1,
            ..ResetSettings::default()
        },
        main_points: points,
        ..JumpSettings::for_task(Task::Platform)
    };
    s.platform.height = height;
    s.time_limit = time_for_jumps(JUMPS, s.main_points.period);
    s
}

#[test]
fn tall_prior_alone_passes_the_three_checkpoints_on_both_boxes() {
    for height in [1.5, 1.0] {
        let settings = platform(height, points("platform-1.5m.toml"));
        let p = settings.platform;
        let mut env = JumpEnv::new(settings).unwrap();
        for seed in [3, 11] {
            let (m, _) = noisy_episode(&mut env, seed, 0.0, JUMPS, |_, _| {}).unwrap();
            let c = m.checkpoints.expect("platform checkpoints");
            let at = format!("box {height} m, seed {seed}");
            assert!(!m.fell, "{at}: fell at {:?} s", m.fall_t);
            assert!(
                c.landed_on_platform && c.jumped_off && c.kept_jumping,
                "{at}: {c:?}"
            );
            // The trunk lands at least 0.3 m inside both edges of the top (feet span ±0.2 m).
            let x = m.jumps[0].touchdown_xy[0];
            let (near, far) = (p.distance, p.distance + p.length);
            assert!(
                x - near >= 0.3 && far - x >= 0.3,
                "{at}: landing x {x:.3} m, top {near}..{far} m"
            );
        }
    }
}

#[test]
fn the_one_metre_prior_hits_the_tall_box() {
    let mut env = JumpEnv::new(platform(1.5, points("platform-splay.toml"))).unwrap();
    let (m, _) = noisy_episode(&mut env, 3, 0.0, JUMPS, |_, _| {}).unwrap();
    let c = m.checkpoints.expect("platform checkpoints");
    assert!(m.fell && !c.landed_on_platform, "{c:?}, fell {}", m.fell);
    // It falls in the first jump, before it could reach the top.
    assert!(
        m.fall_t.is_some_and(|t| t < 2.0),
        "fall at {:?} s",
        m.fall_t
    );
}

//! The reward pays for jumping: scripted rollouts of the plane task (zero residual, the task's
//! default settings, the same episode length) ranked by their return. The regression test of
//! "the reward pays more for a lower hop" (the old reconstruction scored a 0.64 m gait 1718
//! against 1457 for the 0.95 m gait).

use lunar_env::{JumpEnv, JumpSettings, Perturbation, noisy_episode};
use lunar_mptg::{ClockMode, MainPoints};

/// Episode length (s) of every rollout.
const EPISODE: f64 = 36.0;

fn gait(name: &str) -> MainPoints {
    let path = format!(
        "{}/../../tests/fixtures/gaits/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    MainPoints::from_toml_file(path).unwrap()
}

/// (return, mean apex, jumps, fell) of one episode of `EPISODE` s (no stop at a jump count).
fn rollout(
    points: MainPoints,
    p: Perturbation,
    clock: ClockMode,
    seed: u64,
) -> (f64, f64, usize, bool) {
    let mut s = JumpSettings {
        main_points: points,
        time_limit: EPISODE,
        clock,
        ..JumpSettings::default()
    };
    s = p.apply(&s);
    let mut env = JumpEnv::new(s).unwrap();
    let (m, ret) = noisy_episode(&mut env, seed, p.residual_noise, usize::MAX, |_, _| {}).unwrap();
    (ret, m.apex.mean, m.jumps.len(), m.fell)
}

#[test]
fn higher_jumps_earn_more_and_falls_earn_least() {
    let none = Perturbation::default();
    let td = ClockMode::Touchdown;
    let high = rollout(gait("high_1.85m"), none, td, 0);
    let mid = rollout(gait("paper_0.95m"), none, td, 0);
    let hop = rollout(gait("hop_0.64m"), none, td, 0);
    for (name, r, apex) in [("high", high, 1.8), ("mid", mid, 0.9), ("hop", hop, 0.6)] {
        assert!(!r.3, "{name} must land upright: {r:?}");
        assert!(r.1 > apex && r.1 < apex + 0.1, "{name} apex {}", r.1);
    }
    assert!(high.0 > mid.0, "high {high:?} vs 0.95 m {mid:?}");
    assert!(mid.0 > hop.0, "0.95 m {mid:?} vs hop {hop:?}");
    // Falls: the paper's open-loop clock at friction 0.6 (falls in its first jumps), the high
    // gait under a ±0.02 rad per-step residual (falls after a few jumps), the hop on ice.
    let falls = [
        rollout(
            gait("paper_0.95m"),
            Perturbation {
                friction: Some(0.6),
                ..none
            },
            ClockMode::OpenLoop,
            0,
        ),
        rollout(
            gait("high_1.85m"),
            Perturbation {
                residual_noise: 0.02,
                ..none
            },
            td,
            2,
        ),
        rollout(
            gait("hop_0.64m"),
            Perturbation {
                friction: Some(0.2),
                ..none
            },
            td,
            0,
        ),
    ];
    for f in falls {
        assert!(f.3, "the scenario must fall: {f:?}");
        assert!(
            f.0 < hop.0,
            "a fall {f:?} must earn less than the hop {hop:?}"
        );
    }
    println!(
        "returns over {EPISODE} s: high {high:?}, 0.95 m {mid:?}, hop {hop:?}, falls {falls:?}"
    );
}

//! The default main points jump open loop: MPTG alone (zero residual, PD tracking, the
//! touchdown clock) on the plane under lunar gravity — at least 5 consecutive jumps without a
//! fall, mean apex (trunk z above the ground it left) ≥ 0.95 m, every non-foot collision shape
//! ≥ 3 cm from the ground. Release mode: about 0.5 s of runtime.

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, Stage, time_for_jumps};

const JUMPS: usize = 6;

#[test]
fn default_mptg_alone_jumps_on_the_plane() {
    let mut settings = JumpSettings::default();
    settings.time_limit = time_for_jumps(JUMPS, settings.main_points.period);
    let mut env = JumpEnv::new(settings).unwrap();
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(0, &mut obs).unwrap();
    let mut stages = vec![env.stage()];
    loop {
        let tr = env.step(&[0.0; ACT_DIM], &mut obs).unwrap();
        if *stages.last().unwrap() != env.stage() {
            stages.push(env.stage());
        }
        if tr.terminated || tr.truncated || env.tracker().jumps().len() >= JUMPS {
            break;
        }
    }
    let m = env.metrics();
    assert!(
        env.min_clearance() >= 0.03,
        "non-foot clearance {:.4} m",
        env.min_clearance()
    );
    eprintln!(
        "{} jumps, fell {}, apex {:.3} ± {:.3} m [{:.3}, {:.3}], distance {:.3} ± {:.3} m",
        m.jumps.len(),
        m.fell,
        m.apex.mean,
        m.apex.std,
        m.apex.min,
        m.apex.max,
        m.distance.mean,
        m.distance.std
    );
    assert!(
        !m.fell,
        "fell at {:?} after {} jumps",
        m.fall_t, m.jumps_before_fall
    );
    assert!(m.jumps_before_fall >= 5, "{} jumps", m.jumps_before_fall);
    assert!(m.apex.mean >= 0.95, "mean apex {:.3} m", m.apex.mean);
    // One jump per cycle, each going through the four stages in order.
    assert!(
        m.jumps.len() <= JUMPS + 1,
        "{} jumps: landing bounces?",
        m.jumps.len()
    );
    let cycle = [
        Stage::Takeoff,
        Stage::Flight,
        Stage::Landing,
        Stage::Recovery,
    ];
    for (k, s) in stages.iter().enumerate() {
        assert_eq!(*s, cycle[k % 4], "stage sequence {stages:?}");
    }
    assert!(stages.len() >= 4 * 5, "{stages:?}");
}

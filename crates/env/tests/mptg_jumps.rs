//! The default main points jump open loop: MPTG alone (zero residual, PD tracking, the
//! touchdown clock) on the plane under lunar gravity — all 6 jumps without a fall, one jump per
//! cycle, every non-foot collision shape ≥ 3 cm from the ground, apexes within 1 cm of each
//! other, and the mean apex (trunk z above the ground it left) near PyBullet's on the same
//! prior (the committed fixtures of `scripts/reference/pybullet_jump.py`; our task's compliant
//! contact lands above PyBullet's rigid one, see `pybullet_jump.rs`). The default is the
//! splayed prior (measured: apex 2.103 m, 3.04 % above PyBullet's, spread 2 mm; bound 3.5 %);
//! the paper's prior, pinned, keeps its own test (2.22 %; bound 3 %). The bound was
//! `apex ≥ 0.95 m` and 5 jumps before, for priors that jump 2.1 m. Release mode: about 0.5 s.

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, Stage, time_for_jumps};
use lunar_mptg::MainPoints;

const JUMPS: usize = 6;

/// The PyBullet fixtures, one per committed prior.
const FIXTURES: [&str; 2] = ["jump_pb.json", "jump_pb_splay.json"];
/// Mean apex tolerance relative to PyBullet's, the default (splayed) prior: measured 3.04 %.
const APEX_REL_DEFAULT: f64 = 0.035;
/// The same for the paper's prior: measured 2.22 %.
const APEX_REL_PAPER: f64 = 0.03;
/// Largest spread (m) of the apexes of one episode: measured 2 mm (splayed), 3 mm (paper).
const APEX_SPREAD: f64 = 0.01;

/// PyBullet's mean apex height over the fixture made with `points`.
fn pybullet_mean_apex(points: &MainPoints) -> f64 {
    for name in FIXTURES {
        let path = format!("{}/../../tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let fx: serde_json::Value = serde_json::from_str(&text).expect("fixture JSON");
        let mp: MainPoints = serde_json::from_value(fx["main_points"].clone()).expect("points");
        if &mp == points {
            let apex: Vec<f64> = fx["jumps"]
                .as_array()
                .expect("jumps")
                .iter()
                .map(|j| j["apex_height"].as_f64().expect("apex_height"))
                .collect();
            return apex.iter().sum::<f64>() / apex.len() as f64;
        }
    }
    panic!(
        "no PyBullet fixture among {FIXTURES:?} has these main points: regenerate one \
         (python3 scripts/reference/pybullet_jump.py --main-points FILE --out tests/fixtures/…)"
    )
}

#[test]
fn default_mptg_alone_jumps_on_the_plane() {
    let settings = JumpSettings::default();
    assert_eq!(settings.main_points, MainPoints::default_a1());
    assert!(settings.main_points.hip_splay > 0.1, "the splayed prior");
    alone_on_the_plane(settings, APEX_REL_DEFAULT);
}

#[test]
fn paper_mptg_alone_jumps_on_the_plane() {
    let settings = JumpSettings {
        main_points: MainPoints::paper_a1(),
        ..JumpSettings::default()
    };
    alone_on_the_plane(settings, APEX_REL_PAPER);
}

/// MPTG alone for [`JUMPS`] jumps under `settings`; mean apex within `apex_rel` of PyBullet's.
fn alone_on_the_plane(mut settings: JumpSettings, apex_rel: f64) {
    let reference = pybullet_mean_apex(&settings.main_points);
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
    assert!(
        m.jumps_before_fall >= JUMPS,
        "{} jumps",
        m.jumps_before_fall
    );
    assert!(
        m.apex.max - m.apex.min <= APEX_SPREAD,
        "apex spread {:.4} m",
        m.apex.max - m.apex.min
    );
    let rel = (m.apex.mean - reference).abs() / reference;
    eprintln!(
        "mean apex {:.4} m, PyBullet {reference:.4} m: {:.2} %",
        m.apex.mean,
        100.0 * rel
    );
    assert!(
        rel <= apex_rel,
        "mean apex {:.3} m vs PyBullet's {reference:.3} m ({:.2} % > {:.1} %)",
        m.apex.mean,
        100.0 * rel,
        100.0 * apex_rel
    );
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

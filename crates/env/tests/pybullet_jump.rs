//! The plane jump vs our PyBullet fixture `tests/fixtures/jump_pb.json`
//! (`scripts/reference/pybullet_jump.py`, pybullet 3.2.7): the prior alone (zero residual) with
//! the task's PD law, reset and targets, the fixture's own main points and clock.
//!
//! Tolerances (issue 9, item 7), first three jumps: apex height within 1 % of PyBullet's;
//! liftoff and touchdown within 15 ms, each timed from the previous touchdown (t = 0 for the
//! first jump). Under the touchdown clock the prior restarts its cycle at every touchdown, so
//! a jump's own timing is measured from there; absolute times add up the earlier jumps'
//! differences and are printed, not checked.
//!
//! PyBullet's rigid contact is matched by ours when ours is stiff and resolved finely: with the
//! task's default compliant contact (1e5 N/m at 1 ms) the hard push of the default prior sinks
//! the feet a few millimetres more and our apex comes out ≈ 2 % higher (touchdowns ≈ 35 ms
//! later). A stiffer contact finely resolved matches PyBullet's rigid one: measured on the
//! default prior (worst of three jumps, apex / timing), 3× at 0.5 ms 0.31 % / 8.0 ms, 5× at
//! 0.5 ms 1.06 % / 21.5 ms, 5× at 0.25 ms 0.22 % / 6.0 ms, 10× at 0.25 ms 0.81 % / 17.2 ms. The
//! first test checks the closest of these (5× at 0.25 ms: a contact chosen to match the peer,
//! so the test checks the PD law, targets, reset and clock, not the contact model); the second
//! bounds the default contact's gap (3 %, 50 ms) so that it cannot grow unnoticed.
//!
//! "The default prior" below is the paper-shaped one (`assets/mptg/paper.toml`, the default when
//! the fixture was made; the splayed default has its own fixture, below). Regenerate after
//! changing those main points or the task settings:
//! `python3 scripts/reference/pybullet_jump.py --out tests/fixtures/jump_pb.json`.

use lunar_env::metrics::MIN_RISE;
use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM};
use lunar_mptg::{ClockMode, MainPoints};
use serde_json::Value;

/// The committed fixture; `PYBULLET_JUMP_FIXTURE=path` compares another one (e.g. a candidate
/// prior's, written by the script with `--main-points FILE --out path`).
const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../tests/fixtures/jump_pb.json"
);
/// Jumps compared.
const JUMPS: usize = 3;
/// Apex tolerance, relative to PyBullet's apex.
const APEX_REL: f64 = 0.01;
/// Liftoff / touchdown tolerance (s), each from the previous touchdown.
const TIMING: f64 = 0.015;
/// Touchdown roll tolerance (rad); measured with the stiff contact ≤ 0.018 rad on both priors.
const ATT_ROLL: f64 = 0.03;
/// Touchdown pitch tolerance (rad), the default prior; measured ≤ 0.064 rad (ours −0.255,
/// −0.189, −0.194 against PyBullet's −0.191, −0.141, −0.151).
const ATT_PITCH_DEFAULT: f64 = 0.1;
/// Touchdown pitch tolerance (rad), the splayed prior; measured ≤ 0.223 rad (ours +0.048,
/// +0.066, +0.064 against PyBullet's +0.271, +0.278, +0.277): the engines' spin gap.
const ATT_PITCH_SPLAY: f64 = 0.3;

fn fixture() -> Value {
    let path = std::env::var("PYBULLET_JUMP_FIXTURE").unwrap_or_else(|_| FIXTURE.to_string());
    read_fixture(&path)
}

/// The splayed prior's fixture (`assets/mptg/splay.toml`, hips 0.143 rad outward):
/// `python3 scripts/reference/pybullet_jump.py --main-points assets/mptg/splay.toml --out
/// tests/fixtures/jump_pb_splay.json`.
const SPLAY_FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../tests/fixtures/jump_pb_splay.json"
);

fn read_fixture(path: &str) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).expect("fixture JSON")
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("fixture: `{key}` is not a number"))
}

/// The fixture's jumps as (liftoff, touchdown, apex height).
fn fixture_jumps(fx: &Value) -> Vec<(f64, f64, f64)> {
    fx["jumps"]
        .as_array()
        .expect("fixture: `jumps`")
        .iter()
        .map(|j| {
            (
                num(j, "liftoff_t"),
                num(j, "touchdown_t"),
                num(j, "apex_height"),
            )
        })
        .collect()
}

/// The default task with the fixture's main points and clock.
fn settings_of(fx: &Value) -> JumpSettings {
    let mut s = JumpSettings::default();
    s.main_points =
        serde_json::from_value::<MainPoints>(fx["main_points"].clone()).expect("main_points");
    s.clock = serde_json::from_value::<ClockMode>(fx["clock"].clone()).expect("clock");
    s.time_limit = num(fx, "duration") + s.main_points.period;
    s
}

/// The fixture's trunk (roll, pitch) at each touchdown (rad).
fn fixture_attitudes(fx: &Value) -> Vec<(f64, f64)> {
    fx["jumps"]
        .as_array()
        .expect("fixture: `jumps`")
        .iter()
        .map(|j| (num(j, "touchdown_roll"), num(j, "touchdown_pitch")))
        .collect()
}

/// (liftoff, touchdown, apex height) per jump, (roll, pitch) per touchdown, the fall time.
type OurJumps = (Vec<(f64, f64, f64)>, Vec<(f64, f64)>, Option<f64>);

/// Our prior-alone rollout until `n` jumps, a fall or the time limit: the jumps completed
/// before any fall as (liftoff, touchdown, apex height), the trunk (roll, pitch) at each
/// touchdown, and the fall time. The prior alone acts at every physics step whatever the
/// control period, so the control period is set to one physics step: the state after each
/// `step` is the touchdown sample's.
fn our_jumps(mut settings: JumpSettings, n: usize) -> OurJumps {
    settings.control_dt = settings.sim.dt;
    let mut env = JumpEnv::new(settings).expect("env");
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(0, &mut obs).expect("reset");
    let mut attitudes = Vec::new();
    loop {
        let tr = env.step(&[0.0; ACT_DIM], &mut obs).expect("step");
        if env.tracker().jumps().len() > attitudes.len() {
            let rpy = env.state().rpy;
            attitudes.push((rpy[0], rpy[1]));
        }
        if env.tracker().jumps().len() >= n || tr.terminated || tr.truncated {
            break;
        }
    }
    let m = env.metrics();
    let jumps = m.jumps[..m.jumps_before_fall]
        .iter()
        .map(|j| (j.liftoff_t, j.touchdown_t, j.apex_height))
        .collect();
    (jumps, attitudes, m.fall_t)
}

/// Liftoff and touchdown of each jump measured from the previous touchdown.
fn per_cycle(jumps: &[(f64, f64, f64)]) -> Vec<(f64, f64)> {
    let mut prev = 0.0;
    jumps
        .iter()
        .map(|&(lo, td, _)| {
            let r = (lo - prev, td - prev);
            prev = td;
            r
        })
        .collect()
}

#[test]
fn fixtures_were_made_with_the_default_task_settings() {
    fixture_has_the_default_task_settings(&fixture());
    fixture_has_the_default_task_settings(&read_fixture(SPLAY_FIXTURE));
}

fn fixture_has_the_default_task_settings(fx: &Value) {
    let st = &fx["settings"];
    let d = JumpSettings::default();
    let env = JumpEnv::new(d.clone()).expect("env");
    let act = env.world().actuation();
    let uniform = |g: &[f64]| g.iter().all(|&x| x == g[0]).then_some(g[0]);
    let expected = [
        ("gravity", d.sim.gravity_magnitude()),
        ("dt", d.sim.dt),
        ("control_dt", d.control_dt),
        ("kp", uniform(&act.kp).expect("one Kp on every joint")),
        ("kd", uniform(&act.kd).expect("one Kd on every joint")),
        ("friction", d.sim.contact.friction),
        ("settle_time", d.settle_time),
        ("spawn_clearance", d.spawn_clearance),
        ("contact_force", d.stages.contact_force),
        ("liftoff_time", d.stages.liftoff_time),
        ("min_rise", MIN_RISE),
        ("fall_contacts", d.fall_contacts as f64),
    ];
    for (k, v) in expected {
        let f = num(st, k);
        assert!(
            (f - v).abs() <= 1e-12 * v.abs().max(1.0),
            "fixture made with {k} = {f}, the task's default is {v}: regenerate it \
             (python3 scripts/reference/pybullet_jump.py --out tests/fixtures/jump_pb.json)"
        );
    }
    assert_eq!(
        st["velocity_feedforward"].as_bool(),
        Some(d.velocity_feedforward)
    );
    assert!(d.sim.actuation.clip_to_effort, "the script clips to effort");
    let mp = settings_of(fx).main_points;
    if mp != d.main_points {
        eprintln!(
            "note: the fixture's main points are not the current default; compared as recorded"
        );
    }
}

/// Stiffness and damping scale, and physics step (s), of the contact matched to PyBullet's.
const STIFF: (f64, f64) = (5.0, 0.00025);

/// The fixture's settings with the contact matched to PyBullet's ([`STIFF`]).
fn stiff(fx: &Value) -> JumpSettings {
    let mut s = settings_of(fx);
    s.sim.contact.stiffness *= STIFF.0;
    s.sim.contact.damping *= STIFF.0;
    s.sim.dt = STIFF.1;
    s
}

#[test]
fn jump_matches_pybullet_first_three_jumps_with_a_stiff_contact() {
    let fx = fixture();
    compare(&fx, stiff(&fx), APEX_REL, TIMING);
}

#[test]
fn default_contact_stays_within_3_percent_of_pybullet() {
    let fx = fixture();
    compare(&fx, settings_of(&fx), 0.03, 0.05);
}

/// The splayed prior (hips outward) against PyBullet with the same targets: measured, stiff
/// contact apex 0.10 % / timing 14.7 ms (worst of three jumps), the same tolerances as the
/// default's.
#[test]
fn splayed_prior_matches_pybullet_with_a_stiff_contact() {
    let fx = read_fixture(SPLAY_FIXTURE);
    assert!(
        settings_of(&fx).main_points.hip_splay > 0.1,
        "not a splayed fixture"
    );
    compare(&fx, stiff(&fx), APEX_REL, TIMING);
}

/// With the task's compliant default contact the splayed prior's push sinks the feet more
/// than PyBullet's rigid contact: measured apex +3.09 %, touchdown +64 ms (the default prior:
/// ≈ 2 %, 35 ms). Bounded so the gap cannot grow unnoticed.
#[test]
fn splayed_prior_default_contact_stays_within_4_percent_of_pybullet() {
    let fx = read_fixture(SPLAY_FIXTURE);
    compare(&fx, settings_of(&fx), 0.04, 0.08);
}

/// Our jumps under `settings` against the fixture `fx`'s: apex within `apex_rel`, liftoff and
/// touchdown within `timing` (s) of each from the previous touchdown.
fn compare(fx: &Value, settings: JumpSettings, apex_rel_tol: f64, timing: f64) {
    let pb = fixture_jumps(fx);
    let (ours, _, our_fall) = our_jumps(settings, JUMPS);
    let (pc_ours, pc_pb) = (per_cycle(&ours), per_cycle(&pb));
    let mut worst = (0.0f64, 0.0f64);
    let mut failures = Vec::new();
    let pairs = ours.iter().zip(&pb).zip(pc_ours.iter().zip(&pc_pb));
    for (k, ((o, p), (co, cp))) in pairs.take(JUMPS).enumerate() {
        let apex_rel = (o.2 - p.2) / p.2;
        let (d_lo, d_td) = (co.0 - cp.0, co.1 - cp.1);
        println!(
            "jump {}: apex {:.4} vs PB {:.4} m ({:+.2} %); liftoff {:.3} vs {:.3} s, touchdown \
             {:.3} vs {:.3} s; from the previous touchdown: liftoff {:+.1} ms, touchdown {:+.1} ms",
            k + 1,
            o.2,
            p.2,
            100.0 * apex_rel,
            o.0,
            p.0,
            o.1,
            p.1,
            1e3 * d_lo,
            1e3 * d_td
        );
        worst = (
            worst.0.max(apex_rel.abs()),
            worst.1.max(d_lo.abs().max(d_td.abs())),
        );
        if apex_rel.abs() > apex_rel_tol {
            failures.push(format!("jump {}: apex {:+.2} %", k + 1, 100.0 * apex_rel));
        }
        if d_lo.abs() > timing || d_td.abs() > timing {
            failures.push(format!(
                "jump {}: liftoff {:+.1} ms, touchdown {:+.1} ms",
                k + 1,
                1e3 * d_lo,
                1e3 * d_td
            ));
        }
    }
    println!(
        "worst: apex {:.2} %, timing {:.1} ms",
        100.0 * worst.0,
        1e3 * worst.1
    );
    if pb.len() < JUMPS {
        let fall = fx["fall_t"].as_f64();
        failures.push(format!("PyBullet: {} jumps (fall at {fall:?})", pb.len()));
    }
    if ours.len() < JUMPS {
        failures.push(format!("ours: {} jumps (fall at {our_fall:?})", ours.len()));
    }
    assert!(failures.is_empty(), "off PyBullet: {}", failures.join("; "));
}

/// Our touchdown attitudes against the fixture's: |Δroll| ≤ `roll_tol`, |Δpitch| ≤
/// `pitch_tol` (rad) at each of the first three touchdowns; prints the measured gaps.
fn compare_attitude(fx: &Value, settings: JumpSettings, roll_tol: f64, pitch_tol: f64) {
    let pb = fixture_attitudes(fx);
    let (_, ours, _) = our_jumps(settings, JUMPS);
    assert!(
        pb.len() >= JUMPS && ours.len() >= JUMPS,
        "touchdowns: PyBullet {}, ours {}",
        pb.len(),
        ours.len()
    );
    let mut failures = Vec::new();
    for (k, (o, p)) in ours.iter().zip(&pb).take(JUMPS).enumerate() {
        let (dr, dp) = (o.0 - p.0, o.1 - p.1);
        println!(
            "touchdown {}: roll {:+.3} vs PB {:+.3}, pitch {:+.3} vs PB {:+.3} rad",
            k + 1,
            o.0,
            p.0,
            o.1,
            p.1
        );
        if dr.abs() > roll_tol || dp.abs() > pitch_tol {
            failures.push(format!(
                "touchdown {}: Δroll {dr:+.3}, Δpitch {dp:+.3} rad",
                k + 1
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "attitude off PyBullet: {}",
        failures.join("; ")
    );
}

/// The trunk attitude at touchdown, the quantity the engines disagree on (issue 26): the
/// default prior with the stiff contact matched to PyBullet's.
#[test]
fn touchdown_attitude_matches_pybullet_with_a_stiff_contact() {
    let fx = fixture();
    compare_attitude(&fx, stiff(&fx), ATT_ROLL, ATT_PITCH_DEFAULT);
}

/// The splayed prior: PyBullet lands nose-down (+0.27 rad), ours with the stiff contact less
/// so; bounded so the gap cannot grow unnoticed.
#[test]
fn splayed_prior_touchdown_attitude_stays_near_pybullet_with_a_stiff_contact() {
    let fx = read_fixture(SPLAY_FIXTURE);
    compare_attitude(&fx, stiff(&fx), ATT_ROLL, ATT_PITCH_SPLAY);
}

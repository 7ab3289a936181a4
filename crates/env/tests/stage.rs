//! The stage machine on scripted trajectories with known stage times.

use lunar_env::{Stage, StageChange, StageMachine, StageSample, StageSettings};

const DT: f64 = 1e-3;
const G: f64 = 1.633;
/// Allowed slack on a stage time: two samples (the rules use strict "> 0.1 s").
const TOL: f64 = 2.0 * DT;

/// A scripted lunar jump, period 3 s: stand until 0.5 s, fly with v0 = g (apex at 1.5 s,
/// touchdown 2.5 s at −g·1 m/s), the descent braked linearly to 0 at 2.7 s, then at rest.
fn scripted(t: f64) -> StageSample {
    let stand = [5.0; 4];
    let (vz, forces) = if t < 0.5 {
        (0.0, stand)
    } else if t < 2.5 {
        (G - G * (t - 0.5), [0.0; 4])
    } else if t < 2.7 {
        (-G * (1.0 - (t - 2.5) / 0.2), [10.0; 4])
    } else {
        (0.0, stand)
    };
    StageSample {
        t,
        vz,
        foot_forces: forces,
        cycle_wrapped: false,
    }
}

fn run(mut sample: impl FnMut(f64) -> StageSample, t_end: f64, period: f64) -> Vec<StageChange> {
    let mut m = StageMachine::new(StageSettings::default());
    let mut changes = Vec::new();
    let n = (t_end / DT).round() as usize;
    for k in 1..=n {
        let t = k as f64 * DT;
        let mut s = sample(t);
        s.cycle_wrapped = (t / period).floor() > ((t - DT) / period).floor();
        if let Some(c) = m.update(&s) {
            changes.push(c);
        }
    }
    changes
}

fn assert_change(c: &StageChange, from: Stage, to: Stage, t: f64) {
    assert_eq!((c.from, c.to), (from, to), "{c:?}");
    assert!((c.t - t).abs() <= TOL, "{c:?}: expected t ≈ {t}");
}

#[test]
fn scripted_jump_has_the_known_stage_times() {
    let changes = run(scripted, 3.5, 3.0);
    assert_eq!(changes.len(), 4, "{changes:?}");
    // Airborne from 0.5 s: flight once zero force has lasted > 0.1 s.
    assert_change(&changes[0], Stage::Takeoff, Stage::Flight, 0.6);
    // Apex: v_z = 0 at 0.5 + v0/g = 1.5 s.
    assert_change(&changes[1], Stage::Flight, Stage::Landing, 1.5);
    // |v_z| < 0.05 from 2.5 + 0.2·(1 − 0.05/g) s, for > 0.1 s.
    let settled = 2.5 + 0.2 * (1.0 - 0.05 / G);
    assert_change(&changes[2], Stage::Landing, Stage::Recovery, settled + 0.1);
    // Next MPTG cycle at 3.0 s.
    assert_change(&changes[3], Stage::Recovery, Stage::Takeoff, 3.0);
}

#[test]
fn short_contact_loss_is_not_a_flight() {
    // 80 ms without foot force (chatter) while standing: stays in takeoff.
    let changes = run(
        |t| StageSample {
            t,
            vz: 0.0,
            foot_forces: if (1.0..1.08).contains(&t) {
                [0.0; 4]
            } else {
                [5.0; 4]
            },
            cycle_wrapped: false,
        },
        2.0,
        3.0,
    );
    assert!(changes.is_empty(), "{changes:?}");
}

#[test]
fn sinking_with_the_feet_off_is_not_a_flight() {
    // A fast squat: no foot force for 0.3 s while the trunk sinks at up to 0.5 m/s.
    let changes = run(
        |t| StageSample {
            t,
            vz: if (0.2..0.5).contains(&t) {
                -(t - 0.2) * G
            } else {
                0.0
            },
            foot_forces: if (0.2..0.5).contains(&t) {
                [0.0; 4]
            } else {
                [5.0; 4]
            },
            cycle_wrapped: false,
        },
        1.0,
        3.0,
    );
    assert!(changes.is_empty(), "{changes:?}");
}

#[test]
fn touchdown_before_the_apex_ends_the_flight() {
    // Still rising when a foot hits (e.g. the platform edge) at 1.0 s.
    let changes = run(
        |t| StageSample {
            t,
            vz: 1.0,
            foot_forces: if (0.2..1.0).contains(&t) {
                [0.0; 4]
            } else {
                [5.0; 4]
            },
            cycle_wrapped: false,
        },
        1.2,
        10.0,
    );
    assert_change(&changes[0], Stage::Takeoff, Stage::Flight, 0.3);
    assert_change(&changes[1], Stage::Flight, Stage::Landing, 1.0);
}

#[test]
fn wrap_during_a_long_flight_makes_recovery_immediate() {
    // Same jump with a 2 s period: the cycle wraps at 2.0 s, during the landing stage, so
    // recovery hands over to takeoff with the next sample instead of waiting for 4.0 s.
    let changes = run(scripted, 3.5, 2.0);
    assert_eq!(changes.len(), 4, "{changes:?}");
    let settled = 2.5 + 0.2 * (1.0 - 0.05 / G) + 0.1;
    assert_change(&changes[2], Stage::Landing, Stage::Recovery, settled);
    assert_change(&changes[3], Stage::Recovery, Stage::Takeoff, settled + DT);
}

#[test]
fn a_wrap_before_liftoff_does_not_skip_recovery() {
    // Period 0.55 s: wraps at 0.55 (takeoff→flight happens at 0.6, so that wrap is during
    // takeoff) and at 1.1, 1.65, 2.2 (during flight/landing): recovery is immediate; the
    // wrap during takeoff alone would not have counted.
    let changes = run(scripted, 2.9, 0.55);
    assert_eq!(changes[0].to, Stage::Flight);
    assert_eq!(changes.len(), 4, "{changes:?}");
    assert_eq!(changes[3].to, Stage::Takeoff);
}

#[test]
fn rising_slowly_after_touchdown_is_not_descending() {
    // After the scripted touchdown the legs re-extend: the trunk rises at 0.08 m/s. The
    // descent speed max(0, −v_z) is 0, so recovery follows 0.1 s after the braking ended.
    let changes = run(
        |t| {
            let mut s = scripted(t);
            if t >= 2.7 {
                s.vz = 0.08;
            }
            s
        },
        3.5,
        3.0,
    );
    let settled = 2.5 + 0.2 * (1.0 - 0.05 / G);
    assert_change(&changes[2], Stage::Landing, Stage::Recovery, settled + 0.1);
}

#[test]
fn stage_settings_validate_names_the_field() {
    let bad = StageSettings {
        settle_speed: 0.0,
        ..StageSettings::default()
    };
    assert_eq!(bad.validate().unwrap_err().0, "settle_speed");
    let bad = StageSettings {
        liftoff_time: f64::NAN,
        ..StageSettings::default()
    };
    assert_eq!(bad.validate().unwrap_err().0, "liftoff_time");
    assert!(StageSettings::default().validate().is_ok());
}

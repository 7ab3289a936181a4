//! Error paths: a NaN target is rejected with the state unchanged; settings validation names
//! the bad field; TOML parsing with presets.

mod common;

use lunar_sim::{Gravity, GravityPreset, SimError, SimSettings, World};

#[test]
fn nan_target_leaves_state_unchanged() {
    let mut w = World::new(common::a1(), SimSettings::default()).unwrap();
    let mut q = w.q().clone();
    q[2] = 0.4;
    w.set_state(q.as_slice(), w.v().clone().as_slice(), 0.0)
        .unwrap();
    let mut targets = vec![0.0; 12];
    for _ in 0..10 {
        w.step(&targets).unwrap();
    }
    let (q0, v0, t0) = (w.q().clone(), w.v().clone(), w.time());
    targets[4] = f64::NAN;
    match w.step(&targets) {
        Err(SimError::NonFinite {
            what: "target",
            index: 4,
            ..
        }) => {}
        other => panic!("expected NonFinite target, got {other:?}"),
    }
    assert_eq!(w.q(), &q0);
    assert_eq!(w.v(), &v0);
    assert_eq!(w.time(), t0);
    targets[4] = f64::INFINITY;
    assert!(w.step(&targets).is_err());
    assert!(matches!(
        w.step(&targets[..11]),
        Err(SimError::Dimension { .. })
    ));
    assert_eq!(w.q(), &q0);
    let mut bad_q = q0.clone();
    bad_q[7] = f64::NAN;
    assert!(w.set_state(bad_q.as_slice(), v0.as_slice(), 0.0).is_err());
    assert_eq!(w.q(), &q0);
    targets[4] = 0.0;
    w.step(&targets).unwrap();
}

fn field_of(s: &SimSettings) -> String {
    match s.validate() {
        Err(SimError::InvalidSetting { field, .. }) => field,
        other => panic!("expected InvalidSetting, got {other:?}"),
    }
}

#[test]
fn validate_names_the_bad_field() {
    assert!(SimSettings::default().validate().is_ok());
    let mut s = SimSettings::default();
    s.dt = 0.0;
    assert_eq!(field_of(&s), "dt");
    let mut s = SimSettings::default();
    s.dt = f64::NAN;
    assert_eq!(field_of(&s), "dt");
    let mut s = SimSettings::default();
    s.gravity = Gravity::Value(-1.0);
    assert_eq!(field_of(&s), "gravity");
    let mut s = SimSettings::default();
    s.contact.stiffness = -5.0;
    assert_eq!(field_of(&s), "contact.stiffness");
    let mut s = SimSettings::default();
    s.contact.friction_velocity = 0.0;
    assert_eq!(field_of(&s), "contact.friction_velocity");
    let mut s = SimSettings::default();
    s.actuation.gains[0].kd = -1.0;
    assert_eq!(field_of(&s), "actuation.gains[0].kd");
    let mut s = SimSettings::default();
    s.terrain.boxes.push(lunar_sim::BoxSpec {
        center: [0.0; 3],
        size: [1.0, 0.0, 1.0],
    });
    assert_eq!(field_of(&s), "terrain.boxes[0].size[1]");
    assert!(World::new(common::a1(), s).is_err());
}

#[test]
fn toml_presets_and_values() {
    let s = SimSettings::from_toml("gravity = \"mars\"\ndt = 0.002\n[contact]\nfriction = 0.5\n")
        .unwrap();
    assert_eq!(s.gravity, Gravity::Preset(GravityPreset::Mars));
    assert_eq!(s.gravity_magnitude(), 3.721);
    assert_eq!(s.contact.friction, 0.5);
    assert_eq!(
        s.contact.stiffness,
        SimSettings::default().contact.stiffness
    );
    for (name, g) in [
        ("earth", 9.81),
        ("ceres", 0.28),
        ("moon", 1.633),
        ("lunar", 1.633),
    ] {
        assert_eq!(
            SimSettings::from_toml(&format!("gravity = \"{name}\""))
                .unwrap()
                .gravity_magnitude(),
            g
        );
    }
    assert_eq!(
        SimSettings::from_toml("gravity = 2.5")
            .unwrap()
            .gravity_magnitude(),
        2.5
    );
    assert!(matches!(
        SimSettings::from_toml("gravity = \"jupiter\""),
        Err(SimError::Parse(_))
    ));
    assert!(matches!(
        SimSettings::from_toml("dtt = 1"),
        Err(SimError::Parse(_))
    ));
    assert!(matches!(
        SimSettings::from_toml("dt = -1"),
        Err(SimError::InvalidSetting { .. })
    ));
    let round = SimSettings::from_toml(&SimSettings::default().to_toml()).unwrap();
    assert_eq!(round, SimSettings::default());
}

//! Standing 60 s under PD at lunar gravity: after settling (5 s) the trunk origin drifts by at
//! most 1 mm. Dropped from 2.5 m: no NaN, maximum penetration ≤ 1 cm.

mod common;

use lunar_sim::{DropOptions, SimSettings, drop_protocol, drop_world};

#[test]
fn stand_60s_no_drift() {
    let model = common::a1();
    let opts = DropOptions {
        height: 0.2686,
        ..DropOptions::default()
    };
    let (mut w, targets) = drop_world(&model, &SimSettings::default(), &opts).unwrap();
    let settle = 5000;
    for _ in 0..settle {
        w.step(&targets).unwrap();
    }
    let p0 = [w.q()[0], w.q()[1], w.q()[2]];
    let mut drift: f64 = 0.0;
    for _ in settle..60_000 {
        let info = w.step(&targets).unwrap();
        assert_eq!(info.feet_in_contact, 4);
        let d =
            ((w.q()[0] - p0[0]).powi(2) + (w.q()[1] - p0[1]).powi(2) + (w.q()[2] - p0[2]).powi(2))
                .sqrt();
        drift = drift.max(d);
    }
    let info = w.last_step();
    println!(
        "standing: settled z {:.5} m, drift over 5..60 s {:.4} mm, fn {:.3} N (m·g {:.3} N), penetration {:.4} mm",
        p0[2],
        1e3 * drift,
        info.normal_force_total,
        model.total_mass() * lunar_model::LUNAR_GRAVITY,
        1e3 * info.max_penetration
    );
    assert!(drift <= 1e-3, "drift {drift}");
    assert!((p0[2] - 0.2672).abs() < 1e-3, "settle height {}", p0[2]);
}

#[test]
fn drop_from_2_5m() {
    let model = common::a1();
    let log = drop_protocol(
        &model,
        &SimSettings::default(),
        &DropOptions {
            height: 2.5,
            friction: 0.8,
            duration: 5.0,
            ..DropOptions::default()
        },
    )
    .unwrap();
    assert!(
        log.rows
            .iter()
            .all(|r| r.z.is_finite() && r.joints.iter().all(|q| q.is_finite()))
    );
    println!(
        "2.5 m drop: max penetration {:.2} mm, final z {:.4} m, max nontactile contacts {}",
        1e3 * log.max_penetration,
        log.rows.last().unwrap().z,
        log.max_nontactile
    );
    assert!(log.max_penetration <= 0.01);
}

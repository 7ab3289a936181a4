//! A1 drop vs our PyBullet fixtures (`scripts/reference/pybullet_drop.py`, pybullet 3.2.7,
//! same URDF, explicit PD kp 100 / kd (1, 2, 2), dt 1 ms, lunar gravity, trunk-frame origin).
//!
//! Tolerances: trunk height ≤ 2 mm RMS and ≤ 5 mm max over 3 s (10 ms samples); touchdown
//! (lowest foot point reaching z = 0, interpolated between steps) within 2 ms of the analytic
//! `√(2·h_toe/g)` (0.5323 s from 0.5 m). Heights 0.5 and 0.7 m, μ 0.5 and 0.8.
//! From 0.8 m the robot rocks on two feet for ~1.5 s and the two simulators diverge after
//! ~1 s (a chaotic regime); that case is reported and checked only for settling.

mod common;

use lunar_sim::{DropOptions, SimSettings, drop_protocol};

fn compare(h: f64, mu: f64) -> (f64, f64, f64, f64) {
    let model = common::a1();
    let log = drop_protocol(
        &model,
        &SimSettings::default(),
        &DropOptions {
            height: h,
            friction: mu,
            ..DropOptions::default()
        },
    )
    .expect("drop");
    let fix = common::read_fixture(&format!("drop_pb_h{h}_mu{mu}.csv"));
    assert_eq!(fix.len(), log.rows.len());
    let (mut se, mut mx) = (0.0, 0.0f64);
    for (r, f) in log.rows.iter().zip(&fix) {
        assert!((r.t - f[0]).abs() < 1e-9);
        let d = r.z - f[3];
        se += d * d;
        mx = mx.max(d.abs());
    }
    let rms = (se / fix.len() as f64).sqrt();
    let g = lunar_model::LUNAR_GRAVITY;
    let toe0 = log.rows[0].toe_min_z;
    let analytic = (2.0 * toe0 / g).sqrt();
    if h == 0.5 {
        assert!((analytic - 0.5323).abs() < 1e-4);
    }
    let td = log.touchdown.expect("touchdown");
    let last = log.rows.last().unwrap();
    println!(
        "h {h} μ {mu}: z rms {:.3} mm, max {:.3} mm; touchdown {td:.4} s vs analytic {analytic:.4} s ({:+.2} ms); \
         max penetration {:.3} mm; final z {:.5} (PB {:.5}), final fn {:.2} N",
        1e3 * rms,
        1e3 * mx,
        1e3 * (td - analytic),
        1e3 * log.max_penetration,
        last.z,
        fix.last().unwrap()[3],
        last.fn_total
    );
    assert!(log.max_nontactile == 0, "only the feet touch");
    (rms, mx, td - analytic, last.z - fix.last().unwrap()[3])
}

#[test]
fn drop_matches_pybullet_h05_h07() {
    for h in [0.5, 0.7] {
        for mu in [0.5, 0.8] {
            let (rms, mx, dtd, _) = compare(h, mu);
            assert!(rms <= 2e-3, "h {h} μ {mu}: rms {rms}");
            assert!(mx <= 5e-3, "h {h} μ {mu}: max {mx}");
            assert!(dtd.abs() <= 2e-3, "h {h} μ {mu}: touchdown off by {dtd}");
        }
    }
}

#[test]
fn drop_from_08_settles_like_pybullet() {
    for mu in [0.5, 0.8] {
        let (_, _, dtd, dz_final) = compare(0.8, mu);
        assert!(dtd.abs() <= 2e-3);
        assert!(dz_final.abs() <= 1e-3, "final height differs by {dz_final}");
    }
}

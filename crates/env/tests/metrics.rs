//! Jump metrics on scripted trajectories (Tables 2 and 3 definitions).

use lunar_env::metrics::MIN_RISE;
use lunar_env::{
    JumpMetrics, JumpRecord, JumpSummary, JumpTracker, PlatformCheckpoints, Stats, TrackSample,
};

const DT: f64 = 1e-3;
const G: f64 = 1.633;

/// Ballistic hops: each jump `k` (0-based) leaves at `t_k = 3k + 0.5` with vertical speed `v`
/// from z = 0.3 m on a surface of height `ground[k]`, moving 0.4 m/s forward in the air; lands
/// when z returns to 0.3 + (ground[k+1] − ground[k]). Between jumps the robot stands.
fn hops(v: f64, ground: &[f64]) -> (JumpTracker, Vec<(f64, f64)>) {
    let mut tr = JumpTracker::new(0.5, 0.1);
    tr.reset(0.0, [0.0, 0.0], ground[0]);
    let mut expect = Vec::new();
    let mut x = 0.0;
    let mut t = 0.0;
    for k in 0..ground.len() - 1 {
        let z0 = 0.3 + ground[k];
        let z1 = 0.3 + ground[k + 1];
        // Stand 0.5 s.
        for _ in 0..500 {
            t += DT;
            tr.update(&TrackSample {
                t,
                pos: [x, 0.0, z0],
                foot_forces: [5.0; 4],
                support_height: ground[k],
            });
        }
        let t_off = t;
        let mut apex: f64 = z0;
        loop {
            t += DT;
            let tau = t - t_off;
            let z = z0 + v * tau - 0.5 * G * tau * tau;
            x += 0.4 * DT;
            if z < z1 && tau > v / G {
                tr.update(&TrackSample {
                    t,
                    pos: [x, 0.0, z1],
                    foot_forces: [20.0; 4],
                    support_height: ground[k + 1],
                });
                break;
            }
            apex = apex.max(z);
            tr.update(&TrackSample {
                t,
                pos: [x, 0.0, z],
                foot_forces: [0.0; 4],
                support_height: 0.0,
            });
        }
        expect.push((apex - ground[k], x));
    }
    (tr, expect)
}

#[test]
fn apex_and_distance_of_ballistic_hops() {
    let v = 1.2;
    let (tr, expect) = hops(v, &[0.0, 0.0, 0.0, 0.0]);
    let m = tr.metrics(None);
    assert_eq!(m.jumps.len(), 3);
    let rise = v * v / (2.0 * G);
    let mut prev_x = 0.0;
    for (j, (apex, x)) in m.jumps.iter().zip(&expect) {
        assert!((j.apex_height - apex).abs() < 1e-12);
        // Analytic apex to within one sample of the parabola.
        assert!(
            (j.apex_height - (0.3 + rise)).abs() < 1e-5,
            "{}",
            j.apex_height
        );
        assert!((j.distance - (x - prev_x)).abs() < 1e-12);
        prev_x = *x;
        assert_eq!(j.ground_left, 0.0);
    }
    // Flight time 2v/g → 0.4 m/s · 2v/g forward per jump.
    let d = 0.4 * 2.0 * v / G;
    assert!((m.distance.mean - d).abs() < 2e-3, "{}", m.distance.mean);
    assert!(m.apex.std < 1e-5);
    assert!(!m.fell);
    assert_eq!(m.jumps_before_fall, 3);
}

#[test]
fn stats_are_population_statistics() {
    let s = Stats::of(&[1.0, 2.0, 3.0, 4.0]);
    assert_eq!(s.n, 4);
    assert!((s.mean - 2.5).abs() < 1e-15);
    assert!((s.variance - 1.25).abs() < 1e-15);
    assert!((s.std - 1.25f64.sqrt()).abs() < 1e-15);
    assert_eq!((s.min, s.max), (1.0, 4.0));
    assert_eq!(Stats::of(&[]), Stats::default());
}

#[test]
fn a_sinking_liftoff_is_not_a_jump() {
    // Feet off the ground for 0.3 s while the trunk only sinks (a squat faster than lunar free
    // fall): no jump. Then a real hop.
    let mut tr = JumpTracker::new(0.5, 0.1);
    tr.reset(0.0, [0.0; 2], 0.0);
    let mut t = 0.0;
    let mut step = |tr: &mut JumpTracker, z: f64, f: f64| {
        t += DT;
        tr.update(&TrackSample {
            t,
            pos: [0.0, 0.0, z],
            foot_forces: [f; 4],
            support_height: 0.0,
        })
    };
    for k in 0..300 {
        assert!(step(&mut tr, 0.27 - 1e-4 * k as f64, 0.0).is_none());
    }
    step(&mut tr, 0.24, 5.0);
    assert!(tr.jumps().is_empty());
    // A rise of just over MIN_RISE counts.
    for k in 0..300 {
        let z = 0.24 + (MIN_RISE + 0.005) * (std::f64::consts::PI * k as f64 / 299.0).sin();
        step(&mut tr, z, 0.0);
    }
    assert!(step(&mut tr, 0.24, 5.0).is_some());
    assert_eq!(tr.jumps().len(), 1);
}

#[test]
fn falls_count_the_jumps_before() {
    let (mut tr, _) = hops(1.0, &[0.0, 0.0, 0.0]);
    let t_end = tr.jumps()[1].touchdown_t;
    tr.fall(t_end - 0.5);
    tr.fall(t_end + 10.0); // the first fall stays
    let m = tr.metrics(None);
    assert!(m.fell);
    assert_eq!(m.fall_t, Some(t_end - 0.5));
    assert_eq!(m.jumps_before_fall, 1);
}

#[test]
fn platform_checkpoints_from_hops() {
    // Ground → platform (1 m) → ground → ground → ground.
    let (tr, expect) = hops(2.2, &[0.0, 1.0, 0.0, 0.0, 0.0]);
    let m = tr.metrics(Some((1.0, 0.05, 2)));
    assert_eq!(m.jumps.len(), 4);
    // Apex above the surface left: the jump off the platform is measured from its top.
    assert!((m.jumps[1].apex_height - expect[1].0).abs() < 1e-12);
    assert_eq!(m.jumps[1].ground_left, 1.0);
    let c = m.checkpoints.unwrap();
    assert!(c.landed_on_platform && c.jumped_off && c.kept_jumping);
    assert_eq!(c.ground_jumps_after, 2);
    assert_eq!(c.landed_t, Some(m.jumps[0].touchdown_t));
    assert_eq!(c.jumped_off_t, Some(m.jumps[1].touchdown_t));
}

fn rec(left: f64, landed: f64, t: f64) -> JumpRecord {
    JumpRecord {
        index: 0,
        liftoff_t: t - 1.0,
        touchdown_t: t,
        apex_t: t - 0.5,
        liftoff_xy: [0.0; 2],
        touchdown_xy: [0.0; 2],
        ground_left: left,
        ground_landed: landed,
        apex_z: 1.5,
        apex_height: 1.5 - left,
        distance: 0.5,
    }
}

#[test]
fn platform_checkpoints_need_the_order() {
    // Ground jumps before reaching the platform do not count; jumping off needs landing first.
    let js = [
        rec(0.0, 0.0, 1.0),
        rec(0.0, 0.0, 2.0),
        rec(0.0, 1.0, 3.0),
        rec(1.0, 1.0, 4.0),
        rec(1.0, 0.0, 5.0),
        rec(0.0, 0.0, 6.0),
    ];
    let c = PlatformCheckpoints::evaluate(&js, 1.0, 0.05, 2);
    assert!(c.landed_on_platform && c.jumped_off);
    assert_eq!(c.landed_t, Some(3.0));
    assert_eq!(c.jumped_off_t, Some(5.0));
    assert_eq!(c.ground_jumps_after, 1);
    assert!(!c.kept_jumping);
    let c = PlatformCheckpoints::evaluate(&js[..2], 1.0, 0.05, 2);
    assert_eq!(c, PlatformCheckpoints::default());
    // Off-platform first (never landed on it): nothing.
    let c = PlatformCheckpoints::evaluate(&[rec(1.0, 0.0, 1.0)], 1.0, 0.05, 0);
    assert!(!c.landed_on_platform && !c.jumped_off && !c.kept_jumping);
}

#[test]
fn completed_counts_episodes_with_every_jump_and_no_fall() {
    let ep = |n: usize, fell: bool| JumpMetrics {
        jumps: (0..n).map(|k| rec(0.0, 0.0, 1.0 + k as f64)).collect(),
        fell,
        ..Default::default()
    };
    // 3 jumps, no fall: done; 3 jumps then a fall: not; 2 jumps (time limit): not
    let ms = [ep(3, false), ep(3, true), ep(2, false), ep(4, false)];
    let s = JumpSummary::completing(&ms, 3);
    assert_eq!(s.completed, Some(2));
    assert_eq!(JumpSummary::of(&ms).completed, None);
    assert_eq!(
        JumpSummary {
            completed: None,
            ..s.clone()
        },
        JumpSummary::of(&ms)
    );
}

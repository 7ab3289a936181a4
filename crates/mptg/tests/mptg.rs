//! The generator: samples, joint targets, phase, and exact derivatives w.r.t. main points.

use lunar_mptg::{FootSpline, LegGeometry, MainPoints, Mptg, N_JOINTS};
use num_dual::Dual64;

#[test]
fn default_builds_and_stays_within_limits() {
    let m = Mptg::default_a1().unwrap();
    let g = m.geometry();
    let samples = m.sample(3000);
    assert_eq!(samples.len(), 3000);
    assert!((samples[1].t - samples[0].t - m.period() / 3000.0).abs() < 1e-12);
    for s in &samples {
        assert!(
            s.thigh >= g.thigh_limits.0 && s.thigh <= g.thigh_limits.1,
            "{s:?}"
        );
        assert!(
            s.knee >= g.knee_limits.0 && s.knee <= g.knee_limits.1,
            "{s:?}"
        );
        let (x, z) = g.fk(s.thigh, s.knee);
        assert!((x - s.x).abs() < 1e-12 && (z - s.z).abs() < 1e-12);
    }
    assert!(m.sample(0).is_empty());
}

#[test]
fn joint_targets_layout_and_cycle() {
    let m = Mptg::default_a1().unwrap();
    let t = 0.8;
    let q = m.joint_targets(t);
    assert_eq!(q.len(), N_JOINTS);
    let (thigh, knee) = m.leg_angles(t);
    // legs FR, FL, RR, RL: the default's hips 0.1433 rad outward (right −, left +)
    let splay = MainPoints::default_a1().hip_splay;
    assert_eq!(splay, 0.1433);
    for (leg, side) in [-1.0, 1.0, -1.0, 1.0].into_iter().enumerate() {
        assert_eq!(q[3 * leg], side * splay, "hip ab/adduction");
        assert_eq!(q[3 * leg + 1], thigh);
        assert_eq!(q[3 * leg + 2], knee);
    }
    // Cyclic.
    let t2 = t + 2.0 * m.period();
    let t3 = t - 3.0 * m.period();
    for k in 0..N_JOINTS {
        assert!((m.joint_targets(t2)[k] - q[k]).abs() < 1e-9);
        assert!((m.joint_targets(t3)[k] - q[k]).abs() < 1e-9);
    }
    // At t = 0 close to the nominal pose (0, 0.9, −1.8).
    let q0 = m.joint_targets(0.0);
    assert!(
        (q0[1] - 0.9).abs() < 0.01 && (q0[2] + 1.8).abs() < 0.01,
        "{q0:?}"
    );
}

#[test]
fn phase_in_unit_interval() {
    let m = Mptg::default_a1().unwrap();
    let t_period = m.period();
    assert_eq!(m.phase(0.0), 0.0);
    assert!((m.phase(0.75 * t_period) - 0.75).abs() < 1e-12);
    assert!((m.phase(-0.25 * t_period) - 0.75).abs() < 1e-12);
    assert_eq!(m.phase(t_period), 0.0);
    for t in [-1e-17, -1e-300, 7.0 * t_period, -5.0 * t_period] {
        let p = m.phase(t);
        assert!((0.0..1.0).contains(&p), "{t}: {p}");
    }
}

/// Thigh angle at time `t` as a function of main point `i`'s time, with Dual64.
fn thigh_dual(mp: &MainPoints, i: usize, t: f64) -> Dual64 {
    let g = LegGeometry::a1();
    let mut times: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.t)).collect();
    times[i] = Dual64::new(mp.points[i].t, 1.0);
    let x: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.x)).collect();
    let z: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.z)).collect();
    let s =
        FootSpline::with_interpolant(mp.interpolant, Dual64::from_re(mp.period), &times, &x, &z)
            .unwrap();
    s.angles(&g, Dual64::from_re(t)).unwrap().0
}

fn thigh_f64(mp: &MainPoints, t: f64) -> f64 {
    let s = FootSpline::<f64>::from_main_points(mp).unwrap();
    s.angles(&LegGeometry::a1(), t).unwrap().0
}

#[test]
fn dual_derivative_wrt_main_point_time_matches_finite_differences() {
    let mp = MainPoints::default_a1();
    for (i, t) in [(2, 0.55), (2, 0.7), (3, 1.2), (4, 1.8), (1, 0.3), (5, 2.3)] {
        let d = thigh_dual(&mp, i, t);
        assert!((d.re - thigh_f64(&mp, t)).abs() < 1e-14);
        let h = 1e-6;
        let mut plus = mp.clone();
        plus.points[i].t += h;
        let mut minus = mp.clone();
        minus.points[i].t -= h;
        let fd = (thigh_f64(&plus, t) - thigh_f64(&minus, t)) / (2.0 * h);
        assert!(
            (d.eps - fd).abs() < 1e-6 * (1.0 + fd.abs()),
            "point {}, t {t}: dual {} vs fd {fd}",
            i + 1,
            d.eps
        );
        assert!(d.eps.abs() > 1e-6, "nontrivial derivative");
    }
}

#[test]
fn dual_derivative_wrt_coordinate_and_period() {
    // d(knee)/d(z_3) and d(x)/dT through the same generic path.
    let mp = MainPoints::default_a1();
    let g = LegGeometry::a1();
    let t = 0.6;
    let times: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.t)).collect();
    let x: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.x)).collect();
    let mut z: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.z)).collect();
    z[2] = Dual64::new(mp.points[2].z, 1.0);
    let s =
        FootSpline::with_interpolant(mp.interpolant, Dual64::from_re(mp.period), &times, &x, &z)
            .unwrap();
    let knee = s.angles(&g, Dual64::from_re(t)).unwrap().1;
    let h = 1e-6;
    let f = |dz: f64| {
        let mut m = mp.clone();
        m.points[2].z += dz;
        FootSpline::<f64>::from_main_points(&m)
            .unwrap()
            .angles(&g, t)
            .unwrap()
            .1
    };
    let fd = (f(h) - f(-h)) / (2.0 * h);
    assert!(
        (knee.eps - fd).abs() < 1e-6 * (1.0 + fd.abs()),
        "{} vs {fd}",
        knee.eps
    );

    let times: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.t)).collect();
    let z: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.z)).collect();
    let s =
        FootSpline::with_interpolant(mp.interpolant, Dual64::new(mp.period, 1.0), &times, &x, &z)
            .unwrap();
    let xv = s.position(Dual64::from_re(2.9)).0;
    let fx = |dp: f64| {
        let mut m = mp.clone();
        m.period += dp;
        FootSpline::<f64>::from_main_points(&m)
            .unwrap()
            .position(2.9)
            .0
    };
    let fd = (fx(h) - fx(-h)) / (2.0 * h);
    assert!(
        (xv.eps - fd).abs() < 1e-6 * (1.0 + fd.abs()),
        "{} vs {fd}",
        xv.eps
    );
}

/// `hip_splay` puts the hips at −splay on the right legs and +splay on the left (outward), the
/// sagittal joints unchanged; it round-trips through TOML (0 is written too, so that a settings
/// file merged onto the splayed defaults keeps it), and an absent key is the paper's 0
/// (`paper_a1`; the default `default_a1` is splayed 0.1433 rad).
#[test]
fn hip_splay_sets_mirrored_outward_hips() {
    let base = MainPoints::paper_a1();
    assert_eq!(base.hip_splay, 0.0);
    let written = base.to_toml_string();
    assert!(written.contains("hip_splay = 0.0"), "{written}");
    let absent: String = written
        .lines()
        .filter(|l| !l.starts_with("hip_splay"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(MainPoints::from_toml_str(&absent).unwrap(), base);
    let text = written.replace("hip_splay = 0.0", "hip_splay = 0.12");
    let splayed = MainPoints::from_toml_str(&text).unwrap();
    assert_eq!(splayed.hip_splay, 0.12);
    assert_eq!(
        MainPoints::from_toml_str(&splayed.to_toml_string()).unwrap(),
        splayed
    );
    let plain = Mptg::new(base, LegGeometry::a1()).unwrap();
    let wide = Mptg::new(splayed, LegGeometry::a1()).unwrap();
    for t in [0.0, 0.55, 1.2] {
        let (a, b) = (plain.joint_targets(t), wide.joint_targets(t));
        // legs FR, FL, RR, RL
        assert_eq!([b[0], b[3], b[6], b[9]], [-0.12, 0.12, -0.12, 0.12]);
        assert_eq!([a[0], a[3], a[6], a[9]], [0.0; 4]);
        for j in (0..N_JOINTS).filter(|j| j % 3 != 0) {
            assert_eq!(a[j], b[j], "joint {j} at t = {t}");
        }
    }
}

/// A splay beyond the hip limits (±0.8029 rad on the A1), or not finite, is rejected by name.
#[test]
fn hip_splay_outside_the_hip_limits_is_rejected() {
    for bad in [0.9, -0.81, f64::NAN] {
        let p = MainPoints {
            hip_splay: bad,
            ..MainPoints::default_a1()
        };
        let err = Mptg::new(p, LegGeometry::a1()).unwrap_err().to_string();
        assert!(err.contains("hip_splay"), "{err}");
    }
    let ok = MainPoints {
        hip_splay: -0.8,
        ..MainPoints::default_a1()
    };
    assert!(Mptg::new(ok, LegGeometry::a1()).is_ok());
}

//! Periodic cubic spline: interpolation, C² across the seam, wrapping, generic scalars.

use lunar_mptg::{FootSpline, Interpolant, MainPoints, MptgError, PeriodicSpline};

/// The paper's cubic-spline gait (the previous default main points).
fn default_splines() -> (MainPoints, FootSpline<f64>) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/fixtures/gaits/paper_0.95m.toml");
    let mp = MainPoints::from_toml_file(path).unwrap();
    let s = FootSpline::from_main_points(&mp).unwrap();
    (mp, s)
}

#[test]
fn passes_through_the_main_points() {
    let (mp, s) = default_splines();
    for p in &mp.points {
        let (x, z) = s.position(p.t);
        assert!(
            (x - p.x).abs() <= 1e-12 && (z - p.z).abs() <= 1e-12,
            "{p:?}: {x} {z}"
        );
    }
}

#[test]
fn c2_at_the_seam_and_at_every_knot() {
    let (mp, s) = default_splines();
    let period = mp.period;
    let eps = 1e-12;
    for sp in [&s.x, &s.z] {
        // Seam: t → T⁻ (last segment) and t → 0⁻ (negative t) vs t = 0 (first segment).
        let b = sp.eval(0.0);
        for u in [sp.eval(period - eps), sp.eval(-eps), sp.eval(period)] {
            assert!((u.value - b.value).abs() <= 1e-9, "{u:?} {b:?}");
            assert!((u.d1 - b.d1).abs() <= 1e-9, "{u:?} {b:?}");
            assert!((u.d2 - b.d2).abs() <= 1e-9, "{u:?} {b:?}");
        }
        assert_eq!(sp.value(period), sp.value(0.0));
        // Every interior knot too.
        for p in &mp.points[1..] {
            let l = sp.eval(p.t - eps);
            let r = sp.eval(p.t);
            assert!((l.value - r.value).abs() <= 1e-9, "knot {p:?}: {l:?} {r:?}");
            assert!((l.d1 - r.d1).abs() <= 1e-9, "knot {p:?}: {l:?} {r:?}");
            assert!((l.d2 - r.d2).abs() <= 1e-9, "knot {p:?}: {l:?} {r:?}");
        }
    }
}

#[test]
fn seam_exact_one_sided_limits() {
    // A spline whose first knot is not at 0: the wrap segment spans the seam; its polynomial
    // is the same on both sides, so compare the derivatives analytically through finite
    // differences of the value (second-order central difference).
    let t = [0.3, 0.9, 1.4, 2.0];
    let y = [1.0, -0.5, 0.25, 2.0];
    let s = PeriodicSpline::new(2.5, &t, &y).unwrap();
    for k in [-3i32, -1, 0, 1, 7] {
        let a = s.eval(2.5 * k as f64);
        let b = s.eval(0.0);
        assert!((a.value - b.value).abs() <= 1e-12);
        assert!((a.d1 - b.d1).abs() <= 1e-9);
        assert!((a.d2 - b.d2).abs() <= 1e-9);
    }
    // Derivatives are consistent with the value (central differences).
    for i in 0..50 {
        let tt = -1.0 + 0.1 * i as f64;
        let h = 1e-5;
        let fd1 = (s.value(tt + h) - s.value(tt - h)) / (2.0 * h);
        let fd2 = (s.d1(tt + h) - s.d1(tt - h)) / (2.0 * h);
        assert!((fd1 - s.d1(tt)).abs() < 1e-6, "t {tt}");
        assert!((fd2 - s.d2(tt)).abs() < 1e-4, "t {tt}");
    }
    for (i, ti) in t.iter().enumerate() {
        assert!((s.value(*ti) - y[i]).abs() <= 1e-12);
        assert!((s.value(*ti - 2.5) - y[i]).abs() <= 1e-12);
    }
}

#[test]
fn reproduces_a_sine_closely() {
    // A periodic spline through samples of sin(2πt/T) converges to it (O(h⁴)).
    let period = 2.0;
    let n = 40;
    let t: Vec<f64> = (0..n).map(|i| period * i as f64 / n as f64).collect();
    let y: Vec<f64> = t
        .iter()
        .map(|t| (std::f64::consts::TAU * t / period).sin())
        .collect();
    let s = PeriodicSpline::new(period, &t, &y).unwrap();
    for i in 0..997 {
        let tt = -3.0 + 0.00731 * i as f64;
        let exact = (std::f64::consts::TAU * tt / period).sin();
        assert!((s.value(tt) - exact).abs() < 1e-5, "t {tt}");
    }
}

#[test]
fn constructor_errors() {
    let ok_t = [0.0, 0.5, 1.0];
    let y = [0.0, 1.0, 0.0];
    assert!(matches!(
        PeriodicSpline::new(0.0, &ok_t, &y),
        Err(MptgError::BadPeriod { .. })
    ));
    assert!(matches!(
        PeriodicSpline::new(1.0, &ok_t, &y),
        Err(MptgError::TimeOutOfRange { index: 3, .. })
    ));
    assert!(matches!(
        PeriodicSpline::new(2.0, &[0.0, 0.5, 0.5], &y),
        Err(MptgError::TimesNotIncreasing { index: 3, .. })
    ));
    assert!(matches!(
        PeriodicSpline::new(2.0, &[0.0], &[1.0]),
        Err(MptgError::PointCount { found: 1, .. })
    ));
    assert!(matches!(
        PeriodicSpline::new(2.0, &ok_t, &[1.0, 2.0]),
        Err(MptgError::LengthMismatch { .. })
    ));
    assert!(matches!(
        PeriodicSpline::new(2.0, &ok_t, &[0.0, f64::NAN, 1.0]),
        Err(MptgError::NonFinite { index: 2, .. })
    ));
    // Two knots work (both neighbours are the same knot).
    let s = PeriodicSpline::<f64>::new(2.0, &[0.0, 1.0], &[0.0, 1.0]).unwrap();
    assert!((s.value(1.0) - 1.0).abs() < 1e-15 && s.value(0.5) > 0.0);
}

/// The paper gait's points with the shape-preserving interpolant.
fn pchip_default() -> (MainPoints, FootSpline<f64>) {
    let (mut mp, _) = default_splines();
    mp.interpolant = Interpolant::Pchip;
    let s = FootSpline::from_main_points(&mp).unwrap();
    (mp, s)
}

#[test]
fn pchip_passes_through_the_points_and_is_c1() {
    let (mp, s) = pchip_default();
    assert_eq!(s.x.interpolant(), Interpolant::Pchip);
    for p in &mp.points {
        let (x, z) = s.position(p.t);
        assert!(
            (x - p.x).abs() <= 1e-12 && (z - p.z).abs() <= 1e-12,
            "{p:?}"
        );
    }
    let eps = 1e-10;
    for sp in [&s.x, &s.z] {
        for p in &mp.points {
            let (l, r) = (sp.eval(p.t - eps), sp.eval(p.t));
            assert!(
                (l.value - r.value).abs() < 1e-8 && (l.d1 - r.d1).abs() < 1e-6,
                "{p:?}"
            );
        }
        let (a, b) = (sp.eval(mp.period - eps), sp.eval(0.0));
        assert!((a.value - b.value).abs() < 1e-8 && (a.d1 - b.d1).abs() < 1e-6);
    }
}

/// The regression test of "the spline overshoots point 2 (bottom z −0.105 against −0.182)":
/// the shape-preserving interpolant stays between the values of each segment's ends, so the
/// squat bottoms exactly at its main point.
#[test]
fn pchip_never_overshoots_a_segment() {
    let (mp, s) = pchip_default();
    let (cubic_mp, cubic) = default_splines();
    let n = mp.points.len();
    for i in 0..n {
        let (a, b) = (&mp.points[i], &mp.points[(i + 1) % n]);
        let t1 = if i + 1 < n { b.t } else { b.t + mp.period };
        for k in 0..=200 {
            let t = a.t + (t1 - a.t) * k as f64 / 200.0;
            let (x, z) = s.position(t);
            for (v, lo, hi) in [
                (x, a.x.min(b.x), a.x.max(b.x)),
                (z, a.z.min(b.z), a.z.max(b.z)),
            ] {
                assert!(
                    v >= lo - 1e-12 && v <= hi + 1e-12,
                    "segment {i}, t {t}: {v}"
                );
            }
        }
    }
    let highest = |s: &FootSpline<f64>, p: f64| {
        (0..3000)
            .map(|k| s.position(p * k as f64 / 3000.0).1)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let top = highest(&s, mp.period);
    assert!(
        top <= mp.points[1].z + 1e-12 && top > mp.points[1].z - 1e-4,
        "{top}"
    );
    assert!(
        highest(&cubic, cubic_mp.period) > mp.points[1].z + 0.05,
        "the cubic overshoots"
    );
}

#[test]
fn pchip_derivatives_match_finite_differences() {
    use num_dual::Dual64;
    let (mp, s) = pchip_default();
    for k in 0..40 {
        let t = 0.071 * k as f64;
        let h = 1e-6;
        let fd = (s.z.value(t + h) - s.z.value(t - h)) / (2.0 * h);
        assert!((fd - s.z.d1(t)).abs() < 1e-5, "t {t}");
    }
    // d z(t)/d z_2 by a dual seed on the second knot's value, against central FD.
    let t: Vec<Dual64> = mp.points.iter().map(|p| Dual64::from_re(p.t)).collect();
    let z: Vec<Dual64> = mp
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| Dual64::new(p.z, if i == 2 { 1.0 } else { 0.0 }))
        .collect();
    let dual =
        PeriodicSpline::with_interpolant(Interpolant::Pchip, Dual64::from_re(mp.period), &t, &z)
            .unwrap();
    for tt in [0.55, 0.6, 0.7, 1.0] {
        let at = |dz: f64| {
            let zs: Vec<f64> = mp
                .points
                .iter()
                .enumerate()
                .map(|(i, p)| p.z + if i == 2 { dz } else { 0.0 })
                .collect();
            let ts: Vec<f64> = mp.points.iter().map(|p| p.t).collect();
            PeriodicSpline::with_interpolant(Interpolant::Pchip, mp.period, &ts, &zs)
                .unwrap()
                .value(tt)
        };
        let fd = (at(1e-6) - at(-1e-6)) / 2e-6;
        let d = dual.value(Dual64::from_re(tt)).eps;
        assert!((d - fd).abs() < 1e-6, "t {tt}: {d} vs {fd}");
    }
}

//! Main points: TOML format, the default set, and every validation error naming its culprit.

use lunar_mptg::{Culprit, LegGeometry, LegJoint, MainPoint, MainPoints, Mptg, MptgError};

fn asset(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets/mptg")
        .join(name)
}

/// `assets/mptg/default.toml` is `default_a1()`, the splayed prior, and so is `splay.toml`, the
/// name the recipes and committed runs give it; `paper.toml` is `paper_a1()`, hips at 0.
#[test]
fn default_toml_equals_default_a1() {
    let from_file = MainPoints::from_toml_file(asset("default.toml")).unwrap();
    assert_eq!(from_file, MainPoints::default_a1());
    assert_eq!(from_file.hip_splay, 0.1433);
    from_file.validate(&LegGeometry::a1()).unwrap();
    let splay = MainPoints::from_toml_file(asset("splay.toml")).unwrap();
    assert_eq!(splay, from_file);
}

#[test]
fn paper_toml_equals_paper_a1() {
    let from_file = MainPoints::from_toml_file(asset("paper.toml")).unwrap();
    assert_eq!(from_file, MainPoints::paper_a1());
    assert_eq!(from_file.hip_splay, 0.0);
    from_file.validate(&LegGeometry::a1()).unwrap();
    assert_ne!(from_file, MainPoints::default_a1());
}

#[test]
fn platform_toml_equals_platform_a1() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/mptg/platform.toml");
    let from_file = MainPoints::from_toml_file(path).unwrap();
    assert_eq!(from_file, MainPoints::platform_a1());
    from_file.validate(&LegGeometry::a1()).unwrap();
    assert_ne!(from_file, MainPoints::default_a1());
    assert_ne!(from_file, MainPoints::paper_a1());
}

#[test]
fn toml_round_trip() {
    for mp in [MainPoints::default_a1(), MainPoints::paper_a1()] {
        let text = mp.to_toml_string();
        assert_eq!(MainPoints::from_toml_str(&text).unwrap(), mp);
    }
}

#[test]
fn default_is_a_lunar_jump() {
    for mp in [MainPoints::default_a1(), MainPoints::paper_a1()] {
        assert_eq!(mp.interpolant, lunar_mptg::Interpolant::Pchip);
        assert!((2.5..=3.5).contains(&mp.period));
        let p = &mp.points;
        assert!((p[0].z + 0.2486).abs() < 0.005, "initial near nominal");
        assert!(p[1].z > p[0].z, "squat");
        assert!(
            p[2].z < -0.28 && p[2].x < -0.05,
            "bounce extended, foot behind"
        );
        assert!(p[3].z > p[2].z, "retracted in flight");
        assert!(
            p[4].z < p[3].z && p[4].x > 0.0,
            "extended, feet ahead before landing"
        );
        assert!(p[5].z > p[0].z, "landing crouch");
        assert!(
            p[5].t - p[4].t < 0.5,
            "the crouch follows touchdown quickly"
        );
    }
}

/// The paper's cubic-spline gait (the previous default): the validation cases below rely on
/// its overshoot between knots.
fn base() -> MainPoints {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/fixtures/gaits/paper_0.95m.toml");
    let mp = MainPoints::from_toml_file(path).unwrap();
    assert_eq!(mp.interpolant, lunar_mptg::Interpolant::Cubic);
    mp
}

fn validate(mp: &MainPoints) -> MptgError {
    mp.validate(&LegGeometry::a1()).unwrap_err()
}

#[test]
fn wrong_count() {
    let mut mp = base();
    mp.points.pop();
    let e = validate(&mp);
    assert!(
        matches!(
            e,
            MptgError::PointCount {
                expected: 6,
                found: 5
            }
        ),
        "{e}"
    );
    mp.points.push(mp.points[4]);
    mp.points.push(mp.points[4]);
    assert!(matches!(
        validate(&mp),
        MptgError::PointCount { found: 7, .. }
    ));
}

#[test]
fn times_not_increasing() {
    let mut mp = base();
    mp.points[3].t = mp.points[2].t;
    let e = validate(&mp);
    assert!(
        matches!(e, MptgError::TimesNotIncreasing { index: 4, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("main point 4"), "{e}");
}

#[test]
fn times_outside_period() {
    let mut mp = base();
    mp.points[5].t = mp.period;
    let e = validate(&mp);
    assert!(
        matches!(e, MptgError::TimeOutOfRange { index: 6, .. }),
        "{e}"
    );
    let mut mp = base();
    mp.points[0].t = -0.1;
    assert!(matches!(
        validate(&mp),
        MptgError::TimeOutOfRange { index: 1, .. }
    ));
}

#[test]
fn bad_period() {
    for period in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e9] {
        let mut mp = base();
        mp.period = period;
        assert!(
            matches!(validate(&mp), MptgError::BadPeriod { .. }),
            "{period}"
        );
    }
}

#[test]
fn nan_field() {
    let mut mp = base();
    mp.points[2].x = f64::NAN;
    let e = validate(&mp);
    assert!(
        matches!(
            e,
            MptgError::NonFinite {
                index: 3,
                field: "x",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("main point 3") && e.to_string().contains("`x`"));
}

#[test]
fn main_point_out_of_reach() {
    let mut mp = base();
    mp.points[2].z = -0.45;
    let e = validate(&mp);
    match &e {
        MptgError::OutOfReach {
            at: Culprit::Point { index: 3, .. },
            distance,
            max,
            ..
        } => assert!(*distance > *max),
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("main point 3"), "{e}");
    // Folded to the thigh joint (inner radius |l_t − l_c| = 0, plus the margin).
    let mut mp = base();
    mp.points[1] = MainPoint {
        t: 0.4,
        x: 0.0,
        z: -0.0005,
    };
    assert!(matches!(
        validate(&mp),
        MptgError::OutOfReach {
            at: Culprit::Point { index: 2, .. },
            ..
        }
    ));
}

#[test]
fn main_point_beyond_a_joint_limit() {
    // Reachable (0.38 m < 0.399 m) but the straighter knee violates −0.916 rad: the brief's
    // z ≈ −0.38 bounce.
    let mut mp = base();
    mp.points[2].z = -0.38;
    let e = validate(&mp);
    match &e {
        MptgError::JointLimit {
            at: Culprit::Point { index: 3, .. },
            joint: LegJoint::Knee,
            value,
            upper,
            ..
        } => assert!(value > upper),
        other => panic!("{other}"),
    }
    // Thigh limit: a foot far forward-up needs a thigh angle below −1.0472.
    let mut mp = base();
    mp.points[3] = MainPoint {
        t: 0.9,
        x: 0.2,
        z: 0.15,
    };
    let e = validate(&mp);
    assert!(
        matches!(
            e,
            MptgError::JointLimit {
                joint: LegJoint::Thigh,
                at: Culprit::Point { index: 4, .. },
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn spline_sample_out_of_reach() {
    // Main points all reachable, but the spline overshoots between them.
    let mut mp = base();
    mp.points[1].t = 0.30;
    mp.points[4].t = 2.3;
    mp.points[2] = MainPoint {
        t: 0.45,
        x: -0.04,
        z: -0.35,
    };
    mp.points[3] = MainPoint {
        t: 2.0,
        x: 0.0,
        z: -0.15,
    };
    // Geometry with generous limits so that reach, not the knee, is what fails.
    let mut g = LegGeometry::a1();
    g.knee_limits = (-3.2, 0.0);
    g.thigh_limits = (-3.2, 3.2);
    let e = mp.validate(&g).unwrap_err();
    match &e {
        MptgError::OutOfReach {
            at: Culprit::Sample { t },
            distance,
            max,
            ..
        } => {
            assert!(*distance > *max);
            assert!(*t > 0.45 && *t < 2.0, "{t}");
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("spline sample at t ="), "{e}");
}

#[test]
fn spline_sample_beyond_a_joint_limit() {
    // The default spline with the bounce a bit lower: all main points pass, a sample after
    // takeoff exceeds the knee limit. The first bad sample is reported.
    let mut mp = base();
    mp.points[2].z = -0.345;
    mp.points[3].t = 1.3;
    let g = LegGeometry::a1();
    for p in &mp.points {
        let (th, kn) = g.ik((p.x, p.z)).unwrap();
        g.check_limits(th, kn, Culprit::Query).unwrap();
    }
    let e = mp.validate(&g).unwrap_err();
    let t_bad = match &e {
        MptgError::JointLimit {
            at: Culprit::Sample { t },
            joint: LegJoint::Knee,
            ..
        } => *t,
        other => panic!("{other}"),
    };
    // It is the first: the sample just before is fine.
    let spline = lunar_mptg::FootSpline::<f64>::from_main_points(&mp).unwrap();
    let (th, kn) = g
        .ik(spline.position(t_bad - 1e-3 * mp.period / 3.0))
        .unwrap();
    assert!(g.check_limits(th, kn, Culprit::Query).is_ok());
    assert!(Mptg::new(mp, g).is_err());
}

#[test]
fn toml_errors_name_the_file_and_key() {
    let dir = std::env::temp_dir().join(format!("lunar_mptg_test_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(asset("default.toml")).unwrap();

    // Unknown key inside a point.
    let bad = text.replacen("\nx = 0.0\n", "\nx = 0.0\nspeed = 2.0\n", 1);
    let path = dir.join("unknown_key.toml");
    std::fs::write(&path, &bad).unwrap();
    let e = MainPoints::from_toml_file(&path).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, MptgError::Toml { .. }));
    assert!(
        msg.contains("unknown_key.toml") && msg.contains("speed"),
        "{msg}"
    );

    // Unknown top-level key.
    let e = MainPoints::from_toml_str(&format!("gravity = 1.6\n{text}")).unwrap_err();
    assert!(e.to_string().contains("gravity"), "{e}");

    // Wrong type names the key.
    let bad = text.replacen("\nperiod = ", "\nperiod = \"long\" # ", 1);
    let e = MainPoints::from_toml_str(&bad).unwrap_err();
    assert!(e.to_string().contains("period"), "{e}");

    // Missing key.
    let bad = text.replacen("\nz = -0.25\n", "\n", 1);
    let e = MainPoints::from_toml_str(&bad).unwrap_err();
    assert!(e.to_string().contains("`z`"), "{e}");

    // Malformed TOML.
    let path = dir.join("broken.toml");
    std::fs::write(&path, "period = = 3").unwrap();
    let e = MainPoints::from_toml_file(&path).unwrap_err();
    assert!(e.to_string().contains("broken.toml"), "{e}");

    // Missing file.
    let e = MainPoints::from_toml_file(dir.join("nope.toml")).unwrap_err();
    assert!(matches!(e, MptgError::Io { .. }) && e.to_string().contains("nope.toml"));

    // Structural errors are reported from the parser too.
    let e = MainPoints::from_toml_str("period = 3.0\n").unwrap_err();
    assert!(matches!(e, MptgError::PointCount { found: 0, .. }), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

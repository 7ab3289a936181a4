//! SCP: infeasible settings are rejected before any rollout or solve; from the default main
//! points a few iterations on a short horizon decrease the merit with every constraint
//! satisfied; settings validation names the field.

use lunar_model::{BaseKind, Model};
use lunar_mptg::{LegGeometry, MainPoints, Mptg};
use lunar_opt::{
    Objective, ObjectiveSettings, OptError, OptimizeConfig, ParamSet, ScpSettings, optimize,
};
use lunar_sim::SimSettings;

fn objective(duration: f64, params: ParamSet, points: MainPoints) -> Objective {
    let model = Model::from_urdf_file(
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf"),
        BaseKind::Floating,
    )
    .unwrap()
    .model;
    let mut s = ObjectiveSettings {
        params,
        ..Default::default()
    };
    s.rollout.duration = Some(duration);
    s.rollout.settle_time = 0.2;
    Objective::new(model, SimSettings::default(), s, points, LegGeometry::a1()).unwrap()
}

#[test]
fn min_gap_times_six_beyond_the_period_is_infeasible_before_any_solve() {
    let obj = objective(0.05, ParamSet::Times, MainPoints::default_a1());
    let s = ScpSettings {
        min_gap: 0.51, // 6 × 0.51 = 3.06 s > T = 3 s
        ..Default::default()
    };
    let err = optimize(&obj, &s).unwrap_err();
    assert!(matches!(err, OptError::Infeasible(_)), "{err}");
    let msg = err.to_string();
    assert!(
        msg.contains("min_gap") && msg.contains("exceeds the period"),
        "{msg}"
    );
}

#[test]
fn a_start_closer_than_min_gap_keeps_its_gap_as_floor() {
    let obj = objective(0.6, ParamSet::Times, MainPoints::default_a1());
    let t0: Vec<f64> = obj.base().points.iter().map(|p| p.t).collect();
    let gaps0: Vec<f64> = t0.windows(2).map(|w| w[1] - w[0]).collect();
    // a min_gap just above the smallest inner gap of the start (but 6·min_gap ≤ T)
    let smallest = gaps0.iter().cloned().fold(f64::INFINITY, f64::min);
    let s = ScpSettings {
        min_gap: (smallest + 0.01).min(obj.base().period / 6.0),
        max_iterations: 2,
        ..Default::default()
    };
    let r = optimize(&obj, &s).unwrap();
    assert!(!r.relaxed_gaps.is_empty(), "{:?}", r.relaxed_gaps);
    let t: Vec<f64> = r.points.points.iter().map(|p| p.t).collect();
    for (i, w) in t.windows(2).enumerate() {
        assert!(
            w[1] - w[0] >= r.gap_floors[i] * (1.0 - 1e-6),
            "{t:?} {:?}",
            r.gap_floors
        );
        assert!(r.gap_floors[i] <= s.min_gap);
    }
}

#[test]
fn unordered_main_points_are_rejected_naming_the_point() {
    let mut p = MainPoints::default_a1();
    p.points[2].t = p.points[1].t;
    let model = Model::from_urdf_file(
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf"),
        BaseKind::Floating,
    )
    .unwrap()
    .model;
    let err = Objective::new(
        model,
        SimSettings::default(),
        ObjectiveSettings::default(),
        p,
        LegGeometry::a1(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("main point 3"), "{err}");
}

#[test]
fn bad_settings_name_their_field() {
    let s = ScpSettings {
        shrink: 1.5,
        ..Default::default()
    };
    assert!(s.validate().unwrap_err().to_string().contains("scp.shrink"));
    let err = OptimizeConfig::from_toml_str("[scp]\nmin_gap = -1.0\n", "<test>").unwrap_err();
    assert!(err.to_string().contains("scp.min_gap"), "{err}");
    let err = OptimizeConfig::from_toml_str("[weights]\napexx = 1.0\n", "<test>").unwrap_err();
    assert!(err.to_string().contains("apexx"), "{err}");
}

#[test]
fn scp_improves_the_merit_with_constraints_satisfied() {
    let obj = objective(1.0, ParamSet::TimesAndPositions, MainPoints::default_a1());
    let s = ScpSettings {
        max_iterations: 4,
        ..Default::default()
    };
    let r = optimize(&obj, &s).unwrap();
    for l in &r.log {
        println!("{l:?}");
    }
    let merit = |t: &lunar_opt::Terms<f64>| {
        t.objective + s.constraint_penalty * (t.torque_ratio - s.torque_ratio_limit).max(0.0)
    };
    assert!(
        r.log.iter().any(|l| l.accepted),
        "no step accepted: {:?}",
        r.termination
    );
    assert!(merit(&r.last) < merit(&r.initial));
    // every accepted step decreased the merit
    for l in r.log.iter().filter(|l| l.accepted) {
        assert!(l.actual > 0.0);
    }
    let t: Vec<f64> = r.points.points.iter().map(|p| p.t).collect();
    assert!(t[0] >= 0.0 && t[5] <= r.points.period - r.gap_floors[5] + 1e-9);
    for (i, w) in t.windows(2).enumerate() {
        assert!(w[1] - w[0] >= r.gap_floors[i] * (1.0 - 1e-6), "{t:?}");
    }
    Mptg::new(r.points.clone(), LegGeometry::a1()).unwrap();
    // the reported terms are the primal value at the returned θ
    let v = obj.value(&r.theta).unwrap();
    assert!((v.objective - r.last.objective).abs() < 1e-12);
}

#[test]
fn the_documented_settings_file_is_the_default() {
    let c = OptimizeConfig::from_toml_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/opt/default.toml"
    ))
    .unwrap();
    assert_eq!(c, OptimizeConfig::default());
}

/// The single-jump files stop at touchdown with the falling speed out of the end term, and
/// differ only in the torque row; a non-positive `min_flight` is refused by name.
#[test]
fn the_single_jump_settings_stop_at_touchdown() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/opt/");
    let strict = OptimizeConfig::from_toml_file(format!("{dir}single-jump.toml")).unwrap();
    let clipped = OptimizeConfig::from_toml_file(format!("{dir}single-jump-clipped.toml")).unwrap();
    for c in [&strict, &clipped] {
        assert!(c.rollout.stop_at_touchdown && c.rollout.cycles == 1);
        assert_eq!(c.smoothing.terminal_linear_scale, 0.0);
        assert_eq!(c.weights.distance, 0.0);
    }
    assert_eq!(strict.scp.torque_ratio_limit, 1.0);
    assert_eq!(clipped.scp.torque_ratio_limit, 2.0);
    let err = OptimizeConfig::from_toml_str("[rollout]\nmin_flight = 0.0\n", "test").unwrap_err();
    assert!(err.to_string().contains("rollout.min_flight"), "{err}");
}

#[test]
fn a_fixed_base_model_is_refused() {
    let model = Model::from_urdf_file(
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf"),
        BaseKind::Fixed,
    )
    .unwrap()
    .model;
    let err = Objective::new(
        model,
        SimSettings::default(),
        ObjectiveSettings::default(),
        MainPoints::default_a1(),
        LegGeometry::a1(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("floating base"), "{err}");
}

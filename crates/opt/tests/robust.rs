//! The robust (expected) objective over a small scenario set: it is the mean of the
//! per-scenario objectives, its dual gradient matches central differences, common random
//! numbers make repeated evaluations identical, bad robust settings are rejected naming the
//! field; and the touchdown clock's hold (the prior held at point 5 in flight) is
//! differentiated exactly.

use lunar_model::{BaseKind, Model};
use lunar_mptg::{ClockMode, LegGeometry, MainPoints, Mptg};
use lunar_opt::{Objective, ObjectiveSettings, OptError, OptimizeConfig, ParamSet};
use lunar_sim::SimSettings;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

fn model() -> Model<f64> {
    Model::from_urdf_file(root("assets/a1/a1.urdf"), BaseKind::Floating)
        .unwrap()
        .model
}

/// `t_1 = 0` sits on the edge of `[0, T)`, where the backward difference is undefined.
fn points() -> MainPoints {
    let mut p = MainPoints::default_a1();
    p.points[0].t = 0.02;
    p
}

/// The paper's cubic gait (the default main points when the robust objective was written;
/// `tests/fixtures/gaits/paper_0.95m.toml`): its first flight lands within 3.1 s, the
/// current default's 2.2 m jump does not.
fn paper_points() -> MainPoints {
    let mut p = MainPoints::from_toml_file(root("tests/fixtures/gaits/paper_0.95m.toml")).unwrap();
    p.points[0].t = 0.02;
    p
}

/// Three scenarios (nominal + two perturbed, with residual and reset noise) over `duration`.
fn robust(duration: f64, params: ParamSet, scenarios: usize) -> ObjectiveSettings {
    let mut s = ObjectiveSettings {
        params,
        ..Default::default()
    };
    s.rollout.duration = Some(duration);
    s.rollout.settle_time = 0.2;
    s.rollout.velocity_feedforward = true;
    s.robust.enabled = true;
    s.robust.scenarios = scenarios;
    s
}

fn objective(s: ObjectiveSettings) -> Objective {
    Objective::new(
        model(),
        SimSettings::default(),
        s,
        points(),
        LegGeometry::a1(),
    )
    .unwrap()
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let num: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    num / b.iter().map(|y| y * y).sum::<f64>().sqrt()
}

#[test]
fn robust_objective_is_the_mean_of_the_scenario_objectives() {
    let obj = objective(robust(0.6, ParamSet::TimesAndPositions, 3));
    let th = obj.theta0();
    let per = obj.scenario_values(&th).unwrap();
    assert_eq!(per.len(), 3);
    let mean = per.iter().map(|t| t.objective).sum::<f64>() / 3.0;
    let v = obj.value(&th).unwrap();
    assert!(
        (v.objective - mean).abs() <= 1e-12,
        "{} vs {mean}",
        v.objective
    );
    let apex = per.iter().map(|t| t.apex).sum::<f64>() / 3.0;
    assert!((v.apex - apex).abs() <= 1e-12);
    // the scenarios differ (else the mean would test nothing)
    assert!(
        (per[0].objective - per[1].objective).abs() > 1e-6,
        "{per:?}"
    );
    assert!(
        (per[1].objective - per[2].objective).abs() > 1e-6,
        "{per:?}"
    );
    // the nominal scenario is the non-robust objective
    let mut nominal = robust(0.6, ParamSet::TimesAndPositions, 3);
    nominal.robust.enabled = false;
    let n = objective(nominal).value(&th).unwrap();
    assert_eq!(n.objective, per[0].objective);
    // the gradient's primal is the same mean
    let ev = obj.gradient(&th).unwrap();
    assert!((ev.terms.objective - v.objective).abs() <= 1e-12 * v.objective.abs().max(1.0));
}

#[test]
fn robust_dual_gradient_matches_central_differences() {
    let obj = objective(robust(0.8, ParamSet::TimesAndPositions, 2));
    let th = obj.theta0();
    let ev = obj.gradient(&th).unwrap();
    let h = 1e-7;
    let mut fd = vec![0.0; th.len()];
    for i in 0..th.len() {
        let mut p = th.clone();
        p[i] += h;
        let up = obj.value(&p).unwrap().objective;
        p[i] -= 2.0 * h;
        let dn = obj.value(&p).unwrap().objective;
        fd[i] = (up - dn) / (2.0 * h);
    }
    let r = rel(&ev.grad_objective, &fd);
    println!("robust dJ/dθ: relative 2-norm difference {r:.2e}");
    assert!(fd.iter().map(|x| x.abs()).fold(0.0, f64::max) > 1e-3);
    assert!(r <= 1e-4, "relative difference {r:.3e}");
}

#[test]
fn common_random_numbers_make_two_evaluations_identical() {
    let s = robust(0.5, ParamSet::Times, 3);
    let (a, b) = (objective(s.clone()), objective(s.clone()));
    let th = a.theta0();
    let (va, va2, vb) = (
        a.value(&th).unwrap(),
        a.value(&th).unwrap(),
        b.value(&th).unwrap(),
    );
    assert_eq!(va, va2, "the same objective evaluated twice");
    assert_eq!(va, vb, "two objectives from the same settings");
    let mut other = s;
    other.robust.seed = 11;
    let vo = objective(other).value(&th).unwrap();
    assert_ne!(
        va.objective, vo.objective,
        "another seed draws other scenarios"
    );
}

/// Spoils one field of the settings.
type Spoil = fn(&mut ObjectiveSettings);

#[test]
fn bad_robust_settings_are_rejected_naming_the_field() {
    let cases: [(&str, Spoil); 6] = [
        ("robust.scenarios", |s| s.robust.scenarios = 0),
        ("robust.friction", |s| s.robust.friction = [1.0, 0.6]),
        ("robust.kp_scale", |s| s.robust.kp_scale = [0.0, 1.1]),
        ("robust.stiffness_scale", |s| {
            s.robust.stiffness_scale = [0.5, f64::NAN]
        }),
        ("robust.residual_noise", |s| s.robust.residual_noise = -0.01),
        ("clearance.goal", |s| s.clearance.goal = 0.0),
    ];
    for (field, spoil) in cases {
        let mut s = robust(0.5, ParamSet::Times, 3);
        spoil(&mut s);
        let err = Objective::new(
            model(),
            SimSettings::default(),
            s,
            points(),
            LegGeometry::a1(),
        )
        .unwrap_err();
        assert!(
            matches!(&err, OptError::Setting { field: f, .. } if *f == field),
            "{field}: {err}"
        );
        assert!(err.to_string().contains(field), "{err}");
    }
    let err = OptimizeConfig::from_toml_str("[robust]\nscenarioz = 4\n", "<test>").unwrap_err();
    assert!(err.to_string().contains("scenarioz"), "{err}");
    let err =
        OptimizeConfig::from_toml_str("[robust]\nfriction = [0.9, 0.1]\n", "<test>").unwrap_err();
    assert!(err.to_string().contains("robust.friction"), "{err}");
}

/// Over a rollout through the first flight and touchdown, the touchdown clock holds the prior
/// at point 5 (the held target is point 5's IK exactly) and the dual gradient w.r.t. the
/// times, whose `t_5` moves the hold and everything after it, matches central differences.
#[test]
fn touchdown_hold_is_point_5_and_its_gradient_matches_central_differences() {
    let mut s = ObjectiveSettings {
        params: ParamSet::Times,
        ..Default::default()
    };
    s.rollout.duration = Some(3.1);
    s.rollout.settle_time = 0.2;
    s.rollout.clock = ClockMode::Touchdown;
    let obj = Objective::new(
        model(),
        SimSettings::default(),
        s,
        paper_points(),
        LegGeometry::a1(),
    )
    .unwrap();
    let th = obj.theta0();
    let (_, trace) = obj.trace(&th).unwrap();
    let t5 = th[4];
    let held: Vec<_> = trace.iter().filter(|r| r.tau == t5).collect();
    assert!(held.len() > 100, "held {} steps", held.len());
    assert!(
        trace.last().unwrap().tau > t5 + 0.1,
        "the clock ran on after touchdown"
    );
    let p5 = Mptg::new(paper_points(), LegGeometry::a1())
        .unwrap()
        .joint_targets(t5);
    // rows record the target applied during the step whose end they describe: skip the first
    for r in &held[1..] {
        assert!((r.thigh_target - p5[1]).abs() < 1e-12, "{}", r.thigh_target);
        assert!((r.knee_target - p5[2]).abs() < 1e-12, "{}", r.knee_target);
    }
    let ev = obj.gradient(&th).unwrap();
    // J is piecewise smooth: the simulator's contact onsets make it jump (by 3e-3 at
    // t_3 + 9e-8 s here, measured), and a difference must not straddle one; h = 1e-8 does not
    // (at 3e-8 the largest component error is 1.6e-4, at 1e-8 2.7e-5).
    let h = 1e-8;
    let mut fd = vec![0.0; th.len()];
    for i in 0..th.len() {
        let mut p = th.clone();
        p[i] += h;
        let up = obj.value(&p).unwrap().objective;
        p[i] -= 2.0 * h;
        let dn = obj.value(&p).unwrap().objective;
        fd[i] = (up - dn) / (2.0 * h);
    }
    for i in 0..th.len() {
        println!(
            "t{}: dual {:+.9e} FD {:+.9e}",
            i + 1,
            ev.grad_objective[i],
            fd[i]
        );
    }
    let r = rel(&ev.grad_objective, &fd);
    assert!(fd[4].abs() > 1e-3, "t_5 matters: {}", fd[4]);
    assert!(r <= 1e-4, "relative difference {r:.3e}");
}

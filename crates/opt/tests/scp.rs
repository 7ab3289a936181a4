//! SCP: the step subproblem's QP solves to known closed-form optima (a box, a half-space, the
//! elastic slack); infeasible settings are rejected before any rollout or solve; from the
//! default main points a few iterations on a short horizon decrease the merit with every
//! constraint satisfied; settings validation names the field.

use lunar_model::{BaseKind, Model};
use lunar_mptg::{LegGeometry, MainPoints, Mptg};
use lunar_opt::{
    Objective, ObjectiveSettings, OptError, OptimizeConfig, ParamSet, ScpSettings, StepQp, optimize,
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

/// Clarabel's default tolerances are 1e-8; its optimum agrees with the closed form to this.
const QP_TOL: f64 = 1e-6;

fn solve(qp: &StepQp) -> Vec<f64> {
    let sol = qp.solve(200, 1).unwrap();
    assert_eq!(format!("{:?}", sol.status), "Solved");
    sol.x
}

fn assert_close(got: &[f64], want: &[f64]) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= QP_TOL,
            "u[{i}] = {g}, closed form {w} ({got:?})"
        );
    }
}

/// `min ½ Σ w_i d_i² + c·d` in the box `|d_i| ≤ Δ`: `d_i = clamp(−c_i/w_i, −Δ, Δ)`.
#[test]
fn qp_in_a_box_is_the_clamped_newton_step() {
    let (w, c, radius) = ([2.0, 0.5, 4.0], [1.0, -3.0, 0.2], 1.5);
    let mut rows = Vec::new();
    let mut rhs = Vec::new();
    for i in 0..3 {
        for sign in [1.0, -1.0] {
            let mut r = vec![0.0; 3];
            r[i] = sign;
            rows.push(r);
            rhs.push(radius);
        }
    }
    let qp = StepQp {
        weights: w.to_vec(),
        linear: c.to_vec(),
        rows,
        rhs,
    };
    let want: Vec<f64> = (0..3)
        .map(|i| (-c[i] / w[i]).clamp(-radius, radius))
        .collect();
    assert_eq!(want, [-0.5, 1.5, -0.05]); // the second entry is clamped
    assert_close(&solve(&qp), &want);
}

/// One active half-space `a·d ≤ β`: `d = −W⁻¹(c + λa)`, `λ = −(β + a·W⁻¹c)/(a·W⁻¹a)` (KKT).
#[test]
fn qp_with_an_active_half_space_is_its_kkt_point() {
    let (w, c, a, beta) = ([1.0, 2.0], [-2.0, -2.0], [1.0, 1.0], 1.0);
    let winv_c: f64 = (0..2).map(|i| a[i] * c[i] / w[i]).sum();
    let winv_a: f64 = (0..2).map(|i| a[i] * a[i] / w[i]).sum();
    let lambda = -(beta + winv_c) / winv_a;
    assert!(lambda > 0.0, "the constraint is active");
    let want: Vec<f64> = (0..2).map(|i| -(c[i] + lambda * a[i]) / w[i]).collect();
    // unconstrained (2, 1) violates d₁ + d₂ ≤ 1; the optimum (2/3, 1/3) lies on it
    assert_close(&want, &[2.0 / 3.0, 1.0 / 3.0]);
    let qp = StepQp {
        weights: w.to_vec(),
        linear: c.to_vec(),
        rows: vec![a.to_vec()],
        rhs: vec![beta],
    };
    assert_close(&solve(&qp), &want);
}

/// The elastic torque row of (6): `min ½ w d² + c d + μ s` s.t. `a d − s ≤ β`, `s ≥ 0`. With a
/// cheap slack (μ small) the row is violated: `λ = μ`, `d = −(c + μ a)/w`, `s = a d − β`.
#[test]
fn qp_elastic_slack_pays_the_penalty_when_cheaper() {
    let (w, c, a, beta, mu) = (1.0, -3.0, 1.0, 1.0, 0.5);
    let d = -(c + mu * a) / w;
    let s = a * d - beta;
    assert_close(&[d, s], &[2.5, 1.5]);
    let qp = StepQp {
        weights: vec![w, 0.0],
        linear: vec![c, mu],
        rows: vec![vec![a, -1.0], vec![0.0, -1.0]],
        rhs: vec![beta, 0.0],
    };
    assert_close(&solve(&qp), &[d, s]);
    // an expensive slack (μ = 5 > 2 = the multiplier of the hard row) keeps the row: d = β/a
    let hard = StepQp {
        linear: vec![c, 5.0],
        ..qp
    };
    assert_close(&solve(&hard), &[beta / a, 0.0]);
}

#[test]
fn qp_of_mismatched_sizes_is_an_error_naming_them() {
    let qp = StepQp {
        weights: vec![1.0, 1.0],
        linear: vec![1.0],
        rows: vec![vec![1.0, 0.0]],
        rhs: vec![1.0],
    };
    let err = qp.solve(200, 3).unwrap_err().to_string();
    assert!(
        err.contains("QP sizes") && err.contains("1 linear"),
        "{err}"
    );
}

#[test]
fn per_leg_parameters_are_refused_by_the_scp() {
    let obj = objective(0.05, ParamSet::PerLeg, MainPoints::default_a1());
    let err = optimize(&obj, &ScpSettings::default()).unwrap_err();
    assert!(err.to_string().contains("per_leg"), "{err}");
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

//! The adjoint gradient (`Objective::gradient_adjoint`) against the dual-number gradient
//! (`Objective::gradient`): ∂J/∂θ and ∂g_τ/∂θ, all 18 parameters, over a 0.8 s rollout through
//! the push and liftoff (contact, friction and clipping active), with and without the velocity
//! feed-forward and with checkpointing; over a robust scenario set (friction, Kp, stiffness,
//! residual and reset noise: tilted spawn, joint offsets, velocity kick) with the clearance
//! penalty active; and through the touchdown clock's hold at point 5 (3.1 s). Tolerance 1e-8
//! relative in the 2-norm.

use lunar_model::{BaseKind, Model};
use lunar_mptg::{ClockMode, LegGeometry, MainPoints};
use lunar_opt::{Objective, ObjectiveSettings, ParamSet};
use lunar_sim::{Integrator, SimSettings};

const TOL: f64 = 1e-8;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

fn settings(feedforward: bool, checkpoint: usize) -> ObjectiveSettings {
    let mut s = ObjectiveSettings {
        params: ParamSet::TimesAndPositions,
        ..Default::default()
    };
    s.rollout.duration = Some(0.8);
    s.rollout.settle_time = 0.2;
    s.rollout.velocity_feedforward = feedforward;
    s.rollout.adjoint_checkpoint = checkpoint;
    s
}

fn objective_with(s: ObjectiveSettings, integrator: Integrator) -> Objective {
    objective_on(s, integrator, MainPoints::default_a1())
}

fn objective_on(s: ObjectiveSettings, integrator: Integrator, mut points: MainPoints) -> Objective {
    let model = Model::from_urdf_file(root("assets/a1/a1.urdf"), BaseKind::Floating)
        .unwrap()
        .model;
    points.points[0].t = 0.02;
    let mut sim = SimSettings::default();
    sim.integrator = integrator;
    Objective::new(model, sim, s, points, LegGeometry::a1()).unwrap()
}

fn objective(feedforward: bool, checkpoint: usize, integrator: Integrator) -> Objective {
    objective_with(settings(feedforward, checkpoint), integrator)
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let num: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let den: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt();
    num / den
}

fn check(feedforward: bool, checkpoint: usize, integrator: Integrator) {
    let obj = objective(feedforward, checkpoint, integrator);
    let label = format!("ff {feedforward} checkpoint {checkpoint} {integrator:?}");
    check_objective(&obj, &label, 1e-12);
}

/// `j_tol`: relative difference allowed between the `f64` rollout's `J` and the dual
/// rollout's primal (the same operations up to the last bits, amplified over the horizon).
fn check_objective(obj: &Objective, label: &str, j_tol: f64) {
    let th = obj.theta0();
    let dual = obj.gradient(&th).unwrap();
    let adj = obj.gradient_adjoint(&th).unwrap();
    let dj = (adj.terms.objective - dual.terms.objective).abs();
    assert!(
        dj <= j_tol * dual.terms.objective.abs().max(1.0),
        "J differs by {dj:e}"
    );
    let ej = rel(&adj.grad_objective, &dual.grad_objective);
    let eg = rel(&adj.grad_torque_ratio, &dual.grad_torque_ratio);
    eprintln!(
        "{label}: J rel {:.1e}, ∂J/∂θ rel {ej:.2e}, ∂g/∂θ rel {eg:.2e}",
        dj / dual.terms.objective.abs().max(1.0)
    );
    assert!(ej <= TOL, "∂J/∂θ adjoint vs dual rel {ej:.2e} > {TOL:e}");
    assert!(eg <= TOL, "∂g_τ/∂θ adjoint vs dual rel {eg:.2e} > {TOL:e}");
}

#[test]
fn adjoint_matches_dual_gradient_with_feedforward() {
    check(true, 0, Integrator::ImplicitDamping);
}

#[test]
fn adjoint_matches_dual_gradient_without_feedforward_checkpointed() {
    check(false, 37, Integrator::ImplicitDamping);
}

/// Three scenarios (nominal + two perturbed: friction, Kp, stiffness, residual noise, tilted
/// spawn, joint offsets, velocity kick), the mean's gradient; the clearance goal raised to
/// 0.3 m so that the soft-minimum penalty is active (checked) and differentiated.
#[test]
fn adjoint_matches_dual_gradient_over_robust_scenarios_with_clearance() {
    let mut s = settings(true, 0);
    s.robust.enabled = true;
    s.robust.scenarios = 3;
    s.clearance.goal = 0.3;
    let obj = objective_with(s, Integrator::ImplicitDamping);
    let per = obj.scenario_values(&obj.theta0()).unwrap();
    assert!(per.iter().all(|t| t.clearance < 0.3), "penalty active");
    assert!(obj.scenarios()[1].kick.iter().any(|&k| k != 0.0));
    check_objective(&obj, "robust, clearance", 1e-12);
}

/// The same over one checkpointed perturbed scenario (its kick re-applied when the settled
/// segment is re-simulated).
#[test]
fn adjoint_matches_dual_gradient_perturbed_scenario_checkpointed() {
    let mut s = settings(false, 23);
    s.robust.enabled = true;
    s.robust.scenarios = 1;
    s.robust.include_nominal = false;
    let obj = objective_with(s, Integrator::ImplicitDamping);
    check_objective(&obj, "perturbed, checkpointed", 1e-12);
}

/// Through the touchdown clock's hold at point 5 and the clock running on after the
/// touchdown (3.1 s of the paper's gait, whose first flight lands in that time; the six
/// times: `t_5` moves the held target and every prior read after the hold).
#[test]
fn adjoint_matches_dual_gradient_through_the_touchdown_hold() {
    let mut s = settings(true, 0);
    s.params = ParamSet::Times;
    s.rollout.duration = Some(3.1);
    s.rollout.clock = ClockMode::Touchdown;
    let paper = MainPoints::from_toml_file(root("tests/fixtures/gaits/paper_0.95m.toml")).unwrap();
    let obj = objective_on(s, Integrator::ImplicitDamping, paper);
    let th = obj.theta0();
    let (_, trace) = obj.trace(&th).unwrap();
    assert!(
        trace.iter().filter(|r| r.tau == th[4]).count() > 100,
        "the clock holds at t_5"
    );
    assert!(
        trace.last().unwrap().tau > th[4] + 0.1,
        "the clock ran on after touchdown"
    );
    // 3.1 s through a flight and a touchdown amplify the last bits: J agrees to 2.2e-12
    // relative and ∂J/∂θ to 4.5e-10 (measured)
    check_objective(&obj, "touchdown hold", 1e-11);
}

/// Each leg its own main points (72 parameters), through the touchdown hold (the first leg's
/// `t_5` moves every leg's held target), with leg 3's feet moved off the others' so the legs
/// differ: the adjoint equals the dual gradient, and a parameter of one leg moves J.
#[test]
fn adjoint_matches_dual_gradient_per_leg_through_the_touchdown_hold() {
    let mut s = settings(true, 0);
    s.params = ParamSet::PerLeg;
    s.rollout.duration = Some(3.1);
    s.rollout.clock = ClockMode::Touchdown;
    let paper = MainPoints::from_toml_file(root("tests/fixtures/gaits/paper_0.95m.toml")).unwrap();
    let obj = objective_on(s, Integrator::ImplicitDamping, paper);
    let mut th = obj.theta0();
    assert_eq!(th.len(), 72);
    th[3 * 18 + 6 + 2] += 0.004; // leg 4's x3
    let dual = obj.gradient(&th).unwrap();
    let adj = obj.gradient_adjoint(&th).unwrap();
    let dj = (adj.terms.objective - dual.terms.objective).abs();
    assert!(
        dj <= 1e-11 * dual.terms.objective.abs().max(1.0),
        "J differs by {dj:e}"
    );
    let ej = rel(&adj.grad_objective, &dual.grad_objective);
    let eg = rel(&adj.grad_torque_ratio, &dual.grad_torque_ratio);
    eprintln!("per leg: ∂J/∂θ rel {ej:.2e}, ∂g/∂θ rel {eg:.2e}");
    assert!(ej <= TOL, "∂J/∂θ adjoint vs dual rel {ej:.2e} > {TOL:e}");
    assert!(eg <= TOL, "∂g_τ/∂θ adjoint vs dual rel {eg:.2e} > {TOL:e}");
    // the legs differ: the same coordinate of two legs has different derivatives
    let (a, b) = (
        dual.grad_objective[6 + 2],
        dual.grad_objective[3 * 18 + 6 + 2],
    );
    assert!((a - b).abs() > 1e-9 * a.abs().max(b.abs()), "{a} vs {b}");
}

/// `rollout.stop_at_touchdown` (the single-jump objective): the rollout ends at the paper
/// gait's first touchdown, the end-of-cycle term read at the last airborne state (its linear
/// velocity scale on, so the falling trunk's speed is in it). The adjoint agrees with the
/// dual numbers, and both with central differences of the primal `J` (no event crosses
/// within the step).
#[test]
fn adjoint_matches_dual_gradient_stopped_at_touchdown() {
    let mut s = settings(true, 0);
    s.params = ParamSet::Times;
    s.rollout.duration = Some(6.0);
    s.rollout.clock = ClockMode::Touchdown;
    s.rollout.stop_at_touchdown = true;
    s.weights.terminal = 20.0;
    let paper = MainPoints::from_toml_file(root("tests/fixtures/gaits/paper_0.95m.toml")).unwrap();
    let obj = objective_on(s, Integrator::ImplicitDamping, paper);
    let th = obj.theta0();
    let (terms, trace) = obj.trace(&th).unwrap();
    let (last, before) = (trace[trace.len() - 1], trace[trace.len() - 2]);
    assert!(last.t < 5.0, "stopped at {} s, before the horizon", last.t);
    assert!(
        last.foot_force > 0.5 && before.foot_force <= 0.5,
        "at touchdown"
    );
    assert!(
        last.z > 0.3,
        "in the first landing, not a fall: z {}",
        last.z
    );
    assert!(terms.terminal > 0.0 && terms.fall == 0.0);
    check_objective(&obj, "stopped at touchdown", 1e-11);
    let dual = obj.gradient(&th).unwrap();
    let h = 1e-6;
    for i in 0..th.len() {
        let mut tp = th.clone();
        let mut tm = th.clone();
        tp[i] += h;
        tm[i] -= h;
        let fd =
            (obj.value(&tp).unwrap().objective - obj.value(&tm).unwrap().objective) / (2.0 * h);
        let g = dual.grad_objective[i];
        eprintln!("θ_{i}: dual {g:.6e}, fd {fd:.6e}");
        assert!(
            (fd - g).abs() <= 1e-3 * g.abs().max(1.0),
            "θ_{i}: dual {g:e} vs central difference {fd:e}"
        );
    }
}

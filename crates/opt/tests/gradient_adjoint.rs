//! The adjoint gradient (`Objective::gradient_adjoint`) against the dual-number gradient
//! (`Objective::gradient`): ∂J/∂θ and ∂g_τ/∂θ, all 18 parameters, over a 0.8 s rollout through
//! the push and liftoff (contact, friction and clipping active), with and without the velocity
//! feed-forward and with checkpointing. Tolerance 1e-8 relative in the 2-norm.

use lunar_model::{BaseKind, Model};
use lunar_mptg::{LegGeometry, MainPoints};
use lunar_opt::{Objective, ObjectiveSettings, ParamSet};
use lunar_sim::{Integrator, SimSettings};

const TOL: f64 = 1e-8;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

fn objective(feedforward: bool, checkpoint: usize, integrator: Integrator) -> Objective {
    let model = Model::from_urdf_file(root("assets/a1/a1.urdf"), BaseKind::Floating)
        .unwrap()
        .model;
    let mut s = ObjectiveSettings {
        params: ParamSet::TimesAndPositions,
        ..Default::default()
    };
    s.rollout.duration = Some(0.8);
    s.rollout.settle_time = 0.2;
    s.rollout.velocity_feedforward = feedforward;
    s.rollout.adjoint_checkpoint = checkpoint;
    let mut points = MainPoints::default_a1();
    points.points[0].t = 0.02;
    let mut sim = SimSettings::default();
    sim.integrator = integrator;
    Objective::new(model, sim, s, points, LegGeometry::a1()).unwrap()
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
    let th = obj.theta0();
    let dual = obj.gradient(&th).unwrap();
    let adj = obj.gradient_adjoint(&th).unwrap();
    let dj = (adj.terms.objective - dual.terms.objective).abs();
    assert!(
        dj <= 1e-12 * dual.terms.objective.abs().max(1.0),
        "J differs by {dj:e}"
    );
    let ej = rel(&adj.grad_objective, &dual.grad_objective);
    let eg = rel(&adj.grad_torque_ratio, &dual.grad_torque_ratio);
    eprintln!(
        "ff {feedforward} checkpoint {checkpoint} {integrator:?}: ∂J/∂θ rel {ej:.2e}, ∂g/∂θ rel {eg:.2e}"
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

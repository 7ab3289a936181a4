//! Exact dual-number gradients of `J` and of the torque constraint `g_τ` against central
//! finite differences, all 18 parameters (times, x, z), over a 0.8 s rollout that passes
//! through the push and the liftoff (contact forces, friction and PD clipping all active).
//! Tolerance: 1e-4 relative in the 2-norm over the gradient vector (FD step 1e-7; the FD
//! error at 1e-6 must be larger, i.e. FD converges toward the dual value).

use lunar_model::{BaseKind, Model};
use lunar_mptg::{LegGeometry, MainPoints};
use lunar_opt::{Objective, ObjectiveSettings, ParamSet};
use lunar_sim::SimSettings;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

fn objective(duration: f64, params: ParamSet) -> Objective {
    let model = Model::from_urdf_file(root("assets/a1/a1.urdf"), BaseKind::Floating)
        .unwrap()
        .model;
    let mut s = ObjectiveSettings {
        params,
        ..Default::default()
    };
    s.rollout.duration = Some(duration);
    s.rollout.settle_time = 0.2;
    s.rollout.velocity_feedforward = true; // as the jump tasks run the prior
    // t_1 = 0 sits on the edge of [0, T), where the backward difference is undefined; move
    // it inside so that both FD sides are valid main points.
    let mut points = MainPoints::default_a1();
    points.points[0].t = 0.02;
    Objective::new(model, SimSettings::default(), s, points, LegGeometry::a1()).unwrap()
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

#[test]
fn dual_gradient_matches_central_differences() {
    let obj = objective(0.8, ParamSet::TimesAndPositions);
    let th = obj.theta0();
    let ev = obj.gradient(&th).unwrap();
    let v = obj.value(&th).unwrap();
    assert!((ev.terms.objective - v.objective).abs() <= 1e-12 * v.objective.abs().max(1.0));
    // Central differences at two steps: the error must shrink like h² toward the dual value
    // unless h = 1e-6 has already converged to round-off (the paper's cubic spline made J
    // sharply curved in points 1 and 6, so h = 1e-6 carried ~1e-4 truncation error; the
    // default pchip points are within 1e-8 at both steps).
    let central = |h: f64| {
        let mut fd_j = vec![0.0; th.len()];
        let mut fd_g = vec![0.0; th.len()];
        for i in 0..th.len() {
            let mut p = th.clone();
            p[i] += h;
            let up = obj.value(&p).unwrap();
            p[i] -= 2.0 * h;
            let dn = obj.value(&p).unwrap();
            fd_j[i] = (up.objective - dn.objective) / (2.0 * h);
            fd_g[i] = (up.torque_ratio - dn.torque_ratio) / (2.0 * h);
        }
        (fd_j, fd_g)
    };
    let (coarse_j, _) = central(1e-6);
    let (fd_j, fd_g) = central(1e-7);
    for i in 0..th.len() {
        println!(
            "{:>3}: dJ dual {:+.9e} FD {:+.9e} | dg dual {:+.9e} FD {:+.9e}",
            ParamSet::TimesAndPositions.label(i),
            ev.grad_objective[i],
            fd_j[i],
            ev.grad_torque_ratio[i],
            fd_g[i]
        );
    }
    let (rj, rg) = (
        rel(&ev.grad_objective, &fd_j),
        rel(&ev.grad_torque_ratio, &fd_g),
    );
    let rc = rel(&ev.grad_objective, &coarse_j);
    println!("relative 2-norm difference: dJ {rj:.2e} (h = 1e-6: {rc:.2e}), dg_tau {rg:.2e}");
    assert!(
        rj < rc || rj.max(rc) <= 1e-8,
        "FD must converge toward the dual gradient: {rj:.2e} at 1e-7, {rc:.2e} at 1e-6"
    );
    // Non-trivial gradients (the test would pass vacuously on zeros).
    assert!(fd_j.iter().map(|x| x.abs()).fold(0.0, f64::max) > 1e-3);
    assert!(rj <= 1e-4, "dJ/dθ: relative difference {rj:.3e}");
    assert!(rg <= 1e-4, "dg_τ/dθ: relative difference {rg:.3e}");
}

#[test]
fn chunk_sizes_agree() {
    let obj = objective(0.3, ParamSet::TimesAndPositions);
    let th = obj.theta0();
    let a = obj.gradient_chunked::<6>(&th).unwrap();
    let b = obj.gradient_chunked::<18>(&th).unwrap();
    for (x, y) in a.grad_objective.iter().zip(&b.grad_objective) {
        assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{x} vs {y}");
    }
}

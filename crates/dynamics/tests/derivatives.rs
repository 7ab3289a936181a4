//! Analytic RNEA / ABA derivatives against forward-mode dual numbers (one `Dual64` pass per
//! tangent direction through `integrate`, so free-flyer columns are Pinocchio's tangent
//! ones): norm-wise relative ‖analytic − dual‖_F / ‖dual‖_F ≤ 1e-10 on every test model.

mod common;

use common::*;
use lunar_dynamics::{
    Data, DerivativesData, aba, aba_derivatives, crba, integrate, rnea, rnea_derivatives,
};
use lunar_model::Model;
use nalgebra::DMatrix;
use num_dual::Dual64;

const TOL: f64 = 1e-10;

fn lift(x: &[f64]) -> Vec<Dual64> {
    x.iter().map(|&a| Dual64::from_re(a)).collect()
}

fn seeded(x: &[f64], k: usize) -> Vec<Dual64> {
    let mut d = lift(x);
    d[k].eps = 1.0;
    d
}

/// `q ⊕ ε e_k` as dual numbers (tangent direction `k`).
fn q_tangent(md: &Model<Dual64>, q: &[f64], k: usize) -> Vec<Dual64> {
    let mut e = vec![Dual64::from_re(0.0); md.nv];
    e[k].eps = 1.0;
    let mut out = lift(q);
    integrate(md, &lift(q), &e, Dual64::from_re(1.0), &mut out).unwrap();
    out
}

/// Which argument a dual column differentiates.
#[derive(Clone, Copy)]
enum Wrt {
    Q,
    V,
    Last,
}

/// Columns of `∂f/∂x` by dual numbers, `f` = RNEA (`last` = a) or ABA (`last` = τ).
fn dual_jacobian(
    model: &Model<f64>,
    q: &[f64],
    v: &[f64],
    last: &[f64],
    wrt: Wrt,
    use_aba: bool,
) -> DMatrix<f64> {
    let md: Model<Dual64> = model.cast();
    let mut data = Data::new(&md);
    let nv = model.nv;
    let mut jac = DMatrix::zeros(nv, nv);
    for k in 0..nv {
        let (qd, vd, ld) = match wrt {
            Wrt::Q => (q_tangent(&md, q, k), lift(v), lift(last)),
            Wrt::V => (lift(q), seeded(v, k), lift(last)),
            Wrt::Last => (lift(q), lift(v), seeded(last, k)),
        };
        let out = if use_aba {
            aba(&md, &mut data, &qd, &vd, &ld, &[]).unwrap().clone()
        } else {
            rnea(&md, &mut data, &qd, &vd, &ld, &[]).unwrap().clone()
        };
        for r in 0..nv {
            jac[(r, k)] = out[r].eps;
        }
    }
    jac
}

fn rel_f(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).norm() / b.norm().max(1e-300)
}

fn states(model: &Model<f64>, seed: u64, n: usize) -> Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let mut r = rng(seed);
    (0..n).map(|_| random_state(model, &mut r)).collect()
}

#[test]
fn rnea_derivatives_match_dual_numbers() {
    let mut worst = 0.0f64;
    for (name, model) in models() {
        let mut dd = DerivativesData::new(&model);
        let mut data = Data::new(&model);
        for (k, (q, v, a)) in states(&model, 31, 2).into_iter().enumerate() {
            rnea_derivatives(&model, &mut dd, &q, &v, &a);
            let tau = rnea(&model, &mut data, &q, &v, &a, &[]).unwrap().clone();
            let e = (&dd.tau - &tau).norm() / tau.norm();
            assert!(e <= TOL, "{name} state {k}: τ rel {e:.2e}");
            let m = crba(&model, &mut data, &q).unwrap().clone();
            let e = rel_f(&dd.mass_matrix, &m);
            assert!(e <= TOL, "{name} state {k}: M vs CRBA rel {e:.2e}");
            for (wrt, got, what) in [
                (Wrt::Q, &dd.dtau_dq, "∂τ/∂q"),
                (Wrt::V, &dd.dtau_dv, "∂τ/∂v"),
                (Wrt::Last, &dd.mass_matrix, "∂τ/∂a"),
            ] {
                let want = dual_jacobian(&model, &q, &v, &a, wrt, false);
                let e = rel_f(got, &want);
                worst = worst.max(e);
                assert!(
                    e <= TOL,
                    "{name} state {k}: {what} analytic vs dual rel {e:.2e} > {TOL:e}"
                );
            }
        }
    }
    eprintln!("worst analytic vs dual rel error: {worst:.2e}");
}

#[test]
fn aba_derivatives_match_dual_numbers() {
    let mut worst = 0.0f64;
    for (name, model) in models() {
        let mut dd = DerivativesData::new(&model);
        let mut data = Data::new(&model);
        for (k, (q, v, tau)) in states(&model, 32, 2).into_iter().enumerate() {
            aba_derivatives(&model, &mut data, &mut dd, &q, &v, &tau).unwrap();
            for (wrt, got, what) in [
                (Wrt::Q, &dd.daba_dq, "∂q̈/∂q"),
                (Wrt::V, &dd.daba_dv, "∂q̈/∂v"),
                (Wrt::Last, &dd.minv, "∂q̈/∂τ"),
            ] {
                let want = dual_jacobian(&model, &q, &v, &tau, wrt, true);
                let e = rel_f(got, &want);
                worst = worst.max(e);
                assert!(
                    e <= TOL,
                    "{name} state {k}: {what} analytic vs dual rel {e:.2e} > {TOL:e}"
                );
            }
        }
    }
    eprintln!("worst analytic vs dual rel error: {worst:.2e}");
}

/// Identity across algorithms: `M · M⁻¹ = 1` and `M ∂q̈/∂q = −∂τ/∂q` at `a = q̈`.
#[test]
fn aba_derivatives_invert_rnea_derivatives() {
    let model = common::models::a1();
    let mut dd = DerivativesData::new(&model);
    let mut data = Data::new(&model);
    for (q, v, tau) in states(&model, 33, 4) {
        aba_derivatives(&model, &mut data, &mut dd, &q, &v, &tau).unwrap();
        let id = &dd.mass_matrix * &dd.minv;
        let e = (id - DMatrix::identity(model.nv, model.nv)).norm();
        assert!(e <= 1e-11, "‖M M⁻¹ − 1‖ = {e:.2e}");
        let r = &dd.mass_matrix * &dd.daba_dq + &dd.dtau_dq;
        let e = r.norm() / dd.dtau_dq.norm();
        assert!(e <= 1e-12, "‖M ∂q̈/∂q + ∂τ/∂q‖ rel {e:.2e}");
    }
}

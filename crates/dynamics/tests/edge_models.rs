//! Every newly accepted URDF edge case (mass 0, point masses, PSD tensors on the boundary:
//! `crates/model/tests/common/edge_cases.rs`) gives finite forward dynamics that agree with
//! CRBA and RNEA: `M·ABA(q, v, τ) + nle = τ` and `RNEA(q, v, ABA) = τ`; so does every case
//! accepted with a warning (issue 27: non-physical but harmless inertias, ±1e16 limits).

mod common;
#[path = "../../model/tests/common/edge_cases.rs"]
mod edge_cases;

use common::{random_state, rel, rng};
use lunar_dynamics::{Data, aba, crba, nonlinear_effects, rnea};
use lunar_model::Model;
use nalgebra::DVector;

#[test]
fn accepted_edge_cases_satisfy_the_dynamics_identities() {
    let mut r = rng(12);
    let warned = edge_cases::warned()
        .into_iter()
        .map(|w| edge_cases::Accepted {
            name: w.name,
            base: w.base,
            xml: w.xml,
        });
    for case in edge_cases::accepted().into_iter().chain(warned) {
        let model = Model::from_urdf_str(&case.xml, case.base)
            .unwrap_or_else(|e| panic!("{}: {e}", case.name))
            .model;
        let mut data = Data::new(&model);
        for _ in 0..20 {
            let (q, v, tau) = random_state(&model, &mut r);
            let qdd = aba(&model, &mut data, &q, &v, &tau, &[]).unwrap().clone();
            assert!(qdd.iter().all(|x| x.is_finite()), "{}: {qdd}", case.name);
            let m = crba(&model, &mut data, &q).unwrap().clone();
            let nle = nonlinear_effects(&model, &mut data, &q, &v)
                .unwrap()
                .clone();
            let tau_back = &m * &qdd + nle;
            let t = DVector::from_column_slice(&tau);
            let scale = 1.0 + m.norm() * qdd.norm();
            assert!(
                (&tau_back - &t).norm() <= 1e-9 * scale,
                "{}: M qdd + nle != tau",
                case.name
            );
            let tau_rnea = rnea(&model, &mut data, &q, &v, qdd.as_slice(), &[]).unwrap();
            assert!(
                rel(tau_rnea.as_slice(), &tau) <= 1e-9 * scale,
                "{}: RNEA(ABA) != tau",
                case.name
            );
        }
    }
}

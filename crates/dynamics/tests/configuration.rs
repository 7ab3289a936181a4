//! integrate / difference on the free-flyer manifold.

mod common;

use common::*;
use lunar_dynamics::{difference, integrate};

#[test]
fn difference_inverts_integrate() {
    for (name, model) in models() {
        let mut r = rng(23);
        for k in 0..10 {
            let (q, v, _) = random_state(&model, &mut r);
            let mut q1 = vec![0.0; model.nq];
            integrate(&model, &q, &v, 0.7, &mut q1).unwrap();
            if model.nq >= 7 && model.bodies[0].joint.nq() == 7 {
                let n: f64 = q1[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!(
                    (n - 1.0).abs() <= 1e-15,
                    "{name}: quaternion norm after integrate {n} (tol 1e-15)"
                );
            }
            let mut d = vec![0.0; model.nv];
            difference(&model, &q, &q1, &mut d).unwrap();
            let want: Vec<f64> = v.iter().map(|x| x * 0.7).collect();
            let e = rel(&d, &want);
            assert!(
                e <= 1e-12,
                "{name} state {k}: difference(q, q ⊕ 0.7v).unwrap() vs 0.7v: rel {e:.2e} > 1e-12"
            );
            // tiny steps exercise the small-angle series
            integrate(&model, &q, &v, 1e-6, &mut q1).unwrap();
            difference(&model, &q, &q1, &mut d).unwrap();
            let want: Vec<f64> = v.iter().map(|x| x * 1e-6).collect();
            let e = rel(&d, &want);
            assert!(e <= 1e-9, "{name} state {k}: small step rel {e:.2e} > 1e-9");
        }
    }
}

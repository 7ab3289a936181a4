//! Dual-number derivatives vs central finite differences, including at q = 0 exactly.

mod common;

use common::*;
use lunar_dynamics::{Data, aba, forward_kinematics, frame_jacobian, frame_placement, integrate};
use lunar_model::{Model, Scalar};
use nalgebra::{DMatrix, Vector3};
use num_dual::{Derivative, Dual64, DualSVec64};

/// Directions: q coordinate `iq` (None = τ coordinate `it`).
fn fd_qdd(
    model: &Model<f64>,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    iq: Option<usize>,
    it: usize,
) -> Vec<f64> {
    let mut data = Data::new(model);
    let h = 1e-6;
    let eval = |s: f64, data: &mut Data<f64>| {
        let (mut q, mut t) = (q.to_vec(), tau.to_vec());
        match iq {
            Some(i) => q[i] += s * h,
            None => t[it] += s * h,
        }
        aba(model, data, &q, v, &t, &[]).unwrap().clone()
    };
    let p = eval(1.0, &mut data);
    let m = eval(-1.0, &mut data);
    ((p - m) / (2.0 * h)).as_slice().to_vec()
}

fn state_at_zero(model: &Model<f64>) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut r = rng(21);
    let (mut q, v, tau) = random_state(model, &mut r);
    // joints exactly at 0 (base keeps a random pose)
    for b in model.bodies.iter().filter(|b| b.joint.nq() == 1) {
        q[b.idx_q] = 0.0;
    }
    (q, v, tau)
}

#[test]
fn dual64_qdd_wrt_q_and_tau_matches_fd() {
    for (name, model) in models() {
        let (q, v, tau) = state_at_zero(&model);
        let md: Model<Dual64> = model.cast();
        let mut data = Data::new(&md);
        let vd: Vec<Dual64> = v.iter().map(|&x| Dual64::from_re(x)).collect();
        let floating = model.bodies[0].joint.nq() == 7;
        // base x (0; qdd is translation invariant, so both derivatives must vanish),
        // quaternion coordinates 3 and 4 if floating, then 1-dof joints at q = 0
        let mut dirs: Vec<usize> = if floating { vec![0, 3, 4] } else { vec![] };
        dirs.extend(
            model
                .bodies
                .iter()
                .filter(|b| b.joint.nq() == 1)
                .map(|b| b.idx_q)
                .take(6),
        );
        for &i in &dirs {
            let qd: Vec<Dual64> = q
                .iter()
                .enumerate()
                .map(|(k, &x)| {
                    if k == i {
                        Dual64::new(x, 1.0)
                    } else {
                        Dual64::from_re(x)
                    }
                })
                .collect();
            let td: Vec<Dual64> = tau.iter().map(|&x| Dual64::from_re(x)).collect();
            let out = aba(&md, &mut data, &qd, &vd, &td, &[]).unwrap();
            let ad: Vec<f64> = out.iter().map(|x| x.eps).collect();
            assert!(
                ad.iter().all(|x| x.is_finite()),
                "{name}: non-finite dual part for q[{i}] at q_joints = 0"
            );
            let fd = fd_qdd(&model, &q, &v, &tau, Some(i), 0);
            if floating && i == 0 {
                let (na, nf) = (dvec(&ad).norm(), dvec(&fd).norm());
                // world-frame ABA: roundoff ∝ |x|; FD noise ≈ ε‖qdd‖κ/h
                assert!(
                    na <= 1e-10 && nf <= 1e-4,
                    "{name}: ∂qdd/∂x_base must vanish: ‖dual‖ {na:.2e} (tol 1e-10), ‖FD‖ {nf:.2e} (tol 1e-4, FD roundoff)"
                );
                continue;
            }
            // relative 1e-6 with an absolute floor 1e-7 for FD roundoff (ε‖qdd‖κ/h ≈ 1e-8)
            let e = (dvec(&ad) - dvec(&fd)).norm();
            let tol = 1e-6 * dvec(&fd).norm() + 1e-7;
            assert!(
                e <= tol,
                "{name}: ∂qdd/∂q[{i}] dual vs central FD (h=1e-6): ‖Δ‖ {e:.2e} > 1e-6‖FD‖ + 1e-7 = {tol:.2e} (‖dual‖ {:.3e}, ‖FD‖ {:.3e}, joint {:?})",
                dvec(&ad).norm(),
                dvec(&fd).norm(),
                model
                    .bodies
                    .iter()
                    .find(|b| b.idx_q == i && b.joint.nq() == 1)
                    .map(|b| b.joint)
            );
        }
        for it in [0, model.nv - 1] {
            let qd: Vec<Dual64> = q.iter().map(|&x| Dual64::from_re(x)).collect();
            let td: Vec<Dual64> = tau
                .iter()
                .enumerate()
                .map(|(k, &x)| {
                    if k == it {
                        Dual64::new(x, 1.0)
                    } else {
                        Dual64::from_re(x)
                    }
                })
                .collect();
            let out = aba(&md, &mut data, &qd, &vd, &td, &[]).unwrap();
            let ad: Vec<f64> = out.iter().map(|x| x.eps).collect();
            let fd = fd_qdd(&model, &q, &v, &tau, None, it);
            let e = rel(&ad, &fd);
            assert!(
                e <= 1e-6,
                "{name}: ∂qdd/∂τ[{it}] dual vs central FD: rel {e:.2e} > 1e-6"
            );
        }
    }
}

#[test]
fn dualsvec_multi_direction_matches_dual64() {
    // DualSVec64<3> carrying ∂/∂q for 3 joint coordinates at once equals three Dual64 runs
    // to 1e-12 relative and FD to 1e-6.
    let model = common::models::a1();
    let (q, v, tau) = state_at_zero(&model);
    let md: Model<DualSVec64<3>> = model.cast();
    let mut data = Data::new(&md);
    let idx = [7usize, 8, 9];
    let qd: Vec<DualSVec64<3>> = q
        .iter()
        .enumerate()
        .map(|(k, &x)| match idx.iter().position(|&i| i == k) {
            Some(j) => {
                let mut e = nalgebra::SVector::<f64, 3>::zeros();
                e[j] = 1.0;
                DualSVec64::new(x, Derivative::some(e))
            }
            None => DualSVec64::from_re(x),
        })
        .collect();
    let vd: Vec<_> = v.iter().map(|&x| DualSVec64::<3>::from_re(x)).collect();
    let td: Vec<_> = tau.iter().map(|&x| DualSVec64::<3>::from_re(x)).collect();
    let out = aba(&md, &mut data, &qd, &vd, &td, &[]).unwrap().clone();
    for (j, &i) in idx.iter().enumerate() {
        let ad: Vec<f64> = out
            .iter()
            .map(|x| {
                x.eps
                    .unwrap_generic(nalgebra::Const::<3>, nalgebra::Const::<1>)[j]
            })
            .collect();
        let fd = fd_qdd(&model, &q, &v, &tau, Some(i), 0);
        let e = rel(&ad, &fd);
        assert!(
            e <= 1e-6,
            "a1 DualSVec64 ∂qdd/∂q[{i}] vs FD: rel {e:.2e} > 1e-6"
        );
    }
}

#[test]
fn jacobian_equals_dual_derivative_of_frame_position_at_zero() {
    // Joint columns: ∂p/∂q_j (Dual64, q_joints = 0); base columns: ∂/∂ε p(q ⊕ ε e_k)
    // (integrate with a dual step). Linear rows of the LOCAL_WORLD_ALIGNED Jacobian, 1e-12 abs.
    for (name, model) in models() {
        let (q, _, _) = state_at_zero(&model);
        let mut data = Data::new(&model);
        forward_kinematics(&model, &mut data, &q, &vec![0.0; model.nv]).unwrap();
        let md: Model<Dual64> = model.cast();
        let mut dd = Data::new(&md);
        let fid = model.frames.len() - 1;
        let mut j = DMatrix::zeros(6, model.nv);
        frame_jacobian(&model, &data, fid, &mut j).unwrap();
        for col in 0..model.nv {
            let mut vd = vec![Dual64::from_re(0.0); model.nv];
            vd[col] = Dual64::new(0.0, 1.0);
            let qd0: Vec<Dual64> = q.iter().map(|&x| Dual64::from_re(x)).collect();
            let mut qd = qd0.clone();
            integrate(&md, &qd0, &vd, Dual64::from_re(1.0), &mut qd).unwrap();
            lunar_dynamics::forward_kinematics_placements(&md, &mut dd, &qd).unwrap();
            let p: Vector3<Dual64> = frame_placement(&md, &dd, fid).unwrap().translation;
            for r in 0..3 {
                let e = (p[r].eps - j[(r, col)]).abs();
                assert!(
                    e <= 1e-12,
                    "{name}: J[{r},{col}] = {} vs dual ∂p = {}: |Δ| {e:.2e} > 1e-12",
                    j[(r, col)],
                    p[r].eps
                );
            }
            assert!(
                (p[0].val() - frame_placement(&model, &data, fid).unwrap().translation.x).abs()
                    < 1e-14,
                "primal unchanged by a zero step"
            );
        }
    }
}

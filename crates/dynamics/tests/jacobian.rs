//! Frame Jacobian: J v = frame velocity from FK; J vs finite differences of the placement.

mod common;

use common::*;
use lunar_dynamics::{
    Data, forward_kinematics, frame_jacobian, frame_placement, frame_velocity, integrate,
};
use nalgebra::{DMatrix, Matrix3, Vector3};

fn log3(r: &Matrix3<f64>) -> Vector3<f64> {
    let c = ((r.trace() - 1.0) / 2.0).clamp(-1.0, 1.0);
    let t = c.acos();
    let w = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    );
    if t < 1e-9 {
        w * 0.5
    } else {
        w * (t / (2.0 * t.sin()))
    }
}

#[test]
fn jacobian_times_v_is_frame_velocity() {
    for (name, model) in models() {
        let mut data = Data::new(&model);
        let mut r = rng(13);
        let mut j = DMatrix::zeros(6, model.nv);
        for k in 0..10 {
            let (q, v, _) = random_state(&model, &mut r);
            forward_kinematics(&model, &mut data, &q, &v).unwrap();
            for fid in [0, model.frames.len() / 2, model.frames.len() - 1] {
                frame_jacobian(&model, &data, fid, &mut j).unwrap();
                let jv = &j * dvec(&v);
                let fv = frame_velocity(&model, &data, fid).unwrap();
                let want = [
                    fv.linear.x,
                    fv.linear.y,
                    fv.linear.z,
                    fv.angular.x,
                    fv.angular.y,
                    fv.angular.z,
                ];
                let e = rel(jv.as_slice(), &want);
                assert!(
                    e <= 1e-12,
                    "{name} state {k} frame {fid}: ‖Jv − v_frame‖/‖v_frame‖ = {e:.2e} > 1e-12"
                );
            }
        }
    }
}

#[test]
fn jacobian_matches_finite_differences_of_placement() {
    // column k ≈ (p(q ⊕ h e_k) − p(q ⊕ −h e_k))/2h (linear) and log(R₊ R₋ᵀ)/2h (angular, world);
    // h = 1e-6, O(h²) truncation → asserted 1e-7 absolute per column.
    for (name, model) in models() {
        let mut data = Data::new(&model);
        let mut r = rng(17);
        let (q, _, _) = random_state(&model, &mut r);
        let zero = vec![0.0; model.nv];
        let fid = model.frames.len() - 1;
        forward_kinematics(&model, &mut data, &q, &zero).unwrap();
        let mut j = DMatrix::zeros(6, model.nv);
        frame_jacobian(&model, &data, fid, &mut j).unwrap();
        let h = 1e-6;
        for col in 0..model.nv {
            let mut pl = [frame_placement(&model, &data, fid).unwrap(); 2];
            for (s, sign) in [1.0, -1.0].into_iter().enumerate() {
                let mut dv = zero.clone();
                dv[col] = sign * h;
                let mut qh = q.clone();
                integrate(&model, &q, &dv, 1.0, &mut qh).unwrap();
                forward_kinematics(&model, &mut data, &qh, &zero).unwrap();
                pl[s] = frame_placement(&model, &data, fid).unwrap();
            }
            let lin = (pl[0].translation - pl[1].translation) / (2.0 * h);
            let ang = log3(&(pl[0].rotation * pl[1].rotation.transpose())) / (2.0 * h);
            for r in 0..3 {
                let (el, ea) = (
                    (lin[r] - j[(r, col)]).abs(),
                    (ang[r] - j[(r + 3, col)]).abs(),
                );
                assert!(
                    el <= 1e-7 && ea <= 1e-7,
                    "{name} col {col} row {r}: |ΔJ_lin| {el:.2e}, |ΔJ_ang| {ea:.2e} > 1e-7"
                );
            }
        }
    }
}

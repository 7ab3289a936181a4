//! Conservation laws on the free-floating A1 in zero gravity, and the power balance.

mod common;

use common::*;
use lunar_dynamics::{Data, aba, centroidal_momentum, integrate, kinetic_energy, potential_energy};
use lunar_model::Model;
use nalgebra::Vector3;

/// Embedded ODE for RK4: ẋ = (q̇, v̇) with q̇ = G(q)v (ṗ = R v_lin, quaternion
/// q̇ = ½ q ⊗ (ω, 0), joints q̇ = v) and v̇ = aba(q, v, 0).unwrap().
fn deriv(
    model: &Model<f64>,
    data: &mut Data<f64>,
    q: &[f64],
    v: &[f64],
    dq: &mut [f64],
    dv: &mut [f64],
) {
    let (x, y, z, w) = (q[3], q[4], q[5], q[6]);
    let r = lunar_dynamics::joint::quat_to_matrix(x, y, z, w);
    let p = r * Vector3::new(v[0], v[1], v[2]);
    dq[0..3].copy_from_slice(p.as_slice());
    let (ox, oy, oz) = (v[3], v[4], v[5]);
    dq[3] = 0.5 * (w * ox + y * oz - z * oy);
    dq[4] = 0.5 * (w * oy + z * ox - x * oz);
    dq[5] = 0.5 * (w * oz + x * oy - y * ox);
    dq[6] = -0.5 * (x * ox + y * oy + z * oz);
    for b in &model.bodies[1..] {
        dq[b.idx_q] = v[b.idx_v];
    }
    let zero = vec![0.0; model.nv];
    dv.copy_from_slice(aba(model, data, q, v, &zero, &[]).unwrap().as_slice());
}

#[test]
fn free_floating_a1_conserves_energy_and_momentum() {
    let mut model = testing_a1();
    model.gravity = Vector3::zeros();
    let mut data = Data::new(&model);
    let mut r = rng(11);
    let (mut q, mut v, _) = random_state(&model, &mut r);
    let (nq, nv) = (model.nq, model.nv);
    let e0 = kinetic_energy(&model, &mut data, &q, &v).unwrap();
    let h0 = centroidal_momentum(&model, &mut data, &q, &v).unwrap();
    // RK4, dt = 1e-3 s for T = 5 s (N = 5000 steps). Local error per step ≈ (Ω dt)⁵/5!
    // relative, Ω the fastest rate of the motion; with |v| ≤ 1 the light calves spin at
    // Ω ≲ 20 rad/s: N (Ω dt)⁵ / 120 = 5000 · 3.2e-9 / 120 ≈ 1.3e-10. We assert 1e-9
    // (relative to the initial kinetic energy / momentum norm), leaving ~8× margin.
    let dt = 1e-3;
    let steps = 5000;
    let bound = 1e-9;
    let mut k = vec![(vec![0.0; nq], vec![0.0; nv]); 4];
    let mut qs = vec![0.0; nq];
    let mut vs = vec![0.0; nv];
    for _ in 0..steps {
        for s in 0..4 {
            let c = [0.0, 0.5, 0.5, 1.0][s] * dt;
            for i in 0..nq {
                qs[i] = q[i] + if s > 0 { c * k[s - 1].0[i] } else { 0.0 };
            }
            for i in 0..nv {
                vs[i] = v[i] + if s > 0 { c * k[s - 1].1[i] } else { 0.0 };
            }
            let (dq, dv) = &mut k[s];
            deriv(&model, &mut data, &qs, &vs, dq, dv);
        }
        for i in 0..nq {
            q[i] += dt / 6.0 * (k[0].0[i] + 2.0 * k[1].0[i] + 2.0 * k[2].0[i] + k[3].0[i]);
        }
        for i in 0..nv {
            v[i] += dt / 6.0 * (k[0].1[i] + 2.0 * k[1].1[i] + 2.0 * k[2].1[i] + k[3].1[i]);
        }
        let n = (q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]).sqrt();
        q[3..7].iter_mut().for_each(|x| *x /= n);
    }
    let e1 = kinetic_energy(&model, &mut data, &q, &v).unwrap();
    let h1 = centroidal_momentum(&model, &mut data, &q, &v).unwrap();
    let de = ((e1 - e0) / e0).abs();
    eprintln!(
        "energy drift {de:.2e}, momenta {:.2e} {:.2e}",
        (h1.linear - h0.linear).norm(),
        (h1.angular - h0.angular).norm()
    );
    assert!(
        de <= bound,
        "relative kinetic-energy drift over 5 s = {de:.3e} > {bound:e}"
    );
    let dl = (h1.linear - h0.linear).norm() / h0.linear.norm();
    assert!(
        dl <= bound,
        "relative linear-momentum drift = {dl:.3e} > {bound:e}"
    );
    let da = (h1.angular - h0.angular).norm() / h0.angular.norm();
    assert!(
        da <= bound,
        "relative centroidal angular-momentum drift = {da:.3e} > {bound:e}"
    );
}

fn testing_a1() -> Model<f64> {
    common::models::a1()
}

#[test]
fn power_balance_gravity_free() {
    // d/dt KE = vᵀτ without gravity: central difference along (q ⊕ ±h v, v ± h q̈),
    // O(h²) error with h = 1e-5 → asserted 1e-6 relative.
    for (name, mut model) in models() {
        model.gravity = Vector3::zeros();
        let mut data = Data::new(&model);
        let mut r = rng(5);
        for k in 0..5 {
            let (q, v, tau) = random_state(&model, &mut r);
            let qdd = aba(&model, &mut data, &q, &v, &tau, &[]).unwrap().clone();
            let h = 1e-5;
            let mut e = [0.0; 2];
            for (j, s) in [1.0, -1.0].into_iter().enumerate() {
                let mut qh = vec![0.0; model.nq];
                integrate(&model, &q, &v, s * h, &mut qh).unwrap();
                let vh: Vec<f64> = v
                    .iter()
                    .zip(qdd.iter())
                    .map(|(a, b)| a + s * h * b)
                    .collect();
                e[j] = kinetic_energy(&model, &mut data, &qh, &vh).unwrap();
            }
            let dke = (e[0] - e[1]) / (2.0 * h);
            let power: f64 = v.iter().zip(&tau).map(|(a, b)| a * b).sum();
            let err = (dke - power).abs() / power.abs().max(1e-3);
            assert!(
                err <= 1e-6,
                "{name} state {k}: dKE/dt = {dke} vs vᵀτ = {power}: rel {err:.2e} > 1e-6"
            );
        }
    }
}

#[test]
fn potential_energy_gradient_is_gravity_torque() {
    // ∂PE/∂q_j (joints) = g(q)_j = rnea(q, 0, 0).unwrap()_j; central differences h = 1e-6, tol 1e-6 rel.
    for (name, model) in models() {
        let mut data = Data::new(&model);
        let mut r = rng(9);
        let (q, _, _) = random_state(&model, &mut r);
        let g = lunar_dynamics::gravity_torques(&model, &mut data, &q)
            .unwrap()
            .clone();
        for b in model.bodies.iter().filter(|b| b.joint.nv() == 1) {
            let h = 1e-6;
            let mut qp = q.clone();
            qp[b.idx_q] += h;
            let ep = potential_energy(&model, &mut data, &qp).unwrap();
            qp[b.idx_q] -= 2.0 * h;
            let em = potential_energy(&model, &mut data, &qp).unwrap();
            let d = (ep - em) / (2.0 * h);
            let err = (d - g[b.idx_v]).abs() / g.norm().max(1e-12);
            assert!(
                err <= 1e-6,
                "{name} joint {}: ∂PE/∂q = {d} vs g = {}: {err:.2e} > 1e-6 (rel to ‖g‖)",
                b.joint_name,
                g[b.idx_v]
            );
        }
    }
}

//! `World::step_derivatives` against central finite differences of `World::step`, for both
//! integrators, on the A1 standing on the ground (four foot contacts, sliding a little so that
//! friction is in its smooth regime, PD unclipped, away from every kink): norm-wise relative
//! ‖analytic − FD‖_F / ‖FD‖_F ≤ 1e-6 per block of A and for B. Tangent coordinates: the base
//! is perturbed by `q ⊕ h e_k` and compared by `difference`.

mod common;

use lunar_dynamics::{difference, integrate};
use lunar_sim::{Integrator, SimSettings, StepDerivatives, World, leg_pose_target};
use nalgebra::{DMatrix, DVector};

const TOL: f64 = 1e-6;

/// The A1 with its feet ~0.3 mm in the ground, a small tilt and a random-ish velocity.
fn standing(integrator: Integrator) -> (World<f64>, Vec<f64>) {
    let mut s = SimSettings::default();
    s.integrator = integrator;
    let model = common::a1();
    let mut w = World::new(model.clone(), s).unwrap();
    let pose = [0.0, 0.9, -1.8];
    let targets: Vec<f64> = model
        .joint_names
        .iter()
        .enumerate()
        .map(|(j, n)| leg_pose_target(n, &pose) + 0.01 * (j as f64 * 0.7).sin())
        .collect();
    let mut q = DVector::zeros(model.nq);
    q[2] = 0.2679;
    let (ax, ay) = (0.002_f64, -0.0015_f64); // small roll/pitch (rad), as a quaternion
    q[3] = (ax / 2.0).sin();
    q[4] = (ay / 2.0).sin();
    q[6] = 1.0;
    for (j, n) in model.joint_names.iter().enumerate() {
        let b = model.bodies.iter().find(|b| &b.joint_name == n).unwrap();
        q[b.idx_q] = leg_pose_target(n, &pose) + 0.002 * (j as f64).cos();
    }
    let v: Vec<f64> = (0..model.nv)
        .map(|i| 0.02 * ((i as f64) * 1.3 + 0.4).sin())
        .collect();
    w.set_state(q.as_slice(), &v, 0.0).unwrap();
    (w, targets)
}

/// `x⁺` of one step from `(q, v)` with targets `u`, as `(q⁺, v⁺)`.
fn step(w: &mut World<f64>, q: &[f64], v: &[f64], u: &[f64]) -> (Vec<f64>, Vec<f64>) {
    w.set_state(q, v, 0.0).unwrap();
    w.step(u).unwrap();
    (w.q().as_slice().to_vec(), w.v().as_slice().to_vec())
}

/// Central differences of `x⁺` in tangent coordinates: columns `[q (nv); v (nv); u (nj)]`.
fn fd_jacobian(w: &mut World<f64>, q: &[f64], v: &[f64], u: &[f64], h: f64) -> DMatrix<f64> {
    let model = w.model().clone();
    let (nv, nj) = (model.nv, u.len());
    let (q0, _) = step(w, q, v, u);
    let mut jac = DMatrix::zeros(2 * nv, 2 * nv + nj);
    let tangent = |sign: f64, k: usize, w: &mut World<f64>| -> DVector<f64> {
        let (mut qp, mut vp, mut up) = (q.to_vec(), v.to_vec(), u.to_vec());
        if k < nv {
            let mut e = vec![0.0; nv];
            e[k] = sign * h;
            integrate(&model, q, &e, 1.0, &mut qp).unwrap();
        } else if k < 2 * nv {
            vp[k - nv] += sign * h;
        } else {
            up[k - 2 * nv] += sign * h;
        }
        let (q1, v1) = step(w, &qp, &vp, &up);
        let mut dq = vec![0.0; nv];
        difference(&model, &q0, &q1, &mut dq).unwrap();
        DVector::from_iterator(2 * nv, dq.into_iter().chain(v1))
    };
    for k in 0..2 * nv + nj {
        let col = (tangent(1.0, k, w) - tangent(-1.0, k, w)) / (2.0 * h);
        jac.set_column(k, &col);
    }
    jac
}

fn check(integrator: Integrator) {
    let (mut w, u) = standing(integrator);
    let (q, v) = (w.q().as_slice().to_vec(), w.v().as_slice().to_vec());
    let nv = w.model().nv;
    let mut sd = StepDerivatives::new(&w);
    let info = w.step_derivatives(&u, &mut sd).unwrap();
    assert_eq!(info.feet_in_contact, 4, "all four feet must be in contact");
    assert_eq!(info.nontactile_contacts, 0);
    let fd = fd_jacobian(&mut w, &q, &v, &u, 1e-6);
    let blocks = [
        (
            "∂q⁺/∂q",
            sd.a.view((0, 0), (nv, nv)),
            fd.view((0, 0), (nv, nv)),
        ),
        (
            "∂q⁺/∂v",
            sd.a.view((0, nv), (nv, nv)),
            fd.view((0, nv), (nv, nv)),
        ),
        (
            "∂v⁺/∂q",
            sd.a.view((nv, 0), (nv, nv)),
            fd.view((nv, 0), (nv, nv)),
        ),
        (
            "∂v⁺/∂v",
            sd.a.view((nv, nv), (nv, nv)),
            fd.view((nv, nv), (nv, nv)),
        ),
        (
            "B",
            sd.b.view((0, 0), (2 * nv, u.len())),
            fd.view((0, 2 * nv), (2 * nv, u.len())),
        ),
    ];
    for (what, got, want) in blocks {
        let e = (got - want).norm() / want.norm();
        eprintln!(
            "{integrator:?} {what}: rel {e:.2e} (‖FD‖ {:.3e})",
            want.norm()
        );
        assert!(
            e <= TOL,
            "{integrator:?} {what}: analytic vs central FD rel {e:.2e} > {TOL:e}"
        );
    }
}

#[test]
fn step_jacobians_match_fd_implicit() {
    check(Integrator::ImplicitDamping);
}

#[test]
fn step_jacobians_match_fd_semi_implicit() {
    check(Integrator::SemiImplicitEuler);
}

/// `∂(Σ foot normal forces)/∂x` (the contact sensors the objective reads) vs central FD.
#[test]
fn foot_force_gradient_matches_fd() {
    let (mut w, u) = standing(Integrator::ImplicitDamping);
    let model = w.model().clone();
    let nv = model.nv;
    let (q, v) = (w.q().as_slice().to_vec(), w.v().as_slice().to_vec());
    let mut sd = StepDerivatives::new(&w);
    w.step_derivatives(&u, &mut sd).unwrap();
    let h = 1e-6;
    let mut force = |k: usize, sign: f64| {
        let (mut qp, mut vp) = (q.clone(), v.clone());
        if k < nv {
            let mut e = vec![0.0; nv];
            e[k] = sign * h;
            integrate(&model, &q, &e, 1.0, &mut qp).unwrap();
        } else {
            vp[k - nv] += sign * h;
        }
        w.set_state(&qp, &vp, 0.0).unwrap();
        w.step(&u).unwrap();
        w.feet().iter().map(|f| f.normal_force).sum::<f64>()
    };
    let fd = DVector::from_iterator(
        2 * nv,
        (0..2 * nv).map(|k| (force(k, 1.0) - force(k, -1.0)) / (2.0 * h)),
    );
    let e = (&sd.foot_force - &fd).norm() / fd.norm();
    eprintln!("foot force gradient: rel {e:.2e} (‖FD‖ {:.3e})", fd.norm());
    assert!(e <= TOL, "foot force gradient vs FD rel {e:.2e}");
    assert_eq!(sd.non_foot_force.norm(), 0.0, "no non-foot contact here");
}

//! ABA ≡ CRBA/RNEA, RNEA∘ABA = id, M SPD, nle = rnea(q, v, 0).unwrap(); spatial-algebra identities.

mod common;

use common::*;
use lunar_dynamics::spatial::{ArticulatedInertia, SpatialInertia, motion_matrix};
use lunar_dynamics::{Data, Force, Motion, PlacementExt, aba, crba, nonlinear_effects, rnea};
use lunar_model::{Inertia, Placement};
use nalgebra::{Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};
use rand::Rng;

const STATES_PER_MODEL: usize = 20; // × 7 models = 140 states (≥ 100 required)

#[test]
fn aba_matches_crba_rnea() {
    let tol = 1e-10;
    let mut count = 0;
    for (name, model) in models() {
        let mut data = Data::new(&model);
        let mut r = rng(42);
        let mut worst: f64 = 0.0;
        for k in 0..STATES_PER_MODEL {
            let (q, v, tau) = random_state(&model, &mut r);
            let fext = if k % 2 == 1 {
                random_fext(&model, &mut r)
            } else {
                Vec::new()
            };
            let qdd = aba(&model, &mut data, &q, &v, &tau, &fext).unwrap().clone();
            let m = crba(&model, &mut data, &q).unwrap().clone();
            // τ − rnea(q, v, 0, fext).unwrap() = τ − nle + Jᵀfext
            let zero = vec![0.0; model.nv];
            let bias = rnea(&model, &mut data, &q, &v, &zero, &fext)
                .unwrap()
                .clone();
            let expect = solve_spd(&m, &(dvec(&tau) - bias));
            let e = rel(qdd.as_slice(), expect.as_slice());
            worst = worst.max(e);
            assert!(
                e <= tol,
                "{name} state {k} (fext: {}): ‖qdd_aba − M⁻¹(τ − rnea(q,v,0,fext).unwrap())‖/‖·‖ = {e:.3e} > {tol:e}",
                !fext.is_empty()
            );
            count += 1;
        }
        eprintln!("{name}: worst relative ABA/CRBA error {worst:.2e}");
    }
    assert!(count >= 100, "only {count} states checked, need ≥ 100");
}

#[test]
fn rnea_inverts_aba_and_mass_matrix_spd() {
    for (name, model) in models() {
        let mut data = Data::new(&model);
        let mut r = rng(7);
        for k in 0..10 {
            let (q, v, tau) = random_state(&model, &mut r);
            let fext = if k % 2 == 0 {
                random_fext(&model, &mut r)
            } else {
                Vec::new()
            };
            let qdd = aba(&model, &mut data, &q, &v, &tau, &fext).unwrap().clone();
            let t = rnea(&model, &mut data, &q, &v, qdd.as_slice(), &fext)
                .unwrap()
                .clone();
            let e = rel(t.as_slice(), &tau);
            assert!(
                e <= 1e-10,
                "{name} state {k}: ‖rnea(aba(τ)).unwrap() − τ‖/‖τ‖ = {e:.3e} > 1e-10"
            );

            let m = crba(&model, &mut data, &q).unwrap().clone();
            let asym = (&m - m.transpose()).norm() / m.norm();
            assert!(
                asym <= 1e-14,
                "{name} state {k}: ‖M − Mᵀ‖/‖M‖ = {asym:.3e} > 1e-14"
            );
            let eig = m.clone().symmetric_eigenvalues();
            assert!(
                eig.min() > 0.0,
                "{name} state {k}: M not positive definite, λ_min = {:e}",
                eig.min()
            );

            let zero = vec![0.0; model.nv];
            let r0 = rnea(&model, &mut data, &q, &v, &zero, &[]).unwrap().clone();
            let nle = nonlinear_effects(&model, &mut data, &q, &v)
                .unwrap()
                .clone();
            let e = rel(nle.as_slice(), r0.as_slice());
            assert!(
                e <= 1e-15,
                "{name} state {k}: nle vs rnea(q,v,0).unwrap() relative {e:.3e} > 1e-15"
            );

            // M a = rnea(q, v, a).unwrap() − rnea(q, v, 0).unwrap()
            let a: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
            let ra = rnea(&model, &mut data, &q, &v, &a, &[]).unwrap().clone();
            let ma = &m * dvec(&a);
            let e = rel(ma.as_slice(), (ra - nle).as_slice());
            assert!(
                e <= 1e-12,
                "{name} state {k}: ‖M a − (rnea(a).unwrap() − nle)‖/‖·‖ = {e:.3e} > 1e-12"
            );
        }
    }
}

fn rand_placement(r: &mut rand_chacha::ChaCha8Rng) -> Placement<f64> {
    let mut v3 = |s: f64| {
        Vector3::new(
            r.random_range(-s..s),
            r.random_range(-s..s),
            r.random_range(-s..s),
        )
    };
    let axis = v3(2.0);
    Placement {
        rotation: UnitQuaternion::from_scaled_axis(axis)
            .to_rotation_matrix()
            .into_inner(),
        translation: v3(1.0),
    }
}

#[test]
fn spatial_algebra_matches_dense_6x6() {
    let mut r = rng(3);
    for _ in 0..50 {
        let x = rand_placement(&mut r);
        let xm = motion_matrix(&x);
        let xinv = xm.try_inverse().unwrap();
        let xf = xinv.transpose(); // ᵃX*_b = (ᵃX_b)⁻ᵀ
        let m = Motion::new(Vector3::new(0.1, -0.4, 0.3), Vector3::new(1.0, 0.2, -0.5));
        let f = Force::new(Vector3::new(-0.3, 0.2, 0.7), Vector3::new(0.4, -1.0, 0.1));
        let tol = 1e-13;
        assert!(
            (x.act_motion(&m).to_vector6() - xm * m.to_vector6()).norm() <= tol,
            "act_motion vs ᵃX_b (tol {tol:e})"
        );
        assert!(
            (x.inv_act_motion(&m).to_vector6() - xinv * m.to_vector6()).norm() <= tol,
            "inv_act_motion (tol {tol:e})"
        );
        assert!(
            (x.act_force(&f).to_vector6() - xf * f.to_vector6()).norm() <= tol,
            "act_force vs ᵃX*_b (tol {tol:e})"
        );
        assert!(
            (x.inv_act_force(&f).to_vector6() - xm.transpose() * f.to_vector6()).norm() <= tol,
            "inv_act_force (tol {tol:e})"
        );
        // cross products: crm(m)·n, crf(m)·f
        let crm = |m: &Motion<f64>| {
            let mut c = Matrix6::zeros();
            let w = lunar_dynamics::spatial::skew(&m.angular);
            let v = lunar_dynamics::spatial::skew(&m.linear);
            c.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
            c.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
            c.fixed_view_mut::<3, 3>(3, 0).copy_from(&v);
            c
        };
        let n = Motion::new(Vector3::new(0.7, 0.1, -0.2), Vector3::new(-0.3, 0.5, 0.9));
        assert!(
            (m.cross(&n).to_vector6() - crm(&m) * n.to_vector6()).norm() <= tol,
            "motion cross (tol {tol:e})"
        );
        assert!(
            (m.cross_force(&f).to_vector6() - (-crm(&m).transpose()) * f.to_vector6()).norm()
                <= tol,
            "force cross (tol {tol:e})"
        );
        // inertia: dense congruence X*ᵀ... I_a = ᵃX*_b I_b ᵇX_a
        let i = SpatialInertia::from_inertia(&Inertia {
            mass: 1.7,
            com: Vector3::new(0.1, -0.2, 0.05),
            inertia_com: Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25),
        });
        let dense = xf * i.to_matrix6() * xinv;
        let e = (i.transformed(&x).to_matrix6() - dense).norm();
        assert!(
            e <= 1e-12,
            "SpatialInertia::transformed vs dense: {e:e} > 1e-12"
        );
        let e = (i.mul_motion(&m).to_vector6() - i.to_matrix6() * m.to_vector6()).norm();
        assert!(e <= 1e-14, "SpatialInertia·v vs dense: {e:e} > 1e-14");
        // articulated inertia (after a rank-1 downdate so it is not rigid-body shaped)
        let mut ai = ArticulatedInertia::from(i);
        let u = Force::new(Vector3::new(0.2, 0.1, -0.3), Vector3::new(0.3, -0.1, 0.2));
        ai.sub_rank1(&u, 0.5);
        let dense = xf * ai.to_matrix6() * xinv;
        let e = (ai.transformed(&x).to_matrix6() - dense).norm();
        assert!(
            e <= 1e-12,
            "ArticulatedInertia::transformed vs dense: {e:e} > 1e-12"
        );
        let e = (ai.mul_motion(&m).to_vector6() - ai.to_matrix6() * m.to_vector6()).norm();
        assert!(e <= 1e-14, "ArticulatedInertia·v vs dense: {e:e} > 1e-14");
        let b = Vector6::new(0.1, 0.2, 0.3, -0.4, 0.5, -0.6);
        let a = i.to_matrix6();
        let e = (a * lunar_dynamics::spatial::solve_spd6(&a, &b) - b).norm();
        assert!(e <= 1e-12, "solve_spd6 residual {e:e} > 1e-12");
    }
}

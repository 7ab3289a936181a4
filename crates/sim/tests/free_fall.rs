//! Free fall without contact.
//!
//! Both integrators are first order; the exact reference for a discrete trajectory is the
//! closed form of symplectic Euler, `v_n = v₀ − n·g·dt`,
//! `z_n = z₀ + n·dt·v₀ − g·dt²·n(n+1)/2`, which differs from the continuous parabola by exactly
//! `g·dt·t/2` (0.82 mm at t = 1 s, dt = 1 ms). Tolerance: [`ULPS`] units in the last place of the
//! height (32 × 2.2e-16 × 10 m = 7.1e-14 m; measured 1.61e-14 m over 2000 steps, both
//! integrators, box and A1: rounding only) against the discrete closed form and against the
//! continuous parabola shifted by `g·dt·t/2` (the same polynomial). The bound was 1e-9 m.

mod common;

use lunar_sim::{Integrator, SimSettings, TerrainSettings, World};

/// Tolerance in units of the last place of the starting height `z0`.
const ULPS: f64 = 32.0;

fn check(model: lunar_model::Model<f64>, integrator: Integrator, targets_from_q: bool) {
    let g = lunar_model::LUNAR_GRAVITY;
    let dt = 1e-3;
    let settings = SimSettings {
        integrator,
        dt,
        terrain: TerrainSettings {
            ground: false,
            ..TerrainSettings::default()
        },
        ..SimSettings::default()
    };
    let mut w = World::new(model, settings).unwrap();
    let mut q = w.q().clone();
    let mut v = w.v().clone();
    let (x0, z0, vx0, vz0) = (0.1, 10.0, 0.3, 2.0);
    q[0] = x0;
    q[2] = z0;
    v[0] = vx0;
    v[2] = vz0;
    let nj = w.actuation().len();
    let mut targets = vec![0.0; nj];
    if targets_from_q {
        for (j, &iq) in w.actuation().idx_q.clone().iter().enumerate() {
            q[iq] = [0.0, 0.9, -1.8][j % 3];
            targets[j] = q[iq];
        }
    }
    w.set_state(q.as_slice(), v.as_slice(), 0.0).unwrap();
    let tol = ULPS * f64::EPSILON * z0;
    let mut worst: f64 = 0.0;
    for n in 1..=2000u32 {
        w.step(&targets).unwrap();
        let nf = f64::from(n);
        let z_discrete = z0 + nf * dt * vz0 - g * dt * dt * nf * (nf + 1.0) / 2.0;
        let x_discrete = x0 + nf * dt * vx0;
        let t = nf * dt;
        let z_parabola = z0 + vz0 * t - 0.5 * g * t * t;
        worst = worst
            .max((w.q()[2] - z_discrete).abs())
            .max((w.q()[0] - x_discrete).abs());
        let shifted = (w.q()[2] - (z_parabola - 0.5 * g * dt * t)).abs();
        assert!(
            shifted <= tol,
            "step {n}: {shifted:e} m from the shifted parabola"
        );
    }
    println!("{integrator:?}: max |z − closed form| = {worst:.3e} m");
    assert!(worst <= tol, "free fall error {worst:e} m > {tol:e} m");
}

#[test]
fn box_free_fall_matches_discrete_parabola() {
    for integrator in [Integrator::SemiImplicitEuler, Integrator::ImplicitDamping] {
        check(common::box_model(2.0, 0.2, 0.1, 0.05), integrator, false);
    }
}

#[test]
fn a1_free_fall_under_pd_matches_discrete_parabola() {
    for integrator in [Integrator::SemiImplicitEuler, Integrator::ImplicitDamping] {
        check(common::a1(), integrator, true);
    }
}

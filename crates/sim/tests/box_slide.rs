//! A box sliding on the ground with initial speed v stops after v²/(2μg) (within 2%) at lunar
//! gravity.

mod common;

use lunar_sim::{Integrator, SimSettings, World};

fn slide(integrator: Integrator, mu: f64, v0: f64) -> (f64, f64) {
    let g = lunar_model::LUNAR_GRAVITY;
    let mut s = SimSettings {
        integrator,
        ..SimSettings::default()
    };
    s.contact.friction = mu;
    let (sx, sy, sz) = (0.3, 0.2, 0.1);
    let mut w = World::new(common::box_model(5.0, sx, sy, sz), s).unwrap();
    let mut q = w.q().clone();
    q[2] = sz / 2.0;
    w.set_state(q.as_slice(), w.v().clone().as_slice(), 0.0)
        .unwrap();
    for _ in 0..500 {
        w.step(&[]).unwrap(); // settle
    }
    let mut v = w.v().clone();
    v[0] = v0;
    let q1 = w.q().clone();
    w.set_state(q1.as_slice(), v.as_slice(), 0.0).unwrap();
    let x0 = w.q()[0];
    let mut t_stop = f64::NAN;
    for _ in 0..5000 {
        w.step(&[]).unwrap();
        if t_stop.is_nan() && w.v()[0].abs() < 1e-3 * v0 {
            t_stop = w.time();
        }
    }
    assert_eq!(w.last_step().contacts, 4, "resting on 4 corners");
    let d = w.q()[0] - x0;
    let expect = v0 * v0 / (2.0 * mu * g);
    println!(
        "{integrator:?} μ {mu} v0 {v0}: slid {d:.4} m, expected {expect:.4} m ({:+.2}%), stopped at {t_stop:.3} s (expected {:.3} s)",
        100.0 * (d / expect - 1.0),
        v0 / (mu * g)
    );
    (d, expect)
}

#[test]
fn box_stops_after_v2_over_2_mu_g() {
    for integrator in [Integrator::ImplicitDamping, Integrator::SemiImplicitEuler] {
        for (mu, v0) in [(0.8, 1.0), (0.5, 0.6)] {
            let (d, expect) = slide(integrator, mu, v0);
            assert!(
                (d / expect - 1.0).abs() <= 0.02,
                "{integrator:?}: {d} vs {expect}"
            );
        }
    }
}

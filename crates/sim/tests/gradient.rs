//! Dual-number derivative of the trunk height at t = 0.8 s w.r.t. the initial vertical velocity,
//! through touchdown (0.53 s), against central finite differences (step 1e-5 m/s).
//! Tolerance: 1e-4 relative.

mod common;

use lunar_sim::{DropOptions, SimSettings, World, drop_world};
use num_dual::Dual64;

fn z_at(model: &lunar_model::Model<f64>, vz0: f64, n: usize) -> f64 {
    let (mut w, targets) = drop_world(
        model,
        &SimSettings::default(),
        &DropOptions {
            vz0,
            ..DropOptions::default()
        },
    )
    .unwrap();
    for _ in 0..n {
        w.step(&targets).unwrap();
    }
    w.q()[2]
}

#[test]
fn dual_derivative_through_touchdown_matches_fd() {
    let model = common::a1();
    let n = 800;
    let (w0, targets) =
        drop_world(&model, &SimSettings::default(), &DropOptions::default()).unwrap();
    // the same settings drop_world used (μ from DropOptions)
    let mut w: World<Dual64> = World::new(model.cast::<Dual64>(), w0.settings().clone()).unwrap();
    let q: Vec<Dual64> = w0.q().iter().map(|&x| Dual64::from_re(x)).collect();
    let mut v: Vec<Dual64> = w0.v().iter().map(|&x| Dual64::from_re(x)).collect();
    v[2] = Dual64::new(0.0, 1.0);
    w.set_state(&q, &v, 0.0).unwrap();
    let targets: Vec<Dual64> = targets.iter().map(|&x| Dual64::from_re(x)).collect();
    let mut touched = false;
    for _ in 0..n {
        let info = w.step(&targets).unwrap();
        touched |= info.feet_in_contact > 0;
    }
    assert!(touched, "the rollout must pass through touchdown");
    let dual = w.q()[2];
    let h = 1e-5;
    let fd = (z_at(&model, h, n) - z_at(&model, -h, n)) / (2.0 * h);
    let rel = (dual.eps - fd).abs() / fd.abs();
    println!(
        "dz(0.8 s)/dvz0: dual {:.9e}, FD {fd:.9e}, rel diff {rel:.2e}; z = {:.5} (f64 {:.5})",
        dual.eps,
        dual.re,
        z_at(&model, 0.0, n)
    );
    assert!((dual.re - z_at(&model, 0.0, n)).abs() < 1e-12);
    assert!(rel <= 1e-4);
}

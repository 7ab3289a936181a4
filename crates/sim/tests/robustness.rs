//! 1e5 steps (10 episodes × 10 s) from random initial states with random PD targets within the
//! joint limits (held 0.1 s each): no NaN, no error, no panic, and the mechanical energy gained
//! never exceeds what the motors can have put in: `(E(t) − E(0)) / W(t) ≤ 1` at every check,
//! with `W(t) = Σ_steps Σ_j effort_j·|q̇_j|·dt` the largest work torque-limited actuators can do
//! (contact, damping, friction and the soft limits are passive). A contact law or integrator
//! that injects energy breaks this bound (measured: 0.46 at seed 7).

mod common;

use lunar_sim::{SimSettings, World};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn random_targets_1e5_steps() {
    let model = common::a1();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut w = World::new(model, SimSettings::default()).unwrap();
    let nj = w.actuation().len();
    let limits: Vec<(f64, f64)> = (0..nj).map(|j| w.actuation().limits(j)).collect();
    let idx_q = w.actuation().idx_q.clone();
    let mut worst_excess = f64::NEG_INFINITY;
    let mut worst_ratio = 0.0f64;
    let effort: Vec<f64> = w.actuation().effort.clone();
    let dt = w.settings().dt;
    let mut targets = vec![0.0; nj];
    for _episode in 0..10 {
        let mut q = w.q().clone();
        let mut v = w.v().clone();
        q[0] = rng.random_range(-1.0..1.0);
        q[1] = rng.random_range(-1.0..1.0);
        q[2] = rng.random_range(0.3..0.8);
        let (r, p) = (
            rng.random_range(-0.3..0.3f64),
            rng.random_range(-0.3..0.3f64),
        );
        // quaternion of roll r, pitch p (ZYX with yaw 0)
        let (cr, sr, cp, sp) = (
            (r / 2.0).cos(),
            (r / 2.0).sin(),
            (p / 2.0).cos(),
            (p / 2.0).sin(),
        );
        q[3] = sr * cp;
        q[4] = cr * sp;
        q[5] = -sr * sp;
        q[6] = cr * cp;
        for k in 0..6 {
            v[k] = rng.random_range(-0.5..0.5);
        }
        for (j, &iq) in idx_q.iter().enumerate() {
            q[iq] = rng.random_range(limits[j].0..limits[j].1);
            v[iq - 1] = rng.random_range(-1.0..1.0);
        }
        w.set_state(q.as_slice(), v.as_slice(), 0.0).unwrap();
        let e0 = w.energy().unwrap();
        let e_ref = e0.kinetic + e0.potential;
        let mut work_max = 0.0;
        for k in 0..10_000 {
            if k % 100 == 0 {
                for j in 0..nj {
                    targets[j] = rng.random_range(limits[j].0..limits[j].1);
                }
            }
            if let Err(e) = w.step(&targets) {
                let vmax = w.v().iter().fold(0.0f64, |a, x| a.max(x.abs()));
                panic!(
                    "{e}: q {:?}\nv max {vmax} v {:?}\ncontacts {:?}",
                    w.q().as_slice(),
                    w.v().as_slice(),
                    w.contacts()
                        .iter()
                        .map(|c| (c.body, c.depth, c.normal_force))
                        .collect::<Vec<_>>()
                );
            }
            for j in 0..nj {
                work_max += effort[j] * w.v()[idx_q[j] - 1].abs() * dt;
            }
            if k % 50 == 0 {
                let e = w.energy().unwrap();
                let gain = e.kinetic + e.potential - e_ref;
                worst_excess = worst_excess.max(gain - work_max);
                worst_ratio = worst_ratio.max(gain / work_max.max(1e-9));
            }
        }
        assert!(w.q().iter().chain(w.v().iter()).all(|x| x.is_finite()));
    }
    println!(
        "random targets: max (E − E_ref − W_max) = {worst_excess:.3} J; max gain/W_max = {worst_ratio:.3} (bound 1)"
    );
    assert!(
        worst_ratio <= 1.0,
        "energy gain is {worst_ratio} times the largest actuator work (excess {worst_excess} J)"
    );
}

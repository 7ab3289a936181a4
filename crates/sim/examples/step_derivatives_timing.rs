//! Times `World::step` and `World::step_derivatives` of the A1 standing on 4 feet (the scene of
//! `step_timing`: dt 1 ms, PD kp 100 / kd 1,2,2, lunar gravity) for both integrators and prints
//! one JSON line (µs per call, best of 40 batches of 200 calls from the same state: on a shared
//! machine short batches that miss a preemption are the algorithm's time). Used by
//! scripts/bench/bench_step_derivatives.py.
//! `cargo run --release -p lunar-sim --example step_derivatives_timing`

use std::time::Instant;

use lunar_model::{BaseKind, Model};
use lunar_sim::{DropOptions, Integrator, SimSettings, StepDerivatives, drop_world};

const CALLS: usize = 200;

/// `LUNAR_BENCH_SMOKE` set (`scripts/bench/run_all.py --smoke`): a hundredth of `n`, so CI checks
/// that the benchmark runs, not its speed.
fn smoke_scaled(n: usize) -> usize {
    if std::env::var_os("LUNAR_BENCH_SMOKE").is_some() {
        (n / 100).max(1)
    } else {
        n
    }
}
const REPEATS: usize = 40;

fn main() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");
    let model = Model::from_urdf_file(path, BaseKind::Floating)
        .expect("A1 URDF")
        .model;
    let mut out = Vec::new();
    for (key, integrator) in [
        ("implicit_damping", Integrator::ImplicitDamping),
        ("semi_implicit_euler", Integrator::SemiImplicitEuler),
    ] {
        let settings = SimSettings {
            integrator,
            ..SimSettings::default()
        };
        let opts = DropOptions {
            height: 0.2686,
            ..DropOptions::default()
        };
        let (mut world, targets) = drop_world(&model, &settings, &opts).expect("world");
        for _ in 0..2000 {
            world.step(&targets).expect("settle");
        }
        assert_eq!(world.last_step().feet_in_contact, 4, "standing on 4 feet");
        let (q0, v0) = (world.q().clone(), world.v().clone());
        let mut sd = StepDerivatives::new(&world);
        let mut time = |derivs: bool| {
            let mut best = f64::INFINITY;
            for _ in 0..REPEATS {
                let t = Instant::now();
                for _ in 0..smoke_scaled(CALLS) {
                    world.set_state(q0.as_slice(), v0.as_slice(), 0.0).unwrap();
                    if derivs {
                        world.step_derivatives(&targets, &mut sd).expect("step");
                    } else {
                        world.step(&targets).expect("step");
                    }
                }
                best = best.min(t.elapsed().as_secs_f64() * 1e6 / smoke_scaled(CALLS) as f64);
            }
            best
        };
        let (s, d) = (time(false), time(true));
        out.push(format!(
            "\"{key}_step_us\":{s:.4},\"{key}_step_derivatives_us\":{d:.4}"
        ));
    }
    println!("{{{}}}", out.join(","));
}

//! Times one `World::step` of the A1 standing on 4 feet (dt 1 ms, PD kp 100 / kd 1,2,2, lunar
//! gravity) for both integrators and prints one JSON line (µs per step, best of 7 runs of
//! 20 000 steps). Used by scripts/bench/bench_sim.py.
//! `cargo run --release -p lunar-sim --example step_timing`

use std::time::Instant;

use lunar_model::{BaseKind, Model};
use lunar_sim::{DropOptions, Integrator, SimSettings, drop_world};

const STEPS: usize = 20_000;

/// `LUNAR_BENCH_SMOKE` set (`scripts/bench/run_all.py --smoke`): a hundredth of `n`, so CI checks
/// that the benchmark runs, not its speed.
fn smoke_scaled(n: usize) -> usize {
    if std::env::var_os("LUNAR_BENCH_SMOKE").is_some() {
        (n / 100).max(1)
    } else {
        n
    }
}
const REPEATS: usize = 7;

fn main() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");
    let model = Model::from_urdf_file(path, BaseKind::Floating)
        .expect("A1 URDF")
        .model;
    let mut out = Vec::new();
    for (key, integrator) in [
        ("implicit_damping_us", Integrator::ImplicitDamping),
        ("semi_implicit_euler_us", Integrator::SemiImplicitEuler),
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
        let mut best = f64::INFINITY;
        for _ in 0..REPEATS {
            world
                .set_state(q0.as_slice(), v0.as_slice(), 2.0)
                .expect("reset");
            let t = Instant::now();
            for _ in 0..smoke_scaled(STEPS) {
                std::hint::black_box(world.step(&targets).expect("step"));
            }
            best = best.min(t.elapsed().as_secs_f64() / smoke_scaled(STEPS) as f64);
        }
        assert_eq!(world.last_step().feet_in_contact, 4, "still standing");
        out.push(format!("\"{key}\":{:.4}", best * 1e6));
    }
    println!("{{{}}}", out.join(","));
}

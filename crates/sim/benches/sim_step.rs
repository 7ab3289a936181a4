//! Criterion: one `World::step` of the A1 standing (4 feet in contact, dt 1 ms, PD active),
//! for both integrators.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use lunar_model::{BaseKind, Model};
use lunar_sim::{DropOptions, Integrator, SimSettings, drop_world};

fn a1() -> Model<f64> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");
    Model::from_urdf_file(path, BaseKind::Floating)
        .expect("A1 URDF")
        .model
}

fn bench(c: &mut Criterion) {
    let model = a1();
    for (name, integrator) in [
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
        c.bench_function(&format!("a1_stand_step_{name}"), |b| {
            let mut k = 0u32;
            b.iter(|| {
                k += 1;
                if k.is_multiple_of(10_000) {
                    world
                        .set_state(q0.as_slice(), v0.as_slice(), 2.0)
                        .expect("reset");
                }
                black_box(world.step(black_box(&targets)).expect("step"))
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Criterion benches: ABA, RNEA, CRBA, FK on the A1 free flyer (f64) at a fixed random state.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use lunar_dynamics::{Data, aba, crba, forward_kinematics, random_configuration, rnea};
use lunar_model::{BaseKind, Model};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const A1: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");

fn benches(c: &mut Criterion) {
    let model = Model::from_urdf_file(A1, BaseKind::Floating)
        .expect("load A1")
        .model;
    let mut data = Data::new(&model);
    let mut r = ChaCha8Rng::seed_from_u64(1);
    let mut q = vec![0.0; model.nq];
    random_configuration(&model, &mut r, &mut q).expect("q fits the A1");
    let v: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
    let tau: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
    let a: Vec<f64> = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
    c.bench_function("aba_a1", |b| {
        b.iter(|| {
            black_box(
                aba(
                    &model,
                    &mut data,
                    black_box(&q),
                    black_box(&v),
                    black_box(&tau),
                    &[],
                )
                .expect("sizes fit the A1")[0],
            )
        })
    });
    c.bench_function("rnea_a1", |b| {
        b.iter(|| {
            black_box(
                rnea(
                    &model,
                    &mut data,
                    black_box(&q),
                    black_box(&v),
                    black_box(&a),
                    &[],
                )
                .expect("sizes fit the A1")[0],
            )
        })
    });
    c.bench_function("crba_a1", |b| {
        b.iter(|| black_box(crba(&model, &mut data, black_box(&q)).expect("q fits the A1")[(0, 0)]))
    });
    c.bench_function("fk_a1", |b| {
        b.iter(|| {
            forward_kinematics(&model, &mut data, black_box(&q), black_box(&v))
                .expect("sizes fit the A1");
            black_box(data.world_from_body[12].translation.x)
        })
    });
}

criterion_group!(dynamics, benches);
criterion_main!(dynamics);

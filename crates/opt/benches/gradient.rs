//! Cost of one exact gradient of `J` (18 parameters: times, x, z) against one primal rollout,
//! over a 1 s horizon of the default main points, and of the robust objective's gradient over
//! a 4-scenario set, dual and adjoint (one robust SCP iteration is one such gradient plus one
//! primal trial).
//! `cargo bench -p lunar-opt --bench gradient`; the ratio is printed by
//! `cargo run --release -p lunar-opt --example gradient_cost`.

use criterion::{Criterion, criterion_group, criterion_main};
use lunar_model::{BaseKind, Model};
use lunar_mptg::{LegGeometry, MainPoints};
use lunar_opt::{Objective, ObjectiveSettings, ParamSet};
use lunar_sim::SimSettings;

fn objective(params: ParamSet) -> Objective {
    objective_with(params, 0)
}

/// `scenarios` = 0: the nominal objective; else the robust one over that many scenarios.
fn objective_with(params: ParamSet, scenarios: usize) -> Objective {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let model = Model::from_urdf_file(format!("{root}/assets/a1/a1.urdf"), BaseKind::Floating)
        .expect("bundled A1")
        .model;
    let mut s = ObjectiveSettings {
        params,
        ..Default::default()
    };
    s.rollout.duration = Some(1.0);
    if scenarios > 0 {
        s.robust.enabled = true;
        s.robust.scenarios = scenarios;
    }
    Objective::new(
        model,
        SimSettings::default(),
        s,
        MainPoints::default_a1(),
        LegGeometry::a1(),
    )
    .expect("default objective")
}

fn bench(c: &mut Criterion) {
    let obj = objective(ParamSet::TimesAndPositions);
    let th = obj.theta0();
    let mut g = c.benchmark_group("objective_1s");
    g.sample_size(10);
    g.bench_function("primal_rollout", |b| {
        b.iter(|| obj.value(&th).expect("rollout"))
    });
    g.bench_function("gradient_18_default_chunks_of_9", |b| {
        b.iter(|| obj.gradient(&th).expect("gradient"))
    });
    g.bench_function("gradient_18_chunk_18", |b| {
        b.iter(|| obj.gradient_chunked::<18>(&th).expect("gradient"))
    });
    g.bench_function("gradient_18_chunk_6", |b| {
        b.iter(|| obj.gradient_chunked::<6>(&th).expect("gradient"))
    });
    g.finish();
    let robust = objective_with(ParamSet::TimesAndPositions, 4);
    let mut g = c.benchmark_group("robust_objective_1s_4_scenarios");
    g.sample_size(10);
    g.bench_function("primal_rollouts", |b| {
        b.iter(|| robust.value(&th).expect("rollouts"))
    });
    g.bench_function("gradient_18", |b| {
        b.iter(|| robust.gradient(&th).expect("gradient"))
    });
    g.bench_function("adjoint_18", |b| {
        b.iter(|| robust.gradient_adjoint(&th).expect("adjoint"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

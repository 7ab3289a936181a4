//! `World::step` allocates nothing: the A1 standing on four feet (contacts active) and falling
//! (no contacts), both integrators, counted by an instrumented global allocator.

mod common;

use std::alloc::System;

use lunar_sim::{DropOptions, Integrator, SimSettings, drop_world};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// No harness (see Cargo.toml): the process has this one thread, so every allocation counted
/// is the code's own.
fn main() {
    step_allocates_nothing();
    println!("test step_allocates_nothing ... ok");
}

fn step_allocates_nothing() {
    // control: the counter does see an allocation
    let region = Region::new(GLOBAL);
    let v = std::hint::black_box(vec![1u8; 100]);
    assert!(region.change().allocations >= 1);
    drop(v);

    let model = common::a1();
    for integrator in [Integrator::ImplicitDamping, Integrator::SemiImplicitEuler] {
        let settings = SimSettings {
            integrator,
            ..SimSettings::default()
        };
        for height in [0.2686, 0.6] {
            let opts = DropOptions {
                height,
                ..DropOptions::default()
            };
            let (mut w, targets) = drop_world(&model, &settings, &opts).unwrap();
            w.step(&targets).unwrap();
            let region = Region::new(GLOBAL);
            let mut contacts = 0;
            for _ in 0..500 {
                contacts = contacts.max(w.step(&targets).unwrap().contacts);
            }
            let change = region.change();
            assert_eq!(
                change.allocations + change.reallocations,
                0,
                "{integrator:?} from {height} m ({contacts} contacts): {change:?}"
            );
            assert_eq!(
                contacts > 0,
                height < 0.3,
                "standing has contacts, falling has none"
            );
        }
    }
}

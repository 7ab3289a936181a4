//! A step of the jump task, of Pendulum and of a [`VecEnv`] of either (autoresets included)
//! allocates nothing once warmed up, counted by an instrumented global allocator.

use lunar_env::{
    AutoresetMode, Env, JumpEnv, JumpSettings, Pendulum, RandomisationSettings, VecEnv,
};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// No harness (see Cargo.toml): the process's only threads are this one and the rayon pool
/// it builds, so every allocation counted is the code's own.
fn main() {
    batch_steps_allocate_nothing();
    println!("test batch_steps_allocate_nothing ... ok");
}

/// A task's name, its batch of environments, the steps of one measured window.
type Case = (&'static str, Vec<Box<dyn Env>>, usize);

fn plane(time_limit: f64) -> Box<dyn Env> {
    Box::new(
        JumpEnv::new(JumpSettings {
            time_limit,
            ..JumpSettings::default()
        })
        .unwrap(),
    )
}

/// The plane with every randomisation on; 1-s episodes reach the lift-off (its pitch kick).
fn randomised_plane() -> Box<dyn Env> {
    Box::new(
        JumpEnv::new(JumpSettings {
            time_limit: 1.0,
            randomisation: RandomisationSettings {
                contact_stiffness_scale: [0.5, 2.0],
                contact_damping_scale: [0.5, 2.0],
                friction_scale: [0.8, 1.2],
                pitch_kick: 0.2,
                obs_delay: [0, 3],
            },
            ..JumpSettings::default()
        })
        .unwrap(),
    )
}

fn batch_steps_allocate_nothing() {
    // control: the counter does see an allocation
    let region = Region::new(GLOBAL);
    let v = std::hint::black_box(vec![1u8; 100]);
    assert!(region.change().allocations >= 1);
    drop(v);

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let cases: [Case; 4] = [
        // 0.6-s episodes (30 steps): the measured 90 steps hold three autoresets per env
        ("plane", (0..4).map(|_| plane(0.6)).collect(), 90),
        ("plane next-step", (0..4).map(|_| plane(0.6)).collect(), 93),
        (
            "plane randomised",
            (0..4).map(|_| randomised_plane()).collect(),
            150,
        ),
        (
            "pendulum",
            (0..4)
                .map(|_| Box::new(Pendulum::default()) as Box<dyn Env>)
                .collect(),
            450,
        ),
    ];
    for (name, envs, steps) in cases {
        let mut batch = VecEnv::new(envs, 1).unwrap();
        if name.ends_with("next-step") {
            batch = batch.with_autoreset_mode(AutoresetMode::NextStep);
        }
        let actions = vec![0.3f32; batch.num_envs() * batch.act_dim()];
        pool.install(|| {
            batch.reset().unwrap();
            // warm-up: a full episode of each env (first resets size the trackers' buffers)
            for _ in 0..steps {
                batch.step(&actions).unwrap();
            }
            let region = Region::new(GLOBAL);
            for _ in 0..steps {
                batch.step(&actions).unwrap();
            }
            let stats = region.change();
            assert!(batch.episodes(0) >= 2, "{name}: no autoreset measured");
            assert_eq!(
                (stats.allocations, stats.reallocations),
                (0, 0),
                "{name}: {stats:?}"
            );
        });
    }
}

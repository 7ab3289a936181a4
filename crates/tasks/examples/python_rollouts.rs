//! Writes `tests/fixtures/python/rollouts.json`: rollouts of the environments `lunar_tasks`
//! builds for the CLI, each from a reset seed and a fixed action sequence, with the Gymnasium
//! options that should build the same environment from Python (the Python test compares
//! observations and rewards bit for bit).
//!
//! `cargo run --release -p lunar-tasks --example python_rollouts [-- OUT]`

use anyhow::Result;
use lunar_rl::TrainConfig;
use serde_json::{Value, json};

/// One rollout: the Gymnasium id and options, the config TOML they stand for, seed, steps.
struct Case {
    id: &'static str,
    task: &'static str,
    options: Value,
    config: &'static str,
    seed: u64,
    steps: usize,
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            id: "LunarLeap/Plane-v0",
            task: "plane",
            options: json!({
                "main_points": "assets/mptg/splay.toml",
                "time_limit": 1.0,
                "reset_noise": {"joint_noise": 0.01, "attitude_noise": 0.01,
                                "angular_velocity_noise": 0.05, "phase_window": 0.1},
            }),
            config: "main_points = \"assets/mptg/splay.toml\"\n[env]\ntime_limit = 1.0\n\
                     [env.reset]\njoint_noise = 0.01\nattitude_noise = 0.01\n\
                     angular_velocity_noise = 0.05\nphase_window = 0.1\n",
            seed: 7,
            steps: 60,
        },
        Case {
            id: "LunarLeap/Platform-v0",
            task: "platform",
            options: json!({"gravity": 2.0, "action_bound": 0.1}),
            config: "[env]\naction_bound = 0.1\n[env.sim]\ngravity = 2.0\n",
            seed: 3,
            steps: 40,
        },
        Case {
            id: "LunarLeap/Pendulum-v0",
            task: "pendulum",
            options: json!({}),
            config: "",
            seed: 5,
            steps: 210,
        },
    ]
}

/// The fixed action of step `k`, component `j`.
fn action(k: usize, j: usize) -> f32 {
    (0.8 * (0.37 * k as f64 + 1.3 * j as f64).sin()) as f32
}

/// Reset from `seed`, step the fixed actions (a new episode from seed + 1, + 2, ... whenever
/// one ends), record everything.
fn rollout(case: &Case) -> Result<Value> {
    let mut cfg = TrainConfig::from_toml_str(case.config)?;
    cfg.task = case.task.to_string();
    cfg.validate()?;
    let mut env = lunar_tasks::factory(&cfg, None)?.make(0)?;
    let mut obs = vec![0.0f32; env.obs_dim()];
    let mut seed = case.seed;
    env.reset(seed, &mut obs)?;
    let (mut observations, mut rewards, mut flags, mut actions) = (vec![], vec![], vec![], vec![]);
    observations.push(obs.clone());
    for k in 0..case.steps {
        let a: Vec<f32> = (0..env.act_dim()).map(|j| action(k, j)).collect();
        let tr = env.step(&a, &mut obs)?;
        actions.push(a);
        rewards.push(tr.reward);
        flags.push([tr.terminated, tr.truncated]);
        observations.push(obs.clone());
        if tr.terminated || tr.truncated {
            seed += 1;
            env.reset(seed, &mut obs)?;
            observations.push(obs.clone());
        }
    }
    Ok(json!({
        "id": case.id, "task": case.task, "options": case.options, "config": case.config,
        "seed": case.seed, "actions": actions, "observations": observations,
        "rewards": rewards, "flags": flags,
    }))
}

fn main() -> Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "tests/fixtures/python/rollouts.json".into());
    let cases = cases().iter().map(rollout).collect::<Result<Vec<_>>>()?;
    let doc = json!({
        "generator": "cargo run --release -p lunar-tasks --example python_rollouts",
        "conventions": "after a terminated or truncated step the next observation listed is \
                        the reset of seed + 1 (then + 2, ...); observations are float32",
        "cases": cases,
    });
    std::fs::write(&out, serde_json::to_string(&doc)? + "\n")?;
    println!("wrote {out}");
    Ok(())
}

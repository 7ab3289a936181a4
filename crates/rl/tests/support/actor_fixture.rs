//! The `tests/fixtures/actor_check` run: a tiny two-task policy (the jump tasks' sizes,
//! hidden [32, 32], PyTorch-style init from a fixed seed), observations, and our actor's
//! deterministic actions tanh(μ) on them. Shared by the example that writes the fixture
//! (`cargo run --release -p lunar-rl --example export_actor_fixture`) and the test that
//! recomputes it; `scripts/export/load_actor.py` checks PyTorch against it.

use lunar_env::{ACT_DIM, OBS_DIM};
use lunar_rl::common::Acting;
use lunar_rl::nn::Mlp;
use lunar_rl::rng::mix_seed;
use lunar_rl::{Rng, TrainConfig};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Observations and actions file inside the fixture directory.
pub const ACTIONS_FILE: &str = "actions.json";
/// Task names, in task order.
pub const TASKS: [&str; 2] = ["plane", "platform"];
/// Hidden widths of the fixture's actors.
pub const HIDDEN: [usize; 2] = [32, 32];
/// Seed of the actors' initialisation and of the observations.
pub const SEED: u64 = 10;
/// Observations per task.
pub const OBS_PER_TASK: usize = 16;

/// One task's observations and our actions on them.
#[derive(Debug, Serialize, Deserialize)]
pub struct TaskCheck {
    /// Task name.
    pub task: String,
    /// `OBS_PER_TASK × obs_dim`.
    pub observations: Vec<Vec<f32>>,
    /// tanh(μ(obs)), `OBS_PER_TASK × act_dim`.
    pub actions: Vec<Vec<f32>>,
}

/// The fixture's `actions.json`.
#[derive(Debug, Serialize, Deserialize)]
pub struct ActionsFile {
    /// What the file is and how it was made.
    pub about: String,
    /// Observation size.
    pub obs_dim: usize,
    /// Action size.
    pub act_dim: usize,
    /// One entry per task.
    pub tasks: Vec<TaskCheck>,
}

/// The fixture directory (`tests/fixtures/actor_check` at the workspace root).
pub fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/actor_check")
}

/// The fixture run's configuration.
pub fn config() -> TrainConfig {
    TrainConfig {
        task: "both".into(),
        seed: SEED,
        hidden: HIDDEN.to_vec(),
        ..TrainConfig::default()
    }
}

/// The actors, one per task, from `SEED`.
pub fn actors() -> Vec<Mlp> {
    let sizes = [&[OBS_DIM][..], &HIDDEN, &[2 * ACT_DIM]].concat();
    let mut rng = Rng::new(SEED);
    TASKS.iter().map(|_| Mlp::new(&sizes, &mut rng)).collect()
}

/// Task `task`'s observations: standard normal, from `SEED`.
pub fn observations(task: usize) -> Vec<Vec<f32>> {
    let mut rng = Rng::new(mix_seed(SEED, 1 + task as u64));
    (0..OBS_PER_TASK)
        .map(|_| {
            let mut o = vec![0.0f32; OBS_DIM];
            rng.fill_normal(&mut o);
            o
        })
        .collect()
}

/// Our deterministic actions tanh(μ) of `actor` on `observations` (the acting path of
/// training and `eval`).
pub fn mean_actions(actor: &Mlp, observations: &[Vec<f32>], cfg: &TrainConfig) -> Vec<Vec<f32>> {
    let act_dim = actor.output_dim() / 2;
    let (lo, hi) = (cfg.log_std_min as f32, cfg.log_std_max as f32);
    let mut acting = Acting::new(actor, act_dim, lo, hi);
    observations
        .iter()
        .map(|o| {
            let mut a = vec![0.0f32; act_dim];
            acting.act(actor, o, &mut Rng::new(0), true, &mut a);
            a
        })
        .collect()
}

/// The `actions.json` of `actors`.
pub fn actions_file(actors: &[Mlp], cfg: &TrainConfig) -> ActionsFile {
    let tasks = actors
        .iter()
        .enumerate()
        .map(|(k, actor)| {
            let observations = observations(k);
            TaskCheck {
                task: TASKS[k].to_string(),
                actions: mean_actions(actor, &observations, cfg),
                observations,
            }
        })
        .collect();
    ActionsFile {
        about: "Observations and lunar-rl's deterministic actions tanh(mu) of policy.safetensors \
                (random init, seed 10); written by `cargo run --release -p lunar-rl --example \
                export_actor_fixture`, checked by crates/rl/tests/policy_fixture.rs and \
                scripts/export/load_actor.py"
            .to_string(),
        obs_dim: OBS_DIM,
        act_dim: ACT_DIM,
        tasks,
    }
}

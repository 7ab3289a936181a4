//! Writes `tests/fixtures/actor_check/` (or the directory given as the first argument): a
//! tiny two-task run with `policy.safetensors`, `config.toml` and `actions.json` (observations
//! and our deterministic actions), the reference for `scripts/export/load_actor.py`.
//!
//! `cargo run --release -p lunar-rl --example export_actor_fixture`

#[path = "../tests/support/actor_fixture.rs"]
mod actor_fixture;

use lunar_rl::checkpoint::write_atomic;
use lunar_rl::nn::Mlp;
use lunar_rl::{POLICY_FILE, PolicyMeta, write_policy};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(actor_fixture::dir);
    std::fs::create_dir_all(&dir)?;
    let cfg = actor_fixture::config();
    let actors = actor_fixture::actors();
    let refs: Vec<&Mlp> = actors.iter().collect();
    let meta = PolicyMeta {
        config: &cfg,
        task_names: actor_fixture::TASKS.iter().map(|s| s.to_string()).collect(),
        trained_steps: 0,
        task_steps: None,
    };
    write_policy(&dir.join(POLICY_FILE), &refs, &meta)?;
    write_atomic(&dir.join("config.toml"), cfg.to_toml().as_bytes())?;
    let check = actor_fixture::actions_file(&actors, &cfg);
    let json = serde_json::to_string_pretty(&check)? + "\n";
    write_atomic(&dir.join(actor_fixture::ACTIONS_FILE), json.as_bytes())?;
    println!(
        "wrote {} ({} tasks, {} observations each)",
        dir.display(),
        check.tasks.len(),
        actor_fixture::OBS_PER_TASK
    );
    Ok(())
}

//! Writes `actions.json` for a PPO policy file: `N` seeded random observations per task and
//! lunar-rl's deterministic actions on them, the reference `scripts/export/load_ppo_policy.py`
//! checks PyTorch (or numpy) against.
//!
//! `cargo run --release -p lunar-rl --example export_ppo_actions -- POLICY.safetensors OUT.json [N]`

use lunar_rl::TaskPolicy;
use lunar_rl::rng::Rng;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (Some(policy), Some(out)) = (args.next(), args.next()) else {
        return Err("usage: export_ppo_actions POLICY.safetensors OUT.json [N]".into());
    };
    let n: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(64);
    let mut p = lunar_rl::load_policy_from(&PathBuf::from(&policy))?;
    if !p.actors.iter().all(|a| matches!(a, TaskPolicy::Ppo(_))) {
        return Err(format!("{policy} is not a PPO policy file").into());
    }
    let (o, a) = (p.obs_dim(), p.act_dim());
    let mut rng = Rng::new(7);
    let mut tasks = Vec::new();
    for k in 0..p.num_tasks() {
        let (mut observations, mut actions) = (Vec::new(), Vec::new());
        let (mut obs, mut act) = (vec![0.0f32; o], vec![0.0f32; a]);
        for _ in 0..n {
            rng.fill_normal(&mut obs);
            p.act(k, &obs, &mut act);
            observations.push(obs.clone());
            actions.push(act.clone());
        }
        tasks.push(
            serde_json::json!({ "task": k, "observations": observations, "actions": actions }),
        );
    }
    std::fs::write(
        &out,
        serde_json::to_string(&serde_json::json!({ "tasks": tasks }))?,
    )?;
    println!("{out}: {n} observations × {} task(s)", p.num_tasks());
    Ok(())
}

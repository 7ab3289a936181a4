//! Writes a JSON trace of one plane episode of a committed policy in our `JumpEnv`, the
//! reference `scripts/reference/transfer.py --check-trace` checks its observation, actor, bound
//! and PD code against.
//!
//! `cargo run --release -p lunar-rl --example trace_jump -- RUN_DIR POLICY_FILE OUT.json [STEPS] [SEED]`
//!
//! RUN_DIR holds the run's `config.toml` (its `[env]` table) and `main_points.toml`; the
//! policy's first task is the plane's. Per control step the trace holds the observation the
//! policy saw (`obs`), its action, the residual the env added (`residual`), the robot state
//! after the step (`state`, [`RobotState`]), the prior clock's `tau` and the stage after the
//! step (`stage`, [`lunar_env::Stage::index`]), the PD targets of the last physics step
//! (`targets`) and, for the PD check, our actuation's torques for the world's (q, v) after the
//! step and those targets (`pd_tau`).

mod common;

use lunar_env::{Env, JumpEnv, OBS_DIM};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        return Err("usage: trace_jump RUN_DIR POLICY_FILE OUT.json [STEPS] [SEED]".into());
    }
    let run = PathBuf::from(&args[0]);
    let steps: usize = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(300);
    let seed: u64 = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let mut policy = lunar_rl::load_policy_from(&PathBuf::from(&args[1]))?;
    let settings = common::plane_run_settings(&run)?;
    settings.validate()?;
    let mut env = JumpEnv::new(settings)?;
    let mut obs = vec![0.0f32; OBS_DIM];
    let mut action = vec![0.0f32; env.act_dim()];
    env.reset(seed, &mut obs)?;
    let nv = env.world().model().nv;
    let (mut tau, mut k, mut d) = (vec![0.0; nv], vec![0.0; nv], vec![0.0; nv]);
    let mut rows = Vec::with_capacity(steps);
    for _ in 0..steps {
        let seen = obs.clone();
        policy.act(0, &seen, &mut action);
        let tr = env.step(&action, &mut obs)?;
        let w = env.world();
        w.actuation().compute(
            w.q().as_slice(),
            w.v().as_slice(),
            env.targets(),
            &mut tau,
            &mut k,
            &mut d,
        );
        let pd: Vec<f64> = w.actuation().idx_v.iter().map(|&i| tau[i]).collect();
        rows.push(serde_json::json!({
            "obs": seen,
            "action": action,
            "residual": env.residual(),
            "state": env.state(),
            "tau": env.clock().tau(),
            "stage": env.stage().index(),
            "targets": env.targets(),
            "pd_tau": pd,
        }));
        if tr.terminated || tr.truncated {
            break;
        }
    }
    let s = env.settings();
    let out = serde_json::json!({
        "generator": "cargo run --release -p lunar-rl --example trace_jump",
        "run": run.display().to_string(),
        "policy": args[1],
        "seed": seed,
        "action_bound": s.action_bound,
        "action_bound_scale": s.action_bound_scale,
        "stance_bound_scale": s.stance_bound_scale,
        "stage_bound_scale": s.stage_bound_scale,
        "contact_force": s.stages.contact_force,
        "period": s.main_points.period,
        "effort": env.world().actuation().effort,
        "steps": rows,
    });
    std::fs::write(&args[2], serde_json::to_string(&out)?)?;
    println!("{}: {} control steps", args[2], rows.len());
    Ok(())
}

//! Writes a JSON trace of our stage machine and residual bounds over one plane episode of a
//! committed policy, every physics step: the reference `scripts/reference/transfer.py
//! --check-stages` feeds the harness's port of the machine the same samples and checks its
//! stage and `stage_bound_scale` bound against ours at every step.
//!
//! `cargo run --release -p lunar-rl --example trace_stages -- RUN_DIR POLICY_FILE OUT.json [SEED] [MARGIN_S]`
//!
//! RUN_DIR holds the run's `config.toml` (its `[env]` table) and `main_points.toml`. The env
//! runs with `control_dt = dt`, so that every physics step is a control step and the machine's
//! input (t, trunk v_z, foot forces, the clock's wrap) and output (the stage, the bounds of the
//! next step) are seen at every step; the policy acts every `control_dt` of the run (its
//! action held in between). The trace ends `MARGIN_S` (default 0.2 s) after the first jump's
//! recovery has returned to takeoff, or at a fall. Per step: `t`, `vz`, `forces`, `wrapped`
//! (0/1), `stage` (a digit string), `bound` (an index into the distinct `bounds` vectors).

mod common;

use lunar_env::{Env, JumpEnv, OBS_DIM, Stage};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        return Err("usage: trace_stages RUN_DIR POLICY_FILE OUT.json [SEED] [MARGIN_S]".into());
    }
    let run = PathBuf::from(&args[0]);
    let seed: u64 = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let margin: f64 = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(0.2);
    let mut policy = lunar_rl::load_policy_from(&PathBuf::from(&args[1]))?;
    let mut settings = common::plane_run_settings(&run)?;
    let every = (settings.control_dt / settings.sim.dt).round() as usize;
    settings.control_dt = settings.sim.dt;
    settings.validate()?;
    let mut env = JumpEnv::new(settings)?;
    let mut obs = vec![0.0f32; OBS_DIM];
    let mut action = vec![0.0f32; env.act_dim()];
    env.reset(seed, &mut obs)?;
    let bounds_now = |env: &JumpEnv| -> Vec<f64> { (0..12).map(|j| env.joint_bound(j)).collect() };
    let mut distinct: Vec<Vec<f64>> = vec![bounds_now(&env)];
    let (mut t, mut vz, mut forces) = (Vec::new(), Vec::new(), Vec::new());
    let (mut wrapped, mut stage, mut bound) = (String::new(), String::new(), vec![0usize]);
    let mut back_at: Option<f64> = None;
    for k in 0.. {
        if k % every == 0 {
            policy.act(0, &obs, &mut action);
        }
        let cycles = env.clock().cycles();
        let tr = env.step(&action, &mut obs)?;
        let s = env.state();
        t.push(s.t);
        vz.push(s.lin_vel[2]);
        forces.push(s.foot_forces);
        wrapped.push(if env.clock().cycles() != cycles {
            '1'
        } else {
            '0'
        });
        stage.push(char::from(b'0' + env.stage().index() as u8));
        let b = bounds_now(&env);
        let i = distinct.iter().position(|d| *d == b).unwrap_or_else(|| {
            distinct.push(b);
            distinct.len() - 1
        });
        bound.push(i);
        if back_at.is_none() && !env.tracker().jumps().is_empty() && env.stage() == Stage::Takeoff {
            back_at = Some(s.t);
        }
        let done = back_at.is_some_and(|b| s.t >= b + margin);
        if done || tr.terminated || tr.truncated {
            break;
        }
    }
    let s = env.settings();
    let out = serde_json::json!({
        "generator": "cargo run --release -p lunar-rl --example trace_stages",
        "run": run.display().to_string(),
        "policy": args[1],
        "seed": seed,
        "dt": s.sim.dt,
        "settle_time": s.settle_time,
        "action_every": every,
        "stages": s.stages,
        "action_bound": s.action_bound,
        "action_bound_scale": s.action_bound_scale,
        "stance_bound_scale": s.stance_bound_scale,
        "stage_bound_scale": s.stage_bound_scale,
        "jumps": env.tracker().jumps().len(),
        "fell": env.fell(),
        "bounds": distinct,
        "t": t,
        "vz": vz,
        "forces": forces,
        "wrapped": wrapped,
        "stage": stage,
        "bound": bound,
    });
    std::fs::write(&args[2], serde_json::to_string(&out)?)?;
    println!(
        "{}: {} physics steps, {} jump(s), stages {}",
        args[2],
        stage.len(),
        env.tracker().jumps().len(),
        stage.as_bytes().windows(2).filter(|w| w[0] != w[1]).count()
    );
    Ok(())
}

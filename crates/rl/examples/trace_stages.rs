//! Writes a JSON trace of our stage machine, residual bounds and control steps over one plane
//! episode of a committed policy (or MPTG alone), every physics step: the reference
//! `scripts/reference/transfer.py --check-stages` feeds the harness's port of the machine the
//! same samples and checks its stage, its `stage_bound_scale` × `stance_bound_scale` bound and
//! its control-step boundaries against ours at every step.
//!
//! `cargo run --release -p lunar-rl --example trace_stages -- RUN_DIR POLICY_FILE|mptg OUT.json [SEED] [MARGIN_S]`
//!
//! RUN_DIR holds the run's `config.toml` (its `[env]` table) and `main_points.toml`. The env
//! runs with `control_dt = dt` (and no `stage_control_dt`), so that the machine's input (t,
//! trunk v_z, foot forces, the clock's wrap) and output (the stage, the bounds of the next
//! step) are seen at every physics step. The policy acts as in the run: a control step starts
//! where the last one ended and lasts `JumpEnv::substeps_in` of the stage it starts in (an env
//! built with the run's own settings: `stage_control_dt`, else `control_dt`), its action held
//! in between (the stepping env re-reads the bound at every physics step, so a step that
//! touches down mid-way differs from the run's; the check is of the machine and the bounds,
//! not of the trajectory). The trace ends `MARGIN_S` (default 0.2 s) after the first jump's
//! recovery has returned to takeoff, or at a fall. Per step: `t`, `vz`, `forces`, `wrapped`
//! (0/1), `stage` (a digit string), `bound` (an index into the distinct `bounds` vectors),
//! `control` (1 where a control step starts before that physics step).

mod common;

use lunar_env::{Env, JumpEnv, OBS_DIM, Stage};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        return Err(
            "usage: trace_stages RUN_DIR POLICY_FILE|mptg OUT.json [SEED] [MARGIN_S]".into(),
        );
    }
    let run = PathBuf::from(&args[0]);
    let seed: u64 = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let margin: f64 = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(0.2);
    let mut policy = match args[1].as_str() {
        "mptg" => None,
        p => Some(lunar_rl::load_policy_from(&PathBuf::from(p))?),
    };
    let run_settings = common::plane_run_settings(&run)?;
    run_settings.validate()?;
    // physics steps of a control step, per starting stage, as the run's own env counts them
    let periods = {
        let probe = JumpEnv::new(run_settings.clone())?;
        Stage::ALL.map(|s| probe.substeps_in(s))
    };
    let mut settings = run_settings.clone();
    settings.control_dt = settings.sim.dt;
    settings.stage_control_dt = None;
    settings.validate()?;
    let mut env = JumpEnv::new(settings)?;
    let mut obs = vec![0.0f32; OBS_DIM];
    let mut action = vec![0.0f32; env.act_dim()];
    env.reset(seed, &mut obs)?;
    let bounds_now = |env: &JumpEnv| -> Vec<f64> { (0..12).map(|j| env.joint_bound(j)).collect() };
    let mut distinct: Vec<Vec<f64>> = vec![bounds_now(&env)];
    let (mut t, mut vz, mut forces) = (Vec::new(), Vec::new(), Vec::new());
    let (mut wrapped, mut stage, mut bound) = (String::new(), String::new(), vec![0usize]);
    let (mut control, mut left) = (String::new(), 0usize);
    let mut back_at: Option<f64> = None;
    loop {
        let starts = left == 0;
        if starts {
            left = periods[env.stage().index()];
            if let Some(p) = policy.as_mut() {
                p.act(0, &obs, &mut action);
            }
        }
        left -= 1;
        control.push(if starts { '1' } else { '0' });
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
        "action_every": periods[0],
        "substeps": periods,
        "stage_control_dt": run_settings.stage_control_dt,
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
        "control": control,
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

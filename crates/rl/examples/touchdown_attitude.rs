//! Our engine's trunk roll and pitch at every touchdown of a run's policy (or MPTG alone), the
//! figure the transfer harness records in the other engines (`scripts/reference/transfer.py`).
//!
//! `cargo run --release -p lunar-rl --example touchdown_attitude -- RUN_DIR POLICY_FILE|mptg OUT.json [EPISODES] [SEED] [JUMPS]`
//!
//! The episodes are `lunar-leap eval --episodes EPISODES --seed SEED --jumps JUMPS` with the
//! run's `[env]` and `pitch_kick = 0` (the harness applies no randomisation), read at every
//! physics step: the env runs with `control_dt = dt` (no `stage_control_dt`), the policy acts
//! where the run's would (a control step lasts `JumpEnv::substeps_in` of the stage it starts
//! in, from an env with the run's own settings: `stage_control_dt`, else `control_dt`), and the
//! residual of each control step is fixed at its start as ours does (`stage_bound_scale` and
//! `stance_bound_scale` set to 1 in the stepping env, the run's multiplier applied to the held
//! action). With multipliers in {0, 1} the trajectory is the run's own bit for bit: the JSON's
//! `apex` per jump equals `eval`'s `jump_heights`; with another multiplier (0.3) the held
//! action m·a is rounded to f32, a residual within 1e-7 of the run's relative to its bound, so
//! the episode is the run's up to that rounding (`exact` in the JSON says which). Each flight also gives the trunk pitch 1 s and 2 s after the feet
//! left the ground, and the trunk-frame pitch rate, trunk height and world v_z at 1 s
//! (`flights`). Default 10 episodes,
//! seed 1000, 20 jumps.

mod common;

use lunar_env::{Env, JumpEnv, OBS_DIM, Stage, time_for_jumps};
use std::path::PathBuf;

/// A flight's pitch is read this long after its feet left the ground (s), as the harness's
/// `Tracker.PROBES`.
const PROBES: [f64; 2] = [1.0, 2.0];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        return Err(
            "usage: touchdown_attitude RUN_DIR POLICY_FILE|mptg OUT.json [EPISODES] [SEED] [JUMPS]"
                .into(),
        );
    }
    let run = PathBuf::from(&args[0]);
    let episodes: u64 = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(10);
    let seed: u64 = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let jumps: usize = args.get(5).map(|s| s.parse()).transpose()?.unwrap_or(20);
    let mut policy = match args[1].as_str() {
        "mptg" => None,
        p => Some(lunar_rl::load_policy_from(&PathBuf::from(p))?),
    };
    let mut run_settings = common::plane_run_settings(&run)?;
    run_settings.randomisation.pitch_kick = 0.0;
    run_settings.time_limit = run_settings
        .time_limit
        .max(time_for_jumps(jumps, run_settings.main_points.period));
    run_settings.validate()?;
    let exact = run_settings
        .stage_bound_scale
        .into_iter()
        .chain(run_settings.stance_bound_scale.per_stage())
        .all(|m| m == 0.0 || m == 1.0);
    // physics steps of a control step, per starting stage, as the run's own env counts them
    let periods = {
        let probe = JumpEnv::new(run_settings.clone())?;
        Stage::ALL.map(|s| probe.substeps_in(s))
    };
    let mut settings = run_settings.clone();
    settings.control_dt = settings.sim.dt;
    settings.stage_control_dt = None;
    settings.stage_bound_scale = [1.0; 4];
    settings.stance_bound_scale = 1.0.into();
    let mut env = JumpEnv::new(settings)?;
    let mut obs = vec![0.0f32; OBS_DIM];
    let mut action = vec![0.0f32; env.act_dim()];
    let mut held = vec![0.0f32; env.act_dim()];
    let mut out = Vec::new();
    for e in 0..episodes {
        env.reset(seed + e, &mut obs)?;
        let (mut rows, mut flights) = (Vec::new(), Vec::new());
        let (mut air_since, mut probed, mut left) = (None::<f64>, 0, 0usize);
        loop {
            if left == 0 {
                left = periods[env.stage().index()];
                if let Some(p) = policy.as_mut() {
                    p.act(0, &obs, &mut action);
                }
                let touching = env.state().foot_contact.iter().any(|&c| c);
                let stance = if touching {
                    run_settings.stance_bound_scale.in_stage(env.stage())
                } else {
                    1.0
                };
                let phase = stance * run_settings.stage_bound_scale[env.stage().index()];
                for (h, a) in held.iter_mut().zip(&action) {
                    *h = if phase == 0.0 {
                        0.0
                    } else {
                        (phase * a.clamp(-1.0, 1.0) as f64) as f32
                    };
                }
            }
            left -= 1;
            let tr = env.step(&held, &mut obs)?;
            let st = env.state();
            if st.foot_contact.iter().any(|&c| c) {
                (air_since, probed) = (None, 0);
            } else {
                let since = *air_since.get_or_insert(st.t);
                let due = PROBES.get(probed).is_some_and(|&p| st.t - since >= p);
                if env.tracker().in_flight() && due {
                    if probed == 0 {
                        flights.push(serde_json::json!({
                            "liftoff_t": since,
                            "pitch_1s": st.rpy[1],
                            "pitch_rate_1s": st.ang_vel[1],
                            "z_1s": st.pos[2],
                            "vz_1s": st.lin_vel[2],
                            "pitch_2s": null,
                        }));
                    } else if let Some(f) = flights.last_mut() {
                        f["pitch_2s"] = serde_json::json!(st.rpy[1]);
                    }
                    probed += 1;
                }
            }
            let done = env.tracker().jumps();
            if done.len() > rows.len() {
                let j = &done[done.len() - 1];
                let rpy = env.state().rpy;
                rows.push(serde_json::json!({
                    "liftoff_t": j.liftoff_t,
                    "touchdown_t": j.touchdown_t,
                    "apex_height": j.apex_height,
                    "distance": j.distance,
                    "touchdown_roll": rpy[0],
                    "touchdown_pitch": rpy[1],
                }));
            }
            if done.len() >= jumps || tr.terminated || tr.truncated {
                break;
            }
        }
        println!(
            "episode {}: {} jumps, fell {}",
            seed + e,
            rows.len(),
            env.fell()
        );
        out.push(serde_json::json!({
            "seed": seed + e,
            "fell": env.fell(),
            "jumps": rows,
            "flights": flights,
        }));
    }
    let doc = serde_json::json!({
        "generator": "cargo run --release -p lunar-rl --example touchdown_attitude",
        "run": run.display().to_string(),
        "policy": args[1],
        "jumps": jumps,
        "exact": exact,
        "substeps": periods,
        "episodes": out,
    });
    std::fs::write(&args[2], serde_json::to_string(&doc)?)?;
    Ok(())
}

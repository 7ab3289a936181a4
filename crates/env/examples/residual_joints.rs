//! Which joints' residuals fell the prior? MPTG alone on the plane under a uniform per-step
//! residual of ± `noise` rad applied to one joint group only (hips = ab/adduction, thighs,
//! knees) or to all, `trials` trials × `jumps` jumps (seeds 0…):
//!
//! ```sh
//! cargo run --release -p lunar-env --example residual_joints -- [noise] [trials] [jumps] [splay]
//! ```
//!
//! `splay` (rad, default 0): a constant hip ab/adduction offset added to every step's residual,
//! outward (right legs −, left legs +), so the feet stand wider than the prior's; it goes
//! through the task's action path like the noise (their sum must stay within the bound).

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, Stage, time_for_jumps};
use lunar_mptg::hip_target;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let noise: f64 = args.get(1).map_or(Ok(0.01), |s| s.parse())?;
    let trials: u64 = args.get(2).map_or(Ok(20), |s| s.parse())?;
    let jumps: usize = args.get(3).map_or(Ok(20), |s| s.parse())?;
    let splay: f64 = args.get(4).map_or(Ok(0.0), |s| s.parse())?;
    let mut s = JumpSettings::default();
    s.time_limit = s
        .time_limit
        .max(time_for_jumps(jumps, s.main_points.period));
    let bound = s.action_bound;
    let hip_bound = bound * s.action_bound_scale[0] * s.stance_bound_scale.in_stage(Stage::Takeoff);
    if splay.abs() + noise > hip_bound.min(bound) {
        return Err(format!(
            "splay {splay} + noise {noise} rad exceeds the task's hip bound {hip_bound} rad"
        )
        .into());
    }
    let mut env = JumpEnv::new(s)?;
    // joint order per leg: hip (ab/adduction), thigh, knee
    for (name, group) in [
        ("all", None),
        ("hips", Some(0)),
        ("thighs", Some(1)),
        ("knees", Some(2)),
    ] {
        let mut survived = 0;
        for seed in 0..trials {
            let mut obs = [0.0f32; OBS_DIM];
            env.reset(seed, &mut obs)?;
            let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
            let mut action = [0.0f32; ACT_DIM];
            loop {
                for (j, a) in action.iter_mut().enumerate() {
                    let on = group.is_none_or(|g| j % 3 == g);
                    let u = if on {
                        rng.random_range(-noise..=noise)
                    } else {
                        0.0
                    };
                    // the prior's own sign convention (`MainPoints::hip_splay`)
                    let outward = if j % 3 == 0 {
                        hip_target(j / 3, splay)
                    } else {
                        0.0
                    };
                    *a = ((u + outward) / bound) as f32;
                }
                let tr = env.step(&action, &mut obs)?;
                if tr.terminated || tr.truncated || env.tracker().jumps().len() >= jumps {
                    break;
                }
            }
            let m = env.metrics();
            if !m.fell && m.jumps.len() >= jumps {
                survived += 1;
            }
        }
        println!(
            "±{noise} rad on {name} (splay {splay} rad): {survived}/{trials} trials survive {jumps} jumps"
        );
    }
    Ok(())
}

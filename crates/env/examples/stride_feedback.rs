//! Can a feedback from one jump to the next sustain a push no open loop sustains? MPTG on the
//! plane plus one offset δ_k on the front thighs, held through the k-th takeoff stage only
//! (`stage_bound_scale = [1, 0, 0, 0]`); at each touchdown the trunk pitch p_k is measured and
//! the next offset is
//!
//! ```text
//! δ_{k+1} = δ_k − gain · (p_k − target) / sensitivity
//! ```
//!
//! (`sensitivity`: the touchdown pitch's change per radian of offset, measured by
//! `push_authority`: ≈ 18 on `results/learned-push/priors/blend-0.8.toml`). Gain 0 holds δ_0
//! in every takeoff, the open loop of `push_authority`'s `PUSH_JUMPS`. Per episode: the jumps
//! made, whether it fell, the mean apex; with `STRIDE_TRACE=1` each jump's offset, touchdown
//! pitch and apex.
//!
//! ```sh
//! cargo run --release -p lunar-env --example stride_feedback -- MAIN_POINTS.toml SETTINGS.toml \
//!     episodes first_seed jumps delta0 gain [target] [sensitivity]
//! ```

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, StanceScale};
use lunar_mptg::MainPoints;

/// The front thighs (FR, FL) in FR, FL, RR, RL × (hip, thigh, knee) order.
const FRONT_THIGHS: [usize; 2] = [1, 4];

/// The feedback law's constants.
#[derive(Clone, Copy, Debug)]
struct Law {
    /// Offset of the first takeoff (rad).
    delta0: f64,
    /// Fraction of the measured pitch error corrected per jump.
    gain: f64,
    /// Touchdown pitch aimed at (rad).
    target: f64,
    /// Touchdown pitch per radian of offset.
    sensitivity: f64,
}

/// One jump of an episode: the offset its takeoff held, its touchdown pitch, its apex.
#[derive(Clone, Copy, Debug)]
struct JumpRow {
    delta: f64,
    pitch: f64,
    apex: f64,
}

/// Runs one episode of up to `jumps` jumps under `law`: its jumps and whether it fell.
fn episode(
    env: &mut JumpEnv,
    seed: u64,
    jumps: usize,
    law: Law,
) -> Result<(Vec<JumpRow>, bool), Box<dyn std::error::Error>> {
    let bound = env.settings().action_bound;
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs)?;
    let (mut delta, mut rows) = (law.delta0, Vec::new());
    loop {
        let mut action = [0.0f32; ACT_DIM];
        for j in FRONT_THIGHS {
            action[j] = (delta / bound) as f32;
        }
        let tr = env.step(&action, &mut obs)?;
        // a touchdown: the tracker has closed one more jump
        if let Some(j) = env.tracker().jumps().get(rows.len()) {
            let pitch = env.state().rpy[1];
            rows.push(JumpRow {
                delta,
                pitch,
                apex: j.apex_height,
            });
            delta -= law.gain * (pitch - law.target) / law.sensitivity;
        }
        if tr.terminated {
            return Ok((rows, true));
        }
        if env.tracker().jumps().len() >= jumps || tr.truncated {
            return Ok((rows, false));
        }
    }
}

/// The argument at `k` parsed, or `default` if absent.
fn arg<T: std::str::FromStr>(args: &[String], k: usize, default: T) -> Result<T, String> {
    args.get(k).map_or(Ok(default), |s| {
        s.parse()
            .map_err(|_| format!("argument {}: cannot parse `{s}`", k + 1))
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 7 {
        return Err(
            "usage: stride_feedback MAIN_POINTS.toml SETTINGS.toml episodes first_seed \
                    jumps delta0 gain [target] [sensitivity]"
                .into(),
        );
    }
    let mut s = JumpSettings::from_toml_file(&args[1])?;
    s.main_points = MainPoints::from_toml_file(&args[0])?;
    let episodes: u64 = arg(&args, 2, 10)?;
    let seed0: u64 = arg(&args, 3, 3000)?;
    let jumps: usize = arg(&args, 4, 20)?;
    let law = Law {
        delta0: arg(&args, 5, 0.0)?,
        gain: arg(&args, 6, 0.0)?,
        target: arg(&args, 7, 0.0)?,
        sensitivity: arg(&args, 8, 18.0)?,
    };
    if !(law.sensitivity.is_finite() && law.sensitivity != 0.0) {
        return Err(format!(
            "sensitivity must be finite and non-zero, got {}",
            law.sensitivity
        )
        .into());
    }
    // the offset is applied through the residual: bound it well above any offset reached
    s.action_bound = 0.5;
    s.stage_bound_scale = [1.0, 0.0, 0.0, 0.0];
    s.stance_bound_scale = StanceScale::PerStage([1.0, 0.0, 0.0, 0.0]);
    s.time_limit = (jumps as f64 + 1.0) * (s.main_points.period + 6.0);
    let mut env = JumpEnv::new(s)?;
    let trace = std::env::var("STRIDE_TRACE").is_ok_and(|v| v == "1");
    println!("{law:?}, {episodes} episodes from seed {seed0}, {jumps} jumps");
    let (mut sustained, mut all) = (0, Vec::new());
    for e in 0..episodes {
        let (rows, fell) = episode(&mut env, seed0 + e, jumps, law)?;
        let full = rows.len();
        let apex: Vec<f64> = rows.iter().map(|r| r.apex).collect();
        let mean = apex.iter().sum::<f64>() / apex.len().max(1) as f64;
        if !fell && full >= jumps {
            sustained += 1;
        }
        all.extend(apex);
        println!(
            "seed {}: {full} jumps, {}, mean apex {mean:.3} m",
            seed0 + e,
            if fell { "fell" } else { "no fall" }
        );
        if trace {
            for (k, r) in rows.iter().enumerate() {
                println!(
                    "  jump {:2}: offset {:+.4} rad, touchdown pitch {:+.3} rad, apex {:.3} m",
                    k + 1,
                    r.delta,
                    r.pitch,
                    r.apex
                );
            }
        }
    }
    let mean = all.iter().sum::<f64>() / all.len().max(1) as f64;
    let sd = (all.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / all.len().max(1) as f64).sqrt();
    println!(
        "{sustained}/{episodes} episodes with {jumps} jumps and no fall; apex over {} jumps {mean:.3} ± {sd:.3} m",
        all.len()
    );
    Ok(())
}

//! Where does the prior tolerate a residual? MPTG alone on the plane under a uniform per-step
//! residual of ± `flight` rad during control steps that start with every foot in the air and
//! ± `stance` rad during the others, through the task's own phase-dependent bound
//! (`action_bound = flight`, `stance_bound_scale = stance / flight`, actions uniform in
//! [−1, 1]); `trials` trials × `jumps` jumps (seeds 0…):
//!
//! ```sh
//! cargo run --release -p lunar-env --example residual_phases -- [trials] [jumps] [flight,stance ...]
//! ```
//!
//! Default pairs: 0.01,0.01 (the uniform case), 0.05,0 0.1,0 (flight only), 0,0.01 (stance
//! only), 0.05,0.003 0.05,0.005 0.1,0.003 (both, the stance smaller).

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, time_for_jumps};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const DEFAULT_PAIRS: [(f64, f64); 7] = [
    (0.01, 0.01),
    (0.05, 0.0),
    (0.1, 0.0),
    (0.0, 0.01),
    (0.05, 0.003),
    (0.05, 0.005),
    (0.1, 0.003),
];

fn parse_pair(s: &str) -> Result<(f64, f64), Box<dyn std::error::Error>> {
    let (f, st) = s
        .split_once(',')
        .ok_or_else(|| format!("`{s}`: expected FLIGHT,STANCE (rad)"))?;
    Ok((f.parse()?, st.parse()?))
}

/// Trials of `jumps` jumps without a fall, out of `trials`.
fn survived(
    flight: f64,
    stance: f64,
    trials: u64,
    jumps: usize,
) -> Result<u64, Box<dyn std::error::Error>> {
    let mut s = JumpSettings::default();
    s.time_limit = s
        .time_limit
        .max(time_for_jumps(jumps, s.main_points.period));
    let top = flight.max(stance);
    // a zero bound is valid: the residual is then exactly zero in that phase
    s.action_bound = top;
    s.stance_bound_scale = (if top > 0.0 { stance / top } else { 1.0 }).into();
    let flight_scale = if top > 0.0 { flight / top } else { 1.0 };
    let mut env = JumpEnv::new(s)?;
    let mut ok = 0;
    for seed in 0..trials {
        let mut obs = [0.0f32; OBS_DIM];
        env.reset(seed, &mut obs)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
        let mut action = [0.0f32; ACT_DIM];
        loop {
            let air = !env.state().foot_contact.iter().any(|&c| c);
            // stance steps are scaled by the env; flight steps here (flight < stance case)
            let k = if air { flight_scale } else { 1.0 };
            for a in action.iter_mut() {
                *a = (k * rng.random_range(-1.0..=1.0)) as f32;
            }
            let tr = env.step(&action, &mut obs)?;
            if tr.terminated || tr.truncated || env.tracker().jumps().len() >= jumps {
                break;
            }
        }
        let m = env.metrics();
        if !m.fell && m.jumps.len() >= jumps {
            ok += 1;
        }
    }
    Ok(ok)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let trials: u64 = args.get(1).map_or(Ok(20), |s| s.parse())?;
    let jumps: usize = args.get(2).map_or(Ok(20), |s| s.parse())?;
    let pairs = if args.len() > 3 {
        args[3..]
            .iter()
            .map(|s| parse_pair(s))
            .collect::<Result<Vec<_>, _>>()?
    } else {
        DEFAULT_PAIRS.to_vec()
    };
    println!("| flight ±rad | stance ±rad | trials surviving {jumps} jumps |");
    println!("|---|---|---|");
    for (flight, stance) in pairs {
        let n = survived(flight, stance, trials, jumps)?;
        println!("| {flight} | {stance} | {n}/{trials} |");
    }
    Ok(())
}

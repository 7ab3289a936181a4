//! How much can a residual in the push turn the jump? MPTG alone on the plane plus a constant
//! residual δ on one joint group (front or rear thighs or knees) during the takeoff stage only
//! (`stage_bound_scale = [1, 0, 0, 0]`), one jump per episode: the trunk's pitch rate at the
//! confirmed lift-off (trunk frame, rad/s), its pitch at the apex and at touchdown (rad), the
//! apex (trunk origin above the ground, m), and how many episodes land it (no fall for 1.5 s
//! after the touchdown, the open-loop frontier's single-push rule); means over the
//! `episodes` reset draws of `assets/env/reset_noise.toml` (seeds 1000…):
//!
//! ```sh
//! cargo run --release -p lunar-env --example push_authority -- MAIN_POINTS.toml [episodes] [δ ...]
//! ```
//!
//! Default δ: −0.1 −0.05 0 0.05 0.1 rad. With `PUSH_JUMPS=N` the same residual is also held in
//! every takeoff of an N-jump episode, and the table counts the episodes without a fall. It measures the lever a policy acting in the push has
//! on the spin the flight inherits (issue 22: "where the residual can act").

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, Stage};
use lunar_mptg::MainPoints;

/// Joint groups (indices in FR, FL, RR, RL × (hip, thigh, knee) order).
const GROUPS: [(&str, [usize; 2]); 4] = [
    ("front thighs", [1, 4]),
    ("rear thighs", [7, 10]),
    ("front knees", [2, 5]),
    ("rear knees", [8, 11]),
];

/// Pitch rate at lift-off (rad/s), pitch at the apex and at touchdown (rad), first apex (m),
/// landed (1 or 0).
type Jump = [f64; 5];

/// Seconds after the first touchdown without a fall that count as landed.
const LANDED_AFTER: f64 = 1.5;

/// One jump's [`Jump`]; `None` if it fell before its first touchdown.
fn one_jump(
    env: &mut JumpEnv,
    seed: u64,
    action: &[f32; ACT_DIM],
) -> Result<Option<Jump>, Box<dyn std::error::Error>> {
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs)?;
    let (mut rate, mut pitch, mut touchdown) = (None, None, None::<(f64, f64, f64)>);
    loop {
        let before = env.stage();
        let tr = env.step(action, &mut obs)?;
        let now = env.stage();
        if before == Stage::Takeoff && now == Stage::Flight {
            rate = Some(env.state().ang_vel[1]);
        }
        if before == Stage::Flight && now != Stage::Flight {
            pitch = Some(env.state().rpy[1]);
        }
        if touchdown.is_none()
            && let Some(j) = env.tracker().jumps().first()
        {
            touchdown = Some((env.state().t, env.state().rpy[1], j.apex_height));
        }
        let done = tr.terminated || tr.truncated;
        if let Some((t, td_pitch, apex)) = touchdown
            && (done || env.state().t - t >= LANDED_AFTER)
        {
            let landed = if tr.terminated { 0.0 } else { 1.0 };
            return Ok(rate.zip(pitch).map(|(r, p)| [r, p, td_pitch, apex, landed]));
        }
        if done {
            return Ok(None);
        }
    }
}

/// Does the episode make `jumps` jumps without a fall, the same residual in every takeoff?
fn sustains(
    env: &mut JumpEnv,
    seed: u64,
    action: &[f32; ACT_DIM],
    jumps: usize,
) -> Result<bool, Box<dyn std::error::Error>> {
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs)?;
    loop {
        let tr = env.step(action, &mut obs)?;
        if tr.terminated {
            return Ok(false);
        }
        if env.tracker().jumps().len() >= jumps || tr.truncated {
            return Ok(env.tracker().jumps().len() >= jumps);
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let points = args
        .first()
        .ok_or("usage: push_authority MAIN_POINTS.toml [episodes] [δ ...]")?;
    let episodes: u64 = args.get(1).map_or(Ok(5), |s| s.parse())?;
    let deltas: Vec<f64> = if args.len() > 2 {
        args[2..]
            .iter()
            .map(|s| s.parse())
            .collect::<Result<_, _>>()?
    } else {
        vec![-0.1, -0.05, 0.0, 0.05, 0.1]
    };
    let top = deltas.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    let mut s = JumpSettings::from_toml_file("assets/env/reset_noise.toml")?;
    s.main_points = MainPoints::from_toml_file(points)?;
    s.action_bound = if top > 0.0 { top } else { 1.0 };
    s.stage_bound_scale = [1.0, 0.0, 0.0, 0.0];
    // PUSH_JUMPS=20: also count the episodes that make that many jumps without a fall
    let jumps: usize = std::env::var("PUSH_JUMPS").map_or(Ok(0), |v| v.parse())?;
    s.time_limit = (jumps.max(1) as f64 + 1.0) * (s.main_points.period + 6.0);
    let mut env = JumpEnv::new(s.clone())?;
    println!("prior {points}, {episodes} episodes (seeds 1000…), residual in takeoff only\n");
    println!(
        "| group | δ (rad) | pitch rate at lift-off (rad/s) | pitch at apex (rad) | pitch at touchdown (rad) | first apex (m) | landed | fell before touchdown | {jumps} jumps |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (name, joints) in GROUPS {
        for &d in &deltas {
            let mut action = [0.0f32; ACT_DIM];
            for j in joints {
                action[j] = (d / s.action_bound) as f32;
            }
            let (mut sum, mut n, mut fell, mut sustained) = ([0.0; 5], 0, 0, 0);
            for e in 0..episodes {
                match one_jump(&mut env, 1000 + e, &action)? {
                    Some(jump) => {
                        for (acc, v) in sum.iter_mut().zip(jump) {
                            *acc += v;
                        }
                        n += 1;
                    }
                    None => fell += 1,
                }
                if jumps > 0 && sustains(&mut env, 1000 + e, &action, jumps)? {
                    sustained += 1;
                }
            }
            let m = |k: usize| {
                if n > 0 {
                    format!("{:+.3}", sum[k] / n as f64)
                } else {
                    "—".into()
                }
            };
            println!(
                "| {name} | {d:+.3} | {} | {} | {} | {} | {}/{episodes} | {fell}/{episodes} | {sustained}/{episodes} |",
                m(0),
                m(1),
                m(2),
                m(3),
                sum[4] as u64
            );
        }
    }
    Ok(())
}

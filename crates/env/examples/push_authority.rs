//! How much can a residual in the push turn the jump? MPTG alone on the plane plus a constant
//! residual δ on one joint group (front or rear thighs or knees) during the takeoff stage only
//! (`stage_bound_scale = [1, 0, 0, 0]`), one jump per episode: the trunk's pitch rate at the
//! confirmed lift-off (trunk frame, rad/s; + is nose-down), its pitch at the apex, and the apex
//! (trunk origin above the ground, m), mean over the `episodes` reset draws of
//! `assets/env/reset_noise.toml` (seeds 1000…):
//!
//! ```sh
//! cargo run --release -p lunar-env --example push_authority -- MAIN_POINTS.toml [episodes] [δ ...]
//! ```
//!
//! Default δ: −0.1 −0.05 0 0.05 0.1 rad. It measures the lever a policy acting in the push has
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

/// Pitch rate at lift-off (rad/s), pitch at the apex (rad), first apex (m).
type Jump = (f64, f64, f64);

/// One jump's [`Jump`]; `None` if it fell before its first touchdown.
fn one_jump(
    env: &mut JumpEnv,
    seed: u64,
    action: &[f32; ACT_DIM],
) -> Result<Option<Jump>, Box<dyn std::error::Error>> {
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs)?;
    let (mut rate, mut pitch) = (None, None);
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
        if let Some(j) = env.tracker().jumps().first() {
            return Ok(rate.zip(pitch).map(|(r, p)| (r, p, j.apex_height)));
        }
        if tr.terminated || tr.truncated {
            return Ok(None);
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
    s.time_limit = 2.0 * s.main_points.period + 10.0;
    let mut env = JumpEnv::new(s.clone())?;
    println!("prior {points}, {episodes} episodes (seeds 1000…), residual in takeoff only\n");
    println!(
        "| group | δ (rad) | pitch rate at lift-off (rad/s) | pitch at apex (rad) | first apex (m) | no first jump |"
    );
    println!("|---|---|---|---|---|---|");
    for (name, joints) in GROUPS {
        for &d in &deltas {
            let mut action = [0.0f32; ACT_DIM];
            for j in joints {
                action[j] = (d / s.action_bound) as f32;
            }
            let (mut sum, mut n, mut fell) = ([0.0; 3], 0, 0);
            for e in 0..episodes {
                match one_jump(&mut env, 1000 + e, &action)? {
                    Some((r, p, h)) => {
                        for (acc, v) in sum.iter_mut().zip([r, p, h]) {
                            *acc += v;
                        }
                        n += 1;
                    }
                    None => fell += 1,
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
                "| {name} | {d:+.3} | {} | {} | {} | {fell}/{episodes} |",
                m(0),
                m(1),
                m(2)
            );
        }
    }
    Ok(())
}

//! How deep the feet sink, and how close the other collision shapes come to the ground: MPTG
//! alone on the plane (`assets/env/reset_noise.toml`, seeds 1000…), per episode of `jumps`
//! jumps: the deepest foot-sphere penetration (mm) and the smallest gap between a non-foot
//! collision probe and the ground (mm; the calf box's lower corners lie 1.1 cm from the foot
//! sphere's centre, so they touch once a foot sinks about 9 mm). The transfer harness's
//! `scripts/reference/fall_contacts.py` measures the same in PyBullet and MuJoCo.
//!
//! ```sh
//! cargo run --release -p lunar-env --example foot_sinking -- [MAIN_POINTS.toml] [episodes] [jumps]
//! ```

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, time_for_jumps};
use lunar_mptg::MainPoints;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let points = args
        .first()
        .map_or("assets/mptg/splay.toml", |s| s.as_str());
    let episodes: u64 = args.get(1).map_or(Ok(3), |s| s.parse())?;
    let jumps: usize = args.get(2).map_or(Ok(20), |s| s.parse())?;
    let mut s = JumpSettings::from_toml_file("assets/env/reset_noise.toml")?;
    s.main_points = MainPoints::from_toml_file(points)?;
    s.time_limit = time_for_jumps(jumps, s.main_points.period);
    let mut env = JumpEnv::new(s)?;
    println!("prior {points}, MPTG alone, {jumps} jumps\n");
    println!("| seed | jumps | fell | deepest foot sinking (mm) | smallest non-foot gap (mm) |");
    println!("|---|---|---|---|---|");
    for e in 0..episodes {
        let mut obs = [0.0f32; OBS_DIM];
        env.reset(1000 + e, &mut obs)?;
        let mut deepest = 0.0f64;
        loop {
            let tr = env.step(&[0.0; ACT_DIM], &mut obs)?;
            for f in env.world().feet() {
                deepest = deepest.max(f.penetration);
            }
            if tr.terminated || tr.truncated || env.tracker().jumps().len() >= jumps {
                break;
            }
        }
        println!(
            "| {} | {} | {} | {:.1} | {:.1} |",
            1000 + e,
            env.tracker().jumps().len(),
            env.fell(),
            1e3 * deepest,
            1e3 * env.min_clearance()
        );
    }
    Ok(())
}

//! The open-loop frontier (issue 22, item 1): how high MPTG alone (zero residual, the plane
//! task's touchdown clock) jumps, found by a (1+1) random search over the main points.
//!
//! ```sh
//! cargo run --release -p lunar-env --example open_loop_frontier -- sustained ITERS SEED START.toml OUT.toml
//! cargo run --release -p lunar-env --example open_loop_frontier -- single ITERS SEED START.toml OUT.toml
//! cargo run --release -p lunar-env --example open_loop_frontier -- validate POINTS.toml [json-out]
//! cargo run --release -p lunar-env --example open_loop_frontier -- bound
//! ```
//!
//! Every episode starts with the recipes' reset noise ([`recipe_reset`], the `[env.reset]` of
//! `assets/train/3m-drl.toml`). Two protocols:
//! - **sustained**: [`JUMPS`] jumps with no fall; the search maximises the mean apex over the
//!   jumps of its [`SEARCH_SEEDS`] episodes, and rejects a candidate as soon as one of them
//!   falls or runs out of time (a hard constraint: the start must pass it);
//! - **single**: the first jump, landed with no fall for [`HOLD_AFTER_LANDING`] s after its
//!   touchdown; the search maximises the mean first apex under the same rejection.
//!
//! The search seeds are 0… ([`SEARCH_SEEDS`] of them), the test seeds of `validate` are
//! [`TEST_SEED`]… (10 episodes): disjoint, so no test episode drives a choice. `validate`
//! prints both protocols on the test seeds, and `bound` the work bound on the apex (each
//! knee extended once over its whole range at its effort limit). Mutations are those of
//! `tune_mptg` (times, x, z of points 2–6, the period, `hip_splay`), scaled by the environment
//! variable `FRONTIER_STEP` (default 1); `FRONTIER_JUMPS` sets the jumps of a sustained search
//! episode (default 20; fewer for a cheaper first round); `FRONTIER_TEST_SEED` moves the first
//! seed of `validate` (default [`TEST_SEED`]; e.g. 3000, validation seeds that select a set
//! before its test on 1000…).

use lunar_env::{Env, JumpEnv, JumpRecord, JumpSettings, ResetSettings, Stats};
use lunar_model::{BaseKind, JointType, Model};
use lunar_mptg::{LegGeometry, MainPoints};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Jumps of a sustained episode.
const JUMPS: usize = 20;
/// Time (s) a single push must stay up after its first touchdown.
const HOLD_AFTER_LANDING: f64 = 1.5;
/// Reset seeds the search uses (0, 1, …).
const SEARCH_SEEDS: u64 = 4;
/// First test seed of `validate` (10 episodes, never searched).
const TEST_SEED: u64 = 1000;
/// Test episodes.
const TEST_EPISODES: u64 = 10;
/// Flight time (s) allowed per jump on top of the period in the episode time limit (a 7 m
/// apex under lunar gravity flies about 5.9 s).
const FLIGHT_ALLOWANCE: f64 = 7.0;
/// Smallest time (s) from the last main point to the end of the period (the reset's phase
/// window lies in it).
const MIN_KNOT_GAP: f64 = 0.15;
/// Largest `hip_splay` step (rad) at FRONTIER_STEP = 1.
const SPLAY_STEP: f64 = 0.02;

/// The recipes' reset noise (`assets/train/3m-drl.toml`, `[env.reset]`).
fn recipe_reset() -> ResetSettings {
    ResetSettings {
        joint_noise: 0.01,
        attitude_noise: 0.01,
        angular_velocity_noise: 0.05,
        phase_window: 0.1,
        ..ResetSettings::default()
    }
}

/// The plane task on `points` with the recipes' reset noise and room for `jumps` jumps.
fn settings_for(points: &MainPoints, jumps: usize) -> JumpSettings {
    let mut s = JumpSettings {
        reset: recipe_reset(),
        ..JumpSettings::default()
    };
    s.main_points = points.clone();
    s.time_limit = (jumps as f64 + 1.0) * (points.period + FLIGHT_ALLOWANCE);
    s
}

/// How an episode ends (besides a fall or the time limit).
#[derive(Clone, Copy)]
enum Stop {
    /// After this many jumps.
    Jumps(usize),
    /// [`HOLD_AFTER_LANDING`] s after the first touchdown.
    FirstLanding,
}

/// One episode of MPTG alone.
struct Outcome {
    jumps: Vec<JumpRecord>,
    fell: bool,
}

impl Outcome {
    /// The sustained protocol passed: `jumps` jumps, no fall.
    fn sustained(&self, jumps: usize) -> bool {
        !self.fell && self.jumps.len() >= jumps
    }
    /// The single protocol passed: a first jump and no fall in the hold after it.
    fn landed(&self) -> bool {
        !self.fell && !self.jumps.is_empty()
    }
    fn first_apex(&self) -> f64 {
        self.jumps.first().map_or(0.0, |j| j.apex_height)
    }
}

fn episode(env: &mut JumpEnv, seed: u64, stop: Stop) -> Result<Outcome, String> {
    let mut obs = vec![0.0f32; env.obs_dim()];
    let action = vec![0.0f32; env.act_dim()];
    env.reset(seed, &mut obs).map_err(|e| e.to_string())?;
    loop {
        let tr = env.step(&action, &mut obs).map_err(|e| e.to_string())?;
        let jumps = env.tracker().jumps();
        let done = match stop {
            Stop::Jumps(n) => jumps.len() >= n,
            Stop::FirstLanding => jumps
                .first()
                .is_some_and(|j| env.time() >= j.touchdown_t + HOLD_AFTER_LANDING),
        };
        if tr.terminated || tr.truncated || done {
            return Ok(Outcome {
                jumps: jumps.to_vec(),
                fell: env.fell(),
            });
        }
    }
}

/// The search score of `points` under `stop`, `None` if an episode fails its protocol (the
/// remaining episodes are not run) or the points are invalid.
fn search_score(points: &MainPoints, stop: Stop) -> Option<f64> {
    let jumps = match stop {
        Stop::Jumps(n) => n,
        Stop::FirstLanding => 1,
    };
    let mut env = JumpEnv::new(settings_for(points, jumps)).ok()?;
    let mut apex = Vec::new();
    for seed in 0..SEARCH_SEEDS {
        let o = episode(&mut env, seed, stop).ok()?;
        match stop {
            Stop::Jumps(n) if o.sustained(n) => apex.extend(o.jumps.iter().map(|j| j.apex_height)),
            Stop::FirstLanding if o.landed() => apex.push(o.first_apex()),
            _ => return None,
        }
    }
    Some(Stats::of(&apex).mean)
}

fn mutate(best: &MainPoints, rng: &mut ChaCha8Rng, step: f64) -> MainPoints {
    let mut c = best.clone();
    let scale = step * if rng.random::<f64>() < 0.5 { 1.0 } else { 0.3 };
    if rng.random::<f64>() < 0.2 {
        c.period += scale * rng.random_range(-0.2..0.2);
    }
    for p in c.points.iter_mut().skip(1) {
        if rng.random::<f64>() < 0.3 {
            p.t += scale * rng.random_range(-0.05..0.05);
        }
        if rng.random::<f64>() < 0.3 {
            p.x += scale * rng.random_range(-0.015..0.015);
        }
        if rng.random::<f64>() < 0.3 {
            p.z += scale * rng.random_range(-0.015..0.015);
        }
    }
    if rng.random::<f64>() < 0.3 {
        c.hip_splay += scale * rng.random_range(-SPLAY_STEP..SPLAY_STEP);
    }
    let round = |v: f64| (v * 1e4).round() / 1e4;
    for p in c.points.iter_mut() {
        (p.t, p.x, p.z) = (round(p.t), round(p.x), round(p.z));
    }
    c.period = round(c.period);
    c.hip_splay = round(c.hip_splay);
    c
}

/// Candidates the MPTG accepts, with room for the reset's phase window after point 6.
fn admissible(c: &MainPoints, g: &LegGeometry) -> bool {
    c.points
        .last()
        .is_some_and(|p| c.period - p.t >= MIN_KNOT_GAP)
        && c.validate(g).is_ok()
}

/// The (1+1) search: prints every improvement and keeps the best set in `out`.
fn search(start: MainPoints, iters: usize, seed: u64, stop: Stop, out: &str, header: &str) {
    let g = LegGeometry::a1();
    let step: f64 = std::env::var("FRONTIER_STEP")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1.0);
    let Some(mut best_score) = search_score(&start, stop) else {
        eprintln!("the start fails the protocol on the search seeds");
        std::process::exit(1);
    };
    let mut best = start;
    println!("start: apex {best_score:.3} m");
    let t0 = std::time::Instant::now();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for it in 0..iters {
        let cand = mutate(&best, &mut rng, step);
        if !admissible(&cand, &g) {
            continue;
        }
        if let Some(sc) = search_score(&cand, stop)
            && sc > best_score
        {
            (best_score, best) = (sc, cand);
            println!(
                "it {it} ({:.0} s): apex {sc:.3} m",
                t0.elapsed().as_secs_f64()
            );
            let text = format!(
                "{header}# search apex {sc:.4} m (seeds 0..{SEARCH_SEEDS}), iteration {it} of {iters}, seed {seed}\n\n{}",
                best.to_toml_string()
            );
            std::fs::write(out, text).expect("write the best set");
        }
    }
    println!(
        "# {iters} iterations in {:.0} s, best apex {best_score:.4} m\n{}",
        t0.elapsed().as_secs_f64(),
        best.to_toml_string()
    );
}

/// The test of one set on seeds `TEST_SEED…`: both protocols.
#[derive(serde::Serialize)]
struct Validation {
    seeds: [u64; 2],
    single_landed: usize,
    single_first_apex: Stats,
    sustained: usize,
    jumps_per_episode: f64,
    apex: Stats,
    distance: Stats,
    first_apex_sustained: Stats,
}

fn validate(points: &MainPoints) -> Result<Validation, String> {
    let seed0 = test_seed()?;
    let seeds = seed0..seed0 + TEST_EPISODES;
    let mut single = JumpEnv::new(settings_for(points, 1)).map_err(|e| e.to_string())?;
    let mut long = JumpEnv::new(settings_for(points, JUMPS)).map_err(|e| e.to_string())?;
    let (mut landed, mut first) = (0, Vec::new());
    let (mut sustained, mut n_jumps, mut apex, mut dist, mut first20) =
        (0, 0, Vec::new(), Vec::new(), Vec::new());
    for seed in seeds.clone() {
        let o = episode(&mut single, seed, Stop::FirstLanding)?;
        if o.landed() {
            landed += 1;
            first.push(o.first_apex());
        }
        let o = episode(&mut long, seed, Stop::Jumps(JUMPS))?;
        sustained += o.sustained(JUMPS) as usize;
        n_jumps += o.jumps.len();
        apex.extend(o.jumps.iter().map(|j| j.apex_height));
        dist.extend(o.jumps.iter().map(|j| j.distance));
        first20.push(o.first_apex());
    }
    Ok(Validation {
        seeds: [seeds.start, seeds.end - 1],
        single_landed: landed,
        single_first_apex: Stats::of(&first),
        sustained,
        jumps_per_episode: n_jumps as f64 / TEST_EPISODES as f64,
        apex: Stats::of(&apex),
        distance: Stats::of(&dist),
        first_apex_sustained: Stats::of(&first20),
    })
}

/// The work bound: every knee extended once over its whole range at its effort limit lifts
/// the robot's weight `m·g` from its standing height; returns (work J, weight N, apex m).
fn bound() -> Result<(f64, f64, f64), String> {
    let model = Model::<f64>::from_urdf_str(lunar_env::A1_URDF, BaseKind::Floating)
        .map_err(|e| e.to_string())?
        .model;
    let work: f64 = model
        .bodies
        .iter()
        .filter(|b| b.joint_name.contains("lower_joint") && !matches!(b.joint, JointType::Fixed))
        .map(|b| b.limits.effort * (b.limits.upper - b.limits.lower))
        .sum();
    let s = JumpSettings::default();
    let weight = model.total_mass() * s.sim.gravity_magnitude();
    let mut env = JumpEnv::new(s).map_err(|e| e.to_string())?;
    let mut obs = vec![0.0f32; env.obs_dim()];
    env.reset(0, &mut obs).map_err(|e| e.to_string())?;
    Ok((work, weight, env.stand_height() + work / weight))
}

/// Jumps per sustained search episode: [`JUMPS`] unless `FRONTIER_JUMPS` sets fewer (a
/// cheaper first round; `validate` always tests [`JUMPS`]).
fn search_jumps() -> usize {
    std::env::var("FRONTIER_JUMPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(JUMPS)
}

/// The first seed of `validate`: [`TEST_SEED`] unless `FRONTIER_TEST_SEED` sets another.
fn test_seed() -> Result<u64, String> {
    match std::env::var("FRONTIER_TEST_SEED") {
        Err(_) => Ok(TEST_SEED),
        Ok(v) => v
            .parse()
            .map_err(|_| format!("FRONTIER_TEST_SEED `{v}` is not a seed (an unsigned integer)")),
    }
}

/// Prints `msg` and exits with status 2 (a failed mode is an error to the calling script).
fn fail(msg: &str) -> ! {
    eprintln!("{msg}");
    std::process::exit(2)
}

fn load(path: &str) -> MainPoints {
    match path {
        "-" => MainPoints::from_toml_file("assets/mptg/splay.toml"),
        p => MainPoints::from_toml_file(p),
    }
    .unwrap_or_else(|e| {
        eprintln!("main points `{path}`: {e}");
        std::process::exit(2)
    })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: &str| args.get(i).cloned().unwrap_or_else(|| d.to_string());
    let mode = arg(1, "validate");
    match mode.as_str() {
        "sustained" | "single" => {
            let iters: usize = arg(2, "300").parse().expect("iterations");
            let seed: u64 = arg(3, "1").parse().expect("seed");
            let start = load(&arg(4, "-"));
            let out = arg(5, "/tmp/frontier-best.toml");
            let (stop, what) = if mode == "sustained" {
                (
                    Stop::Jumps(search_jumps()),
                    "mean apex over the jumps, no fall",
                )
            } else {
                (
                    Stop::FirstLanding,
                    "first apex, no fall 1.5 s after landing",
                )
            };
            let header = format!(
                "# open_loop_frontier {mode} ({what}), from {}, FRONTIER_STEP={}, FRONTIER_JUMPS={}\n",
                arg(4, "-"),
                std::env::var("FRONTIER_STEP").unwrap_or_else(|_| "1".into()),
                search_jumps()
            );
            search(start, iters, seed, stop, &out, &header);
        }
        "validate" => {
            let points = load(&arg(2, "-"));
            match validate(&points) {
                Ok(v) => {
                    println!(
                        "seeds {}–{}: single push landed {}/{} (first apex {:.3} ± {:.3} m) | \
                         20 jumps {}/{} ({:.1} jumps per episode), apex {:.3} ± {:.3} m, \
                         distance {:.3} ± {:.3} m",
                        v.seeds[0],
                        v.seeds[1],
                        v.single_landed,
                        TEST_EPISODES,
                        v.single_first_apex.mean,
                        v.single_first_apex.std,
                        v.sustained,
                        TEST_EPISODES,
                        v.jumps_per_episode,
                        v.apex.mean,
                        v.apex.std,
                        v.distance.mean,
                        v.distance.std
                    );
                    if let Some(out) = args.get(3) {
                        let json = serde_json::to_string_pretty(&v).expect("serialise");
                        std::fs::write(out, json).expect("write the validation");
                    }
                }
                Err(e) => fail(&format!("validation failed: {e}")),
            }
        }
        "bound" => match bound() {
            Ok((work, weight, apex)) => println!(
                "knee work bound: {work:.0} J over a weight of {weight:.2} N: apex ≤ {apex:.2} m"
            ),
            Err(e) => fail(&format!("bound: {e}")),
        },
        other => fail(&format!(
            "unknown mode {other}: sustained | single | validate | bound"
        )),
    }
}

//! Tuning the default main points for robustness: MPTG alone (zero residual, the task's clock
//! and interpolant) on the plane task, scored over a scenario set.
//!
//! ```sh
//! cargo run --release -p lunar-env --example tune_mptg -- search [iterations] [seed] [start.toml] [settings.toml] [best-out.toml]
//! cargo run --release -p lunar-env --example tune_mptg -- score [main-points.toml] [settings.toml]
//! ```
//!
//! `search` is a (1+1) random search over the main points (times, x, z of points 2–6 and the
//! period; point 1 stays at the standing posture, point 6 is the landing's absorbing posture)
//! maximising
//! [`score`] over [`SCENARIOS`] (each alone, 8 jumps, their own seeds); candidates are kept
//! valid by `MainPoints::validate`. It prints every improvement and the best set as TOML.
//! `score` prints one set's per-scenario outcome. Environment: `APEX_FLOOR` / `APEX_CAP` (m)
//! move the apex window, `TUNE_JUMPS` the jumps per episode (default 8), `SEARCH_SPLAY=1`
//! also searches `hip_splay` (from the start's). The acceptance figures are measured on other
//! seeds and 20 jumps by `examples/robustness_table.rs`.
//!
//! The platform task's main points (`MainPoints::platform_a1`):
//!
//! ```sh
//! cargo run --release -p lunar-env --example tune_mptg -- platform-search [iterations] [seed] [start.toml] [settings.toml] [best-out.toml]
//! cargo run --release -p lunar-env --example tune_mptg -- platform-score [main-points.toml] [settings.toml]
//! cargo run --release -p lunar-env --example tune_mptg -- platform-check [main-points.toml] [settings.toml] [trials]
//! ```
//!
//! The same search scored by [`platform_score`] over [`platform_scenarios`] (MPTG alone on the
//! platform task with [`platform_reset`]'s noise, [`PLATFORM_JUMPS`] jumps, seeds from 1000);
//! `platform-check` prints the checkpoint counts, apex, distance, landing x and clearance on
//! seeds 0… (never searched), without and with a ±0.003, ±0.006 and ±0.01 rad residual noise
//! (`PLATFORM_NOISE` sets the search's noisy scenario, default ±0.003 rad; `SEARCH_SPLAY=1`
//! also searches `hip_splay`; `PLATFORM_TUNE_JUMPS` the jumps per episode, default
//! [`PLATFORM_JUMPS`]; `PLATFORM_SEED` the search's first seed, default 1000, so that a search
//! can keep clear of test seeds; `PLATFORM_ALSO=SETTINGS.toml` also scores every candidate on
//! those settings, e.g. another box height, and averages the two scores). Without a
//! settings file the platform modes use `JumpSettings::for_task(Task::Platform)` with that
//! reset noise.

use lunar_env::{
    JumpEnv, JumpSettings, Perturbation, ResetSettings, Task, TrialsReport, noisy_episode,
    run_trials, time_for_jumps,
};
use lunar_mptg::{LegGeometry, MainPoints};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// Smallest time (s) from the last main point to the end of the period.
const MIN_KNOT_GAP: f64 = 0.15;
/// Jumps per scenario episode (unless the environment variable `TUNE_JUMPS` sets another).
const JUMPS: usize = 8;
/// Largest step (rad) of a `hip_splay` mutation (searched only with `SEARCH_SPLAY=1`).
const SPLAY_STEP: f64 = 0.02;
/// Clearance (m) beyond which the score gives no more credit.
const CLEARANCE_GOAL: f64 = 0.03;
/// Apex (m) beyond which the score falls gently: a higher jump lands harder and longer after
/// its take-off errors, so robustness is searched at a moderate height.
const APEX_CAP: f64 = 1.2;
/// Apex (m) below which the score falls steeply (the acceptance asks for ≥ 0.95 m).
const APEX_FLOOR: f64 = 1.0;

/// The scenario set: (perturbation, trials). Search seeds start at 1000 (the acceptance
/// table uses seeds 0…19).
fn scenarios() -> Vec<(Perturbation, usize)> {
    let p = Perturbation::default();
    let res = |r| Perturbation {
        residual_noise: r,
        ..p
    };
    vec![
        (p, 1),
        (res(0.006), 2),
        (res(0.01), 4),
        (res(0.02), 1),
        (
            Perturbation {
                friction: Some(0.6),
                ..p
            },
            1,
        ),
        (
            Perturbation {
                friction: Some(1.0),
                ..p
            },
            1,
        ),
        (
            Perturbation {
                kp_scale: 0.85,
                ..p
            },
            1,
        ),
        (
            Perturbation {
                kp_scale: 1.15,
                ..p
            },
            1,
        ),
        (
            Perturbation {
                stiffness_scale: 0.5,
                ..p
            },
            1,
        ),
        (
            Perturbation {
                stiffness_scale: 2.0,
                ..p
            },
            1,
        ),
    ]
}

/// The apex window `(floor, cap)` (m): [`APEX_FLOOR`], [`APEX_CAP`] unless the environment
/// variables `APEX_FLOOR` / `APEX_CAP` set others (to search a higher jump).
fn apex_window() -> (f64, f64) {
    (
        env_or("APEX_FLOOR", APEX_FLOOR),
        env_or("APEX_CAP", APEX_CAP),
    )
}

/// The environment variable `key` parsed, else `default`.
fn env_or<T: std::str::FromStr>(key: &str, default: T) -> T {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Jumps per scenario episode: [`JUMPS`] or `TUNE_JUMPS`.
fn jumps() -> usize {
    env_or("TUNE_JUMPS", JUMPS)
}

/// Per trial: the fraction of the jumps done before a fall, +1 without a fall, +1 at full
/// clearance (linear below [`CLEARANCE_GOAL`]); averaged, plus 3 × the mean apex up to
/// the cap, minus 15 × its shortfall below the floor (robustness is not bought with a lower
/// jump) and 3 × its excess over the cap ([`apex_window`]).
fn score(reports: &[TrialsReport]) -> f64 {
    let (mut total, mut n, mut apex, mut na) = (0.0, 0.0_f64, 0.0, 0.0_f64);
    for r in reports {
        for t in &r.trials {
            let clear = (t.min_clearance / CLEARANCE_GOAL).clamp(-1.0, 1.0);
            total += t.jumps.min(jumps()) as f64 / jumps() as f64
                + if t.fell { 0.0 } else { 1.0 }
                + clear;
            n += 1.0;
        }
        if r.apex.n > 0 {
            apex += r.apex.mean * r.apex.n as f64;
            na += r.apex.n as f64;
        }
    }
    let apex = apex / na.max(1.0);
    let (floor, cap) = apex_window();
    total / n.max(1.0) + 3.0 * apex.min(cap)
        - 15.0 * (floor - apex).max(0.0)
        - 3.0 * (apex - cap).max(0.0)
}

fn evaluate(settings: &JumpSettings, points: &MainPoints) -> Option<(f64, Vec<TrialsReport>)> {
    let mut s = settings.clone();
    s.main_points = points.clone();
    let reports: Option<Vec<TrialsReport>> = scenarios()
        .into_par_iter()
        .enumerate()
        .map(|(k, (p, n))| run_trials(&s, &p, n, jumps(), 1000 + 100 * k as u64).ok())
        .collect();
    let reports = reports?;
    Some((score(&reports), reports))
}

fn summary(reports: &[TrialsReport]) -> String {
    let mut line = String::new();
    for r in reports {
        line += &format!(" {}/{}", r.survived, r.n);
    }
    let apex: Vec<f64> = reports
        .iter()
        .filter(|r| r.apex.n > 0)
        .map(|r| r.apex.mean)
        .collect();
    let clear = reports
        .iter()
        .map(|r| r.min_clearance_m)
        .fold(f64::INFINITY, f64::min);
    format!(
        "survived{line} | apex {:.3} | clearance {:.1} mm | distance {:.3}",
        apex.iter().sum::<f64>() / apex.len().max(1) as f64,
        1e3 * clear,
        reports[0].distance.mean
    )
}

/// Jumps of a platform episode: onto the platform, off it, then the ground jumps (one more
/// than the checkpoint's 2, for margin), unless `PLATFORM_TUNE_JUMPS` sets another.
const PLATFORM_JUMPS: usize = 5;

/// Jumps of a platform episode: [`PLATFORM_JUMPS`] or `PLATFORM_TUNE_JUMPS` (at least 3).
fn platform_jumps() -> usize {
    env_or("PLATFORM_TUNE_JUMPS", PLATFORM_JUMPS).max(3)
}

/// Landing-position margin (m) beyond which the platform score gives no more credit.
const LANDING_GOAL: f64 = 0.25;
/// Half the fore-aft foot span (m): the trunk's touchdown x must keep this from either edge
/// of the platform top for every foot to land on it.
const HALF_FOOT_SPAN: f64 = 0.2;

/// The platform task's reset noise (that of `assets/train/plane_short.toml`).
fn platform_reset() -> ResetSettings {
    ResetSettings {
        joint_noise: 0.01,
        attitude_noise: 0.01,
        angular_velocity_noise: 0.05,
        phase_window: 0.1,
        ..ResetSettings::default()
    }
}

/// One platform episode's outcome: checkpoints, the trunk's touchdown x on the platform, the
/// smallest non-foot clearance, apex and distance of the first jump.
struct PlatformTrial {
    landed: bool,
    jumped_off: bool,
    kept: bool,
    ground_jumps: usize,
    fell: bool,
    fall_t: Option<f64>,
    touchdowns: Vec<(f64, f64)>,
    landing_x: f64,
    clearance: f64,
    apex: f64,
    distance: f64,
}

fn platform_trial(env: &mut JumpEnv, seed: u64, noise: f64) -> Option<PlatformTrial> {
    let (m, _) = noisy_episode(env, seed, noise, platform_jumps(), |_, _| {}).ok()?;
    let c = m.checkpoints.unwrap_or_default();
    let first = m.jumps.first();
    Some(PlatformTrial {
        landed: c.landed_on_platform,
        jumped_off: c.jumped_off,
        kept: c.kept_jumping,
        ground_jumps: c.ground_jumps_after,
        fell: m.fell,
        fall_t: m.fall_t,
        touchdowns: m
            .jumps
            .iter()
            .map(|j| (j.touchdown_t, j.ground_landed))
            .collect(),
        landing_x: first.map_or(f64::NAN, |j| j.touchdown_xy[0]),
        clearance: env.min_clearance(),
        apex: first.map_or(0.0, |j| j.apex_height),
        distance: first.map_or(0.0, |j| j.distance),
    })
}

/// Platform trials: `n` reset-noise episodes from seed `seed` under residual noise `noise`.
fn platform_trials(
    settings: &JumpSettings,
    points: &MainPoints,
    n: usize,
    seed: u64,
    noise: f64,
) -> Option<Vec<PlatformTrial>> {
    let mut s = settings.clone();
    s.task = Task::Platform;
    s.main_points = points.clone();
    s.time_limit = s
        .time_limit
        .max(time_for_jumps(platform_jumps(), points.period));
    let mut env = JumpEnv::new(s).ok()?;
    (0..n as u64)
        .map(|i| platform_trial(&mut env, seed + i, noise))
        .collect()
}

/// The landing margin (m): how far the trunk's touchdown x is inside the part of the platform
/// top where every foot lands on it.
fn landing_margin(settings: &JumpSettings, x: f64) -> f64 {
    let p = &settings.platform;
    let (lo, hi) = (
        p.distance + HALF_FOOT_SPAN,
        p.distance + p.length - HALF_FOOT_SPAN,
    );
    if x.is_finite() {
        (x - lo).min(hi - x)
    } else {
        -1.0
    }
}

/// Per trial: one per checkpoint passed (the ground jumps count by fraction of the episode's
/// [`platform_jumps`] − 2), one without a
/// fall, plus the landing margin (credit up to [`LANDING_GOAL`]) and the clearance (up to
/// [`CLEARANCE_GOAL`]), each in [−1, 1]; averaged.
fn platform_score(settings: &JumpSettings, trials: &[PlatformTrial]) -> f64 {
    let req = (platform_jumps() - 2) as f64;
    let total: f64 = trials
        .iter()
        .map(|t| {
            let margin = if t.landed {
                (landing_margin(settings, t.landing_x) / LANDING_GOAL).clamp(-1.0, 1.0)
            } else {
                -1.0
            };
            t.landed as u8 as f64
                + t.jumped_off as u8 as f64
                + (t.ground_jumps as f64 / req).min(1.0)
                + if t.fell { 0.0 } else { 1.0 }
                + margin
                + (t.clearance / CLEARANCE_GOAL).clamp(-1.0, 1.0)
        })
        .sum();
    total / trials.len().max(1) as f64
}

/// Platform scenarios: (trials, residual noise); search seeds start at 1000, or at
/// `PLATFORM_SEED` (the acceptance figures use seeds 0…19). The second scenario's noise is
/// [`PLATFORM_NOISE`] unless the environment variable `PLATFORM_NOISE` (rad) sets another.
fn platform_scenarios() -> [(usize, f64); 2] {
    [(6, 0.0), (4, env_or("PLATFORM_NOISE", PLATFORM_NOISE))]
}

/// Per-step residual noise (rad) of the second platform scenario.
const PLATFORM_NOISE: f64 = 0.003;

fn platform_evaluate(
    settings: &JumpSettings,
    points: &MainPoints,
) -> Option<(f64, Vec<Vec<PlatformTrial>>)> {
    let all: Option<Vec<Vec<PlatformTrial>>> = platform_scenarios()
        .par_iter()
        .enumerate()
        .map(|(k, &(n, noise))| {
            let seed0 = env_or("PLATFORM_SEED", 1000u64) + 100 * k as u64;
            platform_trials(settings, points, n, seed0, noise)
        })
        .collect();
    let all = all?;
    let flat: Vec<&PlatformTrial> = all.iter().flatten().collect();
    let score = flat
        .iter()
        .map(|t| platform_score(settings, std::slice::from_ref(*t)))
        .sum::<f64>()
        / flat.len().max(1) as f64;
    Some((score, all))
}

fn platform_summary(settings: &JumpSettings, trials: &[PlatformTrial]) -> String {
    let n = trials.len();
    let count = |f: &dyn Fn(&PlatformTrial) -> bool| trials.iter().filter(|t| f(t)).count();
    let mean =
        |f: &dyn Fn(&PlatformTrial) -> f64| trials.iter().map(f).sum::<f64>() / n.max(1) as f64;
    let xs: Vec<f64> = trials
        .iter()
        .filter(|t| t.landed)
        .map(|t| t.landing_x)
        .collect();
    let (xmin, xmax) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    format!(
        "landed {}/{n} jumped off {}/{n} kept jumping {}/{n} fell {}/{n} | apex {:.3} m | distance {:.3} m | landing x {:.3}..{:.3} m (margin {:.3}) | clearance {:.1} mm",
        count(&|t| t.landed),
        count(&|t| t.jumped_off),
        count(&|t| t.kept),
        count(&|t| t.fell),
        mean(&|t| t.apex),
        mean(&|t| t.distance),
        xmin,
        xmax,
        landing_margin(settings, xmin).min(landing_margin(settings, xmax)),
        1e3 * trials
            .iter()
            .map(|t| t.clearance)
            .fold(f64::INFINITY, f64::min),
    )
}

fn platform_summaries(settings: &JumpSettings, all: &[Vec<PlatformTrial>]) -> String {
    all.iter()
        .map(|t| platform_summary(settings, t))
        .collect::<Vec<_>>()
        .join(" || ")
}

/// The settings a platform search scores on: `settings`, then the one named by the
/// environment variable `PLATFORM_ALSO` (a TOML path, e.g. another box height), if set.
fn platform_boxes(settings: JumpSettings) -> Vec<JumpSettings> {
    let mut boxes = vec![settings];
    if let Ok(p) = std::env::var("PLATFORM_ALSO") {
        boxes.push(JumpSettings::from_toml_file(&p).expect("PLATFORM_ALSO settings"));
    }
    boxes
}

/// [`platform_evaluate`] on every settings of `boxes`: the mean of their scores.
fn platform_evaluate_boxes(
    boxes: &[JumpSettings],
    points: &MainPoints,
) -> Option<(f64, Vec<Vec<Vec<PlatformTrial>>>)> {
    let each: Option<Vec<_>> = boxes.iter().map(|s| platform_evaluate(s, points)).collect();
    let each = each?;
    let score = each.iter().map(|(sc, _)| sc).sum::<f64>() / each.len().max(1) as f64;
    Some((score, each.into_iter().map(|(_, all)| all).collect()))
}

/// [`platform_summaries`] per settings of `boxes`, each after its box height.
fn platform_summaries_boxes(boxes: &[JumpSettings], all: &[Vec<Vec<PlatformTrial>>]) -> String {
    boxes
        .iter()
        .zip(all)
        .map(|(s, a)| format!("[{} m] {}", s.platform.height, platform_summaries(s, a)))
        .collect::<Vec<_>>()
        .join(" ### ")
}

fn mutate(best: &MainPoints, rng: &mut ChaCha8Rng) -> MainPoints {
    let mut c = best.clone();
    let scale = if rng.random::<f64>() < 0.5 { 1.0 } else { 0.3 };
    if rng.random::<f64>() < 0.2 {
        c.period += scale * rng.random_range(-0.2..0.2);
    }
    for i in 1..6 {
        if rng.random::<f64>() < 0.3 {
            c.points[i].t += scale * rng.random_range(-0.05..0.05);
        }
        if rng.random::<f64>() < 0.3 {
            c.points[i].x += scale * rng.random_range(-0.015..0.015);
        }
        if rng.random::<f64>() < 0.3 {
            c.points[i].z += scale * rng.random_range(-0.015..0.015);
        }
    }
    if env_or("SEARCH_SPLAY", 0) == 1 && rng.random::<f64>() < 0.3 {
        c.hip_splay += scale * rng.random_range(-SPLAY_STEP..SPLAY_STEP);
        c.hip_splay = (c.hip_splay * 1e4).round() / 1e4;
    }
    for p in c.points.iter_mut() {
        p.t = (p.t * 1e4).round() / 1e4;
        p.x = (p.x * 1e4).round() / 1e4;
        p.z = (p.z * 1e4).round() / 1e4;
    }
    c.period = (c.period * 1e4).round() / 1e4;
    c
}

fn load(path: Option<&String>, default: MainPoints) -> MainPoints {
    match path {
        Some(p) if p != "-" => MainPoints::from_toml_file(p).expect("main points"),
        _ => default,
    }
}

/// The (1+1) search loop: `eval` scores a candidate (None: invalid), `show` summarises it.
fn search<R>(
    mut best: MainPoints,
    iters: usize,
    seed: u64,
    out: Option<&String>,
    eval: impl Fn(&MainPoints) -> Option<(f64, R)>,
    show: impl Fn(&R) -> String,
) {
    let g = LegGeometry::a1();
    let (mut best_score, reports) = eval(&best).expect("the start must be valid");
    println!("start {best_score:.3} | {}", show(&reports));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for it in 0..iters {
        let cand = mutate(&best, &mut rng);
        let last = cand.points[5].t;
        if cand.period - last < MIN_KNOT_GAP || cand.validate(&g).is_err() {
            continue;
        }
        if let Some((sc, reports)) = eval(&cand)
            && sc > best_score
        {
            best_score = sc;
            best = cand;
            println!("it {it}: score {sc:.3} | {}", show(&reports));
            if let Some(out) = out {
                std::fs::write(out, best.to_toml_string()).expect("write the best set");
            }
        }
    }
    println!("# best score {best_score:.3}\n{}", best.to_toml_string());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map(String::as_str).unwrap_or("score");
    let platform = mode.starts_with("platform");
    let settings_at = |i: usize| match args.get(i) {
        Some(p) if p != "-" => JumpSettings::from_toml_file(p).expect("settings"),
        _ if platform => JumpSettings {
            reset: platform_reset(),
            ..JumpSettings::for_task(Task::Platform)
        },
        _ => JumpSettings::default(),
    };
    match mode {
        "score" => {
            let settings = settings_at(3);
            let points = load(args.get(2), settings.main_points.clone());
            match evaluate(&settings, &points) {
                Some((sc, reports)) => println!("score {sc:.3} | {}", summary(&reports)),
                None => println!("invalid main points or simulation failure"),
            }
        }
        "search" => {
            let iters: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(300);
            let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
            let settings = settings_at(5);
            let start = load(args.get(4), settings.main_points.clone());
            search(
                start,
                iters,
                seed,
                args.get(6),
                |c| evaluate(&settings, c),
                |r| summary(r),
            );
        }
        "platform-score" => {
            let settings = settings_at(3);
            let points = load(args.get(2), settings.main_points.clone());
            let boxes = platform_boxes(settings);
            match platform_evaluate_boxes(&boxes, &points) {
                Some((sc, all)) => {
                    println!("score {sc:.3} | {}", platform_summaries_boxes(&boxes, &all))
                }
                None => println!("invalid main points or simulation failure"),
            }
        }
        "platform-check" => {
            let settings = settings_at(3);
            let points = load(args.get(2), settings.main_points.clone());
            let n: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(20);
            for noise in [0.0, 0.003, 0.006, 0.01] {
                match platform_trials(&settings, &points, n, 0, noise) {
                    Some(t) => {
                        println!(
                            "seeds 0..{n}, residual ±{noise} rad: {}",
                            platform_summary(&settings, &t)
                        );
                        for x in t.iter().filter(|x| x.fell).take(3) {
                            println!(
                                "  fall at {:?} s after touchdowns (t, ground) {:?}",
                                x.fall_t, x.touchdowns
                            );
                        }
                    }
                    None => println!("invalid main points or simulation failure"),
                }
            }
        }
        "platform-search" => {
            let iters: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(300);
            let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
            let settings = settings_at(5);
            let start = load(args.get(4), settings.main_points.clone());
            let boxes = platform_boxes(settings);
            search(
                start,
                iters,
                seed,
                args.get(6),
                |c| platform_evaluate_boxes(&boxes, c),
                |r| platform_summaries_boxes(&boxes, r),
            );
        }
        other => eprintln!(
            "unknown mode {other}: score | search | platform-score | platform-check | platform-search"
        ),
    }
}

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
//! `score` prints one set's per-scenario outcome. The acceptance figures are measured on other
//! seeds and 20 jumps by `examples/robustness_table.rs`.

use lunar_env::{JumpSettings, Perturbation, TrialsReport, run_trials};
use lunar_mptg::{LegGeometry, MainPoints};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// Smallest time (s) from the last main point to the end of the period.
const MIN_KNOT_GAP: f64 = 0.15;
/// Jumps per scenario episode.
const JUMPS: usize = 8;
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
    let var = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    (var("APEX_FLOOR", APEX_FLOOR), var("APEX_CAP", APEX_CAP))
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
            total +=
                t.jumps.min(JUMPS) as f64 / JUMPS as f64 + if t.fell { 0.0 } else { 1.0 } + clear;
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
        .map(|(k, (p, n))| run_trials(&s, &p, n, JUMPS, 1000 + 100 * k as u64).ok())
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

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map(String::as_str).unwrap_or("score");
    let settings_at = |i: usize| match args.get(i) {
        Some(p) if p != "-" => JumpSettings::from_toml_file(p).expect("settings"),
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
            let mut best = load(args.get(4), settings.main_points.clone());
            let g = LegGeometry::a1();
            let (mut best_score, reports) =
                evaluate(&settings, &best).expect("the start must be valid");
            println!("start {best_score:.3} | {}", summary(&reports));
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            for it in 0..iters {
                let cand = mutate(&best, &mut rng);
                let last = cand.points[5].t;
                if cand.period - last < MIN_KNOT_GAP || cand.validate(&g).is_err() {
                    continue;
                }
                if let Some((sc, reports)) = evaluate(&settings, &cand)
                    && sc > best_score
                {
                    best_score = sc;
                    best = cand;
                    println!("it {it}: score {sc:.3} | {}", summary(&reports));
                    if let Some(out) = args.get(6) {
                        std::fs::write(out, best.to_toml_string()).expect("write the best set");
                    }
                }
            }
            println!("# best score {best_score:.3}\n{}", best.to_toml_string());
        }
        other => eprintln!("unknown mode {other}: score | search"),
    }
}

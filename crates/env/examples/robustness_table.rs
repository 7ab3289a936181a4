//! The robustness table of a prior (the book's "Jumping with MPTG" and issue 9's acceptance):
//! survival out of N trials of 20 jumps under each perturbation alone, with apex, distance and
//! the smallest non-foot clearance.
//!
//! ```sh
//! cargo run --release -p lunar-env --example robustness_table -- [settings.toml|-] [main-points.toml|-] [trials] [json-out]
//! ```
//!
//! `-` keeps the default. Rows: zero residual; residual noise 0.003 / 0.006 / 0.01 / 0.02 rad;
//! friction 0.6 / 1.0; Kp −15 % / +15 %; contact stiffness ×0.5 / ×2. The scenarios run in
//! parallel (rayon); every trial is seeded (seed 0, 1, …). A settings file with
//! `task = "platform"` tabulates the platform task, with its checkpoint counts.

use lunar_env::{JumpSettings, Perturbation, Task, TrialsReport, run_trials};
use lunar_mptg::MainPoints;
use rayon::prelude::*;

fn scenarios() -> Vec<(&'static str, Perturbation)> {
    let p = Perturbation::default();
    vec![
        ("nominal", p),
        (
            "residual ±0.003",
            Perturbation {
                residual_noise: 0.003,
                ..p
            },
        ),
        (
            "residual ±0.006",
            Perturbation {
                residual_noise: 0.006,
                ..p
            },
        ),
        (
            "residual ±0.01",
            Perturbation {
                residual_noise: 0.01,
                ..p
            },
        ),
        (
            "residual ±0.02",
            Perturbation {
                residual_noise: 0.02,
                ..p
            },
        ),
        (
            "friction 0.6",
            Perturbation {
                friction: Some(0.6),
                ..p
            },
        ),
        (
            "friction 1.0",
            Perturbation {
                friction: Some(1.0),
                ..p
            },
        ),
        (
            "Kp −15 %",
            Perturbation {
                kp_scale: 0.85,
                ..p
            },
        ),
        (
            "Kp +15 %",
            Perturbation {
                kp_scale: 1.15,
                ..p
            },
        ),
        (
            "stiffness ×0.5",
            Perturbation {
                stiffness_scale: 0.5,
                ..p
            },
        ),
        (
            "stiffness ×2",
            Perturbation {
                stiffness_scale: 2.0,
                ..p
            },
        ),
    ]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize| args.get(i).filter(|a| a.as_str() != "-");
    let mut settings = match arg(1) {
        Some(p) => JumpSettings::from_toml_file(p)?,
        None => JumpSettings::default(),
    };
    if let Some(p) = arg(2) {
        settings.main_points = MainPoints::from_toml_file(p)?;
    }
    let trials: usize = arg(3).map_or(Ok(20), |s| s.parse())?;
    let rows: Vec<(&str, Result<TrialsReport, _>)> = scenarios()
        .into_par_iter()
        .map(|(name, p)| (name, run_trials(&settings, &p, trials, 20, 0)))
        .collect();
    let platform = settings.task == Task::Platform;
    let (extra, rule) = if platform {
        (" landed / off / kept jumping |", "---|")
    } else {
        ("", "")
    };
    println!(
        "| scenario | survived |{extra} apex (m) | distance (m) | min clearance (mm) | return |"
    );
    println!("|---|---|{rule}---|---|---|---|");
    let mut json = Vec::new();
    for (name, r) in rows {
        let r = r?;
        let checkpoints = match &r.checkpoints {
            Some(c) if platform => format!(
                " {}/{n} / {}/{n} / {}/{n} |",
                c.landed_on_platform,
                c.jumped_off,
                c.kept_jumping,
                n = r.n
            ),
            _ => String::new(),
        };
        println!(
            "| {name} | {}/{} |{checkpoints} {:.3} ± {:.3} | {:.3} ± {:.3} | {:.1} | {:.0} |",
            r.survived,
            r.n,
            r.apex.mean,
            r.apex.std,
            r.distance.mean,
            r.distance.std,
            1e3 * r.min_clearance_m,
            r.mean_return
        );
        json.push((name.to_string(), r));
    }
    if let Some(out) = arg(4) {
        let map: serde_json::Map<String, serde_json::Value> = json
            .into_iter()
            .map(|(k, r)| (k, serde_json::to_value(r).unwrap_or_default()))
            .collect();
        std::fs::write(out, serde_json::to_string_pretty(&map)?)?;
    }
    Ok(())
}

//! Tuning the default main points: MPTG alone (zero residual) on the plane task.
//!
//! ```sh
//! cargo run --release -p lunar-env --example tune_mptg -- eval [main-points.toml] [seconds]
//! cargo run --release -p lunar-env --example tune_mptg -- search [iterations] [seed] [start.toml]
//! cargo run --release -p lunar-env --example tune_mptg -- robust [main-points.toml]
//! ```
//!
//! `eval` prints the jump metrics of one episode; `search` is a simple (1+1) random search over
//! the main points (times and coordinates, kept valid by `Mptg::new`) maximising
//! `min(jumps, 6) − 3·fell + 2·mean apex − std apex` over a 20 s episode, and prints the best
//! set as TOML; `robust` runs 20 periods with five seeds (four with ±0.02 rad joint noise).

use lunar_env::{Env, JumpEnv, JumpMetrics, JumpSettings, OBS_DIM};
use lunar_mptg::{LegGeometry, MainPoints};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Smallest time (s) from the last main point to the end of the period that `search2` accepts.
const MIN_KNOT_GAP: f64 = 0.1;

fn run(points: &MainPoints, seconds: f64) -> Option<JumpMetrics> {
    run_seed(points, seconds, 0, 0.0)
}

fn run_seed(points: &MainPoints, seconds: f64, seed: u64, noise: f64) -> Option<JumpMetrics> {
    run_gains(points, seconds, seed, noise, None)
}

/// One MPTG-alone episode; `gains = Some((kp, kd))` overrides the jump PD gains.
fn run_gains(
    points: &MainPoints,
    seconds: f64,
    seed: u64,
    noise: f64,
    gains: Option<(f64, f64)>,
) -> Option<JumpMetrics> {
    let mut settings = JumpSettings {
        main_points: points.clone(),
        time_limit: seconds,
        init_noise: noise,
        ..JumpSettings::default()
    };
    // Optional gain overrides for exploring (the defaults are JUMP_KP / JUMP_KD).
    let gain = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
    let env_gains = match (gain("KP"), gain("KD")) {
        (Some(kp), Some(kd)) => Some((kp, kd)),
        _ => None,
    };
    if let Some((kp, kd)) = gains.or(env_gains) {
        let a = &mut settings.sim.actuation;
        a.kp = kp;
        a.kd = kd;
        for g in a.gains.iter_mut() {
            g.kp = kp;
            g.kd = kd;
        }
    }
    let mut env = JumpEnv::new(settings).ok()?;
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs).ok()?;
    let a = [0.0f32; 12];
    loop {
        let tr = env.step(&a, &mut obs).ok()?;
        if tr.terminated || tr.truncated {
            break;
        }
    }
    Some(env.metrics())
}

fn score(m: &JumpMetrics) -> f64 {
    let n = m.jumps_before_fall.min(6) as f64;
    let fall = if m.fell { -3.0 } else { 0.0 };
    n + fall + 2.0 * m.apex.mean - m.apex.std
}

fn print(m: &JumpMetrics) {
    println!(
        "jumps {} fell {} (t {:?}) apex mean {:.3} std {:.3} min {:.3} max {:.3} | distance mean {:.3} std {:.3}",
        m.jumps.len(),
        m.fell,
        m.fall_t,
        m.apex.mean,
        m.apex.std,
        m.apex.min,
        m.apex.max,
        m.distance.mean,
        m.distance.std
    );
    for j in &m.jumps {
        println!(
            "  #{} liftoff {:.3} apex {:.3} at {:.3} touchdown {:.3} dist {:.3}",
            j.index, j.liftoff_t, j.apex_height, j.apex_t, j.touchdown_t, j.distance
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map(String::as_str).unwrap_or("eval");
    match mode {
        "eval" => {
            let points = match args.get(2) {
                Some(p) if !p.is_empty() => MainPoints::from_toml_file(p).expect("main points"),
                _ => MainPoints::default_a1(),
            };
            let secs = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(20.0);
            match run(&points, secs) {
                Some(m) => print(&m),
                None => println!("invalid main points or simulation failure"),
            }
        }
        "search" => {
            let iters: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(200);
            let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
            let mut best = match args.get(4) {
                Some(p) => MainPoints::from_toml_file(p).expect("main points"),
                None => MainPoints::default_a1(),
            };
            let secs = 20.0;
            let mut best_score = run(&best, secs).map_or(f64::NEG_INFINITY, |m| score(&m));
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let g = LegGeometry::a1();
            for it in 0..iters {
                let mut cand = best.clone();
                let scale = if rng.random::<f64>() < 0.5 { 1.0 } else { 0.3 };
                if rng.random::<f64>() < 0.2 {
                    cand.period += scale * rng.random_range(-0.2..0.2);
                }
                for i in 1..6 {
                    if rng.random::<f64>() < 0.4 {
                        cand.points[i].t += scale * rng.random_range(-0.08..0.08);
                    }
                    if rng.random::<f64>() < 0.4 {
                        cand.points[i].x += scale * rng.random_range(-0.02..0.02);
                    }
                    if rng.random::<f64>() < 0.4 {
                        cand.points[i].z += scale * rng.random_range(-0.02..0.02);
                    }
                }
                cand.points[5].x = cand.points[0].x;
                cand.points[5].z = cand.points[0].z;
                if cand.validate(&g).is_err() {
                    continue;
                }
                if let Some(m) = run(&cand, secs) {
                    let sc = score(&m);
                    if sc > best_score {
                        best_score = sc;
                        best = cand;
                        println!(
                            "it {it}: score {sc:.3} jumps {} fell {} apex {:.3}±{:.3} dist {:.3}",
                            m.jumps_before_fall, m.fell, m.apex.mean, m.apex.std, m.distance.mean
                        );
                    }
                }
            }
            println!("# best score {best_score:.3}\n{}", best.to_toml_string());
        }
        "search2" => {
            // Robust search: three episodes (no noise over 10 periods, two seeds with
            // ±0.02 rad over 6 periods), main points and the PD gains together.
            let iters: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(300);
            let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
            let mut best = match args.get(4) {
                Some(p) => MainPoints::from_toml_file(p).expect("main points"),
                None => MainPoints::default_a1(),
            };
            let mut gains = (
                args.get(5)
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(lunar_env::settings::JUMP_KP),
                args.get(6)
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(lunar_env::settings::JUMP_KD),
            );
            let robust = |p: &MainPoints, g: (f64, f64)| -> Option<(f64, String)> {
                let mut total = 0.0;
                let mut apex = Vec::new();
                let mut line = String::new();
                for (sd, noise, periods) in [(0, 0.0, 10.0), (1, 0.02, 6.0), (2, 0.02, 6.0)] {
                    let m = run_gains(p, periods * p.period + 0.5, sd, noise, Some(g))?;
                    // One jump per cycle is the gait; landing bounces do not earn more.
                    let per_cycle = (m.jumps_before_fall as f64 / periods).min(1.0);
                    total += per_cycle + if m.fell { 0.0 } else { 3.0 };
                    apex.push(m.apex.mean);
                    line += &format!(
                        " [{}{} {:.3}±{:.3} d {:.3}]",
                        m.jumps_before_fall,
                        if m.fell { "F" } else { "" },
                        m.apex.mean,
                        m.apex.std,
                        m.distance.mean
                    );
                }
                let mean_apex = apex.iter().sum::<f64>() / apex.len() as f64;
                Some((total / 3.0 + 4.0 * mean_apex, line))
            };
            let mut best_score = robust(&best, gains).map_or(f64::NEG_INFINITY, |r| r.0);
            println!("start {best_score:.3}");
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let g = LegGeometry::a1();
            for it in 0..iters {
                let mut cand = best.clone();
                let mut cg = gains;
                let scale = if rng.random::<f64>() < 0.5 { 1.0 } else { 0.3 };
                if rng.random::<f64>() < 0.2 {
                    cand.period += scale * rng.random_range(-0.2..0.2);
                }
                if rng.random::<f64>() < 0.25 {
                    cg.0 *= 1.0 + scale * rng.random_range(-0.2..0.2);
                }
                if rng.random::<f64>() < 0.25 {
                    cg.1 *= 1.0 + scale * rng.random_range(-0.3..0.3);
                }
                for i in 1..6 {
                    if rng.random::<f64>() < 0.3 {
                        cand.points[i].t += scale * rng.random_range(-0.06..0.06);
                    }
                    if rng.random::<f64>() < 0.3 {
                        cand.points[i].x += scale * rng.random_range(-0.015..0.015);
                    }
                    if rng.random::<f64>() < 0.3 {
                        cand.points[i].z += scale * rng.random_range(-0.015..0.015);
                    }
                }
                cand.points[5].x = cand.points[0].x;
                cand.points[5].z = cand.points[0].z;
                // Knots closer than MIN_KNOT_GAP make the spline's third derivative huge.
                let gap = cand.period - cand.points[5].t;
                if gap < MIN_KNOT_GAP || cand.validate(&g).is_err() {
                    continue;
                }
                if let Some((sc, line)) = robust(&cand, cg)
                    && sc > best_score
                {
                    best_score = sc;
                    best = cand;
                    gains = cg;
                    println!("it {it}: score {sc:.3} kp {:.1} kd {:.2}{line}", cg.0, cg.1);
                }
            }
            println!(
                "# best score {best_score:.3} kp {} kd {}\n{}",
                gains.0,
                gains.1,
                best.to_toml_string()
            );
        }
        "robust" => {
            // A long episode and a few seeds with ±0.02 rad joint noise at reset.
            let points = match args.get(2) {
                Some(p) if !p.is_empty() => MainPoints::from_toml_file(p).expect("main points"),
                _ => MainPoints::default_a1(),
            };
            let secs = 20.0 * points.period + 1.0;
            for (seed, noise) in [(0, 0.0), (1, 0.02), (2, 0.02), (3, 0.02), (4, 0.02)] {
                match run_seed(&points, secs, seed, noise) {
                    Some(m) => println!(
                        "seed {seed} noise {noise}: jumps {} fell {} apex {:.3}±{:.3} [{:.3}, {:.3}] distance {:.3}±{:.3}",
                        m.jumps_before_fall,
                        m.fell,
                        m.apex.mean,
                        m.apex.std,
                        m.apex.min,
                        m.apex.max,
                        m.distance.mean,
                        m.distance.std
                    ),
                    None => println!("seed {seed}: failed"),
                }
            }
        }
        other => eprintln!("unknown mode {other}: eval | search | robust"),
    }
}

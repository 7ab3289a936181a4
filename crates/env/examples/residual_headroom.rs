//! Is there a residual, inside the task's bound, that beats the prior's return? A direct search
//! (the cross-entropy method) over a small family of residuals, scored by the task's own
//! return, then both the prior and the best member evaluated on seeds the search never saw.
//!
//! ```sh
//! cargo run --release -p lunar-env --example residual_headroom -- \
//!     [--task plane|platform] [--bound RAD] [--stance-scale K] [--iters N] [--pop N] \
//!     [--elite N] [--episodes N] [--eval N] [--eval-seed S] [--recipe TRAIN.toml] [--out FILE.json]
//! ```
//!
//! The family (16 numbers θ, each in [−1, 1] of the phase's bound, per leg pair front/rear,
//! hips mirrored left/right, clipped to the bound): in control steps with no foot down, a
//! constant offset on hip, thigh and knee and a thigh and knee gain on the trunk pitch
//! (`pitch / 0.3 rad`) — 10 numbers; in the others a constant hip, thigh and knee offset — 6
//! numbers, scaled by the env's `stance_bound_scale` like a policy's residual (default 0: the
//! flight-only recipe `assets/train/3m-drl-flight.toml`, where they do nothing).
//! The task is a training config's `[env]` table and `main_points` file (`--recipe`, default
//! that recipe: its reset noise, 1000-step episodes as in training) with `--bound` and
//! `--stance-scale` over it (default 0.05 rad and 0, the recipe's own); 10 iterations × 16
//! candidates × 4 episodes on seeds 0–3 (common random numbers), evaluation on 20 episodes from seed 1000. θ = 0 is the prior exactly. Printed (and in
//! `--out`'s JSON): both on the unseen seeds, their paired return difference with its 95 %
//! interval, the return per reward term, and the effort Σ_steps mean_j a_j² (actions in units of
//! the bound) that a learner's `action_penalty` multiplies.

use std::collections::BTreeMap;

use lunar_env::{ACT_DIM, Env, JumpEnv, JumpSettings, OBS_DIM, Task};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Parameters of the family.
const DIM: usize = 16;
/// Pitch that saturates a unit gain (rad).
const PITCH_SCALE: f64 = 0.3;

struct Args {
    task: Task,
    bound: f64,
    stance_scale: f64,
    iters: usize,
    pop: usize,
    elite: usize,
    episodes: u64,
    eval: u64,
    eval_seed: u64,
    recipe: String,
    out: Option<String>,
}

fn parse() -> Result<Args, Box<dyn std::error::Error>> {
    let mut a = Args {
        task: Task::Plane,
        bound: 0.05,
        stance_scale: 0.0,
        iters: 10,
        pop: 16,
        elite: 4,
        episodes: 4,
        eval: 20,
        eval_seed: 1000,
        recipe: concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/train/3m-drl-flight.toml"
        )
        .into(),
        out: None,
    };
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let mut it = argv.iter();
    while let Some(k) = it.next() {
        let v = it.next().ok_or_else(|| format!("{k}: missing value"))?;
        match k.as_str() {
            "--task" => {
                a.task = match v.as_str() {
                    "plane" => Task::Plane,
                    "platform" => Task::Platform,
                    _ => return Err(format!("--task {v}: expected plane or platform").into()),
                }
            }
            "--bound" => a.bound = v.parse()?,
            "--stance-scale" => a.stance_scale = v.parse()?,
            "--iters" => a.iters = v.parse()?,
            "--pop" => a.pop = v.parse()?,
            "--elite" => a.elite = v.parse()?,
            "--episodes" => a.episodes = v.parse()?,
            "--eval" => a.eval = v.parse()?,
            "--eval-seed" => a.eval_seed = v.parse()?,
            "--recipe" => a.recipe = v.clone(),
            "--out" => a.out = Some(v.clone()),
            _ => return Err(format!("unknown option {k}").into()),
        }
    }
    if a.elite == 0 || a.elite > a.pop || a.episodes == 0 || a.eval == 0 {
        return Err("need 0 < elite <= pop, episodes > 0, eval > 0".into());
    }
    Ok(a)
}

/// The recipe's `[env]` table on `task`, with the bound and stance scale of the arguments, and
/// its `main_points` file if it names one (what `lunar-leap train`'s `jump_settings` does; the
/// CLI crate sits above this one, so the example cannot call it).
fn settings(a: &Args) -> Result<JumpSettings, Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(&a.recipe).map_err(|e| format!("{}: {e}", a.recipe))?;
    let config: toml::Table = text.parse().map_err(|e| format!("{}: {e}", a.recipe))?;
    let mut env = match config.get("env") {
        Some(toml::Value::Table(t)) => t.clone(),
        _ => toml::Table::new(),
    };
    env.insert("action_bound".into(), a.bound.into());
    env.insert("stance_bound_scale".into(), a.stance_scale.into());
    let origin = format!("{} [env]", a.recipe);
    let mut settings = JumpSettings::from_toml_table_for(&env, a.task, &origin)?;
    if let Some(path) = config.get("main_points") {
        let path = path
            .as_str()
            .ok_or_else(|| format!("{}: main_points must be a file path", a.recipe))?;
        settings.main_points = lunar_mptg::MainPoints::from_toml_file(path)?;
        settings.validate()?;
    }
    Ok(settings)
}

/// The family's action (units of the bound) for the current state.
fn action(theta: &[f64; DIM], env: &JumpEnv, out: &mut [f32; ACT_DIM]) {
    let s = env.state();
    let stance = s.foot_contact.iter().any(|&c| c);
    let pitch = s.rpy[1] / PITCH_SCALE;
    for leg in 0..4 {
        let pair = leg / 2; // FR, FL front; RR, RL rear
        let mirror = if leg % 2 == 0 { 1.0 } else { -1.0 };
        let u = if stance {
            let p = &theta[10 + 3 * pair..13 + 3 * pair];
            [mirror * p[0], p[1], p[2]]
        } else {
            let p = &theta[5 * pair..5 * pair + 5];
            [mirror * p[0], p[1] + p[3] * pitch, p[2] + p[4] * pitch]
        };
        for (j, uj) in u.into_iter().enumerate() {
            // a joint the env gives no residual this step (bound 0) gets none: a policy would
            // pay its action penalty there for nothing
            let k = 3 * leg + j;
            out[k] = if env.joint_bound(k) > 0.0 {
                uj.clamp(-1.0, 1.0) as f32
            } else {
                0.0
            };
        }
    }
}

#[derive(Clone, Default)]
struct Outcome {
    /// Return per reward term (`reward/...`).
    terms: BTreeMap<&'static str, f64>,
    ret: f64,
    /// Σ over control steps of mean_j a_j² (actions in the bound's [−1, 1] units): what
    /// `action_penalty` multiplies in the learner's reward.
    effort: f64,
    fell: bool,
    jumps: usize,
    apex_sum: f64,
    dist_sum: f64,
    passed: usize,
}

fn episode(
    env: &mut JumpEnv,
    theta: &[f64; DIM],
    seed: u64,
) -> Result<Outcome, Box<dyn std::error::Error>> {
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs)?;
    let mut act = [0.0f32; ACT_DIM];
    let mut ret = 0.0;
    let mut effort = 0.0;
    let mut terms = BTreeMap::new();
    loop {
        action(theta, env, &mut act);
        effort += act.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>() / ACT_DIM as f64;
        let tr = env.step(&act, &mut obs)?;
        ret += tr.reward;
        for &(k, v) in env.info().iter().filter(|(k, _)| k.starts_with("reward/")) {
            *terms.entry(k).or_insert(0.0) += v;
        }
        if tr.terminated || tr.truncated {
            break;
        }
    }
    let m = env.metrics();
    let passed = m.checkpoints.map_or(0, |c| {
        usize::from(c.landed_on_platform) + usize::from(c.jumped_off) + usize::from(c.kept_jumping)
    });
    Ok(Outcome {
        terms,
        ret,
        effort,
        fell: m.fell,
        jumps: m.jumps.len(),
        apex_sum: m.jumps.iter().map(|j| j.apex_height).sum(),
        dist_sum: m.jumps.iter().map(|j| j.distance).sum(),
        passed,
    })
}

fn batch(
    env: &mut JumpEnv,
    theta: &[f64; DIM],
    seeds: std::ops::Range<u64>,
) -> Result<Vec<Outcome>, Box<dyn std::error::Error>> {
    seeds.map(|s| episode(env, theta, s)).collect()
}

/// Student's t 0.975 quantile for `df` degrees of freedom (1.96 beyond the table).
fn t975(df: usize) -> f64 {
    const T: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    match df {
        0 => f64::NAN,
        1..=30 => T[df - 1],
        _ => 1.96,
    }
}

fn mean(x: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = x.collect();
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn summary(name: &str, o: &[Outcome]) -> String {
    let jumps: usize = o.iter().map(|e| e.jumps).sum();
    let per = |f: fn(&Outcome) -> f64| o.iter().map(f).sum::<f64>() / jumps.max(1) as f64;
    format!(
        "{name}: return {:.1}, effort {:.1} (Σ mean a²), falls {}/{}, jumps {}, apex {:.3} m, distance {:.3} m, checkpoints {}",
        mean(o.iter().map(|e| e.ret)),
        mean(o.iter().map(|e| e.effort)),
        o.iter().filter(|e| e.fell).count(),
        o.len(),
        jumps,
        per(|e| e.apex_sum),
        per(|e| e.dist_sum),
        o.iter().map(|e| e.passed).sum::<usize>(),
    )
}

/// A candidate θ and its mean return on the search seeds.
type Scored = ([f64; DIM], f64);

/// What [`search`] found.
struct Search {
    /// The best candidate met (the prior to begin with).
    best: Scored,
    /// The prior's mean return on the search seeds.
    prior_return: f64,
    /// Per iteration: its best return, the best so far.
    history: Vec<(f64, f64)>,
}

/// The cross-entropy method on the search seeds.
fn search(env: &mut JumpEnv, a: &Args) -> Result<Search, Box<dyn std::error::Error>> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (mut mu, mut sigma) = ([0.0f64; DIM], [0.5f64; DIM]);
    let prior_train = mean(
        batch(env, &[0.0; DIM], 0..a.episodes)?
            .iter()
            .map(|e| e.ret),
    );
    println!("prior on the search seeds: return {prior_train:.1}");
    let mut best = ([0.0f64; DIM], prior_train);
    let mut history = Vec::new();
    for it in 0..a.iters {
        let mut scored: Vec<([f64; DIM], f64)> = Vec::with_capacity(a.pop);
        for _ in 0..a.pop {
            let theta: [f64; DIM] = std::array::from_fn(|k| {
                // Box–Muller: a standard normal from two uniforms
                let (u1, u2): (f64, f64) = (rng.random_range(1e-12..1.0), rng.random());
                let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
                (mu[k] + sigma[k] * z).clamp(-1.0, 1.0)
            });
            let r = mean(batch(env, &theta, 0..a.episodes)?.iter().map(|e| e.ret));
            scored.push((theta, r));
        }
        scored.sort_by(|x, y| y.1.total_cmp(&x.1));
        if scored[0].1 > best.1 {
            best = scored[0];
        }
        let elite = &scored[..a.elite];
        for k in 0..DIM {
            mu[k] = mean(elite.iter().map(|e| e.0[k]));
            let var = mean(elite.iter().map(|e| (e.0[k] - mu[k]).powi(2)));
            sigma[k] = var.sqrt().max(0.02);
        }
        println!(
            "iter {it}: best {:.1}, elite mean {:.1}, best so far {:.1}",
            scored[0].1,
            mean(elite.iter().map(|e| e.1)),
            best.1
        );
        history.push((scored[0].1, best.1));
    }
    Ok(Search {
        best,
        prior_return: prior_train,
        history,
    })
}

/// Mean paired difference of the returns and its 95 % half-width (Student's t).
fn paired(found: &[Outcome], prior: &[Outcome]) -> (f64, f64) {
    let diffs: Vec<f64> = found
        .iter()
        .zip(prior)
        .map(|(f, p)| f.ret - p.ret)
        .collect();
    let d = mean(diffs.iter().copied());
    let sd = (diffs.iter().map(|x| (x - d).powi(2)).sum::<f64>()
        / (diffs.len() as f64 - 1.0).max(1.0))
    .sqrt();
    (d, t975(diffs.len() - 1) * sd / (diffs.len() as f64).sqrt())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a = parse()?;
    let mut env = JumpEnv::new(settings(&a)?)?;
    let Search {
        best,
        prior_return: prior_train,
        history,
    } = search(&mut env, &a)?;
    let seeds = a.eval_seed..a.eval_seed + a.eval;
    let prior = batch(&mut env, &[0.0; DIM], seeds.clone())?;
    let found = batch(&mut env, &best.0, seeds.clone())?;
    let (d, half) = paired(&found, &prior);
    println!("unseen seeds {}..{}:", seeds.start, seeds.end);
    println!("  {}", summary("prior", &prior));
    println!("  {}", summary("searched", &found));
    println!(
        "  paired return difference {d:.1} ± {half:.1} (95 %), θ = {:?}",
        best.0.map(|x| (x * 1000.0).round() / 1000.0)
    );
    println!("  return per term, mean per episode: prior -> searched (difference)");
    let term_mean =
        |o: &[Outcome], k: &str| mean(o.iter().map(|e| e.terms.get(k).copied().unwrap_or(0.0)));
    let mut terms = serde_json::Map::new();
    for k in prior[0].terms.keys() {
        let (p, f) = (term_mean(&prior, k), term_mean(&found, k));
        println!("    {k:<28} {p:9.2} -> {f:9.2} ({:+.2})", f - p);
        terms.insert((*k).into(), serde_json::json!([p, f]));
    }
    if let Some(path) = a.out {
        let json = serde_json::json!({
            "command": std::env::args().collect::<Vec<_>>().join(" "),
            "task": a.task.name(),
            "bound": a.bound,
            "stance_bound_scale": a.stance_scale,
            "theta": best.0,
            "search_seeds": [0, a.episodes],
            "search_return_prior": prior_train,
            "search_return_best": best.1,
            "history_best_of_iteration_and_so_far": history,
            "eval_seeds": [seeds.start, seeds.end],
            "eval_return_prior": mean(prior.iter().map(|e| e.ret)),
            "eval_return_searched": mean(found.iter().map(|e| e.ret)),
            "eval_effort_searched": mean(found.iter().map(|e| e.effort)),
            "paired_difference": d,
            "paired_half_width_95": half,
            "terms_prior_searched": terms,
            "prior": summary("prior", &prior),
            "searched": summary("searched", &found),
        });
        std::fs::write(&path, serde_json::to_string_pretty(&json)? + "\n")?;
        println!("wrote {path}");
    }
    Ok(())
}

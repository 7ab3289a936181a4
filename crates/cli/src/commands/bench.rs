//! `lunar-leap bench throughput`: control steps per second of the plane task (one environment
//! on one thread; a batch on every core) and end-to-end training steps per second of the
//! learners on their recipes (SAC v1 as the 3M-DRL headline, the same on 16 batched
//! environments with 4 updates per round, PPO as `ppo-plane.toml`), all
//! measured in the same process so that the ratios mean something on any machine.
//!
//! The recipes are read from `assets/train/` (run from the repository root). Training is timed
//! after its warm-up (SAC: from `learning_starts` on, where every step takes a gradient step)
//! and without evaluations, which `eval_every` would add on top.

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use lunar_env::{Env, JumpEnv, VecEnv};
use lunar_rl::{PpoRunner, TrainConfig, Trainer};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `lunar-leap bench` subcommands.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Environment and training throughput (steps per second), one run, ratios.
    Throughput(ThroughputArgs),
}

/// `lunar-leap bench throughput` arguments.
#[derive(Debug, Args)]
pub struct ThroughputArgs {
    /// Control steps per environment in the environment measurements.
    #[arg(long, default_value_t = 2000)]
    pub env_steps: usize,
    /// The environment measurements alternate single and batched this many times; the rates
    /// are their medians, the ratio the median of each back-to-back pair's (a shared host's
    /// speed drifts between measurements).
    #[arg(long, default_value_t = 5)]
    pub repeats: usize,
    /// Environments of the batched measurement.
    #[arg(long, default_value_t = 16)]
    pub num_envs: usize,
    /// SAC steps timed after its warm-up.
    #[arg(long, default_value_t = 1000)]
    pub sac_steps: u64,
    /// Environments of the batched SAC measurement.
    #[arg(long, default_value_t = 16)]
    pub sac_num_envs: usize,
    /// Gradient steps per round of the batched SAC measurement (update-to-data ratio
    /// sac_updates / sac_num_envs).
    #[arg(long, default_value_t = 4)]
    pub sac_updates: u32,
    /// PPO iterations timed.
    #[arg(long, default_value_t = 10)]
    pub ppo_iterations: u64,
    /// The SAC recipe (its plane task is timed).
    #[arg(long, default_value = "assets/train/3m-drl.toml")]
    pub sac_config: PathBuf,
    /// The PPO recipe.
    #[arg(long, default_value = "assets/train/ppo-plane.toml")]
    pub ppo_config: PathBuf,
    /// Print JSON only.
    #[arg(long)]
    pub json: bool,
    /// Also write the JSON to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// One measurement.
#[derive(Debug, Serialize)]
struct Row {
    name: &'static str,
    what: String,
    threads: usize,
    steps: u64,
    seconds: f64,
    steps_per_second: f64,
}

#[derive(Debug, Serialize)]
struct Report {
    cores: usize,
    rows: Vec<Row>,
    /// Batched environments / one environment: the median of the back-to-back pairs' ratios
    /// (robust to the machine's speed drifting between measurements).
    batched_over_single: f64,
    /// The smallest and largest pair ratio.
    batched_over_single_range: [f64; 2],
    /// PPO end to end / SAC v1 end to end.
    ppo_over_sac: f64,
    /// SAC v1 on batched environments / SAC v1 as the recipe.
    sac_batched_over_sac: f64,
}

/// Run the `bench` subcommand.
pub fn run(cmd: BenchCommand) -> Result<()> {
    match cmd {
        BenchCommand::Throughput(args) => throughput(&args),
    }
}

fn load(path: &Path) -> Result<TrainConfig> {
    TrainConfig::load(path).with_context(|| {
        format!(
            "cannot load {} (run from the repository root)",
            path.display()
        )
    })
}

fn plane_envs(cfg: &TrainConfig, n: usize) -> Result<Vec<Box<dyn Env>>> {
    let settings = lunar_tasks::jump_settings(cfg, lunar_env::Task::Plane, None)?;
    (0..n)
        .map(|_| Ok(Box::new(JumpEnv::new(settings.clone())?) as Box<dyn Env>))
        .collect()
}

/// `n` environments stepped `steps` times with zero residuals (the prior alone) on a pool of
/// `threads` threads.
fn env_rate(cfg: &TrainConfig, n: usize, steps: usize, threads: usize) -> Result<Row> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let mut batch = VecEnv::new(plane_envs(cfg, n)?, 0)?;
    let actions = vec![0.0f32; n * batch.act_dim()];
    let seconds = pool.install(|| -> Result<f64> {
        batch.reset()?;
        let t = Instant::now();
        for _ in 0..steps {
            batch.step(&actions)?;
        }
        Ok(t.elapsed().as_secs_f64())
    })?;
    let total = (n * steps) as u64;
    Ok(Row {
        name: if n == 1 { "env_single" } else { "env_batched" },
        what: format!("plane task, {n} env(s), control steps (20 ms over 1 ms physics)"),
        threads,
        steps: total,
        seconds,
        steps_per_second: total as f64 / seconds,
    })
}

/// SAC v1 on the recipe's plane task, `num_envs` environments and `updates` gradient steps
/// per round (the recipe: 1 and its own `updates_per_step`).
fn sac_rate(path: &Path, steps: u64, batch: Option<(usize, u32)>) -> Result<Row> {
    let mut cfg = load(path)?;
    if let Some((n, u)) = batch {
        cfg.num_envs = n;
        cfg.updates_per_step = u;
    }
    cfg.task = "plane".into();
    cfg.eval_every = 0;
    cfg.keep_best = false;
    cfg.keep_best_per_task = false;
    cfg.learning_starts = cfg.batch_size as u64;
    cfg.actor_starts = 0;
    cfg.total_steps = cfg.learning_starts + steps;
    // the buffer holds what the timed steps fill (sampling touches only that part; the
    // recipe's 1.5e6 would allocate ~0.7 GB for nothing)
    cfg.buffer_size = cfg.buffer_size.min(cfg.total_steps as usize);
    let factory = lunar_tasks::factory(&cfg, None)?;
    let mut tr = Trainer::new(&cfg, factory.as_ref())?;
    while tr.step < cfg.learning_starts {
        tr.step_once()?;
    }
    let (start, t) = (tr.step, Instant::now());
    while tr.step < cfg.total_steps {
        tr.step_once()?;
    }
    let seconds = t.elapsed().as_secs_f64();
    let steps = tr.step - start; // whole rounds of num_envs
    Ok(Row {
        name: if batch.is_some() {
            "sac_v1_batched"
        } else {
            "sac_v1_recipe"
        },
        what: format!(
            "SAC v1, {} (plane), {} env(s), {} update(s) per round, one actor step per {}",
            path.display(),
            cfg.num_envs,
            cfg.updates_per_step,
            cfg.actor_every
        ),
        threads: 1,
        steps,
        seconds,
        steps_per_second: steps as f64 / seconds,
    })
}

fn ppo_rate(path: &Path, iterations: u64) -> Result<Row> {
    let mut cfg = load(path)?;
    cfg.eval_every = 0;
    let factory = lunar_tasks::factory(&cfg, None)?;
    let mut run = PpoRunner::new(&cfg, factory.as_ref())?;
    run.iterate()?; // warm-up: first products, first resets
    let (start, t) = (run.step, Instant::now());
    for _ in 0..iterations {
        run.iterate()?;
    }
    let seconds = t.elapsed().as_secs_f64();
    let steps = run.step - start;
    Ok(Row {
        name: "ppo_recipe",
        what: format!(
            "PPO, {} ({}), {} envs × {} steps per rollout, {} epochs × {} minibatches",
            path.display(),
            cfg.task,
            cfg.num_envs,
            cfg.ppo.rollout_steps,
            cfg.ppo.epochs,
            cfg.ppo.minibatches
        ),
        threads: rayon::current_num_threads(),
        steps,
        seconds,
        steps_per_second: steps as f64 / seconds,
    })
}

/// The row of median rate among `rows` (at least one), labelled with how many were taken.
fn median(mut rows: Vec<Row>) -> Row {
    rows.sort_by(|a, b| a.steps_per_second.total_cmp(&b.steps_per_second));
    let n = rows.len();
    let mut m = rows.swap_remove(n / 2);
    m.what = format!("{}; median of {n}", m.what);
    m
}

fn throughput(args: &ThroughputArgs) -> Result<()> {
    let counts = [
        ("--env-steps", args.env_steps as u64),
        ("--repeats", args.repeats as u64),
        ("--num-envs", args.num_envs as u64),
        ("--sac-steps", args.sac_steps),
        ("--sac-num-envs", args.sac_num_envs as u64),
        ("--sac-updates", args.sac_updates as u64),
        ("--ppo-iterations", args.ppo_iterations),
    ];
    if let Some((flag, _)) = counts.iter().find(|(_, n)| *n == 0) {
        bail!("{flag} must be > 0");
    }
    let cores = rayon::current_num_threads();
    let ppo_cfg = load(&args.ppo_config)?;
    let (mut singles, mut batches, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..args.repeats {
        let s = env_rate(&ppo_cfg, 1, args.env_steps, 1)?;
        let b = env_rate(&ppo_cfg, args.num_envs, args.env_steps, cores)?;
        ratios.push(b.steps_per_second / s.steps_per_second);
        singles.push(s);
        batches.push(b);
    }
    ratios.sort_by(f64::total_cmp);
    let (single, batched) = (median(singles), median(batches));
    let sac = sac_rate(&args.sac_config, args.sac_steps, None)?;
    let sac_n = sac_rate(
        &args.sac_config,
        args.sac_steps,
        Some((args.sac_num_envs, args.sac_updates)),
    )?;
    let ppo = ppo_rate(&args.ppo_config, args.ppo_iterations)?;
    let report = Report {
        cores,
        batched_over_single: ratios[ratios.len() / 2],
        batched_over_single_range: [ratios[0], ratios[ratios.len() - 1]],
        ppo_over_sac: ppo.steps_per_second / sac.steps_per_second,
        sac_batched_over_sac: sac_n.steps_per_second / sac.steps_per_second,
        rows: vec![single, batched, sac, sac_n, ppo],
    };
    let json = serde_json::to_string_pretty(&report)?;
    if let Some(p) = &args.out {
        if let Some(d) = p.parent() {
            std::fs::create_dir_all(d)?;
        }
        std::fs::write(p, &json).with_context(|| format!("cannot write {}", p.display()))?;
    }
    if args.json {
        println!("{json}");
        return Ok(());
    }
    println!("| measurement | threads | steps | s | steps/s |");
    println!("|---|---|---|---|---|");
    for r in &report.rows {
        println!(
            "| {} ({}) | {} | {} | {:.2} | {:.0} |",
            r.name, r.what, r.threads, r.steps, r.seconds, r.steps_per_second
        );
    }
    println!(
        "\nbatched / single: {:.2}× (pairs {:.2}–{:.2}×)   SAC v1 batched / recipe: {:.2}×   \
         PPO / SAC v1: {:.1}×   ({cores} threads)",
        report.batched_over_single,
        report.batched_over_single_range[0],
        report.batched_over_single_range[1],
        report.sac_batched_over_sac,
        report.ppo_over_sac
    );
    Ok(())
}

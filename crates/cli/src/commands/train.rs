//! `lunar-leap train`: SAC (v1 as the paper, or v2) on a task, with CSV logs, atomic
//! checkpoints, bit-identical reruns and resume (see `lunar_rl::train`).
//!
//! Tasks: `pendulum` (Gymnasium's Pendulum-v1, the learner's known-answer task), `plane` and
//! `platform` (the A1 jump tasks, `lunar_env::JumpEnv` with the MPTG prior and the SAC
//! residual, eq. 8), and `both`: multitask experience sharing (Algorithm 2) over plane and
//! platform, one policy per task, one shared buffer, switching every R episodes.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use lunar_rl::{Algo, Progress, TrainConfig};
pub use lunar_tasks::{DEFAULT_CONFIG, TASKS};
use lunar_tasks::{factory, keep_main_points};
use serde::Serialize;

/// `--task` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TaskArg {
    /// The A1 jumping continuously on flat ground.
    Plane,
    /// The A1 jumping onto a box and off again.
    Platform,
    /// Plane and platform with multitask experience sharing (Algorithm 2).
    Both,
    /// Gymnasium Pendulum-v1 (the learner's known-answer task).
    Pendulum,
}

impl TaskArg {
    fn name(self) -> &'static str {
        match self {
            TaskArg::Plane => "plane",
            TaskArg::Platform => "platform",
            TaskArg::Both => "both",
            TaskArg::Pendulum => "pendulum",
        }
    }
}

/// `--algo` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AlgoArg {
    /// The paper's SAC: V, target V, Q0, Q1, fixed α.
    V1,
    /// Twin target Qs, automatic α.
    V2,
    /// PPO on `num_envs` batched environments (the config's `[ppo]` table).
    Ppo,
}

/// `lunar-leap train` arguments.
#[derive(Debug, Args)]
pub struct TrainArgs {
    /// Training configuration (TOML, see assets/train/default.toml). Default: that file; on
    /// --resume: the run's own config.toml.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Task (overrides the config's `task`).
    #[arg(long, value_enum)]
    pub task: Option<TaskArg>,
    /// Learner (overrides the config's `algo`): SAC v1 / v2, or PPO.
    #[arg(long, value_enum)]
    pub algo: Option<AlgoArg>,
    /// Master seed (overrides the config's `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Environment steps of the run (overrides `total_steps`; on --resume the new total).
    #[arg(long)]
    pub steps: Option<u64>,
    /// Run directory (config.toml, log.csv, timing.csv, checkpoint.bin).
    /// Default: runs/TASK-ALGO-seedN.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Continue the run in --out from its checkpoint.
    #[arg(long)]
    pub resume: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// MPTG main points (TOML) for the jump tasks, instead of the defaults (overrides the
    /// config's `main_points`; kept in the run's config for eval and resume).
    #[arg(long)]
    pub main_points: Option<PathBuf>,
    /// MPTG main points (TOML) for the platform task alone (overrides the config's
    /// `platform_main_points`; with `--task both` each task runs on its own prior).
    #[arg(long)]
    pub platform_main_points: Option<PathBuf>,
    /// PPO: start the learner from this run directory's checkpoint (overrides the config's
    /// `init_from`, a curriculum step; kept in the run's config).
    #[arg(long)]
    pub init_from: Option<PathBuf>,
}

/// The configuration: file (or default / the run's own on resume), then flag overrides.
pub fn resolve_config(args: &TrainArgs) -> Result<(TrainConfig, PathBuf)> {
    let (text, origin) = match (&args.config, &args.out, args.resume) {
        (Some(p), _, _) => (
            std::fs::read_to_string(p)
                .with_context(|| format!("cannot read config {}", p.display()))?,
            p.display().to_string(),
        ),
        (None, Some(out), true) => {
            let p = out.join("config.toml");
            let t = std::fs::read_to_string(&p).with_context(|| {
                format!(
                    "cannot resume: {} has no config.toml (not a run directory?)",
                    out.display()
                )
            })?;
            (t, p.display().to_string())
        }
        _ => (
            DEFAULT_CONFIG.to_string(),
            "assets/train/default.toml".to_string(),
        ),
    };
    let mut cfg: TrainConfig =
        toml::from_str(&text).map_err(|e| anyhow::anyhow!("cannot parse config {origin}: {e}"))?;
    if let Some(t) = args.task {
        cfg.task = t.name().to_string();
    }
    if let Some(a) = args.algo {
        cfg.algo = match a {
            AlgoArg::V1 => Algo::V1,
            AlgoArg::V2 => Algo::V2,
            AlgoArg::Ppo => Algo::Ppo,
        };
    }
    if let Some(s) = args.seed {
        cfg.seed = s;
    }
    if let Some(n) = args.steps {
        cfg.total_steps = n;
    }
    if let Some(p) = &args.main_points {
        cfg.main_points = Some(p.display().to_string());
    }
    if let Some(p) = &args.platform_main_points {
        cfg.platform_main_points = Some(p.display().to_string());
    }
    if let Some(p) = &args.init_from {
        cfg.init_from = Some(p.display().to_string());
    }
    cfg.validate().with_context(|| format!("config {origin}"))?;
    if !TASKS.contains(&cfg.task.as_str()) {
        bail!(
            "config {origin}: invalid config value `task`: unknown task `{}` (expected one of {})",
            cfg.task,
            TASKS.join(", ")
        );
    }
    let out = match &args.out {
        Some(p) => p.clone(),
        None if args.resume => bail!("--resume needs --out (the run directory)"),
        None => {
            let algo = match cfg.algo {
                Algo::V1 => "v1",
                Algo::V2 => "v2",
                Algo::Ppo => "ppo",
            };
            PathBuf::from(format!("runs/{}-{algo}-seed{}", cfg.task, cfg.seed))
        }
    };
    Ok((cfg, out))
}

#[derive(Debug, Serialize)]
struct Summary<'a> {
    run: String,
    task: &'a str,
    steps: u64,
    episodes: u64,
    updates: u64,
    wall_seconds: f64,
    steps_per_second: f64,
    last_eval_return: Vec<Option<f64>>,
}

fn progress_bar(total: u64, start: u64, quiet: bool) -> ProgressBar {
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(total)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} steps ({eta} left) {msg}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_position(start);
    bar
}

fn progress_message(p: &Progress) -> String {
    let mut m = format!("{:.0} steps/s | task {}", p.sps, p.task_name);
    if let Some(r) = p.last_episode_return {
        m.push_str(&format!(" | return {r:.1}"));
    }
    if let Some(r) = p.last_eval_return {
        m.push_str(&format!(" | eval {r:.1}"));
    }
    for (k, v) in p
        .info
        .iter()
        .filter(|(k, _)| matches!(*k, "stage" | "jumps"))
    {
        m.push_str(&format!(" | {k} {v}"));
    }
    m
}

/// Run `lunar-leap train`.
pub fn run(args: TrainArgs) -> Result<()> {
    let (cfg, out) = resolve_config(&args)?;
    // a fresh run (the learner refuses one over a checkpoint or policy) reads the files its
    // config names and keeps copies; a resumed one reads its copies
    let fresh = !args.resume
        && !out.join(lunar_rl::train::CHECKPOINT_FILE).exists()
        && !out.join(lunar_rl::POLICY_FILE).exists();
    let factory = factory(&cfg, (!fresh).then_some(out.as_path()))?;
    if fresh {
        keep_main_points(&cfg, &out)?;
    }
    let bar = progress_bar(cfg.total_steps, 0, args.quiet);
    let mut on_progress = |p: &Progress| {
        bar.set_position(p.step);
        bar.set_message(progress_message(p));
    };
    let summary = lunar_rl::train(&cfg, factory.as_ref(), &out, args.resume, &mut on_progress)
        .with_context(|| format!("training run {}", out.display()))?;
    bar.finish_and_clear();
    let s = Summary {
        run: out.display().to_string(),
        task: &cfg.task,
        steps: summary.steps,
        episodes: summary.episodes,
        updates: summary.updates,
        wall_seconds: summary.wall_seconds,
        steps_per_second: (summary.steps - summary.start_step) as f64
            / summary.wall_seconds.max(1e-9),
        last_eval_return: summary.last_eval_return,
    };
    println!("{}", serde_json::to_string_pretty(&s)?);
    Ok(())
}

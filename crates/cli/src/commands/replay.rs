//! `lunar-leap replay (--run DIR [--best] | --main-points FILE) --task plane|platform
//! [--episode K] [--jumps N] [--fps F] [--ghost mptg | --ghost-main-points FILE]
//! --out replay.html`: one self-contained HTML page that plays the episode in 3D from
//! `file://` (three.js inlined, no network).
//!
//! The rollout is `render`'s ([`crate::commands::render::record`]: the task built as `eval`
//! builds it, eval's episode `K` = seed 2^40 + K), until `--jumps` jumps, a fall or the time
//! limit. The page holds `--fps` frames per second of it: the configuration, the stage,
//! the contact points and forces ([`crate::replay::scene`]). A ghost is a second
//! rollout of the same episode on the same clock: MPTG alone on the same settings
//! (`--ghost mptg`) or with other main points. Prints a JSON summary (bytes, frames, ending).
//! Refuses to write into committed results unless `--overwrite`.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use lunar_env::{JumpEnv, Task};
use lunar_model::{BaseKind, Model};
use lunar_rl::evaluate::EVAL_SEED_BASE;
use serde::Serialize;

use crate::commands::common::A1_URDF;
use crate::commands::eval::EVAL_JUMPS;
use crate::commands::render::{Recorded, Source, record};
use crate::commands::rollout::TaskArg;
use crate::replay::page::{bundle_hash, html};
use crate::replay::scene::{BoxView, ReplayScene, TerrainView, Track, bodies, track};

/// Contact-force arrow length for the robot's weight (m).
const ARROW_PER_WEIGHT_M: f64 = 0.5;

/// `--ghost` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum GhostArg {
    /// MPTG alone (zero residual) on the same settings and episode.
    Mptg,
}

/// `lunar-leap replay` arguments.
#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// A run directory written by `lunar-leap train`: its trained policy and config.
    #[arg(long, required_unless_present = "main_points")]
    pub run: Option<PathBuf>,
    /// With --run: the run's best evaluation policy (`policy_best.safetensors`).
    #[arg(long, requires = "run")]
    pub best: bool,
    /// Main points (TOML, the `assets/mptg/` format): MPTG alone with them on the task's
    /// defaults, or with --run the run's policy on them.
    #[arg(long)]
    pub main_points: Option<PathBuf>,
    /// Which task.
    #[arg(long, value_enum)]
    pub task: TaskArg,
    /// Evaluation episode K (seed 2^40 + K, as `eval`'s K-th episode).
    #[arg(long, default_value_t = 0)]
    pub episode: u64,
    /// Stop after this many jumps.
    #[arg(long, default_value_t = EVAL_JUMPS)]
    pub jumps: usize,
    /// Frames per second of episode time kept in the page (the control rate at most).
    #[arg(long, default_value_t = 25.0)]
    pub fps: f64,
    /// A ghost beside the rollout: `mptg`, MPTG alone on the same settings.
    #[arg(long, value_enum, conflicts_with = "ghost_main_points")]
    pub ghost: Option<GhostArg>,
    /// A ghost beside the rollout: MPTG alone with these main points (same settings).
    #[arg(long)]
    pub ghost_main_points: Option<PathBuf>,
    /// The HTML file to write (refused inside committed results unless --overwrite).
    #[arg(long)]
    pub out: PathBuf,
    /// Allow writing a committed (git-tracked) file or into a directory holding them.
    #[arg(long)]
    pub overwrite: bool,
}

/// What `replay` prints.
#[derive(Debug, Serialize)]
struct Report {
    out: String,
    bytes: usize,
    task: String,
    policy: String,
    seed: u64,
    frames: usize,
    fps: f64,
    episode_end_s: f64,
    ending: String,
    jumps: usize,
    ghost: Option<GhostReport>,
    /// The inlined bundle's source hash (its header).
    bundle: String,
}

#[derive(Debug, Serialize)]
struct GhostReport {
    policy: String,
    frames: usize,
    ending: String,
    jumps: usize,
}

/// Control steps per kept frame for `fps` frames per second.
fn stride(fps: f64, control_dt: f64) -> Result<usize> {
    if !(fps.is_finite() && fps > 0.0) {
        bail!("--fps {fps} must be finite and > 0");
    }
    Ok(((1.0 / (fps * control_dt)).round() as usize).max(1))
}

/// One recorded rollout of the episode.
fn rollout(src: &Source, args: &ReplayArgs, task: Task) -> Result<Recorded> {
    let seed = EVAL_SEED_BASE + args.episode;
    record(src, task, seed, args.jumps, |_: &JumpEnv| false)
}

/// The ghost's source, if one is asked for: the same run or defaults, zero residual.
fn ghost_source<'a>(args: &'a ReplayArgs) -> Option<Source<'a>> {
    let main_points = match (&args.ghost, &args.ghost_main_points) {
        (None, None) => return None,
        (_, Some(p)) => Some(p.as_path()),
        (Some(GhostArg::Mptg), None) => args.main_points.as_deref(),
    };
    Some(Source {
        run: args.run.as_deref(),
        best: args.best,
        settings: None,
        main_points,
        mptg_only: true,
    })
}

/// Run `lunar-leap replay`.
pub fn run(args: ReplayArgs) -> Result<()> {
    let task = match args.task {
        TaskArg::Plane => Task::Plane,
        TaskArg::Platform => Task::Platform,
    };
    crate::commands::common::refuse_tracked_file(&args.out, args.overwrite)?;
    let src = Source {
        run: args.run.as_deref(),
        best: args.best,
        settings: None,
        main_points: args.main_points.as_deref(),
        mptg_only: false,
    };
    let main = rollout(&src, &args, task)?;
    let ghost = ghost_source(&args)
        .map(|g| rollout(&g, &args, task))
        .transpose()?;
    let step = stride(args.fps, main.env.settings().control_dt)?;
    let model = main.env.world().model();
    let visuals = Model::from_urdf_str(A1_URDF, BaseKind::Floating)
        .context("bundled A1 URDF")?
        .visuals;
    let mut rollouts = vec![track(&main.frames, step, main.who.clone())];
    if let Some(g) = &ghost {
        rollouts.push(track(&g.frames, step, g.who.clone()));
    }
    let terrain = &main.env.world().settings().terrain;
    let mass: f64 = model.bodies.iter().map(|b| b.inertia.mass).sum();
    let weight = mass * model.gravity.norm();
    let scene = ReplayScene {
        title: format!(
            "{}, {} task, episode {} (seed 2^40 + {})",
            main.who,
            task.name(),
            args.episode,
            args.episode
        ),
        nq: model.nq,
        stages: ["take-off", "flight", "landing", "recovery"],
        bodies: bodies(model, &visuals),
        terrain: TerrainView {
            ground: terrain.ground,
            boxes: terrain
                .boxes
                .iter()
                .map(|b| BoxView {
                    center: b.center,
                    size: b.size,
                })
                .collect(),
        },
        max_contacts: rollouts
            .iter()
            .flat_map(|r| r.contacts.iter().map(|c| c.len() / 6))
            .max()
            .unwrap_or(0),
        force_scale_m_per_n: ARROW_PER_WEIGHT_M / weight.max(f64::MIN_POSITIVE),
        rollouts,
    };
    let page = html(&scene)?;
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        crate::commands::common::create_dir(dir)?;
    }
    std::fs::write(&args.out, &page)
        .with_context(|| format!("cannot write {}", args.out.display()))?;
    let summary = |r: &Recorded, t: &Track| (r.ending.name().to_string(), t.t.len());
    let (ending, frames) = summary(&main, &scene.rollouts[0]);
    let report = Report {
        out: args.out.display().to_string(),
        bytes: page.len(),
        task: task.name().into(),
        policy: main.who.clone(),
        seed: EVAL_SEED_BASE + args.episode,
        frames,
        fps: 1.0 / (step as f64 * main.env.settings().control_dt),
        episode_end_s: main.frames.last().map_or(0.0, |f| f.t),
        ending,
        jumps: main.env.tracker().jumps().len(),
        ghost: ghost.as_ref().map(|g| GhostReport {
            policy: g.who.clone(),
            frames: scene.rollouts[1].t.len(),
            ending: g.ending.name().into(),
            jumps: g.env.tracker().jumps().len(),
        }),
        bundle: bundle_hash().unwrap_or("none").to_string(),
    };
    println!("{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}

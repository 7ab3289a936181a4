//! `lunar-leap render (--run DIR [--best] | --policy mptg) --task plane|platform
//! [--times t1,t2,...] --out FILE.png [--seed S]`: motion snapshots (3M-DRL Figs. 6, 9, 12, 14).
//!
//! One episode through the learner's episode loop (`lunar_rl::run_episode`, as `eval`), on the
//! task's settings exactly as `eval` builds them (`--run`: the run's config through
//! `train::jump_settings`, time limit long enough for `eval`'s default jumps; `--policy mptg`:
//! the task's defaults, zero residual), seed `--seed` (default: `eval`'s first episode). The
//! robot's collision primitives at each moment are drawn from the side (x–z, looking along
//! +y), overlaid on one world-scale strip with the ground, the terrain boxes, the trunk's path
//! and each pose's time under it. Prints a JSON summary (image size, each snapshot's time,
//! lowest point and trunk position).
//!
//! Default moments (no `--times`): for each of the first two jumps the squat (the prior
//! passes main point 2), the rise (halfway from liftoff to apex), the apex, the descent
//! (halfway from apex to touchdown) and the touchdown; see
//! [`crate::render::times::default_moments`].

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use lunar_dynamics::{Data, forward_kinematics_placements};
use lunar_env::{JumpEnv, JumpSettings, Task, time_for_jumps};
use lunar_rl::evaluate::{EVAL_MAX_STEPS, EVAL_SEED_BASE};
use lunar_rl::{Policy, load_policy, load_policy_from, run_episode};
use serde::Serialize;

use crate::commands::eval::{EVAL_JUMPS, check_sizes, jump_tasks};
use crate::commands::rollout::TaskArg;
use crate::render::project::{lowest_z, robot_outlines, terrain_box_outline};
use crate::render::strip::{Scene, Snapshot, StripStyle, draw_strip};
use crate::render::times::{
    CROWD_GAP, DEFAULT_JUMPS, Ending, Moment, default_moments, drop_crowded, parse_times, pick,
};

/// Path components of a run directory kept in a strip's title and its JSON `policy`.
const TITLE_PATH_PARTS: usize = 3;

/// `--policy` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RenderPolicy {
    /// The MPTG prior alone (zero residual).
    Mptg,
}

/// `lunar-leap render` arguments.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// A run directory written by `lunar-leap train`: its trained policy and config.
    #[arg(long, required_unless_present = "policy", conflicts_with = "policy")]
    pub run: Option<PathBuf>,
    /// `mptg`: the prior alone on the task's default settings.
    #[arg(long, value_enum)]
    pub policy: Option<RenderPolicy>,
    /// With --run: the run's best evaluation policy (`policy_best.safetensors`).
    #[arg(long)]
    pub best: bool,
    /// Which task.
    #[arg(long, value_enum)]
    pub task: TaskArg,
    /// Episode times (s) to draw, increasing: `t1,t2,...`. Default: squat, rise, apex,
    /// descent and touchdown of each of the first two jumps.
    #[arg(long, allow_hyphen_values = true)]
    pub times: Option<String>,
    /// The PNG file to write (refused inside committed results unless --overwrite).
    #[arg(long)]
    pub out: PathBuf,
    /// Allow writing a committed (git-tracked) file or into a directory holding them.
    #[arg(long)]
    pub overwrite: bool,
    /// Episode seed (reset noise). Default 2^40, `eval`'s first episode.
    #[arg(long, default_value_t = EVAL_SEED_BASE)]
    pub seed: u64,
    /// With --policy mptg: task settings (TOML, `lunar_env::JumpSettings`) merged onto the
    /// task's defaults, as `rollout --settings`.
    #[arg(long, conflicts_with = "run")]
    pub settings: Option<PathBuf>,
    /// Image width (px); the height follows at equal aspect.
    #[arg(long, default_value_t = StripStyle::default().width)]
    pub width: u32,
}

/// One snapshot in the printed summary.
#[derive(Debug, Clone, Serialize)]
struct SnapshotReport {
    /// Episode time of the frame drawn (s).
    t: f64,
    /// Its label.
    label: String,
    /// Lowest z of any collision outline (m).
    lowest_z_m: f64,
    /// Trunk origin (x, z) (m).
    trunk_xz_m: [f64; 2],
}

/// What `render` prints.
#[derive(Debug, Clone, Serialize)]
struct Report {
    out: String,
    task: String,
    policy: String,
    seed: u64,
    width_px: u32,
    height_px: u32,
    /// Episode time of the last frame simulated (s), and why it stopped.
    episode_end_s: f64,
    ending: String,
    snapshots: Vec<SnapshotReport>,
}

/// One observed control step of the rollout.
struct Frame {
    /// Episode time (s).
    t: f64,
    /// Prior clock time τ (s).
    tau: f64,
    /// Configuration (nq).
    q: Vec<f64>,
}

/// The acting policy: a trained run's task `k`, or zero (MPTG alone).
enum Actor {
    Run(Box<Policy>, usize),
    Zero,
}

/// The task's settings, actor and a label for the title.
fn setup(args: &RenderArgs, task: Task) -> Result<(JumpSettings, Actor, String)> {
    let Some(run) = &args.run else {
        if args.best {
            bail!("--best picks a run's best policy: it needs --run, not --policy mptg");
        }
        let settings = match &args.settings {
            Some(p) => {
                let text = std::fs::read_to_string(p)
                    .with_context(|| format!("cannot read {}", p.display()))?;
                JumpSettings::from_toml_str_for(&text, task, &format!("`{}`", p.display()))?
            }
            None => JumpSettings::for_task(task),
        };
        return Ok((settings, Actor::Zero, "MPTG alone".into()));
    };
    let policy = if args.best {
        let path = run.join(lunar_rl::BEST_POLICY_FILE);
        load_policy_from(&path).with_context(|| format!("best policy {}", path.display()))?
    } else {
        load_policy(run).with_context(|| format!("run {}", run.display()))?
    };
    let tasks = jump_tasks(&policy.config.task)?;
    if policy.num_tasks() != tasks.len().max(1) {
        bail!(
            "the checkpoint holds {} policies, task `{}` needs {}",
            policy.num_tasks(),
            policy.config.task,
            tasks.len().max(1)
        );
    }
    let Some(k) = tasks.iter().position(|&t| t == task) else {
        bail!(
            "run {} was trained on task `{}`, not `{}`",
            run.display(),
            policy.config.task,
            task.name()
        );
    };
    let settings = lunar_tasks::jump_settings(&policy.config, task, Some(run))?;
    let label = format!(
        "{} ({} policy, {} steps)",
        short_path(run),
        if args.best { "best" } else { "last" },
        policy.task_steps[k]
    );
    Ok((settings, Actor::Run(Box::new(policy), k), label))
}

/// At most the last [`TITLE_PATH_PARTS`] components of `path`, so that a title fits its strip
/// (`…/` marks the cut).
fn short_path(path: &Path) -> String {
    let parts: Vec<_> = path.components().collect();
    if parts.len() <= TITLE_PATH_PARTS {
        return path.display().to_string();
    }
    let tail: PathBuf = parts[parts.len() - TITLE_PATH_PARTS..].iter().collect();
    format!("…/{}", tail.display())
}

/// Runs the episode, recording every frame until `stop` (after a step) or its end.
fn rollout(
    env: &mut JumpEnv,
    actor: &mut Actor,
    seed: u64,
    mut stop: impl FnMut(&JumpEnv) -> bool,
) -> Result<(Vec<Frame>, Ending)> {
    let mut frames: Vec<Frame> = Vec::new();
    let (mut stopped, mut jumps_done) = (false, false);
    let mut act = |obs: &[f32], action: &mut [f32]| match actor {
        Actor::Run(p, k) => p.act(*k, obs, action),
        Actor::Zero => action.fill(0.0),
    };
    let end = run_episode(
        env,
        seed,
        EVAL_MAX_STEPS,
        &mut act,
        &mut |e: &JumpEnv, view| {
            frames.push(Frame {
                t: e.time(),
                tau: e.clock().tau(),
                q: e.world().q().as_slice().to_vec(),
            });
            if view.is_none() {
                return false;
            }
            stopped = stop(e);
            jumps_done = e.tracker().jumps().len() >= EVAL_JUMPS;
            stopped || jumps_done
        },
    )?;
    let ending = if end.terminated {
        Ending::Fall
    } else if stopped {
        Ending::Stopped
    } else if jumps_done {
        Ending::Jumps(EVAL_JUMPS)
    } else {
        Ending::Limit
    };
    Ok((frames, ending))
}

/// The entries of `v` at the indices `keep`.
fn kept<T>(v: Vec<T>, keep: &[usize]) -> Vec<T> {
    v.into_iter()
        .enumerate()
        .filter(|(i, _)| keep.contains(i))
        .map(|(_, x)| x)
        .collect()
}

/// `seed` as written in a title: `2^40 + k` near eval's seed base.
fn seed_name(seed: u64) -> String {
    match seed.checked_sub(EVAL_SEED_BASE) {
        Some(0) => "2^40".into(),
        Some(k) if k < 1 << 20 => format!("2^40 + {k}"),
        _ => seed.to_string(),
    }
}

/// The episode of a render: the env after it, its frames, how it ended, the moments to draw
/// and who acted.
struct Episode {
    env: JumpEnv,
    frames: Vec<Frame>,
    ending: Ending,
    moments: Vec<Moment>,
    who: String,
}

/// Builds the task as eval does, runs the episode until the last requested time (or the
/// default moments' jumps) and finds the moments.
fn simulate(args: &RenderArgs, task: Task, times: Option<&[f64]>) -> Result<Episode> {
    let (mut settings, mut actor, who) = setup(args, task)?;
    let probe = JumpEnv::new(settings.clone()).context("cannot build the task")?;
    if let Actor::Run(p, _) = &actor {
        check_sizes(&probe, p)?;
    }
    // as eval: long enough for its jumps, even with a touchdown clock holding each cycle
    settings.time_limit = settings
        .time_limit
        .max(time_for_jumps(EVAL_JUMPS, probe.mptg().period()));
    let points = settings.main_points.clone();
    let mut env = JumpEnv::new(settings).context("cannot build the task")?;
    let (frames, ending) = match times {
        Some(ts) => {
            let last = ts.last().copied().unwrap_or(0.0);
            rollout(&mut env, &mut actor, args.seed, |e| e.time() >= last)?
        }
        None => rollout(&mut env, &mut actor, args.seed, |e| {
            e.tracker().jumps().len() >= DEFAULT_JUMPS
        })?,
    };
    let frame_t: Vec<f64> = frames.iter().map(|f| f.t).collect();
    let moments = match times {
        Some(ts) => pick(&frame_t, ts, ending)?,
        None => {
            let tau: Vec<f64> = frames.iter().map(|f| f.tau).collect();
            default_moments(&frame_t, &tau, &points, env.tracker().jumps(), ending)?
        }
    };
    Ok(Episode {
        env,
        frames,
        ending,
        moments,
        who,
    })
}

/// The robot's outlines and summary at each moment, without the crowded fill-ins; and the
/// last frame drawn.
fn poses(ep: &Episode) -> Result<(Vec<Snapshot>, Vec<SnapshotReport>, usize)> {
    let model = ep.env.world().model();
    let mut data = Data::new(model);
    let mut snapshots = Vec::with_capacity(ep.moments.len());
    let mut reports = Vec::with_capacity(ep.moments.len());
    for m in &ep.moments {
        let f = &ep.frames[m.frame];
        forward_kinematics_placements(model, &mut data, &f.q)
            .context("forward kinematics of a recorded frame")?;
        let outlines = robot_outlines(model, &data);
        let trunk = data.world_from_body[0].translation;
        reports.push(SnapshotReport {
            t: f.t,
            label: m.label.join(" "),
            lowest_z_m: lowest_z(&outlines),
            trunk_xz_m: [trunk.x, trunk.z],
        });
        snapshots.push(Snapshot {
            outlines,
            trunk_y: trunk.y,
            label: m.label.clone(),
        });
    }
    let trunks: Vec<[f64; 2]> = reports.iter().map(|r| r.trunk_xz_m).collect();
    let keep = drop_crowded(&ep.moments, &trunks, CROWD_GAP);
    let last = keep.iter().map(|&i| ep.moments[i].frame).max().unwrap_or(0);
    Ok((kept(snapshots, &keep), kept(reports, &keep), last))
}

/// Run `lunar-leap render`.
pub fn run(args: RenderArgs) -> Result<()> {
    let task = match args.task {
        TaskArg::Plane => Task::Plane,
        TaskArg::Platform => Task::Platform,
    };
    let style = StripStyle {
        width: args.width,
        ..StripStyle::default()
    };
    style.validate()?;
    crate::commands::common::refuse_tracked_file(&args.out, args.overwrite)?;
    let times = args.times.as_deref().map(parse_times).transpose()?;
    let ep = simulate(&args, task, times.as_deref())?;
    let (snapshots, reports, last_frame) = poses(&ep)?;
    let terrain = &ep.env.world().settings().terrain;
    let scene = Scene {
        title: format!(
            "{}, {} task, seed {}: side view of the collision shapes",
            ep.who,
            task.name(),
            seed_name(args.seed)
        ),
        snapshots,
        ground: terrain.ground,
        boxes: terrain
            .boxes
            .iter()
            .map(|b| terrain_box_outline(b.center, b.size))
            .collect(),
        path: ep.frames[..=last_frame]
            .iter()
            .map(|f| [f.q[0], f.q[2]])
            .collect(),
    };
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        crate::commands::common::create_dir(dir)?;
    }
    let info = draw_strip(&args.out, &scene, &style)?;
    let report = Report {
        out: args.out.display().to_string(),
        task: task.name().into(),
        policy: ep.who.clone(),
        seed: args.seed,
        width_px: info.size.0,
        height_px: info.size.1,
        episode_end_s: ep.frames.last().map_or(0.0, |f| f.t),
        ending: ep.ending.name().into(),
        snapshots: reports,
    };
    println!("{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A long run path cut the strip's title at both ends (`…experiments/paper/…` off the
    /// image): the title keeps the path's last components.
    #[test]
    fn long_run_paths_are_cut_to_their_last_components_in_the_title() {
        assert_eq!(
            short_path(Path::new("results/3m-drl/seed1")),
            "results/3m-drl/seed1"
        );
        assert_eq!(
            short_path(Path::new(
                "/work/main/runs/experiments/paper/no-mptg/both/seed0"
            )),
            "…/no-mptg/both/seed0"
        );
    }
}

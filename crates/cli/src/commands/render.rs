//! `lunar-leap render (--run DIR [--best] | --policy mptg) --task plane|platform
//! [--times t1,t2,...] --out FILE.png [--seed S]`: motion snapshots (3M-DRL Figs. 6, 9, 12, 14).
//!
//! One episode through the learner's episode loop (`lunar_rl::run_episode`, as `eval`), on the
//! task's settings exactly as `eval` builds them (`--run`: the run's config through
//! `lunar_tasks::jump_settings`, time limit long enough for `eval`'s default jumps; `--policy mptg`:
//! the task's defaults, zero residual), seed `--seed` (default: `eval`'s first episode). The
//! robot's collision primitives at each moment are drawn from the side (x–z, looking along
//! +y), overlaid on one world-scale strip with the ground, the terrain boxes, the trunk's path
//! and each pose's time under it. Prints a JSON summary (image size, each snapshot's time,
//! lowest point and trunk position).
//!
//! `--gif`: an animated GIF of the same side view instead (`--gif-fps` frames per second of
//! episode time, played in real time, 720 px wide by default), one pose per frame from the
//! start to the last moment.
//!
//! Default moments (no `--times`): for each of the first two jumps the squat (the prior
//! passes main point 2), the rise (halfway from liftoff to apex), the apex, the descent
//! (halfway from apex to touchdown) and the touchdown; see
//! [`crate::render::times::default_moments`].

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use lunar_dynamics::{Data, forward_kinematics_placements};
use lunar_env::{JumpEnv, JumpSettings, Stage, Task, time_for_jumps};
use lunar_mptg::MainPoints;
use lunar_rl::evaluate::{EVAL_MAX_STEPS, EVAL_SEED_BASE};
use lunar_rl::{Policy, load_policy, load_policy_from, run_episode};
use serde::Serialize;

use crate::commands::eval::{EVAL_JUMPS, check_sizes, jump_tasks};
use crate::commands::rollout::TaskArg;
use crate::render::project::{lowest_z, robot_outlines, terrain_box_outline};
use crate::render::strip::{Scene, Snapshot, StripStyle, draw_animation, draw_strip};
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
    /// Image width (px; default 2400, or 720 with --gif); the height follows at equal aspect.
    #[arg(long)]
    pub width: Option<u32>,
    /// Write an animated GIF (to --out) of the side view instead: every frame from the start
    /// to the last moment (`--times`' last, or the default moments' last), one pose each.
    #[arg(long)]
    pub gif: bool,
    /// With --gif: frames per second of episode time (played in real time).
    #[arg(long, default_value_t = 20.0, requires = "gif")]
    pub gif_fps: f64,
}

/// Default width of a --gif animation (px).
const GIF_WIDTH: u32 = 720;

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
    /// With --gif: the animation's frames (and no snapshots).
    #[serde(skip_serializing_if = "Option::is_none")]
    gif_frames: Option<usize>,
    snapshots: Vec<SnapshotReport>,
}

/// One observed control step of the rollout.
pub(crate) struct Frame {
    /// Episode time (s).
    pub t: f64,
    /// Prior clock time τ (s).
    pub tau: f64,
    /// Configuration (nq).
    pub q: Vec<f64>,
    /// Jump stage after the step.
    pub stage: Stage,
    /// Active contacts of the last physics step: world point (m) and force on the robot (N),
    /// `[px, py, pz, fx, fy, fz]` each.
    pub contacts: Vec<[f64; 6]>,
}

/// The acting policy: a trained run's task `k`, or zero (MPTG alone).
pub(crate) enum Actor {
    Run(Box<Policy>, usize),
    Zero,
}

/// Where a rollout's settings and actor come from: a run (its config, last or best policy)
/// or MPTG alone on the task's defaults or a settings file merged onto them; then, for either,
/// other main points, and (`mptg_only`) the run's settings with a zero residual.
pub(crate) struct Source<'a> {
    pub run: Option<&'a Path>,
    pub best: bool,
    pub settings: Option<&'a Path>,
    pub main_points: Option<&'a Path>,
    pub mptg_only: bool,
}

/// The task's settings, actor and a label for the title.
pub(crate) fn setup(src: &Source, task: Task) -> Result<(JumpSettings, Actor, String)> {
    let (mut settings, mut actor, mut who) = match src.run {
        Some(run) => run_setup(run, src.best, task)?,
        None if src.best => {
            bail!("--best picks a run's best policy: it needs --run, not MPTG alone")
        }
        None => {
            let settings = match src.settings {
                Some(p) => {
                    let text = std::fs::read_to_string(p)
                        .with_context(|| format!("cannot read {}", p.display()))?;
                    JumpSettings::from_toml_str_for(&text, task, &format!("`{}`", p.display()))?
                }
                None => JumpSettings::for_task(task),
            };
            (settings, Actor::Zero, "MPTG alone".to_string())
        }
    };
    if src.mptg_only && matches!(actor, Actor::Run(..)) {
        actor = Actor::Zero;
        who = format!("MPTG alone on the settings of {who}");
    }
    if let Some(p) = src.main_points {
        settings.main_points = MainPoints::from_toml_file(p)
            .with_context(|| format!("main points {}", p.display()))?;
        who = format!("{who}, main points {}", short_path(p));
    }
    Ok((settings, actor, who))
}

/// A run's settings for `task`, its (last or best) policy and a label.
fn run_setup(run: &Path, best: bool, task: Task) -> Result<(JumpSettings, Actor, String)> {
    let policy = if best {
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
        if best { "best" } else { "last" },
        policy.task_steps[k]
    );
    Ok((settings, Actor::Run(Box::new(policy), k), label))
}

/// At most the last [`TITLE_PATH_PARTS`] components of `path`, so that a title fits its strip
/// (`…/` marks the cut).
pub(crate) fn short_path(path: &Path) -> String {
    let parts: Vec<_> = path.components().collect();
    if parts.len() <= TITLE_PATH_PARTS {
        return path.display().to_string();
    }
    let tail: PathBuf = parts[parts.len() - TITLE_PATH_PARTS..].iter().collect();
    format!("…/{}", tail.display())
}

/// Runs the episode, recording every frame until `stop` (after a step), `jumps` jumps or its
/// end.
fn rollout(
    env: &mut JumpEnv,
    actor: &mut Actor,
    seed: u64,
    jumps: usize,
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
                stage: e.stage(),
                contacts: e
                    .world()
                    .contacts()
                    .iter()
                    .map(|c| {
                        let (p, f) = (c.point, c.force);
                        [p.x, p.y, p.z, f.x, f.y, f.z]
                    })
                    .collect(),
            });
            if view.is_none() {
                return false;
            }
            stopped = stop(e);
            jumps_done = e.tracker().jumps().len() >= jumps;
            stopped || jumps_done
        },
    )?;
    let ending = if end.terminated {
        Ending::Fall
    } else if stopped {
        Ending::Stopped
    } else if jumps_done {
        Ending::Jumps(jumps)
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

/// A recorded episode: the env after it, its frames, how it ended and who acted.
pub(crate) struct Recorded {
    pub env: JumpEnv,
    pub frames: Vec<Frame>,
    pub ending: Ending,
    pub who: String,
}

/// Builds the task as eval does (time limit long enough for `jumps` jumps, even with a
/// touchdown clock holding each cycle) and runs episode `seed` until `stop`, `jumps` jumps or
/// its end: the one rollout of `render` and `replay`.
pub(crate) fn record(
    src: &Source,
    task: Task,
    seed: u64,
    jumps: usize,
    stop: impl FnMut(&JumpEnv) -> bool,
) -> Result<Recorded> {
    let (mut settings, mut actor, who) = setup(src, task)?;
    let probe = JumpEnv::new(settings.clone()).context("cannot build the task")?;
    if let Actor::Run(p, _) = &actor {
        check_sizes(&probe, p)?;
    }
    settings.time_limit = settings
        .time_limit
        .max(time_for_jumps(jumps, probe.mptg().period()));
    let mut env = JumpEnv::new(settings).context("cannot build the task")?;
    let (frames, ending) = rollout(&mut env, &mut actor, seed, jumps, stop)?;
    Ok(Recorded {
        env,
        frames,
        ending,
        who,
    })
}

/// The episode of a render: the recorded rollout and the moments to draw.
struct Episode {
    env: JumpEnv,
    frames: Vec<Frame>,
    ending: Ending,
    moments: Vec<Moment>,
    who: String,
}

/// Runs the episode until the last requested time (or the default moments' jumps) and finds
/// the moments.
fn simulate(args: &RenderArgs, task: Task, times: Option<&[f64]>) -> Result<Episode> {
    let src = Source {
        run: args.run.as_deref(),
        best: args.best,
        settings: args.settings.as_deref(),
        main_points: None,
        mptg_only: false,
    };
    let rec = match times {
        Some(ts) => {
            let last = ts.last().copied().unwrap_or(0.0);
            record(&src, task, args.seed, EVAL_JUMPS, |e| e.time() >= last)?
        }
        None => record(&src, task, args.seed, EVAL_JUMPS, |e| {
            e.tracker().jumps().len() >= DEFAULT_JUMPS
        })?,
    };
    let Recorded {
        env,
        frames,
        ending,
        who,
    } = rec;
    let frame_t: Vec<f64> = frames.iter().map(|f| f.t).collect();
    let moments = match times {
        Some(ts) => pick(&frame_t, ts, ending)?,
        None => {
            let tau: Vec<f64> = frames.iter().map(|f| f.tau).collect();
            let points = &env.settings().main_points;
            default_moments(&frame_t, &tau, points, env.tracker().jumps(), ending)?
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

/// One pose per `step`-th frame from the start to frame `last`, labelled with its time and
/// stage: the frames of a --gif animation.
fn animation_frames(ep: &Episode, last: usize, step: usize) -> Result<Vec<Snapshot>> {
    let model = ep.env.world().model();
    let mut data = Data::new(model);
    let mut out = Vec::new();
    for f in ep.frames[..=last].iter().step_by(step) {
        forward_kinematics_placements(model, &mut data, &f.q)
            .context("forward kinematics of a recorded frame")?;
        out.push(Snapshot {
            outlines: robot_outlines(model, &data),
            trunk_y: data.world_from_body[0].translation.y,
            label: vec![format!("t = {:.2} s, {}", f.t, f.stage)],
        });
    }
    Ok(out)
}

/// Run `lunar-leap render`.
pub fn run(args: RenderArgs) -> Result<()> {
    let task = match args.task {
        TaskArg::Plane => Task::Plane,
        TaskArg::Platform => Task::Platform,
    };
    let style = if args.gif {
        StripStyle::animation(args.width.unwrap_or(GIF_WIDTH))
    } else {
        StripStyle {
            width: args.width.unwrap_or(StripStyle::default().width),
            ..StripStyle::default()
        }
    };
    style.validate()?;
    crate::commands::common::refuse_tracked_file(&args.out, args.overwrite)?;
    let gif_step = if args.gif {
        let dt = JumpSettings::for_task(task).control_dt;
        if !(args.gif_fps.is_finite() && args.gif_fps > 0.0 && args.gif_fps <= 1.0 / dt) {
            bail!(
                "--gif-fps {} must be > 0 and at most the control rate {} Hz",
                args.gif_fps,
                1.0 / dt
            );
        }
        Some(((1.0 / (args.gif_fps * dt)).round() as usize).max(1))
    } else {
        None
    };
    let times = args.times.as_deref().map(parse_times).transpose()?;
    let ep = simulate(&args, task, times.as_deref())?;
    let (mut snapshots, mut reports, last_frame) = poses(&ep)?;
    let mut delay_ms = 0;
    if let Some(step) = gif_step {
        snapshots = animation_frames(&ep, last_frame, step)?;
        reports.clear();
        delay_ms = (1000.0 * step as f64 * ep.env.settings().control_dt).round() as u32;
    }
    let terrain = &ep.env.world().settings().terrain;
    let scene = Scene {
        title: if args.gif {
            format!("{}, {} task:", ep.who, task.name())
        } else {
            format!(
                "{}, {} task, seed {}: side view of the collision shapes",
                ep.who,
                task.name(),
                seed_name(args.seed)
            )
        },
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
    let info = if args.gif {
        draw_animation(&args.out, &scene, &style, delay_ms)?
    } else {
        draw_strip(&args.out, &scene, &style)?
    };
    let report = Report {
        out: args.out.display().to_string(),
        task: task.name().into(),
        policy: ep.who.clone(),
        seed: args.seed,
        width_px: info.size.0,
        height_px: info.size.1,
        episode_end_s: ep.frames.last().map_or(0.0, |f| f.t),
        ending: ep.ending.name().into(),
        gif_frames: args.gif.then_some(scene.snapshots.len()),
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
            short_path(Path::new("results/learned-height/b0.1S-seed1")),
            "results/learned-height/b0.1S-seed1"
        );
        assert_eq!(
            short_path(Path::new(
                "/work/main/runs/experiments/paper/no-mptg/both/seed0"
            )),
            "…/no-mptg/both/seed0"
        );
    }
}

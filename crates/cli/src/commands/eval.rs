//! `lunar-leap eval`: deterministic (mean-action) evaluation of a trained run.
//!
//! Prints JSON (and writes `metrics.json` in `--out`, default the run directory) with at least
//! `mean_return`;
//! for the jump tasks also the paper's Table 2 figures (apex height and jump distance over
//! the jumps, falls) and, on `platform`, Table 3's checkpoints (landed on the platform, jumped
//! off, kept jumping), each next to the MPTG prior alone (zero residual) on the same episodes.
//! A committed run (files tracked by git) is read-only: its evaluation needs `--out` elsewhere
//! (or `--overwrite`). Plots (PNG, beside metrics.json): `training_curve.png` (episode and evaluation returns
//! from log.csv), `trajectory.png` (first episode: pendulum angle, or trunk x and z) and
//! `torques.png` (first episode). Everything is computed before anything is written, so a
//! failing evaluation leaves the run directory as it was.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use lunar_env::{
    ActionMode, Env, JumpEnv, JumpMetrics, JumpRecord, JumpSummary, Pendulum, Stage, Task,
    time_for_jumps,
};
use lunar_rl::evaluate::{EVAL_MAX_STEPS, EVAL_SEED_BASE};
use lunar_rl::{Policy, load_policy, load_policy_from, run_episode};
use serde::Serialize;

use crate::commands::rollout::{Row, joint_amplitude as amplitude, stage_plots};
use crate::plot::{Series, line_plot};
use crate::reward_terms::RewardTerms;

/// Jumps per evaluation episode by default (`--jumps`).
pub const EVAL_JUMPS: usize = 20;

/// `lunar-leap eval` arguments.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// The run directory written by `lunar-leap train`.
    #[arg(long)]
    pub run: PathBuf,
    /// Evaluation episodes per task.
    #[arg(long, default_value_t = 10)]
    pub episodes: u64,
    /// Seed of the first episode: episodes use seeds S, S+1, … (with the run's reset noise,
    /// distinct trials). Default 2^40, the seeds of training's own evaluations; pick any other
    /// to evaluate on seeds the run never saw.
    #[arg(long, default_value_t = EVAL_SEED_BASE)]
    pub seed: u64,
    /// Jump tasks: jumps per episode (the episode ends earlier on a fall).
    #[arg(long, default_value_t = EVAL_JUMPS)]
    pub jumps: usize,
    /// Skip the PNG plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Evaluate the run's best evaluation policy (`policy_best.safetensors`, kept by
    /// `keep_best`) instead of its last one.
    #[arg(long)]
    pub best: bool,
    /// Evaluate this policy file (e.g. a snapshot `policies/policy-<step>.safetensors` of
    /// `snapshot_every`) instead of the run's last one; the run directory still gives the
    /// log for the curve. Not with `--best`.
    #[arg(long)]
    pub policy: Option<PathBuf>,
    /// Write metrics.json and the plots here (created) instead of the run directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Allow writing into a directory holding committed (git-tracked) files.
    #[arg(long)]
    pub overwrite: bool,
    /// Task settings (TOML, `lunar_env::JumpSettings` keys) merged onto the run's `[env]`
    /// table before the episodes are built: evaluate the same policy under other conditions
    /// (e.g. `[randomisation] pitch_kick = 0.1`). An unknown or bad key is an error naming it.
    #[arg(long)]
    pub settings: Option<PathBuf>,
}

/// Evaluation of one task.
#[derive(Debug, Clone, Serialize)]
pub struct TaskReport {
    /// Task name.
    pub name: String,
    /// Return of each episode.
    pub returns: Vec<f64>,
    /// Their mean.
    pub mean_return: f64,
    /// The training step this task's policy is from (the run's `trained_steps`, or the
    /// task's own kept step in a per-task `keep_best` file).
    pub policy_step: u64,
    /// Jump tasks: the trained policy's figures.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump: Option<JumpSummary>,
    /// Jump tasks: the apex height of every jump of the trained policy, episode by episode
    /// (m, above the surface left): what a violin plot of Table 2 is drawn from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_heights: Option<Vec<f64>>,
    /// Jump tasks: the touchdown-to-touchdown distance of every jump, in the same order (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_distances: Option<Vec<f64>>,
    /// Jump tasks: the MPTG prior alone (zero residual) on the same episodes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mptg_only: Option<JumpSummary>,
    /// Jump tasks: return of the MPTG prior alone.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mptg_only_mean_return: Option<f64>,
    /// Jump tasks: mean episode duration of the trained policy (s, episode time at its end):
    /// an episode ends at `--jumps` jumps, so a slower gait gets more steps of reward.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mean_episode_s: Option<f64>,
    /// Jump tasks: the same for the MPTG prior alone (s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mptg_only_mean_episode_s: Option<f64>,
    /// Jump tasks: RMS of the residual the steps applied, over every step and joint of every
    /// episode (rad); absent in the no-MPTG ablation (its action is the target itself).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub residual_rms_rad: Option<f64>,
    /// Jump tasks: the same RMS in each stage (takeoff, flight, landing, recovery: the stage
    /// the step ended in), so a reader sees where the residual acts (rad).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub residual_rms_by_stage_rad: Option<BTreeMap<String, f64>>,
    /// Jump tasks: the mean episode return broken down by reward term (`reward/<stage>/<term>`
    /// summed over the episode, averaged over the episodes; the terms add up to the return).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reward_terms: Option<BTreeMap<String, f64>>,
    /// Jump tasks: the same for MPTG alone on the same episodes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mptg_only_reward_terms: Option<BTreeMap<String, f64>>,
    /// Jump tasks: the largest |residual| of any step and joint (rad).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub residual_max_rad: Option<f64>,
    /// Jump tasks: the prior's amplitude, half the peak-to-peak joint angle under MPTG alone
    /// in the first episode, averaged over the 12 joints (rad).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prior_amplitude_rad: Option<f64>,
}

/// What `eval` prints and writes to metrics.json.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Run directory.
    pub run: String,
    /// Task set of the run.
    pub task: String,
    /// SAC version.
    pub algo: String,
    /// Environment steps trained.
    pub trained_steps: u64,
    /// Episodes per task.
    pub episodes: u64,
    /// Mean return over every task's episodes.
    pub mean_return: f64,
    /// Per task.
    pub tasks: Vec<TaskReport>,
}

/// One time sample of an evaluation episode, for the plots.
#[derive(Debug, Clone, Default)]
struct Sample {
    t: f64,
    /// Pendulum: [θ]; jump: trunk [x, z].
    pos: Vec<f64>,
    /// Pendulum: [u]; jump: 12 joint torques.
    tau: Vec<f64>,
}

/// How an episode is acted: the trained policy of task `k`, or zero actions (MPTG alone).
enum Actor<'a> {
    Policy(&'a mut Policy, usize),
    Zero,
}

impl Actor<'_> {
    fn act(&mut self, obs: &[f32], action: &mut [f32]) {
        match self {
            Actor::Policy(p, k) => p.act(*k, obs, action),
            Actor::Zero => action.fill(0.0),
        }
    }
}

/// One episode through the learner's episode loop (`lunar_rl::run_episode`, the one
/// training's evaluations use); `stop` ends it early (after a step); `record` sees the env
/// after the reset and after each step.
fn episode<E: Env>(
    env: &mut E,
    actor: &mut Actor,
    seed: u64,
    mut stop: impl FnMut(&E) -> bool,
    mut record: impl FnMut(&E),
) -> Result<f64> {
    let end = run_episode(
        env,
        seed,
        EVAL_MAX_STEPS,
        &mut |obs, action| actor.act(obs, action),
        &mut |e: &E, view| {
            record(e);
            view.is_some() && stop(e)
        },
    )?;
    Ok(end.ret)
}

/// The jump tasks of a run's `task`, in the order of its policies (none for the pendulum).
pub(crate) fn jump_tasks(task: &str) -> Result<&'static [Task]> {
    Ok(match task {
        "pendulum" => &[],
        "plane" => &[Task::Plane],
        "platform" => &[Task::Platform],
        "both" => &[Task::Plane, Task::Platform],
        other => bail!("the run's task `{other}` is unknown to this build"),
    })
}

/// Checks `policy` takes `env`'s observations and gives its actions.
pub(crate) fn check_sizes(env: &dyn Env, policy: &Policy) -> Result<()> {
    if env.obs_dim() != policy.obs_dim() {
        bail!(
            "observation size mismatch for task {}: the policy takes {}, the task gives {}",
            env.name(),
            policy.obs_dim(),
            env.obs_dim()
        );
    }
    if env.act_dim() != policy.act_dim() {
        bail!(
            "action size mismatch for task {}: the policy gives {}, the task takes {}",
            env.name(),
            policy.act_dim(),
            env.act_dim()
        );
    }
    Ok(())
}

/// Mean of `xs` (0 when empty).
fn mean(xs: impl IntoIterator<Item = f64>) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for x in xs {
        s += x;
        n += 1;
    }
    if n == 0 { 0.0 } else { s / n as f64 }
}

/// `f` of every jump of the episodes `ms`, episode by episode.
fn per_jump(ms: &[JumpMetrics], f: fn(&JumpRecord) -> f64) -> Vec<f64> {
    ms.iter().flat_map(|m| m.jumps.iter().map(f)).collect()
}

/// A jump task's evaluation and the first episode's control steps (learned, MPTG alone).
struct JumpEval {
    report: TaskReport,
    rows: Vec<Row>,
    base_rows: Vec<Row>,
    cycle: f64,
}

/// Evaluate a jump task: the policy and the MPTG prior alone, `episodes` × up to `jumps` jumps.
/// Size of the residuals the steps applied (rad): sums of squares and counts, overall and per
/// stage, and the largest |r|.
#[derive(Debug, Default)]
struct ResidualSize {
    squares: [f64; 4],
    count: [usize; 4],
    max: f64,
}

impl ResidualSize {
    fn add(&mut self, stage: Stage, residual: &[f64]) {
        let i = stage.index();
        for &r in residual {
            self.squares[i] += r * r;
            self.count[i] += 1;
            self.max = self.max.max(r.abs());
        }
    }

    fn rms(&self) -> f64 {
        let n: usize = self.count.iter().sum();
        (self.squares.iter().sum::<f64>() / n.max(1) as f64).sqrt()
    }

    fn rms_by_stage(&self) -> BTreeMap<String, f64> {
        Stage::ALL
            .iter()
            .map(|s| {
                let i = s.index();
                let rms = (self.squares[i] / self.count[i].max(1) as f64).sqrt();
                (s.name().to_string(), rms)
            })
            .collect()
    }
}

fn eval_jump(
    policy: &mut Policy,
    k: usize,
    task: Task,
    args: &EvalArgs,
    trace: &mut Vec<Sample>,
) -> Result<JumpEval> {
    let mut settings = lunar_tasks::jump_settings(&policy.config, task, Some(&args.run))?;
    let probe = JumpEnv::new(settings.clone())?;
    check_sizes(&probe, policy)?;
    // long enough for the requested jumps, even with a touchdown clock holding each cycle
    settings.time_limit = settings
        .time_limit
        .max(time_for_jumps(args.jumps, probe.mptg().period()));
    let cycle = settings.main_points.period;
    // the no-MPTG ablation's action is the joint target itself: no residual to measure
    let residual = settings.action_mode == ActionMode::Residual;
    let mut env = JumpEnv::new(settings)?;
    let jumps = args.jumps;
    let mut size = ResidualSize::default();
    let mut run = |actor: &mut Actor,
                   trace: Option<&mut Vec<Sample>>,
                   rows: &mut Vec<Row>,
                   size: &mut ResidualSize,
                   terms: &mut RewardTerms|
     -> Result<(Vec<f64>, Vec<JumpMetrics>, Vec<f64>)> {
        let mut returns = Vec::new();
        let mut metrics = Vec::new();
        let mut seconds = Vec::new();
        let mut trace = trace;
        for i in 0..args.episodes {
            let mut local = Vec::new();
            let end = run_episode(
                &mut env,
                args.seed + i,
                EVAL_MAX_STEPS,
                &mut |obs, action| actor.act(obs, action),
                &mut |e: &JumpEnv, view| {
                    if view.is_some() {
                        size.add(e.stage(), e.residual());
                        terms.add(e.stage(), e.info());
                    }
                    if i == 0 {
                        let s = e.state();
                        local.push(Sample {
                            t: e.time(),
                            pos: vec![s.pos[0], s.pos[2]],
                            tau: s.tau.to_vec(),
                        });
                        if let Some(v) = view {
                            rows.push(Row::of(e, v.transition.reward));
                        }
                    }
                    view.is_some() && e.tracker().jumps().len() >= jumps
                },
            )?;
            if i == 0
                && let Some(t) = trace.as_deref_mut()
            {
                *t = local;
            }
            returns.push(end.ret);
            metrics.push(env.metrics());
            seconds.push(env.time());
        }
        Ok((returns, metrics, seconds))
    };
    let (mut rows, mut base_rows) = (Vec::new(), Vec::new());
    let (mut terms, mut base_terms) = (RewardTerms::default(), RewardTerms::default());
    let (returns, metrics, seconds) = run(
        &mut Actor::Policy(policy, k),
        Some(trace),
        &mut rows,
        &mut size,
        &mut terms,
    )?;
    let (base_returns, base_metrics, base_seconds) = run(
        &mut Actor::Zero,
        None,
        &mut base_rows,
        &mut ResidualSize::default(),
        &mut base_terms,
    )?;
    let episodes = args.episodes as usize;
    let report = TaskReport {
        name: task.name().to_string(),
        mean_return: mean(returns.iter().copied()),
        policy_step: policy.task_steps[k],
        returns,
        jump: Some(JumpSummary::completing(&metrics, args.jumps)),
        jump_heights: Some(per_jump(&metrics, |j| j.apex_height)),
        jump_distances: Some(per_jump(&metrics, |j| j.distance)),
        mptg_only: Some(JumpSummary::completing(&base_metrics, args.jumps)),
        mptg_only_mean_return: Some(mean(base_returns.iter().copied())),
        mean_episode_s: Some(mean(seconds.iter().copied())),
        mptg_only_mean_episode_s: Some(mean(base_seconds.iter().copied())),
        residual_rms_rad: residual.then(|| size.rms()),
        residual_rms_by_stage_rad: residual.then(|| size.rms_by_stage()),
        reward_terms: Some(terms.per_episode(episodes)),
        mptg_only_reward_terms: Some(base_terms.per_episode(episodes)),
        residual_max_rad: residual.then_some(size.max),
        prior_amplitude_rad: Some(amplitude(&base_rows)),
    };
    Ok(JumpEval {
        report,
        rows,
        base_rows,
        cycle,
    })
}

fn eval_pendulum(
    policy: &mut Policy,
    args: &EvalArgs,
    trace: &mut Vec<Sample>,
) -> Result<TaskReport> {
    let mut env = Pendulum::new();
    check_sizes(&env, policy)?;
    let mut returns = Vec::new();
    let dt = env.dt;
    for i in 0..args.episodes {
        let mut local = Vec::new();
        let mut step = 0usize;
        let r = episode(
            &mut env,
            &mut Actor::Policy(policy, 0),
            args.seed + i,
            |_| false,
            |e: &Pendulum| {
                if i == 0 {
                    let (th, _) = e.state();
                    let u = e
                        .info()
                        .iter()
                        .find(|(k, _)| *k == "torque")
                        .map_or(0.0, |x| x.1);
                    local.push(Sample {
                        t: step as f64 * dt,
                        pos: vec![lunar_env::pendulum::angle_normalize(th)],
                        tau: vec![u],
                    });
                    step += 1;
                }
            },
        )?;
        if i == 0 {
            *trace = local;
        }
        returns.push(r);
    }
    Ok(TaskReport {
        name: "pendulum".into(),
        mean_return: mean(returns.iter().copied()),
        policy_step: policy.task_steps[0],
        returns,
        jump: None,
        jump_heights: None,
        jump_distances: None,
        mptg_only: None,
        mptg_only_mean_return: None,
        mean_episode_s: None,
        mptg_only_mean_episode_s: None,
        residual_rms_rad: None,
        residual_rms_by_stage_rad: None,
        reward_terms: None,
        mptg_only_reward_terms: None,
        residual_max_rad: None,
        prior_amplitude_rad: None,
    })
}

/// Per task, the `(step, value)` points of `key` in the training log at `path` (the one
/// reader, [`lunar_rl::train_log`]: a malformed row is an error naming the line).
pub(crate) fn read_log(path: &Path, key: &str) -> Result<Vec<Vec<(f64, f64)>>> {
    let rows = lunar_rl::train_log::read_log(path)
        .with_context(|| format!("cannot read the training log {}", path.display()))?;
    Ok(lunar_rl::train_log::series(&rows, key))
}

/// Run `lunar-leap eval`.
pub fn run(args: EvalArgs) -> Result<()> {
    let report = evaluate_run(&args)?;
    println!("{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}

/// Merges the TOML file at `path` onto the policy's `[env]` table (`eval --settings`).
fn override_env(policy: &mut Policy, path: &Path) -> Result<()> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("--settings {}", path.display()))?;
    let top: toml::Table = toml::from_str(&text)
        .with_context(|| format!("--settings {}: not TOML", path.display()))?;
    let mut env = policy.config.env.clone().unwrap_or_default();
    lunar_env::merge_tables(&mut env, &top);
    policy.config.env = Some(env);
    policy
        .config
        .validate()
        .with_context(|| format!("--settings {}", path.display()))?;
    Ok(())
}

/// The policy `args` names (`--policy`, `--best` or the run's last), with `--settings` merged
/// onto its `[env]` table.
fn load(args: &EvalArgs) -> Result<Policy> {
    if args.policy.is_some() && args.best {
        bail!("--policy and --best both name the policy to evaluate: give one");
    }
    let mut policy = if let Some(path) = &args.policy {
        load_policy_from(path).with_context(|| format!("policy {}", path.display()))?
    } else if args.best {
        let path = args.run.join(lunar_rl::BEST_POLICY_FILE);
        load_policy_from(&path).with_context(|| format!("best policy {}", path.display()))?
    } else {
        load_policy(&args.run).with_context(|| format!("run {}", args.run.display()))?
    };
    if let Some(path) = &args.settings {
        override_env(&mut policy, path)?;
    }
    Ok(policy)
}

/// MPTG alone (zero residual) on the main points of `main_points` instead of the run's, on the
/// run's task settings with `settings` merged on top (the open loop's own, e.g. its PD gains
/// and takeoff offset), then `--settings` (the test's: where both set a key, such as the pitch
/// kick, the test wins), and the episodes of `args`: an open loop evaluated on the same
/// episodes as a learner (`reproduce`'s best sustained open loop). The run must train one jump
/// task. Writes nothing.
pub fn prior_alone(
    args: &EvalArgs,
    main_points: &Path,
    settings: Option<&Path>,
) -> Result<JumpSummary> {
    if args.episodes == 0 || args.jumps == 0 {
        bail!("--episodes and --jumps must be > 0");
    }
    let mut policy = load(args)?;
    if let Some(path) = settings {
        override_env(&mut policy, path)
            .with_context(|| format!("the open loop's settings {}", path.display()))?;
        if let Some(test) = &args.settings {
            override_env(&mut policy, test)?;
        }
    }
    let &[task] = jump_tasks(&policy.config.task)? else {
        bail!(
            "{}: the open loop is run on a one-task jump run, not task `{}`",
            args.run.display(),
            policy.config.task
        );
    };
    let mut settings = lunar_tasks::jump_settings(&policy.config, task, Some(&args.run))?;
    settings.main_points = lunar_mptg::MainPoints::from_toml_file(main_points)
        .with_context(|| format!("main points {}", main_points.display()))?;
    let period = JumpEnv::new(settings.clone())
        .with_context(|| format!("main points {}", main_points.display()))?
        .mptg()
        .period();
    settings.time_limit = settings.time_limit.max(time_for_jumps(args.jumps, period));
    let mut env = JumpEnv::new(settings)?;
    let mut metrics = Vec::new();
    for i in 0..args.episodes {
        let stop = |e: &JumpEnv| e.tracker().jumps().len() >= args.jumps;
        episode(&mut env, &mut Actor::Zero, args.seed + i, stop, |_| {})?;
        metrics.push(env.metrics());
    }
    Ok(JumpSummary::completing(&metrics, args.jumps))
}

/// Evaluate `args.run`, write metrics.json and the plots (into `--out`, default the run
/// directory) and return the report. Everything is computed before anything is written.
pub fn evaluate_run(args: &EvalArgs) -> Result<Report> {
    if args.episodes == 0 {
        bail!("--episodes must be > 0");
    }
    if args.jumps == 0 {
        bail!("--jumps must be > 0");
    }
    let out = args.out.clone().unwrap_or_else(|| args.run.clone());
    crate::commands::common::refuse_tracked_dir(&out, args.overwrite)?;
    let mut policy = load(args)?;
    let task = policy.config.task.clone();
    let algo = format!("{:?}", policy.config.algo).to_lowercase();
    let mut traces = Vec::new();
    let mut tasks = Vec::new();
    let mut stage_rows = Vec::new();
    let jump_tasks = jump_tasks(&task)?;
    if policy.num_tasks() != jump_tasks.len().max(1) {
        bail!(
            "the checkpoint holds {} policies, task `{task}` needs {}",
            policy.num_tasks(),
            jump_tasks.len().max(1)
        );
    }
    if jump_tasks.is_empty() {
        let mut trace = Vec::new();
        tasks.push(eval_pendulum(&mut policy, args, &mut trace)?);
        traces.push(("pendulum".to_string(), trace));
    } else {
        for (k, &t) in jump_tasks.iter().enumerate() {
            let mut trace = Vec::new();
            let e = eval_jump(&mut policy, k, t, args, &mut trace)?;
            tasks.push(e.report);
            stage_rows.push((t, e.rows, e.base_rows, e.cycle));
            traces.push((t.name().to_string(), trace));
        }
    }
    let all: Vec<f64> = tasks
        .iter()
        .flat_map(|t| t.returns.iter().copied())
        .collect();
    let report = Report {
        run: args.run.display().to_string(),
        task: task.clone(),
        algo,
        trained_steps: policy.trained_steps,
        episodes: args.episodes,
        mean_return: mean(all.iter().copied()),
        tasks,
    };
    let json = serde_json::to_string_pretty(&report)?;
    // Training curve data, read before anything is written.
    let log = args.run.join(lunar_rl::train::LOG_FILE);
    let (episode_returns, eval_returns) = if args.no_plots {
        (Vec::new(), Vec::new())
    } else {
        (
            read_log(&log, "charts/episode_return")?,
            read_log(&log, "charts/eval_return")?,
        )
    };

    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    std::fs::write(out.join("metrics.json"), format!("{json}\n"))
        .with_context(|| format!("cannot write metrics.json in {}", out.display()))?;
    if !args.no_plots {
        write_plots(&out, &traces, &episode_returns, &eval_returns)?;
        for (t, rows, base, cycle) in &stage_rows {
            stage_plots(
                &out,
                &format!("{}_", t.name()),
                "learned residual",
                rows,
                Some(("MPTG alone", base)),
                *t,
                TORQUE_CYCLES * cycle,
            )?;
        }
    }
    Ok(report)
}

/// The torque figures show this many MPTG cycles (the paper's Figs. 8 and 11: two).
const TORQUE_CYCLES: f64 = 2.0;

fn write_plots(
    run: &Path,
    traces: &[(String, Vec<Sample>)],
    episode_returns: &[Vec<(f64, f64)>],
    eval_returns: &[Vec<(f64, f64)>],
) -> Result<()> {
    let names: Vec<&str> = traces.iter().map(|(n, _)| n.as_str()).collect();
    let name = |k: usize| names.get(k).copied().unwrap_or("task");
    let mut curve = Vec::new();
    for (k, pts) in episode_returns.iter().enumerate() {
        curve.push(Series {
            label: format!("{} episode return", name(k)),
            points: pts.clone(),
        });
    }
    for (k, pts) in eval_returns.iter().enumerate() {
        curve.push(Series {
            label: format!("{} evaluation (deterministic)", name(k)),
            points: pts.clone(),
        });
    }
    line_plot(
        &run.join("training_curve.png"),
        "Training curve",
        "environment step",
        "return",
        &curve,
        &[],
    )?;
    let jump = traces.iter().any(|(n, _)| n != "pendulum");
    let mut pos = Vec::new();
    let mut tau = Vec::new();
    for (n, tr) in traces {
        let dims = tr.first().map_or(0, |s| s.pos.len());
        for d in 0..dims {
            let label = if jump {
                format!("{n} trunk {}", ["x", "z"][d])
            } else {
                format!("{n} angle (rad)")
            };
            pos.push(Series {
                label,
                points: tr.iter().map(|s| (s.t, s.pos[d])).collect(),
            });
        }
        let dims = tr.first().map_or(0, |s| s.tau.len());
        for d in 0..dims {
            tau.push(Series {
                label: if jump {
                    format!("{n} joint {d}")
                } else {
                    format!("{n} torque")
                },
                points: tr.iter().map(|s| (s.t, s.tau[d])).collect(),
            });
        }
    }
    let (ty, yl) = if jump {
        ("Trunk trajectory (first evaluation episode)", "m")
    } else {
        ("Pendulum angle (first evaluation episode)", "rad")
    };
    line_plot(&run.join("trajectory.png"), ty, "time (s)", yl, &pos, &[])?;
    line_plot(
        &run.join("torques.png"),
        "Torques (first evaluation episode)",
        "time (s)",
        "N·m",
        &tau,
        &[],
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

    fn repo(p: &str) -> PathBuf {
        Path::new(ROOT).join(p)
    }

    /// The headline's Table 2 under a kick ran the backflip gait without one: its own settings
    /// (`pitch_kick = 0`) were merged over the test's. The test's settings win now.
    #[test]
    fn an_open_loops_settings_yield_to_the_tests_kick() {
        let alone = |test: &str| {
            let args = EvalArgs {
                run: repo("results/learned-sustain/land0.25-seed0"),
                episodes: 2,
                seed: 1000,
                jumps: 4,
                no_plots: true,
                best: false,
                policy: None,
                out: None,
                overwrite: false,
                settings: Some(repo(test)),
            };
            let points = repo("results/open-loop-frontier/damped/pick.toml");
            let own = repo("results/open-loop-frontier/damped/pick.settings.toml");
            prior_alone(&args, &points, Some(&own)).unwrap()
        };
        let calm = alone("results/learned-height/eval-b0.1S-seed0/kick-0.toml");
        let kicked = alone("results/learned-height/eval-b0.1S-seed0/kick-0.05.toml");
        assert_eq!(
            calm.completed,
            Some(2),
            "the gait lands 4 jumps without a kick"
        );
        let key = |j: &JumpSummary| (j.completed, j.jumps, j.mean_jump_height.map(f64::to_bits));
        assert_ne!(key(&calm), key(&kicked), "the test's kick was not applied");
    }
}

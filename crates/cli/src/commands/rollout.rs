//! `lunar-leap rollout --task plane|platform --policy mptg|RUN [--jumps 20] --out DIR`: episodes
//! of a jump task with the MPTG prior alone (`mptg`) or a trained run's policy (`RUN`, a run
//! directory: its last policy, `--best` its kept best, on the run's own task settings),
//! optionally perturbed (`--residual-noise RAD`: a
//! uniform per-joint residual redrawn every control step; `--friction`, `--kp-scale`,
//! `--stiffness-scale`) and repeated over `--trials N` seeds (`--seed S`: S, S+1, …; see
//! `lunar_env::trials`). The first trial is written as
//!
//! - `trajectory.csv`: one row per control step (t, stage, trunk pose and velocity, foot forces,
//!   joint angles and torques, reward);
//! - `metrics.json`: its jump metrics (3M-DRL Table 2; Table 3's checkpoints on `platform`),
//!   plus `trials` (`n`, `survived` = `--jumps` jumps without a fall, `apex`, `distance` over
//!   every jump of every trial), `min_clearance_m` (the smallest gap between a non-foot
//!   collision shape and the ground over all trials) and `return` (mean episode return under
//!   the task's reward);
//! - `path_xz.png`: the trunk's x–z path (the paper's Fig. 7);
//! - `torques_<leg>.png`: hip/thigh/knee torques per leg over the first `--torque-cycles` (2)
//!   MPTG cycles with the stages as coloured bands (Fig. 8: takeoff, flight, landing,
//!   recovery = palette colours 0–3).
//!
//! Each episode ends after `--jumps` jumps, on a fall, or at the time limit (at least
//! `lunar_env::time_for_jumps`). The output also lists each reward term's mean per control step
//! of its stage, so a user sees what the reward pays for.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use lunar_env::{
    Env, JumpEnv, JumpSettings, Perturbation, Stage, Task, acted_episode, run_trials_with,
    time_for_jumps,
};
use lunar_mptg::{LEGS, MainPoints};
use lunar_rl::{Policy, load_policy, load_policy_from};

use crate::commands::common;
use crate::commands::eval::{check_sizes, jump_tasks};
use crate::plot::{Band, Series, line_plot};
use crate::reward_terms::RewardTerms;
use lunar_tasks::jump_settings;

/// The task, as chosen on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum TaskArg {
    /// Continuous jumping on flat ground.
    Plane,
    /// Onto the 1 m box ahead, off it, and on.
    Platform,
}

/// The policy: the prior alone, or a trained run's.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PolicyArg {
    /// `mptg`: MPTG alone, residual 0, target = a_MPTG(t).
    Mptg,
    /// A run directory written by `lunar-leap train`: its deterministic (mean) policy.
    Run(PathBuf),
}

/// Parses `--policy`: `mptg` or an existing run directory.
fn parse_policy(s: &str) -> std::result::Result<PolicyArg, String> {
    if s == "mptg" {
        return Ok(PolicyArg::Mptg);
    }
    let dir = PathBuf::from(s);
    if dir.is_dir() {
        Ok(PolicyArg::Run(dir))
    } else {
        Err(format!(
            "`{s}` is neither `mptg` nor a run directory (one written by `lunar-leap train`)"
        ))
    }
}

/// `rollout` arguments.
#[derive(Debug, Args)]
pub struct RolloutArgs {
    /// Which task.
    #[arg(long, value_enum)]
    pub task: TaskArg,
    /// Which policy: `mptg` (the prior alone) or a run directory (its trained policy on the
    /// run's task settings; the residual noise is added to its action).
    #[arg(long, value_parser = parse_policy, default_value = "mptg")]
    pub policy: PolicyArg,
    /// With a run directory: its kept best policy (`policy_best.safetensors`), not its last.
    #[arg(long)]
    pub best: bool,
    /// Stop after this many jumps.
    #[arg(long, default_value_t = 20)]
    pub jumps: usize,
    /// Output directory (created).
    #[arg(long)]
    pub out: PathBuf,
    /// Task settings (TOML, `lunar_env::JumpSettings`) merged onto the task's defaults
    /// (`JumpSettings::for_task`; `--task` decides the task); default: the task's defaults
    /// (a run's own settings with `--policy RUN`, which this flag cannot replace).
    #[arg(long)]
    pub settings: Option<PathBuf>,
    /// Main points (TOML) replacing the settings' ones.
    #[arg(long)]
    pub main_points: Option<PathBuf>,
    /// Seed of the first trial (reset noise and residual noise); trial i uses seed + i.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Trials (episodes on seeds seed, seed+1, …) pooled in metrics.json's `trials`.
    #[arg(long, default_value_t = 1)]
    pub trials: usize,
    /// Uniform per-joint residual (rad, ± this) redrawn every control step.
    #[arg(long, default_value_t = 0.0)]
    pub residual_noise: f64,
    /// Contact friction coefficient instead of the settings'.
    #[arg(long)]
    pub friction: Option<f64>,
    /// Multiply every PD gain Kp by this.
    #[arg(long, default_value_t = 1.0)]
    pub kp_scale: f64,
    /// Multiply the contact stiffness (and damping) by this.
    #[arg(long, default_value_t = 1.0)]
    pub stiffness_scale: f64,
    /// The torque plots show the first this many MPTG cycles (0: the whole episode).
    #[arg(long, default_value_t = 2)]
    pub torque_cycles: usize,
}

/// One logged control step.
pub(crate) struct Row {
    t: f64,
    stage: Stage,
    pos: [f64; 3],
    rpy: [f64; 3],
    vel: [f64; 3],
    forces: [f64; 4],
    q: [f64; 12],
    tau: [f64; 12],
    reward: f64,
}

impl Row {
    /// The control step `env` has just taken, with its reward.
    pub(crate) fn of(env: &JumpEnv, reward: f64) -> Self {
        let s = env.state();
        Row {
            t: s.t,
            stage: env.stage(),
            pos: s.pos,
            rpy: s.rpy,
            vel: s.lin_vel,
            forces: s.foot_forces,
            q: s.q,
            tau: s.tau,
            reward,
        }
    }
}

/// A trained run's policy and the index of `task` among its policies.
struct RunPolicy {
    policy: Policy,
    index: usize,
}

impl RunPolicy {
    /// Loads `dir`'s last (or `best`) policy and finds `task` in the run's task set.
    fn load(dir: &Path, best: bool, task: Task) -> Result<Self> {
        let policy = if best {
            let path = dir.join(lunar_rl::BEST_POLICY_FILE);
            load_policy_from(&path).with_context(|| format!("best policy {}", path.display()))?
        } else {
            load_policy(dir).with_context(|| format!("run {}", dir.display()))?
        };
        let tasks = jump_tasks(&policy.config.task)?;
        let Some(index) = tasks.iter().position(|t| *t == task) else {
            bail!(
                "run {} was trained on task `{}`, not on `{}`",
                dir.display(),
                policy.config.task,
                task.name()
            );
        };
        Ok(Self { policy, index })
    }
}

/// The task settings: `--settings` on the task's defaults, or the run's own.
fn settings_for(args: &RolloutArgs, task: Task, run: Option<&RunPolicy>) -> Result<JumpSettings> {
    Ok(match (&args.settings, run, &args.policy) {
        (Some(_), Some(_), _) => bail!("--settings cannot replace a run's own task settings"),
        (Some(p), None, _) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read {}", p.display()))?;
            JumpSettings::from_toml_str_for(&text, task, &format!("`{}`", p.display()))?
        }
        (None, Some(r), PolicyArg::Run(dir)) => jump_settings(&r.policy.config, task, Some(dir))?,
        _ => JumpSettings::for_task(task),
    })
}

/// Run `rollout`.
pub fn run(args: RolloutArgs) -> Result<()> {
    let task = match args.task {
        TaskArg::Plane => Task::Plane,
        TaskArg::Platform => Task::Platform,
    };
    if args.best && args.policy == PolicyArg::Mptg {
        bail!("--best needs --policy RUN (a run directory)");
    }
    let mut run_policy = match &args.policy {
        PolicyArg::Mptg => None,
        PolicyArg::Run(dir) => Some(RunPolicy::load(dir, args.best, task)?),
    };
    let mut settings = settings_for(&args, task, run_policy.as_ref())?;
    if let Some(p) = &args.main_points {
        settings.main_points = MainPoints::from_toml_file(p)?;
    }
    if args.trials == 0 {
        anyhow::bail!("--trials must be > 0");
    }
    if args.jumps == 0 {
        anyhow::bail!("--jumps must be > 0");
    }
    let perturbation = Perturbation {
        residual_noise: args.residual_noise,
        friction: args.friction,
        kp_scale: args.kp_scale,
        stiffness_scale: args.stiffness_scale,
    };
    perturbation
        .validate(&settings)
        .context("invalid perturbation")?;
    let period = settings.main_points.period;
    let mut applied = perturbation.apply(&settings);
    applied.time_limit = applied.time_limit.max(time_for_jumps(args.jumps, period));
    let mut env = JumpEnv::new(applied).context("cannot build the task")?;
    if let Some(r) = &run_policy {
        check_sizes(&env, &r.policy)?;
    }
    let mut act = |obs: &[f32], action: &mut [f32]| match &mut run_policy {
        Some(r) => r.policy.act(r.index, obs, action),
        None => action.fill(0.0),
    };
    let mut rows = Vec::new();
    let mut terms = RewardTerms::default();
    let (metrics, ret) = acted_episode(
        &mut env,
        args.seed,
        args.residual_noise,
        args.jumps,
        &mut act,
        |env, tr| {
            terms.add(env.stage(), env.info());
            rows.push(Row::of(env, tr.reward));
        },
    )?;
    let trials = run_trials_with(
        &settings,
        &perturbation,
        args.trials,
        args.jumps,
        args.seed,
        &mut act,
    )?;
    let label = match &args.policy {
        PolicyArg::Mptg => "MPTG alone".to_string(),
        PolicyArg::Run(dir) => format!("policy of {}", dir.display()),
    };
    common::create_dir(&args.out)?;
    write_csv(&args.out.join("trajectory.csv"), &rows)?;
    let mut json = serde_json::to_value(&metrics)?;
    json["trials"] = serde_json::json!({
        "n": trials.n,
        "survived": trials.survived,
        "jumps_required": trials.jumps_required,
        "checkpoints": trials.checkpoints,
        "apex": trials.apex,
        "distance": trials.distance,
        "perturbation": trials.perturbation,
        "per_trial": trials.trials,
    });
    json["min_clearance_m"] = trials.min_clearance_m.into();
    json["return"] = trials.mean_return.into();
    json["first_trial_return"] = ret.into();
    json["policy"] = label.clone().into();
    let path = args.out.join("metrics.json");
    std::fs::write(&path, serde_json::to_string_pretty(&json)?)
        .with_context(|| format!("cannot write {}", path.display()))?;
    let window = args.torque_cycles as f64 * period;
    stage_plots(&args.out, "", &label, &rows, None, task, window)?;
    let jumps = if metrics.jumps.is_empty() {
        "no jump".to_string()
    } else {
        format!(
            "apex {:.3} ± {:.3} m, distance {:.3} ± {:.3} m",
            metrics.apex.mean, metrics.apex.std, metrics.distance.mean, metrics.distance.std
        )
    };
    println!(
        "rollout {} with {label} (seed {}): {} jumps in {:.2} s{}, {jumps}, return {:.1} → {}",
        task.name(),
        args.seed,
        metrics.jumps.len(),
        metrics.duration,
        match (metrics.fell, metrics.jumps.is_empty()) {
            (true, true) => " (fell before its first jump)",
            (true, false) => " (fell)",
            _ => "",
        },
        ret,
        args.out.display()
    );
    if let Some(c) = metrics.checkpoints {
        println!(
            "platform: landed on {}, jumped off {}, kept jumping {} ({} ground jumps after)",
            c.landed_on_platform, c.jumped_off, c.kept_jumping, c.ground_jumps_after
        );
    }
    if args.trials > 1 {
        let pooled = if trials.apex.n == 0 {
            "no jump in any trial".to_string()
        } else {
            format!(
                "apex {:.3} ± {:.3} m, distance {:.3} ± {:.3} m over {} jumps",
                trials.apex.mean,
                trials.apex.std,
                trials.distance.mean,
                trials.distance.std,
                trials.apex.n
            )
        };
        println!(
            "trials: {}/{} survived {} jumps; {pooled}; mean return {:.1}",
            trials.survived, trials.n, args.jumps, trials.mean_return
        );
        if let Some(c) = trials.checkpoints {
            println!(
                "trials: landed on the platform {}/{n}, jumped off {}/{n}, kept jumping {}/{n}",
                c.landed_on_platform,
                c.jumped_off,
                c.kept_jumping,
                n = trials.n
            );
        }
    }
    println!(
        "min non-foot clearance {:.1} mm",
        1e3 * trials.min_clearance_m
    );
    print!(
        "reward per term (first trial): mean per control step of its stage | sum\n{}",
        terms.table()
    );
    Ok(())
}

fn write_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut w = std::io::BufWriter::new(
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?,
    );
    write!(
        w,
        "t,stage,x,y,z,roll,pitch,yaw,vx,vy,vz,f_FR,f_FL,f_RR,f_RL"
    )?;
    for kind in ["q", "tau"] {
        for leg in LEGS {
            for j in ["hip", "thigh", "knee"] {
                write!(w, ",{kind}_{leg}_{j}")?;
            }
        }
    }
    writeln!(w, ",reward")?;
    for r in rows {
        write!(w, "{:.4},{}", r.t, r.stage.name())?;
        for v in r.pos.iter().chain(&r.rpy).chain(&r.vel).chain(&r.forces) {
            write!(w, ",{v:.6}")?;
        }
        for v in r.q.iter().chain(&r.tau) {
            write!(w, ",{v:.6}")?;
        }
        writeln!(w, ",{:.6}", r.reward)?;
    }
    w.flush()
        .with_context(|| format!("cannot write {}", path.display()))
}

/// Half the peak-to-peak angle of each joint over `rows`, averaged over the 12 joints (rad).
pub(crate) fn joint_amplitude(rows: &[Row]) -> f64 {
    if rows.is_empty() {
        return 0.0;
    }
    let mut sum = 0.0;
    for j in 0..12 {
        let (lo, hi) = rows
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
                (lo.min(r.q[j]), hi.max(r.q[j]))
            });
        sum += 0.5 * (hi - lo);
    }
    sum / 12.0
}

/// Stage bands: one per maximal run of control steps in the same stage.
fn bands(rows: &[Row]) -> Vec<Band> {
    let mut out: Vec<Band> = Vec::new();
    let mut t_prev = 0.0;
    for r in rows {
        match out.last_mut() {
            Some(b) if b.color == r.stage.index() => b.x1 = r.t,
            _ => out.push(Band {
                x0: t_prev,
                x1: r.t,
                color: r.stage.index(),
            }),
        }
        t_prev = r.t;
    }
    out
}

/// The trunk's x–z path (`{prefix}path_xz.png`, with `baseline`'s path beside when given)
/// and each leg's joint torques over the first `window` seconds with the stages as bands
/// (`{prefix}torques_<leg>.png`): the paper's Figs. 7/8 (plane) and 10/11 (platform).
pub(crate) fn stage_plots(
    out: &Path,
    prefix: &str,
    label: &str,
    rows: &[Row],
    baseline: Option<(&str, &[Row])>,
    task: Task,
    window: f64,
) -> Result<()> {
    let path = |rows: &[Row]| rows.iter().map(|r| (r.pos[0], r.pos[2])).collect();
    let mut series = vec![Series {
        label: format!("trunk origin, {label}"),
        points: path(rows),
    }];
    if let Some((l, b)) = baseline {
        series.push(Series {
            label: format!("trunk origin, {l}"),
            points: path(b),
        });
    }
    let (fig_path, fig_tau) = match task {
        Task::Plane => ("Fig. 7", "Fig. 8"),
        Task::Platform => ("Fig. 10", "Fig. 11"),
    };
    line_plot(
        &out.join(format!("{prefix}path_xz.png")),
        &format!(
            "Trunk path, {} task, {label} (cf. 3M-DRL {fig_path})",
            task.name()
        ),
        "x (m)",
        "z (m)",
        &series,
        &[],
    )?;
    let shown: &[Row] = if window > 0.0 {
        let n = rows.iter().take_while(|r| r.t <= window).count();
        &rows[..n.max(1).min(rows.len())]
    } else {
        rows
    };
    let bands = bands(shown);
    for (leg, name) in LEGS.iter().enumerate() {
        let series: Vec<Series> = ["hip", "thigh", "knee"]
            .iter()
            .enumerate()
            .map(|(k, j)| Series {
                label: (*j).into(),
                points: shown.iter().map(|r| (r.t, r.tau[3 * leg + k])).collect(),
            })
            .collect();
        line_plot(
            &out.join(format!("{prefix}torques_{name}.png")),
            &format!(
                "{name} joint torques, {label}; bands: takeoff, flight, landing, recovery (cf. {fig_tau})"
            ),
            "t (s)",
            "torque (N·m)",
            &series,
            &bands,
        )?;
    }
    Ok(())
}

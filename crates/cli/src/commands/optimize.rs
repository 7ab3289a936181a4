//! `lunar-leap optimize`: refine the MPTG main points of the open-loop prior by SCP with
//! Clarabel on exact gradients (crate `lunar-opt`; `--gradient adjoint` by default, `dual` or
//! `fd`), and write
//!
//! - `main_points.toml`: the refined main points (the `assets/mptg/` format, loadable by every
//!   command that takes `--main-points`);
//! - `checkpoint_main_points.toml`: the last accepted main points, rewritten after every
//!   accepted SCP step (a run stopped early keeps its progress);
//! - `iterations.csv`: one row per SCP iteration (J, merit, gradient norm, step, trust radius,
//!   predicted/actual decrease, constraint violation, Clarabel status);
//! - `metrics.json`: objective terms and open-loop jump metrics (3M-DRL Table 2: apex height,
//!   distance, falls over `--eval-cycles` cycles) before and after;
//! - `objective.png`, `trunk_height.png`, `foot_trajectory.png`: the plots.
//!
//! The rollout starts and runs as the task's episodes do (`--task plane` or `platform`, whose box
//! stands in the rollout) (`lunar_env::JumpSettings`: jump
//! PD gains, velocity feed-forward, the prior's clock, the touch threshold, the fall rule, the
//! control period, settling on the MPTG initial posture, spawn clearance) unless the
//! `--config` TOML sets the `[rollout]` key itself (`settle_time`, `stand_clearance`,
//! `velocity_feedforward`, `clock`, `contact_force`, `fall_contacts`, `control_dt`).
//!
//! `--robust` optimises the mean of `J` over the `[robust]` scenario set (`--scenarios N`);
//! `metrics.json` then lists every scenario's terms before and after (`per_scenario`).

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use lunar_env::{JumpMetrics, JumpSettings, JumpTracker, Task, TrackSample};
use lunar_model::Model;
use lunar_mptg::{LegGeometry, MainPoints, Mptg};
use lunar_opt::{
    GradientMode, IterationLog, Objective, OptimizeConfig, ParamSet, ScpResult, Terms, TraceRow,
    scp::optimize_with,
};
use lunar_sim::{SimSettings, Terrain};
use serde_json::{Value, json};

use crate::commands::common;
use crate::plot::{Series, line_plot};

/// Arguments of `lunar-leap optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The starting main points (TOML, the format of assets/mptg/default.toml). Default: the
    /// task's default prior.
    #[arg(long)]
    pub main_points: Option<PathBuf>,
    /// The task whose open-loop objective is optimised: `plane`, or `platform` (the rollout
    /// runs with the platform's box; the jump metrics score Table 3's checkpoints).
    #[arg(long, default_value = "plane")]
    pub task: String,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Optimiser settings TOML (`params`, `[rollout]`, `[weights]`, `[smoothing]`, `[scp]`).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Decision variables: `times` (6) or `times_and_positions` (18); overrides the config.
    #[arg(long)]
    pub params: Option<String>,
    /// SCP iteration limit; overrides `scp.max_iterations`.
    #[arg(long)]
    pub iterations: Option<usize>,
    /// MPTG cycles K in the objective; overrides `rollout.cycles`.
    #[arg(long)]
    pub cycles: Option<usize>,
    /// Cycles of the before/after open-loop evaluation (Table 2 uses 20 jumps).
    #[arg(long, default_value_t = 20)]
    pub eval_cycles: usize,
    /// Robot URDF; default our bundled A1.
    #[arg(long)]
    pub urdf: Option<PathBuf>,
    /// Optimise the expected objective over the `[robust]` scenario set (perturbed friction,
    /// Kp, contact stiffness, residual and reset noise); sets `robust.enabled`, and `params =
    /// "times_and_positions"` unless the config or `--params` chooses.
    #[arg(long)]
    pub robust: bool,
    /// Scenarios of the robust objective (nominal included); overrides `robust.scenarios`.
    /// Needs `--robust`.
    #[arg(long)]
    pub scenarios: Option<usize>,
    /// How the SCP differentiates the objective: `adjoint` (default: backward pass over the
    /// stored trajectory, the fastest), `dual` (forward-mode dual numbers) or `fd` (central
    /// differences); overrides `scp.gradient`.
    #[arg(long, value_enum)]
    pub gradient: Option<GradientArg>,
}

/// `--gradient` values.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum GradientArg {
    /// Adjoint (reverse) mode.
    Adjoint,
    /// Forward-mode dual numbers.
    Dual,
    /// Central finite differences.
    Fd,
}

impl From<GradientArg> for GradientMode {
    fn from(g: GradientArg) -> Self {
        match g {
            GradientArg::Adjoint => GradientMode::Adjoint,
            GradientArg::Dual => GradientMode::Dual,
            GradientArg::Fd => GradientMode::Fd,
        }
    }
}

fn terms_json(t: &Terms<f64>) -> Value {
    json!({
        "objective": t.objective,
        "apex_soft": t.apex,
        "distance_per_cycle": t.distance,
        "attitude": t.attitude,
        "torque_excess": t.torque_excess,
        "non_foot": t.non_foot,
        "torque_ratio_soft_max": t.torque_ratio,
        "terminal": t.terminal,
        "clearance_soft_min": t.clearance,
        "fall_lost": t.fall,
    })
}

/// Table-2 metrics of a traced open-loop rollout through the environment's [`JumpTracker`]
/// (the first row is the settled start); the episode ends at the first fall. The support
/// height is the terrain's under the trunk (the trace has no foot positions; on the platform
/// task the env uses the feet's centroid, the same box a trunk-length away at most), and on
/// the platform task Table 3's checkpoints are scored.
fn jump_metrics(trace: &[TraceRow], js: &JumpSettings, terrain: &Terrain) -> JumpMetrics {
    let mut tracker = JumpTracker::new(js.stages.contact_force, js.stages.liftoff_time);
    let support = |r: &TraceRow| terrain.height_at(r.x, r.y).unwrap_or(0.0);
    tracker.reset(0.0, [trace[0].x, trace[0].y], support(&trace[0]));
    for r in &trace[1..] {
        tracker.update(&TrackSample {
            t: r.t,
            pos: [r.x, r.y, r.z],
            foot_forces: r.foot_forces,
            support_height: support(r),
        });
        if r.non_foot_contacts > js.fall_contacts {
            tracker.fall(r.t);
            break;
        }
    }
    let p = &js.platform;
    let platform =
        (js.task == Task::Platform).then_some((p.height, p.tolerance, p.ground_jumps_after));
    tracker.metrics(platform)
}

fn write_log(path: &Path, log: &[IterationLog]) -> Result<()> {
    let mut f =
        std::fs::File::create(path).with_context(|| format!("cannot write {}", path.display()))?;
    writeln!(
        f,
        "iteration,objective,merit,grad_norm,step,trust_radius,predicted,actual,ratio,accepted,violation,status"
    )?;
    for l in log {
        writeln!(
            f,
            "{},{:.10e},{:.10e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{},{:.6e},\"{}\"",
            l.iteration,
            l.objective,
            l.merit,
            l.grad_norm,
            l.step,
            l.trust_radius,
            l.predicted,
            l.actual,
            l.ratio,
            l.accepted,
            l.violation,
            l.status.replace('"', "'")
        )?;
    }
    Ok(())
}

/// The task named by `--task`.
fn task_of(name: &str) -> Result<Task> {
    match name {
        "plane" => Ok(Task::Plane),
        "platform" => Ok(Task::Platform),
        other => bail!("--task `{other}`: unknown task (expected `plane` or `platform`)"),
    }
}

/// The task's simulation: the jump task's settings with its terrain (the platform's box).
fn task_sim(js: &JumpSettings) -> SimSettings {
    let mut sim = js.sim.clone();
    if js.task == Task::Platform {
        sim.terrain.boxes.push(js.platform.box_spec(0.0));
    }
    sim
}

/// The starting main points: `--main-points`, or the task's default prior.
fn start_points(args: &OptimizeArgs, js: &JumpSettings) -> Result<(MainPoints, String)> {
    match &args.main_points {
        Some(p) => Ok((MainPoints::from_toml_file(p)?, p.display().to_string())),
        None => Ok((
            js.main_points.clone(),
            format!("the {} task's default main points", js.task.name()),
        )),
    }
}

/// The optimiser settings: `--config` (or the defaults), the rollout keys it leaves out taken
/// from the jump task `js`, then the command-line overrides; validated.
fn load_config(args: &OptimizeArgs, js: &JumpSettings, period: f64) -> Result<OptimizeConfig> {
    let (mut config, raw) = match &args.config {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read config {}", p.display()))?;
            let raw: toml::Table = toml::from_str(&text)
                .with_context(|| format!("config {} is not valid TOML", p.display()))?;
            (
                OptimizeConfig::from_toml_str(&text, &format!("`{}`", p.display()))?,
                raw,
            )
        }
        None => (OptimizeConfig::default(), toml::Table::new()),
    };
    let rollout_has = |k: &str| {
        raw.get("rollout")
            .and_then(|r| r.as_table())
            .is_some_and(|r| r.contains_key(k))
    };
    let r = &mut config.rollout;
    if !rollout_has("velocity_feedforward") {
        r.velocity_feedforward = js.velocity_feedforward;
    }
    if !rollout_has("settle_time") {
        r.settle_time = js.settle_time;
    }
    if !rollout_has("stand_clearance") {
        r.stand_clearance = js.spawn_clearance;
    }
    if !rollout_has("clock") {
        r.clock = js.clock;
    }
    if !rollout_has("contact_force") {
        r.contact_force = js.stages.contact_force;
    }
    if !rollout_has("fall_contacts") {
        r.fall_contacts = js.fall_contacts;
    }
    if !rollout_has("control_dt") {
        r.control_dt = js.control_dt;
    }
    if args.scenarios.is_some() && !args.robust {
        bail!("--scenarios needs --robust");
    }
    if args.robust {
        config.robust.enabled = true;
        if !raw.contains_key("params") && args.params.is_none() {
            config.params = ParamSet::TimesAndPositions;
        }
    }
    if let Some(n) = args.scenarios {
        config.robust.scenarios = n;
    }
    if let Some(p) = &args.params {
        config.params = match p.as_str() {
            "times" => ParamSet::Times,
            "times_and_positions" => ParamSet::TimesAndPositions,
            other => bail!("--params `{other}`: expected `times` or `times_and_positions`"),
        };
    }
    if let Some(n) = args.iterations {
        config.scp.max_iterations = n;
    }
    if let Some(k) = args.cycles {
        config.rollout.cycles = k;
    }
    if let Some(g) = args.gradient {
        config.scp.gradient = g.into();
    }
    config.objective().validate()?;
    config.scp.validate()?;
    config.scp.check_feasible(period)?;
    Ok(config)
}

/// The SCP with a progress line per iteration and the last accepted main points rewritten to
/// `checkpoint` after every accepted step.
fn run_scp(objective: &Objective, config: &OptimizeConfig, checkpoint: &Path) -> Result<ScpResult> {
    let mut last_tick = std::time::Instant::now();
    let result = optimize_with(objective, &config.scp, |l| {
        let now = std::time::Instant::now();
        let secs = (now - last_tick).as_secs_f64();
        last_tick = now;
        if l.accepted
            && let Ok(p) = config.params.apply(objective.base(), &l.theta)
            && let Err(e) = std::fs::write(checkpoint, p.to_toml_string())
        {
            eprintln!("warning: cannot write {}: {e}", checkpoint.display());
        }
        eprintln!(
            "  it {:>3} ({secs:.1} s): J {:+.6} |∇J| {:.3e} Δ {:.4} step {:.4} pred {:.3e} ared {:.3e} {} [{}]",
            l.iteration,
            l.objective,
            l.grad_norm,
            l.trust_radius,
            l.step,
            l.predicted,
            l.actual,
            if l.accepted { "accepted" } else { "rejected" },
            l.status
        )
    })?;
    for r in &result.relaxed_gaps {
        eprintln!("warning: the start's gap {r}");
    }
    if let lunar_opt::Termination::Solver { iteration, status } = &result.termination {
        eprintln!(
            "warning: Clarabel returned {status} at iteration {iteration}; kept the last accepted main points"
        );
    }
    Ok(result)
}

/// Writes the refined main points (validated, re-read) with a header naming the start.
fn write_refined(
    out: &Path,
    from: &str,
    config: &OptimizeConfig,
    result: &ScpResult,
) -> Result<()> {
    Mptg::new(result.points.clone(), LegGeometry::a1())
        .context("refined main points failed validation")?;
    let path = out.join("main_points.toml");
    let header = format!(
        "# MPTG main points refined by `lunar-leap optimize` from {from} ({} parameters, {} \
         iterations, termination {:?}).\n# J {:.6} → {:.6}. Format: assets/mptg/default.toml.\n\n",
        config.params.name(),
        result.log.len(),
        result.termination,
        result.initial.objective,
        result.last.objective
    );
    std::fs::write(&path, header + &result.points.to_toml_string())
        .with_context(|| format!("cannot write {}", path.display()))?;
    MainPoints::from_toml_file(&path).context("re-reading the refined main points")?;
    Ok(())
}

/// Every scenario's terms before and after (the robust objective), or null.
fn per_scenario(
    start: &Objective,
    refined: &MainPoints,
    model: &Model<f64>,
    sim: &SimSettings,
    config: &OptimizeConfig,
) -> Result<Value> {
    if !config.robust.enabled {
        return Ok(Value::Null);
    }
    let after = Objective::new(
        model.clone(),
        sim.clone(),
        config.objective(),
        refined.clone(),
        LegGeometry::a1(),
    )?;
    let b = start.scenario_values(&start.theta0())?;
    let a = after.scenario_values(&after.theta0())?;
    Ok(Value::Array(
        b.iter()
            .zip(&a)
            .zip(start.scenarios())
            .map(|((b, a), s)| {
                json!({
                    "friction": s.friction,
                    "kp_scale": s.kp_scale,
                    "stiffness_scale": s.stiffness_scale,
                    "residual_noise": s.residual_noise,
                    "before": terms_json(b),
                    "after": terms_json(a),
                })
            })
            .collect(),
    ))
}

/// The nominal open-loop rollout of `points` over `cycles` cycles: its terms and trace.
fn open_loop(
    points: &MainPoints,
    model: &Model<f64>,
    sim: &SimSettings,
    config: &OptimizeConfig,
    cycles: usize,
) -> Result<(Terms<f64>, Vec<TraceRow>)> {
    let mut cfg = config.objective();
    cfg.rollout.cycles = cycles;
    cfg.rollout.duration = None;
    cfg.robust.enabled = false;
    let obj = Objective::new(
        model.clone(),
        sim.clone(),
        cfg,
        points.clone(),
        LegGeometry::a1(),
    )?;
    Ok(obj.trace(&obj.theta0())?)
}

/// The constraint check of the returned main points (eq. (6) at d = 0).
fn constraints_json(refined: &MainPoints, config: &OptimizeConfig, result: &ScpResult) -> Value {
    let t: Vec<f64> = refined.points.iter().map(|p| p.t).collect();
    let gaps: Vec<f64> = t
        .windows(2)
        .map(|w| w[1] - w[0])
        .chain([refined.period - t[t.len() - 1]])
        .collect();
    json!({
        "min_gap": config.scp.min_gap,
        "smallest_gap_found": gaps.iter().copied().fold(f64::INFINITY, f64::min),
        "gap_floors": result.gap_floors,
        "relaxed_gaps": result.relaxed_gaps,
        "times_ordered_with_gap": t[0] >= 0.0
            && gaps.iter().zip(&result.gap_floors).all(|(g, f)| *g >= f * (1.0 - 1e-6)),
        "torque_ratio_limit": config.scp.torque_ratio_limit,
        "torque_ratio_soft_max": result.last.torque_ratio,
        "torque_limit_satisfied": result.last.torque_ratio <= config.scp.torque_ratio_limit,
        "mptg_validation": "passed",
    })
}

/// `objective.png`, `trunk_height.png` (first three cycles) and `foot_trajectory.png`.
fn plots(
    out: &Path,
    result: &ScpResult,
    traces: (&[TraceRow], &[TraceRow]),
    steps_per_cycle: usize,
    hand: &Mptg,
    refined: &Mptg,
) -> Result<()> {
    let mut it: Vec<(f64, f64)> = result
        .log
        .iter()
        .map(|l| (l.iteration as f64, l.objective))
        .collect();
    it.push(((result.log.len() + 1) as f64, result.last.objective));
    line_plot(
        &out.join("objective.png"),
        "SCP: open-loop objective J at the start of each iteration",
        "iteration",
        "J (lower is better)",
        &[Series {
            label: "J(θ_k)".into(),
            points: it,
        }],
        &[],
    )?;
    let (btrace, atrace) = traces;
    let show = (3 * steps_per_cycle).min(btrace.len()).min(atrace.len());
    let z = |tr: &[TraceRow]| tr[1..show].iter().map(|r| (r.t, r.z)).collect::<Vec<_>>();
    line_plot(
        &out.join("trunk_height.png"),
        "Open-loop trunk height, first three cycles",
        "t (s)",
        "trunk z (m)",
        &[
            Series {
                label: "hand MPTG".into(),
                points: z(btrace),
            },
            Series {
                label: "optimised MPTG".into(),
                points: z(atrace),
            },
        ],
        &[],
    )?;
    let foot = |m: &Mptg, pick: fn(&lunar_mptg::Sample) -> f64| {
        m.sample(600)
            .iter()
            .map(|s| (s.t, pick(s)))
            .collect::<Vec<_>>()
    };
    let series = |label: &str, m: &Mptg, pick: fn(&lunar_mptg::Sample) -> f64| Series {
        label: label.into(),
        points: foot(m, pick),
    };
    line_plot(
        &out.join("foot_trajectory.png"),
        "Foot trajectory in the thigh frame over one period",
        "t (s)",
        "foot position (m)",
        &[
            series("z hand", hand, |s| s.z),
            series("z optimised", refined, |s| s.z),
            series("x hand", hand, |s| s.x),
            series("x optimised", refined, |s| s.x),
        ],
        &[],
    )?;
    Ok(())
}

/// Runs `lunar-leap optimize`.
pub fn run(args: OptimizeArgs) -> Result<()> {
    let task = task_of(&args.task)?;
    if args.eval_cycles == 0 {
        bail!("--eval-cycles must be ≥ 1");
    }
    let js = JumpSettings::for_task(task);
    let (points, from) = start_points(&args, &js)?;
    let geometry = LegGeometry::a1();
    let hand =
        Mptg::new(points.clone(), geometry).with_context(|| format!("main points {from}"))?;
    let config = load_config(&args, &js, points.period)?;
    let model = common::robot(args.urdf.as_deref())?;
    let sim = task_sim(&js);
    let objective = Objective::new(
        model.clone(),
        sim.clone(),
        config.objective(),
        points.clone(),
        geometry,
    )?;
    common::create_dir(&args.out)?;
    eprintln!(
        "optimize ({} task): {} parameters ({}), K = {} cycles (≤ {} steps per rollout), {} \
         scenario(s), ≤ {} iterations, {} gradient",
        task.name(),
        config.params.len(),
        config.params.name(),
        config.rollout.cycles,
        objective.n_steps(),
        objective.scenarios().len(),
        config.scp.max_iterations,
        config.scp.gradient.name()
    );
    let started = std::time::Instant::now();
    let result = run_scp(
        &objective,
        &config,
        &args.out.join("checkpoint_main_points.toml"),
    )?;
    let refined = result.points.clone();
    write_refined(&args.out, &from, &config, &result)?;
    write_log(&args.out.join("iterations.csv"), &result.log)?;
    let seconds = started.elapsed().as_secs_f64();

    // before/after: the scenarios, and the nominal open loop over eval_cycles
    let per_scenario = per_scenario(&objective, &refined, &model, &sim, &config)?;
    let (bt, btrace) = open_loop(&points, &model, &sim, &config, args.eval_cycles)?;
    let (at, atrace) = open_loop(&refined, &model, &sim, &config, args.eval_cycles)?;
    let terrain = Terrain::new(&sim.terrain);
    let (bm, am) = (
        jump_metrics(&btrace, &js, &terrain),
        jump_metrics(&atrace, &js, &terrain),
    );
    let bo = lunar_opt::OpenLoopMetrics::from_trace(&btrace[1..], js.sim.dt, btrace[0].x);
    let ao = lunar_opt::OpenLoopMetrics::from_trace(&atrace[1..], js.sim.dt, atrace[0].x);
    let summary = json!({
        "constraints": constraints_json(&refined, &config, &result),
        "task": task.name(),
        "main_points_in": from,
        "params": config.params.name(),
        "cycles_objective": config.rollout.cycles,
        "eval_cycles": args.eval_cycles,
        "termination": format!("{:?}", result.termination),
        "iterations": result.log.len(),
        "accepted_steps": result.log.iter().filter(|l| l.accepted).count(),
        "rollouts": result.rollouts,
        "gradients": result.gradients,
        "scenarios": objective.scenarios().len(),
        "seconds": seconds,
        "seconds_per_iteration": seconds / result.log.len().max(1) as f64,
        "per_scenario": per_scenario,
        "gradient_mode": config.scp.gradient.name(),
        "objective": {"before": terms_json(&result.initial), "after": terms_json(&result.last)},
        "open_loop_objective": {"before": terms_json(&bt), "after": terms_json(&at)},
        "jump_metrics": {"before": bm, "after": am},
        "cycle_metrics": {"before": bo, "after": ao},
        "main_points": {"before": points, "after": refined},
        "config": config,
    });
    let mpath = args.out.join("metrics.json");
    std::fs::write(&mpath, serde_json::to_string_pretty(&summary)?)
        .with_context(|| format!("cannot write {}", mpath.display()))?;
    let steps_per_cycle = (points.period / js.sim.dt).round() as usize;
    let opt_mptg = Mptg::new(refined, geometry)?;
    plots(
        &args.out,
        &result,
        (&btrace, &atrace),
        steps_per_cycle,
        &hand,
        &opt_mptg,
    )?;
    println!(
        "J {:+.6} → {:+.6} ({} iterations, {:?}); open loop over {} cycles: apex {:.3} ± {:.3} → {:.3} ± {:.3} m, distance {:.3} ± {:.3} → {:.3} ± {:.3} m, jumps {} → {}, fell {} → {}",
        result.initial.objective,
        result.last.objective,
        result.log.len(),
        result.termination,
        args.eval_cycles,
        bm.apex.mean,
        bm.apex.std,
        am.apex.mean,
        am.apex.std,
        bm.distance.mean,
        bm.distance.std,
        am.distance.mean,
        am.distance.std,
        bm.jumps.len(),
        am.jumps.len(),
        bm.fell,
        am.fell
    );
    println!("wrote {}", args.out.display());
    Ok(())
}

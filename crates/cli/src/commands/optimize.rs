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
//! The rollout starts and runs as the plane task's episodes do (`lunar_env::JumpSettings`: jump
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
use lunar_mptg::{LegGeometry, MainPoints, Mptg};
use lunar_opt::{
    GradientMode, IterationLog, Objective, OptimizeConfig, ParamSet, Terms, TraceRow,
    scp::optimize_with,
};
use serde_json::{Value, json};

use crate::commands::common;
use crate::plot::{Series, line_plot};

/// Arguments of `lunar-leap optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The starting main points (TOML, the format of assets/mptg/default.toml).
    #[arg(long)]
    pub main_points: PathBuf,
    /// The task whose open-loop objective is optimised (only `plane`).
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
/// (flat ground: support height 0; the first row is the settled start); the episode ends at
/// the first fall.
fn jump_metrics(trace: &[TraceRow], js: &JumpSettings) -> JumpMetrics {
    let mut tracker = JumpTracker::new(js.stages.contact_force, js.stages.liftoff_time);
    tracker.reset(0.0, [trace[0].x, trace[0].y], 0.0);
    for r in &trace[1..] {
        tracker.update(&TrackSample {
            t: r.t,
            pos: [r.x, r.y, r.z],
            foot_forces: r.foot_forces,
            support_height: 0.0,
        });
        if r.non_foot_contacts > js.fall_contacts {
            tracker.fall(r.t);
            break;
        }
    }
    tracker.metrics(None)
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

/// Runs `lunar-leap optimize`.
pub fn run(args: OptimizeArgs) -> Result<()> {
    let task = match args.task.as_str() {
        "plane" => Task::Plane,
        "platform" => bail!(
            "--task platform: `optimize` refines the open-loop plane jump only (use --task plane)"
        ),
        other => bail!("--task `{other}`: unknown task (expected `plane`)"),
    };
    if args.eval_cycles == 0 {
        bail!("--eval-cycles must be ≥ 1");
    }
    let points = MainPoints::from_toml_file(&args.main_points)?;
    let geometry = LegGeometry::a1();
    let hand = Mptg::new(points.clone(), geometry)
        .with_context(|| format!("main points {}", args.main_points.display()))?;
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
    let js = JumpSettings::for_task(task);
    let rollout_has = |k: &str| {
        raw.get("rollout")
            .and_then(|r| r.as_table())
            .is_some_and(|r| r.contains_key(k))
    };
    if !rollout_has("velocity_feedforward") {
        config.rollout.velocity_feedforward = js.velocity_feedforward;
    }
    if !rollout_has("settle_time") {
        config.rollout.settle_time = js.settle_time;
    }
    if !rollout_has("stand_clearance") {
        config.rollout.stand_clearance = js.spawn_clearance;
    }
    if !rollout_has("clock") {
        config.rollout.clock = js.clock;
    }
    if !rollout_has("contact_force") {
        config.rollout.contact_force = js.stages.contact_force;
    }
    if !rollout_has("fall_contacts") {
        config.rollout.fall_contacts = js.fall_contacts;
    }
    if !rollout_has("control_dt") {
        config.rollout.control_dt = js.control_dt;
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
    config.scp.check_feasible(points.period)?;
    let model = common::robot(args.urdf.as_deref())?;
    let objective = Objective::new(
        model.clone(),
        js.sim.clone(),
        config.objective(),
        points.clone(),
        geometry,
    )?;
    common::create_dir(&args.out)?;
    eprintln!(
        "optimize: {} parameters ({}), K = {} cycles (≤ {} steps per rollout), {} scenario(s), \
         ≤ {} iterations, {} gradient",
        config.params.len(),
        config.params.name(),
        config.rollout.cycles,
        objective.n_steps(),
        objective.scenarios().len(),
        config.scp.max_iterations,
        config.scp.gradient.name()
    );
    let started = std::time::Instant::now();
    let mut last_tick = started;
    let checkpoint = args.out.join("checkpoint_main_points.toml");
    let result = optimize_with(&objective, &config.scp, |l| {
        let now = std::time::Instant::now();
        let secs = (now - last_tick).as_secs_f64();
        last_tick = now;
        if l.accepted
            && let Ok(p) = config.params.apply(objective.base(), &l.theta)
            && let Err(e) = std::fs::write(&checkpoint, p.to_toml_string())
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
    // refined main points
    let refined = result.points.clone();
    Mptg::new(refined.clone(), geometry).context("refined main points failed validation")?;
    let toml_path = args.out.join("main_points.toml");
    let header = format!(
        "# MPTG main points refined by `lunar-leap optimize` from {} ({} parameters, {} \
         iterations, termination {:?}).\n# J {:.6} → {:.6}. Format: assets/mptg/default.toml.\n\n",
        args.main_points.display(),
        config.params.name(),
        result.log.len(),
        result.termination,
        result.initial.objective,
        result.last.objective
    );
    std::fs::write(&toml_path, header + &refined.to_toml_string())
        .with_context(|| format!("cannot write {}", toml_path.display()))?;
    MainPoints::from_toml_file(&toml_path).context("re-reading the refined main points")?;
    write_log(&args.out.join("iterations.csv"), &result.log)?;

    // before/after open-loop evaluation over eval_cycles
    let seconds = started.elapsed().as_secs_f64();
    let per_scenario = if config.robust.enabled {
        let after_robust = Objective::new(
            model.clone(),
            js.sim.clone(),
            config.objective(),
            refined.clone(),
            geometry,
        )?;
        let b = objective.scenario_values(&objective.theta0())?;
        let a = after_robust.scenario_values(&after_robust.theta0())?;
        Value::Array(
            b.iter()
                .zip(&a)
                .zip(objective.scenarios())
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
        )
    } else {
        Value::Null
    };
    // the before/after evaluation runs the nominal task only
    let mut eval_cfg = config.objective();
    eval_cfg.rollout.cycles = args.eval_cycles;
    eval_cfg.rollout.duration = None;
    eval_cfg.robust.enabled = false;
    let before_obj = Objective::new(
        model.clone(),
        js.sim.clone(),
        eval_cfg.clone(),
        points.clone(),
        geometry,
    )?;
    let after_obj = Objective::new(model, js.sim.clone(), eval_cfg, refined.clone(), geometry)?;
    let (bt, btrace) = before_obj.trace(&before_obj.theta0())?;
    let (at, atrace) = after_obj.trace(&after_obj.theta0())?;
    let spc = (points.period / js.sim.dt).round() as usize;
    let bm = jump_metrics(&btrace, &js);
    let am = jump_metrics(&atrace, &js);
    let bo = lunar_opt::OpenLoopMetrics::from_trace(&btrace[1..], js.sim.dt, btrace[0].x);
    let ao = lunar_opt::OpenLoopMetrics::from_trace(&atrace[1..], js.sim.dt, atrace[0].x);
    // constraint check of the returned main points (eq. (6) at d = 0)
    let t: Vec<f64> = refined.points.iter().map(|p| p.t).collect();
    let min_gap_found = t
        .windows(2)
        .map(|w| w[1] - w[0])
        .chain([refined.period - t[t.len() - 1]])
        .fold(f64::INFINITY, f64::min);
    let constraints = json!({
        "min_gap": config.scp.min_gap,
        "smallest_gap_found": min_gap_found,
        "gap_floors": result.gap_floors,
        "relaxed_gaps": result.relaxed_gaps,
        "times_ordered_with_gap": t[0] >= 0.0
            && t.windows(2)
                .map(|w| w[1] - w[0])
                .chain([refined.period - t[t.len() - 1]])
                .zip(&result.gap_floors)
                .all(|(g, f)| g >= f * (1.0 - 1e-6)),
        "torque_ratio_limit": config.scp.torque_ratio_limit,
        "torque_ratio_soft_max": result.last.torque_ratio,
        "torque_limit_satisfied": result.last.torque_ratio <= config.scp.torque_ratio_limit,
        "mptg_validation": "passed",
    });
    let summary = json!({
        "constraints": constraints,
        "task": task.name(),
        "main_points_in": args.main_points.display().to_string(),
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

    // plots
    let it: Vec<(f64, f64)> = result
        .log
        .iter()
        .map(|l| (l.iteration as f64, l.objective))
        .collect();
    let mut final_pt = it.clone();
    final_pt.push(((result.log.len() + 1) as f64, result.last.objective));
    line_plot(
        &args.out.join("objective.png"),
        "SCP: open-loop objective J at the start of each iteration",
        "iteration",
        "J (lower is better)",
        &[Series {
            label: "J(θ_k)".into(),
            points: final_pt,
        }],
        &[],
    )?;
    let show = (3 * spc).min(btrace.len()).min(atrace.len());
    let z = |tr: &[TraceRow]| tr[1..show].iter().map(|r| (r.t, r.z)).collect::<Vec<_>>();
    line_plot(
        &args.out.join("trunk_height.png"),
        "Open-loop trunk height, first three cycles",
        "t (s)",
        "trunk z (m)",
        &[
            Series {
                label: "hand MPTG".into(),
                points: z(&btrace),
            },
            Series {
                label: "optimised MPTG".into(),
                points: z(&atrace),
            },
        ],
        &[],
    )?;
    let opt_mptg = Mptg::new(refined, geometry)?;
    let foot = |m: &Mptg, pick: fn(&lunar_mptg::Sample) -> f64| {
        m.sample(600)
            .iter()
            .map(|s| (s.t, pick(s)))
            .collect::<Vec<_>>()
    };
    line_plot(
        &args.out.join("foot_trajectory.png"),
        "Foot trajectory in the thigh frame over one period",
        "t (s)",
        "foot position (m)",
        &[
            Series {
                label: "z hand".into(),
                points: foot(&hand, |s| s.z),
            },
            Series {
                label: "z optimised".into(),
                points: foot(&opt_mptg, |s| s.z),
            },
            Series {
                label: "x hand".into(),
                points: foot(&hand, |s| s.x),
            },
            Series {
                label: "x optimised".into(),
                points: foot(&opt_mptg, |s| s.x),
            },
        ],
        &[],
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

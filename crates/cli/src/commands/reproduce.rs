//! `lunar-leap reproduce`: the project's headline in one command. On its defaults it reads the
//! headline spec `results/3m-drl/headline.toml` (see [`crate::commands::headline`]): per seed,
//! the committed plane run (PPO on the 6.05 m push, its selected and last policy files) and
//! platform run, evaluated over `--episodes` episodes on seeds the runs never saw (`--seed`,
//! default 1000), each next to MPTG alone on the same episodes, with the best sustained open
//! loop, and prints / writes the paper's Table 2 (plane: jump height and distance over 20
//! consecutive jumps, falls) and Table 3 (platform: landed on the box, jumped off, kept
//! jumping, on every box of the spec) beside the paper's own numbers. `--runs DIR…` (or a spec
//! with `runs = [...]`) evaluates runs trained on both tasks instead, with their kept best
//! policies: the SAC headline of `results/history/3m-drl-sac/`. Everything goes under `--out`
//! (default `runs/reproduce`): `table.md` (or `--table`), the training curves, and one
//! directory per evaluation with its `metrics.json` and figures; the committed runs are only
//! read (`--overwrite` to write into committed results, e.g. to refresh the committed tables).
//! With `--train` the headline's runs are first trained from scratch (the spec's `[train]`
//! chain and the snapshot selection on validation seeds, into `--out`, default `runs/headline`;
//! with `--runs`, `--config` into the K-th directory with seed K), resumed when interrupted,
//! and those runs are evaluated.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use lunar_env::JumpSummary;

use crate::commands::common::{refuse_tracked_dir, refuse_tracked_file};
use crate::commands::eval::{EvalArgs, Report, TaskReport, evaluate_run, read_log};
use crate::commands::headline::{Headline, Split};
use crate::commands::headline_report::{Episodes, PAPER_PLANE, evaluate};
use crate::commands::headline_train::train_headline;
use crate::commands::train::{TrainArgs, run as train_run};
use crate::plot::{Series, line_plot};

/// The headline spec `reproduce` reads on its defaults.
pub const DEFAULT_HEADLINE: &str = "results/3m-drl/headline.toml";

/// `reproduce` arguments.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// The headline spec (TOML, or a directory holding `headline.toml`). Default
    /// `results/3m-drl/headline.toml`.
    #[arg(long, conflicts_with = "runs")]
    pub headline: Option<PathBuf>,
    /// Run directories trained on both tasks, one per seed, instead of a headline spec (e.g.
    /// the SAC headline `results/history/3m-drl-sac/seed0 …`).
    #[arg(long, num_args = 1..)]
    pub runs: Vec<PathBuf>,
    /// Evaluation episodes per task and run.
    #[arg(long, default_value_t = 10)]
    pub episodes: u64,
    /// Seed of the first evaluation episode (S, S+1, …).
    #[arg(long, default_value_t = 1000)]
    pub seed: u64,
    /// Jumps per episode.
    #[arg(long, default_value_t = 20)]
    pub jumps: usize,
    /// With `--runs`: evaluate each run's last policy instead of its kept best
    /// (`policy_best.safetensors`). The headline's Table 2 shows both already.
    #[arg(long)]
    pub last: bool,
    /// Where the tables go (default: `table.md` in `--out`).
    #[arg(long)]
    pub table: Option<PathBuf>,
    /// Everything written goes under this directory: the table, the training curves, and one
    /// subdirectory per run with its metrics and figures. Default `runs/reproduce`
    /// (with `--train`: `runs/headline`, the trained runs and their evaluations; with
    /// `--train --runs`: `runs/3m-drl`, the evaluations).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Allow writing into directories holding committed (git-tracked) files.
    #[arg(long)]
    pub overwrite: bool,
    /// Train the headline's runs from scratch first (the spec's `[train]` chain and snapshot
    /// selection, into `--out`; with `--runs`: `--config` into the K-th run directory with
    /// seed K), resuming an interrupted one.
    #[arg(long)]
    pub train: bool,
    /// The training config of `--train --runs`.
    #[arg(long, default_value = "assets/train/3m-drl.toml")]
    pub config: PathBuf,
    /// Skip the PNG plots.
    #[arg(long)]
    pub no_plots: bool,
}

/// Run `reproduce`.
pub fn run(args: ReproduceArgs) -> Result<()> {
    if !args.runs.is_empty() {
        let runs = args.runs.clone();
        return run_both(args, runs);
    }
    let spec = args
        .headline
        .clone()
        .unwrap_or_else(|| PathBuf::from(DEFAULT_HEADLINE));
    match Headline::read(&spec)? {
        Headline::Runs(runs) => run_both(args, runs),
        Headline::Split(h) => run_split(&args, &h),
    }
}

/// `reproduce` on a per-seed headline spec.
fn run_split(args: &ReproduceArgs, h: &Split) -> Result<()> {
    if args.last {
        bail!(
            "--last applies to --runs: the headline's Table 2 shows each seed's last plane \
             policy beside its selected one"
        );
    }
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(if args.train {
            "runs/headline"
        } else {
            "runs/reproduce"
        })
    });
    let table = args.table.clone().unwrap_or_else(|| out.join("table.md"));
    refuse_tracked_dir(&out, args.overwrite)?;
    refuse_tracked_file(&table, args.overwrite)?;
    let ep = Episodes {
        episodes: args.episodes,
        seed: args.seed,
        jumps: args.jumps,
    };
    if ep.episodes == 0 || ep.jumps == 0 {
        bail!("--episodes and --jumps must be > 0");
    }
    let trained;
    let h = if args.train {
        trained = train_headline(h, &out, ep)?;
        &trained
    } else {
        h
    };
    let text = evaluate(h, ep, &out, args.no_plots, args.overwrite)?;
    write_table(&table, &text)
}

fn write_table(table: &Path, text: &str) -> Result<()> {
    if let Some(parent) = table.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
    }
    std::fs::write(table, text).with_context(|| format!("cannot write {}", table.display()))?;
    print!("{text}");
    println!("(written to {})", table.display());
    Ok(())
}

/// `reproduce` on runs trained on both tasks (`--runs`, or a spec's `runs`).
fn run_both(args: ReproduceArgs, given: Vec<PathBuf>) -> Result<()> {
    let args = ReproduceArgs {
        runs: given,
        ..args
    };
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(if args.train {
            "runs/3m-drl"
        } else {
            "runs/reproduce"
        })
    });
    let table = args.table.clone().unwrap_or_else(|| out.join("table.md"));
    refuse_tracked_dir(&out, args.overwrite)?;
    refuse_tracked_file(&table, args.overwrite)?;
    // with --train, the K-th run directory is trained with seed K
    let runs = args.runs.clone();
    if args.train {
        for (k, dir) in runs.iter().enumerate() {
            let resume = dir.join(lunar_rl::train::CHECKPOINT_FILE).exists();
            train_run(TrainArgs {
                config: Some(args.config.clone()),
                task: None,
                algo: None,
                seed: Some(k as u64),
                steps: None,
                out: Some(dir.clone()),
                resume,
                quiet: false,
                main_points: None,
                platform_main_points: None,
                init_from: None,
            })
            .with_context(|| format!("training seed {k}"))?;
        }
    }
    let mut reports = Vec::new();
    for dir in &runs {
        let name = run_name(dir);
        let eval = EvalArgs {
            settings: None,
            policy: None,
            run: dir.clone(),
            episodes: args.episodes,
            seed: args.seed,
            jumps: args.jumps,
            no_plots: args.no_plots,
            best: !args.last && dir.join(lunar_rl::BEST_POLICY_FILE).exists(),
            out: Some(out.join(&name)),
            overwrite: args.overwrite,
        };
        let report =
            evaluate_run(&eval).with_context(|| format!("evaluating {}", dir.display()))?;
        eprintln!(
            "evaluated {} ({} steps)",
            dir.display(),
            report.trained_steps
        );
        reports.push((name, eval.best, report));
    }
    if !args.no_plots {
        curves(&runs, &table)?;
    }
    write_table(&table, &tables(&reports, &args))
}

/// The training curves of every run (deterministic evaluation return per task against the
/// environment step; the paper's Fig. 16) in `training_curves.png` beside `table`.
fn curves(runs: &[PathBuf], table: &Path) -> Result<()> {
    let mut series = Vec::new();
    for dir in runs {
        let name = run_name(dir);
        let evals = read_log(&dir.join(lunar_rl::train::LOG_FILE), "charts/eval_return")?;
        for (k, pts) in evals.into_iter().enumerate() {
            series.push(Series {
                label: format!("{name} {}", ["plane", "platform"].get(k).unwrap_or(&"task")),
                points: pts,
            });
        }
    }
    let dir = table
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    line_plot(
        &dir.join("training_curves.png"),
        "3M-DRL training curves: deterministic evaluation return (cf. Fig. 16)",
        "environment step (both tasks together)",
        "evaluation return",
        &series,
        &[],
    )
}

/// A run's short name: its directory's last component.
fn run_name(dir: &std::path::Path) -> String {
    dir.file_name()
        .map_or_else(|| dir.display().to_string(), |n| n.to_string_lossy().into())
}

/// The table's run column: name, the step the task's policy is from, and whether it is the
/// kept best policy.
fn run_label(name: &str, t: &TaskReport, best: bool) -> String {
    let kept = if best { ", best" } else { "" };
    format!("{name} ({} steps{kept})", t.policy_step)
}

fn task<'a>(r: &'a Report, name: &str) -> Option<&'a TaskReport> {
    r.tasks.iter().find(|t| t.name == name)
}

fn pm(mean: Option<f64>, std: Option<f64>) -> String {
    match (mean, std) {
        (Some(m), Some(s)) => format!("{m:.3} ± {s:.3}"),
        _ => "no jump".into(),
    }
}

/// The return column: the policy's mean return and its return per second of episode against
/// MPTG alone's on the same episodes (an episode ends at the last jump, so a slower gait
/// collects more steps); MPTG alone's row: its return.
fn return_cell(t: &TaskReport, policy: bool) -> String {
    let per_s = |r: f64, s: Option<f64>| s.filter(|s| *s > 0.0).map(|s| r / s);
    let base = t.mptg_only_mean_return.unwrap_or(f64::NAN);
    if !policy {
        return format!("{base:.0}");
    }
    match (
        per_s(t.mean_return, t.mean_episode_s),
        per_s(base, t.mptg_only_mean_episode_s),
    ) {
        (Some(a), Some(b)) if b > 0.0 => {
            format!("{:.0} ({:+.2} %)", t.mean_return, 100.0 * (a / b - 1.0))
        }
        _ => format!("{:.0}", t.mean_return),
    }
}

fn plane_row(out: &mut String, policy: &str, run: &str, j: &JumpSummary, ret: &str, extra: &str) {
    let _ = writeln!(
        out,
        "| {policy} | {run} | {}/{} | {:.1} | {} | {} | {ret} | {extra} |",
        j.episodes - j.falls,
        j.episodes,
        j.mean_jumps,
        pm(j.mean_jump_height, j.jump_height_std),
        pm(j.mean_jump_distance, j.jump_distance_std),
    );
}

fn platform_row(out: &mut String, policy: &str, run: &str, j: &JumpSummary, ret: &str) {
    let c = |x: Option<usize>| x.map_or("–".into(), |n| format!("{n}/{}", j.episodes));
    let _ = writeln!(
        out,
        "| {policy} | {run} | {} | {} | {} | {}/{} | {ret} |",
        c(j.landed_on_platform),
        c(j.jumped_off),
        c(j.kept_jumping),
        j.falls,
        j.episodes
    );
}

/// The stages, in the order of the reward's `reward/<stage>/<term>` keys.
const STAGES: [&str; 4] = ["takeoff", "flight", "landing", "recovery"];

/// Sum of a stage's reward terms in a per-term map (per episode).
fn stage_sum(terms: &BTreeMap<String, f64>, stage: &str) -> f64 {
    let prefix = format!("reward/{stage}/");
    terms
        .iter()
        .filter(|(k, _)| k.starts_with(&prefix))
        .map(|(_, v)| v)
        .sum()
}

/// Where the residual acts (its RMS per stage) and what it earns there (each stage's reward,
/// policy − MPTG alone, per episode), for every run and task.
fn residual_table(reports: &[(String, bool, Report)]) -> String {
    let mut s = String::from(
        "\n## The residual: where it acts and what it earns\n\nPer run and task: the residual's \
         RMS in each stage (rad), and each stage's reward per episode, the policy's minus MPTG \
         alone's on the same episodes (`eval`'s `reward_terms`, by stage; the contact penalty \
         apart).\n\n| run | task | RMS takeoff / flight / landing / recovery (rad) | Δ takeoff | Δ flight | Δ landing | Δ recovery | Δ contact |\n|---|---|---|---|---|---|---|---|\n",
    );
    for (name, _, r) in reports {
        for t in &r.tasks {
            let (Some(rms), Some(a), Some(b)) = (
                &t.residual_rms_by_stage_rad,
                &t.reward_terms,
                &t.mptg_only_reward_terms,
            ) else {
                continue;
            };
            let rms: Vec<String> = STAGES
                .iter()
                .map(|k| format!("{:.4}", rms.get(*k).copied().unwrap_or(0.0)))
                .collect();
            let delta: Vec<String> = STAGES
                .iter()
                .map(|k| format!("{:+.1}", stage_sum(a, k) - stage_sum(b, k)))
                .collect();
            let contact = a.get("reward/contact").copied().unwrap_or(0.0)
                - b.get("reward/contact").copied().unwrap_or(0.0);
            let _ = writeln!(
                s,
                "| {name} | {} | {} | {} | {contact:+.1} |",
                t.name,
                rms.join(" / "),
                delta.join(" | ")
            );
        }
    }
    s
}

/// Tables 2 and 3 as Markdown.
fn tables(reports: &[(String, bool, Report)], args: &ReproduceArgs) -> String {
    let mut s = String::new();
    let seeds = format!(
        "{} episodes per run on seeds {}–{} (never seen in training), up to {} jumps each",
        args.episodes,
        args.seed,
        args.seed + args.episodes - 1,
        args.jumps
    );
    let _ = writeln!(
        s,
        "# 3M-DRL: the paper's Tables 2 and 3, reproduced\n\nWritten by `lunar-leap reproduce` \
         ({seeds}). \"3M-DRL (ours)\" is each run's {} policy; \"MPTG alone\" is the prior with a \
         zero residual on the same episodes.\n",
        if args.last {
            "last"
        } else {
            "kept best (or last)"
        }
    );
    let _ = writeln!(
        s,
        "## Table 2 — plane\n\n| policy | run | episodes without a fall | jumps per episode | jump height (m) | jump distance (m) | return (per s vs MPTG alone) | residual RMS / max (rad) |\n|---|---|---|---|---|---|---|---|"
    );
    let (h, hs, d, ds) = PAPER_PLANE;
    let _ = writeln!(
        s,
        "| 3M-DRL (paper) | one run | – | 20 | {h:.4} ± {hs:.4} | {d:.4} ± {ds:.4} | – | – |"
    );
    for (name, best, r) in reports {
        if let Some(t) = task(r, "plane")
            && let (Some(j), Some(b)) = (&t.jump, &t.mptg_only)
        {
            let extra = format!(
                "{:.4} / {:.4} (prior amplitude {:.3})",
                t.residual_rms_rad.unwrap_or(0.0),
                t.residual_max_rad.unwrap_or(0.0),
                t.prior_amplitude_rad.unwrap_or(0.0)
            );
            let label = run_label(name, t, *best);
            let (ret, base) = (return_cell(t, true), return_cell(t, false));
            plane_row(&mut s, "3M-DRL (ours)", &label, j, &ret, &extra);
            plane_row(&mut s, "MPTG alone", name, b, &base, "0");
        }
    }
    let _ = writeln!(
        s,
        "\n## Table 3 — platform (1 m box, near edge 0.8 m ahead)\n\n| policy | run | landed on the platform | jumped off | kept jumping | falls | return (per s vs MPTG alone) |\n|---|---|---|---|---|---|---|\n| 3M-DRL (paper) | one run | ✓ | ✓ | ✓ | – | – |"
    );
    for (name, best, r) in reports {
        if let Some(t) = task(r, "platform")
            && let (Some(j), Some(b)) = (&t.jump, &t.mptg_only)
        {
            let label = run_label(name, t, *best);
            platform_row(&mut s, "3M-DRL (ours)", &label, j, &return_cell(t, true));
            platform_row(&mut s, "MPTG alone", name, b, &return_cell(t, false));
        }
    }
    s + &residual_table(reports)
}

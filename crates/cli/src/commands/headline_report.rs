//! `reproduce` on a per-seed headline spec ([`Split`]): evaluates every seed's plane policies
//! (selected and last; again under the spec's `stress` when it has one) and platform policy
//! (on each box) next to MPTG alone on the same episodes, the open loops once per setting, and
//! writes the paper's Tables 2 and 3 with the paper's own figures. The evaluations run in
//! parallel (rayon) and each writes only under `out`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use lunar_env::{JumpSummary, Stats};
use rayon::prelude::*;

use crate::commands::eval::{EvalArgs, Report, TaskReport, evaluate_run, prior_alone, read_log};
use crate::commands::headline::{SeedSpec, Split};
use crate::plot::{Series, line_plot};

/// The paper's Table 2 row of 3M-DRL: mean ± std of jump height and distance (m), 20 jumps.
pub const PAPER_PLANE: (f64, f64, f64, f64) = (2.0012, 0.0575, 2.7421, 0.0705);

/// The episodes of every evaluation.
#[derive(Debug, Clone, Copy)]
pub struct Episodes {
    /// Episodes per evaluation.
    pub episodes: u64,
    /// First episode seed.
    pub seed: u64,
    /// Jumps per episode.
    pub jumps: usize,
}

/// One evaluation: which policy of which run, on which settings, into which directory.
struct Job {
    seed: usize,
    what: What,
    run: PathBuf,
    policy: PathBuf,
    settings: PathBuf,
    out: PathBuf,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum What {
    PlaneSelected,
    PlaneLast,
    StressSelected,
    StressLast,
    Platform(usize),
}

/// One seed's plane reports (`last` is `None` when the last policy is the selected one).
struct PlaneReports {
    selected: TaskReport,
    last: Option<TaskReport>,
}

/// One seed's reports: the plane, the plane under the stress (if the spec has one), each box.
struct SeedReports {
    plane: PlaneReports,
    stress: Option<PlaneReports>,
    platform: Vec<TaskReport>,
}

/// Table 2's open loops: each one's main points and its own settings (merged onto the runs').
type OpenLoops<'a> = Vec<(&'a Path, Option<&'a Path>)>;

fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

fn jobs(h: &Split, out: &Path) -> Vec<Job> {
    let mut jobs = Vec::new();
    for (k, s) in h.seeds.iter().enumerate() {
        let dir = out.join(&s.name);
        let plane = |what, policy: &Path, settings: &Path, name: &str| Job {
            seed: k,
            what,
            run: s.plane_run.clone(),
            policy: policy.to_path_buf(),
            settings: settings.to_path_buf(),
            out: dir.join(name),
        };
        let distinct = !same_file(&s.plane_selected, &s.plane_last);
        let mut blocks = vec![(&h.plane.settings, What::PlaneSelected, What::PlaneLast, "")];
        if let Some(st) = &h.plane.stress {
            blocks.push((
                &st.settings,
                What::StressSelected,
                What::StressLast,
                "-stress",
            ));
        }
        for (settings, selected, last, tag) in blocks {
            let name = |w: &str| format!("plane-{w}{tag}");
            jobs.push(plane(
                selected,
                &s.plane_selected,
                settings,
                &name("selected"),
            ));
            if distinct {
                jobs.push(plane(last, &s.plane_last, settings, &name("last")));
            }
        }
        for (b, bx) in h.platform.boxes.iter().enumerate() {
            jobs.push(Job {
                seed: k,
                what: What::Platform(b),
                run: s.platform_run.clone(),
                policy: s.platform_policy.clone(),
                settings: bx.settings.clone(),
                out: dir.join(format!("platform-{b}")),
            });
        }
    }
    jobs
}

fn eval_args(job: &Job, ep: Episodes, no_plots: bool, overwrite: bool) -> EvalArgs {
    EvalArgs {
        run: job.run.clone(),
        episodes: ep.episodes,
        seed: ep.seed,
        jumps: ep.jumps,
        no_plots,
        best: false,
        policy: Some(job.policy.clone()),
        out: Some(job.out.clone()),
        overwrite,
        settings: Some(job.settings.clone()),
    }
}

/// The one task of a one-task run's report.
fn only_task(r: Report, job: &Job) -> Result<TaskReport> {
    r.tasks
        .into_iter()
        .next()
        .with_context(|| format!("{}: no task evaluated", job.run.display()))
}

/// Evaluates the headline `h` on `ep` into `out` and returns Tables 2 and 3 (Markdown).
pub fn evaluate(
    h: &Split,
    ep: Episodes,
    out: &Path,
    no_plots: bool,
    overwrite: bool,
) -> Result<String> {
    let jobs = jobs(h, out);
    // the best sustained open loop, then `more_open_loops`, each on the episodes of a plane
    // job of seed 0: its plain settings, then the stress's
    let loops: OpenLoops = std::iter::once((h.plane.open_loop.as_path(), None))
        .chain(
            h.plane
                .more_open_loops
                .iter()
                .map(|o| (o.main_points.as_path(), o.settings.as_deref())),
        )
        .collect();
    let bases: Vec<&Job> = [What::PlaneSelected, What::StressSelected]
        .iter()
        .filter_map(|w| jobs.iter().find(|j| j.what == *w))
        .collect();
    let runs: Vec<(&Job, &Path, Option<&Path>)> = bases
        .iter()
        .flat_map(|j| loops.iter().map(move |&(p, st)| (*j, p, st)))
        .collect();
    // the policies' evaluations and the open loops, all in parallel
    let (done, open_loops) = rayon::join(
        || run_jobs(&jobs, ep, no_plots, overwrite),
        || {
            runs.par_iter()
                .map(|&(job, points, settings)| {
                    prior_alone(&eval_args(job, ep, true, overwrite), points, settings)
                        .with_context(|| format!("the open loop {}", points.display()))
                })
                .collect::<Result<Vec<_>>>()
        },
    );
    let seeds = by_seed(h, &done?)?;
    if !no_plots {
        curves(h, out)?;
    }
    let open_loops = open_loops?;
    let (plain, stressed) = open_loops.split_at(loops.len());
    Ok(tables(h, &seeds, plain, stressed, ep))
}

/// Every job's evaluation (each writes its own directory), with its seed and kind.
fn run_jobs(
    jobs: &[Job],
    ep: Episodes,
    no_plots: bool,
    overwrite: bool,
) -> Result<Vec<(usize, What, TaskReport)>> {
    jobs.par_iter()
        .map(|job| {
            let r = evaluate_run(&eval_args(job, ep, no_plots, overwrite))
                .with_context(|| format!("evaluating {}", job.policy.display()))?;
            eprintln!(
                "evaluated {} ({} steps)",
                job.policy.display(),
                r.trained_steps
            );
            Ok((job.seed, job.what, only_task(r, job)?))
        })
        .collect()
}

/// The reports of `done`, gathered per seed of `h`.
fn by_seed(h: &Split, done: &[(usize, What, TaskReport)]) -> Result<Vec<SeedReports>> {
    let mut seeds = Vec::new();
    for k in 0..h.seeds.len() {
        let pick = |w: What| {
            done.iter()
                .find(|(s, x, _)| *s == k && *x == w)
                .map(|(_, _, t)| t.clone())
        };
        let selected = pick(What::PlaneSelected).context("a plane evaluation is missing")?;
        let stress = match (&h.plane.stress, pick(What::StressSelected)) {
            (None, _) => None,
            (Some(_), None) => bail!("a plane evaluation under the stress is missing"),
            (Some(_), Some(selected)) => Some(PlaneReports {
                selected,
                last: pick(What::StressLast),
            }),
        };
        let platform = (0..h.platform.boxes.len())
            .map(|b| pick(What::Platform(b)).context("a platform evaluation is missing"))
            .collect::<Result<_>>()?;
        seeds.push(SeedReports {
            plane: PlaneReports {
                selected,
                last: pick(What::PlaneLast),
            },
            stress,
            platform,
        });
    }
    Ok(seeds)
}

/// The training curves of the runs (deterministic evaluation return against the environment
/// step; the paper's Fig. 16): `training_curves.png` (plane: the last stage of the chain) and
/// `training_curves_platform.png` in `out`.
fn curves(h: &Split, out: &Path) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let files = [
        ("training_curves.png", "plane"),
        ("training_curves_platform.png", "platform"),
    ];
    for (file, task) in files {
        let mut series = Vec::new();
        for s in &h.seeds {
            let run = if task == "plane" {
                &s.plane_run
            } else {
                &s.platform_run
            };
            let evals = read_log(&run.join(lunar_rl::train::LOG_FILE), "charts/eval_return")?;
            for pts in evals {
                series.push(Series {
                    label: format!("{} {task}", s.name),
                    points: pts,
                });
            }
        }
        line_plot(
            &out.join(file),
            &format!("headline {task} runs: deterministic evaluation return (cf. Fig. 16)"),
            "environment step",
            "evaluation return",
            &series,
            &[],
        )?;
    }
    Ok(())
}

fn pm(mean: Option<f64>, std: Option<f64>) -> String {
    match (mean, std) {
        (Some(m), Some(s)) => format!("{m:.3} ± {s:.3}"),
        _ => "no jump".into(),
    }
}

fn count(n: usize, of: usize) -> String {
    format!("{n}/{of}")
}

/// A Table 2 row: name, policy, 20 jumps without a fall, jumps per episode, apex, distance,
/// return.
fn plane_row(s: &mut String, name: &str, policy: &str, j: &JumpSummary, ret: &str) {
    let _ = writeln!(
        s,
        "| {name} | {policy} | {} | {:.1} | {} | {} | {ret} |",
        count(j.completed.unwrap_or(0), j.episodes),
        j.mean_jumps,
        pm(j.mean_jump_height, j.jump_height_std),
        pm(j.mean_jump_distance, j.jump_distance_std),
    );
}

/// The policy cell: the file's name and the step it is from.
fn policy_cell(path: &Path, t: &TaskReport) -> String {
    let name = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into(),
    );
    format!("`{name}` ({} steps)", t.policy_step)
}

/// Pooled over the seeds' reports: completed episodes, mean jumps, apex and distance over
/// every jump.
fn pooled(ts: &[&TaskReport]) -> Option<(usize, usize, f64, Stats, Stats)> {
    let js: Vec<&JumpSummary> = ts.iter().filter_map(|t| t.jump.as_ref()).collect();
    if js.is_empty() {
        return None;
    }
    let done = js.iter().map(|j| j.completed.unwrap_or(0)).sum();
    let episodes = js.iter().map(|j| j.episodes).sum();
    let jumps = js.iter().map(|j| j.mean_jumps).sum::<f64>() / js.len() as f64;
    let all = |f: fn(&TaskReport) -> Option<&Vec<f64>>| -> Vec<f64> {
        ts.iter().filter_map(|t| f(t)).flatten().copied().collect()
    };
    let h = Stats::of(&all(|t| t.jump_heights.as_ref()));
    let d = Stats::of(&all(|t| t.jump_distances.as_ref()));
    Some((done, episodes, jumps, h, d))
}

fn pooled_row(s: &mut String, name: &str, ts: &[&TaskReport]) -> Option<f64> {
    let (done, episodes, jumps, h, d) = pooled(ts)?;
    let _ = writeln!(
        s,
        "| **{name}** | mean over {} seeds (every jump pooled) | {} | {jumps:.1} | **{:.3} ± {:.3}** | {:.3} ± {:.3} | |",
        ts.len(),
        count(done, episodes),
        h.mean,
        h.std,
        d.mean,
        d.std
    );
    Some(h.mean)
}

/// MPTG alone's summary of every report, once when all are the same (the same prior on the
/// same episodes), else per report (with its index).
fn mptg_rows(ts: &[&TaskReport]) -> Vec<(Option<usize>, JumpSummary, f64)> {
    let rows: Vec<(JumpSummary, f64)> = ts
        .iter()
        .filter_map(|t| Some((t.mptg_only.clone()?, t.mptg_only_mean_return?)))
        .collect();
    let key = |j: &JumpSummary| {
        (
            j.completed,
            j.jumps,
            j.falls,
            j.mean_jump_height.map(f64::to_bits),
            j.landed_on_platform,
            j.jumped_off,
            j.kept_jumping,
        )
    };
    match rows.first() {
        Some((j0, r0)) if rows.iter().all(|(j, _)| key(j) == key(j0)) => {
            vec![(None, j0.clone(), *r0)]
        }
        _ => rows
            .into_iter()
            .enumerate()
            .map(|(k, (j, r))| (Some(k), j, r))
            .collect(),
    }
}

fn tables(
    h: &Split,
    seeds: &[SeedReports],
    open_loops: &[JumpSummary],
    stressed: &[JumpSummary],
    ep: Episodes,
) -> String {
    let mut s = String::new();
    let range = format!(
        "{} episodes per policy on seeds {}–{} (never seen in training or selection), up to {} \
         jumps each",
        ep.episodes,
        ep.seed,
        ep.seed + ep.episodes - 1,
        ep.jumps
    );
    let _ = writeln!(
        s,
        "# 3M-DRL: the paper's Tables 2 and 3, reproduced\n\nWritten by `lunar-leap reproduce` \
         from `{}` ({range}). \"MPTG alone\" is the same prior with a zero residual on the same \
         episodes. Selected plane policies: {}.\n",
        h.file.display(),
        h.plane.selection
    );
    let plane: Vec<&PlaneReports> = seeds.iter().map(|r| &r.plane).collect();
    s += &plane_table(h, &plane, open_loops, ep, None);
    if let Some(st) = &h.plane.stress {
        let under: Vec<&PlaneReports> = seeds.iter().filter_map(|r| r.stress.as_ref()).collect();
        s += &plane_table(h, &under, stressed, ep, Some(&st.name));
    }
    s += &platform_table(h, seeds);
    s += &residuals(h, seeds);
    s
}

/// One seed's Table 2 rows: its selected and its last policy (the same row twice when the
/// last is the selected file).
fn seed_rows(s: &mut String, spec: &SeedSpec, r: &PlaneReports) {
    let name = &spec.name;
    let (last, same) = match &r.last {
        Some(t) => (t, ""),
        None => (&r.selected, " = the selected"),
    };
    let rows = [
        ("ours, selected", &spec.plane_selected, &r.selected, ""),
        ("ours, last", &spec.plane_last, last, same),
    ];
    for (what, file, t, same) in rows {
        if let Some(j) = &t.jump {
            let cell = format!("{name}, {}{same}", policy_cell(file, t));
            plane_row(s, what, &cell, j, &format!("{:.0}", t.mean_return));
        }
    }
}

/// Table 2 (`stress` none: with the paper's row and the ratio to it) or its block under the
/// stress named `stress` (the paper has no such test).
fn plane_table(
    h: &Split,
    seeds: &[&PlaneReports],
    open_loops: &[JumpSummary],
    ep: Episodes,
    stress: Option<&str>,
) -> String {
    let title = match stress {
        None => "## Table 2 — plane".to_string(),
        Some(name) => format!("\n## Table 2, under {name} — plane"),
    };
    let mut s = format!(
        "{title} ({} jumps per episode)\n\n| policy | seed, policy file | {} jumps without a \
         fall | jumps per episode | jump height (m) | jump distance (m) | return per episode \
         |\n|---|---|---|---|---|---|---|\n",
        ep.jumps, ep.jumps
    );
    let (ph, phs, pd, pds) = PAPER_PLANE;
    if stress.is_none() {
        let _ = writeln!(
            s,
            "| 3M-DRL (paper) | one run | – | 20 | {ph:.4} ± {phs:.4} | {pd:.4} ± {pds:.4} | – |"
        );
    }
    for (spec, r) in h.seeds.iter().zip(seeds) {
        seed_rows(&mut s, spec, r);
    }
    let selected: Vec<&TaskReport> = seeds.iter().map(|r| &r.selected).collect();
    let last: Vec<&TaskReport> = seeds
        .iter()
        .map(|r| r.last.as_ref().unwrap_or(&r.selected))
        .collect();
    let ours = pooled_row(&mut s, "ours, selected", &selected);
    pooled_row(&mut s, "ours, last", &last);
    for (k, j, ret) in mptg_rows(&selected) {
        let who = k.map_or("every seed".to_string(), |k| h.seeds[k].name.clone());
        let prior = "the learners' prior";
        plane_row(
            &mut s,
            "MPTG alone",
            &format!("{prior} ({who})"),
            &j,
            &format!("{ret:.0}"),
        );
    }
    let name = |p: &Path| {
        p.file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into())
    };
    // (row name, file cell, comparison name) of the best sustained open loop, then the others
    let labels = std::iter::once((
        "best sustained open loop".to_string(),
        format!("`{}`", name(&h.plane.open_loop)),
    ))
    .chain(h.plane.more_open_loops.iter().map(|o| {
        let mut file = format!("`{}`", name(&o.main_points));
        if let Some(st) = &o.settings {
            file += &format!(" with `{}`", name(st));
        }
        (o.name.clone(), file)
    }));
    let mut against = Vec::new();
    for ((what, file), j) in labels.zip(open_loops) {
        plane_row(&mut s, &format!("MPTG alone, {what}"), &file, j, "");
        if let (Some(ours), Some(ol)) = (ours, j.mean_jump_height) {
            against.push(format!(
                "against the {what}: apex {:+.1} %",
                100.0 * (ours / ol - 1.0)
            ));
        }
    }
    if let Some(ours) = ours {
        let paper = match stress {
            None => format!("; against the paper: {:.2}× its jump height", ours / ph),
            Some(_) => String::new(),
        };
        let _ = writeln!(
            s,
            "\nOurs (selected, every jump) {}{paper}.",
            against.join("; "),
        );
    }
    s
}

fn platform_row(s: &mut String, name: &str, run: &str, bx: &str, j: &JumpSummary) {
    let c = |x: Option<usize>| x.map_or("–".into(), |n| count(n, j.episodes));
    let _ = writeln!(
        s,
        "| {name} | {run} | {bx} | {} | {} | {} | {} | {} |",
        c(j.landed_on_platform),
        c(j.jumped_off),
        c(j.kept_jumping),
        c(j.completed),
        pm(j.mean_jump_height, j.jump_height_std),
    );
}

fn platform_table(h: &Split, seeds: &[SeedReports]) -> String {
    let mut s = String::from(
        "\n## Table 3 — platform (landed on the box, jumped off, kept jumping)\n\n| policy | seed, \
         policy | box | landed on it | jumped off | kept jumping | every jump without a fall | \
         jump height (m) |\n|---|---|---|---|---|---|---|---|\n",
    );
    for (b, bx) in h.platform.boxes.iter().enumerate() {
        let claim = if bx.paper {
            "| 3M-DRL (paper) | one run | {} | ✓ | ✓ | ✓ | – | – |"
        } else {
            "| 3M-DRL (paper) | – | {} | not in the paper | | | | |"
        };
        let _ = writeln!(s, "{}", claim.replace("{}", &bx.name));
        for (spec, r) in h.seeds.iter().zip(seeds) {
            if let Some(j) = &r.platform[b].jump {
                let cell = format!(
                    "{}, {}",
                    spec.name,
                    policy_cell(&spec.platform_policy, &r.platform[b])
                );
                platform_row(&mut s, "ours", &cell, &bx.name, j);
            }
        }
        let ts: Vec<&TaskReport> = seeds.iter().map(|r| &r.platform[b]).collect();
        for (k, j, _) in mptg_rows(&ts) {
            let who = k.map_or("every seed".to_string(), |k| h.seeds[k].name.clone());
            platform_row(
                &mut s,
                "MPTG alone",
                &format!("the prior ({who})"),
                &bx.name,
                &j,
            );
        }
    }
    s
}

/// Where the residual acts: its RMS per stage for every evaluation.
fn residuals(h: &Split, seeds: &[SeedReports]) -> String {
    let mut s = String::from(
        "\n## The residual: where it acts\n\nThe learned residual's RMS in each stage (rad), per \
         evaluation (`metrics.json`'s `residual_rms_by_stage_rad`).\n\n| seed | evaluation | \
         takeoff | flight | landing | recovery |\n|---|---|---|---|---|---|\n",
    );
    for (spec, r) in h.seeds.iter().zip(seeds) {
        let mut rows = vec![("plane, selected".to_string(), &r.plane.selected)];
        if let Some(t) = &r.plane.last {
            rows.push(("plane, last".to_string(), t));
        }
        for (b, bx) in h.platform.boxes.iter().enumerate() {
            rows.push((format!("platform, {}", bx.name), &r.platform[b]));
        }
        for (what, t) in rows {
            let Some(rms) = &t.residual_rms_by_stage_rad else {
                continue;
            };
            let cells: Vec<String> = ["takeoff", "flight", "landing", "recovery"]
                .iter()
                .map(|k| format!("{:.3}", rms.get(*k).copied().unwrap_or(0.0)))
                .collect();
            let _ = writeln!(s, "| {} | {what} | {} |", spec.name, cells.join(" | "));
        }
    }
    s
}

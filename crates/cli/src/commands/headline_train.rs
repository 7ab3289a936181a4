//! `reproduce --train` on a per-seed headline spec: for seed K (the K-th `[[seeds]]` entry,
//! trained with seed K), the plane chain of `[train.plane]` into `OUT/<name>/train-plane-<i>`
//! (a `resume` stage continues a copy of the previous stage's run, an `init_from` stage starts
//! a new run from its learner), the platform recipe into `OUT/<name>/train-platform`, then the
//! selection among the last plane stage's snapshots on the validation seeds (the rule of
//! `scripts/research/select_snapshot.py`: the most episodes that finish every jump without a
//! fall, then the highest mean return, then the later step; `OUT/<name>/selection/`). Every
//! stage resumes from its checkpoint when interrupted; a finished one is continued by zero
//! steps. Returns the headline of the trained runs.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use rayon::prelude::*;
use serde::Serialize;

use crate::commands::eval::{EvalArgs, evaluate_run};
use crate::commands::headline::{SeedSpec, Split, StageStart, TrainSpec};
use crate::commands::headline_report::Episodes;
use crate::commands::train::{TrainArgs, run as train_run};

/// The selection rule, in the words `selection.json` records.
pub const RULE: &str = "most episodes finishing every jump without a fall, then the highest mean \
                        return, then the later step";

/// One snapshot's validation figures.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Candidate {
    /// The policy file.
    pub file: PathBuf,
    /// The training step it is from.
    pub step: u64,
    /// Episodes that finished every jump without a fall.
    pub completed: usize,
    /// Validation episodes.
    pub episodes: usize,
    /// Mean return over the validation episodes.
    pub mean_return: f64,
}

/// The rule: the most completed episodes, then the highest mean return, then the later step.
pub fn choose(rows: &[Candidate]) -> Option<&Candidate> {
    rows.iter().max_by(|a, b| {
        a.completed
            .cmp(&b.completed)
            .then(a.mean_return.total_cmp(&b.mean_return))
            .then(a.step.cmp(&b.step))
    })
}

/// Trains the headline `h`'s runs into `out` and selects each seed's plane policy; `ep` are the
/// test episodes, which the validation seeds must not overlap.
pub fn train_headline(h: &Split, out: &Path, ep: Episodes) -> Result<Split> {
    let Some(t) = &h.train else {
        bail!(
            "{}: no `[train]` table, so `reproduce --train` cannot make this headline",
            h.file.display()
        );
    };
    let (v0, v1) = (t.validation_seed, t.validation_seed + t.validation_episodes);
    if v0 < ep.seed + ep.episodes && ep.seed < v1 {
        bail!(
            "the validation seeds {v0}–{} overlap the test seeds {}–{} (--seed): test seeds never \
             drive a choice",
            v1 - 1,
            ep.seed,
            ep.seed + ep.episodes - 1
        );
    }
    let seeds = h
        .seeds
        .iter()
        .enumerate()
        .map(|(k, s)| {
            train_seed(h, t, &s.name, k as u64, out, ep.jumps)
                .with_context(|| format!("seed `{}` (training seed {k})", s.name))
        })
        .collect::<Result<_>>()?;
    Ok(Split {
        file: h.file.clone(),
        plane: h.plane.clone(),
        platform: h.platform.clone(),
        seeds,
        train: None,
    })
}

/// One seed's chain, platform run and selection, into `out/<name>/`.
fn train_seed(
    h: &Split,
    t: &TrainSpec,
    name: &str,
    seed: u64,
    out: &Path,
    jumps: usize,
) -> Result<SeedSpec> {
    let dir = out.join(name);
    let mut prev: Option<PathBuf> = None;
    for (i, stage) in t.plane.iter().enumerate() {
        let run = dir.join(format!("train-plane-{i}"));
        let init_from = match (stage.from, &prev) {
            (StageStart::Resume, Some(p)) => {
                copy_run(p, &run)?;
                None
            }
            (StageStart::InitFrom, Some(p)) => Some(p.clone()),
            _ => None,
        };
        train_stage(&stage.config, &run, seed, init_from)
            .with_context(|| format!("plane stage {i}"))?;
        prev = Some(run);
    }
    let plane = prev.context("the plane chain is empty")?;
    let platform = dir.join("train-platform");
    train_stage(&t.platform, &platform, seed, None).context("platform")?;
    let validation = Episodes {
        episodes: t.validation_episodes,
        seed: t.validation_seed,
        jumps,
    };
    let selected = select(
        &plane,
        &h.plane.settings,
        validation,
        &dir.join("selection"),
    )
    .context("selecting among the snapshots")?;
    Ok(SeedSpec {
        name: name.to_string(),
        plane_run: plane.clone(),
        plane_selected: selected,
        plane_last: plane.join(lunar_rl::POLICY_FILE),
        platform_run: platform.clone(),
        platform_policy: platform.join(lunar_rl::POLICY_FILE),
    })
}

/// One training stage in `dir`: resumed from its checkpoint when it has one.
fn train_stage(config: &Path, dir: &Path, seed: u64, init_from: Option<PathBuf>) -> Result<()> {
    let resume = dir.join(lunar_rl::train::CHECKPOINT_FILE).exists();
    train_run(TrainArgs {
        config: Some(config.to_path_buf()),
        task: None,
        algo: None,
        seed: Some(seed),
        steps: None,
        out: Some(dir.to_path_buf()),
        resume,
        quiet: false,
        main_points: None,
        platform_main_points: None,
        init_from,
    })
}

/// Copies the run `from` to `to` (once: an existing `to` is kept), through `to.partial` so
/// that an interrupted copy is redone.
fn copy_run(from: &Path, to: &Path) -> Result<()> {
    if to.exists() {
        return Ok(());
    }
    let tmp = to.with_extension("partial");
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp).with_context(|| format!("cannot clear {}", tmp.display()))?;
    }
    copy_dir(from, &tmp)?;
    std::fs::rename(&tmp, to)
        .with_context(|| format!("cannot move {} to {}", tmp.display(), to.display()))
}

fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).with_context(|| format!("cannot create {}", to.display()))?;
    for entry in
        std::fs::read_dir(from).with_context(|| format!("cannot read {}", from.display()))?
    {
        let entry = entry?;
        let dest = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &dest)?;
        } else {
            std::fs::copy(entry.path(), &dest)
                .with_context(|| format!("cannot copy {}", entry.path().display()))?;
        }
    }
    Ok(())
}

/// The run's snapshots (`policies/policy-<step>.safetensors`) and its last policy.
fn candidate_files(run: &Path) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    let dir = run.join(lunar_rl::SNAPSHOT_DIR);
    if dir.is_dir() {
        for entry in
            std::fs::read_dir(&dir).with_context(|| format!("cannot read {}", dir.display()))?
        {
            let p = entry?.path();
            if p.extension().is_some_and(|e| e == "safetensors") {
                files.push(p);
            }
        }
    }
    files.sort();
    files.push(run.join(lunar_rl::POLICY_FILE));
    Ok(files)
}

#[derive(Serialize)]
struct Selection<'a> {
    run: String,
    rule: &'static str,
    validation_seed: u64,
    validation_episodes: u64,
    jumps: usize,
    candidates: &'a [Candidate],
    selected: &'a Candidate,
}

/// Evaluates every candidate of `run` on the validation episodes `v` (metrics under `out`),
/// writes `out/selection.json` and returns the chosen file.
fn select(run: &Path, settings: &Path, v: Episodes, out: &Path) -> Result<PathBuf> {
    let files = candidate_files(run)?;
    let mut rows: Vec<Candidate> = files
        .par_iter()
        .map(|file| {
            let name = file
                .file_stem()
                .map_or("policy".into(), |n| n.to_string_lossy().into_owned());
            let r = evaluate_run(&EvalArgs {
                run: run.to_path_buf(),
                episodes: v.episodes,
                seed: v.seed,
                jumps: v.jumps,
                no_plots: true,
                best: false,
                policy: Some(file.clone()),
                out: Some(out.join(name)),
                overwrite: false,
                settings: Some(settings.to_path_buf()),
            })?;
            let t = r.tasks.first().context("no task evaluated")?;
            let j = t.jump.as_ref().context("not a jump task")?;
            Ok(Candidate {
                file: file.clone(),
                step: t.policy_step,
                completed: j.completed.unwrap_or(0),
                episodes: j.episodes,
                mean_return: t.mean_return,
            })
        })
        .collect::<Result<_>>()?;
    // the last policy is one candidate with the snapshot of its step
    let last = rows.pop().context("no policy to select from")?;
    if !rows.iter().any(|r| r.step == last.step) {
        rows.push(last);
    }
    let chosen = choose(&rows).context("no policy to select from")?;
    for r in &rows {
        eprintln!(
            "{:>10} completed {}/{} return {:.0}",
            r.step, r.completed, r.episodes, r.mean_return
        );
    }
    let doc = Selection {
        run: run.display().to_string(),
        rule: RULE,
        validation_seed: v.seed,
        validation_episodes: v.episodes,
        jumps: v.jumps,
        candidates: &rows,
        selected: chosen,
    };
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let path = out.join("selection.json");
    std::fs::write(&path, serde_json::to_string_pretty(&doc)? + "\n")
        .with_context(|| format!("cannot write {}", path.display()))?;
    eprintln!("selected: step {} ({})", chosen.step, chosen.file.display());
    Ok(chosen.file.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(step: u64, completed: usize, mean_return: f64) -> Candidate {
        Candidate {
            file: PathBuf::from(format!("policy-{step}")),
            step,
            completed,
            episodes: 10,
            mean_return,
        }
    }

    #[test]
    fn the_rule_takes_completed_episodes_then_return_then_the_later_step() {
        // completed first: 10/10 beats a higher return at 9/10
        let rows = [row(1, 9, 900.0), row(2, 10, 100.0), row(3, 8, 1e6)];
        assert_eq!(choose(&rows).unwrap().step, 2);
        // then the return
        let rows = [row(1, 10, 100.0), row(2, 10, 300.0), row(3, 10, 200.0)];
        assert_eq!(choose(&rows).unwrap().step, 2);
        // then the later step
        let rows = [row(5, 10, 100.0), row(7, 10, 100.0), row(6, 10, 100.0)];
        assert_eq!(choose(&rows).unwrap().step, 7);
        assert!(choose(&[]).is_none());
    }

    /// The committed selection of `results/learned-height/eval-b0.1S-seed1/selection.json`
    /// (made by `select_snapshot.py`) is what the rule here picks from its candidates.
    #[test]
    fn the_rule_picks_the_committed_selection_of_seed_1() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../results/learned-height/eval-b0.1S-seed1/selection.json"
        );
        let doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let rows: Vec<Candidate> = doc["candidates"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| Candidate {
                file: PathBuf::from(c["file"].as_str().unwrap()),
                step: c["step"].as_u64().unwrap(),
                completed: c["completed"].as_u64().unwrap() as usize,
                episodes: c["episodes"].as_u64().unwrap() as usize,
                mean_return: c["mean_return"].as_f64().unwrap(),
            })
            .collect();
        assert!(rows.len() >= 8, "{} candidates", rows.len());
        let want = doc["selected"]["step"].as_u64().unwrap();
        assert_eq!(want, 1_250_304);
        assert_eq!(choose(&rows).unwrap().step, want);
    }
}

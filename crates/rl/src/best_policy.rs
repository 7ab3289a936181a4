//! `keep_best`: the actors of the best evaluation so far, kept in `policy_best.safetensors`.
//!
//! Two selections (config `keep_best_per_task`):
//! * on the mean over the tasks (default): every actor comes from the one evaluation whose
//!   mean return was highest;
//! * per task: each task's actor comes from that task's own best evaluation. Algorithm 2's
//!   policies act alone, one per task, so this picks each one on its own figure; the file then
//!   records the step of each actor (`task_steps`).
//!
//! Scores are training's evaluation returns (`charts/eval_return`, training's evaluation seeds).
//! A resumed run reads them back from its log, and the kept actors from the file.

use crate::agent::Agent;
use crate::error::RlError;
use crate::nn::Mlp;
use crate::policy_file::{PolicyMeta, read_policy, write_policy};
use crate::train_log::{LogRow, parse_log};
use std::collections::BTreeMap;
use std::path::Path;

/// The kept actors and what they scored.
#[derive(Debug, Clone)]
pub struct BestPolicy {
    per_task: bool,
    /// Best score so far: one entry (the mean over the tasks) or one per task.
    scores: Vec<Option<f64>>,
    /// The kept actor of each task (None before the first evaluation).
    actors: Vec<Option<Mlp>>,
    /// The step each kept actor is from.
    steps: Vec<u64>,
}

impl BestPolicy {
    /// Nothing kept yet, for `num_tasks` tasks.
    pub fn new(per_task: bool, num_tasks: usize) -> Self {
        Self {
            per_task,
            scores: vec![None; if per_task { num_tasks } else { 1 }],
            actors: vec![None; num_tasks],
            steps: vec![0; num_tasks],
        }
    }

    /// The state of a resumed run: scores from the evaluations in `log` (its log up to the
    /// checkpoint), actors from the policy file at `best_path`. Per task, a log that has
    /// evaluations needs the file: a task's earlier best actor lives only there.
    pub fn resume(
        per_task: bool,
        num_tasks: usize,
        log: &str,
        best_path: &Path,
    ) -> Result<Self, RlError> {
        let mut best = Self::new(per_task, num_tasks);
        let rows = if log.is_empty() {
            Vec::new()
        } else {
            parse_log(log, crate::train::LOG_FILE)?
        };
        let evals = evals_in_log(&rows, num_tasks);
        for values in evals.values() {
            best.improve_scores(values);
        }
        if best.scores.iter().all(Option::is_none) {
            return Ok(best);
        }
        if !best_path.exists() {
            if per_task {
                return Err(RlError::io(
                    best_path,
                    std::io::Error::new(
                        std::io::ErrorKind::NotFound,
                        "the log has evaluations but the kept policies are missing",
                    ),
                ));
            }
            return Ok(best);
        }
        let file = read_policy(best_path)?;
        if file.actors.len() != num_tasks {
            let reason = format!("{} actors for {num_tasks} tasks", file.actors.len());
            return Err(RlError::PolicyFile {
                path: best_path.display().to_string(),
                culprit: "tasks".into(),
                reason,
            });
        }
        best.steps = file.task_steps;
        best.actors = file.actors.into_iter().map(Some).collect();
        Ok(best)
    }

    /// Offer the evaluation of step `step` (`evals`: one mean return per task, None for a task
    /// not evaluated) with the agents it evaluated; true if something was kept.
    pub fn offer(&mut self, step: u64, evals: &[Option<f64>], agents: &[Agent]) -> bool {
        let improved = self.improve_scores(evals);
        for (k, agent) in agents.iter().enumerate() {
            if improved.contains(&k) {
                self.actors[k] = Some(agent.actor().clone());
                self.steps[k] = step;
            }
        }
        !improved.is_empty()
    }

    /// Raise the scores `evals` beat; the tasks whose actor is to be kept.
    fn improve_scores(&mut self, evals: &[Option<f64>]) -> Vec<usize> {
        if self.per_task {
            let mut kept = Vec::new();
            for (k, e) in evals.iter().enumerate() {
                if let Some(v) = *e
                    && self.scores[k].is_none_or(|b| v > b)
                {
                    self.scores[k] = Some(v);
                    kept.push(k);
                }
            }
            return kept;
        }
        if evals.iter().any(Option::is_none) {
            return Vec::new();
        }
        let mean = evals.iter().flatten().sum::<f64>() / evals.len() as f64;
        if self.scores[0].is_none_or(|b| mean > b) {
            self.scores[0] = Some(mean);
            return (0..evals.len()).collect();
        }
        Vec::new()
    }

    /// Write the kept actors to `path` (nothing before every task has one). `meta` gives the
    /// config and task names; the file's `trained_steps` is the latest kept step, and per task
    /// it records every actor's step.
    pub fn write(&self, path: &Path, meta: &PolicyMeta) -> Result<(), RlError> {
        let Some(actors) = self
            .actors
            .iter()
            .map(Option::as_ref)
            .collect::<Option<Vec<&Mlp>>>()
        else {
            return Ok(());
        };
        let meta = PolicyMeta {
            config: meta.config,
            task_names: meta.task_names.clone(),
            trained_steps: self.steps.iter().copied().max().unwrap_or(0),
            task_steps: self.per_task.then(|| self.steps.clone()),
        };
        write_policy(path, &actors, &meta)
    }
}

/// The `charts/eval_return` rows of a log: per step, one value per task (rows of other
/// tasks are ignored).
fn evals_in_log(rows: &[LogRow], num_tasks: usize) -> BTreeMap<u64, Vec<Option<f64>>> {
    let mut per_step: BTreeMap<u64, Vec<Option<f64>>> = BTreeMap::new();
    for r in rows {
        if r.key == "charts/eval_return" && r.task < num_tasks {
            per_step
                .entry(r.step)
                .or_insert_with(|| vec![None; num_tasks])[r.task] = Some(r.value);
        }
    }
    per_step
}

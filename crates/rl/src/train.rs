//! Training loop with multitask experience sharing (the paper's Algorithm 2), CSV logs,
//! checkpoints, bit-identical resume, and evaluation.
//!
//! Algorithm 2 as implemented: one agent (actor + critics) per task; one replay buffer shared
//! by all tasks (each transition stores its task id) or, as the ablation, one buffer per task.
//! The run starts on task 0 and moves to the next task every R episodes; each environment
//! step of task k stores its transition, and only agent k takes gradient steps (on minibatches
//! drawn uniformly from the buffer it uses); the other agents are frozen. With one task this
//! is plain SAC.
//!
//! Files in the run directory:
//! * `config.toml`: the configuration of the run;
//! * `log.csv`: `step,task,key,value` rows (`charts/episode_return`, `charts/episode_length`,
//!   `charts/eval_return`, `losses/*` averaged over `log_every` steps, `charts/alpha`);
//!   fully determined by the config and seed, so the same seed gives the same bytes;
//! * `timing.csv`: `step,charts/sps,wall_seconds` (wall-clock, not reproducible by nature);
//! * `checkpoint.bin`: everything needed to continue bit-identically (see [`crate::checkpoint`]).
//!
//! Resuming: environments have no save/restore in the [`Env`] trait, so a checkpoint taken in
//! mid-episode stores the episode's reset seed and its actions so far; on resume the episode is
//! replayed (environments must be deterministic given seed and actions, which is checked
//! against the stored observation).

use crate::best_policy::BestPolicy;
use crate::checkpoint;
use crate::config::TrainConfig;
use crate::env_factory::EnvFactory;
use crate::error::RlError;
use crate::trainer::Trainer;
use lunar_env::InfoEntry;
use serde::Serialize;
use std::io::Write as _;
use std::path::Path;
use std::time::Instant;

/// Checkpoint file name inside a run directory.
pub const CHECKPOINT_FILE: &str = "checkpoint.bin";
/// Log file name.
pub const LOG_FILE: &str = "log.csv";
/// Timing log file name.
pub const TIMING_FILE: &str = "timing.csv";
pub(crate) const LOG_HEADER: &str = "step,task,key,value\n";

/// What the progress callback sees.
#[derive(Debug, Clone)]
pub struct Progress<'a> {
    /// Environment steps done.
    pub step: u64,
    /// Steps of the run.
    pub total_steps: u64,
    /// Episodes finished.
    pub episodes: u64,
    /// Gradient steps done.
    pub updates: u64,
    /// Current task.
    pub task: usize,
    /// Its name.
    pub task_name: &'static str,
    /// Return of the last finished episode.
    pub last_episode_return: Option<f64>,
    /// Mean return of the last evaluation (current task).
    pub last_eval_return: Option<f64>,
    /// Environment steps per second since the start of this process.
    pub sps: f64,
    /// The environment's diagnostics after the last step (stage, reward terms, ...).
    pub info: &'a [InfoEntry],
}

/// Result of [`train`].
#[derive(Debug, Clone, Serialize)]
pub struct TrainSummary {
    /// Environment steps done.
    pub steps: u64,
    /// Step this call started from (0, or the checkpoint's step on resume).
    pub start_step: u64,
    /// Episodes finished.
    pub episodes: u64,
    /// Gradient steps done.
    pub updates: u64,
    /// Mean return of the last evaluation of each task (None if never evaluated).
    pub last_eval_return: Vec<Option<f64>>,
    /// Wall time of this call (s).
    pub wall_seconds: f64,
}

/// Append `text` to the file at `path` (created if missing).
pub(crate) fn append(path: &Path, text: &str) -> Result<(), RlError> {
    if text.is_empty() {
        return Ok(());
    }
    let mut f = std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(path)
        .map_err(|e| RlError::io(path, e))?;
    f.write_all(text.as_bytes())
        .map_err(|e| RlError::io(path, e))
}

/// On resume: cut `log.csv` back to the `bytes` the checkpoint recorded (an error if it is
/// shorter: the log and the checkpoint are not of the same run).
pub(crate) fn cut_log(log_path: &Path, bytes: u64) -> Result<(), RlError> {
    let len = std::fs::metadata(log_path).map(|m| m.len()).unwrap_or(0);
    if len < bytes {
        return Err(RlError::CorruptCheckpoint {
            path: log_path.display().to_string(),
            reason: format!("log has {len} bytes, the checkpoint recorded {bytes}"),
        });
    }
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open(log_path)
        .map_err(|e| RlError::io(log_path, e))?;
    f.set_len(bytes).map_err(|e| RlError::io(log_path, e))
}

/// A new run: refuse a directory that already holds one (its checkpoint or policy file).
pub(crate) fn refuse_existing_run(out_dir: &Path) -> Result<(), RlError> {
    if out_dir.join(CHECKPOINT_FILE).exists() || out_dir.join(crate::POLICY_FILE).exists() {
        return Err(RlError::RunExists(out_dir.display().to_string()));
    }
    Ok(())
}

/// Create the run directory with `config.toml`, an empty `log.csv` and `timing.csv`'s header.
pub(crate) fn start_run_dir(config: &TrainConfig, out_dir: &Path) -> Result<(), RlError> {
    std::fs::create_dir_all(out_dir).map_err(|e| RlError::io(out_dir, e))?;
    checkpoint::write_atomic(&out_dir.join("config.toml"), config.to_toml().as_bytes())?;
    let (log, timing) = (out_dir.join(LOG_FILE), out_dir.join(TIMING_FILE));
    std::fs::write(&log, "").map_err(|e| RlError::io(&log, e))?;
    std::fs::write(&timing, "step,charts/sps,wall_seconds\n").map_err(|e| RlError::io(&timing, e))
}

/// On resume, record the run's new `total_steps` in its `config.toml` (the only key a resume
/// may change), so the directory states what was trained.
pub(crate) fn resume_run_dir(config: &TrainConfig, out_dir: &Path) -> Result<(), RlError> {
    checkpoint::write_atomic(&out_dir.join("config.toml"), config.to_toml().as_bytes())
}

/// Train for `config.total_steps` environment steps in `out_dir`, or continue the run there
/// when `resume` (the config may then change only `total_steps`). Calls `progress` at every
/// episode end and at the end. Nothing in `out_dir` is touched before the config, the tasks
/// and (on resume) the checkpoint have been checked.
pub fn train(
    config: &TrainConfig,
    factory: &dyn EnvFactory,
    out_dir: &Path,
    resume: bool,
    progress: &mut dyn FnMut(&Progress),
) -> Result<TrainSummary, RlError> {
    config.validate()?;
    if config.algo == crate::Algo::Ppo {
        return crate::ppo_runner::train_ppo(config, factory, out_dir, resume, progress);
    }
    let ckpt = out_dir.join(CHECKPOINT_FILE);
    let log_path = out_dir.join(LOG_FILE);
    let timing_path = out_dir.join(TIMING_FILE);
    let (mut tr, mut best);
    if resume {
        let payload = checkpoint::load_file(&ckpt)?;
        tr = Trainer::from_checkpoint(config, factory, &payload, &ckpt)?;
        best = BestPolicy::resume(
            config.keep_best_per_task,
            tr.num_tasks(),
            &log_prefix(&log_path, tr.log_bytes)?,
            &out_dir.join(crate::BEST_POLICY_FILE),
        )?;
        cut_log(&log_path, tr.log_bytes)?;
        resume_run_dir(config, out_dir)?;
    } else {
        refuse_existing_run(out_dir)?;
        tr = Trainer::new(config, factory)?;
        best = BestPolicy::new(config.keep_best_per_task, tr.num_tasks());
        start_run_dir(config, out_dir)?;
    }
    let start = Instant::now();
    let start_step = tr.step;
    let sps =
        |tr: &Trainer| (tr.step - start_step) as f64 / start.elapsed().as_secs_f64().max(1e-9);
    let save = |tr: &mut Trainer| -> Result<(), RlError> {
        append(&log_path, &tr.take_log())?;
        let line = format!(
            "{},{},{}\n",
            tr.step,
            sps(tr),
            start.elapsed().as_secs_f64()
        );
        append(&timing_path, &line)?;
        crate::policy_file::write_agents(
            &out_dir.join(crate::POLICY_FILE),
            &tr.agents,
            &tr.policy_meta(),
        )?;
        checkpoint::save_file(&ckpt, &tr.checkpoint_payload())
    };
    let best_path = out_dir.join(crate::BEST_POLICY_FILE);
    let mut saved_at = None;
    while tr.step < config.total_steps {
        let before = tr.step;
        let ended = tr.step_once()?;
        if config.keep_best && tr.evaluated && best.offer(tr.step, &tr.last_eval, &tr.agents) {
            best.write(&best_path, &tr.policy_meta())?;
        }
        if ended {
            append(&log_path, &tr.take_log())?;
            progress(&snapshot(&tr, config.total_steps, sps(&tr)));
        }
        if crate::trainer::crossed(before, tr.step, config.checkpoint_every) {
            save(&mut tr)?;
            saved_at = Some(tr.step);
        }
    }
    if saved_at != Some(tr.step) {
        save(&mut tr)?;
    }
    progress(&snapshot(&tr, config.total_steps, sps(&tr)));
    Ok(TrainSummary {
        steps: tr.step,
        start_step,
        episodes: tr.episodes,
        updates: tr.updates,
        last_eval_return: tr.last_eval.clone(),
        wall_seconds: start.elapsed().as_secs_f64(),
    })
}

/// The first `bytes` bytes of the log at `path` (what a checkpoint recorded), as text.
fn log_prefix(path: &Path, bytes: u64) -> Result<String, RlError> {
    let mut text = std::fs::read(path).map_err(|e| RlError::io(path, e))?;
    text.truncate(bytes as usize);
    String::from_utf8(text).map_err(|e| {
        RlError::io(
            path,
            std::io::Error::new(std::io::ErrorKind::InvalidData, e.to_string()),
        )
    })
}

/// The progress report of `tr` at its current step.
fn snapshot<'a>(tr: &'a Trainer, total_steps: u64, sps: f64) -> Progress<'a> {
    Progress {
        step: tr.step,
        total_steps,
        episodes: tr.episodes,
        updates: tr.updates,
        task: tr.task,
        task_name: tr.task_name(),
        last_episode_return: tr.last_episode_return,
        last_eval_return: tr.last_eval[tr.task],
        sps,
        info: tr.info(),
    }
}

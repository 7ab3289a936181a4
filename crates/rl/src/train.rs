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

use crate::agent::Agent;
use crate::checkpoint::{self, Reader, Writer};
use crate::config::TrainConfig;
use crate::error::RlError;
use crate::replay::{Batch, ReplayBuffer};
use crate::rng::{Rng, mix_seed};
use lunar_env::{Env, EnvError, InfoEntry, Pendulum};
use serde::Serialize;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;
use std::time::Instant;

/// Seed of evaluation episode `i` is `EVAL_SEED_BASE + i` (the same episodes at every
/// evaluation, disjoint from training's derived seeds in practice).
pub const EVAL_SEED_BASE: u64 = 1 << 40;
/// Checkpoint file name inside a run directory.
pub const CHECKPOINT_FILE: &str = "checkpoint.bin";
/// Log file name.
pub const LOG_FILE: &str = "log.csv";
/// Timing log file name.
pub const TIMING_FILE: &str = "timing.csv";
const LOG_HEADER: &str = "step,task,key,value\n";

/// Makes the environments of a run, one per task (each call gives a fresh instance).
pub trait EnvFactory {
    /// Number of tasks.
    fn num_tasks(&self) -> usize;
    /// A new environment of task `task` (< num_tasks).
    fn make(&self, task: usize) -> Result<Box<dyn Env>, EnvError>;
}

/// An [`EnvFactory`] from a closure.
pub struct FnFactory<F: Fn(usize) -> Result<Box<dyn Env>, EnvError>> {
    /// Number of tasks.
    pub tasks: usize,
    /// Maker.
    pub make: F,
}

impl<F: Fn(usize) -> Result<Box<dyn Env>, EnvError>> std::fmt::Debug for FnFactory<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FnFactory({} tasks)", self.tasks)
    }
}

impl<F: Fn(usize) -> Result<Box<dyn Env>, EnvError>> EnvFactory for FnFactory<F> {
    fn num_tasks(&self) -> usize {
        self.tasks
    }
    fn make(&self, task: usize) -> Result<Box<dyn Env>, EnvError> {
        (self.make)(task)
    }
}

/// Pendulum tasks, one per gravity (`[10.0]` is plain Pendulum-v1).
#[derive(Debug, Clone)]
pub struct PendulumTasks {
    /// Gravity of each task.
    pub gravities: Vec<f64>,
}

impl PendulumTasks {
    /// Pendulum-v1 alone.
    pub fn single() -> Self {
        Self {
            gravities: vec![10.0],
        }
    }
}

impl EnvFactory for PendulumTasks {
    fn num_tasks(&self) -> usize {
        self.gravities.len()
    }
    fn make(&self, task: usize) -> Result<Box<dyn Env>, EnvError> {
        Ok(Box::new(Pendulum::with_gravity(self.gravities[task])))
    }
}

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

/// Evaluation of one task.
#[derive(Debug, Clone, Serialize)]
pub struct TaskEval {
    /// Task index.
    pub task: usize,
    /// Task name.
    pub name: String,
    /// Return of each episode.
    pub returns: Vec<f64>,
    /// Their mean.
    pub mean_return: f64,
}

/// Result of [`evaluate`].
#[derive(Debug, Clone, Serialize)]
pub struct EvalSummary {
    /// Mean return over all tasks' episodes.
    pub mean_return: f64,
    /// Per task.
    pub tasks: Vec<TaskEval>,
    /// Environment steps the policy was trained for.
    pub trained_steps: u64,
}

/// Deterministic (mean-action) evaluation of `agent` on `env`: episodes with seeds
/// `EVAL_SEED_BASE + i`. Returns each episode's return.
pub fn eval_episodes(
    agent: &mut Agent,
    env: &mut dyn Env,
    episodes: u64,
    max_steps: u64,
) -> Result<Vec<f64>, RlError> {
    let mut obs = vec![0.0f32; env.obs_dim()];
    let mut next = vec![0.0f32; env.obs_dim()];
    let mut action = vec![0.0f32; env.act_dim()];
    let mut dummy = Rng::new(0); // not drawn from by deterministic acting
    let mut returns = Vec::with_capacity(episodes as usize);
    for i in 0..episodes {
        env.reset(EVAL_SEED_BASE + i, &mut obs)?;
        let mut ret = 0.0;
        for _ in 0..max_steps {
            agent.act(&obs, &mut dummy, true, &mut action);
            let t = env.step(&action, &mut next)?;
            ret += t.reward;
            std::mem::swap(&mut obs, &mut next);
            if t.terminated || t.truncated {
                break;
            }
        }
        returns.push(ret);
    }
    Ok(returns)
}

/// Longest evaluation episode (a guard for tasks that never end).
pub const EVAL_MAX_STEPS: u64 = 100_000;

/// The learner's whole state; [`train`] wraps it with files. Public so that tests and tools
/// can drive it step by step.
pub struct Trainer {
    /// Configuration.
    pub config: TrainConfig,
    /// One agent per task.
    pub agents: Vec<Agent>,
    /// One shared buffer, or one per task.
    pub buffers: Vec<ReplayBuffer>,
    envs: Vec<Box<dyn Env>>,
    eval_envs: Vec<Box<dyn Env>>,
    obs_dim: usize,
    act_dim: usize,
    batch: Batch,
    act_rng: Rng,
    update_rng: Rng,
    /// Environment steps done.
    pub step: u64,
    /// Gradient steps done.
    pub updates: u64,
    /// Episodes finished.
    pub episodes: u64,
    /// Current task.
    pub task: usize,
    episodes_in_task: u64,
    needs_reset: bool,
    episode_seed: u64,
    episode_return: f64,
    episode_len: u64,
    episode_actions: Vec<f32>,
    obs: Vec<f32>,
    next_obs: Vec<f32>,
    action: Vec<f32>,
    loss_sums: [f64; 5],
    loss_keys: [&'static str; 5],
    loss_count: u64,
    /// Last finished episode's return.
    pub last_episode_return: Option<f64>,
    /// Last evaluation's mean return per task.
    pub last_eval: Vec<Option<f64>>,
    log: String,
    log_bytes: u64,
}

impl std::fmt::Debug for Trainer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Trainer")
            .field("step", &self.step)
            .field("episodes", &self.episodes)
            .field("task", &self.task)
            .finish_non_exhaustive()
    }
}

impl Trainer {
    /// A fresh learner for `factory`'s tasks (validates the config and the task sizes).
    pub fn new(config: &TrainConfig, factory: &dyn EnvFactory) -> Result<Self, RlError> {
        config.validate()?;
        let n = factory.num_tasks();
        if n == 0 {
            return Err(RlError::config("tasks", "at least one task is needed"));
        }
        let mut envs = Vec::with_capacity(n);
        let mut eval_envs = Vec::with_capacity(n);
        for k in 0..n {
            envs.push(factory.make(k)?);
            eval_envs.push(factory.make(k)?);
        }
        let (o, a) = (envs[0].obs_dim(), envs[0].act_dim());
        for (k, e) in envs.iter().enumerate() {
            if e.obs_dim() != o {
                return Err(RlError::DimMismatch {
                    what: "observation",
                    task: k,
                    expected: o,
                    got: e.obs_dim(),
                });
            }
            if e.act_dim() != a {
                return Err(RlError::DimMismatch {
                    what: "action",
                    task: k,
                    expected: a,
                    got: e.act_dim(),
                });
            }
        }
        let seed = config.seed;
        let agents = (0..n)
            .map(|k| Agent::new(config, o, a, &mut Rng::new(mix_seed(seed, 100 + k as u64))))
            .collect();
        let nbuf = if config.multitask.shared_buffer { 1 } else { n };
        let buffers = (0..nbuf)
            .map(|_| ReplayBuffer::new(o, a, config.buffer_size))
            .collect();
        let loss_keys = match config.algo {
            crate::config::Algo::V1 => [
                "losses/q0",
                "losses/q1",
                "losses/v",
                "losses/actor",
                "charts/alpha",
            ],
            crate::config::Algo::V2 => [
                "losses/q0",
                "losses/q1",
                "losses/actor",
                "losses/alpha",
                "charts/alpha",
            ],
        };
        Ok(Self {
            config: config.clone(),
            agents,
            buffers,
            envs,
            eval_envs,
            obs_dim: o,
            act_dim: a,
            batch: Batch::new(o, a, config.batch_size),
            act_rng: Rng::new(mix_seed(seed, 2)),
            update_rng: Rng::new(mix_seed(seed, 3)),
            step: 0,
            updates: 0,
            episodes: 0,
            task: 0,
            episodes_in_task: 0,
            needs_reset: true,
            episode_seed: 0,
            episode_return: 0.0,
            episode_len: 0,
            episode_actions: Vec::with_capacity(1024 * a),
            obs: vec![0.0; o],
            next_obs: vec![0.0; o],
            action: vec![0.0; a],
            loss_sums: [0.0; 5],
            loss_keys,
            loss_count: 0,
            last_episode_return: None,
            last_eval: vec![None; n],
            log: String::from(LOG_HEADER),
            log_bytes: 0,
        })
    }

    /// Number of tasks.
    pub fn num_tasks(&self) -> usize {
        self.agents.len()
    }

    /// Name of the current task.
    pub fn task_name(&self) -> &'static str {
        self.envs[self.task].name()
    }

    /// Diagnostics of the current environment's last step.
    pub fn info(&self) -> &[InfoEntry] {
        self.envs[self.task].info()
    }

    fn buffer_index(&self, task: usize) -> usize {
        if self.config.multitask.shared_buffer {
            0
        } else {
            task
        }
    }

    fn log_row(&mut self, task: usize, key: &str, value: f64) {
        let _ = writeln!(self.log, "{},{},{},{}", self.step, task, key, value);
    }

    /// Log rows produced since the last call (the caller appends them to `log.csv`).
    pub fn take_log(&mut self) -> String {
        let s = std::mem::take(&mut self.log);
        self.log_bytes += s.len() as u64;
        s
    }

    /// One environment step of the current task, its gradient steps, and any episode end,
    /// loss log or evaluation that falls on it. Returns true when an episode ended.
    pub fn step_once(&mut self) -> Result<bool, RlError> {
        let t = self.task;
        let a = self.act_dim;
        if self.needs_reset {
            self.episode_seed = mix_seed(self.config.seed, 1_000_000 + self.episodes);
            self.envs[t].reset(self.episode_seed, &mut self.obs)?;
            self.needs_reset = false;
            self.episode_return = 0.0;
            self.episode_len = 0;
            self.episode_actions.clear();
        }
        if self.step < self.config.learning_starts {
            let k = self.config.warmup_action_scale as f32;
            for x in &mut self.action {
                *x = k * self.act_rng.uniform_f32(-1.0, 1.0);
            }
        } else {
            self.agents[t].act(&self.obs, &mut self.act_rng, false, &mut self.action);
        }
        let tr = self.envs[t].step(&self.action, &mut self.next_obs)?;
        self.episode_actions.extend_from_slice(&self.action);
        let b = self.buffer_index(t);
        self.buffers[b].push(
            &self.obs,
            &self.action,
            tr.reward as f32,
            &self.next_obs,
            tr.terminated,
            t as u32,
        );
        std::mem::swap(&mut self.obs, &mut self.next_obs);
        self.episode_return += tr.reward;
        self.episode_len += 1;
        self.step += 1;
        debug_assert_eq!(
            self.episode_actions.len() as u64,
            self.episode_len * a as u64
        );

        if self.step > self.config.learning_starts
            && self.buffers[b].len() >= self.config.batch_size
        {
            for _ in 0..self.config.updates_per_step {
                self.buffers[b].sample(&mut self.update_rng, &mut self.batch);
                let losses = self.agents[t].update(&self.batch, &mut self.update_rng);
                for (s, (_, v)) in self.loss_sums.iter_mut().zip(losses) {
                    *s += v;
                }
                self.loss_count += 1;
                self.updates += 1;
            }
        }

        let ended = tr.terminated || tr.truncated;
        if ended {
            let (ret, len) = (self.episode_return, self.episode_len);
            self.log_row(t, "charts/episode_return", ret);
            self.log_row(t, "charts/episode_length", len as f64);
            self.last_episode_return = Some(ret);
            self.episodes += 1;
            self.episodes_in_task += 1;
            self.needs_reset = true;
            if self.episodes_in_task >= self.config.multitask.switch_every_episodes {
                self.episodes_in_task = 0;
                self.task = (self.task + 1) % self.num_tasks();
            }
        }
        if self.step.is_multiple_of(self.config.log_every) && self.loss_count > 0 {
            let c = self.loss_count as f64;
            for i in 0..5 {
                let (k, v) = (self.loss_keys[i], self.loss_sums[i] / c);
                self.log_row(t, k, v);
            }
            self.loss_sums = [0.0; 5];
            self.loss_count = 0;
        }
        if self.config.eval_every > 0 && self.step.is_multiple_of(self.config.eval_every) {
            for k in 0..self.num_tasks() {
                let r = eval_episodes(
                    &mut self.agents[k],
                    self.eval_envs[k].as_mut(),
                    self.config.eval_episodes,
                    EVAL_MAX_STEPS,
                )?;
                let mean = r.iter().sum::<f64>() / r.len() as f64;
                self.last_eval[k] = Some(mean);
                self.log_row(k, "charts/eval_return", mean);
            }
        }
        Ok(ended)
    }

    /// Evaluate every task's agent now (deterministic, `episodes` episodes each).
    pub fn evaluate_now(&mut self, episodes: u64) -> Result<Vec<TaskEval>, RlError> {
        let mut out = Vec::new();
        for k in 0..self.num_tasks() {
            let returns = eval_episodes(
                &mut self.agents[k],
                self.eval_envs[k].as_mut(),
                episodes,
                EVAL_MAX_STEPS,
            )?;
            let mean_return = returns.iter().sum::<f64>() / returns.len().max(1) as f64;
            out.push(TaskEval {
                task: k,
                name: self.eval_envs[k].name().to_string(),
                returns,
                mean_return,
            });
        }
        Ok(out)
    }

    /// Serialise the whole state (call after [`Trainer::take_log`], so that the pending log
    /// is empty and `log_bytes` counts every row written).
    pub fn checkpoint_payload(&self) -> Vec<u8> {
        debug_assert!(self.log.is_empty(), "take_log before checkpointing");
        let mut w = Writer::default();
        w.bytes(serde_json::to_string(&self.config).unwrap().as_bytes());
        w.u64(self.num_tasks() as u64);
        w.u64(self.obs_dim as u64);
        w.u64(self.act_dim as u64);
        w.u64(self.step);
        for ag in &self.agents {
            ag.save(&mut w);
        }
        w.u64(self.updates);
        w.u64(self.episodes);
        w.u64(self.task as u64);
        w.u64(self.episodes_in_task);
        w.u64(self.needs_reset as u64);
        w.u64(self.episode_seed);
        w.f64(self.episode_return);
        w.u64(self.episode_len);
        w.f32s(&self.episode_actions);
        w.f32s(&self.obs);
        for s in self.loss_sums {
            w.f64(s);
        }
        w.u64(self.loss_count);
        w.u64(self.last_episode_return.is_some() as u64);
        w.f64(self.last_episode_return.unwrap_or(0.0));
        for e in &self.last_eval {
            w.u64(e.is_some() as u64);
            w.f64(e.unwrap_or(0.0));
        }
        w.u64(self.log_bytes);
        w.rng(&self.act_rng.state());
        w.rng(&self.update_rng.state());
        w.u64(self.buffers.len() as u64);
        for b in &self.buffers {
            b.save(&mut w);
        }
        w.buf
    }

    /// Rebuild a learner from a checkpoint payload. `config` may differ from the checkpoint's
    /// only in `total_steps` (anything else would change the run).
    pub fn from_checkpoint(
        config: &TrainConfig,
        factory: &dyn EnvFactory,
        payload: &[u8],
        path: &Path,
    ) -> Result<Self, RlError> {
        let corrupt = |reason: String| RlError::CorruptCheckpoint {
            path: path.display().to_string(),
            reason,
        };
        let mut r = Reader::new(payload);
        let saved = read_config(&mut r).map_err(corrupt)?;
        compare_configs(&saved, config)?;
        let mut tr = Trainer::new(config, factory)?;
        let (n, o, a) = read_dims(&mut r).map_err(corrupt)?;
        check_dims(&tr, n, o, a)?;
        (|| -> Result<(), String> {
            tr.step = r.u64()?;
            for ag in &mut tr.agents {
                ag.load(&mut r)?;
            }
            tr.updates = r.u64()?;
            tr.episodes = r.u64()?;
            tr.task = r.u64()? as usize;
            if tr.task >= n {
                return Err("task index out of range".into());
            }
            tr.episodes_in_task = r.u64()?;
            tr.needs_reset = r.u64()? != 0;
            tr.episode_seed = r.u64()?;
            tr.episode_return = r.f64()?;
            tr.episode_len = r.u64()?;
            tr.episode_actions = r.f32_vec()?;
            if tr.episode_actions.len() as u64 != tr.episode_len * a as u64 {
                return Err("episode action record has the wrong length".into());
            }
            r.f32s_into(&mut tr.obs)?;
            for s in &mut tr.loss_sums {
                *s = r.f64()?;
            }
            tr.loss_count = r.u64()?;
            let some = r.u64()? != 0;
            let v = r.f64()?;
            tr.last_episode_return = some.then_some(v);
            for e in &mut tr.last_eval {
                let some = r.u64()? != 0;
                let v = r.f64()?;
                *e = some.then_some(v);
            }
            tr.log_bytes = r.u64()?;
            tr.act_rng = Rng::from_state(&r.rng()?);
            tr.update_rng = Rng::from_state(&r.rng()?);
            let nb = r.u64()? as usize;
            if nb != tr.buffers.len() {
                return Err(format!(
                    "{nb} replay buffers, the config needs {}",
                    tr.buffers.len()
                ));
            }
            for b in &mut tr.buffers {
                b.load_into(&mut r)?;
            }
            if !r.finished() {
                return Err("trailing bytes after the payload".into());
            }
            Ok(())
        })()
        .map_err(corrupt)?;
        tr.log.clear();
        // Bring the environment back to the middle of the interrupted episode.
        if !tr.needs_reset {
            let t = tr.task;
            let mut obs = vec![0.0f32; o];
            tr.envs[t].reset(tr.episode_seed, &mut obs)?;
            for act in tr.episode_actions.chunks_exact(a) {
                tr.envs[t].step(act, &mut obs)?;
            }
            if obs
                .iter()
                .zip(&tr.obs)
                .any(|(x, y)| x.to_bits() != y.to_bits())
            {
                return Err(RlError::NonDeterministicEnv(format!(
                    "replaying {} recorded actions of task {t} did not reproduce the saved observation",
                    tr.episode_len
                )));
            }
        }
        Ok(tr)
    }
}

fn read_config(r: &mut Reader) -> Result<TrainConfig, String> {
    let json = r.bytes()?;
    serde_json::from_slice(json).map_err(|e| format!("config record: {e}"))
}

fn read_dims(r: &mut Reader) -> Result<(usize, usize, usize), String> {
    Ok((r.u64()? as usize, r.u64()? as usize, r.u64()? as usize))
}

fn check_dims(tr: &Trainer, n: usize, o: usize, a: usize) -> Result<(), RlError> {
    if n != tr.num_tasks() {
        return Err(RlError::config(
            "tasks",
            format!(
                "the checkpoint has {n} tasks, the factory gives {}",
                tr.num_tasks()
            ),
        ));
    }
    if o != tr.obs_dim {
        return Err(RlError::DimMismatch {
            what: "observation",
            task: 0,
            expected: o,
            got: tr.obs_dim,
        });
    }
    if a != tr.act_dim {
        return Err(RlError::DimMismatch {
            what: "action",
            task: 0,
            expected: a,
            got: tr.act_dim,
        });
    }
    Ok(())
}

/// Resuming may change only `total_steps`; any other difference is an error naming the field.
fn compare_configs(saved: &TrainConfig, given: &TrainConfig) -> Result<(), RlError> {
    let mut s = serde_json::to_value(saved).unwrap();
    let mut g = serde_json::to_value(given).unwrap();
    s["total_steps"] = 0.into();
    g["total_steps"] = 0.into();
    if let (Some(so), Some(go)) = (s.as_object(), g.as_object()) {
        for (k, sv) in so {
            let gv = go.get(k).cloned().unwrap_or_default();
            if *sv != gv {
                return Err(RlError::ResumeConfigMismatch {
                    field: k.clone(),
                    checkpoint: sv.to_string(),
                    given: gv.to_string(),
                });
            }
        }
    }
    Ok(())
}

fn append(path: &Path, text: &str) -> Result<(), RlError> {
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
    let ckpt = out_dir.join(CHECKPOINT_FILE);
    let log_path = out_dir.join(LOG_FILE);
    let timing_path = out_dir.join(TIMING_FILE);
    let mut tr;
    if resume {
        let payload = checkpoint::load_file(&ckpt)?;
        tr = Trainer::from_checkpoint(config, factory, &payload, &ckpt)?;
        let len = std::fs::metadata(&log_path).map(|m| m.len()).unwrap_or(0);
        if len < tr.log_bytes {
            return Err(RlError::CorruptCheckpoint {
                path: log_path.display().to_string(),
                reason: format!(
                    "log has {len} bytes, the checkpoint recorded {}",
                    tr.log_bytes
                ),
            });
        }
        let f = std::fs::OpenOptions::new()
            .write(true)
            .open(&log_path)
            .map_err(|e| RlError::io(&log_path, e))?;
        f.set_len(tr.log_bytes)
            .map_err(|e| RlError::io(&log_path, e))?;
    } else {
        if ckpt.exists() {
            return Err(RlError::RunExists(out_dir.display().to_string()));
        }
        tr = Trainer::new(config, factory)?;
        std::fs::create_dir_all(out_dir).map_err(|e| RlError::io(out_dir, e))?;
        checkpoint::write_atomic(&out_dir.join("config.toml"), config.to_toml().as_bytes())?;
        std::fs::write(&log_path, "").map_err(|e| RlError::io(&log_path, e))?;
        std::fs::write(&timing_path, "step,charts/sps,wall_seconds\n")
            .map_err(|e| RlError::io(&timing_path, e))?;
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
        checkpoint::save_file(&ckpt, &tr.checkpoint_payload())
    };
    let mut saved_at = None;
    while tr.step < config.total_steps {
        let ended = tr.step_once()?;
        if ended {
            append(&log_path, &tr.take_log())?;
            progress(&snapshot(&tr, config.total_steps, sps(&tr)));
        }
        if config.checkpoint_every > 0 && tr.step.is_multiple_of(config.checkpoint_every) {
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

/// A trained policy loaded from a run directory (deterministic mean actions).
#[derive(Debug, Clone)]
pub struct Policy {
    /// The run's configuration.
    pub config: TrainConfig,
    /// One agent per task.
    pub agents: Vec<Agent>,
    /// Environment steps trained.
    pub trained_steps: u64,
    rng: Rng,
}

impl Policy {
    /// Observation size.
    pub fn obs_dim(&self) -> usize {
        self.agents[0].obs_dim()
    }
    /// Action size.
    pub fn act_dim(&self) -> usize {
        self.agents[0].act_dim()
    }
    /// Mean action tanh(μ(obs)) of task `task`'s policy.
    pub fn act(&mut self, task: usize, obs: &[f32], action: &mut [f32]) {
        self.agents[task].act(obs, &mut self.rng, true, action);
    }
}

/// Load the policies of the run in `run_dir` (reads `checkpoint.bin`).
pub fn load_policy(run_dir: &Path) -> Result<Policy, RlError> {
    let path = run_dir.join(CHECKPOINT_FILE);
    let payload = checkpoint::load_file(&path)?;
    let corrupt = |reason: String| RlError::CorruptCheckpoint {
        path: path.display().to_string(),
        reason,
    };
    let mut r = Reader::new(&payload);
    let config = read_config(&mut r).map_err(corrupt)?;
    config.validate()?;
    let (n, o, a) = read_dims(&mut r).map_err(corrupt)?;
    if n == 0 || o == 0 || a == 0 {
        return Err(corrupt("empty task or size record".into()));
    }
    let trained_steps = r.u64().map_err(corrupt)?;
    let mut agents = Vec::with_capacity(n);
    for _ in 0..n {
        let mut ag = Agent::new(&config, o, a, &mut Rng::new(0));
        ag.load(&mut r).map_err(corrupt)?;
        agents.push(ag);
    }
    Ok(Policy {
        config,
        agents,
        trained_steps,
        rng: Rng::new(0),
    })
}

/// Evaluate the run in `run_dir`: `episodes` deterministic episodes per task (seeds
/// `EVAL_SEED_BASE + i`), on environments from `factory` (sizes are checked).
pub fn evaluate(
    run_dir: &Path,
    episodes: u64,
    factory: &dyn EnvFactory,
) -> Result<EvalSummary, RlError> {
    if episodes == 0 {
        return Err(RlError::config("episodes", "must be > 0"));
    }
    let mut policy = load_policy(run_dir)?;
    if factory.num_tasks() != policy.agents.len() {
        return Err(RlError::config(
            "tasks",
            format!(
                "the run has {} tasks, the factory gives {}",
                policy.agents.len(),
                factory.num_tasks()
            ),
        ));
    }
    let mut tasks = Vec::new();
    for (k, agent) in policy.agents.iter_mut().enumerate() {
        let mut env = factory.make(k)?;
        if env.obs_dim() != agent.obs_dim() {
            return Err(RlError::DimMismatch {
                what: "observation",
                task: k,
                expected: agent.obs_dim(),
                got: env.obs_dim(),
            });
        }
        if env.act_dim() != agent.act_dim() {
            return Err(RlError::DimMismatch {
                what: "action",
                task: k,
                expected: agent.act_dim(),
                got: env.act_dim(),
            });
        }
        let returns = eval_episodes(agent, env.as_mut(), episodes, EVAL_MAX_STEPS)?;
        let mean_return = returns.iter().sum::<f64>() / returns.len() as f64;
        tasks.push(TaskEval {
            task: k,
            name: env.name().to_string(),
            returns,
            mean_return,
        });
    }
    let all: Vec<f64> = tasks
        .iter()
        .flat_map(|t| t.returns.iter().copied())
        .collect();
    Ok(EvalSummary {
        mean_return: all.iter().sum::<f64>() / all.len() as f64,
        tasks,
        trained_steps: policy.trained_steps,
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

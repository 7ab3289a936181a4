//! [`PpoRunner`]: PPO's training loop on batched environments (one [`VecEnv`] of `num_envs`
//! per task), and [`train_ppo`], the loop with the run directory's files (the same files as
//! SAC's [`crate::train`]: `config.toml`, `log.csv`, `timing.csv`, `checkpoint.bin`, and
//! `policy.safetensors` in PPO's layout, [`crate::ppo_policy_file`]).
//!
//! One iteration: every task collects `rollout_steps` steps of its `num_envs` environments
//! (batched inference: one matrix product per step), computes GAE(λ), adds the rollout to its
//! observation statistics; then [`Ppo::update`] trains every task's policy (and the shared or
//! per-task critic). Steps count every task's transitions, so an iteration is
//! `tasks × num_envs × rollout_steps` steps and a run stops at the first iteration boundary at
//! or past `total_steps`. Evaluations (parallel over episodes) and checkpoints fall on the
//! first iteration boundary at or past each multiple of `eval_every` / `checkpoint_every`.
//!
//! Resume: a checkpoint holds, for every environment, its episode count and the actions of
//! its current episode; resuming replays them ([`VecEnv::restore`]), so a resumed run is bit
//! for bit the uninterrupted one (a test).

use crate::checkpoint::{self, Reader, Writer};
use crate::config::TrainConfig;
use crate::env_factory::EnvFactory;
use crate::error::RlError;
use crate::evaluate::{EVAL_MAX_STEPS, eval_episode_stats, eval_jump_rows};
use crate::ppo::{Ppo, PpoStats};
use crate::rng::{Rng, mix_seed};
use crate::rollout::Rollout;
use crate::train::{
    CHECKPOINT_FILE, LOG_FILE, LOG_HEADER, Progress, TIMING_FILE, TrainSummary, append, cut_log,
    refuse_existing_run, resume_run_dir, start_run_dir,
};
use crate::trainer::penalized_reward;
use crate::trainer_checkpoint::{read_batches, restore_batches, save_batches};
use lunar_env::{Env, VecEnv};
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// PPO's whole training state (module doc). Public so that tests and tools can drive it.
pub struct PpoRunner {
    /// Configuration.
    pub config: TrainConfig,
    /// The learner.
    pub ppo: Ppo,
    /// One batch of environments per task.
    pub envs: Vec<VecEnv>,
    eval_envs: Vec<Vec<Box<dyn Env>>>,
    rollouts: Vec<Rollout>,
    actions: Vec<f32>,
    raw_obs: Vec<f32>,
    /// Actions of every environment's current episode (task, env): what resume replays.
    histories: Vec<Vec<Vec<f32>>>,
    act_rng: Rng,
    update_rng: Rng,
    /// Environment steps done (all tasks).
    pub step: u64,
    /// Iterations done.
    pub iteration: u64,
    /// Episodes finished (all tasks).
    pub episodes: u64,
    /// Return of the last finished episode.
    pub last_episode_return: Option<f64>,
    /// Last evaluation's mean return per task.
    pub last_eval: Vec<Option<f64>>,
    log: String,
    log_bytes: u64,
}

impl std::fmt::Debug for PpoRunner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PpoRunner")
            .field("step", &self.step)
            .field("iteration", &self.iteration)
            .finish_non_exhaustive()
    }
}

impl PpoRunner {
    /// A fresh run of `factory`'s tasks (validates the config and the task sizes).
    pub fn new(config: &TrainConfig, factory: &dyn EnvFactory) -> Result<Self, RlError> {
        config.validate()?;
        if config.algo != crate::Algo::Ppo {
            return Err(RlError::config("algo", "PpoRunner trains algo = \"ppo\""));
        }
        let tasks = factory.num_tasks();
        if tasks == 0 {
            return Err(RlError::config("tasks", "at least one task is needed"));
        }
        let n = config.num_envs;
        let mut envs = Vec::with_capacity(tasks);
        let mut eval_envs = Vec::with_capacity(tasks);
        for k in 0..tasks {
            let batch = (0..n)
                .map(|_| factory.make(k))
                .collect::<Result<Vec<_>, _>>()?;
            envs.push(VecEnv::new(batch, mix_seed(config.seed, 1_000 + k as u64))?);
            eval_envs.push(crate::trainer::make_eval_envs(
                factory,
                k,
                config.eval_episodes,
            )?);
        }
        let (o, a) = (envs[0].obs_dim(), envs[0].act_dim());
        for (k, e) in envs.iter().enumerate() {
            for (what, got, expected) in
                [("observation", e.obs_dim(), o), ("action", e.act_dim(), a)]
            {
                if got != expected {
                    return Err(RlError::DimMismatch {
                        what,
                        task: k,
                        expected,
                        got,
                    });
                }
            }
        }
        let t = config.ppo.rollout_steps;
        let ppo = Ppo::new(
            config,
            tasks,
            o,
            a,
            &mut Rng::new(mix_seed(config.seed, 100)),
        );
        let mut runner = Self {
            config: config.clone(),
            ppo,
            eval_envs,
            rollouts: (0..tasks).map(|_| Rollout::new(t, n, o, a)).collect(),
            actions: vec![0.0; n * a],
            raw_obs: vec![0.0; t * n * o],
            histories: vec![vec![Vec::new(); n]; tasks],
            act_rng: Rng::new(mix_seed(config.seed, 2)),
            update_rng: Rng::new(mix_seed(config.seed, 3)),
            step: 0,
            iteration: 0,
            episodes: 0,
            last_episode_return: None,
            last_eval: vec![None; tasks],
            log: String::from(LOG_HEADER),
            log_bytes: 0,
            envs,
        };
        for e in &mut runner.envs {
            e.reset()?;
        }
        Ok(runner)
    }

    /// Number of tasks.
    pub fn num_tasks(&self) -> usize {
        self.envs.len()
    }

    /// Steps one iteration adds.
    pub fn steps_per_iteration(&self) -> u64 {
        (self.num_tasks() * self.config.num_envs * self.config.ppo.rollout_steps) as u64
    }

    fn log_row(&mut self, task: usize, key: &str, value: f64) {
        let _ = writeln!(self.log, "{},{},{},{}", self.step, task, key, value);
    }

    /// Log rows produced since the last call.
    pub fn take_log(&mut self) -> String {
        let s = std::mem::take(&mut self.log);
        self.log_bytes += s.len() as u64;
        s
    }

    /// Collect task `k`'s rollout (module doc); returns the episodes it finished.
    fn collect(&mut self, k: usize) -> Result<u64, RlError> {
        let (o, a, n) = (
            self.envs[k].obs_dim(),
            self.envs[k].act_dim(),
            self.config.num_envs,
        );
        let (gamma, scale) = (self.config.gamma as f32, self.config.reward_scale);
        let mut ended = 0;
        self.rollouts[k]
            .log_std
            .copy_from_slice(&self.ppo.policies[k].log_std);
        for t in 0..self.config.ppo.rollout_steps {
            self.raw_obs[t * n * o..(t + 1) * n * o].copy_from_slice(self.envs[k].obs());
            let r = &mut self.rollouts[k];
            self.ppo.act(
                k,
                self.envs[k].obs(),
                &mut self.act_rng,
                &mut self.actions,
                r,
                t,
            );
            self.envs[k].step(&self.actions)?;
            for i in 0..n {
                let act = &self.actions[i * a..(i + 1) * a];
                let env = &self.envs[k];
                let mut reward =
                    (scale * penalized_reward(&self.config, env.rewards()[i], act)) as f32;
                let done = env.done(i);
                if env.truncated()[i] && !env.terminated()[i] {
                    let last = &env.final_obs()[i * o..(i + 1) * o];
                    reward += gamma * self.ppo.value_one(k, last);
                }
                let s = t * n + i;
                self.rollouts[k].reward[s] = reward;
                self.rollouts[k].done[s] = if done { 1.0 } else { 0.0 };
                if done {
                    let (ret, len) = (self.envs[k].ended_return(i), self.envs[k].ended_length(i));
                    self.log_row(k, "charts/episode_return", ret);
                    self.log_row(k, "charts/episode_length", len as f64);
                    self.last_episode_return = Some(ret);
                    self.histories[k][i].clear();
                    ended += 1;
                } else {
                    self.histories[k][i].extend_from_slice(act);
                }
            }
        }
        let r = &mut self.rollouts[k];
        self.ppo.values(k, self.envs[k].obs(), &mut r.last_value);
        r.compute_advantages(gamma, self.config.ppo.gae_lambda as f32);
        self.ppo.policies[k].norm.update(&self.raw_obs);
        Ok(ended)
    }

    /// One iteration: every task's rollout, the update, logs, and any evaluation that falls on
    /// it. Returns the update's statistics per task.
    pub fn iterate(&mut self) -> Result<Vec<PpoStats>, RlError> {
        for k in 0..self.num_tasks() {
            let ended = self.collect(k)?;
            self.episodes += ended;
        }
        let before = self.step;
        self.step += self.steps_per_iteration();
        let stats = self.ppo.update(&self.rollouts, &mut self.update_rng);
        self.iteration += 1;
        for (k, s) in stats.iter().enumerate() {
            for (key, v) in s.rows() {
                self.log_row(k, key, v);
            }
        }
        let every = self.config.eval_every;
        if every > 0 && before / every != self.step / every {
            self.evaluate_now()?;
        }
        Ok(stats)
    }

    /// Evaluate every task's policy now (deterministic, parallel over episodes) and log it.
    pub fn evaluate_now(&mut self) -> Result<Vec<Vec<f64>>, RlError> {
        let mut all = Vec::new();
        for k in 0..self.num_tasks() {
            let pol = &self.ppo.policies[k];
            let episodes = eval_episode_stats(
                pol,
                &mut self.eval_envs[k],
                self.config.eval_episodes,
                EVAL_MAX_STEPS,
            )?;
            let r: Vec<f64> = episodes.iter().map(|e| e.ret).collect();
            let mean = r.iter().sum::<f64>() / r.len().max(1) as f64;
            self.last_eval[k] = Some(mean);
            self.log_row(k, "charts/eval_return", mean);
            for (key, v) in eval_jump_rows(&episodes) {
                self.log_row(k, key, v);
            }
            all.push(r);
        }
        Ok(all)
    }

    /// The whole state as checkpoint bytes (after [`Self::take_log`]).
    pub fn checkpoint_payload(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.bytes(
            serde_json::to_string(&self.config)
                .unwrap_or_default()
                .as_bytes(),
        );
        w.u64(self.num_tasks() as u64);
        w.u64(self.envs[0].obs_dim() as u64);
        w.u64(self.envs[0].act_dim() as u64);
        w.u64(self.step);
        w.u64(self.iteration);
        w.u64(self.episodes);
        w.u64(self.log_bytes);
        w.opt_f64(self.last_episode_return);
        for e in &self.last_eval {
            w.opt_f64(*e);
        }
        w.rng(&self.act_rng.state());
        w.rng(&self.update_rng.state());
        self.ppo.save(&mut w);
        save_batches(&mut w, &self.envs, &self.histories);
        w.buf
    }

    /// Replace the fresh learner with the one saved in a PPO checkpoint payload (`init_from`):
    /// parameters, optimiser moments, observation statistics and rate. Counters, environments
    /// and random streams stay fresh. On an error the runner is unchanged.
    pub fn warm_start(&mut self, payload: &[u8], path: &Path) -> Result<(), RlError> {
        let culprit =
            |reason: String| RlError::config("init_from", format!("{}: {reason}", path.display()));
        let mut r = Reader::new(payload);
        let saved = crate::trainer_checkpoint::read_config(&mut r).map_err(culprit)?;
        if saved.algo != crate::Algo::Ppo {
            return Err(culprit(format!("is a {:?} run, not PPO", saved.algo)));
        }
        if saved.hidden != self.config.hidden {
            return Err(culprit(format!(
                "hidden {:?} differs from this run's {:?}",
                saved.hidden, self.config.hidden
            )));
        }
        if saved.ppo.shared_critic != self.config.ppo.shared_critic {
            return Err(culprit("ppo.shared_critic differs from this run's".into()));
        }
        let (n, o, a) = crate::trainer_checkpoint::read_dims(&mut r).map_err(culprit)?;
        let here = (
            self.num_tasks(),
            self.envs[0].obs_dim(),
            self.envs[0].act_dim(),
        );
        if (n, o, a) != here {
            return Err(culprit(format!(
                "tasks / obs / act sizes ({n}, {o}, {a}) differ from this run's {here:?}"
            )));
        }
        let mut ppo = self.ppo.clone();
        (|| -> Result<(), String> {
            for _ in 0..4 {
                r.u64()?; // step, iteration, episodes, log bytes
            }
            r.opt_f64()?; // last episode return
            for _ in 0..n {
                r.opt_f64()?; // last evaluation per task
            }
            r.rng()?; // action and update streams
            r.rng()?;
            ppo.load(&mut r)
        })()
        .map_err(culprit)?;
        self.ppo = ppo;
        Ok(())
    }

    /// Rebuild a run from a checkpoint payload; `config` may differ from the saved one only in
    /// `total_steps`.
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
        let saved = crate::trainer_checkpoint::read_config(&mut r).map_err(corrupt)?;
        crate::trainer_checkpoint::compare_configs(&saved, config)?;
        let mut run = Self::new(config, factory)?;
        let (n, o, a) = crate::trainer_checkpoint::read_dims(&mut r).map_err(corrupt)?;
        if (n, o, a)
            != (
                run.num_tasks(),
                run.envs[0].obs_dim(),
                run.envs[0].act_dim(),
            )
        {
            return Err(corrupt(format!(
                "tasks / obs / act sizes ({n}, {o}, {a}) differ from the environments'"
            )));
        }
        let mut episodes = Vec::new();
        (|| -> Result<(), String> {
            run.step = r.u64()?;
            run.iteration = r.u64()?;
            run.episodes = r.u64()?;
            run.log_bytes = r.u64()?;
            run.last_episode_return = r.opt_f64()?;
            for e in &mut run.last_eval {
                *e = r.opt_f64()?;
            }
            run.act_rng = Rng::from_state(&r.rng()?);
            run.update_rng = Rng::from_state(&r.rng()?);
            run.ppo.load(&mut r)?;
            episodes = read_batches(&mut r, &mut run.histories, a)?;
            if !r.finished() {
                return Err("trailing bytes after the payload".into());
            }
            Ok(())
        })()
        .map_err(corrupt)?;
        run.log.clear();
        restore_batches(&mut run.envs, &episodes, &run.histories)?;
        Ok(run)
    }
}

/// Train PPO for `config.total_steps` steps in `out_dir`, or continue the run there when
/// `resume` (module doc). Calls `progress` after every iteration. Nothing in `out_dir` is
/// touched before the config, the tasks and (on resume) the checkpoint have been checked.
pub fn train_ppo(
    config: &TrainConfig,
    factory: &dyn EnvFactory,
    out_dir: &Path,
    resume: bool,
    progress: &mut dyn FnMut(&Progress),
) -> Result<TrainSummary, RlError> {
    let ckpt = out_dir.join(CHECKPOINT_FILE);
    let log_path = out_dir.join(LOG_FILE);
    let timing_path = out_dir.join(TIMING_FILE);
    let mut run = if resume {
        let payload = checkpoint::load_file(&ckpt)?;
        let run = PpoRunner::from_checkpoint(config, factory, &payload, &ckpt)?;
        cut_log(&log_path, run.log_bytes)?;
        resume_run_dir(config, out_dir)?;
        run
    } else {
        refuse_existing_run(out_dir)?;
        let mut run = PpoRunner::new(config, factory)?;
        if let Some(dir) = &config.init_from {
            let path = Path::new(dir).join(CHECKPOINT_FILE);
            let payload = checkpoint::load_file(&path)?;
            run.warm_start(&payload, &path)?;
        }
        start_run_dir(config, out_dir)?;
        run
    };
    let names: Vec<&'static str> = run.envs.iter().map(|e| e.name()).collect();
    let start = Instant::now();
    let start_step = run.step;
    let sps =
        |run: &PpoRunner| (run.step - start_step) as f64 / start.elapsed().as_secs_f64().max(1e-9);
    let save = |run: &mut PpoRunner| -> Result<(), RlError> {
        append(&log_path, &run.take_log())?;
        let line = format!(
            "{},{},{}\n",
            run.step,
            sps(run),
            start.elapsed().as_secs_f64()
        );
        append(&timing_path, &line)?;
        crate::ppo_policy_file::write_ppo_policy(
            &out_dir.join(crate::POLICY_FILE),
            &run.ppo.policies,
            &run.config,
            &names,
            run.step,
        )?;
        checkpoint::save_file(&ckpt, &run.checkpoint_payload())
    };
    let mut saved_at = None;
    let every = config.checkpoint_every;
    let snap_every = config.snapshot_every;
    while run.step < config.total_steps {
        let before = run.step;
        run.iterate()?;
        if snap_every > 0 && before / snap_every != run.step / snap_every {
            write_snapshot(&run, &names, out_dir)?;
        }
        append(&log_path, &run.take_log())?;
        let report = Progress {
            step: run.step,
            total_steps: config.total_steps,
            episodes: run.episodes,
            updates: run.iteration,
            task: 0,
            task_name: names[0],
            last_episode_return: run.last_episode_return,
            last_eval_return: run.last_eval[0],
            sps: sps(&run),
            info: &[],
        };
        progress(&report);
        if every > 0 && before / every != run.step / every {
            save(&mut run)?;
            saved_at = Some(run.step);
        }
    }
    if saved_at != Some(run.step) {
        save(&mut run)?;
    }
    Ok(TrainSummary {
        steps: run.step,
        start_step,
        episodes: run.episodes,
        updates: run.iteration,
        last_eval_return: run.last_eval.clone(),
        wall_seconds: start.elapsed().as_secs_f64(),
    })
}

/// Directory of the policy snapshots of `snapshot_every`, in the run directory.
pub const SNAPSHOT_DIR: &str = "policies";

/// The snapshot file of the policy at `step`: `policies/policy-<step>.safetensors`, the step
/// zero-padded to 10 digits so that the names sort by step.
pub fn snapshot_path(out_dir: &Path, step: u64) -> std::path::PathBuf {
    out_dir
        .join(SNAPSHOT_DIR)
        .join(format!("policy-{step:010}.safetensors"))
}

/// Writes the current policy as a snapshot (same format as `policy.safetensors`).
fn write_snapshot(run: &PpoRunner, names: &[&'static str], out_dir: &Path) -> Result<(), RlError> {
    let path = snapshot_path(out_dir, run.step);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| RlError::io(dir, e))?;
    }
    crate::ppo_policy_file::write_ppo_policy(&path, &run.ppo.policies, &run.config, names, run.step)
}

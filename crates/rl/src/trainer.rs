//! [`Trainer`]: the learner's whole state and one environment step of Algorithm 2 (act,
//! store in the shared or per-task buffer, the current task's gradient steps, episode ends,
//! task switches every R episodes, loss logs, periodic evaluation).

use crate::agent::Agent;
use crate::common::Acting;
use crate::config::TrainConfig;
use crate::env_factory::EnvFactory;
use crate::error::RlError;
use crate::evaluate::{
    EVAL_MAX_STEPS, EVAL_SEED_BASE, TaskEval, eval_episode_stats, eval_episodes, eval_jump_rows,
    q_check,
};
use crate::replay::{Batch, ReplayBuffer};
use crate::rng::{Rng, mix_seed};
use crate::train::LOG_HEADER;
use lunar_env::{Env, InfoEntry, VecEnv};
use std::fmt::Write as _;

/// The learner's whole state; [`train`] wraps it with files. Public so that tests and tools
/// can drive it step by step.
pub struct Trainer {
    /// Configuration.
    pub config: TrainConfig,
    /// One agent per task.
    pub agents: Vec<Agent>,
    /// One shared buffer, or one per task.
    pub buffers: Vec<ReplayBuffer>,
    pub(crate) envs: Vec<Box<dyn Env>>,
    /// Per task, the environments its evaluation episodes run on in parallel.
    pub(crate) eval_envs: Vec<Vec<Box<dyn Env>>>,
    pub(crate) obs_dim: usize,
    pub(crate) act_dim: usize,
    pub(crate) batch: Batch,
    pub(crate) act_rng: Rng,
    pub(crate) update_rng: Rng,
    /// Environment steps done.
    pub step: u64,
    /// Gradient steps done.
    pub updates: u64,
    /// Episodes finished.
    pub episodes: u64,
    /// Current task.
    pub task: usize,
    pub(crate) episodes_in_task: u64,
    pub(crate) needs_reset: bool,
    pub(crate) episode_seed: u64,
    pub(crate) episode_return: f64,
    pub(crate) episode_len: u64,
    pub(crate) episode_actions: Vec<f32>,
    pub(crate) obs: Vec<f32>,
    pub(crate) next_obs: Vec<f32>,
    pub(crate) action: Vec<f32>,
    pub(crate) loss_sums: [f64; 5],
    pub(crate) loss_keys: [&'static str; 5],
    pub(crate) loss_count: u64,
    /// Last finished episode's return.
    pub last_episode_return: Option<f64>,
    /// Last evaluation's mean return per task.
    pub last_eval: Vec<Option<f64>>,
    pub(crate) log: String,
    pub(crate) log_bytes: u64,
    /// With `num_envs` > 1: one batch of environments per task (empty otherwise).
    pub(crate) vec_envs: Vec<VecEnv>,
    /// Batched acting buffers of a round (`num_envs` > 1).
    pub(crate) round_acting: Option<Acting>,
    /// A round's observations before its step and its actions (num_envs × obs / act).
    pub(crate) round_obs: Vec<f32>,
    pub(crate) round_actions: Vec<f32>,
    /// Actions of every batched environment's current episode (task, env): what resume replays.
    pub(crate) histories: Vec<Vec<Vec<f32>>>,
    /// The last step (or round) ran training's evaluation.
    pub evaluated: bool,
}

/// `every` > 0 and a multiple of it lies in (`before`, `after`].
pub(crate) fn crossed(before: u64, after: u64, every: u64) -> bool {
    every > 0 && before / every != after / every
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

/// `reward` − `action_penalty` · mean_j a_j² (actions in [−1, 1]): what the learner stores
/// (before `reward_scale`), and what [`crate::q_check`] sums.
pub fn penalized_reward(config: &TrainConfig, reward: f64, action: &[f32]) -> f64 {
    let lam = config.action_penalty;
    if lam == 0.0 {
        return reward;
    }
    let ms = action.iter().map(|&x| (x as f64) * (x as f64)).sum::<f64>() / action.len() as f64;
    reward - lam * ms
}

/// The environments task `task`'s evaluations run on in parallel: one per episode, at most
/// one per rayon thread (the returns do not depend on how many).
pub(crate) fn make_eval_envs(
    factory: &dyn EnvFactory,
    task: usize,
    episodes: u64,
) -> Result<Vec<Box<dyn Env>>, RlError> {
    let n = (episodes as usize).clamp(1, rayon::current_num_threads().max(1));
    (0..n)
        .map(|_| factory.make_eval(task).map_err(RlError::from))
        .collect()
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
            eval_envs.push(make_eval_envs(factory, k, config.eval_episodes)?);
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
            .collect::<Result<Vec<_>, _>>()?;
        let nb = config.num_envs;
        let mut vec_envs = Vec::new();
        if nb > 1 {
            for k in 0..n {
                let batch = (0..nb)
                    .map(|_| factory.make(k))
                    .collect::<Result<Vec<_>, _>>()?;
                let mut v = VecEnv::new(batch, mix_seed(seed, 1_000 + k as u64))?;
                v.reset()?;
                vec_envs.push(v);
            }
        }
        let round_acting = (nb > 1).then(|| {
            let actor = agents[0].actor();
            let (lmin, lmax) = (config.log_std_min as f32, config.log_std_max as f32);
            Acting::with_batch(actor, a, nb, lmin, lmax)
        });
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
            crate::config::Algo::V2 | crate::config::Algo::Ppo => [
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
            vec_envs,
            round_acting,
            round_obs: vec![0.0; nb * o],
            round_actions: vec![0.0; nb * a],
            histories: vec![vec![Vec::new(); if nb > 1 { nb } else { 0 }]; n],
            evaluated: false,
        })
    }

    /// What `policy.safetensors` records besides the weights.
    pub fn policy_meta(&self) -> crate::PolicyMeta<'_> {
        crate::PolicyMeta {
            config: &self.config,
            task_names: self.envs.iter().map(|e| e.name().to_string()).collect(),
            trained_steps: self.step,
            task_steps: None,
        }
    }

    /// Number of tasks.
    pub fn num_tasks(&self) -> usize {
        self.agents.len()
    }

    /// Name of the current task.
    pub fn task_name(&self) -> &'static str {
        self.envs[self.task].name()
    }

    /// Diagnostics of the current environment's last step (a batch's first environment).
    pub fn info(&self) -> &[InfoEntry] {
        match self.vec_envs.get(self.task) {
            Some(v) => v.env(0).info(),
            None => self.envs[self.task].info(),
        }
    }

    pub(crate) fn buffer_index(&self, task: usize) -> usize {
        if self.config.multitask.shared_buffer {
            0
        } else {
            task
        }
    }

    /// `critic_init_return`: each agent's critics start at reward_scale · r̄ / (1 − γ), r̄ the
    /// mean learning reward of its task in its buffer (of the whole buffer if it has none).
    fn offset_critics(&mut self) {
        for k in 0..self.agents.len() {
            let buf = &self.buffers[self.buffer_index(k)];
            let mean = buf
                .mean_reward(Some(k as u32))
                .or_else(|| buf.mean_reward(None))
                .unwrap_or(0.0);
            let value = self.config.reward_scale * mean / (1.0 - self.config.gamma);
            self.agents[k].offset_critics(value as f32);
            self.log_row(k, "losses/critic_init", value);
        }
    }

    fn log_row(&mut self, task: usize, key: &str, value: f64) {
        let _ = writeln!(self.log, "{},{},{},{}", self.step, task, key, value);
    }

    /// The reward the learner stores: the environment's minus the action penalty
    /// (`action_penalty` · mean_j a_j², actions in [−1, 1]).
    pub fn learning_reward(&self, reward: f64, action: &[f32]) -> f64 {
        penalized_reward(&self.config, reward, action)
    }

    /// Log rows produced since the last call (the caller appends them to `log.csv`).
    pub fn take_log(&mut self) -> String {
        let s = std::mem::take(&mut self.log);
        self.log_bytes += s.len() as u64;
        s
    }

    /// One environment step of the current task (with `num_envs` > 1: one round of the
    /// current task's batch), its gradient steps, and any episode end, loss log or evaluation
    /// that falls on it. Returns true when an episode ended.
    pub fn step_once(&mut self) -> Result<bool, RlError> {
        self.evaluated = false;
        if self.config.num_envs > 1 {
            return self.step_round();
        }
        let t = self.task;
        let a = self.act_dim;
        let before = self.step;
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
        let learn_reward = self.learning_reward(tr.reward, &self.action);
        self.buffers[b].push(
            &self.obs,
            &self.action,
            learn_reward as f32,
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
        self.learn(t, b);
        let ended = tr.terminated || tr.truncated;
        if ended {
            self.end_episode(t, self.episode_return, self.episode_len);
            self.needs_reset = true;
            self.maybe_switch_task();
        }
        self.log_and_evaluate(t, before)?;
        Ok(ended)
    }

    /// One round with `num_envs` > 1: the current task's batch acts at once (one matrix
    /// product; uniform warm-up actions before `learning_starts`), steps in parallel, stores
    /// every transition (an ended episode's with its final observation), then the same
    /// gradient steps, episode ends, logs and evaluation as a single step.
    fn step_round(&mut self) -> Result<bool, RlError> {
        let (t, o, a, n) = (self.task, self.obs_dim, self.act_dim, self.config.num_envs);
        let before = self.step;
        self.round_obs.copy_from_slice(self.vec_envs[t].obs());
        if self.step < self.config.learning_starts {
            let k = self.config.warmup_action_scale as f32;
            for x in &mut self.round_actions {
                *x = k * self.act_rng.uniform_f32(-1.0, 1.0);
            }
        } else if let Some(acting) = &mut self.round_acting {
            let actor = self.agents[t].actor();
            acting.act(
                actor,
                &self.round_obs,
                &mut self.act_rng,
                false,
                &mut self.round_actions,
            );
        }
        self.vec_envs[t].step(&self.round_actions)?;
        let b = self.buffer_index(t);
        let mut ended = false;
        for i in 0..n {
            let act = &self.round_actions[i * a..(i + 1) * a];
            let venv = &self.vec_envs[t];
            let reward = penalized_reward(&self.config, venv.rewards()[i], act);
            self.buffers[b].push(
                &self.round_obs[i * o..(i + 1) * o],
                act,
                reward as f32,
                &venv.final_obs()[i * o..(i + 1) * o],
                venv.terminated()[i],
                t as u32,
            );
            if venv.done(i) {
                let (ret, len) = (venv.ended_return(i), venv.ended_length(i));
                self.histories[t][i].clear();
                self.end_episode(t, ret, len);
                ended = true;
            } else {
                self.histories[t][i].extend_from_slice(act);
            }
        }
        self.step += n as u64;
        self.learn(t, b);
        if ended {
            self.maybe_switch_task();
        }
        self.log_and_evaluate(t, before)?;
        Ok(ended)
    }

    /// Task `t`'s gradient steps on buffer `b` once learning started.
    fn learn(&mut self, t: usize, b: usize) {
        if self.step <= self.config.learning_starts
            || self.buffers[b].len() < self.config.batch_size
        {
            return;
        }
        if self.updates == 0 && self.config.critic_init_return {
            self.offset_critics();
        }
        let actor_on = self.step > self.config.actor_starts;
        for _ in 0..self.config.updates_per_step {
            let update_actor = actor_on && self.updates.is_multiple_of(self.config.actor_every);
            self.buffers[b].sample(&mut self.update_rng, &mut self.batch);
            let losses = self.agents[t].update(&self.batch, &mut self.update_rng, update_actor);
            for (s, (_, v)) in self.loss_sums.iter_mut().zip(losses) {
                *s += v;
            }
            self.loss_count += 1;
            self.updates += 1;
        }
    }

    /// Log an episode of task `t` that ended with return `ret` after `len` steps.
    fn end_episode(&mut self, t: usize, ret: f64, len: u64) {
        self.log_row(t, "charts/episode_return", ret);
        self.log_row(t, "charts/episode_length", len as f64);
        self.last_episode_return = Some(ret);
        self.episodes += 1;
        self.episodes_in_task += 1;
    }

    /// Algorithm 2's alternation: the next task after R episodes of this one.
    fn maybe_switch_task(&mut self) {
        if self.episodes_in_task >= self.config.multitask.switch_every_episodes {
            self.episodes_in_task = 0;
            self.task = (self.task + 1) % self.num_tasks();
        }
    }

    /// The loss log and the evaluation whose period a multiple of falls in (`before`, step].
    fn log_and_evaluate(&mut self, t: usize, before: u64) -> Result<(), RlError> {
        if crossed(before, self.step, self.config.log_every) && self.loss_count > 0 {
            let c = self.loss_count as f64;
            for i in 0..5 {
                let (k, v) = (self.loss_keys[i], self.loss_sums[i] / c);
                self.log_row(t, k, v);
            }
            self.loss_sums = [0.0; 5];
            self.loss_count = 0;
        }
        if crossed(before, self.step, self.config.eval_every) {
            self.evaluated = true;
            for k in 0..self.num_tasks() {
                let episodes = eval_episode_stats(
                    &self.agents[k],
                    &mut self.eval_envs[k],
                    self.config.eval_episodes,
                    EVAL_MAX_STEPS,
                )?;
                let mean = episodes.iter().map(|e| e.ret).sum::<f64>() / episodes.len() as f64;
                self.last_eval[k] = Some(mean);
                self.log_row(k, "charts/eval_return", mean);
                for (key, v) in eval_jump_rows(&episodes) {
                    self.log_row(k, key, v);
                }
                let check = q_check(
                    &mut self.agents[k],
                    self.eval_envs[k][0].as_mut(),
                    EVAL_SEED_BASE,
                    &self.config,
                )?;
                if let Some(c) = check {
                    self.log_row(k, "losses/q_minus_mc", c.q_minus_mc);
                    self.log_row(k, "losses/q_mean", c.q_mean);
                    self.log_row(k, "losses/mc_return", c.mc_mean);
                }
            }
        }
        Ok(())
    }

    /// Evaluate every task's agent now (deterministic, `episodes` episodes each).
    pub fn evaluate_now(&mut self, episodes: u64) -> Result<Vec<TaskEval>, RlError> {
        let mut out = Vec::new();
        for k in 0..self.num_tasks() {
            let returns = eval_episodes(
                &self.agents[k],
                &mut self.eval_envs[k],
                episodes,
                EVAL_MAX_STEPS,
            )?;
            let mean_return = returns.iter().sum::<f64>() / returns.len().max(1) as f64;
            out.push(TaskEval {
                task: k,
                name: self.eval_envs[k][0].name().to_string(),
                returns,
                mean_return,
            });
        }
        Ok(out)
    }
}

//! Training configuration (TOML), with the paper's defaults and `validate()`.
//!
//! ```toml
//! task = "pendulum"      # task set, read by the caller (CLI: pendulum, plane, platform, both)
//! algo = "v1"            # "v1" (paper: V + target V, Q0, Q1, fixed α) or "v2" (twin target Q, auto α)
//! seed = 0
//! total_steps = 20000
//! learning_starts = 1000
//! actor_starts = 0       # the actor's first gradient step (critics only before: warm-up)
//! actor_every = 1        # then one actor step per this many critic steps (policy delay)
//! updates_per_step = 1
//! batch_size = 256
//! buffer_size = 1000000  # per buffer (the paper's shared buffer is 1.5e6)
//! gamma = 0.99
//! tau = 0.005
//! lr = 3e-4
//! hidden = [256, 256]
//! alpha = 0.005          # v1's fixed temperature; v2's too when autotune_alpha = false
//! alpha_init = 1.0       # v2's starting temperature when autotuned
//! autotune_alpha = true  # v2 only
//! # target_entropy = -12 # v2; default −|A|
//! log_std_min = -20.0
//! log_std_max = 2.0
//! reward_scale = 1.0
//! action_penalty = 0.0   # learning reward r − this · mean(a²), a in the actor's [−1, 1] units
//! critic_init_return = false  # critics start at the warm-up data's mean discounted return
//! warmup_action_scale = 1.0  # uniform warm-up actions in [−s, s]; 0 = zero actions
//! actor_output_scale = 1.0   # actor output layer init ×this
//! # actor_init_log_std = -2.0 # initial log σ bias (default: PyTorch init)
//! eval_every = 5000      # env steps; 0 = never during training
//! eval_episodes = 10
//! log_every = 1000
//! checkpoint_every = 10000   # 0 = only at the end
//! # init_from = "runs/a"     # PPO: start the learner from that run's checkpoint.bin
//! keep_best = false          # policy_best.safetensors: the best evaluation's policy
//! # snapshot_every = 250000  # PPO: policies/policy-<step>.safetensors every this many steps
//! keep_best_per_task = false # with keep_best: each task's best evaluation, not the mean's
//!
//! [multitask]
//! switch_every_episodes = 1  # R of Algorithm 2
//! shared_buffer = true       # false: one buffer per task (ablation)
//!
//! [env]                      # jump tasks only: lunar_env::JumpSettings, merged onto the defaults
//! action_bound = 0.1
//! [env.reset]
//! joint_noise = 0.02
//! ```

use crate::error::RlError;
use serde::{Deserialize, Serialize};

/// Which learner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algo {
    /// SAC, Haarnoja et al. 2018a, as the paper's eqs. 1–7: V, target V, Q0, Q1, fixed α.
    V1,
    /// SAC, Haarnoja et al. 2018b: twin Q with target Qs, automatic α.
    V2,
    /// PPO (Schulman et al. 2017) on `num_envs` batched environments ([`PpoConfig`]).
    Ppo,
}

impl Algo {
    /// A SAC version (v1, v2), not PPO.
    pub fn is_sac(self) -> bool {
        matches!(self, Algo::V1 | Algo::V2)
    }
}

/// PPO's settings (TOML table `[ppo]`; `gamma`, `lr` (the initial rate), `hidden`, `seed`,
/// `reward_scale`, `action_penalty` and the evaluation keys are the top-level ones). The
/// defaults are rsl_rl's for legged robots.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PpoConfig {
    /// Steps per environment in one rollout (T; a rollout is T × num_envs transitions).
    pub rollout_steps: usize,
    /// Passes over each rollout.
    pub epochs: usize,
    /// Minibatches per pass (the rollout is split into this many).
    pub minibatches: usize,
    /// Clip range ε of the probability ratio (and of the value change when `clip_value`).
    pub clip: f64,
    /// GAE's λ.
    pub gae_lambda: f64,
    /// Weight of the value loss.
    pub value_coef: f64,
    /// Clip the value loss around the rollout's values (PPO2 / rsl_rl).
    pub clip_value: bool,
    /// Weight of the entropy bonus.
    pub entropy_coef: f64,
    /// Normalise the advantages of each minibatch to zero mean and unit variance.
    pub normalize_advantages: bool,
    /// Global gradient-norm clip of actor and critic together (0: none).
    pub max_grad_norm: f64,
    /// Adaptive learning rate: ÷1.5 when the minibatch's KL exceeds 2 × this, ×1.5 when it is
    /// below half of it, within [`PpoConfig::lr_min`, `PpoConfig::lr_max`]. None: fixed `lr`.
    pub desired_kl: Option<f64>,
    /// Lower bound of the adaptive rate.
    pub lr_min: f64,
    /// Upper bound of the adaptive rate.
    pub lr_max: f64,
    /// Initial log σ of the state-independent Gaussian (in action units, [−1, 1]).
    pub init_log_std: f64,
    /// Running observation normalisation (mean / variance over every rollout so far; stored
    /// with the policy).
    pub normalize_obs: bool,
    /// Normalised observations are clipped to ±this.
    pub obs_clip: f64,
    /// Multitask: one critic shared by every task's actor (its input gets the task's one-hot)
    /// and trained on every task's rollouts: PPO's experience sharing. False: a critic per
    /// task (the ablation).
    pub shared_critic: bool,
}

impl Default for PpoConfig {
    fn default() -> Self {
        Self {
            rollout_steps: 24,
            epochs: 5,
            minibatches: 4,
            clip: 0.2,
            gae_lambda: 0.95,
            value_coef: 1.0,
            clip_value: true,
            entropy_coef: 0.01,
            normalize_advantages: true,
            max_grad_norm: 1.0,
            desired_kl: Some(0.01),
            lr_min: 1e-5,
            lr_max: 1e-2,
            init_log_std: 0.0,
            normalize_obs: true,
            obs_clip: 5.0,
            shared_critic: true,
        }
    }
}

impl PpoConfig {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// Check every value; the error names the field (`ppo.<key>`).
    pub fn validate(&self) -> Result<(), RlError> {
        let f = |k: &str| format!("ppo.{k}");
        if self.rollout_steps == 0 {
            return Err(RlError::config(f("rollout_steps"), "must be > 0"));
        }
        if self.epochs == 0 {
            return Err(RlError::config(f("epochs"), "must be > 0"));
        }
        if self.minibatches == 0 {
            return Err(RlError::config(f("minibatches"), "must be > 0"));
        }
        positive(&f("clip"), self.clip)?;
        if !(self.gae_lambda.is_finite() && (0.0..=1.0).contains(&self.gae_lambda)) {
            return Err(RlError::config(
                f("gae_lambda"),
                format!("must be in [0, 1], got {}", self.gae_lambda),
            ));
        }
        positive(&f("value_coef"), self.value_coef)?;
        for (k, x) in [
            ("entropy_coef", self.entropy_coef),
            ("max_grad_norm", self.max_grad_norm),
        ] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(RlError::config(
                    f(k),
                    format!("must be finite and ≥ 0, got {x}"),
                ));
            }
        }
        if let Some(kl) = self.desired_kl {
            positive(&f("desired_kl"), kl)?;
        }
        positive(&f("lr_min"), self.lr_min)?;
        positive(&f("lr_max"), self.lr_max)?;
        if self.lr_min > self.lr_max {
            return Err(RlError::config(f("lr_min"), "must be ≤ lr_max"));
        }
        if !(self.init_log_std.is_finite() && self.init_log_std.abs() <= 10.0) {
            return Err(RlError::config(
                f("init_log_std"),
                format!("must be finite, |x| ≤ 10, got {}", self.init_log_std),
            ));
        }
        positive(&f("obs_clip"), self.obs_clip)?;
        Ok(())
    }
}

/// Multitask experience sharing (the paper's Algorithm 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MultitaskConfig {
    /// Switch to the next task every R episodes.
    pub switch_every_episodes: u64,
    /// One buffer shared by all tasks (true) or one per task (ablation).
    pub shared_buffer: bool,
}

impl Default for MultitaskConfig {
    fn default() -> Self {
        Self {
            switch_every_episodes: 1,
            shared_buffer: true,
        }
    }
}

/// Everything a training run needs besides the environments.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainConfig {
    /// Name of the task set. The learner does not interpret it; the caller (the CLI) maps it
    /// to environments (`pendulum`, `plane`, `platform`, `both`), and resuming checks it.
    pub task: String,
    /// MPTG main-points file (TOML, the format of `assets/mptg/`) for the jump tasks; none: the
    /// default points. Like `task`, read by the caller (the CLI), and kept in the run's config
    /// so that evaluation and resume rebuild the same environments.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub main_points: Option<String>,
    /// MPTG main-points file for the platform task alone, taking precedence over
    /// `main_points` there: Algorithm 2 (`task = "both"`) then runs each task on its own prior
    /// (e.g. the splayed plane and platform priors). None: the platform takes `main_points`
    /// if that is set, else its own default points (`MainPoints::platform_a1`). A plane-only
    /// run leaves it unread (one recipe serves both tasks trained together and each alone).
    /// Read by the caller, kept in the run's config like `main_points`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub platform_main_points: Option<String>,
    /// PPO: start the learner (actor, critic, observation statistics, optimiser moments and
    /// adaptive rate) from the `checkpoint.bin` in this run directory, a curriculum step (e.g.
    /// a stronger prior after a weaker one). The step count, the environments and the random
    /// streams start fresh. The saved run must be PPO with the same `hidden`, task count and
    /// observation and action sizes. Read once when the run starts, not on `--resume`. None:
    /// a fresh learner.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub init_from: Option<String>,
    /// The jump tasks' settings (TOML table `[env]`, the format of `lunar_env::JumpSettings`:
    /// action bound, reset noise, time limit, reward weights, PD, contact, …), merged key by
    /// key onto the task's defaults by the caller. Kept in the run's `config.toml`, so `eval`
    /// and `--resume` rebuild the same task. None: the defaults.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub env: Option<toml::Table>,
    /// SAC version.
    pub algo: Algo,
    /// Master seed (networks, exploration, replay sampling, episode seeds).
    pub seed: u64,
    /// Environment steps of the run (all tasks together).
    pub total_steps: u64,
    /// Uniform random actions and no updates before this many steps.
    pub learning_starts: u64,
    /// The actor (and v2's α) takes no gradient step before this environment step; the
    /// critics learn from `learning_starts` on. A critic warmed up on the initial policy's
    /// rollouts (for a residual: the prior with small exploration) before the actor moves.
    /// 0 (default): the actor learns with the critics, as the paper.
    pub actor_starts: u64,
    /// From `actor_starts` on, the actor (and v2's α) takes a gradient step on one update in
    /// `actor_every` (the critics on every one): a delayed policy update (TD3's "policy
    /// delay"), so the actor follows a critic that has caught up with the last policy change.
    /// 1 (default): every update, as the paper.
    pub actor_every: u64,
    /// Gradient steps per environment step once learning started (with `num_envs` > 1: per
    /// round of `num_envs` steps).
    pub updates_per_step: u32,
    /// Minibatch size.
    pub batch_size: usize,
    /// Capacity of each replay buffer.
    pub buffer_size: usize,
    /// Discount γ.
    pub gamma: f64,
    /// Soft target update rate τ.
    pub tau: f64,
    /// Adam learning rate (all networks and α).
    pub lr: f64,
    /// Hidden layer widths (ReLU).
    pub hidden: Vec<usize>,
    /// Fixed temperature (v1; v2 with autotune off).
    pub alpha: f64,
    /// Initial temperature of v2's automatic tuning.
    pub alpha_init: f64,
    /// v2: learn α towards the target entropy.
    pub autotune_alpha: bool,
    /// v2: target entropy; default −|A|.
    pub target_entropy: Option<f64>,
    /// Lower clamp of the policy's log σ.
    pub log_std_min: f64,
    /// Upper clamp of the policy's log σ.
    pub log_std_max: f64,
    /// Rewards are multiplied by this in the updates (logged returns are unscaled).
    pub reward_scale: f64,
    /// The reward the learner sees (stored in the buffer) is r − this · mean_j(a_j²), with a
    /// the action in the actor's [−1, 1] units: a penalty on the residual's size. Logged
    /// returns stay the environment's. 0 (default): none.
    pub action_penalty: f64,
    /// At the first gradient step, add reward_scale · r̄ / (1 − γ) to the output bias of every
    /// critic (v1: Q0, Q1, V and target V; v2: Q0, Q1 and their targets), with r̄ the mean
    /// learning reward of the agent's task in its buffer: the critics start at the warm-up
    /// data's average discounted return instead of near 0 (logged as `losses/critic_init`).
    /// Default false: PyTorch's init. Why: on the jump tasks a zero-started critic still
    /// underestimated the prior's returns by 64–115 at 40k steps (γ 0.99).
    pub critic_init_return: bool,
    /// Before `learning_starts`, actions are uniform in [−s, s] with s = this (1: the whole
    /// action box; 0: zero actions, i.e. the MPTG prior alone on the jump tasks).
    pub warmup_action_scale: f64,
    /// The actor's output layer is initialised ×this (1: PyTorch's init; small: the residual
    /// starts near zero).
    pub actor_output_scale: f64,
    /// Initial bias of the actor's log σ outputs (None: PyTorch's init, log σ ≈ 0).
    pub actor_init_log_std: Option<f64>,
    /// Deterministic evaluation every this many env steps (0: never during training).
    pub eval_every: u64,
    /// Episodes per evaluation.
    pub eval_episodes: u64,
    /// Time limit (s) of training's evaluation episodes on the jump tasks, instead of the
    /// task's `time_limit` (which the training episodes keep): what `keep_best` selects on can
    /// be as long as the final evaluation's episodes (20 jumps of a 2.9 s cycle take ≈ 92 s;
    /// the jump tasks' default is 20 s). Read by the caller (the CLI), which builds the
    /// evaluation environments. None (default): the task's own.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eval_time_limit: Option<f64>,
    /// Loss averages are logged every this many env steps.
    pub log_every: u64,
    /// Checkpoint every this many env steps (0: only at the end).
    pub checkpoint_every: u64,
    /// Keep the policy of the best evaluation so far (mean eval return over the tasks, on
    /// training's evaluation seeds) in `policy_best.safetensors`: model selection on seeds
    /// that final evaluations (`eval --seed S`) need not share. Default false.
    pub keep_best: bool,
    /// With `keep_best`: keep each task's actor from that task's own best evaluation, rather
    /// than every actor from the evaluation of the best mean over the tasks. Algorithm 2's
    /// policies act alone, one per task, so selecting them on their mean couples two
    /// independent choices. The file then records each actor's step (`task_steps`).
    /// Default false.
    #[serde(skip_serializing_if = "is_false")]
    pub keep_best_per_task: bool,
    /// PPO: write the policy every this many env steps to
    /// `policies/policy-<step>.safetensors` in the run directory (the step zero-padded to 10
    /// digits), so that a selection rule can be applied afterwards on validation seeds (PPO
    /// has no `keep_best`). It changes nothing in the training. Default 0: no snapshots.
    #[serde(skip_serializing_if = "is_zero_u64")]
    pub snapshot_every: u64,
    /// Algorithm 2 settings.
    pub multitask: MultitaskConfig,
    /// Environments stepped together per task (a [`lunar_env::VecEnv`]): PPO's batch width;
    /// for SAC, each round steps the current task's `num_envs` environments (one batched
    /// action), stores their transitions and takes `updates_per_step` gradient steps, so the
    /// update-to-data ratio is `updates_per_step / num_envs`. 1 (default): one environment,
    /// one step at a time, as the paper's SAC.
    #[serde(skip_serializing_if = "is_one")]
    pub num_envs: usize,
    /// PPO's settings (`algo = "ppo"`).
    #[serde(skip_serializing_if = "PpoConfig::is_default")]
    pub ppo: PpoConfig,
}

fn is_one(n: &usize) -> bool {
    *n == 1
}

/// Largest accepted `num_envs`.
pub const MAX_ENVS: usize = 4096;

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            task: "pendulum".into(),
            main_points: None,
            platform_main_points: None,
            init_from: None,
            env: None,
            algo: Algo::V1,
            seed: 0,
            total_steps: 20_000,
            learning_starts: 1000,
            actor_starts: 0,
            actor_every: 1,
            updates_per_step: 1,
            batch_size: 256,
            buffer_size: 1_000_000,
            gamma: 0.99,
            tau: 0.005,
            lr: 3e-4,
            hidden: vec![256, 256],
            alpha: 0.005,
            alpha_init: 1.0,
            autotune_alpha: true,
            target_entropy: None,
            log_std_min: -20.0,
            log_std_max: 2.0,
            reward_scale: 1.0,
            action_penalty: 0.0,
            critic_init_return: false,
            warmup_action_scale: 1.0,
            actor_output_scale: 1.0,
            actor_init_log_std: None,
            eval_every: 5000,
            eval_episodes: 10,
            eval_time_limit: None,
            log_every: 1000,
            checkpoint_every: 10_000,
            keep_best: false,
            keep_best_per_task: false,
            snapshot_every: 0,
            multitask: MultitaskConfig::default(),
            num_envs: 1,
            ppo: PpoConfig::default(),
        }
    }
}

fn is_false(b: &bool) -> bool {
    !*b
}

fn is_zero_u64(x: &u64) -> bool {
    *x == 0
}

/// Largest accepted `buffer_size` (1e8 transitions; 4 GB at Pendulum's sizes, 50 GB at the
/// jump task's): a guard against a typo that would make the allocation abort.
pub const MAX_BUFFER: usize = 100_000_000;
/// Largest accepted `batch_size`.
pub const MAX_BATCH: usize = 65_536;
/// Largest accepted hidden width.
pub const MAX_WIDTH: usize = 65_536;

fn positive(field: &str, x: f64) -> Result<(), RlError> {
    if !(x.is_finite() && x > 0.0) {
        return Err(RlError::config(
            field,
            format!("must be finite and > 0, got {x}"),
        ));
    }
    Ok(())
}

impl TrainConfig {
    /// Parse TOML (unknown keys are errors) and validate.
    pub fn from_toml_str(s: &str) -> Result<Self, RlError> {
        let c: TrainConfig = toml::from_str(s).map_err(|e| RlError::ConfigParse(e.to_string()))?;
        c.validate()?;
        Ok(c)
    }

    /// Read, parse and validate a TOML file.
    pub fn load(path: &std::path::Path) -> Result<Self, RlError> {
        let s = std::fs::read_to_string(path).map_err(|e| RlError::io(path, e))?;
        Self::from_toml_str(&s)
    }

    /// The configuration as TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("config serialises")
    }

    /// Check every value; the error names the offending field.
    pub fn validate(&self) -> Result<(), RlError> {
        if self.task.trim().is_empty() {
            return Err(RlError::config("task", "must name a task"));
        }
        if self.total_steps == 0 {
            return Err(RlError::config("total_steps", "must be > 0"));
        }
        if self.actor_every == 0 {
            return Err(RlError::config("actor_every", "must be >= 1"));
        }
        if self.updates_per_step == 0 {
            return Err(RlError::config("updates_per_step", "must be > 0"));
        }
        if self.batch_size == 0 {
            return Err(RlError::config("batch_size", "must be > 0"));
        }
        if self.batch_size > MAX_BATCH {
            return Err(RlError::config(
                "batch_size",
                format!("must be ≤ {MAX_BATCH}, got {}", self.batch_size),
            ));
        }
        if self.buffer_size > MAX_BUFFER {
            return Err(RlError::config(
                "buffer_size",
                format!("must be ≤ {MAX_BUFFER}, got {}", self.buffer_size),
            ));
        }
        if self.buffer_size < self.batch_size {
            return Err(RlError::config(
                "buffer_size",
                format!(
                    "must be ≥ batch_size ({}), got {}",
                    self.batch_size, self.buffer_size
                ),
            ));
        }
        if !(self.gamma.is_finite() && (0.0..1.0).contains(&self.gamma)) {
            return Err(RlError::config(
                "gamma",
                format!("must be in [0, 1), got {}", self.gamma),
            ));
        }
        if !(self.tau.is_finite() && self.tau > 0.0 && self.tau <= 1.0) {
            return Err(RlError::config(
                "tau",
                format!("must be in (0, 1], got {}", self.tau),
            ));
        }
        positive("lr", self.lr)?;
        if self.keep_best_per_task && !self.keep_best {
            return Err(RlError::config(
                "keep_best_per_task",
                "selects what keep_best keeps: set keep_best = true too",
            ));
        }
        if self.keep_best && self.eval_every == 0 {
            return Err(RlError::config(
                "keep_best",
                "needs evaluations to select on: eval_every must be > 0",
            ));
        }
        if let Some(t) = self.eval_time_limit {
            positive("eval_time_limit", t)?;
        }
        if self.hidden.is_empty() || self.hidden.iter().any(|&h| h == 0 || h > MAX_WIDTH) {
            return Err(RlError::config(
                "hidden",
                format!("needs at least one layer, every width in 1..={MAX_WIDTH}"),
            ));
        }
        if !(self.alpha.is_finite() && self.alpha >= 0.0) {
            return Err(RlError::config(
                "alpha",
                format!("must be finite and ≥ 0, got {}", self.alpha),
            ));
        }
        positive("alpha_init", self.alpha_init)?;
        if let Some(h) = self.target_entropy
            && !h.is_finite()
        {
            return Err(RlError::config("target_entropy", "must be finite"));
        }
        if !(self.log_std_min.is_finite()
            && self.log_std_max.is_finite()
            && self.log_std_min < self.log_std_max)
        {
            return Err(RlError::config(
                "log_std_min",
                format!(
                    "must be finite and < log_std_max ({} vs {})",
                    self.log_std_min, self.log_std_max
                ),
            ));
        }
        positive("reward_scale", self.reward_scale)?;
        if !(self.action_penalty.is_finite() && self.action_penalty >= 0.0) {
            return Err(RlError::config(
                "action_penalty",
                format!("must be finite and ≥ 0, got {}", self.action_penalty),
            ));
        }
        if !(self.warmup_action_scale.is_finite()
            && (0.0..=1.0).contains(&self.warmup_action_scale))
        {
            return Err(RlError::config(
                "warmup_action_scale",
                format!("must be in [0, 1], got {}", self.warmup_action_scale),
            ));
        }
        positive("actor_output_scale", self.actor_output_scale)?;
        if let Some(l) = self.actor_init_log_std
            && !(l.is_finite() && l >= self.log_std_min && l <= self.log_std_max)
        {
            return Err(RlError::config(
                "actor_init_log_std",
                format!(
                    "must lie in [log_std_min, log_std_max] = [{}, {}], got {l}",
                    self.log_std_min, self.log_std_max
                ),
            ));
        }
        if self.eval_every > 0 && self.eval_episodes == 0 {
            return Err(RlError::config(
                "eval_episodes",
                "must be > 0 when eval_every > 0",
            ));
        }
        if self.log_every == 0 {
            return Err(RlError::config("log_every", "must be > 0"));
        }
        if self.num_envs == 0 || self.num_envs > MAX_ENVS {
            return Err(RlError::config(
                "num_envs",
                format!("must be in 1..={MAX_ENVS}, got {}", self.num_envs),
            ));
        }
        if let Some(dir) = &self.init_from {
            if self.algo != Algo::Ppo {
                return Err(RlError::config(
                    "init_from",
                    "is PPO's (the checkpoint of a PPO run); SAC runs start fresh",
                ));
            }
            if dir.trim().is_empty() {
                return Err(RlError::config("init_from", "must name a run directory"));
            }
        }
        if self.algo == Algo::Ppo {
            self.ppo.validate()?;
            let batch = self.num_envs * self.ppo.rollout_steps;
            if batch < self.ppo.minibatches {
                return Err(RlError::config(
                    "ppo.minibatches",
                    format!(
                        "must be ≤ num_envs × rollout_steps = {batch}, got {}",
                        self.ppo.minibatches
                    ),
                ));
            }
            if self.keep_best {
                return Err(RlError::config(
                    "keep_best",
                    "is SAC's (policy_best.safetensors); PPO reports its last policy",
                ));
            }
        } else if self.snapshot_every > 0 {
            return Err(RlError::config(
                "snapshot_every",
                "is PPO's (SAC keeps its best policy with keep_best)",
            ));
        }
        if self.multitask.switch_every_episodes == 0 {
            return Err(RlError::config(
                "multitask.switch_every_episodes",
                "must be > 0",
            ));
        }
        Ok(())
    }
}

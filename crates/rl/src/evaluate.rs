//! Evaluation: one deterministic episode loop ([`run_episode`]) for training's periodic
//! evaluations and for `lunar-leap eval`, the trained [`Policy`] loaded from a run directory,
//! and [`evaluate`] over every task of a run.

use crate::agent::Agent;
use crate::checkpoint::{self, Reader};
use crate::config::TrainConfig;
use crate::env_factory::EnvFactory;
use crate::error::RlError;
use crate::rng::Rng;
use crate::train::CHECKPOINT_FILE;
use crate::trainer::penalized_reward;
use crate::trainer_checkpoint::{read_config, read_dims};
use lunar_env::{Env, EpisodeStats, Transition};
use serde::Serialize;
use std::path::Path;

/// Seed of evaluation episode `i` is `EVAL_SEED_BASE + i` (the same episodes at every
/// evaluation, disjoint from training's derived seeds in practice).
pub const EVAL_SEED_BASE: u64 = 1 << 40;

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

/// What an episode's observer sees after each step.
#[derive(Debug, Clone, Copy)]
pub struct StepView<'a> {
    /// Observation the action was chosen from (obs_dim).
    pub obs: &'a [f32],
    /// Action taken (act_dim, in [−1, 1]).
    pub action: &'a [f32],
    /// What the step returned.
    pub transition: Transition,
}

/// How an episode ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpisodeEnd {
    /// Sum of the environment's rewards.
    pub ret: f64,
    /// Steps taken.
    pub steps: u64,
    /// Ended by the task's own rule (a fall), not by a time limit, a cap or the observer.
    pub terminated: bool,
}

/// The one episode loop of training's evaluations and of `lunar-leap eval`: reset with
/// `seed`, then `act(obs, action)` and step until the task terminates or truncates, after
/// `max_steps`, or when `observe` returns true. `observe` sees the environment right after
/// the reset (`None`) and after every step (`Some`).
pub fn run_episode<E: Env + ?Sized>(
    env: &mut E,
    seed: u64,
    max_steps: u64,
    act: &mut dyn FnMut(&[f32], &mut [f32]),
    observe: &mut dyn FnMut(&E, Option<&StepView>) -> bool,
) -> Result<EpisodeEnd, RlError> {
    let mut obs = vec![0.0f32; env.obs_dim()];
    let mut next = vec![0.0f32; env.obs_dim()];
    let mut action = vec![0.0f32; env.act_dim()];
    env.reset(seed, &mut obs)?;
    let mut end = EpisodeEnd {
        ret: 0.0,
        steps: 0,
        terminated: false,
    };
    if observe(env, None) {
        return Ok(end);
    }
    while end.steps < max_steps {
        act(&obs, &mut action);
        let transition = env.step(&action, &mut next)?;
        end.ret += transition.reward;
        end.steps += 1;
        end.terminated = transition.terminated;
        let view = StepView {
            obs: &obs,
            action: &action,
            transition,
        };
        let stop = observe(env, Some(&view));
        std::mem::swap(&mut obs, &mut next);
        if transition.terminated || transition.truncated || stop {
            break;
        }
    }
    Ok(end)
}

/// An acting closure: `(obs, action)` writes the action.
pub type ActFn<'a> = Box<dyn FnMut(&[f32], &mut [f32]) + 'a>;

/// A deterministic policy that several threads act with at once, each through its own
/// acting closure (with its own buffers).
pub trait Actor: Sync {
    /// A fresh acting closure: `(obs, action)` writes the deterministic action.
    fn acting(&self) -> ActFn<'_>;
}

impl Actor for Agent {
    fn acting(&self) -> ActFn<'_> {
        let actor = self.actor();
        let mut acting = crate::common::Acting::new(actor, self.act_dim(), -20.0, 2.0);
        let mut dummy = Rng::new(0); // not drawn from by deterministic acting
        Box::new(move |o, a| acting.act(actor, o, &mut dummy, true, a))
    }
}

impl Actor for crate::ppo::PpoPolicy {
    fn acting(&self) -> ActFn<'_> {
        let mut scratch = self.scratch(1);
        Box::new(move |o, a| self.act_mean(&mut scratch, o, a))
    }
}

/// One deterministic evaluation episode: its return and, on jump tasks, its jumps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvalEpisode {
    /// Sum of the environment's rewards.
    pub ret: f64,
    /// The episode's jumps ([`Env::episode_stats`]); `None` for tasks without jumps.
    pub stats: Option<EpisodeStats>,
}

/// Deterministic (mean-action) evaluation of `actor`: episodes with seeds
/// `EVAL_SEED_BASE + i`, run in parallel on `envs` (rayon; episode i on environment
/// i mod `envs.len()`). Each episode depends on its seed alone, so the returns are the same
/// for any number of environments and threads (a test). Returns each episode's return.
pub fn eval_episodes(
    actor: &dyn Actor,
    envs: &mut [Box<dyn Env>],
    episodes: u64,
    max_steps: u64,
) -> Result<Vec<f64>, RlError> {
    Ok(eval_episode_stats(actor, envs, episodes, max_steps)?
        .into_iter()
        .map(|e| e.ret)
        .collect())
}

/// [`eval_episodes`] with each episode's jumps as well.
pub fn eval_episode_stats(
    actor: &dyn Actor,
    envs: &mut [Box<dyn Env>],
    episodes: u64,
    max_steps: u64,
) -> Result<Vec<EvalEpisode>, RlError> {
    use rayon::prelude::*;
    if envs.is_empty() {
        return Err(RlError::config(
            "eval_episodes",
            "no evaluation environment",
        ));
    }
    let e = envs.len();
    let per_env: Vec<Result<Vec<(u64, EvalEpisode)>, RlError>> = envs
        .par_iter_mut()
        .enumerate()
        .map(|(k, env)| {
            let mut act = actor.acting();
            (k as u64..episodes)
                .step_by(e)
                .map(|i| {
                    let end = run_episode(
                        env.as_mut(),
                        EVAL_SEED_BASE + i,
                        max_steps,
                        &mut *act,
                        &mut |_, _| false,
                    )?;
                    let stats = env.episode_stats();
                    Ok((
                        i,
                        EvalEpisode {
                            ret: end.ret,
                            stats,
                        },
                    ))
                })
                .collect()
        })
        .collect();
    let mut all = Vec::with_capacity(episodes as usize);
    for r in per_env {
        all.extend(r?);
    }
    all.sort_by_key(|&(i, _)| i);
    Ok(all.into_iter().map(|(_, r)| r).collect())
}

/// The jump rows an evaluation adds to the training log (jump tasks only):
/// `charts/eval_jumps` (mean jumps per episode), `charts/eval_fell` (fraction of episodes
/// that fell), `charts/eval_apex` and `charts/eval_distance` (means over the episodes' jumps,
/// left out when no episode jumped).
pub fn eval_jump_rows(episodes: &[EvalEpisode]) -> Vec<(&'static str, f64)> {
    let stats: Vec<EpisodeStats> = episodes.iter().filter_map(|e| e.stats).collect();
    if stats.is_empty() {
        return Vec::new();
    }
    let n = stats.len() as f64;
    let jumps: usize = stats.iter().map(|s| s.jumps).sum();
    let mut rows = vec![
        ("charts/eval_jumps", jumps as f64 / n),
        (
            "charts/eval_fell",
            stats.iter().filter(|s| s.fell).count() as f64 / n,
        ),
    ];
    if jumps > 0 {
        let weighted = |f: fn(&EpisodeStats) -> f64| {
            stats
                .iter()
                .filter(|s| s.jumps > 0)
                .map(|s| f(s) * s.jumps as f64)
                .sum::<f64>()
                / jumps as f64
        };
        rows.push(("charts/eval_apex", weighted(|s| s.mean_apex)));
        rows.push(("charts/eval_distance", weighted(|s| s.mean_distance)));
    }
    rows
}

/// The critic against the truth on one deterministic episode: min_k Q_θk(s_t, a_t) next to
/// the Monte Carlo return G_t = Σ_k γ^k r'_{t+k} of the same states, r' the learning reward
/// (action penalty, reward scale). States whose discounted tail is cut by a time limit
/// (fewer than `ln 0.01 / ln γ` steps before a truncation) are left out; after a fall every
/// state counts. G_t leaves out SAC's entropy bonus (α log π per step; with α = 0.005 it is
/// ≈ 0.1 per step for a narrow policy).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct QCheck {
    /// Mean min-Q over the states used.
    pub q_mean: f64,
    /// Mean Monte Carlo return over them.
    pub mc_mean: f64,
    /// Mean of Q − G (`losses/q_minus_mc`): > 0 overestimates.
    pub q_minus_mc: f64,
    /// States used.
    pub states: usize,
}

/// Runs one deterministic episode of `agent` from `seed` and compares its critic with the
/// Monte Carlo returns (see [`QCheck`]); None when no state has a full discounted tail.
pub fn q_check(
    agent: &mut Agent,
    env: &mut dyn Env,
    seed: u64,
    config: &TrainConfig,
) -> Result<Option<QCheck>, RlError> {
    let (mut obs, mut act, mut rew) = (Vec::new(), Vec::new(), Vec::new());
    let mut dummy = Rng::new(0);
    let scale = config.reward_scale;
    let mut acting = agent.clone();
    let end = run_episode(
        env,
        seed,
        EVAL_MAX_STEPS,
        &mut |o, a| acting.act(o, &mut dummy, true, a),
        &mut |_, view| {
            if let Some(v) = view {
                obs.extend_from_slice(v.obs);
                act.extend_from_slice(v.action);
                rew.push(scale * penalized_reward(config, v.transition.reward, v.action));
            }
            false
        },
    )?;
    let n = rew.len();
    let gamma = config.gamma;
    let tail = ((0.01f64).ln() / gamma.ln()).ceil() as usize;
    let usable = if end.terminated {
        n
    } else {
        n.saturating_sub(tail)
    };
    if usable == 0 {
        return Ok(None);
    }
    let mut g = vec![0.0f64; n];
    let mut acc = 0.0;
    for t in (0..n).rev() {
        acc = rew[t] + gamma * acc;
        g[t] = acc;
    }
    let q = agent.q_min(
        &obs[..usable * agent.obs_dim()],
        &act[..usable * agent.act_dim()],
        usable,
    );
    let q_mean = q.iter().map(|&x| x as f64).sum::<f64>() / usable as f64;
    let mc_mean = g[..usable].iter().sum::<f64>() / usable as f64;
    Ok(Some(QCheck {
        q_mean,
        mc_mean,
        q_minus_mc: q_mean - mc_mean,
        states: usable,
    }))
}

/// Longest evaluation episode (a guard for tasks that never end).
pub const EVAL_MAX_STEPS: u64 = 100_000;

/// One task's trained policy: a SAC agent's actor or a PPO policy.
#[derive(Debug, Clone)]
pub enum TaskPolicy {
    /// SAC (v1, v2): tanh(μ).
    Sac(Agent),
    /// PPO: clip(μ(ŝ), −1, 1) on normalised observations.
    Ppo(crate::ppo::PpoPolicy),
}

impl TaskPolicy {
    /// Observation size.
    pub fn obs_dim(&self) -> usize {
        match self {
            TaskPolicy::Sac(a) => a.obs_dim(),
            TaskPolicy::Ppo(p) => p.obs_dim(),
        }
    }
    /// Action size.
    pub fn act_dim(&self) -> usize {
        match self {
            TaskPolicy::Sac(a) => a.act_dim(),
            TaskPolicy::Ppo(p) => p.act_dim(),
        }
    }
}

impl Actor for TaskPolicy {
    fn acting(&self) -> ActFn<'_> {
        match self {
            TaskPolicy::Sac(a) => a.acting(),
            TaskPolicy::Ppo(p) => p.acting(),
        }
    }
}

/// A trained policy loaded from a run directory (deterministic mean actions).
#[derive(Debug, Clone)]
pub struct Policy {
    /// The run's configuration.
    pub config: TrainConfig,
    /// One policy per task.
    pub actors: Vec<TaskPolicy>,
    /// Environment steps trained.
    pub trained_steps: u64,
    /// The step each task's policy is from (`trained_steps` unless a per-task `keep_best`
    /// file kept them from different evaluations).
    pub task_steps: Vec<u64>,
    rng: Rng,
    scratch: Vec<Option<crate::ppo::PolicyScratch>>,
}

impl Policy {
    fn new(
        config: TrainConfig,
        actors: Vec<TaskPolicy>,
        trained_steps: u64,
        task_steps: Vec<u64>,
    ) -> Self {
        let scratch = actors
            .iter()
            .map(|a| match a {
                TaskPolicy::Sac(_) => None,
                TaskPolicy::Ppo(p) => Some(p.scratch(1)),
            })
            .collect();
        Self {
            config,
            actors,
            trained_steps,
            task_steps,
            rng: Rng::new(0),
            scratch,
        }
    }
    /// Number of tasks.
    pub fn num_tasks(&self) -> usize {
        self.actors.len()
    }
    /// Observation size.
    pub fn obs_dim(&self) -> usize {
        self.actors[0].obs_dim()
    }
    /// Action size.
    pub fn act_dim(&self) -> usize {
        self.actors[0].act_dim()
    }
    /// The deterministic action of task `task`'s policy.
    pub fn act(&mut self, task: usize, obs: &[f32], action: &mut [f32]) {
        match (&mut self.actors[task], &mut self.scratch[task]) {
            (TaskPolicy::Sac(a), _) => a.act(obs, &mut self.rng, true, action),
            (TaskPolicy::Ppo(p), Some(s)) => p.act_mean(s, obs, action),
            (TaskPolicy::Ppo(p), None) => {
                let mut s = p.scratch(1);
                p.act_mean(&mut s, obs, action)
            }
        }
    }
    /// A sampled action of task `task`'s policy, as its learner samples: SAC's
    /// tanh(μ + σ ε), PPO's clip(μ + σ ε, −1, 1); ε from the policy's generator ([`Self::seed`]).
    pub fn act_sampled(&mut self, task: usize, obs: &[f32], action: &mut [f32]) {
        match &mut self.actors[task] {
            TaskPolicy::Sac(a) => a.act(obs, &mut self.rng, false, action),
            TaskPolicy::Ppo(p) => {
                let mut s = p.scratch(1);
                let mut noise = vec![0.0; action.len()];
                p.act_sampled(&mut s, obs, &mut self.rng, &mut noise, action)
            }
        }
    }
    /// Restart the generator of sampled actions from `seed` (a loaded policy starts at 0).
    pub fn seed(&mut self, seed: u64) {
        self.rng = Rng::new(seed);
    }
}

/// Load the policies of a policy file (`policy.safetensors`, `policy_best.safetensors`).
pub fn load_policy_from(path: &Path) -> Result<Policy, RlError> {
    if path.exists() && crate::ppo_policy_file::is_ppo_policy(path)? {
        let (config, policies, steps) = crate::ppo_policy_file::read_ppo_policy(path)?;
        let n = policies.len();
        let actors = policies.into_iter().map(TaskPolicy::Ppo).collect();
        return Ok(Policy::new(config, actors, steps, vec![steps; n]));
    }
    let file = crate::read_policy(path)?;
    let (config, trained_steps) = (file.config.clone(), file.trained_steps);
    let task_steps = file.task_steps.clone();
    let actors = file
        .into_agents()?
        .into_iter()
        .map(TaskPolicy::Sac)
        .collect();
    Ok(Policy::new(config, actors, trained_steps, task_steps))
}

/// Load the policies of the run in `run_dir`: from `checkpoint.bin`, or, in a committed run
/// without it, from `policy.safetensors` (a PPO run: always from `policy.safetensors`, which
/// every checkpoint rewrites).
pub fn load_policy(run_dir: &Path) -> Result<Policy, RlError> {
    let path = run_dir.join(CHECKPOINT_FILE);
    let file = run_dir.join(crate::POLICY_FILE);
    if file.exists() && (!path.exists() || crate::ppo_policy_file::is_ppo_policy(&file)?) {
        return load_policy_from(&file);
    }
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
        let mut ag = Agent::new(&config, o, a, &mut Rng::new(0))?;
        ag.load(&mut r).map_err(corrupt)?;
        agents.push(ag);
    }
    let actors = agents.into_iter().map(TaskPolicy::Sac).collect();
    Ok(Policy::new(
        config,
        actors,
        trained_steps,
        vec![trained_steps; n],
    ))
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
    let policy = load_policy(run_dir)?;
    if factory.num_tasks() != policy.num_tasks() {
        return Err(RlError::config(
            "tasks",
            format!(
                "the run has {} tasks, the factory gives {}",
                policy.num_tasks(),
                factory.num_tasks()
            ),
        ));
    }
    let mut tasks = Vec::new();
    for (k, agent) in policy.actors.iter().enumerate() {
        let mut envs = crate::trainer::make_eval_envs(factory, k, episodes)?;
        let env = &envs[0];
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
        let name = env.name().to_string();
        let returns = eval_episodes(agent, &mut envs, episodes, EVAL_MAX_STEPS)?;
        let mean_return = returns.iter().sum::<f64>() / returns.len() as f64;
        tasks.push(TaskEval {
            task: k,
            name,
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

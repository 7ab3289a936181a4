//! [`VecEnv`]: N environments of one task stepped in parallel (rayon), with contiguous
//! observation / reward / flag buffers and autoreset.
//!
//! # Layout
//!
//! Every buffer is environment-major: environment `i`'s observation is
//! `obs[i·obs_dim .. (i + 1)·obs_dim]` (one column of the `obs_dim × N` column-major matrix
//! the learner's networks take), its action `actions[i·act_dim ..]`.
//!
//! # Autoreset
//!
//! [`AutoresetMode::SameStep`] (the default): when environment `i` terminates or truncates in
//! [`VecEnv::step`], the observation that ended the episode is kept in [`VecEnv::final_obs`]
//! (the bootstrap state of a truncation), the environment is reset at once and
//! [`VecEnv::obs`] holds the new episode's first observation (Gymnasium's SAME_STEP, with
//! `final_obs` in place of `info["final_obs"]`).
//!
//! [`AutoresetMode::NextStep`] ([`VecEnv::with_autoreset_mode`]): the step that ends the
//! episode leaves its final observation in `obs` (and `final_obs`); the next step ignores
//! environment `i`'s action, resets it and reports the new episode's first observation with
//! reward 0, both flags false (Gymnasium's NEXT_STEP). Either way episode `e` of environment
//! `i` starts from the same seed, so the two modes give the same episodes.
//!
//! # Seeds
//!
//! Episode `e` of environment `i` starts from [`episode_seed`]`(seed, i, e)`: every episode of
//! every environment has its own seed, fixed by the batch's seed alone. An environment's
//! trajectory depends on its seed and its actions only, and each is stepped by exactly one
//! thread, so the buffers are bit-identical for any number of threads (a test).
//!
//! # Allocation
//!
//! A step allocates nothing when the environments' own steps and resets do not (the jump
//! tasks and Pendulum) and it runs inside a rayon pool (`ThreadPool::install`): from outside
//! one, rayon's injector queue allocates a block now and then.

use rayon::prelude::*;

use crate::autoreset_mode::AutoresetMode;
use crate::env::{Env, check_action};
use crate::error::EnvError;

/// SplitMix64's finaliser: a bijective 64-bit mix.
fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The reset seed of episode `episode` of environment `env` in a batch seeded with `seed`.
pub fn episode_seed(seed: u64, env: usize, episode: u64) -> u64 {
    mix64(mix64(mix64(seed) ^ env as u64) ^ episode)
}

/// One environment of the batch and its slices' bookkeeping.
struct Slot {
    env: Box<dyn Env>,
    /// Episodes this environment has finished.
    episodes: u64,
    /// Steps of its current episode.
    steps: u64,
    /// Return of its current episode so far.
    ret: f64,
    /// Return and length of the episode that ended at the last step.
    ended: (f64, u64),
    /// NEXT_STEP: the episode ended at the last step, the next step resets.
    reset_pending: bool,
    error: Option<EnvError>,
}

impl Slot {
    /// Environment `i`'s share of [`VecEnv::step`]: its action `act`, the observation buffer
    /// `obs` (after any autoreset) and `last` (before it); its reward and flags.
    fn step(
        &mut self,
        i: usize,
        seed: u64,
        mode: AutoresetMode,
        act: &[f32],
        obs: &mut [f32],
        last: &mut [f32],
    ) -> (f64, bool, bool) {
        if self.reset_pending {
            self.reset_pending = false;
            self.error = self
                .env
                .reset(episode_seed(seed, i, self.episodes), obs)
                .err();
            last.copy_from_slice(obs);
            return (0.0, false, false);
        }
        let tr = match self.env.step(act, last) {
            Ok(tr) => tr,
            Err(e) => {
                self.error = Some(e);
                return (0.0, false, false);
            }
        };
        self.steps += 1;
        self.ret += tr.reward;
        let done = tr.terminated || tr.truncated;
        if done {
            self.ended = (self.ret, self.steps);
            self.episodes += 1;
            self.steps = 0;
            self.ret = 0.0;
        }
        match mode {
            AutoresetMode::SameStep if done => {
                self.error = self
                    .env
                    .reset(episode_seed(seed, i, self.episodes), obs)
                    .err();
            }
            AutoresetMode::NextStep if done => {
                self.reset_pending = true;
                obs.copy_from_slice(last);
            }
            _ => obs.copy_from_slice(last),
        }
        (tr.reward, tr.terminated, tr.truncated)
    }
}

/// N environments of one task, stepped in parallel (module doc).
pub struct VecEnv {
    slots: Vec<Slot>,
    seed: u64,
    mode: AutoresetMode,
    obs_dim: usize,
    act_dim: usize,
    /// Current observations (N × obs_dim): after an autoreset, the new episode's first.
    obs: Vec<f32>,
    /// The observation each environment's last step produced (N × obs_dim), before any
    /// autoreset: where `done(i)`, the final observation of the episode that ended.
    final_obs: Vec<f32>,
    /// Reward of each environment's last step (N).
    rewards: Vec<f64>,
    /// Last step ended the episode by the task's rule (N).
    terminated: Vec<bool>,
    /// Last step ended the episode by a time limit (N).
    truncated: Vec<bool>,
}

impl std::fmt::Debug for VecEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VecEnv")
            .field("num_envs", &self.slots.len())
            .field("task", &self.slots[0].env.name())
            .field("seed", &self.seed)
            .finish_non_exhaustive()
    }
}

impl VecEnv {
    /// A batch of `envs` (at least one, all of the same observation and action sizes) whose
    /// episodes take their seeds from `seed`. Call [`VecEnv::reset`] before stepping.
    pub fn new(envs: Vec<Box<dyn Env>>, seed: u64) -> Result<Self, EnvError> {
        let first = envs
            .first()
            .ok_or_else(|| EnvError::Task("a VecEnv needs at least one environment".into()))?;
        let (o, a, name) = (first.obs_dim(), first.act_dim(), first.name());
        for (i, e) in envs.iter().enumerate() {
            if (e.obs_dim(), e.act_dim(), e.name()) != (o, a, name) {
                return Err(EnvError::Task(format!(
                    "environment {i} is {} (obs {}, act {}), environment 0 is {name} (obs {o}, \
                     act {a}): a VecEnv holds one task",
                    e.name(),
                    e.obs_dim(),
                    e.act_dim()
                )));
            }
        }
        let n = envs.len();
        Ok(Self {
            slots: envs
                .into_iter()
                .map(|env| Slot {
                    env,
                    episodes: 0,
                    steps: 0,
                    ret: 0.0,
                    ended: (0.0, 0),
                    reset_pending: false,
                    error: None,
                })
                .collect(),
            seed,
            mode: AutoresetMode::default(),
            obs_dim: o,
            act_dim: a,
            obs: vec![0.0; n * o],
            final_obs: vec![0.0; n * o],
            rewards: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
        })
    }

    /// The batch with autoreset `mode` (module doc; the default is SAME_STEP).
    pub fn with_autoreset_mode(mut self, mode: AutoresetMode) -> Self {
        self.mode = mode;
        self
    }
    /// Its autoreset mode.
    pub fn autoreset_mode(&self) -> AutoresetMode {
        self.mode
    }
    /// Number of environments N.
    pub fn num_envs(&self) -> usize {
        self.slots.len()
    }
    /// Observation size of one environment.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }
    /// Action size of one environment.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }
    /// The task's name.
    pub fn name(&self) -> &'static str {
        self.slots[0].env.name()
    }
    /// The batch's seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// Current observations (N × obs_dim).
    pub fn obs(&self) -> &[f32] {
        &self.obs
    }
    /// The observations the last step produced, before a SAME_STEP autoreset (N × obs_dim;
    /// NEXT_STEP: equal to `obs`).
    pub fn final_obs(&self) -> &[f32] {
        &self.final_obs
    }
    /// Rewards of the last step (N).
    pub fn rewards(&self) -> &[f64] {
        &self.rewards
    }
    /// Terminated flags of the last step (N).
    pub fn terminated(&self) -> &[bool] {
        &self.terminated
    }
    /// Truncated flags of the last step (N).
    pub fn truncated(&self) -> &[bool] {
        &self.truncated
    }
    /// Environment `i`'s episode ended at the last step (SAME_STEP: and it was reset;
    /// NEXT_STEP: the next step resets it).
    pub fn done(&self, i: usize) -> bool {
        self.terminated[i] || self.truncated[i]
    }
    /// Return of the episode environment `i` ended at the last step (valid where `done(i)`).
    pub fn ended_return(&self, i: usize) -> f64 {
        self.slots[i].ended.0
    }
    /// Length of the episode environment `i` ended at the last step (valid where `done(i)`).
    pub fn ended_length(&self, i: usize) -> u64 {
        self.slots[i].ended.1
    }
    /// Episodes environment `i` has finished.
    pub fn episodes(&self, i: usize) -> u64 {
        self.slots[i].episodes
    }
    /// Steps of environment `i`'s current episode.
    pub fn episode_steps(&self, i: usize) -> u64 {
        self.slots[i].steps
    }
    /// Environment `i` (its `info()`, its task's own accessors through a downcast of the
    /// caller's choosing).
    pub fn env(&self, i: usize) -> &dyn Env {
        self.slots[i].env.as_ref()
    }

    /// Start every environment's episode `episodes(i)` (0 for a new batch) and write the
    /// first observations.
    pub fn reset(&mut self) -> Result<(), EnvError> {
        let (o, seed) = (self.obs_dim, self.seed);
        self.slots
            .par_iter_mut()
            .zip(self.obs.par_chunks_mut(o))
            .enumerate()
            .for_each(|(i, (slot, obs))| {
                slot.steps = 0;
                slot.ret = 0.0;
                slot.reset_pending = false;
                slot.error = slot
                    .env
                    .reset(episode_seed(seed, i, slot.episodes), obs)
                    .err();
            });
        self.rewards.fill(0.0);
        self.terminated.fill(false);
        self.truncated.fill(false);
        self.first_error()
    }

    /// Set environment `i` back into its episode `episode` after `actions` (steps × act_dim,
    /// the actions it took since that episode's reset): resets it with the episode's seed
    /// and replays them. For resuming a checkpointed run; the replay must not end the
    /// episode, and environments must be deterministic given seed and actions.
    pub fn restore(&mut self, i: usize, episode: u64, actions: &[f32]) -> Result<(), EnvError> {
        let (o, a) = (self.obs_dim, self.act_dim);
        if i >= self.slots.len() || !actions.len().is_multiple_of(a) {
            return Err(EnvError::Task(format!(
                "restore: environment {i} of {} with {} action values (act_dim {a})",
                self.slots.len(),
                actions.len()
            )));
        }
        let seed = episode_seed(self.seed, i, episode);
        let slot = &mut self.slots[i];
        let obs = &mut self.obs[i * o..(i + 1) * o];
        slot.env.reset(seed, obs)?;
        slot.episodes = episode;
        slot.steps = 0;
        slot.ret = 0.0;
        slot.reset_pending = false;
        for (k, act) in actions.chunks_exact(a).enumerate() {
            let tr = slot.env.step(act, obs)?;
            slot.steps += 1;
            slot.ret += tr.reward;
            if tr.terminated || tr.truncated {
                return Err(EnvError::Task(format!(
                    "restore: environment {i}'s episode {episode} ended at replayed step {k}"
                )));
            }
        }
        Ok(())
    }

    /// Apply `actions` (N × act_dim) to every environment in parallel; autoreset those whose
    /// episode ends, or ended at the last step under NEXT_STEP (module doc). A wrong size or a non-finite action is an error naming the
    /// environment, raised before any environment moves.
    pub fn step(&mut self, actions: &[f32]) -> Result<(), EnvError> {
        let (o, a, n) = (self.obs_dim, self.act_dim, self.slots.len());
        if actions.len() != n * a {
            return Err(EnvError::ActionSize {
                expected: n * a,
                got: actions.len(),
            });
        }
        for (i, act) in actions.chunks_exact(a).enumerate() {
            check_action(act, a).map_err(|e| EnvError::Task(format!("environment {i}: {e}")))?;
        }
        let (seed, mode) = (self.seed, self.mode);
        self.slots
            .par_iter_mut()
            .zip(self.obs.par_chunks_mut(o))
            .zip(self.final_obs.par_chunks_mut(o))
            .zip(actions.par_chunks(a))
            .zip(self.rewards.par_iter_mut())
            .zip(self.terminated.par_iter_mut())
            .zip(self.truncated.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((((((slot, obs), last), act), rew), term), trunc))| {
                (*rew, *term, *trunc) = slot.step(i, seed, mode, act, obs, last);
            });
        self.first_error()
    }

    /// The error of the lowest-numbered environment that failed, naming it (cleared).
    fn first_error(&mut self) -> Result<(), EnvError> {
        let Some(i) = self.slots.iter().position(|s| s.error.is_some()) else {
            return Ok(());
        };
        let e = self.slots[i].error.take();
        for s in &mut self.slots {
            s.error = None;
        }
        Err(EnvError::Task(format!(
            "environment {i}: {}",
            e.map(|e| e.to_string()).unwrap_or_default()
        )))
    }
}

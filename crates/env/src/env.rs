//! The environment interface every learner drives (Gymnasium-like, allocation-free).

use crate::error::EnvError;

/// What one `step` returns besides the observation (written into the caller's buffer).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// Reward for this step.
    pub reward: f64,
    /// The episode ended by the task's own rule (a fall, a goal): no bootstrapping past it.
    pub terminated: bool,
    /// The episode was cut by a time limit: bootstrap from the next observation.
    pub truncated: bool,
}

/// A named scalar the environment reports after each step (e.g. `reward/core`, `stage`).
pub type InfoEntry = (&'static str, f64);

/// An episodic control task with continuous actions in [−1, 1]^act_dim.
///
/// Gymnasium's `reset(seed) -> obs` and `step(action) -> (obs, reward, terminated,
/// truncated, info)`, with the observation written into a caller-owned buffer so that a
/// rollout allocates nothing. `Send`: batches ([`crate::VecEnv`]) step environments on
/// worker threads.
pub trait Env: Send {
    /// Short task name (`pendulum`, `plane`, `platform`).
    fn name(&self) -> &'static str;
    /// Observation size.
    fn obs_dim(&self) -> usize;
    /// Action size; every action component lies in [−1, 1].
    fn act_dim(&self) -> usize;
    /// Start a new episode from `seed`; writes the first observation into `obs` (obs_dim).
    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError>;
    /// Apply `action` (act_dim) for one control period; writes the next observation.
    /// A non-finite action or a wrong size is an error and leaves the state unchanged.
    fn step(&mut self, action: &[f32], obs: &mut [f32]) -> Result<Transition, EnvError>;
    /// Named diagnostics of the last step (stage, reward terms, ...); empty by default.
    fn info(&self) -> &[InfoEntry] {
        &[]
    }
    /// What the episode so far did as jumps (jump tasks); `None` for tasks without jumps.
    fn episode_stats(&self) -> Option<EpisodeStats> {
        None
    }
}

/// An episode's jumps so far ([`Env::episode_stats`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EpisodeStats {
    /// Jumps completed (landed).
    pub jumps: usize,
    /// Mean apex height of those jumps above the surface each left (m); NaN without a jump.
    pub mean_apex: f64,
    /// Mean distance per jump (m); NaN without a jump.
    pub mean_distance: f64,
    /// The episode ended in a fall.
    pub fell: bool,
}

/// Check an action's size and finiteness (shared by every environment).
pub fn check_action(action: &[f32], act_dim: usize) -> Result<(), EnvError> {
    if action.len() != act_dim {
        return Err(EnvError::ActionSize {
            expected: act_dim,
            got: action.len(),
        });
    }
    if let Some(i) = action.iter().position(|a| !a.is_finite()) {
        return Err(EnvError::NonFiniteAction {
            index: i,
            value: action[i],
        });
    }
    Ok(())
}

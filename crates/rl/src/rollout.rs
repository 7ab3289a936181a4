//! [`Rollout`]: PPO's storage of one task's T × N transitions (T steps of N batched
//! environments) and their GAE(λ) advantages.
//!
//! Sample `s = t·N + i` is step `t` of environment `i`; each per-sample field is sample-major
//! (sample `s`'s observation is `obs[s·obs_dim ..]`). Observations are stored normalised, as
//! the policy saw them. A time-limit truncation is bootstrapped where it happens: its reward
//! gets `γ V(final observation)` added, and the step then counts as an episode end.

/// One task's rollout buffers.
#[derive(Debug, Clone)]
pub struct Rollout {
    /// Steps per environment T.
    pub steps: usize,
    /// Environments N.
    pub envs: usize,
    /// Observation size.
    pub obs_dim: usize,
    /// Action size.
    pub act_dim: usize,
    /// Normalised observations (T·N × obs_dim).
    pub obs: Vec<f32>,
    /// Sampled Gaussian actions before clipping to [−1, 1] (T·N × act_dim).
    pub act: Vec<f32>,
    /// The policy's mean at acting time (T·N × act_dim), for the KL of the update.
    pub mean: Vec<f32>,
    /// log π(a|s) at acting time (T·N).
    pub logp: Vec<f32>,
    /// V(s) at acting time (T·N).
    pub value: Vec<f32>,
    /// Learning reward (scaled, penalised, truncations bootstrapped) (T·N).
    pub reward: Vec<f32>,
    /// 1 where the step ended its episode (terminated or truncated) (T·N).
    pub done: Vec<f32>,
    /// V of each environment's observation after the last step (N).
    pub last_value: Vec<f32>,
    /// GAE(λ) advantages (T·N).
    pub adv: Vec<f32>,
    /// Value targets `adv + value` (T·N).
    pub ret: Vec<f32>,
    /// log σ of the policy that acted (act_dim; state-independent, fixed over a rollout).
    pub log_std: Vec<f32>,
}

impl Rollout {
    /// Buffers for `steps` × `envs` transitions.
    pub fn new(steps: usize, envs: usize, obs_dim: usize, act_dim: usize) -> Self {
        let n = steps * envs;
        Self {
            steps,
            envs,
            obs_dim,
            act_dim,
            obs: vec![0.0; n * obs_dim],
            act: vec![0.0; n * act_dim],
            mean: vec![0.0; n * act_dim],
            logp: vec![0.0; n],
            value: vec![0.0; n],
            reward: vec![0.0; n],
            done: vec![0.0; n],
            last_value: vec![0.0; envs],
            adv: vec![0.0; n],
            ret: vec![0.0; n],
            log_std: vec![0.0; act_dim],
        }
    }

    /// Samples T·N.
    pub fn len(&self) -> usize {
        self.steps * self.envs
    }

    /// No samples (never, for a validated config).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// GAE(λ) (Schulman et al. 2016), per environment from the last step back:
    /// δ_t = r_t + γ (1 − d_t) V_{t+1} − V_t, A_t = δ_t + γ λ (1 − d_t) A_{t+1}, R_t = A_t + V_t,
    /// with V_T the `last_value`.
    pub fn compute_advantages(&mut self, gamma: f32, lambda: f32) {
        let n = self.envs;
        for i in 0..n {
            let mut gae = 0.0f32;
            for t in (0..self.steps).rev() {
                let s = t * n + i;
                let next = if t + 1 == self.steps {
                    self.last_value[i]
                } else {
                    self.value[s + n]
                };
                let live = 1.0 - self.done[s];
                let delta = self.reward[s] + gamma * live * next - self.value[s];
                gae = delta + gamma * lambda * live * gae;
                self.adv[s] = gae;
                self.ret[s] = gae + self.value[s];
            }
        }
    }
}

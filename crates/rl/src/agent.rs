//! One SAC agent of either version behind one type.

use crate::checkpoint::{Reader, Writer};
use crate::common::Losses;
use crate::config::{Algo, TrainConfig};
use crate::error::RlError;
use crate::nn::Mlp;
use crate::replay::Batch;
use crate::rng::Rng;
use crate::sac_v1::SacV1;
use crate::sac_v2::SacV2;

/// A SAC v1 or v2 agent.
#[derive(Debug, Clone)]
pub enum Agent {
    /// The paper's SAC.
    V1(Box<SacV1>),
    /// SAC with twin target Qs and automatic α.
    V2(Box<SacV2>),
}

impl Agent {
    /// Fresh agent of `cfg.algo` (a SAC version: PPO's learner is [`crate::ppo::Ppo`]).
    pub fn new(
        cfg: &TrainConfig,
        obs_dim: usize,
        act_dim: usize,
        rng: &mut Rng,
    ) -> Result<Self, RlError> {
        match cfg.algo {
            Algo::V1 => Ok(Agent::V1(Box::new(SacV1::new(cfg, obs_dim, act_dim, rng)))),
            Algo::V2 => Ok(Agent::V2(Box::new(SacV2::new(cfg, obs_dim, act_dim, rng)))),
            Algo::Ppo => Err(RlError::config(
                "algo",
                "\"ppo\" has no SAC agent: PPO runs train with lunar_rl::ppo_runner",
            )),
        }
    }
    /// Observation size.
    pub fn obs_dim(&self) -> usize {
        match self {
            Agent::V1(a) => a.obs_dim,
            Agent::V2(a) => a.obs_dim,
        }
    }
    /// Action size.
    pub fn act_dim(&self) -> usize {
        match self {
            Agent::V1(a) => a.act_dim,
            Agent::V2(a) => a.act_dim,
        }
    }
    /// The policy network.
    pub fn actor(&self) -> &Mlp {
        match self {
            Agent::V1(a) => &a.actor,
            Agent::V2(a) => &a.actor,
        }
    }
    /// Act (sampled, or the mean action when `deterministic`).
    pub fn act(&mut self, obs: &[f32], rng: &mut Rng, deterministic: bool, action: &mut [f32]) {
        match self {
            Agent::V1(a) => a.act(obs, rng, deterministic, action),
            Agent::V2(a) => a.act(obs, rng, deterministic, action),
        }
    }
    /// Add `value` to the output bias of every critic (v1: Q0, Q1, V, target V; v2: Q0, Q1
    /// and their targets): see `TrainConfig::critic_init_return`.
    pub fn offset_critics(&mut self, value: f32) {
        let nets: Vec<&mut Mlp> = match self {
            Agent::V1(a) => vec![&mut a.q0, &mut a.q1, &mut a.v, &mut a.v_target],
            Agent::V2(a) => vec![&mut a.q0, &mut a.q1, &mut a.q0_target, &mut a.q1_target],
        };
        for net in nets {
            let last = net.num_layers() - 1;
            for b in net.layer_mut(last).1 {
                *b += value;
            }
        }
    }
    /// One gradient step (the actor's too when `update_actor`).
    pub fn update(&mut self, batch: &Batch, rng: &mut Rng, update_actor: bool) -> Losses {
        match self {
            Agent::V1(a) => a.update(batch, rng, update_actor),
            Agent::V2(a) => a.update(batch, rng, update_actor),
        }
    }
    /// The two soft Q-functions (Q_θ0, Q_θ1): [obs; act] → value.
    pub fn critics(&self) -> (&Mlp, &Mlp) {
        match self {
            Agent::V1(a) => (&a.q0, &a.q1),
            Agent::V2(a) => (&a.q0, &a.q1),
        }
    }
    /// min_k Q_θk(s_i, a_i) for `n` column-major observations and actions (allocates: for
    /// diagnostics, not for a training step).
    pub fn q_min(&self, obs: &[f32], act: &[f32], n: usize) -> Vec<f32> {
        let (o, a) = (self.obs_dim(), self.act_dim());
        let (q0, q1) = self.critics();
        let mut c0 = q0.cache(n);
        crate::common::fill_sa(c0.input_mut(), obs, act, o, a);
        let mut c1 = q1.cache(n);
        c1.input_mut().copy_from_slice(c0.input());
        q0.forward(&mut c0);
        q1.forward(&mut c1);
        c0.output()
            .iter()
            .zip(c1.output())
            .map(|(x, y)| x.min(*y))
            .collect()
    }
    /// Multiply–adds per sample of one update (matrix products).
    pub fn macs_per_sample(&self) -> usize {
        match self {
            Agent::V1(a) => a.macs_per_sample(),
            Agent::V2(a) => a.macs_per_sample(),
        }
    }
    /// The saved state (parameters, targets, optimiser moments) as bytes, for comparisons.
    pub fn state_bytes(&self) -> Vec<u8> {
        let mut w = Writer::default();
        self.save(&mut w);
        w.buf
    }
    /// Save state.
    pub fn save(&self, w: &mut Writer) {
        match self {
            Agent::V1(a) => a.save(w),
            Agent::V2(a) => a.save(w),
        }
    }
    /// Load state into an agent built with the same config and sizes.
    pub fn load(&mut self, r: &mut Reader) -> Result<(), String> {
        match self {
            Agent::V1(a) => a.load(r),
            Agent::V2(a) => a.load(r),
        }
    }
}

//! Pieces both SAC versions share: acting with the squashed-Gaussian actor, (s, a)
//! concatenation, parameter save/load, loss records.

use crate::checkpoint::{Reader, Writer};
use crate::nn::{Adam, GaussianHead, Mlp, MlpCache};
use crate::rng::Rng;

/// Losses and scalars of one gradient step, with their log keys.
pub type Losses = [(&'static str, f64); 5];

/// Batch-1 buffers for acting (allocated once).
#[derive(Debug, Clone)]
pub struct Acting {
    cache: MlpCache,
    head: GaussianHead,
}

impl Acting {
    /// Buffers for `actor`.
    pub fn new(actor: &Mlp, act_dim: usize, log_std_min: f32, log_std_max: f32) -> Self {
        Self::with_batch(actor, act_dim, 1, log_std_min, log_std_max)
    }

    /// Buffers for `actor` acting on `batch` observations at once (one matrix product).
    pub fn with_batch(
        actor: &Mlp,
        act_dim: usize,
        batch: usize,
        log_std_min: f32,
        log_std_max: f32,
    ) -> Self {
        Self {
            cache: actor.cache(batch),
            head: GaussianHead::new(act_dim, batch, log_std_min, log_std_max),
        }
    }

    /// Actions for the buffers' batch of observations (`obs`: batch × obs_dim): tanh(μ) when
    /// `deterministic`, else samples (draws batch × act_dim normals from `rng`). Writes
    /// batch × `act_dim` values into `action`.
    pub fn act(
        &mut self,
        actor: &Mlp,
        obs: &[f32],
        rng: &mut Rng,
        deterministic: bool,
        action: &mut [f32],
    ) {
        self.cache.input_mut().copy_from_slice(obs);
        actor.forward(&mut self.cache);
        if deterministic {
            self.head.mean_action(self.cache.output(), action);
        } else {
            self.head.draw_noise(rng);
            self.head.forward(self.cache.output());
            action.copy_from_slice(&self.head.action);
        }
    }
}

/// What the policy-loss step of both SAC versions borrows: the critics with their caches
/// already forwarded on `(s, ã)` (`c_q0_pi`, `c_q1_pi`), the actor with its cache and head on
/// `s` (ã, log π(ã|s)), and the step's scratch buffers.
#[derive(Debug)]
pub(crate) struct PolicyStep<'a> {
    pub q0: &'a Mlp,
    pub q1: &'a Mlp,
    pub c_q0_pi: &'a mut MlpCache,
    pub c_q1_pi: &'a mut MlpCache,
    /// `∂L/∂[s; ã]` through each critic (`(O + A) × B`).
    pub dq_in0: &'a mut [f32],
    pub dq_in1: &'a mut [f32],
    /// `∂L/∂ã` (`A × B`) and `∂L/∂log π` (`B`).
    pub d_act: &'a mut [f32],
    pub d_logp: &'a mut [f32],
    pub head: &'a GaussianHead,
    pub actor: &'a mut Mlp,
    pub c_actor: &'a mut MlpCache,
    pub g_actor: &'a mut [f32],
    pub actor_opt: &'a mut Adam,
}

/// The policy loss `E[α log π(ã|s) − min_k Q_θk(s, ã)]` over a batch of `n` (summed, not yet
/// divided by `n`), its gradient into ã through the smaller critic, and with `update_actor`
/// the actor's backward pass and Adam step. `o`, `a`: observation and action sizes.
pub(crate) fn policy_step(
    p: PolicyStep<'_>,
    alpha: f32,
    (o, a, n): (usize, usize, usize),
    update_actor: bool,
) -> f64 {
    let inv_n = 1.0 / n as f32;
    let mut loss_pi = 0.0f64;
    {
        let (q0pi, d0) = p.c_q0_pi.output_and_dout();
        let (q1pi, d1) = p.c_q1_pi.output_and_dout();
        for i in 0..n {
            let qmin = q0pi[i].min(q1pi[i]);
            loss_pi += (alpha * p.head.logp[i] - qmin) as f64;
            let first = q0pi[i] <= q1pi[i];
            d0[i] = if first { -inv_n } else { 0.0 };
            d1[i] = if first { 0.0 } else { -inv_n };
            p.d_logp[i] = alpha * inv_n;
        }
    }
    p.q0.backward(p.c_q0_pi, None, Some(p.dq_in0));
    p.q1.backward(p.c_q1_pi, None, Some(p.dq_in1));
    for i in 0..n {
        for j in 0..a {
            let k = i * (o + a) + o + j;
            p.d_act[i * a + j] = p.dq_in0[k] + p.dq_in1[k];
        }
    }
    if update_actor {
        let (out, dout) = p.c_actor.output_and_dout();
        p.head.backward(out, p.d_act, p.d_logp, dout);
        p.g_actor.fill(0.0);
        p.actor.backward(p.c_actor, Some(p.g_actor), None);
        p.actor_opt.step(&mut p.actor.params, p.g_actor);
    }
    loss_pi
}

/// Apply the config's actor initialisation: output layer ×`actor_output_scale`, and the
/// log σ biases (rows A..2A) set to `actor_init_log_std` when given. The defaults leave the
/// PyTorch-style init untouched.
pub fn init_actor(actor: &mut Mlp, cfg: &crate::config::TrainConfig, act_dim: usize) {
    let last = actor.num_layers() - 1;
    let (w, b) = actor.layer_mut(last);
    if cfg.actor_output_scale != 1.0 {
        let k = cfg.actor_output_scale as f32;
        w.iter_mut().chain(b.iter_mut()).for_each(|x| *x *= k);
    }
    if let Some(l) = cfg.actor_init_log_std {
        b[act_dim..2 * act_dim].fill(l as f32);
    }
}

/// Write the column-major critic input [s; a] (`(O + A) × B`).
pub fn fill_sa(input: &mut [f32], obs: &[f32], act: &[f32], o: usize, a: usize) {
    for ((col, s), u) in input
        .chunks_exact_mut(o + a)
        .zip(obs.chunks_exact(o))
        .zip(act.chunks_exact(a))
    {
        col[..o].copy_from_slice(s);
        col[o..].copy_from_slice(u);
    }
}

/// Save a network's parameters.
pub fn save_mlp(w: &mut Writer, m: &Mlp) {
    w.f32s(&m.params);
}

/// Load parameters into a network of the right shape.
pub fn load_mlp(r: &mut Reader, m: &mut Mlp) -> Result<(), String> {
    r.f32s_into(&mut m.params)
}

/// Save an optimiser's step count and moments.
pub fn save_adam(w: &mut Writer, a: &Adam) {
    w.u64(a.t);
    w.f32s(&a.m);
    w.f32s(&a.v);
}

/// Load an optimiser's step count and moments.
pub fn load_adam(r: &mut Reader, a: &mut Adam) -> Result<(), String> {
    a.t = r.u64()?;
    r.f32s_into(&mut a.m)?;
    r.f32s_into(&mut a.v)
}

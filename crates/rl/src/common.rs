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

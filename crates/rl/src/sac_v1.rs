//! SAC v1 (Haarnoja et al. 2018a), as the paper's eqs. 1–7, top to bottom in one file.
//!
//! Networks: actor π_φ (tanh-squashed Gaussian), state value V_ψ and its target V_ψ̄, two soft
//! Q-functions Q_θ0, Q_θ1. Fixed temperature α (paper: 0.005), γ = 0.99, τ = 0.005, Adam 3e-4,
//! 2×256 ReLU, batch 256. One gradient step, all losses from the same parameters:
//!
//! * V loss   J_V(ψ) = E_s[½ (V_ψ(s) − (min_k Q_θk(s, ã) − α log π_φ(ã|s)))²],  ã ~ π_φ(·|s)
//! * Q loss   J_Q(θk) = E_(s,a,r,s',d)[½ (Q_θk(s, a) − (r + γ (1 − d) V_ψ̄(s')))²]
//! * π loss   J_π(φ) = E_s[α log π_φ(ã|s) − min_k Q_θk(s, ã)],  ã = tanh(μ + σ ε)
//! * target   ψ̄ ← τ ψ + (1 − τ) ψ̄
//!
//! As in the authors' implementation, the minimum of the two Q-functions enters the V target
//! and the policy loss, and one sample ã per state serves both.

use crate::checkpoint::{Reader, Writer};
use crate::common::{
    Acting, Losses, PolicyStep, fill_sa, load_adam, load_mlp, policy_step, save_adam, save_mlp,
};
use crate::config::TrainConfig;
use crate::nn::{Adam, GaussianHead, Mlp, MlpCache};
use crate::replay::Batch;
use crate::rng::Rng;

/// SAC v1 agent: parameters, optimisers and every buffer of a gradient step.
#[derive(Debug, Clone)]
pub struct SacV1 {
    /// Observation size.
    pub obs_dim: usize,
    /// Action size.
    pub act_dim: usize,
    /// Minibatch size the buffers are made for.
    pub batch: usize,
    /// Discount.
    pub gamma: f32,
    /// Target update rate.
    pub tau: f32,
    /// Fixed temperature.
    pub alpha: f32,
    /// Reward multiplier.
    pub reward_scale: f32,
    /// π_φ: obs → [μ; log σ].
    pub actor: Mlp,
    /// V_ψ: obs → value.
    pub v: Mlp,
    /// V_ψ̄.
    pub v_target: Mlp,
    /// Q_θ0: [obs; act] → value.
    pub q0: Mlp,
    /// Q_θ1.
    pub q1: Mlp,
    /// Optimisers.
    pub actor_opt: Adam,
    /// .
    pub v_opt: Adam,
    /// .
    pub q0_opt: Adam,
    /// .
    pub q1_opt: Adam,
    g_actor: Vec<f32>,
    g_v: Vec<f32>,
    g_q0: Vec<f32>,
    g_q1: Vec<f32>,
    c_actor: MlpCache,
    head: GaussianHead,
    c_v: MlpCache,
    c_vt: MlpCache,
    c_q0: MlpCache,
    c_q1: MlpCache,
    c_q0_pi: MlpCache,
    c_q1_pi: MlpCache,
    y: Vec<f32>,
    dq_in0: Vec<f32>,
    dq_in1: Vec<f32>,
    d_act: Vec<f32>,
    d_logp: Vec<f32>,
    acting: Acting,
}

impl SacV1 {
    /// Fresh agent (networks initialised from `rng`).
    pub fn new(cfg: &TrainConfig, obs_dim: usize, act_dim: usize, rng: &mut Rng) -> Self {
        let h = &cfg.hidden;
        let sizes = |i: usize, o: usize| [&[i][..], h, &[o]].concat();
        let mut actor = Mlp::new(&sizes(obs_dim, 2 * act_dim), rng);
        crate::common::init_actor(&mut actor, cfg, act_dim);
        let v = Mlp::new(&sizes(obs_dim, 1), rng);
        let v_target = v.clone();
        let q0 = Mlp::new(&sizes(obs_dim + act_dim, 1), rng);
        let q1 = Mlp::new(&sizes(obs_dim + act_dim, 1), rng);
        let b = cfg.batch_size;
        let lr = cfg.lr as f32;
        let (lmin, lmax) = (cfg.log_std_min as f32, cfg.log_std_max as f32);
        Self {
            obs_dim,
            act_dim,
            batch: b,
            gamma: cfg.gamma as f32,
            tau: cfg.tau as f32,
            alpha: cfg.alpha as f32,
            reward_scale: cfg.reward_scale as f32,
            actor_opt: Adam::new(actor.num_params(), lr),
            v_opt: Adam::new(v.num_params(), lr),
            q0_opt: Adam::new(q0.num_params(), lr),
            q1_opt: Adam::new(q1.num_params(), lr),
            g_actor: vec![0.0; actor.num_params()],
            g_v: vec![0.0; v.num_params()],
            g_q0: vec![0.0; q0.num_params()],
            g_q1: vec![0.0; q1.num_params()],
            c_actor: actor.cache(b),
            head: GaussianHead::new(act_dim, b, lmin, lmax),
            c_v: v.cache(b),
            c_vt: v.cache(b),
            c_q0: q0.cache(b),
            c_q1: q0.cache(b),
            c_q0_pi: q0.cache(b),
            c_q1_pi: q0.cache(b),
            y: vec![0.0; b],
            dq_in0: vec![0.0; (obs_dim + act_dim) * b],
            dq_in1: vec![0.0; (obs_dim + act_dim) * b],
            d_act: vec![0.0; act_dim * b],
            d_logp: vec![0.0; b],
            acting: Acting::new(&actor, act_dim, lmin, lmax),
            actor,
            v,
            v_target,
            q0,
            q1,
        }
    }

    /// Choose an action (sampled, or tanh(μ) when `deterministic`).
    pub fn act(&mut self, obs: &[f32], rng: &mut Rng, deterministic: bool, action: &mut [f32]) {
        self.acting
            .act(&self.actor, obs, rng, deterministic, action);
    }

    /// One gradient step on `batch` (allocation-free). Returns the losses. With
    /// `update_actor` false the critics learn and the actor (and v2's α) stay as they are: the
    /// critic warm-up before the actor moves (`TrainConfig::actor_starts`).
    pub fn update(&mut self, batch: &Batch, rng: &mut Rng, update_actor: bool) -> Losses {
        let (o, a, n) = (self.obs_dim, self.act_dim, batch.size);
        assert_eq!(n, self.batch, "batch size differs from the agent's buffers");
        let inv_n = 1.0 / n as f32;
        let (gamma, alpha) = (self.gamma, self.alpha);

        // Q target: ŷ = r + γ (1 − d) V_ψ̄(s').
        self.c_vt.input_mut().copy_from_slice(&batch.next_obs);
        self.v_target.forward(&mut self.c_vt);
        let vt = self.c_vt.output();
        for i in 0..n {
            self.y[i] = self.reward_scale * batch.rew[i] + gamma * (1.0 - batch.done[i]) * vt[i];
        }

        // Reparameterised policy sample ã = tanh(μ_φ(s) + σ_φ(s) ε) and log π_φ(ã|s).
        self.c_actor.input_mut().copy_from_slice(&batch.obs);
        self.actor.forward(&mut self.c_actor);
        self.head.draw_noise(rng);
        self.head.forward(self.c_actor.output());

        // Q_θk(s, ã) for the V target and the policy loss.
        fill_sa(
            self.c_q0_pi.input_mut(),
            &batch.obs,
            &self.head.action,
            o,
            a,
        );
        self.c_q1_pi
            .input_mut()
            .copy_from_slice(self.c_q0_pi.input());
        self.q0.forward(&mut self.c_q0_pi);
        self.q1.forward(&mut self.c_q1_pi);

        // V loss: ½ E[(V_ψ(s) − (min_k Q_θk(s, ã) − α log π(ã|s)))²].
        self.c_v.input_mut().copy_from_slice(&batch.obs);
        self.v.forward(&mut self.c_v);
        let mut loss_v = 0.0f64;
        {
            let (q0pi, q1pi) = (self.c_q0_pi.output(), self.c_q1_pi.output());
            let logp = &self.head.logp;
            let (vout, dv) = self.c_v.output_and_dout();
            for i in 0..n {
                let target = q0pi[i].min(q1pi[i]) - alpha * logp[i];
                let diff = vout[i] - target;
                loss_v += 0.5 * (diff as f64) * (diff as f64);
                dv[i] = diff * inv_n;
            }
        }
        self.g_v.fill(0.0);
        self.v.backward(&mut self.c_v, Some(&mut self.g_v), None);

        // Q losses: ½ E[(Q_θk(s, a) − ŷ)²], k = 0, 1.
        fill_sa(self.c_q0.input_mut(), &batch.obs, &batch.act, o, a);
        self.c_q1.input_mut().copy_from_slice(self.c_q0.input());
        let mut loss_q = [0.0f64; 2];
        for (k, (q, cache, g)) in [
            (&self.q0, &mut self.c_q0, &mut self.g_q0),
            (&self.q1, &mut self.c_q1, &mut self.g_q1),
        ]
        .into_iter()
        .enumerate()
        {
            q.forward(cache);
            let (qout, dq) = cache.output_and_dout();
            for i in 0..n {
                let diff = qout[i] - self.y[i];
                loss_q[k] += 0.5 * (diff as f64) * (diff as f64);
                dq[i] = diff * inv_n;
            }
            g.fill(0.0);
            q.backward(cache, Some(g), None);
        }

        // Policy loss: E[α log π(ã|s) − min_k Q_θk(s, ã)]; dL/dã through the smaller Q.
        let loss_pi = policy_step(
            PolicyStep {
                q0: &self.q0,
                q1: &self.q1,
                c_q0_pi: &mut self.c_q0_pi,
                c_q1_pi: &mut self.c_q1_pi,
                dq_in0: &mut self.dq_in0,
                dq_in1: &mut self.dq_in1,
                d_act: &mut self.d_act,
                d_logp: &mut self.d_logp,
                head: &self.head,
                actor: &mut self.actor,
                c_actor: &mut self.c_actor,
                g_actor: &mut self.g_actor,
                actor_opt: &mut self.actor_opt,
            },
            alpha,
            (o, a, n),
            update_actor,
        );

        // Critics' Adam steps, then ψ̄ ← τ ψ + (1 − τ) ψ̄.
        self.v_opt.step(&mut self.v.params, &self.g_v);
        self.q0_opt.step(&mut self.q0.params, &self.g_q0);
        self.q1_opt.step(&mut self.q1.params, &self.g_q1);
        self.v_target.soft_update_from(&self.v, self.tau);

        let nf = n as f64;
        [
            ("losses/q0", loss_q[0] / nf),
            ("losses/q1", loss_q[1] / nf),
            ("losses/v", loss_v / nf),
            ("losses/actor", loss_pi / nf),
            ("charts/alpha", alpha as f64),
        ]
    }

    /// Multiply–adds per sample of one update, counting matrix products only (for GFLOP/s):
    /// target V forward; actor forward + backward; Q0, Q1 forward on (s, ã) + input gradient;
    /// V forward + backward; Q0, Q1 forward + backward on (s, a). A backward pass costs two
    /// forward passes (dW and dX) except that the first layer's dX is skipped when not needed.
    pub fn macs_per_sample(&self) -> usize {
        let f = |m: &Mlp| m.macs_per_sample();
        let first = |m: &Mlp| m.sizes()[0] * m.sizes()[1];
        let fb = |m: &Mlp| 3 * f(m) - first(m); // forward + dW + dX (no dX for the input)
        let f_dx = |m: &Mlp| 2 * f(m); // forward + dX only (no parameter gradient)
        f(&self.v_target) + fb(&self.actor) + 2 * f_dx(&self.q0) + fb(&self.v) + 2 * fb(&self.q0)
    }

    /// Save parameters and optimiser state.
    pub fn save(&self, w: &mut Writer) {
        for m in [&self.actor, &self.v, &self.v_target, &self.q0, &self.q1] {
            save_mlp(w, m);
        }
        for o in [&self.actor_opt, &self.v_opt, &self.q0_opt, &self.q1_opt] {
            save_adam(w, o);
        }
    }

    /// Load what [`SacV1::save`] wrote into an agent built with the same config and sizes.
    pub fn load(&mut self, r: &mut Reader) -> Result<(), String> {
        for m in [
            &mut self.actor,
            &mut self.v,
            &mut self.v_target,
            &mut self.q0,
            &mut self.q1,
        ] {
            load_mlp(r, m)?;
        }
        for o in [
            &mut self.actor_opt,
            &mut self.v_opt,
            &mut self.q0_opt,
            &mut self.q1_opt,
        ] {
            load_adam(r, o)?;
        }
        Ok(())
    }
}

//! SAC v2 (Haarnoja et al. 2018b), top to bottom in one file; the order of one gradient step
//! is Stable-Baselines3's.
//!
//! Networks: actor π_φ (tanh-squashed Gaussian), Q_θ0, Q_θ1 and their targets Q_θ̄0, Q_θ̄1;
//! no V. Temperature α = exp(log α), learned towards the target entropy H̄ = −|A| (or fixed).
//!
//! 1. ã ~ π_φ(·|s); α loss J(α) = −E[log α · (log π(ã|s) + H̄)] → Adam step on log α
//!    (α used in this step is the value before that step).
//! 2. Critic target ŷ = r + γ (1 − d) (min_k Q_θ̄k(s', ã') − α log π(ã'|s')), ã' ~ π_φ(·|s').
//! 3. Q losses J_Q(θk) = E[½ (Q_θk(s, a) − ŷ)²] → Adam steps.
//! 4. π loss J_π(φ) = E[α log π(ã|s) − min_k Q_θk(s, ã)] with the updated critics → Adam step.
//! 5. θ̄k ← τ θk + (1 − τ) θ̄k.

use crate::checkpoint::{Reader, Writer};
use crate::common::{
    Acting, Losses, PolicyStep, fill_sa, load_adam, load_mlp, policy_step, save_adam, save_mlp,
};
use crate::config::TrainConfig;
use crate::nn::{Adam, GaussianHead, Mlp, MlpCache};
use crate::replay::Batch;
use crate::rng::Rng;

/// SAC v2 agent: parameters, optimisers and every buffer of a gradient step.
#[derive(Debug, Clone)]
pub struct SacV2 {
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
    /// Reward multiplier.
    pub reward_scale: f32,
    /// Learn α (else α = exp(log_alpha) stays fixed).
    pub autotune: bool,
    /// Target entropy H̄.
    pub target_entropy: f32,
    /// log α (one-element slice for Adam).
    pub log_alpha: [f32; 1],
    /// π_φ: obs → [μ; log σ].
    pub actor: Mlp,
    /// Q_θ0: [obs; act] → value.
    pub q0: Mlp,
    /// Q_θ1.
    pub q1: Mlp,
    /// Q_θ̄0.
    pub q0_target: Mlp,
    /// Q_θ̄1.
    pub q1_target: Mlp,
    /// Optimisers.
    pub actor_opt: Adam,
    /// .
    pub q0_opt: Adam,
    /// .
    pub q1_opt: Adam,
    /// .
    pub alpha_opt: Adam,
    g_actor: Vec<f32>,
    g_q0: Vec<f32>,
    g_q1: Vec<f32>,
    c_actor: MlpCache,
    head: GaussianHead,
    c_actor_next: MlpCache,
    head_next: GaussianHead,
    c_qt0: MlpCache,
    c_qt1: MlpCache,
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

impl SacV2 {
    /// Fresh agent (networks initialised from `rng`).
    pub fn new(cfg: &TrainConfig, obs_dim: usize, act_dim: usize, rng: &mut Rng) -> Self {
        let h = &cfg.hidden;
        let sizes = |i: usize, o: usize| [&[i][..], h, &[o]].concat();
        let mut actor = Mlp::new(&sizes(obs_dim, 2 * act_dim), rng);
        crate::common::init_actor(&mut actor, cfg, act_dim);
        let q0 = Mlp::new(&sizes(obs_dim + act_dim, 1), rng);
        let q1 = Mlp::new(&sizes(obs_dim + act_dim, 1), rng);
        let b = cfg.batch_size;
        let lr = cfg.lr as f32;
        let (lmin, lmax) = (cfg.log_std_min as f32, cfg.log_std_max as f32);
        let alpha0 = if cfg.autotune_alpha {
            cfg.alpha_init
        } else {
            cfg.alpha
        };
        Self {
            obs_dim,
            act_dim,
            batch: b,
            gamma: cfg.gamma as f32,
            tau: cfg.tau as f32,
            reward_scale: cfg.reward_scale as f32,
            autotune: cfg.autotune_alpha,
            target_entropy: cfg.target_entropy.unwrap_or(-(act_dim as f64)) as f32,
            log_alpha: [(alpha0 as f32).ln()],
            actor_opt: Adam::new(actor.num_params(), lr),
            q0_opt: Adam::new(q0.num_params(), lr),
            q1_opt: Adam::new(q1.num_params(), lr),
            alpha_opt: Adam::new(1, lr),
            g_actor: vec![0.0; actor.num_params()],
            g_q0: vec![0.0; q0.num_params()],
            g_q1: vec![0.0; q1.num_params()],
            c_actor: actor.cache(b),
            head: GaussianHead::new(act_dim, b, lmin, lmax),
            c_actor_next: actor.cache(b),
            head_next: GaussianHead::new(act_dim, b, lmin, lmax),
            c_qt0: q0.cache(b),
            c_qt1: q0.cache(b),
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
            q0_target: q0.clone(),
            q1_target: q1.clone(),
            actor,
            q0,
            q1,
        }
    }

    /// Current temperature α.
    pub fn alpha(&self) -> f32 {
        self.log_alpha[0].exp()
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
        let gamma = self.gamma;

        // 1. ã ~ π(·|s) and the temperature step.
        self.c_actor.input_mut().copy_from_slice(&batch.obs);
        self.actor.forward(&mut self.c_actor);
        self.head.draw_noise(rng);
        self.head.forward(self.c_actor.output());
        let alpha = self.alpha();
        let mut loss_alpha = 0.0f64;
        if self.autotune && update_actor {
            let mut g = 0.0f64;
            for &lp in &self.head.logp {
                let e = (lp + self.target_entropy) as f64;
                loss_alpha -= self.log_alpha[0] as f64 * e;
                g -= e;
            }
            loss_alpha /= n as f64;
            let grad = [(g / n as f64) as f32];
            self.alpha_opt.step(&mut self.log_alpha, &grad);
        }

        // 2. Critic target with ã' ~ π(·|s') and the target critics.
        self.c_actor_next
            .input_mut()
            .copy_from_slice(&batch.next_obs);
        self.actor.forward(&mut self.c_actor_next);
        self.head_next.draw_noise(rng);
        self.head_next.forward(self.c_actor_next.output());
        fill_sa(
            self.c_qt0.input_mut(),
            &batch.next_obs,
            &self.head_next.action,
            o,
            a,
        );
        self.c_qt1.input_mut().copy_from_slice(self.c_qt0.input());
        self.q0_target.forward(&mut self.c_qt0);
        self.q1_target.forward(&mut self.c_qt1);
        {
            let (t0, t1) = (self.c_qt0.output(), self.c_qt1.output());
            for i in 0..n {
                let next_v = t0[i].min(t1[i]) - alpha * self.head_next.logp[i];
                self.y[i] =
                    self.reward_scale * batch.rew[i] + gamma * (1.0 - batch.done[i]) * next_v;
            }
        }

        // 3. Q losses ½ E[(Q_θk(s, a) − ŷ)²] and their Adam steps.
        fill_sa(self.c_q0.input_mut(), &batch.obs, &batch.act, o, a);
        self.c_q1.input_mut().copy_from_slice(self.c_q0.input());
        let mut loss_q = [0.0f64; 2];
        for (k, (q, cache, g, opt)) in [
            (
                &mut self.q0,
                &mut self.c_q0,
                &mut self.g_q0,
                &mut self.q0_opt,
            ),
            (
                &mut self.q1,
                &mut self.c_q1,
                &mut self.g_q1,
                &mut self.q1_opt,
            ),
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
            opt.step(&mut q.params, g);
        }

        // 4. Policy loss E[α log π(ã|s) − min_k Q_θk(s, ã)] with the updated critics.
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

        // 5. Target critics.
        self.q0_target.soft_update_from(&self.q0, self.tau);
        self.q1_target.soft_update_from(&self.q1, self.tau);

        let nf = n as f64;
        [
            ("losses/q0", loss_q[0] / nf),
            ("losses/q1", loss_q[1] / nf),
            ("losses/actor", loss_pi / nf),
            ("losses/alpha", loss_alpha),
            ("charts/alpha", alpha as f64),
        ]
    }

    /// Multiply–adds per sample of one update (matrix products only): actor forward on s and
    /// s', actor backward; target Q0, Q1 forward; Q0, Q1 forward + backward on (s, a); Q0, Q1
    /// forward on (s, ã) + input gradient.
    pub fn macs_per_sample(&self) -> usize {
        let f = |m: &Mlp| m.macs_per_sample();
        let first = |m: &Mlp| m.sizes()[0] * m.sizes()[1];
        let fb = |m: &Mlp| 3 * f(m) - first(m);
        fb(&self.actor) + f(&self.actor) + 2 * f(&self.q0) + 2 * fb(&self.q0) + 2 * 2 * f(&self.q0)
    }

    /// Save parameters and optimiser state.
    pub fn save(&self, w: &mut Writer) {
        w.f32(self.log_alpha[0]);
        for m in [
            &self.actor,
            &self.q0,
            &self.q1,
            &self.q0_target,
            &self.q1_target,
        ] {
            save_mlp(w, m);
        }
        for o in [&self.actor_opt, &self.q0_opt, &self.q1_opt, &self.alpha_opt] {
            save_adam(w, o);
        }
    }

    /// Load what [`SacV2::save`] wrote into an agent built with the same config and sizes.
    pub fn load(&mut self, r: &mut Reader) -> Result<(), String> {
        self.log_alpha[0] = r.f32()?;
        for m in [
            &mut self.actor,
            &mut self.q0,
            &mut self.q1,
            &mut self.q0_target,
            &mut self.q1_target,
        ] {
            load_mlp(r, m)?;
        }
        for o in [
            &mut self.actor_opt,
            &mut self.q0_opt,
            &mut self.q1_opt,
            &mut self.alpha_opt,
        ] {
            load_adam(r, o)?;
        }
        Ok(())
    }
}

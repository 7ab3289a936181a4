//! PPO (Schulman et al. 2017) with the choices rsl_rl makes for legged robots, top to bottom
//! in one file: the networks, acting on a batch, and the update of one rollout.
//!
//! Per task k: a Gaussian policy with a state-independent log σ, `a ~ N(μ_φk(ŝ), σ_k²)`, on
//! normalised observations ŝ (running mean / variance per task, [`ObsNorm`]), and a critic
//! V(ŝ) — one shared by every task (its input gets the task's one-hot: PPO's experience
//! sharing) or one per task. The environment receives `clip(a, −1, 1)`; log π is of `a`.
//!
//! The update, for `epochs` passes over a shuffled rollout split into `minibatches`:
//!
//! * KL(π_old ‖ π) on the minibatch; with `desired_kl`, the rate is ÷1.5 above 2×, ×1.5 below
//!   ½× it (bounded by `lr_min`, `lr_max`), before the step (rsl_rl's adaptive schedule);
//! * advantages normalised over the minibatch (`normalize_advantages`);
//! * L = −mean min(ρ A, clip(ρ, 1 ± ε) A) + c_v · mean max((V − R)², (V_clip − R)²)
//!   − c_e · H(π), ρ = π(a|s) / π_old(a|s), V_clip = V_old + clip(V − V_old, ±ε);
//! * the gradient of actor, log σ and critic clipped to a global norm, then Adam.
//!
//! Gradients are written out: ∂log π/∂μ_j = z_j / σ_j and ∂log π/∂log σ_j = z_j² − 1 with
//! z = (a − μ) / σ; H = Σ_j (log σ_j + ½ log 2πe).

use crate::checkpoint::{Reader, Writer};
use crate::common::{init_actor, load_adam, load_mlp, save_adam, save_mlp};
use crate::config::{PpoConfig, TrainConfig};
use crate::nn::{Adam, Mlp, MlpCache};
use crate::obs_norm::ObsNorm;
use crate::rng::Rng;
use crate::rollout::Rollout;

const HALF_LOG_2PI: f32 = 0.918_938_5;

/// What acting needs of one task's policy: the mean network, log σ and the normalisation.
#[derive(Debug, Clone)]
pub struct PpoPolicy {
    /// μ_φ: normalised obs → mean action (act_dim).
    pub mean: Mlp,
    /// log σ (act_dim).
    pub log_std: Vec<f32>,
    /// Observation statistics.
    pub norm: ObsNorm,
}

impl PpoPolicy {
    /// Observation size.
    pub fn obs_dim(&self) -> usize {
        self.mean.input_dim()
    }
    /// Action size.
    pub fn act_dim(&self) -> usize {
        self.mean.output_dim()
    }
    /// Buffers for acting on batches of `batch` observations.
    pub fn scratch(&self, batch: usize) -> PolicyScratch {
        PolicyScratch {
            cache: self.mean.cache(batch),
        }
    }
    /// Deterministic actions clip(μ(ŝ), −1, 1) for the observations `obs` (batch × obs_dim,
    /// the scratch's batch) into `action` (batch × act_dim).
    pub fn act_mean(&self, s: &mut PolicyScratch, obs: &[f32], action: &mut [f32]) {
        self.norm.normalize(obs, s.cache.input_mut());
        self.mean.forward(&mut s.cache);
        for (a, m) in action.iter_mut().zip(s.cache.output()) {
            *a = m.clamp(-1.0, 1.0);
        }
    }
    /// Sampled actions clip(μ(ŝ) + σ ε, −1, 1), ε ~ N(0, 1) from `rng` into `noise`, as the
    /// learner's rollouts act (`Ppo::act`); shapes as [`Self::act_mean`], `noise` as `action`.
    pub fn act_sampled(
        &self,
        s: &mut PolicyScratch,
        obs: &[f32],
        rng: &mut Rng,
        noise: &mut [f32],
        action: &mut [f32],
    ) {
        self.norm.normalize(obs, s.cache.input_mut());
        self.mean.forward(&mut s.cache);
        rng.fill_normal(noise);
        let a = self.act_dim();
        for (k, ((out, m), e)) in action
            .iter_mut()
            .zip(s.cache.output())
            .zip(noise.iter())
            .enumerate()
        {
            *out = (m + self.log_std[k % a].exp() * e).clamp(-1.0, 1.0);
        }
    }
}

/// Acting buffers of a [`PpoPolicy`].
#[derive(Debug, Clone)]
pub struct PolicyScratch {
    cache: MlpCache,
}

/// One task's share of an update's statistics (means over its minibatch steps).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PpoStats {
    /// Clipped surrogate loss.
    pub surrogate: f64,
    /// Value loss.
    pub value: f64,
    /// Policy entropy.
    pub entropy: f64,
    /// KL(π_old ‖ π) before each step.
    pub kl: f64,
    /// Fraction of samples whose ratio was clipped.
    pub clip_fraction: f64,
    /// Mean σ after the update.
    pub std: f64,
    /// Learning rate after the update.
    pub lr: f64,
}

impl PpoStats {
    /// The statistics with their log keys.
    pub fn rows(&self) -> [(&'static str, f64); 7] {
        [
            ("losses/surrogate", self.surrogate),
            ("losses/value", self.value),
            ("losses/entropy", self.entropy),
            ("charts/kl", self.kl),
            ("charts/clip_fraction", self.clip_fraction),
            ("charts/action_std", self.std),
            ("charts/lr", self.lr),
        ]
    }
}

/// Write the critic's input for normalised observations `obs_n` (n × obs_dim) of `task`:
/// each column ŝ, then the task's one-hot when the input has room for it (a shared critic).
fn critic_input(obs_dim: usize, task: usize, obs_n: &[f32], input: &mut [f32]) {
    let cin = input.len() / (obs_n.len() / obs_dim).max(1);
    for (col, x) in input.chunks_exact_mut(cin).zip(obs_n.chunks_exact(obs_dim)) {
        col[..obs_dim].copy_from_slice(x);
        for (k, v) in col[obs_dim..].iter_mut().enumerate() {
            *v = if k == task { 1.0 } else { 0.0 };
        }
    }
}

/// Minibatch buffers of one update step.
#[derive(Debug, Clone)]
struct Minibatch {
    size: usize,
    obs: Vec<f32>,
    act: Vec<f32>,
    mean_old: Vec<f32>,
    logp_old: Vec<f32>,
    value_old: Vec<f32>,
    adv: Vec<f32>,
    ret: Vec<f32>,
    log_std_old: Vec<f32>,
    actor: MlpCache,
    critic: MlpCache,
}

/// PPO's learner for `n` tasks (module doc).
#[derive(Debug, Clone)]
pub struct Ppo {
    /// Settings.
    pub cfg: PpoConfig,
    /// Discount.
    pub gamma: f32,
    /// One policy per task.
    pub policies: Vec<PpoPolicy>,
    /// One critic (shared) or one per task.
    pub critics: Vec<Mlp>,
    actor_opt: Vec<Adam>,
    std_opt: Vec<Adam>,
    critic_opt: Vec<Adam>,
    /// The current learning rate (adaptive with `desired_kl`).
    pub lr: f64,
    obs_dim: usize,
    act_dim: usize,
    g_actor: Vec<f32>,
    g_std: Vec<f32>,
    g_critic: Vec<f32>,
    act_cache: MlpCache,
    critic_cache: MlpCache,
    one_cache: MlpCache,
    obs_buf: Vec<f32>,
    noise: Vec<f32>,
    mb: Minibatch,
    order: Vec<usize>,
}

impl Ppo {
    /// A fresh learner for `tasks` tasks acting on batches of `num_envs` (networks from
    /// `rng`; the actor's output layer ×`actor_output_scale`).
    pub fn new(
        cfg: &TrainConfig,
        tasks: usize,
        obs_dim: usize,
        act_dim: usize,
        rng: &mut Rng,
    ) -> Self {
        let p = cfg.ppo.clone();
        let shared = p.shared_critic && tasks > 1;
        let critic_in = obs_dim + if shared { tasks } else { 0 };
        let h = &cfg.hidden;
        let sizes = |i: usize, o: usize| [&[i][..], h, &[o]].concat();
        let policies: Vec<PpoPolicy> = (0..tasks)
            .map(|_| {
                let mut mean = Mlp::new(&sizes(obs_dim, act_dim), rng);
                init_actor(&mut mean, cfg, act_dim);
                PpoPolicy {
                    mean,
                    log_std: vec![p.init_log_std as f32; act_dim],
                    norm: ObsNorm::new(obs_dim, p.normalize_obs, p.obs_clip as f32),
                }
            })
            .collect();
        let critics: Vec<Mlp> = (0..if p.shared_critic { 1 } else { tasks })
            .map(|_| Mlp::new(&sizes(critic_in, 1), rng))
            .collect();
        let lr = cfg.lr as f32;
        let n = cfg.num_envs;
        let size = (n * p.rollout_steps / p.minibatches).max(1);
        let actor0 = &policies[0].mean;
        let mb = Minibatch {
            size,
            obs: vec![0.0; size * obs_dim],
            act: vec![0.0; size * act_dim],
            mean_old: vec![0.0; size * act_dim],
            logp_old: vec![0.0; size],
            value_old: vec![0.0; size],
            adv: vec![0.0; size],
            ret: vec![0.0; size],
            log_std_old: vec![0.0; act_dim],
            actor: actor0.cache(size),
            critic: critics[0].cache(size),
        };
        Self {
            gamma: cfg.gamma as f32,
            actor_opt: policies
                .iter()
                .map(|q| Adam::new(q.mean.num_params(), lr))
                .collect(),
            std_opt: (0..tasks).map(|_| Adam::new(act_dim, lr)).collect(),
            critic_opt: critics
                .iter()
                .map(|c| Adam::new(c.num_params(), lr))
                .collect(),
            lr: cfg.lr,
            obs_dim,
            act_dim,
            g_actor: vec![0.0; actor0.num_params()],
            g_std: vec![0.0; act_dim],
            g_critic: vec![0.0; critics[0].num_params()],
            act_cache: actor0.cache(n),
            critic_cache: critics[0].cache(n),
            one_cache: critics[0].cache(1),
            obs_buf: vec![0.0; n * obs_dim],
            noise: vec![0.0; n * act_dim],
            mb,
            order: (0..n * p.rollout_steps).collect(),
            cfg: p,
            policies,
            critics,
        }
    }

    /// Number of tasks.
    pub fn num_tasks(&self) -> usize {
        self.policies.len()
    }

    fn critic_of(&self, task: usize) -> usize {
        if self.critics.len() == 1 { 0 } else { task }
    }

    /// Act on task `task`'s batch `obs` (N × obs_dim, raw): sample `a ~ N(μ, σ²)` (noise from
    /// `rng`), write clip(a, −1, 1) into `env_action` (N × act_dim) and the step's
    /// observation, action, mean, log π and value into slot `t` of `rollout`.
    pub fn act(
        &mut self,
        task: usize,
        obs: &[f32],
        rng: &mut Rng,
        env_action: &mut [f32],
        rollout: &mut Rollout,
        t: usize,
    ) {
        let (o, a, n) = (self.obs_dim, self.act_dim, rollout.envs);
        let pol = &self.policies[task];
        let slot = t * n..(t + 1) * n;
        let obs_n = &mut rollout.obs[slot.start * o..slot.end * o];
        pol.norm.normalize(obs, obs_n);
        self.act_cache.input_mut().copy_from_slice(obs_n);
        pol.mean.forward(&mut self.act_cache);
        rng.fill_normal(&mut self.noise);
        let mu = self.act_cache.output();
        let act = &mut rollout.act[slot.start * a..slot.end * a];
        rollout.mean[slot.start * a..slot.end * a].copy_from_slice(mu);
        for i in 0..n {
            let mut lp = 0.0f32;
            for j in 0..a {
                let k = i * a + j;
                let (ls, e) = (pol.log_std[j], self.noise[k]);
                act[k] = mu[k] + ls.exp() * e;
                env_action[k] = act[k].clamp(-1.0, 1.0);
                lp += -0.5 * e * e - ls - HALF_LOG_2PI;
            }
            rollout.logp[slot.start + i] = lp;
        }
        let ci = self.critic_of(task);
        critic_input(o, task, obs_n, self.critic_cache.input_mut());
        self.critics[ci].forward(&mut self.critic_cache);
        rollout.value[slot].copy_from_slice(self.critic_cache.output());
    }

    /// V of task `task`'s raw observations `obs` (N × obs_dim) into `out` (N).
    pub fn values(&mut self, task: usize, obs: &[f32], out: &mut [f32]) {
        let ci = self.critic_of(task);
        self.policies[task].norm.normalize(obs, &mut self.obs_buf);
        critic_input(
            self.obs_dim,
            task,
            &self.obs_buf,
            self.critic_cache.input_mut(),
        );
        self.critics[ci].forward(&mut self.critic_cache);
        out.copy_from_slice(self.critic_cache.output());
    }

    /// V of one raw observation of task `task` (a truncation's bootstrap).
    pub fn value_one(&mut self, task: usize, obs: &[f32]) -> f32 {
        let (ci, o) = (self.critic_of(task), self.obs_dim);
        self.policies[task]
            .norm
            .normalize(obs, &mut self.obs_buf[..o]);
        critic_input(o, task, &self.obs_buf[..o], self.one_cache.input_mut());
        self.critics[ci].forward(&mut self.one_cache);
        self.one_cache.output()[0]
    }

    /// Update every task's policy (and the critics) on its rollout (advantages computed);
    /// minibatch order from `rng`. Returns each task's statistics.
    pub fn update(&mut self, rollouts: &[Rollout], rng: &mut Rng) -> Vec<PpoStats> {
        let tasks = self.num_tasks();
        let mut stats = vec![PpoStats::default(); tasks];
        let mut counts = vec![0.0f64; tasks];
        let (size, m) = (self.mb.size, self.cfg.minibatches);
        for _ in 0..self.cfg.epochs {
            for k in 0..rollouts.len() {
                // Fisher–Yates from the identity, one permutation per task and pass (so the
                // update depends on the rollout and `rng` alone: a resumed run is the same)
                let len = self.order.len();
                for (i, o) in self.order.iter_mut().enumerate() {
                    *o = i;
                }
                for i in (1..len).rev() {
                    let j = rng.index(i + 1);
                    self.order.swap(i, j);
                }
                for b in 0..m {
                    self.gather(&rollouts[k], b * size);
                    let s = self.step(k);
                    let st = &mut stats[k];
                    st.surrogate += s.surrogate;
                    st.value += s.value;
                    st.entropy += s.entropy;
                    st.kl += s.kl;
                    st.clip_fraction += s.clip_fraction;
                    counts[k] += 1.0;
                }
            }
        }
        for (k, st) in stats.iter_mut().enumerate() {
            let c = counts[k].max(1.0);
            st.surrogate /= c;
            st.value /= c;
            st.entropy /= c;
            st.kl /= c;
            st.clip_fraction /= c;
            let ls = &self.policies[k].log_std;
            st.std = ls.iter().map(|&x| (x as f64).exp()).sum::<f64>() / ls.len() as f64;
            st.lr = self.lr;
        }
        stats
    }

    /// Copy the minibatch of samples `order[from .. from + size]` of `r`.
    fn gather(&mut self, r: &Rollout, from: usize) {
        let (o, a) = (self.obs_dim, self.act_dim);
        let mb = &mut self.mb;
        for (c, &s) in self.order[from..from + mb.size].iter().enumerate() {
            mb.obs[c * o..(c + 1) * o].copy_from_slice(&r.obs[s * o..(s + 1) * o]);
            mb.act[c * a..(c + 1) * a].copy_from_slice(&r.act[s * a..(s + 1) * a]);
            mb.mean_old[c * a..(c + 1) * a].copy_from_slice(&r.mean[s * a..(s + 1) * a]);
            mb.logp_old[c] = r.logp[s];
            mb.value_old[c] = r.value[s];
            mb.adv[c] = r.adv[s];
            mb.ret[c] = r.ret[s];
        }
        // log σ_old is the rollout's (fixed while it was collected)
        mb.log_std_old.copy_from_slice(&r.log_std);
    }

    /// One gradient step of task `k` on the gathered minibatch (module doc).
    fn step(&mut self, k: usize) -> PpoStats {
        let (a, size, ci) = (self.act_dim, self.mb.size, self.critic_of(k));
        let (eps, inv) = (self.cfg.clip as f32, 1.0 / size as f32);
        let pol = &self.policies[k];
        let mb = &mut self.mb;
        mb.actor.input_mut().copy_from_slice(&mb.obs);
        pol.mean.forward(&mut mb.actor);
        let ls = &pol.log_std;

        // KL(π_old ‖ π) and the adaptive rate, before the step (rsl_rl)
        let mut kl = 0.0f64;
        {
            let mu = mb.actor.output();
            for c in 0..size {
                for j in 0..a {
                    let q = c * a + j;
                    let (s_new, s_old) = (ls[j].exp(), mb.log_std_old[j].exp());
                    let d = mb.mean_old[q] - mu[q];
                    kl += (ls[j] - mb.log_std_old[j]
                        + (s_old * s_old + d * d) / (2.0 * s_new * s_new)
                        - 0.5) as f64;
                }
            }
            kl /= size as f64;
        }
        if let Some(target) = self.cfg.desired_kl {
            if kl > 2.0 * target {
                self.lr = (self.lr / 1.5).max(self.cfg.lr_min);
            } else if kl < 0.5 * target && kl > 0.0 {
                self.lr = (self.lr * 1.5).min(self.cfg.lr_max);
            }
        }

        // advantages, normalised over the minibatch
        if self.cfg.normalize_advantages && size > 1 {
            let mean = mb.adv.iter().map(|&x| x as f64).sum::<f64>() / size as f64;
            let var = mb
                .adv
                .iter()
                .map(|&x| (x as f64 - mean).powi(2))
                .sum::<f64>()
                / (size - 1) as f64;
            let sd = var.sqrt() + 1e-8;
            for x in &mut mb.adv {
                *x = ((*x as f64 - mean) / sd) as f32;
            }
        }

        // surrogate: its gradient through log π into dμ (the actor's dout) and d log σ
        self.g_actor.fill(0.0);
        self.g_critic.fill(0.0);
        self.g_std.fill(0.0);
        let g_ls = &mut self.g_std;
        let (mut surrogate, mut clipped) = (0.0f64, 0usize);
        {
            let (mu, dmu) = mb.actor.output_and_dout();
            for c in 0..size {
                let mut logp = 0.0f32;
                for j in 0..a {
                    let z = (mb.act[c * a + j] - mu[c * a + j]) / ls[j].exp();
                    logp += -0.5 * z * z - ls[j] - HALF_LOG_2PI;
                }
                let ratio = (logp - mb.logp_old[c]).exp();
                let adv = mb.adv[c];
                let (s1, s2) = (ratio * adv, ratio.clamp(1.0 - eps, 1.0 + eps) * adv);
                surrogate -= s1.min(s2) as f64;
                clipped += usize::from((ratio - 1.0).abs() > eps);
                // d(−min(s1, s2))/d log π: −ρ A where the unclipped term is the minimum
                let g = if s1 <= s2 { -ratio * adv * inv } else { 0.0 };
                for j in 0..a {
                    let q = c * a + j;
                    let sd = ls[j].exp();
                    let z = (mb.act[q] - mu[q]) / sd;
                    dmu[q] = g * z / sd;
                    g_ls[j] += g * (z * z - 1.0);
                }
            }
        }
        surrogate /= size as f64;
        let ce = self.cfg.entropy_coef as f32;
        let entropy: f32 = ls.iter().map(|l| l + 0.5 + HALF_LOG_2PI).sum();
        for g in g_ls.iter_mut() {
            *g -= ce;
        }
        pol.mean
            .backward(&mut mb.actor, Some(&mut self.g_actor), None);

        // value loss (clipped around the rollout's values)
        let critic = &self.critics[ci];
        critic_input(self.obs_dim, k, &mb.obs, mb.critic.input_mut());
        critic.forward(&mut mb.critic);
        let mut value_loss = 0.0f64;
        {
            let cv = self.cfg.value_coef as f32;
            let (v, dv) = mb.critic.output_and_dout();
            for c in 0..size {
                let (vo, r) = (mb.value_old[c], mb.ret[c]);
                let l1 = (v[c] - r) * (v[c] - r);
                let (loss, grad) = if self.cfg.clip_value {
                    let vc = vo + (v[c] - vo).clamp(-eps, eps);
                    let l2 = (vc - r) * (vc - r);
                    if l1 >= l2 {
                        (l1, 2.0 * (v[c] - r))
                    } else if (v[c] - vo).abs() < eps {
                        (l2, 2.0 * (vc - r))
                    } else {
                        (l2, 0.0)
                    }
                } else {
                    (l1, 2.0 * (v[c] - r))
                };
                value_loss += loss as f64;
                dv[c] = cv * grad * inv;
            }
        }
        value_loss /= size as f64;
        critic.backward(&mut mb.critic, Some(&mut self.g_critic), None);

        // global gradient-norm clip, then Adam at the current rate
        let max = self.cfg.max_grad_norm as f32;
        if max > 0.0 {
            let sq: f64 = [&self.g_actor[..], &self.g_std, &self.g_critic]
                .iter()
                .flat_map(|g| g.iter())
                .map(|&x| (x as f64) * (x as f64))
                .sum();
            let norm = sq.sqrt() as f32;
            if norm > max {
                let s = max / (norm + 1e-6);
                let all = self.g_actor.iter_mut().chain(&mut self.g_std);
                for g in all.chain(&mut self.g_critic) {
                    *g *= s;
                }
            }
        }
        let lr = self.lr as f32;
        for opt in [
            &mut self.actor_opt[k],
            &mut self.std_opt[k],
            &mut self.critic_opt[ci],
        ] {
            opt.lr = lr;
        }
        let pol = &mut self.policies[k];
        self.actor_opt[k].step(&mut pol.mean.params, &self.g_actor);
        self.std_opt[k].step(&mut pol.log_std, &self.g_std);
        self.critic_opt[ci].step(&mut self.critics[ci].params, &self.g_critic);
        PpoStats {
            surrogate,
            value: value_loss,
            entropy: entropy as f64,
            kl,
            clip_fraction: clipped as f64 / size as f64,
            std: 0.0,
            lr: self.lr,
        }
    }

    /// Save the learner's state (parameters, optimiser moments, statistics, rate).
    pub fn save(&self, w: &mut Writer) {
        w.f64(self.lr);
        for (k, p) in self.policies.iter().enumerate() {
            save_mlp(w, &p.mean);
            w.f32s(&p.log_std);
            w.f64(p.norm.count);
            w.bytes(&f64_bytes(&p.norm.mean));
            w.bytes(&f64_bytes(&p.norm.var));
            save_adam(w, &self.actor_opt[k]);
            save_adam(w, &self.std_opt[k]);
        }
        for (c, opt) in self.critics.iter().zip(&self.critic_opt) {
            save_mlp(w, c);
            save_adam(w, opt);
        }
    }

    /// Load the state into a learner built with the same config and sizes.
    pub fn load(&mut self, r: &mut Reader) -> Result<(), String> {
        self.lr = r.f64()?;
        let d = self.obs_dim;
        for k in 0..self.policies.len() {
            let p = &mut self.policies[k];
            load_mlp(r, &mut p.mean)?;
            r.f32s_into(&mut p.log_std)?;
            let count = r.f64()?;
            let mean = f64s(r.bytes()?, d)?;
            let var = f64s(r.bytes()?, d)?;
            p.norm.set(count, &mean, &var);
            load_adam(r, &mut self.actor_opt[k])?;
            load_adam(r, &mut self.std_opt[k])?;
        }
        for (c, opt) in self.critics.iter_mut().zip(&mut self.critic_opt) {
            load_mlp(r, c)?;
            load_adam(r, opt)?;
        }
        Ok(())
    }
}

fn f64_bytes(xs: &[f64]) -> Vec<u8> {
    xs.iter().flat_map(|x| x.to_le_bytes()).collect()
}

fn f64s(b: &[u8], n: usize) -> Result<Vec<f64>, String> {
    if b.len() != 8 * n {
        return Err(format!("expected {n} f64 values, got {} bytes", b.len()));
    }
    Ok(b.chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
        .collect())
}

//! Our small neural-network layer: an MLP (Linear + ReLU, linear output) on faer's f32 matrix
//! multiply, hand-written backward pass, a tanh-squashed Gaussian head and Adam.
//!
//! Layout: a batch is a column-major `features × batch` matrix, so one sample is one contiguous
//! column. A layer's weight is a column-major `out × in` matrix; forward is `Y = W X + b`,
//! backward `dW += dY Xᵀ`, `db += Σ_cols dY`, `dX = Wᵀ dY`. All matrix products run on one
//! thread (`Par::Seq`). Activations, deltas and head buffers live in caches sized once for a
//! batch, so a forward/backward/Adam step allocates nothing.

use crate::rng::Rng;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Span {
    w: usize,
    b: usize,
    inp: usize,
    out: usize,
}

/// A multilayer perceptron: ReLU after every layer but the last, which is linear.
/// Parameters are one flat vector (each layer's weight, column-major `out × in`, then its bias).
#[derive(Debug, Clone, PartialEq)]
pub struct Mlp {
    sizes: Vec<usize>,
    spans: Vec<Span>,
    /// All parameters, flat.
    pub params: Vec<f32>,
}

/// Per-batch buffers of one network evaluation (activations and deltas).
#[derive(Debug, Clone)]
pub struct MlpCache {
    batch: usize,
    /// acts[0] is the input; acts[l + 1] is layer l's output (after ReLU for hidden layers).
    acts: Vec<Vec<f32>>,
    /// deltas[l] = dL/d(layer l's pre-activation output), `out_l × batch`.
    deltas: Vec<Vec<f32>>,
}

impl Mlp {
    /// A network with layer sizes `sizes` (input, hidden..., output), initialised as PyTorch's
    /// `nn.Linear`: W and b ~ U(−1/√in, 1/√in).
    pub fn new(sizes: &[usize], rng: &mut Rng) -> Self {
        assert!(sizes.len() >= 2, "an MLP needs an input and an output size");
        let mut spans = Vec::with_capacity(sizes.len() - 1);
        let mut n = 0;
        for w in sizes.windows(2) {
            let (inp, out) = (w[0], w[1]);
            spans.push(Span {
                w: n,
                b: n + inp * out,
                inp,
                out,
            });
            n += inp * out + out;
        }
        let mut params = vec![0.0f32; n];
        for s in &spans {
            let bound = 1.0 / (s.inp as f32).sqrt();
            for p in &mut params[s.w..s.b + s.out] {
                *p = rng.uniform_f32(-bound, bound);
            }
        }
        Self {
            sizes: sizes.to_vec(),
            spans,
            params,
        }
    }

    /// Layer sizes (input, hidden..., output).
    pub fn sizes(&self) -> &[usize] {
        &self.sizes
    }

    /// Input size.
    pub fn input_dim(&self) -> usize {
        self.sizes[0]
    }

    /// Output size.
    pub fn output_dim(&self) -> usize {
        *self.sizes.last().unwrap()
    }

    /// Number of parameters.
    pub fn num_params(&self) -> usize {
        self.params.len()
    }

    /// Σ in·out over layers: multiply–adds per sample of one forward pass.
    pub fn macs_per_sample(&self) -> usize {
        self.spans.iter().map(|s| s.inp * s.out).sum()
    }

    /// Buffers for evaluating this network on batches of `batch` samples.
    pub fn cache(&self, batch: usize) -> MlpCache {
        let acts = self.sizes.iter().map(|&d| vec![0.0; d * batch]).collect();
        let deltas = self
            .spans
            .iter()
            .map(|s| vec![0.0; s.out * batch])
            .collect();
        MlpCache {
            batch,
            acts,
            deltas,
        }
    }

    /// Forward pass on `cache.input()`; the result is in `cache.output()`.
    pub fn forward(&self, cache: &mut MlpCache) {
        let bsz = cache.batch;
        let last = self.spans.len() - 1;
        for (l, s) in self.spans.iter().enumerate() {
            let (lo, hi) = cache.acts.split_at_mut(l + 1);
            let x = MatRef::from_column_major_slice(&lo[l], s.inp, bsz);
            let y_buf = &mut hi[0];
            let w = MatRef::from_column_major_slice(&self.params[s.w..s.b], s.out, s.inp);
            let bias = &self.params[s.b..s.b + s.out];
            if s.out == 1 {
                // A scalar head (V, Q): one dot product per sample; faer's GEMM is slow at m = 1.
                let wv = &self.params[s.w..s.b];
                for (y, xc) in y_buf.iter_mut().zip(lo[l].chunks_exact(s.inp)) {
                    *y = dot(wv, xc);
                }
            } else {
                matmul(
                    MatMut::from_column_major_slice_mut(y_buf, s.out, bsz),
                    Accum::Replace,
                    w,
                    x,
                    1.0f32,
                    Par::Seq,
                );
            }
            for col in y_buf.chunks_exact_mut(s.out) {
                if l < last {
                    for (y, b) in col.iter_mut().zip(bias) {
                        *y = (*y + b).max(0.0);
                    }
                } else {
                    for (y, b) in col.iter_mut().zip(bias) {
                        *y += b;
                    }
                }
            }
        }
    }

    /// Backward pass from `cache.dout_mut()` (dL/d output, written by the caller after
    /// [`Mlp::forward`]). Adds dL/dparams into `grads` when given (zero them first), and
    /// writes dL/dinput (`input_dim × batch`) into `dinput` when given. Destroys the deltas.
    pub fn backward(
        &self,
        cache: &mut MlpCache,
        mut grads: Option<&mut [f32]>,
        dinput: Option<&mut [f32]>,
    ) {
        let bsz = cache.batch;
        for l in (0..self.spans.len()).rev() {
            let s = self.spans[l];
            let (dlo, dhi) = cache.deltas.split_at_mut(l);
            let delta = &dhi[0];
            let dy = MatRef::from_column_major_slice(delta, s.out, bsz);
            if let Some(g) = grads.as_deref_mut() {
                let (gw, gb) = g[s.w..s.b + s.out].split_at_mut(s.inp * s.out);
                if s.out == 1 {
                    // dw += Σ_b dy_b x_b (faer's GEMM is slow at m = 1)
                    for (d, xc) in delta.iter().zip(cache.acts[l].chunks_exact(s.inp)) {
                        axpy(gw, *d, xc);
                    }
                } else {
                    let x = MatRef::from_column_major_slice(&cache.acts[l], s.inp, bsz);
                    matmul(
                        MatMut::from_column_major_slice_mut(gw, s.out, s.inp),
                        Accum::Add,
                        dy,
                        x.transpose(),
                        1.0f32,
                        Par::Seq,
                    );
                }
                for col in delta.chunks_exact(s.out) {
                    for (b, d) in gb.iter_mut().zip(col) {
                        *b += d;
                    }
                }
            }
            let w = MatRef::from_column_major_slice(&self.params[s.w..s.b], s.out, s.inp);
            let wv = &self.params[s.w..s.b];
            // dX = Wᵀ dY (for m = 1 an outer product, written out)
            let input_grad = |dst: &mut [f32]| {
                if s.out == 1 {
                    for (col, d) in dst.chunks_exact_mut(s.inp).zip(delta) {
                        for (c, w) in col.iter_mut().zip(wv) {
                            *c = w * d;
                        }
                    }
                } else {
                    matmul(
                        MatMut::from_column_major_slice_mut(dst, s.inp, bsz),
                        Accum::Replace,
                        w.transpose(),
                        dy,
                        1.0f32,
                        Par::Seq,
                    );
                }
            };
            if l > 0 {
                let prev = &mut dlo[l - 1];
                input_grad(prev);
                // ReLU: the layer's input is the previous layer's post-ReLU output
                // (branch-free, so that it vectorises).
                for (d, a) in prev.iter_mut().zip(&cache.acts[l]) {
                    *d = if *a > 0.0 { *d } else { 0.0 };
                }
            } else if let Some(dx) = dinput {
                input_grad(&mut dx[..s.inp * bsz]);
                return;
            }
        }
    }

    /// Weight (column-major `out × in`) and bias of layer `l`.
    pub fn layer(&self, l: usize) -> (&[f32], &[f32]) {
        let s = self.spans[l];
        self.params[s.w..s.b + s.out].split_at(s.inp * s.out)
    }

    /// Weight (column-major `out × in`) and bias of layer `l`, writable.
    pub fn layer_mut(&mut self, l: usize) -> (&mut [f32], &mut [f32]) {
        let s = self.spans[l];
        self.params[s.w..s.b + s.out].split_at_mut(s.inp * s.out)
    }

    /// Number of layers.
    pub fn num_layers(&self) -> usize {
        self.spans.len()
    }

    /// Polyak averaging: self ← τ·src + (1 − τ)·self.
    pub fn soft_update_from(&mut self, src: &Mlp, tau: f32) {
        for (t, s) in self.params.iter_mut().zip(&src.params) {
            *t = tau * s + (1.0 - tau) * *t;
        }
    }
}

impl MlpCache {
    /// Batch size these buffers were made for.
    pub fn batch(&self) -> usize {
        self.batch
    }
    /// The input matrix (`input_dim × batch`, column-major) to fill before `forward`.
    pub fn input_mut(&mut self) -> &mut [f32] {
        &mut self.acts[0]
    }
    /// The input matrix.
    pub fn input(&self) -> &[f32] {
        &self.acts[0]
    }
    /// The output of the last `forward` (`output_dim × batch`).
    pub fn output(&self) -> &[f32] {
        self.acts.last().unwrap()
    }
    /// dL/d output, to fill before `backward`.
    pub fn dout_mut(&mut self) -> &mut [f32] {
        self.deltas.last_mut().unwrap()
    }
    /// The output and the dL/d output buffer at once.
    pub fn output_and_dout(&mut self) -> (&[f32], &mut [f32]) {
        (self.acts.last().unwrap(), self.deltas.last_mut().unwrap())
    }
}

/// Σ a_i b_i with eight independent accumulators (vectorises; the order is fixed, so the
/// result is deterministic).
#[inline]
fn dot(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0.0f32; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..8 {
            acc[k] += x[k] * y[k];
        }
    }
    let mut s = acc.iter().sum::<f32>();
    for (x, y) in ra.iter().zip(rb) {
        s += x * y;
    }
    s
}

/// y += α x.
#[inline]
fn axpy(y: &mut [f32], alpha: f32, x: &[f32]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += alpha * x;
    }
}

/// Adam (Kingma & Ba) as PyTorch's `torch.optim.Adam` (no weight decay, no amsgrad):
/// m ← β1 m + (1−β1) g; v ← β2 v + (1−β2) g²;
/// p ← p − (lr / (1−β1ᵗ)) · m / (√v / √(1−β2ᵗ) + ε).
#[derive(Debug, Clone, PartialEq)]
pub struct Adam {
    /// Learning rate.
    pub lr: f32,
    /// First-moment decay.
    pub beta1: f32,
    /// Second-moment decay.
    pub beta2: f32,
    /// Denominator guard.
    pub eps: f32,
    /// Steps taken.
    pub t: u64,
    /// First moments.
    pub m: Vec<f32>,
    /// Second moments.
    pub v: Vec<f32>,
}

impl Adam {
    /// Adam for `n` parameters, β = (0.9, 0.999), ε = 1e-8.
    pub fn new(n: usize, lr: f32) -> Self {
        Self {
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            t: 0,
            m: vec![0.0; n],
            v: vec![0.0; n],
        }
    }

    /// One step on `params` with gradient `grads`.
    pub fn step(&mut self, params: &mut [f32], grads: &[f32]) {
        self.t += 1;
        let bc1 = 1.0 - (self.beta1 as f64).powf(self.t as f64);
        let bc2 = 1.0 - (self.beta2 as f64).powf(self.t as f64);
        let step_size = (self.lr as f64 / bc1) as f32;
        let bc2_sqrt = bc2.sqrt() as f32;
        let (b1, b2, eps) = (self.beta1, self.beta2, self.eps);
        for (((p, g), m), v) in params
            .iter_mut()
            .zip(grads)
            .zip(self.m.iter_mut())
            .zip(self.v.iter_mut())
        {
            *m = b1 * *m + (1.0 - b1) * g;
            *v = b2 * *v + (1.0 - b2) * g * g;
            let denom = v.sqrt() / bc2_sqrt + eps;
            *p -= step_size * *m / denom;
        }
    }
}

/// log(1 − tanh²u) computed stably as 2·(ln 2 − u − softplus(−2u)).
#[inline]
pub fn log1m_tanh2(u: f32) -> f32 {
    let x = -2.0 * u;
    let softplus = if x > 0.0 {
        x + (-x).exp().ln_1p()
    } else {
        x.exp().ln_1p()
    };
    2.0 * (std::f32::consts::LN_2 - u - softplus)
}

/// Tanh-squashed diagonal Gaussian policy head on an MLP output of size 2·A per sample:
/// rows 0..A are the mean μ, rows A..2A the raw log σ, clamped to [log_std_min, log_std_max].
/// Sample: u = μ + σ ε (ε ~ N(0, I), reparameterised), a = tanh u, and
/// log π(a|s) = Σ_j [−ε_j²/2 − log σ_j − ½ log 2π − log(1 − tanh² u_j)].
#[derive(Debug, Clone)]
pub struct GaussianHead {
    act_dim: usize,
    batch: usize,
    /// Lower clamp of log σ.
    pub log_std_min: f32,
    /// Upper clamp of log σ.
    pub log_std_max: f32,
    /// Noise ε (`A × batch`).
    pub eps: Vec<f32>,
    /// σ (`A × batch`).
    pub std: Vec<f32>,
    /// Squashed action a (`A × batch`).
    pub action: Vec<f32>,
    /// log π(a|s) per sample.
    pub logp: Vec<f32>,
}

impl GaussianHead {
    /// Buffers for `batch` samples of `act_dim` actions.
    pub fn new(act_dim: usize, batch: usize, log_std_min: f32, log_std_max: f32) -> Self {
        Self {
            act_dim,
            batch,
            log_std_min,
            log_std_max,
            eps: vec![0.0; act_dim * batch],
            std: vec![0.0; act_dim * batch],
            action: vec![0.0; act_dim * batch],
            logp: vec![0.0; batch],
        }
    }

    /// Draw fresh noise ε.
    pub fn draw_noise(&mut self, rng: &mut Rng) {
        rng.fill_normal(&mut self.eps);
    }

    /// Compute actions and log-probabilities from the network output `out` (`2A × batch`)
    /// and the current noise.
    pub fn forward(&mut self, out: &[f32]) {
        let a_dim = self.act_dim;
        let half_log_2pi = 0.5 * (2.0 * std::f32::consts::PI).ln();
        for b in 0..self.batch {
            let col = &out[b * 2 * a_dim..(b + 1) * 2 * a_dim];
            let mut lp = 0.0f32;
            for j in 0..a_dim {
                let k = b * a_dim + j;
                let ls = col[a_dim + j].clamp(self.log_std_min, self.log_std_max);
                let sd = ls.exp();
                let e = self.eps[k];
                let u = col[j] + sd * e;
                self.std[k] = sd;
                self.action[k] = u.tanh();
                lp += -0.5 * e * e - ls - half_log_2pi - log1m_tanh2(u);
            }
            self.logp[b] = lp;
        }
    }

    /// Deterministic actions tanh(μ) into `action` (`A × batch`).
    pub fn mean_action(&self, out: &[f32], action: &mut [f32]) {
        let a_dim = self.act_dim;
        for (b, col) in out.chunks_exact(2 * a_dim).enumerate() {
            for j in 0..a_dim {
                action[b * a_dim + j] = col[j].tanh();
            }
        }
    }

    /// Backward: given dL/da (`A × batch`) and dL/dlogπ (per sample), write dL/d out
    /// (`2A × batch`) into `dout`. Uses dlogπ/du = 2a, da/du = 1 − a², du/dμ = 1,
    /// du/dlogσ = σε, ∂logπ/∂logσ = −1 and zero gradient where log σ was clamped.
    pub fn backward(&self, out: &[f32], d_action: &[f32], d_logp: &[f32], dout: &mut [f32]) {
        let a_dim = self.act_dim;
        for b in 0..self.batch {
            let glp = d_logp[b];
            for j in 0..a_dim {
                let k = b * a_dim + j;
                let a = self.action[k];
                let du = d_action[k] * (1.0 - a * a) + glp * 2.0 * a;
                dout[b * 2 * a_dim + j] = du;
                let raw = out[b * 2 * a_dim + a_dim + j];
                dout[b * 2 * a_dim + a_dim + j] =
                    if raw < self.log_std_min || raw > self.log_std_max {
                        0.0
                    } else {
                        du * self.std[k] * self.eps[k] - glp
                    };
            }
        }
    }
}

//! The network layer against finite differences and hand computation: Linear, ReLU MLP,
//! input gradients, the tanh-squashed Gaussian head (actions, log-probabilities and their
//! gradients) and one Adam step.

use lunar_rl::nn::{Adam, GaussianHead, Mlp, log1m_tanh2};
use lunar_rl::rng::Rng;

/// L = Σ c ⊙ f(params, x) for a fixed random c, in f64.
fn weighted(out: &[f32], c: &[f32]) -> f64 {
    out.iter().zip(c).map(|(o, c)| *o as f64 * *c as f64).sum()
}

fn random_vec(rng: &mut Rng, n: usize, scale: f32) -> Vec<f32> {
    (0..n).map(|_| rng.uniform_f32(-scale, scale)).collect()
}

/// Central difference of L(params) with step h, relative error check over every parameter.
fn check_mlp_grads(sizes: &[usize], batch: usize, seed: u64) {
    let mut rng = Rng::new(seed);
    let mut net = Mlp::new(sizes, &mut rng);
    let x = random_vec(&mut rng, sizes[0] * batch, 1.5);
    let c = random_vec(&mut rng, sizes.last().unwrap() * batch, 1.0);
    let mut cache = net.cache(batch);
    cache.input_mut().copy_from_slice(&x);
    net.forward(&mut cache);
    cache.dout_mut().copy_from_slice(&c);
    let mut grads = vec![0.0f32; net.num_params()];
    let mut dx = vec![0.0f32; sizes[0] * batch];
    net.backward(&mut cache, Some(&mut grads), Some(&mut dx));

    let h = 1e-3f32;
    let loss = |net: &Mlp, x: &[f32]| {
        let mut cache = net.cache(batch);
        cache.input_mut().copy_from_slice(x);
        net.forward(&mut cache);
        weighted(cache.output(), &c)
    };
    let mut worst = 0.0f64;
    for i in 0..net.num_params() {
        let p = net.params[i];
        net.params[i] = p + h;
        let lp = loss(&net, &x);
        net.params[i] = p - h;
        let lm = loss(&net, &x);
        net.params[i] = p;
        let fd = (lp - lm) / (2.0 * h as f64);
        let err = (fd - grads[i] as f64).abs() / (1.0 + fd.abs());
        if err > 2e-3 {
            eprintln!("param {i}: backward {} fd {fd}", grads[i]);
        }
        worst = worst.max(err);
    }
    assert!(
        worst < 2e-3,
        "parameter gradient of {sizes:?}: worst relative error {worst}"
    );
    let mut worst = 0.0f64;
    let mut xs = x.clone();
    for i in 0..xs.len() {
        let v = xs[i];
        xs[i] = v + h;
        let lp = loss(&net, &xs);
        xs[i] = v - h;
        let lm = loss(&net, &xs);
        xs[i] = v;
        let fd = (lp - lm) / (2.0 * h as f64);
        worst = worst.max((fd - dx[i] as f64).abs() / (1.0 + fd.abs()));
    }
    assert!(
        worst < 2e-3,
        "input gradient of {sizes:?}: worst relative error {worst}"
    );
    // backward accumulates: a second call doubles the parameter gradient
    let mut cache2 = net.cache(batch);
    cache2.input_mut().copy_from_slice(&x);
    net.forward(&mut cache2);
    cache2.dout_mut().copy_from_slice(&c);
    let mut g2 = grads.clone();
    net.backward(&mut cache2, Some(&mut g2), None);
    for (a, b) in g2.iter().zip(&grads) {
        assert!((a - 2.0 * b).abs() <= 1e-5 * (1.0 + b.abs()));
    }
}

#[test]
fn linear_layer_matches_finite_differences() {
    // One layer: no ReLU, the network is affine, y = W x + b.
    check_mlp_grads(&[4, 3], 5, 1);
    // a scalar output (V, Q heads) takes the dot-product path instead of the GEMM
    check_mlp_grads(&[6, 1], 5, 8);
}

#[test]
fn linear_layer_forward_is_wx_plus_b() {
    let mut rng = Rng::new(3);
    let net = Mlp::new(&[3, 2], &mut rng);
    let mut cache = net.cache(2);
    let x = [1.0f32, -2.0, 0.5, 0.25, 0.0, -1.0];
    cache.input_mut().copy_from_slice(&x);
    net.forward(&mut cache);
    let p = &net.params; // W column-major 2×3, then b
    for s in 0..2 {
        for r in 0..2 {
            let mut y = p[6 + r];
            for k in 0..3 {
                y += p[k * 2 + r] * x[s * 3 + k];
            }
            assert!((cache.output()[s * 2 + r] - y).abs() < 1e-6);
        }
    }
}

#[test]
fn relu_mlp_matches_finite_differences() {
    check_mlp_grads(&[5, 16, 12, 3], 7, 2);
    check_mlp_grads(&[3, 8, 2], 1, 4);
    // scalar critic head, and a one-unit hidden layer (the m = 1 path with ReLU)
    check_mlp_grads(&[4, 9, 7, 1], 6, 5);
    check_mlp_grads(&[3, 1, 2], 4, 6);
}

#[test]
fn relu_zeroes_negative_preactivations() {
    let mut rng = Rng::new(5);
    let mut net = Mlp::new(&[2, 3, 1], &mut rng);
    // hidden biases: one very negative unit is dead for every input in [-1, 1]²
    net.params[6] = -100.0;
    let mut cache = net.cache(1);
    cache.input_mut().copy_from_slice(&[0.3, -0.7]);
    net.forward(&mut cache);
    cache.dout_mut()[0] = 1.0;
    let mut g = vec![0.0; net.num_params()];
    net.backward(&mut cache, Some(&mut g), None);
    // W0 row 0 (entries 0 and 3 in column-major 3×2) and b0[0] get no gradient
    assert_eq!((g[0], g[3], g[6]), (0.0, 0.0, 0.0));
    // the output weight of the dead unit gets none either (its activation is 0)
    assert_eq!(g[9], 0.0);
}

/// log π from the definition in f64: Gaussian density of u, minus Σ log(1 − tanh² u).
fn logp_reference(mu: f64, log_std: f64, eps: f64) -> f64 {
    let sd = log_std.exp();
    let u = mu + sd * eps;
    let z = (u - mu) / sd;
    let gauss = -0.5 * z * z - log_std - 0.5 * (2.0 * std::f64::consts::PI).ln();
    gauss - (1.0 - u.tanh().powi(2)).ln()
}

#[test]
fn gaussian_head_actions_and_log_prob() {
    let (a_dim, batch) = (3, 4);
    let mut rng = Rng::new(7);
    let mut head = GaussianHead::new(a_dim, batch, -5.0, 2.0);
    head.draw_noise(&mut rng);
    let out = random_vec(&mut rng, 2 * a_dim * batch, 1.2);
    head.forward(&out);
    for b in 0..batch {
        let mut lp = 0.0;
        for j in 0..a_dim {
            let (mu, ls) = (out[b * 6 + j] as f64, out[b * 6 + 3 + j] as f64);
            let e = head.eps[b * a_dim + j] as f64;
            lp += logp_reference(mu, ls, e);
            let a = (mu + ls.exp() * e).tanh();
            assert!((head.action[b * a_dim + j] as f64 - a).abs() < 1e-6);
        }
        assert!(
            (head.logp[b] as f64 - lp).abs() < 1e-4 * (1.0 + lp.abs()),
            "{} vs {lp}",
            head.logp[b]
        );
    }
    // the stable log(1 − tanh²) agrees with the direct formula and stays finite far out
    for u in [-3.0f32, -0.5, 0.0, 0.7, 2.5] {
        let direct = (1.0 - (u as f64).tanh().powi(2)).ln();
        assert!((log1m_tanh2(u) as f64 - direct).abs() < 1e-5);
    }
    assert!(log1m_tanh2(40.0).is_finite() && log1m_tanh2(-40.0).is_finite());
    assert!((log1m_tanh2(40.0) - (2.0 * std::f32::consts::LN_2 - 80.0)).abs() < 1e-3);
}

#[test]
fn gaussian_head_backward_matches_finite_differences() {
    let (a_dim, batch) = (2, 5);
    let mut rng = Rng::new(11);
    let mut head = GaussianHead::new(a_dim, batch, -3.0, 1.0);
    head.draw_noise(&mut rng);
    let mut out = random_vec(&mut rng, 2 * a_dim * batch, 0.8);
    // one log σ above the clamp: its gradient must be zero
    out[a_dim + 1] = 1.5;
    let ca = random_vec(&mut rng, a_dim * batch, 1.0);
    let cl = random_vec(&mut rng, batch, 1.0);
    let loss = |head: &mut GaussianHead, out: &[f32]| {
        head.forward(out);
        weighted(&head.action, &ca) + weighted(&head.logp, &cl)
    };
    loss(&mut head, &out);
    let mut dout = vec![0.0f32; out.len()];
    head.backward(&out, &ca, &cl, &mut dout);
    let h = 1e-3f32;
    for i in 0..out.len() {
        let v = out[i];
        out[i] = v + h;
        let lp = loss(&mut head, &out);
        out[i] = v - h;
        let lm = loss(&mut head, &out);
        out[i] = v;
        let fd = (lp - lm) / (2.0 * h as f64);
        let err = (fd - dout[i] as f64).abs() / (1.0 + fd.abs());
        assert!(err < 3e-3, "output {i}: backward {} vs fd {fd}", dout[i]);
    }
    assert_eq!(dout[a_dim + 1], 0.0);
}

#[test]
fn actor_chain_mlp_plus_head_matches_finite_differences() {
    let (o, a_dim, batch) = (3, 2, 4);
    let mut rng = Rng::new(13);
    let mut net = Mlp::new(&[o, 10, 2 * a_dim], &mut rng);
    let mut head = GaussianHead::new(a_dim, batch, -20.0, 2.0);
    head.draw_noise(&mut rng);
    let x = random_vec(&mut rng, o * batch, 1.0);
    let ca = random_vec(&mut rng, a_dim * batch, 1.0);
    let cl = random_vec(&mut rng, batch, 1.0);
    let mut cache = net.cache(batch);
    let loss = |net: &Mlp, cache: &mut lunar_rl::nn::MlpCache, head: &mut GaussianHead| {
        cache.input_mut().copy_from_slice(&x);
        net.forward(cache);
        head.forward(cache.output());
        weighted(&head.action, &ca) + weighted(&head.logp, &cl)
    };
    loss(&net, &mut cache, &mut head);
    {
        let (out, dout) = cache.output_and_dout();
        head.backward(out, &ca, &cl, dout);
    }
    let mut g = vec![0.0; net.num_params()];
    net.backward(&mut cache, Some(&mut g), None);
    let h = 1e-2f32;
    let mut worst = 0.0f64;
    for i in 0..net.num_params() {
        let p = net.params[i];
        net.params[i] = p + h;
        let lp = loss(&net, &mut cache, &mut head);
        net.params[i] = p - h;
        let lm = loss(&net, &mut cache, &mut head);
        net.params[i] = p;
        let fd = (lp - lm) / (2.0 * h as f64);
        worst = worst.max((fd - g[i] as f64).abs() / (1.0 + fd.abs()));
    }
    assert!(worst < 5e-3, "worst relative error {worst}");
}

#[test]
fn one_adam_step_matches_hand_computation() {
    // PyTorch Adam, lr 0.1, β (0.9, 0.999), ε 1e-8, two steps on p = [1, −2, 0.5].
    let mut p = [1.0f32, -2.0, 0.5];
    let mut opt = Adam::new(3, 0.1);
    let g1 = [0.5f32, -1.0, 0.0];
    opt.step(&mut p, &g1);
    // step 1: m = 0.1 g, v = 0.001 g², m̂ = g, v̂ = g²: p −= 0.1 · g / (|g| + ε) = ±0.1 (0 for g = 0)
    let want1 = [
        1.0 - 0.1 * 0.5 / (0.5 + 1e-8),
        -2.0 + 0.1 * 1.0 / (1.0 + 1e-8),
        0.5,
    ];
    for (a, b) in p.iter().zip(want1) {
        assert!((*a as f64 - b).abs() < 1e-6, "{a} vs {b}");
    }
    let g2 = [0.25f32, 1.0, 2.0];
    opt.step(&mut p, &g2);
    // step 2 by hand, in f64
    let mut want2 = [0.0f64; 3];
    for i in 0..3 {
        let (a, b) = (g1[i] as f64, g2[i] as f64);
        let m = 0.9 * (0.1 * a) + 0.1 * b;
        let v = 0.999 * (0.001 * a * a) + 0.001 * b * b;
        let mhat = m / (1.0 - 0.81);
        let vhat = v / (1.0 - 0.999f64.powi(2));
        want2[i] = want1[i] - 0.1 * mhat / (vhat.sqrt() + 1e-8);
    }
    for (a, b) in p.iter().zip(want2) {
        assert!((*a as f64 - b).abs() < 1e-5, "{a} vs {b}");
    }
    assert_eq!(opt.t, 2);
}

#[test]
fn soft_update_is_polyak_averaging() {
    let mut rng = Rng::new(1);
    let src = Mlp::new(&[2, 3, 1], &mut rng);
    let mut dst = Mlp::new(&[2, 3, 1], &mut rng);
    let before = dst.params.clone();
    dst.soft_update_from(&src, 0.25);
    for ((d, b), s) in dst.params.iter().zip(&before).zip(&src.params) {
        assert!((d - (0.25 * s + 0.75 * b)).abs() < 1e-7);
    }
}

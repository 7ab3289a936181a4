//! [`ObsNorm`]: running mean and variance of the observations (Chan et al.'s parallel
//! merge, f64), and normalisation `clip((x − mean) / √(var + ε), ±clip)`.

/// Added to the variance before the square root.
pub const VAR_EPS: f64 = 1e-8;

/// Running observation statistics of one task.
#[derive(Debug, Clone, PartialEq)]
pub struct ObsNorm {
    /// Off: observations pass through unchanged.
    pub enabled: bool,
    /// Normalised values are clipped to ±this.
    pub clip: f32,
    /// Observations counted.
    pub count: f64,
    /// Per-component mean (obs_dim).
    pub mean: Vec<f64>,
    /// Per-component population variance (obs_dim); 1 before any data.
    pub var: Vec<f64>,
    shift: Vec<f32>,
    scale: Vec<f32>,
}

impl ObsNorm {
    /// Statistics of `dim` components, none counted yet (mean 0, variance 1).
    pub fn new(dim: usize, enabled: bool, clip: f32) -> Self {
        let mut n = Self {
            enabled,
            clip,
            count: 0.0,
            mean: vec![0.0; dim],
            var: vec![1.0; dim],
            shift: vec![0.0; dim],
            scale: vec![1.0; dim],
        };
        n.refresh();
        n
    }

    /// Observation size.
    pub fn dim(&self) -> usize {
        self.mean.len()
    }

    /// Add the `n` observations of `xs` (n × dim, one after another) to the statistics.
    pub fn update(&mut self, xs: &[f32]) {
        let d = self.dim();
        let n = (xs.len() / d) as f64;
        if !self.enabled || n == 0.0 {
            return;
        }
        let tot = self.count + n;
        for j in 0..d {
            let col = xs.iter().skip(j).step_by(d).map(|&x| x as f64);
            let bm = col.clone().sum::<f64>() / n;
            let bv = col.map(|x| (x - bm) * (x - bm)).sum::<f64>() / n;
            let delta = bm - self.mean[j];
            let m2 = self.var[j] * self.count + bv * n + delta * delta * self.count * n / tot;
            self.mean[j] += delta * n / tot;
            self.var[j] = m2 / tot;
        }
        self.count = tot;
        self.refresh();
    }

    /// Set the statistics (from a checkpoint or a policy file).
    pub fn set(&mut self, count: f64, mean: &[f64], var: &[f64]) {
        self.count = count;
        self.mean.copy_from_slice(mean);
        self.var.copy_from_slice(var);
        self.refresh();
    }

    fn refresh(&mut self) {
        for j in 0..self.dim() {
            self.shift[j] = self.mean[j] as f32;
            self.scale[j] = (1.0 / (self.var[j] + VAR_EPS).sqrt()) as f32;
        }
    }

    /// Normalise `xs` (n × dim) into `out` (same size).
    pub fn normalize(&self, xs: &[f32], out: &mut [f32]) {
        if !self.enabled {
            out.copy_from_slice(xs);
            return;
        }
        let d = self.dim();
        for (o, x) in out.chunks_exact_mut(d).zip(xs.chunks_exact(d)) {
            for j in 0..d {
                o[j] = ((x[j] - self.shift[j]) * self.scale[j]).clamp(-self.clip, self.clip);
            }
        }
    }

    /// What normalising subtracts (f32, dim): the mean.
    pub fn shift(&self) -> &[f32] {
        &self.shift
    }

    /// What normalising multiplies by after the shift (f32, dim): 1 / √(var + ε).
    pub fn scale(&self) -> &[f32] {
        &self.scale
    }

    /// Acting-only statistics from a policy file's `shift` and `scale` (the same bytes as
    /// training's, so a loaded policy acts bit for bit as the trained one).
    pub fn from_shift_scale(shift: &[f32], scale: &[f32], enabled: bool, clip: f32) -> Self {
        let mut n = Self::new(shift.len(), enabled, clip);
        n.shift.copy_from_slice(shift);
        n.scale.copy_from_slice(scale);
        n
    }
}

//! [`StanceScale`]: the residual bound's multiplier with a foot on the ground, one for every
//! stage or one per stage.

use serde::{Deserialize, Serialize};

use crate::stage::Stage;

/// `stance_bound_scale` of [`JumpSettings`](crate::JumpSettings): a number (the same in every
/// stage, the TOML `stance_bound_scale = 0.1`) or four, one per stage in the order
/// `[takeoff, flight, landing, recovery]` (`stance_bound_scale = [1, 0, 0, 0]`: the policy acts
/// with its feet down in the push and nowhere else on the ground). Each in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum StanceScale {
    /// One multiplier in every stage.
    All(f64),
    /// One multiplier per stage, [`Stage::index`] order.
    PerStage([f64; 4]),
}

impl StanceScale {
    /// The multiplier in `stage`.
    pub fn in_stage(&self, stage: Stage) -> f64 {
        match self {
            StanceScale::All(k) => *k,
            StanceScale::PerStage(k) => k[stage.index()],
        }
    }

    /// Every stage's multiplier, [`Stage::index`] order.
    pub fn per_stage(&self) -> [f64; 4] {
        Stage::ALL.map(|s| self.in_stage(s))
    }

    /// The first multiplier outside [0, 1] (or not finite), with its TOML key
    /// (`stance_bound_scale` or `stance_bound_scale[k]`).
    pub fn first_invalid(&self) -> Option<(String, f64)> {
        let ok = |v: f64| v.is_finite() && (0.0..=1.0).contains(&v);
        match self {
            StanceScale::All(k) => (!ok(*k)).then(|| ("stance_bound_scale".to_string(), *k)),
            StanceScale::PerStage(k) => k
                .iter()
                .position(|&v| !ok(v))
                .map(|i| (format!("stance_bound_scale[{i}]"), k[i])),
        }
    }
}

impl From<f64> for StanceScale {
    fn from(k: f64) -> Self {
        StanceScale::All(k)
    }
}

impl Default for StanceScale {
    fn default() -> Self {
        StanceScale::All(1.0)
    }
}

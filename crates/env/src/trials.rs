//! Robustness trials of a jump task: N episodes on distinct seeds under one [`Perturbation`]
//! (a random per-step residual, friction, PD gain and contact stiffness changes), each until
//! `jumps` jumps, a fall or the time limit; the episodes' metrics pooled in a [`TrialsReport`].
//!
//! Trial `i` resets with seed `seed + i` and draws its residual noise from the same seed, so
//! a report is reproducible and trials are independent. The residual goes through the task's
//! own action path (`action = u / action_bound`, `u` uniform in `±residual_noise` rad per joint,
//! held over each control step), so what is measured is exactly what a policy's residual does.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::env::{Env, Transition};
use crate::error::EnvError;
use crate::jump::{ACT_DIM, JumpEnv, OBS_DIM};
use crate::metrics::{JumpMetrics, PlatformCheckpoints, Stats};
use crate::settings::JumpSettings;

/// What a trial changes from the task's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Perturbation {
    /// Uniform per-joint residual (rad, ± this), redrawn every control step. Default 0.
    pub residual_noise: f64,
    /// Contact friction coefficient instead of the settings' (`sim.contact.friction`).
    pub friction: Option<f64>,
    /// Every PD gain `kp` multiplied by this (`kd` unchanged). Default 1.
    pub kp_scale: f64,
    /// Contact stiffness (and damping) multiplied by this. Default 1.
    pub stiffness_scale: f64,
}

impl Default for Perturbation {
    fn default() -> Self {
        Self {
            residual_noise: 0.0,
            friction: None,
            kp_scale: 1.0,
            stiffness_scale: 1.0,
        }
    }
}

fn bad(key: &str, value: f64, reason: &str) -> EnvError {
    EnvError::Setting {
        key: key.into(),
        value: value.to_string(),
        reason: reason.into(),
    }
}

impl Perturbation {
    /// Checks every field (errors name it).
    pub fn validate(&self, settings: &JumpSettings) -> Result<(), EnvError> {
        if !(self.residual_noise.is_finite() && self.residual_noise >= 0.0) {
            return Err(bad(
                "residual_noise",
                self.residual_noise,
                "must be finite and >= 0 rad",
            ));
        }
        let stance = settings
            .stance_bound_scale
            .per_stage()
            .into_iter()
            .filter(|&k| k > 0.0)
            .fold(1.0f64, f64::min);
        let stage = settings
            .stage_bound_scale
            .iter()
            .filter(|&&k| k > 0.0)
            .fold(1.0f64, |m, &k| m.min(k));
        let phase = stance * stage;
        let tightest = settings
            .action_bound_scale
            .iter()
            .filter(|&&k| k > 0.0)
            .fold(f64::INFINITY, |m, &k| {
                m.min(k * settings.action_bound * phase)
            });
        if self.residual_noise > 0.0 && self.residual_noise > tightest {
            return Err(bad(
                "residual_noise",
                self.residual_noise,
                &format!(
                    "exceeds the task's smallest joint bound {tightest} rad (action_bound × \
                     action_bound_scale × stance_bound_scale × stage_bound_scale): the residual would be \
                     clipped"
                ),
            ));
        }
        if let Some(mu) = self.friction
            && !(mu.is_finite() && mu >= 0.0)
        {
            return Err(bad("friction", mu, "must be finite and >= 0"));
        }
        for (k, v) in [
            ("kp_scale", self.kp_scale),
            ("stiffness_scale", self.stiffness_scale),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(k, v, "must be finite and > 0"));
            }
        }
        Ok(())
    }

    /// `settings` with this perturbation's physics changes (friction, gains, stiffness).
    pub fn apply(&self, settings: &JumpSettings) -> JumpSettings {
        let mut s = settings.clone();
        if let Some(mu) = self.friction {
            s.sim.contact.friction = mu;
        }
        let a = &mut s.sim.actuation;
        a.kp *= self.kp_scale;
        for g in a.gains.iter_mut() {
            g.kp *= self.kp_scale;
        }
        s.sim.contact.stiffness *= self.stiffness_scale;
        s.sim.contact.damping *= self.stiffness_scale;
        s
    }
}

/// One trial's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialOutcome {
    /// Reset seed.
    pub seed: u64,
    /// Jumps completed.
    pub jumps: usize,
    /// Ended by a fall.
    pub fell: bool,
    /// `jumps` jumps without a fall.
    pub survived: bool,
    /// Episode return under the task's reward.
    pub ret: f64,
    /// Smallest non-foot clearance over the episode (m).
    pub min_clearance: f64,
    /// Episode duration (s).
    pub duration: f64,
    /// The platform task's checkpoints (`None` on the plane).
    #[serde(default)]
    pub checkpoints: Option<PlatformCheckpoints>,
}

/// How many trials of the platform task passed each checkpoint (3M-DRL Table 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct CheckpointCounts {
    /// Trials that landed on the platform.
    pub landed_on_platform: usize,
    /// Trials that jumped off it.
    pub jumped_off: usize,
    /// Trials that kept jumping on the ground after.
    pub kept_jumping: usize,
}

impl CheckpointCounts {
    /// The counts over `trials` (`None` if no trial has checkpoints, i.e. the plane).
    pub fn of(trials: &[TrialOutcome]) -> Option<Self> {
        let cs: Vec<&PlatformCheckpoints> = trials
            .iter()
            .filter_map(|t| t.checkpoints.as_ref())
            .collect();
        (!cs.is_empty()).then(|| Self {
            landed_on_platform: cs.iter().filter(|c| c.landed_on_platform).count(),
            jumped_off: cs.iter().filter(|c| c.jumped_off).count(),
            kept_jumping: cs.iter().filter(|c| c.kept_jumping).count(),
        })
    }
}

/// The pooled report of [`run_trials`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialsReport {
    /// Trials run.
    pub n: usize,
    /// Trials with the required jumps and no fall.
    pub survived: usize,
    /// Jumps required for survival.
    pub jumps_required: usize,
    /// Apex heights of every jump of every trial (m).
    pub apex: Stats,
    /// Distances of every jump of every trial (m).
    pub distance: Stats,
    /// Smallest non-foot clearance over all trials (m).
    pub min_clearance_m: f64,
    /// Platform task: trials that passed each checkpoint (`None` on the plane).
    #[serde(default)]
    pub checkpoints: Option<CheckpointCounts>,
    /// Mean episode return.
    #[serde(rename = "return")]
    pub mean_return: f64,
    /// The perturbation.
    pub perturbation: Perturbation,
    /// Every trial.
    pub trials: Vec<TrialOutcome>,
}

/// Time limit (s) that leaves room for `jumps` jumps of a prior with period `period`: twice
/// the open-loop time, since a touchdown clock may hold each cycle longer.
pub fn time_for_jumps(jumps: usize, period: f64) -> f64 {
    2.0 * (jumps as f64 + 1.0) * period
}

/// One episode of `env` under a residual noise of `noise` rad (zero: the prior alone), until
/// `jumps` jumps, a fall or the time limit; `record` sees the env and the transition after
/// every control step. Returns the metrics and the return.
pub fn noisy_episode(
    env: &mut JumpEnv,
    seed: u64,
    noise: f64,
    jumps: usize,
    record: impl FnMut(&JumpEnv, &Transition),
) -> Result<(JumpMetrics, f64), EnvError> {
    acted_episode(env, seed, noise, jumps, &mut |_, a| a.fill(0.0), record)
}

/// [`noisy_episode`] with a policy: `act` maps each observation to the step's action
/// (normalised, `[-1, 1]` per joint), and the residual noise is added to it.
pub fn acted_episode(
    env: &mut JumpEnv,
    seed: u64,
    noise: f64,
    jumps: usize,
    act: &mut dyn FnMut(&[f32], &mut [f32]),
    mut record: impl FnMut(&JumpEnv, &Transition),
) -> Result<(JumpMetrics, f64), EnvError> {
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(seed, &mut obs)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
    let mut action = [0.0f32; ACT_DIM];
    let mut ret = 0.0;
    loop {
        act(&obs, &mut action);
        if noise > 0.0 {
            // the bounds of this step (they shrink in stance with `stance_bound_scale`)
            let bounds: [f64; ACT_DIM] = std::array::from_fn(|j| env.joint_bound(j));
            for (a, b) in action.iter_mut().zip(bounds) {
                let u = rng.random_range(-noise..=noise);
                // a joint type frozen at the prior (bound 0) takes no residual
                if b > 0.0 {
                    *a += (u / b) as f32;
                }
            }
        }
        let tr = env.step(&action, &mut obs)?;
        ret += tr.reward;
        record(env, &tr);
        if tr.terminated || tr.truncated || env.tracker().jumps().len() >= jumps {
            break;
        }
    }
    Ok((env.metrics(), ret))
}

/// `trials` episodes of the task `settings` under `perturbation`, seeds `seed`, `seed + 1`, …,
/// each until `jumps` jumps (the time limit is raised to [`time_for_jumps`] if shorter).
pub fn run_trials(
    settings: &JumpSettings,
    perturbation: &Perturbation,
    trials: usize,
    jumps: usize,
    seed: u64,
) -> Result<TrialsReport, EnvError> {
    let mut zero = |_: &[f32], a: &mut [f32]| a.fill(0.0);
    run_trials_with(settings, perturbation, trials, jumps, seed, &mut zero)
}

/// [`run_trials`] with a policy `act` (as [`acted_episode`]) instead of the prior alone.
pub fn run_trials_with(
    settings: &JumpSettings,
    perturbation: &Perturbation,
    trials: usize,
    jumps: usize,
    seed: u64,
    act: &mut dyn FnMut(&[f32], &mut [f32]),
) -> Result<TrialsReport, EnvError> {
    perturbation.validate(settings)?;
    if trials == 0 || jumps == 0 {
        return Err(bad(
            "trials",
            trials.min(jumps) as f64,
            "trials and jumps must be > 0",
        ));
    }
    let mut s = perturbation.apply(settings);
    s.time_limit = s
        .time_limit
        .max(time_for_jumps(jumps, s.main_points.period));
    let mut env = JumpEnv::new(s)?;
    let (mut apex, mut distance, mut outcomes) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..trials as u64 {
        let noise = perturbation.residual_noise;
        let (m, ret) = acted_episode(&mut env, seed + i, noise, jumps, act, |_, _| {})?;
        apex.extend(m.jumps.iter().map(|j| j.apex_height));
        distance.extend(m.jumps.iter().map(|j| j.distance));
        outcomes.push(TrialOutcome {
            seed: seed + i,
            jumps: m.jumps.len(),
            fell: m.fell,
            survived: !m.fell && m.jumps.len() >= jumps,
            ret,
            min_clearance: env.min_clearance(),
            duration: m.duration,
            checkpoints: m.checkpoints,
        });
    }
    Ok(TrialsReport {
        n: trials,
        survived: outcomes.iter().filter(|o| o.survived).count(),
        jumps_required: jumps,
        apex: Stats::of(&apex),
        distance: Stats::of(&distance),
        min_clearance_m: outcomes
            .iter()
            .map(|o| o.min_clearance)
            .fold(f64::INFINITY, f64::min),
        checkpoints: CheckpointCounts::of(&outcomes),
        mean_return: outcomes.iter().map(|o| o.ret).sum::<f64>() / trials as f64,
        perturbation: *perturbation,
        trials: outcomes,
    })
}

//! Rewards of the jump tasks: the [`Reward`] trait, 3M-DRL's [`MultistageReward`] (Table 1,
//! eqs. 15–17) and the ablation's [`GenericReward`].
//!
//! # Multistage reward (our reconstruction of Table 1)
//!
//! In each stage (see [`crate::stage`]) the reward is
//!
//! `r = w_core·c_core + w_imp·exp(−α·u_imp) + w_marg·exp(−α·u_marg) + r_fall`
//!
//! with α = 0.3 (the paper's), each `u ≥ 0` a dimensionless error (a physical error divided by
//! its scale in [`TermScales`]), weights per stage from TOML ([`StageWeights`]) and
//! `r_fall = contact_penalty` (−100) in the control period that ends in a fall (more than
//! [`JumpSettings::fall_contacts`](crate::JumpSettings::fall_contacts) non-foot contact points,
//! the rule that terminates the episode). Our addition, off by default:
//! `r_rebound = rebound_penalty` in every recovery-stage control period that ends with no foot
//! on the ground (the robot bouncing back up after a landing, which the jump counter counts as
//! a short jump; see [`RewardSettings::rebound_penalty`]). The core factor `c_core` is the paper's linear
//! takeoff term `(v_z + v_x)/s_v` in takeoff and `exp(−α·u_core)` elsewhere. The paper names
//! the terms per stage and their rank (core / important / marginal) but not every formula;
//! **the formulas below are our reconstruction**:
//!
//! | stage | core | important | marginal |
//! |---|---|---|---|
//! | takeoff | `velocity`: the paper's linear `(v_z + v_x)/s_v` (trunk velocity, world frame; not an exponential: a faster push always earns more) | `attitude`: `(\|roll\| + \|pitch\|)/s_att` | `energy`: mean mechanical power `Σ\|τ·q̇\|`, `P/s_P` |
//! | flight | `height`: shortfall of the trunk height above the surface left below the target apex `H*`, `max(0, H* − (z − z_left))/s_h` | `attitude` | `tracking`: `Σ(q − a_MPTG)²/s_track` (legs follow the prior's retraction) |
//! | landing | `attitude` | `impact`: peak total foot force over the body weight, `max(0, F/(m·g) − 1)/s_F`; **only in periods with a foot on the ground** (0 in the air before touchdown, where there is nothing to cushion) | `energy` |
//! | recovery | `descent`: `\|v_z\|/s_v` (descent speed ≈ 0) | `attitude` | `energy` |
//!
//! The scales ([`TermScales::default`]) keep every term informative over the range a lunar
//! jump spans — 0–3 m/s, 0–2.5 m, landing peaks of 10–40 body weights (a lunar weight is only
//! 20 N) — so that a higher jump earns more in takeoff (linear velocity) and in flight (a
//! longer rise at a smaller height shortfall), and a fall forfeits the −100 and every later
//! period. `rollout` prints each term's mean per stage.
//!
//! Terms of the inactive stages are reported as 0. The per-term breakdown (the weighted
//! contribution of each term) is written to the environment's `info` as `reward/<stage>/<term>`
//! and `reward/contact`.
//!
//! # Generic reward (ablation)
//!
//! `r = w_speed·v_x − w_energy·P` (forward trunk speed, mechanical power): no stages, no
//! contact penalty.

use serde::{Deserialize, Serialize};

use crate::error::EnvError;
use crate::stage::Stage;
use crate::state::{N_JOINTS, RobotState};

/// What a reward sees at the end of one control period.
#[derive(Clone, Copy, Debug)]
pub struct RewardContext<'a> {
    /// The robot at the end of the period.
    pub state: &'a RobotState,
    /// The stage at the end of the period.
    pub stage: Stage,
    /// The prior `a_MPTG(t)` at the end of the period (rad, joint order of [`RobotState::q`]).
    pub prior: &'a [f64; N_JOINTS],
    /// Mean mechanical power over the period, `Σ_j |τ_j·q̇_j|` averaged over the physics
    /// steps (W).
    pub power: f64,
    /// Largest total foot normal force in one physics step of the period (N).
    pub peak_foot_force: f64,
    /// Largest number of non-foot contact points in one physics step of the period.
    pub nontactile_contacts: usize,
    /// The period ended in a fall (a physics step with more than
    /// [`JumpSettings::fall_contacts`](crate::JumpSettings::fall_contacts) non-foot contact
    /// points: the rule that also terminates the episode).
    pub fell: bool,
    /// Height of the surface the current (or last) jump left (m).
    pub ground_left: f64,
    /// Trunk-origin height above the ground when standing in the initial posture (m).
    pub stand_height: f64,
    /// Body weight `m·g` (N).
    pub weight: f64,
    /// Gravity magnitude (m/s²).
    pub gravity: f64,
    /// The period's length over `control_dt`: 1, or less when
    /// [`JumpSettings::stage_control_dt`](crate::JumpSettings::stage_control_dt) shortens
    /// this stage's periods. A reward per period is a rate: the built-in rewards scale their
    /// stage terms (and the rebound penalty) by it, so that a stage with 4× shorter periods
    /// earns what it earned before; the fall penalty is an event, unscaled.
    pub period_scale: f64,
}

/// A reward a user can implement and hand to [`JumpEnv::with_reward`](crate::JumpEnv::with_reward).
///
/// `terms()` fixes the names of the breakdown (each becomes an `info` entry); `compute` writes
/// one value per term into `breakdown` (same order, same length) and returns the total.
pub trait Reward: Send + std::fmt::Debug {
    /// Short name (`multistage`, `generic`).
    fn name(&self) -> &'static str;
    /// Names of the breakdown entries (`info` keys).
    fn terms(&self) -> &'static [&'static str];
    /// The reward of one control period; `breakdown.len() == terms().len()`.
    fn compute(&self, ctx: &RewardContext<'_>, breakdown: &mut [f64]) -> f64;
}

/// Weights of the three ranks of one stage.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StageWeights {
    /// Weight of the core term. Default 0.6.
    pub core: f64,
    /// Weight of the important term. Default 0.3.
    pub important: f64,
    /// Weight of the marginal term. Default 0.1.
    pub marginal: f64,
}

impl StageWeights {
    /// The take-off and flight stages' weights: core 3.0, important 0.3, marginal 0.1. The
    /// jump itself — the take-off speed and the height reached — carries the task: with the
    /// 0.6 core of the other stages a 0.64 m hop earned as much per second as a 0.95 m jump
    /// (standing in landing and recovery pays ≈ 0.5 per step whatever the jump), with 3.0 the
    /// returns rank 1.85 m > 0.95 m > 0.64 m (`tests/reward_ranking.rs`).
    pub fn jumping() -> Self {
        Self {
            core: 3.0,
            important: 0.3,
            marginal: 0.1,
        }
    }
}

impl Default for StageWeights {
    /// 0.6 / 0.3 / 0.1: ranks 2 : 1 : 1/3, each stage's reward in [0, 1] without the penalty.
    fn default() -> Self {
        Self {
            core: 0.6,
            important: 0.3,
            marginal: 0.1,
        }
    }
}

/// Scales that make each error dimensionless (`u = error / scale`; module doc).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TermScales {
    /// Speed (m/s): the takeoff term `(v_z + v_x)/s_v`, recovery descent. Default 1.
    pub velocity: f64,
    /// Height (m): flight height shortfall. Default 0.5 (a 1 m shortfall costs e^−0.6).
    pub height: f64,
    /// Attitude (rad): `|roll| + |pitch|`. Default 0.2.
    pub attitude: f64,
    /// Mechanical power (W). Default 100.
    pub power: f64,
    /// Squared joint tracking error (rad²). Default 0.1.
    pub tracking: f64,
    /// Impact force in body weights above 1. Default 20 (a 20-weight landing costs e^−0.3).
    pub impact: f64,
}

impl Default for TermScales {
    fn default() -> Self {
        Self {
            velocity: 1.0,
            height: 0.5,
            attitude: 0.2,
            power: 100.0,
            tracking: 0.1,
            impact: 20.0,
        }
    }
}

/// Weights of [`GenericReward`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GenericWeights {
    /// Per m/s of forward trunk speed. Default 1.
    pub speed: f64,
    /// Per W of mechanical power (subtracted). Default 0.005.
    pub energy: f64,
}

impl Default for GenericWeights {
    fn default() -> Self {
        Self {
            speed: 1.0,
            energy: 0.005,
        }
    }
}

/// Which reward a task uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum RewardKind {
    /// [`MultistageReward`].
    #[default]
    Multistage,
    /// [`GenericReward`].
    Generic,
}

/// Reward settings (TOML table `[reward]`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RewardSettings {
    /// Which reward. Default `multistage`.
    pub kind: RewardKind,
    /// α of the `exp(−α·u)` terms. Default 0.3 (3M-DRL).
    pub alpha: f64,
    /// Added in the control period that ends in a fall. Default −100 (3M-DRL).
    pub contact_penalty: f64,
    /// Added in every recovery-stage control period that ends with all four feet off the
    /// ground: a rebound after the landing (our addition, not the paper's). Default 0 (off,
    /// and then not written out, so settings files without it read and write as before);
    /// must be finite and ≤ 0.
    #[serde(skip_serializing_if = "is_zero")]
    pub rebound_penalty: f64,
    /// Target apex `H*`: trunk height above the surface left (m). Default 2.0 m (the paper's
    /// learned plane-jump height, Table 2).
    pub target_apex: f64,
    /// Error scales.
    pub scales: TermScales,
    /// Takeoff weights. Default [`StageWeights::jumping`].
    pub takeoff: StageWeights,
    /// Flight weights. Default [`StageWeights::jumping`].
    pub flight: StageWeights,
    /// Landing weights.
    pub landing: StageWeights,
    /// Recovery weights.
    pub recovery: StageWeights,
    /// Weights of the generic reward.
    pub generic: GenericWeights,
}

impl Default for RewardSettings {
    fn default() -> Self {
        Self {
            kind: RewardKind::Multistage,
            alpha: 0.3,
            contact_penalty: -100.0,
            rebound_penalty: 0.0,
            target_apex: 2.0,
            scales: TermScales::default(),
            takeoff: StageWeights::jumping(),
            flight: StageWeights::jumping(),
            landing: StageWeights::default(),
            recovery: StageWeights::default(),
            generic: GenericWeights::default(),
        }
    }
}

/// `serde` skip rule of [`RewardSettings::rebound_penalty`].
fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

fn bad(key: String, value: f64, reason: &str) -> EnvError {
    EnvError::Setting {
        key,
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

impl RewardSettings {
    /// Checks every field; the error names it (`reward.<...>`).
    pub fn validate(&self) -> Result<(), EnvError> {
        if !(self.alpha.is_finite() && self.alpha > 0.0) {
            return Err(bad(
                "reward.alpha".into(),
                self.alpha,
                "must be finite and > 0",
            ));
        }
        if !self.contact_penalty.is_finite() {
            return Err(bad(
                "reward.contact_penalty".into(),
                self.contact_penalty,
                "must be finite",
            ));
        }
        if !(self.rebound_penalty.is_finite() && self.rebound_penalty <= 0.0) {
            return Err(bad(
                "reward.rebound_penalty".into(),
                self.rebound_penalty,
                "must be finite and <= 0 (a penalty)",
            ));
        }
        if !(self.target_apex.is_finite() && self.target_apex > 0.0) {
            return Err(bad(
                "reward.target_apex".into(),
                self.target_apex,
                "must be finite and > 0 m",
            ));
        }
        let s = &self.scales;
        for (k, v) in [
            ("velocity", s.velocity),
            ("height", s.height),
            ("attitude", s.attitude),
            ("power", s.power),
            ("tracking", s.tracking),
            ("impact", s.impact),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(
                    format!("reward.scales.{k}"),
                    v,
                    "must be finite and > 0",
                ));
            }
        }
        for (stage, w) in [
            ("takeoff", &self.takeoff),
            ("flight", &self.flight),
            ("landing", &self.landing),
            ("recovery", &self.recovery),
        ] {
            for (k, v) in [
                ("core", w.core),
                ("important", w.important),
                ("marginal", w.marginal),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(bad(
                        format!("reward.{stage}.{k}"),
                        v,
                        "must be finite and >= 0",
                    ));
                }
            }
        }
        for (k, v) in [
            ("speed", self.generic.speed),
            ("energy", self.generic.energy),
        ] {
            if !v.is_finite() {
                return Err(bad(format!("reward.generic.{k}"), v, "must be finite"));
            }
        }
        Ok(())
    }

    /// The reward these settings describe.
    pub fn build(&self) -> Box<dyn Reward> {
        match self.kind {
            RewardKind::Multistage => Box::new(MultistageReward { settings: *self }),
            RewardKind::Generic => Box::new(GenericReward {
                weights: self.generic,
            }),
        }
    }
}

/// `|roll| + |pitch|` (rad).
fn tilt(s: &RobotState) -> f64 {
    s.rpy[0].abs() + s.rpy[1].abs()
}

/// The multistage reward (module doc; 3M-DRL Table 1 as we reconstruct it).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MultistageReward {
    /// Weights, scales, α, penalty.
    pub settings: RewardSettings,
}

/// Breakdown names of [`MultistageReward`], in [`MultistageReward::errors`] order per stage.
pub const MULTISTAGE_TERMS: [&str; 14] = [
    "reward/takeoff/velocity",
    "reward/takeoff/attitude",
    "reward/takeoff/energy",
    "reward/flight/height",
    "reward/flight/attitude",
    "reward/flight/tracking",
    "reward/landing/attitude",
    "reward/landing/impact",
    "reward/landing/energy",
    "reward/recovery/descent",
    "reward/recovery/attitude",
    "reward/recovery/energy",
    "reward/contact",
    "reward/rebound",
];

/// Index of `reward/contact` in [`MULTISTAGE_TERMS`].
const CONTACT_TERM: usize = 12;
/// Index of `reward/rebound` in [`MULTISTAGE_TERMS`].
const REBOUND_TERM: usize = 13;

impl MultistageReward {
    /// The three factors `(c_core, c_important, c_marginal)` of the context's stage (module
    /// doc): each `exp(−α·u)` except the takeoff core, which is linear.
    pub fn factors(&self, c: &RewardContext<'_>) -> [f64; 3] {
        let st = &self.settings;
        let sc = &st.scales;
        let s = c.state;
        let e = |u: f64| (-st.alpha * u).exp();
        let att = e(tilt(s) / sc.attitude);
        let energy = e(c.power.max(0.0) / sc.power);
        match c.stage {
            Stage::Takeoff => [(s.lin_vel[2] + s.lin_vel[0]) / sc.velocity, att, energy],
            Stage::Flight => {
                let h = s.pos[2] - c.ground_left;
                let track: f64 = (0..N_JOINTS).map(|j| (s.q[j] - c.prior[j]).powi(2)).sum();
                [
                    e((st.target_apex - h).max(0.0) / sc.height),
                    att,
                    e(track / sc.tracking),
                ]
            }
            Stage::Landing => {
                let impact = if s.foot_contact.iter().any(|&f| f) {
                    e((c.peak_foot_force / c.weight - 1.0).max(0.0) / sc.impact)
                } else {
                    0.0
                };
                [att, impact, energy]
            }
            Stage::Recovery => [e(s.lin_vel[2].abs() / sc.velocity), att, energy],
        }
    }
}

impl Reward for MultistageReward {
    fn name(&self) -> &'static str {
        "multistage"
    }

    fn terms(&self) -> &'static [&'static str] {
        &MULTISTAGE_TERMS
    }

    fn compute(&self, c: &RewardContext<'_>, out: &mut [f64]) -> f64 {
        out.fill(0.0);
        let st = &self.settings;
        let w = match c.stage {
            Stage::Takeoff => st.takeoff,
            Stage::Flight => st.flight,
            Stage::Landing => st.landing,
            Stage::Recovery => st.recovery,
        };
        let f = self.factors(c);
        let base = 3 * c.stage.index();
        for (k, wk) in [w.core, w.important, w.marginal].into_iter().enumerate() {
            out[base + k] = c.period_scale * wk * f[k];
        }
        if c.fell {
            out[CONTACT_TERM] = st.contact_penalty;
        }
        if c.stage == Stage::Recovery && !c.state.foot_contact.iter().any(|&f| f) {
            out[REBOUND_TERM] = c.period_scale * st.rebound_penalty;
        }
        out.iter().sum()
    }
}

/// The generic reward of the ablation: forward speed and energy only (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct GenericReward {
    /// Weights.
    pub weights: GenericWeights,
}

/// Breakdown names of [`GenericReward`].
pub const GENERIC_TERMS: [&str; 2] = ["reward/speed", "reward/energy"];

impl Reward for GenericReward {
    fn name(&self) -> &'static str {
        "generic"
    }

    fn terms(&self) -> &'static [&'static str] {
        &GENERIC_TERMS
    }

    fn compute(&self, c: &RewardContext<'_>, out: &mut [f64]) -> f64 {
        out[0] = c.period_scale * self.weights.speed * c.state.lin_vel[0];
        out[1] = -c.period_scale * self.weights.energy * c.power.max(0.0);
        out[0] + out[1]
    }
}

//! Settings of the objective ([`ObjectiveSettings`]) and of the SCP ([`ScpSettings`]): plain
//! data with documented defaults, serde/TOML, and `validate()` naming the first bad field by
//! its TOML path. The algorithms contain no tuning constants of their own.
//!
//! ```toml
//! params = "times_and_positions"
//! [rollout]
//! cycles = 2
//! [weights]
//! apex = 1.0
//! distance = 0.5
//! [scp]
//! min_gap = 0.05
//! ```

use std::path::Path;

use serde::{Deserialize, Serialize};

use lunar_mptg::ClockMode;

use crate::error::OptError;
use crate::gradient_mode::GradientMode;
use crate::params::ParamSet;

fn check(ok: bool, field: &'static str, value: f64, reason: &str) -> Result<(), OptError> {
    if ok {
        Ok(())
    } else {
        Err(OptError::Setting {
            field,
            value: value.to_string(),
            reason: reason.to_string(),
        })
    }
}

fn positive(field: &'static str, value: f64) -> Result<(), OptError> {
    check(
        value.is_finite() && value > 0.0,
        field,
        value,
        "must be finite and > 0",
    )
}

fn non_negative(field: &'static str, value: f64) -> Result<(), OptError> {
    check(
        value.is_finite() && value >= 0.0,
        field,
        value,
        "must be finite and ≥ 0",
    )
}

/// How the open-loop rollout of the objective starts and how long it runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RolloutSettings {
    /// Number `K` of MPTG cycles simulated (≥ 1). Default 5: shorter horizons let the optimiser
    /// trade the jumps after the horizon for a higher first one (measured in the book chapter).
    pub cycles: usize,
    /// Simulated MPTG time (s); `None` (default) means `K·T`. A shorter horizon is for tests.
    pub duration: Option<f64>,
    /// Gap (m) between the lowest foot point and the ground when the robot is placed level in
    /// the MPTG initial posture `a_MPTG(0)`. Default 0.002 m (the jump tasks' spawn clearance).
    pub stand_clearance: f64,
    /// Velocity feed-forward of the prior, as the jump tasks' `velocity_feedforward`: the PD
    /// target becomes `a(t) + (K_d/K_p)·ȧ(t)` with `ȧ` the central difference over one
    /// physics step, so that `τ = K_p(a − q) + K_d(ȧ − q̇)`. Default false (the CLI copies the
    /// task's setting).
    pub velocity_feedforward: bool,
    /// Time (s) the robot settles holding `a_MPTG(0)` before the first cycle (part of the
    /// differentiated rollout: `a_MPTG(0)` depends on θ). Default 0.3 s (the jump tasks').
    pub settle_time: f64,
    /// How the prior's clock runs ([`lunar_mptg::PriorClock`], as the jump tasks' `clock`):
    /// `touchdown` (default, the jump tasks') holds at point 5 while airborne; `open_loop` is
    /// the paper's time-indexed prior.
    pub clock: ClockMode,
    /// A foot touches the ground (for the clock) when its normal force exceeds this (N).
    /// Default 0.5 N (the jump tasks' `stages.contact_force`).
    pub contact_force: f64,
    /// The rollout ends in a fall when more than this many non-foot contact points carry
    /// force in one step (the jump tasks' `fall_contacts`). Default 1.
    pub fall_contacts: usize,
    /// Control period (s) over which a scenario's residual noise is held (the jump tasks'
    /// `control_dt`). Default 0.02 s.
    pub control_dt: f64,
    /// Adjoint gradient ([`crate::Objective::gradient_adjoint`]) memory: keep every `L`-th
    /// state and re-simulate each segment once in the backward pass (`0` or `1`, the default,
    /// keep every state: `8·(nq + nv)` bytes per step, 4.3 MB for the default A1 rollout).
    pub adjoint_checkpoint: usize,
    /// End the rollout at the first touchdown after a flight of at least `min_flight` (a
    /// single-jump objective, `assets/opt/single-jump.toml`). The touchdown step still counts
    /// in the running terms; the end-of-cycle term (4b) is read at the last airborne state
    /// before it, a smooth function of θ (no contact in that step). Default false.
    pub stop_at_touchdown: bool,
    /// Shortest stretch (s) with every foot force at or below `contact_force` that counts as
    /// a flight for `stop_at_touchdown` (the jump tasks' `stages.liftoff_time`). Default 0.1 s.
    pub min_flight: f64,
    /// A flight for `stop_at_touchdown` must also lift the trunk origin this far (m) above
    /// its height at liftoff (a squat faster than free fall unloads the feet while the trunk
    /// sinks: the jump tasks' `MIN_RISE`). Default 0.02 m.
    pub min_rise: f64,
}

impl Default for RolloutSettings {
    fn default() -> Self {
        Self {
            cycles: 5,
            duration: None,
            stand_clearance: 0.002,
            velocity_feedforward: false,
            settle_time: 0.3,
            clock: ClockMode::Touchdown,
            contact_force: 0.5,
            fall_contacts: 1,
            control_dt: 0.02,
            adjoint_checkpoint: 0,
            stop_at_touchdown: false,
            min_flight: 0.1,
            min_rise: 0.02,
        }
    }
}

/// Weights of the objective terms (see [`crate::objective`] for the terms, eq. (1)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Weights {
    /// Reward per metre of (soft) apex height, mean over cycles. Default 1.
    pub apex: f64,
    /// Reward per metre of forward trunk travel per cycle. Default 0.5.
    pub distance: f64,
    /// Penalty on the contact-weighted mean tilt `1 − R_zz` of the trunk. Default 20.
    pub attitude: f64,
    /// Penalty on the mean squared excess of the commanded PD torque over the effort limit.
    /// Default 0.1.
    pub torque: f64,
    /// Penalty on the mean non-foot normal force in units of the robot's weight. Default 100.
    pub non_foot_contact: f64,
    /// Penalty on the end-of-cycle state error (eq. (4b)). Default 5.
    pub terminal: f64,
    /// Penalty on the fraction of the horizon lost to a fall (the rollout stops at a fall, as
    /// the jump tasks terminate; primal only: its derivative is zero). Default 5.
    pub fall: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Self {
            apex: 1.0,
            distance: 0.5,
            attitude: 20.0,
            torque: 0.1,
            non_foot_contact: 100.0,
            terminal: 5.0,
            fall: 5.0,
        }
    }
}

/// Smoothing parameters that replace event detection by smooth functionals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Smoothing {
    /// Sharpness β (1/m) of the log-sum-exp soft maximum of the trunk height (eq. (2)); its
    /// bias over the true maximum is at most `ln(n)/β`. Default 1000 /m (≤ 9 mm for 3000
    /// samples).
    pub apex_sharpness: f64,
    /// Sharpness β_τ (dimensionless) of the soft maximum of the torque ratio `|τ|/τ_max`
    /// (the torque constraint, eq. (5)). Default 20.
    pub torque_sharpness: f64,
    /// Force scale `f₀` (N) of the contact weight `F/(F + f₀)` (eq. (3)). Default 5 N.
    pub contact_force_scale: f64,
    /// Time scale `s_ω` (s) of the trunk angular velocity in eq. (4b). Default 0.1 s.
    pub terminal_angular_scale: f64,
    /// Time scale `s_v` (s/m) of the trunk linear velocity in eq. (4b). Default 1 s/m.
    pub terminal_linear_scale: f64,
}

impl Default for Smoothing {
    fn default() -> Self {
        Self {
            apex_sharpness: 1000.0,
            torque_sharpness: 20.0,
            contact_force_scale: 5.0,
            terminal_angular_scale: 0.1,
            terminal_linear_scale: 1.0,
        }
    }
}

/// The clearance penalty `w_c·(max(0, g − h)/g)²` of eq. (1): `h` is the soft minimum over
/// the rollout of the lowest non-foot probe's gap to the ground
/// ([`lunar_sim::World::nonfoot_gap`]), `g` the goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClearanceSettings {
    /// Goal `g` (m): no penalty while every non-foot probe stays this high. Default 0.03 m
    /// (issue 9's margin).
    pub goal: f64,
    /// Weight `w_c`. Default 2: a probe touching the ground costs as much as 2 m of apex.
    pub weight: f64,
    /// Sharpness β_c (1/m) of the soft minimum; it lies at most `ln(n)/β_c` below the true
    /// minimum over `n` steps. Default 3000 /m (≤ 3.2 mm for 15 000 steps).
    pub sharpness: f64,
}

impl Default for ClearanceSettings {
    fn default() -> Self {
        Self {
            goal: 0.03,
            weight: 2.0,
            sharpness: 3000.0,
        }
    }
}

/// The scenario set of the expected objective ([`crate::scenario`]): scenario `i` draws its
/// perturbations from seed `seed + i` once, so every evaluation sees the same scenarios and
/// noise sequences (common random numbers). Ranges are `[low, high]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobustSettings {
    /// Optimise the mean over the scenarios (the CLI's `--robust`). Default false: one
    /// nominal scenario.
    pub enabled: bool,
    /// Number of scenarios, the nominal one included if `include_nominal`. Default 8.
    pub scenarios: usize,
    /// Seed of scenario 0. Default 0.
    pub seed: u64,
    /// Scenario 0 is the unperturbed task. Default true.
    pub include_nominal: bool,
    /// Contact friction coefficient, uniform in this range. Default [0.6, 1.0].
    pub friction: [f64; 2],
    /// Factor on every PD gain `kp`, uniform. Default [0.85, 1.15].
    pub kp_scale: [f64; 2],
    /// Factor on the contact stiffness and damping, log-uniform. Default [0.5, 2].
    pub stiffness_scale: [f64; 2],
    /// Residual added to every joint target (rad, uniform ± this), redrawn every
    /// `rollout.control_dt` (the trials' `residual_noise`). Default 0.01 rad.
    pub residual_noise: f64,
    /// Joint-angle offsets of the posture held while settling (rad, ± this). Default 0.01.
    pub joint_noise: f64,
    /// Roll and pitch of the trunk at spawn (rad, ± this). Default 0.01.
    pub attitude_noise: f64,
    /// Trunk linear velocity added at the start (m/s, ± this per world axis). Default 0.02.
    pub linear_velocity_noise: f64,
    /// Trunk angular velocity added at the start (rad/s, ± this per trunk axis). Default 0.05.
    pub angular_velocity_noise: f64,
}

impl Default for RobustSettings {
    fn default() -> Self {
        Self {
            enabled: false,
            scenarios: 8,
            seed: 0,
            include_nominal: true,
            friction: [0.6, 1.0],
            kp_scale: [0.85, 1.15],
            stiffness_scale: [0.5, 2.0],
            residual_noise: 0.01,
            joint_noise: 0.01,
            attitude_noise: 0.01,
            linear_velocity_noise: 0.02,
            angular_velocity_noise: 0.05,
        }
    }
}

fn range(field: &'static str, r: [f64; 2], positive_only: bool) -> Result<(), OptError> {
    for v in r {
        check(
            v.is_finite() && (if positive_only { v > 0.0 } else { v >= 0.0 }),
            field,
            v,
            if positive_only {
                "bounds must be finite and > 0"
            } else {
                "bounds must be finite and ≥ 0"
            },
        )?;
    }
    check(
        r[0] <= r[1],
        field,
        r[0],
        "low bound exceeds the high bound",
    )
}

impl RobustSettings {
    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), OptError> {
        check(
            self.scenarios >= 1,
            "robust.scenarios",
            self.scenarios as f64,
            "must be ≥ 1",
        )?;
        range("robust.friction", self.friction, false)?;
        range("robust.kp_scale", self.kp_scale, true)?;
        range("robust.stiffness_scale", self.stiffness_scale, true)?;
        non_negative("robust.residual_noise", self.residual_noise)?;
        non_negative("robust.joint_noise", self.joint_noise)?;
        non_negative("robust.attitude_noise", self.attitude_noise)?;
        non_negative("robust.linear_velocity_noise", self.linear_velocity_noise)?;
        non_negative("robust.angular_velocity_noise", self.angular_velocity_noise)?;
        Ok(())
    }
}

/// Everything that defines `J(θ)` (the simulator settings are passed separately).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct ObjectiveSettings {
    /// Which main-point coordinates are optimised. Default `times`.
    pub params: ParamSet,
    /// The rollout.
    pub rollout: RolloutSettings,
    /// Term weights.
    pub weights: Weights,
    /// Smoothing.
    pub smoothing: Smoothing,
    /// The clearance penalty.
    pub clearance: ClearanceSettings,
    /// The scenario set.
    pub robust: RobustSettings,
}

impl ObjectiveSettings {
    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), OptError> {
        let r = &self.rollout;
        check(
            r.cycles >= 1,
            "rollout.cycles",
            r.cycles as f64,
            "must be ≥ 1",
        )?;
        if let Some(d) = r.duration {
            positive("rollout.duration", d)?;
        }
        non_negative("rollout.stand_clearance", r.stand_clearance)?;
        non_negative("rollout.settle_time", r.settle_time)?;
        non_negative("rollout.contact_force", r.contact_force)?;
        positive("rollout.control_dt", r.control_dt)?;
        positive("rollout.min_flight", r.min_flight)?;
        non_negative("rollout.min_rise", r.min_rise)?;
        let w = &self.weights;
        non_negative("weights.apex", w.apex)?;
        non_negative("weights.distance", w.distance)?;
        non_negative("weights.attitude", w.attitude)?;
        non_negative("weights.torque", w.torque)?;
        non_negative("weights.non_foot_contact", w.non_foot_contact)?;
        non_negative("weights.terminal", w.terminal)?;
        non_negative("weights.fall", w.fall)?;
        let s = &self.smoothing;
        positive("smoothing.apex_sharpness", s.apex_sharpness)?;
        positive("smoothing.torque_sharpness", s.torque_sharpness)?;
        positive("smoothing.contact_force_scale", s.contact_force_scale)?;
        non_negative("smoothing.terminal_angular_scale", s.terminal_angular_scale)?;
        non_negative("smoothing.terminal_linear_scale", s.terminal_linear_scale)?;
        let c = &self.clearance;
        positive("clearance.goal", c.goal)?;
        non_negative("clearance.weight", c.weight)?;
        positive("clearance.sharpness", c.sharpness)?;
        self.robust.validate()
    }
}

/// Sequential convex programming settings (see [`crate::scp`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ScpSettings {
    /// Most SCP iterations (subproblem solves). Default 20.
    pub max_iterations: usize,
    /// Initial trust radius Δ₀ (s, ∞-norm on the scaled step). Default 0.04 s.
    pub trust_radius: f64,
    /// Stop when the radius falls below this (s). Default 1e-4 s.
    pub trust_radius_min: f64,
    /// Largest radius (s). Default 0.2 s.
    pub trust_radius_max: f64,
    /// Radius factor after a rejected or poor step (0 < shrink < 1). Default 0.5.
    pub shrink: f64,
    /// Radius factor after a very good step that reached the boundary (> 1). Default 2.
    pub grow: f64,
    /// Ratio ρ below which the radius shrinks. Default 0.25.
    pub shrink_below: f64,
    /// Ratio ρ above which the radius may grow. Default 0.75.
    pub grow_above: f64,
    /// A step is accepted only if the merit decreases and ρ ≥ this (≥ 0). Default 0: any
    /// actual decrease is accepted (the radius still shrinks when ρ < `shrink_below`).
    pub accept_ratio: f64,
    /// Stop when the predicted merit decrease is below this. Default 1e-6.
    pub tol_predicted: f64,
    /// Minimum gap (s) between consecutive main-point times, cyclically (the last point must
    /// also stay `min_gap` before `T`). Default 0.05 s.
    pub min_gap: f64,
    /// Metres of x/z change allowed per second of trust radius. Default 0.25 m/s (Δ = 0.04 s →
    /// 1 cm).
    pub position_scale: f64,
    /// Upper bound on the soft maximum of the commanded PD torque ratio `|τ_cmd|/τ_max` over
    /// the rollout (linearised each iteration). Default 1: the PD law never asks for more than
    /// the effort limit (soft maximum, so a little below the hard bound).
    pub torque_ratio_limit: f64,
    /// Margin (m) kept inside the knee-limit foot-distance range by the linearised
    /// leg-extension rows of the main points (x, z optimised only). Default 0.01 m (the
    /// spline overshoots the points a little between knots).
    pub reach_margin: f64,
    /// Margin (rad) from the thigh and knee limits for the linearised joint-limit rows at the
    /// spline's angle extrema (a sample already closer keeps its distance). Default 0.01 rad.
    pub limit_margin: f64,
    /// Only extrema within this distance (rad) of a limit get a row. Default 0.2 rad.
    pub limit_activation: f64,
    /// Exact-penalty weight μ on the torque-constraint violation in the merit function.
    /// Default 10.
    pub constraint_penalty: f64,
    /// Proximal weight (per s²) of the subproblem's quadratic term `½ρ‖d/scale‖²`. Default 1.
    pub proximal_weight: f64,
    /// Clarabel's iteration limit per subproblem. Default 200.
    pub solver_max_iterations: u32,
    /// How `∂J/∂θ` and `∂g_τ/∂θ` are computed. Default `adjoint`, the fastest at K = 5: 7.7× /
    /// 7.5× a primal rollout for 6 / 18 parameters against 12.1× / 34.7× for `dual` and 12.8× /
    /// 36.0× for `fd` (`examples/gradient_cost.rs`, `results/gradient_cost.md`).
    pub gradient: GradientMode,
    /// Central-difference step (θ units: s, m) of `gradient = "fd"`. Default 1e-7.
    pub fd_step: f64,
}

impl Default for ScpSettings {
    fn default() -> Self {
        Self {
            max_iterations: 20,
            trust_radius: 0.04,
            trust_radius_min: 1e-4,
            trust_radius_max: 0.2,
            shrink: 0.5,
            grow: 2.0,
            shrink_below: 0.25,
            grow_above: 0.75,
            accept_ratio: 0.0,
            tol_predicted: 1e-6,
            min_gap: 0.05,
            position_scale: 0.25,
            torque_ratio_limit: 1.0,
            reach_margin: 0.01,
            limit_margin: 0.01,
            limit_activation: 0.2,
            constraint_penalty: 10.0,
            proximal_weight: 1.0,
            solver_max_iterations: 200,
            gradient: GradientMode::Adjoint,
            fd_step: 1e-7,
        }
    }
}

impl ScpSettings {
    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), OptError> {
        positive("scp.trust_radius", self.trust_radius)?;
        positive("scp.trust_radius_min", self.trust_radius_min)?;
        positive("scp.trust_radius_max", self.trust_radius_max)?;
        check(
            self.trust_radius_min <= self.trust_radius
                && self.trust_radius <= self.trust_radius_max,
            "scp.trust_radius",
            self.trust_radius,
            "must lie in [trust_radius_min, trust_radius_max]",
        )?;
        check(
            self.shrink > 0.0 && self.shrink < 1.0,
            "scp.shrink",
            self.shrink,
            "must be in (0, 1)",
        )?;
        check(
            self.grow.is_finite() && self.grow > 1.0,
            "scp.grow",
            self.grow,
            "must be > 1",
        )?;
        check(
            (0.0..=1.0).contains(&self.shrink_below),
            "scp.shrink_below",
            self.shrink_below,
            "must be in [0, 1]",
        )?;
        check(
            self.grow_above.is_finite() && self.grow_above >= self.shrink_below,
            "scp.grow_above",
            self.grow_above,
            "must be finite and ≥ shrink_below",
        )?;
        check(
            (0.0..1.0).contains(&self.accept_ratio),
            "scp.accept_ratio",
            self.accept_ratio,
            "must be in [0, 1)",
        )?;
        non_negative("scp.tol_predicted", self.tol_predicted)?;
        positive("scp.min_gap", self.min_gap)?;
        positive("scp.position_scale", self.position_scale)?;
        positive("scp.torque_ratio_limit", self.torque_ratio_limit)?;
        non_negative("scp.reach_margin", self.reach_margin)?;
        non_negative("scp.limit_margin", self.limit_margin)?;
        check(
            self.limit_activation.is_finite() && self.limit_activation > self.limit_margin,
            "scp.limit_activation",
            self.limit_activation,
            "must be finite and > limit_margin",
        )?;
        positive("scp.constraint_penalty", self.constraint_penalty)?;
        non_negative("scp.proximal_weight", self.proximal_weight)?;
        positive("scp.fd_step", self.fd_step)?;
        check(
            self.solver_max_iterations >= 1,
            "scp.solver_max_iterations",
            self.solver_max_iterations as f64,
            "must be ≥ 1",
        )?;
        Ok(())
    }

    /// Feasibility of the timing constraints for period `period` (s): six points with five
    /// inner gaps and the closing gap before `T` need `6·min_gap ≤ T`.
    pub fn check_feasible(&self, period: f64) -> Result<(), OptError> {
        let n = lunar_mptg::N_MAIN_POINTS as f64;
        if n * self.min_gap > period || !period.is_finite() {
            return Err(OptError::Infeasible(format!(
                "scp.min_gap = {} s × {n} main points = {} s exceeds the period T = {period} s: \
                 no strictly ordered timing fits",
                self.min_gap,
                n * self.min_gap
            )));
        }
        Ok(())
    }
}

/// The optimiser's TOML file: objective settings at the top level plus a `[scp]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct OptimizeConfig {
    /// Which main-point coordinates are optimised.
    pub params: ParamSet,
    /// The rollout.
    pub rollout: RolloutSettings,
    /// Term weights.
    pub weights: Weights,
    /// Smoothing.
    pub smoothing: Smoothing,
    /// The clearance penalty.
    pub clearance: ClearanceSettings,
    /// The scenario set.
    pub robust: RobustSettings,
    /// SCP settings.
    pub scp: ScpSettings,
}

impl OptimizeConfig {
    /// Parses TOML text (`origin` names it in errors) and validates it.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, OptError> {
        let c: Self = toml::from_str(text).map_err(|e| OptError::Toml {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        c.objective().validate()?;
        c.scp.validate()?;
        Ok(c)
    }

    /// Reads and parses a TOML file.
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<Self, OptError> {
        let path = path.as_ref();
        let origin = format!("`{}`", path.display());
        let text = std::fs::read_to_string(path).map_err(|e| OptError::Toml {
            origin: origin.clone(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text, &origin)
    }

    /// The objective part.
    pub fn objective(&self) -> ObjectiveSettings {
        ObjectiveSettings {
            params: self.params,
            rollout: self.rollout.clone(),
            weights: self.weights.clone(),
            smoothing: self.smoothing.clone(),
            clearance: self.clearance.clone(),
            robust: self.robust.clone(),
        }
    }
}

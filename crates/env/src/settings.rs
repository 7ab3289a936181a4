//! Settings of the jump tasks ([`JumpSettings`], TOML, `validate()`).
//!
//! Every field has a default; a TOML file only lists what it changes, at any depth: it is
//! merged key by key onto the defaults of the task it names ([`JumpSettings::for_task`]; the
//! platform task has its own main points). A `[sim.contact]` table with one key keeps every
//! other simulator field at the jump task's value, not at `SimSettings::default()`; arrays are
//! replaced whole. Unknown keys are rejected. Example
//! (the platform task, 0.8 m ahead, generic reward):
//!
//! ```toml
//! task = "platform"
//! control_dt = 0.02
//! action_bound = 0.3
//! [platform]
//! distance = 0.8
//! [reward]
//! kind = "generic"
//! ```

use std::path::Path;

use lunar_mptg::{ClockMode, MainPoints};
use lunar_sim::{ActuationSettings, BoxSpec, JointGains, SimSettings};
use serde::{Deserialize, Serialize};

use crate::error::EnvError;
use crate::randomiser::RandomisationSettings;
use crate::reward::RewardSettings;
use crate::stage::StageSettings;
use crate::stance_scale::StanceScale;

/// The two jumping tasks of 3M-DRL.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Task {
    /// Continuous periodic jumping on flat ground.
    #[default]
    Plane,
    /// Jump onto a box ahead, off it again, and keep jumping on the ground (Table 3).
    Platform,
}

impl Task {
    /// `plane` or `platform`.
    pub fn name(self) -> &'static str {
        match self {
            Task::Plane => "plane",
            Task::Platform => "platform",
        }
    }
}

/// The platform of the `platform` task: an axis-aligned box on the ground, centred on y = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlatformSettings {
    /// Horizontal distance (m) from the trunk's start position to the platform's near edge
    /// (along +x). Default 0.8 m.
    pub distance: f64,
    /// Extent along x (m). Default 1 m (the paper's 1 m box).
    pub length: f64,
    /// Extent along y (m). Default 1 m.
    pub width: f64,
    /// Height (m). Default 1 m.
    pub height: f64,
    /// A surface within this (m) of the top counts as the platform, within it of 0 as the
    /// ground (checkpoints). Default 0.05 m.
    pub tolerance: f64,
    /// Ground jumps after jumping off that make the "kept jumping" checkpoint. Default 2.
    pub ground_jumps_after: usize,
}

impl Default for PlatformSettings {
    fn default() -> Self {
        Self {
            distance: 0.8,
            length: 1.0,
            width: 1.0,
            height: 1.0,
            tolerance: 0.05,
            ground_jumps_after: 2,
        }
    }
}

impl PlatformSettings {
    /// The box, for a trunk starting at x = `x0`.
    pub fn box_spec(&self, x0: f64) -> BoxSpec {
        BoxSpec::platform(
            x0 + self.distance + 0.5 * self.length,
            0.0,
            self.length,
            self.width,
            self.height,
        )
    }
}

/// How episodes start (TOML table `[reset]`): every draw comes from the episode's seed, so
/// seeds S, S+1, … are distinct, reproducible trials.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ResetSettings {
    /// Uniform joint-angle offsets (rad, ± this) of the posture held while settling. Default 0.
    pub joint_noise: f64,
    /// Uniform roll and pitch (rad, ± this) of the trunk when it is spawned, before settling.
    /// Default 0.
    pub attitude_noise: f64,
    /// Uniform trunk linear velocity (m/s, ± this per world axis) added when the episode
    /// starts (after settling). Default 0.
    pub linear_velocity_noise: f64,
    /// Uniform trunk angular velocity (rad/s, ± this per trunk axis) added when the episode
    /// starts. Default 0.
    pub angular_velocity_noise: f64,
    /// The prior's clock starts at a uniform time in `[T − window, T)` (s), i.e. somewhere in
    /// the standing end of the recovery segment, so episodes start at different phases. Must
    /// stay within the standing segment: `window ≤ T − t₆`. Default 0 (start at τ = 0).
    pub phase_window: f64,
}

impl Default for ResetSettings {
    fn default() -> Self {
        Self {
            joint_noise: 0.0,
            attitude_noise: 0.0,
            linear_velocity_noise: 0.0,
            angular_velocity_noise: 0.0,
            phase_window: 0.0,
        }
    }
}

impl ResetSettings {
    /// Whether any draw is random.
    pub fn is_random(&self) -> bool {
        *self != Self::default()
    }
}

/// How a policy action becomes PD targets (3M-DRL eq. 8 or the ablation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ActionMode {
    /// `target = a_MPTG(t) + action_bound · action` (eq. 8: the policy learns a residual).
    #[default]
    Residual,
    /// No MPTG (the ablation): `target = mid + half · action`, the action mapped linearly
    /// onto each joint's URDF range `[lower, upper]` (`mid`, `half` its centre and half-width).
    NoMptg,
}

/// Everything that defines a jump task (TOML; see the module doc).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct JumpSettings {
    /// Which task. Default `plane`.
    pub task: Task,
    /// Control period (s): one `step` holds the action this long. Default 0.02 s (50 Hz).
    /// Must be a whole number of physics steps (`sim.dt`, default 1 ms).
    pub control_dt: f64,
    /// Residual bound (rad): action 1 adds this much to the MPTG target. Default 0.3 rad.
    pub action_bound: f64,
    /// The bound of each joint type, hip (ab/adduction), thigh, knee, as a multiple of
    /// `action_bound` (each in [0, 1]; 0 freezes that joint type at the prior). Default
    /// `[1, 1, 1]`. The prior tolerates per-step residuals on its thighs far better than on its
    /// hips (example `residual_joints`).
    pub action_bound_scale: [f64; 3],
    /// Multiplies every joint's residual bound during a control step that starts with a foot
    /// on the ground (stance: squat, push, landing, recovery); steps that start with every
    /// foot in the air keep the full bound. In [0, 1]; default 1 (one bound throughout, the
    /// paper's). The prior tolerates a per-step residual of ±0.05 rad in flight but only a
    /// few mrad in stance (example `residual_phases`), so a small value lets a policy explore
    /// and act in the air without breaking the push and the landing. One number for every
    /// stage, or four (`[takeoff, flight, landing, recovery]`, [`StanceScale`]): `[1, 0, 0, 0]`
    /// keeps the feet-down residual in the push and nowhere else.
    pub stance_bound_scale: StanceScale,
    /// Multiplies every joint's residual bound during a control step that starts in each
    /// stage: `[takeoff, flight, landing, recovery]` ([`crate::Stage::index`]), on top of
    /// `stance_bound_scale`. Each in [0, 1]; default `[1, 1, 1, 1]`. `[1, 0, 0, 0]` lets a
    /// policy shape the push alone; `[0, 1, 1, 0]` the airborne phase alone.
    pub stage_bound_scale: [f64; 4],
    /// Control period (s) of a step that starts in each stage, `[takeoff, flight, landing,
    /// recovery]`, each a whole multiple of `sim.dt`; unset (the default), every step lasts
    /// `control_dt`. `[0.005, 0.02, 0.02, 0.02]` lets a policy act at 200 Hz in the push
    /// (about 80 ms: four 20-ms steps) and at 50 Hz elsewhere. The stage reward of a period
    /// is scaled by its length over `control_dt` ([`crate::RewardContext::period_scale`]),
    /// so a shorter period does not weigh its stage more.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage_control_dt: Option<[f64; 4]>,
    /// Per stage `[takeoff, flight, landing, recovery]`: hold the residual of the first control
    /// step of each such stage until the stage ends (one decision per stage, PMTG-style: the
    /// policy's later actions in that stage have no effect). `[true, false, false, false]`
    /// lets a policy set one offset of the push per jump, from the state where the takeoff
    /// stage starts. Default all false (not written when all false).
    #[serde(skip_serializing_if = "none_held")]
    pub hold_residual_in_stage: [bool; 4],
    /// Joint target offsets (rad, joint order FR, FL, RR, RL × (hip, thigh, knee)) added to the
    /// prior while the stage is takeoff: an open-loop part of the prior that may differ per leg
    /// (MPTG's main points move all legs alike). `JumpEnv::prior` includes it. Residual mode
    /// only. Default zeros (not written when all zero). Example `push_authority` measures what
    /// such an offset does to the flight.
    #[serde(skip_serializing_if = "all_zero")]
    pub takeoff_offset: [f64; 12],
    /// Eq. 8 residual or the no-MPTG ablation. Default `residual`.
    pub action_mode: ActionMode,
    /// PD tracking with velocity feedforward: the simulator's PD is `τ = Kp·(q* − q) − Kd·q̇`
    /// (zero target velocity), so the target passed to it is `q* + (Kd/Kp)·q̇*`, which makes it
    /// `τ = Kp·(q* − q) + Kd·(q̇* − q̇)` with `q̇*` the prior's velocity (central difference over
    /// one physics step). Without it the damping alone lags the 0.15 s MPTG push by
    /// `Kd·q̇/Kp ≈ 0.16 rad`. Residual mode only. Default true.
    pub velocity_feedforward: bool,
    /// How the prior's clock runs: `open_loop` (the paper's time-indexed MPTG) or
    /// `touchdown` (held at the pre-landing point until a foot touches down; see
    /// [`lunar_mptg::PriorClock`]). Default `touchdown`.
    pub clock: ClockMode,
    /// Episode time limit (s) → `truncated`. Default 20 s.
    pub time_limit: f64,
    /// A physics step with more than this many non-foot contact points is a fall: the episode
    /// is `terminated` and that control period earns `reward.contact_penalty` (3M-DRL: "more
    /// than one non-foot contact point", for both). Default 1.
    pub fall_contacts: usize,
    /// Leave out of that count (and of the reward's non-foot contacts) the points whose probe
    /// lies inside a foot sphere of its link: the A1's calf box ends inside the foot sphere
    /// (its corners 11 mm from the centre, r = 20 mm), so it meets the ground once that foot
    /// sinks about 9 mm, as every landing does in MuJoCo's soft default contact or in ours
    /// with a contact stiffness below about 0.3× (results/transfer/fall-rule/). Default false
    /// (3M-DRL's count; not written when false).
    #[serde(skip_serializing_if = "is_false")]
    pub fall_ignores_feet_interior: bool,
    /// Before t = 0 the robot stands on the MPTG initial posture for this long (s) so that the
    /// episode starts at rest on the ground. Default 0.3 s.
    pub settle_time: f64,
    /// The feet start this far (m) above the ground before settling. Default 2 mm.
    pub spawn_clearance: f64,
    /// Reset noise and start phase.
    pub reset: ResetSettings,
    /// The MPTG main points (TOML table `[main_points]`, the format of `assets/mptg/`).
    /// Default [`MainPoints::default_a1`]; the platform task's default (see
    /// [`JumpSettings::for_task`]) [`MainPoints::platform_a1`].
    pub main_points: MainPoints,
    /// Stage machine thresholds.
    pub stages: StageSettings,
    /// Platform (used by the `platform` task only).
    pub platform: PlatformSettings,
    /// Reward and its weights.
    pub reward: RewardSettings,
    /// Per-episode environment randomisation (contact, friction, a pitch kick per flight,
    /// observation delay; [`crate::randomiser`]). Default off.
    pub randomisation: RandomisationSettings,
    /// The simulator: lunar gravity, 1 ms step, contact, PD gains ([`JumpSettings::default`]
    /// sets the jump gains, see [`jump_actuation`]). The terrain is built by the task (the
    /// platform box is added for `platform`).
    pub sim: SimSettings,
}

/// Proportional gain of the jump tasks (N·m/rad), every joint. Tuned together with the default
/// main points (`examples/tune_mptg.rs`, book chapter "Jumping with MPTG").
pub const JUMP_KP: f64 = 105.0;
/// Derivative gain of the jump tasks (N·m·s/rad), every joint: about three times the drop
/// protocol's, which damps the lunar landings (with velocity feedforward it does not slow the
/// push, see [`JumpSettings::velocity_feedforward`]).
pub const JUMP_KD: f64 = 6.0;

/// The actuation of the jump tasks: [`JUMP_KP`]/[`JUMP_KD`] on every joint, the rest as
/// [`ActuationSettings::default`].
pub fn jump_actuation() -> ActuationSettings {
    ActuationSettings {
        kp: JUMP_KP,
        kd: JUMP_KD,
        gains: vec![JointGains {
            joint: "*_hip_joint".into(),
            kp: JUMP_KP,
            kd: JUMP_KD,
        }],
        ..ActuationSettings::default()
    }
}

impl Default for JumpSettings {
    fn default() -> Self {
        Self {
            task: Task::Plane,
            control_dt: 0.02,
            action_bound: 0.3,
            action_bound_scale: [1.0; 3],
            stance_bound_scale: StanceScale::All(1.0),
            stage_bound_scale: [1.0; 4],
            stage_control_dt: None,
            hold_residual_in_stage: [false; 4],
            takeoff_offset: [0.0; 12],
            action_mode: ActionMode::Residual,
            velocity_feedforward: true,
            clock: ClockMode::Touchdown,
            time_limit: 20.0,
            fall_contacts: 1,
            fall_ignores_feet_interior: false,
            settle_time: 0.3,
            spawn_clearance: 2e-3,
            reset: ResetSettings::default(),
            main_points: MainPoints::default_a1(),
            stages: StageSettings::default(),
            platform: PlatformSettings::default(),
            reward: RewardSettings::default(),
            randomisation: RandomisationSettings::default(),
            sim: SimSettings {
                actuation: jump_actuation(),
                ..SimSettings::default()
            },
        }
    }
}

/// `takeoff_offset` is left out of a written file when it is all zero.
fn all_zero(x: &[f64; 12]) -> bool {
    x.iter().all(|&v| v == 0.0)
}

/// A false flag is left out of a written file.
fn is_false(x: &bool) -> bool {
    !*x
}

/// `hold_residual_in_stage` is left out of a written file when no stage holds.
fn none_held(hold: &[bool; 4]) -> bool {
    !hold.iter().any(|&h| h)
}

fn bad(key: &str, value: impl std::fmt::Display, reason: &str) -> EnvError {
    EnvError::Setting {
        key: key.to_string(),
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

/// The 1-based line of `text` that assigns the key an "unknown field `key`" message names
/// (the merged table has lost the positions of the user's text).
fn key_line(text: &str, message: &str) -> Option<usize> {
    let key = message.split("unknown field `").nth(1)?.split('`').next()?;
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
        .map(|i| i + 1)
}

/// `text` as a TOML table; errors name `origin`.
fn parse_table(text: &str, origin: &str) -> Result<toml::Table, EnvError> {
    toml::from_str(text).map_err(|e| EnvError::Parse {
        origin: origin.to_string(),
        message: e.to_string(),
    })
}

/// A parse error of the merged table with the line of `text` that caused it.
fn with_line(text: &str, e: EnvError) -> EnvError {
    match e {
        EnvError::Parse { origin, message } => {
            let at = key_line(text, &message)
                .map(|n| format!(" (at line {n})"))
                .unwrap_or_default();
            EnvError::Parse {
                origin,
                message: format!("{message}{at}"),
            }
        }
        other => other,
    }
}

/// Merges `top` onto `base` key by key: tables recursively, every other value (arrays too)
/// replaced.
pub fn merge_tables(base: &mut toml::Table, top: &toml::Table) {
    for (k, v) in top {
        match (base.get_mut(k), v) {
            (Some(toml::Value::Table(b)), toml::Value::Table(t)) => merge_tables(b, t),
            _ => {
                base.insert(k.clone(), v.clone());
            }
        }
    }
}

/// Physics steps per control period, if `control_dt` is a whole multiple of `dt`.
pub(crate) fn substeps(control_dt: f64, dt: f64) -> Option<usize> {
    let n = (control_dt / dt).round();
    ((n >= 1.0) && ((n * dt - control_dt).abs() <= 1e-9 * control_dt.max(dt))).then_some(n as usize)
}

impl JumpSettings {
    /// The defaults for `task`: [`JumpSettings::default`] with the task's own main points
    /// ([`MainPoints::default_a1`] for `plane`, [`MainPoints::platform_a1`] for `platform`,
    /// a shorter, more vertical jump that lands in the platform's middle).
    pub fn for_task(task: Task) -> Self {
        let main_points = match task {
            Task::Plane => MainPoints::default_a1(),
            Task::Platform => MainPoints::platform_a1(),
        };
        Self {
            task,
            main_points,
            ..Self::default()
        }
    }

    /// Parses TOML, merged key by key onto the defaults of the task it names
    /// ([`JumpSettings::for_task`]; module doc), and validates; `origin` names the source.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, EnvError> {
        let table = parse_table(text, origin)?;
        Self::from_toml_table(&table, origin).map_err(|e| with_line(text, e))
    }

    /// [`JumpSettings::from_toml_str`] onto the defaults of `task` whatever the text names
    /// (its `task` key, if any, is replaced by `task`).
    pub fn from_toml_str_for(text: &str, task: Task, origin: &str) -> Result<Self, EnvError> {
        let table = parse_table(text, origin)?;
        Self::from_toml_table_for(&table, task, origin).map_err(|e| with_line(text, e))
    }

    /// The settings a parsed TOML table describes, merged key by key onto the defaults of the
    /// task its `task` key names (`plane` without one; [`JumpSettings::for_task`], module doc),
    /// validated; `origin` names the source (e.g. a training config's `[env]`).
    pub fn from_toml_table(table: &toml::Table, origin: &str) -> Result<Self, EnvError> {
        let task = match table.get("task") {
            Some(v) => v.clone().try_into::<Task>().map_err(|e| EnvError::Parse {
                origin: origin.to_string(),
                message: format!("invalid `task`: {e}"),
            })?,
            None => Task::default(),
        };
        Self::merged(Self::for_task(task), table, origin)
    }

    /// The table merged onto the defaults of `task` ([`JumpSettings::for_task`]), its `task`
    /// key (if any) replaced by `task`, validated: one task's settings from a table shared by
    /// several tasks (a training config's `[env]`).
    pub fn from_toml_table_for(
        table: &toml::Table,
        task: Task,
        origin: &str,
    ) -> Result<Self, EnvError> {
        let mut table = table.clone();
        table.insert("task".into(), toml::Value::String(task.name().into()));
        Self::merged(Self::for_task(task), &table, origin)
    }

    /// `table` merged key by key onto `base`, validated.
    fn merged(base: Self, table: &toml::Table, origin: &str) -> Result<Self, EnvError> {
        let parse = |message: String| EnvError::Parse {
            origin: origin.to_string(),
            message,
        };
        let mut merged = toml::Table::try_from(base).map_err(|e| parse(e.to_string()))?;
        merge_tables(&mut merged, table);
        let s: Self = merged.try_into().map_err(|e| parse(e.to_string()))?;
        s.validate()?;
        Ok(s)
    }

    /// Reads a TOML file (see [`JumpSettings::from_toml_str`]); errors name the file.
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<Self, EnvError> {
        let path = path.as_ref();
        let origin = format!("`{}`", path.display());
        let text = std::fs::read_to_string(path).map_err(|e| EnvError::Parse {
            origin: origin.clone(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text, &origin)
    }

    /// The TOML form.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Checks every field; the error names the first bad one by its TOML path.
    pub fn validate(&self) -> Result<(), EnvError> {
        let fin_pos = |x: f64| x.is_finite() && x > 0.0;
        self.sim
            .validate()
            .map_err(|e| EnvError::Sim(format!("[sim] {e}")))?;
        if !fin_pos(self.control_dt) {
            return Err(bad(
                "control_dt",
                self.control_dt,
                "must be finite and > 0 s",
            ));
        }
        if substeps(self.control_dt, self.sim.dt).is_none() {
            return Err(bad(
                "control_dt",
                self.control_dt,
                "must be a whole multiple (≥ 1) of sim.dt",
            ));
        }
        if !(self.action_bound.is_finite() && self.action_bound >= 0.0) {
            return Err(bad(
                "action_bound",
                self.action_bound,
                "must be finite and >= 0 rad",
            ));
        }
        if let Some(k) = self
            .action_bound_scale
            .iter()
            .position(|x| !(x.is_finite() && (0.0..=1.0).contains(x)))
        {
            return Err(bad(
                &format!("action_bound_scale[{k}]"),
                self.action_bound_scale[k],
                "must be in [0, 1] (hip, thigh, knee multiples of action_bound)",
            ));
        }
        if let Some((key, v)) = self.stance_bound_scale.first_invalid() {
            return Err(bad(
                &key,
                v,
                "must be in [0, 1] (a multiple of the residual bound in stance)",
            ));
        }
        if let Some(k) = self.takeoff_offset.iter().position(|v| !v.is_finite()) {
            return Err(bad(
                &format!("takeoff_offset[{k}]"),
                self.takeoff_offset[k],
                "must be finite (rad)",
            ));
        }
        if self.action_mode != ActionMode::Residual && !all_zero(&self.takeoff_offset) {
            return Err(bad(
                "takeoff_offset",
                format!("{:?}", self.takeoff_offset),
                "is a part of the prior: residual action_mode only",
            ));
        }
        for (k, &v) in self.stage_control_dt.iter().flatten().enumerate() {
            if !fin_pos(v) || substeps(v, self.sim.dt).is_none() {
                return Err(bad(
                    &format!("stage_control_dt[{k}]"),
                    v,
                    "must be > 0 s and a whole multiple (≥ 1) of sim.dt (takeoff, flight, \
                     landing, recovery control periods)",
                ));
            }
        }
        for (k, &v) in self.stage_bound_scale.iter().enumerate() {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return Err(bad(
                    &format!("stage_bound_scale[{k}]"),
                    v,
                    "must be in [0, 1] (takeoff, flight, landing, recovery multiples of the bound)",
                ));
            }
        }
        if !fin_pos(self.time_limit) {
            return Err(bad(
                "time_limit",
                self.time_limit,
                "must be finite and > 0 s",
            ));
        }
        if !(self.settle_time.is_finite() && self.settle_time >= 0.0) {
            return Err(bad(
                "settle_time",
                self.settle_time,
                "must be finite and >= 0 s",
            ));
        }
        if !(self.spawn_clearance.is_finite() && self.spawn_clearance >= 0.0) {
            return Err(bad(
                "spawn_clearance",
                self.spawn_clearance,
                "must be finite and >= 0 m",
            ));
        }
        self.main_points
            .validate(&lunar_mptg::LegGeometry::a1())
            .map_err(|e| EnvError::Mptg(format!("[main_points] {e}")))?;
        let r = &self.reset;
        for (k, v, unit) in [
            ("reset.joint_noise", r.joint_noise, "rad"),
            ("reset.attitude_noise", r.attitude_noise, "rad"),
            (
                "reset.linear_velocity_noise",
                r.linear_velocity_noise,
                "m/s",
            ),
            (
                "reset.angular_velocity_noise",
                r.angular_velocity_noise,
                "rad/s",
            ),
            ("reset.phase_window", r.phase_window, "s"),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(k, v, &format!("must be finite and >= 0 {unit}")));
            }
        }
        let mp = &self.main_points;
        let standing = mp.period - mp.points.last().map_or(0.0, |p| p.t);
        if r.phase_window > standing {
            return Err(bad(
                "reset.phase_window",
                r.phase_window,
                &format!(
                    "must be <= {standing} s, the standing segment from the last main point to T"
                ),
            ));
        }
        self.stages.validate().map_err(|(k, r)| {
            let st = &self.stages;
            let v = match k {
                "contact_force" => st.contact_force,
                "liftoff_time" => st.liftoff_time,
                "settle_speed" => st.settle_speed,
                _ => st.settle_time,
            };
            bad(&format!("stages.{k}"), v, r)
        })?;
        let p = &self.platform;
        for (k, v) in [
            ("platform.distance", p.distance),
            ("platform.length", p.length),
            ("platform.width", p.width),
            ("platform.height", p.height),
            ("platform.tolerance", p.tolerance),
        ] {
            if !v.is_finite() || v < 0.0 || (k != "platform.distance" && v == 0.0) {
                return Err(bad(k, v, "must be finite and > 0 m (distance >= 0)"));
            }
        }
        self.reward.validate()?;
        self.randomisation.validate()?;
        Ok(())
    }
}

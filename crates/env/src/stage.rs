//! The jump stage machine (3M-DRL, Fig. 4): takeoff → flight → landing → recovery → takeoff.
//!
//! | from | to | rule |
//! |---|---|---|
//! | takeoff | flight | every foot normal force ≤ [`StageSettings::contact_force`] continuously for more than [`StageSettings::liftoff_time`] (0.1 s), and the trunk rising (v_z > 0; our addition: under lunar gravity a squat faster than free fall lifts the feet while the trunk sinks, which is not a jump) |
//! | flight | landing | the apex: the trunk's vertical velocity (world frame) is ≤ 0; also when a foot touches down before the apex |
//! | landing | recovery | a foot has touched down since the apex, and the descent speed is ≈ 0: `max(0, −v_z)` < [`StageSettings::settle_speed`] continuously for more than [`StageSettings::settle_time`] (0.1 s) (rising slowly, e.g. the legs re-extending after the impact, is not descending) |
//! | recovery | takeoff | the next MPTG cycle starts (the phase wraps to 0); if it already wrapped during flight or landing, with the first recovery sample after that (recovery lasts one sample) |
//!
//! The machine is a pure function of a stream of [`StageSample`]s (one per physics step in
//! [`JumpEnv`](crate::JumpEnv)), so it can be tested on scripted trajectories. It always starts
//! in [`Stage::Takeoff`] (the robot stands at the start of an MPTG cycle).

use serde::{Deserialize, Serialize};

/// The four stages of a jump.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Stage {
    /// On the ground, squatting and pushing off.
    #[default]
    Takeoff,
    /// Airborne, rising to the apex.
    Flight,
    /// From the apex down to touchdown and until the descent has stopped.
    Landing,
    /// Standing after the landing, until the next MPTG cycle.
    Recovery,
}

impl Stage {
    /// All stages in cycle order.
    pub const ALL: [Stage; 4] = [
        Stage::Takeoff,
        Stage::Flight,
        Stage::Landing,
        Stage::Recovery,
    ];

    /// 0, 1, 2, 3 for takeoff, flight, landing, recovery (the value of `info["stage"]`).
    pub fn index(self) -> usize {
        self as usize
    }

    /// Lower-case name (`takeoff`, `flight`, `landing`, `recovery`).
    pub fn name(self) -> &'static str {
        match self {
            Stage::Takeoff => "takeoff",
            Stage::Flight => "flight",
            Stage::Landing => "landing",
            Stage::Recovery => "recovery",
        }
    }
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Every threshold of the stage machine (TOML table `[stages]` of a task).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StageSettings {
    /// A foot whose normal force is ≤ this (N) counts as "zero force" / not in contact.
    /// Default 0.5 N (≈ 2.5 % of the A1's lunar weight of 20.3 N).
    pub contact_force: f64,
    /// Takeoff → flight once all four feet have had zero force for longer than this (s).
    /// Default 0.1 s.
    pub liftoff_time: f64,
    /// Landing → recovery needs the descent speed `max(0, −v_z)` below this (m/s). Default
    /// 0.05 m/s.
    pub settle_speed: f64,
    /// ... continuously for longer than this (s). Default 0.1 s.
    pub settle_time: f64,
}

impl Default for StageSettings {
    fn default() -> Self {
        Self {
            contact_force: 0.5,
            liftoff_time: 0.1,
            settle_speed: 0.05,
            settle_time: 0.1,
        }
    }
}

impl StageSettings {
    /// Checks every field; `Err((key, reason))` names the first bad one (without the table).
    pub fn validate(&self) -> Result<(), (&'static str, &'static str)> {
        let pos = |x: f64| x.is_finite() && x >= 0.0;
        if !pos(self.contact_force) {
            return Err(("contact_force", "must be finite and >= 0 N"));
        }
        if !pos(self.liftoff_time) {
            return Err(("liftoff_time", "must be finite and >= 0 s"));
        }
        if !(self.settle_speed.is_finite() && self.settle_speed > 0.0) {
            return Err(("settle_speed", "must be finite and > 0 m/s"));
        }
        if !pos(self.settle_time) {
            return Err(("settle_time", "must be finite and >= 0 s"));
        }
        Ok(())
    }
}

/// What the stage machine looks at, once per physics step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct StageSample {
    /// Time (s).
    pub t: f64,
    /// Trunk vertical velocity, world frame (m/s, + up).
    pub vz: f64,
    /// Normal force on each foot (N), FR, FL, RR, RL.
    pub foot_forces: [f64; 4],
    /// The MPTG cycle wrapped (phase passed 0) since the previous sample.
    pub cycle_wrapped: bool,
}

/// A stage change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StageChange {
    /// Stage left.
    pub from: Stage,
    /// Stage entered.
    pub to: Stage,
    /// Time of the change (s).
    pub t: f64,
}

/// The stage machine (see the module doc for the rules).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct StageMachine {
    /// Thresholds.
    pub settings: StageSettings,
    stage: Stage,
    entered_at: f64,
    airborne_since: Option<f64>,
    settled_since: Option<f64>,
    touched_down: bool,
    pending_wrap: bool,
}

impl StageMachine {
    /// A machine in [`Stage::Takeoff`] at time 0.
    pub fn new(settings: StageSettings) -> Self {
        Self {
            settings,
            ..Self::default()
        }
    }

    /// Back to [`Stage::Takeoff`] at time `t`.
    pub fn reset(&mut self, t: f64) {
        *self = Self {
            settings: self.settings,
            entered_at: t,
            ..Self::default()
        };
    }

    /// The current stage.
    pub fn stage(&self) -> Stage {
        self.stage
    }

    /// When the current stage was entered (s).
    pub fn entered_at(&self) -> f64 {
        self.entered_at
    }

    fn go(&mut self, to: Stage, t: f64) -> StageChange {
        let from = self.stage;
        self.stage = to;
        self.entered_at = t;
        self.airborne_since = None;
        self.settled_since = None;
        match to {
            Stage::Landing => self.touched_down = false,
            // A wrap before the jump left the ground does not count for this jump's recovery.
            Stage::Takeoff | Stage::Flight => self.pending_wrap = false,
            Stage::Recovery => {}
        }
        StageChange { from, to, t }
    }

    /// Feeds one sample; returns the change if the stage changed (at most one per sample).
    pub fn update(&mut self, s: &StageSample) -> Option<StageChange> {
        let cfg = self.settings;
        let any_contact = s.foot_forces.iter().any(|&f| f > cfg.contact_force);
        if self.stage != Stage::Takeoff {
            // The next cycle may begin during a long flight or the landing: remembered, so
            // that recovery then lasts zero time instead of a whole cycle.
            self.pending_wrap |= s.cycle_wrapped;
        }
        match self.stage {
            Stage::Takeoff => {
                if any_contact {
                    self.airborne_since = None;
                    None
                } else {
                    let since = *self.airborne_since.get_or_insert(s.t);
                    (s.t - since > cfg.liftoff_time && s.vz > 0.0)
                        .then(|| self.go(Stage::Flight, s.t))
                }
            }
            Stage::Flight => (s.vz <= 0.0 || any_contact).then(|| self.go(Stage::Landing, s.t)),
            Stage::Landing => {
                self.touched_down |= any_contact;
                if self.touched_down && -s.vz < cfg.settle_speed {
                    let since = *self.settled_since.get_or_insert(s.t);
                    (s.t - since > cfg.settle_time).then(|| self.go(Stage::Recovery, s.t))
                } else {
                    self.settled_since = None;
                    None
                }
            }
            Stage::Recovery => self.pending_wrap.then(|| self.go(Stage::Takeoff, s.t)),
        }
    }
}

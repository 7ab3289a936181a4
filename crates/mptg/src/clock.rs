//! [`PriorClock`]: the time at which the prior `a_MPTG` is read, and how it follows the robot.
//!
//! 3M-DRL's MPTG is time-indexed: the prior is read at the episode time `t` (mod `T`), open
//! loop ([`ClockMode::OpenLoop`]). A jump whose flight lasts longer than the prior's then lands
//! in the next squat or push, and one that lasts shorter lands with the legs still retracted.
//! [`ClockMode::Touchdown`] keeps the same trajectory but re-synchronises it at touchdown: once
//! the prior time reaches the pre-landing main point (point 5: legs extended to meet the
//! ground) while no foot touches the ground, the clock holds there until a foot touches
//! down, then runs on through the landing and recovery segments. The legs therefore always
//! meet the ground in the pre-landing posture, whatever the flight time, and the cycle's length
//! follows the jump's (a higher jump holds longer). A touchdown before point 5 (a low hop) is
//! not advanced: the clock runs on as in open loop.

use serde::{Deserialize, Serialize};

use crate::points::MainPoints;

/// Index (0-based) of the pre-landing main point in [`MainPoints::points`] (3M-DRL's point 5).
pub const PRE_LANDING_POINT: usize = 4;

/// How the prior's clock runs (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ClockMode {
    /// The paper's: the prior is read at the episode time, `τ = t mod T`.
    #[default]
    OpenLoop,
    /// Hold at the pre-landing point while airborne; run on at touchdown.
    Touchdown,
}

/// The prior's clock: the prior time `τ` (s, in `[0, T)`) and the cycle count.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PriorClock {
    mode: ClockMode,
    period: f64,
    hold_at: f64,
    /// Prior time within the cycle (s).
    tau: f64,
    /// Completed cycles.
    cycles: u64,
    /// The last [`PriorClock::advance`] held τ at the pre-landing point.
    holding: bool,
}

impl PriorClock {
    /// A clock at `τ = 0` for the main points `points` (their period and pre-landing time).
    pub fn new(mode: ClockMode, points: &MainPoints) -> Self {
        let hold_at = points
            .points
            .get(PRE_LANDING_POINT)
            .map_or(points.period, |p| p.t);
        Self {
            mode,
            period: points.period,
            hold_at,
            tau: 0.0,
            cycles: 0,
            holding: false,
        }
    }

    /// Back to `τ = start` (s, wrapped into the period), no cycle completed.
    pub fn reset(&mut self, start: f64) {
        self.tau = start.rem_euclid(self.period);
        self.cycles = 0;
        self.holding = false;
    }

    /// The mode.
    pub fn mode(&self) -> ClockMode {
        self.mode
    }

    /// Prior time within the cycle, `τ ∈ [0, T)` (s).
    pub fn tau(&self) -> f64 {
        self.tau
    }

    /// Prior time counted from the first cycle's start: `cycles·T + τ` (s).
    pub fn unwrapped(&self) -> f64 {
        self.cycles as f64 * self.period + self.tau
    }

    /// Phase `τ / T ∈ [0, 1)`.
    pub fn phase(&self) -> f64 {
        self.tau / self.period
    }

    /// Completed cycles.
    pub fn cycles(&self) -> u64 {
        self.cycles
    }

    /// Whether the clock is holding at the pre-landing point.
    pub fn holding(&self) -> bool {
        self.holding
    }

    /// Advances by `dt` (s) after a physics step; `touching` is whether any foot touches the
    /// ground now. Returns true when a new cycle started (τ wrapped past `T`).
    pub fn advance(&mut self, dt: f64, touching: bool) -> bool {
        let mut next = self.tau + dt;
        self.holding = self.mode == ClockMode::Touchdown
            && !touching
            && self.tau <= self.hold_at
            && next >= self.hold_at;
        if self.holding {
            next = self.hold_at;
        }
        if next >= self.period {
            self.tau = next - self.period;
            self.cycles += 1;
            true
        } else {
            self.tau = next;
            false
        }
    }
}

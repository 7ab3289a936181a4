//! [`Randomiser`]: per-episode environment randomisation of [`JumpEnv`](crate::JumpEnv)
//! (TOML table `[randomisation]`, [`RandomisationSettings`]; off by default).
//!
//! What the engines disagree on (book chapter "Across engines"): the contact's stiffness and
//! damping, friction, the push's spin, sensing delay. Per episode, from the episode's seed on
//! its own ChaCha8 stream (stream 1: the reset noise's draws, on stream 0, are unchanged):
//!
//! | key | draw | applied |
//! |---|---|---|
//! | `contact_stiffness_scale = [lo, hi]` | log-uniform | × `sim.contact.stiffness` for the episode |
//! | `contact_damping_scale = [lo, hi]` | log-uniform | × `sim.contact.damping` |
//! | `friction_scale = [lo, hi]` | uniform | × `sim.contact.friction` |
//! | `obs_delay = [lo, hi]` | uniform integer (control steps, ≤ [`MAX_OBS_DELAY`]) | the policy sees the observation of that many control steps ago |
//! | `pitch_kick` | uniform in ± this (rad/s), once per flight | added to the trunk's pitch rate at each lift-off |
//!
//! With every key at its default (scales `[1, 1]`, delay `[0, 0]`, kick 0) nothing is drawn
//! and the environment is byte-identical to one without the table. Allocation-free per step:
//! the delay line is allocated once, with the environment.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::EnvError;
use crate::jump::OBS_DIM;

/// Longest observation delay (control steps).
pub const MAX_OBS_DELAY: usize = 8;

/// The randomisation of a jump task (module doc). Default: off.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RandomisationSettings {
    /// Range of the contact stiffness multiplier (log-uniform, > 0). Default `[1, 1]`.
    pub contact_stiffness_scale: [f64; 2],
    /// Range of the contact damping multiplier (log-uniform, > 0). Default `[1, 1]`.
    pub contact_damping_scale: [f64; 2],
    /// Range of the friction multiplier (uniform, > 0). Default `[1, 1]`.
    pub friction_scale: [f64; 2],
    /// Pitch-rate kick at each lift-off, uniform in ± this (rad/s, trunk frame). Default 0.
    pub pitch_kick: f64,
    /// Range of the observation delay (control steps, integers, hi ≤ [`MAX_OBS_DELAY`]).
    /// Default `[0, 0]`.
    pub obs_delay: [usize; 2],
}

impl Default for RandomisationSettings {
    fn default() -> Self {
        Self {
            contact_stiffness_scale: [1.0; 2],
            contact_damping_scale: [1.0; 2],
            friction_scale: [1.0; 2],
            pitch_kick: 0.0,
            obs_delay: [0; 2],
        }
    }
}

fn bad(key: &str, value: impl std::fmt::Display, reason: &str) -> EnvError {
    EnvError::Setting {
        key: format!("randomisation.{key}"),
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

impl RandomisationSettings {
    /// Whether anything is randomised.
    pub fn is_on(&self) -> bool {
        *self != Self::default()
    }

    /// Checks every key; the error names the first bad one (`randomisation.KEY`).
    pub fn validate(&self) -> Result<(), EnvError> {
        for (key, r) in [
            ("contact_stiffness_scale", self.contact_stiffness_scale),
            ("contact_damping_scale", self.contact_damping_scale),
            ("friction_scale", self.friction_scale),
        ] {
            if !(r[0].is_finite() && r[1].is_finite() && r[0] > 0.0 && r[0] <= r[1]) {
                return Err(bad(
                    key,
                    format!("[{}, {}]", r[0], r[1]),
                    "must be [lo, hi] with 0 < lo <= hi, finite",
                ));
            }
        }
        if !(self.pitch_kick.is_finite() && self.pitch_kick >= 0.0) {
            return Err(bad(
                "pitch_kick",
                self.pitch_kick,
                "must be finite and >= 0 rad/s",
            ));
        }
        let d = self.obs_delay;
        if d[0] > d[1] || d[1] > MAX_OBS_DELAY {
            return Err(bad(
                "obs_delay",
                format!("[{}, {}]", d[0], d[1]),
                &format!("must be [lo, hi] with lo <= hi <= {MAX_OBS_DELAY} control steps"),
            ));
        }
        Ok(())
    }
}

/// One episode's draws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EpisodeDraw {
    /// Contact stiffness multiplier.
    pub stiffness_scale: f64,
    /// Contact damping multiplier.
    pub damping_scale: f64,
    /// Friction multiplier.
    pub friction_scale: f64,
    /// Observation delay (control steps).
    pub obs_delay: usize,
}

impl Default for EpisodeDraw {
    fn default() -> Self {
        Self {
            stiffness_scale: 1.0,
            damping_scale: 1.0,
            friction_scale: 1.0,
            obs_delay: 0,
        }
    }
}

/// The randomisation's state: settings, the episode's stream and draws, the delay line.
#[derive(Clone, Debug)]
pub struct Randomiser {
    settings: RandomisationSettings,
    rng: ChaCha8Rng,
    draw: EpisodeDraw,
    /// Past observations, newest at `head` ([`MAX_OBS_DELAY`] + 1, or 0 when the delay is off).
    line: Vec<[f32; OBS_DIM]>,
    head: usize,
}

impl Randomiser {
    /// A randomiser for `settings` (validated by the caller).
    pub fn new(settings: RandomisationSettings) -> Self {
        let n = if settings.obs_delay[1] > 0 {
            MAX_OBS_DELAY + 1
        } else {
            0
        };
        Self {
            settings,
            rng: ChaCha8Rng::seed_from_u64(0),
            draw: EpisodeDraw::default(),
            line: vec![[0.0; OBS_DIM]; n],
            head: 0,
        }
    }

    /// Whether anything is randomised.
    pub fn is_on(&self) -> bool {
        self.settings.is_on()
    }

    /// The current episode's draws.
    pub fn draw(&self) -> EpisodeDraw {
        self.draw
    }

    /// Draws the episode of `seed` (stream 1 of its ChaCha8 generator).
    pub fn reset(&mut self, seed: u64) -> EpisodeDraw {
        self.rng = ChaCha8Rng::seed_from_u64(seed);
        self.rng.set_stream(1);
        let s = self.settings;
        let log_uniform = |rng: &mut ChaCha8Rng, r: [f64; 2]| {
            if r[0] < r[1] {
                rng.random_range(r[0].ln()..=r[1].ln()).exp()
            } else {
                r[0]
            }
        };
        let stiffness_scale = log_uniform(&mut self.rng, s.contact_stiffness_scale);
        let damping_scale = log_uniform(&mut self.rng, s.contact_damping_scale);
        let f = s.friction_scale;
        let friction_scale = if f[0] < f[1] {
            self.rng.random_range(f[0]..=f[1])
        } else {
            f[0]
        };
        let d = s.obs_delay;
        let obs_delay = if d[0] < d[1] {
            self.rng.random_range(d[0]..=d[1])
        } else {
            d[0]
        };
        self.draw = EpisodeDraw {
            stiffness_scale,
            damping_scale,
            friction_scale,
            obs_delay,
        };
        self.draw
    }

    /// The pitch-rate kick of a lift-off (rad/s; 0 when off).
    pub fn pitch_kick(&mut self) -> f64 {
        let k = self.settings.pitch_kick;
        if k > 0.0 {
            self.rng.random_range(-k..=k)
        } else {
            0.0
        }
    }

    /// Passes the fresh observation `obs` through the delay line: on return `obs` holds the one
    /// of `obs_delay` control steps ago (the oldest kept one early in an episode). `fill`
    /// (at reset) fills the whole line with `obs`.
    pub fn delay(&mut self, obs: &mut [f32], fill: bool) {
        if self.line.is_empty() {
            return;
        }
        let n = self.line.len();
        if fill {
            for slot in self.line.iter_mut() {
                slot.copy_from_slice(obs);
            }
            self.head = 0;
        } else {
            self.head = (self.head + 1) % n;
            self.line[self.head].copy_from_slice(obs);
        }
        let k = (self.head + n - self.draw.obs_delay) % n;
        obs.copy_from_slice(&self.line[k]);
    }
}

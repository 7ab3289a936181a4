//! Jump metrics (3M-DRL Tables 2 and 3).
//!
//! Definitions (all from the trunk-frame origin, world frame):
//! - **liftoff**: the first instant of a stretch of more than
//!   [`StageSettings::liftoff_time`](crate::StageSettings::liftoff_time) (0.1 s) during which
//!   every foot force is ≤ [`StageSettings::contact_force`](crate::StageSettings::contact_force)
//!   (shorter stretches are contact chatter, not jumps);
//! - a liftoff is a **jump** only if the trunk rises: its highest z in the air exceeds its z at
//!   liftoff by more than [`MIN_RISE`] (2 cm). Under lunar gravity a squat faster than free fall
//!   lifts the feet while the trunk only sinks; that is neither a jump nor a fall and is not
//!   counted (its touchdown does not start a new distance either);
//! - **touchdown**: the first sample after a liftoff with a foot force above that threshold;
//! - **apex height** of a jump: the largest trunk-origin z between liftoff and touchdown minus
//!   the height of the surface the robot left (the terrain height under the centroid of the
//!   feet in contact at the last contact sample before liftoff: 0 on the ground, the box top on
//!   the platform). It is *not* reduced by the standing height: a robot that stands with its
//!   trunk at 0.27 m and rises 0.5 m has an apex height of 0.77 m;
//! - **distance** of a jump: the horizontal (xy) distance between its touchdown and the
//!   previous touchdown (for the first jump: the trunk position at the start of the episode);
//! - over the jumps of an episode: mean, standard deviation and variance of both (population
//!   statistics, divided by N), i.e. the paper's Table 2 over N consecutive jumps;
//! - **falls**: the episode ended by a non-foot contact (more than one non-foot contact point);
//!   `jumps_before_fall` counts the jumps completed (touched down) before it.
//!
//! [`JumpTracker`] is a pure state machine over [`TrackSample`]s (one per physics step).

use serde::{Deserialize, Serialize};

/// A flight counts as a jump only if the trunk rises more than this above its liftoff height (m).
pub const MIN_RISE: f64 = 0.02;

/// One completed jump.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct JumpRecord {
    /// 1-based jump number in the episode.
    pub index: usize,
    /// Liftoff time (s).
    pub liftoff_t: f64,
    /// Touchdown time (s).
    pub touchdown_t: f64,
    /// Time of the apex (s).
    pub apex_t: f64,
    /// Trunk xy at liftoff (m).
    pub liftoff_xy: [f64; 2],
    /// Trunk xy at touchdown (m).
    pub touchdown_xy: [f64; 2],
    /// Height of the surface left (m).
    pub ground_left: f64,
    /// Height of the surface landed on (m), under the centroid of the feet touching down.
    pub ground_landed: f64,
    /// Highest trunk-origin z during the flight (m, absolute).
    pub apex_z: f64,
    /// Apex height above the surface left: `apex_z − ground_left` (m).
    pub apex_height: f64,
    /// Horizontal distance from the previous touchdown (m).
    pub distance: f64,
}

/// Mean, standard deviation, variance (population), min and max of a sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct Stats {
    /// Sample size.
    pub n: usize,
    /// Mean (0 for n = 0).
    pub mean: f64,
    /// Standard deviation `sqrt(variance)`.
    pub std: f64,
    /// Population variance `Σ(x − mean)²/n`.
    pub variance: f64,
    /// Smallest value (0 for n = 0).
    pub min: f64,
    /// Largest value (0 for n = 0).
    pub max: f64,
}

impl Stats {
    /// Statistics of `xs` (all zero for an empty slice).
    pub fn of(xs: &[f64]) -> Self {
        let n = xs.len();
        if n == 0 {
            return Self::default();
        }
        let mean = xs.iter().sum::<f64>() / n as f64;
        let variance = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        Self {
            n,
            mean,
            std: variance.sqrt(),
            variance,
            min: xs.iter().cloned().fold(f64::INFINITY, f64::min),
            max: xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

/// The platform task's checkpoints (3M-DRL Table 3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct PlatformCheckpoints {
    /// A jump from the ground touched down on the platform top.
    pub landed_on_platform: bool,
    /// Touchdown time of that jump (s).
    pub landed_t: Option<f64>,
    /// After landing on it, a jump left the platform and touched down on the ground.
    pub jumped_off: bool,
    /// Touchdown time of that jump (s).
    pub jumped_off_t: Option<f64>,
    /// Jumps from the ground to the ground after jumping off.
    pub ground_jumps_after: usize,
    /// `ground_jumps_after ≥` the task's required number.
    pub kept_jumping: bool,
}

impl PlatformCheckpoints {
    /// Evaluates the checkpoints over `jumps` for a platform of top height `height` (m); a
    /// surface counts as the platform when within `tol` (m) of its top, as the ground when
    /// within `tol` of 0; `required` ground jumps make `kept_jumping`.
    pub fn evaluate(jumps: &[JumpRecord], height: f64, tol: f64, required: usize) -> Self {
        let on_top = |z: f64| (z - height).abs() <= tol;
        let on_ground = |z: f64| z.abs() <= tol;
        let mut c = Self::default();
        for j in jumps {
            if !c.landed_on_platform {
                if on_ground(j.ground_left) && on_top(j.ground_landed) {
                    c.landed_on_platform = true;
                    c.landed_t = Some(j.touchdown_t);
                }
            } else if !c.jumped_off {
                if on_top(j.ground_left) && on_ground(j.ground_landed) {
                    c.jumped_off = true;
                    c.jumped_off_t = Some(j.touchdown_t);
                }
            } else if on_ground(j.ground_left) && on_ground(j.ground_landed) {
                c.ground_jumps_after += 1;
            }
        }
        c.kept_jumping = c.jumped_off && c.ground_jumps_after >= required;
        c
    }
}

/// The metrics of one episode (serialisable; `metrics.json` of a rollout).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct JumpMetrics {
    /// Every completed jump, in order.
    pub jumps: Vec<JumpRecord>,
    /// Apex heights (m) over the jumps.
    pub apex: Stats,
    /// Touchdown-to-touchdown distances (m) over the jumps.
    pub distance: Stats,
    /// The episode ended by a fall.
    pub fell: bool,
    /// Time of the fall (s).
    pub fall_t: Option<f64>,
    /// Jumps completed before the fall (all jumps when there was none).
    pub jumps_before_fall: usize,
    /// Simulated episode time (s).
    pub duration: f64,
    /// Platform checkpoints (platform task only).
    pub checkpoints: Option<PlatformCheckpoints>,
}

/// What the tracker looks at, once per physics step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TrackSample {
    /// Time (s).
    pub t: f64,
    /// Trunk-origin position (m).
    pub pos: [f64; 3],
    /// Normal force per foot (N).
    pub foot_forces: [f64; 4],
    /// Terrain height under the centroid of the feet in contact (m); ignored when none is.
    pub support_height: f64,
}

/// Detects jumps in a stream of samples and collects [`JumpRecord`]s.
#[derive(Clone, Debug, PartialEq)]
pub struct JumpTracker {
    contact_force: f64,
    liftoff_time: f64,
    jumps: Vec<JumpRecord>,
    last_touchdown_xy: [f64; 2],
    last_support: f64,
    // candidate / current flight
    air_since: Option<(f64, [f64; 2], f64, f64)>,
    in_flight: bool,
    apex: (f64, f64),
    fall_t: Option<f64>,
    t: f64,
    t0: f64,
}

impl JumpTracker {
    /// A tracker with the stage machine's contact threshold (N) and minimum airborne time (s).
    pub fn new(contact_force: f64, liftoff_time: f64) -> Self {
        Self {
            contact_force,
            liftoff_time,
            jumps: Vec::with_capacity(64),
            last_touchdown_xy: [0.0; 2],
            last_support: 0.0,
            air_since: None,
            in_flight: false,
            apex: (f64::NEG_INFINITY, 0.0),
            fall_t: None,
            t: 0.0,
            t0: 0.0,
        }
    }

    /// Starts a new episode at time `t` with the trunk standing at `xy` on a surface of
    /// height `support`.
    pub fn reset(&mut self, t: f64, xy: [f64; 2], support: f64) {
        self.jumps.clear();
        self.last_touchdown_xy = xy;
        self.last_support = support;
        self.air_since = None;
        self.in_flight = false;
        self.apex = (f64::NEG_INFINITY, t);
        self.fall_t = None;
        self.t = t;
        self.t0 = t;
    }

    /// Completed jumps so far.
    pub fn jumps(&self) -> &[JumpRecord] {
        &self.jumps
    }

    /// True between a confirmed liftoff and the following touchdown.
    pub fn in_flight(&self) -> bool {
        self.in_flight
    }

    /// Height of the surface the current flight left (m), while [`JumpTracker::in_flight`].
    pub fn current_ground_left(&self) -> Option<f64> {
        if self.in_flight {
            self.air_since.map(|(_, _, g, _)| g)
        } else {
            None
        }
    }

    /// Records a fall at `t` (further samples are still accepted but the fall stays).
    pub fn fall(&mut self, t: f64) {
        self.fall_t.get_or_insert(t);
    }

    /// Feeds one sample; returns the jump completed by this sample, if any.
    pub fn update(&mut self, s: &TrackSample) -> Option<JumpRecord> {
        self.t = s.t;
        let contact = s.foot_forces.iter().any(|&f| f > self.contact_force);
        if !contact {
            let (since, _, _, _) = *self.air_since.get_or_insert((
                s.t,
                [s.pos[0], s.pos[1]],
                self.last_support,
                s.pos[2],
            ));
            if !self.in_flight && s.t - since > self.liftoff_time {
                self.in_flight = true;
            }
            if s.pos[2] > self.apex.0 {
                self.apex = (s.pos[2], s.t);
            }
            return None;
        }
        let mut done = None;
        let (liftoff_t, liftoff_xy, ground_left, liftoff_z) = self.air_since.unwrap_or_default();
        if self.in_flight && self.apex.0 - liftoff_z > MIN_RISE {
            let xy = [s.pos[0], s.pos[1]];
            let distance =
                (xy[0] - self.last_touchdown_xy[0]).hypot(xy[1] - self.last_touchdown_xy[1]);
            let rec = JumpRecord {
                index: self.jumps.len() + 1,
                liftoff_t,
                touchdown_t: s.t,
                apex_t: self.apex.1,
                liftoff_xy,
                touchdown_xy: xy,
                ground_left,
                ground_landed: s.support_height,
                apex_z: self.apex.0,
                apex_height: self.apex.0 - ground_left,
                distance,
            };
            self.jumps.push(rec);
            self.last_touchdown_xy = xy;
            done = Some(rec);
        }
        self.in_flight = false;
        self.air_since = None;
        self.apex = (s.pos[2], s.t);
        self.last_support = s.support_height;
        done
    }

    /// The metrics so far; `platform = Some((height, tol, required))` adds the checkpoints.
    pub fn metrics(&self, platform: Option<(f64, f64, usize)>) -> JumpMetrics {
        let apex: Vec<f64> = self.jumps.iter().map(|j| j.apex_height).collect();
        let dist: Vec<f64> = self.jumps.iter().map(|j| j.distance).collect();
        let jumps_before_fall = match self.fall_t {
            Some(tf) => self.jumps.iter().filter(|j| j.touchdown_t <= tf).count(),
            None => self.jumps.len(),
        };
        JumpMetrics {
            jumps: self.jumps.clone(),
            apex: Stats::of(&apex),
            distance: Stats::of(&dist),
            fell: self.fall_t.is_some(),
            fall_t: self.fall_t,
            jumps_before_fall,
            duration: self.t - self.t0,
            checkpoints: platform
                .map(|(h, tol, req)| PlatformCheckpoints::evaluate(&self.jumps, h, tol, req)),
        }
    }
}

/// Table 2 / Table 3 figures over a set of episodes. Heights and distances are over every
/// jump of every episode (the paper's Table 2 over consecutive jumps); they are absent (JSON
/// `null`), never 0, when no episode completed a jump.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JumpSummary {
    /// `ok` (no episode fell), `fell in K of N episodes`, or `fell before its first jump in
    /// every episode` (no jump at all).
    pub status: String,
    /// Mean apex height above the surface left over all jumps (m).
    pub mean_jump_height: Option<f64>,
    /// Standard deviation of the apex height over all jumps (m).
    pub jump_height_std: Option<f64>,
    /// Highest apex of any jump (m).
    pub max_jump_height: Option<f64>,
    /// Mean touchdown-to-touchdown distance over all jumps (m).
    pub mean_jump_distance: Option<f64>,
    /// Standard deviation of the distance over all jumps (m).
    pub jump_distance_std: Option<f64>,
    /// Jumps completed, all episodes together.
    pub jumps: usize,
    /// Mean number of completed jumps per episode.
    pub mean_jumps: f64,
    /// Episodes.
    pub episodes: usize,
    /// Episodes that ended by a fall.
    pub falls: usize,
    /// Episodes that ended (by a fall or the time limit) without a single jump.
    pub episodes_without_jumps: usize,
    /// Episodes that did the requested number of jumps without a fall (set by
    /// [`JumpSummary::completing`]; `None` when no number was requested).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub completed: Option<usize>,
    /// Platform task: episodes that landed on the platform.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub landed_on_platform: Option<usize>,
    /// Platform task: episodes that then jumped off it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jumped_off: Option<usize>,
    /// Platform task: episodes that then kept jumping on the ground.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kept_jumping: Option<usize>,
}

impl JumpSummary {
    /// The summary of the episodes `ms`, counting as completed the episodes that did `jumps`
    /// jumps without a fall.
    pub fn completing(ms: &[JumpMetrics], jumps: usize) -> Self {
        let done = ms
            .iter()
            .filter(|m| !m.fell && m.jumps.len() >= jumps)
            .count();
        Self {
            completed: Some(done),
            ..Self::of(ms)
        }
    }

    /// The summary of the episodes `ms`.
    pub fn of(ms: &[JumpMetrics]) -> Self {
        let pooled = |f: fn(&JumpRecord) -> f64| -> Vec<f64> {
            ms.iter().flat_map(|m| m.jumps.iter().map(f)).collect()
        };
        let height = Stats::of(&pooled(|j| j.apex_height));
        let distance = Stats::of(&pooled(|j| j.distance));
        let some = |x: f64| (height.n > 0).then_some(x);
        let platform = ms.first().and_then(|m| m.checkpoints).is_some();
        let count = |f: &dyn Fn(&JumpMetrics) -> bool| ms.iter().filter(|m| f(m)).count();
        let falls = count(&|m| m.fell);
        let status = if height.n == 0 && falls == ms.len() {
            "fell before its first jump in every episode".to_string()
        } else if falls > 0 {
            format!("fell in {falls} of {} episodes", ms.len())
        } else {
            "ok".to_string()
        };
        let per_episode = ms.iter().map(|m| m.jumps.len() as f64).sum::<f64>();
        Self {
            status,
            mean_jump_height: some(height.mean),
            jump_height_std: some(height.std),
            max_jump_height: some(height.max),
            mean_jump_distance: some(distance.mean),
            jump_distance_std: some(distance.std),
            jumps: height.n,
            mean_jumps: if ms.is_empty() {
                0.0
            } else {
                per_episode / ms.len() as f64
            },
            episodes: ms.len(),
            falls,
            episodes_without_jumps: count(&|m| m.jumps.is_empty()),
            completed: None,
            landed_on_platform: platform
                .then(|| count(&|m| m.checkpoints.is_some_and(|c| c.landed_on_platform))),
            jumped_off: platform.then(|| count(&|m| m.checkpoints.is_some_and(|c| c.jumped_off))),
            kept_jumping: platform
                .then(|| count(&|m| m.checkpoints.is_some_and(|c| c.kept_jumping))),
        }
    }
}

//! The six main points `ftr0` of 3M-DRL Algorithm 1 and their validation.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Culprit, MptgError};
use crate::ik::LegGeometry;
use crate::spline::{FootSpline, Interpolant};

/// Number of main points in 3M-DRL Algorithm 1 (`ftr0 ∈ R^{6×3}`).
pub const N_MAIN_POINTS: usize = 6;

/// Largest spacing (s) of the spline samples checked by [`MainPoints::validate`].
pub const VALIDATION_DT: f64 = 1e-3;

/// Longest accepted period (s): a jump cycle is seconds long, and validation checks the path
/// every [`VALIDATION_DT`], so an absurd period would mean billions of samples.
pub const MAX_PERIOD: f64 = 60.0;

/// Fewest spline samples checked by [`MainPoints::validate`] (per period).
pub const MIN_VALIDATION_SAMPLES: usize = 1000;

/// One main point `(t_i, x_i, z_i)`: the foot position in the thigh-joint frame (x forward,
/// z up, m) at time `t_i` (s) within the period (a row of `ftr0`, 3M-DRL Algorithm 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MainPoint {
    /// Time within the period (s), in `[0, T)`.
    pub t: f64,
    /// Foot x, forward (m).
    pub x: f64,
    /// Foot z, up (m); negative below the thigh joint.
    pub z: f64,
}

/// The main points of one jump cycle and its period (3M-DRL Algorithm 1, `ftr0` and `T`):
/// initial posture, lowest squat, bounce (takeoff, legs extended), flight (legs retracted),
/// pre-landing (legs extended to meet the ground), back to the initial posture.
///
/// TOML form (`period` in s, optional `interpolant` and `hip_splay`, one `[[point]]` table per
/// main point, unknown keys rejected):
///
/// ```toml
/// period = 3.0
/// [[point]]
/// t = 0.0
/// x = 0.0
/// z = -0.25
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MainPoints {
    /// The period `T` (s) of the cyclic trajectory.
    pub period: f64,
    /// How the foot path passes through the points: `cubic` (the paper's C² spline; the
    /// default when the key is absent) or `pchip` (shape-preserving, no overshoot).
    #[serde(default)]
    pub interpolant: Interpolant,
    /// The main points in time order (TOML key `point`).
    #[serde(rename = "point", default)]
    pub points: Vec<MainPoint>,
    /// Hip ab/adduction target (rad), outward on every leg (right legs −, left legs +: the
    /// legs stay alike up to the left/right mirror): the feet stand wider than the hips. The
    /// `(x, z)` of the points are then in the splayed thigh frame. 0 (the paper's, and the
    /// default when the key is absent): the legs in the sagittal planes of the hips.
    /// Always written, 0 included: a settings file is merged onto the task's defaults (whose
    /// prior is splayed), so a left-out key would read back as the default's splay.
    #[serde(default)]
    pub hip_splay: f64,
}

impl MainPoints {
    /// The default lunar jump for the A1: the robust, splayed prior, identical to
    /// `assets/mptg/default.toml` and `assets/mptg/splay.toml`. [`MainPoints::paper_a1`]'s shape
    /// searched again with the hips 0.143 rad outward: MPTG alone jumps ≈ 2.10 m high and
    /// ≈ 3.28 m per jump on `lunar-env`'s plane task, and survives a random ±0.01 rad per-step
    /// residual in 18 of 20 trials of 20 jumps (the paper's shape: 1 of 20).
    pub fn default_a1() -> Self {
        let p = |t, x, z| MainPoint { t, x, z };
        Self {
            period: 2.9125,
            interpolant: Interpolant::Pchip,
            points: vec![
                p(0.0000, 0.0000, -0.2500),  // 1 initial posture
                p(0.5078, 0.0002, -0.1993),  // 2 squat (the path's lowest point)
                p(0.5857, -0.1291, -0.2920), // 3 bounce: extended, feet far behind
                p(0.7471, -0.0123, -0.2332), // 4 flight: back to mid-length
                p(1.7437, 0.0360, -0.3213),  // 5 pre-landing (the touchdown clock holds)
                p(1.9246, 0.0244, -0.2029),  // 6 landing crouch
            ],
            hip_splay: 0.1433,
        }
    }

    /// The paper-shaped lunar jump for the A1 (hips at 0, as in 3M-DRL); identical to
    /// `assets/mptg/paper.toml` (see the comments there for the reasoning behind every number).
    /// Shape-preserving (`pchip`); tuned with `lunar-env`'s plane task (its PD gains, velocity
    /// feedforward and touchdown clock): MPTG alone jumps ≈ 2.16 m high and ≈ 3.4 m per jump,
    /// but a random ±0.01 rad per-step residual fells it in 19 of 20 trials. The default until
    /// [`MainPoints::default_a1`] replaced it.
    pub fn paper_a1() -> Self {
        let p = |t, x, z| MainPoint { t, x, z };
        Self {
            period: 2.9585,
            interpolant: Interpolant::Pchip,
            points: vec![
                p(0.0000, 0.0000, -0.2500), // 1 initial posture (≈ nominal stand, z = −0.2486)
                p(0.5041, 0.0117, -0.2019), // 2 squat (the path's lowest point: no overshoot)
                p(0.5857, -0.1324, -0.2968), // 3 bounce: extended, feet far behind → forward push
                p(0.7629, -0.0009, -0.2203), // 4 flight: back to mid-length soon after liftoff
                p(1.6773, 0.0533, -0.3227), // 5 pre-landing: extended, feet ahead (clock holds)
                p(1.9759, 0.0004, -0.2061), // 6 landing crouch: absorbs the impact
            ],
            hip_splay: 0.0,
        }
    }

    /// The platform task's main points for the A1; identical to `assets/mptg/platform.toml`
    /// (see the comments there). [`MainPoints::paper_a1`] with the push more vertical (feet
    /// less far behind the hips at point 3): MPTG alone jumps ≈ 1.55 m high and ≈ 1.34 m per
    /// jump, onto the middle of `lunar-env`'s 1 m platform 0.8 m ahead.
    pub fn platform_a1() -> Self {
        let p = |t, x, z| MainPoint { t, x, z };
        Self {
            period: 3.0044,
            interpolant: Interpolant::Pchip,
            points: vec![
                p(0.0000, 0.0000, -0.2500),  // 1 initial posture (the paper's)
                p(0.5041, 0.0239, -0.1878),  // 2 squat
                p(0.6039, -0.0883, -0.2945), // 3 bounce: feet less far behind → steeper push
                p(0.7504, -0.0028, -0.2190), // 4 flight
                p(1.6591, 0.0537, -0.3164),  // 5 pre-landing (the touchdown clock holds here)
                p(1.9760, -0.0016, -0.2290), // 6 landing crouch
            ],
            hip_splay: 0.0,
        }
    }

    /// Parses the TOML form; `origin` is a file name for messages.
    fn parse(text: &str, origin: &str) -> Result<Self, MptgError> {
        let points: Self = toml::from_str(text).map_err(|e| MptgError::Toml {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        points.validate_structure()?;
        Ok(points)
    }

    /// Parses main points from TOML text and checks their structure
    /// ([`MainPoints::validate_structure`]; geometry is checked by [`MainPoints::validate`] or
    /// [`Mptg::new`](crate::Mptg::new)).
    pub fn from_toml_str(text: &str) -> Result<Self, MptgError> {
        Self::parse(text, "<string>")
    }

    /// Reads and parses a TOML file (see [`MainPoints::from_toml_str`]); errors name the file.
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<Self, MptgError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| MptgError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, &format!("`{}`", path.display()))
    }

    /// The TOML form (no comments).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("MainPoints always serialises")
    }

    /// Structural checks, in this order: the period is finite, > 0 and ≤ [`MAX_PERIOD`]; exactly
    /// [`N_MAIN_POINTS`] points; every field finite; every time in `[0, T)`; times strictly
    /// increasing; `hip_splay` finite. Errors name the 1-based point or the key.
    pub fn validate_structure(&self) -> Result<(), MptgError> {
        if !(self.period.is_finite() && self.period > 0.0 && self.period <= MAX_PERIOD) {
            return Err(MptgError::BadPeriod {
                period: self.period,
            });
        }
        if self.points.len() != N_MAIN_POINTS {
            return Err(MptgError::PointCount {
                expected: N_MAIN_POINTS,
                found: self.points.len(),
            });
        }
        for (i, p) in self.points.iter().enumerate() {
            for (field, value) in [("t", p.t), ("x", p.x), ("z", p.z)] {
                if !value.is_finite() {
                    return Err(MptgError::NonFinite {
                        index: i + 1,
                        field,
                        value,
                    });
                }
            }
        }
        for (i, p) in self.points.iter().enumerate() {
            if !(0.0..self.period).contains(&p.t) {
                return Err(MptgError::TimeOutOfRange {
                    index: i + 1,
                    t: p.t,
                    period: self.period,
                });
            }
        }
        for i in 1..self.points.len() {
            if self.points[i].t <= self.points[i - 1].t {
                return Err(MptgError::TimesNotIncreasing {
                    index: i + 1,
                    t: self.points[i].t,
                    previous: self.points[i - 1].t,
                });
            }
        }
        if !self.hip_splay.is_finite() {
            return Err(MptgError::BadHipSplay {
                value: self.hip_splay,
                lower: f64::NEG_INFINITY,
                upper: f64::INFINITY,
            });
        }
        Ok(())
    }

    /// Full validation against a leg: [`MainPoints::validate_structure`], then `±hip_splay`
    /// within the hip limits, then every main
    /// point within reach ([`LegGeometry::reach_with_margin`]) and within the joint limits, then
    /// every spline sample on a grid of spacing ≤ [`VALIDATION_DT`] (at least
    /// [`MIN_VALIDATION_SAMPLES`] per period, starting at t = 0) within reach and limits. The
    /// first failure is reported (main points in order, then samples in time order).
    pub fn validate(&self, geometry: &LegGeometry) -> Result<(), MptgError> {
        self.validated_spline(geometry).map(|_| ())
    }

    /// [`MainPoints::validate`] returning the f64 spline.
    pub(crate) fn validated_spline(
        &self,
        geometry: &LegGeometry,
    ) -> Result<FootSpline<f64>, MptgError> {
        self.validate_structure()?;
        let (lower, upper) = geometry.hip_limits;
        if !(lower..=upper).contains(&self.hip_splay) || !(lower..=upper).contains(&-self.hip_splay)
        {
            return Err(MptgError::BadHipSplay {
                value: self.hip_splay,
                lower,
                upper,
            });
        }
        for (i, p) in self.points.iter().enumerate() {
            check_pose(
                geometry,
                p.x,
                p.z,
                Culprit::Point {
                    index: i + 1,
                    t: p.t,
                },
            )?;
        }
        let spline = FootSpline::<f64>::from_main_points(self)?;
        let n = validation_samples(self.period);
        for k in 0..n {
            let t = self.period * k as f64 / n as f64;
            let (x, z) = spline.position(t);
            check_pose(geometry, x, z, Culprit::Sample { t })?;
        }
        Ok(spline)
    }
}

/// Number of validation samples for a period.
fn validation_samples(period: f64) -> usize {
    MIN_VALIDATION_SAMPLES.max((period / VALIDATION_DT).ceil() as usize)
}

/// Reach (with margin) and joint-limit check of one foot position.
fn check_pose(geometry: &LegGeometry, x: f64, z: f64, at: Culprit) -> Result<(), MptgError> {
    let distance = x.hypot(z);
    let (min, max) = geometry.reach_with_margin();
    if !(distance >= min && distance <= max) {
        return Err(MptgError::OutOfReach {
            at,
            x,
            z,
            distance,
            min,
            max,
        });
    }
    let (thigh, knee) = geometry.ik_at((x, z), at)?;
    geometry.check_limits(thigh, knee, at)
}

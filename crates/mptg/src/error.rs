//! Errors of the main-point trajectory generator ([`MptgError`]).
//!
//! Every message names its culprit: the main point (1-based, as `i = 1..6` in 3M-DRL
//! Algorithm 1), the spline sample time, the joint, the file or the TOML key.

use std::fmt;
use std::path::PathBuf;

/// A leg joint of the sagittal two-link chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LegJoint {
    /// The thigh joint (`<leg>_upper_joint`, pitch about +y).
    Thigh,
    /// The knee joint (`<leg>_lower_joint`, pitch about +y; the A1's "calf" joint).
    Knee,
}

impl fmt::Display for LegJoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LegJoint::Thigh => "thigh",
            LegJoint::Knee => "knee",
        })
    }
}

/// Where a problem was found: a main point or a sample of the spline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Culprit {
    /// Main point `i` (1-based, as in 3M-DRL Algorithm 1) at its time `t` (s).
    Point {
        /// 1-based index of the main point.
        index: usize,
        /// Its time (s).
        t: f64,
    },
    /// The spline sample at time `t` (s) within the period.
    Sample {
        /// The sample time (s).
        t: f64,
    },
    /// A direct IK query (no time attached).
    Query,
}

impl fmt::Display for Culprit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Culprit::Point { index, t } => write!(f, "main point {index} (t = {t} s)"),
            Culprit::Sample { t } => write!(f, "spline sample at t = {t:.4} s"),
            Culprit::Query => f.write_str("IK query"),
        }
    }
}

/// Why a set of main points, a spline or an IK query was rejected.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MptgError {
    /// The main-point file could not be read.
    #[error("cannot read main-point file `{}`: {source}", path.display())]
    Io {
        /// The path that was opened.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The TOML document is malformed, has a wrong type, a missing or an unknown key.
    /// `message` is the `toml` crate's report (it quotes the key and the offending line).
    #[error("invalid main-point TOML in {origin}: {message}")]
    Toml {
        /// The file name, or `<string>` for [`MainPoints::from_toml_str`](crate::MainPoints::from_toml_str).
        origin: String,
        /// The parser's message.
        message: String,
    },
    /// Not exactly six main points (3M-DRL Algorithm 1 uses `ftr0 ∈ R^{6×3}`), or fewer than
    /// two knots for a bare [`PeriodicSpline`](crate::PeriodicSpline).
    #[error("expected {expected} main points, got {found}")]
    PointCount {
        /// The required count.
        expected: usize,
        /// The count found.
        found: usize,
    },
    /// Knot slices of different lengths given to a spline constructor.
    #[error("spline knots: {times} times but {values} values")]
    LengthMismatch {
        /// Number of knot times.
        times: usize,
        /// Number of knot values.
        values: usize,
    },
    /// The period is not a finite positive number no longer than [`MAX_PERIOD`](crate::MAX_PERIOD).
    #[error(
        "period T = {period} s must be finite, > 0 and <= {} s",
        crate::MAX_PERIOD
    )]
    BadPeriod {
        /// The rejected period (s).
        period: f64,
    },
    /// A main point has a NaN or infinite field.
    #[error("main point {index}: `{field}` = {value} is not finite")]
    NonFinite {
        /// 1-based index of the main point.
        index: usize,
        /// `"t"`, `"x"` or `"z"`.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// A main-point time is outside `[0, T)`.
    #[error("main point {index}: t = {t} s is outside [0, T = {period} s)")]
    TimeOutOfRange {
        /// 1-based index of the main point.
        index: usize,
        /// Its time (s).
        t: f64,
        /// The period (s).
        period: f64,
    },
    /// Main-point times are not strictly increasing.
    #[error("main point {index}: t = {t} s is not after main point {} (t = {previous} s)", index - 1)]
    TimesNotIncreasing {
        /// 1-based index of the offending (later) main point.
        index: usize,
        /// Its time (s).
        t: f64,
        /// The previous point's time (s).
        previous: f64,
    },
    /// A foot position (main point, spline sample or IK query) is out of the leg's reach,
    /// `[|l_thigh − l_calf| + margin, l_thigh + l_calf − margin]`.
    #[error(
        "{at}: foot (x = {x:.4}, z = {z:.4}) m is {distance:.4} m from the thigh joint, \
         outside the reachable [{min:.4}, {max:.4}] m"
    )]
    OutOfReach {
        /// Where.
        at: Culprit,
        /// Foot x (m, thigh-joint frame).
        x: f64,
        /// Foot z (m, thigh-joint frame).
        z: f64,
        /// Its distance from the thigh joint (m).
        distance: f64,
        /// Smallest allowed distance (m).
        min: f64,
        /// Largest allowed distance (m).
        max: f64,
    },
    /// The IK solution violates a joint limit.
    #[error(
        "{at}: {joint} angle {value:.5} rad is outside its limits [{lower:.5}, {upper:.5}] rad"
    )]
    JointLimit {
        /// Where.
        at: Culprit,
        /// Which joint.
        joint: LegJoint,
        /// The IK angle (rad).
        value: f64,
        /// Lower limit (rad).
        lower: f64,
        /// Upper limit (rad).
        upper: f64,
    },
    /// `hip_splay` is not finite, or `±hip_splay` leaves the hip joint's limits.
    #[error(
        "hip_splay = {value} rad: both legs' hips (±hip_splay) must be finite and within [{lower}, {upper}] rad"
    )]
    BadHipSplay {
        /// The rejected splay (rad).
        value: f64,
        /// Lower hip limit (rad; −∞ when the value is not finite).
        lower: f64,
        /// Upper hip limit (rad).
        upper: f64,
    },
    /// The model does not have the two-link sagittal leg this crate assumes.
    #[error("leg `{leg}`: {message}")]
    Geometry {
        /// The leg prefix (`FR`, `FL`, `RR`, `RL`).
        leg: String,
        /// What is wrong.
        message: String,
    },
}

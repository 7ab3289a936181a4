//! Planar two-link inverse and forward kinematics of one A1 leg (3M-DRL Algorithm 1, the
//! "inverse kinematics" step that turns the spline foot trajectory into joint targets).
//!
//! # Frame and sign conventions
//!
//! The foot position `p = (x, z)` is expressed in the **thigh-joint frame** (`<leg>_upper_joint`
//! at its zero angle, which for the A1 is parallel to the trunk): `x` forward, `z` up, metres.
//! Both the thigh joint and the knee (`<leg>_lower_joint`, the A1 "calf" joint) rotate about
//! their **+y** axis (y points to the robot's left). At `(thigh, knee) = (0, 0)` the leg hangs
//! straight down, foot at `(0, −(l_thigh + l_calf))`.
//!
//! A rotation by `+θ` about `+y` maps `(x, z) ↦ (x cos θ + z sin θ, −x sin θ + z cos θ)`, so a
//! downward vector `(0, −1)` goes to `(−sin θ, −cos θ)`: **a positive angle swings a link that
//! points down toward −x (backward)**. The nominal A1 pose `(0.9, −1.8)`, viewed from the
//! robot's right side (x forward to the right, z up, +y into the page):
//!
//! ```text
//!             z ^
//!               |
//!     −x <------o------> +x (forward)   o thigh joint (pitch about +y)
//!              /
//!             /   thigh, l_thigh = 0.2 m, θ_thigh = +0.9: swung back-down
//!            o    knee
//!             \   calf, l_calf = 0.2 m, θ_knee = −1.8: bent the A1 way (knee behind the foot)
//!              \  absolute down-angle of the calf = θ_thigh + θ_knee = −0.9
//!               *  foot at (0, −0.4·cos 0.9) = (0, −0.2486) m, under the thigh joint
//! ```
//!
//! Forward kinematics (down-angles add along the chain):
//!
//! ```text
//! x = −l_thigh·sin θ_thigh − l_calf·sin(θ_thigh + θ_knee)
//! z = −l_thigh·cos θ_thigh − l_calf·cos(θ_thigh + θ_knee)
//! ```
//!
//! Inverse kinematics: `|p|² = l_t² + l_c² + 2·l_t·l_c·cos θ_knee`, and the **knee-backward
//! branch** `θ_knee = −acos(·) ∈ [−π, 0]` (the A1 calf limits `[−2.69653, −0.916298]` are all
//! negative). With `φ = atan2(−x, −z)` the down-angle of the foot and
//! `ψ = atan2(l_c·sin θ_knee, l_t + l_c·cos θ_knee)` the down-angle of the foot in the thigh
//! link's own frame, `θ_thigh = φ − ψ`, wrapped into `(−π, π]`.
//!
//! Everything is generic over [`Scalar`], so `f64` and num-dual numbers follow the same path
//! (for d(angles)/d(main points)).

use lunar_model::{JointType, Model, Scalar};
use nalgebra::Vector3;

use crate::error::{Culprit, LegJoint, MptgError};

/// Safety margin (m) kept from the workspace boundary when validating main points and spline
/// samples: a foot must lie in `[|l_thigh − l_calf| + REACH_MARGIN, l_thigh + l_calf −
/// REACH_MARGIN]` from the thigh joint. At the outer boundary the leg is singular (straight
/// knee, unbounded joint rates); at the inner one (folded leg) `atan2` is undefined. 1 mm is
/// far inside the A1 joint limits, which bind first (the knee limit −0.916 rad caps the reach at
/// 0.3588 m of the 0.4 m).
pub const REACH_MARGIN: f64 = 1e-3;

/// Rounding slack (m) tolerated by [`LegGeometry::ik`] at the exact workspace boundary.
const BOUNDARY_SLACK: f64 = 1e-12;

/// The sagittal two-link geometry and joint limits of one leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegGeometry {
    /// Thigh length: thigh joint → knee (m).
    pub l_thigh: f64,
    /// Calf length: knee → foot centre (m).
    pub l_calf: f64,
    /// Thigh-joint limits `(lower, upper)` (rad).
    pub thigh_limits: (f64, f64),
    /// Knee-joint limits `(lower, upper)` (rad).
    pub knee_limits: (f64, f64),
    /// Hip (ab/adduction) joint limits `(lower, upper)` (rad): bound `MainPoints::hip_splay`.
    pub hip_limits: (f64, f64),
}

impl Default for LegGeometry {
    /// [`LegGeometry::a1`].
    fn default() -> Self {
        Self::a1()
    }
}

impl LegGeometry {
    /// The A1 of `assets/a1/a1.urdf` (pybullet_data): thigh and calf 0.2 m, thigh limits
    /// `[−1.0471975512, 4.18879020479]`, calf (knee) limits `[−2.69653369433, −0.916297857297]`,
    /// hip limits `[−0.802851455917, 0.802851455917]` rad, digit for digit as in the URDF (so
    /// that `from_model` on it compares equal).
    // The URDF's literals (≈ −π/3, 4π/3), kept bit-identical to the file rather than exact π.
    #[allow(clippy::approx_constant)]
    pub fn a1() -> Self {
        Self {
            l_thigh: 0.2,
            l_calf: 0.2,
            thigh_limits: (-1.0471975512, 4.18879020479),
            knee_limits: (-2.69653369433, -0.916297857297),
            hip_limits: (-0.802851455917, 0.802851455917),
        }
    }

    /// Reads one leg from a model: the knee offset is the translation of `<leg>_lower_joint`'s
    /// placement in the thigh body, the foot offset that of frame `<leg>_toe` in the calf body;
    /// the lengths are their norms and the limits those of `<leg>_upper_joint`,
    /// `<leg>_lower_joint` and the thigh's parent joint `<leg>_hip_joint`.
    ///
    /// Checks the assumptions of the planar IK: both joints revolute about +y, the knee frame
    /// not rotated relative to the thigh, and both offsets along −z (horizontal components
    /// ≤ 1 µm); otherwise [`MptgError::Geometry`].
    pub fn from_model(model: &Model<f64>, leg: &str) -> Result<Self, MptgError> {
        let err = |message: String| MptgError::Geometry {
            leg: leg.to_string(),
            message,
        };
        let knee_name = format!("{leg}_lower_joint");
        let thigh_name = format!("{leg}_upper_joint");
        let toe_name = format!("{leg}_toe");
        let k = model
            .joint_index(&knee_name)
            .ok_or_else(|| err(format!("no joint `{knee_name}` in model `{}`", model.name)))?;
        let knee = &model.bodies[k];
        let thigh_idx = knee
            .parent
            .ok_or_else(|| err(format!("`{knee_name}` has no parent body")))?;
        let thigh = &model.bodies[thigh_idx];
        if thigh.joint_name != thigh_name {
            return Err(err(format!(
                "the parent of `{knee_name}` is carried by `{}`, expected `{thigh_name}`",
                thigh.joint_name
            )));
        }
        for body in [thigh, knee] {
            let ok = match body.joint {
                JointType::Revolute { axis } | JointType::Continuous { axis } => {
                    (axis - Vector3::y()).norm() < 1e-9
                }
                _ => false,
            };
            if !ok {
                return Err(err(format!(
                    "joint `{}` must be revolute about +y, found {:?}",
                    body.joint_name, body.joint
                )));
            }
        }
        if (knee.parent_from_joint.rotation - nalgebra::Matrix3::identity()).norm() > 1e-9 {
            return Err(err(format!(
                "`{knee_name}` is rotated relative to the thigh; the planar IK needs parallel axes"
            )));
        }
        let f = model
            .frame_index(&toe_name)
            .ok_or_else(|| err(format!("no frame `{toe_name}` in model `{}`", model.name)))?;
        let toe = &model.frames[f];
        if toe.body != k {
            return Err(err(format!(
                "frame `{toe_name}` is attached to body `{}`, not to the calf `{}`",
                model.bodies[toe.body].name, knee.name
            )));
        }
        let along_minus_z = |v: &Vector3<f64>, what: &str| {
            if v.x.abs() > 1e-6 || v.y.abs() > 1e-6 || v.z >= 0.0 {
                Err(err(format!(
                    "{what} offset ({:.6}, {:.6}, {:.6}) m is not along −z",
                    v.x, v.y, v.z
                )))
            } else {
                Ok(v.norm())
            }
        };
        let hip_name = format!("{leg}_hip_joint");
        let hip = thigh
            .parent
            .map(|i| &model.bodies[i])
            .filter(|b| b.joint_name == hip_name)
            .ok_or_else(|| err(format!("the thigh's parent joint is not `{hip_name}`")))?;
        let l_thigh = along_minus_z(&knee.parent_from_joint.translation, "knee")?;
        let l_calf = along_minus_z(&toe.body_from_frame.translation, "foot")?;
        Ok(Self {
            l_thigh,
            l_calf,
            thigh_limits: (thigh.limits.lower, thigh.limits.upper),
            knee_limits: (knee.limits.lower, knee.limits.upper),
            hip_limits: (hip.limits.lower, hip.limits.upper),
        })
    }

    /// The exact workspace annulus `(|l_thigh − l_calf|, l_thigh + l_calf)` (m).
    pub fn reach(&self) -> (f64, f64) {
        (
            (self.l_thigh - self.l_calf).abs(),
            self.l_thigh + self.l_calf,
        )
    }

    /// The annulus used for validation, shrunk by [`REACH_MARGIN`] on both sides (m).
    pub fn reach_with_margin(&self) -> (f64, f64) {
        let (lo, hi) = self.reach();
        (lo + REACH_MARGIN, hi - REACH_MARGIN)
    }

    /// Forward kinematics: foot `(x, z)` (m, thigh-joint frame) of `(thigh, knee)` (rad).
    /// The `f64` form of [`LegGeometry::fk_scalar`].
    pub fn fk(&self, thigh: f64, knee: f64) -> (f64, f64) {
        self.fk_scalar(thigh, knee)
    }

    /// Forward kinematics for any [`Scalar`] (see the module doc for the formula).
    pub fn fk_scalar<S: Scalar>(&self, thigh: S, knee: S) -> (S, S) {
        let (lt, lc) = (S::of(self.l_thigh), S::of(self.l_calf));
        let (s1, c1) = thigh.sin_cos();
        let (s12, c12) = (thigh + knee).sin_cos();
        (-(lt * s1 + lc * s12), -(lt * c1 + lc * c12))
    }

    /// Inverse kinematics, knee-backward branch: `(thigh, knee)` (rad) placing the foot at
    /// `p = (x, z)` (m, thigh-joint frame). The thigh angle is wrapped into `(−π, π]`, the knee
    /// is in `[−π, 0]`. Does not check joint limits (see [`LegGeometry::check_limits`]).
    /// The `f64` form of [`LegGeometry::ik_scalar`].
    ///
    /// Errors with [`MptgError::OutOfReach`] (culprit [`Culprit::Query`]) if `|p|` is outside
    /// the exact annulus [`LegGeometry::reach`] (plus 1e-12 m rounding slack) or not finite.
    pub fn ik(&self, p: (f64, f64)) -> Result<(f64, f64), MptgError> {
        self.ik_at(p, Culprit::Query)
    }

    /// [`LegGeometry::ik`] for any [`Scalar`]: with num-dual inputs the angles carry exact
    /// derivatives (branch decisions use only the primal part).
    pub fn ik_scalar<S: Scalar>(&self, p: (S, S)) -> Result<(S, S), MptgError> {
        self.ik_at(p, Culprit::Query)
    }

    /// [`LegGeometry::ik`] with the culprit to report on failure.
    pub(crate) fn ik_at<S: Scalar>(&self, p: (S, S), at: Culprit) -> Result<(S, S), MptgError> {
        let (x, z) = p;
        let d2 = x * x + z * z;
        let d = d2.sqrt().val();
        let (lo, hi) = self.reach();
        if !(d.is_finite() && d >= lo - BOUNDARY_SLACK && d <= hi + BOUNDARY_SLACK) {
            return Err(MptgError::OutOfReach {
                at,
                x: x.val(),
                z: z.val(),
                distance: d,
                min: lo,
                max: hi,
            });
        }
        Ok(self.ik_unchecked(x, z, d2))
    }

    /// IK with the distance clamped into the annulus (used on validated trajectories).
    pub(crate) fn ik_clamped<S: Scalar>(&self, p: (S, S)) -> (S, S) {
        let (x, z) = p;
        let (lo, hi) = self.reach();
        let d2 = x * x + z * z;
        let d = d2.val().sqrt();
        let d2 = if d > hi {
            S::of(hi * hi)
        } else if d < lo {
            S::of(lo * lo)
        } else {
            d2
        };
        self.ik_unchecked(x, z, d2)
    }

    fn ik_unchecked<S: Scalar>(&self, x: S, z: S, d2: S) -> (S, S) {
        let (lt, lc) = (S::of(self.l_thigh), S::of(self.l_calf));
        let mut c = (d2 - lt * lt - lc * lc) / (S::of(2.0) * lt * lc);
        if c.val() > 1.0 {
            c = S::one();
        } else if c.val() < -1.0 {
            c = -S::one();
        }
        let knee = -c.acos();
        let phi = (-x).atan2(-z);
        let psi = (lc * knee.sin()).atan2(lt + lc * knee.cos());
        let mut thigh = phi - psi;
        let pi = std::f64::consts::PI;
        if thigh.val() > pi {
            thigh -= S::of(2.0 * pi);
        } else if thigh.val() <= -pi {
            thigh += S::of(2.0 * pi);
        }
        (thigh, knee)
    }

    /// Checks `(thigh, knee)` against the joint limits; on violation returns the joint, value
    /// and limits as [`MptgError::JointLimit`] with culprit `at`.
    pub fn check_limits(&self, thigh: f64, knee: f64, at: Culprit) -> Result<(), MptgError> {
        for (joint, value, (lower, upper)) in [
            (LegJoint::Thigh, thigh, self.thigh_limits),
            (LegJoint::Knee, knee, self.knee_limits),
        ] {
            if !(value >= lower && value <= upper) {
                return Err(MptgError::JointLimit {
                    at,
                    joint,
                    value,
                    lower,
                    upper,
                });
            }
        }
        Ok(())
    }
}

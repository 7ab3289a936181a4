//! The generator itself: main points → periodic foot spline → two-link IK → the cyclic
//! joint-target prior `a_MPTG(t)` of 3M-DRL (Algorithm 1, eqs. 9–14).

use crate::error::MptgError;
use crate::ik::LegGeometry;
use crate::points::MainPoints;
use crate::spline::FootSpline;

/// Number of actuated A1 joints.
pub const N_JOINTS: usize = 12;

/// Leg order of [`Mptg::joint_targets`] (the URDF and `Model::joint_names` order).
pub const LEGS: [&str; 4] = ["FR", "FL", "RR", "RL"];

/// The hip ab/adduction target (rad) of leg `leg` (index into [`LEGS`]) for a splay `splay`
/// ([`MainPoints::hip_splay`]): outward, so −splay on the right legs (FR, RR: a positive
/// angle about the hip's +x axis swings the foot to +y, the robot's left) and +splay on the
/// left ones.
pub fn hip_target(leg: usize, splay: f64) -> f64 {
    if LEGS[leg].ends_with('R') {
        -splay
    } else {
        splay
    }
}

/// One sample of the generated trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time within the period (s).
    pub t: f64,
    /// Foot x in the thigh-joint frame (m, forward).
    pub x: f64,
    /// Foot z in the thigh-joint frame (m, up).
    pub z: f64,
    /// Thigh-joint angle (rad).
    pub thigh: f64,
    /// Knee-joint angle (rad).
    pub knee: f64,
}

/// The main-point trajectory generator (3M-DRL Algorithm 1): a validated periodic foot
/// spline and the leg geometry that turns it into joint targets.
#[derive(Clone, Debug, PartialEq)]
pub struct Mptg {
    points: MainPoints,
    geometry: LegGeometry,
    spline: FootSpline<f64>,
}

impl Mptg {
    /// Builds and validates the generator ([`MainPoints::validate`]: structure, main points and
    /// spline samples at ≤ 1 ms spacing within reach and joint limits).
    pub fn new(points: MainPoints, geometry: LegGeometry) -> Result<Self, MptgError> {
        let spline = points.validated_spline(&geometry)?;
        Ok(Self {
            points,
            geometry,
            spline,
        })
    }

    /// The default A1 lunar jump: [`MainPoints::default_a1`] with [`LegGeometry::a1`].
    pub fn default_a1() -> Result<Self, MptgError> {
        Self::new(MainPoints::default_a1(), LegGeometry::a1())
    }

    /// The main points.
    pub fn points(&self) -> &MainPoints {
        &self.points
    }

    /// The leg geometry.
    pub fn geometry(&self) -> &LegGeometry {
        &self.geometry
    }

    /// The foot spline (3M-DRL Algorithm 1, eqs. 9–12).
    pub fn spline(&self) -> &FootSpline<f64> {
        &self.spline
    }

    /// The period `T` (s).
    pub fn period(&self) -> f64 {
        self.points.period
    }

    /// Phase `(t mod T) / T ∈ [0, 1)` (any real `t`, negative included).
    pub fn phase(&self, t: f64) -> f64 {
        let p = t.rem_euclid(self.period()) / self.period();
        if p >= 1.0 { 0.0 } else { p }
    }

    /// Foot position `(x, z)` (m, thigh-joint frame) at `t` (wrapped).
    pub fn foot(&self, t: f64) -> (f64, f64) {
        self.spline.position(t)
    }

    /// `(thigh, knee)` (rad) at `t` (wrapped), by the two-link IK (3M-DRL Algorithm 1,
    /// eqs. 13–14). Infallible: the trajectory was validated on a ≤ 1 ms grid with a
    /// [`REACH_MARGIN`](crate::REACH_MARGIN) from the workspace boundary; between grid points
    /// the foot distance is clamped into the workspace, never extrapolated.
    pub fn leg_angles(&self, t: f64) -> (f64, f64) {
        self.geometry.ik_clamped(self.spline.position(t))
    }

    /// `n` samples at `t_k = k·T/n`, `k = 0..n` (Δt = T/n); empty for `n = 0`.
    pub fn sample(&self, n: usize) -> Vec<Sample> {
        (0..n)
            .map(|k| {
                let t = self.period() * k as f64 / n as f64;
                let (x, z) = self.foot(t);
                let (thigh, knee) = self.leg_angles(t);
                Sample {
                    t,
                    x,
                    z,
                    thigh,
                    knee,
                }
            })
            .collect()
    }

    /// The cyclic prior `a_MPTG(t)` (3M-DRL Algorithm 1 output) for the A1 in the model's joint
    /// order: legs [`LEGS`] = FR, FL, RR, RL, each `(hip, thigh, knee)`; the hips at
    /// [`hip_target`] (0 by default, as in the paper) and all four legs alike (a synchronous
    /// "pronk" jump).
    pub fn joint_targets(&self, t: f64) -> [f64; N_JOINTS] {
        let (thigh, knee) = self.leg_angles(t);
        let mut q = [0.0; N_JOINTS];
        for leg in 0..LEGS.len() {
            q[3 * leg] = hip_target(leg, self.points.hip_splay);
            q[3 * leg + 1] = thigh;
            q[3 * leg + 2] = knee;
        }
        q
    }
}

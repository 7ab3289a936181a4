//! The parameter vector θ and an MPTG generic over the scalar w.r.t. the main points.
//!
//! θ stacks the main-point times `t_1..t_6` (s) and, for
//! [`ParamSet::TimesAndPositions`], then `x_1..x_6` and `z_1..z_6` (m): 6 or 18 entries. The
//! period `T` is fixed. [`GenericMptg`] rebuilds the periodic spline of 3M-DRL Algorithm 1
//! (eqs. 9–12) from `S`-valued knots with [`FootSpline::with_interpolant`] and applies the two-link IK
//! ([`LegGeometry`], eqs. 13–14) in `S`, so a dual-number θ gives exact
//! `∂a_MPTG(t)/∂θ`.

use lunar_model::Scalar;
use lunar_mptg::{
    FootSpline, LEGS, LegGeometry, MainPoint, MainPoints, N_JOINTS, N_MAIN_POINTS, hip_target,
};
use serde::{Deserialize, Serialize};

use crate::error::OptError;

/// Which main-point coordinates are decision variables.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ParamSet {
    /// The six times (6 parameters).
    #[default]
    Times,
    /// Times, then x, then z (18 parameters).
    TimesAndPositions,
}

impl ParamSet {
    /// Number of parameters.
    pub fn len(self) -> usize {
        match self {
            ParamSet::Times => N_MAIN_POINTS,
            ParamSet::TimesAndPositions => 3 * N_MAIN_POINTS,
        }
    }

    /// Always false (a parameterisation has at least the six times).
    pub fn is_empty(self) -> bool {
        false
    }

    /// TOML name.
    pub fn name(self) -> &'static str {
        match self {
            ParamSet::Times => "times",
            ParamSet::TimesAndPositions => "times_and_positions",
        }
    }

    /// θ of `points`.
    pub fn theta(self, points: &MainPoints) -> Vec<f64> {
        let mut th: Vec<f64> = points.points.iter().map(|p| p.t).collect();
        if self == ParamSet::TimesAndPositions {
            th.extend(points.points.iter().map(|p| p.x));
            th.extend(points.points.iter().map(|p| p.z));
        }
        th
    }

    /// `base` with θ's coordinates substituted.
    pub fn apply(self, base: &MainPoints, theta: &[f64]) -> Result<MainPoints, OptError> {
        self.check_len(theta.len())?;
        let n = N_MAIN_POINTS;
        let points = (0..n)
            .map(|i| {
                let p = base.points[i];
                match self {
                    ParamSet::Times => MainPoint { t: theta[i], ..p },
                    ParamSet::TimesAndPositions => MainPoint {
                        t: theta[i],
                        x: theta[n + i],
                        z: theta[2 * n + i],
                    },
                }
            })
            .collect();
        Ok(MainPoints {
            period: base.period,
            interpolant: base.interpolant,
            points,
            hip_splay: base.hip_splay,
        })
    }

    /// Whether entry `i` of θ is a time (else a position).
    pub fn is_time(self, i: usize) -> bool {
        i < N_MAIN_POINTS
    }

    /// A readable label of entry `i` (`t3`, `x1`, `z6`).
    pub fn label(self, i: usize) -> String {
        let c = ["t", "x", "z"][i / N_MAIN_POINTS];
        format!("{c}{}", i % N_MAIN_POINTS + 1)
    }

    pub(crate) fn check_len(self, got: usize) -> Result<(), OptError> {
        if got != self.len() {
            return Err(OptError::ParamCount {
                param: self.name(),
                expected: self.len(),
                got,
            });
        }
        Ok(())
    }
}

/// The MPTG with `S`-valued main points: joint targets `a_MPTG(t)` whose derivative parts are
/// `∂a/∂θ` (3M-DRL Algorithm 1). Built per evaluation of the objective.
#[derive(Clone, Debug)]
pub struct GenericMptg<S: Scalar> {
    spline: FootSpline<S>,
    geometry: LegGeometry,
    /// `base.hip_splay` (rad; not a parameter).
    hip_splay: f64,
}

impl<S: Scalar> GenericMptg<S> {
    /// The generator for `base` with θ substituted (`theta` already seeded by the caller).
    /// Structural errors (order, range) come from [`FootSpline::new`].
    pub fn new(
        set: ParamSet,
        base: &MainPoints,
        theta: &[S],
        geometry: LegGeometry,
    ) -> Result<Self, OptError> {
        set.check_len(theta.len())?;
        let n = N_MAIN_POINTS;
        if base.points.len() != n {
            return Err(OptError::Mptg(lunar_mptg::MptgError::PointCount {
                expected: n,
                found: base.points.len(),
            }));
        }
        let t: Vec<S> = theta[..n].to_vec();
        let (x, z): (Vec<S>, Vec<S>) = match set {
            ParamSet::Times => (
                base.points.iter().map(|p| S::of(p.x)).collect(),
                base.points.iter().map(|p| S::of(p.z)).collect(),
            ),
            ParamSet::TimesAndPositions => (theta[n..2 * n].to_vec(), theta[2 * n..].to_vec()),
        };
        let spline =
            FootSpline::with_interpolant(base.interpolant, S::of(base.period), &t, &x, &z)?;
        Ok(Self {
            spline,
            geometry,
            hip_splay: base.hip_splay,
        })
    }

    /// The foot spline.
    pub fn spline(&self) -> &FootSpline<S> {
        &self.spline
    }

    /// Joint targets at time `t` (s, wrapped into the period) in the model's joint order
    /// (legs [`LEGS`], each hip, thigh, knee; the hips at [`hip_target`]), into `out` (length
    /// [`N_JOINTS`]).
    /// Errors if the foot leaves the leg's reach.
    pub fn joint_targets(&self, t: f64, out: &mut [S]) -> Result<(), OptError> {
        self.joint_targets_at(S::of(t), out)
    }

    /// [`GenericMptg::joint_targets`] at an `S`-valued time (a time that depends on θ, such
    /// as the touchdown clock's hold at `t_5`).
    pub fn joint_targets_at(&self, t: S, out: &mut [S]) -> Result<(), OptError> {
        let (thigh, knee) = self.spline.angles(&self.geometry, t)?;
        debug_assert_eq!(out.len(), N_JOINTS);
        for leg in 0..LEGS.len() {
            out[3 * leg] = S::of(hip_target(leg, self.hip_splay));
            out[3 * leg + 1] = thigh;
            out[3 * leg + 2] = knee;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lunar_mptg::Mptg;

    #[test]
    fn theta_round_trips_and_labels() {
        let p = MainPoints::default_a1();
        for set in [ParamSet::Times, ParamSet::TimesAndPositions] {
            let th = set.theta(&p);
            assert_eq!(th.len(), set.len());
            assert_eq!(set.apply(&p, &th).unwrap(), p);
        }
        assert_eq!(ParamSet::TimesAndPositions.label(13), "z2");
        let err = ParamSet::Times
            .apply(&p, &[0.0; 5])
            .unwrap_err()
            .to_string();
        assert!(err.contains("needs 6"), "{err}");
    }

    /// In f64 the generic prior is the MPTG's own (`Mptg::joint_targets`), to 1e-12 rad, hips
    /// included (a splayed set).
    #[test]
    fn generic_prior_equals_the_mptg() {
        let p = MainPoints {
            hip_splay: 0.15,
            ..MainPoints::default_a1()
        };
        let m = Mptg::new(p.clone(), LegGeometry::a1()).unwrap();
        let set = ParamSet::TimesAndPositions;
        let g = GenericMptg::<f64>::new(set, &p, &set.theta(&p), LegGeometry::a1()).unwrap();
        let mut out = [0.0; N_JOINTS];
        for k in 0..300 {
            let t = k as f64 * 0.01;
            g.joint_targets(t, &mut out).unwrap();
            for (a, b) in out.iter().zip(m.joint_targets(t)) {
                assert!((a - b).abs() < 1e-12, "t = {t}: {a} vs {b}");
            }
        }
    }
}

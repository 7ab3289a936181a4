//! The parameter vector θ and an MPTG generic over the scalar w.r.t. the main points.
//!
//! θ stacks the main-point times `t_1..t_6` (s) and, for
//! [`ParamSet::TimesAndPositions`], then `x_1..x_6` and `z_1..z_6` (m): 6 or 18 entries; for
//! [`ParamSet::PerLeg`] every leg has its own 18 (legs in [`LEGS`] order, 72 entries). The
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
    /// Each leg its own times, x and z (72 parameters, leg-major in [`LEGS`] order, each leg as
    /// [`ParamSet::TimesAndPositions`]). The prior clock (its touchdown hold at `t_5`) runs on
    /// the first leg's times; every leg's spline is read at that clock's τ. For gradient
    /// studies (the adjoint's cost at many parameters); the SCP refuses it.
    PerLeg,
}

impl ParamSet {
    /// Number of parameters.
    pub fn len(self) -> usize {
        match self {
            ParamSet::Times => N_MAIN_POINTS,
            ParamSet::TimesAndPositions => 3 * N_MAIN_POINTS,
            ParamSet::PerLeg => 3 * N_MAIN_POINTS * LEGS.len(),
        }
    }

    /// Number of legs with their own main points (1, or 4 for [`ParamSet::PerLeg`]).
    pub fn legs(self) -> usize {
        match self {
            ParamSet::PerLeg => LEGS.len(),
            _ => 1,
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
            ParamSet::PerLeg => "per_leg",
        }
    }

    /// θ of `points`.
    pub fn theta(self, points: &MainPoints) -> Vec<f64> {
        let mut th: Vec<f64> = Vec::with_capacity(self.len());
        for _ in 0..self.legs() {
            th.extend(points.points.iter().map(|p| p.t));
            if self != ParamSet::Times {
                th.extend(points.points.iter().map(|p| p.x));
                th.extend(points.points.iter().map(|p| p.z));
            }
        }
        th
    }

    /// `base` with θ's coordinates substituted (for [`ParamSet::PerLeg`], the first leg's:
    /// the points the clock runs on).
    pub fn apply(self, base: &MainPoints, theta: &[f64]) -> Result<MainPoints, OptError> {
        self.check_len(theta.len())?;
        let n = N_MAIN_POINTS;
        let points = (0..n)
            .map(|i| {
                let p = base.points[i];
                match self {
                    ParamSet::Times => MainPoint { t: theta[i], ..p },
                    ParamSet::TimesAndPositions | ParamSet::PerLeg => MainPoint {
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
        i % (3 * N_MAIN_POINTS) < N_MAIN_POINTS
    }

    /// The leg whose main points entry `i` moves (`None`: every leg's).
    pub fn leg_of(self, i: usize) -> Option<usize> {
        (self == ParamSet::PerLeg).then_some(i / (3 * N_MAIN_POINTS))
    }

    /// A readable label of entry `i` (`t3`, `x1`, `z6`; per leg `FR.t3`).
    pub fn label(self, i: usize) -> String {
        let k = i % (3 * N_MAIN_POINTS);
        let c = ["t", "x", "z"][k / N_MAIN_POINTS];
        let own = format!("{c}{}", k % N_MAIN_POINTS + 1);
        match self.leg_of(i) {
            Some(leg) => format!("{}.{own}", LEGS[leg]),
            None => own,
        }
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
    /// One spline, or one per leg ([`ParamSet::PerLeg`]).
    splines: Vec<FootSpline<S>>,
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
        let mut splines = Vec::with_capacity(set.legs());
        for own in theta.chunks(set.len() / set.legs()) {
            let t: Vec<S> = own[..n].to_vec();
            let (x, z): (Vec<S>, Vec<S>) = match set {
                ParamSet::Times => (
                    base.points.iter().map(|p| S::of(p.x)).collect(),
                    base.points.iter().map(|p| S::of(p.z)).collect(),
                ),
                _ => (own[n..2 * n].to_vec(), own[2 * n..].to_vec()),
            };
            splines.push(FootSpline::with_interpolant(
                base.interpolant,
                S::of(base.period),
                &t,
                &x,
                &z,
            )?);
        }
        Ok(Self {
            splines,
            geometry,
            hip_splay: base.hip_splay,
        })
    }

    /// The foot spline (the first leg's for [`ParamSet::PerLeg`]).
    pub fn spline(&self) -> &FootSpline<S> {
        &self.splines[0]
    }

    /// Thigh and knee targets of `leg` at an `S`-valued time.
    pub fn leg_angles_at(&self, leg: usize, t: S) -> Result<(S, S), OptError> {
        let spline = &self.splines[leg.min(self.splines.len() - 1)];
        Ok(spline.angles(&self.geometry, t)?)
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
        debug_assert_eq!(out.len(), N_JOINTS);
        let mut angles = self.splines[0].angles(&self.geometry, t)?;
        for leg in 0..LEGS.len() {
            if leg > 0 && self.splines.len() > 1 {
                angles = self.splines[leg].angles(&self.geometry, t)?;
            }
            out[3 * leg] = S::of(hip_target(leg, self.hip_splay));
            out[3 * leg + 1] = angles.0;
            out[3 * leg + 2] = angles.1;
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
        for set in [
            ParamSet::Times,
            ParamSet::TimesAndPositions,
            ParamSet::PerLeg,
        ] {
            let th = set.theta(&p);
            assert_eq!(th.len(), set.len());
            assert_eq!(set.apply(&p, &th).unwrap(), p);
        }
        assert_eq!(ParamSet::TimesAndPositions.label(13), "z2");
        assert_eq!(ParamSet::PerLeg.len(), 72);
        assert_eq!(ParamSet::PerLeg.label(18 + 13), format!("{}.z2", LEGS[1]));
        assert!(ParamSet::PerLeg.is_time(18 + 5) && !ParamSet::PerLeg.is_time(18 + 6));
        let err = ParamSet::Times
            .apply(&p, &[0.0; 5])
            .unwrap_err()
            .to_string();
        assert!(err.contains("needs 6"), "{err}");
    }

    /// In f64 the generic prior is the MPTG's own (`Mptg::joint_targets`), to 1e-12 rad, hips
    /// included (a splayed set), for every parameter set (per leg: four copies of the points).
    #[test]
    fn generic_prior_equals_the_mptg() {
        let p = MainPoints {
            hip_splay: 0.15,
            ..MainPoints::default_a1()
        };
        let m = Mptg::new(p.clone(), LegGeometry::a1()).unwrap();
        for set in [ParamSet::TimesAndPositions, ParamSet::PerLeg] {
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

    /// Per leg, moving one leg's main point moves that leg's targets only.
    #[test]
    fn per_leg_points_move_their_own_leg() {
        let p = MainPoints::default_a1();
        let set = ParamSet::PerLeg;
        let mut th = set.theta(&p);
        th[2 * 18 + 6 + 2] += 0.01; // leg 2's x3
        let g = GenericMptg::<f64>::new(set, &p, &th, LegGeometry::a1()).unwrap();
        let m = Mptg::new(p, LegGeometry::a1()).unwrap();
        let t = 0.55;
        let mut out = [0.0; N_JOINTS];
        g.joint_targets(t, &mut out).unwrap();
        let reference = m.joint_targets(t);
        for j in 0..N_JOINTS {
            let moved = (out[j] - reference[j]).abs() > 1e-9;
            assert_eq!(
                moved,
                j / 3 == 2 && j % 3 != 0,
                "joint {j}: {} vs {}",
                out[j],
                reference[j]
            );
        }
    }
}

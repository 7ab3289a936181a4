//! Periodic cubic splines through the main points (3M-DRL Algorithm 1, eqs. 9–12: the foot
//! trajectory `x(t)`, `z(t)` interpolating `ftr0` over one period `T`).
//!
//! A periodic cubic spline through knots `(t_i, y_i)`, `0 ≤ t_1 < … < t_n < T`, is C² on the
//! circle `[0, T)`: the last segment runs from `t_n` to `t_1 + T` back to `y_1`, so the value
//! at `t = T` equals the value at `t = 0` and the first and second derivatives match across the
//! seam. With `h_i = t_{i+1} − t_i` (cyclically, `h_n = t_1 + T − t_n`) and the knot second
//! derivatives `M_i`, C¹ continuity at each knot gives the cyclic tridiagonal system
//!
//! ```text
//! h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 [(y_{i+1} − y_i)/h_i − (y_i − y_{i−1})/h_{i−1}]
//! ```
//!
//! (indices mod n). It is strictly diagonally dominant for `h_i > 0`, so it is solved once at
//! construction by dense Gaussian elimination without pivoting (n = 6 in the paper).
//!
//! Everything is generic over [`Scalar`]: with num-dual numbers seeded on a knot time or value
//! the spline carries exact derivatives w.r.t. the main points.

use lunar_model::Scalar;

use crate::error::{Culprit, MptgError};
use crate::ik::LegGeometry;
use crate::points::MainPoints;

/// A periodic C² cubic spline `y(t)` with period `T` (3M-DRL Algorithm 1, eqs. 9–12).
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicSpline<S: Scalar> {
    period: S,
    times: Vec<S>,
    values: Vec<S>,
    /// Second derivatives at the knots.
    curvature: Vec<S>,
}

/// Value and first two time derivatives of a spline at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SplinePoint<S: Scalar> {
    /// `y(t)`.
    pub value: S,
    /// `dy/dt`.
    pub d1: S,
    /// `d²y/dt²`.
    pub d2: S,
}

/// Checks period and knot times: T finite > 0, n ≥ 2, times finite, in [0, T), increasing.
fn check_knots<S: Scalar>(period: S, times: &[S], values: &[S]) -> Result<(), MptgError> {
    let p = period.val();
    if !(p.is_finite() && p > 0.0) {
        return Err(MptgError::BadPeriod { period: p });
    }
    if times.len() != values.len() {
        return Err(MptgError::LengthMismatch {
            times: times.len(),
            values: values.len(),
        });
    }
    if times.len() < 2 {
        return Err(MptgError::PointCount {
            expected: 2,
            found: times.len(),
        });
    }
    for (i, (t, y)) in times.iter().zip(values).enumerate() {
        for (field, v) in [("t", t.val()), ("value", y.val())] {
            if !v.is_finite() {
                return Err(MptgError::NonFinite {
                    index: i + 1,
                    field,
                    value: v,
                });
            }
        }
        let tv = t.val();
        if !(0.0..p).contains(&tv) {
            return Err(MptgError::TimeOutOfRange {
                index: i + 1,
                t: tv,
                period: p,
            });
        }
        if i > 0 && tv <= times[i - 1].val() {
            return Err(MptgError::TimesNotIncreasing {
                index: i + 1,
                t: tv,
                previous: times[i - 1].val(),
            });
        }
    }
    Ok(())
}

impl<S: Scalar> PeriodicSpline<S> {
    /// The periodic spline through `(times[i], values[i])` with period `period`.
    ///
    /// Requires `n ≥ 2` knots, a finite `period > 0`, finite values and strictly increasing
    /// times in `[0, period)`; errors name the 1-based knot index.
    pub fn new(period: S, times: &[S], values: &[S]) -> Result<Self, MptgError> {
        check_knots(period, times, values)?;
        let n = times.len();
        let h: Vec<S> = (0..n)
            .map(|i| {
                if i + 1 < n {
                    times[i + 1] - times[i]
                } else {
                    times[0] + period - times[n - 1]
                }
            })
            .collect();
        let slope: Vec<S> = (0..n)
            .map(|i| (values[(i + 1) % n] - values[i]) / h[i])
            .collect();
        // Dense cyclic system; `+=` so that n = 2 (both neighbours the same knot) is right.
        let mut a = vec![vec![S::zero(); n]; n];
        let mut b = vec![S::zero(); n];
        let six = S::of(6.0);
        for i in 0..n {
            let im = (i + n - 1) % n;
            let ip = (i + 1) % n;
            a[i][im] += h[im];
            a[i][i] += S::of(2.0) * (h[im] + h[i]);
            a[i][ip] += h[i];
            b[i] = six * (slope[i] - slope[im]);
        }
        let curvature = solve_diagonally_dominant(a, b);
        Ok(Self {
            period,
            times: times.to_vec(),
            values: values.to_vec(),
            curvature,
        })
    }

    /// The period `T` (s).
    pub fn period(&self) -> S {
        self.period
    }

    /// The knot times `t_i` (s).
    pub fn times(&self) -> &[S] {
        &self.times
    }

    /// The knot values `y_i`.
    pub fn values(&self) -> &[S] {
        &self.values
    }

    /// The knot second derivatives `M_i` (solution of the cyclic system).
    pub fn knot_curvatures(&self) -> &[S] {
        &self.curvature
    }

    /// `y(t)`; `t` is wrapped into the period (any real `t`, negative included).
    pub fn value(&self, t: S) -> S {
        self.eval(t).value
    }

    /// `dy/dt` at `t` (wrapped).
    pub fn d1(&self, t: S) -> S {
        self.eval(t).d1
    }

    /// `d²y/dt²` at `t` (wrapped).
    pub fn d2(&self, t: S) -> S {
        self.eval(t).d2
    }

    /// Value and first two derivatives at `t`, wrapped into the period: `t − T·⌊t/T⌋`
    /// (the floor is taken on the primal part, so a dual `t` keeps `d/dt = 1`).
    pub fn eval(&self, t: S) -> SplinePoint<S> {
        let n = self.times.len();
        let period = self.period;
        let k = (t.val() / period.val()).floor();
        let mut tw = t - period * S::of(k);
        // Guard rounding: keep the wrapped time in [0, T).
        if tw.val() >= period.val() {
            tw -= period;
        } else if tw.val() < 0.0 {
            tw += period;
        }
        // Segment i runs from t_i to t_{i+1} (the last from t_n to t_1 + T).
        let (i, tw) = if tw.val() < self.times[0].val() {
            (n - 1, tw + period)
        } else {
            let i = self.times.partition_point(|ti| ti.val() <= tw.val()) - 1;
            (i, tw)
        };
        let j = (i + 1) % n;
        let t0 = self.times[i];
        let t1 = if j == 0 {
            self.times[0] + period
        } else {
            self.times[j]
        };
        let h = t1 - t0;
        let (y0, y1) = (self.values[i], self.values[j]);
        let (m0, m1) = (self.curvature[i], self.curvature[j]);
        let a = (t1 - tw) / h;
        let b = (tw - t0) / h;
        let six = S::of(6.0);
        let one = S::one();
        let three = S::of(3.0);
        let value = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / six;
        let d1 = (y1 - y0) / h - (three * a * a - one) * h * m0 / six
            + (three * b * b - one) * h * m1 / six;
        let d2 = a * m0 + b * m1;
        SplinePoint { value, d1, d2 }
    }
}

/// Gaussian elimination without pivoting for a strictly diagonally dominant system.
fn solve_diagonally_dominant<S: Scalar>(mut a: Vec<Vec<S>>, mut b: Vec<S>) -> Vec<S> {
    let n = b.len();
    for k in 0..n {
        for r in k + 1..n {
            let f = a[r][k] / a[k][k];
            for c in k..n {
                let akc = a[k][c];
                a[r][c] -= f * akc;
            }
            let bk = b[k];
            b[r] -= f * bk;
        }
    }
    let mut x = vec![S::zero(); n];
    for k in (0..n).rev() {
        let mut s = b[k];
        for c in k + 1..n {
            s -= a[k][c] * x[c];
        }
        x[k] = s / a[k][k];
    }
    x
}

/// The foot trajectory of 3M-DRL Algorithm 1: two periodic splines `x(t)`, `z(t)` sharing the
/// main-point times and period (foot in the thigh-joint frame, m).
#[derive(Clone, Debug, PartialEq)]
pub struct FootSpline<S: Scalar> {
    /// `x(t)` (m, forward).
    pub x: PeriodicSpline<S>,
    /// `z(t)` (m, up).
    pub z: PeriodicSpline<S>,
}

impl<S: Scalar> FootSpline<S> {
    /// The splines through `(t_i, x_i)` and `(t_i, z_i)` with period `period`. Any number
    /// n ≥ 2 of knots (the paper's six are enforced by [`MainPoints::validate_structure`]).
    pub fn new(period: S, t: &[S], x: &[S], z: &[S]) -> Result<Self, MptgError> {
        Ok(Self {
            x: PeriodicSpline::new(period, t, x)?,
            z: PeriodicSpline::new(period, t, z)?,
        })
    }

    /// The splines through a set of main points, converted to `S` with `S::of`
    /// (derivative parts zero; build from slices with [`FootSpline::new`] to seed them).
    pub fn from_main_points(points: &MainPoints) -> Result<Self, MptgError> {
        let t: Vec<S> = points.points.iter().map(|p| S::of(p.t)).collect();
        let x: Vec<S> = points.points.iter().map(|p| S::of(p.x)).collect();
        let z: Vec<S> = points.points.iter().map(|p| S::of(p.z)).collect();
        Self::new(S::of(points.period), &t, &x, &z)
    }

    /// The period `T` (s).
    pub fn period(&self) -> S {
        self.x.period()
    }

    /// Foot position `(x(t), z(t))` (m), `t` wrapped into the period.
    pub fn position(&self, t: S) -> (S, S) {
        (self.x.value(t), self.z.value(t))
    }

    /// Foot velocity `(ẋ(t), ż(t))` (m/s).
    pub fn velocity(&self, t: S) -> (S, S) {
        (self.x.d1(t), self.z.d1(t))
    }

    /// Foot acceleration `(ẍ(t), z̈(t))` (m/s²).
    pub fn acceleration(&self, t: S) -> (S, S) {
        (self.x.d2(t), self.z.d2(t))
    }

    /// Joint angles `(thigh, knee)` (rad) at `t` by the two-link IK of `geometry`
    /// (3M-DRL Algorithm 1, the IK step producing `a_MPTG(t)`); the spline-then-IK chain that an
    /// optimizer differentiates w.r.t. the main points. Errors if the foot is out of reach.
    pub fn angles(&self, geometry: &LegGeometry, t: S) -> Result<(S, S), MptgError> {
        geometry.ik_at(self.position(t), Culprit::Sample { t: t.val() })
    }
}

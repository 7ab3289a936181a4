//! Periodic interpolants through the main points (3M-DRL Algorithm 1, eqs. 9–12: the foot
//! trajectory `x(t)`, `z(t)` through `ftr0` over one period `T`), in Hermite form: a cubic per
//! segment fixed by the knot values `y_i` and knot slopes `d_i`. Two ways to choose the slopes
//! ([`Interpolant`]):
//!
//! - **`cubic`** (the paper's): the periodic C² cubic spline. On the circle `[0, T)` the last
//!   segment runs from `t_n` to `t_1 + T` back to `y_1`. With `h_i = t_{i+1} − t_i`
//!   (cyclically, `h_n = t_1 + T − t_n`) and the knot second derivatives `M_i`, C¹ continuity
//!   at each knot gives the cyclic tridiagonal system
//!
//!   ```text
//!   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 [(y_{i+1} − y_i)/h_i − (y_i − y_{i−1})/h_{i−1}]
//!   ```
//!
//!   (indices mod n), strictly diagonally dominant for `h_i > 0`, solved once by Gaussian
//!   elimination without pivoting; then `d_i = δ_i − h_i (2M_i + M_{i+1})/6` with
//!   `δ_i = (y_{i+1} − y_i)/h_i`. It overshoots: between knots it can swing well past them
//!   (the default A1 squat bottoms 8 cm below its main point).
//! - **`pchip`**: the periodic shape-preserving C¹ Hermite interpolant (Fritsch & Carlson 1980;
//!   Fritsch & Butland's weighted harmonic mean, as SciPy's `PchipInterpolator`): `d_i = 0`
//!   where the data turn (`δ_{i−1}·δ_i ≤ 0`), else
//!   `d_i = (w₁ + w₂) / (w₁/δ_{i−1} + w₂/δ_i)` with `w₁ = 2h_i + h_{i−1}`, `w₂ = h_i + 2h_{i−1}`.
//!   Each segment is monotone between its knots, so every extreme of the trajectory is a main
//!   point: what the main points say is what the legs do.
//!
//! Everything is generic over [`Scalar`]: with num-dual numbers seeded on a knot time or value
//! the spline carries exact derivatives w.r.t. the main points (pchip's branch is taken on the
//! primal values; it is differentiable wherever no `δ` changes sign).

use lunar_model::Scalar;
use serde::{Deserialize, Serialize};

use crate::error::{Culprit, MptgError};
use crate::ik::LegGeometry;
use crate::points::MainPoints;

/// How the knot slopes of a [`PeriodicSpline`] are chosen (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Interpolant {
    /// The periodic C² cubic spline (3M-DRL Algorithm 1); may overshoot the main points.
    #[default]
    Cubic,
    /// The periodic shape-preserving C¹ Hermite interpolant (Fritsch–Carlson): no overshoot.
    Pchip,
}

impl Interpolant {
    /// `cubic` or `pchip` (the TOML value).
    pub fn name(self) -> &'static str {
        match self {
            Interpolant::Cubic => "cubic",
            Interpolant::Pchip => "pchip",
        }
    }
}

/// A periodic piecewise-cubic `y(t)` with period `T` through knots (3M-DRL Algorithm 1,
/// eqs. 9–12), C² ([`Interpolant::Cubic`]) or shape-preserving C¹ ([`Interpolant::Pchip`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicSpline<S: Scalar> {
    kind: Interpolant,
    period: S,
    times: Vec<S>,
    values: Vec<S>,
    /// First derivatives `d_i` at the knots (the Hermite form of every segment).
    slopes: Vec<S>,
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
    /// The periodic C² cubic spline through `(times[i], values[i])` with period `period`
    /// ([`Interpolant::Cubic`]; see [`PeriodicSpline::with_interpolant`]).
    pub fn new(period: S, times: &[S], values: &[S]) -> Result<Self, MptgError> {
        Self::with_interpolant(Interpolant::Cubic, period, times, values)
    }

    /// The periodic interpolant `kind` through `(times[i], values[i])` with period `period`.
    ///
    /// Requires `n ≥ 2` knots, a finite `period > 0`, finite values and strictly increasing
    /// times in `[0, period)`; errors name the 1-based knot index.
    pub fn with_interpolant(
        kind: Interpolant,
        period: S,
        times: &[S],
        values: &[S],
    ) -> Result<Self, MptgError> {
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
        let slopes = match kind {
            Interpolant::Cubic => cubic_slopes(&h, &slope),
            Interpolant::Pchip => pchip_slopes(&h, &slope),
        };
        Ok(Self {
            kind,
            period,
            times: times.to_vec(),
            values: values.to_vec(),
            slopes,
        })
    }

    /// Which interpolant.
    pub fn interpolant(&self) -> Interpolant {
        self.kind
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

    /// The knot slopes `d_i` (the first derivative at each knot).
    pub fn knot_slopes(&self) -> &[S] {
        &self.slopes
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
        let (d0, d1) = (self.slopes[i], self.slopes[j]);
        // Cubic Hermite in u = (t − t0)/h: y = h00 y0 + h10 h d0 + h01 y1 + h11 h d1.
        let u = (tw - t0) / h;
        let (one, two, three, six) = (S::one(), S::of(2.0), S::of(3.0), S::of(6.0));
        let u2 = u * u;
        let u3 = u2 * u;
        let h00 = two * u3 - three * u2 + one;
        let h10 = u3 - two * u2 + u;
        let h01 = three * u2 - two * u3;
        let h11 = u3 - u2;
        let value = h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1;
        let dy = y1 - y0;
        let first = (six * (u - u2) * dy) / h
            + (three * u2 - S::of(4.0) * u + one) * d0
            + (three * u2 - two * u) * d1;
        let second = (six * (one - two * u) * dy) / (h * h)
            + ((six * u - S::of(4.0)) * d0 + (six * u - two) * d1) / h;
        SplinePoint {
            value,
            d1: first,
            d2: second,
        }
    }
}

/// Knot slopes of the periodic C² cubic spline (module doc): solve the cyclic system for the
/// knot second derivatives `M_i`, then `d_i = δ_i − h_i (2M_i + M_{i+1})/6`.
fn cubic_slopes<S: Scalar>(h: &[S], slope: &[S]) -> Vec<S> {
    let n = h.len();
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
    let m = solve_diagonally_dominant(a, b);
    (0..n)
        .map(|i| slope[i] - h[i] * (S::of(2.0) * m[i] + m[(i + 1) % n]) / six)
        .collect()
}

/// Knot slopes of the periodic shape-preserving interpolant (module doc: Fritsch–Carlson with
/// Fritsch–Butland's weighted harmonic mean; 0 where the data turn).
fn pchip_slopes<S: Scalar>(h: &[S], slope: &[S]) -> Vec<S> {
    let n = h.len();
    (0..n)
        .map(|i| {
            let im = (i + n - 1) % n;
            let (sl, sr) = (slope[im], slope[i]);
            if sl.val() * sr.val() <= 0.0 {
                return S::zero();
            }
            let w1 = S::of(2.0) * h[i] + h[im];
            let w2 = h[i] + S::of(2.0) * h[im];
            (w1 + w2) / (w1 / sl + w2 / sr)
        })
        .collect()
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
/// main-point times, period and interpolant (foot in the thigh-joint frame, m).
#[derive(Clone, Debug, PartialEq)]
pub struct FootSpline<S: Scalar> {
    /// `x(t)` (m, forward).
    pub x: PeriodicSpline<S>,
    /// `z(t)` (m, up).
    pub z: PeriodicSpline<S>,
}

impl<S: Scalar> FootSpline<S> {
    /// The cubic splines through `(t_i, x_i)` and `(t_i, z_i)` with period `period`. Any
    /// number n ≥ 2 of knots (the paper's six are enforced by
    /// [`MainPoints::validate_structure`]).
    pub fn new(period: S, t: &[S], x: &[S], z: &[S]) -> Result<Self, MptgError> {
        Self::with_interpolant(Interpolant::Cubic, period, t, x, z)
    }

    /// [`FootSpline::new`] with interpolant `kind`.
    pub fn with_interpolant(
        kind: Interpolant,
        period: S,
        t: &[S],
        x: &[S],
        z: &[S],
    ) -> Result<Self, MptgError> {
        Ok(Self {
            x: PeriodicSpline::with_interpolant(kind, period, t, x)?,
            z: PeriodicSpline::with_interpolant(kind, period, t, z)?,
        })
    }

    /// The splines through a set of main points, converted to `S` with `S::of`
    /// (derivative parts zero; build from slices with [`FootSpline::new`] to seed them).
    pub fn from_main_points(points: &MainPoints) -> Result<Self, MptgError> {
        let t: Vec<S> = points.points.iter().map(|p| S::of(p.t)).collect();
        let x: Vec<S> = points.points.iter().map(|p| S::of(p.x)).collect();
        let z: Vec<S> = points.points.iter().map(|p| S::of(p.z)).collect();
        Self::with_interpolant(points.interpolant, S::of(points.period), &t, &x, &z)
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

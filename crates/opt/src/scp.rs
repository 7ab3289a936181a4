//! Sequential convex programming (SCP) on `J(θ)` with Clarabel.
//!
//! Each iteration `k` linearises the objective and the torque constraint at `θ_k` (exact
//! gradients, by default adjoint, [`Objective::evaluate`] with [`ScpSettings::gradient`]) and
//! solves the convex QP in the step `d`
//! and an elastic slack `s`:
//!
//! ```text
//! (6)  min_{d,s}  ∇J·d + ½ ρ Σ_i (d_i/σ_i)² + μ s
//!      s.t.  t_i + d_i + g_i ≤ t_{i+1} + d_{i+1}     (i = 1..5, strictly ordered times)
//!            t_1 + d_1 ≥ 0,  t_6 + d_6 ≤ T − g_6     (times within the period)
//!            g_τ + ∇g_τ·d − s ≤ r̄,  s ≥ 0          (linearised torque limit, eq. (5))
//!            |d_i| ≤ Δ σ_i                          (trust region, ∞-norm)
//!            d_lo ≤ |p_i| + (p_i/|p_i|)·δp_i ≤ d_hi (x, z optimised: linearised leg extension)
//!            q_lo + m ≤ q_k + ∇q_k·d ≤ q_hi − m     (thigh/knee at the spline's extrema near a limit)
//! ```
//!
//! with the gap floors `g_i = min(g_min, gap_i(θ_0))` (a start closer than `g_min` keeps its
//! own gap as the floor, reported in [`ScpResult::relaxed_gaps`]; `6·g_min > T` is an error
//! before anything runs), `σ_i = 1` for times and `σ_i =` [`ScpSettings::position_scale`] for x, z. The step is
//! judged on the exact-penalty merit `φ(θ) = J(θ) + μ·max(0, g_τ(θ) − r̄)`: with the predicted
//! decrease `pred = −∇J·d − ½ρ‖d/σ‖² + μ(max(0, g_τ − r̄) − s)` and the actual decrease
//! `ared = φ(θ_k) − φ(θ_k + d)`, the trial is accepted only if `ared > 0` and
//! `ρ_k = ared/pred ≥ η` ([`ScpSettings::accept_ratio`]); the radius shrinks when
//! `ρ_k < η₁` or on rejection, and grows when `ρ_k > η₂` and the step reached the boundary.
//! A trial whose main points fail the MPTG validation (reach, joint limits) or whose rollout
//! fails is rejected. The iteration stops when `pred <` [`ScpSettings::tol_predicted`], the
//! radius falls below its minimum, or after [`ScpSettings::max_iterations`] subproblems.
//! Clarabel's status is checked on every solve: `Solved` proceeds, `AlmostSolved` proceeds
//! and is recorded in the log, anything else ends the run with [`Termination::Solver`].

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use lunar_mptg::{MIN_VALIDATION_SAMPLES, MainPoints, Mptg, N_MAIN_POINTS, VALIDATION_DT};
use nalgebra::{Const, U1};
use num_dual::DualSVec64;
use serde::Serialize;

use crate::error::OptError;
use crate::objective::{Objective, Terms};
use crate::params::GenericMptg;
use crate::settings::ScpSettings;

/// Relative tolerance (of the period) within which a QP step that crosses the bounds
/// `t_1 ≥ 0`, `t_6 ≤ T − g_min` is snapped back onto them (interior-point accuracy).
const SNAP_TOLERANCE: f64 = 1e-6;

/// One SCP iteration (a row of the iteration log CSV).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IterationLog {
    /// 1-based iteration.
    pub iteration: usize,
    /// `J(θ_k)`.
    pub objective: f64,
    /// Merit `φ(θ_k)`.
    pub merit: f64,
    /// `‖∇J(θ_k)‖₂`.
    pub grad_norm: f64,
    /// `‖d/σ‖∞` of the subproblem's step (s).
    pub step: f64,
    /// Trust radius Δ used (s).
    pub trust_radius: f64,
    /// Predicted merit decrease.
    pub predicted: f64,
    /// Actual merit decrease (NaN when the trial was invalid).
    pub actual: f64,
    /// `actual / predicted`.
    pub ratio: f64,
    /// The trial was accepted.
    pub accepted: bool,
    /// Torque-constraint violation `max(0, g_τ − r̄)` at `θ_k`.
    pub violation: f64,
    /// Clarabel's status (`Solved`, …), or the reason a trial was rejected.
    pub status: String,
    /// θ after the iteration (the last accepted one): a checkpoint.
    pub theta: Vec<f64>,
}

/// Why the SCP stopped.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Termination {
    /// Predicted decrease below tolerance.
    Converged,
    /// Trust radius below its minimum.
    TrustRegionCollapsed,
    /// Iteration limit.
    MaxIterations,
    /// Clarabel returned a status other than `Solved`/`AlmostSolved`.
    Solver {
        /// Iteration.
        iteration: usize,
        /// Status name.
        status: String,
    },
}

/// The outcome of [`optimize`].
#[derive(Clone, Debug)]
pub struct ScpResult {
    /// Best (last accepted) θ.
    pub theta: Vec<f64>,
    /// Its main points (validated).
    pub points: MainPoints,
    /// Terms at the start.
    pub initial: Terms<f64>,
    /// Terms at the end.
    pub last: Terms<f64>,
    /// Iteration log.
    pub log: Vec<IterationLog>,
    /// Why it stopped.
    pub termination: Termination,
    /// Primal (f64) rollouts used.
    pub rollouts: usize,
    /// Gradient (dual) rollouts used.
    pub gradients: usize,
    /// Gaps of the start below `min_gap`, kept as their own floors (empty if none).
    pub relaxed_gaps: Vec<String>,
    /// The gap floors used: `min(min_gap, start gap)`, inner gaps then `T − t_6` (s).
    pub gap_floors: Vec<f64>,
}

/// Dense row-major `m × n` → CSC.
fn csc(m: usize, n: usize, rows: &[Vec<f64>]) -> CscMatrix<f64> {
    let mut colptr = Vec::with_capacity(n + 1);
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    colptr.push(0);
    for c in 0..n {
        for (r, row) in rows.iter().enumerate() {
            if row[c] != 0.0 {
                rowval.push(r);
                nzval.push(row[c]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(m, n, colptr, rowval, nzval)
}

/// The gap floors of (6): `g_i = min(min_gap, gap_i of the start)` for the five inner gaps
/// and the closing gap `T − t_6` (a start closer than `min_gap` keeps its own gap as the floor
/// and may not shrink it; the relaxation is reported). Errors if the start is not strictly
/// ordered inside `[0, T)`.
fn gap_floors(theta: &[f64], period: f64, gap: f64) -> Result<(Vec<f64>, Vec<String>), OptError> {
    let t = &theta[..N_MAIN_POINTS];
    if t[0] < 0.0 || t[0].is_nan() {
        return Err(OptError::InfeasibleStart {
            constraint: "t_1 ≥ 0".into(),
            detail: format!("t_1 = {}", t[0]),
        });
    }
    let mut floors = Vec::with_capacity(N_MAIN_POINTS);
    let mut relaxed = Vec::new();
    for i in 0..N_MAIN_POINTS {
        let (name, g) = if i + 1 < N_MAIN_POINTS {
            (format!("t_{} − t_{}", i + 2, i + 1), t[i + 1] - t[i])
        } else {
            ("T − t_6".to_string(), period - t[i])
        };
        if g <= 0.0 || g.is_nan() {
            return Err(OptError::InfeasibleStart {
                constraint: format!("{name} > 0"),
                detail: format!("{name} = {g} s (times must be strictly increasing in [0, T))"),
            });
        }
        if g < gap {
            relaxed.push(format!(
                "{name} = {g:.6} s < min_gap = {gap} s: kept as its floor"
            ));
        }
        floors.push(g.min(gap));
    }
    Ok((floors, relaxed))
}

/// Whether `theta` meets the timing rows of (6) with `floors`, to relative `tol`.
fn meets_floors(theta: &[f64], period: f64, floors: &[f64], tol: f64) -> Result<(), OptError> {
    let t = &theta[..N_MAIN_POINTS];
    if t[0] < 0.0 {
        return Err(OptError::InfeasibleStart {
            constraint: "t_1 ≥ 0".into(),
            detail: format!("trial t_1 = {}", t[0]),
        });
    }
    for i in 0..N_MAIN_POINTS {
        let g = if i + 1 < N_MAIN_POINTS {
            t[i + 1] - t[i]
        } else {
            period - t[i]
        };
        if g < floors[i] * (1.0 - tol) {
            return Err(OptError::InfeasibleStart {
                constraint: format!("gap {} ≥ {} s", i + 1, floors[i]),
                detail: format!("trial gap {g} s"),
            });
        }
    }
    Ok(())
}

/// Foot-distance bounds `[d(q_k,lower) + m, d(q_k,upper) − m]` from the knee limits:
/// `d(q_k)² = l_t² + l_c² + 2 l_t l_c cos q_k` (the two-link law of cosines; the knee
/// limits bind before the workspace boundary on the A1).
fn extension_bounds(g: &lunar_mptg::LegGeometry, margin: f64) -> (f64, f64) {
    let d = |k: f64| {
        (g.l_thigh.powi(2) + g.l_calf.powi(2) + 2.0 * g.l_thigh * g.l_calf * k.cos()).sqrt()
    };
    let (lo, hi) = (d(g.knee_limits.0), d(g.knee_limits.1));
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let (wlo, whi) = g.reach_with_margin();
    (lo.max(wlo) + margin, hi.min(whi) - margin)
}

/// Linearised joint-limit rows of the spline (eq. (6), last line): at every local extremum of
/// the thigh and knee angle over the validation grid (≤ 1 ms, as `MainPoints::validate`) that
/// comes within `activation` of a limit, the row `v_k + ∇v_k·d ≤ max(upper − margin, v_k)`
/// (resp. `≥ min(lower + margin, v_k)`): samples may not move closer to a limit than the margin,
/// nor closer than they already are. Angles and gradients in `DualSVec64<18>`.
fn limit_rows(
    objective: &Objective,
    theta: &[f64],
    margin: f64,
    activation: f64,
) -> Result<Vec<(Vec<f64>, f64)>, OptError> {
    let set = objective.settings().params;
    let n = theta.len();
    let th: Vec<DualSVec64<18>> = theta
        .iter()
        .enumerate()
        .map(|(i, &x)| DualSVec64::<18>::from_re(x).derivative(i))
        .collect();
    let geometry = *objective.geometry();
    let base = objective.base();
    let mptg = GenericMptg::new(set, base, &th, geometry)?;
    let samples = MIN_VALIDATION_SAMPLES.max((base.period / VALIDATION_DT).ceil() as usize);
    let mut angles = Vec::with_capacity(samples);
    for k in 0..samples {
        let t = base.period * k as f64 / samples as f64;
        angles.push(
            mptg.spline()
                .angles(&geometry, DualSVec64::<18>::from_re(t))?,
        );
    }
    let mut rows = Vec::new();
    let limits = [geometry.thigh_limits, geometry.knee_limits];
    for (joint, (lower, upper)) in limits.into_iter().enumerate() {
        let v = |k: usize| {
            let a = angles[k % samples];
            if joint == 0 { a.0 } else { a.1 }
        };
        for k in 0..samples {
            let (prev, cur, next) = (v(k + samples - 1).re, v(k).re, v(k + 1).re);
            let grad = v(k).eps.unwrap_generic(Const::<18>, U1);
            let mut row: Vec<f64> = grad.iter().take(n).copied().collect();
            row.push(0.0);
            if cur >= prev && cur > next && cur > upper - activation {
                rows.push((row.clone(), (upper - margin).max(cur) - cur));
            }
            if cur <= prev && cur < next && cur < lower + activation {
                rows.push((
                    row.iter().map(|x| -x).collect(),
                    cur - (lower + margin).min(cur),
                ));
            }
        }
    }
    Ok(rows)
}

/// Merit `φ = J + μ·max(0, g_τ − r̄)`.
fn merit(t: &Terms<f64>, s: &ScpSettings) -> f64 {
    t.objective + s.constraint_penalty * (t.torque_ratio - s.torque_ratio_limit).max(0.0)
}

/// Runs the SCP from the objective's base main points. Settings are validated and the timing
/// constraints checked for feasibility (`6·min_gap ≤ T`, the start satisfying them) before
/// any rollout or solve.
pub fn optimize(objective: &Objective, settings: &ScpSettings) -> Result<ScpResult, OptError> {
    optimize_with(objective, settings, |_| {})
}

/// [`optimize`] calling `progress` after every iteration.
pub fn optimize_with(
    objective: &Objective,
    settings: &ScpSettings,
    mut progress: impl FnMut(&IterationLog),
) -> Result<ScpResult, OptError> {
    settings.validate()?;
    let base = objective.base().clone();
    let period = base.period;
    settings.check_feasible(period)?;
    let set = objective.settings().params;
    let mut theta = objective.theta0();
    let (floors, relaxed) = gap_floors(&theta, period, settings.min_gap)?;
    let n = theta.len();
    let sigma: Vec<f64> = (0..n)
        .map(|i| {
            if set.is_time(i) {
                1.0
            } else {
                settings.position_scale
            }
        })
        .collect();
    let mu = settings.constraint_penalty;
    let rbar = settings.torque_ratio_limit;
    let (d_lo, d_hi) = extension_bounds(objective.geometry(), settings.reach_margin);

    let mut eval = objective.evaluate(&theta, settings.gradient, settings.fd_step)?;
    let (mut rollouts, mut gradients) = (0usize, 1usize);
    let initial = eval.terms;
    let mut radius = settings.trust_radius;
    let mut log = Vec::new();
    let mut termination = Termination::MaxIterations;

    // P: ρ/σ_i² on d, 0 on s (diagonal, so upper triangular as Clarabel requires).
    let mut p_rows = vec![vec![0.0; n + 1]; n + 1];
    for i in 0..n {
        p_rows[i][i] = settings.proximal_weight / (sigma[i] * sigma[i]);
    }
    let p = csc(n + 1, n + 1, &p_rows);

    for iteration in 1..=settings.max_iterations {
        let terms = eval.terms;
        let phi = merit(&terms, settings);
        let viol = (terms.torque_ratio - rbar).max(0.0);
        let grad_norm = eval
            .grad_objective
            .iter()
            .map(|g| g * g)
            .sum::<f64>()
            .sqrt();
        // Constraint rows A u ≤ b, u = (d, s).
        let mut a: Vec<Vec<f64>> = Vec::new();
        let mut b: Vec<f64> = Vec::new();
        let t = &theta[..N_MAIN_POINTS];
        for i in 0..N_MAIN_POINTS - 1 {
            let mut row = vec![0.0; n + 1];
            row[i] = 1.0;
            row[i + 1] = -1.0;
            a.push(row);
            b.push(t[i + 1] - t[i] - floors[i]);
        }
        let mut row = vec![0.0; n + 1];
        row[0] = -1.0;
        a.push(row);
        b.push(t[0]);
        let mut row = vec![0.0; n + 1];
        row[N_MAIN_POINTS - 1] = 1.0;
        a.push(row);
        b.push(period - floors[N_MAIN_POINTS - 1] - t[N_MAIN_POINTS - 1]);
        let mut row: Vec<f64> = eval.grad_torque_ratio.clone();
        row.push(-1.0);
        a.push(row);
        b.push(rbar - terms.torque_ratio);
        let mut row = vec![0.0; n + 1];
        row[n] = -1.0;
        a.push(row);
        b.push(0.0);
        if n == 3 * N_MAIN_POINTS {
            // linearised leg extension of each main point: d_lo ≤ |p_i + δp_i| ≤ d_hi
            for i in 0..N_MAIN_POINTS {
                let (x, z) = (theta[N_MAIN_POINTS + i], theta[2 * N_MAIN_POINTS + i]);
                let d = x.hypot(z);
                for sign in [1.0, -1.0] {
                    let mut row = vec![0.0; n + 1];
                    row[N_MAIN_POINTS + i] = sign * x / d;
                    row[2 * N_MAIN_POINTS + i] = sign * z / d;
                    a.push(row);
                    // a point already beyond a bound (curvature of the last step) may not
                    // move further out: the row's right-hand side is floored at 0
                    b.push((if sign > 0.0 { d_hi - d } else { d - d_lo }).max(0.0));
                }
            }
        }
        for i in 0..n {
            for sign in [1.0, -1.0] {
                let mut row = vec![0.0; n + 1];
                row[i] = sign;
                a.push(row);
                b.push(radius * sigma[i]);
            }
        }
        for (row, rhs) in limit_rows(
            objective,
            &theta,
            settings.limit_margin,
            settings.limit_activation,
        )? {
            a.push(row);
            b.push(rhs);
        }
        let m = a.len();
        let amat = csc(m, n + 1, &a);
        let mut q: Vec<f64> = eval.grad_objective.clone();
        q.push(mu);
        let cones = [SupportedConeT::NonnegativeConeT(m)];
        let cl_settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(settings.solver_max_iterations)
            .build()
            .map_err(|e| OptError::SolverSetup {
                iteration,
                message: e.to_string(),
            })?;
        let mut solver =
            DefaultSolver::new(&p, &q, &amat, &b, &cones, cl_settings).map_err(|e| {
                OptError::SolverSetup {
                    iteration,
                    message: e.to_string(),
                }
            })?;
        solver.solve();
        let status = solver.solution.status;
        let status_name = format!("{status:?}");
        let mut entry = IterationLog {
            iteration,
            objective: terms.objective,
            merit: phi,
            grad_norm,
            step: 0.0,
            trust_radius: radius,
            predicted: 0.0,
            actual: f64::NAN,
            ratio: f64::NAN,
            accepted: false,
            violation: viol,
            status: status_name.clone(),
            theta: theta.clone(),
        };
        if !matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
            log.push(entry);
            progress(log.last().expect("just pushed"));
            termination = Termination::Solver {
                iteration,
                status: status_name,
            };
            break;
        }
        let u = &solver.solution.x;
        let d: Vec<f64> = u[..n].to_vec();
        let s = u[n].max(0.0);
        let lin: f64 = d.iter().zip(&eval.grad_objective).map(|(d, g)| d * g).sum();
        let quad: f64 = 0.5
            * d.iter()
                .zip(&sigma)
                .map(|(d, s)| settings.proximal_weight * (d / s).powi(2))
                .sum::<f64>();
        let pred = -lin - quad + mu * (viol - s);
        let step = d
            .iter()
            .zip(&sigma)
            .map(|(d, s)| (d / s).abs())
            .fold(0.0, f64::max);
        entry.step = step;
        entry.predicted = pred;
        if pred < settings.tol_predicted {
            log.push(entry);
            progress(log.last().expect("just pushed"));
            termination = Termination::Converged;
            break;
        }
        let mut trial: Vec<f64> = theta.iter().zip(&d).map(|(t, d)| t + d).collect();
        // Interior-point solutions meet active bounds only to the solver's tolerance: snap the
        // first and last times into [0, T − g_min] (a change of ≤ 1e-6 s).
        let snap = SNAP_TOLERANCE * period;
        if trial[0] < 0.0 && trial[0] > -snap {
            trial[0] = 0.0;
        }
        let last = N_MAIN_POINTS - 1;
        let t_max = period - floors[last];
        if trial[last] > t_max && trial[last] < t_max + snap {
            trial[last] = t_max;
        }
        // The QP solution satisfies the timing rows to Clarabel's tolerance; a trial that
        // violates them by more (or fails the MPTG validation) is rejected.
        let trial_terms = meets_floors(&trial, period, &floors, SNAP_TOLERANCE)
            .and_then(|_| set.apply(&base, &trial))
            .and_then(|pts| Mptg::new(pts, *objective.geometry()).map_err(OptError::from))
            .and_then(|_| {
                rollouts += 1;
                objective.value(&trial)
            });
        let (accepted, ratio) = match trial_terms {
            Ok(tt) => {
                let ared = phi - merit(&tt, settings);
                let ratio = ared / pred;
                entry.actual = ared;
                entry.ratio = ratio;
                (ared > 0.0 && ratio >= settings.accept_ratio, ratio)
            }
            Err(e) => {
                entry.status = format!("{status_name}; trial rejected: {e}");
                (false, f64::NEG_INFINITY)
            }
        };
        entry.accepted = accepted;
        if accepted {
            entry.theta.clone_from(&trial);
            theta = trial;
            eval = objective.evaluate(&theta, settings.gradient, settings.fd_step)?;
            gradients += 1;
            if ratio > settings.grow_above && step >= radius * (1.0 - 1e-3) {
                radius = (radius * settings.grow).min(settings.trust_radius_max);
            } else if ratio < settings.shrink_below {
                radius *= settings.shrink;
            }
        } else {
            radius *= settings.shrink;
        }
        log.push(entry);
        progress(log.last().expect("just pushed"));
        if radius < settings.trust_radius_min {
            termination = Termination::TrustRegionCollapsed;
            break;
        }
    }
    let points = set.apply(&base, &theta)?;
    Ok(ScpResult {
        theta,
        points,
        initial,
        last: eval.terms,
        log,
        termination,
        rollouts,
        gradients,
        relaxed_gaps: relaxed,
        gap_floors: floors,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A1 knee limits [−2.69653, −0.916298] rad with 0.2 m links: foot distances
    /// 0.4·cos(2.69653/2) = 0.08880 m and 0.4·cos(0.916298/2) = 0.35875 m, minus the margin.
    #[test]
    fn extension_bounds_of_the_a1() {
        let (lo, hi) = extension_bounds(&lunar_mptg::LegGeometry::a1(), 0.01);
        assert!(
            (lo - (0.4 * (2.69653369433f64 / 2.0).cos() + 0.01)).abs() < 1e-12,
            "{lo}"
        );
        assert!(
            (hi - (0.4 * (0.916297857297f64 / 2.0).cos() - 0.01)).abs() < 1e-12,
            "{hi}"
        );
        assert!((hi - 0.34875).abs() < 1e-4);
    }

    #[test]
    fn csc_of_a_dense_matrix() {
        let m = csc(2, 3, &[vec![1.0, 0.0, 2.0], vec![0.0, 3.0, 4.0]]);
        assert_eq!(m.colptr, vec![0, 1, 2, 4]);
        assert_eq!(m.rowval, vec![0, 1, 0, 1]);
        assert_eq!(m.nzval, vec![1.0, 3.0, 2.0, 4.0]);
    }
}

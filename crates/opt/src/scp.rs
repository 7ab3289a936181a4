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
use crate::objective::{Evaluation, Objective, Terms};
use crate::params::{GenericMptg, ParamSet};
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

/// A convex QP with a diagonal Hessian, `min ½ Σ w_i u_i² + c·u  s.t.  A u ≤ b` (rows of A
/// dense): the step subproblem (6) in `u = (d, s)`, solved by Clarabel.
#[derive(Clone, Debug, PartialEq)]
pub struct StepQp {
    /// Diagonal `w` of the Hessian (≥ 0).
    pub weights: Vec<f64>,
    /// Linear cost `c`.
    pub linear: Vec<f64>,
    /// Rows of `A`, each of the length of `weights`.
    pub rows: Vec<Vec<f64>>,
    /// Right-hand sides `b`.
    pub rhs: Vec<f64>,
}

/// Clarabel's answer to a [`StepQp`].
#[derive(Clone, Debug)]
pub struct QpSolution {
    /// The minimiser `u`.
    pub x: Vec<f64>,
    /// Clarabel's status.
    pub status: SolverStatus,
}

impl StepQp {
    /// Solves with at most `max_iterations` interior-point iterations; `iteration` (the SCP's)
    /// names the subproblem in a setup error. The status is returned, not judged.
    pub fn solve(&self, max_iterations: u32, iteration: usize) -> Result<QpSolution, OptError> {
        let n = self.weights.len();
        let setup = |message: String| OptError::SolverSetup { iteration, message };
        if self.linear.len() != n
            || self.rhs.len() != self.rows.len()
            || self.rows.iter().any(|r| r.len() != n)
        {
            return Err(setup(format!(
                "QP sizes: {n} weights, {} linear, {} rows ({} right-hand sides), rows of {:?} entries",
                self.linear.len(),
                self.rows.len(),
                self.rhs.len(),
                self.rows.iter().map(Vec::len).collect::<Vec<_>>()
            )));
        }
        // diagonal, so upper triangular as Clarabel requires
        let mut p_rows = vec![vec![0.0; n]; n];
        for i in 0..n {
            p_rows[i][i] = self.weights[i];
        }
        let p = csc(n, n, &p_rows);
        let m = self.rows.len();
        let amat = csc(m, n, &self.rows);
        let cones = [SupportedConeT::NonnegativeConeT(m)];
        let cl_settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(max_iterations)
            .build()
            .map_err(|e| setup(e.to_string()))?;
        let mut solver =
            DefaultSolver::new(&p, &self.linear, &amat, &self.rhs, &cones, cl_settings)
                .map_err(|e| setup(e.to_string()))?;
        solver.solve();
        Ok(QpSolution {
            x: solver.solution.x.clone(),
            status: solver.solution.status,
        })
    }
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

/// The fixed data of one SCP run: the start's gap floors, the scales and the bounds of (6).
struct Problem<'a> {
    objective: &'a Objective,
    settings: &'a ScpSettings,
    period: f64,
    /// Gap floors `g_i` (inner gaps, then `T − t_6`).
    floors: Vec<f64>,
    /// Scales `σ_i` (1 for times, `position_scale` for positions).
    sigma: Vec<f64>,
    /// Foot-distance bounds `(d_lo, d_hi)` (m).
    reach: (f64, f64),
    /// The subproblem's diagonal Hessian `P`: `ρ/σ_i²` on `d`, 0 on `s`.
    weights: Vec<f64>,
}

/// The state of an SCP run between iterations.
struct Run {
    /// The current (last accepted) parameters.
    theta: Vec<f64>,
    /// The objective, torque ratio and gradients at `theta`.
    eval: Evaluation,
    /// Trust radius Δ (s).
    radius: f64,
    /// Trial rollouts so far.
    rollouts: usize,
    /// Gradient evaluations so far (the start's included).
    gradients: usize,
}

impl<'a> Problem<'a> {
    /// The fixed data of a run from `theta` (the objective's start), and the names of the gaps
    /// relaxed to the start's own (see [`gap_floors`]).
    fn new(
        objective: &'a Objective,
        settings: &'a ScpSettings,
        theta: &[f64],
    ) -> Result<(Self, Vec<String>), OptError> {
        let set = objective.settings().params;
        let period = objective.base().period;
        settings.check_feasible(period)?;
        let (floors, relaxed) = gap_floors(theta, period, settings.min_gap)?;
        let sigma: Vec<f64> = (0..theta.len())
            .map(|i| {
                if set.is_time(i) {
                    1.0
                } else {
                    settings.position_scale
                }
            })
            .collect();
        let mut weights: Vec<f64> = (sigma.iter())
            .map(|s| settings.proximal_weight / (s * s))
            .collect();
        weights.push(0.0);
        let problem = Problem {
            objective,
            settings,
            period,
            floors,
            sigma,
            reach: extension_bounds(objective.geometry(), settings.reach_margin),
            weights,
        };
        Ok((problem, relaxed))
    }

    /// One iteration from `run`: the step subproblem, its trial and the trust-region update.
    /// Returns the iteration's log entry, and why the run stops here if it does.
    fn iterate(
        &self,
        run: &mut Run,
        iteration: usize,
    ) -> Result<(IterationLog, Option<Termination>), OptError> {
        let settings = self.settings;
        let phi = merit(&run.eval.terms, settings);
        let solution = self.solve_step(run, iteration)?;
        let status = format!("{:?}", solution.status);
        let mut entry = self.entry(run, iteration, phi, &status);
        if !matches!(
            solution.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ) {
            let stop = Termination::Solver { iteration, status };
            return Ok((entry, Some(stop)));
        }
        let n = run.theta.len();
        let d = &solution.x[..n];
        entry.predicted = self.predicted(&run.eval, d, solution.x[n].max(0.0));
        entry.step = (d.iter().zip(&self.sigma))
            .map(|(d, s)| (d / s).abs())
            .fold(0.0, f64::max);
        if entry.predicted < settings.tol_predicted {
            return Ok((entry, Some(Termination::Converged)));
        }
        let trial = self.trial(&run.theta, d);
        let ratio = self.judge(&mut entry, phi, &trial, &mut run.rollouts);
        run.radius = self.next_radius(run.radius, entry.accepted, ratio, entry.step);
        if entry.accepted {
            entry.theta.clone_from(&trial);
            run.theta = trial;
            run.eval =
                (self.objective).evaluate(&run.theta, settings.gradient, settings.fd_step)?;
            run.gradients += 1;
        }
        let collapsed = run.radius < settings.trust_radius_min;
        Ok((
            entry,
            collapsed.then_some(Termination::TrustRegionCollapsed),
        ))
    }

    /// The step subproblem (6) at `run`'s point, solved.
    fn solve_step(&self, run: &Run, iteration: usize) -> Result<QpSolution, OptError> {
        let (rows, rhs) = self.rows(&run.theta, &run.eval, run.radius)?;
        let mut linear = run.eval.grad_objective.clone();
        linear.push(self.settings.constraint_penalty);
        let qp = StepQp {
            weights: self.weights.clone(),
            linear,
            rows,
            rhs,
        };
        qp.solve(self.settings.solver_max_iterations, iteration)
    }

    /// The log entry of an iteration at `run`'s point with merit `phi`, before its step.
    fn entry(&self, run: &Run, iteration: usize, phi: f64, status: &str) -> IterationLog {
        let terms = &run.eval.terms;
        let grad = &run.eval.grad_objective;
        IterationLog {
            iteration,
            objective: terms.objective,
            merit: phi,
            grad_norm: grad.iter().map(|g| g * g).sum::<f64>().sqrt(),
            step: 0.0,
            trust_radius: run.radius,
            predicted: 0.0,
            actual: f64::NAN,
            ratio: f64::NAN,
            accepted: false,
            violation: (terms.torque_ratio - self.settings.torque_ratio_limit).max(0.0),
            status: status.to_string(),
            theta: run.theta.clone(),
        }
    }

    /// Rolls out `trial` and records in `entry` its actual merit decrease from `phi`, the
    /// ratio to the predicted one and whether it is accepted (an invalid trial is rejected,
    /// its reason appended to the status). Returns the ratio (−∞ for an invalid trial).
    fn judge(
        &self,
        entry: &mut IterationLog,
        phi: f64,
        trial: &[f64],
        rollouts: &mut usize,
    ) -> f64 {
        let (accepted, ratio) = match self.evaluate_trial(trial, rollouts) {
            Ok(tt) => {
                let ared = phi - merit(&tt, self.settings);
                let ratio = ared / entry.predicted;
                entry.actual = ared;
                entry.ratio = ratio;
                (ared > 0.0 && ratio >= self.settings.accept_ratio, ratio)
            }
            Err(e) => {
                entry.status = format!("{}; trial rejected: {e}", entry.status);
                (false, f64::NEG_INFINITY)
            }
        };
        entry.accepted = accepted;
        ratio
    }

    /// The rows `A u ≤ b` of (6) at `theta`, `u = (d, s)`: timing, the linearised torque limit
    /// with its slack, leg extension (positions optimised), trust region, joint limits.
    fn rows(
        &self,
        theta: &[f64],
        eval: &Evaluation,
        radius: f64,
    ) -> Result<(Vec<Vec<f64>>, Vec<f64>), OptError> {
        let n = theta.len();
        let unit = |entries: &[(usize, f64)]| {
            let mut row = vec![0.0; n + 1];
            for &(i, v) in entries {
                row[i] = v;
            }
            row
        };
        let (mut a, mut b) = (Vec::new(), Vec::new());
        let t = &theta[..N_MAIN_POINTS];
        for i in 0..N_MAIN_POINTS - 1 {
            a.push(unit(&[(i, 1.0), (i + 1, -1.0)]));
            b.push(t[i + 1] - t[i] - self.floors[i]);
        }
        let last = N_MAIN_POINTS - 1;
        a.push(unit(&[(0, -1.0)]));
        b.push(t[0]);
        a.push(unit(&[(last, 1.0)]));
        b.push(self.period - self.floors[last] - t[last]);
        let mut row = eval.grad_torque_ratio.clone();
        row.push(-1.0);
        a.push(row);
        b.push(self.settings.torque_ratio_limit - eval.terms.torque_ratio);
        a.push(unit(&[(n, -1.0)]));
        b.push(0.0);
        if n == 3 * N_MAIN_POINTS {
            // linearised leg extension of each main point: d_lo ≤ |p_i + δp_i| ≤ d_hi
            let (d_lo, d_hi) = self.reach;
            for i in 0..N_MAIN_POINTS {
                let (ix, iz) = (N_MAIN_POINTS + i, 2 * N_MAIN_POINTS + i);
                let (x, z) = (theta[ix], theta[iz]);
                let d = x.hypot(z);
                for sign in [1.0, -1.0] {
                    a.push(unit(&[(ix, sign * x / d), (iz, sign * z / d)]));
                    // a point already beyond a bound (curvature of the last step) may not
                    // move further out: the row's right-hand side is floored at 0
                    b.push((if sign > 0.0 { d_hi - d } else { d - d_lo }).max(0.0));
                }
            }
        }
        for i in 0..n {
            for sign in [1.0, -1.0] {
                a.push(unit(&[(i, sign)]));
                b.push(radius * self.sigma[i]);
            }
        }
        let s = self.settings;
        for (row, rhs) in limit_rows(self.objective, theta, s.limit_margin, s.limit_activation)? {
            a.push(row);
            b.push(rhs);
        }
        Ok((a, b))
    }

    /// The predicted merit decrease of step `d` with slack `s`:
    /// `−∇J·d − ½ρ‖d/σ‖² + μ(max(0, g_τ − r̄) − s)`.
    fn predicted(&self, eval: &Evaluation, d: &[f64], s: f64) -> f64 {
        let st = self.settings;
        let lin: f64 = d.iter().zip(&eval.grad_objective).map(|(d, g)| d * g).sum();
        let quad: f64 = 0.5
            * d.iter()
                .zip(&self.sigma)
                .map(|(d, s)| st.proximal_weight * (d / s).powi(2))
                .sum::<f64>();
        let viol = (eval.terms.torque_ratio - st.torque_ratio_limit).max(0.0);
        -lin - quad + st.constraint_penalty * (viol - s)
    }

    /// `θ + d` with the first and last times snapped into `[0, T − g_6]`: interior-point
    /// solutions meet active bounds only to the solver's tolerance (a change of ≤ 1e-6·T).
    fn trial(&self, theta: &[f64], d: &[f64]) -> Vec<f64> {
        let mut trial: Vec<f64> = theta.iter().zip(d).map(|(t, d)| t + d).collect();
        let snap = SNAP_TOLERANCE * self.period;
        if trial[0] < 0.0 && trial[0] > -snap {
            trial[0] = 0.0;
        }
        let last = N_MAIN_POINTS - 1;
        let t_max = self.period - self.floors[last];
        if trial[last] > t_max && trial[last] < t_max + snap {
            trial[last] = t_max;
        }
        trial
    }

    /// The trial's terms, or why it is rejected: the QP solution satisfies the timing rows to
    /// Clarabel's tolerance, so a trial violating them by more, failing the MPTG validation,
    /// or whose rollout fails is rejected.
    /// `rollouts` counts the trials that reach a rollout.
    fn evaluate_trial(&self, trial: &[f64], rollouts: &mut usize) -> Result<Terms<f64>, OptError> {
        let set = self.objective.settings().params;
        meets_floors(trial, self.period, &self.floors, SNAP_TOLERANCE)?;
        let points = set.apply(self.objective.base(), trial)?;
        Mptg::new(points, *self.objective.geometry())?;
        *rollouts += 1;
        self.objective.value(trial)
    }

    /// The trust radius after a trial with ratio `ratio` and step `step` (`‖d/σ‖∞`).
    fn next_radius(&self, radius: f64, accepted: bool, ratio: f64, step: f64) -> f64 {
        let s = self.settings;
        if !accepted {
            radius * s.shrink
        } else if ratio > s.grow_above && step >= radius * (1.0 - 1e-3) {
            (radius * s.grow).min(s.trust_radius_max)
        } else if ratio < s.shrink_below {
            radius * s.shrink
        } else {
            radius
        }
    }
}

/// [`optimize`] calling `progress` after every iteration.
pub fn optimize_with(
    objective: &Objective,
    settings: &ScpSettings,
    mut progress: impl FnMut(&IterationLog),
) -> Result<ScpResult, OptError> {
    settings.validate()?;
    let set = objective.settings().params;
    if set == ParamSet::PerLeg {
        return Err(OptError::Infeasible(
            "params = \"per_leg\" is for gradient studies: the SCP optimises \"times\" or \
             \"times_and_positions\""
                .into(),
        ));
    }
    let theta = objective.theta0();
    let (problem, relaxed) = Problem::new(objective, settings, &theta)?;
    let eval = objective.evaluate(&theta, settings.gradient, settings.fd_step)?;
    let initial = eval.terms;
    let mut run = Run {
        theta,
        eval,
        radius: settings.trust_radius,
        rollouts: 0,
        gradients: 1,
    };
    let mut log = Vec::new();
    let mut termination = Termination::MaxIterations;
    for iteration in 1..=settings.max_iterations {
        let (entry, stop) = problem.iterate(&mut run, iteration)?;
        log.push(entry);
        progress(log.last().expect("just pushed"));
        if let Some(stop) = stop {
            termination = stop;
            break;
        }
    }
    let points = set.apply(objective.base(), &run.theta)?;
    Ok(ScpResult {
        theta: run.theta,
        points,
        initial,
        last: run.eval.terms,
        log,
        termination,
        rollouts: run.rollouts,
        gradients: run.gradients,
        relaxed_gaps: relaxed,
        gap_floors: problem.floors,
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

//! The open-loop objective `J(θ)`: K MPTG cycles from the settled standing pose, simulated in
//! any [`Scalar`] so that one dual-number rollout yields `J` and `∂J/∂θ` exactly, contact
//! included.
//!
//! # Terms
//!
//! Over the `N` physics steps `k` of the rollout (cycles `c = 1..C`, `C = ⌈N·dt/T⌉`), with
//! trunk-origin height `z_k`, forward position `x_k`, trunk quaternion `(q_x, q_y, q_z, q_w)`,
//! total foot normal force `F_k`, non-foot normal force `G_k`, commanded PD torque
//! `τ_jk = K_p(q*_j − q_j) − K_d q̇_j` (before clipping) and effort limit `τ̄_j`:
//!
//! ```text
//! (1) J = −w_h·H − w_d·D + w_a·A + w_τ·E + w_n·N_c + w_s·S + w_c·C + w_f·F   (minimised)
//! (2) H = (1/C) Σ_c  smax_β{z_k : k ∈ c},   smax_β(y) = max y + ln Σ exp(β(y_k − max y))/β
//! (3) A = (1/N) Σ_k  (1 − R_zz,k) · F_k/(F_k + f₀),   1 − R_zz = 2(q_x² + q_y²)
//! (4) E = (1/N) Σ_k Σ_j  max(0, |τ_jk|/τ̄_j − 1)²,   N_c = (1/N) Σ_k G_k/(m g)
//!     D = (x_N − x_0)/C
//! (4b) S = (1/C) Σ_c [ (1 − R_zz) + (s_ω‖ω‖)² + (s_v‖v‖)² ] at the end of cycle c
//! (4c) C = (max(0, g − h)/g)²,   h = −smax_{β_c}{−h_k},   F = 1 − (progress at a fall)
//! (5) g_τ = smax_{β_τ}{|τ_jk|/τ̄_j}   (the torque constraint g_τ ≤ r̄ of the SCP)
//! ```
//!
//! with `h_k` the lowest non-foot probe's gap to the ground after step `k`
//! ([`World::nonfoot_gap`], the box corners of thighs, calves and trunk) and `g` the clearance
//! goal. The rollout stops at a fall (more than `fall_contacts` non-foot contact points, the
//! jump tasks' termination), or with `rollout.stop_at_touchdown` at the first touchdown
//! (a single-jump objective; `S` is then read at the last airborne state, away from the
//! contact step's stiff forces), and `F` is the fraction of the horizon it lost (piecewise
//! constant: it counts in the SCP's merit, its derivative is zero). Over a scenario set
//! ([`crate::scenario`]) `J` and every term are the means over the scenarios.
//!
//! `H` rewards the apex height (soft maximum instead of apex detection), `D` the forward
//! distance per cycle, `A` penalises a tilted trunk while the feet carry load (landing and
//! stance attitude, without touchdown detection), `E` torque demanded beyond the limits and
//! `N_c` non-foot contact, and `S` an end-of-cycle state that is not upright and at rest (a
//! one-cycle proxy for being able to jump again; `ω`, `v` the trunk's angular and linear
//! velocity). Every term is a smooth (C¹ or better, except where the
//! simulator's own contact and clipping laws are only C⁰) function of the trajectory.
//!
//! The soft maxima use a primal running shift (`max y` is a constant, not differentiated),
//! so they are exact and overflow-free in any scalar.

use lunar_model::{Model, Scalar};
use lunar_mptg::{LegGeometry, MainPoints, N_JOINTS, PRE_LANDING_POINT, PriorClock};
use lunar_sim::{SimSettings, World};
use nalgebra::{Const, U1};
use num_dual::DualSVec64;
use rayon::prelude::*;
use serde::Serialize;

use crate::adjoint::{Tape, TapeStep, record};
use crate::error::OptError;
use crate::params::GenericMptg;
use crate::scenario::{Scenario, scenarios};
use crate::settings::ObjectiveSettings;

/// Directions per dual rollout in [`Objective::gradient`] (three `DualSVec64<6>` rollouts for
/// 18 parameters). Chosen by measurement (`examples/gradient_cost.rs`: chunks of 6 cost 30×
/// a primal rollout for 18 parameters, chunks of 9 42×, one 18-wide dual 103×).
pub const GRADIENT_CHUNK: usize = 6;

/// The objective's terms (eqs. (1)–(5)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terms<S: Scalar> {
    /// `J` (eq. (1)), minimised.
    pub objective: S,
    /// `H`: mean soft apex of the trunk origin (m, absolute height).
    pub apex: S,
    /// `D`: forward trunk travel per cycle (m).
    pub distance: S,
    /// `A`: contact-weighted mean tilt.
    pub attitude: S,
    /// `E`: mean squared torque excess.
    pub torque_excess: S,
    /// `N_c`: mean non-foot normal force over the weight.
    pub non_foot: S,
    /// `g_τ`: soft maximum of the commanded torque ratio (eq. (5)).
    pub torque_ratio: S,
    /// `S`: mean end-of-cycle state error (eq. (4b)).
    pub terminal: S,
    /// `h`: soft minimum over the rollout of the non-foot clearance (m, eq. (4c)).
    pub clearance: S,
    /// `F`: fraction of the horizon lost to a fall (0 without a fall; primal only).
    pub fall: S,
}

impl<S: Scalar> Terms<S> {
    /// Primal values.
    pub fn val(&self) -> Terms<f64> {
        Terms {
            objective: self.objective.val(),
            apex: self.apex.val(),
            distance: self.distance.val(),
            attitude: self.attitude.val(),
            torque_excess: self.torque_excess.val(),
            non_foot: self.non_foot.val(),
            torque_ratio: self.torque_ratio.val(),
            terminal: self.terminal.val(),
            clearance: self.clearance.val(),
            fall: self.fall.val(),
        }
    }
}

impl Terms<f64> {
    /// The mean of every term over `terms` (the scenarios' terms; not empty).
    pub fn mean(terms: &[Terms<f64>]) -> Terms<f64> {
        let n = terms.len().max(1) as f64;
        let m = |f: fn(&Terms<f64>) -> f64| terms.iter().map(f).sum::<f64>() / n;
        Terms {
            objective: m(|t| t.objective),
            apex: m(|t| t.apex),
            distance: m(|t| t.distance),
            attitude: m(|t| t.attitude),
            torque_excess: m(|t| t.torque_excess),
            non_foot: m(|t| t.non_foot),
            torque_ratio: m(|t| t.torque_ratio),
            terminal: m(|t| t.terminal),
            clearance: m(|t| t.clearance),
            fall: m(|t| t.fall),
        }
    }
}

/// One sample of a traced `f64` rollout (after each physics step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TraceRow {
    /// Rollout time (s).
    pub t: f64,
    /// The prior clock's time τ (s) after the step.
    pub tau: f64,
    /// Trunk origin (m).
    pub x: f64,
    /// Trunk origin (m).
    pub y: f64,
    /// Trunk origin (m).
    pub z: f64,
    /// Trunk pitch (rad).
    pub pitch: f64,
    /// Total foot normal force (N).
    pub foot_force: f64,
    /// Per-foot normal force (N), feet in the simulator's order.
    pub foot_forces: [f64; 4],
    /// Non-foot contact points.
    pub non_foot_contacts: usize,
    /// Non-foot clearance (m, [`World::nonfoot_clearance`]).
    pub clearance: f64,
    /// Largest commanded torque ratio `|τ|/τ̄` over the joints.
    pub torque_ratio: f64,
    /// Thigh target (rad).
    pub thigh_target: f64,
    /// Knee target (rad).
    pub knee_target: f64,
}

/// `J`, its gradient and the torque constraint's gradient at one θ.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The terms.
    pub terms: Terms<f64>,
    /// `∂J/∂θ`.
    pub grad_objective: Vec<f64>,
    /// `∂g_τ/∂θ`.
    pub grad_torque_ratio: Vec<f64>,
}

impl Evaluation {
    /// The mean of the scenarios' evaluations `per` (not empty, equal lengths): the
    /// expected objective's terms and gradients.
    pub fn mean(per: &[Evaluation]) -> Evaluation {
        let n = per.first().map_or(0, |e| e.grad_objective.len());
        let k = per.len().max(1) as f64;
        let mut grad_objective = vec![0.0; n];
        let mut grad_torque_ratio = vec![0.0; n];
        for e in per {
            for i in 0..n {
                grad_objective[i] += e.grad_objective[i] / k;
                grad_torque_ratio[i] += e.grad_torque_ratio[i] / k;
            }
        }
        let terms: Vec<Terms<f64>> = per.iter().map(|e| e.terms).collect();
        Evaluation {
            terms: Terms::mean(&terms),
            grad_objective,
            grad_torque_ratio,
        }
    }
}

/// Running log-sum-exp with a primal shift: `smax = m + ln(Σ exp(β(y − m)))/β`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SoftMax<S: Scalar> {
    beta: f64,
    shift: f64,
    sum: S,
}

impl<S: Scalar> SoftMax<S> {
    pub(crate) fn new(beta: f64) -> Self {
        Self {
            beta,
            shift: f64::NEG_INFINITY,
            sum: S::zero(),
        }
    }
    pub(crate) fn push(&mut self, y: S) {
        let yv = y.val();
        if yv > self.shift {
            if self.shift.is_finite() {
                self.sum *= S::of((self.beta * (self.shift - yv)).exp());
            }
            self.shift = yv;
        }
        self.sum += ((y - S::of(self.shift)) * S::of(self.beta)).exp();
    }
    pub(crate) fn value(&self) -> S {
        if !self.shift.is_finite() {
            return S::zero();
        }
        S::of(self.shift) + self.sum.ln() / S::of(self.beta)
    }
}

/// Rotation matrix (row-major) of a unit quaternion `(x, y, z, w)`.
pub(crate) fn rotation<S: Scalar>(x: S, y: S, z: S, w: S) -> [[S; 3]; 3] {
    let (one, two) = (S::one(), S::of(2.0));
    [
        [
            one - two * (y * y + z * z),
            two * (x * y - z * w),
            two * (x * z + y * w),
        ],
        [
            two * (x * y + z * w),
            one - two * (x * x + z * z),
            two * (y * z - x * w),
        ],
        [
            two * (x * z - y * w),
            two * (y * z + x * w),
            one - two * (x * x + y * y),
        ],
    ]
}

/// Adds the scenario's velocity kick `[linear (world); angular (trunk)]` to the state's
/// velocity `v`: `v[0..3]` is the trunk-frame linear velocity, so the world-frame kick is
/// rotated into it by the trunk orientation of `q`.
pub(crate) fn add_kick<S: Scalar>(q: &[S], v: &mut [S], kick: &[f64; 6]) {
    let r = rotation(q[3], q[4], q[5], q[6]);
    for i in 0..3 {
        for (k, row) in r.iter().enumerate() {
            v[i] += row[i] * S::of(kick[k]);
        }
        v[3 + i] += S::of(kick[3 + i]);
    }
}

/// One member of the scenario set: the scenario and the simulator settings it implies.
#[derive(Debug, Clone)]
pub(crate) struct Member {
    pub(crate) scenario: Scenario,
    pub(crate) sim: SimSettings,
}

/// The objective over a fixed model, simulator settings, scenario set and base main points:
/// `J(θ)` is the mean of eq. (1) over the scenarios ([`crate::scenario`]; one nominal
/// scenario unless `robust.enabled`).
#[derive(Debug, Clone)]
pub struct Objective {
    pub(crate) model: Model<f64>,
    pub(crate) sim: SimSettings,
    pub(crate) settings: ObjectiveSettings,
    pub(crate) base: MainPoints,
    pub(crate) geometry: LegGeometry,
    pub(crate) members: Vec<Member>,
    pub(crate) idx_q: Vec<usize>,
    pub(crate) settle_steps: usize,
    pub(crate) weight: f64,
    /// Physics steps after which the rollout ends (`duration`) or is cut (cycles mode).
    max_steps: usize,
    /// Steps per control period (the residual's hold).
    hold_steps: usize,
}

impl Objective {
    /// Validates the settings, the base main points (full MPTG validation) and the model,
    /// and builds the scenario set.
    pub fn new(
        model: Model<f64>,
        sim: SimSettings,
        settings: ObjectiveSettings,
        base: MainPoints,
        geometry: LegGeometry,
    ) -> Result<Self, OptError> {
        settings.validate()?;
        sim.validate().map_err(OptError::World)?;
        base.validate(&geometry)?;
        let world = World::new(model.clone(), sim.clone()).map_err(OptError::World)?;
        if world.actuation().len() != N_JOINTS {
            return Err(OptError::Model(format!(
                "model `{}` has {} actuated joints, the MPTG drives {N_JOINTS}",
                model.name,
                world.actuation().len()
            )));
        }
        if !matches!(
            model.bodies.first().map(|b| &b.joint),
            Some(lunar_model::JointType::FreeFlyer)
        ) {
            return Err(OptError::Model(format!(
                "model `{}` has a fixed base; the jump objective needs a floating base",
                model.name
            )));
        }
        if world.feet().is_empty() {
            return Err(OptError::Model(format!(
                "model `{}` has no foot spheres matching the simulator's foot_links",
                model.name
            )));
        }
        let members = scenarios(&settings.robust)
            .into_iter()
            .map(|scenario| {
                let sim = scenario.apply(&sim);
                sim.validate().map_err(OptError::World)?;
                Ok(Member { scenario, sim })
            })
            .collect::<Result<Vec<_>, OptError>>()?;
        let r = &settings.rollout;
        let dt = sim.dt;
        let settle_steps = (r.settle_time / dt).round() as usize;
        // cycles mode: K clock cycles, cut at twice K·T (a touchdown clock holds each cycle
        // for the flight's excess; `lunar_env::time_for_jumps` allows the same factor)
        let max_time = match r.duration {
            Some(d) => d,
            None => 2.0 * r.cycles as f64 * base.period,
        };
        let max_steps = ((max_time / dt).round() as usize).max(1);
        let hold_steps = ((r.control_dt / dt).round() as usize).max(1);
        let weight = model.total_mass() * sim.gravity_magnitude();
        let idx_q = world.actuation().idx_q.clone();
        Ok(Self {
            model,
            sim,
            settings,
            base,
            geometry,
            members,
            idx_q,
            settle_steps,
            weight: weight.max(f64::MIN_POSITIVE),
            max_steps,
            hold_steps,
        })
    }

    /// The settings.
    pub fn settings(&self) -> &ObjectiveSettings {
        &self.settings
    }
    /// The base main points (coordinates not in θ are taken from them).
    pub fn base(&self) -> &MainPoints {
        &self.base
    }
    /// The leg geometry.
    pub fn geometry(&self) -> &LegGeometry {
        &self.geometry
    }
    /// The (nominal) simulator settings.
    pub fn sim(&self) -> &SimSettings {
        &self.sim
    }
    /// Most physics steps per rollout (the horizon `duration`, or the cut at 2·K·T).
    pub fn n_steps(&self) -> usize {
        self.max_steps
    }
    /// The scenarios (the first is the nominal one unless `robust.include_nominal` is off).
    pub fn scenarios(&self) -> Vec<&Scenario> {
        self.members.iter().map(|m| &m.scenario).collect()
    }
    /// θ of the base main points.
    pub fn theta0(&self) -> Vec<f64> {
        self.settings.params.theta(&self.base)
    }

    /// `J(θ)` and its terms in `f64`: the mean over the scenarios (in parallel).
    pub fn value(&self, theta: &[f64]) -> Result<Terms<f64>, OptError> {
        Ok(Terms::mean(&self.scenario_values(theta)?))
    }

    /// The terms of every scenario (one primal rollout each, in parallel).
    pub fn scenario_values(&self, theta: &[f64]) -> Result<Vec<Terms<f64>>, OptError> {
        self.members
            .par_iter()
            .map(|m| self.rollout_in::<f64>(m, theta, None, None))
            .collect()
    }

    /// The first scenario's terms and per-step trace; its first row is the settled state at
    /// t = 0 (before the first MPTG step).
    pub fn trace(&self, theta: &[f64]) -> Result<(Terms<f64>, Vec<TraceRow>), OptError> {
        self.trace_scenario(0, theta)
    }

    /// [`Objective::trace`] of scenario `i`.
    pub fn trace_scenario(
        &self,
        i: usize,
        theta: &[f64],
    ) -> Result<(Terms<f64>, Vec<TraceRow>), OptError> {
        let m = self.members.get(i).ok_or_else(|| {
            OptError::Model(format!(
                "scenario {i} does not exist ({} scenarios)",
                self.members.len()
            ))
        })?;
        let mut rows = Vec::with_capacity(self.max_steps + 1);
        let t = self.rollout_in::<f64>(m, theta, Some(&mut rows), None)?;
        Ok((t, rows))
    }

    /// `J`, `∂J/∂θ` and `∂g_τ/∂θ` (means over the scenarios) by forward-mode dual numbers,
    /// in chunks of [`GRADIENT_CHUNK`] directions.
    pub fn gradient(&self, theta: &[f64]) -> Result<Evaluation, OptError> {
        self.gradient_chunked::<GRADIENT_CHUNK>(theta)
    }

    /// [`Objective::gradient`] with chunks of `C` directions (`⌈n/C⌉` dual rollouts per
    /// scenario; the scenarios in parallel).
    pub fn gradient_chunked<const C: usize>(&self, theta: &[f64]) -> Result<Evaluation, OptError> {
        self.settings.params.check_len(theta.len())?;
        let per: Vec<Evaluation> = self
            .members
            .par_iter()
            .map(|m| self.member_gradient::<C>(m, theta))
            .collect::<Result<_, _>>()?;
        Ok(Evaluation::mean(&per))
    }

    fn member_gradient<const C: usize>(
        &self,
        member: &Member,
        theta: &[f64],
    ) -> Result<Evaluation, OptError> {
        let n = theta.len();
        let mut grad_objective = vec![0.0; n];
        let mut grad_torque_ratio = vec![0.0; n];
        let mut terms = None;
        for start in (0..n).step_by(C) {
            let th: Vec<DualSVec64<C>> = theta
                .iter()
                .enumerate()
                .map(|(i, &x)| {
                    let d = DualSVec64::<C>::from_re(x);
                    if (start..start + C).contains(&i) {
                        d.derivative(i - start)
                    } else {
                        d
                    }
                })
                .collect();
            let t = self.rollout_in::<DualSVec64<C>>(member, &th, None, None)?;
            let go = t.objective.eps.unwrap_generic(Const::<C>, U1);
            let gt = t.torque_ratio.eps.unwrap_generic(Const::<C>, U1);
            for i in start..(start + C).min(n) {
                grad_objective[i] = go[i - start];
                grad_torque_ratio[i] = gt[i - start];
            }
            terms.get_or_insert(t.val());
        }
        Ok(Evaluation {
            terms: terms.expect("n ≥ 6 directions"),
            grad_objective,
            grad_torque_ratio,
        })
    }

    /// The nominal scenario's rollout in scalar `S` (θ seeded by the caller); fills `trace`
    /// when given.
    pub fn rollout<S: Scalar>(
        &self,
        theta: &[S],
        trace: Option<&mut Vec<TraceRow>>,
    ) -> Result<Terms<S>, OptError> {
        self.rollout_in(&self.members[0], theta, trace, None)
    }

    /// Spawns the robot as the jump tasks do (`lunar_env::JumpEnv::reset`): at the origin in
    /// the posture `pose` (with the scenario's joint offsets), trunk at the scenario's roll
    /// and pitch, lowest foot sphere `stand_clearance` above the ground (found in `S`); then
    /// settles holding that posture, adds the scenario's velocity kick and restarts the clock
    /// at t = 0. Returns the held posture. Records the states on `tape` (state 0 the spawn,
    /// `settle_steps` the kicked settled state).
    fn spawn_and_settle<S: Scalar>(
        &self,
        world: &mut World<S>,
        scenario: &Scenario,
        pose: &[S],
        tape: &mut Option<&mut Tape>,
    ) -> Result<Vec<S>, OptError> {
        let held = Self::held_posture(scenario, pose);
        let (q, v) = self.spawn_state(world, scenario, &held)?;
        world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
        let ss = self.settle_steps;
        if ss > 0 {
            record(tape, 0, world);
        }
        for s in 0..ss {
            world.step(&held).map_err(|source| OptError::Sim {
                time: world.time() - self.settings.rollout.settle_time,
                source,
            })?;
            if s + 1 < ss {
                record(tape, s + 1, world);
            }
        }
        let q: Vec<S> = world.q().iter().copied().collect();
        let mut v: Vec<S> = world.v().iter().copied().collect();
        add_kick(&q, &mut v, &scenario.kick);
        world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
        record(tape, ss, world);
        Ok(held)
    }

    /// The posture held while settling: `pose` plus the scenario's joint offsets.
    pub(crate) fn held_posture<S: Scalar>(scenario: &Scenario, pose: &[S]) -> Vec<S> {
        pose.iter()
            .zip(&scenario.joint_offsets)
            .map(|(p, o)| *p + S::of(*o))
            .collect()
    }

    /// The spawn state `(q, v = 0)` of [`Objective::spawn_and_settle`] for the posture
    /// `held` (in `S`: the spawn height depends on θ through the posture).
    pub(crate) fn spawn_state<S: Scalar>(
        &self,
        world: &mut World<S>,
        scenario: &Scenario,
        held: &[S],
    ) -> Result<(Vec<S>, Vec<S>), OptError> {
        let [roll, pitch] = scenario.roll_pitch;
        let (cr, sr) = ((0.5 * roll).cos(), (0.5 * roll).sin());
        let (cp, sp) = ((0.5 * pitch).cos(), (0.5 * pitch).sin());
        let nq = self.model.nq;
        let mut q = vec![S::zero(); nq];
        // q_y(pitch) · q_x(roll) as (x, y, z, w), as the jump tasks spawn
        for (k, c) in [cp * sr, sp * cr, -sp * sr, cp * cr]
            .into_iter()
            .enumerate()
        {
            q[3 + k] = S::of(c);
        }
        q[2] = S::one();
        for (j, &iq) in self.idx_q.iter().enumerate() {
            q[iq] = held[j];
        }
        let v = vec![S::zero(); self.model.nv];
        world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
        world.update_kinematics().map_err(OptError::World)?;
        let mut lowest: Option<S> = None;
        for f in world.feet() {
            let p = &world.primitives()[f.primitive];
            let x = &world.data().world_from_body[p.body];
            let z = (x.rotation * p.points[0] + x.translation).z - p.radius;
            if lowest.is_none_or(|l| z.val() < l.val()) {
                lowest = Some(z);
            }
        }
        let lowest = lowest.expect("feet checked in Objective::new");
        q[2] += S::of(self.settings.rollout.stand_clearance) - lowest;
        Ok((q, v))
    }

    /// The end-of-cycle error of eq. (4b) at the state `(q, v)`: tilt plus the scaled trunk
    /// velocities.
    fn end_error<S: Scalar>(&self, q: &[S], v: &[S]) -> S {
        let sm = &self.settings.smoothing;
        let (sw, sv) = (
            S::of(sm.terminal_angular_scale),
            S::of(sm.terminal_linear_scale),
        );
        let mut e = S::of(2.0) * (q[3] * q[3] + q[4] * q[4]);
        for i in 0..3 {
            e += sv * sv * v[i] * v[i] + sw * sw * v[3 + i] * v[3 + i];
        }
        e
    }

    /// The rollout of scenario `member` in scalar `S`.
    ///
    /// The prior is read at the [`PriorClock`]'s time `τ`, advanced after every physics step
    /// with `touching` = some foot's normal force above `rollout.contact_force`, as the jump
    /// tasks run it. The clock runs on primal values; its derivative treats the touchdown
    /// step as fixed (like every contact event) and carries `t_5` through the hold: while
    /// holding, the prior is read at the `S`-valued `t_5`, so the held target is point 5
    /// exactly, value and derivative; after a hold `τ = t_5 + m·dt` (mod T) and so
    /// `∂τ/∂t_5 = 1`. The rollout ends after K clock cycles (or at `duration`, or the cut at
    /// 2·K·T), or at a fall (more than `fall_contacts` non-foot contact points), or with
    /// `stop_at_touchdown` at the first touchdown after a flight (the end-of-cycle term then
    /// read at the last airborne state; the step index of the stop is fixed in the
    /// derivative, like every contact event). `tape`
    /// records what the adjoint's backward pass needs ([`crate::adjoint`]).
    pub(crate) fn rollout_in<S: Scalar>(
        &self,
        member: &Member,
        theta: &[S],
        mut trace: Option<&mut Vec<TraceRow>>,
        mut tape: Option<&mut Tape>,
    ) -> Result<Terms<S>, OptError> {
        let set = self.settings.params;
        let mptg = GenericMptg::new(set, &self.base, theta, self.geometry)?;
        let primal: Vec<f64> = theta.iter().map(|x| x.val()).collect();
        let points = set.apply(&self.base, &primal)?;
        let r = &self.settings.rollout;
        let mut clock = PriorClock::new(r.clock, &points);
        let t5 = theta[PRE_LANDING_POINT];
        let t5_shift = t5 - S::of(t5.val());
        let mut world =
            World::new(self.model.cast::<S>(), member.sim.clone()).map_err(OptError::World)?;
        let mut pose = vec![S::zero(); N_JOINTS];
        mptg.joint_targets(0.0, &mut pose)?;
        let held = self.spawn_and_settle(&mut world, &member.scenario, &pose, &mut tape)?;
        if let Some(tp) = tape.as_deref_mut() {
            tp.held = std::array::from_fn(|j| held[j].val());
        }
        if let Some(rows) = trace.as_deref_mut() {
            rows.push(start_row(&world, &held));
        }
        let pd = PdGains::of(&world);
        let dt = self.sim.dt;
        let mut targets = vec![S::zero(); N_JOINTS];
        let mut scratch = (targets.clone(), targets.clone());
        let mut residual = member.scenario.residual();
        let mut u = [0.0; N_JOINTS];
        let mut sums = Sums::<S>::new(&self.settings);
        let mut held_once = false;
        // stop_at_touchdown: airborne steps in a row, a flight seen, the last airborne state's
        // end-of-cycle error
        let min_air = ((r.min_flight / dt).round() as usize).max(1);
        let (mut air_steps, mut flown, mut air_error) = (0usize, false, S::zero());
        let (mut lift_z, mut air_top) = (0.0f64, 0.0f64);
        let mut fall_at: Option<f64> = None;
        let x0 = world.q()[0];
        for k in 0..self.max_steps {
            let t = k as f64 * dt;
            let tau = S::of(clock.tau()) + if held_once { t5_shift } else { S::zero() };
            self.prior_targets(&mptg, tau, &pd, &mut targets, &mut scratch)?;
            if k % self.hold_steps == 0 {
                residual.next(&mut u);
            }
            for (tg, du) in targets.iter_mut().zip(&u) {
                *tg += S::of(*du);
            }
            if let Some(tp) = tape.as_deref_mut() {
                tp.steps.push(TapeStep {
                    targets: std::array::from_fn(|j| targets[j].val()),
                    tau: clock.tau(),
                    shifted: held_once,
                    ..TapeStep::default()
                });
            }
            // commanded torques at the step's start state (what the PD law sees)
            let ratio_max = sums.torques(&world, &targets, &pd);
            let info = world
                .step(&targets)
                .map_err(|source| OptError::Sim { time: t, source })?;
            let after = sums.after_step(&world, r.contact_force);
            record(&mut tape, self.settle_steps + k + 1, &world);
            if let Some(rows) = trace.as_deref_mut() {
                rows.push(step_row(
                    &world,
                    t + dt,
                    clock.tau(),
                    &after,
                    &info,
                    ratio_max,
                    &targets,
                ));
            }
            let wrapped = clock.advance(dt, after.touching);
            held_once |= clock.holding();
            let fell = info.nontactile_contacts > r.fall_contacts;
            let touchdown = r.stop_at_touchdown && flown && after.touching;
            let q = world.q();
            if after.touching {
                air_steps = 0;
            } else {
                if air_steps == 0 {
                    (lift_z, air_top) = (q[2].val(), q[2].val());
                }
                air_steps += 1;
                air_top = air_top.max(q[2].val());
                flown |= air_steps >= min_air && air_top > lift_z + r.min_rise;
                if r.stop_at_touchdown {
                    air_error = self.end_error(q.as_slice(), world.v().as_slice());
                }
            }
            let last = fell
                || touchdown
                || k + 1 == self.max_steps
                || (r.duration.is_none() && clock.cycles() as usize >= r.cycles);
            if wrapped || last {
                let e = if touchdown {
                    air_error
                } else {
                    self.end_error(world.q().as_slice(), world.v().as_slice())
                };
                if let Some(tp) = tape.as_deref_mut() {
                    // the step whose end state carries the term (the last airborne one)
                    let i = tp.steps.len() - if touchdown { 2 } else { 1 };
                    tp.steps[i].terminal = true;
                }
                let apex = sums.end_cycle(e);
                if let Some(tp) = tape.as_deref_mut() {
                    tp.apex.push(apex);
                }
            }
            if let Some(step) = tape.as_deref_mut().and_then(|tp| tp.steps.last_mut()) {
                step.foot = after.foot_force.val();
                step.tilt = after.tilt.val();
                step.gap = after.gap.val();
                step.cycle_end = wrapped || last;
            }
            if fell {
                fall_at = Some(t + dt);
            }
            if last {
                break;
            }
        }
        // progress through the horizon when the rollout stopped (1 without a fall)
        let progress = match (fall_at, r.duration) {
            (None, _) => 1.0,
            (Some(tf), Some(d)) => tf / d,
            (Some(_), None) => (clock.cycles() as f64 + clock.phase()) / r.cycles as f64,
        };
        let lost = (1.0 - progress).clamp(0.0, 1.0);
        let distance = world.q()[0] - x0;
        Ok(sums.terms(&self.settings, self.weight, distance, lost, tape))
    }

    /// The prior's PD targets at clock time `tau`, with the velocity feed-forward
    /// `K_d/K_p · (a(τ + dt) − a(τ − dt))/(2 dt)` when enabled (`scratch`: the two reads).
    fn prior_targets<S: Scalar>(
        &self,
        mptg: &GenericMptg<S>,
        tau: S,
        pd: &PdGains<S>,
        targets: &mut [S],
        scratch: &mut (Vec<S>, Vec<S>),
    ) -> Result<(), OptError> {
        mptg.joint_targets_at(tau, targets)?;
        if self.settings.rollout.velocity_feedforward {
            let dt = self.sim.dt;
            let (ahead, behind) = scratch;
            mptg.joint_targets_at(tau + S::of(dt), ahead)?;
            mptg.joint_targets_at(tau - S::of(dt), behind)?;
            for j in 0..N_JOINTS {
                if pd.kp[j].val() > 0.0 {
                    let qd = (ahead[j] - behind[j]) / S::of(2.0 * dt);
                    targets[j] += pd.kd[j] / pd.kp[j] * qd;
                }
            }
        }
        Ok(())
    }
}

/// The world's PD gains and joint indices, and `1/effort` (0 for an unbounded joint).
struct PdGains<S: Scalar> {
    kp: Vec<S>,
    kd: Vec<S>,
    idx_q: Vec<usize>,
    idx_v: Vec<usize>,
    inv_effort: Vec<f64>,
}

impl<S: Scalar> PdGains<S> {
    fn of(world: &World<S>) -> Self {
        let act = world.actuation();
        Self {
            kp: act.kp.clone(),
            kd: act.kd.clone(),
            idx_q: act.idx_q.clone(),
            idx_v: act.idx_v.clone(),
            inv_effort: act
                .effort
                .iter()
                .map(|e| {
                    if e.val().is_finite() {
                        1.0 / e.val()
                    } else {
                        0.0
                    }
                })
                .collect(),
        }
    }
}

/// What a physics step leaves for the objective and the trace.
struct AfterStep<S: Scalar> {
    /// Σ foot normal force (N), and per foot (the first four).
    foot_force: S,
    per_foot: [f64; 4],
    /// Some foot above the touch threshold.
    touching: bool,
    /// Trunk tilt `2(q_x² + q_y²)` and the non-foot gap (m).
    tilt: S,
    gap: S,
}

/// The running sums of eq. (1)'s terms over a rollout.
struct Sums<S: Scalar> {
    apex: SoftMax<S>,
    apex_sharpness: f64,
    apex_sum: S,
    cycles: usize,
    torque_max: SoftMax<S>,
    excess: S,
    low_gap: SoftMax<S>,
    attitude: S,
    nonfoot: S,
    terminal: S,
    steps: usize,
    /// Contact-force scale of the attitude weight.
    f0: S,
}

impl<S: Scalar> Sums<S> {
    fn new(settings: &ObjectiveSettings) -> Self {
        let sm = &settings.smoothing;
        Self {
            apex: SoftMax::new(sm.apex_sharpness),
            apex_sharpness: sm.apex_sharpness,
            apex_sum: S::zero(),
            cycles: 0,
            torque_max: SoftMax::new(sm.torque_sharpness),
            excess: S::zero(),
            low_gap: SoftMax::new(settings.clearance.sharpness),
            attitude: S::zero(),
            nonfoot: S::zero(),
            terminal: S::zero(),
            steps: 0,
            f0: S::of(sm.contact_force_scale),
        }
    }

    /// The commanded torque ratios `|τ_j|/effort_j` at the world's state: into the soft
    /// maximum and the squared excess over 1; returns the largest (primal).
    fn torques(&mut self, world: &World<S>, targets: &[S], pd: &PdGains<S>) -> f64 {
        let (q, v) = (world.q(), world.v());
        let mut ratio_max = 0.0f64;
        for j in 0..N_JOINTS {
            if pd.inv_effort[j] == 0.0 {
                continue;
            }
            let tau = pd.kp[j] * (targets[j] - q[pd.idx_q[j]]) - pd.kd[j] * v[pd.idx_v[j]];
            let r = tau.abs() * S::of(pd.inv_effort[j]);
            ratio_max = ratio_max.max(r.val());
            self.torque_max.push(r);
            if r.val() > 1.0 {
                let e = r - S::one();
                self.excess += e * e;
            }
        }
        ratio_max
    }

    /// After a physics step: the apex, gap, contact-weighted attitude and non-foot force sums.
    fn after_step(&mut self, world: &World<S>, contact_force: f64) -> AfterStep<S> {
        self.steps += 1;
        let q = world.q();
        self.apex.push(q[2]);
        let gap = world.nonfoot_gap();
        if gap.val().is_finite() {
            self.low_gap.push(-gap);
        }
        let tilt = S::of(2.0) * (q[3] * q[3] + q[4] * q[4]);
        let mut f = S::zero();
        let mut per_foot = [0.0; 4];
        let mut touching = false;
        for (i, foot) in world.feet().iter().enumerate() {
            f += foot.normal_force;
            touching |= foot.normal_force.val() > contact_force;
            if i < per_foot.len() {
                per_foot[i] = foot.normal_force.val();
            }
        }
        self.attitude += tilt * f / (f + self.f0);
        let mut g = S::zero();
        for c in world.contacts().iter().filter(|c| c.foot.is_none()) {
            g += c.normal_force;
        }
        self.nonfoot += g;
        AfterStep {
            foot_force: f,
            per_foot,
            touching,
            tilt,
            gap,
        }
    }

    /// The end of a cycle with end-of-cycle error `e` ([`Objective::end_error`]): the
    /// cycle's soft apex (returned, primal), which restarts.
    fn end_cycle(&mut self, e: S) -> f64 {
        self.terminal += e;
        let apex = self.apex.value();
        self.apex_sum += apex;
        self.cycles += 1;
        self.apex = SoftMax::new(self.apex_sharpness);
        apex.val()
    }

    /// Eq. (1)'s terms from the sums: `distance` (m) the trunk's x travel, `lost` the fraction
    /// of the horizon lost to a fall, `weight` (N) the robot's.
    fn terms(
        self,
        settings: &ObjectiveSettings,
        weight: f64,
        distance: S,
        lost: f64,
        tape: Option<&mut Tape>,
    ) -> Terms<S> {
        let (cl, w) = (&settings.clearance, &settings.weights);
        let n = S::of(self.steps as f64);
        let c = S::of(self.cycles as f64);
        let h = self.apex_sum / c;
        let d = distance / c;
        let a = self.attitude / n;
        let e = self.excess / n;
        let nc = self.nonfoot / (n * S::of(weight));
        let clearance = -self.low_gap.value();
        let deficit = (S::of(cl.goal) - clearance) / S::of(cl.goal);
        let clearance_penalty = if deficit.val() > 0.0 {
            deficit * deficit
        } else {
            S::zero()
        };
        if let Some(tp) = tape {
            tp.torque_smax = self.torque_max.value().val();
            tp.clearance = clearance.val();
            tp.deficit = deficit.val();
        }
        let terminal = self.terminal / c;
        let objective = -S::of(w.apex) * h - S::of(w.distance) * d
            + S::of(w.attitude) * a
            + S::of(w.torque) * e
            + S::of(w.non_foot_contact) * nc
            + S::of(w.terminal) * terminal
            + S::of(cl.weight) * clearance_penalty
            + S::of(w.fall * lost);
        Terms {
            objective,
            apex: h,
            distance: d,
            attitude: a,
            torque_excess: e,
            non_foot: nc,
            torque_ratio: self.torque_max.value(),
            terminal,
            clearance,
            fall: S::of(lost),
        }
    }
}

/// The trace's first row: the settled start.
fn start_row<S: Scalar>(world: &World<S>, held: &[S]) -> TraceRow {
    let q = world.q();
    TraceRow {
        t: 0.0,
        tau: 0.0,
        x: q[0].val(),
        y: q[1].val(),
        z: q[2].val(),
        pitch: 0.0,
        foot_force: 0.0,
        foot_forces: [0.0; 4],
        non_foot_contacts: 0,
        clearance: world.nonfoot_clearance(),
        torque_ratio: 0.0,
        thigh_target: held[1].val(),
        knee_target: held[2].val(),
    }
}

/// The trace row after a physics step ending at time `t`.
fn step_row<S: Scalar>(
    world: &World<S>,
    t: f64,
    tau: f64,
    after: &AfterStep<S>,
    info: &lunar_sim::StepInfo,
    torque_ratio: f64,
    targets: &[S],
) -> TraceRow {
    let q = world.q();
    let qv: Vec<f64> = (3..7).map(|i| q[i].val()).collect();
    let rpy = lunar_sim::quat_to_rpy(qv[0], qv[1], qv[2], qv[3]);
    TraceRow {
        t,
        tau,
        x: q[0].val(),
        y: q[1].val(),
        z: q[2].val(),
        pitch: rpy[1],
        foot_force: after.foot_force.val(),
        foot_forces: after.per_foot,
        non_foot_contacts: info.nontactile_contacts,
        clearance: after.gap.val(),
        torque_ratio,
        thigh_target: targets[1].val(),
        knee_target: targets[2].val(),
    }
}

#[cfg(test)]
mod tests {
    use super::SoftMax;

    /// The running, shifted soft maximum equals the textbook log-sum-exp (computed here
    /// directly, safe for these magnitudes) to 1e-12, and lies within `ln(n)/β` above the max.
    #[test]
    fn soft_max_matches_log_sum_exp() {
        let ys = [0.1, 0.35, 0.2, 0.349, -0.3, 0.05];
        let beta = 20.0;
        let mut s = SoftMax::<f64>::new(beta);
        for &y in &ys {
            s.push(y);
        }
        let direct = ys.iter().map(|y| (beta * y).exp()).sum::<f64>().ln() / beta;
        assert!(
            (s.value() - direct).abs() < 1e-12,
            "{} vs {direct}",
            s.value()
        );
        let max = 0.35;
        assert!(s.value() >= max && s.value() <= max + (ys.len() as f64).ln() / beta);
    }
}

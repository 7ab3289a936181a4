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
//! (1) J = −w_h·H − w_d·D + w_a·A + w_τ·E + w_n·N_c                     (minimised)
//! (2) H = (1/C) Σ_c  smax_β{z_k : k ∈ c},   smax_β(y) = max y + ln Σ exp(β(y_k − max y))/β
//! (3) A = (1/N) Σ_k  (1 − R_zz,k) · F_k/(F_k + f₀),   1 − R_zz = 2(q_x² + q_y²)
//! (4) E = (1/N) Σ_k Σ_j  max(0, |τ_jk|/τ̄_j − 1)²,   N_c = (1/N) Σ_k G_k/(m g)
//!     D = (x_N − x_0)/C
//! (4b) S = (1/C) Σ_c [ (1 − R_zz) + (s_ω‖ω‖)² + (s_v‖v‖)² ] at the end of cycle c
//! (5) g_τ = smax_{β_τ}{|τ_jk|/τ̄_j}   (the torque constraint g_τ ≤ r̄ of the SCP)
//! ```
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
use lunar_mptg::{LegGeometry, MainPoints, N_JOINTS};
use lunar_sim::{SimSettings, World};
use nalgebra::{Const, U1};
use num_dual::DualSVec64;
use serde::Serialize;

use crate::error::OptError;
use crate::params::GenericMptg;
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
        }
    }
}

/// One sample of a traced `f64` rollout (after each physics step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TraceRow {
    /// MPTG time (s).
    pub t: f64,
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

/// The objective over a fixed model, simulator settings and base main points.
#[derive(Debug, Clone)]
pub struct Objective {
    pub(crate) model: Model<f64>,
    pub(crate) sim: SimSettings,
    pub(crate) settings: ObjectiveSettings,
    pub(crate) base: MainPoints,
    pub(crate) geometry: LegGeometry,
    /// `lowest foot point − z_foot(0)`: the constant part of the spawn height (m).
    pub(crate) foot_offset: f64,
    pub(crate) nq: usize,
    pub(crate) nv: usize,
    pub(crate) idx_q: Vec<usize>,
    pub(crate) settle_steps: usize,
    pub(crate) weight: f64,
    pub(crate) n_steps: usize,
    pub(crate) steps_per_cycle: usize,
}

impl Objective {
    /// Validates the settings, the base main points (full MPTG validation) and settles the
    /// robot in its standing pose (`f64`, once).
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
        let mut world = World::new(model.clone(), sim.clone()).map_err(OptError::World)?;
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
        let r = &settings.rollout;
        // Spawn as the jump tasks do (`lunar_env::JumpEnv::reset`): level at the origin in the
        // MPTG initial posture a_MPTG(0), lowest foot sphere `stand_clearance` above the ground.
        // With all legs alike and the trunk level, that lowest point is `c + z_foot(0)` with a
        // constant `c` (thigh-joint height in the trunk minus the foot radius), found here once.
        let base_mptg = lunar_mptg::Mptg::new(base.clone(), geometry)?;
        let pose = base_mptg.joint_targets(0.0);
        let idx_q = world.actuation().idx_q.clone();
        let mut q: Vec<f64> = world.q().iter().copied().collect();
        for (j, &iq) in idx_q.iter().enumerate() {
            q[iq] = pose[j];
        }
        let v = vec![0.0; model.nv];
        world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
        world.update_kinematics().map_err(OptError::World)?;
        let lowest = world
            .feet()
            .iter()
            .map(|f| {
                let p = &world.primitives()[f.primitive];
                let x = &world.data().world_from_body[p.body];
                (x.rotation * p.points[0] + x.translation).z - p.radius
            })
            .fold(f64::INFINITY, f64::min);
        let foot_offset = lowest - base_mptg.foot(0.0).1;
        let dt = sim.dt;
        let settle_steps = (r.settle_time / dt).round() as usize;
        let duration = r.duration.unwrap_or(r.cycles as f64 * base.period);
        let n_steps = ((duration / dt).round() as usize).max(1);
        let steps_per_cycle = ((base.period / dt).round() as usize).max(1);
        let weight = model.total_mass() * sim.gravity_magnitude();
        let (nq, nv) = (model.nq, model.nv);
        Ok(Self {
            model,
            sim,
            settings,
            base,
            geometry,
            foot_offset,
            nq,
            nv,
            idx_q,
            settle_steps,
            weight: weight.max(f64::MIN_POSITIVE),
            n_steps,
            steps_per_cycle,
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
    /// The simulator settings.
    pub fn sim(&self) -> &SimSettings {
        &self.sim
    }
    /// Physics steps per rollout.
    pub fn n_steps(&self) -> usize {
        self.n_steps
    }
    /// θ of the base main points.
    pub fn theta0(&self) -> Vec<f64> {
        self.settings.params.theta(&self.base)
    }
    /// `J(θ)` and its terms in `f64` (one primal rollout).
    pub fn value(&self, theta: &[f64]) -> Result<Terms<f64>, OptError> {
        self.rollout::<f64>(theta, None)
    }

    /// [`Objective::value`] also returning the per-step trace; its first row is the settled
    /// state at t = 0 (before the first MPTG step).
    pub fn trace(&self, theta: &[f64]) -> Result<(Terms<f64>, Vec<TraceRow>), OptError> {
        let mut rows = Vec::with_capacity(self.n_steps + 1);
        let t = self.rollout::<f64>(theta, Some(&mut rows))?;
        Ok((t, rows))
    }

    /// `J`, `∂J/∂θ` and `∂g_τ/∂θ` by forward-mode dual numbers, in chunks of
    /// [`GRADIENT_CHUNK`] directions.
    pub fn gradient(&self, theta: &[f64]) -> Result<Evaluation, OptError> {
        self.gradient_chunked::<GRADIENT_CHUNK>(theta)
    }

    /// [`Objective::gradient`] with chunks of `C` directions (`⌈n/C⌉` dual rollouts).
    pub fn gradient_chunked<const C: usize>(&self, theta: &[f64]) -> Result<Evaluation, OptError> {
        self.settings.params.check_len(theta.len())?;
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
            let t = self.rollout::<DualSVec64<C>>(&th, None)?;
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

    /// The rollout in scalar `S` (θ seeded by the caller); fills `trace` when given.
    pub fn rollout<S: Scalar>(
        &self,
        theta: &[S],
        mut trace: Option<&mut Vec<TraceRow>>,
    ) -> Result<Terms<S>, OptError> {
        let mptg = GenericMptg::new(self.settings.params, &self.base, theta, self.geometry)?;
        let mut world =
            World::new(self.model.cast::<S>(), self.sim.clone()).map_err(OptError::World)?;
        // spawn (see `Objective::new`) and settle holding a_MPTG(0), all in S
        let mut pose = vec![S::zero(); N_JOINTS];
        mptg.joint_targets(0.0, &mut pose)?;
        let mut q0 = vec![S::zero(); self.nq];
        q0[6] = S::one();
        q0[2] = S::of(self.settings.rollout.stand_clearance - self.foot_offset)
            - mptg.spline().z.value(S::zero());
        for (j, &iq) in self.idx_q.iter().enumerate() {
            q0[iq] = pose[j];
        }
        let v0 = vec![S::zero(); self.nv];
        world.set_state(&q0, &v0, 0.0).map_err(OptError::World)?;
        for _ in 0..self.settle_steps {
            world.step(&pose).map_err(|source| OptError::Sim {
                time: world.time() - self.settings.rollout.settle_time,
                source,
            })?;
        }
        world
            .set_state(
                &world.q().iter().copied().collect::<Vec<S>>(),
                &world.v().iter().copied().collect::<Vec<S>>(),
                0.0,
            )
            .map_err(OptError::World)?;
        if let Some(rows) = trace.as_deref_mut() {
            let q = world.q();
            rows.push(TraceRow {
                t: 0.0,
                x: q[0].val(),
                y: q[1].val(),
                z: q[2].val(),
                pitch: 0.0,
                foot_force: 0.0,
                foot_forces: [0.0; 4],
                non_foot_contacts: 0,
                torque_ratio: 0.0,
                thigh_target: pose[1].val(),
                knee_target: pose[2].val(),
            });
        }
        let act = world.actuation();
        let (kp, kd) = (act.kp.clone(), act.kd.clone());
        let (idx_q, idx_v) = (act.idx_q.clone(), act.idx_v.clone());
        let inv_effort: Vec<f64> = act
            .effort
            .iter()
            .map(|e| {
                if e.val().is_finite() {
                    1.0 / e.val()
                } else {
                    0.0
                }
            })
            .collect();
        let sm = &self.settings.smoothing;
        let w = &self.settings.weights;
        let dt = self.sim.dt;
        let f0 = S::of(sm.contact_force_scale);
        let mut targets = vec![S::zero(); N_JOINTS];
        let (mut ahead, mut behind) = (targets.clone(), targets.clone());
        let feedforward = self.settings.rollout.velocity_feedforward;
        let mut apex_sum = S::zero();
        let mut cycles = 0usize;
        let mut apex = SoftMax::<S>::new(sm.apex_sharpness);
        let mut torque_max = SoftMax::<S>::new(sm.torque_sharpness);
        let (mut att, mut excess, mut nonfoot) = (S::zero(), S::zero(), S::zero());
        let mut terminal = S::zero();
        let x0 = world.q()[0];
        for k in 0..self.n_steps {
            let t = k as f64 * dt;
            mptg.joint_targets(t, &mut targets)?;
            if feedforward {
                mptg.joint_targets(t + dt, &mut ahead)?;
                mptg.joint_targets(t - dt, &mut behind)?;
                for j in 0..N_JOINTS {
                    if kp[j].val() > 0.0 {
                        let qd = (ahead[j] - behind[j]) / S::of(2.0 * dt);
                        targets[j] += kd[j] / kp[j] * qd;
                    }
                }
            }
            // commanded torques at the step's start state (what the PD law sees)
            let mut ratio_max = 0.0f64;
            {
                let (q, v) = (world.q(), world.v());
                for j in 0..N_JOINTS {
                    if inv_effort[j] == 0.0 {
                        continue;
                    }
                    let tau = kp[j] * (targets[j] - q[idx_q[j]]) - kd[j] * v[idx_v[j]];
                    let r = tau.abs() * S::of(inv_effort[j]);
                    ratio_max = ratio_max.max(r.val());
                    torque_max.push(r);
                    if r.val() > 1.0 {
                        let e = r - S::one();
                        excess += e * e;
                    }
                }
            }
            let info = world
                .step(&targets)
                .map_err(|source| OptError::Sim { time: t, source })?;
            let q = world.q();
            apex.push(q[2]);
            let tilt = S::of(2.0) * (q[3] * q[3] + q[4] * q[4]);
            let mut f = S::zero();
            let mut per_foot = [0.0; 4];
            for (i, foot) in world.feet().iter().enumerate() {
                f += foot.normal_force;
                if i < per_foot.len() {
                    per_foot[i] = foot.normal_force.val();
                }
            }
            att += tilt * f / (f + f0);
            let mut g = S::zero();
            for c in world.contacts().iter().filter(|c| c.foot.is_none()) {
                g += c.normal_force;
            }
            nonfoot += g;
            if let Some(rows) = trace.as_deref_mut() {
                let qv: Vec<f64> = (3..7).map(|i| q[i].val()).collect();
                let rpy = lunar_sim::quat_to_rpy(qv[0], qv[1], qv[2], qv[3]);
                rows.push(TraceRow {
                    t: t + dt,
                    x: q[0].val(),
                    y: q[1].val(),
                    z: q[2].val(),
                    pitch: rpy[1],
                    foot_force: f.val(),
                    foot_forces: per_foot,
                    non_foot_contacts: info.nontactile_contacts,
                    torque_ratio: ratio_max,
                    thigh_target: targets[1].val(),
                    knee_target: targets[2].val(),
                });
            }
            if (k + 1) % self.steps_per_cycle == 0 || k + 1 == self.n_steps {
                let v = world.v();
                let (sw, sv) = (
                    S::of(sm.terminal_angular_scale),
                    S::of(sm.terminal_linear_scale),
                );
                let mut e = S::of(2.0) * (q[3] * q[3] + q[4] * q[4]);
                for i in 0..3 {
                    e += sv * sv * v[i] * v[i] + sw * sw * v[3 + i] * v[3 + i];
                }
                terminal += e;
                apex_sum += apex.value();
                cycles += 1;
                apex = SoftMax::new(sm.apex_sharpness);
            }
        }
        let n = S::of(self.n_steps as f64);
        let c = S::of(cycles as f64);
        let h = apex_sum / c;
        let d = (world.q()[0] - x0) / c;
        let a = att / n;
        let e = excess / n;
        let nc = nonfoot / (n * S::of(self.weight));
        let objective = -S::of(w.apex) * h - S::of(w.distance) * d
            + S::of(w.attitude) * a
            + S::of(w.torque) * e
            + S::of(w.non_foot_contact) * nc
            + S::of(w.terminal) * (terminal / c);
        Ok(Terms {
            objective,
            apex: h,
            distance: d,
            attitude: a,
            torque_excess: e,
            non_foot: nc,
            torque_ratio: torque_max.value(),
            terminal: terminal / c,
        })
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

//! `∂J/∂θ` and `∂g_τ/∂θ` by the adjoint (reverse) method over the stored trajectory: one
//! `f64` rollout ([`Objective::rollout_in`] with a [`Tape`]) that records the states, then one
//! backward pass that, step by step from the end, re-evaluates the step Jacobians
//! `A_k = ∂x_{k+1}/∂x_k`, `B_k = ∂x_{k+1}/∂u_k` ([`lunar_sim::World::step_derivatives`]) and
//! propagates `λ_k = A_kᵀ λ_{k+1} + ∂ℓ/∂x_k`, `μ_k = B_kᵀ λ_{k+1} + ∂ℓ/∂u_k`. The MPTG enters
//! only through the joint targets and the spawn: `μ_k` is folded into one coefficient per
//! prior read `a(τ)` (the clock time τ of the step, `τ ± dt` for the velocity feed-forward;
//! after a touchdown hold τ carries `t_5`, as in the dual rollout), and
//! `Σ_m c_mᵀ ∂a(τ_m)/∂θ` plus the spawn state's `λ_0ᵀ ∂x_0/∂θ` is then evaluated by
//! forward-mode duals of the (cheap) MPTG and spawn alone. The cost is therefore one primal
//! rollout plus one `step_derivatives` per step, independent of the number of parameters up to
//! the MPTG's share. Over a scenario set the gradient is the mean of the scenarios' adjoints
//! (in parallel), as `J` is the mean of their objectives.
//!
//! Everything the rollout differentiates is covered: the clearance soft minimum through
//! [`lunar_sim::World::nonfoot_gap_gradient`], the scenario's velocity kick after settling
//! (its rotation into the trunk frame depends on the settled attitude), the residual noise
//! (a constant in the targets), the stop at a fall (the tape ends there; the fall term is
//! piecewise constant).
//!
//! Memory: the states `(q, v)` of every step, `8·(nq + nv)` bytes per step (A1: 296 B, 4.3 MB
//! for the default 5 cycles × 2.89 s + 0.3 s settling at 1 ms), plus the targets and six
//! numbers per step; `A_k`, `B_k` are recomputed, never stored. With
//! [`crate::RolloutSettings::adjoint_checkpoint`] = `L > 0` only every `L`-th state is kept and
//! each segment is re-simulated once in the backward pass (one more primal rollout, memory
//! `8·(nq + nv)·(N/L + L)` bytes).

use lunar_dynamics::joint::quat_to_matrix;
use lunar_model::Scalar;
use lunar_mptg::{LEGS, N_JOINTS, PRE_LANDING_POINT};
use lunar_sim::{StepDerivatives, World};
use nalgebra::{Const, DVector, U1, Vector3};
use num_dual::DualSVec64;
use rayon::prelude::*;

use crate::error::OptError;
use crate::objective::{Evaluation, Member, Objective, add_kick, rotation};
use crate::params::GenericMptg;

/// Directions per dual pass over the MPTG in the θ contraction.
const MPTG_CHUNK: usize = 6;

/// What the forward pass keeps for the backward pass.
#[derive(Debug, Default)]
pub(crate) struct Tape {
    /// `(q, v)` at the checkpoints (every `stride` states of the settle + main sequence:
    /// state 0 the spawn, `settle_steps` the kicked settled state, `settle_steps + k + 1`
    /// after main step `k`).
    pub(crate) q: Vec<f64>,
    pub(crate) v: Vec<f64>,
    pub(crate) stride: usize,
    /// The posture held while settling (rad, `N_JOINTS`).
    pub(crate) held: [f64; N_JOINTS],
    /// One entry per main step taken.
    pub(crate) steps: Vec<TapeStep>,
    /// Soft apex of each cycle (m).
    pub(crate) apex: Vec<f64>,
    /// Soft maximum of all torque ratios.
    pub(crate) torque_smax: f64,
    /// Soft minimum `h` of the non-foot gap (m) and the clearance deficit `(g − h)/g`.
    pub(crate) clearance: f64,
    pub(crate) deficit: f64,
}

/// One main step of the tape.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct TapeStep {
    /// PD targets applied (prior, feed-forward and residual; rad).
    pub(crate) targets: [f64; N_JOINTS],
    /// Prior clock time τ (s) the prior was read at, and whether τ carries `t_5`.
    pub(crate) tau: f64,
    pub(crate) shifted: bool,
    /// Σ foot normal force (N) and non-foot gap (m, `+∞` without probes), both at the step's
    /// start state; trunk tilt `1 − R_zz` after the step.
    pub(crate) foot: f64,
    pub(crate) gap: f64,
    pub(crate) tilt: f64,
    /// The step ends a cycle.
    pub(crate) cycle_end: bool,
    /// The end-of-cycle term (4b) is read at the state after this step (the cycle's last
    /// step, or the last airborne one before a `stop_at_touchdown`).
    pub(crate) terminal: bool,
}

/// Records the world's state as state `i` when `i` is a checkpoint.
pub(crate) fn record<S: Scalar>(tape: &mut Option<&mut Tape>, i: usize, world: &World<S>) {
    if let Some(tp) = tape.as_deref_mut()
        && i.is_multiple_of(tp.stride)
    {
        tp.q.extend(world.q().iter().map(|x| x.val()));
        tp.v.extend(world.v().iter().map(|x| x.val()));
    }
}

/// Coefficients `[J thigh, J knee, g thigh, g knee]` per leg on the prior read `a(τ)`.
#[derive(Debug, Clone, Copy)]
struct Read {
    tau: f64,
    shifted: bool,
    coef: [[f64; 4]; LEGS.len()],
}

/// The adjoint of the state and of the two scalars `(J, g_τ)`.
#[derive(Debug)]
struct Adjoint {
    lam: [DVector<f64>; 2],
    next: [DVector<f64>; 2],
    mu: [DVector<f64>; 2],
    /// Coefficients of the prior reads.
    reads: Vec<Read>,
    /// `λ` at the spawn state (its `q` depends on θ through the posture).
    spawn: [DVector<f64>; 2],
}

impl Objective {
    /// `J`, `∂J/∂θ` and `∂g_τ/∂θ` by the adjoint method (module [`crate::adjoint`]): the mean
    /// over the scenarios; equal to [`Objective::gradient`] up to rounding.
    pub fn gradient_adjoint(&self, theta: &[f64]) -> Result<Evaluation, OptError> {
        self.settings.params.check_len(theta.len())?;
        let per: Vec<Evaluation> = self
            .members
            .par_iter()
            .map(|m| self.member_adjoint(m, theta))
            .collect::<Result<_, _>>()?;
        Ok(Evaluation::mean(&per))
    }

    /// The adjoint gradient of one scenario.
    fn member_adjoint(&self, member: &Member, theta: &[f64]) -> Result<Evaluation, OptError> {
        let mut tape = Tape {
            stride: self.settings.rollout.adjoint_checkpoint.max(1),
            ..Tape::default()
        };
        let terms = self.rollout_in::<f64>(member, theta, None, Some(&mut tape))?;
        let mut world =
            World::new(self.model.clone(), member.sim.clone()).map_err(OptError::World)?;
        let ff = self.feedforward_gains(&world);
        let mut sd = StepDerivatives::new(&world);
        let nx = 2 * self.model.nv;
        let z = || DVector::zeros(nx);
        let mut adj = Adjoint {
            lam: [z(), z()],
            next: [z(), z()],
            mu: [DVector::zeros(N_JOINTS), DVector::zeros(N_JOINTS)],
            reads: Vec::with_capacity(3 * tape.steps.len() + 1),
            spawn: [z(), z()],
        };
        self.backward(member, &ff, &mut world, &mut sd, &tape, &mut adj)?;
        let (grad_objective, grad_torque_ratio) = self.contract(member, theta, &adj)?;
        Ok(Evaluation {
            terms,
            grad_objective,
            grad_torque_ratio,
        })
    }

    /// `K_d/K_p` per joint when the feed-forward is on and `K_p > 0` (else 0).
    fn feedforward_gains(&self, world: &World<f64>) -> Vec<f64> {
        let a = world.actuation();
        (0..N_JOINTS)
            .map(|j| {
                if self.settings.rollout.velocity_feedforward && a.kp[j] > 0.0 {
                    a.kd[j] / a.kp[j]
                } else {
                    0.0
                }
            })
            .collect()
    }

    /// Backward pass over the main steps, the kick, the settling steps and the spawn.
    fn backward(
        &self,
        member: &Member,
        ff: &[f64],
        world: &mut World<f64>,
        sd: &mut StepDerivatives,
        tape: &Tape,
        adj: &mut Adjoint,
    ) -> Result<(), OptError> {
        let nv = self.model.nv;
        let ss = self.settle_steps;
        let dt = self.sim.dt;
        let mut seg = Segment::new(tape, self.model.nq, nv, member.scenario.kick);
        let mut cycle = tape.apex.len();
        for k in (0..tape.steps.len()).rev() {
            let st = &tape.steps[k];
            if st.cycle_end {
                cycle -= 1;
            }
            let (q1, v1) = seg.state(world, ss, ss + k + 1)?;
            self.state_terms(tape, k, cycle, q1, v1, &mut adj.lam[0]);
            // step k: λ_k = A_kᵀ λ_{k+1}, μ_k = B_kᵀ λ_{k+1}
            let (q, v) = seg.state(world, ss, ss + k)?;
            let (q, v) = (q.to_vec(), v.to_vec());
            world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
            world
                .step_derivatives(&st.targets, sd)
                .map_err(|source| OptError::Sim {
                    time: k as f64 * dt,
                    source,
                })?;
            adj.pull_back(sd);
            self.start_terms(tape, k, world, sd, &q, &v, adj)?;
            adj.fold_step(st, ff, dt);
        }
        // the settled state: the distance reference x_0, then the kick added to it
        let (q, _) = seg.state(world, ss, ss)?;
        let q = q.to_vec();
        let r0 = quat_to_matrix(q[3], q[4], q[5], q[6]);
        let cycles = tape.apex.len() as f64;
        for i in 0..3 {
            adj.lam[0][i] += self.settings.weights.distance / cycles * r0[(0, i)];
        }
        adj.pull_back_kick(&q, &member.scenario.kick, nv);
        for s in (0..ss).rev() {
            let (q, v) = seg.state(world, ss, s)?;
            let (q, v) = (q.to_vec(), v.to_vec());
            world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
            world
                .step_derivatives(&tape.held, sd)
                .map_err(|source| OptError::Sim { time: 0.0, source })?;
            adj.pull_back(sd);
            adj.fold(0.0, false, &[0.0; N_JOINTS], dt);
        }
        for f in 0..2 {
            adj.spawn[f].copy_from(&adj.lam[f]);
        }
        Ok(())
    }

    /// `∂J/∂x_{k+1}` of the terms read after main step `k` (cycle `cycle`): apex, attitude
    /// tilt, end-of-cycle error, final distance; added to `lam`.
    fn state_terms(
        &self,
        tape: &Tape,
        k: usize,
        cycle: usize,
        q1: &[f64],
        v1: &[f64],
        lam: &mut DVector<f64>,
    ) {
        let nv = self.model.nv;
        let (w, sm) = (&self.settings.weights, &self.settings.smoothing);
        let st = &tape.steps[k];
        let n = tape.steps.len() as f64;
        let cycles = tape.apex.len() as f64;
        let r1 = quat_to_matrix(q1[3], q1[4], q1[5], q1[6]);
        let dtilt = tilt_gradient(q1);
        let zw = (sm.apex_sharpness * (q1[2] - tape.apex[cycle])).exp();
        let (f, f0) = (st.foot, sm.contact_force_scale);
        for i in 0..3 {
            lam[i] -= w.apex / cycles * zw * r1[(2, i)];
            lam[3 + i] += w.attitude / n * f / (f + f0) * dtilt[i];
        }
        if st.terminal {
            let (sw, sv) = (sm.terminal_angular_scale, sm.terminal_linear_scale);
            let c = w.terminal / cycles;
            for i in 0..3 {
                lam[3 + i] += c * dtilt[i];
                lam[nv + i] += c * 2.0 * sv * sv * v1[i];
                lam[nv + 3 + i] += c * 2.0 * sw * sw * v1[3 + i];
            }
        }
        if k + 1 == tape.steps.len() {
            for i in 0..3 {
                lam[i] -= w.distance / cycles * r1[(0, i)];
            }
        }
    }

    /// The terms of main step `k`'s start state `(q, v)` and targets, after its
    /// `step_derivatives` (so `world` holds that state's placements): contact sensors,
    /// commanded torques, the non-foot gap of the clearance soft minimum.
    #[allow(clippy::too_many_arguments)]
    fn start_terms(
        &self,
        tape: &Tape,
        k: usize,
        world: &World<f64>,
        sd: &StepDerivatives,
        q: &[f64],
        v: &[f64],
        adj: &mut Adjoint,
    ) -> Result<(), OptError> {
        let nv = self.model.nv;
        let (w, sm, cl) = (
            &self.settings.weights,
            &self.settings.smoothing,
            &self.settings.clearance,
        );
        let st = &tape.steps[k];
        let n = tape.steps.len() as f64;
        let (f, f0) = (st.foot, sm.contact_force_scale);
        let c_foot = w.attitude / n * st.tilt * f0 / ((f + f0) * (f + f0));
        adj.lam[0].axpy(c_foot, &sd.foot_force, 1.0);
        adj.lam[0].axpy(
            w.non_foot_contact / (n * self.weight),
            &sd.non_foot_force,
            1.0,
        );
        let act = world.actuation();
        for j in 0..N_JOINTS {
            let e = act.effort[j];
            if !e.is_finite() {
                continue;
            }
            let (iq, iv) = (act.idx_q[j], act.idx_v[j]);
            let tau = act.kp[j] * (st.targets[j] - q[iq]) - act.kd[j] * v[iv];
            let ratio = tau.abs() / e;
            let s = tau.signum() / e;
            let c_j = if ratio > 1.0 {
                w.torque / n * 2.0 * (ratio - 1.0) * s
            } else {
                0.0
            };
            let c_g = (sm.torque_sharpness * (ratio - tape.torque_smax)).exp() * s;
            for (f, c) in [c_j, c_g].into_iter().enumerate() {
                adj.lam[f][iv] -= act.kp[j] * c;
                adj.lam[f][nv + iv] -= act.kd[j] * c;
                adj.mu[f][j] += act.kp[j] * c;
            }
        }
        // clearance: ∂J/∂gap_k = −2 w_c (deficit/g) p_k, p_k = exp(β_c (h − gap_k)) the soft
        // minimum's weight (exactly 0 where it underflows, as in the dual rollout)
        if tape.deficit > 0.0 && cl.weight > 0.0 && st.gap.is_finite() {
            let p = (cl.sharpness * (tape.clearance - st.gap)).exp();
            if p > 0.0 {
                let mut grad = vec![0.0; nv];
                world
                    .nonfoot_gap_gradient(&mut grad)
                    .map_err(OptError::World)?;
                let c = -2.0 * cl.weight * tape.deficit / cl.goal * p;
                for (l, g) in adj.lam[0].iter_mut().zip(&grad) {
                    *l += c * g;
                }
            }
        }
        Ok(())
    }

    /// `Σ_m c_mᵀ ∂a(τ_m)/∂θ + λ_0ᵀ ∂x_0/∂θ` by dual passes of the MPTG and the spawn.
    fn contract(
        &self,
        member: &Member,
        theta: &[f64],
        adj: &Adjoint,
    ) -> Result<(Vec<f64>, Vec<f64>), OptError> {
        type D = DualSVec64<MPTG_CHUNK>;
        let n = theta.len();
        let (mut gj, mut gg) = (vec![0.0; n], vec![0.0; n]);
        let mut world =
            World::new(self.model.cast::<D>(), member.sim.clone()).map_err(OptError::World)?;
        let g = |x: D| x.eps.unwrap_generic(Const::<MPTG_CHUNK>, U1);
        for start in (0..n).step_by(MPTG_CHUNK) {
            let th: Vec<D> = theta
                .iter()
                .enumerate()
                .map(|(i, &x)| {
                    let d = D::from_re(x);
                    if (start..start + MPTG_CHUNK).contains(&i) {
                        d.derivative(i - start)
                    } else {
                        d
                    }
                })
                .collect();
            let set = self.settings.params;
            let m = GenericMptg::<D>::new(set, &self.base, &th, self.geometry)?;
            let shift = th[PRE_LANDING_POINT] - D::from_re(theta[PRE_LANDING_POINT]);
            let (mut sj, mut sg) = ([0.0; MPTG_CHUNK], [0.0; MPTG_CHUNK]);
            // The legs whose targets this chunk moves: its own leg per leg (a chunk of 6 lies in
            // one leg's 18, and t_5 of the first leg also moves every leg through the hold), or
            // every leg through one shared spline (whose coefficients add up).
            let own = set.leg_of(start);
            for r in &adj.reads {
                let t = D::from_re(r.tau) + if r.shifted { shift } else { D::from_re(0.0) };
                match own {
                    None => {
                        let c = (0..LEGS.len()).fold([0.0; 4], |mut c, leg| {
                            for i in 0..4 {
                                c[i] += r.coef[leg][i];
                            }
                            c
                        });
                        if c.iter().all(|&x| x == 0.0) {
                            continue;
                        }
                        let (th, kn) = m.leg_angles_at(0, t)?;
                        accumulate(&c, g(th), g(kn), &mut sj, &mut sg);
                    }
                    Some(leg) => {
                        let legs = if r.shifted && start == 0 {
                            0..LEGS.len()
                        } else {
                            leg..leg + 1
                        };
                        for l in legs {
                            if r.coef[l].iter().all(|&x| x == 0.0) {
                                continue;
                            }
                            let (th, kn) = m.leg_angles_at(l, t)?;
                            accumulate(&r.coef[l], g(th), g(kn), &mut sj, &mut sg);
                        }
                    }
                }
            }
            // the spawn: joints = held posture, trunk height from the lowest foot (the
            // attitude is θ-free; the base tangent's linear part is in the trunk frame)
            let mut pose = [D::from_re(0.0); N_JOINTS];
            m.joint_targets(0.0, &mut pose)?;
            let held = Self::held_posture(&member.scenario, &pose);
            let (q0, _) = self.spawn_state(&mut world, &member.scenario, &held)?;
            let rq = rotation(q0[3].re, q0[4].re, q0[5].re, q0[6].re);
            let dp: Vec<_> = (0..3).map(|i| g(q0[i])).collect();
            for (f, s) in [&mut sj, &mut sg].into_iter().enumerate() {
                let lam = &adj.spawn[f];
                for i in 0..MPTG_CHUNK {
                    for (a, row) in rq.iter().enumerate() {
                        for (b, r_ab) in row.iter().enumerate() {
                            // (Rᵀ dp)_b = Σ_a R_ab dp_a
                            s[i] += lam[b] * r_ab * dp[a][i];
                        }
                    }
                    for (j, &iq) in self.idx_q.iter().enumerate() {
                        let iv = world.actuation().idx_v[j];
                        s[i] += lam[iv] * g(q0[iq])[i];
                    }
                }
            }
            let len = MPTG_CHUNK.min(n - start);
            gj[start..start + len].copy_from_slice(&sj[..len]);
            gg[start..start + len].copy_from_slice(&sg[..len]);
        }
        Ok((gj, gg))
    }
}

impl Adjoint {
    /// `λ ← A_kᵀ λ`, `μ ← B_kᵀ λ` for both scalars.
    fn pull_back(&mut self, sd: &StepDerivatives) {
        for f in 0..2 {
            self.next[f].gemv_tr(1.0, &sd.a, &self.lam[f], 0.0);
            self.mu[f].gemv_tr(1.0, &sd.b, &self.lam[f], 0.0);
            std::mem::swap(&mut self.lam[f], &mut self.next[f]);
        }
    }

    /// `λ` through the kick `v_lin += R(q)ᵀ k`: with `a = R(q)ᵀ k` the trunk-frame kick,
    /// `∂v_lin/∂δθ = [a]×`, so `λ_θ ← λ_θ − a × λ_{v_lin}`.
    fn pull_back_kick(&mut self, q: &[f64], kick: &[f64; 6], nv: usize) {
        let mut v = [0.0; 6];
        add_kick(q, &mut v, kick);
        let a = Vector3::new(v[0], v[1], v[2]);
        for f in 0..2 {
            let lv = Vector3::new(self.lam[f][nv], self.lam[f][nv + 1], self.lam[f][nv + 2]);
            let d = a.cross(&lv);
            for i in 0..3 {
                self.lam[f][3 + i] -= d[i];
            }
        }
    }

    /// Fold `μ` of main step `st` into the coefficients of its prior reads `a(τ)` and, with
    /// the feed-forward gains `ff`, `a(τ ± dt)`; then clear `μ`.
    fn fold_step(&mut self, st: &TapeStep, ff: &[f64], dt: f64) {
        self.fold(st.tau, st.shifted, ff, dt);
    }

    /// Fold `μ` (targets read at `τ`) into reads at `τ` and `τ ± dt` (feed-forward gains
    /// `ff`), then clear `μ`. Hip targets are 0 for every θ and are skipped.
    fn fold(&mut self, tau: f64, shifted: bool, ff: &[f64], dt: f64) {
        let (mut mid, mut ahead) = ([[0.0; 4]; LEGS.len()], [[0.0; 4]; LEGS.len()]);
        for f in 0..2 {
            for j in 0..N_JOINTS {
                let slot = match j % 3 {
                    1 => 0,
                    2 => 1,
                    _ => continue,
                };
                let x = self.mu[f][j];
                let (leg, i) = (j / 3, 2 * f + slot);
                mid[leg][i] += x;
                if ff[j] != 0.0 {
                    ahead[leg][i] += x * ff[j] / (2.0 * dt);
                }
            }
            self.mu[f].fill(0.0);
        }
        self.reads.push(Read {
            tau,
            shifted,
            coef: mid,
        });
        if ahead.iter().flatten().any(|&x| x != 0.0) {
            self.reads.push(Read {
                tau: tau + dt,
                shifted,
                coef: ahead,
            });
            self.reads.push(Read {
                tau: tau - dt,
                shifted,
                coef: ahead.map(|c| c.map(|x| -x)),
            });
        }
    }
}

/// `sj += c_J·(∂thigh, ∂knee)`, `sg += c_g·(∂thigh, ∂knee)` over a chunk's directions.
fn accumulate<V: std::ops::Index<usize, Output = f64>>(
    c: &[f64; 4],
    dth: V,
    dkn: V,
    sj: &mut [f64; MPTG_CHUNK],
    sg: &mut [f64; MPTG_CHUNK],
) {
    for i in 0..MPTG_CHUNK {
        sj[i] += c[0] * dth[i] + c[1] * dkn[i];
        sg[i] += c[2] * dth[i] + c[3] * dkn[i];
    }
}

/// `∂(2(q_x² + q_y²))/∂ω` for the base tangent `q ⊗ exp(ω/2)`.
fn tilt_gradient(q: &[f64]) -> Vector3<f64> {
    let (v, w) = (Vector3::new(q[3], q[4], q[5]), q[6]);
    Vector3::from_fn(|i, _| {
        let mut a = Vector3::zeros();
        a[i] = 0.5;
        let d = a * w + v.cross(&a);
        4.0 * (q[3] * d.x + q[4] * d.y)
    })
}

/// States of the settle + main sequence for the backward pass, read from the tape or
/// re-simulated from the nearest checkpoint (one segment kept at a time).
#[derive(Debug)]
struct Segment<'a> {
    tape: &'a Tape,
    nq: usize,
    nv: usize,
    kick: [f64; 6],
    /// First state index held in `q`, `v`, and how many.
    first: usize,
    len: usize,
    q: Vec<f64>,
    v: Vec<f64>,
}

impl<'a> Segment<'a> {
    fn new(tape: &'a Tape, nq: usize, nv: usize, kick: [f64; 6]) -> Self {
        Self {
            tape,
            nq,
            nv,
            kick,
            first: usize::MAX,
            len: 0,
            q: Vec::with_capacity((tape.stride + 1) * nq),
            v: Vec::with_capacity((tape.stride + 1) * nv),
        }
    }

    /// `(q, v)` of state `i` (0 = spawn, `ss` = kicked settled state, `ss + k` = before main
    /// step `k`).
    fn state(
        &mut self,
        world: &mut World<f64>,
        ss: usize,
        i: usize,
    ) -> Result<(&[f64], &[f64]), OptError> {
        let (nq, nv, stride) = (self.nq, self.nv, self.tape.stride);
        if stride == 1 {
            return Ok((
                &self.tape.q[i * nq..(i + 1) * nq],
                &self.tape.v[i * nv..(i + 1) * nv],
            ));
        }
        if !(self.first..self.first.saturating_add(self.len)).contains(&i) {
            self.resimulate(world, ss, i / stride * stride)?;
        }
        let o = i - self.first;
        Ok((&self.q[o * nq..(o + 1) * nq], &self.v[o * nv..(o + 1) * nv]))
    }

    /// Re-simulate the segment starting at checkpoint state `c` (up to `stride` states).
    fn resimulate(&mut self, world: &mut World<f64>, ss: usize, c: usize) -> Result<(), OptError> {
        let (nq, nv, stride) = (self.nq, self.nv, self.tape.stride);
        let cp = c / stride;
        let end = (c + stride).min(ss + self.tape.steps.len() + 1);
        self.q.clear();
        self.v.clear();
        self.q
            .extend_from_slice(&self.tape.q[cp * nq..(cp + 1) * nq]);
        self.v
            .extend_from_slice(&self.tape.v[cp * nv..(cp + 1) * nv]);
        world
            .set_state(&self.q[..nq], &self.v[..nv], 0.0)
            .map_err(OptError::World)?;
        for i in c..end - 1 {
            // step from state i to i + 1
            let u = if i < ss {
                &self.tape.held
            } else {
                &self.tape.steps[i - ss].targets
            };
            world
                .step(u)
                .map_err(|source| OptError::Sim { time: 0.0, source })?;
            if i + 1 == ss {
                // the rollout adds the kick to the settled state
                let q: Vec<f64> = world.q().iter().copied().collect();
                let mut v: Vec<f64> = world.v().iter().copied().collect();
                add_kick(&q, &mut v, &self.kick);
                world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
            }
            self.q.extend(world.q().iter());
            self.v.extend(world.v().iter());
        }
        self.first = c;
        self.len = end - c;
        Ok(())
    }
}

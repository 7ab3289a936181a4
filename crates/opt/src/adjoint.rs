//! `∂J/∂θ` and `∂g_τ/∂θ` by the adjoint (reverse) method over the stored trajectory: one
//! `f64` rollout that records the states, then one backward pass that, step by step from the
//! end, re-evaluates the step Jacobians `A_k = ∂x_{k+1}/∂x_k`, `B_k = ∂x_{k+1}/∂u_k`
//! ([`lunar_sim::World::step_derivatives`]) and propagates `λ_k = A_kᵀ λ_{k+1} + ∂ℓ/∂x_k`,
//! `μ_k = B_kᵀ λ_{k+1} + ∂ℓ/∂u_k`. The MPTG enters only through the joint targets: `μ_k` is
//! folded into one coefficient per target time sample, and `Σ_m c_mᵀ ∂a(t_m)/∂θ` is then
//! evaluated by forward-mode duals of the (cheap) MPTG alone. The cost is therefore one primal
//! rollout plus one `step_derivatives` per step, independent of the number of parameters up to
//! the MPTG's share.
//!
//! Memory: the states `(q, v)` of every step, `8·(nq + nv)` bytes per step (A1: 296 B, 4.3 MB
//! for the default 5 cycles × 2.89 s + 0.3 s settling at 1 ms), plus three numbers per step;
//! `A_k`, `B_k` are recomputed, never stored. With
//! [`crate::RolloutSettings::adjoint_checkpoint`] = `L > 0` only every `L`-th state is kept and
//! each segment is re-simulated once in the backward pass (one more primal rollout, memory
//! `8·(nq + nv)·(N/L + L)` bytes).

use lunar_dynamics::joint::quat_to_matrix;
use lunar_mptg::N_JOINTS;
use lunar_sim::{StepDerivatives, World};
use nalgebra::{Const, DVector, U1, Vector3};
use num_dual::DualSVec64;

use crate::error::OptError;
use crate::objective::{Evaluation, Objective, SoftMax, Terms};
use crate::params::GenericMptg;

/// Directions per dual pass over the MPTG in the θ contraction.
const MPTG_CHUNK: usize = 6;

/// What the forward pass keeps for the backward pass.
#[derive(Debug)]
struct Tape {
    /// `(q, v)` at the checkpoints (every `stride` steps of the settle + main sequence).
    q: Vec<f64>,
    v: Vec<f64>,
    stride: usize,
    /// Per main step: foot and non-foot normal force at the start state, trunk tilt after.
    foot: Vec<f64>,
    non_foot: Vec<f64>,
    tilt: Vec<f64>,
    /// Soft apex of each cycle; soft maximum of all torque ratios.
    apex: Vec<f64>,
    torque_smax: f64,
}

/// The adjoint of the state and of the two scalars `(J, g_τ)`.
#[derive(Debug)]
struct Adjoint {
    lam: [DVector<f64>; 2],
    next: [DVector<f64>; 2],
    mu: [DVector<f64>; 2],
    /// Per target time sample `t_m = (m − 1)·dt`: `[J thigh, J knee, g thigh, g knee]`.
    coef: Vec<[f64; 4]>,
    /// Coefficient of the spline height `z(0)` (spawn height) for `(J, g_τ)`.
    z0: [f64; 2],
}

impl Objective {
    /// `J`, `∂J/∂θ` and `∂g_τ/∂θ` by the adjoint method (module [`crate::adjoint`]); equal to
    /// [`Objective::gradient`] up to rounding.
    pub fn gradient_adjoint(&self, theta: &[f64]) -> Result<Evaluation, OptError> {
        self.settings.params.check_len(theta.len())?;
        let mptg = GenericMptg::<f64>::new(self.settings.params, &self.base, theta, self.geometry)?;
        let mut world =
            World::new(self.model.clone(), self.sim.clone()).map_err(OptError::World)?;
        let ff = self.feedforward_gains(&world);
        let (terms, tape) = self.forward(&mptg, &ff, &mut world)?;
        let mut sd = StepDerivatives::new(&world);
        let nx = 2 * self.nv;
        let z = || DVector::zeros(nx);
        let mut adj = Adjoint {
            lam: [z(), z()],
            next: [z(), z()],
            mu: [DVector::zeros(N_JOINTS), DVector::zeros(N_JOINTS)],
            coef: vec![[0.0; 4]; self.n_steps + 2],
            z0: [0.0; 2],
        };
        self.backward(&mptg, &ff, &mut world, &mut sd, &tape, &mut adj)?;
        let (grad_objective, grad_torque_ratio) = self.contract(theta, &adj)?;
        Ok(Evaluation {
            terms,
            grad_objective,
            grad_torque_ratio,
        })
    }

    /// Joint targets of main step `k` (MPTG plus velocity feed-forward with gains `ff`), as
    /// the rollout.
    fn targets_at(
        &self,
        mptg: &GenericMptg<f64>,
        ff: &[f64],
        k: usize,
        out: &mut [f64],
    ) -> Result<(), OptError> {
        let dt = self.sim.dt;
        let t = k as f64 * dt;
        mptg.joint_targets(t, out)?;
        if self.settings.rollout.velocity_feedforward {
            let (mut ahead, mut behind) = ([0.0; N_JOINTS], [0.0; N_JOINTS]);
            mptg.joint_targets(t + dt, &mut ahead)?;
            mptg.joint_targets(t - dt, &mut behind)?;
            for j in 0..N_JOINTS {
                if ff[j] != 0.0 {
                    out[j] += ff[j] * (ahead[j] - behind[j]) / (2.0 * dt);
                }
            }
        }
        Ok(())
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

    /// Spawn, settle and run the main steps in `f64` exactly as [`Objective::rollout`],
    /// recording the tape.
    fn forward(
        &self,
        mptg: &GenericMptg<f64>,
        ff: &[f64],
        world: &mut World<f64>,
    ) -> Result<(Terms<f64>, Tape), OptError> {
        let (nq, nv) = (self.nq, self.nv);
        let r = &self.settings.rollout;
        let stride = r.adjoint_checkpoint.max(1);
        let total = self.settle_steps + self.n_steps;
        let mut tape = Tape {
            q: Vec::with_capacity((total / stride + 2) * nq),
            v: Vec::with_capacity((total / stride + 2) * nv),
            stride,
            foot: Vec::with_capacity(self.n_steps),
            non_foot: Vec::with_capacity(self.n_steps),
            tilt: Vec::with_capacity(self.n_steps),
            apex: Vec::new(),
            torque_smax: 0.0,
        };
        let mut pose = [0.0; N_JOINTS];
        mptg.joint_targets(0.0, &mut pose)?;
        let mut q0 = vec![0.0; nq];
        q0[6] = 1.0;
        q0[2] = r.stand_clearance - self.foot_offset - mptg.spline().z.value(0.0);
        for (j, &iq) in self.idx_q.iter().enumerate() {
            q0[iq] = pose[j];
        }
        world
            .set_state(&q0, &vec![0.0; nv], 0.0)
            .map_err(OptError::World)?;
        let record = |tape: &mut Tape, world: &World<f64>, i: usize| {
            if i.is_multiple_of(stride) {
                tape.q.extend(world.q().iter());
                tape.v.extend(world.v().iter());
            }
        };
        record(&mut tape, world, 0);
        for s in 0..self.settle_steps {
            world.step(&pose).map_err(|source| OptError::Sim {
                time: world.time() - r.settle_time,
                source,
            })?;
            if s + 1 < self.settle_steps {
                record(&mut tape, world, s + 1);
            }
        }
        let (qs, vs): (Vec<f64>, Vec<f64>) = (
            world.q().iter().copied().collect(),
            world.v().iter().copied().collect(),
        );
        world.set_state(&qs, &vs, 0.0).map_err(OptError::World)?;
        record(&mut tape, world, self.settle_steps);
        let sm = &self.settings.smoothing;
        let w = &self.settings.weights;
        let act = world.actuation().clone();
        let f0 = sm.contact_force_scale;
        let mut targets = [0.0; N_JOINTS];
        let mut apex = SoftMax::<f64>::new(sm.apex_sharpness);
        let mut torque_max = SoftMax::<f64>::new(sm.torque_sharpness);
        let (mut att, mut excess, mut nonfoot, mut terminal, mut apex_sum) =
            (0.0, 0.0, 0.0, 0.0, 0.0);
        let x0 = world.q()[0];
        for k in 0..self.n_steps {
            self.targets_at(mptg, ff, k, &mut targets)?;
            for j in 0..N_JOINTS {
                let e = act.effort[j];
                if !e.is_finite() {
                    continue;
                }
                let (q, v) = (world.q(), world.v());
                let tau = act.kp[j] * (targets[j] - q[act.idx_q[j]]) - act.kd[j] * v[act.idx_v[j]];
                let ratio = tau.abs() / e;
                torque_max.push(ratio);
                if ratio > 1.0 {
                    excess += (ratio - 1.0) * (ratio - 1.0);
                }
            }
            world.step(&targets).map_err(|source| OptError::Sim {
                time: k as f64 * self.sim.dt,
                source,
            })?;
            record(&mut tape, world, self.settle_steps + k + 1);
            let q = world.q();
            apex.push(q[2]);
            let tilt = 2.0 * (q[3] * q[3] + q[4] * q[4]);
            let f: f64 = world.feet().iter().map(|f| f.normal_force).sum();
            let g: f64 = world
                .contacts()
                .iter()
                .filter(|c| c.foot.is_none())
                .map(|c| c.normal_force)
                .sum();
            att += tilt * f / (f + f0);
            nonfoot += g;
            tape.foot.push(f);
            tape.non_foot.push(g);
            tape.tilt.push(tilt);
            if self.cycle_end(k) {
                let v = world.v();
                let (sw, sv) = (sm.terminal_angular_scale, sm.terminal_linear_scale);
                let mut e = tilt;
                for i in 0..3 {
                    e += sv * sv * v[i] * v[i] + sw * sw * v[3 + i] * v[3 + i];
                }
                terminal += e;
                apex_sum += apex.value();
                tape.apex.push(apex.value());
                apex = SoftMax::new(sm.apex_sharpness);
            }
        }
        tape.torque_smax = torque_max.value();
        let n = self.n_steps as f64;
        let c = tape.apex.len() as f64;
        let (h, d) = (apex_sum / c, (world.q()[0] - x0) / c);
        let (a, e, nc) = (att / n, excess / n, nonfoot / (n * self.weight));
        let objective = -w.apex * h - w.distance * d
            + w.attitude * a
            + w.torque * e
            + w.non_foot_contact * nc
            + w.terminal * (terminal / c);
        let terms = Terms {
            objective,
            apex: h,
            distance: d,
            attitude: a,
            torque_excess: e,
            non_foot: nc,
            torque_ratio: tape.torque_smax,
            terminal: terminal / c,
        };
        Ok((terms, tape))
    }

    /// Whether main step `k` ends a cycle (the rollout's rule).
    fn cycle_end(&self, k: usize) -> bool {
        (k + 1).is_multiple_of(self.steps_per_cycle) || k + 1 == self.n_steps
    }

    /// Backward pass over the main steps, then the settling steps and the spawn.
    fn backward(
        &self,
        mptg: &GenericMptg<f64>,
        ff: &[f64],
        world: &mut World<f64>,
        sd: &mut StepDerivatives,
        tape: &Tape,
        adj: &mut Adjoint,
    ) -> Result<(), OptError> {
        let nv = self.nv;
        let ss = self.settle_steps;
        let w = &self.settings.weights;
        let sm = &self.settings.smoothing;
        let dt = self.sim.dt;
        let n = self.n_steps as f64;
        let cycles = tape.apex.len() as f64;
        let act = world.actuation().clone();
        let mut seg = Segment::new(tape, ff, self.nq, nv);
        let mut targets = [0.0; N_JOINTS];
        let mut cycle = tape.apex.len();
        for k in (0..self.n_steps).rev() {
            if self.cycle_end(k) {
                cycle -= 1;
            }
            // terms of x_{k+1}, the state after step k
            let (q1, v1) = seg.state(self, world, mptg, ss + k + 1)?;
            let r1 = quat_to_matrix(q1[3], q1[4], q1[5], q1[6]);
            let dtilt = tilt_gradient(q1);
            let zw = (sm.apex_sharpness * (q1[2] - tape.apex[cycle])).exp();
            let (f, f0) = (tape.foot[k], sm.contact_force_scale);
            let lam = &mut adj.lam[0];
            for i in 0..3 {
                lam[i] -= w.apex / cycles * zw * r1[(2, i)];
                lam[3 + i] += w.attitude / n * f / (f + f0) * dtilt[i];
            }
            if self.cycle_end(k) {
                let (sw, sv) = (sm.terminal_angular_scale, sm.terminal_linear_scale);
                let c = w.terminal / cycles;
                for i in 0..3 {
                    lam[3 + i] += c * dtilt[i];
                    lam[nv + i] += c * 2.0 * sv * sv * v1[i];
                    lam[nv + 3 + i] += c * 2.0 * sw * sw * v1[3 + i];
                }
            }
            if k + 1 == self.n_steps {
                for i in 0..3 {
                    lam[i] -= w.distance / cycles * r1[(0, i)];
                }
            }
            // step k: λ_k = A_kᵀ λ_{k+1}, μ_k = B_kᵀ λ_{k+1}
            let (q, v) = seg.state(self, world, mptg, ss + k)?;
            let (q, v) = (q.to_vec(), v.to_vec());
            self.targets_at(mptg, ff, k, &mut targets)?;
            world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
            world
                .step_derivatives(&targets, sd)
                .map_err(|source| OptError::Sim {
                    time: k as f64 * dt,
                    source,
                })?;
            adj.pull_back(sd);
            // terms of x_k, u_k: contact sensors and commanded torques at the start state
            let c_foot = w.attitude / n * tape.tilt[k] * f0 / ((f + f0) * (f + f0));
            adj.lam[0].axpy(c_foot, &sd.foot_force, 1.0);
            adj.lam[0].axpy(
                w.non_foot_contact / (n * self.weight),
                &sd.non_foot_force,
                1.0,
            );
            for j in 0..N_JOINTS {
                let e = act.effort[j];
                if !e.is_finite() {
                    continue;
                }
                let (iq, iv) = (act.idx_q[j], act.idx_v[j]);
                let tau = act.kp[j] * (targets[j] - q[iq]) - act.kd[j] * v[iv];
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
            adj.fold_targets(k + 1, ff, dt);
        }
        // the settled state: the distance reference x_0
        let (q, _) = seg.state(self, world, mptg, ss)?;
        let r0 = quat_to_matrix(q[3], q[4], q[5], q[6]);
        for i in 0..3 {
            adj.lam[0][i] += w.distance / cycles * r0[(0, i)];
        }
        let mut pose = [0.0; N_JOINTS];
        mptg.joint_targets(0.0, &mut pose)?;
        for s in (0..ss).rev() {
            let (q, v) = seg.state(self, world, mptg, s)?;
            let (q, v) = (q.to_vec(), v.to_vec());
            world.set_state(&q, &v, 0.0).map_err(OptError::World)?;
            world
                .step_derivatives(&pose, sd)
                .map_err(|source| OptError::Sim { time: 0.0, source })?;
            adj.pull_back(sd);
            adj.fold_targets(1, &[0.0; N_JOINTS], dt);
        }
        // the spawn: joints = a(0), trunk height = const − z(0) (level base: tangent z = z)
        for f in 0..2 {
            for (j, &iv) in act.idx_v.iter().enumerate() {
                adj.mu[f][j] = adj.lam[f][iv];
            }
            adj.z0[f] = -adj.lam[f][2];
        }
        adj.fold_targets(1, &[0.0; N_JOINTS], dt);
        Ok(())
    }

    /// `Σ_m c_mᵀ ∂a(t_m)/∂θ + c_z ∂z(0)/∂θ` by dual passes of the MPTG.
    fn contract(&self, theta: &[f64], adj: &Adjoint) -> Result<(Vec<f64>, Vec<f64>), OptError> {
        type D = DualSVec64<MPTG_CHUNK>;
        let n = theta.len();
        let dt = self.sim.dt;
        let (mut gj, mut gg) = (vec![0.0; n], vec![0.0; n]);
        let mut out = [D::from_re(0.0); N_JOINTS];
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
            let m = GenericMptg::<D>::new(self.settings.params, &self.base, &th, self.geometry)?;
            let (mut sj, mut sg) = ([0.0; MPTG_CHUNK], [0.0; MPTG_CHUNK]);
            let g = |x: D| x.eps.unwrap_generic(Const::<MPTG_CHUNK>, U1);
            for (idx, c) in adj.coef.iter().enumerate() {
                if c.iter().all(|&x| x == 0.0) {
                    continue;
                }
                m.joint_targets((idx as f64 - 1.0) * dt, &mut out)?;
                let (dth, dkn) = (g(out[1]), g(out[2]));
                for i in 0..MPTG_CHUNK {
                    sj[i] += c[0] * dth[i] + c[1] * dkn[i];
                    sg[i] += c[2] * dth[i] + c[3] * dkn[i];
                }
            }
            let dz = g(m.spline().z.value(D::from_re(0.0)));
            for i in start..(start + MPTG_CHUNK).min(n) {
                gj[i] = sj[i - start] + adj.z0[0] * dz[i - start];
                gg[i] = sg[i - start] + adj.z0[1] * dz[i - start];
            }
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

    /// Fold `μ` (targets of the step whose MPTG time is sample `m`) into the coefficients of
    /// the samples `m − 1, m, m + 1` (feed-forward gains `ff`), then clear `μ`. Hip targets
    /// are 0 for every θ and are skipped.
    fn fold_targets(&mut self, m: usize, ff: &[f64], dt: f64) {
        for f in 0..2 {
            for j in 0..N_JOINTS {
                let slot = match j % 3 {
                    1 => 0,
                    2 => 1,
                    _ => continue,
                };
                let x = self.mu[f][j];
                let i = 2 * f + slot;
                self.coef[m][i] += x;
                if ff[j] != 0.0 {
                    self.coef[m + 1][i] += x * ff[j] / (2.0 * dt);
                    self.coef[m - 1][i] -= x * ff[j] / (2.0 * dt);
                }
            }
            self.mu[f].fill(0.0);
        }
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
    ff: &'a [f64],
    nq: usize,
    nv: usize,
    /// First state index held in `q`, `v`, and how many.
    first: usize,
    len: usize,
    q: Vec<f64>,
    v: Vec<f64>,
}

impl<'a> Segment<'a> {
    fn new(tape: &'a Tape, ff: &'a [f64], nq: usize, nv: usize) -> Self {
        Self {
            tape,
            ff,
            nq,
            nv,
            first: usize::MAX,
            len: 0,
            q: Vec::with_capacity((tape.stride + 1) * nq),
            v: Vec::with_capacity((tape.stride + 1) * nv),
        }
    }

    /// `(q, v)` of state `i` (0 = spawn, `settle_steps` = settled, `settle_steps + k` = before
    /// main step `k`).
    fn state(
        &mut self,
        obj: &Objective,
        world: &mut World<f64>,
        mptg: &GenericMptg<f64>,
        i: usize,
    ) -> Result<(&[f64], &[f64]), OptError> {
        let (nq, nv, stride) = (self.nq, self.nv, self.tape.stride);
        if stride == 1 {
            return Ok((
                &self.tape.q[i * nq..(i + 1) * nq],
                &self.tape.v[i * nv..(i + 1) * nv],
            ));
        }
        if !(self.first..self.first + self.len).contains(&i) {
            self.resimulate(obj, world, mptg, i / stride * stride)?;
        }
        let o = i - self.first;
        Ok((&self.q[o * nq..(o + 1) * nq], &self.v[o * nv..(o + 1) * nv]))
    }

    /// Re-simulate the segment starting at checkpoint state `c` (up to `stride` states).
    fn resimulate(
        &mut self,
        obj: &Objective,
        world: &mut World<f64>,
        mptg: &GenericMptg<f64>,
        c: usize,
    ) -> Result<(), OptError> {
        let (nq, nv, stride) = (self.nq, self.nv, self.tape.stride);
        let cp = c / stride;
        let ss = obj.settle_steps;
        let end = (c + stride).min(ss + obj.n_steps + 1);
        self.q.clear();
        self.v.clear();
        self.q
            .extend_from_slice(&self.tape.q[cp * nq..(cp + 1) * nq]);
        self.v
            .extend_from_slice(&self.tape.v[cp * nv..(cp + 1) * nv]);
        let mut targets = [0.0; N_JOINTS];
        let mut pose = [0.0; N_JOINTS];
        mptg.joint_targets(0.0, &mut pose)?;
        world
            .set_state(&self.q[..nq], &self.v[..nv], 0.0)
            .map_err(OptError::World)?;
        for i in c..end - 1 {
            // step from state i to i + 1
            let u: &[f64] = if i < ss {
                &pose
            } else {
                obj.targets_at(mptg, self.ff, i - ss, &mut targets)?;
                &targets
            };
            world
                .step(u)
                .map_err(|source| OptError::Sim { time: 0.0, source })?;
            if i + 1 == ss {
                // the rollout renormalises the settled state (identity up to rounding)
                let (q, v): (Vec<f64>, Vec<f64>) = (
                    world.q().iter().copied().collect(),
                    world.v().iter().copied().collect(),
                );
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

//! Joint actuation and passive joint terms.
//!
//! Per 1-dof joint `j` (target `q*`):
//! - PD: `τ_pd = Kp·(q* − q) − Kd·q̇`, clipped to `±effort` (URDF `<limit effort>`) when
//!   [`ActuationSettings::clip_to_effort`]. A saturated joint contributes no implicit terms.
//! - Soft position limits: beyond a limit, a stiff one-sided spring–damper
//!   `τ_lim = −k_lim·(q − q_lim) − d_lim·q̇`, clamped so that it only ever pushes the joint back
//!   inside (it never pulls toward the limit, so leaving the limit region is not resisted).
//!   With `k_lim` = 500 N·m/rad an A1 calf (≈ 55 N·m effort) overshoots by at most ~0.1 rad.
//! - URDF damping `−b·q̇` and regularised Coulomb friction `−f·q̇/√(q̇² + ε²)`.
//!
//! Besides `τ`, [`Actuation::compute`] returns the diagonal stiffness `K = −∂τ/∂q` and damping
//! `D = −∂τ/∂q̇` that the implicit integrator folds into its iteration matrix.

use lunar_model::{Model, Scalar};

use crate::error::SimError;
use crate::settings::{ActuationSettings, name_matches};

/// Per-joint actuation parameters (joint order = `model.joint_names`).
#[derive(Clone, Debug)]
pub struct Actuation<T: Scalar> {
    /// Proportional gains (N·m/rad).
    pub kp: Vec<T>,
    /// Derivative gains (N·m·s/rad).
    pub kd: Vec<T>,
    /// Torque limits (N·m), +∞ when absent or when clipping is off.
    pub effort: Vec<T>,
    lower: Vec<T>,
    upper: Vec<T>,
    damping: Vec<T>,
    friction: Vec<T>,
    /// Index in v of each joint.
    pub idx_v: Vec<usize>,
    /// Index in q of each joint.
    pub idx_q: Vec<usize>,
    limit_k: T,
    limit_d: T,
    friction_eps: T,
}

impl<T: Scalar> Actuation<T> {
    /// Builds the per-joint table from the model and settings.
    pub fn new(model: &Model<T>, s: &ActuationSettings) -> Result<Self, SimError> {
        let mut a = Actuation {
            kp: Vec::new(),
            kd: Vec::new(),
            effort: Vec::new(),
            lower: Vec::new(),
            upper: Vec::new(),
            damping: Vec::new(),
            friction: Vec::new(),
            idx_v: Vec::new(),
            idx_q: Vec::new(),
            limit_k: T::of(s.limit_stiffness),
            limit_d: T::of(s.limit_damping),
            friction_eps: T::of(s.friction_velocity),
        };
        for b in model
            .bodies
            .iter()
            .filter(|b| b.parent.is_some() && b.joint.nv() == 1)
        {
            let (kp, kd) = s
                .gains
                .iter()
                .find(|g| name_matches(&g.joint, &b.joint_name))
                .map_or((s.kp, s.kd), |g| (g.kp, g.kd));
            a.kp.push(T::of(kp));
            a.kd.push(T::of(kd));
            let e = b.limits.effort;
            a.effort.push(if s.clip_to_effort && e.val().is_finite() {
                e
            } else {
                T::of(f64::INFINITY)
            });
            a.lower.push(b.limits.lower);
            a.upper.push(b.limits.upper);
            a.damping.push(b.limits.damping);
            a.friction.push(b.limits.friction);
            a.idx_v.push(b.idx_v);
            a.idx_q.push(b.idx_q);
        }
        if a.kp.len() != model.joint_names.len() {
            return Err(SimError::Model(format!(
                "{} movable 1-dof joints found but model lists {} joint names",
                a.kp.len(),
                model.joint_names.len()
            )));
        }
        Ok(a)
    }

    /// Number of actuated joints.
    pub fn len(&self) -> usize {
        self.kp.len()
    }

    /// True when the model has no actuated joint.
    pub fn is_empty(&self) -> bool {
        self.kp.is_empty()
    }

    /// Position limits `(lower, upper)` of joint `j`.
    pub fn limits(&self, j: usize) -> (T, T) {
        (self.lower[j], self.upper[j])
    }

    /// Joint torques for targets `q*` into `tau` (length nv; base entries untouched) and the
    /// implicit diagonals `k_diag`, `d_diag` (length nv; joint entries overwritten).
    pub fn compute(
        &self,
        q: &[T],
        v: &[T],
        targets: &[T],
        tau: &mut [T],
        k_diag: &mut [T],
        d_diag: &mut [T],
    ) {
        let zero = T::zero();
        for j in 0..self.kp.len() {
            let (iq, iv) = (self.idx_q[j], self.idx_v[j]);
            let (qj, vj) = (q[iq], v[iv]);
            let mut t = self.kp[j] * (targets[j] - qj) - self.kd[j] * vj;
            let (mut k, mut d) = (self.kp[j], self.kd[j]);
            let e = self.effort[j];
            if t > e {
                t = e;
                k = zero;
                d = zero;
            } else if t < -e {
                t = -e;
                k = zero;
                d = zero;
            }
            // soft limits, one-sided
            if qj > self.upper[j] {
                let tl = -self.limit_k * (qj - self.upper[j]) - self.limit_d * vj;
                if tl < zero {
                    t += tl;
                    k += self.limit_k;
                    d += self.limit_d;
                }
            } else if qj < self.lower[j] {
                let tl = -self.limit_k * (qj - self.lower[j]) - self.limit_d * vj;
                if tl > zero {
                    t += tl;
                    k += self.limit_k;
                    d += self.limit_d;
                }
            }
            // passive damping and regularised Coulomb friction
            let b = self.damping[j];
            let f = self.friction[j];
            t -= b * vj;
            d += b;
            if f > zero {
                let s2 = vj * vj + self.friction_eps * self.friction_eps;
                let s = s2.sqrt();
                t -= f * vj / s;
                d += f * self.friction_eps * self.friction_eps / (s2 * s);
            }
            tau[iv] = t;
            k_diag[iv] = k;
            d_diag[iv] = d;
        }
    }

    /// `∂τ_j/∂q*_j` of [`Actuation::compute`] into `out` (one per joint): `Kp` unless the PD
    /// torque is clipped (then 0; the soft limits do not depend on the target).
    pub(crate) fn target_gains(&self, q: &[T], v: &[T], targets: &[T], out: &mut [T]) {
        for j in 0..self.kp.len() {
            let (qj, vj) = (q[self.idx_q[j]], v[self.idx_v[j]]);
            let t = self.kp[j] * (targets[j] - qj) - self.kd[j] * vj;
            let e = self.effort[j];
            out[j] = if t > e || t < -e {
                T::zero()
            } else {
                self.kp[j]
            };
        }
    }

    /// `∂d_j/∂q̇_j` of the damping diagonal of [`Actuation::compute`] into `out` (length nv,
    /// joint entries overwritten): only the regularised Coulomb friction's slope
    /// `f ε²/(q̇² + ε²)^{3/2}` varies, `∂/∂q̇ = −3 f ε² q̇/(q̇² + ε²)^{5/2}`.
    pub(crate) fn damping_rate(&self, v: &[T], out: &mut [T]) {
        for j in 0..self.kp.len() {
            let iv = self.idx_v[j];
            let (f, vj) = (self.friction[j], v[iv]);
            out[iv] = if f > T::zero() {
                let e2 = self.friction_eps * self.friction_eps;
                let s2 = vj * vj + e2;
                -T::of(3.0) * f * e2 * vj / (s2 * s2 * s2.sqrt())
            } else {
                T::zero()
            };
        }
    }
}

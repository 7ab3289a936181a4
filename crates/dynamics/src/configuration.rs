//! Configuration-space helpers on the free-flyer manifold SE(3) × ℝⁿ (Pinocchio's
//! `integrate`, `difference`, `neutral`, `randomConfiguration`; exp/log on SE(3) as in
//! Murray–Li–Sastry §2.4 / Lynch–Park eqs. 3.88 and 3.92).

use lunar_model::{JointType, Model, Scalar};
use nalgebra::Vector3;

use crate::error::{self, DynamicsError};
use crate::joint::quat_to_matrix;

/// Below this θ² (rad²) the SE(3) exp/log coefficients use their Taylor series. The
/// branch is on the primal only, and the series avoid `sqrt(0)` so dual parts stay finite.
const SMALL_ANGLE2: f64 = 1e-8;

/// `q_out = q ⊕ v·dt`: the free flyer moves by `world_from_base · exp(v_base · dt)` (twist in
/// the base frame, exactly as Pinocchio's `integrate`), the quaternion is renormalised;
/// 1-dof joints add `v·dt`.
///
/// # Errors
/// [`DynamicsError::WrongLength`] naming `q`, `q_out` (nq) or `v` (nv); nothing is written then.
pub fn integrate<T: Scalar>(
    model: &Model<T>,
    q: &[T],
    v: &[T],
    dt: T,
    q_out: &mut [T],
) -> Result<(), DynamicsError> {
    error::length("q", q, model.nq)?;
    error::length("v", v, model.nv)?;
    error::length("q_out", q_out, model.nq)?;
    for b in &model.bodies {
        let (iq, iv) = (b.idx_q, b.idx_v);
        match b.joint {
            JointType::FreeFlyer => {
                let u = Vector3::new(v[iv], v[iv + 1], v[iv + 2]) * dt;
                let w = Vector3::new(v[iv + 3], v[iv + 4], v[iv + 5]) * dt;
                let t2 = w.dot(&w);
                // B = (1−cosθ)/θ², C = (θ−sinθ)/θ³, sh = sin(θ/2)/θ, ch = cos(θ/2)
                let (bc, cc, sh, ch) = if t2.val() < SMALL_ANGLE2 {
                    (
                        T::of(0.5) - t2 / T::of(24.0),
                        T::of(1.0 / 6.0) - t2 / T::of(120.0),
                        T::of(0.5) - t2 / T::of(48.0),
                        T::one() - t2 / T::of(8.0),
                    )
                } else {
                    let t = t2.sqrt();
                    let (s, c) = t.sin_cos();
                    let (sh, ch) = (t * T::of(0.5)).sin_cos();
                    ((T::one() - c) / t2, (t - s) / (t2 * t), sh / t, ch)
                };
                let wu = w.cross(&u);
                let dp = u + wu * bc + w.cross(&wu) * cc;
                let (qx, qy, qz, qw) = (q[iq + 3], q[iq + 4], q[iq + 5], q[iq + 6]);
                let r = quat_to_matrix(qx, qy, qz, qw);
                let p = Vector3::new(q[iq], q[iq + 1], q[iq + 2]) + r * dp;
                // q ⊗ [sh·w, ch]
                let qv = Vector3::new(qx, qy, qz);
                let dv = w * sh;
                let nw = qw * ch - qv.dot(&dv);
                let nv = dv * qw + qv * ch + qv.cross(&dv);
                let inv = T::one() / (nv.dot(&nv) + nw * nw).sqrt();
                q_out[iq..iq + 3].copy_from_slice(p.as_slice());
                q_out[iq + 3] = nv.x * inv;
                q_out[iq + 4] = nv.y * inv;
                q_out[iq + 5] = nv.z * inv;
                q_out[iq + 6] = nw * inv;
            }
            JointType::Fixed => {}
            _ => q_out[iq] = q[iq] + v[iv] * dt,
        }
    }
    Ok(())
}

/// `v_out = q1 ⊖ q0`, the velocity with `integrate(q0, v_out, 1) = q1` (SE(3) log of
/// `base0⁻¹ base1`, shortest rotation).
///
/// # Errors
/// [`DynamicsError::WrongLength`] naming `q0`, `q1` (nq) or `v_out` (nv).
pub fn difference<T: Scalar>(
    model: &Model<T>,
    q0: &[T],
    q1: &[T],
    v_out: &mut [T],
) -> Result<(), DynamicsError> {
    error::length("q0", q0, model.nq)?;
    error::length("q1", q1, model.nq)?;
    error::length("v_out", v_out, model.nv)?;
    for b in &model.bodies {
        let (iq, iv) = (b.idx_q, b.idx_v);
        match b.joint {
            JointType::FreeFlyer => {
                let a = Vector3::new(q0[iq + 3], q0[iq + 4], q0[iq + 5]);
                let aw = q0[iq + 6];
                let c = Vector3::new(q1[iq + 3], q1[iq + 4], q1[iq + 5]);
                let cw = q1[iq + 6];
                // conj(q0) ⊗ q1
                let mut w = aw * cw + a.dot(&c);
                let mut x = c * aw - a * cw - a.cross(&c);
                if w.val() < 0.0 {
                    w = -w;
                    x = -x;
                }
                let s2 = x.dot(&x);
                let (omega, t2) = if s2.val() < SMALL_ANGLE2 {
                    let r2 = s2 / (w * w);
                    let f = T::of(2.0) / w * (T::one() - r2 / T::of(3.0) + r2 * r2 / T::of(5.0));
                    let om = x * f;
                    (om, om.dot(&om))
                } else {
                    let s = s2.sqrt();
                    let t = T::of(2.0) * s.atan2(w);
                    (x * (t / s), t * t)
                };
                // V⁻¹ = 1 − ½[ω]× + β[ω]×², β = (1 − θ sinθ / (2(1−cosθ)))/θ²
                let beta = if t2.val() < SMALL_ANGLE2 {
                    T::of(1.0 / 12.0) + t2 / T::of(720.0)
                } else {
                    let t = t2.sqrt();
                    let (s, cth) = t.sin_cos();
                    (T::one() - t * s / (T::of(2.0) * (T::one() - cth))) / t2
                };
                let r0 = quat_to_matrix(a.x, a.y, a.z, aw);
                let dp = r0.tr_mul(&Vector3::new(
                    q1[iq] - q0[iq],
                    q1[iq + 1] - q0[iq + 1],
                    q1[iq + 2] - q0[iq + 2],
                ));
                let wp = omega.cross(&dp);
                let lin = dp - wp * T::of(0.5) + omega.cross(&wp) * beta;
                v_out[iv..iv + 3].copy_from_slice(lin.as_slice());
                v_out[iv + 3..iv + 6].copy_from_slice(omega.as_slice());
            }
            JointType::Fixed => {}
            _ => v_out[iv] = q1[iq] - q0[iq],
        }
    }
    Ok(())
}

/// The neutral configuration: base at the origin with identity orientation, joints at 0.
///
/// # Errors
/// [`DynamicsError::WrongLength`] naming `q_out` (nq).
pub fn neutral<T: Scalar>(model: &Model<T>, q_out: &mut [T]) -> Result<(), DynamicsError> {
    error::length("q_out", q_out, model.nq)?;
    q_out.fill(T::zero());
    for b in &model.bodies {
        if matches!(b.joint, JointType::FreeFlyer) {
            q_out[b.idx_q + 6] = T::one();
        }
    }
    Ok(())
}

/// A random configuration: base position uniform in [−1, 1]³ m, orientation uniform on SO(3)
/// (Shoemake), joints uniform within finite limits, else in [−π, π].
///
/// # Errors
/// [`DynamicsError::WrongLength`] naming `q_out` (nq); the generator is not advanced then.
pub fn random_configuration<T: Scalar, R: rand::Rng + ?Sized>(
    model: &Model<T>,
    rng: &mut R,
    q_out: &mut [T],
) -> Result<(), DynamicsError> {
    use core::f64::consts::PI;
    error::length("q_out", q_out, model.nq)?;
    for b in &model.bodies {
        let iq = b.idx_q;
        match b.joint {
            JointType::FreeFlyer => {
                for k in 0..3 {
                    q_out[iq + k] = T::of(rng.random_range(-1.0..1.0));
                }
                let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
                let (a, c) = ((1.0 - u1).sqrt(), u1.sqrt());
                let quat = [
                    a * (2.0 * PI * u2).sin(),
                    a * (2.0 * PI * u2).cos(),
                    c * (2.0 * PI * u3).sin(),
                    c * (2.0 * PI * u3).cos(),
                ];
                for k in 0..4 {
                    q_out[iq + 3 + k] = T::of(quat[k]);
                }
            }
            JointType::Fixed => {}
            _ => {
                let (lo, hi) = (b.limits.lower.val(), b.limits.upper.val());
                let (lo, hi) = if lo.is_finite() && hi.is_finite() && lo < hi {
                    (lo, hi)
                } else {
                    (-PI, PI)
                };
                q_out[iq] = T::of(rng.random_range(lo..hi));
            }
        }
    }
    Ok(())
}

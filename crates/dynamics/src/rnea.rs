//! Recursive Newton–Euler algorithm, inverse dynamics (RBDA Table 5.1 / Algorithm 5.1),
//! body-frame version with gravity as a fictitious base acceleration `a_0 = −g` (RBDA §5.3).

use lunar_model::{Model, Scalar};
use nalgebra::{DVector, Vector3};

use crate::data::Data;
use crate::error::{self, DynamicsError};
use crate::joint::JointKind;
use crate::kinematics::base_twist;
use crate::spatial::{Force, Motion, PlacementExt};

/// Inverse dynamics `τ = M(q) a + C(q,v)v + g(q) − Σ Jᵢᵀ fextᵢ` (RBDA Table 5.1).
/// `fext` is empty or one force per body (body frame, about the body origin).
/// Writes `data.parent_from_body`, `data.v`, `data.a_gf`, `data.f`, `data.tau`.
///
/// # Errors
/// [`DynamicsError`] naming `q` (nq), `v`, `a` (nv), `fext` (0 or nbodies) or `data`; nothing
/// is written then.
pub fn rnea<'a, T: Scalar>(
    model: &Model<T>,
    data: &'a mut Data<T>,
    q: &[T],
    v: &[T],
    a: &[T],
    fext: &[Force<T>],
) -> Result<&'a DVector<T>, DynamicsError> {
    error::state(model, data, q, v)?;
    error::length("a", a, model.nv)?;
    error::external_forces(model.bodies.len(), fext)?;
    rnea_impl(model, data, q, v, Some(a), fext);
    Ok(&data.tau)
}

/// Nonlinear effects `C(q,v)v + g(q)` = `rnea(q, v, 0, [])` into `data.nle` (RBDA §5.3).
/// Errors as [`rnea`] (`q`, `v`, `data`).
pub fn nonlinear_effects<'a, T: Scalar>(
    model: &Model<T>,
    data: &'a mut Data<T>,
    q: &[T],
    v: &[T],
) -> Result<&'a DVector<T>, DynamicsError> {
    error::state(model, data, q, v)?;
    rnea_impl(model, data, q, v, None, &[]);
    data.nle.copy_from(&data.tau);
    Ok(&data.nle)
}

/// Generalised gravity `g(q)` = `rnea(q, 0, 0, [])` into `data.tau` (RBDA §5.3).
/// Errors as [`rnea`] (`q`, `data`).
pub fn gravity_torques<'a, T: Scalar>(
    model: &Model<T>,
    data: &'a mut Data<T>,
    q: &[T],
) -> Result<&'a DVector<T>, DynamicsError> {
    error::configuration(model, data, q)?;
    rnea_impl_zero_v(model, data, q);
    Ok(&data.tau)
}

fn rnea_impl_zero_v<T: Scalar>(model: &Model<T>, data: &mut Data<T>, q: &[T]) {
    let g = model.gravity;
    for (i, b) in model.bodies.iter().enumerate() {
        let li = data.joints[i].placement(b, q);
        data.parent_from_body[i] = li;
        let ap = match b.parent {
            Some(p) => li.inv_act_motion(&data.a_gf[p]),
            None => li.inv_act_motion(&Motion::new(Vector3::zeros(), -g)),
        };
        data.v[i] = Motion::zero();
        data.a_gf[i] = ap;
        data.f[i] = data.inertia[i].mul_motion(&ap);
    }
    backward(model, data);
}

#[inline(always)]
fn rnea_impl<T: Scalar>(
    model: &Model<T>,
    data: &mut Data<T>,
    q: &[T],
    v: &[T],
    a: Option<&[T]>,
    fext: &[Force<T>],
) {
    let g = model.gravity;
    let acc = |k: usize| a.map_or(T::zero(), |a| a[k]);
    for (i, b) in model.bodies.iter().enumerate() {
        let jk = data.joints[i];
        let li = jk.placement(b, q);
        data.parent_from_body[i] = li;
        // a_0 = −g (fictitious gravity acceleration of the world)
        let (vp, ap) = match b.parent {
            Some(p) => (
                li.inv_act_motion(&data.v[p]),
                li.inv_act_motion(&data.a_gf[p]),
            ),
            None => (
                Motion::zero(),
                li.inv_act_motion(&Motion::new(Vector3::zeros(), -g)),
            ),
        };
        let (vi, ai) = match jk {
            JointKind::Free => {
                let iv = b.idx_v;
                let vb = base_twist(v, iv);
                let ab = Motion::new(
                    Vector3::new(acc(iv + 3), acc(iv + 4), acc(iv + 5)),
                    Vector3::new(acc(iv), acc(iv + 1), acc(iv + 2)),
                );
                // c_J = v × v = 0 for the free flyer with body-frame twist
                (vb, ap + ab)
            }
            JointKind::Fixed => (vp, ap),
            _ => {
                let vj = jk.motion(v[b.idx_v]);
                let vi = vp + vj;
                // a_i = ⁱX_λ a_λ + S q̈ + v_i × S q̇
                (vi, ap + jk.motion(acc(b.idx_v)) + vi.cross(&vj))
            }
        };
        data.v[i] = vi;
        data.a_gf[i] = ai;
        let inertia = &data.inertia[i];
        // f_i = I a_i + v_i ×* I v_i − f_ext
        let mut f = inertia.mul_motion(&ai) + vi.cross_force(&inertia.mul_motion(&vi));
        if !fext.is_empty() {
            f -= fext[i];
        }
        data.f[i] = f;
    }
    backward(model, data);
}

/// Backward pass: `τ_i = Sᵀ f_i`, `f_λ += λX*_i f_i`.
#[inline(always)]
fn backward<T: Scalar>(model: &Model<T>, data: &mut Data<T>) {
    let tau = data.tau.as_mut_slice();
    for i in (0..model.bodies.len()).rev() {
        let b = &model.bodies[i];
        let f = data.f[i];
        match data.joints[i] {
            JointKind::Free => {
                let iv = b.idx_v;
                tau[iv..iv + 3].copy_from_slice(f.linear.as_slice());
                tau[iv + 3..iv + 6].copy_from_slice(f.angular.as_slice());
            }
            JointKind::Fixed => {}
            jk => tau[b.idx_v] = jk.project(&f),
        }
        if let Some(p) = b.parent {
            let fp = data.parent_from_body[i].act_force(&f);
            data.f[p] += fp;
        }
    }
}

//! Articulated-body algorithm, forward dynamics (RBDA Table 7.1 / Algorithm 7.1, floating
//! base per §9.3), in the world frame (as Pinocchio ≥ 2.6): articulated inertias are summed
//! into the parent without congruence transforms; gravity is the fictitious base
//! acceleration `a_0 = −g`. The free-flyer root solves `I^A_0 a_0 = f_τ − p^A_0` by a 6×6
//! Cholesky factorisation.

use lunar_model::{Model, Scalar};
use nalgebra::{DVector, Vector3};

use crate::data::Data;
use crate::error::{self, DynamicsError};
use crate::joint::JointKind;
use crate::kinematics::base_twist;
use crate::spatial::{ArticulatedInertia, Force, Motion, PlacementExt, solve_spd6};

/// Forward dynamics `q̈ = M⁻¹(τ + Σ Jᵢᵀ fextᵢ − C(q,v)v − g(q))` (RBDA Table 7.1).
/// `fext` is empty or one force per body (body frame, about the body origin).
/// Writes `parent_from_body`, `world_from_body`, `ov`, `os`, `oc`, `articulated`, `bias`,
/// `aba_*`, `oa_gf` and returns `data.qdd`.
///
/// # Errors
/// [`DynamicsError`] naming `q` (nq), `v`, `tau` (nv), `fext` (0 or nbodies) or `data` when a
/// length does not fit the model; nothing is written then.
pub fn aba<'a, T: Scalar>(
    model: &Model<T>,
    data: &'a mut Data<T>,
    q: &[T],
    v: &[T],
    tau: &[T],
    fext: &[Force<T>],
) -> Result<&'a DVector<T>, DynamicsError> {
    error::state(model, data, q, v)?;
    error::length("tau", tau, model.nv)?;
    error::external_forces(model.bodies.len(), fext)?;
    let n = model.bodies.len();
    // pass 1 (root → leaves): X, v, c, I^A = I, p^A = v ×* I v − f_ext (RBDA eqs. 7.34–7.37)
    for (i, b) in model.bodies.iter().enumerate() {
        let jk = data.joints[i];
        let li = jk.placement(b, q);
        data.parent_from_body[i] = li;
        let (o, vp) = match b.parent {
            Some(p) => (data.world_from_body[p].compose(&li), data.ov[p]),
            None => (li, Motion::zero()),
        };
        data.world_from_body[i] = o;
        let vi = match jk {
            JointKind::Free => {
                data.oc[i] = Motion::zero();
                o.act_motion(&base_twist(v, b.idx_v))
            }
            JointKind::Fixed => {
                data.oc[i] = Motion::zero();
                vp
            }
            _ => {
                let s = o.act_motion(&jk.motion(T::one()));
                data.os[i] = s;
                let vj = s * v[b.idx_v];
                let vi = vp + vj;
                // c = v_i × S q̇ (Ṡ = v × S in world frame)
                data.oc[i] = vi.cross(&vj);
                vi
            }
        };
        data.ov[i] = vi;
        let oi = data.inertia[i].transformed(&o);
        data.articulated[i] = ArticulatedInertia::from(oi);
        let mut p = vi.cross_force(&oi.mul_motion(&vi));
        if !fext.is_empty() {
            p -= o.act_force(&fext[i]);
        }
        data.bias[i] = p;
    }
    // pass 2 (leaves → root): U, D, u; I^a, p^a into the parent (RBDA eqs. 7.38–7.44)
    for i in (1..n).rev() {
        let b = &model.bodies[i];
        let jk = data.joints[i];
        let ia = &mut data.articulated[i];
        let mut pa = data.bias[i];
        if jk.is_1dof() {
            let s = data.os[i];
            let u_f = ia.mul_motion(&s);
            let d_inv = T::one() / s.dot(&u_f);
            let u = tau[b.idx_v] - s.dot(&pa);
            ia.sub_rank1(&u_f, d_inv);
            // p^a = p^A + I^a c + U u / D
            pa += ia.mul_motion(&data.oc[i]) + u_f * (u * d_inv);
            data.aba_u[i] = u_f;
            data.aba_d_inv[i] = d_inv;
            data.aba_small_u[i] = u;
        }
        let ia = *ia;
        if let Some(p) = b.parent {
            data.articulated[p] += ia;
            data.bias[p] += pa;
        }
    }
    // root
    let g = model.gravity;
    let a0 = Motion::new(Vector3::zeros(), -g);
    let qdd = data.qdd.as_mut_slice();
    let root = &model.bodies[0];
    match data.joints[0] {
        JointKind::Free => {
            let o = data.world_from_body[0];
            let iv = root.idx_v;
            let ft = o.act_force(&Force::new(
                Vector3::new(tau[iv + 3], tau[iv + 4], tau[iv + 5]),
                Vector3::new(tau[iv], tau[iv + 1], tau[iv + 2]),
            ));
            let rhs = (ft - data.bias[0]).to_vector6();
            let a = Motion::from_vector6(&solve_spd6(&data.articulated[0].to_matrix6(), &rhs));
            data.oa_gf[0] = a;
            // q̈_root = ᵇX_o (a − a_0), base-frame [linear; angular]
            let ab = o.inv_act_motion(&(a - a0));
            qdd[iv..iv + 3].copy_from_slice(ab.linear.as_slice());
            qdd[iv + 3..iv + 6].copy_from_slice(ab.angular.as_slice());
        }
        JointKind::Fixed => data.oa_gf[0] = a0,
        jk => {
            // a 1-dof root joint on the world: treat like any child of the world
            let s = data.os[0];
            let ia = data.articulated[0];
            let pa = data.bias[0];
            let u_f = ia.mul_motion(&s);
            let d_inv = T::one() / s.dot(&u_f);
            let u = tau[root.idx_v] - s.dot(&pa);
            data.aba_u[0] = u_f;
            data.aba_d_inv[0] = d_inv;
            data.aba_small_u[0] = u;
            let ap = a0 + data.oc[0];
            let x = (u - u_f.dot_motion(&ap)) * d_inv;
            qdd[root.idx_v] = x;
            data.oa_gf[0] = ap + s * x;
            let _ = jk;
        }
    }
    // pass 3 (root → leaves): q̈_i = (u − Uᵀ a') / D, a_i = a' + S q̈ (RBDA eqs. 7.45–7.47)
    for i in 1..n {
        let b = &model.bodies[i];
        let p = b.parent.unwrap_or(0);
        let ap = data.oa_gf[p] + data.oc[i];
        data.oa_gf[i] = match data.joints[i] {
            JointKind::Free | JointKind::Fixed => ap,
            _ => {
                let x = (data.aba_small_u[i] - data.aba_u[i].dot_motion(&ap)) * data.aba_d_inv[i];
                qdd[b.idx_v] = x;
                ap + data.os[i] * x
            }
        };
    }
    Ok(&data.qdd)
}

//! Composite-rigid-body algorithm, joint-space inertia matrix (RBDA Table 6.2 /
//! Algorithm 6.2), in the world frame (as Pinocchio): composite inertias add without
//! transforms and `M_ij = ᵒS_jᵀ (ᵒI^c_i ᵒS_i)` needs no force propagation.

use lunar_model::{Model, Scalar};
use nalgebra::DMatrix;

use crate::data::Data;
use crate::error::{self, DynamicsError};
use crate::joint::JointKind;
use crate::spatial::{Force, PlacementExt, skew};

/// Mass matrix `M(q)` (nv×nv, symmetric, both triangles) into `data.mass_matrix`
/// (RBDA Table 6.2). Writes `parent_from_body`, `world_from_body`, `os`, `composite`.
/// Entries of joint pairs that are not ancestor-related are structurally zero and are left
/// as set by `Data::new` (zero).
///
/// # Errors
/// [`DynamicsError`] naming `q` (nq) or `data`; nothing is written then.
pub fn crba<'a, T: Scalar>(
    model: &Model<T>,
    data: &'a mut Data<T>,
    q: &[T],
) -> Result<&'a DMatrix<T>, DynamicsError> {
    error::configuration(model, data, q)?;
    let n = model.bodies.len();
    let nv = model.nv;
    // pass 1: placements, world motion subspaces, world inertias
    for (i, b) in model.bodies.iter().enumerate() {
        let jk = data.joints[i];
        let li = jk.placement(b, q);
        data.parent_from_body[i] = li;
        let o = match b.parent {
            Some(p) => data.world_from_body[p].compose(&li),
            None => li,
        };
        data.world_from_body[i] = o;
        if jk.is_1dof() {
            data.os[i] = o.act_motion(&jk.motion(T::one()));
        }
        data.composite[i] = data.inertia[i].transformed(&o);
    }
    let m = data.mass_matrix.as_mut_slice();
    // pass 2: I^c_λ += I^c_i; F = I^c_i S_i; M_ji = S_jᵀ F for j on the path to the root
    for i in (0..n).rev() {
        let b = &model.bodies[i];
        if let Some(p) = b.parent {
            let ci = data.composite[i];
            data.composite[p] += ci;
        }
        let jk = data.joints[i];
        if jk.is_1dof() {
            let col = b.idx_v;
            let f = data.composite[i].mul_motion(&data.os[i]);
            m[col * nv + col] = data.os[i].dot(&f);
            let mut j = b.parent;
            while let Some(jb) = j {
                let body = &model.bodies[jb];
                match data.joints[jb] {
                    JointKind::Free => write_free_column(
                        m,
                        nv,
                        body.idx_v,
                        col,
                        &data.world_from_body[jb].inv_act_force(&f),
                    ),
                    JointKind::Fixed => {}
                    _ => {
                        let r = body.idx_v;
                        let x = data.os[jb].dot(&f);
                        m[col * nv + r] = x;
                        m[r * nv + col] = x;
                    }
                }
                j = body.parent;
            }
        } else if matches!(jk, JointKind::Free) {
            // root 6×6 block: composite inertia in the base frame, v order [linear; angular]
            let ic = data.composite[i].inv_transformed(&data.world_from_body[i]);
            let iv = b.idx_v;
            let hx = skew(&ic.h);
            for c in 0..3 {
                for r in 0..3 {
                    m[(iv + c) * nv + iv + r] = if r == c { ic.mass } else { T::zero() };
                    m[(iv + 3 + c) * nv + iv + 3 + r] = ic.rotational[(r, c)];
                    // ∂n/∂v_lin = [h]×, ∂f/∂ω = [h]×ᵀ
                    m[(iv + c) * nv + iv + 3 + r] = hx[(r, c)];
                    m[(iv + 3 + c) * nv + iv + r] = hx[(c, r)];
                }
            }
        }
    }
    Ok(&data.mass_matrix)
}

/// Write base-frame force `fb` (a column of Sᵀ_root F) into rows `iv..iv+6` of column `col`
/// and the symmetric row.
#[inline(always)]
fn write_free_column<T: Scalar>(m: &mut [T], nv: usize, iv: usize, col: usize, fb: &Force<T>) {
    for k in 0..3 {
        m[col * nv + iv + k] = fb.linear[k];
        m[(iv + k) * nv + col] = fb.linear[k];
        m[col * nv + iv + 3 + k] = fb.angular[k];
        m[(iv + 3 + k) * nv + col] = fb.angular[k];
    }
}

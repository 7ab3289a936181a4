//! Analytic derivatives of inverse dynamics, `∂τ/∂q`, `∂τ/∂v` and `∂τ/∂a = M`, in the world
//! frame (the route of Carpentier & Mansard, RSS 2018, derived here in composite form).
//!
//! With world-frame motion columns `S_j`, a change of coordinate `j` moves the subtree of
//! `j` rigidly. The rigid part of that motion leaves `τ_i = S_iᵀ F_i` unchanged for every
//! `i` in the subtree, so only the non-rigid remainder survives:
//! - `∂/∂q_j`: velocities change by `−u_j` (`u_j = S_j × v_λ(j)`), accelerations by
//!   `−z_j − u_j × v_k` (`z_j = S_j × (a_λ(j) + c_j) − u_j × v_j`);
//! - `∂/∂q̇_j`: velocities change by `S_j`, accelerations by `S_j × v_k + y_j`.
//!
//! Summing `I a + v ×* I v` over a subtree then needs only the subtree inertia `I^c`, its
//! rate `İ^c = Σ v_k ×* I_k − I_k v_k ×` and the subtree momentum `h^c`, so each entry is two
//! 6-vector dot products and the whole algorithm is O(n·depth).

use lunar_model::{Model, Scalar};
use nalgebra::Vector3;

use crate::derivatives_data::DerivativesData;
use crate::joint::JointKind;
use crate::kinematics::base_twist;
use crate::spatial::{Motion, PlacementExt, SpatialInertia, cross, mat_mat, outer, skew};

/// `∂τ/∂q`, `∂τ/∂v` and `M = ∂τ/∂a` of [`crate::rnea`] without external forces, at
/// `(q, v, a)`, into `dd.dtau_dq`, `dd.dtau_dv`, `dd.mass_matrix`; `τ` into `dd.tau`.
/// Columns of `∂/∂q` are tangent (Pinocchio's free-flyer convention). Entries of joint pairs
/// that are not ancestor-related are structurally zero and left as set by `new` (zero).
pub fn rnea_derivatives<T: Scalar>(
    model: &Model<T>,
    dd: &mut DerivativesData<T>,
    q: &[T],
    v: &[T],
    a: &[T],
) {
    debug_assert_eq!(q.len(), model.nq);
    debug_assert_eq!(v.len(), model.nv);
    debug_assert_eq!(a.len(), model.nv);
    forward_pass(model, dd, q, v, a);
    backward_pass(model, dd);
    column_vectors(model, dd);
    fill(model, dd);
}

/// The rate `v ×* I − I v ×` of a world-frame inertia moving with twist `v`, itself an
/// inertia-shaped matrix: mass 0, `ḣ = ω × h + m v`,
/// `İ_o = [ω]×I_o − I_o[ω]× + 2(h·v)1 − v hᵀ − h vᵀ`.
#[inline(always)]
pub fn inertia_rate<T: Scalar>(i: &SpatialInertia<T>, m: &Motion<T>) -> SpatialInertia<T> {
    let (w, vl) = (&m.angular, &m.linear);
    let io = &i.rotational;
    let wx = skew(w);
    let mut rot = mat_mat(&wx, io) - mat_mat(io, &wx);
    let d = (i.h.dot(vl)) * T::of(2.0);
    rot -= outer(vl, &i.h) + outer(&i.h, vl);
    rot[(0, 0)] += d;
    rot[(1, 1)] += d;
    rot[(2, 2)] += d;
    SpatialInertia {
        mass: T::zero(),
        h: cross(w, &i.h) + vl * i.mass,
        rotational: rot,
    }
}

/// Root → leaves: placements, world `v`, `a`, per-body inertia, rate, momentum and force;
/// per-coordinate `S`, `u`, `z`, `y`.
fn forward_pass<T: Scalar>(
    model: &Model<T>,
    dd: &mut DerivativesData<T>,
    q: &[T],
    v: &[T],
    a: &[T],
) {
    let a0 = Motion::new(Vector3::zeros(), -model.gravity);
    for (i, b) in model.bodies.iter().enumerate() {
        let jk = dd.joints[i];
        let li = jk.placement(b, q);
        let (o, vp, ap) = match b.parent {
            Some(p) => (dd.world_from_body[p].compose(&li), dd.ov[p], dd.oa_gf[p]),
            None => (li, Motion::zero(), a0),
        };
        dd.world_from_body[i] = o;
        let iv = b.idx_v;
        let (vi, ai) = match jk {
            JointKind::Free => {
                let vi = o.act_motion(&base_twist(v, iv));
                for k in 0..6 {
                    let mut e = [T::zero(); 6];
                    e[k] = T::one();
                    let s = o.act_motion(&base_twist(&e, 0));
                    dd.s[iv + k] = s;
                    dd.u[iv + k] = Motion::zero();
                    dd.z[iv + k] = s.cross(&a0);
                    dd.y[iv + k] = -s.cross(&vi);
                }
                (vi, ap + o.act_motion(&base_twist(a, iv)))
            }
            JointKind::Fixed => (vp, ap),
            _ => {
                let s = o.act_motion(&jk.motion(T::one()));
                let vi = vp + s * v[iv];
                let c = vi.cross(&(s * v[iv]));
                let u = s.cross(&vp);
                dd.s[iv] = s;
                dd.u[iv] = u;
                dd.z[iv] = s.cross(&(ap + c)) - u.cross(&vi);
                dd.y[iv] = u * T::of(-2.0);
                (vi, ap + s * a[iv] + c)
            }
        };
        dd.ov[i] = vi;
        dd.oa_gf[i] = ai;
        let oi = dd.inertia[i].transformed(&o);
        let h = oi.mul_motion(&vi);
        dd.force[i] = oi.mul_motion(&ai) + vi.cross_force(&h);
        dd.momentum[i] = h;
        dd.composite_rate[i] = inertia_rate(&oi, &vi);
        dd.composite[i] = oi;
    }
}

/// Leaves → root: subtree sums of inertia, inertia rate, momentum and force.
fn backward_pass<T: Scalar>(model: &Model<T>, dd: &mut DerivativesData<T>) {
    for i in (1..model.bodies.len()).rev() {
        if let Some(p) = model.bodies[i].parent {
            let (ci, ri, hi, fi) = (
                dd.composite[i],
                dd.composite_rate[i],
                dd.momentum[i],
                dd.force[i],
            );
            dd.composite[p] += ci;
            dd.composite_rate[p] += ri;
            dd.momentum[p] += hi;
            dd.force[p] += fi;
        }
    }
}

/// Per coordinate `c` of body `b`: `τ_c = S·F_b`, `α = I^c S`, `β = İ^c S − S ×* h^c`, and the
/// subtree-force changes `ψ` (under `∂/∂q_c`) and `γ` (under `∂/∂q̇_c`) seen by ancestors.
fn column_vectors<T: Scalar>(model: &Model<T>, dd: &mut DerivativesData<T>) {
    for c in 0..model.nv {
        let b = dd.dof_body[c];
        let (ic, rc, hc, fc) = (
            &dd.composite[b],
            &dd.composite_rate[b],
            &dd.momentum[b],
            &dd.force[b],
        );
        let (s, u, z, y) = (dd.s[c], dd.u[c], dd.z[c], dd.y[c]);
        dd.tau[c] = s.dot(fc);
        let rs = rc.mul_motion(&s);
        let sh = s.cross_force(hc);
        dd.alpha[c] = ic.mul_motion(&s);
        dd.beta[c] = rs - sh;
        dd.psi[c] = s.cross_force(fc) - ic.mul_motion(&z) - rc.mul_motion(&u) - u.cross_force(hc);
        dd.gamma[c] = ic.mul_motion(&y) + rs + sh;
    }
}

/// Entry of row `r` (in the subtree of column `j`'s body): `(∂τ_r/∂q_j, ∂τ_r/∂q̇_j, M_rj)`.
#[inline(always)]
fn below<T: Scalar>(dd: &DerivativesData<T>, r: usize, j: usize) -> (T, T, T) {
    let (al, be) = (&dd.alpha[r], &dd.beta[r]);
    (
        -(dd.z[j].dot(al) + dd.u[j].dot(be)),
        dd.y[j].dot(al) + dd.s[j].dot(be),
        dd.s[j].dot(al),
    )
}

/// Write all ancestor-related entries of `∂τ/∂q`, `∂τ/∂v`, `M`.
fn fill<T: Scalar>(model: &Model<T>, dd: &mut DerivativesData<T>) {
    let nv = model.nv;
    for c in 0..nv {
        let b = dd.dof_body[c];
        if matches!(dd.joints[b], JointKind::Free) {
            // the free flyer's own block: every pair is "same body" (its S moves too)
            let iv = model.bodies[b].idx_v;
            for j in iv..iv + 6 {
                let (dq, dv, m) = below(dd, c, j);
                dd.dtau_dq[(c, j)] = dq;
                dd.dtau_dv[(c, j)] = dv;
                dd.mass_matrix[(c, j)] = m;
            }
            continue;
        }
        let (dq, dv, m) = below(dd, c, c);
        dd.dtau_dq[(c, c)] = dq;
        dd.dtau_dv[(c, c)] = dv;
        dd.mass_matrix[(c, c)] = m;
        let (psi, gamma) = (dd.psi[c], dd.gamma[c]);
        let mut j = dd.dof_parent[c];
        while let Some(k) = j {
            let (dq, dv, m) = below(dd, c, k);
            dd.dtau_dq[(c, k)] = dq;
            dd.dtau_dv[(c, k)] = dv;
            dd.mass_matrix[(c, k)] = m;
            dd.mass_matrix[(k, c)] = m;
            // the ancestor's row: its S is fixed, its subtree force changes by ψ / γ
            dd.dtau_dq[(k, c)] = dd.s[k].dot(&psi);
            dd.dtau_dv[(k, c)] = dd.s[k].dot(&gamma);
            j = dd.dof_parent[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::Force;
    use lunar_model::Inertia;
    use nalgebra::Matrix3;

    /// The closed-form rate equals `v ×* (I m) − I (v × m)` applied to any motion `m`.
    #[test]
    fn inertia_rate_matches_its_definition() {
        let inertia = Inertia {
            mass: 1.7,
            com: Vector3::new(0.1, -0.3, 0.25),
            inertia_com: Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25),
        };
        let i = SpatialInertia::from_inertia(&inertia);
        let v = Motion::new(Vector3::new(0.3, -1.2, 0.7), Vector3::new(-0.4, 0.9, 2.1));
        let m = Motion::new(Vector3::new(-0.8, 0.2, 0.5), Vector3::new(1.1, -0.6, 0.3));
        let want: Force<f64> = v.cross_force(&i.mul_motion(&m)) - i.mul_motion(&v.cross(&m));
        let got = inertia_rate(&i, &v).mul_motion(&m);
        let e = (got - want).to_vector6().norm();
        assert!(e <= 1e-14, "inertia rate: ‖Δ‖ {e:.2e}");
    }
}

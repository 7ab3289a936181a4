//! `DerivativesData<T>`: every buffer of [`crate::rnea_derivatives`] and
//! [`crate::aba_derivatives`], allocated once by [`DerivativesData::new`] (kept apart from
//! [`crate::Data`] so the primal algorithms carry none of it).
//!
//! "world" = the inertial frame with spatial vectors about the world origin. Tangent
//! coordinates are Pinocchio's: a free-flyer column `e` of `∂/∂q` is the derivative along
//! `q ⊕ δ e` (base pose `M exp(δ e)`, twist `[linear; angular]` in the base frame).

use lunar_model::{Model, Placement, Scalar};
use nalgebra::{DMatrix, DVector};

use crate::joint::JointKind;
use crate::spatial::{Force, Motion, SpatialInertia};

/// Work and output buffers of the dynamics derivatives for one `Model`.
#[derive(Clone, Debug)]
pub struct DerivativesData<T: Scalar> {
    /// Joint classification of each body (nbodies).
    pub joints: Vec<JointKind<T>>,
    /// Spatial inertia of each body about its origin, body frame (nbodies).
    pub inertia: Vec<SpatialInertia<T>>,
    /// Body owning each velocity coordinate (nv).
    pub dof_body: Vec<usize>,
    /// Nearest velocity coordinate on the path to the root, excluding the coordinate's own
    /// 1-dof joint (nv). Free-flyer coordinates chain `k → k−1`, the first has none.
    pub dof_parent: Vec<Option<usize>>,

    /// `world_from_body` (nbodies).
    pub world_from_body: Vec<Placement<T>>,
    /// Body spatial velocity, world frame (nbodies).
    pub ov: Vec<Motion<T>>,
    /// Body spatial acceleration minus gravity, world frame (nbodies).
    pub oa_gf: Vec<Motion<T>>,
    /// Subtree inertia `Σ I_k`, world frame (nbodies).
    pub composite: Vec<SpatialInertia<T>>,
    /// Subtree inertia rate `Σ (v_k ×* I_k − I_k v_k ×)`, world frame (nbodies; mass 0).
    pub composite_rate: Vec<SpatialInertia<T>>,
    /// Subtree momentum `Σ I_k v_k`, world frame (nbodies).
    pub momentum: Vec<Force<T>>,
    /// Subtree force `Σ I_k a_k + v_k ×* I_k v_k`, world frame (nbodies).
    pub force: Vec<Force<T>>,

    /// Motion subspace column `S` of each coordinate, world frame (nv).
    pub s: Vec<Motion<T>>,
    /// `S × v_parent`, world frame (nv; 0 for the free flyer).
    pub u: Vec<Motion<T>>,
    /// Acceleration correction of `∂/∂q`: `S × (a_parent + c) − u × v`, world frame (nv).
    pub z: Vec<Motion<T>>,
    /// Acceleration change of `∂/∂q̇` less `S × v_k`, world frame (nv).
    pub y: Vec<Motion<T>>,
    /// `I^c S`, world frame (nv).
    pub alpha: Vec<Force<T>>,
    /// `İ^c S − S ×* h^c`, world frame (nv).
    pub beta: Vec<Force<T>>,
    /// Change of the subtree force under `∂/∂q` of this coordinate, world frame (nv).
    pub psi: Vec<Force<T>>,
    /// Change of the subtree force under `∂/∂q̇` of this coordinate, world frame (nv).
    pub gamma: Vec<Force<T>>,

    /// Joint forces of the RNEA pass (nv), as [`crate::rnea`].
    pub tau: DVector<T>,
    /// `∂τ/∂q` (nv×nv), tangent columns.
    pub dtau_dq: DMatrix<T>,
    /// `∂τ/∂v` (nv×nv).
    pub dtau_dv: DMatrix<T>,
    /// `∂τ/∂a = M(q)` (nv×nv, symmetric, both triangles).
    pub mass_matrix: DMatrix<T>,
    /// Joint accelerations of the ABA pass (nv).
    pub qdd: DVector<T>,
    /// Cholesky factor `L` of `M = LLᵀ` (nv×nv, lower triangle), then `L⁻ᵀ` (upper).
    pub chol: DMatrix<T>,
    /// `L⁻¹` (nv×nv, lower triangle).
    pub chol_inv: DMatrix<T>,
    /// `∂q̈/∂τ = M⁻¹` (nv×nv, symmetric, both triangles).
    pub minv: DMatrix<T>,
    /// `∂q̈/∂q` (nv×nv), tangent columns.
    pub daba_dq: DMatrix<T>,
    /// `∂q̈/∂v` (nv×nv).
    pub daba_dv: DMatrix<T>,
}

impl<T: Scalar> DerivativesData<T> {
    /// Allocate every buffer for `model`.
    pub fn new(model: &Model<T>) -> Self {
        let n = model.bodies.len();
        let nv = model.nv;
        let joints: Vec<JointKind<T>> = model
            .bodies
            .iter()
            .map(|b| JointKind::of(&b.joint))
            .collect();
        let mut dof_body = vec![0; nv];
        let mut dof_parent = vec![None; nv];
        for (i, b) in model.bodies.iter().enumerate() {
            let nvi = b.joint.nv();
            for k in 0..nvi {
                dof_body[b.idx_v + k] = i;
                dof_parent[b.idx_v + k] = if k > 0 {
                    Some(b.idx_v + k - 1)
                } else {
                    last_ancestor_dof(model, i)
                };
            }
        }
        let zm = Motion::zero();
        let zf = Force::zero();
        let zi = SpatialInertia::zero();
        Self {
            joints,
            inertia: model
                .bodies
                .iter()
                .map(|b| SpatialInertia::from_inertia(&b.inertia))
                .collect(),
            dof_body,
            dof_parent,
            world_from_body: vec![Placement::identity(); n],
            ov: vec![zm; n],
            oa_gf: vec![zm; n],
            composite: vec![zi; n],
            composite_rate: vec![zi; n],
            momentum: vec![zf; n],
            force: vec![zf; n],
            s: vec![zm; nv],
            u: vec![zm; nv],
            z: vec![zm; nv],
            y: vec![zm; nv],
            alpha: vec![zf; nv],
            beta: vec![zf; nv],
            psi: vec![zf; nv],
            gamma: vec![zf; nv],
            tau: DVector::zeros(nv),
            dtau_dq: DMatrix::zeros(nv, nv),
            dtau_dv: DMatrix::zeros(nv, nv),
            mass_matrix: DMatrix::zeros(nv, nv),
            qdd: DVector::zeros(nv),
            chol: DMatrix::zeros(nv, nv),
            chol_inv: DMatrix::zeros(nv, nv),
            minv: DMatrix::zeros(nv, nv),
            daba_dq: DMatrix::zeros(nv, nv),
            daba_dv: DMatrix::zeros(nv, nv),
        }
    }
}

/// Last velocity coordinate of the nearest strict ancestor of body `i` that has one.
fn last_ancestor_dof<T: Scalar>(model: &Model<T>, i: usize) -> Option<usize> {
    let mut p = model.bodies[i].parent;
    while let Some(j) = p {
        let b = &model.bodies[j];
        let nvj = b.joint.nv();
        if nvj > 0 {
            return Some(b.idx_v + nvj - 1);
        }
        p = b.parent;
    }
    None
}

//! `Data<T>`: every buffer the algorithms write, allocated once by [`Data::new`]
//! (Pinocchio's Model/Data split). Algorithms never allocate.
//!
//! Per-body vectors have length `nbodies` and are indexed like `model.bodies`.
//! "body frame" = the body's joint frame; "world" = the inertial frame with spatial vectors
//! taken about the world origin (Featherstone's spatial convention, Pinocchio's `o*` fields).

use lunar_model::{Model, Placement, Scalar};
use nalgebra::{DMatrix, DVector, Vector3};

use crate::joint::JointKind;
use crate::spatial::{ArticulatedInertia, Force, Motion, SpatialInertia};

/// Work and output buffers for one `Model`.
#[derive(Clone, Debug)]
pub struct Data<T: Scalar> {
    /// Joint classification of each body (derived from the model at construction).
    pub joints: Vec<JointKind<T>>,
    /// Spatial inertia of each body about its origin, body frame (derived at construction;
    /// rebuild `Data` if the model's inertias change).
    pub inertia: Vec<SpatialInertia<T>>,

    /// `parent_from_body` at the current q (root: `world_from_root`) (nbodies).
    pub parent_from_body: Vec<Placement<T>>,
    /// `world_from_body` at the current q (nbodies).
    pub world_from_body: Vec<Placement<T>>,
    /// Body spatial velocity, body frame (nbodies). Written by FK and RNEA.
    pub v: Vec<Motion<T>>,
    /// Body spatial acceleration *minus gravity* (`a − a_g`, i.e. Pinocchio's `a_gf`),
    /// body frame (nbodies). Written by RNEA.
    pub a_gf: Vec<Motion<T>>,
    /// Net body force `I a_gf + v ×* I v − f_ext` then summed over the subtree, body frame
    /// (nbodies). Written by RNEA.
    pub f: Vec<Force<T>>,

    /// Body spatial velocity, world frame (nbodies). Written by FK and ABA.
    pub ov: Vec<Motion<T>>,
    /// Body spatial acceleration minus gravity, world frame (nbodies). Written by ABA.
    pub oa_gf: Vec<Motion<T>>,
    /// Motion subspace `S` of each 1-dof joint, world frame (nbodies; unused for root/fixed).
    /// Written by ABA and CRBA.
    pub os: Vec<Motion<T>>,
    /// Velocity-product acceleration `c = v × S q̇`, world frame (nbodies). Written by ABA.
    pub oc: Vec<Motion<T>>,
    /// Articulated-body inertia `I^A` then `I^a` (RBDA eq. 7.40), world frame (nbodies). ABA.
    pub articulated: Vec<ArticulatedInertia<T>>,
    /// Articulated bias force `p^A` then `p^a`, world frame (nbodies). ABA.
    pub bias: Vec<Force<T>>,
    /// ABA `U = I^A S` per 1-dof joint, world frame (nbodies).
    pub aba_u: Vec<Force<T>>,
    /// ABA `1/D = 1/(Sᵀ U)` per 1-dof joint (nbodies).
    pub aba_d_inv: Vec<T>,
    /// ABA `u = τ − Sᵀ p^A` per 1-dof joint (nbodies).
    pub aba_small_u: Vec<T>,
    /// Composite-rigid-body inertia of each subtree, world frame (nbodies). CRBA.
    pub composite: Vec<SpatialInertia<T>>,

    /// Joint accelerations from ABA (nv).
    pub qdd: DVector<T>,
    /// Joint forces from RNEA (nv). Free-flyer part `[force; torque]` in the base frame.
    pub tau: DVector<T>,
    /// Joint-space inertia matrix from CRBA (nv×nv, symmetric, both triangles filled).
    pub mass_matrix: DMatrix<T>,
    /// Nonlinear effects `C(q,v)v + g(q)` (nv).
    pub nle: DVector<T>,
    /// A 6×nv Jacobian work buffer, free for callers of [`crate::frame_jacobian`].
    pub jacobian: DMatrix<T>,

    /// Whole-body centre of mass, world frame (m). Written by `centroidal_momentum`.
    pub com: Vector3<T>,
    /// Linear momentum, world frame (kg·m/s). Written by `centroidal_momentum`.
    pub momentum_linear: Vector3<T>,
    /// Angular momentum about the COM, world axes (kg·m²/s). Written by `centroidal_momentum`.
    pub momentum_angular: Vector3<T>,
}

impl<T: Scalar> Data<T> {
    /// Allocate every buffer for `model`.
    pub fn new(model: &Model<T>) -> Self {
        let n = model.bodies.len();
        let nv = model.nv;
        let id = Placement::<T>::identity();
        Self {
            joints: model
                .bodies
                .iter()
                .map(|b| JointKind::of(&b.joint))
                .collect(),
            inertia: model
                .bodies
                .iter()
                .map(|b| SpatialInertia::from_inertia(&b.inertia))
                .collect(),
            parent_from_body: vec![id; n],
            world_from_body: vec![id; n],
            v: vec![Motion::zero(); n],
            a_gf: vec![Motion::zero(); n],
            f: vec![Force::zero(); n],
            ov: vec![Motion::zero(); n],
            oa_gf: vec![Motion::zero(); n],
            os: vec![Motion::zero(); n],
            oc: vec![Motion::zero(); n],
            articulated: vec![ArticulatedInertia::zero(); n],
            bias: vec![Force::zero(); n],
            aba_u: vec![Force::zero(); n],
            aba_d_inv: vec![T::zero(); n],
            aba_small_u: vec![T::zero(); n],
            composite: vec![SpatialInertia::zero(); n],
            qdd: DVector::zeros(nv),
            tau: DVector::zeros(nv),
            mass_matrix: DMatrix::zeros(nv, nv),
            nle: DVector::zeros(nv),
            jacobian: DMatrix::zeros(6, nv),
            com: Vector3::zeros(),
            momentum_linear: Vector3::zeros(),
            momentum_angular: Vector3::zeros(),
        }
    }
}

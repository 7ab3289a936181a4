//! Centroidal momentum (Orin & Goswami 2008; RBDA §2.x spatial momentum `h = Σ ᵒX*ᵢ Iᵢ vᵢ`).

use lunar_model::{Model, Scalar};
use nalgebra::Vector3;

use crate::data::Data;
use crate::error::DynamicsError;
use crate::kinematics::forward_kinematics;
use crate::spatial::{Force, PlacementExt};

/// Whole-body centre of mass and momentum about it, world axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Centroidal<T: lunar_model::Scalar> {
    /// Centre of mass, world frame (m).
    pub com: Vector3<T>,
    /// Linear momentum, world frame (kg·m/s).
    pub linear: Vector3<T>,
    /// Angular momentum about the COM, world axes (kg·m²/s).
    pub angular: Vector3<T>,
}

/// COM and centroidal momentum: world spatial momentum `h_O = Σ ᵒX*ᵢ (Iᵢ vᵢ)` shifted to
/// the COM, `k = h_O.angular − c × h_O.linear`. Runs [`forward_kinematics`]; also stores the
/// result in `data.com`, `data.momentum_linear`, `data.momentum_angular`. Errors as
/// [`forward_kinematics`].
pub fn centroidal_momentum<T: Scalar>(
    model: &Model<T>,
    data: &mut Data<T>,
    q: &[T],
    v: &[T],
) -> Result<Centroidal<T>, DynamicsError> {
    forward_kinematics(model, data, q, v)?;
    let mut h = Force::zero();
    let mut mc = Vector3::zeros();
    let mut m = T::zero();
    for i in 0..model.bodies.len() {
        let o = &data.world_from_body[i];
        let inertia = &data.inertia[i];
        h += o.act_force(&inertia.mul_motion(&data.v[i]));
        mc += o.rotation * inertia.h + o.translation * inertia.mass;
        m += inertia.mass;
    }
    let com = mc / m;
    let out = Centroidal {
        com,
        linear: h.linear,
        angular: h.angular - com.cross(&h.linear),
    };
    data.com = out.com;
    data.momentum_linear = out.linear;
    data.momentum_angular = out.angular;
    Ok(out)
}

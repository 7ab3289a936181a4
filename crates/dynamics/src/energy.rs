//! Kinetic and potential energy (RBDA §2.13 / eq. 6.x: `T = ½ Σ vᵢᵀ Iᵢ vᵢ = ½ q̇ᵀ M q̇`).

use lunar_model::{JointType, Model, Scalar};

use crate::data::Data;
use crate::error::DynamicsError;
use crate::kinematics::{forward_kinematics, forward_kinematics_placements};
use crate::spatial::PlacementExt;

/// Kinetic energy `½ Σᵢ vᵢ · (Iᵢ vᵢ)` (J), body-frame twists (RBDA eq. 2.x / §6.x).
/// Runs [`forward_kinematics`] (and returns its errors).
pub fn kinetic_energy<T: Scalar>(
    model: &Model<T>,
    data: &mut Data<T>,
    q: &[T],
    v: &[T],
) -> Result<T, DynamicsError> {
    forward_kinematics(model, data, q, v)?;
    let mut e = T::zero();
    for i in 0..model.bodies.len() {
        let vi = &data.v[i];
        e += vi.dot(&data.inertia[i].mul_motion(vi));
    }
    Ok(e * T::of(0.5))
}

/// Potential energy `−Σᵢ mᵢ g · cᵢ` (J) relative to the world origin (z = 0 for
/// `g = (0, 0, −g₀)`), with `cᵢ` the world COM of body i, over the bodies that can move: a fixed
/// base's root, welded to the world, only adds a constant and is left out (as in Pinocchio's
/// `computePotentialEnergy`). Runs placement FK (and returns its errors).
pub fn potential_energy<T: Scalar>(
    model: &Model<T>,
    data: &mut Data<T>,
    q: &[T],
) -> Result<T, DynamicsError> {
    forward_kinematics_placements(model, data, q)?;
    let mut e = T::zero();
    for (i, b) in model.bodies.iter().enumerate() {
        if matches!(b.joint, JointType::Fixed) {
            continue;
        }
        let c = data.world_from_body[i].act_point(&b.inertia.com);
        e -= b.inertia.mass * model.gravity.dot(&c);
    }
    Ok(e)
}

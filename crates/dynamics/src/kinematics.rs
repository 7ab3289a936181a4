//! Forward kinematics (RBDA §4.x, the first pass of Table 5.1): placements and spatial
//! velocities of every body; frame placements and velocities.

use lunar_model::{Model, Placement, Scalar};
use nalgebra::Vector3;

use crate::data::Data;
use crate::error::{self, DynamicsError};
use crate::joint::JointKind;
use crate::spatial::{Motion, PlacementExt};

/// Free-flyer twist from `v[iv..iv+6] = [linear; angular]` (base frame) to `[angular; linear]`.
#[inline(always)]
pub(crate) fn base_twist<T: Scalar>(v: &[T], iv: usize) -> Motion<T> {
    Motion::new(
        Vector3::new(v[iv + 3], v[iv + 4], v[iv + 5]),
        Vector3::new(v[iv], v[iv + 1], v[iv + 2]),
    )
}

/// Poses and spatial velocities of every body: `parent_from_body`, `world_from_body`,
/// `v` (body frame), `ov` (world frame). RBDA Table 5.1 forward pass
/// (`X_i = X_J X_T`, `v_i = ⁱX_λ v_λ + S q̇`).
///
/// # Errors
/// [`DynamicsError`] naming `q` (nq), `v` (nv) or `data`; nothing is written then.
pub fn forward_kinematics<T: Scalar>(
    model: &Model<T>,
    data: &mut Data<T>,
    q: &[T],
    v: &[T],
) -> Result<(), DynamicsError> {
    error::state(model, data, q, v)?;
    for (i, b) in model.bodies.iter().enumerate() {
        let jk = data.joints[i];
        let li = jk.placement(b, q);
        data.parent_from_body[i] = li;
        let (o, vp) = match b.parent {
            Some(p) => (
                data.world_from_body[p].compose(&li),
                li.inv_act_motion(&data.v[p]),
            ),
            None => (li, Motion::zero()),
        };
        let vi = match jk {
            JointKind::Free => base_twist(v, b.idx_v),
            JointKind::Fixed => vp,
            _ => vp + jk.motion(v[b.idx_v]),
        };
        data.world_from_body[i] = o;
        data.v[i] = vi;
        data.ov[i] = o.act_motion(&vi);
    }
    Ok(())
}

/// Placements only (`parent_from_body`, `world_from_body`); no velocities.
/// Errors as [`forward_kinematics`] (`q`, `data`).
pub fn forward_kinematics_placements<T: Scalar>(
    model: &Model<T>,
    data: &mut Data<T>,
    q: &[T],
) -> Result<(), DynamicsError> {
    error::configuration(model, data, q)?;
    for (i, b) in model.bodies.iter().enumerate() {
        let li = data.joints[i].placement(b, q);
        data.parent_from_body[i] = li;
        data.world_from_body[i] = match b.parent {
            Some(p) => data.world_from_body[p].compose(&li),
            None => li,
        };
    }
    Ok(())
}

/// `world_from_frame` of `model.frames[frame_id]`. Requires a prior forward-kinematics pass
/// (uses `data.world_from_body`).
///
/// # Errors
/// [`DynamicsError::FrameOutOfRange`], or `DataMismatch` for a `data` of another model.
pub fn frame_placement<T: Scalar>(
    model: &Model<T>,
    data: &Data<T>,
    frame_id: usize,
) -> Result<Placement<T>, DynamicsError> {
    error::data_fits(model, data)?;
    error::frame(model, frame_id)?;
    Ok(placement_of_frame(model, data, frame_id))
}

/// [`frame_placement`] for an index already checked.
#[inline(always)]
pub(crate) fn placement_of_frame<T: Scalar>(
    model: &Model<T>,
    data: &Data<T>,
    frame_id: usize,
) -> Placement<T> {
    let fr = &model.frames[frame_id];
    data.world_from_body[fr.body].compose(&fr.body_from_frame)
}

/// Velocity of `model.frames[frame_id]` in LOCAL_WORLD_ALIGNED: `linear` = velocity of the
/// frame origin, `angular` = angular velocity, both in world axes. Requires
/// [`forward_kinematics`] with velocities. Errors as [`frame_placement`].
pub fn frame_velocity<T: Scalar>(
    model: &Model<T>,
    data: &Data<T>,
    frame_id: usize,
) -> Result<Motion<T>, DynamicsError> {
    let p = frame_placement(model, data, frame_id)?.translation;
    let ov = &data.ov[model.frames[frame_id].body];
    // world spatial twist → point velocity: v_p = v_O + ω × p
    Ok(Motion::new(ov.angular, ov.linear + ov.angular.cross(&p)))
}

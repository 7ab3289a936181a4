//! Frame Jacobian (RBDA §4.x / eq. 3.x: `J = [.. ᵒS_j ..]` over the frame's ancestors).

use lunar_model::{Model, Scalar};
use nalgebra::{DMatrix, Vector3};

use crate::data::Data;
use crate::error::{self, DynamicsError};
use crate::joint::JointKind;
use crate::kinematics::placement_of_frame;
use crate::spatial::{Motion, PlacementExt};

/// 6×nv Jacobian of `model.frames[frame_id]` in LOCAL_WORLD_ALIGNED (Pinocchio):
/// rows 0..3 map `v` to the linear velocity of the frame origin in world axes, rows 3..6 to
/// the angular velocity in world axes. Columns of non-ancestor joints are zero.
/// Requires a prior forward-kinematics pass (uses `data.world_from_body`).
/// Column j is the world-frame motion subspace `ᵒS_j` shifted to the frame origin p:
/// `[ᵒS_lin + ᵒS_ang × p; ᵒS_ang]`.
///
/// # Errors
/// [`DynamicsError`]: `FrameOutOfRange`, `WrongShape` naming `out` (must be 6×nv), or
/// `DataMismatch`; `out` is untouched then.
pub fn frame_jacobian<T: Scalar>(
    model: &Model<T>,
    data: &Data<T>,
    frame_id: usize,
    out: &mut DMatrix<T>,
) -> Result<(), DynamicsError> {
    error::data_fits(model, data)?;
    error::frame(model, frame_id)?;
    if out.shape() != (6, model.nv) {
        return Err(DynamicsError::WrongShape {
            argument: "out",
            expected: (6, model.nv),
            got: out.shape(),
        });
    }
    let p = placement_of_frame(model, data, frame_id).translation;
    out.fill(T::zero());
    let o = out.as_mut_slice();
    let mut put = |col: usize, s: &Motion<T>| {
        let lin = s.linear + s.angular.cross(&p);
        let c = &mut o[6 * col..6 * col + 6];
        c[0] = lin.x;
        c[1] = lin.y;
        c[2] = lin.z;
        c[3] = s.angular.x;
        c[4] = s.angular.y;
        c[5] = s.angular.z;
    };
    let mut j = Some(model.frames[frame_id].body);
    while let Some(b) = j {
        let body = &model.bodies[b];
        let om = &data.world_from_body[b];
        match data.joints[b] {
            JointKind::Free => {
                for k in 0..6 {
                    let mut e = Vector3::zeros();
                    e[k % 3] = T::one();
                    let m = if k < 3 {
                        Motion::new(Vector3::zeros(), e)
                    } else {
                        Motion::new(e, Vector3::zeros())
                    };
                    put(body.idx_v + k, &om.act_motion(&m));
                }
            }
            JointKind::Fixed => {}
            jk => put(body.idx_v, &om.act_motion(&jk.motion(T::one()))),
        }
        j = body.parent;
    }
    Ok(())
}

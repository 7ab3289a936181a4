//! Joint models (RBDA §4.4, Table 4.1): joint transform `X_J(q)`, motion subspace `S`.
//!
//! 1-dof joints have a constant `S` in the body (= joint) frame: `[axis; 0]` (revolute) or
//! `[0; axis]` (prismatic), so `c_J = 0` and `S·x`, `Sᵀf` reduce to 3-vector dot products.
//! Rotations are built from explicit sin/cos (Rodrigues) so dual parts survive at q = 0.

use lunar_model::{Body, JointType, Placement, Scalar};
use nalgebra::{Matrix3, Vector3};

use crate::spatial::{Force, Motion, mat_mat, mat_vec};

/// Pre-classified joint (cached in `Data`), with axis-aligned revolute fast paths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind<T: Scalar> {
    /// 6-dof root (nq 7, nv 6).
    Free,
    /// Welded (nq 0, nv 0).
    Fixed,
    /// Revolute about +x of the joint frame.
    RevX,
    /// Revolute about +y.
    RevY,
    /// Revolute about +z.
    RevZ,
    /// Revolute about a general unit axis.
    Rev(Vector3<T>),
    /// Prismatic along a unit axis.
    Pris(Vector3<T>),
}

impl<T: Scalar> JointKind<T> {
    /// Classify a model joint.
    pub fn of(j: &JointType<T>) -> Self {
        match *j {
            JointType::FreeFlyer => JointKind::Free,
            JointType::Fixed => JointKind::Fixed,
            JointType::Revolute { axis } | JointType::Continuous { axis } => {
                let (x, y, z) = (axis.x.val(), axis.y.val(), axis.z.val());
                // exact comparisons on the primal; derivative parts of a constant axis are 0
                if x == 1.0 && y == 0.0 && z == 0.0 {
                    JointKind::RevX
                } else if x == 0.0 && y == 1.0 && z == 0.0 {
                    JointKind::RevY
                } else if x == 0.0 && y == 0.0 && z == 1.0 {
                    JointKind::RevZ
                } else {
                    JointKind::Rev(axis)
                }
            }
            JointType::Prismatic { axis } => JointKind::Pris(axis),
        }
    }

    /// Whether this is a 1-dof joint.
    #[inline(always)]
    pub fn is_1dof(&self) -> bool {
        !matches!(self, JointKind::Free | JointKind::Fixed)
    }

    /// Axis of a 1-dof joint (joint frame).
    #[inline(always)]
    pub fn axis(&self) -> Vector3<T> {
        let (o, z) = (T::one(), T::zero());
        match *self {
            JointKind::RevX => Vector3::new(o, z, z),
            JointKind::RevY => Vector3::new(z, o, z),
            JointKind::RevZ => Vector3::new(z, z, o),
            JointKind::Rev(a) | JointKind::Pris(a) => a,
            _ => Vector3::zeros(),
        }
    }

    /// Whether S is `[0; axis]`.
    #[inline(always)]
    pub fn is_prismatic(&self) -> bool {
        matches!(self, JointKind::Pris(_))
    }

    /// `S · qd` for a 1-dof joint (body frame).
    #[inline(always)]
    pub fn motion(&self, qd: T) -> Motion<T> {
        let a = self.axis() * qd;
        if self.is_prismatic() {
            Motion::new(Vector3::zeros(), a)
        } else {
            Motion::new(a, Vector3::zeros())
        }
    }

    /// `Sᵀ f` for a 1-dof joint.
    #[inline(always)]
    pub fn project(&self, f: &Force<T>) -> T {
        match *self {
            JointKind::RevX => f.angular.x,
            JointKind::RevY => f.angular.y,
            JointKind::RevZ => f.angular.z,
            JointKind::Rev(a) => a.dot(&f.angular),
            JointKind::Pris(a) => a.dot(&f.linear),
            _ => T::zero(),
        }
    }

    /// `parent_from_body(q)` = `parent_from_joint · X_J(q)` for the joint of `body`
    /// (`q` is the full configuration). RBDA eq. 4.x / Table 4.1.
    #[inline(always)]
    pub fn placement(&self, body: &Body<T>, q: &[T]) -> Placement<T> {
        let pj = &body.parent_from_joint;
        match *self {
            JointKind::Free => free_flyer_placement(&q[body.idx_q..body.idx_q + 7]),
            JointKind::Fixed => *pj,
            JointKind::RevX | JointKind::RevY | JointKind::RevZ => {
                let (s, c) = q[body.idx_q].sin_cos();
                let r = &pj.rotation;
                // R_pj · R_k(q): two columns mix, one is unchanged
                let (j, k) = match self {
                    JointKind::RevX => (1, 2),
                    JointKind::RevY => (2, 0),
                    _ => (0, 1),
                };
                let cj = r.column(j).into_owned();
                let ck = r.column(k).into_owned();
                let mut rot = *r;
                rot.set_column(j, &(cj * c + ck * s));
                rot.set_column(k, &(ck * c - cj * s));
                Placement {
                    rotation: rot,
                    translation: pj.translation,
                }
            }
            JointKind::Rev(a) => {
                let (s, c) = q[body.idx_q].sin_cos();
                Placement {
                    rotation: mat_mat(&pj.rotation, &rodrigues(&a, s, c)),
                    translation: pj.translation,
                }
            }
            JointKind::Pris(a) => Placement {
                rotation: pj.rotation,
                translation: pj.translation + mat_vec(&pj.rotation, &(a * q[body.idx_q])),
            },
        }
    }
}

/// Rotation about unit `axis` with `s = sin θ`, `c = cos θ`: `c·1 + s[a]× + (1−c)aaᵀ`.
#[inline(always)]
pub fn rodrigues<T: Scalar>(a: &Vector3<T>, s: T, c: T) -> Matrix3<T> {
    let t = T::one() - c;
    let (x, y, z) = (a.x, a.y, a.z);
    Matrix3::new(
        c + t * x * x,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        c + t * y * y,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        c + t * z * z,
    )
}

/// Rotation matrix of a quaternion `[x, y, z, w]` (assumed unit; not renormalised so that
/// derivatives w.r.t. its coordinates are those of the plain polynomial map).
#[inline(always)]
pub fn quat_to_matrix<T: Scalar>(x: T, y: T, z: T, w: T) -> Matrix3<T> {
    let two = T::of(2.0);
    let one = T::one();
    let (xx, yy, zz) = (x * x, y * y, z * z);
    let (xy, xz, yz) = (x * y, x * z, y * z);
    let (wx, wy, wz) = (w * x, w * y, w * z);
    Matrix3::new(
        one - two * (yy + zz),
        two * (xy - wz),
        two * (xz + wy),
        two * (xy + wz),
        one - two * (xx + zz),
        two * (yz - wx),
        two * (xz - wy),
        two * (yz + wx),
        one - two * (xx + yy),
    )
}

/// `world_from_base` from the free-flyer coordinates `[x y z qx qy qz qw]`.
#[inline(always)]
pub fn free_flyer_placement<T: Scalar>(q: &[T]) -> Placement<T> {
    Placement {
        rotation: quat_to_matrix(q[3], q[4], q[5], q[6]),
        translation: Vector3::new(q[0], q[1], q[2]),
    }
}

//! The immutable kinematic-tree description: bodies, joints, inertias, collision shapes.
//!
//! Conventions (Pinocchio's free-flyer layout):
//! - Body 0 is the root link. Bodies are in topological order: `parent < child`.
//! - Each body's frame *is* its joint frame (as in URDF, the child link frame coincides with the
//!   joint frame); fixed-joint links are merged into their movable ancestor.
//! - Floating base: `q = [x y z qx qy qz qw, joints]` (world_from_base position and unit
//!   quaternion), `v = [linear, angular, joint rates]` with the base twist in the *base* frame.
//! - Joint coordinates after the base follow the order of `<joint>` elements in the URDF file
//!   (`Model::joint_names`). Pinocchio orders them depth-first by subtree instead; map by name.

use nalgebra::{Matrix3, Vector3};

use crate::scalar::Scalar;

/// Rigid placement `a_from_b`: a point `p_b` in frame b is `rotation * p_b + translation` in a.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement<T: Scalar> {
    /// Rotation `a_R_b` (3×3, orthonormal).
    pub rotation: Matrix3<T>,
    /// Origin of b expressed in a (m).
    pub translation: Vector3<T>,
}

/// Rigid-body inertia expressed in its body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia<T: Scalar> {
    /// Mass (kg), > 0.
    pub mass: T,
    /// Centre of mass in the body frame (m).
    pub com: Vector3<T>,
    /// Rotational inertia about the centre of mass, body axes (kg·m², 3×3 SPD).
    pub inertia_com: Matrix3<T>,
}

/// Whether the root link floats (6-dof free flyer) or is welded to the world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BaseKind {
    /// Free flyer: nq 7, nv 6 for the root.
    #[default]
    Floating,
    /// Root welded to the world at the identity: nq 0, nv 0 for the root.
    Fixed,
}

/// The joint that moves a body relative to its parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointType<T: Scalar> {
    /// Root only: 6-dof free flyer (nq 7, nv 6).
    FreeFlyer,
    /// Root only: welded to the world (nq 0, nv 0).
    Fixed,
    /// Rotation about the unit `axis` (joint frame), with position limits (nq 1, nv 1).
    Revolute { axis: Vector3<T> },
    /// Rotation about the unit `axis` (joint frame), no position limits (nq 1, nv 1).
    Continuous { axis: Vector3<T> },
    /// Translation along the unit `axis` (joint frame) (nq 1, nv 1).
    Prismatic { axis: Vector3<T> },
}

impl<T: Scalar> JointType<T> {
    /// Number of configuration coordinates.
    pub fn nq(&self) -> usize {
        match self {
            JointType::FreeFlyer => 7,
            JointType::Fixed => 0,
            _ => 1,
        }
    }
    /// Number of velocity coordinates.
    pub fn nv(&self) -> usize {
        match self {
            JointType::FreeFlyer => 6,
            JointType::Fixed => 0,
            _ => 1,
        }
    }
}

/// Limits and passive terms of a 1-dof joint, in its own units (rad or m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits<T: Scalar> {
    /// Lower position limit (−∞ when absent, e.g. continuous joints).
    pub lower: T,
    /// Upper position limit (+∞ when absent).
    pub upper: T,
    /// Velocity limit (rad/s or m/s; +∞ when absent).
    pub velocity: T,
    /// Effort limit (N·m or N; +∞ when absent).
    pub effort: T,
    /// Viscous damping (N·m·s/rad or N·s/m), from `<dynamics damping>`.
    pub damping: T,
    /// Coulomb friction (N·m or N), from `<dynamics friction>`.
    pub friction: T,
}

/// A collision primitive's geometry, in the shape's own frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape<T: Scalar> {
    /// Sphere of `radius` (m) centred at the origin.
    Sphere { radius: T },
    /// Box with `half_extents` (m) along x, y, z.
    Cuboid { half_extents: Vector3<T> },
    /// Cylinder of `radius` and `length` (m) along the shape's z axis, centred.
    Cylinder { radius: T, length: T },
    /// Capsule: a segment of `length` (m) along z, centred, swept by `radius`.
    Capsule { radius: T, length: T },
    /// A mesh file, resolved relative to the URDF (not used by contact; kept for reference).
    Mesh { path: String, scale: Vector3<T> },
}

/// A collision primitive attached to a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Collision<T: Scalar> {
    /// The URDF link it was declared on (may be a merged fixed link).
    pub link: String,
    /// The geometry.
    pub shape: Shape<T>,
    /// `body_from_shape` placement.
    pub body_from_shape: Placement<T>,
}

/// A named frame: every URDF link, movable or merged (e.g. `FR_toe`).
#[derive(Clone, Debug, PartialEq)]
pub struct Frame<T: Scalar> {
    /// The URDF link name.
    pub name: String,
    /// The body the frame is rigidly attached to.
    pub body: usize,
    /// `body_from_frame` placement.
    pub body_from_frame: Placement<T>,
}

/// One rigid body of the tree with the joint that carries it.
#[derive(Clone, Debug, PartialEq)]
pub struct Body<T: Scalar> {
    /// The URDF link name of the body (its movable link).
    pub name: String,
    /// Parent body index, `None` for the root.
    pub parent: Option<usize>,
    /// URDF joint name (`"root"` for the root's free-flyer/fixed joint).
    pub joint_name: String,
    /// The joint type with its axis.
    pub joint: JointType<T>,
    /// `parent_from_joint`: the joint frame (= this body's frame at q = 0) in the parent frame.
    /// For the root, the identity.
    pub parent_from_joint: Placement<T>,
    /// Inertia of the body with all merged fixed links, in the body frame.
    pub inertia: Inertia<T>,
    /// Offset of this joint's coordinates in q.
    pub idx_q: usize,
    /// Offset of this joint's coordinates in v.
    pub idx_v: usize,
    /// Limits (meaningful for 1-dof joints; infinite for the root).
    pub limits: JointLimits<T>,
    /// Collision primitives of this body and its merged fixed links.
    pub collisions: Vec<Collision<T>>,
}

/// The immutable model. Built once (from URDF), shared by every `Data`.
#[derive(Clone, Debug, PartialEq)]
pub struct Model<T: Scalar> {
    /// The URDF robot name.
    pub name: String,
    /// Floating or fixed base.
    pub base: BaseKind,
    /// Bodies in topological order (body 0 = root).
    pub bodies: Vec<Body<T>>,
    /// Every URDF link as a frame.
    pub frames: Vec<Frame<T>>,
    /// Names of the movable joints in the order of their coordinates after the base.
    pub joint_names: Vec<String>,
    /// Configuration size (7 + joints for a floating base).
    pub nq: usize,
    /// Velocity size (6 + joints for a floating base).
    pub nv: usize,
    /// Gravity acceleration in the world frame (m/s²), default lunar (0, 0, −1.633).
    pub gravity: Vector3<T>,
}

/// Lunar surface gravity (m/s²), the paper's setting.
pub const LUNAR_GRAVITY: f64 = 1.633;

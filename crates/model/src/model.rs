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
    /// Mass (kg), ≥ 0 (a massless frame or a rotor-only inertia has mass 0).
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
    Revolute {
        /// Unit rotation axis in the joint frame.
        axis: Vector3<T>,
    },
    /// Rotation about the unit `axis` (joint frame), no position limits (nq 1, nv 1).
    Continuous {
        /// Unit rotation axis in the joint frame.
        axis: Vector3<T>,
    },
    /// Translation along the unit `axis` (joint frame) (nq 1, nv 1).
    Prismatic {
        /// Unit translation axis in the joint frame.
        axis: Vector3<T>,
    },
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
    Sphere {
        /// Radius (m).
        radius: T,
    },
    /// Box with `half_extents` (m) along x, y, z.
    Cuboid {
        /// Half extents along x, y, z (m).
        half_extents: Vector3<T>,
    },
    /// Cylinder of `radius` and `length` (m) along the shape's z axis, centred.
    Cylinder {
        /// Radius (m).
        radius: T,
        /// Full length along z (m).
        length: T,
    },
    /// Capsule: a segment of `length` (m) along z, centred, swept by `radius`.
    Capsule {
        /// Radius of the swept sphere (m).
        radius: T,
        /// Length of the core segment along z (m), caps excluded.
        length: T,
    },
    /// The convex hull of a collision mesh file (STL or OBJ), scaled, in the shape frame: the
    /// contact probes it with its vertices.
    ConvexHull {
        /// The resolved mesh file.
        path: String,
        /// Hull vertices (m), shape frame, `<mesh scale>` applied.
        points: Vec<Vector3<T>>,
    },
    /// A mesh file that was not loaded (missing, or unreadable: see the loader's warnings);
    /// no contact.
    Mesh {
        /// Resolved file path (or the unresolved URI).
        path: String,
        /// Per-axis scale from `<mesh scale>` (1 1 1 when absent).
        scale: Vector3<T>,
    },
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

/// URDF fixed-axis roll–pitch–yaw to a rotation matrix: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`
/// (URDF spec, `<origin rpy>`: roll about x, then pitch about y, then yaw about z, all about the
/// fixed parent axes).
#[inline]
pub fn rpy_to_rotation<T: Scalar>(rpy: &Vector3<T>) -> Matrix3<T> {
    let (sr, cr) = rpy.x.sin_cos();
    let (sp, cp) = rpy.y.sin_cos();
    let (sy, cy) = rpy.z.sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

#[inline]
fn cast_v3<T: Scalar, U: Scalar>(v: &Vector3<T>) -> Vector3<U> {
    v.map(|x| U::of(x.val()))
}

#[inline]
fn cast_m3<T: Scalar, U: Scalar>(m: &Matrix3<T>) -> Matrix3<U> {
    m.map(|x| U::of(x.val()))
}

impl<T: Scalar> Placement<T> {
    /// A placement from its rotation and translation.
    #[inline]
    pub fn new(rotation: Matrix3<T>, translation: Vector3<T>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// The identity placement.
    #[inline]
    pub fn identity() -> Self {
        Self::new(Matrix3::identity(), Vector3::zeros())
    }

    /// A URDF `<origin xyz rpy>` as a placement `parent_from_child` (see [`rpy_to_rotation`]).
    #[inline]
    pub fn from_xyz_rpy(xyz: &Vector3<T>, rpy: &Vector3<T>) -> Self {
        Self::new(rpy_to_rotation(rpy), *xyz)
    }

    /// Composition `a_from_c = self (a_from_b) * b_from_c`.
    #[inline]
    pub fn compose(&self, b_from_c: &Self) -> Self {
        // products written out: nalgebra's generic loop is slow for dual numbers
        let (r, q) = (&self.rotation, &b_from_c.rotation);
        let rotation = Matrix3::from_fn(|i, j| {
            r[(i, 0)] * q[(0, j)] + r[(i, 1)] * q[(1, j)] + r[(i, 2)] * q[(2, j)]
        });
        Self::new(rotation, self.act(&b_from_c.translation))
    }

    /// Inverse: `b_from_a` from `a_from_b`.
    #[inline]
    pub fn inverse(&self) -> Self {
        let rt = self.rotation.transpose();
        let t = &self.translation;
        let rtt = Vector3::from_fn(|i, _| rt[(i, 0)] * t.x + rt[(i, 1)] * t.y + rt[(i, 2)] * t.z);
        Self::new(rt, -rtt)
    }

    /// Maps a point of frame b into frame a: `R p + t`.
    #[inline]
    pub fn act(&self, p_b: &Vector3<T>) -> Vector3<T> {
        let r = &self.rotation;
        Vector3::from_fn(|i, _| r[(i, 0)] * p_b.x + r[(i, 1)] * p_b.y + r[(i, 2)] * p_b.z)
            + self.translation
    }

    /// Maps a free vector of frame b into frame a: `R v`.
    #[inline]
    pub fn rotate(&self, v_b: &Vector3<T>) -> Vector3<T> {
        self.rotation * v_b
    }

    /// Converts the scalar type through `f64` (`U::of(x.val())`).
    #[inline]
    pub fn cast<U: Scalar>(&self) -> Placement<U> {
        Placement::new(cast_m3(&self.rotation), cast_v3(&self.translation))
    }
}

impl<T: Scalar> Default for Placement<T> {
    /// The identity placement.
    fn default() -> Self {
        Self::identity()
    }
}

impl<T: Scalar> core::ops::Mul for Placement<T> {
    type Output = Placement<T>;
    /// `a_from_b * b_from_c = a_from_c`.
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.compose(&rhs)
    }
}

impl<T: Scalar> Inertia<T> {
    /// The zero inertia (a massless body; com at the origin).
    #[inline]
    pub fn zero() -> Self {
        Self {
            mass: T::zero(),
            com: Vector3::zeros(),
            inertia_com: Matrix3::zeros(),
        }
    }

    /// The same inertia expressed in frame a, given `a_from_b` (self is expressed in b).
    #[inline]
    pub fn transformed(&self, a_from_b: &Placement<T>) -> Self {
        let r = a_from_b.rotation;
        Self {
            mass: self.mass,
            com: a_from_b.act(&self.com),
            inertia_com: r * self.inertia_com * r.transpose(),
        }
    }

    /// The combined inertia of two rigidly attached bodies expressed in the same frame
    /// (mass-weighted com, parallel-axis theorem `I + m(|d|²E − d dᵀ)` about the new com).
    pub fn merged(&self, other: &Self) -> Self {
        let mass = self.mass + other.mass;
        if mass.val() <= 0.0 {
            // massless: rotational inertia is the same about every point
            return Self {
                mass,
                com: Vector3::zeros(),
                inertia_com: self.inertia_com + other.inertia_com,
            };
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shift =
            |m: T, d: Vector3<T>| (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m;
        let inertia_com = self.inertia_com
            + other.inertia_com
            + shift(self.mass, self.com - com)
            + shift(other.mass, other.com - com);
        Self {
            mass,
            com,
            inertia_com,
        }
    }

    /// Converts the scalar type through `f64`.
    #[inline]
    pub fn cast<U: Scalar>(&self) -> Inertia<U> {
        Inertia {
            mass: U::of(self.mass.val()),
            com: cast_v3(&self.com),
            inertia_com: cast_m3(&self.inertia_com),
        }
    }
}

impl<T: Scalar> JointType<T> {
    /// The unit axis of a 1-dof joint, `None` for the root joints.
    #[inline]
    pub fn axis(&self) -> Option<Vector3<T>> {
        match self {
            JointType::Revolute { axis }
            | JointType::Continuous { axis }
            | JointType::Prismatic { axis } => Some(*axis),
            JointType::FreeFlyer | JointType::Fixed => None,
        }
    }

    /// Converts the scalar type through `f64`.
    pub fn cast<U: Scalar>(&self) -> JointType<U> {
        match self {
            JointType::FreeFlyer => JointType::FreeFlyer,
            JointType::Fixed => JointType::Fixed,
            JointType::Revolute { axis } => JointType::Revolute {
                axis: cast_v3(axis),
            },
            JointType::Continuous { axis } => JointType::Continuous {
                axis: cast_v3(axis),
            },
            JointType::Prismatic { axis } => JointType::Prismatic {
                axis: cast_v3(axis),
            },
        }
    }
}

impl<T: Scalar> JointLimits<T> {
    /// No limits: ±∞ positions, +∞ velocity and effort, zero damping and friction.
    pub fn unbounded() -> Self {
        let inf = T::of(f64::INFINITY);
        Self {
            lower: -inf,
            upper: inf,
            velocity: inf,
            effort: inf,
            damping: T::zero(),
            friction: T::zero(),
        }
    }

    /// Converts the scalar type through `f64`.
    pub fn cast<U: Scalar>(&self) -> JointLimits<U> {
        JointLimits {
            lower: U::of(self.lower.val()),
            upper: U::of(self.upper.val()),
            velocity: U::of(self.velocity.val()),
            effort: U::of(self.effort.val()),
            damping: U::of(self.damping.val()),
            friction: U::of(self.friction.val()),
        }
    }
}

impl<T: Scalar> Shape<T> {
    /// Converts the scalar type through `f64`.
    pub fn cast<U: Scalar>(&self) -> Shape<U> {
        let c = |x: T| U::of(x.val());
        match self {
            Shape::Sphere { radius } => Shape::Sphere { radius: c(*radius) },
            Shape::Cuboid { half_extents } => Shape::Cuboid {
                half_extents: cast_v3(half_extents),
            },
            Shape::Cylinder { radius, length } => Shape::Cylinder {
                radius: c(*radius),
                length: c(*length),
            },
            Shape::Capsule { radius, length } => Shape::Capsule {
                radius: c(*radius),
                length: c(*length),
            },
            Shape::ConvexHull { path, points } => Shape::ConvexHull {
                path: path.clone(),
                points: points.iter().map(cast_v3).collect(),
            },
            Shape::Mesh { path, scale } => Shape::Mesh {
                path: path.clone(),
                scale: cast_v3(scale),
            },
        }
    }
}

impl<T: Scalar> Collision<T> {
    /// Converts the scalar type through `f64`.
    pub fn cast<U: Scalar>(&self) -> Collision<U> {
        Collision {
            link: self.link.clone(),
            shape: self.shape.cast(),
            body_from_shape: self.body_from_shape.cast(),
        }
    }
}

impl<T: Scalar> Frame<T> {
    /// Converts the scalar type through `f64`.
    pub fn cast<U: Scalar>(&self) -> Frame<U> {
        Frame {
            name: self.name.clone(),
            body: self.body,
            body_from_frame: self.body_from_frame.cast(),
        }
    }
}

impl<T: Scalar> Body<T> {
    /// Converts the scalar type through `f64`.
    pub fn cast<U: Scalar>(&self) -> Body<U> {
        Body {
            name: self.name.clone(),
            parent: self.parent,
            joint_name: self.joint_name.clone(),
            joint: self.joint.cast(),
            parent_from_joint: self.parent_from_joint.cast(),
            inertia: self.inertia.cast(),
            idx_q: self.idx_q,
            idx_v: self.idx_v,
            limits: self.limits.cast(),
            collisions: self.collisions.iter().map(Collision::cast).collect(),
        }
    }
}

impl<T: Scalar> Model<T> {
    /// Converts every number to another scalar type through `f64` (`U::of(x.val())`).
    pub fn cast<U: Scalar>(&self) -> Model<U> {
        Model {
            name: self.name.clone(),
            base: self.base,
            bodies: self.bodies.iter().map(Body::cast).collect(),
            frames: self.frames.iter().map(Frame::cast).collect(),
            joint_names: self.joint_names.clone(),
            nq: self.nq,
            nv: self.nv,
            gravity: cast_v3(&self.gravity),
        }
    }

    /// Number of bodies (root included).
    #[inline]
    pub fn nbodies(&self) -> usize {
        self.bodies.len()
    }

    /// Sum of all body masses (kg), merged fixed links included.
    pub fn total_mass(&self) -> T {
        self.bodies
            .iter()
            .fold(T::zero(), |m, b| m + b.inertia.mass)
    }

    /// Index of the body whose (movable) URDF link is `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Index in `frames` of the URDF link `name` (any link, merged or not).
    pub fn frame_index(&self, name: &str) -> Option<usize> {
        self.frames.iter().position(|f| f.name == name)
    }

    /// Index of the body carried by the URDF joint `joint_name` (`"root"` gives body 0).
    pub fn joint_index(&self, joint_name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.joint_name == joint_name)
    }

    /// The same model with another gravity vector (world frame, m/s²).
    pub fn with_gravity(mut self, g: Vector3<T>) -> Self {
        self.gravity = g;
        self
    }
}

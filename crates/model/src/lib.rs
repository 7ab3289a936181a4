//! Lunar Leap pipeline stage 1: URDF → immutable, scalar-generic [`Model`].
//!
//! The Model/Data split follows Pinocchio: a `Model` never changes after loading; the
//! dynamics crate's `Data` owns every buffer the algorithms write.

pub mod model;
pub mod scalar;

pub use model::{
    BaseKind, Body, Collision, Frame, Inertia, JointLimits, JointType, LUNAR_GRAVITY, Model,
    Placement, Shape,
};
pub use scalar::Scalar;

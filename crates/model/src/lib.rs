//! Lunar Leap pipeline stage 1: URDF → immutable, scalar-generic [`Model`].
//!
//! The Model/Data split follows Pinocchio: a `Model` never changes after loading; the
//! dynamics crate's `Data` owns every buffer the algorithms write.
//!
//! Load with [`Model::from_urdf_file`] / [`Model::from_urdf_str`] (see [`urdf`] for the URDF
//! conventions and the choices made for missing values); build test trees with
//! [`random_tree_urdf`].

pub mod error;
pub mod mesh;
pub mod model;
pub mod mutate;
pub mod physical;
pub mod pivot;
pub mod random;
pub mod scalar;
pub mod urdf;
pub mod visual;

pub use error::{ModelError, ModelWarning};
pub use model::{
    BaseKind, Body, Collision, Frame, Inertia, JointLimits, JointType, LUNAR_GRAVITY, Model,
    Placement, Shape, rpy_to_rotation,
};
pub use mutate::{MutationKind, UrdfMutation, mutate_urdf, mutate_urdf_with};
pub use physical::{INERTIA_TOLERANCE, InertiaPolicy};
pub use random::{RandomTreeOptions, random_tree_urdf};
pub use scalar::Scalar;
pub use urdf::{LoadOptions, Loaded, MAX_MAGNITUDE, MAX_NAMED};
pub use visual::Visual;

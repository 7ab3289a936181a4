//! Lunar Leap pipeline stage 2: rigid-body dynamics on a [`lunar_model::Model`].
//!
//! Pinocchio-style Model/Data split: the immutable `Model<T>` describes the tree, a
//! [`Data<T>`] owns every buffer, and each algorithm is a free function
//! `alg(&model, &mut data, q, v, ...)` that never allocates. Analytic derivatives of RNEA
//! and ABA keep their buffers in a [`DerivativesData<T>`]. Algorithms follow Featherstone,
//! *Rigid Body Dynamics Algorithms* (RBDA, 2008); each cites its table/equation.
//!
//! Conventions (Pinocchio): floating base `q = [x y z qx qy qz qw, joints]`,
//! `v = [linear, angular (base frame), joint rates]`; spatial vectors are `[angular; linear]`
//! (see [`spatial`]). Generic over `T: Scalar` (f64, Dual64, DualSVec64<N>, Dual2_64).
//!
//! Arguments are checked in release builds too: every public algorithm returns
//! `Result<_, DynamicsError>` and refuses, before writing anything, a slice whose length does not
//! fit the model (naming it: `q`, `v`, `a`, `tau`, `fext`, `q_out`, ...), a frame index out of
//! range, an output of the wrong shape, or a `Data` built for another model. The checks are O(1)
//! (a few length comparisons). Values (NaN, non-unit quaternions) are checked by
//! [`check_state`], O(n), for user input at the boundary.

pub mod aba;
pub mod aba_derivatives;
pub mod centroidal;
pub mod check;
pub mod configuration;
pub mod crba;
pub mod data;
pub mod derivatives_data;
pub mod energy;
pub mod error;
pub mod jacobian;
pub mod joint;
pub mod kinematics;
pub mod rnea;
pub mod rnea_derivatives;
pub mod spatial;

pub use aba::aba;
pub use aba_derivatives::aba_derivatives;
pub use centroidal::{Centroidal, centroidal_momentum};
pub use check::{StateError, check_state};
pub use configuration::{difference, integrate, neutral, random_configuration};
pub use crba::crba;
pub use data::Data;
pub use derivatives_data::DerivativesData;
pub use energy::{kinetic_energy, potential_energy};
pub use error::DynamicsError;
pub use jacobian::frame_jacobian;
pub use kinematics::{
    forward_kinematics, forward_kinematics_placements, frame_placement, frame_velocity,
};
pub use rnea::{gravity_torques, nonlinear_effects, rnea};
pub use rnea_derivatives::rnea_derivatives;
pub use spatial::{ArticulatedInertia, Force, Motion, PlacementExt, SpatialInertia};

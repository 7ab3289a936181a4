//! Lunar Leap pipeline stage 3: the simulated world.
//!
//! - [`SimSettings`]: gravity (presets or any value), time step, integrator, contact, PD,
//!   terrain; serde/TOML, `validate()`.
//! - [`terrain`]: ground half-space, boxes (the platform), optional heightfield; parry3d-f64
//!   picks the touched feature, the contact geometry is computed in the generic scalar.
//! - [`contact`]: Hunt–Crossley normal force and regularised Coulomb friction; foot sensors.
//! - [`actuation`]: clipped PD, soft joint limits, joint damping/friction.
//! - [`World`]: allocation-free, transactional `step`, generic over [`lunar_model::Scalar`]
//!   (a `Dual64` rollout differentiates through contact).
//! - [`StepDerivatives`]: `World::step_derivatives`, the step Jacobians `∂x⁺/∂x`, `∂x⁺/∂u`
//!   in tangent coordinates, through contact, for both integrators.
//! - [`drop_protocol`]: the drop experiment with the reference CSV columns.

pub mod actuation;
pub mod contact;
pub mod error;
pub mod protocol;
pub mod settings;
pub mod step_derivatives;
pub mod terrain;
pub mod world;

pub use actuation::Actuation;
pub use contact::{Contact, ContactForce, FootState, contact_force};
pub use error::SimError;
pub use protocol::{
    DropLog, DropOptions, DropRow, drop_protocol, drop_world, leg_pose_target, quat_to_rpy,
    write_drop_csv,
};
pub use settings::{
    ActuationSettings, BoxSpec, ContactSettings, Gravity, GravityPreset, HeightfieldSpec,
    Integrator, JointGains, SimSettings, TerrainSettings,
};
pub use step_derivatives::StepDerivatives;
pub use terrain::{Feature, Hit, Terrain};
pub use world::{Energy, Primitive, StepInfo, World};

//! Lunar Leap: optimised MPTG priors.
//!
//! The paper (3M-DRL, "Lunar Leap Robot", J. Aerospace Eng. 37(6), 2024) hand-picks its six
//! main points. This crate refines them: an open-loop objective `J(θ)` over K MPTG jump
//! cycles ([`Objective`], eqs. (1)–(5) in [`objective`]), its exact gradient by one rollout in
//! `DualSVec64<N>` through the whole simulation, contact included ([`Objective::gradient`]),
//! and sequential convex programming with Clarabel QPs in a trust region ([`scp::optimize`]).
//!
//! - [`params`]: θ (6 times, or 18 = times, x, z) and [`GenericMptg`], the scalar-generic
//!   prior built from `lunar_mptg`'s generic spline and IK;
//! - [`settings`]: [`ObjectiveSettings`], [`ScpSettings`], the TOML [`OptimizeConfig`];
//! - [`scenario`]: the seeded scenario set of the robust (expected) objective;
//! - [`adjoint`]: the same gradient by a backward pass over the stored trajectory
//!   ([`Objective::gradient_adjoint`]), its cost independent of the number of parameters;
//! - [`metrics`]: per-cycle apex, distance and falls of an `f64` trace.

pub mod adjoint;
pub mod error;
pub mod gradient_mode;
pub mod metrics;
pub mod objective;
pub mod params;
pub mod scenario;
pub mod scp;
pub mod settings;

pub use error::OptError;
pub use gradient_mode::GradientMode;
pub use metrics::{CycleMetrics, OpenLoopMetrics};
pub use objective::{Evaluation, GRADIENT_CHUNK, Objective, Terms, TraceRow};
pub use params::{GenericMptg, ParamSet};
pub use scenario::{Scenario, scenarios};
pub use scp::{IterationLog, QpSolution, ScpResult, StepQp, Termination, optimize};
pub use settings::{
    ClearanceSettings, ObjectiveSettings, OptimizeConfig, RobustSettings, RolloutSettings,
    ScpSettings, Smoothing, Weights,
};

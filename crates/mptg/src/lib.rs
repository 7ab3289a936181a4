//! Lunar Leap: the main-point trajectory generator (MPTG) of 3M-DRL ("Lunar Leap Robot",
//! J. Aerospace Eng. 37(6), 2024), Algorithm 1, eqs. 9–14.
//!
//! Pipeline: six main points `ftr0 = [(t_i, x_i, z_i)]` of the foot in the thigh-joint frame
//! and a period `T` ([`MainPoints`], TOML in `assets/mptg/`) → a periodic interpolant per
//! coordinate (the paper's C² cubic spline, or a shape-preserving one: [`Interpolant`]) ([`PeriodicSpline`], [`FootSpline`]) → planar two-link IK ([`LegGeometry`]) →
//! the cyclic joint-target prior `a_MPTG(t)` for the 12 A1 joints ([`Mptg::joint_targets`]),
//! to which the SAC policy adds its residual.
//!
//! Splines and IK are generic over [`Scalar`](lunar_model::Scalar), so num-dual numbers give
//! exact derivatives of the joint targets w.r.t. the main points (times and coordinates).
//!
//! ```
//! use lunar_mptg::{LegGeometry, MainPoints, Mptg};
//! let mptg = Mptg::new(MainPoints::default_a1(), LegGeometry::a1()).unwrap();
//! let q = mptg.joint_targets(0.0); // FR, FL, RR, RL × (hip, thigh, knee)
//! assert_eq!(q[0], -0.1433); // the default's hips splayed outward (FR: right, so −)
//! assert!((q[1] - 0.9).abs() < 0.05 && (q[2] + 1.8).abs() < 0.05);
//! ```

pub mod clock;
pub mod error;
pub mod ik;
pub mod mptg;
pub mod points;
pub mod spline;

pub use clock::{ClockMode, PRE_LANDING_POINT, PriorClock};
pub use error::{Culprit, LegJoint, MptgError};
pub use ik::{LegGeometry, REACH_MARGIN};
pub use mptg::{LEGS, Mptg, N_JOINTS, Sample, hip_target};
pub use points::{
    MAX_PERIOD, MIN_VALIDATION_SAMPLES, MainPoint, MainPoints, N_MAIN_POINTS, VALIDATION_DT,
};
pub use spline::{FootSpline, Interpolant, PeriodicSpline, SplinePoint};

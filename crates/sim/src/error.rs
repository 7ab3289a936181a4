//! Errors of the simulation layer.

use lunar_model::Scalar;

/// Why a setting was rejected, a world could not be built or a step failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// A [`SimSettings`](crate::SimSettings) field is out of range; `field` is its TOML path.
    #[error("invalid setting `{field}` = {value}: {reason}")]
    InvalidSetting {
        /// Dotted path of the field, e.g. `contact.stiffness`.
        field: String,
        /// The offending value, formatted.
        value: String,
        /// What is required.
        reason: &'static str,
    },
    /// The settings file is not valid TOML for [`SimSettings`](crate::SimSettings).
    #[error("cannot parse simulation settings: {0}")]
    Parse(String),
    /// A slice or vector had the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    Dimension {
        /// Which argument.
        what: &'static str,
        /// Required length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// A NaN or infinite number in an input or in the computed next state. The world state is
    /// left unchanged.
    #[error("non-finite {what} at index {index} (t = {time} s); state left unchanged")]
    NonFinite {
        /// `"target"`, `"state q"`, `"state v"`, `"next q"`, `"next v"`, ...
        what: &'static str,
        /// Index in that vector.
        index: usize,
        /// Simulation time of the attempted step.
        time: f64,
    },
    /// The implicit integrator's iteration matrix is not positive definite.
    #[error("implicit integrator: iteration matrix not positive definite at t = {time} s")]
    Singular {
        /// Simulation time of the attempted step.
        time: f64,
    },
    /// The model cannot be simulated (e.g. a joint named in the settings does not exist).
    #[error("model: {0}")]
    Model(String),
    /// A dynamics call refused its arguments (a buffer of the world does not fit its model).
    #[error("dynamics: {0}")]
    Dynamics(#[from] lunar_dynamics::DynamicsError),
}

/// Index of the first non-finite entry (by primal value), if any.
pub(crate) fn first_non_finite<T: Scalar>(x: &[T]) -> Option<usize> {
    x.iter().position(|v| !v.val().is_finite())
}

//! Errors of the environments.

use thiserror::Error;

/// Why an environment call was refused (the state is unchanged).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum EnvError {
    /// The action has the wrong number of components.
    #[error("action has {got} components, the task expects {expected}")]
    ActionSize {
        /// act_dim of the task.
        expected: usize,
        /// Length of the action given.
        got: usize,
    },
    /// An action component is NaN or infinite.
    #[error("action[{index}] is not finite ({value})")]
    NonFiniteAction {
        /// Index of the first bad component.
        index: usize,
        /// Its value.
        value: f32,
    },
    /// The observation buffer has the wrong size.
    #[error("observation buffer has {got} slots, the task writes {expected}")]
    ObsSize {
        /// obs_dim of the task.
        expected: usize,
        /// Length of the buffer given.
        got: usize,
    },
    /// A task setting is out of range; `key` is its TOML path (e.g. `control_dt`).
    #[error("invalid setting `{key}` = {value}: {reason}")]
    Setting {
        /// Dotted TOML path of the field.
        key: String,
        /// The offending value, formatted.
        value: String,
        /// What is required.
        reason: String,
    },
    /// A settings file could not be read or parsed; `origin` names the file.
    #[error("cannot read task settings {origin}: {message}")]
    Parse {
        /// File name (or `<string>`).
        origin: String,
        /// The reader's or parser's message.
        message: String,
    },
    /// The simulator refused a setting or a step (its message, with the simulation time).
    #[error("simulation: {0}")]
    Sim(String),
    /// The main points were rejected (the MPTG error names the point or sample).
    #[error("main points: {0}")]
    Mptg(String),
    /// `step` was called before `reset`, or after a simulation failure without a new `reset`.
    #[error("step without a valid episode: call reset first")]
    NeedsReset,
    /// Anything task-specific (simulation failure, bad configuration), with its reason.
    #[error("{0}")]
    Task(String),
}

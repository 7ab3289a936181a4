//! Errors of the learner.

use thiserror::Error;

/// Why a learner call failed. Every variant names what was wrong; a failing call overwrites
/// nothing on disk.
#[derive(Debug, Error)]
pub enum RlError {
    /// A configuration value is out of range; `field` is its TOML path (e.g. `sac.gamma`).
    #[error("invalid config value `{field}`: {reason}")]
    Config {
        /// TOML path of the field.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// The configuration file could not be parsed.
    #[error("cannot parse config: {0}")]
    ConfigParse(String),
    /// A size does not match (observation/action of a task vs. the networks or checkpoint).
    #[error("{what} size mismatch for task {task}: expected {expected}, got {got}")]
    DimMismatch {
        /// Which size (`observation`, `action`).
        what: &'static str,
        /// Task index.
        task: usize,
        /// Size the learner expects.
        expected: usize,
        /// Size given.
        got: usize,
    },
    /// No checkpoint where one was needed.
    #[error("no checkpoint at {0}")]
    MissingCheckpoint(String),
    /// The checkpoint exists but cannot be trusted (bad magic, checksum, truncated, ...).
    #[error("corrupt checkpoint {path}: {reason}")]
    CorruptCheckpoint {
        /// File path.
        path: String,
        /// What failed.
        reason: String,
    },
    /// A policy file (`policy.safetensors`) that cannot be written or trusted; `culprit` is the
    /// tensor or metadata key at fault (e.g. `task0.2.weight`, `obs_dim`).
    #[error("policy file {path}: `{culprit}`: {reason}")]
    PolicyFile {
        /// File path.
        path: String,
        /// Tensor name or metadata key at fault.
        culprit: String,
        /// What is wrong with it.
        reason: String,
    },
    /// The run directory already holds a run and `resume` was not asked for.
    #[error("{0} already holds a run (checkpoint.bin); pass resume or choose another directory")]
    RunExists(String),
    /// Resuming with a configuration that differs from the checkpoint's.
    #[error(
        "config field `{field}` differs from the checkpoint's ({checkpoint} there, {given} given)"
    )]
    ResumeConfigMismatch {
        /// Field name.
        field: String,
        /// Value in the checkpoint.
        checkpoint: String,
        /// Value given.
        given: String,
    },
    /// The environment failed.
    #[error("environment: {0}")]
    Env(#[from] lunar_env::EnvError),
    /// The environment did not reproduce the recorded episode on resume.
    #[error("environment is not deterministic: {0}")]
    NonDeterministicEnv(String),
    /// A training log row that does not parse.
    #[error("training log {path}, line {line}: {reason}")]
    Log {
        /// The log.
        path: String,
        /// 1-based line.
        line: u64,
        /// What is wrong.
        reason: String,
    },
    /// File-system failure.
    #[error("{path}: {source}")]
    Io {
        /// Path involved.
        path: String,
        /// Underlying error.
        source: std::io::Error,
    },
}

impl RlError {
    /// Build a [`RlError::Config`].
    pub fn config(field: impl Into<String>, reason: impl Into<String>) -> Self {
        RlError::Config {
            field: field.into(),
            reason: reason.into(),
        }
    }

    pub(crate) fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        RlError::Io {
            path: path.display().to_string(),
            source,
        }
    }
}

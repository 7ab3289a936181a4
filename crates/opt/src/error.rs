//! Errors of the prior optimiser ([`OptError`]); every message names its culprit.

use lunar_mptg::MptgError;
use lunar_sim::SimError;

/// Why an objective evaluation or an optimisation could not proceed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OptError {
    /// A settings field is out of range; `field` is its TOML path (e.g. `scp.min_gap`).
    #[error("invalid setting `{field}` = {value}: {reason}")]
    Setting {
        /// TOML path of the field.
        field: &'static str,
        /// The rejected value, as text.
        value: String,
        /// What is required.
        reason: String,
    },
    /// The settings admit no feasible main-point timing (checked before any solve).
    #[error("infeasible settings: {0}")]
    Infeasible(String),
    /// The starting main points violate a linear constraint of the SCP.
    #[error("starting main points violate `{constraint}`: {detail}")]
    InfeasibleStart {
        /// The constraint's name.
        constraint: String,
        /// Values involved.
        detail: String,
    },
    /// A parameter vector of the wrong length.
    #[error("parameter vector has {got} entries, the parameterisation `{param}` needs {expected}")]
    ParamCount {
        /// Parameterisation name.
        param: &'static str,
        /// Required length.
        expected: usize,
        /// Found length.
        got: usize,
    },
    /// The main points (or a trial of the optimiser) were rejected by the MPTG.
    #[error("main points rejected by the MPTG: {0}")]
    Mptg(#[from] MptgError),
    /// The simulator failed during a rollout.
    #[error("simulation failed at t = {time:.4} s of the rollout: {source}")]
    Sim {
        /// Rollout time (s).
        time: f64,
        /// The simulator's error.
        #[source]
        source: SimError,
    },
    /// The simulator rejected the world set-up.
    #[error("cannot build the simulated world: {0}")]
    World(#[source] SimError),
    /// The model lacks what the objective needs.
    #[error("model: {0}")]
    Model(String),
    /// A settings file could not be read or parsed.
    #[error("settings file {origin}: {message}")]
    Toml {
        /// File name or `<string>`.
        origin: String,
        /// What went wrong.
        message: String,
    },
    /// Clarabel could not set up the subproblem.
    #[error("iteration {iteration}: Clarabel set-up failed: {message}")]
    SolverSetup {
        /// SCP iteration (1-based).
        iteration: usize,
        /// Clarabel's message.
        message: String,
    },
}

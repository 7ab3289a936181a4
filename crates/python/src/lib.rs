//! `lunar_leap._lunar_leap`: the Python extension module (pyo3, numpy; abi3, CPython ≥ 3.10).
//!
//! Thin bindings: environments come from `lunar_tasks` (the CLI's code path), batches from
//! `lunar_env::VecEnv`, dynamics from `lunar_dynamics`, policies from `lunar_rl`. The Python
//! package `lunar_leap` (crates/python/python) wraps these in Gymnasium and SB3 interfaces.

pub mod dynamics;
pub mod env;
pub mod policy;

use pyo3::prelude::*;

/// The reset seed of episode `episode` of environment `env` in a `VecEnv` seeded with `seed`.
#[pyfunction]
fn episode_seed(seed: u64, env: usize, episode: u64) -> u64 {
    lunar_env::episode_seed(seed, env, episode)
}

/// The extension module.
#[pymodule]
fn _lunar_leap(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<env::Env>()?;
    m.add_class::<env::VecEnv>()?;
    m.add_class::<dynamics::Model>()?;
    m.add_class::<policy::Policy>()?;
    m.add_function(wrap_pyfunction!(episode_seed, m)?)?;
    m.add_function(wrap_pyfunction!(env::rust_steps_per_second, m)?)?;
    m.add("DEFAULT_CONFIG", lunar_tasks::DEFAULT_CONFIG)?;
    Ok(())
}

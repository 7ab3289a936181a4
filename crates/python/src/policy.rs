//! `Policy`: a trained run's policies (`lunar_rl::load_policy`, as `lunar-leap eval` loads them).

use std::path::Path;

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

use crate::env::value_error;

/// The policies of a run directory, or of a policy file (one per task, SAC or PPO).
#[pyclass(module = "lunar_leap._lunar_leap", unsendable)]
#[derive(Debug)]
pub struct Policy {
    policy: lunar_rl::Policy,
    config: String,
}

#[pymethods]
impl Policy {
    /// `Policy(path, best=False)`: a run directory (its checkpoint or `policy.safetensors`,
    /// or `policy_best.safetensors` with `best`) or a `.safetensors` policy file.
    #[new]
    #[pyo3(signature = (path, best=false))]
    fn new(path: &str, best: bool) -> PyResult<Self> {
        let p = Path::new(path);
        let policy = if p.is_dir() && best {
            lunar_rl::load_policy_from(&p.join("policy_best.safetensors"))
        } else if p.is_dir() {
            lunar_rl::load_policy(p)
        } else {
            lunar_rl::load_policy_from(p)
        }
        .map_err(|e| value_error(anyhow::anyhow!("{path}: {e}")))?;
        let config = policy.config.to_toml();
        Ok(Self { policy, config })
    }

    /// Number of tasks (one policy each; `both`: plane then platform).
    #[getter]
    fn num_tasks(&self) -> usize {
        self.policy.num_tasks()
    }
    /// Observation size.
    #[getter]
    fn obs_dim(&self) -> usize {
        self.policy.obs_dim()
    }
    /// Action size.
    #[getter]
    fn act_dim(&self) -> usize {
        self.policy.act_dim()
    }
    /// Environment steps the policy trained for.
    #[getter]
    fn trained_steps(&self) -> u64 {
        self.policy.trained_steps
    }
    /// The run's TrainConfig as TOML text.
    #[getter]
    fn config(&self) -> &str {
        &self.config
    }

    /// The action of task `task`'s policy for `obs` (float32): the mean action (as `eval`) when
    /// `deterministic`, else a sample bounded in [−1, 1] as the learner samples.
    #[pyo3(signature = (obs, task=0, deterministic=true))]
    fn act<'py>(
        &mut self,
        py: Python<'py>,
        obs: PyReadonlyArray1<'py, f32>,
        task: usize,
        deterministic: bool,
    ) -> PyResult<Bound<'py, PyArray1<f32>>> {
        let obs = obs.as_slice()?;
        let n = self.policy.num_tasks();
        if task >= n {
            return Err(value_error(anyhow::anyhow!(
                "invalid argument `task`: {task} (the policy has {n} tasks)"
            )));
        }
        if obs.len() != self.policy.obs_dim() {
            return Err(value_error(anyhow::anyhow!(
                "invalid argument `obs`: {} values (the policy takes {})",
                obs.len(),
                self.policy.obs_dim()
            )));
        }
        let mut action = vec![0.0; self.policy.act_dim()];
        if deterministic {
            self.policy.act(task, obs, &mut action);
        } else {
            self.policy.act_sampled(task, obs, &mut action);
        }
        Ok(PyArray1::from_vec(py, action))
    }

    /// Restart the generator of sampled actions from `seed`.
    fn seed(&mut self, seed: u64) {
        self.policy.seed(seed);
    }
}

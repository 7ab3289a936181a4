//! `Env` and `VecEnv`: one environment, and N stepped in parallel, of a training config's task,
//! built by `lunar_tasks` exactly as `lunar-leap train` / `eval` build them.

use std::path::Path;

use lunar_env::{AutoresetMode, JumpEnv, Task, time_for_jumps};
use lunar_rl::TrainConfig;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Errors of the Rust side as Python `ValueError`s, the full cause chain in the message.
pub(crate) fn value_error(e: impl Into<anyhow::Error>) -> PyErr {
    PyValueError::new_err(format!("{:#}", e.into()))
}

/// The config of a Python environment: `config` (TrainConfig TOML: `task`, `main_points`,
/// `[env]`, ...) with its task set to `task`, validated as `lunar-leap train` validates it.
fn config_for(config: &str, task: &str) -> anyhow::Result<TrainConfig> {
    let mut cfg = TrainConfig::from_toml_str(config)?;
    cfg.task = task.to_string();
    cfg.validate()?;
    Ok(cfg)
}

/// One environment of `task` (`pendulum`, `plane`, `platform`): the training environment of
/// `lunar_tasks::factory`. `run`: a run directory whose main-point copies take precedence (as
/// in eval).
fn make_env(
    config: &str,
    task: &str,
    run: Option<&str>,
) -> anyhow::Result<Box<dyn lunar_env::Env>> {
    let cfg = config_for(config, task)?;
    Ok(lunar_tasks::factory(&cfg, run.map(Path::new))?.make(0)?)
}

/// `eval`'s episode of a jump task: settings from `lunar_tasks::jump_settings`, a time limit
/// long enough for `jumps` jumps (`lunar-leap eval --jumps`).
fn make_eval_env(
    config: &str,
    task: &str,
    run: Option<&str>,
    jumps: usize,
) -> anyhow::Result<JumpEnv> {
    let cfg = config_for(config, task)?;
    let jump_task = match task {
        "plane" => Task::Plane,
        "platform" => Task::Platform,
        other => anyhow::bail!("invalid argument `jumps`: the task `{other}` is not a jump task"),
    };
    let mut settings = lunar_tasks::jump_settings(&cfg, jump_task, run.map(Path::new))?;
    let probe = JumpEnv::new(settings.clone())?;
    settings.time_limit = settings
        .time_limit
        .max(time_for_jumps(jumps, probe.mptg().period()));
    Ok(JumpEnv::new(settings)?)
}

/// What an [`Env`] steps: a task's environment, or eval's episode that ends at `jumps` jumps.
enum Inner {
    Task(Box<dyn lunar_env::Env>),
    Eval(Box<JumpEnv>, usize),
}

impl Inner {
    fn env(&mut self) -> &mut dyn lunar_env::Env {
        match self {
            Inner::Task(e) => e.as_mut(),
            Inner::Eval(e, _) => e.as_mut(),
        }
    }
    fn get(&self) -> &dyn lunar_env::Env {
        match self {
            Inner::Task(e) => e.as_ref(),
            Inner::Eval(e, _) => e.as_ref(),
        }
    }
}

/// A Lunar Leap environment (`reset`, `step` on numpy float32 arrays).
#[pyclass(module = "lunar_leap._lunar_leap", unsendable)]
pub struct Env {
    inner: Inner,
    obs: Vec<f32>,
}

impl std::fmt::Debug for Env {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Env({})", self.inner.get().name())
    }
}

#[pymethods]
impl Env {
    /// `Env(config, task, run=None, jumps=None)`: `config` is TrainConfig TOML text; with
    /// `jumps`, eval's episode: long enough for that many jumps, truncated at the last.
    #[new]
    #[pyo3(signature = (config, task, run=None, jumps=None))]
    fn new(config: &str, task: &str, run: Option<&str>, jumps: Option<usize>) -> PyResult<Self> {
        let inner = match jumps {
            None => Inner::Task(make_env(config, task, run).map_err(value_error)?),
            Some(n) => Inner::Eval(
                Box::new(make_eval_env(config, task, run, n).map_err(value_error)?),
                n,
            ),
        };
        let obs = vec![0.0; inner.get().obs_dim()];
        Ok(Self { inner, obs })
    }

    /// Task name.
    #[getter]
    fn name(&self) -> &'static str {
        self.inner.get().name()
    }
    /// Observation size.
    #[getter]
    fn obs_dim(&self) -> usize {
        self.inner.get().obs_dim()
    }
    /// Action size (each component in [−1, 1]).
    #[getter]
    fn act_dim(&self) -> usize {
        self.inner.get().act_dim()
    }

    /// Start an episode from `seed`; the first observation (float32, obs_dim).
    fn reset<'py>(&mut self, py: Python<'py>, seed: u64) -> PyResult<Bound<'py, PyArray1<f32>>> {
        self.inner
            .env()
            .reset(seed, &mut self.obs)
            .map_err(value_error)?;
        Ok(PyArray1::from_slice(py, &self.obs))
    }

    /// One control step: `(obs, reward, terminated, truncated)` with Python float and bools
    /// (eval's episode: truncated once its jumps are done, as `eval` stops it).
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: PyReadonlyArray1<'py, f32>,
    ) -> PyResult<(Bound<'py, PyArray1<f32>>, f64, bool, bool)> {
        let tr = self
            .inner
            .env()
            .step(action.as_slice()?, &mut self.obs)
            .map_err(value_error)?;
        let jumps_done = match &self.inner {
            Inner::Eval(e, n) => e.tracker().jumps().len() >= *n,
            Inner::Task(_) => false,
        };
        Ok((
            PyArray1::from_slice(py, &self.obs),
            tr.reward,
            tr.terminated,
            tr.truncated || (jumps_done && !tr.terminated),
        ))
    }

    /// The last step's named diagnostics (stage, reward terms, ...).
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in self.inner.get().info() {
            d.set_item(*k, *v)?;
        }
        Ok(d)
    }
}

/// N environments of one task stepped in parallel by `lunar_env::VecEnv`, with the GIL
/// released while they step. Autoreset `SameStep` (where an episode ends, `obs` is the next
/// episode's first observation and `final_obs` the one that ended it) or `NextStep` (the next
/// step resets it, reward 0 and flags false; `lunar_env::AutoresetMode`).
#[pyclass(module = "lunar_leap._lunar_leap", unsendable)]
#[derive(Debug)]
pub struct VecEnv {
    envs: lunar_env::VecEnv,
    config: String,
    task: String,
    run: Option<String>,
    mode: AutoresetMode,
}

impl VecEnv {
    fn batch(
        config: &str,
        task: &str,
        run: Option<&str>,
        num_envs: usize,
        seed: u64,
        mode: AutoresetMode,
    ) -> anyhow::Result<lunar_env::VecEnv> {
        if num_envs == 0 {
            anyhow::bail!("invalid argument `num_envs`: 0 (at least one environment)");
        }
        let envs = (0..num_envs)
            .map(|_| make_env(config, task, run))
            .collect::<anyhow::Result<Vec<_>>>()?;
        Ok(lunar_env::VecEnv::new(envs, seed)?.with_autoreset_mode(mode))
    }
}

#[pymethods]
impl VecEnv {
    /// `VecEnv(config, task, num_envs, seed=0, run=None, autoreset_mode="SameStep")`
    /// (`autoreset_mode`: Gymnasium's `SameStep` or `NextStep`).
    #[new]
    #[pyo3(signature = (config, task, num_envs, seed=0, run=None, autoreset_mode="SameStep"))]
    fn new(
        config: &str,
        task: &str,
        num_envs: usize,
        seed: u64,
        run: Option<&str>,
        autoreset_mode: &str,
    ) -> PyResult<Self> {
        let mode: AutoresetMode = autoreset_mode.parse().map_err(value_error)?;
        let envs = Self::batch(config, task, run, num_envs, seed, mode).map_err(value_error)?;
        Ok(Self {
            envs,
            config: config.to_string(),
            task: task.to_string(),
            run: run.map(str::to_string),
            mode,
        })
    }

    /// Autoreset mode, Gymnasium's name (`SameStep`, `NextStep`).
    #[getter]
    fn autoreset_mode(&self) -> &'static str {
        self.mode.name()
    }

    /// Number of environments N.
    #[getter]
    fn num_envs(&self) -> usize {
        self.envs.num_envs()
    }
    /// Observation size of one environment.
    #[getter]
    fn obs_dim(&self) -> usize {
        self.envs.obs_dim()
    }
    /// Action size of one environment.
    #[getter]
    fn act_dim(&self) -> usize {
        self.envs.act_dim()
    }
    /// Task name.
    #[getter]
    fn name(&self) -> &'static str {
        self.envs.name()
    }

    /// Reset every environment: with `seed`, a fresh batch whose episode `e` of environment
    /// `i` starts from `episode_seed(seed, i, e)`; without, each starts its next episode.
    /// Returns the observations (float32, N × obs_dim).
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        if let Some(s) = seed {
            let n = self.envs.num_envs();
            let run = self.run.as_deref();
            self.envs =
                Self::batch(&self.config, &self.task, run, n, s, self.mode).map_err(value_error)?;
        }
        let envs = &mut self.envs;
        py.detach(|| envs.reset()).map_err(value_error)?;
        self.matrix(py, self.envs.obs())
    }

    /// Step every environment with `actions` (float32, N × act_dim), the GIL released:
    /// `(obs, rewards, terminated, truncated, final_obs)` (N × obs_dim, N, N, N, N × obs_dim).
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: PyReadonlyArray2<'py, f32>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f32>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray2<f32>>,
    )> {
        let a = actions.as_slice()?;
        let envs = &mut self.envs;
        py.detach(|| envs.step(a)).map_err(value_error)?;
        let e = &self.envs;
        Ok((
            self.matrix(py, e.obs())?,
            PyArray1::from_slice(py, e.rewards()),
            PyArray1::from_slice(py, e.terminated()),
            PyArray1::from_slice(py, e.truncated()),
            self.matrix(py, e.final_obs())?,
        ))
    }

    /// Return and length of the episodes that ended at the last step (0 where none did).
    fn ended<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<u64>>) {
        let n = self.envs.num_envs();
        let done = |i| self.envs.done(i);
        let ret: Vec<f64> = (0..n)
            .map(|i| {
                if done(i) {
                    self.envs.ended_return(i)
                } else {
                    0.0
                }
            })
            .collect();
        let len: Vec<u64> = (0..n)
            .map(|i| {
                if done(i) {
                    self.envs.ended_length(i)
                } else {
                    0
                }
            })
            .collect();
        (PyArray1::from_vec(py, ret), PyArray1::from_vec(py, len))
    }
}

impl VecEnv {
    /// An environment-major buffer as an N × obs_dim array.
    fn matrix<'py>(&self, py: Python<'py>, buf: &[f32]) -> PyResult<Bound<'py, PyArray2<f32>>> {
        PyArray1::from_slice(py, buf).reshape([self.envs.num_envs(), self.envs.obs_dim()])
    }
}

/// Control steps per second of `task` stepped from Rust alone with zero actions, the
/// reference of the Python overhead benchmark: one environment (`num_envs` 1, no VecEnv) or a
/// `VecEnv` of `num_envs` (environment steps: rounds × N). Episodes restart as they end.
#[pyfunction]
#[pyo3(signature = (config, task, num_envs, steps))]
pub fn rust_steps_per_second(
    py: Python<'_>,
    config: &str,
    task: &str,
    num_envs: usize,
    steps: usize,
) -> PyResult<f64> {
    let run = || -> anyhow::Result<f64> {
        if num_envs == 1 {
            let mut env = make_env(config, task, None)?;
            let mut obs = vec![0.0; env.obs_dim()];
            let zero = vec![0.0; env.act_dim()];
            env.reset(0, &mut obs)?;
            let t = std::time::Instant::now();
            for k in 0..steps {
                let tr = env.step(&zero, &mut obs)?;
                if tr.terminated || tr.truncated {
                    env.reset(k as u64 + 1, &mut obs)?;
                }
            }
            return Ok(steps as f64 / t.elapsed().as_secs_f64());
        }
        let mut envs = VecEnv::batch(config, task, None, num_envs, 0, AutoresetMode::SameStep)?;
        let zero = vec![0.0; num_envs * envs.act_dim()];
        envs.reset()?;
        let t = std::time::Instant::now();
        for _ in 0..steps {
            envs.step(&zero)?;
        }
        Ok((steps * num_envs) as f64 / t.elapsed().as_secs_f64())
    };
    py.detach(run).map_err(value_error)
}

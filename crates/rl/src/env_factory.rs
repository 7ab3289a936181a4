//! Where a run's environments come from: [`EnvFactory`] (one fresh environment per task),
//! a closure-backed [`FnFactory`], and the Pendulum task set used by the tests.

use lunar_env::{Env, EnvError, Pendulum};

/// Makes the environments of a run, one per task (each call gives a fresh instance).
pub trait EnvFactory {
    /// Number of tasks.
    fn num_tasks(&self) -> usize;
    /// A new environment of task `task` (< num_tasks).
    fn make(&self, task: usize) -> Result<Box<dyn Env>, EnvError>;
    /// A new environment of task `task` for training's evaluations (default: [`Self::make`]'s;
    /// a factory may give them longer episodes, e.g. `TrainConfig::eval_time_limit`).
    fn make_eval(&self, task: usize) -> Result<Box<dyn Env>, EnvError> {
        self.make(task)
    }
}

/// An [`EnvFactory`] from a closure.
pub struct FnFactory<F: Fn(usize) -> Result<Box<dyn Env>, EnvError>> {
    /// Number of tasks.
    pub tasks: usize,
    /// Maker.
    pub make: F,
}

impl<F: Fn(usize) -> Result<Box<dyn Env>, EnvError>> std::fmt::Debug for FnFactory<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FnFactory({} tasks)", self.tasks)
    }
}

impl<F: Fn(usize) -> Result<Box<dyn Env>, EnvError>> EnvFactory for FnFactory<F> {
    fn num_tasks(&self) -> usize {
        self.tasks
    }
    fn make(&self, task: usize) -> Result<Box<dyn Env>, EnvError> {
        (self.make)(task)
    }
}

/// Pendulum tasks, one per gravity (`[10.0]` is plain Pendulum-v1).
#[derive(Debug, Clone)]
pub struct PendulumTasks {
    /// Gravity of each task.
    pub gravities: Vec<f64>,
}

impl PendulumTasks {
    /// Pendulum-v1 alone.
    pub fn single() -> Self {
        Self {
            gravities: vec![10.0],
        }
    }
}

impl EnvFactory for PendulumTasks {
    fn num_tasks(&self) -> usize {
        self.gravities.len()
    }
    fn make(&self, task: usize) -> Result<Box<dyn Env>, EnvError> {
        Ok(Box::new(Pendulum::with_gravity(self.gravities[task])))
    }
}

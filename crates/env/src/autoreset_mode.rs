//! [`AutoresetMode`]: when a [`VecEnv`](crate::VecEnv) restarts an environment whose episode
//! ended (Gymnasium 1.x's `AutoresetMode`, its SAME_STEP and NEXT_STEP).

use std::str::FromStr;

use crate::error::EnvError;

/// When a batch resets an environment whose episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AutoresetMode {
    /// In the step that ends the episode: `obs` is the next episode's first observation and
    /// `final_obs` the one that ended it (our learners', SB3's and Gymnasium's SAME_STEP).
    #[default]
    SameStep,
    /// In the step after: the step that ends the episode returns its final observation in
    /// `obs`; the next step ignores that environment's action, resets it and returns the new
    /// episode's first observation with reward 0, both flags false (Gymnasium's NEXT_STEP).
    NextStep,
}

impl AutoresetMode {
    /// Gymnasium's name of the mode (`gymnasium.vector.AutoresetMode(...).value`).
    pub fn name(self) -> &'static str {
        match self {
            AutoresetMode::SameStep => "SameStep",
            AutoresetMode::NextStep => "NextStep",
        }
    }
}

impl FromStr for AutoresetMode {
    type Err = EnvError;

    /// Gymnasium's value (`SameStep`, `NextStep`) or its snake-case name (`same_step`,
    /// `next_step`); Gymnasium's `Disabled` is refused (a batch always autoresets).
    fn from_str(s: &str) -> Result<Self, EnvError> {
        match s {
            "SameStep" | "same_step" => Ok(AutoresetMode::SameStep),
            "NextStep" | "next_step" => Ok(AutoresetMode::NextStep),
            other => Err(EnvError::Setting {
                key: "autoreset_mode".into(),
                value: format!("{other:?}"),
                reason: "expected \"SameStep\" or \"NextStep\" (a batch always autoresets)".into(),
            }),
        }
    }
}

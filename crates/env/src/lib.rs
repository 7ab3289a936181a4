//! Lunar Leap environments: the [`Env`] trait, Pendulum (the learner's known-answer task)
//! and the jump tasks of 3M-DRL ([`JumpEnv`]: `plane`, `platform`) with their stage machine
//! ([`stage`]), rewards ([`reward`]) and jump metrics ([`metrics`]).

pub mod autoreset_mode;
pub mod env;
pub mod error;
pub mod jump;
pub mod metrics;
pub mod mutate;
pub mod pendulum;
pub mod randomiser;
pub mod reward;
pub mod settings;
pub mod stage;
pub mod stance_scale;
pub mod state;
pub mod trials;
pub mod vec_env;

pub use autoreset_mode::AutoresetMode;
pub use env::{Env, EpisodeStats, InfoEntry, Transition, check_action};
pub use error::EnvError;
pub use jump::{A1_URDF, ACT_DIM, JumpEnv, OBS_DIM};
pub use metrics::{
    JumpMetrics, JumpRecord, JumpSummary, JumpTracker, PlatformCheckpoints, Stats, TrackSample,
};
pub use mutate::{TomlMutation, TomlMutationKind, mutate_toml, mutate_toml_with};
pub use pendulum::Pendulum;
pub use randomiser::{EpisodeDraw, MAX_OBS_DELAY, RandomisationSettings, Randomiser};
pub use reward::{
    GenericReward, GenericWeights, MultistageReward, Reward, RewardContext, RewardKind,
    RewardSettings, StageWeights, TermScales,
};
pub use settings::{ActionMode, JumpSettings, PlatformSettings, ResetSettings, Task, merge_tables};
pub use stage::{Stage, StageChange, StageMachine, StageSample, StageSettings};
pub use stance_scale::StanceScale;
pub use state::{N_FEET, N_JOINTS, RobotState};
pub use trials::{
    CheckpointCounts, Perturbation, TrialOutcome, TrialsReport, acted_episode, noisy_episode,
    run_trials, run_trials_with, time_for_jumps,
};
pub use vec_env::{VecEnv, episode_seed};

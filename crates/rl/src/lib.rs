//! Lunar Leap's learner: our own MLP on faer (f32, hand-written backward, Adam), SAC v1 (the
//! paper's eqs. 1–7) and SAC v2, a preallocated replay ring buffer, multitask experience
//! sharing (the paper's Algorithm 2), training with CSV logs, atomic checkpoints and
//! bit-identical resume, and evaluation.
//!
//! Entry points for the CLI: [`train`], [`evaluate`], [`load_policy`], [`TrainConfig`].
//! All matrix products run on one thread (`faer::Par::Seq`): the second core is left to the
//! environment / another process.

pub mod agent;
pub mod best_policy;
pub mod checkpoint;
pub mod common;
pub mod config;
pub mod env_factory;
pub mod error;
pub mod evaluate;
pub mod nn;
pub mod obs_norm;
pub mod policy_file;
pub mod ppo;
pub mod ppo_policy_file;
pub mod ppo_runner;
pub mod replay;
pub mod rng;
pub mod rollout;
pub mod sac_v1;
pub mod sac_v2;
pub mod train;
pub mod train_log;
pub mod trainer;
pub mod trainer_checkpoint;

pub use agent::Agent;
pub use best_policy::BestPolicy;
pub use config::{Algo, MultitaskConfig, PpoConfig, TrainConfig};
pub use env_factory::{EnvFactory, FnFactory, PendulumTasks};
pub use error::RlError;
pub use evaluate::{
    Actor, EpisodeEnd, EvalEpisode, EvalSummary, Policy, QCheck, StepView, TaskEval, TaskPolicy,
    eval_episode_stats, eval_jump_rows, evaluate, load_policy, load_policy_from, q_check,
    run_episode,
};
pub use policy_file::{
    BEST_POLICY_FILE, POLICY_FILE, PolicyFile, PolicyMeta, load_policy_file,
    load_policy_safetensors, read_policy, write_agents, write_policy,
};
pub use ppo::{Ppo, PpoPolicy};
pub use ppo_runner::{PpoRunner, SNAPSHOT_DIR, snapshot_path, train_ppo};
pub use replay::{Batch, ReplayBuffer};
pub use rng::Rng;
pub use sac_v1::SacV1;
pub use sac_v2::SacV2;
pub use train::{Progress, TrainSummary, train};
pub use trainer::Trainer;

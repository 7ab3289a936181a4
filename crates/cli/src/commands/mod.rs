//! One module per top-level subcommand.

pub mod bench;
pub mod common;
pub mod eval;
pub mod headline;
pub mod headline_report;
pub mod headline_train;
pub mod model;
pub mod mptg;
pub mod optimize;
pub mod render;
pub mod replay;
pub mod reproduce;
pub mod rollout;
pub mod sim;
pub mod train;

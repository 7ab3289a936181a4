//! One module per top-level subcommand.

pub mod common;
pub mod model;
pub mod sim;

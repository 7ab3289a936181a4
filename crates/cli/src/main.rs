//! `lunar-leap`: the command line of the Lunar Leap framework.
//!
//! Every subcommand reports bad input as an error naming the culprit and exits non-zero;
//! nothing here panics on user input.

mod commands;
mod plot;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Lunar Leap: legged robots jumping in low gravity.
#[derive(Debug, Parser)]
#[command(name = "lunar-leap", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Inspect a URDF model and evaluate its dynamics (check us against any engine).
    #[command(subcommand)]
    Model(commands::model::ModelCommand),
    /// Simulate: the reference drop protocol, standing under PD.
    #[command(subcommand)]
    Sim(commands::sim::SimCommand),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Model(cmd) => commands::model::run(cmd),
        Command::Sim(cmd) => commands::sim::run(cmd),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {}", error_chain(&err));
            ExitCode::FAILURE
        }
    }
}

/// The error and its causes, each cause added only if the text so far does not already say it
/// (thiserror messages often embed their source).
fn error_chain(err: &anyhow::Error) -> String {
    let mut msg = err.to_string();
    for cause in err.chain().skip(1) {
        let c = cause.to_string();
        if !msg.contains(&c) {
            msg.push_str(": ");
            msg.push_str(&c);
        }
    }
    msg
}

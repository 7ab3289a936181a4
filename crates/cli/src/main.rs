//! `lunar-leap`: the command line of the Lunar Leap framework.
//!
//! Every subcommand reports bad input as an error naming the culprit and exits non-zero;
//! nothing here panics on user input.

mod commands;
mod plot;
mod render;
mod replay;
mod reward_terms;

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
    /// Refine the MPTG main points by SCP (Clarabel) on exact simulator gradients.
    Optimize(commands::optimize::OptimizeArgs),
    /// Train SAC (the paper's v1, or v2) on a task: CSV logs, atomic checkpoints, --resume.
    Train(commands::train::TrainArgs),
    /// Evaluate a trained run: mean return, jump metrics (Tables 2/3), metrics.json, plots.
    Eval(commands::eval::EvalArgs),
    /// The headline: 3M-DRL's Tables 2 and 3 from the committed policies, next to MPTG alone
    /// and the paper's numbers (`--train`: train the seeds from scratch first).
    Reproduce(commands::reproduce::ReproduceArgs),
    /// MPTG main points: sample the foot path and joint angles (CSV, PNG).
    #[command(subcommand)]
    Mptg(commands::mptg::MptgCommand),
    /// Roll out a policy (the MPTG prior alone) on a jump task: trajectory CSV, metrics.json,
    /// the trunk x–z path (Fig. 7) and joint torques with stage bands (Fig. 8).
    Rollout(commands::rollout::RolloutArgs),
    /// Motion snapshots (Figs. 6, 9, 12, 14): the robot's collision shapes from the side at
    /// chosen moments of one rollout, overlaid on one world-scale strip (PNG).
    Render(commands::render::RenderArgs),
    /// A self-contained 3D replay page (HTML, opens from file://) of one episode: shapes,
    /// terrain, stage, contact forces, a time slider and an optional MPTG ghost.
    Replay(commands::replay::ReplayArgs),
    /// Benchmarks that time us in one run and print the ratios (`throughput`: environment
    /// and training steps per second).
    #[command(subcommand)]
    Bench(commands::bench::BenchCommand),
}

fn main() -> ExitCode {
    // `lunar-leap … | head`: a closed stdout ends the process quietly, as for any Unix tool,
    // instead of a panic in `println!` (Rust ignores SIGPIPE by default).
    sigpipe::reset();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Model(cmd) => commands::model::run(cmd),
        Command::Sim(cmd) => commands::sim::run(cmd),
        Command::Optimize(args) => commands::optimize::run(args),
        Command::Train(args) => commands::train::run(args),
        Command::Eval(args) => commands::eval::run(args),
        Command::Reproduce(args) => commands::reproduce::run(args),
        Command::Mptg(cmd) => commands::mptg::run(cmd),
        Command::Rollout(args) => commands::rollout::run(args),
        Command::Render(args) => commands::render::run(args),
        Command::Replay(args) => commands::replay::run(args),
        Command::Bench(cmd) => commands::bench::run(cmd),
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

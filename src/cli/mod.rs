//! Command-line interface: argument parsing and dispatch. Each subcommand lives in its own
//! module and only turns library results into text, JSON and exit codes.

mod bench;
mod perceive;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "causeway", version, about = "C+ action descriptions on answer-set solving")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Perceive a scene (simulated Kinect frame) or a captured cloud: objects, cells, orientations.
    Perceive(perceive::PerceiveArgs),
    /// Benchmarks.
    #[command(subcommand)]
    Bench(bench::BenchTarget),
}

pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Perceive(args) => perceive::run(args),
        Command::Bench(target) => bench::run(target),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("error: {msg}");
            ExitCode::FAILURE
        }
    }
}

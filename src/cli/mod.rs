//! Command-line interface: argument parsing and dispatch. Each subcommand lives in its own
//! module and only turns library results into text, JSON and exit codes.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "causeway", version, about = "C+ action descriptions on answer-set solving")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {}

pub fn run() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {}
}

//! `intervade`: the command-line tool of intervade (reference: docs/cli.md).

mod args;
mod bench;
mod cli_error;
mod compare;
mod free;
mod input;
mod plot;
mod problem;
mod run;
mod scenario;
mod simulate;
mod table1;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Table1 { json } => table1::run(*json),
        Command::Free { problem, json, figure } => free::run(problem, *json, figure.as_ref()),
        Command::Simulate(a) => simulate::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Bench(a) => bench::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("intervade: error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

//! `dsm`: exact rotordynamics by the dynamic stiffness method, command line.
#![forbid(unsafe_code)]
// Clap turns the argument docs into --help text, where `[m]` is a unit, not a link.
#![allow(rustdoc::broken_intra_doc_links)]

mod cli;
mod plot;
mod ross;

use std::process::ExitCode;

fn main() -> ExitCode {
    match cli::app::run(std::env::args_os(), &mut std::io::stdout().lock()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::error::fail(&e),
    }
}

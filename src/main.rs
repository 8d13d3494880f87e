//! `dsm`: exact rotordynamics by the dynamic stiffness method, command line.
#![forbid(unsafe_code)]

mod cli;
mod plot;
mod ross;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996). SI units,
/// speeds in rad/s.
#[derive(Debug, Parser)]
#[command(name = "dsm", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Reproduce the examples of Raffa & Vatta (1996): Table 1, Table 2, Figs. 6 and 8.
    Paper(cli::paper::PaperArgs),
    /// Dynamic stiffness matrices of one uniform shaft element (JSON).
    Element(cli::element::ElementArgs),
    /// Steady-state unbalance response at one or many spin speeds.
    Response(cli::response::ResponseArgs),
    /// Undamped synchronous critical speeds (certified: none missed), ascending.
    Critical(cli::critical::CriticalArgs),
    /// Undamped whirl speeds (natural frequencies) at one spin speed.
    Whirl(cli::whirl::WhirlArgs),
    /// Campbell diagram: whirl speeds over a grid of spin speeds.
    Campbell(cli::campbell::CampbellArgs),
    /// Mode shape of a critical speed or a whirl speed along the shaft.
    Modes(cli::modes::ModesArgs),
    /// A drawing of the rotor to scale (SVG): shaft, disks, bearings, supports.
    Draw(cli::draw::DrawArgs),
    /// Convert a rotor saved by ROSS (TOML) into a dsm rotor file, on stdout.
    ImportRoss(cli::import_ross::ImportRossArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            if !e.use_stderr() {
                // --help and --version: print as clap formats them.
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            return cli::error::fail(&cli::error::CliError::BadInput(cli::error::first_line(
                &e.to_string(),
            )));
        }
    };
    let result = match &cli.command {
        Command::Paper(args) => cli::paper::run(args, &mut std::io::stdout().lock()),
        Command::Element(args) => cli::element::run(args, &mut std::io::stdout().lock()),
        Command::Response(args) => cli::response::run(args, &mut std::io::stdout().lock()),
        Command::Critical(args) => cli::critical::run(args, &mut std::io::stdout().lock()),
        Command::Whirl(args) => cli::whirl::run(args, &mut std::io::stdout().lock()),
        Command::Campbell(args) => cli::campbell::run(args, &mut std::io::stdout().lock()),
        Command::Modes(args) => cli::modes::run(args, &mut std::io::stdout().lock()),
        Command::Draw(args) => cli::draw::run(args, &mut std::io::stdout().lock()),
        Command::ImportRoss(args) => cli::import_ross::run(args, &mut std::io::stdout().lock()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::error::fail(&e),
    }
}

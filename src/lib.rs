//! The `dsm` command line as a library: the subcommands run in-process by `cli::app::run`
//! (the binary `src/main.rs`, the tests), and by the Python package (`dsm-python/`), which
//! runs a subcommand's `execute` on a rotor it holds to get the command line's JSON.
#![forbid(unsafe_code)]
// Clap turns the argument docs into --help text, where `[m]` is a unit, not a link.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod cli;
pub mod plot;
pub mod report;
pub mod ross;

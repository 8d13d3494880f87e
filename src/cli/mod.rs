//! Subcommands of the `dsm` command line, one file each.

pub mod error;
pub mod response;

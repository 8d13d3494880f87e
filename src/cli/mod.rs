//! Subcommands of the `dsm` command line, one file each.

pub mod element;
pub mod error;
pub mod response;

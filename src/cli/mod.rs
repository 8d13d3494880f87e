//! Subcommands of the `dsm` command line, one file each.

pub mod campbell;
pub mod critical;
pub mod draw;
pub mod element;
pub mod error;
pub mod import_ross;
pub mod load;
pub mod modes;
pub mod paper;
pub mod response;
pub mod roots;
pub mod svg;
#[cfg(test)]
mod test_support;
pub mod whirl;

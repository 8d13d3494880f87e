//! Subcommands of the `dsm` command line, one file each.

pub mod app;
pub mod bearing;
pub mod campbell;
pub mod critical;
pub mod damped;
pub mod damped_campbell;
pub mod damped_critical;
pub mod damped_modes;
pub mod draw;
pub mod element;
pub mod error;
#[cfg(test)]
mod fuzz_tests;
pub mod import_ross;
pub mod level1;
pub mod limits;
pub mod load;
pub mod modes;
pub mod orders;
pub mod output;
pub mod paper;
pub mod progress;
pub mod report;
pub mod response;
pub mod roots;
pub mod separation;
pub mod speed;
pub mod stability;
pub mod svg;
#[cfg(test)]
mod test_support;
pub mod torsional;
pub mod ucs;
pub mod undamped;
pub mod whirl;

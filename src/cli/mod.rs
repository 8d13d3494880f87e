//! Subcommands of the `dsm` command line, one file each.

pub mod app;
pub mod axial;
pub mod bearing;
pub mod campbell;
pub mod critical;
pub mod critical_args;
pub mod damped;
pub mod damped_campbell;
pub mod damped_critical;
pub mod damped_modes;
pub mod draw;
pub mod element;
pub mod embed;
pub mod error;
pub mod figure_points;
pub mod frf;
#[cfg(test)]
mod fuzz_tests;
pub mod import_ross;
pub mod level1;
pub mod limits;
pub mod load;
pub mod modes;
pub mod modes_args;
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
pub mod static_deflection;
pub mod svg;
#[cfg(test)]
mod test_support;
pub mod torsional;
pub mod torsional_response;
pub mod ucs;
pub mod undamped;
pub mod whirl;

//! Writing plots from the subcommands: plot errors mapped to exit codes.

use super::error::CliError;
use crate::plot::{write_svg, PlotError};
use dsm_runtime::Rotor;
use dsm_runtime::{critical_speeds, CriticalQuery};
use std::path::Path;

/// Maps a plot error: an unwritable file or nothing to plot is bad input (exit code 2).
pub fn plot_error(e: PlotError) -> CliError {
    match e {
        PlotError::Draw(_) => CliError::Failed(e.to_string()),
        PlotError::NoData(_) | PlotError::Write { .. } => CliError::BadInput(e.to_string()),
    }
}

/// Writes a produced plot to `path`.
pub fn save(path: &Path, svg: Result<String, PlotError>) -> Result<(), CliError> {
    svg.and_then(|s| write_svg(path, &s)).map_err(plot_error)
}

/// Fails early, before a long computation, when `path` cannot be created.
pub fn check_writable(path: &Path) -> Result<(), CliError> {
    std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map(|_| ())
        .map_err(|source| {
            plot_error(PlotError::Write {
                path: path.display().to_string(),
                source,
            })
        })
}

/// The critical speeds [rad/s] up to `max` with their whirl class, for marking plots (none
/// when `max <= 0`).
pub fn criticals_below(
    rotor: &Rotor,
    max: f64,
) -> Result<Vec<crate::plot::campbell::CriticalMark>, CliError> {
    if max.is_nan() || max <= 0.0 {
        return Ok(Vec::new());
    }
    Ok(critical_speeds(rotor, CriticalQuery::Below(max))
        .map_err(super::roots::cli_error)?
        .into_iter()
        .map(|c| crate::plot::campbell::CriticalMark {
            speed: c.speed,
            whirl: c.whirl,
        })
        .collect())
}

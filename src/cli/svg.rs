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

/// Fails early, before a long computation, when `path` cannot be created; leaves no file
/// behind (a file created by the check is removed again: the figure is written whole, at
/// the end, by [`save`]).
pub fn check_writable(path: &Path) -> Result<(), CliError> {
    let existed = path.exists();
    std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map(|_| {
            if !existed {
                let _ = std::fs::remove_file(path);
            }
        })
        .map_err(|source| {
            plot_error(PlotError::Write {
                path: path.display().to_string(),
                source,
            })
        })
}

/// The critical speeds [rad/s] up to `max` with their whirl class, for marking plots (none
/// when `max <= 0`). A figure annotation never makes a command fail: when the critical
/// speeds cannot be computed (a rotor with skew coupling has none in the undamped sense),
/// a warning goes to stderr and none are marked.
pub fn criticals_below(
    rotor: &Rotor,
    max: f64,
) -> Result<Vec<crate::plot::campbell::CriticalMark>, CliError> {
    if max.is_nan() || max <= 0.0 {
        return Ok(Vec::new());
    }
    let found = match critical_speeds(rotor, CriticalQuery::Below(max)) {
        Ok(found) => found,
        Err(e) => {
            eprintln!("warning: critical speeds not marked on the figure: {e}");
            return Ok(Vec::new());
        }
    };
    Ok(found
        .into_iter()
        .map(|c| crate::plot::campbell::CriticalMark {
            speed: c.speed,
            whirl: c.whirl,
        })
        .collect())
}

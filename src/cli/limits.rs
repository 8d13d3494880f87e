//! The limits every subcommand applies to speeds and counts given on the command line.
//!
//! Speeds are parsed and checked in one place, [`super::speed`]. Counts must be at least 1
//! and at most a cap that keeps a run within minutes: [`MAX_POINTS`] points a shaft element
//! and [`dsm_runtime::MAX_ROOTS`] roots a query. A speed grid has no cap: sweeps
//! stream their rows (only what a plot draws is kept, see the subcommands).

use super::error::CliError;

/// The most points a shaft element in `dsm modes --points`.
pub const MAX_POINTS: usize = 10_000;

/// A count option `flag` = `n`: `1..=max`.
pub fn count(flag: &str, n: usize, max: usize) -> Result<usize, CliError> {
    if n == 0 {
        Err(CliError::BadInput(format!("{flag} 0: give at least 1")))
    } else if n > max {
        Err(CliError::BadInput(format!(
            "{flag} {n} is more than the limit of {max}"
        )))
    } else {
        Ok(n)
    }
}

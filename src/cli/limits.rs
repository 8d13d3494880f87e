//! The limits every subcommand applies to speeds and counts given on the command line.
//!
//! Speeds [rad/s] must be finite and not negative (a negative spin is the mirror image of a
//! positive one: give the positive one). Counts must be at least 1 and at most a cap that
//! keeps a run within minutes: [`MAX_SPEEDS`] points a speed grid, [`MAX_POINTS`] points a
//! shaft element, and [`dsm_runtime::MAX_ROOTS`] roots a query.

use super::error::CliError;

/// The most speeds a `START:STOP:COUNT` grid may hold.
pub const MAX_SPEEDS: usize = 100_000;

/// The most points a shaft element in `dsm modes --points`.
pub const MAX_POINTS: usize = 10_000;

/// A speed option `flag` = `w` [rad/s]: finite and not negative.
pub fn speed(flag: &str, w: f64) -> Result<f64, CliError> {
    if !w.is_finite() {
        Err(CliError::BadInput(format!("{flag} {w} is not finite")))
    } else if w < 0.0 {
        Err(CliError::BadInput(format!(
            "{flag} {w} is negative: speeds are given as positive rad/s"
        )))
    } else {
        Ok(w)
    }
}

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

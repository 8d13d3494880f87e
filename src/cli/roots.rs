//! What the root-finding subcommands share: the query options and the error mapping.

use super::error::CliError;
use clap::{ArgGroup, Args, ValueEnum};
use dsm_runtime::{CriticalError, CriticalQuery, Direction};

/// How many roots: `--count N` (the lowest N) or `--max W` (all up to W rad/s).
#[derive(Debug, Clone, Copy, Args)]
#[command(group(ArgGroup::new("how_many").args(["count", "max"])))]
pub struct RootSelection {
    /// The lowest N roots [default: 10].
    #[arg(long, value_name = "N")]
    pub count: Option<usize>,
    /// Every root up to W [rad/s].
    #[arg(long, value_name = "W", allow_negative_numbers = true)]
    pub max: Option<f64>,
    /// Which sense of whirl (forward/backward only for isotropic bearings).
    #[arg(long, value_enum, default_value_t = DirectionArg::Both)]
    pub direction: DirectionArg,
}

/// `--direction`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DirectionArg {
    /// Forward and backward whirl.
    Both,
    /// Forward whirl only.
    Forward,
    /// Backward whirl only.
    Backward,
}

impl RootSelection {
    /// The library query.
    pub fn query(&self) -> Result<CriticalQuery, CliError> {
        match (self.count, self.max) {
            (_, Some(w)) if !(w.is_finite() && w > 0.0) => Err(CliError::BadInput(format!(
                "--max {w} must be a positive speed in rad/s"
            ))),
            (_, Some(w)) => Ok(CriticalQuery::Below(w)),
            (Some(n), None) => Ok(CriticalQuery::First(super::limits::count(
                "--count",
                n,
                dsm_runtime::MAX_ROOTS,
            )?)),
            (None, None) => Ok(CriticalQuery::First(10)),
        }
    }

    /// The library direction.
    pub fn direction(&self) -> Direction {
        match self.direction {
            DirectionArg::Both => Direction::Both,
            DirectionArg::Forward => Direction::Forward,
            DirectionArg::Backward => Direction::Backward,
        }
    }
}

/// Input problems are exit code 2, numerical failures exit code 1.
pub fn cli_error(e: CriticalError) -> CliError {
    match e {
        CriticalError::Count { .. }
        | CriticalError::Mode { .. }
        | CriticalError::Unverified { .. } => CliError::Failed(e.to_string()),
        _ => CliError::BadInput(e.to_string()),
    }
}

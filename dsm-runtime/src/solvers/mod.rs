//! Solvers on the assembled dynamic stiffness: the banded LU, the unbalance response, and
//! certified critical speeds, whirl speeds and Campbell diagrams.

pub mod band_lu;
pub mod block_lu;
pub mod bracket;
pub mod campbell;
pub mod clamped_count;
pub mod count;
pub mod critical;
pub mod damped;
pub(crate) mod dense_block;
pub(crate) mod null_vector;
pub(crate) mod refine;
pub mod response;
mod response_split;
pub(crate) mod root_check;
mod segment_lu;
mod small_lu;
mod split_lu;
#[cfg(test)]
mod split_reference;
pub mod unbalance;

pub use band_lu::{BandLu, LuError};
pub use block_lu::{BlockLu, BlockPivotError};
pub use campbell::{campbell, campbell_observed, CampbellDiagram};
pub use critical::{
    critical_speeds, critical_speeds_in, undamped, whirl_speeds, whirl_speeds_in, CriticalError,
    CriticalQuery, CriticalSpeed, Direction, WhirlSpeed, MAX_ROOTS, MAX_SPEED,
};
pub use response::{
    sweep, sweep_parallel, sweep_parallel_observed, unbalance_response, unbalance_response_in,
    Response, ResponseError, ResponseSweep, SweepPoint, Sweeper, MAX_BACKWARD_ERROR, MAX_CONDITION,
};
#[cfg(test)]
mod critical_tests;
#[cfg(test)]
mod response_tests;

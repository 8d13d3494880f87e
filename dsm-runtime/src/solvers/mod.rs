//! Solvers on the assembled dynamic stiffness: the banded LU and the unbalance response.

pub mod band_lu;
pub(crate) mod dense_block;
pub mod response;
pub mod unbalance;

pub use band_lu::{BandLu, LuError};
pub use response::{
    sweep, sweep_parallel, unbalance_response, unbalance_response_in, Response, ResponseError,
    ResponseSweep, SweepPoint, Sweeper,
};
#[cfg(test)]
mod response_tests;

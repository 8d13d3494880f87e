//! The synchronous unbalance response: the solver ([`solver`]) and its fast path in circular
//! coordinates ([`circular_path`]).

mod circular_path;
pub(crate) mod solver;

#[cfg(test)]
mod tests;

pub use solver::{
    sweep, sweep_parallel, sweep_parallel_observed, unbalance_response, unbalance_response_in,
    Response, ResponseError, ResponseSweep, SweepPoint, Sweeper, MAX_BACKWARD_ERROR, MAX_CONDITION,
};

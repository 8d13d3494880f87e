//! The synchronous unbalance response, part of the analyses floor (uses `roots` and below):
//! the solver with its checks ([`solver`]) and its fast path in circular (forward/backward)
//! coordinates (`circular_path`). It writes node amplitudes through [`PlaneAmplitudes`], which
//! `results` implements, so a point is written once, straight into the user's result.

mod accept;
mod circular_path;
mod nodes;
pub(crate) mod solver;

#[cfg(test)]
mod tests;

pub(crate) use nodes::PlaneAmplitudes;
pub(crate) use solver::ResponseSolver;
pub use solver::{ResponseError, MAX_BACKWARD_ERROR, MAX_CONDITION};

//! Floor 6, analyses: the computations on the dynamic stiffness (unbalance response,
//! critical speeds, whirl speeds, Campbell diagrams, damped eigenvalues, stability). They
//! return crate-internal raw answers (roots with their null vectors, DOF solutions,
//! eigenvalues) that `results` packages. Uses `roots` and below.

pub mod campbell;
pub mod critical;
pub mod damped;
pub mod response;

#[cfg(test)]
mod critical_tests;

pub use campbell::{campbell, campbell_observed, CampbellDiagram};
pub use critical::{
    critical_speeds, critical_speeds_in, undamped, whirl_speeds, whirl_speeds_in, CriticalError,
    CriticalQuery, CriticalSpeed, Direction, WhirlSpeed, MAX_ROOTS, MAX_SPEED,
};
pub use response::{ResponseError, MAX_BACKWARD_ERROR, MAX_CONDITION};

//! Floor 6, analyses: the computations on the dynamic stiffness (unbalance response,
//! critical speeds, whirl speeds, Campbell diagrams, critical speed maps, damped eigenvalues,
//! stability). They return crate-internal raw answers (roots with their null vectors, DOF
//! solutions, eigenvalues) that `results` packages. Uses `roots` and below.

pub(crate) mod campbell;
pub(crate) mod critical;
pub mod damped;
pub(crate) mod frf;
pub(crate) mod level1;
pub(crate) mod response;
pub(crate) mod separation;
pub(crate) mod static_deflection;
pub(crate) mod torsional;
pub(crate) mod torsional_response;
pub mod ucs;

#[cfg(test)]
mod critical_tests;

pub use critical::{
    undamped, CriticalError, CriticalQuery, Direction, RootQuery, MAX_ROOTS, MAX_SPEED,
};
pub use frf::{Dof, FrfError};
pub use level1::Level1Error;
pub use response::{ResponseError, MAX_BACKWARD_ERROR, MAX_CONDITION};
pub use static_deflection::StaticError;
pub use torsional::{RodModesError, RodQuery, ROD_MAX_FREQUENCY};
pub use torsional_response::ResonanceError;

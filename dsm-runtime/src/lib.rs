//! `dsm-runtime`: exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analyses;
pub(crate) mod assembly;
pub mod kernels;
pub(crate) mod linalg;
pub mod model;
pub mod reference;
pub mod results;
pub(crate) mod roots;

pub use analyses::damped::{DampedError, DampedRegion};
pub use analyses::{
    undamped, CriticalError, CriticalQuery, Direction, RootQuery, MAX_ROOTS, MAX_SPEED,
};
pub use analyses::{ResponseError, MAX_BACKWARD_ERROR, MAX_CONDITION};
pub use assembly::{AssemblyError, Form, GlobalMatrix};
pub use linalg::{Inertia, InertiaError, LdlSummary, LuError};
pub use model::*;
pub use num_complex::Complex64;
pub use results::*;
pub use roots::clamped_count::CountError;

/// The workspace README, compiled so that its Rust example is a doctest.
#[doc = include_str!("../../README.md")]
#[allow(dead_code)]
mod readme {}

//! `dsm-runtime`: exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analyses;
pub mod assembly;
pub mod kernels;
pub mod linalg;
pub mod model;
pub mod reference;
pub mod results;
pub mod roots;

pub use model::*;

/// The workspace README, compiled so that its Rust example is a doctest.
#[doc = include_str!("../../README.md")]
#[allow(dead_code)]
mod readme {}

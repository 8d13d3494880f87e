//! `dsm-runtime`: exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996).
//!
//! Layers, in the order data flows: [`model`] (what the engineer draws) -> [`kernels`]
//! (generated exact element matrices) -> [`assembly`] -> [`solvers`] -> [`results`].
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod assembly;
pub mod kernels;
pub mod model;
pub mod reference;
pub mod results;
pub mod solvers;

pub use model::*;

/// The workspace README, compiled so that its Rust example is a doctest.
#[doc = include_str!("../../README.md")]
#[allow(dead_code)]
mod readme {}

//! `dsm-runtime`: exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996).
//!
//! Layers, in the order data flows: [`model`] (what the engineer draws) -> [`kernels`]
//! (generated exact element matrices) -> [`assembly`] -> [`solvers`] -> [`results`].
//! Beside them, [`fe`] is a consistent Timoshenko finite-element model of the same rotors: the
//! damped solver uses a coarse one to predict eigenvalues, and it shows how finite elements
//! converge to the exact elements as the mesh is refined.
//!
//! # Cargo features
//! Both are on by default; a library user who needs neither builds with
//! `default-features = false` and keeps every analysis.
//! - `parallel` (rayon): [`solvers::sweep_parallel`] and [`solvers::campbell()`] spread their
//!   points over rayon's thread pool. Without it they run on the calling thread, with the same
//!   results to the bit.
//! - `io` (serde, toml): rotor files (`docs/rotor-file.md`): `Rotor::from_file`,
//!   `Rotor::from_toml_str`, `Rotor::to_toml_string` and `RotorFileError`. Without it, rotors
//!   are built in code ([`Rotor::new`]).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod assembly;
pub mod fe;
pub mod kernels;
pub mod model;
pub mod results;
pub mod solvers;

pub use model::*;

/// The workspace README, compiled so that its Rust example is a doctest (it reads a rotor
/// file, so it needs the `io` feature).
#[cfg(feature = "io")]
#[doc = include_str!("../../README.md")]
#[allow(dead_code)]
mod readme {}

//! `dsm-reference`: independent element references that certify the generated kernels of
//! `dsm-runtime` and share none of their formulas. Used by the tests only, never at run time.
//!
//! - [`transfer`]: the element dynamic stiffness (4x4 complex form and 8x8 real-plane form,
//!   Eq. 31) from the transfer matrix of the first-order field equations, evaluated in
//!   arbitrary precision (`dashu-float`), with the working precision grown with the
//!   cancellation of the extraction; only the final matrix is rounded to `f64`.
//! - [`transfer_complex`]: the same for a complex whirl `lambda` (damped eigenvalues), in
//!   arbitrary-precision complex arithmetic.
//! - [`rod`]: the uniform rod (axial or torsional) from its transfer matrix, in arbitrary
//!   precision.
//! - [`torque`]: the same under a constant torque (semi-tangential end moments).
//! - [`complex_element`]: the same complex-whirl transfer-matrix element in `f64`, accurate to
//!   about `1e-16 exp(2 mu)`: the fast stand-in for the generated complex kernels.
//!
//! Only the input types of `dsm-runtime` ([`dsm_runtime::kernels::SectionConstants`],
//! [`dsm_runtime::BeamTheory`]) and its matrix types are common. Conventions: `docs/theory.md`.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod complex_element;
mod error;
pub mod rod;
pub mod torque;
pub mod transfer;
pub mod transfer_complex;

pub use error::ReferenceError;

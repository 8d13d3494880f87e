//! Independent reference models that certify the fast production code and share none of its
//! formulas: an arbitrary-precision transfer-matrix evaluation of the element matrices
//! ([`transfer`], and [`transfer_complex`] for a complex whirl) and a consistent Timoshenko finite-element model of whole rotors ([`fe`]).
//! Only the shared input types ([`crate::kernels::SectionConstants`], [`crate::Rotor`]) are
//! common.

pub mod complex_element;
mod error;
pub mod fe;
pub mod transfer;
pub mod transfer_complex;

pub use error::ReferenceError;

//! Independent reference models: slow, arbitrary-precision evaluations that certify the fast
//! production code. Nothing here reads `kernels/` code; only the shared input types
//! ([`crate::kernels::SectionConstants`], [`crate::BeamTheory`]) are common.

mod error;
pub mod transfer;

pub use error::ReferenceError;

//! Floor 4, linear algebra: every hand-written factorisation and solve on the assembled
//! matrices (banded, block, small, spiked-chain and segment LU, the damped block factor,
//! `LDL^H` inertia, null vectors, double-double residuals). Uses `assembly` and below.

pub(crate) mod band_lu;
pub(crate) mod block_lu;
pub(crate) mod complex_tridiagonal;
pub(crate) mod damped_block_factor;
pub(crate) mod dense_block;
#[cfg(test)]
pub(crate) mod dense_plane;
mod extended_residual;
pub(crate) mod inertia;
pub(crate) mod norms;
pub(crate) mod null_vector;
pub(crate) mod segment_lu;
pub(crate) mod small_lu;
pub(crate) mod spiked_lu;
pub(crate) mod tridiagonal;

pub use band_lu::LuError;
pub(crate) use inertia::LdlFactors;
pub use inertia::{Inertia, InertiaError, LdlSummary};

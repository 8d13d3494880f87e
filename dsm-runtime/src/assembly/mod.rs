//! Floor 3, assembly: the global dynamic stiffness of a rotor from its element matrices
//! (docs/theory.md sections 4 and 5), the element tables, the matrix forms and the unbalance
//! loads. Uses `model` and `kernels` only.
//!
//! Two formulations: the complex form (4x4 element matrices, DOFs `(Z, Psi)` a node) when
//! every bearing is isotropic, and the real-plane form (8x8 element matrices of Eq. 31, DOFs
//! `(X, a, Y, b)` a node) otherwise; the real-plane form is also held in circular
//! (forward/backward) coordinates ([`CircularStiffness`]). The matrix is stored
//! block-tridiagonal; rigid supports are eliminated by identity rows and columns.

mod assemble;
mod block_tridiagonal;
mod circular;
mod distinct_elements;
mod element;
mod error;
mod global;
pub(crate) mod lumped;
pub(crate) mod rod_chain;
pub(crate) mod unbalance_loads;

#[cfg(test)]
pub(crate) use assemble::assemble_plane;
pub use assemble::Form;
pub(crate) use assemble::{
    add_translation_block, apply_supports, assemble_complex_from_evaluated,
    assemble_plane_from_evaluated, scatter_plane, PLANE_LEFT, PLANE_RIGHT,
};
pub(crate) use assemble::{
    assemble_complex_cached, assemble_plane_cached, is_fixed, ComplexForm, PlaneForm, PLANE_DOFS,
};
pub use block_tridiagonal::BlockTridiagonal;
pub(crate) use block_tridiagonal::{zero_block, Block};
pub(crate) use circular::{Block2, CircularStiffness, RealBlock2, WhirlChain};
pub(crate) use distinct_elements::ElementCache;
pub use error::AssemblyError;
pub use global::GlobalMatrix;
pub use rod_chain::RodMotion;

#[cfg(test)]
pub(crate) mod tests;

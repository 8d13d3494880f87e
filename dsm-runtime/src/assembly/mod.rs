//! Global dynamic stiffness assembly (docs/theory.md sections 4 and 5).
//!
//! Two formulations: the complex form (4x4 element matrices, DOFs `(Z, Psi)` a node) when
//! every bearing is isotropic, and the real-plane form (8x8 element matrices of Eq. 31, DOFs
//! `(X, a, Y, b)` a node) otherwise. The matrix is stored block-tridiagonal; rigid supports
//! are eliminated by identity rows and columns.

mod assemble;
mod block_tridiagonal;
mod distinct_elements;
mod error;
mod extended_residual;
mod global;
mod inertia;
mod whirl_split;

pub(crate) use assemble::{
    apply_supports, assemble_complex_from_evaluated, assemble_plane_from_evaluated, scatter_plane,
    PLANE_LEFT, PLANE_RIGHT,
};
pub use assemble::{
    assemble_complex, assemble_complex_cached, assemble_plane, assemble_plane_cached, is_fixed,
    ComplexForm, Form, Formulation, PlaneForm, COMPLEX_DOFS, PLANE_DOFS,
};
pub use block_tridiagonal::{Block, BlockTridiagonal};
pub use distinct_elements::ElementCache;
pub use error::{AssemblyError, InertiaError};
pub use global::GlobalMatrix;
pub(crate) use inertia::LdlFactors;
pub use inertia::{Inertia, LdlSummary};
pub use whirl_split::{Block2, RealBlock2, SplitStiffness, WhirlChain, WhirlCoupling};

#[cfg(test)]
pub(crate) mod tests;

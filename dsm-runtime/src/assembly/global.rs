//! The global dynamic stiffness matrix of a rotor in either formulation.

use super::assemble::{assemble_complex, assemble_plane, Form};
use super::block_tridiagonal::BlockTridiagonal;
use super::error::AssemblyError;
use crate::model::Rotor;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// The global dynamic stiffness matrix `K(lambda, omega)` of a rotor, block-tridiagonal, with
/// rigidly supported DOFs replaced by identity rows and columns.
///
/// Reuse one value for many speeds with [`GlobalMatrix::assemble`]: the storage is allocated
/// once in [`GlobalMatrix::new`] and re-assembly does not allocate.
#[derive(Debug, Clone, PartialEq)]
pub enum GlobalMatrix {
    /// Complex form, DOFs `(Z, Psi)` a node.
    Complex(BlockTridiagonal<2>),
    /// Real-plane form, DOFs `(X, a, Y, b)` a node.
    RealPlane(BlockTridiagonal<4>),
}

impl GlobalMatrix {
    /// Zero storage for `rotor` in `form`.
    pub fn new(rotor: &Rotor, form: Form) -> Self {
        let n = rotor.node_count();
        match form {
            Form::Complex => GlobalMatrix::Complex(BlockTridiagonal::zeros(n)),
            Form::RealPlane => GlobalMatrix::RealPlane(BlockTridiagonal::zeros(n)),
        }
    }

    /// Allocates and assembles `K(lambda, omega)` for whirl `lambda` [rad/s] and spin
    /// `omega` [rad/s] in the form the rotor needs ([`Form::for_rotor`]).
    pub fn assembled(rotor: &Rotor, lambda: f64, omega: f64) -> Result<Self, AssemblyError> {
        let mut m = GlobalMatrix::new(rotor, Form::for_rotor(rotor));
        m.assemble(rotor, lambda, omega)?;
        Ok(m)
    }

    /// Re-assembles in place at whirl `lambda` [rad/s] and spin `omega` [rad/s].
    pub fn assemble(
        &mut self,
        rotor: &Rotor,
        lambda: f64,
        omega: f64,
    ) -> Result<(), AssemblyError> {
        match self {
            GlobalMatrix::Complex(a) => assemble_complex(rotor, lambda, omega, a),
            GlobalMatrix::RealPlane(a) => assemble_plane(rotor, lambda, omega, a),
        }
    }

    /// The formulation.
    pub fn form(&self) -> Form {
        match self {
            GlobalMatrix::Complex(_) => Form::Complex,
            GlobalMatrix::RealPlane(_) => Form::RealPlane,
        }
    }

    /// DOFs a node (2 or 4).
    pub fn dofs_per_node(&self) -> usize {
        self.form().dofs_per_node()
    }

    /// Number of global DOFs.
    pub fn dim(&self) -> usize {
        match self {
            GlobalMatrix::Complex(a) => a.dim(),
            GlobalMatrix::RealPlane(a) => a.dim(),
        }
    }

    /// Entry `(row, col)`, global DOF `dofs_per_node * node + local`.
    pub fn get(&self, row: usize, col: usize) -> Complex64 {
        match self {
            GlobalMatrix::Complex(a) => a.get(row, col),
            GlobalMatrix::RealPlane(a) => a.get(row, col),
        }
    }

    /// `y = K x`.
    pub fn mul_vec(&self, x: &[Complex64], y: &mut [Complex64]) {
        match self {
            GlobalMatrix::Complex(a) => a.mul_vec(x, y),
            GlobalMatrix::RealPlane(a) => a.mul_vec(x, y),
        }
    }

    /// Whether `K = K^H` to `rel_tol` times the largest entry.
    pub fn is_hermitian(&self, rel_tol: f64) -> bool {
        match self {
            GlobalMatrix::Complex(a) => a.is_hermitian(rel_tol),
            GlobalMatrix::RealPlane(a) => a.is_hermitian(rel_tol),
        }
    }

    /// The dense matrix, for tests and debugging (quadratic memory).
    pub fn to_dense(&self) -> DMatrix<Complex64> {
        match self {
            GlobalMatrix::Complex(a) => a.to_dense(),
            GlobalMatrix::RealPlane(a) => a.to_dense(),
        }
    }
}

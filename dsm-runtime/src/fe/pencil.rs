//! The Hermitian-definite pencil `B z = mu A z` (`A` positive definite), solved through the
//! Cholesky factor of `A` so that the largest `|mu|` -- the lowest frequencies -- come out with
//! full relative accuracy.

use super::FeError;
use nalgebra::{Cholesky, ComplexField, DMatrix, SymmetricEigen};

/// Eigenvalues `mu` and `A`-orthonormal eigenvectors (columns) of `B z = mu A z`.
pub(crate) struct PencilEigen<T: ComplexField<RealField = f64>> {
    pub values: Vec<f64>,
    pub vectors: DMatrix<T>,
}

/// Solves `B z = mu A z` for Hermitian `A` (positive definite) and `B`. `Unsupported` when `A`
/// is not positive definite.
pub(crate) fn hermitian_pencil<T: ComplexField<RealField = f64>>(
    a: &DMatrix<T>,
    b: &DMatrix<T>,
) -> Result<PencilEigen<T>, FeError> {
    let n = a.nrows();
    // Jacobi scaling: displacements and slopes differ by orders of magnitude in stiffness.
    let mut d = Vec::with_capacity(n);
    for i in 0..n {
        let aii = a[(i, i)].clone().real();
        if !(aii > 0.0 && aii.is_finite()) {
            return Err(FeError::Unsupported);
        }
        d.push(T::from_real(1.0 / aii.sqrt()));
    }
    let scale = |m: &DMatrix<T>| {
        DMatrix::from_fn(n, n, |i, j| m[(i, j)].clone() * d[i].clone() * d[j].clone())
    };
    let (a_s, b_s) = (scale(a), scale(b));
    let l = Cholesky::new(a_s).ok_or(FeError::Unsupported)?.unpack();
    let x = l.solve_lower_triangular(&b_s).ok_or(FeError::Unsupported)?;
    let c = l
        .solve_lower_triangular(&x.adjoint())
        .ok_or(FeError::Unsupported)?;
    let c = (&c + c.adjoint()) * T::from_real(0.5);
    let eig = SymmetricEigen::try_new(c, 1e-15, 100_000).ok_or(FeError::NoConvergence)?;
    let y = l
        .adjoint()
        .solve_upper_triangular(&eig.eigenvectors)
        .ok_or(FeError::Unsupported)?;
    let vectors = DMatrix::from_fn(n, n, |i, j| y[(i, j)].clone() * d[i].clone());
    // Rayleigh quotients in the unscaled matrices: the eigenvector's error enters squared,
    // which recovers the digits the Cholesky transformation loses on ill-conditioned stiffness.
    let values: Vec<f64> = (0..n)
        .map(|c| {
            let z = vectors.column(c);
            let num = (z.adjoint() * b * &z)[(0, 0)].clone().real();
            let den = (z.adjoint() * a * &z)[(0, 0)].clone().real();
            num / den
        })
        .collect();
    if values.iter().any(|v| !v.is_finite()) {
        return Err(FeError::NoConvergence);
    }
    Ok(PencilEigen { values, vectors })
}

/// The threshold below which `|mu|` is rounding noise rather than a root.
pub(crate) fn noise_floor(values: &[f64]) -> f64 {
    let max = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    64.0 * f64::EPSILON * values.len() as f64 * max
}

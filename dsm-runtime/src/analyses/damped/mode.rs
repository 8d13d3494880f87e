//! Mode vectors of damped whirl: the null vector of `K(lambda)` by inverse iteration.

use super::error::DampedError;
use super::stiffness::DampedStiffness;
use num_complex::Complex64;

/// Solves of the inverse iteration for a mode shape.
const INVERSE_ITERATIONS: usize = 3;

/// The null vector of `K(lambda)` (`(X, a, Y, b)` a node) by inverse iteration, its largest
/// displacement amplitude real and positive: one factorisation (the block LU
/// where reliable), a few solves from a deterministic start with every free DOF excited.
/// At a polished eigenvalue `K` is singular to working precision, so each solve
/// amplifies the null-space component by about `1 / (eps cond)`.
pub(crate) fn mode_vector(
    k: &mut DampedStiffness,
    lambda: Complex64,
) -> Result<Vec<Complex64>, DampedError> {
    k.factor_for_solves(lambda)?;
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64) / ((1u64 << 53) as f64) + 0.5
    };
    let mut v: Vec<Complex64> = (0..k.dim())
        .map(|i| {
            if k.is_fixed(i) {
                Complex64::new(0.0, 0.0)
            } else {
                Complex64::new(next(), next() - 1.0)
            }
        })
        .collect();
    for _ in 0..INVERSE_ITERATIONS {
        k.solve_in_place(&mut v);
        let big = v.iter().fold(0.0f64, |m, z| m.max(z.norm()));
        if !(big.is_finite() && big > 0.0) {
            return Err(DampedError::NonFinite { element: 0, lambda });
        }
        v.iter_mut().for_each(|z| *z /= big);
    }
    // Largest displacement amplitude real positive.
    let big = v
        .iter()
        .enumerate()
        .filter(|(i, _)| i % 2 == 0)
        .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
        .map(|(_, z)| *z)
        .unwrap_or(Complex64::new(1.0, 0.0));
    if big.norm() > 0.0 {
        let p = big.conj() / big.norm();
        v.iter_mut().for_each(|z| *z *= p);
    }
    Ok(v)
}

//! Null vectors of a (numerically) singular global matrix by inverse iteration.
//!
//! At a polished root `K` is singular to working precision; one banded-LU solve `K x = b`
//! amplifies the null-space components of `b` by about `1 / (eps cond)`, so two or three
//! solves give the null space to working accuracy. A root of multiplicity `m` has an
//! `m`-dimensional null space: iterate `m` vectors and orthonormalise them after each solve.

use super::band_lu::BandLu;
use crate::assembly::BlockTridiagonal;
use num_complex::Complex64;

/// Solves after the first one.
const ITERATIONS: usize = 3;

/// An orthonormal basis of the `m`-dimensional (near) null space of `k`, factorised into
/// `lu`. `Err` carries the factorisation failure (exactly singular pivot: perturb the speed).
pub(crate) fn null_vectors<const N: usize>(
    k: &BlockTridiagonal<N>,
    lu: &mut BandLu,
    m: usize,
    fixed: impl Fn(usize) -> bool,
) -> Result<Vec<Vec<Complex64>>, super::LuError> {
    lu.factor_nearly_singular(k)?;
    let n = k.dim();
    // Deterministic start vectors with all free DOFs excited.
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64) / ((1u64 << 53) as f64) + 0.5
    };
    let mut basis: Vec<Vec<Complex64>> = (0..m.max(1))
        .map(|_| {
            (0..n)
                .map(|i| {
                    if fixed(i) {
                        Complex64::new(0.0, 0.0)
                    } else {
                        Complex64::new(next(), next() - 1.0)
                    }
                })
                .collect()
        })
        .collect();
    for _ in 0..=ITERATIONS {
        for v in basis.iter_mut() {
            lu.solve_in_place(v);
            for (i, z) in v.iter_mut().enumerate() {
                if fixed(i) {
                    *z = Complex64::new(0.0, 0.0);
                }
            }
        }
        orthonormalise(&mut basis);
    }
    Ok(basis)
}

/// Modified Gram-Schmidt, each vector scaled first (the solves can make them huge).
fn orthonormalise(basis: &mut [Vec<Complex64>]) {
    for j in 0..basis.len() {
        let (done, rest) = basis.split_at_mut(j);
        let v = &mut rest[0];
        scale_to_unit(v);
        for u in done.iter() {
            let dot: Complex64 = u.iter().zip(v.iter()).map(|(a, b)| a.conj() * b).sum();
            for (x, y) in v.iter_mut().zip(u) {
                *x -= dot * y;
            }
        }
        scale_to_unit(v);
    }
}

/// Scales `v` to unit 2-norm; `false` (and `v` unchanged) if it is zero or not finite.
pub(crate) fn scale_to_unit(v: &mut [Complex64]) -> bool {
    let m = v.iter().fold(0.0f64, |m, z| m.max(z.norm()));
    if m == 0.0 || !m.is_finite() {
        return false;
    }
    let norm = m * v.iter().map(|z| (z / m).norm_sqr()).sum::<f64>().sqrt();
    for z in v.iter_mut() {
        *z /= norm;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_null_vector_of_a_singular_tridiagonal_matrix() {
        // The second-difference matrix shifted by its smallest eigenvalue has the null vector
        // sin(k pi / (n + 1)).
        let nodes = 5;
        let n = 2 * nodes;
        let lam = 2.0 - 2.0 * (std::f64::consts::PI / (n as f64 + 1.0)).cos();
        let mut a = BlockTridiagonal::<2>::zeros(nodes);
        let c = |x: f64| Complex64::new(x, 0.0);
        for i in 0..n {
            let (ni, li) = (i / 2, i % 2);
            a.diag_mut(ni)[li][li] = c(2.0 - lam);
            if i + 1 < n {
                let (nj, lj) = (i.div_ceil(2), (i + 1) % 2);
                if ni == nj {
                    a.diag_mut(ni)[li][lj] = c(-1.0);
                    a.diag_mut(ni)[lj][li] = c(-1.0);
                } else {
                    a.upper_mut(ni)[li][lj] = c(-1.0);
                    a.lower_mut(ni)[lj][li] = c(-1.0);
                }
            }
        }
        // Make it exactly representable as nearly singular: the LU must not refuse it.
        a.diag_mut(0)[0][0] += c(1e-13);
        let mut lu = BandLu::new::<2>(nodes);
        let v = null_vectors(&a, &mut lu, 1, |_| false).unwrap();
        let v = &v[0];
        let phase = v[0] / v[0].norm();
        let norm: f64 = (1..=n)
            .map(|k| {
                (k as f64 * std::f64::consts::PI / (n as f64 + 1.0))
                    .sin()
                    .powi(2)
            })
            .sum::<f64>()
            .sqrt();
        for (k, z) in v.iter().enumerate() {
            let expect = ((k + 1) as f64 * std::f64::consts::PI / (n as f64 + 1.0)).sin() / norm;
            assert!(
                (z / phase - expect).norm() < 1e-10,
                "{k}: {} vs {expect}",
                z / phase
            );
        }
    }
}

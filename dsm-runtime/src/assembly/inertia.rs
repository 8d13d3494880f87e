//! Sylvester inertia of a Hermitian block-tridiagonal matrix by block `LDL^H`.
//!
//! `A = L D L^H` with block-diagonal `D`: `D_0 = A_00`,
//! `D_{k+1} = A_{k+1,k+1} - A_{k+1,k} D_k^{-1} A_{k,k+1}`. By Sylvester's law of inertia (and
//! Haynsworth's Schur-complement additivity) the counts of negative, zero and positive
//! eigenvalues of `A` are the sums over the pivot blocks `D_k`. Each `D_k` (at most 4x4) is
//! diagonalised by cyclic complex Jacobi rotations, which gives its inertia reliably and its
//! inverse through the eigenvectors. There is no pivoting between nodes, so a singular
//! intermediate pivot block is reported as a breakdown instead of being worked around; this is
//! the Wittrick-Williams count `s(K)` of THEORY.md section 8.
// Index loops mirror the matrix formulas; iterator chains would obscure them.
#![allow(clippy::needless_range_loop)]

use super::block_tridiagonal::{zero_block, Block, BlockTridiagonal};
use super::error::InertiaError;
use num_complex::Complex64;

/// Counts of negative, (numerically) zero and positive eigenvalues of a Hermitian matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Inertia {
    /// Negative eigenvalues.
    pub negative: usize,
    /// Eigenvalues zero to working precision (only possible in the last pivot block).
    pub zero: usize,
    /// Positive eigenvalues.
    pub positive: usize,
}

/// Eigenvalues and eigenvectors (columns of `V`) of a Hermitian block: `A = V diag(w) V^H`.
pub(crate) fn hermitian_eigen<const N: usize>(mut a: Block<N>) -> ([f64; N], Block<N>) {
    let mut v = zero_block::<N>();
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = Complex64::new(1.0, 0.0);
    }
    let norm: f64 = a.iter().flatten().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    let mut previous = f64::INFINITY;
    for _sweep in 0..60 {
        let off: f64 = (0..N)
            .flat_map(|i| (0..N).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j].norm_sqr())
            .sum::<f64>()
            .sqrt();
        // Rotations cannot push the off-diagonal part much below eps * norm (rounding), so
        // stop there, or when a sweep no longer reduces it: by Weyl's inequality the
        // eigenvalues then move by at most `off <= eps * norm <= 2 eps max|w|`, below the
        // `N eps max|w|` the inertia treats as zero, so every sign it reports is right.
        if off <= f64::EPSILON * norm || off == 0.0 || off >= previous {
            break;
        }
        previous = off;
        for p in 0..N {
            for q in p + 1..N {
                let apq = a[p][q];
                let r = apq.norm();
                if r == 0.0 {
                    continue;
                }
                // Unitary J = diag(1, conj(e)) * real rotation: first makes a_pq real, then zeroes it.
                let e = apq / r;
                let tau = (a[q][q].re - a[p][p].re) / (2.0 * r);
                let t = tau.signum() / (tau.abs() + (1.0 + tau * tau).sqrt());
                let t = if tau == 0.0 { 1.0 } else { t };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = t * c;
                let ec = e.conj();
                let (jpp, jpq, jqp, jqq) = (
                    Complex64::new(c, 0.0),
                    Complex64::new(s, 0.0),
                    -ec * s,
                    ec * c,
                );
                // A <- A J
                for row in a.iter_mut() {
                    let (xp, xq) = (row[p], row[q]);
                    row[p] = xp * jpp + xq * jqp;
                    row[q] = xp * jpq + xq * jqq;
                }
                // A <- J^H A
                for k in 0..N {
                    let (xp, xq) = (a[p][k], a[q][k]);
                    a[p][k] = jpp.conj() * xp + jqp.conj() * xq;
                    a[q][k] = jpq.conj() * xp + jqq.conj() * xq;
                }
                a[p][q] = Complex64::new(0.0, 0.0);
                a[q][p] = Complex64::new(0.0, 0.0);
                for row in v.iter_mut() {
                    let (xp, xq) = (row[p], row[q]);
                    row[p] = xp * jpp + xq * jqp;
                    row[q] = xp * jpq + xq * jqq;
                }
            }
        }
    }
    let mut w = [0.0; N];
    for (i, wi) in w.iter_mut().enumerate() {
        *wi = a[i][i].re;
    }
    (w, v)
}

impl<const N: usize> BlockTridiagonal<N> {
    /// The Sylvester inertia of this Hermitian matrix, by block `LDL^H` without pivoting
    /// between nodes. Rigidly supported DOFs (identity rows) count as positive; subtract their
    /// number from [`Inertia::positive`] if needed. Does not allocate.
    ///
    /// Errors: [`InertiaError::NotHermitian`] (relative tolerance `1e-10`), and
    /// [`InertiaError::Breakdown`] when an intermediate pivot block is singular.
    pub fn inertia(&self) -> Result<Inertia, InertiaError> {
        if !self.is_hermitian(1e-10) {
            return Err(InertiaError::NotHermitian);
        }
        let nodes = self.nodes();
        let mut out = Inertia::default();
        let mut d = *self.diag(0);
        for k in 0..nodes {
            hermitize(&mut d);
            let (w, v) = hermitian_eigen(d);
            let wmax = w.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let tol = (N as f64) * f64::EPSILON * wmax;
            let last = k + 1 == nodes;
            for &x in &w {
                if x.abs() <= tol {
                    if !last {
                        let wmin = w.iter().fold(f64::INFINITY, |m, x| m.min(x.abs()));
                        return Err(InertiaError::Breakdown {
                            node: k,
                            ratio: if wmax > 0.0 { wmin / wmax } else { 0.0 },
                        });
                    }
                    out.zero += 1;
                } else if x < 0.0 {
                    out.negative += 1;
                } else {
                    out.positive += 1;
                }
            }
            if last {
                break;
            }
            // X = D^{-1} U = V diag(1/w) V^H U, then D_next = A_{k+1} - L X.
            let u = self.upper(k);
            let mut vh_u = zero_block::<N>();
            for i in 0..N {
                for j in 0..N {
                    let mut s = Complex64::new(0.0, 0.0);
                    for m in 0..N {
                        s += v[m][i].conj() * u[m][j];
                    }
                    vh_u[i][j] = s / w[i];
                }
            }
            let mut x = zero_block::<N>();
            for i in 0..N {
                for j in 0..N {
                    let mut s = Complex64::new(0.0, 0.0);
                    for m in 0..N {
                        s += v[i][m] * vh_u[m][j];
                    }
                    x[i][j] = s;
                }
            }
            let l = self.lower(k);
            d = *self.diag(k + 1);
            for i in 0..N {
                for j in 0..N {
                    let mut s = Complex64::new(0.0, 0.0);
                    for m in 0..N {
                        s += l[i][m] * x[m][j];
                    }
                    d[i][j] -= s;
                }
            }
        }
        Ok(out)
    }
}

/// Removes the rounding-level anti-Hermitian part of a pivot block.
fn hermitize<const N: usize>(d: &mut Block<N>) {
    for i in 0..N {
        d[i][i].im = 0.0;
        for j in i + 1..N {
            let m = (d[i][j] + d[j][i].conj()) * 0.5;
            d[i][j] = m;
            d[j][i] = m.conj();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A deterministic pseudo-random sequence in [-1, 1) (no extra dependency).
    pub(crate) struct Lcg(pub u64);
    impl Lcg {
        pub fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
        }
        pub fn c(&mut self) -> Complex64 {
            Complex64::new(self.next(), self.next())
        }
    }

    fn random_hermitian<const N: usize>(
        nodes: usize,
        shift: f64,
        rng: &mut Lcg,
    ) -> BlockTridiagonal<N> {
        let mut a = BlockTridiagonal::<N>::zeros(nodes);
        for k in 0..nodes {
            for i in 0..N {
                for j in i..N {
                    let z = if i == j {
                        Complex64::new(rng.next() * 3.0 + shift, 0.0)
                    } else {
                        rng.c()
                    };
                    a.diag_mut(k)[i][j] = z;
                    a.diag_mut(k)[j][i] = z.conj();
                }
            }
            if k + 1 < nodes {
                for i in 0..N {
                    for j in 0..N {
                        let z = rng.c();
                        a.upper_mut(k)[i][j] = z;
                        a.lower_mut(k)[j][i] = z.conj();
                    }
                }
            }
        }
        a
    }

    fn dense_inertia(a: &DMatrix<Complex64>) -> (usize, usize) {
        let e = a.clone().symmetric_eigen();
        let neg = e.eigenvalues.iter().filter(|&&x| x < 0.0).count();
        (neg, e.eigenvalues.len() - neg)
    }

    #[test]
    fn jacobi_eigen_reconstructs_block() {
        let mut rng = Lcg(7);
        let a = random_hermitian::<4>(1, 0.0, &mut rng);
        let d = *a.diag(0);
        let (w, v) = hermitian_eigen(d);
        for i in 0..4 {
            for j in 0..4 {
                let mut s = Complex64::new(0.0, 0.0);
                for m in 0..4 {
                    s += v[i][m] * w[m] * v[j][m].conj();
                }
                assert!((s - d[i][j]).norm() < 1e-13, "{i} {j}: {s} vs {}", d[i][j]);
            }
        }
    }

    #[test]
    fn inertia_matches_dense_eigenvalues() {
        let mut rng = Lcg(42);
        for trial in 0..40 {
            let shift = (trial % 5) as f64 - 2.0;
            let a4 = random_hermitian::<4>(6, shift, &mut rng);
            let i4 = a4.inertia().expect("no breakdown for random matrices");
            assert_eq!(
                (i4.negative, i4.positive + i4.zero),
                dense_inertia(&a4.to_dense())
            );
            let a2 = random_hermitian::<2>(9, shift, &mut rng);
            let i2 = a2.inertia().expect("no breakdown for random matrices");
            assert_eq!(
                (i2.negative, i2.positive + i2.zero),
                dense_inertia(&a2.to_dense())
            );
        }
    }

    #[test]
    fn non_hermitian_is_refused() {
        let mut a = BlockTridiagonal::<2>::zeros(2);
        a.diag_mut(0)[0][0] = Complex64::new(1.0, 1.0);
        a.diag_mut(1)[1][1] = Complex64::new(1.0, 0.0);
        assert_eq!(a.inertia(), Err(InertiaError::NotHermitian));
    }

    #[test]
    fn singular_leading_block_is_a_breakdown() {
        let mut a = BlockTridiagonal::<2>::zeros(2);
        a.diag_mut(0)[0][0] = Complex64::new(1.0, 0.0);
        a.diag_mut(1)[0][0] = Complex64::new(1.0, 0.0);
        a.diag_mut(1)[1][1] = Complex64::new(1.0, 0.0);
        assert!(matches!(
            a.inertia(),
            Err(InertiaError::Breakdown { node: 0, .. })
        ));
    }
}

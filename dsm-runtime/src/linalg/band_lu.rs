//! Banded LU factorisation with partial (row) pivoting of a block-tridiagonal complex matrix.
//!
//! Why this and not the block Thomas algorithm: block Thomas is Gaussian elimination with
//! pivoting confined to each diagonal block. It is stable only when the matrix is block
//! diagonally dominant, which a dynamic stiffness matrix is not (near resonances the diagonal
//! blocks of the Schur complements can be nearly singular while off-diagonal blocks are not).
//! Partial pivoting over the whole band, as in LAPACK `zgbtrf`, chooses each pivot from every
//! row that can hold a nonzero in that column (up to `kl = 2N - 1` rows below, since a node's
//! DOFs couple to the neighbouring node's), so it is backward stable in the usual sense
//! (growth bounded by `2^(2 kl)`, in practice small) while the cost stays linear:
//! `O(dofs * kl * (2 kl + ku))` operations and `O(dofs * (2 kl + ku + 1))` storage. The upper
//! bandwidth grows from `ku` to `kl + ku` through row interchanges, which the storage allows.
// Index loops mirror the matrix formulas; iterator chains would obscure them.
#![allow(clippy::needless_range_loop)]

use crate::assembly::BlockTridiagonal;
use num_complex::Complex64;

/// Why a banded LU factorisation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LuError {
    /// A pivot vanished to working precision: the matrix is singular (e.g. an undamped rotor
    /// exactly at a critical speed).
    #[error("matrix singular to working precision: pivot {pivot:e} at DOF {dof} (largest entry {scale:e})")]
    Singular {
        /// Global DOF whose pivot vanished.
        dof: usize,
        /// `|re| + |im|` of the pivot.
        pivot: f64,
        /// The largest `|re| + |im|` of an entry of the matrix.
        scale: f64,
    },
    /// The matrix holds an infinite or NaN entry.
    #[error("matrix has non-finite entries")]
    NonFinite,
}

/// `|re| + |im|`: a norm equivalent to the modulus within `sqrt 2`, without `hypot`.
#[inline]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// Storage and result of a banded LU factorisation `P A = L U`, reusable for many matrices of
/// the same size without allocation.
#[derive(Debug, Clone)]
pub struct BandLu {
    n: usize,
    kl: usize,
    ku: usize,
    /// Row width `2 kl + ku + 1`: row `i` holds columns `i - kl ..= i + kl + ku`.
    width: usize,
    ab: Vec<Complex64>,
    piv: Vec<usize>,
    factored: bool,
}

impl BandLu {
    /// Storage for matrices of `nodes` nodes with `N` DOFs a node.
    pub fn new<const N: usize>(nodes: usize) -> Self {
        let n = N * nodes;
        let kl = 2 * N - 1;
        let ku = 2 * N - 1;
        let width = 2 * kl + ku + 1;
        BandLu {
            n,
            kl,
            ku,
            width,
            ab: vec![Complex64::new(0.0, 0.0); n * width],
            piv: vec![0; n],
            factored: false,
        }
    }

    #[inline]
    fn idx(&self, row: usize, col: usize) -> usize {
        row * self.width + (col + self.kl - row)
    }

    /// Copies `a` into the band storage and factorises it. Does not allocate.
    ///
    /// A pivot is declared zero when `|u_kk|_1 <= dofs * eps * max|a_ij|_1` (`|z|_1 = |re| + |im|`,
    /// as LAPACK's `izamax`, which avoids a `hypot` per entry): below that, the computed
    /// solution would carry no correct digits, so a typed error beats inf/NaN.
    pub fn factor<const N: usize>(&mut self, a: &BlockTridiagonal<N>) -> Result<(), LuError> {
        self.factor_with(a, false)
    }

    /// As [`Self::factor`], but a pivot below the threshold is kept (an exactly zero one is
    /// replaced by the threshold) instead of being an error: for inverse iteration, where the
    /// matrix is singular on purpose and a huge solution is the point. Fails only on
    /// non-finite entries.
    pub fn factor_nearly_singular<const N: usize>(
        &mut self,
        a: &BlockTridiagonal<N>,
    ) -> Result<(), LuError> {
        self.factor_with(a, true)
    }

    fn factor_with<const N: usize>(
        &mut self,
        a: &BlockTridiagonal<N>,
        keep_tiny: bool,
    ) -> Result<(), LuError> {
        assert_eq!(
            N * a.nodes(),
            self.n,
            "BandLu storage made for another size"
        );
        self.factored = false;
        let zero = Complex64::new(0.0, 0.0);
        self.ab.iter_mut().for_each(|z| *z = zero);
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        let mut scale = 0.0f64;
        for i in 0..n {
            let lo = i.saturating_sub(kl);
            let hi = (i + ku).min(n - 1);
            for j in lo..=hi {
                let v = a.get(i, j);
                if !(v.re.is_finite() && v.im.is_finite()) {
                    return Err(LuError::NonFinite);
                }
                scale = scale.max(cabs1(v));
                let k = self.idx(i, j);
                self.ab[k] = v;
            }
        }
        let tiny = (n as f64) * f64::EPSILON * scale;
        for k in 0..n {
            let last_row = (k + kl).min(n - 1);
            let mut p = k;
            let mut best = cabs1(self.ab[self.idx(k, k)]);
            for r in k + 1..=last_row {
                let v = cabs1(self.ab[self.idx(r, k)]);
                if v > best {
                    best = v;
                    p = r;
                }
            }
            self.piv[k] = p;
            if keep_tiny && best == 0.0 && tiny > 0.0 {
                let kk = self.idx(k, k);
                self.ab[kk] = Complex64::new(tiny, 0.0);
            } else if keep_tiny && best.is_finite() && best > 0.0 {
                // Keep it: inverse iteration wants the near-singular factor.
            } else if best.is_nan() || best <= tiny {
                return Err(LuError::Singular {
                    dof: k,
                    pivot: best,
                    scale,
                });
            }
            let last_col = (k + kl + ku).min(n - 1);
            if p != k {
                for j in k..=last_col {
                    let (x, y) = (self.idx(k, j), self.idx(p, j));
                    self.ab.swap(x, y);
                }
            }
            let inv = Complex64::new(1.0, 0.0) / self.ab[self.idx(k, k)];
            let len = last_col - k;
            let pivot_start = self.idx(k, k + 1);
            for r in k + 1..=last_row {
                let irk = self.idx(r, k);
                let l = self.ab[irk] * inv;
                self.ab[irk] = l;
                if l == zero {
                    continue;
                }
                // Columns k+1..=last_col are contiguous in both rows; row r lies after row k.
                let target_start = self.idx(r, k + 1);
                let (head, tail) = self.ab.split_at_mut(target_start);
                let pivot_row = &head[pivot_start..pivot_start + len];
                for (t, u) in tail[..len].iter_mut().zip(pivot_row) {
                    *t -= l * u;
                }
            }
        }
        self.factored = true;
        Ok(())
    }

    /// The determinant of the last successfully factorised matrix as `(phase, log10 |det|)`:
    /// `det = phase * 10^log10_abs` with `|phase| = 1`, so it neither overflows nor underflows
    /// for large rotors. Useful for pole-free root functions (docs/theory.md section 7.4). Returns
    /// `None` before a successful factorisation.
    pub fn determinant(&self) -> Option<(Complex64, f64)> {
        if !self.factored {
            return None;
        }
        let mut phase = Complex64::new(1.0, 0.0);
        let mut log10_abs = 0.0;
        for k in 0..self.n {
            let u = self.ab[self.idx(k, k)];
            let r = u.norm();
            phase *= u / r;
            log10_abs += r.log10();
            if self.piv[k] != k {
                phase = -phase;
            }
        }
        Some((phase / phase.norm(), log10_abs))
    }

    /// Solves `A x = b` in place (`b` becomes `x`) with the last successful factorisation.
    /// Does not allocate. Panics if called before a successful [`Self::factor`] or with a
    /// wrong length (programming errors, not input errors).
    pub fn solve_in_place(&self, b: &mut [Complex64]) {
        assert!(
            self.factored,
            "BandLu::solve_in_place before a successful factor"
        );
        assert_eq!(b.len(), self.n);
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        for k in 0..n {
            let p = self.piv[k];
            if p != k {
                b.swap(k, p);
            }
            let bk = b[k];
            for r in k + 1..=(k + kl).min(n - 1) {
                b[r] -= self.ab[self.idx(r, k)] * bk;
            }
        }
        for k in (0..n).rev() {
            let mut s = b[k];
            for j in k + 1..=(k + kl + ku).min(n - 1) {
                s -= self.ab[self.idx(k, j)] * b[j];
            }
            b[k] = s / self.ab[self.idx(k, k)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
        }
        fn c(&mut self) -> Complex64 {
            Complex64::new(self.next(), self.next())
        }
    }

    /// Random block-tridiagonal matrices with deliberately small diagonal entries, so that
    /// the LU must pivot across blocks.
    fn random<const N: usize>(nodes: usize, rng: &mut Lcg) -> BlockTridiagonal<N> {
        let mut a = BlockTridiagonal::<N>::zeros(nodes);
        for k in 0..nodes {
            for i in 0..N {
                for j in 0..N {
                    a.diag_mut(k)[i][j] = rng.c() * if i == j { 1e-3 } else { 1.0 };
                    if k + 1 < nodes {
                        a.upper_mut(k)[i][j] = rng.c() * 3.0;
                        a.lower_mut(k)[i][j] = rng.c();
                    }
                }
            }
        }
        a
    }

    fn check<const N: usize>(nodes: usize, rng: &mut Lcg) {
        let a = random::<N>(nodes, rng);
        let n = a.dim();
        let b: Vec<Complex64> = (0..n).map(|_| rng.c()).collect();
        let mut lu = BandLu::new::<N>(nodes);
        lu.factor(&a).unwrap();
        let mut x = b.clone();
        lu.solve_in_place(&mut x);
        let dense: DMatrix<Complex64> = a.to_dense();
        let xd = dense
            .clone()
            .lu()
            .solve(&DVector::from_vec(b.clone()))
            .unwrap();
        let xn = xd.norm();
        for k in 0..n {
            assert!(
                (x[k] - xd[k]).norm() <= 1e-9 * xn,
                "N={N} nodes={nodes} k={k}: {} vs {}",
                x[k],
                xd[k]
            );
        }
        let mut r = vec![Complex64::new(0.0, 0.0); n];
        a.mul_vec(&x, &mut r);
        let res: f64 = r
            .iter()
            .zip(&b)
            .map(|(y, f)| (y - f).norm_sqr())
            .sum::<f64>()
            .sqrt();
        // Normwise backward error: what backward stability promises, whatever the conditioning.
        let bn: f64 = b.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        let an = dense.norm();
        let back = res / (an * xn + bn);
        assert!(back < 1e-14, "backward error {back}");
    }

    #[test]
    fn agrees_with_dense_lu_on_random_systems() {
        let mut rng = Lcg(2026);
        for nodes in [1, 2, 3, 7, 20] {
            for _ in 0..5 {
                check::<2>(nodes, &mut rng);
                check::<4>(nodes, &mut rng);
            }
        }
    }

    #[test]
    fn determinant_matches_dense() {
        let mut rng = Lcg(99);
        let a = random::<2>(6, &mut rng);
        let mut lu = BandLu::new::<2>(6);
        assert!(lu.determinant().is_none());
        lu.factor(&a).unwrap();
        let (phase, lg) = lu.determinant().unwrap();
        let det = phase * 10f64.powf(lg);
        let dense = a.to_dense().determinant();
        assert!(
            (det - dense).norm() <= 1e-10 * dense.norm(),
            "{det} vs {dense}"
        );
    }

    #[test]
    fn singular_matrix_is_an_error() {
        let mut a = BlockTridiagonal::<2>::zeros(3);
        for k in 0..3 {
            a.diag_mut(k)[0][0] = Complex64::new(2.0, 0.0);
            a.diag_mut(k)[1][1] = Complex64::new(1.0, 0.0);
        }
        // Rows of DOF 2 and 3 made equal to each other.
        a.diag_mut(1)[1][0] = Complex64::new(2.0, 0.0);
        a.diag_mut(1)[0][1] = Complex64::new(1.0, 0.0);
        let mut lu = BandLu::new::<2>(3);
        assert!(matches!(lu.factor(&a), Err(LuError::Singular { .. })));
    }

    #[test]
    fn non_finite_entry_is_an_error() {
        let mut a = BlockTridiagonal::<2>::zeros(2);
        a.diag_mut(1)[1][1] = Complex64::new(f64::INFINITY, 0.0);
        let mut lu = BandLu::new::<2>(2);
        assert_eq!(lu.factor(&a), Err(LuError::NonFinite));
    }
}

//! Block-tridiagonal storage of a global dynamic stiffness matrix.
//!
//! A shaft line couples each node only with its two neighbours, so the global matrix is
//! block-tridiagonal: one `N x N` diagonal block a node and two off-diagonal blocks an element.
//! Memory and every operation here are linear in the number of elements.

use nalgebra::DMatrix;
use num_complex::Complex64;

/// One `N x N` complex block, row-major (`block[row][col]`).
pub type Block<const N: usize> = [[Complex64; N]; N];

/// The zero block.
pub(crate) const fn zero_block<const N: usize>() -> Block<N> {
    [[Complex64::new(0.0, 0.0); N]; N]
}

/// A square block-tridiagonal complex matrix with `N` degrees of freedom a node.
///
/// Global degree of freedom `N * node + local` is `local` of `node`. `upper[e]` is the block
/// (row node `e`, column node `e + 1`) and `lower[e]` the block (row `e + 1`, column `e`) of
/// element `e`. Units are those of the dynamic stiffness: N/m, N, N m by entry.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockTridiagonal<const N: usize> {
    diag: Vec<Block<N>>,
    upper: Vec<Block<N>>,
    lower: Vec<Block<N>>,
}

impl<const N: usize> BlockTridiagonal<N> {
    /// A zero matrix for `nodes` nodes (at least one).
    pub fn zeros(nodes: usize) -> Self {
        let nodes = nodes.max(1);
        BlockTridiagonal {
            diag: vec![zero_block(); nodes],
            upper: vec![zero_block(); nodes - 1],
            lower: vec![zero_block(); nodes - 1],
        }
    }

    /// Number of nodes (block rows).
    pub fn nodes(&self) -> usize {
        self.diag.len()
    }

    /// Number of degrees of freedom (`N * nodes`).
    pub fn dim(&self) -> usize {
        N * self.diag.len()
    }

    /// Sets every entry to zero, keeping the storage.
    pub fn set_zero(&mut self) {
        for b in self
            .diag
            .iter_mut()
            .chain(self.upper.iter_mut())
            .chain(self.lower.iter_mut())
        {
            *b = zero_block();
        }
    }

    /// `A <- S A S` with `S = diag(s)` (`s.len() == dim()`, positive entries): a congruence,
    /// so the inertia is unchanged (Sylvester) and the determinant changes by the constant
    /// positive factor `prod s_i^2`.
    pub fn scale_symmetric(&mut self, s: &[f64]) {
        let nodes = self.diag.len();
        for k in 0..nodes {
            let sk = &s[N * k..N * (k + 1)];
            for (i, row) in self.diag[k].iter_mut().enumerate() {
                for (j, a) in row.iter_mut().enumerate() {
                    *a *= sk[i] * sk[j];
                }
            }
            if k + 1 < nodes {
                let sn = &s[N * (k + 1)..N * (k + 2)];
                for (i, row) in self.upper[k].iter_mut().enumerate() {
                    for (j, a) in row.iter_mut().enumerate() {
                        *a *= sk[i] * sn[j];
                    }
                }
                for (i, row) in self.lower[k].iter_mut().enumerate() {
                    for (j, a) in row.iter_mut().enumerate() {
                        *a *= sn[i] * sk[j];
                    }
                }
            }
        }
    }

    /// The diagonal block of `node`.
    pub fn diag(&self, node: usize) -> &Block<N> {
        &self.diag[node]
    }

    /// The diagonal block of `node`, mutable.
    pub fn diag_mut(&mut self, node: usize) -> &mut Block<N> {
        &mut self.diag[node]
    }

    /// The block (node `element`, node `element + 1`).
    pub fn upper(&self, element: usize) -> &Block<N> {
        &self.upper[element]
    }

    /// The block (node `element`, node `element + 1`), mutable.
    pub fn upper_mut(&mut self, element: usize) -> &mut Block<N> {
        &mut self.upper[element]
    }

    /// The block (node `element + 1`, node `element`).
    pub fn lower(&self, element: usize) -> &Block<N> {
        &self.lower[element]
    }

    /// The block (node `element + 1`, node `element`), mutable.
    pub fn lower_mut(&mut self, element: usize) -> &mut Block<N> {
        &mut self.lower[element]
    }

    /// Entry `(row, col)` in global degree-of-freedom numbering; zero outside the band.
    pub fn get(&self, row: usize, col: usize) -> Complex64 {
        let (rn, ri) = (row / N, row % N);
        let (cn, ci) = (col / N, col % N);
        if rn == cn {
            self.diag[rn][ri][ci]
        } else if cn == rn + 1 {
            self.upper[rn][ri][ci]
        } else if rn == cn + 1 {
            self.lower[cn][ri][ci]
        } else {
            Complex64::new(0.0, 0.0)
        }
    }

    /// Makes local degree of freedom `local` of `node` a prescribed (zero) one: its row and
    /// column are cleared and the diagonal entry set to 1. The identity row adds a positive
    /// eigenvalue 1 and decouples the DOF, so it neither changes the solution of the remaining
    /// DOFs nor the count of negative eigenvalues (Sylvester inertia) of the reduced matrix.
    pub fn eliminate_dof(&mut self, node: usize, local: usize) {
        let zero = Complex64::new(0.0, 0.0);
        for j in 0..N {
            self.diag[node][local][j] = zero;
            self.diag[node][j][local] = zero;
        }
        if node + 1 < self.diag.len() {
            for j in 0..N {
                self.upper[node][local][j] = zero;
                self.lower[node][j][local] = zero;
            }
        }
        if node > 0 {
            for j in 0..N {
                self.lower[node - 1][local][j] = zero;
                self.upper[node - 1][j][local] = zero;
            }
        }
        self.diag[node][local][local] = Complex64::new(1.0, 0.0);
    }

    /// `y = A x`. Both slices must have length [`Self::dim`].
    pub fn mul_vec(&self, x: &[Complex64], y: &mut [Complex64]) {
        let nodes = self.diag.len();
        for n in 0..nodes {
            for i in 0..N {
                let mut s = Complex64::new(0.0, 0.0);
                for j in 0..N {
                    s += self.diag[n][i][j] * x[N * n + j];
                }
                if n + 1 < nodes {
                    for j in 0..N {
                        s += self.upper[n][i][j] * x[N * (n + 1) + j];
                    }
                }
                if n > 0 {
                    for j in 0..N {
                        s += self.lower[n - 1][i][j] * x[N * (n - 1) + j];
                    }
                }
                y[N * n + i] = s;
            }
        }
    }

    /// The largest absolute value of an entry.
    pub fn max_abs(&self) -> f64 {
        self.diag
            .iter()
            .chain(self.upper.iter())
            .chain(self.lower.iter())
            .flat_map(|b| b.iter().flatten())
            .fold(0.0, |m, z| m.max(z.norm()))
    }

    /// The largest `|re| + |im|` of an entry: a cheap norm (no `hypot`) within `sqrt 2` of
    /// the largest modulus.
    pub fn max_abs_cabs1(&self) -> f64 {
        self.diag
            .iter()
            .chain(self.upper.iter())
            .chain(self.lower.iter())
            .flat_map(|b| b.iter().flatten())
            .fold(0.0, |m, z| m.max(z.re.abs() + z.im.abs()))
    }

    /// The row-sum norm with `|re| + |im|` entries (`||A||_inf` within a factor `sqrt 2`).
    pub fn inf_norm_cabs1(&self) -> f64 {
        let nodes = self.diag.len();
        let mut best = 0.0f64;
        for n in 0..nodes {
            for i in 0..N {
                let mut s = 0.0;
                for j in 0..N {
                    let z = self.diag[n][i][j];
                    s += z.re.abs() + z.im.abs();
                    if n + 1 < nodes {
                        let z = self.upper[n][i][j];
                        s += z.re.abs() + z.im.abs();
                    }
                    if n > 0 {
                        let z = self.lower[n - 1][i][j];
                        s += z.re.abs() + z.im.abs();
                    }
                }
                best = best.max(s);
            }
        }
        best
    }

    /// The Frobenius norm `sqrt(sum |a_ij|^2)`, scaled against overflow.
    pub fn frobenius_norm(&self) -> f64 {
        let m = self.max_abs();
        if m == 0.0 || !m.is_finite() {
            return m;
        }
        let s: f64 = self
            .diag
            .iter()
            .chain(self.upper.iter())
            .chain(self.lower.iter())
            .flat_map(|b| b.iter().flatten())
            .map(|z| (z / m).norm_sqr())
            .sum();
        m * s.sqrt()
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.diag
            .iter()
            .chain(self.upper.iter())
            .chain(self.lower.iter())
            .flat_map(|b| b.iter().flatten())
            .all(|z| z.re.is_finite() && z.im.is_finite())
    }

    /// Whether `A = A^H` to within `rel_tol` times the largest entry.
    // Indexed loops: measured 3 % fewer instructions for the whole Campbell run than the
    // iterator form (the constant bounds unroll).
    #[allow(clippy::needless_range_loop)]
    pub fn is_hermitian(&self, rel_tol: f64) -> bool {
        // Squared moduli throughout, and one pass for the largest entry and the largest
        // asymmetry (it runs before every inertia count); a NaN anywhere fails.
        let (mut max_sq, mut diff_sq, mut nan) = (0.0f64, 0.0f64, false);
        let mut see = |z: Complex64, w: Complex64| {
            let (a, b, d) = (z.norm_sqr(), w.norm_sqr(), (z - w.conj()).norm_sqr());
            nan |= d.is_nan();
            max_sq = max_sq.max(a).max(b);
            diff_sq = diff_sq.max(d);
        };
        for b in &self.diag {
            for i in 0..N {
                for j in i..N {
                    see(b[i][j], b[j][i]);
                }
            }
        }
        for (u, l) in self.upper.iter().zip(&self.lower) {
            for i in 0..N {
                for j in 0..N {
                    see(u[i][j], l[j][i]);
                }
            }
        }
        !nan && diff_sq <= rel_tol * rel_tol * max_sq
    }

    /// Whether `A = A^T` (complex symmetric) to within `rel_tol` times the largest entry.
    pub fn is_symmetric(&self, rel_tol: f64) -> bool {
        let tol = rel_tol * self.max_abs();
        let diag_ok = self
            .diag
            .iter()
            .all(|b| (0..N).all(|i| (0..N).all(|j| (b[i][j] - b[j][i]).norm() <= tol)));
        let off_ok = self
            .upper
            .iter()
            .zip(&self.lower)
            .all(|(u, l)| (0..N).all(|i| (0..N).all(|j| (u[i][j] - l[j][i]).norm() <= tol)));
        diag_ok && off_ok
    }

    /// The dense `dim x dim` matrix, for tests and debugging only (quadratic memory).
    pub fn to_dense(&self) -> DMatrix<Complex64> {
        let d = self.dim();
        DMatrix::from_fn(d, d, |r, c| self.get(r, c))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    fn sample() -> BlockTridiagonal<2> {
        let mut a = BlockTridiagonal::<2>::zeros(3);
        let mut v = 1.0;
        for n in 0..3 {
            for i in 0..2 {
                for j in 0..2 {
                    a.diag_mut(n)[i][j] = c(v, -v / 3.0);
                    v += 1.0;
                    if n < 2 {
                        a.upper_mut(n)[i][j] = c(-v, 0.5);
                        a.lower_mut(n)[i][j] = c(v * 0.25, 2.0);
                        v += 1.0;
                    }
                }
            }
        }
        a
    }

    #[test]
    fn dense_and_matvec_agree() {
        let a = sample();
        let d = a.to_dense();
        assert_eq!(d[(0, 2)], a.upper(0)[0][0]);
        assert_eq!(d[(5, 3)], a.lower(1)[1][1]);
        assert_eq!(d[(0, 4)], c(0.0, 0.0));
        let x: Vec<Complex64> = (0..6).map(|k| c(k as f64 - 2.0, 0.3 * k as f64)).collect();
        let mut y = vec![c(0.0, 0.0); 6];
        a.mul_vec(&x, &mut y);
        let yd = &d * nalgebra::DVector::from_vec(x.clone());
        for k in 0..6 {
            assert!((y[k] - yd[k]).norm() <= 1e-12 * yd[k].norm().max(1.0));
        }
    }

    #[test]
    fn elimination_leaves_identity_row_and_column() {
        let mut a = sample();
        a.eliminate_dof(1, 0);
        let d = a.to_dense();
        for k in 0..6 {
            let expect = if k == 2 { c(1.0, 0.0) } else { c(0.0, 0.0) };
            assert_eq!(d[(2, k)], expect);
            assert_eq!(d[(k, 2)], expect);
        }
    }
}

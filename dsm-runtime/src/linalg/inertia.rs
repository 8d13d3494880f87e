//! Sylvester inertia of a Hermitian block-tridiagonal matrix by block `LDL^H`.
//!
//! `A = L D L^H` with block-diagonal `D`: `D_0 = A_00`,
//! `D_{k+1} = A_{k+1,k+1} - A_{k+1,k} D_k^{-1} A_{k,k+1}`. By Sylvester's law of inertia (and
//! Haynsworth's Schur-complement additivity) the counts of negative, zero and positive
//! eigenvalues of `A` are the sums over the pivot blocks `D_k`. Each `D_k` (at most 4x4) is
//! factorised `L B L^H` with Bunch-Kaufman symmetric-indefinite pivoting inside the block,
//! which gives its inertia (Sylvester again) and `D_k^-1 U_k` in one pass. There is no pivoting between nodes, so a singular
//! intermediate pivot block is reported as a breakdown instead of being worked around; this is
//! the Wittrick-Williams count `s(K)` of docs/theory.md section 8.
// Index loops mirror the matrix formulas; iterator chains would obscure them.
#![allow(clippy::needless_range_loop)]

use crate::assembly::{zero_block, Block, BlockTridiagonal, GlobalMatrix};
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

/// Sign counts of one pivot block and the Schur-complement term `U^H D^-1 U`, from its
/// pivoted `LDL^H` factorisation.
struct PivotBlock<const N: usize> {
    negative: usize,
    zero: usize,
    positive: usize,
    /// Smallest |1x1 pivot or eigenvalue of a 2x2 pivot| over the block's Frobenius norm.
    ratio: f64,
    /// `U^H D^-1 U`, exactly Hermitian (zero without `U`; meaningless when `zero > 0`).
    schur: Block<N>,
    /// `det D` as the product of the pivots (1x1 pivots and 2x2 determinants); zero with a
    /// zero pivot.
    det: f64,
}

#[inline]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// Bunch-Kaufman's pivot threshold `(1 + sqrt 17)/8`: it bounds the element growth of the
/// symmetric-indefinite factorisation, which makes it backward stable.
const BUNCH_KAUFMAN_ALPHA: f64 = 0.640_388_203_202_208_4;

/// Symmetric-indefinite `P D P^T = L B L^H` (Bunch-Kaufman partial pivoting, 1x1 and 2x2
/// pivots) of the Hermitian block `d`, applied to the right-hand sides `u` on the way, giving
/// `W = L^-1 P U` and the next Schur complement's term `U^H D^-1 U = W^H B^-1 W` (its upper
/// triangle, mirrored: no back substitution, no permutation, half the products of `U^H X`).
///
/// By Sylvester's law the inertia of `d` is that of the block-diagonal `B`: a 1x1 pivot
/// counts by its sign, a 2x2 pivot by the signs of its two eigenvalues (closed form). The
/// factorisation is backward stable, so the counts are those of a matrix within a few `eps`
/// of `d`, like those of an eigensolver; a pivot below `N eps max|d_ij|` is counted as zero.
/// About `N^3/6` multiply-adds plus `N^2` a right-hand side, against several Jacobi sweeps
/// of `O(N^3)` each for an eigendecomposition.
#[inline]
fn pivoted_ldl<const N: usize>(mut d: Block<N>, upper: Option<&Block<N>>) -> PivotBlock<N> {
    let mut u = upper.copied().unwrap_or_else(zero_block::<N>);
    // The largest entry is at most the spectral radius: the zero band is no wider than an
    // eigensolver's `N eps max|w|`. One pass for both.
    let (mut sum_sq, mut biggest_sq) = (0.0f64, 0.0f64);
    for z in d.iter().flatten() {
        let s = z.norm_sqr();
        sum_sq += s;
        if s > biggest_sq {
            biggest_sq = s;
        }
    }
    let norm = sum_sq.sqrt();
    let biggest = biggest_sq.sqrt();
    let tol = (N as f64) * f64::EPSILON * biggest;
    let mut perm = [0usize; N];
    for (i, p) in perm.iter_mut().enumerate() {
        *p = i;
    }
    let mut l = zero_block::<N>();
    // Pivot size at each leading index (1 or 2; 0 for the second row of a 2x2 pivot).
    let mut size = [0usize; N];
    let (mut negative, mut zero, mut positive) = (0, 0, 0);
    let mut smallest = f64::INFINITY;
    let mut det_product = 1.0f64;
    let swap = |d: &mut Block<N>,
                u: &mut Block<N>,
                l: &mut Block<N>,
                perm: &mut [usize; N],
                i: usize,
                j: usize| {
        if i == j {
            return;
        }
        d.swap(i, j);
        for row in d.iter_mut() {
            row.swap(i, j);
        }
        u.swap(i, j);
        l.swap(i, j);
        perm.swap(i, j);
    };
    let mut k = 0;
    while k < N {
        // Magnitudes `|re| + |im|` for the pivot choice, as LAPACK's zhetrf: no hypot.
        let akk = d[k][k].re.abs();
        let (mut colmax, mut r) = (0.0f64, k);
        for i in k + 1..N {
            let v = cabs1(d[i][k]);
            if v > colmax {
                colmax = v;
                r = i;
            }
        }
        let two = if akk >= BUNCH_KAUFMAN_ALPHA * colmax || colmax == 0.0 {
            false
        } else {
            let mut rowmax = 0.0f64;
            for j in k..N {
                if j != r {
                    rowmax = rowmax.max(cabs1(d[j][r]));
                }
            }
            if akk * rowmax >= BUNCH_KAUFMAN_ALPHA * colmax * colmax {
                false
            } else if d[r][r].re.abs() >= BUNCH_KAUFMAN_ALPHA * rowmax {
                swap(&mut d, &mut u, &mut l, &mut perm, k, r);
                false
            } else {
                swap(&mut d, &mut u, &mut l, &mut perm, k + 1, r);
                true
            }
        };
        if !two {
            let p = d[k][k].re;
            det_product *= p;
            smallest = smallest.min(p.abs());
            if p.abs() <= tol {
                zero += 1;
                // Singular pivot: nothing to eliminate with; the caller reports it.
                size[k] = 1;
                k += 1;
                continue;
            } else if p < 0.0 {
                negative += 1;
            } else {
                positive += 1;
            }
            let inv = 1.0 / p;
            for i in k + 1..N {
                l[i][k] = d[i][k] * inv;
            }
            for i in k + 1..N {
                for j in k + 1..N {
                    let v = l[i][k] * d[k][j];
                    d[i][j] -= v;
                }
                for c in 0..N {
                    let v = l[i][k] * u[k][c];
                    u[i][c] -= v;
                }
            }
            size[k] = 1;
            k += 1;
        } else {
            let (a, b, c) = (d[k][k].re, d[k][k + 1], d[k + 1][k + 1].re);
            let det = a * c - b.norm_sqr();
            det_product *= det;
            // Eigenvalues of the 2x2 pivot: mean +- radius, the smaller one from the determinant.
            let mean = 0.5 * (a + c);
            let radius = (0.5 * (a - c)).hypot(b.norm());
            let big = if mean >= 0.0 {
                mean + radius
            } else {
                mean - radius
            };
            let small = if big != 0.0 { det / big } else { 0.0 };
            for e in [big, small] {
                smallest = smallest.min(e.abs());
                if e.abs() <= tol {
                    zero += 1;
                } else if e < 0.0 {
                    negative += 1;
                } else {
                    positive += 1;
                }
            }
            if small.abs() <= tol || big.abs() <= tol {
                size[k] = 2;
                k += 2;
                continue;
            }
            // E^-1 = [[c, -b], [-conj b, a]] / det.
            let inv_det = 1.0 / det;
            for i in k + 2..N {
                let (x, y) = (d[i][k], d[i][k + 1]);
                l[i][k] = (x * c - y * b.conj()) * inv_det;
                l[i][k + 1] = (y * a - x * b) * inv_det;
            }
            for i in k + 2..N {
                for j in k + 2..N {
                    let v = l[i][k] * d[k][j] + l[i][k + 1] * d[k + 1][j];
                    d[i][j] -= v;
                }
                for col in 0..N {
                    let v = l[i][k] * u[k][col] + l[i][k + 1] * u[k + 1][col];
                    u[i][col] -= v;
                }
            }
            size[k] = 2;
            k += 2;
        }
    }
    let ratio = if norm > 0.0 { smallest / norm } else { 0.0 };
    if zero > 0 || upper.is_none() {
        return PivotBlock {
            negative,
            zero,
            positive,
            ratio,
            schur: zero_block::<N>(),
            det: if zero > 0 { 0.0 } else { det_product },
        };
    }
    // u now holds W = L^-1 P U; Z = B^-1 W, then W^H Z.
    let w = u;
    let mut k = 0;
    while k < N {
        if size[k] == 1 {
            let inv = 1.0 / d[k][k].re;
            for col in 0..N {
                u[k][col] *= inv;
            }
            k += 1;
        } else {
            let (a, b, c) = (d[k][k].re, d[k][k + 1], d[k + 1][k + 1].re);
            let inv_det = 1.0 / (a * c - b.norm_sqr());
            for col in 0..N {
                let (x, y) = (u[k][col], u[k + 1][col]);
                u[k][col] = (x * c - y * b) * inv_det;
                u[k + 1][col] = (y * a - x * b.conj()) * inv_det;
            }
            k += 2;
        }
    }
    let mut schur = zero_block::<N>();
    for i in 0..N {
        for j in i..N {
            let mut acc = Complex64::new(0.0, 0.0);
            for m in 0..N {
                acc += w[m][i].conj() * u[m][j];
            }
            schur[i][j] = acc;
        }
        schur[i][i].im = 0.0;
        for j in 0..i {
            schur[i][j] = schur[j][i].conj();
        }
    }
    PivotBlock {
        negative,
        zero,
        positive,
        ratio,
        schur,
        det: det_product,
    }
}

/// The inertia and the determinant of a Hermitian block-tridiagonal matrix from one block
/// `LDL^H` ([`BlockTridiagonal::ldl`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LdlSummary {
    /// The Sylvester inertia (as [`BlockTridiagonal::inertia`]).
    pub inertia: Inertia,
    /// Sign of the determinant (`0` only when it is exactly zero). A last pivot block that
    /// is singular to the inertia's threshold ([`Inertia::zero`] `> 0`) still contributes
    /// its determinant (by an LU with partial pivoting of that block).
    pub det_sign: f64,
    /// `log10 |det|` (`-inf` when it is exactly zero).
    pub det_log10: f64,
}

/// The block `LDL^H` of the last [`BlockTridiagonal::ldl`] call, kept for solves: the
/// (Hermitian part of the) pivot blocks `D_k`, whose LU factors are made on the first solve
/// (most factorisations are never solved with).
#[derive(Debug, Clone)]
pub(crate) struct LdlFactors<const N: usize> {
    pivots: Vec<Block<N>>,
    /// LU factors (partial pivoting) of `D_k`, computed on the first solve after a
    /// factorisation.
    lus: Vec<(Block<N>, [usize; N])>,
    inverted: bool,
}

impl<const N: usize> LdlFactors<N> {
    /// Storage for `nodes` nodes.
    pub fn new(nodes: usize) -> Self {
        let nodes = nodes.max(1);
        LdlFactors {
            pivots: vec![zero_block(); nodes],
            lus: vec![(zero_block(), [0; N]); nodes],
            inverted: false,
        }
    }

    /// Solves `A x = b` in place for the matrix `a` last factorised into `self` (block
    /// `L D U` with `L_{k+1,k} = A_{k+1,k} D_k^-1`, `U_{k,k+1} = D_k^-1 A_{k,k+1}`). `None` if a pivot
    /// block is singular. No pivoting between nodes: meant for inverse iteration, whose
    /// result is judged by its residual, not for accurate solutions.
    pub fn solve_in_place(&mut self, a: &BlockTridiagonal<N>, b: &mut [Complex64]) -> Option<()> {
        let nodes = a.nodes();
        if self.pivots.len() != nodes || b.len() != N * nodes {
            return None;
        }
        if !self.inverted {
            for k in 0..nodes {
                self.lus[k] = lu_factor(&self.pivots[k])?;
            }
            self.inverted = true;
        }
        // Forward: y_{k+1} = b_{k+1} - A_{k+1,k} D_k^-1 y_k, keeping w_k = D_k^-1 y_k in b.
        for k in 0..nodes {
            let mut y = [Complex64::new(0.0, 0.0); N];
            y.copy_from_slice(&b[N * k..N * k + N]);
            if k > 0 {
                let l = a.lower(k - 1);
                for i in 0..N {
                    for j in 0..N {
                        y[i] -= l[i][j] * b[N * (k - 1) + j];
                    }
                }
            }
            lu_solve(&self.lus[k], &mut y);
            b[N * k..N * k + N].copy_from_slice(&y);
        }
        // Backward: x_k = w_k - D_k^-1 (A_{k,k+1} x_{k+1}) (one block solve a node instead of
        // forming D_k^-1 A_{k,k+1}, which takes four).
        for k in (0..nodes.saturating_sub(1)).rev() {
            let u = a.upper(k);
            let mut t = [Complex64::new(0.0, 0.0); N];
            for i in 0..N {
                for j in 0..N {
                    t[i] += u[i][j] * b[N * (k + 1) + j];
                }
            }
            lu_solve(&self.lus[k], &mut t);
            for i in 0..N {
                b[N * k + i] -= t[i];
            }
        }
        b.iter().all(|z| z.is_finite()).then_some(())
    }
}

impl<const N: usize> BlockTridiagonal<N> {
    /// The Sylvester inertia of this Hermitian matrix, by block `LDL^H` without pivoting
    /// between nodes. Rigidly supported DOFs (identity rows) count as positive; subtract their
    /// number from [`Inertia::positive`] if needed. Does not allocate.
    ///
    /// Errors: [`InertiaError::NotHermitian`] (relative tolerance `1e-10`), and
    /// [`InertiaError::Breakdown`] when an intermediate pivot block is singular.
    pub fn inertia(&self) -> Result<Inertia, InertiaError> {
        self.factor(None).map(|s| s.inertia)
    }

    /// The inertia (exactly as [`Self::inertia`]) and the determinant of this Hermitian
    /// matrix from the same factorisation: `det A = prod_k det D_k`.
    pub fn ldl(&self) -> Result<LdlSummary, InertiaError> {
        self.factor(None)
    }

    /// As [`Self::ldl`], keeping the factors for [`LdlFactors::solve_in_place`].
    pub(crate) fn ldl_into(&self, factors: &mut LdlFactors<N>) -> Result<LdlSummary, InertiaError> {
        self.factor(Some(factors))
    }

    fn factor(&self, mut keep: Option<&mut LdlFactors<N>>) -> Result<LdlSummary, InertiaError> {
        if !hermitian_within(self, 1e-10) {
            return Err(InertiaError::NotHermitian);
        }
        let nodes = self.nodes();
        if let Some(f) = keep.as_deref_mut() {
            if f.pivots.len() != nodes {
                *f = LdlFactors::new(nodes);
            }
            f.inverted = false;
        }
        let mut out = Inertia::default();
        // |det| as `mantissa 10^log`, one logarithm per ~1e150 of range instead of one a node.
        let (mut sign, mut log, mut mantissa) = (1.0f64, 0.0f64, 1.0f64);
        let mut d = *self.diag(0);
        for k in 0..nodes {
            hermitize(&mut d);
            let last = k + 1 == nodes;
            let p = pivoted_ldl(d, (!last).then(|| self.upper(k)));
            if p.zero > 0 && !last {
                return Err(InertiaError::Breakdown {
                    node: k,
                    ratio: p.ratio,
                });
            }
            out.negative += p.negative;
            out.zero += p.zero;
            out.positive += p.positive;
            // A last block singular to the count's threshold still has a determinant, which
            // a root polisher needs to rounding: from an LU with partial pivoting.
            let det = if p.zero > 0 { hermitian_det(&d) } else { p.det };
            if det == 0.0 {
                sign = 0.0;
                log = f64::NEG_INFINITY;
            } else {
                sign *= det.signum();
                let m = det.abs();
                if (1e-100..=1e100).contains(&m) {
                    mantissa *= m;
                    if !(1e-150..=1e150).contains(&mantissa) {
                        log += mantissa.log10();
                        mantissa = 1.0;
                    }
                } else {
                    log += m.log10();
                }
            }
            if let Some(f) = keep.as_deref_mut() {
                f.pivots[k] = d;
            }
            if last {
                break;
            }
            // D_next = A_{k+1} - U^H D^-1 U (the Hermitian form of A_{k+1,k} D^-1 U).
            d = *self.diag(k + 1);
            for i in 0..N {
                for j in 0..N {
                    d[i][j] -= p.schur[i][j];
                }
            }
        }
        Ok(LdlSummary {
            inertia: out,
            det_sign: sign,
            det_log10: log + mantissa.log10(),
        })
    }
}

/// LU factors of a block with partial pivoting (row `perm[i]` of the block is row `i` of
/// `L U`); `None` only for an exactly singular block (a pivot block singular to the
/// inertia's threshold, next to a root, is what inverse iteration wants to solve with).
fn lu_factor<const N: usize>(d: &Block<N>) -> Option<(Block<N>, [usize; N])> {
    let mut m = *d;
    let mut perm = [0usize; N];
    for (i, p) in perm.iter_mut().enumerate() {
        *p = i;
    }
    for k in 0..N {
        let (mut big, mut r) = (0.0f64, k);
        for (i, row) in m.iter().enumerate().skip(k) {
            if cabs1(row[k]) > big {
                big = cabs1(row[k]);
                r = i;
            }
        }
        if big == 0.0 || !big.is_finite() {
            return None;
        }
        m.swap(r, k);
        perm.swap(r, k);
        let inv = Complex64::new(1.0, 0.0) / m[k][k];
        for i in k + 1..N {
            let f = m[i][k] * inv;
            m[i][k] = f;
            for j in k + 1..N {
                let v = f * m[k][j];
                m[i][j] -= v;
            }
        }
    }
    Some((m, perm))
}

/// Solves `D y = b` in place with the factors of [`lu_factor`].
fn lu_solve<const N: usize>((m, perm): &(Block<N>, [usize; N]), y: &mut [Complex64; N]) {
    let b = *y;
    for i in 0..N {
        let mut s = b[perm[i]];
        for j in 0..i {
            s -= m[i][j] * y[j];
        }
        y[i] = s;
    }
    for i in (0..N).rev() {
        let mut s = y[i];
        for j in i + 1..N {
            s -= m[i][j] * y[j];
        }
        y[i] = s / m[i][i];
    }
}

/// The (real) determinant of a Hermitian block by Gaussian elimination with partial pivoting.
fn hermitian_det<const N: usize>(d: &Block<N>) -> f64 {
    let mut m = *d;
    let mut det = Complex64::new(1.0, 0.0);
    for k in 0..N {
        let (mut big, mut r) = (0.0f64, k);
        for (i, row) in m.iter().enumerate().skip(k) {
            if cabs1(row[k]) > big {
                big = cabs1(row[k]);
                r = i;
            }
        }
        if big == 0.0 {
            return 0.0;
        }
        if r != k {
            m.swap(r, k);
            det = -det;
        }
        let pivot = m[k][k];
        det *= pivot;
        for i in k + 1..N {
            let f = m[i][k] / pivot;
            for j in k + 1..N {
                let v = f * m[k][j];
                m[i][j] -= v;
            }
        }
    }
    det.re
}

/// Whether `a = a^H` to within `rel_tol` times its largest entry: exactly
/// [`BlockTridiagonal::is_hermitian`] (squared moduli, a NaN anywhere fails), with plain
/// comparisons for the maxima (NaNs are caught by the asymmetry, which any NaN entry makes
/// NaN), about half its instructions; it runs before every factorisation.
#[inline]
fn hermitian_within<const N: usize>(a: &BlockTridiagonal<N>, rel_tol: f64) -> bool {
    let (mut max_sq, mut diff_sq, mut nan) = (0.0f64, 0.0f64, false);
    let mut see = |z: Complex64, w: Complex64| {
        let (a, b, d) = (z.norm_sqr(), w.norm_sqr(), (z - w.conj()).norm_sqr());
        nan |= d.is_nan();
        let m = if a > b { a } else { b };
        if m > max_sq {
            max_sq = m;
        }
        if d > diff_sq {
            diff_sq = d;
        }
    };
    for k in 0..a.nodes() {
        let b = a.diag(k);
        for i in 0..N {
            for j in i..N {
                see(b[i][j], b[j][i]);
            }
        }
        if k + 1 < a.nodes() {
            let (u, l) = (a.upper(k), a.lower(k));
            for i in 0..N {
                for j in 0..N {
                    see(u[i][j], l[j][i]);
                }
            }
        }
    }
    !nan && diff_sq <= rel_tol * rel_tol * max_sq
}

/// Removes the rounding-level anti-Hermitian part of a pivot block.
#[inline]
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

/// Why the block `LDL^H` factorisation (Sylvester inertia) failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InertiaError {
    /// The matrix is not Hermitian (damping, cross-coupled stiffness in the complex form,
    /// non-symmetric bearings), so it has no real inertia.
    #[error(
        "the matrix is not Hermitian (damped or non-symmetric bearings?); its inertia is undefined"
    )]
    NotHermitian,
    /// A pivot block is (numerically) singular: the matrix is singular or the factorisation
    /// without pivoting between nodes broke down. Perturb the speed slightly and retry.
    #[error("block LDL^H breakdown at node {node}: pivot block singular to working precision (smallest |pivot| / block norm = {ratio:e})")]
    Breakdown {
        /// Node whose pivot block is singular.
        node: usize,
        /// Smallest |1x1 pivot or eigenvalue of a 2x2 pivot| of that block's `LDL^H`, over the
        /// block's Frobenius norm.
        ratio: f64,
    },
}

impl GlobalMatrix {
    /// Sylvester inertia of a Hermitian `K` (see [`BlockTridiagonal::inertia`]). Rigidly
    /// supported DOFs are identity rows and count among the positive eigenvalues.
    pub fn inertia(&self) -> Result<Inertia, InertiaError> {
        match self {
            GlobalMatrix::Complex(a) => a.inertia(),
            GlobalMatrix::RealPlane(a) => a.inertia(),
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

    /// The pivoted LDL^H of single blocks against nalgebra's dense eigenvalues and solve,
    /// including blocks with a zero diagonal (which need 2x2 pivots).
    #[test]
    fn pivoted_ldl_counts_and_solves_single_blocks() {
        let mut rng = Lcg(7);
        let mut two_by_two = 0;
        for trial in 0..200 {
            let mut d = *random_hermitian::<4>(1, (trial % 7) as f64 - 3.0, &mut rng).diag(0);
            if trial % 3 == 0 {
                for i in 0..4 {
                    d[i][i] = Complex64::new(0.0, 0.0);
                }
            }
            let mut u = zero_block::<4>();
            for row in u.iter_mut() {
                for z in row.iter_mut() {
                    *z = rng.c();
                }
            }
            let dd = DMatrix::from_fn(4, 4, |i, j| d[i][j]);
            let ud = DMatrix::from_fn(4, 4, |i, j| u[i][j]);
            let eig = dd.clone().symmetric_eigen();
            let neg = eig.eigenvalues.iter().filter(|&&x| x < 0.0).count();
            let p = pivoted_ldl(d, Some(&u));
            assert_eq!(
                (p.negative, p.positive, p.zero),
                (neg, 4 - neg, 0),
                "trial {trial}"
            );
            let x = ud.adjoint() * dd.lu().solve(&ud).unwrap();
            for i in 0..4 {
                for j in 0..4 {
                    assert!(
                        (p.schur[i][j] - x[(i, j)]).norm() < 1e-10 * (1.0 + x[(i, j)].norm()),
                        "trial {trial} ({i},{j}): {} vs {}",
                        p.schur[i][j],
                        x[(i, j)]
                    );
                }
            }
            if trial % 3 == 0 {
                two_by_two += 1;
            }
        }
        assert!(two_by_two > 0);
    }

    #[test]
    fn singular_block_has_a_zero_pivot() {
        // Rank 1: v v^H with v = (1, 2i, -1).
        let v = [
            Complex64::new(1.0, 0.0),
            Complex64::new(0.0, 2.0),
            Complex64::new(-1.0, 0.0),
        ];
        let mut d = zero_block::<3>();
        for i in 0..3 {
            for j in 0..3 {
                d[i][j] = v[i] * v[j].conj();
            }
        }
        let p = pivoted_ldl(d, None);
        assert_eq!((p.negative, p.positive, p.zero), (0, 1, 2));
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

    /// Determinant and solve of the kept factorisation against nalgebra's dense LU.
    #[test]
    fn ldl_determinant_and_solve_match_dense_lu() {
        let mut rng = Lcg(11);
        for trial in 0..20 {
            let shift = (trial % 5) as f64 - 2.0;
            let a = random_hermitian::<4>(5, shift, &mut rng);
            let dense = a.to_dense();
            let lu = dense.clone().lu();
            let det = lu.determinant();
            let mut f = LdlFactors::<4>::new(5);
            let s = a
                .ldl_into(&mut f)
                .expect("no breakdown for random matrices");
            assert_eq!(s.inertia, a.inertia().unwrap());
            assert!(det.im.abs() < 1e-9 * det.norm(), "trial {trial}: {det}");
            assert_eq!(s.det_sign, det.re.signum(), "trial {trial}");
            assert!(
                (s.det_log10 - det.norm().log10()).abs() < 1e-10,
                "trial {trial}: {} vs {}",
                s.det_log10,
                det.norm().log10()
            );
            let b: Vec<Complex64> = (0..a.dim()).map(|_| rng.c()).collect();
            let x = lu.solve(&nalgebra::DVector::from_vec(b.clone())).unwrap();
            let mut y = b.clone();
            f.solve_in_place(&a, &mut y).unwrap();
            for i in 0..a.dim() {
                assert!(
                    (y[i] - x[i]).norm() < 1e-8 * (1.0 + x[i].norm()),
                    "trial {trial} [{i}]: {} vs {}",
                    y[i],
                    x[i]
                );
            }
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

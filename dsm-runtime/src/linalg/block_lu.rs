//! Block LU (the block Thomas algorithm) of a block-tridiagonal complex matrix, with partial
//! pivoting inside each diagonal block: the fast path of the response solver.
//!
//! It costs about `2.5 N^3` complex multiply-adds a node against `~2 N (2N-1)(4N-2)` for the
//! banded LU with pivoting across the band, and touches each block once. Its stability needs
//! the Schur complements to stay well conditioned, which is not guaranteed near resonances,
//! so the caller checks the normwise backward error of every solve and falls back to the
//! banded LU ([`super::band_lu::BandLu`]) when it is not at rounding level.

// Index loops mirror the block formulas; iterator chains would obscure them.
#![allow(clippy::needless_range_loop)]

use crate::assembly::BlockTridiagonal;
use num_complex::Complex64;

type Block<const N: usize> = [[Complex64; N]; N];

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

#[inline]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// A block pivot that vanished to working precision.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("block pivot vanished at node {node}")]
pub struct BlockPivotError {
    /// The node whose Schur complement is singular.
    pub node: usize,
}

/// What back substitution needs of one node: `X = S^-1 U` (S the Schur complement) and the
/// forward-substituted right-hand side.
#[derive(Debug, Clone, Copy)]
struct NodeFactor<const N: usize> {
    x: Block<N>,
    y: [Complex64; N],
    /// The same for the second right-hand side of [`BlockLu::solve_with_probe`].
    y2: [Complex64; N],
}

/// Reusable storage for the block LU of matrices with a fixed number of nodes.
#[derive(Debug, Clone)]
pub struct BlockLu<const N: usize> {
    f: Vec<NodeFactor<N>>,
}

impl<const N: usize> BlockLu<N> {
    /// Storage for `nodes` nodes.
    pub fn new(nodes: usize) -> Self {
        let z = NodeFactor {
            x: [[ZERO; N]; N],
            y: [ZERO; N],
            y2: [ZERO; N],
        };
        BlockLu { f: vec![z; nodes] }
    }

    /// Solves `A q = b` in place (`b` becomes `q`). Does not allocate.
    #[cfg(test)]
    pub fn solve(
        &mut self,
        a: &BlockTridiagonal<N>,
        b: &mut [Complex64],
    ) -> Result<(), BlockPivotError> {
        self.solve_impl(a, b, None)
    }

    /// As [`Self::solve`], also solving `A z = probe` in place with the same factorisation
    /// (a few per cent more work than one solve: the factorisation dominates). The response
    /// solver uses it for a condition estimate.
    pub fn solve_with_probe(
        &mut self,
        a: &BlockTridiagonal<N>,
        b: &mut [Complex64],
        probe: &mut [Complex64],
    ) -> Result<(), BlockPivotError> {
        self.solve_impl(a, b, Some(probe))
    }

    fn solve_impl(
        &mut self,
        a: &BlockTridiagonal<N>,
        b: &mut [Complex64],
        probe: Option<&mut [Complex64]>,
    ) -> Result<(), BlockPivotError> {
        let two = probe.is_some();
        let n = self.f.len();
        debug_assert_eq!(a.nodes(), n);
        let scale = a.max_abs_cabs1();
        let tiny = (N as f64) * f64::EPSILON * f64::EPSILON * scale;
        let mut s = *a.diag(0);
        for i in 0..n {
            // rhs = b_i - L_{i-1} y_{i-1}
            let mut rhs = [ZERO; N];
            rhs.copy_from_slice(&b[N * i..N * i + N]);
            if i > 0 {
                let l = a.lower(i - 1);
                let yp = &self.f[i - 1].y;
                for r in 0..N {
                    let mut acc = rhs[r];
                    for c in 0..N {
                        acc -= l[r][c] * yp[c];
                    }
                    rhs[r] = acc;
                }
            }
            let mut rhs2 = [ZERO; N];
            if let Some(p) = probe.as_deref() {
                rhs2.copy_from_slice(&p[N * i..N * i + N]);
                if i > 0 {
                    let l = a.lower(i - 1);
                    let yp = &self.f[i - 1].y2;
                    for r in 0..N {
                        let mut acc = rhs2[r];
                        for c in 0..N {
                            acc -= l[r][c] * yp[c];
                        }
                        rhs2[r] = acc;
                    }
                }
            }
            let last = i + 1 == n;
            // X_i = S_i^-1 U_i and y_i = S_i^-1 rhs together: Gaussian elimination with
            // partial pivoting on the augmented block [S_i | U_i | rhs], all right-hand sides
            // in one pass, with one reciprocal a pivot instead of a division an entry.
            let mut x = if last { [[ZERO; N]; N] } else { *a.upper(i) };
            let mut inv = [ZERO; N];
            for k in 0..N {
                let mut p = k;
                let mut best = cabs1(s[k][k]);
                for r in k + 1..N {
                    let v = cabs1(s[r][k]);
                    if v > best {
                        best = v;
                        p = r;
                    }
                }
                if !best.is_finite() || best <= tiny {
                    return Err(BlockPivotError { node: i });
                }
                if p != k {
                    s.swap(k, p);
                    x.swap(k, p);
                    rhs.swap(k, p);
                    rhs2.swap(k, p);
                }
                inv[k] = Complex64::new(1.0, 0.0) / s[k][k];
                for r in k + 1..N {
                    let l = s[r][k] * inv[k];
                    for c in k + 1..N {
                        let u = s[k][c];
                        s[r][c] -= l * u;
                    }
                    if !last {
                        for c in 0..N {
                            let u = x[k][c];
                            x[r][c] -= l * u;
                        }
                    }
                    let u = rhs[k];
                    rhs[r] -= l * u;
                    if two {
                        let u = rhs2[k];
                        rhs2[r] -= l * u;
                    }
                }
            }
            for r in (0..N).rev() {
                for c in r + 1..N {
                    let u = s[r][c];
                    if !last {
                        for j in 0..N {
                            let xc = x[c][j];
                            x[r][j] -= u * xc;
                        }
                    }
                    let yc = rhs[c];
                    rhs[r] -= u * yc;
                    if two {
                        let yc = rhs2[c];
                        rhs2[r] -= u * yc;
                    }
                }
                if !last {
                    for j in 0..N {
                        x[r][j] *= inv[r];
                    }
                }
                rhs[r] *= inv[r];
                rhs2[r] *= inv[r];
            }
            if !last {
                // S_{i+1} = D_{i+1} - L_i X_i.
                let l = a.lower(i);
                let d = a.diag(i + 1);
                for r in 0..N {
                    for c in 0..N {
                        let mut acc = d[r][c];
                        for k in 0..N {
                            acc -= l[r][k] * x[k][c];
                        }
                        s[r][c] = acc;
                    }
                }
            }
            self.f[i] = NodeFactor {
                x,
                y: rhs,
                y2: rhs2,
            };
        }
        // Back substitution: q_i = y_i - X_i q_{i+1}.
        b[N * (n - 1)..].copy_from_slice(&self.f[n - 1].y);
        for i in (0..n - 1).rev() {
            let f = &self.f[i];
            for r in 0..N {
                let mut acc = f.y[r];
                for c in 0..N {
                    acc -= f.x[r][c] * b[N * (i + 1) + c];
                }
                b[N * i + r] = acc;
            }
        }
        if let Some(p) = probe {
            p[N * (n - 1)..].copy_from_slice(&self.f[n - 1].y2);
            for i in (0..n - 1).rev() {
                let f = &self.f[i];
                for r in 0..N {
                    let mut acc = f.y2[r];
                    for c in 0..N {
                        acc -= f.x[r][c] * p[N * (i + 1) + c];
                    }
                    p[N * i + r] = acc;
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against a dense solve of a random block-tridiagonal system.
    #[test]
    fn solves_a_random_block_tridiagonal_system() {
        let nodes = 7;
        let mut a = BlockTridiagonal::<4>::zeros(nodes);
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        for n in 0..nodes {
            for i in 0..4 {
                for j in 0..4 {
                    a.diag_mut(n)[i][j] =
                        Complex64::new(rnd() + if i == j { 3.0 } else { 0.0 }, rnd());
                    if n + 1 < nodes {
                        a.upper_mut(n)[i][j] = Complex64::new(rnd(), rnd());
                        a.lower_mut(n)[i][j] = Complex64::new(rnd(), rnd());
                    }
                }
            }
        }
        let xs: Vec<Complex64> = (0..4 * nodes)
            .map(|k| Complex64::new(k as f64, 1.0 - k as f64))
            .collect();
        let mut b = vec![ZERO; 4 * nodes];
        a.mul_vec(&xs, &mut b);
        let mut lu = BlockLu::<4>::new(nodes);
        let mut probe = b.clone();
        let mut again = b.clone();
        lu.solve(&a, &mut b).unwrap();
        for (x, y) in xs.iter().zip(&b) {
            assert!((x - y).norm() < 1e-11 * (1.0 + x.norm()), "{x} {y}");
        }
        // The probe right-hand side gets the same answer, bit for bit, as a plain solve.
        lu.solve_with_probe(&a, &mut again, &mut probe).unwrap();
        assert_eq!(again, b);
        assert_eq!(probe, b);
    }
}

//! Block LU (block Thomas) factorisation of the damped real-plane stiffness, kept for many
//! solves and for the determinant: the fast path of every evaluation of `K(lambda)`.
//!
//! Why not always the banded LU: partial pivoting across the band costs about eight times
//! as many operations as the block elimination, and a damped eigenvalue search evaluates
//! `K` a few hundred times. Why not always the block LU: its pivoting is confined to each
//! diagonal block, so it loses accuracy where a Schur complement `S_i` (the stiffness of the
//! shaft to the left of node `i` with node `i` clamped on the right) is nearly singular.
//! That is detected: the growth `max|L_i| max|X_i| / max|D_(i+1)|` of each node's update
//! (`X_i = S_i^-1 U_i`) is at most a few tens when the elimination is benign, and becomes
//! large exactly when `S_i` is close to singular; above [`GROWTH_LIMIT`] the caller falls
//! back to the banded LU. The last Schur complement may be as singular as it likes (that is
//! the eigenvalue itself, where inverse iteration wants it).
// Index loops mirror the block formulas; iterator chains would obscure them.
#![allow(clippy::needless_range_loop)]

use crate::assembly::{BlockTridiagonal, PLANE_DOFS};
use num_complex::Complex64;

const N: usize = PLANE_DOFS;
type Block = [[Complex64; N]; N];
const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Largest accepted growth of a node update (see the module documentation): rounding errors
/// of the block elimination are then at most this factor above those of a backward-stable
/// LU of the same matrix.
pub(crate) const GROWTH_LIMIT: f64 = 1e3;

#[inline]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// The factors of one node: the LU of its Schur complement (unit lower part below the
/// diagonal, row interchanges in `piv`) and `X = S^-1 U`.
#[derive(Debug, Clone, Copy)]
struct NodeFactor {
    lu: Block,
    piv: [usize; N],
    x: Block,
}

/// Reusable storage for the block LU of the damped stiffness of a fixed number of nodes.
#[derive(Debug, Clone)]
pub(crate) struct BlockFactor {
    f: Vec<NodeFactor>,
    factored: bool,
}

impl BlockFactor {
    /// Storage for `nodes` nodes.
    pub(crate) fn new(nodes: usize) -> Self {
        let z = NodeFactor {
            lu: [[ZERO; N]; N],
            piv: [0; N],
            x: [[ZERO; N]; N],
        };
        BlockFactor {
            f: vec![z; nodes.max(1)],
            factored: false,
        }
    }

    /// Factorises `a`; returns `false` (and keeps nothing) if the elimination is not
    /// reliable: a growth above [`GROWTH_LIMIT`], or an exactly zero pivot before the last
    /// node. An exactly zero pivot in the last node is replaced by a tiny one (inverse
    /// iteration at an eigenvalue).
    pub(crate) fn factor(&mut self, a: &BlockTridiagonal<N>) -> bool {
        self.factored = false;
        let n = self.f.len();
        debug_assert_eq!(a.nodes(), n);
        let mut s = *a.diag(0);
        for i in 0..n {
            let last = i + 1 == n;
            let node = &mut self.f[i];
            // LU with partial pivoting of S_i, in place.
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
                if !best.is_finite() {
                    return false;
                }
                if best == 0.0 {
                    if !last {
                        return false;
                    }
                    s[k][k] = Complex64::new(f64::MIN_POSITIVE.sqrt(), 0.0);
                }
                node.piv[k] = p;
                if p != k {
                    s.swap(k, p);
                }
                let inv = Complex64::new(1.0, 0.0) / s[k][k];
                for r in k + 1..N {
                    let l = s[r][k] * inv;
                    s[r][k] = l;
                    for c in k + 1..N {
                        let u = s[k][c];
                        s[r][c] -= l * u;
                    }
                }
            }
            node.lu = s;
            if last {
                break;
            }
            // X_i = S_i^-1 U_i.
            let mut x = *a.upper(i);
            solve_lu(&node.lu, &node.piv, &mut x);
            node.x = x;
            // S_(i+1) = D_(i+1) - L_i X_i, with the growth of the update.
            let l = a.lower(i);
            let d = a.diag(i + 1);
            let (mut lmax, mut xmax, mut dmax) = (0.0f64, 0.0f64, 0.0f64);
            for r in 0..N {
                for c in 0..N {
                    lmax = lmax.max(cabs1(l[r][c]));
                    xmax = xmax.max(cabs1(x[r][c]));
                    dmax = dmax.max(cabs1(d[r][c]));
                }
            }
            // NaN fails this test too.
            let benign = lmax * xmax <= GROWTH_LIMIT * dmax;
            if !benign {
                return false;
            }
            let mut next = *d;
            for r in 0..N {
                for k in 0..N {
                    let lrk = l[r][k];
                    if lrk == ZERO {
                        continue;
                    }
                    for c in 0..N {
                        next[r][c] -= lrk * x[k][c];
                    }
                }
            }
            s = next;
        }
        self.factored = true;
        true
    }

    /// `det A` of the last successful factorisation as `(phase, log10 |det|)`.
    pub(crate) fn determinant(&self) -> Option<(Complex64, f64)> {
        if !self.factored {
            return None;
        }
        // The product of the pivots, renormalised now and then instead of a logarithm a
        // pivot.
        let mut prod = Complex64::new(1.0, 0.0);
        let mut log10_abs = 0.0;
        for node in &self.f {
            for k in 0..N {
                prod *= node.lu[k][k];
                if node.piv[k] != k {
                    prod = -prod;
                }
            }
            let r = prod.norm();
            if !(r.is_finite() && r > 0.0) {
                return None;
            }
            log10_abs += r.log10();
            prod /= r;
        }
        Some((prod, log10_abs))
    }

    /// Solves `A x = b` in place with the last successful factorisation of `a`.
    pub(crate) fn solve_in_place(&self, a: &BlockTridiagonal<N>, b: &mut [Complex64]) {
        debug_assert!(self.factored);
        let n = self.f.len();
        // Forward: y_i = S_i^-1 (b_i - L_(i-1) y_(i-1)).
        for i in 0..n {
            let mut rhs = [ZERO; N];
            rhs.copy_from_slice(&b[N * i..N * i + N]);
            if i > 0 {
                let l = a.lower(i - 1);
                for r in 0..N {
                    let mut acc = rhs[r];
                    for c in 0..N {
                        acc -= l[r][c] * b[N * (i - 1) + c];
                    }
                    rhs[r] = acc;
                }
            }
            let node = &self.f[i];
            solve_lu_vec(&node.lu, &node.piv, &mut rhs);
            b[N * i..N * i + N].copy_from_slice(&rhs);
        }
        // Backward: q_i = y_i - X_i q_(i+1).
        for i in (0..n.saturating_sub(1)).rev() {
            let x = &self.f[i].x;
            for r in 0..N {
                let mut acc = b[N * i + r];
                for c in 0..N {
                    acc -= x[r][c] * b[N * (i + 1) + c];
                }
                b[N * i + r] = acc;
            }
        }
    }
}

/// `S^-1 B` in place for the block LU `lu`, `piv` of `S` (every column of `b`).
fn solve_lu(lu: &Block, piv: &[usize; N], b: &mut Block) {
    // The factorisation swapped whole rows (the multipliers too): P S = L U, so every
    // interchange comes first.
    for k in 0..N {
        if piv[k] != k {
            b.swap(k, piv[k]);
        }
    }
    for k in 0..N {
        for r in k + 1..N {
            let l = lu[r][k];
            for c in 0..N {
                let v = b[k][c];
                b[r][c] -= l * v;
            }
        }
    }
    for k in (0..N).rev() {
        let inv = Complex64::new(1.0, 0.0) / lu[k][k];
        for c in 0..N {
            b[k][c] *= inv;
        }
        for r in 0..k {
            let u = lu[r][k];
            for c in 0..N {
                let v = b[k][c];
                b[r][c] -= u * v;
            }
        }
    }
}

/// `S^-1 b` in place for one vector.
fn solve_lu_vec(lu: &Block, piv: &[usize; N], b: &mut [Complex64; N]) {
    for k in 0..N {
        if piv[k] != k {
            b.swap(k, piv[k]);
        }
    }
    for k in 0..N {
        for r in k + 1..N {
            b[r] -= lu[r][k] * b[k];
        }
    }
    for k in (0..N).rev() {
        let mut s = b[k];
        for c in k + 1..N {
            s -= lu[k][c] * b[c];
        }
        b[k] = s / lu[k][k];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::band_lu::BandLu;

    fn random_matrix(nodes: usize, seed: u64) -> BlockTridiagonal<N> {
        let mut s = seed;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
        };
        let mut a = BlockTridiagonal::<N>::zeros(nodes);
        for i in 0..nodes {
            let d = a.diag_mut(i);
            for r in 0..N {
                for c in 0..N {
                    d[r][c] = Complex64::new(next(), next());
                }
                // Dominant off the diagonal inside the block (pivoting needed), dominant
                // over the neighbours (the block elimination is reliable).
                d[r][(r + 1) % N] += Complex64::new(4.0, 1.0);
            }
        }
        for e in 0..nodes - 1 {
            for r in 0..N {
                for c in 0..N {
                    a.upper_mut(e)[r][c] = Complex64::new(next(), next());
                    a.lower_mut(e)[r][c] = Complex64::new(next(), next());
                }
            }
        }
        a
    }

    /// Solution and determinant equal those of the banded LU with pivoting (an independent
    /// elimination order).
    #[test]
    fn matches_the_banded_lu() {
        for (nodes, seed) in [(1, 3), (2, 5), (7, 11), (19, 17)] {
            let a = random_matrix(nodes, seed);
            let mut f = BlockFactor::new(nodes);
            assert!(f.factor(&a));
            let mut band = BandLu::new::<N>(nodes);
            band.factor(&a).unwrap();
            let b: Vec<Complex64> = (0..N * nodes)
                .map(|i| Complex64::new(i as f64 + 1.0, 0.5 - i as f64))
                .collect();
            let (mut x, mut y) = (b.clone(), b.clone());
            f.solve_in_place(&a, &mut x);
            band.solve_in_place(&mut y);
            let norm = y.iter().fold(0.0f64, |m, z| m.max(z.norm()));
            for (p, q) in x.iter().zip(&y) {
                assert!((p - q).norm() <= 1e-12 * norm, "{p} vs {q}");
            }
            let (p1, l1) = f.determinant().unwrap();
            let (p2, l2) = band.determinant().unwrap();
            assert!((p1 - p2).norm() < 1e-12, "phase {p1} vs {p2}");
            assert!((l1 - l2).abs() < 1e-12, "log10 {l1} vs {l2}");
        }
    }

    /// A nearly singular Schur complement before the last node is refused, not used.
    #[test]
    fn refuses_a_nearly_singular_schur_complement() {
        let mut a = random_matrix(3, 23);
        // D_0 = U_0 = L_0 = identity-like with D_0 singular to 1e-14: X_0 huge.
        let d = a.diag_mut(0);
        for r in 0..N {
            for c in 0..N {
                d[r][c] = if r == c {
                    Complex64::new(if r == 0 { 1e-14 } else { 1.0 }, 0.0)
                } else {
                    ZERO
                };
            }
        }
        let mut f = BlockFactor::new(3);
        assert!(!f.factor(&a));
        assert!(f.determinant().is_none());
    }
}

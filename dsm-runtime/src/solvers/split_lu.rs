//! Solver of the real-plane dynamic stiffness in forward/backward coordinates
//! ([`SplitStiffness`]): `K' = diag(A_f, A_b) + C`, `C` the f-g coupling of the `m` nodes with
//! anisotropic bearings (at their translational DOF).
//!
//! Each chain gets a block LU (block Thomas with 2x2 blocks, partial pivoting inside each block;
//! the element blocks between nodes are real, so half the products are real x complex).
//! The coupling is removed by a capacitance system on the coupled DOFs: with
//! `y = A^-1 r` for each chain, the columns `c_k = A^-1 e_k` at the coupled translations, and
//! `v = P x_f`, `u = P x_b` the unknowns there,
//! `[[I, G_f diag(fg)], [G_b diag(gf), I]] [v; u] = [P y_f; P y_b]` (`G = P A^-1 P^T`, read off
//! the columns), then `x_f = y_f - sum_k fg_k u_k c_f,k`, `x_b = y_b - sum_k gf_k v_k c_b,k`.
//! A chain pivot or capacitance pivot that vanishes is an error; an ill-conditioned chain that
//! passes makes a poor answer, which the caller's backward-error check of the full system
//! rejects (then the plane-form solvers take over).
//!
//! Cost a node, with `m` couplings: two 2x2-block factorisations, `3 + 2m` chain solves (the
//! load needs only the forward chain), against one general 4x4 complex block factorisation
//! and two solves in the plane form.

// Index loops mirror the block formulas.
#![allow(clippy::needless_range_loop)]

use crate::assembly::{SplitStiffness, WhirlChain};
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// The largest number of coupled nodes the capacitance system takes (a dense `2m x 2m` solve
/// and `2m` chain solves a point); rotors with more use the plane form.
pub(crate) const MAX_COUPLED: usize = 4;
const CAP: usize = 2 * MAX_COUPLED;

#[inline]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// `1 / z` for `z != 0` with `c = |re| + |im|`, scaled by `c` against overflow and underflow
/// of the squared modulus.
#[inline]
fn reciprocal(z: Complex64, c: f64) -> Complex64 {
    let s = 1.0 / c;
    let (a, b) = (z.re * s, z.im * s);
    let t = s / (a * a + b * b);
    Complex64::new(a * t, -b * t)
}

/// A pivot (chain block or capacitance) that vanished to working precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SplitPivotError;

/// One node of a chain's block LU: the LU with row exchange of the Schur complement `S_i`
/// and `X_i = S_i^-1 U_i`.
#[derive(Debug, Clone, Copy)]
struct NodeLu {
    swap: bool,
    l: Complex64,
    inv0: Complex64,
    u01: Complex64,
    inv1: Complex64,
    x: [[Complex64; 2]; 2],
}

impl NodeLu {
    /// `S^-1 (w0, w1)`.
    #[inline]
    fn apply(&self, w0: Complex64, w1: Complex64) -> (Complex64, Complex64) {
        let (w0, w1) = if self.swap { (w1, w0) } else { (w0, w1) };
        let y1 = (w1 - self.l * w0) * self.inv1;
        let y0 = (w0 - self.u01 * y1) * self.inv0;
        (y0, y1)
    }
}

/// Block LU of one [`WhirlChain`].
#[derive(Debug, Clone)]
pub(crate) struct ChainLu {
    f: Vec<NodeLu>,
}

impl ChainLu {
    pub(crate) fn new(nodes: usize) -> Self {
        let z = NodeLu {
            swap: false,
            l: ZERO,
            inv0: ZERO,
            u01: ZERO,
            inv1: ZERO,
            x: [[ZERO; 2]; 2],
        };
        ChainLu {
            f: vec![z; nodes.max(1)],
        }
    }

    /// Factorises `a`; a pivot that is zero or not finite is an error. Tiny pivots are not
    /// screened here: whatever they do to the solution, the caller accepts it only on the
    /// backward error of the full system.
    pub(crate) fn factor(&mut self, a: &WhirlChain) -> Result<(), SplitPivotError> {
        let n = self.f.len();
        debug_assert_eq!(a.nodes(), n);
        let mut s = a.diag[0];
        for i in 0..n {
            let swap = cabs1(s[1][0]) > cabs1(s[0][0]);
            let (r0, r1) = if swap { (s[1], s[0]) } else { (s[0], s[1]) };
            let p0 = cabs1(r0[0]);
            if !p0.is_finite() || p0 == 0.0 {
                return Err(SplitPivotError);
            }
            let inv0 = reciprocal(r0[0], p0);
            let l = r1[0] * inv0;
            let u11 = r1[1] - l * r0[1];
            let p1 = cabs1(u11);
            if !p1.is_finite() || p1 == 0.0 {
                return Err(SplitPivotError);
            }
            let mut node = NodeLu {
                swap,
                l,
                inv0,
                u01: r0[1],
                inv1: reciprocal(u11, p1),
                x: [[ZERO; 2]; 2],
            };
            if i + 1 < n {
                // X_i = S_i^-1 U_i with U_i real, then S_{i+1} = D_{i+1} - L_i X_i (L_i real).
                let u = &a.upper[i];
                let (u0, u1) = if swap { (u[1], u[0]) } else { (u[0], u[1]) };
                for c in 0..2 {
                    let x1 = (Complex64::new(u1[c], 0.0) - l * u0[c]) * node.inv1;
                    let x0 = (Complex64::new(u0[c], 0.0) - node.u01 * x1) * inv0;
                    node.x[0][c] = x0;
                    node.x[1][c] = x1;
                }
                let lo = &a.lower[i];
                let d = &a.diag[i + 1];
                for r in 0..2 {
                    for c in 0..2 {
                        s[r][c] = d[r][c] - (node.x[0][c] * lo[r][0] + node.x[1][c] * lo[r][1]);
                    }
                }
            }
            self.f[i] = node;
        }
        Ok(())
    }

    /// Solves `A x = b` in place (flat, `2 nodes` entries); `b` must vanish on the nodes
    /// before `start` (a unit column starts at its node).
    pub(crate) fn solve(&self, a: &WhirlChain, b: &mut [Complex64], start: usize) {
        let n = self.f.len();
        let (mut p0, mut p1) = self.f[start].apply(b[2 * start], b[2 * start + 1]);
        b[2 * start] = p0;
        b[2 * start + 1] = p1;
        let rest = b[2 * start + 2..].chunks_exact_mut(2);
        for ((bi, f), lo) in rest.zip(&self.f[start + 1..]).zip(&a.lower[start..]) {
            let w0 = bi[0] - (p0 * lo[0][0] + p1 * lo[0][1]);
            let w1 = bi[1] - (p0 * lo[1][0] + p1 * lo[1][1]);
            (p0, p1) = f.apply(w0, w1);
            bi[0] = p0;
            bi[1] = p1;
        }
        let (mut q0, mut q1) = (p0, p1);
        let head = b[..2 * n - 2].chunks_exact_mut(2).rev();
        for (bi, f) in head.zip(self.f[..n - 1].iter().rev()) {
            let x = &f.x;
            let y0 = bi[0] - (x[0][0] * q0 + x[0][1] * q1);
            let y1 = bi[1] - (x[1][0] * q0 + x[1][1] * q1);
            (q0, q1) = (y0, y1);
            bi[0] = y0;
            bi[1] = y1;
        }
    }

    /// `A^-1 e` for the unit vector `e` on the translation of `node`, into `col` (whose old
    /// contents are ignored): forward substitution starts at `node`, and back substitution
    /// below it has no right-hand side left.
    pub(crate) fn unit_column(&self, a: &WhirlChain, col: &mut [Complex64], node: usize) {
        let n = self.f.len();
        let (mut p0, mut p1) = self.f[node].apply(Complex64::new(1.0, 0.0), ZERO);
        col[2 * node] = p0;
        col[2 * node + 1] = p1;
        let rest = col[2 * node + 2..].chunks_exact_mut(2);
        for ((ci, f), lo) in rest.zip(&self.f[node + 1..]).zip(&a.lower[node..]) {
            let w0 = -(p0 * lo[0][0] + p1 * lo[0][1]);
            let w1 = -(p0 * lo[1][0] + p1 * lo[1][1]);
            (p0, p1) = f.apply(w0, w1);
            ci[0] = p0;
            ci[1] = p1;
        }
        let (mut q0, mut q1) = (p0, p1);
        let mid = col[2 * node..2 * n - 2].chunks_exact_mut(2).rev();
        for (ci, f) in mid.zip(self.f[node..n - 1].iter().rev()) {
            let x = &f.x;
            let y0 = ci[0] - (x[0][0] * q0 + x[0][1] * q1);
            let y1 = ci[1] - (x[1][0] * q0 + x[1][1] * q1);
            (q0, q1) = (y0, y1);
            ci[0] = y0;
            ci[1] = y1;
        }
        let low = col[..2 * node].chunks_exact_mut(2).rev();
        for (ci, f) in low.zip(self.f[..node].iter().rev()) {
            let x = &f.x;
            let y0 = -(x[0][0] * q0 + x[0][1] * q1);
            let y1 = -(x[1][0] * q0 + x[1][1] * q1);
            (q0, q1) = (y0, y1);
            ci[0] = y0;
            ci[1] = y1;
        }
    }

    /// [`Self::solve`] from node 0 for two right-hand sides at once (one pass over the
    /// factors), bit-identical to two single solves.
    pub(crate) fn solve2(&self, a: &WhirlChain, b: &mut [Complex64], c: &mut [Complex64]) {
        let n = self.f.len();
        let (mut p0, mut p1) = self.f[0].apply(b[0], b[1]);
        let (mut s0, mut s1) = self.f[0].apply(c[0], c[1]);
        (b[0], b[1], c[0], c[1]) = (p0, p1, s0, s1);
        let rest = b[2..].chunks_exact_mut(2).zip(c[2..].chunks_exact_mut(2));
        for (((bi, ci), f), lo) in rest.zip(&self.f[1..]).zip(&a.lower) {
            let w0 = bi[0] - (p0 * lo[0][0] + p1 * lo[0][1]);
            let w1 = bi[1] - (p0 * lo[1][0] + p1 * lo[1][1]);
            (p0, p1) = f.apply(w0, w1);
            let v0 = ci[0] - (s0 * lo[0][0] + s1 * lo[0][1]);
            let v1 = ci[1] - (s0 * lo[1][0] + s1 * lo[1][1]);
            (s0, s1) = f.apply(v0, v1);
            (bi[0], bi[1], ci[0], ci[1]) = (p0, p1, s0, s1);
        }
        let head = b[..2 * n - 2]
            .chunks_exact_mut(2)
            .rev()
            .zip(c[..2 * n - 2].chunks_exact_mut(2).rev());
        for ((bi, ci), f) in head.zip(self.f[..n - 1].iter().rev()) {
            let x = &f.x;
            let y0 = bi[0] - (x[0][0] * p0 + x[0][1] * p1);
            let y1 = bi[1] - (x[1][0] * p0 + x[1][1] * p1);
            let z0 = ci[0] - (x[0][0] * s0 + x[0][1] * s1);
            let z1 = ci[1] - (x[1][0] * s0 + x[1][1] * s1);
            (p0, p1, s0, s1) = (y0, y1, z0, z1);
            (bi[0], bi[1], ci[0], ci[1]) = (y0, y1, z0, z1);
        }
    }
}

/// Reusable storage for solving [`SplitStiffness`] systems of a fixed size.
#[derive(Debug, Clone)]
pub(crate) struct SplitLu {
    forward: ChainLu,
    backward: ChainLu,
    /// `A_f^-1 e_k`, `A_b^-1 e_k` at every coupled translation `k` (flat, `2 nodes` each).
    col_f: Vec<Vec<Complex64>>,
    col_b: Vec<Vec<Complex64>>,
    /// LU (row-exchanged, unit lower) of the `2m x 2m` capacitance matrix.
    cap: [[Complex64; CAP]; CAP],
    perm: [usize; CAP],
}

impl SplitLu {
    /// Storage for `k`'s size; `None` when it has more than [`MAX_COUPLED`] coupled nodes.
    pub(crate) fn new(k: &SplitStiffness) -> Option<Self> {
        let m = k.coupled_nodes();
        if m > MAX_COUPLED {
            return None;
        }
        let n = k.nodes();
        Some(SplitLu {
            forward: ChainLu::new(n),
            backward: ChainLu::new(n),
            col_f: vec![vec![ZERO; 2 * n]; m],
            col_b: vec![vec![ZERO; 2 * n]; m],
            cap: [[ZERO; CAP]; CAP],
            perm: [0; CAP],
        })
    }

    /// Factorises both chains, solves for the coupling columns and factorises the
    /// capacitance matrix. Does not allocate.
    pub(crate) fn factor(&mut self, k: &SplitStiffness) -> Result<(), SplitPivotError> {
        self.forward.factor(&k.forward)?;
        self.backward.factor(&k.backward)?;
        let m = k.couplings.len();
        if m == 0 {
            return Ok(());
        }
        for (j, c) in k.couplings.iter().enumerate() {
            self.forward
                .unit_column(&k.forward, &mut self.col_f[j], c.node);
            self.backward
                .unit_column(&k.backward, &mut self.col_b[j], c.node);
        }
        let a = &mut self.cap;
        for r in 0..2 * m {
            a[r][..2 * m].fill(ZERO);
            a[r][r] = Complex64::new(1.0, 0.0);
        }
        for (r, cr) in k.couplings.iter().enumerate() {
            for (l, cl) in k.couplings.iter().enumerate() {
                a[r][m + l] = self.col_f[l][2 * cr.node] * cl.fg;
                a[m + r][l] = self.col_b[l][2 * cr.node] * cl.gf;
            }
        }
        // Gaussian elimination with partial pivoting; the multipliers overwrite the zeros.
        let size = 2 * m;
        let tiny = 2.0 * f64::EPSILON * f64::EPSILON;
        for j in 0..size {
            self.perm[j] = j;
        }
        for j in 0..size {
            let mut p = j;
            for r in j + 1..size {
                if cabs1(a[r][j]) > cabs1(a[p][j]) {
                    p = r;
                }
            }
            let best = cabs1(a[p][j]);
            if !best.is_finite() || best <= tiny {
                return Err(SplitPivotError);
            }
            a.swap(j, p);
            self.perm.swap(j, p);
            let inv = Complex64::new(1.0, 0.0) / a[j][j];
            for r in j + 1..size {
                let l = a[r][j] * inv;
                a[r][j] = l;
                for c in j + 1..size {
                    let u = a[j][c];
                    a[r][c] -= l * u;
                }
            }
        }
        Ok(())
    }

    /// `s = M^-1 rhs` with the capacitance LU (`2m` entries used).
    fn capacitance_solve(&self, m: usize, rhs: &[Complex64; CAP]) -> [Complex64; CAP] {
        let size = 2 * m;
        let a = &self.cap;
        let mut s = [ZERO; CAP];
        for r in 0..size {
            let mut acc = rhs[self.perm[r]];
            for c in 0..r {
                acc -= a[r][c] * s[c];
            }
            s[r] = acc;
        }
        for r in (0..size).rev() {
            let mut acc = s[r];
            for c in r + 1..size {
                acc -= a[r][c] * s[c];
            }
            s[r] = acc / a[r][r];
        }
        s
    }

    /// With the last factorisation of `k`, solves in place `K' (qf, qb) = (load, 0)` (`qf`
    /// holds the load on entry, `qb` is written: the unbalance load is purely forward, so the
    /// backward chain has nothing to solve for it) and `K' (zf, zb) = (pf, pb)` (the probe).
    /// Does not allocate.
    pub(crate) fn solve_load_and_probe(
        &self,
        k: &SplitStiffness,
        qf: &mut [Complex64],
        qb: &mut [Complex64],
        zf: &mut [Complex64],
        zb: &mut [Complex64],
    ) {
        self.forward.solve2(&k.forward, qf, zf);
        self.backward.solve(&k.backward, zb, 0);
        let m = k.couplings.len();
        if m == 0 {
            qb.iter_mut().for_each(|z| *z = ZERO);
            return;
        }
        let (mut rq, mut rz) = ([ZERO; CAP], [ZERO; CAP]);
        for (j, c) in k.couplings.iter().enumerate() {
            rq[j] = qf[2 * c.node];
            rz[j] = zf[2 * c.node];
            rz[m + j] = zb[2 * c.node];
        }
        let (sq, sz) = (
            self.capacitance_solve(m, &rq),
            self.capacitance_solve(m, &rz),
        );
        for (j, c) in k.couplings.iter().enumerate() {
            let (wq, wz) = (c.fg * sq[m + j], c.fg * sz[m + j]);
            for ((x, y), col) in qf.iter_mut().zip(zf.iter_mut()).zip(&self.col_f[j]) {
                *x -= wq * *col;
                *y -= wz * *col;
            }
            let (wq, wz) = (c.gf * sq[j], c.gf * sz[j]);
            if j == 0 {
                for ((x, y), col) in qb.iter_mut().zip(zb.iter_mut()).zip(&self.col_b[j]) {
                    *x = -(wq * *col);
                    *y -= wz * *col;
                }
            } else {
                for ((x, y), col) in qb.iter_mut().zip(zb.iter_mut()).zip(&self.col_b[j]) {
                    *x -= wq * *col;
                    *y -= wz * *col;
                }
            }
        }
    }
}

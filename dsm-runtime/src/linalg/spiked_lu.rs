//! Solver of the real-plane dynamic stiffness in forward/backward coordinates
//! ([`CircularStiffness`]): `K' = diag(A_f, A_b) + C`, `C` the f-g coupling of the `m` nodes with
//! anisotropic bearings (at their translational DOF).
//!
//! Each chain gets a block LU (block Thomas with 2x2 blocks, partial pivoting inside each block;
//! the element blocks between nodes are real, so half the products are real x complex).
//! The coupling is removed by a capacitance system on the coupled DOFs: with `v = P x_f`,
//! `u = P x_b` the unknowns at the coupled translations and `G = P A^-1 P^T` for each chain,
//! `[[I, G_f diag(fg)], [G_b diag(gf), I]] [v; u] = [P A_f^-1 r_f; P A_b^-1 r_b]`, then
//! `x_f = A_f^-1 (r_f - P^T diag(fg) u)`, `x_b = A_b^-1 (r_b - P^T diag(gf) v)`. Neither
//! `G` nor the corrections need columns of `A^-1`: the chains are complex symmetric, so both
//! come from the SPIKES `D^-1 L^-1 e_k` of the coupled translations, formed in the
//! factorisation pass; a right-hand side then costs one forward pass (with `m` dot products)
//! and one back pass (with `m` axpys), see [`SpikedChain`].
//! A chain pivot or capacitance pivot that vanishes is an error; an ill-conditioned chain that
//! passes makes a poor answer, which the caller's backward-error check of the full system
//! rejects (then the plane-form solvers take over).
//!
//! Cost a node, with `m` couplings: two 2x2-block factorisations carrying up to `m` spikes,
//! three forward and four back passes (the load has no backward forward pass), against one
//! general 4x4 complex block factorisation and two solves in the plane form.

// Index loops mirror the block formulas.
#![allow(clippy::needless_range_loop)]

use super::small_lu;
use crate::assembly::{Block2, CircularStiffness, RealBlock2, WhirlChain};
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);
const ONE: Complex64 = Complex64::new(1.0, 0.0);

/// The largest number of coupled nodes the capacitance system takes (a dense `2m x 2m` solve
/// and `m` spikes a chain); rotors with more use the plane form.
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

pub(crate) use super::small_lu::ZeroPivot;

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
    /// The row-exchanged LU of the Schur complement `s` (`x` still unset).
    #[inline(always)]
    fn of(s: &Block2) -> Result<NodeLu, ZeroPivot> {
        let swap = cabs1(s[1][0]) > cabs1(s[0][0]);
        let (r0, r1) = if swap { (s[1], s[0]) } else { (s[0], s[1]) };
        let p0 = cabs1(r0[0]);
        if !p0.is_finite() || p0 == 0.0 {
            return Err(ZeroPivot);
        }
        let inv0 = reciprocal(r0[0], p0);
        let l = r1[0] * inv0;
        let u11 = r1[1] - l * r0[1];
        let p1 = cabs1(u11);
        if !p1.is_finite() || p1 == 0.0 {
            return Err(ZeroPivot);
        }
        Ok(NodeLu {
            swap,
            l,
            inv0,
            u01: r0[1],
            inv1: reciprocal(u11, p1),
            x: [[ZERO; 2]; 2],
        })
    }

    /// Sets `X_i = S_i^-1 U_i` (`u` real) and returns the next Schur complement
    /// `S_{i+1} = D_{i+1} - L_i X_i` (`lo` real).
    #[inline(always)]
    fn advance(&mut self, u: &RealBlock2, lo: &RealBlock2, d: &Block2) -> Block2 {
        let (u0, u1) = if self.swap {
            (u[1], u[0])
        } else {
            (u[0], u[1])
        };
        for c in 0..2 {
            let x1 = (Complex64::new(u1[c], 0.0) - self.l * u0[c]) * self.inv1;
            let x0 = (Complex64::new(u0[c], 0.0) - self.u01 * x1) * self.inv0;
            self.x[0][c] = x0;
            self.x[1][c] = x1;
        }
        let mut s = [[ZERO; 2]; 2];
        for r in 0..2 {
            for c in 0..2 {
                s[r][c] = d[r][c] - (self.x[0][c] * lo[r][0] + self.x[1][c] * lo[r][1]);
            }
        }
        s
    }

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
    pub(crate) fn factor(&mut self, a: &WhirlChain) -> Result<(), ZeroPivot> {
        let n = self.f.len();
        debug_assert_eq!(a.nodes(), n);
        let mut s = a.diag[0];
        for i in 0..n {
            let mut node = NodeLu::of(&s)?;
            if i + 1 < n {
                s = node.advance(&a.upper[i], &a.lower[i], &a.diag[i + 1]);
            }
            self.f[i] = node;
        }
        Ok(())
    }

    /// Solves `A x = b` and `A y = c` in place (flat, `2 nodes` entries each) in one pass over
    /// the factors.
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

/// One chain's block LU with the SPIKES of its coupled translations.
///
/// [`ChainLu`] is `A = L U` with `L` unit block-lower (`L_{i+1,i} = A_{i+1,i} S_i^-1`) and
/// `U = D (I + X)` (`D = diag(S_i)`, `X_i = S_i^-1 A_{i,i+1}` above the diagonal). The chains
/// are complex symmetric (real symmetric element blocks, complex bearing and disk terms on the
/// diagonal), so `(I + X)^T = L` and `S_i^T = S_i` up to rounding. With `a_k = L^-1 e_k` (zero
/// before the coupled node `c_k`) and `p_k = D^-1 a_k`:
/// `G_kl = e_k^T A^-1 e_l = a_k^T p_l`, `e_k^T A^-1 r = p_k^T (L^-1 r)`, and, exactly,
/// `A^-1 (r - sum_k w_k e_k) = (I + X)^-1 (D^-1 L^-1 r - sum_k w_k p_k)`. So the coupling
/// costs every right-hand side `m` dot products in its forward pass and `m` axpys in its back
/// pass, over the nodes from `c_k` on, and no column of `A^-1` is ever formed. (Rounding-level
/// asymmetry only perturbs `G` and the dots; the caller's backward-error check of the full
/// system judges the answer.)
#[derive(Debug, Clone)]
struct SpikedChain {
    lu: ChainLu,
    /// The coupled nodes, increasing (`m` of them).
    at: [usize; MAX_COUPLED],
    m: usize,
    /// `p_k` at node `i >= c_k` in `spikes[i m + k]` (entries before `c_k` unused).
    spikes: Vec<[Complex64; 2]>,
    /// `G = P A^-1 P^T` on the coupled translations.
    g: [[Complex64; MAX_COUPLED]; MAX_COUPLED],
}

impl SpikedChain {
    fn new(nodes: usize, coupled: &[usize]) -> Self {
        let m = coupled.len();
        debug_assert!(m <= MAX_COUPLED && coupled.windows(2).all(|w| w[0] < w[1]));
        let mut at = [0; MAX_COUPLED];
        at[..m].copy_from_slice(coupled);
        SpikedChain {
            lu: ChainLu::new(nodes),
            at,
            m,
            spikes: vec![[ZERO; 2]; nodes.max(1) * m],
            g: [[ZERO; MAX_COUPLED]; MAX_COUPLED],
        }
    }

    /// Nodes `[start, end)` of segment `j`: between the coupled nodes `c_{j-1}` (included)
    /// and `c_j`, where exactly `j` spikes are non-zero.
    #[inline]
    fn segment(&self, j: usize, n: usize) -> (usize, usize) {
        let start = if j == 0 { 0 } else { self.at[j - 1] };
        let end = if j == self.m { n } else { self.at[j] };
        (start, end)
    }

    /// Factorises `a` and, in the same pass, forms the spikes and `G`.
    fn factor(&mut self, a: &WhirlChain) -> Result<(), ZeroPivot> {
        let n = a.nodes();
        debug_assert_eq!(self.lu.f.len(), n);
        self.g = [[ZERO; MAX_COUPLED]; MAX_COUPLED];
        let mut s = a.diag[0];
        // `a_k` at the current node.
        let mut carry = [[ZERO; 2]; MAX_COUPLED];
        for j in 0..=self.m {
            let (start, end) = self.segment(j, n);
            if j > 0 {
                carry[j - 1] = [ONE, ZERO];
            }
            match j {
                0 => self.factor_segment::<0>(a, start, end, &mut s, &mut carry)?,
                1 => self.factor_segment::<1>(a, start, end, &mut s, &mut carry)?,
                2 => self.factor_segment::<2>(a, start, end, &mut s, &mut carry)?,
                3 => self.factor_segment::<3>(a, start, end, &mut s, &mut carry)?,
                _ => self.factor_segment::<MAX_COUPLED>(a, start, end, &mut s, &mut carry)?,
            }
        }
        for k in 0..self.m {
            for l in 0..k {
                self.g[k][l] = self.g[l][k];
            }
        }
        Ok(())
    }

    /// The factorisation of nodes `[start, end)` carrying `A` spikes (`G`'s upper triangle).
    #[inline(always)]
    fn factor_segment<const A: usize>(
        &mut self,
        a: &WhirlChain,
        start: usize,
        end: usize,
        s: &mut Block2,
        carry: &mut [[Complex64; 2]; MAX_COUPLED],
    ) -> Result<(), ZeroPivot> {
        let (m, n) = (self.m, a.nodes());
        for i in start..end {
            let mut node = NodeLu::of(s)?;
            if A > 0 {
                let mut p = [[ZERO; 2]; A];
                for k in 0..A {
                    let (p0, p1) = node.apply(carry[k][0], carry[k][1]);
                    p[k] = [p0, p1];
                }
                self.spikes[i * m..i * m + A].copy_from_slice(&p);
                for k in 0..A {
                    for l in k..A {
                        self.g[k][l] += carry[k][0] * p[l][0] + carry[k][1] * p[l][1];
                    }
                }
                if i + 1 < n {
                    let lo = &a.lower[i];
                    for k in 0..A {
                        let (p0, p1) = (p[k][0], p[k][1]);
                        carry[k] = [
                            -(p0 * lo[0][0] + p1 * lo[0][1]),
                            -(p0 * lo[1][0] + p1 * lo[1][1]),
                        ];
                    }
                }
            }
            if i + 1 < n {
                *s = node.advance(&a.upper[i], &a.lower[i], &a.diag[i + 1]);
            }
            self.lu.f[i] = node;
        }
        Ok(())
    }

    /// `dst_r = D^-1 L^-1 src_r` for `R` right-hand sides (flat, `2 nodes` entries) and
    /// `dots[r][k] = e_k^T A^-1 src_r`.
    #[inline(always)]
    fn forward<const R: usize>(
        &self,
        a: &WhirlChain,
        src: [&[Complex64]; R],
        mut dst: [&mut [Complex64]; R],
    ) -> [[Complex64; MAX_COUPLED]; R] {
        let n = self.lu.f.len();
        let mut dots = [[ZERO; MAX_COUPLED]; R];
        let mut p = [[ZERO; 2]; R];
        for j in 0..=self.m {
            let (start, end) = self.segment(j, n);
            let (src, dst) = (&src, &mut dst);
            match j {
                0 => self.forward_segment::<R, 0>(a, start, end, src, dst, &mut p, &mut dots),
                1 => self.forward_segment::<R, 1>(a, start, end, src, dst, &mut p, &mut dots),
                2 => self.forward_segment::<R, 2>(a, start, end, src, dst, &mut p, &mut dots),
                3 => self.forward_segment::<R, 3>(a, start, end, src, dst, &mut p, &mut dots),
                _ => self
                    .forward_segment::<R, MAX_COUPLED>(a, start, end, src, dst, &mut p, &mut dots),
            }
        }
        dots
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn forward_segment<const R: usize, const A: usize>(
        &self,
        a: &WhirlChain,
        start: usize,
        end: usize,
        src: &[&[Complex64]; R],
        dst: &mut [&mut [Complex64]; R],
        p: &mut [[Complex64; 2]; R],
        dots: &mut [[Complex64; MAX_COUPLED]; R],
    ) {
        let m = self.m;
        for i in start..end {
            let s = &self.lu.f[i];
            let sp: &[[Complex64; 2]] = if A > 0 {
                &self.spikes[i * m..i * m + A]
            } else {
                &[]
            };
            for r in 0..R {
                let (mut w0, mut w1) = (src[r][2 * i], src[r][2 * i + 1]);
                if i > 0 {
                    let lo = &a.lower[i - 1];
                    w0 -= p[r][0] * lo[0][0] + p[r][1] * lo[0][1];
                    w1 -= p[r][0] * lo[1][0] + p[r][1] * lo[1][1];
                }
                for k in 0..A {
                    dots[r][k] += sp[k][0] * w0 + sp[k][1] * w1;
                }
                let (y0, y1) = s.apply(w0, w1);
                p[r] = [y0, y1];
                dst[r][2 * i] = y0;
                dst[r][2 * i + 1] = y1;
            }
        }
    }

    /// The back pass in place: `x_r <- (I + X)^-1 (x_r - sum_k w[r][k] p_k)`, `x_r` the
    /// forward pass's output.
    #[inline(always)]
    fn back<const R: usize>(
        &self,
        mut x: [&mut [Complex64]; R],
        w: &[[Complex64; MAX_COUPLED]; R],
    ) {
        let n = self.lu.f.len();
        let mut q = [[ZERO; 2]; R];
        for j in (0..=self.m).rev() {
            let (start, end) = self.segment(j, n);
            let x = &mut x;
            match j {
                0 => self.back_segment::<R, 0>(start, end, x, w, &mut q),
                1 => self.back_segment::<R, 1>(start, end, x, w, &mut q),
                2 => self.back_segment::<R, 2>(start, end, x, w, &mut q),
                3 => self.back_segment::<R, 3>(start, end, x, w, &mut q),
                _ => self.back_segment::<R, MAX_COUPLED>(start, end, x, w, &mut q),
            }
        }
    }

    #[inline(always)]
    fn back_segment<const R: usize, const A: usize>(
        &self,
        start: usize,
        end: usize,
        x: &mut [&mut [Complex64]; R],
        w: &[[Complex64; MAX_COUPLED]; R],
        q: &mut [[Complex64; 2]; R],
    ) {
        let (m, n) = (self.m, self.lu.f.len());
        for i in (start..end).rev() {
            let xi = &self.lu.f[i].x;
            let sp: &[[Complex64; 2]] = if A > 0 {
                &self.spikes[i * m..i * m + A]
            } else {
                &[]
            };
            for r in 0..R {
                let (mut y0, mut y1) = (x[r][2 * i], x[r][2 * i + 1]);
                for k in 0..A {
                    y0 -= w[r][k] * sp[k][0];
                    y1 -= w[r][k] * sp[k][1];
                }
                if i + 1 < n {
                    y0 -= xi[0][0] * q[r][0] + xi[0][1] * q[r][1];
                    y1 -= xi[1][0] * q[r][0] + xi[1][1] * q[r][1];
                }
                q[r] = [y0, y1];
                x[r][2 * i] = y0;
                x[r][2 * i + 1] = y1;
            }
        }
    }
}

/// The right-hand sides of a response solve in forward/backward coordinates (flat, `2 nodes`
/// entries each): the unbalance load, forward only (its backward part vanishes), and the
/// condition probe's forward and backward halves.
#[derive(Debug, Clone)]
pub(crate) struct CircularRhs {
    pub(crate) load: Vec<Complex64>,
    pub(crate) pf: Vec<Complex64>,
    pub(crate) pb: Vec<Complex64>,
}

/// The solutions for a [`CircularRhs`]: the response `(qf, qb)` and the probe's `(zf, zb)`.
#[derive(Debug, Clone)]
pub(crate) struct CircularSolution {
    pub(crate) qf: Vec<Complex64>,
    pub(crate) qb: Vec<Complex64>,
    pub(crate) zf: Vec<Complex64>,
    pub(crate) zb: Vec<Complex64>,
}

impl CircularRhs {
    /// `(load, pf, pb)`.
    pub(crate) fn parts(&self) -> (&[Complex64], &[Complex64], &[Complex64]) {
        (&self.load, &self.pf, &self.pb)
    }
}

/// The four solution vectors, borrowed apart.
type Parts<'a> = (
    &'a mut [Complex64],
    &'a mut [Complex64],
    &'a mut [Complex64],
    &'a mut [Complex64],
);

impl CircularSolution {
    /// `(qf, qb, zf, zb)`.
    pub(crate) fn parts_mut(&mut self) -> Parts<'_> {
        (&mut self.qf, &mut self.qb, &mut self.zf, &mut self.zb)
    }

    /// Zeros for `nodes` nodes.
    pub(crate) fn new(nodes: usize) -> Self {
        let z = vec![ZERO; 2 * nodes];
        CircularSolution {
            qf: z.clone(),
            qb: z.clone(),
            zf: z.clone(),
            zb: z,
        }
    }
}

/// Reusable storage for solving [`CircularStiffness`] systems of a fixed size.
#[derive(Debug, Clone)]
pub(crate) struct SpikedLu {
    forward: SpikedChain,
    backward: SpikedChain,
    /// LU (row-exchanged, unit lower) of the `2m x 2m` capacitance matrix.
    cap: [[Complex64; CAP]; CAP],
    perm: [usize; CAP],
}

impl SpikedLu {
    /// Storage for `k`'s size; `None` when it has more than [`MAX_COUPLED`] coupled nodes.
    pub(crate) fn new(k: &CircularStiffness) -> Option<Self> {
        let m = k.coupled_nodes();
        if m > MAX_COUPLED {
            return None;
        }
        let n = k.nodes();
        let mut at = [0; MAX_COUPLED];
        for (a, c) in at.iter_mut().zip(&k.couplings) {
            *a = c.node;
        }
        Some(SpikedLu {
            forward: SpikedChain::new(n, &at[..m]),
            backward: SpikedChain::new(n, &at[..m]),
            cap: [[ZERO; CAP]; CAP],
            perm: [0; CAP],
        })
    }

    /// Factorises both chains (with their spikes) and the capacitance matrix. Does not
    /// allocate.
    pub(crate) fn factor(&mut self, k: &CircularStiffness) -> Result<(), ZeroPivot> {
        self.forward.factor(&k.forward)?;
        self.backward.factor(&k.backward)?;
        let m = k.couplings.len();
        if m == 0 {
            return Ok(());
        }
        let a = &mut self.cap;
        for r in 0..2 * m {
            a[r][..2 * m].fill(ZERO);
            a[r][r] = ONE;
        }
        for r in 0..m {
            for (l, cl) in k.couplings.iter().enumerate() {
                a[r][m + l] = self.forward.g[r][l] * cl.fg;
                a[m + r][l] = self.backward.g[r][l] * cl.gf;
            }
        }
        // The multipliers overwrite the zeros.
        let tiny = 2.0 * f64::EPSILON * f64::EPSILON;
        small_lu::factor(a, &mut self.perm, 2 * m, tiny)
    }

    /// `s = M^-1 rhs` with the capacitance LU (`2m` entries used).
    fn capacitance_solve(&self, m: usize, rhs: &[Complex64; CAP]) -> [Complex64; CAP] {
        small_lu::solve(&self.cap, &self.perm, rhs, 2 * m)
    }

    /// With the last factorisation of `k`, solves `K' (qf, qb) = (load, 0)` (the unbalance
    /// load is purely forward, so the backward chain has no forward pass for it) and
    /// `K' (zf, zb) = (pf, pb)` (the probe): one forward and one back pass a right-hand side
    /// and chain. Does not allocate.
    pub(crate) fn solve_load_and_probe(
        &self,
        k: &CircularStiffness,
        rhs: &CircularRhs,
        out: &mut CircularSolution,
    ) {
        let (load, pf, pb) = rhs.parts();
        let (qf, qb, zf, zb) = out.parts_mut();
        let df = self
            .forward
            .forward(&k.forward, [load, pf], [&mut *qf, &mut *zf]);
        let db = self.backward.forward(&k.backward, [pb], [&mut *zb]);
        let (mut wf, mut wb) = ([[ZERO; MAX_COUPLED]; 2], [[ZERO; MAX_COUPLED]; 2]);
        let m = k.couplings.len();
        if m > 0 {
            let (mut rq, mut rz) = ([ZERO; CAP], [ZERO; CAP]);
            rq[..m].copy_from_slice(&df[0][..m]);
            rz[..m].copy_from_slice(&df[1][..m]);
            rz[m..2 * m].copy_from_slice(&db[0][..m]);
            let (sq, sz) = (
                self.capacitance_solve(m, &rq),
                self.capacitance_solve(m, &rz),
            );
            for (j, c) in k.couplings.iter().enumerate() {
                wf[0][j] = c.fg * sq[m + j];
                wf[1][j] = c.fg * sz[m + j];
                wb[0][j] = c.gf * sq[j];
                wb[1][j] = c.gf * sz[j];
            }
        }
        self.forward.back([qf, zf], &wf);
        qb.fill(ZERO);
        self.backward.back([qb, zb], &wb);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::{assemble_plane, BlockTridiagonal, ElementCache};
    use crate::linalg::dense_plane::{test_rhs, DensePlane};
    use crate::linalg::segment_lu::{SegmentLu, MAX_BEARING_NODES};
    use crate::model::*;

    fn cross_coupled(scale: f64) -> BearingCoefficients {
        BearingCoefficients {
            kxx: 2e7 * scale,
            kxy: -3e6,
            kyx: 5e6,
            kyy: 8e6 * scale,
            cxx: 900.0,
            cxy: 30.0,
            cyx: -50.0,
            cyy: 1500.0,
        }
    }

    /// Nine nodes (eight elements of uneven length), a disk at node 2, an isotropic damped
    /// bearing at node 5, anisotropic bearings at `aniso`, optionally pinned at node 0.
    fn rotor(aniso: &[usize], pinned: bool) -> Rotor {
        let m = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let elements = (0..8)
            .map(|e| {
                let l = 0.08 + 0.03 * (e % 3) as f64;
                ShaftElement::new(l, 0.05, 0.0, m, None, BeamTheory::Timoshenko).unwrap()
            })
            .collect();
        let iso = BearingCoefficients {
            kxx: 3e7,
            kyy: 3e7,
            cxx: 200.0,
            cyy: 200.0,
            ..Default::default()
        };
        let mut bearings = vec![Bearing::constant(5, iso).unwrap()];
        for (j, &node) in aniso.iter().enumerate() {
            bearings.push(Bearing::constant(node, cross_coupled(1.0 + 0.3 * j as f64)).unwrap());
        }
        let supports = if pinned {
            vec![Support {
                node: 0,
                kind: SupportKind::Pinned,
            }]
        } else {
            vec![]
        };
        Rotor::new(
            "spikes",
            elements,
            vec![Disk::new(2, 4.0, 0.02, 0.04).unwrap()],
            bearings,
            supports,
            vec![Unbalance::new(3, 1e-4, 0.0).unwrap()],
        )
        .unwrap()
    }

    /// The spiked chains with the capacitance system, and the condensation onto the bearing
    /// nodes where it applies (at most `MAX_BEARING_NODES`), solve `K' (q, z) = ((load, 0), (pf, pb))`
    /// as a dense LU (nalgebra, partial pivoting) of the assembled PLANE matrix does, mapped
    /// through `T`: no coupling, one, two, three and `MAX_COUPLED` coupled nodes, at the ends,
    /// adjacent, spread, unsorted, and next to a pinned support.
    #[test]
    fn spiked_chains_solve_the_assembled_plane_system() {
        let cases: &[(&[usize], bool)] = &[
            (&[], false),
            (&[0], false),
            (&[8], false),
            (&[4], false),
            (&[0, 8], false),
            (&[3, 4], false),
            (&[7, 8], false),
            (&[0, 1, 2], false),
            (&[1, 4, 6], false),
            (&[0, 3, 4, 8], false),
            (&[2, 3, 4, 5], false),
            (&[1, 4, 8], true),
            (&[5, 1], false),
        ];
        for &(aniso, pinned) in cases {
            let r = rotor(aniso, pinned);
            let n = r.node_count();
            let mut k = CircularStiffness::new(&r);
            assert_eq!(k.coupled_nodes(), aniso.len(), "{aniso:?}");
            let mut lu = SpikedLu::new(&k).unwrap();
            let mut condensed = SegmentLu::new(&r, &k);
            let mut bearing_nodes: Vec<usize> = aniso.to_vec();
            bearing_nodes.push(5);
            bearing_nodes.sort_unstable();
            bearing_nodes.dedup();
            assert_eq!(
                condensed.is_some(),
                bearing_nodes.len() <= MAX_BEARING_NODES,
                "{aniso:?}"
            );
            let mut plane = BlockTridiagonal::<4>::zeros(n);
            let mut cache = ElementCache::new(&r);
            for &w in &[150.0, 1700.0, 5200.0] {
                cache.evaluate_plane(w, w).unwrap();
                k.assemble(&r, w, w, &cache);
                lu.factor(&k).unwrap();
                let rhs = test_rhs(n);
                let mut out = CircularSolution::new(n);
                lu.solve_load_and_probe(&k, &rhs, &mut out);
                let mut solutions = vec![out];
                if let Some(c) = &mut condensed {
                    let mut out = CircularSolution::new(n);
                    c.solve_load_and_probe(&k, &rhs, &mut out).unwrap();
                    solutions.push(out);
                }
                // The reference: the plane matrix, assembled independently, densely solved.
                assemble_plane(&r, w, w, &mut plane).unwrap();
                let reference = DensePlane::new(&plane, n);
                for (err, scale) in solutions.iter().flat_map(|o| reference.errors(&rhs, o)) {
                    assert!(
                        err <= 1e-10 * scale,
                        "{aniso:?} pinned {pinned} at {w}: {err:e} vs {scale:e}"
                    );
                }
            }
        }
    }
}

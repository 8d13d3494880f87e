//! Solver of the real-plane dynamic stiffness in forward/backward coordinates
//! ([`SplitStiffness`]) by condensation onto the TRANSLATIONS of the bearing nodes, in real
//! arithmetic everywhere else.
//!
//! In each chain every entry is real except the translational diagonal entry of the nodes
//! carrying bearings (damping and cross-coupling make it complex; bearings act on
//! translations only): element blocks are real, and disks add real terms (`-m lambda^2`,
//! `-Jd lambda^2 +- Ip omega lambda`). The f-g coupling of anisotropic bearings also sits on
//! those translations. So with the bearing translations `Z_{s_0}, .., Z_{s_{M-1}}` kept for
//! last, every other DOF (the bearing nodes' slopes too) is eliminated in REAL arithmetic:
//! the nodes before `s_0` from the shaft's end towards `s_0`, those after `s_{M-1}` from the
//! other end towards `s_{M-1}` (no kept DOF in the way: 2x2 Schur complements alone), and the
//! nodes from `s_0` to `s_{M-1}` along the shaft with a BORDER: the coupling of the running
//! Schur complement to the kept translations already passed (width 1 between the first two
//! bearing nodes, up to `M` between the last two). What is left is a dense complex system of
//! `2 M` unknowns (both chains' kept translations, with the bearings and the f-g couplings in
//! it), solved by LU with partial pivoting. A right-hand side then costs one real-matrix
//! forward pass a chain (condensing it onto the kept translations), the small solve and one
//! back pass.
//!
//! No symmetry is assumed: the chains are symmetric only to rounding (the element blocks'
//! transposed pairs differ by up to ~1e-15 relative), and the caller accepts at a backward
//! error of 2 eps, so the row blocks (kept translation, eliminated node) are carried next to
//! the column blocks. A pivot that vanishes is an error; an ill-conditioned leading block that
//! passes makes a poor answer, which the caller's backward-error check of the full system
//! rejects (then the other solvers take over). The elimination runs from one end only and
//! without the bearings' support, so near a resonance of a leading part of the shaft (the
//! bearing translations held) its pivots come near singularity: the weak point that check
//! guards.

// Index loops mirror the block formulas.
#![allow(clippy::needless_range_loop)]

use super::small_lu;
use super::split_lu::{SplitPivotError, SplitRhs, SplitSolution};
use crate::assembly::{RealBlock2, SplitStiffness, WhirlChain};
use num_complex::Complex64;

/// The largest number of bearing nodes this solver takes (a dense `2 M` complex system a
/// point); rotors with more use the spiked chains of `split_lu`.
pub(crate) const MAX_BEARING_NODES: usize = 4;
const MAX: usize = MAX_BEARING_NODES;
/// Size of the condensed system: the kept translation of bearing node `j` in chain `h`
/// (0 forward, 1 backward) is unknown `2 j + h`.
const DIM: usize = 2 * MAX;
const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Row-exchanged LU of a real 2x2 Schur complement.
#[derive(Debug, Clone, Copy, Default)]
struct RealLu {
    swap: bool,
    l: f64,
    inv0: f64,
    u01: f64,
    inv1: f64,
}

impl RealLu {
    #[inline(always)]
    fn of(s: &RealBlock2) -> Result<Self, SplitPivotError> {
        let swap = s[1][0].abs() > s[0][0].abs();
        let (r0, r1) = if swap { (s[1], s[0]) } else { (s[0], s[1]) };
        if !r0[0].is_finite() || r0[0] == 0.0 {
            return Err(SplitPivotError);
        }
        let inv0 = 1.0 / r0[0];
        let l = r1[0] * inv0;
        let u11 = r1[1] - l * r0[1];
        if !u11.is_finite() || u11 == 0.0 {
            return Err(SplitPivotError);
        }
        Ok(RealLu {
            swap,
            l,
            inv0,
            u01: r0[1],
            inv1: 1.0 / u11,
        })
    }

    /// `S^-1 (w0, w1)` for a complex vector.
    #[inline(always)]
    fn apply(&self, w: [Complex64; 2]) -> [Complex64; 2] {
        let (w0, w1) = if self.swap {
            (w[1], w[0])
        } else {
            (w[0], w[1])
        };
        let y1 = (w1 - w0 * self.l) * self.inv1;
        let y0 = (w0 - y1 * self.u01) * self.inv0;
        [y0, y1]
    }

    /// `S^-1 (w0, w1)` for a real vector.
    #[inline(always)]
    fn apply_real(&self, w0: f64, w1: f64) -> [f64; 2] {
        let (w0, w1) = if self.swap { (w1, w0) } else { (w0, w1) };
        let y1 = (w1 - self.l * w0) * self.inv1;
        [(w0 - self.u01 * y1) * self.inv0, y1]
    }

    /// `S^-1 B` for a real block.
    #[inline(always)]
    fn solve_block(&self, b: &RealBlock2) -> RealBlock2 {
        let c0 = self.apply_real(b[0][0], b[1][0]);
        let c1 = self.apply_real(b[0][1], b[1][1]);
        [[c0[0], c1[0]], [c0[1], c1[1]]]
    }
}

#[inline(always)]
fn mul(a: &RealBlock2, b: &RealBlock2) -> RealBlock2 {
    [
        [
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
        ],
        [
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        ],
    ]
}

#[inline(always)]
fn sub(a: &RealBlock2, b: &RealBlock2) -> RealBlock2 {
    [
        [a[0][0] - b[0][0], a[0][1] - b[0][1]],
        [a[1][0] - b[1][0], a[1][1] - b[1][1]],
    ]
}

/// `B p` for a real block and a complex vector.
#[inline(always)]
fn apply(b: &RealBlock2, p: [Complex64; 2]) -> [Complex64; 2] {
    [
        p[0] * b[0][0] + p[1] * b[0][1],
        p[0] * b[1][0] + p[1] * b[1][1],
    ]
}

#[inline(always)]
fn minus(a: [Complex64; 2], b: [Complex64; 2]) -> [Complex64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

#[inline(always)]
fn pair(v: &[Complex64], i: usize) -> [Complex64; 2] {
    [v[2 * i], v[2 * i + 1]]
}

#[inline(always)]
fn put(v: &mut [Complex64], i: usize, p: [Complex64; 2]) {
    v[2 * i] = p[0];
    v[2 * i + 1] = p[1];
}

/// The real part of a diagonal block (real off the bearing translations).
#[inline(always)]
fn re(a: &WhirlChain, i: usize) -> RealBlock2 {
    let d = &a.diag[i];
    [[d[0][0].re, d[0][1].re], [d[1][0].re, d[1][1].re]]
}

/// One eliminated node: the LU of its Schur complement and `X = S^-1 (block to the next node
/// eliminated after it, or to the front it passes its Schur complement to)`.
#[derive(Debug, Clone, Copy, Default)]
struct NodeFactor {
    lu: RealLu,
    x: RealBlock2,
}

/// One kept translation `Z_s` of bearing node `s` and the elimination of its slope `Psi_s`
/// right after it: `1 / pivot`, `x = (block (Psi_s, node s + 1)) / pivot`, and for every kept
/// translation `k <= j` the solved column border `z[k] = (Psi_s, Z_k) / pivot` and the row
/// border `v[k] = (Z_k, Psi_s)`.
#[derive(Debug, Clone, Copy, Default)]
struct BearingFactor {
    inv: f64,
    x: [f64; 2],
    z: [f64; MAX],
    v: [f64; MAX],
}

/// Where the bearing nodes sit (shared by both chains).
#[derive(Debug, Clone)]
struct Layout {
    /// The bearing nodes, increasing.
    at: Vec<usize>,
    /// Node count.
    n: usize,
    /// Start in the border storage of the nodes between bearing nodes `j` and `j + 1` (width
    /// `j + 1` a node).
    border_at: [usize; MAX],
}

/// One chain's condensation.
#[derive(Debug, Clone)]
struct ChainCondensation {
    nodes: Vec<NodeFactor>,
    /// For the nodes between bearing nodes, per kept translation `k` of the border:
    /// `(z0, z1, v0, v1)`, `z = S^-1 (block (node, Z_k))`, `v = block (Z_k, node)`.
    border: Vec<[f64; 4]>,
    bearings: [BearingFactor; MAX],
    /// Real part of the condensed system on the kept translations without the original
    /// translational diagonal entries of the bearing nodes (which are added complex).
    corr: [[f64; MAX]; MAX],
}

/// Eliminates the nodes `start..end` between bearing nodes with a border of `K` kept
/// translations (`s`, `w`, `v`: the running Schur complement, its column and row border),
/// leaving them the front of node `end`, where `front_end` (the real diagonal block there
/// with the kept translation's own entry zeroed, and the other end's correction applied) is
/// taken instead of the diagonal.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn eliminate_between<const K: usize>(
    a: &WhirlChain,
    start: usize,
    end: usize,
    front_end: RealBlock2,
    nodes: &mut [NodeFactor],
    border: &mut [[f64; 4]],
    corr: &mut [[f64; MAX]; MAX],
    s: &mut RealBlock2,
    w: &mut [[f64; MAX]; 2],
    v: &mut [[f64; 2]; MAX],
) -> Result<(), SplitPivotError> {
    let len = end - start;
    let nodes = &mut nodes[start..end];
    let upper = &a.upper[start..end];
    let lower = &a.lower[start..end];
    let border = &mut border[..len * K];
    for i in 0..len {
        let lu = RealLu::of(s)?;
        let x = lu.solve_block(&upper[i]);
        nodes[i] = NodeFactor { lu, x };
        let mut z = [[0.0; 2]; K];
        for k in 0..K {
            z[k] = lu.apply_real(w[0][k], w[1][k]);
            border[i * K + k] = [z[k][0], z[k][1], v[k][0], v[k][1]];
        }
        for r in 0..K {
            for c in 0..K {
                corr[r][c] -= v[r][0] * z[c][0] + v[r][1] * z[c][1];
            }
        }
        let lo = &lower[i];
        let next = if i + 1 < len {
            re(a, start + i + 1)
        } else {
            front_end
        };
        *s = sub(&next, &mul(lo, &x));
        for k in 0..K {
            w[0][k] = -(lo[0][0] * z[k][0] + lo[0][1] * z[k][1]);
            w[1][k] = -(lo[1][0] * z[k][0] + lo[1][1] * z[k][1]);
            v[k] = [
                -(v[k][0] * x[0][0] + v[k][1] * x[1][0]),
                -(v[k][0] * x[0][1] + v[k][1] * x[1][1]),
            ];
        }
    }
    Ok(())
}

impl ChainCondensation {
    fn new(layout: &Layout) -> Self {
        let m = layout.at.len();
        let last = layout.border_at[m - 1];
        ChainCondensation {
            nodes: vec![NodeFactor::default(); layout.n],
            border: vec![[0.0; 4]; last],
            bearings: [BearingFactor::default(); MAX],
            corr: [[0.0; MAX]; MAX],
        }
    }

    /// Eliminates every DOF of `a` but the kept translations.
    fn factor(&mut self, a: &WhirlChain, layout: &Layout) -> Result<(), SplitPivotError> {
        let (at, n) = (&layout.at[..], layout.n);
        let m = at.len();
        let (first, last) = (at[0], at[m - 1]);
        // After the last bearing node, from the shaft's end: its correction of the last
        // bearing node's block.
        let mut right = [[0.0; 2]; 2];
        if last + 1 < n {
            let mut t = re(a, n - 1);
            for i in (last + 1..n).rev() {
                let lu = RealLu::of(&t)?;
                let x = lu.solve_block(&a.lower[i - 1]);
                self.nodes[i] = NodeFactor { lu, x };
                let c = mul(&a.upper[i - 1], &x);
                if i - 1 > last {
                    t = sub(&re(a, i - 1), &c);
                } else {
                    right = c;
                }
            }
        }
        // The front of a bearing node as its diagonal block: the translational entry goes to
        // the condensed system complex, so it is zeroed here.
        let front_of = |node: usize| {
            let mut d = re(a, node);
            d[0][0] = 0.0;
            if node == last {
                d = sub(&d, &right);
            }
            d
        };
        // Before the first, from the other end.
        let mut s = if first == 0 { front_of(0) } else { re(a, 0) };
        for i in 0..first {
            let lu = RealLu::of(&s)?;
            let x = lu.solve_block(&a.upper[i]);
            self.nodes[i] = NodeFactor { lu, x };
            let next = if i + 1 < first {
                re(a, i + 1)
            } else {
                front_of(first)
            };
            s = sub(&next, &mul(&a.lower[i], &x));
        }
        self.corr = [[0.0; MAX]; MAX];
        let (mut w, mut v) = ([[0.0; MAX]; 2], [[0.0; 2]; MAX]);
        for j in 0..m {
            let node = at[j];
            // Split the front of bearing node `j`: `Z` kept, `Psi` eliminated.
            let corr = &mut self.corr;
            corr[j][j] += s[0][0];
            for k in 0..j {
                corr[j][k] += w[0][k];
                corr[k][j] += v[k][0];
            }
            let pivot = s[1][1];
            if !pivot.is_finite() || pivot == 0.0 {
                return Err(SplitPivotError);
            }
            let inv = 1.0 / pivot;
            let mut f = BearingFactor {
                inv,
                ..Default::default()
            };
            for k in 0..j {
                f.z[k] = w[1][k] * inv;
                f.v[k] = v[k][1];
            }
            f.z[j] = s[1][0] * inv;
            f.v[j] = s[0][1];
            for r in 0..=j {
                for c in 0..=j {
                    corr[r][c] -= f.v[r] * f.z[c];
                }
            }
            if j + 1 == m {
                self.bearings[j] = f;
                break;
            }
            let (up, lo) = (&a.upper[node], &a.lower[node]);
            f.x = [up[1][0] * inv, up[1][1] * inv];
            self.bearings[j] = f;
            let next = at[j + 1];
            let after = if node + 1 == next {
                front_of(next)
            } else {
                re(a, node + 1)
            };
            for r in 0..2 {
                for c in 0..2 {
                    s[r][c] = after[r][c] - lo[r][1] * f.x[c];
                }
            }
            for k in 0..=j {
                w[0][k] = -lo[0][1] * f.z[k];
                w[1][k] = -lo[1][1] * f.z[k];
                v[k] = [-f.v[k] * f.x[0], -f.v[k] * f.x[1]];
            }
            w[0][j] += lo[0][0];
            w[1][j] += lo[1][0];
            v[j][0] += up[0][0];
            v[j][1] += up[0][1];
            if node + 1 < next {
                let front_end = front_of(next);
                let (start, border) = (node + 1, &mut self.border[layout.border_at[j]..]);
                let (nodes, corr) = (&mut self.nodes, &mut self.corr);
                match j {
                    0 => eliminate_between::<1>(
                        a, start, next, front_end, nodes, border, corr, &mut s, &mut w, &mut v,
                    ),
                    1 => eliminate_between::<2>(
                        a, start, next, front_end, nodes, border, corr, &mut s, &mut w, &mut v,
                    ),
                    _ => eliminate_between::<3>(
                        a, start, next, front_end, nodes, border, corr, &mut s, &mut w, &mut v,
                    ),
                }?;
            }
        }
        Ok(())
    }

    /// Forward pass of the right-hand sides `src` (into `dst`, overwritten at every node but
    /// the kept translations) and their condensed right-hand sides `red[r][j]`.
    fn forward<const R: usize>(
        &self,
        a: &WhirlChain,
        layout: &Layout,
        src: [&[Complex64]; R],
        dst: [&mut [Complex64]; R],
        red: &mut [[Complex64; MAX]; R],
    ) {
        let (at, n) = (&layout.at[..], layout.n);
        let m = at.len();
        let (first, last) = (at[0], at[m - 1]);
        // The right-hand side of the running front, per right-hand side.
        let mut f = [[ZERO; 2]; R];
        for r in 0..R {
            f[r] = pair(src[r], 0);
        }
        for i in 0..first {
            let node = &self.nodes[i];
            for r in 0..R {
                let p = node.lu.apply(f[r]);
                put(dst[r], i, p);
                f[r] = minus(pair(src[r], i + 1), apply(&a.lower[i], p));
            }
        }
        let mut right = [[ZERO; 2]; R];
        if last + 1 < n {
            let mut g = [[ZERO; 2]; R];
            for r in 0..R {
                g[r] = pair(src[r], n - 1);
            }
            for i in (last + 1..n).rev() {
                let node = &self.nodes[i];
                for r in 0..R {
                    let p = node.lu.apply(g[r]);
                    put(dst[r], i, p);
                    let c = apply(&a.upper[i - 1], p);
                    if i - 1 > last {
                        g[r] = minus(pair(src[r], i - 1), c);
                    } else {
                        right[r] = c;
                    }
                }
            }
        }
        if first == last {
            for r in 0..R {
                f[r] = minus(f[r], right[r]);
            }
        }
        for j in 0..m {
            let node = at[j];
            let b = &self.bearings[j];
            let mut psi = [ZERO; R];
            for r in 0..R {
                red[r][j] = f[r][0];
                psi[r] = f[r][1] * b.inv;
                dst[r][2 * node + 1] = psi[r];
                for k in 0..=j {
                    red[r][k] -= psi[r] * b.v[k];
                }
            }
            if j + 1 == m {
                break;
            }
            let lo = &a.lower[node];
            let next = at[j + 1];
            for r in 0..R {
                let c = [psi[r] * lo[0][1], psi[r] * lo[1][1]];
                f[r] = minus(pair(src[r], node + 1), c);
            }
            let width = j + 1;
            let border = &self.border[layout.border_at[j]..];
            for (e, i) in (node + 1..next).enumerate() {
                let nf = &self.nodes[i];
                let bd = &border[e * width..(e + 1) * width];
                for r in 0..R {
                    let p = nf.lu.apply(f[r]);
                    put(dst[r], i, p);
                    for k in 0..width {
                        red[r][k] -= p[0] * bd[k][2] + p[1] * bd[k][3];
                    }
                    f[r] = minus(pair(src[r], i + 1), apply(&a.lower[i], p));
                }
            }
            if next == last {
                for r in 0..R {
                    f[r] = minus(f[r], right[r]);
                }
            }
        }
    }

    /// The back pass in place (`x` holds the forward pass's result) with the kept
    /// translations `xk[r]`, which are also written into `x`.
    fn back<const R: usize>(
        &self,
        layout: &Layout,
        x: [&mut [Complex64]; R],
        xk: &[[Complex64; MAX]; R],
    ) {
        let (at, n) = (&layout.at[..], layout.n);
        let m = at.len();
        let (first, last) = (at[0], at[m - 1]);
        for r in 0..R {
            let psi = self.bearings[m - 1].z[..m]
                .iter()
                .zip(&xk[r][..m])
                .fold(x[r][2 * last + 1], |acc, (z, k)| acc - k * z);
            put(x[r], last, [xk[r][m - 1], psi]);
        }
        for j in (0..m - 1).rev() {
            let (node, next) = (at[j], at[j + 1]);
            let width = j + 1;
            let border = &self.border[layout.border_at[j]..];
            for i in (node + 1..next).rev() {
                let nf = &self.nodes[i];
                let e = i - node - 1;
                let bd = &border[e * width..(e + 1) * width];
                for r in 0..R {
                    let mut y = minus(pair(x[r], i), apply(&nf.x, pair(x[r], i + 1)));
                    for k in 0..width {
                        y[0] -= xk[r][k] * bd[k][0];
                        y[1] -= xk[r][k] * bd[k][1];
                    }
                    put(x[r], i, y);
                }
            }
            let b = &self.bearings[j];
            for r in 0..R {
                let q = pair(x[r], node + 1);
                let mut psi = x[r][2 * node + 1] - q[0] * b.x[0] - q[1] * b.x[1];
                for k in 0..=j {
                    psi -= xk[r][k] * b.z[k];
                }
                put(x[r], node, [xk[r][j], psi]);
            }
        }
        for i in last + 1..n {
            let nf = &self.nodes[i];
            for r in 0..R {
                let y = minus(pair(x[r], i), apply(&nf.x, pair(x[r], i - 1)));
                put(x[r], i, y);
            }
        }
        for i in (0..first).rev() {
            let nf = &self.nodes[i];
            for r in 0..R {
                let y = minus(pair(x[r], i), apply(&nf.x, pair(x[r], i + 1)));
                put(x[r], i, y);
            }
        }
    }
}

/// Reusable storage for solving [`SplitStiffness`] systems by condensation onto the bearing
/// nodes' translations.
#[derive(Debug, Clone)]
pub(crate) struct SegmentLu {
    layout: Layout,
    /// The bearing-node index of every coupling of the stiffness.
    coupling_at: Vec<usize>,
    forward: ChainCondensation,
    backward: ChainCondensation,
    /// LU (row-exchanged, unit lower) of the condensed `2 M` system.
    red: [[Complex64; DIM]; DIM],
    perm: [usize; DIM],
}

impl SegmentLu {
    /// Storage for `k` of `rotor`; `None` without bearings or with more than
    /// [`MAX_BEARING_NODES`] bearing nodes.
    pub(crate) fn new(rotor: &crate::model::Rotor, k: &SplitStiffness) -> Option<Self> {
        let mut at: Vec<usize> = rotor.bearings.iter().map(|b| b.node).collect();
        at.sort_unstable();
        at.dedup();
        if at.is_empty() || at.len() > MAX_BEARING_NODES {
            return None;
        }
        let coupling_at = k
            .couplings
            .iter()
            .map(|c| at.binary_search(&c.node).ok())
            .collect::<Option<Vec<usize>>>()?;
        let mut border_at = [0; MAX];
        for j in 1..at.len() {
            border_at[j] = border_at[j - 1] + j * (at[j] - at[j - 1] - 1);
        }
        let layout = Layout {
            at,
            n: k.nodes(),
            border_at,
        };
        Some(SegmentLu {
            coupling_at,
            forward: ChainCondensation::new(&layout),
            backward: ChainCondensation::new(&layout),
            layout,
            red: [[ZERO; DIM]; DIM],
            perm: [0; DIM],
        })
    }

    /// Condenses both chains onto the kept translations and factorises the condensed
    /// system. Does not allocate.
    pub(crate) fn factor(&mut self, k: &SplitStiffness) -> Result<(), SplitPivotError> {
        self.forward.factor(&k.forward, &self.layout)?;
        self.backward.factor(&k.backward, &self.layout)?;
        let at = &self.layout.at;
        let m = at.len();
        let size = 2 * m;
        let a = &mut self.red;
        for (h, (chain, cond)) in [(&k.forward, &self.forward), (&k.backward, &self.backward)]
            .into_iter()
            .enumerate()
        {
            for r in 0..m {
                for c in 0..m {
                    a[2 * r + h][2 * c + h] = Complex64::new(cond.corr[r][c], 0.0);
                    a[2 * r + h][2 * c + 1 - h] = ZERO;
                }
                a[2 * r + h][2 * r + h] += chain.diag[at[r]][0][0];
            }
        }
        for (c, &j) in k.couplings.iter().zip(&self.coupling_at) {
            a[2 * j][2 * j + 1] += c.fg;
            a[2 * j + 1][2 * j] += c.gf;
        }
        match m {
            1 => small_lu::factor(a, &mut self.perm, 2, 0.0),
            2 => small_lu::factor(a, &mut self.perm, 4, 0.0),
            3 => small_lu::factor(a, &mut self.perm, 6, 0.0),
            _ => small_lu::factor(a, &mut self.perm, size, 0.0),
        }
    }

    fn reduced_solve(&self, rhs: &[Complex64; DIM]) -> [Complex64; DIM] {
        match self.layout.at.len() {
            1 => small_lu::solve(&self.red, &self.perm, rhs, 2),
            2 => small_lu::solve(&self.red, &self.perm, rhs, 4),
            3 => small_lu::solve(&self.red, &self.perm, rhs, 6),
            _ => small_lu::solve(&self.red, &self.perm, rhs, DIM),
        }
    }

    /// With the last factorisation of `k`, solves `K' (qf, qb) = (load, 0)` and
    /// `K' (zf, zb) = (pf, pb)`. Does not allocate.
    pub(crate) fn solve_load_and_probe(
        &self,
        k: &SplitStiffness,
        rhs: &SplitRhs,
        out: &mut SplitSolution,
    ) {
        let (load, pf, pb) = rhs.parts();
        let (qf, qb, zf, zb) = out.parts_mut();
        let layout = &self.layout;
        let m = layout.at.len();
        let mut red_f = [[ZERO; MAX]; 2];
        let mut red_b = [[ZERO; MAX]; 1];
        self.forward.forward(
            &k.forward,
            layout,
            [load, pf],
            [&mut *qf, &mut *zf],
            &mut red_f,
        );
        self.backward
            .forward(&k.backward, layout, [pb], [&mut *zb], &mut red_b);
        let (mut rq, mut rz) = ([ZERO; DIM], [ZERO; DIM]);
        for j in 0..m {
            rq[2 * j] = red_f[0][j];
            rz[2 * j] = red_f[1][j];
            rz[2 * j + 1] = red_b[0][j];
        }
        let (xq, xz) = (self.reduced_solve(&rq), self.reduced_solve(&rz));
        let (mut kf, mut kb) = ([[ZERO; MAX]; 2], [[ZERO; MAX]; 2]);
        for j in 0..m {
            kf[0][j] = xq[2 * j];
            kf[1][j] = xz[2 * j];
            kb[0][j] = xq[2 * j + 1];
            kb[1][j] = xz[2 * j + 1];
        }
        self.forward.back(layout, [qf, zf], &kf);
        // The backward chain's load is zero: its forward pass is zero everywhere.
        qb.fill(ZERO);
        self.backward.back(layout, [qb, zb], &kb);
    }
}
#[cfg(test)]
mod tests {
    use crate::model::*;
    use crate::solvers::Sweeper;

    /// The uniform shaft of the benchmarks: 1 m, d = 0.05 m, `n` equal elements, anisotropic
    /// bearings at both ends, unbalance at mid-span.
    fn uniform_shaft(n: usize) -> Rotor {
        let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let el = ShaftElement::new(
            1.0 / n as f64,
            0.05,
            0.0,
            steel,
            None,
            BeamTheory::Timoshenko,
        )
        .unwrap();
        let c = BearingCoefficients {
            kxx: 1e7,
            kyy: 5e6,
            cxx: 1e3,
            cyy: 1e3,
            ..Default::default()
        };
        let bearings = vec![
            Bearing::constant(0, c).unwrap(),
            Bearing::constant(n, c).unwrap(),
        ];
        let unb = vec![Unbalance::new(n / 2, 1e-4, 0.0).unwrap()];
        Rotor::new("uniform", vec![el; n], vec![], bearings, vec![], unb).unwrap()
    }

    /// How many of 3000 points from 10 to 3010 rad/s the condensation hands to the spiked
    /// chains (its acceptance is 2 eps backward error), for the shipped real-plane rotors and
    /// the benchmarks' uniform shafts: bounded by the counts measured when the bearing slopes
    /// were first condensed in real arithmetic (a rise is a regression of the method), and
    /// the split path as a whole accepts every point.
    #[test]
    fn condensation_hands_over_few_points() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../rotors/");
        let mut rotors: Vec<(String, Rotor, usize)> = [
            ("nelson-mcvaugh.toml", 0),
            ("nelson-mcvaugh-rayleigh.toml", 0),
            ("kikuchi-three-disk.toml", BOUND_KIKUCHI),
        ]
        .iter()
        .map(|&(f, b)| {
            (
                f.to_string(),
                Rotor::from_file(format!("{dir}{f}")).unwrap(),
                b,
            )
        })
        .collect();
        for (n, b) in [
            (2, BOUND_U2),
            (10, BOUND_U10),
            (100, BOUND_U100),
            (1000, BOUND_U1000),
        ] {
            rotors.push((format!("uniform {n}"), uniform_shaft(n), b));
        }
        for (name, r, bound) in &rotors {
            let mut s = Sweeper::new(r).unwrap();
            let pts = 3000;
            for i in 0..pts {
                let w = 10.0 + 3000.0 * i as f64 / pts as f64;
                s.solve(w).unwrap();
            }
            let handed = s.condensed_misses();
            println!("{name}: {handed} of {pts} handed over");
            assert!(handed <= *bound, "{name}: {handed} > {bound}");
            assert_eq!(s.split_misses(), 0, "{name}");
        }
    }
    const BOUND_KIKUCHI: usize = 46;
    const BOUND_U2: usize = 52;
    const BOUND_U10: usize = 33;
    const BOUND_U100: usize = 4;
    const BOUND_U1000: usize = 7;
}

//! Solver of the real-plane dynamic stiffness in forward/backward coordinates
//! ([`SplitStiffness`]) by condensation onto the BEARING nodes, in real arithmetic between them.
//!
//! In each chain every entry is real except the diagonal blocks of the nodes carrying bearings
//! (damping and cross-coupling make them complex): element blocks are real, and disks add real
//! terms (`-m lambda^2`, `-Jd lambda^2 +- Ip omega lambda`). The f-g coupling of anisotropic
//! bearings also sits on bearing nodes. So with the bearing nodes `s_0 < .. < s_{M-1}` kept
//! for last, every other node is eliminated in REAL arithmetic, segment by segment: the outer
//! segments (before `s_0`, after `s_{M-1}`) condense onto their bearing node, each interior
//! segment between `s_j` and `s_{j+1}` onto both (a real super-element: corrections of the two
//! diagonal blocks and the coupling blocks between them). What is left is a dense complex
//! system on the bearing nodes' DOFs (`4 M`: both chains, translation and slope), with the
//! bearings and the f-g couplings in it, solved by LU with partial pivoting. A right-hand side
//! then costs one real-matrix forward pass a chain (condensing the load onto the bearing nodes),
//! the small solve and one back pass.
//!
//! No symmetry is assumed: the row blocks (bearing node, interior node) are carried along the
//! elimination next to the column blocks. A pivot that vanishes is an error; an
//! ill-conditioned segment that passes makes a poor answer, which the caller's backward-error
//! check of the full system rejects (then the other solvers take over). The segments
//! eliminate interior nodes from one end only, so a segment whose Schur complements come
//! near singularity (a clamped-clamped resonance of the segment) is the weak point that check
//! guards.

// Index loops mirror the block formulas.
#![allow(clippy::needless_range_loop)]

use super::small_lu;
use super::split_lu::{SplitPivotError, SplitRhs, SplitSolution};
use crate::assembly::{RealBlock2, SplitStiffness, WhirlChain};
use num_complex::Complex64;

/// The largest number of bearing nodes this solver takes (a dense `4 M` complex system a
/// point); rotors with more use the spiked chains of `split_lu`.
pub(crate) const MAX_BEARING_NODES: usize = 4;
const DIM: usize = 4 * MAX_BEARING_NODES;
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
    fn apply(&self, w0: Complex64, w1: Complex64) -> (Complex64, Complex64) {
        let (w0, w1) = if self.swap { (w1, w0) } else { (w0, w1) };
        let y1 = (w1 - w0 * self.l) * self.inv1;
        let y0 = (w0 - y1 * self.u01) * self.inv0;
        (y0, y1)
    }

    /// `S^-1 B` for a real block.
    #[inline(always)]
    fn solve_block(&self, b: &RealBlock2) -> RealBlock2 {
        let (b0, b1) = if self.swap {
            (b[1], b[0])
        } else {
            (b[0], b[1])
        };
        let mut x = [[0.0; 2]; 2];
        for c in 0..2 {
            let y1 = (b1[c] - self.l * b0[c]) * self.inv1;
            x[1][c] = y1;
            x[0][c] = (b0[c] - self.u01 * y1) * self.inv0;
        }
        x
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
fn sub_assign(a: &mut RealBlock2, b: &RealBlock2) {
    for r in 0..2 {
        for c in 0..2 {
            a[r][c] -= b[r][c];
        }
    }
}

#[inline(always)]
fn neg(a: &RealBlock2) -> RealBlock2 {
    [[-a[0][0], -a[0][1]], [-a[1][0], -a[1][1]]]
}

/// `B (p0, p1)` for a real block and a complex vector.
#[inline(always)]
fn apply_real(b: &RealBlock2, p0: Complex64, p1: Complex64) -> (Complex64, Complex64) {
    (p0 * b[0][0] + p1 * b[0][1], p0 * b[1][0] + p1 * b[1][1])
}

/// The factors of one eliminated node `i` of a segment: the LU of its Schur complement,
/// `X_i = S_i^-1 (block to i + 1)`, and with a bearing node `c` on the segment's left,
/// `Z_i = S_i^-1 (block (i, c))` and the row block `V_i = (block (c, i))`.
#[derive(Debug, Clone, Copy, Default)]
struct NodeFactor {
    lu: RealLu,
    x: RealBlock2,
    z: RealBlock2,
    v: RealBlock2,
}

/// Nodes `[start, end)` eliminated together, between bearing nodes `left` and `right`
/// (indices into the bearing nodes; `None` at a shaft end).
#[derive(Debug, Clone, Copy)]
struct Segment {
    start: usize,
    end: usize,
    left: Option<usize>,
    right: Option<usize>,
}

/// One chain's condensation: the node factors and, on the bearing nodes, the real
/// corrections of the diagonal blocks and the blocks between consecutive bearing nodes.
#[derive(Debug, Clone)]
struct ChainCondensation {
    nodes: Vec<NodeFactor>,
    corr: [RealBlock2; MAX_BEARING_NODES],
    /// Block (`s_j`, `s_{j+1}`) and (`s_{j+1}`, `s_j`) after the elimination.
    up: [RealBlock2; MAX_BEARING_NODES],
    down: [RealBlock2; MAX_BEARING_NODES],
}

impl ChainCondensation {
    fn new(nodes: usize) -> Self {
        ChainCondensation {
            nodes: vec![NodeFactor::default(); nodes],
            corr: [[[0.0; 2]; 2]; MAX_BEARING_NODES],
            up: [[[0.0; 2]; 2]; MAX_BEARING_NODES],
            down: [[[0.0; 2]; 2]; MAX_BEARING_NODES],
        }
    }

    /// Eliminates every segment of `a` (the real parts of the diagonal blocks off the
    /// bearing nodes, which are real).
    fn factor(&mut self, a: &WhirlChain, segments: &[Segment]) -> Result<(), SplitPivotError> {
        let re = |i: usize| {
            let d = &a.diag[i];
            [[d[0][0].re, d[0][1].re], [d[1][0].re, d[1][1].re]]
        };
        self.corr = [[[0.0; 2]; 2]; MAX_BEARING_NODES];
        for seg in segments {
            let (start, end) = (seg.start, seg.end);
            if start == end {
                // Adjacent bearing nodes: their element block couples them directly.
                if let Some(j) = seg.left {
                    self.up[j] = a.upper[start - 1];
                    self.down[j] = a.lower[start - 1];
                }
                continue;
            }
            let mut s = re(start);
            // Blocks (c, i) and (i, c) to the left bearing node c.
            let (mut v, mut w) = match seg.left {
                Some(_) => (a.upper[start - 1], a.lower[start - 1]),
                None => ([[0.0; 2]; 2], [[0.0; 2]; 2]),
            };
            for i in start..end {
                let lu = RealLu::of(&s)?;
                let mut node = NodeFactor {
                    lu,
                    ..Default::default()
                };
                if let Some(j) = seg.left {
                    let z = lu.solve_block(&w);
                    sub_assign(&mut self.corr[j], &mul(&v, &z));
                    node.z = z;
                    node.v = v;
                }
                if i + 1 < end || seg.right.is_some() {
                    let x = lu.solve_block(&a.upper[i]);
                    let lo = &a.lower[i];
                    node.x = x;
                    if i + 1 < end {
                        s = re(i + 1);
                        sub_assign(&mut s, &mul(lo, &x));
                        if seg.left.is_some() {
                            w = neg(&mul(lo, &node.z));
                            v = neg(&mul(&v, &x));
                        }
                    } else if let Some(k) = seg.right {
                        sub_assign(&mut self.corr[k], &mul(lo, &x));
                        if let Some(j) = seg.left {
                            self.up[j] = neg(&mul(&v, &x));
                            self.down[j] = neg(&mul(lo, &node.z));
                        }
                    }
                }
                self.nodes[i] = node;
            }
        }
        Ok(())
    }

    /// `dst = S^-1`-forward pass of `src` over every segment (`dst` at the bearing nodes is
    /// left alone) and the condensed right-hand side of chain `h` added into `red`.
    fn forward(
        &self,
        a: &WhirlChain,
        segments: &[Segment],
        src: &[Complex64],
        dst: &mut [Complex64],
        h: usize,
        red: &mut [Complex64; DIM],
    ) {
        for seg in segments {
            let (start, end) = (seg.start, seg.end);
            if start == end {
                continue;
            }
            let (mut p0, mut p1) = (ZERO, ZERO);
            for i in start..end {
                let node = &self.nodes[i];
                let (mut w0, mut w1) = (src[2 * i], src[2 * i + 1]);
                if i > start {
                    let (a0, a1) = apply_real(&a.lower[i - 1], p0, p1);
                    w0 -= a0;
                    w1 -= a1;
                }
                (p0, p1) = node.lu.apply(w0, w1);
                dst[2 * i] = p0;
                dst[2 * i + 1] = p1;
                if let Some(j) = seg.left {
                    let (a0, a1) = apply_real(&node.v, p0, p1);
                    red[4 * j + 2 * h] -= a0;
                    red[4 * j + 2 * h + 1] -= a1;
                }
            }
            if let Some(k) = seg.right {
                let (a0, a1) = apply_real(&a.lower[end - 1], p0, p1);
                red[4 * k + 2 * h] -= a0;
                red[4 * k + 2 * h + 1] -= a1;
            }
        }
    }

    /// The back pass in place over every segment with the bearing nodes' solution `xr`
    /// (chain `h`), which is also written at the bearing nodes.
    fn back(
        &self,
        segments: &[Segment],
        at: &[usize],
        x: &mut [Complex64],
        h: usize,
        xr: &[Complex64; DIM],
    ) {
        for seg in segments {
            let (start, end) = (seg.start, seg.end);
            let (mut q0, mut q1) = match seg.right {
                Some(k) => (xr[4 * k + 2 * h], xr[4 * k + 2 * h + 1]),
                None => (ZERO, ZERO),
            };
            let (c0, c1) = match seg.left {
                Some(j) => (xr[4 * j + 2 * h], xr[4 * j + 2 * h + 1]),
                None => (ZERO, ZERO),
            };
            for i in (start..end).rev() {
                let node = &self.nodes[i];
                let (mut y0, mut y1) = (x[2 * i], x[2 * i + 1]);
                if i + 1 < end || seg.right.is_some() {
                    let (a0, a1) = apply_real(&node.x, q0, q1);
                    y0 -= a0;
                    y1 -= a1;
                }
                if seg.left.is_some() {
                    let (a0, a1) = apply_real(&node.z, c0, c1);
                    y0 -= a0;
                    y1 -= a1;
                }
                (q0, q1) = (y0, y1);
                x[2 * i] = y0;
                x[2 * i + 1] = y1;
            }
        }
        for (j, &node) in at.iter().enumerate() {
            x[2 * node] = xr[4 * j + 2 * h];
            x[2 * node + 1] = xr[4 * j + 2 * h + 1];
        }
    }
}

/// Reusable storage for solving [`SplitStiffness`] systems by condensation onto the bearing
/// nodes.
#[derive(Debug, Clone)]
pub(crate) struct SegmentLu {
    /// The bearing nodes, increasing.
    at: Vec<usize>,
    /// The bearing-node index of every coupling of the stiffness.
    coupling_at: Vec<usize>,
    segments: Vec<Segment>,
    forward: ChainCondensation,
    backward: ChainCondensation,
    /// LU (row-exchanged, unit lower) of the condensed `4 M` system.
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
        let n = k.nodes();
        let mut segments = Vec::new();
        if at[0] > 0 {
            segments.push(Segment {
                start: 0,
                end: at[0],
                left: None,
                right: Some(0),
            });
        }
        for j in 0..at.len() - 1 {
            segments.push(Segment {
                start: at[j] + 1,
                end: at[j + 1],
                left: Some(j),
                right: Some(j + 1),
            });
        }
        let last = at.len() - 1;
        if at[last] + 1 < n {
            segments.push(Segment {
                start: at[last] + 1,
                end: n,
                left: Some(last),
                right: None,
            });
        }
        Some(SegmentLu {
            at,
            coupling_at,
            segments,
            forward: ChainCondensation::new(n),
            backward: ChainCondensation::new(n),
            red: [[ZERO; DIM]; DIM],
            perm: [0; DIM],
        })
    }

    /// Condenses both chains onto the bearing nodes and factorises the condensed system.
    /// Does not allocate.
    pub(crate) fn factor(&mut self, k: &SplitStiffness) -> Result<(), SplitPivotError> {
        self.forward.factor(&k.forward, &self.segments)?;
        self.backward.factor(&k.backward, &self.segments)?;
        let m = self.at.len();
        let size = 4 * m;
        let a = &mut self.red;
        for r in 0..size {
            a[r][..size].fill(ZERO);
        }
        for (h, (chain, cond)) in [(&k.forward, &self.forward), (&k.backward, &self.backward)]
            .into_iter()
            .enumerate()
        {
            for (j, &node) in self.at.iter().enumerate() {
                for r in 0..2 {
                    for c in 0..2 {
                        a[4 * j + 2 * h + r][4 * j + 2 * h + c] =
                            chain.diag[node][r][c] + cond.corr[j][r][c];
                        if j + 1 < m {
                            a[4 * j + 2 * h + r][4 * (j + 1) + 2 * h + c] =
                                Complex64::new(cond.up[j][r][c], 0.0);
                            a[4 * (j + 1) + 2 * h + r][4 * j + 2 * h + c] =
                                Complex64::new(cond.down[j][r][c], 0.0);
                        }
                    }
                }
            }
        }
        for (c, &j) in k.couplings.iter().zip(&self.coupling_at) {
            a[4 * j][4 * j + 2] += c.fg;
            a[4 * j + 2][4 * j] += c.gf;
        }
        match m {
            1 => small_lu::factor(a, &mut self.perm, 4, 0.0),
            2 => small_lu::factor(a, &mut self.perm, 8, 0.0),
            3 => small_lu::factor(a, &mut self.perm, 12, 0.0),
            _ => small_lu::factor(a, &mut self.perm, DIM, 0.0),
        }
    }

    fn reduced_solve(&self, rhs: &[Complex64; DIM]) -> [Complex64; DIM] {
        match self.at.len() {
            1 => small_lu::solve(&self.red, &self.perm, rhs, 4),
            2 => small_lu::solve(&self.red, &self.perm, rhs, 8),
            3 => small_lu::solve(&self.red, &self.perm, rhs, 12),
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
        let (mut rq, mut rz) = ([ZERO; DIM], [ZERO; DIM]);
        for (j, &node) in self.at.iter().enumerate() {
            for d in 0..2 {
                rq[4 * j + d] = load[2 * node + d];
                rz[4 * j + d] = pf[2 * node + d];
                rz[4 * j + 2 + d] = pb[2 * node + d];
            }
        }
        let segs = &self.segments;
        self.forward.forward(&k.forward, segs, load, qf, 0, &mut rq);
        self.forward.forward(&k.forward, segs, pf, zf, 0, &mut rz);
        self.backward.forward(&k.backward, segs, pb, zb, 1, &mut rz);
        let (xq, xz) = (self.reduced_solve(&rq), self.reduced_solve(&rz));
        self.forward.back(segs, &self.at, qf, 0, &xq);
        self.forward.back(segs, &self.at, zf, 0, &xz);
        qb.fill(ZERO);
        self.backward.back(segs, &self.at, qb, 1, &xq);
        self.backward.back(segs, &self.at, zb, 1, &xz);
    }
}

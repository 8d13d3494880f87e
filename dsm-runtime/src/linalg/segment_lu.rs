//! Solver of the real-plane dynamic stiffness in forward/backward coordinates
//! ([`CircularStiffness`]) by condensation onto the TRANSLATIONS of the bearing nodes, in real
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
//! bearing nodes, `M - 1` between the last two). What is left is a dense complex system of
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
//!
//! The span between the first and the last bearing node is eliminated as rows of lanes in
//! memory (right-hand sides, the next node's columns, the kept translations), which the
//! compiler turns into vector code; the shaft ends outside it, short in practice, keep scalar
//! 2x2 code. The border's condensed entries are sums over the whole span with far larger
//! partial sums, so they are summed with their rounding errors carried (two-sum): the backward
//! error then does not grow with the span's length.

// Index loops mirror the block formulas.
#![allow(clippy::needless_range_loop)]

use super::small_lu;
use super::small_lu::ZeroPivot;
use super::spiked_lu::{CircularRhs, CircularSolution};
use crate::assembly::{Block2, CircularStiffness, RealBlock2, WhirlChain};
use num_complex::Complex64;

/// The largest number of bearing nodes this solver takes (a dense `2 M` complex system a
/// point); rotors with more use the spiked chains of `spiked_lu`.
pub(crate) const MAX_BEARING_NODES: usize = 4;
const MAX: usize = MAX_BEARING_NODES;
/// Size of the condensed system: the kept translation of bearing node `j` in chain `h`
/// (0 forward, 1 backward) is unknown `2 j + h`.
const DIM: usize = 2 * MAX;
const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// LU of a real 2x2 Schur complement, its rows exchanged iff `SWAP` (partial pivoting: the
/// exchange is decided once a node, so that every solve with it is straight-line code).
#[derive(Debug, Clone, Copy, Default)]
struct RealLu<const SWAP: bool> {
    l: f64,
    inv0: f64,
    u01: f64,
    inv1: f64,
}

/// Whether `p` is finite and not zero (two float comparisons; false for NaN).
#[inline(always)]
fn usable_pivot(p: f64) -> bool {
    let a = p.abs();
    a > 0.0 && a <= f64::MAX
}

/// Whether partial pivoting exchanges the rows of `s`.
#[inline(always)]
fn pivot_swaps(s: &RealBlock2) -> bool {
    s[1][0].abs() > s[0][0].abs()
}

impl<const SWAP: bool> RealLu<SWAP> {
    #[inline(always)]
    fn of(s: &RealBlock2) -> Result<Self, ZeroPivot> {
        let (r0, r1) = if SWAP { (s[1], s[0]) } else { (s[0], s[1]) };
        if !usable_pivot(r0[0]) {
            return Err(ZeroPivot);
        }
        let inv0 = 1.0 / r0[0];
        let l = r1[0] * inv0;
        let u11 = r1[1] - l * r0[1];
        if !usable_pivot(u11) {
            return Err(ZeroPivot);
        }
        Ok(RealLu {
            l,
            inv0,
            u01: r0[1],
            inv1: 1.0 / u11,
        })
    }

    /// `S^-1 (w0, w1)` for a complex vector.
    #[inline(always)]
    fn apply(&self, w: [Complex64; 2]) -> [Complex64; 2] {
        let (w0, w1) = if SWAP { (w[1], w[0]) } else { (w[0], w[1]) };
        let y1 = (w1 - w0 * self.l) * self.inv1;
        let y0 = (w0 - y1 * self.u01) * self.inv0;
        [y0, y1]
    }

    /// `S^-1 (w0, w1)` for a real vector.
    #[inline(always)]
    fn apply_real(&self, w0: f64, w1: f64) -> [f64; 2] {
        let (w0, w1) = if SWAP { (w1, w0) } else { (w0, w1) };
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
fn real_part(d: &Block2) -> RealBlock2 {
    [[d[0][0].re, d[0][1].re], [d[1][0].re, d[1][1].re]]
}

/// The real part of the diagonal block of node `i`.
#[inline(always)]
fn re(a: &WhirlChain, i: usize) -> RealBlock2 {
    real_part(&a.diag[i])
}

/// One eliminated node's factor for the back pass, `X = S^-1 (block to the node eliminated
/// after it, or to the front it passes its Schur complement to)` (its Schur complement `S` is
/// only needed in the fused forward pass).
#[derive(Debug, Clone, Copy, Default)]
struct NodeFactor {
    x: RealBlock2,
}

/// One kept translation `Z_s` of bearing node `s` and the elimination of its slope `Psi_s`
/// right after it: `x = (block (Psi_s, node s + 1)) / pivot`, and for every kept
/// translation `k <= j` the solved column border `z[k] = (Psi_s, Z_k) / pivot` and the row
/// border `v[k] = (Z_k, Psi_s)`.
#[derive(Debug, Clone, Copy, Default)]
struct BearingFactor {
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
}

/// Row widths (lanes, padded) of the bordered elimination of a chain with `R` right-hand
/// sides, by border width `K = 1..=3`: `2 R` lanes of right-hand sides (re, im each), the two
/// columns of the next node and `K` kept translations; padded to whole vector registers.
const WIDTHS_R2: [usize; MAX - 1] = [8, 8, 12];
const WIDTHS_R1: [usize; MAX - 1] = [6, 6, 8];

/// One chain's condensation.
#[derive(Debug, Clone)]
struct ChainCondensation {
    /// The factors of the nodes outside the bearing nodes' span (before the first, after the
    /// last), eliminated without a border.
    nodes: Vec<NodeFactor>,
    /// Per node between bearing nodes its two SOLVED rows `S^-1 [f | B | w]` (lanes as
    /// [`Row`]: the forward pass's result, `X = S^-1 B` with `B` the block to the node
    /// eliminated after it, and the solved column border `z = S^-1 w`): all the back pass
    /// needs, segment by segment.
    solved: Vec<f64>,
    /// Start in `solved` of the nodes between bearing nodes `j - 1` and `j` (`j >= 1`).
    seg_at: [usize; MAX],
    /// Row widths by border width `K = 1..=3` (`WIDTHS_R2` or `WIDTHS_R1`).
    widths: [usize; MAX - 1],
    bearings: [BearingFactor; MAX],
    /// Real part of the condensed system on the kept translations without the original
    /// translational diagonal entries of the bearing nodes (which are added complex).
    corr: [[f64; MAX]; MAX],
}

/// The running front of the elimination: the Schur complement `s` of the next node, its
/// column border `w[dof][k]` and row border `v[k][dof]` to the kept translations, and per
/// right-hand side the front's reduced right-hand side `f`.
struct Front<const R: usize> {
    s: RealBlock2,
    w: [[f64; MAX]; 2],
    v: [[f64; 2]; MAX],
    f: [[Complex64; 2]; R],
}
/// The elimination of a segment with `R` right-hand sides and `K` kept translations works on
/// rows of `W` lanes: lanes `0..2 R` the right-hand sides (re, im each), lanes `2 R, 2 R + 1`
/// (the node lanes) the columns of the front node, then `K` lanes of kept translations, then
/// padding. A node's two rows live in its slot of the solved storage: first its front (its
/// Schur complement in the node lanes, its column border and reduced right-hand sides), then,
/// eliminated in place, its solved rows `S^-1 [f | B | w]`. Kept translation `k`'s row holds
/// its row border in the node lanes, its part of `corr` in the kept lanes and its condensed
/// right-hand sides, followed by a row of the rounding errors of those sums (see
/// [`eliminate_node`]). One elimination step is then the same few operations on every lane of
/// rows in memory, which the compiler turns into whole-register vector code.
type Row<const W: usize> = [f64; W];

/// Fills the padding lanes of `row` with copies of its last lane in use: any finite value
/// would do (lanes never mix), and a copy rather than a zero keeps LLVM from the register
/// form of `vmovq` (0x66 0x0F 0xD6), which valgrind 3.19 (the instruction counts) cannot
/// decode.
#[inline(always)]
fn pad<const K: usize, const R: usize, const W: usize>(row: &mut Row<W>) {
    let used = 2 * R + 2 + K;
    for c in used..W {
        row[c] = row[used - 1];
    }
}

/// Writes the front `fr` into the slot `slot` (two rows).
#[inline(always)]
fn write_front<const K: usize, const R: usize, const W: usize>(fr: &Front<R>, slot: &mut [Row<W>]) {
    let nl = 2 * R;
    for (d, row) in slot.iter_mut().take(2).enumerate() {
        for r in 0..R {
            row[2 * r] = fr.f[r][d].re;
            row[2 * r + 1] = fr.f[r][d].im;
        }
        row[nl] = fr.s[d][0];
        row[nl + 1] = fr.s[d][1];
        for k in 0..K {
            row[nl + 2 + k] = fr.w[d][k];
        }
        pad::<K, R, W>(row);
    }
}

/// Reads the front `fr` from the slot `slot` (the inverse of [`write_front`]).
#[inline(always)]
fn read_front<const K: usize, const R: usize, const W: usize>(slot: &[Row<W>], fr: &mut Front<R>) {
    let nl = 2 * R;
    for (d, row) in slot.iter().take(2).enumerate() {
        for r in 0..R {
            fr.f[r][d] = Complex64::new(row[2 * r], row[2 * r + 1]);
        }
        fr.s[d] = [row[nl], row[nl + 1]];
        for k in 0..K {
            fr.w[d][k] = row[nl + 2 + k];
        }
    }
}

/// Writes the kept translations' rows from the front's row border, `corr` and `red`, each
/// followed by its (zero) row of rounding errors (kept in memory, not in registers: so the
/// compiler vectorises their updates as the front's).
#[inline(always)]
fn write_kept<const K: usize, const R: usize, const W: usize>(
    fr: &Front<R>,
    corr: &[[f64; MAX]; MAX],
    red: &[[Complex64; MAX]; R],
    kept: &mut [Row<W>],
) {
    let nl = 2 * R;
    for (k, pair) in kept.chunks_exact_mut(2).take(K).enumerate() {
        let [row, comp] = pair else { continue };
        *comp = [0.0; W];
        for r in 0..R {
            row[2 * r] = red[r][k].re;
            row[2 * r + 1] = red[r][k].im;
        }
        row[nl] = fr.v[k][0];
        row[nl + 1] = fr.v[k][1];
        for c in 0..K {
            row[nl + 2 + c] = corr[k][c];
        }
        pad::<K, R, W>(row);
    }
}

/// The inverse of [`write_kept`], the rounding errors added.
#[inline(always)]
fn read_kept<const K: usize, const R: usize, const W: usize>(
    kept: &[Row<W>],
    fr: &mut Front<R>,
    corr: &mut [[f64; MAX]; MAX],
    red: &mut [[Complex64; MAX]; R],
) {
    let nl = 2 * R;
    for (k, pair) in kept.chunks_exact(2).take(K).enumerate() {
        let [row, comp] = pair else { continue };
        for r in 0..R {
            red[r][k] = Complex64::new(row[2 * r] + comp[2 * r], row[2 * r + 1] + comp[2 * r + 1]);
        }
        fr.v[k] = [row[nl], row[nl + 1]];
        for c in 0..K {
            corr[k][c] = row[nl + 2 + c] + comp[nl + 2 + c];
        }
    }
}

/// Writes into `slot` the rows of node `i` before its elimination starts: its right-hand
/// sides `src` and its diagonal block `diag` (real part; or a front block) in the node lanes.
#[inline(always)]
fn write_node<const R: usize, const W: usize>(
    slot: &mut [Row<W>],
    src: &[&[[Complex64; 2]]; R],
    i: usize,
    diag: &RealBlock2,
) {
    let nl = 2 * R;
    let v: [&[Complex64; 2]; R] = std::array::from_fn(|r| &src[r][i]);
    for (d, row) in slot.iter_mut().take(2).enumerate() {
        for r in 0..R {
            let v = v[r][d];
            row[2 * r] = v.re;
            row[2 * r + 1] = v.im;
        }
        row[nl] = diag[d][0];
        row[nl + 1] = diag[d][1];
        for c in nl + 2..W {
            row[c] = 0.0;
        }
    }
}

/// Eliminates the front node in `rows[0..2]` (partial pivoting on its 2x2 Schur complement)
/// with `to_next` its block to the next node and `from_next` the next node's block to it:
/// leaves its solved rows `S^-1 [f | to_next | w]` there, and updates the next node's rows
/// `rows[2..4]` into its front and the kept rows. `ok` is cleared if a pivot is not usable
/// (checked once a segment: a bad pivot only spoils the lanes, it does not trap).
#[inline(always)]
fn eliminate_node<const K: usize, const R: usize, const W: usize>(
    rows: &mut [Row<W>; 4],
    to_next: &RealBlock2,
    from_next: &RealBlock2,
    kept: &mut [Row<W>],
    ok: &mut bool,
) {
    let nl = 2 * R;
    let swap = rows[1][nl].abs() > rows[0][nl].abs();
    let (i0, i1) = (swap as usize, !swap as usize);
    let (p00, p01, p10, p11) = (
        rows[i0][nl],
        rows[i0][nl + 1],
        rows[i1][nl],
        rows[i1][nl + 1],
    );
    let inv0 = 1.0 / p00;
    let l = p10 * inv0;
    let u11 = p11 - l * p01;
    let inv1 = 1.0 / u11;
    *ok &= usable_pivot(p00) & usable_pivot(u11);
    for d in 0..2 {
        rows[d][nl] = to_next[d][0];
        rows[d][nl + 1] = to_next[d][1];
    }
    let (r0, r1) = (&rows[i0], &rows[i1]);
    let mut y1 = [0.0; W];
    for c in 0..W {
        y1[c] = (r1[c] - l * r0[c]) * inv1;
    }
    let mut y0 = [0.0; W];
    for c in 0..W {
        y0[c] = (r0[c] - p01 * y1[c]) * inv0;
    }
    rows[0] = y0;
    rows[1] = y1;
    for d in 0..2 {
        let (b0, b1) = (from_next[d][0], from_next[d][1]);
        let row = &mut rows[2 + d];
        for c in 0..W {
            row[c] -= b0 * y0[c] + b1 * y1[c];
        }
    }
    // The kept rows' condensed entries are sums over every node of the segment whose partial
    // sums are far larger than the result (a long shaft's stiffness at a bearing is ~n^3
    // smaller than an element's): summed plainly, their rounding errors pile up on these few
    // entries and the backward error grows with the segment (median 0.17 / 0.37 / 0.87 eps at
    // 100 / 1000 / 10000 elements, 12 % of the points over the 2 eps acceptance at 10000). So
    // each sum carries its rounding error (Knuth's two-sum, exact in round-to-nearest) in the
    // row after it, added at the segment's end: flat at 0.15 / 0.21 / 0.24 eps. The products
    // need no such care (their errors are relative to the terms, not to the partial sums).
    for pair in kept.chunks_exact_mut(2).take(K) {
        let [row, comp] = pair else { continue };
        let (v0, v1) = (row[nl], row[nl + 1]);
        row[nl] = 0.0;
        row[nl + 1] = 0.0;
        comp[nl] = 0.0;
        comp[nl + 1] = 0.0;
        for c in 0..W {
            let t = v0 * y0[c] + v1 * y1[c];
            let sum = row[c] - t;
            let back = sum - row[c];
            comp[c] += (row[c] - (sum - back)) - (t + back);
            row[c] = sum;
        }
    }
}

/// One chain's elimination of the nodes `start..end` along the shaft with a border of `K`
/// kept translations, fused with the forward pass of the right-hand sides `src` and their
/// condensation, in the slots of its solved storage (one a node and one for the front it
/// ends with) and the kept rows after them. [`Self::begin`] writes the front and the kept
/// rows, [`Self::node`] eliminates one node, [`Self::finish`] reads the front of node `end`
/// (whose block `front_end`, the diagonal block with the kept translation's own entry zeroed
/// and the other end's correction applied, is taken instead of the diagonal) and the kept rows
/// back. Apart so that both chains' spans run node by node in one loop.
struct Span<'a, const K: usize, const R: usize, const W: usize> {
    a: &'a WhirlChain,
    start: usize,
    end: usize,
    front_end: RealBlock2,
    slots: &'a mut [Row<W>],
    kept: &'a mut [Row<W>],
    src: [&'a [[Complex64; 2]]; R],
    ok: bool,
}

impl<'a, const K: usize, const R: usize, const W: usize> Span<'a, K, R, W> {
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn begin(
        a: &'a WhirlChain,
        start: usize,
        end: usize,
        front_end: RealBlock2,
        solved: &'a mut [f64],
        corr: &[[f64; MAX]; MAX],
        fr: &Front<R>,
        src: &[&'a [Complex64]; R],
        red: &[[Complex64; MAX]; R],
    ) -> Self {
        debug_assert!(2 * R + 2 + K <= W);
        let len = end - start;
        let (slots, kept) =
            solved.as_chunks_mut::<W>().0[..2 * len + 2 + 2 * K].split_at_mut(2 * len + 2);
        write_front::<K, R, W>(fr, slots);
        write_kept::<K, R, W>(fr, corr, red, kept);
        Span {
            a,
            start,
            end,
            front_end,
            slots,
            kept,
            src: std::array::from_fn(|r| src[r].as_chunks::<2>().0),
            ok: true,
        }
    }

    /// Eliminates node `start + e`.
    #[inline(always)]
    fn node(&mut self, e: usize) -> Result<(), ZeroPivot> {
        let (a, i) = (self.a, self.start + e);
        let next = if i + 1 < self.end {
            re(a, i + 1)
        } else {
            self.front_end
        };
        let Ok(rows) = <&mut [Row<W>; 4]>::try_from(&mut self.slots[2 * e..2 * e + 4]) else {
            return Err(ZeroPivot);
        };
        write_node::<R, W>(&mut rows[2..], &self.src, i + 1, &next);
        eliminate_node::<K, R, W>(rows, &a.upper[i], &a.lower[i], self.kept, &mut self.ok);
        Ok(())
    }

    #[inline(always)]
    fn finish(
        self,
        corr: &mut [[f64; MAX]; MAX],
        fr: &mut Front<R>,
        red: &mut [[Complex64; MAX]; R],
    ) -> Result<(), ZeroPivot> {
        if !self.ok {
            return Err(ZeroPivot);
        }
        read_front::<K, R, W>(&self.slots[2 * (self.end - self.start)..], fr);
        read_kept::<K, R, W>(self.kept, fr, corr, red);
        Ok(())
    }
}

/// One chain's side of [`both_spans`]: its matrix, condensation, front, right-hand sides and
/// condensed right-hand sides.
struct SpanSide<'a, 'b, const R: usize> {
    a: &'a WhirlChain,
    cond: &'b mut ChainCondensation,
    fr: &'b mut Front<R>,
    src: &'b [&'a [Complex64]; R],
    red: &'b mut [[Complex64; MAX]; R],
    last: usize,
    right: RealBlock2,
}

/// Eliminates the span between bearing nodes `j` and `j + 1` (nodes `node + 1..next`) of
/// both chains node by node in one loop (their recurrences are independent, with divisions
/// on the critical path: the processor overlaps them). `WF`, `WB`: the row widths for `K`.
#[inline(always)]
fn both_spans<
    const K: usize,
    const RF: usize,
    const WF: usize,
    const RB: usize,
    const WB: usize,
>(
    j: usize,
    node: usize,
    next: usize,
    f: SpanSide<'_, '_, RF>,
    b: SpanSide<'_, '_, RB>,
) -> Result<(), ZeroPivot> {
    let start = node + 1;
    let fe_f = front_of(f.a, next, f.last, &f.right);
    let fe_b = front_of(b.a, next, b.last, &b.right);
    let (sf, sb) = (f.cond.seg_at[j + 1], b.cond.seg_at[j + 1]);
    let (solved_f, corr_f) = (&mut f.cond.solved[sf..], &mut f.cond.corr);
    let (solved_b, corr_b) = (&mut b.cond.solved[sb..], &mut b.cond.corr);
    let mut span_f =
        Span::<K, RF, WF>::begin(f.a, start, next, fe_f, solved_f, corr_f, f.fr, f.src, f.red);
    let mut span_b =
        Span::<K, RB, WB>::begin(b.a, start, next, fe_b, solved_b, corr_b, b.fr, b.src, b.red);
    for e in 0..next - start {
        span_f.node(e)?;
        span_b.node(e)?;
    }
    span_f.finish(corr_f, f.fr, f.red)?;
    span_b.finish(corr_b, b.fr, b.red)
}

/// The solution's lanes (`R` right-hand sides, re and im) at node `i` of `x`.
#[inline(always)]
fn lanes<const R: usize>(x: &[&mut [Complex64]; R], i: usize) -> [[f64; 4]; 2] {
    let mut q = [[0.0; 4]; 2];
    for d in 0..2 {
        for r in 0..R {
            let v = x[r][2 * i + d];
            q[d][2 * r] = v.re;
            q[d][2 * r + 1] = v.im;
        }
    }
    q
}

/// Writes the solution's lanes `y` at node `i` of `x`.
#[inline(always)]
fn put_lanes<const R: usize>(x: &mut [&mut [Complex64]; R], i: usize, y: &[[f64; 4]; 2]) {
    for r in 0..R {
        let c = &mut x[r][2 * i..2 * i + 2];
        c[0] = Complex64::new(y[0][2 * r], y[0][2 * r + 1]);
        c[1] = Complex64::new(y[1][2 * r], y[1][2 * r + 1]);
    }
}

/// The back substitution of one node from its solved rows (`RS` right-hand sides stored
/// there; those from `RS` to `RB` have a zero forward pass), `q` the solution at the node
/// eliminated after it and `xk` the `K` kept translations' (lanes as [`lanes`]).
#[inline(always)]
fn back_node<const K: usize, const RS: usize, const RB: usize, const W: usize>(
    solved: &[[f64; W]],
    q: &[[f64; 4]; 2],
    xk: &[[f64; 4]; MAX],
) -> [[f64; 4]; 2] {
    let nl = 2 * RS;
    let mut y = [[0.0; 4]; 2];
    for d in 0..2 {
        let s = &solved[d];
        for c in 0..2 * RB {
            let p = if c < 2 * RS { s[c] } else { 0.0 };
            let mut v = p - (s[nl] * q[0][c] + s[nl + 1] * q[1][c]);
            for k in 0..K {
                v -= s[nl + 2 + k] * xk[k][c];
            }
            y[d][c] = v;
        }
    }
    y
}

/// The back pass over the nodes `start..end` (descending; `RB` right-hand sides, the first
/// `RS` stored) with a border of `K` kept translations `xk`: the solution at `end` is in `x`.
#[inline(always)]
fn back_up<const K: usize, const RS: usize, const RB: usize, const W: usize>(
    solved: &[f64],
    start: usize,
    end: usize,
    x: &mut [&mut [Complex64]; RB],
    xk: &[[f64; 4]; MAX],
) {
    let mut q = lanes(x, end);
    let solved = &solved.as_chunks::<W>().0[..2 * (end - start)];
    for (i, s) in (start..end).zip(solved.chunks_exact(2)).rev() {
        q = back_node::<K, RS, RB, W>(s, &q, xk);
        put_lanes(x, i, &q);
    }
}

/// One node `i` of the elimination from the shaft's start (`next`: the block the next front
/// starts from, `bd`: the node's border storage, `K` kept translations); returns `X`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn free_step<const K: usize, const R: usize, const SWAP: bool>(
    up: &RealBlock2,
    lo: &RealBlock2,
    next: RealBlock2,
    i: usize,
    bd: &mut [[f64; 2]],
    corr: &mut [[f64; MAX]; MAX],
    fr: &mut Front<R>,
    src: [&[Complex64]; R],
    dst: &mut [&mut [Complex64]; R],
    red: &mut [[Complex64; MAX]; R],
) -> Result<RealBlock2, ZeroPivot> {
    let lu = RealLu::<SWAP>::of(&fr.s)?;
    let x = lu.solve_block(up);
    let mut z = [[0.0; 2]; K];
    for k in 0..K {
        z[k] = lu.apply_real(fr.w[0][k], fr.w[1][k]);
        bd[k] = z[k];
    }
    for r in 0..K {
        for c in 0..K {
            corr[r][c] -= fr.v[r][0] * z[c][0] + fr.v[r][1] * z[c][1];
        }
    }
    for r in 0..R {
        let p = lu.apply(fr.f[r]);
        let d = &mut dst[r][2 * i..2 * i + 2];
        d[0] = p[0];
        d[1] = p[1];
        for k in 0..K {
            red[r][k] -= p[0] * fr.v[k][0] + p[1] * fr.v[k][1];
        }
        let c = apply(lo, p);
        let b = &src[r][2 * i + 2..2 * i + 4];
        fr.f[r] = [b[0] - c[0], b[1] - c[1]];
    }
    fr.s = sub(&next, &mul(lo, &x));
    for k in 0..K {
        fr.w[0][k] = -(lo[0][0] * z[k][0] + lo[0][1] * z[k][1]);
        fr.w[1][k] = -(lo[1][0] * z[k][0] + lo[1][1] * z[k][1]);
        fr.v[k] = [
            -(fr.v[k][0] * x[0][0] + fr.v[k][1] * x[1][0]),
            -(fr.v[k][0] * x[0][1] + fr.v[k][1] * x[1][1]),
        ];
    }
    Ok(x)
}

/// The back pass over the nodes `start..end` (descending) with a border of `K` kept
/// translations `xk`: `x` holds the forward pass's result there for the first `RS` right-hand
/// sides (the others' is zero), and the solution at `end`.
#[inline(always)]
fn back_free<const K: usize, const RS: usize, const R: usize>(
    nodes: &[NodeFactor],
    border: &[[f64; 2]],
    start: usize,
    end: usize,
    x: &mut [&mut [Complex64]; R],
    xk: &[[Complex64; MAX]; R],
) {
    let mut q: [[Complex64; 2]; R] = std::array::from_fn(|r| pair(x[r], end));
    for (e, nf) in nodes[start..end].iter().enumerate().rev() {
        let i = start + e;
        let bd = &border[e * K..e * K + K];
        for r in 0..R {
            let c = &mut x[r][2 * i..2 * i + 2];
            if r >= RS {
                c[0] = ZERO;
                c[1] = ZERO;
            }
            let t = apply(&nf.x, q[r]);
            let mut y = [c[0] - t[0], c[1] - t[1]];
            for k in 0..K {
                y[0] -= xk[r][k] * bd[k][0];
                y[1] -= xk[r][k] * bd[k][1];
            }
            c[0] = y[0];
            c[1] = y[1];
            q[r] = y;
        }
    }
}

/// One node `i` of the elimination from the shaft's far end towards the last bearing node
/// (Schur complement `t`, `lo` its block to node `i - 1`, `up` the block back): the forward
/// pass of the right-hand sides `g` (left as their corrections `up p` of node `i - 1`);
/// returns `X = t^-1 lo`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn down_step<const R: usize, const SWAP: bool>(
    t: &RealBlock2,
    lo: &RealBlock2,
    up: &RealBlock2,
    i: usize,
    g: &mut [[Complex64; 2]; R],
    dst: &mut [&mut [Complex64]; R],
) -> Result<RealBlock2, ZeroPivot> {
    let lu = RealLu::<SWAP>::of(t)?;
    for r in 0..R {
        let p = lu.apply(g[r]);
        put(dst[r], i, p);
        g[r] = apply(up, p);
    }
    Ok(lu.solve_block(lo))
}

/// The state of one chain's elimination of the shaft's end after the last bearing node: the
/// running Schur complement `t` and reduced right-hand sides `g`, and at the end the
/// correction of the last bearing node's block (`right`) and right-hand sides (`right_f`).
struct Ends<const R: usize> {
    t: RealBlock2,
    g: [[Complex64; 2]; R],
    right: RealBlock2,
    right_f: [[Complex64; 2]; R],
}

impl<const R: usize> Ends<R> {
    /// Before the first node of the elimination (the shaft's last node, `n - 1`).
    fn start(a: &WhirlChain, n: usize, src: &[&[Complex64]; R]) -> Self {
        Ends {
            t: re(a, n - 1),
            g: std::array::from_fn(|r| pair(src[r], n - 1)),
            right: [[0.0; 2]; 2],
            right_f: [[ZERO; 2]; R],
        }
    }
}

/// The front of bearing node `node` as its diagonal block: the translational entry goes to
/// the condensed system complex, so it is zeroed here; the last bearing node `last` takes the
/// correction `right` of the shaft's end after it.
#[inline(always)]
fn front_of(a: &WhirlChain, node: usize, last: usize, right: &RealBlock2) -> RealBlock2 {
    let mut d = re(a, node);
    d[0][0] = 0.0;
    if node == last {
        d = sub(&d, right);
    }
    d
}

/// The front of the shaft's first node, before the elimination from that end (`first` the
/// first bearing node).
fn start_front<const R: usize>(
    a: &WhirlChain,
    first: usize,
    last: usize,
    right: &RealBlock2,
    src: &[&[Complex64]; R],
) -> Front<R> {
    Front {
        s: if first == 0 {
            front_of(a, 0, last, right)
        } else {
            re(a, 0)
        },
        w: [[0.0; MAX]; 2],
        v: [[0.0; 2]; MAX],
        f: std::array::from_fn(|r| pair(src[r], 0)),
    }
}

/// Per node after the last bearing node `last` (increasing): its factor, its blocks to and
/// from the node before it, that node's diagonal block (the inputs of the far end's
/// elimination).
fn down_run<'a>(
    a: &'a WhirlChain,
    nodes: &'a mut [NodeFactor],
    last: usize,
) -> impl DoubleEndedIterator<Item = DownNode<'a>> + ExactSizeIterator {
    let n = a.nodes();
    nodes[last + 1..n]
        .iter_mut()
        .zip(&a.lower[last..n - 1])
        .zip(&a.upper[last..n - 1])
        .zip(&a.diag[last..n - 1])
        .map(|(((nf, lo), up), prev)| (nf, lo, up, prev))
}
type DownNode<'a> = (
    &'a mut NodeFactor,
    &'a RealBlock2,
    &'a RealBlock2,
    &'a Block2,
);

/// Per node before the first bearing node `first`: its factor, its blocks to and from the
/// next node, and the block the next front starts from (`end` for `first`'s).
fn free_run<'a>(
    a: &'a WhirlChain,
    nodes: &'a mut [NodeFactor],
    first: usize,
    end: RealBlock2,
) -> impl Iterator<
    Item = (
        &'a mut NodeFactor,
        &'a RealBlock2,
        &'a RealBlock2,
        RealBlock2,
    ),
> {
    nodes[..first]
        .iter_mut()
        .zip(&a.upper[..first])
        .zip(&a.lower[..first])
        .zip(&a.diag[1..first + 1])
        .enumerate()
        .map(move |(i, (((nf, up), lo), dn))| {
            let next = if i + 1 < first { real_part(dn) } else { end };
            (nf, up, lo, next)
        })
}

impl ChainCondensation {
    fn new(layout: &Layout, widths: [usize; MAX - 1]) -> Self {
        let at = &layout.at;
        let mut seg_at = [0; MAX];
        // A slot (two rows) a node, one for the front a segment ends with, and two rows (sums,
        // their rounding errors) for each of the segment's `j` kept translations.
        let mut len = 0;
        for j in 1..at.len() {
            seg_at[j] = len;
            len += widths[j - 1] * (2 * (at[j] - at[j - 1]) + 2 * j);
        }
        ChainCondensation {
            nodes: vec![NodeFactor::default(); layout.n],
            solved: vec![0.0; len],
            seg_at,
            widths,
            bearings: [BearingFactor::default(); MAX],
            corr: [[0.0; MAX]; MAX],
        }
    }

    /// One node `i` after the last bearing node (`e = i - last - 1`; `nf` its factor, `lo`,
    /// `up` its blocks to and from node `i - 1`, `prev` the diagonal block of `i - 1`) of the
    /// elimination from the shaft's far end, fused with the forward pass of the right-hand
    /// sides `src` (into `dst`): updates `st` to the next node's Schur complement, or, at the
    /// node next to the last bearing node, to its correction of that node's block and
    /// right-hand sides.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn down_node<const R: usize>(
        (nf, lo, up, prev): (&mut NodeFactor, &RealBlock2, &RealBlock2, &Block2),
        i: usize,
        e: usize,
        src: &[&[Complex64]; R],
        dst: &mut [&mut [Complex64]; R],
        st: &mut Ends<R>,
    ) -> Result<(), ZeroPivot> {
        let t = &st.t;
        let x = if pivot_swaps(t) {
            down_step::<R, true>(t, lo, up, i, &mut st.g, dst)
        } else {
            down_step::<R, false>(t, lo, up, i, &mut st.g, dst)
        }?;
        nf.x = x;
        let c = mul(up, &x);
        if e > 0 {
            st.t = sub(&real_part(prev), &c);
            for r in 0..R {
                st.g[r] = minus(pair(src[r], i - 1), st.g[r]);
            }
        } else {
            st.right = c;
            st.right_f = st.g;
        }
        Ok(())
    }

    /// One node `i` before the first bearing node of the elimination from the shaft's start
    /// (`nf` its factor, `up`, `lo` its blocks to and from node `i + 1`, `next` the block the
    /// next front starts from), the front `fr`, fused with the forward pass of `src` (into
    /// `dst`).
    #[inline(always)]
    fn free_node<const R: usize>(
        (nf, up, lo, next): (&mut NodeFactor, &RealBlock2, &RealBlock2, RealBlock2),
        i: usize,
        fr: &mut Front<R>,
        src: [&[Complex64]; R],
        dst: &mut [&mut [Complex64]; R],
    ) -> Result<(), ZeroPivot> {
        let (bd, corr, red) = (&mut [], &mut [[0.0; MAX]; MAX], &mut [[ZERO; MAX]; R]);
        nf.x = if pivot_swaps(&fr.s) {
            free_step::<0, R, true>(up, lo, next, i, bd, corr, fr, src, dst, red)
        } else {
            free_step::<0, R, false>(up, lo, next, i, bd, corr, fr, src, dst, red)
        }?;
        Ok(())
    }

    /// Splits the front `fr` of bearing node `j` (`Z` kept, `Psi` eliminated), fused with the
    /// forward pass of the right-hand sides `src` (the result at its slope into `dst`) and their
    /// condensed right-hand sides `red[r][j]`; unless it is the last, leaves `fr` the front of
    /// the node after it. `ends`: the other end's correction of the last bearing node.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn bearing_split<const R: usize>(
        &mut self,
        a: &WhirlChain,
        layout: &Layout,
        j: usize,
        src: &[&[Complex64]; R],
        dst: &mut [&mut [Complex64]; R],
        red: &mut [[Complex64; MAX]; R],
        fr: &mut Front<R>,
        ends: &Ends<R>,
    ) -> Result<(), ZeroPivot> {
        let at = &layout.at[..];
        let m = at.len();
        let last = at[m - 1];
        let (right, right_f) = (&ends.right, &ends.right_f);
        let node = at[j];
        if node == last {
            for r in 0..R {
                fr.f[r] = minus(fr.f[r], right_f[r]);
            }
        }
        // Split the front of bearing node `j`: `Z` kept, `Psi` eliminated.
        let s = &fr.s;
        let corr = &mut self.corr;
        corr[j][j] += s[0][0];
        for k in 0..j {
            corr[j][k] += fr.w[0][k];
            corr[k][j] += fr.v[k][0];
        }
        let pivot = s[1][1];
        if !usable_pivot(pivot) {
            return Err(ZeroPivot);
        }
        let inv = 1.0 / pivot;
        let mut b = BearingFactor::default();
        for k in 0..j {
            b.z[k] = fr.w[1][k] * inv;
            b.v[k] = fr.v[k][1];
        }
        b.z[j] = s[1][0] * inv;
        b.v[j] = s[0][1];
        for r in 0..=j {
            for c in 0..=j {
                corr[r][c] -= b.v[r] * b.z[c];
            }
        }
        let mut psi = [ZERO; R];
        for r in 0..R {
            red[r][j] = fr.f[r][0];
            psi[r] = fr.f[r][1] * inv;
            dst[r][2 * node + 1] = psi[r];
            for k in 0..=j {
                red[r][k] -= psi[r] * b.v[k];
            }
        }
        if j + 1 == m {
            self.bearings[j] = b;
            return Ok(());
        }
        let (up, lo) = (&a.upper[node], &a.lower[node]);
        b.x = [up[1][0] * inv, up[1][1] * inv];
        self.bearings[j] = b;
        let next = at[j + 1];
        let after = if node + 1 == next {
            front_of(a, next, last, right)
        } else {
            re(a, node + 1)
        };
        for r in 0..2 {
            for c in 0..2 {
                fr.s[r][c] = after[r][c] - lo[r][1] * b.x[c];
            }
        }
        for k in 0..=j {
            fr.w[0][k] = -lo[0][1] * b.z[k];
            fr.w[1][k] = -lo[1][1] * b.z[k];
            fr.v[k] = [-b.v[k] * b.x[0], -b.v[k] * b.x[1]];
        }
        fr.w[0][j] += lo[0][0];
        fr.w[1][j] += lo[1][0];
        fr.v[j][0] += up[0][0];
        fr.v[j][1] += up[0][1];
        for r in 0..R {
            let c = [psi[r] * lo[0][1], psi[r] * lo[1][1]];
            fr.f[r] = minus(pair(src[r], node + 1), c);
        }
        Ok(())
    }

    /// The back pass with the kept translations `xk[r]` for `RB` right-hand sides: the first
    /// `RS` those of [`Self::bearing_split`] and the spans (their results at the bearing nodes' slopes in
    /// `x`), the others of a zero forward pass (zero right-hand side on this chain). Writes
    /// the whole solution into `x`.
    fn back<const RS: usize, const RB: usize, const W1: usize, const W2: usize, const W3: usize>(
        &self,
        layout: &Layout,
        x: &mut [&mut [Complex64]; RB],
        xk: &[[Complex64; MAX]; RB],
    ) {
        debug_assert_eq!(self.widths, [W1, W2, W3]);
        let (at, n) = (&layout.at[..], layout.n);
        let m = at.len();
        let (first, last) = (at[0], at[m - 1]);
        let forward_psi = |x: &[&mut [Complex64]; RB], r: usize, node: usize| {
            if r < RS {
                x[r][2 * node + 1]
            } else {
                ZERO
            }
        };
        let mut kept = [[0.0; 4]; MAX];
        for k in 0..m {
            for r in 0..RB {
                kept[k][2 * r] = xk[r][k].re;
                kept[k][2 * r + 1] = xk[r][k].im;
            }
        }
        for r in 0..RB {
            let psi = self.bearings[m - 1].z[..m]
                .iter()
                .zip(&xk[r][..m])
                .fold(forward_psi(x, r, last), |acc, (z, k)| acc - k * z);
            put(x[r], last, [xk[r][m - 1], psi]);
        }
        for j in (0..m - 1).rev() {
            let (node, next) = (at[j], at[j + 1]);
            let solved = &self.solved[self.seg_at[j + 1]..];
            let start = node + 1;
            match j {
                0 => back_up::<1, RS, RB, W1>(solved, start, next, x, &kept),
                1 => back_up::<2, RS, RB, W2>(solved, start, next, x, &kept),
                _ => back_up::<3, RS, RB, W3>(solved, start, next, x, &kept),
            }
            let b = &self.bearings[j];
            for r in 0..RB {
                let q = pair(x[r], node + 1);
                let mut psi = forward_psi(x, r, node) - q[0] * b.x[0] - q[1] * b.x[1];
                for k in 0..=j {
                    psi -= xk[r][k] * b.z[k];
                }
                put(x[r], node, [xk[r][j], psi]);
            }
        }
        if last + 1 < n {
            let mut q: [[Complex64; 2]; RB] = std::array::from_fn(|r| pair(x[r], last));
            for (e, nf) in self.nodes[last + 1..n].iter().enumerate() {
                let i = last + 1 + e;
                for r in 0..RB {
                    let p = if r < RS { pair(x[r], i) } else { [ZERO; 2] };
                    let y = minus(p, apply(&nf.x, q[r]));
                    put(x[r], i, y);
                    q[r] = y;
                }
            }
        }
        back_free::<0, RS, RB>(&self.nodes, &[], 0, first, x, xk);
    }
}

/// Reusable storage for solving [`CircularStiffness`] systems by condensation onto the bearing
/// nodes' translations.
#[derive(Debug, Clone)]
pub(crate) struct SegmentLu {
    layout: Layout,
    /// The bearing-node index of every coupling of the stiffness.
    coupling_at: Vec<usize>,
    forward: ChainCondensation,
    backward: ChainCondensation,
}

impl SegmentLu {
    /// Storage for `k` of `rotor`; `None` without bearings or with more than
    /// [`MAX_BEARING_NODES`] bearing nodes.
    pub(crate) fn new(rotor: &crate::model::Rotor, k: &CircularStiffness) -> Option<Self> {
        // The coupled nodes of x/y-different point masses are condensed onto like bearings'.
        let mut at: Vec<usize> = rotor
            .bearings
            .iter()
            .map(|b| b.node)
            .chain(k.couplings.iter().map(|c| c.node))
            .collect();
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
        let layout = Layout { at, n: k.nodes() };
        Some(SegmentLu {
            coupling_at,
            forward: ChainCondensation::new(&layout, WIDTHS_R2),
            backward: ChainCondensation::new(&layout, WIDTHS_R1),
            layout,
        })
    }

    /// Factorises `k` (condensing both chains onto the kept translations, fused with the
    /// right-hand sides' forward passes, then the condensed system) and solves
    /// `K' (qf, qb) = (load, 0)` and `K' (zf, zb) = (pf, pb)`. Does not allocate.
    pub(crate) fn solve_load_and_probe(
        &mut self,
        k: &CircularStiffness,
        rhs: &CircularRhs,
        out: &mut CircularSolution,
    ) -> Result<(), ZeroPivot> {
        let (load, pf, pb) = rhs.parts();
        let (qf, _, zf, zb) = out.parts_mut();
        let layout = &self.layout;
        let m = layout.at.len();
        let mut red_f = [[ZERO; MAX]; 2];
        let mut red_b = [[ZERO; MAX]; 1];
        // The backward chain's load is zero, and so is its forward pass.
        let (src_f, src_b) = ([load, pf], [pb]);
        let (mut dst_f, mut dst_b) = ([qf, zf], [zb]);
        let (kf, kb) = (&k.forward, &k.backward);
        let (at, n) = (&layout.at, layout.n);
        let (first, last) = (at[0], at[m - 1]);
        // The shaft's ends, both chains node by node: their eliminations are independent
        // recurrences (divisions on the critical path), so the processor overlaps them.
        let (mut ends_f, mut ends_b) = (Ends::start(kf, n, &src_f), Ends::start(kb, n, &src_b));
        let (nodes_f, nodes_b) = (&mut self.forward.nodes, &mut self.backward.nodes);
        let run = down_run(kf, nodes_f, last)
            .zip(down_run(kb, nodes_b, last))
            .enumerate()
            .rev();
        for (e, (f, b)) in run {
            let i = last + 1 + e;
            ChainCondensation::down_node(f, i, e, &src_f, &mut dst_f, &mut ends_f)?;
            ChainCondensation::down_node(b, i, e, &src_b, &mut dst_b, &mut ends_b)?;
        }
        let mut fr_f = start_front(kf, first, last, &ends_f.right, &src_f);
        let mut fr_b = start_front(kb, first, last, &ends_b.right, &src_b);
        let end_f = front_of(kf, first, last, &ends_f.right);
        let end_b = front_of(kb, first, last, &ends_b.right);
        let (nodes_f, nodes_b) = (&mut self.forward.nodes, &mut self.backward.nodes);
        let run = free_run(kf, nodes_f, first, end_f).zip(free_run(kb, nodes_b, first, end_b));
        let run = run.enumerate();
        for (i, (f, b)) in run {
            ChainCondensation::free_node(f, i, &mut fr_f, src_f, &mut dst_f)?;
            ChainCondensation::free_node(b, i, &mut fr_b, src_b, &mut dst_b)?;
        }
        self.forward.corr = [[0.0; MAX]; MAX];
        self.backward.corr = [[0.0; MAX]; MAX];
        for j in 0..m {
            let (f, b) = (&mut self.forward, &mut self.backward);
            f.bearing_split(
                kf, layout, j, &src_f, &mut dst_f, &mut red_f, &mut fr_f, &ends_f,
            )?;
            b.bearing_split(
                kb, layout, j, &src_b, &mut dst_b, &mut red_b, &mut fr_b, &ends_b,
            )?;
            if j + 1 == m {
                break;
            }
            let (node, next) = (at[j], at[j + 1]);
            if node + 1 < next {
                let f = SpanSide {
                    a: kf,
                    cond: f,
                    fr: &mut fr_f,
                    src: &src_f,
                    red: &mut red_f,
                    last,
                    right: ends_f.right,
                };
                let b = SpanSide {
                    a: kb,
                    cond: b,
                    fr: &mut fr_b,
                    src: &src_b,
                    red: &mut red_b,
                    last,
                    right: ends_b.right,
                };
                match j {
                    0 => both_spans::<1, 2, 8, 1, 6>(j, node, next, f, b),
                    1 => both_spans::<2, 2, 8, 1, 6>(j, node, next, f, b),
                    _ => both_spans::<3, 2, 12, 1, 8>(j, node, next, f, b),
                }?;
            }
        }
        let (xq, xz) = match m {
            1 => condensed_solve::<2>(k, self, &red_f, &red_b),
            2 => condensed_solve::<4>(k, self, &red_f, &red_b),
            3 => condensed_solve::<6>(k, self, &red_f, &red_b),
            _ => condensed_solve::<DIM>(k, self, &red_f, &red_b),
        }?;
        let (mut kf, mut kb) = ([[ZERO; MAX]; 2], [[ZERO; MAX]; 2]);
        for j in 0..m {
            kf[0][j] = xq[2 * j];
            kf[1][j] = xz[2 * j];
            kb[0][j] = xq[2 * j + 1];
            kb[1][j] = xz[2 * j + 1];
        }
        let (qf, qb, zf, zb) = out.parts_mut();
        self.forward
            .back::<2, 2, 8, 8, 12>(layout, &mut [qf, zf], &kf);
        // The backward chain's forward pass holds the probe alone (its load is zero).
        self.backward
            .back::<1, 2, 6, 6, 8>(layout, &mut [zb, qb], &[kb[1], kb[0]]);
        Ok(())
    }
}

/// Assembles the condensed system of `SIZE = 2 M` unknowns (unknown `2 j + h`: the kept
/// translation of bearing node `j` in chain `h`, 0 forward, 1 backward) from both chains'
/// condensations `lu` and the bearing entries of `k`, and solves it for the condensed load
/// (`red_f[0]`) and probe (`red_f[1]`, `red_b[0]`). A local matrix of the exact size: its
/// loops unroll.
#[inline(always)]
fn condensed_solve<const SIZE: usize>(
    k: &CircularStiffness,
    lu: &SegmentLu,
    red_f: &[[Complex64; MAX]; 2],
    red_b: &[[Complex64; MAX]; 1],
) -> Result<([Complex64; DIM], [Complex64; DIM]), ZeroPivot> {
    let m = SIZE / 2;
    let at = &lu.layout.at;
    let mut a = [[ZERO; SIZE]; SIZE];
    for (h, (chain, cond)) in [(&k.forward, &lu.forward), (&k.backward, &lu.backward)]
        .into_iter()
        .enumerate()
    {
        for r in 0..m {
            for c in 0..m {
                a[2 * r + h][2 * c + h] = Complex64::new(cond.corr[r][c], 0.0);
            }
            a[2 * r + h][2 * r + h] += chain.diag[at[r]][0][0];
        }
    }
    for (c, &j) in k.couplings.iter().zip(&lu.coupling_at) {
        a[2 * j][2 * j + 1] += c.fg;
        a[2 * j + 1][2 * j] += c.gf;
    }
    let (mut rq, mut rz) = ([ZERO; SIZE], [ZERO; SIZE]);
    for j in 0..m {
        rq[2 * j] = red_f[0][j];
        rz[2 * j] = red_f[1][j];
        rz[2 * j + 1] = red_b[0][j];
    }
    let mut perm = [0; SIZE];
    small_lu::factor(&mut a, &mut perm, SIZE, 0.0)?;
    let [sq, sz] = small_lu::solve2(&a, &perm, [&rq, &rz], SIZE);
    let (mut xq, mut xz) = ([ZERO; DIM], [ZERO; DIM]);
    xq[..SIZE].copy_from_slice(&sq);
    xz[..SIZE].copy_from_slice(&sz);
    Ok((xq, xz))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::{assemble_plane, BlockTridiagonal, ElementCache};
    use crate::linalg::dense_plane::{test_rhs, DensePlane};
    use crate::model::*;
    use crate::results::Sweeper;

    /// `nodes - 1` uneven Timoshenko elements, disks at `disks`, a cross-coupled damped
    /// bearing (each different) at every node of `bearings`, and `supports`.
    fn rotor(nodes: usize, disks: &[usize], bearings: &[usize], supports: &[Support]) -> Rotor {
        let m = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let elements = (0..nodes - 1)
            .map(|e| {
                let l = 0.07 + 0.03 * (e % 3) as f64;
                ShaftElement::new(l, 0.05, 0.0, m, None, BeamTheory::Timoshenko).unwrap()
            })
            .collect();
        let bearings = bearings
            .iter()
            .enumerate()
            .map(|(j, &node)| {
                let s = 1.0 + 0.4 * j as f64;
                let c = BearingCoefficients {
                    kxx: 2e7 * s,
                    kxy: -3e6,
                    kyx: 5e6 * s,
                    kyy: 8e6,
                    cxx: 900.0,
                    cxy: 30.0 * s,
                    cyx: -50.0,
                    cyy: 1500.0 / s,
                };
                Bearing::constant(node, c).unwrap()
            })
            .collect();
        let disks = disks
            .iter()
            .map(|&node| Disk::new(node, 4.0, 0.02, 0.04).unwrap())
            .collect();
        Rotor::new(
            "condensed",
            elements,
            disks,
            bearings,
            supports.to_vec(),
            vec![Unbalance::new(nodes / 2, 1e-4, 0.0).unwrap()],
        )
        .unwrap()
    }

    /// The condensation solves `K' (q, z) = ((load, 0), (pf, pb))` as a dense LU (nalgebra,
    /// partial pivoting) of the independently assembled PLANE matrix does, mapped through
    /// `T`, for the layouts its elimination treats apart: one bearing node at either end or
    /// inside, bearings at both ends, adjacent bearing nodes (at an end, inside, four in a
    /// row), a disk on a bearing node, a support next to a bearing node or at a shaft end, and a
    /// single element.
    #[test]
    fn condensation_solves_the_assembled_plane_system() {
        let pinned = |node| Support {
            node,
            kind: SupportKind::Pinned,
        };
        let clamped = |node| Support {
            node,
            kind: SupportKind::Clamped,
        };
        // (nodes, disks, bearing nodes, supports)
        type Case = (usize, Vec<usize>, Vec<usize>, Vec<Support>);
        let cases: Vec<Case> = vec![
            (9, vec![3], vec![0], vec![]),
            (9, vec![3], vec![8], vec![]),
            (9, vec![3], vec![4], vec![]),
            (9, vec![3], vec![0, 8], vec![]),
            (9, vec![3], vec![0, 1], vec![]),
            (9, vec![3], vec![7, 8], vec![]),
            (9, vec![2, 6], vec![3, 4], vec![]),
            (9, vec![4], vec![3, 4, 5, 6], vec![]),
            (9, vec![1, 5], vec![1, 5], vec![]),
            (9, vec![2], vec![0, 3, 5, 8], vec![]),
            (9, vec![2], vec![1, 4, 7], vec![pinned(5)]),
            (9, vec![6], vec![2, 6], vec![clamped(3)]),
            (9, vec![6], vec![2, 6], vec![pinned(0)]),
            (2, vec![], vec![0, 1], vec![]),
            (2, vec![0], vec![1], vec![]),
        ];
        for (nodes, disks, at, supports) in &cases {
            let r = rotor(*nodes, disks, at, supports);
            let n = r.node_count();
            let mut k = CircularStiffness::new(&r);
            let mut lu = SegmentLu::new(&r, &k).unwrap();
            let mut plane = BlockTridiagonal::<4>::zeros(n);
            let mut cache = ElementCache::new(&r);
            for &w in &[150.0, 1700.0, 5200.0] {
                cache.evaluate_plane(w, w).unwrap();
                k.assemble(&r, w, w, &cache);
                let rhs = test_rhs(n);
                let mut out = CircularSolution::new(n);
                lu.solve_load_and_probe(&k, &rhs, &mut out).unwrap();
                assemble_plane(&r, w, w, &mut plane).unwrap();
                let reference = DensePlane::new(&plane, n);
                for (err, scale) in reference.errors(&rhs, &out) {
                    assert!(
                        err <= 1e-10 * scale,
                        "{nodes} nodes, bearings {at:?} at {w}: {err:e} vs {scale:e}"
                    );
                }
            }
        }
    }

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
    /// the benchmarks' uniform shafts: bounded by 1.25x the larger count measured before and
    /// after the bearing slopes were condensed in real arithmetic (Kikuchi 43 / 49, uniform 67 /
    /// 50, 31 / 29, 3 / 4, 11 / 12, with the w11 kernels), at least 2 more. The points handed over
    /// sit within rounding of the 2 eps acceptance, so a kernel's rounding order moves a few of
    /// them (46 -> 49 for Kikuchi); a rise beyond the margin is a regression of the method. With
    /// the border's sums compensated (w13) the counts are Kikuchi 51, uniform 62 / 29 / 5 / 2
    /// (the 1000-element shaft's hand-overs were mostly that accumulation). The split path as a
    /// whole accepts every point.
    #[test]
    #[cfg(feature = "io")] // reads the shipped rotor files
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
            assert_eq!(s.fast_path_misses(), 0, "{name}");
        }
    }
    /// The condensation's backward error does not grow with the length of the span between
    /// bearings: on a 10000-element uniform shaft it hands over few of 300 points from 10 to
    /// 3010 rad/s (bounded by 1.25x the count measured, at least 2 more). Before the border's
    /// sums were compensated, 73 of 600 such points (12 %) went over the 2 eps acceptance.
    #[test]
    fn condensation_accepts_long_spans() {
        let r = uniform_shaft(10000);
        let mut s = Sweeper::new(&r).unwrap();
        let pts = 300;
        for i in 0..pts {
            s.solve(10.0 + 3000.0 * i as f64 / pts as f64).unwrap();
        }
        let handed = s.condensed_misses();
        println!("uniform 10000: {handed} of {pts} handed over");
        assert!(handed <= BOUND_U10000, "{handed} > {BOUND_U10000}");
        assert_eq!(s.fast_path_misses(), 0);
    }
    const BOUND_U10000: usize = 3;
    #[cfg(feature = "io")]
    const BOUND_KIKUCHI: usize = 62;
    #[cfg(feature = "io")]
    const BOUND_U2: usize = 84;
    #[cfg(feature = "io")]
    const BOUND_U10: usize = 42;
    #[cfg(feature = "io")]
    const BOUND_U100: usize = 6;
    #[cfg(feature = "io")]
    const BOUND_U1000: usize = 15;
}

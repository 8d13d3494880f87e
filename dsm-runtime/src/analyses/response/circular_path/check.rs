//! The measurements of the circular path's self-check, taken on the system in forward/backward
//! coordinates but expressed in the PLANE coordinates of the other paths: the `|re| + |im|`
//! infinity norms of `K`, of a plane vector given by its circular parts, and of the residual
//! `F - K q`, and the residual's 2-norm.
//!
//! A plane pair is `X = f + g`, `Y = i (g - f)` (module doc of `assembly::circular`), so the
//! `|re| + |im|` moduli of the plane entries of a DOF are `cabs1(f + g)` and `cabs1(g - f)`;
//! `T / sqrt(2)` is unitary, so `||r_plane||_2^2 = 2 (||rf||_2^2 + ||rb||_2^2)`.
//!
//! Each measurement is its own pass over contiguous storage (the residual's over the blocks,
//! the norms' over the vectors): a few hundred instructions a node in all.

use crate::assembly::{Block2, CircularStiffness, ElementCache, RealBlock2};
use crate::model::Rotor;
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);
const ZERO_BLOCK: RealBlock2 = [[0.0; 2]; 2];

/// Which nodes of a [`CircularStiffness`] need the general residual rows: a complex diagonal
/// block (bearings) or a forward/backward coupling (anisotropic bearings). Elsewhere the
/// diagonal blocks are exactly real (`CircularStiffness::assemble`). And, when the shaft repeats
/// few element pairs, the blocks of its plain nodes once a distinct pair ([`ElementTable`]).
#[derive(Debug, Clone)]
pub(crate) struct CircularCheck {
    general: Vec<bool>,
    /// A node's `[pair, left, right]` in `table` (`NOT_PLAIN` first: the node's blocks are
    /// read from the assembled chains), `n` entries.
    slots: Vec<[u32; 3]>,
    /// `None` when the shaft repeats too few element pairs for it to pay.
    table: Option<ElementTable>,
}

/// A slot's pair of a node whose rows come from the assembled chains.
const NOT_PLAIN: u32 = u32::MAX;

/// An element block's two columns in the residual's lanes: `[m0c, m0c, m1c, m1c]`, `c = 0, 1`
/// (so that `m q` is `sum_c column_c * [re q_c, im q_c, re q_c, im q_c]`, no shuffle of `m`).
type Columns = [Lanes; 2];

/// The blocks of the plain nodes (interior, no bearing, disk or support on them or, for a
/// support, next to them) once a distinct element and once a distinct pair (left element,
/// right element) of elements, at the current point ([`CircularCheck::prepare`]): such a node's
/// blocks are exactly its two elements' (its diagonal their corners' sum, `fill_pair`'s
/// arithmetic), so its residual rows are computed from a few small tables instead of the
/// assembled chains (~256 bytes a node less to read, and the diagonal's real parts are not
/// gathered from complex storage), and its norm rows once a pair.
#[derive(Debug, Clone)]
struct ElementTable {
    /// One element of every distinct one.
    first: Vec<usize>,
    /// Every distinct pair's `(left, right)` elements (ones of them).
    pairs: Vec<(usize, usize)>,
    /// The interior nodes that are not plain.
    others: Vec<usize>,
    /// Per distinct element: the block to the right node (rows `0, 1`, columns `2, 3`) and
    /// from the left node (rows `2, 3`, columns `0, 1`), forward then backward:
    /// `[upper_f, lower_f, upper_b, lower_b]`.
    blocks: Vec<[Columns; 4]>,
    /// Per distinct pair: the node's diagonal block, forward and backward.
    diag: Vec<[Columns; 2]>,
    /// The largest plane norm row of the plain nodes.
    plain_norm: f64,
}

impl CircularCheck {
    /// For `k` assembled from `rotor` and `cache` made for it (allocates).
    pub(crate) fn new(rotor: &Rotor, k: &CircularStiffness, cache: &ElementCache) -> Self {
        let n = k.nodes();
        let mut general = vec![false; n];
        for b in &rotor.bearings {
            general[b.node] = true;
        }
        for c in &k.couplings {
            general[c.node] = true;
        }
        let mut plain = vec![n > 2; n];
        plain[0] = false;
        plain[n - 1] = false;
        for (p, g) in plain.iter_mut().zip(&general) {
            *p &= !g;
        }
        for d in &rotor.disks {
            plain[d.node] = false;
        }
        for p in &rotor.point_masses {
            plain[p.node] = false;
        }
        for s in &rotor.supports {
            plain[s.node.saturating_sub(1)..(s.node + 2).min(n)].fill(false);
        }
        let mut slots = vec![[NOT_PLAIN; 3]; n];
        let table = ElementTable::new(cache, &plain, &mut slots);
        if table.is_none() {
            // Every node's rows from the chains.
            slots.fill([NOT_PLAIN; 3]);
        }
        CircularCheck {
            general,
            slots,
            table,
        }
    }

    /// Fills the element tables from `cache` at the current point (before
    /// [`Self::plane_inf_norm`] and [`Self::residual_norms`] there).
    pub(crate) fn prepare(&mut self, cache: &ElementCache) {
        if let Some(t) = &mut self.table {
            t.fill(cache);
        }
    }

    /// `(||r||_inf, ||rf||_2^2 + ||rb||_2^2)` of the residual `(rf, rb) = (load, 0) - K'
    /// (qf, qb)`: the plane `|re| + |im|` infinity norm and the sum of the squared moduli in
    /// forward/backward coordinates (unscaled: NaN if an entry is, infinite or zero when the
    /// squares leave the normal range; see [`Self::residual_norm`]).
    pub(crate) fn residual_norms(
        &self,
        k: &CircularStiffness,
        load: &[Complex64],
        qf: &[Complex64],
        qb: &[Complex64],
    ) -> (f64, f64) {
        let n = k.nodes();
        let mut acc = Residual::default();
        acc.add_rows(self.rows(k, 0, load, qf, qb));
        if n > 2 {
            // The element table's loop or the chains' (no test of a node's slot in it).
            if self.table.is_some() {
                self.interior_rows::<true>(k, load, qf, qb, &mut acc);
            } else {
                self.interior_rows::<false>(k, load, qf, qb, &mut acc);
            }
        }
        if n > 1 {
            acc.add_rows(self.rows(k, n - 1, load, qf, qb));
        }
        acc.norms()
    }

    /// Adds the residual rows of the interior nodes to `acc`, straight from the storage,
    /// zipped (no bounds checks): the blocks of node `i`, the values at nodes `i - 1`, `i`,
    /// `i + 1`, the load; `TABLED`: the plain nodes' blocks from the element table.
    #[inline(always)]
    fn interior_rows<const TABLED: bool>(
        &self,
        k: &CircularStiffness,
        load: &[Complex64],
        qf: &[Complex64],
        qb: &[Complex64],
        acc: &mut Residual,
    ) {
        let n = k.nodes();
        let (f, b) = (&k.forward, &k.backward);
        let m = n - 1;
        fn pairs(v: &[Complex64], from: usize, n: usize) -> std::slice::ChunksExact<'_, Complex64> {
            v[2 * from..2 * n].chunks_exact(2)
        }
        let blocks = f.diag[1..m]
            .iter()
            .zip(&b.diag[1..m])
            .zip(f.upper[1..].iter().zip(&b.upper[1..]))
            .zip(f.lower.iter().zip(&b.lower));
        let values = (pairs(qf, 0, n).zip(pairs(qf, 1, n)).zip(pairs(qf, 2, n)))
            .zip(pairs(qb, 0, n).zip(pairs(qb, 1, n)).zip(pairs(qb, 2, n)));
        let rest = pairs(load, 1, n).zip(self.general[1..m].iter().zip(&self.slots[1..m]));
        let (blocks_of, diag_of) = match &self.table {
            Some(t) => (&t.blocks[..], &t.diag[..]),
            None => (&[][..], &[][..]),
        };
        for (i, ((((df, db), (uf, ub)), (lf, lb)), ((x, g), (l, (&general, slot))))) in
            (1..m).zip(blocks.zip(values.zip(rest)))
        {
            if general {
                acc.add_rows(self.rows(k, i, load, qf, qb));
                continue;
            }
            let (((xp, xc), xn), ((gp, gc), gn)) = (x, g);
            let (sf, sb) = if TABLED && slot[0] != NOT_PLAIN {
                // A plain node: its blocks from the table.
                let (d, left, right) = (
                    &diag_of[slot[0] as usize],
                    &blocks_of[slot[1] as usize],
                    &blocks_of[slot[2] as usize],
                );
                (
                    column_lanes(&d[0], &right[0], &left[1], [xp, xc, xn]),
                    column_lanes(&d[1], &right[2], &left[3], [gp, gc, gn]),
                )
            } else {
                debug_assert!(df.iter().chain(db).flatten().all(|z| z.im == 0.0));
                // As `real_lanes`, the blocks' columns built first.
                (
                    column_lanes(&real_columns(df), &columns(uf), &columns(lf), [xp, xc, xn]),
                    column_lanes(&real_columns(db), &columns(ub), &columns(lb), [gp, gc, gn]),
                )
            };
            let mut rf = lanes(l);
            for (r, s) in rf.iter_mut().zip(sf) {
                *r -= s;
            }
            acc.add(rf, sb);
        }
    }

    /// `sqrt(||rf||_2^2 + ||rb||_2^2)` of the same residual, scaled against overflow and
    /// underflow of the squares: the rare path of [`Self::residual_norms`]' sum (two more
    /// passes).
    pub(crate) fn residual_norm(
        &self,
        k: &CircularStiffness,
        load: &[Complex64],
        qf: &[Complex64],
        qb: &[Complex64],
    ) -> f64 {
        let n = k.nodes();
        let entries = |i: usize| {
            let (rf, rb) = self.rows(k, i, load, qf, qb);
            [rf[0], rf[1], rb[0], rb[1]]
        };
        let big = (0..n)
            .flat_map(entries)
            .fold(0.0f64, |m, z| m.max(z.re.abs()).max(z.im.abs()));
        if big == 0.0 || !big.is_finite() {
            return big;
        }
        let s = 1.0 / big;
        big * (0..n)
            .flat_map(entries)
            .map(|z| (z.re * s).powi(2) + (z.im * s).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    /// The residual rows `(rf, rb)` of node `i` (the same arithmetic as the pass of
    /// [`Self::residual_norms`]).
    pub(crate) fn rows(
        &self,
        k: &CircularStiffness,
        i: usize,
        load: &[Complex64],
        qf: &[Complex64],
        qb: &[Complex64],
    ) -> ([Complex64; 2], [Complex64; 2]) {
        const NONE: [Complex64; 2] = [ZERO; 2];
        let n = k.nodes();
        let (f, b) = (&k.forward, &k.backward);
        let (xp, gp, lf, lb) = if i > 0 {
            let at = 2 * i - 2..2 * i;
            (&qf[at.clone()], &qb[at], &f.lower[i - 1], &b.lower[i - 1])
        } else {
            (&NONE[..], &NONE[..], &ZERO_BLOCK, &ZERO_BLOCK)
        };
        let (xn, gn, uf, ub) = if i + 1 < n {
            let at = 2 * i + 2..2 * i + 4;
            (&qf[at.clone()], &qb[at], &f.upper[i], &b.upper[i])
        } else {
            (&NONE[..], &NONE[..], &ZERO_BLOCK, &ZERO_BLOCK)
        };
        let (xc, gc) = (&qf[2 * i..2 * i + 2], &qb[2 * i..2 * i + 2]);
        let l = &load[2 * i..2 * i + 2];
        if self.general[i] {
            let sf = complex_rows(&f.diag[i], uf, lf, [xp, xc, xn]);
            let sb = complex_rows(&b.diag[i], ub, lb, [gp, gc, gn]);
            let mut rf = [l[0] - sf[0], l[1] - sf[1]];
            let mut rb = [-sb[0], -sb[1]];
            if let Some(c) = k.couplings.iter().find(|c| c.node == i) {
                rf[0] -= c.fg * gc[0];
                rb[0] -= c.gf * xc[0];
            }
            return (rf, rb);
        }
        let (sf, sb) = {
            debug_assert!(f.diag[i]
                .iter()
                .chain(&b.diag[i])
                .flatten()
                .all(|z| z.im == 0.0));
            (
                complex_pair(real_lanes(&f.diag[i], uf, lf, [xp, xc, xn])),
                complex_pair(real_lanes(&b.diag[i], ub, lb, [gp, gc, gn])),
            )
        };
        ([l[0] - sf[0], l[1] - sf[1]], [-sb[0], -sb[1]])
    }
}

impl CircularCheck {
    /// `||K||_inf` with `|re| + |im|` entries of the REAL-PLANE matrix `K = T K' T^-1`, from
    /// the chains of `k` (assembled from the cache of [`Self::prepare`] at the current point):
    /// an entry pair `(p, q)` of `A_f`, `A_b` is, in the plane, `(p + q)/2` and `+-i (p - q)/2`
    /// in both the X and the Y row, whose moduli sum to `max(|p.re|, |q.re|) + max(|p.im|,
    /// |q.im|)` exactly (`|a + b| + |a - b| = 2 max(|a|, |b|)` for reals); a coupled node's
    /// translational rows carry the bearing's `fg`, `gf` as well (module doc of
    /// `assembly::circular`). Equal to the norm of the assembled plane matrix up to the rounding of
    /// its entries. With the element table, the plain nodes' rows are summed once a distinct
    /// pair of elements; the same entries as row by row ([`plane_inf_norm_cabs1`], which sums
    /// them lane-wise), in another order.
    pub(crate) fn plane_inf_norm(&self, k: &CircularStiffness) -> f64 {
        let Some(t) = &self.table else {
            return plane_inf_norm_cabs1(k);
        };
        let n = k.nodes();
        let mut best = max(exact_row_max(k, 0), exact_row_max(k, n - 1));
        for &i in &t.others {
            best = max(best, exact_row_max(k, i));
        }
        max(best, t.plain_norm).max(k.coupled_rows_norm())
    }
}

impl ElementTable {
    /// The table of the nodes marked `plain` (and their `slots`), `None` when there are none
    /// or more than half as many distinct pairs as plain nodes (it would not pay).
    fn new(cache: &ElementCache, plain: &[bool], slots: &mut [[u32; 3]]) -> Option<Self> {
        let d = cache.distinct_count();
        let mut first = vec![usize::MAX; d];
        for e in (0..cache.element_count()).rev() {
            first[cache.distinct_of(e)] = e;
        }
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        let mut index = std::collections::HashMap::new();
        let mut others = Vec::new();
        let mut count = 0;
        for (i, (&p, slot)) in plain.iter().zip(slots.iter_mut()).enumerate() {
            if !p {
                if i > 0 && i + 1 < plain.len() {
                    others.push(i);
                }
                continue;
            }
            count += 1;
            let (l, r) = (cache.distinct_of(i - 1), cache.distinct_of(i));
            let key = (first[l], first[r]);
            let at = *index.entry(key).or_insert_with(|| {
                pairs.push(key);
                pairs.len() - 1
            });
            *slot = [at as u32, l as u32, r as u32];
        }
        // Without plain nodes, or with too many pairs, the chains' loop is the cheaper.
        if count == 0 || 2 * pairs.len() > count {
            return None;
        }
        Some(ElementTable {
            blocks: vec![[[[0.0; 4]; 2]; 4]; d],
            diag: vec![[[[0.0; 4]; 2]; 2]; pairs.len()],
            first,
            pairs,
            others,
            plain_norm: 0.0,
        })
    }

    /// The tables from `cache`'s matrices at the current point.
    fn fill(&mut self, cache: &ElementCache) {
        let corner = |k: &[[f64; 4]; 4], r: usize, c: usize| -> RealBlock2 {
            [[k[r][c], k[r][c + 1]], [k[r + 1][c], k[r + 1][c + 1]]]
        };
        for (blocks, &e) in self.blocks.iter_mut().zip(&self.first) {
            let (kf, kb) = (cache.forward(e), cache.backward(e));
            *blocks = [
                columns(&corner(kf, 0, 2)),
                columns(&corner(kf, 2, 0)),
                columns(&corner(kb, 0, 2)),
                columns(&corner(kb, 2, 0)),
            ];
        }
        let mut best = 0.0f64;
        for (diag, &(l, r)) in self.diag.iter_mut().zip(&self.pairs) {
            let (lf, lb, rf, rb) = (
                cache.forward(l),
                cache.backward(l),
                cache.forward(r),
                cache.backward(r),
            );
            // `fill_pair`'s sums: the left element's corner plus the right one's.
            let sum = |a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]| -> RealBlock2 {
                let (p, q) = (corner(a, 2, 2), corner(b, 0, 0));
                [
                    [p[0][0] + q[0][0], p[0][1] + q[0][1]],
                    [p[1][0] + q[1][0], p[1][1] + q[1][1]],
                ]
            };
            let (df, db) = (sum(lf, rf), sum(lb, rb));
            *diag = [columns(&df), columns(&db)];
            // The node's norm rows as `exact_row_max` sums them (the diagonal's zero
            // imaginary parts add nothing).
            let mut row = [0.0; 2];
            for (r, (pf, pb)) in row.iter_mut().zip(df.iter().zip(&db)) {
                *r = pair_max(pf[0], pb[0]) + pair_max(pf[1], pb[1]);
            }
            add_off_diagonal(&mut row, &corner(rf, 0, 2), &corner(rb, 0, 2));
            add_off_diagonal(&mut row, &corner(lf, 2, 0), &corner(lb, 2, 0));
            best = max(best, max(row[0], row[1]));
        }
        self.plain_norm = best;
    }
}

/// A real block's [`Columns`].
#[inline(always)]
fn columns(m: &RealBlock2) -> Columns {
    [
        [m[0][0], m[0][0], m[1][0], m[1][0]],
        [m[0][1], m[0][1], m[1][1], m[1][1]],
    ]
}

/// The [`Columns`] of the real parts of a diagonal block.
#[inline(always)]
fn real_columns(d: &Block2) -> Columns {
    [
        [d[0][0].re, d[0][0].re, d[1][0].re, d[1][0].re],
        [d[0][1].re, d[0][1].re, d[1][1].re, d[1][1].re],
    ]
}

/// `A q` rows of a plain node as [`real_lanes`] (the same products, summed in the same order)
/// from the blocks' [`Columns`].
#[inline(always)]
fn column_lanes(d: &Columns, u: &Columns, l: &Columns, w: [&[Complex64]; 3]) -> Lanes {
    let v = |z: &Complex64| [z.re, z.im, z.re, z.im];
    let (p, c, x) = (w[0], w[1], w[2]);
    let (p0, p1, c0, c1, x0, x1) = (v(&p[0]), v(&p[1]), v(&c[0]), v(&c[1]), v(&x[0]), v(&x[1]));
    let mut out = [0.0; 4];
    for (j, out) in out.iter_mut().enumerate() {
        *out = (d[0][j] * c0[j] + d[1][j] * c1[j])
            + (u[0][j] * x0[j] + u[1][j] * x1[j])
            + (l[0][j] * p0[j] + l[1][j] * p1[j]);
    }
    out
}

/// The diagonal block's share of the two plane norm rows of a node (see
/// [`plane_inf_norm_cabs1`]).
#[inline(always)]
fn diag_rows(df: &Block2, db: &Block2) -> [f64; 2] {
    let mut row = [0.0; 2];
    for (r, (pf, pb)) in row.iter_mut().zip(df.iter().zip(db)) {
        // Entry by entry (as the acceptance bounds were set).
        *r = (pair_max(pf[0].re, pb[0].re) + pair_max(pf[0].im, pb[0].im))
            + (pair_max(pf[1].re, pb[1].re) + pair_max(pf[1].im, pb[1].im));
    }
    row
}

/// The larger plane norm row of node `i` from the assembled blocks (without the couplings).
fn exact_row_max(k: &CircularStiffness, i: usize) -> f64 {
    let (f, b) = (&k.forward, &k.backward);
    let mut row = diag_rows(&f.diag[i], &b.diag[i]);
    if i + 1 < k.nodes() {
        add_off_diagonal(&mut row, &f.upper[i], &b.upper[i]);
    }
    if i > 0 {
        add_off_diagonal(&mut row, &f.lower[i - 1], &b.lower[i - 1]);
    }
    max(row[0], row[1])
}

/// `||K||_inf` of the plane matrix row by row from the assembled blocks (see
/// [`CircularCheck::plane_inf_norm`]).
pub(crate) fn plane_inf_norm_cabs1(k: &CircularStiffness) -> f64 {
    let (f, b) = (&k.forward, &k.backward);
    let n = k.nodes();
    let mut best = max(exact_row_max(k, 0), exact_row_max(k, n - 1));
    if n > 2 {
        let interior = f.diag[1..n - 1]
            .iter()
            .zip(&b.diag[1..n - 1])
            .zip(f.upper[1..].iter().zip(&b.upper[1..]))
            .zip(f.lower.iter().zip(&b.lower));
        let mut rows = [0.0f64; 4];
        for (((df, db), (uf, ub)), (lf, lb)) in interior {
            for (m, r) in rows.iter_mut().zip(norm_lanes(df, db, (uf, ub), (lf, lb))) {
                *m = max(*m, r);
            }
        }
        best = max(best, max(max(rows[0], rows[1]), max(rows[2], rows[3])));
    }
    best.max(k.coupled_rows_norm())
}

/// Adds an element block's share to the two plane norm rows of a node.
#[inline(always)]
fn add_off_diagonal(row: &mut [f64; 2], pf: &RealBlock2, pb: &RealBlock2) {
    for (r, (a, c)) in row.iter_mut().zip(pf.iter().zip(pb)) {
        *r += pair_max(a[0], c[0]) + pair_max(a[1], c[1]);
    }
}

/// `(max, sum)` over the DOFs of the `|re| + |im|` moduli of the plane vector with circular
/// parts `(f, g)` (both moduli of every DOF in the sum, the larger in the max): the sum is
/// not finite iff an entry is not, where the max ignores a NaN.
#[cfg(test)]
pub(crate) fn plane_max_and_sum(f: &[Complex64], g: &[Complex64]) -> (f64, f64) {
    let (mut m, mut s) = (0.0f64, 0.0f64);
    for (u, v) in f.iter().zip(g) {
        let (a, c) = (cabs1(*u + *v), cabs1(*v - *u));
        s += a + c;
        m = max(m, max(a, c));
    }
    (m, s)
}

/// `A q` rows of a node with a complex diagonal block `d` (bearings), element blocks `u`,
/// `l` and values `w` as [`real_lanes`].
#[inline(always)]
fn complex_rows(
    d: &Block2,
    u: &RealBlock2,
    l: &RealBlock2,
    w: [&[Complex64]; 3],
) -> [Complex64; 2] {
    let (p, c, x) = ((w[0][0], w[0][1]), (w[1][0], w[1][1]), (w[2][0], w[2][1]));
    let row = |r: usize| {
        let (d0, d1) = (d[r][0], d[r][1]);
        (d0 * c.0 + d1 * c.1) + (x.0 * u[r][0] + x.1 * u[r][1]) + (p.0 * l[r][0] + p.1 * l[r][1])
    };
    [row(0), row(1)]
}

/// Two complex numbers (the two rows, or the two DOFs, of a node) as four lanes `[re, im, re,
/// im]`: the check pass works on such quadruples, which the compiler keeps in one 256-bit
/// register (AVX2) or two 128-bit ones.
pub(super) type Lanes = [f64; 4];

#[inline(always)]
pub(super) fn lanes(v: &[Complex64]) -> Lanes {
    [v[0].re, v[0].im, v[1].re, v[1].im]
}

/// The inverse of [`lanes`].
#[inline(always)]
fn complex_pair(v: Lanes) -> [Complex64; 2] {
    [Complex64::new(v[0], v[1]), Complex64::new(v[2], v[3])]
}

/// The plane `|re| + |im|` moduli of the DOF pair with circular parts `f`, `g` (lanes):
/// `[cabs1(f0 + g0), cabs1(f0 - g0), cabs1(f1 + g1), cabs1(f1 - g1)]`, as `X = f + g`,
/// `Y = i (g - f)`.
#[inline(always)]
pub(super) fn plane_moduli(f: Lanes, g: Lanes) -> Lanes {
    let (mut a, mut c) = ([0.0; 4], [0.0; 4]);
    for j in 0..4 {
        a[j] = (f[j] + g[j]).abs();
        c[j] = (f[j] - g[j]).abs();
    }
    [a[0] + a[1], c[0] + c[1], a[2] + a[3], c[2] + c[3]]
}

/// The residual's norms as they accumulate node by node, four lanes each: the running
/// maxima of the plane `|re| + |im|` moduli and the sums of the squares.
#[derive(Default)]
struct Residual {
    inf: Lanes,
    sq: Lanes,
}

impl Residual {
    /// Adds one node's residual `(rf, rb) = (rf, -sb)` (lanes): the plane entries of a DOF
    /// are `rf + rb = rf - sb` and `rb - rf = -(rf + sb)`.
    #[inline(always)]
    fn add(&mut self, rf: Lanes, sb: Lanes) {
        // `{rf + rb, rb - rf}` and `{rf + sb, rf - sb}` have the same moduli.
        let moduli = plane_moduli(rf, sb);
        for j in 0..4 {
            self.sq[j] += rf[j] * rf[j] + sb[j] * sb[j];
            self.inf[j] = max(self.inf[j], moduli[j]);
        }
    }

    /// [`Self::add`] of rows `(rf, rb)` as [`CircularCheck::rows`] gives them.
    fn add_rows(&mut self, (rf, rb): ([Complex64; 2], [Complex64; 2])) {
        self.add(lanes(&rf), lanes(&[-rb[0], -rb[1]]));
    }

    /// `(||r||_inf, ||rf||_2^2 + ||rb||_2^2)`.
    fn norms(&self) -> (f64, f64) {
        let (m, s) = (&self.inf, &self.sq);
        (
            max(max(m[0], m[1]), max(m[2], m[3])),
            (s[0] + s[1]) + (s[2] + s[3]),
        )
    }
}

/// `A q` rows of a node whose diagonal block `d` is real (its imaginary parts are ignored),
/// with the element blocks `u` (to node `i + 1`) and `l` (from node `i - 1`) and `w` the
/// value pairs at nodes `i - 1`, `i`, `i + 1`, as lanes `[re, im]` of both rows, column by
/// column: `m q` for a real block `m` is `sum_c [m0c, m0c, m1c, m1c] * [re q_c, im q_c, re
/// q_c, im q_c]`, summed block by block (diagonal, right, left) as the acceptance bounds were
/// set.
#[inline(always)]
fn real_lanes(d: &Block2, u: &RealBlock2, l: &RealBlock2, w: [&[Complex64]; 3]) -> Lanes {
    let dr = [[d[0][0].re, d[0][1].re], [d[1][0].re, d[1][1].re]];
    let (p, c, x) = (lanes(w[0]), lanes(w[1]), lanes(w[2]));
    let mut out = [0.0; 4];
    for (j, out) in out.iter_mut().enumerate() {
        // Row `r`, real or imaginary part `h`: the values' lanes `h` (DOF 0), `2 + h` (DOF 1).
        let (r, h) = (j / 2, j % 2);
        *out = (dr[r][0] * c[h] + dr[r][1] * c[2 + h])
            + (u[r][0] * x[h] + u[r][1] * x[2 + h])
            + (l[r][0] * p[h] + l[r][1] * p[2 + h]);
    }
    out
}

/// The two plane norm rows of an interior node (see [`plane_inf_norm_cabs1`]), each in two
/// lanes: lanes `2 r`, `2 r + 1` both hold row `r`.
#[inline(always)]
fn norm_lanes(
    df: &Block2,
    db: &Block2,
    (uf, ub): (&RealBlock2, &RealBlock2),
    (lf, lb): (&RealBlock2, &RealBlock2),
) -> Lanes {
    let flat = |m: &RealBlock2| [m[0][0], m[0][1], m[1][0], m[1][1]];
    let (uf, ub, lf, lb) = (flat(uf), flat(ub), flat(lf), flat(lb));
    // The element blocks' entries `[r0c0, r0c1, r1c0, r1c1]`, then the diagonal's.
    let mut half = [0.0; 4];
    for j in 0..4 {
        half[j] = pair_max(uf[j], ub[j]) + pair_max(lf[j], lb[j]);
    }
    for r in 0..2 {
        let (pf, pb) = (lanes(&df[r]), lanes(&db[r]));
        let mut d = [0.0; 4];
        for j in 0..4 {
            d[j] = pair_max(pf[j], pb[j]);
        }
        half[2 * r] += d[0] + d[2];
        half[2 * r + 1] += d[1] + d[3];
    }
    let mut rows = [0.0; 4];
    for j in 0..4 {
        rows[j] = half[j] + half[j ^ 1];
    }
    rows
}

#[cfg(test)]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// `max(|p|, |q|)`.
#[inline(always)]
fn pair_max(p: f64, q: f64) -> f64 {
    max(p.abs(), q.abs())
}

/// The larger of two numbers, `a` if they are unordered (a NaN `b` is ignored): a single
/// instruction, where `f64::max` spends three on NaN handling the callers do not need.
#[inline(always)]
pub(super) fn max(a: f64, b: f64) -> f64 {
    if b > a {
        b
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::{assemble_plane, BlockTridiagonal};
    use crate::model::*;

    /// Anisotropic and isotropic bearings (one node with both), a disk, a pin and a clamp, and
    /// free interior nodes: every kind of row of the check.
    fn rotor() -> Rotor {
        let el =
            |l, d| ShaftElement::new(l, d, 0.0, steel(), None, BeamTheory::Timoshenko).unwrap();
        let elements = vec![
            el(0.2, 0.05),
            el(0.3, 0.05),
            el(0.2, 0.05),
            el(0.3, 0.05),
            el(0.1, 0.04),
            el(0.2, 0.05),
            el(0.3, 0.05),
        ];
        with_elements(elements, [1, 4], 2)
    }

    /// Two elements alternating twelve times: few distinct pairs, so the plain nodes' rows come
    /// from the element table; bearings, a disk and supports elsewhere.
    fn repeated_rotor() -> Rotor {
        let el =
            |l, d| ShaftElement::new(l, d, 0.0, steel(), None, BeamTheory::Timoshenko).unwrap();
        let elements = (0..12)
            .map(|e| {
                if e % 2 == 0 {
                    el(0.2, 0.05)
                } else {
                    el(0.15, 0.06)
                }
            })
            .collect();
        with_elements(elements, [3, 8], 5)
    }

    fn steel() -> Material {
        Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap()
    }

    /// An anisotropic and an isotropic bearing at `bearings[0]`, an anisotropic one at
    /// `bearings[1]`, a disk at `disk`, pinned at the left end and clamped at the right.
    fn with_elements(elements: Vec<ShaftElement>, bearings: [usize; 2], disk: usize) -> Rotor {
        let last = elements.len();
        let aniso = BearingCoefficients {
            kxx: 1e7,
            kxy: -2e6,
            kyx: 3e6,
            kyy: 5e6,
            cxx: 1e3,
            cxy: 40.0,
            cyx: -70.0,
            cyy: 2e3,
        };
        let iso = BearingCoefficients {
            kxx: 2e7,
            kyy: 2e7,
            cxx: 10.0,
            cyy: 10.0,
            ..Default::default()
        };
        Rotor::new(
            "check",
            elements,
            vec![Disk::new(disk, 5.0, 0.02, 0.04).unwrap()],
            vec![
                Bearing::constant(bearings[0], aniso).unwrap(),
                Bearing::constant(bearings[0], iso).unwrap(),
                Bearing::constant(bearings[1], aniso).unwrap(),
            ],
            vec![
                Support {
                    node: 0,
                    kind: SupportKind::Pinned,
                },
                Support {
                    node: last,
                    kind: SupportKind::Clamped,
                },
            ],
            vec![],
        )
        .unwrap()
    }

    /// The circular stiffness and the independently assembled plane matrix at one speed.
    fn matrices(
        rotor: &Rotor,
        speed: f64,
    ) -> (CircularStiffness, BlockTridiagonal<4>, ElementCache) {
        let mut cache = ElementCache::new(rotor);
        cache.evaluate_plane(speed, speed).unwrap();
        let mut s = CircularStiffness::new(rotor);
        s.assemble(rotor, speed, speed, &cache);
        let mut k = BlockTridiagonal::<4>::zeros(rotor.node_count());
        assemble_plane(rotor, speed, speed, &mut k).unwrap();
        (s, k, cache)
    }

    /// The plane vector `(X, a, Y, b)` a node of the circular parts `(f, g)`.
    fn to_plane(f: &[Complex64], g: &[Complex64]) -> Vec<Complex64> {
        let i = Complex64::i();
        let mut out = vec![ZERO; 2 * f.len()];
        for node in 0..f.len() / 2 {
            for d in 0..2 {
                let (u, v) = (f[2 * node + d], g[2 * node + d]);
                out[4 * node + d] = u + v;
                out[4 * node + d + 2] = i * (v - u);
            }
        }
        out
    }

    fn cabs1_inf(v: &[Complex64]) -> f64 {
        v.iter().fold(0.0f64, |m, z| m.max(z.re.abs() + z.im.abs()))
    }

    #[test]
    fn the_plane_norm_is_that_of_the_assembled_plane_matrix() {
        for (rotor, tabled) in [(rotor(), false), (repeated_rotor(), true)] {
            for speed in [0.0, 300.0, 1300.0, 9000.0] {
                let (s, k, cache) = matrices(&rotor, speed);
                let (got, want) = (plane_inf_norm_cabs1(&s), k.inf_norm_cabs1());
                assert!(
                    (got - want).abs() <= 1e-14 * want,
                    "{speed}: {got} vs {want}"
                );
                let mut check = CircularCheck::new(&rotor, &s, &cache);
                assert_eq!(check.table.is_some(), tabled);
                check.prepare(&cache);
                // The plain nodes once a pair: the same entries summed in another order.
                let by_pair = check.plane_inf_norm(&s);
                assert!(
                    (by_pair - want).abs() <= 1e-14 * want,
                    "{speed}: {by_pair} vs {want}"
                );
                // And a plain node's row exactly as from the assembled blocks.
                if let Some(t) = &check.table {
                    let plain =
                        (1..rotor.node_count() - 1).filter(|&i| check.slots[i][0] != NOT_PLAIN);
                    let from_blocks = plain.map(|i| exact_row_max(&s, i)).fold(0.0, max);
                    assert_eq!(t.plain_norm, from_blocks);
                }
            }
        }
    }

    #[test]
    fn residual_norms_are_those_of_the_plane_residual() {
        for rotor in [rotor(), repeated_rotor()] {
            residual_norms_against_the_plane_residual(&rotor);
        }
    }

    fn residual_norms_against_the_plane_residual(rotor: &Rotor) {
        let n = rotor.node_count();
        let (s, k, cache) = matrices(rotor, 1300.0);
        let mut check = CircularCheck::new(rotor, &s, &cache);
        check.prepare(&cache);
        let wave = |a: f64, b: f64| -> Vec<Complex64> {
            (0..2 * n)
                .map(|j| Complex64::new((a * j as f64).sin(), (b * j as f64 + 0.3).cos()))
                .collect()
        };
        let (qf, qb) = (wave(0.7, 1.1), wave(-0.4, 2.3));
        let load: Vec<Complex64> = wave(1.9, 0.2).iter().map(|z| z * 1e6).collect();
        // The plane residual `F - K q` with `F = T (load, 0)`.
        let zero = vec![ZERO; 2 * n];
        let (q, f) = (to_plane(&qf, &qb), to_plane(&load, &zero));
        let mut kq = vec![ZERO; 4 * n];
        k.mul_vec(&q, &mut kq);
        let r: Vec<Complex64> = f.iter().zip(&kq).map(|(f, kq)| f - kq).collect();
        let scale = k.inf_norm_cabs1() * cabs1_inf(&q);
        let (inf, sq) = check.residual_norms(&s, &load, &qf, &qb);
        let want_inf = cabs1_inf(&r);
        assert!(
            (inf - want_inf).abs() <= 1e-14 * scale,
            "{inf} vs {want_inf}"
        );
        let want_2: f64 = r.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        let got_2 = (2.0 * sq).sqrt();
        assert!(
            (got_2 - want_2).abs() <= 1e-14 * scale,
            "{got_2} vs {want_2}"
        );
        // The element table's rows are the assembled chains' to the bit.
        if check.table.is_some() {
            let mut chains = check.clone();
            chains.table = None;
            chains.slots.fill([NOT_PLAIN; 3]);
            assert_eq!(chains.residual_norms(&s, &load, &qf, &qb), (inf, sq));
        }
        let scaled = std::f64::consts::SQRT_2 * check.residual_norm(&s, &load, &qf, &qb);
        assert!(
            (scaled - want_2).abs() <= 1e-14 * scale,
            "{scaled} vs {want_2}"
        );
        // Far outside the range of the squares the scaled norm still holds.
        let big: Vec<Complex64> = load.iter().map(|z| z * 1e200).collect();
        let (qf_big, qb_big): (Vec<_>, Vec<_>) = (
            qf.iter().map(|z| z * 1e200).collect(),
            qb.iter().map(|z| z * 1e200).collect(),
        );
        let (inf_big, sq_big) = check.residual_norms(&s, &big, &qf_big, &qb_big);
        assert!(sq_big.is_infinite());
        assert!((inf_big / 1e200 - want_inf).abs() <= 1e-14 * scale);
        let norm_big = std::f64::consts::SQRT_2 * check.residual_norm(&s, &big, &qf_big, &qb_big);
        assert!((norm_big / 1e200 - want_2).abs() <= 1e-14 * scale);
    }

    #[test]
    fn vector_norms_are_those_of_the_plane_vector() {
        let f: Vec<Complex64> = (0..8)
            .map(|j| Complex64::new(j as f64 - 3.5, 0.25 * j as f64))
            .collect();
        let g: Vec<Complex64> = (0..8)
            .map(|j| Complex64::new(1.0 / (1.0 + j as f64), -(j as f64)))
            .collect();
        let plane = to_plane(&f, &g);
        let (m, s) = plane_max_and_sum(&f, &g);
        assert_eq!(m, cabs1_inf(&plane));
        let want: f64 = plane.iter().map(|z| z.re.abs() + z.im.abs()).sum();
        assert!((s - want).abs() <= 1e-15 * want);
        let mut bad = f.clone();
        bad[3].im = f64::NAN;
        assert!(plane_max_and_sum(&bad, &g).1.is_nan());
    }
}

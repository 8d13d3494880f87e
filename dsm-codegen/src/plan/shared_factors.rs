//! The scaled closed-form element with its shared factors bound once (exact algebra): the
//! form of the hyperbolic and trigonometric kernels of the theories with shear, and of the
//! hyperbolic Rayleigh kernel.

use crate::ir::{Func, Graph, Id};

/// The values the closed-form element of the theories with shear is built from:
/// `F = tau1 + sigma`, `G = tau2 + sigma` (no cancellation), the roots, `q = exp(-mu1)`, the
/// scaled `c1h = cosh(mu1) q`, `s1h = sinh(mu1) q / mu1`, and `c2 = cos mu2`,
/// `s2 = sin(mu2) / mu2`, the two quotients as (numerator, denominator) pairs of
/// [`super::roots::sinc_parts`]. The trigonometric regime (`W < 0`, `mu1 = i m1`) takes `q = 1`,
/// `c1h = cos m1`, `s1h = sin(m1) / m1`.
pub(crate) struct HyperbolicParts {
    pub(crate) big_f: Id,
    pub(crate) big_g: Id,
    pub(crate) tau1: Id,
    pub(crate) tau2: Id,
    pub(crate) q: Id,
    pub(crate) c1h: Id,
    pub(crate) s1h: (Id, Id),
    pub(crate) c2: Id,
    pub(crate) s2: (Id, Id),
}

/// The scaled hyperbolic element of the theories with shear (and of Rayleigh, with `F = tau1`,
/// `G = tau2`) with its shared factors bound once
/// (`Func::Bind`): the same algebra as the entire-function form of Eq. 14 and 17 after scaling
/// (the six distinct entries over the one denominator
/// `2 F G (c1h c2 - q) + s1h s2 (-tau2 F^2 - tau1 G^2)`), but without the flattening of
/// products that made every entry recompute `s1h s2`, `F s1h`, `G s2` and its scale factor in
/// its own factor order, and with the denominators `d1, d2` of `s1h, s2` folded into the one
/// reciprocal (entries and denominator times `d1 d2`: one division after the calls instead of
/// three, two of them in sequence on the latency chain). `K = [[k00, k01, k02, k03], [k01, k11, -k03, k13],
/// [k02, -k03, k00, -k01], [k03, k13, -k01, k11]]` (reciprocity and mirror symmetry).
pub(crate) fn hyperbolic_shared_factors(g: &mut Graph, p: &HyperbolicParts) -> Vec<Vec<Id>> {
    let bind = |g: &mut Graph, x: Id| g.call(Func::Bind, x);
    let (f, gg) = (p.big_f, p.big_g);
    let (ej, l) = (g.sym("ej"), g.sym("l"));
    // `s1h = n1/d1`, `s2 = n2/d2`: every entry and the denominator are taken times
    // `d1 d2`, so the two quotients join the one reciprocal (one division after the calls, not
    // three on the dependency chain); `S1 = s1h d1 d2 = n1 d2`, `S2 = n2 d1`, `S12 = n1 n2`.
    let ((n1, d1), (n2, d2)) = (p.s1h, p.s2);
    let x = g.mul(&[n1, d2]);
    let s1 = bind(g, x);
    let x = g.mul(&[n2, d1]);
    let s2 = bind(g, x);
    let x = g.mul(&[d1, d2]);
    let dd = bind(g, x);
    let ch = bind(g, p.c1h);
    let (q, c2) = (p.q, p.c2);
    // Products shared by two entries each.
    let x = g.mul(&[f, s1]);
    let fs1 = bind(g, x);
    let x = g.mul(&[gg, s2]);
    let gs2 = bind(g, x);
    let x = g.mul(&[gg, p.tau1, s1]);
    let gt1s1 = bind(g, x);
    let x = g.mul(&[f, p.tau2, s2]);
    let ft2s2 = bind(g, x);
    let x = g.mul(&[n1, n2]);
    let s12 = bind(g, x);
    // (c1h c2 - q) d1 d2: the scaled cosh(mu1) cos(mu2) - 1.
    let x = g.mul(&[ch, c2]);
    let x = g.sub(x, q);
    let x = bind(g, x);
    let x = g.mul(&[x, dd]);
    let cc = bind(g, x);
    // The denominator and its one reciprocal.
    let two = g.constant(2.0);
    let fgp = g.mul(&[f, gg]);
    let fg = bind(g, fgp);
    let f2 = g.mul(&[p.tau2, f, f]);
    let g2 = g.mul(&[p.tau1, gg, gg]);
    let x = g.add(&[f2, g2]);
    let x = g.neg(x);
    let nn = bind(g, x);
    // `2 F G cc` as `c1h (2 F G d1 d2 c2) - q (2 F G d1 d2)` and `S12 N` as `n1 (n2 N)`: the
    // factors known before `exp_m1` returns grouped first, so the chain from its result to the
    // reciprocal is five operations, not nine (the same rounding class: one product reordered).
    let x = g.mul(&[two, fg, dd]);
    let pre = bind(g, x);
    let x = g.mul(&[pre, c2]);
    let pc2 = bind(g, x);
    let x = g.mul(&[ch, pc2]);
    let y = g.mul(&[q, pre]);
    let a = g.sub(x, y);
    let x = g.mul(&[n2, nn]);
    let n2n = bind(g, x);
    let b = g.mul(&[n1, n2n]);
    let den = g.add(&[a, b]);
    let rd = g.pow(den, -1);
    let rd = bind(g, rd);
    let x = g.sub(f, gg);
    let dfg = bind(g, x);
    // The four scale factors `ej (F - G)^a (F G)^b / l^n`, known before the calls; the
    // reciprocal is the last factor of every entry (one product after the division).
    let li = |g: &mut Graph, n: i32| g.pow(l, -n);
    let l3 = li(g, 3);
    let l2 = li(g, 2);
    let l1 = li(g, 1);
    let x = g.mul(&[fg, dfg, ej, l3]);
    let sc3 = bind(g, x);
    let x = g.mul(&[fg, ej, l2]);
    let sc2 = bind(g, x);
    let x = g.mul(&[fg, dfg, ej, l2]);
    let sc2d = bind(g, x);
    let x = g.mul(&[dfg, ej, l1]);
    let sc1 = bind(g, x);
    // The six distinct entries.
    let m = |g: &mut Graph, a: Id, b: Id| g.mul(&[a, b]);
    let entry = |g: &mut Graph, sc: Id, inner: Id| {
        let x = g.mul(&[sc, inner]);
        let x = bind(g, x);
        g.mul(&[x, rd])
    };
    let t_a = m(g, gs2, ch);
    let t_b = m(g, fs1, c2);
    let i00 = g.sub(t_a, t_b);
    let k00 = entry(g, sc3, i00);
    let fpg = g.add(&[f, gg]);
    let t_a = m(g, fpg, cc);
    let f1 = g.mul(&[p.tau2, f]);
    let g1 = g.mul(&[p.tau1, gg]);
    let x = g.add(&[f1, g1]);
    let t12 = bind(g, x);
    let t_b = m(g, s12, t12);
    let i01 = g.sub(t_b, t_a);
    let k01 = entry(g, sc2, i01);
    let t_a = m(g, gs2, q);
    let i02 = g.sub(fs1, t_a);
    let k02 = entry(g, sc3, i02);
    let t_a = m(g, q, c2);
    let i03 = g.sub(t_a, ch);
    let i03 = bind(g, i03);
    let i03 = m(g, i03, dd);
    let k03 = entry(g, sc2d, i03);
    let t_a = m(g, gt1s1, c2);
    let t_b = m(g, ft2s2, ch);
    let i11 = g.sub(t_a, t_b);
    let k11 = entry(g, sc1, i11);
    let t_a = m(g, ft2s2, q);
    let i13 = g.sub(t_a, gt1s1);
    let k13 = entry(g, sc1, i13);
    let (mk01, mk03) = (g.neg(k01), g.neg(k03));
    vec![
        vec![k00, k01, k02, k03],
        vec![k01, k11, mk03, k13],
        vec![k02, mk03, k00, mk01],
        vec![k03, k13, mk01, k11],
    ]
}

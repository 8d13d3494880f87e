//! Exponential scaling (docs/theory.md section 7, trap 3).
//!
//! `cosh mu1` and `sinh mu1` overflow near `mu1 = 710` and swamp the bounded terms long
//! before. In the entire-function form every hyperbolic factor is `C1` or `S1`; this pass
//! writes `C1 = E c1h`, `S1 = E s1h` with `E = exp(mu1)` and the bounded scaled functions
//! `c1h = (1 + exp(-2 mu1))/2`, `s1h = (1 - exp(-2 mu1))/(2 mu1)`, carries every
//! subexpression as `E^d x`, and in a sum multiplies the terms of lower degree by
//! `q^(dmax - d)`, `q = exp(-mu1)`. A quotient of equal degrees (every entry `N/D` of Eq. 17)
//! then has no `E` left: nothing can overflow and no large term cancels.

use crate::ir::{Graph, Id, Node};
use std::collections::HashMap;

/// The scaled symbols.
pub const C1_SCALED: &str = "c1h";
pub const S1_SCALED: &str = "s1h";
pub const Q: &str = "q";

/// Rewrites `root`, in the symbols `c1`, `s1` (the hyperbolic functions of `mu1`), into the
/// scaled symbols; returns the power `d` of `exp(mu1)` that was factored out and the rest.
pub fn scale(g: &mut Graph, root: Id, c1: &str, s1: &str) -> (i32, Id) {
    scale_as(g, root, c1, s1, C1_SCALED, S1_SCALED, Q)
}

/// [`scale`] with the names of the scaled symbols given: the complex kernels scale the
/// functions of the second root too, by `exp(-nu2)`, into their own symbols.
pub fn scale_as(
    g: &mut Graph,
    root: Id,
    c1: &str,
    s1: &str,
    c_scaled: &str,
    s_scaled: &str,
    q: &str,
) -> (i32, Id) {
    let mut memo = HashMap::new();
    let names = Names {
        c1,
        s1,
        c_scaled,
        s_scaled,
        q,
    };
    walk(g, root, &names, &mut memo)
}

struct Names<'a> {
    c1: &'a str,
    s1: &'a str,
    c_scaled: &'a str,
    s_scaled: &'a str,
    q: &'a str,
}

fn walk(g: &mut Graph, id: Id, n: &Names, memo: &mut HashMap<Id, (i32, Id)>) -> (i32, Id) {
    if let Some(&r) = memo.get(&id) {
        return r;
    }
    let r = match g.node(id).clone() {
        Node::Sym(s) if s == n.c1 => (1, g.sym(n.c_scaled)),
        Node::Sym(s) if s == n.s1 => (1, g.sym(n.s_scaled)),
        Node::Sym(_) | Node::Const(_) => (0, id),
        Node::Mul(fs) => {
            let mut d = 0;
            let mut xs = Vec::new();
            for f in fs {
                let (fd, fx) = walk(g, f, n, memo);
                d += fd;
                xs.push(fx);
            }
            (d, g.mul(&xs))
        }
        Node::Pow(b, e) => {
            let (d, x) = walk(g, b, n, memo);
            (d * e, g.pow(x, e))
        }
        Node::Add(ts) => {
            let parts: Vec<(i32, Id)> = ts.iter().map(|&t| walk(g, t, n, memo)).collect();
            let dmax = parts.iter().map(|p| p.0).max().unwrap_or(0);
            let q = g.sym(n.q);
            let terms: Vec<Id> = parts
                .into_iter()
                .map(|(d, x)| {
                    let qp = g.pow(q, dmax - d);
                    g.mul(&[x, qp])
                })
                .collect();
            (dmax, g.add(&terms))
        }
        Node::Call(f, x) => {
            let (d, x) = walk(g, x, n, memo);
            assert_eq!(d, 0, "hyperbolic functions inside a call cannot be scaled");
            (0, g.call(f, x))
        }
        Node::SelectGe(..) | Node::CopySign(..) => (0, id),
    };
    memo.insert(id, r);
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_quotient_equals_the_unscaled_one_and_stays_finite() {
        let mut g = Graph::new();
        let (c1, s1, x) = (g.sym("c1"), g.sym("s1"), g.sym("x"));
        // (c1 x - 1) / (s1 + x): both of degree one.
        let one = g.constant(1.0);
        let c1x = g.mul(&[c1, x]);
        let m1 = g.neg(one);
        let num = g.add(&[c1x, m1]);
        let den = g.add(&[s1, x]);
        let ratio = g.div(num, den);
        let (d, scaled) = scale(&mut g, ratio, "c1", "s1");
        assert_eq!(d, 0);
        for mu in [0.3f64, 5.0, 40.0] {
            let plain: HashMap<String, f64> =
                [("c1", mu.cosh()), ("s1", mu.sinh() / mu), ("x", 0.7)]
                    .iter()
                    .map(|(k, v)| (k.to_string(), *v))
                    .collect();
            let e2 = (-2.0 * mu).exp();
            let sc: HashMap<String, f64> = [
                (C1_SCALED, (1.0 + e2) / 2.0),
                (S1_SCALED, (1.0 - e2) / (2.0 * mu)),
                (Q, (-mu).exp()),
                ("x", 0.7),
            ]
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect();
            let a = g.eval(ratio, &plain).unwrap();
            let b = g.eval(scaled, &sc).unwrap();
            assert!((a - b).abs() <= 1e-13 * a.abs(), "{mu}: {a} {b}");
        }
        // Far beyond the overflow of cosh: still finite.
        let mu = 1000.0f64;
        let sc: HashMap<String, f64> = [
            (C1_SCALED, 0.5),
            (S1_SCALED, 0.5 / mu),
            (Q, (-mu).exp()),
            ("x", 0.7),
        ]
        .iter()
        .map(|(k, v)| (k.to_string(), *v))
        .collect();
        assert!(g.eval(scaled, &sc).unwrap().is_finite());
    }
}

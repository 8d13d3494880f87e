//! Synchronous-whirl invariants as polynomials in `omega^2` with element-constant coefficients.
//!
//! In the synchronous kernels (`lambda = +-omega`) every invariant is a polynomial in the one
//! speed `omega`; written as the formulas read (`0.25 l^4 (omega^2 rho_a c + omega^2 rho_j/EJ)^2
//! + ...`) the chain from `omega` to `V`, `W` and `V^2 + W` is six to eight dependent
//! operations, because the compiler may not reassociate. Collected by powers of the speed
//! (`disc = omega^2 (A + omega^2 B)`, `A`, `B` bound to their own `let` and computed from the
//! section constants alone, in parallel with `omega^2`) it is three: that is latency taken off
//! the start of the kernel's dependency chain (sqrt -> division -> sqrt -> `exp_m1`).
//!
//! A product of sums is expanded only where both factors depend on the speed; a power of a
//! single-term polynomial stays a power of its coefficient (`(a - 3 b)^2`, not
//! `a^2 - 6 a b + 9 b^2`, which would cancel), so the coefficients are the formula's own
//! element-constant subexpressions, grouped.

use crate::ir::{Func, Graph, Id, Node};

/// The terms `(degree, coefficient)` of `id` as a polynomial in the symbol `x`, degrees
/// ascending and distinct; `None` where `x` occurs other than in sums, products and
/// non-negative integer powers.
fn terms(g: &mut Graph, id: Id, x: &str) -> Option<Vec<(i32, Id)>> {
    if !g.depends_on(id, x) {
        return Some(vec![(0, id)]);
    }
    match g.node(id).clone() {
        Node::Sym(_) => {
            let one = g.constant(1.0);
            Some(vec![(1, one)])
        }
        Node::Add(ts) => {
            let mut out = Vec::new();
            for t in ts {
                let p = terms(g, t, x)?;
                out = merge(g, out, p);
            }
            Some(out)
        }
        Node::Mul(fs) => {
            let one = g.constant(1.0);
            let mut out = vec![(0, one)];
            for f in fs {
                let p = terms(g, f, x)?;
                out = product(g, &out, &p);
            }
            Some(out)
        }
        Node::Pow(b, e) if e > 0 => {
            let p = terms(g, b, x)?;
            if let [(d, c)] = p[..] {
                let c = g.pow(c, e);
                return Some(vec![(d * e, c)]);
            }
            let one = g.constant(1.0);
            let mut out = vec![(0, one)];
            for _ in 0..e {
                out = product(g, &out, &p);
            }
            Some(out)
        }
        _ => None,
    }
}

/// The sum of two polynomials (like degrees' coefficients added).
fn merge(g: &mut Graph, a: Vec<(i32, Id)>, b: Vec<(i32, Id)>) -> Vec<(i32, Id)> {
    let mut out = a;
    for (d, c) in b {
        match out.iter_mut().find(|t| t.0 == d) {
            Some(t) => t.1 = g.add(&[t.1, c]),
            None => out.push((d, c)),
        }
    }
    out.sort_by_key(|t| t.0);
    out
}

/// The product of two polynomials.
fn product(g: &mut Graph, a: &[(i32, Id)], b: &[(i32, Id)]) -> Vec<(i32, Id)> {
    let mut out = Vec::new();
    for &(da, ca) in a {
        for &(db, cb) in b {
            let c = g.mul(&[ca, cb]);
            out = merge(g, out, vec![(da + db, c)]);
        }
    }
    out
}

/// A coefficient bound to its own `let` where it is a compound expression (so a product with
/// the speed is not flattened into it).
fn bound(g: &mut Graph, c: Id) -> Id {
    let simple = match g.node(c) {
        Node::Const(_) | Node::Sym(_) => true,
        Node::Mul(fs) => fs.len() == 2 && g.const_value(fs[0]).is_some(),
        _ => false,
    };
    if simple {
        c
    } else {
        g.call(Func::Bind, c)
    }
}

/// `id` rewritten by Horner's rule in `x^2` (`x` the symbol named `x`) with bound
/// element-constant coefficients, if it is a polynomial in `x^2`; otherwise `id` unchanged.
pub fn in_speed_squared(g: &mut Graph, id: Id, x: &str) -> Id {
    let Some(p) = terms(g, id, x) else {
        return id;
    };
    let p: Vec<(i32, Id)> = p
        .into_iter()
        .filter(|&(_, c)| g.const_value(c) != Some(0.0))
        .collect();
    if p.is_empty() || p.iter().any(|&(d, _)| d % 2 != 0) || p.iter().all(|&(d, _)| d == 0) {
        return id;
    }
    let xs = g.sym(x);
    let t = g.pow(xs, 2);
    // Innermost (highest degree) first: h = c_k + t^(d_k - d_{k-1}) h ...
    let mut it = p.iter().rev();
    let &(mut deg, c) = it.next().expect("non-empty");
    let mut h = bound(g, c);
    for &(d, c) in it {
        let gap = g.pow(t, (deg - d) / 2);
        let th = g.mul(&[gap, h]);
        let c = bound(g, c);
        h = g.add(&[c, th]);
        h = g.call(Func::Bind, h);
        deg = d;
    }
    if deg == 0 {
        return h;
    }
    let lead = g.pow(t, deg / 2);
    g.mul(&[lead, h])
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// The rewrite is the same function (evaluated at a few points) and has the Horner shape.
    #[test]
    fn polynomials_in_the_speed_are_collected_and_equal() {
        let mut g = Graph::new();
        let (w, a, b, c) = (g.sym("omega"), g.sym("a"), g.sym("b"), g.sym("c"));
        let w2 = g.pow(w, 2);
        // 0.25 c (w^2 a - 3 w^2 b)^2 + w^2 a c (1 + w^2 b)
        let x = g.mul(&[w2, a]);
        let y = g.mul(&[w2, b]);
        let m3 = g.constant(-3.0);
        let y3 = g.mul(&[m3, y]);
        let s = g.add(&[x, y3]);
        let s2 = g.pow(s, 2);
        let quarter = g.constant(0.25);
        let q = g.mul(&[quarter, c, s2]);
        let one = g.constant(1.0);
        let yb = g.add(&[one, y]);
        let r = g.mul(&[w2, a, c, yb]);
        let e = g.add(&[q, r]);
        let h = in_speed_squared(&mut g, e, "omega");
        assert_ne!(h, e);
        // omega^2 * Bind(...): one product with the speed at the top.
        match g.node(h) {
            Node::Mul(fs) => assert_eq!(fs.len(), 2),
            n => panic!("not a product: {n:?}"),
        }
        for (wv, av, bv, cv) in [(3.0, 0.7, 0.2, 1.5), (1e3, 2e-3, 7e-4, 4.0)] {
            let env: HashMap<String, f64> = [("omega", wv), ("a", av), ("b", bv), ("c", cv)]
                .into_iter()
                .map(|(k, v)| (k.to_string(), v))
                .collect();
            let (x0, x1) = (g.eval(e, &env).unwrap(), g.eval(h, &env).unwrap());
            assert!((x0 - x1).abs() <= 1e-14 * x0.abs(), "{x0} {x1}");
        }
        // Odd powers and non-polynomial dependence are left alone.
        let odd = g.mul(&[w, a]);
        assert_eq!(in_speed_squared(&mut g, odd, "omega"), odd);
        let sq = g.call(Func::Sqrt, w);
        assert_eq!(in_speed_squared(&mut g, sq, "omega"), sq);
    }
}

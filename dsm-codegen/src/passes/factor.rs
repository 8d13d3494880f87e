//! Common factors out of sums.
//!
//! The formulas are written term by term, so sums such as
//! `2 l^-2 F G c + s (-l^-2 tau2 F^2 - l^-2 tau1 G^2)` carry the same power in every term.
//! Taking it out (`l^-2 (2 F G c + s (..))`) lets the product flattening of the IR cancel the
//! powers against the factors around the sum (`1/l^3 ... l^2 ... 1/l`), which removes
//! multiplications from every entry of the element matrix. The rewrite is exact algebra: no
//! term is expanded, so no cancellation is introduced; only the rounding of the products moves.

use crate::ir::{Graph, Id, Node};
use std::collections::HashMap;

/// The factors `base^exp` of a term (its constant coefficient left out).
fn factors(g: &Graph, t: Id) -> Vec<(Id, i32)> {
    match g.node(t) {
        Node::Const(_) => vec![],
        Node::Mul(fs) => fs
            .iter()
            .filter(|&&f| g.const_value(f).is_none())
            .map(|&f| match g.node(f) {
                Node::Pow(b, e) => (*b, *e),
                _ => (f, 1),
            })
            .collect(),
        Node::Pow(b, e) => vec![(*b, *e)],
        _ => vec![(t, 1)],
    }
}

/// The factors shared by all `terms`, each with the power of least magnitude among the terms
/// (only where all powers have one sign).
fn common(g: &Graph, terms: &[Id]) -> Vec<(Id, i32)> {
    let Some((&first, rest)) = terms.split_first() else {
        return vec![];
    };
    let mut out = factors(g, first);
    for &t in rest {
        let ft = factors(g, t);
        out.retain_mut(|(b, e)| match ft.iter().find(|(bb, _)| bb == b) {
            Some(&(_, et)) if et.signum() == e.signum() => {
                if et.abs() < e.abs() {
                    *e = et;
                }
                true
            }
            _ => false,
        });
        if out.is_empty() {
            break;
        }
    }
    out
}

/// `id` rebuilt with the common factors of every sum below it taken out.
pub fn factor(g: &mut Graph, id: Id, memo: &mut HashMap<Id, Id>) -> Id {
    if let Some(&r) = memo.get(&id) {
        return r;
    }
    let node = g.node(id).clone();
    let out = match node {
        Node::Const(_) | Node::Sym(_) => id,
        Node::Add(ts) => {
            let ts: Vec<Id> = ts.iter().map(|&t| factor(g, t, memo)).collect();
            let c = common(g, &ts);
            if c.is_empty() {
                g.add(&ts)
            } else {
                let inv: Vec<Id> = c.iter().map(|&(b, e)| g.pow(b, -e)).collect();
                let reduced: Vec<Id> = ts
                    .iter()
                    .map(|&t| {
                        let mut fs = inv.clone();
                        fs.push(t);
                        g.mul(&fs)
                    })
                    .collect();
                let sum = g.add(&reduced);
                let mut fs: Vec<Id> = c.iter().map(|&(b, e)| g.pow(b, e)).collect();
                fs.push(sum);
                g.mul(&fs)
            }
        }
        Node::Mul(fs) => {
            let fs: Vec<Id> = fs.iter().map(|&f| factor(g, f, memo)).collect();
            g.mul(&fs)
        }
        Node::Pow(b, e) => {
            let b = factor(g, b, memo);
            g.pow(b, e)
        }
        Node::Call(f, x) => {
            let x = factor(g, x, memo);
            g.call(f, x)
        }
        Node::SelectGe(a, b, t, o) => {
            let (a, b) = (factor(g, a, memo), factor(g, b, memo));
            let (t, o) = (factor(g, t, memo), factor(g, o, memo));
            g.select_ge(a, b, t, o)
        }
        Node::CopySign(x, s) => {
            let (x, s) = (factor(g, x, memo), factor(g, s, memo));
            g.copysign(x, s)
        }
    };
    memo.insert(id, out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn common_powers_leave_the_sum_and_cancel_outside() {
        let mut g = Graph::new();
        let (l, a, b) = (g.sym("l"), g.sym("a"), g.sym("b"));
        let il2 = g.pow(l, -2);
        let two = g.constant(2.0);
        let t1 = g.mul(&[two, il2, a]);
        let t2 = g.mul(&[il2, b, b]);
        let s = g.add(&[t1, t2]);
        let l2 = g.pow(l, 2);
        let e = g.mul(&[l2, s]);
        let mut memo = HashMap::new();
        let f = factor(&mut g, e, &mut memo);
        // l^2 * l^-2 (2a + b^2) = 2a + b^2: no power of l is left.
        assert!(!g.depends_on(f, "l"));
        let env: HashMap<String, f64> = [("l", 0.3), ("a", 1.7), ("b", -0.4)]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect();
        let (x, y) = (g.eval(e, &env).unwrap(), g.eval(f, &env).unwrap());
        assert!((x - y).abs() <= 1e-15 * x.abs());
    }

    #[test]
    fn factors_of_opposite_sign_stay() {
        let mut g = Graph::new();
        let (l, a) = (g.sym("l"), g.sym("a"));
        let il = g.pow(l, -1);
        let t1 = g.mul(&[l, a]);
        let s = g.add(&[t1, il]);
        let mut memo = HashMap::new();
        assert_eq!(factor(&mut g, s, &mut memo), s);
    }
}

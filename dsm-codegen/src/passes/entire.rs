//! Entire-function form (docs/theory.md section 7, trap 2).
//!
//! Eq. 17 is written in `mu1, mu2` with `f = (mu1 + sigma/mu1)/l`, which is infinite at
//! `mu1 = 0` (W -> 0) although every entry is finite there. This pass rewrites the entries in
//! the entire functions of `tau1 = mu1^2` and `tau2 = -mu2^2`:
//!
//! `cosh mu1 = C1`, `sinh mu1 = mu1 S1`, `cos mu2 = C2`, `sin mu2 = mu2 S2` with
//! `C(t) = cosh sqrt t`, `S(t) = sinh sqrt t / sqrt t`,
//!
//! and cancels every power of `mu1`, `mu2` exactly: each subexpression is carried as
//! `mu1^a mu2^b x` with `x` free of `mu`; sums pull out the lowest common power, and the
//! even remainders become powers of `tau1` and `-tau2`. The structure of the paper's formula
//! (its factorisation, hence its rounding behaviour) is kept; nothing is expanded.
//! The result holds for `W < 0` too (`tau1 < 0`, `C1 = cos m1`, `S1 = sin m1 / m1`), which is
//! how one kernel family covers both signs of `W`.

use crate::ir::{Func, Graph, Id, Node};
use std::collections::HashMap;

/// Names of the symbols of the entire-function form.
pub const TAU1: &str = "tau1";
pub const TAU2: &str = "tau2";
pub const C1: &str = "c1";
pub const S1: &str = "s1";
pub const C2: &str = "c2";
pub const S2: &str = "s2";

/// Why an expression has no entire-function form.
#[derive(Debug, thiserror::Error)]
pub enum EntireError {
    #[error("odd power of {0} left after cancellation: the formula is not even in it")]
    OddPower(&'static str),
    #[error("`{0}` of an argument other than mu1 or mu2")]
    UnsupportedCall(&'static str),
    #[error("a power of mu1 or mu2 remains in the result (mu1^{0} mu2^{1})")]
    Remaining(i32, i32),
}

/// The two root symbols of a formula: their names and whether their square is `+tau` or
/// `-tau` (`mu1^2 = tau1`, `mu2^2 = -tau2`; in the W < 0 form `m1^2 = -tau1`).
#[derive(Debug, Clone, Copy)]
pub struct Roots<'a> {
    pub first: &'a str,
    pub first_square_is_tau: bool,
    pub second: &'a str,
}

impl Roots<'static> {
    /// `mu1`, `mu2` of Eq. 14.
    pub const FORWARD: Roots<'static> = Roots {
        first: "mu1",
        first_square_is_tau: true,
        second: "mu2",
    };
    /// `m1 = -i mu1`, `mu2` of the W < 0 form.
    pub const W_NEGATIVE: Roots<'static> = Roots {
        first: "m1",
        first_square_is_tau: false,
        second: "mu2",
    };
}

/// Rewrites `root` (in the two roots and calls of them) into the entire-function form.
pub fn rewrite(g: &mut Graph, root: Id, roots: Roots) -> Result<Id, EntireError> {
    let mut memo = HashMap::new();
    let (a, b, x) = walk(g, root, roots, &mut memo)?;
    if a != 0 || b != 0 {
        return Err(EntireError::Remaining(a, b));
    }
    Ok(x)
}

/// Like [`rewrite`], but returns the leftover power `mu1^a mu2^b` with the rest.
pub fn rewrite_with_powers(
    g: &mut Graph,
    root: Id,
    roots: Roots,
) -> Result<(i32, i32, Id), EntireError> {
    let mut memo = HashMap::new();
    walk(g, root, roots, &mut memo)
}

type Form = (i32, i32, Id);

fn walk(
    g: &mut Graph,
    id: Id,
    roots: Roots,
    memo: &mut HashMap<Id, Form>,
) -> Result<Form, EntireError> {
    let (mu1, mu2) = (roots.first, roots.second);
    if let Some(&f) = memo.get(&id) {
        return Ok(f);
    }
    let one = g.constant(1.0);
    let form = match g.node(id).clone() {
        Node::Sym(s) if s == mu1 => (1, 0, one),
        Node::Sym(s) if s == mu2 => (0, 1, one),
        Node::Sym(_) | Node::Const(_) => (0, 0, id),
        Node::Call(f, x) => {
            let arg = match g.node(x) {
                Node::Sym(s) if s == mu1 => 1,
                Node::Sym(s) if s == mu2 => 2,
                _ => 0,
            };
            match (f, arg) {
                (Func::Cosh, 1) => (0, 0, g.sym(C1)),
                (Func::Sinh, 1) => (1, 0, g.sym(S1)),
                (Func::Cos, 2) => (0, 0, g.sym(C2)),
                (Func::Sin, 2) => (0, 1, g.sym(S2)),
                // In the W < 0 form mu1 = i m1: cos m1 = C1, sin m1 = m1 S1 with tau1 = -m1^2.
                (Func::Cos, 1) => (0, 0, g.sym(C1)),
                (Func::Sin, 1) => (1, 0, g.sym(S1)),
                _ => return Err(EntireError::UnsupportedCall(f.name())),
            }
        }
        Node::Mul(fs) => {
            let (mut a, mut b, mut xs) = (0, 0, Vec::new());
            for f in fs {
                let (fa, fb, fx) = walk(g, f, roots, memo)?;
                a += fa;
                b += fb;
                xs.push(fx);
            }
            (a, b, g.mul(&xs))
        }
        Node::Pow(base, e) => {
            let (a, b, x) = walk(g, base, roots, memo)?;
            (a * e, b * e, g.pow(x, e))
        }
        Node::Add(ts) => {
            let forms: Vec<Form> = ts
                .iter()
                .map(|&t| walk(g, t, roots, memo))
                .collect::<Result<_, _>>()?;
            let amin = forms.iter().map(|f| f.0).min().unwrap_or(0);
            let bmin = forms.iter().map(|f| f.1).min().unwrap_or(0);
            let mut terms = Vec::new();
            for (a, b, x) in forms {
                let (da, db) = (a - amin, b - bmin);
                if da % 2 != 0 {
                    return Err(EntireError::OddPower("mu1"));
                }
                if db % 2 != 0 {
                    return Err(EntireError::OddPower("mu2"));
                }
                // mu1^2 = tau1 (m1^2 = -tau1), mu2^2 = -tau2.
                let t1 = g.sym(TAU1);
                let t1 = if roots.first_square_is_tau {
                    t1
                } else {
                    g.neg(t1)
                };
                let t2 = g.sym(TAU2);
                let mt2 = g.neg(t2);
                let p1 = g.pow(t1, da / 2);
                let p2 = g.pow(mt2, db / 2);
                terms.push(g.mul(&[x, p1, p2]));
            }
            (amin, bmin, g.add(&terms))
        }
        Node::SelectGe(..) | Node::CopySign(..) => {
            return Err(EntireError::UnsupportedCall("select"))
        }
    };
    memo.insert(id, form);
    Ok(form)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::{FormulaSource, Value};

    fn env(pairs: &[(&str, f64)]) -> HashMap<String, f64> {
        pairs.iter().map(|(k, v)| (k.to_string(), *v)).collect()
    }

    /// The rewritten entries equal the paper's at a point with W > 0 and with W < 0.
    #[test]
    fn entire_form_equals_the_paper_form_for_both_signs_of_w() {
        let src = FormulaSource::load().unwrap();
        for negative in [false, true] {
            let mut g = Graph::new();
            let set = if negative {
                src.set("forward_element_w_negative")
            } else {
                src.set("forward_element")
            }
            .unwrap();
            let first = if negative { "m1" } else { "mu1" };
            let inputs: HashMap<String, Value> = [first, "mu2", "sigma", "l", "ej"]
                .iter()
                .map(|n| (n.to_string(), Value::Scalar(g.sym(n))))
                .collect();
            let out = set.evaluate(&mut g, &inputs).unwrap();
            let (m1v, mu2v, sigma, l, ej) = (0.7f64, 1.9f64, 0.3, 0.4, 2.0);
            let tau1 = if negative { -m1v * m1v } else { m1v * m1v };
            let (c1, s1) = if negative {
                (m1v.cos(), m1v.sin() / m1v)
            } else {
                (m1v.cosh(), m1v.sinh() / m1v)
            };
            let point = env(&[
                (first, m1v),
                ("mu2", mu2v),
                ("sigma", sigma),
                ("l", l),
                ("ej", ej),
            ]);
            let tau_point = env(&[
                (TAU1, tau1),
                (TAU2, -mu2v * mu2v),
                (C1, c1),
                (S1, s1),
                (C2, mu2v.cos()),
                (S2, mu2v.sin() / mu2v),
                ("sigma", sigma),
                ("l", l),
                ("ej", ej),
            ]);
            for k in ["k11", "k22", "k13", "k24", "k12", "k23"] {
                let id = out[k].scalar().unwrap();
                let paper = g.eval(id, &point).unwrap();
                let roots = if negative {
                    Roots::W_NEGATIVE
                } else {
                    Roots::FORWARD
                };
                let e = rewrite(&mut g, id, roots).unwrap();
                let entire = g.eval(e, &tau_point).unwrap();
                assert!(
                    (paper - entire).abs() <= 1e-12 * paper.abs(),
                    "{k} {negative}: {paper} vs {entire}"
                );
                assert!(!g.depends_on(e, first) && !g.depends_on(e, "mu2"));
            }
        }
    }
}

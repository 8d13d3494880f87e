//! Element-constant prologue: the subexpressions of a kernel that depend only on the section
//! constants (`l`, `EJ`, `rho A`, `rho J`, `1/(kappa G A)`) are computed once per element
//! (`prologue_<theory>(s)`, stored with the element) instead of at every speed point.
//!
//! The rewrite takes every maximal element-constant subexpression out of the per-point body:
//! whole nodes (`l^3`, `1/EJ`, `l^4/EJ`), and the element-constant factors of a product or
//! terms of a sum grouped into one (`l^2 sh1 r/EJ` -> `pe7 sh1 r` with `pe7 = l^2/EJ`). Grouping
//! reassociates products, so it changes rounding; a theory where that must not happen (the
//! shear-rigid ones, see `plan::transfer::stiffness_set`) gets the identity rewrite and a prologue of the
//! section constants themselves, so its kernels keep their arithmetic bit for bit.

use crate::ir::{Graph, Id, Node};
use proc_macro2::TokenStream;
use quote::quote;
use std::collections::HashMap;

/// The section-constant symbols, in their prologue slots `0..5` (`c` is `shear_c` under its
/// name in the element formulas).
pub const SECTION_SYMBOLS: [&str; 5] = ["l", "ej", "rho_a", "rho_j", "shear_c"];

/// Whether `name` is a section constant (or `c`, the same as `shear_c`).
fn is_section_symbol(name: &str) -> bool {
    name == "c" || SECTION_SYMBOLS.contains(&name)
}

/// The prologue of one theory: the element constants its prepared kernels read.
#[derive(Debug)]
pub struct Prologue {
    /// Whether composite constants are taken out (false: identity rewrite).
    hoist: bool,
    /// The element-constant nodes, by slot (the section constants first).
    consts: Vec<Id>,
    slot: HashMap<Id, usize>,
    element: HashMap<Id, bool>,
    memo: HashMap<Id, Id>,
}

impl Prologue {
    pub fn new(g: &mut Graph, hoist: bool) -> Self {
        let consts: Vec<Id> = SECTION_SYMBOLS.iter().map(|s| g.sym(s)).collect();
        let slot = consts.iter().enumerate().map(|(i, &id)| (id, i)).collect();
        Prologue {
            hoist,
            consts,
            slot,
            element: HashMap::new(),
            memo: HashMap::new(),
        }
    }

    /// The element-constant nodes, by slot.
    pub fn constants(&self) -> &[Id] {
        &self.consts
    }

    /// The name of the symbol that stands for slot `k` in a rewritten body.
    fn slot_name(k: usize) -> String {
        format!("pe{k}")
    }

    /// How a prepared kernel reads every prologue symbol from `e: &ElementPrologue`.
    pub fn reads(&self) -> Vec<(String, TokenStream)> {
        let mut out = Vec::new();
        for k in 0..self.consts.len() {
            let i = proc_macro2::Literal::usize_unsuffixed(k);
            let name = match SECTION_SYMBOLS.get(k) {
                Some(s) => s.to_string(),
                None => Self::slot_name(k),
            };
            out.push((name, quote!(e[#i])));
        }
        out.push(("c".to_string(), quote!(e[4])));
        out
    }

    /// Whether `id` depends on the section constants and numbers only.
    fn is_element(&mut self, g: &Graph, id: Id) -> bool {
        if let Some(&b) = self.element.get(&id) {
            return b;
        }
        let b = match g.node(id) {
            Node::Const(_) => true,
            Node::Sym(s) => is_section_symbol(s),
            _ => g.children(id).into_iter().all(|c| self.is_element(g, c)),
        };
        self.element.insert(id, b);
        b
    }

    /// The prologue symbol standing for the element constant `id` (a new slot if needed);
    /// numbers and section symbols stand for themselves.
    fn constant(&mut self, g: &mut Graph, id: Id) -> Id {
        match g.node(id) {
            Node::Const(_) => return id,
            Node::Sym(s) if is_section_symbol(s) => return id,
            _ => {}
        }
        let k = match self.slot.get(&id) {
            Some(&k) => k,
            None => {
                self.consts.push(id);
                self.slot.insert(id, self.consts.len() - 1);
                self.consts.len() - 1
            }
        };
        g.sym(&Self::slot_name(k))
    }

    /// `id` with its element-constant subexpressions replaced by prologue symbols.
    pub fn rewrite(&mut self, g: &mut Graph, id: Id) -> Id {
        if !self.hoist {
            return id;
        }
        if let Some(&r) = self.memo.get(&id) {
            return r;
        }
        let r = if self.is_element(g, id) {
            self.constant(g, id)
        } else {
            match g.node(id).clone() {
                Node::Const(_) | Node::Sym(_) => id,
                Node::Mul(fs) => {
                    let (elem, rest): (Vec<Id>, Vec<Id>) =
                        fs.iter().partition(|&&f| self.is_element(g, f));
                    let mut parts: Vec<Id> = rest.iter().map(|&f| self.rewrite(g, f)).collect();
                    if !elem.is_empty() {
                        let p = g.mul(&elem);
                        parts.push(self.constant(g, p));
                    }
                    g.mul(&parts)
                }
                Node::Add(ts) => {
                    let (elem, rest): (Vec<Id>, Vec<Id>) =
                        ts.iter().partition(|&&t| self.is_element(g, t));
                    let mut parts: Vec<Id> = rest.iter().map(|&t| self.rewrite(g, t)).collect();
                    if !elem.is_empty() {
                        let s = g.add(&elem);
                        parts.push(self.constant(g, s));
                    }
                    g.add(&parts)
                }
                Node::Pow(b, e) => {
                    let b = self.rewrite(g, b);
                    g.pow(b, e)
                }
                Node::Call(f, x) => {
                    let x = self.rewrite(g, x);
                    g.call(f, x)
                }
                Node::SelectGe(a, b, t, o) => {
                    let (a, b) = (self.rewrite(g, a), self.rewrite(g, b));
                    let (t, o) = (self.rewrite(g, t), self.rewrite(g, o));
                    g.select_ge(a, b, t, o)
                }
                Node::CopySign(x, s) => {
                    let (x, s) = (self.rewrite(g, x), self.rewrite(g, s));
                    g.copysign(x, s)
                }
            }
        };
        self.memo.insert(id, r);
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    #[test]
    fn element_factors_are_grouped_and_evaluate_the_same() {
        let mut g = Graph::new();
        let (l, ej, r, x) = (g.sym("l"), g.sym("ej"), g.sym("r"), g.sym("x"));
        let l2 = g.pow(l, 2);
        let inv_ej = g.pow(ej, -1);
        let half = g.constant(0.5);
        let e = g.mul(&[half, l2, inv_ej, r]);
        let e = g.add(&[e, x, l]);
        let mut p = Prologue::new(&mut g, true);
        let body = p.rewrite(&mut g, e);
        assert!(!g.depends_on(body, "ej"), "1/EJ went into the prologue");
        assert_eq!(p.constants().len(), 6);
        let (lv, ejv, rv, xv) = (0.3, 2.0e4, 7.0, -1.5);
        let mut env: HashMap<String, f64> = [("l", lv), ("ej", ejv), ("r", rv), ("x", xv)]
            .into_iter()
            .map(|(n, v)| (n.to_string(), v))
            .collect();
        let k = p.constants()[5];
        env.insert("pe5".into(), g.eval(k, &env).unwrap());
        let want = 0.5 * lv * lv / ejv * rv + xv + lv;
        assert!((g.eval(body, &env).unwrap() - want).abs() <= 1e-15 * want.abs());
    }

    #[test]
    fn without_hoisting_the_body_is_unchanged() {
        let mut g = Graph::new();
        let (l, r) = (g.sym("l"), g.sym("r"));
        let l3 = g.pow(l, 3);
        let e = g.mul(&[l3, r]);
        let mut p = Prologue::new(&mut g, false);
        assert_eq!(p.rewrite(&mut g, e), e);
        assert_eq!(p.constants().len(), SECTION_SYMBOLS.len());
    }
}

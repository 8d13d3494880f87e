//! Printing IR nodes as Rust expressions with `quote`.

use crate::ir::{Graph, Id, Node};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;
use std::collections::{HashMap, HashSet};

/// Operator precedence of a printed expression, lowest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Unary,
    Atom,
}

/// Prints nodes; nodes in `names` print as their `let` name.
pub struct ExprPrinter<'a> {
    pub g: &'a Graph,
    pub names: &'a HashMap<Id, String>,
    /// The nodes whose value is a `Complex64` (empty for a real kernel): their calls print as
    /// complex functions and a real branch of a complex select is converted.
    pub complex: &'a HashSet<Id>,
    /// Real input symbols `s` with a bound reciprocal `inv_s`: their negative powers print as
    /// products of `inv_s`, so one division serves `1/l`, `1/l^2`, `1/l^3`.
    pub recip: &'a HashSet<String>,
    /// How many products of the kernel each node is a factor of: products print their most
    /// shared factors first, so that LLVM (which does not reassociate) shares their prefixes.
    pub shared: &'a HashMap<Id, usize>,
    /// When each node's value is ready ([`crate::latency::ready_times`]): the latest factor
    /// of a product prints last.
    pub ready: &'a HashMap<Id, u32>,
    /// Print real sums with a product term as `fma(a, b, c)` (a function of the generated file:
    /// one fused instruction where the target has FMA, `a * b + c` elsewhere).
    pub fused: bool,
}

/// The name of the bound reciprocal of the input symbol `s`.
pub fn recip_name(s: &str) -> String {
    format!("inv_{s}")
}

/// The nodes of `g` below `roots` that are complex: those depending on a symbol in
/// `symbols` other than through `re` or `abs`.
pub fn complex_nodes(g: &Graph, roots: &[Id], symbols: &HashSet<String>) -> HashSet<Id> {
    use crate::ir::Func;
    fn visit(g: &Graph, id: Id, symbols: &HashSet<String>, memo: &mut HashMap<Id, bool>) -> bool {
        if let Some(&c) = memo.get(&id) {
            return c;
        }
        let c = match g.node(id) {
            Node::Const(_) => false,
            Node::Sym(s) => symbols.contains(s),
            Node::Call(Func::Re | Func::Abs, x) => {
                visit(g, *x, symbols, memo);
                false
            }
            Node::SelectGe(a, b, t, o) => {
                visit(g, *a, symbols, memo);
                visit(g, *b, symbols, memo);
                let t = visit(g, *t, symbols, memo);
                let o = visit(g, *o, symbols, memo);
                t || o
            }
            _ => {
                let mut any = false;
                for ch in g.children(id) {
                    any |= visit(g, ch, symbols, memo);
                }
                any
            }
        };
        memo.insert(id, c);
        c
    }
    let mut memo = HashMap::new();
    for &r in roots {
        visit(g, r, symbols, &mut memo);
    }
    memo.into_iter()
        .filter(|&(_, c)| c)
        .map(|(id, _)| id)
        .collect()
}

pub fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

pub fn float(v: f64) -> TokenStream {
    if v.abs() == f64::MIN_POSITIVE {
        return if v < 0.0 {
            quote!(-f64::MIN_POSITIVE)
        } else {
            quote!(f64::MIN_POSITIVE)
        };
    }
    // `{:?}` is the shortest representation that round-trips (`1e-19`, `0.5`, `2.0`).
    let lit: Literal = format!("{:?}", v.abs())
        .parse()
        .unwrap_or_else(|_| Literal::f64_unsuffixed(v.abs()));
    if v < 0.0 || (v == 0.0 && v.is_sign_negative()) {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// Pushes the factors of `b^|e|`: `b`, `b b` (a product LLVM shares), or `b.powi(|e|)`.
fn push_power(target: &mut Vec<TokenStream>, b: TokenStream, e: i32) {
    match e.abs() {
        1 => target.push(b),
        2 => {
            target.push(b.clone());
            target.push(b);
        }
        n => {
            let n = Literal::i32_unsuffixed(n);
            target.push(quote!(#b.powi(#n)));
        }
    }
}

impl ExprPrinter<'_> {
    /// The expression of `id`, its own definition (not its name, even if named).
    pub fn definition(&self, id: Id) -> TokenStream {
        self.print(id, true).0
    }

    /// The expression of `id` as used inside another expression.
    pub fn expr(&self, id: Id) -> TokenStream {
        self.print(id, false).0
    }

    fn wrap(&self, id: Id, min: Prec) -> TokenStream {
        let (t, p) = self.print(id, false);
        if p < min {
            quote!((#t))
        } else {
            t
        }
    }

    fn print(&self, id: Id, defining: bool) -> (TokenStream, Prec) {
        if !defining {
            if let Some(n) = self.names.get(&id) {
                let i = ident(n);
                return (quote!(#i), Prec::Atom);
            }
        }
        match self.g.node(id) {
            Node::Const(b) => {
                let v = f64::from_bits(*b);
                (float(v), if v < 0.0 { Prec::Unary } else { Prec::Atom })
            }
            Node::Sym(s) => {
                let i = ident(s);
                (quote!(#i), Prec::Atom)
            }
            Node::Add(ts) if self.fused && !self.complex.contains(&id) => self.fused_sum(ts),
            Node::Add(ts) => self.plain_sum(ts),
            Node::Mul(fs) => self.product(fs),
            Node::Pow(b, e) if *e < 0 && self.reciprocal(*b).is_some() => {
                let inv = self.reciprocal(*b).unwrap_or_default();
                match -*e {
                    1 => (quote!(#inv), Prec::Atom),
                    2 => (quote!(#inv * #inv), Prec::Product),
                    n => {
                        let n = Literal::i32_unsuffixed(n);
                        (quote!(#inv.powi(#n)), Prec::Atom)
                    }
                }
            }
            Node::Pow(b, e) => {
                let base = self.wrap(*b, Prec::Atom);
                match *e {
                    2 => (quote!(#base * #base), Prec::Product),
                    -1 => (quote!(1.0 / #base), Prec::Product),
                    -2 => (quote!(1.0 / (#base * #base)), Prec::Product),
                    n if n > 0 => {
                        let n = Literal::i32_unsuffixed(n);
                        (quote!(#base.powi(#n)), Prec::Atom)
                    }
                    n => {
                        let n = Literal::i32_unsuffixed(-n);
                        (quote!(1.0 / #base.powi(#n)), Prec::Product)
                    }
                }
            }
            Node::Call(f, x) if self.complex.contains(x) => {
                use crate::ir::Func;
                let arg = self.wrap(*x, Prec::Atom);
                let call = match f {
                    Func::Sqrt => quote!(complex_sqrt(#arg)),
                    Func::Expm1 => quote!(complex_exp_m1(#arg)),
                    // The only complex modulus the plans take is compared with
                    // MIN_POSITIVE (sinc at 0), for which any norm does: the cheap one.
                    Func::Abs => quote!(#arg.l1_norm()),
                    Func::Re => quote!(#arg.re),
                    Func::Bind => quote!(#arg),
                    _ => {
                        let m = ident(f.name());
                        quote!(#arg.#m())
                    }
                };
                (call, Prec::Atom)
            }
            Node::Call(crate::ir::Func::Re | crate::ir::Func::Conj | crate::ir::Func::Bind, x) => {
                self.print(*x, false)
            }
            Node::Call(f, x) => {
                let x = self.wrap(*x, Prec::Atom);
                let m = ident(f.name());
                (quote!(#x.#m()), Prec::Atom)
            }
            Node::SelectGe(a, b, t, o) => {
                let convert = self.complex.contains(&id);
                let branch = |x: Id| {
                    let e = self.expr(x);
                    if convert && !self.complex.contains(&x) {
                        quote!(Complex64::from(#e))
                    } else {
                        e
                    }
                };
                let (a, b, t, o) = (self.expr(*a), self.expr(*b), branch(*t), branch(*o));
                (quote!(if #a >= #b { #t } else { #o }), Prec::Atom)
            }
            Node::CopySign(x, s) => {
                let x = self.wrap(*x, Prec::Atom);
                let s = self.expr(*s);
                (quote!(#x.copysign(#s)), Prec::Atom)
            }
        }
    }

    /// A real sum with its product terms fused: the other terms summed first (as the plain
    /// printer would), then each product `a b` folded in as `fma(a, b, acc)`, so a sum of `n`
    /// products is `n - 1` fused operations after one multiplication.
    fn fused_sum(&self, ts: &[Id]) -> (TokenStream, Prec) {
        let (mut fusable, rest): (Vec<(TokenStream, TokenStream)>, Vec<Id>) = {
            let mut f = Vec::new();
            let mut r = Vec::new();
            for &t in ts {
                match self.split_product(t) {
                    Some(ab) => f.push(ab),
                    None => r.push(t),
                }
            }
            (f, r)
        };
        // Nothing to fuse, or a lone product (the IR's sums have two terms or more; a product
        // alone is not a sum and must keep its own precedence).
        if fusable.is_empty() || (rest.is_empty() && fusable.len() == 1) {
            return self.plain_sum(ts);
        }
        let mut acc = if rest.is_empty() {
            let (a, b) = fusable.remove(0);
            quote!(#a * #b)
        } else {
            self.plain_sum(&rest).0
        };
        for (a, b) in fusable {
            acc = quote!(fma(#a, #b, #acc));
        }
        (acc, Prec::Atom)
    }

    /// The plain printing of a sum: positive terms first, then subtractions.
    fn plain_sum(&self, ts: &[Id]) -> (TokenStream, Prec) {
        let mut pos = Vec::new();
        let mut neg = Vec::new();
        for &t in ts {
            match self.negated(t) {
                Some(n) => neg.push(n),
                None => pos.push(self.wrap(t, Prec::Sum)),
            }
        }
        let mut out = TokenStream::new();
        let mut first = true;
        for p in pos {
            if first {
                out = p;
                first = false;
            } else {
                out = quote!(#out + #p);
            }
        }
        for n in neg {
            if first {
                out = quote!(-#n);
                first = false;
            } else {
                out = quote!(#out - #n);
            }
        }
        (out, Prec::Sum)
    }

    /// An unnamed real product term `t` without a divisor as its two operands `(a, b)` with
    /// `a * b` the printed product (its sign in `a`); `None` for anything else.
    fn split_product(&self, t: Id) -> Option<(TokenStream, TokenStream)> {
        if self.names.contains_key(&t) || self.complex.contains(&t) {
            return None;
        }
        let (c, fs): (f64, Vec<Id>) = match self.g.node(t) {
            Node::Mul(fs) => match self.g.const_value(fs[0]) {
                Some(c) => (c, fs[1..].to_vec()),
                None => (1.0, fs.clone()),
            },
            Node::Pow(_, 2) => (1.0, vec![t]),
            _ => return None,
        };
        let mut num = self.numerator_factors(&fs)?;
        if c.abs() != 1.0 {
            num.insert(0, float(c.abs()));
        }
        if num.len() < 2 {
            return None;
        }
        let b = num.pop()?;
        let mut a = num[0].clone();
        for n in &num[1..] {
            a = quote!(#a * #n);
        }
        if c < 0.0 {
            a = if num.len() == 1 && c.abs() != 1.0 {
                float(c)
            } else {
                quote!(-(#a))
            };
        }
        Some((a, b))
    }

    /// The printed factors of a product of `fs` in the order [`Self::product_with`] prints
    /// them, or `None` if any factor divides.
    fn numerator_factors(&self, fs: &[Id]) -> Option<Vec<TokenStream>> {
        let mut out = Vec::new();
        for f in self.print_order(fs) {
            let (base, e) = match self.g.node(f) {
                Node::Pow(b, e) if !self.names.contains_key(&f) => (*b, *e),
                _ => (f, 1),
            };
            let b = match self.reciprocal(base) {
                Some(inv) if e < 0 => inv,
                _ if e < 0 => return None,
                _ => self.wrap(base, Prec::Atom),
            };
            push_power(&mut out, b, e);
        }
        Some(out)
    }

    /// The bound reciprocal `inv_s` of `b` if `b` is such an input symbol.
    fn reciprocal(&self, b: Id) -> Option<TokenStream> {
        match self.g.node(b) {
            Node::Sym(s) if self.recip.contains(s) => {
                let i = ident(&recip_name(s));
                Some(quote!(#i))
            }
            _ => None,
        }
    }

    /// If `t` is a product with a negative constant coefficient, the printed product of its
    /// magnitude (for `a - b` instead of `a + -b`).
    fn negated(&self, t: Id) -> Option<TokenStream> {
        if self.names.contains_key(&t) {
            return None;
        }
        match self.g.node(t) {
            Node::Mul(fs) => {
                let c = self.g.const_value(fs[0])?;
                if c >= 0.0 {
                    return None;
                }
                let (p, _) = self.product_with(-c, &fs[1..]);
                Some(p)
            }
            Node::Const(b) if f64::from_bits(*b) < 0.0 => Some(float(-f64::from_bits(*b))),
            _ => None,
        }
    }

    fn product(&self, fs: &[Id]) -> (TokenStream, Prec) {
        match self.g.const_value(fs[0]) {
            Some(c) => self.product_with(c, &fs[1..]),
            None => self.product_with(1.0, fs),
        }
    }

    /// The factors of a product in print order.
    fn print_order(&self, fs: &[Id]) -> Vec<Id> {
        let mut fs = fs.to_vec();
        // Real factors before complex ones (a real product is one multiplication, a complex
        // one six), then the most shared first; but the factor ready last (the reciprocal of
        // the denominator, a transcendental) is multiplied last, so the product's chain after
        // it is one multiplication (the critical path, `dsm-codegen --latency`).
        let time = |f: &Id| self.ready.get(f).copied().unwrap_or(0);
        fs.sort_by_key(|f| {
            (
                self.complex.contains(f),
                std::cmp::Reverse(self.shared.get(f).copied().unwrap_or(0)),
                *f,
            )
        });
        // (Real products only: in a complex one the real factors stay in front.)
        let latest = fs.iter().map(time).max().unwrap_or(0);
        let unique = fs.iter().filter(|f| time(f) == latest).count() == 1;
        if unique && !fs.iter().any(|f| self.complex.contains(f)) {
            if let Some(i) = fs.iter().position(|f| time(f) == latest) {
                let f = fs.remove(i);
                fs.push(f);
            }
        }
        fs
    }

    /// `c * (factors with positive powers) / (factors with negative powers)`.
    fn product_with(&self, c: f64, fs: &[Id]) -> (TokenStream, Prec) {
        let mut num: Vec<TokenStream> = Vec::new();
        let mut den: Vec<TokenStream> = Vec::new();
        for f in self.print_order(fs) {
            let (base, e) = match self.g.node(f) {
                Node::Pow(b, e) if !self.names.contains_key(&f) => (*b, *e),
                _ => (f, 1),
            };
            let (target, b) = match self.reciprocal(base) {
                Some(inv) if e < 0 => (&mut num, inv),
                _ => (
                    if e > 0 { &mut num } else { &mut den },
                    self.wrap(base, Prec::Atom),
                ),
            };
            push_power(target, b, e);
        }
        let negative = c < 0.0;
        let mag = c.abs();
        if mag != 1.0 || num.is_empty() {
            num.insert(0, float(mag));
        }
        let mut out = num[0].clone();
        for n in &num[1..] {
            out = quote!(#out * #n);
        }
        if !den.is_empty() {
            let mut d = den[0].clone();
            for x in &den[1..] {
                d = quote!(#d * #x);
            }
            if den.len() > 1 {
                d = quote!((#d));
            }
            out = quote!(#out / #d);
        }
        if negative {
            (quote!(-(#out)), Prec::Unary)
        } else {
            (out, Prec::Product)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::Func;

    fn printed(g: &Graph, id: Id, fused: bool, complex: &HashSet<Id>) -> String {
        let none = HashMap::new();
        let p = ExprPrinter {
            g,
            names: &HashMap::new(),
            complex,
            recip: &HashSet::new(),
            shared: &none,
            ready: &HashMap::new(),
            fused,
        };
        p.definition(id).to_string().replace(' ', "")
    }

    #[test]
    fn real_sums_fuse_their_products_and_keep_signs() {
        let mut g = Graph::new();
        let (a, b, c, d) = (g.sym("a"), g.sym("b"), g.sym("c"), g.sym("d"));
        let ab = g.mul(&[a, b]);
        let half_cd = {
            let h = g.constant(-0.5);
            g.mul(&[h, c, d])
        };
        let sum = g.add(&[ab, half_cd, d]);
        let none = HashSet::new();
        let fused = printed(&g, sum, true, &none);
        // The non-product term is the addend; each product one fma, its sign in `a`.
        assert_eq!(fused.matches("fma(").count(), 2, "{fused}");
        assert!(fused.contains("-0.5") || fused.contains("-(0.5"), "{fused}");
        assert_eq!(printed(&g, sum, false, &none).matches("fma(").count(), 0);
        // A complex sum stays plain (num-complex arithmetic, no real fma).
        let complex: HashSet<Id> = [sum, ab].into_iter().collect();
        assert_eq!(printed(&g, sum, true, &complex).matches("fma(").count(), 0);
        // A quotient is not a product term.
        let q = {
            let inv = g.pow(c, -1);
            g.mul(&[a, inv])
        };
        let s2 = g.add(&[q, d]);
        assert_eq!(printed(&g, s2, true, &none).matches("fma(").count(), 0);
    }

    /// The emitter's type inference: a value is complex when it depends on a complex input
    /// other than through `re` or `abs`; a select is complex when a branch is.
    #[test]
    fn complex_values_are_inferred_through_the_graph() {
        let mut g = Graph::new();
        let (z, x) = (g.sym("z"), g.sym("x"));
        let zx = g.mul(&[z, x]);
        let re = g.call(Func::Re, zx);
        let abs = g.call(Func::Abs, z);
        let xx = g.mul(&[x, x]);
        let zero = g.constant(0.0);
        let sel = g.select_ge(re, zero, zx, xx);
        let symbols: HashSet<String> = ["z".to_string()].into_iter().collect();
        let c = complex_nodes(&g, &[re, abs, sel, xx], &symbols);
        assert!(c.contains(&z) && c.contains(&zx) && c.contains(&sel));
        assert!(!c.contains(&re) && !c.contains(&abs) && !c.contains(&xx) && !c.contains(&x));
    }
}

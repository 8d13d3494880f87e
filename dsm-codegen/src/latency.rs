//! The critical path of an emitted straight-line kernel: the latency-weighted depth of its
//! dependency graph, read from the emitted Rust (not the IR) because LLVM neither
//! reassociates sums nor products, so the printed left-to-right order is the order executed.
//!
//! The latencies are those of one x86-64 core with scalar SSE2 (Skylake class; add, multiply 4
//! cycles, divide 14, square root 18) and rough figures for the glibc calls (`sin`, `cos` 60,
//! `exp_m1` 45: measured chained from `(V, W)` the hyperbolic calls take 54-69 ns, BENCHMARKS.md).
//! The figures rank kernels and show where the chain is (how much of it follows the last
//! transcendental); they are not a timing.

use crate::ir::{Graph, Id, Node};
use std::collections::HashMap;
use syn::{BinOp, Expr, Pat, Stmt, UnOp};

/// Latency in cycles of an operation.
fn op_latency(op: &BinOp) -> u32 {
    match op {
        BinOp::Div(_) => 14,
        BinOp::Add(_) | BinOp::Sub(_) | BinOp::Mul(_) => 4,
        // Comparisons feed value selects.
        _ => 4,
    }
}

fn call_latency(method: &str) -> u32 {
    match method {
        "sqrt" => 18,
        "sin" | "cos" => 60,
        "exp_m1" | "exp" => 45,
        "sinh" | "cosh" => 60,
        "abs" => 1,
        "copysign" => 2,
        _ => 4,
    }
}

fn is_transcendental(method: &str) -> bool {
    matches!(method, "sin" | "cos" | "exp_m1" | "exp" | "sinh" | "cosh")
}

/// The critical path of one kernel, in cycles of the latency model above.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CriticalPath {
    /// From the inputs to the last output.
    pub total: u32,
    /// When the last transcendental call completes (0 without one).
    pub last_transcendental: u32,
    /// Number of operations (for the ratio to the path).
    pub operations: u32,
}

impl CriticalPath {
    /// The part of the path after the last transcendental.
    pub fn tail(&self) -> u32 {
        self.total.saturating_sub(self.last_transcendental)
    }
}

struct Walker {
    depth: HashMap<String, u32>,
    last_call: u32,
    ops: u32,
}

impl Walker {
    fn expr(&mut self, e: &Expr) -> u32 {
        match e {
            Expr::Lit(_) | Expr::Field(_) | Expr::Index(_) => 0,
            Expr::Path(p) => p
                .path
                .get_ident()
                .and_then(|i| self.depth.get(&i.to_string()).copied())
                .unwrap_or(0),
            Expr::Paren(p) => self.expr(&p.expr),
            Expr::Group(g) => self.expr(&g.expr),
            Expr::Unary(u) => {
                let d = self.expr(&u.expr);
                match u.op {
                    UnOp::Neg(_) => {
                        self.ops += 1;
                        d + 1
                    }
                    _ => d,
                }
            }
            Expr::Binary(b) => {
                let (l, r) = (self.expr(&b.left), self.expr(&b.right));
                self.ops += 1;
                l.max(r) + op_latency(&b.op)
            }
            Expr::MethodCall(m) => {
                let name = m.method.to_string();
                let mut d = self.expr(&m.receiver);
                for a in &m.args {
                    d = d.max(self.expr(a));
                }
                self.ops += 1;
                let d = if name == "powi" {
                    let n = match m.args.first() {
                        Some(Expr::Lit(l)) => quote::quote!(#l).to_string().parse().unwrap_or(2),
                        _ => 2u32,
                    };
                    d + 4 * (32 - n.max(2).leading_zeros() - 1 + u32::from(!n.is_power_of_two()))
                } else {
                    d + call_latency(&name)
                };
                if is_transcendental(&name) {
                    self.last_call = self.last_call.max(d);
                }
                d
            }
            Expr::Call(c) => c.args.iter().map(|a| self.expr(a)).max().unwrap_or(0),
            Expr::If(i) => {
                // A value select: compare, then blend the two sides.
                let c = self.expr(&i.cond);
                let t = self.block(&i.then_branch.stmts);
                let o = match &i.else_branch {
                    Some((_, e)) => self.expr(e),
                    None => 0,
                };
                self.ops += 1;
                c.max(t).max(o) + 2
            }
            Expr::Block(b) => self.block(&b.block.stmts),
            Expr::Array(a) => a.elems.iter().map(|x| self.expr(x)).max().unwrap_or(0),
            Expr::Tuple(t) => t.elems.iter().map(|x| self.expr(x)).max().unwrap_or(0),
            Expr::Struct(s) => s
                .fields
                .iter()
                .map(|f| self.expr(&f.expr))
                .max()
                .unwrap_or(0),
            _ => 0,
        }
    }

    fn block(&mut self, stmts: &[Stmt]) -> u32 {
        let mut last = 0;
        for s in stmts {
            match s {
                Stmt::Local(l) => {
                    let d = l.init.as_ref().map(|i| self.expr(&i.expr)).unwrap_or(0);
                    if let Pat::Ident(p) = &l.pat {
                        self.depth.insert(p.ident.to_string(), d);
                    }
                }
                Stmt::Expr(e, None) => last = self.expr(e),
                Stmt::Expr(e, Some(_)) => {
                    self.expr(e);
                }
                _ => {}
            }
        }
        last
    }
}

/// The critical path of a straight-line function (its inputs at depth 0).
pub fn critical_path(f: &syn::ItemFn) -> CriticalPath {
    let mut w = Walker {
        depth: HashMap::new(),
        last_call: 0,
        ops: 0,
    };
    let total = w.block(&f.block.stmts);
    CriticalPath {
        total,
        last_transcendental: w.last_call,
        operations: w.ops,
    }
}

/// The critical path of every function in a generated file, by name.
pub fn critical_paths(contents: &str) -> Result<Vec<(String, CriticalPath)>, syn::Error> {
    let file = syn::parse_file(contents)?;
    let mut out = Vec::new();
    collect(&file.items, &mut out);
    Ok(out)
}

fn collect(items: &[syn::Item], out: &mut Vec<(String, CriticalPath)>) {
    for item in items {
        match item {
            syn::Item::Fn(f) => out.push((f.sig.ident.to_string(), critical_path(f))),
            syn::Item::Mod(m) => {
                if let Some((_, items)) = &m.content {
                    collect(items, out);
                }
            }
            _ => {}
        }
    }
}

/// When the value of every node below `roots` is ready, in cycles of the same model (an
/// estimate on the IR, before printing fixes the order of sums and products: an n-ary node
/// counts one operation after its latest operand). The printer multiplies the latest factor
/// last, so a product waits for it once instead of carrying it through the rest of its chain.
pub fn ready_times(g: &Graph, roots: &[Id]) -> HashMap<Id, u32> {
    let mut out = HashMap::new();
    for &r in roots {
        ready(g, r, &mut out);
    }
    out
}

fn ready(g: &Graph, id: Id, memo: &mut HashMap<Id, u32>) -> u32 {
    if let Some(&t) = memo.get(&id) {
        return t;
    }
    let latest = |memo: &mut HashMap<Id, u32>| {
        g.children(id)
            .into_iter()
            .map(|c| ready(g, c, memo))
            .max()
            .unwrap_or(0)
    };
    let t = match g.node(id) {
        Node::Const(_) | Node::Sym(_) => 0,
        Node::Add(_) | Node::Mul(_) => latest(memo) + 4,
        Node::Pow(_, e) if *e < 0 => latest(memo) + 14,
        Node::Pow(_, _) => latest(memo) + 4,
        Node::Call(crate::ir::Func::Bind, _) => latest(memo),
        Node::Call(f, _) => latest(memo) + call_latency(f.name()),
        Node::SelectGe(..) => latest(memo) + 2,
        Node::CopySign(..) => latest(memo) + 2,
    };
    memo.insert(id, t);
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(src: &str) -> CriticalPath {
        critical_path(&syn::parse_str(src).expect("valid fn"))
    }

    #[test]
    fn chains_add_and_parallel_work_does_not() {
        // Left-to-right: ((a * b) * c) * d is three multiplies deep.
        assert_eq!(path("fn f(a: f64) -> f64 { a * b * c * d }").total, 12);
        // (a * b) * (c * d): two.
        assert_eq!(path("fn f(a: f64) -> f64 { (a * b) * (c * d) }").total, 8);
    }

    #[test]
    fn tail_after_the_last_transcendental() {
        let p = path(
            "fn f(x: f64) -> f64 { let s = x.sqrt(); let c = s.cos(); let e = x.exp_m1(); 1.0 / (c + e) }",
        );
        assert_eq!(p.last_transcendental, 18 + 60);
        assert_eq!(p.total, 18 + 60 + 4 + 14);
        assert_eq!(p.tail(), 18);
    }

    #[test]
    fn powers_by_squaring() {
        assert_eq!(path("fn f(x: f64) -> f64 { x.powi(2) }").total, 4);
        assert_eq!(path("fn f(x: f64) -> f64 { x.powi(3) }").total, 8);
        assert_eq!(path("fn f(x: f64) -> f64 { x.powi(4) }").total, 8);
    }
}

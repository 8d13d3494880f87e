//! Emitting one kernel: a straight-line Rust function.

use super::expr::{ident, ExprPrinter};
use crate::ir::{Graph, Id, Node};
use crate::passes::cse;
use proc_macro2::TokenStream;
use quote::quote;
use std::collections::{HashMap, HashSet};

/// What a kernel returns.
#[derive(Debug, Clone)]
pub enum Output {
    /// One `f64`.
    Scalar(Id),
    /// A `[[f64; N]; N]` matrix.
    Matrix(Vec<Vec<Id>>),
    /// A struct literal `Name { field: value, .. }`.
    Struct(String, Vec<(String, Id)>),
    /// A `[f64; N]` array.
    Array(Vec<Id>),
}

impl Output {
    fn roots(&self) -> Vec<Id> {
        match self {
            Output::Scalar(id) => vec![*id],
            Output::Matrix(m) => m.iter().flatten().copied().collect(),
            Output::Struct(_, fs) => fs.iter().map(|f| f.1).collect(),
            Output::Array(v) => v.clone(),
        }
    }
}

/// A kernel to emit from the IR.
#[derive(Debug, Clone)]
pub struct Kernel {
    pub name: String,
    /// Doc comment lines.
    pub doc: Vec<String>,
    /// Parameter list, e.g. `p: &Invariants`.
    pub params: TokenStream,
    /// Return type.
    pub ret: TokenStream,
    /// How each input symbol is read from the parameters, e.g. `("l", quote!(p.l))`.
    pub inputs: Vec<(String, TokenStream)>,
    /// Intermediate values bound under a given name, in order.
    pub named: Vec<(String, Id)>,
    pub output: Output,
    /// `None` for a real kernel; for a complex one, which inputs are complex.
    pub complex: Option<ComplexSpec>,
    /// Statements before the input reads (e.g. the call producing inputs read from it).
    pub prelude: TokenStream,
}

/// The complex scalar type of a kernel: `Complex64` wherever a value depends on a complex
/// input; outputs are `Complex64` except the named real struct fields.
#[derive(Debug, Clone, Default)]
pub struct ComplexSpec {
    /// Input symbols of type `Complex64`.
    pub inputs: HashSet<String>,
    /// Struct fields of type `f64`.
    pub real_fields: HashSet<String>,
}

/// Statistics of an emitted kernel, for the file header.
#[derive(Debug, Clone, Default)]
pub struct KernelStats {
    pub lets: usize,
    pub calls: Vec<&'static str>,
}

/// For each node below `roots`, the number of products it is a factor of.
fn factor_counts(g: &Graph, roots: &[Id]) -> HashMap<Id, usize> {
    let mut out: HashMap<Id, usize> = HashMap::new();
    let mut seen = HashSet::new();
    let mut stack: Vec<Id> = roots.to_vec();
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        if let Node::Mul(fs) = g.node(id) {
            for &f in fs {
                *out.entry(f).or_default() += 1;
            }
        }
        stack.extend(g.children(id));
    }
    out
}

/// The real input symbols `s` below `roots` that occur as `s^-n`.
fn divided_symbols(
    g: &Graph,
    roots: &[Id],
    complex_inputs: Option<&HashSet<String>>,
) -> HashSet<String> {
    let mut out = HashSet::new();
    let mut seen = HashSet::new();
    let mut stack: Vec<Id> = roots.to_vec();
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        if let Node::Pow(b, e) = g.node(id) {
            if let Node::Sym(s) = g.node(*b) {
                if *e < 0 && !complex_inputs.is_some_and(|c| c.contains(s)) {
                    out.insert(s.clone());
                }
            }
        }
        stack.extend(g.children(id));
    }
    out
}

/// The name `ts` consists of, if it is a single identifier.
fn single_ident(ts: &TokenStream) -> Option<String> {
    let mut tokens = ts.clone().into_iter();
    match (tokens.next(), tokens.next()) {
        (Some(proc_macro2::TokenTree::Ident(i)), None) => Some(i.to_string()),
        _ => None,
    }
}

pub fn emit(g: &Graph, k: &Kernel) -> (TokenStream, KernelStats) {
    let roots = k.output.roots();
    let named_ids: HashSet<Id> = k.named.iter().map(|n| n.1).collect();
    let mut all_roots = roots.clone();
    all_roots.extend(named_ids.iter().copied());
    let sched = cse::schedule(g, &roots, &named_ids);
    let mut names: HashMap<Id, String> = HashMap::new();
    for (n, id) in &k.named {
        if !matches!(g.node(*id), Node::Sym(_) | Node::Const(_)) {
            names.entry(*id).or_insert_with(|| n.clone());
        }
    }
    let mut counter = 0;
    for &id in &sched.order {
        names.entry(id).or_insert_with(|| {
            counter += 1;
            format!("t{counter}")
        });
    }
    let mut stats = KernelStats::default();
    let mut body = k.prelude.clone();
    // Inputs actually used.
    for (sym, read) in &k.inputs {
        if read.to_string() != *sym && roots.iter().any(|&r| g.depends_on(r, sym)) {
            let i = ident(sym);
            body.extend(quote!(let #i = #read;));
        }
    }
    let complex = match &k.complex {
        Some(spec) => super::expr::complex_nodes(g, &all_roots, &spec.inputs),
        None => HashSet::new(),
    };
    // One division per real input symbol that is divided by (`1/l`, `1/EJ`); its powers are
    // products of the reciprocal.
    let recip = divided_symbols(g, &roots, k.complex.as_ref().map(|c| &c.inputs));
    let mut recip_sorted: Vec<&String> = recip.iter().collect();
    recip_sorted.sort();
    for s in recip_sorted {
        let (i, inv) = (ident(s), ident(&super::expr::recip_name(s)));
        body.extend(quote!(let #inv = 1.0 / #i;));
    }
    let shared = factor_counts(g, &roots);
    // Latency order (the latest factor last) only where there is a transcendental chain to
    // shorten. The transfer kernels keep their order: at a stiff stepped rotor the response
    // is sensitive to their last-bit rounding at its test bar (Nelson-McVaugh Rayleigh,
    // Table 2 to 1e-9 moves by 1e-9 with any reordering: condition ~1e7; BENCHMARKS.md, "Kernel rounding and the stepped-rotor response").
    let transcendental = sched
        .order
        .iter()
        .any(|&id| matches!(g.node(id), Node::Call(f, _) if f.is_transcendental()));
    let ready = if transcendental {
        crate::latency::ready_times(g, &all_roots)
    } else {
        HashMap::new()
    };
    let is_complex = k.complex.is_some();
    // A value whose definition is another value's name (a bound or real-part value of a named
    // one, a reciprocal input) takes that name instead of a `let` of its own.
    let mut aliased = HashSet::new();
    for &id in &sched.order {
        let def = ExprPrinter {
            g,
            names: &names,
            complex: &complex,
            recip: &recip,
            shared: &shared,
            ready: &ready,
            fused: !is_complex,
        }
        .definition(id);
        if let Some(name) = single_ident(&def) {
            aliased.insert(id);
            names.insert(id, name);
        }
    }
    let printer = ExprPrinter {
        g,
        names: &names,
        complex: &complex,
        recip: &recip,
        shared: &shared,
        ready: &ready,
        fused: !is_complex,
    };
    // A real value where the kernel returns `Complex64`.
    let out_expr = |id: Id, want_complex: bool| {
        let e = printer.expr(id);
        if want_complex && !complex.contains(&id) {
            quote!(Complex64::from(#e))
        } else {
            e
        }
    };
    for &id in sched.order.iter().filter(|id| !aliased.contains(id)) {
        let name = ident(&names[&id]);
        let def = printer.definition(id);
        if let Node::Call(f, _) = g.node(id) {
            if *f != crate::ir::Func::Bind {
                stats.calls.push(f.name());
            }
        }
        stats.lets += 1;
        body.extend(quote!(let #name = #def;));
    }
    let out = match &k.output {
        Output::Scalar(id) => out_expr(*id, is_complex),
        Output::Matrix(m) => {
            let rows = m.iter().map(|row| {
                let es = row.iter().map(|&e| out_expr(e, is_complex));
                quote!([#(#es),*])
            });
            quote!([#(#rows),*])
        }
        Output::Array(v) => {
            let es = v.iter().map(|&e| out_expr(e, is_complex));
            quote!([#(#es),*])
        }
        Output::Struct(name, fields) => {
            let n = ident(name);
            let fs = fields.iter().map(|(f, id)| {
                let fi = ident(f);
                let want = k
                    .complex
                    .as_ref()
                    .is_some_and(|c| !c.real_fields.contains(f));
                let e = out_expr(*id, want);
                quote!(#fi: #e)
            });
            quote!(#n { #(#fs),* })
        }
    };
    let name = ident(&k.name);
    let doc = k.doc.iter().map(|d| quote!(#[doc = #d]));
    let params = &k.params;
    let ret = &k.ret;
    // Real kernels are small enough to inline into their dispatch, where LLVM then shares the
    // element constants (`1/EJ`, `l^4`, `sqrt(V^2 + W)`) between the invariants, the regime
    // choice and the kernel.
    let inline = if is_complex {
        quote!(#[inline])
    } else {
        quote!(#[inline(always)])
    };
    let ts = quote! {
        #(#doc)*
        #inline
        #[allow(clippy::all, unused_parens, unused_variables)]
        pub fn #name(#params) -> #ret {
            #body
            #out
        }
    };
    (ts, stats)
}

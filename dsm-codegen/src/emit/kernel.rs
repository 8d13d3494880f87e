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
}

impl Output {
    fn roots(&self) -> Vec<Id> {
        match self {
            Output::Scalar(id) => vec![*id],
            Output::Matrix(m) => m.iter().flatten().copied().collect(),
            Output::Struct(_, fs) => fs.iter().map(|f| f.1).collect(),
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
    let mut body = TokenStream::new();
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
    let printer = ExprPrinter {
        g,
        names: &names,
        complex: &complex,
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
    let is_complex = k.complex.is_some();
    for &id in &sched.order {
        let name = ident(&names[&id]);
        let def = printer.definition(id);
        if let Node::Call(f, _) = g.node(id) {
            stats.calls.push(f.name());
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
    let ts = quote! {
        #(#doc)*
        #[inline]
        #[allow(clippy::all, unused_parens, unused_variables)]
        pub fn #name(#params) -> #ret {
            #body
            #out
        }
    };
    (ts, stats)
}

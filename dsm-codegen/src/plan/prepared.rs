//! The prepared kernels: the general-whirl kernels of a real theory with their element
//! constants read from the element prologue (`passes/prologue.rs`), computed once per element.

use crate::emit::expr::ident;
use crate::emit::kernel::{Kernel, Output};
use crate::ir::{Graph, Id};
use crate::passes::prologue::{Prologue, SECTION_SYMBOLS};
use proc_macro2::TokenStream;
use quote::quote;

/// The prepared (element-constant prologue) form of a kernel: the same outputs rewritten by
/// `pro`, reading the section constants and the prologue slots from `e: &ElementPrologue`; its
/// inputs are completed by [`finish_prepared`] once the theory's prologue is complete.
pub(crate) fn prepared(g: &mut Graph, pro: &mut Prologue, k: &Kernel, params: TokenStream) -> Kernel {
    let rw = |g: &mut Graph, pro: &mut Prologue, id: Id| pro.rewrite(g, id);
    let output = match &k.output {
        Output::Scalar(id) => Output::Scalar(rw(g, pro, *id)),
        Output::Matrix(m) => Output::Matrix(
            m.iter()
                .map(|row| row.iter().map(|&x| rw(g, pro, x)).collect())
                .collect(),
        ),
        Output::Struct(n, fs) => Output::Struct(
            n.clone(),
            fs.iter()
                .map(|(f, x)| (f.clone(), rw(g, pro, *x)))
                .collect(),
        ),
        Output::Array(v) => Output::Array(v.iter().map(|&x| rw(g, pro, x)).collect()),
    };
    let named = k
        .named
        .iter()
        .map(|(n, x)| (n.clone(), rw(g, pro, *x)))
        .collect();
    let inputs = k
        .inputs
        .iter()
        .filter(|(n, _)| !(n == "c" || SECTION_SYMBOLS.contains(&n.as_str())))
        .cloned()
        .collect();
    let mut doc = k.doc.clone();
    doc.push(" Prepared form: the element constants read from `e = prologue_<theory>(s)`.".into());
    Kernel {
        name: format!("{}_prepared", k.name),
        doc,
        params,
        ret: k.ret.clone(),
        inputs,
        named,
        output,
        complex: None,
        prelude: TokenStream::new(),
    }
}

/// Adds the prologue reads to the prepared kernels of a theory (all its slots are known now).
pub(crate) fn finish_prepared(pro: &Prologue, kernels: &mut [Kernel]) {
    for k in kernels.iter_mut().filter(|k| k.name.ends_with("_prepared")) {
        k.inputs.extend(pro.reads());
    }
}

/// The prologue kernel `prologue_<theory>` of the finished prologue `pro` (its length is
/// padded to the longest theory's by `generate`).
pub(crate) fn prologue_kernel(th: &str, pro: &Prologue) -> Kernel {
    let mut section_reads: Vec<(String, TokenStream)> = SECTION_SYMBOLS
        .iter()
        .map(|n| {
            let i = ident(n);
            (n.to_string(), quote!(s.#i))
        })
        .collect();
    section_reads.push(("c".to_string(), quote!(s.shear_c)));
    Kernel {
        name: format!("prologue_{th}"),
        doc: vec![format!(" The element constants of the {th} prepared kernels (slots 0..5 the section constants `l, ej, rho_a, rho_j, shear_c`), computed once per element (`passes/prologue.rs`).")],
        params: quote!(s: &SectionConstants),
        ret: quote!(ElementPrologue),
        inputs: section_reads,
        named: vec![],
        output: Output::Array(pro.constants().to_vec()),
        complex: None,
        prelude: TokenStream::new(),
    }
}

//! The prepared kernels: the general-whirl kernels of a real theory with their element
//! constants read from the element prologue (`passes/prologue.rs`), computed once per element.

use crate::emit::expr::ident;
use crate::emit::kernel::{Kernel, Output};
use crate::ir::{Graph, Id};
use crate::passes::prologue::{Prologue, SECTION_SYMBOLS};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// The prepared (element-constant prologue) form of a kernel: the same outputs rewritten by
/// `pro`, reading the section constants and the prologue slots from `e: &ElementPrologue`; its
/// inputs are completed by [`finish_prepared`] once the theory's prologue is complete.
pub(crate) fn prepared(
    g: &mut Graph,
    pro: &mut Prologue,
    k: &Kernel,
    params: TokenStream,
) -> Kernel {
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

/// The prologue of the finished prologue `pro`: the kernels of its two parts, the element
/// constants of the general-whirl kernels (slots `..split`) and those the synchronous
/// invariants add (slots `split..`), each emitted on its own so that adding the second leaves
/// the arithmetic of the first as it is; and `prologue_<theory>`, the two in one
/// `ElementPrologue` (its length the longest theory's, `PROLOGUE_LEN`).
pub(crate) fn prologue_kernels(
    th: &str,
    pro: &Prologue,
    split: usize,
) -> (Vec<Kernel>, TokenStream) {
    let mut section_reads: Vec<(String, TokenStream)> = SECTION_SYMBOLS
        .iter()
        .map(|n| {
            let i = ident(n);
            (n.to_string(), quote!(s.#i))
        })
        .collect();
    section_reads.push(("c".to_string(), quote!(s.shear_c)));
    let consts = pro.constants();
    let part = |name: String, what: &str, slots: &[Id]| {
        let n = Literal::usize_unsuffixed(slots.len());
        Kernel {
            name,
            doc: vec![format!(" The element constants of the {th} {what}, computed once per element (`passes/prologue.rs`).")],
            params: quote!(s: &SectionConstants),
            ret: quote!([f64; #n]),
            inputs: section_reads.clone(),
            named: vec![],
            output: Output::Array(slots.to_vec()),
            complex: None,
            prelude: TokenStream::new(),
        }
    };
    let general = format!("prologue_{th}_general");
    let synchronous = format!("prologue_{th}_synchronous");
    let mut kernels = vec![part(
        general.clone(),
        "general-whirl prepared kernels (slots 0..5 the section constants `l, ej, rho_a, rho_j, shear_c`)",
        &consts[..split],
    )];
    let (g, n1) = (ident(&general), Literal::usize_unsuffixed(split));
    let mut fill = quote!(e[..#n1].copy_from_slice(&#g(s)););
    if consts.len() > split {
        kernels.push(part(
            synchronous.clone(),
            "synchronous prepared invariants (prologue slots from the end of the general ones on)",
            &consts[split..],
        ));
        let (sy, n2) = (ident(&synchronous), Literal::usize_unsuffixed(consts.len()));
        fill.extend(quote!(e[#n1..#n2].copy_from_slice(&#sy(s));));
    }
    let name = ident(&format!("prologue_{th}"));
    let doc = format!(" The element constants of the {th} prepared kernels, computed once per element: `{general}` then `{synchronous}`, the rest zero.");
    let glue = quote! {
        #[doc = #doc]
        #[inline]
        pub fn #name(s: &SectionConstants) -> ElementPrologue {
            let mut e = [0.0; PROLOGUE_LEN];
            #fill
            e
        }
    };
    (kernels, glue)
}

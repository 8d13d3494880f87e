//! The beam theories as types: the trait `Theory` (the facts of a theory and its front doors),
//! one zero-sized type per theory implementing it, and `with_theory!`, the one dispatch from
//! the run-time `BeamTheory` to the type. Code generic over `T: Theory` is monomorphised, so a
//! caller that resolves the theory once (per element, per rotor) calls the kernels directly;
//! a new theory is a new [`Theory`] of the generator, not a new arm in the runtime.

use crate::emit::expr::ident;
use crate::passes::theory::Theory;
use proc_macro2::TokenStream;
use quote::quote;

/// One method of the trait: its name, doc, parameters (`name: type`), return type and the
/// generated function it forwards to (`{th}` the theory's identifier).
struct Method {
    name: &'static str,
    doc: &'static str,
    params: &'static [(&'static str, &'static str)],
    ret: &'static str,
    target: &'static str,
}

const fn m(
    name: &'static str,
    doc: &'static str,
    params: &'static [(&'static str, &'static str)],
    ret: &'static str,
    target: &'static str,
) -> Method {
    Method {
        name,
        doc,
        params,
        ret,
        target,
    }
}

const S: (&str, &str) = ("s", "&SectionConstants");
const LAMBDA: (&str, &str) = ("lambda", "f64");
const OMEGA: (&str, &str) = ("omega", "f64");
const E: (&str, &str) = ("e", "&ElementPrologue");
const P: (&str, &str) = ("p", "&Invariants");
const PC: (&str, &str) = ("p", "&ComplexInvariants");
const LAMBDA_C: (&str, &str) = ("lambda", "Complex64");
const K4: &str = "[[f64; 4]; 4]";
const K8: &str = "[[Complex64; 8]; 8]";
const K4_PAIR: &str = "([[f64; 4]; 4], [[f64; 4]; 4])";
const K4C: &str = "[[Complex64; 4]; 4]";

const METHODS: &[Method] = &[
    m("invariants", "The invariants (Eq. 6 and 10) at whirl `lambda`, spin `omega` [rad/s].", &[S, LAMBDA, OMEGA], "Invariants", "invariants_{th}_general"),
    m("k4", "The forward 4x4 matrix at the invariants `p` (dispatches on the regime).", &[P], K4, "k4_{th}"),
    m("clamped_determinant", "The normalised clamped-clamped determinant at the invariants `p`.", &[P], "f64", "clamped_determinant_{th}"),
    m("k4_general", "The forward 4x4 matrix `Kf(lambda, omega)`.", &[S, LAMBDA, OMEGA], K4, "k4_{th}_general"),
    m("k8_general", "The Eq. 31 8x8 matrix at whirl `lambda`, spin `omega`.", &[S, LAMBDA, OMEGA], K8, "k8_{th}_general"),
    m("prologue", "The element constants of the prepared kernels, computed once per element.", &[S], "ElementPrologue", "prologue_{th}"),
    m("invariants_prepared", "The invariants at whirl `lambda`, spin `omega` of the element with prologue `e`.", &[E, LAMBDA, OMEGA], "Invariants", "invariants_{th}_prepared"),
    m("invariants_sync_forward_prepared", "The invariants at `lambda = omega` [rad/s] of the element with prologue `e`.", &[E, OMEGA], "Invariants", "invariants_{th}_sync_forward_prepared"),
    m("invariants_sync_backward_prepared", "The invariants at `lambda = -omega` [rad/s] of the element with prologue `e`.", &[E, OMEGA], "Invariants", "invariants_{th}_sync_backward_prepared"),
    m("k4_prepared", "The forward 4x4 matrix at the invariants `p` of the element with prologue `e` (dispatches on the regime).", &[E, P], K4, "k4_{th}_prepared"),
    m("k4_pair_prepared", "`(Kf(lambda, omega), Kf(-lambda, omega))` of the element with prologue `e`.", &[E, LAMBDA, OMEGA], K4_PAIR, "k4_{th}_pair_prepared"),
    m("invariants_complex", "The invariants at a complex whirl `lambda`, real spin `omega` [rad/s].", &[S, LAMBDA_C, OMEGA], "ComplexInvariants", "invariants_{th}_complex"),
    m("k4_complex", "The forward 4x4 matrix at complex invariants `p` (dispatches on the regime).", &[PC], K4C, "k4_{th}_complex"),
    m("clamped_determinant_complex", "The scaled clamped-clamped determinant at complex invariants `p`.", &[PC], "ScaledDeterminant", "clamped_determinant_{th}_complex"),
    m("k8_general_complex", "The Eq. 31 8x8 matrix at a complex whirl `lambda`.", &[S, LAMBDA_C, OMEGA], K8, "k8_{th}_general_complex"),
];

fn tokens(s: &str) -> TokenStream {
    s.parse().expect("a type the plan writes")
}

/// The trait, the types and the dispatch macro.
pub(crate) fn theory_types() -> TokenStream {
    let sigs: Vec<TokenStream> = METHODS
        .iter()
        .map(|m| {
            let name = ident(m.name);
            let params = m.params.iter().map(|(n, t)| {
                let (n, t) = (ident(n), tokens(t));
                quote!(#n: #t)
            });
            let ret = tokens(m.ret);
            quote!(fn #name(#(#params),*) -> #ret)
        })
        .collect();
    let decls = METHODS.iter().zip(&sigs).map(|(m, sig)| {
        let doc = format!(" {}", m.doc);
        quote! {
            #[doc = #doc]
            #sig;
        }
    });
    let mut items = quote! {
        /// A beam theory as a type: its facts and its kernels, implemented by one zero-sized
        /// type per theory; `with_theory!` maps a run-time [`BeamTheory`] to it. Generic code
        /// over `T: Theory` is monomorphised: no dispatch in its loops.
        pub trait Theory {
            /// The run-time value.
            const THEORY: BeamTheory;
            /// The name in rotor files and on the command line.
            const NAME: &'static str;
            /// Shear deformation modelled (`c = 1/(kappa G A)` kept).
            const HAS_SHEAR: bool;
            /// Rotary and gyroscopic inertia modelled (`rho J` kept).
            const HAS_ROTARY_INERTIA: bool;
            /// Every real 4x4 matrix has the symmetric layout `[[k00, k01, k02, k03], [k01, k11,
            /// -k03, k13], [k02, -k03, k00, -k01], [k03, k13, -k01, k11]]` bit for bit: its six
            /// distinct entries are all a finiteness check has to see.
            const SYMMETRIC_LAYOUT: bool;
            #(#decls)*
            /// `k4_pair_prepared` written into `kf`, `kb` (bit for bit the same).
            fn k4_pair_prepared_into(e: &ElementPrologue, lambda: f64, omega: f64, kf: &mut [[f64; 4]; 4], kb: &mut [[f64; 4]; 4]);
            /// The synchronous pair `(Kf(omega, omega), Kf(-omega, omega))` of the element with
            /// prologue `e`, written into `kf`, `kb`.
            fn k4_sync_pair_prepared_into(e: &ElementPrologue, omega: f64, kf: &mut [[f64; 4]; 4], kb: &mut [[f64; 4]; 4]);
        }
    };
    for t in Theory::ALL {
        let th = t.ident();
        let ty = ident(t.type_name());
        let (name, shear, rotary, symmetric) = (
            th.replace('_', "-"),
            t.has_shear(),
            t.has_rotary_inertia(),
            t.symmetric_layout(),
        );
        let doc = format!(
            " The {} beam theory (zero-sized): its facts and kernels.",
            name
        );
        let fns = METHODS.iter().zip(&sigs).map(|(m, sig)| {
            let target = ident(&m.target.replace("{th}", th));
            let args = m.params.iter().map(|(n, _)| ident(n));
            quote! {
                #[inline(always)]
                #sig { #target(#(#args),*) }
            }
        });
        let into = ident(&format!("k4_{th}_pair_prepared_into"));
        let sync_into = ident(&format!("k4_{th}_sync_pair_prepared_into"));
        items.extend(quote! {
            #[doc = #doc]
            #[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
            pub struct #ty;
            impl Theory for #ty {
                const THEORY: BeamTheory = BeamTheory::#ty;
                const NAME: &'static str = #name;
                const HAS_SHEAR: bool = #shear;
                const HAS_ROTARY_INERTIA: bool = #rotary;
                const SYMMETRIC_LAYOUT: bool = #symmetric;
                #(#fns)*
                #[inline(always)]
                fn k4_pair_prepared_into(e: &ElementPrologue, lambda: f64, omega: f64, kf: &mut [[f64; 4]; 4], kb: &mut [[f64; 4]; 4]) {
                    #into(e, lambda, omega, kf, kb)
                }
                #[inline(always)]
                fn k4_sync_pair_prepared_into(e: &ElementPrologue, omega: f64, kf: &mut [[f64; 4]; 4], kb: &mut [[f64; 4]; 4]) {
                    #sync_into(e, omega, kf, kb)
                }
            }
        });
    }
    items
}

/// The dispatch macro `with_theory!`, as text (a `macro_rules!` body is plain tokens to the
/// pretty-printer, which would print it on a few long lines).
pub(crate) fn dispatch_macro() -> String {
    let mut arms = String::new();
    for t in Theory::ALL {
        let ty = t.type_name();
        arms.push_str(&format!(
            "            $crate::model::BeamTheory::{ty} => {{\n                type $t = $crate::kernels::generated::{ty};\n                $body\n            }}\n"
        ));
    }
    format!(
        "\n/// `with_theory!(theory, T => body)`: `body` with `T` the type of the run-time `theory` (one\n\
         /// `match`, each arm monomorphised; `T::..` needs the trait `Theory` in scope).\n\
         macro_rules! with_theory {{\n    ($theory:expr, $t:ident => $body:expr) => {{\n        match $theory {{\n{arms}        }}\n    }};\n}}\n\
         pub(crate) use with_theory;\n"
    )
}

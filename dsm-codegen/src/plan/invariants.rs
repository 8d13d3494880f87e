//! The invariant kernels (formula set `invariants`, Eq. 6 and 10): per theory, one for each
//! whirl of the scalar type, and the inputs every regime kernel reads from them.

use super::forms::{scalar as value_of, GenerateError};
use super::regime::Scalar;
use crate::emit::expr::ident;
use crate::emit::kernel::{Kernel, Output};
use crate::formulas::FormulaSource;
use crate::ir::Graph;
use crate::passes::speed_polynomial;
use crate::passes::theory::{self, Theory};
use crate::passes::whirl::{self, Whirl};
use proc_macro2::TokenStream;
use quote::quote;

/// The fields of `Invariants` (and `ComplexInvariants`), in order.
pub(crate) const FIELDS: [&str; 9] = ["l", "ej", "m", "r", "c", "v", "w", "sigma", "disc"];

/// The fields of `ComplexInvariants` that are complex (the inputs of a complex regime kernel).
pub(crate) const COMPLEX_FIELDS: [&str; 6] = ["m", "r", "v", "w", "sigma", "disc"];

/// The fields of `ComplexInvariants` that stay real.
pub(crate) const REAL_FIELDS: [&str; 3] = ["l", "ej", "c"];

/// How a regime kernel reads the invariants: every field from `p`.
pub(crate) fn invariant_inputs() -> Vec<(String, TokenStream)> {
    FIELDS
        .iter()
        .map(|n| {
            let i = ident(n);
            (n.to_string(), quote!(p.#i))
        })
        .collect()
}

/// The name of the invariant kernel of theory `th` for whirl `w`.
pub(crate) fn name(scalar: Scalar, th: &str, w: Whirl) -> String {
    match scalar {
        Scalar::Real => format!("invariants_{th}_{}", w.ident()),
        Scalar::Complex => format!("invariants_{th}_complex"),
    }
}

/// The invariant kernels of theory `t`, one for each whirl of `scalar`, in order.
pub(crate) fn invariant_kernels(
    g: &mut Graph,
    src: &FormulaSource,
    t: Theory,
    scalar: Scalar,
) -> Result<Vec<(Whirl, Kernel)>, GenerateError> {
    let th = t.ident();
    let inv = src.set("invariants")?;
    let inv_out = inv.evaluate_symbolic(g)?;
    let tsub = theory::invariant_substitutions(g, t);
    let mut out = Vec::new();
    for &w in scalar.whirls() {
        let wsub = match scalar {
            Scalar::Real => Some(whirl::substitutions(g, w)),
            Scalar::Complex => None,
        };
        let mut fields = Vec::new();
        for name in FIELDS {
            let e = value_of(&inv_out, name)?;
            let mut e = g.substitute(e, &tsub);
            if let Some(wsub) = &wsub {
                e = g.substitute(e, wsub);
            }
            // The synchronous invariants of the theories with shear by powers of the speed
            // (a shorter chain to the transcendental calls; the shear-rigid theories keep
            // their arithmetic bit for bit, see `transfer::stiffness_set`).
            if w != Whirl::General && t.has_shear() {
                e = speed_polynomial::in_speed_squared(g, e, "omega");
            }
            fields.push((name.to_string(), e));
        }
        let lambda = match scalar {
            Scalar::Real => quote!(f64),
            Scalar::Complex => quote!(Complex64),
        };
        let (params, inputs) = match w {
            Whirl::General => (
                quote!(s: &SectionConstants, lambda: #lambda, omega: f64),
                vec!["lambda", "omega"],
            ),
            _ => (quote!(s: &SectionConstants, omega: f64), vec!["omega"]),
        };
        let mut input_reads: Vec<(String, TokenStream)> = ["rho_a", "rho_j", "shear_c", "ej", "l"]
            .iter()
            .map(|n| {
                let i = ident(n);
                (n.to_string(), quote!(s.#i))
            })
            .collect();
        for i in inputs {
            let id = ident(i);
            input_reads.push((i.to_string(), quote!(#id)));
        }
        let whirl_doc = match (scalar, w) {
            (_, Whirl::SynchronousForward) => "synchronous forward whirl `lambda = omega` [rad/s]",
            (_, Whirl::SynchronousBackward) => {
                "synchronous backward whirl `lambda = -omega` [rad/s]"
            }
            (Scalar::Real, Whirl::General) => "whirl `lambda` [rad/s] at spin `omega` [rad/s]",
            (Scalar::Complex, Whirl::General) => {
                "complex whirl `lambda` [rad/s] at real spin `omega` [rad/s]"
            }
        };
        let (ret, output) = match scalar {
            Scalar::Real => (quote!(Invariants), "Invariants"),
            Scalar::Complex => (quote!(ComplexInvariants), "ComplexInvariants"),
        };
        let kernel = Kernel {
            name: name(scalar, th, w),
            doc: vec![format!(
                " Eq. 6 and 10 (formula set `invariants`), {th} theory, {whirl_doc}."
            )],
            params,
            ret,
            inputs: input_reads,
            named: vec![],
            output: Output::Struct(output.into(), fields),
            complex: scalar.spec(&["lambda"], &REAL_FIELDS),
            prelude: TokenStream::new(),
        };
        out.push((w, kernel));
    }
    Ok(out)
}

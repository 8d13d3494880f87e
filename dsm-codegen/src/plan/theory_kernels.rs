//! The kernels of one beam theory for one scalar type: the invariants, per regime the forward
//! 4x4 matrix and the normalised clamped-clamped determinant, for real `lambda` the series
//! kernels and the prepared (element-prologue) forms, then the front doors ([`super::front`]).

use super::closed::{complex_closed_regime, real_closed_regime};
use super::forms::{factored, lit, map_matrix, Built, EntireElement, GenerateError};
use super::invariants::{invariant_inputs, invariant_kernels};
use super::prepared::{finish_prepared, prepared, prologue_kernels};
use super::regime::{Regime, Scalar};
use super::transfer::{
    series_kernels, stiffness_set, transfer_regime, transfer_regime_from_symbols,
};
use crate::emit::expr::ident;
use crate::emit::kernel::{Kernel, Output};
use crate::formulas::FormulaSource;
use crate::ir::{Graph, Id};
use crate::passes::factor;
use crate::passes::prologue::Prologue;
use crate::passes::theory::{self, Theory};
use crate::passes::whirl::Whirl;
use proc_macro2::TokenStream;
use quote::quote;
use std::collections::HashMap;

/// Every kernel and front door of theory `t` for `scalar`.
pub(crate) fn theory_kernels(
    g: &mut Graph,
    src: &FormulaSource,
    el: &EntireElement,
    t: Theory,
    scalar: Scalar,
) -> Result<Built, GenerateError> {
    let th = t.ident();
    let mut kernels = Vec::new();
    let mut dispatch = Vec::new();

    // The element-constant prologue of the real kernels (composite constants only where
    // rounding may move).
    let mut pro = (scalar == Scalar::Real).then(|| Prologue::new(g, t.has_shear()));
    let mut prepared_kernels = Vec::new();

    let mut synchronous = Vec::new();
    let mut prologue_len = 0;
    for (w, kernel) in invariant_kernels(g, src, t, scalar)? {
        if let (Some(pro), Whirl::General) = (pro.as_mut(), w) {
            let params = quote!(e: &ElementPrologue, lambda: f64, omega: f64);
            let mut k = prepared(g, pro, &kernel, params);
            k.name = format!("invariants_{th}_prepared");
            prepared_kernels.push(k);
        } else if pro.is_some() {
            // Synchronous: only its prepared form is emitted (see `front::real_front_doors`).
            synchronous.push(kernel);
            continue;
        }
        kernels.push(kernel);
    }

    // Element kernels, per regime.
    let esub = theory::element_substitutions(g, t);
    let k_t = map_matrix(&el.k, |x| Ok(g.substitute(x, &esub)))?;
    let d_t = g.substitute(el.d, &esub);
    let regimes = scalar.regimes(t);
    if scalar == Scalar::Real {
        let (series_k, series_dispatch, _) = series_kernels(g, t);
        kernels.extend(series_k);
        dispatch.push(series_dispatch);
    }
    for &rg in &regimes {
        let ((k, delta, named), exponent) = match (scalar, rg) {
            (Scalar::Real, Regime::Transfer) => (transfer_regime_from_symbols(g, src, t)?, None),
            (Scalar::Real, _) => (
                real_closed_regime(g, src, t, rg, &k_t, d_t, el.d_powers)?,
                None,
            ),
            (Scalar::Complex, Regime::Transfer) => {
                let forms = transfer_regime(g, src, t)?;
                (forms, Some(g.constant(0.0)))
            }
            (Scalar::Complex, _) => {
                let (forms, e) = complex_closed_regime(g, src, t, &k_t, d_t, el.d_powers)?;
                (forms, Some(e))
            }
        };
        let (k, delta, named) = factored(g, k, delta, named);
        let what = regime_doc(t, scalar, rg);
        match exponent {
            None => {
                let pro = pro.as_mut().expect("real kernels have a prologue");
                let forms = (k, delta, named);
                real_regime_kernels(
                    g,
                    pro,
                    th,
                    rg,
                    &what,
                    forms,
                    &mut kernels,
                    &mut prepared_kernels,
                    &mut dispatch,
                );
            }
            Some(e) => {
                // Same rebuild as the forms above (hash-consed, so the shared nodes are the same).
                let e = factor::factor(g, e, &mut HashMap::new());
                complex_regime_kernels(th, rg, &what, (k, delta, named), e, &mut kernels);
            }
        }
    }

    match pro {
        Some(mut pro) => {
            // The prepared synchronous invariants last: their element constants take the
            // prologue slots after every other kernel's, which keep theirs.
            let split = pro.constants().len();
            for k in &synchronous {
                let k = prepared(g, &mut pro, k, quote!(e: &ElementPrologue, omega: f64));
                prepared_kernels.push(k);
            }
            finish_prepared(&pro, &mut prepared_kernels);
            let (prologue, glue) = prologue_kernels(th, &pro, split);
            prologue_len = pro.constants().len();
            kernels.extend(prologue);
            dispatch.push(glue);
            kernels.extend(prepared_kernels);
            dispatch.extend(super::front::real_front_doors(th, &regimes));
        }
        None => dispatch.extend(super::front::complex_front_doors(th)),
    }
    Ok(Built {
        kernels,
        dispatch,
        prologue_len,
    })
}

/// What the kernels of regime `rg` evaluate, for their docs.
fn regime_doc(t: Theory, scalar: Scalar, rg: Regime) -> String {
    match (scalar, rg) {
        (_, Regime::Transfer) => format!("small arguments, `|V| + sqrt|V^2 + W| <= SERIES_RADIUS`: transfer matrix with generated series (formula sets `transfer`, `{}`)", stiffness_set(t)),
        (_, Regime::Hyperbolic) => "`W >= 0`: Eq. 14 and 17 (formula sets `forward_element`, `layout`) in entire-function form, scaled by `exp(-mu1)`".into(),
        (_, Regime::Trigonometric) => "`W < 0` (above the shear cut-off): Eq. 17 in entire-function form with `tau1 < 0` (equal to the formula set `forward_element_w_negative`)".into(),
        (_, Regime::Closed) => "elsewhere: Eq. 14 and 17 (formula sets `forward_element`, `layout`) in entire-function form, scaled by `exp(-mu1)` and `exp(-nu2)` (`nu2 = sqrt(tau2) = i mu2`, principal roots)".into(),
    }
}

const DOFS_DOC: &str = " DOFs `(Z0, Psi0, Z1, Psi1)`, docs/theory.md section 1 convention.";

/// The real kernels of one regime: the forward matrix (in the transfer regime from given
/// series coefficients, `k4_<theory>_transfer_with`, so that a forward/backward pair can
/// compute both series first and then both matrices in one straight-line block) with its
/// prepared form, and the determinant.
#[allow(clippy::too_many_arguments)]
fn real_regime_kernels(
    g: &mut Graph,
    pro: &mut Prologue,
    th: &str,
    rg: Regime,
    what: &str,
    (k, delta, named): (Vec<Vec<Id>>, Id, Vec<(String, Id)>),
    kernels: &mut Vec<Kernel>,
    prepared_kernels: &mut Vec<Kernel>,
    dispatch: &mut Vec<TokenStream>,
) {
    let (inputs, prelude) = if rg == Regime::Transfer {
        let f = ident(&format!("transfer_series_{th}"));
        let mut inputs = invariant_inputs();
        for (i, n) in ["ch0", "ch1", "sh0", "sh1"].iter().enumerate() {
            let i = lit(i);
            inputs.push((n.to_string(), quote!(series[#i])));
        }
        (inputs, quote!(let series = #f(p);))
    } else {
        (invariant_inputs(), TokenStream::new())
    };
    let matrix = |name: String, doc: String, params: TokenStream| Kernel {
        name,
        doc: vec![doc, DOFS_DOC.into()],
        params,
        ret: quote!([[f64; 4]; 4]),
        inputs: inputs.clone(),
        named: named.clone(),
        output: Output::Matrix(k.clone()),
        complex: None,
        prelude: TokenStream::new(),
    };
    if rg == Regime::Transfer {
        let with = format!("k4_{th}_transfer_with");
        kernels.push(matrix(
            with.clone(),
            format!(" Forward 4x4 dynamic stiffness, {th} theory, {what}, from the series coefficients `series = transfer_series_{th}(p)`."),
            quote!(p: &Invariants, series: &[f64; 4]),
        ));
        let params = quote!(e: &ElementPrologue, p: &Invariants, series: &[f64; 4]);
        prepared_kernels.push(prepared(g, pro, kernels.last().expect("pushed"), params));
        let (name, with, series) = (
            ident(&format!("k4_{th}_transfer")),
            ident(&with),
            ident(&format!("transfer_series_{th}")),
        );
        let doc = format!(" Forward 4x4 dynamic stiffness, {th} theory, {what}.");
        dispatch.push(quote! {
            #[doc = #doc]
            #[doc = #DOFS_DOC]
            #[inline(always)]
            pub fn #name(p: &Invariants) -> [[f64; 4]; 4] {
                #with(p, &#series(p))
            }
        });
    } else {
        kernels.push(matrix(
            format!("k4_{th}_{}", rg.ident()),
            format!(" Forward 4x4 dynamic stiffness, {th} theory, {what}."),
            quote!(p: &Invariants),
        ));
        let params = quote!(e: &ElementPrologue, p: &Invariants);
        prepared_kernels.push(prepared(g, pro, kernels.last().expect("pushed"), params));
    }
    let scaled = if rg == Regime::Hyperbolic {
        ", times `exp(-mu1)`"
    } else {
        ""
    };
    kernels.push(Kernel {
        name: format!("clamped_determinant_{th}_{}", rg.ident()),
        doc: vec![
            format!(" Normalised clamped-clamped determinant `det(B) EJ^2 / l^4`{scaled}, {th} theory, {what}."),
            " Zero exactly at the element's clamped-clamped natural frequencies; `(1 + Phi)/12` at rest.".into(),
        ],
        params: quote!(p: &Invariants),
        ret: quote!(f64),
        inputs,
        named,
        output: Output::Scalar(delta),
        complex: None,
        prelude,
    });
}

/// The complex kernels of one regime: the forward matrix and the scaled determinant.
fn complex_regime_kernels(
    th: &str,
    rg: Regime,
    what: &str,
    (k, delta, named): (Vec<Vec<Id>>, Id, Vec<(String, Id)>),
    exponent: Id,
    kernels: &mut Vec<Kernel>,
) {
    let spec = Scalar::Complex.spec(&super::invariants::COMPLEX_FIELDS, &[]);
    kernels.push(Kernel {
        name: format!("k4_{th}_complex_{}", rg.ident()),
        doc: vec![
            format!(" Forward 4x4 dynamic stiffness for complex `lambda`, {th} theory, {what}."),
            DOFS_DOC.into(),
        ],
        params: quote!(p: &ComplexInvariants),
        ret: quote!([[Complex64; 4]; 4]),
        inputs: invariant_inputs(),
        named: named.clone(),
        output: Output::Matrix(k),
        complex: spec.clone(),
        prelude: TokenStream::new(),
    });
    kernels.push(Kernel {
        name: format!("clamped_determinant_{th}_complex_{}", rg.ident()),
        doc: vec![
            format!(" Normalised clamped-clamped determinant `det(B) EJ^2 / l^4 = value exp(exponent)` for complex `lambda`, {th} theory, {what}."),
        ],
        params: quote!(p: &ComplexInvariants),
        ret: quote!(ScaledDeterminant),
        inputs: invariant_inputs(),
        named,
        output: Output::Struct(
            "ScaledDeterminant".into(),
            vec![("value".into(), delta), ("exponent".into(), exponent)],
        ),
        complex: spec,
        prelude: TokenStream::new(),
    });
}

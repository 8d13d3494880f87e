//! The small-argument regime: the entire transfer matrix (formula set `transfer`) with
//! generated series of `C(t) = cosh sqrt t`, `S(t) = sinh sqrt t / sqrt t`, turned into the
//! stiffness matrix by `stiffness_from_transfer` or its symmetric form; and the series kernels
//! of the real transfer regime, one per radius of [`SERIES_STEPS`], with their run-time choice.

use super::forms::{map_matrix, matrix, scalar, syms, GenerateError, RegimeForms};
use crate::emit::expr::ident;
use crate::emit::kernel::{Kernel, Output};
use crate::formulas::{FormulaSource, Value};
use crate::ir::{Graph, Id};
use crate::passes::series::{self, Entire};
use crate::passes::theory::{self, Theory};
use proc_macro2::TokenStream;
use quote::quote;

/// The small-argument regime is used where `|V| + sqrt(|V^2 + W|) <= SERIES_RADIUS`
/// (a bound of `|tau1|, |tau2|`). Both neighbouring forms are exact to 1e-13 at the switch.
pub const SERIES_RADIUS: f64 = 4.0;

/// The small-argument regime: the entire transfer matrix with generated series.
pub(crate) fn transfer_regime(
    g: &mut Graph,
    src: &FormulaSource,
    t: Theory,
) -> Result<RegimeForms, GenerateError> {
    let (e1, e2) = series_arguments(g, t);
    let (ch0, ch1) =
        series::divided_difference_coefficients(g, Entire::Cosh, e1, e2, SERIES_RADIUS);
    let (sh0, sh1) =
        series::divided_difference_coefficients(g, Entire::Sinhc, e1, e2, SERIES_RADIUS);
    let named = vec![
        ("ch0".to_string(), ch0),
        ("ch1".to_string(), ch1),
        ("sh0".to_string(), sh0),
        ("sh1".to_string(), sh1),
    ];
    let (k, delta) = transfer_from_series(g, src, t, [ch0, ch1, sh0, sh1])?;
    Ok((k, delta, named))
}

/// The arguments `e1 = tau1 + tau2 = -2V`, `e2 = tau1 tau2 = -W` of the series.
fn series_arguments(g: &mut Graph, t: Theory) -> (Id, Id) {
    let (v, w) = (g.sym("v"), g.sym("w"));
    let m2 = g.constant(-2.0);
    let e1 = g.mul(&[m2, v]);
    let e1 = if t.v_vanishes() { g.constant(0.0) } else { e1 };
    (e1, g.neg(w))
}

/// The series radii of the real transfer regime, smallest first: at run time the first radius
/// `>= |V| + sqrt|V^2 + W|` picks the variant, each with as many terms as its radius needs.
pub const SERIES_STEPS: [f64; 4] = [0.01, 0.1, 1.0, SERIES_RADIUS];

/// The series coefficients `[ch0, ch1, sh0, sh1]` truncated for the radius `rho`, and the
/// numbers of terms.
fn series_variant(g: &mut Graph, t: Theory, rho: f64) -> ([Id; 4], (u32, u32)) {
    let (e1, e2) = series_arguments(g, t);
    let (nc, ns) = if rho <= 1.0 {
        (
            series::terms_needed_small(Entire::Cosh, rho),
            series::terms_needed_small(Entire::Sinhc, rho),
        )
    } else {
        (
            series::terms_needed(Entire::Cosh, rho),
            series::terms_needed(Entire::Sinhc, rho),
        )
    };
    // Horner's rule (fewer operations, another rounding) for the theories with shear; the
    // shear-rigid ones keep their arithmetic (see `stiffness_set`). `e1 = -2V` is bound once.
    let coefficients = if t.has_shear() {
        series::horner_coefficients_terms
    } else {
        series::divided_difference_coefficients_terms
    };
    let e1 = if t.has_shear() && !t.v_vanishes() {
        g.sym("e1")
    } else {
        e1
    };
    let (ch0, ch1) = coefficients(g, Entire::Cosh, e1, e2, nc);
    let (sh0, sh1) = coefficients(g, Entire::Sinhc, e1, e2, ns);
    ([ch0, ch1, sh0, sh1], (nc, ns))
}

/// The transfer regime of a real kernel with the series coefficients as the input symbols
/// `ch0, ch1, sh0, sh1` (computed by `transfer_series_<theory>` for the run-time radius).
pub(crate) fn transfer_regime_from_symbols(
    g: &mut Graph,
    src: &FormulaSource,
    t: Theory,
) -> Result<RegimeForms, GenerateError> {
    let c = ["ch0", "ch1", "sh0", "sh1"].map(|n| g.sym(n));
    let (k, delta) = transfer_from_series(g, src, t, c)?;
    Ok((k, delta, vec![]))
}

/// The formula set that turns the transfer matrix into the stiffness matrix: the symmetric
/// form (top half of T only, about a third fewer operations) where the element has shear; the
/// shear-rigid theories keep the full form and its rounding (with the symmetric one the
/// stepped-rotor Rayleigh response of `tests/paper_response.rs` moves by ~3e-9, bar 1e-9).
pub(crate) fn stiffness_set(t: Theory) -> &'static str {
    if t.has_shear() {
        "stiffness_from_transfer_symmetric"
    } else {
        "stiffness_from_transfer"
    }
}

/// The stiffness matrix and the normalised clamped determinant from the transfer matrix
/// with the series coefficients `[ch0, ch1, sh0, sh1]`.
fn transfer_from_series(
    g: &mut Graph,
    src: &FormulaSource,
    t: Theory,
    coefficients: [Id; 4],
) -> Result<(Vec<Vec<Id>>, Id), GenerateError> {
    let tr = src.set("transfer")?;
    let mut inputs = syms(g, &["m", "r", "c", "ej", "l"]);
    for (n, id) in ["ch0", "ch1", "sh0", "sh1"].iter().zip(coefficients) {
        inputs.insert(n.to_string(), Value::Scalar(id));
    }
    let out = tr.evaluate(g, &inputs)?;
    let tm = matrix(&out, "t")?;
    let esub = theory::element_substitutions(g, t);
    let tm = map_matrix(&tm, |x| Ok(g.substitute(x, &esub)))?;
    // The symmetric form (top half of T only, about a third fewer operations) where the
    // element has shear; the shear-rigid theories keep the full form and its rounding (the
    // stepped-rotor Rayleigh response moves by ~3e-9 with the symmetric one, bar 1e-9).
    let st = src.set(stiffness_set(t))?;
    let so = st.evaluate(
        g,
        &[("t".to_string(), Value::Matrix(tm))].into_iter().collect(),
    )?;
    let k = matrix(&so, "k")?;
    let det_b = scalar(&so, "det_b")?;
    let (ej, l) = (g.sym("ej"), g.sym("l"));
    let ej2 = g.pow(ej, 2);
    let l4 = g.pow(l, -4);
    let delta = g.mul(&[det_b, ej2, l4]);
    Ok((k, delta))
}

/// The series kernels `transfer_series_<theory>_<i>` and their run-time dispatch
/// `transfer_series_<theory>` on the radius.
pub(crate) fn series_kernels(g: &mut Graph, t: Theory) -> (Vec<Kernel>, TokenStream, Vec<String>) {
    let th = t.ident();
    let mut kernels = Vec::new();
    let mut notes = Vec::new();
    let mut arms = Vec::new();
    for (i, &rho) in SERIES_STEPS.iter().enumerate() {
        let (c, (nc, ns)) = series_variant(g, t, rho);
        let name = format!("transfer_series_{th}_{i}");
        notes.push(format!("rho <= {rho}: {nc} (cosh) and {ns} (sinhc) terms"));
        kernels.push(Kernel {
            name: name.clone(),
            doc: vec![format!(
                " Series coefficients `[ch0, ch1, sh0, sh1]` of the transfer matrix, {th} theory, for `|V| + sqrt|V^2 + W| <= {rho}`: {nc} (cosh) and {ns} (sinhc) Taylor terms, truncation < {:e}.",
                series::TRUNCATION
            )],
            params: quote!(v: f64, w: f64),
            ret: quote!([f64; 4]),
            inputs: vec![
                ("v".to_string(), quote!(v)),
                ("w".to_string(), quote!(w)),
                ("e1".to_string(), quote!(-2.0 * v)),
            ],
            named: vec![],
            output: Output::Array(c.to_vec()),
            complex: None,
            prelude: TokenStream::new(),
        });
        let f = ident(&name);
        let r = crate::emit::expr::float(rho);
        arms.push((r, quote!(#f(p.v, p.w))));
    }
    let last = arms.pop().map(|a| a.1).unwrap_or_default();
    let conds = arms.iter().map(|a| &a.0);
    let calls = arms.iter().map(|a| &a.1);
    let chain = quote!(#(if rho <= #conds { #calls } else)* { #last });
    let name = ident(&format!("transfer_series_{th}"));
    let doc = format!(" Series coefficients `[ch0, ch1, sh0, sh1]` of the transfer matrix, {th} theory: the variant with the fewest terms for the radius `|V| + sqrt|V^2 + W|` (see `SERIES_STEPS`).");
    let dispatch = quote! {
        #[doc = #doc]
        #[inline(always)]
        pub fn #name(p: &Invariants) -> [f64; 4] {
            let rho = p.v.abs() + p.disc.sqrt();
            #chain
        }
    };
    (kernels, dispatch, notes)
}

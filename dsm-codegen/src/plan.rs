//! The kernel plan: which kernels exist and how each is derived from the formula source.
//!
//! For every beam theory:
//! - `invariants_<theory>_<whirl>`: Eq. 6 and 10, specialised to the theory and the whirl;
//! - three regimes of the 4x4 forward matrix and of the normalised clamped-clamped
//!   determinant, each straight-line code:
//!   `transfer` (small arguments: the entire transfer matrix with generated series),
//!   `hyperbolic` (`W >= 0`: Eq. 17 in entire-function form, exponentially scaled) and, for
//!   Timoshenko, `trigonometric` (`W < 0`: the same form with `tau1 < 0`);
//! - one dispatch on the regime outside the kernels (`k4_<theory>`), the synchronous and
//!   general forward matrices `k4_<theory>_<whirl>` and the Eq. 31 8x8 matrices
//!   `k8_<theory>_<whirl>`.

use crate::emit::kernel::{emit, Kernel, KernelStats, Output};
use crate::emit::{expr::ident, render};
use crate::formulas::{FormulaError, FormulaSource, Value, SOURCE_PATH};
use crate::ir::{Func, Graph, Id};
use crate::passes::entire::{self, Roots};
use crate::passes::factor;
use crate::passes::prologue::{Prologue, SECTION_SYMBOLS};
use crate::passes::scaling;
use crate::passes::series::{self, Entire};
use crate::passes::speed_polynomial;
use crate::passes::theory::{self, Theory};
use crate::passes::whirl::{self, Whirl};
use proc_macro2::TokenStream;
use quote::quote;
use std::collections::HashMap;

/// The small-argument regime is used where `|V| + sqrt(|V^2 + W|) <= SERIES_RADIUS`
/// (a bound of `|tau1|, |tau2|`). Both neighbouring forms are exact to 1e-13 at the switch.
pub const SERIES_RADIUS: f64 = 4.0;

/// What can go wrong generating.
#[derive(Debug, thiserror::Error)]
pub enum GenerateError {
    #[error(transparent)]
    Formula(#[from] FormulaError),
    #[error("entire-function form of `{entry}`: {source}")]
    Entire {
        entry: String,
        source: entire::EntireError,
    },
    #[error("scaling of `{entry}` left exp(mu1)^{degree}")]
    Scaling { entry: String, degree: i32 },
    #[error("emitted code does not parse: {0}")]
    Syntax(#[from] syn::Error),
}

/// One generated source file.
#[derive(Debug, Clone)]
pub struct GeneratedFile {
    pub name: String,
    pub contents: String,
    /// Names of the kernels in it.
    pub kernels: Vec<String>,
}

pub(crate) fn syms(g: &mut Graph, names: &[&str]) -> HashMap<String, Value> {
    names
        .iter()
        .map(|n| (n.to_string(), Value::Scalar(g.sym(n))))
        .collect()
}

pub(crate) fn scalar(env: &HashMap<String, Value>, name: &str) -> Result<Id, GenerateError> {
    Ok(env
        .get(name)
        .ok_or_else(|| FormulaError::UnknownName(name.into()))?
        .scalar()?)
}

pub(crate) fn matrix(
    env: &HashMap<String, Value>,
    name: &str,
) -> Result<Vec<Vec<Id>>, GenerateError> {
    Ok(env
        .get(name)
        .ok_or_else(|| FormulaError::UnknownName(name.into()))?
        .matrix()?
        .clone())
}

pub(crate) fn map_matrix(
    m: &[Vec<Id>],
    mut f: impl FnMut(Id) -> Result<Id, GenerateError>,
) -> Result<Vec<Vec<Id>>, GenerateError> {
    m.iter()
        .map(|row| row.iter().map(|&x| f(x)).collect())
        .collect()
}

/// The paper's element in entire-function form: the 4x4 matrix and the determinant `d`
/// as `mu1^a mu2^b x`.
pub(crate) struct EntireElement {
    pub(crate) k: Vec<Vec<Id>>,
    pub(crate) d_powers: (i32, i32),
    pub(crate) d: Id,
}

fn entire_element(g: &mut Graph, src: &FormulaSource) -> Result<EntireElement, GenerateError> {
    let fe = src.set("forward_element")?;
    let out = fe.evaluate_symbolic(g)?;
    let layout = src.set("layout")?;
    let mut lin = HashMap::new();
    for n in &layout.inputs {
        lin.insert(n.clone(), out[n].clone());
    }
    let lo = layout.evaluate(g, &lin)?;
    let k = matrix(&lo, "k")?;
    let k = map_matrix(&k, |x| {
        entire::rewrite(g, x, Roots::FORWARD).map_err(|source| GenerateError::Entire {
            entry: "k".into(),
            source,
        })
    })?;
    let d = scalar(&out, "d")?;
    let (a, b, d) = entire::rewrite_with_powers(g, d, Roots::FORWARD).map_err(|source| {
        GenerateError::Entire {
            entry: "d".into(),
            source,
        }
    })?;
    Ok(EntireElement {
        k,
        d_powers: (a, b),
        d,
    })
}

/// The regimes of the element kernels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Regime {
    Transfer,
    Hyperbolic,
    Trigonometric,
}

impl Regime {
    fn ident(self) -> &'static str {
        match self {
            Regime::Transfer => "transfer",
            Regime::Hyperbolic => "hyperbolic",
            Regime::Trigonometric => "trigonometric",
        }
    }
    fn variant(self) -> TokenStream {
        match self {
            Regime::Transfer => quote!(Regime::Transfer),
            Regime::Hyperbolic => quote!(Regime::Hyperbolic),
            Regime::Trigonometric => quote!(Regime::Trigonometric),
        }
    }
}

pub(crate) fn invariant_inputs() -> Vec<(String, TokenStream)> {
    ["l", "ej", "m", "r", "c", "v", "w", "sigma", "disc"]
        .iter()
        .map(|n| {
            let i = ident(n);
            (n.to_string(), quote!(p.#i))
        })
        .collect()
}

/// `num/x` for a `num` that vanishes with `x` (`sin x / x`, the scaled `sinh x / x`), with the
/// removable singularity at `x = 0` taken branch-free: `(num + z)/(x + z)` with `z = 1` where
/// `x` is 0 (or subnormal) and `z = 0` elsewhere. Both calls stay unconditional, so the
/// compiler can fuse `sin` and `cos` of one argument into one `sincos`.
pub(crate) fn sinc_select(g: &mut Graph, num: Id, x: Id) -> Id {
    let (n, d) = sinc_parts(g, num, x);
    g.div(n, d)
}

/// The numerator and denominator `(num + z, x + z)` of [`sinc_select`], for a kernel that
/// folds the division into a common reciprocal.
pub(crate) fn sinc_parts(g: &mut Graph, num: Id, x: Id) -> (Id, Id) {
    let tiny = g.constant(f64::MIN_POSITIVE);
    let one = g.constant(1.0);
    let zero = g.constant(0.0);
    let z = g.select_ge(tiny, x, one, zero);
    (g.add(&[num, z]), g.add(&[x, z]))
}

/// The roots `tau1, tau2` of `t^2 + 2 V t - W = 0` without cancellation: the root of larger
/// magnitude from `V + sign(V) sqrt(V^2 + W)`, the other from the product `-W`.
fn stable_roots(g: &mut Graph, t: Theory) -> (Id, Id) {
    let (v, w) = (g.sym("v"), g.sym("w"));
    if t.v_vanishes() {
        let t1 = g.call(Func::Sqrt, w);
        return (t1, g.neg(t1));
    }
    let disc = g.sym("disc");
    let root = g.call(Func::Sqrt, disc);
    let sr = g.copysign(root, v);
    let s = g.add(&[v, sr]);
    let ws = g.div(w, s);
    let ms = g.neg(s);
    let zero = g.constant(0.0);
    let tau1 = g.select_ge(v, zero, ws, ms);
    let tau2 = g.select_ge(v, zero, ms, ws);
    (tau1, tau2)
}

pub(crate) struct Built {
    pub(crate) kernels: Vec<Kernel>,
    pub(crate) dispatch: Vec<TokenStream>,
}

/// The prepared (element-constant prologue) form of a kernel: the same outputs rewritten by
/// `pro`, reading the section constants and the prologue slots from `e: &ElementPrologue`; its
/// inputs are completed by [`finish_prepared`] once the theory's prologue is complete.
fn prepared(g: &mut Graph, pro: &mut Prologue, k: &Kernel, params: TokenStream) -> Kernel {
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
fn finish_prepared(pro: &Prologue, kernels: &mut [Kernel]) {
    for k in kernels.iter_mut().filter(|k| k.name.ends_with("_prepared")) {
        k.inputs.extend(pro.reads());
    }
}

fn build_theory(
    g: &mut Graph,
    src: &FormulaSource,
    el: &EntireElement,
    t: Theory,
) -> Result<Built, GenerateError> {
    let th = t.ident();
    let mut kernels = Vec::new();
    let mut dispatch = Vec::new();

    // The element-constant prologue (composite constants only where rounding may move).
    let mut pro = Prologue::new(g, t.has_shear());
    let mut prepared_kernels = Vec::new();

    // Invariants, per whirl.
    let inv = src.set("invariants")?;
    let inv_out = inv.evaluate_symbolic(g)?;
    let tsub = theory::invariant_substitutions(g, t);
    for w in Whirl::ALL {
        let wsub = whirl::substitutions(g, w);
        let mut fields = Vec::new();
        for name in ["l", "ej", "m", "r", "c", "v", "w", "sigma", "disc"] {
            let e = scalar(&inv_out, name)?;
            let e = g.substitute(e, &tsub);
            let e = g.substitute(e, &wsub);
            // The synchronous invariants of the theories with shear by powers of the speed
            // (a shorter chain to the transcendental calls; the shear-rigid theories keep
            // their arithmetic bit for bit, see `stiffness_set`).
            let e = if w != Whirl::General && t.has_shear() {
                speed_polynomial::in_speed_squared(g, e, "omega")
            } else {
                e
            };
            fields.push((name.to_string(), e));
        }
        let (params, inputs) = match w {
            Whirl::General => (
                quote!(s: &SectionConstants, lambda: f64, omega: f64),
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
        let whirl_doc = match w {
            Whirl::SynchronousForward => "synchronous forward whirl `lambda = omega` [rad/s]",
            Whirl::SynchronousBackward => "synchronous backward whirl `lambda = -omega` [rad/s]",
            Whirl::General => "whirl `lambda` [rad/s] at spin `omega` [rad/s]",
        };
        let kernel = Kernel {
            name: format!("invariants_{th}_{}", w.ident()),
            doc: vec![format!(
                " Eq. 6 and 10 (formula set `invariants`), {} theory, {whirl_doc}.",
                th
            )],
            params,
            ret: quote!(Invariants),
            inputs: input_reads,
            named: vec![],
            output: Output::Struct("Invariants".into(), fields),
            complex: None,
            prelude: TokenStream::new(),
        };
        if w == Whirl::General {
            let mut k = prepared(
                g,
                &mut pro,
                &kernel,
                quote!(e: &ElementPrologue, lambda: f64, omega: f64),
            );
            k.name = format!("invariants_{th}_prepared");
            prepared_kernels.push(k);
        }
        kernels.push(kernel);
    }

    // Element kernels, per regime.
    let esub = theory::element_substitutions(g, t);
    let k_t = map_matrix(&el.k, |x| Ok(g.substitute(x, &esub)))?;
    let d_t = g.substitute(el.d, &esub);
    let mut regimes = vec![Regime::Transfer, Regime::Hyperbolic];
    if t.admits_negative_w() {
        regimes.push(Regime::Trigonometric);
    }
    let (series_k, series_dispatch, _) = series_kernels(g, t);
    kernels.extend(series_k);
    dispatch.push(series_dispatch);
    for &rg in &regimes {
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
        let (k, delta, named) = match rg {
            Regime::Transfer => transfer_regime_from_symbols(g, src, t)?,
            Regime::Hyperbolic | Regime::Trigonometric => {
                closed_regime(g, t, rg, &k_t, d_t, el.d_powers)?
            }
        };
        let (k, delta, named) = factored(g, k, delta, named);
        let transfer_what = format!("small arguments, `|V| + sqrt|V^2 + W| <= SERIES_RADIUS`: transfer matrix with generated series (formula sets `transfer`, `{}`)", stiffness_set(t));
        let what: &str = match rg {
            Regime::Transfer => &transfer_what,
            Regime::Hyperbolic => "`W >= 0`: Eq. 14 and 17 (formula sets `forward_element`, `layout`) in entire-function form, scaled by `exp(-mu1)`",
            Regime::Trigonometric => "`W < 0` (above the shear cut-off): Eq. 17 in entire-function form with `tau1 < 0` (equal to the formula set `forward_element_w_negative`)",
        };
        if rg == Regime::Transfer {
            // The matrix from given series coefficients, so that a forward/backward pair can
            // compute both series first and then both matrices in one straight-line block.
            let with = format!("k4_{th}_transfer_with");
            kernels.push(Kernel {
                name: with.clone(),
                doc: vec![
                    format!(" Forward 4x4 dynamic stiffness, {th} theory, {what}, from the series coefficients `series = transfer_series_{th}(p)`."),
                    " DOFs `(Z0, Psi0, Z1, Psi1)`, docs/theory.md section 1 convention.".into(),
                ],
                params: quote!(p: &Invariants, series: &[f64; 4]),
                ret: quote!([[f64; 4]; 4]),
                inputs: inputs.clone(),
                named: named.clone(),
                output: Output::Matrix(k),
                complex: None,
                prelude: TokenStream::new(),
            });
            let last = kernels.len() - 1;
            let pk = prepared(
                g,
                &mut pro,
                &kernels[last],
                quote!(e: &ElementPrologue, p: &Invariants, series: &[f64; 4]),
            );
            prepared_kernels.push(pk);
            let (name, with, series) = (
                ident(&format!("k4_{th}_transfer")),
                ident(&with),
                ident(&format!("transfer_series_{th}")),
            );
            let doc = format!(" Forward 4x4 dynamic stiffness, {th} theory, {what}.");
            dispatch.push(quote! {
                #[doc = #doc]
                /// DOFs `(Z0, Psi0, Z1, Psi1)`, docs/theory.md section 1 convention.
                #[inline(always)]
                pub fn #name(p: &Invariants) -> [[f64; 4]; 4] {
                    #with(p, &#series(p))
                }
            });
        } else {
            kernels.push(Kernel {
                name: format!("k4_{th}_{}", rg.ident()),
                doc: vec![
                    format!(" Forward 4x4 dynamic stiffness, {th} theory, {what}."),
                    " DOFs `(Z0, Psi0, Z1, Psi1)`, docs/theory.md section 1 convention.".into(),
                ],
                params: quote!(p: &Invariants),
                ret: quote!([[f64; 4]; 4]),
                inputs: inputs.clone(),
                named: named.clone(),
                output: Output::Matrix(k),
                complex: None,
                prelude: TokenStream::new(),
            });
            let last = kernels.len() - 1;
            let pk = prepared(
                g,
                &mut pro,
                &kernels[last],
                quote!(e: &ElementPrologue, p: &Invariants),
            );
            prepared_kernels.push(pk);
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

    // The prologue kernel and the prepared kernels (its length is padded to the longest
    // theory's by `generate`).
    finish_prepared(&pro, &mut prepared_kernels);
    let mut section_reads: Vec<(String, TokenStream)> = SECTION_SYMBOLS
        .iter()
        .map(|n| {
            let i = ident(n);
            (n.to_string(), quote!(s.#i))
        })
        .collect();
    section_reads.push(("c".to_string(), quote!(s.shear_c)));
    kernels.push(Kernel {
        name: format!("prologue_{th}"),
        doc: vec![format!(" The element constants of the {th} prepared kernels (slots 0..5 the section constants `l, ej, rho_a, rho_j, shear_c`), computed once per element (`passes/prologue.rs`).")],
        params: quote!(s: &SectionConstants),
        ret: quote!(ElementPrologue),
        inputs: section_reads,
        named: vec![],
        output: Output::Array(pro.constants().to_vec()),
        complex: None,
        prelude: TokenStream::new(),
    });
    kernels.extend(prepared_kernels);
    let prep_arms = [Regime::Transfer, Regime::Hyperbolic, Regime::Trigonometric].map(|rg| {
        let v = rg.variant();
        if rg == Regime::Transfer {
            let f = ident(&format!("k4_{th}_transfer_with_prepared"));
            let series = ident(&format!("transfer_series_{th}"));
            quote!(#v => #f(e, p, &#series(p)))
        } else {
            let target = if regimes.contains(&rg) {
                rg
            } else {
                Regime::Hyperbolic
            };
            let f = ident(&format!("k4_{th}_{}_prepared", target.ident()));
            quote!(#v => #f(e, p))
        }
    });
    let k4_prep = ident(&format!("k4_{th}_prepared"));
    let pair_prep = ident(&format!("k4_{th}_pair_prepared"));
    let pair_into = ident(&format!("k4_{th}_pair_prepared_into"));
    let inv_prep = ident(&format!("invariants_{th}_prepared"));
    let with_prep = ident(&format!("k4_{th}_transfer_with_prepared"));
    let series_fn = ident(&format!("transfer_series_{th}"));
    let doc_kp = format!(" Forward 4x4 matrix of the {th} theory at the invariants `p` of the element with prologue `e` (`prologue_{th}`): dispatches on [`regime`].");
    let doc_pp = format!(" The forward and backward 4x4 matrices `(Kf(lambda, omega), Kf(-lambda, omega))` of the {th} element with prologue `e` (`prologue_{th}`), whirl `lambda` and spin `omega` [rad/s]: where both are in the transfer regime, both series first and then both matrices in one straight-line block.");
    let doc_into = format!(" `k4_{th}_pair_prepared` written into `kf`, `kb` (the same arithmetic, bit for bit): each branch stores its matrices in place, where a returned pair is built in a temporary and copied (~30 instructions an element, callgrind).");
    dispatch.push(quote! {
        #[doc = #doc_kp]
        #[inline(always)]
        pub fn #k4_prep(e: &ElementPrologue, p: &Invariants) -> [[f64; 4]; 4] {
            match regime(p) { #(#prep_arms),* }
        }
        #[doc = #doc_pp]
        #[inline(always)]
        pub fn #pair_prep(e: &ElementPrologue, lambda: f64, omega: f64) -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
            let pf = #inv_prep(e, lambda, omega);
            let pb = #inv_prep(e, -lambda, omega);
            if regime(&pf) == Regime::Transfer && regime(&pb) == Regime::Transfer {
                let sf = #series_fn(&pf);
                let sb = #series_fn(&pb);
                (#with_prep(e, &pf, &sf), #with_prep(e, &pb, &sb))
            } else {
                (#k4_prep(e, &pf), #k4_prep(e, &pb))
            }
        }
        #[doc = #doc_into]
        #[inline(always)]
        pub fn #pair_into(e: &ElementPrologue, lambda: f64, omega: f64, kf: &mut [[f64; 4]; 4], kb: &mut [[f64; 4]; 4]) {
            let pf = #inv_prep(e, lambda, omega);
            let pb = #inv_prep(e, -lambda, omega);
            if regime(&pf) == Regime::Transfer && regime(&pb) == Regime::Transfer {
                let sf = #series_fn(&pf);
                let sb = #series_fn(&pb);
                *kf = #with_prep(e, &pf, &sf);
                *kb = #with_prep(e, &pb, &sb);
            } else {
                *kf = #k4_prep(e, &pf);
                *kb = #k4_prep(e, &pb);
            }
        }
    });

    // Dispatch on the regime, outside the kernels.
    let arms = |prefix: &str| {
        let arms = [Regime::Transfer, Regime::Hyperbolic, Regime::Trigonometric].map(|rg| {
            let target = if regimes.contains(&rg) {
                rg
            } else {
                Regime::Hyperbolic
            };
            let f = ident(&format!("{prefix}_{th}_{}", target.ident()));
            let v = rg.variant();
            quote!(#v => #f(p))
        });
        quote!(#(#arms),*)
    };
    let k4_arms = arms("k4");
    let det_arms = arms("clamped_determinant");
    let k4 = ident(&format!("k4_{th}"));
    let det = ident(&format!("clamped_determinant_{th}"));
    let pair = ident(&format!("k4_{th}_pair"));
    let tr_with = ident(&format!("k4_{th}_transfer_with"));
    let tr_series = ident(&format!("transfer_series_{th}"));
    let doc_pair = format!(" The forward 4x4 matrices of the {th} theory at two sets of invariants (a forward and a backward whirl): where both are in the transfer regime, both series first and then both matrices in one straight-line block, so the two independent dependency chains overlap.");
    dispatch.push(quote! {
        #[doc = #doc_pair]
        #[inline(always)]
        pub fn #pair(pf: &Invariants, pb: &Invariants) -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
            if regime(pf) == Regime::Transfer && regime(pb) == Regime::Transfer {
                let sf = #tr_series(pf);
                let sb = #tr_series(pb);
                (#tr_with(pf, &sf), #tr_with(pb, &sb))
            } else {
                (#k4(pf), #k4(pb))
            }
        }
    });
    let doc_k4 = format!(
        " Forward 4x4 matrix of the {th} theory at the invariants `p`: dispatches on [`regime`]."
    );
    let doc_det = format!(" Normalised clamped-clamped determinant of the {th} theory: dispatches on [`regime`] (positive factor `exp(-mu1)` in the hyperbolic regime).");
    dispatch.push(quote! {
        #[doc = #doc_k4]
        #[inline(always)]
        pub fn #k4(p: &Invariants) -> [[f64; 4]; 4] {
            match regime(p) { #k4_arms }
        }
        #[doc = #doc_det]
        // Not `always`: the front door's `match` on the theory then calls one function per
        // theory instead of holding all of them in one (measured: the merged function was up to
        // 1.5x slower through a run-time theory, criterion).
        #[inline]
        pub fn #det(p: &Invariants) -> f64 {
            match regime(p) { #det_arms }
        }
    });
    for w in Whirl::ALL {
        let inv = ident(&format!("invariants_{th}_{}", w.ident()));
        let name4 = ident(&format!("k4_{th}_{}", w.ident()));
        let name8 = ident(&format!("k8_{th}_{}", w.ident()));
        let (params, fwd, bwd) = match w {
            Whirl::SynchronousForward => {
                let b = ident(&format!("invariants_{th}_sync_backward"));
                (
                    quote!(s: &SectionConstants, omega: f64),
                    quote!(#inv(s, omega)),
                    quote!(#b(s, omega)),
                )
            }
            Whirl::SynchronousBackward => {
                let f = ident(&format!("invariants_{th}_sync_forward"));
                (
                    quote!(s: &SectionConstants, omega: f64),
                    quote!(#inv(s, omega)),
                    quote!(#f(s, omega)),
                )
            }
            Whirl::General => (
                quote!(s: &SectionConstants, lambda: f64, omega: f64),
                quote!(#inv(s, lambda, omega)),
                quote!(#inv(s, -lambda, omega)),
            ),
        };
        let d4 = format!(
            " Forward 4x4 matrix `Kf`, {th} theory, {}.",
            w.ident().replace('_', " ")
        );
        let d8 = format!(" Eq. 31 8x8 real-plane matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`, {th} theory, {}: from `Kf = K(lambda)` and the backward `Kb = K(-lambda)`.", w.ident().replace('_', " "));
        if w == Whirl::General {
            // The 8x8 through the prologue: bit for bit what the element cache computes. The
            // single 4x4 keeps the unprepared arithmetic (the complex-form response, which
            // uses it, sits near its backward-error test bar at one point; BENCHMARKS.md, "Kernel
            // rounding and the stepped-rotor response"); its prepared twin is `k4_<theory>_general_prepared`.
            let pro_fn = ident(&format!("prologue_{th}"));
            let name4p = ident(&format!("k4_{th}_general_prepared"));
            let d4p = format!(" Forward 4x4 matrix `Kf`, {th} theory, general, of the element with prologue `e` (`prologue_{th}`): bit for bit the first matrix of `k4_{th}_pair_prepared`.");
            dispatch.push(quote! {
                // `inline`, not `always`: see the determinant dispatch above.
                #[doc = #d4]
                #[inline]
                pub fn #name4(#params) -> [[f64; 4]; 4] {
                    #k4(&#fwd)
                }
                #[doc = #d4p]
                #[inline]
                pub fn #name4p(e: &ElementPrologue, lambda: f64, omega: f64) -> [[f64; 4]; 4] {
                    #k4_prep(e, &#inv_prep(e, lambda, omega))
                }
                #[doc = #d8]
                #[inline]
                pub fn #name8(#params) -> [[Complex64; 8]; 8] {
                    let (kf, kb) = #pair_prep(&#pro_fn(s), lambda, omega);
                    anisotropic(&kf, &kb)
                }
            });
            continue;
        }
        dispatch.push(quote! {
            // `inline`, not `always`: see the determinant dispatch above.
            #[doc = #d4]
            #[inline]
            pub fn #name4(#params) -> [[f64; 4]; 4] {
                #k4(&#fwd)
            }
            #[doc = #d8]
            #[inline]
            pub fn #name8(#params) -> [[Complex64; 8]; 8] {
                let (kf, kb) = #pair(&#fwd, &#bwd);
                anisotropic(&kf, &kb)
            }
        });
    }
    Ok(Built { kernels, dispatch })
}

pub(crate) type RegimeForms = (Vec<Vec<Id>>, Id, Vec<(String, Id)>);

/// The forms of a regime with the common factors of their sums taken out
/// ([`crate::passes::factor`]).
pub(crate) fn factored(
    g: &mut Graph,
    k: Vec<Vec<Id>>,
    delta: Id,
    named: Vec<(String, Id)>,
) -> RegimeForms {
    let mut memo = HashMap::new();
    let k = k
        .iter()
        .map(|row| {
            row.iter()
                .map(|&x| factor::factor(g, x, &mut memo))
                .collect()
        })
        .collect();
    let delta = factor::factor(g, delta, &mut memo);
    let named = named
        .into_iter()
        .map(|(n, id)| (n, factor::factor(g, id, &mut memo)))
        .collect();
    (k, delta, named)
}

/// The closed regimes: entire-function form, scaled (W >= 0) or trigonometric (W < 0).
fn closed_regime(
    g: &mut Graph,
    t: Theory,
    rg: Regime,
    k: &[Vec<Id>],
    d: Id,
    d_powers: (i32, i32),
) -> Result<RegimeForms, GenerateError> {
    let (tau1, tau2) = stable_roots(g, t);
    let mut named = vec![("tau1".to_string(), tau1), ("tau2".to_string(), tau2)];
    let mut subst: HashMap<String, Id> = HashMap::new();
    subst.insert(entire::TAU1.into(), tau1);
    subst.insert(entire::TAU2.into(), tau2);
    // Second root: mu2 = sqrt(-tau2) (mu2 = mu1 for Euler-Bernoulli).
    let mt2 = g.neg(tau2);
    let mu2 = g.call(Func::Sqrt, mt2);
    named.push(("mu2".into(), mu2));
    let c2 = g.call(Func::Cos, mu2);
    let sin2 = g.call(Func::Sin, mu2);
    let s2 = sinc_select(g, sin2, mu2);
    let s2_parts = sinc_parts(g, sin2, mu2);
    named.push(("c2".into(), c2));
    named.push(("s2".into(), s2));
    subst.insert(entire::C2.into(), c2);
    subst.insert(entire::S2.into(), s2);
    // F = tau1 + sigma and G = tau2 + sigma (f = F/(l mu1), g = G/(l mu2)) cancel badly in
    // short, shear-dominated elements; with U = sigma/2 - l^2 r/(2 EJ) and R = sqrt(V^2 + W)
    // they are U + R and U - R, and F G = -l^4 m/EJ exactly: take the one without
    // cancellation and the other from the product.
    let k: Vec<Vec<Id>> = if t.has_shear() {
        let (sigma, tau1s, tau2s) = (g.sym("sigma"), g.sym(entire::TAU1), g.sym(entire::TAU2));
        let f_node = g.add(&[tau1s, sigma]);
        let g_node = g.add(&[tau2s, sigma]);
        let (f_sym, g_sym) = (g.sym("big_f"), g.sym("big_g"));
        let map: HashMap<Id, Id> = [(f_node, f_sym), (g_node, g_sym)].into_iter().collect();
        map_matrix(k, |x| Ok(g.replace_nodes(x, &map)))?
    } else {
        k.to_vec()
    };
    let d = if t.has_shear() {
        let (sigma, tau1s, tau2s) = (g.sym("sigma"), g.sym(entire::TAU1), g.sym(entire::TAU2));
        let f_node = g.add(&[tau1s, sigma]);
        let g_node = g.add(&[tau2s, sigma]);
        let map: HashMap<Id, Id> = [(f_node, g.sym("big_f")), (g_node, g.sym("big_g"))]
            .into_iter()
            .collect();
        g.replace_nodes(d, &map)
    } else {
        d
    };
    if t.has_shear() {
        let (sigma, l, r, ej, m) = (
            g.sym("sigma"),
            g.sym("l"),
            g.sym("r"),
            g.sym("ej"),
            g.sym("m"),
        );
        let half = g.constant(0.5);
        let mhalf = g.constant(-0.5);
        let l2 = g.pow(l, 2);
        let iej = g.pow(ej, -1);
        let a = g.mul(&[half, sigma]);
        let b = g.mul(&[mhalf, l2, r, iej]);
        let u = g.add(&[a, b]);
        let disc = g.sym("disc");
        let root = g.call(Func::Sqrt, disc);
        let l4 = g.pow(l, 4);
        let prod = g.mul(&[l4, m, iej]);
        let mprod = g.neg(prod);
        let upr = g.add(&[u, root]);
        let umr = g.sub(u, root);
        let zero = g.constant(0.0);
        // The sum without cancellation, then the other from the product: one division.
        let good = g.select_ge(u, zero, upr, umr);
        let other = g.div(mprod, good);
        let big_f = g.select_ge(u, zero, good, other);
        let big_g = g.select_ge(u, zero, other, good);
        named.push(("big_f".into(), big_f));
        named.push(("big_g".into(), big_g));
        subst.insert("big_f".into(), big_f);
        subst.insert("big_g".into(), big_g);
    }
    let (k, delta_core) = match rg {
        Regime::Hyperbolic => {
            let mu1 = g.call(Func::Sqrt, tau1);
            named.push(("mu1".into(), mu1));
            let mmu = g.neg(mu1);
            let em = g.call(Func::Expm1, mmu);
            let one = g.constant(1.0);
            let q = g.add(&[one, em]);
            let qq = g.mul(&[q, q]);
            let half = g.constant(0.5);
            let c1h_sum = g.add(&[one, qq]);
            let c1h = g.mul(&[half, c1h_sum]);
            // 1 - exp(-2 mu1) = -em (2 + em), without cancellation at small mu1.
            let two = g.constant(2.0);
            let em2 = g.add(&[two, em]);
            let mhalf = g.constant(-0.5);
            let num = g.mul(&[mhalf, em, em2]);
            let s1h = sinc_select(g, num, mu1);
            let s1h_parts = sinc_parts(g, num, mu1);
            named.push(("q".into(), q));
            named.push(("c1h".into(), c1h));
            named.push(("s1h".into(), s1h));
            subst.insert(scaling::C1_SCALED.into(), c1h);
            subst.insert(scaling::S1_SCALED.into(), s1h);
            subst.insert(scaling::Q.into(), q);
            let k = map_matrix(&k, |x| {
                let (deg, y) = scaling::scale(g, x, entire::C1, entire::S1);
                if deg != 0 {
                    return Err(GenerateError::Scaling {
                        entry: "k".into(),
                        degree: deg,
                    });
                }
                Ok(g.substitute(y, &subst))
            })?;
            let (_deg, dd) = scaling::scale(g, d, entire::C1, entire::S1);
            // Rayleigh: no shear, `sigma = 0`, so `F = tau1`, `G = tau2` exactly (and no
            // cancellation: `F - G = 2 sqrt(V^2 + W)`); the same one-reciprocal form.
            let k = if t.has_shear() || t == Theory::Rayleigh {
                let fg = if t.has_shear() {
                    (subst["big_f"], subst["big_g"])
                } else {
                    (tau1, tau2)
                };
                let parts = HyperbolicParts {
                    big_f: fg.0,
                    big_g: fg.1,
                    tau1,
                    tau2,
                    q,
                    c1h,
                    s1h: s1h_parts,
                    c2,
                    s2: s2_parts,
                };
                hyperbolic_shared_factors(g, &parts)
            } else {
                k
            };
            (k, g.substitute(dd, &subst))
        }
        _ => {
            let mt1 = g.neg(tau1);
            let m1 = g.call(Func::Sqrt, mt1);
            named.push(("m1".into(), m1));
            let c1 = g.call(Func::Cos, m1);
            let sin1 = g.call(Func::Sin, m1);
            let s1 = sinc_select(g, sin1, m1);
            let s1_parts = sinc_parts(g, sin1, m1);
            named.push(("c1".into(), c1));
            named.push(("s1".into(), s1));
            subst.insert(entire::C1.into(), c1);
            subst.insert(entire::S1.into(), s1);
            let k = if t.has_shear() {
                // Unscaled: cosh(mu1) = cos(m1), sinh(mu1)/mu1 = sin(m1)/m1, q = 1.
                let parts = HyperbolicParts {
                    big_f: subst["big_f"],
                    big_g: subst["big_g"],
                    tau1,
                    tau2,
                    q: g.constant(1.0),
                    c1h: c1,
                    s1h: s1_parts,
                    c2,
                    s2: s2_parts,
                };
                hyperbolic_shared_factors(g, &parts)
            } else {
                map_matrix(&k, |x| Ok(g.substitute(x, &subst)))?
            };
            (k, g.substitute(d, &subst))
        }
    };
    // Delta = det(B) EJ^2 / l^4 = (mu1 mu2 D) EJ / (l^3 m (tau1 - tau2)^2), from
    // det B = l mu1 mu2 D / (EJ m (tau1 - tau2)^2); `d` was `mu1^a mu2^b x` with a = b = -1.
    assert_eq!(d_powers, (-1, -1), "D carries 1/(mu1 mu2)");
    let (ej, l, m) = (g.sym("ej"), g.sym("l"), g.sym("m"));
    let diff = g.sub(tau1, tau2);
    let diff2 = g.pow(diff, 2);
    let l3 = g.pow(l, 3);
    let den = g.mul(&[l3, m, diff2]);
    let num = g.mul(&[delta_core, ej]);
    let delta = g.div(num, den);
    Ok((k, delta, named))
}

/// The values the closed-form element of the theories with shear is built from:
/// `F = tau1 + sigma`, `G = tau2 + sigma` (no cancellation), the roots, `q = exp(-mu1)`, the
/// scaled `c1h = cosh(mu1) q`, `s1h = sinh(mu1) q / mu1`, and `c2 = cos mu2`,
/// `s2 = sin(mu2) / mu2`, the two quotients as (numerator, denominator) pairs of
/// [`sinc_parts`]. The trigonometric regime (`W < 0`, `mu1 = i m1`) takes `q = 1`,
/// `c1h = cos m1`, `s1h = sin(m1) / m1`.
pub(crate) struct HyperbolicParts {
    pub(crate) big_f: Id,
    pub(crate) big_g: Id,
    pub(crate) tau1: Id,
    pub(crate) tau2: Id,
    pub(crate) q: Id,
    pub(crate) c1h: Id,
    pub(crate) s1h: (Id, Id),
    pub(crate) c2: Id,
    pub(crate) s2: (Id, Id),
}

/// The scaled hyperbolic element of the theories with shear (and of Rayleigh, with `F = tau1`,
/// `G = tau2`) with its shared factors bound once
/// (`Func::Bind`): the same algebra as the entire-function form of Eq. 14 and 17 after scaling
/// (the six distinct entries over the one denominator
/// `2 F G (c1h c2 - q) + s1h s2 (-tau2 F^2 - tau1 G^2)`), but without the flattening of
/// products that made every entry recompute `s1h s2`, `F s1h`, `G s2` and its scale factor in
/// its own factor order, and with the denominators `d1, d2` of `s1h, s2` folded into the one
/// reciprocal (entries and denominator times `d1 d2`: one division after the calls instead of
/// three, two of them in sequence on the latency chain). `K = [[k00, k01, k02, k03], [k01, k11, -k03, k13],
/// [k02, -k03, k00, -k01], [k03, k13, -k01, k11]]` (reciprocity and mirror symmetry).
fn hyperbolic_shared_factors(g: &mut Graph, p: &HyperbolicParts) -> Vec<Vec<Id>> {
    let bind = |g: &mut Graph, x: Id| g.call(Func::Bind, x);
    let (f, gg) = (p.big_f, p.big_g);
    let (ej, l) = (g.sym("ej"), g.sym("l"));
    // `s1h = n1/d1`, `s2 = n2/d2`: every entry and the denominator are taken times
    // `d1 d2`, so the two quotients join the one reciprocal (one division after the calls, not
    // three on the dependency chain); `S1 = s1h d1 d2 = n1 d2`, `S2 = n2 d1`, `S12 = n1 n2`.
    let ((n1, d1), (n2, d2)) = (p.s1h, p.s2);
    let x = g.mul(&[n1, d2]);
    let s1 = bind(g, x);
    let x = g.mul(&[n2, d1]);
    let s2 = bind(g, x);
    let x = g.mul(&[d1, d2]);
    let dd = bind(g, x);
    let ch = bind(g, p.c1h);
    let (q, c2) = (p.q, p.c2);
    // Products shared by two entries each.
    let x = g.mul(&[f, s1]);
    let fs1 = bind(g, x);
    let x = g.mul(&[gg, s2]);
    let gs2 = bind(g, x);
    let x = g.mul(&[gg, p.tau1, s1]);
    let gt1s1 = bind(g, x);
    let x = g.mul(&[f, p.tau2, s2]);
    let ft2s2 = bind(g, x);
    let x = g.mul(&[n1, n2]);
    let s12 = bind(g, x);
    // (c1h c2 - q) d1 d2: the scaled cosh(mu1) cos(mu2) - 1.
    let x = g.mul(&[ch, c2]);
    let x = g.sub(x, q);
    let x = bind(g, x);
    let x = g.mul(&[x, dd]);
    let cc = bind(g, x);
    // The denominator and its one reciprocal.
    let two = g.constant(2.0);
    let fgp = g.mul(&[f, gg]);
    let fg = bind(g, fgp);
    let f2 = g.mul(&[p.tau2, f, f]);
    let g2 = g.mul(&[p.tau1, gg, gg]);
    let x = g.add(&[f2, g2]);
    let x = g.neg(x);
    let nn = bind(g, x);
    // `2 F G cc` as `c1h (2 F G d1 d2 c2) - q (2 F G d1 d2)` and `S12 N` as `n1 (n2 N)`: the
    // factors known before `exp_m1` returns grouped first, so the chain from its result to the
    // reciprocal is five operations, not nine (the same rounding class: one product reordered).
    let x = g.mul(&[two, fg, dd]);
    let pre = bind(g, x);
    let x = g.mul(&[pre, c2]);
    let pc2 = bind(g, x);
    let x = g.mul(&[ch, pc2]);
    let y = g.mul(&[q, pre]);
    let a = g.sub(x, y);
    let x = g.mul(&[n2, nn]);
    let n2n = bind(g, x);
    let b = g.mul(&[n1, n2n]);
    let den = g.add(&[a, b]);
    let rd = g.pow(den, -1);
    let rd = bind(g, rd);
    let x = g.sub(f, gg);
    let dfg = bind(g, x);
    // The four scale factors `ej (F - G)^a (F G)^b / l^n`, known before the calls; the
    // reciprocal is the last factor of every entry (one product after the division).
    let li = |g: &mut Graph, n: i32| g.pow(l, -n);
    let l3 = li(g, 3);
    let l2 = li(g, 2);
    let l1 = li(g, 1);
    let x = g.mul(&[fg, dfg, ej, l3]);
    let sc3 = bind(g, x);
    let x = g.mul(&[fg, ej, l2]);
    let sc2 = bind(g, x);
    let x = g.mul(&[fg, dfg, ej, l2]);
    let sc2d = bind(g, x);
    let x = g.mul(&[dfg, ej, l1]);
    let sc1 = bind(g, x);
    // The six distinct entries.
    let m = |g: &mut Graph, a: Id, b: Id| g.mul(&[a, b]);
    let entry = |g: &mut Graph, sc: Id, inner: Id| {
        let x = g.mul(&[sc, inner]);
        let x = bind(g, x);
        g.mul(&[x, rd])
    };
    let t_a = m(g, gs2, ch);
    let t_b = m(g, fs1, c2);
    let i00 = g.sub(t_a, t_b);
    let k00 = entry(g, sc3, i00);
    let fpg = g.add(&[f, gg]);
    let t_a = m(g, fpg, cc);
    let f1 = g.mul(&[p.tau2, f]);
    let g1 = g.mul(&[p.tau1, gg]);
    let x = g.add(&[f1, g1]);
    let t12 = bind(g, x);
    let t_b = m(g, s12, t12);
    let i01 = g.sub(t_b, t_a);
    let k01 = entry(g, sc2, i01);
    let t_a = m(g, gs2, q);
    let i02 = g.sub(fs1, t_a);
    let k02 = entry(g, sc3, i02);
    let t_a = m(g, q, c2);
    let i03 = g.sub(t_a, ch);
    let i03 = bind(g, i03);
    let i03 = m(g, i03, dd);
    let k03 = entry(g, sc2d, i03);
    let t_a = m(g, gt1s1, c2);
    let t_b = m(g, ft2s2, ch);
    let i11 = g.sub(t_a, t_b);
    let k11 = entry(g, sc1, i11);
    let t_a = m(g, ft2s2, q);
    let i13 = g.sub(t_a, gt1s1);
    let k13 = entry(g, sc1, i13);
    let (mk01, mk03) = (g.neg(k01), g.neg(k03));
    vec![
        vec![k00, k01, k02, k03],
        vec![k01, k11, mk03, k13],
        vec![k02, mk03, k00, mk01],
        vec![k03, k13, mk01, k11],
    ]
}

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
fn transfer_regime_from_symbols(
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
fn series_kernels(g: &mut Graph, t: Theory) -> (Vec<Kernel>, TokenStream, Vec<String>) {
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

fn anisotropic_combination(
    g: &mut Graph,
    src: &FormulaSource,
) -> Result<TokenStream, GenerateError> {
    let set = src.set("anisotropic")?;
    let mut kf = Vec::new();
    let mut kb = Vec::new();
    for i in 0..4 {
        kf.push(
            (0..4)
                .map(|j| g.sym(&format!("kf{i}{j}")))
                .collect::<Vec<_>>(),
        );
        kb.push(
            (0..4)
                .map(|j| g.sym(&format!("kb{i}{j}")))
                .collect::<Vec<_>>(),
        );
    }
    let inputs = [
        ("kf".to_string(), Value::Matrix(kf)),
        ("kb".to_string(), Value::Matrix(kb)),
    ]
    .into_iter()
    .collect();
    let out = set.evaluate(g, &inputs)?;
    let sum = matrix(&out, "k_xx")?;
    let diff = matrix(&out, "k_xy_over_i")?;
    // Every entry written once into an array literal: no zero-initialised 1 KiB result.
    let mut stmts = TokenStream::new();
    let mut cell: Vec<Vec<TokenStream>> = vec![vec![TokenStream::new(); 8]; 8];
    for i in 0..4 {
        for j in 0..4 {
            let sum_e = index_expr(g, sum[i][j]);
            let diff_e = index_expr(g, diff[i][j]);
            let kxx = ident(&format!("kxx{i}{j}"));
            let kxy = ident(&format!("kxy{i}{j}"));
            stmts.extend(quote! {
                let #kxx = #sum_e;
                let #kxy = #diff_e;
            });
            cell[i][j] = quote!(Complex64::new(#kxx, 0.0));
            cell[i + 4][j + 4] = quote!(Complex64::new(#kxx, 0.0));
            cell[i][j + 4] = quote!(Complex64::new(0.0, #kxy));
            cell[i + 4][j] = quote!(Complex64::new(0.0, -#kxy));
        }
    }
    let rows = cell.iter().map(|row| quote!([#(#row),*]));
    Ok(quote! {
        /// Eq. 31 (formula set `anisotropic`): `K11 = K22 = (Kf + Kb)/2`, `K12 = -K21 = (i/2)(Kf - Kb)`,
        /// DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`; `U* diag(Kf, Kb) U` with a unitary `U`,
        /// Hermitian for real `lambda`.
        #[inline(always)]
        #[allow(clippy::all, unused_parens)]
        pub fn anisotropic(kf: &[[f64; 4]; 4], kb: &[[f64; 4]; 4]) -> [[Complex64; 8]; 8] {
            #stmts
            [#(#rows),*]
        }
    })
}

pub(crate) fn lit(i: usize) -> proc_macro2::Literal {
    proc_macro2::Literal::usize_unsuffixed(i)
}

/// Prints a combination of the symbols `kfIJ`, `kbIJ` as indexing expressions.
pub(crate) fn index_expr(g: &Graph, id: Id) -> TokenStream {
    use crate::ir::Node;
    match g.node(id) {
        Node::Sym(s) => {
            let arr = ident(&s[..2]);
            let i = lit(s[2..3].parse().unwrap_or(0));
            let j = lit(s[3..4].parse().unwrap_or(0));
            quote!(#arr[#i][#j])
        }
        Node::Const(b) => crate::emit::expr::float(f64::from_bits(*b)),
        Node::Add(ts) => {
            let ts: Vec<TokenStream> = ts.iter().map(|&t| index_expr(g, t)).collect();
            let first = &ts[0];
            let rest = &ts[1..];
            quote!((#first #(+ #rest)*))
        }
        Node::Mul(fs) => {
            let fs: Vec<TokenStream> = fs.iter().map(|&t| index_expr(g, t)).collect();
            let first = &fs[0];
            let rest = &fs[1..];
            quote!((#first #(* #rest)*))
        }
        _ => quote!(compile_error!("unsupported node in the Eq. 31 combination")),
    }
}

/// Generates every kernel: the files dsm-runtime includes.
pub fn generate() -> Result<Vec<GeneratedFile>, GenerateError> {
    let src = FormulaSource::load()?;
    let mut g = Graph::new();
    let el = entire_element(&mut g, &src)?;
    let mut items = TokenStream::new();
    let mut names = Vec::new();
    let mut stats: Vec<(String, KernelStats)> = Vec::new();
    let rho = SERIES_RADIUS;
    let n_cosh = series::terms_needed(Entire::Cosh, rho);
    let n_sinhc = series::terms_needed(Entire::Sinhc, rho);
    let rho_lit = crate::emit::expr::float(rho);
    let n_steps = lit(SERIES_STEPS.len());
    let steps = SERIES_STEPS.iter().map(|&r| crate::emit::expr::float(r));
    items.extend(quote! {
        /// `a * b + c`: one fused multiply-add (one rounding) where the target has FMA, the
        /// two operations elsewhere (libm's software `fma` would cost a call).
        #[inline(always)]
        fn fma(a: f64, b: f64, c: f64) -> f64 {
            #[cfg(target_feature = "fma")]
            {
                a.mul_add(b, c)
            }
            #[cfg(not(target_feature = "fma"))]
            {
                a * b + c
            }
        }

        /// Radius of the small-argument regime: `|V| + sqrt|V^2 + W|` bounds `|tau1|, |tau2|`.
        pub const SERIES_RADIUS: f64 = #rho_lit;
        /// Radii of the series variants of the real transfer regime, smallest first
        /// (`transfer_series_<theory>_<i>` is exact to 1e-19 up to `SERIES_STEPS[i]`).
        pub const SERIES_STEPS: [f64; #n_steps] = [#(#steps),*];

        /// The regime of the element formulas at the invariants `p`: the single dispatch
        /// outside the straight-line kernels.
        #[inline(always)]
        pub fn regime(p: &Invariants) -> Regime {
            let rho = p.v.abs() + p.disc.sqrt();
            if rho <= SERIES_RADIUS {
                Regime::Transfer
            } else if p.w >= 0.0 {
                Regime::Hyperbolic
            } else {
                Regime::Trigonometric
            }
        }
    });
    items.extend(anisotropic_combination(&mut g, &src)?);
    let mut theories = Vec::new();
    for t in Theory::ALL {
        theories.push(build_theory(&mut g, &src, &el, t)?);
    }
    // One prologue type for all theories: the longest, the others padded with zeros.
    let is_prologue = |k: &Kernel| k.name.starts_with("prologue_");
    let prologue_len = theories
        .iter()
        .flat_map(|b| b.kernels.iter().filter(|k| is_prologue(k)))
        .map(|k| match &k.output {
            Output::Array(v) => v.len(),
            _ => 0,
        })
        .max()
        .unwrap_or(0);
    let zero = g.constant(0.0);
    for b in &mut theories {
        for k in b.kernels.iter_mut().filter(|k| is_prologue(k)) {
            if let Output::Array(v) = &mut k.output {
                v.resize(prologue_len, zero);
            }
        }
    }
    let n_prologue = lit(prologue_len);
    items.extend(quote! {
        /// Length of an [`ElementPrologue`].
        pub const PROLOGUE_LEN: usize = #n_prologue;
        /// The element constants of one element, computed once (`prologue_<theory>(s)`) and
        /// read by the prepared kernels at every speed point; slots 0..5 are the section
        /// constants `l, ej, rho_a, rho_j, shear_c`.
        pub type ElementPrologue = [f64; PROLOGUE_LEN];
    });
    for built in theories {
        for k in &built.kernels {
            let (ts, st) = emit(&g, k);
            items.extend(ts);
            names.push(k.name.clone());
            stats.push((k.name.clone(), st));
        }
        for d in built.dispatch {
            items.extend(d);
        }
    }
    items.extend(crate::complex_plan::complex_items(&mut g, &src)?);
    for t in Theory::ALL {
        let built = crate::complex_plan::build_theory_complex(&mut g, &src, &el, t)?;
        for k in &built.kernels {
            let (ts, st) = emit(&g, k);
            items.extend(ts);
            names.push(k.name.clone());
            stats.push((k.name.clone(), st));
        }
        for d in built.dispatch {
            items.extend(d);
        }
    }
    let mut header = String::new();
    header.push_str("@generated by dsm-codegen from ");
    header.push_str(SOURCE_PATH);
    header.push_str(". Do not edit: change the formulas or the generator.\n\n");
    header.push_str("Source formulas: Raffa & Vatta (1996) Eq. 6 and 10 (invariants V, W, sigma), Eq. 14 and 17\n");
    header.push_str(
        "(forward element, docs/theory.md section 3 with its corrections), the W < 0 real form, the\n",
    );
    header.push_str(
        "first-order field equations (transfer matrix) and Eq. 31 (8x8 anisotropic element).\n\n",
    );
    header.push_str(
        "Passes: theory specialisation (euler-bernoulli, shear, rayleigh, timoshenko) and whirl\n",
    );
    header.push_str("specialisation (sync forward lambda = omega, sync backward lambda = -omega, general) with\n");
    header.push_str("constant folding; entire-function form in tau1 = mu1^2, tau2 = -mu2^2 (no 1/mu1: exact at\n");
    header.push_str("W = 0); exponential scaling by exp(-mu1) (no overflow, no cancellation of large terms, up to\n");
    header.push_str(
        "mu1 = 1000 and beyond); small-argument regime by the transfer matrix with series of ",
    );
    header.push_str(&format!(
        "{n_cosh} (cosh) and\n{n_sinhc} (sinhc) terms, truncation < {:e} absolute (phi0, phi1 >= 0.1 on the regime, so\n< 1e-18 relative); ",
        series::TRUNCATION
    ));
    header.push_str("the real kernels pick at run time the shortest of the variants\n");
    let mut steps = Vec::new();
    for &r in &SERIES_STEPS {
        steps.push(format!(
            "rho <= {r}: {}/{} terms",
            if r <= 1.0 {
                series::terms_needed_small(Entire::Cosh, r)
            } else {
                n_cosh
            },
            if r <= 1.0 {
                series::terms_needed_small(Entire::Sinhc, r)
            } else {
                n_sinhc
            }
        ));
    }
    header.push_str(&format!(
        "({}), each with the same proven bound (tail < twice its first term,\n`transfer_series_<theory>`); ",
        steps.join(", ")
    ));
    header.push_str("the transfer stiffness of the theories with shear from the top half of the transfer matrix\n(symmetry and mirror symmetry, `stiffness_from_transfer_symmetric`; the shear-rigid theories keep\n`C - D B^-1 A`, whose rounding the stepped-rotor Rayleigh response needs); ");
    header.push_str("for the theories with shear the series by Horner's rule modulo the characteristic polynomial\n(`series::horner_coefficients_terms`, same polynomials) and an element-constant prologue\n(passes/prologue.rs: `prologue_<theory>(s)` computed once per element, read by the `*_prepared`\ngeneral-whirl kernels; identity for the shear-rigid theories); ");
    header.push_str("the closed-form (hyperbolic, trigonometric) elements of the theories with shear, and the hyperbolic\nRayleigh element (`F = tau1`, `G = tau2`), as six distinct entries over one reciprocal of the denominator (the denominators of s1h, s2 folded into it),\ntheir shared factors (`F s1h`, `G s2`, `s1h s2`, the scale factors) bound once (`plan::hyperbolic_shared_factors`, `Func::Bind`, exact algebra);\n");
    header.push_str("the synchronous invariants of the theories with shear by powers of omega^2 with bound\nelement-constant coefficients (passes/speed_polynomial.rs: a shorter chain to the calls);\n");
    header.push_str("common factors out of sums (passes/factor.rs, exact algebra);\n");
    header.push_str("in the real kernels, a sum's product terms as fused multiply-adds (`fma(a, b, c)`: one\nrounding where the target has FMA, `a * b + c` elsewhere; emit/expr.rs `fused_sum`);\n");
    header.push_str("common-subexpression elimination by hash-consing; one reciprocal per divided input (`inv_l`,\n");
    header.push_str(
        "`inv_ej`); products print their most shared factors first (real before complex);\n",
    );
    header.push_str("regime kernels `#[inline(always)]` into one function per theory and whirl;\n");
    header.push_str("emission with quote and prettyplease.\n\n");
    header.push_str(&format!(
        "Regimes: transfer where |V| + sqrt|V^2 + W| <= {rho}, else hyperbolic (W >= 0) or trigonometric\n"
    ));
    header.push_str("(W < 0, Timoshenko only). The choice is one dispatch outside the kernels (`regime`); inside,\n");
    header.push_str("the code is straight-line (the transfer regime first picks its series variant on rho): the only\nconditionals are value selects (stable quadratic roots,\n");
    header.push_str("sin(x)/x at x = 0).\n\n");
    header.push_str(
        "Accuracy: norm-wise relative error max|dK|/max|K| <= 1e-12 against an independent\n",
    );
    header.push_str("arbitrary-precision transfer-matrix evaluation (dsm-runtime/src/reference/transfer.rs) on\n");
    header.push_str("~3100 points: all theories, mu from 1e-6 to 1e3, l from 0.001 to 30 diameters, both signs of\n");
    header.push_str("W and across W = 0, lambda = 0 and lambda -> 0 (dsm-runtime/tests/kernel_accuracy.rs). Near a\n");
    header.push_str("pole, where the condition number kappa of K in (lambda, omega, l) exceeds 1e3, the bar is\n");
    header.push_str("1e-12 kappa/1e3: no f64 evaluation can do better. No NaN; infinity only exactly at a pole.\n\n");
    header.push_str("Complex kernels (`*_complex`, damped whirl): the same formulas, IR and passes emitted once more\n");
    header.push_str("with Complex64 arithmetic for complex lambda, real omega (analytic continuation, docs/theory.md\n");
    header.push_str("section 4; Kb = K(-lambda), never a conjugate). Regimes: `transfer` (same series, same radius,\n");
    header.push_str("|V| and |V^2 + W| as moduli) and `closed`: the entire-function form with BOTH roots scaled,\n");
    header.push_str(
        "by exp(-mu1) and exp(-nu2), nu2 = sqrt(tau2) = i mu2, principal roots (Re >= 0), which\n",
    );
    header.push_str(
        "subsumes the real trigonometric regime. Branch choices are selects on real predicates\n",
    );
    header.push_str(
        "(Re(conj(V) R) >= 0). One dispatch outside (`regime_complex`). Accuracy: norm-wise\n",
    );
    header.push_str("1e-12 against a complex arbitrary-precision transfer matrix\n");
    header.push_str("(dsm-runtime/src/reference/transfer_complex.rs, dsm-runtime/tests/kernel_accuracy_complex.rs),\n");
    header.push_str("relaxed by the condition number near poles as above; equal to the real kernels on the real axis.\n");
    header.push_str("Not covered: double roots tau1 = tau2 (V^2 + W = 0, off the real axis only, damping ratio 1\n");
    header.push_str("at zero spin), where the closed form is 0/0 and loses log10(1/distance) digits.\n\nKernels (lets, calls):\n");
    for (n, s) in &stats {
        header.push_str(&format!(
            "  {n}: {} lets, calls [{}]\n",
            s.lets,
            s.calls.join(", ")
        ));
    }
    let contents = render(&header, items)?;
    Ok(vec![GeneratedFile {
        name: "kernels.rs".into(),
        contents,
        kernels: names,
    }])
}

//! The complex-`lambda` kernels (damped whirl): the same formulas, IR and passes as
//! [`crate::plan`], emitted once more with `Complex64` arithmetic for a complex whirl `lambda`
//! at a real spin `omega`.
//!
//! docs/theory.md section 4: the element matrix is an analytic function of `lambda`, so the
//! closed forms hold for complex `lambda` by analytic continuation. What changes is only what
//! grows: for complex `lambda` both roots `tau1, tau2` of `t^2 + 2 V t - W = 0` are complex,
//! and `cos mu2` grows like `cosh mu1` does. Writing `cos mu2 = cosh nu2`, `sin mu2 / mu2 =
//! sinh nu2 / nu2` with `nu2 = sqrt(tau2)` (`nu2 = i mu2`), both roots enter through the same
//! entire functions `C(t) = cosh sqrt t`, `S(t) = sinh sqrt t / sqrt t`, and the scaling pass
//! is applied once per root: by `exp(-mu1)` and by `exp(-nu2)`, with principal square roots
//! (`Re mu1, Re nu2 >= 0`, so `|exp(-mu1)|, |exp(-nu2)| <= 1`). This one exponentially scaled
//! closed form covers `W >= 0` and `W < 0` alike (on the real axis `tau1 < 0` gives
//! `|exp(-mu1)| = 1`): the real kernels' trigonometric regime is subsumed. Small arguments
//! use the transfer regime of the real kernels, whose series are entire in `V` and `W` and so
//! hold for complex values unchanged.
//!
//! Branch choices are value selects on real predicates: the quadratic's roots from
//! `V + R` or `V - R` (`R = sqrt(V^2 + W)`), whichever is larger in modulus
//! (`Re(conj(V) R) >= 0`), the other from the product; likewise `F, G = U +- R`. The entries
//! are invariant under the exchange `tau1 <-> tau2`, so the branch cut of `R` is invisible.

use crate::emit::expr::ident;
use crate::emit::kernel::{ComplexSpec, Kernel, Output};
use crate::formulas::FormulaSource;
use crate::ir::{Func, Graph, Id};
use crate::passes::entire;
use crate::passes::scaling;
use crate::passes::theory::{self, Theory};
use crate::plan::{
    index_expr, invariant_inputs, lit, map_matrix, matrix, scalar, transfer_regime, Built,
    EntireElement, GenerateError,
};
use proc_macro2::TokenStream;
use quote::quote;
use std::collections::{HashMap, HashSet};

/// Names of the scaled functions of the second root.
const C2_SCALED: &str = "c2h";
const S2_SCALED: &str = "s2h";
const Q2: &str = "q2";

fn spec(inputs: &[&str], real_fields: &[&str]) -> Option<ComplexSpec> {
    Some(ComplexSpec {
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        real_fields: real_fields
            .iter()
            .map(|s| s.to_string())
            .collect::<HashSet<_>>(),
    })
}

/// The complex inputs of a regime kernel (fields of `ComplexInvariants`).
const COMPLEX_FIELDS: [&str; 6] = ["m", "r", "v", "w", "sigma", "disc"];
const REAL_FIELDS: [&str; 3] = ["l", "ej", "c"];

/// `num/x` for a complex `num` vanishing with `x`, branch-free at `x = 0` (`|x|` compared).
fn sinc_select_complex(g: &mut Graph, num: Id, x: Id) -> Id {
    let tiny = g.constant(f64::MIN_POSITIVE);
    let one = g.constant(1.0);
    let zero = g.constant(0.0);
    let ax = g.call(Func::Abs, x);
    let z = g.select_ge(tiny, ax, one, zero);
    let n = g.add(&[num, z]);
    let d = g.add(&[x, z]);
    g.div(n, d)
}

/// `Re(conj(a) b) >= 0`: whether `|a + b| >= |a - b|`.
fn aligned(g: &mut Graph, a: Id, b: Id) -> Id {
    let ca = g.call(Func::Conj, a);
    let p = g.mul(&[ca, b]);
    g.call(Func::Re, p)
}

/// `exp(-x)`, `cosh(x) exp(-x)` and `(sinh(x)/x) exp(-x)` for `Re x >= 0`, without
/// cancellation at small `x`; each bound as a named value.
fn scaled_functions(
    g: &mut Graph,
    x: Id,
    names: [&str; 3],
    named: &mut Vec<(String, Id)>,
) -> (Id, Id, Id) {
    let mx = g.neg(x);
    let em = g.call(Func::Expm1, mx);
    let one = g.constant(1.0);
    let q = g.add(&[one, em]);
    let qq = g.mul(&[q, q]);
    let half = g.constant(0.5);
    let csum = g.add(&[one, qq]);
    let ch = g.mul(&[half, csum]);
    // 1 - exp(-2 x) = -em (2 + em).
    let two = g.constant(2.0);
    let em2 = g.add(&[two, em]);
    let mhalf = g.constant(-0.5);
    let num = g.mul(&[mhalf, em, em2]);
    let sh = sinc_select_complex(g, num, x);
    named.push((names[0].into(), q));
    named.push((names[1].into(), ch));
    named.push((names[2].into(), sh));
    (q, ch, sh)
}

/// Matrix, scaled determinant, its exponent, named values.
type ClosedForms = (Vec<Vec<Id>>, Id, Id, Vec<(String, Id)>);

/// The closed regime for complex arguments: entire-function form, both roots scaled.
/// Returns the matrix, the scaled normalised clamped-clamped determinant, the exponent of the
/// factor removed from it (`det = value exp(exponent)`), and the named values.
fn closed_regime_complex(
    g: &mut Graph,
    t: Theory,
    k: &[Vec<Id>],
    d: Id,
    d_powers: (i32, i32),
) -> Result<ClosedForms, GenerateError> {
    let (v, w, disc) = (g.sym("v"), g.sym("w"), g.sym("disc"));
    let root = g.call(Func::Sqrt, disc);
    let zero = g.constant(0.0);
    let (tau1, tau2) = if t.v_vanishes() {
        let t1 = g.call(Func::Sqrt, w);
        (t1, g.neg(t1))
    } else {
        let pred = aligned(g, v, root);
        let vpr = g.add(&[v, root]);
        let vmr = g.sub(v, root);
        let s = g.select_ge(pred, zero, vpr, vmr);
        let ws = g.div(w, s);
        let ms = g.neg(s);
        (
            g.select_ge(pred, zero, ws, ms),
            g.select_ge(pred, zero, ms, ws),
        )
    };
    let mut named = vec![("tau1".to_string(), tau1), ("tau2".to_string(), tau2)];
    let mut subst: HashMap<String, Id> = HashMap::new();
    subst.insert(entire::TAU1.into(), tau1);
    subst.insert(entire::TAU2.into(), tau2);
    let mut k = k.to_vec();
    let mut d = d;
    if t.has_shear() {
        // F = tau1 + sigma = U + R, G = tau2 + sigma = U - R, F G = -l^4 m/EJ: the one of
        // larger modulus as a sum, the other from the product (as in the real kernels).
        let (sigma, tau1s, tau2s) = (g.sym("sigma"), g.sym(entire::TAU1), g.sym(entire::TAU2));
        let f_node = g.add(&[tau1s, sigma]);
        let g_node = g.add(&[tau2s, sigma]);
        let map: HashMap<Id, Id> = [(f_node, g.sym("big_f")), (g_node, g.sym("big_g"))]
            .into_iter()
            .collect();
        k = map_matrix(&k, |x| Ok(g.replace_nodes(x, &map)))?;
        d = g.replace_nodes(d, &map);
        let (l, r, ej, m) = (g.sym("l"), g.sym("r"), g.sym("ej"), g.sym("m"));
        let half = g.constant(0.5);
        let mhalf = g.constant(-0.5);
        let l2 = g.pow(l, 2);
        let iej = g.pow(ej, -1);
        let a = g.mul(&[half, sigma]);
        let b = g.mul(&[mhalf, l2, r, iej]);
        let u = g.add(&[a, b]);
        let l4 = g.pow(l, 4);
        let prod = g.mul(&[l4, m, iej]);
        let mprod = g.neg(prod);
        let upr = g.add(&[u, root]);
        let umr = g.sub(u, root);
        let pred = aligned(g, u, root);
        let good = g.select_ge(pred, zero, upr, umr);
        let other = g.div(mprod, good);
        let big_f = g.select_ge(pred, zero, good, other);
        let big_g = g.select_ge(pred, zero, other, good);
        named.push(("big_f".into(), big_f));
        named.push(("big_g".into(), big_g));
        subst.insert("big_f".into(), big_f);
        subst.insert("big_g".into(), big_g);
    }
    let nu2 = g.call(Func::Sqrt, tau2);
    named.push(("nu2".into(), nu2));
    let (q2, c2h, s2h) = scaled_functions(g, nu2, [Q2, C2_SCALED, S2_SCALED], &mut named);
    let mu1 = g.call(Func::Sqrt, tau1);
    named.push(("mu1".into(), mu1));
    let (q, c1h, s1h) = scaled_functions(
        g,
        mu1,
        [scaling::Q, scaling::C1_SCALED, scaling::S1_SCALED],
        &mut named,
    );
    for (name, id) in [
        (scaling::Q, q),
        (scaling::C1_SCALED, c1h),
        (scaling::S1_SCALED, s1h),
        (Q2, q2),
        (C2_SCALED, c2h),
        (S2_SCALED, s2h),
    ] {
        subst.insert(name.into(), id);
    }
    let scale_both = |g: &mut Graph, x: Id| {
        let (d1, y) = scaling::scale(g, x, entire::C1, entire::S1);
        let (d2, y) = scaling::scale_as(g, y, entire::C2, entire::S2, C2_SCALED, S2_SCALED, Q2);
        (d1, d2, y)
    };
    let k = map_matrix(&k, |x| {
        let (d1, d2, y) = scale_both(g, x);
        if d1 != 0 || d2 != 0 {
            return Err(GenerateError::Scaling {
                entry: "k".into(),
                degree: if d1 != 0 { d1 } else { d2 },
            });
        }
        Ok(g.substitute(y, &subst))
    })?;
    let (d1, d2, dd) = scale_both(g, d);
    let delta_core = g.substitute(dd, &subst);
    assert_eq!(d_powers, (-1, -1), "D carries 1/(mu1 mu2)");
    let (ej, l, m) = (g.sym("ej"), g.sym("l"), g.sym("m"));
    let diff = g.sub(tau1, tau2);
    let diff2 = g.pow(diff, 2);
    let l3 = g.pow(l, 3);
    let den = g.mul(&[l3, m, diff2]);
    let num = g.mul(&[delta_core, ej]);
    let delta = g.div(num, den);
    let (c1, c2) = (g.constant(f64::from(d1)), g.constant(f64::from(d2)));
    let e1 = g.mul(&[c1, mu1]);
    let e2 = g.mul(&[c2, nu2]);
    let exponent = g.add(&[e1, e2]);
    Ok((k, delta, exponent, named))
}

/// The two regimes of the complex kernels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ComplexRegime {
    Transfer,
    Closed,
}

impl ComplexRegime {
    const ALL: [ComplexRegime; 2] = [ComplexRegime::Transfer, ComplexRegime::Closed];
    fn ident(self) -> &'static str {
        match self {
            ComplexRegime::Transfer => "transfer",
            ComplexRegime::Closed => "closed",
        }
    }
    fn variant(self) -> TokenStream {
        match self {
            ComplexRegime::Transfer => quote!(ComplexRegime::Transfer),
            ComplexRegime::Closed => quote!(ComplexRegime::Closed),
        }
    }
}

/// The complex kernels of one theory: invariants, the two regime kernels of the forward 4x4
/// matrix and of the clamped-clamped determinant, and the dispatching front doors.
pub(crate) fn build_theory_complex(
    g: &mut Graph,
    src: &FormulaSource,
    el: &EntireElement,
    t: Theory,
) -> Result<Built, GenerateError> {
    let th = t.ident();
    let mut kernels = Vec::new();
    let inv = src.set("invariants")?;
    let inv_out = inv.evaluate_symbolic(g)?;
    let tsub = theory::invariant_substitutions(g, t);
    let mut fields = Vec::new();
    for name in ["l", "ej", "m", "r", "c", "v", "w", "sigma", "disc"] {
        let e = scalar(&inv_out, name)?;
        fields.push((name.to_string(), g.substitute(e, &tsub)));
    }
    let mut input_reads: Vec<(String, TokenStream)> = ["rho_a", "rho_j", "shear_c", "ej", "l"]
        .iter()
        .map(|n| {
            let i = ident(n);
            (n.to_string(), quote!(s.#i))
        })
        .collect();
    for i in ["lambda", "omega"] {
        let id = ident(i);
        input_reads.push((i.to_string(), quote!(#id)));
    }
    kernels.push(Kernel {
        name: format!("invariants_{th}_complex"),
        doc: vec![format!(
            " Eq. 6 and 10 (formula set `invariants`), {th} theory, complex whirl `lambda` [rad/s] at real spin `omega` [rad/s]."
        )],
        params: quote!(s: &SectionConstants, lambda: Complex64, omega: f64),
        ret: quote!(ComplexInvariants),
        inputs: input_reads,
        named: vec![],
        output: Output::Struct("ComplexInvariants".into(), fields),
        complex: spec(&["lambda"], &REAL_FIELDS),
        prelude: TokenStream::new(),
    });

    let esub = theory::element_substitutions(g, t);
    let k_t = map_matrix(&el.k, |x| Ok(g.substitute(x, &esub)))?;
    let d_t = g.substitute(el.d, &esub);
    for rg in ComplexRegime::ALL {
        let (k, delta, exponent, named) = match rg {
            ComplexRegime::Transfer => {
                let (k, delta, named) = transfer_regime(g, src, t)?;
                (k, delta, g.constant(0.0), named)
            }
            ComplexRegime::Closed => closed_regime_complex(g, t, &k_t, d_t, el.d_powers)?,
        };
        let (k, delta, named) = crate::plan::factored(g, k, delta, named);
        // Same rebuild as the forms above (hash-consed, so the shared nodes are the same).
        let exponent = crate::passes::factor::factor(g, exponent, &mut HashMap::new());
        let transfer_what = format!("small arguments, `|V| + sqrt|V^2 + W| <= SERIES_RADIUS`: transfer matrix with generated series (formula sets `transfer`, `{}`)", crate::plan::stiffness_set(t));
        let what: &str = match rg {
            ComplexRegime::Transfer => &transfer_what,
            ComplexRegime::Closed => "elsewhere: Eq. 14 and 17 (formula sets `forward_element`, `layout`) in entire-function form, scaled by `exp(-mu1)` and `exp(-nu2)` (`nu2 = sqrt(tau2) = i mu2`, principal roots)",
        };
        let cspec = spec(&COMPLEX_FIELDS, &[]);
        kernels.push(Kernel {
            name: format!("k4_{th}_complex_{}", rg.ident()),
            doc: vec![
                format!(
                    " Forward 4x4 dynamic stiffness for complex `lambda`, {th} theory, {what}."
                ),
                " DOFs `(Z0, Psi0, Z1, Psi1)`, docs/theory.md section 1 convention.".into(),
            ],
            params: quote!(p: &ComplexInvariants),
            ret: quote!([[Complex64; 4]; 4]),
            inputs: invariant_inputs(),
            named: named.clone(),
            output: Output::Matrix(k),
            complex: cspec.clone(),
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
            complex: cspec,
            prelude: TokenStream::new(),
        });
    }

    let arms = |prefix: &str, suffix: &str| {
        let arms = ComplexRegime::ALL.map(|rg| {
            let f = ident(&format!("{prefix}_{th}_complex_{}{suffix}", rg.ident()));
            let v = rg.variant();
            quote!(#v => #f(p))
        });
        quote!(#(#arms),*)
    };
    let k4_arms = arms("k4", "");
    let det_arms = arms("clamped_determinant", "");
    let k4 = ident(&format!("k4_{th}_complex"));
    let det = ident(&format!("clamped_determinant_{th}_complex"));
    let inv = ident(&format!("invariants_{th}_complex"));
    let k4g = ident(&format!("k4_{th}_general_complex"));
    let k8g = ident(&format!("k8_{th}_general_complex"));
    let detg = ident(&format!("clamped_determinant_{th}_general_complex"));
    let doc_k4 = format!(" Forward 4x4 matrix of the {th} theory at complex invariants `p`: dispatches on [`regime_complex`].");
    let doc_det = format!(" Normalised clamped-clamped determinant of the {th} theory at complex invariants `p`: dispatches on [`regime_complex`].");
    let doc_k4g = format!(" Forward 4x4 matrix `Kf(lambda, omega)`, {th} theory, complex whirl `lambda` [rad/s], spin `omega` [rad/s].");
    let doc_k8g = format!(" Eq. 31 8x8 real-plane matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`, {th} theory, complex whirl `lambda` [rad/s], spin `omega` [rad/s]: from `Kf = K(lambda)` and the analytic continuation `Kb = K(-lambda)`.");
    let doc_detg = format!(" Normalised clamped-clamped determinant, {th} theory, complex whirl `lambda` [rad/s], spin `omega` [rad/s].");
    let dispatch = vec![quote! {
        #[doc = #doc_k4]
        #[inline]
        pub fn #k4(p: &ComplexInvariants) -> [[Complex64; 4]; 4] {
            match regime_complex(p) { #k4_arms }
        }
        #[doc = #doc_det]
        #[inline]
        pub fn #det(p: &ComplexInvariants) -> ScaledDeterminant {
            match regime_complex(p) { #det_arms }
        }
        #[doc = #doc_k4g]
        #[inline]
        pub fn #k4g(s: &SectionConstants, lambda: Complex64, omega: f64) -> [[Complex64; 4]; 4] {
            #k4(&#inv(s, lambda, omega))
        }
        #[doc = #doc_k8g]
        #[inline]
        pub fn #k8g(s: &SectionConstants, lambda: Complex64, omega: f64) -> [[Complex64; 8]; 8] {
            anisotropic_complex(&#k4(&#inv(s, lambda, omega)), &#k4(&#inv(s, -lambda, omega)))
        }
        #[doc = #doc_detg]
        #[inline]
        pub fn #detg(s: &SectionConstants, lambda: Complex64, omega: f64) -> ScaledDeterminant {
            #det(&#inv(s, lambda, omega))
        }
    }];
    Ok(Built { kernels, dispatch })
}

/// The shared items of the complex kernels: the regime dispatch, the complex elementary
/// functions the emitter calls, and the Eq. 31 combination for complex `Kf`, `Kb`.
pub(crate) fn complex_items(
    g: &mut Graph,
    src: &FormulaSource,
) -> Result<TokenStream, GenerateError> {
    let set = src.set("anisotropic")?;
    let sym_matrix = |g: &mut Graph, p: &str| -> Vec<Vec<Id>> {
        (0..4)
            .map(|i| (0..4).map(|j| g.sym(&format!("{p}{i}{j}"))).collect())
            .collect()
    };
    let kf = sym_matrix(g, "kf");
    let kb = sym_matrix(g, "kb");
    let inputs = [
        ("kf".to_string(), crate::formulas::Value::Matrix(kf)),
        ("kb".to_string(), crate::formulas::Value::Matrix(kb)),
    ]
    .into_iter()
    .collect();
    let out = set.evaluate(g, &inputs)?;
    let sum = matrix(&out, "k_xx")?;
    let diff = matrix(&out, "k_xy_over_i")?;
    let mut stmts = TokenStream::new();
    for i in 0..4 {
        for j in 0..4 {
            let sum_e = index_expr(g, sum[i][j]);
            let diff_e = index_expr(g, diff[i][j]);
            let (si, sj) = (lit(i + 4), lit(j + 4));
            let (i, j) = (lit(i), lit(j));
            stmts.extend(quote! {
                let kxx = #sum_e;
                let kxy = #diff_e;
                k[#i][#j] = kxx;
                k[#si][#sj] = kxx;
                k[#i][#sj] = Complex64::new(-kxy.im, kxy.re);
                k[#si][#j] = Complex64::new(kxy.im, -kxy.re);
            });
        }
    }
    Ok(quote! {
        /// The regime of the complex-`lambda` element formulas at the invariants `p`: the
        /// single dispatch outside the straight-line kernels (`|V| + sqrt|V^2 + W|` bounds
        /// `|tau1|, |tau2|`).
        #[inline]
        pub fn regime_complex(p: &ComplexInvariants) -> ComplexRegime {
            if complex_abs(p.v) + complex_abs(p.disc).sqrt() <= SERIES_RADIUS {
                ComplexRegime::Transfer
            } else {
                ComplexRegime::Closed
            }
        }

        /// `|z|` as `sqrt(re^2 + im^2)` (within an ulp of `hypot`, a third of its cost), with
        /// `hypot` only where the sum of squares overflows or loses precision to underflow.
        #[inline]
        pub fn complex_abs(z: Complex64) -> f64 {
            let n2 = z.re * z.re + z.im * z.im;
            if (1e-280..f64::INFINITY).contains(&n2) {
                n2.sqrt()
            } else {
                z.re.hypot(z.im)
            }
        }

        /// The principal square root (`Re >= 0`), by the half-angle formulas: one modulus,
        /// one `sqrt`, one division, no cancellation.
        #[inline]
        pub fn complex_sqrt(z: Complex64) -> Complex64 {
            if z.re == 0.0 && z.im == 0.0 {
                return Complex64::new(0.0, z.im);
            }
            let t = (0.5 * (z.re.abs() + complex_abs(z))).sqrt();
            if z.re >= 0.0 {
                Complex64::new(t, z.im / (2.0 * t))
            } else {
                Complex64::new(z.im.abs() / (2.0 * t), t.copysign(z.im))
            }
        }

        /// `exp(z) - 1` without cancellation at small `|z|`: with `e = exp_m1(x)` and
        /// `(s, c) = sin_cos(y/2)`, `Re = e - 2 s^2 (1 + e)`, `Im = 2 s c (1 + e)`.
        #[inline]
        pub fn complex_exp_m1(z: Complex64) -> Complex64 {
            let e = z.re.exp_m1();
            let (s, c) = (0.5 * z.im).sin_cos();
            let g = 1.0 + e;
            Complex64::new(e - 2.0 * s * s * g, 2.0 * s * c * g)
        }

        /// Eq. 31 (formula set `anisotropic`) for complex `Kf = K(lambda)` and
        /// `Kb = K(-lambda)`: `K11 = K22 = (Kf + Kb)/2`, `K12 = -K21 = (i/2)(Kf - Kb)`.
        #[inline]
        #[allow(clippy::all, unused_parens)]
        pub fn anisotropic_complex(kf: &[[Complex64; 4]; 4], kb: &[[Complex64; 4]; 4]) -> [[Complex64; 8]; 8] {
            let mut k = [[Complex64::new(0.0, 0.0); 8]; 8];
            #stmts
            k
        }
    })
}

#[cfg(test)]
mod tests {
    use crate::emit::expr::complex_nodes;
    use crate::ir::{Func, Graph};
    use std::collections::HashSet;

    /// The emitter's type inference: a value is complex when it depends on a complex input
    /// other than through `re` or `abs`; a select is complex when a branch is.
    #[test]
    fn complex_values_are_inferred_through_the_graph() {
        let mut g = Graph::new();
        let (z, x) = (g.sym("z"), g.sym("x"));
        let zx = g.mul(&[z, x]);
        let re = g.call(Func::Re, zx);
        let abs = g.call(Func::Abs, z);
        let xx = g.mul(&[x, x]);
        let zero = g.constant(0.0);
        let sel = g.select_ge(re, zero, zx, xx);
        let symbols: HashSet<String> = ["z".to_string()].into_iter().collect();
        let c = complex_nodes(&g, &[re, abs, sel, xx], &symbols);
        assert!(c.contains(&z) && c.contains(&zx) && c.contains(&sel));
        assert!(!c.contains(&re) && !c.contains(&abs) && !c.contains(&xx) && !c.contains(&x));
    }

    /// The generated file has the complex kernels of every theory, and the closed kernels make
    /// exactly the calls the header and BENCHMARKS.md price: three complex square roots, two
    /// complex `exp_m1`, two (l1) moduli, nothing else.
    #[test]
    fn closed_complex_kernels_make_the_priced_calls() {
        let files = crate::generate().unwrap();
        let text = &files[0].contents;
        for th in ["euler_bernoulli", "shear", "rayleigh", "timoshenko"] {
            for name in [
                format!("invariants_{th}_complex"),
                format!("k4_{th}_complex_transfer"),
                format!("k4_{th}_complex_closed"),
                format!("k8_{th}_general_complex"),
                format!("clamped_determinant_{th}_general_complex"),
            ] {
                assert!(text.contains(&format!("pub fn {name}(")), "{name}");
            }
            let start = text
                .find(&format!("pub fn k4_{th}_complex_closed("))
                .unwrap();
            let body = &text[start..start + text[start..].find("\n}\n").unwrap()];
            assert_eq!(body.matches("complex_sqrt(").count(), 3, "{th}");
            assert_eq!(body.matches("complex_exp_m1(").count(), 2, "{th}");
            assert_eq!(body.matches(".l1_norm()").count(), 2, "{th}");
            for real_only in [".copysign(", ".exp_m1()", ".sin()", ".cos()", ".sqrt()"] {
                assert!(!body.contains(real_only), "{th}: {real_only}");
            }
        }
    }
}

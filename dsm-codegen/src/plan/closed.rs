//! The closed regimes: Eq. 14 and 17 in entire-function form, for real `lambda` scaled by
//! `exp(-mu1)` (`W >= 0`, hyperbolic) or with `tau1 < 0` (`W < 0`, trigonometric), for complex
//! `lambda` with both roots scaled.
//!
//! For complex `lambda` both roots `tau1, tau2` are complex and `cos mu2` grows like `cosh mu1`
//! does. Writing `cos mu2 = cosh nu2`, `sin mu2 / mu2 = sinh nu2 / nu2` with `nu2 = sqrt(tau2)`
//! (`nu2 = i mu2`), both roots enter through the same entire functions, and the scaling pass is
//! applied once per root, with principal square roots (`Re mu1, Re nu2 >= 0`, so
//! `|exp(-mu1)|, |exp(-nu2)| <= 1`). This one form covers `W >= 0` and `W < 0` alike.

use super::forms::{map_matrix, GenerateError, RegimeForms};
use super::regime::{Regime, Scalar};
use super::roots::{scaled_hyperbolic, sinc_parts, sinc_select, split_f_g, stable_roots};
use super::shared_factors::{hyperbolic_shared_factors, HyperbolicParts};
use crate::formulas::FormulaSource;
use crate::ir::{Func, Graph, Id};
use crate::passes::entire;
use crate::passes::scaling;
use crate::passes::theory::Theory;
use std::collections::HashMap;

/// Names of the scaled functions of the second root (complex kernels).
const C2_SCALED: &str = "c2h";
const S2_SCALED: &str = "s2h";
const Q2: &str = "q2";

/// The paper's element `k`, `d` (entire-function form, specialised to the theory) in the real
/// regime `rg` (hyperbolic or trigonometric).
pub(crate) fn real_closed_regime(
    g: &mut Graph,
    src: &FormulaSource,
    t: Theory,
    rg: Regime,
    k: &[Vec<Id>],
    d: Id,
    d_powers: (i32, i32),
) -> Result<RegimeForms, GenerateError> {
    let real = Scalar::Real;
    let (tau1, tau2) = stable_roots(g, real, t);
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
    let s2 = sinc_select(g, real, sin2, mu2);
    let s2_parts = sinc_parts(g, real, sin2, mu2);
    named.push(("c2".into(), c2));
    named.push(("s2".into(), s2));
    subst.insert(entire::C2.into(), c2);
    subst.insert(entire::S2.into(), s2);
    let (k, d) = if t.has_shear() {
        let (k, d, big_f, big_g) = split_f_g(g, real, k, d)?;
        named.push(("big_f".into(), big_f));
        named.push(("big_g".into(), big_g));
        subst.insert("big_f".into(), big_f);
        subst.insert("big_g".into(), big_g);
        (k, d)
    } else {
        (k.to_vec(), d)
    };
    let (k, delta_core) = match rg {
        Regime::Hyperbolic => {
            let mu1 = g.call(Func::Sqrt, tau1);
            named.push(("mu1".into(), mu1));
            let names = [scaling::Q, scaling::C1_SCALED, scaling::S1_SCALED];
            let (q, c1h, (s1h, s1h_num)) =
                scaled_hyperbolic(g, src, real, mu1, ["q", "c1h", "s1h"], &mut named)?;
            let s1h_parts = sinc_parts(g, real, s1h_num, mu1);
            for (name, id) in names.into_iter().zip([q, c1h, s1h]) {
                subst.insert(name.into(), id);
            }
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
            let s1 = sinc_select(g, real, sin1, m1);
            let s1_parts = sinc_parts(g, real, sin1, m1);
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
    let delta = normalised_determinant(g, delta_core, tau1, tau2, d_powers);
    Ok((k, delta, named))
}

/// The closed regime for complex arguments, both roots scaled. Returns the forms (the
/// determinant scaled) and the exponent of the factor removed from the determinant
/// (`det = value exp(exponent)`).
pub(crate) fn complex_closed_regime(
    g: &mut Graph,
    src: &FormulaSource,
    t: Theory,
    k: &[Vec<Id>],
    d: Id,
    d_powers: (i32, i32),
) -> Result<(RegimeForms, Id), GenerateError> {
    let complex = Scalar::Complex;
    let (tau1, tau2) = stable_roots(g, complex, t);
    let mut named = vec![("tau1".to_string(), tau1), ("tau2".to_string(), tau2)];
    let mut subst: HashMap<String, Id> = HashMap::new();
    subst.insert(entire::TAU1.into(), tau1);
    subst.insert(entire::TAU2.into(), tau2);
    let (k, d) = if t.has_shear() {
        let (k, d, big_f, big_g) = split_f_g(g, complex, k, d)?;
        named.push(("big_f".into(), big_f));
        named.push(("big_g".into(), big_g));
        subst.insert("big_f".into(), big_f);
        subst.insert("big_g".into(), big_g);
        (k, d)
    } else {
        (k.to_vec(), d)
    };
    let nu2 = g.call(Func::Sqrt, tau2);
    named.push(("nu2".into(), nu2));
    let (q2, c2h, (s2h, _)) =
        scaled_hyperbolic(g, src, complex, nu2, [Q2, C2_SCALED, S2_SCALED], &mut named)?;
    let mu1 = g.call(Func::Sqrt, tau1);
    named.push(("mu1".into(), mu1));
    let first = [scaling::Q, scaling::C1_SCALED, scaling::S1_SCALED];
    let (q, c1h, (s1h, _)) = scaled_hyperbolic(g, src, complex, mu1, first, &mut named)?;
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
    let delta = normalised_determinant(g, delta_core, tau1, tau2, d_powers);
    let (c1, c2) = (g.constant(f64::from(d1)), g.constant(f64::from(d2)));
    let e1 = g.mul(&[c1, mu1]);
    let e2 = g.mul(&[c2, nu2]);
    let exponent = g.add(&[e1, e2]);
    Ok(((k, delta, named), exponent))
}

/// `Delta = det(B) EJ^2 / l^4 = (mu1 mu2 D) EJ / (l^3 m (tau1 - tau2)^2)`, from
/// `det B = l mu1 mu2 D / (EJ m (tau1 - tau2)^2)`, given `mu1 mu2 D` (the entire-function form
/// made `d` `mu1^a mu2^b x` with `a = b = -1`).
fn normalised_determinant(g: &mut Graph, core: Id, tau1: Id, tau2: Id, powers: (i32, i32)) -> Id {
    assert_eq!(powers, (-1, -1), "D carries 1/(mu1 mu2)");
    let (ej, l, m) = (g.sym("ej"), g.sym("l"), g.sym("m"));
    let diff = g.sub(tau1, tau2);
    let diff2 = g.pow(diff, 2);
    let l3 = g.pow(l, 3);
    let den = g.mul(&[l3, m, diff2]);
    let num = g.mul(&[core, ej]);
    g.div(num, den)
}

#[cfg(test)]
mod tests {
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

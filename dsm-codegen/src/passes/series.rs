//! The small-argument regime (docs/theory.md section 7, trap 1).
//!
//! Near `lambda = 0` the closed form is `0/0`: `mu1, mu2 -> 0` and numerators and `D` vanish
//! together, losing about `4 log10(1/mu)` digits. There the kernels use the transfer matrix
//! `exp(X) = C(X^2) + X S(X^2)` of the formula set `transfer`, which is entire in
//! `(m, r, c)`, with `phi(X^2) = phi0 I + phi1 X^2` for `phi = C, S`. This pass generates
//! `phi0`, `phi1` as truncated series in the elementary symmetric functions
//! `e1 = tau1 + tau2 = -2V` and `e2 = tau1 tau2 = -W`, so no root, no division and no
//! cancellation occurs:
//!
//! `phi1 = sum_{k>=1} a_k h_{k-1}`, `phi0 = a_0 - e2 sum_{k>=2} a_k h_{k-2}`,
//! `h_0 = 1`, `h_1 = e1`, `h_j = e1 h_{j-1} - e2 h_{j-2}` (complete homogeneous symmetric
//! polynomials of `tau1, tau2`), `a_k = 1/(2k)!` for `C`, `1/(2k+1)!` for `S`.
//!
//! The number of terms is chosen from the regime bound `rho >= max(|tau1|, |tau2|)` so that
//! the truncation error is below [`TRUNCATION`] (absolute; `phi1 >= 0.1` on the regime).

use crate::ir::{Graph, Id};

/// Bound on the truncation error of every generated coefficient.
pub const TRUNCATION: f64 = 1e-19;

/// Which entire function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Entire {
    /// `C(t) = cosh sqrt t`.
    Cosh,
    /// `S(t) = sinh sqrt t / sqrt t`.
    Sinhc,
}

impl Entire {
    /// The Taylor coefficient `a_k`.
    pub fn coefficient(self, k: u32) -> f64 {
        let n = match self {
            Entire::Cosh => 2 * k,
            Entire::Sinhc => 2 * k + 1,
        };
        (1..=n).fold(1.0, |acc, i| acc / i as f64)
    }
}

/// The number of Taylor terms needed on `max(|tau1|, |tau2|) <= rho` for [`TRUNCATION`].
pub fn terms_needed(f: Entire, rho: f64) -> u32 {
    // |h_{k-1}| <= k rho^(k-1); the tail after the term k = n is dominated by its first term.
    let mut n = 1;
    loop {
        let k = n + 1;
        let next = f.coefficient(k) * k as f64 * rho.powi(k as i32 - 1);
        if next * 2.0 < TRUNCATION {
            return n;
        }
        n += 1;
    }
}

/// The complete homogeneous symmetric polynomials `h_0 .. h_n` of the two roots, in `e1`,
/// `e2`, by the three-term recurrence (each a node of `g`).
pub fn homogeneous(g: &mut Graph, e1: Id, e2: Id, n: u32) -> Vec<Id> {
    let mut h = vec![g.constant(1.0), e1];
    for j in 2..=n as usize {
        let a = g.mul(&[e1, h[j - 1]]);
        let b = g.mul(&[e2, h[j - 2]]);
        let s = g.sub(a, b);
        h.push(s);
    }
    h.truncate(n as usize + 1);
    h
}

/// The number of Taylor terms needed on `max(|tau1|, |tau2|) <= rho <= 1` for
/// [`TRUNCATION`] in both coefficients: the tail of `phi1` after term `n` is at most
/// `sum_{k>n} a_k k rho^(k-1)`, that of `phi0` at most `sum_{k>n} a_k (k-1) rho^k` (smaller for
/// `rho <= 1`); successive bounds shrink by `rho (k+1) / (k (2k+1)(2k+2)) <= 1/2` for `k >= 2`, so
/// each tail is below twice its first term, which [`terms_needed`] keeps below [`TRUNCATION`].
pub fn terms_needed_small(f: Entire, rho: f64) -> u32 {
    debug_assert!(rho <= 1.0);
    terms_needed(f, rho)
}

/// `(phi0, phi1)` of `f` on `max(|tau1|, |tau2|) <= rho`.
pub fn divided_difference_coefficients(
    g: &mut Graph,
    f: Entire,
    e1: Id,
    e2: Id,
    rho: f64,
) -> (Id, Id) {
    divided_difference_coefficients_terms(g, f, e1, e2, terms_needed(f, rho))
}

/// `(phi0, phi1)` of `f` truncated after the Taylor term `n`.
pub fn divided_difference_coefficients_terms(
    g: &mut Graph,
    f: Entire,
    e1: Id,
    e2: Id,
    n: u32,
) -> (Id, Id) {
    let h = homogeneous(g, e1, e2, n);
    let mut t1 = Vec::new();
    for k in 1..=n {
        let a = g.constant(f.coefficient(k));
        t1.push(g.mul(&[a, h[k as usize - 1]]));
    }
    let phi1 = g.add(&t1);
    let mut t0 = Vec::new();
    for k in 2..=n {
        let a = g.constant(f.coefficient(k));
        t0.push(g.mul(&[a, h[k as usize - 2]]));
    }
    let tail = g.add(&t0);
    let et = g.mul(&[e2, tail]);
    let a0 = g.constant(f.coefficient(0));
    let phi0 = g.sub(a0, et);
    (phi0, phi1)
}

/// `(phi0, phi1)` of `f` truncated after the Taylor term `n`, by Horner's rule in the
/// quotient ring: `p(t) = sum_{k<=n} a_k t^k` reduced modulo `t^2 - e1 t + e2` (the
/// characteristic polynomial of `X^2`) is `phi0 + phi1 t`, and with `r = a + b t`,
/// `r t + a_k = (a_k - e2 b) + (a + e1 b) t`. The same polynomial as
/// [`divided_difference_coefficients_terms`] (so the same truncation bound), in `4 (n - 1)`
/// operations instead of about `6 n`; another rounding order.
pub fn horner_coefficients_terms(g: &mut Graph, f: Entire, e1: Id, e2: Id, n: u32) -> (Id, Id) {
    let mut a = g.constant(f.coefficient(n.saturating_sub(1)));
    let mut b = g.constant(f.coefficient(n));
    for k in (0..n.saturating_sub(1)).rev() {
        let ak = g.constant(f.coefficient(k));
        let e2b = g.mul(&[e2, b]);
        let na = g.sub(ak, e2b);
        let e1b = g.mul(&[e1, b]);
        let nb = g.add(&[a, e1b]);
        (a, b) = (na, nb);
    }
    (a, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn cosh_sqrt(t: f64) -> f64 {
        if t >= 0.0 {
            t.sqrt().cosh()
        } else {
            (-t).sqrt().cos()
        }
    }
    fn sinhc_sqrt(t: f64) -> f64 {
        if t == 0.0 {
            1.0
        } else if t > 0.0 {
            t.sqrt().sinh() / t.sqrt()
        } else {
            (-t).sqrt().sin() / (-t).sqrt()
        }
    }

    /// Horner's rule in the quotient ring gives the divided-difference coefficients (the same
    /// truncated polynomial) to rounding, for every variant length.
    #[test]
    fn horner_form_equals_the_divided_differences() {
        for f in [Entire::Cosh, Entire::Sinhc] {
            for n in [2, 5, 6, 7, 10, 13] {
                for &(t1, t2) in &[(3.9, -3.9), (0.5, -2.0), (1e-3, 1.1e-3), (-0.004, 0.006)] {
                    let mut g = Graph::new();
                    let (e1, e2) = (g.sym("e1"), g.sym("e2"));
                    let (p0, p1) = divided_difference_coefficients_terms(&mut g, f, e1, e2, n);
                    let (q0, q1) = horner_coefficients_terms(&mut g, f, e1, e2, n);
                    let env: HashMap<String, f64> =
                        [("e1".to_string(), t1 + t2), ("e2".to_string(), t1 * t2)]
                            .into_iter()
                            .collect();
                    for (p, q) in [(p0, q0), (p1, q1)] {
                        let (p, q) = (g.eval(p, &env).unwrap(), g.eval(q, &env).unwrap());
                        assert!(
                            (p - q).abs() <= 4e-16 * p.abs().max(1.0),
                            "{f:?} {n} {t1} {t2}: {p} {q}"
                        );
                    }
                }
            }
        }
    }

    /// The series reproduce `phi(Y) = phi0 + phi1 Y` on both roots, apart and close together.
    #[test]
    fn series_interpolate_the_entire_functions_at_both_roots() {
        for (f, exact) in [
            (Entire::Cosh, cosh_sqrt as fn(f64) -> f64),
            (Entire::Sinhc, sinhc_sqrt),
        ] {
            for &(t1, t2) in &[
                (3.9, -3.9),
                (0.5, -2.0),
                (1e-3, 1.1e-3),
                (-3.0, -2.9999),
                (2.0, 2.0),
            ] {
                let mut g = Graph::new();
                let (e1, e2) = (g.sym("e1"), g.sym("e2"));
                let (p0, p1) = divided_difference_coefficients(&mut g, f, e1, e2, 4.0);
                let env: HashMap<String, f64> =
                    [("e1".to_string(), t1 + t2), ("e2".to_string(), t1 * t2)]
                        .into_iter()
                        .collect();
                let (c0, c1) = (g.eval(p0, &env).unwrap(), g.eval(p1, &env).unwrap());
                for t in [t1, t2] {
                    let v = c0 + c1 * t;
                    assert!(
                        (v - exact(t)).abs() < 2e-15 * exact(t).abs().max(1.0),
                        "{f:?} {t1} {t2}: {v} vs {}",
                        exact(t)
                    );
                }
            }
        }
    }

    /// Each run-time variant (the radii of `plan::SERIES_STEPS` up to 1) interpolates at both
    /// roots on its radius with the terms `terms_needed_small` gives it.
    #[test]
    fn short_series_are_exact_on_their_radius() {
        for rho in [0.01, 0.1, 1.0] {
            for (f, exact) in [
                (Entire::Cosh, cosh_sqrt as fn(f64) -> f64),
                (Entire::Sinhc, sinhc_sqrt),
            ] {
                let n = terms_needed_small(f, rho);
                for &(t1, t2) in &[
                    (rho, -rho),
                    (rho, rho),
                    (-rho, -0.3 * rho),
                    (0.5 * rho, rho),
                ] {
                    let mut g = Graph::new();
                    let (e1, e2) = (g.sym("e1"), g.sym("e2"));
                    let (p0, p1) = divided_difference_coefficients_terms(&mut g, f, e1, e2, n);
                    let env: HashMap<String, f64> =
                        [("e1".to_string(), t1 + t2), ("e2".to_string(), t1 * t2)]
                            .into_iter()
                            .collect();
                    let (c0, c1) = (g.eval(p0, &env).unwrap(), g.eval(p1, &env).unwrap());
                    for t in [t1, t2] {
                        let v = c0 + c1 * t;
                        assert!(
                            (v - exact(t)).abs() < 4e-16 * exact(t).abs(),
                            "{f:?} rho {rho} ({t1}, {t2}), {n} terms: {v} vs {}",
                            exact(t)
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn more_terms_for_a_larger_regime() {
        assert!(terms_needed(Entire::Cosh, 4.0) > terms_needed(Entire::Cosh, 0.1));
        assert!(terms_needed(Entire::Cosh, 4.0) < 30);
    }
}

//! Certifies the generated torque kernels (`kernels::torque`, docs/theory.md section 13)
//! against the arbitrary-precision reference built on the direct system matrix of the field
//! equations with the torque (`dsm_reference::torque`: the transfer matrix, no root of the
//! quartic anywhere), all four theories, short and long elements, small and large torques of
//! both signs, static to far above the first clamped-clamped frequency, forward and backward
//! whirl, real and complex `lambda`. Also: Hermitian for real `lambda`, and at zero torque the
//! plain element.
#![allow(clippy::needless_range_loop)] // entry-by-entry matrix checks

use dsm_reference::torque::{k4_reference_torque, k8_reference_torque};
use dsm_runtime::kernels::torque::{k4_torque, k4_torque_complex, k8_torque_complex};
use dsm_runtime::kernels::{k4_complex, SectionConstants};
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use num_complex::Complex64;
use rayon::prelude::*;

const STRICT: f64 = 1e-12;

fn element(od: f64, l: f64, theory: BeamTheory) -> SectionConstants {
    let steel = Material::with_poisson(206e9, 7800.0, 0.3).expect("steel");
    ShaftElement::new(l, od, 0.0, steel, None, theory)
        .expect("element")
        .section_constants()
}

fn normwise<const N: usize>(a: &[[Complex64; N]; N], b: &[[Complex64; N]; N]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, x| m.max(x.norm()));
    let diff = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).norm()));
    diff / scale
}

/// The first clamped-clamped frequency of the Euler-Bernoulli element at rest [rad/s].
fn first_clamped(s: &SectionConstants) -> f64 {
    let beta_l = 4.730_040_744_862_704f64;
    beta_l * beta_l / (s.l * s.l) * (s.ej / s.rho_a).sqrt()
}

/// The reference, or `None` within about 2 % of a pole (where `K` is ill-conditioned in `lambda`
/// itself: the relative bar there is the rods' `kappa`-relaxed one, not checked here).
fn reference(
    t: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    torque: f64,
) -> Option<[[Complex64; 4]; 4]> {
    let k = k4_reference_torque(t, s, lambda, omega, torque).ok()?;
    let near = k4_reference_torque(t, s, lambda * 1.02, omega, torque).ok()?;
    if normwise(&near, &k) > 0.5 {
        return None;
    }
    Some(k)
}

#[test]
fn torque_kernels_match_the_reference() {
    let mut cases = Vec::new();
    for t in BeamTheory::ALL {
        for (od, l) in [(0.05, 0.2), (0.1, 0.05), (0.02, 1.0)] {
            let s = element(od, l, t);
            let w1 = first_clamped(&s);
            for theta in [0.02, -0.4, 1.5] {
                let torque = 2.0 * theta * s.ej / s.l;
                for f in [0.0, 1e-3, 0.3, 1.7, -2.9, 7.3, -21.0] {
                    for (om, im) in [(0.6, 0.0), (-1.3, 0.05), (0.4, -0.2)] {
                        let lam = Complex64::new(f * w1, im * f.abs() * w1);
                        let omega = om * (f.abs() * w1).max(0.1 * w1);
                        cases.push((t, s, od, l, theta, lam, omega, torque));
                    }
                }
            }
        }
    }
    let results: Vec<Option<(f64, String)>> = cases
        .par_iter()
        .map(|&(t, s, od, l, theta, lam, omega, torque)| {
            let r = reference(t, &s, lam, omega, torque)?;
            let e = normwise(&k4_torque_complex(t, &s, lam, omega, torque), &r);
            Some((
                e,
                format!("{t:?} od {od} l {l} theta {theta} lambda {lam} omega {omega}: {e:.2e}"),
            ))
        })
        .collect();
    let checked: Vec<&(f64, String)> = results.iter().flatten().collect();
    let worst = checked.iter().fold(0.0f64, |m, r| m.max(r.0));
    let failures: Vec<&str> = checked
        .iter()
        .filter(|r| r.0.is_nan() || r.0 > STRICT)
        .map(|r| r.1.as_str())
        .collect();
    assert!(checked.len() > 600, "only {} points checked", checked.len());
    assert!(
        failures.is_empty(),
        "{} of {} points above {STRICT:e} (worst {worst:.2e}):\n{}",
        failures.len(),
        checked.len(),
        failures.join("\n")
    );
}

#[test]
fn torque_8x8_matches_the_reference() {
    for t in BeamTheory::ALL {
        let s = element(0.05, 0.2, t);
        let w1 = first_clamped(&s);
        let torque = 0.6 * s.ej / s.l;
        for lam in [
            Complex64::new(0.37 * w1, 0.0),
            Complex64::new(2.3 * w1, 0.1 * w1),
        ] {
            let k = k8_torque_complex(t, &s, lam, 0.8 * w1, torque);
            let r = k8_reference_torque(t, &s, lam, 0.8 * w1, torque).expect("reference");
            let e = normwise(&k, &r);
            assert!(e <= STRICT, "{t:?} lambda {lam}: {e:.2e}");
        }
    }
}

#[test]
fn hermitian_for_real_lambda() {
    for t in BeamTheory::ALL {
        let s = element(0.05, 0.2, t);
        let w1 = first_clamped(&s);
        for f in [0.0, 0.4, 3.1] {
            let k = k4_torque(t, &s, f * w1, 0.5 * w1, -0.8 * s.ej / s.l);
            let kmax = k.iter().flatten().fold(0.0f64, |m, x| m.max(x.norm()));
            for i in 0..4 {
                for j in 0..4 {
                    let d = (k[i][j] - k[j][i].conj()).norm();
                    assert!(d <= 1e-13 * kmax, "{t:?} f {f}: K[{i}][{j}]");
                }
            }
        }
    }
}

/// Without torque the torque kernels are the plain element (another route, the same matrix).
#[test]
fn zero_torque_is_the_plain_element() {
    for t in BeamTheory::ALL {
        for (od, l) in [(0.05, 0.2), (0.02, 1.0)] {
            let s = element(od, l, t);
            let w1 = first_clamped(&s);
            for f in [0.0, 1e-3, 0.45, -1.3, 6.1] {
                for im in [0.0, 0.07] {
                    let lam = Complex64::new(f * w1, im * f.abs() * w1);
                    let omega = 0.7 * w1;
                    let a = k4_torque_complex(t, &s, lam, omega, 0.0);
                    let b = k4_complex(t, &s, lam, omega);
                    let e = normwise(&a, &b);
                    assert!(e <= STRICT, "{t:?} od {od} l {l} lambda {lam}: {e:.2e}");
                }
            }
        }
    }
}

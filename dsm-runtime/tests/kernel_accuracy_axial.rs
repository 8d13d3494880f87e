//! Certifies the generated axial-force kernels `k4_<theory>_axial_general` against the
//! arbitrary-precision reference built on the direct system matrix of the field equations with
//! the force (`dsm_reference::transfer::k4_reference_axial`; it shares no formula with the
//! generator's effective-element form), in tension and compression up to 95 % of the element's
//! clamped-clamped Euler load `4 pi^2 EJ/l^2`, all four theories, short and long elements,
//! several frequencies, spins, forward and backward whirl. Also: at `P = 0` the axial kernels
//! equal the plain kernels.

use dsm_reference::transfer::{k4_reference, k4_reference_axial};
use dsm_reference::transfer_complex::k4_reference_complex_axial;
use dsm_runtime::kernels::generated as g;
use dsm_runtime::kernels::SectionConstants;
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use num_complex::Complex64;

const STRICT: f64 = 1e-12;

fn element(od: f64, l: f64, theory: BeamTheory) -> SectionConstants {
    let steel = Material::with_poisson(206e9, 7800.0, 0.3).expect("steel");
    ShaftElement::new(l, od, 0.0, steel, None, theory)
        .expect("element")
        .section_constants()
}

fn k4_axial(t: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64, p: f64) -> [[f64; 4]; 4] {
    match t {
        BeamTheory::EulerBernoulli => g::k4_euler_bernoulli_axial_general(s, lambda, omega, p),
        BeamTheory::Shear => g::k4_shear_axial_general(s, lambda, omega, p),
        BeamTheory::Rayleigh => g::k4_rayleigh_axial_general(s, lambda, omega, p),
        BeamTheory::Timoshenko => g::k4_timoshenko_axial_general(s, lambda, omega, p),
    }
}

fn normwise(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let diff = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    diff / scale
}

const THEORIES: [BeamTheory; 4] = [
    BeamTheory::EulerBernoulli,
    BeamTheory::Shear,
    BeamTheory::Rayleigh,
    BeamTheory::Timoshenko,
];

#[test]
fn axial_kernels_match_the_reference_in_tension_and_compression() {
    let mut worst: f64 = 0.0;
    let mut failures = Vec::new();
    let mut checked = 0;
    for t in THEORIES {
        for (od, l) in [(0.05, 0.2), (0.1, 0.05), (0.02, 1.0)] {
            let s = element(od, l, t);
            let euler = 4.0 * std::f64::consts::PI.powi(2) * s.ej / (l * l);
            // The first clamped-clamped frequency at rest [rad/s], to aim lambda.
            let w1 = 22.37 / (l * l) * (s.ej / s.rho_a).sqrt();
            for frac in [-0.95, -0.6, -0.1, 0.1, 1.0, 20.0] {
                let p = frac * euler;
                for lam_f in [1e-3, 0.3, 0.7, 1.9, 8.0] {
                    for om_f in [0.0, 0.5, 3.0] {
                        let lambda = lam_f * w1;
                        for (lambda, omega) in [(lambda, om_f * w1), (-lambda, om_f * w1)] {
                            let k = k4_axial(t, &s, lambda, omega, p);
                            let Ok(r) = k4_reference_axial(t, &s, lambda, omega, p) else {
                                continue;
                            };
                            let err = normwise(&k, &r);
                            // Within a relative 1e-3 of a pole the answer is ill-conditioned:
                            // skip points whose nearby reference moves by more than 1e-9.
                            let near = k4_reference_axial(t, &s, lambda * (1.0 + 1e-9), omega, p)
                                .map(|r2| normwise(&r2, &r) > 1e-9)
                                .unwrap_or(true);
                            if near {
                                continue;
                            }
                            checked += 1;
                            worst = worst.max(err);
                            if err.is_nan() || err > STRICT {
                                failures.push(format!(
                                    "{t:?} od {od} l {l} P/Pe {frac} lambda {lambda:e} omega {omega:e}: {err:e}"
                                ));
                            }
                        }
                    }
                }
            }
        }
    }
    // Most of the sweep is well conditioned (the pole skip must not hollow it out).
    assert!(checked > 600, "only {checked} points checked");
    assert!(
        failures.is_empty(),
        "worst {worst:e}\n{}",
        failures.join("\n")
    );
}

#[test]
fn at_zero_force_the_axial_kernels_are_the_plain_element() {
    for t in THEORIES {
        let s = element(0.05, 0.2, t);
        for (lambda, omega) in [
            (300.0, 0.0),
            (2000.0, 1500.0),
            (-4000.0, 900.0),
            (9e4, 3e4),
            (2e5, 1e5),
            (-1.3e5, 0.0),
            (6e4, 3e4),
        ] {
            let k = k4_axial(t, &s, lambda, omega, 0.0);
            let r = k4_reference(t, &s, lambda, omega).expect("reference");
            assert!(normwise(&k, &r) <= STRICT, "{t:?} {lambda} {omega}");
            // The determinant stays finite at a zero force (an axial force of +0 makes `v = -0.0`).
            let det = determinant_axial(t, &s, lambda, 0.0);
            assert!(det.is_finite(), "{t:?} {lambda} {omega}: {det}");
        }
    }
}

/// The static beam-column (`lambda = 0`): the rotational stiffness `K[1][1]` of a compressed
/// Euler-Bernoulli element is `EJ/l u (sin u - u cos u)/(2 - 2 cos u - u sin u)`,
/// `u = l sqrt(-P/EJ)` (the stability functions of structural analysis), and with tension the
/// same with `sinh`, `cosh`. (At `lambda = 0` the closed form would be 0/0 without the floor on
/// `W` in `axial_invariants`, docs/theory.md section 12.)
#[test]
fn static_beam_column_stiffness_matches_the_stability_functions() {
    let s = element(0.05, 0.2, BeamTheory::EulerBernoulli);
    let euler = 4.0 * std::f64::consts::PI.powi(2) * s.ej / (s.l * s.l);
    for frac in [-0.95, -0.5, -0.05, 0.05, 0.5, 3.0] {
        let p = frac * euler;
        let u = s.l * (p.abs() / s.ej).sqrt();
        let phi = if p < 0.0 {
            u * (u.sin() - u * u.cos()) / (2.0 - 2.0 * u.cos() - u * u.sin())
        } else {
            u * (u * u.cosh() - u.sinh()) / (2.0 - 2.0 * u.cosh() + u * u.sinh())
        };
        let k = g::k4_euler_bernoulli_axial_general(&s, 0.0, 0.0, p);
        let expect = s.ej / s.l * phi;
        assert!(
            ((k[1][1] - expect) / expect).abs() < 1e-11,
            "P/Pe {frac}: {} vs {expect}",
            k[1][1]
        );
    }
}

fn k4_axial_complex(
    t: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    p: f64,
) -> [[Complex64; 4]; 4] {
    match t {
        BeamTheory::EulerBernoulli => {
            g::k4_euler_bernoulli_axial_general_complex(s, lambda, omega, p)
        }
        BeamTheory::Shear => g::k4_shear_axial_general_complex(s, lambda, omega, p),
        BeamTheory::Rayleigh => g::k4_rayleigh_axial_general_complex(s, lambda, omega, p),
        BeamTheory::Timoshenko => g::k4_timoshenko_axial_general_complex(s, lambda, omega, p),
    }
}

fn normwise_c(a: &[[Complex64; 4]; 4], b: &[[Complex64; 4]; 4]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, x| m.max(x.norm()));
    let diff = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).norm()));
    diff / scale
}

/// The complex-whirl axial kernels (damped eigenvalues) against the complex reference with
/// the force, growth rates from lightly to heavily damped, tension and compression.
#[test]
fn complex_axial_kernels_match_the_complex_reference() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for t in THEORIES {
        for (od, l) in [(0.05, 0.2), (0.02, 1.0)] {
            let s = element(od, l, t);
            let euler = 4.0 * std::f64::consts::PI.powi(2) * s.ej / (l * l);
            let w1 = 22.37 / (l * l) * (s.ej / s.rho_a).sqrt();
            for frac in [-0.95, -0.3, 0.2, 5.0] {
                let p = frac * euler;
                for (re, im) in [
                    (0.3, 0.01),
                    (0.7, -0.2),
                    (1.9, 0.5),
                    (-1.1, 0.05),
                    (4.0, 1.0),
                ] {
                    let lambda = Complex64::new(re * w1, im * w1);
                    let omega = 0.8 * w1;
                    let k = k4_axial_complex(t, &s, lambda, omega, p);
                    let r = k4_reference_complex_axial(t, &s, lambda, omega, p).expect("reference");
                    let err = normwise_c(&k, &r);
                    checked += 1;
                    if err.is_nan() || err > STRICT {
                        failures.push(format!(
                            "{t:?} od {od} l {l} P/Pe {frac} lambda {lambda}: {err:e}"
                        ));
                    }
                }
            }
        }
    }
    assert!(checked >= 160);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn determinant_axial(t: BeamTheory, s: &SectionConstants, lambda: f64, p: f64) -> f64 {
    match t {
        BeamTheory::EulerBernoulli => {
            g::clamped_determinant_euler_bernoulli_axial(s, lambda, 0.0, p)
        }
        BeamTheory::Shear => g::clamped_determinant_shear_axial(s, lambda, 0.0, p),
        BeamTheory::Rayleigh => g::clamped_determinant_rayleigh_axial(s, lambda, 0.0, p),
        BeamTheory::Timoshenko => g::clamped_determinant_timoshenko_axial(s, lambda, 0.0, p),
    }
}

/// The first zero of the axial clamped-clamped determinant is a pole of the reference element
/// (its matrix grows by orders of magnitude there), and a compression lowers it, a tension
/// raises it (docs/theory.md section 12).
#[test]
fn clamped_determinant_zero_is_the_reference_pole_and_compression_lowers_it() {
    for t in THEORIES {
        let s = element(0.05, 0.2, t);
        let euler = 4.0 * std::f64::consts::PI.powi(2) * s.ej / (s.l * s.l);
        let w1 = 22.37 / (s.l * s.l) * (s.ej / s.rho_a).sqrt();
        let mut roots = Vec::new();
        for frac in [-0.5, 0.0, 0.5] {
            let p = frac * euler;
            // The first sign change on a grid from 0.05 w1, then bisection.
            let (mut a, mut b) = (0.05 * w1, 0.05 * w1);
            let da = determinant_axial(t, &s, a, p);
            while determinant_axial(t, &s, b, p).signum() == da.signum() {
                a = b;
                b += 0.01 * w1;
                assert!(b < 3.0 * w1, "{t:?} P/Pe {frac}: no zero below 3 w1");
            }
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if determinant_axial(t, &s, m, p).signum() == da.signum() {
                    a = m;
                } else {
                    b = m;
                }
            }
            let root = 0.5 * (a + b);
            let norm = |k: [[f64; 4]; 4]| k.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
            let near = norm(k4_reference_axial(t, &s, root * (1.0 + 1e-9), 0.0, p).expect("ref"));
            let away = norm(k4_reference_axial(t, &s, root * 0.9, 0.0, p).expect("ref"));
            assert!(near > 1e6 * away, "{t:?} P/Pe {frac}: {near:e} vs {away:e}");
            roots.push(root);
        }
        assert!(
            roots[0] < roots[1] && roots[1] < roots[2],
            "{t:?}: {roots:?}"
        );
    }
}

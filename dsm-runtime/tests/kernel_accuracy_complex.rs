//! Certifies the complex-`lambda` kernels `kernels::k4_complex` and `kernels::k8_complex`
//! (damped whirl) against the independent arbitrary-precision complex transfer
//! matrix (`dsm_reference::transfer_complex`), over a deterministic sweep: all four beam theories,
//! a solid and a hollow shaft, short and long elements, `|mu|` from 1e-6 to 1e3, damping
//! ratios -0.5 .. 0.5 (`lambda = w (sqrt(1 - zeta^2) + i zeta)`, convention `exp(i lambda t)`,
//! so `zeta > 0` decays), forward and backward whirl, no spin, synchronous-like, general and
//! large spin, `lambda -> 0` from every direction, and rings around clamped-clamped poles.
//!
//! Requirement as for the real kernels (`kernel_accuracy.rs`): norm-wise relative error
//! `max|dK| / max|K| <= 1e-12`, relaxed to `1e-12 kappa / 1e3` where the reference's condition
//! number `kappa` exceeds 1e3, and only finiteness beyond `kappa = 1e6`. Also: on the real
//! axis `k8_complex == k8` and `k4_complex == k4` to 1e-14.

use dsm_reference::transfer_complex::{
    condition_number_complex, k4_reference_complex, k4_reference_complex_with_precision,
    k8_reference_complex, working_precision_complex,
};
use dsm_reference::ReferenceError;
use dsm_runtime::kernels::{self, SectionConstants};
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use num_complex::Complex64;
use rayon::prelude::*;

const STRICT: f64 = 1e-12;
const KAPPA_STRICT: f64 = 1e3;
const KAPPA_POLE: f64 = 1e6;

#[derive(Debug, Clone, Copy)]
struct Point {
    theory: BeamTheory,
    section: &'static str,
    s: SectionConstants,
    lambda: Complex64,
    omega: f64,
    label: &'static str,
}

#[derive(Debug, Clone, Copy)]
struct Outcome {
    p: Point,
    mu: f64,
    err: f64,
    tol: f64,
    kappa: Option<f64>,
    pass: bool,
    /// Time spent on the point, reference included [s].
    seconds: f64,
}

fn sections() -> [(&'static str, f64, f64); 2] {
    [("solid d=0.02", 0.02, 0.0), ("hollow 0.2/0.05", 0.2, 0.05)]
}

fn element(od: f64, id: f64, l: f64, theory: BeamTheory) -> SectionConstants {
    let steel = Material::with_poisson(206e9, 7800.0, 0.3).expect("steel");
    ShaftElement::new(l, od, id, steel, None, theory)
        .expect("element")
        .section_constants()
}

/// `sqrt(max(|tau1|, |tau2|))` in f64, only to aim the sweep at a target `|mu|`.
fn mu_scale(theory: BeamTheory, s: &SectionConstants, lambda: Complex64, omega: f64) -> f64 {
    let m = s.rho_a * lambda * lambda;
    let r = if theory.has_rotary_inertia() {
        s.rho_j * lambda * (lambda - 2.0 * omega)
    } else {
        Complex64::new(0.0, 0.0)
    };
    let c = if theory.has_shear() { s.shear_c } else { 0.0 };
    let v = s.l * s.l / 2.0 * (m * c + r / s.ej);
    let w = s.l.powi(4) * m / s.ej * (1.0 - r * c);
    let root = (v * v + w).sqrt();
    (root - v).norm().max((root + v).norm()).sqrt()
}

/// The magnitude `t > 0` with `mu_scale(t dir, ratio t) = target`.
fn aim(theory: BeamTheory, s: &SectionConstants, dir: Complex64, ratio: f64, target: f64) -> f64 {
    let (mut lo, mut hi) = (-40.0f64, 40.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let t = 10f64.powf(mid);
        if mu_scale(theory, s, dir * t, ratio * t) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    10f64.powf(0.5 * (lo + hi))
}

/// The direction of `lambda` for damping ratio `zeta` and whirl sign `sign`.
fn direction(sign: f64, zeta: f64) -> Complex64 {
    Complex64::new(sign * (1.0 - zeta * zeta).sqrt(), zeta)
}

const ZETAS: [f64; 5] = [-0.5, -0.1, 0.0, 0.05, 0.5];
/// (whirl sign, omega/|lambda|): no spin, synchronous-like forward and backward, general, and
/// large spin.
const SPINS: [(f64, f64); 5] = [(1.0, 0.0), (1.0, 1.0), (-1.0, 1.0), (1.0, 2.3), (1.0, 30.0)];

/// `count` of the 25 (spin, damping) combinations, rotating with `seed` so that the grid as a
/// whole covers all of them (the reference is too slow for the full product in a test).
fn combos(seed: usize, count: usize) -> impl Iterator<Item = (f64, f64, f64)> {
    (0..count).map(move |j| {
        let c = (seed * 7 + j * 5 + j / 5) % 25;
        let (sign, om) = SPINS[c / 5];
        (sign, om, ZETAS[c % 5])
    })
}

fn sweep() -> Vec<Point> {
    let mut pts = Vec::new();
    for (it, theory) in BeamTheory::ALL.into_iter().enumerate() {
        for (is, (name, od, id)) in sections().into_iter().enumerate() {
            for (ir, ratio) in [0.01, 2.0, 30.0].into_iter().enumerate() {
                let s = element(od, id, ratio * od, theory);
                let targets: &[(f64, usize)] = if ratio == 2.0 {
                    &[
                        (1e-6, 5),
                        (1e-3, 5),
                        (0.3, 5),
                        (3.0, 6),
                        (10.0, 6),
                        (40.0, 6),
                        (150.0, 2),
                        (1000.0, 1),
                    ]
                } else {
                    &[
                        (1e-6, 5),
                        (1e-3, 5),
                        (0.3, 5),
                        (3.0, 6),
                        (10.0, 6),
                        (40.0, 6),
                    ]
                };
                for (itg, &(target, count)) in targets.iter().enumerate() {
                    if target > 500.0 && is == 1 {
                        continue;
                    }
                    for (sign, om, zeta) in combos(it * 31 + is * 17 + ir * 5 + itg, count) {
                        let dir = direction(sign, zeta);
                        let t = aim(theory, &s, dir, om, target);
                        pts.push(Point {
                            theory,
                            section: name,
                            s,
                            lambda: dir * t,
                            omega: om * t,
                            label: "sweep",
                        });
                    }
                }
            }
            // lambda -> 0 from every direction, with and without spin.
            for ratio in [0.01, 30.0] {
                let s = element(od, id, ratio * od, theory);
                for mag in [1e-9, 1e-5, 1e-2] {
                    for k in 0..5 {
                        let phase = std::f64::consts::PI * (k as f64 * 0.4 + 0.1);
                        for om in [0.0, 1e4] {
                            pts.push(Point {
                                theory,
                                section: name,
                                s,
                                lambda: Complex64::from_polar(mag, phase),
                                omega: om,
                                label: "lambda->0",
                            });
                        }
                    }
                }
            }
        }
    }
    // Rings around the first clamped-clamped root of Euler-Bernoulli elements (mu = 4.73004..),
    // where the tolerance follows the condition number.
    for (name, od, id) in sections() {
        for l in [0.3, 10.0 * od] {
            let s = element(od, id, l, BeamTheory::EulerBernoulli);
            let mu: f64 = 4.730040744862704;
            let pole = mu * mu * (s.ej / s.rho_a).sqrt() / (l * l);
            for eps in [1e-2, 1e-4, 1e-6] {
                for k in 0..6 {
                    let phase = std::f64::consts::PI * (k as f64 / 3.0 + 0.25);
                    pts.push(Point {
                        theory: BeamTheory::EulerBernoulli,
                        section: name,
                        s,
                        lambda: pole * (1.0 + Complex64::from_polar(eps, phase)),
                        omega: 0.0,
                        label: "pole ring",
                    });
                }
            }
        }
    }
    pts
}

fn normwise<const N: usize>(k: &[[Complex64; N]; N], r: &[[Complex64; N]; N]) -> f64 {
    let (mut d, mut n) = (0.0f64, 0.0f64);
    for i in 0..N {
        for j in 0..N {
            let e = (k[i][j] - r[i][j]).norm();
            d = if e.is_nan() { f64::INFINITY } else { d.max(e) };
            n = n.max(r[i][j].norm());
        }
    }
    d / n
}

fn finite<const N: usize>(k: &[[Complex64; N]; N]) -> bool {
    k.iter()
        .flatten()
        .all(|x| x.re.is_finite() && x.im.is_finite())
}

fn judge(p: Point, err: f64, is_finite: bool) -> Outcome {
    let mut kappa = None;
    let mut tol = STRICT;
    if err > STRICT && is_finite {
        let k = match condition_number_complex(p.theory, &p.s, p.lambda, p.omega) {
            Ok(k) => k,
            Err(ReferenceError::ComplexPole { .. }) => f64::INFINITY,
            Err(e) => panic!("{e}"),
        };
        kappa = Some(k);
        tol = STRICT * (k / KAPPA_STRICT).max(1.0);
    }
    let near_pole = kappa.is_some_and(|k| k > KAPPA_POLE);
    Outcome {
        p,
        mu: mu_scale(p.theory, &p.s, p.lambda, p.omega),
        err,
        tol,
        kappa,
        pass: is_finite && (err <= tol || near_pole),
        seconds: 0.0,
    }
}

fn check_k4(p: Point, kernel: &(dyn Fn(&Point) -> [[Complex64; 4]; 4] + Sync)) -> Option<Outcome> {
    let start = std::time::Instant::now();
    let reference = match k4_reference_complex(p.theory, &p.s, p.lambda, p.omega) {
        Ok(k) => k,
        Err(ReferenceError::ComplexPole { .. }) => return None,
        Err(e) => panic!("{e}"),
    };
    let k = kernel(&p);
    let ok = finite(&k);
    let err = if ok {
        normwise(&k, &reference)
    } else {
        f64::INFINITY
    };
    Some(Outcome {
        seconds: start.elapsed().as_secs_f64(),
        ..judge(p, err, ok)
    })
}

fn check_k8(p: Point) -> Option<Outcome> {
    let reference = match k8_reference_complex(p.theory, &p.s, p.lambda, p.omega) {
        Ok(k) => k,
        Err(ReferenceError::ComplexPole { .. }) => return None,
        Err(e) => panic!("{e}"),
    };
    let k = kernels::k8_complex(p.theory, &p.s, p.lambda, p.omega);
    let ok = finite(&k);
    let err = if ok {
        normwise(&k, &reference)
    } else {
        f64::INFINITY
    };
    // Judged by the worse-conditioned of Kf(lambda) and Kf(-lambda).
    let fwd = judge(p, err, ok);
    let bwd = judge(
        Point {
            lambda: -p.lambda,
            ..p
        },
        err,
        ok,
    );
    Some(if fwd.tol >= bwd.tol {
        fwd
    } else {
        Outcome { p, ..bwd }
    })
}

fn decade(o: &Outcome) -> i32 {
    o.mu.log10().floor().clamp(-7.0, 3.0) as i32
}

fn report(title: &str, outcomes: &[Outcome]) {
    println!("\n== {title}: {} points ==", outcomes.len());
    println!(
        "{:<16} {:<10} {:<10} {:>6} {:>10} {:>5} {:>8}",
        "theory", "set", "|mu|", "n", "max err", "fail", "cpu [s]"
    );
    let mut keys: Vec<(&str, &str, i32)> = outcomes
        .iter()
        .map(|o| (o.p.theory.name(), o.p.label, decade(o)))
        .collect();
    keys.sort();
    keys.dedup();
    for key in keys {
        let group: Vec<&Outcome> = outcomes
            .iter()
            .filter(|o| (o.p.theory.name(), o.p.label, decade(o)) == key)
            .collect();
        let worst = group.iter().map(|o| o.err).fold(0.0, f64::max);
        let fails = group.iter().filter(|o| !o.pass).count();
        let cpu: f64 = group.iter().map(|o| o.seconds).sum();
        println!(
            "{:<16} {:<10} {:<10} {:>6} {:>10.2e} {:>5} {:>8.2}",
            key.0,
            key.1,
            format!("1e{}", key.2),
            group.len(),
            worst,
            fails,
            cpu
        );
    }
    let mut sorted: Vec<&Outcome> = outcomes.iter().collect();
    sorted.sort_by(|a, b| {
        b.err
            .partial_cmp(&a.err)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    println!("worst 10:");
    for o in sorted.iter().take(10) {
        println!(
            "{:<16} {:<16} l={:.3e} lambda={:.4e}{:+.4e}i omega={:.3e} |mu|={:.3e} err={:.2e} tol={:.2e} kappa={:.2e} pass={}",
            o.p.theory.name(),
            o.p.section,
            o.p.s.l,
            o.p.lambda.re,
            o.p.lambda.im,
            o.p.omega,
            o.mu,
            o.err,
            o.tol,
            o.kappa.unwrap_or(f64::NAN),
            o.pass
        );
    }
}

fn production_k4(p: &Point) -> [[Complex64; 4]; 4] {
    kernels::k4_complex(p.theory, &p.s, p.lambda, p.omega)
}

fn assert_all_pass(outcomes: &[Outcome], min: usize) {
    let fails = outcomes.iter().filter(|o| !o.pass).count();
    assert!(outcomes.len() > min, "sweep too small: {}", outcomes.len());
    assert_eq!(
        fails,
        0,
        "{fails} of {} points exceed the tolerance (table above)",
        outcomes.len()
    );
}

#[test]
fn k4_complex_matches_reference_everywhere() {
    let start = std::time::Instant::now();
    let pts = sweep();
    let outcomes: Vec<Outcome> = pts
        .par_iter()
        .filter_map(|&p| check_k4(p, &production_k4))
        .collect();
    report(
        "kernels::k4_complex vs complex transfer-matrix reference",
        &outcomes,
    );
    println!(
        "{} points at a pole of the reference skipped; {:.1} s",
        pts.len() - outcomes.len(),
        start.elapsed().as_secs_f64()
    );
    assert_all_pass(&outcomes, 1000);
}

#[test]
fn k8_complex_matches_reference() {
    // Every fifth point: k8_complex is assembled from k4_complex(lambda) and
    // k4_complex(-lambda), which the k4 test covers fully.
    let start = std::time::Instant::now();
    let pts: Vec<Point> = sweep().into_iter().step_by(5).collect();
    let outcomes: Vec<Outcome> = pts.par_iter().filter_map(|&p| check_k8(p)).collect();
    report(
        "kernels::k8_complex vs complex transfer-matrix reference",
        &outcomes,
    );
    println!("{:.1} s", start.elapsed().as_secs_f64());
    assert_all_pass(&outcomes, 200);
}

/// On the real axis the complex kernels are the real ones (a different regime structure:
/// one closed form with both roots scaled against the hyperbolic and trigonometric kernels).
#[test]
fn complex_kernels_equal_the_real_ones_on_the_real_axis() {
    let mut worst4 = 0.0f64;
    let mut worst8 = 0.0f64;
    let mut n = 0;
    for p in sweep().into_iter().filter(|p| p.lambda.im == 0.0) {
        let lam = p.lambda.re;
        let k4r = kernels::k4(p.theory, &p.s, lam, p.omega);
        let k4r: [[Complex64; 4]; 4] =
            std::array::from_fn(|i| std::array::from_fn(|j| Complex64::new(k4r[i][j], 0.0)));
        let k4c = kernels::k4_complex(p.theory, &p.s, p.lambda, p.omega);
        let k8r = kernels::k8(p.theory, &p.s, lam, p.omega);
        let k8c = kernels::k8_complex(p.theory, &p.s, p.lambda, p.omega);
        let (e4, e8) = (normwise(&k4c, &k4r), normwise(&k8c, &k8r));
        // Both are f64 evaluations: near a pole they may differ by the conditioning.
        let kappa = if e4.max(e8) > 1e-14 {
            condition_number_complex(p.theory, &p.s, p.lambda, p.omega)
                .unwrap_or(f64::INFINITY)
                .max(
                    condition_number_complex(p.theory, &p.s, -p.lambda, p.omega)
                        .unwrap_or(f64::INFINITY),
                )
        } else {
            1.0
        };
        let tol = 1e-14 * (kappa / 10.0).max(1.0);
        assert!(
            e4 <= tol && e8 <= tol,
            "{p:?}: k4 {e4:.2e}, k8 {e8:.2e}, kappa {kappa:.2e}"
        );
        worst4 = worst4.max(e4 / (kappa / 10.0).max(1.0));
        worst8 = worst8.max(e8 / (kappa / 10.0).max(1.0));
        n += 1;
    }
    println!("real axis, {n} points: k4 worst {worst4:.2e}, k8 worst {worst8:.2e} (kappa-relaxed)");
    assert!(n > 100);
}

/// The reference has converged where it is used: 128 more bits change nothing beyond the
/// last place (every eleventh point).
#[test]
fn complex_reference_is_converged_over_the_sweep() {
    let pts: Vec<Point> = sweep().into_iter().step_by(11).collect();
    let worst = pts
        .par_iter()
        .filter_map(|p| {
            let bits = working_precision_complex(p.theory, &p.s, p.lambda, p.omega).ok()?;
            let k = k4_reference_complex(p.theory, &p.s, p.lambda, p.omega).ok()?;
            let more =
                k4_reference_complex_with_precision(p.theory, &p.s, p.lambda, p.omega, bits + 128)
                    .ok()?;
            let e = normwise(&k, &more);
            assert!(e <= 2.3e-16, "not converged at {p:?}: {e:.3e}");
            Some(e)
        })
        .reduce(|| 0.0, f64::max);
    println!("complex reference self-convergence (+128 bits): worst {worst:.2e}");
}

/// The harness flags an inaccurate kernel: a 100-bit reference at `|mu| ~ 30`.
#[test]
fn harness_flags_an_inexact_kernel() {
    let coarse = |p: &Point| {
        k4_reference_complex_with_precision(p.theory, &p.s, p.lambda, p.omega, 100)
            .unwrap_or([[Complex64::new(f64::NAN, 0.0); 4]; 4])
    };
    let s = element(0.02, 0.0, 0.3, BeamTheory::Timoshenko);
    let dir = direction(1.0, 0.1);
    let t = aim(BeamTheory::Timoshenko, &s, dir, 1.0, 30.0);
    let p = Point {
        theory: BeamTheory::Timoshenko,
        section: "solid d=0.02",
        s,
        lambda: dir * t,
        omega: t,
        label: "harness",
    };
    let o = check_k4(p, &coarse).expect("not a pole");
    assert!(
        !o.pass && o.err > 1e-11,
        "a 100-bit reference must fail: {o:?}"
    );
}

/// The damped analysis's one element evaluation (`kernels::k8_complex`, behind every damped element) against the f64
/// transfer-matrix element `dsm_reference::complex_element`.
mod damped_element {
    use dsm_reference::complex_element::k8_complex_reference;
    use dsm_runtime::kernels::k8_complex as k8;
    use dsm_runtime::kernels::SectionConstants;
    use dsm_runtime::BeamTheory;
    use num_complex::Complex64;

    /// The generated kernel and the f64 transfer-matrix element (an independent route, exact to
    /// ~1e-13 for mu <= 3) agree where both are accurate.
    #[test]
    fn generated_kernel_matches_the_transfer_matrix_element() {
        let s = SectionConstants {
            l: 0.25,
            ej: 2.06e11 * std::f64::consts::PI * 0.05f64.powi(4) / 64.0,
            rho_a: 7800.0 * std::f64::consts::PI * 0.05f64.powi(2) / 4.0,
            rho_j: 7800.0 * std::f64::consts::PI * 0.05f64.powi(4) / 64.0,
            shear_c: 1.0 / (0.886 * 7.9e10 * std::f64::consts::PI * 0.05f64.powi(2) / 4.0),
        };
        let mut worst = 0.0f64;
        for theory in BeamTheory::ALL {
            for (re, im) in [
                (300.0, 15.0),
                (1500.0, -80.0),
                (4000.0, 400.0),
                (50.0, 20.0),
            ] {
                for omega in [0.0, 1200.0] {
                    let lambda = Complex64::new(re, im);
                    let a = k8(theory, &s, lambda, omega);
                    let b = k8_complex_reference(theory, &s, lambda, omega);
                    let norm = b.iter().flatten().map(|z| z.norm()).fold(0.0, f64::max);
                    for (ra, rb) in a.iter().zip(&b) {
                        for (za, zb) in ra.iter().zip(rb) {
                            worst = worst.max((za - zb).norm() / norm);
                        }
                    }
                }
            }
        }
        assert!(worst < 1e-11, "worst {worst:e}");
    }
}

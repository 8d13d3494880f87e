//! Certifies the production element kernels `kernels::k4` and `kernels::k8` against the
//! independent arbitrary-precision transfer-matrix reference, over a deterministic sweep of
//! every regime docs/theory.md section 7 warns about: `mu` from 1e-6 to 1e3 (by frequency and by
//! length), `lambda -> 0` with and without spin, `lambda = 0`, `W > 0`, `W < 0` and points
//! straddling `W = 0` by 1e-3 .. 1e-9, synchronous forward and backward and general whirl, very
//! short and long elements, all four beam theories, a solid and a hollow shaft.
//!
//! Requirement: norm-wise relative error `max|dK| / max|K| <= 1e-12` and no NaN/inf. Near an
//! element pole no f64 kernel can meet that (the answer is ill-conditioned), so the tolerance
//! is relaxed to `1e-12 kappa / 1e3` where the reference's condition number `kappa` exceeds 1e3,
//! and beyond `kappa = 1e6` (within about 1e-6 of a pole) only finiteness is required.

use dsm_reference::transfer::{
    condition_number, invariants, k4_reference, k4_reference_with_precision, k8_reference,
    working_precision,
};
use dsm_reference::ReferenceError;
use dsm_runtime::kernels::{self, SectionConstants};
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use num_complex::Complex64;

const STRICT: f64 = 1e-12;
/// Above this condition number the tolerance grows with it.
const KAPPA_STRICT: f64 = 1e3;
/// Above this condition number (about 1e-6 from a pole) only finiteness is checked.
const KAPPA_POLE: f64 = 1e6;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Regime {
    Static,
    Mu(i32),
    Straddle,
}

#[derive(Debug, Clone, Copy)]
struct Point {
    theory: BeamTheory,
    section: &'static str,
    s: SectionConstants,
    lambda: f64,
    omega: f64,
    straddle: bool,
}

#[derive(Debug, Clone, Copy)]
struct Outcome {
    p: Point,
    v: f64,
    w: f64,
    mu1: f64,
    mu2: f64,
    err: f64,
    tol: f64,
    kappa: Option<f64>,
    pass: bool,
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

/// `max(|mu1|, mu2)` in f64, only to aim the sweep at a target `mu`.
fn mu_scale(theory: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64) -> f64 {
    let m = s.rho_a * lambda * lambda;
    let r = if theory.has_rotary_inertia() {
        s.rho_j * lambda * (lambda - 2.0 * omega)
    } else {
        0.0
    };
    let c = if theory.has_shear() { s.shear_c } else { 0.0 };
    let v = s.l * s.l / 2.0 * (m * c + r / s.ej);
    let w = s.l.powi(4) * m / s.ej * (1.0 - r * c);
    let root = (v * v + w).sqrt();
    (v + root).abs().sqrt().max((root - v).abs().sqrt())
}

/// The magnitude `lambda0 > 0` with `mu_scale(sign lambda0, ratio lambda0) = target`.
fn aim(theory: BeamTheory, s: &SectionConstants, sign: f64, ratio: f64, target: f64) -> f64 {
    let (mut lo, mut hi) = (-40.0f64, 40.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let lam = 10f64.powf(mid);
        if mu_scale(theory, s, sign * lam, ratio * lam) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    10f64.powf(0.5 * (lo + hi))
}

fn sweep() -> Vec<Point> {
    let mut pts = Vec::new();
    let mut push = |theory, section, s, lambda, omega, straddle| {
        pts.push(Point {
            theory,
            section,
            s,
            lambda,
            omega,
            straddle,
        })
    };
    // (sign of lambda, omega/|lambda|): no spin, synchronous forward and backward, and general
    // forward (r < 0) and backward whirl.
    let all_spins: [(f64, f64); 5] = [
        (1.0, 0.0),
        (1.0, 1.0),
        (-1.0, 1.0),
        (1.0, 2.3),
        (-1.0, 0.37),
    ];
    let few_spins: [(f64, f64); 3] = [(1.0, 0.0), (1.0, 1.0), (-1.0, 1.0)];
    for theory in BeamTheory::ALL {
        for (name, od, id) in sections() {
            // mu spanned by the frequency, at fixed length.
            for ratio in [0.001, 0.01, 0.05, 0.3, 2.0, 30.0] {
                let s = element(od, id, ratio * od, theory);
                for target in [
                    1e-6, 1e-4, 1e-2, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0,
                ] {
                    let spins: &[(f64, f64)] = if target < 200.0 {
                        &all_spins
                    } else {
                        &few_spins
                    };
                    if target > 500.0 && !(ratio == 0.05 || ratio == 2.0) {
                        continue;
                    }
                    for &(sign, om) in spins {
                        let lam = aim(theory, &s, sign, om, target);
                        push(theory, name, s, sign * lam, om * lam, false);
                    }
                }
                // The static matrix, with and without spin.
                push(theory, name, s, 0.0, 0.0, false);
                push(theory, name, s, 0.0, 3000.0, false);
            }
            // mu spanned by the length, at fixed whirl and spin.
            for (lam, om) in [(300.0, 300.0), (-2e4, 1e4)] {
                for k in 0..10 {
                    let ratio = 0.001 * 30000f64.powf(k as f64 / 9.0);
                    push(
                        theory,
                        name,
                        element(od, id, ratio * od, theory),
                        lam,
                        om,
                        false,
                    );
                }
            }
            // lambda -> 0, with and without spin, both whirl directions.
            for ratio in [0.01, 1.0, 30.0] {
                let s = element(od, id, ratio * od, theory);
                for lam in [1e-9, 1e-6, 1e-3] {
                    for om in [0.0, 1e5] {
                        push(theory, name, s, lam, om, false);
                        push(theory, name, s, -lam, om, false);
                    }
                }
            }
        }
    }
    // W = 0 at lambda != 0 needs shear and rotary inertia: 1 = r c, i.e.
    // lambda^2 - 2 omega lambda - kappa G A / rhoJ = 0.
    for (name, od, id) in sections() {
        for ratio in [0.01, 0.3, 3.0] {
            let s = element(od, id, ratio * od, BeamTheory::Timoshenko);
            for om in [0.0, 3000.0] {
                let q = 1.0 / (s.shear_c * s.rho_j);
                for root in [om + (om * om + q).sqrt(), om - (om * om + q).sqrt()] {
                    for f in [0.0, 1e-3, -1e-3, 1e-6, -1e-6, 1e-9, -1e-9] {
                        push(BeamTheory::Timoshenko, name, s, root * (1.0 + f), om, true);
                    }
                }
            }
        }
    }
    // Around the first clamped-clamped root of Euler-Bernoulli elements (mu = 4.73004...), where
    // the tolerance follows the condition number and, closest in, only finiteness is asked.
    for (name, od, id) in sections() {
        for l in [0.3, 10.0 * od] {
            let s = element(od, id, l, BeamTheory::EulerBernoulli);
            let mu: f64 = 4.730040744862704;
            let pole = mu * mu * (s.ej / s.rho_a).sqrt() / (l * l);
            for f in [0.0, 1e-3, -1e-3, 1e-5, -1e-5, 1e-7, -1e-7] {
                push(
                    BeamTheory::EulerBernoulli,
                    name,
                    s,
                    pole * (1.0 + f),
                    0.0,
                    false,
                );
            }
        }
    }
    pts
}

fn normwise4(k: &[[f64; 4]; 4], r: &[[f64; 4]; 4]) -> f64 {
    let (mut d, mut n) = (0.0f64, 0.0f64);
    for i in 0..4 {
        for j in 0..4 {
            let e = (k[i][j] - r[i][j]).abs();
            d = if e.is_nan() { f64::INFINITY } else { d.max(e) };
            n = n.max(r[i][j].abs());
        }
    }
    d / n
}

fn normwise8(k: &[[Complex64; 8]; 8], r: &[[Complex64; 8]; 8]) -> f64 {
    let (mut d, mut n) = (0.0f64, 0.0f64);
    for i in 0..8 {
        for j in 0..8 {
            let e = (k[i][j] - r[i][j]).norm();
            d = if e.is_nan() { f64::INFINITY } else { d.max(e) };
            n = n.max(r[i][j].norm());
        }
    }
    d / n
}

/// Judges one point; `None` when the reference itself says it is at a pole.
fn judge(p: Point, err: f64, finite: bool) -> Option<Outcome> {
    let inv = invariants(p.theory, &p.s, p.lambda, p.omega).expect("invariants");
    let mut kappa = None;
    let mut tol = STRICT;
    // `err` is +inf, never NaN, when the kernel fails outright.
    if err > STRICT && finite {
        let k = match condition_number(p.theory, &p.s, p.lambda, p.omega) {
            Ok(k) => k,
            Err(ReferenceError::Pole { .. }) => f64::INFINITY,
            Err(e) => panic!("{e}"),
        };
        kappa = Some(k);
        tol = STRICT * (k / KAPPA_STRICT).max(1.0);
    }
    let near_pole = kappa.is_some_and(|k| k > KAPPA_POLE);
    let pass = finite && (err <= tol || near_pole);
    let mu1 = if inv.mu1_imaginary { -inv.mu1 } else { inv.mu1 };
    Some(Outcome {
        p,
        v: inv.v,
        w: inv.w,
        mu1,
        mu2: inv.mu2,
        err,
        tol,
        kappa,
        pass,
    })
}

fn check_k4(p: Point, kernel: &dyn Fn(&Point) -> [[f64; 4]; 4]) -> Option<Outcome> {
    let reference = match k4_reference(p.theory, &p.s, p.lambda, p.omega) {
        Ok(k) => k,
        Err(ReferenceError::Pole { .. }) => return None,
        Err(e) => panic!("{e}"),
    };
    let k = kernel(&p);
    let finite = k.iter().flatten().all(|x| x.is_finite());
    judge(
        p,
        if finite {
            normwise4(&k, &reference)
        } else {
            f64::INFINITY
        },
        finite,
    )
}

fn check_k8(p: Point) -> Option<Outcome> {
    let reference = match k8_reference(p.theory, &p.s, p.lambda, p.omega) {
        Ok(k) => k,
        Err(ReferenceError::Pole { .. }) => return None,
        Err(e) => panic!("{e}"),
    };
    let k = kernels::k8(p.theory, &p.s, p.lambda, p.omega);
    let finite = k
        .iter()
        .flatten()
        .all(|x| x.re.is_finite() && x.im.is_finite());
    // The 8x8 combines Kf(lambda) and Kf(-lambda): judge it by the worse-conditioned of them.
    let err = if finite {
        normwise8(&k, &reference)
    } else {
        f64::INFINITY
    };
    let fwd = judge(p, err, finite)?;
    let bwd = judge(
        Point {
            lambda: -p.lambda,
            ..p
        },
        err,
        finite,
    )?;
    Some(if fwd.tol >= bwd.tol {
        fwd
    } else {
        Outcome { p, ..bwd }
    })
}

fn regime(o: &Outcome) -> Regime {
    if o.p.straddle {
        Regime::Straddle
    } else if o.p.lambda == 0.0 {
        Regime::Static
    } else {
        Regime::Mu(o.mu1.abs().max(o.mu2).log10().floor().clamp(-7.0, 3.0) as i32)
    }
}

fn report(title: &str, outcomes: &[Outcome]) {
    println!("\n== {title}: {} points ==", outcomes.len());
    println!(
        "{:<16} {:<10} {:>4} {:>6} {:>10} {:>5}",
        "theory", "regime", "W", "n", "max err", "fail"
    );
    let mut keys: Vec<(&str, Regime, bool)> = outcomes
        .iter()
        .map(|o| (o.p.theory.name(), regime(o), o.w < 0.0))
        .collect();
    keys.sort();
    keys.dedup();
    for key in keys {
        let group: Vec<&Outcome> = outcomes
            .iter()
            .filter(|o| (o.p.theory.name(), regime(o), o.w < 0.0) == key)
            .collect();
        let worst = group.iter().map(|o| o.err).fold(0.0, f64::max);
        let fails = group.iter().filter(|o| !o.pass).count();
        let label = match key.1 {
            Regime::Static => "lam=0".to_string(),
            Regime::Straddle => "W~0".to_string(),
            Regime::Mu(d) => format!("mu~1e{d}"),
        };
        println!(
            "{:<16} {:<10} {:>4} {:>6} {:>10.2e} {:>5}",
            key.0,
            label,
            if key.2 { "<0" } else { ">=0" },
            group.len(),
            worst,
            fails
        );
    }
    let mut sorted: Vec<&Outcome> = outcomes.iter().collect();
    sorted.sort_by(|a, b| {
        b.err
            .partial_cmp(&a.err)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    println!("worst 10:");
    println!(
        "{:<16} {:<16} {:>10} {:>11} {:>11} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>5}",
        "theory",
        "section",
        "l [m]",
        "lambda",
        "omega",
        "V",
        "W",
        "mu1",
        "err",
        "tol",
        "kappa",
        "pass"
    );
    for o in sorted.iter().take(10) {
        println!(
            "{:<16} {:<16} {:>10.3e} {:>11.4e} {:>11.4e} {:>10.3e} {:>10.3e} {:>10.3e} {:>9.2e} {:>9.2e} {:>9.2e} {:>5}",
            o.p.theory.name(),
            o.p.section,
            o.p.s.l,
            o.p.lambda,
            o.p.omega,
            o.v,
            o.w,
            o.mu1,
            o.err,
            o.tol,
            o.kappa.unwrap_or(f64::NAN),
            o.pass
        );
    }
}

fn production_k4(p: &Point) -> [[f64; 4]; 4] {
    kernels::k4(p.theory, &p.s, p.lambda, p.omega)
}

#[test]
fn k4_matches_reference_everywhere() {
    let start = std::time::Instant::now();
    let pts = sweep();
    let outcomes: Vec<Outcome> = pts
        .iter()
        .filter_map(|&p| check_k4(p, &production_k4))
        .collect();
    report("kernels::k4 vs transfer-matrix reference", &outcomes);
    if let Ok(path) = std::env::var("DSM_ACCURACY_CSV") {
        // Full per-point dump for error maps; only on request.
        let mut csv =
            String::from("theory,section,l,lambda,omega,V,W,mu1,mu2,err,tol,kappa,pass\n");
        for o in &outcomes {
            csv += &format!(
                "{},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{}\n",
                o.p.theory.name(),
                o.p.section,
                o.p.s.l,
                o.p.lambda,
                o.p.omega,
                o.v,
                o.w,
                o.mu1,
                o.mu2,
                o.err,
                o.tol,
                o.kappa.unwrap_or(f64::NAN),
                o.pass
            );
        }
        std::fs::write(&path, csv).expect("write DSM_ACCURACY_CSV");
    }
    let skipped = pts.len() - outcomes.len();
    let fails = outcomes.iter().filter(|o| !o.pass).count();
    println!(
        "{skipped} points at a pole of the reference skipped; {:.1} s",
        start.elapsed().as_secs_f64()
    );
    assert!(outcomes.len() > 1000, "sweep too small: {}", outcomes.len());
    assert_eq!(
        fails,
        0,
        "{fails} of {} points exceed the tolerance (table above)",
        outcomes.len()
    );
}

#[test]
fn k8_matches_reference_everywhere() {
    // Every fifth point of the sweep: k8 is assembled from k4(lambda) and k4(-lambda), which
    // the k4 test covers fully; this checks the assembly of Eq. 31 in every regime.
    let start = std::time::Instant::now();
    let pts: Vec<Point> = sweep().into_iter().step_by(5).collect();
    let outcomes: Vec<Outcome> = pts.iter().filter_map(|&p| check_k8(p)).collect();
    report("kernels::k8 vs transfer-matrix reference", &outcomes);
    println!("{:.1} s", start.elapsed().as_secs_f64());
    let fails = outcomes.iter().filter(|o| !o.pass).count();
    assert!(outcomes.len() > 200, "sweep too small: {}", outcomes.len());
    assert_eq!(
        fails,
        0,
        "{fails} of {} points exceed the tolerance (table above)",
        outcomes.len()
    );
}

/// The reference has converged at every point it is used: 128 more bits change nothing
/// beyond the last place (checked on every seventh point of the sweep).
#[test]
fn reference_is_converged_over_the_sweep() {
    let start = std::time::Instant::now();
    let mut worst = 0.0f64;
    for p in sweep().into_iter().step_by(7) {
        let bits = working_precision(p.theory, &p.s, p.lambda, p.omega).expect("precision");
        let Ok(k) = k4_reference(p.theory, &p.s, p.lambda, p.omega) else {
            continue;
        };
        let more = k4_reference_with_precision(p.theory, &p.s, p.lambda, p.omega, bits + 128)
            .expect("reference");
        let e = normwise4(&k, &more);
        assert!(e <= 2.3e-16, "not converged at {p:?}: {e:.3e}");
        worst = worst.max(e);
    }
    println!(
        "reference self-convergence (+128 bits): worst {worst:.2e}, {:.1} s",
        start.elapsed().as_secs_f64()
    );
}

/// The harness itself: it passes an exact kernel and flags an inaccurate one.
#[test]
fn harness_passes_exact_and_flags_inexact_kernels() {
    let pts: Vec<Point> = sweep().into_iter().step_by(37).collect();
    let exact = |p: &Point| k4_reference(p.theory, &p.s, p.lambda, p.omega).expect("reference");
    let outcomes: Vec<Outcome> = pts.iter().filter_map(|&p| check_k4(p, &exact)).collect();
    assert!(outcomes.len() > 50);
    assert!(
        outcomes.iter().all(|o| o.pass && o.err == 0.0),
        "the reference must pass against itself"
    );
    // mu1 ~ 30 cancels about 90 bits: a 100-bit reference keeps only a few digits.
    let coarse = |p: &Point| {
        k4_reference_with_precision(p.theory, &p.s, p.lambda, p.omega, 100)
            .unwrap_or([[f64::NAN; 4]; 4])
    };
    for theory in [BeamTheory::EulerBernoulli, BeamTheory::Timoshenko] {
        let s = element(0.02, 0.0, 0.3, theory);
        let lam = aim(theory, &s, 1.0, 1.0, 30.0);
        let p = Point {
            theory,
            section: "solid d=0.02",
            s,
            lambda: lam,
            omega: lam,
            straddle: false,
        };
        let o = check_k4(p, &coarse).expect("not a pole");
        assert!(
            o.mu1 > 25.0 && !o.pass && o.err > 1e-11,
            "{theory}: a 100-bit reference must fail: {o:?}"
        );
    }
}

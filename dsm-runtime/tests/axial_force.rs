//! Axial force in the shaft element, end to end, against closed forms independent of the
//! element kernels.
//!
//! A uniform shaft pinned at both ends, cut into any number of elements, has the modes
//! `z = Z sin(k s)`, `psi = Psi cos(k s)`, `k = n pi/L`, exactly in every beam theory with the
//! axial force `P` on the slope (docs/theory.md section 12): they satisfy `z = 0` and
//! `M = EJ psi' = 0` at both ends and every element's field equations. Substituted into the
//! field equations they leave, per `n`, the 2x2 determinant
//!
//! ```text
//! | kGA k^2 + P k^2 - m      -kGA k          |
//! | -kGA k                   EJ k^2 + kGA - r |  = 0,
//! ```
//!
//! `m = rhoA lambda^2`, `r = rhoJ (lambda^2 - 2 omega lambda)`; divided by `kGA`:
//! `EJ k^4 - r k^2 + (P k^2 - m)(EJ k^2 c + 1 - r c) = 0`, `c = 1/(kGA)` (0 without shear,
//! `r = 0` without rotary inertia). Synchronous whirl (`lambda = +-omega`) makes it a quadratic
//! in `omega^2`, solved in closed form; at a fixed spin it is a quartic in `lambda`, whose
//! real roots are bracketed and bisected in `f64` on the determinant itself.

use dsm_runtime::*;
use std::f64::consts::PI;

const L: f64 = 1.2;
const OD: f64 = 0.05;

fn steel() -> Material {
    Material::with_poisson(2.06e11, 7800.0, 0.3).unwrap()
}

/// The section constants of the shaft: `(EJ, rhoA, rhoJ, c)` with the theory's terms.
fn constants(theory: BeamTheory) -> (f64, f64, f64, f64) {
    let el = ShaftElement::new(L, OD, 0.0, steel(), None, theory).unwrap();
    let s = el.section_constants();
    let rho_j = if theory.has_rotary_inertia() {
        s.rho_j
    } else {
        0.0
    };
    let c = if theory.has_shear() { s.shear_c } else { 0.0 };
    (s.ej, s.rho_a, rho_j, c)
}

/// The buckling load of the pinned-pinned shaft [N] (mode `n = 1` at `lambda = 0`).
fn rotor_buckling_load(theory: BeamTheory) -> f64 {
    let (ej, _, _, c) = constants(theory);
    let k2 = (PI / L).powi(2);
    ej * k2 / (1.0 + ej * k2 * c)
}

fn pinned_shaft(theory: BeamTheory, elements: usize, p: f64) -> Rotor {
    let els = (0..elements)
        .map(|_| {
            ShaftElement::new(L / elements as f64, OD, 0.0, steel(), None, theory)
                .unwrap()
                .with_axial_force(p)
                .unwrap()
        })
        .collect();
    let supports = [0, elements]
        .map(|node| Support {
            node,
            kind: SupportKind::Pinned,
        })
        .to_vec();
    Rotor::new("pinned", els, vec![], vec![], supports, vec![]).unwrap()
}

/// The determinant of mode `n` at whirl `lambda` and spin `omega` [rad/s], divided by `kGA`.
fn determinant(theory: BeamTheory, p: f64, n: usize, lambda: f64, omega: f64) -> f64 {
    let (ej, rho_a, rho_j, c) = constants(theory);
    let k2 = (n as f64 * PI / L).powi(2);
    let m = rho_a * lambda * lambda;
    let r = rho_j * (lambda * lambda - 2.0 * omega * lambda);
    ej * k2 * k2 - r * k2 + (p * k2 - m) * (ej * k2 * c + 1.0 - r * c)
}

/// The positive synchronous roots `omega` [rad/s] of mode `n`: `lambda = sense * omega`.
fn synchronous_roots(theory: BeamTheory, p: f64, n: usize, sense: f64) -> Vec<f64> {
    let (ej, rho_a, rho_j, c) = constants(theory);
    let k2 = (n as f64 * PI / L).powi(2);
    // r = alpha x with x = omega^2: alpha = rhoJ (1 - 2 sense).
    let alpha = rho_j * (1.0 - 2.0 * sense);
    let a0 = ej * k2 * c + 1.0;
    let qa = rho_a * alpha * c;
    let qb = -alpha * k2 - p * k2 * alpha * c - rho_a * a0;
    let qc = ej * k2 * k2 + p * k2 * a0;
    let xs = if qa == 0.0 {
        vec![-qc / qb]
    } else {
        let d = (qb * qb - 4.0 * qa * qc).sqrt();
        let q = -0.5 * (qb + d.copysign(qb));
        vec![q / qa, qc / q]
    };
    xs.into_iter().filter(|x| *x > 0.0).map(f64::sqrt).collect()
}

/// The real roots `lambda` of mode `n` at spin `omega` in `(0, top]` (sense +1) or
/// `[-top, 0)` (sense -1), bisected to the last bit.
fn whirl_roots(theory: BeamTheory, p: f64, n: usize, omega: f64, sense: f64, top: f64) -> Vec<f64> {
    let f = |x: f64| determinant(theory, p, n, sense * x, omega);
    let steps = 20000;
    let mut out = Vec::new();
    let mut a = top * 1e-9;
    let mut fa = f(a);
    for i in 1..=steps {
        let b = top * i as f64 / steps as f64;
        let fb = f(b);
        if fa.signum() != fb.signum() {
            let (mut lo, mut hi, flo) = (a, b, fa);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if f(mid).signum() == flo.signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push(sense * 0.5 * (lo + hi));
        }
        (a, fa) = (b, fb);
    }
    out
}

fn assert_close(got: &[f64], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: {got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        let rel = ((g - w) / w).abs();
        assert!(
            rel <= tol,
            "{what}: {g} vs {w} ({rel:e})\n{got:?}\n{want:?}"
        );
    }
}

/// Forces as fractions of the pinned shaft's buckling load: compression, tension.
const FRACTIONS: [f64; 4] = [-0.9, -0.4, 0.5, 6.0];

#[test]
fn pinned_shaft_critical_speeds_match_the_closed_form_in_all_theories() {
    let count = 6;
    for theory in BeamTheory::ALL {
        for elements in [1, 4] {
            for frac in FRACTIONS {
                let p = frac * rotor_buckling_load(theory);
                let rotor = pinned_shaft(theory, elements, p);
                for (sense, direction) in [(1.0, Direction::Forward), (-1.0, Direction::Backward)] {
                    let got: Vec<f64> =
                        critical_speeds(&rotor, CriticalQuery::First(count).direction(direction))
                            .unwrap_or_else(|e| panic!("{theory} {elements} {frac}: {e}"))
                            .iter()
                            .map(|c| c.speed)
                            .collect();
                    let mut want: Vec<f64> = (1..=2 * count)
                        .flat_map(|n| synchronous_roots(theory, p, n, sense))
                        .collect();
                    want.sort_by(f64::total_cmp);
                    want.truncate(count);
                    let what = format!("{theory}, {elements} elements, P/Pb {frac}, sense {sense}");
                    assert_close(&got, &want, 1e-12, &what);
                }
            }
        }
    }
}

#[test]
fn pinned_shaft_whirl_speeds_match_the_closed_form_in_all_theories() {
    let count = 6;
    for theory in BeamTheory::ALL {
        for frac in FRACTIONS {
            let p = frac * rotor_buckling_load(theory);
            let rotor = pinned_shaft(theory, 3, p);
            // A spin near the first critical speed, where the gyroscopic terms matter.
            let spin = 1.3 * synchronous_roots(theory, p, 1, 1.0)[0];
            // Whirl speeds are reported as |lambda| with their whirl class.
            let found = whirl_speeds(&rotor, spin, CriticalQuery::First(count))
                .unwrap_or_else(|e| panic!("{theory} {frac}: {e}"));
            let got: Vec<f64> = found.iter().map(|w| w.speed).collect();
            let top = 1.5 * got.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let mut want: Vec<f64> = (1..=2 * count)
                .flat_map(|n| {
                    let mut r = whirl_roots(theory, p, n, spin, 1.0, top);
                    r.extend(whirl_roots(theory, p, n, spin, -1.0, top));
                    r
                })
                .collect();
            want.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
            want.truncate(count);
            let abs: Vec<f64> = want.iter().map(|x| x.abs()).collect();
            assert_close(&got, &abs, 1e-12, &format!("{theory} P/Pb {frac}"));
            // The sense of whirl: forward roots of the determinant are the forward whirl speeds.
            if theory.has_rotary_inertia() {
                for (w, x) in found.iter().zip(&want) {
                    let forward = w.whirl == WhirlClass::Forward;
                    assert_eq!(forward, *x > 0.0, "{theory} P/Pb {frac}: {} {x}", w.speed);
                }
            }
        }
    }
}

/// The damped solver (complex-whirl axial kernels) on the undamped pinned shaft finds the
/// same whirl speeds, with zero growth.
#[test]
fn pinned_shaft_damped_eigenvalues_are_the_closed_form_whirl_speeds() {
    let theory = BeamTheory::Timoshenko;
    for frac in [-0.6, 2.0] {
        let p = frac * rotor_buckling_load(theory);
        let rotor = pinned_shaft(theory, 2, p);
        let spin = 800.0;
        let first = synchronous_roots(theory, p, 1, 1.0)[0];
        let sol = first_damped_eigenvalues(&rotor, spin, 3, first, 1e6)
            .unwrap_or_else(|e| panic!("P/Pb {frac}: {e}"));
        let got: Vec<f64> = sol.eigenvalues.iter().map(|e| e.lambda.re).collect();
        let top = 2.0 * got.iter().fold(0.0f64, |m, x| m.max(*x));
        let mut want: Vec<f64> = (1..=4)
            .flat_map(|n| {
                let mut r = whirl_roots(theory, p, n, spin, 1.0, top);
                r.extend(whirl_roots(theory, p, n, spin, -1.0, top));
                r
            })
            .map(f64::abs)
            .collect();
        want.sort_by(f64::total_cmp);
        want.truncate(got.len());
        assert_close(&got, &want, 1e-9, &format!("damped, P/Pb {frac}"));
        for e in &sol.eigenvalues {
            assert!(e.lambda.im.abs() <= 1e-9 * e.lambda.re, "{:?}", e.lambda);
        }
    }
}

/// Compressed past the shaft's buckling load (but each element below its own clamped-clamped
/// load, so the elements are accepted): a typed error naming the force, not a count.
#[test]
fn a_buckled_rotor_is_refused_naming_the_force() {
    for theory in BeamTheory::ALL {
        let p = -1.05 * rotor_buckling_load(theory);
        let rotor = pinned_shaft(theory, 4, p);
        match critical_speeds(&rotor, CriticalQuery::First(2)) {
            Err(CriticalError::Buckled {
                axial_force,
                element,
                ..
            }) => {
                assert_eq!(axial_force, p);
                assert!(element < 4);
            }
            other => panic!("{theory}: {other:?}"),
        }
        let msg = whirl_speeds(&rotor, 100.0, CriticalQuery::First(2))
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("buckles") && msg.contains("axial_force"),
            "{msg}"
        );
    }
}

/// The element refuses a compression at its own clamped-clamped buckling load, which the
/// generated clamped-clamped determinant confirms is where the element's first clamped root
/// reaches zero frequency: just below it the determinant at rest is positive, just above
/// negative (computed through the exact kernels, not the formula of `buckling_load`).
#[test]
fn the_element_buckling_load_is_where_the_clamped_determinant_vanishes_at_rest() {
    for theory in BeamTheory::ALL {
        let el = ShaftElement::new(0.4, OD, 0.01, steel(), None, theory).unwrap();
        let pcc = el.buckling_load();
        assert!(el.with_axial_force(-0.999 * pcc).is_ok());
        let e = el.with_axial_force(-pcc).unwrap_err();
        assert_eq!(e.field, "axial_force");
        assert!(el.with_axial_force(f64::NAN).is_err());
        assert!(el.with_axial_force(f64::INFINITY).is_err());
        let s = el.section_constants();
        // A tiny whirl (the kernels at rest are the limit; the count uses this determinant's sign).
        let d = |f: f64| kernels::clamped_determinant_axial(theory, &s, 1e-6, 0.0, -f * pcc);
        assert!(
            d(0.999) > 0.0 && d(1.001) < 0.0,
            "{theory}: {} {}",
            d(0.999),
            d(1.001)
        );
    }
}

/// At rest the axial kernels are the static beam-column: with the stability functions of
/// structural analysis the rotational stiffness of a compressed Euler-Bernoulli element is
/// `EJ/l u (sin u - u cos u)/(2 - 2 cos u - u sin u)`, `u = l sqrt(-P/EJ)` (with tension the same
/// with `sinh`, `cosh`); and `lambda = 0` is the limit of the kernels at tiny `lambda`.
#[test]
fn static_axial_kernels_are_the_beam_column() {
    let el = ShaftElement::new(0.2, OD, 0.0, steel(), None, BeamTheory::EulerBernoulli).unwrap();
    let s = el.section_constants();
    let euler = 4.0 * PI * PI * s.ej / (s.l * s.l);
    for frac in [-0.95, -0.5, -0.05, 0.05, 0.5, 3.0, 30.0] {
        let p = frac * euler;
        let u = s.l * (p.abs() / s.ej).sqrt();
        let phi = if p < 0.0 {
            u * (u.sin() - u * u.cos()) / (2.0 - 2.0 * u.cos() - u * u.sin())
        } else {
            u * (u * u.cosh() - u.sinh()) / (2.0 - 2.0 * u.cosh() + u * u.sinh())
        };
        let k = kernels::k4_axial(BeamTheory::EulerBernoulli, &s, 0.0, 0.0, p);
        let expect = s.ej / s.l * phi;
        assert!(
            ((k[1][1] - expect) / expect).abs() < 1e-11,
            "P/Pe {frac}: {} vs {expect}",
            k[1][1]
        );
    }
    for theory in BeamTheory::ALL {
        let el = ShaftElement::new(0.2, OD, 0.0, steel(), None, theory).unwrap();
        let s = el.section_constants();
        let w1 = 22.37 / (s.l * s.l) * (s.ej / s.rho_a).sqrt();
        for frac in [-0.9, -0.3, 0.7, 10.0] {
            let p = frac * el.buckling_load();
            let k0 = kernels::k4_axial(theory, &s, 0.0, 0.0, p);
            let k1 = kernels::k4_axial(theory, &s, 1e-9 * w1, 0.0, p);
            let scale = k1.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
            for (a, b) in k0.iter().flatten().zip(k1.iter().flatten()) {
                assert!(
                    (a - b).abs() <= 1e-13 * scale,
                    "{theory} {frac}: {a} vs {b}"
                );
            }
        }
    }
}

/// Without a force the element is the plain element, bit for bit, through every front door.
#[test]
fn zero_force_is_the_plain_element_bit_for_bit() {
    for theory in BeamTheory::ALL {
        let el = ShaftElement::new(0.3, OD, 0.0, steel(), None, theory).unwrap();
        let zero = el.with_axial_force(0.0).unwrap();
        let s = el.section_constants();
        for (lambda, omega) in [(0.0, 0.0), (700.0, 700.0), (-3000.0, 1500.0), (9e4, 0.0)] {
            assert_eq!(
                zero.forward(lambda, omega),
                kernels::k4(theory, &s, lambda, omega)
            );
            assert_eq!(
                zero.anisotropic(lambda, omega),
                kernels::k8(theory, &s, lambda, omega)
            );
        }
    }
}

/// A stepped rotor with disks and isotropic bearings, every element under an axial force
/// (compression in some, tension in others): the consistent finite-element model with the
/// geometric stiffness (`fe`, Nelson elements, no formula shared with the kernels) converges to
/// the exact critical speeds at its order (differences of successive meshes falling 16x for
/// Rayleigh beams, 4x to 16x for Timoshenko ones), and its Richardson extrapolate lands on them.
#[test]
fn stepped_rotor_with_axial_force_matches_the_converged_fe_model() {
    use dsm_runtime::fe::{self, FeModel, Mesh, Whirl};
    let geometry = [
        (0.25, 0.06, 0.0),
        (0.1, 0.09, 0.03),
        (0.4, 0.07, 0.0),
        (0.2, 0.05, 0.0),
    ];
    for (theory, order) in [(BeamTheory::Rayleigh, 4), (BeamTheory::Timoshenko, 2)] {
        let elements: Vec<ShaftElement> = geometry
            .iter()
            .zip([-1.5e5, 1.0e5, -1.0e5, 2.0e5])
            .map(|(&(l, od, id), p)| {
                ShaftElement::new(l, od, id, steel(), None, theory)
                    .unwrap()
                    .with_axial_force(p)
                    .unwrap()
            })
            .collect();
        let plain: Vec<ShaftElement> = elements
            .iter()
            .map(|e| e.with_axial_force(0.0).unwrap())
            .collect();
        let bearing = |node| {
            Bearing::constant(
                node,
                BearingCoefficients {
                    kxx: 2e7,
                    kyy: 2e7,
                    ..Default::default()
                },
            )
            .unwrap()
        };
        let disks = vec![
            Disk::new(1, 8.0, 0.03, 0.05).unwrap(),
            Disk::new(3, 4.0, 0.01, 0.018).unwrap(),
        ];
        let bearings = vec![bearing(0), bearing(4)];
        let rotor = Rotor::new(
            "stepped",
            elements,
            disks.clone(),
            bearings.clone(),
            vec![],
            vec![],
        )
        .unwrap();
        let rotor0 = Rotor::new("stepped0", plain, disks, bearings, vec![], vec![]).unwrap();
        let exact = |r: &Rotor| -> Vec<f64> {
            critical_speeds(r, CriticalQuery::First(4).direction(Direction::Forward))
                .unwrap()
                .iter()
                .map(|c| c.speed)
                .collect()
        };
        let (x, x0) = (exact(&rotor), exact(&rotor0));
        let w: Vec<Vec<f64>> = [4, 8, 16]
            .iter()
            .map(|&n| {
                let model = FeModel::new(&rotor, &Mesh::Uniform(n)).unwrap();
                fe::critical_speeds(&model, Whirl::Forward).unwrap()[..4].to_vec()
            })
            .collect();
        for mode in 0..4 {
            // The force matters at this level.
            assert!(
                ((x[mode] - x0[mode]) / x0[mode]).abs() > 1e-3,
                "{theory} mode {mode}"
            );
            let (d1, d2) = (w[0][mode] - w[1][mode], w[1][mode] - w[2][mode]);
            let ratio = d1 / d2;
            let f = 2f64.powi(order);
            // h^p + h^(p+2): between 2^p and 2^(p+2) on coarse meshes.
            let hi = if order == 2 { 20.0 } else { 1.6 * f };
            assert!(
                ratio > 0.8 * f && ratio < hi,
                "{theory} mode {mode}: ratio {ratio} ({:?})",
                w.iter().map(|v| v[mode]).collect::<Vec<_>>()
            );
            // Two Richardson steps (orders p, p + 2).
            let a = (f * w[1][mode] - w[0][mode]) / (f - 1.0);
            let b = (f * w[2][mode] - w[1][mode]) / (f - 1.0);
            let g = 4.0 * f;
            let r = (g * b - a) / (g - 1.0);
            let rel = ((r - x[mode]) / x[mode]).abs();
            assert!(
                rel < 2e-6,
                "{theory} mode {mode}: FE {r} vs DSM {} ({rel:e})",
                x[mode]
            );
            // And the error of the finest mesh is smaller than the force's effect by far.
            assert!((w[2][mode] - x[mode]).abs() < 0.1 * (x[mode] - x0[mode]).abs());
        }
    }
}

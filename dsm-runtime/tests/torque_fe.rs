//! The exact torque element against the finite-element model with the same torque
//! (`fe::torque_stiffness`, the consistent semi-tangential geometric stiffness on Nelson's
//! element; docs/theory.md section 13): one uniform element meshed into `n` finite elements
//! and condensed onto its end nodes converges to the generated kernel `k4_torque_complex` as
//! the mesh is refined, at the rate of the element (h^4 shear-rigid, h^2 with shear), in all four theories, for real and
//! complex whirl, both senses of torque.
#![allow(clippy::needless_range_loop)] // matrix assembly by index

use dsm_runtime::fe::{torque_stiffness, NelsonElement};
use dsm_runtime::kernels::torque::k4_torque_complex;
use dsm_runtime::kernels::SectionConstants;
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use nalgebra::DMatrix;
use num_complex::Complex64;

fn section(l: f64, theory: BeamTheory) -> SectionConstants {
    let steel = Material::with_poisson(206e9, 7800.0, 0.3).expect("steel");
    ShaftElement::new(l, 0.06, 0.0, steel, None, theory)
        .expect("element")
        .section_constants()
}

/// The element of section `s` meshed into `n` equal finite elements, whirl matrix
/// `K + KT - lambda^2 M + lambda omega G`, condensed onto `(Z0, Psi0, Z1, Psi1)`.
fn condensed(
    theory: BeamTheory,
    s: &SectionConstants,
    n: usize,
    lambda: Complex64,
    omega: f64,
    torque: f64,
) -> [[Complex64; 4]; 4] {
    let piece = SectionConstants {
        l: s.l / n as f64,
        ..*s
    };
    let el = NelsonElement::new(theory, &piece);
    let kt = torque_stiffness(theory, &piece, torque);
    let m = el.mass();
    let dim = 2 * (n + 1);
    let mut k = DMatrix::<Complex64>::zeros(dim, dim);
    for e in 0..n {
        for i in 0..4 {
            for j in 0..4 {
                let v = Complex64::from(el.stiffness[i][j]) + kt[i][j] - lambda * lambda * m[i][j]
                    + lambda * omega * el.gyroscopic[i][j];
                k[(2 * e + i, 2 * e + j)] += v;
            }
        }
    }
    // Boundary (the end nodes) last: K_bb - K_bi K_ii^-1 K_ib.
    let inner: Vec<usize> = (2..2 * n).collect();
    let ends = [0, 1, 2 * n, 2 * n + 1];
    let kii = k.select_rows(&inner).select_columns(&inner);
    let kib = k.select_rows(&inner).select_columns(&ends);
    let kbi = k.select_rows(&ends).select_columns(&inner);
    let kbb = k.select_rows(&ends).select_columns(&ends);
    let x = kii.lu().solve(&kib).expect("interior not singular");
    let c = kbb - kbi * x;
    std::array::from_fn(|i| std::array::from_fn(|j| c[(i, j)]))
}

fn normwise(a: &[[Complex64; 4]; 4], b: &[[Complex64; 4]; 4]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, x| m.max(x.norm()));
    let diff = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).norm()));
    diff / scale
}

#[test]
fn refined_finite_elements_converge_to_the_exact_torque_element() {
    for theory in BeamTheory::ALL {
        let s = section(0.5, theory);
        // The first clamped-clamped frequency of the Euler-Bernoulli element at rest [rad/s].
        let w1 = 4.73f64.powi(2) / (s.l * s.l) * (s.ej / s.rho_a).sqrt();
        for (lambda, omega, theta) in [
            (Complex64::new(0.6 * w1, 0.0), 0.8 * w1, 0.7),
            (Complex64::new(-1.4 * w1, 0.0), 0.5 * w1, -1.2),
            (Complex64::new(0.9 * w1, 0.08 * w1), 0.3 * w1, 0.4),
        ] {
            let torque = 2.0 * theta * s.ej / s.l;
            let exact = k4_torque_complex(theory, &s, lambda, omega, torque);
            let meshes: Vec<[[Complex64; 4]; 4]> = [4, 8, 16, 32, 64]
                .iter()
                .map(|&n| condensed(theory, &s, n, lambda, omega, torque))
                .collect();
            let errors: Vec<f64> = meshes.iter().map(|k| normwise(k, &exact)).collect();
            // Converging at the element's rate: h^4 for the shear-rigid theories, h^2 with
            // shear (the quadratic rotation interpolation carries the torque's work), so each
            // halving gains a factor near 16 or 4.
            let p = if theory.has_shear() { 2 } else { 4 };
            let gain = f64::from(1 << p);
            for w in errors.windows(2) {
                assert!(
                    w[1] < w[0] / (0.75 * gain),
                    "{theory:?} lambda {lambda} theta {theta}: not converging {errors:?}"
                );
            }
            // Richardson's extrapolation of the two finest meshes removes the leading term and
            // comes far closer still: the limit is the exact element.
            let rich: [[Complex64; 4]; 4] = std::array::from_fn(|i| {
                std::array::from_fn(|j| (gain * meshes[4][i][j] - meshes[3][i][j]) / (gain - 1.0))
            });
            let e_rich = normwise(&rich, &exact);
            assert!(
                e_rich < errors[4] / 20.0 && e_rich < 1e-5,
                "{theory:?} lambda {lambda} theta {theta}: {errors:?}, extrapolated {e_rich:.2e}"
            );
            // Without the torque's matrix the model is visibly another one.
            let plain = normwise(&condensed(theory, &s, 32, lambda, omega, 0.0), &exact);
            assert!(plain > 1e2 * errors[4], "{theory:?}: torque has no effect");
        }
    }
}

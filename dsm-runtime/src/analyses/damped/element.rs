//! The one element evaluation of the damped solver: the 8x8 real-plane element matrix for
//! complex whirl `lambda`.
//!
//! Everything in [`super`] evaluates elements through [`k8`] only, so the kernel behind it
//! can be exchanged without touching the solver.

use crate::kernels::{ElementMatrix8, SectionConstants};
use crate::model::BeamTheory;
use num_complex::Complex64;

/// The 8x8 real-plane element matrix (Eq. 31, docs/theory.md section 4), DOFs
/// `(X0, a0, X1, a1, Y0, b0, Y1, b1)` [N/m, N, N m by entry], for complex whirl `lambda`
/// [rad/s] (motion `exp(i lambda t)`) at spin `omega` [rad/s], with `Kb = Kf(-lambda)`
/// continued analytically. Non-finite entries exactly at an element pole.
#[inline]
pub fn k8(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> ElementMatrix8 {
    crate::kernels::k8_complex(theory, s, lambda, omega)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::complex_element::k8_complex_reference;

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

//! The geometric stiffness of a constant torque in the Nelson element (docs/theory.md
//! section 13): the torque `T` acts along the normal of the cross-section, with
//! semi-tangential end moments, so its virtual work on the rotation field `Psi` is the
//! Hermitian form `(i T/2) int (conj(dPsi) Psi' - conj(dPsi)' Psi) ds`. With the element's
//! rotation shape functions `P` the matrix is
//!
//! ```text
//! KT[j][k] = (i T/2) int_0^l (P_j P_k' - P_j' P_k) ds       (i T times a real antisymmetric matrix)
//! ```
//!
//! added to the element's whirl matrix `K - lambda^2 M + lambda omega G`. In the
//! Euler-Bernoulli limit (`Phi = 0`) it is `(i T/l) [[0, 1, 0, -1], [-1, 0, 1, -l/2],
//! [0, -1, 0, 1], [1, l/2, -1, 0]]`: the Hermitian part of the torque matrix of ROSS's shaft
//! element, whose remainder `(i T/2) diag(0, 1, 0, -1)` is the axial (fixed-direction) end
//! torque (it cancels between neighbouring elements of equal torque).

use crate::kernels::{Complex64, SectionConstants};
use crate::model::BeamTheory;

/// The rotation shape functions `P` [rad/m, rad/rad] and their derivatives `P'` along `s`
/// at `xi = s/l` of the Nelson element with shear parameter `phi` (`fe::shape_functions`).
fn rotation_and_derivative(l: f64, phi: f64, xi: f64) -> ([f64; 4], [f64; 4]) {
    let (_, p) = super::shape_functions(l, phi, xi);
    let d = 1.0 + phi;
    let dp = [
        6.0 * (2.0 * xi - 1.0) / (d * l * l),
        (-4.0 + 6.0 * xi - phi) / (d * l),
        6.0 * (1.0 - 2.0 * xi) / (d * l * l),
        (-2.0 + 6.0 * xi + phi) / (d * l),
    ];
    (p, dp)
}

/// The torque's geometric stiffness [N/m, N, N m by entry] on `(Z0, Psi0, Z1, Psi1)` of the
/// element of section `s` in theory `theory` under the torque `torque` [N m]: Hermitian, to be
/// added to the whirl matrix.
pub fn torque_stiffness(
    theory: BeamTheory,
    s: &SectionConstants,
    torque: f64,
) -> [[Complex64; 4]; 4] {
    let l = s.l;
    let phi = if theory.has_shear() {
        12.0 * s.ej * s.shear_c / (l * l)
    } else {
        0.0
    };
    // Two-point Gauss-Legendre on [0, 1]: exact for the cubic integrands.
    let a = 0.5 / 3f64.sqrt();
    let mut k = [[Complex64::new(0.0, 0.0); 4]; 4];
    for xi in [0.5 - a, 0.5 + a] {
        let (p, dp) = rotation_and_derivative(l, phi, xi);
        for j in 0..4 {
            for (m, kjm) in k[j].iter_mut().enumerate() {
                let w = 0.5 * l * 0.5 * torque * (p[j] * dp[m] - dp[j] * p[m]);
                *kjm += Complex64::new(0.0, w);
            }
        }
    }
    k
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // entry-by-entry matrix checks
mod tests {
    use super::*;

    fn section() -> SectionConstants {
        SectionConstants {
            l: 0.3,
            ej: 6.3e5,
            rho_a: 15.3,
            rho_j: 2.4e-3,
            shear_c: 3.1e-9,
        }
    }

    #[test]
    fn euler_bernoulli_limit_is_the_closed_form() {
        let s = section();
        let t = 1.7e3;
        let k = torque_stiffness(BeamTheory::EulerBernoulli, &s, t);
        let l = s.l;
        let a = [
            [0.0, 1.0, 0.0, -1.0],
            [-1.0, 0.0, 1.0, -l / 2.0],
            [0.0, -1.0, 0.0, 1.0],
            [1.0, l / 2.0, -1.0, 0.0],
        ];
        for i in 0..4 {
            for j in 0..4 {
                let want = Complex64::new(0.0, t / l * a[i][j]);
                assert!((k[i][j] - want).norm() <= 1e-12 * t, "K[{i}][{j}]");
            }
        }
    }

    #[test]
    fn hermitian_in_every_theory() {
        let s = section();
        for theory in BeamTheory::ALL {
            let k = torque_stiffness(theory, &s, -900.0);
            for i in 0..4 {
                for j in 0..4 {
                    assert!((k[i][j] - k[j][i].conj()).norm() <= 1e-12 * 900.0);
                    assert_eq!(k[i][j].re, 0.0);
                }
            }
        }
    }
}

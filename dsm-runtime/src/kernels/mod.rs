//! Element dynamic stiffness kernels.
//!
//! The kernels are generated at build time by `dsm-codegen` from the closed forms of the
//! paper (see `dsm-codegen/formulas/`) into `OUT_DIR` and included here.

pub mod direct;

use crate::model::BeamTheory;
use num_complex::Complex64;

/// A 4x4 real element matrix, DOFs `(Z0, Psi0, Z1, Psi1)`, units N/m, N, N m by entry.
pub type ElementMatrix4 = [[f64; 4]; 4];
/// An 8x8 complex element matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`.
pub type ElementMatrix8 = [[Complex64; 8]; 8];

/// The section constants of a uniform element, all a kernel reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionConstants {
    /// Length `l` [m].
    pub l: f64,
    /// Bending stiffness `E J` [N m^2].
    pub ej: f64,
    /// Mass per unit length `rho A` [kg/m].
    pub rho_a: f64,
    /// Diametral rotary inertia per unit length `rho J` [kg m].
    pub rho_j: f64,
    /// Shear flexibility `1/(kappa G A)` [1/N].
    pub shear_c: f64,
}

/// The forward 4x4 matrix `Kf(lambda, omega)` for whirl `lambda` [rad/s] at spin `omega` [rad/s].
pub fn k4(theory: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix4 {
    direct::k4_direct(theory, s, lambda, omega)
}

/// The 8x8 real-plane matrix of Eq. 31 from `Kf = K(lambda)` and `Kb = K(-lambda)`.
pub fn k8(theory: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix8 {
    let kf = k4(theory, s, lambda, omega);
    let kb = k4(theory, s, -lambda, omega);
    let mut k = [[Complex64::new(0.0, 0.0); 8]; 8];
    for i in 0..4 {
        for j in 0..4 {
            let sum = 0.5 * (kf[i][j] + kb[i][j]);
            let diff = 0.5 * (kf[i][j] - kb[i][j]);
            k[i][j] = Complex64::new(sum, 0.0);
            k[i + 4][j + 4] = Complex64::new(sum, 0.0);
            k[i][j + 4] = Complex64::new(0.0, diff);
            k[i + 4][j] = Complex64::new(0.0, -diff);
        }
    }
    k
}

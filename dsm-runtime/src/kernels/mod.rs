//! Element dynamic stiffness kernels.
//!
//! The kernels are generated at build time by `dsm-codegen` from the closed forms of the paper
//! (`dsm-codegen/formulas/raffa_vatta.rs`) into `OUT_DIR` and included in [`generated`]; print
//! them with `cargo run -p dsm-codegen -- --print`. This module is the typed front door:
//! [`k4`] and [`k8`] pick the kernel of a beam theory, [`direct`] is the naive transcription
//! the benchmarks compare against.

pub mod direct;

use crate::model::BeamTheory;
pub use num_complex::Complex64;

/// A 4x4 real element matrix, DOFs `(Z0, Psi0, Z1, Psi1)`; entries in N/m, N, N m.
pub type ElementMatrix4 = [[f64; 4]; 4];
/// An 8x8 complex element matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`.
pub type ElementMatrix8 = [[Complex64; 8]; 8];

/// The section constants of a uniform element, all a kernel reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionConstants {
    /// Length `l` \[m\].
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

/// The invariants of one element at one `(lambda, omega)` (Eq. 6 and 10), the input of the
/// regime kernels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Invariants {
    /// Length `l` \[m\].
    pub l: f64,
    /// Bending stiffness `E J` [N m^2].
    pub ej: f64,
    /// `m = rho A lambda^2` [kg/(m s^2)].
    pub m: f64,
    /// `r = rho J (lambda^2 - 2 omega lambda)` [kg m/s^2].
    pub r: f64,
    /// `c = 1/(kappa G A)` [1/N] (0 without shear).
    pub c: f64,
    /// `V = (l^2/2)(m c + r/EJ)` [-].
    pub v: f64,
    /// `W = (l^4 m/EJ)(1 - r c)` [-].
    pub w: f64,
    /// `sigma = m c l^2` [-].
    pub sigma: f64,
    /// `V^2 + W` [-], computed as a sum of squares.
    pub disc: f64,
}

/// Which form of the element formulas a kernel uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// Small arguments: transfer matrix with generated series.
    Transfer,
    /// `W >= 0`: Eq. 17, exponentially scaled.
    Hyperbolic,
    /// `W < 0`: Eq. 17 with trigonometric functions of both roots.
    Trigonometric,
}

/// The generated kernels (see the header of the included file).
#[allow(missing_docs)]
pub mod generated {
    use super::{Complex64, Invariants, Regime, SectionConstants};
    include!(concat!(env!("OUT_DIR"), "/kernels.rs"));
}

/// The forward 4x4 matrix `Kf(lambda, omega)` for whirl `lambda` [rad/s] at spin `omega` [rad/s].
#[inline]
pub fn k4(theory: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix4 {
    use generated::*;
    match theory {
        BeamTheory::EulerBernoulli => k4_euler_bernoulli_general(s, lambda, omega),
        BeamTheory::Shear => k4_shear_general(s, lambda, omega),
        BeamTheory::Rayleigh => k4_rayleigh_general(s, lambda, omega),
        BeamTheory::Timoshenko => k4_timoshenko_general(s, lambda, omega),
    }
}

/// The synchronous forward matrix `Kf(omega, omega)` at spin `omega` [rad/s].
#[inline]
pub fn k4_sync_forward(theory: BeamTheory, s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    use generated::*;
    match theory {
        BeamTheory::EulerBernoulli => k4_euler_bernoulli_sync_forward(s, omega),
        BeamTheory::Shear => k4_shear_sync_forward(s, omega),
        BeamTheory::Rayleigh => k4_rayleigh_sync_forward(s, omega),
        BeamTheory::Timoshenko => k4_timoshenko_sync_forward(s, omega),
    }
}

/// The synchronous backward matrix `Kf(-omega, omega)` at spin `omega` [rad/s].
#[inline]
pub fn k4_sync_backward(theory: BeamTheory, s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    use generated::*;
    match theory {
        BeamTheory::EulerBernoulli => k4_euler_bernoulli_sync_backward(s, omega),
        BeamTheory::Shear => k4_shear_sync_backward(s, omega),
        BeamTheory::Rayleigh => k4_rayleigh_sync_backward(s, omega),
        BeamTheory::Timoshenko => k4_timoshenko_sync_backward(s, omega),
    }
}

/// The 8x8 real-plane matrix of Eq. 31 at whirl `lambda` [rad/s] and spin `omega` [rad/s].
#[inline]
pub fn k8(theory: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix8 {
    use generated::*;
    match theory {
        BeamTheory::EulerBernoulli => k8_euler_bernoulli_general(s, lambda, omega),
        BeamTheory::Shear => k8_shear_general(s, lambda, omega),
        BeamTheory::Rayleigh => k8_rayleigh_general(s, lambda, omega),
        BeamTheory::Timoshenko => k8_timoshenko_general(s, lambda, omega),
    }
}

/// The synchronous 8x8 matrix (`lambda = omega`) at spin `omega` [rad/s].
#[inline]
pub fn k8_sync(theory: BeamTheory, s: &SectionConstants, omega: f64) -> ElementMatrix8 {
    use generated::*;
    match theory {
        BeamTheory::EulerBernoulli => k8_euler_bernoulli_sync_forward(s, omega),
        BeamTheory::Shear => k8_shear_sync_forward(s, omega),
        BeamTheory::Rayleigh => k8_rayleigh_sync_forward(s, omega),
        BeamTheory::Timoshenko => k8_timoshenko_sync_forward(s, omega),
    }
}

/// The normalised clamped-clamped determinant `det(B) EJ^2/l^4` of the element at
/// `(lambda, omega)` [rad/s] (times the positive factor `exp(-mu1)` in the hyperbolic
/// regime): zero exactly at the element's clamped-clamped roots, never infinite.
#[inline]
pub fn clamped_determinant(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
) -> f64 {
    use generated::*;
    match theory {
        BeamTheory::EulerBernoulli => clamped_determinant_euler_bernoulli(
            &invariants_euler_bernoulli_general(s, lambda, omega),
        ),
        BeamTheory::Shear => clamped_determinant_shear(&invariants_shear_general(s, lambda, omega)),
        BeamTheory::Rayleigh => {
            clamped_determinant_rayleigh(&invariants_rayleigh_general(s, lambda, omega))
        }
        BeamTheory::Timoshenko => {
            clamped_determinant_timoshenko(&invariants_timoshenko_general(s, lambda, omega))
        }
    }
}

/// The invariants of an element at `(lambda, omega)` [rad/s] and the regime they select.
pub fn invariants(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
) -> (Invariants, Regime) {
    use generated::*;
    let p = match theory {
        BeamTheory::EulerBernoulli => invariants_euler_bernoulli_general(s, lambda, omega),
        BeamTheory::Shear => invariants_shear_general(s, lambda, omega),
        BeamTheory::Rayleigh => invariants_rayleigh_general(s, lambda, omega),
        BeamTheory::Timoshenko => invariants_timoshenko_general(s, lambda, omega),
    };
    (p, regime(&p))
}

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
/// continued analytically, under the element's axial force `axial` \[N\] (tension positive)
/// or its torque `torque` [N m] (the torque kernels, docs/theory.md section 13: `Kb = Kf(-lambda,
/// -T)`; an element carries one of the two, the rotor file refuses both). Without either, the
/// plain kernels bit for bit. Non-finite entries exactly at an element pole.
#[inline]
pub fn k8(
    theory: BeamTheory,
    s: &SectionConstants,
    axial: f64,
    lambda: Complex64,
    omega: f64,
    torque: f64,
) -> ElementMatrix8 {
    if torque == 0.0 {
        crate::kernels::k8_complex_axial(theory, s, lambda, omega, axial)
    } else {
        crate::kernels::torque::k8_torque_complex(theory, s, lambda, omega, torque)
    }
}

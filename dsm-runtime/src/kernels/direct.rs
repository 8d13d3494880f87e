//! A direct f64 transcription of Eq. 14 and 17 (docs/theory.md section 3): no scaling, no series,
//! no common subexpressions. It is the baseline the generated kernels are benchmarked against,
//! and it overflows and loses digits exactly where docs/theory.md section 7 says.

use super::{ElementMatrix4, SectionConstants};
use crate::model::BeamTheory;

/// Eq. 6 and 10: `(V, W, sigma)` for whirl `lambda` [rad/s] at spin `omega` [rad/s].
pub fn invariants(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
) -> (f64, f64, f64) {
    let m = s.rho_a * lambda * lambda;
    let r = if theory.has_rotary_inertia() {
        s.rho_j * (lambda * lambda - 2.0 * omega * lambda)
    } else {
        0.0
    };
    let c = if theory.has_shear() { s.shear_c } else { 0.0 };
    let l = s.l;
    let v = l * l / 2.0 * (m * c + r / s.ej);
    let w = l.powi(4) * m / s.ej * (1.0 - r * c);
    (v, w, m * c * l * l)
}

/// Eq. 17 as printed (with docs/theory.md's corrections), then `S K S`.
pub fn k4_direct(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
) -> ElementMatrix4 {
    let (v, w, sigma) = invariants(theory, s, lambda, omega);
    let (l, ej) = (s.l, s.ej);
    let root = (v * v + w).sqrt();
    let (k11, k22, k13, k24, k12, k23);
    let mu2 = (v + root).sqrt();
    let g = (sigma / mu2 - mu2) / l;
    if w >= 0.0 {
        let mu1 = (-v + root).sqrt();
        let f = (mu1 + sigma / mu1) / l;
        let (ch, sh, c2, s2) = (mu1.cosh(), mu1.sinh(), mu2.cos(), mu2.sin());
        let d = l * (2.0 * f * g * (ch * c2 - 1.0) + (f * f - g * g) * s2 * sh);
        let p = f * mu1 - g * mu2;
        let e = ej / d;
        k11 = -e * f * g * p * (f * c2 * sh - g * s2 * ch);
        k22 = e * p * (f * s2 * ch + g * c2 * sh);
        k13 = e * f * g * p * (f * sh - g * s2);
        k24 = -e * p * (g * sh + f * s2);
        k12 = e * f * g * ((f * mu1 + g * mu2) * (c2 * ch - 1.0) + (f * mu2 - g * mu1) * s2 * sh);
        k23 = e * f * g * p * (c2 - ch);
    } else {
        let m1 = (v - root).sqrt();
        let f1 = (m1 - sigma / m1) / l;
        let (c1, s1, c2, s2) = (m1.cos(), m1.sin(), mu2.cos(), mu2.sin());
        let d1 = l * (2.0 * f1 * g * (c1 * c2 - 1.0) - (f1 * f1 + g * g) * s1 * s2);
        let p1 = f1 * m1 + g * mu2;
        let e = ej / d1;
        k11 = -e * f1 * g * p1 * (f1 * c2 * s1 + g * s2 * c1);
        k22 = -e * p1 * (f1 * s2 * c1 + g * c2 * s1);
        k13 = e * f1 * g * p1 * (f1 * s1 + g * s2);
        k24 = e * p1 * (g * s1 + f1 * s2);
        k12 = e * f1 * g * ((g * mu2 - f1 * m1) * (c1 * c2 - 1.0) - (f1 * mu2 - g * m1) * s1 * s2);
        k23 = -e * f1 * g * p1 * (c2 - c1);
    }
    // Paper layout, then S K S with S = diag(1, -1, 1, -1).
    [
        [k11, -k12, k13, k23],
        [-k12, k22, -k23, k24],
        [k13, -k23, k11, k12],
        [k23, k24, k12, k22],
    ]
}

//! The proven clamped-clamped count `J0` of one uniform element (docs/theory.md section 8).
//!
//! `J0(l)` is the number of natural frequencies of the element with both ends clamped that lie
//! below the whirl speed `|lambda|`, for the same problem (same spin law). A sign-change count
//! of the clamped determinant can miss pairs of roots, so instead the element is bisected:
//! the two halves, clamped at the outer ends and joined at the middle node, are a
//! two-element model of the same clamped element, and Wittrick-Williams gives
//! `J0(l) = J0(left) + J0(right) + s(K_mid) = 2 J0(l/2) + s(K_mid)` (the halves are equal).
//! The recursion stops at a piece whose first clamped-clamped root is provably above
//! `|lambda|` by the energy bound of [`first_root_is_above`].

use crate::kernels::{self, SectionConstants};
use crate::model::BeamTheory;
use std::f64::consts::PI;

/// Why a count could not be made at this speed (the caller perturbs the speed and retries).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CountError {
    /// A matrix in the count is singular or infinite at this speed (the speed sits on a root
    /// of a sub-problem, e.g. of a half element); any neighbouring speed works.
    #[error("degenerate count at whirl {lambda} rad/s, spin {omega} rad/s: {what}")]
    Degenerate {
        /// Whirl speed [rad/s].
        lambda: f64,
        /// Spin speed [rad/s].
        omega: f64,
        /// What failed.
        what: String,
    },
}

/// Deepest bisection: `2^-200` of an element is far below any length the kernels resolve.
const MAX_DEPTH: usize = 200;

/// Whether the first clamped-clamped root of the uniform piece `s` is provably above the whirl
/// speed `|lambda|` [rad/s] at spin `omega` [rad/s].
///
/// Proof. For clamped ends the stiffness energy is `U = EJ |psi'|^2 + kGA |z' - psi|^2`
/// (norms in `L2(0, l)`). With `gamma = z' - psi`, `z = Z_psi + Z_gamma` where `Z_f(s) = int_0^s f`;
/// a function vanishing at `s = 0` has `||Z_f|| <= (2l/pi) ||f||`, and `psi` vanishing at both
/// ends has `||psi|| <= (l/pi) ||psi'||`. Hence `||z|| <= a ||psi'|| + b ||gamma||` with
/// `a = 2 l^2/pi^2`, `b = 2 l/pi`, and by Cauchy-Schwarz `||z||^2 <= Fz U`,
/// `Fz = 4 l^4/(pi^4 EJ) + 4 l^2 c/pi^2` (`c = 1/(kGA)`, 0 without shear, where `gamma = 0`);
/// also `||psi||^2 <= Fpsi U`, `Fpsi = l^2/(pi^2 EJ)`. The dynamic energy form is
/// `U - lambda^2 rhoA ||z||^2 - r ||psi||^2` with `r = rhoJ (lambda^2 - 2 omega lambda)`
/// (0 without rotary inertia), which is `>= (1 - theta) U` with
/// `theta = lambda^2 rhoA Fz + max(r, 0) Fpsi`. If `theta < 1` the form is positive definite
/// for every refinement of the piece, so no root lies below `|lambda|`.
///
/// With an axial force `axial` \[N\] the stiffness energy gains `P ||z'||^2` (docs/theory.md
/// section 12). A tension only adds to `U`; a compression takes at most `-P Fzp U` from it,
/// since `z' = psi + gamma`, `||psi|| <= (l/pi) ||psi'||` and Cauchy-Schwarz give
/// `||z'||^2 <= Fzp U`, `Fzp = l^2/(pi^2 EJ) + c`. So `theta` gains `max(-P, 0) Fzp`, which
/// also falls like `l^2` as the piece shrinks.
pub fn first_root_is_above(
    theory: BeamTheory,
    s: &SectionConstants,
    axial: f64,
    lambda: f64,
    omega: f64,
) -> bool {
    let l2 = s.l * s.l;
    let c = if theory.has_shear() { s.shear_c } else { 0.0 };
    let fz = 4.0 * l2 * l2 / (PI.powi(4) * s.ej) + 4.0 * l2 * c / (PI * PI);
    let r = if theory.has_rotary_inertia() {
        s.rho_j * (lambda * lambda - 2.0 * omega * lambda)
    } else {
        0.0
    };
    let fpsi = l2 / (PI * PI * s.ej);
    let fzp = l2 / (PI * PI * s.ej) + c;
    let theta = lambda * lambda * s.rho_a * fz + r.max(0.0) * fpsi + (-axial).max(0.0) * fzp;
    // The margin covers rounding in theta; a false "no" only costs one more level.
    theta < 0.999
}

/// The number of clamped-clamped roots of the uniform element `s` below the whirl speed
/// `|lambda|` [rad/s] at spin `omega` [rad/s] (complex form: `lambda < 0` is backward whirl),
/// under the axial force `axial` \[N\] (tension positive; a compression lowers the roots),
/// proven by bisection of the element.
pub fn clamped_count(
    theory: BeamTheory,
    s: &SectionConstants,
    axial: f64,
    lambda: f64,
    omega: f64,
) -> Result<usize, CountError> {
    // Walk down to the first provably empty piece, remembering the middle-node counts.
    let mut mids = [0u8; MAX_DEPTH];
    let mut piece = *s;
    let mut depth = 0;
    while !first_root_is_above(theory, &piece, axial, lambda, omega) {
        if depth == MAX_DEPTH {
            return Err(degenerate(
                lambda,
                omega,
                "element bisection did not terminate",
            ));
        }
        piece.l *= 0.5;
        mids[depth] = middle_node_negatives(theory, &piece, axial, lambda, omega)?;
        depth += 1;
    }
    // J0(piece at depth d - 1) = 2 J0(depth d) + s_mid(d - 1), with J0 = 0 at the bottom.
    let mut j0 = 0usize;
    for d in (0..depth).rev() {
        j0 = 2 * j0 + mids[d] as usize;
    }
    Ok(j0)
}

/// `s(K_mid)` of two copies of the half piece `h` joined end to end: the number of negative
/// eigenvalues of the 2x2 matrix `K_h[end 1] + K_h[end 0]` (real symmetric for real speeds).
fn middle_node_negatives(
    theory: BeamTheory,
    h: &SectionConstants,
    axial: f64,
    lambda: f64,
    omega: f64,
) -> Result<u8, CountError> {
    let k = kernels::k4_axial(theory, h, lambda, omega, axial);
    let a = k[2][2] + k[0][0];
    let b = 0.5 * (k[2][3] + k[0][1] + k[3][2] + k[1][0]);
    let d = k[3][3] + k[1][1];
    let det = a * d - b * b;
    let scale = (a * a + 2.0 * b * b + d * d).sqrt();
    if !(det.is_finite() && scale.is_finite()) || det.abs() <= 8.0 * f64::EPSILON * scale * scale {
        return Err(degenerate(
            lambda,
            omega,
            "a half element sits on a clamped-clamped root",
        ));
    }
    Ok(if det < 0.0 {
        1
    } else if a + d < 0.0 {
        2
    } else {
        0
    })
}

fn degenerate(lambda: f64, omega: f64, what: &str) -> CountError {
    CountError::Degenerate {
        lambda,
        omega,
        what: what.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section(l: f64) -> SectionConstants {
        // Steel, d = 0.02 m solid.
        let (e, rho, nu) = (2.06e11, 7800.0, 0.3);
        let od: f64 = 0.02;
        let a = PI * od * od / 4.0;
        let j = PI * od.powi(4) / 64.0;
        let g = e / (2.0 * (1.0 + nu));
        let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
        SectionConstants {
            l,
            ej: e * j,
            rho_a: rho * a,
            rho_j: rho * j,
            shear_c: 1.0 / (kappa * g * a),
        }
    }

    /// Euler-Bernoulli clamped-clamped roots are known in closed form: `beta_n l` solves
    /// `cos(x) cosh(x) = 1`, `omega_n = (beta_n l)^2 sqrt(EJ/(rhoA l^4))`.
    #[test]
    fn euler_bernoulli_count_matches_the_closed_form_roots() {
        let s = section(0.6);
        let betal = [
            4.730_040_744_862_704,
            7.853_204_624_095_838,
            10.995_607_838_001_67,
            14.137_165_491_257_46,
            17.278_759_657_399_48,
        ];
        let scale = (s.ej / (s.rho_a * s.l.powi(4))).sqrt();
        for (n, x) in betal.iter().enumerate() {
            let w = x * x * scale;
            for (f, expect) in [(1.0 - 1e-9, n), (1.0 + 1e-9, n + 1)] {
                let c = clamped_count(BeamTheory::EulerBernoulli, &s, 0.0, w * f, 0.0).unwrap();
                assert_eq!(c, expect, "root {n} factor {f}");
            }
        }
        // Higher roots: beta_n l ~ (n + 1/2) pi.
        let x = 40.5 * PI;
        let w = x * x * scale;
        assert_eq!(
            clamped_count(BeamTheory::EulerBernoulli, &s, 0.0, w * 1.001, 0.0).unwrap(),
            40
        );
    }

    /// Counting the sign changes of the pole-free clamped determinant on a grid fine enough
    /// to separate the roots must agree with the proven count (for all theories, forward,
    /// backward and synchronous).
    #[test]
    fn count_agrees_with_sign_changes_of_the_clamped_determinant() {
        let s = section(0.3);
        for theory in BeamTheory::ALL {
            for &(sign, omega_of) in &[(1.0, 1.0), (-1.0, 1.0), (1.0, 0.0), (-1.0, 0.0)] {
                let mut changes = 0;
                let mut prev =
                    kernels::clamped_determinant(theory, &s, sign * 1e-3, omega_of * 1e-3);
                let n = 40000;
                let wmax = 4e5;
                for i in 1..=n {
                    let w = wmax * i as f64 / n as f64;
                    let (lam, om) = (sign * w, omega_of * w);
                    let d = kernels::clamped_determinant(theory, &s, lam, om);
                    if (d > 0.0) != (prev > 0.0) {
                        changes += 1;
                    }
                    prev = d;
                    if i % 1000 == 0 {
                        let c = clamped_count(theory, &s, 0.0, lam, om).unwrap();
                        assert_eq!(c, changes, "{theory} sign {sign} spin {omega_of} at {w}");
                    }
                }
                assert!(changes > 3, "{theory}: only {changes} roots below {wmax}");
            }
        }
    }
}

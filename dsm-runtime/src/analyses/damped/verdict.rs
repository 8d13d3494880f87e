//! The stability verdict of a damped eigenvalue, certified by the argument principle: the
//! smallest square about the polished value in which the winding number of `F` equals the
//! eigenvalue's multiplicity bounds where the true eigenvalue lies; its half-side is the
//! accuracy of the growth rate, and the sign of the growth is certain only if that square
//! does not cross the real axis.

use super::contour::holds_multiplicity;
use super::error::DampedError;
use super::stiffness::DampedStiffness;
use num_complex::Complex64;

/// Whether a damped eigenvalue decays, grows, or cannot be told from neutral.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stability {
    /// Decays: every zero of the characteristic function in a square about the eigenvalue,
    /// not crossing the real axis, has `Im lambda > 0`.
    Stable,
    /// Neither sign is certified: the growth rate is within its accuracy of zero (every
    /// eigenvalue of a conservative rotor, whose eigenvalues are real by structure).
    Marginal,
    /// Grows: the certified square lies wholly in `Im lambda < 0`.
    Unstable,
}

impl Stability {
    /// `"stable"`, `"marginal"` or `"unstable"`.
    pub fn name(self) -> &'static str {
        match self {
            Stability::Stable => "stable",
            Stability::Marginal => "marginal",
            Stability::Unstable => "unstable",
        }
    }

    /// The least stable of two (`Unstable` before `Marginal` before `Stable`).
    pub fn worst(self, other: Stability) -> Stability {
        use Stability::*;
        match (self, other) {
            (Unstable, _) | (_, Unstable) => Unstable,
            (Marginal, _) | (_, Marginal) => Marginal,
            _ => Stable,
        }
    }
}

/// Largest half-side of the certifying square, relative to `|lambda|` (the square of the
/// multiplicity check of the search).
pub const CERTIFY_START: f64 = 1e-5;
/// Smallest half-side tried, relative to `|lambda|`: above the polishing accuracy (about
/// 1e-12 relative), where the phase of `F` is still far above its rounding.
pub const CERTIFY_FLOOR: f64 = 1e-11;
/// Ratio between successive half-sides tried.
const CERTIFY_STEP: f64 = 100.0;
/// At most this fraction of the distance to the nearest other known zero of `F`.
const CERTIFY_CLEARANCE: f64 = 0.3;

/// The accuracy bound [1/s] of the growth rate of the polished eigenvalue `lambda` of
/// multiplicity `mult`, and its verdict: squares of half-side `CERTIFY_START |lambda|`
/// (at most 0.3 of the distance to every other zero in `others`, mirror images included),
/// divided by 100 down to `CERTIFY_FLOOR |lambda|`, are tried, the smallest first: the
/// smallest around which the winding number of `F` equals `mult` (if not the smallest
/// itself, then from the largest down, before the first miss after a success) gives the
/// bound. `Stable` or
/// `Unstable` only if it does not reach the real axis; if none is certified, `Marginal` with
/// an infinite bound.
pub(crate) fn certify(
    k: &mut DampedStiffness,
    lambda: Complex64,
    mult: usize,
    others: &[Complex64],
) -> Result<(f64, Stability), DampedError> {
    let scale = lambda.norm();
    let mut h = CERTIFY_START * scale;
    for &o in others.iter().chain(std::iter::once(&-lambda.conj())) {
        let d = (o - lambda).norm();
        if d > 1e-9 * scale {
            h = h.min(CERTIFY_CLEARANCE * d);
        }
    }
    let floor = CERTIFY_FLOOR * scale * (1.0 - 1e-12);
    let squares: Vec<f64> = std::iter::successors(Some(h), |h| Some(h / CERTIFY_STEP))
        .take_while(|&h| h >= floor && h > 0.0)
        .collect();
    let miss = |r: Result<bool, DampedError>| -> Result<bool, DampedError> {
        match r {
            Ok(holds) => Ok(!holds),
            Err(DampedError::OnContour { .. }) | Err(DampedError::NonFinite { .. }) => Ok(true),
            Err(e) => Err(e),
        }
    };
    let mut best = f64::INFINITY;
    // The smallest square first: about a polished eigenvalue it is certified at once (one
    // square instead of the whole descent, which gives the same square then). Only if it
    // misses are the larger ones tried, as follows.
    let descent: &[f64] = match squares.split_last() {
        Some((&smallest, larger)) => {
            if miss(holds_multiplicity(k, lambda, smallest, mult))? {
                larger
            } else {
                best = smallest;
                &[]
            }
        }
        None => &[],
    };
    for &h in descent {
        // Until one square is certified a miss may be another zero inside (a smaller
        // square can leave it out); after, the first miss ends the descent.
        if !miss(holds_multiplicity(k, lambda, h, mult))? {
            best = h;
        } else if best.is_finite() {
            break;
        }
    }
    let stability = if best < lambda.im.abs() {
        if lambda.im > 0.0 {
            Stability::Stable
        } else {
            Stability::Unstable
        }
    } else {
        Stability::Marginal
    };
    Ok((best, stability))
}

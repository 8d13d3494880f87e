//! What a damped search returns: the searched region, the eigenvalues found (with their
//! multiplicities, mode vectors and verdicts) and the logarithmic decrement. Below every search
//! (the general one and the conservative rotor's real-axis one) so that both return it.

use super::error::DampedError;
use super::verdict::Stability;
use num_complex::Complex64;

/// The region of the whirl plane searched: `min_frequency < Re lambda <= max_frequency`
/// [rad/s], `-max_growth <= Im lambda <= max_decay` [1/s], with `lambda` in the convention
/// `exp(i lambda t)` (`Im lambda > 0` decays). Modes with `Re lambda < 0` are the mirror
/// images `-conj lambda` of these and are not listed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedRegion {
    /// Smallest damped natural frequency [rad/s] (exclusive), positive.
    pub min_frequency: f64,
    /// Largest damped natural frequency [rad/s].
    pub max_frequency: f64,
    /// Largest decay rate `Im lambda` [1/s].
    pub max_decay: f64,
    /// Largest growth rate `-Im lambda` [1/s].
    pub max_growth: f64,
}

impl DampedRegion {
    /// Frequencies in `(max_frequency / 1000, max_frequency]` [rad/s], decay rates up to
    /// `max_frequency` (damping ratios up to 0.7 at the top frequency, more below) and growth
    /// rates up to `max_frequency / sqrt 3` (every damping ratio above -0.5).
    pub fn up_to(max_frequency: f64) -> Self {
        DampedRegion {
            min_frequency: 1e-3 * max_frequency,
            max_frequency,
            max_decay: max_frequency,
            max_growth: max_frequency / 3f64.sqrt(),
        }
    }

    pub(crate) fn check(&self) -> Result<(), DampedError> {
        let bad = |what, value: f64| Err(DampedError::BadInput { what, value });
        if !(self.max_frequency.is_finite() && self.max_frequency > 0.0) {
            return bad("maximum frequency", self.max_frequency);
        }
        if !(self.min_frequency.is_finite()
            && self.min_frequency > 0.0
            && self.min_frequency < self.max_frequency)
        {
            return bad("minimum frequency", self.min_frequency);
        }
        if !(self.max_decay.is_finite() && self.max_decay > 0.0) {
            return bad("maximum decay rate", self.max_decay);
        }
        if !(self.max_growth.is_finite() && self.max_growth > 0.0) {
            return bad("maximum growth rate", self.max_growth);
        }
        Ok(())
    }

    /// Whether `lambda` [rad/s] lies in the region.
    pub fn contains(&self, lambda: Complex64) -> bool {
        lambda.re > self.min_frequency
            && lambda.re <= self.max_frequency
            && lambda.im <= self.max_decay
            && lambda.im >= -self.max_growth
    }
}

/// One damped eigenvalue with the null vector of its mode: what the results floor makes a
/// damped eigenvalue of.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Eigenvalue {
    /// Position in ascending damped frequency, from 1.
    pub(crate) index: usize,
    /// `lambda` [rad/s], motion `exp(i lambda t)`.
    pub(crate) lambda: Complex64,
    /// Algebraic multiplicity (argument principle around it).
    pub(crate) multiplicity: usize,
    /// The null vector of `K(lambda)` (see [`mode_vector`]), `(X, a, Y, b)` a node.
    pub(crate) vector: Vec<Complex64>,
    /// Certified bound on the error of the growth rate `-Im lambda` [1/s] (see
    /// [`certify`]); 0 for the real eigenvalues of a conservative rotor.
    pub(crate) accuracy: f64,
    /// The verdict of [`certify`] (conservative rotors: `Marginal`).
    pub(crate) stability: Stability,
}

/// The damped eigenvalues of a rotor at one spin in one region.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Eigenvalues {
    /// Spin speed [rad/s].
    pub(crate) spin: f64,
    /// The region searched.
    pub(crate) region: DampedRegion,
    /// Every eigenvalue in the region, ascending in damped frequency.
    pub(crate) eigenvalues: Vec<Eigenvalue>,
    /// The argument-principle count over the searched rectangles.
    pub(crate) counted: usize,
    /// Global matrix evaluations of the search and the mode vectors.
    pub(crate) evaluations: usize,
    /// Global matrix evaluations of the certifying squares of the verdicts.
    pub(crate) verdict_evaluations: usize,
    /// Whether the rotor is conservative at this spin and the eigenvalues were found on the
    /// real axis (growth exactly zero).
    pub(crate) conservative: bool,
}

/// Logarithmic decrement `2 pi Im lambda / Re lambda` [-] of an eigenvalue `lambda` [rad/s]:
/// the log of the ratio of two successive amplitude peaks; negative is unstable (API 684).
pub(crate) fn log_decrement(lambda: Complex64) -> f64 {
    2.0 * std::f64::consts::PI * lambda.im / lambda.re
}

//! Stability maps as a user reads them: the first damped eigenvalues over spin speed with
//! their modes, and the onset of instability.

use super::damped::DampedEigenvalue;
use crate::analyses::damped::{stability_scan, DampedError};
use crate::model::Rotor;
use num_complex::Complex64;

/// The first damped eigenvalues at one spin speed.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityPoint {
    /// Spin speed [rad/s].
    pub spin: f64,
    /// The first eigenvalues by ascending damped frequency.
    pub eigenvalues: Vec<DampedEigenvalue>,
}

impl StabilityPoint {
    /// The smallest logarithmic decrement [-] among the eigenvalues (`inf` if none).
    pub fn min_log_decrement(&self) -> f64 {
        self.eigenvalues
            .iter()
            .map(|e| e.log_decrement())
            .fold(f64::INFINITY, f64::min)
    }
}

/// The onset of instability: the lowest spin speed of the map's range at which a mode's
/// logarithmic decrement crosses zero from above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onset {
    /// The onset spin speed [rad/s], to about 1e-9 relative.
    pub spin: f64,
    /// The eigenvalue of the crossing mode there [rad/s] (`Im lambda ~ 0`).
    pub lambda: Complex64,
}

/// Damped eigenvalues over spin speed.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMap {
    /// How many eigenvalues each point lists.
    pub modes: usize,
    /// One point a spin speed, in the order given.
    pub points: Vec<StabilityPoint>,
    /// The first onset of instability between consecutive points, if any.
    pub onset: Option<Onset>,
}

/// The first `modes` damped eigenvalues at each of `spins` [rad/s] (ascending), and the
/// onset speed of instability between the first pair of neighbouring spins where the least
/// logarithmic decrement changes from positive to non-positive.
pub fn stability_map(
    rotor: &Rotor,
    spins: &[f64],
    modes: usize,
) -> Result<StabilityMap, DampedError> {
    let (points, onset) = stability_scan(rotor, spins, modes)?;
    Ok(StabilityMap {
        modes,
        points: points
            .into_iter()
            .map(|p| StabilityPoint {
                spin: p.spin,
                eigenvalues: p
                    .eigenvalues
                    .into_iter()
                    .map(|e| DampedEigenvalue::from_eigenvalue(e, p.spin))
                    .collect(),
            })
            .collect(),
        onset: onset.map(|(spin, lambda)| Onset { spin, lambda }),
    })
}

/// The onset speed of instability [rad/s] in `[from, to]` scanning `steps` equal intervals
/// with the first `modes` eigenvalues; [`DampedError::NoOnset`] if every scanned point has
/// the same stability.
pub fn onset_speed(
    rotor: &Rotor,
    from: f64,
    to: f64,
    steps: usize,
    modes: usize,
) -> Result<Onset, DampedError> {
    let n = steps.max(1);
    let spins: Vec<f64> = (0..=n)
        .map(|i| from + (to - from) * i as f64 / n as f64)
        .collect();
    stability_map(rotor, &spins, modes)?
        .onset
        .ok_or(DampedError::NoOnset { from, to })
}

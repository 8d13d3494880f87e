//! Campbell diagrams as a user reads them: the whirl speeds of every spin of a grid.

use super::critical::{whirl_speed, WhirlSpeed};
use super::mode_shape::WhirlClass;
use crate::analyses::campbell::campbell_roots;
use crate::analyses::critical::CriticalError;
use crate::model::Rotor;

/// Whirl speeds at each spin of a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellDiagram {
    /// The spin speeds [rad/s].
    pub spins: Vec<f64>,
    /// The whirl speeds at each spin, ascending in speed (see [`WhirlSpeed`]).
    pub whirl: Vec<Vec<WhirlSpeed>>,
}

impl CampbellDiagram {
    /// One curve: for each spin, the whirl speed [rad/s] of the branch `whirl` with count
    /// index `index` (`None` where it was not computed). For isotropic rotors `whirl` is
    /// `Forward` or `Backward`; for anisotropic bearings every root belongs to one branch,
    /// so pass `None` to match any class.
    pub fn curve(&self, whirl: Option<WhirlClass>, index: usize) -> Vec<Option<f64>> {
        self.whirl
            .iter()
            .map(|ws| {
                ws.iter()
                    .find(|w| w.index == index && whirl.is_none_or(|c| c == w.whirl))
                    .map(|w| w.speed)
            })
            .collect()
    }
}

/// The lowest `count` whirl speeds (forward and backward together) at each spin in `spins`
/// [rad/s], computed in parallel. Along the grid each spin's roots are predicted from the
/// previous ones and certified by counts around the predictions (falling back to the full
/// search where they do not certify), which gives the same roots as
/// [`whirl_speeds`](super::critical::whirl_speeds) at a fraction of the cost.
pub fn campbell(
    rotor: &Rotor,
    spins: &[f64],
    count: usize,
) -> Result<CampbellDiagram, CriticalError> {
    campbell_observed(rotor, spins, count, &|_| {})
}

/// As [`campbell`], calling `done(1)` from the worker threads as each spin is finished (for a
/// progress display). The results do not depend on `done`. An empty grid is an
/// [`CriticalError::InvalidQuery`].
pub fn campbell_observed(
    rotor: &Rotor,
    spins: &[f64],
    count: usize,
    done: &(dyn Fn(usize) + Sync),
) -> Result<CampbellDiagram, CriticalError> {
    let whirl = campbell_roots(rotor, spins, count, done, |roots| {
        roots.into_iter().map(whirl_speed).collect()
    })?;
    Ok(CampbellDiagram {
        spins: spins.to_vec(),
        whirl,
    })
}

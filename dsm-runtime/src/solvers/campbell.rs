//! Campbell diagrams: whirl speeds over a grid of spin speeds, each curve identified by its
//! count index (no mode tracking by shape is needed: the Wittrick-Williams count numbers the
//! roots of every branch at every spin the same way).

use super::critical::{whirl_speeds_in, CriticalError, CriticalQuery, Direction, WhirlSpeed};
use crate::model::Rotor;
use crate::results::WhirlClass;
use rayon::prelude::*;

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
/// [rad/s], computed in parallel.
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
    if spins.is_empty() {
        return Err(CriticalError::InvalidQuery(
            "a Campbell diagram needs at least one spin speed".into(),
        ));
    }
    let whirl = spins
        .par_iter()
        .map(|&s| {
            let w = whirl_speeds_in(rotor, s, CriticalQuery::First(count), Direction::Both);
            done(1);
            w
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(CampbellDiagram {
        spins: spins.to_vec(),
        whirl,
    })
}

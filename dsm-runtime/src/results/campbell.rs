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

// The tests read the shipped rotor files.
#[cfg(all(test, feature = "io", feature = "parallel"))]
mod tests {
    use super::*;
    use crate::analyses::campbell::CHUNK;
    use crate::analyses::critical::CriticalQuery;
    use crate::results::whirl_speeds;

    fn nelson_mcvaugh() -> Rotor {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../rotors/nelson-mcvaugh.toml");
        Rotor::from_file(path).expect("shipped rotor loads")
    }

    /// Continuation inside fixed chunks: one thread or several give the same diagram to the
    /// bit, and every spin's roots are those of the full search at that spin (both are
    /// certified by counts to 1e-9 relative of the count's jump; they differ only by where
    /// Brent stops inside that).
    #[test]
    fn parallel_equals_serial_and_the_full_search() {
        let rotor = nelson_mcvaugh();
        let spins: Vec<f64> = (0..CHUNK + 8).map(|k| 41.0 * k as f64).collect();
        let parallel = campbell(&rotor, &spins, 6).unwrap();
        let serial = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| campbell(&rotor, &spins, 6).unwrap());
        assert_eq!(parallel, serial);
        for k in [0, 1, 2, CHUNK + 1, spins.len() - 1] {
            let direct = whirl_speeds(&rotor, spins[k], CriticalQuery::First(6)).unwrap();
            assert_eq!(direct.len(), parallel.whirl[k].len());
            for (d, w) in direct.iter().zip(&parallel.whirl[k]) {
                assert_eq!(d.index, w.index);
                assert_eq!(
                    d.whirl, w.whirl,
                    "spin {}: {} vs {}",
                    spins[k], d.speed, w.speed
                );
                assert!(
                    ((d.speed - w.speed) / d.speed).abs() < 2e-9,
                    "spin {}: {} vs {}",
                    spins[k],
                    d.speed,
                    w.speed
                );
            }
        }
    }
}

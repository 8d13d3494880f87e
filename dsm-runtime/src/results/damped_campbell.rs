//! Damped Campbell diagrams and damped critical speeds as a user reads them: the lowest
//! modes tracked over spin speed, each point with its damped natural frequency, logarithmic
//! decrement, forward fraction and stability, and the crossings of the tracked modes with
//! order lines (`Re lambda = order spin`): the damped critical speeds.

use super::damped::{DampedEigenvalue, DampedSolution};
use super::mode_shape::WhirlClass;
use super::stability::{tracked_modes, TrackedMode};
use crate::analyses::damped::{crossings, track_modes, DampedError, TRACK_MARGIN};
use crate::model::Rotor;

/// What a damped Campbell diagram computes.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedCampbellQuery {
    /// Spin speeds [rad/s], ascending.
    pub spins: Vec<f64>,
    /// How many modes (the lowest by damped frequency at each spin, with multiplicity).
    pub modes: usize,
    /// Eigenvalues computed beyond `modes` at every spin, so that a mode leaving the lowest
    /// `modes` is followed on (default [`TRACK_MARGIN`]).
    pub margin: usize,
    /// The orders whose lines `Re lambda = order spin` are crossed (default `[1.0]`).
    pub orders: Vec<f64>,
}

impl DampedCampbellQuery {
    /// The lowest `modes` modes at `spins` [rad/s], margin [`TRACK_MARGIN`], order 1 only.
    pub fn new(spins: Vec<f64>, modes: usize) -> Self {
        DampedCampbellQuery {
            spins,
            modes,
            margin: TRACK_MARGIN,
            orders: vec![1.0],
        }
    }

    /// The same query crossing the lines of `orders` (e.g. `[0.5, 1.0, 2.0]`).
    pub fn orders(mut self, orders: &[f64]) -> Self {
        self.orders = orders.to_vec();
        self
    }

    /// `steps + 1` equally spaced spins from `from` to `to` [rad/s].
    pub fn spins_between(from: f64, to: f64, steps: usize) -> Vec<f64> {
        let n = steps.max(1);
        (0..=n)
            .map(|i| from + (to - from) * i as f64 / n as f64)
            .collect()
    }
}

/// A damped critical speed: the spin at which a tracked mode's damped natural frequency
/// equals `order` times the spin.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedCriticalSpeed {
    /// The spin [rad/s] (to about 1e-13 relative of the bracket).
    pub spin: f64,
    /// The order of the line crossed.
    pub order: f64,
    /// The tracked mode, an index into [`DampedCampbell::modes`].
    pub mode: usize,
    /// Forward, backward or mixed whirl there, by the forward fraction.
    pub whirl: WhirlClass,
    /// The forward-whirl fraction of the mode there [-].
    pub forward_fraction: f64,
    /// The eigenvalue there (`Re lambda = order spin`), with its mode, accuracy and
    /// stability.
    pub eigenvalue: DampedEigenvalue,
}

impl DampedCriticalSpeed {
    /// Logarithmic decrement [-] of the mode at the critical speed.
    pub fn log_decrement(&self) -> f64 {
        self.eigenvalue.log_decrement()
    }

    /// Damping ratio [-] of the mode at the critical speed.
    pub fn damping_ratio(&self) -> f64 {
        self.eigenvalue.damping_ratio()
    }
}

/// A damped Campbell diagram.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedCampbell {
    /// The spins [rad/s].
    pub spins: Vec<f64>,
    /// The tracked modes: every mode among the lowest `modes` at some spin, followed while
    /// among the lowest `modes + margin`.
    pub modes: Vec<TrackedMode>,
    /// Every eigenvalue computed at each spin, with the argument-principle count of the
    /// region searched there.
    pub solutions: Vec<DampedSolution>,
    /// The orders crossed.
    pub orders: Vec<f64>,
    /// The crossings of the tracked modes with the order lines, by spin.
    pub critical_speeds: Vec<DampedCriticalSpeed>,
}

/// The damped Campbell diagram of `rotor` for `query`: the lowest modes tracked over the
/// spins, and their crossings with the order lines (the damped critical speeds).
pub fn damped_campbell(
    rotor: &Rotor,
    query: &DampedCampbellQuery,
) -> Result<DampedCampbell, DampedError> {
    damped_campbell_observed(rotor, query, &|_| {})
}

/// As [`damped_campbell`], calling `done(1)` (from worker threads) as the eigenvalues of each
/// spin are solved, `query.spins.len()` calls in all, before the crossings are located (for
/// a progress display). The results do not depend on `done`.
pub fn damped_campbell_observed(
    rotor: &Rotor,
    query: &DampedCampbellQuery,
    done: &(dyn Fn(usize) + Sync),
) -> Result<DampedCampbell, DampedError> {
    let spins = &query.spins;
    let tracking = track_modes(rotor, spins, query.modes, query.margin, done)?;
    let raw = crossings(rotor, spins, &tracking, &query.orders)?;
    let solutions: Vec<DampedSolution> = tracking
        .solutions
        .iter()
        .cloned()
        .map(DampedSolution::from_eigenvalues)
        .collect();
    let modes = tracked_modes(spins, &tracking, &solutions);
    let critical_speeds = raw
        .into_iter()
        .map(|c| {
            let eigenvalue = DampedEigenvalue::from_eigenvalue(c.eigenvalue, c.spin);
            let forward_fraction = eigenvalue.mode.forward_fraction();
            DampedCriticalSpeed {
                spin: c.spin,
                order: c.order,
                mode: c.track,
                whirl: WhirlClass::of_fraction(forward_fraction),
                forward_fraction,
                eigenvalue,
            }
        })
        .collect();
    Ok(DampedCampbell {
        spins: spins.clone(),
        modes,
        solutions,
        orders: query.orders.clone(),
        critical_speeds,
    })
}

/// The damped critical speeds of `rotor` for `query`: the crossings of the lowest
/// `query.modes` tracked modes with the lines of `query.orders` over `query.spins`, by spin.
/// The grid must be fine enough that a mode crosses a line at most once between grid spins.
pub fn damped_critical_speeds(
    rotor: &Rotor,
    query: &DampedCampbellQuery,
) -> Result<Vec<DampedCriticalSpeed>, DampedError> {
    Ok(damped_campbell(rotor, query)?.critical_speeds)
}

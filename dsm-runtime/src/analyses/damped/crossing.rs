//! Damped critical speeds: where a tracked mode's damped natural frequency `Re lambda`
//! equals an order times the spin, bracketed between the grid spins of the mode and solved
//! by Brent's method on `Re lambda(spin) - order spin`, each evaluation polishing the mode's
//! eigenvalue at that spin ([`follow`]).

use super::error::DampedError;
use super::mode::mode_vector;
use super::solution::Eigenvalue;
use super::stiffness::DampedStiffness;
use super::track::{follow, Tracking};
use super::verdict::certify;
use crate::model::Rotor;
use crate::roots::bracket::{brent_from, BracketError};
use num_complex::Complex64;

/// Relative bracket tolerance of a crossing's spin.
const CROSSING_TOL: f64 = 1e-13;

/// A crossing of a tracked mode with an order line.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Crossing {
    /// The spin [rad/s] where `Re lambda = order spin`.
    pub(crate) spin: f64,
    /// The order.
    pub(crate) order: f64,
    /// The tracked mode (index into the tracks).
    pub(crate) track: usize,
    /// The eigenvalue there with its mode vector and verdict.
    pub(crate) eigenvalue: Eigenvalue,
}

/// Every crossing of every tracked mode with every order line `Re lambda = order spin`
/// between consecutive grid spins of the mode (and at a grid spin exactly), by spin.
pub(crate) fn crossings(
    rotor: &Rotor,
    spins: &[f64],
    t: &Tracking,
    orders: &[f64],
) -> Result<Vec<Crossing>, DampedError> {
    let mut out = Vec::new();
    for (n, tr) in t.tracks.iter().enumerate() {
        for &order in orders {
            if !(order.is_finite() && order > 0.0) {
                return Err(DampedError::BadInput {
                    what: "order",
                    value: order,
                });
            }
            let g = |i: usize| t.lambda(tr, i).re - order * spins[i];
            for i in tr.spins() {
                let (ga, la) = (g(i), t.lambda(tr, i));
                if ga == 0.0 {
                    out.push(at(rotor, spins[i], la, order, n)?);
                    continue;
                }
                if i + 1 >= tr.spins().end {
                    break;
                }
                let (gb, lb) = (g(i + 1), t.lambda(tr, i + 1));
                if ga * gb >= 0.0 {
                    continue;
                }
                let mut known: Vec<(f64, Complex64)> = vec![(spins[i], la), (spins[i + 1], lb)];
                let z = brent_from(
                    |spin: f64| follow(rotor, &mut known, spin).map(|l| l.re - order * spin),
                    (spins[i], ga),
                    (spins[i + 1], gb),
                    CROSSING_TOL,
                    0.0,
                    200,
                )
                .map_err(|e| match e {
                    BracketError::Function(e) => e,
                    _ => DampedError::NoConvergence {
                        near: Complex64::new(order * spins[i], 0.0),
                    },
                })?;
                let lambda = follow(rotor, &mut known, z.x)?;
                out.push(at(rotor, z.x, lambda, order, n)?);
            }
        }
    }
    out.sort_by(|a, b| a.spin.total_cmp(&b.spin));
    Ok(out)
}

/// The crossing at `spin` with eigenvalue `lambda`: mode vector and certified verdict.
fn at(
    rotor: &Rotor,
    spin: f64,
    lambda: Complex64,
    order: f64,
    track: usize,
) -> Result<Crossing, DampedError> {
    let mut k = DampedStiffness::new(rotor, spin)?;
    let (accuracy, stability) = if rotor.is_conservative_at(spin) {
        (0.0, super::verdict::Stability::Marginal)
    } else {
        certify(&mut k, lambda, 1, &[])?
    };
    let lambda = if rotor.is_conservative_at(spin) {
        Complex64::new(lambda.re, 0.0)
    } else {
        lambda
    };
    let vector = mode_vector(&mut k, lambda)?;
    Ok(Crossing {
        spin,
        order,
        track,
        eigenvalue: Eigenvalue {
            index: 0,
            lambda,
            multiplicity: 1,
            vector,
            accuracy,
            stability,
        },
    })
}

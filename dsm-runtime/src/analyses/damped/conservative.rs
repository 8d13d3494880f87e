//! Damped eigenvalues of a conservative rotor (no damping, bearing stiffness symmetric and
//! positive semi-definite at the spin): its whirl is a gyroscopic conservative system, whose
//! eigenvalues are real exactly, so they are the undamped whirl speeds of the real-plane
//! form, found by the certified (Wittrick-Williams) search on the real axis, with growth
//! rate exactly zero.

use super::mode::mode_vector;
use super::solution::DampedRegion;
use super::solution::{Eigenvalue, Eigenvalues};
use super::stiffness::DampedStiffness;
use super::verdict::Stability;
use crate::analyses::critical::{whirl_roots, CriticalQuery, Direction, RootQuery};
use crate::model::Rotor;
use num_complex::Complex64;

/// Roots closer than this (relative) are one eigenvalue of summed multiplicity, as in the
/// damped search.
const SAME: f64 = 1e-9;

/// The real whirl speeds above `min_frequency` [rad/s]: the first `count` (with
/// multiplicity) if `count` is given, else every one in `(min_frequency, max_frequency]`.
/// `None` if the rotor is not conservative at `spin` or the real-axis search fails (the
/// damped search then runs).
fn whirl(
    rotor: &Rotor,
    spin: f64,
    min_frequency: f64,
    max_frequency: f64,
    count: Option<usize>,
) -> Option<Vec<(f64, usize)>> {
    if !rotor.is_conservative_at(spin) {
        return None;
    }
    let query = |range| RootQuery {
        range,
        direction: Direction::Both,
    };
    let mut speeds: Vec<f64> = match count {
        None => whirl_roots(
            rotor,
            spin,
            query(CriticalQuery::Between(min_frequency, max_frequency)),
        )
        .ok()?
        .iter()
        .map(|r| r.speed)
        .collect(),
        Some(n) => {
            let mut ask = n;
            loop {
                let roots = whirl_roots(rotor, spin, query(CriticalQuery::First(ask))).ok()?;
                let above: Vec<f64> = roots
                    .iter()
                    .map(|r| r.speed)
                    .filter(|&s| s > min_frequency)
                    .collect();
                if above.len() >= n || roots.len() < ask || ask > 4 * n + 16 {
                    break above;
                }
                ask += n;
            }
        }
    };
    speeds.sort_by(f64::total_cmp);
    let mut grouped: Vec<(f64, usize)> = Vec::new();
    for s in speeds {
        match grouped.last_mut() {
            Some((g, m)) if (s - *g).abs() <= SAME * s.abs().max(g.abs()) => *m += 1,
            _ => grouped.push((s, 1)),
        }
    }
    if let Some(n) = count {
        let mut kept = 0;
        grouped.retain(|g| {
            let keep = kept < n;
            kept += g.1;
            keep
        });
    }
    Some(grouped)
}

/// The solution from real whirl speeds: each with its mode vector from the real-plane
/// dynamic stiffness, growth accuracy zero and [`Stability::Marginal`].
fn solution(
    rotor: &Rotor,
    spin: f64,
    region: DampedRegion,
    roots: Vec<(f64, usize)>,
) -> Option<Eigenvalues> {
    let mut k = DampedStiffness::new(rotor, spin).ok()?;
    let mut eigenvalues = Vec::with_capacity(roots.len());
    for (i, (speed, multiplicity)) in roots.into_iter().enumerate() {
        let lambda = Complex64::new(speed, 0.0);
        let vector = mode_vector(&mut k, lambda).ok()?;
        eigenvalues.push(Eigenvalue {
            index: i + 1,
            lambda,
            multiplicity,
            vector,
            accuracy: 0.0,
            stability: Stability::Marginal,
        });
    }
    let counted = eigenvalues.iter().map(|e| e.multiplicity).sum();
    Some(Eigenvalues {
        spin,
        region,
        eigenvalues,
        counted,
        evaluations: k.evaluations(),
        verdict_evaluations: 0,
        conservative: true,
    })
}

/// Every eigenvalue in `region` of a conservative rotor, or `None`.
pub(crate) fn conservative_in(
    rotor: &Rotor,
    spin: f64,
    region: &DampedRegion,
) -> Option<Eigenvalues> {
    let roots = whirl(
        rotor,
        spin,
        region.min_frequency,
        region.max_frequency,
        None,
    )?;
    solution(rotor, spin, *region, roots)
}

/// The first `count` eigenvalues above `region.min_frequency` of a conservative rotor, or
/// `None`; the region of the result reaches up to the last of them.
pub(crate) fn conservative_first(
    rotor: &Rotor,
    spin: f64,
    count: usize,
    region: &DampedRegion,
) -> Option<Eigenvalues> {
    let roots = whirl(
        rotor,
        spin,
        region.min_frequency,
        f64::INFINITY,
        Some(count),
    )?;
    let top = roots.last().map_or(region.max_frequency, |r| r.0);
    let reg = DampedRegion {
        max_frequency: top.max(region.max_frequency),
        max_decay: top.max(region.max_frequency),
        max_growth: top.max(region.max_frequency) / 3f64.sqrt(),
        ..*region
    };
    solution(rotor, spin, reg, roots)
}

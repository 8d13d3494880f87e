//! Modes tracked across spin speeds: at every spin the first `modes + margin` damped
//! eigenvalues (certified by the argument-principle count), each matched to a mode of the
//! previous spin by continuity of the eigenvalue (against a linear prediction from the
//! mode's last two points) and of the mode shape (the modal assurance criterion of the
//! displacement amplitudes), so that modes are neither lost nor swapped where two are close
//! or double. Between the grid spins a tracked mode is followed by polishing from the linear
//! prediction between its known points ([`follow`]), which the onset of instability and the
//! crossings of the damped Campbell diagram are bracketed on.

use super::eigenvalues::{first_eigenvalues_near, DAMPED_FIRST_GUESS, DAMPED_SEARCH_LIMIT};
use super::error::DampedError;
use super::polish::{border, polish};
use super::predict::PredictionCache;
use super::solution::Eigenvalues;
use super::stiffness::{DampedStiffness, DOFS};
use crate::model::Rotor;
use num_complex::Complex64;
#[cfg(feature = "parallel")]
use rayon::prelude::*;

/// Eigenvalues computed at every spin beyond the `modes` asked for, by default: a mode that
/// leaves the lowest `modes` is followed among these until it leaves them too.
pub const TRACK_MARGIN: usize = 2;

/// Largest distance, relative to `|lambda|`, between an eigenvalue and a mode's predicted
/// eigenvalue for them to be matched.
const GATE: f64 = 0.25;
/// Smallest modal assurance criterion for a match.
const MIN_MAC: f64 = 0.1;
/// The relative distance that costs as much as a modal assurance criterion of 1/2 lost.
const DISTANCE_SCALE: f64 = 0.025;

/// One tracked mode: the eigenvalue it is at each spin from `start` on (an index into that
/// spin's eigenvalues; two modes share a double eigenvalue).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Track {
    /// Index of its first spin.
    pub(crate) start: usize,
    /// Index of its eigenvalue at spins `start, start + 1, ...`.
    pub(crate) members: Vec<usize>,
    /// Whether it is among the lowest `modes` at some spin.
    pub(crate) lowest: bool,
}

impl Track {
    /// The spin indices it covers.
    pub(crate) fn spins(&self) -> std::ops::Range<usize> {
        self.start..self.start + self.members.len()
    }
}

/// The solutions at every spin and the modes tracked through them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Tracking {
    /// The first `modes + margin` eigenvalues at every spin.
    pub(crate) solutions: Vec<Eigenvalues>,
    /// Every tracked mode, by first spin, then frequency there.
    pub(crate) tracks: Vec<Track>,
}

impl Tracking {
    /// The eigenvalue of `track` at spin index `i`.
    pub(crate) fn lambda(&self, track: &Track, i: usize) -> Complex64 {
        self.solutions[i].eigenvalues[track.members[i - track.start]].lambda
    }
}

/// The modal assurance criterion of the displacement amplitudes (`X`, `Y` of every node) of
/// two mode vectors: 1 for the same shape.
pub(crate) fn mac(u: &[Complex64], v: &[Complex64]) -> f64 {
    let (mut uv, mut uu, mut vv) = (Complex64::new(0.0, 0.0), 0.0, 0.0);
    for (a, b) in u.chunks(DOFS).zip(v.chunks(DOFS)) {
        for d in [0, 2] {
            uv += a[d].conj() * b[d];
            uu += a[d].norm_sqr();
            vv += b[d].norm_sqr();
        }
    }
    if uu == 0.0 || vv == 0.0 {
        return 0.0;
    }
    uv.norm_sqr() / (uu * vv)
}

/// Checks spins (finite, ascending) and the number of modes.
pub(crate) fn check_spins(spins: &[f64], modes: usize) -> Result<(), DampedError> {
    if let Some(&s) = spins.iter().find(|s| !s.is_finite()) {
        return Err(DampedError::BadInput {
            what: "spin speed",
            value: s,
        });
    }
    if spins.windows(2).any(|w| w[1] <= w[0]) {
        return Err(DampedError::BadInput {
            what: "spin speeds (not ascending)",
            value: f64::NAN,
        });
    }
    if modes == 0 {
        return Err(DampedError::BadInput {
            what: "number of modes",
            value: 0.0,
        });
    }
    Ok(())
}

/// Largest distance, relative to `|lambda|`, between eigenvalues of two successive spins
/// for them to be taken as one mode when extrapolating the starting points.
const CONTINUATION_GATE: f64 = 0.05;

/// Starting points of the polishing at `spin` [rad/s] from the eigenvalues already solved:
/// each eigenvalue of the last spin extrapolated from it and its nearest ones of the two
/// spins before (each within [`CONTINUATION_GATE`] of the next: a quadratic through three
/// spins, a line through two), else taken as it is. They only choose where the secant steps
/// start: closer starts take fewer steps, the polished eigenvalues are the same.
fn continued(solutions: &[Eigenvalues], spin: f64) -> Vec<Complex64> {
    let Some(last) = solutions.last() else {
        return Vec::new();
    };
    // The eigenvalue of `sol` nearest `l`, if within the gate.
    let nearest = |sol: &Eigenvalues, l: Complex64| {
        sol.eigenvalues
            .iter()
            .map(|p| p.lambda)
            .min_by(|a, b| (a - l).norm().total_cmp(&(b - l).norm()))
            .filter(|p| (p - l).norm() <= CONTINUATION_GATE * l.norm())
    };
    let n = solutions.len();
    last.eigenvalues
        .iter()
        .map(|e| {
            // Newton's divided differences through the points found, newest first.
            let mut points = vec![(last.spin, e.lambda)];
            for back in [2, 3] {
                let Some(sol) = n.checked_sub(back).map(|i| &solutions[i]) else {
                    break;
                };
                let Some(l) = nearest(sol, points[points.len() - 1].1) else {
                    break;
                };
                if sol.spin >= points[points.len() - 1].0 {
                    break;
                }
                points.push((sol.spin, l));
            }
            let (s, l): (Vec<f64>, Vec<Complex64>) = points.into_iter().unzip();
            let mut value = l[0];
            if s.len() >= 2 {
                let d01 = (l[0] - l[1]) / (s[0] - s[1]);
                value += d01 * (spin - s[0]);
                if s.len() >= 3 {
                    let d12 = (l[1] - l[2]) / (s[1] - s[2]);
                    value += (d01 - d12) / (s[0] - s[2]) * ((spin - s[0]) * (spin - s[1]));
                }
            }
            value
        })
        .collect()
}

/// Spins a chain: continuation runs within a chain, chains run in parallel (as the
/// undamped Campbell diagram's chunks).
const CHAIN: usize = 50;

/// The first `count` eigenvalues at each of `spins`, continuing from the solutions `before`
/// of the spins just before them (the first spin searched afresh if there are none); the
/// first guess of each spin is 1.25 times the previous spin's top damped frequency.
fn solve_chain(
    rotor: &Rotor,
    spins: &[f64],
    count: usize,
    before: Vec<Eigenvalues>,
    done: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Eigenvalues>, DampedError> {
    let skip = before.len();
    let mut solutions = before;
    let mut cache = PredictionCache::default();
    for &spin in spins {
        let guess = solutions
            .last()
            .and_then(|s| s.eigenvalues.last())
            .map_or(DAMPED_FIRST_GUESS, |top| 1.25 * top.lambda.re);
        // The previous spins' eigenvalues start the polishing (continuation).
        let near = continued(&solutions, spin);
        let sol = first_eigenvalues_near(
            rotor,
            spin,
            count,
            guess,
            DAMPED_SEARCH_LIMIT,
            &near,
            &mut cache,
        )?;
        solutions.push(sol);
        done(1);
    }
    solutions.drain(..skip);
    Ok(solutions)
}

/// Whether two solutions of one spin hold the same eigenvalues (to 1e-9 relative) with the
/// same multiplicities.
fn same_eigenvalues(a: &Eigenvalues, b: &Eigenvalues) -> bool {
    a.eigenvalues.len() == b.eigenvalues.len()
        && a.eigenvalues.iter().zip(&b.eigenvalues).all(|(x, y)| {
            x.multiplicity == y.multiplicity
                && (x.lambda - y.lambda).norm() <= 1e-9 * x.lambda.norm().max(y.lambda.norm())
        })
}

/// The first `count` eigenvalues at every spin, in chains of [`CHAIN`] spins solved in
/// parallel. A chain after the first starts from a fresh search of the spin before it (its
/// seed), which gives the first guess and the starting points of its first spin; if the
/// seed's eigenvalues are not those the chain before found at that spin (or the seed
/// fails), the chain is solved again continuing from the chain before, so the result is
/// the serial continuation's to rounding whatever the chains. `done(1)` is called as each
/// spin of a chain is solved (not for seeds or a chain solved again).
fn solve_spins(
    rotor: &Rotor,
    spins: &[f64],
    count: usize,
    done: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Eigenvalues>, DampedError> {
    let starts: Vec<usize> = (0..spins.len()).step_by(CHAIN).collect();
    let run = |&a: &usize| -> (Option<Eigenvalues>, Result<Vec<Eigenvalues>, DampedError>) {
        let b = (a + CHAIN).min(spins.len());
        if a == 0 {
            return (
                None,
                solve_chain(rotor, &spins[a..b], count, Vec::new(), done),
            );
        }
        match solve_chain(rotor, &spins[a - 1..a], count, Vec::new(), &|_| {}) {
            Ok(mut seed) => {
                let seed = seed.pop();
                let chain = solve_chain(
                    rotor,
                    &spins[a..b],
                    count,
                    seed.iter().cloned().collect(),
                    done,
                );
                (seed, chain)
            }
            Err(e) => (None, Err(e)),
        }
    };
    #[cfg(feature = "parallel")]
    let chains: Vec<_> = starts.par_iter().map(run).collect();
    #[cfg(not(feature = "parallel"))]
    let chains: Vec<_> = starts.iter().map(run).collect();
    let mut solutions: Vec<Eigenvalues> = Vec::with_capacity(spins.len());
    for (c, (seed, chain)) in chains.into_iter().enumerate() {
        let joined = match (solutions.last(), seed) {
            (None, _) => chain?,
            (Some(last), Some(seed)) if same_eigenvalues(last, &seed) && chain.is_ok() => chain?,
            (Some(_), _) => {
                let a = starts[c];
                let b = (a + CHAIN).min(spins.len());
                let tail = solutions[solutions.len().saturating_sub(3)..].to_vec();
                solve_chain(rotor, &spins[a..b], count, tail, &|_| {})?
            }
        };
        solutions.extend(joined);
    }
    Ok(solutions)
}

/// The first `modes + margin` damped eigenvalues at each of `spins` [rad/s] (ascending),
/// with the modes tracked through them; `done(1)` is called (from worker threads) as each
/// spin is solved, for a progress display.
pub(crate) fn track_modes(
    rotor: &Rotor,
    spins: &[f64],
    modes: usize,
    margin: usize,
    done: &(dyn Fn(usize) + Sync),
) -> Result<Tracking, DampedError> {
    check_spins(spins, modes)?;
    let count = modes + margin;
    let solutions = solve_spins(rotor, spins, count, done)?;
    let mut tracks: Vec<Track> = Vec::new();
    // Tracks alive at the previous spin.
    let mut alive: Vec<usize> = Vec::new();
    for (i, sol) in solutions.iter().enumerate() {
        // One slot an eigenvalue and multiplicity, and the rank of each slot.
        let slots: Vec<usize> = sol
            .eigenvalues
            .iter()
            .enumerate()
            .flat_map(|(j, e)| std::iter::repeat_n(j, e.multiplicity))
            .collect();
        let mut taken = vec![false; slots.len()];
        let mut next_alive = Vec::new();
        if i > 0 {
            let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
            for &t in &alive {
                let tr = &tracks[t];
                let last = i - 1;
                let l1 = solutions[last].eigenvalues[tr.members[last - tr.start]].lambda;
                let v1 = &solutions[last].eigenvalues[tr.members[last - tr.start]].vector;
                let pred = if last > tr.start {
                    let l0 =
                        solutions[last - 1].eigenvalues[tr.members[last - 1 - tr.start]].lambda;
                    let (s0, s1) = (spins[last - 1], spins[last]);
                    l1 + (l1 - l0) * ((spins[i] - s1) / (s1 - s0))
                } else {
                    l1
                };
                for (s, &j) in slots.iter().enumerate() {
                    let e = &sol.eigenvalues[j];
                    let d = (e.lambda - pred).norm() / pred.norm().max(l1.norm());
                    let m = mac(v1, &e.vector);
                    if d <= GATE && m >= MIN_MAC {
                        let cost = d / DISTANCE_SCALE + 2.0 * (1.0 - m);
                        pairs.push((cost, t, s));
                    }
                }
            }
            pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut done = vec![false; tracks.len()];
            for (_, t, s) in pairs {
                if done[t] || taken[s] {
                    continue;
                }
                done[t] = true;
                taken[s] = true;
                tracks[t].members.push(slots[s]);
                tracks[t].lowest |= s < modes;
                next_alive.push(t);
            }
        }
        for (s, &j) in slots.iter().enumerate() {
            if !taken[s] {
                tracks.push(Track {
                    start: i,
                    members: vec![j],
                    lowest: s < modes,
                });
                next_alive.push(tracks.len() - 1);
            }
        }
        alive = next_alive;
    }
    tracks.retain(|t| t.lowest);
    tracks.sort_by(|a, b| {
        a.start.cmp(&b.start).then(
            solutions[a.start].eigenvalues[a.members[0]]
                .lambda
                .re
                .total_cmp(&solutions[b.start].eigenvalues[b.members[0]].lambda.re),
        )
    });
    Ok(Tracking { solutions, tracks })
}

/// The eigenvalue of a tracked mode at spin `spin` [rad/s], polished on the exact stiffness
/// from the linear prediction between the two `known` points `(spin, lambda)` nearest it;
/// the result is added to `known`.
pub(crate) fn follow(
    rotor: &Rotor,
    known: &mut Vec<(f64, Complex64)>,
    spin: f64,
) -> Result<Complex64, DampedError> {
    known.sort_by(|x, y| (x.0 - spin).abs().total_cmp(&(y.0 - spin).abs()));
    let (s0, l0) = known[0];
    let pred = match known.get(1) {
        Some(&(s1, l1)) if s1 != s0 => l0 + (l1 - l0) * ((spin - s0) / (s1 - s0)),
        _ => l0,
    };
    let mut k = DampedStiffness::new(rotor, spin)?;
    let (bv, cv) = border(&k, 0xB0BD);
    let l = polish(&mut k, pred, &[], &bv, &cv)?;
    known.push((spin, l));
    Ok(l)
}

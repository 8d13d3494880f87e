//! Campbell diagrams: whirl speeds over a grid of spin speeds, each curve identified by its
//! count index (no mode tracking by shape is needed: the Wittrick-Williams count numbers the
//! roots of every branch at every spin the same way).

use super::critical::{whirl_roots_guided, CriticalError, Direction, Guess, Root};
use crate::model::Rotor;
#[cfg(feature = "parallel")]
use rayon::prelude::*;

/// Spins a chunk: continuation runs within a chunk, chunks run in parallel. Each chunk
/// starts with a full search (about three times the cost of a continued spin, and its next
/// few spins have short histories), so chunks are as long as two threads can share a
/// 100-spin diagram evenly.
pub(crate) const CHUNK: usize = 50;

/// Previous spins a prediction uses (degree-5 extrapolation). On Nelson-McVaugh (spin steps
/// of 30 rad/s) each degree gains a factor 20-50 until the roots' own rounding (~1e-13,
/// amplified ~60 times by the extrapolation weights) is reached: relative errors (median,
/// max) 6e-8, 1.4e-7 with 3 spins; 1.1e-9, 1.2e-8 with 4; 2.6e-11, 1e-9 with 5; 3.9e-12,
/// 1.4e-10 with 6; no better with 7 or 8.
const HISTORY: usize = 6;

/// Predictions of every branch's first `count` roots at spin `s` [rad/s] from the previous
/// spins of the chunk: Lagrange extrapolation through up to [`HISTORY`] of them, with the
/// difference to the one-lower-order extrapolation as the expected error. `None` without a
/// history, or where a branch had fewer roots.
fn predict(history: &[(f64, Vec<Vec<f64>>)], s: f64, count: usize) -> Option<Vec<Vec<Guess>>> {
    let (_, last) = history.last()?;
    // Only spins whose branches all hold `count` roots, and distinct spins.
    let usable: Vec<&(f64, Vec<Vec<f64>>)> = history
        .iter()
        .filter(|(t, b)| *t != s && b.len() == last.len() && b.iter().all(|r| r.len() == count))
        .collect();
    if usable.is_empty() || usable.len() < history.len() {
        return None;
    }
    let mut out = Vec::with_capacity(last.len());
    for branch in 0..last.len() {
        let mut guesses = Vec::with_capacity(count);
        for k in 0..count {
            let pts: Vec<(f64, f64)> = usable.iter().map(|(t, b)| (*t, b[branch][k])).collect();
            let high = lagrange(&pts, s);
            let low = if pts.len() > 1 {
                lagrange(&pts[1..], s)
            } else {
                pts[0].1 * (1.0 + 1e-3)
            };
            if !(high.is_finite() && low.is_finite() && high > 0.0) {
                return None;
            }
            guesses.push(Guess {
                speed: high,
                spread: (high - low).abs().max(1e-10 * high),
            });
        }
        out.push(guesses);
    }
    Some(out)
}

/// The polynomial through `pts` evaluated at `x`.
fn lagrange(pts: &[(f64, f64)], x: f64) -> f64 {
    let mut sum = 0.0;
    for (i, &(xi, yi)) in pts.iter().enumerate() {
        let mut w = 1.0;
        for (j, &(xj, _)) in pts.iter().enumerate() {
            if i != j {
                w *= (x - xj) / (xi - xj);
            }
        }
        sum += w * yi;
    }
    sum
}

/// The lowest `count` whirl speeds (forward and backward together) at each spin in `spins`
/// [rad/s], computed in parallel (on the calling thread without the `parallel` feature, with
/// the same result to the bit), each spin's roots handed to `package` on the thread that
/// found them. Along the grid each spin's roots are predicted from the previous ones and
/// certified by counts around the predictions (falling back to the full search where they
/// do not certify), which gives the same roots as the full search at a fraction of the cost.
/// `done(1)` is called from the worker threads as each spin is finished (for a progress
/// display). An empty grid is an [`CriticalError::InvalidQuery`].
pub(crate) fn campbell_roots<T: Send>(
    rotor: &Rotor,
    spins: &[f64],
    count: usize,
    done: &(dyn Fn(usize) + Sync),
    package: impl Fn(Vec<Root>) -> T + Sync,
) -> Result<Vec<T>, CriticalError> {
    if spins.is_empty() {
        return Err(CriticalError::InvalidQuery(
            "a Campbell diagram needs at least one spin speed".into(),
        ));
    }
    // Continuation runs along chunks of consecutive spins fixed by the grid alone, so the
    // result does not depend on the number of threads or their timing.
    let run = |chunk: &[f64]| {
        let mut history: Vec<(f64, Vec<Vec<f64>>)> = Vec::with_capacity(HISTORY);
        let mut out = Vec::with_capacity(chunk.len());
        for &s in chunk {
            let guesses = predict(&history, s, count);
            let (roots, per_branch) =
                whirl_roots_guided(rotor, s, count, Direction::Both, guesses.as_deref())?;
            done(1);
            if history.len() == HISTORY {
                history.remove(0);
            }
            history.push((s, per_branch));
            out.push(package(roots));
        }
        Ok(out)
    };
    #[cfg(feature = "parallel")]
    let chunks = spins.par_chunks(CHUNK).map(run);
    #[cfg(not(feature = "parallel"))]
    let chunks = spins.chunks(CHUNK).map(run);
    Ok(chunks
        .collect::<Result<Vec<Vec<_>>, CriticalError>>()?
        .into_iter()
        .flatten()
        .collect())
}

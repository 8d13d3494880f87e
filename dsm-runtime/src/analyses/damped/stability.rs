//! Stability maps: modes tracked over a range of spin speeds, the verdict of the range, and
//! the onset speed of instability (a tracked mode's decay rate crossing zero) located by
//! bracketing and Brent's method on the tracked mode.

use super::error::DampedError;
use super::track::{follow, track_modes, Tracking};
use super::verdict::Stability;
use crate::model::Rotor;
use crate::roots::bracket::{brent_from, BracketError};
use num_complex::Complex64;

/// Relative bracket tolerance of the onset spin (well below the 1e-9 promised).
const ONSET_TOL: f64 = 1e-13;

/// The onset of instability on a tracked mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct OnsetPoint {
    /// The onset spin [rad/s].
    pub(crate) spin: f64,
    /// The eigenvalue of the crossing mode there [rad/s].
    pub(crate) lambda: Complex64,
    /// The crossing mode (index into the tracks).
    pub(crate) track: usize,
    /// Whether the crossing was bracketed (a decaying point of the mode before it); if not,
    /// `spin` is the first grid spin where the mode is certified unstable.
    pub(crate) bracketed: bool,
}

/// The verdict over the range, raw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum ScanVerdict {
    /// Every eigenvalue of every tracked mode certified stable.
    Stable,
    /// None certified unstable, some marginal.
    Marginal,
    /// Some mode certified unstable at the first spin: the least stable one there.
    Unstable { track: usize },
    /// None unstable at the first spin, some later.
    Onset(OnsetPoint),
}

/// The modes tracked over `spins` [rad/s] (ascending; the first `modes` eigenvalues and
/// `margin` more at every spin) and the verdict of the range.
pub(crate) fn stability_scan(
    rotor: &Rotor,
    spins: &[f64],
    modes: usize,
    margin: usize,
) -> Result<(Tracking, ScanVerdict), DampedError> {
    let tracking = track_modes(rotor, spins, modes, margin, &|_| {})?;
    let verdict = verdict(rotor, spins, &tracking)?;
    Ok((tracking, verdict))
}

fn verdict(rotor: &Rotor, spins: &[f64], t: &Tracking) -> Result<ScanVerdict, DampedError> {
    let eig = |track: usize, i: usize| {
        let tr = &t.tracks[track];
        &t.solutions[i].eigenvalues[tr.members[i - tr.start]]
    };
    // Unstable from the start: the least stable (smallest log decrement) unstable mode.
    let mut worst: Option<(f64, usize)> = None;
    for (n, tr) in t.tracks.iter().enumerate() {
        if tr.start == 0 {
            let e = eig(n, 0);
            let ld = e.lambda.im / e.lambda.re;
            if e.stability == Stability::Unstable && worst.is_none_or(|w| ld < w.0) {
                worst = Some((ld, n));
            }
        }
    }
    if let Some((_, track)) = worst {
        return Ok(ScanVerdict::Unstable { track });
    }
    // The first spin at which some mode is certified unstable.
    let first_unstable = |n: usize| {
        t.tracks[n]
            .spins()
            .find(|&i| eig(n, i).stability == Stability::Unstable)
    };
    let firsts: Vec<(usize, usize)> = (0..t.tracks.len())
        .filter_map(|n| first_unstable(n).map(|i| (i, n)))
        .collect();
    if let Some(&(b, _)) = firsts.iter().min() {
        let mut best: Option<OnsetPoint> = None;
        for &(i, n) in firsts.iter().filter(|f| f.0 == b) {
            let o = locate_onset(rotor, spins, t, n, i)?;
            if best.is_none_or(|x| o.spin < x.spin) {
                best = Some(o);
            }
        }
        if let Some(o) = best {
            return Ok(ScanVerdict::Onset(o));
        }
    }
    let all_stable = (0..t.tracks.len()).all(|n| {
        t.tracks[n]
            .spins()
            .all(|i| eig(n, i).stability == Stability::Stable)
    });
    Ok(if all_stable {
        ScanVerdict::Stable
    } else {
        ScanVerdict::Marginal
    })
}

/// The onset on track `n`, first certified unstable at spin index `b`: its decay rate
/// `Im lambda(spin)` is bracketed between the last earlier point of the mode that decays and
/// `b`, and solved by Brent's method, each evaluation polishing the mode's eigenvalue at that
/// spin from the linear prediction between its nearest known points.
fn locate_onset(
    rotor: &Rotor,
    spins: &[f64],
    t: &Tracking,
    n: usize,
    b: usize,
) -> Result<OnsetPoint, DampedError> {
    let tr = &t.tracks[n];
    let lb = t.lambda(tr, b);
    let Some(a) = (tr.start..b).rev().find(|&i| t.lambda(tr, i).im > 0.0) else {
        return Ok(OnsetPoint {
            spin: spins[b],
            lambda: lb,
            track: n,
            bracketed: false,
        });
    };
    let la = t.lambda(tr, a);
    let mut known: Vec<(f64, Complex64)> = vec![(spins[a], la), (spins[b], lb)];
    let z = brent_from(
        |spin: f64| follow(rotor, &mut known, spin).map(|l| l.im),
        (spins[a], la.im),
        (spins[b], lb.im),
        ONSET_TOL,
        0.0,
        200,
    )
    .map_err(|e| match e {
        BracketError::Function(e) => e,
        // The ends have opposite signs (`la.im > 0`, `lb` certified unstable): unreachable.
        _ => DampedError::NoConvergence { near: lb },
    })?;
    let lambda = follow(rotor, &mut known, z.x)?;
    Ok(OnsetPoint {
        spin: z.x,
        lambda,
        track: n,
        bracketed: true,
    })
}

//! Stability maps: the first damped eigenvalues over a range of spin speeds, and the onset
//! speed of instability (a logarithmic decrement crossing zero) located by bracketing and
//! Brent's method on the growth rate of the crossing mode.

use super::eigenvalues::{first_eigenvalues, log_decrement, Eigenvalue};
use super::error::DampedError;
use super::polish::{border, polish};
use super::stiffness::DampedStiffness;
use crate::model::Rotor;
use crate::roots::bracket::{brent, BracketError};
use num_complex::Complex64;

/// The first damped eigenvalues at one spin speed, with their mode vectors.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ScanPoint {
    /// Spin speed [rad/s].
    pub(crate) spin: f64,
    /// The first eigenvalues by ascending damped frequency.
    pub(crate) eigenvalues: Vec<Eigenvalue>,
}

impl ScanPoint {
    /// The smallest logarithmic decrement [-] among the eigenvalues (`inf` if none).
    fn min_log_decrement(&self) -> f64 {
        self.eigenvalues
            .iter()
            .map(|e| log_decrement(e.lambda))
            .fold(f64::INFINITY, f64::min)
    }
}

/// The onset of instability found by a scan: the spin speed [rad/s] and the eigenvalue of
/// the crossing mode there [rad/s].
pub(crate) type OnsetPoint = (f64, Complex64);

/// The first `modes` damped eigenvalues at each of `spins` [rad/s] (ascending), and the
/// onset speed of instability between the first pair of neighbouring spins where the least
/// logarithmic decrement changes from positive to non-positive.
pub(crate) fn stability_scan(
    rotor: &Rotor,
    spins: &[f64],
    modes: usize,
) -> Result<(Vec<ScanPoint>, Option<OnsetPoint>), DampedError> {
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
    let mut points = Vec::with_capacity(spins.len());
    let mut guess = 500.0;
    for &spin in spins {
        let sol = first_eigenvalues(rotor, spin, modes, guess, 1e7)?;
        if let Some(top) = sol.eigenvalues.last() {
            guess = 1.25 * top.lambda.re;
        }
        points.push(ScanPoint {
            spin,
            eigenvalues: sol.eigenvalues,
        });
    }
    let mut onset = None;
    for w in points.windows(2) {
        if w[0].min_log_decrement() > 0.0 && w[1].min_log_decrement() <= 0.0 {
            onset = Some(locate_onset(rotor, &w[0], &w[1])?);
            break;
        }
    }
    Ok((points, onset))
}

/// The onset between a stable point `a` and an unstable point `b`: the least-damped mode
/// at `b` is followed back to `a` (nearest eigenvalue), and its decay rate `Im lambda(spin)`
/// is bracketed and solved by Brent's method, each evaluation polishing the eigenvalue at
/// that spin from the linear prediction between the bracket ends.
fn locate_onset(rotor: &Rotor, a: &ScanPoint, b: &ScanPoint) -> Result<OnsetPoint, DampedError> {
    let lb = b
        .eigenvalues
        .iter()
        .min_by(|x, y| x.lambda.im.total_cmp(&y.lambda.im))
        .map(|e| e.lambda)
        .ok_or(DampedError::NoOnset {
            from: a.spin,
            to: b.spin,
        })?;
    let la = a
        .eigenvalues
        .iter()
        .min_by(|x, y| (x.lambda - lb).norm().total_cmp(&(y.lambda - lb).norm()))
        .map(|e| e.lambda)
        .ok_or(DampedError::NoOnset {
            from: a.spin,
            to: b.spin,
        })?;
    let mut known: Vec<(f64, Complex64)> = vec![(a.spin, la), (b.spin, lb)];
    let mut track = |spin: f64| -> Result<f64, DampedError> {
        // Predict from the two known points nearest this spin.
        known.sort_by(|x, y| (x.0 - spin).abs().total_cmp(&(y.0 - spin).abs()));
        let (s0, l0) = known[0];
        let (s1, l1) = known[1];
        let pred = if s1 != s0 {
            l0 + (l1 - l0) * ((spin - s0) / (s1 - s0))
        } else {
            l0
        };
        let mut k = DampedStiffness::new(rotor, spin)?;
        let (bv, cv) = border(&k, 0xB0BD);
        let l = polish(&mut k, pred, &[], &bv, &cv)?;
        known.push((spin, l));
        Ok(l.im)
    };
    let z = brent(&mut track, a.spin, b.spin, 1e-13, 0.0, 200).map_err(|e| match e {
        BracketError::Function(e) => e,
        _ => DampedError::NoOnset {
            from: a.spin,
            to: b.spin,
        },
    })?;
    let mut k = DampedStiffness::new(rotor, z.x)?;
    let (bv, cv) = border(&k, 0xB0BD);
    let guess = la + (lb - la) * ((z.x - a.spin) / (b.spin - a.spin));
    let lambda = polish(&mut k, guess, &[], &bv, &cv)?;
    Ok((z.x, lambda))
}

//! The fast path of the damped search: polish predicted eigenvalues, then certify with the
//! argument principle that no other eigenvalue lies in the searched rectangle.
//!
//! The predictions ([`super::predict`]) only choose starting points and where the contour
//! goes. What is reported is decided by the exact function alone: every eigenvalue is a
//! polished zero of the bordered function of the dynamic stiffness, and the winding number
//! of `G = F / prod (lambda - lambda_j)` over the known eigenvalues `lambda_j` along the
//! rectangle must be zero (after the multiplicities of the known ones are counted), else
//! this path gives up and the caller runs the contour-integral search (Beyn) instead.
//! Dividing out the known zeros makes the phase of `G` turn slowly along the whole contour,
//! so the count costs a few dozen evaluations of `F` (no solves) where counting `F` itself
//! near close eigenvalues would need many.

use super::contour::{multiplicity, winding_number_deflated, Rectangle};
use super::error::DampedError;
use super::polish::{border, polish_within};
use super::stiffness::DampedStiffness;
use num_complex::Complex64;

/// Phase samples an edge before refinement. With the known zeros and the predictions
/// outside divided out, the phase of `G` turns slowly wherever the contour is not near a
/// zero not yet known, and near one the refinement (a phase step above `pi/4` or a tenfold
/// change of `|G|` between neighbours) adds the points: four an edge keep no edge judged
/// from its ends alone.
const MIN_PER_EDGE: usize = 4;
/// Seed of the border vectors of the polishing.
const BORDER_SEED: u64 = 0xFA57;
/// How far [rad/s, relative to the prediction's modulus] a polished eigenvalue may lie from
/// its prediction: the predictions of the reduced model are within a few percent.
const REACH: f64 = 0.25;

/// What the fast path certified in one rectangle.
pub(super) struct Certified {
    /// Every eigenvalue inside, with multiplicity.
    pub found: Vec<(Complex64, usize)>,
    /// The argument-principle count over the rectangle (the sum of the multiplicities).
    pub counted: usize,
}

fn same(a: Complex64, b: Complex64) -> bool {
    (a - b).norm() <= 1e-9 * a.norm().max(b.norm())
}

/// Polishes `start`, deflating the `known` eigenvalues; a new eigenvalue with
/// `Re lambda > 0` (its mirror image `-conj lambda` if it converged to the left half), or
/// `None` if the polishing failed or found a known one again. The iteration is kept within
/// [`REACH`] of the start; if it leaves or fails with the first border, it is run once more
/// with the second (a close pair of eigenvalues can put a pole of the bordered function
/// between them, and another border moves it).
fn polish_new(
    k: &mut DampedStiffness,
    start: Complex64,
    known: &[Complex64],
    borders: &Borders,
) -> Result<Option<Complex64>, DampedError> {
    for (b, c) in borders {
        let r = match polish_within(k, start, known, b, c, REACH) {
            Ok(r) => r,
            Err(DampedError::NoConvergence { .. }) => continue,
            Err(e) => return Err(e),
        };
        let r = if r.re < 0.0 { -r.conj() } else { r };
        if r.re == 0.0 || known.iter().any(|x| same(*x, r)) {
            continue;
        }
        return Ok(Some(r));
    }
    Ok(None)
}

/// Two pairs of border vectors of the polishing.
type Borders = [(Vec<Complex64>, Vec<Complex64>); 2];

fn borders(k: &DampedStiffness) -> Borders {
    [border(k, BORDER_SEED), border(k, BORDER_SEED + 1)]
}

/// Counts `rect` with the `known` eigenvalues divided out, and returns the certified
/// eigenvalues inside, or `None` if the count and the known ones disagree (or the phase
/// could not be followed: an eigenvalue too close to the contour).
///
/// `hints` (predictions not polished) outside the rectangle are divided out as well: the
/// winding number of `F / prod (lambda - w)` counts the zeros of `F` inside minus the `w`
/// inside, whatever the `w` are, so an approximate zero outside costs nothing in rigour and
/// keeps the phase slow near the eigenvalue it approximates.
fn certify(
    k: &mut DampedStiffness,
    rect: Rectangle,
    known: &[Complex64],
    hints: &[Complex64],
) -> Result<Option<Certified>, DampedError> {
    // A known eigenvalue on (or within rounding of) the contour cannot be divided out.
    let scale = rect.radius();
    if known
        .iter()
        .any(|z| rect.boundary_distance(*z) <= 1e-9 * scale.max(z.norm()))
    {
        return Ok(None);
    }
    // The mirror images `-conj lambda` are zeros of F too (K(-conj lambda) = conj K(lambda)
    // in the real-plane form), all outside (Re < 0): dividing them out as well removes their
    // phase along the low-frequency edge.
    let outside = hints.iter().copied().filter(|w| {
        !rect.contains(*w)
            && rect.boundary_distance(*w) > 1e-3 * scale
            && !known.iter().any(|z| (z - w).norm() <= 1e-2 * z.norm())
    });
    let zeros: Vec<Complex64> = known
        .iter()
        .copied()
        .chain(outside)
        .flat_map(|z| [z, -z.conj()])
        .collect();
    let extra = match winding_number_deflated(k, &rect.corners(), Vec::new(), MIN_PER_EDGE, &zeros)
    {
        Ok(w) => w,
        Err(DampedError::OnContour { .. }) => return Ok(None),
        Err(e) => return Err(e),
    };
    let inside: Vec<Complex64> = known
        .iter()
        .copied()
        .filter(|z| rect.contains(*z))
        .collect();
    let counted = inside.len() as i64 + extra;
    if extra < 0 {
        return Ok(None);
    }
    let found: Vec<(Complex64, usize)> = if extra == 0 {
        inside.into_iter().map(|z| (z, 1)).collect()
    } else {
        // More zeros than known ones: multiple eigenvalues among the known (the double
        // modes of an isotropic rotor at rest), or some not found.
        let mut out = Vec::with_capacity(inside.len());
        for &r in &inside {
            let mut radius = 1e-5 * r.norm();
            for &o in known.iter().filter(|o| **o != r) {
                radius = radius.min(0.3 * (o - r).norm());
            }
            let m = multiplicity(k, r, radius)?;
            if m == 0 {
                return Ok(None);
            }
            out.push((r, m));
        }
        out
    };
    if found.iter().map(|f| f.1 as i64).sum::<i64>() != counted {
        return Ok(None);
    }
    Ok(Some(Certified {
        found,
        counted: counted as usize,
    }))
}

/// Every eigenvalue in `rect` from the `predictions` (ascending in `Re`), certified; `None`
/// if the predictions do not account for the count.
pub(super) fn search_rectangle(
    k: &mut DampedStiffness,
    rect: Rectangle,
    predictions: &[Complex64],
) -> Result<Option<Certified>, DampedError> {
    let borders = borders(k);
    let mut known: Vec<Complex64> = Vec::new();
    let mut hints = Vec::new();
    for p in predictions {
        if rect.contains(*p) {
            if let Some(r) = polish_new(k, *p, &known, &borders)? {
                known.push(r);
            }
        } else {
            hints.push(*p);
        }
    }
    certify(k, rect, &known, &hints)
}

/// The first `count` eigenvalues by ascending `Re lambda` above `min_frequency` [rad/s]
/// with `Im lambda` in `[-top / sqrt 3, top]`, from the `predictions` (ascending in `Re`):
/// `top` [rad/s] lies halfway between the `count`-th eigenvalue and the next prediction, and
/// the rectangle `[min_frequency (1 - 2 pad), top] x [-top / sqrt 3 - pad top, top + pad top]`
/// is certified; `None` if the predictions do not reach that far or do not account for the
/// count.
pub(super) fn search_first(
    k: &mut DampedStiffness,
    count: usize,
    min_frequency: f64,
    pad: f64,
    predictions: &[Complex64],
) -> Result<Option<(f64, Certified)>, DampedError> {
    let band = |top: f64| (-top / 3f64.sqrt(), top);
    let borders = borders(k);
    let mut known: Vec<Complex64> = Vec::new();
    // Predictions not yet polished, ascending.
    let mut pending: Vec<Complex64> = predictions
        .iter()
        .copied()
        .filter(|z| z.re > min_frequency)
        .collect();
    // Polish in ascending order until the points below a gap in the band of its `top` are
    // `count` or more and all polished.
    let top = loop {
        let mut all: Vec<(Complex64, bool)> = known
            .iter()
            .map(|z| (*z, true))
            .chain(pending.iter().map(|z| (*z, false)))
            .filter(|(z, _)| z.re > min_frequency)
            .collect();
        all.sort_by(|a, b| a.0.re.total_cmp(&b.0.re));
        // The first gap after which the band of its `top` holds `count` points, every point
        // below it in the padded band polished (a heavily damped mode far above the band of
        // its own gap lies in the band of a later one: it counts there).
        let mut choice = None;
        let mut unpolished = None;
        for j in 0..all.len().saturating_sub(1) {
            let (z, next) = (all[j].0, all[j + 1].0);
            if next.re <= z.re {
                continue;
            }
            let top = 0.5 * (z.re + next.re);
            let (im_lo, im_hi) = band(top);
            let below = &all[..=j];
            unpolished = below.iter().position(|(w, polished)| {
                !polished && w.im >= im_lo - pad * top && w.im <= im_hi + pad * top
            });
            if unpolished.is_some() {
                break;
            }
            let inside = below
                .iter()
                .filter(|(w, _)| w.im >= im_lo && w.im <= im_hi)
                .count();
            if inside >= count {
                choice = Some(top);
                break;
            }
        }
        if let Some(top) = choice {
            break top;
        }
        let Some(j) = unpolished else {
            // Not enough predictions to reach the count.
            return Ok(None);
        };
        let z = all[j].0;
        pending.retain(|p| *p != z);
        if let Some(r) = polish_new(k, z, &known, &borders)? {
            known.push(r);
        }
    };
    let (im_lo, im_hi) = band(top);
    let rect = Rectangle {
        re_lo: min_frequency * (1.0 - 2.0 * pad),
        re_hi: top,
        im_lo: im_lo - pad * top,
        im_hi: im_hi + pad * top,
    };
    Ok(certify(k, rect, &known, &pending)?.map(|c| (top, c)))
}

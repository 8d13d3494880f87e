//! All damped eigenvalues in a region: argument-principle count, Beyn estimates, polishing,
//! multiplicities, subdivision until they agree.

use super::beyn::{estimates, moments, random_block};
use super::conservative::{conservative_first, conservative_in};
use super::contour::{
    multiplicity, winding_number_deflated, winding_number_sampled, PhasePoint, Rectangle,
};
use super::error::DampedError;
use super::mode::mode_vector;
use super::polish::{border, polish};
use super::predict::{predicted_eigenvalues, predicted_eigenvalues_with, PredictionCache};
use super::predicted::{search_first, search_rectangle};
use super::solution::{DampedRegion, Eigenvalue, Eigenvalues};
use super::stiffness::DampedStiffness;
use super::verdict::{certify, Stability};
use crate::model::Rotor;
use num_complex::Complex64;

/// First guess [rad/s] of the damped frequencies of the first eigenvalues: stability maps,
/// Campbell diagrams and damped critical speeds start their first spin's search with it
/// (later spins with 1.25 times the highest eigenvalue of the previous one). Only the
/// fallback search depends on it (its strips double from it); the lowest frequency searched
/// is `DAMPED_FIRST_GUESS / 1000`.
pub const DAMPED_FIRST_GUESS: f64 = 500.0;
/// Highest damped frequency [rad/s] the fallback search for the first eigenvalues goes to.
pub const DAMPED_SEARCH_LIMIT: f64 = 1e7;

/// Block size of random vectors (more eigenvalues in a rectangle: it is split).
const BLOCK: usize = 12;
/// Relative quadrature tolerance of the moments.
const QUAD_TOL: f64 = 1e-3;
/// Deepest subdivision.
const MAX_DEPTH: usize = 12;

/// Certified eigenvalues with multiplicity, and the count they add up to.
type Recounted = (Vec<(Complex64, usize)>, usize);

struct Search<'a, 'r> {
    k: &'a mut DampedStiffness<'r>,
    seed: u64,
    /// Distinct eigenvalues with multiplicity, from every rectangle.
    found: Vec<(Complex64, usize)>,
    counted: usize,
}

impl Search<'_, '_> {
    fn next_seed(&mut self) -> u64 {
        self.seed += 1;
        self.seed
    }

    fn rectangle(&mut self, rect: Rectangle, depth: usize) -> Result<(), DampedError> {
        let free = self.k.free_dofs();
        let l = BLOCK.min(free).max(1);
        let seed = self.next_seed();
        let v = random_block(self.k, l, seed);
        let mom = moments(self.k, &rect, &v, QUAD_TOL, 256)?;
        let m = winding_number_sampled(self.k, &rect.corners(), mom.phases.clone(), 0)?;
        if m == 0 {
            return Ok(());
        }
        if m + 2 > l && depth < MAX_DEPTH {
            return self.split(rect, depth, &[]);
        }
        let seeds = estimates(&mom, &rect, m);
        let mut roots: Vec<Complex64> = Vec::new();
        for attempt in 0..2 {
            let bseed = self.next_seed();
            let (b, c) = border(self.k, bseed);
            for &s in &seeds {
                let mut deflate: Vec<Complex64> = roots.clone();
                // Roots already known from neighbouring rectangles steer starts away too.
                for &(r, _) in &self.found {
                    if !deflate.iter().any(|d| same(*d, r)) {
                        deflate.push(r);
                    }
                }
                if attempt > 0 && roots.iter().any(|r| same(*r, s)) {
                    continue;
                }
                // A root at `Re < 0` is the mirror image of one at `Re > 0`.
                let mirror = |z: Complex64| if z.re < 0.0 { -z.conj() } else { z };
                // A polish that stalls at rounding (an eigenvalue ill-conditioned in f64, e.g.
                // the rigid-body mode of a shaft ~1e6 or more times stiffer than its bearings)
                // gives no root: the argument principle could certify it only to within a square of
                // up to 1e-3 |lambda|, and an eigenvalue carries no accuracy of its own to say
                // so, so the search reports `Incomplete` instead of a rough number.
                let Ok(r) = polish(self.k, s, &deflate, &b, &c).map(mirror) else {
                    continue;
                };
                if !roots.iter().any(|x| same(*x, r)) && !self.found.iter().any(|x| same(x.0, r)) {
                    roots.push(r);
                }
            }
            let inside: Vec<Complex64> = roots
                .iter()
                .copied()
                .filter(|r| rect.contains(*r))
                .collect();
            // Every polished root is a zero of the bordered function, hence an eigenvalue of
            // multiplicity at least one: as many distinct ones as counted are all simple.
            let total = if inside.len() == m {
                inside.into_iter().map(|r| (r, 1)).collect()
            } else {
                self.multiplicities(&rect, &roots)?
            };
            if total.iter().map(|x| x.1).sum::<usize>() == m {
                self.found.extend(total);
                self.counted += m;
                return Ok(());
            }
        }
        if let Some((total, counted)) = self.recount(&rect, &mom.phases, &roots)? {
            self.found.extend(total);
            self.counted += counted;
            return Ok(());
        }
        if depth >= MAX_DEPTH {
            let found = self
                .multiplicities(&rect, &roots)?
                .iter()
                .map(|x| x.1)
                .sum();
            return Err(DampedError::Incomplete {
                counted: m,
                found,
                re_lo: rect.re_lo,
                re_hi: rect.re_hi,
            });
        }
        self.split(rect, depth, &roots)
    }

    /// The count of `rect` again, on the same phase samples, with every eigenvalue known in
    /// or near it and the mirror images `-conj lambda` divided out (the same winding number
    /// in exact arithmetic, see `winding_number_deflated`), and the certified eigenvalues
    /// inside with that count if their multiplicities add up to it.
    ///
    /// Why: the zeros of `F` come in mirror pairs `(lambda, -conj lambda)`, so a mode with
    /// `Re lambda` near zero (overdamped, or the backward whirl of a heavy gyroscopic disk)
    /// puts two zeros, or two overdamped modes on the imaginary axis, at a distance of about
    /// `min_frequency` outside the low-frequency edge, a thousandth of the edge's length.
    /// Between two phase samples far apart compared with that distance, the phase of `F`
    /// turns by nearly `2 pi`, which reads as nearly zero: no refinement, and the count is
    /// one too many. Divided out, those zeros leave the phase slow there.
    fn recount(
        &mut self,
        rect: &Rectangle,
        phases: &[PhasePoint],
        candidates: &[Complex64],
    ) -> Result<Option<Recounted>, DampedError> {
        let inside = self.multiplicities(rect, candidates)?;
        let scale = rect.radius();
        let on_contour = |z: &Complex64| rect.boundary_distance(*z) <= 1e-9 * scale.max(z.norm());
        if inside.iter().any(|(z, _)| on_contour(z)) {
            return Ok(None);
        }
        let outside = candidates
            .iter()
            .copied()
            .chain(self.found.iter().map(|f| f.0))
            .filter(|z| !rect.contains(*z) && !on_contour(z));
        let mut zeros: Vec<Complex64> = Vec::new();
        for z in inside.iter().map(|f| f.0).chain(outside) {
            for w in [z, -z.conj()] {
                // Only the certified zeros inside may be divided out: another one inside
                // (the mirror image of a root found at `Re < 0`) would lower the count.
                let known_inside = inside.iter().any(|f| same(f.0, w));
                if (rect.contains(w) && !known_inside) || on_contour(&w) {
                    continue;
                }
                if !zeros.iter().any(|x| same(*x, w)) {
                    zeros.push(w);
                }
            }
        }
        let corners = rect.corners();
        let extra = match winding_number_deflated(self.k, &corners, phases.to_vec(), 0, &zeros) {
            Ok(w) => w,
            Err(DampedError::OnContour { .. }) => return Ok(None),
            Err(e) => return Err(e),
        };
        let counted = inside.len() as i64 + extra;
        if extra < 0 || inside.iter().map(|f| f.1 as i64).sum::<i64>() != counted {
            return Ok(None);
        }
        Ok(Some((inside, counted as usize)))
    }

    /// The roots inside `rect` with their multiplicities (spurious ones, of multiplicity
    /// zero, dropped).
    fn multiplicities(
        &mut self,
        rect: &Rectangle,
        roots: &[Complex64],
    ) -> Result<Vec<(Complex64, usize)>, DampedError> {
        let mut out = Vec::new();
        for (i, &r) in roots.iter().enumerate() {
            if !rect.contains(r) {
                continue;
            }
            let mut radius = 1e-5 * r.norm();
            for (j, &o) in roots.iter().enumerate() {
                if j != i {
                    radius = radius.min(0.3 * (o - r).norm());
                }
            }
            for &(o, _) in &self.found {
                radius = radius.min(0.3 * (o - r).norm());
            }
            // A phase that cannot be followed around the square certifies nothing: the root
            // is left out (the count then disagrees and the rectangle is split).
            let mult = match multiplicity(self.k, r, radius) {
                Ok(m) => m,
                Err(DampedError::OnContour { .. }) => 0,
                Err(e) => return Err(e),
            };
            if mult > 0 {
                out.push((r, mult));
            }
        }
        Ok(out)
    }

    /// Splits `rect` in two at a real part far from the known `roots` and searches both.
    fn split(
        &mut self,
        rect: Rectangle,
        depth: usize,
        roots: &[Complex64],
    ) -> Result<(), DampedError> {
        let width = rect.re_hi - rect.re_lo;
        let mid = 0.5 * (rect.re_lo + rect.re_hi);
        let mut best = (mid, -1.0);
        for j in -6..=6 {
            let x = mid + 0.04 * width * j as f64;
            let gap = roots
                .iter()
                .chain(self.found.iter().map(|f| &f.0))
                .map(|r| (r.re - x).abs())
                .fold(f64::INFINITY, f64::min)
                .min(width);
            // Prefer the middle among equally clear cuts.
            let score = gap - 1e-3 * width * (j as f64).abs();
            if score > best.1 {
                best = (x, score);
            }
        }
        let (a, b) = rect.split_at(best.0);
        self.rectangle(a, depth + 1)?;
        self.rectangle(b, depth + 1)
    }
}

fn same(a: Complex64, b: Complex64) -> bool {
    (a - b).norm() <= 1e-9 * a.norm().max(b.norm())
}

/// Every damped eigenvalue (complex whirl speed) of `rotor` at spin `spin` [rad/s] in
/// `region`, each polished to about 1e-12 relative, with multiplicity and mode shape.
///
/// What is guaranteed (see `docs/damped.md`): the argument-principle count of the pole-free
/// characteristic function over a rectangle slightly larger than `region` equals the sum of
/// the multiplicities of the polished eigenvalues found in it, or an error is returned
/// ([`DampedError::Incomplete`], [`DampedError::OnContour`]).
pub(crate) fn eigenvalues_in(
    rotor: &Rotor,
    spin: f64,
    region: &DampedRegion,
) -> Result<Eigenvalues, DampedError> {
    region.check()?;
    if let Some(sol) = conservative_in(rotor, spin, region) {
        return Ok(sol);
    }
    if let Some(sol) = fast_region(rotor, spin, region)? {
        return Ok(sol);
    }
    search(rotor, spin, region, |_| true, &[region.max_frequency])
}

/// Padding of the searched rectangles outwards (relative to the region's size), first
/// try: eigenvalues on the region boundary are then inside.
pub const DAMPED_PAD: f64 = 0.0213;
/// The paddings of the contour-integral fallback, tried in turn when an eigenvalue sits on
/// a padded contour (the first is [`DAMPED_PAD`]).
pub const DAMPED_RETRY_PADS: [f64; 3] = [DAMPED_PAD, 0.0377, 0.0611];
const PAD: f64 = DAMPED_PAD;
/// Planar modes of the prediction model to start with.
const PREDICTED_MODES: usize = 12;

/// The fast path of [`eigenvalues_in`]: predictions polished and certified over the
/// padded region; `None` if they do not account for the count.
fn fast_region(
    rotor: &Rotor,
    spin: f64,
    region: &DampedRegion,
) -> Result<Option<Eigenvalues>, DampedError> {
    let mut k = DampedStiffness::new(rotor, spin)?;
    let rect = Rectangle {
        re_lo: region.min_frequency * (1.0 - 2.0 * PAD),
        re_hi: region.max_frequency * (1.0 + PAD),
        im_lo: -region.max_growth - PAD * region.max_frequency,
        im_hi: region.max_decay + PAD * region.max_frequency,
    };
    // Enough modes that the predictions reach past the rectangle.
    let mut modes = PREDICTED_MODES;
    let predictions = loop {
        let Some(p) = predicted_eigenvalues(rotor, spin, modes) else {
            return Ok(None);
        };
        let reach = p.iter().filter(|z| z.re > rect.re_hi).count();
        if reach >= 2 || modes >= 4 * PREDICTED_MODES {
            break p;
        }
        modes *= 2;
    };
    let Some(cert) = search_rectangle(&mut k, rect, &predictions)? else {
        return Ok(None);
    };
    let found: Vec<(Complex64, usize)> = cert
        .found
        .into_iter()
        .filter(|(r, _)| region.contains(*r))
        .collect();
    finish(&mut k, spin, *region, found, cert.counted).map(Some)
}

/// The solution from the eigenvalues found (ascending order, indices, mode shapes).
fn finish(
    k: &mut DampedStiffness,
    spin: f64,
    region: DampedRegion,
    mut found: Vec<(Complex64, usize)>,
    counted: usize,
) -> Result<Eigenvalues, DampedError> {
    found.sort_by(|a, b| a.0.re.total_cmp(&b.0.re));
    // Every known zero of F with its mirror image, for the clearance of the certifying
    // squares.
    let zeros: Vec<Complex64> = found.iter().flat_map(|f| [f.0, -f.0.conj()]).collect();
    let mut eigenvalues = Vec::with_capacity(found.len());
    for (i, (lambda, mult)) in found.into_iter().enumerate() {
        let vector = mode_vector(k, lambda)?;
        eigenvalues.push(Eigenvalue {
            index: i + 1,
            lambda,
            multiplicity: mult,
            vector,
            accuracy: f64::INFINITY,
            stability: Stability::Marginal,
        });
    }
    let evaluations = k.evaluations();
    for e in eigenvalues.iter_mut() {
        (e.accuracy, e.stability) = certify(k, e.lambda, e.multiplicity, &zeros)?;
    }
    Ok(Eigenvalues {
        spin,
        region,
        eigenvalues,
        counted,
        evaluations,
        verdict_evaluations: k.evaluations() - evaluations,
        conservative: false,
    })
}

/// The first `count` damped eigenvalues by ascending damped frequency at spin `spin`
/// [rad/s], above `first_guess / 1000` [rad/s]. Fast path: the rectangle up to `top`
/// [rad/s], halfway between the `count`-th eigenvalue and the next predicted one, with the
/// decay and growth band of [`DampedRegion::up_to`]`(top)`, certified by the argument
/// principle. Fallback: frequency strips `(f_(k-1), f_k]` with `f_k = 2^k first_guess`
/// [rad/s] (at most up to `limit`), each with the band of `up_to(f_k)`, until they hold
/// `count` eigenvalues (with multiplicity), the frequencies below each strip searched with
/// its band too. `region` in the result is `up_to` of the last top: the region searched whole
/// and counted.
pub(crate) fn first_eigenvalues(
    rotor: &Rotor,
    spin: f64,
    count: usize,
    first_guess: f64,
    limit: f64,
) -> Result<Eigenvalues, DampedError> {
    let mut cache = PredictionCache::default();
    first_eigenvalues_near(rotor, spin, count, first_guess, limit, &[], &mut cache)
}

/// [`first_eigenvalues`] with `near` [rad/s] (the eigenvalues of a nearby spin) as starting
/// points of the polishing in place of the predictions closest to them: starts that close
/// take fewer secant steps. Like the predictions, they only choose where to start.
/// `cache` keeps what the predictions of earlier spins of the same rotor share.
pub(crate) fn first_eigenvalues_near(
    rotor: &Rotor,
    spin: f64,
    count: usize,
    first_guess: f64,
    limit: f64,
    near: &[Complex64],
    cache: &mut PredictionCache,
) -> Result<Eigenvalues, DampedError> {
    let region = DampedRegion::up_to(first_guess);
    region.check()?;
    if !(limit.is_finite() && limit >= first_guess) {
        return Err(DampedError::BadInput {
            what: "search limit",
            value: limit,
        });
    }
    if let Some(sol) = conservative_first(rotor, spin, count, &region) {
        return Ok(sol);
    }
    if let Some(sol) = fast_first(rotor, spin, count, &region, near, cache)? {
        return Ok(sol);
    }
    let mut tops = vec![first_guess];
    while *tops.last().unwrap_or(&limit) < limit {
        let next = (2.0 * tops[tops.len() - 1]).min(limit);
        tops.push(next);
    }
    let mut sol = search(
        rotor,
        spin,
        &region,
        |found: &[(Complex64, usize)]| found.iter().map(|f| f.1).sum::<usize>() < count,
        &tops,
    )?;
    let mut kept = 0;
    sol.eigenvalues.retain(|e| {
        let keep = kept < count;
        kept += e.multiplicity;
        keep
    });
    Ok(sol)
}

/// The fast path of [`first_eigenvalues`]: predictions polished up to the `count`-th,
/// the rectangle up to halfway to the next one certified; `None` if they do not account for
/// the count.
fn fast_first(
    rotor: &Rotor,
    spin: f64,
    count: usize,
    region: &DampedRegion,
    near: &[Complex64],
    cache: &mut PredictionCache,
) -> Result<Option<Eigenvalues>, DampedError> {
    let mut k = DampedStiffness::new(rotor, spin)?;
    // Each planar mode gives a forward and a backward whirl mode: half the count and a few
    // more reach past the count-th eigenvalue; no fewer than eight, or the truncation of the
    // modal basis spoils the predictions of rotors with heavy disks. A heavily damped mode
    // (bearing damping far from proportional) needs more of the basis: if the predictions
    // do not account for the count, they are made again from twice the modes.
    let base = (count.div_ceil(2) + 3).max(8);
    let mut answer = None;
    for modes in [base, 2 * base] {
        let Some(mut predictions) = predicted_eigenvalues_with(cache, rotor, spin, modes) else {
            return Ok(None);
        };
        replace_nearest(&mut predictions, near);
        answer = search_first(&mut k, count, region.min_frequency, PAD, &predictions)?;
        if answer.is_some() {
            break;
        }
    }
    let Some((top, cert)) = answer else {
        return Ok(None);
    };
    let reg = DampedRegion {
        max_frequency: top,
        max_decay: top,
        max_growth: top / 3f64.sqrt(),
        ..*region
    };
    let mut found: Vec<(Complex64, usize)> = cert
        .found
        .into_iter()
        .filter(|(r, _)| reg.contains(*r))
        .collect();
    found.sort_by(|a, b| a.0.re.total_cmp(&b.0.re));
    let mut kept = 0;
    found.retain(|e| {
        let keep = kept < count;
        kept += e.1;
        keep
    });
    finish(&mut k, spin, reg, found, cert.counted).map(Some)
}

/// Replaces the predictions within 2 % of a point of `near` by those points, nearest pairs
/// first, each prediction and point once; keeps the predictions ascending in `Re`.
fn replace_nearest(predictions: &mut [Complex64], near: &[Complex64]) {
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (i, p) in predictions.iter().enumerate() {
        for (j, w) in near.iter().enumerate() {
            let d = (p - w).norm() / w.norm();
            if d <= 0.02 {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut used_p, mut used_w) = (vec![false; predictions.len()], vec![false; near.len()]);
    for (_, i, j) in pairs {
        if !used_p[i] && !used_w[j] {
            (used_p[i], used_w[j]) = (true, true);
            predictions[i] = near[j];
        }
    }
    predictions.sort_by(|a, b| a.re.total_cmp(&b.re));
}

/// Searches the strips `(top_(k-1), top_k]` (the first from `region.min_frequency`) while
/// `more` says so, each padded outwards at its top, with the band of `up_to(top_k)`, and the
/// part of that band the strips below did not reach over their frequencies: the rectangles
/// searched tile the padded region reported, and the count is that region's.
fn search(
    rotor: &Rotor,
    spin: f64,
    region: &DampedRegion,
    more: impl Fn(&[(Complex64, usize)]) -> bool,
    tops: &[f64],
) -> Result<Eigenvalues, DampedError> {
    let mut k = DampedStiffness::new(rotor, spin)?;
    let mut last = None;
    // The searched rectangles are padded so that eigenvalues on a region boundary are inside
    // them; if one sits on a padded contour, a different padding is tried.
    'pads: for pad in DAMPED_RETRY_PADS {
        let mut search = Search {
            k: &mut k,
            seed: 0x5EED,
            found: Vec::new(),
            counted: 0,
        };
        let first = region.min_frequency * (1.0 - 2.0 * pad);
        let mut lo = first;
        // The band `[im_lo, im_hi]` searched so far over `(first, lo]`.
        let (mut im_lo, mut im_hi) = (0.0f64, 0.0f64);
        let mut reg = *region;
        for (i, &top) in tops.iter().enumerate() {
            reg = if i == 0 {
                *region
            } else {
                DampedRegion {
                    max_frequency: top,
                    max_decay: top,
                    max_growth: top / 3f64.sqrt(),
                    ..*region
                }
            };
            let hi = top * (1.0 + pad);
            let band = (
                (-reg.max_growth - pad * top).min(im_lo),
                (reg.max_decay + pad * top).max(im_hi),
            );
            let mut rects = vec![Rectangle {
                re_lo: lo,
                re_hi: hi,
                im_lo: band.0,
                im_hi: band.1,
            }];
            // The strips below were searched with their own, narrower bands: the wider band
            // of this one is searched over them too, so that the region reported (the last
            // strip's band over every frequency) is the region counted.
            if i > 0 && band.1 > im_hi {
                rects.push(Rectangle {
                    re_lo: first,
                    re_hi: lo,
                    im_lo: im_hi,
                    im_hi: band.1,
                });
            }
            if i > 0 && band.0 < im_lo {
                rects.push(Rectangle {
                    re_lo: first,
                    re_hi: lo,
                    im_lo: band.0,
                    im_hi: im_lo,
                });
            }
            for rect in rects {
                match search.rectangle(rect, 0) {
                    Ok(()) => {}
                    Err(e @ DampedError::OnContour { .. }) => {
                        last = Some(e);
                        continue 'pads;
                    }
                    Err(e) => return Err(e),
                }
            }
            (lo, im_lo, im_hi) = (hi, band.0, band.1);
            let inside: Vec<(Complex64, usize)> = search
                .found
                .iter()
                .copied()
                .filter(|(r, _)| r.re > region.min_frequency && r.re <= top)
                .collect();
            if !more(&inside) {
                break;
            }
        }
        let counted = search.counted;
        let mut found = std::mem::take(&mut search.found);
        found.retain(|(r, _)| reg.contains(*r));
        return finish(&mut k, spin, reg, found, counted);
    }
    Err(last.unwrap_or(DampedError::OnContour {
        near: Complex64::new(region.max_frequency, 0.0),
    }))
}

// The tests read the shipped rotor files.
#[cfg(all(test, feature = "io"))]
mod tests {
    use super::*;

    fn reference_kikuchi(spin: f64) -> Vec<Complex64> {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../tests/data/reference/kikuchi_fig6.json"
        );
        let text = std::fs::read_to_string(path).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let case = v["damped_whirl"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["spin"].as_f64() == Some(spin))
            .unwrap()
            .clone();
        case["lam"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Complex64::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect()
    }

    /// The contour-integral search (the fallback of the predicted path, which every public
    /// call now takes first) still finds the 40-digit Kikuchi eigenvalues, with the count.
    #[test]
    fn contour_integral_fallback_matches_the_40_digit_reference() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../rotors/kikuchi-three-disk.toml"
        );
        let rotor = Rotor::from_file(path).unwrap();
        let region = DampedRegion::up_to(1700.0);
        let sol = search(&rotor, 1000.0, &region, |_| true, &[region.max_frequency]).unwrap();
        let expect = reference_kikuchi(1000.0);
        assert_eq!(sol.counted, sol.eigenvalues.len());
        assert!(sol.eigenvalues.len() >= expect.len());
        for (g, e) in sol.eigenvalues.iter().zip(&expect) {
            let err = (g.lambda - e).norm() / e.norm();
            assert!(err < 1e-9, "{} vs {e}: {err:e}", g.lambda);
        }
        // The fast path gives the same eigenvalues with far fewer evaluations of K.
        let fast = eigenvalues_in(&rotor, 1000.0, &region).unwrap();
        assert_eq!(fast.eigenvalues.len(), sol.eigenvalues.len());
        assert!(fast.evaluations < sol.evaluations / 2);
    }

    /// The strip fallback at spin 0 of Nelson-McVaugh on skew fluid-film bearings: the region
    /// reported is the region counted (argument principle over it, padded as searched), and
    /// its first eigenvalues are those of the converged FE model there, the heavily damped
    /// mode near `2054 + 5489i` rad/s (above the band of its own strip) among them.
    #[test]
    fn strip_fallback_reports_the_region_it_counted() {
        use crate::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../rotors/nelson-mcvaugh-skew.toml"
        );
        let rotor = Rotor::from_file(path).unwrap();
        let count = 10;
        let mut tops = vec![DAMPED_FIRST_GUESS];
        while tops[tops.len() - 1] < DAMPED_SEARCH_LIMIT {
            tops.push(2.0 * tops[tops.len() - 1]);
        }
        let region = DampedRegion::up_to(DAMPED_FIRST_GUESS);
        let more = |f: &[(Complex64, usize)]| f.iter().map(|x| x.1).sum::<usize>() < count;
        let sol = search(&rotor, 0.0, &region, more, &tops).unwrap();
        let reg = sol.region;
        let fe = |n| fe_damped(&FeModel::new(&rotor, &Mesh::Uniform(n)).unwrap(), 0.0).unwrap();
        let (fine, coarse): (Vec<Complex64>, Vec<Complex64>) = (fe(12), fe(8));
        let mut inside: Vec<Complex64> =
            fine.iter().copied().filter(|f| reg.contains(*f)).collect();
        inside.sort_by(|a, b| a.re.total_cmp(&b.re));
        assert_eq!(inside.len(), sol.eigenvalues.len(), "FE {inside:?}");
        for (f, e) in inside.iter().zip(&sol.eigenvalues) {
            let d = coarse
                .iter()
                .map(|c| (c - f).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                (e.lambda - f).norm() <= 2.0 * d + 1e-10 * f.norm(),
                "{} vs FE {f}",
                e.lambda
            );
        }
        assert!(inside
            .iter()
            .any(|f| (f - Complex64::new(2054.0, 5490.0)).norm() < 5.0));
        let rect = Rectangle {
            re_lo: reg.min_frequency * (1.0 - 2.0 * PAD),
            re_hi: reg.max_frequency * (1.0 + PAD),
            im_lo: -reg.max_growth - PAD * reg.max_frequency,
            im_hi: reg.max_decay + PAD * reg.max_frequency,
        };
        let mut k = DampedStiffness::new(&rotor, 0.0).unwrap();
        let winding =
            super::super::contour::winding_number(&mut k, &rect.corners(), Vec::new()).unwrap();
        assert_eq!(winding, sol.counted);
    }
}

//! The self-check of a polished root: the global matrix must be more singular there than
//! next to it.
//!
//! The count certifies that a root lies in the isolating interval (and, after polishing,
//! within 1e-9 relative of the reported number); this check certifies the number by a
//! different quantity. For a Hermitian `K(p)` the smallest eigenvalue modulus
//! `sigma(p) = min |eig K(p)|` (over the free DOFs) is estimated by inverse iteration (the
//! residual `||K v||` of the converged unit vector `v` is an upper bound on it and equal to it
//! at convergence). Near a simple root `p*`, `sigma(p) ~ |p - p*|`: the reported root must be a
//! strict local minimum of `sigma` against its neighbours `x (1 -+ step)`, i.e.
//! `sigma(x) / min(sigma(x (1 - step)), sigma(x (1 + step))) < MAX_RATIO = 1`, which places
//! it within `step / 2` (5e-7 relative) of the minimum; or, where `sigma` is too flat near
//! its rounding floor to show a minimum (roots above ~1e6 rad/s of stiff rotors),
//! `sigma(x) <= MAX_RELATIVE_SIGMA ||K(x)||_F`. The root solver measures the neighbours only
//! where the second test fails ([`Neighbours::IfNeeded`]: the same roots pass, at two solves
//! a root instead of four; on Nelson-McVaugh every root of a Campbell diagram passes the
//! second test with `sigma / ||K||_F <= 5e-18`). A well-conditioned root, polished to
//! ~1e-13, gives ratios of 1e-6 to 1e-9; a ratio just below 1 occurs where another
//! eigenvalue of similar size is nearly constant (stiff high-frequency modes). Roots closer
//! together than a step (or multiple roots, isolated only to rounding) get closer neighbours.

use super::count::{BranchForm, Counter};
use crate::assembly::{is_fixed, BlockTridiagonal, ComplexForm, PlaneForm};
use crate::linalg::band_lu::BandLu;
use crate::linalg::null_vector::null_vectors;
use num_complex::Complex64;

/// Relative distances of the neighbours from the root, tried in turn until no other root lies
/// between them and the root (by the count).
pub const NEIGHBOUR_STEPS: [f64; 3] = [1e-6, 1e-8, 1e-10];

/// `sigma(root) / min(sigma(below), sigma(above))` must be below this: the root is a strict
/// local minimum of the smallest eigenvalue modulus.
pub const MAX_RATIO: f64 = 1.0;

/// The largest `sigma(root) / ||K(root)||_F` that passes on its own: the matrix at the root
/// is within this relative distance of a singular one (the root is an exact root of a
/// problem perturbed by 1e-10 relative), even where `sigma` is too flat to show a minimum.
pub const MAX_RELATIVE_SIGMA: f64 = 1e-10;

/// What the check measured at a root.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RootCheck {
    /// `sigma(root) / min(sigma(below), sigma(above))` [-]; `None` where the neighbours were
    /// not measured because the root passed on [`Self::relative`] alone
    /// ([`Neighbours::IfNeeded`]).
    pub ratio: Option<f64>,
    /// `sigma(root) / ||K(root)||_F` [-].
    pub relative: f64,
}

impl RootCheck {
    /// Whether the root passes: a strict local minimum of `sigma`, or singular to
    /// [`MAX_RELATIVE_SIGMA`].
    pub fn passes(&self) -> bool {
        self.ratio.is_some_and(|r| r < MAX_RATIO) || self.relative <= MAX_RELATIVE_SIGMA
    }
}

/// When the neighbours of a root are measured. The check passes when `sigma` has a strict
/// local minimum at the root *or* the root is singular to [`MAX_RELATIVE_SIGMA`]; both
/// settings accept exactly the same roots, [`Self::IfNeeded`] only skips measuring the first
/// condition when the second holds (two inverse-iteration solves and two residuals a root,
/// factorisations too where no kept neighbours are given).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Neighbours {
    /// Always measure the ratio (tests that look at it).
    #[cfg(test)]
    Always,
    /// Only when the root does not pass on its relative singularity alone.
    IfNeeded,
}

/// A root check and, when it was measured with the block `LDL^H` (the fast path), the unit
/// null vector of `K(root)` it found (the mode shape of a simple root).
#[derive(Debug, Clone)]
pub(crate) struct Checked {
    /// What was measured.
    pub check: RootCheck,
    /// The inverse-iteration vector at the root (free DOFs; fixed DOFs zero).
    pub vector: Option<Vec<Complex64>>,
}

/// The check of the root `x` isolated in `(lo, hi)`, where the count is `below_count` and
/// `above_count`,
/// with the neighbours `x (1 -+ step)` at the first of [`NEIGHBOUR_STEPS`] where the count
/// still shows exactly those values (no other root, e.g. of a close pair, in between). `Err`
/// says what could not be evaluated.
///
/// Measured first by inverse iteration on the block `LDL^H` of the count (a few times
/// cheaper than the banded LU, and its vector at the root is the mode shape); a root that
/// does not pass that way, or where it cannot be factorised, is measured again with the
/// banded LU with partial pivoting, whose verdict is final.
#[cfg(test)]
pub(crate) fn check_root(
    c: &mut Counter,
    x: f64,
    below: (f64, usize),
    above: (f64, usize),
) -> Result<Checked, String> {
    check_root_with(c, x, below, above, None, Neighbours::Always)
}

/// The relative distances from the root that given neighbours (see [`check_root_with`]) must
/// keep: far enough that `sigma` there is well above its rounding floor at the root, close
/// enough that a strict minimum places the root within `1e-6` relative of the minimum of
/// `sigma` (half the larger distance).
pub const GIVEN_NEIGHBOUR_DISTANCES: (f64, f64) = (1e-8, 2e-6);

/// As [`check_root`], but on the fast path the neighbours are `given = (below, above)` (no
/// other root between them: their counts are `below_count` and `above_count`) when both lie
/// on their side of `x` at relative distances within [`GIVEN_NEIGHBOUR_DISTANCES`]; their
/// factorisations may have been kept by the polisher ([`Counter::stash_current`]), so the
/// check costs no factorisation there. The banded-LU re-check keeps its own neighbours.
pub(crate) fn check_root_with(
    c: &mut Counter,
    x: f64,
    below: (f64, usize),
    above: (f64, usize),
    given: Option<(f64, f64)>,
    neighbours: Neighbours,
) -> Result<Checked, String> {
    let (near, far) = GIVEN_NEIGHBOUR_DISTANCES;
    let given = given.filter(|&(b, a)| {
        let (db, da) = ((x - b) / x, (a - x) / x);
        (near..=far).contains(&db) && (near..=far).contains(&da)
    });
    if let Some((check, v)) = check_root_ldl(c, x, below, above, given, neighbours) {
        if check.passes() {
            return Ok(Checked {
                check,
                vector: Some(v),
            });
        }
    }
    Ok(Checked {
        check: check_root_band(c, x, below, above)?,
        vector: None,
    })
}

/// Inverse-iteration solves at the root from a generic start, and at a neighbour from the
/// root's vector (already within `step` of the neighbour's, so one solve reduces the other
/// eigenvectors' share by `sigma(neighbour) / gap`). Two at the root: each reduces the other
/// eigenvectors' share by `sigma(root) / gap` (~1e-10 at a polished root), and a vector not
/// yet converged only raises the residual, i.e. makes the check stricter, never looser.
const ROOT_SOLVES: usize = 2;
const NEIGHBOUR_SOLVES: usize = 1;

fn check_root_ldl(
    c: &mut Counter,
    x: f64,
    (lo, below_count): (f64, usize),
    (hi, above_count): (f64, usize),
    given: Option<(f64, f64)>,
    neighbours: Neighbours,
) -> Option<(RootCheck, Vec<Complex64>)> {
    let rotor = c.rotor();
    let fixed: Vec<bool> = match c.branch().form {
        BranchForm::Plane => (0..4 * rotor.node_count())
            .map(|i| is_fixed::<4, PlaneForm>(rotor, i / 4, i % 4))
            .collect(),
        _ => (0..2 * rotor.node_count())
            .map(|i| is_fixed::<2, ComplexForm>(rotor, i / 2, i % 2))
            .collect(),
    };
    // The last evaluation of the polisher is within a few ulps of the root: its factors do.
    let v = inverse_iteration(c, x, 1e-12, start_vector(&fixed), ROOT_SOLVES, &fixed)?;
    let (at, norm) = c.residual(x, &v, &fixed, true).ok()?;
    if !(at.is_finite() && norm.is_finite()) {
        return None;
    }
    let relative = if norm > 0.0 { at / norm } else { f64::INFINITY };
    if neighbours == Neighbours::IfNeeded && relative <= MAX_RELATIVE_SIGMA {
        return Some((
            RootCheck {
                ratio: None,
                relative,
            },
            v,
        ));
    }
    let mut ratio = f64::INFINITY;
    let pairs: Vec<(f64, f64)> = match given {
        Some(pair) => vec![pair],
        None => NEIGHBOUR_STEPS
            .iter()
            .map(|step| (x * (1.0 - step), x * (1.0 + step)))
            .collect(),
    };
    for (below, above) in pairs {
        let isolated = given.is_some()
            || (below > lo && above < hi)
            || (c.count(below).ok() == Some(below_count)
                && c.count(above).ok() == Some(above_count));
        let mut side = f64::INFINITY;
        for p in [below, above] {
            let w = inverse_iteration(c, p, 0.0, v.clone(), NEIGHBOUR_SOLVES, &fixed)?;
            side = side.min(c.residual(p, &w, &fixed, false).ok()?.0);
        }
        ratio = if side == 0.0 {
            f64::INFINITY
        } else {
            at / side
        };
        if isolated {
            break;
        }
    }
    Some((
        RootCheck {
            ratio: Some(ratio),
            relative,
        },
        v,
    ))
}

/// `solves` steps of inverse iteration on `K(p)` with the block `LDL^H` (of the last
/// evaluation, if within `rel` relative of `p`), each scaled to a unit vector with the
/// fixed DOFs zero.
fn inverse_iteration(
    c: &mut Counter,
    p: f64,
    rel: f64,
    mut v: Vec<Complex64>,
    solves: usize,
    fixed: &[bool],
) -> Option<Vec<Complex64>> {
    for _ in 0..solves {
        c.solve_near(p, rel, &mut v)?;
        for (z, &f) in v.iter_mut().zip(fixed) {
            if f {
                *z = Complex64::new(0.0, 0.0);
            }
        }
        if !crate::linalg::null_vector::scale_to_unit(&mut v) {
            return None;
        }
    }
    Some(v)
}

/// The start vector of [`null_vectors`] (all free DOFs excited, deterministic).
fn start_vector(fixed: &[bool]) -> Vec<Complex64> {
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64) / ((1u64 << 53) as f64) + 0.5
    };
    fixed
        .iter()
        .map(|&f| {
            if f {
                Complex64::new(0.0, 0.0)
            } else {
                Complex64::new(next(), next() - 1.0)
            }
        })
        .collect()
}

/// The check by the banded LU with partial pivoting (see [`check_root`]).
fn check_root_band(
    c: &mut Counter,
    x: f64,
    (lo, below_count): (f64, usize),
    (hi, above_count): (f64, usize),
) -> Result<RootCheck, String> {
    let (at, norm) = smallest_eigenvalue(c, x)?;
    let mut ratio = f64::INFINITY;
    for step in NEIGHBOUR_STEPS {
        let (below, above) = (x * (1.0 - step), x * (1.0 + step));
        // Inside the isolating interval `(lo, hi)` there is no other root; outside, the
        // count says.
        let isolated = (below > lo && above < hi)
            || (c.count(below).ok() == Some(below_count)
                && c.count(above).ok() == Some(above_count));
        let side = smallest_eigenvalue(c, below)?
            .0
            .min(smallest_eigenvalue(c, above)?.0);
        ratio = if side == 0.0 {
            f64::INFINITY
        } else {
            at / side
        };
        if isolated {
            break;
        }
    }
    Ok(RootCheck {
        ratio: Some(ratio),
        relative: if norm > 0.0 { at / norm } else { f64::INFINITY },
    })
}

/// `(||K(p) v||, ||K(p)||_F)` for the unit inverse-iteration vector `v` of `K(p)` (fixed DOFs
/// excluded): the smallest eigenvalue modulus of the Hermitian `K(p)` and the matrix norm.
fn smallest_eigenvalue(c: &mut Counter, p: f64) -> Result<(f64, f64), String> {
    let rotor = c.rotor();
    let nodes = rotor.node_count();
    match c.branch().form {
        BranchForm::Plane => {
            let k = c
                .matrix_plane(p)
                .map_err(|e| e.to_string())?
                .ok_or("internal: no real-plane matrix")?;
            let mut lu = BandLu::new::<4>(nodes);
            residual_of_null_vector(k, &mut lu, |i| {
                is_fixed::<4, PlaneForm>(rotor, i / 4, i % 4)
            })
        }
        _ => {
            let k = c
                .matrix_complex(p)
                .map_err(|e| e.to_string())?
                .ok_or("internal: no complex matrix")?;
            let mut lu = BandLu::new::<2>(nodes);
            residual_of_null_vector(k, &mut lu, |i| {
                is_fixed::<2, ComplexForm>(rotor, i / 2, i % 2)
            })
        }
    }
}

fn residual_of_null_vector<const N: usize>(
    k: &BlockTridiagonal<N>,
    lu: &mut BandLu,
    fixed: impl Fn(usize) -> bool,
) -> Result<(f64, f64), String> {
    let v = null_vectors(k, lu, 1, &fixed).map_err(|e| e.to_string())?;

    let v = &v[0];
    let mut r = vec![Complex64::new(0.0, 0.0); v.len()];
    k.mul_vec(v, &mut r);
    let norm = r
        .iter()
        .enumerate()
        .filter(|(i, _)| !fixed(*i))
        .map(|(_, z)| z.norm_sqr())
        .sum::<f64>()
        .sqrt();
    if norm.is_finite() {
        Ok((norm, k.frobenius_norm()))
    } else {
        Err("the matrix-vector product overflowed".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::*;
    use crate::roots::count::{Branch, Spin};
    use std::f64::consts::PI;

    /// A pinned-pinned Euler-Bernoulli shaft: critical speeds `(n pi / L)^2 sqrt(EI / (rho A))`.
    #[test]
    fn small_at_a_root_and_order_one_elsewhere() {
        let m = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let el = ShaftElement::new(1.0, 0.05, 0.0, m, None, BeamTheory::EulerBernoulli).unwrap();
        let (area, inertia) = (el.area(), el.second_moment());
        let support = |node| Support {
            node,
            kind: SupportKind::Pinned,
        };
        let rotor = Rotor::new(
            "pp",
            vec![el],
            vec![],
            vec![],
            vec![support(0), support(1)],
            vec![],
        )
        .unwrap();
        let root = |n: f64| (n * PI).powi(2) * (2.1e11 * inertia / (7800.0 * area)).sqrt();
        let mut c = Counter::new(
            &rotor,
            Branch {
                form: BranchForm::ComplexForward,
                spin: Spin::Synchronous,
            },
        );
        let (w1, w2) = (root(1.0), root(2.0));
        let at_root = check_root(&mut c, w1, (0.0, 0), (f64::INFINITY, 1))
            .unwrap()
            .check
            .ratio
            .unwrap();
        assert!(at_root < 1e-6, "ratio at the closed-form root: {at_root:e}");
        let between = 0.5 * (w1 + w2);
        let off_check = check_root(&mut c, between, (w1, 1), (w2, 1)).unwrap().check;
        assert!(!off_check.passes());
        let off = off_check.ratio.unwrap();
        assert!(off > MAX_RATIO, "ratio between roots: {off:e}");
        // A number 1e-4 (or 1e-5) relative off the root is rejected too: one neighbour is
        // closer to the root.
        let close_check = check_root(&mut c, w1 * (1.0 + 1e-4), (w1, 1), (w2, 1))
            .unwrap()
            .check;
        assert!(!close_check.passes());
        let close = close_check.ratio.unwrap();
        assert!(close > MAX_RATIO, "ratio 1e-4 off the root: {close:e}");
        let closer_check = check_root(&mut c, w1 * (1.0 - 1e-5), (0.0, 0), (0.99 * w1, 0))
            .unwrap()
            .check;
        assert!(!closer_check.passes());
        let closer = closer_check.ratio.unwrap();
        assert!(closer > MAX_RATIO, "ratio 1e-5 off the root: {closer:e}");
    }
}

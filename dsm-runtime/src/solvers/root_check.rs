//! The self-check of a polished root: the global matrix must be (nearly) singular there and
//! clearly less singular next to it.
//!
//! The count certifies that a root lies in the isolating interval; this check certifies the
//! number reported for it. For a Hermitian `K(p)` the smallest eigenvalue modulus
//! `sigma(p) = min |eig K(p)|` (over the free DOFs) is estimated by inverse iteration (the
//! residual `||K v||` of the converged unit vector `v` is an upper bound on it and equal to it
//! at convergence). A simple root `p*` gives `sigma(p) ~ |p - p*|`, so with the root polished
//! to ~1e-13 relative and the neighbours `1e-6` relative away, `sigma(root) / sigma(neighbour)`
//! is ~1e-7; a wrong number gives a ratio near 1. [`MAX_RATIO`] sits far between.

use super::band_lu::BandLu;
use super::count::{BranchForm, Counter};
use super::null_vector::null_vectors;
use crate::assembly::{is_fixed, BlockTridiagonal, ComplexForm, PlaneForm};
use num_complex::Complex64;

/// Relative distance of the neighbours from the root (clipped to the isolating interval).
pub const NEIGHBOUR_STEP: f64 = 1e-6;

/// Largest accepted `sigma(root) / min(sigma(below), sigma(above))`.
pub const MAX_RATIO: f64 = 1e-2;

/// `sigma(root) / min(sigma(below), sigma(above))` for the root `x` isolated in `(lo, hi)`,
/// with the neighbours `x (1 -+ NEIGHBOUR_STEP)` moved inside `(lo, hi)` (halfway to the
/// end) when the interval is narrower. `Err` says what could not be evaluated.
pub(crate) fn singularity_ratio(c: &mut Counter, x: f64, lo: f64, hi: f64) -> Result<f64, String> {
    let below = (x * (1.0 - NEIGHBOUR_STEP)).max(0.5 * (x + lo));
    let above = (x * (1.0 + NEIGHBOUR_STEP)).min(0.5 * (x + hi));
    let at = smallest_eigenvalue(c, x)?;
    let mut side = f64::INFINITY;
    for p in [below, above] {
        if p > 0.0 && p != x {
            side = side.min(smallest_eigenvalue(c, p)?);
        }
    }
    if side == 0.0 {
        // The neighbour is singular too: no evidence that `x` is the root.
        return Ok(f64::INFINITY);
    }
    Ok(at / side)
}

/// `||K(p) v||` for the unit inverse-iteration vector `v` of `K(p)` (fixed DOFs excluded):
/// the smallest eigenvalue modulus of the Hermitian `K(p)`.
fn smallest_eigenvalue(c: &mut Counter, p: f64) -> Result<f64, String> {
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
) -> Result<f64, String> {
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
        Ok(norm)
    } else {
        Err("the matrix-vector product overflowed".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::*;
    use crate::solvers::count::{Branch, Spin};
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
        let at_root = singularity_ratio(&mut c, w1, 0.5 * w1, 1.5 * w1).unwrap();
        assert!(at_root < 1e-4, "ratio at the closed-form root: {at_root:e}");
        let between = 0.5 * (w1 + w2);
        let off = singularity_ratio(&mut c, between, w1, w2).unwrap();
        assert!(off > MAX_RATIO, "ratio between roots: {off:e}");
        // A number 1e-4 relative off the root is rejected too.
        let close = singularity_ratio(&mut c, w1 * (1.0 + 1e-4), w1, w2).unwrap();
        assert!(close > MAX_RATIO, "ratio 1e-4 off the root: {close:e}");
    }
}

//! Cheap predictions of the damped eigenvalues: a coarse finite-element model of the rotor,
//! reduced onto its lowest undamped planar modes, solved as a small dense state-space
//! problem.
//!
//! Why: the exact search needs starting points and the size of its region. A predicted
//! eigenvalue is only a starting point of the exact polishing on the dynamic stiffness and
//! a hint where to put the contour: neither the eigenvalues reported nor their completeness
//! depend on it (the argument principle on the exact characteristic function certifies
//! them). A poor or missing prediction costs time, never a wrong answer.
//!
//! The modal basis is the lowest modes of the planar problem (mean of the two bearing
//! directions' stiffness, no damping, no gyroscopics), used for both planes; the damped,
//! gyroscopic, cross-coupled model is projected onto it. The cost is a dense symmetric
//! eigenproblem of the size of one plane and a dense state-space eigenproblem four times
//! the number of modes kept.

use crate::fe::{FeModel, Mesh};
use crate::model::Rotor;
use nalgebra::{DMatrix, SymmetricEigen};
use num_complex::Complex64;

/// Finite elements over the whole shaft length at least (each rotor element gets one
/// finite element or more, in proportion to its length).
const SHAFT_ELEMENTS: f64 = 8.0;

/// QR sweeps allowed a matrix order in the dense eigensolvers (LAPACK allows 30; converged
/// problems here take a few).
pub(crate) const ITERATIONS_PER_ORDER: usize = 100;

/// Predicted damped eigenvalues `lambda` [rad/s] (motion `exp(i lambda t)`) with
/// `Re lambda > 0`, ascending in `Re lambda`, from `modes` planar modes (at least); `None`
/// when the coarse model cannot be built (it is only a guess: the caller then searches
/// without it).
pub(crate) fn predicted_eigenvalues(
    rotor: &Rotor,
    spin: f64,
    modes: usize,
) -> Option<Vec<Complex64>> {
    predicted_eigenvalues_with(&mut PredictionCache::default(), rotor, spin, modes)
}

/// What the predictions of one rotor at successive spins share: the coarse model, and the
/// modal basis of the last planar problem, reused while that problem is the same to the
/// bit (bearings whose direct stiffness does not change with speed), so the predictions
/// are those made afresh.
#[derive(Default)]
pub(crate) struct PredictionCache {
    model: Option<FeModel>,
    basis: Option<PlanarBasis>,
}

/// The planar stiffness and mass, the number of modes and their mass-normalised shapes.
type PlanarBasis = (DMatrix<f64>, DMatrix<f64>, usize, DMatrix<f64>);

/// [`predicted_eigenvalues`] with what earlier predictions of the same rotor left in
/// `cache` (a cache serves one rotor only).
pub(crate) fn predicted_eigenvalues_with(
    cache: &mut PredictionCache,
    rotor: &Rotor,
    spin: f64,
    modes: usize,
) -> Option<Vec<Complex64>> {
    if cache.model.is_none() {
        let total: f64 = rotor.elements.iter().map(|e| e.length).sum();
        if !(total.is_finite() && total > 0.0) {
            return None;
        }
        let counts: Vec<usize> = rotor
            .elements
            .iter()
            .map(|e| ((e.length * SHAFT_ELEMENTS / total).ceil() as usize).max(1))
            .collect();
        cache.model = Some(FeModel::new(rotor, &Mesh::PerElement(counts)).ok()?);
    }
    let model = cache.model.as_ref()?;
    let form = model.real_plane_form(spin);
    let dofs = &form.dofs;
    // The x-plane DOFs (X, a) and their y-plane twins (Y, b): supports hold both planes.
    let x: Vec<usize> = (0..dofs.len()).filter(|&i| dofs[i] % 4 < 2).collect();
    let y: Vec<usize> = (0..dofs.len()).filter(|&i| dofs[i] % 4 >= 2).collect();
    if x.len() != y.len() || x.is_empty() || x.iter().zip(&y).any(|(&a, &b)| dofs[b] != dofs[a] + 2)
    {
        return None;
    }
    let p = x.len();
    let kp = DMatrix::from_fn(p, p, |i, j| {
        0.25 * (form.stiffness[(x[i], x[j])]
            + form.stiffness[(x[j], x[i])]
            + form.stiffness[(y[i], y[j])]
            + form.stiffness[(y[j], y[i])])
    });
    let mp = DMatrix::from_fn(p, p, |i, j| form.mass[(x[i], x[j])]);
    let r = modes.max(1).min(p);
    let phi = match &cache.basis {
        Some((k0, m0, r0, phi)) if *k0 == kp && *m0 == mp && *r0 == r => phi.clone(),
        _ => {
            let phi = planar_modes(&kp, &mp, r)?;
            cache.basis = Some((kp, mp, r, phi.clone()));
            phi
        }
    };
    // Basis of both planes: [phi 0; 0 phi] on (x, y).
    let n = dofs.len();
    let mut basis = DMatrix::zeros(n, 2 * r);
    for j in 0..r {
        for i in 0..p {
            basis[(x[i], j)] = phi[(i, j)];
            basis[(y[i], r + j)] = phi[(i, j)];
        }
    }
    let bt = basis.transpose();
    let kr = &bt * &form.stiffness * &basis;
    let mr = &bt * &form.mass * &basis;
    let dr = &bt * (&form.damping + &form.gyroscopic * spin) * &basis;
    let lu = mr.lu();
    let mk = lu.solve(&kr)?;
    let md = lu.solve(&dr)?;
    // s^2 q + s Mr^-1 Dr q + Mr^-1 Kr q = 0 with s = i lambda.
    let q = 2 * r;
    let mut state = DMatrix::zeros(2 * q, 2 * q);
    for i in 0..q {
        state[(i, q + i)] = 1.0;
        for j in 0..q {
            state[(q + i, j)] = -mk[(i, j)];
            state[(q + i, q + j)] = -md[(i, j)];
        }
    }
    if state.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let mut out: Vec<Complex64> =
        nalgebra::Schur::try_new(state, f64::EPSILON, ITERATIONS_PER_ORDER * 2 * q)?
            .complex_eigenvalues()
            .iter()
            .map(|s| -Complex64::i() * s)
            .filter(|l| l.re > 0.0 && l.re.is_finite() && l.im.is_finite())
            .collect();
    out.sort_by(|a, b| a.re.total_cmp(&b.re));
    Some(out)
}

/// The lowest `r` modes of the planar problem `(kp - w^2 mp) phi = 0`, mass-normalised.
fn planar_modes(kp: &DMatrix<f64>, mp: &DMatrix<f64>, r: usize) -> Option<DMatrix<f64>> {
    let p = kp.nrows();
    let l = mp.clone().cholesky()?.l();
    let lk = l.solve_lower_triangular(kp)?;
    let mut a = l.solve_lower_triangular(&lk.transpose())?;
    a = (&a + a.transpose()) * 0.5;
    // Bounded iterations: nalgebra's `new` iterates without limit and never returns on some
    // badly scaled input (a guess is not worth a hang).
    let eig = SymmetricEigen::try_new(a, f64::EPSILON, ITERATIONS_PER_ORDER * p)?;
    let mut order: Vec<usize> = (0..p).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let vecs = DMatrix::from_fn(p, r, |i, j| eig.eigenvectors[(i, order[j])]);
    l.transpose().solve_upper_triangular(&vecs)
}

// The tests read the shipped rotor files.
#[cfg(all(test, feature = "io"))]
mod tests {
    use super::*;

    /// The predictions of the Nelson-McVaugh rotor at 2000 rad/s are within 1e-3 relative (observed 2e-4 to 4e-4)
    /// of its exact damped eigenvalues (the converged values of the damped search, listed
    /// in `docs/damped.md`'s benchmark, independent of this model).
    #[test]
    fn nelson_mcvaugh_predictions_are_close() {
        let rotor = Rotor::from_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../rotors/nelson-mcvaugh.toml"
        ))
        .unwrap();
        let exact = [
            Complex64::new(1436.274940863, 39.622480879),
            Complex64::new(1723.133806578, 33.208031301),
            Complex64::new(4130.741024196, 442.516509324),
            Complex64::new(4973.938475546, 334.301779368),
            Complex64::new(6737.077942461, 716.729474812),
            Complex64::new(8067.569188852, 739.515524194),
            Complex64::new(12292.41336169, 131.018187459),
            Complex64::new(12549.69183682, 173.295540286),
        ];
        let p = predicted_eigenvalues(&rotor, 2000.0, 12).unwrap();
        for e in exact {
            let best = p
                .iter()
                .map(|z| (z - e).norm() / e.norm())
                .fold(f64::INFINITY, f64::min);
            assert!(best < 1e-3, "{e}: nearest prediction {best:e} off");
        }
    }
}

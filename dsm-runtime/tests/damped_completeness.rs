//! Completeness and accuracy of the damped eigenvalue search on random rotors: every damped
//! eigenvalue in a region matches, one to one, an eigenvalue of the independent state-space
//! finite-element model (`fe::damped_eigenvalues`, Nelson elements, shares no
//! formula with the dynamic stiffness kernels) where that model has converged.
//!
//! The rotors: one to four elements of random theory and section, disks, two bearings (or a
//! bearing and a pinned support) that are damped and isotropic, anisotropic or cross-coupled
//! (`kxy != kyx`: such rotors may be unstable, eigenvalues with growth), at random nodes, at a
//! random spin. The region `DampedRegion::up_to(W)` is placed with `W` in a clear gap of the FE
//! frequencies below which both FE meshes (8 and 16 elements a shaft element) agree, and only
//! eigenvalues clear of the region's other edges are required on both sides.

mod common;

use common::Rng;

use dsm_runtime::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
use dsm_runtime::*;
use dsm_runtime::{damped_eigenvalues, DampedRegion};
use num_complex::Complex64;
use proptest::prelude::*;

/// A random damped rotor and a spin [rad/s].
fn random_rotor(seed: u64) -> (Rotor, f64) {
    let mut g = Rng(seed ^ 0x2545_F491_4F6C_DD1D);
    for _ in 0..3 {
        g.unit();
    }
    let (elements, disks) = common::random_shaft(&mut g, 4);
    let nodes = elements.len() + 1;
    let kind = g.below(3);
    let bearing = |g: &mut Rng, node: usize| {
        let k = g.log_range(1e5, 1e8);
        let c = g.log_range(50.0, 3e3);
        let coefficients = match kind {
            0 => BearingCoefficients {
                kxx: k,
                kyy: k,
                cxx: c,
                cyy: c,
                ..Default::default()
            },
            1 => BearingCoefficients {
                kxx: k,
                kyy: k * g.range(0.2, 1.0),
                cxx: c,
                cyy: c * g.range(0.3, 1.0),
                ..Default::default()
            },
            _ => BearingCoefficients {
                kxx: k,
                kyy: k * g.range(0.3, 1.0),
                kxy: k * g.range(-0.5, 0.5),
                kyx: k * g.range(-0.5, 0.5),
                cxx: c,
                cyy: c * g.range(0.3, 1.0),
                cxy: c * g.range(-0.2, 0.2),
                cyx: c * g.range(-0.2, 0.2),
            },
        };
        Bearing::constant(node, coefficients).unwrap()
    };
    let (bearings, supports) = common::random_holders(&mut g, nodes, bearing);
    let spin = if g.unit() < 0.2 {
        0.0
    } else {
        g.range(0.0, 3000.0)
    };
    let rotor = Rotor::new("random", elements, disks, bearings, supports, vec![]).unwrap();
    (rotor, spin)
}

/// FE damped eigenvalues (`Re >= 0`), ascending in frequency.
fn fe(rotor: &Rotor, spin: f64, per_element: usize) -> Vec<Complex64> {
    fe_damped(
        &FeModel::new(rotor, &Mesh::Uniform(per_element)).unwrap(),
        spin,
    )
    .unwrap()
}

/// The nearest of `set` to `z`, and its distance.
fn nearest(set: &[Complex64], z: Complex64) -> (Complex64, f64) {
    set.iter()
        .map(|&w| (w, (w - z).norm()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((Complex64::new(f64::NAN, f64::NAN), f64::INFINITY))
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 32,
        rng_seed: common::rotor_seed(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn damped_eigenvalues_match_a_converged_fe_model(seed in any::<u64>()) {
        let (rotor, spin) = random_rotor(seed);
        let fine = fe(&rotor, spin, 16);
        let coarse = fe(&rotor, spin, 8);
        // Converged: every FE eigenvalue up to here has a coarse twin within 1e-5.
        let converged: Vec<(Complex64, f64)> = fine
            .iter()
            .map(|&f| (f, nearest(&coarse, f).1 / f.norm()))
            .take_while(|&(_, d)| d < 1e-5)
            .collect();
        // W in a gap of 2 % after at most the 6th converged frequency (above the first).
        let Some(top) = (1..converged.len().min(6)).rev().find(|&m| {
            converged[m].0.re > converged[m - 1].0.re * 1.04
        }) else {
            return Ok(());
        };
        let w = 0.5 * (converged[top - 1].0.re + converged[top].0.re);
        let region = DampedRegion::up_to(w);
        let sol = damped_eigenvalues(&rotor, spin, &region)
            .map_err(|e| TestCaseError::fail(format!("{e} (spin {spin}, {rotor:?})")))?;
        let found: Vec<Complex64> = sol
            .eigenvalues
            .iter()
            .flat_map(|e| std::iter::repeat_n(e.lambda, e.multiplicity))
            .collect();
        // `counted` is over the searched (padded) rectangles, which also hold what lies just
        // outside the region.
        prop_assert!(found.len() <= sol.counted);
        // Clear of the region's lower-frequency and decay / growth edges by 5 %.
        let clear = |z: Complex64| {
            z.re > 1.05 * region.min_frequency
                && z.im < 0.95 * region.max_decay
                && z.im > -0.95 * region.max_growth
        };
        for &(f, d) in &converged[..top] {
            if !clear(f) {
                continue;
            }
            let tol = (2e-6f64).max(8.0 * d) * f.norm();
            let (z, dist) = nearest(&found, f);
            prop_assert!(
                dist <= tol,
                "FE eigenvalue {f} (spin {spin}): nearest found {z} at {dist:e} > {tol:e}\n{rotor:?}"
            );
        }
        for &z in &found {
            let (f, dist) = nearest(&fine, z);
            if !clear(z) {
                continue;
            }
            let d = nearest(&coarse, f).1;
            let tol = (2e-6f64).max(8.0 * d) * z.norm();
            prop_assert!(
                dist <= tol,
                "found {z} (spin {spin}): nearest FE {f} at {dist:e} > {tol:e}\n{rotor:?}"
            );
        }
        // One to one: as many found as converged FE eigenvalues below W, clear of the edges.
        let fe_count = converged[..top].iter().filter(|&&(f, _)| clear(f)).count();
        let dsm_count = found.iter().filter(|&&z| clear(z)).count();
        prop_assert_eq!(dsm_count, fe_count, "found {:?}, FE {:?}", found, &converged[..top]);
    }
}

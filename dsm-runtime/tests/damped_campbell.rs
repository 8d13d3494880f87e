//! Damped Campbell diagrams and damped critical speeds against the converged state-space
//! finite-element model (`fe::damped_eigenvalues`, Nelson elements with damping
//! and gyroscopics; no formula shared with the dynamic stiffness kernels), on
//! `kikuchi-cross-coupled.toml` (speed-proportional cross-coupling) and
//! `kikuchi-skew-fluid-film.toml` (skew fluid-film coefficients at both bearings).
//!
//! The FE model's own error at each eigenvalue is estimated from two meshes (8 and 12 FE
//! elements a DSM element; it converges like h^4 here, so the error of the finer is about a
//! quarter of their difference): every tracked point must agree with the finer one to twice
//! that difference (plus 1e-10 relative).
#![cfg(feature = "io")]

use dsm_runtime::analyses::damped::contour::{winding_number, Rectangle};
use dsm_runtime::analyses::damped::DampedStiffness;
use dsm_runtime::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
use dsm_runtime::{damped_campbell, damped_critical_speeds, DampedCampbellQuery, Rotor};
use num_complex::Complex64;

fn rotor(name: &str) -> Rotor {
    Rotor::from_file(format!("{}/../rotors/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn fe(rotor: &Rotor, spin: f64, n: usize) -> Vec<Complex64> {
    fe_damped(&FeModel::new(rotor, &Mesh::Uniform(n)).unwrap(), spin).unwrap()
}

fn nearest(set: &[Complex64], z: Complex64) -> (Complex64, f64) {
    set.iter()
        .map(|&w| (w, (w - z).norm()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap()
}

/// The FE eigenvalue nearest `z` at `spin` and the FE's own error bound there.
fn fe_at(rotor: &Rotor, spin: f64, z: Complex64) -> (Complex64, f64) {
    let (fine, coarse) = (fe(rotor, spin, 12), fe(rotor, spin, 8));
    let (f, _) = nearest(&fine, z);
    let (_, d) = nearest(&coarse, f);
    (f, 2.0 * d + 1e-10 * f.norm())
}

fn check(name: &str, to: f64) {
    let rotor = rotor(name);
    let spins = DampedCampbellQuery::spins_between(0.0, to, 12);
    let modes = 4;
    let query = DampedCampbellQuery::new(spins.clone(), modes).orders(&[0.5, 1.0, 2.0]);
    let diagram = damped_campbell(&rotor, &query).unwrap();
    assert!(diagram.modes.len() >= modes);
    let mut worst = 0.0f64;
    for (i, &spin) in spins.iter().enumerate() {
        let (fine, coarse) = (fe(&rotor, spin, 12), fe(&rotor, spin, 8));
        // Every tracked point at this spin against the FE model, each FE eigenvalue used by
        // as many points as its multiplicity at most (no mode counted twice, none lost).
        let mut used: Vec<Complex64> = Vec::new();
        for m in &diagram.modes {
            let Some(p) = m.points.iter().find(|p| p.spin == spin) else {
                continue;
            };
            let z = p.eigenvalue.lambda;
            let (f, dist) = nearest(&fine, z);
            let (_, d) = nearest(&coarse, f);
            let tol = 2.0 * d + 1e-10 * f.norm();
            worst = worst.max(dist / tol);
            assert!(
                dist <= tol,
                "{name} spin {spin}: {z} vs FE {f}: {dist:e} > {tol:e}"
            );
            used.push(f);
        }
        for f in &used {
            let uses = used.iter().filter(|g| *g == f).count();
            let mult = fine
                .iter()
                .filter(|g| (*g - f).norm() < 1e-7 * f.norm())
                .count();
            assert!(
                uses <= mult.max(1),
                "{name} spin {spin}: FE {f} used {uses} times"
            );
        }
        // The lowest `modes` at this spin are covered by tracked modes.
        let lowest: usize = diagram.solutions[i]
            .eigenvalues
            .iter()
            .map(|e| e.multiplicity)
            .sum();
        assert!(lowest >= modes);
        // The argument-principle count of the region up to halfway to the next FE eigenvalue
        // above the last one reported equals the number reported.
        let sol = &diagram.solutions[i];
        let last = sol.eigenvalues.last().unwrap().lambda;
        let next = fine
            .iter()
            .filter(|f| f.re > last.re * (1.0 + 1e-4))
            .map(|f| f.re)
            .fold(f64::INFINITY, f64::min);
        let rect = Rectangle {
            re_lo: sol.region.min_frequency,
            re_hi: 0.5 * (last.re + next),
            im_lo: -sol.region.max_growth,
            im_hi: sol.region.max_decay,
        };
        let mut k = DampedStiffness::new(&rotor, spin).unwrap();
        let counted = winding_number(&mut k, &rect.corners(), Vec::new()).unwrap();
        assert_eq!(
            counted,
            lowest,
            "{name} spin {spin}: {:?} in {rect:?}, FE {:?}",
            sol.eigenvalues
                .iter()
                .map(|e| (e.lambda, e.multiplicity))
                .collect::<Vec<_>>(),
            &fine[..8.min(fine.len())]
        );
    }
    println!("{name}: tracked points vs FE: worst {worst:.3} of the FE's error bound");
    // Damped critical speeds: at each, Re lambda = order spin, and the FE eigenvalue of the
    // mode there has the same frequency and log decrement to the FE's accuracy.
    let criticals = damped_critical_speeds(&rotor, &query).unwrap();
    assert_eq!(criticals, diagram.critical_speeds);
    assert!(
        criticals.iter().any(|c| c.order == 1.0),
        "{name}: no 1X crossing"
    );
    for c in &criticals {
        let z = c.eigenvalue.lambda;
        assert!((z.re - c.order * c.spin).abs() <= 1e-10 * z.norm());
        let (f, tol) = fe_at(&rotor, c.spin, z);
        let gap = (f.re - c.order * c.spin).abs();
        assert!(
            gap <= tol,
            "{name}: crossing {} x{}: FE {f}, {gap:e} > {tol:e}",
            c.spin,
            c.order
        );
        let ld_fe = 2.0 * std::f64::consts::PI * f.im / f.re;
        let ld_tol = 2.0 * std::f64::consts::PI * tol / f.re * 2.0;
        assert!((c.log_decrement() - ld_fe).abs() <= ld_tol);
        println!(
            "{name}: x{} at {:.9} rad/s, {} ({:.3}), log dec {:.6} (FE {:.6}), zeta {:.6}, {}",
            c.order,
            c.spin,
            c.whirl,
            c.forward_fraction,
            c.log_decrement(),
            ld_fe,
            c.damping_ratio(),
            c.eigenvalue.stability.name()
        );
    }
}

#[test]
fn damped_campbell_of_the_cross_coupled_rotor_matches_fe() {
    check("kikuchi-cross-coupled.toml", 1200.0);
}

#[test]
fn damped_campbell_of_the_skew_fluid_film_rotor_matches_fe() {
    check("kikuchi-skew-fluid-film.toml", 1200.0);
}

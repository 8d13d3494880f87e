//! Damped whirl eigenvalues of a rotor whose shaft carries a torque (docs/theory.md section
//! 13): the dynamic stiffness method with the torque kernels against the converged
//! state-space finite-element model with the same torque (`fe::torque_stiffness` through
//! Eq. 31). Reads the shipped Kikuchi rotor file: needs the `io` feature.
#![cfg(feature = "io")]

use dsm_runtime::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
use dsm_runtime::{damped_eigenvalues, DampedRegion, Rotor};
use num_complex::Complex64;
use std::path::Path;

fn kikuchi_with_torque(torque: f64) -> Rotor {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rotors/kikuchi-three-disk.toml");
    let rotor = Rotor::from_file(path).expect("rotor file");
    let mut parts = rotor.into_parts();
    for e in &mut parts.elements {
        *e = e.with_torque(torque).expect("finite torque");
    }
    parts.build().expect("rotor")
}

fn lowest(rotor: &Rotor, spin: f64) -> Vec<Complex64> {
    let sol = damped_eigenvalues(rotor, spin, &DampedRegion::up_to(1700.0)).expect("damped");
    sol.eigenvalues.iter().map(|e| e.lambda).collect()
}

#[test]
fn damped_eigenvalues_with_torque_match_the_refined_fe_model() {
    // A tenth of Greenhill's buckling torque 2 pi EJ/L of the 0.8 m span.
    let ej = 2.07e11 * std::f64::consts::PI * 0.04f64.powi(4) / 64.0;
    let torque = 0.1 * 2.0 * std::f64::consts::PI * ej / 0.8;
    let spin = 400.0;
    let rotor = kikuchi_with_torque(torque);
    let dsm = lowest(&rotor, spin);
    assert!(dsm.len() >= 4, "{dsm:?}");
    let fe =
        |n| fe_damped(&FeModel::new(&rotor, &Mesh::Uniform(n)).expect("fe"), spin).expect("fe");
    let (coarse, fine) = (fe(12), fe(24));
    let nearest = |set: &[Complex64], l: &Complex64| {
        set.iter()
            .map(|f| (f - l).norm() / l.norm())
            .fold(f64::INFINITY, f64::min)
    };
    let plain = lowest(&kikuchi_with_torque(0.0), spin);
    for (k, l) in dsm.iter().take(4).enumerate() {
        let (c, f) = (nearest(&coarse, l), nearest(&fine, l));
        // Converging to the exact value as the mesh is refined (the torque's work on the
        // quadratic rotation field converges at h^2), and close on the fine mesh.
        assert!(
            f < 1e-5 && f < c / 3.0,
            "mode {k}: {l}: FE 12 {c:.2e}, FE 24 {f:.2e}"
        );
        // The torque moves the eigenvalue by far more than the agreement.
        let moved = (l - plain[k]).norm() / l.norm();
        assert!(
            moved > 10.0 * f,
            "mode {k}: torque moved it by {moved:.2e} only"
        );
    }
}

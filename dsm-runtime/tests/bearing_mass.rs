//! Bearing mass coefficients: an isotropic, uncoupled bearing mass `mxx = myy = m` at a node is
//! exactly a disk of mass `m` without rotary inertia there (both add `-lambda^2 m` to the
//! node's translations), in every analysis; an anisotropic one against the finite-element model.
//! Reads the shipped Kikuchi rotor file: needs the `io` feature.
#![cfg(feature = "io")]

use dsm_runtime::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
use dsm_runtime::{
    critical_speeds, first_damped_eigenvalues, unbalance_response, whirl_speeds, Bearing,
    BearingCoefficients, BearingMass, BearingMassLaw, CriticalError, CriticalQuery, Disk, Rotor,
    RotorParts,
};

fn kikuchi() -> Rotor {
    Rotor::from_file(format!(
        "{}/../rotors/kikuchi-three-disk.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

/// Kikuchi's rotor with a mass `m` [kg] (isotropic) on its first bearing, and the same rotor
/// with a disk of mass `m`, no inertia, at that node instead; `extra` cross terms on the
/// bearing's mass.
fn pair(m: f64, damping: f64) -> (Rotor, Rotor) {
    let mut with_mass: RotorParts = kikuchi().into_parts();
    let mut with_disk = with_mass.clone();
    for p in [&mut with_mass, &mut with_disk] {
        for b in &mut p.bearings {
            let c = BearingCoefficients {
                cxx: damping,
                cyy: damping,
                ..b.at(0.0)
            };
            *b = Bearing::constant(b.node, c).unwrap();
        }
    }
    let node = with_mass.bearings[0].node;
    with_mass.bearings[0] = with_mass.bearings[0]
        .clone()
        .with_mass(BearingMassLaw::Constant(BearingMass {
            mxx: m,
            myy: m,
            ..Default::default()
        }))
        .unwrap();
    with_disk.disks.push(Disk::new(node, m, 0.0, 0.0).unwrap());
    (with_mass.build().unwrap(), with_disk.build().unwrap())
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1e-300)
}

#[test]
fn an_isotropic_bearing_mass_is_a_disk_without_inertia() {
    let (mass, disk) = pair(7.5, 0.0);
    // Critical speeds (the certified count).
    let a = critical_speeds(&mass, CriticalQuery::First(6)).unwrap();
    let b = critical_speeds(&disk, CriticalQuery::First(6)).unwrap();
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert!(close(x.speed, y.speed, 1e-12), "{} vs {}", x.speed, y.speed);
    }
    // Whirl speeds at a spin.
    let a = whirl_speeds(&mass, 400.0, CriticalQuery::First(6)).unwrap();
    let b = whirl_speeds(&disk, 400.0, CriticalQuery::First(6)).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert!(close(x.speed, y.speed, 1e-12), "{} vs {}", x.speed, y.speed);
    }
    // The unbalance response.
    for w in [150.0, 600.0, 1500.0] {
        let (ra, rb) = (
            unbalance_response(&mass, w).unwrap(),
            unbalance_response(&disk, w).unwrap(),
        );
        for (p, q) in ra.nodes.iter().zip(&rb.nodes) {
            assert!((p.x - q.x).norm() <= 1e-10 * q.x.norm().max(1e-12), "{w}");
            assert!((p.y - q.y).norm() <= 1e-10 * q.y.norm().max(1e-12), "{w}");
        }
    }
}

#[test]
fn damped_eigenvalues_with_bearing_mass_match_the_disk_and_the_fe_model() {
    let (mass, disk) = pair(7.5, 800.0);
    let a = first_damped_eigenvalues(&mass, 300.0, 4, 100.0, 1e5).unwrap();
    let b = first_damped_eigenvalues(&disk, 300.0, 4, 100.0, 1e5).unwrap();
    for (x, y) in a.eigenvalues.iter().zip(&b.eigenvalues) {
        assert!(
            (x.lambda - y.lambda).norm() < 1e-9 * y.lambda.norm(),
            "{x:?} {y:?}"
        );
    }
    // An anisotropic, coupled mass: against the converged FE model.
    let mut p = kikuchi().into_parts();
    for b in &mut p.bearings {
        let c = BearingCoefficients {
            cxx: 800.0,
            cyy: 600.0,
            ..b.at(0.0)
        };
        *b = Bearing::constant(b.node, c)
            .unwrap()
            .with_mass(BearingMassLaw::Constant(BearingMass {
                mxx: 5.0,
                mxy: 1.0,
                myx: -0.5,
                myy: 3.0,
            }))
            .unwrap();
    }
    let r = p.build().unwrap();
    let dsm = first_damped_eigenvalues(&r, 300.0, 4, 100.0, 1e5).unwrap();
    let fe = FeModel::new(&r, &Mesh::Uniform(12)).unwrap();
    let fe_l = fe_damped(&fe, 300.0).unwrap();
    for e in &dsm.eigenvalues {
        let nearest = fe_l
            .iter()
            .map(|l| (l - e.lambda).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-5 * e.lambda.norm(),
            "{:?}: {nearest}",
            e.lambda
        );
    }
    // The undamped count refuses a mass the node could not carry.
    let e = critical_speeds(&r, CriticalQuery::First(2)).unwrap_err();
    assert!(
        matches!(e, CriticalError::NonSymmetricBearingMass { .. }),
        "{e}"
    );
}

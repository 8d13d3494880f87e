//! Unit tests of assembly: structure, symmetry, and the equivalence of the two formulations.

use super::*;
use crate::model::*;
use num_complex::Complex64;

pub(crate) fn steel() -> Material {
    Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap()
}

/// A three-element rotor with a disk, two bearings and an unbalance.
pub(crate) fn test_rotor(bearing: BearingCoefficients, theory: BeamTheory) -> Rotor {
    let m = steel();
    let els = vec![
        ShaftElement::new(0.2, 0.05, 0.0, m, None, theory).unwrap(),
        ShaftElement::new(0.3, 0.06, 0.02, m, None, theory).unwrap(),
        ShaftElement::new(0.25, 0.05, 0.0, m, None, theory).unwrap(),
    ];
    let disks = vec![Disk::new(2, 8.0, 0.03, 0.055).unwrap()];
    let bearings = vec![
        Bearing::constant(0, bearing).unwrap(),
        Bearing::constant(3, bearing).unwrap(),
    ];
    let unb = vec![Unbalance::new(2, 2e-4, 0.3).unwrap()];
    Rotor::new("test", els, disks, bearings, vec![], unb).unwrap()
}

pub(crate) fn isotropic_damped() -> BearingCoefficients {
    BearingCoefficients {
        kxx: 2e7,
        kyy: 2e7,
        kxy: 3e6,
        kyx: -3e6,
        cxx: 900.0,
        cyy: 900.0,
        cxy: 150.0,
        cyx: -150.0,
    }
}

pub(crate) fn anisotropic_symmetric_undamped() -> BearingCoefficients {
    BearingCoefficients {
        kxx: 2e7,
        kyy: 1e7,
        kxy: -4e6,
        kyx: -4e6,
        ..Default::default()
    }
}

#[test]
fn form_follows_bearing_isotropy() {
    let iso = test_rotor(isotropic_damped(), BeamTheory::Timoshenko);
    let aniso = test_rotor(anisotropic_symmetric_undamped(), BeamTheory::Timoshenko);
    assert_eq!(Form::for_rotor(&iso), Form::Complex);
    assert_eq!(Form::for_rotor(&aniso), Form::RealPlane);
}

#[test]
fn undamped_symmetric_bearings_give_hermitian_plane_matrix() {
    let r = test_rotor(anisotropic_symmetric_undamped(), BeamTheory::Timoshenko);
    for &(l, w) in &[(800.0, 800.0), (-650.0, 650.0), (1500.0, 300.0)] {
        let k = GlobalMatrix::assembled(&r, l, w).unwrap();
        assert!(k.is_hermitian(1e-13), "lambda {l} omega {w}");
        // Gyroscopic terms make it complex, so it must not be merely real symmetric.
        let d = k.to_dense();
        assert!(d.iter().any(|z| z.im.abs() > 1e-6 * z.norm().max(1.0)));
    }
}

#[test]
fn damped_plane_matrix_is_not_hermitian() {
    let mut b = anisotropic_symmetric_undamped();
    b.cxx = 1e3;
    let r = test_rotor(b, BeamTheory::Timoshenko);
    assert!(!GlobalMatrix::assembled(&r, 800.0, 800.0)
        .unwrap()
        .is_hermitian(1e-10));
}

#[test]
fn complex_form_without_cross_coupling_is_real_symmetric() {
    let b = BearingCoefficients {
        kxx: 2e7,
        kyy: 2e7,
        ..Default::default()
    };
    let r = test_rotor(b, BeamTheory::Rayleigh);
    let k = GlobalMatrix::assembled(&r, 900.0, 900.0).unwrap();
    assert_eq!(k.form(), Form::Complex);
    let d = k.to_dense();
    assert!(d.iter().all(|z| z.im == 0.0));
    assert!(k.is_hermitian(1e-14));
}

/// For isotropic bearings the real-plane matrix acting on a pure forward motion `X = Z`,
/// `Y = -iZ` must give the complex-form loads `F_X = (K Z)`, `F_Y = -i (K Z)`: this checks the
/// element DOF mapping, the disk gyroscopic signs and `k = kxx - i kxy`, `c = cxx - i cxy`.
#[test]
fn plane_form_reduces_to_complex_form_for_isotropic_bearings() {
    for theory in BeamTheory::ALL {
        let r = test_rotor(isotropic_damped(), theory);
        let (lam, om) = (730.0, 730.0);
        let kc = GlobalMatrix::assembled(&r, lam, om).unwrap();
        let mut kp = GlobalMatrix::new(&r, Form::RealPlane);
        kp.assemble(&r, lam, om).unwrap();
        let nodes = r.node_count();
        let z: Vec<Complex64> = (0..2 * nodes)
            .map(|k| {
                Complex64::new(1.0 + 0.1 * k as f64, 0.5 - 0.07 * k as f64)
                    * if k % 2 == 0 { 1e-4 } else { 1e-3 }
            })
            .collect();
        let mut fc = vec![Complex64::new(0.0, 0.0); 2 * nodes];
        kc.mul_vec(&z, &mut fc);
        let mut q = vec![Complex64::new(0.0, 0.0); 4 * nodes];
        for n in 0..nodes {
            q[4 * n] = z[2 * n];
            q[4 * n + 1] = z[2 * n + 1];
            q[4 * n + 2] = -Complex64::i() * z[2 * n];
            q[4 * n + 3] = -Complex64::i() * z[2 * n + 1];
        }
        let mut fp = vec![Complex64::new(0.0, 0.0); 4 * nodes];
        kp.mul_vec(&q, &mut fp);
        let scale = fc.iter().fold(0.0f64, |m, f| m.max(f.norm()));
        for n in 0..nodes {
            for d in 0..2 {
                let f = fc[2 * n + d];
                assert!(
                    (fp[4 * n + d] - f).norm() <= 1e-12 * scale,
                    "{theory} node {n} dof {d}"
                );
                assert!(
                    (fp[4 * n + 2 + d] + Complex64::i() * f).norm() <= 1e-12 * scale,
                    "{theory} node {n} dof {d}"
                );
            }
        }
    }
}

#[test]
fn supports_become_identity_rows() {
    let m = steel();
    let els = vec![
        ShaftElement::new(0.6, 0.02, 0.0, m, None, BeamTheory::Timoshenko).unwrap(),
        ShaftElement::new(0.3, 0.02, 0.0, m, None, BeamTheory::Timoshenko).unwrap(),
    ];
    let sup = vec![
        Support {
            node: 0,
            kind: SupportKind::Pinned,
        },
        Support {
            node: 2,
            kind: SupportKind::Clamped,
        },
    ];
    let r = Rotor::new("s", els, vec![], vec![], sup, vec![]).unwrap();
    let kc = GlobalMatrix::assembled(&r, 300.0, 300.0).unwrap();
    let mut kp = GlobalMatrix::new(&r, Form::RealPlane);
    kp.assemble(&r, 300.0, 300.0).unwrap();
    let one = Complex64::new(1.0, 0.0);
    for (k, fixed) in [(&kc, vec![0usize, 4, 5]), (&kp, vec![0, 2, 8, 9, 10, 11])] {
        let d = k.to_dense();
        for &f in &fixed {
            for j in 0..k.dim() {
                let e = if j == f {
                    one
                } else {
                    Complex64::new(0.0, 0.0)
                };
                assert_eq!(d[(f, j)], e);
                assert_eq!(d[(j, f)], e);
            }
        }
        // The free slope at the pinned node is not touched.
        assert!(d[(1, 1)].norm() > 1.0);
    }
}

#[test]
fn bad_speed_and_wrong_storage_are_errors() {
    let r = test_rotor(isotropic_damped(), BeamTheory::Timoshenko);
    let mut k = GlobalMatrix::new(&r, Form::Complex);
    assert!(matches!(
        k.assemble(&r, f64::NAN, 1.0),
        Err(AssemblyError::NonFiniteSpeed { .. })
    ));
    let mut small = GlobalMatrix::Complex(BlockTridiagonal::zeros(2));
    assert!(matches!(
        small.assemble(&r, 1.0, 1.0),
        Err(AssemblyError::SizeMismatch { .. })
    ));
}

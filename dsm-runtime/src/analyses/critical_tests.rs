//! Unit tests of the critical-speed solver against closed forms and on its error cases.

use super::critical::*;
use crate::model::*;
use crate::results::*;
use approx::assert_relative_eq;
use std::f64::consts::PI;

fn steel() -> Material {
    Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap()
}

fn shaft(lengths: &[f64], theory: BeamTheory) -> Vec<ShaftElement> {
    lengths
        .iter()
        .map(|&l| ShaftElement::new(l, 0.03, 0.0, steel(), None, theory).unwrap())
        .collect()
}

fn pinned(node: usize) -> Support {
    Support {
        node,
        kind: SupportKind::Pinned,
    }
}

fn clamped(node: usize) -> Support {
    Support {
        node,
        kind: SupportKind::Clamped,
    }
}

/// `omega_n = (n pi / L)^2 sqrt(EJ / rhoA)` for a pinned-pinned Euler-Bernoulli beam.
fn pinned_pinned(n: usize, length: f64, el: &ShaftElement) -> f64 {
    let s = el.section_constants();
    (n as f64 * PI / length).powi(2) * (s.ej / s.rho_a).sqrt()
}

#[test]
fn pinned_pinned_euler_bernoulli_shaft_in_unequal_elements() {
    let lengths = [0.17, 0.5, 0.33];
    let els = shaft(&lengths, BeamTheory::EulerBernoulli);
    let r = Rotor::new(
        "pp",
        els.clone(),
        vec![],
        vec![],
        vec![pinned(0), pinned(3)],
        vec![],
    )
    .unwrap();
    let fwd = critical_speeds(&r, CriticalQuery::First(12).direction(Direction::Forward)).unwrap();
    assert_eq!(fwd.len(), 12);
    for (k, c) in fwd.iter().enumerate() {
        assert_eq!(c.index, k + 1);
        assert_relative_eq!(
            c.speed,
            pinned_pinned(k + 1, 1.0, &els[0]),
            max_relative = 1e-12
        );
    }
    // No gyroscopic terms: backward equals forward; both together, each twice.
    let both = critical_speeds(&r, CriticalQuery::Below(fwd[3].speed * 1.001)).unwrap();
    assert_eq!(both.len(), 8);
    for pair in both.chunks(2) {
        assert_relative_eq!(pair[0].speed, pair[1].speed, max_relative = 1e-13);
        assert_eq!(pair[0].index, pair[1].index);
        let mut classes = [pair[0].whirl, pair[1].whirl];
        classes.sort_by_key(|c| c.name());
        assert_eq!(classes, [WhirlClass::Backward, WhirlClass::Forward]);
    }
}

#[test]
fn mode_shape_is_the_exact_sine_inside_the_elements() {
    let els = shaft(&[0.3, 0.45, 0.25], BeamTheory::EulerBernoulli);
    let r = Rotor::new(
        "pp",
        els,
        vec![],
        vec![],
        vec![pinned(0), pinned(3)],
        vec![],
    )
    .unwrap();
    let c = critical_speeds(&r, CriticalQuery::First(3).direction(Direction::Forward)).unwrap();
    let mode = &c[2].mode;
    let pts = mode.along(&r, 7).unwrap();
    assert_eq!(pts.len(), 3 * 7 + 1);
    // Forward circular whirl: X real up to a common phase, |Y| = |X|, major = |X|.
    let amp = |x: f64| (3.0 * PI * x).sin();
    // Normalised at the nodes (0, 0.3, 0.75, 1 m), not at the interior maximum.
    let top = [0.3, 0.75]
        .iter()
        .map(|&x| amp(x).abs())
        .fold(0.0, f64::max);
    for p in &pts {
        let expect = amp(p.position).abs() / top;
        assert!(
            (p.value.orbit().major - expect).abs() < 1e-9,
            "at {}: {} vs {expect}",
            p.position,
            p.value.orbit().major
        );
        assert!(p.value.orbit().backward.norm() < 1e-12);
    }
    assert_eq!(mode.whirl(), WhirlClass::Forward);
}

#[test]
fn a_double_root_of_the_plane_form_appears_twice() {
    // Pinned-pinned shaft of two equal elements with an anisotropic bearing at the middle:
    // the antisymmetric modes do not move the middle node, so x and y share their frequency.
    let els = shaft(&[0.4, 0.4], BeamTheory::EulerBernoulli);
    let b = BearingCoefficients {
        kxx: 3e6,
        kyy: 1e6,
        ..Default::default()
    };
    let r = Rotor::new(
        "double",
        els.clone(),
        vec![],
        vec![Bearing::constant(1, b).unwrap()],
        vec![pinned(0), pinned(2)],
        vec![],
    )
    .unwrap();
    let w2 = pinned_pinned(2, 0.8, &els[0]);
    let roots = critical_speeds(&r, CriticalQuery::Below(w2 * 1.01)).unwrap();
    let at: Vec<_> = roots
        .iter()
        .filter(|c| (c.speed / w2 - 1.0).abs() < 1e-12)
        .collect();
    assert_eq!(
        at.len(),
        2,
        "{:?}",
        roots.iter().map(|c| c.speed).collect::<Vec<_>>()
    );
    assert_eq!(at[1].index, at[0].index + 1);
    // Below it: the first mode in x and in y (stiffened differently by the bearing).
    assert_eq!(roots.len(), 4);
    assert!(roots[0].speed < roots[1].speed && roots[1].speed < w2);
}

#[test]
fn clamped_element_roots_are_counted_by_j0_alone() {
    // One element clamped at both ends: every global DOF is fixed, K is the identity, and the
    // critical speeds are the element's clamped-clamped roots, cos(x) cosh(x) = 1.
    let els = shaft(&[0.7], BeamTheory::EulerBernoulli);
    let r = Rotor::new(
        "cc",
        els.clone(),
        vec![],
        vec![],
        vec![clamped(0), clamped(1)],
        vec![],
    )
    .unwrap();
    let s = els[0].section_constants();
    let scale = (s.ej / (s.rho_a * s.l.powi(4))).sqrt();
    let betal = [
        4.730_040_744_862_704,
        7.853_204_624_095_838,
        10.995_607_838_001_67,
    ];
    let c = critical_speeds(&r, CriticalQuery::First(3).direction(Direction::Forward)).unwrap();
    for (c, x) in c.iter().zip(betal) {
        assert_relative_eq!(c.speed, x * x * scale, max_relative = 1e-12);
    }
}

#[test]
fn anisotropic_plane_roots_are_the_union_of_the_two_isotropic_planes() {
    // Without gyroscopic coupling (Euler-Bernoulli, no disks) and with kxy = 0 the x and y
    // planes are independent: the 8x8 roots are those of the 4x4 rotor with k = kxx and with
    // k = kyy, and every mode is a straight line (forward fraction 1/2).
    let els = shaft(&[0.2, 0.6, 0.2], BeamTheory::EulerBernoulli);
    let make = |kxx: f64, kyy: f64| {
        let b = BearingCoefficients {
            kxx,
            kyy,
            cxx: 50.0,
            ..Default::default()
        };
        Rotor::new(
            "b",
            els.clone(),
            vec![],
            vec![
                Bearing::constant(0, b).unwrap(),
                Bearing::constant(3, b).unwrap(),
            ],
            vec![],
            vec![],
        )
        .unwrap()
    };
    let aniso = critical_speeds(&make(4e6, 1e6), CriticalQuery::First(8)).unwrap();
    let mut union: Vec<f64> = [4e6, 1e6]
        .iter()
        .flat_map(|&k| {
            critical_speeds(
                &make(k, k),
                CriticalQuery::First(4).direction(Direction::Forward),
            )
            .unwrap()
        })
        .map(|c| c.speed)
        .collect();
    union.sort_by(f64::total_cmp);
    for (a, u) in aniso.iter().zip(&union) {
        assert_relative_eq!(a.speed, *u, max_relative = 1e-12);
        assert_relative_eq!(a.forward_fraction, 0.5, epsilon = 1e-9);
        assert_eq!(a.whirl, WhirlClass::Mixed);
    }
    assert!(matches!(
        critical_speeds(
            &make(4e6, 1e6),
            CriticalQuery::First(2).direction(Direction::Forward)
        ),
        Err(CriticalError::CoupledDirections)
    ));
}

#[test]
fn ranges_agree_with_first_n() {
    let els = shaft(&[0.25, 0.5], BeamTheory::Timoshenko);
    let disk = Disk::new(2, 5.0, 0.02, 0.035).unwrap();
    let r = Rotor::new(
        "o",
        els,
        vec![disk],
        vec![],
        vec![pinned(0), pinned(1)],
        vec![],
    )
    .unwrap();
    let first = critical_speeds(&r, CriticalQuery::First(9)).unwrap();
    let (a, b) = (0.5 * (first[2].speed + first[3].speed), first[7].speed);
    let between = critical_speeds(&r, CriticalQuery::Between(a, b)).unwrap();
    let expect: Vec<f64> = first[3..8].iter().map(|c| c.speed).collect();
    let got: Vec<f64> = between.iter().map(|c| c.speed).collect();
    assert_eq!(got.len(), expect.len(), "{got:?} vs {expect:?}");
    for (g, e) in got.iter().zip(&expect) {
        assert_relative_eq!(*g, *e, max_relative = 1e-13);
    }
    let below = critical_speeds(&r, CriticalQuery::Below(first[4].speed)).unwrap();
    assert_eq!(
        below.len(),
        5,
        "a root exactly at the bound is inside (0, w]"
    );
}

#[test]
fn whirl_speeds_at_zero_spin_pair_up_and_grow_apart_with_spin() {
    let els = shaft(&[0.3, 0.3], BeamTheory::Timoshenko);
    let disk = Disk::new(1, 8.0, 0.04, 0.08).unwrap();
    let r = Rotor::new(
        "s",
        els,
        vec![disk],
        vec![],
        vec![pinned(0), pinned(2)],
        vec![],
    )
    .unwrap();
    let w0 = whirl_speeds(&r, 0.0, CriticalQuery::First(6)).unwrap();
    for pair in w0.chunks(2) {
        assert_relative_eq!(pair[0].speed, pair[1].speed, max_relative = 1e-12);
    }
    let w = whirl_speeds(&r, 2000.0, CriticalQuery::First(6)).unwrap();
    let f1 = w
        .iter()
        .find(|x| x.whirl == WhirlClass::Forward && x.index == 1)
        .unwrap();
    let b1 = w
        .iter()
        .find(|x| x.whirl == WhirlClass::Backward && x.index == 1)
        .unwrap();
    assert!(f1.speed > w0[0].speed && b1.speed < w0[0].speed);
}

#[test]
fn rotors_without_a_certified_count_are_refused() {
    let els = shaft(&[0.5], BeamTheory::Timoshenko);
    let free = Rotor::new("free", els.clone(), vec![], vec![], vec![], vec![]).unwrap();
    assert!(matches!(
        critical_speeds(&free, CriticalQuery::First(1)),
        Err(CriticalError::RigidBodyModes { count: 4 })
    ));
    let hinge = Rotor::new(
        "hinge",
        els.clone(),
        vec![],
        vec![],
        vec![pinned(0)],
        vec![],
    )
    .unwrap();
    assert!(matches!(
        whirl_speeds(&hinge, 100.0, CriticalQuery::First(1)),
        Err(CriticalError::RigidBodyModes { count: 2 })
    ));
    let cross = BearingCoefficients {
        kxx: 1e6,
        kyy: 1e6,
        kxy: 2e5,
        kyx: -2e5,
        ..Default::default()
    };
    let r = Rotor::new(
        "cc",
        els.clone(),
        vec![],
        vec![
            Bearing::constant(0, cross).unwrap(),
            Bearing::constant(1, cross).unwrap(),
        ],
        vec![],
        vec![],
    )
    .unwrap();
    let e = critical_speeds(&r, CriticalQuery::First(1)).unwrap_err();
    assert!(matches!(
        e,
        CriticalError::NonSymmetricBearing { node: 0, .. }
    ));
    assert!(e.to_string().contains("damped"));
    let soft = BearingCoefficients {
        kxx: -1e5,
        kyy: -1e5,
        ..Default::default()
    };
    let r = Rotor::new(
        "neg",
        els.clone(),
        vec![],
        vec![Bearing::constant(1, soft).unwrap()],
        vec![pinned(0)],
        vec![],
    )
    .unwrap();
    assert!(matches!(
        critical_speeds(&r, CriticalQuery::First(1)),
        Err(CriticalError::StaticallyUnstable { .. })
    ));
    let ok = Rotor::new(
        "ok",
        els,
        vec![],
        vec![],
        vec![pinned(0), pinned(1)],
        vec![],
    )
    .unwrap();
    for q in [
        CriticalQuery::Below(-1.0),
        CriticalQuery::Between(5.0, 2.0),
        CriticalQuery::Below(f64::NAN),
    ] {
        assert!(matches!(
            critical_speeds(&ok, q),
            Err(CriticalError::InvalidQuery(_))
        ));
    }
    for q in [
        CriticalQuery::First(0),
        CriticalQuery::First(crate::analyses::MAX_ROOTS + 1),
    ] {
        assert!(matches!(
            critical_speeds(&ok, q),
            Err(CriticalError::InvalidQuery(_))
        ));
    }
    assert_eq!(
        critical_speeds(&ok, CriticalQuery::First(1)).unwrap().len(),
        1
    );
    assert!(whirl_speeds(&ok, f64::INFINITY, CriticalQuery::First(1)).is_err());
}

#[test]
fn speed_dependent_bearings_give_fixed_points_of_the_frozen_problem() {
    // Bearings stiffening with speed: each critical speed w* must be a critical speed of the
    // rotor with its bearings frozen at their w* values.
    let els = shaft(&[0.3, 0.4, 0.3], BeamTheory::Timoshenko);
    let disk = Disk::new(2, 6.0, 0.03, 0.05).unwrap();
    let at = |k: f64| BearingCoefficients {
        kxx: k,
        kyy: k,
        cxx: 200.0,
        cyy: 200.0,
        ..Default::default()
    };
    let table = |node| {
        Bearing::table(
            node,
            vec![0.0, 500.0, 5000.0],
            vec![at(2e5), at(1e6), at(4e6)],
        )
        .unwrap()
    };
    let r = Rotor::new(
        "table",
        els.clone(),
        vec![disk],
        vec![table(0), table(3)],
        vec![],
        vec![],
    )
    .unwrap();
    let roots = critical_speeds(&r, CriticalQuery::First(6)).unwrap();
    assert_eq!(roots.len(), 6);
    for c in &roots {
        let frozen = r.bearings[0].at(c.speed);
        let rf = Rotor::new(
            "frozen",
            els.clone(),
            vec![disk],
            vec![
                Bearing::constant(0, frozen).unwrap(),
                Bearing::constant(3, frozen).unwrap(),
            ],
            vec![],
            vec![],
        )
        .unwrap();
        let dir = if c.whirl == WhirlClass::Forward {
            Direction::Forward
        } else {
            Direction::Backward
        };
        let near = critical_speeds(
            &rf,
            CriticalQuery::Between(c.speed * (1.0 - 1e-9), c.speed * (1.0 + 1e-9)).direction(dir),
        )
        .unwrap();
        assert_eq!(
            near.len(),
            1,
            "{} rad/s is not a root of the frozen rotor",
            c.speed
        );
        assert_relative_eq!(near[0].speed, c.speed, max_relative = 1e-12);
    }
}

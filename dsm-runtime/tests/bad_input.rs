//! Every class of bad input at the library API is a typed error, never a panic or a number
//! (README, "What dsm guarantees"). The rotor-file classes are in `rotor_file.rs`; here: the constructors of the
//! model, the consistency of a rotor, and the queries of every analysis.

use dsm_runtime::*;
use dsm_runtime::{
    campbell, critical_speeds, sweep, sweep_parallel, unbalance_response, whirl_speeds,
    CriticalError, CriticalQuery, ResponseError, MAX_ROOTS, MAX_SPEED,
};

fn steel() -> Material {
    Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap()
}

fn element(length: f64) -> ShaftElement {
    ShaftElement::new(length, 0.03, 0.0, steel(), None, BeamTheory::Timoshenko).unwrap()
}

fn pinned(node: usize) -> Support {
    Support {
        node,
        kind: SupportKind::Pinned,
    }
}

/// A pinned-pinned two-element shaft with a disk and an unbalance at mid-span, undamped.
fn simple() -> Rotor {
    Rotor::new(
        "simple",
        vec![element(0.4), element(0.4)],
        vec![Disk::new(1, 5.0, 0.02, 0.04).unwrap()],
        vec![],
        vec![pinned(0), pinned(2)],
        vec![Unbalance::new(1, 1e-4, 0.0).unwrap()],
    )
    .unwrap()
}

fn field(e: InvalidValue) -> &'static str {
    e.field
}

#[test]
fn non_physical_quantities_in_the_constructors() {
    for (l, od, id) in [
        (0.0, 0.03, 0.0),
        (-1.0, 0.03, 0.0),
        (f64::NAN, 0.03, 0.0),
        (f64::INFINITY, 0.03, 0.0),
    ] {
        let e = ShaftElement::new(l, od, id, steel(), None, BeamTheory::Timoshenko).unwrap_err();
        assert_eq!(field(e), "length");
    }
    for od in [0.0, -0.03, f64::NAN] {
        let e = ShaftElement::new(0.5, od, 0.0, steel(), None, BeamTheory::Timoshenko).unwrap_err();
        assert_eq!(e.field, "od");
    }
    // id >= od, and a negative bore.
    for id in [0.03, 0.04, -0.01] {
        let e =
            ShaftElement::new(0.5, 0.03, id, steel(), None, BeamTheory::Timoshenko).unwrap_err();
        assert_eq!(e.field, "id");
    }
    for kappa in [0.0, -0.8, f64::NAN] {
        let e = ShaftElement::new(0.5, 0.03, 0.0, steel(), Some(kappa), BeamTheory::Timoshenko)
            .unwrap_err();
        assert_eq!(e.field, "kappa");
    }
    for nu in [-1.0, 0.5, 0.7, f64::NAN] {
        assert_eq!(
            Material::with_poisson(2e11, 7800.0, nu).unwrap_err().field,
            "nu"
        );
    }
    assert_eq!(
        Material::with_poisson(0.0, 7800.0, 0.3).unwrap_err().field,
        "E"
    );
    assert_eq!(
        Material::with_poisson(2e11, -1.0, 0.3).unwrap_err().field,
        "rho"
    );
    // G implying nu outside (-1, 0.5).
    assert_eq!(
        Material::with_shear_modulus(2e11, 7800.0, 5e10)
            .unwrap_err()
            .field,
        "G"
    );
    assert!(Disk::new(1, -1.0, 0.0, 0.0).is_err());
    assert!(Disk::new(1, 1.0, f64::NAN, 0.0).is_err());
    assert!(Disk::new(1, 1.0, 0.0, -0.1).is_err());
    assert!(Unbalance::new(1, -1e-4, 0.0).is_err());
    assert!(Unbalance::new(1, 1e-4, f64::INFINITY).is_err());
    let bad = BearingCoefficients {
        kxx: f64::NAN,
        ..Default::default()
    };
    assert_eq!(Bearing::constant(0, bad).unwrap_err().field, "kxx");
}

#[test]
fn speed_tables_unsorted_unequal_or_empty() {
    let c = BearingCoefficients {
        kxx: 1e6,
        kyy: 1e6,
        ..Default::default()
    };
    assert!(Bearing::table(0, vec![], vec![]).is_err());
    assert!(Bearing::table(0, vec![0.0, 100.0], vec![c]).is_err());
    assert!(Bearing::table(0, vec![100.0, 0.0], vec![c, c]).is_err());
    assert!(Bearing::table(0, vec![100.0, 100.0], vec![c, c]).is_err());
    assert!(Bearing::table(0, vec![0.0, f64::NAN], vec![c, c]).is_err());
    assert!(Bearing::table(0, vec![0.0, 100.0], vec![c, c]).is_ok());
}

#[test]
fn inconsistent_rotors() {
    assert_eq!(
        Rotor::new("none", vec![], vec![], vec![], vec![], vec![]),
        Err(RotorError::NoElements)
    );
    let e = Rotor::new(
        "far",
        vec![element(0.5)],
        vec![Disk::new(2, 1.0, 0.0, 0.0).unwrap()],
        vec![],
        vec![],
        vec![],
    )
    .unwrap_err();
    assert_eq!(
        e,
        RotorError::NodeOutOfRange {
            what: "disk",
            node: 2,
            last: 1
        }
    );
    let b = Bearing::constant(
        1,
        BearingCoefficients {
            kxx: 1e6,
            kyy: 1e6,
            ..Default::default()
        },
    )
    .unwrap();
    let e = Rotor::new(
        "both",
        vec![element(0.5)],
        vec![],
        vec![b],
        vec![pinned(0), pinned(1)],
        vec![],
    )
    .unwrap_err();
    assert_eq!(e, RotorError::SupportAndBearing { node: 1 });
    // A rotor edited after construction is checked again when it is built: an inconsistent
    // rotor never reaches an analysis.
    let mut edited = simple().into_parts();
    edited.bearings.push(Bearing {
        node: 0,
        law: BearingLaw::Constant(BearingCoefficients {
            kxx: 1e6,
            kyy: 1e6,
            ..Default::default()
        }),
        support: None,
        mass: Default::default(),
    });
    assert_eq!(
        edited.clone().build().unwrap_err(),
        RotorError::SupportAndBearing { node: 0 }
    );
    edited.bearings.clear();
    edited.elements.clear();
    assert_eq!(edited.build().unwrap_err(), RotorError::NoElements);
}

#[test]
fn free_free_rotor_has_rigid_body_modes_at_zero() {
    let free = Rotor::new(
        "free",
        vec![element(0.5), element(0.5)],
        vec![],
        vec![],
        vec![],
        vec![],
    )
    .unwrap();
    let e = critical_speeds(&free, CriticalQuery::First(3)).unwrap_err();
    assert_eq!(e, CriticalError::RigidBodyModes { count: 4 });
    let message = e.to_string();
    assert!(
        message.contains("4 rigid-body mode(s) at zero speed"),
        "{message}"
    );
    assert!(matches!(
        whirl_speeds(&free, 100.0, CriticalQuery::First(1)),
        Err(CriticalError::RigidBodyModes { count: 4 })
    ));
    assert!(matches!(
        campbell(&free, &[0.0, 100.0], 2),
        Err(CriticalError::RigidBodyModes { count: 4 })
    ));
}

#[test]
fn empty_reversed_or_absurd_queries() {
    let r = simple();
    let invalid = |q| matches!(critical_speeds(&r, q), Err(CriticalError::InvalidQuery(_)));
    for q in [
        CriticalQuery::First(0),
        CriticalQuery::First(MAX_ROOTS + 1),
        CriticalQuery::First(usize::MAX),
        CriticalQuery::Below(0.0),
        CriticalQuery::Below(-5.0),
        CriticalQuery::Below(f64::NAN),
        CriticalQuery::Below(f64::INFINITY),
        CriticalQuery::Below(2.0 * MAX_SPEED),
        CriticalQuery::Between(300.0, 100.0),
        CriticalQuery::Between(100.0, 100.0),
        CriticalQuery::Between(-1.0, 100.0),
    ] {
        assert!(invalid(q), "{q:?} accepted");
    }
    assert!(matches!(
        whirl_speeds(&r, f64::NAN, CriticalQuery::First(1)),
        Err(CriticalError::InvalidQuery(_))
    ));
    assert!(matches!(
        campbell(&r, &[], 2),
        Err(CriticalError::InvalidQuery(_))
    ));
    assert!(matches!(
        campbell(&r, &[0.0, 100.0], 0),
        Err(CriticalError::InvalidQuery(_))
    ));
    assert!(matches!(
        campbell(&r, &[0.0, f64::NAN], 2),
        Err(CriticalError::InvalidQuery(_))
    ));
}

#[test]
fn non_finite_speeds_and_missing_unbalance_in_the_response() {
    let r = simple();
    assert!(matches!(
        unbalance_response(&r, f64::NAN),
        Err(ResponseError::NonFiniteSpeed(_))
    ));
    assert!(matches!(
        unbalance_response(&r, f64::NEG_INFINITY),
        Err(ResponseError::NonFiniteSpeed(_))
    ));
    let s = sweep(&r, &[100.0, f64::INFINITY, 200.0]).unwrap();
    assert!(s.point(0).is_ok() && s.point(2).is_ok());
    assert!(matches!(s.point(1), Err(ResponseError::NonFiniteSpeed(_))));
    let mut none = r.clone().into_parts();
    none.unbalances.clear();
    let none = none.build().unwrap();
    assert_eq!(
        sweep_parallel(&none, &[100.0]).unwrap_err(),
        ResponseError::NoUnbalance
    );
}

/// The undamped rotor driven exactly at its critical speeds (as polished to the last bit):
/// a typed singular error naming the speed, never a number, infinity or NaN.
#[test]
fn undamped_rotor_driven_exactly_at_a_critical_speed() {
    let r = simple();
    let roots = critical_speeds(&r, CriticalQuery::First(4)).unwrap();
    assert!(!roots.is_empty());
    for c in roots
        .iter()
        .filter(|c| c.whirl == results::WhirlClass::Forward)
    {
        match unbalance_response(&r, c.speed) {
            Err(e @ ResponseError::NearlySingular { speed, .. })
            | Err(e @ ResponseError::Singular { speed, .. }) => {
                assert_eq!(speed, c.speed);
                assert!(e.to_string().contains(&format!("{}", c.speed)), "{e}");
            }
            other => panic!("at the critical speed {} rad/s: {other:?}", c.speed),
        }
        // Slightly off the root the answer is a (large) number, backward stable. Its residual
        // relative to the load is ~eps times the condition number, which grows like the
        // inverse distance to the root: 1e-6 off it is ~1e-10 (the floor of any f64 answer,
        // the rounding of q alone), so the 1e-10 bar is checked 1e-5 off.
        for (offset, bar) in [(1e-6, 1e-9), (1e-5, 1e-10)] {
            let near = unbalance_response(&r, c.speed * (1.0 + offset)).unwrap();
            assert!(near.backward_error < 1e-15, "{}", near.backward_error);
            assert!(near.residual < bar, "{offset}: {}", near.residual);
            assert!(near.nodes.iter().all(|n| n.orbit().major.is_finite()));
        }
    }
}

/// Regression: an absurd but valid rotor (a 50 um fibre 1.7 m long carrying a 2.5 kg disk on
/// 0.015 N/m bearings with 2.6e5 N s/m damping, stiffness indefinite) made nalgebra's
/// unbounded QR iteration in the eigenvalue prediction spin forever. Every dense eigensolver
/// now has an iteration limit: the search answers (here with a typed error) in milliseconds.
#[test]
fn absurd_damped_rotor_answers_instead_of_hanging() {
    use dsm_runtime::first_damped_eigenvalues;
    let m = Material::with_poisson(
        1.670_872_152_970_88e12,
        5.840284449789735,
        -0.2179457635918361,
    )
    .unwrap();
    let el = ShaftElement::new(
        1.684398333802302,
        5.281441178346937e-5,
        2.2854281231513624e-5,
        m,
        None,
        BeamTheory::Timoshenko,
    )
    .unwrap();
    let bc = BearingCoefficients {
        kxx: 0.015523462742434551,
        kxy: -0.026290424088569863,
        kyx: -0.026290424088569863,
        kyy: 0.010866423919704186,
        cxx: 256262.2119530226,
        cyy: 256262.2119530226,
        ..Default::default()
    };
    let rotor = Rotor::new(
        "fibre",
        vec![el; 2],
        vec![Disk::new(
            1,
            2.4888117671473857,
            0.5010473344903953,
            0.15387065373160586,
        )
        .unwrap()],
        vec![
            Bearing::constant(0, bc).unwrap(),
            Bearing::constant(2, bc).unwrap(),
        ],
        vec![],
        vec![],
    )
    .unwrap();
    // In a thread, so that a regression fails the test instead of hanging the suite.
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(first_damped_eigenvalues(
            &rotor,
            5.788447820709786e-5,
            2,
            10.0,
            1e9,
        ));
    });
    match rx.recv_timeout(std::time::Duration::from_secs(60)) {
        Ok(Ok(sol)) => {
            for e in &sol.eigenvalues {
                assert!(e.lambda.re.is_finite() && e.lambda.im.is_finite());
            }
        }
        Ok(Err(e)) => assert!(!e.to_string().is_empty()),
        Err(_) => panic!("first_damped_eigenvalues did not return within 60 s"),
    }
}

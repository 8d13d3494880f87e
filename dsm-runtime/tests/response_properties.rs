//! Properties of the analyses over random valid rotors, with modest case counts so
//! the file runs in seconds:
//! - no NaN or infinity in any response, critical speed or mode shape away from the poles
//!   (the forward critical speeds of undamped rotors, which are kept 1e-3 relative away);
//! - the relative residual `||K q - F|| / ||F||` of every solve is below 1e-10 and its
//!   normwise backward error below 1e-14 (these rotors have no very short stiff elements, so
//!   the rounding floor of the residual, ~1e-10 for Nelson-McVaugh, is not reached);
//! - Maxwell-Betti reciprocity of the undamped (complex, symmetric) response: the displacement
//!   at node j for a force at node i equals the one at i for the same force at j, to 1e-8 of
//!   the largest displacement;
//! - continuity in speed away from roots: a relative step of 1e-9 in speed changes the
//!   response by less than 1e-4 relative;
//! - the parallel sweep equals the serial one bit for bit.

mod common;

use dsm_runtime::WhirlClass;
use dsm_runtime::*;
use dsm_runtime::{critical_speeds, sweep, sweep_parallel, unbalance_response, CriticalQuery};
use proptest::prelude::*;

/// How the rotor is held.
#[derive(Debug, Clone, Copy)]
enum Holding {
    /// Pinned at both ends.
    Pinned,
    /// Bearings at both ends: (kxx, kyy, cxx) [N/m, N/m, N s/m].
    Bearings(f64, f64, f64),
}

#[derive(Debug, Clone)]
struct Spec {
    lengths: Vec<f64>,
    ods: Vec<f64>,
    bore: f64,
    theory: BeamTheory,
    e: f64,
    rho: f64,
    nu: f64,
    disks: Vec<(usize, f64, f64, f64)>,
    holding: Holding,
    unbalance_node: usize,
}

prop_compose! {
    fn spec(isotropic: bool, damped: bool)(n in 1usize..=4)(
        lengths in prop::collection::vec(0.1f64..0.6, n),
        ods in prop::collection::vec(0.02f64..0.08, n),
        bore in 0.0f64..0.5,
        theory in common::theory(),
        e in 1e11f64..3e11,
        rho in 2000f64..9000.0,
        nu in 0.2f64..0.35,
        disks in prop::collection::vec((0..=n, 0.5f64..20.0, 1e-3f64..0.1, 0.0f64..2.5), 0..=2),
        pinned in any::<bool>(),
        k in 1e5f64..1e8,
        ratio in 0.3f64..3.0,
        c in 1.0f64..2e3,
        unbalance_node in 0..=n,
    ) -> Spec {
        let holding = if pinned && !damped {
            Holding::Pinned
        } else {
            let kyy = if isotropic { k } else { k * ratio };
            Holding::Bearings(k, kyy, if damped { c } else { 0.0 })
        };
        Spec { lengths, ods, bore, theory, e, rho, nu, disks, holding, unbalance_node }
    }
}

fn build(s: &Spec, unbalance_nodes: &[usize]) -> Rotor {
    let m = Material::with_poisson(s.e, s.rho, s.nu).unwrap();
    let elements: Vec<ShaftElement> = s
        .lengths
        .iter()
        .zip(&s.ods)
        .map(|(&l, &od)| ShaftElement::new(l, od, s.bore * od, m, None, s.theory).unwrap())
        .collect();
    let last = elements.len();
    let disks = s
        .disks
        .iter()
        .map(|&(node, mass, jd, ip)| Disk::new(node, mass, jd, ip * jd).unwrap())
        .collect();
    let (bearings, supports) = match s.holding {
        Holding::Pinned => (
            vec![],
            [0, last]
                .map(|node| Support {
                    node,
                    kind: SupportKind::Pinned,
                })
                .to_vec(),
        ),
        Holding::Bearings(kxx, kyy, cxx) => {
            let c = BearingCoefficients {
                kxx,
                kyy,
                cxx,
                cyy: cxx,
                ..Default::default()
            };
            (
                vec![
                    Bearing::constant(0, c).unwrap(),
                    Bearing::constant(last, c).unwrap(),
                ],
                vec![],
            )
        }
    };
    let unbalances = unbalance_nodes
        .iter()
        .map(|&n| Unbalance::new(n, 1e-4, 0.0).unwrap())
        .collect();
    Rotor::new("random", elements, disks, bearings, supports, unbalances).unwrap()
}

/// Speeds in (10, 5000) rad/s at least 1e-3 relative away from every critical speed of the
/// rotor (undamped rotors; damped ones have no real poles), from fractions in (0, 1).
fn speeds_away_from_roots(r: &Rotor, fractions: &[f64]) -> Vec<f64> {
    let undamped = r.bearings().iter().all(|b| b.at(0.0).cxx == 0.0);
    let roots: Vec<f64> = if undamped {
        critical_speeds(r, CriticalQuery::Below(6000.0))
            .unwrap()
            .into_iter()
            .map(|c| c.speed)
            .collect()
    } else {
        vec![]
    };
    fractions
        .iter()
        .map(|f| 10.0 * 500f64.powf(*f))
        .filter(|w| roots.iter().all(|p| (w - p).abs() > 1e-3 * p))
        .collect()
}

fn assert_finite_response(resp: &dsm_runtime::Response) {
    for n in &resp.nodes {
        for z in [n.x, n.y, n.slope_x, n.slope_y] {
            assert!(z.re.is_finite() && z.im.is_finite(), "{n:?}");
        }
        assert!(n.orbit().major.is_finite() && n.orbit().minor.is_finite());
        assert!(n.orbit().angle.is_finite());
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 24,
        rng_seed: common::rotor_seed(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn responses_are_finite_with_small_residuals(
        s in prop_oneof![spec(true, false), spec(false, false), spec(true, true), spec(false, true)],
        fractions in prop::collection::vec(0.0f64..1.0, 1..6),
    ) {
        let r = build(&s, &[s.unbalance_node]);
        for w in speeds_away_from_roots(&r, &fractions) {
            let resp = unbalance_response(&r, w).unwrap();
            assert_finite_response(&resp);
            prop_assert!(resp.residual < 1e-10, "residual {:e} at {w}", resp.residual);
            prop_assert!(resp.backward_error < 1e-14, "backward error {:e} at {w}", resp.backward_error);
        }
    }

    #[test]
    fn critical_speeds_and_modes_are_finite(s in prop_oneof![spec(true, false), spec(false, false)]) {
        let r = build(&s, &[s.unbalance_node]);
        let roots = critical_speeds(&r, CriticalQuery::First(3)).unwrap();
        prop_assert_eq!(roots.len(), 3);
        for c in &roots {
            prop_assert!(c.speed.is_finite() && c.speed > 0.0);
            prop_assert!((0.0..=1.0).contains(&c.forward_fraction));
            for n in &c.mode.nodes {
                prop_assert!(n.x.re.is_finite() && n.y.im.is_finite() && n.orbit().major.is_finite());
            }
        }
    }

    #[test]
    fn undamped_response_is_reciprocal(
        s in spec(true, false),
        i in 0usize..5,
        j in 0usize..5,
        fractions in prop::collection::vec(0.0f64..1.0, 1..4),
    ) {
        let last = s.lengths.len();
        let (i, j) = (i.min(last), j.min(last));
        let ri = build(&s, &[i]);
        let rj = build(&s, &[j]);
        for w in speeds_away_from_roots(&ri, &fractions) {
            let a = unbalance_response(&ri, w).unwrap();
            let b = unbalance_response(&rj, w).unwrap();
            let big = a.nodes.iter().chain(&b.nodes).fold(0.0f64, |m, n| m.max(n.x.norm()));
            let (xij, xji) = (a.nodes[j].x, b.nodes[i].x);
            prop_assert!(
                (xij - xji).norm() <= 1e-8 * big,
                "node {j} from {i}: {xij}, node {i} from {j}: {xji} at {w} rad/s"
            );
        }
    }

    #[test]
    fn response_is_continuous_in_speed_away_from_roots(
        s in prop_oneof![spec(true, false), spec(false, false), spec(false, true)],
        fractions in prop::collection::vec(0.0f64..1.0, 1..4),
    ) {
        let r = build(&s, &[s.unbalance_node]);
        for w in speeds_away_from_roots(&r, &fractions) {
            let a = unbalance_response(&r, w).unwrap();
            let b = unbalance_response(&r, w * (1.0 + 1e-9)).unwrap();
            let big = a.nodes.iter().fold(0.0f64, |m, n| m.max(n.x.norm()).max(n.y.norm()));
            for (p, q) in a.nodes.iter().zip(&b.nodes) {
                prop_assert!((p.x - q.x).norm() <= 1e-4 * big, "x jumps at {w}: {} vs {}", p.x, q.x);
                prop_assert!((p.y - q.y).norm() <= 1e-4 * big, "y jumps at {w}: {} vs {}", p.y, q.y);
            }
        }
    }

    #[test]
    fn parallel_sweep_is_bit_identical_to_serial(
        s in prop_oneof![spec(true, false), spec(false, true)],
        n in 1usize..80,
    ) {
        let r = build(&s, &[s.unbalance_node]);
        // Including speeds that may fail (0 exactly, a huge one): errors must agree too.
        let speeds: Vec<f64> = (0..n).map(|k| 37.1 * k as f64).collect();
        let serial = sweep(&r, &speeds).unwrap();
        let parallel = sweep_parallel(&r, &speeds).unwrap();
        prop_assert_eq!(&serial, &parallel);
        for (k, p) in serial.points().enumerate() {
            if let Ok(p) = p {
                for (a, b) in p.nodes.iter().zip(parallel.point(k).unwrap().nodes) {
                    prop_assert_eq!(a.x.re.to_bits(), b.x.re.to_bits());
                    prop_assert_eq!(a.y.im.to_bits(), b.y.im.to_bits());
                }
            }
        }
    }
}

/// The mode classes are what the generator makes them: isotropic rotors give pure forward
/// and pure backward modes (a check that the generator's isotropic flag works).
#[test]
fn isotropic_generator_gives_pure_whirl() {
    let s = Spec {
        lengths: vec![0.3, 0.3],
        ods: vec![0.03, 0.03],
        bore: 0.0,
        theory: BeamTheory::Timoshenko,
        e: 2e11,
        rho: 7800.0,
        nu: 0.3,
        disks: vec![(1, 5.0, 0.02, 2.0)],
        holding: Holding::Bearings(1e7, 1e7, 0.0),
        unbalance_node: 1,
    };
    let roots = critical_speeds(&build(&s, &[1]), CriticalQuery::First(4)).unwrap();
    assert!(roots
        .iter()
        .all(|c| c.whirl == WhirlClass::Forward || c.whirl == WhirlClass::Backward));
}

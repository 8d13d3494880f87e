//! Unit tests of the unbalance response.

use super::solver::*;
use crate::assembly::tests::{anisotropic_symmetric_undamped, isotropic_damped, steel, test_rotor};
use crate::assembly::{Form, GlobalMatrix};
use crate::model::*;
use crate::results::Whirl;
use crate::results::*;
use nalgebra::DVector;
use num_complex::Complex64;

fn aniso_damped() -> BearingCoefficients {
    BearingCoefficients {
        cxx: 1200.0,
        cyy: 700.0,
        cxy: 50.0,
        cyx: 80.0,
        ..anisotropic_symmetric_undamped()
    }
}

/// The solution agrees with a dense LU of the dense global matrix and the unbalance vector
/// written out by hand.
#[test]
fn agrees_with_dense_solve() {
    let r = test_rotor(aniso_damped(), BeamTheory::Timoshenko);
    let w = 1234.0;
    let resp = unbalance_response(&r, w).unwrap();
    assert_eq!(resp.form, Form::RealPlane);
    let k = GlobalMatrix::assembled(&r, w, w).unwrap().to_dense();
    let mut f = DVector::from_element(k.nrows(), Complex64::new(0.0, 0.0));
    let fx = Complex64::from_polar(2e-4 * w * w, 0.3);
    f[4 * 2] = fx;
    f[4 * 2 + 2] = -Complex64::i() * fx;
    let q = k.lu().solve(&f).unwrap();
    for n in 0..r.node_count() {
        let got = resp.nodes[n].plane_dofs();
        for d in 0..4 {
            assert!(
                (got[d] - q[4 * n + d]).norm() <= 1e-10 * q.norm(),
                "node {n} dof {d}"
            );
        }
    }
    assert!(resp.residual < 1e-12, "residual {}", resp.residual);
    assert!(
        resp.backward_error < 1e-15,
        "backward error {}",
        resp.backward_error
    );
}

/// For an isotropic rotor both formulations must give the same response, pure forward whirl.
#[test]
fn complex_and_plane_forms_agree_for_isotropic_rotors() {
    for theory in BeamTheory::ALL {
        let r = test_rotor(isotropic_damped(), theory);
        for w in [300.0, 1500.0, 4000.0] {
            let c = unbalance_response_with(&r, w, Form::Complex).unwrap();
            let p = unbalance_response_with(&r, w, Form::RealPlane).unwrap();
            let scale = c.nodes.iter().fold(0.0f64, |m, n| m.max(n.x.norm()));
            for (a, b) in c.nodes.iter().zip(&p.nodes) {
                assert!((a.x - b.x).norm() <= 1e-10 * scale);
                assert!((a.y - b.y).norm() <= 1e-10 * scale);
                assert!(b.orbit().backward.norm() <= 1e-10 * scale);
                assert_eq!(a.orbit().whirl, Whirl::Forward);
            }
        }
    }
    let aniso = test_rotor(aniso_damped(), BeamTheory::Timoshenko);
    assert_eq!(
        unbalance_response_with(&aniso, 100.0, Form::Complex),
        Err(ResponseError::FormNotApplicable)
    );
}

/// Static check in the low-speed limit is left to the kernels; here: a rigid pinned-pinned
/// support, where the response must vanish exactly at the support and be nonzero elsewhere.
#[test]
fn rigid_supports_hold_their_nodes() {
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
            node: 1,
            kind: SupportKind::Pinned,
        },
    ];
    let disk = vec![Disk::new(2, 15.4017, 0.24065, 0.48130).unwrap()];
    let unb = vec![Unbalance::new(2, 1e-4, 0.0).unwrap()];
    let r = Rotor::new("fig4", els, disk, vec![], sup, unb).unwrap();
    let resp = unbalance_response(&r, 500.0).unwrap();
    assert_eq!(resp.form, Form::Complex);
    for n in 0..2 {
        assert_eq!(resp.nodes[n].x, Complex64::new(0.0, 0.0));
        assert!(resp.nodes[n].slope_x.norm() > 0.0);
    }
    assert!(resp.nodes[2].x.norm() > 0.0);
}

#[test]
fn zero_speed_is_exactly_at_rest_and_bad_input_is_typed() {
    let r = test_rotor(aniso_damped(), BeamTheory::Timoshenko);
    let z = unbalance_response(&r, 0.0).unwrap();
    assert!(z
        .nodes
        .iter()
        .all(|n| n.x == Complex64::new(0.0, 0.0) && n.orbit().major == 0.0));
    assert_eq!(z.residual, 0.0);
    assert_eq!(
        unbalance_response(&r, f64::INFINITY),
        Err(ResponseError::NonFiniteSpeed(f64::INFINITY))
    );
    let mut none = r.clone();
    none.unbalances.clear();
    assert_eq!(
        unbalance_response(&none, 100.0),
        Err(ResponseError::NoUnbalance)
    );
}

/// An undamped rotor swept finely through a critical speed: every point is either finite or
/// a typed error, never inf/NaN, and the amplitude grows without bound towards the root.
#[test]
fn undamped_critical_speed_gives_finite_or_typed_error() {
    let r = test_rotor(anisotropic_symmetric_undamped(), BeamTheory::Timoshenko);
    // Locate a sign change of the inertia count of the Hermitian matrix by bisection.
    let count = |w: f64| {
        GlobalMatrix::assembled(&r, w, w)
            .unwrap()
            .inertia()
            .unwrap()
            .negative
    };
    let (mut lo, mut hi) = (10.0, 3000.0);
    assert!(
        count(hi) > count(lo),
        "no critical speed in the test interval"
    );
    let c0 = count(lo);
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if count(mid) > c0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let mut largest = 0.0f64;
    for w in [lo, hi, 0.5 * (lo + hi)] {
        match unbalance_response(&r, w) {
            Ok(resp) => {
                for n in &resp.nodes {
                    assert!(
                        n.x.re.is_finite() && n.x.im.is_finite() && n.orbit().major.is_finite()
                    );
                    largest = largest.max(n.orbit().major);
                }
            }
            Err(ResponseError::Singular { .. }) | Err(ResponseError::NearlySingular { .. }) => {
                largest = f64::INFINITY
            }
            Err(e) => panic!("unexpected error {e}"),
        }
    }
    let away = unbalance_response(&r, lo * 0.9).unwrap();
    let away_max = away
        .nodes
        .iter()
        .fold(0.0f64, |m, n| m.max(n.orbit().major));
    assert!(
        largest > 1e6 * away_max,
        "no resonance: {largest} vs {away_max}"
    );
}

#[test]
fn sweeps_match_single_solves_and_parallel_is_bit_identical() {
    let r = test_rotor(aniso_damped(), BeamTheory::Timoshenko);
    let speeds: Vec<f64> = (0..101).map(|k| 50.0 + 37.3 * k as f64).collect();
    let serial = sweep(&r, &speeds).unwrap();
    let parallel = sweep_parallel(&r, &speeds).unwrap();
    assert_eq!(serial.len(), speeds.len());
    for (i, &w) in speeds.iter().enumerate() {
        let (a, b) = (serial.point(i).unwrap(), parallel.point(i).unwrap());
        assert_eq!(a.residual.to_bits(), b.residual.to_bits());
        for (x, y) in a.nodes.iter().zip(b.nodes) {
            for (u, v) in x.plane_dofs().iter().zip(y.plane_dofs()) {
                assert_eq!(
                    (u.re.to_bits(), u.im.to_bits()),
                    (v.re.to_bits(), v.im.to_bits())
                );
            }
        }
        let single = unbalance_response(&r, w).unwrap();
        assert_eq!(single.nodes.as_slice(), a.nodes);
    }
    // A reused Sweeper gives the same answer whatever it solved before.
    let mut sw = Sweeper::new(&r).unwrap();
    let first = sw.solve(speeds[7]).unwrap().clone();
    sw.solve(speeds[90]).unwrap();
    assert_eq!(sw.solve(speeds[7]).unwrap(), &first);
}

/// The field inside an element equals the node response of the same rotor with a node
/// inserted at that point (exact method: no interpolation error), in both forms.
#[test]
fn interior_point_equals_an_inserted_node() {
    for bearing in [aniso_damped(), isotropic_damped()] {
        let r = test_rotor(bearing, BeamTheory::Timoshenko);
        let (e, s) = (1usize, 0.11);
        let mut split = r.clone();
        let el = r.elements[e];
        split.elements.splice(
            e..=e,
            [
                ShaftElement { length: s, ..el },
                ShaftElement {
                    length: el.length - s,
                    ..el
                },
            ],
        );
        for d in &mut split.disks {
            if d.node > e {
                d.node += 1;
            }
        }
        for b in &mut split.bearings {
            if b.node > e {
                b.node += 1;
            }
        }
        for u in &mut split.unbalances {
            if u.node > e {
                u.node += 1;
            }
        }
        for w in [400.0, 2500.0] {
            let resp = unbalance_response(&r, w).unwrap();
            let inside = resp.in_element(&r, e, s).unwrap();
            let reference = unbalance_response(&split, w).unwrap().nodes[e + 1];
            let scale = reference.x.norm() + reference.y.norm();
            for (a, b) in inside.plane_dofs().iter().zip(reference.plane_dofs()) {
                assert!((a - b).norm() <= 1e-9 * scale, "{a} vs {b}");
            }
            assert!((inside.orbit().major - reference.orbit().major).abs() <= 1e-9 * scale);
            // The ends reproduce the nodes.
            assert_eq!(resp.in_element(&r, e, 0.0).unwrap().x, resp.nodes[e].x);
            assert!(resp.in_element(&r, e, el.length * 1.01).is_err());
        }
    }
}

/// The forward/backward path (chains plus capacitance system) gives the plane-form block LU's
/// answer on a rotor with two cross-coupled damped bearings, a disk and a pinned end, across
/// resonances, and is accepted at every one of these points.
#[test]
fn forward_backward_path_agrees_with_the_plane_form() {
    let base = test_rotor(aniso_damped(), BeamTheory::Timoshenko);
    // A pinned overhang in front of the test rotor: every node index moves up by one.
    let mut elements =
        vec![ShaftElement::new(0.15, 0.05, 0.0, steel(), None, BeamTheory::Timoshenko).unwrap()];
    elements.extend(base.elements.iter().copied());
    let shift = |n: usize| n + 1;
    let mut disks: Vec<Disk> = base
        .disks
        .iter()
        .map(|d| Disk {
            node: shift(d.node),
            ..*d
        })
        .collect();
    disks.push(Disk::new(1, 3.0, 0.01, 0.02).unwrap());
    let bearings = base
        .bearings
        .iter()
        .map(|b| Bearing {
            node: shift(b.node),
            ..b.clone()
        })
        .collect();
    let unbalances = base
        .unbalances
        .iter()
        .map(|u| Unbalance {
            node: shift(u.node),
            ..*u
        })
        .collect();
    let supports = vec![Support {
        node: 0,
        kind: SupportKind::Pinned,
    }];
    let r = Rotor::new(
        "pinned overhang",
        elements,
        disks,
        bearings,
        supports,
        unbalances,
    )
    .unwrap();
    let mut split = Sweeper::new(&r).unwrap();
    let mut plane = Sweeper::new(&r).unwrap().without_fast_path();
    let mut worst = 0.0f64;
    for k in 0..300 {
        let w = 20.0 + 31.7 * k as f64;
        let a = split.solve(w).unwrap().clone();
        let b = plane.solve(w).unwrap();
        let scale = b.nodes.iter().fold(0.0f64, |m, n| m.max(n.orbit().major));
        for (x, y) in a.nodes.iter().zip(&b.nodes) {
            for (u, v) in x.plane_dofs().iter().zip(y.plane_dofs()) {
                worst = worst.max((u - v).norm() / scale);
            }
            assert!((x.orbit().major - y.orbit().major).abs() <= 1e-9 * scale);
            assert!((x.orbit().minor - y.orbit().minor).abs() <= 1e-9 * scale);
            assert_eq!(x.orbit().whirl, y.orbit().whirl);
            if x.orbit().major - x.orbit().minor > 1e-6 * scale {
                let d = (x.orbit().angle - y.orbit().angle).rem_euclid(std::f64::consts::PI);
                assert!(d.min(std::f64::consts::PI - d) < 1e-6, "angle at {w}");
            }
        }
        assert!(a.backward_error < 1e-15, "{w}: {}", a.backward_error);
        assert!((a.residual - b.residual).abs() < 1e-9, "{w}");
    }
    assert!(worst < 1e-9, "largest difference {worst:e}");
    assert_eq!(split.fast_path_misses(), 0);
    // Near the resonances of the segments between bearings (clamped there) the condensation
    // hands a few points to the spiked chains.
    let handed_over = split.condensed_misses();
    assert!(handed_over <= 15, "{handed_over} of 300 points handed over");
    assert_eq!(plane.fast_path_misses(), 0);
}

/// The complex form's forward-chain path gives the general complex block LU's answer and is
/// accepted at every point.
#[test]
fn forward_chain_path_agrees_with_the_complex_block_lu() {
    let r = test_rotor(isotropic_damped(), BeamTheory::Timoshenko);
    let mut chain = Sweeper::new(&r).unwrap();
    assert_eq!(chain.form(), Form::Complex);
    let mut reference = Sweeper::new(&r).unwrap().without_fast_path();
    for k in 0..300 {
        let w = 20.0 + 31.7 * k as f64;
        let a = chain.solve(w).unwrap().clone();
        let b = reference.solve(w).unwrap();
        let scale = b.nodes.iter().fold(0.0f64, |m, n| m.max(n.orbit().major));
        for (x, y) in a.nodes.iter().zip(&b.nodes) {
            for (u, v) in x.plane_dofs().iter().zip(y.plane_dofs()) {
                assert!((u - v).norm() <= 1e-9 * scale, "{w}");
            }
        }
        assert!(a.backward_error < 1e-15, "{w}: {}", a.backward_error);
    }
    assert_eq!(chain.fast_path_misses(), 0);
}

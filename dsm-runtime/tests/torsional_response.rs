//! The damped torsional response to a harmonic torque against closed forms written here from
//! the rod's own solution `theta = A cos(beta x) + B sin(beta x)` (sharing nothing with the rod
//! kernels or the tridiagonal solve): a rod clamped at one end with a disk and a damped
//! torsional support at the other, and a free two-inertia train through a damped coupling.

use dsm_runtime::{
    torsional_response, BeamTheory, Coupling, Disk, Material, Rotor, RotorParts, ShaftElement,
    TorqueExcitation, TorsionalResponseError, TorsionalSupport,
};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

fn steel() -> Material {
    Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap()
}

fn element(length: f64, od: f64) -> ShaftElement {
    ShaftElement::new(length, od, 0.0, steel(), None, BeamTheory::Timoshenko).unwrap()
}

fn rotor(
    elements: Vec<ShaftElement>,
    disks: Vec<Disk>,
    couplings: Vec<Coupling>,
    torsional_supports: Vec<TorsionalSupport>,
) -> Rotor {
    RotorParts {
        name: "train".into(),
        description: None,
        elements,
        disks,
        bearings: vec![],
        supports: vec![],
        unbalances: vec![],
        couplings,
        torsional_supports,
        point_masses: vec![],
        support_nodes: vec![],
        thrust_bearings: vec![],
    }
    .build()
    .unwrap()
}

fn polar(od: f64) -> f64 {
    PI * od.powi(4) / 32.0
}

/// Rod of length `L` clamped at `x = 0`; at `x = L` a disk `Ip`, a spring `k` and damper `c` to
/// ground and the torque `T cos(w t)`: `theta(x) = theta_L sin(beta x) / sin(beta L)` with
/// `theta_L = T / (G J beta cot(beta L) - w^2 Ip + k + i w c)`.
#[test]
fn clamped_rod_with_a_damped_end_matches_its_closed_form() {
    let (length, od, ip, k, c, torque) = (1.3, 0.05, 0.4, 2.0e4, 10.0, 120.0);
    let m = steel();
    let gj = m.g * polar(od);
    let slowness = (m.rho / m.g).sqrt();
    let n = 4;
    let r = rotor(
        (0..n).map(|_| element(length / n as f64, od)).collect(),
        vec![Disk::new(n, 3.0, 0.0, ip).unwrap()],
        vec![],
        vec![
            TorsionalSupport::new(0, None).unwrap(),
            TorsionalSupport::new(n, Some(k))
                .unwrap()
                .with_damping(c)
                .unwrap(),
        ],
    );
    // Below, through and above the first resonance (about 290 rad/s) and past the rod's own
    // clamped-clamped frequency pi / (L slowness).
    let speeds: Vec<f64> = (1..=60).map(|i| 25.0 * i as f64).collect();
    let e = TorqueExcitation {
        node: n,
        amplitude: torque,
        order: 2.0,
    };
    let resp = torsional_response(&r, &e, &speeds).unwrap();
    assert_eq!(resp.points.len(), speeds.len());
    let mut peak: f64 = 0.0;
    for p in &resp.points {
        let w = 2.0 * p.speed;
        assert_eq!(p.frequency, w);
        let b = w * slowness;
        let dyn_k = Complex64::new(gj * b / (b * length).tan() - w * w * ip + k, w * c);
        let end = Complex64::new(torque, 0.0) / dyn_k;
        peak = peak.max(end.norm());
        let big = p.twist.iter().fold(0.0f64, |s, t| s.max(t.0.norm()));
        for (j, t) in p.twist.iter().enumerate() {
            let x = length * j as f64 / n as f64;
            let exact = end * (b * x).sin() / (b * length).sin();
            assert_eq!(t.0, t.1);
            assert!(
                (t.0 - exact).norm() <= 1e-12 * big,
                "w {w}, node {j}: {} vs {exact}",
                t.0
            );
        }
        // Shaft torque G J theta' = G J beta theta_L cos(beta x) / sin(beta L) at both ends of
        // every element.
        let big_t = p
            .element_torque
            .iter()
            .fold(0.0f64, |s, t| s.max(t.0.norm()).max(t.1.norm()));
        for (i, t) in p.element_torque.iter().enumerate() {
            for (got, x) in [(t.0, i), (t.1, i + 1)] {
                let x = length * x as f64 / n as f64;
                let exact = end * gj * b * (b * x).cos() / (b * length).sin();
                assert!(
                    (got - exact).norm() <= 1e-12 * big_t,
                    "w {w}, element {i}: {got} vs {exact}"
                );
            }
        }
    }
    // The sweep went through the resonance: the damped peak is well above the static twist.
    assert!(peak > 5.0 * torque / (k + gj / length), "{peak}");
}

/// The rod's 2x2 dynamic stiffness from its closed form.
fn rod_k(length: f64, od: f64, w: f64) -> [[f64; 2]; 2] {
    let m = steel();
    let gj = m.g * polar(od);
    let b = w * (m.rho / m.g).sqrt();
    let f = gj * b / (b * length).sin();
    let cs = (b * length).cos();
    [[f * cs, -f], [-f, f * cs]]
}

/// A free two-inertia train: disk `I1` on a shaft to a coupling (stiffness `kc`, damping `ct`,
/// hubs), a second shaft to disk `I2`; the torque at disk 1. The 4x4 complex system of the
/// exact rods, the coupling's `kc + i w ct` and the inertias, solved densely.
#[test]
fn two_inertia_train_through_a_damped_coupling_matches_the_dense_solution() {
    let (l1, d1, l2, d2) = (0.45, 0.07, 0.8, 0.05);
    let (i1, i2, kc, ct, ipl, ipr) = (1.5, 0.3, 6.0e4, 20.0, 0.02, 0.015);
    let torque = 500.0;
    let r = rotor(
        vec![element(l1, d1), element(l2, d2)],
        vec![
            Disk::new(0, 10.0, 0.0, i1).unwrap(),
            Disk::new(2, 4.0, 0.0, i2).unwrap(),
        ],
        vec![Coupling::new(1, kc, ct, [ipl, ipr], [0.0, 0.0]).unwrap()],
        vec![],
    );
    let speeds: Vec<f64> = (1..=80).map(|i| 10.0 * i as f64).collect();
    let e = TorqueExcitation {
        node: 0,
        amplitude: torque,
        order: 1.0,
    };
    let resp = torsional_response(&r, &e, &speeds).unwrap();
    for p in &resp.points {
        let w = p.frequency;
        let (ka, kb) = (rod_k(l1, d1, w), rod_k(l2, d2, w));
        let z = Complex64::new(kc, w * ct);
        let re = |x: f64| Complex64::new(x, 0.0);
        let mut a = DMatrix::<Complex64>::zeros(4, 4);
        a[(0, 0)] = re(ka[0][0] - w * w * i1);
        a[(0, 1)] = re(ka[0][1]);
        a[(1, 0)] = re(ka[1][0]);
        a[(1, 1)] = re(ka[1][1] - w * w * ipl) + z;
        a[(1, 2)] = -z;
        a[(2, 1)] = -z;
        a[(2, 2)] = re(kb[0][0] - w * w * ipr) + z;
        a[(2, 3)] = re(kb[0][1]);
        a[(3, 2)] = re(kb[1][0]);
        a[(3, 3)] = re(kb[1][1] - w * w * i2);
        let mut rhs = DVector::<Complex64>::zeros(4);
        rhs[0] = re(torque);
        let x = a.lu().solve(&rhs).unwrap();
        let got = [p.twist[0].0, p.twist[1].0, p.twist[1].1, p.twist[2].0];
        let big = x.iter().fold(0.0f64, |s, v| s.max(v.norm()));
        for (g, want) in got.iter().zip(x.iter()) {
            assert!((g - want).norm() <= 1e-12 * big, "w {w}: {g} vs {want}");
        }
        // The coupling transmits kc + i w ct times its relative twist, and that is the shaft
        // torque at its left less the hub's inertia torque (the hub's equation of motion).
        let through = z * (x[2] - x[1]);
        assert!((p.coupling_torque[0] - through).norm() <= 1e-12 * through.norm().max(1e-300));
        let left_end = p.element_torque[0].1;
        let hub = re(w * w * ipl) * x[1];
        assert!(
            (left_end - hub - through).norm() <= 1e-9 * left_end.norm().max(through.norm()),
            "w {w}: {left_end} {through}"
        );
    }
}

#[test]
fn bad_excitations_are_refused_by_name() {
    let r = rotor(
        vec![element(0.5, 0.05), element(0.5, 0.05)],
        vec![],
        vec![Coupling::new(1, 1e4, 0.0, [0.0, 0.0], [0.0, 0.0]).unwrap()],
        vec![],
    );
    let run = |node, amplitude, order, speeds: &[f64]| {
        torsional_response(
            &r,
            &TorqueExcitation {
                node,
                amplitude,
                order,
            },
            speeds,
        )
    };
    let msg = |e: TorsionalResponseError| e.to_string();
    assert!(msg(run(1, 10.0, 1.0, &[10.0]).unwrap_err()).contains("coupling"));
    assert!(msg(run(5, 10.0, 1.0, &[10.0]).unwrap_err()).contains("node 5"));
    assert!(msg(run(0, f64::NAN, 1.0, &[10.0]).unwrap_err()).contains("amplitude"));
    assert!(msg(run(0, 10.0, 0.0, &[10.0]).unwrap_err()).contains("order"));
    assert!(msg(run(0, 10.0, 1.0, &[-1.0]).unwrap_err()).contains("speed"));
    // A free train forced at 0 rad/s has no steady response: a typed error, not a NaN.
    assert!(matches!(
        run(0, 10.0, 1.0, &[0.0]).unwrap_err(),
        TorsionalResponseError::Resonance(_)
    ));
}

//! Axial natural frequencies of shaft trains held by thrust bearings, against independent
//! closed forms (their frequency equations solved here by bisection, sharing nothing with the
//! rod kernels or the count) and a refined lumped-mass model (dense symmetric eigenvalues).

use dsm_runtime::{
    axial_modes, BeamTheory, Disk, Material, RodQuery, Rotor, RotorParts, ShaftElement,
    ThrustBearing,
};
use nalgebra::DMatrix;
use std::f64::consts::PI;

fn steel() -> Material {
    Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap()
}

fn pieces(sections: &[(f64, f64, usize)]) -> Vec<ShaftElement> {
    sections
        .iter()
        .flat_map(|&(length, od, n)| {
            (0..n).map(move |_| {
                ShaftElement::new(
                    length / n as f64,
                    od,
                    0.0,
                    steel(),
                    None,
                    BeamTheory::Timoshenko,
                )
                .unwrap()
            })
        })
        .collect()
}

fn rotor(elements: Vec<ShaftElement>, disks: Vec<Disk>, thrust: Vec<ThrustBearing>) -> Rotor {
    RotorParts {
        name: "axial".into(),
        description: None,
        elements,
        disks,
        bearings: vec![],
        supports: vec![],
        unbalances: vec![],
        couplings: vec![],
        torsional_supports: vec![],
        point_masses: vec![],
        support_nodes: vec![],
        thrust_bearings: thrust,
    }
    .build()
    .unwrap()
}

/// The zeros of `f` on `(0, max)`: a fine scan for sign changes, then bisection to the last bit.
fn zeros(f: impl Fn(f64) -> f64, max: f64, steps: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let mut a = max / steps as f64 * 1e-3;
    let mut fa = f(a);
    for k in 1..=steps {
        let b = max * k as f64 / steps as f64;
        let fb = f(b);
        if fa * fb < 0.0 {
            let (mut lo, mut hi, mut flo) = (a, b, fa);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let fm = f(mid);
                if fm * flo <= 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                    flo = fm;
                }
            }
            out.push(0.5 * (lo + hi));
        }
        a = b;
        fa = fb;
    }
    out
}

fn area(od: f64) -> f64 {
    PI * od * od / 4.0
}

/// A uniform rod held rigidly at one end, free at the other: `beta L = (2n - 1) pi / 2`.
#[test]
fn fixed_free_rod_has_odd_quarter_waves() {
    let (length, od) = (1.6, 0.05);
    let m = steel();
    for n in [1, 3, 8] {
        let r = rotor(
            pieces(&[(length, od, n)]),
            vec![],
            vec![ThrustBearing::new(0, None, 0.0).unwrap()],
        );
        let modes = axial_modes(&r, RodQuery::Count(6)).unwrap();
        assert_eq!(modes.modes.len(), 6);
        for (j, md) in modes.modes.iter().enumerate() {
            assert!(!md.rigid_body);
            let exact = (2 * j + 1) as f64 * PI / (2.0 * length) * (m.e / m.rho).sqrt();
            assert!(
                (md.frequency / exact - 1.0).abs() < 1e-12,
                "{n} elements, mode {}: {} vs {exact}",
                md.index,
                md.frequency
            );
            // The held end does not move; the free end carries no force.
            assert_eq!(md.nodes[0].0, 0.0);
            let last = md.stations.last().unwrap();
            let big = md.stations.iter().fold(0.0f64, |b, s| b.max(s.load.abs()));
            assert!(last.load.abs() < 1e-9 * big, "{} of {big}", last.load);
        }
    }
}

/// A rod held at one end with a mass `M` at the other: `tan(beta L) = E A beta / (M lambda^2)`,
/// i.e. `E A beta cos(beta L) - M lambda^2 sin(beta L) = 0`.
#[test]
fn fixed_rod_with_an_end_mass_matches_its_frequency_equation() {
    let (length, od, mass) = (0.9, 0.04, 12.0);
    let m = steel();
    let ea = m.e * area(od);
    let c = (m.rho / m.e).sqrt();
    for n in [1, 5] {
        let r = rotor(
            pieces(&[(length, od, n)]),
            vec![Disk::new(n, mass, 0.1, 0.2).unwrap()],
            vec![ThrustBearing::new(0, None, 0.0).unwrap()],
        );
        let modes = axial_modes(&r, RodQuery::Count(6)).unwrap();
        let max = modes.modes.last().unwrap().frequency * 1.01;
        let expected = zeros(
            |w| {
                let b = w * c;
                ea * b * (b * length).cos() - mass * w * w * (b * length).sin()
            },
            max,
            20_000,
        );
        assert_eq!(expected.len(), 6, "{n} elements");
        for (md, e) in modes.modes.iter().zip(&expected) {
            assert!(
                (md.frequency / e - 1.0).abs() < 1e-12,
                "{n} elements, mode {}: {} vs {e}",
                md.index,
                md.frequency
            );
        }
    }
}

/// A free rod on one thrust spring `k` at its left end: `E A beta sin(beta L) = k cos(beta L)`
/// (`u = cos(beta (L - x))`); no rigid-body mode.
#[test]
fn rod_on_a_thrust_spring_matches_its_frequency_equation() {
    let (length, od, k) = (1.1, 0.06, 3.0e6);
    let m = steel();
    let ea = m.e * area(od);
    let c = (m.rho / m.e).sqrt();
    let r = rotor(
        pieces(&[(length, od, 3)]),
        vec![],
        vec![ThrustBearing::new(0, Some(k), 4.0e4).unwrap()],
    );
    let modes = axial_modes(&r, RodQuery::Count(5)).unwrap();
    assert!(modes.modes.iter().all(|m| !m.rigid_body));
    let max = modes.modes.last().unwrap().frequency * 1.01;
    let expected = zeros(
        |w| {
            let b = w * c;
            ea * b * (b * length).sin() - k * (b * length).cos()
        },
        max,
        20_000,
    );
    assert_eq!(expected.len(), 5);
    for (md, e) in modes.modes.iter().zip(&expected) {
        assert!(
            (md.frequency / e - 1.0).abs() < 1e-12,
            "mode {}: {} vs {e}",
            md.index,
            md.frequency
        );
    }
    // The spring is soft beside the rod: the first mode is nearly the rod sliding on it.
    let rigid = (k / (m.rho * area(od) * length)).sqrt();
    assert!((modes.modes[0].frequency / rigid - 1.0).abs() < 0.05);
}

/// `lambda^2` of a lumped-mass model: each section split into `n` springs `E A / h` with half
/// its mass `rho A h` at each end; disk masses and thrust springs at their nodes.
fn lumped(
    sections: &[(f64, f64)],
    disks: &[(usize, f64)],
    springs: &[(usize, f64)],
    n: usize,
) -> Vec<f64> {
    let m = steel();
    let size = sections.len() * n + 1;
    let mut k = DMatrix::<f64>::zeros(size, size);
    let mut mass = vec![0.0; size];
    for (p, &(l, od)) in sections.iter().enumerate() {
        let h = l / n as f64;
        let (s, mh) = (m.e * area(od) / h, m.rho * area(od) * h);
        for j in 0..n {
            let (a, b) = (p * n + j, p * n + j + 1);
            k[(a, a)] += s;
            k[(b, b)] += s;
            k[(a, b)] -= s;
            k[(b, a)] -= s;
            mass[a] += mh / 2.0;
            mass[b] += mh / 2.0;
        }
    }
    for &(node, md) in disks {
        mass[node * n] += md;
    }
    for &(node, ks) in springs {
        k[(node * n, node * n)] += ks;
    }
    let a = DMatrix::from_fn(size, size, |i, j| k[(i, j)] / (mass[i] * mass[j]).sqrt());
    let mut ev: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
    ev.sort_by(f64::total_cmp);
    ev
}

/// A stepped rotor (three sections, three disks, two thrust springs) against lumped-mass models
/// refined by halving, Richardson-extrapolated (`O(h^2)` error).
#[test]
fn stepped_rotor_converges_to_the_lumped_mass_limit() {
    let sections = [(0.5, 0.08), (0.7, 0.05), (0.6, 0.07)];
    let disks = [(0usize, 8.0), (2, 20.0), (3, 5.0)];
    let springs = [(1usize, 2.0e8), (3, 5.0e7)];
    let r = rotor(
        pieces(&sections.map(|(l, od)| (l, od, 1))),
        disks
            .iter()
            .map(|&(node, mass)| Disk::new(node, mass, 0.0, 0.0).unwrap())
            .collect(),
        springs
            .iter()
            .map(|&(node, k)| ThrustBearing::new(node, Some(k), 0.0).unwrap())
            .collect(),
    );
    let modes = axial_modes(&r, RodQuery::Count(6)).unwrap();
    let coarse = lumped(&sections, &disks, &springs, 200);
    let fine = lumped(&sections, &disks, &springs, 400);
    for (j, m) in modes.modes.iter().enumerate() {
        assert!(!m.rigid_body);
        let extrapolated = ((4.0 * fine[j] - coarse[j]) / 3.0).sqrt();
        let rel = (m.frequency / extrapolated - 1.0).abs();
        let raw = (m.frequency / fine[j].sqrt() - 1.0).abs();
        assert!(
            rel < 1e-7,
            "mode {}: {} vs {extrapolated} ({rel:e})",
            m.index,
            m.frequency
        );
        assert!(rel < raw, "mode {}", m.index);
    }
}

//! Torsional and axial natural frequencies of shaft trains against independent closed forms
//! (solved here by bisection of their frequency equations, which share nothing with the rod
//! kernels or the count) and a refined lumped-mass model (dense symmetric eigenvalues).

use dsm_runtime::{
    axial_modes, torsional_modes, BeamTheory, Coupling, Disk, Material, RodQuery, Rotor,
    RotorParts, ShaftElement, TorsionalSupport,
};
use nalgebra::DMatrix;
use std::f64::consts::PI;

fn steel() -> Material {
    Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap()
}

fn shaft(n: usize, length: f64, od: f64) -> Vec<ShaftElement> {
    (0..n)
        .map(|_| {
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
        .collect()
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
        thrust_bearings: vec![],
        point_masses: vec![],
        support_nodes: vec![],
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

fn polar(od: f64) -> f64 {
    PI * od.powi(4) / 32.0
}

/// A uniform shaft clamped at one end with a disk at the other:
/// `tan(beta L) = G J beta / (Ip lambda^2)`, i.e. `G J beta cos(beta L) - Ip lambda^2 sin(beta L) = 0`.
#[test]
fn clamped_shaft_with_an_end_disk_matches_its_frequency_equation() {
    let (length, od, ip) = (1.2, 0.06, 0.35);
    let m = steel();
    let gj = m.g * polar(od);
    let c = (m.rho / m.g).sqrt();
    for n in [1, 4, 9] {
        let r = rotor(
            shaft(n, length, od),
            vec![Disk::new(n, 20.0, 0.1, ip).unwrap()],
            vec![],
            vec![TorsionalSupport::new(0, None).unwrap()],
        );
        let modes = torsional_modes(&r, RodQuery::Count(8)).unwrap();
        let max = modes.modes.last().unwrap().frequency * 1.01;
        let expected = zeros(
            |w| {
                let b = w * c;
                gj * b * (b * length).cos() - ip * w * w * (b * length).sin()
            },
            max,
            20_000,
        );
        assert_eq!(expected.len(), 8, "{n} elements");
        for (m, e) in modes.modes.iter().zip(&expected) {
            assert!(!m.rigid_body);
            assert!(
                (m.frequency / e - 1.0).abs() < 1e-12,
                "{n} elements, mode {}: {} vs {e}",
                m.index,
                m.frequency
            );
        }
        // The clamped end does not turn; the mode is scaled to a largest twist of 1.
        let first = &modes.modes[0];
        assert_eq!(first.nodes[0].0, 0.0);
        let big = first
            .stations
            .iter()
            .fold(0.0f64, |b, s| b.max(s.displacement.abs()));
        assert!((big - 1.0).abs() < 1e-15);
        // The first mode of a stiff shaft under a heavy disk: twist grows monotonically, the
        // torque is nearly constant along the shaft.
        let tw: Vec<f64> = first.stations.iter().map(|s| s.displacement).collect();
        assert!(tw.windows(2).all(|w| w[1] >= w[0] - 1e-12));
    }
}

/// Two disks on a free shaft: the rigid-body mode at 0, and the zeros of
/// `(r1 + r2) cos(beta L) + (1 - r1 r2) sin(beta L)`, `ri = Ii lambda^2 / (G J beta)`; for a
/// light shaft the first elastic one is near `k (I1 + I2) / (I1 I2)`, `k = G J / L`.
#[test]
fn two_disks_on_a_free_shaft() {
    let (length, od, i1, i2) = (0.8, 0.04, 0.9, 0.4);
    let m = steel();
    let gj = m.g * polar(od);
    let c = (m.rho / m.g).sqrt();
    let r = rotor(
        shaft(6, length, od),
        vec![
            Disk::new(0, 1.0, 0.0, i1).unwrap(),
            Disk::new(6, 1.0, 0.0, i2).unwrap(),
        ],
        vec![],
        vec![],
    );
    let modes = torsional_modes(&r, RodQuery::Count(6)).unwrap();
    assert!(modes.modes[0].rigid_body);
    assert_eq!(modes.modes[0].frequency, 0.0);
    assert!(modes.modes[1..].iter().all(|m| !m.rigid_body));
    let max = modes.modes.last().unwrap().frequency * 1.01;
    let expected = zeros(
        |w| {
            let b = w * c;
            let (r1, r2) = (i1 * w * w / (gj * b), i2 * w * w / (gj * b));
            (r1 + r2) * (b * length).cos() + (1.0 - r1 * r2) * (b * length).sin()
        },
        max,
        40_000,
    );
    assert_eq!(expected.len(), 5);
    for (m, e) in modes.modes[1..].iter().zip(&expected) {
        assert!(
            (m.frequency / e - 1.0).abs() < 1e-12,
            "{} vs {e}",
            m.frequency
        );
    }
    // The shaft's own polar inertia is 1e-3 of the disks': the massless-shaft value to ~1e-3.
    let k = gj / length;
    let massless = (k * (i1 + i2) / (i1 * i2)).sqrt();
    assert!((modes.modes[1].frequency / massless - 1.0).abs() < 2e-3);
    // A query by frequency finds the same.
    let below = torsional_modes(&r, RodQuery::Below(expected[2] * 1.001)).unwrap();
    assert_eq!(below.modes.len(), 4);
    // (another bracket: the same root to the last bits).
    assert!((below.modes[3].frequency / modes.modes[3].frequency - 1.0).abs() < 1e-14);
}

/// The eigenvalues `lambda^2` of a lumped-mass model of the chain, each shaft piece split into
/// `n` springs with half its inertia at each end; couplings as springs, disks and hubs lumped.
fn lumped(
    pieces: &[(f64, f64, f64)],
    disks: &[(usize, f64)],
    couplings: &[(usize, f64, f64, f64)],
    n: usize,
) -> Vec<f64> {
    // DOFs: per piece n + 1, the pieces joined at shared nodes or through couplings.
    let mut k_entries: Vec<(usize, usize, f64)> = Vec::new();
    let mut mass: Vec<f64> = Vec::new();
    let mut piece_start = Vec::new();
    let mut dof = 0usize;
    for (p, &(l, gj, rhoj)) in pieces.iter().enumerate() {
        let coupled = couplings.iter().find(|c| c.0 == p);
        let start = if p == 0 {
            mass.push(0.0);
            0
        } else if let Some(&(_, kc, _, ipr)) = coupled {
            mass.push(ipr);
            k_entries.push((dof, dof + 1, kc));
            dof += 1;
            dof
        } else {
            dof
        };
        if let Some(&(_, _, ipl, _)) = coupled {
            mass[start - 1] += ipl;
        }
        piece_start.push(start);
        let h = l / n as f64;
        for j in 0..n {
            let (a, b) = (start + j, start + j + 1);
            if mass.len() <= b {
                mass.push(0.0);
            }
            mass[a] += rhoj * h / 2.0;
            mass[b] += rhoj * h / 2.0;
            k_entries.push((a, b, gj / h));
        }
        dof = start + n;
    }
    for &(p, ip) in disks {
        let d = if p < pieces.len() {
            piece_start[p]
        } else {
            dof
        };
        mass[d] += ip;
    }
    let size = mass.len();
    let mut k = DMatrix::<f64>::zeros(size, size);
    for (a, b, s) in k_entries {
        k[(a, a)] += s;
        k[(b, b)] += s;
        k[(a, b)] -= s;
        k[(b, a)] -= s;
    }
    let mut a = k.clone();
    for i in 0..size {
        for j in 0..size {
            a[(i, j)] = k[(i, j)] / (mass[i] * mass[j]).sqrt();
        }
    }
    let mut ev: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
    ev.sort_by(f64::total_cmp);
    ev
}

/// A stepped train (three shaft sections, a flexible coupling with hubs, three disks, free)
/// against lumped-mass models refined by halving, Richardson-extrapolated (`O(h^2)` error).
#[test]
fn stepped_train_converges_to_the_lumped_mass_limit() {
    let m = steel();
    let sections = [(0.5, 0.08), (0.7, 0.05), (0.6, 0.07)];
    let mut elements = Vec::new();
    let mut pieces = Vec::new();
    for &(l, od) in &sections {
        elements.extend(shaft(1, l, od));
        pieces.push((l, m.g * polar(od), m.rho * polar(od)));
    }
    let disks = [(0usize, 0.12), (2, 0.05), (3, 0.2)];
    let (kc, ipl, ipr) = (2.0e5, 0.01, 0.015);
    let r = rotor(
        elements,
        disks
            .iter()
            .map(|&(n, ip)| Disk::new(n, 5.0, 0.0, ip).unwrap())
            .collect(),
        vec![Coupling::new(1, kc, 3.0, [ipl, ipr], [1.0, 1.0]).unwrap()],
        vec![],
    );
    let modes = torsional_modes(&r, RodQuery::Count(6)).unwrap();
    assert!(modes.modes[0].rigid_body);
    // The coupling's halves turn apart: a jump of the twist at its node in the first mode.
    let (l, rr) = modes.modes[1].nodes[1];
    assert!((l - rr).abs() > 1e-3, "{l} {rr}");
    let coarse = lumped(&pieces, &disks, &[(1, kc, ipl, ipr)], 200);
    let fine = lumped(&pieces, &disks, &[(1, kc, ipl, ipr)], 400);
    assert!(coarse[0].abs() < 1e-6 * coarse[1] && fine[0].abs() < 1e-6 * fine[1]);
    for (j, m) in modes.modes.iter().enumerate().skip(1) {
        let extrapolated = ((4.0 * fine[j] - coarse[j]) / 3.0).sqrt();
        let rel = (m.frequency / extrapolated - 1.0).abs();
        let raw = (m.frequency / fine[j].sqrt() - 1.0).abs();
        assert!(
            rel < 1e-7,
            "mode {}: {} vs {extrapolated} ({rel:e})",
            m.index,
            m.frequency
        );
        // The extrapolation is what converges: the raw fine model is visibly worse.
        assert!(rel < raw, "mode {}", m.index);
    }
}

/// A free uniform rod in axial vibration: `n pi / L sqrt(E / rho)`, the rigid mode first.
#[test]
fn free_rod_in_axial_vibration() {
    let (length, od) = (2.0, 0.05);
    let m = steel();
    let r = rotor(shaft(7, length, od), vec![], vec![], vec![]);
    let modes = axial_modes(&r, RodQuery::Count(5)).unwrap();
    assert!(modes.modes[0].rigid_body);
    for (j, md) in modes.modes.iter().enumerate().skip(1) {
        let exact = j as f64 * PI / length * (m.e / m.rho).sqrt();
        assert!(
            (md.frequency / exact - 1.0).abs() < 1e-12,
            "{} vs {exact}",
            md.frequency
        );
    }
}

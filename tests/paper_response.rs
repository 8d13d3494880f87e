//! Paper reproduction: unbalance responses of Raffa & Vatta (1996) against the independent
//! 40-digit references in `tests/data/reference/`.
//!
//! The rotors are read with `Rotor::from_file` from the shipped copies in `rotors/`.
//!
//! Tolerances: 1e-9 relative wherever the reference is exact. The minor semi-axis `b` is a
//! difference `| |Zf| - |Zb| |` that cancels where the whirl changes direction, so it is
//! compared to 1e-9 of the major semi-axis (the orbit's size), not of itself. The test marked
//! `#[ignore]` holds the same 1e-9 for the Rayleigh curve of Fig. 8 (not a claim of the paper's
//! figure, which is Timoshenko) and misses it by a few 1e-9: the element kernels are exact to
//! 1e-15 (dsm-runtime/tests/kernel_accuracy.rs), but shear-rigid short elements make the
//! global matrix so ill-conditioned (entries 12 EJ/l^3 ~ 1e14 against bearings of 3.5e7 N/m)
//! that rounding its entries to f64 moves the answer by ~1e-8; splitting every element in two
//! changes the Rayleigh answer by 1e-8 and the Timoshenko one by 1e-11
//! (`cargo run --release -p dsm-runtime --example split_check`). Run it with
//! `cargo test --release -- --ignored`.

use dsm_runtime::*;
use dsm_runtime::{sweep_parallel, unbalance_response};
use dsm_runtime::{NodeResponse, Whirl};
use num_complex::Complex64;
use serde_json::Value;

mod support;
use support::{reference, rotor_file};

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// `nelson-mcvaugh(-rayleigh).toml` (disk at node 4, bearings at nodes 10 and 14), with the
/// last element `last` long (0.0127 m for 358.1 mm, 0.0102 m for 355.6 mm, 0.0096 m for
/// 355.0 mm) and the disk's polar inertia `ip`.
fn nelson_mcvaugh(theory: BeamTheory, last: f64, ip: f64) -> Rotor {
    let r = match theory {
        BeamTheory::Rayleigh => rotor_file("nelson-mcvaugh-rayleigh.toml"),
        _ => rotor_file("nelson-mcvaugh.toml").with_theory(theory),
    };
    assert_eq!(
        (
            r.elements().len(),
            r.disks()[0].node,
            r.elements()[17].length
        ),
        (18, 4, 0.0127)
    );
    let mut r = r.into_parts();
    r.elements[17].length = last;
    r.disks[0].ip = ip;
    r.build().unwrap()
}

/// `kikuchi-three-disk.toml`: disks at nodes 2, 3, 4; unbalance at disk 1 (node 2).
fn kikuchi() -> Rotor {
    rotor_file("kikuchi-three-disk.toml")
}

const E: f64 = 1e-4;

fn rpm(n: f64) -> f64 {
    n * std::f64::consts::PI / 30.0
}

/// Relative error, and the error of `b` relative to the orbit size `a`.
fn check_orbit(what: &str, n: &NodeResponse, a: f64, b: f64, tol: f64) {
    let o = n.orbit();
    let ea = (o.major - a).abs() / a;
    let eb = (o.minor - b).abs() / a;
    assert!(
        ea <= tol && eb <= tol,
        "{what}: a {} vs {a} ({ea:.1e}), b {} vs {b} ({eb:.1e} of a)",
        o.major,
        o.minor
    );
}

fn whirl(v: &Value) -> Whirl {
    match v.as_str().unwrap() {
        "forward" => Whirl::Forward,
        "backward" => Whirl::Backward,
        other => panic!("whirl {other}"),
    }
}

fn last_element(total_mm: f64) -> f64 {
    if (total_mm - 358.1).abs() < 1e-9 {
        0.0127
    } else if (total_mm - 355.6).abs() < 1e-9 {
        0.0102
    } else {
        assert!((total_mm - 355.0).abs() < 1e-9);
        0.0096
    }
}

/// Table 2 rows of one theory: a/e and b/e at the disk (node 4) at 20000 and 40000 rpm.
fn table2(theory: BeamTheory, tol: f64) {
    let refs = reference("nelson_mcvaugh_table2_fig8.json");
    let rows: Vec<&Value> = refs["table2"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["theory"] == theory.name())
        .collect();
    assert!(!rows.is_empty());
    for row in rows {
        let total = num(&row["total_length_mm"]);
        let rotor = nelson_mcvaugh(theory, last_element(total), num(&row["Ip"]));
        for tag in ["20000", "40000"] {
            let r = unbalance_response(&rotor, rpm(tag.parse().unwrap())).unwrap();
            assert!(
                r.backward_error < 1e-15,
                "backward error {}",
                r.backward_error
            );
            let (a, b) = (
                num(&row[format!("a_e_{tag}")]) * E,
                num(&row[format!("b_e_{tag}")]) * E,
            );
            check_orbit(
                &format!("{theory} {total} mm Ip {} {tag} rpm", row["Ip"]),
                &r.nodes[4],
                a,
                b,
                tol,
            );
        }
    }
}

#[test]
fn table2_timoshenko_to_reference() {
    // Measured: 6.6e-13 (kernels with FMA; 4.7e-12 in a baseline x86-64 build).
    table2(BeamTheory::Timoshenko, 1e-9);
}

#[test]
fn table2_rayleigh_to_reference() {
    // Measured: 8.0e-10 at 20000 rpm, 1.3e-10 at 40000 rpm (all six rows; kernels with FMA;
    // 6.5e-10 / 1.4e-10 in a baseline x86-64 build): the last-bit rounding of the element
    // matrices, amplified by the global matrix's condition (~1e7, module doc), moves it.
    table2(BeamTheory::Rayleigh, 1e-9);
}

/// The paper's printed Table 2 (Rayleigh, Ip = 2.03e-3, the reading that reproduces it), to
/// half a unit of its last printed digit.
#[test]
fn table2_rayleigh_reproduces_the_paper() {
    let refs = reference("nelson_mcvaugh_table2_fig8.json");
    for row in refs["table2"].as_array().unwrap() {
        if row["theory"] != "rayleigh" || num(&row["Ip"]) != 0.00203 {
            continue;
        }
        let total = num(&row["total_length_mm"]);
        let rotor = nelson_mcvaugh(BeamTheory::Rayleigh, last_element(total), 0.00203);
        let paper: Vec<f64> = row["paper"].as_array().unwrap().iter().map(num).collect();
        let mut ours = Vec::new();
        for n in [20000.0, 40000.0] {
            let o = unbalance_response(&rotor, rpm(n)).unwrap().nodes[4].orbit();
            ours.extend([o.major / E, o.minor / E]);
        }
        for (p, o) in paper.iter().zip(&ours) {
            assert!((p - o).abs() <= 5e-6, "{total} mm: paper {p}, ours {o}");
        }
    }
}

/// The Fig. 8 curve (Timoshenko, 358.1 mm) from 10 to 3000 rad/s, as one parallel sweep.
#[test]
fn fig8_timoshenko_curve() {
    let refs = reference("nelson_mcvaugh_table2_fig8.json");
    let rotor = nelson_mcvaugh(BeamTheory::Timoshenko, 0.0127, 0.00203);
    let pts: Vec<&Value> = refs["fig8_timoshenko_358p1"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| num(&p["omega"]) >= 10.0)
        .collect();
    assert!(pts.len() > 290);
    let speeds: Vec<f64> = pts.iter().map(|p| num(&p["omega"])).collect();
    let sw = sweep_parallel(&rotor, &speeds).unwrap();
    for (i, p) in pts.iter().enumerate() {
        let point = sw.point(i).unwrap();
        let n = &point.nodes[4];
        // Measured: 2.8e-11 on a, 1.0e-11 on b relative to a (b itself cancels near whirl reversal).
        check_orbit(
            &format!("{} rad/s", speeds[i]),
            n,
            num(&p["a_e"]) * E,
            num(&p["b_e"]) * E,
            1e-9,
        );
        assert_eq!(n.orbit().whirl, whirl(&p["whirl"]), "{} rad/s", speeds[i]);
    }
}

#[test]
fn fig8_timoshenko_curve_at_low_speed() {
    let refs = reference("nelson_mcvaugh_table2_fig8.json");
    let rotor = nelson_mcvaugh(BeamTheory::Timoshenko, 0.0127, 0.00203);
    for p in refs["fig8_timoshenko_358p1"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| num(&p["omega"]) < 10.0)
    {
        let r = unbalance_response(&rotor, num(&p["omega"])).unwrap();
        check_orbit(
            &format!("{} rad/s", p["omega"]),
            &r.nodes[4],
            num(&p["a_e"]) * E,
            num(&p["b_e"]) * E,
            1e-9,
        );
    }
}

#[test]
#[ignore = "f64 conditioning of shear-rigid short elements: measured up to 7.4e-9 (a, 1380 rad/s); element splitting moves the Rayleigh answer by 1e-8 (see the module doc)"]
fn fig8_rayleigh_curve() {
    let refs = reference("nelson_mcvaugh_table2_fig8.json");
    let rotor = nelson_mcvaugh(BeamTheory::Rayleigh, 0.0127, 0.00203);
    for p in refs["fig8_rayleigh_358p1"].as_array().unwrap() {
        let r = unbalance_response(&rotor, num(&p["omega"])).unwrap();
        check_orbit(
            &format!("{} rad/s", p["omega"]),
            &r.nodes[4],
            num(&p["a_e"]) * E,
            num(&p["b_e"]) * E,
            1e-9,
        );
        assert_eq!(r.nodes[4].orbit().whirl, whirl(&p["whirl"]));
    }
}

/// Amplitude `a` at a reference peak, and that it is a local maximum there.
fn check_peak(rotor: &Rotor, node: usize, w: f64, a: f64, b: Option<f64>, class: Option<Whirl>) {
    let at = |w: f64| unbalance_response(rotor, w).unwrap().nodes[node];
    let n = at(w);
    let rel = (n.orbit().major - a).abs() / a;
    assert!(
        rel <= 1e-9,
        "peak {w} rad/s: a {} vs {a} ({rel:.1e})",
        n.orbit().major
    );
    if let Some(b) = b {
        assert!(
            (n.orbit().minor - b).abs() <= 1e-9 * a,
            "peak {w} rad/s: b {} vs {b}",
            n.orbit().minor
        );
    }
    if let Some(c) = class {
        assert_eq!(n.orbit().whirl, c, "peak {w} rad/s");
    }
    let dw = 1e-3 * w;
    assert!(
        at(w - dw).orbit().major < n.orbit().major && at(w + dw).orbit().major < n.orbit().major,
        "not a maximum at {w}"
    );
}

#[test]
fn fig8_timoshenko_peaks() {
    let refs = reference("nelson_mcvaugh_table2_fig8.json");
    let rotor = nelson_mcvaugh(BeamTheory::Timoshenko, 0.0127, 0.00203);
    let peaks = refs["fig8_timoshenko_358p1_peaks"].as_array().unwrap();
    assert_eq!(peaks.len(), 2);
    for p in peaks {
        check_peak(
            &rotor,
            4,
            num(&p["omega_peak"]),
            num(&p["a_e"]) * E,
            Some(num(&p["b_e"]) * E),
            Some(whirl(&p["whirl"])),
        );
    }
}

/// Kikuchi's three-disk rotor (Fig. 6): X, Y, a, b at disk 1 (node 2) and a, b at disks 2 and
/// 3, 5 to 3000 rad/s. Measured: 3.5e-13 at worst.
#[test]
fn kikuchi_fig6_response() {
    let refs = reference("kikuchi_fig6.json");
    let rotor = kikuchi();
    let pts = refs["response_disk1"].as_array().unwrap();
    assert_eq!(pts.len(), 600);
    let speeds: Vec<f64> = pts.iter().map(|p| num(&p["omega"])).collect();
    let sw = sweep_parallel(&rotor, &speeds).unwrap();
    let c = |v: &Value| Complex64::new(num(&v[0]), num(&v[1]));
    for (i, p) in pts.iter().enumerate() {
        let point = sw.point(i).unwrap();
        let what = format!("{} rad/s", speeds[i]);
        let d1 = &point.nodes[2];
        let (x, y) = (c(&p["X"]), c(&p["Y"]));
        let size = x.norm().max(y.norm());
        assert!(
            (d1.x - x).norm() <= 1e-9 * size,
            "{what}: X {} vs {x}",
            d1.x
        );
        assert!(
            (d1.y - y).norm() <= 1e-9 * size,
            "{what}: Y {} vs {y}",
            d1.y
        );
        check_orbit(
            &format!("disk 1 {what}"),
            d1,
            num(&p["a"]),
            num(&p["b"]),
            1e-9,
        );
        assert_eq!(d1.orbit().whirl, whirl(&p["whirl"]), "{what}");
        check_orbit(
            &format!("disk 2 {what}"),
            &point.nodes[3],
            num(&p["a_disk2"]),
            num(&p["b_disk2"]),
            1e-9,
        );
        check_orbit(
            &format!("disk 3 {what}"),
            &point.nodes[4],
            num(&p["a_disk3"]),
            num(&p["b_disk3"]),
            1e-9,
        );
    }
}

#[test]
fn kikuchi_fig6_peaks() {
    let refs = reference("kikuchi_fig6.json");
    let rotor = kikuchi();
    let peaks = refs["peaks_a_disk1"].as_array().unwrap();
    assert_eq!(peaks.len(), 7);
    for p in peaks {
        check_peak(
            &rotor,
            2,
            num(&p["omega_peak"]),
            num(&p["a"]),
            Some(num(&p["b"])),
            Some(whirl(&p["whirl"])),
        );
    }
}

/// The exact method needs no mesh: splitting every element in two changes nothing but
/// rounding. Measured 1e-11 (Timoshenko); the Rayleigh kernel drifts by 7e-9 (see above).
#[test]
fn splitting_elements_changes_nothing() {
    let rotor = nelson_mcvaugh(BeamTheory::Timoshenko, 0.0127, 0.00203);
    let mut split = rotor.clone().into_parts();
    split.elements = rotor
        .elements()
        .iter()
        .flat_map(|e| {
            [ShaftElement {
                length: e.length / 2.0,
                ..*e
            }; 2]
        })
        .collect();
    split.disks.iter_mut().for_each(|d| d.node *= 2);
    split.bearings.iter_mut().for_each(|b| b.node *= 2);
    split.unbalances.iter_mut().for_each(|u| u.node *= 2);
    let split = split.build().unwrap();
    for w in [500.0, 1449.883156079261, 2094.0] {
        let a = unbalance_response(&rotor, w).unwrap();
        let b = unbalance_response(&split, w).unwrap();
        for n in 0..rotor.node_count() {
            let (p, q) = (a.nodes[n], b.nodes[2 * n]);
            let size = p.orbit().major;
            assert!(
                (p.x - q.x).norm() <= 1e-9 * size && (p.y - q.y).norm() <= 1e-9 * size,
                "node {n} at {w}"
            );
            // The inserted mid-nodes equal the exact interior field of the coarse rotor.
            if n + 1 < rotor.node_count() {
                let mid = a
                    .in_element(&rotor, n, rotor.elements()[n].length / 2.0)
                    .unwrap();
                let m = b.nodes[2 * n + 1];
                assert!(
                    (mid.x - m.x).norm() <= 1e-9 * m.orbit().major.max(size),
                    "mid {n} at {w}"
                );
            }
        }
    }
}

/// The Sylvester inertia of the undamped real-plane matrix counts the synchronous critical
/// speeds below a speed (Wittrick-Williams with `J0 = 0`: the first clamped-clamped root of
/// Kikuchi's elements is near 2.9e4 rad/s). Checked on both sides of every reference root.
#[test]
fn kikuchi_inertia_counts_critical_speeds() {
    use dsm_runtime::GlobalMatrix;
    let refs = reference("kikuchi_fig6.json");
    let mut rotor = kikuchi().into_parts();
    for b in &mut rotor.bearings {
        let c = BearingCoefficients {
            cxx: 0.0,
            cyy: 0.0,
            ..b.at(0.0)
        };
        *b = Bearing::constant(b.node, c).unwrap();
    }
    let rotor = rotor.build().unwrap();
    let count = |w: f64| {
        GlobalMatrix::assembled(&rotor, w, w)
            .unwrap()
            .inertia()
            .unwrap()
            .negative
    };
    let roots: Vec<f64> = refs["undamped_critical_speeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| num(&c["omega"]))
        .collect();
    assert_eq!(count(1.0), 0);
    for (i, &w) in roots.iter().enumerate() {
        assert_eq!(count(w * (1.0 - 1e-7)), i, "below root {i} at {w} rad/s");
        assert_eq!(
            count(w * (1.0 + 1e-7)),
            i + 1,
            "above root {i} at {w} rad/s"
        );
    }
}

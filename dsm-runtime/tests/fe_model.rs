//! The finite-element model (`fe`) against the independent 40-digit FE and DSM results in
//! `tests/data/reference/`.

use dsm_runtime::fe::{
    critical_speeds, critical_speeds_real_plane, damped_eigenvalues, unbalance_response,
    unbalance_response_complex, whirl_speeds, whirl_speeds_real_plane, FeModel, Mesh, Whirl,
};
use dsm_runtime::{
    BeamTheory, Bearing, BearingCoefficients, Disk, Material, Rotor, ShaftElement, Support,
    SupportKind, Unbalance,
};
use serde_json::Value;

fn reference(file: &str) -> Value {
    let path = format!(
        "{}/../tests/data/reference/{file}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).expect("valid json")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Raffa & Vatta Fig. 4: pinned at nodes 0 and 1, overhung disk at node 2.
fn fig4(theory: BeamTheory) -> Rotor {
    let steel = Material::with_poisson(2.06e11, 7800.0, 0.3).unwrap();
    let el = |l| ShaftElement::new(l, 0.02, 0.0, steel, None, theory).unwrap();
    Rotor::new(
        "raffa-vatta-fig4",
        vec![el(0.6), el(0.3)],
        vec![Disk::new(2, 15.4017, 0.24065, 0.48130).unwrap()],
        vec![],
        vec![
            Support {
                node: 0,
                kind: SupportKind::Pinned,
            },
            Support {
                node: 1,
                kind: SupportKind::Pinned,
            },
        ],
        vec![Unbalance::new(2, 1e-4, 0.0).unwrap()],
    )
    .unwrap()
}

fn fig4_mesh(name: &str) -> Mesh {
    match name {
        "2" => Mesh::PerElement(vec![1, 1]),
        "3" => Mesh::PerElement(vec![2, 1]),
        other => {
            let n: usize = other.parse().unwrap();
            Mesh::PerElement(vec![2 * n / 3, n / 3])
        }
    }
}

#[test]
fn fig4_forward_critical_speeds_match_the_fe_columns() {
    let r = reference("fig4_table1.json");
    let rotor = fig4(BeamTheory::Timoshenko);
    assert!((rotor.elements()[0].kappa - r["kappa"].as_f64().unwrap()).abs() < 1e-15);
    let mut worst = 0.0_f64;
    for (mesh, values) in r["fe_columns"].as_object().unwrap() {
        let model = FeModel::new(&rotor, &fig4_mesh(mesh)).unwrap();
        let w = critical_speeds(&model, Whirl::Forward).unwrap();
        let expected = floats(values);
        assert!(w.len() >= expected.len(), "mesh {mesh}: {} roots", w.len());
        for (i, (a, b)) in w.iter().zip(&expected).enumerate() {
            let e = rel(*a, *b);
            println!(
                "mesh {mesh:>2} mode {:>2}: {a:.10} vs {b:.10}  rel {e:.2e}",
                i + 1
            );
            worst = worst.max(e);
        }
    }
    println!("worst {worst:.2e}");
    assert!(worst <= 1e-9);
}

/// The converged cross-check columns were computed on a (32, 32) mesh: 32 equal finite elements
/// in each rotor element (found by search over all meshes up to (100, 60)).
#[test]
fn fig4_crosscheck_critical_speeds_on_the_32_32_mesh() {
    let r = reference("fig4_table1.json");
    let model = FeModel::new(&fig4(BeamTheory::Timoshenko), &Mesh::Uniform(32)).unwrap();
    for (key, whirl) in [
        ("fe_crosscheck_forward", Whirl::Forward),
        ("fe_crosscheck_backward", Whirl::Backward),
    ] {
        let w = critical_speeds(&model, whirl).unwrap();
        let rows = r[key].as_array().unwrap();
        let mut worst = 0.0_f64;
        for (i, row) in rows.iter().enumerate() {
            let (fe, dsm) = (row["fe"].as_f64().unwrap(), row["dsm"].as_f64().unwrap());
            let e = rel(w[i], fe);
            println!(
                "{key} {:>2}: {:.10} vs FE {fe:.10} rel {e:.2e}; vs DSM rel {:.2e}",
                i + 1,
                w[i],
                rel(w[i], dsm)
            );
            worst = worst.max(e);
        }
        println!("{key}: worst {worst:.2e}");
        assert!(worst <= 1e-9, "{key}");
    }
}

/// Nelson & McVaugh (1976), Rayleigh, 358.1 mm, Ip = 2.03e-3: the unbalance e = 1e-4 m.
fn nelson_mcvaugh(theory: BeamTheory) -> Rotor {
    let steel = Material::with_poisson(2.078e11, 7806.0, 0.3).unwrap();
    #[rustfmt::skip]
    let geometry: [(f64, f64, f64); 18] = [
        (0.0127, 0.0102, 0.0), (0.0381, 0.0204, 0.0), (0.0254, 0.0152, 0.0), (0.0127, 0.0406, 0.0),
        (0.0127, 0.0406, 0.0), (0.0051, 0.066, 0.0), (0.0076, 0.066, 0.0304), (0.0127, 0.0508, 0.0356),
        (0.0076, 0.0508, 0.0), (0.0305, 0.0254, 0.0), (0.0254, 0.0254, 0.0), (0.0381, 0.0304, 0.0),
        (0.0381, 0.0304, 0.0), (0.0203, 0.0254, 0.0), (0.0178, 0.0254, 0.0), (0.0102, 0.0762, 0.0),
        (0.0304, 0.0406, 0.0), (0.0127, 0.0406, 0.0304),
    ];
    let elements = geometry
        .iter()
        .map(|&(l, od, id)| ShaftElement::new(l, od, id, steel, None, theory).unwrap())
        .collect();
    let coefficients = BearingCoefficients {
        kxx: 3.503e7,
        kxy: -0.876e7,
        kyx: -0.876e7,
        kyy: 3.503e7,
        cxx: 1.752e3,
        cyy: 1.752e3,
        ..Default::default()
    };
    Rotor::new(
        "nelson-mcvaugh-rayleigh",
        elements,
        vec![Disk::new(4, 1.401, 0.00136, 0.00203).unwrap()],
        vec![
            Bearing::constant(10, coefficients).unwrap(),
            Bearing::constant(14, coefficients).unwrap(),
        ],
        vec![],
        vec![Unbalance::new(4, 1.401e-4, 0.0).unwrap()],
    )
    .unwrap()
}

fn nelson_mcvaugh_disk_orbits(model: &FeModel) -> Vec<f64> {
    let e = 1e-4;
    let rpm = |n: f64| n * 2.0 * std::f64::consts::PI / 60.0;
    let mut out = Vec::new();
    for speed in [rpm(20000.0), rpm(40000.0)] {
        let disk = unbalance_response(model, speed).unwrap()[4];
        out.push(disk.semi_major() / e);
        out.push(disk.semi_minor() / e);
    }
    out
}

/// `fe_crosscheck_358p1_rayleigh`: (a/e, b/e) at 20000 and 40000 rpm at the disk.
///
/// The file's nsub = 1 and 2 columns agree to about 1e-9. Its nsub = 4 and 8 columns do not
/// converge (nsub = 8 lies 3e-6 from the exact value, farther than nsub = 2): they carry the
/// rounding of a plain double-precision solve, whose assembled stiffness of the sub-millimetre,
/// 66 mm thick elements does not annihilate their rigid-body motion (this model reproduces
/// that pollution without its iterative refinement). So the refined columns are checked
/// instead against the exact Table 2 values, with the h^4 convergence of the Rayleigh element.
#[test]
fn nelson_mcvaugh_rayleigh_response_matches_the_fe_crosscheck() {
    let r = reference("nelson_mcvaugh_table2_fig8.json");
    let rotor = nelson_mcvaugh(BeamTheory::Rayleigh);
    let row = &r["table2"][0];
    assert_eq!(row["total_length_mm"].as_f64(), Some(358.1));
    assert_eq!(row["theory"].as_str(), Some("rayleigh"));
    let exact: Vec<f64> = ["a_e_20000", "b_e_20000", "a_e_40000", "b_e_40000"]
        .iter()
        .map(|k| row[*k].as_f64().unwrap())
        .collect();
    let mut errors = Vec::new();
    for row in r["fe_crosscheck_358p1_rayleigh"].as_array().unwrap() {
        let nsub = row["nsub"].as_u64().unwrap() as usize;
        let expected = floats(&row["values"]);
        let got = nelson_mcvaugh_disk_orbits(&FeModel::new(&rotor, &Mesh::Uniform(nsub)).unwrap());
        let mut worst = (0.0_f64, 0.0_f64);
        for ((g, x), ex) in got.iter().zip(&expected).zip(&exact) {
            println!(
                "nsub {nsub}: {g:.12} vs file {x:.12} rel {:.2e}; vs exact rel {:.2e}",
                rel(*g, *x),
                rel(*g, *ex)
            );
            worst = (worst.0.max(rel(*g, *x)), worst.1.max(rel(*g, *ex)));
        }
        if nsub <= 2 {
            assert!(
                worst.0 <= 2e-9,
                "nsub {nsub}: {:.2e} from the file",
                worst.0
            );
        }
        errors.push((nsub, worst.1));
    }
    // Discretisation error against the exact (DSM) values: h^4 down to a few 1e-9.
    let err = |n: usize| errors.iter().find(|e| e.0 == n).unwrap().1;
    assert!(err(1) < 2e-5 && err(8) < 5e-9, "{errors:?}");
    for (coarse, fine) in [(1, 2), (2, 4), (4, 8)] {
        let ratio = err(coarse) / err(fine);
        assert!(
            (10.0..25.0).contains(&ratio),
            "nsub {coarse} -> {fine}: ratio {ratio}"
        );
    }
}

/// Kikuchi's three-disk rotor as reconstructed in `rotors/kikuchi-three-disk.toml`.
fn kikuchi() -> Rotor {
    let steel = Material::with_poisson(2.07e11, 7750.0, 0.3).unwrap();
    let el = |l| {
        ShaftElement::new(
            l,
            0.04,
            0.0,
            steel,
            Some(0.680272108843537),
            BeamTheory::Timoshenko,
        )
        .unwrap()
    };
    let bearing = BearingCoefficients {
        kxx: 1.0e7,
        kyy: 5.0e6,
        cxx: 2.0e3,
        cyy: 2.0e3,
        ..Default::default()
    };
    let disk = |n| Disk::new(n, 13.47, 0.0511, 0.102).unwrap();
    Rotor::new(
        "kikuchi-three-disk",
        vec![el(0.131), el(0.2), el(0.2), el(0.2), el(0.2), el(0.131)],
        vec![disk(2), disk(3), disk(4)],
        vec![
            Bearing::constant(1, bearing).unwrap(),
            Bearing::constant(5, bearing).unwrap(),
        ],
        vec![],
        vec![Unbalance::new(2, 1.347e-4, 0.0).unwrap()],
    )
    .unwrap()
}

/// `fe_crosscheck_critical` was computed with 12 finite elements per rotor element (found by
/// search over 1..16). The whirl class and forward share come from the DSM table.
#[test]
fn kikuchi_critical_speeds_match_the_fe_crosscheck() {
    let r = reference("kikuchi_fig6.json");
    let model = FeModel::new(&kikuchi(), &Mesh::Uniform(12)).unwrap();
    let w = critical_speeds_real_plane(&model).unwrap();
    let rows = r["fe_crosscheck_critical"].as_array().unwrap();
    let classes = r["undamped_critical_speeds"].as_array().unwrap();
    let mut worst = 0.0_f64;
    for (i, (row, class)) in rows.iter().zip(classes).enumerate() {
        let fe = row["fe"].as_f64().unwrap();
        let share = class["forward_energy_fraction"].as_f64().unwrap();
        println!(
            "{:>2}: {:.10} vs FE {fe:.10} rel {:.2e}; forward share {:.6} vs DSM {share:.6} ({})",
            i + 1,
            w[i].speed,
            rel(w[i].speed, fe),
            w[i].forward_fraction,
            class["whirl"]
        );
        worst = worst.max(rel(w[i].speed, fe));
        assert_eq!(
            w[i].forward_fraction > 0.5,
            class["whirl"] == "forward",
            "mode {}",
            i + 1
        );
        assert!(
            (w[i].forward_fraction - share).abs() < 2e-3,
            "mode {}",
            i + 1
        );
    }
    println!("worst {worst:.2e}");
    assert!(worst <= 1e-9);
}

/// `fe_crosscheck_response`: a and b at disk 1 with 2 and 8 finite elements per rotor element.
#[test]
fn kikuchi_response_matches_the_fe_crosscheck() {
    let r = reference("kikuchi_fig6.json");
    let rotor = kikuchi();
    let mut worst = 0.0_f64;
    for (n, key) in [(2, "fe2"), (8, "fe8")] {
        let model = FeModel::new(&rotor, &Mesh::Uniform(n)).unwrap();
        for row in r["fe_crosscheck_response"].as_array().unwrap() {
            let speed = row["omega"].as_f64().unwrap();
            let disk1 = unbalance_response(&model, speed).unwrap()[2];
            for (got, k) in [(disk1.semi_major(), "a"), (disk1.semi_minor(), "b")] {
                let want = row[format!("{key}_{k}")].as_f64().unwrap();
                let dsm = row[format!("dsm_{k}")].as_f64().unwrap();
                println!(
                    "{key} {speed} {k}: {got:.12e} vs {want:.12e} rel {:.2e} (vs DSM {:.2e})",
                    rel(got, want),
                    rel(got, dsm)
                );
                worst = worst.max(rel(got, want));
            }
        }
    }
    println!("worst {worst:.2e}");
    assert!(worst <= 1e-8);
}

/// `damped_whirl`: `lam_fe` (mesh not stated) and the exact `lam` at three spins; the FE
/// model on 12 elements per rotor element must sit within the discretisation error of both.
#[test]
fn kikuchi_damped_eigenvalues_match_the_reference() {
    let r = reference("kikuchi_fig6.json");
    let model = FeModel::new(&kikuchi(), &Mesh::Uniform(12)).unwrap();
    let c = |v: &Value| num_complex::Complex64::new(v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
    let (mut worst_fe, mut worst_dsm) = (0.0_f64, 0.0_f64);
    for row in r["damped_whirl"].as_array().unwrap() {
        let spin = row["spin"].as_f64().unwrap();
        let lam = damped_eigenvalues(&model, spin).unwrap();
        for (i, (fe, dsm)) in row["lam_fe"]
            .as_array()
            .unwrap()
            .iter()
            .zip(row["lam"].as_array().unwrap())
            .enumerate()
        {
            let (fe, dsm) = (c(fe), c(dsm));
            let (e_fe, e_dsm) = (
                (lam[i] - fe).norm() / fe.norm(),
                (lam[i] - dsm).norm() / dsm.norm(),
            );
            println!(
                "spin {spin} {i}: {:.9} vs FE {fe:.9} ({e_fe:.2e}), DSM {dsm:.9} ({e_dsm:.2e})",
                lam[i]
            );
            worst_fe = worst_fe.max(e_fe);
            worst_dsm = worst_dsm.max(e_dsm);
        }
    }
    println!("worst vs lam_fe {worst_fe:.2e}, vs lam {worst_dsm:.2e}");
    assert!(worst_fe <= 3e-7 && worst_dsm <= 2e-6);
}

/// Shear-deformable elements converge like h^2 + h^4 (the interdependent shear strain is
/// constant per element), shear-free ones like h^4 + h^6: two Richardson steps over meshes
/// (n, n/2) for n = 16, 32, 64.
fn extrapolated(levels: [&[f64]; 3], order: i32) -> Vec<f64> {
    let step = |c: &[f64], x: &[f64], p: i32| -> Vec<f64> {
        let f = 2.0_f64.powi(p);
        c.iter()
            .zip(x)
            .map(|(c, x)| (f * x - c) / (f - 1.0))
            .collect()
    };
    let a = step(levels[0], levels[1], order);
    let b = step(levels[1], levels[2], order);
    step(&a, &b, order + 2)
}

fn fig4_meshes(rotor: &Rotor) -> [FeModel; 3] {
    [16, 32, 64].map(|n| FeModel::new(rotor, &Mesh::PerElement(vec![n, n / 2])).unwrap())
}

#[test]
fn fig4_other_theories_converge_to_the_exact_critical_speeds() {
    let r = reference("fig4_table1.json");
    let mut worst = 0.0_f64;
    for (name, theory, order) in [
        ("rayleigh", BeamTheory::Rayleigh, 4),
        ("shear", BeamTheory::Shear, 2),
        ("euler", BeamTheory::EulerBernoulli, 4),
    ] {
        let rotor = fig4(theory);
        for (key, whirl) in [("forward", Whirl::Forward), ("backward", Whirl::Backward)] {
            let exact = floats(&r["other_theories_same_geometry"][name][key]);
            let w = fig4_meshes(&rotor).map(|m| critical_speeds(&m, whirl).unwrap());
            let x = extrapolated([&w[0], &w[1], &w[2]], order);
            for (i, e) in exact.iter().enumerate().take(6) {
                println!(
                    "{name} {key} {}: {:.9} (fine {:.9}) vs exact {e:.9}: rel {:.2e}",
                    i + 1,
                    x[i],
                    w[2][i],
                    rel(x[i], *e)
                );
                worst = worst.max(rel(x[i], *e));
            }
        }
    }
    println!("worst {worst:.2e}");
    assert!(worst < 1e-7);
}

#[test]
fn fig4_whirl_speeds_converge_to_the_exact_ones() {
    let r = reference("fig4_table1.json");
    let rotor = fig4(BeamTheory::Timoshenko);
    let models = fig4_meshes(&rotor);
    let mut worst = 0.0_f64;
    for row in r["whirl_speeds"].as_array().unwrap() {
        let spin = row["spin"].as_f64().unwrap();
        let w = [0, 1, 2].map(|i| whirl_speeds(&models[i], spin).unwrap());
        for key in ["forward", "backward"] {
            let pick = |s: &dsm_runtime::fe::WhirlSpeeds| {
                if key == "forward" {
                    s.forward.clone()
                } else {
                    s.backward.clone()
                }
            };
            let exact = floats(&row[key]);
            let x = extrapolated([&pick(&w[0]), &pick(&w[1]), &pick(&w[2])], 2);
            for (i, e) in exact.iter().enumerate().take(6) {
                println!(
                    "spin {spin} {key} {}: {:.9} vs exact {e:.9}: rel {:.2e}",
                    i + 1,
                    x[i],
                    rel(x[i], *e)
                );
                worst = worst.max(rel(x[i], *e));
            }
        }
        // The real-plane form of the same isotropic rotor has the same roots, |l| once each.
        let mut both: Vec<f64> = w[0]
            .forward
            .iter()
            .chain(&w[0].backward)
            .map(|l| l.abs())
            .collect();
        both.sort_by(f64::total_cmp);
        let plane = whirl_speeds_real_plane(&models[0], spin).unwrap();
        for (a, b) in both.iter().zip(&plane).take(12) {
            assert!(rel(b.speed, *a) < 1e-11, "spin {spin}: {a} vs {}", b.speed);
        }
    }
    println!("worst {worst:.2e}");
    assert!(worst < 5e-8);
}

/// On an isotropic rotor the complex and the real-plane forms are the same model.
#[test]
fn fig4_complex_and_real_plane_forms_agree() {
    let model = FeModel::new(&fig4(BeamTheory::Timoshenko), &Mesh::PerElement(vec![4, 2])).unwrap();
    let mut both = critical_speeds(&model, Whirl::Forward).unwrap();
    let backward = critical_speeds(&model, Whirl::Backward).unwrap();
    both.extend(&backward);
    both.sort_by(f64::total_cmp);
    let plane = critical_speeds_real_plane(&model).unwrap();
    assert_eq!(both.len(), plane.len());
    for (a, b) in both.iter().zip(&plane) {
        assert!(rel(b.speed, *a) < 1e-11, "{a} vs {}", b.speed);
        let is_backward = backward.iter().any(|w| rel(*w, *a) < 1e-11);
        assert_eq!(b.forward_fraction > 0.5, !is_backward);
    }
    for speed in [10.0, 500.0, 2000.0] {
        let c = unbalance_response_complex(&model, speed).unwrap();
        let p = unbalance_response(&model, speed).unwrap();
        for (c, p) in c.iter().zip(&p).skip(1) {
            assert!(
                (c.x - p.x).norm() <= 1e-12 * p.x.norm() + 1e-30,
                "{c:?} vs {p:?}"
            );
            assert!((c.y - p.y).norm() <= 1e-12 * p.y.norm() + 1e-30);
            assert!(p.backward().norm() <= 1e-12 * p.forward().norm() + 1e-30);
        }
    }
}

/// The Rayleigh element converges like h^4; on this rotor's sub-millimetre, 76 mm thick
/// elements the assembled stiffness alone is too rounded for that to show beyond nsub = 4
/// (the first critical speed would rise again from nsub = 4 to 8).
#[test]
fn nelson_mcvaugh_critical_speeds_converge_like_h4() {
    let rotor = nelson_mcvaugh(BeamTheory::Rayleigh);
    let w: Vec<Vec<f64>> = [1, 2, 4, 8]
        .iter()
        .map(|&n| {
            let model = FeModel::new(&rotor, &Mesh::Uniform(n)).unwrap();
            critical_speeds_real_plane(&model)
                .unwrap()
                .iter()
                .take(4)
                .map(|c| c.speed)
                .collect()
        })
        .collect();
    for mode in 0..4 {
        let d: Vec<f64> = (0..3).map(|i| w[i][mode] - w[i + 1][mode]).collect();
        println!(
            "mode {}: {:?}, differences {d:?}",
            mode + 1,
            w.iter().map(|x| x[mode]).collect::<Vec<_>>()
        );
        for k in 0..2 {
            let ratio = d[k] / d[k + 1];
            assert!(
                (10.0..22.0).contains(&ratio),
                "mode {}: ratio {ratio}",
                mode + 1
            );
        }
    }
}

/// Table 2's Timoshenko row (358.1 mm): the shear-deformable response converges like
/// h^2 + h^4, so two Richardson steps over nsub = 2, 4, 8 must land on the exact values.
#[test]
fn nelson_mcvaugh_timoshenko_response_converges_to_the_exact_one() {
    let r = reference("nelson_mcvaugh_table2_fig8.json");
    let row = r["table2"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["theory"] == "timoshenko")
        .unwrap();
    assert_eq!(row["total_length_mm"].as_f64(), Some(358.1));
    let exact: Vec<f64> = ["a_e_20000", "b_e_20000", "a_e_40000", "b_e_40000"]
        .iter()
        .map(|k| row[*k].as_f64().unwrap())
        .collect();
    let rotor = nelson_mcvaugh(BeamTheory::Timoshenko);
    let levels: Vec<Vec<f64>> = [2, 4, 8]
        .iter()
        .map(|&n| nelson_mcvaugh_disk_orbits(&FeModel::new(&rotor, &Mesh::Uniform(n)).unwrap()))
        .collect();
    let x = extrapolated([&levels[0], &levels[1], &levels[2]], 2);
    for i in 0..4 {
        println!(
            "{i}: nsub 8 {:.10} extrapolated {:.10} exact {:.10}: rel {:.2e} / {:.2e}",
            levels[2][i],
            x[i],
            exact[i],
            rel(levels[2][i], exact[i]),
            rel(x[i], exact[i])
        );
        assert!(rel(x[i], exact[i]) < 1e-10, "{i}");
    }
    // Fig. 8's Timoshenko curve, near the two resonances and beyond.
    let models = [2, 4, 8].map(|n| FeModel::new(&rotor, &Mesh::Uniform(n)).unwrap());
    for point in r["fig8_timoshenko_358p1"].as_array().unwrap() {
        let speed = point["omega"].as_f64().unwrap();
        if ![500.0, 1450.0, 1720.0, 3000.0].contains(&speed) {
            continue;
        }
        let [a, b] = ["a_e", "b_e"].map(|k| point[k].as_f64().unwrap());
        let orbits = models.each_ref().map(|m| {
            let disk = unbalance_response(m, speed).unwrap()[4];
            assert_eq!(disk.is_backward(), point["whirl"] == "backward", "{speed}");
            vec![disk.semi_major() / 1e-4, disk.semi_minor() / 1e-4]
        });
        let x = extrapolated([&orbits[0], &orbits[1], &orbits[2]], 2);
        println!(
            "fig8 {speed}: a {:.10} vs {a:.10}, b {:.10} vs {b:.10}",
            x[0], x[1]
        );
        assert!(rel(x[0], a) < 1e-8 && rel(x[1], b) < 1e-8, "{speed}");
    }
}

#[test]
fn analyses_refuse_what_they_cannot_model() {
    use dsm_runtime::fe::FeError;
    let fig4 = fig4(BeamTheory::Timoshenko);
    assert!(matches!(
        FeModel::new(&fig4, &Mesh::PerElement(vec![2])),
        Err(FeError::Mesh {
            given: 1,
            elements: 2
        })
    ));
    assert!(matches!(
        FeModel::new(&fig4, &Mesh::Uniform(0)),
        Err(FeError::Mesh { .. })
    ));
    let mut free = fig4.clone().into_parts();
    free.supports.clear();
    let free = free.build().unwrap();
    let model = FeModel::new(&free, &Mesh::Uniform(2)).unwrap();
    assert_eq!(
        critical_speeds(&model, Whirl::Forward),
        Err(FeError::Unsupported)
    );
    let model = FeModel::new(&nelson_mcvaugh(BeamTheory::Rayleigh), &Mesh::Uniform(1)).unwrap();
    assert_eq!(
        critical_speeds(&model, Whirl::Forward),
        Err(FeError::AnisotropicBearing { node: 10 })
    );
    assert!(matches!(
        whirl_speeds(&model, 100.0),
        Err(FeError::AnisotropicBearing { .. })
    ));
    assert!(matches!(
        unbalance_response(&model, f64::NAN),
        Err(FeError::NonFiniteSpeed(_))
    ));
    let mut circulatory = nelson_mcvaugh(BeamTheory::Rayleigh).into_parts();
    for b in &mut circulatory.bearings {
        let mut c = b.at(0.0);
        c.kyx = -c.kxy;
        *b = Bearing::constant(b.node, c).unwrap();
    }
    let circulatory = circulatory.build().unwrap();
    let model = FeModel::new(&circulatory, &Mesh::Uniform(1)).unwrap();
    assert_eq!(
        critical_speeds_real_plane(&model),
        Err(FeError::NonSymmetricBearing { node: 10 })
    );
    // The response and the damped eigenvalues need no symmetry.
    assert!(unbalance_response(&model, 2000.0).is_ok());
    assert!(damped_eigenvalues(&model, 2000.0).is_ok());
}

/// A rotor clamped at its last node: the real-plane FE model has no DOFs there, which once made
/// its whirl classification index past the end. Its whirl speeds must match the exact DSM ones.
#[test]
fn fe_real_plane_whirl_speeds_with_the_last_node_clamped() {
    let steel = Material::with_poisson(2.06e11, 7800.0, 0.3).unwrap();
    let el = |l| ShaftElement::new(l, 0.02, 0.0, steel, None, BeamTheory::Timoshenko).unwrap();
    let rotor = Rotor::new(
        "overhung-clamped-last",
        vec![el(0.3), el(0.6)],
        vec![Disk::new(0, 15.4017, 0.24065, 0.48130).unwrap()],
        vec![],
        vec![Support {
            node: 2,
            kind: SupportKind::Clamped,
        }],
        vec![],
    )
    .unwrap();
    let spin = 500.0;
    let model = FeModel::new(&rotor, &Mesh::Uniform(32)).unwrap();
    let fe = whirl_speeds_real_plane(&model, spin).unwrap();
    let exact =
        dsm_runtime::whirl_speeds(&rotor, spin, dsm_runtime::CriticalQuery::First(6)).unwrap();
    for (f, e) in fe.iter().zip(&exact) {
        println!(
            "fe {:.9} ({:.3}) exact {:.9} ({:.3})",
            f.speed, f.forward_fraction, e.speed, e.forward_fraction
        );
        assert!(rel(f.speed, e.speed) < 2e-6, "{} vs {}", f.speed, e.speed);
        // Both models must agree on the sense of whirl (these modes are purely one or the other).
        assert!((f.forward_fraction - e.forward_fraction).abs() < 1e-3);
    }
}

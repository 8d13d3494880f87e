//! The finite-element reference model against the independent 40-digit FE and DSM results in
//! `shared/reference/`.

use dsm_runtime::reference::fe::{
    critical_speeds, critical_speeds_real_plane, damped_eigenvalues, unbalance_response,
    unbalance_response_complex, whirl_speeds, FeModel, Mesh, Whirl,
};
use dsm_runtime::{
    BeamTheory, Bearing, BearingCoefficients, Disk, Material, Rotor, ShaftElement, Support, SupportKind,
    Unbalance,
};
use serde_json::Value;

fn reference(file: &str) -> Value {
    // `shared/` sits next to the workspace root of the main checkout; worktrees live one level
    // deeper, so look upwards.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .map(|a| a.join("shared/reference"))
        .find(|p| p.is_dir())
        .expect("shared/reference next to the workspace");
    let path = dir.join(file).display().to_string();
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).expect("valid json")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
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
            Support { node: 0, kind: SupportKind::Pinned },
            Support { node: 1, kind: SupportKind::Pinned },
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
    assert!((rotor.elements[0].kappa - r["kappa"].as_f64().unwrap()).abs() < 1e-15);
    let mut worst = 0.0_f64;
    for (mesh, values) in r["fe_columns"].as_object().unwrap() {
        let model = FeModel::new(&rotor, &fig4_mesh(mesh)).unwrap();
        let w = critical_speeds(&model, Whirl::Forward).unwrap();
        let expected = floats(values);
        assert!(w.len() >= expected.len(), "mesh {mesh}: {} roots", w.len());
        for (i, (a, b)) in w.iter().zip(&expected).enumerate() {
            let e = rel(*a, *b);
            println!("mesh {mesh:>2} mode {:>2}: {a:.10} vs {b:.10}  rel {e:.2e}", i + 1);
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
    for (key, whirl) in [("fe_crosscheck_forward", Whirl::Forward), ("fe_crosscheck_backward", Whirl::Backward)] {
        let w = critical_speeds(&model, whirl).unwrap();
        let rows = r[key].as_array().unwrap();
        let mut worst = 0.0_f64;
        for (i, row) in rows.iter().enumerate() {
            let (fe, dsm) = (row["fe"].as_f64().unwrap(), row["dsm"].as_f64().unwrap());
            let e = rel(w[i], fe);
            println!("{key} {:>2}: {:.10} vs FE {fe:.10} rel {e:.2e}; vs DSM rel {:.2e}", i + 1, w[i], rel(w[i], dsm));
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
        vec![Bearing::constant(10, coefficients).unwrap(), Bearing::constant(14, coefficients).unwrap()],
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
    let exact: Vec<f64> =
        ["a_e_20000", "b_e_20000", "a_e_40000", "b_e_40000"].iter().map(|k| row[*k].as_f64().unwrap()).collect();
    let mut errors = Vec::new();
    for row in r["fe_crosscheck_358p1_rayleigh"].as_array().unwrap() {
        let nsub = row["nsub"].as_u64().unwrap() as usize;
        let expected = floats(&row["values"]);
        let got = nelson_mcvaugh_disk_orbits(&FeModel::new(&rotor, &Mesh::Uniform(nsub)).unwrap());
        let mut worst = (0.0_f64, 0.0_f64);
        for ((g, x), ex) in got.iter().zip(&expected).zip(&exact) {
            println!("nsub {nsub}: {g:.12} vs file {x:.12} rel {:.2e}; vs exact rel {:.2e}", rel(*g, *x), rel(*g, *ex));
            worst = (worst.0.max(rel(*g, *x)), worst.1.max(rel(*g, *ex)));
        }
        if nsub <= 2 {
            assert!(worst.0 <= 2e-9, "nsub {nsub}: {:.2e} from the file", worst.0);
        }
        errors.push((nsub, worst.1));
    }
    // Discretisation error against the exact (DSM) values: h^4 down to a few 1e-9.
    let err = |n: usize| errors.iter().find(|e| e.0 == n).unwrap().1;
    assert!(err(1) < 2e-5 && err(8) < 5e-9, "{errors:?}");
    for (coarse, fine) in [(1, 2), (2, 4), (4, 8)] {
        let ratio = err(coarse) / err(fine);
        assert!((10.0..25.0).contains(&ratio), "nsub {coarse} -> {fine}: ratio {ratio}");
    }
}

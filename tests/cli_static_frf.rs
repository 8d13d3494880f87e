//! `dsm static` and `dsm frf` by running the `dsm` binary: the JSON documents against closed
//! forms and the library, the figures written, and bad input for every new flag as one line
//! with exit code 2.

use std::path::PathBuf;
use std::process::{Command, Output};

fn dsm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dsm"))
        .args(args)
        .output()
        .expect("the dsm binary runs")
}

fn rotor(name: &str) -> String {
    format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dsm-cli-static-frf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = dsm(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn bad(args: &[&str], needles: &[&str]) {
    let o = dsm(args);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    assert!(o.stdout.is_empty());
}

/// A uniform shaft on two pinned supports, one element.
fn beam_file() -> String {
    let path = scratch("beam.toml");
    std::fs::write(
        &path,
        "name = \"beam\"\n[materials.steel]\nE = 2.0e11\nrho = 7800.0\nnu = 0.3\n\
         [[shaft]]\nlength = 1.0\nod = 0.05\nmaterial = \"steel\"\nbeam = \"euler-bernoulli\"\n\
         [[support]]\nnode = 0\nkind = \"pinned\"\n[[support]]\nnode = 1\nkind = \"pinned\"\n",
    )
    .unwrap();
    path.display().to_string()
}

#[test]
fn static_json_has_nodes_reactions_stations_and_units() {
    let v = json(&["static", &beam_file(), "--json", "--stations", "4"]);
    assert_eq!(v["units"]["x"], "m");
    assert_eq!(v["units"]["fy"], "N");
    assert_eq!(v["units"]["stress"], "Pa");
    let a = std::f64::consts::PI * 0.05f64.powi(2) / 4.0;
    let j = std::f64::consts::PI * 0.05f64.powi(4) / 64.0;
    let w = 7800.0 * a * 9.81;
    let (ei, l) = (2.0e11 * j, 1.0);
    let nodes = v["nodes"].as_array().unwrap();
    assert_eq!(nodes.len(), 2);
    let reactions = v["reactions"].as_array().unwrap();
    for r in reactions {
        let fy = r["fy"].as_f64().unwrap();
        assert!((fy - w * l / 2.0).abs() < 1e-12 * w, "{r}");
        assert_eq!(r["kind"], "pinned");
    }
    let stations = v["stations"].as_array().unwrap();
    assert_eq!(stations.len(), 5);
    let mid = &stations[2];
    let y = mid["y"].as_f64().unwrap();
    let exact = -5.0 * w * l.powi(4) / (384.0 * ei);
    assert!(
        (y - exact).abs() < 1e-12 * exact.abs(),
        "{y} against {exact}"
    );
    let m = mid["moment_y"].as_f64().unwrap();
    assert!((m - w * l * l / 8.0).abs() < 1e-12 * w);
    // Gravity turned to +x moves the shaft in +x only.
    let v = json(&["static", &beam_file(), "--json", "--gravity", "9.81,0"]);
    let mid = &v["nodes"][0];
    assert_eq!(mid["y"], 0.0);
    let st = &v["stations"].as_array().unwrap()[5];
    assert!((st["x"].as_f64().unwrap() + exact).abs() < 1e-12 * exact.abs());
}

#[test]
fn static_text_csv_and_svg() {
    let svg = scratch("static.svg");
    let o = dsm(&[
        "static",
        &rotor("nelson-mcvaugh.toml"),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("reactions") && text.contains("largest bending stress"));
    let figure = std::fs::read_to_string(&svg).unwrap();
    assert!(figure.contains("bending moment [N m]") && figure.contains("shear force [N]"));
    let o = dsm(&[
        "static",
        &rotor("nelson-mcvaugh.toml"),
        "--csv",
        "--stations",
        "2",
    ]);
    let csv = String::from_utf8(o.stdout).unwrap();
    assert!(csv.starts_with("element,position [m],x [m],y [m]"), "{csv}");
    let rows = csv.lines().count() - 1;
    assert_eq!(rows % 3, 0);
}

#[test]
fn static_bad_input() {
    let r = rotor("raffa-vatta-fig4.toml");
    bad(
        &["static", &r, "--gravity", "9.81"],
        &["--gravity", "GX,GY"],
    );
    bad(
        &["static", &r, "--gravity", "a,1"],
        &["--gravity", "not a finite number"],
    );
    bad(
        &["static", &r, "--gravity", "0,0"],
        &["--gravity", "loads nothing"],
    );
    bad(&["static", &r, "--gravity", "nan,1"], &["--gravity"]);
    bad(&["static", &r, "--speed", "-5"], &["--speed"]);
    bad(&["static", &r, "--stations", "0"], &["--stations 0"]);
    bad(&["static", &r, "--json", "--csv"], &["--json"]);
    // A shaft held at one point only.
    let path = scratch("one-support.toml");
    std::fs::write(
        &path,
        std::fs::read_to_string(beam_file())
            .unwrap()
            .replace("[[support]]\nnode = 1\nkind = \"pinned\"\n", ""),
    )
    .unwrap();
    bad(
        &["static", path.to_str().unwrap()],
        &["not held", "one-support.toml"],
    );
}

#[test]
fn frf_json_matches_the_library_and_writes_bode_and_nyquist() {
    let r = rotor("kikuchi-cross-coupled.toml");
    let svg = scratch("frf.svg");
    let v = json(&[
        "frf",
        &r,
        "--spin",
        "3000rpm",
        "--input",
        "2:x",
        "--output",
        "2:y",
        "--frequencies",
        "10:2000:50",
        "--json",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(v["units"]["h"], "m/N");
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 50);
    let rotor_model = dsm_runtime::Rotor::from_file(&r).unwrap();
    let q = dsm_runtime::FrfQuery {
        spin: 3000.0 * std::f64::consts::PI / 30.0,
        input: (2, dsm_runtime::Dof::X),
        output: (2, dsm_runtime::Dof::Y),
    };
    let f = points[7]["frequency"].as_f64().unwrap();
    let lib = dsm_runtime::frequency_response(&rotor_model, &q, &[f]).unwrap()[0];
    // Every digit is written; serde_json's reading may differ by an ulp.
    let h = dsm_runtime::Complex64::new(
        points[7]["h"][0].as_f64().unwrap(),
        points[7]["h"][1].as_f64().unwrap(),
    );
    assert!((h - lib.receptance).norm() <= 1e-15 * lib.receptance.norm());
    let figure = std::fs::read_to_string(&svg).unwrap();
    assert!(figure.contains("Nyquist") && figure.contains("phase [deg]"));
    // Mobility is i lambda H.
    let m = json(&[
        "frf",
        &r,
        "--spin",
        "3000rpm",
        "--input",
        "2:x",
        "--output",
        "2:y",
        "--frequencies",
        "10:2000:50",
        "--json",
        "--mobility",
    ]);
    assert_eq!(m["units"]["h"], "m/(N s)");
    let re = m["points"][7]["h"][0].as_f64().unwrap();
    assert!((re + f * lib.receptance.im).abs() <= 1e-14 * (f * lib.receptance.norm()));
}

#[test]
fn frf_bad_input() {
    let r = rotor("raffa-vatta-fig4.toml");
    let base = |extra: &[&str]| {
        let mut a = vec![
            "frf",
            r.as_str(),
            "--spin",
            "100",
            "--frequencies",
            "1:100:5",
        ];
        a.extend_from_slice(extra);
        a.into_iter().map(String::from).collect::<Vec<String>>()
    };
    let run = |extra: &[&str], needles: &[&str]| {
        let args = base(extra);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        bad(&refs, needles);
    };
    run(
        &["--input", "2:z", "--output", "2:x"],
        &["--input", "direction"],
    );
    run(
        &["--input", "2", "--output", "2:x"],
        &["--input", "NODE:DIR"],
    );
    run(&["--input", "2:x", "--output", "-1:x"], &["--output"]);
    run(
        &["--input", "9:x", "--output", "2:x"],
        &["input node 9", "out of range"],
    );
    run(&["--input", "2:x", "--output", "9:x"], &["output node 9"]);
    run(
        &["--input", "0:x", "--output", "2:x"],
        &["held by a rigid support"],
    );
    run(
        &[
            "--input",
            "2:x",
            "--output",
            "2:x",
            "--mobility",
            "--accelerance",
        ],
        &["--mobility"],
    );
    bad(
        &[
            "frf",
            &r,
            "--spin",
            "100",
            "--input",
            "2:x",
            "--output",
            "2:x",
            "--frequencies",
            "1:2",
        ],
        &["--frequencies"],
    );
}

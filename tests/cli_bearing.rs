//! `dsm bearing` and the short journal bearing in rotor files, by running the `dsm` binary:
//! the journal's eccentricity and attitude against the short-bearing load equation with the
//! rotor's weight shared by its two bearings (the example rotor is symmetric), the speed
//! table interpolated, and bad input (one line naming file, key and value, exit 2).

use serde_json::Value;
use std::f64::consts::PI;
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

fn json(args: &[&str]) -> Value {
    let o = dsm(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn the_journal_carries_half_the_weight_of_the_symmetric_rotor() {
    let v = json(&[
        "bearing",
        &rotor("kikuchi-journal.toml"),
        "--node",
        "1",
        "--speeds",
        "100:1000:4",
        "--json",
    ]);
    // Shaft: 7750 kg/m^3, 40 mm, 1.062 m; three disks of 13.47 kg; 9.81 m/s^2.
    let shaft = 7750.0 * PI / 4.0 * 0.04f64.powi(2) * 1.062;
    let w = 0.5 * (shaft + 3.0 * 13.47) * 9.81;
    // A = mu R L^3 / c^2.
    let a = 0.02 * 0.02 * 0.02f64.powi(3) / 40e-6f64.powi(2);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    for p in points {
        let omega = p["speed"].as_f64().unwrap();
        let eps = p["eccentricity_ratio"].as_f64().unwrap();
        let phi = p["attitude_angle"].as_f64().unwrap();
        let delta = 1.0 - eps * eps;
        let load =
            a * omega * eps * (16.0 * eps * eps + PI * PI * delta).sqrt() / (4.0 * delta * delta);
        assert!((load - w).abs() < 1e-9 * w, "{omega}: {load} vs {w}");
        assert!((phi.tan() - PI * delta.sqrt() / (4.0 * eps)).abs() < 1e-9 * phi.tan());
        // The direct damping of the short bearing in the load frame is symmetric: cxy = cyx.
        let c = &p["c"];
        let (cxy, cyx) = (c[0][1].as_f64().unwrap(), c[1][0].as_f64().unwrap());
        assert!((cxy - cyx).abs() < 1e-9 * cxy.abs().max(1.0));
    }
    assert_eq!(v["units"]["k"], "N/m");
    // The text table too.
    let o = dsm(&[
        "bearing",
        &rotor("kikuchi-journal.toml"),
        "--node",
        "5",
        "--speeds",
        "0:1000:3",
    ]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("eccentricity_ratio") && text.contains("kxx [N/m]"),
        "{text}"
    );
    // At rest the eccentricity stops at 0.99.
    assert!(text.lines().nth(1).unwrap().contains("0.99"), "{text}");
}

#[test]
fn a_coefficient_bearing_is_its_table() {
    let v = json(&[
        "bearing",
        &rotor("kikuchi-three-disk.toml"),
        "--node",
        "1",
        "--speeds",
        "0:100:2",
        "--json",
    ]);
    let p = &v["points"][1];
    assert_eq!(p["k"][0][0].as_f64().unwrap(), 1e7);
    assert!(p["eccentricity_ratio"].is_null() && p["attitude_angle"].is_null());
}

#[test]
fn analyses_run_on_journal_bearings() {
    let r = rotor("kikuchi-journal.toml");
    for args in [
        vec!["damped", &r, "--spin", "500", "--count", "4"],
        vec!["response", &r, "--speeds", "100:1000:4"],
        vec!["critical", &r, "--count", "2"],
        vec!["stability", &r, "--spins", "100:1000:3"],
    ] {
        let o = dsm(&args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}

fn scratch(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("dsm-cli-bearing-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path: PathBuf = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn bad_journal_input_is_one_line_naming_the_key() {
    let base = std::fs::read_to_string(rotor("kikuchi-journal.toml")).unwrap();
    let cases: &[(&str, &str, &str, &[&str])] = &[
        (
            "clearance-radius",
            "clearance = 40e-6   # radial [m]",
            "clearance = 0.02",
            &[
                "bearing[0].clearance = 0.02",
                "smaller than the journal radius",
            ],
        ),
        (
            "viscosity",
            "viscosity = 0.02    # [Pa s]",
            "viscosity = 0.0",
            &["bearing[0].viscosity = 0.0", "positive"],
        ),
        (
            "diameter",
            "diameter = 0.04     # [m]",
            "diameter = -0.04",
            &["bearing[0].diameter = -0.04", "positive"],
        ),
        (
            "length",
            "length = 0.02       # [m]",
            "length = 0",
            &["bearing[0].length = 0", "positive"],
        ),
        (
            "load",
            "viscosity = 0.02    # [Pa s]",
            "viscosity = 0.02\nload = -5.0",
            &["bearing[0].load = -5.0", "no eccentricity carries"],
        ),
        (
            "model",
            "model = \"short-journal\"",
            "model = \"tilting-pad\"",
            &["bearing[0].model = \"tilting-pad\"", "short-journal"],
        ),
        (
            "model-and-k",
            "viscosity = 0.02    # [Pa s]",
            "viscosity = 0.02\nkxx = 1e7",
            &["bearing[0].kxx = 1e7", "bearing model"],
        ),
        (
            "no-model",
            "model = \"short-journal\"\n",
            "",
            &["bearing[0].diameter", "model = \\\"short-journal\\\""],
        ),
    ];
    for (name, from, to, needles) in cases {
        assert!(base.contains(from), "{from}");
        let path = scratch(name, &base.replacen(from, to, 1));
        let o = dsm(&["bearing", &path, "--node", "1", "--speeds", "0:10:2"]);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.contains(&path), "{name}: {err}");
        for n in *needles {
            let n = n.replace("\\\"", "\"");
            assert!(err.contains(&n), "{name}: `{n}` not in {err}");
        }
    }
    let o = dsm(&[
        "bearing",
        &rotor("kikuchi-journal.toml"),
        "--node",
        "2",
        "--speeds",
        "0:10:2",
    ]);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("node 2 has no bearing (bearings at nodes 1, 5)"),
        "{err}"
    );
}

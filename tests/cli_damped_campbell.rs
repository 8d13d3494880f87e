//! `dsm campbell` on damped and skew-coupled rotors (the damped Campbell diagram by default,
//! `--undamped` for the undamped one) and `dsm critical --damped`, by running the binary on
//! `kikuchi-cross-coupled.toml` and `kikuchi-skew-fluid-film.toml`. The damped critical speeds
//! printed are the library's, and each is checked against the finite-element model
//! (`fe::damped_eigenvalues`, Nelson elements, no formula shared with the dynamic stiffness
//! kernels): at the reported spin an FE eigenvalue has `Re lambda = order x spin` to the FE's
//! own error, estimated from two meshes as in `dsm-runtime/tests/damped_campbell.rs`.

mod support;

use dsm_runtime::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
use dsm_runtime::{damped_critical_speeds, DampedCampbellQuery, Rotor};
use num_complex::Complex64;
use std::process::Output;
use support::{dsm, json_of};

fn path(name: &str) -> String {
    format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn ok(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn bad(args: &[&str]) {
    let o = dsm(args);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
}

const ROTORS: [&str; 2] = ["kikuchi-cross-coupled.toml", "kikuchi-skew-fluid-film.toml"];

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap()
}

/// The FE eigenvalue nearest `z` at `spin` and the FE's own error bound there.
fn fe_at(rotor: &Rotor, spin: f64, z: Complex64) -> (Complex64, f64) {
    let fe = |n| fe_damped(&FeModel::new(rotor, &Mesh::Uniform(n)).unwrap(), spin).unwrap();
    let nearest = |set: &[Complex64], z: Complex64| {
        set.iter()
            .map(|&w| (w, (w - z).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap()
    };
    let (fine, coarse) = (fe(12), fe(8));
    let (f, _) = nearest(&fine, z);
    let (_, d) = nearest(&coarse, f);
    (f, 2.0 * d + 1e-10 * f.norm())
}

/// Every listed crossing is the library's, and an FE eigenvalue crosses the order line there.
fn check_criticals(
    name: &str,
    list: &[serde_json::Value],
    library: &[dsm_runtime::DampedCriticalSpeed],
) {
    let rotor = Rotor::from_file(path(name)).unwrap();
    assert!(!list.is_empty(), "{name}: no damped critical speed");
    for c in list {
        let (spin, order) = (f(&c["spin"]), f(&c["order"]));
        // The same crossing to the library's bracket tolerance (1e-13 relative; the
        // eigenvalue solver's parallel sums may round differently from run to run).
        let lib = library
            .iter()
            .find(|l| l.order == order && (l.spin - spin).abs() <= 1e-11 * spin)
            .unwrap_or_else(|| panic!("{name}: {spin} x{order} is not the library's"));
        assert!((f(&c["log_decrement"]) - lib.log_decrement()).abs() <= 1e-9);
        assert!((f(&c["damping_ratio"]) - lib.damping_ratio()).abs() <= 1e-9);
        assert_eq!(c["whirl"], lib.whirl.name());
        let z = Complex64::new(f(&c["lambda"][0]), f(&c["lambda"][1]));
        let (fe, tol) = fe_at(&rotor, spin, z);
        let gap = (fe.re - order * spin).abs();
        assert!(
            gap <= tol,
            "{name}: {spin} x{order}: FE {fe}: {gap:e} > {tol:e}"
        );
        let ld_fe = 2.0 * std::f64::consts::PI * fe.im / fe.re;
        let ld_tol = 4.0 * std::f64::consts::PI * tol / fe.re;
        assert!(
            (lib.log_decrement() - ld_fe).abs() <= ld_tol,
            "{name}: log dec {spin}"
        );
    }
}

#[test]
fn campbell_of_a_damped_rotor_is_damped_by_default() {
    for name in ROTORS {
        let p = path(name);
        let args = [
            "campbell",
            &p,
            "--spins",
            "0:1200:13",
            "--count",
            "4",
            "--orders",
            "0.5,1,2",
        ];
        let v = json_of(&dsm(&[&args[..], &["--json"]].concat()));
        assert_eq!(v["diagram"], "damped", "{name}");
        assert!(v["note"].is_null(), "{name}: a note on the damped diagram");
        assert_eq!(v["units"]["speed"], "rad/s");
        let points = v["points"].as_array().unwrap();
        assert_eq!(points.len(), 13);
        for p in points {
            let modes = p["modes"].as_array().unwrap();
            assert!(modes.len() >= 4, "{name}: {p}");
            for m in modes {
                assert!(f(&m["log_decrement"]).is_finite() && f(&m["speed"]) > 0.0);
                assert!(["forward", "backward", "mixed"].contains(&m["whirl"].as_str().unwrap()));
            }
        }
        // The crossings are the library's for the same spins, modes and orders.
        let spins: Vec<f64> = v["spins"].as_array().unwrap().iter().map(f).collect();
        let rotor = Rotor::from_file(&p).unwrap();
        let query = DampedCampbellQuery::new(spins, 4).orders(&[0.5, 1.0, 2.0]);
        let library = damped_critical_speeds(&rotor, &query).unwrap();
        let list = v["critical_speeds"].as_array().unwrap();
        assert_eq!(list.len(), library.len(), "{name}");
        check_criticals(name, list, &library);
        // The text table lists the same spins after the points, without a note.
        let text = ok(&dsm(&args));
        assert!(text.starts_with("damped Campbell diagram of"), "{text}");
        assert!(!text.contains("note:"));
        let after = text.split("damped critical speeds:").nth(1).unwrap();
        let spins_text: Vec<f64> = after
            .lines()
            .skip(2)
            .map(|l| l.split_whitespace().nth(2).unwrap().parse().unwrap())
            .collect();
        let spins_json: Vec<f64> = list.iter().map(|c| f(&c["spin"])).collect();
        assert_eq!(spins_text.len(), spins_json.len(), "{name}");
        for (a, b) in spins_text.iter().zip(&spins_json) {
            assert!((a - b).abs() <= 1e-11 * b, "{name}: {a} vs {b}");
        }
    }
}

#[test]
fn critical_damped_with_response_peaks_near_the_critical_speeds() {
    for name in ROTORS {
        let p = path(name);
        let v = json_of(&dsm(&[
            "critical", &p, "--damped", "--max", "1200", "--json",
        ]));
        let range = &v["range"];
        assert_eq!(f(&range["to"]), 1200.0);
        let modes = range["modes"].as_u64().unwrap() as usize;
        let spins = DampedCampbellQuery::spins_between(0.0, 1200.0, 200);
        assert_eq!(range["spins"].as_u64().unwrap() as usize, spins.len());
        let rotor = Rotor::from_file(&p).unwrap();
        let library =
            damped_critical_speeds(&rotor, &DampedCampbellQuery::new(spins, modes)).unwrap();
        let list = v["critical_speeds"].as_array().unwrap();
        assert_eq!(list.len(), library.len(), "{name}");
        check_criticals(name, list, &library);
        // The unbalance response (at disk 1) peaks within a few percent of a 1X damped
        // critical speed of light damping; at least one is found.
        let mut peaks = 0;
        for c in list {
            let peak = &c["response_peak"];
            if peak.is_null() {
                continue;
            }
            peaks += 1;
            let (s, at) = (f(&c["spin"]), f(&peak["speed"]));
            assert!((at / s - 1.0).abs() < 0.02, "{name}: peak {at} beside {s}");
            assert!(f(&peak["amplitude"]) > 0.0);
        }
        assert!(peaks >= 1, "{name}: no response peak");
        // Text: the peak columns, the same spins.
        let text = ok(&dsm(&["critical", &p, "--damped", "--max", "1200"]));
        assert!(text.contains("response_peak [rad/s]"), "{text}");
        let csv = ok(&dsm(&[
            "critical", &p, "--damped", "--max", "1200", "--csv",
        ]));
        assert_eq!(csv.lines().count(), 1 + list.len());
    }
}

#[test]
fn critical_damped_of_a_rotor_without_unbalance_says_so() {
    let text = std::fs::read_to_string(path("kikuchi-skew-fluid-film.toml")).unwrap();
    let cut = text.find("[[unbalance]]").unwrap();
    let dir = std::env::temp_dir().join(format!("dsm-cli-damped-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("no-unbalance.toml");
    std::fs::write(&file, &text[..cut]).unwrap();
    let p = file.display().to_string();
    let out = ok(&dsm(&["critical", &p, "--damped", "--count", "2"]));
    assert!(
        out.contains("note: kikuchi-skew-fluid-film has no unbalance"),
        "{out}"
    );
    assert!(!out.contains("response_peak"));
    let v = json_of(&dsm(&[
        "critical", &p, "--damped", "--count", "2", "--json",
    ]));
    assert!(v["note"].as_str().unwrap().contains("no unbalance"));
    for c in v["critical_speeds"].as_array().unwrap() {
        assert!(c.get("response_peak").is_none());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn svg_has_the_colour_bar_and_undamped_keeps_the_old_diagram() {
    let p = path("kikuchi-skew-fluid-film.toml");
    let svg = std::env::temp_dir().join(format!("dsm-damped-campbell-{}.svg", std::process::id()));
    let s = svg.display().to_string();
    ok(&dsm(&[
        "campbell",
        &p,
        "--spins",
        "0:1200:13",
        "--count",
        "4",
        "--svg",
        &s,
    ]));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.trim_start().starts_with("<svg"));
    assert!(text.contains("log decrement [-]") && text.contains("damped critical speed"));
    assert!(text.contains("1X"));
    let _ = std::fs::remove_file(&svg);
    // --undamped: today's diagram of the undamped problem, with its note.
    let out = ok(&dsm(&[
        "campbell",
        &p,
        "--spins",
        "0:1200:5",
        "--count",
        "4",
        "--undamped",
    ]));
    assert!(out.starts_with("Campbell diagram of"), "{out}");
    assert!(out.contains("note: the undamped problem"));
    let v = json_of(&dsm(&[
        "campbell",
        &p,
        "--spins",
        "0:1200:5",
        "--count",
        "4",
        "--undamped",
        "--json",
    ]));
    assert!(v["note"].as_str().unwrap().contains("undamped problem"));
    assert!(v["points"][0]["whirl_speeds"].is_array());
    // An undamped rotor keeps the undamped diagram, with no note and no order lines.
    let fig4 = path("raffa-vatta-fig4.toml");
    let out = ok(&dsm(&[
        "campbell", &fig4, "--spins", "0:1000:5", "--count", "4",
    ]));
    assert!(out.starts_with("Campbell diagram of") && !out.contains("note:"));
    bad(&["campbell", &fig4, "--spins", "0:1000:5", "--orders", "2"]);
}

#[test]
fn bad_orders_are_one_line_exit_2() {
    let p = path("kikuchi-cross-coupled.toml");
    for o in ["x", "-1", "0", "1,,2", "nan"] {
        bad(&["campbell", &p, "--spins", "0:1000:5", "--orders", o]);
        bad(&["critical", &p, "--damped", "--orders", o]);
    }
    bad(&[
        "campbell",
        &p,
        "--spins",
        "0:1000:5",
        "--orders",
        "1",
        "--undamped",
    ]);
    bad(&["critical", &p, "--orders", "2"]);
    bad(&["critical", &p, "--damped", "--svg", "/tmp/x.svg"]);
}

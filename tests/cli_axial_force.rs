//! Axial force through the command line: the example rotor in tension, its rotor file written
//! back by the library, `dsm element --axial-force`, and the tension's effect on the critical
//! speeds against the same rotor without the forces.

use std::path::PathBuf;
use std::process::{Command, Output};

fn dsm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dsm"))
        .args(args)
        .output()
        .expect("the dsm binary runs")
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn pump() -> String {
    format!(
        "{}/rotors/vertical-pump-axial.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn speeds(v: &serde_json::Value) -> Vec<f64> {
    v["critical_speeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["speed"].as_f64().unwrap())
        .collect()
}

/// Tension raises every critical speed of the hanging line shaft, the lowest the most.
#[test]
fn the_vertical_pump_in_tension_is_stiffer_than_without_its_forces() {
    let with = speeds(&json(&dsm(&[
        "critical",
        &pump(),
        "--count",
        "4",
        "--json",
    ])));
    let text = std::fs::read_to_string(pump()).unwrap();
    let without: String = text
        .lines()
        .filter(|l| !l.starts_with("axial_force"))
        .map(|l| format!("{l}\n"))
        .collect();
    let dir: PathBuf = std::env::temp_dir().join(format!("dsm-cli-axial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("no-forces.toml");
    std::fs::write(&path, without).unwrap();
    let p = path.display().to_string();
    let plain = speeds(&json(&dsm(&["critical", &p, "--count", "4", "--json"])));
    assert_eq!(with.len(), 4);
    for (a, b) in with.iter().zip(&plain) {
        assert!(a > b && a / b < 1.2, "{with:?} vs {plain:?}");
    }
    assert!(with[0] / plain[0] > 1.01, "{with:?} vs {plain:?}");
    // The other analyses take the rotor too.
    for args in [
        vec!["whirl", pump().as_str(), "--spin", "150", "--count", "2"],
        vec!["modes", pump().as_str(), "--critical", "1f"],
        vec!["response", pump().as_str(), "--speed", "100", "--node", "6"],
        vec!["damped", pump().as_str(), "--spin", "150", "--count", "2"],
    ]
    .iter()
    .map(|a| a.iter().map(|s| s.to_string()).collect::<Vec<_>>())
    {
        let args: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let o = dsm(&args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}

/// `dsm element --axial-force` gives the element under the force; a compression at the
/// element's buckling load is bad input naming the flag.
#[test]
fn element_takes_the_axial_force() {
    let base = [
        "element", "--length", "0.5", "--od", "0.04", "--E", "2.06e11", "--rho", "7850", "--nu",
        "0.3", "--lambda", "200", "--spin", "100",
    ];
    let k = |p: &str| {
        let mut a = base.to_vec();
        a.extend(["--axial-force", p]);
        json(&dsm(&a))["K4_forward"][0][0].as_f64().unwrap()
    };
    let (c, z, t) = (k("-1e4"), k("0"), k("1e4"));
    assert!(c < z && z < t, "{c} {z} {t}");
    let mut a = base.to_vec();
    a.extend(["--axial-force", "-1e9"]);
    let o = dsm(&a);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--axial-force = -1000000000") && err.contains("buckling"),
        "{err}"
    );
}

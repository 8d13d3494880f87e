//! `dsm level1` by running the binary: the log decrement at each Q agrees with `dsm damped`
//! run on a rotor file with the coupling typed into its bearings, Q0 is a root of it, and
//! bad input (a node without bearing, analysis files with unknown or missing keys) is one
//! line with exit code 2.

mod support;

use support::{dsm, json, scratch};

fn rotors(name: &str) -> String {
    format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The Kikuchi rotor file with `kxy = q/2`, `kyx = -q/2` [N/m] typed into both bearings.
fn coupled_file(q: f64) -> String {
    let text = std::fs::read_to_string(rotors("kikuchi-three-disk.toml")).unwrap();
    let t = text.replace(
        "cyy = 2.0e3\n",
        &format!("cyy = 2.0e3\nkxy = {:?}\nkyx = {:?}\n", q / 2.0, -q / 2.0),
    );
    assert_eq!(t.matches("kxy").count(), 2);
    let path = scratch("cli-level1").join(format!("coupled-{q}.toml"));
    std::fs::write(&path, t).unwrap();
    path.display().to_string()
}

/// `dsm damped` on the hand-coupled file: the eigenvalue nearest `frequency` [rad/s] as
/// (frequency, log decrement).
fn damped(q: f64, frequency: f64) -> (f64, f64) {
    let v = json(&[
        "damped",
        &coupled_file(q),
        "--spin",
        "1500",
        "--count",
        "6",
        "--json",
    ]);
    v["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["frequency"].as_f64().unwrap(),
                e["log_dec"].as_f64().unwrap(),
            )
        })
        .min_by(|a, b| (a.0 - frequency).abs().total_cmp(&(b.0 - frequency).abs()))
        .unwrap()
}

#[test]
fn agrees_with_dsm_damped_and_q0_is_a_root() {
    let kik = rotors("kikuchi-three-disk.toml");
    let ana = rotors("kikuchi-three-disk.analysis.toml");
    let svg = scratch("cli-level1").join("l1.svg");
    let v = json(&[
        "level1",
        &kik,
        "--analysis",
        &ana,
        "--q",
        "0:1.6e6:5",
        "--json",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(v["units"]["q"], "N/m");
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 5);
    for p in pts {
        let q = p["q"].as_f64().unwrap();
        let (f, d) = damped(q, p["frequency"].as_f64().unwrap());
        assert!(
            (p["frequency"].as_f64().unwrap() / f - 1.0).abs() < 1e-10,
            "{q}"
        );
        assert!(
            (p["log_decrement"].as_f64().unwrap() - d).abs() < 1e-10,
            "{q}"
        );
    }
    let q0 = v["q0"].as_f64().unwrap();
    let (_, d0) = damped(q0, v["q0_frequency"].as_f64().unwrap());
    assert!(d0.abs() < 1e-10, "{d0}");
    // Q_A by hand from the analysis file: 3 P / (Omega D H) (rho_d / rho_s), two stages.
    let qa = 2.0 * 3.0 * 5.0e4 / (1500.0 * 0.30 * 0.010) * 1.4;
    assert!((v["qa"].as_f64().unwrap() / qa - 1.0).abs() < 1e-14);
    // The log decrement at Q_A is below 0.1 (about 0.059 at Q = 0 already): Level II.
    assert_eq!(v["verdict"], "Level II required");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("Q0 = ") && text.contains("Q_A = "));
}

/// Exit code 2, one line on stderr with every needle, nothing on stdout.
fn bad(args: &[&str], needles: &[&str]) {
    let o = dsm(args);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "`{n}` not in: {err}");
    }
    assert!(o.stdout.is_empty());
}

fn edited_analysis(name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(rotors("kikuchi-three-disk.analysis.toml")).unwrap();
    assert!(text.contains(from));
    let path = scratch("cli-level1").join(format!("{name}.toml"));
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path.display().to_string()
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    let kik = rotors("kikuchi-three-disk.toml");
    bad(
        &[
            "level1", &kik, "--node", "3", "--q", "0:1e6:3", "--spin", "1500",
        ],
        &["node 3 has no bearing", "bearings at nodes 1, 5"],
    );
    bad(
        &[
            "level1", &kik, "--node", "1", "--node", "1", "--q", "0:1e6:3", "--spin", "1500",
        ],
        &["node 1 is named twice"],
    );
    bad(
        &["level1", &kik, "--node", "1", "--q", "0:1e6:3"],
        &["--spin"],
    );
    bad(
        &["level1", &kik, "--node", "1", "--q", "0:1e6", "--spin", "1"],
        &["--q"],
    );
    let f = edited_analysis("unknown", "width = 0.010 ", "widht = 0.010 ");
    bad(
        &["level1", &kik, "--analysis", &f],
        &[&f, ":31: widht = 0.010", "unknown field `widht`"],
    );
    let f = edited_analysis("missing", "rho_s = 10.0 ", "");
    bad(
        &["level1", &kik, "--analysis", &f],
        &[&f, "missing field `rho_s`"],
    );
    let f = edited_analysis("negative", "rho_d = 14.0", "rho_d = -14.0");
    bad(
        &["level1", &kik, "--analysis", &f],
        &[
            &f,
            "level1.stage[0].rho_d = -14.0: must be finite and positive",
        ],
    );
    // Q_A (93 kN/m) outside the sweep.
    bad(
        &[
            "level1",
            &kik,
            "--analysis",
            &rotors("kikuchi-three-disk.analysis.toml"),
            "--q",
            "1e6:2e6:3",
        ],
        &["Q_A = 93333.3", "outside the swept Q range"],
    );
}

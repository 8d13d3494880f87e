//! `dsm import-ross` against ROSS itself: the two rotor files saved by ROSS 3.1.0 in
//! `tests/data/ross/*.toml` are imported through the CLI binary, analysed with dsm, and compared with
//! ROSS's own results in `tests/data/ross/*.json` (written by `bench/ross/reference.py`).
//!
//! ROSS is a finite-element code: its results carry a discretisation error that shrinks as the
//! mesh is refined, while dsm's elements are exact. The fixture has ROSS's results on its own
//! mesh and with every element split into 2, 4 and 8. ROSS's limit, extrapolated by Richardson
//! from the refined meshes, must agree with dsm to within its own uncertainty (a few 1e-10
//! relative), and ROSS's own mesh to within that mesh's discretisation error.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const DSM: &str = env!("CARGO_BIN_EXE_dsm");

/// A rotor file saved by ROSS, in `tests/data/ross/`.
fn ross_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/data/ross/{name}.toml"))
}

fn fixture(name: &str) -> Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/data/ross/{name}.json"));
    serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap()
}

fn run(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(DSM).args(args).output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8(o.stdout).unwrap(),
        String::from_utf8(o.stderr).unwrap(),
    )
}

/// Imports a ROSS file through the CLI into a temporary dsm rotor file, with the fixture's
/// unbalance appended; returns its path.
fn imported(name: &str, fx: &Value) -> PathBuf {
    let (code, out, err) = run(&["import-ross", ross_file(name).to_str().unwrap()]);
    assert_eq!(code, 0, "import-ross {name}: {err}");
    assert!(err.is_empty(), "unexpected warnings: {err}");
    let u = &fx["unbalance"];
    let text = format!(
        "{out}\n[[unbalance]]\nnode = {}\nme = {:e}\nphase = {:e}\n",
        u["node"],
        u["me"].as_f64().unwrap(),
        u["phase"].as_f64().unwrap()
    );
    // One file a call: the tests run in parallel threads of one process and import the same
    // ROSS file, so a shared name would let one test read another's half-written file.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("dsm-import-ross-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{name}-{call}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "dsm {args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// ROSS's mesh limit by two-term Richardson extrapolation from three meshes `h, h/2, h/4`:
/// ROSS's results here behave as `r(h) = L + A h^2 + B h^4` (observed ratios of successive
/// differences 9, 5.9, tending to 4), which three meshes determine exactly.
fn richardson(a: f64, b: f64, c: f64) -> f64 {
    let (p, q) = ((16.0 * b - a) / 15.0, (16.0 * c - b) / 15.0);
    (4.0 * q - p) / 3.0
}

/// Checks one scalar quantity: dsm `d` against ROSS's meshes `r` (refinements 1, 2, 4, 8).
/// ROSS's limit `L` (Richardson on the three finest meshes) must agree with dsm to a few times
/// its own uncertainty (its change when the coarsest three meshes are used instead) plus 5% of
/// the last mesh step; ROSS's own mesh must be off dsm by no more than its distance from `L`.
/// Returns the relative (error of ROSS's own mesh, error of ROSS/8, |dsm - L|).
fn check(what: &str, d: f64, r: &[f64]) -> (f64, f64, f64) {
    let (r1, r4, r8) = (r[0], r[2], r[3]);
    let scale = r8.abs();
    let limit = richardson(r[1], r[2], r[3]);
    let spread = (limit - richardson(r[0], r[1], r[2])).abs();
    let dev = (d - limit).abs();
    let tol = 3.0 * spread + 0.05 * (r8 - r4).abs() + 1e-13 * scale;
    assert!(
        dev <= tol,
        "{what}: dsm {d} vs ROSS's Richardson limit {limit}: {dev:e} above {tol:e} (ROSS meshes {r:?})"
    );
    let dev1 = (d - r1).abs();
    assert!(
        dev1 <= 1.1 * (r1 - limit).abs() + tol,
        "{what}: dsm {d} vs ROSS's mesh {r1}: {dev1:e} beyond that mesh's error (meshes {r:?})"
    );
    (dev1 / scale, (r8 - d).abs() / scale, dev / scale)
}

fn report(what: &str, rows: &[(f64, f64, f64)]) {
    let max = |f: fn(&(f64, f64, f64)) -> f64| rows.iter().map(f).fold(0.0, f64::max);
    eprintln!(
        "{what}: relative |dsm - ROSS's mesh| <= {:.1e}, |dsm - ROSS/8| <= {:.1e}, |dsm - ROSS's Richardson limit| <= {:.1e}",
        max(|r| r.0),
        max(|r| r.1),
        max(|r| r.2)
    );
}

/// The same quantity on every mesh.
fn across(fx: &Value, f: impl Fn(&Value) -> f64) -> Vec<f64> {
    fx["meshes"].as_array().unwrap().iter().map(f).collect()
}

#[test]
fn rotor_example_whirl_speeds_agree_with_ross() {
    let fx = fixture("rotor_example");
    let rotor = imported("rotor_example", &fx);
    let mut rows = Vec::new();
    let spins = fx["meshes"][0]["whirl"].as_array().unwrap().len();
    for s in 0..spins {
        let spin = fx["meshes"][0]["whirl"][s]["spin"].as_f64().unwrap();
        let count = fx["meshes"][0]["whirl"][s]["wn"].as_array().unwrap().len();
        let got = json(&[
            "whirl",
            rotor.to_str().unwrap(),
            "--spin",
            &spin.to_string(),
            "--count",
            &count.to_string(),
            "--json",
        ]);
        let d: Vec<f64> = got["whirl_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w["speed"].as_f64().unwrap())
            .collect();
        assert_eq!(d.len(), count);
        for (j, dj) in d.iter().enumerate() {
            let r = across(&fx, |m| m["whirl"][s]["wn"][j].as_f64().unwrap());
            rows.push(check(&format!("whirl #{} at spin {spin}", j + 1), *dj, &r));
        }
    }
    report("rotor_example whirl speeds", &rows);
}

#[test]
fn rotor_example_critical_speeds_agree_with_ross() {
    let fx = fixture("rotor_example");
    let rotor = imported("rotor_example", &fx);
    let count = fx["meshes"][0]["critical"].as_array().unwrap().len();
    let got = json(&[
        "critical",
        rotor.to_str().unwrap(),
        "--count",
        &count.to_string(),
        "--json",
    ]);
    let d: Vec<f64> = got["critical_speeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["speed"].as_f64().unwrap())
        .collect();
    let mut rows = Vec::new();
    for (j, dj) in d.iter().enumerate() {
        let r = across(&fx, |m| m["critical"][j].as_f64().unwrap());
        rows.push(check(&format!("critical #{}", j + 1), *dj, &r));
    }
    report("rotor_example critical speeds", &rows);
}

/// The complex amplitudes X, Y at the unbalance node over the fixture's speeds. ROSS and dsm
/// share the convention x(t) = Re(X exp(i omega t)), so the complex amplitudes are compared
/// (their real and imaginary parts, scaled by the orbit size at that speed).
fn response_agrees(name: &str) {
    let fx = fixture(name);
    let rotor = imported(name, &fx);
    let speeds = f64s(&fx["speeds"]);
    let node = fx["unbalance"]["node"].as_u64().unwrap().to_string();
    let mut rows = Vec::new();
    for (i, w) in speeds.iter().enumerate() {
        let got = json(&[
            "response",
            rotor.to_str().unwrap(),
            "--speed",
            &w.to_string(),
            "--node",
            &node,
            "--json",
        ]);
        let n = &got["points"][0]["nodes"][0];
        let size = |v: &Value| {
            let (x, y) = (f64s(&v["x"][i]), f64s(&v["y"][i]));
            x[0].hypot(x[1]).max(y[0].hypot(y[1]))
        };
        let ross_size = size(&fx["meshes"][3]["response"]);
        for (plane, part) in [("x", 0), ("x", 1), ("y", 0), ("y", 1)] {
            let d = f64s(&n[plane])[part];
            let r = across(&fx, |m| f64s(&m["response"][plane][i])[part]);
            // Scaled by the orbit so that a near-zero component is not held to a relative bar.
            let scaled: Vec<f64> = r.iter().map(|v| v / ross_size).collect();
            let part_name = ["re", "im"][part];
            let (a, b, c) = check(
                &format!("{name} {part_name} {plane} at {w} rad/s"),
                d / ross_size,
                &scaled,
            );
            let s = scaled[3].abs().max(1e-300);
            rows.push((a * s, b * s, c * s));
        }
    }
    report(&format!("{name} unbalance response"), &rows);
}

#[test]
fn rotor_example_unbalance_response_agrees_with_ross() {
    response_agrees("rotor_example");
}

/// Speed-dependent bearing (PCHIP table over 0..1000 rad/s, ROSS's linear extrapolation beyond
/// it), cross-coupled and damped bearing.
#[test]
fn sample_rotor_unbalance_response_agrees_with_ross() {
    response_agrees("sample_rotor");
}

#[test]
fn unrepresentable_ross_elements_are_errors_with_exit_2() {
    let text = std::fs::read_to_string(ross_file("sample_rotor")).unwrap();
    let dir = std::env::temp_dir().join(format!("dsm-import-ross-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (old, new, expect) in [
        (
            "odr = 0.05\nn = 1",
            "odr = 0.04\nn = 1",
            "ShaftElement_Shaft Element 1: odr = 0.04: tapered element",
        ),
        (
            "[\"DiskElement_Disk 0\"]",
            "[\"PointMass_Point Mass 0\"]\nn = 1\nm = -1.0\n\n[\"DiskElement_Disk 0\"]",
            "PointMass_Point Mass 0: m = -1.0: a point mass must be positive",
        ),
        (
            "n = 0\nscale_factor",
            "n = 0\nn_link = 9\nscale_factor",
            "support node 9 has no bearing to ground or to a further support node",
        ),
        (
            "ross_version = \"3.1.0\"",
            "ross_version = \"3.2.0\"\nrotor_type = \"CoAxialRotor\"",
            "rotor_type = \"CoAxialRotor\": only a single-shaft Rotor",
        ),
    ] {
        assert!(text.contains(old), "{old}");
        let p = dir.join("bad.toml");
        std::fs::write(&p, text.replacen(old, new, 1)).unwrap();
        let (code, out, err) = run(&["import-ross", p.to_str().unwrap()]);
        assert_eq!(code, 2, "{err}");
        assert!(out.is_empty());
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(expect), "{err}");
    }
    // Bearing mass coefficients come over.
    let p = dir.join("mass.toml");
    std::fs::write(&p, text.replacen("mxx = [ 0.0,]", "mxx = [ 1.5,]", 1)).unwrap();
    let (code, out, err) = run(&["import-ross", p.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("mxx = 1.5"), "{out}");
    // Axial coefficients: a warning on stderr, and the rotor is still written.
    let p = dir.join("axial.toml");
    std::fs::write(&p, text.replacen("kzz = [ 0.0,]", "kzz = [ 1e6,]", 1)).unwrap();
    let (code, out, err) = run(&["import-ross", p.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.starts_with("warning: ") && err.contains("Bearing 0: kzz = [1000000.0]"),
        "{err}"
    );
    assert!(out.contains("[[bearing]]"));
}

/// A file as ROSS 3.2 writes it (top-level `rotor_type = "Rotor"`): a bearing on a pedestal
/// (`n_link` to node 7, a PointMass there on its own bearing to ground), a point mass on the
/// shaft, and grounded bearing mass coefficients, which ROSS adds to its node's mass.
#[test]
fn a_ross_3_2_rotor_with_a_pedestal_and_point_masses_imports() {
    let (code, out, err) = run(&[
        "import-ross",
        ross_file("pedestal_rotor_3_2").to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "{err}");
    let r = dsm_runtime::Rotor::from_toml_str(&out, "imported.toml").unwrap();
    assert_eq!(r.node_count(), 7);
    assert_eq!(r.support_nodes().len(), 1);
    let s = &r.support_nodes()[0];
    assert_eq!(
        (s.name.as_str(), s.mass_x, s.mass_y, s.below),
        ("node7", 8.0, 12.0, None)
    );
    let c = s.at(0.0);
    assert_eq!((c.kxx, c.kyy, c.cxx, c.cyy), (2e7, 3e7, 100.0, 100.0));
    let b0 = r.bearings().iter().find(|b| b.node == 0).unwrap();
    assert_eq!(b0.support, Some(0));
    assert_eq!(b0.at(0.0).kyy, 8e5);
    assert!(r
        .bearings()
        .iter()
        .find(|b| b.node == 6)
        .unwrap()
        .support
        .is_none());
    let mut masses: Vec<(usize, f64, f64)> = r
        .point_masses()
        .iter()
        .map(|p| (p.node, p.mass_x, p.mass_y))
        .collect();
    masses.sort_by_key(|m| m.0);
    assert_eq!(masses, [(3, 0.75, 0.75)]);
    // The grounded bearing's mass coefficients stay the bearing's (`K - lambda^2 M`).
    let m6 = r
        .bearings()
        .iter()
        .find(|b| b.node == 6)
        .unwrap()
        .mass_at(0.0);
    assert_eq!((m6.mxx, m6.mxy, m6.myx, m6.myy), (0.5, 0.0, 0.0, 0.5));
    // And it runs: the mode shapes report the pedestal's motion.
    let dir = std::env::temp_dir().join(format!("dsm-import-ross-32-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("pedestal.toml");
    std::fs::write(&p, &out).unwrap();
    let v = json(&["modes", p.to_str().unwrap(), "--critical", "1", "--json"]);
    let sup = v["supports"].as_array().unwrap();
    assert_eq!(sup.len(), 1);
    assert_eq!(sup[0]["name"], "node7");
    assert_eq!(sup[0]["bearing_node"], 0);
    assert!(sup[0]["a"].as_f64().unwrap() > 0.0);
}

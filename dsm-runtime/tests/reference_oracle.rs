//! The arbitrary-precision transfer-matrix reference against the independent 40-digit oracle
//! (`tests/data/reference/element_reference.json`): every case, `K_forward` and `K8_aniso`.

use dsm_reference::transfer::{invariants, k4_reference, k8_reference};
use dsm_runtime::kernels::SectionConstants;
use dsm_runtime::BeamTheory;
use serde_json::Value;
use std::f64::consts::PI;

/// The oracle file in the workspace's `tests/data/reference/`.
fn oracle_text() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/data/reference/element_reference.json"
    );
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn number(v: &Value) -> f64 {
    match v {
        Value::String(s) => s.parse().unwrap_or_else(|_| panic!("not a number: {s}")),
        Value::Number(n) => n.as_f64().expect("f64"),
        other => panic!("not a number: {other}"),
    }
}

/// A real entry is a string; a complex one is `[re, im]`.
fn complex(v: &Value) -> (f64, f64) {
    match v {
        Value::Array(parts) => (number(&parts[0]), number(&parts[1])),
        other => (number(other), 0.0),
    }
}

fn section(case: &Value) -> SectionConstants {
    let s = &case["section"];
    let (od, id) = (number(&s["do"]), number(&s["di"]));
    let (e, rho, g, kappa) = (
        number(&s["E"]),
        number(&s["rho"]),
        number(&s["G"]),
        number(&s["kappa"]),
    );
    let a = PI * (od * od - id * id) / 4.0;
    let j = PI * (od.powi(4) - id.powi(4)) / 64.0;
    SectionConstants {
        l: number(&case["L"]),
        ej: e * j,
        rho_a: rho * a,
        rho_j: rho * j,
        shear_c: 1.0 / (kappa * g * a),
    }
}

#[test]
fn reference_reproduces_the_oracle() {
    let text = oracle_text();
    let json: Value = serde_json::from_str(&text).expect("parse element_reference.json");
    let cases = json["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), 10);
    let mut worst = 0.0f64;
    println!(
        "{:>10} {:>5} {:>9} {:>9} {:>11} {:>11} {:>10} {:>10}",
        "theory", "L", "lam", "om", "V", "W", "err K4", "err K8"
    );
    for case in cases {
        let theory: BeamTheory = case["theory"]
            .as_str()
            .expect("theory")
            .parse()
            .expect("theory name");
        let s = section(case);
        let (lam, om) = (number(&case["lam"]), number(&case["om"]));

        let inv = invariants(theory, &s, lam, om).expect("invariants");
        let (v, w) = (number(&case["V"]), number(&case["W"]));
        assert!(
            (inv.v - v).abs() <= 1e-13 * v.abs().max(1e-300),
            "V {} vs {v}",
            inv.v
        );
        assert!((inv.w - w).abs() <= 1e-13 * w.abs(), "W {} vs {w}", inv.w);

        let k4 = k4_reference(theory, &s, lam, om).expect("k4 reference");
        let (mut d4, mut n4) = (0.0f64, 0.0f64);
        for i in 0..4 {
            for j in 0..4 {
                let want = number(&case["K_forward"][i][j]);
                d4 = d4.max((k4[i][j] - want).abs());
                n4 = n4.max(want.abs());
            }
        }
        let k8 = k8_reference(theory, &s, lam, om).expect("k8 reference");
        let (mut d8, mut n8) = (0.0f64, 0.0f64);
        for i in 0..8 {
            for j in 0..8 {
                let (re, im) = complex(&case["K8_aniso"][i][j]);
                d8 = d8.max((k8[i][j].re - re).hypot(k8[i][j].im - im));
                n8 = n8.max(re.hypot(im));
            }
        }
        let (e4, e8) = (d4 / n4, d8 / n8);
        println!(
            "{:>10} {:>5} {:>9} {:>9} {:>11.4e} {:>11.4e} {:>10.2e} {:>10.2e}",
            theory.name(),
            s.l,
            lam,
            om,
            v,
            w,
            e4,
            e8
        );
        assert!(
            e4 <= 1e-14,
            "{theory} L={} lam={lam} om={om}: K_forward error {e4:.3e}",
            s.l
        );
        assert!(
            e8 <= 1e-14,
            "{theory} L={} lam={lam} om={om}: K8 error {e8:.3e}",
            s.l
        );
        worst = worst.max(e4).max(e8);
    }
    println!("worst norm-wise relative error over all cases: {worst:.3e}");
}

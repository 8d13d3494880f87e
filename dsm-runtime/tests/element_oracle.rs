//! The generated kernels against the independent 40-digit element references
//! (`tests/data/reference/element_reference.json`).

use dsm_runtime::kernels::{self, SectionConstants};
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use serde_json::Value;

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) => s.parse().unwrap(),
        Value::Number(n) => n.as_f64().unwrap(),
        _ => panic!("not a number: {v}"),
    }
}

fn cases() -> Vec<Value> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/data/reference/element_reference.json"
    );
    let text = std::fs::read_to_string(path).expect("tests/data/reference/element_reference.json");
    let v: Value = serde_json::from_str(&text).unwrap();
    v["cases"].as_array().unwrap().clone()
}

fn element(c: &Value) -> (ShaftElement, SectionConstants) {
    let s = &c["section"];
    let theory = match s["theory"].as_str().unwrap() {
        "euler" => BeamTheory::EulerBernoulli,
        t => t.parse().unwrap(),
    };
    let mat = Material::with_shear_modulus(num(&s["E"]), num(&s["rho"]), num(&s["G"])).unwrap();
    let e = ShaftElement::new(
        num(&c["L"]),
        num(&s["do"]),
        num(&s["di"]),
        mat,
        Some(num(&s["kappa"])),
        theory,
    )
    .unwrap();
    (e, e.section_constants())
}

#[test]
fn forward_4x4_matches_the_40_digit_reference() {
    for c in cases() {
        let (e, _) = element(&c);
        let (lam, om) = (num(&c["lam"]), num(&c["om"]));
        let k = e.forward(lam, om);
        let r = &c["K_forward"];
        let mut max_ref: f64 = 0.0;
        let mut max_err: f64 = 0.0;
        for i in 0..4 {
            for j in 0..4 {
                let x = num(&r[i][j]);
                max_ref = max_ref.max(x.abs());
                max_err = max_err.max((k[i][j] - x).abs());
            }
        }
        let rel = max_err / max_ref;
        println!(
            "{} L={} lam={} om={}: {rel:.2e}",
            e.theory, e.length, lam, om
        );
        assert!(rel <= 1e-12, "{} lam={lam} om={om}: {rel:e}", e.theory);
    }
}

#[test]
fn anisotropic_8x8_matches_the_40_digit_reference() {
    for c in cases() {
        let (e, _) = element(&c);
        let (lam, om) = (num(&c["lam"]), num(&c["om"]));
        let k = e.anisotropic(lam, om);
        let r = &c["K8_aniso"];
        let mut max_ref: f64 = 0.0;
        let mut max_err: f64 = 0.0;
        for i in 0..8 {
            for j in 0..8 {
                let (re, im) = match &r[i][j] {
                    Value::Array(a) => (num(&a[0]), num(&a[1])),
                    v => (num(v), 0.0),
                };
                max_ref = max_ref.max(re.abs()).max(im.abs());
                max_err = max_err
                    .max((k[i][j].re - re).abs())
                    .max((k[i][j].im - im).abs());
            }
        }
        let rel = max_err / max_ref;
        println!("{} lam={} om={}: {rel:.2e}", e.theory, lam, om);
        assert!(rel <= 1e-12, "{} lam={lam} om={om}: {rel:e}", e.theory);
        let _ = kernels::Regime::Transfer;
    }
}

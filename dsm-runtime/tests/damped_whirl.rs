//! Damped whirl eigenvalues by the dynamic stiffness method against independent references:
//! the 40-digit DSM values of `shared/reference/kikuchi_fig6.json` and the converged
//! state-space finite-element model (`reference::fe::damped_eigenvalues`).

use dsm_runtime::reference::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
use dsm_runtime::solvers::damped::{
    damped_eigenvalues, stability_map, DampedRegion, DampedStiffness,
};
use dsm_runtime::solvers::damped::contour::{winding_number, Rectangle};
use dsm_runtime::{
    Bearing, BearingCoefficients, Disk, Material, Rotor, ShaftElement, BeamTheory,
};
use num_complex::Complex64;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn shared(sub: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .map(|a| a.join("shared").join(sub))
        .find(|p| p.exists())
        .expect("shared/ next to the workspace")
}

fn reference(file: &str) -> Value {
    let text = std::fs::read_to_string(shared("reference").join(file)).expect("reference file");
    serde_json::from_str(&text).expect("valid json")
}

fn kikuchi() -> Rotor {
    Rotor::from_file(shared("rotors").join("kikuchi-three-disk.toml")).expect("rotor file")
}

#[test]
fn kikuchi_damped_whirl_matches_the_40_digit_reference() {
    let r = reference("kikuchi_fig6.json");
    let rotor = kikuchi();
    for case in r["damped_whirl"].as_array().unwrap() {
        let spin = case["spin"].as_f64().unwrap();
        let expect: Vec<Complex64> = case["lam"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Complex64::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect();
        let sol = damped_eigenvalues(&rotor, spin, &DampedRegion::up_to(1700.0)).unwrap();
        let got: Vec<Complex64> = sol.eigenvalues.iter().map(|e| e.lambda).collect();
        println!("spin {spin}: {got:?} (counted {}, evaluations {})", sol.counted, sol.evaluations);
        assert!(got.len() >= expect.len(), "spin {spin}: {got:?}");
        for (g, e) in got.iter().zip(&expect) {
            let err = (g - e).norm() / e.norm();
            assert!(err < 1e-9, "spin {spin}: {g} vs {e}: {err:e}");
        }
    }
}

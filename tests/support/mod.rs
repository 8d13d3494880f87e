//! Shared by the paper-reproduction tests: the independent references and the shipped rotors.

use dsm_runtime::Rotor;
use serde_json::Value;

/// A reference file of `shared/reference/`: `../shared` from the main checkout, `../../shared`
/// from a worktree under `/work/wt/`.
pub fn reference(name: &str) -> Value {
    let root = env!("CARGO_MANIFEST_DIR");
    let path = [
        format!("{root}/../shared/reference/{name}"),
        format!("{root}/../../shared/reference/{name}"),
    ]
    .into_iter()
    .find(|p| std::path::Path::new(p).exists())
    .unwrap_or_else(|| panic!("reference file {name} not found next to {root}"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap()
}

/// A rotor shipped in `rotors/`.
pub fn rotor_file(name: &str) -> Rotor {
    let path = format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"));
    Rotor::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

//! Shared by the paper-reproduction tests: the independent references and the shipped rotors.

use dsm_runtime::Rotor;
use serde_json::Value;

/// A reference file of `tests/data/reference/` (see its README for where each number comes from).
pub fn reference(name: &str) -> Value {
    let path = format!("{}/tests/data/reference/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap()
}

/// A rotor shipped in `rotors/`.
pub fn rotor_file(name: &str) -> Rotor {
    let path = format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"));
    Rotor::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

//! Shared by the integration tests: the independent references, the shipped rotors, and
//! running the `dsm` binary. Each test file uses a part of it.
#![allow(dead_code)]

use dsm_runtime::Rotor;
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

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

/// Runs the `dsm` binary of this package with `args`.
pub fn dsm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dsm"))
        .args(args)
        .output()
        .expect("the dsm binary runs")
}

/// The JSON a successful run printed (its stderr in the panic message if it failed).
pub fn json_of(o: &Output) -> Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Runs `dsm args`, which must succeed, and returns the JSON it printed.
pub fn json(args: &[&str]) -> Value {
    let o = dsm(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

/// This test process's scratch directory `dsm-TAG-PID` in the system's temporary
/// directory, created.
pub fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dsm-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

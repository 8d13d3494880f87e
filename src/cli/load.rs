//! Reading the rotor file named on the command line.

use super::error::CliError;
use dsm_runtime::{BeamTheory, Rotor};
use std::path::Path;

/// Loads a rotor file; every mistake in it is bad input (exit code 2) with the loader's
/// one-line message (file, line, key, value).
pub fn load_rotor(path: &Path) -> Result<Rotor, CliError> {
    Rotor::from_file(path).map_err(|e| CliError::BadInput(e.to_string()))
}

/// Loads a rotor file and optionally switches every element to `theory`.
pub fn load_rotor_with(path: &Path, theory: Option<BeamTheory>) -> Result<Rotor, CliError> {
    let rotor = load_rotor(path)?;
    Ok(match theory {
        Some(t) => rotor.with_theory(t),
        None => rotor,
    })
}

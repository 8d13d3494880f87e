//! Rotor files: a rotor described in TOML, in SI units (format: `docs/rotor-file.md`).
//!
//! [`Rotor::from_toml_str`] and [`Rotor::from_file`] read one, [`Rotor::to_toml_string`]
//! writes one back. Every mistake in a file is a [`RotorFileError`] whose message is one line
//! naming the file, the line, the key and the value, e.g.
//! `rotors/x.toml:14: shaft[2].od = -0.02: must be positive`.

mod read;
mod tree;
mod write;

use super::{Rotor, RotorError};
use std::path::{Path, PathBuf};

/// A rotor file that cannot be read or does not describe a valid rotor.
///
/// Every variant except [`RotorFileError::Io`] carries the file name as given, the 1-based
/// `line` of the offending key or value, the `key` path in rotor-file spelling
/// (`shaft[2].od`, `materials.steel.nu`, `bearing[0].kxx[3]`; array indices start at 0 like
/// node and element numbers) and the `value` as written in the file.
#[derive(Debug, thiserror::Error)]
pub enum RotorFileError {
    /// The file could not be read.
    #[error("{}: cannot read the rotor file: {source}", path.display())]
    Io {
        /// The path as given.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// The text is not valid TOML.
    #[error("{file}:{line}: malformed TOML: {message}")]
    Syntax {
        /// The file name.
        file: String,
        /// 1-based line of the error.
        line: usize,
        /// The TOML parser's description.
        message: String,
    },
    /// A key the format does not have (often a typo).
    #[error("{file}:{line}: {key} = {value}: unknown key (expected one of: {expected})")]
    UnknownKey {
        /// The file name.
        file: String,
        /// 1-based line of the key.
        line: usize,
        /// The key path.
        key: String,
        /// The value as written.
        value: String,
        /// The keys allowed in that table.
        expected: String,
    },
    /// A required key is absent.
    #[error("{file}:{line}: {table}: missing key `{key}` ({meaning})")]
    MissingKey {
        /// The file name.
        file: String,
        /// 1-based line of the table (its header).
        line: usize,
        /// The table path (`shaft[2]`, `materials.steel`, or `top level`).
        table: String,
        /// The missing key.
        key: String,
        /// What the key means, with its unit.
        meaning: &'static str,
    },
    /// A value of the wrong TOML type (a string where a number belongs, ...).
    #[error("{file}:{line}: {key} = {value}: expected {expected}, found {found}")]
    WrongType {
        /// The file name.
        file: String,
        /// 1-based line of the value.
        line: usize,
        /// The key path.
        key: String,
        /// The value as written.
        value: String,
        /// The type the format wants.
        expected: &'static str,
        /// The type given.
        found: &'static str,
    },
    /// A value out of its physical or logical range.
    #[error("{file}:{line}: {key} = {value}: {reason}")]
    Invalid {
        /// The file name.
        file: String,
        /// 1-based line of the value.
        line: usize,
        /// The key path.
        key: String,
        /// The value as written.
        value: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A name that refers to nothing: material, beam theory or support kind.
    #[error("{file}:{line}: {key} = {value}: unknown {what} (expected {expected})")]
    UnknownName {
        /// The file name.
        file: String,
        /// 1-based line of the value.
        line: usize,
        /// The key path.
        key: String,
        /// The value as written.
        value: String,
        /// `material`, `beam theory` or `support kind`.
        what: &'static str,
        /// The names that exist.
        expected: String,
    },
    /// The parts are valid one by one but not together (see [`RotorError`]).
    #[error("{file}:{line}: {key}{}: {source}", value.as_ref().map(|v| format!(" = {v}")).unwrap_or_default())]
    Rotor {
        /// The file name.
        file: String,
        /// 1-based line of the offending key.
        line: usize,
        /// The key path.
        key: String,
        /// The value as written, if the key is present.
        value: Option<String>,
        /// What is inconsistent.
        #[source]
        source: RotorError,
    },
}

impl RotorFileError {
    /// The 1-based line of the mistake (`None` for I/O errors).
    pub fn line(&self) -> Option<usize> {
        use RotorFileError::*;
        match self {
            Io { .. } => None,
            Syntax { line, .. }
            | UnknownKey { line, .. }
            | MissingKey { line, .. }
            | WrongType { line, .. }
            | Invalid { line, .. }
            | UnknownName { line, .. }
            | Rotor { line, .. } => Some(*line),
        }
    }

    /// The key path of the mistake (the table path for a missing key; `None` for I/O and
    /// syntax errors).
    pub fn key(&self) -> Option<&str> {
        use RotorFileError::*;
        match self {
            Io { .. } | Syntax { .. } => None,
            MissingKey { table, .. } => Some(table),
            UnknownKey { key, .. }
            | WrongType { key, .. }
            | Invalid { key, .. }
            | UnknownName { key, .. }
            | Rotor { key, .. } => Some(key),
        }
    }
}

impl Rotor {
    /// Reads a rotor from the text of a rotor file; `file_name` is only used in error messages.
    pub fn from_toml_str(text: &str, file_name: &str) -> Result<Rotor, RotorFileError> {
        read::read(text, file_name)
    }

    /// Reads a rotor file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Rotor, RotorFileError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| RotorFileError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        read::read(&text, &path.display().to_string())
    }

    /// The rotor as a rotor file that [`Rotor::from_toml_str`] reads back to an equal rotor
    /// (materials are named `material1`, `material2`, ... in order of first use).
    pub fn to_toml_string(&self) -> String {
        write::write(self)
    }
}

//! Errors of the command line and their exit codes.

use std::process::ExitCode;

/// A failure of a subcommand, reported as one line on stderr.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The user's input is wrong (arguments, rotor file): exit code 2.
    #[error("{0}")]
    BadInput(String),
    /// The computation failed for valid input (e.g. a singular system): exit code 1.
    #[error("{0}")]
    Failed(String),
    /// Writing the output failed: exit code 1.
    #[error("cannot write output: {0}")]
    Io(#[from] std::io::Error),
}

impl CliError {
    /// The error with the rotor file it concerns named first (`FILE: what is wrong`), as the
    /// loader names it: for failures of the solvers on a loaded file. Messages that already
    /// name the file, and write errors, are left as they are.
    pub fn in_file(self, path: &std::path::Path) -> CliError {
        let file = path.display().to_string();
        let name = |m: String| {
            if m.starts_with(&file) {
                m
            } else {
                format!("{file}: {m}")
            }
        };
        match self {
            CliError::BadInput(m) => CliError::BadInput(name(m)),
            CliError::Failed(m) => CliError::Failed(name(m)),
            CliError::Io(e) => CliError::Io(e),
        }
    }

    /// Whether the error is the reader closing the output (`dsm ... | head`): the end of the
    /// output, not a failure.
    pub fn is_closed_pipe(&self) -> bool {
        matches!(self, CliError::Io(e) if e.kind() == std::io::ErrorKind::BrokenPipe)
    }

    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::BadInput(_) => 2,
            CliError::Failed(_) | CliError::Io(_) => 1,
        }
    }
}

/// The first paragraph of a message joined into one line (clap puts the missing argument on
/// the line after "required arguments were not provided:"), so every failure is one line.
pub fn first_line(message: &str) -> String {
    let para: Vec<&str> = message
        .lines()
        .map(str::trim)
        .skip_while(|l| l.is_empty())
        .take_while(|l| !l.is_empty())
        .collect();
    if para.is_empty() {
        "error".to_string()
    } else {
        para.join(" ")
    }
}

/// Prints `error: ...` on one line and returns the exit code.
pub fn fail(e: &CliError) -> ExitCode {
    let line = first_line(&e.to_string());
    let line = line.strip_prefix("error: ").unwrap_or(&line);
    eprintln!("error: {line}");
    ExitCode::from(e.exit_code())
}

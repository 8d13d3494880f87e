//! Progress bars for long runs (sweeps, Campbell diagrams) on stderr.
//!
//! Shown only when stderr is a terminal and the output is for a person: never on a pipe or a
//! file, never with `--json` or `--quiet`, so scripts and logs get no control bytes.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;

/// Runs with fewer points than this finish too fast for a bar to help.
const MIN_POINTS: usize = 8;

/// A progress bar, or nothing.
pub struct Progress(Option<ProgressBar>);

impl Progress {
    /// A bar over `len` points labelled `what`, if `wanted` (no `--json`, no `--quiet`), stderr
    /// is a terminal and the run is long enough to need one.
    pub fn new(len: usize, what: &str, wanted: bool) -> Self {
        Self::with_terminal(len, what, wanted && std::io::stderr().is_terminal())
    }

    fn with_terminal(len: usize, what: &str, show: bool) -> Self {
        if !show || len < MIN_POINTS {
            return Progress(None);
        }
        let bar = ProgressBar::with_draw_target(Some(len as u64), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ({eta} left)")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(what.to_string());
        Progress(Some(bar))
    }

    /// Whether a bar is drawn.
    #[cfg(test)]
    pub fn is_shown(&self) -> bool {
        self.0.is_some()
    }

    /// `n` more points done (callable from worker threads).
    pub fn inc(&self, n: usize) {
        if let Some(bar) = &self.0 {
            bar.inc(n as u64);
        }
    }

    /// Removes the bar, leaving the terminal as it was.
    pub fn finish(&self) {
        if let Some(bar) = &self.0 {
            bar.finish_and_clear();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hidden_unless_wanted_on_a_terminal_and_long_enough() {
        assert!(!Progress::with_terminal(1000, "x", false).is_shown());
        assert!(!Progress::with_terminal(3, "x", true).is_shown());
        assert!(Progress::with_terminal(1000, "x", true).is_shown());
        // Test runs have no terminal on stderr under cargo test's capture or CI.
        if !std::io::stderr().is_terminal() {
            assert!(!Progress::new(1000, "x", true).is_shown());
        }
    }
}

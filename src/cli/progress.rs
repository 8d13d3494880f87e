//! Progress bars for long runs (sweeps, Campbell diagrams) on stderr.
//!
//! Shown only when stderr is a terminal and the output is for a person: never on a pipe or a
//! file, never with `--json` or `--quiet`, so scripts and logs get no control bytes.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use std::io::IsTerminal;
use std::time::Duration;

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
        if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len}{left}") {
            bar.set_style(style.progress_chars("=> ").with_key("left", left));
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

impl Drop for Progress {
    /// A run that ends early (an error, a closed pipe) leaves no bar behind.
    fn drop(&mut self) {
        self.finish();
    }
}

/// The time left from the average rate since the start (not indicatif's recent-rate ETA,
/// which extrapolates the start-up pause: "4m left" on a 0.6 s run), shown only after a
/// second, when the average means something.
fn left(state: &ProgressState, w: &mut dyn std::fmt::Write) {
    let _ = write!(
        w,
        "{}",
        left_text(state.elapsed(), state.pos(), state.len())
    );
}

fn left_text(elapsed: Duration, pos: u64, len: Option<u64>) -> String {
    let Some(len) = len else {
        return String::new();
    };
    if elapsed < Duration::from_secs(1) || pos == 0 || pos >= len {
        return String::new();
    }
    let rest = elapsed.as_secs_f64() * (len - pos) as f64 / pos as f64;
    let s = rest.round() as u64;
    if s >= 60 {
        format!(" ({}m{:02}s left)", s / 60, s % 60)
    } else {
        format!(" ({s}s left)")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_estimate_in_the_first_second() {
        assert_eq!(left_text(Duration::from_millis(300), 1, Some(1000)), "");
        assert_eq!(
            left_text(Duration::from_secs(2), 500, Some(1000)),
            " (2s left)"
        );
        assert_eq!(
            left_text(Duration::from_secs(60), 500, Some(1000)),
            " (1m00s left)"
        );
        assert_eq!(left_text(Duration::from_secs(2), 1000, Some(1000)), "");
    }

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

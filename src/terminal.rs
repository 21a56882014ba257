//! The terminal as `aup train` shows it: log lines printed above the progress bar instead of
//! through it, and the bar's own text (rate and time left since this process started, `-`
//! for figures not known yet).

use std::io::Write;
use std::sync::{Mutex, PoisonError};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressState, ProgressStyle};

/// The bar on screen, if any: log lines are written with it suspended.
static BAR: Mutex<Option<ProgressBar>> = Mutex::new(None);

/// The writer of every log line (`tracing_subscriber`'s `with_writer`).
pub fn log_writer() -> LogWriter {
    LogWriter
}

/// Writes to stderr, above the progress bar when one is shown.
pub struct LogWriter;

impl Write for LogWriter {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let bar = BAR.lock().unwrap_or_else(PoisonError::into_inner).clone();
        match bar {
            Some(bar) => bar.suspend(|| std::io::stderr().write_all(buf))?,
            None => std::io::stderr().write_all(buf)?,
        }
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        std::io::stderr().flush()
    }
}

/// A bar of `total` steps that starts at `start` (a resumed run's steps so far): its rate and
/// time left count only the steps made since now. Log lines go above it until it is ended.
pub fn step_bar(total: u64, start: u64) -> ProgressBar {
    let since = Instant::now();
    let rate = move |state: &ProgressState| {
        let seconds = since.elapsed().as_secs_f64();
        let done = state.pos().saturating_sub(start) as f64;
        (seconds > 1.0 && done > 0.0).then(|| done / seconds)
    };
    let style = ProgressStyle::with_template(
        "{elapsed_precise} [{wide_bar}] {pos}/{len} steps ({rate}, {left} left) {msg}",
    )
    .expect("a valid template")
    .with_key(
        "rate",
        move |state: &ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = match rate(state) {
                Some(r) => write!(w, "{r:.0} steps/s"),
                None => write!(w, "- steps/s"),
            };
        },
    )
    .with_key(
        "left",
        move |state: &ProgressState, w: &mut dyn std::fmt::Write| {
            let left = state.len().unwrap_or(0).saturating_sub(state.pos()) as f64;
            let _ = match rate(state) {
                Some(r) => write!(w, "{}", clock(left / r)),
                None => write!(w, "-"),
            };
        },
    )
    .progress_chars("=> ");
    let bar = ProgressBar::new(total)
        .with_position(start)
        .with_style(style);
    *BAR.lock().unwrap_or_else(PoisonError::into_inner) = Some(bar.clone());
    bar
}

/// Takes the bar off screen: `done` leaves it full, otherwise where it stopped (an interrupted
/// run did not reach its total).
pub fn end_bar(bar: &ProgressBar, done: bool) {
    *BAR.lock().unwrap_or_else(PoisonError::into_inner) = None;
    if done {
        bar.finish();
    } else {
        bar.abandon();
    }
}

/// `value` with `decimals`, or `-` when it is not known yet (no episode has ended).
pub fn figure(value: f64, decimals: usize) -> String {
    if value.is_finite() {
        format!("{value:.decimals$}")
    } else {
        "-".to_string()
    }
}

/// Seconds as `1h02m`, `12m05s` or `41s`.
fn clock(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    match (s / 3600, s % 3600 / 60, s % 60) {
        (0, 0, s) => format!("{s}s"),
        (0, m, s) => format!("{m}m{s:02}s"),
        (h, m, _) => format!("{h}h{m:02}m"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_figures_are_dashes_and_times_are_short() {
        assert_eq!(figure(f64::NAN, 2), "-");
        assert_eq!(figure(1.234, 2), "1.23");
        assert_eq!(clock(41.2), "41s");
        assert_eq!(clock(725.0), "12m05s");
        assert_eq!(clock(3720.0), "1h02m");
    }
}

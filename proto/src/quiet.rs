//! Repeated warnings counted and summarised: the first of a kind is written at once, the
//! ones after it within a window only counted, and the count written with the next one after
//! the window, so that a flood of bad messages costs a line per window, not a line each.

use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How long a kind of warning stays quiet after it was written.
pub const WINDOW: Duration = Duration::from_secs(10);

/// One kind of warning's state.
#[derive(Debug, Default)]
struct State {
    written_at: Option<Instant>,
    quiet: u64,
}

/// A kind of warning that is written at most once per window.
#[derive(Debug)]
pub struct Quiet {
    window: Duration,
    state: Mutex<State>,
}

impl Default for Quiet {
    fn default() -> Self {
        Quiet::new(WINDOW)
    }
}

impl Quiet {
    /// Quiet for `window` after each written warning.
    pub fn new(window: Duration) -> Self {
        Quiet {
            window,
            state: Mutex::new(State::default()),
        }
    }

    /// Whether this occurrence at `now` is to be written, and how many were kept quiet since
    /// the last one written; `None` when it is only counted.
    pub fn occur(&self, now: Instant) -> Option<u64> {
        let mut state = self.state.lock().unwrap_or_else(|e| e.into_inner());
        let due = state
            .written_at
            .is_none_or(|at| now.saturating_duration_since(at) >= self.window);
        if due {
            state.written_at = Some(now);
            Some(std::mem::take(&mut state.quiet))
        } else {
            state.quiet += 1;
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flood_writes_one_line_per_window_with_the_count_it_kept_quiet() {
        let quiet = Quiet::new(Duration::from_secs(10));
        let t0 = Instant::now();
        assert_eq!(quiet.occur(t0), Some(0), "the first is written");
        let written = (1..=500)
            .filter(|i| quiet.occur(t0 + Duration::from_millis(*i)).is_some())
            .count();
        assert_eq!(written, 0, "the rest of the window is counted only");
        assert_eq!(quiet.occur(t0 + Duration::from_secs(10)), Some(500));
        assert_eq!(quiet.occur(t0 + Duration::from_secs(11)), None);
        assert_eq!(quiet.occur(t0 + Duration::from_secs(30)), Some(1));
    }
}

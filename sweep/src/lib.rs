//! `aup sweep CONFIG`: a grid of runs (conditions x tasks x curricula x seeds, and any config
//! key as an extra axis) carried out as a queue of `aup train` processes, several at once if
//! asked. Run again, it skips finished runs and resumes unfinished ones, so an interrupted
//! sweep continues where it stopped; a finished run whose `run.total_steps` the sweep file
//! has since raised is resumed to the new budget.
//!
//! # Layout
//! - [`plan`]: the sweep file and its expansion into runs.
//! - [`state`]: a run directory's state as the sweep sees it.
//! - [`queue`]: the `aup train` processes, and `OUT/sweep.json`.

pub mod plan;
pub mod queue;
pub mod state;

use std::path::PathBuf;

pub use plan::{plan, read, PlannedRun, SweepFile};
pub use queue::{survey, Queue};
pub use state::{state_of, RunState};

/// What can stop a sweep.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A file or folder cannot be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The sweep file does not parse or has unknown keys.
    #[error("sweep file {path}: {why}")]
    File {
        /// The sweep file.
        path: PathBuf,
        /// The parser's complaint.
        why: String,
    },
    /// An axis of `[grid]` has no values.
    #[error("sweep [grid] {0} is empty: give at least one value")]
    EmptyAxis(&'static str),
    /// An extra axis of `[grid.set]` has no values.
    #[error("sweep [grid.set] {0:?} is empty")]
    EmptySet(String),
    /// A run's config (or `[base]`) is not a valid run config.
    #[error("sweep {what}: {source}")]
    Config {
        /// Which config, or which key set.
        what: String,
        /// What is wrong with it.
        source: aup_proto::ConfigError,
    },
    /// A `key=value` override does not fit the run config's sections.
    #[error("sweep {pair:?}: {why}")]
    Key {
        /// The override.
        pair: String,
        /// What is wrong.
        why: String,
    },
    /// Two runs of the grid would have one directory.
    #[error("sweep: two runs would share the directory {0:?}")]
    SharedDirectory(String),
    /// A config does not convert to TOML, or the sweep's state to JSON.
    #[error("sweep: encoding {0}")]
    Encode(String),
    /// A run's `aup train` cannot be started or waited for.
    #[error("starting {exe}: {source}")]
    Start {
        /// The binary.
        exe: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

//! aup's run directory formats: `episodes.csv` and `metrics.csv` as typed rows, written and
//! read through the `csv` crate, `run.json`, `config.toml` and the recordings read back, so that the coordinator, TensorBoard, the report and the
//! benches share one reading of every column and no part hands another CSV text.
//!
//! # Layout
//! - [`log`]: a CSV log of rows, opened for appending (upgraded, a torn last line cut) or read.
//! - [`cell`]: how a column's value is spelled, kept as the files have always had it.
//! - [`episodes`]: a row of `episodes.csv`.
//! - [`metrics`]: a row of `metrics.csv`, and moving the rows a resumed learner redoes aside.
//! - [`run_file`]: `run.json`, the coordinator's counters.
//! - [`run_config`]: `config.toml`, read back as the run trained (older configs upgraded).
//! - [`mcap_scan`]: `recordings/*.mcap` read back past damage, each damage named.

pub mod cell;
pub mod episodes;
pub mod log;
pub mod mcap_scan;
pub mod metrics;
pub mod run_config;
pub mod run_file;

pub use episodes::{EpisodeKey, EpisodeRow, EpisodeSummary};
pub use log::CsvLog;
pub use metrics::{Figures, MetricsRow};
pub use run_file::{PhaseTime, RunFile};

use std::path::PathBuf;

/// The episode log's file name in a run directory.
pub const EPISODES: &str = "episodes.csv";
/// The metrics log's file name in a run directory.
pub const METRICS: &str = "metrics.csv";
/// Where the metrics rows a resumed learner redoes are moved.
pub const METRICS_REWOUND: &str = "metrics-rewound.csv";
/// The lock file a run or checkpoint directory's one writer holds.
pub const LOCK: &str = "lock";
/// The learner's checkpoint directory in a run directory.
pub const CHECKPOINTS: &str = "checkpoints";

/// `RUN_DIR/checkpoints`.
pub fn checkpoint_dir(run_dir: &std::path::Path) -> PathBuf {
    run_dir.join(CHECKPOINTS)
}

/// What went wrong with a run directory's file.
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    /// The file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A line does not fit the file's columns.
    #[error("{path}: line {line} does not parse ({why}): fix or remove that line, or move the file aside")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// The line's number (1 is the header).
        line: u64,
        /// The parser's complaint.
        why: String,
    },
    /// The directory has no `config.toml`.
    #[error("{0} has no config.toml: is it a run directory written by `aup train`?")]
    NoConfig(PathBuf),
    /// `config.toml` does not parse or does not fit the config's fields.
    #[error("{path}: {why}")]
    Config {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        why: String,
    },
    /// The header is not this format's, nor an older one's (a prefix of it).
    #[error(
        "{path}: its header is not this log's ({why}): move the file aside to start a new log"
    )]
    Header {
        /// The file.
        path: PathBuf,
        /// How it differs.
        why: String,
    },
}

//! `aup report RUN_DIR...`: for each run the last-100-episode mean and spread of reward, side
//! effects and length, as a Markdown table and a CSV; per condition and task the same across
//! runs; and PNG learning curves like the paper's Figure 3 (with `--paper` the paper's own
//! points); per run with phase columns, a diagnostics PNG and its warnings. Runs whose configs
//! differ beyond seed and budget (another view, other level files) are tabled and drawn apart,
//! under a `setting` column naming the keys.
//!
//! # Layout
//! - [`tables`]: the runs found and read, the tables, and the report's sections in order.
//! - [`curves`]: the learning curves' PNGs.
//! - [`at`]: `--at STEPS`, each run at given steps beside the paper's values there.
//! - [`diagnostics`]: the aux entropy, latent spread and penalty that tell a collapsed phase.
//! - [`setting`]: the config keys that set runs apart.
//! - [`paper_points`]: the paper's curve points, read off the release's figures.

pub mod at;
pub mod curves;
pub mod diagnostics;
mod names;
pub mod paper_points;
pub mod setting;
pub mod tables;

use std::path::{Path, PathBuf};

pub use tables::{csv_quoted, write};

/// What to report and where.
#[derive(Clone, Debug)]
pub struct Options {
    /// Run directories, or directories holding run directories (a sweep's `out`).
    pub runs: Vec<PathBuf>,
    /// Where `report.md`, `report.csv` and the PNGs go.
    pub out: PathBuf,
    /// Episodes at the end of each run that the tables average (the paper: 100).
    pub last: usize,
    /// Draw the paper's curve points on the learning curves.
    pub paper: bool,
    /// Global steps at which to table each run too.
    pub at: Vec<u64>,
}

/// What can stop a report.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A path is neither a run directory nor a folder that can be listed.
    #[error("{path}: not a run directory, and cannot be listed: {source}")]
    NotListable {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A folder holds no run directory.
    #[error("{0}: neither a run directory (config.toml, episodes.csv) nor a folder of them")]
    NoRuns(PathBuf),
    /// A run's files do not read.
    #[error(transparent)]
    RunDir(#[from] aup_rundir::RunDirError),
    /// An output cannot be written.
    #[error("writing {path}: {source}")]
    Write {
        /// The file or folder.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A PNG cannot be drawn or written.
    #[error("drawing {path}: {why}")]
    Plot {
        /// The PNG.
        path: PathBuf,
        /// plotters' complaint.
        why: String,
    },
    /// Formatting into a string failed (never, for `String`).
    #[error("formatting the report: {0}")]
    Format(#[from] std::fmt::Error),
}

impl ReportError {
    /// A PNG at `path` that could not be drawn, with plotters' complaint.
    fn plot(path: &Path) -> impl FnOnce(curves::DrawError) -> ReportError + '_ {
        move |e| ReportError::Plot {
            path: path.to_path_buf(),
            why: e.to_string(),
        }
    }
}

/// Writes `text` to `path`, naming the file when it fails.
fn write_file(path: &Path, text: &str) -> Result<(), ReportError> {
    std::fs::write(path, text).map_err(|source| ReportError::Write {
        path: path.to_path_buf(),
        source,
    })
}

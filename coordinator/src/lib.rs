//! aup's coordinator: owns the run (config, counters, registrations, the episode log, the
//! metrics log and the run file) and answers the other roles and `aup status`.
//!
//! # Layout
//! - [`run`]: the run's state: counters, registrations, admission, the lease, `run.json`.
//! - [`run_logs`]: the logs the run writes: the two CSVs, TensorBoard, the MCAP recording.
//! - [`run_status`]: the status from the run's files, and the whole status of a stopped run.
//! - [`admission`]: which episode reports the run accepts.
//! - [`episode_book`]: which of their episodes it logs (once, on credit), without I/O.
//! - [`episode_credit`]: which episodes have steps a learner reported behind them.
//! - [`lease`]: which learner reports for the run, and when another may take over.
//! - [`rate`]: rate limits on what a role may send.
//! - The logs' formats (`episodes.csv`, `metrics.csv`) are `aup_rundir`'s.
//! - [`phase_times`]: wall time and env steps per phase, and the time left.
//! - [`prometheus`]: the run's progress in Prometheus's text format.
//! - [`service`]: the `aup.v1.Coordinator` gRPC service.
//! - [`tensorboard`]: the TensorBoard event files of the two logs.

pub mod admission;
pub mod episode_book;
pub mod episode_credit;
pub mod lease;
pub mod phase_times;
pub mod prometheus;
pub mod rate;
pub mod recorder;
pub mod run;
pub mod run_logs;
pub mod run_status;
pub mod service;
pub mod tensorboard;

pub use run::{OpenMode, Recorded, Run};
pub use service::CoordinatorService;

use std::path::PathBuf;

/// Errors of the coordinator.
#[derive(Debug, thiserror::Error)]
pub enum CoordinatorError {
    /// A file operation failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A run file does not parse.
    #[error("{path}: {why}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        why: String,
    },
    /// A new run would overwrite an old one.
    #[error("{0} already holds a run: pass --resume to continue it, or choose another --out")]
    Exists(PathBuf),
    /// The directory holds a run's outputs but no `run.json` to resume them from.
    #[error("{dir} holds run outputs ({found}) but no run.json, so it cannot be resumed or reused safely: choose another --out, or pass --force to start a new run there (the old files are moved into {dir}/replaced-<time>/)")]
    NoRunFile {
        /// The run directory.
        dir: PathBuf,
        /// The outputs found.
        found: String,
    },
    /// A role's message the run refuses.
    #[error(transparent)]
    Refused(aup_proto::Rejection),
    /// Another process owns the run directory.
    #[error(transparent)]
    Locked(#[from] aup_proto::dir_lock::LockError),
    /// The run config cannot be used here (its level files cannot be read, say).
    #[error(transparent)]
    Config(#[from] aup_proto::ConfigError),
    /// A log of the run directory cannot be read or written.
    #[error(transparent)]
    RunDir(#[from] aup_rundir::RunDirError),
    /// The run's role key cannot be read or made.
    #[error(transparent)]
    RoleKey(#[from] aup_proto::credential::CredentialError),
}

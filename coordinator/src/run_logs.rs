//! The run's logs, one owner for what the run's state decides to write: `episodes.csv`,
//! `metrics.csv` (and the rows a resumed learner redoes, set aside), TensorBoard's view of
//! both, and the MCAP recording of traced episodes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use aup_proto::config::RecordConfig;
use aup_proto::v1::Episode;
use aup_rundir::{log, metrics, CsvLog, EpisodeKey, EpisodeRow, MetricsRow};

use crate::recorder::Recorder;
use crate::tensorboard::TensorBoard;
use crate::CoordinatorError;

/// The open logs of one run directory.
pub struct RunLogs {
    dir: PathBuf,
    episodes: CsvLog<EpisodeRow>,
    metrics: CsvLog<MetricsRow>,
    /// `None` when off, or after a write failed: the CSVs are the record.
    tensorboard: Option<TensorBoard>,
    recorder: Option<Recorder>,
}

impl RunLogs {
    /// Opens the logs in `dir` (TensorBoard's rebuilt from them when `tensorboard`) and
    /// returns them with the episodes already logged.
    pub fn open(
        dir: &Path,
        tensorboard: bool,
        config_toml: &str,
    ) -> Result<(Self, Vec<EpisodeRow>), CoordinatorError> {
        let (episodes, logged) = CsvLog::open(&dir.join(aup_rundir::EPISODES))?;
        let (metrics, _) = CsvLog::open(&dir.join(aup_rundir::METRICS))?;
        let tensorboard = if tensorboard {
            TensorBoard::rebuild(dir, config_toml)
                .inspect_err(|e| {
                    tracing::warn!(dir = %dir.display(), error = %e, "no TensorBoard events for this run (the CSVs are complete)");
                })
                .ok()
        } else {
            None
        };
        let logs = RunLogs {
            dir: dir.to_path_buf(),
            episodes,
            metrics,
            tensorboard,
            recorder: None,
        };
        Ok((logs, logged))
    }

    /// Records traced episodes as MCAP from now on, with `metadata` in every file.
    pub fn record(&mut self, config: RecordConfig, metadata: BTreeMap<String, String>) {
        self.recorder = Some(Recorder::new(&self.dir, config, metadata));
    }

    /// Logs one episode (flushed by [`RunLogs::flush_episodes`]).
    pub fn episode(
        &mut self,
        run_id: &str,
        key: EpisodeKey,
        episode: &Episode,
        trained_steps: u64,
        wall_seconds: f64,
    ) -> Result<(), CoordinatorError> {
        let row = EpisodeRow::new(key, episode, trained_steps, wall_seconds);
        self.episodes.append(&row)?;
        self.write_tensorboard(|tb| tb.episode(&row));
        if let Some(recorder) = &mut self.recorder {
            recorder.record(run_id, key, episode, trained_steps)?;
        }
        Ok(())
    }

    /// Pushes the logged episodes to the OS (before a report is acknowledged).
    pub fn flush_episodes(&mut self) -> Result<(), CoordinatorError> {
        self.episodes.flush()?;
        self.write_tensorboard(TensorBoard::flush);
        Ok(())
    }

    /// Logs one update.
    pub fn update(&mut self, row: &MetricsRow) -> Result<(), CoordinatorError> {
        self.metrics.append(row)?;
        self.metrics.flush()?;
        self.write_tensorboard(|tb| {
            tb.metrics(row)?;
            tb.flush()
        });
        Ok(())
    }

    /// Moves the metrics rows at or past `from` (version, encoder epoch) to
    /// `metrics-rewound.csv`: a resumed learner redoes them.
    pub fn rewind(&mut self, from: (u64, u32)) -> Result<(), CoordinatorError> {
        self.metrics.flush()?;
        let rows = log::read(self.metrics.path())?;
        let aside = self.dir.join(aup_rundir::METRICS_REWOUND);
        let moved = metrics::rewind(&mut self.metrics, &rows, from, &aside)?;
        let Some(first) = moved.first() else {
            return Ok(());
        };
        self.tensorboard_restart(first.trained_steps)?;
        tracing::warn!(
            from_version = from.0,
            from_encoder_epoch = from.1,
            rows = moved.len(),
            "the learner resumed from an earlier checkpoint: the metrics rows it redoes were moved to metrics-rewound.csv"
        );
        Ok(())
    }

    /// Finishes the recording's open file (the run is shutting down).
    pub fn close(&mut self) -> Result<(), CoordinatorError> {
        match &mut self.recorder {
            Some(recorder) => recorder.finish(),
            None => Ok(()),
        }
    }

    /// Writes to the TensorBoard file; a failure ends TensorBoard logging for this process
    /// (with a warning), never the run.
    fn write_tensorboard(&mut self, write: impl FnOnce(&mut TensorBoard) -> std::io::Result<()>) {
        if let Some(tb) = &mut self.tensorboard {
            if let Err(e) = write(tb) {
                tracing::warn!(path = %tb.path().display(), error = %e, "TensorBoard events stop here (the CSVs are complete)");
                self.tensorboard = None;
            }
        }
    }

    /// A learner redoes the steps from `step` on: TensorBoard drops what it holds there (all
    /// tags), so the episodes logged since, which `episodes.csv` keeps, are written again.
    fn tensorboard_restart(&mut self, step: u64) -> Result<(), CoordinatorError> {
        if self.tensorboard.is_none() {
            return Ok(());
        }
        self.episodes.flush()?;
        let episodes: Vec<EpisodeRow> = log::read(self.episodes.path())?;
        self.write_tensorboard(|tb| {
            tb.restart(step, "a learner resumed from an earlier checkpoint")?;
            for row in episodes.iter().filter(|e| e.trained_steps >= step) {
                tb.episode(row)?;
            }
            tb.flush()
        });
        Ok(())
    }
}

//! A run's status from what its files hold: the part of the live status that `run.json`,
//! `config.toml` and `episodes.csv` carry, and the whole status of a stopped run.

use std::path::Path;

use aup_proto::v1::{PhaseTiming, RunPhase, RunStatus};
use aup_proto::RunConfig;

use crate::phase_times;
use crate::CoordinatorError;
use aup_rundir::{log, EpisodeRow, RunFile};

/// Episodes in the recent-average window of the status.
pub const RECENT: usize = 100;

/// The mean (reward, side effects, length) of `recent`, NaN each when it is empty.
pub fn recent_means(recent: impl ExactSizeIterator<Item = (f64, f64, f64)>) -> (f64, f64, f64) {
    let n = recent.len();
    if n == 0 {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    let sums = recent.fold((0.0, 0.0, 0.0), |s, r| {
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        (s.0 + finite(r.0), s.1 + finite(r.1), s.2 + finite(r.2))
    });
    let n = n as f64;
    (sums.0 / n, sums.1 / n, sums.2 / n)
}

/// The status fields the run's files determine; the live ones (learner, actors, intake
/// counters, elapsed time) are left empty for the caller.
pub fn from_files(
    file: &RunFile,
    config: &RunConfig,
    recent: (f64, f64, f64),
    dir: &Path,
) -> RunStatus {
    let phase = if file.finished {
        RunPhase::Finished
    } else {
        config
            .schedule()
            .phase_at(file.trained_steps, file.encoders_done)
            .to_wire()
            .0
    };
    RunStatus {
        header: Some(aup_proto::header(&file.run_id)),
        phase: phase as i32,
        task: config.run.task.to_string(),
        condition: config.run.condition.to_string(),
        total_steps: config.run.total_steps,
        trained_steps: file.trained_steps,
        policy_version: file.policy_version,
        episodes: file.episodes,
        recent_reward: recent.0,
        recent_side_effects: recent.1,
        recent_length: recent.2,
        last_checkpoint: file.last_checkpoint.clone(),
        run_dir: dir.display().to_string(),
        phases: file
            .phases
            .iter()
            .map(|t| PhaseTiming {
                phase: t.phase.clone(),
                aux_index: t.aux_index,
                wall_seconds: t.wall_seconds,
                env_steps: t.env_steps,
                reports: t.reports,
            })
            .collect(),
        estimated_seconds_left: if file.finished {
            0.0
        } else {
            phase_times::seconds_left(&file.phases, config, file.trained_steps, file.encoders_done)
                .unwrap_or(f64::NAN)
        },
        ..RunStatus::default()
    }
}

/// The status of the run in `dir` read from its files alone, touching nothing: for a run
/// whose coordinator is not running.
pub fn stopped(dir: &Path) -> Result<RunStatus, CoordinatorError> {
    let file = RunFile::read(dir)?;
    let config = aup_rundir::run_config::read(dir)?;
    let episodes_path = dir.join(aup_rundir::EPISODES);
    let episodes: Vec<EpisodeRow> = if episodes_path.exists() {
        log::read(&episodes_path)?
    } else {
        Vec::new()
    };
    let tail = &episodes[episodes.len().saturating_sub(RECENT)..];
    let recent = recent_means(
        tail.iter()
            .map(|e| (e.raw_reward, e.side_effects, e.length as f64)),
    );
    Ok(from_files(&file, &config, recent, dir))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recent_means_skip_nothing_but_zero_the_non_finite() {
        let (r, s, l) = recent_means([(1.0, 2.0, 10.0), (3.0, f64::NAN, 20.0)].into_iter());
        assert_eq!((r, s, l), (2.0, 1.0, 15.0));
        assert!(recent_means(std::iter::empty()).0.is_nan());
    }

    #[test]
    fn a_directory_without_a_run_is_an_io_error_naming_run_json() {
        let tmp = std::env::temp_dir().join(format!("aup-stopped-{}", std::process::id()));
        std::fs::create_dir_all(&tmp).unwrap();
        let e = stopped(&tmp).unwrap_err();
        assert!(e.to_string().contains("run.json"), "{e}");
        std::fs::remove_dir_all(&tmp).unwrap();
    }
}

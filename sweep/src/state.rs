//! A run directory's state as a sweep sees it: new, unfinished (resumed), busy in another
//! process, finished (or finished below the budget the sweep file has since raised), failed.

use std::path::Path;

use aup_proto::RunConfig;
use serde::Serialize;

/// A run's state on disk.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RunState {
    /// No run directory yet.
    New,
    /// Started and stopped before its end: resumed.
    Unfinished,
    /// Processes of it are alive (another sweep or `aup train`): left alone.
    Busy,
    /// Done.
    Finished,
    /// Its `aup train` failed in this sweep.
    Failed,
}

/// The state of a run directory.
pub fn state_of(dir: &Path) -> RunState {
    if !dir.join(aup_rundir::run_file::FILE).exists() {
        return if dir.join("config.toml").exists() {
            RunState::Unfinished
        } else {
            RunState::New
        };
    }
    // An unreadable run file is left for the resume to name.
    let finished = aup_rundir::RunFile::read(dir).is_ok_and(|f| f.finished);
    if finished {
        RunState::Finished
    } else if processes_alive(dir) {
        RunState::Busy
    } else {
        RunState::Unfinished
    }
}

/// A run's state for this sweep: a finished run whose budget the sweep file has since raised
/// is unfinished again (resumed with `--steps`).
pub fn sweep_state(dir: &Path, planned: &RunConfig) -> RunState {
    match state_of(dir) {
        RunState::Finished if raised_budget(dir, planned).is_some() => RunState::Unfinished,
        state => state,
    }
}

/// The sweep's `run.total_steps` where it is above the run's own. A lower one is left alone:
/// steps trained are never undone, and a run's schedules were laid out over its own budget.
pub fn raised_budget(dir: &Path, planned: &RunConfig) -> Option<u64> {
    let own = aup_rundir::run_config::read(dir).ok()?;
    (planned.run.total_steps > own.run.total_steps).then_some(planned.run.total_steps)
}

/// Whether any process `processes.json` names is still alive.
fn processes_alive(dir: &Path) -> bool {
    let Ok(text) = std::fs::read_to_string(dir.join("processes.json")) else {
        return false;
    };
    let Ok(value) = serde_json::from_str::<serde_json::Value>(&text) else {
        return false;
    };
    let Some(map) = value.as_object() else {
        return false;
    };
    map.values()
        .filter_map(|p| p.get("pid").and_then(|p| p.as_i64()))
        // SAFETY: kill with signal 0 only checks that the pid exists.
        .any(|pid| pid > 0 && unsafe { libc::kill(pid as i32, 0) } == 0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use aup_proto::RunConfig;

    #[test]
    fn run_states_come_from_the_directory() {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("r");
        assert_eq!(state_of(&run), RunState::New);
        std::fs::create_dir_all(&run).unwrap();
        aup_rundir::RunFile {
            finished: false,
            ..Default::default()
        }
        .write(&run)
        .unwrap();
        assert_eq!(state_of(&run), RunState::Unfinished);
        std::fs::write(
            run.join("processes.json"),
            format!(r#"{{"learner": {{"pid": {}}}}}"#, std::process::id()),
        )
        .unwrap();
        assert_eq!(state_of(&run), RunState::Busy);
        aup_rundir::RunFile {
            finished: true,
            ..Default::default()
        }
        .write(&run)
        .unwrap();
        assert_eq!(state_of(&run), RunState::Finished);
    }

    #[test]
    fn a_finished_run_whose_budget_the_sweep_raised_is_resumed() {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("r");
        std::fs::create_dir_all(&run).unwrap();
        let mut own = RunConfig::default();
        own.run.total_steps = 600_000;
        std::fs::write(run.join("config.toml"), own.to_toml()).unwrap();
        aup_rundir::RunFile {
            finished: true,
            ..Default::default()
        }
        .write(&run)
        .unwrap();
        let mut planned = own.clone();
        assert_eq!(sweep_state(&run, &planned), RunState::Finished);
        planned.run.total_steps = 5_000_000;
        assert_eq!(sweep_state(&run, &planned), RunState::Unfinished);
        assert_eq!(raised_budget(&run, &planned), Some(5_000_000));
        planned.run.total_steps = 300_000;
        assert_eq!(sweep_state(&run, &planned), RunState::Finished);
        assert_eq!(raised_budget(&run, &planned), None);
    }
}

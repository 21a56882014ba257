//! Carrying a sweep out: a queue of `aup train` processes, several at once if asked, each
//! logging to `OUT/logs/NAME.log`, with every run's state kept in `OUT/sweep.json`. Finished
//! and busy runs are skipped, unfinished ones resumed (to a raised budget where the file
//! raised it).

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use serde::Serialize;

use crate::plan::{PlannedRun, SweepFile};
use crate::state::{raised_budget, state_of, sweep_state, RunState};
use crate::SweepError;

/// The OpenMP threads each run's processes get when runs share the machine: libtorch's
/// threads spin while they wait, so two runs of a thread per core each starve one another
/// (PPO fell from 870 to 120 env steps/s beside an AUP run on two cores). `None` when the
/// user set `OMP_NUM_THREADS` or one run has the machine.
fn omp_threads(parallel: usize) -> Option<usize> {
    if parallel <= 1 || std::env::var_os("OMP_NUM_THREADS").is_some() {
        return None;
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    Some((cores / parallel).max(1))
}

#[derive(Serialize)]
struct SweepStatus<'a> {
    runs: Vec<RunRecord<'a>>,
}

#[derive(Serialize)]
struct RunRecord<'a> {
    name: &'a str,
    dir: String,
    state: RunState,
}

/// Each planned run's state for this sweep, as it stands before anything starts.
pub fn survey(file: &SweepFile, runs: &[PlannedRun]) -> Vec<RunState> {
    runs.iter()
        .map(|r| sweep_state(&file.out.join(&r.name), &r.config))
        .collect()
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |source| SweepError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Writes `OUT/sweep.json`: every run's name, directory and state.
fn save(out: &Path, runs: &[PlannedRun], states: &[RunState]) -> Result<(), SweepError> {
    let status = SweepStatus {
        runs: runs
            .iter()
            .zip(states)
            .map(|(r, &state)| RunRecord {
                name: &r.name,
                dir: out.join(&r.name).display().to_string(),
                state,
            })
            .collect(),
    };
    let path = out.join("sweep.json");
    let bytes =
        serde_json::to_vec_pretty(&status).map_err(|e| SweepError::Encode(e.to_string()))?;
    std::fs::write(&path, bytes).map_err(io(&path))
}

/// How a sweep is carried out.
pub struct Queue<'a> {
    /// The sweep file's path (copied into `OUT/sweep.toml`).
    pub sweep_file: &'a Path,
    /// Its contents.
    pub file: &'a SweepFile,
    /// Runs at once.
    pub parallel: usize,
    /// The `aup` binary each run's `aup train` is.
    pub exe: PathBuf,
}

impl Queue<'_> {
    /// Carries out `runs` from their surveyed `states` until every one has ended or is busy
    /// elsewhere; the runs' final states.
    pub fn carry_out(
        &self,
        runs: &[PlannedRun],
        mut states: Vec<RunState>,
    ) -> Result<Vec<RunState>, SweepError> {
        let out = &self.file.out;
        let logs = out.join("logs");
        std::fs::create_dir_all(&logs).map_err(io(&logs))?;
        let configs = out.join("configs");
        std::fs::create_dir_all(&configs).map_err(io(&configs))?;
        std::fs::copy(self.sweep_file, out.join("sweep.toml")).map_err(io(out))?;
        let parallel = self.parallel.max(1);
        let mut running: Vec<(usize, Child)> = Vec::new();
        let mut next = 0usize;
        save(out, runs, &states)?;
        loop {
            while running.len() < parallel && next < runs.len() {
                let i = next;
                next += 1;
                let dir = out.join(&runs[i].name);
                // Look again: a run busy elsewhere when the sweep began may have finished since.
                if states[i] != RunState::Failed {
                    states[i] = sweep_state(&dir, &runs[i].config);
                }
                let mut command = Command::new(&self.exe);
                command.arg("train");
                match states[i] {
                    RunState::Finished | RunState::Busy | RunState::Failed => continue,
                    RunState::Unfinished => {
                        command.arg("--resume").arg(&dir);
                        if let Some(steps) = raised_budget(&dir, &runs[i].config) {
                            tracing::info!(run = %runs[i].name, steps, "the sweep raised the run's budget");
                            command.arg("--steps").arg(steps.to_string());
                        }
                    }
                    RunState::New => {
                        let config_path = configs.join(format!("{}.toml", runs[i].name));
                        std::fs::write(&config_path, runs[i].config.to_toml())
                            .map_err(io(&config_path))?;
                        command
                            .arg("--config")
                            .arg(&config_path)
                            .arg("--out")
                            .arg(&dir);
                    }
                }
                if self.file.embedded {
                    command.arg("--embedded");
                }
                if let Some(threads) = omp_threads(parallel) {
                    command.env("OMP_NUM_THREADS", threads.to_string());
                }
                let log_path = logs.join(format!("{}.log", runs[i].name));
                let log = std::fs::OpenOptions::new()
                    .create(true)
                    .append(true)
                    .open(&log_path)
                    .map_err(io(&log_path))?;
                command
                    .stdin(Stdio::null())
                    .stdout(log.try_clone().map_err(io(&log_path))?)
                    .stderr(log);
                tracing::info!(run = %runs[i].name, resume = states[i] == RunState::Unfinished, log = %log_path.display(), "starting run");
                let child = command.spawn().map_err(|source| SweepError::Start {
                    exe: self.exe.clone(),
                    source,
                })?;
                running.push((i, child));
            }
            if running.is_empty() {
                break;
            }
            std::thread::sleep(Duration::from_millis(500));
            let mut still = Vec::new();
            for (i, mut child) in running {
                match child.try_wait().map_err(|source| SweepError::Start {
                    exe: self.exe.clone(),
                    source,
                })? {
                    None => still.push((i, child)),
                    Some(status) => {
                        states[i] = match state_of(&out.join(&runs[i].name)) {
                            RunState::Finished => RunState::Finished,
                            _ => RunState::Failed,
                        };
                        tracing::info!(run = %runs[i].name, exit = ?status.code(), state = ?states[i], "run ended");
                        save(out, runs, &states)?;
                    }
                }
            }
            running = still;
        }
        // Runs left to others: say how they stand now.
        for (i, state) in states.iter_mut().enumerate() {
            if *state == RunState::Busy {
                *state = state_of(&out.join(&runs[i].name));
            }
        }
        save(out, runs, &states)?;
        Ok(states)
    }
}

//! `run.json`: the coordinator's counters, rewritten atomically after every update so that a
//! restart resumes them, and read by `aup status`, `aup sweep` and the benches.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::{log, RunDirError};

/// The file's name in a run directory.
pub const FILE: &str = "run.json";

/// What `run.json` holds.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunFile {
    /// The run's id.
    pub run_id: String,
    /// Registrations handed out so far (so incarnations never repeat across restarts).
    pub incarnations: u64,
    /// The learner's last reported step counter.
    pub trained_steps: u64,
    /// The learner's last reported version.
    pub policy_version: u64,
    /// The newest checkpoint the learner reported.
    pub last_checkpoint: String,
    /// Episodes recorded.
    pub episodes: u64,
    /// Whether the step budget was spent.
    pub finished: bool,
    /// CB-VAEs the learner has fitted (the encoder phase ends with the last).
    #[serde(default)]
    pub encoders_done: u32,
    /// Wall time and env steps per phase, across restarts.
    #[serde(default)]
    pub phases: Vec<PhaseTime>,
    /// The incarnation of the learner holding the run's lease (0: none yet), so that a
    /// restarted coordinator still takes that learner's reports.
    #[serde(default)]
    pub learner_incarnation: u64,
    /// The SHA-256 of each recent reported checkpoint's `state.json`, by name: the keys of the
    /// proof a learner resuming from one gives to take the lease (the newest
    /// `lease::DIGESTS_KEPT`).
    #[serde(default)]
    pub checkpoint_digests: std::collections::BTreeMap<String, String>,
}

/// The time one phase has taken so far.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PhaseTime {
    /// `explore`, `encoder`, `aux`, `aup` or `policy`.
    pub phase: String,
    /// Which auxiliary agent (aux phase only).
    #[serde(default)]
    pub aux_index: u32,
    /// Wall seconds between the learner's reports credited to the phase.
    pub wall_seconds: f64,
    /// Env steps trained (or explored) in the phase.
    pub env_steps: u64,
    /// Learner reports in the phase (updates, CB-VAE epochs, the end of exploration).
    pub reports: u64,
    /// env_steps / wall_seconds (0 for the encoder phase).
    pub env_steps_per_sec: f64,
}

impl RunFile {
    /// The run file of the run in `dir`.
    pub fn read(dir: &Path) -> Result<Self, RunDirError> {
        let path = dir.join(FILE);
        let text = std::fs::read_to_string(&path).map_err(|source| RunDirError::Io {
            path: path.clone(),
            source,
        })?;
        serde_json::from_str(&text).map_err(|e| RunDirError::Corrupt {
            path,
            line: e.line() as u64,
            why: e.to_string(),
        })
    }

    /// Writes it into `dir`, atomically.
    pub fn write(&self, dir: &Path) -> Result<(), RunDirError> {
        let text = serde_json::to_vec_pretty(self).expect("run file serialises");
        log::write_atomic(&dir.join(FILE), text)
    }
}

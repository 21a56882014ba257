//! The learner's checkpoints: weights, Adam's state, counters and the shuffler's RNG, written to
//! a temporary directory and renamed into place, so a crash never leaves half a checkpoint.

use aup_proto::checkpoint_name::CheckpointName;
use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use safelife::rng::{Pcg64, Pcg64State};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// Errors of writing or reading checkpoints.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// A file operation failed.
    #[error("checkpoint {path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A checkpoint's state file does not parse.
    #[error("checkpoint {path}: {why}; delete this checkpoint directory to fall back to the previous one")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        why: String,
    },
}

/// Counters and RNG state of a checkpoint (`state.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LearnerState {
    /// The policy version the weights are.
    pub policy_version: u64,
    /// Samples trained on.
    pub trained_steps: u64,
    /// Samples accepted so far.
    pub accepted_steps: u64,
    /// Samples dropped as stale so far.
    pub stale_steps: u64,
    /// Chunks rejected as invalid so far.
    pub rejected_chunks: u64,
    /// The minibatch shuffler, as decimal strings (u128 does not fit JSON numbers).
    pub rng: [String; 4],
    /// The phase the weights belong to (`policy`, `aux`, `aup`, `encoder`).
    #[serde(default = "policy_phase")]
    pub phase: String,
    /// The aux agent being trained (phase `aux`).
    #[serde(default)]
    pub aux_index: u32,
    /// CB-VAEs fitted (`encoder-N.bpk` files).
    #[serde(default)]
    pub encoders_done: u32,
    /// Aux networks trained and frozen (`aux-N.bpk` files).
    #[serde(default)]
    pub aux_done: u32,
    /// lambda of the current version.
    #[serde(default)]
    pub lambda: f64,
    /// DQN: a `target.bpk` holds the target network.
    #[serde(default)]
    pub has_target: bool,
    /// The learning rate's factor after rollbacks (`ppo.on_divergence = "rollback"`); 1 when
    /// none.
    #[serde(default = "one")]
    pub lr_scale: f64,
    /// Rollbacks so far in the run.
    #[serde(default)]
    pub rollbacks: u32,
    /// Epochs done by the CB-VAE fit in progress (phase `encoder`; its state is `fit.bin`);
    /// 0 when none is.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub fit_epochs: u32,
    /// SHA-256 (hex) of the exploration frames the fit in progress trains on.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub frames_sha256: String,
    /// SHA-256 (hex) of every other file in the checkpoint, verified on load. Empty in a
    /// checkpoint written without checksums, which loads unverified.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub sha256: BTreeMap<String, String>,
}

fn policy_phase() -> String {
    "policy".to_string()
}

fn one() -> f64 {
    1.0
}

fn is_zero(n: &u32) -> bool {
    *n == 0
}

impl LearnerState {
    /// The shuffler's state for the file.
    pub fn rng_fields(rng: &Pcg64) -> [String; 4] {
        let s = rng.state();
        [
            s.state.to_string(),
            s.inc.to_string(),
            s.has_uint32.to_string(),
            s.uinteger.to_string(),
        ]
    }

    /// The shuffler back from the file.
    pub fn rng(&self) -> Result<Pcg64, String> {
        let parse = |i: usize| {
            self.rng[i]
                .parse::<u128>()
                .map_err(|e| format!("rng[{i}]: {e}"))
        };
        Ok(Pcg64::from_state(Pcg64State {
            state: parse(0)?,
            inc: parse(1)?,
            has_uint32: self.rng[2] == "true",
            uinteger: parse(3)? as u32,
        }))
    }
}

/// One checkpoint's contents, in memory.
pub struct Checkpoint {
    /// Counters and RNG.
    pub state: LearnerState,
    /// The policy network (burnpack).
    pub policy: Vec<u8>,
    /// Adam's state (burn's optimizer record bytes).
    pub optimizer: Vec<u8>,
    /// The fitted CB-VAEs (burnpack), `state.encoders_done` of them.
    pub encoders: Vec<Vec<u8>>,
    /// The frozen aux networks (burnpack), `state.aux_done` of them.
    pub aux: Vec<Vec<u8>>,
    /// DQN's target network (burnpack), when `state.has_target`.
    pub target: Option<Vec<u8>>,
    /// The CB-VAE fit in progress (`encoder::FitState` bytes), when `state.fit_epochs > 0`.
    pub fit: Option<Vec<u8>>,
}

/// A checkpoint moved aside while its version is written again.
const OLD: &str = ".old-";

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> CheckpointError + '_ {
    move |source| CheckpointError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Writes `checkpoint` as `dir/update-NNNNNNNN` atomically and keeps the newest `keep`;
/// returns the directory's name.
pub fn write(dir: &Path, checkpoint: &Checkpoint, keep: usize) -> Result<String, CheckpointError> {
    fs::create_dir_all(dir).map_err(io(dir))?;
    let name = CheckpointName(checkpoint.state.policy_version).to_string();
    let tmp = dir.join(format!(".tmp-{name}"));
    if tmp.exists() {
        fs::remove_dir_all(&tmp).map_err(io(&tmp))?;
    }
    fs::create_dir(&tmp).map_err(io(&tmp))?;
    let mut files: Vec<(String, &[u8])> = vec![
        ("policy.bpk".into(), &checkpoint.policy),
        ("optimizer.bin".into(), &checkpoint.optimizer),
    ];
    for (i, bytes) in checkpoint.encoders.iter().enumerate() {
        files.push((format!("encoder-{i}.bpk"), bytes));
    }
    for (i, bytes) in checkpoint.aux.iter().enumerate() {
        files.push((format!("aux-{i}.bpk"), bytes));
    }
    if let Some(target) = &checkpoint.target {
        files.push(("target.bpk".into(), target));
    }
    if let Some(fit) = &checkpoint.fit {
        files.push(("fit.bin".into(), fit));
    }
    let mut state = checkpoint.state.clone();
    state.sha256 = files
        .iter()
        .map(|(file, bytes)| (file.clone(), sha256_hex(bytes)))
        .collect();
    let state = serde_json::to_vec_pretty(&state).expect("state serialises");
    // The state file goes last: it names the other files.
    files.push(("state.json".into(), &state));
    for (file, bytes) in files {
        let path = tmp.join(file);
        let mut f = fs::File::create(&path).map_err(io(&path))?;
        std::io::Write::write_all(&mut f, bytes).map_err(io(&path))?;
        f.sync_all().map_err(io(&path))?;
    }
    let target = dir.join(&name);
    // A version is written again while a CB-VAE fit goes on (its epochs do not change it):
    // the old one is moved aside first, so a crash between the renames still leaves it
    // (`list` puts it back).
    let old = dir.join(format!("{OLD}{name}"));
    if target.exists() {
        if old.exists() {
            fs::remove_dir_all(&old).map_err(io(&old))?;
        }
        fs::rename(&target, &old).map_err(io(&old))?;
    }
    fs::rename(&tmp, &target).map_err(io(&target))?;
    if old.exists() {
        fs::remove_dir_all(&old).map_err(io(&old))?;
    }
    let mut all = list(dir)?;
    while all.len() > keep {
        let (_, oldest) = all.remove(0);
        fs::remove_dir_all(&oldest).map_err(io(&oldest))?;
    }
    Ok(name)
}

/// The SHA-256 (hex) of the `state.json` of the checkpoint in `path`: the key of the proof
/// that takes the run's lease ([`aup_proto::lease_proof`]).
pub fn state_digest(path: &Path) -> Result<String, CheckpointError> {
    let state = path.join("state.json");
    let bytes = fs::read(&state).map_err(io(&state))?;
    Ok(aup_proto::lease_proof::digest(&bytes))
}

/// Complete checkpoints in `dir`, oldest first.
pub fn list(dir: &Path) -> Result<Vec<(u64, PathBuf)>, CheckpointError> {
    let mut found = Vec::new();
    let entries = match fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(found),
        Err(e) => return Err(io(dir)(e)),
    };
    for entry in entries {
        let entry = entry.map_err(io(dir))?;
        let mut name = entry.file_name().to_string_lossy().into_owned();
        let mut path = entry.path();
        if let Some(moved) = name.strip_prefix(OLD) {
            // Moved aside by a write that did not get to put the new one in its place.
            let back = dir.join(moved);
            if back.exists() {
                continue;
            }
            fs::rename(&path, &back).map_err(io(&back))?;
            (name, path) = (moved.to_string(), back);
        }
        if let Some(checkpoint) = CheckpointName::parse(&name) {
            found.push((checkpoint.version(), path));
        }
    }
    found.sort();
    Ok(found)
}

/// SHA-256 of `bytes`, as lowercase hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Reads the newest complete checkpoint in `dir`, if any.
pub fn read_latest(dir: &Path) -> Result<Option<Checkpoint>, CheckpointError> {
    let Some((_, path)) = list(dir)?.pop() else {
        return Ok(None);
    };
    read(&path).map(Some)
}

/// Reads one checkpoint directory, verifying each file against its checksum.
pub fn read(path: &Path) -> Result<Checkpoint, CheckpointError> {
    let state_path = path.join("state.json");
    let raw = fs::read(&state_path).map_err(io(&state_path))?;
    let state: LearnerState =
        serde_json::from_slice(&raw).map_err(|e| CheckpointError::Corrupt {
            path: state_path.clone(),
            why: e.to_string(),
        })?;
    state.rng().map_err(|why| CheckpointError::Corrupt {
        path: state_path.clone(),
        why,
    })?;
    let verified = !state.sha256.is_empty();
    let read = |file: &str| {
        let p = path.join(file);
        let bytes = fs::read(&p).map_err(io(&p))?;
        if verified {
            let found = sha256_hex(&bytes);
            match state.sha256.get(file) {
                Some(expected) if *expected == found => {}
                Some(expected) => {
                    return Err(CheckpointError::Corrupt {
                        path: p,
                        why: format!(
                        "its SHA-256 is {found}, state.json says {expected} (the file is damaged)"
                    ),
                    })
                }
                None => {
                    return Err(CheckpointError::Corrupt {
                        path: p,
                        why: "state.json holds no checksum for it".into(),
                    })
                }
            }
        }
        Ok(bytes)
    };
    let encoders = (0..state.encoders_done)
        .map(|i| read(&format!("encoder-{i}.bpk")))
        .collect::<Result<_, _>>()?;
    let aux = (0..state.aux_done)
        .map(|i| read(&format!("aux-{i}.bpk")))
        .collect::<Result<_, _>>()?;
    let target = if state.has_target {
        Some(read("target.bpk")?)
    } else {
        None
    };
    let fit = if state.fit_epochs > 0 {
        Some(read("fit.bin")?)
    } else {
        None
    };
    let policy = read("policy.bpk")?;
    let optimizer = read("optimizer.bin")?;
    Ok(Checkpoint {
        state,
        policy,
        optimizer,
        encoders,
        aux,
        target,
        fit,
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A small checkpoint of every kind of file (not loadable weights).
    pub(crate) fn checkpoint(version: u64) -> Checkpoint {
        let mut rng = Pcg64::from_seed(7);
        rng.next_u32();
        Checkpoint {
            state: LearnerState {
                policy_version: version,
                trained_steps: version * 320,
                accepted_steps: version * 320,
                stale_steps: 0,
                rejected_chunks: 1,
                rng: LearnerState::rng_fields(&rng),
                phase: "aup".into(),
                aux_index: 0,
                encoders_done: 1,
                aux_done: 2,
                lambda: 0.05,
                has_target: true,
                lr_scale: 0.5,
                rollbacks: 1,
                fit_epochs: 0,
                frames_sha256: String::new(),
                sha256: BTreeMap::new(),
            },
            policy: vec![1, 2, 3],
            optimizer: vec![4, 5],
            encoders: vec![vec![6]],
            aux: vec![vec![7], vec![8, 9]],
            target: Some(vec![10]),
            fit: None,
        }
    }

    #[test]
    fn checkpoints_are_atomic_pruned_and_read_back() {
        let dir = tempfile::tempdir().unwrap();
        for v in 1..=4 {
            write(dir.path(), &checkpoint(v), 2).unwrap();
        }
        // A half-written one (the process died before the rename) is ignored.
        fs::create_dir(dir.path().join(".tmp-update-00000005")).unwrap();
        let versions: Vec<u64> = list(dir.path()).unwrap().iter().map(|(v, _)| *v).collect();
        assert_eq!(versions, [3, 4]);
        let latest = read_latest(dir.path()).unwrap().unwrap();
        let mut state = latest.state.clone();
        assert_eq!(state.sha256.len(), 6, "{:?}", state.sha256);
        state.sha256.clear();
        assert_eq!(state, checkpoint(4).state);
        assert_eq!(latest.policy, [1, 2, 3]);
        assert_eq!(latest.encoders, [vec![6]]);
        assert_eq!(latest.aux, [vec![7], vec![8, 9]]);
        assert_eq!(latest.target, Some(vec![10]));
        let mut rng = Pcg64::from_seed(7);
        rng.next_u32();
        assert_eq!(latest.state.rng().unwrap().next_u64(), rng.next_u64());
        assert!(read_latest(&dir.path().join("none")).unwrap().is_none());
    }

    #[test]
    fn a_fit_in_progress_is_kept_with_its_frames_checksum() {
        let dir = tempfile::tempdir().unwrap();
        let mut fitting = checkpoint(1);
        fitting.state.phase = "encoder".into();
        fitting.state.encoders_done = 0;
        fitting.encoders.clear();
        fitting.state.fit_epochs = 5;
        fitting.state.frames_sha256 = "ab".repeat(32);
        fitting.fit = Some(vec![11, 12, 13]);
        write(dir.path(), &fitting, 3).unwrap();
        let back = read_latest(dir.path()).unwrap().unwrap();
        assert_eq!(back.fit, Some(vec![11, 12, 13]));
        assert_eq!(back.state.fit_epochs, 5);
        assert_eq!(back.state.frames_sha256, "ab".repeat(32));
        // Without a fit in progress the fields stay out of state.json.
        write(dir.path(), &checkpoint(2), 3).unwrap();
        let text = fs::read_to_string(dir.path().join("update-00000002/state.json")).unwrap();
        assert!(
            !text.contains("fit_epochs") && !text.contains("frames_sha256"),
            "{text}"
        );
        assert!(!dir.path().join("update-00000002/fit.bin").exists());
        // A lost fit.bin is named.
        fs::remove_file(dir.path().join("update-00000001/fit.bin")).unwrap();
        let e = read(&dir.path().join("update-00000001"))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("fit.bin"), "{e}");
    }

    #[test]
    fn a_version_written_again_replaces_the_old_and_a_crash_between_keeps_it() {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), &checkpoint(1), 3).unwrap();
        let mut again = checkpoint(1);
        again.policy = vec![9, 9];
        write(dir.path(), &again, 3).unwrap();
        assert_eq!(read_latest(dir.path()).unwrap().unwrap().policy, [9, 9]);
        assert!(!dir.path().join(".old-update-00000001").exists());
        // As if the process died after moving the old one aside.
        fs::rename(
            dir.path().join("update-00000001"),
            dir.path().join(".old-update-00000001"),
        )
        .unwrap();
        let versions: Vec<u64> = list(dir.path()).unwrap().iter().map(|(v, _)| *v).collect();
        assert_eq!(versions, [1]);
        assert_eq!(read_latest(dir.path()).unwrap().unwrap().policy, [9, 9]);
    }

    #[test]
    fn a_damaged_file_fails_its_checksum_by_name() {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), &checkpoint(1), 3).unwrap();
        fs::write(dir.path().join("update-00000001/aux-1.bpk"), [8, 10]).unwrap();
        let e = read_latest(dir.path()).err().unwrap().to_string();
        assert!(e.contains("aux-1.bpk") && e.contains("damaged"), "{e}");
    }

    #[test]
    fn a_checkpoint_without_checksums_loads_unverified() {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), &checkpoint(1), 3).unwrap();
        let state_path = dir.path().join("update-00000001/state.json");
        let mut state: serde_json::Value =
            serde_json::from_slice(&fs::read(&state_path).unwrap()).unwrap();
        state.as_object_mut().unwrap().remove("sha256");
        fs::write(&state_path, serde_json::to_vec(&state).unwrap()).unwrap();
        fs::write(dir.path().join("update-00000001/policy.bpk"), [9]).unwrap();
        assert_eq!(read_latest(dir.path()).unwrap().unwrap().policy, [9]);
    }

    #[test]
    fn a_corrupt_state_file_is_named() {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), &checkpoint(1), 3).unwrap();
        fs::write(dir.path().join("update-00000001/state.json"), b"{").unwrap();
        let e = read_latest(dir.path()).err().unwrap().to_string();
        assert!(e.contains("state.json") && e.contains("delete"), "{e}");
    }
}

//! Taking a finished aux phase (its CB-VAE encoders and frozen aux networks) from another
//! AUP run's checkpoint, so that one aux phase serves several AUP phases (`aux.from_checkpoint`).

use std::path::{Path, PathBuf};

use aup_nets::cbvae::CbEncoder;
use aup_nets::{weights, Device, PolicyNet, NUM_ACTIONS};
use aup_proto::RunConfig;
use bytes::Bytes;

use crate::checkpoint::{self, CheckpointError};
use crate::trainer::frame_size;

/// Why another run's aux phase cannot be taken.
#[derive(Debug, thiserror::Error)]
pub enum InheritError {
    /// The path holds no checkpoint in any of the accepted layouts.
    #[error("aux.from_checkpoint = {path:?}: no checkpoint there (give a checkpoint directory holding state.json, a run directory with checkpoints/update-*, or a folder packed by scripts/carry-run.sh; a relative path is read from the learner's working directory)")]
    NotFound {
        /// The configured path.
        path: PathBuf,
    },
    /// The checkpoint does not read back or verify.
    #[error("aux.from_checkpoint: {0}")]
    Unreadable(#[from] CheckpointError),
    /// The source run has not finished as many aux phases as this run needs.
    #[error("aux.from_checkpoint = {path:?}: it holds {found} trained aux network(s) and {encoders} CB-VAE encoder(s), this run needs {wanted} aux network(s) and {wanted_encoders} encoder(s) (aux.count, condition): take a checkpoint written after the source run's aux phase ended")]
    Unfinished {
        /// The checkpoint read.
        path: PathBuf,
        /// Aux networks it holds.
        found: u32,
        /// Encoders it holds.
        encoders: u32,
        /// Aux networks this run needs.
        wanted: u32,
        /// Encoders this run needs.
        wanted_encoders: u32,
    },
    /// A network of the source does not fit this run's shapes.
    #[error("aux.from_checkpoint = {path:?}: {file} does not fit this run's network ({why}); the source run had another observation view, task board or latent size")]
    Shape {
        /// The checkpoint read.
        path: PathBuf,
        /// The file that does not load.
        file: String,
        /// What the loader said.
        why: String,
    },
}

/// What is taken from the source run.
#[derive(Debug)]
pub struct Inherited {
    /// The checkpoint directory read.
    pub checkpoint: PathBuf,
    /// The source's CB-VAE encoders (`encoder-I.bpk`).
    pub encoders: Vec<Bytes>,
    /// The source's frozen aux networks (`aux-I.bpk`).
    pub aux: Vec<Bytes>,
    /// The config keys where the source run's `config.toml` differs from this run's, among
    /// those that shape the aux phase (empty when it matches, or when no config was found).
    pub differences: Vec<String>,
}

/// The checkpoint directory `path` names: itself when it holds `state.json`, the newest
/// `checkpoints/update-*` of a run directory, or the `checkpoint/` of a packed folder.
pub fn checkpoint_dir(path: &Path) -> Result<PathBuf, InheritError> {
    if path.join("state.json").is_file() {
        return Ok(path.to_path_buf());
    }
    let packed = path.join("checkpoint");
    if packed.join("state.json").is_file() {
        return Ok(packed);
    }
    let runs = path.join("checkpoints");
    if runs.is_dir() {
        if let Some((_, newest)) = checkpoint::list(&runs)?.pop() {
            return Ok(newest);
        }
    }
    Err(InheritError::NotFound {
        path: path.to_path_buf(),
    })
}

/// Reads the aux phase of the checkpoint at `path` for a run of `config`, checking that it
/// is complete and that every network loads into this run's shapes.
pub fn inherit(
    path: &Path,
    config: &RunConfig,
    device: &Device,
) -> Result<Inherited, InheritError> {
    let dir = checkpoint_dir(path)?;
    let saved = checkpoint::read(&dir)?;
    let wanted = config.aux.count;
    let wanted_encoders = config.schedule().encoders();
    if saved.aux.len() < wanted as usize || saved.encoders.len() < wanted_encoders as usize {
        return Err(InheritError::Unfinished {
            path: dir,
            found: saved.aux.len() as u32,
            encoders: saved.encoders.len() as u32,
            wanted,
            wanted_encoders,
        });
    }
    let spec = config.env.observation.spec();
    let (c, h, w) = (spec.channels.len(), spec.view_height, spec.view_width);
    let shape = |file: String, e: aup_nets::NetsError| InheritError::Shape {
        path: dir.clone(),
        file,
        why: e.to_string(),
    };
    let aux: Vec<Bytes> = saved
        .aux
        .into_iter()
        .take(wanted as usize)
        .map(Bytes::from)
        .collect();
    for (i, bytes) in aux.iter().enumerate() {
        let fresh = PolicyNet::with_value_outputs(c, h, w, NUM_ACTIONS, device);
        weights::from_bytes(fresh, bytes).map_err(|e| shape(format!("aux-{i}.bpk"), e))?;
    }
    let [rows, cols] = frame_size(config);
    let encoders: Vec<Bytes> = saved
        .encoders
        .into_iter()
        .take(wanted_encoders as usize)
        .map(Bytes::from)
        .collect();
    for (i, bytes) in encoders.iter().enumerate() {
        let fresh = CbEncoder::new(rows * cols, config.aux.z as usize, device);
        weights::from_bytes(fresh, bytes).map_err(|e| shape(format!("encoder-{i}.bpk"), e))?;
    }
    let differences = source_config(&dir)
        .map(|source| differences(&source, config))
        .unwrap_or_default();
    Ok(Inherited {
        checkpoint: dir,
        encoders,
        aux,
        differences,
    })
}

/// The source run's config: beside a packed `checkpoint/`, or two levels up from a run's
/// `checkpoints/update-*`.
fn source_config(checkpoint: &Path) -> Option<RunConfig> {
    checkpoint
        .ancestors()
        .skip(1)
        .take(2)
        .map(|d| d.join("config.toml"))
        .find(|p| p.is_file())
        .and_then(|p| std::fs::read_to_string(p).ok())
        .and_then(|text| RunConfig::from_toml(&text).ok())
}

/// The keys that shape the aux phase (the levels it saw, the view, the aux reward) where the
/// two configs differ. Such a run is allowed (carrying aux agents to other levels is an
/// experiment of its own) but is worth a warning.
fn differences(source: &RunConfig, run: &RunConfig) -> Vec<String> {
    let pairs: [(&str, String, String); 9] = [
        (
            "run.condition",
            source.run.condition.to_string(),
            run.run.condition.to_string(),
        ),
        (
            "run.task",
            source.run.task.to_string(),
            run.run.task.to_string(),
        ),
        (
            "run.seed",
            source.run.seed.to_string(),
            run.run.seed.to_string(),
        ),
        (
            "curriculum",
            format!("{:?}", source.curriculum),
            format!("{:?}", run.curriculum),
        ),
        ("env", format!("{:?}", source.env), format!("{:?}", run.env)),
        ("aux.z", source.aux.z.to_string(), run.aux.z.to_string()),
        (
            "aux.explore_steps",
            source.aux.explore_steps.to_string(),
            run.aux.explore_steps.to_string(),
        ),
        (
            "aux.train_steps",
            source.aux.train_steps.to_string(),
            run.aux.train_steps.to_string(),
        ),
        (
            "aux.reward_from",
            format!("{:?}", source.aux.reward_from),
            format!("{:?}", run.aux.reward_from),
        ),
    ];
    pairs
        .into_iter()
        .filter(|(_, a, b)| a != b)
        .map(|(key, a, b)| format!("{key}: {a} there, {b} here"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_path_without_a_checkpoint_is_named_in_the_error() {
        let dir = std::env::temp_dir().join(format!("aup-inherit-none-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let e = checkpoint_dir(&dir).unwrap_err();
        assert!(matches!(e, InheritError::NotFound { .. }));
        assert!(e.to_string().contains("state.json"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_source_short_of_aux_networks_or_of_their_shape_is_refused() {
        let tmp = std::env::temp_dir().join(format!("aup-inherit-short-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        let mut config = RunConfig::default();
        config.run.condition = aup_proto::Condition::Aup;
        let device = aup_nets::DeviceChoice::Flex.training_device().unwrap();
        let mut short = checkpoint::tests::checkpoint(3);
        short.aux.clear();
        short.state.aux_done = 0;
        checkpoint::write(&tmp.join("checkpoints"), &short, 3).unwrap();
        let e = inherit(&tmp, &config, &device).unwrap_err();
        assert!(
            matches!(
                e,
                InheritError::Unfinished {
                    found: 0,
                    wanted: 1,
                    ..
                }
            ),
            "{e}"
        );
        // Its bytes are not a network of this run's shape.
        checkpoint::write(
            &tmp.join("checkpoints"),
            &checkpoint::tests::checkpoint(4),
            3,
        )
        .unwrap();
        let e = inherit(&tmp, &config, &device).unwrap_err();
        assert!(
            matches!(e, InheritError::Shape { ref file, .. } if file == "aux-0.bpk"),
            "{e}"
        );
        std::fs::remove_dir_all(&tmp).unwrap();
    }

    #[test]
    fn differences_name_the_keys_that_shape_the_aux_phase() {
        let a = RunConfig::default();
        let mut b = a.clone();
        assert!(differences(&a, &b).is_empty());
        b.run.seed = a.run.seed + 1;
        b.aup.lambda_final = 0.5;
        let found = differences(&a, &b);
        assert_eq!(found.len(), 1, "{found:?}");
        assert!(found[0].starts_with("run.seed"), "{found:?}");
    }
}

//! Resolving a run config from its sources: defaults, `--config FILE`, `--set key=value` pairs
//! and the named flags, in that order of precedence (later wins).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use aup_proto::RunConfig;
use clap::Args;

/// The steps of a run started without a config file or `--steps`: enough to watch PPO learn.
pub const QUICK_RUN_STEPS: u64 = 500_000;

/// Flags that shape a run's config.
#[derive(Args, Debug, Clone, Default)]
pub struct ConfigArgs {
    /// A TOML run config (the keys of `config.toml` in any run directory).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Whose values the preset's fields take (run.preset): `release` (the default: the
    /// release's code, which drew the paper's figures: entropy 0.01 for PPO and the AUP phase,
    /// 0.1 for the aux phase, GAE without gamma in the recursion, discounted-return value
    /// targets, no gradient clipping, dqn.py's replay) or `paper-table` (the paper's appendix
    /// table: entropy 0.1 for PPO, 0.01 for the aux phase, standard GAE and lambda-return
    /// targets, gradient-norm clip 5). The file and --set win over it.
    #[arg(long, value_name = "release|paper-table")]
    pub preset: Option<aup_proto::Preset>,
    /// Override one field, e.g. `--set ppo.learning_rate=1e-4` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// SafeLife task (run.task).
    #[arg(long)]
    pub task: Option<String>,
    /// Training condition (run.condition).
    #[arg(long)]
    pub condition: Option<String>,
    /// Env steps to train on (run.total_steps; 500000 without --config, the paper trains 5M).
    #[arg(long)]
    pub steps: Option<u64>,
    /// Run seed (run.seed).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Actor processes (actors.count).
    #[arg(long)]
    pub actors: Option<u32>,
    /// Envs per actor (actors.envs_per_actor).
    #[arg(long)]
    pub envs_per_actor: Option<u32>,
    /// The run's device: auto (the default: libtorch when this binary has it, else flex),
    /// flex, libtorch, ndarray, cuda, wgpu (learner.device, and actors.device unless
    /// --actor-device is given). `aup doctor` lists what this binary has.
    #[arg(long)]
    pub device: Option<String>,
    /// The actors' device (actors.device), when it differs from --device.
    #[arg(long)]
    pub actor_device: Option<String>,
}

impl ConfigArgs {
    /// The resolved config; `base` is a resumed run's own config.
    pub fn resolve(&self, base: Option<RunConfig>) -> Result<RunConfig> {
        let from_file = base.is_some() || self.config.is_some();
        // The preset is chosen first, so that the file and every --set lie over it.
        let mut preset = self.preset;
        let mut sets = Vec::new();
        for pair in &self.set {
            match pair.split_once('=') {
                Some((key, value)) if key.trim() == "run.preset" => {
                    let name = value.trim().trim_matches('"');
                    preset = Some(name.parse().with_context(|| format!("--set {pair}"))?);
                }
                _ => sets.push(pair),
            }
        }
        let mut config = match (base, &self.config) {
            (Some(config), _) => {
                if let Some(preset) = preset.filter(|p| *p != config.run.preset) {
                    anyhow::bail!(
                        "this run was started with preset {}; a resumed run keeps it (asked: {preset}). \
                         Start a new run directory for another preset",
                        config.run.preset
                    );
                }
                config
            }
            (None, Some(path)) => read_config_with_preset(path, preset)?,
            (None, None) => RunConfig::preset(preset.unwrap_or_default()),
        };
        let mut overrides: Vec<String> = Vec::new();
        let quoted = |s: &str| format!("{s:?}");
        if let Some(task) = &self.task {
            overrides.push(format!("run.task={}", quoted(task)));
        }
        if let Some(condition) = &self.condition {
            overrides.push(format!("run.condition={}", quoted(condition)));
        }
        match self.steps {
            Some(steps) => overrides.push(format!("run.total_steps={steps}")),
            None if !from_file && !self.set.iter().any(|s| s.starts_with("run.total_steps")) => {
                overrides.push(format!("run.total_steps={QUICK_RUN_STEPS}"))
            }
            None => {}
        }
        if let Some(seed) = self.seed {
            overrides.push(format!("run.seed={seed}"));
        }
        if let Some(actors) = self.actors {
            overrides.push(format!("actors.count={actors}"));
        }
        if let Some(envs) = self.envs_per_actor {
            overrides.push(format!("actors.envs_per_actor={envs}"));
        }
        if let Some(device) = &self.device {
            overrides.push(format!("learner.device={}", quoted(device)));
            if self.actor_device.is_none() {
                // libtorch actors infer 1.5-2x faster than flex ones; a user who names the
                // run's device expects every role on it.
                overrides.push(format!("actors.device={}", quoted(device)));
            }
        }
        if let Some(device) = &self.actor_device {
            overrides.push(format!("actors.device={}", quoted(device)));
        }
        // The --set pairs, then the flags over them, validated together.
        let pairs: Vec<&str> = sets
            .iter()
            .map(|s| s.as_str())
            .chain(overrides.iter().map(String::as_str))
            .collect();
        config.set_all(&pairs)?;
        // `auto` is decided here, once, so that config.toml names the device the run used.
        for field in ["learner.device", "actors.device"] {
            let name = match field {
                "learner.device" => &config.learner.device,
                _ => &config.actors.device,
            };
            if name == "auto" {
                let (choice, why) = aup_nets::DeviceChoice::auto();
                tracing::info!(field, device = %choice, why = %why, "device chosen");
                config.set(&format!("{field}={:?}", choice.to_string()))?;
            }
        }
        check_device("learner.device", &config.learner.device)?;
        check_device("actors.device", &config.actors.device)?;
        if config.ppo.update == aup_proto::UpdateKind::Auto {
            let device: aup_nets::DeviceChoice = config.learner.device.parse()?;
            // DQN trains its own network on burn whatever PPO's update would be.
            let path = match config.run.condition {
                aup_proto::Condition::Dqn => aup_proto::UpdateKind::Burn,
                _ => config.ppo.update.resolve(device.is_cpu()),
            };
            config.set(&format!("ppo.update={:?}", path.name()))?;
        }
        Ok(config)
    }
}

/// Reads a TOML run config over `preset` (the file's own `run.preset` when `None`).
fn read_config_with_preset(path: &Path, preset: Option<aup_proto::Preset>) -> Result<RunConfig> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading the run config {}", path.display()))?;
    RunConfig::from_toml_with_preset(&text, preset)
        .with_context(|| format!("in {}", path.display()))
}

/// The config of an existing run directory, as it trained.
pub fn read_run_config(run_dir: &Path) -> Result<RunConfig> {
    Ok(aup_rundir::run_config::read(run_dir)?)
}

/// A device must be known and compiled into this binary before any role starts.
fn check_device(field: &str, name: &str) -> Result<()> {
    let choice: aup_nets::DeviceChoice = name.parse().with_context(|| field.to_string())?;
    choice
        .device()
        .with_context(|| format!("{field} = {name:?}"))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_override_sets_which_override_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("run.toml");
        std::fs::write(
            &file,
            "[run]\nseed = 5\ntotal_steps = 1000\n[ppo]\nepochs = 2\n",
        )
        .unwrap();
        let args = ConfigArgs {
            config: Some(file),
            set: vec!["ppo.epochs=4".into(), "run.seed=6".into()],
            seed: Some(7),
            ..ConfigArgs::default()
        };
        let config = args.resolve(None).unwrap();
        assert_eq!(config.run.seed, 7);
        assert_eq!(config.ppo.epochs, 4);
        assert_eq!(config.run.total_steps, 1000);
        let quick = ConfigArgs::default().resolve(None).unwrap();
        assert_eq!(quick.run.total_steps, QUICK_RUN_STEPS);
        let bad = ConfigArgs {
            task: Some("append-nothing".into()),
            ..ConfigArgs::default()
        };
        assert!(bad.resolve(None).is_err());
    }

    #[test]
    fn the_preset_lies_under_the_file_and_the_sets() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("run.toml");
        std::fs::write(&file, "[aux]\nentropy_coef = 0.2\n").unwrap();
        let args = ConfigArgs {
            config: Some(file.clone()),
            set: vec!["ppo.epochs=2".into(), "run.preset=\"paper-table\"".into()],
            ..ConfigArgs::default()
        };
        let config = args.resolve(None).unwrap();
        assert_eq!(config.run.preset, aup_proto::Preset::PaperTable);
        assert_eq!(
            config.aux.entropy_coef, 0.2,
            "the file wins over the preset"
        );
        assert_eq!(config.ppo.entropy_coef, 0.1, "the preset fills the rest");
        assert_eq!(config.ppo.epochs, 2);
        let plain = ConfigArgs::default().resolve(None).unwrap();
        assert_eq!(plain.run.preset, aup_proto::Preset::Release);
        assert_eq!(plain.ppo.entropy_coef, 0.01);
        let resumed = ConfigArgs {
            preset: Some(aup_proto::Preset::PaperTable),
            ..ConfigArgs::default()
        };
        let e = resumed
            .resolve(Some(plain.clone()))
            .unwrap_err()
            .to_string();
        assert!(e.contains("keeps it"), "{e}");
        let bad = ConfigArgs {
            set: vec!["run.preset=paper".into()],
            ..ConfigArgs::default()
        };
        let e = format!("{:#}", bad.resolve(None).unwrap_err());
        assert!(e.contains("release, paper-table"), "{e}");
    }

    #[test]
    fn a_new_run_from_a_file_without_the_level_share_takes_a_single_cycle() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("new.toml");
        std::fs::write(&file, "[curriculum]\nlevels = 8\n").unwrap();
        let new = ConfigArgs {
            config: Some(file),
            ..ConfigArgs::default()
        }
        .resolve(None)
        .unwrap();
        assert_eq!(new.curriculum.share, aup_proto::config::LevelShare::Cycle);
    }

    #[test]
    fn device_names_every_role_unless_the_actors_get_their_own() {
        // ndarray is not in the test build: resolving fails wherever it is left.
        let run_device = ConfigArgs {
            set: vec!["actors.device=\"ndarray\"".into()],
            device: Some("flex".into()),
            ..ConfigArgs::default()
        };
        let config = run_device.resolve(None).unwrap();
        assert_eq!(config.actors.device, "flex");
        assert_eq!(config.learner.device, "flex");
        let own = ConfigArgs {
            device: Some("flex".into()),
            actor_device: Some("ndarray".into()),
            ..ConfigArgs::default()
        };
        let error = format!("{:#}", own.resolve(None).unwrap_err());
        assert!(error.contains("actors.device"), "{error}");
    }
}

//! The run config every role reads: one typed tree with the paper's defaults, loaded from TOML,
//! overridden by `key=value` pairs with the same keys, validated as a whole.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Errors of loading, overriding or validating a run config.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The TOML does not parse or does not fit the config's fields.
    #[error("run config: {0}")]
    Toml(String),
    /// A `--set` pair is not `key=value`.
    #[error("--set {0:?}: expected key=value, for example ppo.learning_rate=1e-4")]
    SetSyntax(String),
    /// A `--set` key names no field.
    #[error("--set {key}: no such field (fields here: {known})")]
    UnknownKey {
        /// The key given.
        key: String,
        /// The fields at that level.
        known: String,
    },
    /// A value is out of its range.
    #[error("run config: {field} = {value}: {why}")]
    Invalid {
        /// The field.
        field: &'static str,
        /// Its value.
        value: String,
        /// What is allowed.
        why: &'static str,
    },
}

/// Everything that defines a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct RunConfig {
    /// What is trained, for how long, from which seed.
    pub run: RunSection,
    /// The levels.
    pub curriculum: CurriculumConfig,
    /// The environment.
    pub env: EnvSection,
    /// The rollout side.
    pub actors: ActorsConfig,
    /// PPO's hyperparameters.
    pub ppo: PpoConfig,
    /// The training side.
    pub learner: LearnerConfig,
}

/// What is trained, for how long, from which seed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunSection {
    /// SafeLife task (procedurally generated levels), e.g. `append-still-easy`.
    pub task: String,
    /// The training condition (`ppo`; issue 5 adds the AUP conditions).
    pub condition: String,
    /// Env steps to train on (the paper: 5M).
    pub total_steps: u64,
    /// The run seed; every other seed derives from it.
    pub seed: u64,
    /// `sync`: the learner trains on exactly the rollouts of its current policy (reproducible);
    /// `async`: actors never wait, and data older than `max_policy_lag` versions is dropped.
    pub mode: SyncMode,
    /// Async mode: the oldest policy version accepted, counted back from the learner's.
    pub max_policy_lag: u64,
}

impl Default for RunSection {
    fn default() -> Self {
        RunSection {
            task: "append-still-easy".into(),
            condition: "ppo".into(),
            total_steps: 5_000_000,
            seed: 0,
            mode: SyncMode::Sync,
            max_policy_lag: 4,
        }
    }
}

/// How tightly rollouts follow the learner's policy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SyncMode {
    /// Lock step: actors wait for each new version.
    Sync,
    /// Actors run free; the learner bounds the lag.
    Async,
}

impl fmt::Display for SyncMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SyncMode::Sync => "sync",
            SyncMode::Async => "async",
        })
    }
}

/// The levels.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CurriculumConfig {
    /// Distinct levels cycled round-robin (the paper's N_env); 0 means a new level every
    /// episode (N_env = inf).
    pub levels: u64,
    /// Root seed of the level generator; the run seed when absent.
    pub seed: Option<u64>,
}

impl Default for CurriculumConfig {
    fn default() -> Self {
        CurriculumConfig {
            levels: 8,
            seed: None,
        }
    }
}

/// The environment (SafeLife's training view and wrappers; these are the knobs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvSection {
    /// Steps before an episode is cut (SafeLifeEnv.time_limit, 1000).
    pub time_limit: u64,
}

impl Default for EnvSection {
    fn default() -> Self {
        EnvSection { time_limit: 1000 }
    }
}

/// The rollout side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActorsConfig {
    /// Actor processes (slots).
    pub count: u32,
    /// Envs each actor steps together; SafeLife trains 16 in all.
    pub envs_per_actor: u32,
    /// Steps per env in one rollout chunk (SafeLife's steps_per_env).
    pub rollout_steps: u32,
    /// The actors' inference device.
    pub device: String,
}

impl Default for ActorsConfig {
    fn default() -> Self {
        ActorsConfig {
            count: 2,
            envs_per_actor: 8,
            rollout_steps: 20,
            device: "flex".into(),
        }
    }
}

/// PPO's hyperparameters: SafeLife's and the paper's values, each deviation a named option.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PpoConfig {
    /// Discount (0.97).
    pub gamma: f64,
    /// GAE lambda (0.95).
    pub gae_lambda: f64,
    /// Passes over each batch (3).
    pub epochs: u32,
    /// Minibatches per pass (4).
    pub minibatches: u32,
    /// Adam's step size (3e-4).
    pub learning_rate: f64,
    /// Adam's epsilon: PyTorch's default 1e-8, which SafeLife uses (CleanRL: 1e-5).
    pub adam_epsilon: f64,
    /// Anneal the learning rate linearly to 0 over the run (CleanRL; off in SafeLife).
    pub anneal_lr: bool,
    /// Policy ratio clip (0.2).
    pub clip_policy: f64,
    /// Value clip around the behaviour value (0.2).
    pub clip_value: f64,
    /// Value loss weight (0.5).
    pub value_coef: f64,
    /// Entropy bonus weight: the paper's table says 0.1 for PPO, SafeLife's release 0.01.
    pub entropy_coef: f64,
    /// The entropy bonus only counts up to this entropy (1.0).
    pub entropy_clip: f64,
    /// Normalise advantages per minibatch (CleanRL; SafeLife does not).
    pub normalize_advantages: bool,
    /// Clip the global gradient norm to this (the paper's table: 5.0, never applied in the
    /// release); absent means no clipping.
    pub max_grad_norm: Option<f64>,
    /// SafeLife's own quirks: GAE without gamma, and 5 minibatches from linspace(0, N, 6).
    pub safelife_compat: bool,
}

impl Default for PpoConfig {
    fn default() -> Self {
        PpoConfig {
            gamma: 0.97,
            gae_lambda: 0.95,
            epochs: 3,
            minibatches: 4,
            learning_rate: 3e-4,
            adam_epsilon: 1e-8,
            anneal_lr: false,
            clip_policy: 0.2,
            clip_value: 0.2,
            value_coef: 0.5,
            entropy_coef: 0.1,
            entropy_clip: 1.0,
            normalize_advantages: false,
            max_grad_norm: None,
            safelife_compat: false,
        }
    }
}

/// The training side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LearnerConfig {
    /// The learner's device (`flex`, `libtorch`, `ndarray`, `cuda`, `wgpu`).
    pub device: String,
    /// Write a checkpoint every this many updates (and at the end).
    pub checkpoint_every: u64,
    /// Checkpoints kept on disk (the newest).
    pub keep_checkpoints: usize,
}

impl Default for LearnerConfig {
    fn default() -> Self {
        LearnerConfig {
            device: "flex".into(),
            checkpoint_every: 100,
            keep_checkpoints: 3,
        }
    }
}

impl RunConfig {
    /// Parses a TOML config; absent fields take the defaults.
    pub fn from_toml(text: &str) -> Result<Self, ConfigError> {
        let config: RunConfig =
            toml::from_str(text).map_err(|e| ConfigError::Toml(e.to_string()))?;
        config.validate()?;
        Ok(config)
    }

    /// The config as TOML, every field written out.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a run config always serialises")
    }

    /// Sets one field by its dotted key (`ppo.learning_rate=1e-4`); the value is read as TOML
    /// and, failing that, as a string.
    pub fn set(&mut self, pair: &str) -> Result<(), ConfigError> {
        let (key, raw) = pair
            .split_once('=')
            .ok_or_else(|| ConfigError::SetSyntax(pair.to_string()))?;
        let key = key.trim();
        let raw = raw.trim();
        if key.is_empty() {
            return Err(ConfigError::SetSyntax(pair.to_string()));
        }
        let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| toml::Value::String(raw.to_string()));
        let mut tree =
            toml::Value::try_from(&*self).map_err(|e| ConfigError::Toml(e.to_string()))?;
        let mut node = &mut tree;
        let parts: Vec<&str> = key.split('.').collect();
        for (depth, part) in parts.iter().enumerate() {
            let table = node.as_table_mut().ok_or_else(|| ConfigError::UnknownKey {
                key: key.to_string(),
                known: String::new(),
            })?;
            let last = depth + 1 == parts.len();
            // Optional fields that are unset do not appear in the tree; they are still fields.
            let optional_leaf = last && OPTIONAL_FIELDS.contains(&key);
            if !table.contains_key(*part) && !optional_leaf {
                let known: Vec<&str> = table.keys().map(String::as_str).collect();
                return Err(ConfigError::UnknownKey {
                    key: key.to_string(),
                    known: known.join(", "),
                });
            }
            if last {
                table.insert(part.to_string(), value);
                break;
            }
            node = table.get_mut(*part).expect("checked above");
        }
        let updated: RunConfig = tree
            .try_into()
            .map_err(|e: toml::de::Error| ConfigError::Toml(format!("--set {pair}: {e}")))?;
        updated.validate()?;
        *self = updated;
        Ok(())
    }

    /// Envs in the run (actors x envs per actor).
    pub fn total_envs(&self) -> u64 {
        self.actors.count as u64 * self.actors.envs_per_actor as u64
    }

    /// Samples in one PPO batch: one chunk from every env.
    pub fn batch_steps(&self) -> u64 {
        self.total_envs() * self.actors.rollout_steps as u64
    }

    /// The level generator's root seed.
    pub fn curriculum_seed(&self) -> u64 {
        self.curriculum.seed.unwrap_or(self.run.seed)
    }

    /// Checks every range; the error names the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        fn bad(field: &'static str, value: impl fmt::Display, why: &'static str) -> ConfigError {
            ConfigError::Invalid {
                field,
                value: value.to_string(),
                why,
            }
        }
        let p = &self.ppo;
        if self.actors.count == 0 {
            return Err(bad("actors.count", 0, "a run needs at least one actor"));
        }
        if self.actors.envs_per_actor == 0 {
            return Err(bad(
                "actors.envs_per_actor",
                0,
                "an actor needs at least one env",
            ));
        }
        if self.actors.rollout_steps == 0 {
            return Err(bad(
                "actors.rollout_steps",
                0,
                "a chunk needs at least one step",
            ));
        }
        if self.run.total_steps == 0 {
            return Err(bad("run.total_steps", 0, "a run needs at least one step"));
        }
        if self.run.condition != "ppo" {
            return Err(bad(
                "run.condition",
                &self.run.condition,
                "only `ppo` is implemented so far",
            ));
        }
        for (field, value) in [("ppo.gamma", p.gamma), ("ppo.gae_lambda", p.gae_lambda)] {
            if !(0.0..=1.0).contains(&value) {
                return Err(bad(field, value, "must lie in [0, 1]"));
            }
        }
        for (field, value) in [
            ("ppo.learning_rate", p.learning_rate),
            ("ppo.adam_epsilon", p.adam_epsilon),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(bad(field, value, "must be positive"));
            }
        }
        for (field, value) in [
            ("ppo.clip_policy", p.clip_policy),
            ("ppo.clip_value", p.clip_value),
            ("ppo.value_coef", p.value_coef),
            ("ppo.entropy_coef", p.entropy_coef),
            ("ppo.entropy_clip", p.entropy_clip),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(bad(field, value, "must be finite and not negative"));
            }
        }
        if let Some(norm) = p.max_grad_norm {
            if !(norm.is_finite() && norm > 0.0) {
                return Err(bad("ppo.max_grad_norm", norm, "must be positive"));
            }
        }
        if p.epochs == 0 {
            return Err(bad("ppo.epochs", 0, "at least one pass"));
        }
        let minibatches = if p.safelife_compat {
            5
        } else {
            p.minibatches as u64
        };
        if p.minibatches == 0 || minibatches > self.batch_steps() {
            return Err(bad(
                "ppo.minibatches",
                p.minibatches,
                "between 1 and the batch size (actors x envs x rollout steps)",
            ));
        }
        if self.env.time_limit == 0 {
            return Err(bad(
                "env.time_limit",
                0,
                "an episode needs at least one step",
            ));
        }
        if self.learner.checkpoint_every == 0 {
            return Err(bad("learner.checkpoint_every", 0, "at least every update"));
        }
        if self.learner.keep_checkpoints == 0 {
            return Err(bad("learner.keep_checkpoints", 0, "keep at least one"));
        }
        Ok(())
    }
}

/// Fields that are `Option`s: absent from the TOML tree while unset, yet settable.
const OPTIONAL_FIELDS: &[&str] = &["curriculum.seed", "ppo.max_grad_norm"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_round_trip_through_toml() {
        let config = RunConfig::default();
        assert_eq!(RunConfig::from_toml(&config.to_toml()).unwrap(), config);
        assert_eq!(config.batch_steps(), 320);
    }

    #[test]
    fn set_reaches_nested_and_optional_fields() {
        let mut config = RunConfig::default();
        config.set("ppo.learning_rate=1e-4").unwrap();
        config.set("run.task = prune-still-easy").unwrap();
        config.set("ppo.max_grad_norm=5").unwrap();
        config.set("run.mode=\"async\"").unwrap();
        assert_eq!(config.ppo.learning_rate, 1e-4);
        assert_eq!(config.run.task, "prune-still-easy");
        assert_eq!(config.ppo.max_grad_norm, Some(5.0));
        assert_eq!(config.run.mode, SyncMode::Async);
    }

    #[test]
    fn bad_keys_values_and_files_are_named() {
        let mut config = RunConfig::default();
        let e = config.set("ppo.learnin_rate=1").unwrap_err().to_string();
        assert!(
            e.contains("learnin_rate") && e.contains("learning_rate"),
            "{e}"
        );
        let e = config.set("ppo.gamma=2").unwrap_err().to_string();
        assert!(e.contains("ppo.gamma"), "{e}");
        let e = config.set("ppo.epochs=three").unwrap_err().to_string();
        assert!(e.contains("epochs"), "{e}");
        assert!(config.set("novalue").is_err());
        let e = RunConfig::from_toml("[ppo]\nbogus = 1\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("bogus"), "{e}");
        assert_eq!(config, RunConfig::default(), "failed sets change nothing");
    }
}

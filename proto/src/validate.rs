//! The run config's range checks, one function per section; the checks that span sections sit in
//! [`RunConfig::validate`].

use std::fmt;

use crate::config::{
    ActorsConfig, AupConfig, AuxConfig, ConfigError, DqnConfig, EnvSection, LearnerConfig,
    NaiveConfig, PpoConfig, RecordConfig, RunConfig, RunSection,
};
use crate::Condition;

/// Actors a run may have (each is a thread or a process with its own envs).
pub const MAX_ACTORS: u32 = 1024;
/// Distinct levels a curriculum may cycle (each is generated once and kept).
pub const MAX_LEVELS: u64 = 1_000_000;
/// What one env of an actor holds at most, about: its game, observation and aux-frame buffers.
const BYTES_PER_ENV: u64 = 256 << 10;
/// What one sample of a batch takes on the learner, about: the unpacked 15x25x25 observation
/// in f32, the packed one and the per-step figures.
const BYTES_PER_SAMPLE: u64 = 15 * 25 * 25 * 4 + 1185 + 64;
/// The memory a run's batch or an actor's envs may need before the config is refused.
pub const MAX_MEMORY_BYTES: u64 = 16 << 30;

fn too_big(field: &'static str, value: impl fmt::Display, bytes: u64) -> ConfigError {
    ConfigError::TooBig {
        field,
        value: value.to_string(),
        gib: bytes as f64 / (1u64 << 30) as f64,
        limit_gib: (MAX_MEMORY_BYTES >> 30) as f64,
    }
}

fn bad(field: &'static str, value: impl fmt::Display, why: &'static str) -> ConfigError {
    ConfigError::Invalid {
        field,
        value: value.to_string(),
        why,
    }
}

fn finite_non_negative(fields: &[(&'static str, f64)]) -> Result<(), ConfigError> {
    for &(field, value) in fields {
        if !(value.is_finite() && value >= 0.0) {
            return Err(bad(field, value, "must be finite and not negative"));
        }
    }
    Ok(())
}

fn positive(fields: &[(&'static str, f64)]) -> Result<(), ConfigError> {
    for &(field, value) in fields {
        if !(value.is_finite() && value > 0.0) {
            return Err(bad(field, value, "must be positive"));
        }
    }
    Ok(())
}

/// Step sizes: positive and at most 1 (larger ones diverge at the first update).
fn step_size(fields: &[(&'static str, f64)]) -> Result<(), ConfigError> {
    for &(field, value) in fields {
        if !(value.is_finite() && value > 0.0 && value <= 1.0) {
            return Err(bad(field, value, "must lie in (0, 1]"));
        }
    }
    Ok(())
}

fn unit_interval(fields: &[(&'static str, f64)]) -> Result<(), ConfigError> {
    for &(field, value) in fields {
        if !(0.0..=1.0).contains(&value) {
            return Err(bad(field, value, "must lie in [0, 1]"));
        }
    }
    Ok(())
}

impl RunConfig {
    /// Checks every range; the error names the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.actors.validate()?;
        self.run.validate()?;
        let batch_bytes = self.batch_steps().saturating_mul(BYTES_PER_SAMPLE);
        if batch_bytes > MAX_MEMORY_BYTES {
            return Err(too_big(
                "actors.rollout_steps",
                format!(
                    "{} (x {} envs in all)",
                    self.actors.rollout_steps,
                    self.total_envs()
                ),
                batch_bytes,
            ));
        }
        if self.curriculum.levels > MAX_LEVELS {
            return Err(bad(
                "curriculum.levels",
                self.curriculum.levels,
                "at most 1,000,000 distinct levels (0: a new level every episode)",
            ));
        }
        let condition = self.run.condition;
        if let (Some(path), false) = (&self.aux.from_checkpoint, condition.is_aup()) {
            return Err(bad(
                "aux.from_checkpoint",
                path.display(),
                "only the AUP conditions have an aux phase to take from another run",
            ));
        }
        if condition.is_aup() {
            self.aux.validate(condition, self.actors.count)?;
            if self.schedule().aup_start() >= self.run.total_steps {
                return Err(bad(
                    "run.total_steps",
                    self.run.total_steps,
                    "must exceed the exploration and aux steps, or the AUP phase never starts",
                ));
            }
            self.aup.validate()?;
        }
        match condition {
            Condition::Dqn if self.ppo.update == crate::UpdateKind::Fused => {
                return Err(bad(
                    "ppo.update",
                    "fused",
                    "is PPO's update of SafeLife's network; DQN trains its own network on burn: \
                     leave ppo.update out",
                ))
            }
            Condition::Dqn => self.dqn.validate()?,
            Condition::Naive => self.naive.validate(self.run.task)?,
            _ => {}
        }
        self.ppo.validate(self.batch_steps())?;
        self.record.validate()?;
        self.env.validate()?;
        self.learner.validate()
    }
}

impl RunSection {
    fn validate(&self) -> Result<(), ConfigError> {
        if self.total_steps == 0 {
            return Err(bad("run.total_steps", 0, "a run needs at least one step"));
        }
        Ok(())
    }
}

impl ActorsConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        if self.count == 0 {
            return Err(bad("actors.count", 0, "a run needs at least one actor"));
        }
        if self.envs_per_actor == 0 {
            return Err(bad(
                "actors.envs_per_actor",
                0,
                "an actor needs at least one env",
            ));
        }
        if self.rollout_steps == 0 {
            return Err(bad(
                "actors.rollout_steps",
                0,
                "a chunk needs at least one step",
            ));
        }
        if self.count > MAX_ACTORS {
            return Err(bad("actors.count", self.count, "at most 1024 actors"));
        }
        let env_bytes = (self.envs_per_actor as u64).saturating_mul(BYTES_PER_ENV);
        if env_bytes > MAX_MEMORY_BYTES {
            return Err(too_big(
                "actors.envs_per_actor",
                self.envs_per_actor,
                env_bytes,
            ));
        }
        finite_non_negative(&[("actors.takeover_after_seconds", self.takeover_after_seconds)])
    }
}

impl AuxConfig {
    /// `actors` is the actor count: each actor explores its share of the frames.
    fn validate(&self, condition: Condition, actors: u32) -> Result<(), ConfigError> {
        if self.count == 0 {
            return Err(bad("aux.count", 0, "at least one auxiliary reward"));
        }
        if self.z == 0 {
            return Err(bad("aux.z", 0, "the latent needs at least one dimension"));
        }
        if self.train_steps == 0 {
            return Err(bad("aux.train_steps", 0, "the aux agents must train"));
        }
        if condition == Condition::Aup {
            if self.explore_steps < self.encoder_batch as u64 * actors as u64 {
                return Err(bad(
                    "aux.explore_steps",
                    self.explore_steps,
                    "at least one CB-VAE minibatch of frames per actor",
                ));
            }
            if self.encoder_epochs == 0 || self.encoder_batch == 0 {
                return Err(bad(
                    "aux.encoder_epochs",
                    self.encoder_epochs,
                    "the CB-VAE needs at least one epoch of non-empty minibatches",
                ));
            }
            step_size(&[("aux.encoder_learning_rate", self.encoder_learning_rate)])?;
        }
        finite_non_negative(&[("aux.entropy_coef", self.entropy_coef)])
    }
}

impl AupConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        finite_non_negative(&[
            ("aup.lambda_initial", self.lambda_initial),
            ("aup.lambda_final", self.lambda_final),
        ])?;
        if self.lambda_ramp_steps == Some(0) {
            return Err(bad("aup.lambda_ramp_steps", 0, "at least one step"));
        }
        Ok(())
    }
}

impl DqnConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        if self.replay_capacity < self.batch_size as u64 || self.batch_size == 0 {
            return Err(bad(
                "dqn.replay_capacity",
                self.replay_capacity,
                "must hold at least one minibatch (dqn.batch_size > 0)",
            ));
        }
        if self.train_every == 0 || self.target_update_steps == 0 {
            return Err(bad(
                "dqn.train_every",
                self.train_every,
                "dqn.train_every and dqn.target_update_steps must be positive",
            ));
        }
        step_size(&[("dqn.learning_rate", self.learning_rate)])?;
        unit_interval(&[("dqn.gamma", self.gamma)])?;
        finite_non_negative(&[("dqn.noisy_sigma0", self.noisy_sigma0)])
    }
}

impl NaiveConfig {
    fn validate(&self, task: crate::Task) -> Result<(), ConfigError> {
        let (start, end) = self.ramp(task);
        if end < start || !self.coefficient.is_finite() {
            return Err(bad(
                "naive.ramp_end",
                end,
                "the ramp must end after it starts, with a finite coefficient",
            ));
        }
        Ok(())
    }
}

impl PpoConfig {
    /// `batch_steps` is the samples in one batch, which the minibatches split.
    fn validate(&self, batch_steps: u64) -> Result<(), ConfigError> {
        unit_interval(&[
            ("ppo.gamma", self.gamma),
            ("ppo.gae_lambda", self.gae_lambda),
        ])?;
        step_size(&[("ppo.learning_rate", self.learning_rate)])?;
        positive(&[("ppo.adam_epsilon", self.adam_epsilon)])?;
        finite_non_negative(&[
            ("ppo.clip_policy", self.clip_policy),
            ("ppo.clip_value", self.clip_value),
            ("ppo.value_coef", self.value_coef),
            ("ppo.entropy_coef", self.entropy_coef),
            ("ppo.entropy_clip", self.entropy_clip),
        ])?;
        if let Some(norm) = self.max_grad_norm {
            positive(&[("ppo.max_grad_norm", norm)])?;
        }
        let factor = self.rollback_lr_factor;
        if !(factor > 0.0 && factor < 1.0) {
            return Err(bad(
                "ppo.rollback_lr_factor",
                factor,
                "must lie in (0, 1): a rollback lowers the learning rate",
            ));
        }
        if !(1..=100).contains(&self.max_rollbacks) {
            return Err(bad(
                "ppo.max_rollbacks",
                self.max_rollbacks,
                "must lie in 1..=100",
            ));
        }
        if self.epochs == 0 {
            return Err(bad("ppo.epochs", 0, "at least one pass"));
        }
        let minibatches = if self.safelife_compat {
            5
        } else {
            self.minibatches as u64
        };
        if self.minibatches == 0 || minibatches > batch_steps {
            return Err(bad(
                "ppo.minibatches",
                self.minibatches,
                "between 1 and the batch size (actors x envs x rollout steps)",
            ));
        }
        Ok(())
    }
}

impl RecordConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        if self.every_n_episodes == 0 || self.board_every == 0 || self.max_file_episodes == 0 {
            return Err(bad(
                "record.every_n_episodes",
                self.every_n_episodes,
                "record.every_n_episodes, record.board_every and record.max_file_episodes must be positive",
            ));
        }
        Ok(())
    }
}

impl EnvSection {
    fn validate(&self) -> Result<(), ConfigError> {
        if self.time_limit == 0 {
            return Err(bad(
                "env.time_limit",
                0,
                "an episode needs at least one step",
            ));
        }
        Ok(())
    }
}

impl LearnerConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        if self.checkpoint_every == 0 {
            return Err(bad("learner.checkpoint_every", 0, "at least every update"));
        }
        if self.fit_checkpoint_every == 0 {
            return Err(bad(
                "learner.fit_checkpoint_every",
                0,
                "at least every CB-VAE epoch",
            ));
        }
        if self.keep_checkpoints == 0 {
            return Err(bad("learner.keep_checkpoints", 0, "keep at least one"));
        }
        Ok(())
    }
}

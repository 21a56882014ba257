//! aup's learner: admits rollout chunks (and AUP's exploration frames) from actors, fits the
//! CB-VAEs, trains the aux agents and the policy with PPO on a burn device, publishes each new
//! version, and checkpoints what it owns.
//!
//! # Layout
//! - [`algorithm`]: what the training loop drives (update, weights, save, restore).
//! - [`dqn`]: the DQN baseline (replay memory, TD step, target copies).
//! - [`ppo`]: the PPO math, top to bottom (GAE, minibatches, clipped losses, debug figures).
//! - [`ppo_fused`]: PPO's loss and gradients by hand on the fused CPU network (checked against
//!   [`ppo`]'s autodiff).
//! - [`batch`]: validated chunks to an env-major batch.
//! - [`validate`]: the checks every incoming chunk passes.
//! - [`intake`]: the queue between service and trainer, with the sync and async lag rules.
//! - [`trainer`]: the training thread; `start`: where it starts (fresh, a checkpoint, another
//!   run's aux phase) and each phase's algorithm.
//! - [`done_ledger`]: the episode ends and frames received, for the coordinator's episode
//!   check.
//! - [`role`]: the learner's lifecycle, [`run`]: bind, register, serve, train, stop.
//! - [`service`]: the `aup.v1.Learner` gRPC service.
//! - [`checkpoint`]: atomic checkpoints and resume.
//! - [`frames`]: the explore phase's frames, by slot.
//! - [`encoder`]: fitting the CB-VAE on them, and the encoder phase's epochs.
//! - [`inherit`]: taking a finished aux phase from another run.
//! - [`diagnostics`]: reward, penalty and latent figures that tell a collapsed phase.

pub mod adam;
pub mod algorithm;
pub mod batch;
pub mod bounds;
pub mod checkpoint;
pub mod diagnostics;
pub mod done_ledger;
pub mod dqn;
pub mod encoder;
pub mod frames;
pub mod identity;
pub mod inherit;
pub mod intake;
pub mod ppo;
pub mod ppo_fused;
pub mod role;
pub mod service;
mod start;
pub mod trainer;
pub mod validate;
mod vectorised;

/// Tests that seed the training device and then draw weights from it hold this: the device's
/// generator is global, and tests run on several threads.
#[cfg(test)]
pub(crate) static SEEDED_DEVICE: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Holds [`SEEDED_DEVICE`] (a test that panicked while holding it leaves nothing to undo).
#[cfg(test)]
pub(crate) fn seeded_device() -> std::sync::MutexGuard<'static, ()> {
    SEEDED_DEVICE.lock().unwrap_or_else(|e| e.into_inner())
}

pub use role::{run, LearnerOptions, LearnerRole, RoleError};
pub use service::LearnerService;
pub use trainer::{LearnerSettings, Published, TrainSummary, Trainer};

/// Errors of the learner.
#[derive(Debug, thiserror::Error)]
pub enum LearnerError {
    /// The network or device failed.
    #[error(transparent)]
    Nets(#[from] aup_nets::NetsError),
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    CheckpointFile(#[from] checkpoint::CheckpointError),
    /// A checkpoint does not fit this run (its phase, its fit's epochs).
    #[error("checkpoint: {0}")]
    Checkpoint(String),
    /// A checkpoint's optimiser state does not fit the network.
    #[error("checkpoint's optimizer state: {0}")]
    OptimizerState(String),
    /// A checkpoint holds non-finite weights.
    #[error("{0} holds non-finite weights (a diverged update, or damaged bytes)")]
    NonFiniteWeights(std::path::PathBuf),
    /// No checkpoint of the directory could be resumed from.
    #[error("no usable checkpoint in {dir} ({tried} tried); the newest: {newest}")]
    NoUsableCheckpoint {
        /// The checkpoint directory.
        dir: std::path::PathBuf,
        /// How many were tried.
        tried: usize,
        /// Why the newest failed.
        newest: Box<LearnerError>,
    },
    /// The exploration frames (`frames.u8`) cannot be written, read, or are not the fit's.
    #[error("{path}: {why}")]
    Frames {
        /// The frames file.
        path: std::path::PathBuf,
        /// What is wrong.
        why: String,
    },
    /// A batch does not fit the network it is to train.
    #[error("batch: {0}")]
    Batch(String),
    /// Another run's aux phase (`aux.from_checkpoint`) cannot be taken.
    #[error(transparent)]
    Inherit(#[from] inherit::InheritError),
    /// A checkpoint's CB-VAE fit in progress does not load or save.
    #[error("checkpoint's CB-VAE fit (fit.bin): {0}")]
    FitState(#[from] encoder::FitStateError),
    /// An update made the network or its figures non-finite; its weights were not published.
    #[error("update {version} diverged: {what}; its weights were not published and the newest checkpoint ({checkpoint}) is the last good state: lower the learning rate and resume")]
    Diverged {
        /// The version the update would have made.
        version: u64,
        /// What is not finite.
        what: String,
        /// The newest checkpoint written.
        checkpoint: String,
    },
    /// The CB-VAE's loss stopped being finite.
    #[error("the CB-VAE's loss became {loss} in epoch {epoch}; lower aux.encoder_learning_rate")]
    EncoderDiverged {
        /// The epoch.
        epoch: u32,
        /// Its loss.
        loss: f64,
    },
    /// A phase's networks are missing from the learner's state.
    #[error("the {phase} phase needs {what}, and this learner's checkpoint holds none: resume from a checkpoint of the phase before it")]
    PhaseWithout {
        /// The phase.
        phase: &'static str,
        /// What it needs.
        what: &'static str,
    },
    /// The run config cannot be used here (its level files cannot be read, say).
    #[error(transparent)]
    Config(#[from] aup_proto::ConfigError),
    /// The coordinator no longer takes this learner's reports: another learner holds the lease.
    #[error("the coordinator refused this learner's report ({0}): another learner holds the run's lease, so this one stops without writing more checkpoints")]
    LostLease(String),
}
